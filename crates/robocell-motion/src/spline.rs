//! One general solver for multi-segment polynomial joint splines (textbook §15.2–15.4),
//! and the named families as presets.
//!
//! Segment `m` (0-based, `M` segments) spans `[t_m, t_{m+1}]`, duration `h_m`, and is
//! written in normalised time `τ = (t − t_m)/h_m ∈ [0, 1]` as in the textbook:
//! `q_m(τ) = Σ_k a_{m,k} τ^k` (the textbook letters a, b, c, d, e … are segments
//! 0, 1, 2, 3, 4 …). Every condition is imposed in REAL time: the r-th time
//! derivative is `h_m^(−r) d^r q_m / dτ^r`. (The textbook, §15.3, equates dq/dτ across
//! a join, right only for equal durations; the regression test
//! `unequal_durations_are_c2_in_real_time` keeps this honest.)
//!
//! Conditions, in this order (each one row of the linear system, the same matrix
//! for every joint, so it is factored once and solved with one right-hand side per
//! joint):
//! - start: `q(t_0) = q_H`, and where given `q̇(t_0)`, `q̈(t_0)`;
//! - each interior knot j: prescribed → `q_{j−1}(1) = q_j`, `q_j(0) = q_j`;
//!   free → `q_{j−1}(1) = q_j(0)`; always `q̇`, `q̈` continuous;
//! - via points inside a segment: `q_m(τ_v) = q_v` (the single 7th-degree polynomial
//!   through four points is one segment with two via points);
//! - end: `q(t_M) = q_K`, and where given `q̇(t_M)`, `q̈(t_M)`.
//!
//! Unknowns: `Σ (d_m + 1)`. The counts are compared before solving; a singular
//! system is diagnosed by finding the first condition linearly dependent on the
//! earlier ones.

use nalgebra::DMatrix;

/// Most segments of one spline: the coefficients are solved as one dense system
/// (about (5·segments)² numbers), 1000 segments take 200 MB (docs/limits.md).
pub const MAX_SEGMENTS: usize = 1000;
/// Highest polynomial degree of a segment.
pub const MAX_DEGREE: usize = 15;
/// Largest knot time magnitude, s.
pub const MAX_TIME_S: f64 = 1e9;

/// Refuse a spline whose dense system would be too large, before it is allocated.
fn check_size(degrees: &[usize]) -> Result<()> {
    if let Some((i, d)) = degrees.iter().enumerate().find(|(_, d)| **d > MAX_DEGREE) {
        return Err(input(format!(
            "degrees[{i}] = {d}; the highest degree is {MAX_DEGREE}"
        )));
    }
    let m = degrees.len();
    if m > MAX_SEGMENTS {
        let nu: usize = degrees.iter().map(|d| d + 1).sum();
        return Err(input(format!(
            "{m} segments ({} knots) would need a dense {nu} × {nu} system ({} MB); \
             the limit is {MAX_SEGMENTS} segments",
            m + 1,
            nu.saturating_mul(nu).saturating_mul(8) / 1_000_000
        )));
    }
    Ok(())
}

use crate::error::{input, MotionError, Result};
use crate::poly;

/// A point the polynomial of the segment containing `time` must pass through.
#[derive(Debug, Clone, PartialEq)]
pub struct Via {
    /// Time (s), strictly inside a segment.
    pub time: f64,
    /// Joint values, one per joint.
    pub q: Vec<f64>,
}

/// Everything that defines a spline; [`Spline::plan`] solves it.
#[derive(Debug, Clone, PartialEq)]
pub struct SplineSpec {
    /// Knot times `t_0 < t_1 < … < t_M` (s).
    pub times: Vec<f64>,
    /// Polynomial degree of each of the `M` segments.
    pub degrees: Vec<usize>,
    /// Joint values at each knot (`M + 1` entries); `None` = free interior knot.
    pub knots: Vec<Option<Vec<f64>>>,
    /// Boundary velocity/acceleration at start and end (`None` = not imposed).
    pub start_qd: Option<Vec<f64>>,
    pub start_qdd: Option<Vec<f64>>,
    pub end_qd: Option<Vec<f64>>,
    pub end_qdd: Option<Vec<f64>>,
    /// Pass-through points inside segments.
    pub via: Vec<Via>,
}

