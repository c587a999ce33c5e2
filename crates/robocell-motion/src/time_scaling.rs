//! Time scaling of a spline to velocity and acceleration limits with the least
//! total time (textbook §15.4: a planned law must keep within the drive's limits).
//!
//! - Uniform: every duration × k. When the boundary velocities and accelerations
//!   are zero (or free) the re-solved spline is exactly `q(t0 + (t − t0)/k)`, so
//!   `max|q̇|` scales as 1/k and `max|q̈|` as 1/k²: the least k is the closed form
//!   `k = max_j max(V_j / v_j, sqrt(A_j / a_j))` and the binding limit is met to
//!   rounding. With non-zero boundary derivatives (a conveyor) the shape changes
//!   with k; k is then found by bracketing and bisection on the feasibility ratio.
//! - Per segment: the knot positions are kept, each segment's duration varies.
//!   Starting from the uniform solution, every segment is rescaled at once by its own
//!   limit ratio and the spline re-planned, until every segment binds. The result is feasible, ends on a binding limit, is never
//!   longer than the uniform one, and is a local optimum (not a proven global one).

use crate::error::{input, MotionError, Result};
use crate::limits::{max_abs, segment_extremum};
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

/// Per-segment least time by simultaneous local rescaling. Velocity on a segment scales
/// as 1/h and acceleration as 1/h² when its duration h alone changes, so each segment's
/// own limit ratio `r_s = max_j max(V_js/v_j, sqrt(A_js/a_j))` is the factor that would
/// make it exactly binding if the segments were independent. Every iteration re-plans
/// the spline with all durations `h_s · r_s` at once (the knots are kept), and the
/// iterate scaled uniformly onto the limits is a feasible candidate; the shortest
/// candidate is returned. The fixed point has every segment binding (all `r_s` equal).
/// Updating all segments at once treats them symmetrically, so a move and its reverse
/// take the same time; compared with shrinking one segment at a time (coordinate
/// descent), it needs tens of re-plans instead of thousands and, on random 4-3-4 moves,
/// ends 1–9 % shorter, because coordinate descent stops where no single duration can
/// shrink although all of them together still can. Not a proven global optimum.
fn scale_per_segment(start: Spline, vmax: &[f64], amax: &[f64]) -> Result<Spline> {
    // The iterate scaled onto the limits lasts `duration · max_s r_s` (exactly, for a
    // spline whose boundary derivatives are zero or free); only the best one is built.
    let mut best = (start.duration(), start.spec().clone(), 1.0);
    let mut current = start.clone();
    let mut stalled = 0;
    for _ in 0..MAX_ITERATIONS {
        let r = segment_ratios(&current, vmax, amax);
        let (lo, hi) = r
            .iter()
            .fold((f64::INFINITY, 0.0_f64), |(a, b), &x| (a.min(x), b.max(x)));
        if hi <= 0.0 {
            break; // nothing moves
        }
        let scaled = current.duration() * hi;
        if scaled < best.0 * (1.0 - IMPROVEMENT_TOL) {
            best = (scaled, current.spec().clone(), hi);
            stalled = 0;
        } else {
            stalled += 1;
            if stalled >= STALL_LIMIT {
                break;
            }
        }
        if (hi - lo) <= SPREAD_TOL * hi {
            break; // every segment binds: the fixed point
        }
        current = match Spline::plan(rescaled(current.spec(), &r, lo.max(hi * MIN_STEP))) {
            Ok(sp) => sp,
            Err(_) => break, // a re-plan the knots cannot carry: keep the best so far
        };
    }
    let (_, spec, k) = best;
    let fin = if spec.homogeneous() {
        Spline::plan(spec.time_scaled(k * (1.0 + 1e-14)))?
    } else {
        scale_uniform(&Spline::plan(spec)?, vmax, amax)?
    };
    Ok(if fin.duration() < start.duration() {
        fin
    } else {
        start
    })
}

/// Iterations of the simultaneous rescaling (it typically settles in 20–40).
const MAX_ITERATIONS: usize = 200;
/// The segments' limit ratios agree to this relative spread at the fixed point.
const SPREAD_TOL: f64 = 1e-7;
/// A candidate counts as shorter when it gains this fraction of the duration (1e-9 of a
/// ten-second move is 10 ns, far below any drive's cycle).
const IMPROVEMENT_TOL: f64 = 1e-9;
/// Stop after this many iterations without a shorter candidate.
const STALL_LIMIT: usize = 4;
/// A segment's duration shrinks by at most this factor per iteration (a segment that
/// barely moves would otherwise collapse to zero length in one step).
const MIN_STEP: f64 = 0.05;

/// Each segment's own limit ratio `max_j max(V/v, sqrt(A/a))` (1 = exactly binding).
fn segment_ratios(sp: &Spline, vmax: &[f64], amax: &[f64]) -> Vec<f64> {
    (0..sp.n_segments())
        .map(|m| {
            (0..sp.n_joints())
                .map(|j| {
                    let v = segment_extremum(sp, j, m, 1);
                    let a = segment_extremum(sp, j, m, 2);
                    let vr = v.max.abs().max(v.min.abs()) / vmax[j];
                    let ar = a.max.abs().max(a.min.abs()) / amax[j];
                    vr.max(ar.sqrt())
                })
                .fold(0.0, f64::max)
        })
        .collect()
}

/// The spec with segment `s` lasting `h_s · max(r_s, floor)`; the knots are kept and the
/// via points stay at the same fraction of their segment.
fn rescaled(spec: &SplineSpec, r: &[f64], floor: f64) -> SplineSpec {
    let mut out = spec.clone();
    for (seg, &rs) in r.iter().enumerate() {
        let h = out.times[seg + 1] - out.times[seg];
        out = with_duration(&out, seg, h * rs.max(floor));
    }
    out
}
