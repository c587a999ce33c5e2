//! Point-to-point motion laws of textbook §6.1: each axis moves from
//! `q_H` (`q0`) to `q_K` (`q1`) in time `T` with acceleration interval `t_p`
//! (`tp`), constant-speed interval `t_П` (`tc`) and deceleration interval `t_T`
//! (`tt`), `t_p + t_c + t_T = T`.
//!
//! All three laws share the cruise velocity (§6.1.2, same for all three since the
//! acceleration and deceleration pieces each cover half of `v·t`):
//! `v = (q_K − q_H) / (0.5 t_p + t_c + 0.5 t_T)`.
//!
//! - Rectangular acceleration (§6.1.1): `q̈_p = v / t_p`, `q̈_T = v / t_T` (eq. 6.1).
//! - Sinusoidal (§6.1.3): `q̇ = 0.5 v (1 − cos(π t / t_p))` rising, `0.5 v (1 + cos(π u / t_T))`
//!   falling (`u = t − t_p − t_c`); peak acceleration `π v / (2 t_p)`.
//! - Polynomial 4-1-4 (§6.1.4): the unique solution of the 12 conditions is
//!   `q̈ = 6 (v / t_p) s (1 − s)`, `s = t / t_p` (so `q̇ = v (3s² − 2s³)`,
//!   `q = q_H + v t_p (s³ − s⁴/2)`), mirrored on deceleration; peak `1.5 v / t_p`.
//!
//! Minimal-time versions take per-axis `v_max`, `a_max`, symmetric `t_p = t_T`.
//! With `c_a` the law's peak factor (1, π/2, 1.5): if `|D| ≥ c_a v_max² / a_max`
//! the axis cruises at `v_max` with `t_p = c_a v_max / a_max`, `T = |D|/v_max + t_p`;
//! otherwise it is triangular, `v = sqrt(a_max |D| / c_a)`, `T = 2 |D| / v`.

use std::f64::consts::PI;

use crate::error::{input, Result};

/// The point-to-point law families.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Law {
    /// Rectangular acceleration, trapezoidal velocity (§6.1.1–6.1.2).
    Trapezoidal,
    /// Sinusoidal shock-free law (§6.1.3).
    Sinusoidal,
    /// Polynomial 4-1-4 shock-free law (§6.1.4).
    Poly414,
}

impl Law {
    /// Parse `trapezoidal` | `sinusoidal` | `poly414` (also `4-1-4`, `trapezoid`, `sine`).
    pub fn parse(name: &str) -> Result<Law> {
        match name.to_ascii_lowercase().as_str() {
            "trapezoidal" | "trapezoid" | "rectangular" => Ok(Law::Trapezoidal),
            "sinusoidal" | "sine" | "sin" => Ok(Law::Sinusoidal),
            "poly414" | "4-1-4" | "polynomial" => Ok(Law::Poly414),
            other => Err(input(format!(
                "unknown law `{other}`; expected trapezoidal, sinusoidal or poly414"
            ))),
        }
    }

    /// Name as accepted by [`Law::parse`].
    pub fn name(self) -> &'static str {
        match self {
            Law::Trapezoidal => "trapezoidal",
            Law::Sinusoidal => "sinusoidal",
            Law::Poly414 => "poly414",
        }
    }

    /// Peak acceleration divided by `v / t_p`: 1, π/2, 1.5.
    pub fn peak_factor(self) -> f64 {
        match self {
            Law::Trapezoidal => 1.0,
            Law::Sinusoidal => 0.5 * PI,
            Law::Poly414 => 1.5,
        }
    }
}

/// One axis of a point-to-point move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PtpAxis {
    pub law: Law,
    /// Start position `q_H` (rad or m).
    pub q0: f64,
    /// End position `q_K`.
    pub q1: f64,
    /// Acceleration interval `t_p` (s).
    pub tp: f64,
    /// Constant-speed interval `t_П` (s).
    pub tc: f64,
    /// Deceleration interval `t_T` (s).
    pub tt: f64,
}