/// One row of the system, for counts and messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Cond {
    Start(usize),
    End(usize),
    Left(usize),
    Right(usize),
    Cont(usize, usize),
    Via(usize),
}

const DERIV: [&str; 3] = ["position", "velocity", "acceleration"];

impl Cond {
    fn describe(self, spec: &SplineSpec) -> String {
        let m = spec.degrees.len();
        match self {
            Cond::Start(r) => format!("{} at the start (knot 0, t = {})", DERIV[r], spec.times[0]),
            Cond::End(r) => format!("{} at the end (knot {m}, t = {})", DERIV[r], spec.times[m]),
            Cond::Left(j) => format!("prescribed position at knot {j} (end of segment {})", j - 1),
            Cond::Right(j) => format!("prescribed position at knot {j} (start of segment {j})"),
            Cond::Cont(j, r) => format!("{} continuity at knot {j}", DERIV[r]),
            Cond::Via(v) => format!("via point {v} (t = {})", spec.via[v].time),
        }
    }
}

impl SplineSpec {
    /// Number of joints, from the first knot.
    pub fn n_joints(&self) -> usize {
        self.knots
            .first()
            .and_then(|k| k.as_ref())
            .map_or(0, Vec::len)
    }

    /// Check shapes, finiteness, sizes and ordering; names the offending entry.
    pub fn validate(&self) -> Result<()> {
        let m = self.degrees.len();
        if m == 0 {
            return Err(input(
                "a spline needs at least one segment (degrees is empty)",
            ));
        }
        check_size(&self.degrees)?;
        if self.times.len() != m + 1 {
            return Err(input(format!(
                "times has {} values, {m} segments need {} knot times",
                self.times.len(),
                m + 1
            )));
        }
        if self.knots.len() != m + 1 {
            return Err(input(format!(
                "knots has {} entries, {m} segments need {}",
                self.knots.len(),
                m + 1
            )));
        }
        for (i, t) in self.times.iter().enumerate() {
            if !t.is_finite() {
                return Err(input(format!("times[{i}] is {t}, must be finite")));
            }
            if t.abs() > MAX_TIME_S {
                return Err(input(format!(
                    "times[{i}] = {t:e} s is beyond ±{MAX_TIME_S:e} s (about 32 years); \
                     knot times are seconds of one motion"
                )));
            }
            if i > 0 && *t <= self.times[i - 1] {
                return Err(input(format!(
                    "times must increase strictly: times[{i}] = {t} ≤ times[{}] = {}",
                    i - 1,
                    self.times[i - 1]
                )));
            }
        }
        let n = self.n_joints();
        if self.knots[0].is_none() || self.knots[m].is_none() {
            return Err(input(
                "the first and last knots must be prescribed (q_H and q_K)",
            ));
        }
        if n == 0 {
            return Err(input("knot 0 has no joint values"));
        }
        let check = |v: &[f64], what: String| -> Result<()> {
            if v.len() != n {
                return Err(input(format!(
                    "{what} has {} values, knot 0 has {n} joints",
                    v.len()
                )));
            }
            if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                return Err(input(format!("{what}[{i}] is {}, must be finite", v[i])));
            }
            Ok(())
        };
        for (j, k) in self.knots.iter().enumerate() {
            if let Some(k) = k {
                check(k, format!("knots[{j}]"))?;
            }
        }
        for (name, v) in [
            ("start qd", &self.start_qd),
            ("start qdd", &self.start_qdd),
            ("end qd", &self.end_qd),
            ("end qdd", &self.end_qdd),
        ] {
            if let Some(v) = v {
                check(v, name.to_string())?;
            }
        }
        for (i, v) in self.via.iter().enumerate() {
            check(&v.q, format!("via[{i}].q"))?;
            let inside = self
                .times
                .windows(2)
                .any(|w| v.time > w[0] && v.time < w[1]);
            if !inside {
                return Err(input(format!(
                    "via[{i}].time = {} is not strictly inside a segment (knots {:?})",
                    v.time, self.times
                )));
            }
        }
        Ok(())
    }

    fn conditions(&self) -> Vec<Cond> {
        let m = self.degrees.len();
        let mut c = vec![Cond::Start(0)];
        if self.start_qd.is_some() {
            c.push(Cond::Start(1));
        }
        if self.start_qdd.is_some() {
            c.push(Cond::Start(2));
        }
        for j in 1..m {
            if self.knots[j].is_some() {
                c.push(Cond::Left(j));
                c.push(Cond::Right(j));
            } else {
                c.push(Cond::Cont(j, 0));
            }
            c.push(Cond::Cont(j, 1));
            c.push(Cond::Cont(j, 2));
        }
        c.extend((0..self.via.len()).map(Cond::Via));
        c.push(Cond::End(0));
        if self.end_qd.is_some() {
            c.push(Cond::End(1));
        }
        if self.end_qdd.is_some() {
            c.push(Cond::End(2));
        }
        c
    }

    /// `(conditions, coefficients)`: the counts compared before solving.
    pub fn counts(&self) -> (usize, usize) {
        (
            self.conditions().len(),
            self.degrees.iter().map(|d| d + 1).sum(),
        )
    }

    /// Times scaled about `t_0` by `k` (durations × k).
    pub fn time_scaled(&self, k: f64) -> SplineSpec {
        let t0 = self.times[0];
        let mut s = self.clone();
        s.times.iter_mut().for_each(|t| *t = t0 + k * (*t - t0));
        s.via
            .iter_mut()
            .for_each(|v| v.time = t0 + k * (v.time - t0));
        s
    }

    /// True when no boundary derivative is non-zero (uniform time scaling is then exact).
    pub fn homogeneous(&self) -> bool {
        [&self.start_qd, &self.start_qdd, &self.end_qd, &self.end_qdd]
            .iter()
            .all(|v| v.as_ref().is_none_or(|v| v.iter().all(|x| *x == 0.0)))
    }
}

