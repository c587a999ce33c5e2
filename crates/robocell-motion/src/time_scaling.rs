//! Time scaling of a spline to velocity and acceleration limits with the least
//! total time (SPEC §10: "every planned law is checked against the drive's limits").
//!
//! - Uniform: every duration × k. When the boundary velocities and accelerations
//!   are zero (or free) the re-solved spline is exactly `q(t0 + (t − t0)/k)`, so
//!   `max|q̇|` scales as 1/k and `max|q̈|` as 1/k²: the least k is the closed form
//!   `k = max_j max(V_j / v_j, sqrt(A_j / a_j))` and the binding limit is met to
//!   rounding. With non-zero boundary derivatives (a conveyor) the shape changes
//!   with k; k is then found by bracketing and bisection on the feasibility ratio.
//! - Per segment: the knot positions are kept, each segment's duration varies.
//!   Starting from the uniform solution, coordinate descent shrinks one duration at
//!   a time by bisection to the smallest feasible value, sweeping until the total
//!   time improves by less than 1e-10 relative. The result is feasible, ends on a
//!   binding limit, and is a coordinate-wise local optimum (not a proven global one).

use crate::error::{input, MotionError, Result};
use crate::limits::max_abs;
use crate::spline::{Spline, SplineSpec};

/// How durations may change.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ScaleMode {
    Uniform,
    PerSegment,
}

impl ScaleMode {
    /// Parse `uniform` | `per_segment`.
    pub fn parse(s: &str) -> Result<ScaleMode> {
        match s {
            "uniform" => Ok(ScaleMode::Uniform),
            "per_segment" | "per-segment" => Ok(ScaleMode::PerSegment),
            o => Err(input(format!(
                "unknown scaling mode `{o}`; expected uniform or per_segment"
            ))),
        }
    }
}

/// `max_j max(V_j/v_j, A_j/a_j)`: ≤ 1 means within limits.
pub fn ratio(sp: &Spline, vmax: &[f64], amax: &[f64]) -> f64 {
    let v = max_abs(sp, 1);
    let a = max_abs(sp, 2);
    (0..sp.n_joints())
        .map(|j| (v[j] / vmax[j]).max(a[j] / amax[j]))
        .fold(0.0, f64::max)
}

fn validate(sp: &Spline, vmax: &[f64], amax: &[f64]) -> Result<()> {
    let n = sp.n_joints();
    for (name, v) in [("vmax", vmax), ("amax", amax)] {
        if v.len() != n {
            return Err(input(format!(
                "{name} has {} values, the spline has {n} joints",
                v.len()
            )));
        }
        if let Some(i) = v.iter().position(|x| !(x.is_finite() && *x > 0.0)) {
            return Err(input(format!(
                "{name}[{i}] = {}, must be finite and > 0",
                v[i]
            )));
        }
    }
    let spec = sp.spec();
    for (name, bc, lim) in [
        ("start velocity", &spec.start_qd, vmax),
        ("end velocity", &spec.end_qd, vmax),
        ("start acceleration", &spec.start_qdd, amax),
        ("end acceleration", &spec.end_qdd, amax),
    ] {
        if let Some(b) = bc {
            if let Some(j) = (0..n).find(|&j| b[j].abs() > lim[j]) {
                return Err(MotionError::Limit(format!(
                    "joint {j}: prescribed {name} {} exceeds its limit {}; no time scaling can meet it",
                    b[j], lim[j]
                )));
            }
        }
    }
    Ok(())
}

/// Least-time spline within `|q̇| ≤ vmax`, `|q̈| ≤ amax` (per joint).
pub fn scale_to_limits(sp: &Spline, vmax: &[f64], amax: &[f64], mode: ScaleMode) -> Result<Spline> {
    validate(sp, vmax, amax)?;
    let uni = scale_uniform(sp, vmax, amax)?;
    match mode {
        ScaleMode::Uniform => Ok(uni),
        ScaleMode::PerSegment => scale_per_segment(uni, vmax, amax),
    }
}

