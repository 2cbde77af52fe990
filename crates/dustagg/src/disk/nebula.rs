//! The gas of the nebula: density, sound speed, mean free path, Kepler time, turbulence
//! (paper Table `mdot-model`; eqs. `nu-T`, `tau-s`).
//!
//! Two sources: the paper's Table `mdot-model` columns at 1 AU and 10 AU ([`TablePreset`]), and a
//! power-law minimum-mass solar nebula computed from first principles at any radius
//! ([`PowerLawDisk`]). Either gives a [`Nebula`], whose derived quantities (viscosities,
//! Reynolds number, smallest-eddy time, gas velocity) follow from the paper's equations.

use super::constants::{
    ASTRONOMICAL_UNIT_CM, BOLTZMANN_ERG_PER_K, CAPTION_DISK_MASS_MSUN,
    CAPTION_DISK_OUTER_RADIUS_AU, CAPTION_SURFACE_DENSITY_SLOPE, GRAVITATIONAL_CONSTANT_CGS,
    H2_CROSS_SECTION_CM2, HAYASHI_SURFACE_DENSITY_1AU_G_CM2, HAYASHI_SURFACE_DENSITY_SLOPE,
    HYDROGEN_MASS_G, MEAN_MOLECULAR_WEIGHT, MMSN_TEMPERATURE_1AU_K, MMSN_TEMPERATURE_SLOPE,
    PAPER_ALPHA, SOLAR_MASS_G, YEAR_S,
};
use super::{require_positive, DiskError};

/// Where the Reynolds number of the turbulence comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ReynoldsSource {
    /// `Re = nu_T / nu_m` with `nu_T = alpha c_s^2 / Omega` (eq. `nu-T`) and the molecular
    /// viscosity `nu_m = c_s lambda / 2` (paper, after Cuzzi et al. 1993). The default.
    Viscosity,
    /// `Re = (tau_L / tau_s)^2 (alpha / alpha_table)`: anchored on a published smallest-eddy
    /// time `tau_s` (eq. `tau-s` inverted) obtained with `alpha_table`, and scaled like eq. `nu-T`
    /// (`Re ~ alpha`) when alpha changes. Used to follow the paper's Table `mdot-model` value of
    /// `tau_s`, which is ten times the value its own other columns give (see [`TablePreset`]).
    SmallestEddyTime {
        /// The published smallest-eddy turnover time \[s\].
        tau_s_s: f64,
        /// The alpha with which it was published.
        alpha_table: f64,
    },
}

/// The gas at one place in the disk. Primary quantities are fields; everything else is
/// derived by the paper's equations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nebula {
    /// Gas temperature `T` \[K\].
    pub temperature_k: f64,
    /// Isothermal sound speed `c_s` [cm/s].
    pub sound_speed_cm_s: f64,
    /// Gas mass density `rho_g` [g/cm^3].
    pub rho_gas_g_cm3: f64,
    /// Mean free path of the gas molecules `lambda` \[cm\].
    pub mean_free_path_cm: f64,
    /// Large-eddy overturn time `tau_L = 1/Omega` \[s\].
    pub large_eddy_time_s: f64,
    /// Turbulence strength `alpha` (Shakura & Sunyaev 1973).
    pub alpha: f64,
    /// How the Reynolds number is obtained.
    pub reynolds_source: ReynoldsSource,
}

