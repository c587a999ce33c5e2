//! Dynamics against independent computations: the textbook's fig. 9.1 closed form
//! (lecture 9; the textbook prints q̇1² in F1 where q̇2² belongs), Lagrange's equations by
//! finite differences of the energies (Stanford arm, prismatic joint), the algorithms
//! against each other (RNEA columns vs CRBA, accel vs RNEA, C q̇ vs RNEA, Ṁ − 2C skew),
//! conservation of energy in free motion, Jᵀw for tool wrenches, standard vs modified DH.

#![allow(clippy::needless_range_loop)]

use nalgebra::{DMatrix, DVector, Vector3};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use robocell_core::dynamics::batch::{inertia_batch, rnea_batch};
use robocell_core::dynamics::coriolis::coriolis;
use robocell_core::dynamics::crba::inertia;
use robocell_core::dynamics::drive::drive_forces;
use robocell_core::dynamics::energy::energy;
use robocell_core::dynamics::forward::accel;
use robocell_core::dynamics::integrate::{
    fdyn, ComputedTorque, FdynOptions, FdynStatus, LimitAction, Method, PdController, Reference,
    TorqueTable, ZeroTorque,
};
use robocell_core::dynamics::rnea::{coriolis_vector, gravload, rnea};
use robocell_core::dynamics::{DynModel, Payload, Wrench};
use robocell_core::kinematics::{jacob0, jacobe};
use robocell_core::model::convert::convert;
use robocell_core::model::Convention;
use robocell_core::Robot;

use crate::common;
use common::zoo;

/// Zoo robots with mass data on every moving joint (irb140 has none).
const DYNAMIC_ZOO: &[&str] = &[
    "cartesian_ppp",
    "cylindrical",
    "panda",
    "puma560",
    "rp_arm",
    "scara",
    "stanford",
    "textbook_rpr",
    "two_link_planar",
    "ur5",
];

fn model(name: &str) -> DynModel {
    DynModel::new(&zoo(name)).unwrap()
}

/// Deterministic uniform numbers (LCG), seeded per test.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

fn random_state(m: &DynModel, rng: &mut Lcg) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let q = m
        .links
        .iter()
        .map(|l| {
            let [lo, hi] = if l.limits[0].is_finite() && l.limits[1].is_finite() {
                l.limits
            } else {
                [-3.0, 3.0]
            };
            rng.range(lo, hi)
        })
        .collect();
    let qd = (0..m.n()).map(|_| rng.range(-2.0, 2.0)).collect();
    let qdd = (0..m.n()).map(|_| rng.range(-3.0, 3.0)).collect();
    (q, qd, qdd)
}

fn mat(m: &DynModel, q: &[f64]) -> DMatrix<f64> {
    let n = m.n();
    let mut buf = vec![0.0; n * n];
    inertia(m, q, &mut buf).unwrap();
    DMatrix::from_row_slice(n, n, &buf)
}

fn cmat(m: &DynModel, q: &[f64], qd: &[f64]) -> DMatrix<f64> {
    let n = m.n();
    let mut buf = vec![0.0; n * n];
    coriolis(m, q, qd, &mut buf).unwrap();
    DMatrix::from_row_slice(n, n, &buf)
}

fn tau(m: &DynModel, q: &[f64], qd: &[f64], qdd: &[f64]) -> Vec<f64> {
    let mut t = vec![0.0; m.n()];
    rnea(m, q, qd, qdd, None, &mut t).unwrap();
    t
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}

// Fig. 9.1 parameters as the zoo file gives them.
const B1: f64 = 0.5;
const A1: f64 = 0.25;
const A2: f64 = 0.2;
const M1: f64 = 8.0;
const M2: f64 = 5.0;
const J1: f64 = 0.17;
const J2: f64 = 0.07;
const G: f64 = 9.81;

