//! Scalar and vector types used throughout the model, and the random geometric draws of a
//! collision (directions, rotations, impact parameters). Lengths are in units of the monomer
//! radius `r0`.

use rand::{Rng, RngExt};
use std::f64::consts::TAU;

/// The floating-point type of every coordinate and physical quantity.
pub type Real = f64;
/// A position in space, in units of the monomer radius.
pub type Point = glam::DVec3;
/// A displacement or direction, in units of the monomer radius.
pub type Vector = glam::DVec3;
/// A rigid rotation (unit quaternion).
pub type Rotation = glam::DQuat;

/// Distance between the centres of two touching monomers, in units of `r0`.
pub const CONTACT_DISTANCE: Real = 2.0;

/// `v.floor() as i64` for every `v` (saturating, NaN to 0), without the library call that
/// `floor` is on baseline x86-64 (no SSE4.1 `roundsd`): the cell lookups of every query use it,
/// and the call was a sixth of the instructions of cluster-cluster growth. Truncation is
/// exact in `i64` and back (a double of magnitude `>= 2^53` is an integer), so subtracting one
/// where it rounded up gives the floor.
#[inline]
pub fn floor_to_i64(v: Real) -> i64 {
    let t = v as i64;
    t.saturating_sub(i64::from((t as Real) > v))
}

/// A direction drawn uniformly on the unit sphere (Archimedes: `z` uniform in [-1, 1]).
pub fn random_unit_vector<R: Rng + ?Sized>(rng: &mut R) -> Vector {
    let z = 2.0 * rng.random::<Real>() - 1.0;
    let azimuth = TAU * rng.random::<Real>();
    let s = (1.0 - z * z).max(0.0).sqrt();
    Vector::new(s * azimuth.cos(), s * azimuth.sin(), z)
}

/// A direction drawn uniformly on the unit sphere by Marsaglia's rejection method (1972, Ann.
/// Math. Stat. 43, 645): `(u, v)` uniform in the unit disk, `s = u^2 + v^2`, gives
/// `(2 u sqrt(1 - s), 2 v sqrt(1 - s), 1 - 2 s)`. No trigonometric call (a third of the cost
/// of a Brownian step's direction with [`random_unit_vector`]), at 2.55 uniforms on average;
/// the Brownian walks draw their steps and jumps with it.
pub fn random_unit_vector_by_rejection<R: Rng + ?Sized>(rng: &mut R) -> Vector {
    loop {
        let u = 2.0 * rng.random::<Real>() - 1.0;
        let v = 2.0 * rng.random::<Real>() - 1.0;
        let s = u * u + v * v;
        if s < 1.0 {
            let f = 2.0 * (1.0 - s).sqrt();
            return Vector::new(u * f, v * f, 1.0 - 2.0 * s);
        }
    }
}

/// A rotation drawn uniformly from SO(3) (Haar measure), by Shoemake's method of three uniforms
/// (Graphics Gems III, 1992).
pub fn random_rotation<R: Rng + ?Sized>(rng: &mut R) -> Rotation {
    let u1 = rng.random::<Real>();
    let u2 = TAU * rng.random::<Real>();
    let u3 = TAU * rng.random::<Real>();
    let a = (1.0 - u1).sqrt();
    let b = u1.sqrt();
    Rotation::from_xyzw(a * u2.sin(), a * u2.cos(), b * u3.sin(), b * u3.cos()).normalize()
}

/// A point drawn uniformly on a disk of the given radius, as plane coordinates `(x, y)`.
pub fn random_point_in_disk<R: Rng + ?Sized>(rng: &mut R, radius: Real) -> (Real, Real) {
    let r = radius * rng.random::<Real>().sqrt();
    let angle = TAU * rng.random::<Real>();
    (r * angle.cos(), r * angle.sin())
}

/// Where a trajectory along the unit vector `direction` starts, relative to the centre it is
/// aimed at: an impact parameter drawn uniformly over a disk of `disk_radius` normal to the
/// motion, `distance` behind the centre.
pub fn launch_offset<R: Rng + ?Sized>(
    rng: &mut R,
    direction: Vector,
    disk_radius: Real,
    distance: Real,
) -> Vector {
    let (e1, e2) = orthonormal_basis(direction);
    let (x, y) = random_point_in_disk(rng, disk_radius);
    e1 * x + e2 * y - direction * distance
}

