//! The one error type of a document: where (file, line, column, field path) and what.

use std::borrow::Cow;
use std::fmt;

/// An error in a user's file, with everything needed to find and fix it.
///
/// Displayed as `file:line:column: at field.path: message`, parts omitted when
/// unknown (a file read from a string has the name given by the caller).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub struct DocError {
    /// Name of the file as the user gave it.
    pub file: String,
    /// 1-based line, where known.
    pub line: Option<usize>,
    /// 1-based column, where known.
    pub column: Option<usize>,
    /// Field path such as `joints[1].limits`; empty for the whole document.
    pub path: String,
    /// What is wrong and what would be valid.
    pub message: String,
}

impl DocError {
    /// An error about the whole file (cannot read it, unknown extension …).
    pub fn file(file: impl Into<String>, message: impl Into<String>) -> Self {
        DocError {
            file: file.into(),
            line: None,
            column: None,
            path: String::new(),
            message: message.into(),
        }
    }
}

impl fmt::Display for DocError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
            if let Some(col) = self.column {
                write!(f, ":{col}")?;
            }
        }
        write!(f, ": ")?;
        if !self.path.is_empty() {
            write!(f, "at `{}`: ", short_path(&self.path))?;
        }
        // a parser's message may quote a line break of the input
        write!(f, "{}", one_line(&self.message))
    }
}

/// One line, always: line breaks shown as `\n` / `\r` (a message may quote the input,
/// a field path may hold a multi-line key).
fn one_line(text: &str) -> Cow<'_, str> {
    if text.contains(['\n', '\r']) {
        text.replace('\n', "\\n").replace('\r', "\\r").into()
    } else {
        text.into()
    }
}

/// Longest field path shown, in characters: a deeper one keeps its last part.
const MAX_PATH: usize = 80;

/// `path` as shown: whole when short, `…` and its last [`MAX_PATH`] characters when long.
fn short_path(path: &str) -> Cow<'_, str> {
    let path = one_line(path);
    let n = path.chars().count();
    if n <= MAX_PATH {
        return path;
    }
    let tail: String = path.chars().skip(n - MAX_PATH).collect();
    format!("…{tail}").into()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_break_in_a_key_or_message_stays_on_one_line() {
        // a multi-line plain key ("8\n\nhome") ends up in the field path
        let e = DocError {
            file: "gen.yaml".into(),
            line: Some(7),
            column: Some(25),
            path: "leg_length[1].8\nhome.position[2]".into(),
            message: "too large\r\nreally".into(),
        };
        let shown = e.to_string();
        assert!(!shown.contains(['\n', '\r']), "{shown}");
        assert!(
            shown.contains("at `leg_length[1].8\\nhome.position[2]`"),
            "{shown}"
        );
    }
}
