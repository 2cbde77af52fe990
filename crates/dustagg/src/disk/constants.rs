//! Every physical constant of the disk model, in cgs, named with its unit, with its source.
//!
//! Nothing else in [`crate::disk`] writes a bare physical number: material and gas parameters
//! that a user may want to change are fields of the structs that use them, and their defaults
//! are the constants below.

// ---------------------------------------------------------------------------------------------
// Fundamental constants (CODATA 2018, Tiesinga et al. 2021, Rev. Mod. Phys. 93, 025010).
// ---------------------------------------------------------------------------------------------

/// Boltzmann's constant `k_B` [erg/K] (CODATA 2018, exact in SI: 1.380649e-23 J/K).
pub const BOLTZMANN_ERG_PER_K: f64 = 1.380_649e-16;

/// Newton's constant of gravitation `G` [cm^3 g^-1 s^-2] (CODATA 2018: 6.67430e-11 m^3/(kg s^2)).
pub const GRAVITATIONAL_CONSTANT_CGS: f64 = 6.674_30e-8;

/// Mass of the hydrogen atom `m_H` \[g\] (CODATA 2018: 1.00782503 u, u = 1.66053907e-24 g).
pub const HYDROGEN_MASS_G: f64 = 1.673_533e-24;

// ---------------------------------------------------------------------------------------------
// Astronomical constants (IAU 2012 resolution B2; IAU 2015 resolution B3).
// ---------------------------------------------------------------------------------------------

/// Astronomical unit \[cm\] (IAU 2012 resolution B2, exact: 149 597 870 700 m).
pub const ASTRONOMICAL_UNIT_CM: f64 = 1.495_978_707e13;

/// Solar mass \[g\]: the IAU 2015 nominal `GM_sun` = 1.3271244e26 cm^3 s^-2 divided by CODATA
/// 2018 `G`.
pub const SOLAR_MASS_G: f64 = 1.327_124_4e26 / GRAVITATIONAL_CONSTANT_CGS;

/// Julian year \[s\] (IAU: 365.25 days of 86 400 s).
pub const YEAR_S: f64 = 3.155_76e7;

// ---------------------------------------------------------------------------------------------
// Unit conversions.
// ---------------------------------------------------------------------------------------------

/// One Angstrom \[cm\].
pub const ANGSTROM_CM: f64 = 1e-8;

/// One micrometre \[cm\].
pub const MICROMETRE_CM: f64 = 1e-4;

// ---------------------------------------------------------------------------------------------
// Gas of the solar nebula.
// ---------------------------------------------------------------------------------------------

/// Mean molecular weight of the nebular gas (H2 + He, solar composition) \[dimensionless\]
/// (Hayashi 1981, Prog. Theor. Phys. Suppl. 70, 35; Nakagawa et al. 1986, Icarus 67, 375).
pub const MEAN_MOLECULAR_WEIGHT: f64 = 2.34;

/// Collision cross-section of the H2 molecule [cm^2], the value used for the gas mean free path
/// in dust coagulation work (e.g. Nakagawa et al. 1986; Birnstiel, Dullemond & Brauer 2010,
/// A&A 513, A79). With it, the paper's Table `mdot-model` mean free paths (6.9 cm and 1230 cm)
/// follow from its gas densities.
pub const H2_CROSS_SECTION_CM2: f64 = 2e-15;

/// Midplane temperature at 1 AU of the minimum-mass solar nebula \[K\] (Hayashi 1981, eq. 2.3:
/// `T = 280 (r/AU)^(-1/2) K`; the paper's Table `mdot-model` lists 280 K at 1 AU).
pub const MMSN_TEMPERATURE_1AU_K: f64 = 280.0;

/// Radial slope of the MMSN temperature, `T ~ r^-0.5` (Hayashi 1981; paper Table `mdot-model`
/// caption).
pub const MMSN_TEMPERATURE_SLOPE: f64 = -0.5;

