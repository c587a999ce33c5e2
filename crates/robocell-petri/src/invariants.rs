//! P- and T-invariants (semiflows) with exact integer arithmetic.
//!
//! With C the textbook's T×P incidence matrix (C = H − F):
//! - a P-invariant (P-semiflow) is y ∈ ℕ^P, y ≠ 0, with C·y = 0: the weighted token
//!   sum y·μ is the same in every reachable marking;
//! - a T-invariant (T-semiflow) is x ∈ ℕ^T, x ≠ 0, with Cᵀ·x = 0: firing every t
//!   x(t) times returns to the same marking.
//!
//! Minimal-support generators: the Farkas algorithm in the form of Martínez and
//! Silva (1982) — start from [A | I], eliminate one constraint column at a time by
//! positive combinations of rows with opposite signs, divide every new row by the
//! gcd of its entries and drop rows whose support contains another row's support.
//! Every non-negative invariant is a non-negative rational combination of the
//! generators. Their number can be exponential in the size of the net (a ring of n
//! two-way choices has 2ⁿ minimal T-semiflows), so they are computed only on request,
//! within a row limit and a [`Deadline`], ending in [`Semiflows::Incomplete`] when
//! either is reached.
//!
//! The basis of the whole solution space {y : yᵀ·A = 0} (signs allowed) is always
//! cheap: Gauss–Jordan elimination over the integers, fraction-free (Bareiss-style
//! cross-multiplication, each row divided by the gcd of its entries after every
//! update so numbers stay small), one basis vector per free column, scaled to coprime
//! integers. Pivots are chosen with the smallest magnitude, so on the ±1 matrices of
//! most nets the updates are plain sparse row subtractions. O(rank·m·n) operations at
//! worst; `i128` with overflow checks (an overflow is an error naming the phase);
//! nothing is floating point.

use crate::deadline::Deadline;
use crate::error::{PetriError, Result};
use crate::net::Net;

fn gcd(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.abs(), b.abs());
    while b != 0 {
        let t = a % b;
        a = b;
        b = t;
    }
    a
}

fn normalize(row: &mut [i128]) {
    let g = row.iter().fold(0i128, |g, &x| gcd(g, x));
    if g > 1 {
        row.iter_mut().for_each(|x| *x /= g);
    }
}

/// How an enumeration of minimal semiflows ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Semiflows {
    /// Every minimal-support semiflow, sorted.
    Complete(Vec<Vec<i64>>),
    /// Stopped by the row limit or the deadline: why, in words (none are returned; the
    /// rows of an unfinished Farkas table are not semiflows yet).
    Incomplete(String),
}

/// Bounds of the Farkas algorithm: the intermediate table's rows and the time.
#[derive(Debug, Clone, Copy)]
pub struct SemiflowLimits {
    /// Most rows the intermediate table may hold.
    pub max_rows: usize,
    /// Time budget.
    pub deadline: Deadline,
}

impl Default for SemiflowLimits {
    fn default() -> Self {
        SemiflowLimits {
            max_rows: 200_000,
            deadline: Deadline::none(),
        }
    }
}

type FarkasRow = (Vec<i128>, Vec<i128>);

/// Positive combination of rows p (entry > 0 in column j) and q (entry < 0) that
/// cancels column j, divided by the gcd of its entries.
fn combine(p: &FarkasRow, q: &FarkasRow, j: usize) -> Result<FarkasRow> {
    let (cp, cq) = (p.0[j], -q.0[j]);
    let ovf = || PetriError::Overflow("the Farkas algorithm (minimal semiflows)");
    let mix = |a: &[i128], b: &[i128]| -> Result<Vec<i128>> {
        a.iter()
            .zip(b)
            .map(|(&x, &y)| {
                cq.checked_mul(x)
                    .and_then(|u| cp.checked_mul(y).and_then(|v| u.checked_add(v)))
                    .ok_or_else(ovf)
            })
            .collect()
    };
    let (mut c, mut e) = (mix(&p.0, &q.0)?, mix(&p.1, &q.1)?);
    let g = c.iter().chain(e.iter()).fold(0i128, |g, &x| gcd(g, x));
    if g > 1 {
        c.iter_mut().chain(e.iter_mut()).for_each(|x| *x /= g);
    }
    Ok((c, e))
}

