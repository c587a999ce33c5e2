//! Platform and motion files (YAML or JSON, read through `robocell-doc`).
//!
//! Platform file (lengths in `units.length`, angles in `units.angle`):
//!
//! ```yaml
//! name: demo hexapod
//! units: {length: mm, angle: deg}      # length: mm | m; angle: deg | rad
//! leg_length: [400, 700]               # default [min, max] for every leg
//! legs:                                # n ≥ 3; A_i in O0, B_i in OC
//!   - {base: [500, 0, 0], platform: [200, 50, 0], length: [420, 680]}   # length optional
//!   - ...
//! # or, instead of `legs`, a generator:
//! # generator: {type: gough_stewart, base_radius: 500, platform_radius: 300,
//! #             base_spacing: 20, platform_spacing: 20}
//! #   types: gough_stewart (6-6), six_three (base_spacing), three_three, npod (legs, twist)
//! joint_cone: {base: 45, platform: 45, base_axis: [0, 0, 1], platform_axis: [0, 0, -1]}  # optional
//! home: {position: [0, 0, 550], orientation: {axis_angles: [90, 90, 90]}}
//! ```
//!
//! An orientation is a map with exactly one of `axis_angles`, `virtual`, `rpy`,
//! `zxz`, `quaternion`, `matrix` (see [`crate::orientation`]).
//!
//! Motion file:
//!
//! ```yaml
//! units: {length: mm, angle: deg}
//! orientation: axis_angles     # form of the orientation columns (default axis_angles)
//! law: quintic                 # table (rows used as samples) | quintic (rows are waypoints)
//! dt: 0.01                     # s, sampling of the quintic law
//! points:                      # [t, x, y, z, orientation...]
//!   - [0.0, 0, 0, 550, 90, 90, 90]
//!   - [1.0, 50, 0, 600, 80, 90, 90]
//! ```

use std::path::Path;

use nalgebra::{Matrix3, Vector3};
use robocell_doc::Document;
use schemars::JsonSchema;
use serde::Deserialize;

use crate::error::Result;
use crate::generators::{self, Layout};
use crate::inverse::{pose_of_row, PoseForm};
use crate::motion::quintic_law;
use crate::orientation::Orientation;
use crate::platform::{JointCone, NPod, Pose};

/// Most samples of a motion on the quintic law (`dt` over the motion; docs/limits.md).
pub const MAX_MOTION_SAMPLES: usize = 1_000_000;

#[derive(Debug, Clone, Copy, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
enum LengthUnit {
    Mm,
    M,
}

#[derive(Debug, Clone, Copy, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
enum AngleUnit {
    Deg,
    Rad,
}

#[derive(Debug, Clone, Copy, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
struct Units {
    /// Unit of every length in the file: `mm` or `m`.
    length: LengthUnit,
    /// Unit of every angle in the file: `deg` or `rad`.
    angle: AngleUnit,
}

impl Units {
    fn length(&self) -> f64 {
        match self.length {
            LengthUnit::Mm => 1e-3,
            LengthUnit::M => 1.0,
        }
    }
    fn angle(&self) -> f64 {
        match self.angle {
            AngleUnit::Deg => std::f64::consts::PI / 180.0,
            AngleUnit::Rad => 1.0,
        }
    }
}

#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
struct LegDesc {
    /// Base joint centre A_i in the base frame O0.
    base: [f64; 3],
    /// Platform joint centre B_i in the platform frame OC.
    platform: [f64; 3],
    /// Leg length limits `[min, max]` (overrides `leg_length`).
    length: Option<[f64; 2]>,
}

#[derive(Debug, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
enum GeneratorDesc {
    GoughStewart {
        base_radius: f64,
        platform_radius: f64,
        base_spacing: f64,
        platform_spacing: f64,
    },
    SixThree {
        base_radius: f64,
        platform_radius: f64,
        base_spacing: f64,
    },
    ThreeThree {
        base_radius: f64,
        platform_radius: f64,
    },
    Npod {
        legs: usize,
        base_radius: f64,
        platform_radius: f64,
        twist: f64,
    },
}

#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
struct ConeDesc {
    /// Largest angle between a leg and its base joint axis.
    base: Option<f64>,
    /// Largest angle between a leg and its platform joint axis.
    platform: Option<f64>,
    /// Base joint axis in O0 (default [0, 0, 1]).
    base_axis: Option<[f64; 3]>,
    /// Platform joint axis in OC (default [0, 0, -1]).
    platform_axis: Option<[f64; 3]>,
}

#[derive(Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
struct OrientationDesc {
    axis_angles: Option<[f64; 3]>,
    #[serde(rename = "virtual")]
    virtual_angles: Option<[f64; 3]>,
    rpy: Option<[f64; 3]>,
    zxz: Option<[f64; 3]>,
    quaternion: Option<[f64; 4]>,
    matrix: Option<[[f64; 3]; 3]>,
}

