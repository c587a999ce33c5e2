//! The packed, batched (and parallel) explorer against a plain reference: a
//! breadth-first search over `Vec<u32>` markings in a std `HashMap`, with the firing
//! rule written out from the arcs. Breadth-first state numbers are discovery order in
//! both, so the graphs must agree state by state and edge by edge, for every thread
//! count; depth-first search must give the same markings and edges up to numbering.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::collections::{HashMap, HashSet};

use proptest::prelude::*;
use robocell_petri::classic::{bounded_buffer, dining_philosophers, k_machine_cell, mutex};
use robocell_petri::{
    explore, ArcKind, Limits, Net, NetBuilder, ReachabilityGraph, StopReason, Strategy as Search,
};

/// The reference graph: markings in discovery order, edges (transition, target).
struct Reference {
    markings: Vec<Vec<u32>>,
    edges: Vec<Vec<(usize, usize)>>,
    complete: bool,
}

/// t enabled at m, and the successor (None: disabled).
fn fire(net: &Net, m: &[u32], t: usize) -> Option<Vec<u32>> {
    let tr = &net.transitions[t];
    for &(p, w) in tr.inputs.iter().chain(tr.reads.iter()) {
        if m[p] < w {
            return None;
        }
    }
    for &(p, w) in &tr.inhibitors {
        if m[p] >= w {
            return None;
        }
    }
    let mut next: Vec<u64> = m.iter().map(|&v| u64::from(v)).collect();
    for &(p, w) in &tr.inputs {
        next[p] -= u64::from(w);
    }
    for &(p, w) in &tr.outputs {
        next[p] += u64::from(w);
    }
    for (p, &v) in next.iter().enumerate() {
        if let Some(c) = net.places[p].capacity {
            if v > u64::from(c) {
                return None;
            }
        }
    }
    Some(next.iter().map(|&v| u32::try_from(v).unwrap()).collect())
}

/// Breadth-first search; stops (incomplete) before storing more than `max_states`,
/// the state being expanded then keeping no edges.
fn reference(net: &Net, max_states: usize) -> Reference {
    let m0 = net.initial_marking();
    let mut index: HashMap<Vec<u32>, usize> = HashMap::new();
    index.insert(m0.clone(), 0);
    let mut r = Reference {
        markings: vec![m0],
        edges: Vec::new(),
        complete: true,
    };
    let mut s = 0;
    while s < r.markings.len() {
        let m = r.markings[s].clone();
        let mut out = Vec::new();
        for t in 0..net.transitions.len() {
            let Some(next) = fire(net, &m, t) else {
                continue;
            };
            let j = match index.get(&next) {
                Some(&j) => j,
                None => {
                    if r.markings.len() >= max_states {
                        r.complete = false;
                        return r;
                    }
                    let j = r.markings.len();
                    index.insert(next.clone(), j);
                    r.markings.push(next);
                    j
                }
            };
            out.push((t, j));
        }
        r.edges.push(out);
        s += 1;
    }
    r
}

fn limits(threads: usize, max_states: usize) -> Limits {
    Limits {
        max_states,
        threads,
        ..Limits::default()
    }
}

/// The explorer's graph equals the reference, state numbers included.
fn assert_same(net: &Net, g: &ReachabilityGraph, r: &Reference, what: &str) {
    assert_eq!(g.num_states(), r.markings.len(), "{what}: states");
    assert_eq!(g.complete, r.complete, "{what}: complete");
    let expanded = g.expanded_mask();
    let mut max = net.initial_marking();
    for (i, m) in r.markings.iter().enumerate() {
        assert_eq!(&g.marking(i), m, "{what}: marking {i}");
        for (p, &v) in m.iter().enumerate() {
            max[p] = max[p].max(v);
        }
        let succ: Vec<(usize, usize)> = g.successors(i).collect();
        match r.edges.get(i) {
            Some(e) => {
                assert!(expanded[i], "{what}: state {i} expanded");
                assert_eq!(&succ, e, "{what}: edges of {i}");
            }
            None => {
                assert!(!expanded[i], "{what}: state {i} not expanded");
                assert!(succ.is_empty(), "{what}: no edges at {i}");
            }
        }
    }
    assert_eq!(
        g.num_edges(),
        r.edges.iter().map(Vec::len).sum::<usize>(),
        "{what}: edges"
    );
    assert_eq!(g.max_tokens, max, "{what}: max tokens");
    if r.complete {
        let dfs = explore(
            net,
            &Limits {
                strategy: Search::Dfs,
                max_states: usize::MAX,
                ..Limits::default()
            },
            &mut |_| true,
        )
        .unwrap();
        // Depth first: the same markings and labelled edges, numbered differently.
        let set = |gr: &ReachabilityGraph| -> HashSet<(Vec<u32>, usize, Vec<u32>)> {
            (0..gr.num_states())
                .flat_map(|i| {
                    gr.successors(i)
                        .map(move |(t, j)| (gr.marking(i), t, gr.marking(j)))
                        .collect::<Vec<_>>()
                })
                .collect()
        };
        assert_eq!(dfs.num_states(), g.num_states(), "{what}: DFS states");
        assert_eq!(dfs.num_edges(), g.num_edges(), "{what}: DFS edges");
        assert!(dfs.complete);
        let ms: HashSet<Vec<u32>> = (0..dfs.num_states()).map(|i| dfs.marking(i)).collect();
        assert_eq!(
            ms,
            r.markings.iter().cloned().collect(),
            "{what}: DFS markings"
        );
        assert_eq!(set(&dfs), set(g), "{what}: DFS edges");
        assert_eq!(dfs.max_tokens, g.max_tokens, "{what}: DFS max tokens");
    }
}

