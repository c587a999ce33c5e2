//! Print states/s and bytes per marking/edge of the explorer on growing nets, with
//! one thread and with two (`cargo run --release -p robocell-petri --example
//! explore_scale [max N] [threads]`); used for docs/performance.md.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use robocell_petri::classic::{dining_philosophers, k_machine_cell};
use robocell_petri::{explore, Limits, Net, ReachabilityGraph};

fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "?".into())
}

fn run(net: &Net, threads: usize) -> ReachabilityGraph {
    let lim = Limits {
        threads,
        ..Limits::default()
    };
    explore(net, &lim, &mut |_| true).unwrap()
}

fn row(label: &str, net: &Net, threads: usize) {
    let g = run(net, 1);
    let (states, edges, seconds, bytes) = (g.num_states(), g.num_edges(), g.seconds, g.bytes());
    // One graph alive at a time, so the peak memory is that of one exploration.
    drop(g);
    let p = run(net, threads);
    assert_eq!((states, edges), (p.num_states(), p.num_edges()));
    let (s, e) = (states as f64, edges as f64);
    // Kept bytes: packed markings + one u32 edge offset per marking, 6 per edge.
    let per_marking = (bytes as f64 - 6.0 * e) / s;
    println!(
        "{label:<20} {states:>10} states {edges:>11} edges {seconds:>8.3} s {:>6.2} Mstates/s | {threads} threads {:>8.3} s ×{:.2} | {per_marking:>5.1} B/marking + {:.0} B/edge",
        s / seconds / 1e6,
        p.seconds,
        seconds / p.seconds,
        (bytes as f64 - per_marking * s) / e,
    );
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let max_n: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(18);
    let threads: usize = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(2);
    println!("load average at start: {}", load());
    for n in (10..=max_n).step_by(2) {
        row(
            &format!("philosophers N={n}"),
            &dining_philosophers(n).unwrap(),
            threads,
        );
    }
    for k in [8usize, 10, 12, 14] {
        row(
            &format!("cell k={k}"),
            &k_machine_cell(k, 1.0, 5.0, 1.0).unwrap(),
            threads,
        );
    }
    println!("load average at end: {}", load());
}
