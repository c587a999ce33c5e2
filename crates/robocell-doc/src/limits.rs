//! Bounds on what a document may cost to read (docs/limits.md).
//!
//! A file is refused, in one line naming the limit, before it can exhaust memory or
//! the stack: its size is checked before it is read, its nesting depth and its node
//! count (YAML aliases included: an alias counts every node it repeats, which is what
//! stops "billion laughs" alias bombs) while it is parsed.

use std::io::Read;
use std::path::Path;

use crate::DocError;

/// The bounds one document must stay within.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Largest file, in bytes.
    pub max_bytes: u64,
    /// Deepest nesting of lists/mappings (XML: elements).
    pub max_depth: usize,
    /// Most values in the document after YAML aliases are expanded.
    pub max_nodes: usize,
}

/// 64 MiB, 128 levels, 4 million values: far above every real robot, cell, net or
/// motion file (the largest bundled example has a few thousand values), far below
/// what would exhaust a 2 GB address space.
pub const DEFAULT_LIMITS: Limits = Limits {
    max_bytes: 64 * 1024 * 1024,
    max_depth: 128,
    max_nodes: 4_000_000,
};

impl Default for Limits {
    fn default() -> Self {
        DEFAULT_LIMITS
    }
}

/// Read a text file within `limits.max_bytes`: UTF-8, no NUL bytes, errors located.
pub fn read_text(path: &Path, limits: &Limits) -> Result<String, DocError> {
    let name = path.display().to_string();
    let cannot = |e: std::io::Error| DocError::file(&name, format!("cannot read the file: {e}"));
    let file = std::fs::File::open(path).map_err(cannot)?;
    let mut bytes = Vec::new();
    // Read at most one byte past the limit: the size is known without reading a huge file.
    file.take(limits.max_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    if bytes.len() as u64 > limits.max_bytes {
        return Err(DocError::file(
            &name,
            format!(
                "the file is larger than the limit of {} bytes ({} MiB); robocell files are small text files",
                limits.max_bytes,
                limits.max_bytes / (1024 * 1024)
            ),
        ));
    }
    text_from_bytes(bytes, &name)
}

/// Decode UTF-8 text, naming the line and column of the first invalid byte.
pub fn text_from_bytes(bytes: Vec<u8>, file: &str) -> Result<String, DocError> {
    if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) {
        return Err(DocError::file(
            file,
            "the file is UTF-16 text (it starts with a UTF-16 byte-order mark); save it as UTF-8",
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        let good = e.utf8_error().valid_up_to();
        let bytes = e.as_bytes();
        let prefix = String::from_utf8_lossy(&bytes[..good]);
        let (line, column) = line_col(&prefix, prefix.len());
        DocError {
            file: file.to_string(),
            line: Some(line),
            column: Some(column),
            path: String::new(),
            message: format!(
                "the file is not UTF-8 text (byte 0x{:02X}); save it as UTF-8",
                bytes.get(good).copied().unwrap_or(0)
            ),
        }
    })
}

/// A NUL byte, with its position: text files never hold one (a binary file, or UTF-16).
pub fn check_no_nul(text: &str, file: &str) -> Result<(), DocError> {
    match text.find('\0') {
        None => Ok(()),
        Some(at) => {
            let (line, column) = line_col(text, at);
            Err(DocError {
                file: file.to_string(),
                line: Some(line),
                column: Some(column),
                path: String::new(),
                message:
                    "the file contains a NUL byte: it is binary (or UTF-16), not a UTF-8 text file"
                        .into(),
            })
        }
    }
}

/// XML nested deeper than `limits.max_depth` elements, found by a linear scan before
/// any tree is built (a tree builder that recurses would overflow the stack first).
/// Comments, CDATA, processing instructions, declarations and quoted attribute values
/// are skipped; the scan is not a validator — the real parser still reads the text.
pub fn check_xml_depth(text: &str, file: &str, limits: &Limits) -> Result<(), DocError> {
    let b = text.as_bytes();
    let (mut i, mut depth) = (0usize, 0usize);
    while let Some(off) = b.get(i..).and_then(|r| r.iter().position(|&c| c == b'<')) {
        let at = i + off;
        let rest = &text[at..];
        let skip_to = |end: &str| rest.find(end).map_or(b.len(), |k| at + k + end.len());
        if rest.starts_with("<!--") {
            i = skip_to("-->");
        } else if rest.starts_with("<![CDATA[") {
            i = skip_to("]]>");
        } else if rest.starts_with("<?") {
            i = skip_to("?>");
        } else if rest.starts_with("<!") {
            i = skip_to(">");
        } else if rest.starts_with("</") {
            depth = depth.saturating_sub(1);
            i = skip_to(">");
        } else {
            let end = tag_end(b, at + 1);
            if b.get(end.saturating_sub(1)) != Some(&b'/') {
                depth += 1;
            }
            if depth > limits.max_depth {
                let (line, column) = line_col(text, at);
                let max = limits.max_depth;
                return Err(DocError {
                    file: file.to_string(),
                    line: Some(line),
                    column: Some(column),
                    path: String::new(),
                    message: format!(
                        "elements are nested more than {max} levels deep; the limit is {max}"
                    ),
                });
            }
            i = end + 1;
        }
    }
    Ok(())
}

/// Index of the `>` closing the tag that starts before `from` (quotes skipped).
fn tag_end(b: &[u8], from: usize) -> usize {
    let mut quote = None;
    for (k, &c) in b.iter().enumerate().skip(from) {
        match (quote, c) {
            (None, b'"' | b'\'') => quote = Some(c),
            (Some(q), _) if c == q => quote = None,
            (None, b'>') => return k,
            _ => {}
        }
    }
    b.len()
}

/// 1-based line and column (in characters) of byte offset `at` in `text`.
fn line_col(text: &str, at: usize) -> (usize, usize) {
    let before = text.get(..at).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nul_byte_is_located() {
        let e = check_no_nul("a: 1\nbb\0c\n", "t.yaml").unwrap_err();
        assert_eq!((e.line, e.column), (Some(2), Some(3)));
        assert!(e.message.contains("NUL byte"), "{e}");
    }

    #[test]
    fn xml_depth_is_scanned_without_recursion() {
        let deep = format!(
            "<a>{}{}</a>",
            "<p x='>'>".repeat(300_000),
            "</p>".repeat(300_000)
        );
        let e = check_xml_depth(&deep, "t.xml", &DEFAULT_LIMITS).unwrap_err();
        assert!(e.message.contains("more than 128 levels"), "{e}");
        let ok = "<?xml version='1.0'?><!-- <x><y> --><a><b/><c><![CDATA[<z>]]></c></a>";
        assert!(check_xml_depth(ok, "t.xml", &limits_depth(2)).is_ok());
        assert!(check_xml_depth("<a><b><c/></b></a>", "t.xml", &limits_depth(1)).is_err());
    }

    fn limits_depth(max_depth: usize) -> Limits {
        Limits {
            max_depth,
            ..DEFAULT_LIMITS
        }
    }

    #[test]
    fn invalid_utf8_is_located() {
        let e = text_from_bytes(b"a: 1\nb: \xff\n".to_vec(), "t.yaml").unwrap_err();
        assert_eq!((e.line, e.column), (Some(2), Some(4)));
        assert!(e.message.contains("0xFF"), "{e}");
    }

    #[test]
    fn size_is_checked_before_reading_everything() {
        let dir = std::env::temp_dir().join(format!("robocell-doc-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("big.yaml");
        std::fs::write(&p, "a: 1\n".repeat(100)).unwrap();
        let small = Limits {
            max_bytes: 64,
            ..DEFAULT_LIMITS
        };
        let e = read_text(&p, &small).unwrap_err();
        assert!(
            e.message.contains("larger than the limit of 64 bytes"),
            "{e}"
        );
        assert_eq!(read_text(&p, &DEFAULT_LIMITS).unwrap().len(), 500);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
