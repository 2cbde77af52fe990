//! Centre of mass, radius of gyration (eq. `r-gyr`), outer radius, the filling factors
//! (eq. `ff` and its characteristic-radius variant) and the inertia tensor.
//!
//! Conventions (lengths in `r0`, masses in monomer masses `m0`):
//! - monomers are point masses at their centres for the centre of mass and for `r_g`, as in the
//!   paper's eq. `r-gyr`: `r_g = sqrt(sum_i |x_i - x_com|^2 / N)` (so one monomer has `r_g = 0`);
//! - the outer radius is the radius of the smallest sphere *about the centre of mass* that
//!   encloses every monomer: `r_out = max_i |x_i - x_com| + 1`;
//! - `phi_out = N / r_out^3` (eq. `ff`);
//! - `phi_c = N / r_c^3` with the *characteristic radius* `r_c = sqrt(5/3) r_g` (Mukai et al.
//!   1992, Kozasa et al. 1992: the radius of a homogeneous sphere with the same `r_g`). It is a
//!   different quantity from `phi_out` and is always reported under its own name.

use super::AnalysisError;
use crate::math::Point;
use glam::DMat3;

/// The basic geometry of an aggregate, computed once and reused by the other analyses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Geometry {
    /// Number of monomers `N`.
    pub n: usize,
    /// Centre of mass (monomers of equal mass).
    pub centre_of_mass: Point,
    /// Radius of gyration `r_g` (eq. `r-gyr`), in `r0`.
    pub radius_of_gyration: f64,
    /// Outer radius `r_out = max |x_i - x_com| + 1`, in `r0`.
    pub outer_radius: f64,
}

impl Geometry {
    /// Computes `N`, centre of mass, `r_g` and `r_out` in two O(N) passes (parallel, and
    /// bit-identical on any number of threads). Fails on an empty or non-finite input.
    pub fn of(positions: &[Point]) -> Result<Self, AnalysisError> {
        let centre = centre_of_mass(positions)?;
        let (sum, max) = crate::mass::squared_distances_from(positions, centre);
        Ok(Self {
            n: positions.len(),
            centre_of_mass: centre,
            radius_of_gyration: (sum / positions.len() as f64).sqrt(),
            outer_radius: max.sqrt() + 1.0,
        })
    }

    /// Filling factor within the enclosing sphere, `phi_out = N (r0 / r_out)^3` (eq. `ff`).
    pub fn filling_factor_outer(&self) -> f64 {
        self.n as f64 / self.outer_radius.powi(3)
    }

    /// Characteristic radius `r_c = sqrt(5/3) r_g` (Mukai/Kozasa), in `r0`.
    pub fn characteristic_radius(&self) -> f64 {
        (5.0f64 / 3.0).sqrt() * self.radius_of_gyration
    }

    /// Filling factor within the characteristic radius, `phi_c = N (r0 / r_c)^3`. `None` for a
    /// single monomer (`r_g = 0`). Not the paper's eq. `ff`: see [`Self::filling_factor_outer`].
    pub fn filling_factor_characteristic(&self) -> Option<f64> {
        let rc = self.characteristic_radius();
        (rc > 0.0).then(|| self.n as f64 / rc.powi(3))
    }
}

/// Centre of mass of equal-mass monomers ([`crate::mass::center_of_mass`]), checked: fails on
/// an empty input or a non-finite coordinate.
pub fn centre_of_mass(positions: &[Point]) -> Result<Point, AnalysisError> {
    if positions.is_empty() {
        return Err(AnalysisError::Empty);
    }
    let centre = crate::mass::center_of_mass(positions);
    if centre.is_finite() {
        Ok(centre)
    } else {
        let index = positions.iter().position(|p| !p.is_finite()).unwrap_or(0);
        Err(AnalysisError::NonFinite { index })
    }
}

/// Radius of gyration (eq. `r-gyr`), `sqrt(sum_i |x_i - x_com|^2 / N)`, in `r0`.
pub fn radius_of_gyration(positions: &[Point]) -> Result<f64, AnalysisError> {
    Geometry::of(positions).map(|g| g.radius_of_gyration)
}