#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
struct HomeDesc {
    /// Position of the platform origin O_C in O0.
    position: [f64; 3],
    /// Orientation: exactly one form (default: axes parallel to the base).
    orientation: Option<OrientationDesc>,
}

/// A parallel n-pod platform (robocell platform file).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
struct PlatformFile {
    /// Name of the platform.
    name: Option<String>,
    /// Units of the numbers in the file.
    units: Units,
    /// Default leg length limits `[min, max]` for every leg.
    leg_length: Option<[f64; 2]>,
    /// The legs (n ≥ 3); or give `generator`.
    legs: Option<Vec<LegDesc>>,
    /// A generated layout instead of `legs`.
    generator: Option<GeneratorDesc>,
    /// Optional joint cone limits.
    joint_cone: Option<ConeDesc>,
    /// Home pose.
    home: HomeDesc,
}

fn orientation(
    doc: &Document,
    path: &str,
    o: &OrientationDesc,
    units: &Units,
) -> Result<Orientation> {
    let k = units.angle();
    let a3 = |v: [f64; 3]| [v[0] * k, v[1] * k, v[2] * k];
    let mut found: Vec<Orientation> = Vec::new();
    if let Some(v) = o.axis_angles {
        found.push(Orientation::AxisAngles(a3(v)));
    }
    if let Some(v) = o.virtual_angles {
        found.push(Orientation::Virtual(a3(v)));
    }
    if let Some(v) = o.rpy {
        found.push(Orientation::Rpy(a3(v)));
    }
    if let Some(v) = o.zxz {
        found.push(Orientation::Zxz(a3(v)));
    }
    if let Some(v) = o.quaternion {
        found.push(Orientation::Quaternion(v));
    }
    if let Some(m) = o.matrix {
        found.push(Orientation::Matrix(Matrix3::new(
            m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
        )));
    }
    match found.as_slice() {
        [one] => Ok(*one),
        [] => Err(doc
            .error_at(path, "give exactly one of axis_angles, virtual, rpy, zxz, quaternion, matrix")
            .into()),
        _ => Err(doc
            .error_at(path, "give only one orientation form (axis_angles, virtual, rpy, zxz, quaternion or matrix)")
            .into()),
    }
}

/// A generator's radii are lengths > 0 (named at their own field, not as a leg-length
/// problem of the layout they would give).
fn check_radii(doc: &Document, g: &GeneratorDesc) -> Result<()> {
    let (rb, rp) = match *g {
        GeneratorDesc::GoughStewart {
            base_radius,
            platform_radius,
            ..
        }
        | GeneratorDesc::SixThree {
            base_radius,
            platform_radius,
            ..
        }
        | GeneratorDesc::ThreeThree {
            base_radius,
            platform_radius,
        }
        | GeneratorDesc::Npod {
            base_radius,
            platform_radius,
            ..
        } => (base_radius, platform_radius),
    };
    for (name, r) in [("base_radius", rb), ("platform_radius", rp)] {
        if r.is_nan() || r <= 0.0 {
            return Err(doc
                .error_at(
                    &format!("generator.{name}"),
                    format!("{name} = {r} must be > 0 (a circle's radius)"),
                )
                .into());
        }
    }
    Ok(())
}

/// Read a platform file.
pub fn read_platform(path: &Path) -> Result<NPod> {
    platform_from_doc(&Document::read(path)?)
}

/// Parse platform text (YAML or JSON); `file` names it in messages.
pub fn parse_platform(text: &str, file: &str) -> Result<NPod> {
    platform_from_doc(&Document::parse(text, file)?)
}

