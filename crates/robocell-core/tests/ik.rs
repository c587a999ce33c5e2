//! Inverse kinematics against forward kinematics, closed forms and the textbook's
//! worked examples (lecture 8).

#![allow(clippy::unwrap_used)] // helpers outside #[test] functions load zoo files

use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use robocell_core::ik::analytic::AnalyticSolver;
use robocell_core::ik::interp::{lagrange, lagrange_polynomial, CubicSpline};
use robocell_core::ik::inverse_transform::{zxz, zyz};
use robocell_core::ik::lm::residual;
use robocell_core::ik::track::{
    central_differences, line, path_deviation, track, JointLaw, TimeLaw, TrackOptions,
};
use robocell_core::ik::velocity::{jacobian_inverse, joint_rates, resolved_rate, RateOptions};
use robocell_core::ik::{
    ikine_a, ikine_lm, ikine_lm_batch, ikine_penalty, LmOptions, Mask, PenaltyOptions, Reason,
};
use robocell_core::kinematics::fkine;
use robocell_core::{Pose, Robot};
use std::f64::consts::PI;

use crate::common;
use common::{random_q, zoo};

const ZOO: [&str; 11] = [
    "cartesian_ppp",
    "cylindrical",
    "irb140",
    "panda",
    "puma560",
    "rp_arm",
    "scara",
    "stanford",
    "textbook_rpr",
    "two_link_planar",
    "ur5",
];

fn inside(robot: &Robot, q: &[f64]) -> bool {
    robot
        .joints
        .iter()
        .zip(q)
        .all(|(j, v)| *v >= j.limits[0] && *v <= j.limits[1])
}

#[test]
fn lm_round_trips_every_zoo_robot() {
    for name in ZOO {
        let robot = zoo(name);
        let mut fails = Vec::new();
        for seed in 0..60 {
            let q = random_q(&robot, seed + 1000);
            let t = fkine(&robot, &q).unwrap();
            let sol = ikine_lm(&robot, &t, None, &LmOptions::default()).unwrap();
            if !sol.success {
                fails.push((seed, sol.reason, sol.residual));
                continue;
            }
            assert!(inside(&robot, &sol.q), "{name}: {:?} outside limits", sol.q);
            assert!(
                sol.residual.position <= 1e-9 && sol.residual.angle <= 1e-9,
                "{name} {:?}",
                sol.residual
            );
            // independent check of the answer
            let r = residual(&robot, &sol.q, &t, None).unwrap();
            assert!(r.position <= 1e-9 && r.angle <= 1e-9);
            let tq = fkine(&robot, &sol.q).unwrap();
            assert!((tq.p - t.p).norm() <= 1e-9, "{name}");
            if robot.n() >= 6 {
                assert!((tq.r - t.r).abs().max() <= 1e-8, "{name}");
            }
        }
        assert!(fails.is_empty(), "{name}: failures {fails:?}");
    }
}

#[test]
fn lm_batch_equals_single_solves() {
    let robot = zoo("puma560");
    let targets: Vec<Pose> = (0..20)
        .map(|s| fkine(&robot, &random_q(&robot, s)).unwrap())
        .collect();
    let opts = LmOptions::default();
    let batch = ikine_lm_batch(&robot, &targets, None, &opts).unwrap();
    for (k, (t, b)) in targets.iter().zip(&batch).enumerate() {
        let single = ikine_lm(
            &robot,
            t,
            None,
            &LmOptions {
                seed: k as u64,
                ..opts.clone()
            },
        )
        .unwrap();
        assert_eq!(&single, b);
        assert!(b.success);
    }
}

