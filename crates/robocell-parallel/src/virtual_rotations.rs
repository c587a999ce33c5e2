//! The method of virtual rotations (textbook lecture 10).
//!
//! The platform orientation is given by three angles between axes:
//! `x0^zC` (Z_C to X_0), `y0^zC` (Z_C to Y_0) and `x0^yC` (Y_C to X_0). Their
//! cosines are the above-diagonal entries m03[0,2], m03[1,2], m03[0,1] of the
//! rotation matrix. The orientation is produced by three virtual rotations of OC
//! about its own x, y, z axes by φx, φy, φz in that order,
//! `m03 = Rx(φx)·Ry(φy)·Rz(φz)`, whose above-diagonal entries are `sin φy`,
//! `−cos φy·sin φx` and `−cos φy·sin φz`; hence
//!
//! ```text
//! φy = asin(cos x0^zC)
//! φx = asin(−cos y0^zC / cos φy)
//! φz = asin(−cos x0^yC / cos φy)
//! ```
//!
//! Each joint centre B_i (given in OC) is placed in O0 by the product of five
//! homogeneous matrices `W_0i = W00·W01(φx)·W12(φy)·W23(φz)·W3i(B_i)` — W00 the
//! translation to O_C, W01/W12/W23 the virtual rotations, W3i the translation to
//! B_i — and the leg length is `q_i = |A_i − B_i^0|` (eq. 10.1).
//!
//! **Branch.** asin returns angles in [−π/2, π/2], so the triple describes only
//! orientations with cos φx ≥ 0 and cos φz ≥ 0 (m03[2,2] ≥ 0 and m03[0,0] ≥ 0:
//! the platform is tilted less than 90° and yawed less than 90°). The triple has
//! no solution when `cos²x0^zC + cos²y0^zC > 1` or `cos²x0^zC + cos²x0^yC > 1`
//! (no unit vector has those direction cosines), and does not determine φx, φz
//! when Z_C is parallel to X_0 (`cos φy = 0`). These cases are reported as
//! errors, never answered with a wrong pose.
//!
//! [`joint_positions_textbook`] is the literal matrix product; the fast path
//! ([`rotation_fast`]) uses the identical algebra without the trigonometric
//! round trip (`sin(asin s) = s`, `cos(asin s) = √(1 − s²)`); tests check both agree.

use nalgebra::{Matrix3, Matrix4, Vector3};

use crate::error::{ParallelError, Result};
use crate::orientation::{rot_x, rot_y, rot_z};

/// How far an asin argument may exceed 1 through rounding before it is an error.
pub const ASIN_TOLERANCE: f64 = 1e-12;
/// Below this cos φy the triple is at gimbal lock (Z_C parallel to X_0).
pub const GIMBAL_TOLERANCE: f64 = 1e-9;

/// Why an angle triple cannot be turned into virtual rotations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TripleFault {
    /// An angle is NaN or infinite.
    NonFinite,
    /// An angle (index 0..3) lies outside [0, π] (angles between axes).
    OutOfRange(usize),
    /// `cos φy = 0`: Z_C parallel to X_0, φx and φz are not determined.
    GimbalLock,
    /// `|−cos y0^zC / cos φy| > 1`: no axis Z_C has these angles to X_0 and Y_0.
    NoSolutionX,
    /// `|−cos x0^yC / cos φy| > 1`: the axes Y_C and Z_C cannot both have these angles.
    NoSolutionZ,
}

impl TripleFault {
    /// Small integer code used by the batched solvers (0 is "no fault").
    pub fn code(self) -> u8 {
        match self {
            TripleFault::NonFinite => 1,
            TripleFault::OutOfRange(_) => 2,
            TripleFault::GimbalLock => 3,
            TripleFault::NoSolutionX => 4,
            TripleFault::NoSolutionZ => 5,
        }
    }

