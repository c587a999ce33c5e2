//! Inverse kinematics (textbook lecture 8): `ik_*` functions over `_native.Robot`. Python wraps
//! them in `robocell.ik` and the `IKMethods` mixin of `robocell.Robot`. Structured
//! results cross as JSON text (decoded by the Python wrapper); the batched LM solver
//! returns numpy arrays. Long computations release the GIL.

use nalgebra::{Matrix3, Vector3};
use numpy::{
    PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray2, PyReadonlyArray3,
    PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use robocell_core::ik::{self, track, velocity, LmOptions, Mask};
use robocell_core::Pose;

use crate::errors;
use crate::robot::PyRobot;

fn json<T: serde::Serialize>(v: &T) -> PyResult<String> {
    serde_json::to_string(v).map_err(|e| errors::input(e.to_string()))
}

fn poses_from(t: &PyReadonlyArray3<'_, f64>, what: &str) -> PyResult<Vec<Pose>> {
    let s = t.shape();
    if s.len() != 3 || s[1] != 4 || s[2] != 4 {
        return Err(errors::input(format!(
            "{what} must have shape (N, 4, 4), got {s:?}"
        )));
    }
    let v: Vec<f64> = t.as_array().iter().copied().collect();
    if v.iter().any(|x| !x.is_finite()) {
        return Err(errors::input(format!("{what} has non-finite entries")));
    }
    Ok(v.chunks_exact(16).map(Pose::from_slice).collect())
}

fn pose_from(t: &PyReadonlyArray2<'_, f64>, what: &str) -> PyResult<Pose> {
    crate::robot::pose_from_array(t, what)
}

fn rot_from(m: &PyReadonlyArray2<'_, f64>) -> PyResult<Matrix3<f64>> {
    let s = m.shape();
    if !(s == [3, 3] || s == [4, 4]) {
        return Err(errors::input(format!(
            "R must have shape (3, 3) or (4, 4), got {s:?}"
        )));
    }
    let a = m.as_array();
    Ok(Matrix3::from_fn(|i, j| a[[i, j]]))
}

fn poses_array<'py>(py: Python<'py>, poses: &[Pose]) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let mut flat = vec![0.0; 16 * poses.len()];
    for (p, o) in poses.iter().zip(flat.chunks_exact_mut(16)) {
        p.write_matrix(o);
    }
    PyArray1::from_vec(py, flat).reshape([poses.len(), 4, 4])
}

fn table<'py>(py: Python<'py>, rows: &[Vec<f64>], n: usize) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    PyArray1::from_vec(py, flat).reshape([rows.len(), n])
}

fn rows_of(a: &PyReadonlyArray2<'_, f64>) -> Vec<Vec<f64>> {
    a.as_array()
        .rows()
        .into_iter()
        .map(|r| r.to_vec())
        .collect()
}

fn parse_mask(
    mask: Option<&str>,
    weights: Option<Vec<f64>>,
    axis: Option<Vec<f64>>,
) -> PyResult<Option<Mask>> {
    if let Some(w) = weights {
        if w.len() != 6 || w.iter().any(|v| !v.is_finite() || *v < 0.0) {
            return Err(errors::input(
                "weights must be 6 non-negative values for x, y, z, rx, ry, rz",
            ));
        }
        return Ok(Some(Mask::Weights([w[0], w[1], w[2], w[3], w[4], w[5]])));
    }
    if let Some(d) = axis {
        if d.len() != 3 || d.iter().any(|v| !v.is_finite()) || d.iter().all(|v| *v == 0.0) {
            return Err(errors::input("axis must be a non-zero 3-vector"));
        }
        return Ok(Some(Mask::PositionAxis([d[0], d[1], d[2]])));
    }
    match mask {
        None | Some("auto") => Ok(None),
        Some(m) => Mask::parse(m).map(Some).ok_or_else(|| {
            errors::input(format!(
                "unknown mask {m:?}: use auto, full, position, position+approach, or weights=/axis="
            ))
        }),
    }
}

