//! Jerk-limited rest-to-rest law (double-S, seven segments): jerk `+J, 0, −J` while
//! accelerating, a cruise, `−J, 0, +J` while decelerating (Biagiotti & Melchiorri,
//! *Trajectory Planning for Automatic Machines and Robots*, 2008, §3.4, the case
//! with zero boundary velocity). Not in the textbook; an addition to its §6.1 laws.
//!
//! Minimal time within `|q̇| ≤ v`, `|q̈| ≤ a`, `|jerk| ≤ j`, `D = |q_K − q_H|`:
//! - jerk phase `T_j = a/j` and acceleration phase `T_a = T_j + v/a` when `v j ≥ a²`,
//!   else `T_j = sqrt(v/j)`, `T_a = 2 T_j`; cruise `T_v = D/v − T_a` if ≥ 0;
//! - otherwise no cruise: with `D ≥ 2a³/j²`, `T_j = a/j`,
//!   `T_a = (T_j + sqrt(T_j² + 4D/a))/2`; else `T_j = (D/(2j))^(1/3)`, `T_a = 2T_j`.
//!
//! `T = 2T_a + T_v`. A move stretched in time by k (for synchronisation) keeps its
//! shape: velocity scales 1/k, acceleration 1/k², jerk 1/k³, so it stays in limits.

use crate::error::{input, Result};

/// One axis of a jerk-limited move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DoubleSAxis {
    pub q0: f64,
    pub q1: f64,
    /// Jerk magnitude of the unstretched profile.
    pub jerk: f64,
    /// Jerk phase, acceleration phase, cruise (s, unstretched).
    pub tj: f64,
    pub ta: f64,
    pub tv: f64,
    /// Time stretch factor (≥ 1 for synchronised axes).
    pub stretch: f64,
}

impl DoubleSAxis {
    /// Minimal-time profile within the limits; `axis` names it in messages.
    pub fn minimal_time(
        q0: f64,
        q1: f64,
        v: f64,
        a: f64,
        j: f64,
        axis: usize,
    ) -> Result<DoubleSAxis> {
        for (name, x) in [("vmax", v), ("amax", a), ("jmax", j)] {
            if !(x.is_finite() && x > 0.0) {
                return Err(input(format!(
                    "axis {axis}: {name} = {x}, must be finite and > 0"
                )));
            }
        }
        if !(q0.is_finite() && q1.is_finite()) {
            return Err(input(format!(
                "axis {axis}: q0 = {q0}, q1 = {q1}, must be finite"
            )));
        }
        let d = (q1 - q0).abs();
        if d == 0.0 {
            return Ok(DoubleSAxis {
                q0,
                q1,
                jerk: j,
                tj: 0.0,
                ta: 0.0,
                tv: 0.0,
                stretch: 1.0,
            });
        }
        let (mut tj, mut ta) = if v * j >= a * a {
            (a / j, a / j + v / a)
        } else {
            ((v / j).sqrt(), 2.0 * (v / j).sqrt())
        };
        let mut tv = d / v - ta;
        if tv < 0.0 {
            tv = 0.0;
            if d >= 2.0 * a * a * a / (j * j) {
                tj = a / j;
                ta = 0.5 * (tj + (tj * tj + 4.0 * d / a).sqrt());
            } else {
                tj = (d / (2.0 * j)).cbrt();
                ta = 2.0 * tj;
            }
        }
        Ok(DoubleSAxis {
            q0,
            q1,
            jerk: j,
            tj,
            ta,
            tv,
            stretch: 1.0,
        })
    }

    /// Total time (s), stretched.
    pub fn duration(&self) -> f64 {
        self.stretch * (2.0 * self.ta + self.tv)
    }

    /// Phases `(duration, jerk)` of the unstretched profile, unit sign.
    fn phases(&self) -> [(f64, f64); 7] {
        let (tj, tc) = (self.tj, (self.ta - 2.0 * self.tj).max(0.0));
        let j = self.jerk;
        [
            (tj, j),
            (tc, 0.0),
            (tj, -j),
            (self.tv, 0.0),
            (tj, -j),
            (tc, 0.0),
            (tj, j),
        ]
    }

