//! Dynamics bindings (textbook lecture 9): `dyn_rne`, `dyn_inertia`, `dyn_coriolis`,
//! `dyn_gravload`, `dyn_accel`, `dyn_energy` (one state (n,) or a batch (N, n), computed
//! in Rust with the GIL released for batches), `dyn_fdyn` (forward simulation) and
//! `dyn_drive_forces` (drive forces along a sampled motion). `robocell.dynamics.api`
//! wraps them as methods of `robocell.Robot`.
//!
//! Each robot's dynamic model is built once and cached (keyed by the immutable robot,
//! held weakly).

use std::borrow::Cow;
use std::sync::{Arc, Mutex, Weak};

use nalgebra::{Matrix3, Vector3};
use numpy::{
    PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArray1, PyReadonlyArrayDyn,
    PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use robocell_core::dynamics::batch;
use robocell_core::dynamics::coriolis::coriolis_unchecked;
use robocell_core::dynamics::crba::inertia_unchecked;
use robocell_core::dynamics::drive::drive_forces;
use robocell_core::dynamics::energy::energy_terms_unchecked;
use robocell_core::dynamics::forward::accel_unchecked;
use robocell_core::dynamics::integrate::{
    fdyn, ComputedTorque, FdynOptions, FdynResult, LimitAction, Method, PdController, Reference,
    TorqueSource, TorqueTable, ZeroTorque,
};
use robocell_core::dynamics::rnea::rnea_unchecked;
use robocell_core::dynamics::{DynModel, Payload, Terms, Wrench};
use robocell_core::error::check_q;
use robocell_core::{CoreError, Robot};

use crate::errors;
use crate::robot::PyRobot;

type Arr<'py> = Bound<'py, PyArrayDyn<f64>>;
type Cache = Vec<(Weak<Robot>, Arc<DynModel>)>;
static CACHE: Mutex<Cache> = Mutex::new(Vec::new());
const CACHE_SIZE: usize = 32;

/// The robot's dynamic model (built on first use).
fn model_of(robot: &PyRobot) -> PyResult<Arc<DynModel>> {
    let ptr = Arc::as_ptr(&robot.inner);
    let mut cache = CACHE.lock().unwrap_or_else(|e| e.into_inner());
    // A live Weak keeps the allocation, so pointer equality identifies the robot.
    if let Some((_, m)) = cache
        .iter()
        .find(|(w, _)| w.as_ptr() == ptr && w.strong_count() > 0)
    {
        return Ok(m.clone());
    }
    cache.retain(|(w, _)| w.strong_count() > 0);
    if cache.len() >= CACHE_SIZE {
        cache.remove(0);
    }
    let m = Arc::new(DynModel::new(&robot.inner).map_err(errors::core)?);
    cache.push((Arc::downgrade(&robot.inner), m.clone()));
    Ok(m)
}

/// (mass kg, com in the tool frame m, inertia about the COM row-major 3×3 kg·m²).
type PayloadArg = (f64, [f64; 3], [f64; 9]);

/// The model with a payload (if any) and the terms asked for.
fn resolve(
    robot: &PyRobot,
    gravity: Option<[f64; 3]>,
    payload: Option<PayloadArg>,
    friction: bool,
    motor_inertia: bool,
) -> PyResult<(Arc<DynModel>, Terms)> {
    let mut model = model_of(robot)?;
    if let Some((mass, com, inertia)) = payload {
        let p = Payload {
            mass,
            com: Vector3::from(com),
            inertia: Matrix3::from_row_slice(&inertia),
        };
        model = Arc::new(model.with_payload(&p).map_err(errors::core)?);
    }
    let gravity = match gravity {
        Some(g) => {
            if g.iter().any(|v| !v.is_finite()) {
                return Err(errors::input(format!("gravity {g:?} must be finite")));
            }
            Vector3::from(g)
        }
        None => model.terms.gravity,
    };
    let terms = Terms {
        gravity,
        friction,
        armature: motor_inertia,
        coulomb_velocity: 0.0,
    };
    Ok((model, terms))
}

/// The model carrying `terms` as its own (for the batch and analysis entry points).
fn with_terms(model: Arc<DynModel>, terms: Terms) -> Arc<DynModel> {
    if model.terms == terms {
        model
    } else {
        Arc::new(
            (*model)
                .clone()
                .with_gravity(terms.gravity)
                .with_terms(terms.friction, terms.armature),
        )
    }
}

fn wrench_of(w: Option<[f64; 6]>) -> PyResult<Option<Wrench>> {
    match w {
        None => Ok(None),
        Some(v) if v.iter().any(|x| !x.is_finite()) => {
            Err(errors::input(format!("wrench {v:?} must be finite")))
        }
        Some(v) => Ok(Some(Wrench {
            force: Vector3::new(v[0], v[1], v[2]),
            moment: Vector3::new(v[3], v[4], v[5]),
        })),
    }
}

/// A joint-space argument: (n,) or (N, n); returns (rows, batched, values). Arrays that
/// are not C-contiguous are copied.
fn joint_array<'a>(
    a: &'a PyReadonlyArrayDyn<'_, f64>,
    n: usize,
    what: &str,
) -> PyResult<(usize, bool, Cow<'a, [f64]>)> {
    let shape = a.shape();
    let ok = match shape {
        [k] => *k == n,
        [_, k] => *k == n,
        _ => false,
    };
    if !ok {
        return Err(errors::input(format!(
            "{what} must have shape ({n},) or (N, {n}), got {shape:?}"
        )));
    }
    // `as_slice` also accepts Fortran order; only C order may be read in place.
    let values = match a.as_slice() {
        Ok(v) if a.is_c_contiguous() => Cow::Borrowed(v),
        _ => Cow::Owned(a.as_array().iter().copied().collect()),
    };
    let rows = if shape.len() == 1 { 1 } else { shape[0] };
    Ok((rows, shape.len() == 2, values))
}

