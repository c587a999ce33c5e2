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
//! generators. Arithmetic is `i128` with overflow checks; nothing is floating point.
//! The rational basis of the full solution space (signs allowed) comes from an exact
//! fraction-free row reduction, each vector scaled to coprime integers.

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

/// Minimal-support non-negative integer solutions y of yᵀ·A = 0, where A has one row
/// per unknown and one column per constraint. `max_rows` bounds the intermediate
/// table (the number of generators can be exponential).
pub fn semiflows(a: &[Vec<i64>], max_rows: usize) -> Result<Vec<Vec<i64>>> {
    let n = a.len();
    let m = a.first().map_or(0, |r| r.len());
    // Row = (constraint part, identity part).
    let mut rows: Vec<(Vec<i128>, Vec<i128>)> = (0..n)
        .map(|i| {
            let mut e = vec![0i128; n];
            e[i] = 1;
            (a[i].iter().map(|&x| i128::from(x)).collect(), e)
        })
        .collect();
    for j in 0..m {
        let (pos, rest): (Vec<_>, Vec<_>) = rows.into_iter().partition(|r| r.0[j] > 0);
        let (neg, zero): (Vec<_>, Vec<_>) = rest.into_iter().partition(|r| r.0[j] < 0);
        let mut next = zero;
        for p in &pos {
            for q in &neg {
                let cp = p.0[j];
                let cq = -q.0[j];
                let mut c = Vec::with_capacity(m);
                for k in 0..m {
                    let v = cq
                        .checked_mul(p.0[k])
                        .and_then(|x| cp.checked_mul(q.0[k]).and_then(|y| x.checked_add(y)))
                        .ok_or(PetriError::Overflow("the Farkas algorithm"))?;
                    c.push(v);
                }
                let mut e = Vec::with_capacity(n);
                for k in 0..n {
                    let v = cq
                        .checked_mul(p.1[k])
                        .and_then(|x| cp.checked_mul(q.1[k]).and_then(|y| x.checked_add(y)))
                        .ok_or(PetriError::Overflow("the Farkas algorithm"))?;
                    e.push(v);
                }
                let mut all: Vec<i128> = c.iter().chain(e.iter()).copied().collect();
                normalize(&mut all);
                let (c2, e2) = all.split_at(m);
                next.push((c2.to_vec(), e2.to_vec()));
                if next.len() > max_rows {
                    return Err(PetriError::Input(format!(
                        "invariant computation needs more than {max_rows} intermediate rows; \
                         the net has too many minimal semiflows for the Farkas algorithm"
                    )));
                }
            }
        }
        rows = minimal(next);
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
    Ok(out)
}

/// Keep only rows whose identity-part support is minimal (no other row's support is a
/// proper subset; of equal supports keep one).
fn minimal(rows: Vec<(Vec<i128>, Vec<i128>)>) -> Vec<(Vec<i128>, Vec<i128>)> {
    let supports: Vec<Vec<usize>> = rows
        .iter()
        .map(|r| (0..r.1.len()).filter(|&k| r.1[k] != 0).collect())
        .collect();
    let subset = |a: &Vec<usize>, b: &Vec<usize>| a.iter().all(|x| b.binary_search(x).is_ok());
    let mut keep = vec![true; rows.len()];
    for i in 0..rows.len() {
        for k in 0..rows.len() {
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
    rows.into_iter()
        .zip(keep)
        .filter_map(|(r, k)| k.then_some(r))
        .collect()
}

/// Integer basis of {y : yᵀ·A = 0} (any signs), each vector with coprime entries.
pub fn rational_basis(a: &[Vec<i64>]) -> Result<Vec<Vec<i64>>> {
    let n = a.len();
    let m = a.first().map_or(0, |r| r.len());
    // Solve Aᵀ y = 0: matrix m × n.
    let mut mat: Vec<Vec<i128>> = (0..m)
        .map(|j| (0..n).map(|i| i128::from(a[i][j])).collect())
        .collect();
    let ovf = || PetriError::Overflow("the invariant basis");
    let mut pivots: Vec<usize> = Vec::new();
    let mut r = 0;
    for c in 0..n {
        let Some(pr) = (r..m).find(|&i| mat[i][c] != 0) else {
            continue;
        };
        mat.swap(r, pr);
        for i in 0..m {
            if i != r && mat[i][c] != 0 {
                let f = mat[i][c];
                let p = mat[r][c];
                for k in 0..n {
                    let v = mat[i][k]
                        .checked_mul(p)
                        .and_then(|x| mat[r][k].checked_mul(f).and_then(|y| x.checked_sub(y)))
                        .ok_or_else(ovf)?;
                    mat[i][k] = v;
                }
                normalize(&mut mat[i]);
            }
        }
        normalize(&mut mat[r]);
        pivots.push(c);
        r += 1;
        if r == m {
            break;
        }
    }
    let mut basis = Vec::new();
    for f in 0..n {
        if pivots.contains(&f) {
            continue;
        }
        // y_f = L, y_pivot(i) = −mat[i][f]·L / mat[i][pivot]; L = lcm of pivots.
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
        let v: Option<Vec<i64>> = y.iter().map(|&x| i64::try_from(x).ok()).collect();
        basis.push(v.ok_or_else(ovf)?);
    }
    Ok(basis)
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
