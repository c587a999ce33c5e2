//! The §8.3 penalty-gradient method on the textbook's R-P-R arm: the step rule the
//! textbook leaves open (fixed h vs Armijo backtracking), forward vs central
//! differences, and `converged` only within the tolerance.

#![allow(clippy::unwrap_used)] // helpers outside #[test] functions load zoo files

use robocell_core::ik::{ikine_penalty, Difference, PenaltyOptions, Step};
use robocell_core::kinematics::fkine;

use crate::common;
use common::{random_q, zoo};

/// Targets (q_true, q0) on which the fixed step h = 0.5 falls into a 2-cycle: h·λmax
/// of ∇²Z is just above 2 there (found by a seeded random search; the fixed step
/// stops 5.9 mm, 69 mm and 23 mm from the target after 20 000 iterations).
const STALLING: [([f64; 3], [f64; 3]); 3] = [
    ([-0.014, 0.5367, -1.7322], [-0.2084, 0.5084, -1.7127]),
    ([1.1133, 0.1293, -0.9613], [1.3828, 0.2092, -0.6665]),
    ([-0.0431, 0.5703, -1.5574], [-0.023, 0.5635, -1.3222]),
];

fn opts(step: Step, difference: Difference) -> PenaltyOptions {
    PenaltyOptions {
        step,
        difference,
        ..PenaltyOptions::default()
    }
}

#[test]
fn the_fixed_step_stalls_where_backtracking_converges() {
    let robot = zoo("textbook_rpr");
    for (q_true, q0) in STALLING {
        let t = fkine(&robot, &q_true).unwrap();
        let fixed =
            ikine_penalty(&robot, &t, &q0, &opts(Step::Fixed, Difference::Forward)).unwrap();
        assert!(!fixed.converged, "{fixed:?}");
        assert!(fixed.position_residual > 1e-3, "{fixed:?}");
        assert!(
            fixed.reason.starts_with("iteration limit, but √R"),
            "{}",
            fixed.reason
        );
        let bt = ikine_penalty(&robot, &t, &q0, &PenaltyOptions::default()).unwrap();
        assert!(bt.converged, "{bt:?}");
        assert!(bt.position_residual < 1e-6, "{bt:?}");
        assert!(
            bt.q.iter().zip(q_true).all(|(a, b)| (a - b).abs() < 1e-5),
            "{bt:?}"
        );
        let c = ikine_penalty(
            &robot,
            &t,
            &q0,
            &opts(Step::Backtracking, Difference::Central),
        )
        .unwrap();
        assert!(c.converged && c.position_residual < 1e-8, "{c:?}");
        assert!(
            c.q.iter().zip(q_true).all(|(a, b)| (a - b).abs() < 1e-7),
            "{c:?}"
        );
    }
}

#[test]
fn random_reachable_targets_converge_within_tolerance() {
    let robot = zoo("textbook_rpr");
    // Targets with every joint in the inner 90 % of its range: at a limit the linear
    // penalty's kink can throw the local search into another basin of R.
    let inner = |q: Vec<f64>| -> Vec<f64> {
        q.iter()
            .zip(&robot.joints)
            .map(|(&v, j)| {
                let [lo, hi] = j.limits;
                lo + 0.05 * (hi - lo) + 0.9 * (v - lo)
            })
            .collect()
    };
    for seed in 0..200u64 {
        let q_true = inner(random_q(&robot, 2 * seed));
        let other = random_q(&robot, 2 * seed + 1);
        // Start 10 % of the way towards another random configuration (inside the limits):
        // the method is local — the textbook starts each point from the previous one.
        let q0: Vec<f64> = q_true
            .iter()
            .zip(&other)
            .map(|(a, b)| 0.9 * a + 0.1 * b)
            .collect();
        let t = fkine(&robot, &q_true).unwrap();
        for difference in [Difference::Forward, Difference::Central] {
            let r = ikine_penalty(&robot, &t, &q0, &opts(Step::Backtracking, difference)).unwrap();
            assert!(
                r.converged,
                "seed {seed} {difference:?} {q_true:?} {q0:?}: {r:?}"
            );
            assert!(
                r.criterion.sqrt() <= 1e-6 && r.position_residual <= 1e-6,
                "seed {seed}: {r:?}"
            );
        }
    }
}

#[test]
fn forward_differences_limit_the_accuracy_to_about_half_the_increment() {
    let robot = zoo("textbook_rpr");
    let (q_true, q0) = STALLING[1];
    let t = fkine(&robot, &q_true).unwrap();
    let coarse = |difference| PenaltyOptions {
        dq: vec![1e-4],
        difference,
        ..PenaltyOptions::default()
    };
    let f = ikine_penalty(&robot, &t, &q0, &coarse(Difference::Forward)).unwrap();
    // The stationary point of the forward quotient is ~Δq/2 = 5e-5 away.
    assert!(
        !f.converged && f.position_residual > 1e-5 && f.position_residual < 1e-3,
        "{f:?}"
    );
    assert!(f.reason.contains("> tolerance"), "{}", f.reason);
    let c = ikine_penalty(&robot, &t, &q0, &coarse(Difference::Central)).unwrap();
    assert!(c.converged && c.position_residual < 1e-8, "{c:?}");
}

#[test]
fn an_iteration_limit_is_never_converged() {
    let robot = zoo("textbook_rpr");
    let q_true = [0.4, 0.35, -0.5];
    let t = fkine(&robot, &q_true).unwrap();
    let o = PenaltyOptions {
        max_iterations: 3,
        ..PenaltyOptions::default()
    };
    let r = ikine_penalty(&robot, &t, &[0.3, 0.3, -0.3], &o).unwrap();
    assert!(!r.converged && r.iterations == 3, "{r:?}");
    assert!(r.reason.starts_with("iteration limit"), "{}", r.reason);
    assert!(r.evaluations >= 3 * 4);
    let bad = PenaltyOptions {
        tolerance: 0.0,
        ..PenaltyOptions::default()
    };
    assert!(ikine_penalty(&robot, &t, &[0.3, 0.3, -0.3], &bad).is_err());
}