type Joint<'a> = (usize, bool, Cow<'a, [f64]>);

fn same_shape(a: &Joint<'_>, b: &Joint<'_>, what: &str, n: usize) -> PyResult<()> {
    if a.0 != b.0 || a.1 != b.1 {
        let shape = |x: &Joint<'_>| {
            if x.1 {
                format!("({}, {n})", x.0)
            } else {
                format!("({n},)")
            }
        };
        return Err(errors::input(format!(
            "{what} has shape {}, q has {}",
            shape(b),
            shape(a)
        )));
    }
    Ok(())
}

fn check_single(v: &[f64], n: usize, what: &str) -> PyResult<()> {
    check_q(v, n, what).map_err(errors::core)
}

fn new_array<'py>(py: Python<'py>, shape: Vec<usize>) -> Bound<'py, PyArrayDyn<f64>> {
    PyArrayDyn::<f64>::zeros(py, shape, false)
}

// The slice aliases numpy-owned memory: sound because the array is fresh and private.
#[allow(clippy::mut_from_ref)]
fn out_slice<'a>(arr: &'a Bound<'_, PyArrayDyn<f64>>) -> PyResult<&'a mut [f64]> {
    // SAFETY: the array was just created by this module, is C-contiguous, and no other
    // reference to it exists until it is returned to Python.
    unsafe { arr.as_slice_mut() }
        .map_err(|_| errors::input("internal: output array not contiguous"))
}

/// One state given as a 1-D float64 array of length n, read in place. The GIL is held
/// for the whole single-state call and no Python code runs meanwhile, so nothing can
/// modify the array; this skips numpy's borrow tracking on the hot path.
fn fast1<'a>(a: &'a Bound<'_, PyAny>, n: usize) -> Option<&'a [f64]> {
    let arr = a.cast::<PyArray1<f64>>().ok()?;
    // SAFETY: see above — read-only use while holding the GIL, no Python code runs.
    let s = unsafe { arr.as_slice() }.ok()?;
    (s.len() == n).then_some(s)
}

fn fresh1<'py>(py: Python<'py>, n: usize) -> Bound<'py, PyArray1<f64>> {
    PyArray1::<f64>::zeros(py, n, false)
}

