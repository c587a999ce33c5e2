//! Bounded fuzzing of the platform and n-pod motion readers (docs/limits.md): mutated
//! files give a value or one located error line; never a panic. 256 cases each.

#[path = "../../robocell-doc/tests/support/mutate.rs"]
mod mutate;

use proptest::prelude::*;
use robocell_parallel::description::{parse_motion, parse_platform};

const HEXAPOD: &str = include_str!("../../../examples/platforms/hexapod.yaml");
const GENERATED: &str = include_str!("../../../examples/platforms/generated_6_6.yaml");
const MOTION: &str = include_str!("../../../examples/platforms/hexapod_motion.yaml");

proptest! {
    #![proptest_config(mutate::fuzz_config(256))]

    #[test]
    fn mutated_platforms_are_read_or_refused(text in mutate::mutated(HEXAPOD)) {
        if let Err(e) = parse_platform(&text, "pod.yaml") {
            mutate::assert_one_line(&e.to_string(), "pod.yaml");
        }
    }

    #[test]
    fn mutated_generators_are_read_or_refused(text in mutate::mutated(GENERATED)) {
        if let Err(e) = parse_platform(&text, "gen.yaml") {
            mutate::assert_one_line(&e.to_string(), "gen.yaml");
        }
    }

    #[test]
    fn mutated_motions_are_read_or_refused(text in mutate::mutated(MOTION)) {
        if let Err(e) = parse_motion(&text, "motion.yaml") {
            mutate::assert_one_line(&e.to_string(), "motion.yaml");
        }
    }
}