#[allow(clippy::too_many_arguments)]
fn lm_options(
    tol_position: f64,
    tol_angle: f64,
    max_iterations: usize,
    max_searches: usize,
    mask: Option<Mask>,
    seed: u64,
    respect_limits: bool,
    posture: Option<Vec<f64>>,
    posture_gain: f64,
    diagnose: bool,
) -> LmOptions {
    LmOptions {
        tol_position,
        tol_angle,
        max_iterations,
        max_searches,
        mask,
        seed,
        respect_limits,
        posture,
        posture_gain,
        diagnose,
        ..LmOptions::default()
    }
}

/// (q, success, reason, iterations, searches, [position m, angle rad]).
type NearOut = (Vec<f64>, bool, String, usize, usize, [f64; 2]);
type Table2<'py> = Bound<'py, PyArray2<f64>>;

type LmOut<'py> = (
    Bound<'py, PyArray2<f64>>,
    Vec<bool>,
    Vec<String>,
    Vec<usize>,
    Vec<usize>,
    Bound<'py, PyArray2<f64>>,
);

/// Batched LM: targets (N, 4, 4) → (q (N, n), success, reason, iterations, searches,
/// residual (N, 2) [m, rad]).
#[pyfunction]
#[pyo3(signature = (robot, targets, q0=None, *, tol_position=1e-9, tol_angle=1e-9, max_iterations=30,
    max_searches=100, mask=None, weights=None, axis=None, seed=0, respect_limits=true, posture=None,
    posture_gain=0.0, diagnose=true))]
#[allow(clippy::too_many_arguments)]
fn ik_lm<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    targets: PyReadonlyArray3<'py, f64>,
    q0: Option<PyReadonlyArray2<'py, f64>>,
    tol_position: f64,
    tol_angle: f64,
    max_iterations: usize,
    max_searches: usize,
    mask: Option<String>,
    weights: Option<Vec<f64>>,
    axis: Option<Vec<f64>>,
    seed: u64,
    respect_limits: bool,
    posture: Option<Vec<f64>>,
    posture_gain: f64,
    diagnose: bool,
) -> PyResult<LmOut<'py>> {
    let poses = poses_from(&targets, "targets")?;
    let q0v: Option<Vec<f64>> = q0.map(|a| a.as_array().iter().copied().collect());
    let opts = lm_options(
        tol_position,
        tol_angle,
        max_iterations,
        max_searches,
        parse_mask(mask.as_deref(), weights, axis)?,
        seed,
        respect_limits,
        posture,
        posture_gain,
        diagnose,
    );
    let r = robot.inner.clone();
    let sols = py
        .detach(move || ik::ikine_lm_batch(&r, &poses, q0v.as_deref(), &opts))
        .map_err(errors::core)?;
    let n = robot.inner.n();
    let q: Vec<Vec<f64>> = sols.iter().map(|s| s.q.clone()).collect();
    let res: Vec<Vec<f64>> = sols
        .iter()
        .map(|s| vec![s.residual.position, s.residual.angle])
        .collect();
    Ok((
        table(py, &q, n)?,
        sols.iter().map(|s| s.success).collect(),
        sols.iter().map(|s| s.reason.as_str().to_string()).collect(),
        sols.iter().map(|s| s.iterations).collect(),
        sols.iter().map(|s| s.searches).collect(),
        table(py, &res, 2)?,
    ))
}

/// One LM solve of T (4, 4) without the batch machinery (the fast path of
/// `Robot.ikine_LM` for a single target) → (q, success, reason, iterations, searches,
/// [position m, angle rad]).
#[pyfunction]
#[pyo3(signature = (robot, target, q0=None, *, tol_position=1e-9, tol_angle=1e-9, max_iterations=30,
    max_searches=100, mask=None, weights=None, axis=None, seed=0, respect_limits=true, posture=None,
    posture_gain=0.0, diagnose=true))]