/// Minimal-support non-negative integer solutions y of yᵀ·A = 0, where A has one row
/// per unknown and one column per constraint, within `limits` (Martínez–Silva 1982).
pub fn semiflows_within(a: &[Vec<i64>], limits: &SemiflowLimits) -> Result<Semiflows> {
    let n = a.len();
    let m = a.first().map_or(0, |r| r.len());
    // Row = (constraint part, identity part).
    let mut rows: Vec<FarkasRow> = (0..n)
        .map(|i| {
            let mut e = vec![0i128; n];
            e[i] = 1;
            (a[i].iter().map(|&x| i128::from(x)).collect(), e)
        })
        .collect();
    let mut work = 0usize;
    for j in 0..m {
        let stop = |why: String| {
            Ok(Semiflows::Incomplete(format!(
                "{why} after eliminating {j} of {m} constraint columns"
            )))
        };
        let (pos, rest): (Vec<_>, Vec<_>) = rows.into_iter().partition(|r| r.0[j] > 0);
        let (neg, zero): (Vec<_>, Vec<_>) = rest.into_iter().partition(|r| r.0[j] < 0);
        let unchanged = zero.len();
        let mut next = zero;
        for p in &pos {
            for q in &neg {
                work += 1;
                if limits.deadline.tick(work) {
                    return stop(limits.deadline.reason());
                }
                next.push(combine(p, q, j)?);
                if next.len() > limits.max_rows {
                    return stop(format!(
                        "more than {} intermediate rows (the row limit)",
                        limits.max_rows
                    ));
                }
            }
        }
        rows = match minimal(next, unchanged, &limits.deadline) {
            Some(r) => r,
            None => return stop(limits.deadline.reason()),
        };
    }
    let mut out: Vec<Vec<i64>> = Vec::with_capacity(rows.len());
    for (_, e) in rows {
        let mut e = e;
        normalize(&mut e);
        let v: Option<Vec<i64>> = e.iter().map(|&x| i64::try_from(x).ok()).collect();
        out.push(v.ok_or(PetriError::Overflow("an invariant's coefficients"))?);
    }
    out.sort();
    out.dedup();
    Ok(Semiflows::Complete(out))
}

/// Minimal-support semiflows with at most `max_rows` intermediate rows and no time
/// limit; reaching the limit is an error.
pub fn semiflows(a: &[Vec<i64>], max_rows: usize) -> Result<Vec<Vec<i64>>> {
    let limits = SemiflowLimits {
        max_rows,
        deadline: Deadline::none(),
    };
    match semiflows_within(a, &limits)? {
        Semiflows::Complete(v) => Ok(v),
        Semiflows::Incomplete(why) => Err(PetriError::Input(format!(
            "the minimal semiflows were not all found: {why}; the net has too many \
             for the Farkas algorithm (the invariant basis is always computed)"
        ))),
    }
}

/// Keep only rows whose identity-part support is minimal (no other row's support is a
/// proper subset; of equal supports keep one). The first `unchanged` rows are minimal
/// among themselves already (the rows of the previous table with a zero in this
/// column), so they are compared with the new rows only: O((old + new)·new) subset
/// tests instead of O((old + new)²). `None` when the deadline passed.
fn minimal(rows: Vec<FarkasRow>, unchanged: usize, deadline: &Deadline) -> Option<Vec<FarkasRow>> {
    let supports: Vec<Vec<usize>> = rows
        .iter()
        .map(|r| (0..r.1.len()).filter(|&k| r.1[k] != 0).collect())
        .collect();
    let subset = |a: &Vec<usize>, b: &Vec<usize>| a.iter().all(|x| b.binary_search(x).is_ok());
    let mut keep = vec![true; rows.len()];
    for i in 0..rows.len() {
        // Each i scans many rows: read the clock often.
        if i & 63 == 0 && deadline.expired() {
            return None;
        }
        let from = if i < unchanged { unchanged } else { 0 };
        for k in from..rows.len() {
            if i == k || !keep[k] {
                continue;
            }
            if subset(&supports[k], &supports[i])
                && (supports[k].len() < supports[i].len() || k < i)
            {
                keep[i] = false;
                break;
            }
        }
    }
    Some(
        rows.into_iter()
            .zip(keep)
            .filter_map(|(r, k)| k.then_some(r))
            .collect(),
    )
}