/// τ = M q̈ + C q̇ + g + friction (+ Jᵀw): (n,) or (N, n).
#[pyfunction]
#[pyo3(signature = (robot, q, qd, qdd, gravity=None, payload=None, wrench=None, friction=true, motor_inertia=true))]
#[allow(clippy::too_many_arguments)]
fn dyn_rne<'py>(
    py: Python<'py>,
    robot: PyRef<'py, PyRobot>,
    q: Bound<'py, PyAny>,
    qd: Bound<'py, PyAny>,
    qdd: Bound<'py, PyAny>,
    gravity: Option<[f64; 3]>,
    payload: Option<PayloadArg>,
    wrench: Option<[f64; 6]>,
    friction: bool,
    motor_inertia: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let (model, terms) = resolve(&robot, gravity, payload, friction, motor_inertia)?;
    let w = wrench_of(wrench)?;
    let n = model.n();
    if let (Some(a), Some(b), Some(c)) = (fast1(&q, n), fast1(&qd, n), fast1(&qdd, n)) {
        check_single(a, n, "q")?;
        check_single(b, n, "qd")?;
        check_single(c, n, "qdd")?;
        let out = fresh1(py, n);
        let o = out_slice1(&out)?;
        rnea_unchecked(&model, &terms, a, Some(b), Some(c), w.as_ref(), o);
        return Ok(out.into_any());
    }
    let q: PyReadonlyArrayDyn<'py, f64> = q.extract()?;
    let qd: PyReadonlyArrayDyn<'py, f64> = qd.extract()?;
    let qdd: PyReadonlyArrayDyn<'py, f64> = qdd.extract()?;
    let a = joint_array(&q, n, "q")?;
    let b = joint_array(&qd, n, "qd")?;
    let c = joint_array(&qdd, n, "qdd")?;
    same_shape(&a, &b, "qd", n)?;
    same_shape(&a, &c, "qdd", n)?;
    let shape = q.shape().to_vec();
    let out = new_array(py, shape);
    let o = out_slice(&out)?;
    if !a.1 {
        check_single(&a.2, n, "q")?;
        check_single(&b.2, n, "qd")?;
        check_single(&c.2, n, "qdd")?;
        rnea_unchecked(&model, &terms, &a.2, Some(&b.2), Some(&c.2), w.as_ref(), o);
    } else {
        let m = with_terms(model, terms);
        py.detach(|| batch::rnea_batch(&m, &a.2, &b.2, &c.2, w.as_ref(), o))
            .map_err(errors::core)?;
    }
    Ok(out.into_any())
}

/// g(q): (n,) or (N, n).
#[pyfunction]
#[pyo3(signature = (robot, q, gravity=None, payload=None))]
fn dyn_gravload<'py>(
    py: Python<'py>,
    robot: PyRef<'py, PyRobot>,
    q: PyReadonlyArrayDyn<'py, f64>,
    gravity: Option<[f64; 3]>,
    payload: Option<PayloadArg>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let (model, terms) = resolve(&robot, gravity, payload, false, false)?;
    let n = model.n();
    let a = joint_array(&q, n, "q")?;
    let out = new_array(py, q.shape().to_vec());
    let o = out_slice(&out)?;
    if !a.1 {
        check_single(&a.2, n, "q")?;
        rnea_unchecked(&model, &terms, &a.2, None, None, None, o);
    } else {
        let m = with_terms(model, terms);
        py.detach(|| batch::gravload_batch(&m, &a.2, o))
            .map_err(errors::core)?;
    }
    Ok(out)
}

/// M(q): (n, n) or (N, n, n).
#[pyfunction]
#[pyo3(signature = (robot, q, payload=None, motor_inertia=true))]
fn dyn_inertia<'py>(
    py: Python<'py>,
    robot: PyRef<'py, PyRobot>,
    q: Bound<'py, PyAny>,
    payload: Option<PayloadArg>,
    motor_inertia: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let (model, terms) = resolve(&robot, None, payload, false, motor_inertia)?;
    let n = model.n();
    if let Some(a) = fast1(&q, n) {
        check_single(a, n, "q")?;
        let out = new_array(py, vec![n, n]);
        let o = out_slice(&out)?;
        inertia_unchecked(&model, a, motor_inertia, o);
        return Ok(out.into_any());
    }
    let q: PyReadonlyArrayDyn<'py, f64> = q.extract()?;
    let a = joint_array(&q, n, "q")?;
    let mut shape = q.shape().to_vec();
    shape.push(n);
    let out = new_array(py, shape);
    let o = out_slice(&out)?;
    if !a.1 {
        check_single(&a.2, n, "q")?;
        inertia_unchecked(&model, &a.2, motor_inertia, o);
    } else {
        let m = with_terms(model, terms);
        py.detach(|| batch::inertia_batch(&m, &a.2, o))
            .map_err(errors::core)?;
    }
    Ok(out.into_any())
}

