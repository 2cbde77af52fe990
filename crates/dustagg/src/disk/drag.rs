//! Aggregates in the gas: mass, projected area, stopping time (eq. `tau-f`) and Stokes number.

use std::fmt;
use std::sync::Arc;

use super::constants::{
    ICE_SURFACE_ENERGY_ERG_CM2, MICROMETRE_CM, PCA_FILLING_FACTOR, SILICATE_DENSITY_G_CM3,
    SILICATE_SURFACE_ENERGY_ERG_CM2, STOKES_REGIME_RADIUS_IN_MEAN_FREE_PATHS,
};
use super::nebula::Nebula;
use super::{require_positive, DiskError};

/// The material of the monomers: what sets their mass and what sets their rolling energy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MonomerMaterial {
    /// Bulk density of a monomer [g/cm^3].
    pub rho_bulk_g_cm3: f64,
    /// Surface energy of the contacts [erg/cm^2].
    pub surface_energy_erg_cm2: f64,
}

impl MonomerMaterial {
    /// Silicate: 2.65 g/cm^3, 25 erg/cm^2 (paper `ch2-relevance`).
    pub fn silicate() -> Self {
        Self {
            rho_bulk_g_cm3: SILICATE_DENSITY_G_CM3,
            surface_energy_erg_cm2: SILICATE_SURFACE_ENERGY_ERG_CM2,
        }
    }

    /// Ice-coated silicate: the mass of silicate (2.65 g/cm^3), the contacts of ice
    /// (370 erg/cm^2) (paper `ch2-relevance`).
    pub fn ice_coated_silicate() -> Self {
        Self {
            rho_bulk_g_cm3: SILICATE_DENSITY_G_CM3,
            surface_energy_erg_cm2: ICE_SURFACE_ENERGY_ERG_CM2,
        }
    }
}

/// How the projected (drag and collision) area of an aggregate of `N` monomers is obtained.
#[derive(Clone)]
pub enum ProjectedArea {
    /// `sigma = pi (N/phi)^(2/3) r0^2` for a filling factor `phi` (the relation the paper gives,
    /// commented out, under eq. `mdot`): the aggregate is the sphere of radius
    /// `r0 (N/phi)^(1/3)`, the outer radius that eq. `ff` gives.
    FillingFactor(f64),
    /// A measured area: the function returns `sigma / r0^2` for a (real-valued) `N`, e.g. an
    /// interpolation of the averaged projected areas of grown aggregates.
    Measured(Arc<dyn Fn(f64) -> f64 + Send + Sync>),
}

impl fmt::Debug for ProjectedArea {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::FillingFactor(phi) => write!(formatter, "FillingFactor({phi})"),
            Self::Measured(_) => write!(formatter, "Measured(..)"),
        }
    }
}

/// Drag regime of a particle of radius `a` in gas of mean free path `lambda`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DragRegime {
    /// `a <= 9/4 lambda`: free molecular flow, eq. `tau-f`.
    Epstein,
    /// `a > 9/4 lambda`: Stokes drag `F = 6 pi rho_g nu_m a v`, with the paper's molecular
    /// viscosity `nu_m = c_s lambda / 2`.
    Stokes,
}

impl DragRegime {
    /// Lower-case name, for tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::Epstein => "epstein",
            Self::Stokes => "stokes",
        }
    }
}

/// Aggregates of `N` identical monomers: size of the monomers, their material and the area law.
#[derive(Debug, Clone)]
pub struct ParticleModel {
    /// Monomer radius `r0` \[cm\].
    pub r0_cm: f64,
    /// Bulk density of a monomer [g/cm^3].
    pub rho_bulk_g_cm3: f64,
    /// Projected area law.
    pub area: ProjectedArea,
}

impl ParticleModel {
    /// PCA aggregates (`phi = 0.15`) of silicate monomers of radius `r0_um` micrometres, the
    /// assumption of the paper's Fig. `rel-vel`.
    pub fn pca_silicate(r0_um: f64) -> Result<Self, DiskError> {
        Self::new(
            r0_um * MICROMETRE_CM,
            SILICATE_DENSITY_G_CM3,
            ProjectedArea::FillingFactor(PCA_FILLING_FACTOR),
        )
    }

    /// A checked model.
    pub fn new(r0_cm: f64, rho_bulk_g_cm3: f64, area: ProjectedArea) -> Result<Self, DiskError> {
        require_positive("r0_cm", r0_cm)?;
        require_positive("rho_bulk_g_cm3", rho_bulk_g_cm3)?;
        if let ProjectedArea::FillingFactor(phi) = area {
            require_positive("filling_factor", phi)?;
            if phi > 1.0 {
                return Err(DiskError::OutOfRange {
                    name: "filling_factor",
                    value: phi,
                    range: "(0, 1]",
                });
            }
        }
        Ok(Self {
            r0_cm,
            rho_bulk_g_cm3,
            area,
        })
    }

    /// Mass of one monomer `4/3 pi r0^3 rho_0` \[g\].
    pub fn monomer_mass_g(&self) -> f64 {
        4.0 / 3.0 * std::f64::consts::PI * self.r0_cm.powi(3) * self.rho_bulk_g_cm3
    }

    /// Mass of an aggregate of `n` monomers \[g\].
    pub fn mass_g(&self, n: f64) -> f64 {
        n * self.monomer_mass_g()
    }

