//! The YAML/JSON net format, read through `robocell-doc` so every error names the file,
//! line, column and element.
//!
//! ```yaml
//! name: mutex
//! places:
//!   - {id: idle1, tokens: 1, description: process 1 outside its critical section}
//!   - {id: lock, tokens: 1, capacity: 1}
//! transitions:
//!   - id: enter1
//!     delay: 0.5                 # s, optional
//!     inputs: {idle1: 1, lock: 1}  # F(p, t)
//!     outputs: {crit1: 1}          # H(p, t)
//!     inhibitors: {}               # optional
//!     reads: {}                    # optional
//! arcs:                            # optional, the same arcs as a list
//!   - {from: crit1, to: leave1, weight: 1, kind: normal}
//! ```

use std::path::Path;

use robocell_doc::{DocError, Document};
use serde::Deserialize;
use serde_json::{json, Map, Value};

use crate::error::{PetriError, Result};
use crate::net::{ArcKind, Net, NetBuilder};

/// A net file: places, transitions and optional arcs.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct NetDesc {
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    description: Option<String>,
    places: Vec<PlaceDesc>,
    transitions: Vec<TransitionDesc>,
    #[serde(default)]
    arcs: Vec<ArcDesc>,
}

/// A place: id, optional name and description, initial tokens (integer ≥ 0), optional capacity (integer ≥ 1).
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct PlaceDesc {
    id: String,
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    description: Option<String>,
    #[serde(default)]
    tokens: Option<Value>,
    #[serde(default)]
    capacity: Option<Value>,
}

/// A transition: delay in s, arcs as {place id: weight ≥ 1} maps.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct TransitionDesc {
    id: String,
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    description: Option<String>,
    #[serde(default)]
    delay: Option<f64>,
    #[serde(default)]
    interval: Option<[f64; 2]>,
    #[serde(default)]
    inputs: Map<String, Value>,
    #[serde(default)]
    outputs: Map<String, Value>,
    #[serde(default)]
    inhibitors: Map<String, Value>,
    #[serde(default)]
    reads: Map<String, Value>,
}

/// An arc from a place to a transition or back; kind normal, inhibitor or read.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct ArcDesc {
    from: String,
    to: String,
    #[serde(default)]
    weight: Option<Value>,
    #[serde(default)]
    kind: Option<String>,
}

/// A non-negative integer from a document value, or an error naming what it is.
fn count(doc: &Document, path: &str, v: &Value, what: &str, min: u64) -> Result<u32> {
    let bad = |msg: String| PetriError::Doc(doc.error_at(path, msg));
    match v {
        Value::Number(n) => {
            if let Some(i) = n.as_u64() {
                if i < min {
                    return Err(bad(format!("{what} {i}; {what}s must be integers ≥ {min}")));
                }
                u32::try_from(i)
                    .map_err(|_| bad(format!("{what} {i} is too large (max {})", u32::MAX)))
            } else if let Some(i) = n.as_i64() {
                Err(bad(format!(
                    "{what} {i} is negative; {what}s must be integers ≥ {min}"
                )))
            } else if n
                .as_f64()
                .is_some_and(|f| f.fract() == 0.0 && f.abs() >= 2f64.powi(63))
            {
                Err(bad(format!("{what} {n} is too large (max {})", u32::MAX)))
            } else {
                Err(bad(format!(
                    "{what} {n} is not an integer; {what}s are whole numbers"
                )))
            }
        }
        other => Err(bad(format!(
            "{what} must be an integer ≥ {min}, found {}",
            short(other)
        ))),
    }
}

fn short(v: &Value) -> String {
    match v {
        Value::String(s) => format!("the string \"{s}\""),
        Value::Null => "nothing".into(),
        other => other.to_string(),
    }
}

fn model_at(doc: &Document, path: &str, e: PetriError) -> PetriError {
    match e {
        PetriError::Model(msg) => PetriError::Doc(doc.error_at(path, msg)),
        other => other,
    }
}