/// C(q, q̇): (n, n) or (N, n, n).
#[pyfunction]
#[pyo3(signature = (robot, q, qd, payload=None))]
fn dyn_coriolis<'py>(
    py: Python<'py>,
    robot: PyRef<'py, PyRobot>,
    q: PyReadonlyArrayDyn<'py, f64>,
    qd: PyReadonlyArrayDyn<'py, f64>,
    payload: Option<PayloadArg>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let (model, _) = resolve(&robot, None, payload, false, false)?;
    let n = model.n();
    let a = joint_array(&q, n, "q")?;
    let b = joint_array(&qd, n, "qd")?;
    same_shape(&a, &b, "qd", n)?;
    let mut shape = q.shape().to_vec();
    shape.push(n);
    let out = new_array(py, shape);
    let o = out_slice(&out)?;
    if !a.1 {
        check_single(&a.2, n, "q")?;
        check_single(&b.2, n, "qd")?;
        coriolis_unchecked(&model, &a.2, &b.2, o);
    } else {
        py.detach(|| batch::coriolis_batch(&model, &a.2, &b.2, o))
            .map_err(errors::core)?;
    }
    Ok(out)
}

/// q̈ = M⁻¹(τ − h): (n,) or (N, n).
#[pyfunction]
#[pyo3(signature = (robot, q, qd, tau, gravity=None, payload=None, wrench=None, friction=true, motor_inertia=true))]
#[allow(clippy::too_many_arguments)]
fn dyn_accel<'py>(
    py: Python<'py>,
    robot: PyRef<'py, PyRobot>,
    q: Bound<'py, PyAny>,
    qd: Bound<'py, PyAny>,
    tau: Bound<'py, PyAny>,
    gravity: Option<[f64; 3]>,
    payload: Option<PayloadArg>,
    wrench: Option<[f64; 6]>,
    friction: bool,
    motor_inertia: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let (model, terms) = resolve(&robot, gravity, payload, friction, motor_inertia)?;
    let w = wrench_of(wrench)?;
    let n = model.n();
    if let (Some(a), Some(b), Some(c)) = (fast1(&q, n), fast1(&qd, n), fast1(&tau, n)) {
        check_single(a, n, "q")?;
        check_single(b, n, "qd")?;
        check_single(c, n, "tau")?;
        let out = fresh1(py, n);
        let o = out_slice1(&out)?;
        accel_unchecked(&model, &terms, a, b, c, w.as_ref(), o).map_err(errors::core)?;
        return Ok(out.into_any());
    }
    let q: PyReadonlyArrayDyn<'py, f64> = q.extract()?;
    let qd: PyReadonlyArrayDyn<'py, f64> = qd.extract()?;
    let tau: PyReadonlyArrayDyn<'py, f64> = tau.extract()?;
    let a = joint_array(&q, n, "q")?;
    let b = joint_array(&qd, n, "qd")?;
    let c = joint_array(&tau, n, "tau")?;
    same_shape(&a, &b, "qd", n)?;
    same_shape(&a, &c, "tau", n)?;
    let out = new_array(py, q.shape().to_vec());
    let o = out_slice(&out)?;
    if !a.1 {
        check_single(&a.2, n, "q")?;
        check_single(&b.2, n, "qd")?;
        check_single(&c.2, n, "tau")?;
        accel_unchecked(&model, &terms, &a.2, &b.2, &c.2, w.as_ref(), o).map_err(errors::core)?;
    } else {
        let m = with_terms(model, terms);
        py.detach(|| batch::accel_batch(&m, &a.2, &b.2, &c.2, w.as_ref(), o))
            .map_err(errors::core)?;
    }
    Ok(out.into_any())
}