    /// Projected area `sigma` of an aggregate of `n` monomers [cm^2].
    pub fn area_cm2(&self, n: f64) -> f64 {
        let in_r0_squared = match &self.area {
            ProjectedArea::FillingFactor(phi) => std::f64::consts::PI * (n / phi).powf(2.0 / 3.0),
            ProjectedArea::Measured(area) => area(n),
        };
        in_r0_squared * self.r0_cm * self.r0_cm
    }

    /// Radius of the sphere of the same projected area, `sqrt(sigma / pi)` \[cm\]; for
    /// [`ProjectedArea::FillingFactor`] the outer radius `r0 (N/phi)^(1/3)`.
    pub fn radius_cm(&self, n: f64) -> f64 {
        (self.area_cm2(n) / std::f64::consts::PI).sqrt()
    }

    /// Drag regime in `nebula`.
    pub fn drag_regime(&self, n: f64, nebula: &Nebula) -> DragRegime {
        if self.radius_cm(n) > STOKES_REGIME_RADIUS_IN_MEAN_FREE_PATHS * nebula.mean_free_path_cm {
            DragRegime::Stokes
        } else {
            DragRegime::Epstein
        }
    }

    /// Stopping (friction) time `tau_f` \[s\].
    ///
    /// Epstein: `tau_f = 3 m / (4 c_s rho_g sigma)` (eq. `tau-f`, as Ormel & Cuzzi 2007 eq. 1).
    /// Stokes: `tau_f = m / (6 pi rho_g nu_m a)` with `nu_m = c_s lambda / 2` and `a` from
    /// [`Self::radius_cm`]; the two agree at the switch `a = 9/4 lambda`, so `tau_f` is
    /// continuous in `N`.
    pub fn stopping_time_s(&self, n: f64, nebula: &Nebula) -> f64 {
        let mass_g = self.mass_g(n);
        match self.drag_regime(n, nebula) {
            DragRegime::Epstein => {
                3.0 * mass_g
                    / (4.0 * nebula.sound_speed_cm_s * nebula.rho_gas_g_cm3 * self.area_cm2(n))
            }
            DragRegime::Stokes => {
                mass_g
                    / (6.0
                        * std::f64::consts::PI
                        * nebula.rho_gas_g_cm3
                        * nebula.molecular_viscosity_cm2_s()
                        * self.radius_cm(n))
            }
        }
    }

    /// Stokes number `St = tau_f / tau_L`.
    pub fn stokes_number(&self, n: f64, nebula: &Nebula) -> f64 {
        self.stopping_time_s(n, nebula) / nebula.large_eddy_time_s
    }

    /// Number of monomers at which the stopping time equals `time_s`, in the Epstein regime
    /// with [`ProjectedArea::FillingFactor`] (`tau_f ~ N^(1/3)`); `None` for a measured area.
    pub fn monomers_for_stopping_time(&self, time_s: f64, nebula: &Nebula) -> Option<f64> {
        match self.area {
            ProjectedArea::FillingFactor(_) => {
                let one = self.stopping_time_s(1.0, nebula);
                Some((time_s / one).powi(3))
            }
            ProjectedArea::Measured(_) => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::disk::nebula::TablePreset;

    #[test]
    fn compact_sphere_has_the_textbook_epstein_time() {
        // phi = 1, N = 1: a solid sphere, tau_f = rho_0 a / (rho_g c_s).
        let model = ParticleModel::new(1e-4, 3.0, ProjectedArea::FillingFactor(1.0)).unwrap();
        let nebula = TablePreset::OneAu.nebula();
        let expected = 3.0 * 1e-4 / (nebula.rho_gas_g_cm3 * nebula.sound_speed_cm_s);
        let got = model.stopping_time_s(1.0, &nebula);
        assert!((got / expected - 1.0).abs() < 1e-12);
    }

    #[test]
    fn stopping_time_is_continuous_at_the_stokes_switch() {
        let nebula = TablePreset::OneAu.nebula();
        let model = ParticleModel::new(1.0, 1.0, ProjectedArea::FillingFactor(1.0)).unwrap();
        // Radius a = N^(1/3) cm; the switch is at a = 9/4 * 6.9 cm.
        let a_switch = 2.25 * nebula.mean_free_path_cm;
        let n_switch = a_switch.powi(3);
        let below = model.stopping_time_s(n_switch * (1.0 - 1e-9), &nebula);
        let above = model.stopping_time_s(n_switch * (1.0 + 1e-9), &nebula);
        assert_eq!(
            model.drag_regime(n_switch * 0.99, &nebula),
            DragRegime::Epstein
        );
        assert_eq!(
            model.drag_regime(n_switch * 1.01, &nebula),
            DragRegime::Stokes
        );
        assert!((above / below - 1.0).abs() < 1e-6, "{below} vs {above}");
    }

    #[test]
    fn measured_area_is_used() {
        let measured = ProjectedArea::Measured(Arc::new(|n: f64| 2.0 * n));
        let model = ParticleModel::new(1e-4, 2.65, measured).unwrap();
        assert!((model.area_cm2(10.0) - 20.0e-8).abs() < 1e-20);
    }

    #[test]
    fn bad_filling_factor_is_named() {
        let error = ParticleModel::new(1e-4, 2.65, ProjectedArea::FillingFactor(1.5)).unwrap_err();
        assert!(error.to_string().contains("filling_factor"));
    }
}
