//! The integration tests of robocell-motion (motion laws, splines and the plan-file reader), one test binary for the
//! whole folder: each file is a module, so the tests are compiled and linked once
//! instead of once per file. Run one module with `cargo test -p robocell-motion --test integration <module>::`.

mod fuzz_plan_file;
mod laws;
mod splines;
