//! The net N = {P, T, F, H, μ0} of textbook lecture 16 and its token game.
//!
//! Symbols → names: P → [`Net::places`], T → [`Net::transitions`], F(p, t) (input
//! incidence, the textbook's T×P matrix) → [`Transition::inputs`] / [`Net::input_matrix`],
//! H(p, t) → [`Transition::outputs`] / [`Net::output_matrix`], C = H − F →
//! [`Net::incidence_matrix`], μ0 → [`Net::initial_marking`].
//!
//! Firing rule (16.1): t is enabled at μ when μ(p) ≥ F(p, t) for every p; firing gives
//! μ'(p) = μ(p) − F(p, t) + H(p, t). Extensions, each optional: place capacities
//! (t is disabled when firing would put more than cap(p) tokens in p), read (test)
//! arcs (μ(p) ≥ w required, nothing consumed) and inhibitor arcs (μ(p) < w required).

use std::collections::HashMap;

use crate::error::{PetriError, Result};

/// Most entries of a dense transitions × places matrix (incidence, invariants):
/// 16 million, 128 MB of `i64` per copy (docs/limits.md).
pub const MAX_DENSE_ENTRIES: usize = 16_000_000;

/// A marking μ: token count per place, in the order of [`Net::places`].
pub type Marking = Vec<u32>;

/// A place: a condition of the modelled system ("robot free", "machine 1 working").
#[derive(Debug, Clone, PartialEq)]
pub struct Place {
    /// Identifier used in files, arcs and messages (`P0`).
    pub id: String,
    /// Short human name (defaults to the id).
    pub name: String,
    /// What a token here means (the textbook's "content of places").
    pub description: String,
    /// Tokens in the initial marking μ0.
    pub initial: u32,
    /// Optional capacity: firings that would exceed it are disabled.
    pub capacity: Option<u32>,
}

/// A transition: an event of the modelled system ("grip blank").
#[derive(Debug, Clone, PartialEq)]
pub struct Transition {
    /// Identifier used in files, arcs and messages (`t1`).
    pub id: String,
    /// Short human name (defaults to the id).
    pub name: String,
    /// What the event is.
    pub description: String,
    /// Deterministic firing duration, s (0 = immediate).
    pub delay: f64,
    /// Optional delay interval [min, max], s (documented, used by interval-aware tools).
    pub interval: Option<(f64, f64)>,
    /// Input arcs (place index, weight F(p, t)), sorted by place.
    pub inputs: Vec<(usize, u32)>,
    /// Output arcs (place index, weight H(p, t)), sorted by place.
    pub outputs: Vec<(usize, u32)>,
    /// Inhibitor arcs (place index, w): enabled only while μ(p) < w.
    pub inhibitors: Vec<(usize, u32)>,
    /// Read (test) arcs (place index, w): need μ(p) ≥ w, consume nothing.
    pub reads: Vec<(usize, u32)>,
}

impl Transition {
    /// Net change C(p, t) = H(p, t) − F(p, t) for every place touched, sorted by place.
    pub fn change(&self) -> Vec<(usize, i64)> {
        let mut out: Vec<(usize, i64)> = Vec::new();
        for &(p, w) in &self.inputs {
            out.push((p, -i64::from(w)));
        }
        for &(p, w) in &self.outputs {
            match out.iter_mut().find(|(q, _)| *q == p) {
                Some(e) => e.1 += i64::from(w),
                None => out.push((p, i64::from(w))),
            }
        }
        out.sort_by_key(|e| e.0);
        out
    }
}

/// Kind of an arc between a place and a transition.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArcKind {
    /// Consumes (place → transition) or produces (transition → place).
    Normal,
    /// Place → transition; the transition is enabled only while μ(p) < weight.
    Inhibitor,
    /// Place → transition; needs μ(p) ≥ weight and consumes nothing.
    Read,
}

