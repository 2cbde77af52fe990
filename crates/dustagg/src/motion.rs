//! Thermal motion of colliding bodies (paper `ch2-methods`, `ch2-rot`): relative translational
//! velocity from the Maxwell distribution of the reduced mass, and angular velocities from the
//! thermal distribution of each body's inertia tensor, all at one temperature.
//!
//! Units: lengths in `r0`, masses in monomer masses `m0`, energies in `kT`, so time is in units
//! of `sqrt(m0 r0^2 / kT)`. With energy equipartition only ratios of velocities matter, so the
//! temperature, monomer size and density change the time scale and nothing else: trajectories
//! and aggregates do not depend on them. [`ThermalScale`] converts to physical units for
//! reports (the paper: 300 K, silica monomers of 1 um diameter).

use crate::math::{Point, Real, Rotation, Vector};
use glam::DMat3;
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

/// Constant-velocity translation and constant spin of a projectile relative to a target that
/// spins about its own centre of mass, which stays at the origin. `t = 0` is the moment at
/// which the target's body frame coincides with the lab frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidMotion {
    /// Projectile centre of mass at `t = 0` (lab frame, target centre of mass at the origin).
    pub start: Point,
    /// Velocity of the projectile's centre of mass relative to the target's.
    pub velocity: Vector,
    /// Angular velocity of the target (lab frame).
    pub target_spin: Vector,
    /// Angular velocity of the projectile (lab frame).
    pub projectile_spin: Vector,
}

impl RigidMotion {
    /// Rotation of a body spinning at `spin` after time `t`.
    pub fn rotation(spin: Vector, t: Real) -> Rotation {
        let rate = spin.length();
        if rate == 0.0 || t == 0.0 {
            Rotation::IDENTITY
        } else {
            Rotation::from_axis_angle(spin / rate, rate * t)
        }
    }

    /// Where a projectile point `q` (body coordinates about its centre of mass, as oriented at
    /// `t = 0`) is at time `t`, in the target's body frame.
    pub fn in_target_frame(&self, q: Point, t: Real) -> Point {
        let lab = self.start + self.velocity * t + Self::rotation(self.projectile_spin, t) * q;
        Self::rotation(self.target_spin, t).inverse() * lab
    }

    /// The orientation and offset that take projectile body coordinates to the target frame at
    /// time `t`: `y = rotation * q + offset`.
    pub fn transform(&self, t: Real) -> (Rotation, Point) {
        let to_target = Self::rotation(self.target_spin, t).inverse();
        let rotation = to_target * Self::rotation(self.projectile_spin, t);
        (rotation, to_target * (self.start + self.velocity * t))
    }
}

/// Draws a vector whose components are independent standard normals.
fn standard_normal_vector<R: Rng + ?Sized>(rng: &mut R) -> Vector {
    Vector::new(
        StandardNormal.sample(rng),
        StandardNormal.sample(rng),
        StandardNormal.sample(rng),
    )
}

/// Relative velocity of two bodies of `mass_1` and `mass_2` (in `m0`): Maxwell distribution of
/// the reduced mass `mu`, each component normal with variance `kT / mu` (here `1 / mu`).
pub fn thermal_relative_velocity<R: Rng + ?Sized>(
    rng: &mut R,
    mass_1: Real,
    mass_2: Real,
) -> Vector {
    let reduced = mass_1 * mass_2 / (mass_1 + mass_2);
    standard_normal_vector(rng) / reduced.sqrt()
}

/// Angular velocity of a body with inertia tensor `inertia` (in `m0 r0^2`, lab frame): normal
/// with covariance `kT I^-1`, so that `<omega^T I omega / 2> = 3/2 kT` (equipartition about
/// every principal axis). Drawn as `L z` with `L L^T = I^-1` (Cholesky).
pub fn thermal_angular_velocity<R: Rng + ?Sized>(rng: &mut R, inertia: DMat3) -> Vector {
    let inverse = inertia.inverse();
    cholesky(inverse) * standard_normal_vector(rng)
}

/// A body as thermal motion sees it: mass (monomers) and inertia tensor about its centre of
/// mass (`m0 r0^2`, lab frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThermalBody {
    /// Mass in monomer masses.
    pub mass: Real,
    /// Inertia tensor about the centre of mass.
    pub inertia: DMat3,
}

impl ThermalBody {
    /// The body made of monomers at `members` (not empty).
    pub fn of(members: &[Point]) -> Self {
        Self {
            mass: members.len() as Real,
            inertia: crate::mass::inertia_tensor(members),
        }
    }
}

/// The thermal state of one encounter of two spinning bodies (`ch2-rot`): their relative
/// velocity ([`thermal_relative_velocity`]) and each body's angular velocity
/// ([`thermal_angular_velocity`]). Every spinning collision (CCA, sequential growth, each step
/// of a spinning Brownian walk) draws it here, in this order: velocity, target spin,
/// projectile spin. A single-monomer projectile gets a spin too (a sphere turning about its
/// centre changes nothing), so the number of draws never depends on the body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThermalEncounter {
    /// Velocity of the projectile's centre of mass relative to the target's.
    pub velocity: Vector,
    /// Angular velocity of the target.
    pub target_spin: Vector,
    /// Angular velocity of the projectile.
    pub projectile_spin: Vector,
}

impl ThermalEncounter {
    /// Draws the encounter of `projectile` with `target`.
    pub fn draw<R: Rng + ?Sized>(
        rng: &mut R,
        target: &ThermalBody,
        projectile: &ThermalBody,
    ) -> Self {
        let velocity = thermal_relative_velocity(rng, target.mass, projectile.mass);
        let target_spin = thermal_angular_velocity(rng, target.inertia);
        let projectile_spin = thermal_angular_velocity(rng, projectile.inertia);
        Self {
            velocity,
            target_spin,
            projectile_spin,
        }
    }
}

