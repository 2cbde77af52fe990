//! Impact energy against the restructuring threshold `E = 5 E_roll` (eq. `Erol`, Fig. `rel-vel`).
//!
//! The paper leaves two quantities of eq. `Erol` unstated, and both are fields here:
//! - the critical rolling displacement `xi_crit`: default 8 Angstrom (Dominik & Tielens 1997),
//!   alternative 32 Angstrom (Heim et al. 1999), see [`super::constants`];
//! - the reduced radius `R` of two monomers in contact: default `R = r0 r0 / (r0 + r0) = r0/2`
//!   (Dominik & Tielens 1997 define the reduced radius `R = r1 r2 / (r1 + r2)` of the contact).
//!
//! The impact energy is the kinetic energy in the centre-of-mass frame, `E = mu dv^2 / 2` with
//! `mu = m_p m_t / (m_p + m_t)` and `dv` the quadrature sum of Brownian and turbulent velocities.

use super::constants::{
    CRITICAL_ROLLING_DISPLACEMENT_DT97_CM, RESTRUCTURING_THRESHOLD_IN_ROLLING_ENERGIES,
};
use super::drag::{MonomerMaterial, ParticleModel};
use super::nebula::Nebula;
use super::velocity::VelocityModel;
use super::{require_positive, DiskError};

/// Everything eq. `Erol` and the impact energy need besides the gas.
#[derive(Debug, Clone)]
pub struct RestructuringModel {
    /// Aggregates of targets and projectiles (monomer size, bulk density, area law).
    pub particles: ParticleModel,
    /// Relative velocities.
    pub velocity: VelocityModel,
    /// Surface energy `gamma` of the contacts [erg/cm^2].
    pub surface_energy_erg_cm2: f64,
    /// Critical rolling displacement `xi_crit` \[cm\].
    pub critical_displacement_cm: f64,
    /// Reduced radius of a contact in units of `r0` (`0.5` for two equal monomers).
    pub reduced_radius_in_r0: f64,
    /// Threshold in units of `E_roll` (5, after Dominik & Tielens 1997).
    pub threshold_in_rolling_energies: f64,
}

/// Where, for one target, the impact energy crosses the threshold.
#[derive(Debug, Clone, PartialEq)]
pub struct ThresholdPoint {
    /// Target mass in monomers.
    pub n_target: f64,
    /// Largest `E / E_threshold` over projectiles of 1 to `n_target` monomers.
    pub max_energy_ratio: f64,
    /// Projectile mass \[monomers\] at which that largest ratio is reached.
    pub n_projectile_at_max: f64,
    /// Projectile masses \[monomers\] at which `E = E_threshold`, with `true` where the energy
    /// grows with the projectile mass there (it decreases towards smaller projectiles).
    pub crossings: Vec<(f64, bool)>,
}

/// The threshold line of Fig. `rel-vel` for one material and monomer size.
#[derive(Debug, Clone, PartialEq)]
pub struct ThresholdCurve {
    /// One point per target mass.
    pub points: Vec<ThresholdPoint>,
}

impl RestructuringModel {
    /// PCA aggregates (`phi = 0.15`) of monomers of `material` and radius `r0_cm`, with the
    /// default `xi_crit` (8 Angstrom), `R = r0/2` and the `5 E_roll` threshold.
    pub fn paper(material: MonomerMaterial, r0_cm: f64) -> Result<Self, DiskError> {
        let particles = ParticleModel::new(
            r0_cm,
            material.rho_bulk_g_cm3,
            super::drag::ProjectedArea::FillingFactor(super::constants::PCA_FILLING_FACTOR),
        )?;
        Ok(Self {
            particles,
            velocity: VelocityModel::default(),
            surface_energy_erg_cm2: require_positive(
                "surface_energy_erg_cm2",
                material.surface_energy_erg_cm2,
            )?,
            critical_displacement_cm: CRITICAL_ROLLING_DISPLACEMENT_DT97_CM,
            reduced_radius_in_r0: 0.5,
            threshold_in_rolling_energies: RESTRUCTURING_THRESHOLD_IN_ROLLING_ENERGIES,
        })
    }

    /// Checks the parameters of eq. `Erol`.
    pub fn validate(&self) -> Result<(), DiskError> {
        require_positive("surface_energy_erg_cm2", self.surface_energy_erg_cm2)?;
        require_positive("critical_displacement_cm", self.critical_displacement_cm)?;
        require_positive("reduced_radius_in_r0", self.reduced_radius_in_r0)?;
        require_positive(
            "threshold_in_rolling_energies",
            self.threshold_in_rolling_energies,
        )?;
        Ok(())
    }

