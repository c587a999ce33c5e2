//! One time budget shared by every phase of an analysis.
//!
//! `petri analyze --max-seconds S` bounds the whole analysis, not only the exploration:
//! each phase (reachability, properties, invariant basis, semiflows, siphons,
//! coverability) asks [`Deadline::expired`] inside its loops and, when the budget is
//! spent, stops and reports what it did not finish ("incomplete: …") instead of running
//! on. Reading the clock costs tens of nanoseconds, so loops ask every few thousand
//! iterations ([`Deadline::tick`]).

use std::time::Instant;

/// A point in time after which the analysis stops (or none).
#[derive(Debug, Clone, Copy)]
pub struct Deadline {
    start: Instant,
    limit_s: Option<f64>,
}

impl Deadline {
    /// A budget of `max_seconds` from now (`None`: unbounded).
    pub fn after(max_seconds: Option<f64>) -> Self {
        Deadline {
            start: Instant::now(),
            limit_s: max_seconds,
        }
    }

    /// No time limit.
    pub fn none() -> Self {
        Deadline::after(None)
    }

    /// Seconds since the budget started.
    pub fn elapsed(&self) -> f64 {
        self.start.elapsed().as_secs_f64()
    }

    /// Seconds left (`None`: unbounded; never negative).
    pub fn remaining(&self) -> Option<f64> {
        self.limit_s.map(|l| (l - self.elapsed()).max(0.0))
    }

    /// The budget, s, as given.
    pub fn limit(&self) -> Option<f64> {
        self.limit_s
    }

    /// A deadline `seconds` from now, or this one if it comes sooner.
    pub fn within(&self, seconds: f64) -> Deadline {
        let now = self.elapsed();
        let limit = self.limit_s.map_or(now + seconds, |l| l.min(now + seconds));
        Deadline {
            start: self.start,
            limit_s: Some(limit),
        }
    }

    /// Is the budget spent?
    pub fn expired(&self) -> bool {
        self.limit_s.is_some_and(|l| self.elapsed() >= l)
    }

    /// `expired()` read only every 4096 calls of a loop counter `i` (cheap in hot loops).
    pub fn tick(&self, i: usize) -> bool {
        i & 0xFFF == 0 && self.expired()
    }

    /// "max_seconds = S" for messages.
    pub fn reason(&self) -> String {
        match self.limit_s {
            Some(l) => format!("max_seconds = {l} reached"),
            None => "no time limit".to_string(),
        }
    }
}
