//! The searches: branch and bound against brute force, limits, two grippers, storage,
//! no-wait machines, 2-unit cycles.

use crate::common;

use common::random_cell;
use robocell_schedule::branch_bound::for_each_order;
use robocell_schedule::instance::additive;
use robocell_schedule::limits::Limits;
use robocell_schedule::one_unit::OneUnitEvaluator;
use robocell_schedule::operation::{ops_from_order, Op};
use robocell_schedule::optimize::{optimal_cycle, Options};
use robocell_schedule::{evaluate, lower_bound, textbook, Instance};

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

fn brute_force(c: &Instance) -> Vec<f64> {
    let mut fast = OneUnitEvaluator::new(c);
    let mut all = Vec::new();
    for_each_order(c.m(), |o| all.push(fast.cycle_time(o)));
    all.sort_by(f64::total_cmp);
    all
}

fn opts(top: usize) -> Options {
    Options {
        top,
        ..Options::default()
    }
}

/// Branch and bound finds the brute-force optimum and the same ranked values (m ≤ 7).
#[test]
fn branch_and_bound_matches_brute_force() {
    for seed in 0..40u64 {
        let m = 1 + (seed as usize % 7);
        let c = random_cell(500 + seed, m, 1, 0);
        let all = brute_force(&c);
        let out = optimal_cycle(&c, &opts(5)).unwrap();
        assert!(out.exact, "seed {seed}: {:?}", out.reason);
        let got: Vec<f64> = out.ranked.iter().map(|r| r.cycle_time).collect();
        for (k, (a, b)) in got.iter().zip(&all).enumerate() {
            assert!(
                close(*a, *b),
                "seed {seed} m {m} rank {k}: {a} vs brute {b}"
            );
        }
        assert_eq!(got.len(), all.len().min(5));
        assert!(
            lower_bound::one_gripper(&c) <= all[0] + 1e-9,
            "bound above optimum"
        );
    }
}

/// Additive cells: the instance bound never exceeds the optimum.
#[test]
fn additive_bound_is_valid() {
    for seed in 0..30u64 {
        let mut rng = robocell_schedule::local_search::SplitMix::new(seed);
        let m = 2 + seed as usize % 5;
        let p: Vec<f64> = (0..m)
            .map(|_| common::uniform(&mut rng, 0.0, 30.0))
            .collect();
        let c = additive(&p, 1.0, 0.5, 0).unwrap();
        let best = brute_force(&c)[0];
        assert!(lower_bound::one_gripper(&c) <= best + 1e-9);
    }
}

/// A node limit stops the search: exact = false with the reason, and still an answer.
#[test]
fn node_limit_gives_inexact_with_reason() {
    let c = random_cell(3, 8, 1, 0);
    let o = Options {
        limits: Limits {
            max_nodes: 50,
            max_seconds: 10.0,
        },
        ..opts(3)
    };
    let out = optimal_cycle(&c, &o).unwrap();
    assert!(!out.exact);
    let reason = out.reason.unwrap();
    assert!(reason.contains("node limit 50"), "{reason}");
    assert!(out.ranked[0].cycle_time >= out.lower_bound - 1e-9);
}

/// m > 10: local search, not exact (unless it meets the bound), reproducible by seed.
#[test]
fn large_cell_local_search_is_seeded() {
    let c = random_cell(11, 12, 1, 0);
    let o = Options {
        limits: Limits {
            max_nodes: 30_000,
            max_seconds: 20.0,
        },
        seed: 5,
        ..opts(3)
    };
    let a = optimal_cycle(&c, &o).unwrap();
    let b = optimal_cycle(&c, &o).unwrap();
    assert_eq!(a.ranked[0].ops, b.ranked[0].ops);
    if !a.exact {
        assert!(a.reason.unwrap().contains("local search"));
    }
    assert!(a.ranked[0].cycle_time >= a.lower_bound - 1e-9);
}

