//! Search limits: every search stops at a node count or a wall-clock time and says so.

use std::time::Instant;

/// Bounds on one search call.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Search nodes (partial cycles) at most.
    pub max_nodes: u64,
    /// Wall-clock seconds at most.
    pub max_seconds: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_nodes: 50_000_000,
            max_seconds: 60.0,
        }
    }
}

/// The running count of a search against its limits.
#[derive(Debug, Clone)]
pub struct Budget {
    limits: Limits,
    started: Instant,
    /// Nodes visited so far.
    pub nodes: u64,
    stopped: Option<String>,
}

impl Budget {
    /// Start counting now.
    pub fn new(limits: Limits) -> Budget {
        Budget {
            limits,
            started: Instant::now(),
            nodes: 0,
            stopped: None,
        }
    }

    /// Count one node; false once a limit is reached (the reason is kept).
    pub fn tick(&mut self) -> bool {
        if self.stopped.is_some() {
            return false;
        }
        self.nodes += 1;
        if self.nodes > self.limits.max_nodes {
            self.stopped = Some(format!("node limit {} reached", self.limits.max_nodes));
            return false;
        }
        if self.nodes.is_multiple_of(1024) && self.seconds() > self.limits.max_seconds {
            self.stopped = Some(format!("time limit {} s reached", self.limits.max_seconds));
            return false;
        }
        true
    }

    /// Seconds since the start.
    pub fn seconds(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }

    /// Why the search stopped early, if it did.
    pub fn stopped(&self) -> Option<&str> {
        self.stopped.as_deref()
    }

    /// Whether time is up (checked directly, for loops without nodes).
    pub fn out_of_time(&self) -> bool {
        self.seconds() > self.limits.max_seconds
    }

    /// What is left of the limits.
    pub fn remaining(&self) -> Limits {
        Limits {
            max_nodes: self.limits.max_nodes.saturating_sub(self.nodes),
            max_seconds: (self.limits.max_seconds - self.seconds()).max(0.0),
        }
    }

    /// Limits for a local search after an exact search stopped: the time left (at
    /// least a tenth of the original budget) and at most 200 000 moves.
    pub fn follow_up(&self) -> Limits {
        Limits {
            max_nodes: 200_000,
            max_seconds: self
                .remaining()
                .max_seconds
                .max(0.1 * self.limits.max_seconds),
        }
    }
}
