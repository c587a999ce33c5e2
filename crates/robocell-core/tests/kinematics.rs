//! Kinematics against independent computations: the textbook's R-P-R closed form,
//! reference FK values computed by a separate numpy script (reference/fk), standard vs
//! modified DH, Jacobians and the Ω method against finite differences.

use nalgebra::{Matrix4, Vector3};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use robocell_core::kinematics::{fkine, fkine_all, jacob0, jacobe, omega_tdot, point_velocity};
use robocell_core::model::convert::convert;
use robocell_core::model::{Convention, JointKind};
use robocell_core::structure::analyse;
use robocell_core::Robot;

use crate::common;
use common::{random_q, zoo, zoo_names};

fn m4(p: &robocell_core::Pose) -> Matrix4<f64> {
    let m = p.to_matrix();
    Matrix4::from_fn(|i, j| m[i][j])
}

#[test]
fn every_zoo_robot_loads_and_cites_its_source() {
    let names = zoo_names();
    assert!(names.len() >= 11, "{names:?}");
    for name in names {
        let r = zoo(&name);
        assert!(
            r.source.as_deref().is_some_and(|s| s.len() > 10),
            "{name} has no source"
        );
    }
}

#[test]
fn fk_matches_independent_reference_values() {
    for name in zoo_names() {
        let path = common::root().join(format!("reference/fk/{name}.json"));
        let text = std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("missing {path:?}"));
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let robot = zoo(&name);
        for case in v["cases"].as_array().unwrap() {
            let q: Vec<f64> = case["q"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            let t = m4(&fkine(&robot, &q).unwrap());
            for i in 0..4 {
                for j in 0..4 {
                    let want = case["T"][i][j].as_f64().unwrap();
                    assert!(
                        (t[(i, j)] - want).abs() < 1e-12,
                        "{name} q={q:?} T[{i}][{j}] {} vs {want}",
                        t[(i, j)]
                    );
                }
            }
        }
    }
}

#[test]
fn rpr_arm_matches_hand_derived_closed_form() {
    // T03 of fig. 5.2 derived by hand from the table (θ2 = π, α2 = π/2, α3 = −π/2).
    let robot = zoo("textbook_rpr");
    let (a2, a3) = (0.25, 0.15);
    let mut runner = TestRunner::new(Config {
        cases: 300,
        rng_seed: RngSeed::Fixed(11),
        ..Config::default()
    });
    runner
        .run(
            &(-3.0f64..3.0, 0.1f64..0.6, -2.0f64..2.0),
            |(q1, q2, q3)| {
                let t = m4(&fkine(&robot, &[q1, q2, q3]).unwrap());
                let (c1, s1, c3, s3) = (q1.cos(), q1.sin(), q3.cos(), q3.sin());
                let want = Matrix4::new(
                    -c1 * c3,
                    s1,
                    c1 * s3,
                    -c1 * (a2 + a3 * c3),
                    -s1 * c3,
                    -c1,
                    s1 * s3,
                    -s1 * (a2 + a3 * c3),
                    s3,
                    0.0,
                    c3,
                    q2 + a3 * s3,
                    0.0,
                    0.0,
                    0.0,
                    1.0,
                );
                prop_assert!((t - want).abs().max() < 1e-12);
                Ok(())
            },
        )
        .unwrap();
}

#[test]
fn standard_and_modified_dh_give_the_same_fk_and_round_trip() {
    for name in zoo_names() {
        let robot = zoo(&name);
        let other = match robot.convention {
            Convention::Standard => Convention::Modified,
            Convention::Modified => Convention::Standard,
            Convention::General => continue,
        };
        let converted = Robot::from_description(convert(&robot.file, other).unwrap()).unwrap();
        let back =
            Robot::from_description(convert(&converted.file, robot.convention).unwrap()).unwrap();
        for seed in 0..20 {
            let q = random_q(&robot, seed);
            let t0 = m4(&fkine(&robot, &q).unwrap());
            assert!(
                (t0 - m4(&fkine(&converted, &q).unwrap())).abs().max() < 1e-12,
                "{name}"
            );
            assert!(
                (t0 - m4(&fkine(&back, &q).unwrap())).abs().max() < 1e-12,
                "{name}"
            );
        }
        // the joint axes are the same lines in both conventions
        let q = random_q(&robot, 99);
        let j0 = jacob0(&robot, &q).unwrap();
        let j1 = jacob0(&converted, &q).unwrap();
        assert!((j0 - j1).abs().max() < 1e-12, "{name}");
    }
}