/// The textbook's F1, F2 (lecture 9.2) with the printed q̇1² in F1 corrected to q̇2².
fn fig_9_1(q: &[f64], qd: &[f64], qdd: &[f64]) -> [f64; 2] {
    let (q1, q2) = (q[0], q[1]);
    let js1 = J1 + J2 + M1 * A1 * A1 + M2 * (B1 * B1 + A2 * A2 + 2.0 * B1 * A2 * q2.cos());
    let js12 = J2 + M2 * A2 * A2 + M2 * B1 * A2 * q2.cos();
    let js2 = J2 + M2 * A2 * A2;
    let f1 = js1 * qdd[0] + js12 * qdd[1]
        - M2 * B1 * A2 * (2.0 * qd[0] * qd[1] + qd[1] * qd[1]) * q2.sin()
        + M1 * G * A1 * q1.cos()
        + M2 * G * (B1 * q1.cos() + A2 * (q1 + q2).cos());
    let f2 = js12 * qdd[0]
        + js2 * qdd[1]
        + M2 * A2 * (B1 * qd[0] * qd[0] * q2.sin() + G * (q1 + q2).cos());
    [f1, f2]
}

#[test]
fn fig_9_1_closed_form_equals_rnea_for_random_states() {
    let m = model("two_link_planar");
    let mut runner = TestRunner::new(Config {
        cases: 500,
        rng_seed: RngSeed::Fixed(91),
        ..Config::default()
    });
    runner
        .run(
            &(
                prop::array::uniform2(-3.1f64..3.1),
                prop::array::uniform2(-5.0f64..5.0),
                prop::array::uniform2(-20.0f64..20.0),
            ),
            |(q, qd, qdd)| {
                let t = tau(&m, &q, &qd, &qdd);
                let f = fig_9_1(&q, &qd, &qdd);
                prop_assert!(close(t[0], f[0], 1e-12), "F1 {} vs {}", t[0], f[0]);
                prop_assert!(close(t[1], f[1], 1e-12), "F2 {} vs {}", t[1], f[1]);
                // and the energies: K and Π of the textbook
                let e = energy(&m, &q, &qd).unwrap();
                let (q1, q2) = (q[0], q[1]);
                let js1 =
                    J1 + J2 + M1 * A1 * A1 + M2 * (B1 * B1 + A2 * A2 + 2.0 * B1 * A2 * q2.cos());
                let js12 = J2 + M2 * A2 * A2 + M2 * B1 * A2 * q2.cos();
                let js2 = J2 + M2 * A2 * A2;
                let k =
                    0.5 * js1 * qd[0] * qd[0] + js12 * qd[0] * qd[1] + 0.5 * js2 * qd[1] * qd[1];
                let p = M1 * G * A1 * q1.sin() + M2 * G * (B1 * q1.sin() + A2 * (q1 + q2).sin());
                prop_assert!(close(e.kinetic, k, 1e-12));
                prop_assert!(close(e.potential, p, 1e-12));
                Ok(())
            },
        )
        .unwrap();
}

#[test]
fn the_printed_f1_differs_from_rnea() {
    // The typo matters: with q̇1 ≠ q̇2 the printed (2 q̇1 q̇2 + q̇1²) term is wrong.
    let m = model("two_link_planar");
    let (q, qd, qdd) = ([0.3, 0.7], [1.5, -0.5], [0.0, 0.0]);
    let t = tau(&m, &q, &qd, &qdd);
    let printed =
        fig_9_1(&q, &qd, &qdd)[0] + M2 * B1 * A2 * (qd[1] * qd[1] - qd[0] * qd[0]) * q[1].sin();
    assert!((t[0] - printed).abs() > 0.1, "{} {}", t[0], printed);
}

#[test]
fn mass_matrix_is_spd_and_equals_rnea_columns() {
    for name in DYNAMIC_ZOO {
        let m = model(name).with_terms(false, false);
        let rigid = m.clone().with_gravity(Vector3::zeros());
        let n = m.n();
        let mut rng = Lcg(7);
        for _ in 0..20 {
            let (q, _, _) = random_state(&m, &mut rng);
            let mm = mat(&m, &q);
            assert!(
                (&mm - mm.transpose()).amax() < 1e-12,
                "{name}: M not symmetric"
            );
            let eig = mm.clone().symmetric_eigen();
            assert!(
                eig.eigenvalues.min() > 0.0,
                "{name}: M not PD: {}",
                eig.eigenvalues
            );
            for j in 0..n {
                let mut e = vec![0.0; n];
                e[j] = 1.0;
                let col = tau(&rigid, &q, &vec![0.0; n], &e);
                for i in 0..n {
                    assert!(
                        close(col[i], mm[(i, j)], 1e-12),
                        "{name}: M[{i},{j}] {} vs {}",
                        mm[(i, j)],
                        col[i]
                    );
                }
            }
        }
    }
}