/// An immutable, validated Petri net.
#[derive(Debug, Clone, PartialEq)]
pub struct Net {
    /// Name of the net.
    pub name: String,
    /// What the net models.
    pub description: String,
    /// Places, in marking order.
    pub places: Vec<Place>,
    /// Transitions, in matrix-row order.
    pub transitions: Vec<Transition>,
}

/// Builds a [`Net`] element by element, validating ids, arc ends and weights.
#[derive(Debug, Clone, Default)]
pub struct NetBuilder {
    name: String,
    description: String,
    places: Vec<Place>,
    transitions: Vec<Transition>,
    place_index: HashMap<String, usize>,
    transition_index: HashMap<String, usize>,
}

impl NetBuilder {
    /// An empty net with a name.
    pub fn new(name: impl Into<String>) -> Self {
        NetBuilder {
            name: name.into(),
            ..Default::default()
        }
    }

    /// Set the description of the net.
    pub fn describe(&mut self, description: impl Into<String>) -> &mut Self {
        self.description = description.into();
        self
    }

    fn check_new_id(&self, id: &str) -> Result<()> {
        if id.trim().is_empty() {
            return Err(PetriError::Model("an id must not be empty".into()));
        }
        if self.place_index.contains_key(id) {
            return Err(PetriError::Model(format!(
                "duplicate id `{id}`: a place with this id already exists"
            )));
        }
        if self.transition_index.contains_key(id) {
            return Err(PetriError::Model(format!(
                "duplicate id `{id}`: a transition with this id already exists"
            )));
        }
        Ok(())
    }

    /// Add a place with its initial tokens; returns its index.
    pub fn place(&mut self, id: &str, tokens: u32) -> Result<usize> {
        self.check_new_id(id)?;
        let i = self.places.len();
        self.places.push(Place {
            id: id.to_string(),
            name: id.to_string(),
            description: String::new(),
            initial: tokens,
            capacity: None,
        });
        self.place_index.insert(id.to_string(), i);
        Ok(i)
    }

    /// Set name, description and capacity of a place added before.
    pub fn place_info(
        &mut self,
        index: usize,
        name: Option<&str>,
        description: Option<&str>,
        capacity: Option<u32>,
    ) -> Result<()> {
        let p = self
            .places
            .get_mut(index)
            .ok_or_else(|| PetriError::Model(format!("no place with index {index}")))?;
        if let Some(n) = name {
            p.name = n.to_string();
        }
        if let Some(d) = description {
            p.description = d.to_string();
        }
        if let Some(c) = capacity {
            if p.initial > c {
                return Err(PetriError::Model(format!(
                    "place `{}` starts with {} tokens, more than its capacity {c}",
                    p.id, p.initial
                )));
            }
        }
        p.capacity = capacity;
        Ok(())
    }

    /// Add a transition with its delay (s); returns its index.
    pub fn transition(&mut self, id: &str, delay: f64) -> Result<usize> {
        self.check_new_id(id)?;
        if !(delay.is_finite() && delay >= 0.0) {
            return Err(PetriError::Model(format!(
                "transition `{id}`: delay {delay} s must be finite and ≥ 0"
            )));
        }
        let i = self.transitions.len();
        self.transitions.push(Transition {
            id: id.to_string(),
            name: id.to_string(),
            description: String::new(),
            delay,
            interval: None,
            inputs: Vec::new(),
            outputs: Vec::new(),
            inhibitors: Vec::new(),
            reads: Vec::new(),
        });
        self.transition_index.insert(id.to_string(), i);
        Ok(i)
    }

