//! `_native.Robot`: the robot model, forward kinematics, velocities, Jacobians,
//! structure analysis and DH conversion. Python wraps it in `robocell.Robot`.

use nalgebra::Vector3;
use numpy::{
    PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2,
    PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use robocell_core::kinematics as kin;
use robocell_core::model::convert::convert;
use robocell_core::model::{Convention, InertiaCheck, JointKind, RobotDescription};
use robocell_core::spatial::{direction_angles, EulerConvention, Pose};
use robocell_core::{structure, Robot};
use robocell_doc::Document;
use std::sync::Arc;

use crate::errors;

/// An immutable robot model (SI units).
#[pyclass(name = "Robot", module = "robocell._native", frozen)]
pub struct PyRobot {
    pub inner: Arc<Robot>,
}

fn pose_array<'py>(py: Python<'py>, p: &Pose) -> Bound<'py, PyArray2<f64>> {
    let arr = PyArray2::<f64>::zeros(py, [4, 4], false);
    // SAFETY: the array was just created here, is C-contiguous and nobody else holds it.
    if let Ok(out) = unsafe { arr.as_slice_mut() } {
        p.write_matrix(out);
    }
    arr
}

/// A list of poses → (len, 4, 4).
fn poses_array<'py>(py: Python<'py>, poses: &[Pose]) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let flat: Vec<f64> = poses
        .iter()
        .flat_map(|f| f.to_matrix().into_iter().flatten())
        .collect();
    PyArray1::from_vec(py, flat).reshape([poses.len(), 4, 4])
}

fn mat_array<'py>(py: Python<'py>, m: &nalgebra::DMatrix<f64>) -> Bound<'py, PyArray2<f64>> {
    let (r, c) = m.shape();
    let mut flat = Vec::with_capacity(r * c);
    for i in 0..r {
        for j in 0..c {
            flat.push(m[(i, j)]);
        }
    }
    PyArray1::from_vec(py, flat)
        .reshape([r, c])
        .unwrap_or_else(|_| PyArray2::zeros(py, [r, c], false))
}

/// A 4x4 array → Pose, checking shape and finiteness.
pub fn pose_from_array(t: &PyReadonlyArray2<'_, f64>, what: &str) -> PyResult<Pose> {
    if t.shape() != [4, 4] {
        return Err(errors::input(format!(
            "{what} must have shape (4, 4), got {:?}",
            t.shape()
        )));
    }
    let v: Vec<f64> = t.as_array().iter().copied().collect();
    if v.iter().any(|x| !x.is_finite()) {
        return Err(errors::input(format!("{what} has non-finite entries")));
    }
    Ok(Pose::from_slice(&v))
}

fn vec3(v: &[f64], what: &str) -> PyResult<Vector3<f64>> {
    crate::convert::check_vector(v, 3, what)?;
    Ok(Vector3::new(v[0], v[1], v[2]))
}

fn to_py_json(py: Python<'_>, value: &impl serde::Serialize) -> PyResult<Py<PyAny>> {
    let text = serde_json::to_string(value).map_err(|e| errors::input(e.to_string()))?;
    let json = py.import("json")?;
    Ok(json.call_method1("loads", (text,))?.unbind())
}

type BatchKernel = fn(&Robot, &[f64], &mut [f64]) -> Result<(), robocell_core::CoreError>;

impl PyRobot {
    /// Run a batched kernel over Q (N, n) into a fresh (N, a, b) array, without copying
    /// the input and with the GIL released.
    fn batch<'py>(
        &self,
        py: Python<'py>,
        qs: &PyReadonlyArray2<'py, f64>,
        tail: [usize; 2],
        kernel: BatchKernel,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let n = self.inner.n();
        let shape = qs.shape().to_vec();
        if shape[1] != n {
            return Err(errors::input(format!(
                "Q has {} columns, the robot has {n} joints",
                shape[1]
            )));
        }
        let qv = crate::convert::c_order(qs);
        let qv: &[f64] = &qv;
        let arr = PyArray3::<f64>::zeros(py, [shape[0], tail[0], tail[1]], false);
        // SAFETY: freshly created, contiguous, not shared until returned.
        let out = unsafe { arr.as_slice_mut() }
            .map_err(|_| errors::input("cannot write the output array"))?;
        let robot = &*self.inner;
        py.detach(|| kernel(robot, qv, out)).map_err(errors::core)?;
        Ok(arr)
    }

    fn q<'a>(&self, q: &'a PyReadonlyArray1<'_, f64>, what: &str) -> PyResult<&'a [f64]> {
        let s = q
            .as_slice()
            .map_err(|_| errors::input(format!("{what} must be a contiguous 1-D array")))?;
        crate::convert::check_vector(s, self.inner.n(), what)?;
        Ok(s)
    }
}

