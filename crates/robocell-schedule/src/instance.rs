//! The robotic flow-shop cell being scheduled (Sethi, Sriskandarajah, Sorger, Blazewicz &
//! Kubiak 1992; Dawande, Geismar, Sethi & Sriskandarajah 2007, ch. 2).
//!
//! Stations: 0 = input store I, 1 … m = machines M_1 … M_m in process order, m + 1 =
//! output store O, m + 2 … m + 1 + K = storage positions (buffers for one part of any
//! stage). One robot with one or two grippers. All times are seconds.
//!
//! | symbol (literature) | here |
//! |---|---|
//! | p_i, processing time of M_i | `processing(i)` |
//! | δ(i, j), empty robot move i → j | `empty(i, j)` |
//! | d_i, loaded move i → i + 1 | `loaded(i, i + 1)` |
//! | ε pick / place | `pick(i)`, `place(i)` |
//! | θ, gripper switch time (dual gripper) | `swap()` |

use crate::error::{Result, ScheduleError};

/// Loaded robot travel as given.
#[derive(Debug, Clone)]
pub enum LoadedTravel {
    /// (m + 1,) moves i → i + 1 (A_i's move); other loaded moves take `travel_empty`.
    Adjacent(Vec<f64>),
    /// (n, n) loaded travel between any pair (two grippers, storage).
    Matrix(Vec<Vec<f64>>),
}

impl Default for LoadedTravel {
    fn default() -> Self {
        LoadedTravel::Adjacent(Vec::new())
    }
}

/// The arguments of a cell, as given (see [`Instance::new`]).
#[derive(Debug, Clone, Default)]
pub struct InstanceInput {
    /// (m,) processing time of each machine, s.
    pub processing: Vec<f64>,
    /// (n, n) empty robot travel from station i to j, s (n = m + 2 + storage).
    pub travel_empty: Vec<Vec<f64>>,
    /// Loaded travel, s: the (m + 1,) moves i → i + 1 or an (n, n) matrix.
    pub travel_loaded: LoadedTravel,
    /// (n,) time to pick a part at each station, s.
    pub pick: Vec<f64>,
    /// (n,) time to place a part at each station, s.
    pub place: Vec<f64>,
    /// (m,) true where the machine is no-wait (the part leaves at once on completion);
    /// empty = free pickup everywhere.
    pub no_wait: Vec<bool>,
    /// Number of grippers, 1 or 2.
    pub grippers: usize,
    /// Number of storage positions K ≥ 0.
    pub storage: usize,
    /// Gripper switch time θ, s (two grippers, consecutive operations at one station).
    pub swap: f64,
}

/// A validated, immutable cell.
#[derive(Debug, Clone, PartialEq)]
pub struct Instance {
    m: usize,
    n: usize,
    processing: Vec<f64>,
    empty: Vec<f64>,
    loaded: Vec<f64>,
    pick: Vec<f64>,
    place: Vec<f64>,
    no_wait: Vec<bool>,
    grippers: usize,
    storage: usize,
    swap: f64,
}

fn check_time(argument: &str, index: &str, v: f64) -> Result<()> {
    if !v.is_finite() {
        return Err(ScheduleError::input(
            argument,
            format!("{index} = {v} is not a finite time (s)"),
        ));
    }
    if v < 0.0 {
        return Err(ScheduleError::input(
            argument,
            format!("{index} = {v} is negative; times are ≥ 0 s"),
        ));
    }
    Ok(())
}

fn check_vector(argument: &str, v: &[f64], len: usize, what: &str) -> Result<()> {
    if v.len() != len {
        return Err(ScheduleError::input(
            argument,
            format!("has {} values; expected {len} ({what})", v.len()),
        ));
    }
    for (i, &x) in v.iter().enumerate() {
        check_time(argument, &format!("[{i}]"), x)?;
    }
    Ok(())
}

