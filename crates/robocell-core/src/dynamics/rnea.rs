//! Recursive Newton–Euler inverse dynamics, τ = M(q) q̈ + C(q, q̇) q̇ + g(q) + τ_f(q̇) + Jᵀw
//! (Luh, Walker & Paul 1980; the numerical form of the textbook's Lagrange equations,
//! lecture 9). Everything is expressed in the joint frames `J_i` (module `model`).
//!
//! Forward pass, i = 1…n, with `R = J_{i−1}_R_J_i`, `p` the origin of `J_i` in `J_{i−1}`
//! and z the joint axis:
//! `ω_i = Rᵀω_{i−1} + z q̇_i`, `ω̇_i = Rᵀω̇_{i−1} + (Rᵀω_{i−1}) × z q̇_i + z q̈_i` (revolute),
//! `a_i = Rᵀ(a_{i−1} + ω̇_{i−1} × p + ω_{i−1} × (ω_{i−1} × p)) [+ 2 ω_i × z ḋ_i + z d̈_i]`
//! (prismatic), starting from `a_0 = −gravity`. The body force about the origin of
//! `J_i` with first moment h and origin inertia Ī:
//! `F = m a + ω̇ × h + ω × (ω × h)`, `N = Ī ω̇ + ω × Ī ω + h × a`.
//! Backward pass: `f_i = F_i + R_{i+1} f_{i+1}`,
//! `n_i = N_i + R_{i+1} n_{i+1} + p_{i+1} × R_{i+1} f_{i+1}`, `τ_i = zᵀ n_i` or `zᵀ f_i`,
//! plus `G²J_m q̈_i` (motor), `b q̇_i + τ_c sign q̇_i` (friction).

use nalgebra::{Matrix3, Vector3};

use super::model::{check, dispatch, DynModel, Terms, Wrench};
use crate::error::CoreError;
use crate::model::JointKind;

/// Inverse dynamics with the model's terms: τ (length n) for q, q̇, q̈.
pub fn rnea(
    model: &DynModel,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    wrench: Option<&Wrench>,
    tau: &mut [f64],
) -> Result<(), CoreError> {
    let n = model.n();
    check(q, n, "q")?;
    check(qd, n, "qd")?;
    check(qdd, n, "qdd")?;
    check_out(tau, n, "tau")?;
    rnea_unchecked(model, &model.terms, q, Some(qd), Some(qdd), wrench, tau);
    Ok(())
}

/// Gravity load g(q) (no velocity, acceleration, friction or payload beyond the model's).
pub fn gravload(model: &DynModel, q: &[f64], tau: &mut [f64]) -> Result<(), CoreError> {
    let n = model.n();
    check(q, n, "q")?;
    check_out(tau, n, "tau")?;
    rnea_unchecked(model, &model.gravity_only(), q, None, None, None, tau);
    Ok(())
}

/// Coriolis and centrifugal vector C(q, q̇) q̇ (no gravity or friction).
pub fn coriolis_vector(
    model: &DynModel,
    q: &[f64],
    qd: &[f64],
    tau: &mut [f64],
) -> Result<(), CoreError> {
    let n = model.n();
    check(q, n, "q")?;
    check(qd, n, "qd")?;
    check_out(tau, n, "tau")?;
    rnea_unchecked(model, &DynModel::rigid_only(), q, Some(qd), None, None, tau);
    Ok(())
}

pub(crate) fn check_out(out: &[f64], len: usize, what: &str) -> Result<(), CoreError> {
    if out.len() != len {
        return Err(CoreError::input(format!(
            "{what} buffer has {} values, expected {len}",
            out.len()
        )));
    }
    Ok(())
}

/// The kernel: lengths are not checked (q, qd, qdd, tau have n values). `None` for q̇ or
/// q̈ means zeros. Allocates nothing.
#[inline]
pub fn rnea_unchecked(
    model: &DynModel,
    terms: &Terms,
    q: &[f64],
    qd: Option<&[f64]>,
    qdd: Option<&[f64]>,
    wrench: Option<&Wrench>,
    tau: &mut [f64],
) {
    dispatch!(model.n(), kernel(model, terms, q, qd, qdd, wrench, tau))
}

#[inline(always)]
fn kernel<const N: usize>(
    model: &DynModel,
    terms: &Terms,
    q: &[f64],
    qd: Option<&[f64]>,
    qdd: Option<&[f64]>,
    wrench: Option<&Wrench>,
    tau: &mut [f64],
) {
    let n = model.n();
    let mut rot = [Matrix3::<f64>::zeros(); N];
    let mut pos = [Vector3::<f64>::zeros(); N];
    let mut force = [Vector3::<f64>::zeros(); N];
    let mut moment = [Vector3::<f64>::zeros(); N];

    let mut w = Vector3::zeros();
    let mut wd = Vector3::zeros();
    let mut a = -terms.gravity;
    for (i, link) in model.links.iter().enumerate() {
        let (r, p) = link.step(q[i]);
        let v = qd.map_or(0.0, |x| x[i]);
        let acc = qdd.map_or(0.0, |x| x[i]);
        let rt = r.transpose();
        let a_new = rt * (a + wd.cross(&p) + w.cross(&w.cross(&p)));
        let mut w_new = rt * w;
        let mut wd_new = rt * wd;
        let mut a_new = a_new;
        match link.kind {
            JointKind::Revolute => {
                // (Rᵀω_{i−1}) × z q̇ = q̇ (w_y, −w_x, 0)
                wd_new += Vector3::new(w_new.y * v, -w_new.x * v, acc);
                w_new.z += v;
            }
            JointKind::Prismatic => {
                a_new += Vector3::new(2.0 * w_new.y * v, -2.0 * w_new.x * v, acc);
            }
        }
        w = w_new;
        wd = wd_new;
        a = a_new;
        let h = &link.h;
        let ib = &link.inertia_origin;
        force[i] = a * link.mass + wd.cross(h) + w.cross(&w.cross(h));
        moment[i] = ib * wd + w.cross(&(ib * w)) + h.cross(&a);
        rot[i] = r;
        pos[i] = p;
    }

    if let Some(wr) = wrench {
        let f = model.tool.r * wr.force;
        let m = model.tool.r * wr.moment + model.tool.p.cross(&f);
        force[n - 1] += f;
        moment[n - 1] += m;
    }

    for i in (0..n).rev() {
        let link = &model.links[i];
        let f = force[i];
        let m = moment[i];
        let mut t = match link.kind {
            JointKind::Revolute => m.z,
            JointKind::Prismatic => f.z,
        };
        if terms.armature {
            t += link.armature * qdd.map_or(0.0, |x| x[i]);
        }
        if terms.friction {
            let v = qd.map_or(0.0, |x| x[i]);
            let s = if terms.coulomb_velocity > 0.0 {
                (v / terms.coulomb_velocity).clamp(-1.0, 1.0)
            } else {
                sign(v)
            };
            t += link.viscous * v + link.coulomb * s;
        }
        tau[i] = t;
        if i > 0 {
            let rf = rot[i] * f;
            force[i - 1] += rf;
            moment[i - 1] += rot[i] * m + pos[i].cross(&rf);
        }
    }
}

/// sign with sign(0) = 0 (Coulomb friction is zero at rest).
#[inline]
pub(crate) fn sign(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        0.0
    }
}