#[test]
fn motor_inertia_adds_g2_jm_on_the_diagonal() {
    let robot = zoo("puma560");
    let with = DynModel::new(&robot).unwrap();
    let without = with.clone().with_terms(true, false);
    let q = [0.1, -0.4, 0.3, 0.5, -0.2, 0.8];
    let (a, b) = (mat(&with, &q), mat(&without, &q));
    for (i, j) in robot.joints.iter().enumerate() {
        let expected = j
            .motor
            .map_or(0.0, |mo| mo.gear_ratio * mo.gear_ratio * mo.inertia);
        assert!(expected > 0.0);
        for k in 0..6 {
            let d = a[(i, k)] - b[(i, k)];
            let want = if i == k { expected } else { 0.0 };
            assert!(
                (d - want).abs() < 1e-12,
                "M[{i},{k}] difference {d} vs {want}"
            );
        }
    }
}

#[test]
fn coriolis_matrix_gives_rnea_velocity_terms_and_mdot_minus_2c_is_skew() {
    for name in DYNAMIC_ZOO {
        let m = model(name);
        let n = m.n();
        let mut rng = Lcg(13);
        for _ in 0..20 {
            let (q, qd, _) = random_state(&m, &mut rng);
            let c = cmat(&m, &q, &qd);
            let mut cv = vec![0.0; n];
            coriolis_vector(&m, &q, &qd, &mut cv).unwrap();
            let cq = &c * DVector::from_column_slice(&qd);
            for i in 0..n {
                assert!(
                    close(cq[i], cv[i], 1e-11),
                    "{name}: (C q̇)[{i}] {} vs {}",
                    cq[i],
                    cv[i]
                );
            }
            // Ṁ by a central difference along q̇
            let eps = 1e-6;
            let qp: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a + eps * b).collect();
            let qm: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a - eps * b).collect();
            let mdot = (mat(&m, &qp) - mat(&m, &qm)) / (2.0 * eps);
            let s = &mdot - &c * 2.0;
            let skew = (&s + s.transpose()).amax();
            assert!(
                skew < 1e-6 * (1.0 + mdot.amax()),
                "{name}: Ṁ − 2C not skew ({skew})"
            );
        }
    }
}

#[test]
fn accel_inverts_rnea() {
    for name in DYNAMIC_ZOO {
        let m = model(name);
        let n = m.n();
        let mut rng = Lcg(17);
        for _ in 0..20 {
            let (q, qd, qdd) = random_state(&m, &mut rng);
            let t = tau(&m, &q, &qd, &qdd);
            let mut back = vec![0.0; n];
            accel(&m, &q, &qd, &t, None, &mut back).unwrap();
            for i in 0..n {
                assert!(
                    close(back[i], qdd[i], 1e-9),
                    "{name}: q̈[{i}] {} vs {}",
                    back[i],
                    qdd[i]
                );
            }
        }
    }
}

#[test]
fn gravload_is_the_gradient_of_the_potential_energy() {
    for name in DYNAMIC_ZOO {
        let m = model(name);
        let n = m.n();
        let mut rng = Lcg(19);
        let (q, _, _) = random_state(&m, &mut rng);
        let mut g = vec![0.0; n];
        gravload(&m, &q, &mut g).unwrap();
        let zero = vec![0.0; n];
        for i in 0..n {
            let h = 1e-6;
            let mut qp = q.clone();
            let mut qm = q.clone();
            qp[i] += h;
            qm[i] -= h;
            let d = (energy(&m, &qp, &zero).unwrap().potential
                - energy(&m, &qm, &zero).unwrap().potential)
                / (2.0 * h);
            assert!(
                (d - g[i]).abs() < 1e-6 * (1.0 + g[i].abs()),
                "{name}: g[{i}] {} vs ∂Π {}",
                g[i],
                d
            );
        }
    }
}

