//! [`StructureReport`]: every structure measure of one aggregate, ready to be
//! written as JSON by `dustagg analyze`. Quantities that cannot be computed (a fit with too few
//! points, a profile that never drops, `r_g = 0`) are `None` (JSON `null`), never NaN.

use super::cross_section::{mean_projected_area_spheres, CrossSectionOptions};
use super::filling::{inertia_tensor, principal_moments, Geometry};
use super::fractal::{
    fractal_dimension_blocks, fractal_dimension_stages, growth_stages, FractalFit,
};
use super::jackknife::{jackknife_blocks, jackknife_stages, FractalJackknife};
use super::profile::{core_filling_factor_spheres, density_profile_spheres, ProfileBins};
use super::projectiles::CCA_MIN_BLOCK;
use super::transition::{transition_of_profile, TransitionOptions};
use super::AnalysisError;
use crate::growth::GrowthMode;
use crate::import_check::sphere_contact_counts;
use crate::math::Point;

/// Pairs whose centres are `2 r0` apart within this count as touching for the coordination
/// number (exact hit-and-stick contacts are within 1e-9; printed files carry fewer digits).
pub const COORDINATION_TOLERANCE: f64 = 1e-6;

/// Mean contacts per monomer of unit spheres at `positions` (pairs within `2 r0 +`
/// [`COORDINATION_TOLERANCE`]); `None` if they overlap too heavily to index.
pub fn coordination_number(positions: &[Point]) -> Option<f64> {
    coordination_number_spheres(positions, None)
}

/// [`coordination_number`] of spheres of radii `sizes` (`None`: unit spheres): pairs within
/// `a_i + a_j +` [`COORDINATION_TOLERANCE`] touch.
pub fn coordination_number_spheres(positions: &[Point], sizes: Option<&[f64]>) -> Option<f64> {
    let counts = sphere_contact_counts(positions, sizes, COORDINATION_TOLERANCE).ok()?;
    let total: u64 = counts.iter().map(|&c| u64::from(c)).sum();
    Some(total as f64 / positions.len().max(1) as f64)
}

/// How the fractal dimension is measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FractalMethod {
    /// Over the growth stages (event boundaries) in the outer half of the mass (PCA,
    /// hierarchical); at most `stages_per_octave` stages per factor of two in mass.
    Stages {
        /// Subsampling of the stages (see [`growth_stages`]).
        stages_per_octave: usize,
    },
    /// Over the sub-cluster blocks of a CCA aggregate, levels with `2^j >= min_block_size`.
    Blocks {
        /// Smallest block fitted.
        min_block_size: usize,
    },
    /// Not measured.
    Skip,
}

impl FractalMethod {
    /// How the fractal dimension of a run of `mode` is fitted: over the sub-cluster blocks of
    /// at least [`CCA_MIN_BLOCK`] monomers for CCA aggregates, over the growth history
    /// ([`FractalMethod::default`]) for everything else.
    pub fn for_mode(mode: GrowthMode) -> Self {
        match mode {
            GrowthMode::Cca => FractalMethod::Blocks {
                min_block_size: CCA_MIN_BLOCK,
            },
            GrowthMode::Pca
            | GrowthMode::Bam1
            | GrowthMode::Bam2
            | GrowthMode::Tunable
            | GrowthMode::Hierarchical => FractalMethod::default(),
        }
    }
}

impl FractalMethod {
    /// [`FractalMethod::for_mode`] for the run `params`, except that cluster-cluster tunable
    /// aggregates (`tunable_method = "cc"`) are not fitted: their prefixes are not the
    /// aggregate at stages of its growth, and their blocks follow the law by construction.
    pub fn for_params(params: &crate::growth::GrowthParams) -> Self {
        match (params.mode, params.tunable_method()) {
            (GrowthMode::Tunable, crate::growth::TunableMethod::Cc) => FractalMethod::Skip,
            (mode, _) => Self::for_mode(mode),
        }
    }
}

impl Default for FractalMethod {
    /// The growth history, 32 stages per octave: for aggregates of unknown origin and every
    /// mode but CCA.
    fn default() -> Self {
        FractalMethod::Stages {
            stages_per_octave: 32,
        }
    }
}

/// Parameters of [`structure_report`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReportOptions {
    /// Shells of the density profile (default 1 r0 wide).
    pub bins: ProfileBins,
    /// Fractal-dimension method (default: growth stages, 32 per octave).
    pub fractal: FractalMethod,
    /// Transition-layer analysis (paper defaults).
    pub transition: TransitionOptions,
    /// Projected-area options; `None` skips the cross-section.
    pub cross_section: Option<CrossSectionOptions>,
}

impl Default for ReportOptions {
    fn default() -> Self {
        Self {
            bins: ProfileBins::Absolute(1.0),
            fractal: FractalMethod::default(),
            transition: TransitionOptions::default(),
            cross_section: Some(CrossSectionOptions::default()),
        }
    }
}