fn check(net: &Net, max_states: usize, what: &str) {
    let r = reference(net, max_states);
    for threads in [1, 2, 3] {
        let g = explore(net, &limits(threads, max_states), &mut |_| true).unwrap();
        assert_same(net, &g, &r, &format!("{what}, {threads} threads"));
    }
}

#[test]
fn classic_nets_equal_the_reference() {
    for n in 3..=6 {
        check(
            &dining_philosophers(n).unwrap(),
            usize::MAX,
            &format!("philosophers {n}"),
        );
    }
    for k in 1..=5 {
        check(
            &bounded_buffer(k).unwrap(),
            usize::MAX,
            &format!("buffer {k}"),
        );
    }
    check(&mutex(4).unwrap(), usize::MAX, "mutex 4");
    check(
        &k_machine_cell(4, 1.0, 5.0, 1.0).unwrap(),
        usize::MAX,
        "cell 4",
    );
}

#[test]
fn large_enough_for_the_parallel_phases() {
    // Tens of thousands of markings: the queue passes the size where the pool starts.
    check(
        &dining_philosophers(12).unwrap(),
        usize::MAX,
        "philosophers 12",
    );
    check(
        &k_machine_cell(10, 1.0, 5.0, 1.0).unwrap(),
        usize::MAX,
        "cell 10",
    );
    // Stopped in the middle of a parallel batch.
    check(
        &dining_philosophers(12).unwrap(),
        23_456,
        "philosophers 12, 23 456 states",
    );
}

#[test]
fn long_rows() {
    // 121, 160 and 300 places: rows of 2, 3 and 5 words (the last one takes the
    // general, not width-specialised, generation code).
    check(&mutex(60).unwrap(), usize::MAX, "mutex 60");
    for (n, tokens) in [(160, 2), (300, 1)] {
        let mut b = NetBuilder::new("ring");
        for i in 0..n {
            b.place(&format!("p{i}"), u32::from(i % (n / tokens) == 0))
                .unwrap();
        }
        for i in 0..n {
            let (t, p, q) = (
                format!("t{i}"),
                format!("p{i}"),
                format!("p{}", (i + 1) % n),
            );
            b.transition(&t, 1.0).unwrap();
            b.arc(&p, &t, 1, ArcKind::Normal).unwrap();
            b.arc(&t, &q, 1, ArcKind::Normal).unwrap();
        }
        let what = format!("ring of {n} places, {tokens} tokens");
        check(&b.build().unwrap(), usize::MAX, &what);
    }
}

/// Weights > 1, counts that outgrow their bits (the layout widens several times),
/// capacities, read and inhibitor arcs.
fn weighted_net() -> Net {
    let mut b = NetBuilder::new("weighted");
    b.place("src", 40).unwrap();
    b.place("mid", 0).unwrap();
    b.place("sink", 0).unwrap();
    b.place("flag", 1).unwrap();
    b.place("cap", 0).unwrap();
    let capped = b.place("capped", 0).unwrap();
    b.place_info(capped, None, None, Some(5)).unwrap();
    let count = b.place("count", 0).unwrap();
    b.place_info(count, None, None, Some(3)).unwrap();
    for t in ["move", "hundred", "toggle", "fill", "drain", "blocked"] {
        b.transition(t, 1.0).unwrap();
    }
    b.arc("src", "move", 2, ArcKind::Normal).unwrap();
    b.arc("move", "mid", 1, ArcKind::Normal).unwrap();
    b.arc("mid", "hundred", 1, ArcKind::Normal).unwrap();
    b.arc("flag", "hundred", 1, ArcKind::Read).unwrap();
    b.arc("hundred", "sink", 100, ArcKind::Normal).unwrap();
    b.arc("flag", "toggle", 1, ArcKind::Normal).unwrap();
    b.arc("toggle", "cap", 1, ArcKind::Normal).unwrap();
    b.arc("sink", "fill", 4, ArcKind::Read).unwrap();
    b.arc("fill", "capped", 2, ArcKind::Normal).unwrap();
    b.arc("capped", "drain", 1, ArcKind::Normal).unwrap();
    b.arc("mid", "drain", 3, ArcKind::Inhibitor).unwrap();
    b.arc("cap", "blocked", 1, ArcKind::Inhibitor).unwrap();
    b.arc("blocked", "count", 1, ArcKind::Normal).unwrap();
    b.build().unwrap()
}

