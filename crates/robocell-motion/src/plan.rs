//! The motion plan file read by `robocell traj plan.yaml` (YAML or JSON, through
//! `robocell-doc`, so every error names file, line, column and field path).
//! Every field is documented in `docs/motion.md`.
//!
//! ```yaml
//! units: deg                  # rad (default) or deg: angles, velocities, limits
//! joints: [q1, q2]            # optional names; their count must match the points
//! family: 4-3-4               # or `degrees: [4, 3, 3, 4]` with `knots:` (null = free)
//! times: [0, 0.5, 2.0, 2.5]   # knot times, s
//! points:                     # every knot, or A_H, A_Y, A_П, A_K for free-interior families
//!   - [0, 0]
//!   - [5, 10]
//!   - [80, 60]
//!   - [90, 70]
//! start: {qd: [0, 0], qdd: [0, 0]}   # optional; default zero
//! end:   {qd: [0, 0], qdd: [0, 0]}
//! limits: {qd_max: [120, 120], qdd_max: [400, 400]}
//! scale: uniform              # none (default) | uniform | per_segment
//! samples: 201                # samples for --csv/--plot
//! ```

use std::path::Path;

use serde::Deserialize;

use robocell_doc::{DocError, Document};

use crate::error::{MotionError, Result};
use crate::limits::Limits;
use crate::spline::{family_spec, Spline, SplineSpec};
use crate::time_scaling::{scale_to_limits, ScaleMode};

