//! Criterion benches of the kinematics kernels on the zoo's Puma 560, UR5 and Panda.
//! Run with `make bench` (or `cargo bench -p robocell-core`).

use criterion::{criterion_group, criterion_main, Criterion};
use robocell_core::kinematics::{fkine_batch, jacob0};
use robocell_core::Robot;
use std::hint::black_box;
use std::path::PathBuf;

fn zoo(name: &str) -> Robot {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../python/robocell/models")
        .join(format!("{name}.yaml"));
    Robot::load(&path).expect("zoo robot loads")
}

fn config(robot: &Robot) -> Vec<f64> {
    (0..robot.n()).map(|i| 0.1 + 0.2 * i as f64).collect()
}

fn bench_fk(c: &mut Criterion) {
    for name in ["puma560", "ur5", "panda"] {
        let robot = zoo(name);
        let q = config(&robot);
        c.bench_function(&format!("fkine/{name}"), |b| {
            b.iter(|| robocell_core::kinematics::fkine(black_box(&robot), black_box(&q)))
        });
        let mut out = vec![0.0; 6 * robot.n()];
        c.bench_function(&format!("jacob0/{name}"), |b| {
            b.iter(|| {
                robocell_core::kinematics::jacob0_into(black_box(&robot), black_box(&q), &mut out)
            })
        });
        c.bench_function(&format!("jacob0_dmatrix/{name}"), |b| {
            b.iter(|| jacob0(black_box(&robot), black_box(&q)))
        });
        let n = 100_000;
        let qs: Vec<f64> = (0..n * robot.n())
            .map(|i| (i as f64 * 0.37).sin())
            .collect();
        let mut outs = vec![0.0; n * 16];
        let mut group = c.benchmark_group(format!("fkine_batch_100k/{name}"));
        group.sample_size(10);
        group.bench_function("batch", |b| {
            b.iter(|| fkine_batch(black_box(&robot), black_box(&qs), &mut outs))
        });
        group.finish();
    }
}

criterion_group!(benches, bench_fk);
criterion_main!(benches);
