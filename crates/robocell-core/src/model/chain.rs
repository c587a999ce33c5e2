//! The internal chain model (SI units).
//!
//! Joint i carries frame i−1 onto frame i by `pre_i · Motion(q_i + offset_i) · post_i`,
//! where Motion is `Rz` (revolute) or `Tz` (prismatic) about the local z axis. The joint
//! axis is therefore the z axis of frame i−1 · pre_i. Standard DH has `pre = I`;
//! modified DH has `post` holding only the fixed θ or s; general (URDF) joints use
//! both. Frame i is the link frame of link i (inertial data live there).

use nalgebra::{Matrix3, Vector3};

use super::description::{Convention, RobotDescription};
use crate::spatial::Pose;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// R: rotation about the joint axis, q in rad.
    Revolute,
    /// P: translation along the joint axis, q in m.
    Prismatic,
}

impl JointKind {
    pub fn letter(self) -> char {
        match self {
            JointKind::Revolute => 'R',
            JointKind::Prismatic => 'P',
        }
    }
}

/// Mass properties of a link in its own frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertial {
    /// kg
    pub mass: f64,
    /// Centre of mass in the link frame, m.
    pub com: Vector3<f64>,
    /// Inertia about the centre of mass, link-frame axes, kg·m².
    pub inertia: Matrix3<f64>,
}