/// Row i ← (p/g)·row i − (f/g)·row r, which zeroes column c (p = mat[r][c], f =
/// mat[i][c], g = gcd(p, f)); a sparse subtraction when p/g = ±1.
fn eliminate(mat: &mut [Vec<i128>], i: usize, r: usize, c: usize, nz: &[usize]) -> Result<()> {
    let ovf = || PetriError::Overflow("the invariant basis (integer elimination)");
    let (p, f) = (mat[r][c], mat[i][c]);
    let g = gcd(p, f);
    let (sp, sf) = (p / g, f / g);
    let (pivot, row) = if i < r {
        let (a, b) = mat.split_at_mut(r);
        (&b[0], &mut a[i])
    } else {
        let (a, b) = mat.split_at_mut(i);
        (&a[r], &mut b[0])
    };
    if sp != 1 {
        for x in row.iter_mut() {
            *x = x.checked_mul(sp).ok_or_else(ovf)?;
        }
    }
    for &k in nz {
        let v = row[k]
            .checked_sub(pivot[k].checked_mul(sf).ok_or_else(ovf)?)
            .ok_or_else(ovf)?;
        row[k] = v;
    }
    if sp != 1 {
        normalize(row);
    }
    Ok(())
}

/// Reduced row echelon form of `mat` (m × n) by fraction-free elimination; returns the
/// pivot column of each row, or `None` when the deadline passed.
fn echelon(mat: &mut [Vec<i128>], n: usize, deadline: &Deadline) -> Result<Option<Vec<usize>>> {
    let m = mat.len();
    let mut pivots: Vec<usize> = Vec::new();
    let mut r = 0;
    for c in 0..n {
        if r == m {
            break;
        }
        if deadline.expired() {
            return Ok(None);
        }
        // The smallest non-zero entry keeps the numbers small (±1 in most nets).
        let Some(pr) = (r..m)
            .filter(|&i| mat[i][c] != 0)
            .min_by_key(|&i| mat[i][c].unsigned_abs())
        else {
            continue;
        };
        mat.swap(r, pr);
        if mat[r][c] < 0 {
            mat[r].iter_mut().for_each(|x| *x = -*x);
        }
        let nz: Vec<usize> = (0..n).filter(|&k| mat[r][k] != 0).collect();
        for i in 0..m {
            if i != r && mat[i][c] != 0 {
                eliminate(mat, i, r, c, &nz)?;
            }
        }
        pivots.push(c);
        r += 1;
    }
    Ok(Some(pivots))
}

/// The basis vector of free column `f`: y_f = L, y_pivot(i) = −mat[i][f]·L / mat[i][pivot]
/// with L the lcm of the pivots involved, scaled to coprime entries, first non-zero > 0.
fn free_vector(mat: &[Vec<i128>], pivots: &[usize], f: usize, n: usize) -> Result<Vec<i64>> {
    let ovf = || PetriError::Overflow("the invariant basis (integer elimination)");
    let mut l: i128 = 1;
    for (i, &pc) in pivots.iter().enumerate() {
        if mat[i][f] != 0 {
            let p = mat[i][pc].abs();
            l = (l / gcd(l, p)).checked_mul(p).ok_or_else(ovf)?;
        }
    }
    let mut y = vec![0i128; n];
    y[f] = l;
    for (i, &pc) in pivots.iter().enumerate() {
        if mat[i][f] != 0 {
            y[pc] = -(mat[i][f].checked_mul(l / mat[i][pc]).ok_or_else(ovf)?);
        }
    }
    normalize(&mut y);
    if y.iter().find(|&&x| x != 0).is_some_and(|&x| x < 0) {
        y.iter_mut().for_each(|x| *x = -*x);
    }
    y.iter()
        .map(|&x| i64::try_from(x).ok())
        .collect::<Option<Vec<i64>>>()
        .ok_or_else(ovf)
}

