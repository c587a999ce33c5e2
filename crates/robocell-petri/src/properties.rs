//! Behavioural properties read off a reachability graph, each with a witness.
//!
//! - dead markings (deadlocks): expanded states without successors, with the shortest
//!   firing sequence from μ0 (breadth-first parents over the stored graph);
//! - dead transitions: labels on no edge; quasi-liveness: none dead;
//! - liveness: t is live iff every terminal strongly connected component (SCC) of the
//!   graph has an edge labelled t (Tarjan's algorithm, iterative);
//! - reversibility: μ0 reachable from every marking (a single SCC); home markings:
//!   exist iff there is exactly one terminal SCC, whose markings are the home markings;
//! - bounds per place and safeness (every bound ≤ 1).
//!
//! On an incomplete graph the answers that need the whole graph are `None`, bounds
//! are lower bounds and deadlocks are only those found. Within a [`Deadline`] the
//! passes (shortest witness paths, then components) stop when it passes; what they
//! did not compute is `None` (or without a path) and [`Properties::stopped`] says so.

use std::collections::VecDeque;

use crate::deadline::Deadline;
use crate::net::Net;
use crate::reachability::ReachabilityGraph;

/// A dead marking and the shortest firing sequence reaching it.
#[derive(Debug, Clone, PartialEq)]
pub struct Deadlock {
    /// State number in the graph.
    pub state: usize,
    /// The marking.
    pub marking: Vec<u32>,
    /// Transition indices from μ0 to it.
    pub path: Vec<usize>,
}

/// Properties of a net read off its reachability graph.
#[derive(Debug, Clone, PartialEq)]
pub struct Properties {
    /// Number of dead markings found.
    pub deadlock_count: usize,
    /// The first `max_witnesses` dead markings with their shortest sequences.
    pub deadlocks: Vec<Deadlock>,
    /// Transitions that fire nowhere in the graph (only final when complete).
    pub dead_transitions: Vec<usize>,
    /// No dead transition.
    pub quasi_live: bool,
    /// Every transition live (complete graphs only).
    pub live: Option<bool>,
    /// Per transition: live (complete graphs only).
    pub live_transitions: Option<Vec<bool>>,
    /// μ0 reachable from every reachable marking (complete graphs only).
    pub reversible: Option<bool>,
    /// Is μ0 a home marking (same as reversible for μ0).
    pub home_marking: Option<bool>,
    /// Some home marking exists (exactly one terminal SCC).
    pub home_markings_exist: Option<bool>,
    /// Number of strongly connected components.
    pub sccs: usize,
    /// Number of terminal SCCs.
    pub terminal_sccs: usize,
    /// Largest token count per place over the stored markings.
    pub bounds: Vec<u32>,
    /// All bounds ≤ 1.
    pub safe: bool,
    /// Why a pass was not finished within the deadline (`None`: everything computed).
    pub stopped: Option<String>,
}

/// Breadth-first parents from state 0: (parent state, transition) per state.
pub fn bfs_parents(g: &ReachabilityGraph) -> Vec<(u32, u16)> {
    bfs_parents_within(g, &Deadline::none()).unwrap_or_default()
}

/// [`bfs_parents`] within a deadline (`None` when it passed).
pub fn bfs_parents_within(g: &ReachabilityGraph, deadline: &Deadline) -> Option<Vec<(u32, u16)>> {
    let n = g.num_states();
    let mut parent = vec![(u32::MAX, u16::MAX); n];
    let mut q = VecDeque::new();
    parent[0] = (0, u16::MAX);
    q.push_back(0usize);
    let mut work = 0usize;
    while let Some(s) = q.pop_front() {
        work += 1;
        if deadline.tick(work) {
            return None;
        }
        for (t, j) in g.successors(s) {
            if parent[j].0 == u32::MAX {
                parent[j] = (s as u32, t as u16);
                q.push_back(j);
            }
        }
    }
    Some(parent)
}

/// Shortest firing sequence from μ0 to state `target` given BFS parents.
pub fn path_to(parent: &[(u32, u16)], target: usize) -> Vec<usize> {
    let mut path = Vec::new();
    let mut s = target;
    while s != 0 {
        let (p, t) = parent[s];
        if p == u32::MAX {
            break;
        }
        path.push(usize::from(t));
        s = p as usize;
    }
    path.reverse();
    path
}

/// Strongly connected components (Tarjan, iterative): component number per state.
/// Components are numbered in reverse topological order (sinks first).
pub fn sccs(g: &ReachabilityGraph) -> (Vec<u32>, usize) {
    sccs_within(g, &Deadline::none()).unwrap_or_default()
}