/// `"warn"` / `"strict"` as the core's [`InertiaCheck`]; anything else is an input error.
fn inertia_check_of(v: Option<&str>) -> PyResult<Option<InertiaCheck>> {
    match v {
        None => Ok(None),
        Some("warn") => Ok(Some(InertiaCheck::Warn)),
        Some("strict") => Ok(Some(InertiaCheck::Strict)),
        Some(other) => Err(errors::input(format!(
            "inertia_check=\"{other}\" is not one of \"warn\", \"strict\""
        ))),
    }
}

#[pymethods]
impl PyRobot {
    /// Load a robot file (.yaml/.yml/.json); `inertia_check` ("warn"/"strict"), when
    /// given, replaces the file's own setting.
    #[staticmethod]
    #[pyo3(signature = (path, inertia_check=None))]
    fn load(path: &str, inertia_check: Option<&str>) -> PyResult<Self> {
        let check = inertia_check_of(inertia_check)?;
        let doc = Document::read(std::path::Path::new(path)).map_err(|e| errors::doc_error(&e))?;
        let robot = Robot::from_document_checked(&doc, check).map_err(errors::core)?;
        Ok(PyRobot {
            inner: Arc::new(robot),
        })
    }

    /// Parse robot YAML/JSON text; `file` names it in error messages.
    #[staticmethod]
    #[pyo3(signature = (text, file, inertia_check=None))]
    fn parse(text: &str, file: &str, inertia_check: Option<&str>) -> PyResult<Self> {
        let check = inertia_check_of(inertia_check)?;
        let doc = Document::parse(text, file).map_err(|e| errors::doc_error(&e))?;
        let robot = Robot::from_document_checked(&doc, check).map_err(errors::core)?;
        Ok(PyRobot {
            inner: Arc::new(robot),
        })
    }

