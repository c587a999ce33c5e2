//! Bounded fuzzing of the located reader (docs/limits.md): any text, however broken,
//! gives a document or one bounded, located error line; never a panic. The inputs
//! are drawn from YAML's punctuation so that anchors, aliases, flow and block
//! collections, quotes and tags meet in every combination. 512 cases from a fixed seed
//! (`mutate::fuzz_config`; `PROPTEST_RNG_SEED` draws others): a few seconds.

#[allow(dead_code)] // the mutations serve the other crates' targets; the seed serves this one
#[path = "support/mutate.rs"]
mod mutate;

use proptest::prelude::*;
use robocell_doc::{Document, Limits, MAX_ECHO};

fn yamlish() -> impl Strategy<Value = String> {
    let atoms = prop::sample::select(vec![
        "a",
        "b: ",
        "- ",
        "[",
        "]",
        "{",
        "}",
        ", ",
        ": ",
        "&x ",
        "*x",
        "&y ",
        "*y",
        "'",
        "\"",
        "\n",
        "  ",
        "#",
        "!!str ",
        "1",
        "-2.5e3",
        ".nan",
        "~",
        "---\n",
        "? ",
        "|\n",
        "\0",
        "99999999999999999999999999",
        "é",
        "\t",
    ]);
    prop::collection::vec(atoms, 0..200).prop_map(|v| v.concat())
}

fn check(text: &str, limits: &Limits) {
    match Document::parse_with(text, "fuzz.yaml", limits) {
        Ok(doc) => {
            let _ = doc.value.to_string();
        }
        Err(e) => {
            let line = e.to_string();
            assert!(!line.contains('\n'), "one line: {line:?}");
            assert!(line.starts_with("fuzz.yaml"), "{line}");
            assert!(line.len() < 400 + 4 * MAX_ECHO, "bounded: {line}");
        }
    }
}

proptest! {
    #![proptest_config(mutate::fuzz_config(512))]

    #[test]
    fn any_yamlish_text_is_read_or_refused_in_one_line(text in yamlish()) {
        check(&text, &Limits::default());
        check(&text, &Limits { max_depth: 4, max_nodes: 20, ..Limits::default() });
    }

    #[test]
    fn any_bytes_as_text_are_read_or_refused(text in "\\PC{0,300}") {
        check(&text, &Limits::default());
    }
}
