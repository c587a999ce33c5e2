//! Explicit reachability graph (textbook §16.1: markings as vertices, firings as
//! labelled arcs), built breadth- or depth-first with compact storage.
//!
//! Storage: every marking is bit-packed (each place gets the bits its largest count
//! so far needs, widened — and the arena re-packed — when a count outgrows them; a
//! safe net costs one bit per place; no field straddles a 64-bit word) and kept in
//! one byte arena, `row_bytes` per marking. An open-addressing table of `u32` state
//! numbers with 32 hash bits beside each, hashed on the packed row, finds duplicates.
//! Edges are kept in compressed-sparse-row form: `u32` target plus `u16` transition
//! label per edge and one `u32` offset per state.
//!
//! Speed: the transitions are compiled against the bit layout, so enabledness is a
//! few mask compares on the packed words and firing is a subtract and an add per
//! touched word (multi-bit counts, weights > 1, capacities and inhibitors get a
//! per-field check; a count that would outgrow its field takes a slow path that
//! widens it). Breadth-first search expands the queue in batches of a few thousand
//! successors: (A) every successor row and its hash is generated, (B) the successors
//! are looked up in the table with the slots and the stored rows prefetched well
//! ahead, new ones entered provisionally, (C) in one pass in order, the new ones get
//! their state numbers and the edges are written. With `threads` ≠ 1 (once the
//! queue is long) phases A and B run on a thread pool: A over runs of states, B over
//! shards of the table (split by hash bits), and the next batch's phase A beside this
//! batch's phase B. Phase C stays sequential, so the state numbering is exactly that
//! of the sequential search, whatever the number of threads. Depth-first search
//! expands one state per batch, sequentially.
//!
//! Exploration stops at `max_states`, `max_seconds`, `max_bytes` or when the progress
//! callback returns `false`, and then reports `complete = false` with the limit.

use std::time::Instant;

use rayon::prelude::*;

use crate::error::{PetriError, Result};
use crate::net::{Marking, Net};

/// Search order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Strategy {
    /// Breadth first (default): state numbers follow distance from μ0.
    #[default]
    Bfs,
    /// Depth first.
    Dfs,
}

/// Bounds on an exploration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Stop before storing more markings than this.
    pub max_states: usize,
    /// Stop after this many seconds of wall-clock time.
    pub max_seconds: Option<f64>,
    /// Stop when the graph's storage exceeds this many bytes.
    pub max_bytes: Option<usize>,
    /// Search order.
    pub strategy: Strategy,
    /// Worker threads of a breadth-first search: 1 = sequential (default), 0 = one
    /// per available core. The graph, its state numbering included, is the same for
    /// every value; small graphs never start a thread; depth-first search is always
    /// sequential. (On the 2-vCPU machine of docs/performance.md two threads were
    /// slower than one: see there.)
    pub threads: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_states: 10_000_000,
            max_seconds: None,
            max_bytes: None,
            strategy: Strategy::Bfs,
            threads: 1,
        }
    }
}

/// What stopped an incomplete exploration.
#[derive(Debug, Clone, PartialEq)]
pub enum StopReason {
    /// `max_states` markings were stored.
    MaxStates(usize),
    /// `max_seconds` elapsed.
    MaxSeconds(f64),
    /// `max_bytes` of storage were used.
    MaxBytes(usize),
    /// The progress callback asked to stop.
    Interrupted,
    /// More than 2³² − 1 edges or a token count above 2³² − 1.
    Capacity(String),
}

impl std::fmt::Display for StopReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StopReason::MaxStates(n) => write!(f, "max_states = {n}"),
            StopReason::MaxSeconds(s) => write!(f, "max_seconds = {s}"),
            StopReason::MaxBytes(b) => write!(f, "max_bytes = {b}"),
            StopReason::Interrupted => write!(f, "interrupted"),
            StopReason::Capacity(s) => write!(f, "{s}"),
        }
    }
}

/// Progress of a running exploration, passed to the callback about every 65 536 states.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Markings stored so far.
    pub states: usize,
    /// Markings expanded so far.
    pub expanded: usize,
    /// Edges stored so far.
    pub edges: usize,
    /// Seconds since the start.
    pub seconds: f64,
    /// Bytes of graph storage.
    pub bytes: usize,
}

/// Bit layout of a packed marking; a field never straddles two 64-bit words.
#[derive(Debug, Clone, PartialEq)]
struct Layout {
    offset: Vec<u32>,
    width: Vec<u32>,
    row_bytes: usize,
    words: usize,
    /// Mask of the bytes of the last word that belong to the row (the arena is read
    /// a whole word at a time, so the last word also reads the next row's bytes).
    last_mask: u64,
}

fn bits_for(v: u32) -> u32 {
    (32 - v.leading_zeros()).max(1)
}

impl Layout {
    fn new(width: Vec<u32>) -> Layout {
        let mut offset = Vec::with_capacity(width.len());
        let mut o = 0u32;
        for &w in &width {
            if o % 64 + w > 64 {
                o = o.div_ceil(64) * 64;
            }
            offset.push(o);
            o += w;
        }
        let row_bytes = (o as usize).div_ceil(8).max(1);
        let tail = row_bytes % 8;
        Layout {
            offset,
            width,
            row_bytes,
            words: row_bytes.div_ceil(8),
            last_mask: if tail == 0 {
                u64::MAX
            } else {
                (1u64 << (8 * tail)) - 1
            },
        }
    }

    fn max(&self, p: usize) -> u64 {
        (1u64 << self.width[p]) - 1
    }

    /// Word index, shift and mask of the field of place p.
    #[inline]
    fn field(&self, p: usize) -> (usize, u32, u64) {
        let o = self.offset[p];
        ((o / 64) as usize, o % 64, self.max(p))
    }

    #[inline]
    fn get(&self, words: &[u64], p: usize) -> u32 {
        let (i, s, mask) = self.field(p);
        ((words[i] >> s) & mask) as u32
    }

    #[inline]
    fn set(&self, words: &mut [u64], p: usize, value: u32) {
        let (i, s, mask) = self.field(p);
        words[i] = (words[i] & !(mask << s)) | ((u64::from(value) & mask) << s);
    }

    fn encode(&self, m: &[u32], words: &mut [u64]) {
        words.iter_mut().for_each(|w| *w = 0);
        for (p, &v) in m.iter().enumerate() {
            self.set(words, p, v);
        }
    }
}

#[inline]
fn read_word(arena: &[u8], at: usize) -> u64 {
    let mut b = [0u8; 8];
    b.copy_from_slice(&arena[at..at + 8]);
    u64::from_le_bytes(b)
}

