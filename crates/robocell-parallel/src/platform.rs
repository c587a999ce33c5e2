//! The n-pod model: joint centres, leg limits, joint cones, home pose — immutable
//! and validated once (textbook lecture 10).
//!
//! Symbols: `A_i` base joint centres in the base frame O0 (`base`), `B_i`
//! platform joint centres in the platform frame OC (`platform`), `q_i` leg
//! lengths (m). All values are SI (m, rad).

use nalgebra::{Matrix3, Vector3};

use crate::error::{ParallelError, Result};
use crate::orientation::Orientation;

/// A pose of the platform: position of O_C in O0 and the rotation
/// `base_from_platform` (columns are X_C, Y_C, Z_C in O0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Position of the platform origin O_C in O0 (m).
    pub position: Vector3<f64>,
    /// Rotation `base_from_platform`.
    pub rotation: Matrix3<f64>,
}

impl Pose {
    /// A pose with the platform axes parallel to the base axes.
    pub fn translation(position: Vector3<f64>) -> Pose {
        Pose {
            position,
            rotation: Matrix3::identity(),
        }
    }

    /// A pose from a position and an orientation in any form.
    pub fn new(position: Vector3<f64>, orientation: &Orientation) -> Result<Pose> {
        if position.iter().any(|v| !v.is_finite()) {
            return Err(ParallelError::Input(format!(
                "position {:?} has a non-finite coordinate",
                position.as_slice()
            )));
        }
        Ok(Pose {
            position,
            rotation: orientation.to_rotation()?,
        })
    }

    /// Position distance (m) and rotation angle (rad) between two poses.
    pub fn distance(&self, other: &Pose) -> (f64, f64) {
        let dr = self.rotation.transpose() * other.rotation;
        // atan2 of sine and cosine keeps precision near zero (acos does not).
        let c = (dr.trace() - 1.0) / 2.0;
        let s = Vector3::new(
            dr[(2, 1)] - dr[(1, 2)],
            dr[(0, 2)] - dr[(2, 0)],
            dr[(1, 0)] - dr[(0, 1)],
        )
        .norm()
            / 2.0;
        ((self.position - other.position).norm(), s.atan2(c))
    }
}

/// Optional joint cone limits: the angle between a leg and the joint's axis.
#[derive(Debug, Clone, PartialEq)]
pub struct JointCone {
    /// Largest angle (rad) between the leg direction A_i→B_i and the base joint axis.
    pub base_max: Option<f64>,
    /// Largest angle (rad) between the direction B_i→A_i and the platform joint axis.
    pub platform_max: Option<f64>,
    /// Base joint axis (unit, in O0); default +Z0.
    pub base_axis: Vector3<f64>,
    /// Platform joint axis (unit, in OC); default −ZC.
    pub platform_axis: Vector3<f64>,
}

/// A validation failure: field path (as in the platform file) and message.
#[derive(Debug, Clone, PartialEq)]
pub struct Invalid {
    /// Field path such as `legs[2].length`.
    pub path: String,
    /// What is wrong and what would be valid.
    pub message: String,
}

fn invalid<T>(
    path: impl Into<String>,
    message: impl Into<String>,
) -> std::result::Result<T, Invalid> {
    Err(Invalid {
        path: path.into(),
        message: message.into(),
    })
}

/// Smallest condition number of the leg Jacobian at the home pose above which a
/// platform with six or more legs is rejected as degenerate.
pub const DEGENERATE_CONDITION: f64 = 1e10;

/// A parallel platform with n ≥ 3 legs of variable length between spherical joints.
#[derive(Debug, Clone, PartialEq)]
pub struct NPod {
    name: String,
    base: Vec<Vector3<f64>>,
    platform: Vec<Vector3<f64>>,
    limits: Vec<[f64; 2]>,
    cone: Option<JointCone>,
    home: Pose,
    char_length: f64,
}

impl NPod {
    /// Build and validate a platform. `limits[i] = [min, max]` (m) for leg i.
    pub fn new(
        name: impl Into<String>,
        base: Vec<Vector3<f64>>,
        platform: Vec<Vector3<f64>>,
        limits: Vec<[f64; 2]>,
        cone: Option<JointCone>,
        home: Pose,
    ) -> Result<NPod> {
        NPod::validated(name.into(), base, platform, limits, cone, home).map_err(|e| {
            if e.path.is_empty() {
                ParallelError::Model(e.message)
            } else {
                ParallelError::Model(format!("at `{}`: {}", e.path, e.message))
            }
        })
    }