/// Two grippers, m = 1, additive δ, ε, switch θ, hand computed: the swap scene has
/// T = max(4ε + 4δ + θ, p1 + 2ε + θ); one gripper's only cycle 4ε + 4δ + p1.
#[test]
fn two_grippers_hand_computed() {
    let (d, e, th, p1) = (1.0, 0.5, 0.3, 20.0);
    let c = additive(&[p1], d, e, 0)
        .unwrap()
        .with_grippers(2, th)
        .unwrap();
    let ops = textbook::two_grippers(1);
    assert_eq!(
        ops,
        vec![
            Op::unload(0, 0),
            Op::unload(1, 1),
            Op::load(1, 0),
            Op::load(2, 1)
        ]
    );
    let t = evaluate(&c, &ops).period;
    assert!(
        close(t, f64::max(4.0 * e + 4.0 * d + th, p1 + 2.0 * e + th)),
        "{t}"
    );
    let one = evaluate(&c, &ops_from_order(&[0, 1])).period;
    assert!(close(one, 4.0 * e + 4.0 * d + p1));
    let out = optimal_cycle(&c, &opts(5)).unwrap();
    assert!(out.exact, "{:?}", out.reason);
    assert!(close(out.ranked[0].cycle_time, t));
}

/// Long processing and short switches: two grippers must beat one (Sethi, Sidney &
/// Sriskandarajah 2001: the machine is reloaded in the same visit).
#[test]
fn two_grippers_beat_one_for_long_processing() {
    for m in 2..=3 {
        let c1 = additive(&vec![30.0; m], 1.0, 0.3, 0).unwrap();
        let c2 = c1.with_grippers(2, 0.2).unwrap();
        let one = optimal_cycle(&c1, &opts(1)).unwrap();
        let two = optimal_cycle(&c2, &opts(1)).unwrap();
        assert!(one.exact && two.exact, "{:?}", two.reason);
        assert!(two.ranked[0].cycle_time < one.ranked[0].cycle_time - 1.0);
        let named = two.named.iter().find(|n| n.name == "two_grippers").unwrap();
        assert!(named.evaluation.cycle_time() >= two.ranked[0].cycle_time - 1e-9);
    }
}

/// Storage next to M1, m = 1: the staged blank saves the trip to the input while M1
/// is idle. Hand computed: T = max(robot, p1 + 4ε + d(1,2) + δ(2,S) + d(S,1)).
#[test]
fn storage_scene_hand_computed_and_helps() {
    let (d, e, p1) = (2.0, 0.5, 30.0);
    let c = additive(&[p1], d, e, 1).unwrap();
    let s = 3;
    let ops = textbook::one_gripper_storage(1);
    let robot = 6.0 * e
        + c.loaded(0, s)
        + c.empty(s, 1)
        + c.loaded(1, 2)
        + c.empty(2, s)
        + c.loaded(s, 1)
        + c.empty(1, 0);
    let t = evaluate(&c, &ops).period;
    let part = p1 + 4.0 * e + c.loaded(1, 2) + c.empty(2, s) + c.loaded(s, 1);
    assert!(close(t, robot.max(part)), "{t} vs {}", robot.max(part));
    let plain = evaluate(&c, &ops_from_order(&[0, 1])).period;
    assert!(t < plain - 1.0, "storage {t}, without {plain}");
    let out = optimal_cycle(&c, &opts(3)).unwrap();
    assert!(out.exact);
    assert!(out.ranked[0].cycle_time <= t + 1e-9);
}

/// No-wait: the forward order A0 A1 A2 is feasible (the robot waits at the machine);
/// the reverse order leaves the robot elsewhere when M1 finishes → infeasible, with the
/// machine named. The search never returns an infeasible cycle.
#[test]
fn no_wait_machine() {
    let c = additive(&[2.0, 10.0], 1.0, 0.2, 0)
        .unwrap()
        .with_no_wait(vec![true, false])
        .unwrap();
    let fwd = evaluate(&c, &ops_from_order(&[0, 1, 2]));
    assert!(fwd.feasible());
    assert!(close(fwd.period, 6.0 * 1.0 + 6.0 * 0.2 + 2.0 + 10.0));
    // Reverse: after loading M1 (p1 = 2 s) the robot serves M2 (waits up to 10 s).
    let rev = evaluate(&c, &ops_from_order(&[0, 2, 1]));
    assert!(!rev.feasible());
    assert!(
        rev.infeasible.as_ref().unwrap().contains("M1"),
        "{:?}",
        rev.infeasible
    );
    let out = optimal_cycle(&c, &opts(5)).unwrap();
    assert!(out.exact);
    assert_eq!(out.ranked.len(), 1, "only the forward order is feasible");
    assert_eq!(out.ranked[0].ops, ops_from_order(&[0, 1, 2]));
}

