//! Reading an inertia tensor written as a 3x3 matrix or as six values, and checking that
//! a rigid body can have it.

use nalgebra::Matrix3;
use serde_json::Value;

/// Parse `[[..],[..],[..]]` or `[Ixx, Iyy, Izz, Ixy, Iyz, Ixz]` (kg·m²); the error says
/// what would be valid.
pub fn parse_inertia(v: &Value) -> Result<Matrix3<f64>, String> {
    const VALID: &str = "inertia must be a 3x3 matrix or [Ixx, Iyy, Izz, Ixy, Iyz, Ixz] (kg·m², about the centre of mass)";
    let Value::Array(items) = v else {
        return Err(format!("{VALID}; got {v}"));
    };
    let num = |x: &Value| {
        x.as_f64()
            .ok_or_else(|| format!("{VALID}; `{x}` is not a number"))
    };
    if items.len() == 6 && items.iter().all(|x| !x.is_array()) {
        let e: Vec<f64> = items.iter().map(num).collect::<Result<_, _>>()?;
        let (ixx, iyy, izz, ixy, iyz, ixz) = (e[0], e[1], e[2], e[3], e[4], e[5]);
        return Ok(Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz));
    }
    if items.len() == 3
        && items
            .iter()
            .all(|r| r.as_array().is_some_and(|r| r.len() == 3))
    {
        let mut m = Matrix3::zeros();
        for (i, row) in items.iter().enumerate() {
            for (j, x) in row.as_array().into_iter().flatten().enumerate() {
                m[(i, j)] = num(x)?;
            }
        }
        if (m - m.transpose()).abs().max() > 1e-9 * m.abs().max().max(1e-12) {
            return Err("inertia matrix must be symmetric".into());
        }
        return Ok(m);
    }
    Err(format!("{VALID}; got {} entries", items.len()))
}

/// Why an inertia about the COM is not a rigid body's.
#[derive(Debug, Clone, PartialEq)]
pub enum InertiaProblem {
    /// A principal moment below zero: no mass distribution has it (always refused).
    Negative(String),
    /// The principal moments break I1 + I2 ≥ I3. Each moment is a sum of two of the three
    /// second moments of the mass (Ixx = ∫(y² + z²) dm …), so a rigid body obeys it; but
    /// published dynamic data (RTB's Puma 560 and Stanford arm, vendor URDFs) often does
    /// not, and simulators accept it, so a robot file may load it with a warning.
    Triangle(String),
}

/// The principal moments of a symmetric inertia, ascending (kg·m²).
pub fn principal_moments(m: &Matrix3<f64>) -> [f64; 3] {
    let eig = m.symmetric_eigenvalues();
    let mut e = [eig[0], eig[1], eig[2]];
    e.sort_by(f64::total_cmp);
    e
}

/// Check that an inertia about the COM is physically possible: symmetric positive
/// semi-definite, with the triangle inequality of the principal moments (tolerance
/// 1e-9 of the largest moment). The messages give the principal moments and the
/// inequality that fails.
pub fn check_physical(m: &Matrix3<f64>) -> Result<(), InertiaProblem> {
    let [a, b, c] = principal_moments(m);
    let tol = 1e-9 * a.abs().max(c.abs()).max(1e-12);
    let moments = format!("principal moments {a:.6e}, {b:.6e}, {c:.6e} kg·m²");
    if a < -tol {
        return Err(InertiaProblem::Negative(format!(
            "inertia has a negative principal moment ({moments}); moments of inertia are ≥ 0"
        )));
    }
    // Sorted ascending, only the smallest two against the largest can fail.
    if a + b < c - tol {
        return Err(InertiaProblem::Triangle(format!(
            "inertia violates the triangle inequality of principal moments: {moments}, \
             I1 + I2 = {:.6e} < I3 = {c:.6e} (a rigid body has I1 + I2 ≥ I3)",
            a + b
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_box_passes() {
        // A solid box 1 kg, sides 1, 2, 3 m: I = m/12 (b² + c², …).
        let m = Matrix3::from_diagonal(&nalgebra::Vector3::new(13.0, 10.0, 5.0)) / 12.0;
        assert_eq!(check_physical(&m), Ok(()));
    }

    #[test]
    fn a_thin_rod_is_the_limit_case() {
        // A rod along z: Ixx = Iyy, Izz = 0, so I1 + I2 = I3 exactly.
        let m = Matrix3::from_diagonal(&nalgebra::Vector3::new(0.5, 0.5, 0.0));
        assert_eq!(check_physical(&m), Ok(()));
    }

    #[test]
    fn triangle_violation_names_the_moments() {
        // RTB's Puma 560 link 3: diag(0.066, 0.086, 0.0125): 0.0125 + 0.066 < 0.086.
        let m = Matrix3::from_diagonal(&nalgebra::Vector3::new(0.066, 0.086, 0.0125));
        match check_physical(&m) {
            Err(InertiaProblem::Triangle(msg)) => {
                assert!(msg.contains("1.250000e-2"), "{msg}");
                assert!(
                    msg.contains("I1 + I2 = 7.850000e-2 < I3 = 8.600000e-2"),
                    "{msg}"
                );
            }
            other => panic!("expected a triangle violation, got {other:?}"),
        }
    }

    #[test]
    fn a_rotated_violation_is_found_by_the_eigenvalues() {
        // The same moments on rotated axes: off-diagonal terms, same principal moments.
        let r = nalgebra::Rotation3::from_euler_angles(0.3, -0.7, 1.1).into_inner();
        let d = Matrix3::from_diagonal(&nalgebra::Vector3::new(0.1, 0.2, 0.5));
        assert!(matches!(
            check_physical(&(r * d * r.transpose())),
            Err(InertiaProblem::Triangle(_))
        ));
        let p = principal_moments(&(r * d * r.transpose()));
        for (x, y) in p.iter().zip([0.1, 0.2, 0.5]) {
            assert!((x - y).abs() < 1e-12);
        }
    }

    #[test]
    fn a_negative_moment_is_a_problem_of_its_own() {
        let m = Matrix3::from_diagonal(&nalgebra::Vector3::new(0.1, 0.2, -0.05));
        assert!(matches!(
            check_physical(&m),
            Err(InertiaProblem::Negative(_))
        ));
    }
}