/// Packed words of state i. The arena always holds `words * 8 - row_bytes` bytes of
/// padding after the last row, so every row can be read a whole word at a time.
#[inline]
fn load(arena: &[u8], layout: &Layout, i: usize, words: &mut [u64]) {
    let at = i * layout.row_bytes;
    for (k, w) in words.iter_mut().enumerate() {
        *w = read_word(arena, at + 8 * k);
    }
    if let Some(last) = words.last_mut() {
        *last &= layout.last_mask;
    }
}

#[inline]
fn same_row(arena: &[u8], layout: &Layout, i: usize, words: &[u64]) -> bool {
    let at = i * layout.row_bytes;
    let n = words.len();
    for k in 0..n - 1 {
        if read_word(arena, at + 8 * k) != words[k] {
            return false;
        }
    }
    read_word(arena, at + 8 * (n - 1)) & layout.last_mask == words[n - 1]
}

/// Append a row (its packed words) to an arena of `states` rows, keeping the padding.
#[inline]
fn push_row(arena: &mut Vec<u8>, layout: &Layout, states: usize, words: &[u64]) {
    arena.truncate(states * layout.row_bytes);
    for w in words {
        arena.extend_from_slice(&w.to_le_bytes());
    }
}

#[inline]
fn mum(a: u64, b: u64) -> u64 {
    let r = u128::from(a) * u128::from(b);
    (r as u64) ^ ((r >> 64) as u64)
}

/// wyhash-style mixing of the packed row (multiply-fold of 128-bit products).
#[inline]
fn hash(words: &[u64]) -> u64 {
    let mut h: u64 = 0xA076_1D64_78BD_642F;
    for &w in words {
        h = mum(h ^ w, 0xE703_7ED1_A0B4_28DB);
    }
    mum(h, 0x8EBC_6AF0_9C88_C6E3)
}

const EMPTY_SLOT: u64 = u64::MAX;
/// Largest state number + 1 (u32::MAX marks nothing, but stays unused).
const MAX_STATES: usize = u32::MAX as usize - 1;

/// Cache prefetch hint for data a lookup will read soon.
#[inline]
fn prefetch<T>(x: &T) {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
        // SAFETY: a prefetch is only a cache hint: it never faults and reads nothing
        // architecturally; SSE is part of the x86_64 baseline.
        unsafe { _mm_prefetch::<_MM_HINT_T0>((x as *const T).cast::<i8>()) };
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = x;
}

#[inline]
fn tag_of(h: u64) -> u32 {
    (h >> 32) as u32
}

/// The reachability graph of a net (or the explored part of it when `complete` is false).
#[derive(Debug, Clone)]
pub struct ReachabilityGraph {
    layout: Layout,
    arena: Vec<u8>,
    states: usize,
    offsets: Vec<u32>,
    targets: Vec<u32>,
    labels: Vec<u16>,
    /// Places of the net.
    pub places: usize,
    /// Transitions of the net.
    pub transitions: usize,
    /// True when every reachable marking was stored and expanded.
    pub complete: bool,
    /// The limit that stopped an incomplete exploration.
    pub stopped_by: Option<StopReason>,
    /// Wall-clock seconds of the exploration.
    pub seconds: f64,
    /// Largest count seen per place.
    pub max_tokens: Vec<u32>,
    /// Stored but unexpanded markings (empty when complete).
    frontier: Vec<u32>,
}

/// Per-word part of a compiled transition: enabled when `x & need == need` and
/// `x & forbid == 0` (one-bit places); firing gives `x - sub + add`, valid only when
/// `(x - sub) & room == 0` (one-bit output places must be empty before the add).
#[derive(Debug, Clone, Copy)]
struct WordOp {
    word: usize,
    need: u64,
    forbid: u64,
    sub: u64,
    add: u64,
    room: u64,
}

/// Per-field condition of a compiled transition (multi-bit places, weights > 1,
/// capacities, inhibitors beyond the one-bit case).
#[derive(Debug, Clone, Copy)]
enum Cond {
    /// Count ≥ w (input or read arc).
    AtLeast(u64),
    /// Count < w (inhibitor arc).
    Below(u64),
    /// Count − sub + add ≤ limit (output place; limit = min(capacity, field maximum)).
    /// Failing it sends the transition to the slow path (disabled by the capacity,
    /// or the field must widen).
    Room { sub: u64, add: u64, limit: u64 },
}

#[derive(Debug, Clone, Copy)]
struct Check {
    word: usize,
    shift: u32,
    mask: u64,
    cond: Cond,
}

/// The transitions compiled against one layout, in flat (CSR) arrays.
#[derive(Debug, Clone)]
struct Fast {
    op_start: Vec<usize>,
    ops: Vec<WordOp>,
    check_start: Vec<usize>,
    checks: Vec<Check>,
    gain_start: Vec<usize>,
    gains: Vec<usize>,
    /// Per transition: its only word op when it touches one word and needs no
    /// per-field check (the fast path; a failed room test falls back to the rest).
    simple: Vec<Option<WordOp>>,
}

