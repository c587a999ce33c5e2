//! The analyses are bounded in every phase: invariant bases by integer elimination on
//! nets whose minimal semiflows are exponentially many, the Farkas enumeration within
//! its row limit and time, and `max_seconds` over the whole analysis. Exact counts of
//! the scalable nets of `classic` (closed forms in their documentation).

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::time::Instant;

use robocell_petri::classic::{choice_ring, dining_philosophers, pair_ring, token_ring};
use robocell_petri::invariants::{
    p_invariant_basis, place_transition_incidence, semiflows, semiflows_within, t_invariant_basis,
    t_invariants, SemiflowLimits, Semiflows,
};
use robocell_petri::report::{analyze_with, AnalysisOptions};
use robocell_petri::{explore, Deadline, Limits, Net};

/// Rank by Gaussian elimination in f64 with partial pivoting (an independent check on
/// the small integer matrices of these tests).
fn rank(rows: &[Vec<f64>]) -> usize {
    let mut m: Vec<Vec<f64>> = rows.to_vec();
    let cols = m.first().map_or(0, |r| r.len());
    let mut r = 0;
    for c in 0..cols {
        let Some(p) = (r..m.len()).max_by(|&a, &b| m[a][c].abs().total_cmp(&m[b][c].abs())) else {
            break;
        };
        if m[p][c].abs() < 1e-9 {
            continue;
        }
        m.swap(r, p);
        let pivot = m[r].clone();
        for (i, row) in m.iter_mut().enumerate() {
            if i != r {
                let f = row[c] / pivot[c];
                row.iter_mut().zip(&pivot).for_each(|(x, p)| *x -= f * p);
            }
        }
        r += 1;
    }
    r
}

fn as_f64(v: &[Vec<i64>]) -> Vec<Vec<f64>> {
    v.iter()
        .map(|r| r.iter().map(|&x| x as f64).collect())
        .collect()
}

/// y is a P-invariant basis: C·y = 0 for each, independent, |P| − rank(C) of them.
fn check_p_basis(net: &Net, basis: &[Vec<i64>]) {
    let c = net.incidence_matrix();
    for y in basis {
        for row in &c {
            assert_eq!(row.iter().zip(y).map(|(a, b)| a * b).sum::<i64>(), 0);
        }
    }
    assert_eq!(rank(&as_f64(basis)), basis.len(), "{}: dependent", net.name);
    assert_eq!(
        basis.len(),
        net.places.len() - rank(&as_f64(&c)),
        "{}",
        net.name
    );
}

#[test]
fn scalable_nets_have_their_closed_form_state_counts() {
    for n in [2, 3, 5, 8] {
        let g = explore(&token_ring(n).unwrap(), &Limits::default(), &mut |_| true).unwrap();
        assert_eq!(g.num_states(), 3 * n * (1 << (n - 1)), "token ring {n}");
        let g = explore(&pair_ring(n).unwrap(), &Limits::default(), &mut |_| true).unwrap();
        assert_eq!(g.num_states(), n);
        let g = explore(&choice_ring(n).unwrap(), &Limits::default(), &mut |_| true).unwrap();
        assert_eq!(g.num_states(), 3 * n);
    }
}

#[test]
fn bases_have_the_dimension_of_the_solution_space() {
    for net in [
        token_ring(6).unwrap(),
        pair_ring(7).unwrap(),
        choice_ring(7).unwrap(),
        dining_philosophers(6).unwrap(),
    ] {
        let b = p_invariant_basis(&net).unwrap();
        check_p_basis(&net, &b);
        let tb = t_invariant_basis(&net).unwrap();
        let c = net.incidence_matrix();
        assert_eq!(
            tb.len(),
            net.transitions.len() - rank(&as_f64(&c)),
            "{}",
            net.name
        );
        assert_eq!(rank(&as_f64(&tb)), tb.len());
    }
    // Closed forms: n + 1 P-vectors for the pair ring, n + 1 T-vectors for the choice ring.
    assert_eq!(
        p_invariant_basis(&pair_ring(30).unwrap()).unwrap().len(),
        31
    );
    assert_eq!(
        t_invariant_basis(&choice_ring(30).unwrap()).unwrap().len(),
        31
    );
    assert_eq!(
        p_invariant_basis(&token_ring(40).unwrap()).unwrap().len(),
        41
    );
}

#[test]
fn every_minimal_semiflow_is_in_the_span_of_the_basis() {
    let net = pair_ring(6).unwrap();
    let basis = p_invariant_basis(&net).unwrap();
    let flows = semiflows(&place_transition_incidence(&net), 10_000).unwrap();
    assert_eq!(flows.len(), 64); // 2^6: one place of each pair
    for y in &flows {
        let mut with = basis.clone();
        with.push(y.clone());
        assert_eq!(rank(&as_f64(&with)), basis.len());
    }
    assert_eq!(t_invariants(&choice_ring(6).unwrap()).unwrap().len(), 64);
}

