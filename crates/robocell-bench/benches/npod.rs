//! Criterion benchmarks of the n-pod kernels on the demo 6-6 hexapod
//! (examples/platforms/hexapod.yaml layout): inverse problem single and batched,
//! direct problem from a nearby guess and from all starts, Jacobian measures.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use nalgebra::Vector3;
use robocell_parallel::direct::{fk_modes, fk_newton, FkOptions};
use robocell_parallel::generators::{gough_stewart, Layout};
use robocell_parallel::inverse::{ik_batch, ik_row_into, PoseForm};
use robocell_parallel::jacobian::singularity;
use robocell_parallel::orientation::{rot_x, rot_y, rot_z};
use robocell_parallel::{NPod, Pose};

fn hexapod() -> NPod {
    let l = Layout {
        base_radius: 0.5,
        platform_radius: 0.3,
        height: 0.6,
        limits: [0.45, 0.8],
        cone: None,
    };
    match gough_stewart(&l, 20.0, 20.0) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1)
        }
    }
}

/// N pose rows `[x, y, z, x0^zC, y0^zC, x0^yC]` spread over a small motion.
fn rows(n: usize) -> Vec<f64> {
    let mut v = Vec::with_capacity(6 * n);
    for k in 0..n {
        let s = k as f64 / n as f64;
        let a = std::f64::consts::FRAC_PI_2;
        v.extend_from_slice(&[
            0.05 * (7.0 * s).sin(),
            0.05 * (5.0 * s).cos(),
            0.6 + 0.03 * s,
            a - 0.1 * (3.0 * s).sin(),
            a + 0.1 * (2.0 * s).cos(),
            a + 0.05 * s,
        ]);
    }
    v
}

fn bench_ik(c: &mut Criterion) {
    let pod = hexapod();
    let one = rows(1);
    let mut out = [0.0; 6];
    c.bench_function("ik_single_axis_angles", |b| {
        b.iter(|| {
            black_box(ik_row_into(
                &pod,
                PoseForm::AxisAngles,
                black_box(&one),
                &mut out,
            ))
        })
    });
    let m = Pose {
        position: Vector3::new(0.01, 0.02, 0.61),
        rotation: rot_x(0.1) * rot_y(0.05) * rot_z(0.02),
    };
    c.bench_function("ik_single_rotation_matrix", |b| {
        b.iter(|| pod.leg_lengths_into(black_box(&m), &mut out))
    });
    let n = 100_000;
    let poses = rows(n);
    let mut lengths = vec![0.0; 6 * n];
    let mut status = vec![0u8; n];
    let mut g = c.benchmark_group("ik_batch_100k");
    g.throughput(Throughput::Elements(n as u64));
    g.sample_size(20);
    g.bench_function("serial", |b| {
        b.iter(|| {
            ik_batch(
                &pod,
                PoseForm::AxisAngles,
                black_box(&poses),
                &mut lengths,
                &mut status,
                false,
            )
        })
    });
    g.bench_function("parallel", |b| {
        b.iter(|| {
            ik_batch(
                &pod,
                PoseForm::AxisAngles,
                black_box(&poses),
                &mut lengths,
                &mut status,
                true,
            )
        })
    });
    g.finish();
}

fn bench_fk(c: &mut Criterion) {
    let pod = hexapod();
    let pose = Pose {
        position: Vector3::new(0.02, -0.01, 0.62),
        rotation: rot_x(0.08) * rot_y(-0.04) * rot_z(0.1),
    };
    let q = pod.leg_lengths(&pose);
    let guess = Pose {
        position: pose.position + Vector3::new(1e-3, -1e-3, 1e-3),
        rotation: rot_z(0.01) * pose.rotation,
    };
    let opts = FkOptions::default();
    c.bench_function("fk_nearby_guess_1e-12", |b| {
        b.iter(|| fk_newton(&pod, black_box(&q), black_box(&guess), &opts))
    });
    let bare = FkOptions {
        with_condition: false,
        ..FkOptions::default()
    };
    c.bench_function("fk_nearby_guess_1e-12_no_condition", |b| {
        b.iter(|| fk_newton(&pod, black_box(&q), black_box(&guess), &bare))
    });
    c.bench_function("fk_all_modes", |b| {
        b.iter(|| fk_modes(&pod, black_box(&q), &opts))
    });
    c.bench_function("singularity_measures", |b| {
        b.iter(|| singularity(&pod, black_box(&pose)))
    });
}

criterion_group!(benches, bench_ik, bench_fk);
criterion_main!(benches);