    /// The description as a JSON string (file units, round-trips through `parse`).
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.inner.file).map_err(|e| errors::input(e.to_string()))
    }

    /// The same robot written in the other DH convention ("standard" or "modified"), as JSON.
    fn convert(&self, to: &str) -> PyResult<String> {
        let conv = match to {
            "standard" => Convention::Standard,
            "modified" => Convention::Modified,
            other => {
                return Err(errors::input(format!(
                    "unknown convention `{other}`; use standard or modified"
                )))
            }
        };
        let desc: RobotDescription = convert(&self.inner.file, conv).map_err(errors::core)?;
        serde_json::to_string(&desc).map_err(|e| errors::input(e.to_string()))
    }

    #[getter]
    fn n(&self) -> usize {
        self.inner.n()
    }
    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }
    #[getter]
    fn description(&self) -> String {
        self.inner.description.clone()
    }
    #[getter]
    fn source(&self) -> Option<String> {
        self.inner.source.clone()
    }
    #[getter]
    fn convention(&self) -> &'static str {
        match self.inner.convention {
            Convention::Standard => "standard",
            Convention::Modified => "modified",
            Convention::General => "general",
        }
    }
    /// What loading accepted but a user should know, one located line each (link
    /// inertias that break the triangle inequality under `inertia_check: warn`).
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.inner.notes.clone()
    }
    #[getter]
    fn scheme(&self) -> String {
        self.inner.scheme()
    }
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.inner.joints.iter().map(|j| j.name.clone()).collect()
    }
    /// Joint limits, (n, 2), rad or m (±inf where the file gives none).
    #[getter]
    fn qlim<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let flat: Vec<f64> = self.inner.joints.iter().flat_map(|j| j.limits).collect();
        PyArray1::from_vec(py, flat)
            .reshape([self.inner.n(), 2])
            .unwrap_or_else(|_| PyArray2::zeros(py, [self.inner.n(), 2], false))
    }
    /// Per joint: (velocity, acceleration, effort) limits, (n, 3), SI, NaN where absent.
    #[getter]
    fn drive_limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let f = |o: Option<f64>| o.unwrap_or(f64::NAN);
        let flat: Vec<f64> = self
            .inner
            .joints
            .iter()
            .flat_map(|j| {
                [
                    f(j.velocity_limit),
                    f(j.acceleration_limit),
                    f(j.effort_limit),
                ]
            })
            .collect();
        PyArray1::from_vec(py, flat)
            .reshape([self.inner.n(), 3])
            .unwrap_or_else(|_| PyArray2::zeros(py, [self.inner.n(), 3], false))
    }
    /// Whether each joint is prismatic.
    #[getter]
    fn prismatic(&self) -> Vec<bool> {
        self.inner
            .joints
            .iter()
            .map(|j| j.kind == JointKind::Prismatic)
            .collect()
    }
    /// Joint offsets (rad or m), added to q.
    #[getter]
    fn offsets(&self) -> Vec<f64> {
        self.inner.joints.iter().map(|j| j.offset).collect()
    }
    /// Gravity in the base frame, m/s².
    #[getter]
    fn gravity(&self) -> [f64; 3] {
        [
            self.inner.gravity[0],
            self.inner.gravity[1],
            self.inner.gravity[2],
        ]
    }
    /// world_from_base, (4, 4).
    #[getter]
    fn base<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        pose_array(py, &self.inner.base)
    }
    /// frame_n_from_tool, (4, 4).
    #[getter]
    fn tool<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        pose_array(py, &self.inner.tool)
    }
    /// DH rows in SI as (theta, s, a, alpha) with the variable's entry holding its fixed part,
    /// or None for general joints.
    fn dh_rows(&self) -> Vec<Option<[f64; 4]>> {
        self.inner
            .joints
            .iter()
            .map(|j| j.dh.map(|d| [d.theta, d.s, d.a, d.alpha]))
            .collect()
    }

    /// world_from_tool for one configuration q (n,), (4, 4).
    fn fkine<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = self.q(&q, "q")?;
        Ok(pose_array(py, &kin::fkine_unchecked(&self.inner, q)))
    }

    /// world_from_tool for N configurations (N, n) → (N, 4, 4); threads, GIL released.
    fn fkine_batch<'py>(
        &self,
        py: Python<'py>,
        qs: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        self.batch(py, &qs, [4, 4], kin::fkine_batch)
    }

    /// world_from_frame_i for i = 0…n, (n+1, 4, 4) (tool not applied).
    fn fkine_all<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let q = self.q(&q, "q")?;
        poses_array(py, &kin::fkine_all(&self.inner, q).map_err(errors::core)?)
    }

    /// World pose of each joint's axis frame after its motion, (n, 4, 4): z is the joint axis.
    fn joint_frames<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let q = self.q(&q, "q")?;
        poses_array(
            py,
            &kin::joint_frames(&self.inner, q).map_err(errors::core)?,
        )
    }

    /// T_km: frame m in frame k, (4, 4).
    fn link_transform<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArray1<'py, f64>,
        k: usize,
        m: usize,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = self.q(&q, "q")?;
        Ok(pose_array(
            py,
            &kin::link_transform(&self.inner, q, k, m).map_err(errors::core)?,
        ))
    }

    /// World coordinates of a point given in link `link`'s frame (m).
    fn point_on_link(
        &self,
        q: PyReadonlyArray1<'_, f64>,
        link: usize,
        point: Vec<f64>,
    ) -> PyResult<[f64; 3]> {
        let q = self.q(&q, "q")?;
        let p = kin::point_on_link(&self.inner, q, link, &vec3(&point, "point")?)
            .map_err(errors::core)?;
        Ok([p[0], p[1], p[2]])
    }

    /// Geometric Jacobian, world frame, (6, n): linear rows then angular.
    fn jacob0<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = self.q(&q, "q")?;
        let n = self.inner.n();
        let arr = PyArray2::<f64>::zeros(py, [6, n], false);
        // SAFETY: freshly created, contiguous, not shared until returned.
        let out = unsafe { arr.as_slice_mut() }
            .map_err(|_| errors::input("cannot write the output array"))?;
        kin::jacob0_into(&self.inner, q, out);
        Ok(arr)
    }

    /// Geometric Jacobian on tool-frame axes, (6, n).
    fn jacobe<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = self.q(&q, "q")?;
        Ok(mat_array(
            py,
            &kin::jacobe(&self.inner, q).map_err(errors::core)?,
        ))
    }

    /// Batched world-frame Jacobians (N, n) → (N, 6, n); threads, GIL released.
    fn jacob0_batch<'py>(
        &self,
        py: Python<'py>,
        qs: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let n = self.inner.n();
        self.batch(py, &qs, [6, n], kin::jacob0_batch)
    }

    /// Yoshikawa manipulability.
    fn manipulability(&self, q: PyReadonlyArray1<'_, f64>) -> PyResult<f64> {
        let q = self.q(&q, "q")?;
        kin::manipulability(&self.inner, q).map_err(errors::core)
    }

    /// (v, ω) in the world frame of a point fixed to link `link` (coordinates in its frame).
    fn point_velocity(
        &self,
        q: PyReadonlyArray1<'_, f64>,
        qd: PyReadonlyArray1<'_, f64>,
        link: usize,
        point: Vec<f64>,
    ) -> PyResult<([f64; 3], [f64; 3])> {
        let q = self.q(&q, "q")?;
        let qd = self.q(&qd, "qd")?;
        let (v, w) = kin::point_velocity(&self.inner, q, qd, link, &vec3(&point, "point")?)
            .map_err(errors::core)?;
        Ok(([v[0], v[1], v[2]], [w[0], w[1], w[2]]))
    }

    /// The textbook's Ṫ (eq. 7.1) of world_from_tool, (4, 4), and the gripper speed V (m/s).
    fn tdot<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArray1<'py, f64>,
        qd: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<(Bound<'py, PyArray2<f64>>, f64)> {
        let q = self.q(&q, "q")?;
        let qd = self.q(&qd, "qd")?;
        let td = kin::omega_tdot(&self.inner, q, qd).map_err(errors::core)?;
        let m = nalgebra::DMatrix::from_fn(4, 4, |i, j| td.tdot[(i, j)]);
        Ok((mat_array(py, &m), td.speed))
    }

    /// Structure analysis (textbook lecture 2) as a dict.
    fn structure(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        to_py_json(py, &structure::analyse(&self.inner))
    }
}

