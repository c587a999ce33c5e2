//! Robot operations and the cycles they form.
//!
//! A cycle is a cyclic sequence of robot operations `(action, station, gripper)`:
//! *unload* takes the part at a station into an empty gripper, *load* puts a gripper's
//! part down. With one gripper every activity A_i of Sethi et al. (1992) is the pair
//! (unload i, load i + 1); with two grippers or storage positions the loads and unloads
//! interleave (Sethi, Sidney & Sriskandarajah 2001; Drobouchevitch, Sethi &
//! Sriskandarajah 2006), so the operations are the general description.
//!
//! [`trace`] decides whether a sequence is a cycle at all: it infers the state before
//! the first operation (what each machine, gripper and storage position holds), plays
//! the sequence, and requires the state after it to be that state again.

use crate::error::{Result, ScheduleError};
use crate::instance::Instance;

/// What the robot does at a station.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Action {
    /// Take the station's part into an empty gripper (pick).
    Unload,
    /// Put the gripper's part down at the station (place).
    Load,
}

impl Action {
    /// `"unload"` or `"load"`.
    pub fn name(self) -> &'static str {
        match self {
            Action::Unload => "unload",
            Action::Load => "load",
        }
    }
}

/// One robot operation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Op {
    /// Unload or load.
    pub action: Action,
    /// Station index (0 input, 1 … m machines, m + 1 output, ≥ m + 2 storage).
    pub station: usize,
    /// Gripper index (0 or 1).
    pub gripper: usize,
}

impl Op {
    /// Unload `station` with `gripper`.
    pub fn unload(station: usize, gripper: usize) -> Op {
        Op {
            action: Action::Unload,
            station,
            gripper,
        }
    }
    /// Load `station` with `gripper`.
    pub fn load(station: usize, gripper: usize) -> Op {
        Op {
            action: Action::Load,
            station,
            gripper,
        }
    }
}

/// The one-gripper operations of an activity order: A_i = (unload i, load i + 1).
pub fn ops_from_order(order: &[usize]) -> Vec<Op> {
    order
        .iter()
        .flat_map(|&i| [Op::unload(i, 0), Op::load(i + 1, 0)])
        .collect()
}

/// Check an activity order: each of A_0 … A_m exactly `k` times (k = len / (m + 1)).
pub fn check_order(order: &[usize], m: usize) -> Result<usize> {
    let n = m + 1;
    if order.is_empty() || !order.len().is_multiple_of(n) {
        return Err(ScheduleError::input(
            "order",
            format!(
                "has {} activities; a k-unit cycle has k·(m + 1) = k·{n}",
                order.len()
            ),
        ));
    }
    let k = order.len() / n;
    let mut count = vec![0usize; n];
    for &a in order {
        if a > m {
            return Err(ScheduleError::input(
                "order",
                format!("activity {a} does not exist; activities are 0 … m = {m}"),
            ));
        }
        count[a] += 1;
    }
    if let Some(a) = count.iter().position(|&c| c != k) {
        return Err(ScheduleError::input(
            "order",
            format!("activity {a} appears {} times; expected {k}", count[a]),
        ));
    }
    Ok(k)
}

/// Check operation indices against the cell (out-of-range is malformed input).
pub fn check_ops(inst: &Instance, ops: &[Op]) -> Result<()> {
    if ops.is_empty() {
        return Err(ScheduleError::input("operations", "is empty"));
    }
    for (k, op) in ops.iter().enumerate() {
        if op.station >= inst.n() {
            return Err(ScheduleError::input(
                "operations",
                format!(
                    "[{k}]: station {} does not exist; stations are 0 … {}",
                    op.station,
                    inst.n() - 1
                ),
            ));
        }
        if op.gripper >= inst.grippers() {
            return Err(ScheduleError::input(
                "operations",
                format!(
                    "[{k}]: gripper {} does not exist; the robot has {} gripper(s)",
                    op.gripper,
                    inst.grippers()
                ),
            ));
        }
    }
    Ok(())
}

/// The picks of a cycle as activities: each unload at the input or a machine starts
/// A_station (unloads from storage continue an activity and are not listed).
pub fn order_of(inst: &Instance, ops: &[Op]) -> Vec<usize> {
    ops.iter()
        .filter(|o| o.action == Action::Unload && o.station <= inst.m())
        .map(|o| o.station)
        .collect()
}

/// Content of a place that can hold one part: empty, a part of a known stage (the
/// number of machines it has been through), or a part whose stage is not yet known.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Slot {
    Empty,
    Part(usize),
    Unknown,
}

/// A cycle that plays: the number of parts it completes and, per operation, how many
/// parts the robot holds after it.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// Units k: parts put into the output per cycle.
    pub units: usize,
    /// Parts held by the robot after each operation.
    pub held_after: Vec<usize>,
}

/// Places that can hold a part: stations (index < n) then grippers.
struct State {
    slots: Vec<Slot>,
}