/// Most samples a plan may ask for (`samples:`; docs/limits.md).
pub const MAX_PLAN_SAMPLES: usize = 1_000_000;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Ends {
    qd: Option<Vec<f64>>,
    qdd: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LimitsFile {
    q_min: Option<Vec<f64>>,
    q_max: Option<Vec<f64>>,
    qd_max: Option<Vec<f64>>,
    qdd_max: Option<Vec<f64>>,
    jerk_max: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PlanFile {
    #[serde(default)]
    units: Option<String>,
    #[serde(default)]
    joints: Option<Vec<String>>,
    family: Option<String>,
    degrees: Option<Vec<usize>>,
    times: Vec<f64>,
    points: Option<Vec<Vec<f64>>>,
    knots: Option<Vec<Option<Vec<f64>>>>,
    start: Option<Ends>,
    end: Option<Ends>,
    limits: Option<LimitsFile>,
    scale: Option<String>,
    samples: Option<usize>,
}

/// A plan read from a file: the spline (already scaled if the file asks), the
/// limits, and how to report (all values internally SI; `unit_scale` converts
/// the file's angle unit to rad: value_SI = value_file × unit_scale).
#[derive(Debug, Clone)]
pub struct Plan {
    /// The spline as planned from the file's times.
    pub planned: Spline,
    /// The spline after the requested scaling (same as `planned` for `scale: none`).
    pub spline: Spline,
    pub limits: Limits,
    pub scale: Option<ScaleMode>,
    pub joints: Vec<String>,
    pub units: String,
    pub unit_scale: f64,
    pub samples: usize,
    /// Label of the family (`4-3-4`, or the degrees joined by `-`).
    pub family: String,
}

/// Read and plan a file.
pub fn read_plan(path: &Path) -> Result<Plan> {
    let doc = Document::read(path)?;
    plan_document(&doc)
}

/// Parse and plan text (`file` names it in messages).
pub fn parse_plan(text: &str, file: &str) -> Result<Plan> {
    let doc = Document::parse(text, file)?;
    plan_document(&doc)
}

/// A spline error located in the plan: at the field its message names
/// (`times[3] = …`, `degrees[0] = …`, `family `x`: …`), else at `path`.
fn at(doc: &Document, path: &str, e: MotionError) -> MotionError {
    match e {
        MotionError::Doc(d) => MotionError::Doc(d),
        other => {
            let m = other.to_string();
            let field = field_named(&m).unwrap_or(path).to_string();
            MotionError::Doc(doc.error_at(&field, m))
        }
    }
}

/// The plan field a message starts with, if any.
fn field_named(message: &str) -> Option<&str> {
    let head = message.split([' ', ':']).next()?;
    let root = head.split('[').next()?;
    let indexed = head.contains('[') && matches!(root, "times" | "degrees" | "knots" | "points");
    let unknown_family = root == "family" && message.contains("expected degrees like");
    (indexed || unknown_family).then_some(head)
}

fn doc_err(doc: &Document, path: &str, msg: impl Into<String>) -> MotionError {
    MotionError::Doc(doc.error_at(path, msg))
}

fn plan_document(doc: &Document) -> Result<Plan> {
    let f: PlanFile = doc.deserialize()?;
    let (units, unit_scale) = match f.units.as_deref().unwrap_or("rad") {
        "rad" => ("rad".to_string(), 1.0),
        "deg" => ("deg".to_string(), std::f64::consts::PI / 180.0),
        other => {
            return Err(doc_err(
                doc,
                "units",
                format!("unknown unit `{other}`; expected rad or deg"),
            ))
        }
    };
    let conv = |v: &[f64]| -> Vec<f64> { v.iter().map(|x| x * unit_scale).collect() };
    for (i, t) in f.times.iter().enumerate() {
        if i > 0 && *t <= f.times[i - 1] {
            return Err(doc_err(
                doc,
                &format!("times[{i}]"),
                format!(
                    "knot times must increase strictly: {t} ≤ {} (times[{}])",
                    f.times[i - 1],
                    i - 1
                ),
            ));
        }
    }
    let (mut spec, family, rows_path): (SplineSpec, String, &str) = match (&f.family, &f.degrees) {
        (Some(_), Some(_)) => {
            return Err(doc_err(
                doc,
                "degrees",
                "give either `family` or `degrees`, not both",
            ))
        }
        (None, None) => {
            return Err(doc_err(
                doc,
                "",
                "missing `family` (e.g. 4-3-4) or `degrees` (e.g. [4, 3, 3, 4])",
            ))
        }
        (Some(fam), None) => {
            if f.knots.is_some() {
                return Err(doc_err(
                    doc,
                    "knots",
                    "`knots` goes with `degrees`; with `family` give `points`",
                ));
            }
            let pts = f.points.as_ref().ok_or_else(|| {
                doc_err(
                    doc,
                    "family",
                    "missing `points` (joint values at the characteristic points)",
                )
            })?;
            let pts: Vec<Vec<f64>> = pts.iter().map(|p| conv(p)).collect();
            let spec = family_spec(fam, &f.times, &pts).map_err(|e| at(doc, "points", e))?;
            (spec, fam.clone(), "points")
        }
        (None, Some(deg)) => {
            if f.points.is_some() {
                return Err(doc_err(
                    doc,
                    "points",
                    "`points` goes with `family`; with `degrees` give `knots` (null = free)",
                ));
            }
            let knots = f.knots.as_ref().ok_or_else(|| {
                doc_err(
                    doc,
                    "degrees",
                    "missing `knots` (one row per knot, null for a free knot)",
                )
            })?;
            if knots.len() < 2 {
                return Err(doc_err(
                    doc,
                    "knots",
                    format!("{} knot(s); a spline needs at least 2", knots.len()),
                ));
            }
            for i in [0, knots.len() - 1] {
                if knots[i].is_none() {
                    return Err(doc_err(
                        doc,
                        &format!("knots[{i}]"),
                        "the first and last knots must be prescribed (q_H and q_K), not null",
                    ));
                }
            }
            let n = knots.first().and_then(|k| k.as_ref()).map_or(0, Vec::len);
            let z = Some(vec![0.0; n]);
            let spec = SplineSpec {
                times: f.times.clone(),
                degrees: deg.clone(),
                knots: knots.iter().map(|k| k.as_ref().map(|v| conv(v))).collect(),
                start_qd: z.clone(),
                start_qdd: z.clone(),
                end_qd: z.clone(),
                end_qdd: z,
                via: Vec::new(),
            };
            let label = deg
                .iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join("-");
            (spec, label, "knots")
        }
    };
    let n = spec.n_joints();
    let rows: Vec<Option<Vec<f64>>> = match rows_path {
        "points" => f.points.iter().flatten().map(|p| Some(p.clone())).collect(),
        _ => f.knots.clone().unwrap_or_default(),
    };
    for (i, r) in rows.iter().enumerate() {
        if let Some(r) = r {
            if r.len() != n {
                return Err(doc_err(
                    doc,
                    &format!("{rows_path}[{i}]"),
                    format!("{} joint values, {rows_path}[0] has {n}", r.len()),
                ));
            }
        }
    }
    let joints = match f.joints {
        Some(j) if j.len() != n => {
            return Err(doc_err(
                doc,
                "joints",
                format!("{} joint names, the points have {n} joints", j.len()),
            ))
        }
        Some(j) => j,
        None => (1..=n).map(|i| format!("q{i}")).collect(),
    };
    let check_len = |v: &Option<Vec<f64>>, path: &str| -> Result<Option<Vec<f64>>> {
        match v {
            Some(v) if v.len() != n => Err(doc_err(
                doc,
                path,
                format!("{} values, expected {n} (one per joint)", v.len()),
            )),
            Some(v) => Ok(Some(conv(v))),
            None => Ok(None),
        }
    };
    if let Some(s) = &f.start {
        if let Some(v) = check_len(&s.qd, "start.qd")? {
            spec.start_qd = Some(v);
        }
        if let Some(v) = check_len(&s.qdd, "start.qdd")? {
            spec.start_qdd = Some(v);
        }
    }
    if let Some(s) = &f.end {
        if let Some(v) = check_len(&s.qd, "end.qd")? {
            spec.end_qd = Some(v);
        }
        if let Some(v) = check_len(&s.qdd, "end.qdd")? {
            spec.end_qdd = Some(v);
        }
    }
    let limits = match &f.limits {
        None => Limits::default(),
        Some(l) => {
            let lim = Limits {
                q_min: check_len(&l.q_min, "limits.q_min")?,
                q_max: check_len(&l.q_max, "limits.q_max")?,
                qd_max: check_len(&l.qd_max, "limits.qd_max")?,
                qdd_max: check_len(&l.qdd_max, "limits.qdd_max")?,
                jerk_max: check_len(&l.jerk_max, "limits.jerk_max")?,
            };
            for (name, v) in [
                ("qd_max", &lim.qd_max),
                ("qdd_max", &lim.qdd_max),
                ("jerk_max", &lim.jerk_max),
            ] {
                if let Some(i) = v.as_ref().and_then(|v| v.iter().position(|x| *x <= 0.0)) {
                    return Err(doc_err(
                        doc,
                        &format!("limits.{name}[{i}]"),
                        "a limit must be > 0",
                    ));
                }
            }
            if let (Some(lo), Some(hi)) = (&lim.q_min, &lim.q_max) {
                if let Some(i) = (0..n).find(|&i| lo[i] > hi[i]) {
                    return Err(doc_err(
                        doc,
                        &format!("limits.q_min[{i}]"),
                        format!(
                            "q_min {} > q_max {}; need q_min ≤ q_max",
                            lo[i] / unit_scale,
                            hi[i] / unit_scale
                        ),
                    ));
                }
            }
            lim
        }
    };
    let scale = match f.scale.as_deref() {
        None | Some("none") => None,
        Some(s) => Some(
            ScaleMode::parse(s)
                .map_err(|e| at(doc, "scale", MotionError::Input(format!("{e}; or none"))))?,
        ),
    };
    let planned = Spline::plan(spec).map_err(|e| {
        let path = match &e {
            MotionError::System(_) if f.family.is_some() => "family",
            MotionError::System(_) => "degrees",
            _ => rows_path,
        };
        at(doc, path, e)
    })?;
    let spline = match scale {
        None => planned.clone(),
        Some(mode) => {
            let (v, a) = match (&limits.qd_max, &limits.qdd_max) {
                (Some(v), Some(a)) => (v, a),
                _ => {
                    return Err(doc_err(
                        doc,
                        "scale",
                        "scaling needs limits.qd_max and limits.qdd_max",
                    ))
                }
            };
            scale_to_limits(&planned, v, a, mode).map_err(|e| at(doc, "scale", e))?
        }
    };
    let samples = f.samples.unwrap_or(201);
    if samples < 2 {
        return Err(doc_err(
            doc,
            "samples",
            format!("samples = {samples}; need at least 2"),
        ));
    }
    if samples > MAX_PLAN_SAMPLES {
        return Err(doc_err(
            doc,
            "samples",
            format!(
                "samples = {samples} would need {} MB of samples; the limit is {MAX_PLAN_SAMPLES}",
                samples
                    .saturating_mul(joints.len().max(1))
                    .saturating_mul(32)
                    / 1_000_000
            ),
        ));
    }
    Ok(Plan {
        planned,
        spline,
        limits,
        scale,
        joints,
        units,
        unit_scale,
        samples,
        family,
    })
}

/// Convenience for callers that hold a [`DocError`] only.
pub fn doc_error(e: &MotionError) -> Option<&DocError> {
    match e {
        MotionError::Doc(d) => Some(d),
        _ => None,
    }
}
