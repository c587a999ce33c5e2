//! The integration tests of robocell-parallel (n-pod platforms and the platform-file reader), one test binary for the
//! whole folder: each file is a module, so the tests are compiled and linked once
//! instead of once per file. Run one module with `cargo test -p robocell-parallel --test integration <module>::`.

mod common;
mod direct_motion;
mod fuzz_platform_file;
mod kinematics;
