//! Mass distribution of a body of equal monomers: centre of mass, central second moments and
//! the inertia tensor (monomers as homogeneous solid spheres). This is the one definition that
//! growth (spinning bodies), the aggregate and the analysis share.
//!
//! Units: lengths in `r0`, masses in monomer masses `m0`, so the inertia tensor is in
//! `m0 r0^2`. Sums run over fixed chunks of [`CHUNK`] monomers combined in a fixed order, so
//! every result is bit-identical on any number of threads.

use crate::math::Point;
use glam::DMat3;
use rayon::prelude::*;

/// Monomers per chunk of the parallel sums (results do not depend on the thread count).
pub const CHUNK: usize = 1 << 15;

/// Moment of inertia of one monomer about its own centre, in `m0 r0^2` (a solid sphere: 2/5).
pub const MONOMER_OWN_INERTIA: f64 = 0.4;

/// Sum of the positions, by chunks in a fixed order.
pub fn position_sum(positions: &[Point]) -> Point {
    // One chunk: the same sum without the parallel machinery (small bodies are summed in hot
    // loops of growth).
    if positions.len() <= CHUNK {
        return Point::ZERO + positions.iter().fold(Point::ZERO, |s, p| s + *p);
    }
    positions
        .par_chunks(CHUNK)
        .map(|chunk| chunk.iter().fold(Point::ZERO, |s, p| s + *p))
        .collect::<Vec<_>>()
        .iter()
        .fold(Point::ZERO, |s, p| s + *p)
}

/// Centre of mass of equal-mass monomers; the origin for an empty slice.
pub fn center_of_mass(positions: &[Point]) -> Point {
    if positions.is_empty() {
        return Point::ZERO;
    }
    position_sum(positions) / positions.len() as f64
}

/// Sum and largest value of the squared distances of the positions from `center`.
pub fn squared_distances_from(positions: &[Point], center: Point) -> (f64, f64) {
    let chunk_sums = |chunk: &[Point]| {
        chunk.iter().fold((0.0, 0.0), |(sum, max), p| {
            let d2 = (*p - center).length_squared();
            (sum + d2, f64::max(max, d2))
        })
    };
    let combine = |(s, m): (f64, f64), (ps, pm): (f64, f64)| (s + ps, f64::max(m, pm));
    if positions.len() <= CHUNK {
        return combine((0.0, 0.0), chunk_sums(positions));
    }
    positions
        .par_chunks(CHUNK)
        .map(chunk_sums)
        .collect::<Vec<(f64, f64)>>()
        .into_iter()
        .fold((0.0, 0.0), combine)
}

/// Radius of gyration about the centre of mass, `sqrt(sum_i |x_i - x_com|^2 / N)` (paper eq.
/// `r-gyr`), in `r0`; 0 when empty.
pub fn radius_of_gyration(positions: &[Point]) -> f64 {
    if positions.is_empty() {
        return 0.0;
    }
    let (sum, _) = squared_distances_from(positions, center_of_mass(positions));
    (sum / positions.len() as f64).sqrt()
}

/// Second moments `sum r r^T` about `center`, as `[xx, yy, zz, xy, xz, yz]`.
pub fn second_moments_about(positions: &[Point], center: Point) -> [f64; 6] {
    let chunk_moments = |chunk: &[Point]| {
        let mut s = [0.0; 6];
        for p in chunk {
            let r = *p - center;
            s[0] += r.x * r.x;
            s[1] += r.y * r.y;
            s[2] += r.z * r.z;
            s[3] += r.x * r.y;
            s[4] += r.x * r.z;
            s[5] += r.y * r.z;
        }
        s
    };
    let add = |mut s: [f64; 6], p: [f64; 6]| {
        for (a, b) in s.iter_mut().zip(p) {
            *a += b;
        }
        s
    };
    if positions.len() <= CHUNK {
        return add([0.0; 6], chunk_moments(positions));
    }
    let partial: Vec<[f64; 6]> = positions.par_chunks(CHUNK).map(chunk_moments).collect();
    partial.into_iter().fold([0.0; 6], add)
}

/// Inertia tensor of `n` solid unit spheres whose central second moments are `central`
/// (`[xx, yy, zz, xy, xz, yz]` about the centre of mass):
/// `I = sum_i (|r_i|^2 1 - r_i r_i^T) + n (2/5) 1`.
pub fn inertia_from_central_moments(n: usize, central: [f64; 6]) -> DMat3 {
    inertia_matrix(central, MONOMER_OWN_INERTIA * n as f64)
}

/// `sum (|r|^2 1 - r r^T)` from the second moments `[xx, yy, zz, xy, xz, yz]`, plus `own` (the
/// spheres' own moments) on the diagonal.
fn inertia_matrix(central: [f64; 6], own: f64) -> DMat3 {
    let [xx, yy, zz, xy, xz, yz] = central;
    DMat3::from_cols_array(&[
        yy + zz + own,
        -xy,
        -xz,
        -xy,
        xx + zz + own,
        -yz,
        -xz,
        -yz,
        xx + yy + own,
    ])
}

