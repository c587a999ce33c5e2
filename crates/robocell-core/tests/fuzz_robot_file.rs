//! Bounded fuzzing of the robot-file reader (docs/limits.md): mutated zoo files give a
//! robot or one located error line; never a panic. 256 cases (proptest's fixed config).

#[path = "../../robocell-doc/tests/support/mutate.rs"]
mod mutate;

use proptest::prelude::*;
use robocell_core::model::Robot;

const PUMA: &str = include_str!("../../../python/robocell/models/puma560.yaml");
const SCARA: &str = include_str!("../../../python/robocell/models/scara.yaml");

proptest! {
    #![proptest_config(mutate::fuzz_config(256))]

    #[test]
    fn mutated_robot_files_are_read_or_refused(text in mutate::mutated(PUMA)) {
        if let Err(e) = Robot::parse(&text, "puma.yaml") {
            mutate::assert_one_line(&e.to_string(), "puma.yaml");
        }
    }

    #[test]
    fn mutated_scara_files_are_read_or_refused(text in mutate::mutated(SCARA)) {
        if let Err(e) = Robot::parse(&text, "scara.yaml") {
            mutate::assert_one_line(&e.to_string(), "scara.yaml");
        }
    }
}