/// A no-wait machine where the robot can make it but must arrive just in time: the
/// period grows, and no-wait never beats free pickup.
#[test]
fn no_wait_never_beats_free_pickup() {
    for seed in 0..20u64 {
        let c = random_cell(900 + seed, 3, 1, 0);
        let nw = c.with_no_wait(vec![seed % 2 == 0, true, false]).unwrap();
        for_each_order(3, |o| {
            let ops = ops_from_order(o);
            let free = evaluate(&c, &ops).period;
            let e = evaluate(&nw, &ops);
            if e.feasible() {
                assert!(e.period >= free - 1e-9, "seed {seed} {o:?}");
            }
        });
    }
}

/// Logically impossible sequences are infeasible results with a reason, not errors.
#[test]
fn impossible_sequence_is_infeasible() {
    let c = additive(&[1.0, 1.0], 1.0, 0.1, 0).unwrap();
    let ops = vec![
        Op::unload(0, 0),
        Op::load(2, 0),
        Op::unload(2, 0),
        Op::load(3, 0),
    ];
    let e = evaluate(&c, &ops);
    assert!(!e.feasible());
    assert!(e.infeasible.unwrap().contains("needs"));
}

/// A cell with general (non-additive) travel where a 2-unit cycle beats every 1-unit
/// cycle (found by scanning seeded random cells; Brauner 2008 on k-unit cycles): the
/// search reports it, it beats all six 1-unit orders, and the simulated regime agrees.
#[test]
fn two_unit_cycle_beats_every_one_unit_cycle() {
    let c = random_cell(2_446_984, 3, 1, 0);
    let out = optimal_cycle(
        &c,
        &Options {
            units: 2,
            ..opts(5)
        },
    )
    .unwrap();
    assert!(out.exact, "{:?}", out.reason);
    let best = &out.ranked[0];
    assert_eq!(best.units, 2);
    let one = brute_force(&c)[0];
    assert!(
        best.cycle_time < one - 0.05,
        "2-unit {} vs 1-unit {one}",
        best.cycle_time
    );
    let period = evaluate(&c, &best.ops).period;
    assert!(close(period / 2.0, best.cycle_time));
    let sim = common::simulated_period(&c, &best.ops);
    assert!(
        (sim - period).abs() < 1e-7 * period,
        "sim {sim} vs {period}"
    );
    assert!(out.lower_bound <= best.cycle_time + 1e-9);
}

/// Where 1-unit cycles are optimal (additive two- and three-machine cells: Sethi et al.
/// 1992, Crama & van de Klundert 1997) no 2-unit cycle is reported.
#[test]
fn two_unit_cycles_not_reported_when_not_better() {
    for seed in 0..12u64 {
        let mut rng = robocell_schedule::local_search::SplitMix::new(seed);
        let m = 2 + seed as usize % 2;
        let p: Vec<f64> = (0..m)
            .map(|_| common::uniform(&mut rng, 0.0, 20.0))
            .collect();
        let c = additive(&p, 1.0, 0.3, 0).unwrap();
        let out = optimal_cycle(
            &c,
            &Options {
                units: 2,
                ..opts(10)
            },
        )
        .unwrap();
        assert!(out.exact);
        assert!(out.ranked.iter().all(|r| r.units == 1), "seed {seed}");
        assert!(close(out.ranked[0].cycle_time, brute_force(&c)[0]));
    }
}

/// The cell bound (two grippers, storage) never exceeds a cycle the cell can run: every
/// textbook scene and every one-gripper order of random cells.
#[test]
fn cell_bound_below_every_cycle() {
    for seed in 0..30u64 {
        let m = 1 + seed as usize % 4;
        let c = random_cell(700 + seed, m, 2, 1);
        let bound = lower_bound::cell(&c, 1);
        for (name, ops) in textbook::scenes(m, 2, 1) {
            let e = evaluate(&c, &ops);
            assert!(e.feasible(), "{name}: {:?}", e.infeasible);
            assert!(bound <= e.cycle_time() + 1e-9, "seed {seed} {name}");
        }
        for_each_order(m, |o| {
            assert!(bound <= evaluate(&c, &ops_from_order(o)).period + 1e-9);
        });
        assert!(lower_bound::cell(&c, 2) <= bound + 1e-12);
    }
}
