//! The analysis report as JSON: one call that explores the reachability graph and
//! computes every property, shared by the CLI (`robocell petri analyze --json`) and
//! Python (`Net.analyze()`).
//!
//! Every phase runs within one time budget ([`Deadline`], `max_seconds`), in this
//! order: the invariant bases (polynomial, so first), the exploration (with three
//! quarters of the time left), the properties (witness paths, components), the siphons
//! of the witnesses, the minimal semiflows (only on request — their number can be
//! exponential), structural bounds and Karp–Miller coverability. A phase that the budget
//! or its own limit stops is named in `incomplete` ("phase: why") and its answers are
//! `null` or marked `{"incomplete": why}`; `phases` gives the seconds of each phase.

use std::time::Instant;

use serde_json::{json, Map, Value};

use crate::deadline::Deadline;
use crate::error::Result;
use crate::invariants::{
    place_transition_incidence, rational_basis_within, semiflows_within, structural_bounds,
    SemiflowLimits, Semiflows,
};
use crate::karp_miller::coverability_within;
use crate::net::Net;
use crate::properties::{properties_within, Properties};
use crate::reachability::{explore, Limits, Progress, ReachabilityGraph, StopReason};

/// Deadlock witnesses kept in a report.
pub const MAX_WITNESSES: usize = 20;

/// Farkas rows tried for structural bounds of an incomplete graph when the minimal
/// semiflows were not asked for (a small, bounded attempt).
pub const BOUNDS_SEMIFLOW_ROWS: usize = 10_000;

/// Largest incidence matrix (places × transitions) the invariant phases build densely
/// (`i128` elimination: 64 MB at this size).
pub const MAX_MATRIX_ENTRIES: usize = 4_000_000;

/// Seconds at most for that attempt (less when the analysis' budget ends sooner).
pub const BOUNDS_SEMIFLOW_SECONDS: f64 = 1.0;

/// What to analyse and within which bounds.
#[derive(Debug, Clone, Copy)]
pub struct AnalysisOptions {
    /// Exploration bounds; `max_seconds` bounds the whole analysis, every phase.
    pub limits: Limits,
    /// Enumerate the minimal P- and T-semiflows (Farkas) besides the bases.
    pub semiflows: bool,
    /// Row limit of the Farkas table (per kind).
    pub max_semiflow_rows: usize,
    /// Deadlock witnesses with their shortest firing sequences.
    pub max_witnesses: usize,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        AnalysisOptions {
            limits: Limits::default(),
            semiflows: false,
            max_semiflow_rows: 10_000,
            max_witnesses: MAX_WITNESSES,
        }
    }
}

/// Seconds per phase and the phases that did not finish.
#[derive(Default)]
struct Phases {
    seconds: Map<String, Value>,
    incomplete: Vec<String>,
}

impl Phases {
    fn time<T>(&mut self, name: &str, f: impl FnOnce() -> T) -> T {
        let t = Instant::now();
        let out = f();
        self.seconds
            .insert(name.to_string(), json!(t.elapsed().as_secs_f64()));
        out
    }
}

fn invariants_json(vs: &[Vec<i64>], ids: &[String]) -> Value {
    let rows = vs
        .iter()
        .map(|v| {
            let support: Map<String, Value> = v
                .iter()
                .enumerate()
                .filter(|(_, &c)| c != 0)
                .map(|(i, &c)| (ids[i].clone(), json!(c)))
                .collect();
            Value::Object(support)
        })
        .collect();
    Value::Array(rows)
}

/// A basis as JSON (or `{"incomplete": …}` / `{"error": …}`), noting an unfinished phase.
fn basis_json(
    r: Result<Option<Vec<Vec<i64>>>>,
    ids: &[String],
    phase: &str,
    deadline: &Deadline,
    ph: &mut Phases,
) -> (Value, Vec<Vec<i64>>) {
    match r {
        Ok(Some(v)) => (invariants_json(&v, ids), v),
        Ok(None) => {
            ph.incomplete
                .push(format!("{phase}: {}", deadline.reason()));
            (json!({"incomplete": deadline.reason()}), Vec::new())
        }
        Err(e) => {
            ph.incomplete.push(format!("{phase}: {e}"));
            (json!({"error": e.to_string()}), Vec::new())
        }
    }
}