/// Build a platform from a parsed document.
pub fn platform_from_doc(doc: &Document) -> Result<NPod> {
    let f: PlatformFile = doc.deserialize()?;
    let lu = f.units.length();
    let au = f.units.angle();
    let v3 = |v: [f64; 3]| Vector3::new(v[0] * lu, v[1] * lu, v[2] * lu);
    let home_o = match &f.home.orientation {
        Some(o) => orientation(doc, "home.orientation", o, &f.units)?,
        None => Orientation::Virtual([0.0; 3]),
    };
    let home = Pose::new(v3(f.home.position), &home_o)
        .map_err(|e| doc.error_at("home.orientation", e.to_string()))?;
    let cone = match &f.joint_cone {
        None => None,
        Some(c) => {
            let unit = |v: Option<[f64; 3]>, d: Vector3<f64>, p: &str| -> Result<Vector3<f64>> {
                match v {
                    None => Ok(d),
                    Some(v) => {
                        let v = Vector3::new(v[0], v[1], v[2]);
                        let n = v.norm();
                        if n < 1e-12 {
                            return Err(doc.error_at(p, "the joint axis must not be zero").into());
                        }
                        Ok(v / n)
                    }
                }
            };
            Some(JointCone {
                base_max: c.base.map(|v| v * au),
                platform_max: c.platform.map(|v| v * au),
                base_axis: unit(c.base_axis, Vector3::z(), "joint_cone.base_axis")?,
                platform_axis: unit(c.platform_axis, -Vector3::z(), "joint_cone.platform_axis")?,
            })
        }
    };
    let default_limits = f.leg_length.map(|[a, b]| [a * lu, b * lu]);
    let name = f.name.clone().unwrap_or_else(|| doc.file.clone());
    let (base, plat, limits, remap) = match (&f.legs, &f.generator) {
        (Some(_), Some(_)) => {
            return Err(doc
                .error_at("generator", "give either `legs` or `generator`, not both")
                .into())
        }
        (None, None) => {
            return Err(doc
                .error_at(
                    "",
                    "the platform needs `legs` (a list of joint pairs) or a `generator`",
                )
                .into())
        }
        (Some(legs), None) => {
            let mut limits = Vec::with_capacity(legs.len());
            for (i, l) in legs.iter().enumerate() {
                match (l.length, default_limits) {
                    (Some([a, b]), _) => limits.push([a * lu, b * lu]),
                    (None, Some(d)) => limits.push(d),
                    (None, None) => {
                        return Err(doc
                            .error_at(
                                &format!("legs[{i}]"),
                                "no length limits: give `length: [min, max]` here or `leg_length` for all legs",
                            )
                            .into())
                    }
                }
            }
            (
                legs.iter().map(|l| v3(l.base)).collect::<Vec<_>>(),
                legs.iter().map(|l| v3(l.platform)).collect::<Vec<_>>(),
                limits,
                false,
            )
        }
        (None, Some(g)) => {
            let Some(lim) = default_limits else {
                return Err(doc
                    .error_at(
                        "leg_length",
                        "a generated platform needs `leg_length: [min, max]`",
                    )
                    .into());
            };
            check_radii(doc, g)?;
            let layout = |rb: f64, rp: f64| Layout {
                base_radius: rb * lu,
                platform_radius: rp * lu,
                height: 1.0,
                limits: [0.0, f64::MAX],
                cone: None,
            };
            let to_deg = au.to_degrees();
            let gen = match *g {
                GeneratorDesc::GoughStewart {
                    base_radius,
                    platform_radius,
                    base_spacing,
                    platform_spacing,
                } => generators::gough_stewart(
                    &layout(base_radius, platform_radius),
                    base_spacing * to_deg,
                    platform_spacing * to_deg,
                ),
                GeneratorDesc::SixThree {
                    base_radius,
                    platform_radius,
                    base_spacing,
                } => generators::six_three(
                    &layout(base_radius, platform_radius),
                    base_spacing * to_deg,
                ),
                GeneratorDesc::ThreeThree {
                    base_radius,
                    platform_radius,
                } => generators::three_three(&layout(base_radius, platform_radius)),
                GeneratorDesc::Npod {
                    legs,
                    base_radius,
                    platform_radius,
                    twist,
                } => generators::npod(&layout(base_radius, platform_radius), legs, twist * to_deg),
            }
            .map_err(|e| {
                // Keep the message, not the field path of the generated layout.
                let m = e.to_string();
                let m = match m.strip_prefix("at `") {
                    Some(rest) => rest
                        .split_once("`: ")
                        .map_or(m.clone(), |(_, msg)| msg.to_string()),
                    None => m,
                };
                doc.error_at("generator", m)
            })?;
            let n = gen.legs();
            (
                gen.base().to_vec(),
                gen.platform().to_vec(),
                vec![lim; n],
                true,
            )
        }
    };
    NPod::validated(name, base, plat, limits, cone, home).map_err(|e| {
        let path = if remap && e.path.starts_with("legs") {
            "generator".to_string()
        } else if !remap
            && e.path.starts_with("legs[")
            && e.path.ends_with(".length")
            && f.legs.as_ref().is_some_and(|l| {
                leg_index(&e.path)
                    .and_then(|i| l.get(i))
                    .is_some_and(|l| l.length.is_none())
            })
        {
            "leg_length".to_string()
        } else {
            e.path
        };
        doc.error_at(&path, e.message).into()
    })
}

fn leg_index(path: &str) -> Option<usize> {
    let s = path.strip_prefix("legs[")?;
    s[..s.find(']')?].parse().ok()
}

#[derive(Debug, Clone, Copy, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
enum LawDesc {
    Table,
    Quintic,
}

