//! The best `top` cycles found so far (the searches' incumbents), without duplicates.

use std::collections::HashSet;

use crate::operation::Op;

/// One ranked cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct Ranked {
    /// Cycle time per part (period / units), s.
    pub cycle_time: f64,
    /// Units per cycle.
    pub units: usize,
    /// Robot operations of one cycle, starting with the first unload of the input.
    pub ops: Vec<Op>,
}

/// Keeps the `top` best distinct cycles, ascending.
#[derive(Debug, Clone)]
pub struct Ranking {
    top: usize,
    items: Vec<Ranked>,
    keys: HashSet<Vec<Op>>,
}

impl Ranking {
    /// An empty ranking of at most `top` (≥ 1) cycles.
    pub fn new(top: usize) -> Ranking {
        Ranking {
            top: top.max(1),
            items: Vec::new(),
            keys: HashSet::new(),
        }
    }

    /// The value a new cycle must beat to enter (∞ while not full), s.
    pub fn threshold(&self) -> f64 {
        if self.items.len() < self.top {
            f64::INFINITY
        } else {
            self.items.last().map_or(f64::INFINITY, |r| r.cycle_time)
        }
    }

    /// The best cycle time so far (∞ if none), s.
    pub fn best(&self) -> f64 {
        self.items.first().map_or(f64::INFINITY, |r| r.cycle_time)
    }

    /// Offer a cycle; returns whether it entered.
    pub fn offer(&mut self, cycle_time: f64, units: usize, ops: Vec<Op>) -> bool {
        if !cycle_time.is_finite() || cycle_time >= self.threshold() || self.keys.contains(&ops) {
            return false;
        }
        let at = self.items.partition_point(|r| r.cycle_time <= cycle_time);
        self.keys.insert(ops.clone());
        self.items.insert(
            at,
            Ranked {
                cycle_time,
                units,
                ops,
            },
        );
        if self.items.len() > self.top {
            if let Some(r) = self.items.pop() {
                self.keys.remove(&r.ops);
            }
        }
        true
    }

    /// Merge another ranking in.
    pub fn merge(&mut self, other: Ranking) {
        for r in other.items {
            self.offer(r.cycle_time, r.units, r.ops);
        }
    }

    /// The ranked cycles, ascending.
    pub fn items(&self) -> &[Ranked] {
        &self.items
    }

    /// Take the ranked cycles.
    pub fn into_items(self) -> Vec<Ranked> {
        self.items
    }
}
