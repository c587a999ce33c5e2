//! PNML (ISO/IEC 15909-2) place/transition nets: import and export.
//!
//! Read: `<pnml><net><page>…` with `<place>`, `<transition>`, `<arc>` at any page
//! depth (pages are flattened; `<referencePlace>`/`<referenceTransition>` nodes are
//! resolved to the node they reference). Dialects handled:
//! - ISO/MCC/TAPAAL: labels as `<text>` (`<initialMarking><text>3</text>`,
//!   `<inscription><text>2</text>`);
//! - PIPE: labels as `<value>` with an optional token class (`<value>Default,3</value>`,
//!   several classes are summed), `<capacity><value>0</value>` (0 = unbounded) and
//!   `<type value="inhibitor"/>` on arcs (also TAPAAL's `tapnInhibitor`).
//!
//! Names come from `<name><text>`/`<name><value>`; a robocell `<toolspecific>` block
//! carries delay, interval, description and read arcs so export → import is lossless.
//! Errors carry the file, the line and column of the element and name it.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::Path;

use robocell_doc::DocError;

use crate::error::{PetriError, Result};
use crate::net::{ArcKind, Net, NetBuilder};

const TOOL: &str = "robocell";

fn err(
    file: &str,
    doc: &roxmltree::Document,
    node: roxmltree::Node,
    what: String,
    msg: String,
) -> PetriError {
    let pos = doc.text_pos_at(node.range().start);
    PetriError::Doc(DocError {
        file: file.to_string(),
        line: Some(pos.row as usize),
        column: Some(pos.col as usize),
        path: what,
        message: msg,
    })
}

/// A builder's model error, located at the PNML element it came from; other errors pass.
fn located(
    file: &str,
    doc: &roxmltree::Document,
    node: roxmltree::Node,
    what: &str,
    e: PetriError,
) -> PetriError {
    match e {
        PetriError::Model(m) => err(file, doc, node, what.to_string(), m),
        o => o,
    }
}

/// The `<description>` text of robocell's toolspecific block, if any.
fn tool_description(tool: Option<roxmltree::Node>) -> Option<String> {
    tool.and_then(|t| child(t, "description"))
        .and_then(|d| d.text())
        .map(str::to_string)
}

fn child<'a, 'i>(n: roxmltree::Node<'a, 'i>, name: &str) -> Option<roxmltree::Node<'a, 'i>> {
    n.children()
        .find(|c| c.is_element() && c.tag_name().name() == name)
}

/// Text of a label: `<label><text>…</text></label>` or PIPE's `<label><value>…</value>`.
fn label_text(n: roxmltree::Node, name: &str) -> Option<(String, roxmltree::NodeId)> {
    let l = child(n, name)?;
    let t = child(l, "text").or_else(|| child(l, "value"))?;
    Some((t.text().unwrap_or("").trim().to_string(), t.id()))
}

/// Parse a count: `3`, PIPE's `Default,3` or `Default,1,red,2` (summed).
fn parse_count(s: &str) -> std::result::Result<u64, String> {
    let s = s.trim();
    if s.is_empty() {
        return Ok(0);
    }
    if s.contains(',') {
        let parts: Vec<&str> = s.split(',').map(str::trim).collect();
        let mut total = 0u64;
        for pair in parts.chunks(2) {
            let v = pair.get(1).copied().unwrap_or(pair[0]);
            total = total.checked_add(parse_count(v)?).ok_or_else(|| {
                format!(
                    "`{}` adds up to more than {} tokens",
                    robocell_doc::clip(s),
                    u64::MAX
                )
            })?;
        }
        return Ok(total);
    }
    s.parse::<u64>().map_err(|_| {
        if s.bytes().all(|c| c.is_ascii_digit()) {
            format!(
                "`{}` is too large (at most {})",
                robocell_doc::clip(s),
                u64::MAX
            )
        } else if s.parse::<f64>().is_ok() || s.starts_with('-') {
            format!("`{}` is not a non-negative integer", robocell_doc::clip(s))
        } else {
            format!("`{}` is not a number", robocell_doc::clip(s))
        }
    })
}

