//! Bindings of `robocell-petri` (wrapped by the Python subpackage `robocell.petri`).
//!
//! Flat names with the `Petri` prefix: `PetriNet` (an immutable net) and `PetriGraph`
//! (a reachability graph). Structured results cross as JSON text, which the Python
//! side turns into typed dataclasses; every error is a `robocell.errors` exception.

use std::path::PathBuf;
use std::sync::Arc;

use pyo3::prelude::*;
use robocell_doc::Document;
use robocell_petri as petri;
use robocell_petri::{Limits, Net, PetriError, ReachabilityGraph, Strategy};

use crate::errors;

fn to_py(e: PetriError) -> PyErr {
    match e {
        PetriError::Doc(d) => errors::doc_error(&d),
        PetriError::Model(m) => errors::raise(errors::Kind::Model, m),
        PetriError::NotEnabled { .. } | PetriError::Input(_) => errors::input(e.to_string()),
        PetriError::Overflow(_) => errors::raise(errors::Kind::Limit, e.to_string()),
    }
}

/// (F, H, C) as nested lists.
type Matrices = (Vec<Vec<i64>>, Vec<Vec<i64>>, Vec<Vec<i64>>);

fn delay_choice(s: &str) -> PyResult<petri::timed::DelayChoice> {
    use petri::timed::DelayChoice as D;
    match s {
        "nominal" => Ok(D::Nominal),
        "min" => Ok(D::Min),
        "max" => Ok(D::Max),
        other => Err(errors::input(format!(
            "delays = `{other}`: expected \"nominal\", \"min\" or \"max\""
        ))),
    }
}

fn json_text(v: &serde_json::Value) -> String {
    v.to_string()
}

/// An immutable Petri net.
#[pyclass(frozen, module = "robocell._native")]
pub struct PetriNet {
    net: Arc<Net>,
}

/// A reachability graph (or its explored part).
#[pyclass(frozen, module = "robocell._native")]
pub struct PetriGraph {
    net: Arc<Net>,
    graph: Arc<ReachabilityGraph>,
}

fn limits(
    max_states: usize,
    max_seconds: Option<f64>,
    max_bytes: Option<usize>,
    strategy: &str,
    threads: usize,
) -> PyResult<Limits> {
    let strategy = match strategy {
        "bfs" => Strategy::Bfs,
        "dfs" => Strategy::Dfs,
        other => {
            return Err(errors::input(format!(
                "strategy `{other}`: expected \"bfs\" or \"dfs\""
            )))
        }
    };
    if max_states == 0 {
        return Err(errors::input("max_states must be ≥ 1"));
    }
    if let Some(s) = max_seconds {
        if !(s.is_finite() && s > 0.0) {
            return Err(errors::input(format!("max_seconds = {s} must be > 0")));
        }
    }
    Ok(Limits {
        max_states,
        max_seconds,
        max_bytes,
        strategy,
        threads,
    })
}

fn run_explore(
    py: Python<'_>,
    net: &Net,
    lim: &Limits,
    progress: Option<&Bound<'_, PyAny>>,
    analyze: Option<&petri::report::AnalysisOptions>,
) -> PyResult<(ReachabilityGraph, Option<serde_json::Value>)> {
    let mut py_err: Option<PyErr> = None;
    let mut cb = |p: &petri::Progress| -> bool {
        if let Err(e) = py.check_signals() {
            py_err = Some(e);
            return false;
        }
        if let Some(f) = progress {
            let d = pyo3::types::PyDict::new(py);
            let ok = d.set_item("states", p.states).is_ok()
                && d.set_item("expanded", p.expanded).is_ok()
                && d.set_item("edges", p.edges).is_ok()
                && d.set_item("seconds", p.seconds).is_ok()
                && d.set_item("bytes", p.bytes).is_ok();
            if !ok {
                return true;
            }
            match f.call1((d,)) {
                Ok(r) => return !matches!(r.extract::<Option<bool>>(), Ok(Some(false))),
                Err(e) => {
                    py_err = Some(e);
                    return false;
                }
            }
        }
        true
    };
    let out = if let Some(opts) = analyze {
        let opts = petri::report::AnalysisOptions {
            limits: *lim,
            ..*opts
        };
        petri::report::analyze_with(net, &opts, &mut cb).map(|(g, v)| (g, Some(v)))
    } else {
        petri::explore(net, lim, &mut cb).map(|g| (g, None))
    };
    if let Some(e) = py_err {
        return Err(e);
    }
    out.map_err(to_py)
}