/// Euler angles (rad) of a 3x3 rotation (or 4x4 transform) and whether the set is singular.
/// `convention`: "zxz" (ψ, θ, φ), "zyz" (φ, θ, ψ), "rpy" (roll, pitch, yaw).
#[pyfunction]
fn euler_from_matrix(m: PyReadonlyArray2<'_, f64>, convention: &str) -> PyResult<([f64; 3], bool)> {
    let conv = EulerConvention::parse(convention).ok_or_else(|| {
        errors::input(format!(
            "unknown angle convention `{convention}`; use zxz, zyz or rpy"
        ))
    })?;
    let a = m.as_array();
    let s = a.shape();
    if !(s == [3, 3] || s == [4, 4]) {
        return Err(errors::input(format!(
            "expected a (3, 3) rotation or (4, 4) transform, got {s:?}"
        )));
    }
    let r = nalgebra::Matrix3::from_fn(|i, j| a[[i, j]]);
    let got = conv.from_matrix(&r);
    Ok((got.angles, got.singular))
}

/// The rotation matrix (3, 3) of three angles (rad) in a convention.
#[pyfunction]
fn euler_to_matrix<'py>(
    py: Python<'py>,
    angles: [f64; 3],
    convention: &str,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let conv = EulerConvention::parse(convention).ok_or_else(|| {
        errors::input(format!(
            "unknown angle convention `{convention}`; use zxz, zyz or rpy"
        ))
    })?;
    let r = conv.to_matrix(angles);
    Ok(mat_array(
        py,
        &nalgebra::DMatrix::from_fn(3, 3, |i, j| r[(i, j)]),
    ))
}

/// The §4.2 direction angles (x^z, y^z, x^y), rad, of a rotation/transform.
#[pyfunction]
fn direction_angles_of(m: PyReadonlyArray2<'_, f64>) -> PyResult<[f64; 3]> {
    let a = m.as_array();
    if a.shape()[0] < 3 || a.shape()[1] < 3 {
        return Err(errors::input("expected a (3, 3) or (4, 4) matrix"));
    }
    Ok(direction_angles(&nalgebra::Matrix3::from_fn(|i, j| {
        a[[i, j]]
    })))
}

/// The JSON Schema of the robot file, generated from the Rust description types.
#[pyfunction]
fn robot_schema() -> PyResult<String> {
    let schema = schemars::schema_for!(RobotDescription);
    serde_json::to_string_pretty(&schema).map_err(|e| errors::input(e.to_string()))
}

/// Check a document's syntax only (YAML/JSON), raising ModelError with line/column.
#[pyfunction]
fn parse_document(text: &str, file: &str) -> PyResult<String> {
    let doc = Document::parse(text, file).map_err(|e| errors::doc_error(&e))?;
    Ok(doc.value.to_string())
}

/// Parse YAML/JSON text into (JSON text, {field path: (line, column)}) so that Python-side
/// validators (the cell file) can locate their errors like the Rust ones.
#[pyfunction]
fn parse_document_located(
    text: &str,
    file: &str,
) -> PyResult<(String, std::collections::HashMap<String, (usize, usize)>)> {
    let doc = Document::parse(text, file).map_err(|e| errors::doc_error(&e))?;
    let marks = doc.positions().map(|(k, v)| (k.to_string(), v)).collect();
    Ok((doc.value.to_string(), marks))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyRobot>()?;
    m.add_function(wrap_pyfunction!(parse_document_located, m)?)?;
    m.add_function(wrap_pyfunction!(euler_from_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(euler_to_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(direction_angles_of, m)?)?;
    m.add_function(wrap_pyfunction!(robot_schema, m)?)?;
    m.add_function(wrap_pyfunction!(parse_document, m)?)?;
    Ok(())
}
