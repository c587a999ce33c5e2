//! Polynomials in power form: evaluation with derivatives, derivative coefficients
//! and every real root on a closed interval.
//!
//! Root finding is by recursive monotone bracketing: the real roots of p' split
//! `[a, b]` into pieces on which p is monotone, so each piece holds at most one
//! root of p and bisection on a sign change finds it. Recursing down to degree 1
//! makes the method exact up to rounding for any degree and never misses a
//! simple root or an extremum (a touching root of p is a root of p', found one
//! level down). Used for the exact extrema of textbook §15.4 (the extrema are at
//! the roots of the derivative polynomials).
//!
//! Coefficients are stored lowest power first: `c[k]` multiplies `x^k`.

/// Value of the polynomial `c` at `x` (Horner).
pub fn eval(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ck| acc * x + ck)
}

/// Value of the `r`-th derivative of `c` at `x`.
pub fn eval_derivative(c: &[f64], r: usize, x: f64) -> f64 {
    let mut acc = 0.0;
    for k in (r..c.len()).rev() {
        acc = acc * x + c[k] * falling(k, r);
    }
    acc
}

/// `k (k-1) … (k-r+1)`, the factor of `x^(k-r)` in the r-th derivative of `x^k`.
pub fn falling(k: usize, r: usize) -> f64 {
    (0..r).fold(1.0, |acc, i| acc * (k - i) as f64)
}

/// Coefficients of the derivative.
pub fn derivative(c: &[f64]) -> Vec<f64> {
    (1..c.len()).map(|k| c[k] * k as f64).collect()
}

/// Degree after dropping exact zero leading coefficients (`None` for the zero polynomial).
fn degree(c: &[f64]) -> Option<usize> {
    c.iter().rposition(|&v| v != 0.0)
}

/// Every real root of `c` in `[a, b]`, ascending.
pub fn roots_in(c: &[f64], a: f64, b: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut scratch = Vec::new();
    roots_rec(c, a, b, &mut out, &mut scratch);
    out
}

fn roots_rec(c: &[f64], a: f64, b: f64, out: &mut Vec<f64>, crit_all: &mut Vec<f64>) {
    let Some(d) = degree(c) else { return };
    let c = &c[..=d];
    match d {
        0 => {}
        1 => {
            let x = -c[0] / c[1];
            if x >= a && x <= b {
                out.push(x);
            }
        }
        _ => {
            let dc = derivative(c);
            let mut crit = Vec::new();
            roots_rec(&dc, a, b, &mut crit, crit_all);
            let mut pts = Vec::with_capacity(crit.len() + 2);
            pts.push(a);
            pts.extend(crit.iter().copied().filter(|&x| x > a && x < b));
            pts.push(b);
            let mut prev = f64::NAN;
            for w in pts.windows(2) {
                let (x0, x1) = (w[0], w[1]);
                let (f0, f1) = (eval(c, x0), eval(c, x1));
                if f0 == 0.0 {
                    if x0 != prev {
                        out.push(x0);
                        prev = x0;
                    }
                } else if f0 * f1 < 0.0 {
                    let x = bisect(c, x0, x1, f0);
                    out.push(x);
                    prev = x;
                }
            }
            if eval(c, b) == 0.0 && b != prev {
                out.push(b);
            }
            crit_all.extend(crit);
        }
    }
}

/// Bisection on a bracket with a sign change (f0 = p(x0)); converges to adjacent floats.
fn bisect(c: &[f64], mut x0: f64, mut x1: f64, f0: f64) -> f64 {
    let s0 = f0.signum();
    for _ in 0..200 {
        let m = 0.5 * (x0 + x1);
        if m <= x0 || m >= x1 {
            break;
        }
        let fm = eval(c, m);
        if fm == 0.0 {
            return m;
        }
        if fm.signum() == s0 {
            x0 = m;
        } else {
            x1 = m;
        }
    }
    0.5 * (x0 + x1)
}

/// Maximum and minimum of `c` on `[a, b]` as `((t_max, max), (t_min, min))`.
///
/// Candidates: both ends, every real root of c' and every real root of c'' (the
/// latter guards against a double root of c' lost to rounding); so the result is
/// never below the value at any sampled point, up to rounding of the evaluation.
pub fn extrema(c: &[f64], a: f64, b: f64) -> ((f64, f64), (f64, f64)) {
    let dc = derivative(c);
    let mut cand = vec![a, b];
    let mut crit2 = Vec::new();
    let mut r1 = Vec::new();
    roots_rec(&dc, a, b, &mut r1, &mut crit2);
    cand.extend(r1);
    cand.extend(crit2.into_iter().filter(|&x| x >= a && x <= b));
    let mut best_max = (a, eval(c, a));
    let mut best_min = best_max;
    for &x in &cand {
        let v = eval(c, x);
        if v > best_max.1 {
            best_max = (x, v);
        }
        if v < best_min.1 {
            best_min = (x, v);
        }
    }
    (best_max, best_min)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_of_product_of_linear_factors() {
        // (x-0.1)(x-0.2)(x-0.5)(x-0.9)(x+2)
        let roots = [0.1, 0.2, 0.5, 0.9, -2.0];
        let mut c = vec![1.0];
        for r in roots {
            let mut n = vec![0.0; c.len() + 1];
            for (k, &ck) in c.iter().enumerate() {
                n[k + 1] += ck;
                n[k] -= r * ck;
            }
            c = n;
        }
        let found = roots_in(&c, 0.0, 1.0);
        assert_eq!(found.len(), 4);
        for (f, e) in found.iter().zip([0.1, 0.2, 0.5, 0.9]) {
            assert!((f - e).abs() < 1e-12, "{f} vs {e}");
        }
    }

    #[test]
    fn double_root_is_found_as_extremum() {
        // (x-0.3)^2 (x-0.8): min of x on [0,1] at the double root's neighbourhood
        let c = [-0.072, 0.57, -1.4, 1.0];
        let ((_, mx), (_, mn)) = extrema(&c, 0.0, 1.0);
        let dense_max = (0..=10000)
            .map(|i| eval(&c, i as f64 / 10000.0))
            .fold(f64::MIN, f64::max);
        let dense_min = (0..=10000)
            .map(|i| eval(&c, i as f64 / 10000.0))
            .fold(f64::MAX, f64::min);
        assert!(mx >= dense_max - 1e-15 && mn <= dense_min + 1e-15);
    }
}