/// τ from Lagrange's equations with the energies as the only model: finite differences
/// of K(q, q̇) and Π(q) (independent of RNEA and CRBA).
fn lagrange_fd(m: &DynModel, q: &[f64], qd: &[f64], qdd: &[f64]) -> Vec<f64> {
    let n = m.n();
    let k = |q: &[f64], qd: &[f64]| energy(m, q, qd).unwrap().kinetic;
    let pe = |q: &[f64]| energy(m, q, &vec![0.0; n]).unwrap().potential;
    let h = 1e-5;
    // p_i(q, q̇) = ∂K/∂q̇_i (K is quadratic in q̇: the central difference is exact)
    let p = |q: &[f64], qd: &[f64], i: usize| {
        let mut a = qd.to_vec();
        let mut b = qd.to_vec();
        a[i] += 1.0;
        b[i] -= 1.0;
        (k(q, &a) - k(q, &b)) / 2.0
    };
    (0..n)
        .map(|i| {
            // d/dt p_i along (q̇, q̈)
            let qp: Vec<f64> = q.iter().zip(qd).map(|(a, b)| a + h * b).collect();
            let qm: Vec<f64> = q.iter().zip(qd).map(|(a, b)| a - h * b).collect();
            let vp: Vec<f64> = qd.iter().zip(qdd).map(|(a, b)| a + h * b).collect();
            let vm: Vec<f64> = qd.iter().zip(qdd).map(|(a, b)| a - h * b).collect();
            let dpdt = (p(&qp, &vp, i) - p(&qm, &vm, i)) / (2.0 * h);
            let mut a = q.to_vec();
            let mut b = q.to_vec();
            a[i] += h;
            b[i] -= h;
            let dkdq = (k(&a, qd) - k(&b, qd)) / (2.0 * h);
            let dpdq = (pe(&a) - pe(&b)) / (2.0 * h);
            dpdt - dkdq + dpdq
        })
        .collect()
}

#[test]
fn stanford_arm_matches_lagrange_equations_from_energies() {
    // Prismatic joint 3 and reflected motor inertia on (energy includes ½ G²J_m q̇²).
    let m = model("stanford").with_terms(false, true);
    let mut rng = Lcg(23);
    for _ in 0..20 {
        let (q, qd, qdd) = random_state(&m, &mut rng);
        let t = tau(&m, &q, &qd, &qdd);
        let l = lagrange_fd(&m, &q, &qd, &qdd);
        for i in 0..6 {
            assert!(
                (t[i] - l[i]).abs() < 1e-5 * (1.0 + t[i].abs()),
                "τ[{i}] {} vs Lagrange {}",
                t[i],
                l[i]
            );
        }
    }
    // the other prismatic robots as well
    for name in [
        "cartesian_ppp",
        "cylindrical",
        "rp_arm",
        "textbook_rpr",
        "scara",
    ] {
        let m = model(name);
        let mut rng = Lcg(29);
        let (q, qd, qdd) = random_state(&m, &mut rng);
        let t = tau(&m, &q, &qd, &qdd);
        let l = lagrange_fd(&m, &q, &qd, &qdd);
        for i in 0..m.n() {
            assert!(
                (t[i] - l[i]).abs() < 1e-5 * (1.0 + t[i].abs()),
                "{name} τ[{i}] {} vs {}",
                t[i],
                l[i]
            );
        }
    }
}

#[test]
fn friction_adds_viscous_and_coulomb_terms() {
    let robot = zoo("puma560");
    let with = DynModel::new(&robot).unwrap();
    let without = with.clone().with_terms(false, true);
    let (q, qd, qdd) = (
        [0.1, -0.4, 0.3, 0.5, -0.2, 0.8],
        [0.5, -0.3, 0.0, 1.0, -2.0, 0.2],
        [0.1; 6],
    );
    let a = tau(&with, &q, &qd, &qdd);
    let b = tau(&without, &q, &qd, &qdd);
    for (i, j) in robot.joints.iter().enumerate() {
        let s = if qd[i] > 0.0 {
            1.0
        } else if qd[i] < 0.0 {
            -1.0
        } else {
            0.0
        };
        let want = j.friction.viscous * qd[i] + j.friction.coulomb * s;
        assert!(((a[i] - b[i]) - want).abs() < 1e-12, "joint {i}");
    }
}

