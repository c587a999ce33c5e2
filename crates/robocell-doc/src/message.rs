//! Messages in the user's words: serde's descriptions rewritten without Rust type
//! names (`expected struct RobotDescription`, `expected u32`), integers out of range
//! called "too large" or "negative", and every echoed token of the input bounded.

/// Longest token of the input echoed in a message, in characters.
pub const MAX_ECHO: usize = 40;

/// `token` as echoed in a message: short tokens whole, long ones cut with their length.
pub fn clip(token: &str) -> String {
    let n = token.chars().count();
    if n <= MAX_ECHO {
        return token.to_string();
    }
    let head: String = token.chars().take(MAX_ECHO / 2).collect();
    format!("{head}… ({n} characters)")
}

/// Every `…` and "…" span of a message clipped to [`MAX_ECHO`] characters.
pub fn clip_quoted(message: &str) -> String {
    let mut out = String::with_capacity(message.len().min(4096));
    let mut rest = message;
    while let Some(start) = rest.find(['`', '"']) {
        let quote = rest[start..].chars().next().unwrap_or('`');
        out.push_str(&rest[..=start]);
        let after = &rest[start + 1..];
        match after.find(quote) {
            Some(end) => {
                out.push_str(&clip(&after[..end]));
                out.push(quote);
                rest = &after[end + 1..];
            }
            None => {
                out.push_str(&clip(after));
                rest = "";
            }
        }
    }
    out.push_str(rest);
    out
}

/// What a Rust type name means to the user.
fn type_words(name: &str) -> Option<(&'static str, Option<(i128, i128)>)> {
    Some(match name {
        "f32" | "f64" => ("a number", None),
        "u8" => ("a whole number ≥ 0", Some((0, u8::MAX as i128))),
        "u16" => ("a whole number ≥ 0", Some((0, u16::MAX as i128))),
        "u32" => ("a whole number ≥ 0", Some((0, u32::MAX as i128))),
        "u64" | "usize" => ("a whole number ≥ 0", Some((0, u64::MAX as i128))),
        "i8" => ("a whole number", Some((i8::MIN as i128, i8::MAX as i128))),
        "i16" => ("a whole number", Some((i16::MIN as i128, i16::MAX as i128))),
        "i32" => ("a whole number", Some((i32::MIN as i128, i32::MAX as i128))),
        "i64" | "isize" => ("a whole number", Some((i64::MIN as i128, i64::MAX as i128))),
        "a map" => ("a mapping", None),
        "a sequence" => ("a list", None),
        "a borrowed string" => ("a string", None),
        "unit" => ("null", None),
        _ => return None,
    })
}

/// The user's words for serde's `expected …` phrase.
fn expected_words(expected: &str) -> String {
    if let Some((words, _)) = type_words(expected) {
        return words.to_string();
    }
    for (prefix, words) in [
        ("struct variant ", "a mapping of fields"),
        ("tuple struct ", "a list"),
        ("unit struct ", "null"),
        ("struct ", "a mapping of fields"),
        ("enum ", "one of the names this field accepts"),
        ("newtype struct ", "a value"),
    ] {
        if let Some(rest) = expected.strip_prefix(prefix) {
            if rest
                .chars()
                .all(|c| c.is_alphanumeric() || c == '_' || c == ':')
            {
                return words.to_string();
            }
        }
    }
    expected.to_string()
}

/// An integer `value` that does not fit the expected integer type.
fn out_of_range(value: &str, expected: &str) -> Option<String> {
    let (words, (lo, hi)) = match type_words(expected)? {
        (w, Some(r)) => (w, r),
        _ => return None,
    };
    let v: f64 = value.parse().ok()?;
    if v.fract() != 0.0 {
        return Some(format!(
            "`{}` is not a whole number; expected {words}",
            clip(value)
        ));
    }
    if v < lo as f64 {
        return Some(if lo == 0 {
            format!("`{}` is negative; expected {words}", clip(value))
        } else {
            format!("`{}` is too small (at least {lo})", clip(value))
        });
    }
    if v > hi as f64 {
        return Some(format!("`{}` is too large (at most {hi})", clip(value)));
    }
    None
}

/// serde's error message as the user should read it.
pub fn humanize(message: &str) -> String {
    let message = message.replace("unit value", "null");
    let message = match message.strip_prefix("data did not match any variant of untagged enum ") {
        Some(_) => "the value has none of the accepted forms".to_string(),
        None => message,
    };
    let Some(at) = message.rfind("expected ") else {
        return clip_quoted(&message);
    };
    let (head, expected) = message.split_at(at);
    let expected = expected.trim_start_matches("expected ");
    // `invalid value: integer `-3`, expected u32`, `invalid type: floating point `1e50`, …`
    for kind in ["integer `", "floating point `"] {
        if let Some(k) = head.find(kind) {
            let value = &head[k + kind.len()..];
            if let Some(end) = value.find('`') {
                if let Some(m) = out_of_range(&value[..end], expected) {
                    return m;
                }
            }
        }
    }
    clip_quoted(&format!("{head}expected {}", expected_words(expected)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rust_type_names_are_rewritten() {
        assert_eq!(
            humanize("invalid type: sequence, expected struct RobotDescription"),
            "invalid type: sequence, expected a mapping of fields"
        );
        assert_eq!(
            humanize("invalid type: string \"abc\", expected f64"),
            "invalid type: string \"abc\", expected a number"
        );
        assert_eq!(
            humanize("invalid type: null, expected u32"),
            "invalid type: null, expected a whole number ≥ 0"
        );
    }

    #[test]
    fn integers_out_of_range_are_named() {
        assert_eq!(
            humanize("invalid value: integer `-3`, expected usize"),
            "`-3` is negative; expected a whole number ≥ 0"
        );
        assert_eq!(
            humanize("invalid type: floating point `1e50`, expected u64"),
            "`1e50` is too large (at most 18446744073709551615)"
        );
        assert_eq!(
            humanize("invalid type: floating point `2.5`, expected u32"),
            "`2.5` is not a whole number; expected a whole number ≥ 0"
        );
    }

    #[test]
    fn long_tokens_are_clipped() {
        let long = "9".repeat(10_000);
        let m = humanize(&format!("invalid type: string \"{long}\", expected f64"));
        assert!(m.len() < 120, "{m}");
        assert!(m.contains("(10000 characters)"), "{m}");
        assert_eq!(clip("short"), "short");
    }

    #[test]
    fn known_phrases_pass_unchanged() {
        let m = "unknown field `alhpa`, expected one of `a`, `alpha`";
        assert_eq!(humanize(m), m);
        assert_eq!(humanize("missing field `joints`"), "missing field `joints`");
    }
}