/// A solved spline: coefficients of every segment and joint.
#[derive(Debug, Clone, PartialEq)]
pub struct Spline {
    spec: SplineSpec,
    n: usize,
    offsets: Vec<usize>,
    /// `[(offset_m + k) * n + joint]`, normalised time.
    coef_norm: Vec<f64>,
    /// Same layout, real local time `s = t − t_m`: `c_k = a_k / h_m^k`.
    coef_real: Vec<f64>,
}

impl Spline {
    /// Solve the spline of `spec` (validates first).
    pub fn plan(spec: SplineSpec) -> Result<Spline> {
        spec.validate()?;
        let conds = spec.conditions();
        let (nc, nu) = (
            conds.len(),
            spec.degrees.iter().map(|d| d + 1).sum::<usize>(),
        );
        if nc != nu {
            return Err(count_error(&spec, nc, nu));
        }
        let n = spec.n_joints();
        let m = spec.degrees.len();
        let mut offsets = Vec::with_capacity(m + 1);
        let mut o = 0;
        for d in &spec.degrees {
            offsets.push(o);
            o += d + 1;
        }
        offsets.push(o);
        let (mut a, mut b) = build_system(&spec, &conds, &offsets);
        if !solve_in_place(&mut a, &mut b, nu, n) {
            let (a, _) = build_system(&spec, &conds, &offsets);
            return Err(singular_error(
                &spec,
                &conds,
                &DMatrix::from_row_slice(nu, nu, &a),
            ));
        }
        // b now holds the normalised coefficients, layout [(offset_m + k) * n + joint]
        let coef_norm = b;
        let mut coef_real = coef_norm.clone();
        #[allow(clippy::needless_range_loop)]
        for seg in 0..m {
            let inv_h = 1.0 / (spec.times[seg + 1] - spec.times[seg]);
            let mut scale = 1.0;
            for k in 0..=spec.degrees[seg] {
                let row = (offsets[seg] + k) * n;
                for v in &mut coef_real[row..row + n] {
                    *v *= scale;
                }
                scale *= inv_h;
            }
        }
        Ok(Spline {
            spec,
            n,
            offsets,
            coef_norm,
            coef_real,
        })
    }