impl Fast {
    fn new(net: &Net, layout: &Layout, change: &[Vec<(usize, i64)>]) -> Fast {
        let mut f = Fast {
            op_start: vec![0],
            ops: Vec::new(),
            check_start: vec![0],
            checks: Vec::new(),
            gain_start: vec![0],
            gains: Vec::new(),
            simple: Vec::new(),
        };
        for (t, tr) in net.transitions.iter().enumerate() {
            let mut ops: Vec<WordOp> = Vec::new();
            let word_op = |ops: &mut Vec<WordOp>, word: usize| -> usize {
                match ops.iter().position(|o| o.word == word) {
                    Some(k) => k,
                    None => {
                        ops.push(WordOp {
                            word,
                            need: 0,
                            forbid: 0,
                            sub: 0,
                            add: 0,
                            room: 0,
                        });
                        ops.len() - 1
                    }
                }
            };
            let mut tests: Vec<Check> = Vec::new();
            let mut rooms: Vec<Check> = Vec::new();
            for (&(p, w), consumes) in tr
                .inputs
                .iter()
                .map(|e| (e, true))
                .chain(tr.reads.iter().map(|e| (e, false)))
            {
                let (word, shift, mask) = layout.field(p);
                let k = word_op(&mut ops, word);
                let w = u64::from(w);
                if mask == 1 && w == 1 {
                    ops[k].need |= 1 << shift;
                } else {
                    tests.push(Check {
                        word,
                        shift,
                        mask,
                        cond: Cond::AtLeast(w),
                    });
                }
                if consumes && w <= mask {
                    ops[k].sub |= w << shift;
                }
            }
            for &(p, w) in &tr.inhibitors {
                let (word, shift, mask) = layout.field(p);
                let w = u64::from(w);
                if mask == 1 && w == 1 {
                    let k = word_op(&mut ops, word);
                    ops[k].forbid |= 1 << shift;
                } else if w <= mask {
                    // (w above the field maximum: always true at this layout.)
                    tests.push(Check {
                        word,
                        shift,
                        mask,
                        cond: Cond::Below(w),
                    });
                }
            }
            for &(p, h) in &tr.outputs {
                let (word, shift, mask) = layout.field(p);
                let k = word_op(&mut ops, word);
                let h = u64::from(h);
                let cap = net.places[p].capacity.map(u64::from);
                if mask == 1 && h == 1 && cap != Some(0) {
                    ops[k].room |= 1 << shift;
                } else {
                    let sub = tr
                        .inputs
                        .iter()
                        .find(|e| e.0 == p)
                        .map_or(0, |e| u64::from(e.1));
                    rooms.push(Check {
                        word,
                        shift,
                        mask,
                        cond: Cond::Room {
                            sub,
                            add: h,
                            limit: cap.map_or(mask, |c| c.min(mask)),
                        },
                    });
                }
                if h <= mask {
                    ops[k].add |= h << shift;
                }
            }
            ops.sort_by_key(|o| o.word);
            f.simple
                .push(if ops.len() == 1 && tests.is_empty() && rooms.is_empty() {
                    Some(ops[0])
                } else {
                    None
                });
            f.ops.extend_from_slice(&ops);
            f.op_start.push(f.ops.len());
            // Tests first: a room check may assume the inputs are there.
            f.checks.extend_from_slice(&tests);
            f.checks.extend_from_slice(&rooms);
            f.check_start.push(f.checks.len());
            f.gains
                .extend(change[t].iter().filter(|e| e.1 > 0).map(|e| e.0));
            f.gain_start.push(f.gains.len());
        }
        f
    }
}

/// Outcome of the slow path of one firing.
enum Slow {
    Disabled,
    Fire,
    Widen(usize, u32),
    Stop(StopReason),
}

/// A stop or a widening met while generating successors.
enum Event {
    Widen(usize, u32),
    Stop(StopReason),
}

/// The net and its compiled transitions (read-only during a batch, shared by threads).
struct Model<'a> {
    net: &'a Net,
    change: Vec<Vec<(usize, i64)>>,
    layout: Layout,
    fast: Fast,
}

impl Model<'_> {
    /// Exact firing of t at the packed row (decoded per place); `out` gets the
    /// successor when the result is `Fire`.
    fn slow(&self, t: usize, row: &[u64], out: &mut [u64]) -> Slow {
        let tr = &self.net.transitions[t];
        let count = |p: usize| u64::from(self.layout.get(row, p));
        if !tr
            .inputs
            .iter()
            .chain(tr.reads.iter())
            .all(|&(p, w)| count(p) >= u64::from(w))
            || !tr.inhibitors.iter().all(|&(p, w)| count(p) < u64::from(w))
        {
            return Slow::Disabled;
        }
        let next = |p: usize, d: i64| (count(p) as i64 + d) as u64;
        for &(p, d) in &self.change[t] {
            if let Some(c) = self.net.places[p].capacity {
                if next(p, d) > u64::from(c) {
                    return Slow::Disabled;
                }
            }
        }
        for &(p, d) in &self.change[t] {
            let v = next(p, d);
            let Ok(v32) = u32::try_from(v) else {
                return Slow::Stop(StopReason::Capacity(format!(
                    "a token count of place {} exceeds {}",
                    self.net.places[p].id,
                    u32::MAX
                )));
            };
            if v > self.layout.max(p) {
                return Slow::Widen(p, v32);
            }
        }
        out.copy_from_slice(row);
        for &(p, d) in &self.change[t] {
            self.layout.set(out, p, next(p, d) as u32);
        }
        Slow::Fire
    }

    /// Append every successor of the packed row to `gen`.
    #[inline(always)]
    fn successors(&self, row: &[u64], gen: &mut Gen) -> Option<Event> {
        let f = &self.fast;
        let nt = f.op_start.len() - 1;
        for t in 0..nt {
            if let Some(o) = f.simple[t] {
                // One word, one-bit places only: mask tests, subtract, add.
                let x = row[o.word];
                if x & o.need != o.need || x & o.forbid != 0 {
                    continue;
                }
                let y = x.wrapping_sub(o.sub);
                if y & o.room == 0 {
                    let base = gen.words.len();
                    gen.words.extend_from_slice(row);
                    gen.words[base + o.word] = y.wrapping_add(o.add);
                    gen.hash.push(hash(&gen.words[base..]));
                    gen.label.push(t as u16);
                    continue;
                }
            }
            let ops = &f.ops[f.op_start[t]..f.op_start[t + 1]];
            if !ops.iter().all(|o| {
                let x = row[o.word];
                x & o.need == o.need && x & o.forbid == 0
            }) {
                continue;
            }
            let mut slow = false;
            let mut enabled = true;
            for c in &f.checks[f.check_start[t]..f.check_start[t + 1]] {
                let v = (row[c.word] >> c.shift) & c.mask;
                match c.cond {
                    Cond::AtLeast(w) => {
                        if v < w {
                            enabled = false;
                            break;
                        }
                    }
                    Cond::Below(w) => {
                        if v >= w {
                            enabled = false;
                            break;
                        }
                    }
                    Cond::Room { sub, add, limit } => {
                        if v.saturating_sub(sub) + add > limit {
                            slow = true;
                        }
                    }
                }
            }
            if !enabled {
                continue;
            }
            let base = gen.words.len();
            gen.words.extend_from_slice(row);
            let new = &mut gen.words[base..];
            for o in ops {
                let x = new[o.word].wrapping_sub(o.sub);
                slow |= x & o.room != 0;
                new[o.word] = x.wrapping_add(o.add);
            }
            if slow {
                match self.slow(t, row, new) {
                    Slow::Fire => {}
                    Slow::Disabled => {
                        gen.words.truncate(base);
                        continue;
                    }
                    Slow::Widen(p, v) => {
                        gen.words.truncate(base);
                        return Some(Event::Widen(p, v));
                    }
                    Slow::Stop(r) => {
                        gen.words.truncate(base);
                        return Some(Event::Stop(r));
                    }
                }
            }
            gen.hash.push(hash(&gen.words[base..]));
            gen.label.push(t as u16);
        }
        None
    }
}