#[test]
fn the_farkas_row_limit_gives_an_incomplete_answer() {
    let a = place_transition_incidence(&pair_ring(20).unwrap());
    let limits = SemiflowLimits {
        max_rows: 1000,
        deadline: Deadline::none(),
    };
    match semiflows_within(&a, &limits).unwrap() {
        Semiflows::Incomplete(why) => {
            assert!(why.starts_with("more than 1000 intermediate rows"), "{why}");
            assert!(why.contains("constraint columns"), "{why}");
        }
        Semiflows::Complete(v) => panic!("2^20 semiflows found within 1000 rows: {}", v.len()),
    }
}

#[test]
fn the_farkas_enumeration_stops_at_its_deadline() {
    let a = place_transition_incidence(&pair_ring(40).unwrap());
    let limits = SemiflowLimits {
        max_rows: 1 << 16,
        deadline: Deadline::after(Some(0.2)),
    };
    let t = Instant::now();
    let r = semiflows_within(&a, &limits).unwrap();
    assert!(matches!(&r, Semiflows::Incomplete(_)), "{r:?}");
    assert!(t.elapsed().as_secs_f64() < 10.0);
}

fn incomplete(report: &serde_json::Value) -> Vec<String> {
    report["incomplete"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect()
}

#[test]
fn max_seconds_bounds_the_whole_analysis() {
    // 3·16·2^15 = 1.6 M markings: more than 0.3 s of exploration on any machine here.
    let net = token_ring(16).unwrap();
    let opts = AnalysisOptions {
        limits: Limits {
            max_seconds: Some(0.3),
            ..Limits::default()
        },
        semiflows: true,
        ..AnalysisOptions::default()
    };
    let t = Instant::now();
    let (g, r) = analyze_with(&net, &opts, &mut |_| true).unwrap();
    assert!(t.elapsed().as_secs_f64() < 10.0);
    assert!(!g.complete);
    let why = incomplete(&r);
    assert!(
        why[0].starts_with("reachability: stopped by max_seconds = 0.3"),
        "{why:?}"
    );
    assert_eq!(r["live"], serde_json::Value::Null);
    // The exploration gets three quarters of the budget left after the bases (it reads
    // the clock every 4 096 states, so a loaded machine overshoots a little).
    let explored = r["phases"]["reachability"].as_f64().unwrap();
    assert!((0.2..1.0).contains(&explored), "{explored}");
}

#[test]
fn the_default_analysis_gives_bases_and_no_semiflows() {
    let net = pair_ring(40).unwrap(); // 2^40 minimal P-semiflows
    let (_, r) = analyze_with(&net, &AnalysisOptions::default(), &mut |_| true).unwrap();
    assert_eq!(r["states"], 40);
    assert_eq!(r["p_invariant_basis"].as_array().unwrap().len(), 41);
    assert_eq!(r["t_invariant_basis"].as_array().unwrap().len(), 1);
    assert_eq!(r["p_invariants"], serde_json::Value::Null);
    assert!(incomplete(&r).is_empty());
    // Asked for, within a row limit: the semiflows are incomplete, the rest is final.
    let opts = AnalysisOptions {
        semiflows: true,
        max_semiflow_rows: 5000,
        ..AnalysisOptions::default()
    };
    let (_, r) = analyze_with(&net, &opts, &mut |_| true).unwrap();
    let why = incomplete(&r);
    assert_eq!(why.len(), 1, "{why:?}");
    assert!(
        why[0].starts_with("P-semiflows: more than 5000 intermediate rows"),
        "{why:?}"
    );
    assert_eq!(r["t_invariants"].as_array().unwrap().len(), 1);
    assert_eq!(r["live"], true);
}

#[test]
fn an_incomplete_graph_is_bounded_by_the_basis() {
    // The token ring's P-basis vectors are non-negative semiflows covering every place:
    // structural bounds ≤ 1 without the full graph and without the Farkas enumeration.
    let net = token_ring(12).unwrap();
    let opts = AnalysisOptions {
        limits: Limits {
            max_states: 1000,
            ..Limits::default()
        },
        ..AnalysisOptions::default()
    };
    let (_, r) = analyze_with(&net, &opts, &mut |_| true).unwrap();
    assert_eq!(r["complete"], false);
    assert_eq!(r["bounds_kind"], "upper (P-invariants)");
    assert_eq!(r["safe"], true);
}

#[test]
fn a_net_too_large_for_dense_invariants_says_so() {
    // 1 001 stations: 4 004 places × 4 004 transitions = 16 M matrix entries.
    let net = token_ring(1001).unwrap();
    let opts = AnalysisOptions {
        limits: Limits {
            max_states: 100,
            ..Limits::default()
        },
        ..AnalysisOptions::default()
    };
    let (_, r) = analyze_with(&net, &opts, &mut |_| true).unwrap();
    let why = incomplete(&r);
    assert!(
        why.iter()
            .any(|w| w.starts_with("invariants: the incidence matrix has 16032016 entries")),
        "{why:?}"
    );
    assert_eq!(r["p_invariant_basis"], serde_json::Value::Null);
}
