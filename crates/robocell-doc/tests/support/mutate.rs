//! Structure-aware mutations for the file-parser fuzz targets of every crate
//! (included with `#[path]`): a valid file with a few edits — a span deleted, a
//! YAML/XML token inserted, a number replaced by an odd one — reaches far deeper
//! into a parser than random bytes, which mostly fail at the first character.

use proptest::prelude::*;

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
