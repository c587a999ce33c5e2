//! The textbook's method of §8.3, as written, with the step rule it leaves open.
//!
//! - Criterion `R = Σ (a*_jr − a_jr(q))²` over the six super-diagonal elements
//!   a12, a13, a14, a23, a24, a34 of the target `T*` and of `T_0n(q)` (here the full
//!   world_from_tool pose, base and tool included).
//! - Penalties `F1,i = W1,i (q_i,min − q_i)` when `q_i < q_i,min` (else 0) and
//!   `F2,i = W2,i (q_i − q_i,max)` when `q_i > q_i,max` (else 0).
//! - Objective `Z = R + Σ F1,i + Σ F2,i`.
//! - Gradient steps on all coordinates at once,
//!   `q_i^{m+1} = q_i^m − h_i (Z(q^m + Δq_i e_i) − Z(q^m)) / Δq_i`
//!   (the textbook's forward difference; [`Difference::Central`] uses
//!   `(Z(q + Δq_i e_i) − Z(q − Δq_i e_i)) / 2Δq_i`, whose error is O(Δq²) instead of
//!   O(Δq): the forward difference moves the stationary point by about Δq/2).
//! - Stop when `|q_i^{m+1} − q_i^m| ≤ δ_i` for every i, or after `max_iterations`.
//!
//! The textbook fixes no step h_i. With a fixed h the iteration is a linear map near
//! the solution, `e ← (I − h·∇²Z) e`, which oscillates in a 2-cycle as soon as
//! h·λmax(∇²Z) > 2 — and stops millimetres from a reachable target. [`Step::Backtracking`]
//! (the default) keeps the textbook's direction −h∘∇Z but scales it by α ≤ 1, halving α
//! until the Armijo condition `Z(q + α d) ≤ Z(q) − c·α·Σ h_i (∂Z/∂q_i)²` (c = 10⁻⁴;
//! Nocedal & Wright, *Numerical Optimization*, §3.1) holds and doubling it (up to 1)
//! after each accepted step; it stops when no α ≥ 2⁻⁴⁰ decreases Z (the numerical
//! minimum of Z with this difference quotient). [`Step::Fixed`] is the textbook's
//! literal iteration, with its answer `0.5 (q^{m+1} + q^m)`.
//!
//! `converged` is true only when the search stopped by its own test (δ or no further
//! decrease) and `√R ≤ tolerance` at the answer. The criterion mixes lengths (m²) and
//! direction cosines, and the six elements do not fix the orientation on their own
//! (textbook §8.3); the result also gives the position residual |p* − p(q)| in metres. It is
//! what students are taught and is kept measurable here. Use [`super::ikine_lm`] for
//! production.

use serde::Serialize;

use crate::error::{check_q, CoreError};
use crate::kinematics::fkine_unchecked;
use crate::model::Robot;
use crate::spatial::Pose;

/// How each gradient step is scaled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Step {
    /// Armijo backtracking on Z along the textbook's direction −h∘∇Z (default).
    #[default]
    Backtracking,
    /// The textbook's literal step h_i (answer 0.5 (q^{m+1} + q^m)).
    Fixed,
}

/// Difference quotient of the partial derivatives ∂Z/∂q_i.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Difference {
    /// (Z(q + Δq_i e_i) − Z(q)) / Δq_i, as in the textbook (default).
    #[default]
    Forward,
    /// (Z(q + Δq_i e_i) − Z(q − Δq_i e_i)) / 2Δq_i.
    Central,
}

#[derive(Debug, Clone, PartialEq)]
pub struct PenaltyOptions {
    /// Step h_i per joint (one value = all joints).
    pub h: Vec<f64>,
    /// Increment Δq_i of the difference quotient (rad / m).
    pub dq: Vec<f64>,
    /// Stopping threshold δ_i on |q^{m+1} − q^m| (rad / m).
    pub delta: Vec<f64>,
    /// Penalty weights W1,i (below q_min) and W2,i (above q_max).
    pub w1: Vec<f64>,
    pub w2: Vec<f64>,
    pub max_iterations: usize,
    /// Step rule (the textbook fixes none).
    pub step: Step,
    /// Forward (textbook) or central differences.
    pub difference: Difference,
    /// `converged` needs √R ≤ tolerance at the answer (R in m² + squared cosines).
    pub tolerance: f64,
}

