//! Dynamics of serial chains (textbook lecture 9).
//!
//! The textbook writes Lagrange's equations of the second kind,
//! `d/dt(∂L/∂q̇_i) − ∂L/∂q_i = F_i` with `L = K − Π`; for an n-joint chain their
//! numerical equivalent is `M(q) q̈ + C(q, q̇) q̇ + g(q) (+ friction) = τ`, computed here by:
//!
//! - [`rnea`]: recursive Newton–Euler inverse dynamics, τ(q, q̇, q̈) (Luh–Walker–Paul),
//!   with gravity, an optional payload and tool wrench, reflected motor inertia and
//!   viscous/Coulomb friction;
//! - [`crba`]: the composite-rigid-body mass matrix M(q) (Walker–Orin method 3);
//! - [`coriolis`]: the Coriolis/centrifugal matrix C(q, q̇) built from link Jacobians
//!   and their time derivatives (Ṁ − 2C is skew-symmetric);
//! - [`energy`]: kinetic and potential energy;
//! - [`forward`]: q̈ = M⁻¹(τ − h) by Cholesky;
//! - [`integrate`]: RK4 and Dormand–Prince 5(4) integration with torque sources
//!   (tables, callbacks, PD / computed-torque tracking) and joint-limit events;
//! - [`drive`]: drive forces F_i(t) along a planned motion, peak/RMS against the
//!   effort limits, power and energy per joint (the textbook's fig. 9.2);
//! - [`batch`]: the same kernels over N states in parallel.
//!
//! Every algorithm works on a [`DynModel`], a compact, immutable copy of the robot's
//! inertial data expressed in the joint frames (built once with [`DynModel::new`]).

// Numerical kernels index several arrays in step; loops over ranges read best.
#![allow(clippy::needless_range_loop, clippy::too_many_arguments)]

pub mod batch;
pub mod coriolis;
pub mod crba;
pub mod drive;
pub mod energy;
pub mod forward;
pub mod integrate;
mod model;
pub mod rnea;

pub use model::{DynModel, LinkDyn, Payload, Terms, Wrench};