#[allow(clippy::too_many_arguments)]
fn ik_lm_one(
    py: Python<'_>,
    robot: &PyRobot,
    target: PyReadonlyArray2<'_, f64>,
    q0: Option<Vec<f64>>,
    tol_position: f64,
    tol_angle: f64,
    max_iterations: usize,
    max_searches: usize,
    mask: Option<String>,
    weights: Option<Vec<f64>>,
    axis: Option<Vec<f64>>,
    seed: u64,
    respect_limits: bool,
    posture: Option<Vec<f64>>,
    posture_gain: f64,
    diagnose: bool,
) -> PyResult<NearOut> {
    let t = pose_from(&target, "T")?;
    let opts = lm_options(
        tol_position,
        tol_angle,
        max_iterations,
        max_searches,
        parse_mask(mask.as_deref(), weights, axis)?,
        seed,
        respect_limits,
        posture,
        posture_gain,
        diagnose,
    );
    let r = robot.inner.clone();
    let s = py
        .detach(move || ik::ikine_lm(&r, &t, q0.as_deref(), &opts))
        .map_err(errors::core)?;
    Ok((
        s.q,
        s.success,
        s.reason.as_str().to_string(),
        s.iterations,
        s.searches,
        [s.residual.position, s.residual.angle],
    ))
}

/// One solution on `branch` or nearest `q_ref` (closed form when available, else LM)
/// → (q, success, reason, iterations, searches, [position m, angle rad]).
#[pyfunction]
#[pyo3(signature = (robot, target, q_ref=None, branch=None, *, tol_position=1e-9, tol_angle=1e-9,
    max_iterations=30, max_searches=100, mask=None, weights=None, axis=None, seed=0))]
#[allow(clippy::too_many_arguments)]
fn ik_near(
    py: Python<'_>,
    robot: &PyRobot,
    target: PyReadonlyArray2<'_, f64>,
    q_ref: Option<Vec<f64>>,
    branch: Option<u8>,
    tol_position: f64,
    tol_angle: f64,
    max_iterations: usize,
    max_searches: usize,
    mask: Option<String>,
    weights: Option<Vec<f64>>,
    axis: Option<Vec<f64>>,
    seed: u64,
) -> PyResult<NearOut> {
    let t = pose_from(&target, "T")?;
    let opts = lm_options(
        tol_position,
        tol_angle,
        max_iterations,
        max_searches,
        parse_mask(mask.as_deref(), weights, axis)?,
        seed,
        true,
        None,
        0.0,
        true,
    );
    let r = robot.inner.clone();
    let s = py
        .detach(move || ik::ikine_near(&r, &t, q_ref.as_deref(), branch, &opts))
        .map_err(errors::core)?;
    Ok((
        s.q,
        s.success,
        s.reason.as_str().to_string(),
        s.iterations,
        s.searches,
        [s.residual.position, s.residual.angle],
    ))
}

/// The closed form that applies to the robot (error when none does).
#[pyfunction]
fn ik_analytic_method(robot: &PyRobot) -> PyResult<(String, bool)> {
    let s = ik::AnalyticSolver::new(&robot.inner).map_err(errors::core)?;
    Ok((s.method.clone(), s.position_only))
}

/// All closed-form solutions of T (JSON: solutions, branches, dropped, method, position_only).
#[pyfunction]
fn ik_analytic(robot: &PyRobot, target: PyReadonlyArray2<'_, f64>) -> PyResult<String> {
    let t = pose_from(&target, "T")?;
    json(&ik::ikine_a(&robot.inner, &t).map_err(errors::core)?)
}

/// The textbook's §8.3 method (JSON result); `step` "backtracking" or "fixed",
/// `difference` "forward" or "central".
#[pyfunction]
#[pyo3(signature = (robot, target, q0, *, h=vec![0.5], dq=vec![1e-7], delta=vec![1e-10], w1=vec![10.0], w2=vec![10.0], max_iterations=20000, step="backtracking", difference="forward", tolerance=1e-6))]
#[allow(clippy::too_many_arguments)]
fn ik_penalty(
    py: Python<'_>,
    robot: &PyRobot,
    target: PyReadonlyArray2<'_, f64>,
    q0: Vec<f64>,
    h: Vec<f64>,
    dq: Vec<f64>,
    delta: Vec<f64>,
    w1: Vec<f64>,
    w2: Vec<f64>,
    max_iterations: usize,
    step: &str,
    difference: &str,
    tolerance: f64,
) -> PyResult<String> {
    let t = pose_from(&target, "T")?;
    let step = match step {
        "backtracking" => ik::Step::Backtracking,
        "fixed" => ik::Step::Fixed,
        other => {
            return Err(errors::input(format!(
                "step = `{other}`: expected \"backtracking\" or \"fixed\""
            )))
        }
    };
    let difference = match difference {
        "forward" => ik::Difference::Forward,
        "central" => ik::Difference::Central,
        other => {
            return Err(errors::input(format!(
                "difference = `{other}`: expected \"forward\" or \"central\""
            )))
        }
    };
    let opts = ik::PenaltyOptions {
        h,
        dq,
        delta,
        w1,
        w2,
        max_iterations,
        step,
        difference,
        tolerance,
    };
    let r = robot.inner.clone();
    let res = py
        .detach(move || ik::ikine_penalty(&r, &t, &q0, &opts))
        .map_err(errors::core)?;
    json(&res)
}