/// The Farkas enumeration for Python: the semiflows, or `LimitError` saying which bound
/// stopped it.
fn semiflows_py(
    a: &[Vec<i64>],
    max_rows: usize,
    max_seconds: Option<f64>,
    kind: &str,
) -> PyResult<Vec<Vec<i64>>> {
    use petri::invariants::{semiflows_within, SemiflowLimits, Semiflows};
    if max_rows == 0 {
        return Err(errors::input("max_rows must be ≥ 1"));
    }
    if let Some(s) = max_seconds {
        if !(s.is_finite() && s > 0.0) {
            return Err(errors::input(format!("max_seconds = {s} must be > 0")));
        }
    }
    let limits = SemiflowLimits {
        max_rows,
        deadline: petri::Deadline::after(max_seconds),
    };
    match semiflows_within(a, &limits).map_err(to_py)? {
        Semiflows::Complete(v) => Ok(v),
        Semiflows::Incomplete(why) => Err(errors::raise(
            errors::Kind::Limit,
            format!(
                "incomplete: the minimal {kind}-semiflows were not all found: {why} \
                 (raise max_rows/max_seconds; the invariant basis is always cheap)"
            ),
        )),
    }
}

impl PetriNet {
    /// A net from a parsed (or refused) description document.
    fn from_doc(doc: Result<Document, robocell_doc::DocError>) -> PyResult<PetriNet> {
        let doc = doc.map_err(|e| errors::doc_error(&e))?;
        let net = petri::description::from_document(&doc).map_err(to_py)?;
        Ok(PetriNet { net: Arc::new(net) })
    }
}

#[pymethods]
impl PetriNet {
    /// Read a net from .pnml, .yaml, .yml or .json.
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<PetriNet> {
        let net = petri::pnml::read_any(&path).map_err(to_py)?;
        Ok(PetriNet { net: Arc::new(net) })
    }

    /// Build from a description in the YAML/JSON net format (text); `source` names it.
    #[staticmethod]
    #[pyo3(signature = (text, source = "<net>"))]
    fn from_text(text: &str, source: &str) -> PyResult<PetriNet> {
        PetriNet::from_doc(Document::parse(text, source))
    }

    /// Build from JSON text that a program wrote (`Net.from_dict`): read by the fast
    /// JSON reader (errors name the field, not a line of the generated text).
    #[staticmethod]
    #[pyo3(signature = (text, source = "<dict>"))]
    fn from_json(text: &str, source: &str) -> PyResult<PetriNet> {
        PetriNet::from_doc(Document::parse_generated(text, source))
    }

    /// Parse PNML text.
    #[staticmethod]
    #[pyo3(signature = (text, source = "<pnml>"))]
    fn from_pnml(text: &str, source: &str) -> PyResult<PetriNet> {
        let net = petri::pnml::parse(text, source).map_err(to_py)?;
        Ok(PetriNet { net: Arc::new(net) })
    }

