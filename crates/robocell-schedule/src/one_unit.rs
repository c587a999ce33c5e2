//! Fast steady-state cycle time of a 1-unit, one-gripper, free-pickup cycle
//! (Sethi et al. 1992; Crama & van de Klundert 1997; Dawande et al. 2007 ch. 3).
//!
//! The cycle visits the activities in `order` (a permutation of 0 … m, A_0 first).
//! Its event graph has one node per activity (the start of A_a, at position k):
//!
//! * robot edge k → k + 1, weight α_a + δ(a + 1, next) where α_a = pick_a + d_a +
//!   place_{a+1} is the activity and δ the empty move to the next pick; one token on
//!   the edge from the last position back to A_0;
//! * part edge A_{i−1} → A_i, weight α_{i−1} + p_i (machine i processes between its
//!   load, the end of A_{i−1}, and its unload, the start of A_i); one token when A_i
//!   comes before A_{i−1} in the order (it unloads the part loaded in the previous cycle).
//!
//! So the graph is the robot's Hamiltonian cycle plus the part's path A_0 → … → A_m,
//! every node has at most two out-edges, and every cycle carries a token. The cycle
//! time is its maximum cycle ratio, computed by Howard's policy iteration
//! (Cochet-Terrasson, Cohen, Gaubert, McGettrick & Quadrat 1998): O(m) work per
//! iteration, a handful of iterations in practice. Critical cycles may carry two or more
//! tokens (then the robot's waits alternate between cycles), which is why a single pass
//! over the waits is not enough in general.

use crate::instance::Instance;

/// Reusable workspace for evaluating many orders of one cell without allocating.
#[derive(Debug, Clone)]
pub struct OneUnitEvaluator {
    m: usize,
    n: usize,
    /// α_a, activity durations.
    act: Vec<f64>,
    /// p_i at index i (index 0 unused).
    processing: Vec<f64>,
    /// δ(i, j) flattened over stations 0 … m + 1 (row stride `n + 1`).
    empty: Vec<f64>,
    pos: Vec<usize>,
    // Graph: per node up to two edges.
    to: Vec<[usize; 2]>,
    w: Vec<[f64; 2]>,
    tok: Vec<[f64; 2]>,
    deg: Vec<u8>,
    // Howard's state.
    policy: Vec<u8>,
    eta: Vec<f64>,
    x: Vec<f64>,
    mark: Vec<u8>,
    stack: Vec<usize>,
    tol: f64,
    iterations: usize,
}

impl OneUnitEvaluator {
    /// A workspace for `inst` (its one-gripper activities; no-wait flags are ignored —
    /// use [`crate::event_graph::evaluate`] for no-wait cells).
    pub fn new(inst: &Instance) -> OneUnitEvaluator {
        let m = inst.m();
        let n = m + 1;
        let stations = m + 2;
        let act = (0..n).map(|a| inst.activity(a)).collect();
        let mut processing = vec![0.0; n];
        for (i, p) in processing.iter_mut().enumerate().skip(1) {
            *p = inst.processing(i);
        }
        let mut empty = vec![0.0; stations * stations];
        for i in 0..stations {
            for j in 0..stations {
                empty[i * stations + j] = inst.empty(i, j);
            }
        }
        OneUnitEvaluator {
            m,
            n,
            act,
            processing,
            empty,
            pos: vec![0; n],
            to: vec![[0; 2]; n],
            w: vec![[0.0; 2]; n],
            tok: vec![[0.0; 2]; n],
            deg: vec![0; n],
            policy: vec![0; n],
            eta: vec![0.0; n],
            x: vec![0.0; n],
            mark: vec![0; n],
            stack: Vec::with_capacity(n),
            tol: 1e-12 * inst.time_scale() * (n as f64 + 1.0),
            iterations: 0,
        }
    }

    /// Number of machines.
    pub fn m(&self) -> usize {
        self.m
    }

    /// Policy iterations of the last evaluation.
    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// Cycle time of the 1-unit cycle `order` (a permutation of 0 … m; any rotation), s.
    /// The order is not checked here (the search calls this in its inner loop); use
    /// [`crate::operation::check_order`] first for input from outside.
    pub fn cycle_time(&mut self, order: &[usize]) -> f64 {
        self.build(order);
        self.howard()
    }

    /// The robot's own cycle time (activities and empty moves, no waiting), s.
    pub fn robot_time(&self, order: &[usize]) -> f64 {
        let n = self.n;
        (0..n)
            .map(|k| {
                let a = order[k];
                self.act[a] + self.empty[(a + 1) * (self.m + 2) + order[(k + 1) % n]]
            })
            .sum()
    }