/// A platform motion X(t) (robocell motion file).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
struct MotionFile {
    /// Units of the numbers in the file.
    units: Units,
    /// Orientation form of the rows: axis_angles (default), virtual, rpy, zxz, quaternion, matrix.
    orientation: Option<String>,
    /// `table` (rows are samples, default) or `quintic` (rows are waypoints).
    law: Option<LawDesc>,
    /// Sampling step of the quintic law (s, default 0.01).
    dt: Option<f64>,
    /// Rows `[t, x, y, z, orientation...]`.
    points: Vec<Vec<f64>>,
}

/// A motion X(t) sampled as a time table of poses (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct MotionTable {
    /// Sample times (s), strictly increasing.
    pub t: Vec<f64>,
    /// Pose at each time.
    pub poses: Vec<Pose>,
}

/// Read a motion file.
pub fn read_motion(path: &Path) -> Result<MotionTable> {
    motion_from_doc(&Document::read(path)?)
}

/// Parse motion text (YAML or JSON).
pub fn parse_motion(text: &str, file: &str) -> Result<MotionTable> {
    motion_from_doc(&Document::parse(text, file)?)
}

/// Build a motion table from a parsed document.
pub fn motion_from_doc(doc: &Document) -> Result<MotionTable> {
    let f: MotionFile = doc.deserialize()?;
    let form = PoseForm::parse(f.orientation.as_deref().unwrap_or("axis_angles"))
        .map_err(|e| doc.error_at("orientation", e.to_string()))?;
    let w = form.width() + 1;
    if f.points.len() < 2 {
        return Err(doc
            .error_at("points", "a motion needs at least 2 points")
            .into());
    }
    let lu = f.units.length();
    let au = f.units.angle();
    let mut rows: Vec<(f64, Vec<f64>)> = Vec::with_capacity(f.points.len());
    for (k, r) in f.points.iter().enumerate() {
        let p = format!("points[{k}]");
        if r.len() != w {
            return Err(doc
                .error_at(
                    &p,
                    format!(
                        "a row has {w} numbers [t, x, y, z, {} orientation], got {}",
                        form.name(),
                        r.len()
                    ),
                )
                .into());
        }
        if let Some((_, prev)) = rows.last().map(|x| (0, x.0)) {
            if !(r[0] > prev) {
                return Err(doc
                    .error_at(
                        &format!("{p}[0]"),
                        format!("time {} s is not after the previous {} s", r[0], prev),
                    )
                    .into());
            }
        }
        let mut x: Vec<f64> = r[1..].to_vec();
        for v in &mut x[..3] {
            *v *= lu;
        }
        if form.is_angles() {
            for v in &mut x[3..] {
                *v *= au;
            }
        }
        rows.push((r[0], x));
    }
    let samples: Vec<(f64, Vec<f64>)> = match f.law.unwrap_or(LawDesc::Table) {
        LawDesc::Table => rows,
        LawDesc::Quintic => {
            if !form.is_angles() {
                return Err(doc
                    .error_at("law", "the quintic law interpolates each coordinate; use a 3-angle orientation form")
                    .into());
            }
            let dt = f.dt.unwrap_or(0.01);
            if !(dt > 0.0) {
                return Err(doc
                    .error_at("dt", format!("dt = {dt} s must be > 0"))
                    .into());
            }
            let span = rows.last().map_or(0.0, |r| r.0) - rows[0].0;
            let needed = (span / dt).ceil() + 1.0;
            if needed > MAX_MOTION_SAMPLES as f64 {
                return Err(doc
                    .error_at(
                        "dt",
                        format!(
                            "dt = {dt:e} s over {span} s would need {needed:e} samples; \
                             the limit is {MAX_MOTION_SAMPLES} (use a larger dt)"
                        ),
                    )
                    .into());
            }
            quintic_law(&rows, dt).map_err(|e| doc.error_at("points", e.to_string()))?
        }
    };
    let mut t = Vec::with_capacity(samples.len());
    let mut poses = Vec::with_capacity(samples.len());
    for (k, (tk, x)) in samples.iter().enumerate() {
        let pose = pose_of_row(form, x).map_err(|e| {
            let what = if matches!(f.law, Some(LawDesc::Quintic)) {
                format!("at t = {tk} s on the quintic law: {e}")
            } else {
                e.to_string()
            };
            let path = if matches!(f.law, Some(LawDesc::Quintic)) {
                "points".to_string()
            } else {
                format!("points[{k}]")
            };
            doc.error_at(&path, what)
        })?;
        t.push(*tk);
        poses.push(pose);
    }
    Ok(MotionTable { t, poses })
}

/// JSON Schema of the platform file (generated from the description types).
pub fn platform_schema() -> String {
    let s = schemars::schema_for!(PlatformFile);
    serde_json::to_string_pretty(&s).unwrap_or_default()
}

/// JSON Schema of the motion file (generated from the description types).
pub fn motion_schema() -> String {
    let s = schemars::schema_for!(MotionFile);
    serde_json::to_string_pretty(&s).unwrap_or_default()
}