    /// Rolling energy `E_roll = 6 pi^2 gamma R xi_crit` \[erg\] (eq. `Erol`).
    pub fn rolling_energy_erg(&self) -> f64 {
        6.0 * std::f64::consts::PI.powi(2)
            * self.surface_energy_erg_cm2
            * self.reduced_radius_in_r0
            * self.particles.r0_cm
            * self.critical_displacement_cm
    }

    /// Threshold energy `5 E_roll` \[erg\].
    pub fn threshold_energy_erg(&self) -> f64 {
        self.threshold_in_rolling_energies * self.rolling_energy_erg()
    }

    /// Impact energy `mu dv^2 / 2` \[erg\] of aggregates of `n_projectile` and `n_target`
    /// monomers.
    pub fn impact_energy_erg(&self, nebula: &Nebula, n_projectile: f64, n_target: f64) -> f64 {
        let velocity =
            self.velocity
                .relative_velocity(nebula, &self.particles, n_projectile, n_target);
        let [m1, m2] = velocity.mass_g;
        0.5 * m1 * m2 / (m1 + m2) * velocity.total_cm_s.powi(2)
    }

    /// `E / (5 E_roll)`.
    pub fn energy_ratio(&self, nebula: &Nebula, n_projectile: f64, n_target: f64) -> f64 {
        self.impact_energy_erg(nebula, n_projectile, n_target) / self.threshold_energy_erg()
    }

    /// The threshold point of one target, scanning projectiles of 1 to `n_target` monomers at
    /// `points_per_decade` and refining crossings (bisection) and the maximum (golden section)
    /// in `log N_p`.
    pub fn threshold_point(
        &self,
        nebula: &Nebula,
        n_target: f64,
        points_per_decade: usize,
    ) -> ThresholdPoint {
        let ratio = |log_n: f64| self.energy_ratio(nebula, log_n.exp(), n_target) - 1.0;
        let log_end = n_target.max(1.0).ln();
        let intervals = ((log_end / std::f64::consts::LN_10) * points_per_decade.max(1) as f64)
            .ceil()
            .max(1.0) as usize;
        let grid: Vec<f64> = (0..=intervals)
            .map(|i| log_end * i as f64 / intervals as f64)
            .collect();
        let values: Vec<f64> = grid.iter().map(|&x| ratio(x)).collect();
        let mut crossings = Vec::new();
        for i in 0..intervals {
            if (values[i] < 0.0) != (values[i + 1] < 0.0) {
                let root = bisect(&ratio, grid[i], grid[i + 1]);
                crossings.push((root.exp(), values[i + 1] > values[i]));
            }
        }
        let best = (0..=intervals)
            .max_by(|&a, &b| values[a].total_cmp(&values[b]))
            .unwrap_or(0);
        let low = grid[best.saturating_sub(1)];
        let high = grid[(best + 1).min(intervals)];
        let log_at_max = golden_maximum(&ratio, low, high);
        let refined = ratio(log_at_max);
        let (log_at_max, max_value) = if refined >= values[best] {
            (log_at_max, refined)
        } else {
            (grid[best], values[best])
        };
        ThresholdPoint {
            n_target,
            max_energy_ratio: max_value + 1.0,
            n_projectile_at_max: log_at_max.exp(),
            crossings,
        }
    }

    /// The threshold line over `targets`.
    pub fn threshold_curve(
        &self,
        nebula: &Nebula,
        targets: &[f64],
        points_per_decade: usize,
    ) -> ThresholdCurve {
        ThresholdCurve {
            points: targets
                .iter()
                .map(|&n| self.threshold_point(nebula, n, points_per_decade))
                .collect(),
        }
    }

    /// The smallest target \[monomers\] below `n_max` that some projectile no heavier than itself
    /// can restructure (`max E >= 5 E_roll`), or `None`: "can grow to about N_t before any
    /// restructuring can occur".
    pub fn onset_target(&self, nebula: &Nebula, n_max: f64) -> Option<f64> {
        let exceeds = |log_n: f64| {
            self.threshold_point(nebula, log_n.exp(), 40)
                .max_energy_ratio
                - 1.0
        };
        first_crossing(&exceeds, 2.0_f64.ln(), n_max.ln(), 10).map(f64::exp)
    }

