//! What a sample of a hierarchical run's own projectiles says (paper `ch2-tooth`): their mean
//! filling factor `phi_p` (eq. `ff` of each projectile, averaged), their mean cumulative profile
//! `N_p(r)` and the toothing radius it gives for the aggregate's core filling factor, and, for
//! CCA projectiles, their fractal dimension over sub-cluster blocks (eq. `Df`; `ch2-tooth` quotes
//! `D_f ~ 2.0` without rotation and `~ 1.5` with).
//!
//! [`projectile_measures`] works on the projectiles' monomer positions, like the rest of the
//! analysis. A run file stores only the target, so `dustagg analyze` and the paper reproduction
//! regenerate the projectiles exactly from the run's parameters and seed with
//! [`crate::growth::regenerate_projectiles`].

use super::fractal::fractal_dimension_blocks;
use super::tooth::{mean_cumulative_profile, toothing_radius, Toothing};
use super::{AnalysisError, Geometry};
use crate::math::Point;

/// Smallest sub-cluster block of CCA fractal-dimension fits (monomers).
pub const CCA_MIN_BLOCK: usize = 16;

/// Shell width (in `r0`) of the projectiles' mean cumulative profile.
const PROFILE_STEP: f64 = 0.25;

/// The measures of a sample of projectiles.
#[derive(Clone, Debug, PartialEq)]
pub struct ProjectileMeasures {
    /// Mean projectile filling factor `phi_p`, from the mean cumulative profile.
    pub phi_p: f64,
    /// Mean projectile outer radius, in `r0`.
    pub r_out: f64,
    /// Filling factor `phi_out` of each projectile (for the spread of `phi_p`).
    pub phi_each: Vec<f64>,
    /// CCA projectiles of at least `4 CCA_MIN_BLOCK` monomers: the fractal dimension of each
    /// projectile over its sub-cluster blocks of at least [`CCA_MIN_BLOCK`] monomers (as for
    /// CCA files). Empty otherwise.
    pub df_each: Vec<f64>,
    /// Toothing radius for the aggregate's core filling factor, if it is defined.
    pub tooth: Option<Toothing>,
}

/// Measures a sample of projectiles (monomer centres of each, any origin). `cca_blocks`: the
/// projectiles are CCA clusters, stored level by level, so each sub-cluster of level `j` is a
/// contiguous block of `2^j` monomers and the block fit of eq. `Df` applies. `phi_core` is the
/// aggregate's core filling factor, for the toothing radius.
pub fn projectile_measures(
    sample: &[Vec<Point>],
    cca_blocks: bool,
    phi_core: f64,
) -> Result<ProjectileMeasures, AnalysisError> {
    let phi_each = sample
        .iter()
        .map(|p| Geometry::of(p).map(|g| g.filling_factor_outer()))
        .collect::<Result<Vec<_>, _>>()?;
    let profile = mean_cumulative_profile(sample, PROFILE_STEP)?;
    let df_each = if cca_blocks && sample.iter().all(|p| p.len() >= 4 * CCA_MIN_BLOCK) {
        sample
            .iter()
            .map(|p| fractal_dimension_blocks(p, CCA_MIN_BLOCK).map(|fit| fit.df))
            .collect::<Result<Vec<_>, _>>()?
    } else {
        Vec::new()
    };
    Ok(ProjectileMeasures {
        phi_p: profile.mean_filling_factor,
        r_out: profile.mean_outer_radius,
        phi_each,
        df_each,
        tooth: toothing_radius(phi_core, &profile).ok(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::growth::{regenerate_projectiles, GrowthParams, ProjectileKind, Stop};

    #[test]
    fn cca_projectiles_get_block_dimensions_and_pca_ones_do_not() {
        for (kind, blocks) in [(ProjectileKind::Cca, true), (ProjectileKind::Pca, false)] {
            let params = GrowthParams::hierarchical(kind, 64, Stop::Projectiles(4), 3);
            let sample = regenerate_projectiles(&params, 3).expect("hierarchical run");
            assert_eq!(sample.kind, kind);
            assert_eq!(sample.members.len(), 3);
            assert!(sample.members.iter().all(|p| p.len() == 64));
            let m = projectile_measures(&sample.members, sample.kind == ProjectileKind::Cca, 0.05)
                .unwrap();
            assert_eq!(m.phi_each.len(), 3);
            assert_eq!(m.df_each.len(), if blocks { 3 } else { 0 });
            assert!(m.phi_p > 0.0 && m.phi_p < 1.0, "{}", m.phi_p);
            assert!(m.r_out > 1.0);
        }
    }

    #[test]
    fn monomer_projectiles_and_empty_samples_give_none() {
        let params = GrowthParams::hierarchical(ProjectileKind::Pca, 1, Stop::Projectiles(4), 1);
        assert!(regenerate_projectiles(&params, 8).is_none());
        let params = GrowthParams::hierarchical(ProjectileKind::Pca, 8, Stop::Projectiles(4), 1);
        assert!(regenerate_projectiles(&params, 0).is_none());
        let again = regenerate_projectiles(&params, 2).unwrap();
        assert_eq!(regenerate_projectiles(&params, 2).unwrap(), again);
    }
}
