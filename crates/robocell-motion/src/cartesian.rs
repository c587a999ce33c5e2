//! Straight-line and circular-arc gripper paths (textbook §15.1 departure A_H→A_Y
//! and approach A_П→A_K, the third approach of §15.1): position interpolated along the
//! path by arc length `s ∈ [0, L]`, orientation by SLERP between the start and
//! end rotations with fraction `s / L`. The time law `s(t)` is any point-to-point
//! law from [`crate::ptp`] moving 0 → L; inverse kinematics is not done here.
//!
//! Poses are homogeneous 4×4 matrices `base_from_tool` (m, rad), row-major.

use nalgebra::{Matrix3, Matrix4, Rotation3, UnitQuaternion, Vector3};

use crate::error::{input, Result};

#[derive(Debug, Clone, PartialEq)]
enum Shape {
    Line {
        p0: Vector3<f64>,
        dir: Vector3<f64>,
    },
    Arc {
        center: Vector3<f64>,
        radius: f64,
        u: Vector3<f64>,
        w: Vector3<f64>,
    },
}

/// A gripper path parameterised by arc length.
#[derive(Debug, Clone, PartialEq)]
pub struct CartesianPath {
    shape: Shape,
    length: f64,
    r0: UnitQuaternion<f64>,
    /// Rotation from start to end orientation (`r0⁻¹ r1`), taken the short way.
    delta: UnitQuaternion<f64>,
}

fn split(pose: &[f64; 16], what: &str) -> Result<(Vector3<f64>, UnitQuaternion<f64>)> {
    if let Some(i) = pose.iter().position(|x| !x.is_finite()) {
        return Err(input(format!(
            "{what}[{}][{}] is {}, must be finite",
            i / 4,
            i % 4,
            pose[i]
        )));
    }
    let m = Matrix4::from_row_slice(pose);
    let r: Matrix3<f64> = m.fixed_view::<3, 3>(0, 0).into_owned();
    let err = (r.transpose() * r - Matrix3::identity()).abs().max();
    if err > 1e-6 || r.determinant() < 0.0 {
        return Err(input(format!(
            "{what}: the upper-left 3×3 block is not a rotation (‖RᵀR − I‖max = {err:.2e})"
        )));
    }
    let p = Vector3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]);
    Ok((
        p,
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r)),
    ))
}

impl CartesianPath {
    fn new(
        shape: Shape,
        length: f64,
        r0: UnitQuaternion<f64>,
        r1: UnitQuaternion<f64>,
    ) -> CartesianPath {
        let mut delta = r0.inverse() * r1;
        if delta.w < 0.0 {
            delta = UnitQuaternion::new_unchecked(-delta.into_inner());
        }
        CartesianPath {
            shape,
            length,
            r0,
            delta,
        }
    }

    /// Straight segment from `start` to `end` (row-major 4×4 poses).
    pub fn line(start: &[f64; 16], end: &[f64; 16]) -> Result<CartesianPath> {
        let (p0, r0) = split(start, "start")?;
        let (p1, r1) = split(end, "end")?;
        let d = p1 - p0;
        let length = d.norm();
        if length <= 1e-12 {
            return Err(input(
                "line: start and end positions coincide (length 0); a path needs length > 0",
            ));
        }
        Ok(CartesianPath::new(
            Shape::Line {
                p0,
                dir: d / length,
            },
            length,
            r0,
            r1,
        ))
    }

    /// Circular arc from `start` through the point `via` to `end`.
    pub fn arc(start: &[f64; 16], via: &[f64; 3], end: &[f64; 16]) -> Result<CartesianPath> {
        let (pa, r0) = split(start, "start")?;
        let (pc, r1) = split(end, "end")?;
        let pb = Vector3::new(via[0], via[1], via[2]);
        let (a, b) = (pa - pc, pb - pc);
        let axb = a.cross(&b);
        let den = 2.0 * axb.norm_squared();
        let scale = a.norm().max(b.norm()).max(1e-300);
        if axb.norm() <= 1e-9 * scale * scale {
            return Err(input(
                "arc: start, via and end are collinear (or coincide); use a line",
            ));
        }
        let center = pc + (b * a.norm_squared() - a * b.norm_squared()).cross(&axb) / den;
        let radius = (pa - center).norm();
        let u = (pa - center) / radius;
        let normal = (pb - pa).cross(&(pc - pb)).normalize();
        let w = normal.cross(&u);
        let pe = pc - center;
        let mut angle = pe.dot(&w).atan2(pe.dot(&u));
        if angle <= 0.0 {
            angle += 2.0 * std::f64::consts::PI;
        }
        Ok(CartesianPath::new(
            Shape::Arc {
                center,
                radius,
                u,
                w,
            },
            radius * angle,
            r0,
            r1,
        ))
    }

    /// Path length L (m).
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Pose (row-major 4×4) at arc length `s` (clamped to [0, L]).
    pub fn pose_at(&self, s: f64) -> [f64; 16] {
        let s = s.clamp(0.0, self.length);
        let p = match &self.shape {
            Shape::Line { p0, dir } => p0 + dir * s,
            Shape::Arc {
                center,
                radius,
                u,
                w,
            } => {
                let th = s / radius;
                center + (u * th.cos() + w * th.sin()) * *radius
            }
        };
        let f = s / self.length;
        let r = self.r0 * self.delta.powf(f);
        let m = r.to_rotation_matrix();
        let mut out = [0.0; 16];
        for i in 0..3 {
            for j in 0..3 {
                out[i * 4 + j] = m[(i, j)];
            }
            out[i * 4 + 3] = p[i];
        }
        out[15] = 1.0;
        out
    }

    /// Unit tangent (direction of motion) at arc length `s`.
    pub fn tangent_at(&self, s: f64) -> [f64; 3] {
        let t = match &self.shape {
            Shape::Line { dir, .. } => *dir,
            Shape::Arc { radius, u, w, .. } => {
                let th = s.clamp(0.0, self.length) / radius;
                -u * th.sin() + w * th.cos()
            }
        };
        [t[0], t[1], t[2]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pose(p: [f64; 3], yaw: f64) -> [f64; 16] {
        let (s, c) = yaw.sin_cos();
        [
            c, -s, 0.0, p[0], s, c, 0.0, p[1], 0.0, 0.0, 1.0, p[2], 0.0, 0.0, 0.0, 1.0,
        ]
    }

    #[test]
    fn quarter_circle_and_slerp() {
        let a = CartesianPath::arc(
            &pose([1.0, 0.0, 0.5], 0.0),
            &[0.5f64.sqrt(), 0.5f64.sqrt(), 0.5],
            &pose([0.0, 1.0, 0.5], 1.0),
        )
        .unwrap();
        assert!((a.length() - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        let m = a.pose_at(a.length() / 2.0);
        let h = 0.5f64.sqrt();
        assert!(
            (m[3] - h).abs() < 1e-12 && (m[7] - h).abs() < 1e-12 && (m[11] - 0.5).abs() < 1e-12
        );
        // yaw halfway is 0.5 rad
        assert!((m[4].atan2(m[0]) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn line_is_straight() {
        let l =
            CartesianPath::line(&pose([0.0, 0.0, 0.0], 0.0), &pose([0.3, 0.4, 0.0], 0.0)).unwrap();
        assert!((l.length() - 0.5).abs() < 1e-15);
        let m = l.pose_at(0.25);
        assert!((m[3] - 0.15).abs() < 1e-15 && (m[7] - 0.2).abs() < 1e-15);
    }
}
