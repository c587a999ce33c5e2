//! Seeded local search over one-gripper 1-unit orders, for cells too large for the exact
//! search (m > 10) or after it hit a limit.
//!
//! Iterated local search: from the best of the textbook's reverse order, the forward
//! order and nearest-pick greedy orders, descend with first-improvement insertion moves
//! (take one activity out of A_1 … A_m and put it elsewhere) and swaps, then perturb
//! the best order by a few random swaps and descend again, until the limits. The
//! random generator is splitmix64 from `seed`, so a run is reproducible. The gap to a
//! lower bound ([`crate::lower_bound`]) is what the caller reports.

use crate::event_graph;
use crate::instance::Instance;
use crate::limits::Budget;
use crate::one_unit::OneUnitEvaluator;
use crate::operation::ops_from_order;
use crate::ranking::Ranking;

/// splitmix64 (Steele, Lea & Flood 2014): small, seedable, good enough for moves.
#[derive(Debug, Clone)]
pub struct SplitMix(u64);

impl SplitMix {
    /// A generator from `seed`.
    pub fn new(seed: u64) -> SplitMix {
        SplitMix(seed)
    }
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// A uniform index below `n` (n ≥ 1).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }
}

struct Evaluator<'a> {
    inst: &'a Instance,
    fast: OneUnitEvaluator,
}

impl Evaluator<'_> {
    fn value(&mut self, order: &[usize]) -> f64 {
        if self.inst.any_no_wait() {
            event_graph::evaluate(self.inst, &ops_from_order(order)).period
        } else {
            self.fast.cycle_time(order)
        }
    }
}

/// Whether `a` is better than `b` by more than rounding (∞ counts as worst).
fn better(a: f64, b: f64) -> bool {
    a < b && !(b.is_finite() && b - a <= 1e-12 * b.abs())
}

fn greedy(inst: &Instance, first: usize) -> Vec<usize> {
    let m = inst.m();
    let mut order = vec![0, first];
    let mut free: Vec<usize> = (1..=m).filter(|&a| a != first).collect();
    while !free.is_empty() {
        let b = order[order.len() - 1];
        let (k, _) = free
            .iter()
            .enumerate()
            .fold((0, f64::INFINITY), |best, (k, &a)| {
                let d = inst.empty(b + 1, a);
                if d < best.1 {
                    (k, d)
                } else {
                    best
                }
            });
        order.push(free.remove(k));
    }
    order
}

fn starts(inst: &Instance) -> Vec<Vec<usize>> {
    let m = inst.m();
    let mut v = vec![
        std::iter::once(0).chain((1..=m).rev()).collect(),
        (0..=m).collect(),
    ];
    v.extend((1..=m).map(|f| greedy(inst, f)));
    v
}

/// First-improvement descent by insertion and swap moves; returns the local optimum.
fn descend(
    ev: &mut Evaluator<'_>,
    mut order: Vec<usize>,
    mut value: f64,
    ranking: &mut Ranking,
    budget: &mut Budget,
) -> (Vec<usize>, f64) {
    let n = order.len();
    let mut cand = order.clone();
    let mut improved = true;
    while improved {
        improved = false;
        'moves: for i in 1..n {
            for j in 1..n {
                if i == j || !budget.tick() {
                    continue;
                }
                for kind in 0..2 {
                    cand.copy_from_slice(&order);
                    if kind == 0 {
                        let a = cand.remove(i);
                        cand.insert(j, a);
                    } else if i < j {
                        cand.swap(i, j);
                    } else {
                        continue;
                    }
                    let v = ev.value(&cand);
                    ranking.offer(v, 1, ops_from_order(&cand));
                    if better(v, value) {
                        order.copy_from_slice(&cand);
                        value = v;
                        improved = true;
                        break 'moves;
                    }
                }
            }
        }
        if budget.stopped().is_some() {
            break;
        }
    }
    (order, value)
}

/// Search orders of `inst` from `seed` until `budget` runs out or `rounds` perturbation
/// rounds pass without improvement; every evaluated order is offered to `ranking`.
pub fn search(
    inst: &Instance,
    seed: u64,
    rounds: usize,
    ranking: &mut Ranking,
    budget: &mut Budget,
) {
    let mut ev = Evaluator {
        inst,
        fast: OneUnitEvaluator::new(inst),
    };
    let mut rng = SplitMix::new(seed);
    let (mut best, mut best_v) = (Vec::new(), f64::INFINITY);
    for s in starts(inst) {
        let v = ev.value(&s);
        ranking.offer(v, 1, ops_from_order(&s));
        if best.is_empty() || better(v, best_v) {
            (best, best_v) = (s, v);
        }
    }
    if best.is_empty() {
        return;
    }
    let n = best.len();
    let mut stale = 0;
    while stale < rounds && budget.stopped().is_none() && !budget.out_of_time() {
        let mut x = best.clone();
        if n > 2 {
            for _ in 0..2 + rng.below(3) {
                let (i, j) = (1 + rng.below(n - 1), 1 + rng.below(n - 1));
                x.swap(i, j);
            }
        }
        let v = ev.value(&x);
        let (y, vy) = descend(&mut ev, x, v, ranking, budget);
        if better(vy, best_v) {
            (best, best_v) = (y, vy);
            stale = 0;
        } else {
            stale += 1;
        }
    }
}