impl Default for Inertial {
    fn default() -> Self {
        Inertial {
            mass: 0.0,
            com: Vector3::zeros(),
            inertia: Matrix3::zeros(),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motor {
    /// Rotor inertia, kg·m².
    pub inertia: f64,
    pub gear_ratio: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Friction {
    pub viscous: f64,
    pub coulomb: f64,
}

/// The DH row of a joint in SI (θ, s, a, α), as the table writes it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DhRow {
    pub theta: f64,
    pub s: f64,
    pub a: f64,
    pub alpha: f64,
}

/// The forward-kinematics step of a joint, specialised where the structure allows it:
/// the same product as `pre · Motion(q) · post`, with fewer operations (no allocation,
/// no general 3x4 product for DH rows).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Step {
    /// Standard DH `Rz(θ) Tz(s) Tx(a) Rx(α)`: the variable is θ (revolute) or s (prismatic);
    /// `ct`, `st` are cos/sin of the fixed θ of a prismatic row.
    Standard {
        ct: f64,
        st: f64,
        s: f64,
        a: f64,
        ca: f64,
        sa: f64,
    },
    /// Modified DH `Rx(α) Tx(a) Rz(θ) Tz(s)` (α, a of the previous axis); the same fields.
    Modified {
        ct: f64,
        st: f64,
        s: f64,
        a: f64,
        ca: f64,
        sa: f64,
    },
    /// Any other joint: `pre · Motion(q) · post`.
    General,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    pub name: String,
    pub kind: JointKind,
    /// Fixed transform before the joint motion; `None` is the identity (fast path).
    pub pre: Option<Pose>,
    /// Fixed transform after the joint motion.
    pub post: Pose,
    /// Added to q before the motion (rad or m).
    pub offset: f64,
    /// [q_min, q_max] (rad or m); infinite when the file gives none.
    pub limits: [f64; 2],
    pub velocity_limit: Option<f64>,
    pub acceleration_limit: Option<f64>,
    pub effort_limit: Option<f64>,
    pub inertial: Inertial,
    pub motor: Option<Motor>,
    pub friction: Friction,
    /// The DH row (fixed parts; the variable's entry holds the offset), DH conventions only.
    pub dh: Option<DhRow>,
    /// The specialised FK step (derived from the above when the model is built).
    pub step: Step,
}

impl Joint {
    /// `T_{i−1,i}(q)`: frame i in frame i−1.
    #[inline]
    pub fn transform(&self, q: f64) -> Pose {
        self.apply(&Pose::IDENTITY, q) * self.post
    }

    /// `t · pre · Motion(q)` (without `post`): the frame whose z is this joint's axis,
    /// moved by the joint.
    #[inline]
    pub fn apply(&self, t: &Pose, q: f64) -> Pose {
        let t = match &self.pre {
            Some(pre) => t * pre,
            None => *t,
        };
        let v = q + self.offset;
        match self.kind {
            JointKind::Revolute => {
                let (s, c) = v.sin_cos();
                t.then_rot_z(s, c)
            }
            JointKind::Prismatic => t.then_trans_z(v),
        }
    }

    /// `t · T_{i−1,i}(q)` (frame i from frame i−1's pose `t`), by the specialised step.
    #[inline]
    pub fn next(&self, t: &Pose, q: f64) -> Pose {
        match self.step {
            Step::Standard {
                ct,
                st,
                s,
                a,
                ca,
                sa,
            } => {
                let (sn, cs, d) = self.motion_terms(q, ct, st, s);
                t.then_dh(sn, cs, d, a, ca, sa)
            }
            Step::Modified {
                ct,
                st,
                s,
                a,
                ca,
                sa,
            } => {
                let (sn, cs, d) = self.motion_terms(q, ct, st, s);
                t.then_mdh(sn, cs, d, a, ca, sa)
            }
            Step::General => self.apply(t, q) * self.post,
        }
    }

    /// (sin θ, cos θ, s) of a DH row for joint value q: the variable is θ or s.
    #[inline]
    fn motion_terms(&self, q: f64, ct: f64, st: f64, s: f64) -> (f64, f64, f64) {
        let v = q + self.offset;
        match self.kind {
            JointKind::Revolute => {
                let (sn, cs) = v.sin_cos();
                (sn, cs, s)
            }
            JointKind::Prismatic => (st, ct, v),
        }
    }

    /// The joint axis (unit z) and a point on it, world frame, given frame i−1's pose `t`,
    /// together with frame i's pose: what the Jacobian needs, in one step.
    #[inline]
    pub fn axis_and_next(&self, t: &Pose, q: f64) -> (Vector3<f64>, Vector3<f64>, Pose) {
        match self.step {
            // Rz(θ)/Tz(s) do not move the z axis of frame i−1: the axis is z_{i−1} at o_{i−1}.
            Step::Standard { .. } => (t.r.column(2).into_owned(), t.p, self.next(t, q)),
            // the axis frame is t · Rx(α) Tx(a): z rotated about x, origin moved along x.
            Step::Modified { a, ca, sa, .. } => {
                let z = t.r.column(1) * (-sa) + t.r.column(2) * ca;
                (z, t.p + t.r.column(0) * a, self.next(t, q))
            }
            Step::General => {
                let moved = self.apply(t, q);
                (moved.r.column(2).into_owned(), moved.p, moved * self.post)
            }
        }
    }

    /// `Motion(q)` alone: Rz(q + offset) or Tz(q + offset).
    #[inline]
    pub fn motion(&self, q: f64) -> Pose {
        let v = q + self.offset;
        match self.kind {
            JointKind::Revolute => Pose::rot_z(v),
            JointKind::Prismatic => Pose::trans(0.0, 0.0, v),
        }
    }

    pub fn has_limits(&self) -> bool {
        self.limits[0].is_finite() && self.limits[1].is_finite()
    }
}

/// An immutable serial robot model. Algorithms take `&Robot` plus their own workspace.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    pub name: String,
    pub description: String,
    pub source: Option<String>,
    pub convention: Convention,
    pub joints: Vec<Joint>,
    /// World frame → base frame (frame 0).
    pub base: Pose,
    /// Frame n → tool frame.
    pub tool: Pose,
    /// Gravitational acceleration in the base frame, m/s².
    pub gravity: Vector3<f64>,
    /// What loading accepted but a user should know (each a located, one-line message):
    /// link inertias that break the triangle inequality under `inertia_check: warn`.
    pub notes: Vec<String>,
    /// The description the model was built from (for round trips and reports).
    pub file: RobotDescription,
}

impl Robot {
    /// Number of joints.
    pub fn n(&self) -> usize {
        self.joints.len()
    }

    /// Scheme letters, e.g. `RPR`.
    pub fn scheme(&self) -> String {
        self.joints.iter().map(|j| j.kind.letter()).collect()
    }

    /// Lower and upper limits, SI.
    pub fn qlim(&self) -> Vec<[f64; 2]> {
        self.joints.iter().map(|j| j.limits).collect()
    }
}