/// Minimal semiflows as JSON: `null` when not requested.
fn semiflows_json(
    a: &[Vec<i64>],
    opts: &AnalysisOptions,
    deadline: &Deadline,
    ids: &[String],
    phase: &str,
    ph: &mut Phases,
) -> (Value, Option<Vec<Vec<i64>>>) {
    if !opts.semiflows {
        return (Value::Null, None);
    }
    let limits = SemiflowLimits {
        max_rows: opts.max_semiflow_rows,
        deadline: *deadline,
    };
    match semiflows_within(a, &limits) {
        Ok(Semiflows::Complete(v)) => (invariants_json(&v, ids), Some(v)),
        Ok(Semiflows::Incomplete(why)) => {
            ph.incomplete.push(format!("{phase}: {why}"));
            (json!({"incomplete": why}), None)
        }
        Err(e) => {
            ph.incomplete.push(format!("{phase}: {e}"));
            (json!({"error": e.to_string()}), None)
        }
    }
}

/// Bounds when the graph is incomplete: structural upper bounds ⌊y·μ0 / y(p)⌋ when
/// every place is covered by a non-negative invariant (a semiflow, a basis vector that
/// is one, or a semiflow of a small Farkas run: ≤ 10 000 rows, ≤ 1 s), else Karp–Miller on nets
/// without inhibitors (null: unbounded).
struct Bounds {
    values: Vec<Value>,
    bounded: Value,
    kind: &'static str,
    pumping: Vec<Value>,
}

fn bounds_of(
    net: &Net,
    g: &ReachabilityGraph,
    props: &Properties,
    covering: &[Vec<i64>],
    opts: &AnalysisOptions,
    deadline: &Deadline,
    ph: &mut Phases,
) -> Bounds {
    let mut b = Bounds {
        values: props.bounds.iter().map(|&v| json!(v)).collect(),
        bounded: json!(g.complete),
        kind: if g.complete {
            "exact"
        } else {
            "lower (incomplete graph)"
        },
        pumping: Vec::new(),
    };
    if g.complete {
        return b;
    }
    let mut structural = structural_bounds(net, covering);
    let covered = |s: &[Option<u64>]| !s.is_empty() && s.iter().all(|v| v.is_some());
    let small = net.places.len().saturating_mul(net.transitions.len()) <= MAX_MATRIX_ENTRIES;
    if !covered(&structural) && !opts.semiflows && small {
        // The basis vectors need not be non-negative: look for covering semiflows with
        // a small Farkas table (BOUNDS_SEMIFLOW_ROWS), within the deadline.
        let limits = SemiflowLimits {
            max_rows: BOUNDS_SEMIFLOW_ROWS,
            deadline: deadline.within(BOUNDS_SEMIFLOW_SECONDS),
        };
        let pt = place_transition_incidence(net);
        if let Ok(Semiflows::Complete(v)) =
            ph.time("bound_semiflows", || semiflows_within(&pt, &limits))
        {
            structural = structural_bounds(net, &v);
        }
    }
    if covered(&structural) {
        b.bounded = json!(true);
        b.values = structural.iter().map(|v| json!(v)).collect();
        b.kind = "upper (P-invariants)";
        return b;
    }
    b.bounded = Value::Null;
    if net.transitions.iter().any(|t| !t.inhibitors.is_empty()) {
        return b;
    }
    let max_nodes = opts.limits.max_states.min(20_000);
    match ph.time("coverability", || {
        coverability_within(net, max_nodes, deadline)
    }) {
        Ok(cov) if cov.complete => {
            b.bounded = json!(cov.bounded());
            b.values = cov.bounds.iter().map(|v| json!(v)).collect();
            b.kind = "exact (coverability)";
            for w in &cov.pumping {
                b.pumping.push(json!({
                    "place": net.places[w.place].id,
                    "prefix": net.names(&w.prefix),
                    "pump": net.names(&w.pump),
                }));
            }
        }
        Ok(_) if deadline.expired() => ph
            .incomplete
            .push(format!("coverability: {}", deadline.reason())),
        Ok(_) => ph
            .incomplete
            .push(format!("coverability: more than {max_nodes} nodes")),
        Err(e) => ph.incomplete.push(format!("coverability: {e}")),
    }
    b
}