/// The arrays of a tracked path: t (N,), q, qd, qdd (N, n), manipulability (N,).
type TrackArrays<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<f64>>,
);

/// Track sampled poses → (t, q, qd, qdd, manipulability) as arrays, and JSON of
/// success, jumps and (with `solutions`) every sample's IK solution.
#[pyfunction]
#[pyo3(signature = (robot, t, poses, q0=None, *, jump_threshold=0.5, tol_position=1e-9, tol_angle=1e-9,
    max_iterations=30, max_searches=100, mask=None, weights=None, axis=None, seed=0, posture=None,
    posture_gain=0.0, solutions=true))]
#[allow(clippy::too_many_arguments)]
fn ik_track<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    t: Vec<f64>,
    poses: PyReadonlyArray3<'py, f64>,
    q0: Option<Vec<f64>>,
    jump_threshold: f64,
    tol_position: f64,
    tol_angle: f64,
    max_iterations: usize,
    max_searches: usize,
    mask: Option<String>,
    weights: Option<Vec<f64>>,
    axis: Option<Vec<f64>>,
    seed: u64,
    posture: Option<Vec<f64>>,
    posture_gain: f64,
    solutions: bool,
) -> PyResult<(TrackArrays<'py>, String)> {
    let ps = poses_from(&poses, "poses")?;
    let lm = lm_options(
        tol_position,
        tol_angle,
        max_iterations,
        max_searches,
        parse_mask(mask.as_deref(), weights, axis)?,
        seed,
        true,
        posture,
        posture_gain,
        true,
    );
    let opts = track::TrackOptions { lm, jump_threshold };
    let r = robot.inner.clone();
    let res = py
        .detach(move || track::track(&r, &t, &ps, q0.as_deref(), &opts))
        .map_err(errors::core)?;
    let n = robot.inner.n();
    let rest = serde_json::json!({
        "success": res.success,
        "jumps": res.jumps,
        "solutions": if solutions { serde_json::to_value(&res.solutions) } else { Ok(serde_json::Value::Array(vec![])) }
            .map_err(|e| errors::input(e.to_string()))?,
    });
    let arrays = (
        PyArray1::from_slice(py, &res.t),
        table(py, &res.q, n)?,
        table(py, &res.qd, n)?,
        table(py, &res.qdd, n)?,
        PyArray1::from_slice(py, &res.manipulability),
    );
    Ok((arrays, json(&rest)?))
}

fn time_law(law: &str) -> PyResult<track::TimeLaw> {
    track::TimeLaw::parse(law)
        .ok_or_else(|| errors::input(format!("unknown time law {law:?}: use linear or cosine")))
}

/// Straight line between two poses → (t (N,), poses (N, 4, 4)).
#[pyfunction]
#[pyo3(signature = (a, b, duration, samples, law="cosine"))]
fn ik_line<'py>(
    py: Python<'py>,
    a: PyReadonlyArray2<'py, f64>,
    b: PyReadonlyArray2<'py, f64>,
    duration: f64,
    samples: usize,
    law: &str,
) -> PyResult<(Vec<f64>, Bound<'py, PyArray3<f64>>)> {
    let (t, p) = track::line(
        &pose_from(&a, "a")?,
        &pose_from(&b, "b")?,
        duration,
        samples,
        time_law(law)?,
    )
    .map_err(errors::core)?;
    Ok((t, poses_array(py, &p)?))
}