    /// The smallest target [monomers, at least `n_projectile`] below `n_max` that a projectile
    /// of `n_projectile` monomers restructures, or `None`.
    pub fn target_restructured_by(
        &self,
        nebula: &Nebula,
        n_projectile: f64,
        n_max: f64,
    ) -> Option<f64> {
        let exceeds = |log_n: f64| self.energy_ratio(nebula, n_projectile, log_n.exp()) - 1.0;
        first_crossing(&exceeds, n_projectile.ln(), n_max.ln(), 20).map(f64::exp)
    }
}

/// The first `x` in `[low, high]` where `f` turns non-negative, scanning `per_decade` points
/// per decade of `exp(x)` and bisecting; `low` itself if `f(low) >= 0`.
fn first_crossing(f: &impl Fn(f64) -> f64, low: f64, high: f64, per_decade: usize) -> Option<f64> {
    if high <= low {
        return None;
    }
    if f(low) >= 0.0 {
        return Some(low);
    }
    let steps = (((high - low) / std::f64::consts::LN_10) * per_decade as f64)
        .ceil()
        .max(1.0) as usize;
    let mut previous = low;
    for i in 1..=steps {
        let x = low + (high - low) * i as f64 / steps as f64;
        if f(x) >= 0.0 {
            return Some(bisect(f, previous, x));
        }
        previous = x;
    }
    None
}

/// A root of `f` in `[low, high]`, where `f` changes sign.
fn bisect(f: &impl Fn(f64) -> f64, mut low: f64, mut high: f64) -> f64 {
    let low_negative = f(low) < 0.0;
    for _ in 0..80 {
        let middle = 0.5 * (low + high);
        if (f(middle) < 0.0) == low_negative {
            low = middle;
        } else {
            high = middle;
        }
    }
    0.5 * (low + high)
}

/// The maximum of a unimodal `f` on `[low, high]` (golden-section search).
fn golden_maximum(f: &impl Fn(f64) -> f64, mut low: f64, mut high: f64) -> f64 {
    let inverse_phi = (5.0_f64.sqrt() - 1.0) / 2.0;
    let mut a = high - inverse_phi * (high - low);
    let mut b = low + inverse_phi * (high - low);
    let (mut fa, mut fb) = (f(a), f(b));
    for _ in 0..60 {
        if fa < fb {
            low = a;
            a = b;
            fa = fb;
            b = low + inverse_phi * (high - low);
            fb = f(b);
        } else {
            high = b;
            b = a;
            fb = fa;
            a = high - inverse_phi * (high - low);
            fa = f(a);
        }
    }
    0.5 * (low + high)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::disk::constants::MICROMETRE_CM;
    use crate::disk::nebula::TablePreset;

    #[test]
    fn rolling_energy_follows_eq_erol() {
        let model = RestructuringModel::paper(MonomerMaterial::silicate(), MICROMETRE_CM).unwrap();
        // 6 pi^2 * 25 erg/cm^2 * 0.5e-4 cm * 8e-8 cm.
        let expected = 6.0 * std::f64::consts::PI.powi(2) * 25.0 * 0.5e-4 * 8e-8;
        assert!((model.rolling_energy_erg() / expected - 1.0).abs() < 1e-14);
        assert!((model.threshold_energy_erg() / (5.0 * expected) - 1.0).abs() < 1e-14);
    }

    #[test]
    fn crossings_bracket_the_threshold() {
        let model =
            RestructuringModel::paper(MonomerMaterial::silicate(), 0.5 * MICROMETRE_CM).unwrap();
        let nebula = TablePreset::OneAu.nebula();
        let point = model.threshold_point(&nebula, 1e7, 20);
        assert!(point.max_energy_ratio > 1.0);
        assert!(!point.crossings.is_empty());
        for &(n, _) in &point.crossings {
            let ratio = model.energy_ratio(&nebula, n, 1e7);
            assert!((ratio - 1.0).abs() < 1e-9, "ratio {ratio} at N_p = {n}");
        }
    }

    #[test]
    fn helpers_find_what_they_promise() {
        let f = |x: f64| x - 2.0;
        assert!((bisect(&f, 0.0, 5.0) - 2.0).abs() < 1e-12);
        let g = |x: f64| -(x - 1.5).powi(2);
        assert!((golden_maximum(&g, 0.0, 4.0) - 1.5).abs() < 1e-8);
        let crossing = first_crossing(&f, 0.0, 10.0, 10).unwrap();
        assert!((crossing - 2.0).abs() < 1e-12);
        assert!(first_crossing(&f, 0.0, 1.0, 10).is_none());
    }
}