/// Two unit vectors that, with `direction` (a unit vector), make a right-handed orthonormal
/// basis. Branch-free construction of Duff et al. (2017), "Building an orthonormal basis,
/// revisited", JCGT 6(1).
pub fn orthonormal_basis(direction: Vector) -> (Vector, Vector) {
    let sign = 1.0_f64.copysign(direction.z);
    let a = -1.0 / (sign + direction.z);
    let b = direction.x * direction.y * a;
    let e1 = Vector::new(
        1.0 + sign * direction.x * direction.x * a,
        sign * b,
        -sign * direction.x,
    );
    let e2 = Vector::new(b, sign + direction.y * direction.y * a, -direction.y);
    (e1, e2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_xoshiro::Xoshiro256PlusPlus;

    #[test]
    fn basis_is_orthonormal_for_many_directions() {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
        for _ in 0..1000 {
            let d = random_unit_vector(&mut rng);
            let (e1, e2) = orthonormal_basis(d);
            assert!((e1.length() - 1.0).abs() < 1e-12);
            assert!((e2.length() - 1.0).abs() < 1e-12);
            assert!(e1.dot(e2).abs() < 1e-12 && e1.dot(d).abs() < 1e-12 && e2.dot(d).abs() < 1e-12);
            assert!((e1.cross(e2) - d).length() < 1e-12);
        }
    }

    #[test]
    fn random_directions_are_isotropic() {
        // Mean of each component of a uniform unit vector is 0 with standard deviation
        // sqrt(1/3)/sqrt(n); mean of each squared component is 1/3 with standard deviation
        // sqrt(4/45)/sqrt(n); the cap x > 1/2 holds a quarter of the directions (Archimedes).
        let n = 200_000;
        let samplers: [fn(&mut Xoshiro256PlusPlus) -> Vector; 2] =
            [random_unit_vector, random_unit_vector_by_rejection];
        for (k, sample) in samplers.iter().enumerate() {
            let mut rng = Xoshiro256PlusPlus::seed_from_u64(2);
            let (mut sum, mut sum_sq, mut cap) = (Vector::ZERO, Vector::ZERO, 0usize);
            for _ in 0..n {
                let d = sample(&mut rng);
                assert!((d.length() - 1.0).abs() < 1e-15, "sampler {k}: {d}");
                sum += d;
                sum_sq += d * d;
                cap += usize::from(d.x > 0.5);
            }
            let mean = sum / n as f64;
            let sigma = (1.0 / 3.0_f64).sqrt() / (n as f64).sqrt();
            assert!(
                mean.abs().max_element() < 5.0 * sigma,
                "sampler {k}: mean {mean}"
            );
            let sigma_sq = (4.0 / 45.0_f64).sqrt() / (n as f64).sqrt();
            let squares = sum_sq / n as f64 - Vector::splat(1.0 / 3.0);
            assert!(
                squares.abs().max_element() < 5.0 * sigma_sq,
                "sampler {k}: {squares}"
            );
            let sigma_cap = (0.25_f64 * 0.75 / n as f64).sqrt();
            assert!(
                (cap as f64 / n as f64 - 0.25).abs() < 5.0 * sigma_cap,
                "sampler {k}"
            );
        }
    }

    #[test]
    fn random_rotations_spread_a_vector_uniformly() {
        // A uniform rotation maps a fixed vector to a uniform direction: <z> = 0, <z^2> = 1/3.
        let n = 200_000;
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(3);
        let (mut sum_z, mut sum_z2) = (0.0, 0.0);
        for _ in 0..n {
            let v = random_rotation(&mut rng) * Vector::X;
            assert!((v.length() - 1.0).abs() < 1e-12);
            sum_z += v.z;
            sum_z2 += v.z * v.z;
        }
        let sqrt_n = (n as f64).sqrt();
        assert!((sum_z / n as f64).abs() < 5.0 * (1.0 / 3.0_f64).sqrt() / sqrt_n);
        assert!((sum_z2 / n as f64 - 1.0 / 3.0).abs() < 5.0 * (4.0 / 45.0_f64).sqrt() / sqrt_n);
    }

    #[test]
    fn disk_points_are_uniform_in_area() {
        // Fraction inside half the radius is 1/4 for a uniform disk.
        let n = 100_000;
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(4);
        let inside = (0..n)
            .filter(|_| {
                let (x, y) = random_point_in_disk(&mut rng, 3.0);
                assert!(x * x + y * y <= 9.0);
                x * x + y * y < 2.25
            })
            .count();
        let fraction = inside as f64 / n as f64;
        let sigma = (0.25_f64 * 0.75 / n as f64).sqrt();
        assert!((fraction - 0.25).abs() < 5.0 * sigma);
    }

    #[test]
    fn floor_to_i64_is_floor_as_i64_everywhere() {
        let mut values = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            -1.0,
            1.0 - 1e-16,
            -1e-300,
            2f64.powi(52) + 0.5,
            -(2f64.powi(52) + 0.5),
            2f64.powi(53),
            2f64.powi(63),
            -(2f64.powi(63)),
            1e300,
            -1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            1e15 + 0.5,
            -1e15 - 0.5,
            9.3e18,
            -9.3e18,
            i64::MIN as f64,
        ];
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        for _ in 0..100_000 {
            let scale = 10f64.powi(rng.random_range(-3..20));
            values.push(rng.random_range(-1.0..1.0) * scale);
        }
        for v in values {
            assert_eq!(floor_to_i64(v), v.floor() as i64, "{v:e}");
        }
    }
}
