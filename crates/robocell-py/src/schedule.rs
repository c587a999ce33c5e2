//! Bindings of `robocell-schedule` (wrapped by the Python subpackage `robocell.schedule`).
//!
//! Flat functions with the `schedule_` prefix. The cell crosses as plain lists (the
//! Python side has already turned arrays into lists and checked dimensions); the Rust
//! side validates every entry and raises `InputError` naming the argument. Results
//! cross as JSON text, which the Python side turns into typed dataclasses. Searches and
//! evaluations run with the GIL released.

use pyo3::prelude::*;
use robocell_schedule::event_graph::{self, Evaluation, EventGraph};
use robocell_schedule::limits::Limits;
use robocell_schedule::operation::{self, check_ops, ops_from_order, order_of};
use robocell_schedule::optimize::{self, Options, Outcome};
use robocell_schedule::schedule::{self as sched, Schedule};
use robocell_schedule::{
    textbook, Action, Instance, InstanceInput, LoadedTravel, Op, ScheduleError,
};
use serde_json::{json, Value};

use crate::errors;

fn to_py(e: ScheduleError) -> PyErr {
    match e {
        ScheduleError::Input { .. } => errors::input(e.to_string()),
    }
}

/// `travel_loaded` as a vector (i → i + 1) or a matrix.
fn loaded_arg(obj: &Bound<'_, PyAny>) -> PyResult<LoadedTravel> {
    if let Ok(rows) = obj.extract::<Vec<Vec<f64>>>() {
        return Ok(LoadedTravel::Matrix(rows));
    }
    if let Ok(v) = obj.extract::<Vec<f64>>() {
        return Ok(LoadedTravel::Adjacent(v));
    }
    Err(errors::input(
        "travel_loaded: expected a (m + 1,) vector or an (n, n) matrix of times (s)",
    ))
}

/// The cell from the Python arguments.
#[allow(clippy::too_many_arguments)]
fn instance(
    processing: Vec<f64>,
    travel_empty: Vec<Vec<f64>>,
    travel_loaded: &Bound<'_, PyAny>,
    pick: Vec<f64>,
    place: Vec<f64>,
    grippers: usize,
    storage: usize,
    no_wait: Option<Vec<bool>>,
    swap: f64,
) -> PyResult<Instance> {
    Instance::new(InstanceInput {
        processing,
        travel_empty,
        travel_loaded: loaded_arg(travel_loaded)?,
        pick,
        place,
        no_wait: no_wait.unwrap_or_default(),
        grippers,
        storage,
        swap,
    })
    .map_err(to_py)
}

fn op_json(op: &Op) -> Value {
    json!([op.action.name(), op.station, op.gripper])
}

fn ops_json(ops: &[Op]) -> Value {
    Value::Array(ops.iter().map(op_json).collect())
}

