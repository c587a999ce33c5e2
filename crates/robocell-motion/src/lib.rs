//! Point-to-point motion laws and multi-segment joint splines with exact limit checks.
//!
//! - [`ptp`]: the textbook's §6.1 laws (rectangular, sinusoidal, 4-1-4), synchronised
//!   and minimal-time multi-axis moves.
//! - [`double_s`]: the jerk-limited (7-segment) rest-to-rest law, minimal-time and synchronised.
//! - [`spline`]: one general multi-segment polynomial solver, C2 in real time, with
//!   the §15 families as presets.
//! - [`limits`]: exact extrema from the real roots of derivative polynomials
//!   ([`poly`]) and limit checks naming joint, segment, time and value.
//! - [`time_scaling`]: least-time uniform and per-segment scaling to v/a limits.
//! - [`cartesian`]: straight-line and circular-arc gripper paths with a law along
//!   the arc length (departure/approach of §15.1).
//! - [`plan`]: the plan file (`robocell traj plan.yaml`).

pub mod cartesian;
pub mod double_s;
pub mod error;
pub mod limits;
pub mod plan;
pub mod poly;
pub mod ptp;
pub mod spline;
pub mod time_scaling;

pub use double_s::{DoubleSAxis, DoubleSMove};
pub use error::{MotionError, Result};
pub use limits::{Extremum, Limits, Quantity, Violation};
pub use ptp::{Law, PtpAxis, PtpMove};
pub use spline::{family_spec, Spline, SplineSpec, Via};
pub use time_scaling::ScaleMode;