impl Default for PenaltyOptions {
    fn default() -> Self {
        PenaltyOptions {
            h: vec![0.5],
            dq: vec![1e-7],
            delta: vec![1e-10],
            w1: vec![10.0],
            w2: vec![10.0],
            max_iterations: 20_000,
            step: Step::Backtracking,
            difference: Difference::Forward,
            tolerance: 1e-6,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PenaltyResult {
    /// The answer (0.5 (q^{m+1} + q^m) with the fixed step).
    pub q: Vec<f64>,
    /// Gradient steps taken.
    pub iterations: usize,
    /// R at the answer.
    pub criterion: f64,
    /// Z at the answer.
    pub objective: f64,
    /// |p* − p(q)|: distance of the tool point from the target's, m.
    pub position_residual: f64,
    /// The search stopped by its own test and √R ≤ tolerance.
    pub converged: bool,
    /// Why the search stopped: "step below delta", "no further decrease",
    /// "iteration limit" — and, when √R is above the tolerance, by how much.
    pub reason: String,
    /// Evaluations of Z (the cost of the search).
    pub evaluations: usize,
}

fn expand(v: &[f64], n: usize, name: &str) -> Result<Vec<f64>, CoreError> {
    let out = match v.len() {
        1 => vec![v[0]; n],
        l if l == n => v.to_vec(),
        l => {
            return Err(CoreError::input(format!(
                "{name} has {l} values: give 1 or {n}"
            )))
        }
    };
    if out.iter().any(|x| !x.is_finite()) {
        return Err(CoreError::input(format!("{name} has non-finite values")));
    }
    Ok(out)
}

const ELEMENTS: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];

fn element(t: &Pose, (j, r): (usize, usize)) -> f64 {
    if r == 3 {
        t.p[j]
    } else {
        t.r[(j, r)]
    }
}

/// The criterion R of §8.3 at q.
pub fn criterion(robot: &Robot, target: &Pose, q: &[f64]) -> f64 {
    let t = fkine_unchecked(robot, q);
    ELEMENTS
        .iter()
        .map(|&e| (element(target, e) - element(&t, e)).powi(2))
        .sum()
}

fn objective(robot: &Robot, target: &Pose, q: &[f64], w1: &[f64], w2: &[f64]) -> f64 {
    let mut z = criterion(robot, target, q);
    for (i, j) in robot.joints.iter().enumerate() {
        let [lo, hi] = j.limits;
        if q[i] < lo {
            z += w1[i] * (lo - q[i]);
        }
        if q[i] > hi {
            z += w2[i] * (q[i] - hi);
        }
    }
    z
}

/// The checked, per-joint options of one solve.
struct Setup<'a> {
    robot: &'a Robot,
    target: &'a Pose,
    h: Vec<f64>,
    dq: Vec<f64>,
    delta: Vec<f64>,
    w1: Vec<f64>,
    w2: Vec<f64>,
    difference: Difference,
}

impl Setup<'_> {
    fn z(&self, q: &[f64], evaluations: &mut usize) -> f64 {
        *evaluations += 1;
        objective(self.robot, self.target, q, &self.w1, &self.w2)
    }

    /// ∂Z/∂q_i by the chosen difference quotient; `z` = Z(q).
    fn gradient(&self, q: &[f64], z: f64, grad: &mut [f64], evaluations: &mut usize) {
        let mut probe = q.to_vec();
        for i in 0..q.len() {
            probe[i] = q[i] + self.dq[i];
            let up = self.z(&probe, evaluations);
            grad[i] = match self.difference {
                Difference::Forward => (up - z) / self.dq[i],
                Difference::Central => {
                    probe[i] = q[i] - self.dq[i];
                    (up - self.z(&probe, evaluations)) / (2.0 * self.dq[i])
                }
            };
            probe[i] = q[i];
        }
    }
}

/// Armijo constant c and smallest step scale of the backtracking (module docs).
const ARMIJO_C: f64 = 1e-4;
const MIN_SCALE: f64 = 9.094947017729282e-13; // 2⁻⁴⁰

/// How a search ended, before the tolerance is checked.
#[derive(Clone, Copy, PartialEq)]
enum Stop {
    Delta,
    NoDecrease,
    Iterations,
}

fn diverged() -> CoreError {
    CoreError::input("the gradient steps diverged (non-finite q): reduce h")
}