impl Nebula {
    /// Gas of temperature `temperature_k` and density `rho_gas_g_cm3` (the disk's molecular
    /// mixture: mean molecular weight 2.34, H2 cross-section), with the sound speed and the
    /// molecular mean free path that follow: all the drag law needs. The turbulence fields are
    /// those of 1 AU (one year / 2 pi, the paper's alpha); drag does not use them.
    pub fn still_gas(temperature_k: f64, rho_gas_g_cm3: f64) -> Result<Self, DiskError> {
        require_positive("temperature_k", temperature_k)?;
        require_positive("gas_density_g_cm3", rho_gas_g_cm3)?;
        let molecule_mass_g = MEAN_MOLECULAR_WEIGHT * HYDROGEN_MASS_G;
        let nebula = Self {
            temperature_k,
            sound_speed_cm_s: (BOLTZMANN_ERG_PER_K * temperature_k / molecule_mass_g).sqrt(),
            rho_gas_g_cm3,
            mean_free_path_cm: molecule_mass_g / (rho_gas_g_cm3 * H2_CROSS_SECTION_CM2),
            large_eddy_time_s: YEAR_S / (2.0 * std::f64::consts::PI),
            alpha: PAPER_ALPHA,
            reynolds_source: ReynoldsSource::Viscosity,
        };
        nebula.validate()?;
        Ok(nebula)
    }

    /// Checks every field (positive and finite; `alpha <= 1`).
    pub fn validate(&self) -> Result<(), DiskError> {
        require_positive("temperature_k", self.temperature_k)?;
        require_positive("sound_speed_cm_s", self.sound_speed_cm_s)?;
        require_positive("rho_gas_g_cm3", self.rho_gas_g_cm3)?;
        require_positive("mean_free_path_cm", self.mean_free_path_cm)?;
        require_positive("large_eddy_time_s", self.large_eddy_time_s)?;
        require_positive("alpha", self.alpha)?;
        if self.alpha > 1.0 {
            return Err(DiskError::OutOfRange {
                name: "alpha",
                value: self.alpha,
                range: "(0, 1]",
            });
        }
        if let ReynoldsSource::SmallestEddyTime {
            tau_s_s,
            alpha_table,
        } = self.reynolds_source
        {
            require_positive("tau_s_s", tau_s_s)?;
            require_positive("alpha_table", alpha_table)?;
        }
        if self.reynolds_number() <= 1.0 {
            return Err(DiskError::OutOfRange {
                name: "reynolds_number",
                value: self.reynolds_number(),
                range: "(1, inf): the turbulence needs an inertial range",
            });
        }
        Ok(())
    }

    /// The same gas with another turbulence strength.
    pub fn with_alpha(mut self, alpha: f64) -> Result<Self, DiskError> {
        self.alpha = alpha;
        self.validate()?;
        Ok(self)
    }

    /// Kepler frequency `Omega = 1 / tau_L` [1/s].
    pub fn kepler_frequency_s(&self) -> f64 {
        1.0 / self.large_eddy_time_s
    }

    /// Gas scale height `H_g = c_s / Omega` \[cm\].
    pub fn scale_height_cm(&self) -> f64 {
        self.sound_speed_cm_s * self.large_eddy_time_s
    }

    /// Turbulent viscosity `nu_T = alpha c_s H_g = alpha c_s^2 / Omega` [cm^2/s] (eq. `nu-T`).
    pub fn turbulent_viscosity_cm2_s(&self) -> f64 {
        self.alpha * self.sound_speed_cm_s * self.scale_height_cm()
    }

    /// Molecular viscosity `nu_m = c_s lambda / 2` [cm^2/s] (paper, after Cuzzi et al. 1993).
    pub fn molecular_viscosity_cm2_s(&self) -> f64 {
        0.5 * self.sound_speed_cm_s * self.mean_free_path_cm
    }

    /// Reynolds number `Re` of the turbulence (see [`ReynoldsSource`]).
    pub fn reynolds_number(&self) -> f64 {
        match self.reynolds_source {
            ReynoldsSource::Viscosity => {
                self.turbulent_viscosity_cm2_s() / self.molecular_viscosity_cm2_s()
            }
            ReynoldsSource::SmallestEddyTime {
                tau_s_s,
                alpha_table,
            } => (self.large_eddy_time_s / tau_s_s).powi(2) * self.alpha / alpha_table,
        }
    }

    /// Smallest-eddy (Kolmogorov) turnover time `tau_s = Re^(-1/2) tau_L` \[s\] (eq. `tau-s`).
    pub fn smallest_eddy_time_s(&self) -> f64 {
        self.large_eddy_time_s / self.reynolds_number().sqrt()
    }

