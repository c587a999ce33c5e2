//! robocell-core: serial manipulators as the textbook builds them.
//!
//! - [`spatial`]: rigid transforms ([`spatial::Pose`]), rotations about axes, Euler-angle
//!   read-outs (textbook §3–4).
//! - [`model`]: the robot description (kinematic pair table, YAML/JSON, textbook §5.1) and the
//!   internal chain model every algorithm uses ([`model::Robot`]).
//! - [`structure`]: structure analysis (DOF, scheme letters, coordinate-system class,
//!   axis relations, wrist; textbook lecture 2).
//! - [`kinematics`]: forward kinematics, Ω-matrix velocities, Jacobians (textbook lectures 5, 7).
//!
//! Units are SI (m, rad, s, kg); files may declare mm/deg and are converted on load.

pub mod dynamics;
pub mod error;
pub mod ik;
pub mod kinematics;
pub mod model;
pub mod spatial;
pub mod structure;

pub use error::CoreError;
pub use model::Robot;
pub use spatial::Pose;
