//! Dynamics kernels on the Puma 560 and the Panda (docs/performance.md): RNEA, the CRBA mass
//! matrix, forward dynamics (M + RNEA + Cholesky), the Coriolis matrix, and RNEA over
//! 100 000 states in parallel. Friction and motor inertia are off so that the work
//! matches Pinocchio's `rnea`, `crba` and `aba` on the same robots.

#![allow(clippy::unwrap_used)]

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use robocell_core::dynamics::batch::rnea_batch;
use robocell_core::dynamics::coriolis::coriolis_unchecked;
use robocell_core::dynamics::crba::inertia_unchecked;
use robocell_core::dynamics::forward::accel_unchecked;
use robocell_core::dynamics::rnea::rnea_unchecked;
use robocell_core::dynamics::DynModel;
use robocell_core::Robot;
use std::hint::black_box;
use std::path::PathBuf;

fn model(name: &str) -> DynModel {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../python/robocell/models")
        .join(format!("{name}.yaml"));
    let robot = Robot::load(&path).unwrap();
    DynModel::new(&robot).unwrap().with_terms(false, false)
}

fn states(n: usize, rows: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut x = 0x2545F4914F6CDD1Du64;
    let mut next = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let mut q = vec![0.0; n * rows];
    let mut qd = vec![0.0; n * rows];
    let mut qdd = vec![0.0; n * rows];
    for i in 0..n * rows {
        q[i] = next() * 2.0;
        qd[i] = next();
        qdd[i] = next();
    }
    (q, qd, qdd)
}

fn single(c: &mut Criterion) {
    for name in ["puma560", "panda"] {
        let m = model(name);
        let n = m.n();
        let terms = m.terms;
        let (q, qd, qdd) = states(n, 1);
        let mut tau = vec![0.0; n];
        let mut mm = vec![0.0; n * n];
        let mut g = c.benchmark_group(name);
        g.bench_function("rnea", |b| {
            b.iter(|| {
                rnea_unchecked(
                    &m,
                    &terms,
                    black_box(&q),
                    Some(&qd),
                    Some(&qdd),
                    None,
                    &mut tau,
                );
                black_box(&tau);
            })
        });
        g.bench_function("crba", |b| {
            b.iter(|| {
                inertia_unchecked(&m, black_box(&q), false, &mut mm);
                black_box(&mm);
            })
        });
        g.bench_function("forward_dynamics", |b| {
            b.iter(|| {
                accel_unchecked(&m, &terms, black_box(&q), &qd, &qdd, None, &mut tau).unwrap();
                black_box(&tau);
            })
        });
        g.bench_function("coriolis_matrix", |b| {
            b.iter(|| {
                coriolis_unchecked(&m, black_box(&q), &qd, &mut mm);
                black_box(&mm);
            })
        });
        g.finish();
    }
}

fn batched(c: &mut Criterion) {
    let rows = 100_000;
    for name in ["puma560", "panda"] {
        let m = model(name);
        let n = m.n();
        let (q, qd, qdd) = states(n, rows);
        let mut g = c.benchmark_group(format!("{name}_batch"));
        g.throughput(Throughput::Elements(rows as u64));
        g.sample_size(20);
        g.bench_function("rnea_100k", |b| {
            b.iter_batched_ref(
                || vec![0.0; n * rows],
                |tau| rnea_batch(&m, &q, &qd, &qdd, None, tau).unwrap(),
                BatchSize::LargeInput,
            )
        });
        g.finish();
    }
}

criterion_group!(benches, single, batched);
criterion_main!(benches);
