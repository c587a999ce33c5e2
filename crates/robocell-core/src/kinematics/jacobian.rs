//! The geometric Jacobian (docs/kinematics.md): rows 0–2 linear velocity of the tool point, rows
//! 3–5 angular velocity, world frame; `v = J(q) q̇`. Column i is
//! `[z_i × (p − o_i); z_i]` for a revolute joint and `[z_i; 0]` for a prismatic one,
//! where z_i, o_i are the joint's axis and a point on it.

use nalgebra::{DMatrix, Vector3};
use rayon::prelude::*;

use super::fk::MAX_JOINTS;
use crate::error::{check_q, CoreError};
use crate::model::{JointKind, Robot};
use crate::spatial::Pose;

/// Axis directions and origins of joints 1…n plus the tool pose, for `q`.
#[inline]
fn axes(
    robot: &Robot,
    q: &[f64],
    z: &mut [Vector3<f64>; MAX_JOINTS],
    o: &mut [Vector3<f64>; MAX_JOINTS],
) -> Pose {
    let mut t = robot.base;
    for (i, (joint, &qi)) in robot.joints.iter().zip(q).enumerate() {
        let (zi, oi, next) = joint.axis_and_next(&t, qi);
        z[i] = zi;
        o[i] = oi;
        t = next;
    }
    t * robot.tool
}

/// Fill `out` (6 × n, row-major) with the world-frame Jacobian; returns the tool pose.
pub fn jacob0_into(robot: &Robot, q: &[f64], out: &mut [f64]) -> Pose {
    let n = robot.n();
    let mut z = [Vector3::zeros(); MAX_JOINTS];
    let mut o = [Vector3::zeros(); MAX_JOINTS];
    let tool = axes(robot, q, &mut z, &mut o);
    for (i, joint) in robot.joints.iter().enumerate() {
        let (lin, ang) = match joint.kind {
            JointKind::Revolute => (z[i].cross(&(tool.p - o[i])), z[i]),
            JointKind::Prismatic => (z[i], Vector3::zeros()),
        };
        for r in 0..3 {
            out[r * n + i] = lin[r];
            out[(r + 3) * n + i] = ang[r];
        }
    }
    tool
}

fn check(robot: &Robot, q: &[f64]) -> Result<(), CoreError> {
    check_q(q, robot.n(), "q")?;
    if robot.n() > MAX_JOINTS {
        return Err(CoreError::Unsupported(format!(
            "at most {MAX_JOINTS} joints are supported"
        )));
    }
    Ok(())
}

/// Geometric Jacobian in the world frame, 6 × n.
pub fn jacob0(robot: &Robot, q: &[f64]) -> Result<DMatrix<f64>, CoreError> {
    check(robot, q)?;
    let mut buf = vec![0.0; 6 * robot.n()];
    jacob0_into(robot, q, &mut buf);
    Ok(DMatrix::from_row_slice(6, robot.n(), &buf))
}

/// Geometric Jacobian in the tool frame, 6 × n (velocities expressed on tool axes).
pub fn jacobe(robot: &Robot, q: &[f64]) -> Result<DMatrix<f64>, CoreError> {
    check(robot, q)?;
    let n = robot.n();
    let mut buf = vec![0.0; 6 * n];
    let tool = jacob0_into(robot, q, &mut buf);
    let j0 = DMatrix::from_row_slice(6, n, &buf);
    let rt = tool.r.transpose();
    let mut je = DMatrix::zeros(6, n);
    for c in 0..n {
        let lin = rt * Vector3::new(j0[(0, c)], j0[(1, c)], j0[(2, c)]);
        let ang = rt * Vector3::new(j0[(3, c)], j0[(4, c)], j0[(5, c)]);
        for r in 0..3 {
            je[(r, c)] = lin[r];
            je[(r + 3, c)] = ang[r];
        }
    }
    Ok(je)
}

/// Batched world-frame Jacobians: `qs` N × n, `out` N × 6 × n.
pub fn jacob0_batch(robot: &Robot, qs: &[f64], out: &mut [f64]) -> Result<(), CoreError> {
    let n = robot.n();
    if n > MAX_JOINTS || !qs.len().is_multiple_of(n) || out.len() != qs.len() * 6 {
        return Err(CoreError::input(format!(
            "batch shape mismatch: {} joint values for {n} joints",
            qs.len()
        )));
    }
    if let Some(i) = qs.iter().position(|v| !v.is_finite()) {
        return Err(CoreError::input(format!(
            "q[{}, {}] is not finite",
            i / n,
            i % n
        )));
    }
    out.par_chunks_mut(6 * n * 256)
        .zip(qs.par_chunks(n * 256))
        .for_each(|(o, q)| {
            for (oi, qi) in o.chunks_exact_mut(6 * n).zip(q.chunks_exact(n)) {
                jacob0_into(robot, qi, oi);
            }
        });
    Ok(())
}

/// Yoshikawa's manipulability `sqrt(det(J Jᵀ))` for n ≥ 6, `sqrt(det(Jᵀ J))` for n < 6.
pub fn manipulability(robot: &Robot, q: &[f64]) -> Result<f64, CoreError> {
    let j = jacob0(robot, q)?;
    let m = if robot.n() >= 6 {
        &j * j.transpose()
    } else {
        j.transpose() * &j
    };
    Ok(m.determinant().max(0.0).sqrt())
}

/// Linear and angular velocity (world frame) of a point fixed to link `link`
/// (coordinates in that link's frame, m) for joint rates `qd`.
pub fn point_velocity(
    robot: &Robot,
    q: &[f64],
    qd: &[f64],
    link: usize,
    point: &Vector3<f64>,
) -> Result<(Vector3<f64>, Vector3<f64>), CoreError> {
    check(robot, q)?;
    check_q(qd, robot.n(), "qd")?;
    if link > robot.n() {
        return Err(CoreError::input(format!(
            "link index must be 0…{}, got {link}",
            robot.n()
        )));
    }
    let mut t = robot.base;
    let mut z = [Vector3::zeros(); MAX_JOINTS];
    let mut o = [Vector3::zeros(); MAX_JOINTS];
    for (i, joint) in robot.joints.iter().enumerate().take(link) {
        let moved = joint.apply(&t, q[i]);
        z[i] = moved.r.column(2).into_owned();
        o[i] = moved.p;
        t = moved * joint.post;
    }
    let p = t.transform_point(point);
    let (mut v, mut w) = (Vector3::zeros(), Vector3::zeros());
    for (i, joint) in robot.joints.iter().enumerate().take(link) {
        match joint.kind {
            JointKind::Revolute => {
                v += z[i].cross(&(p - o[i])) * qd[i];
                w += z[i] * qd[i];
            }
            JointKind::Prismatic => v += z[i] * qd[i],
        }
    }
    Ok((v, w))
}