fn check_matrix(argument: &str, rows: &[Vec<f64>], n: usize, what: &str) -> Result<Vec<f64>> {
    let bad_row = rows.iter().position(|r| r.len() != n);
    if rows.len() != n || bad_row.is_some() {
        let cols = bad_row.map_or(n, |r| rows[r].len());
        return Err(ScheduleError::input(
            argument,
            format!(
                "has shape ({}, {cols}); expected ({n}, {n}) ({what})",
                rows.len()
            ),
        ));
    }
    let mut flat = Vec::with_capacity(n * n);
    for (i, row) in rows.iter().enumerate() {
        for (j, &x) in row.iter().enumerate() {
            check_time(argument, &format!("[{i}][{j}]"), x)?;
            flat.push(x);
        }
    }
    Ok(flat)
}

impl Instance {
    /// Validate the arguments and build the cell. Every error names the argument and
    /// the entry (`travel_empty[2][0] = -1 is negative …`).
    pub fn new(input: InstanceInput) -> Result<Instance> {
        let m = input.processing.len();
        if m == 0 {
            return Err(ScheduleError::input(
                "processing",
                "is empty: a cell needs at least one machine (m ≥ 1)",
            ));
        }
        for (i, &p) in input.processing.iter().enumerate() {
            check_time("processing", &format!("[{i}]"), p)?;
        }
        if !(1..=2).contains(&input.grippers) {
            return Err(ScheduleError::input(
                "grippers",
                format!("= {}; expected 1 or 2", input.grippers),
            ));
        }
        check_time("swap", "swap", input.swap)?;
        let n = m + 2 + input.storage;
        let stations = format!("m + 2 + storage = {n} stations");
        let empty = check_matrix("travel_empty", &input.travel_empty, n, &stations)?;
        let loaded = Self::loaded_matrix(&input.travel_loaded, &empty, m, n, &stations)?;
        check_vector("pick", &input.pick, n, &stations)?;
        check_vector("place", &input.place, n, &stations)?;
        let no_wait = match input.no_wait.len() {
            0 => vec![false; m],
            l if l == m => input.no_wait.clone(),
            l => {
                return Err(ScheduleError::input(
                    "no_wait",
                    format!("has {l} values; expected {m} (one per machine)"),
                ))
            }
        };
        Ok(Instance {
            m,
            n,
            processing: input.processing,
            empty,
            loaded,
            pick: input.pick,
            place: input.place,
            no_wait,
            grippers: input.grippers,
            storage: input.storage,
            swap: input.swap,
        })
    }

    /// The (n, n) loaded-travel matrix: given whole, or from the (m + 1,) vector of
    /// i → i + 1 moves with `travel_empty` for every other loaded move.
    fn loaded_matrix(
        given: &LoadedTravel,
        empty: &[f64],
        m: usize,
        n: usize,
        stations: &str,
    ) -> Result<Vec<f64>> {
        let rows = match given {
            LoadedTravel::Matrix(rows) => rows,
            LoadedTravel::Adjacent(v) => {
                check_vector(
                    "travel_loaded",
                    v,
                    m + 1,
                    "m + 1 moves i → i + 1, or an (n, n) matrix",
                )?;
                let mut flat = empty.to_vec();
                for (i, &x) in v.iter().enumerate() {
                    flat[i * n + i + 1] = x;
                }
                return Ok(flat);
            }
        };
        check_matrix("travel_loaded", rows, n, stations)
    }

