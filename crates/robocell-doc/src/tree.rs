//! Parsing YAML/JSON text into a value tree that remembers where each field starts.

use std::collections::HashMap;
use std::path::Path;

use serde::de::DeserializeOwned;
use serde_json::{Map, Number, Value};
use yaml_rust2::parser::{Event, MarkedEventReceiver, Parser};
use yaml_rust2::scanner::{Marker, TScalarStyle};

use crate::limits::{check_no_nul, read_text, DEFAULT_LIMITS};
use crate::message::{clip, clip_quoted, humanize};
use crate::{DocError, Limits};

/// A parsed document: the value tree plus the position of every field path.
#[derive(Debug, Clone)]
pub struct Document {
    /// File name as given by the user (used in every message).
    pub file: String,
    /// The document's content.
    pub value: Value,
    marks: HashMap<String, (usize, usize)>,
}

/// A value deserialized from a document, with the document kept for later
/// semantic errors.
#[derive(Debug, Clone)]
pub struct Located<T> {
    pub value: T,
    pub doc: Document,
}

impl Document {
    /// Read and parse a file; `.yaml`, `.yml` and `.json` are accepted.
    pub fn read(path: &Path) -> Result<Document, DocError> {
        Document::read_with(path, &DEFAULT_LIMITS)
    }

    /// [`Document::read`] within explicit limits.
    pub fn read_with(path: &Path, limits: &Limits) -> Result<Document, DocError> {
        let name = path.display().to_string();
        let text = read_text(path, limits)?;
        Document::parse_with(&text, &name, limits)
    }

    /// Parse YAML or JSON text; `file` names it in error messages.
    pub fn parse(text: &str, file: &str) -> Result<Document, DocError> {
        Document::parse_with(text, file, &DEFAULT_LIMITS)
    }

    /// Parse within explicit limits: size, nesting depth and node count (aliases
    /// expanded) are checked as the events arrive, so a hostile file stops early.
    pub fn parse_with(text: &str, file: &str, limits: &Limits) -> Result<Document, DocError> {
        if text.len() as u64 > limits.max_bytes {
            return Err(DocError::file(
                file,
                format!(
                    "the text is larger than the limit of {} bytes",
                    limits.max_bytes
                ),
            ));
        }
        check_no_nul(text, file)?;
        let mut builder = Builder::new(file, *limits);
        let mut parser = Parser::new_from_str(text);
        loop {
            let (ev, mark) = parser.next_token().map_err(|e| {
                let m = e.marker();
                DocError {
                    file: file.to_string(),
                    line: Some(m.line()),
                    column: Some(m.col() + 1),
                    path: String::new(),
                    message: match e.info() {
                        // the scanner's own bound on `[`/`{` nesting (255 levels)
                        "recursion limit exceeded" => format!(
                            "lists and mappings are nested too deeply; the limit is {} levels",
                            limits.max_depth
                        ),
                        // the scanner's own phrase; only quoted input in it is clipped
                        info => format!("not valid YAML/JSON: {}", clip_quoted(info)),
                    },
                }
            })?;
            let end = ev == Event::StreamEnd;
            builder.on_event(ev, mark);
            if let Some(err) = builder.error {
                return Err(err);
            }
            if end {
                break;
            }
        }
        let value = builder.root.unwrap_or(Value::Null);
        Ok(Document {
            file: file.to_string(),
            value,
            marks: builder.marks,
        })
    }

    /// Parse JSON that a program wrote (`json.dumps` of a Python dict, say): serde_json
    /// reads it several times faster than the located reader, and a line and column in
    /// machine-written text would tell its reader nothing (errors still name the field
    /// path). Whatever the fast reader would take differently from the located one goes
    /// to the located reader, whose message then says what is wrong: text over the size
    /// limit, a NUL byte, anything that is not plain JSON (NaN, a number out of range, a
    /// nesting deeper than serde_json's 128 levels), more values than the limit, and
    /// integers too large for 64 bits (serde_json would keep them as floats). One
    /// difference stays: of a key given twice the last value is kept, where the located
    /// reader refuses the text (a Python dict has no repeated keys).
    pub fn parse_generated(text: &str, file: &str) -> Result<Document, DocError> {
        let limits = &DEFAULT_LIMITS;
        if text.len() as u64 <= limits.max_bytes && !text.contains('\0') {
            if let Ok(value) = serde_json::from_str::<Value>(text) {
                if plain_within(&value, limits) {
                    return Ok(Document::from_value(value, file));
                }
            }
        }
        Document::parse_with(text, file, limits)
    }