    /// The spec this spline solves.
    pub fn spec(&self) -> &SplineSpec {
        &self.spec
    }

    /// Number of joints.
    pub fn n_joints(&self) -> usize {
        self.n
    }

    /// Number of segments.
    pub fn n_segments(&self) -> usize {
        self.spec.degrees.len()
    }

    /// Knot times.
    pub fn times(&self) -> &[f64] {
        &self.spec.times
    }

    /// Total duration `t_M − t_0` (s).
    pub fn duration(&self) -> f64 {
        self.spec.times[self.spec.times.len() - 1] - self.spec.times[0]
    }

    /// Coefficients of `segment` and `joint`, lowest power first, in normalised
    /// time τ (`normalised`) or in real local time `s = t − t_segment`.
    pub fn coefficients(&self, segment: usize, joint: usize, normalised: bool) -> Vec<f64> {
        let src = if normalised {
            &self.coef_norm
        } else {
            &self.coef_real
        };
        (self.offsets[segment]..self.offsets[segment + 1])
            .map(|i| src[i * self.n + joint])
            .collect()
    }

    /// Segment index containing `t` (clamped to the first/last segment).
    pub fn segment_at(&self, t: f64) -> usize {
        let m = self.n_segments();
        self.spec.times[1..m].partition_point(|&x| x <= t)
    }

    /// `q, q̇, q̈, jerk` of every joint at `t` into `out[order][joint]`-like slices
    /// (`q`, `qd`, `qdd`, `jerk` each of length n_joints). `t` is clamped to the span.
    pub fn eval_into(
        &self,
        t: f64,
        q: &mut [f64],
        qd: &mut [f64],
        qdd: &mut [f64],
        jerk: &mut [f64],
    ) {
        let t = t.clamp(
            self.spec.times[0],
            self.spec.times[self.spec.times.len() - 1],
        );
        let seg = self.segment_at(t);
        let s = t - self.spec.times[seg];
        let (lo, hi) = (self.offsets[seg], self.offsets[seg + 1]);
        let n = self.n;
        let (q, qd, qdd, jerk) = (&mut q[..n], &mut qd[..n], &mut qdd[..n], &mut jerk[..n]);
        q.fill(0.0);
        qd.fill(0.0);
        qdd.fill(0.0);
        jerk.fill(0.0);
        // Horner for the value and three derivatives, vectorised across joints.
        for i in (lo..hi).rev() {
            let c = &self.coef_real[i * n..i * n + n];
            for j in 0..n {
                jerk[j] = jerk[j] * s + 3.0 * qdd[j];
                qdd[j] = qdd[j] * s + 2.0 * qd[j];
                qd[j] = qd[j] * s + q[j];
                q[j] = q[j] * s + c[j];
            }
        }
    }

    /// Column-major samples for many times: `out[r][j * t.len() + i]` is the r-th time
    /// derivative of joint j at `t[i]` (r < `out.len()` ≤ 4; times clamped to the span).
    /// Runs of consecutive times in one segment are evaluated together, four samples
    /// at a time with independent Horner chains, and written in order (no zero fill),
    /// so sorted times vectorise well.
    pub fn sample_columns(&self, t: &[f64], out: &mut [Vec<f64>]) {
        let nt = t.len();
        let n = self.n;
        let m = self.n_segments();
        let orders = out.len().min(4);
        for o in out.iter_mut() {
            o.clear();
            o.reserve(nt * n);
        }
        let (t_lo, t_hi) = (self.spec.times[0], self.spec.times[m]);
        let mut s = Vec::with_capacity(nt);
        let mut runs: Vec<(usize, usize, usize)> = Vec::new();
        let mut i = 0;
        while i < nt {
            let seg = self.segment_at(t[i].clamp(t_lo, t_hi));
            let (a, b) = (self.spec.times[seg], self.spec.times[seg + 1]);
            let start = i;
            while i < nt {
                let x = t[i].clamp(t_lo, t_hi);
                if !((seg == 0 || x >= a) && (seg == m - 1 || x < b)) {
                    break;
                }
                s.push(x - a);
                i += 1;
            }
            runs.push((seg, start, i));
        }
        let mut c = Vec::with_capacity(16);
        for j in 0..n {
            for &(seg, i0, i1) in &runs {
                c.clear();
                c.extend(
                    (self.offsets[seg]..self.offsets[seg + 1]).map(|k| self.coef_real[k * n + j]),
                );
                let ss = &s[i0..i1];
                match orders {
                    1 => push_chunks::<1>(&c, ss, out),
                    2 => push_chunks::<2>(&c, ss, out),
                    3 => push_chunks::<3>(&c, ss, out),
                    4 => push_chunks::<4>(&c, ss, out),
                    _ => {}
                }
            }
        }
    }

