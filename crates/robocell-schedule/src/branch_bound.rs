//! Exact search over the m! one-gripper 1-unit cycles (A_0 first) by depth-first branch
//! and bound (the cycles of Sethi et al. 1992; bounds after Dawande et al. 2007 §3.3).
//!
//! A node is a prefix A_0, a_1, …, a_L of the order. Its bound is the largest of
//!
//! * the instance bound of [`crate::lower_bound::one_gripper`];
//! * the robot bound R: every activity, the empty moves already fixed, and for every
//!   activity whose successor is still open its cheapest empty move onward;
//! * for each machine i whose load A_{i−1} and unload A_i are both placed, the cycle of
//!   the event graph through the part edge A_{i−1} → A_i and the robot path back:
//!   α_{i−1} + p_i + (robot path A_i → A_{i−1}) — exact for a token-carrying part edge
//!   (A_i placed first), and R minus the placed robot path A_{i−1} → A_i otherwise.
//!
//! Each is a cycle ratio of the completed event graph or a bound on one, so the bound
//! never exceeds the cycle time of any completion: pruning at the `top`-th best keeps
//! the ranking exact. Leaves are evaluated exactly ([`crate::one_unit`], or the event
//! graph when a machine is no-wait). Children are tried nearest pick first.

use crate::event_graph;
use crate::instance::Instance;
use crate::limits::Budget;
use crate::lower_bound;
use crate::one_unit::OneUnitEvaluator;
use crate::operation::ops_from_order;
use crate::ranking::Ranking;

const FREE: usize = usize::MAX;

struct Search<'a> {
    inst: &'a Instance,
    eval: OneUnitEvaluator,
    m: usize,
    act: Vec<f64>,
    min_next: Vec<f64>,
    static_bound: f64,
    order: Vec<usize>,
    pos: Vec<usize>,
    /// Robot time from the start of position 0 to the start of position k (no waits).
    chain: Vec<f64>,
    children: Vec<Vec<usize>>,
    tol: f64,
}

/// Frame values carried down the tree.
#[derive(Clone, Copy)]
struct Frame {
    robot: f64,
    tok0: f64,
    tok1: f64,
}

impl<'a> Search<'a> {
    fn new(inst: &'a Instance) -> Search<'a> {
        let m = inst.m();
        let n = m + 1;
        let mut pos = vec![FREE; n];
        pos[0] = 0;
        Search {
            inst,
            eval: OneUnitEvaluator::new(inst),
            m,
            act: (0..n).map(|a| inst.activity(a)).collect(),
            min_next: (0..n).map(|a| lower_bound::min_next(inst, a)).collect(),
            static_bound: lower_bound::one_gripper(inst),
            order: vec![0],
            pos,
            chain: vec![0.0; n],
            children: vec![Vec::with_capacity(n); n + 1],
            tol: 1e-12 * inst.time_scale() * (n as f64 + 1.0),
        }
    }

    fn leaf(&mut self, ranking: &mut Ranking) {
        let ct = if self.inst.any_no_wait() {
            event_graph::evaluate(self.inst, &ops_from_order(&self.order)).period
        } else {
            self.eval.cycle_time(&self.order)
        };
        if ct < ranking.threshold() {
            ranking.offer(ct, 1, ops_from_order(&self.order));
        }
    }

    /// Bound contributions of appending activity `a` at position `l` (chain[l] set).
    fn extend(&self, f: Frame, b: usize, a: usize, l: usize) -> Frame {
        let mut g = f;
        g.robot += self.inst.empty(b + 1, a) - self.min_next[b];
        if a < self.m && self.pos[a + 1] != FREE {
            let u = self.pos[a + 1];
            let w = self.act[a] + self.inst.processing(a + 1) + self.chain[l] - self.chain[u];
            g.tok1 = g.tok1.max(w);
        }
        if a >= 1 && self.pos[a - 1] != FREE {
            let p = self.pos[a - 1];
            let c = self.act[a - 1] + self.inst.processing(a) - (self.chain[l] - self.chain[p]);
            g.tok0 = g.tok0.max(c);
        }
        g
    }

    fn bound(&self, f: Frame) -> f64 {
        self.static_bound
            .max(f.robot)
            .max(f.robot + f.tok0)
            .max(f.tok1)
    }

    fn dfs(&mut self, f: Frame, ranking: &mut Ranking, budget: &mut Budget) {
        let l = self.order.len();
        if l == self.m + 1 {
            self.leaf(ranking);
            return;
        }
        let b = self.order[l - 1];
        let mut kids = std::mem::take(&mut self.children[l]);
        kids.clear();
        kids.extend((1..=self.m).filter(|&a| self.pos[a] == FREE));
        let inst = self.inst;
        kids.sort_by(|&x, &y| inst.empty(b + 1, x).total_cmp(&inst.empty(b + 1, y)));
        for &a in &kids {
            if !budget.tick() {
                break;
            }
            self.chain[l] = self.chain[l - 1] + self.act[b] + self.inst.empty(b + 1, a);
            let g = self.extend(f, b, a, l);
            if self.bound(g) >= ranking.threshold() - self.tol {
                continue;
            }
            self.order.push(a);
            self.pos[a] = l;
            self.dfs(g, ranking, budget);
            self.pos[a] = FREE;
            self.order.pop();
        }
        self.children[l] = kids;
    }
}

/// Search every 1-unit one-gripper cycle of `inst`, offering each that can enter the
/// ranking (which may hold incumbents already). Returns whether the search completed
/// (false: a limit in `budget` stopped it; the ranking is then the best found).
pub fn search(inst: &Instance, ranking: &mut Ranking, budget: &mut Budget) -> bool {
    let mut s = Search::new(inst);
    let robot: f64 = (0..=inst.m()).map(|a| s.act[a] + s.min_next[a]).sum();
    let f = Frame {
        robot,
        tok0: f64::NEG_INFINITY,
        tok1: f64::NEG_INFINITY,
    };
    if budget.tick() {
        s.dfs(f, ranking, budget);
    }
    budget.stopped().is_none()
}

/// Every order A_0, permutation of 1 … m (for tests and brute force), in lexicographic
/// order; `visit` gets each.
pub fn for_each_order(m: usize, mut visit: impl FnMut(&[usize])) {
    let mut rest: Vec<usize> = (1..=m).collect();
    let mut order = vec![0];
    permute(&mut rest, &mut order, &mut visit);
}

fn permute(rest: &mut Vec<usize>, order: &mut Vec<usize>, visit: &mut impl FnMut(&[usize])) {
    if rest.is_empty() {
        visit(order);
        return;
    }
    for i in 0..rest.len() {
        let a = rest.remove(i);
        order.push(a);
        permute(rest, order, visit);
        order.pop();
        rest.insert(i, a);
    }
}