    /// Build and validate, reporting the failing field path (used by the file reader).
    pub fn validated(
        name: String,
        base: Vec<Vector3<f64>>,
        platform: Vec<Vector3<f64>>,
        limits: Vec<[f64; 2]>,
        cone: Option<JointCone>,
        home: Pose,
    ) -> std::result::Result<NPod, Invalid> {
        let n = base.len();
        if n < 3 {
            return invalid(
                "legs",
                format!("an n-pod needs at least 3 legs, this one has {n}"),
            );
        }
        if platform.len() != n || limits.len() != n {
            return invalid(
                "legs",
                format!(
                    "{n} base joints, {} platform joints and {} limit pairs; one of each per leg",
                    platform.len(),
                    limits.len()
                ),
            );
        }
        for i in 0..n {
            if base[i].iter().any(|v| !v.is_finite()) {
                return invalid(format!("legs[{i}].base"), "coordinates must be finite");
            }
            if platform[i].iter().any(|v| !v.is_finite()) {
                return invalid(format!("legs[{i}].platform"), "coordinates must be finite");
            }
            let [lo, hi] = limits[i];
            if !lo.is_finite() || !hi.is_finite() {
                return invalid(format!("legs[{i}].length"), "limits must be finite");
            }
            if lo < 0.0 {
                return invalid(
                    format!("legs[{i}].length"),
                    format!("min {lo} m < 0; a leg length cannot be negative"),
                );
            }
            if lo > hi {
                return invalid(
                    format!("legs[{i}].length"),
                    format!("min {lo} m > max {hi} m; limits must be [min, max] with min ≤ max"),
                );
            }
            if hi <= 0.0 {
                return invalid(format!("legs[{i}].length"), "max must be > 0");
            }
        }
        let scale = base
            .iter()
            .chain(platform.iter())
            .map(|p| p.norm())
            .fold(0.0, f64::max)
            .max(1e-3);
        let tol = 1e-9 * scale;
        for i in 0..n {
            for j in (i + 1)..n {
                if (base[i] - base[j]).norm() < tol && (platform[i] - platform[j]).norm() < tol {
                    return invalid(
                        format!("legs[{j}]"),
                        format!(
                            "legs {i} and {j} join the same joint centres (A and B coincide): \
                             they are one leg, not two"
                        ),
                    );
                }
            }
        }
        if let Some(msg) = collinear(&base, tol) {
            return invalid(
                "legs",
                format!("degenerate layout: the base joints A_i {msg}"),
            );
        }
        if let Some(msg) = collinear(&platform, tol) {
            return invalid(
                "legs",
                format!("degenerate layout: the platform joints B_i {msg}"),
            );
        }
        if let Some(c) = &cone {
            for (max, what) in [(c.base_max, "base"), (c.platform_max, "platform")] {
                if let Some(m) = max {
                    if !(m > 0.0 && m <= std::f64::consts::PI) {
                        return invalid(
                            format!("joint_cone.{what}"),
                            format!("cone angle {:.6}° must be in (0°, 180°]", m.to_degrees()),
                        );
                    }
                }
            }
            for (axis, what) in [
                (c.base_axis, "base_axis"),
                (c.platform_axis, "platform_axis"),
            ] {
                if (axis.norm() - 1.0).abs() > 1e-9 {
                    return invalid(
                        format!("joint_cone.{what}"),
                        "the joint axis must be a unit vector",
                    );
                }
            }
        }
        if home.position.iter().any(|v| !v.is_finite()) {
            return invalid("home.position", "coordinates must be finite");
        }
        let char_length = platform.iter().map(|b| b.norm()).sum::<f64>() / n as f64;
        let pod = NPod {
            name,
            base,
            platform,
            limits,
            cone,
            home,
            char_length: if char_length > tol {
                char_length
            } else {
                scale
            },
        };
        let q = pod.leg_lengths(&home);
        for (i, &qi) in q.iter().enumerate() {
            let [lo, hi] = pod.limits[i];
            if qi < tol {
                return invalid(
                    "home",
                    format!("at the home pose leg {i} has zero length (A_{i} = B_{i})"),
                );
            }
            if qi < lo - 1e-12 || qi > hi + 1e-12 {
                return invalid(
                    "home",
                    format!(
                        "at the home pose leg {i} is {qi:.6} m long, outside its limits \
                         [{lo:.6}, {hi:.6}] m"
                    ),
                );
            }
        }
        if let Some(v) = pod.cone_violation(&home) {
            return invalid("home", format!("at the home pose {v}"));
        }
        if n >= 6 {
            let s = crate::jacobian::singularity(&pod, &home);
            if !(s.condition < DEGENERATE_CONDITION) {
                return invalid(
                    "legs",
                    format!(
                        "degenerate layout: the leg Jacobian is singular at the home pose \
                         (condition number {:.3e}); the legs cannot hold the platform \
                         against every wrench",
                        s.condition
                    ),
                );
            }
        }
        Ok(pod)
    }