    /// Number of machines m.
    pub fn m(&self) -> usize {
        self.m
    }
    /// Number of stations n = m + 2 + K.
    pub fn n(&self) -> usize {
        self.n
    }
    /// Number of storage positions K.
    pub fn storage(&self) -> usize {
        self.storage
    }
    /// Number of grippers (1 or 2).
    pub fn grippers(&self) -> usize {
        self.grippers
    }
    /// Gripper switch time θ, s.
    pub fn swap(&self) -> f64 {
        self.swap
    }
    /// Output station m + 1.
    pub fn output(&self) -> usize {
        self.m + 1
    }
    /// Whether station `s` is a storage position.
    pub fn is_storage(&self, s: usize) -> bool {
        s >= self.m + 2 && s < self.n
    }
    /// Whether station `s` is a machine.
    pub fn is_machine(&self, s: usize) -> bool {
        (1..=self.m).contains(&s)
    }
    /// Processing time p_i of machine `i` (1 … m), s.
    pub fn processing(&self, i: usize) -> f64 {
        self.processing[i - 1]
    }
    /// Whether machine `i` (1 … m) is no-wait.
    pub fn no_wait(&self, i: usize) -> bool {
        self.no_wait[i - 1]
    }
    /// Whether any machine is no-wait.
    pub fn any_no_wait(&self) -> bool {
        self.no_wait.iter().any(|&b| b)
    }
    /// Empty travel i → j, s.
    pub fn empty(&self, i: usize, j: usize) -> f64 {
        self.empty[i * self.n + j]
    }
    /// Loaded travel i → j, s.
    pub fn loaded(&self, i: usize, j: usize) -> f64 {
        self.loaded[i * self.n + j]
    }
    /// Pick time at station `s`, s.
    pub fn pick(&self, s: usize) -> f64 {
        self.pick[s]
    }
    /// Place time at station `s`, s.
    pub fn place(&self, s: usize) -> f64 {
        self.place[s]
    }
    /// Duration of activity A_i with one gripper: pick at i, carry to i + 1, place.
    pub fn activity(&self, i: usize) -> f64 {
        self.pick[i] + self.loaded(i, i + 1) + self.place[i + 1]
    }
    /// The largest time in the instance (a scale for tolerances), s.
    pub fn time_scale(&self) -> f64 {
        let all = self
            .processing
            .iter()
            .chain(&self.empty)
            .chain(&self.loaded)
            .chain(&self.pick)
            .chain(&self.place);
        all.fold(self.swap, |a, &b| a.max(b)).max(1e-9)
    }
}

/// The cell of the additive model of Sethi et al. (1992): stations on a line, travel
/// |i − j|·δ (storage positions beside M_1, δ/4 to the side of it), pick = place = ε.
pub fn additive(processing: &[f64], delta: f64, epsilon: f64, storage: usize) -> Result<Instance> {
    let m = processing.len();
    let n = m + 2 + storage;
    let pos = |s: usize| if s < m + 2 { s as f64 } else { 1.0 };
    let lateral = |s: usize| if s < m + 2 { 0.0 } else { 0.25 * delta };
    let travel = |i: usize, j: usize| {
        if i == j {
            0.0
        } else {
            (pos(i) - pos(j)).abs() * delta + lateral(i) + lateral(j)
        }
    };
    let matrix: Vec<Vec<f64>> = (0..n)
        .map(|i| (0..n).map(|j| travel(i, j)).collect())
        .collect();
    Instance::new(InstanceInput {
        processing: processing.to_vec(),
        travel_empty: matrix.clone(),
        travel_loaded: LoadedTravel::Matrix(matrix),
        pick: vec![epsilon; n],
        place: vec![epsilon; n],
        grippers: 1,
        storage,
        ..InstanceInput::default()
    })
}

impl Instance {
    /// The same cell with another gripper count and switch time.
    pub fn with_grippers(&self, grippers: usize, swap: f64) -> Result<Instance> {
        if !(1..=2).contains(&grippers) {
            return Err(ScheduleError::input(
                "grippers",
                format!("= {grippers}; expected 1 or 2"),
            ));
        }
        check_time("swap", "swap", swap)?;
        Ok(Instance {
            grippers,
            swap,
            ..self.clone()
        })
    }

    /// The same cell with per-machine no-wait flags.
    pub fn with_no_wait(&self, no_wait: Vec<bool>) -> Result<Instance> {
        if no_wait.len() != self.m {
            return Err(ScheduleError::input(
                "no_wait",
                format!("has {} values; expected {}", no_wait.len(), self.m),
            ));
        }
        Ok(Instance {
            no_wait,
            ..self.clone()
        })
    }
}