    /// Convenience: `[q, q̇, q̈, jerk]` at `t`, each a vector over joints.
    pub fn eval(&self, t: f64) -> [Vec<f64>; 4] {
        let n = self.n;
        let (mut a, mut b, mut c, mut d) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        self.eval_into(t, &mut a, &mut b, &mut c, &mut d);
        [a, b, c, d]
    }
}

/// Values and the first `R − 1` derivatives of polynomial `c` at local times `ss`,
/// appended to `out[0..R]`; four samples per step with independent chains.
fn push_chunks<const R: usize>(c: &[f64], ss: &[f64], out: &mut [Vec<f64>]) {
    let mut k = 0;
    while k < ss.len() {
        let len = (ss.len() - k).min(4);
        let mut x = [0.0f64; 4];
        x[..len].copy_from_slice(&ss[k..k + len]);
        let mut p = [[0.0f64; 4]; R];
        for &ck in c.iter().rev() {
            for r in (1..R).rev() {
                let f = r as f64;
                for l in 0..4 {
                    p[r][l] = p[r][l] * x[l] + f * p[r - 1][l];
                }
            }
            for l in 0..4 {
                p[0][l] = p[0][l] * x[l] + ck;
            }
        }
        for (o, pr) in out.iter_mut().zip(p.iter()) {
            o.extend_from_slice(&pr[..len]);
        }
        k += len;
    }
}

/// The linear system, row-major: `a` is nu × nu, `b` is nu × n_joints.
fn build_system(spec: &SplineSpec, conds: &[Cond], offsets: &[usize]) -> (Vec<f64>, Vec<f64>) {
    let nu = offsets[offsets.len() - 1];
    let n = spec.n_joints();
    let m = spec.degrees.len();
    let mut a = vec![0.0; nu * nu];
    let mut b = vec![0.0; nu * n];
    // `sign · d^r q_seg/dt^r` at τ ∈ {0, 1, τ_via} into a row.
    let put = |a: &mut [f64], row: usize, seg: usize, r: usize, tau: f64, sign: f64| {
        let h = spec.times[seg + 1] - spec.times[seg];
        let inv = sign / h.powi(r as i32);
        let base = row * nu + offsets[seg];
        if r > spec.degrees[seg] {
            // the derivative of a lower-degree polynomial is identically zero
        } else if tau == 0.0 {
            a[base + r] += poly::falling(r, r) * inv;
        } else if tau == 1.0 {
            for k in r..=spec.degrees[seg] {
                a[base + k] += poly::falling(k, r) * inv;
            }
        } else {
            for k in r..=spec.degrees[seg] {
                a[base + k] += poly::falling(k, r) * tau.powi((k - r) as i32) * inv;
            }
        }
    };
    let set_rhs = |b: &mut [f64], row: usize, v: Option<&Vec<f64>>| {
        if let Some(v) = v {
            b[row * n..row * n + n].copy_from_slice(&v[..n]);
        }
    };
    for (row, c) in conds.iter().enumerate() {
        match *c {
            Cond::Start(r) => {
                put(&mut a, row, 0, r, 0.0, 1.0);
                let v = [&spec.knots[0], &spec.start_qd, &spec.start_qdd][r];
                set_rhs(&mut b, row, v.as_ref());
            }
            Cond::End(r) => {
                put(&mut a, row, m - 1, r, 1.0, 1.0);
                let v = [&spec.knots[m], &spec.end_qd, &spec.end_qdd][r];
                set_rhs(&mut b, row, v.as_ref());
            }
            Cond::Left(j) => {
                put(&mut a, row, j - 1, 0, 1.0, 1.0);
                set_rhs(&mut b, row, spec.knots[j].as_ref());
            }
            Cond::Right(j) => {
                put(&mut a, row, j, 0, 0.0, 1.0);
                set_rhs(&mut b, row, spec.knots[j].as_ref());
            }
            Cond::Cont(j, r) => {
                put(&mut a, row, j - 1, r, 1.0, 1.0);
                put(&mut a, row, j, r, 0.0, -1.0);
            }
            Cond::Via(v) => {
                let t = spec.via[v].time;
                let seg = spec
                    .times
                    .partition_point(|&x| x <= t)
                    .saturating_sub(1)
                    .min(m - 1);
                let h = spec.times[seg + 1] - spec.times[seg];
                put(&mut a, row, seg, 0, (t - spec.times[seg]) / h, 1.0);
                set_rhs(&mut b, row, Some(&spec.via[v].q));
            }
        }
    }
    (a, b)
}

