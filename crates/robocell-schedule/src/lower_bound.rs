//! Lower bounds on the cycle time per part of any cycle of a cell.
//!
//! Two classic arguments (Sethi et al. 1992 for the additive cell; Dawande et al. 2007
//! §3.3 and ch. 6 for general travel and dual grippers), stated for general matrices:
//!
//! * **machine bound**: between two loads of machine i the part is placed (place_i),
//!   processed (p_i) and unloaded (pick_i); with one gripper and no storage the robot
//!   must then carry it on (α_i), return to station i − 1 by some route and bring the
//!   next part (α_{i−1}), so per part T ≥ α_{i−1} + p_i + α_i + R(i + 1, i − 1) where R
//!   is the shortest robot route (empty moves and activities, Floyd–Warshall). With
//!   storage the part may leave to and come from a storage position; with two grippers
//!   the robot may stay and switch grippers (θ) instead of leaving.
//! * **robot bound**: the robot performs every operation once per part and arrives at
//!   every station at least once from elsewhere; with one gripper every activity is
//!   followed by an empty move to another activity's pick.
//!
//! Every bound holds for k-unit cycles per part, for no-wait machines (extra constraints
//! only raise the cycle time) and for every cycle the searches consider.

use crate::instance::Instance;

/// min over both travel matrices (any move, loaded or not), s.
fn any_move(inst: &Instance, i: usize, j: usize) -> f64 {
    inst.empty(i, j).min(inst.loaded(i, j))
}

/// Shortest robot routes between stations using empty moves and one-gripper
/// activities A_a (a → a + 1, duration α_a), by Floyd–Warshall.
pub fn robot_routes(inst: &Instance) -> Vec<Vec<f64>> {
    let s = inst.m() + 2;
    let mut d: Vec<Vec<f64>> = (0..s)
        .map(|i| (0..s).map(|j| inst.empty(i, j)).collect())
        .collect();
    for a in 0..=inst.m() {
        d[a][a + 1] = d[a][a + 1].min(inst.activity(a));
    }
    for i in 0..s {
        d[i][i] = d[i][i].min(0.0);
    }
    for k in 0..s {
        for i in 0..s {
            for j in 0..s {
                let via = d[i][k] + d[k][j];
                if via < d[i][j] {
                    d[i][j] = via;
                }
            }
        }
    }
    d
}

/// Shortest pure travel between all stations (any move), by Floyd–Warshall.
fn travel_routes(inst: &Instance) -> Vec<Vec<f64>> {
    let n = inst.n();
    let mut d: Vec<Vec<f64>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| if i == j { 0.0 } else { any_move(inst, i, j) })
                .collect()
        })
        .collect();
    for k in 0..n {
        for i in 0..n {
            for j in 0..n {
                let via = d[i][k] + d[k][j];
                if via < d[i][j] {
                    d[i][j] = via;
                }
            }
        }
    }
    d
}

/// One-gripper machine bound for machine i without storage, s.
fn machine_one_gripper(inst: &Instance, routes: &[Vec<f64>], i: usize) -> f64 {
    inst.activity(i - 1) + inst.processing(i) + inst.activity(i) + routes[i + 1][i - 1]
}

/// Machine bound for machine i allowing storage (and pure travel routes), s: the part
/// goes to i + 1 or a storage position, the next one comes from i − 1 or storage.
fn machine_with_storage(inst: &Instance, d: &[Vec<f64>], i: usize) -> f64 {
    let stores: Vec<usize> = (inst.m() + 2..inst.n()).collect();
    let dests = std::iter::once(i + 1).chain(stores.iter().copied());
    let mut best = f64::INFINITY;
    for dst in dests {
        let leave = inst.loaded(i, dst) + inst.place(dst);
        let srcs = std::iter::once(i - 1).chain(stores.iter().copied());
        for src in srcs {
            let back = d[dst][src] + inst.pick(src) + inst.loaded(src, i);
            best = best.min(leave + back);
        }
    }
    inst.place(i) + inst.processing(i) + inst.pick(i) + best
}

/// Two-gripper machine bound: stay and switch (θ) or leave and come back, s.
fn machine_two_grippers(inst: &Instance, d: &[Vec<f64>], i: usize) -> f64 {
    let away = (0..inst.n())
        .filter(|&s| s != i)
        .map(|s| d[i][s] + d[s][i])
        .fold(f64::INFINITY, f64::min);
    inst.place(i) + inst.processing(i) + inst.pick(i) + inst.swap().min(away)
}

/// Robot bound valid for every gripper count and storage, per part of a `k`-unit
/// cycle: all picks and places of one part's route, and one arrival from elsewhere at
/// each station per cycle (two grippers may serve a station twice in one visit), s.
fn robot_any(inst: &Instance, k: usize) -> f64 {
    let m = inst.m();
    let ops: f64 = (0..=m).map(|s| inst.pick(s)).sum::<f64>()
        + (1..=m + 1).map(|s| inst.place(s)).sum::<f64>();
    let arrivals: f64 = (0..=m + 1)
        .map(|s| {
            (0..inst.n())
                .filter(|&t| t != s)
                .map(|t| any_move(inst, t, s))
                .fold(f64::INFINITY, f64::min)
        })
        .sum();
    ops + arrivals / k.max(1) as f64
}

/// One-gripper robot bound without storage: activities plus, after each activity, the
/// cheapest empty move to another activity's pick, s.
pub fn robot_one_gripper(inst: &Instance) -> f64 {
    let m = inst.m();
    (0..=m).map(|a| inst.activity(a) + min_next(inst, a)).sum()
}

/// Cheapest empty move after A_a to the pick of another activity, s.
pub fn min_next(inst: &Instance, a: usize) -> f64 {
    (0..=inst.m())
        .filter(|&b| b != a)
        .map(|b| inst.empty(a + 1, b))
        .fold(f64::INFINITY, f64::min)
}

/// Per-part lower bound on every 1-unit one-gripper cycle without storage, s.
pub fn one_gripper(inst: &Instance) -> f64 {
    let routes = robot_routes(inst);
    (1..=inst.m())
        .map(|i| machine_one_gripper(inst, &routes, i))
        .fold(robot_one_gripper(inst), f64::max)
}

/// Per-part lower bound on every cycle of at most `k` units the cell allows (its
/// grippers and storage), s.
pub fn cell(inst: &Instance, k: usize) -> f64 {
    if inst.grippers() == 1 && inst.storage() == 0 {
        return one_gripper(inst);
    }
    let d = travel_routes(inst);
    (1..=inst.m())
        .map(|i| {
            let one = machine_with_storage(inst, &d, i);
            if inst.grippers() == 2 {
                one.min(machine_two_grippers(inst, &d, i))
            } else {
                one
            }
        })
        .fold(robot_any(inst, k), f64::max)
}