/// Successors of a run of consecutive states (or of one popped state in DFS).
#[derive(Default)]
struct Gen {
    /// The states expanded here: `first..first + ends.len()` (BFS), or `[first]`.
    first: usize,
    /// How many states to expand.
    count: usize,
    words: Vec<u64>,
    hash: Vec<u64>,
    label: Vec<u16>,
    /// Cumulative successor count after each state.
    ends: Vec<u32>,
    event: Option<Event>,
    /// Indices of the successors that hash to each shard, in order.
    by_shard: Vec<Vec<u32>>,
}

impl Gen {
    fn run_fixed<const W: usize>(&mut self, model: &Model<'_>, arena: &[u8]) {
        let mut row = [0u64; W];
        for s in self.first..self.first + self.count {
            load(arena, &model.layout, s, &mut row);
            if let Some(e) = model.successors(&row, self) {
                self.event = Some(e);
                break;
            }
            self.ends.push(self.hash.len() as u32);
        }
    }

    fn clear(&mut self) {
        self.words.clear();
        self.hash.clear();
        self.label.clear();
        self.ends.clear();
        self.event = None;
    }

    fn run(&mut self, model: &Model<'_>, arena: &[u8], row: &mut [u64], shard_bits: u32) {
        self.clear();
        // Rows of 1–3 words get code compiled for that width (copies and hashing
        // unrolled); longer rows the general loop.
        match row.len() {
            1 => self.run_fixed::<1>(model, arena),
            2 => self.run_fixed::<2>(model, arena),
            3 => self.run_fixed::<3>(model, arena),
            _ => {
                for s in self.first..self.first + self.count {
                    load(arena, &model.layout, s, row);
                    if let Some(e) = model.successors(row, self) {
                        self.event = Some(e);
                        break;
                    }
                    self.ends.push(self.hash.len() as u32);
                }
            }
        }
        // (After a stop, only the successors of the states fully generated count.)
        let n = self.ends.last().map_or(0, |&e| e as usize);
        self.words.truncate(n * model.layout.words);
        self.hash.truncate(n);
        self.label.truncate(n);
        self.by_shard.resize_with(1 << shard_bits, Vec::new);
        self.by_shard.iter_mut().for_each(Vec::clear);
        for (k, &h) in self.hash.iter().enumerate() {
            self.by_shard[shard_of(h, shard_bits)].push(k as u32);
        }
    }
}

/// One shard of the open-addressing table (linear probing). A slot holds
/// (32 hash bits << 32) | state, so most probes that miss are rejected without
/// touching the arena, and growing the table needs no rehash of the markings. (A
/// slot holding the whole row instead, 16 bytes for rows up to 12 bytes, was tried:
/// no faster, the arena rows a look-up checks are mostly recent ones, in cache, and
/// the table twice the size.)
///
/// During a batch a new marking is entered as `base + position` (its position among
/// the batch's successors), rewritten to its state number at the start of the next
/// batch.
struct Shard {
    slots: Vec<u64>,
    mask: usize,
    /// Bits of the hash that choose the shard (the top ones).
    shard_bits: u32,
    /// 64 − log2(capacity).
    shift: u32,
    count: usize,
    /// (slot, position) of the markings entered provisionally in the last batch.
    inserted: Vec<(usize, u32)>,
    /// (position, run, index in the run) of this batch's successors that hash to
    /// this shard.
    mine: Vec<(u32, u32, u32)>,
    /// Lookup result per entry of `mine`: a state number < base, or base + the
    /// position of the first successor with that marking in the batch.
    results: Vec<u32>,
}

impl Shard {
    fn new(cap: usize, shard_bits: u32) -> Shard {
        let cap = cap.next_power_of_two().max(1024);
        Shard {
            slots: vec![EMPTY_SLOT; cap],
            mask: cap - 1,
            shard_bits,
            shift: 64 - cap.trailing_zeros(),
            count: 0,
            inserted: Vec::new(),
            mine: Vec::new(),
            results: Vec::new(),
        }
    }

    fn capacity(&self) -> usize {
        self.mask + 1
    }

    /// Home slot of a hash: the bits below the shard bits (the top ones), so the
    /// order of the entries survives a doubling and a tag alone gives its home.
    #[inline]
    fn home(&self, h: u64) -> usize {
        ((h << self.shard_bits) >> self.shift) as usize
    }

    /// Insert a state known to be absent (`h` the hash of its row).
    fn insert(&mut self, h: u64, k: u32) {
        self.insert_tag(tag_of(h), k);
    }

    fn insert_tag(&mut self, tag: u32, k: u32) {
        let mut i = self.home(u64::from(tag) << 32);
        while self.slots[i] != EMPTY_SLOT {
            i = (i + 1) & self.mask;
        }
        self.slots[i] = (u64::from(tag) << 32) | u64::from(k);
        self.count += 1;
    }

    /// Double (or more) the table. The old slots are read in order from an empty
    /// one, so the entries arrive in the order of their new homes and the new table
    /// is written front to back.
    fn grow_to(&mut self, cap: usize) {
        // (The home comes from the 32 tag bits: at most 2^32 slots in all.)
        let cap = cap
            .next_power_of_two()
            .min(1usize << (32 - self.shard_bits));
        self.mask = cap - 1;
        self.shift = 64 - cap.trailing_zeros();
        self.count = 0;
        let old = std::mem::replace(&mut self.slots, vec![EMPTY_SLOT; cap]);
        let from = old.iter().position(|&s| s == EMPTY_SLOT).unwrap_or(0);
        for &s in old[from..].iter().chain(old[..from].iter()) {
            if s != EMPTY_SLOT {
                self.insert_tag((s >> 32) as u32, (s & 0xFFFF_FFFF) as u32);
            }
        }
    }

    fn bytes(&self) -> usize {
        self.slots.len() * 8
    }
}

/// Successor positions: (chunk, index within the chunk) for a global position.
struct Batch<'g> {
    gens: &'g [Gen],
    /// Global position of each chunk's first successor.
    starts: Vec<usize>,
}

impl Batch<'_> {
    #[inline]
    fn locate(&self, pos: usize) -> (usize, usize) {
        let c = self.starts.partition_point(|&s| s <= pos) - 1;
        (c, pos - self.starts[c])
    }

    #[inline]
    fn local_row(&self, nw: usize, c: u32, k: u32) -> &[u64] {
        let k = k as usize;
        &self.gens[c as usize].words[k * nw..(k + 1) * nw]
    }

    #[inline]
    fn row(&self, nw: usize, pos: usize) -> &[u64] {
        let (c, k) = self.locate(pos);
        &self.gens[c].words[k * nw..(k + 1) * nw]
    }
}

