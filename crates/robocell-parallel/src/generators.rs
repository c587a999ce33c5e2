//! Generators of common platform layouts (all in SI; joints in the planes
//! z = 0 of O0 and of OC, angles measured from X counter-clockwise about Z).
//!
//! - **6-6 Gough–Stewart** ([`gough_stewart`]): base joints in three pairs
//!   centred at 0°, 120°, 240° with `base_spacing` between the two of a pair;
//!   platform joints in three pairs centred at 60°, 180°, 300° with
//!   `platform_spacing`. Leg 2k joins base joint 120k° − s_b/2 to platform joint
//!   120k° − 60° + s_p/2, leg 2k+1 joins 120k° + s_b/2 to 120k° + 60° − s_p/2.
//! - **6-3** ([`six_three`]): the same base; the platform joints of a pair merge
//!   into one point at 60°, 180°, 300° (double spherical joints).
//! - **3-3** ([`three_three`]): three base joints at 0°, 120°, 240°, three
//!   platform joints at 60°, 180°, 300°; legs 2k and 2k+1 leave base joint k
//!   towards the platform joints at 120k° ∓ 60° (the octahedral platform).
//! - **general n-pod** ([`npod`]): n base joints at 360°·i/n, n platform joints at
//!   360°·i/n + (−1)^i·twist (alternating twist keeps the legs off one regulus,
//!   which would be singular).
//!
//! The home pose of every generator is the platform parallel to the base at
//! height `height` (m) above it.

use nalgebra::{Matrix3, Vector3};

use crate::error::{ParallelError, Result};
use crate::platform::{JointCone, NPod, Pose};

fn on_circle(r: f64, deg: f64) -> Vector3<f64> {
    let a = deg.to_radians();
    Vector3::new(r * a.cos(), r * a.sin(), 0.0)
}

/// Shared geometric inputs of the generators.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Radius of the base joint circle (m).
    pub base_radius: f64,
    /// Radius of the platform joint circle (m).
    pub platform_radius: f64,
    /// Home height of O_C above the base plane (m).
    pub height: f64,
    /// Leg length limits `[min, max]` (m), the same for all legs.
    pub limits: [f64; 2],
    /// Optional joint cones.
    pub cone: Option<JointCone>,
}

fn build(name: &str, l: &Layout, base: Vec<Vector3<f64>>, plat: Vec<Vector3<f64>>) -> Result<NPod> {
    let n = base.len();
    NPod::new(
        name,
        base,
        plat,
        vec![l.limits; n],
        l.cone.clone(),
        Pose {
            position: Vector3::new(0.0, 0.0, l.height),
            rotation: Matrix3::identity(),
        },
    )
}

/// 6-6 Gough–Stewart platform; spacings in degrees.
pub fn gough_stewart(l: &Layout, base_spacing_deg: f64, platform_spacing_deg: f64) -> Result<NPod> {
    let (sb, sp) = (base_spacing_deg, platform_spacing_deg);
    let mut base = Vec::with_capacity(6);
    let mut plat = Vec::with_capacity(6);
    for k in 0..3 {
        let c = 120.0 * k as f64;
        base.push(on_circle(l.base_radius, c - sb / 2.0));
        plat.push(on_circle(l.platform_radius, c - 60.0 + sp / 2.0));
        base.push(on_circle(l.base_radius, c + sb / 2.0));
        plat.push(on_circle(l.platform_radius, c + 60.0 - sp / 2.0));
    }
    build("gough-stewart 6-6", l, base, plat)
}

/// 6-3 platform (pairs of platform joints merged); base spacing in degrees.
pub fn six_three(l: &Layout, base_spacing_deg: f64) -> Result<NPod> {
    let mut p = gough_stewart(l, base_spacing_deg, 0.0)?;
    p = NPod::new(
        "6-3",
        p.base().to_vec(),
        p.platform().to_vec(),
        p.limits().to_vec(),
        p.cone().cloned(),
        p.home(),
    )?;
    Ok(p)
}

/// 3-3 (octahedral) platform with six legs.
pub fn three_three(l: &Layout) -> Result<NPod> {
    let mut base = Vec::with_capacity(6);
    let mut plat = Vec::with_capacity(6);
    for k in 0..3 {
        let c = 120.0 * k as f64;
        for s in [-60.0, 60.0] {
            base.push(on_circle(l.base_radius, c));
            plat.push(on_circle(l.platform_radius, c + s));
        }
    }
    build("3-3", l, base, plat)
}

/// Most legs of a generated n-pod (docs/limits.md); real platforms have 3 to 12.
pub const MAX_LEGS: usize = 1000;

/// General n-pod: n ≥ 3 legs, alternating twist in degrees.
pub fn npod(l: &Layout, legs: usize, twist_deg: f64) -> Result<NPod> {
    if legs > MAX_LEGS {
        return Err(ParallelError::Input(format!(
            "an n-pod of {legs} legs is refused before it is built; the limit is {MAX_LEGS} legs"
        )));
    }
    let mut base = Vec::with_capacity(legs);
    let mut plat = Vec::with_capacity(legs);
    for i in 0..legs {
        let a = 360.0 * i as f64 / legs as f64;
        let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
        base.push(on_circle(l.base_radius, a));
        plat.push(on_circle(l.platform_radius, a + sign * twist_deg));
    }
    build(&format!("{legs}-pod"), l, base, plat)
}
