//! The robot file: the one definition of its schema (docs/robot-file.md).
//!
//! A robot is its kinematic pair table, one row per joint from base to gripper.
//! `convention: standard` (the textbook's distal DH): frame i−1 → i is
//! `Rz(θ_i) Tz(s_i) Tx(a_i) Rx(α_i)`. `convention: modified` (Craig's proximal DH): the
//! row holds `alpha`, `a` of the previous axis and `theta`, `s` of this one, and frame
//! i−1 → i is `Rx(α_{i−1}) Tx(a_{i−1}) Rz(θ_i) Tz(s_i)`. `convention: general` (what URDF
//! import produces): each row gives the joint's `type`, origin `xyz` + `rpy` in the parent
//! link frame and its `axis`.
//!
//! Numbers are in the file's `units` (length m|cm|mm, angle rad|deg); masses kg,
//! inertias kg·m², efforts N or N·m, gravity m/s² — always SI. The JSON Schema in
//! `schema/robot.schema.json` is generated from these types.

use schemars::JsonSchema;
use serde::{de, Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;

use super::units::Units;

/// How the rows of the table are to be read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "lowercase")]
pub enum Convention {
    /// Standard (distal) DH as in the textbook: Rz(θ) Tz(s) Tx(a) Rx(α).
    #[default]
    Standard,
    /// Modified (proximal, Craig) DH: Rx(α_{i−1}) Tx(a_{i−1}) Rz(θ_i) Tz(s_i).
    Modified,
    /// General joints: origin xyz + rpy and an axis (URDF-like).
    General,
}

/// A DH parameter: a fixed value (file units) or the joint variable `q`.
#[derive(Debug, Clone, Copy, PartialEq, JsonSchema)]
#[schemars(untagged)]
pub enum Param {
    /// A fixed value in file units.
    Value(f64),
    /// The joint variable; written `q` in the file.
    #[schemars(with = "QVar")]
    Variable,
}

/// The string `q`.
#[derive(JsonSchema)]
#[allow(dead_code)]
enum QVar {
    #[serde(rename = "q")]
    Q,
}

impl Param {
    pub fn is_variable(&self) -> bool {
        matches!(self, Param::Variable)
    }
    /// The fixed value, or 0 for the variable.
    pub fn value(&self) -> f64 {
        match self {
            Param::Value(v) => *v,
            Param::Variable => 0.0,
        }
    }
}

impl Serialize for Param {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Param::Value(v) => s.serialize_f64(*v),
            Param::Variable => s.serialize_str("q"),
        }
    }
}