    /// A classic net: "philosophers" (n), "mutex" (n), "buffer" (n = capacity),
    /// "cell" (n machines; load/process/unload delays), "token_ring", "pair_ring",
    /// "choice_ring" (n ≥ 2 stages).
    #[staticmethod]
    #[pyo3(signature = (kind, n, load_s = 1.0, process_s = 5.0, unload_s = 1.0))]
    fn classic(
        kind: &str,
        n: usize,
        load_s: f64,
        process_s: f64,
        unload_s: f64,
    ) -> PyResult<PetriNet> {
        use petri::classic as c;
        let net = match kind {
            "philosophers" if n >= 2 => c::dining_philosophers(n),
            "mutex" if n >= 1 => c::mutex(n),
            "buffer" if n >= 1 => c::bounded_buffer(u32::try_from(n).unwrap_or(u32::MAX)),
            "cell" if n >= 1 => c::k_machine_cell(n, load_s, process_s, unload_s),
            // Scalable nets of docs/performance.md (token ring; Farkas-hard rings).
            "token_ring" if n >= 2 => c::token_ring(n),
            "pair_ring" if n >= 2 => c::pair_ring(n),
            "choice_ring" if n >= 2 => c::choice_ring(n),
            _ => {
                return Err(errors::input(format!(
                    "unknown classic net `{}` with n = {n}; expected philosophers (n ≥ 2), \
                     mutex, buffer or cell (n ≥ 1)",
                    robocell_doc::clip(kind)
                )))
            }
        }
        .map_err(to_py)?;
        Ok(PetriNet { net: Arc::new(net) })
    }

    /// The net in the YAML/JSON description format, as JSON text.
    fn to_json(&self) -> String {
        json_text(&petri::description::to_value(&self.net))
    }

    /// The net as PNML text.
    fn to_pnml(&self) -> String {
        petri::pnml::write(&self.net)
    }

    /// The net as Graphviz DOT text (read and inhibitor arcs, capacities included).
    fn to_dot(&self) -> String {
        petri::dot::net_to_dot(&self.net)
    }

    /// Name of the net.
    #[getter]
    fn name(&self) -> String {
        self.net.name.clone()
    }

    /// Initial marking μ0.
    fn initial_marking(&self) -> Vec<u32> {
        self.net.initial_marking()
    }

    /// Indices of the transitions enabled at a marking.
    fn enabled(&self, marking: Vec<u32>) -> PyResult<Vec<usize>> {
        self.net.check_marking(&marking).map_err(to_py)?;
        Ok(self.net.enabled(&marking))
    }

    /// Fire transition `t` (index) at a marking; error naming the places short of tokens.
    fn fire(&self, marking: Vec<u32>, t: usize) -> PyResult<Vec<u32>> {
        self.net.fire(&marking, t).map_err(to_py)
    }

    /// Index of a transition by id or name.
    fn transition_index(&self, id: &str) -> PyResult<usize> {
        self.net.require_transition(id).map_err(to_py)
    }

    /// (F, H, C) as T×P integer matrices (rows transitions, columns places).
    fn matrices(&self) -> PyResult<Matrices> {
        self.net
            .check_dense("the F, H, C matrices")
            .map_err(to_py)?;
        Ok((
            self.net.input_matrix(),
            self.net.output_matrix(),
            self.net.incidence_matrix(),
        ))
    }

    /// Is the net a marked graph (timed event graph)?
    fn is_marked_graph(&self) -> bool {
        self.net.is_marked_graph()
    }

    /// Explore the reachability graph.
    #[pyo3(signature = (max_states = 10_000_000, max_seconds = None, max_bytes = None, strategy = "bfs", progress = None, threads = 1))]
    #[allow(clippy::too_many_arguments)] // the Python keyword arguments of the explorer's bounds
    fn reachability(
        &self,
        py: Python<'_>,
        max_states: usize,
        max_seconds: Option<f64>,
        max_bytes: Option<usize>,
        strategy: &str,
        progress: Option<Bound<'_, PyAny>>,
        threads: usize,
    ) -> PyResult<PetriGraph> {
        let lim = limits(max_states, max_seconds, max_bytes, strategy, threads)?;
        let (g, _) = run_explore(py, &self.net, &lim, progress.as_ref(), None)?;
        Ok(PetriGraph {
            net: self.net.clone(),
            graph: Arc::new(g),
        })
    }

