//! Inverse kinematics (textbook lecture 8).
//!
//! - [`lm`]: the default numerical solver, Levenberg–Marquardt on the full pose error
//!   (position plus the SO(3) logarithm of the orientation error), joint limits kept by
//!   projection, seeded random restarts, masks for arms with fewer than six joints, a
//!   null-space posture objective for redundant arms; batched across threads.
//! - [`analytic`]: closed forms decided from the model's geometry (product of
//!   exponentials + Paden–Kahan subproblems): rectangular, cylindrical, spherical,
//!   two-link angular, R-P, SCARA, 6R and RRP with a spherical wrist (up to 8 solutions).
//! - [`inverse_transform`]: the §8.5 inverse-transform method on z-y-z and z-x-z
//!   gimbals (both solutions).
//! - [`penalty`]: the textbook's §8.3 method (criterion R over the six super-diagonal
//!   elements, penalties F1/F2, gradient steps by forward or central differences, the
//!   textbook's fixed step or Armijo backtracking).
//! - [`track`]: §8.3 path tracking (table q_i^k, central differences, jumps, deviation
//!   of the gripper from the path between reference points) and cartesian paths.
//! - [`select`]: one solution on a fixed branch or nearest a reference q (planners).
//! - [`interp`]: Lagrange and natural cubic spline interpolation of joint tables.
//! - [`velocity`]: §8.4 velocity control (Q̇ = J⁻¹Ẋ, damped pseudo-inverse,
//!   manipulability, resolved-rate integration).

pub mod analytic;
pub mod interp;
pub mod inverse_transform;
pub mod lm;
pub mod penalty;
mod poe;
mod rng;
pub mod select;
pub mod so3;
pub mod track;
pub mod velocity;

pub use analytic::{ikine_a, AnalyticSolutions, AnalyticSolver};
pub use lm::{ikine_lm, ikine_lm_batch, IkSolution, LmOptions, Mask, Reason, Residual};
pub use penalty::{ikine_penalty, Difference, PenaltyOptions, PenaltyResult, Step};
pub use select::ikine_near;
