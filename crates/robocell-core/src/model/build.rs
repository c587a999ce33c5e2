//! Description → chain model: validation (every error names its field) and unit
//! conversion to SI.

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
use robocell_doc::Document;
use std::path::Path;

use super::chain::{DhRow, Friction, Inertial, Joint, JointKind, Motor, Robot, Step};
use super::description::{
    Convention, InertiaCheck, JointRow, JointType, RobotDescription, TransformDescription,
};
use super::inertia::{check_physical, parse_inertia, InertiaProblem};
use crate::error::CoreError;
use crate::spatial::Pose;

impl Robot {
    /// Load a robot file (`.yaml`, `.yml`, `.json`; URDF goes through `urdf`).
    pub fn load(path: &Path) -> Result<Robot, CoreError> {
        let doc = Document::read(path)?;
        Robot::from_document(&doc)
    }

    /// Parse robot YAML/JSON text; `file` names it in messages.
    pub fn parse(text: &str, file: &str) -> Result<Robot, CoreError> {
        Robot::from_document(&Document::parse(text, file)?)
    }

    /// Build from a parsed document.
    pub fn from_document(doc: &Document) -> Result<Robot, CoreError> {
        Robot::from_document_checked(doc, None)
    }

    /// Build from a parsed document, with `inertia_check` (when given) replacing the
    /// file's own setting.
    pub fn from_document_checked(
        doc: &Document,
        inertia_check: Option<InertiaCheck>,
    ) -> Result<Robot, CoreError> {
        let mut desc: RobotDescription = doc.deserialize()?;
        if let Some(check) = inertia_check {
            desc.inertia_check = check;
        }
        robot_from_description(desc, doc)
    }

    /// Build from a description made in code (errors carry field paths, no lines).
    pub fn from_description(desc: RobotDescription) -> Result<Robot, CoreError> {
        let value = serde_json::to_value(&desc).map_err(|e| CoreError::input(e.to_string()))?;
        let doc = Document::from_value(value, "<robot>");
        robot_from_description(desc, &doc)
    }
}

/// Validate a description and convert it into the SI chain model.
pub fn robot_from_description(desc: RobotDescription, doc: &Document) -> Result<Robot, CoreError> {
    if desc.joints.is_empty() {
        return Err(doc
            .error_at(
                "joints",
                "the table has no rows; give one row per kinematic pair",
            )
            .into());
    }
    let lu = desc.units.length.to_si();
    let au = desc.units.angle.to_si();
    let mut joints = Vec::with_capacity(desc.joints.len());
    let mut notes = Vec::new();
    for (i, row) in desc.joints.iter().enumerate() {
        let path = format!("joints[{i}]");
        let mut joint = match desc.convention {
            Convention::Standard | Convention::Modified => {
                dh_joint(row, desc.convention, lu, au, doc, &path)?
            }
            Convention::General => general_joint(row, lu, au, doc, &path)?,
        };
        joint.name = row.name.clone().unwrap_or_else(|| format!("q{}", i + 1));
        let unit = if joint.kind == JointKind::Revolute {
            au
        } else {
            lu
        };
        joint.offset = row.offset.unwrap_or(0.0) * unit;
        joint.limits = limits(row, unit, doc, &path)?;
        joint.velocity_limit =
            positive(row.velocity_limit, doc, &path, "velocity_limit")?.map(|v| v * unit);
        joint.acceleration_limit =
            positive(row.acceleration_limit, doc, &path, "acceleration_limit")?.map(|v| v * unit);
        joint.effort_limit = positive(row.effort_limit, doc, &path, "effort_limit")?;
        joint.inertial = inertial(row, lu, doc, &path, desc.inertia_check, &mut notes)?;
        joint.motor = motor(row, doc, &path)?;
        joint.friction = friction(row, doc, &path)?;
        check_reach(&joint, doc, &path)?;
        joints.push(joint);
    }
    let base = fixed_transform(desc.base.as_ref(), lu, au, doc, "base")?;
    let tool = fixed_transform(desc.tool.as_ref(), lu, au, doc, "tool")?;
    Ok(Robot {
        name: desc.name.clone(),
        description: desc.description.clone(),
        source: desc.source.clone(),
        convention: desc.convention,
        joints,
        base,
        tool,
        gravity: Vector3::from(desc.gravity),
        notes,
        file: desc,
    })
}

