//! The phases of `petri analyze` besides the exploration, on the scalable nets of
//! `classic`: invariant bases (integer elimination) on token rings of 50–400 stations
//! and on the pair ring whose minimal semiflows are 2ⁿ, the Farkas enumeration on
//! pair rings of 8–12 stages (2⁸–2¹² semiflows), the properties of a token ring's graph
//! and the whole analysis. `cargo bench -p robocell-petri --bench analyses`; numbers in
//! docs/performance.md.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, SamplingMode};
use robocell_petri::classic::{pair_ring, token_ring};
use robocell_petri::invariants::{
    p_invariant_basis, place_transition_incidence, semiflows, t_invariant_basis,
};
use robocell_petri::properties::properties;
use robocell_petri::report::{analyze_with, AnalysisOptions};
use robocell_petri::{explore, Limits};

fn bases(c: &mut Criterion) {
    let mut g = c.benchmark_group("invariant_basis");
    g.sampling_mode(SamplingMode::Flat).sample_size(10);
    for n in [50usize, 100, 200, 400] {
        let net = token_ring(n).unwrap();
        g.bench_with_input(BenchmarkId::new("token_ring_P_and_T", n), &net, |b, net| {
            b.iter(|| p_invariant_basis(net).unwrap().len() + t_invariant_basis(net).unwrap().len())
        });
    }
    let net = pair_ring(200).unwrap();
    g.bench_function("pair_ring_200_P", |b| {
        b.iter(|| p_invariant_basis(&net).unwrap().len())
    });
    g.finish();
}

fn farkas(c: &mut Criterion) {
    let mut g = c.benchmark_group("minimal_semiflows");
    g.sampling_mode(SamplingMode::Flat).sample_size(10);
    for n in [8usize, 10, 12] {
        let a = place_transition_incidence(&pair_ring(n).unwrap());
        g.bench_with_input(BenchmarkId::new("pair_ring_P", n), &a, |b, a| {
            b.iter(|| semiflows(a, 1_000_000).unwrap().len())
        });
    }
    g.finish();
}

fn graph_phases(c: &mut Criterion) {
    let mut g = c.benchmark_group("token_ring_12");
    g.sampling_mode(SamplingMode::Flat).sample_size(10);
    let net = token_ring(12).unwrap(); // 73 728 markings
    let graph = explore(&net, &Limits::default(), &mut |_| true).unwrap();
    g.bench_function("properties", |b| {
        b.iter(|| properties(&net, &graph, 20).sccs)
    });
    g.bench_function("analyze", |b| {
        b.iter(|| {
            let (_, r) = analyze_with(&net, &AnalysisOptions::default(), &mut |_| true).unwrap();
            r["states"].as_u64()
        })
    });
    g.finish();
}

criterion_group!(benches, bases, farkas, graph_phases);
criterion_main!(benches);
