//! Direct problem, continuation, motion laws, workspace and bad descriptions.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use crate::common;

use common::{hexapod, v};
use nalgebra::Matrix3;
use robocell_parallel::description::{parse_motion, parse_platform};
use robocell_parallel::direct::{fk_modes, fk_newton, fk_track, FkOptions};
use robocell_parallel::generators::{npod, six_three, three_three, Layout};
use robocell_parallel::motion::{differentiate, leg_motion, LimitKind};
use robocell_parallel::orientation::{rot_x, rot_y, rot_z};
use robocell_parallel::workspace::{workspace, Axis};
use robocell_parallel::Pose;

#[test]
fn direct_inverse_round_trip_from_several_modes() {
    let pod = hexapod();
    let opts = FkOptions::default();
    let poses = [
        Pose {
            position: v(0.0, 0.0, 0.6),
            rotation: Matrix3::identity(),
        },
        Pose {
            position: v(0.05, -0.02, 0.63),
            rotation: rot_x(0.1) * rot_y(0.05) * rot_z(-0.2),
        },
        Pose {
            position: v(-0.03, 0.04, 0.55),
            rotation: rot_z(0.3),
        },
    ];
    for pose in &poses {
        let q = pod.leg_lengths(pose);
        let modes = fk_modes(&pod, &q, &opts).unwrap();
        assert!(
            modes.solutions.len() >= 2,
            "expected the pose and its mirror, got {}",
            modes.solutions.len()
        );
        // Every mode reproduces the lengths.
        for s in &modes.solutions {
            let q2 = pod.leg_lengths(&s.pose);
            let err = q
                .iter()
                .zip(&q2)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(err < 1e-12, "{err}");
        }
        // The original pose is one of them, and the first (nearest the home pose).
        let (dp, dr) = modes.solutions[0].pose.distance(pose);
        assert!(dp < 1e-9 && dr < 1e-9, "{dp} {dr}");
        // The mirror below the base (planar joints) is found.
        assert!(modes
            .solutions
            .iter()
            .any(|s| (s.pose.position.z + pose.position.z).abs() < 1e-9));
        // Modes are distinct.
        for (i, a) in modes.solutions.iter().enumerate() {
            for b in &modes.solutions[i + 1..] {
                let (dp, dr) = a.pose.distance(&b.pose);
                assert!(dp > 1e-7 || dr > 1e-7);
            }
        }
        // Round trip from a non-home mode: its lengths give it back from a nearby guess.
        let other = modes.solutions.last().unwrap().pose;
        let mut guess = other;
        guess.position += v(1e-3, -1e-3, 2e-3);
        let s = fk_newton(&pod, &q, &guess, &opts).unwrap();
        assert!(s.converged && s.pose.distance(&other).0 < 1e-9);
    }
}

#[test]
fn nearby_guess_converges_to_1e12() {
    let pod = hexapod();
    let pose = Pose {
        position: v(0.02, 0.01, 0.61),
        rotation: rot_x(0.05) * rot_z(0.1),
    };
    let q = pod.leg_lengths(&pose);
    let guess = Pose {
        position: v(0.021, 0.009, 0.612),
        rotation: rot_x(0.052) * rot_z(0.098),
    };
    let s = fk_newton(&pod, &q, &guess, &FkOptions::default()).unwrap();
    assert!(
        s.converged && s.residual <= 1e-12 && s.iterations <= 6,
        "{s:?}"
    );
    assert!(s.pose.distance(&pose).0 < 1e-11);
}

#[test]
fn continuation_tracks_a_trajectory() {
    let pod = hexapod();
    let poses: Vec<Pose> = (0..50)
        .map(|k| {
            let s = k as f64 / 49.0;
            Pose {
                position: v(0.05 * s, 0.0, 0.6 + 0.05 * s),
                rotation: rot_x(0.2 * s),
            }
        })
        .collect();
    let table: Vec<Vec<f64>> = poses.iter().map(|p| pod.leg_lengths(p)).collect();
    let tr = fk_track(&pod, &table, &poses[0], &FkOptions::default()).unwrap();
    assert_eq!(tr.failed_at, None);
    assert_eq!(tr.solutions.len(), 50);
    for (s, p) in tr.solutions.iter().zip(&poses) {
        assert!(
            s.pose.distance(p).0 < 1e-10,
            "{:?} {:?} {:?}",
            s.pose.distance(p),
            s,
            p
        );
    }
    // Fewer than 6 legs: the direct problem is refused.
    let tri = npod(
        &Layout {
            base_radius: 0.5,
            platform_radius: 0.3,
            height: 0.6,
            limits: [0.1, 1.0],
            cone: None,
        },
        3,
        20.0,
    )
    .unwrap();
    assert!(fk_modes(&tri, &[0.6, 0.6, 0.6], &FkOptions::default())
        .unwrap_err()
        .to_string()
        .contains("at least 6 legs"));
}

