//! The integration tests of robocell-schedule (the cyclic-scheduling core), one test binary for the
//! whole folder: each file is a module, so the tests are compiled and linked once
//! instead of once per file. Run one module with `cargo test -p robocell-schedule --test integration <module>::`.

mod common;
mod evaluation;
mod input;
mod search;