#[test]
fn standard_and_modified_dh_give_the_same_dynamics() {
    for name in ["puma560", "stanford", "panda", "two_link_planar", "scara"] {
        let robot = zoo(name);
        let other = match robot.convention {
            Convention::Standard => Convention::Modified,
            _ => Convention::Standard,
        };
        let Ok(desc) = convert(&robot.file, other) else {
            continue;
        };
        let conv = Robot::from_description(desc).unwrap();
        let (a, b) = (
            DynModel::new(&robot).unwrap(),
            DynModel::new(&conv).unwrap(),
        );
        let mut rng = Lcg(31);
        for _ in 0..10 {
            let (q, qd, qdd) = random_state(&a, &mut rng);
            let (ta, tb) = (tau(&a, &q, &qd, &qdd), tau(&b, &q, &qd, &qdd));
            for i in 0..a.n() {
                assert!(
                    close(ta[i], tb[i], 1e-10),
                    "{name}: τ[{i}] {} vs {}",
                    ta[i],
                    tb[i]
                );
            }
        }
    }
}

#[test]
fn tool_wrench_adds_jacobian_transpose_times_wrench() {
    for name in ["puma560", "panda", "stanford"] {
        let robot = zoo(name);
        let m = DynModel::new(&robot).unwrap();
        let n = m.n();
        let mut rng = Lcg(37);
        let (q, qd, qdd) = random_state(&m, &mut rng);
        let w = Wrench {
            force: Vector3::new(3.0, -2.0, 5.0),
            moment: Vector3::new(0.4, 0.1, -0.7),
        };
        let mut with = vec![0.0; n];
        rnea(&m, &q, &qd, &qdd, Some(&w), &mut with).unwrap();
        let without = tau(&m, &q, &qd, &qdd);
        let je = jacobe(&robot, &q).unwrap();
        let wv = DVector::from_column_slice(&[
            w.force.x, w.force.y, w.force.z, w.moment.x, w.moment.y, w.moment.z,
        ]);
        let jt = je.transpose() * wv;
        for i in 0..n {
            assert!(
                (with[i] - without[i] - jt[i]).abs() < 1e-10,
                "{name}: joint {i}"
            );
        }
    }
}

#[test]
fn point_payload_at_the_tool_adds_its_weight_through_the_jacobian() {
    let robot = zoo("panda");
    let m = DynModel::new(&robot).unwrap();
    let p = Payload {
        mass: 2.5,
        com: Vector3::zeros(),
        inertia: nalgebra::Matrix3::zeros(),
    };
    let loaded = m.with_payload(&p).unwrap();
    let q = [0.2, -0.5, 0.3, -1.8, 0.1, 1.4, 0.6];
    let (mut g0, mut g1) = (vec![0.0; 7], vec![0.0; 7]);
    gravload(&m, &q, &mut g0).unwrap();
    gravload(&loaded, &q, &mut g1).unwrap();
    let j = jacob0(&robot, &q).unwrap();
    let gw = robot.base.r * robot.gravity;
    for i in 0..7 {
        let lin = Vector3::new(j[(0, i)], j[(1, i)], j[(2, i)]);
        let want = -p.mass * lin.dot(&gw);
        assert!(
            (g1[i] - g0[i] - want).abs() < 1e-10,
            "joint {i}: {} vs {want}",
            g1[i] - g0[i]
        );
    }
    // and a payload with inertia equals a wrench of −(m a_c, I ω̇ + ω × Iω) at rest: the
    // static case reduces to the weight; M grows by the payload's inertia seen at the tool.
    let pi = Payload {
        mass: 1.0,
        com: Vector3::new(0.0, 0.0, 0.05),
        inertia: nalgebra::Matrix3::from_diagonal(&Vector3::new(0.01, 0.02, 0.03)),
    };
    let l2 = m.with_payload(&pi).unwrap();
    let d = mat(&l2, &q) - mat(&m, &q);
    assert!(
        d.symmetric_eigen().eigenvalues.min() > -1e-12,
        "payload must add a PSD inertia"
    );
}