    /// Set name, description and delay interval of a transition added before.
    pub fn transition_info(
        &mut self,
        index: usize,
        name: Option<&str>,
        description: Option<&str>,
        interval: Option<(f64, f64)>,
    ) -> Result<()> {
        let t = self
            .transitions
            .get_mut(index)
            .ok_or_else(|| PetriError::Model(format!("no transition with index {index}")))?;
        if let Some(n) = name {
            t.name = n.to_string();
        }
        if let Some(d) = description {
            t.description = d.to_string();
        }
        if let Some((lo, hi)) = interval {
            if !(lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo <= hi) {
                return Err(PetriError::Model(format!(
                    "transition `{}`: interval [{lo}, {hi}] s must satisfy 0 ≤ min ≤ max",
                    t.id
                )));
            }
        }
        t.interval = interval;
        Ok(())
    }

    /// Add an arc `from → to` (one a place, the other a transition) with a weight ≥ 1.
    pub fn arc(&mut self, from: &str, to: &str, weight: u32, kind: ArcKind) -> Result<()> {
        if weight == 0 {
            return Err(PetriError::Model(format!(
                "arc {from} → {to}: weight 0; arc weights must be integers ≥ 1"
            )));
        }
        let fp = self.place_index.get(from).copied();
        let ft = self.transition_index.get(from).copied();
        let tp = self.place_index.get(to).copied();
        let tt = self.transition_index.get(to).copied();
        if fp.is_none() && ft.is_none() {
            return Err(PetriError::Model(format!(
                "arc {from} → {to}: unknown id `{from}` (no place or transition has it)"
            )));
        }
        if tp.is_none() && tt.is_none() {
            return Err(PetriError::Model(format!(
                "arc {from} → {to}: unknown id `{to}` (no place or transition has it)"
            )));
        }
        let (list, p, t) = match (fp, ft, tp, tt) {
            (Some(p), _, _, Some(t)) => {
                let tr = &mut self.transitions[t];
                let list = match kind {
                    ArcKind::Normal => &mut tr.inputs,
                    ArcKind::Inhibitor => &mut tr.inhibitors,
                    ArcKind::Read => &mut tr.reads,
                };
                (list, p, t)
            }
            (_, Some(t), Some(p), _) => {
                if kind != ArcKind::Normal {
                    return Err(PetriError::Model(format!(
                        "arc {from} → {to}: inhibitor and read arcs go from a place to a transition"
                    )));
                }
                (&mut self.transitions[t].outputs, p, t)
            }
            (Some(_), _, Some(_), _) => {
                return Err(PetriError::Model(format!(
                    "arc {from} → {to} joins two places; an arc joins a place and a transition"
                )))
            }
            _ => {
                return Err(PetriError::Model(format!(
                    "arc {from} → {to} joins two transitions; an arc joins a place and a transition"
                )))
            }
        };
        let _ = t;
        match list.iter_mut().find(|e| e.0 == p) {
            Some(e) => {
                e.1 = e.1.checked_add(weight).ok_or_else(|| {
                    PetriError::Model(format!("arc {from} → {to}: weight overflows"))
                })?
            }
            None => list.push((p, weight)),
        }
        list.sort_by_key(|e| e.0);
        Ok(())
    }

    /// Index of a place id added before.
    pub fn place_index(&self, id: &str) -> Option<usize> {
        self.place_index.get(id).copied()
    }

    /// Finish: the net must have at least one place and one transition.
    pub fn build(self) -> Result<Net> {
        if self.places.is_empty() {
            return Err(PetriError::Model("the net has no places".into()));
        }
        if self.transitions.is_empty() {
            return Err(PetriError::Model("the net has no transitions".into()));
        }
        Ok(Net {
            name: self.name,
            description: self.description,
            places: self.places,
            transitions: self.transitions,
        })
    }
}

impl Net {
    /// The initial marking μ0.
    pub fn initial_marking(&self) -> Marking {
        self.places.iter().map(|p| p.initial).collect()
    }

    /// Index of a place by id.
    pub fn place_index(&self, id: &str) -> Option<usize> {
        self.places.iter().position(|p| p.id == id)
    }

    /// Index of a transition by id (or by name when no id matches).
    pub fn transition_index(&self, id: &str) -> Option<usize> {
        self.transitions
            .iter()
            .position(|t| t.id == id)
            .or_else(|| self.transitions.iter().position(|t| t.name == id))
    }

