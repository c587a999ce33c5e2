//! Inverse problem, virtual rotations, orientation forms, Jacobian and forces.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use crate::common;

use common::{hexapod, v};
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use robocell_parallel::inverse::{ik_batch, PoseForm};
use robocell_parallel::jacobian::{leg_forces, leg_from_twist, singularity, twist_from_legs};
use robocell_parallel::orientation::{
    rot_x, rot_y, rot_z, rotation_to_quaternion, rotation_to_rpy,
};
use robocell_parallel::virtual_rotations::{
    leg_lengths_textbook, m03, rotation_fast, rotation_to_triple, virtual_angles,
    virtual_angles_checked, TripleFault,
};
use robocell_parallel::{Orientation, Pose};

fn runner() -> TestRunner {
    TestRunner::new_with_rng(
        Config::with_cases(256),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]),
    )
}

/// Triple of the rotation with virtual angles φ (inside the asin branch).
fn triple_of(phi: [f64; 3]) -> [f64; 3] {
    let m = m03(phi);
    [m[(0, 2)].acos(), m[(1, 2)].acos(), m[(0, 1)].acos()]
}

#[test]
fn virtual_rotations_equal_p_plus_r_b() {
    let pod = hexapod();
    let h = 1.5;
    runner()
        .run(
            &(-0.2..0.2f64, -0.2..0.2f64, 0.4..0.8f64, -h..h, -h..h, -h..h),
            |(x, y, z, fx, fy, fz)| {
                let t = triple_of([fx, fy, fz]);
                let p = v(x, y, z);
                let q_text = leg_lengths_textbook(pod.base(), pod.platform(), &p, t).unwrap();
                // Direct computation p + R·B_i with R = Rx·Ry·Rz built independently.
                let r = rot_x(fx) * rot_y(fy) * rot_z(fz);
                for i in 0..6 {
                    let d = (p + r * pod.platform()[i] - pod.base()[i]).norm();
                    prop_assert!(
                        (q_text[i] - d).abs() < 1e-12,
                        "leg {i}: {} vs {d}",
                        q_text[i]
                    );
                }
                // The recovered virtual angles are the ones that built the triple.
                let phi = virtual_angles(t).unwrap();
                prop_assert!(
                    (phi[0] - fx).abs() < 1e-7
                        && (phi[1] - fy).abs() < 1e-7
                        && (phi[2] - fz).abs() < 1e-7
                );
                // Fast path = literal product.
                let fast = rotation_fast(t).unwrap();
                prop_assert!((fast - m03(phi)).abs().max() < 1e-14);
                Ok(())
            },
        )
        .unwrap();
}

#[test]
fn asin_branch_edges() {
    let d = f64::to_radians;
    // Identity.
    assert!(virtual_angles([d(90.0), d(90.0), d(90.0)])
        .unwrap()
        .iter()
        .all(|a| a.abs() < 1e-15));
    // φx = +90° exactly: cos y0^zC = −cos φy. With φy = 0, y0^zC = 180°.
    let phi = virtual_angles([d(90.0), d(180.0), d(90.0)]).unwrap();
    assert!((phi[0] - d(90.0)).abs() < 1e-12);
    let phi = virtual_angles([d(90.0), 0.0, d(90.0)]).unwrap();
    assert!((phi[0] + d(90.0)).abs() < 1e-12);
    // Gimbal lock: Z_C along X_0.
    assert_eq!(
        virtual_angles_checked([0.0, d(90.0), d(90.0)]),
        Err(TripleFault::GimbalLock)
    );
    assert_eq!(
        virtual_angles_checked([d(180.0), d(90.0), d(90.0)]),
        Err(TripleFault::GimbalLock)
    );
    // No solution: cos² 45° + cos² 30° = 0.5 + 0.75 > 1.
    assert_eq!(
        virtual_angles_checked([d(45.0), d(30.0), d(90.0)]),
        Err(TripleFault::NoSolutionX)
    );
    assert_eq!(
        virtual_angles_checked([d(45.0), d(90.0), d(30.0)]),
        Err(TripleFault::NoSolutionZ)
    );
    // Exactly on the boundary cos²a + cos²b = 1 (45°, 45°) is valid: φx = −90°.
    let phi = virtual_angles([d(45.0), d(45.0), d(90.0)]).unwrap();
    assert!((phi[0] + d(90.0)).abs() < 1e-6, "{phi:?}");
    // Out of [0, 180°].
    assert_eq!(
        virtual_angles_checked([-0.1, d(90.0), d(90.0)]),
        Err(TripleFault::OutOfRange(0))
    );
    assert_eq!(
        virtual_angles_checked([d(90.0), d(90.0), d(181.0)]),
        Err(TripleFault::OutOfRange(2))
    );
    assert_eq!(
        virtual_angles_checked([f64::NAN, 1.0, 1.0]),
        Err(TripleFault::NonFinite)
    );
    let msg = virtual_angles([d(45.0), d(30.0), d(90.0)])
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("cos²x0^zC + cos²y0^zC = 1.250000 > 1"),
        "{msg}"
    );
}

