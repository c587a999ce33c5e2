//! Depth-first search over robot-operation cycles: two grippers (Sethi, Sidney &
//! Sriskandarajah 2001; Drobouchevitch, Sethi & Sriskandarajah 2006), storage positions,
//! and k-unit cycles (Brauner 2008) — one state space for all three.
//!
//! A cycle is built operation by operation from "unload the input with gripper 0"
//! (every cycle can be rotated and its grippers renamed so that it starts so). The state
//! is what each gripper and storage position holds (the stage of its part), each
//! machine's occupancy (unknown until first touched: a machine first unloaded started
//! full) and how often each operation has been done; every unload at stations 0 … m and
//! every load at 1 … m + 1 happens exactly k times per cycle, storage is optional. The
//! contents of the second gripper and of the storage positions before the first
//! operation are enumerated (a part of any stage or nothing), and a complete sequence
//! is a cycle when it ends in that state. Complete cycles are evaluated exactly on
//! their event graph ([`crate::event_graph`]); a node is pruned when the robot's own
//! time so far plus the remaining picks and places (per part) reaches the ranking's
//! threshold, or when the cell's lower bound does.

use crate::event_graph::{self, transfer_time};
use crate::instance::Instance;
use crate::limits::Budget;
use crate::lower_bound;
use crate::operation::{Action, Op};
use crate::ranking::Ranking;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Occ {
    Unknown,
    Full,
    Empty,
}

struct Dfs<'a> {
    inst: &'a Instance,
    k: usize,
    ops: Vec<Op>,
    unloads: Vec<usize>,
    loads: Vec<usize>,
    store_in: Vec<usize>,
    store_out: Vec<usize>,
    occ: Vec<Occ>,
    hold: Vec<Option<usize>>,
    store: Vec<Option<usize>>,
    hold0: Vec<Option<usize>>,
    store0: Vec<Option<usize>>,
    remaining: f64,
    static_bound: f64,
    tol: f64,
}

impl<'a> Dfs<'a> {
    fn storage_index(&self, s: usize) -> usize {
        s - (self.inst.m() + 2)
    }

    fn held(&self) -> usize {
        self.hold.iter().filter(|h| h.is_some()).count()
    }

    fn required_done(&self) -> bool {
        let m = self.inst.m();
        (0..=m).all(|j| self.unloads[j] == self.k) && (1..=m + 1).all(|j| self.loads[j] == self.k)
    }

    /// Candidate next operations from the current state.
    fn moves(&self, out: &mut Vec<Op>) {
        out.clear();
        let inst = self.inst;
        let m = inst.m();
        let last = self.ops.last().copied();
        for g in 0..inst.grippers() {
            match self.hold[g] {
                None => {
                    for j in 0..=m {
                        let full = j == 0 || self.occ[j] != Occ::Empty;
                        if self.unloads[j] < self.k && full {
                            out.push(Op::unload(j, g));
                        }
                    }
                    for s in m + 2..inst.n() {
                        let x = self.storage_index(s);
                        let back = last == Some(Op::load(s, g));
                        if self.store[x].is_some() && self.store_out[x] < self.k && !back {
                            out.push(Op::unload(s, g));
                        }
                    }
                }
                Some(stage) => {
                    let j = stage + 1;
                    let free = j == m + 1 || self.occ[j] != Occ::Full;
                    if self.loads[j] < self.k && free {
                        out.push(Op::load(j, g));
                    }
                    for s in m + 2..inst.n() {
                        let x = self.storage_index(s);
                        let back = last == Some(Op::unload(s, g));
                        if self.store[x].is_none() && self.store_in[x] < self.k && !back {
                            out.push(Op::load(s, g));
                        }
                    }
                }
            }
        }
    }

    /// Apply `op`; returns what to restore.
    fn apply(&mut self, op: Op) -> (Occ, Option<usize>, Option<usize>) {
        let inst = self.inst;
        let (s, g) = (op.station, op.gripper);
        let occ_before = if inst.is_machine(s) {
            self.occ[s]
        } else {
            Occ::Unknown
        };
        let hold_before = self.hold[g];
        let store_before = if inst.is_storage(s) {
            self.store[self.storage_index(s)]
        } else {
            None
        };
        if !inst.is_storage(s) {
            self.remaining -= event_graph::duration(inst, &op);
        }
        match op.action {
            Action::Unload => {
                if inst.is_storage(s) {
                    let x = self.storage_index(s);
                    self.hold[g] = self.store[x].take();
                    self.store_out[x] += 1;
                } else {
                    self.hold[g] = Some(s);
                    self.unloads[s] += 1;
                    if inst.is_machine(s) {
                        self.occ[s] = Occ::Empty;
                    }
                }
            }
            Action::Load => {
                if inst.is_storage(s) {
                    let x = self.storage_index(s);
                    self.store[x] = self.hold[g].take();
                    self.store_in[x] += 1;
                } else {
                    self.hold[g] = None;
                    self.loads[s] += 1;
                    if inst.is_machine(s) {
                        self.occ[s] = Occ::Full;
                    }
                }
            }
        }
        self.ops.push(op);
        (occ_before, hold_before, store_before)
    }

