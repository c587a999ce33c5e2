//! The robot model: its description (the file schema, docs/robot-file.md) and the chain every
//! algorithm uses.
//!
//! `description` is the one definition of the robot file format (YAML/JSON, the
//! kinematic pair table written the way the textbook writes it); `chain` is the
//! internal model, a serial chain of fixed transforms and joint motions about or along
//! a local z axis — DH tables (standard or modified) and URDF joints are ways to write it.

mod build;
mod chain;
pub mod convert;
pub mod description;
mod inertia;
pub mod units;

pub use build::robot_from_description;
pub use chain::{Friction, Inertial, Joint, JointKind, Motor, Robot, Step};
pub use description::{Convention, InertiaCheck, RobotDescription};