/// Gaussian elimination with scaled partial pivoting on `[a | b]` (row-major,
/// `a` nu × nu, `b` nu × nrhs); leaves the solution in `b`. Zero multipliers are
/// skipped, so the block-banded spline systems cost little more than a band
/// solver. Returns false when a pivot is below 1e-12 of its row's scale.
fn solve_in_place(a: &mut [f64], b: &mut [f64], nu: usize, nrhs: usize) -> bool {
    let mut scale: Vec<f64> = (0..nu)
        .map(|r| {
            a[r * nu..(r + 1) * nu]
                .iter()
                .fold(0.0, |m: f64, x| m.max(x.abs()))
        })
        .collect();
    if scale.contains(&0.0) {
        return false;
    }
    for col in 0..nu {
        let mut p = col;
        let mut best = 0.0;
        for r in col..nu {
            let v = a[r * nu + col].abs() / scale[r];
            if v > best {
                best = v;
                p = r;
            }
        }
        if best <= 1e-12 {
            return false;
        }
        if p != col {
            for c in 0..nu {
                a.swap(p * nu + c, col * nu + c);
            }
            for c in 0..nrhs {
                b.swap(p * nrhs + c, col * nrhs + c);
            }
            scale.swap(p, col);
        }
        let piv = a[col * nu + col];
        // last non-zero column of the pivot row (rows are block-banded)
        let last = (col..nu)
            .rev()
            .find(|&c| a[col * nu + c] != 0.0)
            .unwrap_or(col);
        for r in col + 1..nu {
            let f = a[r * nu + col];
            if f == 0.0 {
                continue;
            }
            let f = f / piv;
            a[r * nu + col] = 0.0;
            for c in col + 1..=last {
                a[r * nu + c] -= f * a[col * nu + c];
            }
            for c in 0..nrhs {
                b[r * nrhs + c] -= f * b[col * nrhs + c];
            }
        }
    }
    for col in (0..nu).rev() {
        let piv = a[col * nu + col];
        for c in 0..nrhs {
            let mut acc = b[col * nrhs + c];
            for k in col + 1..nu {
                let akk = a[col * nu + k];
                if akk != 0.0 {
                    acc -= akk * b[k * nrhs + c];
                }
            }
            b[col * nrhs + c] = acc / piv;
        }
    }
    true
}

fn count_error(spec: &SplineSpec, nc: usize, nu: usize) -> MotionError {
    let degs: Vec<String> = spec.degrees.iter().map(usize::to_string).collect();
    let free = spec.knots.iter().filter(|k| k.is_none()).count();
    let fix = if nc > nu {
        format!(
            "raise the degree sum by {} (e.g. segment 0 from {} to {})",
            nc - nu,
            spec.degrees[0],
            spec.degrees[0] + nc - nu
        )
    } else {
        format!(
            "lower the degree sum by {} or prescribe {} more condition(s) (a free knot's position, a boundary velocity/acceleration)",
            nu - nc,
            nu - nc
        )
    };
    MotionError::System(format!(
        "spline {}: {nc} conditions but {nu} coefficients ({} segments of degrees {}, {} free interior knot(s)); {fix}",
        degs.join("-"),
        spec.degrees.len(),
        degs.join("+"),
        free
    ))
}