fn blank_joint(kind: JointKind, pre: Option<Pose>, post: Pose, dh: Option<DhRow>) -> Joint {
    Joint {
        name: String::new(),
        kind,
        pre,
        post,
        offset: 0.0,
        limits: [f64::NEG_INFINITY, f64::INFINITY],
        velocity_limit: None,
        acceleration_limit: None,
        effort_limit: None,
        inertial: Inertial::default(),
        motor: None,
        friction: Friction::default(),
        dh,
        step: Step::General,
    }
}

fn dh_joint(
    row: &JointRow,
    conv: Convention,
    lu: f64,
    au: f64,
    doc: &Document,
    path: &str,
) -> Result<Joint, CoreError> {
    for (given, key) in [
        (row.joint_type.is_some(), "type"),
        (row.xyz.is_some(), "xyz"),
        (row.rpy.is_some(), "rpy"),
        (row.axis.is_some(), "axis"),
    ] {
        if given {
            return Err(doc
                .error_at(
                    &format!("{path}.{key}"),
                    format!(
                        "`{key}` belongs to `convention: general`; a DH row has theta, s, a, alpha"
                    ),
                )
                .into());
        }
    }
    let missing = |key: &str| {
        doc.error_at(
            path,
            format!("missing `{key}`: every kinematic pair row needs theta, s, a and alpha"),
        )
    };
    let theta = row.theta.ok_or_else(|| missing("theta"))?;
    let s = row.s.ok_or_else(|| missing("s"))?;
    let a = row.a.ok_or_else(|| missing("a"))? * lu;
    let alpha = row.alpha.ok_or_else(|| missing("alpha"))? * au;
    let kind = match (theta.is_variable(), s.is_variable()) {
        (true, false) => JointKind::Revolute,
        (false, true) => JointKind::Prismatic,
        (both, _) => {
            let what = if both { "both are" } else { "neither is" };
            return Err(doc
                .error_at(
                    path,
                    format!("exactly one of theta or s must be `q` (the joint variable); {what}"),
                )
                .into());
        }
    };
    let (theta0, s0) = (theta.value() * au, s.value() * lu);
    let dh = DhRow {
        theta: theta0,
        s: s0,
        a,
        alpha,
    };
    let fixed = match (kind, conv) {
        // Rz(q) · [Tz(s) Tx(a) Rx(α)] — Rz and Tz commute.
        (JointKind::Revolute, Convention::Standard) => {
            Pose::trans(0.0, 0.0, s0) * Pose::trans(a, 0.0, 0.0) * Pose::rot_x(alpha)
        }
        // Tz(q) · [Rz(θ) Tx(a) Rx(α)]
        (JointKind::Prismatic, Convention::Standard) => {
            Pose::rot_z(theta0) * Pose::trans(a, 0.0, 0.0) * Pose::rot_x(alpha)
        }
        (JointKind::Revolute, _) => Pose::trans(0.0, 0.0, s0),
        (JointKind::Prismatic, _) => Pose::rot_z(theta0),
    };
    Ok(match conv {
        Convention::Modified => {
            // [Rx(α_{i−1}) Tx(a_{i−1})] · Motion · fixed
            let pre = Pose::rot_x(alpha) * Pose::trans(a, 0.0, 0.0);
            let mut j = blank_joint(kind, Some(pre), fixed, Some(dh));
            let (st, ct) = theta0.sin_cos();
            let (sa, ca) = alpha.sin_cos();
            j.step = Step::Modified {
                ct,
                st,
                s: s0,
                a,
                ca,
                sa,
            };
            j
        }
        _ => {
            let mut j = blank_joint(kind, None, fixed, Some(dh));
            let (st, ct) = theta0.sin_cos();
            let (sa, ca) = alpha.sin_cos();
            j.step = Step::Standard {
                ct,
                st,
                s: s0,
                a,
                ca,
                sa,
            };
            j
        }
    })
}