    /// A document built in code (from a Python dict, say); it has no positions.
    pub fn from_value(value: Value, file: &str) -> Document {
        Document {
            file: file.to_string(),
            value,
            marks: HashMap::new(),
        }
    }

    /// Line and column (1-based) where the value at `path` starts; for a path that
    /// is not in the document, the nearest enclosing one.
    pub fn location(&self, path: &str) -> Option<(usize, usize)> {
        let mut p = path.to_string();
        loop {
            if let Some(m) = self.marks.get(&p) {
                return Some(*m);
            }
            let cut = p.rfind(['.', '['])?;
            p.truncate(cut);
        }
    }

    /// Every recorded field path with its 1-based (line, column).
    pub fn positions(&self) -> impl Iterator<Item = (&str, (usize, usize))> {
        self.marks.iter().map(|(k, v)| (k.as_str(), *v))
    }

    /// An error at a field path, with its line and column.
    pub fn error_at(&self, path: &str, message: impl Into<String>) -> DocError {
        let loc = self.location(path);
        DocError {
            file: self.file.clone(),
            line: loc.map(|l| l.0),
            column: loc.map(|l| l.1),
            path: path.to_string(),
            message: message.into(),
        }
    }

    /// Deserialize the whole document into a typed description; every robocell
    /// file is a mapping of fields, so anything else is refused in those words.
    pub fn deserialize<T: DeserializeOwned>(&self) -> Result<T, DocError> {
        if !self.value.is_object() {
            let got = match &self.value {
                Value::Null => "nothing (the file is empty)",
                Value::Array(_) => "a list",
                _ => "a single value",
            };
            return Err(self.error_at(
                "",
                format!("the file must be a mapping of fields (`name: value` lines), got {got}"),
            ));
        }
        self.deserialize_at("", &self.value)
    }

    /// Deserialize a sub-tree found at `base` (a field path, `""` for the root).
    pub fn deserialize_at<T: DeserializeOwned>(
        &self,
        base: &str,
        value: &Value,
    ) -> Result<T, DocError> {
        serde_path_to_error::deserialize(value).map_err(|e| {
            let inner = e.path().to_string();
            let path = join_path(base, if inner == "." { "" } else { &inner });
            self.error_at(&path, humanize(&e.into_inner().to_string()))
        })
    }
}

/// True when a value parsed by serde_json reads the same as the located reader would
/// read it: within the depth and value-count limits, and no integer beyond 64 bits
/// (which serde_json keeps as an integral float of at least 2^53).
fn plain_within(value: &Value, limits: &Limits) -> bool {
    let mut nodes = 0usize;
    let mut stack = vec![(value, 0usize)];
    while let Some((v, depth)) = stack.pop() {
        nodes += 1;
        if nodes > limits.max_nodes || depth > limits.max_depth {
            return false;
        }
        match v {
            Value::Array(items) => stack.extend(items.iter().map(|x| (x, depth + 1))),
            Value::Object(map) => stack.extend(map.values().map(|x| (x, depth + 1))),
            Value::Number(n) => {
                if let Some(f) = n.as_f64().filter(|_| n.is_f64()) {
                    if f.fract() == 0.0 && f.abs() >= 9_007_199_254_740_992.0 {
                        return false;
                    }
                }
            }
            _ => {}
        }
    }
    true
}

fn join_path(base: &str, inner: &str) -> String {
    match (base.is_empty(), inner.is_empty()) {
        (true, _) => inner.to_string(),
        (false, true) => base.to_string(),
        (false, false) if inner.starts_with('[') => format!("{base}{inner}"),
        (false, false) => format!("{base}.{inner}"),
    }
}

/// One open container while the event stream is read.
enum Frame {
    Seq {
        path: String,
        items: Vec<Value>,
        anchor: usize,
    },
    Map {
        path: String,
        map: Map<String, Value>,
        key: Option<String>,
        anchor: usize,
    },
}

/// An anchored value with what repeating it costs: its node count and its depth.
struct Anchored {
    value: Value,
    nodes: usize,
    depth: usize,
}