/// Circular arc from a through `via` to b → (t, poses).
#[pyfunction]
#[pyo3(signature = (a, via, b, duration, samples, law="cosine"))]
fn ik_arc<'py>(
    py: Python<'py>,
    a: PyReadonlyArray2<'py, f64>,
    via: [f64; 3],
    b: PyReadonlyArray2<'py, f64>,
    duration: f64,
    samples: usize,
    law: &str,
) -> PyResult<(Vec<f64>, Bound<'py, PyArray3<f64>>)> {
    let v = Vector3::new(via[0], via[1], via[2]);
    let (t, p) = track::arc(
        &pose_from(&a, "a")?,
        &v,
        &pose_from(&b, "b")?,
        duration,
        samples,
        time_law(law)?,
    )
    .map_err(errors::core)?;
    Ok((t, poses_array(py, &p)?))
}

/// Deviation of the tool point from the straight segments between reference points (JSON).
#[pyfunction]
#[pyo3(signature = (robot, t, q, points, law="linear", samples=50))]
fn ik_path_deviation(
    robot: &PyRobot,
    t: Vec<f64>,
    q: PyReadonlyArray2<'_, f64>,
    points: PyReadonlyArray2<'_, f64>,
    law: &str,
    samples: usize,
) -> PyResult<String> {
    let law = track::JointLaw::parse(law).ok_or_else(|| {
        errors::input(format!(
            "unknown joint law {law:?}: use linear, lagrange or spline"
        ))
    })?;
    if points.shape().len() != 2 || points.shape()[1] != 3 {
        return Err(errors::input(format!(
            "points must have shape (N, 3), got {:?}",
            points.shape()
        )));
    }
    let pts: Vec<Vector3<f64>> = rows_of(&points)
        .iter()
        .map(|r| Vector3::new(r[0], r[1], r[2]))
        .collect();
    let d = track::path_deviation(&robot.inner, &t, &rows_of(&q), &pts, law, samples)
        .map_err(errors::core)?;
    json(&d)
}

/// §8.3 central differences → (qd, qdd), both (N, n).
#[pyfunction]
fn ik_central_differences<'py>(
    py: Python<'py>,
    t: Vec<f64>,
    q: PyReadonlyArray2<'py, f64>,
) -> PyResult<(Table2<'py>, Table2<'py>)> {
    let rows = rows_of(&q);
    let n = q.shape()[1];
    let (qd, qdd) = track::central_differences(&t, &rows).map_err(errors::core)?;
    Ok((table(py, &qd, n)?, table(py, &qdd, n)?))
}

/// Lagrange interpolation of (ts, ys) at the times `at`.
#[pyfunction]
fn ik_lagrange(ts: Vec<f64>, ys: Vec<f64>, at: Vec<f64>) -> PyResult<Vec<f64>> {
    at.iter()
        .map(|t| ik::interp::lagrange(&ts, &ys, *t).map_err(errors::core))
        .collect()
}

/// Coefficients (ascending powers) of the Lagrange polynomial.
#[pyfunction]
fn ik_lagrange_polynomial(ts: Vec<f64>, ys: Vec<f64>) -> PyResult<Vec<f64>> {
    ik::interp::lagrange_polynomial(&ts, &ys).map_err(errors::core)
}

/// Natural cubic spline of (ts, ys) at `at` → (value, first, second derivative).
#[pyfunction]
fn ik_spline(ts: Vec<f64>, ys: Vec<f64>, at: Vec<f64>) -> PyResult<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    let s = ik::interp::CubicSpline::natural(&ts, &ys).map_err(errors::core)?;
    let mut out = (Vec::new(), Vec::new(), Vec::new());
    for t in at {
        let (v, d, dd) = s.eval_all(t);
        out.0.push(v);
        out.1.push(d);
        out.2.push(dd);
    }
    Ok(out)
}