    fn undo(&mut self, op: Op, saved: (Occ, Option<usize>, Option<usize>)) {
        let inst = self.inst;
        let (s, g) = (op.station, op.gripper);
        self.ops.pop();
        if !inst.is_storage(s) {
            self.remaining += event_graph::duration(inst, &op);
        }
        self.hold[g] = saved.1;
        if inst.is_machine(s) {
            self.occ[s] = saved.0;
        }
        if inst.is_storage(s) {
            let x = self.storage_index(s);
            self.store[x] = saved.2;
            match op.action {
                Action::Unload => self.store_out[x] -= 1,
                Action::Load => self.store_in[x] -= 1,
            }
        } else {
            match op.action {
                Action::Unload => self.unloads[s] -= 1,
                Action::Load => self.loads[s] -= 1,
            }
        }
    }

    fn leaf(&self, ranking: &mut Ranking) {
        if self.hold != self.hold0 || self.store != self.store0 {
            return;
        }
        let ops = canonical(self.inst, &self.ops);
        let half = ops.len() / 2;
        if self.k == 2 && ops.len().is_multiple_of(2) && ops[..half] == ops[half..] {
            return; // a 1-unit cycle done twice, not a 2-unit cycle
        }
        let ev = event_graph::evaluate(self.inst, &ops);
        if ev.feasible() {
            ranking.offer(ev.cycle_time(), ev.units, ops);
        }
    }

    fn dfs(
        &mut self,
        robot: f64,
        ranking: &mut Ranking,
        budget: &mut Budget,
        buf: &mut Vec<Vec<Op>>,
    ) {
        if self.required_done() {
            self.leaf(ranking);
        }
        let depth = self.ops.len();
        while buf.len() <= depth {
            buf.push(Vec::new());
        }
        let mut kids = std::mem::take(&mut buf[depth]);
        self.moves(&mut kids);
        let prev = self.ops[depth - 1];
        let held = self.held();
        let k = self.k as f64;
        for &op in &kids {
            if !budget.tick() {
                break;
            }
            let t = robot
                + event_graph::duration(self.inst, &prev)
                + transfer_time(self.inst, &prev, &op, held);
            let bound = self.static_bound.max((t + self.remaining) / k);
            if bound >= ranking.threshold() - self.tol {
                continue;
            }
            let saved = self.apply(op);
            self.dfs(t, ranking, budget, buf);
            self.undo(op, saved);
        }
        buf[depth] = kids;
    }
}

/// The rotation of a cycle that starts at an unload of the input, grippers renamed so it
/// uses gripper 0, smallest in lexicographic order (so equal cycles compare equal).
pub fn canonical(inst: &Instance, ops: &[Op]) -> Vec<Op> {
    let n = ops.len();
    let mut best: Option<Vec<Op>> = None;
    for r in 0..n {
        let first = ops[r];
        if first.action != Action::Unload || first.station != 0 {
            continue;
        }
        let flip = first.gripper != 0 && inst.grippers() == 2;
        let cand: Vec<Op> = (0..n)
            .map(|d| {
                let mut o = ops[(r + d) % n];
                if flip {
                    o.gripper = 1 - o.gripper;
                }
                o
            })
            .collect();
        if best.as_ref().is_none_or(|b| cand < *b) {
            best = Some(cand);
        }
    }
    best.unwrap_or_else(|| ops.to_vec())
}

/// Every initial content of the second gripper and the storage positions.
/// Contents of some places that hold one part: nothing or a part's stage.
type Contents = Vec<Option<usize>>;

fn initial_contents(inst: &Instance) -> Vec<(Contents, Contents)> {
    let m = inst.m();
    let choices: Vec<Option<usize>> = std::iter::once(None).chain((0..=m).map(Some)).collect();
    let places = inst.grippers() - 1 + inst.storage();
    let mut all = vec![Vec::new()];
    for _ in 0..places {
        all = all
            .into_iter()
            .flat_map(|v: Vec<Option<usize>>| {
                choices.iter().map(move |c| {
                    let mut w = v.clone();
                    w.push(*c);
                    w
                })
            })
            .collect();
    }
    all.into_iter()
        .map(|v| {
            let g = inst.grippers() - 1;
            let mut hold = vec![None];
            hold.extend_from_slice(&v[..g]);
            (hold, v[g..].to_vec())
        })
        .collect()
}

/// Search every cycle of `units` parts the cell's grippers and storage allow, offering
/// each to `ranking`. Returns whether the search completed within `budget`.
pub fn search(inst: &Instance, units: usize, ranking: &mut Ranking, budget: &mut Budget) -> bool {
    let m = inst.m();
    let k = units.max(1);
    let picks: f64 = (0..=m).map(|s| inst.pick(s)).sum::<f64>();
    let places: f64 = (1..=m + 1).map(|s| inst.place(s)).sum::<f64>();
    let mut buf = Vec::new();
    for (hold0, store0) in initial_contents(inst) {
        let mut dfs = Dfs {
            inst,
            k,
            ops: Vec::new(),
            unloads: vec![0; m + 2],
            loads: vec![0; m + 2],
            store_in: vec![0; inst.storage()],
            store_out: vec![0; inst.storage()],
            occ: vec![Occ::Unknown; m + 2],
            hold: hold0.clone(),
            store: store0.clone(),
            hold0,
            store0,
            remaining: k as f64 * (picks + places),
            static_bound: lower_bound::cell(inst, k),
            tol: 1e-12 * inst.time_scale() * (2.0 * (m as f64 + 2.0) * k as f64),
        };
        if !budget.tick() {
            break;
        }
        dfs.apply(Op::unload(0, 0));
        dfs.dfs(0.0, ranking, budget, &mut buf);
    }
    budget.stopped().is_none()
}