fn finite(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

fn schedule_json(s: &Schedule) -> Value {
    let ops: Vec<Value> = s
        .ops
        .iter()
        .map(|o| {
            json!({
                "action": o.op.action.name(), "station": o.op.station, "gripper": o.op.gripper,
                "start": o.start, "end": o.end, "travel": o.travel, "wait": o.wait,
            })
        })
        .collect();
    let machines: Vec<Value> = s
        .machines
        .iter()
        .map(|m| {
            let iv: Vec<Value> = m
                .intervals
                .iter()
                .map(|i| json!([i.start, i.end, i.state.name()]))
                .collect();
            json!({"station": m.station, "utilization": m.utilization, "intervals": iv})
        })
        .collect();
    json!({
        "period": s.period, "units": s.units, "robot_wait": s.robot_wait,
        "operations": ops, "machines": machines,
    })
}

fn evaluation_json(inst: &Instance, ops: &[Op], ev: &Evaluation, g: Option<&EventGraph>) -> Value {
    let schedule = g
        .and_then(|g| sched::from_evaluation(inst, g, ev))
        .map_or(Value::Null, |s| schedule_json(&s));
    json!({
        "feasible": ev.feasible(),
        "reason": ev.infeasible,
        "period": finite(ev.period),
        "cycle_time": finite(ev.cycle_time()),
        "units": ev.units,
        "critical": ev.critical,
        "order": order_of(inst, ops),
        "operations": ops_json(ops),
        "schedule": schedule,
    })
}

fn evaluate_json(inst: &Instance, ops: &[Op]) -> Value {
    match EventGraph::build(inst, ops) {
        Ok(g) => {
            let ev = event_graph::evaluate_graph(inst, &g);
            evaluation_json(inst, ops, &ev, Some(&g))
        }
        Err(_) => evaluation_json(inst, ops, &event_graph::evaluate(inst, ops), None),
    }
}

fn outcome_json(inst: &Instance, out: &Outcome) -> Value {
    let ranked: Vec<Value> = out
        .ranked
        .iter()
        .map(|r| {
            json!({
                "cycle_time": r.cycle_time, "period": r.cycle_time * r.units as f64,
                "units": r.units, "order": order_of(inst, &r.ops), "operations": ops_json(&r.ops),
            })
        })
        .collect();
    let mut named = serde_json::Map::new();
    for n in &out.named {
        named.insert(
            n.name.to_string(),
            evaluation_json(inst, &n.ops, &n.evaluation, None),
        );
    }
    let best = out
        .ranked
        .first()
        .map_or(Value::Null, |r| evaluate_json(inst, &r.ops));
    json!({
        "ranked": ranked, "lower_bound": out.lower_bound, "exact": out.exact,
        "reason": out.reason, "method": out.method, "nodes": out.nodes,
        "seconds": out.seconds, "named": named, "best": best,
    })
}

fn parse_ops(ops: Vec<(String, usize, usize)>) -> PyResult<Vec<Op>> {
    ops.into_iter()
        .enumerate()
        .map(|(k, (a, station, gripper))| {
            let action = match a.as_str() {
                "unload" => Action::Unload,
                "load" => Action::Load,
                other => {
                    return Err(errors::input(format!(
                        "operations[{k}]: action `{other}`; expected \"unload\" or \"load\""
                    )))
                }
            };
            Ok(Op {
                action,
                station,
                gripper,
            })
        })
        .collect()
}

/// Best cycles of a cell (see `robocell.schedule.optimal_cycle`), as JSON text.
#[pyfunction]
#[pyo3(signature = (processing, travel_empty, travel_loaded, pick, place, grippers = 1, storage = 0, k = 1, top = 10, no_wait = None, swap = 0.0, max_seconds = 60.0, max_nodes = 50_000_000, seed = 0))]
#[allow(clippy::too_many_arguments)]
fn schedule_optimal(
    py: Python<'_>,
    processing: Vec<f64>,
    travel_empty: Vec<Vec<f64>>,
    travel_loaded: &Bound<'_, PyAny>,
    pick: Vec<f64>,
    place: Vec<f64>,
    grippers: usize,
    storage: usize,
    k: usize,
    top: usize,
    no_wait: Option<Vec<bool>>,
    swap: f64,
    max_seconds: f64,
    max_nodes: u64,
    seed: u64,
) -> PyResult<String> {
    let inst = instance(
        processing,
        travel_empty,
        travel_loaded,
        pick,
        place,
        grippers,
        storage,
        no_wait,
        swap,
    )?;
    let opts = Options {
        units: k,
        top,
        limits: Limits {
            max_nodes,
            max_seconds,
        },
        seed,
    };
    let out = py
        .detach(|| optimize::optimal_cycle(&inst, &opts).map(|o| outcome_json(&inst, &o)))
        .map_err(to_py)?;
    Ok(out.to_string())
}

/// Cycle time and schedule of one cycle (an activity order or operations), as JSON.
#[pyfunction]
#[pyo3(signature = (order, operations, processing, travel_empty, travel_loaded, pick, place, grippers = 1, storage = 0, no_wait = None, swap = 0.0))]
#[allow(clippy::too_many_arguments)]
fn schedule_evaluate(
    py: Python<'_>,
    order: Option<Vec<usize>>,
    operations: Option<Vec<(String, usize, usize)>>,
    processing: Vec<f64>,
    travel_empty: Vec<Vec<f64>>,
    travel_loaded: &Bound<'_, PyAny>,
    pick: Vec<f64>,
    place: Vec<f64>,
    grippers: usize,
    storage: usize,
    no_wait: Option<Vec<bool>>,
    swap: f64,
) -> PyResult<String> {
    let inst = instance(
        processing,
        travel_empty,
        travel_loaded,
        pick,
        place,
        grippers,
        storage,
        no_wait,
        swap,
    )?;
    let ops = match (order, operations) {
        (Some(o), None) => {
            operation::check_order(&o, inst.m()).map_err(to_py)?;
            ops_from_order(&o)
        }
        (None, Some(ops)) => parse_ops(ops)?,
        _ => {
            return Err(errors::input(
                "cycle: give either an activity order or a sequence of operations",
            ))
        }
    };
    check_ops(&inst, &ops).map_err(to_py)?;
    Ok(py.detach(|| evaluate_json(&inst, &ops)).to_string())
}

/// The textbook scenes a cell can run: (name, operations).
#[pyfunction]
#[pyo3(signature = (m, grippers = 1, storage = 0))]
fn schedule_textbook(
    m: usize,
    grippers: usize,
    storage: usize,
) -> PyResult<Vec<(String, Vec<(String, usize, usize)>)>> {
    if m == 0 {
        return Err(errors::input("m = 0: a cell needs at least one machine"));
    }
    if !(1..=2).contains(&grippers) {
        return Err(errors::input(format!(
            "grippers = {grippers}; expected 1 or 2"
        )));
    }
    Ok(textbook::scenes(m, grippers, storage)
        .into_iter()
        .map(|(name, ops)| {
            let ops = ops
                .iter()
                .map(|o| (o.action.name().to_string(), o.station, o.gripper))
                .collect();
            (name.to_string(), ops)
        })
        .collect())
}

/// Add the scheduling functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(schedule_optimal, m)?)?;
    m.add_function(wrap_pyfunction!(schedule_evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(schedule_textbook, m)?)?;
    Ok(())
}