    /// Reachability graph plus the full analysis report (JSON text); every phase within
    /// `max_seconds`, the minimal semiflows only with `semiflows`.
    #[pyo3(signature = (max_states = 10_000_000, max_seconds = None, max_bytes = None, strategy = "bfs", progress = None, threads = 1, semiflows = false, max_semiflow_rows = 10_000))]
    #[allow(clippy::too_many_arguments)] // the Python keyword arguments of the analysis' bounds
    fn analyze(
        &self,
        py: Python<'_>,
        max_states: usize,
        max_seconds: Option<f64>,
        max_bytes: Option<usize>,
        strategy: &str,
        progress: Option<Bound<'_, PyAny>>,
        threads: usize,
        semiflows: bool,
        max_semiflow_rows: usize,
    ) -> PyResult<(PetriGraph, String)> {
        let lim = limits(max_states, max_seconds, max_bytes, strategy, threads)?;
        if max_semiflow_rows == 0 {
            return Err(errors::input("max_semiflow_rows must be ≥ 1"));
        }
        let opts = petri::report::AnalysisOptions {
            limits: lim,
            semiflows,
            max_semiflow_rows,
            ..Default::default()
        };
        let (g, v) = run_explore(py, &self.net, &lim, progress.as_ref(), Some(&opts))?;
        Ok((
            PetriGraph {
                net: self.net.clone(),
                graph: Arc::new(g),
            },
            v.map(|v| json_text(&v)).unwrap_or_default(),
        ))
    }

    /// Minimal-support P-semiflows (one coefficient per place), within a row limit of
    /// the Farkas table and a time budget (`LimitError` when either is reached).
    #[pyo3(signature = (max_rows = 200_000, max_seconds = None))]
    fn p_invariants(&self, max_rows: usize, max_seconds: Option<f64>) -> PyResult<Vec<Vec<i64>>> {
        let a = petri::invariants::place_transition_incidence(&self.net);
        semiflows_py(&a, max_rows, max_seconds, "P")
    }

    /// Minimal-support T-semiflows (one coefficient per transition), bounded as
    /// `p_invariants`.
    #[pyo3(signature = (max_rows = 200_000, max_seconds = None))]
    fn t_invariants(&self, max_rows: usize, max_seconds: Option<f64>) -> PyResult<Vec<Vec<i64>>> {
        semiflows_py(&self.net.incidence_matrix(), max_rows, max_seconds, "T")
    }

    /// Integer basis of all P-invariants (signs allowed).
    fn p_invariant_basis(&self) -> PyResult<Vec<Vec<i64>>> {
        petri::invariants::p_invariant_basis(&self.net).map_err(to_py)
    }

    /// Integer basis of all T-invariants (signs allowed).
    fn t_invariant_basis(&self) -> PyResult<Vec<Vec<i64>>> {
        petri::invariants::t_invariant_basis(&self.net).map_err(to_py)
    }

    /// Karp–Miller coverability graph as JSON text (ω written as null).
    #[pyo3(signature = (max_nodes = 1_000_000))]
    fn coverability(&self, max_nodes: usize) -> PyResult<String> {
        let c = petri::karp_miller::coverability(&self.net, max_nodes).map_err(to_py)?;
        let om = |m: &Vec<u32>| -> Vec<Option<u32>> {
            m.iter()
                .map(|&v| (v != petri::karp_miller::OMEGA).then_some(v))
                .collect()
        };
        let v = serde_json::json!({
            "markings": c.markings.iter().map(om).collect::<Vec<_>>(),
            "edges": c.edges.iter().map(|&(a, t, b)| serde_json::json!([a, self.net.transitions[t].id, b])).collect::<Vec<_>>(),
            "bounds": c.bounds,
            "complete": c.complete,
            "pumping": c.pumping.iter().map(|w| serde_json::json!({
                "place": self.net.places[w.place].id,
                "prefix": self.net.names(&w.prefix),
                "pump": self.net.names(&w.pump),
            })).collect::<Vec<_>>(),
        });
        Ok(json_text(&v))
    }