fn safe_of(g: &ReachabilityGraph, props: &Properties, b: &Bounds) -> Value {
    let all_safe = b.values.iter().all(|v| v.as_u64().is_some_and(|v| v <= 1));
    let lower_above_one = props.bounds.iter().any(|&v| v > 1);
    if g.complete || b.kind.starts_with("exact") {
        json!(all_safe)
    } else if b.bounded == json!(false) || lower_above_one {
        json!(false)
    } else if all_safe {
        json!(true) // upper bounds ≤ 1
    } else {
        Value::Null
    }
}

/// The deadlock witnesses with the siphon each leaves empty (within the deadline).
fn witnesses_json(
    net: &Net,
    props: &Properties,
    deadline: &Deadline,
    ph: &mut Phases,
) -> Vec<Value> {
    let pids: Vec<&str> = net.places.iter().map(|p| p.id.as_str()).collect();
    let mut stopped = false;
    let out = props
        .deadlocks
        .iter()
        .map(|d| {
            stopped |= deadline.expired();
            let siphon: Vec<&str> = if stopped {
                Vec::new()
            } else {
                crate::siphons::empty_siphon(net, &d.marking)
                    .iter()
                    .map(|&p| pids[p])
                    .collect()
            };
            json!({"marking": d.marking, "sequence": net.names(&d.path), "empty_siphon": siphon})
        })
        .collect();
    if stopped {
        ph.incomplete
            .push(format!("siphons of the deadlocks: {}", deadline.reason()));
    }
    out
}

fn exploration_note(g: &ReachabilityGraph) -> Option<String> {
    g.stopped_by.as_ref().map(|s| {
        format!(
            "reachability: stopped by {s} after {} states ({} expanded)",
            g.num_states(),
            g.expanded_mask().iter().filter(|&&e| e).count()
        )
    })
}