/// Integer basis of {y : yᵀ·A = 0} (any signs), each vector with coprime entries;
/// `None` when the deadline passed first.
pub fn rational_basis_within(a: &[Vec<i64>], deadline: &Deadline) -> Result<Option<Vec<Vec<i64>>>> {
    let n = a.len();
    let m = a.first().map_or(0, |r| r.len());
    // Solve Aᵀ y = 0: matrix m × n.
    let mut mat: Vec<Vec<i128>> = (0..m)
        .map(|j| (0..n).map(|i| i128::from(a[i][j])).collect())
        .collect();
    let Some(pivots) = echelon(&mut mat, n, deadline)? else {
        return Ok(None);
    };
    let mut is_pivot = vec![false; n];
    pivots.iter().for_each(|&c| is_pivot[c] = true);
    let mut basis = Vec::with_capacity(n - pivots.len());
    for f in (0..n).filter(|&f| !is_pivot[f]) {
        if deadline.tick(f) {
            return Ok(None);
        }
        basis.push(free_vector(&mat, &pivots, f, n)?);
    }
    Ok(Some(basis))
}

/// Integer basis of {y : yᵀ·A = 0} (any signs), each vector with coprime entries.
pub fn rational_basis(a: &[Vec<i64>]) -> Result<Vec<Vec<i64>>> {
    Ok(rational_basis_within(a, &Deadline::none())?.unwrap_or_default())
}

/// Incidence matrix with places as rows (P×T): the transpose of [`Net::incidence_matrix`].
pub fn place_transition_incidence(net: &Net) -> Vec<Vec<i64>> {
    let c = net.incidence_matrix();
    (0..net.places.len())
        .map(|p| c.iter().map(|row| row[p]).collect())
        .collect()
}

/// Minimal-support P-semiflows of the net (one entry per place).
pub fn p_invariants(net: &Net) -> Result<Vec<Vec<i64>>> {
    net.check_dense("P-semiflows")?;
    semiflows(&place_transition_incidence(net), 200_000)
}

/// Minimal-support T-semiflows of the net (one entry per transition).
pub fn t_invariants(net: &Net) -> Result<Vec<Vec<i64>>> {
    net.check_dense("T-semiflows")?;
    semiflows(&net.incidence_matrix(), 200_000)
}

/// Rational basis of all P-invariants (signs allowed).
pub fn p_invariant_basis(net: &Net) -> Result<Vec<Vec<i64>>> {
    net.check_dense("the P-invariant basis")?;
    rational_basis(&place_transition_incidence(net))
}

/// Rational basis of all T-invariants (signs allowed).
pub fn t_invariant_basis(net: &Net) -> Result<Vec<Vec<i64>>> {
    net.check_dense("the T-invariant basis")?;
    rational_basis(&net.incidence_matrix())
}

/// The weighted token sum y·μ.
pub fn weighted_sum(y: &[i64], m: &[u32]) -> i128 {
    y.iter()
        .zip(m.iter())
        .map(|(&a, &b)| i128::from(a) * i128::from(b))
        .sum()
}

/// Places covered by some P-semiflow get the structural bound min over covering y of
/// ⌊y·μ0 / y(p)⌋; `None` where no semiflow covers the place.
pub fn structural_bounds(net: &Net, semiflows: &[Vec<i64>]) -> Vec<Option<u64>> {
    let m0 = net.initial_marking();
    (0..net.places.len())
        .map(|p| {
            semiflows
                .iter()
                .filter(|y| y[p] > 0 && y.iter().all(|&v| v >= 0))
                .map(|y| (weighted_sum(y, &m0) / i128::from(y[p])) as u64)
                .min()
        })
        .collect()
}