fn general_joint(
    row: &JointRow,
    lu: f64,
    au: f64,
    doc: &Document,
    path: &str,
) -> Result<Joint, CoreError> {
    for (given, key) in [
        (row.theta.is_some(), "theta"),
        (row.s.is_some(), "s"),
        (row.a.is_some(), "a"),
        (row.alpha.is_some(), "alpha"),
    ] {
        if given {
            return Err(doc
                .error_at(&format!("{path}.{key}"), format!("`{key}` is a DH parameter; with `convention: general` give type, xyz, rpy, axis"))
                .into());
        }
    }
    let kind = match row.joint_type {
        Some(JointType::Revolute) => JointKind::Revolute,
        Some(JointType::Prismatic) => JointKind::Prismatic,
        None => {
            return Err(doc
                .error_at(path, "missing `type` (revolute or prismatic)")
                .into())
        }
    };
    let xyz = row.xyz.unwrap_or([0.0; 3]).map(|v| v * lu);
    let rpy = row.rpy.unwrap_or([0.0; 3]).map(|v| v * au);
    let axis = Vector3::from(row.axis.unwrap_or([0.0, 0.0, 1.0]));
    if axis.norm() < 1e-12 {
        return Err(doc
            .error_at(
                &format!("{path}.axis"),
                "the joint axis must be a non-zero vector",
            )
            .into());
    }
    let align = align_z(&axis);
    let origin = Pose::trans(xyz[0], xyz[1], xyz[2]) * Pose::from_rpy(rpy[0], rpy[1], rpy[2]);
    Ok(blank_joint(
        kind,
        Some(origin * align),
        align.inverse(),
        None,
    ))
}

/// A rotation taking the z axis onto `axis`.
pub(crate) fn align_z(axis: &Vector3<f64>) -> Pose {
    let a = axis.normalize();
    let z = Vector3::z();
    let r = if (a - z).norm() < 1e-12 {
        Matrix3::identity()
    } else if (a + z).norm() < 1e-12 {
        Pose::rot_x(std::f64::consts::PI).r
    } else {
        let k = Unit::new_normalize(z.cross(&a));
        Rotation3::from_axis_angle(&k, z.cross(&a).norm().atan2(z.dot(&a))).into_inner()
    };
    Pose::new(r, Vector3::zeros())
}

/// Largest length of a robot, m: a link beyond 1000 km is a typo (or 1e308) that
/// would make every position `inf` downstream (docs/limits.md).
pub const MAX_LENGTH_M: f64 = 1e6;
/// Largest revolute joint limit, rad: two turns. Limits of ±170 "rad" are degrees
/// written without `units.angle: deg`.
pub const MAX_REVOLUTE_LIMIT_RAD: f64 = 4.0 * std::f64::consts::PI;

/// The joint's fixed geometry within ±[`MAX_LENGTH_M`] and, for a revolute joint,
/// its limits within ±[`MAX_REVOLUTE_LIMIT_RAD`].
fn check_reach(joint: &Joint, doc: &Document, path: &str) -> Result<(), CoreError> {
    let poses = joint.pre.iter().chain(std::iter::once(&joint.post));
    let reach = poses.map(|p| p.p.amax()).fold(0.0_f64, f64::max);
    if reach.is_nan() || reach > MAX_LENGTH_M {
        return Err(doc
            .error_at(
                path,
                format!("the row places a frame {reach:e} m away; lengths must be within ±{MAX_LENGTH_M:e} m"),
            )
            .into());
    }
    let [lo, hi] = joint.limits;
    let finite = lo.is_finite() && hi.is_finite();
    if joint.kind == JointKind::Revolute
        && finite
        && lo.abs().max(hi.abs()) > MAX_REVOLUTE_LIMIT_RAD
    {
        return Err(doc
            .error_at(
                &format!("{path}.limits"),
                format!(
                    "limits [{lo:.6}, {hi:.6}] rad are more than two turns (±{MAX_REVOLUTE_LIMIT_RAD:.4} rad); \
                     degrees? set `units: {{angle: deg}}`, or leave `limits` out for a continuous joint"
                ),
            )
            .into());
    }
    Ok(())
}

fn limits(row: &JointRow, unit: f64, doc: &Document, path: &str) -> Result<[f64; 2], CoreError> {
    let Some(l) = &row.limits else {
        return Ok([f64::NEG_INFINITY, f64::INFINITY]);
    };
    let p = format!("{path}.limits");
    if l.len() != 2 {
        return Err(doc
            .error_at(
                &p,
                format!(
                    "limits must be [min, max] (two values), got {} values",
                    l.len()
                ),
            )
            .into());
    }
    if l[0] > l[1] {
        return Err(doc
            .error_at(
                &p,
                format!(
                    "limits min {} > max {}; write [min, max] with min ≤ max",
                    l[0], l[1]
                ),
            )
            .into());
    }
    Ok([l[0] * unit, l[1] * unit])
}