#[test]
fn generators_build_valid_platforms() {
    let l = Layout {
        base_radius: 0.5,
        platform_radius: 0.3,
        height: 0.6,
        limits: [0.3, 1.0],
        cone: None,
    };
    let p63 = six_three(&l, 20.0).unwrap();
    assert_eq!(p63.platform()[1], p63.platform()[2]);
    let p33 = three_three(&l).unwrap();
    assert_eq!(p33.base()[0], p33.base()[1]);
    let q = p33.leg_lengths(&p33.home());
    // 3-3 legs at home: horizontal distance between points on radii 0.5 and 0.3 at 60°.
    let d2 = 0.25 + 0.09 - 2.0 * 0.5 * 0.3 * 0.5;
    for qi in q {
        assert!((qi - (d2 + 0.36f64).sqrt()).abs() < 1e-12);
    }
    assert_eq!(npod(&l, 8, 25.0).unwrap().legs(), 8);
    // Uniform (zero) twist with equal radii: all legs vertical and parallel — singular.
    let e = npod(
        &Layout {
            platform_radius: 0.5,
            ..l.clone()
        },
        6,
        0.0,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("singular at the home pose"), "{e}");
}

#[test]
fn motion_limits_and_violation_times() {
    let pod = hexapod();
    // Rise from z = 0.6 to z = 0.9 linearly in 3 s: legs all equal, exceed 0.8 m.
    let t: Vec<f64> = (0..=300).map(|k| k as f64 * 0.01).collect();
    let poses: Vec<Pose> = t
        .iter()
        .map(|&s| Pose::translation(v(0.0, 0.0, 0.6 + 0.1 * s)))
        .collect();
    let m = leg_motion(&pod, &t, &poses, 1e3).unwrap();
    let horiz2 = pod.leg_lengths(&poses[0])[0].powi(2) - 0.36;
    // q = sqrt(h² + z²) = 0.8 at z = sqrt(0.64 − h²), t = (z − 0.6)/0.1.
    let t_cross = ((0.64 - horiz2).sqrt() - 0.6) / 0.1;
    assert_eq!(m.violations.len(), 6);
    for vi in &m.violations {
        assert_eq!(vi.kind, LimitKind::Max);
        assert!(
            (vi.t_start - t_cross).abs() < 1e-4,
            "{} vs {t_cross}",
            vi.t_start
        );
        assert_eq!(vi.t_end, 3.0);
        assert!((vi.worst - (horiz2 + 0.81).sqrt()).abs() < 1e-12);
    }
    // Velocity: q̇ = z ż / q.
    let k = 150;
    let z = 0.6 + 0.1 * t[k];
    let q = m.q[k * 6];
    assert!((m.qd[k * 6] - z * 0.1 / q).abs() < 1e-7);
    // q̈ = ż² h² / q³.
    assert!((m.qdd[k * 6] - 0.01 * horiz2 / q.powi(3)).abs() < 1e-6);
}

#[test]
fn differences_are_exact_on_quadratics() {
    let t = [0.0, 0.1, 0.25, 0.3, 0.5];
    let q: Vec<f64> = t.iter().map(|s| 1.0 + 2.0 * s + 3.0 * s * s).collect();
    let (d1, d2) = differentiate(&t, &q, 1);
    for (k, s) in t.iter().enumerate() {
        assert!((d1[k] - (2.0 + 6.0 * s)).abs() < 1e-12);
        assert!((d2[k] - 6.0).abs() < 1e-9);
    }
}

#[test]
fn workspace_contains_home_and_respects_limits() {
    let pod = hexapod();
    let ax = Axis {
        min: -0.3,
        max: 0.3,
        count: 13,
    };
    let codes = workspace(
        &pod,
        &Matrix3::identity(),
        [
            ax,
            ax,
            Axis {
                min: 0.3,
                max: 0.9,
                count: 13,
            },
        ],
    )
    .unwrap();
    // Home (0, 0, 0.6): ix = iy = 6, iz = 6.
    assert_eq!(codes[(6 * 13 + 6) * 13 + 6], 0);
    // z = 0.9 above the centre: legs too long.
    assert_eq!(codes[(6 * 13 + 6) * 13 + 12], 2);
    // z = 0.3: too short.
    assert_eq!(codes[(6 * 13 + 6) * 13], 1);
}

fn platform_err(text: &str) -> String {
    parse_platform(text, "bad.yaml").unwrap_err().to_string()
}