    /// Human-readable explanation for a triple `t` (rad).
    pub fn explain(self, t: [f64; 3]) -> String {
        let names = ["x0^zC", "y0^zC", "x0^yC"];
        let deg = |a: f64| a.to_degrees();
        match self {
            TripleFault::NonFinite => format!("angle triple {t:?} has a non-finite angle"),
            TripleFault::OutOfRange(i) => format!(
                "{} = {:.6}° is outside [0°, 180°]; it is an angle between two axes",
                names[i],
                deg(t[i])
            ),
            TripleFault::GimbalLock => format!(
                "x0^zC = {:.6}°: Z_C is parallel to X_0 (cos φy = 0), so φx and φz are not \
                 determined by the triple; give the orientation another way",
                deg(t[0])
            ),
            TripleFault::NoSolutionX => format!(
                "no orientation has x0^zC = {:.6}° and y0^zC = {:.6}°: \
                 cos²x0^zC + cos²y0^zC = {:.6} > 1 (asin argument of φx out of [−1, 1])",
                deg(t[0]),
                deg(t[1]),
                t[0].cos().powi(2) + t[1].cos().powi(2)
            ),
            TripleFault::NoSolutionZ => format!(
                "no orientation has x0^zC = {:.6}° and x0^yC = {:.6}°: \
                 cos²x0^zC + cos²x0^yC = {:.6} > 1 (asin argument of φz out of [−1, 1])",
                deg(t[0]),
                deg(t[2]),
                t[0].cos().powi(2) + t[2].cos().powi(2)
            ),
        }
    }
}

/// The sines of the virtual angles `[sin φx, sin φy, sin φz]` and `cos φy`,
/// after all checks (the shared core of the literal and the fast path).
#[inline]
fn sines(t: [f64; 3]) -> std::result::Result<([f64; 3], f64), TripleFault> {
    if !(t[0].is_finite() && t[1].is_finite() && t[2].is_finite()) {
        return Err(TripleFault::NonFinite);
    }
    let hi = std::f64::consts::PI + ASIN_TOLERANCE;
    for (i, a) in t.iter().enumerate() {
        if *a < -ASIN_TOLERANCE || *a > hi {
            return Err(TripleFault::OutOfRange(i));
        }
    }
    let sy = t[0].cos();
    let cy = (1.0 - sy * sy).max(0.0).sqrt();
    if cy < GIMBAL_TOLERANCE {
        return Err(TripleFault::GimbalLock);
    }
    let sx = -t[1].cos() / cy;
    let sz = -t[2].cos() / cy;
    if sx.abs() > 1.0 + ASIN_TOLERANCE {
        return Err(TripleFault::NoSolutionX);
    }
    if sz.abs() > 1.0 + ASIN_TOLERANCE {
        return Err(TripleFault::NoSolutionZ);
    }
    Ok(([sx.clamp(-1.0, 1.0), sy, sz.clamp(-1.0, 1.0)], cy))
}

/// Virtual angles `[φx, φy, φz]` (rad) from the triple `[x0^zC, y0^zC, x0^yC]`
/// by the textbook's asin formulas.
pub fn virtual_angles(t: [f64; 3]) -> Result<[f64; 3]> {
    virtual_angles_checked(t).map_err(|f| ParallelError::Orientation(f.explain(t)))
}

/// As [`virtual_angles`], returning the fault kind.
pub fn virtual_angles_checked(t: [f64; 3]) -> std::result::Result<[f64; 3], TripleFault> {
    let ([sx, sy, sz], _) = sines(t)?;
    Ok([sx.asin(), sy.asin(), sz.asin()])
}

/// `m03 = Rx(φx)·Ry(φy)·Rz(φz)`.
pub fn m03(phi: [f64; 3]) -> Matrix3<f64> {
    rot_x(phi[0]) * rot_y(phi[1]) * rot_z(phi[2])
}

/// The rotation of a triple without trigonometric round trips (identical algebra
/// to `m03(virtual_angles(t))`; the hot path of the inverse problem).
#[inline]
pub fn rotation_fast(t: [f64; 3]) -> std::result::Result<Matrix3<f64>, TripleFault> {
    let ([sx, sy, sz], cy) = sines(t)?;
    let cx = (1.0 - sx * sx).max(0.0).sqrt();
    let cz = (1.0 - sz * sz).max(0.0).sqrt();
    Ok(Matrix3::new(
        cy * cz,
        -cy * sz,
        sy,
        cx * sz + cz * sx * sy,
        cx * cz - sx * sy * sz,
        -cy * sx,
        sx * sz - cx * cz * sy,
        cz * sx + cx * sy * sz,
        cx * cy,
    ))
}