impl<'de> Deserialize<'de> for Param {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl de::Visitor<'_> for V {
            type Value = Param;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                write!(f, "a number or `q` (the joint variable)")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Param, E> {
                Ok(Param::Value(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Param, E> {
                Ok(Param::Value(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Param, E> {
                Ok(Param::Value(v as f64))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Param, E> {
                if v == "q" {
                    Ok(Param::Variable)
                } else {
                    Err(E::custom(format!(
                        "`{v}` is neither a number nor `q` (the joint variable)"
                    )))
                }
            }
        }
        d.deserialize_any(V)
    }
}

/// Joint type in the general form.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum JointType {
    Revolute,
    Prismatic,
}

/// Inertial data of the link a joint moves, in that link's frame (frame i).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LinkDescription {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass in the link frame, file length units.
    #[serde(default)]
    pub com: [f64; 3],
    /// Inertia about the centre of mass in the link frame, kg·m²: a 3x3 matrix or
    /// `[Ixx, Iyy, Izz, Ixy, Iyz, Ixz]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<serde_json::Value>,
}

/// Drive motor reflected through its gearbox.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MotorDescription {
    /// Rotor inertia, kg·m² (motor side).
    pub inertia: f64,
    /// Gear ratio (motor speed / joint speed).
    #[serde(default = "one")]
    pub gear_ratio: f64,
}

fn one() -> f64 {
    1.0
}

/// Joint friction (joint side, SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(deny_unknown_fields)]
pub struct FrictionDescription {
    /// Viscous coefficient, N·m·s/rad (revolute) or N·s/m (prismatic).
    #[serde(default)]
    pub viscous: f64,
    /// Coulomb friction, N·m or N.
    #[serde(default)]
    pub coulomb: f64,
}

/// One kinematic pair (joint) row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(deny_unknown_fields)]
pub struct JointRow {
    /// Joint name (default `q1`, `q2`, …).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// θ (file angle unit) or `q` for a revolute joint. DH conventions only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub theta: Option<Param>,
    /// S, the DH d (file length unit) or `q` for a prismatic joint. DH conventions only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub s: Option<Param>,
    /// a (file length unit). DH conventions only; in modified DH the previous axis' a.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub a: Option<f64>,
    /// α (file angle unit). DH conventions only; in modified DH the previous axis' α.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha: Option<f64>,
    /// Joint type (general convention only).
    #[serde(default, rename = "type", skip_serializing_if = "Option::is_none")]
    pub joint_type: Option<JointType>,
    /// Joint origin in the parent link frame, file length units (general convention).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub xyz: Option<[f64; 3]>,
    /// Joint origin orientation roll-pitch-yaw, Rz(y)Ry(p)Rx(r), file angle units (general).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rpy: Option<[f64; 3]>,
    /// Joint axis in the joint origin frame (general convention), any length > 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axis: Option<[f64; 3]>,
    /// Added to q (file units): the value the table's variable takes at q = 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<f64>,
    /// [q_min, q_max] in file units.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limits: Option<Vec<f64>>,
    /// Largest |q̇|, file units per second.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity_limit: Option<f64>,
    /// Largest |q̈|, file units per second².
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acceleration_limit: Option<f64>,
    /// Largest |drive force|, N·m (revolute) or N (prismatic).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub effort_limit: Option<f64>,
    /// Inertial data of the link this joint moves.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub link: Option<LinkDescription>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub motor: Option<MotorDescription>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub friction: Option<FrictionDescription>,
}

/// A fixed transform: `xyz` + `rpy` (file units) or a 4x4 `matrix` (translation in file
/// length units).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(deny_unknown_fields)]
pub struct TransformDescription {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub xyz: Option<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rpy: Option<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub matrix: Option<[[f64; 4]; 4]>,
}

/// What loading does with link inertias that break the triangle inequality of principal
/// moments (I1 + I2 ≥ I3), which no rigid body does but published data often does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "lowercase")]
pub enum InertiaCheck {
    /// Load the robot and note each such link (a warning in Python).
    #[default]
    Warn,
    /// Refuse the robot, naming the link and its principal moments.
    Strict,
}

impl InertiaCheck {
    fn is_default(&self) -> bool {
        *self == InertiaCheck::Warn
    }
}

fn default_gravity() -> [f64; 3] {
    [0.0, 0.0, -9.81]
}

/// A robot file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RobotDescription {
    /// Short name (used by the zoo and in reports).
    pub name: String,
    /// What the robot is.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// Where the parameters come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    #[serde(default)]
    pub convention: Convention,
    #[serde(default)]
    pub units: Units,
    /// Gravitational acceleration in the base frame, m/s².
    #[serde(default = "default_gravity")]
    pub gravity: [f64; 3],
    /// World (cell) frame → robot base frame.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<TransformDescription>,
    /// Last link frame → tool (gripper centre) frame.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tool: Option<TransformDescription>,
    /// `warn` (default): a link inertia that breaks the triangle inequality of principal
    /// moments loads with a note; `strict`: it is an error. A negative principal moment is
    /// always an error.
    #[serde(default, skip_serializing_if = "InertiaCheck::is_default")]
    pub inertia_check: InertiaCheck,
    /// Named joint configurations (`qz`, `qr` …: one value per joint, in the file's
    /// units). Not part of the kinematic model: the Python package validates them against
    /// the joints and limits and carries them (docs/robot-file.md); the core only accepts
    /// the field, so every robot file reads the same from Rust and from Python.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(skip)]
    pub configs: Option<serde_json::Value>,
    /// One row per kinematic pair, base to gripper.
    pub joints: Vec<JointRow>,
}