/// Parse PNML text (`file` names it in messages).
pub fn parse(text: &str, file: &str) -> Result<Net> {
    // Bounded like every robocell file (docs/limits.md): depth scanned first (the tree
    // builder recurses), a node budget, and no DTD (so no entity expansion, no XXE).
    let limits = robocell_doc::DEFAULT_LIMITS;
    robocell_doc::check_no_nul(text, file)?;
    robocell_doc::check_xml_depth(text, file, &limits)?;
    let options = roxmltree::ParsingOptions {
        allow_dtd: false,
        nodes_limit: u32::try_from(limits.max_nodes).unwrap_or(u32::MAX),
    };
    let doc = roxmltree::Document::parse_with_options(text, options).map_err(|e| {
        let p = e.pos();
        PetriError::Doc(DocError {
            file: file.to_string(),
            line: Some(p.row as usize),
            column: Some(p.col as usize),
            path: String::new(),
            message: match e {
                roxmltree::Error::DtdDetected => {
                    "a DOCTYPE is not allowed in a PNML file (DTDs and entities are refused)".into()
                }
                e => format!(
                    "not well-formed XML: {}",
                    robocell_doc::clip_quoted(&e.to_string())
                ),
            },
        })
    })?;
    let root = doc.root_element();
    if root.tag_name().name() != "pnml" {
        return Err(err(
            file,
            &doc,
            root,
            String::new(),
            format!(
                "root element is <{}>, expected <pnml>",
                root.tag_name().name()
            ),
        ));
    }
    let Some(net_node) = child(root, "net") else {
        return Err(err(
            file,
            &doc,
            root,
            String::new(),
            "no <net> element inside <pnml>".into(),
        ));
    };
    let name = label_text(net_node, "name")
        .map(|t| t.0)
        .or_else(|| net_node.attribute("id").map(str::to_string))
        .unwrap_or_else(|| "net".into());
    let mut places = Vec::new();
    let mut transitions = Vec::new();
    let mut arcs = Vec::new();
    let mut refs: HashMap<String, (String, roxmltree::Node)> = HashMap::new();
    for n in net_node.descendants().filter(|n| n.is_element()) {
        match n.tag_name().name() {
            "place" => places.push(n),
            "transition" => transitions.push(n),
            "arc" => arcs.push(n),
            "referencePlace" | "referenceTransition" => {
                if let (Some(id), Some(r)) = (n.attribute("id"), n.attribute("ref")) {
                    refs.insert(id.to_string(), (r.to_string(), n));
                }
            }
            _ => {}
        }
    }
    let mut b = NetBuilder::new(name);
    if let Some(d) = tool_block(net_node)
        .and_then(|t| child(t, "description"))
        .and_then(|d| d.text())
    {
        b.describe(d);
    }
    let id_of = |n: roxmltree::Node, kind: &str| -> Result<String> {
        n.attribute("id").map(str::to_string).ok_or_else(|| {
            err(
                file,
                &doc,
                n,
                format!("<{kind}>"),
                format!("<{kind}> without an id attribute"),
            )
        })
    };
    for &p in &places {
        let id = id_of(p, "place")?;
        let what = format!("place `{id}`");
        let tokens = match label_text(p, "initialMarking") {
            None => 0,
            Some((s, nid)) => {
                let node = doc.get_node(nid).unwrap_or(p);
                let v = parse_count(&s).map_err(|m| {
                    err(
                        file,
                        &doc,
                        node,
                        what.clone(),
                        format!("initial marking {m}; token counts are integers ≥ 0"),
                    )
                })?;
                u32::try_from(v).map_err(|_| {
                    err(
                        file,
                        &doc,
                        node,
                        what.clone(),
                        format!("initial marking {v} is too large"),
                    )
                })?
            }
        };
        let idx = b
            .place(&id, tokens)
            .map_err(|e| located(file, &doc, p, &what, e))?;
        let cap = match label_text(p, "capacity") {
            None => None,
            Some((s, _)) => {
                let v = parse_count(&s)
                    .map_err(|m| err(file, &doc, p, what.clone(), format!("capacity {m}")))?;
                if v == 0 {
                    None
                } else {
                    Some(u32::try_from(v).unwrap_or(u32::MAX))
                }
            }
        };
        let tool = tool_block(p);
        let nm = label_text(p, "name").map(|t| t.0);
        let desc = tool_description(tool);
        b.place_info(idx, nm.as_deref(), desc.as_deref(), cap)
            .map_err(|e| located(file, &doc, p, &what, e))?;
    }
    for &t in &transitions {
        let id = id_of(t, "transition")?;
        let what = format!("transition `{id}`");
        let tool = tool_block(t);
        let num = |tag: &str| -> Result<Option<f64>> {
            match tool.and_then(|x| child(x, tag)).and_then(|d| d.text()) {
                None => Ok(None),
                Some(s) => s.trim().parse::<f64>().map(Some).map_err(|_| {
                    err(
                        file,
                        &doc,
                        t,
                        what.clone(),
                        format!("{tag} `{s}` is not a number"),
                    )
                }),
            }
        };
        let delay = num("delay")?.unwrap_or(0.0);
        let idx = b
            .transition(&id, delay)
            .map_err(|e| located(file, &doc, t, &what, e))?;
        let interval = match (num("min_delay")?, num("max_delay")?) {
            (Some(a), Some(c)) => Some((a, c)),
            _ => None,
        };
        let nm = label_text(t, "name").map(|x| x.0);
        let desc = tool_description(tool);
        b.transition_info(idx, nm.as_deref(), desc.as_deref(), interval)
            .map_err(|e| located(file, &doc, t, &what, e))?;
    }
    for &a in &arcs {
        let aid = a.attribute("id").unwrap_or("?").to_string();
        let what = format!("arc `{aid}`");
        let resolve = |s: &str| refs.get(s).map_or(s.to_string(), |r| r.0.clone());
        let (Some(src), Some(dst)) = (a.attribute("source"), a.attribute("target")) else {
            return Err(err(
                file,
                &doc,
                a,
                what,
                "an arc needs source and target attributes".into(),
            ));
        };
        let (src, dst) = (resolve(src), resolve(dst));
        let w = match label_text(a, "inscription") {
            None => 1,
            Some((s, nid)) => {
                let node = doc.get_node(nid).unwrap_or(a);
                let v = parse_count(&s).map_err(|m| {
                    err(
                        file,
                        &doc,
                        node,
                        what.clone(),
                        format!("weight {m}; arc weights are integers ≥ 1"),
                    )
                })?;
                if v == 0 {
                    return Err(err(
                        file,
                        &doc,
                        node,
                        what.clone(),
                        "weight 0; arc weights are integers ≥ 1".into(),
                    ));
                }
                u32::try_from(v).map_err(|_| {
                    err(
                        file,
                        &doc,
                        node,
                        what.clone(),
                        format!("weight {v} is too large"),
                    )
                })?
            }
        };
        let ty = child(a, "type")
            .and_then(|t| t.attribute("value").map(str::to_string))
            .or_else(|| {
                tool_block(a)
                    .and_then(|t| child(t, "kind"))
                    .and_then(|k| k.text())
                    .map(str::to_string)
            })
            .unwrap_or_default()
            .to_lowercase();
        let kind = if ty.contains("inhibitor") {
            ArcKind::Inhibitor
        } else if ty == "read" || ty == "test" {
            ArcKind::Read
        } else if ty.is_empty() || ty == "normal" || ty == "timed" {
            ArcKind::Normal
        } else {
            return Err(err(
                file,
                &doc,
                a,
                what,
                format!("arc type `{ty}` is not supported (normal, inhibitor, read)"),
            ));
        };
        b.arc(&src, &dst, w, kind)
            .map_err(|e| located(file, &doc, a, &what, e))?;
    }
    b.build().map_err(|e| match e {
        PetriError::Model(m) => err(file, &doc, net_node, "net".into(), m),
        o => o,
    })
}

