//! `robocell._native`: the compiled core, exposed to Python as one flat module.
//!
//! One file per capability (`robot.rs`, `motion.rs`, `parallel.rs`, `petri.rs` …),
//! each with a `register` function adding its classes and functions; `errors.rs`
//! holds the whole error policy. The Python package (`python/robocell`) wraps
//! these in typed, documented classes; users never import `_native` directly.

// Python-facing signatures return tuples of arrays; naming each one would hide the shape.
#![allow(clippy::type_complexity)]

use pyo3::prelude::*;

mod convert;
mod dynamics;
mod errors;
mod ik;
mod motion;
mod parallel;
mod petri;
mod robot;
mod schedule;

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    robot::register(m)?;
    dynamics::register(m)?;
    ik::register(m)?;
    motion::register(m)?;
    parallel::register(m)?;
    petri::register(m)?;
    schedule::register(m)?;
    Ok(())
}