struct Builder {
    file: String,
    limits: Limits,
    stack: Vec<Frame>,
    /// Nodes seen so far, aliases counted with every node they repeat.
    nodes: usize,
    /// Node count at the start of each open container (its size when it closes).
    starts: Vec<usize>,
    /// Deepest nesting below each open container (for anchors).
    depths: Vec<usize>,
    root: Option<Value>,
    marks: HashMap<String, (usize, usize)>,
    anchors: HashMap<usize, Anchored>,
    error: Option<DocError>,
}

impl Builder {
    fn new(file: &str, limits: Limits) -> Self {
        Builder {
            file: file.to_string(),
            limits,
            stack: Vec::new(),
            nodes: 0,
            starts: Vec::new(),
            depths: Vec::new(),
            root: None,
            marks: HashMap::new(),
            anchors: HashMap::new(),
            error: None,
        }
    }

    /// Count `nodes` more values nested `depth` levels below the current one; false
    /// (and the error recorded) when a limit is exceeded.
    fn account(&mut self, nodes: usize, depth: usize, mark: Marker) -> bool {
        self.nodes = self.nodes.saturating_add(nodes);
        if self.nodes > self.limits.max_nodes {
            let path = self.next_path();
            let max = self.limits.max_nodes;
            self.fail(
                mark,
                &path,
                format!("the document has more than {max} values (YAML aliases repeat every value they name); the limit is {max}"),
            );
            return false;
        }
        let level = self.stack.len() + depth;
        if level > self.limits.max_depth {
            let path = self.next_path();
            let max = self.limits.max_depth;
            self.fail(
                mark,
                &path,
                format!(
                    "lists and mappings are nested more than {max} levels deep; the limit is {max}"
                ),
            );
            return false;
        }
        let n = self.depths.len();
        for (i, d) in self.depths.iter_mut().enumerate() {
            *d = (*d).max(depth + (n - i));
        }
        true
    }

    fn fail(&mut self, mark: Marker, path: &str, message: String) {
        if self.error.is_none() {
            self.error = Some(DocError {
                file: self.file.clone(),
                line: Some(mark.line()),
                column: Some(mark.col() + 1),
                path: path.to_string(),
                message,
            });
        }
    }

    /// Path of the next value to be placed (child of the innermost container).
    fn next_path(&self) -> String {
        match self.stack.last() {
            None => String::new(),
            Some(Frame::Seq { path, items, .. }) => format!("{path}[{}]", items.len()),
            Some(Frame::Map {
                path, key: Some(k), ..
            }) => join_path(path, k),
            Some(Frame::Map { path, .. }) => path.clone(),
        }
    }

    /// Whether the next scalar is a mapping key.
    fn expecting_key(&self) -> bool {
        matches!(self.stack.last(), Some(Frame::Map { key: None, .. }))
    }

    fn place(&mut self, value: Value, mark: Marker) {
        match self.stack.last_mut() {
            None => self.root = Some(value),
            Some(Frame::Seq { items, .. }) => items.push(value),
            Some(Frame::Map { map, key, path, .. }) => {
                if let Some(k) = key.take() {
                    if map.contains_key(&k) {
                        let p = join_path(path, &k);
                        self.fail(mark, &p, format!("duplicate key `{k}`"));
                        return;
                    }
                    map.insert(k, value);
                }
            }
        }
    }

    fn scalar(&mut self, text: String, style: TScalarStyle, anchor: usize, mark: Marker) {
        if self.expecting_key() {
            if let Some(Frame::Map { path, key, .. }) = self.stack.last_mut() {
                let p = join_path(path, &text);
                self.marks.insert(p, (mark.line(), mark.col() + 1));
                *key = Some(text);
            }
            return;
        }
        let path = self.next_path();
        self.marks
            .entry(path.clone())
            .or_insert((mark.line(), mark.col() + 1));
        if !self.account(1, 0, mark) {
            return;
        }
        let value = match resolve_scalar(&text, style) {
            Ok(v) => v,
            Err(msg) => {
                self.fail(mark, &path, msg);
                Value::Null
            }
        };
        if anchor > 0 {
            let a = Anchored {
                value: value.clone(),
                nodes: 1,
                depth: 0,
            };
            self.anchors.insert(anchor, a);
        }
        self.place(value, mark);
    }
}

impl Builder {
    /// A list or mapping starts: one more node, one level deeper.
    fn open(&mut self, mark: Marker) -> bool {
        if !self.account(1, 1, mark) {
            return false;
        }
        self.starts.push(self.nodes - 1);
        self.depths.push(1);
        true
    }