#[test]
fn free_motion_conserves_energy_with_the_adaptive_integrator() {
    for name in ["two_link_planar", "puma560", "stanford"] {
        let base = model(name).with_terms(false, false);
        for gravity in [false, true] {
            let m = if gravity {
                base.clone()
            } else {
                base.clone().with_gravity(Vector3::zeros())
            };
            let n = m.n();
            let q0: Vec<f64> = m
                .links
                .iter()
                .map(|l| {
                    let [lo, hi] = l.limits;
                    if lo.is_finite() && hi.is_finite() {
                        0.5 * (lo + hi) + 0.1 * (hi - lo) * 0.3
                    } else {
                        0.3
                    }
                })
                .collect();
            let qd0: Vec<f64> = (0..n).map(|i| 0.5 - 0.15 * i as f64).collect();
            let opts = FdynOptions {
                method: Method::DormandPrince {
                    rtol: 1e-12,
                    atol: 1e-12,
                    max_step: f64::INFINITY,
                },
                t0: 0.0,
                t1: 30.0,
                on_limit: LimitAction::Ignore,
                ..FdynOptions::default()
            };
            let r = fdyn(&m, &q0, &qd0, &mut ZeroTorque, None, &opts).unwrap();
            assert_eq!(r.status, FdynStatus::Completed);
            assert!((r.t.last().unwrap() - 30.0).abs() < 1e-12);
            let e0 = energy(&m, &q0, &qd0).unwrap().total();
            let k0 = energy(&m, &q0, &qd0).unwrap().kinetic;
            let mut worst: f64 = 0.0;
            for s in 0..r.t.len() {
                let e = energy(&m, &r.q[s * n..s * n + n], &r.qd[s * n..s * n + n])
                    .unwrap()
                    .total();
                worst = worst.max((e - e0).abs());
            }
            let scale = if gravity {
                k0.max(e0.abs()).max(1.0)
            } else {
                k0
            };
            assert!(
                worst / scale < 1e-9,
                "{name} gravity={gravity}: energy drift {:e} (steps {})",
                worst / scale,
                r.accepted
            );
        }
    }
}

#[test]
fn rk4_and_dormand_prince_agree() {
    let m = model("two_link_planar");
    let q0 = [0.2, 0.4];
    let qd0 = [0.0, 0.0];
    let opts_rk = FdynOptions {
        method: Method::Rk4 { dt: 1e-3 },
        t0: 0.0,
        t1: 1.0,
        on_limit: LimitAction::Ignore,
        ..FdynOptions::default()
    };
    let opts_dp = FdynOptions {
        method: Method::DormandPrince {
            rtol: 1e-10,
            atol: 1e-12,
            max_step: 0.1,
        },
        ..opts_rk
    };
    let a = fdyn(&m, &q0, &qd0, &mut ZeroTorque, None, &opts_rk).unwrap();
    let b = fdyn(&m, &q0, &qd0, &mut ZeroTorque, None, &opts_dp).unwrap();
    assert_eq!(a.t.len(), 1001);
    let (qa, qb) = (&a.q[a.q.len() - 2..], &b.q[b.q.len() - 2..]);
    for i in 0..2 {
        assert!((qa[i] - qb[i]).abs() < 1e-8, "{qa:?} vs {qb:?}");
    }
    // q̈ and τ recorded with the state
    let k = a.t.len() / 2;
    let mut qdd = [0.0; 2];
    accel(
        &m,
        &a.q[2 * k..2 * k + 2],
        &a.qd[2 * k..2 * k + 2],
        &a.tau[2 * k..2 * k + 2],
        None,
        &mut qdd,
    )
    .unwrap();
    assert!((qdd[0] - a.qdd[2 * k]).abs() < 1e-12);
}

#[test]
fn torque_table_of_gravity_holds_the_arm() {
    let m = model("two_link_planar");
    let q0 = [0.3, -0.6];
    let mut g = [0.0; 2];
    gravload(&m, &q0, &mut g).unwrap();
    let mut table = TorqueTable::new(vec![0.0, 2.0], vec![g[0], g[1], g[0], g[1]], 2).unwrap();
    let opts = FdynOptions {
        t1: 2.0,
        ..FdynOptions::default()
    };
    let r = fdyn(&m, &q0, &[0.0, 0.0], &mut table, None, &opts).unwrap();
    let last = &r.q[r.q.len() - 2..];
    assert!(
        (last[0] - q0[0]).abs() < 1e-7 && (last[1] - q0[1]).abs() < 1e-7,
        "{last:?}"
    );
}

/// Quintic point-to-point samples q(t), q̇(t), q̈(t).
fn quintic(
    q0: &[f64],
    q1: &[f64],
    tf: f64,
    samples: usize,
) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let n = q0.len();
    let (mut t, mut q, mut qd, mut qdd) = (vec![], vec![], vec![], vec![]);
    for k in 0..samples {
        let s = k as f64 / (samples - 1) as f64;
        t.push(s * tf);
        let (p, v, a) = (
            10.0 * s.powi(3) - 15.0 * s.powi(4) + 6.0 * s.powi(5),
            (30.0 * s.powi(2) - 60.0 * s.powi(3) + 30.0 * s.powi(4)) / tf,
            (60.0 * s - 180.0 * s.powi(2) + 120.0 * s.powi(3)) / (tf * tf),
        );
        for j in 0..n {
            let d = q1[j] - q0[j];
            q.push(q0[j] + d * p);
            qd.push(d * v);
            qdd.push(d * a);
        }
    }
    (t, q, qd, qdd)
}

