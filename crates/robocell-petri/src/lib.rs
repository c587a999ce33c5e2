//! Petri nets: token game, reachability, coverability, invariants, timing, PNML.
//!
//! Textbook lecture 16. Pure Rust, no robot dependency: the cell planner
//! builds a [`Net`] of its cycle and calls the analyses here.

// Matrix and marking code indexes several arrays by the same place/transition
// number; index loops read closer to the formulas than zipped iterators.
#![allow(clippy::needless_range_loop, clippy::type_complexity)]

pub mod classic;
pub mod deadline;
pub mod description;
pub mod dot;
pub mod error;
pub mod invariants;
pub mod isomorphism;
pub mod karp_miller;
pub mod marking_table;
pub mod net;
pub mod pnml;
pub mod properties;
pub mod reachability;
pub mod report;
pub mod siphons;
pub mod timed;

pub use deadline::Deadline;
pub use error::{PetriError, Result};
pub use net::{ArcKind, Marking, Net, NetBuilder, Place, Transition};
pub use reachability::{explore, Limits, Progress, ReachabilityGraph, StopReason, Strategy};