/// Outer radius `r_out = max_i |x_i - x_com| + 1` (the enclosing sphere of eq. `ff`), in `r0`.
pub fn outer_radius(positions: &[Point]) -> Result<f64, AnalysisError> {
    Geometry::of(positions).map(|g| g.outer_radius)
}

/// Moment of inertia tensor about the centre of mass ([`crate::mass`]), in units of `m0 r0^2`,
/// for monomers that are homogeneous solid spheres: `I = sum_i (|r_i|^2 1 - r_i r_i^T) + N (2/5) 1`, with
/// `r_i = x_i - x_com` (the second term is the spheres' own moment, so one monomer gives
/// `2/5 1`).
pub fn inertia_tensor(positions: &[Point]) -> Result<DMat3, AnalysisError> {
    let centre = centre_of_mass(positions)?;
    let central = crate::mass::second_moments_about(positions, centre);
    Ok(crate::mass::inertia_from_central_moments(
        positions.len(),
        central,
    ))
}

/// Eigenvalues of a symmetric 3x3 tensor (the principal moments of [`inertia_tensor`]),
/// ascending, by cyclic Jacobi rotations.
pub fn principal_moments(tensor: DMat3) -> [f64; 3] {
    let mut a = tensor.to_cols_array_2d();
    for _sweep in 0..50 {
        let off = a[0][1].powi(2) + a[0][2].powi(2) + a[1][2].powi(2);
        let scale = a[0][0].powi(2) + a[1][1].powi(2) + a[2][2].powi(2);
        if off <= 1e-30 * scale.max(f64::MIN_POSITIVE) {
            break;
        }
        for (p, q) in [(0usize, 1usize), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            for row in a.iter_mut() {
                let (akp, akq) = (row[p], row[q]);
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (row_p, row_q) = (a[p], a[q]);
            for k in 0..3 {
                a[p][k] = c * row_p[k] - s * row_q[k];
                a[q][k] = s * row_p[k] + c * row_q[k];
            }
        }
    }
    let mut e = [a[0][0], a[1][1], a[2][2]];
    e.sort_by(f64::total_cmp);
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn single_monomer() {
        let g = Geometry::of(&[Point::new(3.0, -1.0, 2.0)]).unwrap();
        assert_eq!(g.n, 1);
        assert_eq!(g.radius_of_gyration, 0.0);
        assert_eq!(g.outer_radius, 1.0);
        assert_eq!(g.filling_factor_outer(), 1.0);
        assert_eq!(g.filling_factor_characteristic(), None);
    }

    #[test]
    fn dimer() {
        let g = Geometry::of(&[Point::ZERO, Point::new(2.0, 0.0, 0.0)]).unwrap();
        assert!((g.radius_of_gyration - 1.0).abs() < 1e-15);
        assert!((g.outer_radius - 2.0).abs() < 1e-15);
        assert!((g.filling_factor_outer() - 0.25).abs() < 1e-15);
        let rc = (5.0f64 / 3.0).sqrt();
        assert!((g.filling_factor_characteristic().unwrap() - 2.0 / rc.powi(3)).abs() < 1e-12);
        // Inertia about the axis: 2 * 2/5; perpendicular: 2 * (1 + 2/5).
        let m = principal_moments(inertia_tensor(&[Point::ZERO, Point::X * 2.0]).unwrap());
        assert!((m[0] - 0.8).abs() < 1e-12 && (m[1] - 2.8).abs() < 1e-12);
        assert!((m[2] - 2.8).abs() < 1e-12);
    }

    #[test]
    fn errors() {
        assert_eq!(Geometry::of(&[]), Err(AnalysisError::Empty));
        let bad = [Point::ZERO, Point::new(f64::NAN, 0.0, 0.0)];
        assert_eq!(
            Geometry::of(&bad),
            Err(AnalysisError::NonFinite { index: 1 })
        );
    }

    #[test]
    fn principal_moments_of_a_rotated_tensor() {
        let d = DMat3::from_diagonal(glam::DVec3::new(1.0, 2.0, 5.0));
        let r = DMat3::from_quat(glam::DQuat::from_euler(glam::EulerRot::XYZ, 0.3, 1.1, -0.7));
        let m = principal_moments(r * d * r.transpose());
        for (a, b) in m.iter().zip([1.0, 2.0, 5.0]) {
            assert!((a - b).abs() < 1e-12, "{m:?}");
        }
    }
}
