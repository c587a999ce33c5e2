//! The best service order of a cell: every search together, with limits and the
//! textbook's scenes beside the optimum.
//!
//! * One gripper, no storage: branch and bound over the m! 1-unit cycles
//!   ([`crate::branch_bound`]) for m ≤ 10, seeded local search beyond or when a limit
//!   stops it ([`crate::local_search`]).
//! * Two grippers or storage: the one-gripper cycles above (members of the larger set)
//!   seed the operation-cycle search ([`crate::operation_search`]).
//! * k = 2: 2-unit cycles are searched as well and reported only where they beat every
//!   1-unit cycle found.
//!
//! A result is exact when every search that ran completed; otherwise the reason names
//! the search and the limit, and the gap to the lower bound says how far it may be.

use crate::branch_bound;
use crate::error::{Result, ScheduleError};
use crate::event_graph::{self, Evaluation};
use crate::instance::Instance;
use crate::limits::{Budget, Limits};
use crate::local_search;
use crate::lower_bound;
use crate::operation::Op;
use crate::operation_search::{self, canonical};
use crate::ranking::{Ranked, Ranking};
use crate::textbook;

/// The largest m searched exactly by default.
pub const EXACT_MAX_M: usize = 10;

/// What to search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Largest number of units per cycle (1 or 2).
    pub units: usize,
    /// How many cycles to rank.
    pub top: usize,
    /// Node and time limits of the whole call.
    pub limits: Limits,
    /// Seed of the local search.
    pub seed: u64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            units: 1,
            top: 10,
            limits: Limits::default(),
            seed: 0,
        }
    }
}

/// A textbook scene evaluated on the cell.
#[derive(Debug, Clone, PartialEq)]
pub struct Named {
    /// Scene name (`one_gripper`, `one_gripper_storage`, `two_grippers`).
    pub name: &'static str,
    /// Its operations.
    pub ops: Vec<Op>,
    /// Its evaluation.
    pub evaluation: Evaluation,
}

/// The search's answer.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// The best cycles, ascending by cycle time per part.
    pub ranked: Vec<Ranked>,
    /// A valid lower bound on the cycle time per part, s (the optimum when exact).
    pub lower_bound: f64,
    /// Whether the best cycle is proved optimal over the searched set.
    pub exact: bool,
    /// Why not exact.
    pub reason: Option<String>,
    /// What was searched, in words.
    pub method: String,
    /// Search nodes visited.
    pub nodes: u64,
    /// Wall-clock seconds.
    pub seconds: f64,
    /// The textbook scenes the cell can run.
    pub named: Vec<Named>,
}

fn named_scenes(inst: &Instance, ranking: &mut Ranking) -> Vec<Named> {
    textbook::scenes(inst.m(), inst.grippers(), inst.storage())
        .into_iter()
        .map(|(name, ops)| {
            let evaluation = event_graph::evaluate(inst, &ops);
            if evaluation.feasible() {
                ranking.offer(evaluation.cycle_time(), 1, canonical(inst, &ops));
            }
            Named {
                name,
                ops,
                evaluation,
            }
        })
        .collect()
}

/// One-gripper 1-unit cycles: exact search or local search. Returns (complete, note).
fn one_gripper(
    inst: &Instance,
    seed: u64,
    ranking: &mut Ranking,
    budget: &mut Budget,
) -> (bool, String) {
    let m = inst.m();
    if m <= EXACT_MAX_M {
        if branch_bound::search(inst, ranking, budget) {
            return (true, String::new());
        }
        let why = budget
            .stopped()
            .unwrap_or("a limit was reached")
            .to_string();
        let mut rest = Budget::new(budget.follow_up());
        local_search::search(inst, seed, 20 * m, ranking, &mut rest);
        budget.nodes += rest.nodes;
        return (
            false,
            format!("branch and bound stopped ({why}); the best of it and a local search (seed {seed}) is shown"),
        );
    }
    local_search::search(inst, seed, 20 * m, ranking, budget);
    (
        false,
        format!("m = {m} > {EXACT_MAX_M}: seeded local search (seed {seed}), not proved optimal"),
    )
}

/// Check the options against the cell.
fn check(opts: &Options) -> Result<()> {
    if !(1..=2).contains(&opts.units) {
        return Err(ScheduleError::input(
            "k",
            format!(
                "= {}; 1-unit and 2-unit cycles are searched (k = 1 or 2)",
                opts.units
            ),
        ));
    }
    if opts.top == 0 {
        return Err(ScheduleError::input("top", "must be ≥ 1"));
    }
    if opts.limits.max_seconds.is_nan()
        || opts.limits.max_seconds <= 0.0
        || !opts.limits.max_seconds.is_finite()
    {
        return Err(ScheduleError::input(
            "max_seconds",
            format!("= {}; must be a finite time > 0 s", opts.limits.max_seconds),
        ));
    }
    if opts.limits.max_nodes == 0 {
        return Err(ScheduleError::input("max_nodes", "must be ≥ 1"));
    }
    Ok(())
}

/// 2-unit cycles that beat the best 1-unit cycle, merged into `ranking`.
fn two_unit(inst: &Instance, ranking: &mut Ranking, budget: &mut Budget) -> bool {
    let best_one = ranking.best();
    let mut two = ranking.clone();
    let complete = operation_search::search(inst, 2, &mut two, budget);
    let tol = 1e-9 * inst.time_scale();
    for r in two.into_items() {
        if r.units == 2 && r.cycle_time < best_one - tol {
            ranking.offer(r.cycle_time, r.units, r.ops);
        }
    }
    complete
}

/// Find the best cycles of `inst` (see the module documentation).
pub fn optimal_cycle(inst: &Instance, opts: &Options) -> Result<Outcome> {
    check(opts)?;
    let mut budget = Budget::new(opts.limits);
    let mut ranking = Ranking::new(opts.top);
    let named = named_scenes(inst, &mut ranking);
    let mut reasons = Vec::new();
    let (done, note) = one_gripper(inst, opts.seed, &mut ranking, &mut budget);
    let mut method = "one-gripper 1-unit cycles (branch and bound)".to_string();
    let mut exact = done;
    if !done {
        reasons.push(note);
    }
    if inst.grippers() == 2 || inst.storage() > 0 {
        method.push_str("; operation cycles with the cell's grippers and storage (DFS)");
        exact = operation_search::search(inst, 1, &mut ranking, &mut budget);
        if !exact {
            reasons.push(format!(
                "operation-cycle search stopped ({})",
                budget.stopped().unwrap_or("limit")
            ));
        }
    }
    if opts.units == 2 {
        method.push_str("; 2-unit cycles (DFS)");
        if !two_unit(inst, &mut ranking, &mut budget) {
            exact = false;
            reasons.push(format!(
                "2-unit search stopped ({})",
                budget.stopped().unwrap_or("limit")
            ));
        }
    }
    let ranked = ranking.into_items();
    let best = ranked.first().map_or(f64::INFINITY, |r| r.cycle_time);
    let bound = lower_bound::cell(inst, opts.units);
    let tol = 1e-9 * inst.time_scale();
    if !exact && best <= bound + tol {
        exact = true;
        reasons.clear();
    }
    Ok(Outcome {
        ranked,
        lower_bound: if exact { best } else { bound.min(best) },
        exact,
        reason: if exact {
            None
        } else {
            Some(reasons.join("; "))
        },
        method,
        nodes: budget.nodes,
        seconds: budget.seconds(),
        named,
    })
}