/// Gas surface density at 1 AU of Hayashi's (1981) MMSN [g/cm^2] (`Sigma = 1700 (r/AU)^-1.5`).
pub const HAYASHI_SURFACE_DENSITY_1AU_G_CM2: f64 = 1700.0;

/// Radial slope of Hayashi's (1981) MMSN surface density.
pub const HAYASHI_SURFACE_DENSITY_SLOPE: f64 = -1.5;

/// Radial slope of the surface density stated in the caption of the paper's Table
/// `mdot-model` (`Sigma ~ r^-1`).
pub const CAPTION_SURFACE_DENSITY_SLOPE: f64 = -1.0;

/// Disk mass stated in the caption of the paper's Table `mdot-model`: 2.5e-2 solar masses
/// within 100 AU [in solar masses].
pub const CAPTION_DISK_MASS_MSUN: f64 = 2.5e-2;

/// Outer radius within which the caption's disk mass is counted \[AU\].
pub const CAPTION_DISK_OUTER_RADIUS_AU: f64 = 100.0;

/// Turbulence strength `alpha` of the paper (`ch2-relevance`, Table `mdot-model`).
pub const PAPER_ALPHA: f64 = 1e-2;

// ---------------------------------------------------------------------------------------------
// Dust material (paper section `ch2-relevance`, "Impact energy and the hit-and-stick
// approximation").
// ---------------------------------------------------------------------------------------------

/// Bulk density of silicate monomers [g/cm^3] (paper: `rho_0 = 2.65 g cm^-3`).
pub const SILICATE_DENSITY_G_CM3: f64 = 2.65;

/// Surface energy of silicate [erg/cm^2] (paper: `gamma_sil = 25 erg cm^-2`, as in Dominik &
/// Tielens 1997, ApJ 480, 647, for quartz).
pub const SILICATE_SURFACE_ENERGY_ERG_CM2: f64 = 25.0;

/// Surface energy of water ice [erg/cm^2] (paper: `gamma_ice = 370 erg cm^-2`, as in Dominik &
/// Tielens 1997).
pub const ICE_SURFACE_ENERGY_ERG_CM2: f64 = 370.0;

/// Critical rolling displacement `xi_crit` \[cm\]: 8 Angstrom, the value adopted by Dominik &
/// Tielens (1997) and used in later aggregate-collision work (e.g. Wada et al. 2007, ApJ 661,
/// 320). The paper does not state its value; it only says it is material independent.
pub const CRITICAL_ROLLING_DISPLACEMENT_DT97_CM: f64 = 8.0 * ANGSTROM_CM;

/// Alternative critical rolling displacement \[cm\]: 32 Angstrom, from the rolling-friction force
/// measured by Heim et al. (1999, Phys. Rev. Lett. 83, 3328) for micron silica spheres, as
/// quoted e.g. by Wada et al. (2007).
pub const CRITICAL_ROLLING_DISPLACEMENT_HEIM99_CM: f64 = 32.0 * ANGSTROM_CM;

/// Energy threshold of visible restructuring in units of the rolling energy (paper, after
/// Dominik & Tielens 1997 and Blum & Wurm 2000): `E = 5 E_roll`.
pub const RESTRUCTURING_THRESHOLD_IN_ROLLING_ENERGIES: f64 = 5.0;

/// Filling factor of PCA aggregates assumed for every aggregate in Fig. `rel-vel`
/// (paper: "we assume a PCA structure of all aggregates, i.e. phi = 0.15").
pub const PCA_FILLING_FACTOR: f64 = 0.15;

/// Ratio of the Stokes-regime to Epstein-regime switch radius to the gas mean free path:
/// a particle of radius above `9/4 lambda` is in the Stokes regime (Weidenschilling 1977,
/// MNRAS 180, 57).
pub const STOKES_REGIME_RADIUS_IN_MEAN_FREE_PATHS: f64 = 9.0 / 4.0;