/// §8.4 joint rates Q̇ = J⁻¹Ẋ (JSON: qd, manipulability, sigma_min, singular, exact, rows).
#[pyfunction]
#[pyo3(signature = (robot, q, xd, rows=None, damping=1e-2, singular_threshold=1e-3))]
fn ik_rates(
    robot: &PyRobot,
    q: Vec<f64>,
    xd: Vec<f64>,
    rows: Option<Vec<usize>>,
    damping: f64,
    singular_threshold: f64,
) -> PyResult<String> {
    let opts = velocity::RateOptions {
        damping,
        singular_threshold,
    };
    json(
        &velocity::joint_rates(&robot.inner, &q, &xd, rows.as_deref(), &opts)
            .map_err(errors::core)?,
    )
}

/// J⁻¹ of the task rows (square and regular only).
#[pyfunction]
#[pyo3(signature = (robot, q, rows=None))]
fn ik_jacobian_inverse<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    q: Vec<f64>,
    rows: Option<Vec<usize>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    crate::convert::check_vector(&q, robot.inner.n(), "q")?;
    let m = velocity::jacobian_inverse(&robot.inner, &q, rows.as_deref()).map_err(errors::core)?;
    let rows: Vec<Vec<f64>> = (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect();
    table(py, &rows, m.ncols())
}

/// Resolved-rate integration (JSON: t, q, qd, manipulability, singular, damped, rows).
#[pyfunction]
#[pyo3(signature = (robot, q0, t, xd, rows=None, damping=1e-2, singular_threshold=1e-3))]
#[allow(clippy::too_many_arguments)]
fn ik_resolved_rate(
    py: Python<'_>,
    robot: &PyRobot,
    q0: Vec<f64>,
    t: Vec<f64>,
    xd: PyReadonlyArray2<'_, f64>,
    rows: Option<Vec<usize>>,
    damping: f64,
    singular_threshold: f64,
) -> PyResult<String> {
    let x = rows_of(&xd);
    let opts = velocity::RateOptions {
        damping,
        singular_threshold,
    };
    let r = robot.inner.clone();
    let res = py
        .detach(move || velocity::resolved_rate(&r, &q0, &t, &x, rows.as_deref(), &opts))
        .map_err(errors::core)?;
    json(&res)
}

/// §8.5 z-y-z gimbal: every (φ, θ, ψ) with Rz(φ) Ry(θ) Rz(ψ) = R.
#[pyfunction]
fn ik_zyz(r: PyReadonlyArray2<'_, f64>) -> PyResult<Vec<[f64; 3]>> {
    Ok(ik::inverse_transform::zyz(&rot_from(&r)?))
}

/// z-x-z: every (ψ, θ, φ) with Rz(ψ) Rx(θ) Rz(φ) = R.
#[pyfunction]
fn ik_zxz(r: PyReadonlyArray2<'_, f64>) -> PyResult<Vec<[f64; 3]>> {
    Ok(ik::inverse_transform::zxz(&rot_from(&r)?))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(ik_lm, m)?)?;
    m.add_function(wrap_pyfunction!(ik_lm_one, m)?)?;
    m.add_function(wrap_pyfunction!(ik_near, m)?)?;
    m.add_function(wrap_pyfunction!(ik_analytic_method, m)?)?;
    m.add_function(wrap_pyfunction!(ik_analytic, m)?)?;
    m.add_function(wrap_pyfunction!(ik_penalty, m)?)?;
    m.add_function(wrap_pyfunction!(ik_track, m)?)?;
    m.add_function(wrap_pyfunction!(ik_line, m)?)?;
    m.add_function(wrap_pyfunction!(ik_arc, m)?)?;
    m.add_function(wrap_pyfunction!(ik_path_deviation, m)?)?;
    m.add_function(wrap_pyfunction!(ik_central_differences, m)?)?;
    m.add_function(wrap_pyfunction!(ik_lagrange, m)?)?;
    m.add_function(wrap_pyfunction!(ik_lagrange_polynomial, m)?)?;
    m.add_function(wrap_pyfunction!(ik_spline, m)?)?;
    m.add_function(wrap_pyfunction!(ik_rates, m)?)?;
    m.add_function(wrap_pyfunction!(ik_jacobian_inverse, m)?)?;
    m.add_function(wrap_pyfunction!(ik_resolved_rate, m)?)?;
    m.add_function(wrap_pyfunction!(ik_zyz, m)?)?;
    m.add_function(wrap_pyfunction!(ik_zxz, m)?)?;
    Ok(())
}
