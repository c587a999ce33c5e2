//! Exact extrema of q, q̇, q̈ and jerk of a spline and checks against drive limits
//! (textbook §15.4 "Ограничения на обобщенные траектории").
//!
//! On each segment the r-th derivative is a polynomial in local time; its extrema
//! lie at the segment ends or at real roots of the (r+1)-th derivative, found by
//! [`crate::poly::extrema`] — exactly, not by sampling.

use crate::error::{input, Result};
use crate::poly;
use crate::spline::Spline;

/// Which derivative a value or limit is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    Position,
    Velocity,
    Acceleration,
    Jerk,
}

impl Quantity {
    /// Derivative order (0 … 3).
    pub fn order(self) -> usize {
        self as usize
    }

    /// Short name: `q`, `qd`, `qdd`, `jerk`.
    pub fn name(self) -> &'static str {
        ["q", "qd", "qdd", "jerk"][self as usize]
    }

    fn from_order(r: usize) -> Quantity {
        [
            Quantity::Position,
            Quantity::Velocity,
            Quantity::Acceleration,
            Quantity::Jerk,
        ][r.min(3)]
    }
}

/// Maximum and minimum of one quantity of one joint on one segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremum {
    pub joint: usize,
    pub segment: usize,
    pub quantity: Quantity,
    /// Absolute time (s) and value of the maximum.
    pub t_max: f64,
    pub max: f64,
    /// Absolute time (s) and value of the minimum.
    pub t_min: f64,
    pub min: f64,
}

/// Per-joint drive limits; every field optional.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Limits {
    /// Position range `[q_min, q_max]` per joint.
    pub q_min: Option<Vec<f64>>,
    pub q_max: Option<Vec<f64>>,
    /// Symmetric bounds `|q̇| ≤ qd_max`, `|q̈| ≤ qdd_max`, `|jerk| ≤ jerk_max`.
    pub qd_max: Option<Vec<f64>>,
    pub qdd_max: Option<Vec<f64>>,
    pub jerk_max: Option<Vec<f64>>,
}

/// One limit violation: the worst point of one quantity on one segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Violation {
    pub joint: usize,
    pub segment: usize,
    pub quantity: Quantity,
    /// Time (s) of the worst value.
    pub t: f64,
    pub value: f64,
    /// The bound it breaks (signed: the lower bound for a position below its minimum).
    pub limit: f64,
}

impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "joint {} segment {}: {} = {:.6} at t = {:.6} s exceeds the limit {}",
            self.joint,
            self.segment,
            self.quantity.name(),
            self.value,
            self.t,
            self.limit
        )
    }
}

/// Extremum of derivative `order` of `joint` on `segment`.
pub fn segment_extremum(sp: &Spline, joint: usize, segment: usize, order: usize) -> Extremum {
    let mut c = sp.coefficients(segment, joint, false);
    for _ in 0..order {
        c = poly::derivative(&c);
    }
    if c.is_empty() {
        c.push(0.0);
    }
    let t0 = sp.times()[segment];
    let h = sp.times()[segment + 1] - t0;
    let ((tmx, mx), (tmn, mn)) = poly::extrema(&c, 0.0, h);
    Extremum {
        joint,
        segment,
        quantity: Quantity::from_order(order),
        t_max: t0 + tmx,
        max: mx,
        t_min: t0 + tmn,
        min: mn,
    }
}

/// Every extremum: for each joint, segment and quantity (q, q̇, q̈, jerk).
pub fn extrema(sp: &Spline) -> Vec<Extremum> {
    let mut out = Vec::with_capacity(sp.n_joints() * sp.n_segments() * 4);
    for j in 0..sp.n_joints() {
        for m in 0..sp.n_segments() {
            for r in 0..4 {
                out.push(segment_extremum(sp, j, m, r));
            }
        }
    }
    out
}