/// The textbook's fixed step; returns the answer 0.5 (q^{m+1} + q^m).
fn search_fixed(
    s: &Setup,
    q0: &[f64],
    max_iterations: usize,
    ev: &mut usize,
) -> Result<(Vec<f64>, usize, Stop), CoreError> {
    let n = q0.len();
    let (mut q, mut next, mut grad) = (q0.to_vec(), q0.to_vec(), vec![0.0; n]);
    let mut it = 0;
    let mut stop = Stop::Iterations;
    while it < max_iterations {
        it += 1;
        let z = s.z(&q, ev);
        s.gradient(&q, z, &mut grad, ev);
        for i in 0..n {
            next[i] = q[i] - s.h[i] * grad[i];
        }
        if next.iter().any(|v| !v.is_finite()) {
            return Err(diverged());
        }
        if (0..n).all(|i| (next[i] - q[i]).abs() <= s.delta[i]) {
            stop = Stop::Delta;
            break;
        }
        std::mem::swap(&mut q, &mut next);
    }
    if it > 0 {
        // q^{k+1} = 0.5 (q^{m+1} + q^m): `q` and `next` hold the last two iterates.
        for i in 0..n {
            q[i] = 0.5 * (next[i] + q[i]);
        }
    }
    Ok((q, it, stop))
}

/// Armijo backtracking along d = −h∘∇Z; returns the last accepted iterate.
fn search_backtracking(
    s: &Setup,
    q0: &[f64],
    max_iterations: usize,
    ev: &mut usize,
) -> Result<(Vec<f64>, usize, Stop), CoreError> {
    let n = q0.len();
    let (mut q, mut trial, mut grad) = (q0.to_vec(), q0.to_vec(), vec![0.0; n]);
    let mut alpha = 1.0_f64;
    let mut z = s.z(&q, ev);
    for it in 1..=max_iterations {
        s.gradient(&q, z, &mut grad, ev);
        let slope: f64 = (0..n).map(|i| s.h[i] * grad[i] * grad[i]).sum();
        if !slope.is_finite() {
            return Err(diverged());
        }
        let accepted = loop {
            for i in 0..n {
                trial[i] = q[i] - alpha * s.h[i] * grad[i];
            }
            let zt = s.z(&trial, ev);
            if zt.is_finite() && zt <= z - ARMIJO_C * alpha * slope {
                break Some(zt);
            }
            alpha *= 0.5;
            if alpha < MIN_SCALE {
                break None;
            }
        };
        let Some(zt) = accepted else {
            return Ok((q, it, Stop::NoDecrease));
        };
        let small = (0..n).all(|i| (trial[i] - q[i]).abs() <= s.delta[i]);
        std::mem::swap(&mut q, &mut trial);
        z = zt;
        if small {
            return Ok((q, it, Stop::Delta));
        }
        alpha = (2.0 * alpha).min(1.0);
    }
    Ok((q, max_iterations, Stop::Iterations))
}

/// Solve `T_0n(q) = target` by the §8.3 penalty-gradient method from `q0`.
pub fn ikine_penalty(
    robot: &Robot,
    target: &Pose,
    q0: &[f64],
    opts: &PenaltyOptions,
) -> Result<PenaltyResult, CoreError> {
    let n = robot.n();
    check_q(q0, n, "q0")?;
    let s = Setup {
        robot,
        target,
        h: expand(&opts.h, n, "h")?,
        dq: expand(&opts.dq, n, "dq")?,
        delta: expand(&opts.delta, n, "delta")?,
        w1: expand(&opts.w1, n, "w1")?,
        w2: expand(&opts.w2, n, "w2")?,
        difference: opts.difference,
    };
    if s.dq.contains(&0.0) {
        return Err(CoreError::input(
            "dq (the increments Δq_i) must be non-zero",
        ));
    }
    if !(opts.tolerance.is_finite() && opts.tolerance > 0.0) {
        return Err(CoreError::input(format!(
            "tolerance = {} must be a finite number > 0",
            opts.tolerance
        )));
    }
    let mut evaluations = 0;
    let (q, iterations, stop) = match opts.step {
        Step::Fixed => search_fixed(&s, q0, opts.max_iterations, &mut evaluations)?,
        Step::Backtracking => search_backtracking(&s, q0, opts.max_iterations, &mut evaluations)?,
    };
    let criterion_value = criterion(robot, target, &q);
    let position_residual = (target.p - fkine_unchecked(robot, &q).p).norm();
    let within = criterion_value.sqrt() <= opts.tolerance;
    let how = match stop {
        Stop::Delta => "step below delta",
        Stop::NoDecrease => "no further decrease",
        Stop::Iterations => "iteration limit",
    };
    let reason = if within {
        how.to_string()
    } else {
        format!(
            "{how}, but √R = {:.3e} > tolerance {:.1e} (position residual {:.3e} m)",
            criterion_value.sqrt(),
            opts.tolerance,
            position_residual
        )
    };
    Ok(PenaltyResult {
        objective: objective(robot, target, &q, &s.w1, &s.w2),
        criterion: criterion_value,
        position_residual,
        converged: within && stop != Stop::Iterations,
        reason,
        evaluations,
        q,
        iterations,
    })
}