    /// Earliest-firing timed simulation as JSON text.
    #[pyo3(signature = (horizon = None, max_firings = 100_000, stop_when_periodic = false, delays = "nominal"))]
    fn simulate_timed(
        &self,
        horizon: Option<f64>,
        max_firings: usize,
        stop_when_periodic: bool,
        delays: &str,
    ) -> PyResult<String> {
        let h = horizon.unwrap_or(f64::INFINITY);
        if h.is_nan() || h < 0.0 {
            return Err(errors::input(format!("horizon = {h} s must be ≥ 0")));
        }
        let opt = petri::timed::SimOptions {
            horizon: h,
            max_firings,
            stop_when_periodic,
            delays: delay_choice(delays)?,
        };
        let run = petri::timed::simulate(&self.net, &opt).map_err(to_py)?;
        let ids = |t: usize| self.net.transitions[t].id.clone();
        let v = serde_json::json!({
            "trace": run.trace.iter().map(|f| serde_json::json!([ids(f.transition), f.start, f.end])).collect::<Vec<_>>(),
            "end_time": run.end_time,
            "deadlocked": run.deadlocked,
            "final_marking": run.final_marking,
            "periodic": run.periodic.as_ref().map(|p| serde_json::json!({
                "start": p.start,
                "period": p.period,
                "cycle_time": p.cycle_time,
                "reference": ids(p.reference),
                "firings": p.firings,
                "place_mean_tokens": p.place_mean_tokens,
                "transition_busy": p.transition_busy,
            })),
        });
        Ok(json_text(&v))
    }

    /// Largest siphon (trap when `trap`) inside a set of place indices.
    #[pyo3(signature = (places, trap = false))]
    fn maximal_siphon(&self, places: Vec<usize>, trap: bool) -> PyResult<Vec<usize>> {
        if let Some(&p) = places.iter().find(|&&p| p >= self.net.places.len()) {
            return Err(errors::input(format!(
                "place index {p} out of range; the net has {} places",
                self.net.places.len()
            )));
        }
        Ok(if trap {
            petri::siphons::maximal_trap(&self.net, &places)
        } else {
            petri::siphons::maximal_siphon(&self.net, &places)
        })
    }

    /// Exact cycle time of a timed event graph (max-plus, Karp), s.
    #[pyo3(signature = (delays = "nominal"))]
    fn event_graph_cycle_time(&self, delays: &str) -> PyResult<f64> {
        petri::timed::event_graph_cycle_time_with(&self.net, delay_choice(delays)?).map_err(to_py)
    }

    /// Textbook marking table for steps of transition ids: list of (fired, marking).
    fn marking_table(&self, steps: Vec<Vec<String>>) -> PyResult<Vec<(Vec<String>, Vec<u32>)>> {
        let rows = petri::marking_table::marking_table(&self.net, &steps).map_err(to_py)?;
        Ok(rows.into_iter().map(|r| (r.fired, r.marking)).collect())
    }

    /// Plain-text rendering of a marking table.
    fn render_marking_table(&self, steps: Vec<Vec<String>>) -> PyResult<String> {
        let rows = petri::marking_table::marking_table(&self.net, &steps).map_err(to_py)?;
        Ok(petri::marking_table::render(&self.net, &rows))
    }
}

#[pymethods]
impl PetriGraph {
    /// Number of stored markings.
    #[getter]
    fn num_states(&self) -> usize {
        self.graph.num_states()
    }

    /// Number of stored edges.
    #[getter]
    fn num_edges(&self) -> usize {
        self.graph.num_edges()
    }

    /// Every reachable marking stored and expanded.
    #[getter]
    fn complete(&self) -> bool {
        self.graph.complete
    }

    /// The limit that stopped an incomplete exploration.
    #[getter]
    fn stopped_by(&self) -> Option<String> {
        self.graph.stopped_by.as_ref().map(|s| s.to_string())
    }

    /// Seconds of exploration.
    #[getter]
    fn seconds(&self) -> f64 {
        self.graph.seconds
    }

    /// Bytes of storage kept.
    #[getter]
    fn bytes(&self) -> usize {
        self.graph.bytes()
    }

