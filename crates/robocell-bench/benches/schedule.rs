//! Criterion benches of the scheduling core: one 1-unit cycle of m = 8 evaluated (fast
//! evaluator and general event graph), and the exact optimum for m = 8 and m = 10.

use criterion::{criterion_group, criterion_main, Criterion};
use robocell_schedule::local_search::SplitMix;
use robocell_schedule::one_unit::OneUnitEvaluator;
use robocell_schedule::operation::ops_from_order;
use robocell_schedule::optimize::{optimal_cycle, Options};
use robocell_schedule::{evaluate, Instance, InstanceInput, LoadedTravel};
use std::hint::black_box;

/// A seeded cell with general travel (same generator as the tests).
fn cell(seed: u64, m: usize) -> Instance {
    let mut rng = SplitMix::new(seed);
    let mut u = |a: f64, b: f64| a + (b - a) * (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    let n = m + 2;
    let mut matrix = |lo: f64, hi: f64| -> Vec<Vec<f64>> {
        (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| if i == j { 0.0 } else { u(lo, hi) })
                    .collect()
            })
            .collect()
    };
    let empty = matrix(0.5, 4.0);
    let loaded = matrix(0.8, 5.0);
    let mut rng2 = SplitMix::new(seed ^ 0xABCD);
    let mut v = |a: f64, b: f64| a + (b - a) * (rng2.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    Instance::new(InstanceInput {
        processing: (0..m).map(|_| v(0.0, 25.0)).collect(),
        travel_empty: empty,
        travel_loaded: LoadedTravel::Matrix(loaded),
        pick: (0..n).map(|_| v(0.1, 1.0)).collect(),
        place: (0..n).map(|_| v(0.1, 1.0)).collect(),
        grippers: 1,
        ..InstanceInput::default()
    })
    .unwrap()
}

fn bench(c: &mut Criterion) {
    let inst = cell(8, 8);
    let order = [0, 8, 3, 6, 1, 7, 2, 5, 4];
    let mut fast = OneUnitEvaluator::new(&inst);
    c.bench_function("one_unit_m8", |b| {
        b.iter(|| fast.cycle_time(black_box(&order)))
    });
    let ops = ops_from_order(&order);
    c.bench_function("event_graph_m8", |b| {
        b.iter(|| evaluate(&inst, black_box(&ops)))
    });
    let opts = Options {
        top: 1,
        ..Options::default()
    };
    let mut g = c.benchmark_group("optimum");
    g.sample_size(10);
    g.bench_function("exact_m8", |b| b.iter(|| optimal_cycle(&inst, &opts)));
    let inst10 = cell(10, 10);
    g.bench_function("exact_m10", |b| b.iter(|| optimal_cycle(&inst10, &opts)));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