impl PtpAxis {
    /// A law with total time `t_total` and intervals `tp`, `tt` (the cruise fills
    /// the rest); `axis` only names the axis in messages.
    pub fn new(
        law: Law,
        q0: f64,
        q1: f64,
        t_total: f64,
        tp: f64,
        tt: f64,
        axis: usize,
    ) -> Result<PtpAxis> {
        for (name, v) in [
            ("q0", q0),
            ("q1", q1),
            ("T", t_total),
            ("t_p", tp),
            ("t_T", tt),
        ] {
            if !v.is_finite() {
                return Err(input(format!("axis {axis}: {name} is {v}, must be finite")));
            }
        }
        if t_total <= 0.0 {
            return Err(input(format!("axis {axis}: T = {t_total} s, must be > 0")));
        }
        if tp <= 0.0 {
            return Err(input(format!("axis {axis}: t_p = {tp} s, must be > 0")));
        }
        if tt <= 0.0 {
            return Err(input(format!("axis {axis}: t_T = {tt} s, must be > 0")));
        }
        let tc = t_total - tp - tt;
        if tc < -1e-12 * t_total {
            return Err(input(format!(
                "axis {axis}: t_p + t_T = {} s exceeds T = {t_total} s; need t_p + t_T ≤ T",
                tp + tt
            )));
        }
        Ok(PtpAxis {
            law,
            q0,
            q1,
            tp,
            tc: tc.max(0.0),
            tt,
        })
    }

    /// Minimal-time symmetric law within `|q̇| ≤ vmax`, `|q̈| ≤ amax`.
    pub fn minimal_time(
        law: Law,
        q0: f64,
        q1: f64,
        vmax: f64,
        amax: f64,
        axis: usize,
    ) -> Result<PtpAxis> {
        if !(vmax > 0.0 && vmax.is_finite()) {
            return Err(input(format!(
                "axis {axis}: vmax = {vmax}, must be finite and > 0"
            )));
        }
        if !(amax > 0.0 && amax.is_finite()) {
            return Err(input(format!(
                "axis {axis}: amax = {amax}, must be finite and > 0"
            )));
        }
        if !(q0.is_finite() && q1.is_finite()) {
            return Err(input(format!(
                "axis {axis}: q0 = {q0}, q1 = {q1}, must be finite"
            )));
        }
        let d = (q1 - q0).abs();
        let c = law.peak_factor();
        if d == 0.0 {
            return Ok(PtpAxis {
                law,
                q0,
                q1,
                tp: 0.0,
                tc: 0.0,
                tt: 0.0,
            });
        }
        let (tp, tc) = if d >= c * vmax * vmax / amax {
            let tp = c * vmax / amax;
            (tp, d / vmax - tp)
        } else {
            let v = (amax * d / c).sqrt();
            (d / v, 0.0)
        };
        Ok(PtpAxis {
            law,
            q0,
            q1,
            tp,
            tc: tc.max(0.0),
            tt: tp,
        })
    }

    /// Total time `T`.
    pub fn duration(&self) -> f64 {
        self.tp + self.tc + self.tt
    }

    /// Cruise velocity `v` (signed).
    pub fn cruise_velocity(&self) -> f64 {
        let den = 0.5 * self.tp + self.tc + 0.5 * self.tt;
        if den > 0.0 {
            (self.q1 - self.q0) / den
        } else {
            0.0
        }
    }

    /// Peak accelerations (signed, acceleration then deceleration phase): `c_a v/t_p`, `−c_a v/t_T`.
    pub fn peak_accelerations(&self) -> (f64, f64) {
        let v = self.cruise_velocity();
        let c = self.law.peak_factor();
        if self.tp == 0.0 {
            return (0.0, 0.0);
        }
        (c * v / self.tp, -c * v / self.tt)
    }

    /// `[q, q̇, q̈, jerk]` at time `t` (clamped to `[0, T]`; the jerk of the
    /// rectangular law is 0 between its jumps).
    pub fn eval(&self, t: f64) -> [f64; 4] {
        let v = self.cruise_velocity();
        let (tp, tc, tt) = (self.tp, self.tc, self.tt);
        let t_end = tp + tc + tt;
        if t_end == 0.0 || t <= 0.0 {
            return [self.q0, 0.0, 0.0, 0.0];
        }
        if t >= t_end {
            return [self.q1, 0.0, 0.0, 0.0];
        }
        if t < tp {
            let (q, qd, qdd, j) = rise(self.law, v, tp, t);
            [self.q0 + q, qd, qdd, j]
        } else if t <= tp + tc {
            [self.q0 + 0.5 * v * tp + v * (t - tp), v, 0.0, 0.0]
        } else {
            let u = t - tp - tc;
            let (q, qd, qdd, j) = fall(self.law, v, tt, u);
            [self.q0 + 0.5 * v * tp + v * tc + q, qd, qdd, j]
        }
    }
}