fn describe(inst: &Instance, k: usize, op: &Op) -> String {
    let m = inst.m();
    let st = match op.station {
        0 => "the input".to_string(),
        s if s <= m => format!("M{s}"),
        s if s == m + 1 => "the output".to_string(),
        s => format!("storage {s}"),
    };
    format!(
        "operation {k} ({} {st} with gripper {})",
        op.action.name(),
        op.gripper
    )
}

/// Initial occupancy: a station first unloaded (a gripper first used to load) is full.
fn initial_state(inst: &Instance, ops: &[Op]) -> State {
    let n = inst.n();
    let mut slots = vec![Slot::Empty; n + inst.grippers()];
    let mut seen = vec![false; n + inst.grippers()];
    for op in ops {
        let (s, g) = (op.station, n + op.gripper);
        if !seen[s] {
            seen[s] = true;
            if op.action == Action::Unload {
                slots[s] = Slot::Unknown;
            }
        }
        if !seen[g] {
            seen[g] = true;
            if op.action == Action::Load {
                slots[g] = Slot::Unknown;
            }
        }
    }
    State { slots }
}

/// Stage of the part an unload takes from station `s` holding `content`.
fn unloaded_stage(inst: &Instance, s: usize, content: Slot) -> Slot {
    if inst.is_storage(s) {
        content
    } else {
        Slot::Part(s)
    }
}

/// Play one pass from `state`; `strict` requires every stage to be known.
fn play(
    inst: &Instance,
    ops: &[Op],
    state: &mut State,
    strict: bool,
) -> std::result::Result<Vec<usize>, String> {
    let n = inst.n();
    let (m, out) = (inst.m(), inst.output());
    let mut held = Vec::with_capacity(ops.len());
    for (k, op) in ops.iter().enumerate() {
        let (s, g) = (op.station, n + op.gripper);
        let what = || describe(inst, k, op);
        match op.action {
            Action::Unload => {
                if s == out {
                    return Err(format!("{}: the output is never unloaded", what()));
                }
                if state.slots[g] != Slot::Empty {
                    return Err(format!("{}: the gripper already holds a part", what()));
                }
                let content = if s == 0 {
                    Slot::Part(0)
                } else {
                    state.slots[s]
                };
                if content == Slot::Empty {
                    return Err(format!("{}: the station is empty", what()));
                }
                state.slots[g] = unloaded_stage(inst, s, content);
                if s != 0 {
                    state.slots[s] = Slot::Empty;
                }
            }
            Action::Load => {
                if s == 0 {
                    return Err(format!("{}: the input is never loaded", what()));
                }
                let part = state.slots[g];
                if part == Slot::Empty {
                    return Err(format!("{}: the gripper holds nothing", what()));
                }
                if s != out && state.slots[s] != Slot::Empty {
                    return Err(format!("{}: the station is occupied", what()));
                }
                let needed = if s == out {
                    Some(m)
                } else if s <= m {
                    Some(s - 1)
                } else {
                    None
                };
                match (needed, part) {
                    (Some(need), Slot::Part(st)) if st != need => {
                        return Err(format!(
                        "{}: the part has been through {st} machine(s), the station needs {need}",
                        what()
                    ))
                    }
                    (Some(_), Slot::Unknown) if strict => {
                        return Err(format!("{}: the part never reaches a machine", what()))
                    }
                    _ => {}
                }
                state.slots[g] = Slot::Empty;
                if s != out {
                    state.slots[s] = part;
                }
            }
        }
        held.push(
            state.slots[n..]
                .iter()
                .filter(|&&c| c != Slot::Empty)
                .count(),
        );
    }
    Ok(held)
}

/// Check that `ops` is a cycle and return its trace, or the reason it is not one.
///
/// The state before the first operation is inferred (occupancy from each place's first
/// use; stages by replaying until they settle), then one more pass must end where it
/// started and each machine must be loaded exactly once per part produced.
pub fn trace(inst: &Instance, ops: &[Op]) -> std::result::Result<Trace, String> {
    let mut start = initial_state(inst, ops);
    let passes = inst.grippers() + inst.storage() + 2;
    for _ in 0..passes {
        let mut state = State {
            slots: start.slots.clone(),
        };
        play(inst, ops, &mut state, false)?;
        if state
            .slots
            .iter()
            .zip(&start.slots)
            .any(|(a, b)| (*a == Slot::Empty) != (*b == Slot::Empty))
        {
            return Err("not a cycle: after one pass the cell is not in its starting state".into());
        }
        start = state;
    }
    let mut state = State {
        slots: start.slots.clone(),
    };
    let held_after = play(inst, ops, &mut state, true)?;
    if state.slots != start.slots {
        return Err("not a cycle: after one pass the parts are not where they started".into());
    }
    let units = ops
        .iter()
        .filter(|o| o.action == Action::Load && o.station == inst.output())
        .count();
    if units == 0 {
        return Err("the cycle puts no part into the output".into());
    }
    for i in 1..=inst.m() {
        let loads = ops
            .iter()
            .filter(|o| o.action == Action::Load && o.station == i)
            .count();
        if loads != units {
            return Err(format!(
                "M{i} is loaded {loads} time(s) per cycle, but the cycle completes {units} part(s)"
            ));
        }
    }
    Ok(Trace { units, held_after })
}