    /// Mean turbulent gas velocity `v_g = (3/2)^(1/2) alpha^(1/2) c_s` [cm/s] (paper, after
    /// Cuzzi & Hogan 2003 and Ormel et al. 2008).
    pub fn gas_velocity_cm_s(&self) -> f64 {
        (1.5 * self.alpha).sqrt() * self.sound_speed_cm_s
    }
}

/// The two columns of the paper's Table `mdot-model`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TablePreset {
    /// The 1 AU column.
    OneAu,
    /// The 10 AU column.
    TenAu,
}

/// The values of one column of Table `mdot-model`, as published (cgs; `tau_L` converted from
/// years with the Julian year).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableValues {
    /// Radius \[AU\].
    pub r_au: f64,
    /// Gas density [g/cm^3].
    pub rho_gas_g_cm3: f64,
    /// Sound speed [cm/s].
    pub sound_speed_cm_s: f64,
    /// Mean free path \[cm\].
    pub mean_free_path_cm: f64,
    /// Temperature \[K\].
    pub temperature_k: f64,
    /// Large-eddy overturn time `tau_L = 1/Omega` \[s\].
    pub large_eddy_time_s: f64,
    /// Turbulence strength.
    pub alpha: f64,
    /// Smallest-eddy turnover time \[s\].
    pub smallest_eddy_time_s: f64,
}

impl TablePreset {
    /// The preset at `au` AU: 1 or 10.
    pub fn from_au(au: f64) -> Result<Self, DiskError> {
        if au == 1.0 {
            Ok(Self::OneAu)
        } else if au == 10.0 {
            Ok(Self::TenAu)
        } else {
            Err(DiskError::NoPreset { au })
        }
    }

    /// The published column.
    pub fn values(self) -> TableValues {
        match self {
            Self::OneAu => TableValues {
                r_au: 1.0,
                rho_gas_g_cm3: 28.0e-11,
                sound_speed_cm_s: 10.0e4,
                mean_free_path_cm: 6.9,
                temperature_k: 280.0,
                large_eddy_time_s: 0.16 * YEAR_S,
                alpha: PAPER_ALPHA,
                smallest_eddy_time_s: 1.3e3,
            },
            Self::TenAu => TableValues {
                r_au: 10.0,
                rho_gas_g_cm3: 0.16e-11,
                sound_speed_cm_s: 5.6e4,
                mean_free_path_cm: 1230.0,
                temperature_k: 89.0,
                large_eddy_time_s: 5.0 * YEAR_S,
                alpha: PAPER_ALPHA,
                smallest_eddy_time_s: 131.0e3,
            },
        }
    }

    /// The gas of this column, with the Reynolds number from the viscosities (eq. `nu-T`).
    ///
    /// Note: with the table's own density, sound speed, mean free path and `tau_L`, eqs.
    /// `nu-T` and `tau-s` give `tau_s` = 132 s at 1 AU and 1.3e4 s at 10 AU, ten times less
    /// than the table's 1.3e3 s and 1.31e5 s; the table's values are what `alpha = 1e-4`
    /// gives. [`TablePreset::nebula_with_table_tau_s`] follows the table instead.
    pub fn nebula(self) -> Nebula {
        let v = self.values();
        Nebula {
            temperature_k: v.temperature_k,
            sound_speed_cm_s: v.sound_speed_cm_s,
            rho_gas_g_cm3: v.rho_gas_g_cm3,
            mean_free_path_cm: v.mean_free_path_cm,
            large_eddy_time_s: v.large_eddy_time_s,
            alpha: v.alpha,
            reynolds_source: ReynoldsSource::Viscosity,
        }
    }