#[test]
fn computed_torque_tracks_a_planned_move_and_pd_lags_it() {
    let m = model("puma560");
    let q0 = [0.0, -0.5, 0.5, 0.0, 0.3, 0.0];
    let q1 = [1.0, 0.2, -0.3, 0.5, -0.4, 1.0];
    let (t, q, qd, qdd) = quintic(&q0, &q1, 1.5, 301);
    let reference = Reference::new(t.clone(), q.clone(), qd.clone(), qdd.clone(), 6).unwrap();
    let kp = vec![400.0; 6];
    let kd = vec![40.0; 6];
    let mut ct = ComputedTorque::new(reference.clone(), kp.clone(), kd.clone(), &m).unwrap();
    let opts = FdynOptions {
        t1: 1.5,
        method: Method::DormandPrince {
            rtol: 1e-9,
            atol: 1e-11,
            max_step: 0.01,
        },
        ..FdynOptions::default()
    };
    let r = fdyn(&m, &q0, &[0.0; 6], &mut ct, None, &opts).unwrap();
    let end = &r.q[r.q.len() - 6..];
    for j in 0..6 {
        assert!(
            (end[j] - q1[j]).abs() < 1e-4,
            "CT joint {j}: {} vs {}",
            end[j],
            q1[j]
        );
    }
    let mut pd = PdController::new(reference, kp, kd, Some(&m)).unwrap();
    let r = fdyn(&m, &q0, &[0.0; 6], &mut pd, None, &opts).unwrap();
    let mid = r.t.iter().position(|&x| x >= 0.75).unwrap();
    let err: f64 = (0..6)
        .map(|j| (r.q[mid * 6 + j] - q[150 * 6 + j]).abs())
        .fold(0.0, f64::max);
    assert!(err > 1e-3, "PD without feed-forward should lag ({err})");
}

#[test]
fn falling_arm_stops_at_its_joint_limit() {
    let robot = zoo("two_link_planar");
    let m = DynModel::new(&robot).unwrap();
    let q0 = [0.0, 2.5];
    for method in [
        Method::Rk4 { dt: 1e-3 },
        Method::DormandPrince {
            rtol: 1e-9,
            atol: 1e-12,
            max_step: 0.05,
        },
    ] {
        let opts = FdynOptions {
            t1: 3.0,
            method,
            on_limit: LimitAction::Stop,
            ..FdynOptions::default()
        };
        let r = fdyn(&m, &q0, &[0.0, 0.0], &mut ZeroTorque, None, &opts).unwrap();
        assert_eq!(r.status, FdynStatus::LimitReached);
        let ev = r.events[0];
        // the elbow folds down onto its lower limit (−170°) after about 0.66 s
        assert_eq!(ev.joint, 1);
        assert!(!ev.upper && ev.qd < 0.0);
        assert!((ev.t - 0.6638).abs() < 1e-3, "{}", ev.t);
        let q2 = r.q[r.q.len() - 1];
        assert!((q2 - robot.joints[1].limits[0]).abs() < 1e-6, "{q2}");
        assert!((r.t.last().unwrap() - ev.t).abs() < 1e-9);
    }
    let report = FdynOptions {
        t1: 3.0,
        on_limit: LimitAction::Report,
        ..FdynOptions::default()
    };
    let r = fdyn(&m, &q0, &[0.0, 0.0], &mut ZeroTorque, None, &report).unwrap();
    assert_eq!(r.status, FdynStatus::Completed);
    assert!(!r.events.is_empty());
}

