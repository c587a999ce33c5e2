//! One steady-state period of a cycle, for Gantt charts: each robot operation's start,
//! end, travel and wait, and each machine's states over [0, T).
//!
//! The times are the potentials of the event graph at its cycle time T (the least
//! solution of the difference constraints, shifted so operation 0 starts at 0): every
//! operation starts as early as the constraints allow, so a robot wait is time the
//! robot must spend at a station before its operation (for the part, or — next to a
//! no-wait machine — to arrive just in time).

use crate::event_graph::{self, Evaluation, EventGraph};
use crate::instance::Instance;
use crate::operation::{Action, Op};

/// A robot operation in the period.
#[derive(Debug, Clone, PartialEq)]
pub struct OpTime {
    /// The operation.
    pub op: Op,
    /// Start, s (in [0, T)).
    pub start: f64,
    /// End = start + pick or place time, s.
    pub end: f64,
    /// Travel (and gripper switch) from the previous operation's end, s.
    pub travel: f64,
    /// Robot waiting before this operation starts, s.
    pub wait: f64,
}

/// What a machine is doing in an interval.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MachineState {
    /// The robot is placing a part into it.
    Loading,
    /// Processing the part.
    Processing,
    /// The finished part waits for the robot (free pickup).
    Blocked,
    /// The robot is taking the part out.
    Unloading,
    /// Empty.
    Idle,
}

impl MachineState {
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            MachineState::Loading => "loading",
            MachineState::Processing => "processing",
            MachineState::Blocked => "blocked",
            MachineState::Unloading => "unloading",
            MachineState::Idle => "idle",
        }
    }
}

/// Intervals [start, end) of one state, inside [0, T).
#[derive(Debug, Clone, PartialEq)]
pub struct Interval {
    /// Start, s.
    pub start: f64,
    /// End, s.
    pub end: f64,
    /// State.
    pub state: MachineState,
}

/// A machine's period.
#[derive(Debug, Clone, PartialEq)]
pub struct MachineTimeline {
    /// Station index (1 … m).
    pub station: usize,
    /// Intervals covering [0, T) in time order.
    pub intervals: Vec<Interval>,
    /// Fraction of the period spent processing.
    pub utilization: f64,
}

/// One period of a cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct Schedule {
    /// Period T, s.
    pub period: f64,
    /// Units per period.
    pub units: usize,
    /// Robot operations in order.
    pub ops: Vec<OpTime>,
    /// Total robot waiting per period, s.
    pub robot_wait: f64,
    /// Machines 1 … m.
    pub machines: Vec<MachineTimeline>,
}

/// Add [a, b) (taken modulo `t`, b − a ≤ t) to `out`, split at the period's end.
fn push_wrapped(out: &mut Vec<Interval>, a: f64, b: f64, t: f64, state: MachineState) {
    if b - a <= 0.0 || t <= 0.0 {
        return;
    }
    let a0 = a.rem_euclid(t);
    let b0 = a0 + (b - a);
    if b0 <= t + 1e-12 * t {
        out.push(Interval {
            start: a0,
            end: b0.min(t),
            state,
        });
    } else {
        out.push(Interval {
            start: a0,
            end: t,
            state,
        });
        out.push(Interval {
            start: 0.0,
            end: b0 - t,
            state,
        });
    }
}

/// Fill the gaps of sorted busy intervals with idle ones.
fn with_idle(mut busy: Vec<Interval>, t: f64) -> Vec<Interval> {
    busy.sort_by(|x, y| x.start.total_cmp(&y.start));
    let mut out = Vec::with_capacity(2 * busy.len() + 1);
    let mut at = 0.0;
    for iv in busy {
        if iv.start > at + 1e-12 * t {
            out.push(Interval {
                start: at,
                end: iv.start,
                state: MachineState::Idle,
            });
        }
        at = at.max(iv.end);
        out.push(iv);
    }
    if at < t - 1e-12 * t {
        out.push(Interval {
            start: at,
            end: t,
            state: MachineState::Idle,
        });
    }
    out
}

fn machine(inst: &Instance, g: &EventGraph, start: &[f64], t: f64, i: usize) -> MachineTimeline {
    let n = g.ops.len();
    let mut busy = Vec::new();
    let mut processing = 0.0;
    for l in 0..n {
        let op = g.ops[l];
        if op.station != i || op.action != Action::Load {
            continue;
        }
        let Some(u) = (1..=n)
            .map(|d| (l + d) % n)
            .find(|&u| g.ops[u].station == i)
        else {
            continue;
        };
        let tl = start[l];
        let tu = if u <= l { start[u] + t } else { start[u] };
        let loaded = tl + inst.place(i);
        let done = loaded + inst.processing(i);
        processing += inst.processing(i);
        push_wrapped(&mut busy, tl, loaded, t, MachineState::Loading);
        push_wrapped(&mut busy, loaded, done, t, MachineState::Processing);
        push_wrapped(&mut busy, done, tu, t, MachineState::Blocked);
        push_wrapped(&mut busy, tu, tu + inst.pick(i), t, MachineState::Unloading);
    }
    MachineTimeline {
        station: i,
        intervals: with_idle(busy, t),
        utilization: if t > 0.0 { processing / t } else { 0.0 },
    }
}

/// The period of a feasible evaluated cycle (`None` if it is infeasible).
pub fn schedule(inst: &Instance, ops: &[Op]) -> Option<Schedule> {
    let g = EventGraph::build(inst, ops).ok()?;
    let ev = event_graph::evaluate_graph(inst, &g);
    from_evaluation(inst, &g, &ev)
}

/// The period from a graph and its evaluation.
pub fn from_evaluation(inst: &Instance, g: &EventGraph, ev: &Evaluation) -> Option<Schedule> {
    if !ev.feasible() {
        return None;
    }
    let t = ev.period;
    let n = g.ops.len();
    let mut ops = Vec::with_capacity(n);
    let mut robot_wait = 0.0;
    for j in 0..n {
        let p = (j + n - 1) % n;
        let prev_end = if j == 0 {
            ev.start[p] + g.duration[p] - t
        } else {
            ev.start[p] + g.duration[p]
        };
        let wait = (ev.start[j] - prev_end - g.transfer[p]).max(0.0);
        robot_wait += wait;
        ops.push(OpTime {
            op: g.ops[j],
            start: ev.start[j],
            end: ev.start[j] + g.duration[j],
            travel: g.transfer[p],
            wait,
        });
    }
    let machines = (1..=inst.m())
        .map(|i| machine(inst, g, &ev.start, t, i))
        .collect();
    Some(Schedule {
        period: t,
        units: g.units,
        ops,
        robot_wait,
        machines,
    })
}
