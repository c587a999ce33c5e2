//! General cycle-time evaluation of any cyclic operation sequence as a system of
//! difference constraints (max-plus event graph; Crama & van de Klundert 1997,
//! Dawande et al. 2007 §3.2, Brauner 2008 for k-unit cycles).
//!
//! Let t_j be the start of operation j in cycle 0; in a periodic schedule of period T
//! operation j of cycle r starts at t_j + r·T. Every timing rule is an edge u → v with
//! weight w and token (cycle shift) h meaning t_v + h·T ≥ t_u + w:
//!
//! * robot sequence: t_{j+1} ≥ t_j + d_j + τ(j, j+1) (+ θ for a gripper switch at one
//!   station), h = 1 on the edge from the last operation back to the first;
//! * processing: the unload u of machine i after its load l waits for the part,
//!   t_u + h·T ≥ t_l + place_i + p_i (h = 1 when u comes after l only in the next cycle);
//! * no-wait machine i: also t_l ≥ t_u − place_i − p_i + h·T (the reverse edge, token −h).
//!
//! A periodic schedule with period T exists iff the graph with weights w − h·T has no
//! positive cycle, so the cycle time is the least such T: the maximum cycle ratio
//! w(C)/h(C) over cycles with h(C) > 0, provided no cycle with h(C) ≤ 0 is positive.
//! It is found by Dinkelbach-style parametric iteration: T starts at the robot's own
//! cycle time (a valid lower bound); Bellman–Ford (longest paths) at T either proves
//! feasibility or returns a positive cycle C; h(C) > 0 raises T to w(C)/h(C);
//! h(C) = 0 (a positive zero-token cycle) or h(C) < 0 (a no-wait window the period has
//! already outgrown) makes the cycle infeasible for every T ≥ the current lower bound.
//! With free pickup this equals the earliest-start steady state (max-plus eigenvalue).

use crate::instance::Instance;
use crate::operation::{self, Action, Op};

/// Why an edge exists (for explaining critical and infeasible cycles).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EdgeKind {
    /// Robot sequence: operation j → j + 1.
    Robot,
    /// Machine i processes the part between its load and its unload.
    Processing(usize),
    /// Machine i is no-wait: its unload is at most p_i after its load.
    NoWait(usize),
}

/// A difference constraint t_to + tokens·T ≥ t_from + weight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Edge {
    /// Source operation.
    pub from: usize,
    /// Target operation.
    pub to: usize,
    /// Weight, s.
    pub weight: f64,
    /// Cycle shift h.
    pub tokens: i32,
    /// What the edge stands for.
    pub kind: EdgeKind,
}

/// The constraint graph of one cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct EventGraph {
    /// Operations of the cycle.
    pub ops: Vec<Op>,
    /// Duration of each operation (pick or place), s.
    pub duration: Vec<f64>,
    /// Robot time from the end of operation j to the start of j + 1 without waiting
    /// (travel plus gripper switch), s.
    pub transfer: Vec<f64>,
    /// All constraints.
    pub edges: Vec<Edge>,
    /// Parts completed per cycle.
    pub units: usize,
}

/// Outcome of evaluating a cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Period of one cycle (all its k units), s; `f64::INFINITY` if infeasible.
    pub period: f64,
    /// Units k completed per cycle.
    pub units: usize,
    /// `None` if feasible, else why not.
    pub infeasible: Option<String>,
    /// Operations on the cycle that sets the period (empty if infeasible).
    pub critical: Vec<usize>,
    /// Start time of each operation in a periodic schedule, first at 0, s.
    pub start: Vec<f64>,
}

impl Evaluation {
    /// Cycle time per part, period / k, s.
    pub fn cycle_time(&self) -> f64 {
        self.period / self.units.max(1) as f64
    }
    /// Whether the cycle can run.
    pub fn feasible(&self) -> bool {
        self.infeasible.is_none()
    }
    fn infeasible(units: usize, reason: String) -> Evaluation {
        Evaluation {
            period: f64::INFINITY,
            units,
            infeasible: Some(reason),
            critical: Vec::new(),
            start: Vec::new(),
        }
    }
}

