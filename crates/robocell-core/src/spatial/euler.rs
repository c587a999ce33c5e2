//! Orientation read-outs of a rotation matrix (textbook §4.2–4.3).
//!
//! - Direction angles of §4.2: `x^z = arccos(a13)`, `y^z = arccos(a23)`, `x^y = arccos(a12)`
//!   (1-based element indices of M).
//! - Euler z-x-z, the textbook's precession ψ, nutation θ, proper rotation φ:
//!   `E = Rz(ψ) Rx(θ) Rz(φ)`. The textbook (§4.3) prints a12 = −cψ sφ − sψ cθ sφ and
//!   a32 = −sθ cφ; the correct product has a12 = −cψ sφ − sψ cθ cφ and a32 = sθ cφ, and
//!   the extraction below follows it.
//! - Euler z-y-z: `Rz(φ) Ry(θ) Rz(ψ)` (the §8.5 gimbal).
//! - Roll-pitch-yaw: `Rz(yaw) Ry(pitch) Rx(roll)`.
//!
//! At the gimbal lock (middle angle where the first and third axes align) only the sum
//! or difference of the outer angles is defined; the read-out then sets the third
//! angle to zero and says `singular = true`.

use nalgebra::Matrix3;
use serde::Serialize;

/// Threshold on the sine (or cosine) of the middle angle below which a set is singular.
const SINGULAR_EPS: f64 = 1e-10;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum EulerConvention {
    /// Rz(ψ) Rx(θ) Rz(φ), angles (ψ, θ, φ).
    Zxz,
    /// Rz(φ) Ry(θ) Rz(ψ), angles (φ, θ, ψ).
    Zyz,
    /// Rz(yaw) Ry(pitch) Rx(roll), angles (roll, pitch, yaw).
    Rpy,
}

/// Three angles (rad) and whether the set is at its singularity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Angles {
    pub angles: [f64; 3],
    pub singular: bool,
}

impl EulerConvention {
    pub fn parse(name: &str) -> Option<EulerConvention> {
        match name.to_ascii_lowercase().replace('-', "").as_str() {
            "zxz" | "euler" => Some(EulerConvention::Zxz),
            "zyz" => Some(EulerConvention::Zyz),
            "rpy" | "xyz" => Some(EulerConvention::Rpy),
            _ => None,
        }
    }

    /// Names of the three angles, in order.
    pub fn names(self) -> [&'static str; 3] {
        match self {
            EulerConvention::Zxz => ["psi", "theta", "phi"],
            EulerConvention::Zyz => ["phi", "theta", "psi"],
            EulerConvention::Rpy => ["roll", "pitch", "yaw"],
        }
    }

    /// The rotation matrix of three angles (rad).
    pub fn to_matrix(self, a: [f64; 3]) -> Matrix3<f64> {
        use crate::spatial::Pose;
        match self {
            EulerConvention::Zxz => Pose::rot_z(a[0]).r * Pose::rot_x(a[1]).r * Pose::rot_z(a[2]).r,
            EulerConvention::Zyz => Pose::rot_z(a[0]).r * Pose::rot_y(a[1]).r * Pose::rot_z(a[2]).r,
            EulerConvention::Rpy => Pose::from_rpy(a[0], a[1], a[2]).r,
        }
    }

    /// Read the three angles (rad) from a rotation matrix.
    pub fn from_matrix(self, m: &Matrix3<f64>) -> Angles {
        match self {
            EulerConvention::Zxz => zxz(m),
            EulerConvention::Zyz => zyz(m),
            EulerConvention::Rpy => rpy(m),
        }
    }
}

fn zxz(m: &Matrix3<f64>) -> Angles {
    let s_theta = m[(0, 2)].hypot(m[(1, 2)]);
    let theta = s_theta.atan2(m[(2, 2)]);
    if s_theta > SINGULAR_EPS {
        let psi = m[(0, 2)].atan2(-m[(1, 2)]);
        let phi = m[(2, 0)].atan2(m[(2, 1)]);
        Angles {
            angles: [psi, theta, phi],
            singular: false,
        }
    } else {
        // θ = 0: E = Rz(ψ+φ); θ = π: a11 = cos(ψ−φ), a21 = sin(ψ−φ). Take φ = 0.
        let psi = m[(1, 0)].atan2(m[(0, 0)]);
        Angles {
            angles: [psi, theta, 0.0],
            singular: true,
        }
    }
}