#[test]
fn unreachable_target_is_reported_as_unreachable() {
    let robot = zoo("puma560");
    let t = Pose::trans(3.0, 0.0, 0.5); // Puma reaches < 1 m
    let sol = ikine_lm(
        &robot,
        &t,
        None,
        &LmOptions {
            max_searches: 5,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(!sol.success);
    assert_eq!(sol.reason, Reason::Unreachable);
    assert!(inside(&robot, &sol.q));
    assert_eq!(
        sol.searches, 0,
        "beyond the reach bound: decided without a search"
    );
    // within the bound but not reachable (inside the shoulder offset "hole" of a
    // position-only planar arm): decided by the searches
    let planar = zoo("two_link_planar");
    let hole = ikine_lm(
        &planar,
        &Pose::trans(0.05, 0.0, 0.0),
        None,
        &LmOptions::default(),
    )
    .unwrap();
    assert_eq!(hole.reason, Reason::Unreachable);
    assert!(hole.searches > 0);
    // the reach bound is a bound: FK never exceeds it
    for name in ZOO {
        let r = zoo(name);
        let (reach, origin) = robocell_core::ik::lm::reach(&r);
        for seed in 0..50 {
            let p = fkine(&r, &random_q(&r, seed)).unwrap().p;
            assert!(
                reach.is_infinite() || (p - origin).norm() <= reach + 1e-12,
                "{name}"
            );
        }
    }
    let sol = ikine_lm(
        &planar,
        &Pose::trans(1.5, 0.0, 0.0),
        None,
        &LmOptions::default(),
    )
    .unwrap();
    assert_eq!(sol.reason, Reason::Unreachable);
}

#[test]
fn target_reachable_only_outside_limits_is_joint_limits() {
    // Puma q5 limited to ±100°: a pose with q5 = 150° has no in-limit solution with the
    // same wrist (the other wrist branch has q5 = −150°, also outside).
    let robot = zoo("puma560");
    let q = [0.3, 0.5, -1.0, 0.2, 150f64.to_radians(), 0.1];
    let t = fkine(&robot, &q).unwrap();
    let sol = ikine_lm(
        &robot,
        &t,
        None,
        &LmOptions {
            max_searches: 20,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(!sol.success);
    assert_eq!(sol.reason, Reason::JointLimits);
    assert!(inside(&robot, &sol.q));
    // confirm with the closed form: all 8 candidates are dropped by limits
    let a = ikine_a(&robot, &t).unwrap();
    assert!(a.solutions.is_empty(), "{:?}", a.solutions);
    assert!(!a.dropped.is_empty());
    // R-P arm: radius 0.9 m needs q2 = 0.6 > 0.5 m stroke
    let rp = zoo("rp_arm");
    let sol = ikine_lm(
        &rp,
        &Pose::trans(0.0, 0.9, 0.0),
        None,
        &LmOptions::default(),
    )
    .unwrap();
    assert_eq!(sol.reason, Reason::JointLimits);
    assert!(sol.q[1] <= 0.5);
}

#[test]
fn redundant_panda_stays_near_preferred_posture() {
    let robot = zoo("panda");
    let q = random_q(&robot, 7);
    let t = fkine(&robot, &q).unwrap();
    let opts = LmOptions {
        posture: Some(q.clone()),
        posture_gain: 0.1,
        ..Default::default()
    };
    let sol = ikine_lm(&robot, &t, Some(&q), &opts).unwrap();
    assert!(sol.success);
    assert!(
        sol.q.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6),
        "{:?} vs {q:?}",
        sol.q
    );
}

#[test]
fn masks_for_short_arms() {
    // SCARA: auto mask = position + rotation about the vertical
    let robot = zoo("scara");
    assert!(matches!(Mask::auto(&robot), Mask::PositionAxis(_)));
    let q = random_q(&robot, 3);
    let t = fkine(&robot, &q).unwrap();
    let sol = ikine_lm(&robot, &t, None, &LmOptions::default()).unwrap();
    assert!(sol.success);
    let tq = fkine(&robot, &sol.q).unwrap();
    assert!((tq.r - t.r).abs().max() < 1e-9 && (tq.p - t.p).norm() < 1e-9);
    // Puma with position only: any orientation
    let puma = zoo("puma560");
    let target = Pose::trans(0.4, 0.2, 0.9);
    let sol = ikine_lm(
        &puma,
        &target,
        None,
        &LmOptions {
            mask: Some(Mask::Position),
            ..Default::default()
        },
    )
    .unwrap();
    assert!(sol.success);
    assert!((fkine(&puma, &sol.q).unwrap().p - target.p).norm() <= 1e-9);
    // position + approach: the tool z axis matches
    let q = random_q(&puma, 11);
    let t = fkine(&puma, &q).unwrap();
    let t2 = Pose::new(t.r * Pose::rot_z(0.7).r, t.p);
    let sol = ikine_lm(
        &puma,
        &t2,
        None,
        &LmOptions {
            mask: Some(Mask::PositionApproach),
            ..Default::default()
        },
    )
    .unwrap();
    assert!(sol.success);
    let tq = fkine(&puma, &sol.q).unwrap();
    assert!((tq.r.column(2) - t2.r.column(2)).norm() < 1e-8);
}

fn close_mod_2pi(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| {
        let d = (x - y).rem_euclid(2.0 * PI);
        d.min(2.0 * PI - d) < 1e-7
    })
}

#[test]
fn closed_forms_recover_the_configuration_and_verify_by_fk() {
    for name in [
        "puma560",
        "irb140",
        "stanford",
        "scara",
        "cartesian_ppp",
        "cylindrical",
        "two_link_planar",
        "rp_arm",
        "ur5",
    ] {
        let robot = zoo(name);
        let solver = AnalyticSolver::new(&robot).unwrap();
        for seed in 0..40 {
            let q = random_q(&robot, seed + 77);
            let t = fkine(&robot, &q).unwrap();
            let sols = solver.solve(&robot, &t);
            assert!(
                sols.solutions.iter().any(|s| close_mod_2pi(s, &q)),
                "{name}: {q:?} not among {:?} (dropped {:?})",
                sols.solutions,
                sols.dropped
            );
            for s in &sols.solutions {
                assert!(inside(&robot, s), "{name}");
                let tq = fkine(&robot, s).unwrap();
                assert!((tq.p - t.p).norm() < 1e-8, "{name}");
                if !sols.position_only {
                    assert!((tq.r - t.r).abs().max() < 1e-8, "{name}");
                }
            }
            for d in &sols.dropped {
                assert!(!d.joints.is_empty());
                assert!(d
                    .joints
                    .iter()
                    .all(|&i| d.q[i] < robot.joints[i].limits[0]
                        || d.q[i] > robot.joints[i].limits[1]));
            }
        }
    }
}

#[test]
fn puma_has_eight_solutions_without_limits() {
    let robot = zoo("puma560");
    let q = [0.2, 0.4, -0.6, 0.5, 0.7, 0.3];
    let t = fkine(&robot, &q).unwrap();
    let s = ikine_a(&robot, &t).unwrap();
    assert_eq!(s.solutions.len() + s.dropped.len(), 8, "{s:?}");
    let mut b = s.branches.clone();
    b.sort();
    b.dedup();
    assert_eq!(b.len(), s.branches.len());
    assert_eq!(s.method, "RRR angular + spherical wrist");
}

#[test]
fn closed_form_refuses_unsupported_geometry() {
    for name in ["panda", "textbook_rpr"] {
        let err = AnalyticSolver::new(&zoo(name)).unwrap_err().to_string();
        assert!(
            err.contains("no closed-form") && err.contains("ikine_LM"),
            "{err}"
        );
    }
}

#[test]
fn two_link_closed_form_matches_projection_equations() {
    let robot = zoo("two_link_planar"); // b1 = 0.5, b2 = 0.4
    let (b1, b2) = (0.5, 0.4);
    let (x, y) = (0.6, 0.3);
    let s = ikine_a(&robot, &Pose::trans(x, y, 0.0)).unwrap();
    assert_eq!(s.solutions.len(), 2);
    let c2 = (x * x + y * y - b1 * b1 - b2 * b2) / (2.0 * b1 * b2);
    for q in &s.solutions {
        assert!((q[1].cos() - c2).abs() < 1e-12);
        assert!((b1 * q[0].cos() + b2 * (q[0] + q[1]).cos() - x).abs() < 1e-12);
        assert!((b1 * q[0].sin() + b2 * (q[0] + q[1]).sin() - y).abs() < 1e-12);
    }
    assert!(s.solutions[0][1] * s.solutions[1][1] < 0.0, "both elbows");
}

#[test]
fn gimbal_inverse_transform_both_solutions() {
    let (phi, theta, psi) = (0.4, 0.9, -1.1);
    let m = Pose::rot_z(phi).r * Pose::rot_y(theta).r * Pose::rot_z(psi).r;
    let sols = zyz(&m);
    assert_eq!(sols.len(), 2);
    assert!(
        (sols[0][0] - phi).abs() < 1e-12
            && (sols[0][1] - theta).abs() < 1e-12
            && (sols[0][2] - psi).abs() < 1e-12
    );
    // textbook eqs. 8.22–8.24 (§8.5) by hand
    let (zx, zy) = (m[(0, 2)], m[(1, 2)]);
    assert!((sols[0][0] - zy.atan2(zx)).abs() < 1e-15);
    assert!((sols[1][0] - (phi + PI - 2.0 * PI)).abs() < 1e-12);
    assert!((sols[1][1] + theta).abs() < 1e-12);
    for [a, b, c] in sols {
        let back = Pose::rot_z(a).r * Pose::rot_y(b).r * Pose::rot_z(c).r;
        assert!((back - m).abs().max() < 1e-12);
    }
    let m2: Matrix3<f64> = Pose::rot_z(-0.3).r * Pose::rot_x(1.2).r * Pose::rot_z(2.0).r;
    let s2 = zxz(&m2);
    assert_eq!(s2.len(), 2);
    assert!(
        (s2[0][0] + 0.3).abs() < 1e-12
            && (s2[0][1] - 1.2).abs() < 1e-12
            && (s2[0][2] - 2.0).abs() < 1e-12
    );
    for [a, b, c] in s2 {
        let back = Pose::rot_z(a).r * Pose::rot_x(b).r * Pose::rot_z(c).r;
        assert!((back - m2).abs().max() < 1e-12);
    }
    // gimbal lock: one solution
    assert_eq!(zyz(&Pose::rot_z(0.5).r).len(), 1);
}

#[test]
fn lagrange_textbook_example() {
    let ts = [0.0, 2.0, 4.0];
    let ys = [50.0, 60.0, 40.0];
    let c = lagrange_polynomial(&ts, &ys).unwrap();
    assert!(
        (c[0] - 50.0).abs() < 1e-12 && (c[1] - 12.5).abs() < 1e-12 && (c[2] + 3.75).abs() < 1e-12,
        "{c:?}"
    );
    for t in [0.5, 1.0, 3.3] {
        let v = lagrange(&ts, &ys, t).unwrap();
        assert!((v - (-3.75 * t * t + 12.5 * t + 50.0)).abs() < 1e-12);
    }
}

#[test]
fn lagrange_oscillates_on_many_points_spline_does_not() {
    // Runge: f = 1/(1 + 25 x²) on 15 equally spaced points in [−1, 1]
    let ts: Vec<f64> = (0..15).map(|i| -1.0 + 2.0 * i as f64 / 14.0).collect();
    let f = |x: f64| 1.0 / (1.0 + 25.0 * x * x);
    let ys: Vec<f64> = ts.iter().map(|&x| f(x)).collect();
    let sp = CubicSpline::natural(&ts, &ys).unwrap();
    let (mut el, mut es) = (0.0f64, 0.0f64);
    for i in 0..=1000 {
        let x = -1.0 + 2.0 * i as f64 / 1000.0;
        el = el.max((lagrange(&ts, &ys, x).unwrap() - f(x)).abs());
        es = es.max((sp.eval(x) - f(x)).abs());
    }
    assert!(el > 1.0, "Lagrange error {el}");
    assert!(es < 0.05, "spline error {es}");
    // spline interpolates and reproduces a straight line exactly
    let lin: Vec<f64> = ts.iter().map(|x| 3.0 * x - 1.0).collect();
    let s2 = CubicSpline::natural(&ts, &lin).unwrap();
    assert!((s2.eval(0.123) - (3.0 * 0.123 - 1.0)).abs() < 1e-12);
    assert!((s2.eval_all(0.4).1 - 3.0).abs() < 1e-12);
}

#[test]
fn central_differences_match_textbook_formulas() {
    let t = [0.0, 2.0, 4.0, 6.0];
    let q: Vec<Vec<f64>> = t.iter().map(|&x| vec![x * x, 3.0 * x]).collect();
    let (qd, qdd) = central_differences(&t, &q).unwrap();
    // (q^{k+1} − q^{k−1}) / 2Δt and (q^{k+1} − 2q^k + q^{k−1}) / Δt²
    assert!((qd[1][0] - (16.0 - 0.0) / 4.0).abs() < 1e-12);
    assert!((qdd[2][0] - (36.0 - 32.0 + 4.0) / 4.0).abs() < 1e-12);
    assert!((qd[2][1] - 3.0).abs() < 1e-12 && qdd[1][1].abs() < 1e-12);
}

#[test]
fn rp_arm_inverse_jacobian_is_eq_8_16() {
    let robot = zoo("rp_arm");
    let l2 = 0.3;
    for (q1, q2) in [(0.3, 0.1), (-2.0, 0.45), (1.2, 0.0)] {
        let q = [q1, q2];
        let inv = jacobian_inverse(&robot, &q, None).unwrap();
        let r = l2 + q2;
        let expect = [[-q1.sin() / r, q1.cos() / r], [q1.cos(), q1.sin()]];
        for i in 0..2 {
            for j in 0..2 {
                assert!((inv[(i, j)] - expect[i][j]).abs() < 1e-12, "{inv}");
            }
        }
        let jm = robocell_core::ik::velocity::task_jacobian(&robot, &q, &[0, 1]).unwrap();
        assert!((jm.determinant() + r).abs() < 1e-12, "det J = −(l2 + q2)");
        let rates = joint_rates(&robot, &q, &[0.1, -0.2], None, &RateOptions::default()).unwrap();
        assert!(rates.exact && !rates.singular);
        assert!((rates.qd[0] - (expect[0][0] * 0.1 + expect[0][1] * -0.2)).abs() < 1e-12);
    }
}

#[test]
fn damped_rates_near_singularity_and_resolved_rate() {
    let robot = zoo("two_link_planar");
    // stretched arm: singular
    let r = joint_rates(
        &robot,
        &[0.0, 0.0],
        &[0.0, 0.1],
        None,
        &RateOptions::default(),
    )
    .unwrap();
    assert!(r.singular && !r.exact && r.manipulability < 1e-12);
    assert!(r.qd.iter().all(|v| v.is_finite()));
    // resolved rate on the R-P arm: constant radial velocity → q2 grows linearly
    let rp = zoo("rp_arm");
    let q0 = [0.4, 0.1];
    let (c, s) = (0.4f64.cos(), 0.4f64.sin());
    let t: Vec<f64> = (0..11).map(|k| 0.1 * k as f64).collect();
    let xd: Vec<Vec<f64>> = t.iter().map(|_| vec![0.2 * c, 0.2 * s]).collect();
    let tr = resolved_rate(&rp, &q0, &t, &xd, None, &RateOptions::default()).unwrap();
    let last = tr.q.last().unwrap();
    assert!(
        (last[0] - 0.4).abs() < 1e-12 && (last[1] - 0.3).abs() < 1e-12,
        "{last:?}"
    );
    assert!(tr.damped.is_empty());
}

#[test]
fn textbook_penalty_method_converges_on_rpr() {
    let robot = zoo("textbook_rpr");
    let q_true = [0.4, 0.35, -0.5];
    let t = fkine(&robot, &q_true).unwrap();
    let q0 = [0.3, 0.3, -0.3];
    let r = ikine_penalty(&robot, &t, &q0, &PenaltyOptions::default()).unwrap();
    assert!(r.converged, "{r:?}");
    assert!(r.criterion < 1e-12, "{r:?}");
    assert!(
        r.q.iter().zip(q_true).all(|(a, b)| (a - b).abs() < 1e-4),
        "{r:?}"
    );
    // penalty keeps a limited joint near its limit when the target lies beyond it
    let beyond = fkine(&robot, &[0.4, 0.65, -0.5]).unwrap(); // q2 max = 0.6 m
    let opts = PenaltyOptions {
        w1: vec![1.0],
        w2: vec![1.0],
        max_iterations: 5000,
        ..Default::default()
    };
    let r2 = ikine_penalty(&robot, &beyond, &q0, &opts).unwrap();
    assert!(r2.q[1] < 0.65 - 1e-3, "{r2:?}");
    assert!(r2.iterations > 0 && r2.objective >= r2.criterion);
}

#[test]
fn tracking_a_line_keeps_one_branch_and_reports_deviation() {
    let robot = zoo("puma560");
    let qa = [0.1, 0.6, -1.2, 0.3, 0.8, 0.2];
    let a = fkine(&robot, &qa).unwrap();
    let b = Pose::new(
        a.r * Pose::rot_x(0.3).r,
        a.p + Vector3::new(0.0, 0.25, -0.1),
    );
    let (t, poses) = line(&a, &b, 2.0, 21, TimeLaw::Cosine).unwrap();
    let tr = track(&robot, &t, &poses, Some(&qa), &TrackOptions::default()).unwrap();
    assert!(tr.success);
    assert!(
        tr.jumps
            .iter()
            .all(|j| j.kind != robocell_core::ik::track::JumpKind::BranchFlip),
        "{:?}",
        tr.jumps
    );
    assert!(close_mod_2pi(&tr.q[0], &qa));
    let pts: Vec<Vector3<f64>> = poses.iter().map(|p| p.p).collect();
    let d_lin = path_deviation(&robot, &t, &tr.q, &pts, JointLaw::Linear, 20).unwrap();
    assert!(d_lin.max > 0.0 && d_lin.max < 5e-3, "{d_lin:?}");
    // fewer points → larger deviation (the §8.3 trade-off)
    let idx: Vec<usize> = (0..21).step_by(5).collect();
    let t5: Vec<f64> = idx.iter().map(|&i| t[i]).collect();
    let q5: Vec<Vec<f64>> = idx.iter().map(|&i| tr.q[i].clone()).collect();
    let p5: Vec<Vector3<f64>> = idx.iter().map(|&i| pts[i]).collect();
    let d5 = path_deviation(&robot, &t5, &q5, &p5, JointLaw::Linear, 20).unwrap();
    assert!(d5.max > d_lin.max, "{} vs {}", d5.max, d_lin.max);
    let d_spline = path_deviation(&robot, &t, &tr.q, &pts, JointLaw::Spline, 20).unwrap();
    assert!(d_spline.max < 5e-3);
}

#[test]
fn proptest_lm_round_trip_puma_ur5_fixed_seed() {
    let mut runner = TestRunner::new_with_rng(
        Config {
            cases: 64,
            ..Config::default()
        },
        proptest::test_runner::TestRng::from_seed(
            proptest::test_runner::RngAlgorithm::ChaCha,
            &[7; 32],
        ),
    );
    let _ = RngSeed::Random; // seeds are fixed above
    for name in ["puma560", "ur5"] {
        let robot = zoo(name);
        let lims: Vec<[f64; 2]> = robot.qlim();
        let strat: Vec<_> = lims.iter().map(|[lo, hi]| *lo..*hi).collect();
        runner
            .run(&strat, |q| {
                let t = fkine(&robot, &q).unwrap();
                let sol = ikine_lm(&robot, &t, None, &LmOptions::default()).unwrap();
                prop_assert!(sol.success, "{name} {q:?} {:?}", sol.reason);
                prop_assert!(inside(&robot, &sol.q));
                Ok(())
            })
            .unwrap();
    }
}

#[test]
fn ur5_closed_form_has_eight_solutions() {
    let robot = zoo("ur5");
    let q = [0.3, -1.1, 1.4, -0.8, 1.2, 0.4];
    let t = fkine(&robot, &q).unwrap();
    let s = ikine_a(&robot, &t).unwrap();
    assert!(s.method.starts_with("UR-type"), "{}", s.method);
    assert_eq!(s.solutions.len(), 8, "{s:?}");
    assert!(s.solutions.iter().any(|x| close_mod_2pi(x, &q)));
    for x in &s.solutions {
        let tq = fkine(&robot, x).unwrap();
        assert!((tq.p - t.p).norm() < 1e-9 && (tq.r - t.r).abs().max() < 1e-9);
    }
}

#[test]
fn ikine_near_keeps_the_branch_along_a_cycle() {
    let robot = zoo("puma560");
    let q = [0.2, 0.4, -0.6, 0.5, 0.7, 0.3];
    let t = fkine(&robot, &q).unwrap();
    let all = ikine_a(&robot, &t).unwrap();
    let i = all
        .solutions
        .iter()
        .position(|s| close_mod_2pi(s, &q))
        .unwrap();
    let b = all.branches[i];
    // nearby poses on the same branch stay near q; nearest-to-reference too
    for k in 1..5 {
        let qk: Vec<f64> = q.iter().map(|v| v + 0.03 * k as f64).collect();
        let tk = fkine(&robot, &qk).unwrap();
        let by_branch =
            robocell_core::ik::ikine_near(&robot, &tk, None, Some(b), &LmOptions::default())
                .unwrap();
        assert!(by_branch.success && close_mod_2pi(&by_branch.q, &qk));
        let by_ref =
            robocell_core::ik::ikine_near(&robot, &tk, Some(&q), None, &LmOptions::default())
                .unwrap();
        assert!(by_ref.success && close_mod_2pi(&by_ref.q, &qk));
    }
    // without a closed form: LM from the reference keeps the nearby solution
    let panda = zoo("panda");
    let qp = random_q(&panda, 5);
    let qn: Vec<f64> = qp.iter().map(|v| v + 0.01).collect();
    let s = robocell_core::ik::ikine_near(
        &panda,
        &fkine(&panda, &qn).unwrap(),
        Some(&qp),
        None,
        &LmOptions::default(),
    )
    .unwrap();
    assert!(s.success && s.q.iter().zip(&qn).all(|(a, b)| (a - b).abs() < 0.05));
}

#[test]
fn never_success_outside_limits_near_the_boundaries() {
    // targets made by q with one joint slightly beyond its limit: either an in-limit
    // solution exists (another branch) or the reason is joint_limits — never a success
    // outside the limits.
    for name in ["puma560", "panda", "irb140", "rp_arm", "cylindrical"] {
        let robot = zoo(name);
        for seed in 0..25u64 {
            let mut q = random_q(&robot, seed + 500);
            let i = (seed as usize) % robot.n();
            let [lo, hi] = robot.joints[i].limits;
            if !(lo.is_finite() && hi.is_finite()) {
                continue;
            }
            q[i] = if seed % 2 == 0 { hi + 0.05 } else { lo - 0.05 };
            let t = fkine(&robot, &q).unwrap();
            let opts = LmOptions {
                max_searches: 20,
                ..Default::default()
            };
            let sol = ikine_lm(&robot, &t, None, &opts).unwrap();
            assert!(inside(&robot, &sol.q), "{name} {seed}: {:?}", sol.q);
            if sol.success {
                let r = residual(&robot, &sol.q, &t, None).unwrap();
                assert!(r.position <= 1e-9 && r.angle <= 1e-9);
            } else {
                assert!(
                    sol.reason == Reason::JointLimits,
                    "{name} {seed}: {:?}",
                    sol.reason
                );
            }
        }
    }
}