#[test]
fn triple_outside_branch_is_reported() {
    // Tilt 120° about X: cos φx < 0, the triple would map to another orientation.
    let r = rot_x(f64::to_radians(120.0));
    let err = rotation_to_triple(&r).unwrap_err().to_string();
    assert!(err.contains("outside the asin branch"), "{err}");
    // Inside the branch the triple round-trips.
    let r = rot_x(0.3) * rot_y(-0.4) * rot_z(0.5);
    let t = rotation_to_triple(&r).unwrap();
    assert!((m03(virtual_angles(t).unwrap()) - r).abs().max() < 1e-12);
}

#[test]
fn orientation_forms_agree() {
    let r = rot_z(0.3) * rot_y(-0.2) * rot_x(0.1);
    let rpy = rotation_to_rpy(&r);
    assert!(
        (rpy[0] - 0.1).abs() < 1e-12
            && (rpy[1] + 0.2).abs() < 1e-12
            && (rpy[2] - 0.3).abs() < 1e-12
    );
    let qt = rotation_to_quaternion(&r);
    let from_q = Orientation::Quaternion(qt).to_rotation().unwrap();
    assert!((from_q - r).abs().max() < 1e-12);
    // Quaternion of a rotation by θ about Z: [cos θ/2, 0, 0, sin θ/2].
    let th: f64 = 0.7;
    let rq = Orientation::Quaternion([(th / 2.0).cos(), 0.0, 0.0, (th / 2.0).sin()])
        .to_rotation()
        .unwrap();
    assert!((rq - rot_z(th)).abs().max() < 1e-12);
    let zxz = Orientation::Zxz([0.2, 0.3, 0.4]).to_rotation().unwrap();
    assert!((zxz - rot_z(0.2) * rot_x(0.3) * rot_z(0.4)).abs().max() < 1e-15);
    // Matrix checks.
    let bad = Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0);
    assert!(Orientation::Matrix(bad)
        .to_rotation()
        .unwrap_err()
        .to_string()
        .contains("determinant −1"));
    assert!(Orientation::Quaternion([0.0; 4]).to_rotation().is_err());
}

#[test]
fn batch_equals_single_and_reports_faults() {
    let pod = hexapod();
    let d = f64::to_radians;
    let poses = [
        0.01,
        0.02,
        0.6,
        d(90.0),
        d(90.0),
        d(90.0), //
        0.0,
        0.0,
        0.65,
        d(80.0),
        d(95.0),
        d(92.0), //
        0.0,
        0.0,
        0.6,
        d(45.0),
        d(30.0),
        d(90.0), // no solution
    ];
    let mut out = vec![0.0; 18];
    let mut st = vec![0u8; 3];
    ik_batch(&pod, PoseForm::AxisAngles, &poses, &mut out, &mut st, true).unwrap();
    assert_eq!(st, vec![0, 0, TripleFault::NoSolutionX.code()]);
    assert!(out[12..].iter().all(|x| x.is_nan()));
    let q1 = leg_lengths_textbook(
        pod.base(),
        pod.platform(),
        &v(0.0, 0.0, 0.65),
        [d(80.0), d(95.0), d(92.0)],
    )
    .unwrap();
    for i in 0..6 {
        assert!((out[6 + i] - q1[i]).abs() < 1e-14);
    }
    // A big batch in parallel equals the serial one.
    let mut big = Vec::new();
    for k in 0..10_000 {
        let s = k as f64 * 1e-4;
        big.extend_from_slice(&[
            0.05 * s.sin(),
            0.05 * s.cos(),
            0.6 + 0.05 * s,
            0.1 * s,
            -0.1 * s,
            0.05,
        ]);
    }
    let m = big.len() / 6;
    let (mut a, mut b) = (vec![0.0; m * 6], vec![0.0; m * 6]);
    let (mut sa, mut sb) = (vec![0u8; m], vec![0u8; m]);
    ik_batch(&pod, PoseForm::Rpy, &big, &mut a, &mut sa, true).unwrap();
    ik_batch(&pod, PoseForm::Rpy, &big, &mut b, &mut sb, false).unwrap();
    assert_eq!(a, b);
    assert!(sa.iter().all(|s| *s == 0));
}