#[test]
fn weights_widening_capacities_read_and_inhibitor_arcs() {
    let net = weighted_net();
    let r = reference(&net, usize::MAX);
    assert!(
        r.markings.iter().any(|m| m[2] > 1000),
        "counts pass 10 bits"
    );
    check(&net, usize::MAX, "weighted");
    check(
        &net,
        r.markings.len() / 3,
        "weighted, a third of the states",
    );
    // One-bit places with capacity 1 (and 0): the fast path must not overflow them.
    let mut b = NetBuilder::new("safe caps");
    for (i, c) in [1u32, 1, 0].iter().enumerate() {
        let p = b.place(&format!("p{i}"), u32::from(i == 0)).unwrap();
        b.place_info(p, None, None, Some(*c)).unwrap();
    }
    b.place("free", 0).unwrap();
    for t in ["a", "b", "c", "d"] {
        b.transition(t, 1.0).unwrap();
    }
    b.arc("a", "p1", 1, ArcKind::Normal).unwrap();
    b.arc("p0", "b", 1, ArcKind::Read).unwrap();
    b.arc("b", "p0", 1, ArcKind::Normal).unwrap();
    b.arc("c", "p2", 1, ArcKind::Normal).unwrap();
    b.arc("d", "free", 1, ArcKind::Normal).unwrap();
    check(&b.build().unwrap(), 50, "safe places with capacities");
}

#[test]
fn token_count_overflow_stops_with_capacity() {
    let mut b = NetBuilder::new("pump");
    b.place("p", u32::MAX - 3).unwrap();
    b.transition("t", 1.0).unwrap();
    b.arc("t", "p", 2, ArcKind::Normal).unwrap();
    let net = b.build().unwrap();
    for threads in [1, 2] {
        let g = explore(&net, &limits(threads, 100), &mut |_| true).unwrap();
        assert!(!g.complete);
        assert!(matches!(g.stopped_by, Some(StopReason::Capacity(_))));
        assert_eq!(g.num_states(), 2);
        assert_eq!(g.marking(1), vec![u32::MAX - 1]);
        assert_eq!(g.num_edges(), 1);
        assert_eq!(g.frontier(), &[1]);
    }
}

#[test]
fn progress_and_interruption() {
    let net = dining_philosophers(14).unwrap();
    for threads in [1, 2] {
        let mut calls = 0;
        let g = explore(&net, &limits(threads, usize::MAX), &mut |p| {
            calls += 1;
            assert!(p.expanded <= p.states && p.bytes > 0);
            calls < 2
        })
        .unwrap();
        assert_eq!(calls, 2);
        assert!(!g.complete);
        assert_eq!(g.stopped_by, Some(StopReason::Interrupted));
        // What was stored is consistent: every edge of an expanded state is a firing.
        let mask = g.expanded_mask();
        for i in (0..g.num_states()).step_by(97) {
            let m = g.marking(i);
            for (t, j) in g.successors(i) {
                assert_eq!(net.fire(&m, t).unwrap(), g.marking(j));
            }
            if mask[i] {
                assert_eq!(g.out_degree(i), net.enabled(&m).len());
            }
        }
    }
}

fn net_strategy() -> impl Strategy<Value = Net> {
    (2usize..7, 1usize..7).prop_flat_map(|(np, nt)| {
        (
            proptest::collection::vec((0u32..3, 0u32..4), np),
            proptest::collection::vec(
                proptest::collection::vec((0u32..3, 0u32..3, 0u32..6), np),
                nt,
            ),
        )
            .prop_map(move |(places, arcs)| {
                let mut b = NetBuilder::new("random");
                for (p, &(m, cap)) in places.iter().enumerate() {
                    let i = b.place(&format!("p{p}"), m).unwrap();
                    // cap 0: none; otherwise at least the initial tokens.
                    if cap > 0 {
                        b.place_info(i, None, None, Some(cap.max(m) + 1)).unwrap();
                    }
                }
                for (t, row) in arcs.iter().enumerate() {
                    let tid = format!("t{t}");
                    b.transition(&tid, 1.0).unwrap();
                    for (p, &(i, o, extra)) in row.iter().enumerate() {
                        let pid = format!("p{p}");
                        if i > 0 {
                            b.arc(&pid, &tid, i, ArcKind::Normal).unwrap();
                        }
                        if o > 0 {
                            b.arc(&tid, &pid, o, ArcKind::Normal).unwrap();
                        }
                        match extra {
                            1 => b.arc(&pid, &tid, 1, ArcKind::Inhibitor).unwrap(),
                            2 => b.arc(&pid, &tid, 2, ArcKind::Inhibitor).unwrap(),
                            3 if i == 0 => b.arc(&pid, &tid, 1, ArcKind::Read).unwrap(),
                            _ => {}
                        }
                    }
                }
                b.build().unwrap()
            })
    })
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 300,
        rng_seed: proptest::test_runner::RngSeed::Fixed(20261213),
        ..ProptestConfig::default()
    })]
    #[test]
    fn random_nets_equal_the_reference(net in net_strategy()) {
        check(&net, 2000, "random net");
    }
}
