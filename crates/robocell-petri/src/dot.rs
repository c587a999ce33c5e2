//! The net itself as Graphviz DOT: every element the model has, so a drawing made
//! from it is the net that was analysed.
//!
//! Places are circles labelled `id` and their μ0 tokens (`cap = k` when the place has
//! a capacity), transitions boxes; arcs carry their weight (`label` when above 1) and
//! their kind in the standard attributes — normal arcs are plain arrows, read (test)
//! arcs dashed with no arrow head (`dir=none`), inhibitor arcs end in a circle
//! (`arrowhead=odot`). The attributes `weight`, `kind`, `tokens` and `capacity` repeat
//! the values in machine-readable form (Graphviz ignores attributes it does not know
//! for drawing, and `weight` only changes the layout), so the file can be read back.

use std::fmt::Write as _;

use crate::net::Net;

fn quote(s: &str) -> String {
    format!("\"{}\"", s.replace('\\', "\\\\").replace('"', "\\\""))
}

/// Graphviz DOT text of the net (places, transitions, normal, read and inhibitor arcs,
/// weights, μ0 and capacities).
pub fn net_to_dot(net: &Net) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "digraph {} {{", quote(&net.name));
    s.push_str("  rankdir=LR;\n");
    for p in &net.places {
        let cap = p
            .capacity
            .map(|c| format!("\\ncap = {c}"))
            .unwrap_or_default();
        let extra = p
            .capacity
            .map(|c| format!(", capacity={c}"))
            .unwrap_or_default();
        let _ = writeln!(
            s,
            "  {} [shape=circle, label=\"{}\\n{}{}\", tokens={}{}];",
            quote(&format!("p:{}", p.id)),
            p.id.replace('\\', "\\\\").replace('"', "\\\""),
            p.initial,
            cap,
            p.initial,
            extra
        );
    }
    for t in &net.transitions {
        let _ = writeln!(
            s,
            "  {} [shape=box, label={}];",
            quote(&format!("t:{}", t.id)),
            quote(&t.id)
        );
    }
    for t in &net.transitions {
        let tn = quote(&format!("t:{}", t.id));
        let arcs = [
            (&t.inputs, "normal", ""),
            (&t.reads, "read", ", style=dashed, dir=none"),
            (&t.inhibitors, "inhibitor", ", arrowhead=odot"),
        ];
        for (list, kind, style) in arcs {
            for &(p, w) in list.iter() {
                let pn = quote(&format!("p:{}", net.places[p].id));
                let label = if w != 1 {
                    format!(", label=\"{w}\"")
                } else {
                    String::new()
                };
                let _ = writeln!(s, "  {pn} -> {tn} [kind={kind}, weight={w}{label}{style}];");
            }
        }
        for &(p, w) in &t.outputs {
            let pn = quote(&format!("p:{}", net.places[p].id));
            let label = if w != 1 {
                format!(", label=\"{w}\"")
            } else {
                String::new()
            };
            let _ = writeln!(s, "  {tn} -> {pn} [kind=normal, weight={w}{label}];");
        }
    }
    s.push_str("}\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::net::{ArcKind, NetBuilder};

    #[test]
    fn every_arc_kind_and_capacity_is_written() {
        let mut b = NetBuilder::new("n");
        b.place("a", 1).unwrap();
        let pb = b.place("b", 0).unwrap();
        b.place_info(pb, None, None, Some(2)).unwrap();
        b.place("r", 1).unwrap();
        b.place("z", 0).unwrap();
        b.transition("t", 0.0).unwrap();
        b.arc("a", "t", 1, ArcKind::Normal).unwrap();
        b.arc("t", "b", 2, ArcKind::Normal).unwrap();
        b.arc("r", "t", 1, ArcKind::Read).unwrap();
        b.arc("z", "t", 1, ArcKind::Inhibitor).unwrap();
        let d = net_to_dot(&b.build().unwrap());
        assert!(
            d.contains("\"p:b\" [shape=circle, label=\"b\\n0\\ncap = 2\", tokens=0, capacity=2];")
        );
        assert!(d.contains("\"t:t\" -> \"p:b\" [kind=normal, weight=2, label=\"2\"];"));
        assert!(d.contains("\"p:z\" -> \"t:t\" [kind=inhibitor, weight=1, arrowhead=odot];"));
        assert!(d.contains("\"p:a\" -> \"t:t\" [kind=normal, weight=1];"));
        assert!(d.contains("\"p:r\" -> \"t:t\" [kind=read, weight=1, style=dashed, dir=none];"));
    }
}
