//! Disk relevance model (paper section `ch2-relevance`): where in a protoplanetary disk does
//! hierarchical hit-and-stick growth happen, and when does it stop being hit-and-stick?
//!
//! Unlike the rest of the library, which measures lengths in monomer radii, this module is
//! physical: every quantity is in cgs and every name carries its unit (`r0_cm`,
//! `temperature_k`, `rho_gas_g_cm3`).
//!
//! - [`nebula`]: the gas (Table `mdot-model`; eqs. `nu-T`, `tau-s`), as the paper's presets or
//!   as a power-law minimum-mass solar nebula at any radius;
//! - [`drag`]: aggregate mass and projected area, the Epstein stopping time (eq. `tau-f`), the
//!   Stokes regime beyond `9/4` of the mean free path, Stokes numbers;
//! - [`velocity`]: Brownian (eq. `brown`) and turbulent (eqs. `v-I`, `v-II`, Ormel & Cuzzi 2007)
//!   relative velocities;
//! - [`accretion`]: the cumulative mass accumulation rate of a target from a flat mass spectrum
//!   (eq. `mdot`, Fig. `mdot`);
//! - [`restructuring`]: the rolling energy (eq. `Erol`), impact energies and the restructuring
//!   threshold `E = 5 E_roll` (Fig. `rel-vel`);
//! - [`constants`]: every physical constant, cgs, cited.

pub mod accretion;
pub mod constants;
pub mod drag;
pub mod nebula;
pub mod restructuring;
pub mod velocity;

pub use accretion::{AccretionModel, CumulativeAccretion, MassMeasure};
pub use drag::{DragRegime, MonomerMaterial, ParticleModel, ProjectedArea};
pub use nebula::{Nebula, PowerLawDisk, ReynoldsSource, TablePreset};
pub use restructuring::{RestructuringModel, ThresholdCurve};
pub use velocity::{RelativeVelocity, StokesStar, VelocityModel};

/// Failures of the disk model: an impossible parameter, named, with the value that was given.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DiskError {
    /// A parameter that must be a positive, finite number was not.
    #[error("{name} must be a positive finite number (got {value})")]
    NotPositive {
        /// The parameter's name.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A parameter lies outside the range the model accepts.
    #[error("{name} must lie in {range} (got {value})")]
    OutOfRange {
        /// The parameter's name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The accepted range, in words.
        range: &'static str,
    },
    /// The paper's Table `mdot-model` has columns for 1 AU and 10 AU only.
    #[error("the paper's Table mdot-model has presets at 1 AU and 10 AU only (got {au} AU); use the power-law disk for other radii")]
    NoPreset {
        /// The radius asked for \[AU\].
        au: f64,
    },
}

/// Checks that `value` is positive and finite, naming it otherwise.
pub(crate) fn require_positive(name: &'static str, value: f64) -> Result<f64, DiskError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(DiskError::NotPositive { name, value })
    }
}