/// What phase B reads (shared by the shard threads).
#[derive(Clone, Copy)]
struct Lookup<'a> {
    batch: &'a Batch<'a>,
    /// State numbers of the last batch's successors (to rewrite provisional entries).
    prev_final: &'a [u32],
    /// States stored before this batch.
    base: usize,
    arena: &'a [u8],
    layout: &'a Layout,
}

#[inline]
fn shard_of(h: u64, shard_bits: u32) -> usize {
    if shard_bits == 0 {
        0
    } else {
        (h >> (64 - shard_bits)) as usize
    }
}

/// How far ahead (in look-ups) the slots and the stored rows are prefetched.
const AHEAD_SLOT: usize = 64;
const AHEAD_ROW: usize = 16;

/// Phase B for one shard: rewrite last batch's provisional entries, grow if needed,
/// look up this batch's successors of the shard (slots and rows prefetched ahead).
fn resolve_shard(sh: &mut Shard, j: usize, cx: &Lookup<'_>) {
    let Lookup {
        batch, prev_final, ..
    } = *cx;
    for &(slot, pos) in &sh.inserted {
        let v = u64::from(prev_final[pos as usize]);
        let s = &mut sh.slots[slot];
        *s = (*s & !0xFFFF_FFFF) | v;
    }
    sh.inserted.clear();
    sh.mine.clear();
    sh.results.clear();
    for (c, g) in batch.gens.iter().enumerate() {
        let start = batch.starts[c] as u32;
        sh.mine
            .extend(g.by_shard[j].iter().map(|&k| (start + k, c as u32, k)));
    }
    let need = sh.count + sh.mine.len();
    if need * 4 > sh.capacity() * 3 {
        let mut cap = sh.capacity();
        while need * 4 > cap * 3 {
            cap *= 2;
        }
        sh.grow_to(cap);
    }
    let hashes: Vec<u64> = sh
        .mine
        .iter()
        .map(|&(_, c, k)| batch.gens[c as usize].hash[k as usize])
        .collect();
    look_up(sh, &hashes, cx);
}

/// The look-ups of phase B (rows checked against the arena, or against the batch
/// for markings entered in this batch).
fn look_up(sh: &mut Shard, hashes: &[u64], cx: &Lookup<'_>) {
    let Lookup {
        batch,
        base,
        arena,
        layout,
        ..
    } = *cx;
    let nw = layout.words;
    let n = hashes.len();
    let mask = sh.mask;
    for k in 0..n {
        if k + AHEAD_SLOT < n {
            prefetch(&sh.slots[sh.home(hashes[k + AHEAD_SLOT])]);
        }
        if k + AHEAD_ROW < n {
            let h = hashes[k + AHEAD_ROW];
            let tag = tag_of(h);
            let slot = sh.slots[sh.home(h)];
            if slot != EMPTY_SLOT && (slot >> 32) as u32 == tag {
                let v = (slot & 0xFFFF_FFFF) as usize;
                if v < base {
                    prefetch(&arena[v * layout.row_bytes]);
                }
            }
        }
        let tag = tag_of(hashes[k]);
        let (pos, c, kk) = sh.mine[k];
        let words = batch.local_row(nw, c, kk);
        let mut i = sh.home(hashes[k]);
        let res = loop {
            let slot = sh.slots[i];
            if slot == EMPTY_SLOT {
                let v = (base + pos as usize) as u32;
                sh.slots[i] = (u64::from(tag) << 32) | u64::from(v);
                sh.count += 1;
                sh.inserted.push((i, pos));
                break v;
            }
            if (slot >> 32) as u32 == tag {
                let v = (slot & 0xFFFF_FFFF) as usize;
                let same = if v < base {
                    same_row(arena, layout, v, words)
                } else {
                    batch.row(nw, v - base) == words
                };
                if same {
                    break v as u32;
                }
            }
            i = (i + 1) & mask;
        };
        sh.results.push(res);
    }
}

/// What phase A of a batch ended with.
enum Generated {
    /// A count outgrows its field: widen, then generate the batch again.
    Widen(usize, u32),
    /// The first `used` runs count; generation met this stop, if any.
    Done {
        used: usize,
        stop: Option<StopReason>,
    },
}

/// Phase A: the successors of every run of states (spread over the pool's threads
/// when `par`, which must then be called inside the pool).
fn generate(
    par: bool,
    model: &Model<'_>,
    arena: &[u8],
    shard_bits: u32,
    gens: &mut [Gen],
    rows: &mut [Vec<u64>],
) {
    let nw = model.layout.words;
    let gen_one = |(gen, row): (&mut Gen, &mut Vec<u64>)| {
        row.resize(nw, 0);
        gen.run(model, arena, row, shard_bits);
    };
    if par {
        gens.par_iter_mut()
            .zip(rows.par_iter_mut())
            .for_each(gen_one);
    } else {
        gens.iter_mut().zip(rows.iter_mut()).for_each(gen_one);
    }
}

/// The first event of phase A decides: the runs before it are used, the rest dropped.
fn generated(gens: &mut [Gen]) -> Generated {
    for (c, gen) in gens.iter_mut().enumerate() {
        match gen.event.take() {
            None => {}
            Some(Event::Widen(p, v)) => return Generated::Widen(p, v),
            Some(Event::Stop(r)) => {
                return Generated::Done {
                    used: c + 1,
                    stop: Some(r),
                }
            }
        }
    }
    Generated::Done {
        used: gens.len(),
        stop: None,
    }
}

/// Phase B: look the successors of the runs up (shards spread over the pool's
/// threads when `par`). False when the batch could number more than the table takes.
fn lookup(
    par: bool,
    arena: &[u8],
    layout: &Layout,
    prev_final: &[u32],
    base: usize,
    gens: &[Gen],
    shards: &mut [Shard],
) -> bool {
    let mut starts = Vec::with_capacity(gens.len());
    let mut total = 0usize;
    for x in gens {
        starts.push(total);
        total += x.hash.len();
    }
    // (The slots take their home from 32 hash bits: at most 2^32 slots, ¾ full.)
    if base + total >= MAX_STATES.min(3 << 30) {
        return false;
    }
    let batch = Batch { gens, starts };
    let cx = Lookup {
        batch: &batch,
        prev_final,
        base,
        arena,
        layout,
    };
    if par {
        shards
            .par_iter_mut()
            .enumerate()
            .for_each(|(j, sh)| resolve_shard(sh, j, &cx));
    } else {
        shards
            .iter_mut()
            .enumerate()
            .for_each(|(j, sh)| resolve_shard(sh, j, &cx));
    }
    true
}