fn zyz(m: &Matrix3<f64>) -> Angles {
    let s_theta = m[(0, 2)].hypot(m[(1, 2)]);
    let theta = s_theta.atan2(m[(2, 2)]);
    if s_theta > SINGULAR_EPS {
        let phi = m[(1, 2)].atan2(m[(0, 2)]);
        let psi = m[(2, 1)].atan2(-m[(2, 0)]);
        Angles {
            angles: [phi, theta, psi],
            singular: false,
        }
    } else if m[(2, 2)] > 0.0 {
        // θ = 0: Rz(φ+ψ); take φ = 0.
        Angles {
            angles: [0.0, theta, m[(1, 0)].atan2(m[(0, 0)])],
            singular: true,
        }
    } else {
        // θ = π: a11 = −cos ψ, a21 = sin ψ with φ = 0.
        Angles {
            angles: [0.0, theta, m[(1, 0)].atan2(-m[(0, 0)])],
            singular: true,
        }
    }
}

fn rpy(m: &Matrix3<f64>) -> Angles {
    let c_pitch = m[(0, 0)].hypot(m[(1, 0)]);
    let pitch = (-m[(2, 0)]).atan2(c_pitch);
    if c_pitch > SINGULAR_EPS {
        let yaw = m[(1, 0)].atan2(m[(0, 0)]);
        let roll = m[(2, 1)].atan2(m[(2, 2)]);
        Angles {
            angles: [roll, pitch, yaw],
            singular: false,
        }
    } else {
        // cos(pitch) = 0: only yaw ∓ roll is defined; take roll = 0.
        let yaw = (-m[(0, 1)]).atan2(m[(1, 1)]);
        Angles {
            angles: [0.0, pitch, yaw],
            singular: true,
        }
    }
}

/// The direction angles of textbook §4.2 (rad): (x^z, y^z, x^y) = arccos of (a13, a23, a12).
pub fn direction_angles(m: &Matrix3<f64>) -> [f64; 3] {
    let ac = |v: f64| v.clamp(-1.0, 1.0).acos();
    [ac(m[(0, 2)]), ac(m[(1, 2)]), ac(m[(0, 1)])]
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn close(a: &Matrix3<f64>, b: &Matrix3<f64>) -> bool {
        (a - b).abs().max() < 1e-12
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 500, rng_seed: proptest::test_runner::RngSeed::Fixed(7), ..ProptestConfig::default() })]
        #[test]
        fn round_trip_every_convention(a in -3.1f64..3.1, b in -3.1f64..3.1, c in -3.1f64..3.1) {
            for conv in [EulerConvention::Zxz, EulerConvention::Zyz, EulerConvention::Rpy] {
                let m = conv.to_matrix([a, b, c]);
                let got = conv.from_matrix(&m);
                prop_assert!(close(&conv.to_matrix(got.angles), &m), "{conv:?}");
            }
        }

        #[test]
        fn round_trip_near_gimbal_lock(a in -3.1f64..3.1, c in -3.1f64..3.1, eps in -1e-7f64..1e-7, flip in proptest::bool::ANY) {
            let mid = if flip { std::f64::consts::PI - eps.abs() } else { eps };
            for conv in [EulerConvention::Zxz, EulerConvention::Zyz] {
                let m = conv.to_matrix([a, mid, c]);
                let got = conv.from_matrix(&m);
                prop_assert!((conv.to_matrix(got.angles) - m).abs().max() < 1e-9);
            }
            let m = EulerConvention::Rpy.to_matrix([a, std::f64::consts::FRAC_PI_2 - eps.abs(), c]);
            let got = EulerConvention::Rpy.from_matrix(&m);
            prop_assert!((EulerConvention::Rpy.to_matrix(got.angles) - m).abs().max() < 1e-9);
        }
    }

    #[test]
    fn exact_gimbal_lock_is_reported() {
        for conv in [EulerConvention::Zxz, EulerConvention::Zyz] {
            for mid in [0.0, std::f64::consts::PI] {
                let m = conv.to_matrix([0.4, mid, 0.3]);
                let got = conv.from_matrix(&m);
                assert!(got.singular);
                assert!(close(&conv.to_matrix(got.angles), &m));
            }
        }
        let m = EulerConvention::Rpy.to_matrix([0.2, std::f64::consts::FRAC_PI_2, 0.5]);
        let got = EulerConvention::Rpy.from_matrix(&m);
        assert!(got.singular && close(&EulerConvention::Rpy.to_matrix(got.angles), &m));
    }

    #[test]
    fn zxz_matches_corrected_textbook_elements() {
        // Textbook §4.3 prints a12 = −cψ sφ − sψ cθ sφ and a32 = −sθ cφ; the product is:
        let (psi, theta, phi) = (0.3f64, 0.7f64, -1.1f64);
        let m = EulerConvention::Zxz.to_matrix([psi, theta, phi]);
        let a12 = -psi.cos() * phi.sin() - psi.sin() * theta.cos() * phi.cos();
        assert!((m[(0, 1)] - a12).abs() < 1e-15);
        assert!((m[(2, 1)] - theta.sin() * phi.cos()).abs() < 1e-15);
    }
}