fn singular_error(spec: &SplineSpec, conds: &[Cond], a: &DMatrix<f64>) -> MotionError {
    // First row (in condition order) dependent on the rows before it: Gram–Schmidt.
    let nu = a.ncols();
    let mut basis: Vec<Vec<f64>> = Vec::new();
    for (i, c) in conds.iter().enumerate() {
        let mut r: Vec<f64> = (0..nu).map(|k| a[(i, k)]).collect();
        let norm0 = r.iter().map(|x| x * x).sum::<f64>().sqrt();
        for _ in 0..2 {
            for bvec in &basis {
                let dot: f64 = r.iter().zip(bvec).map(|(x, y)| x * y).sum();
                r.iter_mut().zip(bvec).for_each(|(x, y)| *x -= dot * y);
            }
        }
        let norm = r.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm <= 1e-10 * norm0.max(1e-300) {
            let degs: Vec<String> = spec.degrees.iter().map(usize::to_string).collect();
            let seg = (0..spec.degrees.len())
                .rev()
                .find(|&m| (0..=spec.degrees[m]).any(|k| a[(i, k + offset(spec, m))] != 0.0))
                .unwrap_or(0);
            return MotionError::System(format!(
                "spline {}: the system is singular: the {} is implied by the conditions before it; \
                 segment {seg} (degree {}) cannot meet all its conditions: raise its degree and lower \
                 another segment's (or prescribe/free a knot)",
                degs.join("-"),
                c.describe(spec),
                spec.degrees[seg]
            ));
        }
        r.iter_mut().for_each(|x| *x /= norm);
        basis.push(r);
    }
    MotionError::System("the spline system is numerically singular (knot times too close?)".into())
}

fn offset(spec: &SplineSpec, m: usize) -> usize {
    spec.degrees[..m].iter().map(|d| d + 1).sum()
}

/// Degrees of the free-interior M-segment family (§15.4 first case): knots 1 and
/// M−1 prescribed (A_Y, A_П), the others free; degree sum `5 + 2M`, all 3 where
/// possible, adjusted by ±1 from the ends inwards.
pub fn free_interior_degrees(m: usize) -> Vec<usize> {
    let mut d = vec![3usize; m];
    let target = 5 + 2 * m;
    let mut sum = 3 * m;
    let mut i = 0;
    while sum < target {
        let idx = if i % 2 == 0 { 0 } else { m - 1 };
        d[idx] += 1;
        sum += 1;
        i += 1;
    }
    // lower every other interior segment to 2, from the middle outwards
    let mut order: Vec<usize> = (1..m.saturating_sub(1)).collect();
    order.sort_by_key(|&k| (k as isize * 2 - m as isize + 1).unsigned_abs());
    let mut pick = order
        .iter()
        .step_by(2)
        .chain(order.iter().skip(1).step_by(2));
    while sum > target {
        match pick.next() {
            Some(&k) => {
                d[k] -= 1;
                sum -= 1;
            }
            None => break,
        }
    }
    d
}

/// Degrees of the all-prescribed M-segment family (§15.4 second case):
/// `4-3-…-3-4` (sum `2 + 3M`); for one segment 5, for two 4-4.
pub fn through_points_degrees(m: usize) -> Vec<usize> {
    match m {
        0 => vec![],
        1 => vec![5],
        _ => {
            let mut d = vec![3; m];
            d[0] = 4;
            d[m - 1] = 4;
            d
        }
    }
}