    /// Index of a transition, or an input error listing the valid ids.
    pub fn require_transition(&self, id: &str) -> Result<usize> {
        self.transition_index(id).ok_or_else(|| {
            let ids: Vec<&str> = self.transitions.iter().map(|t| t.id.as_str()).collect();
            PetriError::Input(format!(
                "unknown transition `{id}`; the net has {}",
                ids.join(", ")
            ))
        })
    }

    /// Check that a marking has one count per place.
    pub fn check_marking(&self, m: &[u32]) -> Result<()> {
        if m.len() != self.places.len() {
            return Err(PetriError::Input(format!(
                "the marking has {} values, the net has {} places",
                m.len(),
                self.places.len()
            )));
        }
        Ok(())
    }

    /// Why t is not enabled at μ (empty when it is enabled).
    pub fn why_disabled(&self, m: &[u32], t: usize) -> Vec<String> {
        let tr = &self.transitions[t];
        let mut why = Vec::new();
        for &(p, w) in tr.inputs.iter().chain(tr.reads.iter()) {
            if m[p] < w {
                why.push(format!("{} has {}, needs {w}", self.places[p].id, m[p]));
            }
        }
        for &(p, w) in &tr.inhibitors {
            if m[p] >= w {
                why.push(format!(
                    "{} has {}, inhibitor needs fewer than {w}",
                    self.places[p].id, m[p]
                ));
            }
        }
        for &(p, w) in &tr.outputs {
            if let Some(cap) = self.places[p].capacity {
                let before = u64::from(m[p]);
                let consumed = tr
                    .inputs
                    .iter()
                    .find(|e| e.0 == p)
                    .map_or(0, |e| u64::from(e.1));
                let after = before.saturating_sub(consumed) + u64::from(w);
                if after > u64::from(cap) {
                    why.push(format!(
                        "{} would hold {after}, capacity {cap}",
                        self.places[p].id
                    ));
                }
            }
        }
        why
    }

    /// Is t enabled at μ? (16.1 plus read, inhibitor and capacity conditions.)
    pub fn is_enabled(&self, m: &[u32], t: usize) -> bool {
        let tr = &self.transitions[t];
        tr.inputs.iter().all(|&(p, w)| m[p] >= w)
            && tr.reads.iter().all(|&(p, w)| m[p] >= w)
            && tr.inhibitors.iter().all(|&(p, w)| m[p] < w)
            && (tr
                .outputs
                .iter()
                .all(|&(p, w)| match self.places[p].capacity {
                    None => true,
                    Some(cap) => {
                        let consumed = tr.inputs.iter().find(|e| e.0 == p).map_or(0, |e| e.1);
                        u64::from(m[p] - consumed.min(m[p])) + u64::from(w) <= u64::from(cap)
                    }
                }))
    }

    /// Indices of the transitions enabled at μ.
    pub fn enabled(&self, m: &[u32]) -> Vec<usize> {
        (0..self.transitions.len())
            .filter(|&t| self.is_enabled(m, t))
            .collect()
    }

    /// Fire t at μ: μ'(p) = μ(p) − F(p, t) + H(p, t). Errors name the places short of tokens.
    pub fn fire(&self, m: &[u32], t: usize) -> Result<Marking> {
        self.check_marking(m)?;
        let tr = self
            .transitions
            .get(t)
            .ok_or_else(|| PetriError::Input(format!("no transition with index {t}")))?;
        let why = self.why_disabled(m, t);
        if !why.is_empty() {
            return Err(PetriError::NotEnabled {
                transition: tr.id.clone(),
                reason: why.join("; "),
            });
        }
        let mut next = m.to_vec();
        for &(p, w) in &tr.inputs {
            next[p] -= w;
        }
        for &(p, w) in &tr.outputs {
            next[p] = next[p].checked_add(w).ok_or_else(|| {
                PetriError::Input(format!(
                    "firing `{}` overflows the token count of {}",
                    tr.id, self.places[p].id
                ))
            })?;
        }
        Ok(next)
    }

