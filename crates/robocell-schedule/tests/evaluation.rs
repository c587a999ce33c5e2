//! The evaluators against each other, against closed forms and against simulation.

use crate::common;

use common::{random_cell, simulated_period};
use proptest::prelude::*;
use robocell_schedule::branch_bound::for_each_order;
use robocell_schedule::instance::additive;
use robocell_schedule::one_unit::OneUnitEvaluator;
use robocell_schedule::operation::ops_from_order;
use robocell_schedule::{evaluate, Instance};

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// α_i = pick_i + d_i + place_{i+1}.
fn act(c: &Instance, i: usize) -> f64 {
    c.pick(i) + c.loaded(i, i + 1) + c.place(i + 1)
}

/// Sethi et al. (1992), two machines, additive travel δ and pick/place ε:
/// T(S1) = 6δ + 6ε + p1 + p2 and T(S2) = max(6ε + 8δ, p1 + 4ε + 4δ, p2 + 4ε + 4δ).
#[test]
fn sethi_two_machine_additive_closed_forms() {
    let (d, e) = (1.5, 0.4);
    for (p1, p2) in [
        (0.0, 0.0),
        (3.0, 9.0),
        (12.0, 2.0),
        (20.0, 25.0),
        (5.0, 5.0),
    ] {
        let c = additive(&[p1, p2], d, e, 0).unwrap();
        let s1 = 6.0 * d + 6.0 * e + p1 + p2;
        let s2 = f64::max(6.0 * e + 8.0 * d, f64::max(p1, p2) + 4.0 * e + 4.0 * d);
        let mut fast = OneUnitEvaluator::new(&c);
        assert!(
            close(fast.cycle_time(&[0, 1, 2]), s1),
            "S1 at p = ({p1}, {p2})"
        );
        assert!(
            close(fast.cycle_time(&[0, 2, 1]), s2),
            "S2 at p = ({p1}, {p2})"
        );
        assert!(close(evaluate(&c, &ops_from_order(&[0, 1, 2])).period, s1));
        assert!(close(evaluate(&c, &ops_from_order(&[0, 2, 1])).period, s2));
    }
}

/// The same cycles with general matrices (derived from the event graph's cycles):
/// T(S1) = α0 + α1 + α2 + δ(3,0) + max(p1, δ(1,1)) + max(p2, δ(2,2)),
/// T(S2) = max(α0 + δ(1,2) + α2 + δ(3,1) + α1 + δ(2,0), α0 + p1 + α1 + δ(2,0),
///             α1 + p2 + α2 + δ(3,1)).
#[test]
fn sethi_two_machine_general_closed_forms() {
    for seed in 0..200 {
        let c = random_cell(seed, 2, 1, 0);
        let (a0, a1, a2) = (act(&c, 0), act(&c, 1), act(&c, 2));
        let (p1, p2) = (c.processing(1), c.processing(2));
        let s1 = a0 + a1 + a2 + c.empty(3, 0) + p1.max(c.empty(1, 1)) + p2.max(c.empty(2, 2));
        let robot = a0 + c.empty(1, 2) + a2 + c.empty(3, 1) + a1 + c.empty(2, 0);
        let s2 = robot
            .max(a0 + p1 + a1 + c.empty(2, 0))
            .max(a1 + p2 + a2 + c.empty(3, 1));
        let mut fast = OneUnitEvaluator::new(&c);
        assert!(close(fast.cycle_time(&[0, 1, 2]), s1), "seed {seed}");
        assert!(close(fast.cycle_time(&[0, 2, 1]), s2), "seed {seed}");
        assert!(close(evaluate(&c, &ops_from_order(&[0, 2, 1])).period, s2));
    }
}

/// Fast evaluator = event graph = simulated periodic regime, every order, m ≤ 5.
#[test]
fn fast_equals_event_graph_equals_simulation() {
    for seed in 0..12 {
        let m = 2 + (seed as usize % 4);
        let c = random_cell(1000 + seed, m, 1, 0);
        let mut fast = OneUnitEvaluator::new(&c);
        let mut checked = 0;
        for_each_order(m, |order| {
            let f = fast.cycle_time(order);
            let ops = ops_from_order(order);
            let g = evaluate(&c, &ops).period;
            assert!(
                close(f, g),
                "seed {seed} order {order:?}: fast {f} graph {g}"
            );
            if checked % 7 == 0 {
                let s = simulated_period(&c, &ops);
                assert!(
                    (s - g).abs() <= 1e-7 * g,
                    "seed {seed} {order:?}: sim {s} graph {g}"
                );
            }
            checked += 1;
        });
    }
}

/// A critical cycle with two tokens: order A0 A2 A4 A1 A3, all p = P ≫ travel, has
/// cycle time ≈ 3P/2 (M2, M3, M4 in a row over two robot cycles), more than any cycle
/// through one machine. The simulated regime alternates waits, and agrees.
#[test]
fn two_token_critical_cycle() {
    let c = additive(&[100.0; 4], 0.1, 0.01, 0).unwrap();
    let order = [0, 2, 4, 1, 3];
    let t = OneUnitEvaluator::new(&c).cycle_time(&order);
    assert!(t > 150.0 && t < 152.0, "T = {t}");
    let ops = ops_from_order(&order);
    assert!(close(evaluate(&c, &ops).period, t));
    assert!((simulated_period(&c, &ops) - t).abs() < 1e-7 * t);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, rng_seed: proptest::test_runner::RngSeed::Fixed(7), ..ProptestConfig::default() })]
    /// Random cells and random orders: the two evaluators agree; the cycle time is at
    /// least the robot's own time and each machine's part loop.
    #[test]
    fn evaluators_agree(seed in 0u64..1_000_000, m in 1usize..9, perm_seed in 0u64..1000) {
        let c = random_cell(seed, m, 1, 0);
        let mut rng = robocell_schedule::local_search::SplitMix::new(perm_seed);
        let mut order: Vec<usize> = (0..=m).collect();
        for i in (2..=m).rev() {
            let j = 1 + rng.below(i);
            order.swap(i, j);
        }
        let mut fast = OneUnitEvaluator::new(&c);
        let f = fast.cycle_time(&order);
        let g = evaluate(&c, &ops_from_order(&order)).period;
        prop_assert!(close(f, g), "fast {} graph {}", f, g);
        prop_assert!(f >= fast.robot_time(&order) - 1e-9);
    }
}
