//! Structure-aware mutations for the file-parser fuzz targets of every crate
//! (included with `#[path]`): a valid file with a few edits — a span deleted, a
//! YAML/XML token inserted, a number replaced by an odd one — reaches far deeper
//! into a parser than random bytes, which mostly fail at the first character.

use proptest::prelude::*;
use proptest::test_runner::RngSeed;

/// The seed of the fuzz targets in `make test`: the same inputs on every run, so a red
/// CI is a change of the code, not of the draw.
pub const FUZZ_SEED: u64 = 20_261_217;

/// A fuzz target's config: `cases` inputs from [`FUZZ_SEED`], or from the seed given in
/// `PROPTEST_RNG_SEED` (proptest's own variable) to explore others, e.g.
/// `PROPTEST_RNG_SEED=$RANDOM cargo test -p robocell-core --test integration fuzz`.
pub fn fuzz_config(cases: u32) -> ProptestConfig {
    let base = ProptestConfig::default(); // reads the PROPTEST_* variables
    let rng_seed = match base.rng_seed {
        RngSeed::Random => RngSeed::Fixed(FUZZ_SEED),
        given => given,
    };
    ProptestConfig {
        cases,
        rng_seed,
        ..base
    }
}

const TOKENS: &[&str] = &[
    "",
    " ",
    "\n",
    ":",
    "- ",
    "[",
    "]",
    "{",
    "}",
    ",",
    "&a ",
    "*a",
    "'",
    "\"",
    "#",
    "~",
    "null",
    "-1",
    "0",
    "1e308",
    "1e400",
    ".nan",
    "-0.0",
    "99999999999999999999999",
    "2.5",
    "q",
    "deg",
    "\u{0}",
    "é",
    "<",
    ">",
    "</",
    "/>",
    "&amp;",
    "<!--",
    "]]>",
    "<!DOCTYPE x>",
];

/// One edit: (position fraction, deleted length, inserted token).
fn edit() -> impl Strategy<Value = (f64, usize, usize)> {
    (0.0..1.0f64, 0usize..8, 0..TOKENS.len())
}

/// `base` with up to six edits.
pub fn mutated(base: &'static str) -> impl Strategy<Value = String> {
    prop::collection::vec(edit(), 1..6).prop_map(move |edits| {
        let mut s: Vec<char> = base.chars().collect();
        for (at, del, tok) in edits {
            let i = ((s.len() as f64) * at) as usize;
            let j = (i + del).min(s.len());
            s.splice(i..j, TOKENS[tok].chars());
        }
        s.into_iter().collect()
    })
}

/// An error is one line, bounded, and starts with the file name (`file` non-empty).
pub fn assert_one_line(err: &str, file: &str) {
    assert!(!err.contains('\n'), "one line: {err:?}");
    assert!(err.starts_with(file), "names the file: {err}");
    assert!(err.len() < 1500, "bounded: {} characters", err.len());
}
