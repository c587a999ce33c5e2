//! A rigid transform `[[M, L], [0, 1]]` (textbook §3.2): M holds the direction cosines of
//! the axes of the moved frame in the reference frame, L its origin. A `Pose` named
//! `a_from_b` maps point coordinates in frame b to frame a.

use nalgebra::{Matrix3, Vector3};
use std::ops::Mul;

/// Rotation `r` and translation `p` of a homogeneous transform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    pub r: Matrix3<f64>,
    pub p: Vector3<f64>,
}

impl Default for Pose {
    fn default() -> Self {
        Pose::IDENTITY
    }
}

impl Pose {
    pub const IDENTITY: Pose = Pose {
        r: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        p: Vector3::new(0.0, 0.0, 0.0),
    };

    pub fn new(r: Matrix3<f64>, p: Vector3<f64>) -> Pose {
        Pose { r, p }
    }

    /// Translation by (x, y, z).
    pub fn trans(x: f64, y: f64, z: f64) -> Pose {
        Pose {
            r: Matrix3::identity(),
            p: Vector3::new(x, y, z),
        }
    }

    /// Rotation by `angle` (rad) about the x axis.
    pub fn rot_x(angle: f64) -> Pose {
        let (s, c) = angle.sin_cos();
        Pose {
            r: Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c),
            p: Vector3::zeros(),
        }
    }

    /// Rotation by `angle` (rad) about the y axis.
    pub fn rot_y(angle: f64) -> Pose {
        let (s, c) = angle.sin_cos();
        Pose {
            r: Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c),
            p: Vector3::zeros(),
        }
    }

    /// Rotation by `angle` (rad) about the z axis.
    pub fn rot_z(angle: f64) -> Pose {
        let (s, c) = angle.sin_cos();
        Pose {
            r: Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0),
            p: Vector3::zeros(),
        }
    }

    /// Roll-pitch-yaw: `Rz(yaw) · Ry(pitch) · Rx(roll)`, angles in rad.
    pub fn from_rpy(roll: f64, pitch: f64, yaw: f64) -> Pose {
        let r = Pose::rot_z(yaw).r * Pose::rot_y(pitch).r * Pose::rot_x(roll).r;
        Pose {
            r,
            p: Vector3::zeros(),
        }
    }

    /// The inverse transform (`b_from_a` from `a_from_b`).
    pub fn inverse(&self) -> Pose {
        let rt = self.r.transpose();
        Pose {
            r: rt,
            p: -(rt * self.p),
        }
    }

    /// Map a point given in the moved frame into the reference frame.
    pub fn transform_point(&self, x: &Vector3<f64>) -> Vector3<f64> {
        self.r * x + self.p
    }

    /// Row-major 4x4 homogeneous matrix.
    pub fn to_matrix(&self) -> [[f64; 4]; 4] {
        let r = &self.r;
        let p = &self.p;
        [
            [r[(0, 0)], r[(0, 1)], r[(0, 2)], p[0]],
            [r[(1, 0)], r[(1, 1)], r[(1, 2)], p[1]],
            [r[(2, 0)], r[(2, 1)], r[(2, 2)], p[2]],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }

    /// Write the row-major 4x4 matrix into 16 consecutive values.
    pub fn write_matrix(&self, out: &mut [f64]) {
        for (i, row) in self.to_matrix().iter().enumerate() {
            out[4 * i..4 * i + 4].copy_from_slice(row);
        }
    }

    /// From a row-major 4x4 homogeneous matrix (the last row is not checked here).
    pub fn from_matrix(m: &[[f64; 4]; 4]) -> Pose {
        Pose {
            r: Matrix3::new(
                m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
            ),
            p: Vector3::new(m[0][3], m[1][3], m[2][3]),
        }
    }

    /// From 16 row-major values.
    pub fn from_slice(v: &[f64]) -> Pose {
        Pose {
            r: Matrix3::new(v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10]),
            p: Vector3::new(v[3], v[7], v[11]),
        }
    }

    /// Largest deviation of `r` from a rotation (‖RᵀR − I‖∞ and |det − 1|).
    pub fn rotation_error(&self) -> f64 {
        let e = (self.r.transpose() * self.r - Matrix3::identity())
            .abs()
            .max();
        e.max((self.r.determinant() - 1.0).abs())
    }

    /// `self · Rz(angle)`, computed without forming Rz (the revolute-joint step of FK).
    #[inline]
    pub fn then_rot_z(&self, s: f64, c: f64) -> Pose {
        let mut r = self.r;
        for i in 0..3 {
            let x = self.r[(i, 0)];
            let y = self.r[(i, 1)];
            r[(i, 0)] = c * x + s * y;
            r[(i, 1)] = -s * x + c * y;
        }
        Pose { r, p: self.p }
    }

    /// `self · Rz(θ) Tz(d) Tx(a) Rx(α)` with (s, c) = (sin θ, cos θ) and (ca, sa) = (cos α,
    /// sin α): one standard-DH row in 30 multiplications.
    #[inline]
    pub fn then_dh(&self, s: f64, c: f64, d: f64, a: f64, ca: f64, sa: f64) -> Pose {
        let (cx, cy, cz) = (self.r.column(0), self.r.column(1), self.r.column(2));
        let x = cx * c + cy * s;
        let y = cy * c - cx * s;
        let p = self.p + cz * d + x * a;
        let y2 = y * ca + cz * sa;
        let z2 = cz * ca - y * sa;
        Pose {
            r: Matrix3::from_columns(&[x, y2, z2]),
            p,
        }
    }

    /// `self · Rx(α) Tx(a) Rz(θ) Tz(d)`: one modified-DH (Craig) row.
    #[inline]
    pub fn then_mdh(&self, s: f64, c: f64, d: f64, a: f64, ca: f64, sa: f64) -> Pose {
        let (cx, cy, cz) = (self.r.column(0), self.r.column(1), self.r.column(2));
        let y1 = cy * ca + cz * sa;
        let z1 = cz * ca - cy * sa;
        let x = cx * c + y1 * s;
        let y = y1 * c - cx * s;
        let p = self.p + cx * a + z1 * d;
        Pose {
            r: Matrix3::from_columns(&[x, y, z1]),
            p,
        }
    }

    /// `self · Tz(d)` (the prismatic-joint step of FK).
    #[inline]
    pub fn then_trans_z(&self, d: f64) -> Pose {
        Pose {
            r: self.r,
            p: self.p + self.r.column(2) * d,
        }
    }
}

impl Mul for Pose {
    type Output = Pose;
    #[inline]
    fn mul(self, rhs: Pose) -> Pose {
        Pose {
            r: self.r * rhs.r,
            p: self.r * rhs.p + self.p,
        }
    }
}

impl Mul<&Pose> for &Pose {
    type Output = Pose;
    #[inline]
    fn mul(self, rhs: &Pose) -> Pose {
        Pose {
            r: self.r * rhs.r,
            p: self.r * rhs.p + self.p,
        }
    }
}
