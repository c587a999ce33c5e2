//! Structure analysis of a serial manipulator (textbook §2 and §4.1).

mod analysis;

pub use analysis::{analyse, AxisRelation, PairRelation, SpatialCondition, Structure};