#[test]
fn drive_forces_statistics() {
    let m = model("two_link_planar");
    // holding still: F = g(q), RMS = |g|, no work
    let q = [0.3, -0.2];
    let mut g = [0.0; 2];
    gravload(&m, &q, &mut g).unwrap();
    let t: Vec<f64> = (0..11).map(|k| k as f64 * 0.1).collect();
    let qs: Vec<f64> = (0..11).flat_map(|_| q).collect();
    let zeros = vec![0.0; 22];
    let d = drive_forces(&m, &t, &qs, &zeros, &zeros, None).unwrap();
    for (j, gj) in g.iter().enumerate() {
        assert!((d.rms[j] - gj.abs()).abs() < 1e-12);
        assert!((d.peak[j] - gj.abs()).abs() < 1e-12);
        assert_eq!(d.work[j], 0.0);
    }
    assert!(d.ok());
    // a fast move exceeds the 100 N·m / 50 N·m limits; net work = ΔK + ΔΠ
    let (t, q, qd, qdd) = quintic(&[-1.0, 0.5], &[1.2, -0.8], 0.4, 2001);
    let d = drive_forces(&m, &t, &q, &qd, &qdd, None).unwrap();
    assert!(!d.ok());
    let v = d.violations[0];
    assert!(v.peak > v.limit && v.t_start <= v.t_peak && v.t_peak <= v.t_end);
    let e0 = energy(&m, &q[..2], &qd[..2]).unwrap().total();
    let e1 = energy(&m, &q[q.len() - 2..], &qd[qd.len() - 2..])
        .unwrap()
        .total();
    let w: f64 = d.work.iter().sum();
    assert!(
        (w - (e1 - e0)).abs() < 1e-4 * (1.0 + w.abs()),
        "work {w} vs ΔE {}",
        e1 - e0
    );
    for j in 0..2 {
        assert!(d.work_positive[j] >= d.work[j] - 1e-12);
        assert!(d.rms[j] <= d.peak[j]);
    }
}

#[test]
fn batches_equal_single_calls() {
    let m = model("panda");
    let n = 7;
    let mut rng = Lcg(41);
    let rows = 1000;
    let (mut q, mut qd, mut qdd) = (vec![], vec![], vec![]);
    for _ in 0..rows {
        let (a, b, c) = random_state(&m, &mut rng);
        q.extend(a);
        qd.extend(b);
        qdd.extend(c);
    }
    let mut t = vec![0.0; rows * n];
    rnea_batch(&m, &q, &qd, &qdd, None, &mut t).unwrap();
    let mut mm = vec![0.0; rows * n * n];
    inertia_batch(&m, &q, &mut mm).unwrap();
    for r in [0, 1, 255, 256, 999] {
        let s = tau(
            &m,
            &q[r * n..r * n + n],
            &qd[r * n..r * n + n],
            &qdd[r * n..r * n + n],
        );
        assert_eq!(&t[r * n..r * n + n], &s[..]);
        let mr = mat(&m, &q[r * n..r * n + n]);
        for i in 0..n {
            for j in 0..n {
                assert_eq!(mm[r * n * n + i * n + j], mr[(i, j)]);
            }
        }
    }
}

#[test]
fn bad_inputs_are_errors_not_panics() {
    let m = model("puma560");
    let mut t = vec![0.0; 6];
    let e = rnea(&m, &[0.0; 5], &[0.0; 6], &[0.0; 6], None, &mut t).unwrap_err();
    assert!(
        e.to_string()
            .contains("q has 5 values, the robot has 6 joints"),
        "{e}"
    );
    let e = rnea(&m, &[0.0; 6], &[f64::NAN; 6], &[0.0; 6], None, &mut t).unwrap_err();
    assert!(e.to_string().contains("qd[0]"), "{e}");
    let mut out = vec![0.0; 12];
    let e = rnea_batch(&m, &[0.0; 12], &[0.0; 12], &[0.0; 6], None, &mut out).unwrap_err();
    assert!(e.to_string().contains("qdd has 1 rows, q has 2"), "{e}");
    let e = TorqueTable::new(vec![0.0, 0.0], vec![0.0; 12], 6)
        .err()
        .unwrap();
    assert!(e.to_string().contains("must increase"), "{e}");
    let bad = Payload {
        mass: -1.0,
        com: Vector3::zeros(),
        inertia: nalgebra::Matrix3::zeros(),
    };
    assert!(m.with_payload(&bad).is_err());
    let irb = DynModel::new(&zoo("irb140")).unwrap();
    let mut qdd = vec![0.0; 6];
    let e = accel(&irb, &[0.0; 6], &[0.0; 6], &[0.0; 6], None, &mut qdd).unwrap_err();
    assert!(e.to_string().contains("not positive definite"), "{e}");
}
