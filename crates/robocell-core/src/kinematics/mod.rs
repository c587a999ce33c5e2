//! Forward kinematics, velocities and Jacobians (textbook lectures 5 and 7).
//!
//! Frames: "world" is the frame the robot's `base` transform is given in (the cell
//! frame); with no `base` it is frame 0. Every result here is in the world frame unless
//! its name says otherwise (`jacobe`: tool frame).

mod fk;
mod jacobian;
mod omega;

pub use fk::{
    fkine, fkine_all, fkine_batch, fkine_unchecked, joint_frames, link_transform, point_on_link,
    MAX_JOINTS,
};
pub use jacobian::{jacob0, jacob0_batch, jacob0_into, jacobe, manipulability, point_velocity};
pub use omega::{omega_tdot, TDot};