    /// Name of the platform.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Number of legs n.
    pub fn legs(&self) -> usize {
        self.base.len()
    }
    /// Base joint centres A_i in O0 (m).
    pub fn base(&self) -> &[Vector3<f64>] {
        &self.base
    }
    /// Platform joint centres B_i in OC (m).
    pub fn platform(&self) -> &[Vector3<f64>] {
        &self.platform
    }
    /// Leg length limits `[min, max]` (m).
    pub fn limits(&self) -> &[[f64; 2]] {
        &self.limits
    }
    /// Joint cone limits, if any.
    pub fn cone(&self) -> Option<&JointCone> {
        self.cone.as_ref()
    }
    /// Home pose.
    pub fn home(&self) -> Pose {
        self.home
    }
    /// Characteristic length (mean |B_i|, m) scaling the rotational Jacobian columns.
    pub fn char_length(&self) -> f64 {
        self.char_length
    }

    /// Joint centres B_i^0 in O0: `p + R·B_i`.
    pub fn joint_positions(&self, pose: &Pose) -> Vec<Vector3<f64>> {
        self.platform
            .iter()
            .map(|b| pose.position + pose.rotation * b)
            .collect()
    }

    /// Leg lengths `q_i = |A_i − B_i^0|` (m), eq. 10.1.
    pub fn leg_lengths(&self, pose: &Pose) -> Vec<f64> {
        let mut q = vec![0.0; self.legs()];
        self.leg_lengths_into(pose, &mut q);
        q
    }

    /// Leg lengths written into `out` (length n); no allocation.
    #[inline]
    pub fn leg_lengths_into(&self, pose: &Pose, out: &mut [f64]) {
        let r = &pose.rotation;
        let p = &pose.position;
        for ((a, b), o) in self.base.iter().zip(&self.platform).zip(out.iter_mut()) {
            let d = p + r * b - a;
            *o = d.norm();
        }
    }

    /// Joint cone angles per leg (rad): `(base, platform)`.
    pub fn cone_angles(&self, pose: &Pose) -> Vec<(f64, f64)> {
        let cone = self.cone.as_ref();
        let ba = cone.map_or(Vector3::z(), |c| c.base_axis);
        let pa = pose.rotation * cone.map_or(-Vector3::z(), |c| c.platform_axis);
        self.base
            .iter()
            .zip(&self.platform)
            .map(|(a, b)| {
                let d = pose.position + pose.rotation * b - a;
                let u = d / d.norm().max(1e-300);
                let base = u.dot(&ba).clamp(-1.0, 1.0).acos();
                let plat = (-u).dot(&pa).clamp(-1.0, 1.0).acos();
                (base, plat)
            })
            .collect()
    }

    /// The first joint cone violation at a pose, described, if any.
    pub fn cone_violation(&self, pose: &Pose) -> Option<String> {
        let c = self.cone.as_ref()?;
        for (i, (ab, ap)) in self.cone_angles(pose).into_iter().enumerate() {
            if let Some(m) = c.base_max {
                if ab > m + 1e-12 {
                    return Some(format!(
                        "leg {i} makes {:.4}° with its base joint axis (cone limit {:.4}°)",
                        ab.to_degrees(),
                        m.to_degrees()
                    ));
                }
            }
            if let Some(m) = c.platform_max {
                if ap > m + 1e-12 {
                    return Some(format!(
                        "leg {i} makes {:.4}° with its platform joint axis (cone limit {:.4}°)",
                        ap.to_degrees(),
                        m.to_degrees()
                    ));
                }
            }
        }
        None
    }
}

/// Describe why a point set is collinear (or coincident), if it is.
fn collinear(points: &[Vector3<f64>], tol: f64) -> Option<String> {
    let p0 = points[0];
    let (far, dmax) = points
        .iter()
        .map(|p| (p, (p - p0).norm()))
        .fold((&p0, 0.0), |acc, x| if x.1 > acc.1 { x } else { acc });
    if dmax < tol {
        return Some("all coincide".into());
    }
    let dir = (far - p0) / dmax;
    let off = points
        .iter()
        .map(|p| (p - p0 - dir * (p - p0).dot(&dir)).norm())
        .fold(0.0, f64::max);
    if off < tol {
        return Some("all lie on one line".into());
    }
    None
}