/// Robot time between operation `j` (holding `held` parts after it) and `next`.
pub fn transfer_time(inst: &Instance, op: &Op, next: &Op, held: usize) -> f64 {
    let travel = if held > 0 {
        inst.loaded(op.station, next.station)
    } else {
        inst.empty(op.station, next.station)
    };
    // The gripper head turns at a station (θ of Sethi, Sidney & Sriskandarajah 2001);
    // between stations it turns during the move.
    let switch = if op.station == next.station && op.gripper != next.gripper {
        inst.swap()
    } else {
        0.0
    };
    travel + switch
}

/// Duration of an operation: the pick or place time of its station.
pub fn duration(inst: &Instance, op: &Op) -> f64 {
    match op.action {
        Action::Unload => inst.pick(op.station),
        Action::Load => inst.place(op.station),
    }
}

impl EventGraph {
    /// Build the graph of a cycle, or say why the sequence is not a cycle.
    pub fn build(inst: &Instance, ops: &[Op]) -> std::result::Result<EventGraph, String> {
        let tr = operation::trace(inst, ops)?;
        let n = ops.len();
        let duration: Vec<f64> = ops.iter().map(|o| duration(inst, o)).collect();
        let transfer: Vec<f64> = (0..n)
            .map(|j| transfer_time(inst, &ops[j], &ops[(j + 1) % n], tr.held_after[j]))
            .collect();
        let mut edges: Vec<Edge> = (0..n)
            .map(|j| Edge {
                from: j,
                to: (j + 1) % n,
                weight: duration[j] + transfer[j],
                tokens: i32::from(j + 1 == n),
                kind: EdgeKind::Robot,
            })
            .collect();
        for l in 0..n {
            let op = ops[l];
            if op.action != Action::Load || !inst.is_machine(op.station) {
                continue;
            }
            let i = op.station;
            // The next operation at machine i after l (cyclically) is its unload.
            let Some(u) = (1..=n).map(|d| (l + d) % n).find(|&u| ops[u].station == i) else {
                continue;
            };
            let h = i32::from(u <= l);
            let w = inst.place(i) + inst.processing(i);
            edges.push(Edge {
                from: l,
                to: u,
                weight: w,
                tokens: h,
                kind: EdgeKind::Processing(i),
            });
            if inst.no_wait(i) {
                edges.push(Edge {
                    from: u,
                    to: l,
                    weight: -w,
                    tokens: -h,
                    kind: EdgeKind::NoWait(i),
                });
            }
        }
        Ok(EventGraph {
            ops: ops.to_vec(),
            duration,
            transfer,
            edges,
            units: tr.units,
        })
    }

    /// The robot's own cycle time: all operations and transfers, no waiting, s.
    pub fn robot_time(&self) -> f64 {
        self.duration.iter().sum::<f64>() + self.transfer.iter().sum::<f64>()
    }
}

/// Longest-path potentials for period `t`, or a positive cycle (edge indices).
fn bellman_ford(g: &EventGraph, t: f64, tol: f64) -> Result<Vec<f64>, Vec<usize>> {
    let n = g.ops.len();
    let mut d = vec![0.0f64; n];
    let mut parent: Vec<Option<usize>> = vec![None; n];
    for round in 0..=n {
        let mut last = None;
        for (k, e) in g.edges.iter().enumerate() {
            let cand = d[e.from] + e.weight - f64::from(e.tokens) * t;
            if cand > d[e.to] + tol {
                d[e.to] = cand;
                parent[e.to] = Some(k);
                last = Some(e.to);
            }
        }
        match last {
            None => return Ok(d),
            Some(v) if round == n => return Err(cycle_through(g, &parent, v)),
            Some(_) => {}
        }
    }
    Ok(d)
}