/// Acceleration piece from 0 to `v` over `tp`, at local time `t` (displacement from start).
fn rise(law: Law, v: f64, tp: f64, t: f64) -> (f64, f64, f64, f64) {
    match law {
        Law::Trapezoidal => {
            let a = v / tp;
            (0.5 * a * t * t, a * t, a, 0.0)
        }
        Law::Sinusoidal => {
            let w = PI / tp;
            let (s, c) = (w * t).sin_cos();
            (
                0.5 * v * (t - s / w),
                0.5 * v * (1.0 - c),
                0.5 * v * w * s,
                0.5 * v * w * w * c,
            )
        }
        Law::Poly414 => {
            let s = t / tp;
            (
                v * tp * (s * s * s - 0.5 * s * s * s * s),
                v * (3.0 * s * s - 2.0 * s * s * s),
                6.0 * v / tp * s * (1.0 - s),
                6.0 * v / (tp * tp) * (1.0 - 2.0 * s),
            )
        }
    }
}

/// Deceleration piece from `v` to 0 over `tt`, at local time `u` (displacement from its start).
fn fall(law: Law, v: f64, tt: f64, u: f64) -> (f64, f64, f64, f64) {
    match law {
        Law::Trapezoidal => {
            let a = v / tt;
            (v * u - 0.5 * a * u * u, v - a * u, -a, 0.0)
        }
        Law::Sinusoidal => {
            let w = PI / tt;
            let (s, c) = (w * u).sin_cos();
            (
                0.5 * v * (u + s / w),
                0.5 * v * (1.0 + c),
                -0.5 * v * w * s,
                -0.5 * v * w * w * c,
            )
        }
        Law::Poly414 => {
            let s = u / tt;
            (
                v * tt * (s - s * s * s + 0.5 * s * s * s * s),
                v * (1.0 - 3.0 * s * s + 2.0 * s * s * s),
                -6.0 * v / tt * s * (1.0 - s),
                -6.0 * v / (tt * tt) * (1.0 - 2.0 * s),
            )
        }
    }
}

/// A synchronised multi-axis move: every axis starts at 0 and stops at `duration`.
#[derive(Debug, Clone, PartialEq)]
pub struct PtpMove {
    pub axes: Vec<PtpAxis>,
    pub duration: f64,
}