/// Split `take` states from `first` into the runs (the last ones may stay empty).
fn assign(gens: &mut [Gen], first: usize, take: usize, parts: usize) {
    let per = take.div_ceil(parts.max(1));
    let mut at = first;
    for gen in gens.iter_mut() {
        let c = per.min(first + take - at);
        gen.first = at;
        gen.count = c;
        at += c;
    }
}

/// Explore the reachability graph of `net` from μ0.
pub fn explore(
    net: &Net,
    limits: &Limits,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<ReachabilityGraph> {
    explore_from(net, &net.initial_marking(), limits, progress)
}

/// States per batch, from the mean out-degree so far.
fn batch_states(parallel: bool, out_degree: f64) -> usize {
    let budget = if parallel {
        BATCH_SUCCESSORS_PARALLEL
    } else {
        BATCH_SUCCESSORS
    };
    ((budget as f64 / out_degree.max(1.0)) as usize).clamp(1, 1 << 16)
}

/// Successors per batch (phase A output) aimed at: enough look-ups in flight to hide
/// memory latency, small enough for the batch to stay in the L2 cache.
const BATCH_SUCCESSORS: usize = 8192;
/// The same with a thread pool (fewer calls into the pool).
const BATCH_SUCCESSORS_PARALLEL: usize = 32768;
/// Runs of states and table shards per thread: more tasks than threads, so a thread
/// that the machine's other load delays does not hold the batch up.
const TASKS_PER_THREAD: usize = 4;
/// Parallel phases only once the queue holds this many states (small graphs stay on
/// the calling thread; no thread pool is built for them).
const PARALLEL_FROM: usize = 4096;

/// Explore from a given marking `m0`.
pub fn explore_from(
    net: &Net,
    m0: &[u32],
    limits: &Limits,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<ReachabilityGraph> {
    net.check_marking(m0)?;
    if net.transitions.len() > usize::from(u16::MAX) {
        return Err(PetriError::Input(format!(
            "the explorer handles up to {} transitions, the net has {}",
            u16::MAX,
            net.transitions.len()
        )));
    }
    let start = Instant::now();
    let np = net.places.len();
    let nt = net.transitions.len();
    let dfs = limits.strategy == Strategy::Dfs;
    let threads = if dfs {
        1
    } else if limits.threads == 0 {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    } else {
        limits.threads
    };
    // Shards: a power of two, at least one per thread.
    let shard_bits = if threads > 1 {
        (threads * TASKS_PER_THREAD)
            .next_power_of_two()
            .trailing_zeros()
            .min(8)
    } else {
        0
    };
    let n_shards = 1usize << shard_bits;
    let width: Vec<u32> = (0..np)
        .map(|p| bits_for(m0[p].max(net.places[p].capacity.unwrap_or(1))))
        .collect();
    let change: Vec<Vec<(usize, i64)>> = net.transitions.iter().map(|t| t.change()).collect();
    let layout = Layout::new(width);
    let fast = Fast::new(net, &layout, &change);
    let mut model = Model {
        net,
        change,
        layout,
        fast,
    };
    let mut g = ReachabilityGraph {
        layout: model.layout.clone(),
        arena: Vec::new(),
        states: 0,
        offsets: vec![0],
        targets: Vec::new(),
        labels: Vec::new(),
        places: np,
        transitions: nt,
        complete: true,
        stopped_by: None,
        seconds: 0.0,
        max_tokens: m0.to_vec(),
        frontier: Vec::new(),
    };
    let mut shards: Vec<Shard> = (0..n_shards)
        .map(|_| Shard::new(1 << 12, shard_bits))
        .collect();
    let shard_of = |h: u64| shard_of(h, shard_bits);
    let mut words = vec![0u64; model.layout.words];
    model.layout.encode(m0, &mut words);
    push_row(&mut g.arena, &model.layout, 0, &words);
    g.states = 1;
    let h0 = hash(&words);
    shards[shard_of(h0)].insert(h0, 0);

    let mut stack: Vec<u32> = vec![0];
    let mut sources: Vec<u32> = Vec::new();
    let mut expanded_flag: Vec<bool> = if dfs { vec![false] } else { Vec::new() };
    let mut expanded = 0usize;
    let mut next_check = 0usize;
    let mut next_report = 1usize << 16;
    let runs = if threads > 1 {
        threads * TASKS_PER_THREAD
    } else {
        1
    };
    let mut gens: Vec<Gen> = (0..runs).map(|_| Gen::default()).collect();
    let mut rows: Vec<Vec<u64>> = vec![Vec::new(); runs];
    // The next batch, generated while this one is looked up (with a pool).
    let mut gens_next: Vec<Gen> = (0..runs).map(|_| Gen::default()).collect();
    let mut rows_next: Vec<Vec<u64>> = vec![Vec::new(); runs];
    let mut ready = false;
    let mut final_no: Vec<u32> = Vec::new();
    let mut prev_final: Vec<u32> = Vec::new();
    let mut pool: Option<rayon::ThreadPool> = None;
    let mut pool_failed = threads == 1;
    let mut out_degree = 8.0f64;
    'outer: loop {
        // The states of this batch.
        if dfs {
            let s = loop {
                match stack.pop() {
                    Some(s) if expanded_flag[s as usize] => continue,
                    other => break other,
                }
            };
            let Some(s) = s else { break };
            gens[0].first = s as usize;
            gens[0].count = 1;
        } else {
            let queued = g.states - expanded;
            if queued == 0 {
                break;
            }
            if pool.is_none() && !pool_failed && queued >= PARALLEL_FROM {
                match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
                    Ok(p) => pool = Some(p),
                    Err(_) => pool_failed = true,
                }
            }
            if !ready {
                let take = queued.min(batch_states(pool.is_some(), out_degree));
                let parts = if pool.is_some() { runs } else { 1 };
                assign(&mut gens, expanded, take, parts);
            }
        }
        if expanded >= next_check {
            next_check = expanded + 4096;
            let secs = start.elapsed().as_secs_f64();
            if let Some(ms) = limits.max_seconds {
                if secs > ms {
                    g.stop(StopReason::MaxSeconds(ms));
                    break;
                }
            }
            let bytes_now = g.bytes() + shards.iter().map(Shard::bytes).sum::<usize>();
            if let Some(mb) = limits.max_bytes {
                if bytes_now > mb {
                    g.stop(StopReason::MaxBytes(mb));
                    break;
                }
            }
            if g.states >= next_report {
                next_report = g.states + (1 << 16);
                let pr = Progress {
                    states: g.states,
                    expanded,
                    edges: g.targets.len(),
                    seconds: secs,
                    bytes: bytes_now,
                };
                if !progress(&pr) {
                    g.stop(StopReason::Interrupted);
                    break;
                }
            }
        }
        // Phase A: generate the successors (unless done during the last batch).
        let (used, stop_after) = loop {
            if !ready {
                let par = pool.is_some();
                let (arena, m) = (&g.arena, &model);
                let mut run = || generate(par, m, arena, shard_bits, &mut gens, &mut rows);
                match pool.as_ref() {
                    Some(p) => p.install(run),
                    None => run(),
                }
            }
            ready = false;
            match generated(&mut gens) {
                Generated::Widen(p, v) => model.widen(&mut g, &mut shards, shard_bits, p, v),
                Generated::Done { used, stop } => break (used, stop),
            }
        };
        let base = g.states;
        let gens_used = &gens[..used];
        let total: usize = gens_used.iter().map(|x| x.hash.len()).sum();
        // Phase B: look them up. With a pool, the next batch's phase A runs beside it
        // (it only reads the stored rows, as phase B does): generation is arithmetic,
        // look-ups wait on memory, so the two share the cores well.
        let next = if pool.is_some() && stop_after.is_none() && used == gens.len() {
            let start = expanded + gens.iter().map(|x| x.count).sum::<usize>();
            let take = (g.states - start).min(batch_states(true, out_degree));
            (take > 0).then_some((start, take))
        } else {
            None
        };
        let fits = {
            let (arena, layout, prev) = (&g.arena, &model.layout, &prev_final);
            let par = pool.is_some();
            match (pool.as_ref(), next) {
                (Some(p), Some((start, take))) => {
                    assign(&mut gens_next, start, take, runs);
                    let m = &model;
                    let (gn, rn, sh) = (&mut gens_next, &mut rows_next, &mut shards);
                    p.install(|| {
                        rayon::join(
                            || generate(true, m, arena, shard_bits, gn, rn),
                            || lookup(true, arena, layout, prev, base, gens_used, sh),
                        )
                        .1
                    })
                }
                (Some(p), None) => {
                    p.install(|| lookup(par, arena, layout, prev, base, gens_used, &mut shards))
                }
                (None, _) => lookup(false, arena, layout, prev, base, gens_used, &mut shards),
            }
        };
        if !fits {
            g.stop(StopReason::Capacity("2^32 - 1 markings".into()));
            break;
        }
        // Phase C: number the new markings and write the edges, in order.
        final_no.clear();
        final_no.resize(total, 0);
        g.targets.reserve(total);
        g.labels.reserve(total);
        let mut cursor = vec![0usize; n_shards];
        let nw = model.layout.words;
        let mut pos = 0usize;
        for gen in gens_used {
            let mut a = 0usize;
            for (k_state, &end) in gen.ends.iter().enumerate() {
                let s = gen.first + k_state;
                let edge_mark = g.targets.len();
                let end = end as usize;
                if edge_mark + (end - a) > u32::MAX as usize {
                    g.stop(StopReason::Capacity("2^32 - 1 edges".into()));
                    break 'outer;
                }
                for k in a..end {
                    let h = gen.hash[k];
                    let j = shard_of(h);
                    let res = shards[j].results[cursor[j]] as usize;
                    cursor[j] += 1;
                    let target = if res < base {
                        res as u32
                    } else if res - base == pos {
                        if g.states >= limits.max_states {
                            g.stop(StopReason::MaxStates(limits.max_states));
                            g.targets.truncate(edge_mark);
                            break 'outer;
                        }
                        let row = &gen.words[k * nw..(k + 1) * nw];
                        push_row(&mut g.arena, &model.layout, g.states, row);
                        let new = g.states as u32;
                        g.states += 1;
                        let t = usize::from(gen.label[k]);
                        let f = &model.fast;
                        for &p in &f.gains[f.gain_start[t]..f.gain_start[t + 1]] {
                            let v = model.layout.get(row, p);
                            if v > g.max_tokens[p] {
                                g.max_tokens[p] = v;
                            }
                        }
                        if dfs {
                            expanded_flag.push(false);
                            stack.push(new);
                        }
                        new
                    } else {
                        final_no[res - base]
                    };
                    final_no[pos] = target;
                    pos += 1;
                    g.targets.push(target);
                }
                g.labels.extend_from_slice(&gen.label[a..end]);
                if dfs {
                    sources.resize(g.targets.len(), s as u32);
                }
                a = end;
                expanded += 1;
                if dfs {
                    expanded_flag[s] = true;
                } else {
                    g.offsets.push(g.targets.len() as u32);
                }
            }
        }
        std::mem::swap(&mut final_no, &mut prev_final);
        if next.is_some() {
            std::mem::swap(&mut gens, &mut gens_next);
            std::mem::swap(&mut rows, &mut rows_next);
            ready = true;
        }
        if expanded > 0 {
            out_degree = g.targets.len() as f64 / expanded as f64;
        }
        if let Some(r) = stop_after {
            g.stop(r);
            break;
        }
    }
    if dfs {
        g.sort_dfs_edges(&sources, &expanded_flag);
    } else {
        let last = g.targets.len() as u32;
        g.frontier = (g.offsets.len() - 1..g.states).map(|i| i as u32).collect();
        g.offsets.resize(g.states + 1, last);
    }
    g.layout = model.layout;
    g.seconds = start.elapsed().as_secs_f64();
    g.arena.shrink_to_fit();
    g.targets.shrink_to_fit();
    g.labels.shrink_to_fit();
    Ok(g)
}

