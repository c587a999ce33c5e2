//! Standard ↔ modified DH, losslessly (docs/robot-file.md).
//!
//! With Tx(a)Rx(α) = Rx(α)Tx(a), the standard product
//! `Π Rz(θ_i)Tz(s_i)Tx(a_i)Rx(α_i)` regroups as
//! `Π [Tx(a_{i−1})Rx(α_{i−1})] Rz(θ_i)Tz(s_i) · Tx(a_n)Rx(α_n)`: modified row i takes
//! (α, a) of standard row i−1 (zero for i = 1) and the last (a_n, α_n) moves into the
//! tool. The other way, modified row 1's (α_0, a_0) moves into the base. Link frames
//! differ between the two (standard frame i = modified frame i · Tx(a_i)Rx(α_i)), so
//! centres of mass and inertias are re-expressed; FK of the tool and dynamics are the same.

use nalgebra::{Matrix3, Vector3};

use super::description::{
    Convention, JointRow, LinkDescription, RobotDescription, TransformDescription,
};
use crate::error::CoreError;
use crate::spatial::{EulerConvention, Pose};

/// The same robot written in the other DH convention (file units kept).
pub fn convert(desc: &RobotDescription, to: Convention) -> Result<RobotDescription, CoreError> {
    if desc.convention == to {
        return Ok(desc.clone());
    }
    match (desc.convention, to) {
        (Convention::Standard, Convention::Modified) => Ok(standard_to_modified(desc)),
        (Convention::Modified, Convention::Standard) => Ok(modified_to_standard(desc)),
        (from, to) => Err(CoreError::Unsupported(format!(
            "no conversion from {from:?} to {to:?} DH: a general (URDF) chain has no DH table in general"
        ))),
    }
}

fn lu_au(desc: &RobotDescription) -> (f64, f64) {
    (desc.units.length.to_si(), desc.units.angle.to_si())
}

/// A transform in file units (xyz + rpy).
fn to_description(p: &Pose, lu: f64, au: f64) -> TransformDescription {
    let rpy = EulerConvention::Rpy.from_matrix(&p.r).angles;
    TransformDescription {
        xyz: Some([p.p[0] / lu, p.p[1] / lu, p.p[2] / lu]),
        rpy: Some(rpy.map(|a| a / au)),
        matrix: None,
    }
}

fn pose_of(t: Option<&TransformDescription>, lu: f64, au: f64) -> Pose {
    let Some(t) = t else { return Pose::IDENTITY };
    if let Some(m) = &t.matrix {
        let mut p = Pose::from_matrix(m);
        p.p *= lu;
        return p;
    }
    let xyz = t.xyz.unwrap_or([0.0; 3]).map(|v| v * lu);
    let rpy = t.rpy.unwrap_or([0.0; 3]).map(|v| v * au);
    Pose::trans(xyz[0], xyz[1], xyz[2]) * Pose::from_rpy(rpy[0], rpy[1], rpy[2])
}

/// Re-express a link's COM/inertia given in frame A into frame B, where `b_from_a` maps
/// A-coordinates to B-coordinates.
fn move_link(link: &Option<LinkDescription>, b_from_a: &Pose, lu: f64) -> Option<LinkDescription> {
    let link = link.as_ref()?;
    let com = b_from_a.transform_point(&(Vector3::from(link.com) * lu)) / lu;
    let inertia = link
        .inertia
        .as_ref()
        .and_then(|v| super::inertia::parse_inertia(v).ok())
        .map(|i: Matrix3<f64>| {
            let m = b_from_a.r * i * b_from_a.r.transpose();
            serde_json::json!([
                [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
                [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
                [m[(2, 0)], m[(2, 1)], m[(2, 2)]]
            ])
        });
    Some(LinkDescription {
        mass: link.mass,
        com: [com[0], com[1], com[2]],
        inertia,
    })
}

fn standard_to_modified(desc: &RobotDescription) -> RobotDescription {
    let (lu, au) = lu_au(desc);
    let mut out = desc.clone();
    out.convention = Convention::Modified;
    let n = desc.joints.len();
    let mut rows: Vec<JointRow> = Vec::with_capacity(n);
    for i in 0..n {
        let mut row = desc.joints[i].clone();
        let (a_prev, alpha_prev) = if i == 0 {
            (0.0, 0.0)
        } else {
            (
                desc.joints[i - 1].a.unwrap_or(0.0),
                desc.joints[i - 1].alpha.unwrap_or(0.0),
            )
        };
        row.a = Some(a_prev);
        row.alpha = Some(alpha_prev);
        // standard frame i = modified frame i · Tx(a_i) Rx(α_i): modified_from_standard.
        let own = Pose::trans(desc.joints[i].a.unwrap_or(0.0) * lu, 0.0, 0.0)
            * Pose::rot_x(desc.joints[i].alpha.unwrap_or(0.0) * au);
        row.link = move_link(&desc.joints[i].link, &own, lu);
        rows.push(row);
    }
    let last = &desc.joints[n - 1];
    let tail = Pose::trans(last.a.unwrap_or(0.0) * lu, 0.0, 0.0)
        * Pose::rot_x(last.alpha.unwrap_or(0.0) * au);
    let tool = tail * pose_of(desc.tool.as_ref(), lu, au);
    out.tool = Some(to_description(&tool, lu, au));
    out.joints = rows;
    out
}

fn modified_to_standard(desc: &RobotDescription) -> RobotDescription {
    let (lu, au) = lu_au(desc);
    let mut out = desc.clone();
    out.convention = Convention::Standard;
    let n = desc.joints.len();
    let first = &desc.joints[0];
    let head = Pose::rot_x(first.alpha.unwrap_or(0.0) * au)
        * Pose::trans(first.a.unwrap_or(0.0) * lu, 0.0, 0.0);
    let base = pose_of(desc.base.as_ref(), lu, au) * head;
    out.base = Some(to_description(&base, lu, au));
    let mut rows = Vec::with_capacity(n);
    for i in 0..n {
        let mut row = desc.joints[i].clone();
        let (a_next, alpha_next) = if i + 1 < n {
            (
                desc.joints[i + 1].a.unwrap_or(0.0),
                desc.joints[i + 1].alpha.unwrap_or(0.0),
            )
        } else {
            (0.0, 0.0)
        };
        row.a = Some(a_next);
        row.alpha = Some(alpha_next);
        // standard frame i = modified frame i · Tx(a)Rx(α): standard_from_modified is the inverse.
        let own = (Pose::trans(a_next * lu, 0.0, 0.0) * Pose::rot_x(alpha_next * au)).inverse();
        row.link = move_link(&desc.joints[i].link, &own, lu);
        rows.push(row);
    }
    out.joints = rows;
    out
}