#[test]
fn jacobian_matches_finite_differences() {
    let pod = hexapod();
    let pose = Pose {
        position: v(0.02, -0.03, 0.62),
        rotation: rot_x(0.1) * rot_y(-0.05) * rot_z(0.2),
    };
    let a = leg_from_twist(&pod, &pose).unwrap();
    let h = 1e-6;
    let q0 = pod.leg_lengths(&pose);
    for k in 0..6 {
        let mut xi = [0.0; 6];
        xi[k] = h;
        let dv = Vector3::new(xi[0], xi[1], xi[2]);
        let dw = Vector3::new(xi[3], xi[4], xi[5]);
        let rot = nalgebra::Rotation3::new(dw).into_inner();
        let moved = Pose {
            position: pose.position + dv,
            rotation: rot * pose.rotation,
        };
        let mut back = moved;
        back.position = pose.position - dv;
        back.rotation = nalgebra::Rotation3::new(-dw).into_inner() * pose.rotation;
        let qp = pod.leg_lengths(&moved);
        let qm = pod.leg_lengths(&back);
        for i in 0..6 {
            let fd = (qp[i] - qm[i]) / (2.0 * h);
            assert!(
                (fd - a[(i, k)]).abs() < 1e-8,
                "A[{i},{k}] = {} vs fd {fd}",
                a[(i, k)]
            );
        }
        let _ = &q0;
    }
    // twist_from_legs inverts A.
    let j = twist_from_legs(&pod, &pose).unwrap();
    assert!(
        (&j * &a - nalgebra::DMatrix::<f64>::identity(6, 6))
            .abs()
            .max()
            < 1e-10
    );
    let s = singularity(&pod, &pose);
    assert!(s.condition > 1.0 && s.condition < 1e3);
    assert!((s.determinant - a.determinant()).abs() < 1e-15);
}

#[test]
fn leg_forces_balance_the_wrench() {
    let pod = hexapod();
    let pose = Pose {
        position: v(0.0, 0.0, 0.6),
        rotation: Matrix3::identity(),
    };
    // 100 kg payload at O_C: the six legs share the weight equally by symmetry.
    let w = [0.0, 0.0, -981.0, 0.0, 0.0, 0.0];
    let f = leg_forces(&pod, &pose, &w).unwrap();
    let a = leg_from_twist(&pod, &pose).unwrap();
    let uz = a[(0, 2)];
    for fi in &f {
        assert!((fi - 981.0 / 6.0 / uz).abs() < 1e-9, "{f:?}");
    }
    // Aᵀ f + W = 0 at a general pose.
    let pose = Pose {
        position: v(0.03, 0.01, 0.65),
        rotation: rot_x(0.1) * rot_z(0.3),
    };
    let w = [10.0, -20.0, -500.0, 3.0, 1.0, -2.0];
    let f = leg_forces(&pod, &pose, &w).unwrap();
    let a = leg_from_twist(&pod, &pose).unwrap();
    let res =
        a.transpose() * nalgebra::DVector::from_vec(f) + nalgebra::DVector::from_row_slice(&w);
    assert!(res.abs().max() < 1e-9);
}

#[test]
fn properties_of_random_poses() {
    use robocell_parallel::direct::{fk_newton, FkOptions};
    let pod = hexapod();
    let opts = FkOptions::default();
    runner()
        .run(
            &(
                (-0.08..0.08f64, -0.08..0.08f64, 0.5..0.7f64),
                (-0.3..0.3f64, -0.3..0.3f64, -0.5..0.5f64),
                (-0.02..0.02f64, -0.05..0.05f64),
            ),
            |((x, y, z), (fx, fy, fz), (dp, dr))| {
                let pose = Pose {
                    position: v(x, y, z),
                    rotation: m03([fx, fy, fz]),
                };
                // Triple round trip inside the branch.
                let t = rotation_to_triple(&pose.rotation).unwrap();
                prop_assert!(
                    (m03(virtual_angles(t).unwrap()) - pose.rotation)
                        .abs()
                        .max()
                        < 1e-9
                );
                // Direct ∘ inverse from a perturbed guess.
                let q = pod.leg_lengths(&pose);
                let guess = Pose {
                    position: pose.position + v(dp, -dp, dp),
                    rotation: rot_z(dr) * rot_x(-dr) * pose.rotation,
                };
                let s = fk_newton(&pod, &q, &guess, &opts).unwrap();
                prop_assert!(s.converged, "{s:?}");
                let (ep, er) = s.pose.distance(&pose);
                prop_assert!(ep < 1e-10 && er < 1e-10, "{ep} {er}");
                // Jacobian rows are unit leg directions in the first three columns.
                let a = leg_from_twist(&pod, &pose).unwrap();
                for i in 0..6 {
                    let n = (a[(i, 0)].powi(2) + a[(i, 1)].powi(2) + a[(i, 2)].powi(2)).sqrt();
                    prop_assert!((n - 1.0).abs() < 1e-12);
                }
                Ok(())
            },
        )
        .unwrap();
}