    /// Marking of state i.
    fn marking(&self, i: usize) -> PyResult<Vec<u32>> {
        if i >= self.graph.num_states() {
            return Err(errors::input(format!(
                "state {i} does not exist; the graph has {} states",
                self.graph.num_states()
            )));
        }
        Ok(self.graph.marking(i))
    }

    /// Outgoing edges of state i as (transition index, target).
    fn successors(&self, i: usize) -> PyResult<Vec<(usize, usize)>> {
        if i >= self.graph.num_states() {
            return Err(errors::input(format!(
                "state {i} does not exist; the graph has {} states",
                self.graph.num_states()
            )));
        }
        Ok(self.graph.successors(i).collect())
    }

    /// State number of a marking, or None.
    fn find(&self, marking: Vec<u32>) -> Option<usize> {
        self.graph.find(&marking)
    }

    /// Properties as JSON text.
    fn properties(&self) -> String {
        let p = petri::properties::properties(&self.net, &self.graph, petri::report::MAX_WITNESSES);
        let n = &self.net;
        json_text(&serde_json::json!({
            "deadlock_count": p.deadlock_count,
            "deadlocks": p.deadlocks.iter().map(|d| serde_json::json!({
                "state": d.state, "marking": d.marking, "sequence": n.names(&d.path)
            })).collect::<Vec<_>>(),
            "dead_transitions": n.names(&p.dead_transitions),
            "quasi_live": p.quasi_live,
            "live": p.live,
            "live_transitions": p.live_transitions,
            "reversible": p.reversible,
            "home_marking": p.home_marking,
            "home_markings_exist": p.home_markings_exist,
            "bounds": p.bounds,
            "safe": p.safe,
        }))
    }

    /// The whole graph in the textbook's marking-table layout (small graphs).
    fn to_table(&self) -> String {
        petri::marking_table::render_graph(&self.net, &self.graph)
    }

    /// Graphviz DOT text.
    fn to_dot(&self) -> String {
        self.graph.to_dot(&self.net)
    }

    /// JSON text (places, transitions, markings, edges).
    fn to_json(&self) -> String {
        json_text(&self.graph.to_json(&self.net))
    }
}

/// Isomorphism of two nets' reachability graphs up to renaming (JSON text or None).
#[pyfunction]
#[pyo3(signature = (a, b, max_states = 1_000_000, budget = 100_000))]
fn petri_isomorphic(
    py: Python<'_>,
    a: &PetriNet,
    b: &PetriNet,
    max_states: usize,
    budget: usize,
) -> PyResult<Option<String>> {
    let lim = limits(max_states, None, None, "bfs", 1)?;
    let (ga, _) = run_explore(py, &a.net, &lim, None, None)?;
    let (gb, _) = run_explore(py, &b.net, &lim, None, None)?;
    let iso = petri::isomorphism::isomorphic(&a.net, &ga, &b.net, &gb, budget).map_err(to_py)?;
    Ok(iso.map(|i| {
        let tmap: serde_json::Map<String, serde_json::Value> = i
            .transitions
            .iter()
            .enumerate()
            .map(|(k, &j)| {
                (
                    a.net.transitions[k].id.clone(),
                    serde_json::json!(b.net.transitions[j].id),
                )
            })
            .collect();
        let pmap = i.places.as_ref().map(|ps| {
            ps.iter()
                .enumerate()
                .map(|(k, &j)| {
                    (
                        a.net.places[k].id.clone(),
                        serde_json::json!(b.net.places[j].id),
                    )
                })
                .collect::<serde_json::Map<_, _>>()
        });
        json_text(&serde_json::json!({"transitions": tmap, "places": pmap, "states": i.states}))
    }))
}

/// JSON Schema of the YAML/JSON net file format.
#[pyfunction]
fn petri_net_schema() -> String {
    petri::description::net_schema()
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(petri_net_schema, m)?)?;
    m.add_class::<PetriNet>()?;
    m.add_class::<PetriGraph>()?;
    m.add_function(wrap_pyfunction!(petri_isomorphic, m)?)?;
    Ok(())
}