/// Lower-triangular `L` with `L L^T = a` for a symmetric positive-definite 3x3 matrix.
fn cholesky(a: DMat3) -> DMat3 {
    let m = |i: usize, j: usize| a.col(j)[i];
    let l00 = m(0, 0).sqrt();
    let l10 = m(1, 0) / l00;
    let l20 = m(2, 0) / l00;
    let l11 = (m(1, 1) - l10 * l10).max(0.0).sqrt();
    let l21 = if l11 > 0.0 {
        (m(2, 1) - l20 * l10) / l11
    } else {
        0.0
    };
    let l22 = (m(2, 2) - l20 * l20 - l21 * l21).max(0.0).sqrt();
    DMat3::from_cols(
        Vector::new(l00, l10, l20),
        Vector::new(0.0, l11, l21),
        Vector::new(0.0, 0.0, l22),
    )
}

/// Physical scale of the thermal motion, for reports: `kT` and the monomer mass.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ThermalScale {
    /// Temperature \[K\] (paper: 300).
    pub temperature_k: Real,
    /// Monomer radius \[cm\] (paper: 0.5 um).
    pub monomer_radius_cm: Real,
    /// Material density [g/cm^3] (paper: silica, 2.65).
    pub density_g_cm3: Real,
}

impl Default for ThermalScale {
    fn default() -> Self {
        Self {
            temperature_k: 300.0,
            monomer_radius_cm: 0.5e-4,
            density_g_cm3: 2.65,
        }
    }
}

impl ThermalScale {
    /// Boltzmann constant [erg/K] (CODATA 2018, exact).
    const BOLTZMANN_ERG_K: Real = 1.380649e-16;

    /// Monomer mass \[g\].
    pub fn monomer_mass_g(&self) -> Real {
        4.0 / 3.0 * std::f64::consts::PI * self.monomer_radius_cm.powi(3) * self.density_g_cm3
    }

    /// The unit of velocity `sqrt(kT / m0)` [cm/s].
    pub fn velocity_unit_cm_s(&self) -> Real {
        (Self::BOLTZMANN_ERG_K * self.temperature_k / self.monomer_mass_g()).sqrt()
    }

    /// The unit of time `r0 / sqrt(kT / m0)` \[s\].
    pub fn time_unit_s(&self) -> Real {
        self.monomer_radius_cm / self.velocity_unit_cm_s()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{event_stream, StreamKind};

    #[test]
    fn relative_speed_follows_maxwell() {
        // |v|^2 mu is chi-squared with 3 degrees of freedom: mean 3, variance 6.
        let mut rng = event_stream(1, StreamKind::Analysis, 7);
        let (m1, m2) = (10.0, 30.0);
        let mu = m1 * m2 / (m1 + m2);
        let n = 200_000;
        let values: Vec<f64> = (0..n)
            .map(|_| thermal_relative_velocity(&mut rng, m1, m2).length_squared() * mu)
            .collect();
        let mean = values.iter().sum::<f64>() / n as f64;
        assert!(
            (mean - 3.0).abs() < 5.0 * (6.0 / n as f64).sqrt(),
            "mean {mean}"
        );
        // Fraction of kinetic energies E/kT = |v|^2 mu / 2 below 1.5: chi2_3 CDF at 3 = 0.60837.
        let below = values.iter().filter(|&&x| x < 3.0).count() as f64 / n as f64;
        assert!(
            (below - 0.608_375).abs() < 5.0 * (0.25 / n as f64).sqrt(),
            "fraction {below}"
        );
    }

    #[test]
    fn rotational_energy_is_equipartitioned() {
        let inertia = DMat3::from_cols(
            Vector::new(5.0, 1.0, 0.5),
            Vector::new(1.0, 8.0, -0.3),
            Vector::new(0.5, -0.3, 3.0),
        );
        let mut rng = event_stream(2, StreamKind::Analysis, 7);
        let n = 200_000;
        let mut sum = 0.0;
        let mut sum_sq = 0.0;
        for _ in 0..n {
            let w = thermal_angular_velocity(&mut rng, inertia);
            let energy = 0.5 * w.dot(inertia * w);
            sum += energy;
            sum_sq += energy * energy;
        }
        let mean = sum / n as f64;
        let sd = (sum_sq / n as f64 - mean * mean).sqrt();
        assert!(
            (mean - 1.5).abs() < 5.0 * sd / (n as f64).sqrt(),
            "mean rotational energy {mean} kT"
        );
    }

    #[test]
    fn motion_starts_where_it_says() {
        let motion = RigidMotion {
            start: Point::new(10.0, 0.0, 0.0),
            velocity: Vector::new(-1.0, 0.0, 0.0),
            target_spin: Vector::new(0.0, 0.0, 0.3),
            projectile_spin: Vector::new(0.1, 0.2, 0.0),
        };
        let q = Point::new(0.0, 1.0, 0.0);
        assert!((motion.in_target_frame(q, 0.0) - Point::new(10.0, 1.0, 0.0)).length() < 1e-12);
        let (rotation, offset) = motion.transform(2.5);
        assert!((rotation * q + offset - motion.in_target_frame(q, 2.5)).length() < 1e-12);
        // Distance from the target's centre is frame-independent.
        let lab = motion.start
            + motion.velocity * 2.5
            + RigidMotion::rotation(motion.projectile_spin, 2.5) * q;
        assert!((motion.in_target_frame(q, 2.5).length() - lab.length()).abs() < 1e-12);
        assert!(ThermalScale::default().velocity_unit_cm_s() > 0.0);
    }
}
