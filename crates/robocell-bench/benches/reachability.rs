//! Reachability-graph construction (markings and labelled edges kept) on dining
//! philosophers N = 10..18 and k-machine cell nets, sequential, and philosophers
//! N = 14, 16 with two threads. `cargo bench -p robocell-petri`.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use criterion::{
    criterion_group, criterion_main, BenchmarkId, Criterion, SamplingMode, Throughput,
};
use robocell_petri::classic::{dining_philosophers, k_machine_cell};
use robocell_petri::{explore, Limits};

fn philosophers(c: &mut Criterion) {
    let mut g = c.benchmark_group("philosophers");
    g.sampling_mode(SamplingMode::Flat).sample_size(10);
    for n in [10usize, 12, 14, 16, 18] {
        let net = dining_philosophers(n).unwrap();
        let states = explore(&net, &Limits::default(), &mut |_| true)
            .unwrap()
            .num_states();
        g.throughput(Throughput::Elements(states as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &net, |b, net| {
            b.iter(|| {
                explore(net, &Limits::default(), &mut |_| true)
                    .unwrap()
                    .num_states()
            })
        });
    }
    g.finish();
}

fn cells(c: &mut Criterion) {
    let mut g = c.benchmark_group("k_machine_cell");
    g.sampling_mode(SamplingMode::Flat).sample_size(10);
    for k in [8usize, 10, 12, 13] {
        let net = k_machine_cell(k, 1.0, 5.0, 1.0).unwrap();
        g.throughput(Throughput::Elements(3u64.pow(k as u32)));
        g.bench_with_input(BenchmarkId::from_parameter(k), &net, |b, net| {
            b.iter(|| {
                explore(net, &Limits::default(), &mut |_| true)
                    .unwrap()
                    .num_states()
            })
        });
    }
    g.finish();
}

fn two_threads(c: &mut Criterion) {
    let mut g = c.benchmark_group("philosophers_2_threads");
    g.sampling_mode(SamplingMode::Flat).sample_size(10);
    let lim = Limits {
        threads: 2,
        ..Limits::default()
    };
    for n in [14usize, 16] {
        let net = dining_philosophers(n).unwrap();
        let states = explore(&net, &lim, &mut |_| true).unwrap().num_states();
        g.throughput(Throughput::Elements(states as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &net, |b, net| {
            b.iter(|| explore(net, &lim, &mut |_| true).unwrap().num_states())
        });
    }
    g.finish();
}

criterion_group!(benches, philosophers, cells, two_threads);
criterion_main!(benches);