impl Model<'_> {
    /// Give place p more bits, re-pack every stored marking, recompile the
    /// transitions and rebuild the table.
    fn widen(
        &mut self,
        g: &mut ReachabilityGraph,
        shards: &mut [Shard],
        shard_bits: u32,
        p: usize,
        value: u32,
    ) {
        let mut width = self.layout.width.clone();
        width[p] = (width[p] * 2).max(bits_for(value)).min(32);
        let new = Layout::new(width);
        let mut arena = Vec::with_capacity(g.states * new.row_bytes + 8);
        let mut w = vec![0u64; self.layout.words];
        let mut nw = vec![0u64; new.words];
        let mut m = vec![0u32; g.places];
        for k in 0..g.states {
            load(&g.arena, &self.layout, k, &mut w);
            for (q, v) in m.iter_mut().enumerate() {
                *v = self.layout.get(&w, q);
            }
            new.encode(&m, &mut nw);
            push_row(&mut arena, &new, k, &nw);
        }
        self.layout = new;
        self.fast = Fast::new(self.net, &self.layout, &self.change);
        g.arena = arena;
        for sh in shards.iter_mut() {
            *sh = Shard::new(sh.capacity(), shard_bits);
        }
        for k in 0..g.states {
            load(&g.arena, &self.layout, k, &mut nw);
            let h = hash(&nw);
            shards[shard_of(h, shard_bits)].insert(h, k as u32);
        }
    }
}