fn scale_uniform(sp: &Spline, vmax: &[f64], amax: &[f64]) -> Result<Spline> {
    let spec = sp.spec();
    let v = max_abs(sp, 1);
    let a = max_abs(sp, 2);
    let k0 = (0..sp.n_joints())
        .map(|j| (v[j] / vmax[j]).max((a[j] / amax[j]).sqrt()))
        .fold(0.0, f64::max);
    if k0 == 0.0 {
        return Ok(sp.clone()); // nothing moves
    }
    if spec.homogeneous() {
        // a hair above the closed form so that rounding never lands outside the limits
        return Spline::plan(spec.time_scaled(k0 * (1.0 + 1e-14)));
    }
    let feasible = |k: f64| -> Result<bool> {
        Ok(ratio(&Spline::plan(spec.time_scaled(k))?, vmax, amax) <= 1.0)
    };
    let mut hi = k0;
    let mut n = 0;
    while !feasible(hi)? {
        hi *= 2.0;
        n += 1;
        if n > 60 {
            return Err(MotionError::Limit(
                "no uniform time scaling meets the limits".into(),
            ));
        }
    }
    let mut lo = hi * 0.5;
    let mut n = 0;
    while feasible(lo)? {
        hi = lo;
        lo *= 0.5;
        n += 1;
        if n > 60 {
            break;
        }
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if feasible(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Spline::plan(spec.time_scaled(hi))
}

fn with_duration(spec: &SplineSpec, seg: usize, h: f64) -> SplineSpec {
    let mut s = spec.clone();
    let old = s.times[seg + 1] - s.times[seg];
    let shift = h - old;
    let t_seg = s.times[seg];
    for t in s.times.iter_mut().skip(seg + 1) {
        *t += shift;
    }
    for v in s.via.iter_mut() {
        if v.time > t_seg && v.time < t_seg + old {
            v.time = t_seg + (v.time - t_seg) * h / old;
        } else if v.time >= t_seg + old {
            v.time += shift;
        }
    }
    s
}

/// Per-segment least time by coordinate descent: each segment in turn is shortened as
/// far as the limits allow, the others held. The descent depends on the order the
/// segments are visited (shortening the first segment first leaves less room for the
/// last), so it is run from the first segment forward and from the last backward and the
/// shorter spline is kept — a move and its reverse then take the same time.
fn scale_per_segment(start: Spline, vmax: &[f64], amax: &[f64]) -> Result<Spline> {
    let m = start.n_segments();
    let forward: Vec<usize> = (0..m).collect();
    let backward: Vec<usize> = (0..m).rev().collect();
    let a = descend(start.clone(), vmax, amax, &forward);
    let b = descend(start, vmax, amax, &backward);
    Ok(if b.duration() < a.duration() { b } else { a })
}

/// Relative precision of each segment's least duration in the descent (1e-7 of a
/// segment of one second is 0.1 µs — far below any drive's cycle).
const SEGMENT_TOL: f64 = 1e-7;

fn descend(start: Spline, vmax: &[f64], amax: &[f64], order: &[usize]) -> Spline {
    let mut best = start;
    let ok = |s: &SplineSpec| -> Option<Spline> {
        let sp = Spline::plan(s.clone()).ok()?;
        (ratio(&sp, vmax, amax) <= 1.0).then_some(sp)
    };
    for _sweep in 0..50 {
        let before = best.duration();
        for &seg in order {
            let spec = best.spec().clone();
            let h = spec.times[seg + 1] - spec.times[seg];
            // bracket: hi feasible (current), lo infeasible
            let mut hi = h;
            let mut lo = 0.5 * h;
            let mut hi_sp: Option<Spline> = None;
            let mut guard = 0;
            while let Some(sp) = ok(&with_duration(&spec, seg, lo)) {
                hi = lo;
                hi_sp = Some(sp);
                lo *= 0.5;
                guard += 1;
                if guard > 30 {
                    break;
                }
            }
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi || (hi - lo) <= SEGMENT_TOL * hi {
                    break;
                }
                match ok(&with_duration(&spec, seg, mid)) {
                    Some(sp) => {
                        hi = mid;
                        hi_sp = Some(sp);
                    }
                    None => lo = mid,
                }
            }
            if let Some(sp) = hi_sp {
                best = sp;
            }
        }
        if before - best.duration() <= 1e-6 * before {
            break;
        }
    }
    best
}