#[test]
fn bad_descriptions_have_located_messages() {
    let e = platform_err(
        "units: {length: m, angle: rad}\nleg_length: [0.1, 1]\nlegs:\n  - {base: [0,0,0], platform: [0,0,0]}\n  - {base: [1,0,0], platform: [1,0,0]}\nhome: {position: [0,0,0.5]}\n",
    );
    assert!(
        e.starts_with("bad.yaml:3:1: at `legs`: an n-pod needs at least 3 legs, this one has 2"),
        "{e}"
    );
    let e = platform_err(
        "units: {length: m, angle: rad}\nleg_length: [0.1, 1]\nlegs:\n  - {base: [0,0,0], platform: [0,0,0]}\n  - {base: [1,0,0], platform: [1,0,0]}\n  - {base: [2,0,0], platform: [0,1,0]}\nhome: {position: [0,0,0.5]}\n",
    );
    assert!(e.contains("the base joints A_i all lie on one line"), "{e}");
    let e = platform_err(
        "units: {length: m, angle: rad}\nlegs:\n  - {base: [0,0,0], platform: [0,0,0], length: [0.9, 0.2]}\n",
    );
    assert!(e.contains("missing field `home`"), "{e}");
    let e = platform_err(
        "units: {length: m, angle: rad}\nleg_length: [0.1, 1]\nlegs:\n  - {base: [0,0,0], platform: [0,0,0], length: [0.9, 0.2]}\n  - {base: [1,0,0], platform: [1,0,0]}\n  - {base: [0,1,0], platform: [0,1,0]}\nhome: {position: [0,0,0.5]}\n",
    );
    assert!(e.starts_with("bad.yaml:4:"), "{e}");
    assert!(
        e.contains("at `legs[0].length`: min 0.9 m > max 0.2 m"),
        "{e}"
    );
    let e = platform_err("units: {length: cm, angle: rad}\n");
    assert!(e.contains("units.length") && e.contains("mm"), "{e}");
}

#[test]
fn motion_file_quintic_law() {
    let m = parse_motion(
        "units: {length: mm, angle: deg}\nlaw: quintic\ndt: 0.1\npoints:\n  - [0, 0, 0, 600, 90, 90, 90]\n  - [1, 0, 0, 700, 90, 90, 90]\n",
        "m.yaml",
    )
    .unwrap();
    assert_eq!(m.t.len(), 11);
    // Midpoint of the quintic: half way.
    assert!((m.poses[5].position.z - 0.65).abs() < 1e-12);
    // τ = 0.1: 10τ³ − 15τ⁴ + 6τ⁵ = 0.00856.
    assert!((m.poses[1].position.z - (0.6 + 0.1 * 0.00856)).abs() < 1e-12);
    let e = parse_motion(
        "units: {length: mm, angle: deg}\npoints:\n  - [0, 0, 0, 600, 90, 90, 90]\n  - [1, 0, 0, 700, 45, 30, 90]\n",
        "m.yaml",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("m.yaml:4:")
            && e.contains("at `points[1]`")
            && e.contains("no orientation has"),
        "{e}"
    );
}

#[test]
fn schemas_describe_the_file_formats() {
    let p: serde_json::Value =
        serde_json::from_str(&robocell_parallel::description::platform_schema()).unwrap();
    let props = &p["properties"];
    for k in [
        "units",
        "legs",
        "generator",
        "leg_length",
        "joint_cone",
        "home",
    ] {
        assert!(props.get(k).is_some(), "platform schema lacks {k}");
    }
    assert_eq!(p["additionalProperties"], serde_json::Value::Bool(false));
    let m: serde_json::Value =
        serde_json::from_str(&robocell_parallel::description::motion_schema()).unwrap();
    assert!(m["properties"].get("points").is_some());
}

#[test]
fn finds_the_eight_real_modes_of_the_demo_pose() {
    // 3000 random starts (a Python experiment recorded in docs/parallel.md) find eight
    // real assembly modes for this pose; the 33 structured starts must find them all.
    let pod = hexapod();
    let d = f64::to_radians;
    let r = robocell_parallel::Orientation::AxisAngles([d(80.0), d(95.0), d(92.0)])
        .to_rotation()
        .unwrap();
    let q = pod.leg_lengths(&Pose {
        position: v(0.02, -0.01, 0.62),
        rotation: r,
    });
    let modes = fk_modes(&pod, &q, &FkOptions::default()).unwrap();
    assert_eq!(modes.starts, 33);
    assert_eq!(modes.solutions.len(), 8);
    let above = modes
        .solutions
        .iter()
        .filter(|s| s.pose.position.z > 0.0)
        .count();
    assert_eq!(above, 4);
}

#[test]
fn yaw_of_90_degrees_is_singular_and_warned() {
    // Fichter's singularity of the symmetric 6-6 platform: at ±90° yaw the legs can
    // no longer resist a moment about Z.
    let pod = robocell_parallel::generators::gough_stewart(
        &Layout {
            base_radius: 0.5,
            platform_radius: 0.3,
            height: 0.6,
            limits: [0.1, 2.0],
            cone: None,
        },
        20.0,
        20.0,
    )
    .unwrap();
    let t: Vec<f64> = (0..=180).map(|k| k as f64 / 180.0).collect();
    let poses: Vec<Pose> = t
        .iter()
        .map(|s| Pose {
            position: v(0.0, 0.0, 0.6),
            rotation: rot_z(std::f64::consts::PI * s),
        })
        .collect();
    let m = leg_motion(&pod, &t, &poses, 1e3).unwrap();
    assert_eq!(m.singular.len(), 1, "{:?}", m.singular);
    let w = m.singular[0];
    assert!((w.t_worst - 0.5).abs() < 1e-12 && w.t_start <= 0.5 && w.t_end >= 0.5);
    assert!(m.condition[0] < 10.0 && m.condition[180] < 10.0);
    let f =
        robocell_parallel::jacobian::leg_forces(&pod, &poses[90], &[0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
    assert!(
        f.is_err(),
        "a pure moment about Z cannot be balanced at the singularity"
    );
}
