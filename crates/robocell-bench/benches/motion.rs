#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
//! Criterion benches: planning 6-axis 4-3-4 and 3-3-3-3-3 splines, sampling,
//! extrema, time scaling and a minimal-time synchronised PTP move.

use criterion::{criterion_group, criterion_main, Criterion};
use robocell_motion::{family_spec, limits, time_scaling, Law, PtpMove, ScaleMode, Spline};
use std::hint::black_box;

fn points() -> Vec<Vec<f64>> {
    vec![
        vec![0.0, -0.5, 1.0, 0.0, 0.3, -1.0],
        vec![0.1, -0.4, 1.1, 0.05, 0.35, -0.9],
        vec![1.2, 0.3, 0.2, 0.8, -0.2, 0.6],
        vec![1.3, 0.35, 0.1, 0.85, -0.25, 0.7],
    ]
}

fn bench(c: &mut Criterion) {
    let p = points();
    let t434 = [0.0, 0.4, 2.1, 2.5];
    let t5 = [0.0, 0.4, 1.0, 1.6, 2.1, 2.5];
    c.bench_function("plan 6-axis 4-3-4", |b| {
        b.iter(|| {
            Spline::plan(family_spec("4-3-4", black_box(&t434), black_box(&p)).unwrap()).unwrap()
        })
    });
    c.bench_function("plan 6-axis 3-3-3-3-3", |b| {
        b.iter(|| {
            Spline::plan(family_spec("3-3-3-3-3", black_box(&t5), black_box(&p)).unwrap()).unwrap()
        })
    });
    let sp = Spline::plan(family_spec("4-3-4", &t434, &p).unwrap()).unwrap();
    c.bench_function("sample 6-axis 4-3-4 x1000 (q, qd, qdd, jerk)", |b| {
        let mut buf = [0.0; 6 * 4];
        b.iter(|| {
            for i in 0..1000 {
                let t = 2.5 * i as f64 / 999.0;
                let (q, rest) = buf.split_at_mut(6);
                let (qd, rest) = rest.split_at_mut(6);
                let (qdd, jerk) = rest.split_at_mut(6);
                sp.eval_into(black_box(t), q, qd, qdd, jerk);
            }
        })
    });
    let ts: Vec<f64> = (0..1000).map(|i| 2.5 * i as f64 / 999.0).collect();
    c.bench_function("sample_columns 6-axis 4-3-4 x1000 (q, qd, qdd)", |b| {
        let mut out = vec![Vec::new(); 3];
        b.iter(|| sp.sample_columns(black_box(&ts), &mut out))
    });
    c.bench_function("extrema 6-axis 4-3-4", |b| {
        b.iter(|| limits::extrema(black_box(&sp)))
    });
    let v = [2.0; 6];
    let a = [5.0; 6];
    c.bench_function("scale uniform 6-axis 4-3-4", |b| {
        b.iter(|| {
            time_scaling::scale_to_limits(black_box(&sp), &v, &a, ScaleMode::Uniform).unwrap()
        })
    });
    c.bench_function("ptp minimal-time sync 6-axis trapezoidal", |b| {
        b.iter(|| {
            PtpMove::minimal_time(Law::Trapezoidal, black_box(&p[0]), black_box(&p[3]), &v, &a)
                .unwrap()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