impl ReachabilityGraph {
    fn stop(&mut self, why: StopReason) {
        self.complete = false;
        self.stopped_by = Some(why);
    }

    fn sort_dfs_edges(&mut self, sources: &[u32], expanded: &[bool]) {
        let n = self.states;
        // Number of expanded states in CSR = all states up to the last expanded one;
        // unexpanded states simply get no edges and are reported via `expanded`.
        let mut count = vec![0u32; n + 1];
        for &s in sources {
            count[s as usize + 1] += 1;
        }
        for i in 0..n {
            count[i + 1] += count[i];
        }
        let mut pos = count.clone();
        let mut targets = vec![0u32; self.targets.len()];
        let mut labels = vec![0u16; self.labels.len()];
        for (e, &s) in sources.iter().enumerate() {
            let k = pos[s as usize] as usize;
            targets[k] = self.targets[e];
            labels[k] = self.labels[e];
            pos[s as usize] += 1;
        }
        self.targets = targets;
        self.labels = labels;
        self.offsets = count;
        self.frontier = (0..n)
            .filter(|&i| !expanded.get(i).copied().unwrap_or(false))
            .map(|i| i as u32)
            .collect();
    }
}

impl ReachabilityGraph {
    /// Number of stored markings (state 0 is the start marking).
    pub fn num_states(&self) -> usize {
        self.states
    }

    /// Number of stored edges.
    pub fn num_edges(&self) -> usize {
        self.targets.len()
    }

    /// Marking of state `i`.
    pub fn marking(&self, i: usize) -> Marking {
        let mut w = vec![0u64; self.layout.words];
        load(&self.arena, &self.layout, i, &mut w);
        (0..self.places).map(|p| self.layout.get(&w, p)).collect()
    }

    /// Write the marking of state `i` into `out` (no allocation).
    pub fn marking_into(&self, i: usize, words: &mut Vec<u64>, out: &mut [u32]) {
        words.resize(self.layout.words, 0);
        load(&self.arena, &self.layout, i, words);
        for (p, v) in out.iter_mut().enumerate() {
            *v = self.layout.get(words, p);
        }
    }

    /// Outgoing edges of state `i` as (transition index, target state).
    pub fn successors(&self, i: usize) -> impl Iterator<Item = (usize, usize)> + '_ {
        let a = self.offsets[i] as usize;
        let b = self.offsets[i + 1] as usize;
        (a..b).map(move |e| (usize::from(self.labels[e]), self.targets[e] as usize))
    }

    /// Target of the k-th edge of state `i` (k < out-degree).
    pub fn edge_target(&self, i: usize, k: usize) -> usize {
        self.targets[self.offsets[i] as usize + k] as usize
    }

    /// Out-degree of state `i`.
    pub fn out_degree(&self, i: usize) -> usize {
        (self.offsets[i + 1] - self.offsets[i]) as usize
    }

    /// Stored but not expanded markings (empty when complete).
    pub fn frontier(&self) -> &[u32] {
        &self.frontier
    }

    /// Which states were expanded (their successors are all stored).
    pub fn expanded_mask(&self) -> Vec<bool> {
        let mut m = vec![true; self.states];
        for &f in &self.frontier {
            m[f as usize] = false;
        }
        m
    }

    /// Bytes packed per marking.
    pub fn row_bytes(&self) -> usize {
        self.layout.row_bytes
    }

    /// Bytes of the kept graph: markings, edges and row offsets (the hash table used
    /// during the search is freed at the end and not counted).
    pub fn bytes(&self) -> usize {
        self.arena.len() + self.targets.len() * 4 + self.labels.len() * 2 + self.offsets.len() * 4
    }

    /// State number of a marking, if it was stored (linear scan).
    pub fn find(&self, m: &[u32]) -> Option<usize> {
        if m.len() != self.places {
            return None;
        }
        let mut w = vec![0u64; self.layout.words];
        let mut buf = vec![0u32; self.places];
        (0..self.states).find(|&i| {
            self.marking_into(i, &mut w, &mut buf);
            buf == m
        })
    }

    /// Graphviz DOT text: states labelled with their marking, edges with transition ids.
    pub fn to_dot(&self, net: &Net) -> String {
        let mut s = String::new();
        s.push_str(&format!(
            "digraph \"{}\" {{\n  rankdir=TB;\n  node [shape=box, fontname=\"monospace\"];\n",
            escape(&net.name)
        ));
        let expanded = self.expanded_mask();
        for i in 0..self.states {
            let m = self.marking(i);
            let label = m
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(",");
            let style = if i == 0 {
                ", style=bold"
            } else if self.out_degree(i) == 0 && expanded[i] {
                ", color=red"
            } else {
                ""
            };
            s.push_str(&format!("  s{i} [label=\"μ{i}\\n({label})\"{style}];\n"));
        }
        for i in 0..self.states {
            for (t, j) in self.successors(i) {
                s.push_str(&format!(
                    "  s{i} -> s{j} [label=\"{}\"];\n",
                    escape(&net.transitions[t].id)
                ));
            }
        }
        s.push_str("}\n");
        s
    }

    /// JSON: places, transitions, markings and edges `[source, transition id, target]`.
    pub fn to_json(&self, net: &Net) -> serde_json::Value {
        let markings: Vec<Marking> = (0..self.states).map(|i| self.marking(i)).collect();
        let mut edges = Vec::with_capacity(self.num_edges());
        for i in 0..self.states {
            for (t, j) in self.successors(i) {
                edges.push(serde_json::json!([i, net.transitions[t].id, j]));
            }
        }
        serde_json::json!({
            "places": net.places.iter().map(|p| p.id.clone()).collect::<Vec<_>>(),
            "transitions": net.transitions.iter().map(|t| t.id.clone()).collect::<Vec<_>>(),
            "complete": self.complete,
            "markings": markings,
            "edges": edges,
        })
    }
}

fn escape(s: &str) -> String {
    s.replace('\\', "\\\\").replace('"', "\\\"")
}