/// Walk parent edges from `v` into the cycle of the parent graph and return it.
fn cycle_through(g: &EventGraph, parent: &[Option<usize>], v: usize) -> Vec<usize> {
    let n = g.ops.len();
    let mut x = v;
    for _ in 0..n {
        match parent[x] {
            Some(e) => x = g.edges[e].from,
            None => return Vec::new(),
        }
    }
    let mut cycle = Vec::new();
    let start = x;
    loop {
        let Some(e) = parent[x] else {
            return Vec::new();
        };
        cycle.push(e);
        x = g.edges[e].from;
        if x == start || cycle.len() > n {
            break;
        }
    }
    cycle.reverse();
    cycle
}

fn explain_infeasible(g: &EventGraph, cycle: &[usize], tokens: i32) -> String {
    let machines: Vec<String> = cycle
        .iter()
        .filter_map(|&e| match g.edges[e].kind {
            EdgeKind::NoWait(i) => Some(format!("M{i}")),
            _ => None,
        })
        .collect();
    let names = if machines.is_empty() {
        "the cycle".to_string()
    } else {
        format!("no-wait {}", machines.join(", "))
    };
    let w: f64 = cycle.iter().map(|&e| g.edges[e].weight).sum();
    if tokens == 0 {
        format!(
            "{names}: the robot needs {:.6} s more between loading and unloading than the \
             part may wait (a positive cycle without tokens)",
            w
        )
    } else {
        format!(
            "{names}: the part must leave on completion, but the robot's other work forces \
             a longer period than the no-wait window allows"
        )
    }
}

/// Evaluate a cycle on its event graph (see the module documentation).
pub fn evaluate(inst: &Instance, ops: &[Op]) -> Evaluation {
    match EventGraph::build(inst, ops) {
        Ok(g) => evaluate_graph(inst, &g),
        Err(reason) => Evaluation::infeasible(0, reason),
    }
}

/// Evaluate a built graph.
pub fn evaluate_graph(inst: &Instance, g: &EventGraph) -> Evaluation {
    let scale = inst.time_scale() * (g.ops.len() as f64 + 1.0);
    let tol = 1e-12 * scale;
    let mut t = g.robot_time();
    let mut critical: Vec<usize> = (0..g.ops.len()).collect();
    for _ in 0..(4 * g.edges.len() + 50) {
        match bellman_ford(g, t, tol) {
            Ok(d) => return finish(g, t, d, critical),
            Err(cycle) if cycle.is_empty() => break,
            Err(cycle) => {
                let w: f64 = cycle.iter().map(|&e| g.edges[e].weight).sum();
                let h: i32 = cycle.iter().map(|&e| g.edges[e].tokens).sum();
                if h <= 0 {
                    let reason = explain_infeasible(g, &cycle, h);
                    return Evaluation::infeasible(g.units, reason);
                }
                let next = w / f64::from(h);
                if next <= t + tol {
                    break;
                }
                t = next;
                critical = cycle.iter().map(|&e| g.edges[e].from).collect();
            }
        }
    }
    // Numerically on the boundary: settle with a slightly larger period.
    let t2 = t + 8.0 * tol;
    match bellman_ford(g, t2, tol) {
        Ok(d) => finish(g, t, d, critical),
        Err(_) => Evaluation::infeasible(
            g.units,
            "the period iteration did not settle (numerically degenerate cycle)".into(),
        ),
    }
}

fn finish(g: &EventGraph, t: f64, d: Vec<f64>, mut critical: Vec<usize>) -> Evaluation {
    let t0 = d[0];
    let start = d.iter().map(|x| x - t0).collect();
    critical.sort_unstable();
    critical.dedup();
    Evaluation {
        period: t,
        units: g.units,
        infeasible: None,
        critical,
        start,
    }
}