    /// `*name`: a copy of the anchored value, paid for in nodes and depth first.
    fn alias(&mut self, id: usize, mark: Marker) {
        if self.expecting_key() {
            let path = self.next_path();
            self.fail(mark, &path, "aliases cannot be used as mapping keys".into());
            return;
        }
        let (nodes, depth) = match self.anchors.get(&id) {
            Some(a) => (a.nodes, a.depth),
            None => (1, 0),
        };
        if !self.account(nodes, depth, mark) {
            return;
        }
        let value = self
            .anchors
            .get(&id)
            .map_or(Value::Null, |a| a.value.clone());
        self.place(value, mark);
    }
}

impl MarkedEventReceiver for Builder {
    fn on_event(&mut self, ev: Event, mark: Marker) {
        if self.error.is_some() {
            return;
        }
        match ev {
            Event::Scalar(text, style, anchor, _tag) => self.scalar(text, style, anchor, mark),
            Event::SequenceStart(anchor, _) | Event::MappingStart(anchor, _)
                if self.expecting_key() =>
            {
                let _ = anchor;
                let path = self.next_path();
                self.fail(
                    mark,
                    &path,
                    "mapping keys must be plain names, not lists or mappings".into(),
                );
            }
            Event::SequenceStart(anchor, _) => {
                if !self.open(mark) {
                    return;
                }
                let path = self.next_path();
                self.marks
                    .entry(path.clone())
                    .or_insert((mark.line(), mark.col() + 1));
                self.stack.push(Frame::Seq {
                    path,
                    items: Vec::new(),
                    anchor,
                });
            }
            Event::MappingStart(anchor, _) => {
                if !self.open(mark) {
                    return;
                }
                let path = self.next_path();
                self.marks
                    .entry(path.clone())
                    .or_insert((mark.line(), mark.col() + 1));
                self.stack.push(Frame::Map {
                    path,
                    map: Map::new(),
                    key: None,
                    anchor,
                });
            }
            Event::SequenceEnd | Event::MappingEnd => {
                let (value, anchor) = match self.stack.pop() {
                    Some(Frame::Seq { items, anchor, .. }) => (Value::Array(items), anchor),
                    Some(Frame::Map { map, anchor, .. }) => (Value::Object(map), anchor),
                    None => return,
                };
                let nodes = self.nodes - self.starts.pop().unwrap_or(0);
                let depth = self.depths.pop().unwrap_or(1);
                if anchor > 0 {
                    let a = Anchored {
                        value: value.clone(),
                        nodes,
                        depth,
                    };
                    self.anchors.insert(anchor, a);
                }
                self.place(value, mark);
            }
            Event::Alias(id) => self.alias(id, mark),
            Event::DocumentStart if self.root.is_some() => {
                self.fail(
                    mark,
                    "",
                    "a file holds one document; remove the second `---`".into(),
                );
            }
            _ => {}
        }
    }
}