fn positive(
    v: Option<f64>,
    doc: &Document,
    path: &str,
    key: &str,
) -> Result<Option<f64>, CoreError> {
    match v {
        Some(x) if x <= 0.0 => Err(doc
            .error_at(
                &format!("{path}.{key}"),
                format!("{key} must be > 0, got {x}"),
            )
            .into()),
        other => Ok(other),
    }
}

/// The link's mass properties in SI. An inertia that breaks the triangle inequality is an
/// error under `inertia_check: strict`, else a located note pushed on `notes`.
fn inertial(
    row: &JointRow,
    lu: f64,
    doc: &Document,
    path: &str,
    check: InertiaCheck,
    notes: &mut Vec<String>,
) -> Result<Inertial, CoreError> {
    let Some(link) = &row.link else {
        return Ok(Inertial::default());
    };
    if link.mass < 0.0 {
        return Err(doc
            .error_at(
                &format!("{path}.link.mass"),
                format!("mass must be ≥ 0 kg, got {}", link.mass),
            )
            .into());
    }
    let ip = format!("{path}.link.inertia");
    let inertia = match &link.inertia {
        Some(v) => parse_inertia(v).map_err(|m| doc.error_at(&ip, m))?,
        None => Matrix3::zeros(),
    };
    match check_physical(&inertia) {
        Ok(()) => {}
        Err(InertiaProblem::Negative(m)) => return Err(doc.error_at(&ip, m).into()),
        Err(InertiaProblem::Triangle(m)) => match check {
            InertiaCheck::Strict => {
                return Err(doc
                    .error_at(&ip, format!("{m}; `inertia_check: strict` refuses it"))
                    .into())
            }
            InertiaCheck::Warn => notes.push(
                doc.error_at(
                    &ip,
                    format!(
                        "{m}; loaded anyway (Pinocchio and RTB accept such data; `inertia_check: strict` refuses it)"
                    ),
                )
                .to_string(),
            ),
        },
    }
    Ok(Inertial {
        mass: link.mass,
        com: Vector3::from(link.com) * lu,
        inertia,
    })
}

fn motor(row: &JointRow, doc: &Document, path: &str) -> Result<Option<Motor>, CoreError> {
    let Some(m) = row.motor else { return Ok(None) };
    if m.inertia < 0.0 {
        return Err(doc
            .error_at(
                &format!("{path}.motor.inertia"),
                "motor inertia must be ≥ 0 kg·m²",
            )
            .into());
    }
    if m.gear_ratio == 0.0 {
        return Err(doc
            .error_at(
                &format!("{path}.motor.gear_ratio"),
                "gear_ratio must be non-zero",
            )
            .into());
    }
    Ok(Some(Motor {
        inertia: m.inertia,
        gear_ratio: m.gear_ratio,
    }))
}

fn friction(row: &JointRow, doc: &Document, path: &str) -> Result<Friction, CoreError> {
    let f = row.friction.unwrap_or_default();
    if f.viscous < 0.0 || f.coulomb < 0.0 {
        return Err(doc
            .error_at(
                &format!("{path}.friction"),
                "friction coefficients must be ≥ 0",
            )
            .into());
    }
    Ok(Friction {
        viscous: f.viscous,
        coulomb: f.coulomb,
    })
}

fn fixed_transform(
    t: Option<&TransformDescription>,
    lu: f64,
    au: f64,
    doc: &Document,
    path: &str,
) -> Result<Pose, CoreError> {
    let Some(t) = t else {
        return Ok(Pose::IDENTITY);
    };
    if let Some(m) = &t.matrix {
        if t.xyz.is_some() || t.rpy.is_some() {
            return Err(doc
                .error_at(path, "give either `matrix` or `xyz`/`rpy`, not both")
                .into());
        }
        let mut pose = Pose::from_matrix(m);
        pose.p *= lu;
        if m[3] != [0.0, 0.0, 0.0, 1.0] || pose.rotation_error() > 1e-6 {
            return Err(doc
                .error_at(&format!("{path}.matrix"), "not a rigid transform: the 3x3 block must be a rotation and the last row 0 0 0 1")
                .into());
        }
        return Ok(pose);
    }
    let xyz = t.xyz.unwrap_or([0.0; 3]).map(|v| v * lu);
    let rpy = t.rpy.unwrap_or([0.0; 3]).map(|v| v * au);
    Ok(Pose::trans(xyz[0], xyz[1], xyz[2]) * Pose::from_rpy(rpy[0], rpy[1], rpy[2]))
}