/// Largest `|value|` of derivative `order` per joint over the whole spline.
pub fn max_abs(sp: &Spline, order: usize) -> Vec<f64> {
    (0..sp.n_joints())
        .map(|j| {
            (0..sp.n_segments())
                .map(|m| {
                    let e = segment_extremum(sp, j, m, order);
                    e.max.abs().max(e.min.abs())
                })
                .fold(0.0, f64::max)
        })
        .collect()
}

fn check_len(v: &Option<Vec<f64>>, n: usize, name: &str) -> Result<()> {
    if let Some(v) = v {
        if v.len() != n {
            return Err(input(format!(
                "limits {name} has {} values, the spline has {n} joints",
                v.len()
            )));
        }
        if let Some(i) = v.iter().position(|x| x.is_nan()) {
            return Err(input(format!("limits {name}[{i}] is NaN")));
        }
    }
    Ok(())
}

/// Limits a user cannot have meant: a rate bound ≤ 0 (|q̇| ≤ −1 holds nowhere),
/// q_min > q_max (an empty range), named by field and joint.
pub fn check_meaning(limits: &Limits) -> Result<()> {
    for (name, v) in [
        ("qd_max", &limits.qd_max),
        ("qdd_max", &limits.qdd_max),
        ("jerk_max", &limits.jerk_max),
    ] {
        if let Some(j) = v.as_ref().and_then(|v| v.iter().position(|x| *x <= 0.0)) {
            let x = v.as_ref().map_or(0.0, |v| v[j]);
            return Err(input(format!(
                "limits {name}[{j}] = {x} must be > 0 (a bound on |value|)"
            )));
        }
    }
    if let (Some(lo), Some(hi)) = (&limits.q_min, &limits.q_max) {
        if let Some(j) = lo.iter().zip(hi).position(|(a, b)| a > b) {
            return Err(input(format!(
                "limits q_min[{j}] = {} > q_max[{j}] = {}: the range is empty",
                lo[j], hi[j]
            )));
        }
    }
    Ok(())
}

/// Every violation of `limits`, ordered by joint, segment, quantity.
pub fn check(sp: &Spline, limits: &Limits) -> Result<Vec<Violation>> {
    let n = sp.n_joints();
    check_len(&limits.q_min, n, "q_min")?;
    check_len(&limits.q_max, n, "q_max")?;
    check_len(&limits.qd_max, n, "qd_max")?;
    check_len(&limits.qdd_max, n, "qdd_max")?;
    check_len(&limits.jerk_max, n, "jerk_max")?;
    check_meaning(limits)?;
    let mut out = Vec::new();
    for j in 0..n {
        for m in 0..sp.n_segments() {
            if limits.q_min.is_some() || limits.q_max.is_some() {
                let e = segment_extremum(sp, j, m, 0);
                if let Some(hi) = limits.q_max.as_ref().map(|v| v[j]) {
                    if e.max > hi {
                        out.push(Violation {
                            joint: j,
                            segment: m,
                            quantity: Quantity::Position,
                            t: e.t_max,
                            value: e.max,
                            limit: hi,
                        });
                    }
                }
                if let Some(lo) = limits.q_min.as_ref().map(|v| v[j]) {
                    if e.min < lo {
                        out.push(Violation {
                            joint: j,
                            segment: m,
                            quantity: Quantity::Position,
                            t: e.t_min,
                            value: e.min,
                            limit: lo,
                        });
                    }
                }
            }
            for (r, lim) in [
                (1, &limits.qd_max),
                (2, &limits.qdd_max),
                (3, &limits.jerk_max),
            ] {
                if let Some(l) = lim.as_ref().map(|v| v[j].abs()) {
                    let e = segment_extremum(sp, j, m, r);
                    let (t, v) = if e.max.abs() >= e.min.abs() {
                        (e.t_max, e.max)
                    } else {
                        (e.t_min, e.min)
                    };
                    if v.abs() > l {
                        out.push(Violation {
                            joint: j,
                            segment: m,
                            quantity: Quantity::from_order(r),
                            t,
                            value: v,
                            limit: l.copysign(v),
                        });
                    }
                }
            }
        }
    }
    Ok(out)
}