/// The textbook's homogeneous rotation matrices W01, W12, W23 (4×4).
fn w_rot(m: Matrix3<f64>) -> Matrix4<f64> {
    let mut w = Matrix4::identity();
    w.fixed_view_mut::<3, 3>(0, 0).copy_from(&m);
    w
}

fn w_trans(v: &Vector3<f64>) -> Matrix4<f64> {
    let mut w = Matrix4::identity();
    w.fixed_view_mut::<3, 1>(0, 3).copy_from(v);
    w
}

/// `W_0i = W00·W01(φx)·W12(φy)·W23(φz)·W3i(B_i)` — the literal five-matrix product.
pub fn w_0i(position: &Vector3<f64>, phi: [f64; 3], b: &Vector3<f64>) -> Matrix4<f64> {
    w_trans(position)
        * w_rot(rot_x(phi[0]))
        * w_rot(rot_y(phi[1]))
        * w_rot(rot_z(phi[2]))
        * w_trans(b)
}

/// Joint centres B_i^0 in O0 by the literal textbook computation, for the pose
/// `(position, triple)`; also returns the virtual angles.
pub fn joint_positions_textbook(
    position: &Vector3<f64>,
    triple: [f64; 3],
    platform: &[Vector3<f64>],
) -> Result<(Vec<Vector3<f64>>, [f64; 3])> {
    let phi = virtual_angles(triple)?;
    let pts = platform
        .iter()
        .map(|b| {
            let w = w_0i(position, phi, b);
            Vector3::new(w[(0, 3)], w[(1, 3)], w[(2, 3)])
        })
        .collect();
    Ok((pts, phi))
}

/// Leg lengths `q_i = |A_i − B_i^0|` (eq. 10.1) by the literal textbook computation.
pub fn leg_lengths_textbook(
    base: &[Vector3<f64>],
    platform: &[Vector3<f64>],
    position: &Vector3<f64>,
    triple: [f64; 3],
) -> Result<Vec<f64>> {
    let (pts, _) = joint_positions_textbook(position, triple, platform)?;
    Ok(base.iter().zip(&pts).map(|(a, b)| (a - b).norm()).collect())
}

/// The triple `[x0^zC, y0^zC, x0^yC]` of a rotation (acos of the above-diagonal
/// entries). Errors when the rotation is outside the asin branch (m[2,2] < 0 or
/// m[0,0] < 0), where the triple would convert back to a different orientation,
/// or at gimbal lock.
pub fn rotation_to_triple(m: &Matrix3<f64>) -> Result<[f64; 3]> {
    let t = [
        m[(0, 2)].clamp(-1.0, 1.0).acos(),
        m[(1, 2)].clamp(-1.0, 1.0).acos(),
        m[(0, 1)].clamp(-1.0, 1.0).acos(),
    ];
    let cy = (1.0 - m[(0, 2)].powi(2)).max(0.0).sqrt();
    if cy < GIMBAL_TOLERANCE {
        return Err(ParallelError::Orientation(
            TripleFault::GimbalLock.explain(t),
        ));
    }
    // cos φx = m22 / cos φy, cos φz = m00 / cos φy must be ≥ 0 on the asin branch.
    if m[(2, 2)] < -ASIN_TOLERANCE || m[(0, 0)] < -ASIN_TOLERANCE {
        return Err(ParallelError::Orientation(format!(
            "the orientation is outside the asin branch of the virtual rotations \
             (cos φx = {:.6}, cos φz = {:.6}; both must be ≥ 0): the angle triple \
             would describe a different orientation",
            m[(2, 2)] / cy,
            m[(0, 0)] / cy
        )));
    }
    Ok(t)
}
