//! The integration tests of robocell-core (robot models, kinematics, inverse kinematics, dynamics and the robot-file reader), one test binary for the
//! whole folder: each file is a module, so the tests are compiled and linked once
//! instead of once per file. Run one module with `cargo test -p robocell-core --test integration <module>::`.

mod common;
mod dynamics;
mod fuzz_robot_file;
mod ik;
mod inertia_check;
mod kinematics;
mod penalty;