/// (K, Π) in J: two floats or two (N,) arrays.
#[pyfunction]
#[pyo3(signature = (robot, q, qd, gravity=None, payload=None, motor_inertia=true))]
fn dyn_energy<'py>(
    py: Python<'py>,
    robot: PyRef<'py, PyRobot>,
    q: PyReadonlyArrayDyn<'py, f64>,
    qd: PyReadonlyArrayDyn<'py, f64>,
    gravity: Option<[f64; 3]>,
    payload: Option<PayloadArg>,
    motor_inertia: bool,
) -> PyResult<(Arr<'py>, Arr<'py>)> {
    let (model, terms) = resolve(&robot, gravity, payload, false, motor_inertia)?;
    let n = model.n();
    let a = joint_array(&q, n, "q")?;
    let b = joint_array(&qd, n, "qd")?;
    same_shape(&a, &b, "qd", n)?;
    let shape: Vec<usize> = if a.1 { vec![a.0] } else { vec![] };
    let (k, p) = (new_array(py, shape.clone()), new_array(py, shape));
    if !a.1 {
        check_single(&a.2, n, "q")?;
        check_single(&b.2, n, "qd")?;
    } else {
        batch::rows(&a.2, n, "q").map_err(errors::core)?;
        batch::rows(&b.2, n, "qd").map_err(errors::core)?;
    }
    let (ko, po) = (out_slice(&k)?, out_slice(&p)?);
    for r in 0..a.0 {
        let e = energy_terms_unchecked(
            &model,
            &terms,
            &a.2[r * n..r * n + n],
            &b.2[r * n..r * n + n],
        );
        ko[r] = e.kinetic;
        po[r] = e.potential;
    }
    Ok((k, p))
}

fn rows_array<'py>(
    py: Python<'py>,
    v: &[f64],
    rows: usize,
    n: usize,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let arr = new_array(py, vec![rows, n]);
    out_slice(&arr)?.copy_from_slice(v);
    Ok(arr)
}

#[allow(clippy::mut_from_ref)]
fn out_slice1<'a>(arr: &'a Bound<'_, PyArray1<f64>>) -> PyResult<&'a mut [f64]> {
    // SAFETY: as for `out_slice`: a fresh, private, contiguous array.
    unsafe { arr.as_slice_mut() }
        .map_err(|_| errors::input("internal: output array not contiguous"))
}

fn vec_array<'py>(py: Python<'py>, v: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v)
}

/// Drive forces along samples t (N,), q, q̇, q̈ (N, n): dict of arrays and violations.
#[pyfunction]
#[pyo3(signature = (robot, t, q, qd, qdd, gravity=None, payload=None, wrench=None, friction=true, motor_inertia=true))]
#[allow(clippy::too_many_arguments)]
fn dyn_drive_forces<'py>(
    py: Python<'py>,
    robot: PyRef<'py, PyRobot>,
    t: PyReadonlyArray1<'py, f64>,
    q: PyReadonlyArrayDyn<'py, f64>,
    qd: PyReadonlyArrayDyn<'py, f64>,
    qdd: PyReadonlyArrayDyn<'py, f64>,
    gravity: Option<[f64; 3]>,
    payload: Option<PayloadArg>,
    wrench: Option<[f64; 6]>,
    friction: bool,
    motor_inertia: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let (model, terms) = resolve(&robot, gravity, payload, friction, motor_inertia)?;
    let m = with_terms(model, terms);
    let w = wrench_of(wrench)?;
    let n = m.n();
    let a = joint_array(&q, n, "q")?;
    let b = joint_array(&qd, n, "qd")?;
    let c = joint_array(&qdd, n, "qdd")?;
    same_shape(&a, &b, "qd", n)?;
    same_shape(&a, &c, "qdd", n)?;
    let ts = t
        .as_slice()
        .map_err(|_| errors::input("t must be a C-contiguous float64 array"))?;
    let d = py
        .detach(|| drive_forces(&m, ts, &a.2, &b.2, &c.2, w.as_ref()))
        .map_err(errors::core)?;
    let rows = d.t.len();
    let out = PyDict::new(py);
    out.set_item("t", vec_array(py, &d.t))?;
    out.set_item("tau", rows_array(py, &d.tau, rows, n)?)?;
    out.set_item("power", rows_array(py, &d.power, rows, n)?)?;
    out.set_item("peak", vec_array(py, &d.peak))?;
    out.set_item("t_peak", vec_array(py, &d.t_peak))?;
    out.set_item("rms", vec_array(py, &d.rms))?;
    out.set_item("work", vec_array(py, &d.work))?;
    out.set_item("work_positive", vec_array(py, &d.work_positive))?;
    out.set_item("limit", vec_array(py, &d.limit))?;
    let v = PyList::empty(py);
    for x in &d.violations {
        let e = PyDict::new(py);
        e.set_item("joint", x.joint)?;
        e.set_item("t_start", x.t_start)?;
        e.set_item("t_end", x.t_end)?;
        e.set_item("peak", x.peak)?;
        e.set_item("t_peak", x.t_peak)?;
        e.set_item("limit", x.limit)?;
        v.append(e)?;
    }
    out.set_item("violations", v)?;
    Ok(out)
}

