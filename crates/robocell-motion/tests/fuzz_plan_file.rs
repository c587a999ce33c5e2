//! Bounded fuzzing of the plan-file reader (docs/limits.md): mutated plans give a plan
//! or one located error line; never a panic. 256 cases (proptest's fixed config).

#[path = "../../robocell-doc/tests/support/mutate.rs"]
mod mutate;

use proptest::prelude::*;
use robocell_motion::plan::parse_plan;

const PICK: &str = include_str!("../../../examples/plans/pick_434.yaml");

proptest! {
    #![proptest_config(mutate::fuzz_config(256))]

    #[test]
    fn mutated_plans_are_read_or_refused(text in mutate::mutated(PICK)) {
        if let Err(e) = parse_plan(&text, "plan.yaml") {
            mutate::assert_one_line(&e.to_string(), "plan.yaml");
        }
    }
}