/// One shell of the profile in the report.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ProfilePoint {
    /// Mid radius of the shell, in `r0`.
    pub r: f64,
    /// Mid radius over `r_out`.
    pub r_over_r_out: f64,
    /// Filling factor of the shell.
    pub phi: f64,
}

/// Structure of one aggregate. Lengths in `r0`, areas in `r0^2`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StructureReport {
    /// Number of monomers.
    pub n: usize,
    /// Radius of gyration (eq. `r-gyr`).
    pub r_g: f64,
    /// Outer radius (enclosing sphere about the centre of mass).
    pub r_out: f64,
    /// Filling factor in the enclosing sphere, `N / r_out^3` (eq. `ff`).
    pub phi_out: f64,
    /// Characteristic radius `sqrt(5/3) r_g`.
    pub r_c: f64,
    /// Filling factor in the characteristic radius, `N / r_c^3` (`None` for `r_g = 0`).
    pub phi_c: Option<f64>,
    /// Core filling factor within `r_out / 2` (`ch2-tooth`).
    pub phi_core: f64,
    /// Fractal dimension (eq. `Df`).
    pub df: Option<f64>,
    /// Its standard error from the delete-one-region jackknife ([`super::jackknife`]), which
    /// covers the scatter between independent aggregates; `None` where one aggregate cannot give
    /// an honest error (too few monomers, or a replicate that cannot be fitted).
    pub df_err: Option<f64>,
    /// The fit's formal error of `df` (from its residuals; it understates the scatter between
    /// aggregates about tenfold and is kept for comparison only).
    pub df_fit_err: Option<f64>,
    /// Fractal prefactor.
    pub k0: Option<f64>,
    /// Its standard error (jackknife, as `df_err`).
    pub k0_err: Option<f64>,
    /// The fit's formal error of `k0`.
    pub k0_fit_err: Option<f64>,
    /// Number of points in the fractal fit.
    pub df_points: Option<usize>,
    /// Relative thickness of the transition layer, `(r_out - r_b) / r_out` (`ch2-surf-effect`).
    pub r_tr_over_r_out: Option<f64>,
    /// Volume fraction of the transition layer (eq. `transition-Vrat`).
    pub v_tr_over_v: Option<f64>,
    /// Radius `r_b` where the transition layer begins.
    pub r_tr_onset: Option<f64>,
    /// `phi0` of the core fit `1/r + phi0`.
    pub phi0: Option<f64>,
    /// Orientation-averaged projected area.
    pub cross_section: Option<f64>,
    /// Its statistical error.
    pub cross_section_err: Option<f64>,
    /// Coordination number: mean contacts per monomer, pairs at `2 r0` within
    /// [`COORDINATION_TOLERANCE`] (BPCA: `2 (N - 1) / N`; BAM1 and BAM2 near 4 and 6, Shen,
    /// Draine & Johnson 2008). `None` for input too overlapping to index; absent in reports
    /// written before it was measured.
    #[serde(default)]
    pub coordination: Option<f64>,
    /// Principal moments of inertia, ascending, in `m0 r0^2`.
    pub principal_moments: [f64; 3],
    /// The density profile.
    pub profile: Vec<ProfilePoint>,
}

/// Builds the [`StructureReport`] of an aggregate from its positions and growth events (one per
/// monomer, storage order). Fails only on invalid input; quantities that cannot be computed are
/// `None`.
pub fn structure_report(
    positions: &[Point],
    events: &[u64],
    options: &ReportOptions,
) -> Result<StructureReport, AnalysisError> {
    structure_report_spheres(positions, None, events, options)
}