/// YAML 1.2 core schema for plain scalars; quoted scalars are always strings.
/// Non-finite numbers are rejected here, once, for every file format.
fn resolve_scalar(text: &str, style: TScalarStyle) -> Result<Value, String> {
    if style != TScalarStyle::Plain {
        return Ok(Value::String(text.to_string()));
    }
    match text {
        "" | "~" | "null" | "Null" | "NULL" => return Ok(Value::Null),
        "true" | "True" | "TRUE" => return Ok(Value::Bool(true)),
        "false" | "False" | "FALSE" => return Ok(Value::Bool(false)),
        _ => {}
    }
    let lower = text.to_ascii_lowercase();
    if matches!(
        lower.trim_start_matches(['+', '-']),
        ".inf" | ".nan" | "inf" | "nan" | "infinity"
    ) {
        return Err(format!(
            "`{}` is not a finite number; every number must be finite",
            clip(text)
        ));
    }
    if let Ok(i) = text.parse::<i64>() {
        return Ok(Value::Number(Number::from(i)));
    }
    if let Ok(u) = text.parse::<u64>() {
        return Ok(Value::Number(Number::from(u)));
    }
    let looks_numeric =
        text.starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '+' || c == '.');
    if looks_numeric {
        if let Ok(f) = text.parse::<f64>() {
            return match Number::from_f64(f) {
                Some(n) if f.is_finite() => Ok(Value::Number(n)),
                _ => Err(format!(
                    "`{}` is too large: it overflows a double (at most about 1.8e308)",
                    clip(text)
                )),
            };
        }
    }
    Ok(Value::String(text.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Deserialize, Debug)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Row {
        a: f64,
        b: Option<String>,
    }
    #[derive(Deserialize, Debug)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Top {
        name: String,
        rows: Vec<Row>,
    }

    #[test]
    fn generated_json_reads_as_the_located_reader_reads_it() {
        let texts = [
            r#"{"name": "x", "rows": [{"a": 1}, {"a": 2.5, "b": "q"}]}"#,
            r#"{"a": -3, "b": [true, null, 1e-3, "é"], "c": {}}"#,
            r#"[1, 2, 3]"#,
        ];
        for t in texts {
            let fast = Document::parse_generated(t, "g").unwrap();
            assert_eq!(fast.value, Document::parse(t, "g").unwrap().value, "{t}");
            assert!(fast.location("a").is_none()); // machine-written: no positions
        }
        // What serde_json would take differently goes to the located reader's message.
        for (t, needle) in [
            (r#"{"a": NaN}"#, "a"),
            (r#"{"a": 100000000000000000000000000000}"#, "1e+29"),
        ] {
            let fast = Document::parse_generated(t, "g");
            let located = Document::parse(t, "g");
            match (&fast, &located) {
                (Err(f), Err(l)) => assert_eq!(f.to_string(), l.to_string()),
                (Ok(f), Ok(l)) => assert_eq!(f.value, l.value),
                _ => panic!("{t}: fast {fast:?} vs located {located:?}"),
            }
            let shown = match &fast {
                Err(e) => e.to_string(),
                Ok(d) => d.value.to_string(),
            };
            assert!(shown.contains(needle), "{t}: {shown}");
        }
        let deep = format!("{}{}", "[".repeat(200), "]".repeat(200));
        let e = Document::parse_generated(&deep, "g")
            .unwrap_err()
            .to_string();
        assert!(e.contains("nested"), "{e}");
    }

    #[test]
    fn positions_of_fields_are_recorded() {
        let doc =
            Document::parse("name: x\nrows:\n  - {a: 1}\n  - a: 2\n    b: q\n", "t.yaml").unwrap();
        assert_eq!(doc.location("rows[1].b"), Some((5, 5)));
        assert_eq!(doc.location("rows[0].a"), Some((3, 6)));
        let top: Top = doc.deserialize().unwrap();
        assert_eq!(top.rows.len(), 2);
    }

    #[test]
    fn type_error_names_path_line_and_column() {
        let doc = Document::parse("name: x\nrows:\n  - {a: 1}\n  - a: hello\n", "t.yaml").unwrap();
        let err = doc.deserialize::<Top>().unwrap_err();
        assert_eq!(err.path, "rows[1].a");
        assert_eq!(err.line, Some(4));
        assert!(err.to_string().starts_with("t.yaml:4:"), "{err}");
    }

    #[test]
    fn unknown_key_is_reported_with_valid_keys() {
        let doc = Document::parse("name: x\nrows: [{a: 1, c: 2}]\n", "t.yaml").unwrap();
        let err = doc.deserialize::<Top>().unwrap_err();
        assert!(err.message.contains("unknown field `c`"), "{err}");
        assert!(err.message.contains("`a`"), "{err}");
        assert_eq!(err.line, Some(2));
    }

    #[test]
    fn json_is_accepted_with_positions() {
        let doc =
            Document::parse("{\"name\": \"x\",\n \"rows\": [{\"a\": 1.5}]}", "t.json").unwrap();
        let top: Top = doc.deserialize().unwrap();
        assert_eq!(top.rows[0].a, 1.5);
        assert_eq!(doc.location("rows[0].a").map(|l| l.0), Some(2));
    }

    #[test]
    fn non_finite_and_duplicates_and_syntax_are_errors() {
        let e = Document::parse("a: .nan\n", "t.yaml").unwrap_err();
        assert_eq!((e.line, e.path.as_str()), (Some(1), "a"));
        let e = Document::parse("a: 1\na: 2\n", "t.yaml").unwrap_err();
        assert!(e.message.contains("duplicate key"), "{e}");
        let e = Document::parse("a: [1, 2\n", "t.yaml").unwrap_err();
        assert!(e.message.contains("not valid YAML"), "{e}");
        assert!(e.line.is_some());
    }

    fn limits(max_depth: usize, max_nodes: usize) -> Limits {
        Limits {
            max_depth,
            max_nodes,
            ..Limits::default()
        }
    }

    #[test]
    fn alias_bomb_is_refused_in_one_line() {
        let mut text = String::from("a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n");
        for i in 1..10 {
            let prev = format!("*a{}", i - 1);
            let row = vec![prev; 10].join(", ");
            text.push_str(&format!("a{i}: &a{i} [{row}]\n"));
        }
        let e = Document::parse(&text, "bomb.yaml").unwrap_err();
        assert!(e.message.contains("more than 4000000 values"), "{e}");
        assert!(!e.to_string().contains('\n'));
    }

    #[test]
    fn aliases_within_the_limit_are_expanded() {
        let doc = Document::parse("a: &p [1, 2]\nb: *p\nc: [*p, *p]\n", "t.yaml").unwrap();
        assert_eq!(doc.value["c"][1][1], Value::from(2));
        let e = Document::parse_with("a: &p [1, 2]\nb: [*p, *p]\n", "t.yaml", &limits(128, 8))
            .unwrap_err();
        assert_eq!((e.line, e.path.as_str()), (Some(2), "b[1]"));
    }

    #[test]
    fn depth_is_limited_for_yaml_json_and_aliases() {
        let deep = format!("{}1{}", "[".repeat(200_000), "]".repeat(200_000));
        let e = Document::parse(&deep, "deep.json").unwrap_err();
        assert!(
            e.message.contains("nested too deeply; the limit is 128"),
            "{e}"
        );
        let block: String = (0..300)
            .map(|i| format!("{}k{i}:\n", " ".repeat(i)))
            .collect();
        let e = Document::parse(&block, "deep.yaml").unwrap_err();
        assert!(e.message.contains("nested more than 128 levels"), "{e}");
        assert_eq!(e.line, Some(129));
        let ok = format!("{}1{}", "[".repeat(128), "]".repeat(128));
        assert!(Document::parse(&ok, "ok.json").is_ok());
        // an alias of a 3-deep value placed 2 levels down is 5 deep
        let text = "a: &p [[[1]]]\nb: [[*p]]\n";
        assert!(Document::parse_with(text, "t.yaml", &limits(6, 100)).is_ok());
        let e = Document::parse_with(text, "t.yaml", &limits(5, 100)).unwrap_err();
        assert_eq!(e.path, "b[0][0]");
    }

    #[test]
    fn huge_numbers_are_too_large_and_clipped() {
        let big = "9".repeat(400);
        let e = Document::parse(&format!("a: {big}\n"), "t.yaml").unwrap_err();
        assert!(e.message.contains("too large"), "{e}");
        assert!(e.message.len() < 150, "{e}");
        let doc = Document::parse("a: 18446744073709551615\n", "t.yaml").unwrap();
        assert_eq!(doc.value["a"].as_u64(), Some(u64::MAX));
    }

    #[test]
    fn nul_byte_is_not_a_missing_field() {
        let e = Document::parse("name: x\n\0joints: []\n", "t.yaml").unwrap_err();
        assert!(e.message.contains("NUL byte"), "{e}");
        assert_eq!(e.line, Some(2));
    }

    #[test]
    fn serde_messages_have_no_rust_type_names() {
        let e = Document::parse("5", "t.yaml")
            .unwrap()
            .deserialize::<Top>()
            .unwrap_err();
        assert!(e.message.contains("must be a mapping of fields"), "{e}");
        let e = Document::parse("rows: 5\nname: x", "t.yaml")
            .unwrap()
            .deserialize::<Top>()
            .unwrap_err();
        assert!(e.message.contains("expected a list"), "{e}");
        let e = Document::parse("name: [1]\nrows: []", "t.yaml")
            .unwrap()
            .deserialize::<Top>()
            .unwrap_err();
        assert!(!e.message.contains("struct"), "{e}");
    }

    #[test]
    fn quoted_numbers_stay_strings() {
        let doc = Document::parse("a: '12'\nb: 12\nc: 1.5e3\n", "t.yaml").unwrap();
        assert_eq!(doc.value["a"], Value::String("12".into()));
        assert_eq!(doc.value["b"], Value::from(12));
        assert_eq!(doc.value["c"], Value::from(1500.0));
    }
}