#[test]
fn jacobian_matches_central_differences_on_every_zoo_robot() {
    let h = 1e-6;
    for name in zoo_names() {
        let robot = zoo(&name);
        for seed in 0..10 {
            let q = random_q(&robot, seed);
            let j = jacob0(&robot, &q).unwrap();
            let t = fkine(&robot, &q).unwrap();
            for i in 0..robot.n() {
                let mut qp = q.clone();
                let mut qm = q.clone();
                qp[i] += h;
                qm[i] -= h;
                let (tp, tm) = (fkine(&robot, &qp).unwrap(), fkine(&robot, &qm).unwrap());
                let v = (tp.p - tm.p) / (2.0 * h);
                // ω̂ = Ṙ Rᵀ
                let w_hat = (tp.r - tm.r) / (2.0 * h) * t.r.transpose();
                let w = Vector3::new(w_hat[(2, 1)], w_hat[(0, 2)], w_hat[(1, 0)]);
                for r in 0..3 {
                    assert!((j[(r, i)] - v[r]).abs() < 1e-7, "{name} lin col {i}");
                    assert!((j[(r + 3, i)] - w[r]).abs() < 1e-7, "{name} ang col {i}");
                }
            }
            // jacobe is jacob0 on tool axes
            let je = jacobe(&robot, &q).unwrap();
            for c in 0..robot.n() {
                let lin = t.r.transpose() * Vector3::new(j[(0, c)], j[(1, c)], j[(2, c)]);
                assert!((lin - Vector3::new(je[(0, c)], je[(1, c)], je[(2, c)])).norm() < 1e-12);
            }
        }
    }
}

#[test]
fn omega_method_matches_finite_differences() {
    let h = 1e-6;
    for name in zoo_names() {
        let robot = zoo(&name);
        let q = random_q(&robot, 3);
        let qd: Vec<f64> = (0..robot.n()).map(|i| 0.3 - 0.1 * i as f64).collect();
        let td = omega_tdot(&robot, &q, &qd).unwrap();
        let qp: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a + h * b).collect();
        let qm: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a - h * b).collect();
        let fd = (m4(&fkine(&robot, &qp).unwrap()) - m4(&fkine(&robot, &qm).unwrap())) / (2.0 * h);
        assert!(
            (td.tdot - fd).abs().max() < 1e-7,
            "{name} {}",
            (td.tdot - fd).abs().max()
        );
        // V equals the linear part of J q̇
        let v = jacob0(&robot, &q).unwrap() * nalgebra::DVector::from_vec(qd.clone());
        assert!((td.speed - v.rows(0, 3).norm()).abs() < 1e-9, "{name}");
    }
}

#[test]
fn point_velocity_of_the_last_link_origin_matches_jacobian_without_tool() {
    let robot = zoo("puma560");
    let q = random_q(&robot, 5);
    let qd = vec![0.2, -0.1, 0.3, 0.4, -0.5, 0.6];
    let (v, w) = point_velocity(&robot, &q, &qd, robot.n(), &Vector3::zeros()).unwrap();
    let frames = fkine_all(&robot, &q).unwrap();
    let h = 1e-6;
    let qp: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a + h * b).collect();
    let qm: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a - h * b).collect();
    let pp = fkine_all(&robot, &qp).unwrap()[robot.n()].p;
    let pm = fkine_all(&robot, &qm).unwrap()[robot.n()].p;
    assert!((v - (pp - pm) / (2.0 * h)).norm() < 1e-8);
    let j = jacob0(&robot, &q).unwrap() * nalgebra::DVector::from_vec(qd);
    assert!((w - j.rows(3, 3)).norm() < 1e-12);
    assert_eq!(frames.len(), robot.n() + 1);
}

#[test]
fn structure_classes_come_from_geometry() {
    let class = |name: &str| analyse(&zoo(name)).coordinate_system;
    assert_eq!(class("cartesian_ppp"), "rectangular");
    assert_eq!(class("cylindrical"), "cylindrical");
    assert_eq!(class("stanford"), "spherical");
    assert_eq!(class("puma560"), "angular");
    assert_eq!(class("scara"), "cylindrical");
    assert_eq!(class("two_link_planar"), "angular");
    let puma = analyse(&zoo("puma560"));
    assert_eq!(puma.dof, 6);
    assert!(puma.wrist.starts_with("spherical wrist"), "{}", puma.wrist);
    assert!(puma.spatial_motion);
    let rpr = analyse(&zoo("textbook_rpr"));
    assert_eq!(rpr.scheme, "RPR");
    assert!(rpr.spatial_motion, "{:?}", rpr.spatial_conditions);
}

#[test]
fn prismatic_and_revolute_kinds_follow_the_table() {
    let r = zoo("stanford");
    assert_eq!(r.scheme(), "RRPRRR");
    assert_eq!(r.joints[2].kind, JointKind::Prismatic);
}
