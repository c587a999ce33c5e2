//! Robotic-cell scheduling: the steady-state cycle time of a robot's service order and
//! the best order for a flow-shop cell with one robot (Sethi, Sriskandarajah, Sorger,
//! Blazewicz & Kubiak 1992; Crama & van de Klundert 1997; Dawande, Geismar, Sethi &
//! Sriskandarajah, *Throughput Optimization in Robotic Cells*, 2007).
//!
//! Pure Rust, no robot dependency: the cell planner hands it the travel matrices of a
//! layout. Stations: 0 input, 1 … m machines, m + 1 output, m + 2 … storage.
//!
//! * [`instance`] — the cell (validated input);
//! * [`operation`] — robot operations, cycles and their inferred states;
//! * [`event_graph`] — the general evaluator (difference constraints, max cycle ratio);
//! * [`one_unit`] — the fast evaluator of 1-unit one-gripper cycles (Howard);
//! * [`lower_bound`], [`branch_bound`], [`local_search`] — the one-gripper search;
//! * [`operation_search`] — cycles with two grippers, storage or k = 2 units (DFS);
//! * [`textbook`] — the textbook's three service scenes as named cycles;
//! * [`optimize`] — [`optimize::optimal_cycle`], everything together.

// Station, operation and position indices address several arrays at once; index loops
// read closer to the formulas than zipped iterators.
#![allow(clippy::needless_range_loop)]

pub mod branch_bound;
pub mod error;
pub mod event_graph;
pub mod instance;
pub mod limits;
pub mod local_search;
pub mod lower_bound;
pub mod one_unit;
pub mod operation;
pub mod operation_search;
pub mod optimize;
pub mod ranking;
pub mod schedule;
pub mod textbook;

pub use error::{Result, ScheduleError};
pub use event_graph::{evaluate, Evaluation};
pub use instance::{Instance, InstanceInput, LoadedTravel};
pub use limits::Limits;
pub use operation::{Action, Op};
pub use optimize::{optimal_cycle, Outcome};