/// [`sccs`] within a deadline (`None` when it passed).
pub fn sccs_within(g: &ReachabilityGraph, deadline: &Deadline) -> Option<(Vec<u32>, usize)> {
    let n = g.num_states();
    let mut work = 0usize;
    const UNSEEN: u32 = u32::MAX;
    let mut index = vec![UNSEEN; n];
    let mut low = vec![0u32; n];
    let mut comp = vec![UNSEEN; n];
    let mut on_stack = vec![false; n];
    let mut stack: Vec<u32> = Vec::new();
    let mut call: Vec<(u32, usize)> = Vec::new();
    let mut counter = 0u32;
    let mut ncomp = 0usize;
    for root in 0..n {
        if index[root] != UNSEEN {
            continue;
        }
        call.push((root as u32, 0));
        while let Some(&mut (v, ref mut k)) = call.last_mut() {
            work += 1;
            if deadline.tick(work) {
                return None;
            }
            let v = v as usize;
            if *k == 0 {
                index[v] = counter;
                low[v] = counter;
                counter += 1;
                stack.push(v as u32);
                on_stack[v] = true;
            }
            if *k < g.out_degree(v) {
                let w = g.edge_target(v, *k);
                *k += 1;
                if index[w] == UNSEEN {
                    call.push((w as u32, 0));
                } else if on_stack[w] {
                    low[v] = low[v].min(index[w]);
                }
                continue;
            }
            call.pop();
            if let Some(&(u, _)) = call.last() {
                let u = u as usize;
                low[u] = low[u].min(low[v]);
            }
            if low[v] == index[v] {
                while let Some(w) = stack.pop() {
                    on_stack[w as usize] = false;
                    comp[w as usize] = ncomp as u32;
                    if w as usize == v {
                        break;
                    }
                }
                ncomp += 1;
            }
        }
    }
    Some((comp, ncomp))
}

/// Compute the properties; `max_witnesses` bounds the deadlock witnesses returned.
pub fn properties(net: &Net, g: &ReachabilityGraph, max_witnesses: usize) -> Properties {
    properties_within(net, g, max_witnesses, &Deadline::none())
}

/// Liveness, reversibility and home markings from the components (Tarjan); `None`
/// answers where the graph is incomplete.
struct Components {
    sccs: usize,
    terminal: usize,
    live_transitions: Option<Vec<bool>>,
    reversible: Option<bool>,
    home_markings_exist: Option<bool>,
}

fn components(
    g: &ReachabilityGraph,
    nt: usize,
    expanded: &[bool],
    deadline: &Deadline,
) -> Option<Components> {
    let n = g.num_states();
    let (comp, ncomp) = sccs_within(g, deadline)?;
    // Terminal components: no edge leaves them.
    let mut terminal = vec![true; ncomp];
    for i in 0..n {
        for (_, j) in g.successors(i) {
            if comp[i] != comp[j] {
                terminal[comp[i] as usize] = false;
            }
        }
        if !expanded[i] {
            terminal[comp[i] as usize] = false;
        }
    }
    let term_ids: Vec<usize> = (0..ncomp).filter(|&c| terminal[c]).collect();
    let mut slot = vec![usize::MAX; ncomp];
    for (k, &c) in term_ids.iter().enumerate() {
        slot[c] = k;
    }
    let mut has_label: Vec<Vec<bool>> = vec![vec![false; nt]; term_ids.len()];
    for i in 0..n {
        let c = comp[i] as usize;
        if slot[c] != usize::MAX {
            for (t, _) in g.successors(i) {
                has_label[slot[c]][t] = true;
            }
        }
    }
    let complete = g.complete;
    Some(Components {
        sccs: ncomp,
        terminal: term_ids.len(),
        live_transitions: complete
            .then(|| (0..nt).map(|t| has_label.iter().all(|h| h[t])).collect()),
        reversible: complete.then_some(ncomp == 1),
        home_markings_exist: complete.then_some(term_ids.len() == 1),
    })
}

/// [`properties`] within a deadline: witnesses lose their paths, liveness,
/// reversibility and home markings become `None` when it passes first.
pub fn properties_within(
    net: &Net,
    g: &ReachabilityGraph,
    max_witnesses: usize,
    deadline: &Deadline,
) -> Properties {
    let n = g.num_states();
    let nt = net.transitions.len();
    let expanded = g.expanded_mask();
    let dead_states: Vec<usize> = (0..n)
        .filter(|&i| expanded[i] && g.out_degree(i) == 0)
        .collect();
    let mut stopped = None;
    let parent = bfs_parents_within(g, deadline);
    if parent.is_none() {
        stopped = Some(format!(
            "deadlock witness paths not computed: {}",
            deadline.reason()
        ));
    }
    let deadlocks = dead_states
        .iter()
        .take(max_witnesses)
        .map(|&s| Deadlock {
            state: s,
            marking: g.marking(s),
            path: parent.as_ref().map(|p| path_to(p, s)).unwrap_or_default(),
        })
        .collect();
    drop(parent);
    let mut fired = vec![false; nt];
    for i in 0..n {
        for (t, _) in g.successors(i) {
            fired[t] = true;
        }
    }
    let dead_transitions: Vec<usize> = (0..nt).filter(|&t| !fired[t]).collect();
    let comps = components(g, nt, &expanded, deadline);
    if comps.is_none() {
        stopped = Some(format!(
            "liveness, reversibility and home markings not computed: {}",
            deadline.reason()
        ));
    }
    let live_transitions = comps.as_ref().and_then(|c| c.live_transitions.clone());
    let live = live_transitions.as_ref().map(|v| v.iter().all(|&x| x));
    let reversible = comps.as_ref().and_then(|c| c.reversible);
    let bounds = g.max_tokens.clone();
    let safe = bounds.iter().all(|&b| b <= 1);
    Properties {
        deadlock_count: dead_states.len(),
        deadlocks,
        quasi_live: dead_transitions.is_empty(),
        dead_transitions,
        live,
        live_transitions,
        reversible,
        home_marking: reversible,
        home_markings_exist: comps.as_ref().and_then(|c| c.home_markings_exist),
        sccs: comps.as_ref().map_or(0, |c| c.sccs),
        terminal_sccs: comps.as_ref().map_or(0, |c| c.terminal),
        bounds,
        safe,
        stopped,
    }
}