/// Build a net from a parsed YAML/JSON document.
pub fn from_document(doc: &Document) -> Result<Net> {
    let d: NetDesc = doc.deserialize()?;
    let name = d.name.clone().unwrap_or_else(|| {
        Path::new(&doc.file)
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default()
    });
    let mut b = NetBuilder::new(name);
    if let Some(desc) = &d.description {
        b.describe(desc.clone());
    }
    for (i, p) in d.places.iter().enumerate() {
        let base = format!("places[{i}]");
        let tokens = match &p.tokens {
            None => 0,
            Some(v) => count(doc, &format!("{base}.tokens"), v, "token count", 0)?,
        };
        let cap = match &p.capacity {
            None | Some(Value::Null) => None,
            Some(v) => Some(count(doc, &format!("{base}.capacity"), v, "capacity", 1)?),
        };
        let idx = b
            .place(&p.id, tokens)
            .map_err(|e| model_at(doc, &format!("{base}.id"), e))?;
        b.place_info(idx, p.name.as_deref(), p.description.as_deref(), cap)
            .map_err(|e| model_at(doc, &base, e))?;
    }
    for (i, t) in d.transitions.iter().enumerate() {
        let base = format!("transitions[{i}]");
        let delay = t.delay.unwrap_or(0.0);
        if !(delay.is_finite() && delay >= 0.0) {
            return Err(PetriError::Doc(doc.error_at(
                &format!("{base}.delay"),
                format!(
                    "transition `{}`: delay {delay} s must be finite and ≥ 0",
                    robocell_doc::clip(&t.id)
                ),
            )));
        }
        let idx = b
            .transition(&t.id, delay)
            .map_err(|e| model_at(doc, &format!("{base}.id"), e))?;
        b.transition_info(
            idx,
            t.name.as_deref(),
            t.description.as_deref(),
            t.interval.map(|[a, c]| (a, c)),
        )
        .map_err(|e| model_at(doc, &format!("{base}.interval"), e))?;
    }
    for (i, t) in d.transitions.iter().enumerate() {
        let base = format!("transitions[{i}]");
        let groups: [(&str, &Map<String, Value>, bool, ArcKind); 4] = [
            ("inputs", &t.inputs, true, ArcKind::Normal),
            ("outputs", &t.outputs, false, ArcKind::Normal),
            ("inhibitors", &t.inhibitors, true, ArcKind::Inhibitor),
            ("reads", &t.reads, true, ArcKind::Read),
        ];
        for (field, map, into_t, kind) in groups {
            for (pid, wv) in map {
                let path = format!("{base}.{field}.{pid}");
                let w = count(doc, &path, wv, "arc weight", 1)?;
                if b.place_index(pid).is_none() {
                    let msg = format!("unknown place `{pid}` in {field} of transition `{}`", t.id);
                    return Err(PetriError::Doc(doc.error_at(&path, msg)));
                }
                let (from, to) = if into_t {
                    (pid.as_str(), t.id.as_str())
                } else {
                    (t.id.as_str(), pid.as_str())
                };
                b.arc(from, to, w, kind)
                    .map_err(|e| model_at(doc, &path, e))?;
            }
        }
    }
    for (i, a) in d.arcs.iter().enumerate() {
        let base = format!("arcs[{i}]");
        let w = match &a.weight {
            None => 1,
            Some(v) => count(doc, &format!("{base}.weight"), v, "arc weight", 1)?,
        };
        let kind = match a.kind.as_deref() {
            None | Some("normal") => ArcKind::Normal,
            Some("inhibitor") => ArcKind::Inhibitor,
            Some("read") | Some("test") => ArcKind::Read,
            Some(k) => {
                return Err(PetriError::Doc(doc.error_at(
                    &format!("{base}.kind"),
                    format!("unknown arc kind `{k}`; expected normal, inhibitor or read"),
                )))
            }
        };
        b.arc(&a.from, &a.to, w, kind)
            .map_err(|e| model_at(doc, &base, e))?;
    }
    b.build().map_err(|e| model_at(doc, "", e))
}

/// Parse YAML or JSON text (`file` names it in messages).
pub fn parse(text: &str, file: &str) -> Result<Net> {
    from_document(&Document::parse(text, file)?)
}

/// Read a `.yaml`, `.yml` or `.json` net file.
pub fn read(path: &Path) -> Result<Net> {
    from_document(&Document::read(path)?)
}

/// The net as a JSON value in the format above (round-trips through [`from_document`]).
pub fn to_value(net: &Net) -> Value {
    let places: Vec<Value> = net
        .places
        .iter()
        .map(|p| {
            let mut o = Map::new();
            o.insert("id".into(), json!(p.id));
            if p.name != p.id {
                o.insert("name".into(), json!(p.name));
            }
            if !p.description.is_empty() {
                o.insert("description".into(), json!(p.description));
            }
            o.insert("tokens".into(), json!(p.initial));
            if let Some(c) = p.capacity {
                o.insert("capacity".into(), json!(c));
            }
            Value::Object(o)
        })
        .collect();
    let arcs = |list: &Vec<(usize, u32)>| -> Value {
        let mut m = Map::new();
        for &(p, w) in list {
            m.insert(net.places[p].id.clone(), json!(w));
        }
        Value::Object(m)
    };
    let transitions: Vec<Value> = net
        .transitions
        .iter()
        .map(|t| {
            let mut o = Map::new();
            o.insert("id".into(), json!(t.id));
            if t.name != t.id {
                o.insert("name".into(), json!(t.name));
            }
            if !t.description.is_empty() {
                o.insert("description".into(), json!(t.description));
            }
            if t.delay != 0.0 {
                o.insert("delay".into(), json!(t.delay));
            }
            if let Some((a, c)) = t.interval {
                o.insert("interval".into(), json!([a, c]));
            }
            o.insert("inputs".into(), arcs(&t.inputs));
            o.insert("outputs".into(), arcs(&t.outputs));
            if !t.inhibitors.is_empty() {
                o.insert("inhibitors".into(), arcs(&t.inhibitors));
            }
            if !t.reads.is_empty() {
                o.insert("reads".into(), arcs(&t.reads));
            }
            Value::Object(o)
        })
        .collect();
    let mut o = Map::new();
    o.insert("name".into(), json!(net.name));
    if !net.description.is_empty() {
        o.insert("description".into(), json!(net.description));
    }
    o.insert("places".into(), Value::Array(places));
    o.insert("transitions".into(), Value::Array(transitions));
    Value::Object(o)
}

/// JSON Schema of the net file (generated from the description types).
pub fn net_schema() -> String {
    let s = schemars::schema_for!(NetDesc);
    serde_json::to_string_pretty(&s).unwrap_or_default()
}

/// Helper for callers that hold a [`DocError`].
pub fn doc_error(e: DocError) -> PetriError {
    PetriError::Doc(e)
}
