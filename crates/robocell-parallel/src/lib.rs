//! Parallel n-pod (Gough–Stewart) platforms — textbook lecture 10.
//!
//! A fixed base and a moving platform joined by n ≥ 3 legs of variable length
//! between spherical joints. Generalized coordinates are the leg lengths q_i.
//!
//! - [`platform`]: the immutable, validated model [`NPod`] and [`Pose`];
//!   [`description`] reads platform and motion files; [`generators`] builds
//!   6-6, 6-3, 3-3 and general n-pod layouts.
//! - [`virtual_rotations`]: the textbook's method of virtual rotations;
//!   [`orientation`]: every other orientation form.
//! - [`inverse`]: pose → leg lengths, single and batched (rayon).
//! - [`direct`]: leg lengths → pose (Newton–Raphson, assembly modes, continuation).
//! - [`jacobian`]: leg rates ↔ twist, singularity measures, static leg forces.
//! - [`motion`]: leg laws along X(t) with limit checks; [`workspace`]: reachable grid.
//!
//! Units are SI throughout (m, rad, s, N).

// `!(x > 0.0)` is deliberate throughout: it is also true for NaN, which must fail checks.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod description;
pub mod direct;
pub mod error;
pub mod generators;
pub mod inverse;
pub mod jacobian;
pub mod motion;
pub mod orientation;
pub mod platform;
pub mod virtual_rotations;
pub mod workspace;

pub use error::{ParallelError, Result};
pub use orientation::Orientation;
pub use platform::{JointCone, NPod, Pose};
