//! Bounded fuzzing of the net readers (docs/limits.md): mutated YAML nets and PNML
//! files give a net or one located error line; never a panic. 256 cases each.

#[path = "../../robocell-doc/tests/support/mutate.rs"]
mod mutate;

use proptest::prelude::*;
use robocell_petri::{description, pnml};

const NET: &str = include_str!("../../../examples/nets/multi_position_cell.yaml");
const PNML: &str = include_str!("../../../examples/nets/pnml/philosophers3_mcc_dialect.pnml");

proptest! {
    #![proptest_config(mutate::fuzz_config(256))]

    #[test]
    fn mutated_yaml_nets_are_read_or_refused(text in mutate::mutated(NET)) {
        if let Err(e) = description::parse(&text, "net.yaml") {
            mutate::assert_one_line(&e.to_string(), "");
        }
    }

    #[test]
    fn mutated_pnml_is_read_or_refused(text in mutate::mutated(PNML)) {
        if let Err(e) = pnml::parse(&text, "net.pnml") {
            mutate::assert_one_line(&e.to_string(), "");
        }
    }
}