/// Analyse a net: reachability graph, properties, invariant bases, the minimal
/// semiflows when asked and, when the graph is incomplete, bounds from invariants or
/// Karp–Miller coverability — every phase within `opts.limits.max_seconds`.
pub fn analyze_with(
    net: &Net,
    opts: &AnalysisOptions,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<(ReachabilityGraph, Value)> {
    let deadline = Deadline::after(opts.limits.max_seconds);
    let mut ph = Phases::default();
    let pids: Vec<String> = net.places.iter().map(|p| p.id.clone()).collect();
    let tids: Vec<String> = net.transitions.iter().map(|t| t.id.clone()).collect();
    // The cheap structural phases first, then the exploration with three quarters of
    // what is left (the rest is for the phases that read the graph).
    let entries = pids.len().saturating_mul(tids.len());
    let dense = entries <= MAX_MATRIX_ENTRIES;
    if !dense {
        ph.incomplete.push(format!(
            "invariants: the incidence matrix has {entries} entries, more than \
             {MAX_MATRIX_ENTRIES} (dense integer elimination); none computed"
        ));
    }
    let (pt, tp) = if dense {
        (place_transition_incidence(net), net.incidence_matrix())
    } else {
        (Vec::new(), Vec::new())
    };
    let r = ph.time("p_invariant_basis", || {
        rational_basis_within(&pt, &deadline)
    });
    let (pbasis, pbasis_v) = basis_json(r, &pids, "P-invariant basis", &deadline, &mut ph);
    let r = ph.time("t_invariant_basis", || {
        rational_basis_within(&tp, &deadline)
    });
    let (tbasis, _) = basis_json(r, &tids, "T-invariant basis", &deadline, &mut ph);
    let limits = Limits {
        max_seconds: deadline.remaining().map(|s| (0.75 * s).max(1e-3)),
        ..opts.limits
    };
    let mut g = ph.time("reachability", || explore(net, &limits, progress))?;
    if let (Some(StopReason::MaxSeconds(_)), Some(total)) = (&g.stopped_by, deadline.limit()) {
        g.stopped_by = Some(StopReason::MaxSeconds(total)); // the user's bound, not the share
    }
    ph.incomplete.extend(exploration_note(&g));
    let props = ph.time("properties", || {
        properties_within(net, &g, opts.max_witnesses, &deadline)
    });
    if let Some(s) = &props.stopped {
        ph.incomplete.push(format!("properties: {s}"));
    }
    let t = Instant::now();
    let witnesses = witnesses_json(net, &props, &deadline, &mut ph);
    ph.seconds
        .insert("siphons".into(), json!(t.elapsed().as_secs_f64()));
    let t = Instant::now();
    let (pinv, pinv_v) = semiflows_json(&pt, opts, &deadline, &pids, "P-semiflows", &mut ph);
    let (tinv, _) = semiflows_json(&tp, opts, &deadline, &tids, "T-semiflows", &mut ph);
    let (pinv, tinv, pbasis, tbasis) = if dense {
        (pinv, tinv, pbasis, tbasis)
    } else {
        (Value::Null, Value::Null, Value::Null, Value::Null)
    };
    if opts.semiflows {
        ph.seconds
            .insert("semiflows".into(), json!(t.elapsed().as_secs_f64()));
    }
    let covering = pinv_v.unwrap_or(pbasis_v);
    let b = bounds_of(net, &g, &props, &covering, opts, &deadline, &mut ph);
    let report = json!({
        "net": net.name,
        "places": pids,
        "transitions": tids,
        "initial_marking": net.initial_marking(),
        "states": g.num_states(),
        "edges": g.num_edges(),
        "complete": g.complete,
        "stopped_by": g.stopped_by.as_ref().map(|s| s.to_string()),
        "seconds": g.seconds,
        "bytes": g.bytes(),
        "bounded": b.bounded,
        "bounds": Value::Object(pids.iter().cloned().zip(b.values.iter().cloned()).collect()),
        "bounds_kind": b.kind,
        "safe": safe_of(&g, &props, &b),
        "unbounded_witnesses": b.pumping,
        "deadlocks": {"count": props.deadlock_count, "witnesses": witnesses},
        "dead_transitions": net.names(&props.dead_transitions),
        "quasi_live": props.quasi_live,
        "live": props.live,
        "live_transitions": props.live_transitions.as_ref().map(|v| {
            tids.iter().zip(v).filter(|(_, &l)| l).map(|(t, _)| t.clone()).collect::<Vec<_>>()
        }),
        "reversible": props.reversible,
        "home_marking": props.home_marking,
        "home_markings_exist": props.home_markings_exist,
        "strongly_connected_components": props.sccs,
        "terminal_components": props.terminal_sccs,
        "p_invariant_basis": pbasis,
        "t_invariant_basis": tbasis,
        "p_invariants": pinv,
        "t_invariants": tinv,
        "semiflows": {"requested": opts.semiflows, "max_rows": opts.max_semiflow_rows},
        "marked_graph": net.is_marked_graph(),
        "max_seconds": opts.limits.max_seconds,
        "phases": Value::Object(ph.seconds),
        "incomplete": ph.incomplete,
    });
    Ok((g, report))
}

/// [`analyze_with`] with the default options and the exploration bounds `limits`
/// (no minimal semiflows).
pub fn analyze(
    net: &Net,
    limits: &Limits,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<(ReachabilityGraph, Value)> {
    let opts = AnalysisOptions {
        limits: *limits,
        ..AnalysisOptions::default()
    };
    analyze_with(net, &opts, progress)
}