/// Inertia tensor about the centre of mass of monomers at `positions` (zero when empty).
pub fn inertia_tensor(positions: &[Point]) -> DMat3 {
    if positions.is_empty() {
        return DMat3::ZERO;
    }
    let center = center_of_mass(positions);
    inertia_from_central_moments(positions.len(), second_moments_about(positions, center))
}

/// Mass of a monomer of radius `a` in units of the mass of a unit monomer: `a^3` (equal
/// density, so mass is volume-weighted).
pub fn monomer_mass(a: f64) -> f64 {
    a * a * a
}

/// Total mass `sum_i a_i^3` of monomers of radii `radii`, in unit-monomer masses.
pub fn total_mass(radii: &[f64]) -> f64 {
    radii.iter().map(|a| monomer_mass(*a)).sum()
}

/// Centre of mass of monomers of radii `radii` (masses `a_i^3`); the origin when empty. A
/// serial sum, so bit-identical on any number of threads.
pub fn weighted_center_of_mass(positions: &[Point], radii: &[f64]) -> Point {
    if positions.is_empty() {
        return Point::ZERO;
    }
    let (sum, mass) = positions
        .iter()
        .zip(radii)
        .fold((Point::ZERO, 0.0), |(s, m), (p, a)| {
            let w = monomer_mass(*a);
            (s + *p * w, m + w)
        });
    sum / mass
}

/// Mass-weighted radius of gyration about the centre of mass,
/// `sqrt(sum_i m_i |x_i - x_com|^2 / sum_i m_i)` with `m_i = a_i^3`: for equal radii, the
/// paper's eq. `r-gyr`. Monomers are point masses at their centres (no own-moment term), as for
/// unit spheres. 0 when empty.
pub fn weighted_radius_of_gyration(positions: &[Point], radii: &[f64]) -> f64 {
    if positions.is_empty() {
        return 0.0;
    }
    let c = weighted_center_of_mass(positions, radii);
    let (sum, mass) = positions
        .iter()
        .zip(radii)
        .fold((0.0, 0.0), |(s, m), (p, a)| {
            let w = monomer_mass(*a);
            (s + w * (*p - c).length_squared(), m + w)
        });
    (sum / mass).sqrt()
}

/// Inertia tensor about the centre of mass of solid spheres of radii `radii` (masses `a_i^3`,
/// own moments `2/5 a_i^5`), in unit-monomer masses times length squared.
pub fn weighted_inertia_tensor(positions: &[Point], radii: &[f64]) -> DMat3 {
    if positions.is_empty() {
        return DMat3::ZERO;
    }
    let c = weighted_center_of_mass(positions, radii);
    let mut s = [0.0; 6];
    let mut own = 0.0;
    for (p, a) in positions.iter().zip(radii) {
        let w = monomer_mass(*a);
        let r = *p - c;
        s[0] += w * r.x * r.x;
        s[1] += w * r.y * r.y;
        s[2] += w * r.z * r.z;
        s[3] += w * r.x * r.y;
        s[4] += w * r.x * r.z;
        s[5] += w * r.y * r.z;
        own += MONOMER_OWN_INERTIA * w * a * a;
    }
    inertia_matrix(s, own)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dimer_has_the_moments_of_two_spheres_on_an_axis() {
        let dimer = [Point::ZERO, Point::new(2.0, 0.0, 0.0)];
        assert_eq!(center_of_mass(&dimer), Point::new(1.0, 0.0, 0.0));
        let inertia = inertia_tensor(&dimer);
        assert!((inertia.x_axis.x - 0.8).abs() < 1e-15);
        assert!((inertia.y_axis.y - 2.8).abs() < 1e-15);
        assert!((inertia.z_axis.z - 2.8).abs() < 1e-15);
        assert_eq!(inertia_tensor(&[]), DMat3::ZERO);
    }

    #[test]
    fn unit_radii_give_the_equal_mass_moments() {
        let points: Vec<Point> = (0..50)
            .map(|i| Point::new(i as f64 * 0.37, (i as f64).sin(), 1.0 / (1.0 + i as f64)))
            .collect();
        let ones = vec![1.0; points.len()];
        let c = weighted_center_of_mass(&points, &ones);
        assert!((c - center_of_mass(&points)).length() < 1e-13);
        assert!(
            (weighted_radius_of_gyration(&points, &ones) - radius_of_gyration(&points)).abs()
                < 1e-12
        );
        let d = weighted_inertia_tensor(&points, &ones) - inertia_tensor(&points);
        assert!(d.to_cols_array().iter().all(|x| x.abs() < 1e-9));
        // A big and a small sphere: the centre lies 8/9 of the way to the big one.
        let pair = [Point::ZERO, Point::new(3.0, 0.0, 0.0)];
        let c = weighted_center_of_mass(&pair, &[1.0, 2.0]);
        assert!((c.x - 3.0 * 8.0 / 9.0).abs() < 1e-15);
    }

    #[test]
    fn chunked_sums_equal_a_serial_sum_within_one_chunk() {
        let points: Vec<Point> = (0..1000)
            .map(|i| Point::new(i as f64 * 0.37, (i as f64).sin(), 1.0 / (1.0 + i as f64)))
            .collect();
        let serial = points.iter().fold(Point::ZERO, |s, p| s + *p);
        assert_eq!(position_sum(&points), serial);
    }
}