impl PtpMove {
    /// A move in time `t_total` with per-axis intervals `tp`, `tt` (one value each, or one per axis).
    pub fn new(
        law: Law,
        q0: &[f64],
        q1: &[f64],
        t_total: f64,
        tp: &[f64],
        tt: &[f64],
    ) -> Result<PtpMove> {
        let n = q0.len();
        if q1.len() != n {
            return Err(input(format!("q1 has {} values, q0 has {n}", q1.len())));
        }
        let pick = |v: &[f64], name: &str, i: usize| -> Result<f64> {
            match v.len() {
                1 => Ok(v[0]),
                m if m == n => Ok(v[i]),
                m => Err(input(format!(
                    "{name} has {m} values, expected 1 or {n} (one per axis)"
                ))),
            }
        };
        let axes = (0..n)
            .map(|i| {
                PtpAxis::new(
                    law,
                    q0[i],
                    q1[i],
                    t_total,
                    pick(tp, "t_p", i)?,
                    pick(tt, "t_T", i)?,
                    i,
                )
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(PtpMove {
            axes,
            duration: t_total,
        })
    }

    /// Minimal-time synchronised move: each axis's minimal time from its limits,
    /// the slowest sets `T`, and every other axis is stretched to `T` with the
    /// smallest peak acceleration its velocity limit allows
    /// (`t_p = t_T = min(T/2, T − |D|/v_max)`).
    pub fn minimal_time(
        law: Law,
        q0: &[f64],
        q1: &[f64],
        vmax: &[f64],
        amax: &[f64],
    ) -> Result<PtpMove> {
        let n = q0.len();
        for (name, len) in [("q1", q1.len()), ("vmax", vmax.len()), ("amax", amax.len())] {
            if len != n {
                return Err(input(format!("{name} has {len} values, q0 has {n}")));
            }
        }
        let fastest = (0..n)
            .map(|i| PtpAxis::minimal_time(law, q0[i], q1[i], vmax[i], amax[i], i))
            .collect::<Result<Vec<_>>>()?;
        let t = fastest.iter().map(PtpAxis::duration).fold(0.0, f64::max);
        if t == 0.0 {
            return Ok(PtpMove {
                axes: fastest,
                duration: 0.0,
            });
        }
        let axes = (0..n)
            .map(|i| {
                let d = (q1[i] - q0[i]).abs();
                let tp = (0.5 * t).min(t - d / vmax[i]);
                let tp = if fastest[i].duration() == t {
                    fastest[i].tp
                } else {
                    tp
                };
                PtpAxis::new(
                    law,
                    q0[i],
                    q1[i],
                    t,
                    tp.max(f64::MIN_POSITIVE),
                    tp.max(f64::MIN_POSITIVE),
                    i,
                )
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(PtpMove { axes, duration: t })
    }

    /// `[q, q̇, q̈, jerk]` of every axis at `t`, written into `out` (4 × n_axes, order-major).
    pub fn eval_into(&self, t: f64, out: &mut [[f64; 4]]) {
        for (o, a) in out.iter_mut().zip(&self.axes) {
            *o = a.eval(t);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_law(law: Law) {
        let a = PtpAxis::new(law, 0.2, 1.7, 2.0, 0.5, 0.7, 0).unwrap();
        let v = 1.5 / (0.25 + 0.8 + 0.35);
        assert!((a.cruise_velocity() - v).abs() < 1e-14);
        // displacement and rest at the end
        let e = a.eval(2.0 - 1e-12);
        assert!((e[0] - 1.7).abs() < 1e-9, "{law:?} end {e:?}");
        // peak acceleration by dense sampling vs closed form
        let peak = (0..=20000)
            .map(|i| a.eval(i as f64 * 0.5 / 20000.0)[2])
            .fold(0.0, f64::max);
        let want = a.law.peak_factor() * v / 0.5;
        assert!(
            (peak - want).abs() < 1e-6 * want,
            "{law:?} {peak} vs {want}"
        );
        // velocity is the integral of acceleration, position of velocity (central differences)
        for i in 1..200 {
            let t = i as f64 * 0.01;
            let h = 1e-6;
            let (p, m) = (a.eval(t + h), a.eval(t - h));
            assert!(((p[0] - m[0]) / (2.0 * h) - a.eval(t)[1]).abs() < 1e-6);
            if law != Law::Trapezoidal || (t - 0.5).abs() > 2e-6 && (t - 1.3).abs() > 2e-6 {
                assert!(((p[1] - m[1]) / (2.0 * h) - a.eval(t)[2]).abs() < 1e-5);
            }
        }
    }

    #[test]
    fn laws_match_closed_forms() {
        check_law(Law::Trapezoidal);
        check_law(Law::Sinusoidal);
        check_law(Law::Poly414);
    }

    #[test]
    fn validation_names_axis_and_bound() {
        let e = PtpMove::new(
            Law::Trapezoidal,
            &[0.0, 0.0],
            &[1.0, 1.0],
            1.0,
            &[0.4, 0.6],
            &[0.5],
        )
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "axis 1: t_p + t_T = 1.1 s exceeds T = 1 s; need t_p + t_T ≤ T"
        );
    }

    #[test]
    fn minimal_time_sync_respects_limits() {
        for law in [Law::Trapezoidal, Law::Sinusoidal, Law::Poly414] {
            let m = PtpMove::minimal_time(
                law,
                &[0.0, 1.0, -1.0],
                &[2.0, 0.9, 1.0],
                &[1.0, 2.0, 0.5],
                &[3.0, 1.0, 0.2],
            )
            .unwrap();
            for (i, a) in m.axes.iter().enumerate() {
                assert!((a.duration() - m.duration).abs() < 1e-12);
                let v = a.cruise_velocity().abs();
                let (ap, _) = a.peak_accelerations();
                assert!(v <= [1.0, 2.0, 0.5][i] * (1.0 + 1e-12));
                assert!(
                    ap.abs() <= [3.0, 1.0, 0.2][i] * (1.0 + 1e-12),
                    "{law:?} {i}"
                );
            }
        }
    }
}