/// Drive forces from a Python function `f(t, q, qd) -> tau`.
struct PyTorque {
    f: Py<PyAny>,
    n: usize,
    error: Option<PyErr>,
}

impl TorqueSource for PyTorque {
    fn torque(&mut self, t: f64, q: &[f64], qd: &[f64], tau: &mut [f64]) -> Result<(), CoreError> {
        let n = self.n;
        let result = Python::attach(|py| -> PyResult<()> {
            let r = self.f.call1(
                py,
                (t, PyArray1::from_slice(py, q), PyArray1::from_slice(py, qd)),
            )?;
            let v: Vec<f64> = r.extract(py)?;
            if v.len() != n {
                return Err(errors::input(format!(
                    "the torque function returned {} values at t = {t}, expected {n}",
                    v.len()
                )));
            }
            tau.copy_from_slice(&v);
            Ok(())
        });
        result.map_err(|e| {
            let msg = format!("the torque function failed at t = {t}");
            self.error = Some(e);
            CoreError::input(msg)
        })
    }
}

fn limit_action(s: &str) -> PyResult<LimitAction> {
    match s {
        "ignore" => Ok(LimitAction::Ignore),
        "report" => Ok(LimitAction::Report),
        "stop" => Ok(LimitAction::Stop),
        _ => Err(errors::input(format!(
            "on_limit must be 'ignore', 'report' or 'stop', got {s:?}"
        ))),
    }
}

fn flat(a: &Option<PyReadonlyArrayDyn<'_, f64>>, what: &str) -> PyResult<Vec<f64>> {
    match a {
        Some(x) => Ok(x.as_array().iter().copied().collect()),
        None => Err(errors::input(format!(
            "{what} is required for this torque source"
        ))),
    }
}