    /// `[q, q̇, q̈, jerk]` at `t` (clamped to `[0, T]`).
    pub fn eval(&self, t: f64) -> [f64; 4] {
        let total = 2.0 * self.ta + self.tv;
        if total == 0.0 || t <= 0.0 {
            return [self.q0, 0.0, 0.0, 0.0];
        }
        let k = self.stretch;
        let mut tau = (t / k).min(total);
        if t / k >= total {
            return [self.q1, 0.0, 0.0, 0.0];
        }
        let sign = if self.q1 >= self.q0 { 1.0 } else { -1.0 };
        let (mut p, mut v, mut a) = (0.0, 0.0, 0.0);
        for (i, (dur, j)) in self.phases().into_iter().enumerate() {
            if tau <= dur || i == 6 {
                let x = tau.min(dur);
                let pp = p + v * x + 0.5 * a * x * x + j * x * x * x / 6.0;
                let vv = v + a * x + 0.5 * j * x * x;
                let aa = a + j * x;
                return [
                    self.q0 + sign * pp,
                    sign * vv / k,
                    sign * aa / (k * k),
                    sign * j / (k * k * k),
                ];
            }
            p += v * dur + 0.5 * a * dur * dur + j * dur * dur * dur / 6.0;
            v += a * dur + 0.5 * j * dur * dur;
            a += j * dur;
            tau -= dur;
        }
        [self.q1, 0.0, 0.0, 0.0]
    }
}

/// A synchronised jerk-limited move: each axis's minimal time, the slowest sets
/// `T`, every other axis is its own minimal profile stretched in time to `T`.
#[derive(Debug, Clone, PartialEq)]
pub struct DoubleSMove {
    pub axes: Vec<DoubleSAxis>,
    pub duration: f64,
}

impl DoubleSMove {
    pub fn minimal_time(
        q0: &[f64],
        q1: &[f64],
        v: &[f64],
        a: &[f64],
        j: &[f64],
    ) -> Result<DoubleSMove> {
        let n = q0.len();
        for (name, len) in [
            ("q1", q1.len()),
            ("vmax", v.len()),
            ("amax", a.len()),
            ("jmax", j.len()),
        ] {
            if len != n {
                return Err(input(format!("{name} has {len} values, q0 has {n}")));
            }
        }
        let mut axes = (0..n)
            .map(|i| DoubleSAxis::minimal_time(q0[i], q1[i], v[i], a[i], j[i], i))
            .collect::<Result<Vec<_>>>()?;
        let t = axes.iter().map(DoubleSAxis::duration).fold(0.0, f64::max);
        for ax in &mut axes {
            let own = ax.duration();
            if own > 0.0 {
                ax.stretch = t / own;
            }
        }
        Ok(DoubleSMove { axes, duration: t })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_hold_and_bind() {
        // three regimes: cruise, a reached without cruise, a not reached
        for (d, v, a, j) in [
            (2.0, 1.0, 2.0, 10.0),
            (0.5, 3.0, 2.0, 10.0),
            (0.01, 3.0, 2.0, 10.0),
        ] {
            let ax = DoubleSAxis::minimal_time(0.3, 0.3 + d, v, a, j, 0).unwrap();
            let tt = ax.duration();
            let (mut mv, mut ma, mut mj) = (0.0f64, 0.0f64, 0.0f64);
            for i in 0..=20000 {
                let e = ax.eval(tt * i as f64 / 20000.0);
                mv = mv.max(e[1].abs());
                ma = ma.max(e[2].abs());
                mj = mj.max(e[3].abs());
            }
            assert!(mv <= v * (1.0 + 1e-12) && ma <= a * (1.0 + 1e-12) && mj <= j * (1.0 + 1e-12));
            let end = ax.eval(tt * (1.0 - 1e-12));
            assert!((end[0] - (0.3 + d)).abs() < 1e-9, "{end:?}");
            // the binding limit is met (velocity, acceleration or jerk)
            let bind = (mv / v).max(ma / a).max(mj / j);
            assert!(bind > 1.0 - 1e-3, "{bind}");
        }
    }

    #[test]
    fn sync_stretches_others() {
        let m = DoubleSMove::minimal_time(
            &[0.0, 0.0],
            &[2.0, -0.5],
            &[1.0, 1.0],
            &[2.0, 2.0],
            &[10.0, 10.0],
        )
        .unwrap();
        for ax in &m.axes {
            assert!((ax.duration() - m.duration).abs() < 1e-12);
        }
        let e = m.axes[1].eval(m.duration);
        assert!((e[0] + 0.5).abs() < 1e-12);
    }
}