    /// Fire a sequence of transitions (by index); returns every marking, μ first.
    /// The error of a disabled step says which step it is.
    pub fn fire_sequence(&self, m: &[u32], seq: &[usize]) -> Result<Vec<Marking>> {
        let mut out = vec![m.to_vec()];
        for (k, &t) in seq.iter().enumerate() {
            let last = out.last().cloned().unwrap_or_default();
            let next = self.fire(&last, t).map_err(|e| match e {
                PetriError::NotEnabled { transition, reason } => PetriError::NotEnabled {
                    transition,
                    reason: format!("{reason} (step {} of the sequence)", k + 1),
                },
                other => other,
            })?;
            out.push(next);
        }
        Ok(out)
    }

    /// F as the textbook prints it: rows transitions, columns places, F[t][p] = F(p, t).
    pub fn input_matrix(&self) -> Vec<Vec<i64>> {
        self.matrix(|t| &t.inputs)
    }

    /// H: rows transitions, columns places, H[t][p] = H(p, t).
    pub fn output_matrix(&self) -> Vec<Vec<i64>> {
        self.matrix(|t| &t.outputs)
    }

    /// Refuse a dense transitions × places matrix larger than [`MAX_DENSE_ENTRIES`]
    /// before it is allocated (`what` names the analysis that needs it).
    pub fn check_dense(&self, what: &str) -> Result<()> {
        let (t, p) = (self.transitions.len(), self.places.len());
        let entries = t.saturating_mul(p);
        if entries > MAX_DENSE_ENTRIES {
            return Err(PetriError::Input(format!(
                "{what} needs a dense {t} × {p} matrix ({entries} entries, {} MB); \
                 the limit is {MAX_DENSE_ENTRIES} entries (docs/limits.md)",
                entries.saturating_mul(8) / 1_000_000
            )));
        }
        Ok(())
    }

    /// C = H − F: rows transitions, columns places (the textbook's T×P orientation).
    pub fn incidence_matrix(&self) -> Vec<Vec<i64>> {
        let f = self.input_matrix();
        let h = self.output_matrix();
        f.iter()
            .zip(h.iter())
            .map(|(fr, hr)| hr.iter().zip(fr.iter()).map(|(a, b)| a - b).collect())
            .collect()
    }

    fn matrix(&self, arcs: impl Fn(&Transition) -> &Vec<(usize, u32)>) -> Vec<Vec<i64>> {
        self.transitions
            .iter()
            .map(|t| {
                let mut row = vec![0i64; self.places.len()];
                for &(p, w) in arcs(t) {
                    row[p] = i64::from(w);
                }
                row
            })
            .collect()
    }

    /// Is the net a marked graph (event graph): every place has exactly one input and
    /// one output transition, arc weights 1, no inhibitor/read arcs, no capacities?
    pub fn is_marked_graph(&self) -> bool {
        let np = self.places.len();
        let mut ins = vec![0usize; np];
        let mut outs = vec![0usize; np];
        for t in &self.transitions {
            if !t.inhibitors.is_empty() || !t.reads.is_empty() {
                return false;
            }
            for &(p, w) in &t.inputs {
                if w != 1 {
                    return false;
                }
                outs[p] += 1;
            }
            for &(p, w) in &t.outputs {
                if w != 1 {
                    return false;
                }
                ins[p] += 1;
            }
        }
        self.places.iter().all(|p| p.capacity.is_none())
            && ins.iter().zip(outs.iter()).all(|(&a, &b)| a == 1 && b == 1)
    }

    /// Transition ids of a sequence of indices.
    pub fn names(&self, seq: &[usize]) -> Vec<String> {
        seq.iter()
            .map(|&t| self.transitions[t].id.clone())
            .collect()
    }
}