/// [`structure_report`] of spheres of radii `sizes` (`None`: unit spheres, the same numbers
/// bit for bit): [`Geometry::of_spheres`] (mass-weighted centre, the law's `r_g`, sphere
/// volumes in the filling factors), the profile and `phi_core` with each sphere's volume split
/// exactly, the cross-section of discs of their radii, contacts at `a_i + a_j` and the inertia
/// of spheres of masses `a_i^3`. The fractal dimension is fitted to the `r_g` of the centres
/// over the growth stages, as for unit spheres.
pub fn structure_report_spheres(
    positions: &[Point],
    sizes: Option<&[f64]>,
    events: &[u64],
    options: &ReportOptions,
) -> Result<StructureReport, AnalysisError> {
    let geometry = Geometry::of_spheres(positions, sizes)?;
    if events.len() != positions.len() {
        return Err(AnalysisError::LengthMismatch {
            what: "events",
            got: events.len(),
            expected: positions.len(),
        });
    }
    let profile = density_profile_spheres(positions, sizes, &geometry, options.bins)?;
    let phi_core = core_filling_factor_spheres(positions, sizes, &geometry)?;
    let (fractal, jackknife): (Option<FractalFit>, Option<FractalJackknife>) = match options.fractal
    {
        FractalMethod::Stages { stages_per_octave } => {
            let stages = growth_stages(positions, events, Some(stages_per_octave))?;
            let fit = optional(fractal_dimension_stages(&stages))?;
            let jk = fit.and_then(|f| jackknife_stages(positions, &stages, &f));
            (fit, jk)
        }
        FractalMethod::Blocks { min_block_size } => {
            let fit = optional(fractal_dimension_blocks(positions, min_block_size))?;
            let jk = fit.and_then(|f| jackknife_blocks(positions, min_block_size, &f));
            (fit, jk)
        }
        FractalMethod::Skip => (None, None),
    };
    let transition = optional(transition_of_profile(&profile, &options.transition))?;
    let cross = match &options.cross_section {
        Some(o) => Some(mean_projected_area_spheres(positions, sizes, o)?),
        None => None,
    };
    let finite = |v: f64| v.is_finite().then_some(v);
    Ok(StructureReport {
        n: geometry.n,
        r_g: geometry.radius_of_gyration,
        r_out: geometry.outer_radius,
        phi_out: geometry.filling_factor_outer(),
        r_c: geometry.characteristic_radius(),
        phi_c: geometry.filling_factor_characteristic(),
        phi_core,
        df: fractal.map(|f| f.df),
        df_err: jackknife.and_then(|j| finite(j.df_err)),
        df_fit_err: fractal.and_then(|f| finite(f.df_fit_err)),
        k0: fractal.and_then(|f| finite(f.k0)),
        k0_err: jackknife.and_then(|j| finite(j.k0_err)),
        k0_fit_err: fractal.and_then(|f| finite(f.k0_fit_err)),
        df_points: fractal.map(|f| f.points),
        r_tr_over_r_out: transition.map(|t| t.thickness_over_r_out),
        v_tr_over_v: transition.map(|t| t.volume_fraction),
        r_tr_onset: transition.map(|t| t.onset_radius),
        phi0: transition.map(|t| t.phi0),
        cross_section: cross.map(|c| c.mean),
        cross_section_err: cross.and_then(|c| c.std_error),
        coordination: coordination_number_spheres(positions, sizes),
        principal_moments: principal_moments(match sizes {
            None => inertia_tensor(positions)?,
            Some(s) => crate::mass::weighted_inertia_tensor(positions, s),
        }),
        profile: profile
            .bins
            .iter()
            .map(|b| ProfilePoint {
                r: b.r,
                r_over_r_out: b.r_over_r_out,
                phi: b.phi,
            })
            .collect(),
    })
}

/// Turns "cannot be computed from these data" into `None`, keeping real input errors.
fn optional<T>(result: Result<T, AnalysisError>) -> Result<Option<T>, AnalysisError> {
    match result {
        Ok(v) => Ok(Some(v)),
        Err(AnalysisError::TooFewPoints { .. } | AnalysisError::NoSolution { .. }) => Ok(None),
        Err(e) => Err(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn single_monomer_report_has_no_nan_in_json() {
        let r = structure_report(&[Point::ZERO], &[0], &ReportOptions::default()).unwrap();
        assert_eq!(r.n, 1);
        assert_eq!(r.df, None);
        assert_eq!(r.phi_c, None);
        let json = serde_json::to_string(&r).unwrap();
        assert!(!json.contains("NaN") && !json.contains("inf"), "{json}");
        for key in [
            "\"n\"",
            "\"r_g\"",
            "\"r_out\"",
            "\"phi_out\"",
            "\"phi_c\"",
            "\"phi_core\"",
            "\"df\"",
            "\"df_err\"",
            "\"df_fit_err\"",
            "\"k0\"",
            "\"k0_err\"",
            "\"r_tr_over_r_out\"",
            "\"v_tr_over_v\"",
            "\"cross_section\"",
            "\"cross_section_err\"",
            "\"profile\"",
            "\"r_over_r_out\"",
        ] {
            assert!(json.contains(key), "{key} missing in {json}");
        }
        let c = r.cross_section.unwrap();
        let e = r.cross_section_err.unwrap();
        assert!(
            (c - std::f64::consts::PI).abs() < 5.0 * e + 1e-12,
            "{c} +- {e}"
        );
        assert!((r.phi_core - 1.0).abs() < 1e-12);
        assert_eq!(r.coordination, Some(0.0));
    }

    #[test]
    fn coordination_counts_touching_pairs_twice_over_the_monomers() {
        // A triangle of touching monomers and one a hair too far (1e-5) to touch.
        let h = 3.0_f64.sqrt();
        let mut points = vec![
            Point::new(0.0, 0.0, 0.0),
            Point::new(2.0, 0.0, 0.0),
            Point::new(1.0, h, 0.0),
        ];
        assert_eq!(coordination_number(&points), Some(2.0));
        points.push(Point::new(-2.00001, 0.0, 0.0));
        assert_eq!(coordination_number(&points), Some(1.5));
    }

    #[test]
    fn mismatched_events_are_an_error() {
        let e = structure_report(&[Point::ZERO], &[], &ReportOptions::default());
        assert!(matches!(e, Err(AnalysisError::LengthMismatch { .. })));
    }
}