    fn build(&mut self, order: &[usize]) {
        let n = self.n;
        let stride = self.m + 2;
        for (k, &a) in order.iter().enumerate() {
            self.pos[a] = k;
        }
        for k in 0..n {
            let a = order[k];
            let next = order[(k + 1) % n];
            self.to[k][0] = (k + 1) % n;
            self.w[k][0] = self.act[a] + self.empty[(a + 1) * stride + next];
            self.tok[k][0] = if k + 1 == n { 1.0 } else { 0.0 };
            self.deg[k] = 1;
            if a < self.m {
                let u = self.pos[a + 1];
                self.to[k][1] = u;
                self.w[k][1] = self.act[a] + self.processing[a + 1];
                self.tok[k][1] = if u < k { 1.0 } else { 0.0 };
                self.deg[k] = 2;
            }
        }
    }

    /// Howard's policy iteration for the maximum cycle ratio of the built graph.
    fn howard(&mut self) -> f64 {
        let n = self.n;
        // Start from the robot's own cycle (every node on its chain edge): one policy
        // cycle, and in practice two or three improvements to the optimum.
        self.policy.iter_mut().for_each(|p| *p = 0);
        self.iterations = 0;
        for _ in 0..(10 * n + 10) {
            self.iterations += 1;
            self.values();
            if !self.improve() {
                break;
            }
        }
        self.eta.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b))
    }

    /// Value determination: cycle ratio η and bias x of every node under the policy.
    fn values(&mut self) {
        let n = self.n;
        self.mark.iter_mut().for_each(|m| *m = 0);
        for s in 0..n {
            if self.mark[s] != 0 {
                continue;
            }
            self.stack.clear();
            let mut v = s;
            while self.mark[v] == 0 {
                self.mark[v] = 1;
                self.stack.push(v);
                v = self.to[v][self.policy[v] as usize];
            }
            if self.mark[v] == 1 {
                self.resolve_cycle(v);
            }
            // Nodes still on the stack lead into resolved nodes: unwind in reverse.
            while let Some(u) = self.stack.pop() {
                if self.mark[u] == 2 {
                    continue;
                }
                let e = self.policy[u] as usize;
                let t = self.to[u][e];
                self.eta[u] = self.eta[t];
                self.x[u] = self.w[u][e] - self.eta[t] * self.tok[u][e] + self.x[t];
                self.mark[u] = 2;
            }
        }
    }

    /// A new policy cycle through `r`: its ratio, and biases with x(r) = 0.
    fn resolve_cycle(&mut self, r: usize) {
        let (mut w, mut h) = (0.0, 0.0);
        let mut v = r;
        loop {
            let e = self.policy[v] as usize;
            w += self.w[v][e];
            h += self.tok[v][e];
            v = self.to[v][e];
            if v == r {
                break;
            }
        }
        let eta = if h > 0.0 { w / h } else { f64::INFINITY };
        // Biases backwards along the cycle: the stack holds it from r to its end.
        let start = self.stack.iter().rposition(|&u| u == r).unwrap_or(0);
        self.eta[r] = eta;
        self.x[r] = 0.0;
        self.mark[r] = 2;
        for idx in (start + 1..self.stack.len()).rev() {
            let u = self.stack[idx];
            let e = self.policy[u] as usize;
            let t = self.to[u][e];
            self.eta[u] = eta;
            self.x[u] = self.w[u][e] - eta * self.tok[u][e] + self.x[t];
            self.mark[u] = 2;
        }
        self.stack.truncate(start);
    }

    /// Policy improvement; returns whether the policy changed.
    fn improve(&mut self) -> bool {
        let n = self.n;
        let tol = self.tol;
        let mut changed = false;
        for v in 0..n {
            let cur = self.policy[v] as usize;
            let mut best = cur;
            for e in 0..self.deg[v] as usize {
                if self.eta[self.to[v][e]] > self.eta[self.to[v][best]] + tol {
                    best = e;
                }
            }
            if best != cur {
                self.policy[v] = best as u8;
                changed = true;
            }
        }
        if changed {
            return true;
        }
        for v in 0..n {
            let cur = self.policy[v] as usize;
            let val = |s: &Self, e: usize| {
                let t = s.to[v][e];
                s.w[v][e] - s.eta[t] * s.tok[v][e] + s.x[t]
            };
            let mut best = cur;
            let mut best_val = val(self, cur);
            for e in 0..self.deg[v] as usize {
                let t = self.to[v][e];
                if (self.eta[t] - self.eta[v]).abs() > tol {
                    continue;
                }
                let ve = val(self, e);
                if ve > best_val + tol {
                    best = e;
                    best_val = ve;
                }
            }
            if best != cur {
                self.policy[v] = best as u8;
                changed = true;
            }
        }
        changed
    }
}

/// Cycle time of one 1-unit one-gripper free-pickup cycle (allocates a workspace).
pub fn cycle_time(inst: &Instance, order: &[usize]) -> f64 {
    OneUnitEvaluator::new(inst).cycle_time(order)
}