/// Build the spec of a named family (zero boundary velocity and acceleration):
/// - `"7"`: one degree-7 polynomial; `times` = [t_H, t_Y, t_П, t_K], `points` 4 rows.
/// - `"4-3-4"`, `"3-5-3"`, `"5-2-4"`, `"4-2-5"`, any `"d-d-…-d"`: M segments;
///   `points` either M+1 rows (every knot prescribed) or 4 rows (A_H, A_Y, A_П, A_K:
///   knots 0, 1, M−1, M prescribed, the rest free — e.g. `"3-3-3-3-3"`).
/// - `"through"`: 4-3-…-3-4 through every knot (`points` = `times` rows).
/// - `"free"`: M = len(times)−1 segments, 4 points, interior free, degrees by
///   [`free_interior_degrees`].
pub fn family_spec(family: &str, times: &[f64], points: &[Vec<f64>]) -> Result<SplineSpec> {
    let n = points.first().map_or(0, Vec::len);
    let zeros = Some(vec![0.0; n]);
    let base = |times: Vec<f64>,
                degrees: Vec<usize>,
                knots: Vec<Option<Vec<f64>>>,
                via: Vec<Via>| SplineSpec {
        times,
        degrees,
        knots,
        start_qd: zeros.clone(),
        start_qdd: zeros.clone(),
        end_qd: zeros.clone(),
        end_qdd: zeros.clone(),
        via,
    };
    let fam = family.trim().to_ascii_lowercase();
    if fam == "7" || fam == "single7" || fam == "single-7" {
        if times.len() != 4 || points.len() != 4 {
            return Err(input(format!(
                "family 7 needs 4 times and 4 points (A_H, A_Y, A_П, A_K), got {} times and {} points",
                times.len(),
                points.len()
            )));
        }
        let via = vec![
            Via {
                time: times[1],
                q: points[1].clone(),
            },
            Via {
                time: times[2],
                q: points[2].clone(),
            },
        ];
        return Ok(base(
            vec![times[0], times[3]],
            vec![7],
            vec![Some(points[0].clone()), Some(points[3].clone())],
            via,
        ));
    }
    if times.len() < 2 {
        return Err(input(format!(
            "times has {} values, a spline needs at least 2",
            times.len()
        )));
    }
    let m = times.len() - 1;
    let degrees = match fam.as_str() {
        "through" => through_points_degrees(m),
        "free" => free_interior_degrees(m),
        _ => fam
            .split('-')
            .map(|s| {
                s.trim().parse::<usize>().map_err(|_| {
                    input(format!(
                        "family `{family}`: expected degrees like 4-3-4, or 7, through, free"
                    ))
                })
            })
            .collect::<Result<Vec<_>>>()?,
    };
    if degrees.len() != m {
        return Err(input(format!(
            "family `{family}` has {} segments, times has {} values (needs {})",
            degrees.len(),
            times.len(),
            degrees.len() + 1
        )));
    }
    let knots: Vec<Option<Vec<f64>>> = if points.len() == m + 1 {
        points.iter().map(|p| Some(p.clone())).collect()
    } else if points.len() == 4 && m >= 3 {
        (0..=m)
            .map(|j| match j {
                0 => Some(points[0].clone()),
                1 => Some(points[1].clone()),
                j if j == m - 1 => Some(points[2].clone()),
                j if j == m => Some(points[3].clone()),
                _ => None,
            })
            .collect()
    } else if m + 1 == 4 || m < 3 {
        return Err(input(format!(
            "family `{family}`: {} points given; expected {} (one per knot)",
            points.len(),
            m + 1
        )));
    } else {
        return Err(input(format!(
            "family `{family}`: {} points given; expected {} (every knot) or 4 (A_H, A_Y, A_П, A_K)",
            points.len(),
            m + 1
        )));
    };
    Ok(base(times.to_vec(), degrees, knots, Vec::new()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_and_messages() {
        let s = family_spec(
            "4-3-3",
            &[0.0, 1.0, 2.0, 3.0],
            &[vec![0.0], vec![1.0], vec![2.0], vec![3.0]],
        )
        .unwrap();
        assert_eq!(s.counts(), (14, 13));
        let e = Spline::plan(s).unwrap_err().to_string();
        assert!(e.contains("14 conditions but 13 coefficients"), "{e}");
        assert!(e.contains("raise the degree sum by 1"), "{e}");
    }

    #[test]
    fn free_degrees_sum() {
        for m in 3..12 {
            let d = free_interior_degrees(m);
            assert_eq!(d.iter().sum::<usize>(), 5 + 2 * m, "{d:?}");
        }
        assert_eq!(free_interior_degrees(5), vec![3, 3, 3, 3, 3]);
    }
}