    /// The gas of this column, with the Reynolds number anchored on the table's `tau_s`
    /// ([`ReynoldsSource::SmallestEddyTime`]).
    pub fn nebula_with_table_tau_s(self) -> Nebula {
        let v = self.values();
        Nebula {
            reynolds_source: ReynoldsSource::SmallestEddyTime {
                tau_s_s: v.smallest_eddy_time_s,
                alpha_table: v.alpha,
            },
            ..self.nebula()
        }
    }
}

/// A power-law disk around a star: `Sigma = Sigma_1 (r/AU)^p`, `T = T_1 (r/AU)^q`, vertically
/// isothermal and Gaussian, so that `rho_g = Sigma / (sqrt(2 pi) H)` with `H = c_s / Omega`,
/// `c_s = sqrt(k T / (mu m_H))`, `Omega = sqrt(G M / r^3)`, `lambda = mu m_H / (rho_g sigma_H2)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PowerLawDisk {
    /// Gas surface density at 1 AU [g/cm^2].
    pub surface_density_1au_g_cm2: f64,
    /// Radial slope `p` of the surface density.
    pub surface_density_slope: f64,
    /// Midplane temperature at 1 AU \[K\].
    pub temperature_1au_k: f64,
    /// Radial slope `q` of the temperature.
    pub temperature_slope: f64,
    /// Mass of the star \[g\].
    pub stellar_mass_g: f64,
    /// Mean molecular weight of the gas.
    pub mean_molecular_weight: f64,
    /// Collision cross-section of a gas molecule [cm^2].
    pub molecular_cross_section_cm2: f64,
    /// Turbulence strength.
    pub alpha: f64,
}

impl PowerLawDisk {
    /// Hayashi's (1981) minimum-mass solar nebula: `Sigma = 1700 (r/AU)^-1.5 g/cm^2`,
    /// `T = 280 (r/AU)^-0.5 K`, around one solar mass, with the paper's `alpha = 1e-2`.
    pub fn hayashi_1981() -> Self {
        Self {
            surface_density_1au_g_cm2: HAYASHI_SURFACE_DENSITY_1AU_G_CM2,
            surface_density_slope: HAYASHI_SURFACE_DENSITY_SLOPE,
            temperature_1au_k: MMSN_TEMPERATURE_1AU_K,
            temperature_slope: MMSN_TEMPERATURE_SLOPE,
            stellar_mass_g: SOLAR_MASS_G,
            mean_molecular_weight: MEAN_MOLECULAR_WEIGHT,
            molecular_cross_section_cm2: H2_CROSS_SECTION_CM2,
            alpha: PAPER_ALPHA,
        }
    }

    /// The disk of the caption of the paper's Table `mdot-model`: `Sigma ~ r^-1` holding
    /// 2.5e-2 solar masses within 100 AU (so `Sigma(1 AU) = 353 g/cm^2`), `T ~ r^-0.5` with
    /// Hayashi's 280 K at 1 AU.
    pub fn paper_caption() -> Self {
        let mut disk = Self::hayashi_1981();
        disk.surface_density_slope = CAPTION_SURFACE_DENSITY_SLOPE;
        disk.surface_density_1au_g_cm2 = surface_density_1au_for_mass(
            CAPTION_DISK_MASS_MSUN * SOLAR_MASS_G,
            CAPTION_DISK_OUTER_RADIUS_AU,
            CAPTION_SURFACE_DENSITY_SLOPE,
        );
        disk
    }

    /// Disk mass within `r_out_au` \[g\].
    pub fn disk_mass_g(&self, r_out_au: f64) -> f64 {
        let exponent = 2.0 + self.surface_density_slope;
        let au2 = ASTRONOMICAL_UNIT_CM * ASTRONOMICAL_UNIT_CM;
        2.0 * std::f64::consts::PI * self.surface_density_1au_g_cm2 * au2 * r_out_au.powf(exponent)
            / exponent
    }

