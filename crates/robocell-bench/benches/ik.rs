//! Inverse-kinematics benches (docs/performance.md): `ikine_LM` on 1,000 random reachable targets
//! per robot (targets = FK of random q inside the limits, start from q = 0), printing
//! success rate, worst residual and median time; criterion timings of `ikine_LM` and of
//! the closed form `ikine_a` (all Puma 560 solutions).
//! Run with `cargo bench -p robocell-core --bench ik`.

#![allow(clippy::expect_used)] // a bench may stop on a broken zoo file

use criterion::{criterion_group, criterion_main, Criterion};
use robocell_core::ik::analytic::AnalyticSolver;
use robocell_core::ik::{ikine_lm, LmOptions};
use robocell_core::kinematics::fkine;
use robocell_core::{Pose, Robot};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

fn zoo(name: &str) -> Robot {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../python/robocell/models")
        .join(format!("{name}.yaml"));
    Robot::load(&path).expect("zoo robot loads")
}

fn targets(robot: &Robot, count: usize) -> Vec<Pose> {
    let mut x: u64 = 12345;
    (0..count)
        .map(|_| {
            let q: Vec<f64> = robot
                .joints
                .iter()
                .map(|j| {
                    x = x
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    let u = (x >> 11) as f64 / (1u64 << 53) as f64;
                    let [lo, hi] = if j.has_limits() {
                        j.limits
                    } else {
                        [-3.0, 3.0]
                    };
                    lo + (hi - lo) * u
                })
                .collect();
            fkine(robot, &q).expect("fk")
        })
        .collect()
}

fn table() {
    println!("ikine_LM, 1000 random reachable targets, q0 = 0, tol 1e-9 m / 1e-9 rad");
    println!("robot      success  worst_pos    worst_ang    median_us  mean_us  mean_searches");
    for name in ["puma560", "ur5", "irb140", "stanford", "panda"] {
        let robot = zoo(name);
        let ts = targets(&robot, 1000);
        let opts = LmOptions::default();
        let mut times = Vec::with_capacity(ts.len());
        let (mut ok, mut wp, mut wa, mut searches) = (0usize, 0.0f64, 0.0f64, 0usize);
        for t in &ts {
            let t0 = Instant::now();
            let s = ikine_lm(&robot, t, None, &opts).expect("solve");
            times.push(t0.elapsed().as_secs_f64() * 1e6);
            searches += s.searches;
            if s.success {
                ok += 1;
                wp = wp.max(s.residual.position);
                wa = wa.max(s.residual.angle);
            }
        }
        let mean = times.iter().sum::<f64>() / times.len() as f64;
        times.sort_by(|a, b| a.total_cmp(b));
        println!(
            "{name:<10} {:>6.1}%  {wp:.2e}  {wa:.2e}  {:>9.1}  {mean:>7.1}  {:>6.2}",
            100.0 * ok as f64 / ts.len() as f64,
            times[times.len() / 2],
            searches as f64 / ts.len() as f64
        );
    }
    let robot = zoo("puma560");
    let solver = AnalyticSolver::new(&robot).expect("closed form");
    let ts = targets(&robot, 1000);
    let mut times = Vec::new();
    let mut count = 0;
    for t in &ts {
        let t0 = Instant::now();
        let s = solver.solve(&robot, t);
        times.push(t0.elapsed().as_secs_f64() * 1e6);
        count += s.solutions.len() + s.dropped.len();
    }
    times.sort_by(|a, b| a.total_cmp(b));
    // one FK of the same robot, timed in the same loop shape, as the machine's yardstick
    let q: Vec<f64> = (0..robot.n()).map(|i| 0.1 + 0.2 * i as f64).collect();
    let mut fk = Vec::new();
    for _ in 0..1000 {
        let t0 = Instant::now();
        for _ in 0..100 {
            black_box(fkine(black_box(&robot), black_box(&q)).expect("fk"));
        }
        fk.push(t0.elapsed().as_secs_f64() * 1e4);
    }
    fk.sort_by(|a, b| a.total_cmp(b));
    println!(
        "ikine_a puma560: median {:.2} us for all solutions (mean {:.2} verified candidates); \
         fkine puma560 {:.3} us here, ratio {:.1}",
        times[times.len() / 2],
        count as f64 / ts.len() as f64,
        fk[fk.len() / 2],
        times[times.len() / 2] / fk[fk.len() / 2]
    );
}

fn bench_ik(c: &mut Criterion) {
    table();
    for name in ["puma560", "ur5", "panda"] {
        let robot = zoo(name);
        let ts = targets(&robot, 64);
        let opts = LmOptions::default();
        let mut k = 0;
        c.bench_function(&format!("ikine_lm/{name}"), |b| {
            b.iter(|| {
                k = (k + 1) % ts.len();
                ikine_lm(black_box(&robot), black_box(&ts[k]), None, &opts)
            })
        });
    }
    let robot = zoo("puma560");
    let solver = AnalyticSolver::new(&robot).expect("closed form");
    let ts = targets(&robot, 64);
    let mut k = 0;
    c.bench_function("ikine_a/puma560", |b| {
        b.iter(|| {
            k = (k + 1) % ts.len();
            solver.solve(black_box(&robot), black_box(&ts[k]))
        })
    });
}

criterion_group!(benches, bench_ik);
criterion_main!(benches);