fn tool_block<'a, 'i>(n: roxmltree::Node<'a, 'i>) -> Option<roxmltree::Node<'a, 'i>> {
    n.children().find(|c| {
        c.is_element() && c.tag_name().name() == "toolspecific" && c.attribute("tool") == Some(TOOL)
    })
}

/// Read a `.pnml` file.
pub fn read(path: &Path) -> Result<Net> {
    let name = path.display().to_string();
    let text = robocell_doc::read_text(path, &robocell_doc::DEFAULT_LIMITS)?;
    parse(&text, &name)
}

fn xml(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// PNML text of the net (ISO/IEC 15909-2 P/T net; robocell extras in `<toolspecific>`).
pub fn write(net: &Net) -> String {
    let mut s = String::new();
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str("<pnml xmlns=\"http://www.pnml.org/version-2009/grammar/pnml\">\n");
    let _ = writeln!(
        s,
        "  <net id=\"{}\" type=\"http://www.pnml.org/version-2009/grammar/ptnet\">",
        xml(&net.name)
    );
    let _ = writeln!(s, "    <name><text>{}</text></name>", xml(&net.name));
    if !net.description.is_empty() {
        let _ = writeln!(
            s,
            "    <toolspecific tool=\"{TOOL}\" version=\"1\"><description>{}</description></toolspecific>",
            xml(&net.description)
        );
    }
    s.push_str("    <page id=\"page0\">\n");
    for p in &net.places {
        let _ = writeln!(s, "      <place id=\"{}\">", xml(&p.id));
        let _ = writeln!(s, "        <name><text>{}</text></name>", xml(&p.name));
        if p.initial > 0 {
            let _ = writeln!(
                s,
                "        <initialMarking><text>{}</text></initialMarking>",
                p.initial
            );
        }
        if p.capacity.is_some() || !p.description.is_empty() {
            let _ = writeln!(s, "        <toolspecific tool=\"{TOOL}\" version=\"1\">");
            if !p.description.is_empty() {
                let _ = writeln!(
                    s,
                    "          <description>{}</description>",
                    xml(&p.description)
                );
            }
            s.push_str("        </toolspecific>\n");
        }
        if let Some(c) = p.capacity {
            let _ = writeln!(s, "        <capacity><value>{c}</value></capacity>");
        }
        s.push_str("      </place>\n");
    }
    for t in &net.transitions {
        let _ = writeln!(s, "      <transition id=\"{}\">", xml(&t.id));
        let _ = writeln!(s, "        <name><text>{}</text></name>", xml(&t.name));
        let _ = writeln!(s, "        <toolspecific tool=\"{TOOL}\" version=\"1\">");
        let _ = writeln!(s, "          <delay>{:?}</delay>", t.delay);
        if let Some((a, c)) = t.interval {
            let _ = writeln!(
                s,
                "          <min_delay>{a:?}</min_delay>\n          <max_delay>{c:?}</max_delay>"
            );
        }
        if !t.description.is_empty() {
            let _ = writeln!(
                s,
                "          <description>{}</description>",
                xml(&t.description)
            );
        }
        s.push_str("        </toolspecific>\n      </transition>\n");
    }
    let mut k = 0;
    for t in &net.transitions {
        let groups: [(&Vec<(usize, u32)>, bool, &str); 4] = [
            (&t.inputs, true, "normal"),
            (&t.outputs, false, "normal"),
            (&t.inhibitors, true, "inhibitor"),
            (&t.reads, true, "read"),
        ];
        for (list, into_t, kind) in groups {
            for &(p, w) in list {
                let (src, dst) = if into_t {
                    (&net.places[p].id, &t.id)
                } else {
                    (&t.id, &net.places[p].id)
                };
                let _ = writeln!(
                    s,
                    "      <arc id=\"a{k}\" source=\"{}\" target=\"{}\">",
                    xml(src),
                    xml(dst)
                );
                k += 1;
                if w != 1 {
                    let _ = writeln!(s, "        <inscription><text>{w}</text></inscription>");
                }
                match kind {
                    "inhibitor" => s.push_str("        <type value=\"inhibitor\"/>\n"),
                    "read" => s.push_str("        <type value=\"read\"/>\n"),
                    _ => {}
                }
                s.push_str("      </arc>\n");
            }
        }
    }
    s.push_str("    </page>\n  </net>\n</pnml>\n");
    s
}

/// Read a net from `.pnml`, `.yaml`, `.yml` or `.json` by extension.
pub fn read_any(path: &Path) -> Result<Net> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_lowercase)
        .as_deref()
    {
        Some("pnml") | Some("xml") => read(path),
        Some("yaml") | Some("yml") | Some("json") => crate::description::read(path),
        _ => Err(PetriError::Doc(DocError::file(
            path.display().to_string(),
            "unknown net file extension; expected .pnml, .yaml, .yml or .json",
        ))),
    }
}