    /// The gas at `r_au` AU.
    pub fn at(&self, r_au: f64) -> Result<Nebula, DiskError> {
        require_positive("r_au", r_au)?;
        require_positive("surface_density_1au_g_cm2", self.surface_density_1au_g_cm2)?;
        require_positive("temperature_1au_k", self.temperature_1au_k)?;
        require_positive("stellar_mass_g", self.stellar_mass_g)?;
        require_positive("mean_molecular_weight", self.mean_molecular_weight)?;
        require_positive(
            "molecular_cross_section_cm2",
            self.molecular_cross_section_cm2,
        )?;
        let molecule_mass_g = self.mean_molecular_weight * HYDROGEN_MASS_G;
        let temperature_k = self.temperature_1au_k * r_au.powf(self.temperature_slope);
        let sound_speed_cm_s = (BOLTZMANN_ERG_PER_K * temperature_k / molecule_mass_g).sqrt();
        let r_cm = r_au * ASTRONOMICAL_UNIT_CM;
        let omega_s = (GRAVITATIONAL_CONSTANT_CGS * self.stellar_mass_g / r_cm.powi(3)).sqrt();
        let scale_height_cm = sound_speed_cm_s / omega_s;
        let surface_density =
            self.surface_density_1au_g_cm2 * r_au.powf(self.surface_density_slope);
        let rho_gas_g_cm3 =
            surface_density / ((2.0 * std::f64::consts::PI).sqrt() * scale_height_cm);
        let number_density_cm3 = rho_gas_g_cm3 / molecule_mass_g;
        let nebula = Nebula {
            temperature_k,
            sound_speed_cm_s,
            rho_gas_g_cm3,
            mean_free_path_cm: 1.0 / (number_density_cm3 * self.molecular_cross_section_cm2),
            large_eddy_time_s: 1.0 / omega_s,
            alpha: self.alpha,
            reynolds_source: ReynoldsSource::Viscosity,
        };
        nebula.validate()?;
        Ok(nebula)
    }
}

/// Surface density at 1 AU [g/cm^2] of a disk `Sigma ~ r^p` holding `mass_g` within
/// `r_out_au` (for `p > -2`).
pub fn surface_density_1au_for_mass(mass_g: f64, r_out_au: f64, slope: f64) -> f64 {
    let exponent = 2.0 + slope;
    let au2 = ASTRONOMICAL_UNIT_CM * ASTRONOMICAL_UNIT_CM;
    mass_g * exponent / (2.0 * std::f64::consts::PI * au2 * r_out_au.powf(exponent))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn caption_disk_holds_its_stated_mass() {
        let disk = PowerLawDisk::paper_caption();
        let mass_msun = disk.disk_mass_g(100.0) / SOLAR_MASS_G;
        assert!((mass_msun / CAPTION_DISK_MASS_MSUN - 1.0).abs() < 1e-12);
        assert!((disk.surface_density_1au_g_cm2 - 353.0).abs() < 1.0);
    }

    #[test]
    fn reynolds_number_scales_with_alpha_for_both_sources() {
        for nebula in [
            TablePreset::OneAu.nebula(),
            TablePreset::OneAu.nebula_with_table_tau_s(),
        ] {
            let weak = nebula.with_alpha(1e-4).unwrap();
            let ratio = nebula.reynolds_number() / weak.reynolds_number();
            assert!((ratio - 100.0).abs() < 1e-9, "ratio {ratio}");
        }
    }

    #[test]
    fn table_tau_s_source_returns_the_table_value() {
        for preset in [TablePreset::OneAu, TablePreset::TenAu] {
            let nebula = preset.nebula_with_table_tau_s();
            let published = preset.values().smallest_eddy_time_s;
            assert!((nebula.smallest_eddy_time_s() / published - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn bad_inputs_are_named() {
        assert_eq!(
            TablePreset::from_au(5.0),
            Err(DiskError::NoPreset { au: 5.0 })
        );
        let error = PowerLawDisk::paper_caption().at(-1.0).unwrap_err();
        assert!(error.to_string().contains("r_au"));
        let error = TablePreset::OneAu.nebula().with_alpha(2.0).unwrap_err();
        assert!(error.to_string().contains("alpha"));
    }
}