/// Forward simulation. `source`: "zero", "table" (table_t, table_tau), "function"
/// (function), "pd" or "computed_torque" (ref_t, ref_q, ref_qd, ref_qdd, kp, kd).
#[pyfunction]
#[pyo3(signature = (robot, q0, qd0, t1, *, t0=0.0, method="dopri5", dt=1e-3, rtol=1e-8, atol=1e-10, max_step=f64::INFINITY, max_steps=1_000_000, source="zero", function=None, table_t=None, table_tau=None, ref_t=None, ref_q=None, ref_qd=None, ref_qdd=None, kp=None, kd=None, gravity_compensation=true, on_limit="report", saturate=false, coulomb_velocity=1e-3, gravity=None, payload=None, wrench=None, friction=true, motor_inertia=true))]
#[allow(clippy::too_many_arguments)]
fn dyn_fdyn<'py>(
    py: Python<'py>,
    robot: PyRef<'py, PyRobot>,
    q0: Vec<f64>,
    qd0: Vec<f64>,
    t1: f64,
    t0: f64,
    method: &str,
    dt: f64,
    rtol: f64,
    atol: f64,
    max_step: f64,
    max_steps: usize,
    source: &str,
    function: Option<Py<PyAny>>,
    table_t: Option<Vec<f64>>,
    table_tau: Option<PyReadonlyArrayDyn<'py, f64>>,
    ref_t: Option<Vec<f64>>,
    ref_q: Option<PyReadonlyArrayDyn<'py, f64>>,
    ref_qd: Option<PyReadonlyArrayDyn<'py, f64>>,
    ref_qdd: Option<PyReadonlyArrayDyn<'py, f64>>,
    kp: Option<Vec<f64>>,
    kd: Option<Vec<f64>>,
    gravity_compensation: bool,
    on_limit: &str,
    saturate: bool,
    coulomb_velocity: f64,
    gravity: Option<[f64; 3]>,
    payload: Option<PayloadArg>,
    wrench: Option<[f64; 6]>,
    friction: bool,
    motor_inertia: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let (model, terms) = resolve(&robot, gravity, payload, friction, motor_inertia)?;
    let m = with_terms(model, terms);
    let w = wrench_of(wrench)?;
    let n = m.n();
    let method = match method {
        "rk4" => Method::Rk4 { dt },
        "dopri5" | "dormand_prince" => Method::DormandPrince {
            rtol,
            atol,
            max_step,
        },
        other => {
            return Err(errors::input(format!(
                "method must be 'rk4' or 'dopri5', got {other:?}"
            )))
        }
    };
    let opts = FdynOptions {
        method,
        t0,
        t1,
        max_steps,
        on_limit: limit_action(on_limit)?,
        saturate,
        coulomb_velocity,
    };
    let reference = || -> PyResult<Reference> {
        let t = ref_t
            .clone()
            .ok_or_else(|| errors::input("ref_t is required for a tracking controller"))?;
        Reference::new(
            t,
            flat(&ref_q, "ref_q")?,
            flat(&ref_qd, "ref_qd")?,
            flat(&ref_qdd, "ref_qdd")?,
            n,
        )
        .map_err(errors::core)
    };
    let gains = |k: &Option<Vec<f64>>, what: &str| -> PyResult<Vec<f64>> {
        k.clone()
            .ok_or_else(|| errors::input(format!("{what} is required for a tracking controller")))
    };
    let result: Result<FdynResult, CoreError> = match source {
        "zero" => py.detach(|| fdyn(&m, &q0, &qd0, &mut ZeroTorque, w.as_ref(), &opts)),
        "table" => {
            let t =
                table_t.ok_or_else(|| errors::input("table_t is required for source='table'"))?;
            let mut table =
                TorqueTable::new(t, flat(&table_tau, "table_tau")?, n).map_err(errors::core)?;
            py.detach(|| fdyn(&m, &q0, &qd0, &mut table, w.as_ref(), &opts))
        }
        "function" => {
            let f = function
                .ok_or_else(|| errors::input("function is required for source='function'"))?;
            let mut src = PyTorque { f, n, error: None };
            let r = fdyn(&m, &q0, &qd0, &mut src, w.as_ref(), &opts);
            if let Some(e) = src.error.take() {
                return Err(e);
            }
            r
        }
        "pd" => {
            let mut c = PdController::new(
                reference()?,
                gains(&kp, "kp")?,
                gains(&kd, "kd")?,
                gravity_compensation.then_some(&*m),
            )
            .map_err(errors::core)?;
            py.detach(|| fdyn(&m, &q0, &qd0, &mut c, w.as_ref(), &opts))
        }
        "computed_torque" => {
            let mut c = ComputedTorque::new(reference()?, gains(&kp, "kp")?, gains(&kd, "kd")?, &m)
                .map_err(errors::core)?;
            py.detach(|| fdyn(&m, &q0, &qd0, &mut c, w.as_ref(), &opts))
        }
        other => {
            return Err(errors::input(format!(
            "source must be 'zero', 'table', 'function', 'pd' or 'computed_torque', got {other:?}"
        )))
        }
    };
    let r = result.map_err(errors::core)?;
    let rows = r.t.len();
    let out = PyDict::new(py);
    out.set_item("t", vec_array(py, &r.t))?;
    out.set_item("q", rows_array(py, &r.q, rows, n)?)?;
    out.set_item("qd", rows_array(py, &r.qd, rows, n)?)?;
    out.set_item("qdd", rows_array(py, &r.qdd, rows, n)?)?;
    out.set_item("tau", rows_array(py, &r.tau, rows, n)?)?;
    out.set_item("status", r.status.as_str())?;
    out.set_item("accepted", r.accepted)?;
    out.set_item("rejected", r.rejected)?;
    out.set_item("evaluations", r.evaluations)?;
    let ev = PyList::empty(py);
    for e in &r.events {
        let d = PyDict::new(py);
        d.set_item("t", e.t)?;
        d.set_item("joint", e.joint)?;
        d.set_item("bound", if e.upper { "upper" } else { "lower" })?;
        d.set_item("limit", e.limit)?;
        d.set_item("qd", e.qd)?;
        ev.append(d)?;
    }
    out.set_item("events", ev)?;
    Ok(out)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(dyn_rne, m)?)?;
    m.add_function(wrap_pyfunction!(dyn_gravload, m)?)?;
    m.add_function(wrap_pyfunction!(dyn_inertia, m)?)?;
    m.add_function(wrap_pyfunction!(dyn_coriolis, m)?)?;
    m.add_function(wrap_pyfunction!(dyn_accel, m)?)?;
    m.add_function(wrap_pyfunction!(dyn_energy, m)?)?;
    m.add_function(wrap_pyfunction!(dyn_drive_forces, m)?)?;
    m.add_function(wrap_pyfunction!(dyn_fdyn, m)?)?;
    Ok(())
}
