//! Shared helpers of the integration tests: seeded random cells and an independent
//! simulation of the robot running a cycle again and again.
#![allow(dead_code)]

use robocell_schedule::event_graph::{duration, transfer_time};
use robocell_schedule::local_search::SplitMix;
use robocell_schedule::{Action, Instance, InstanceInput, LoadedTravel, Op};

/// Uniform in [a, b).
pub fn uniform(rng: &mut SplitMix, a: f64, b: f64) -> f64 {
    a + (b - a) * (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

/// A random cell with general (non-metric) travel matrices.
pub fn random_cell(seed: u64, m: usize, grippers: usize, storage: usize) -> Instance {
    let mut rng = SplitMix::new(seed);
    let n = m + 2 + storage;
    let matrix = |rng: &mut SplitMix, lo: f64, hi: f64| -> Vec<Vec<f64>> {
        (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| if i == j { 0.0 } else { uniform(rng, lo, hi) })
                    .collect()
            })
            .collect()
    };
    let empty = matrix(&mut rng, 0.5, 4.0);
    let loaded = matrix(&mut rng, 0.8, 5.0);
    Instance::new(InstanceInput {
        processing: (0..m).map(|_| uniform(&mut rng, 0.0, 25.0)).collect(),
        travel_empty: empty,
        travel_loaded: LoadedTravel::Matrix(loaded),
        pick: (0..n).map(|_| uniform(&mut rng, 0.1, 1.0)).collect(),
        place: (0..n).map(|_| uniform(&mut rng, 0.1, 1.0)).collect(),
        grippers,
        storage,
        swap: uniform(&mut rng, 0.1, 1.5),
        ..InstanceInput::default()
    })
    .unwrap()
}

/// Start time of operation 0 in each of `cycles` repetitions, simulated directly: the
/// robot does the operations in order as early as it can, waiting at a machine until
/// its part is processed (free pickup). Machines first unloaded start full and ready.
pub fn simulate(inst: &Instance, ops: &[Op], cycles: usize) -> Vec<f64> {
    let mut ready = vec![0.0; inst.n()];
    let mut held_by = vec![false; inst.grippers()];
    let mut seen = vec![false; inst.grippers()];
    for op in ops {
        if !seen[op.gripper] {
            seen[op.gripper] = true;
            held_by[op.gripper] = op.action == Action::Load;
        }
    }
    let mut t = 0.0;
    let mut prev: Option<Op> = None;
    let mut starts = Vec::with_capacity(cycles);
    for _ in 0..cycles {
        for (j, op) in ops.iter().enumerate() {
            if let Some(p) = prev {
                let held = held_by.iter().filter(|&&h| h).count();
                t += transfer_time(inst, &p, op, held);
            }
            if op.action == Action::Unload && inst.is_machine(op.station) {
                t = f64::max(t, ready[op.station]);
            }
            if j == 0 {
                starts.push(t);
            }
            t += duration(inst, op);
            if op.action == Action::Load && inst.is_machine(op.station) {
                ready[op.station] = t + inst.processing(op.station);
            }
            held_by[op.gripper] = op.action == Action::Unload;
            prev = Some(*op);
        }
    }
    starts
}

/// The simulated periodic regime's period: start-to-start over a late window of 840
/// cycles (a multiple of every cyclicity up to 8).
pub fn simulated_period(inst: &Instance, ops: &[Op]) -> f64 {
    let s = simulate(inst, ops, 4000);
    (s[3999] - s[3999 - 840]) / 840.0
}
