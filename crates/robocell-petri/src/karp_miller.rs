//! Karp–Miller coverability graph (Karp & Miller 1969; Finkel's merging of equal nodes).
//!
//! Markings over ℕ ∪ {ω}. From a node with marking m, firing t gives m'; if some
//! ancestor a on the tree path satisfies a ≤ m', a ≠ m', every place with a(p) < m'(p)
//! is set to ω (the path a → m' can be pumped). Nodes with a marking seen before are
//! merged into the first one (a coverability graph, not a minimal coverability set).
//! A place is bounded iff no node gives it ω; the pumping sequence of an unbounded
//! place is the firing sequence from the ancestor a to the accelerated node, and its
//! prefix reaches a from μ0. Inhibitor arcs make coverability undecidable in general:
//! nets with them are refused.

use std::collections::HashMap;

use crate::deadline::Deadline;
use crate::error::{PetriError, Result};
use crate::net::Net;

/// ω: unboundedly many tokens.
pub const OMEGA: u32 = u32::MAX;

/// Why a place is unbounded: fire `prefix` from μ0, then `pump` repeatedly.
#[derive(Debug, Clone, PartialEq)]
pub struct Pumping {
    /// Place index.
    pub place: usize,
    /// Transitions from μ0 to the marking a where pumping starts.
    pub prefix: Vec<usize>,
    /// Transitions of the loop a → a' ≥ a with a'(place) > a(place).
    pub pump: Vec<usize>,
}

/// The coverability graph.
#[derive(Debug, Clone, PartialEq)]
pub struct Coverability {
    /// Markings with ω = [`OMEGA`].
    pub markings: Vec<Vec<u32>>,
    /// Edges (source, transition, target).
    pub edges: Vec<(usize, usize, usize)>,
    /// Bound per place, `None` where unbounded.
    pub bounds: Vec<Option<u32>>,
    /// One pumping witness per unbounded place.
    pub pumping: Vec<Pumping>,
    /// False when `max_nodes` stopped the construction.
    pub complete: bool,
}

impl Coverability {
    /// Every place bounded.
    pub fn bounded(&self) -> bool {
        self.bounds.iter().all(|b| b.is_some())
    }
}

fn enabled(net: &Net, m: &[u32], t: usize) -> bool {
    let tr = &net.transitions[t];
    tr.inputs
        .iter()
        .chain(tr.reads.iter())
        .all(|&(p, w)| m[p] == OMEGA || m[p] >= w)
        && tr
            .outputs
            .iter()
            .all(|&(p, w)| match net.places[p].capacity {
                None => true,
                Some(cap) => {
                    let c = tr.inputs.iter().find(|e| e.0 == p).map_or(0, |e| e.1);
                    m[p] != OMEGA && u64::from(m[p] - c.min(m[p])) + u64::from(w) <= u64::from(cap)
                }
            })
}

fn fire(net: &Net, m: &[u32], t: usize) -> Vec<u32> {
    let mut n = m.to_vec();
    for &(p, w) in &net.transitions[t].inputs {
        if n[p] != OMEGA {
            n[p] -= w;
        }
    }
    for &(p, w) in &net.transitions[t].outputs {
        if n[p] != OMEGA {
            n[p] = n[p].saturating_add(w).min(OMEGA - 1);
        }
    }
    n
}

/// Build the coverability graph, at most `max_nodes` nodes.
pub fn coverability(net: &Net, max_nodes: usize) -> Result<Coverability> {
    coverability_within(net, max_nodes, &Deadline::none())
}

/// [`coverability`] within a deadline (incomplete when it passes first).
pub fn coverability_within(
    net: &Net,
    max_nodes: usize,
    deadline: &Deadline,
) -> Result<Coverability> {
    if net.transitions.iter().any(|t| !t.inhibitors.is_empty()) {
        return Err(PetriError::Input(
            "Karp–Miller coverability does not apply to nets with inhibitor arcs".into(),
        ));
    }
    let np = net.places.len();
    let m0 = net.initial_marking();
    let mut markings = vec![m0.clone()];
    let mut parent: Vec<Option<(usize, usize)>> = vec![None];
    let mut seen: HashMap<Vec<u32>, usize> = HashMap::new();
    seen.insert(m0, 0);
    let mut edges = Vec::new();
    let mut pumping: Vec<Pumping> = Vec::new();
    let mut stack = vec![0usize];
    let mut complete = true;
    let path_of = |parent: &Vec<Option<(usize, usize)>>, mut k: usize| -> Vec<(usize, usize)> {
        // (node, transition into it), root first, excluding the root's entry.
        let mut v = Vec::new();
        while let Some((p, t)) = parent[k] {
            v.push((k, t));
            k = p;
        }
        v.reverse();
        v
    };
    let mut work = 0usize;
    'work: while let Some(s) = stack.pop() {
        work += 1;
        // A node costs a walk over its ancestors: read the clock often.
        if work & 63 == 0 && deadline.expired() {
            complete = false;
            break 'work;
        }
        let cur = markings[s].clone();
        // Ancestors of the new nodes: s and its tree ancestors, root included.
        let path = path_of(&parent, s);
        let mut ancestors: Vec<usize> = vec![0];
        ancestors.extend(path.iter().map(|e| e.0));
        for t in 0..net.transitions.len() {
            if !enabled(net, &cur, t) {
                continue;
            }
            let mut next = fire(net, &cur, t);
            for (ai, &a) in ancestors.iter().enumerate() {
                let am = &markings[a];
                let covers = (0..np).all(|p| next[p] == OMEGA || am[p] <= next[p]);
                if covers && *am != next {
                    for p in 0..np {
                        if am[p] != OMEGA && next[p] != OMEGA && am[p] < next[p] {
                            next[p] = OMEGA;
                            if !pumping.iter().any(|w| w.place == p) {
                                let seq: Vec<usize> = path.iter().map(|e| e.1).collect();
                                pumping.push(Pumping {
                                    place: p,
                                    prefix: seq[..ai].to_vec(),
                                    pump: seq[ai..].iter().copied().chain([t]).collect(),
                                });
                            }
                        }
                    }
                }
            }
            let target = match seen.get(&next) {
                Some(&k) => k,
                None => {
                    if markings.len() >= max_nodes {
                        complete = false;
                        break 'work;
                    }
                    let k = markings.len();
                    markings.push(next.clone());
                    parent.push(Some((s, t)));
                    seen.insert(next, k);
                    stack.push(k);
                    k
                }
            };
            edges.push((s, t, target));
        }
    }
    let bounds = (0..np)
        .map(|p| {
            if markings.iter().any(|m| m[p] == OMEGA) {
                None
            } else {
                markings.iter().map(|m| m[p]).max()
            }
        })
        .collect();
    pumping.sort_by_key(|w| w.place);
    Ok(Coverability {
        markings,
        edges,
        bounds,
        pumping,
        complete,
    })
}
