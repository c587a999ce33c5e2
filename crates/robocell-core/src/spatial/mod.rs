//! Rigid transforms and rotation read-outs (textbook §3–4).

mod euler;
mod pose;

pub use euler::{direction_angles, Angles, EulerConvention};
pub use pose::Pose;
