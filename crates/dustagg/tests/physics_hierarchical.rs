//! Physics of hierarchical growth against the paper (ch2-pca, ch2-cca, ch2-tooth), at sizes
//! that run in seconds; the paper's full sizes are measured by `dustagg paper` and the
//! benchmarks. Release builds only.

mod common;
use common::mean_and_error;

use dustagg::analysis::{core_filling_factor, fractal_dimension_stages, growth_stages, Geometry};
use dustagg::growth::Stop;
use dustagg::growth::{grow, GrowthMode, GrowthParams, ProjectileKind};

fn core_phi(kind: ProjectileKind, size: u64, projectiles: u64, seed: u64) -> f64 {
    let p = GrowthParams::hierarchical(kind, size, Stop::Projectiles(projectiles), seed);
    let a = grow(&p).unwrap().aggregate;
    core_filling_factor(a.positions(), &Geometry::of(a.positions()).unwrap()).unwrap()
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn pca_equals_hierarchical_growth_with_monomer_projectiles_in_statistics() {
    let phi_c = |p: GrowthParams| {
        grow(&p)
            .unwrap()
            .aggregate
            .filling_factor_characteristic()
            .unwrap()
    };
    let pca: Vec<f64> = (0..12)
        .map(|s| phi_c(GrowthParams::new(GrowthMode::Pca, 5000, s)))
        .collect();
    let hierarchical: Vec<f64> = (0..12)
        .map(|s| {
            phi_c(GrowthParams::hierarchical(
                ProjectileKind::Pca,
                1,
                Stop::Projectiles(5000),
                s,
            ))
        })
        .collect();
    let ((a, ea), (b, eb)) = (mean_and_error(&pca), mean_and_error(&hierarchical));
    eprintln!("phi_c at N = 5000: pca {a:.4} +- {ea:.4}, hierarchical N_p = 1 {b:.4} +- {eb:.4}");
    assert!((a - b).abs() < 3.0 * (ea * ea + eb * eb).sqrt());
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn hierarchical_aggregates_of_pca_projectiles_are_not_fractal() {
    // Paper ch2-pca: Df between 2.9 and 3.0; fitted over the outer half of the mass.
    let values: Vec<f64> = (0..3)
        .map(|seed| {
            let p =
                GrowthParams::hierarchical(ProjectileKind::Pca, 4, Stop::Projectiles(20_000), seed);
            let a = grow(&p).unwrap().aggregate;
            fractal_dimension_stages(&growth_stages(a.positions(), a.events(), Some(16)).unwrap())
                .unwrap()
                .df
        })
        .collect();
    let (df, error) = mean_and_error(&values);
    eprintln!("hierarchical PCA N_p = 4, 20000 projectiles: Df = {df:.3} +- {error:.3}");
    assert!(
        df > 2.8 - 3.0 * error && df < 3.05 + 3.0 * error,
        "Df = {df} +- {error}"
    );
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn core_filling_factor_falls_with_projectile_mass_and_is_lower_for_cca_projectiles() {
    let mut previous = f64::INFINITY;
    for (size, projectiles) in [(1, 20_000), (4, 5_000), (16, 2_000), (64, 1_500)] {
        let values: Vec<f64> = (0..3)
            .map(|s| core_phi(ProjectileKind::Pca, size, projectiles, s))
            .collect();
        let (phi, error) = mean_and_error(&values);
        eprintln!("PCA projectiles N_p = {size}: core phi = {phi:.4} +- {error:.4}");
        assert!(phi < previous, "core phi does not fall at N_p = {size}");
        previous = phi;
    }
    // ch2-cca: fractal projectiles give more porous aggregates than PCA ones of equal mass.
    for size in [16, 64] {
        let pca: Vec<f64> = (0..8)
            .map(|s| core_phi(ProjectileKind::Pca, size, 1_500, s))
            .collect();
        let cca: Vec<f64> = (0..8)
            .map(|s| core_phi(ProjectileKind::Cca, size, 1_500, s))
            .collect();
        let ((a, ea), (b, eb)) = (mean_and_error(&pca), mean_and_error(&cca));
        eprintln!("N_p = {size}: core phi PCA {a:.4} +- {ea:.4}, CCA {b:.4} +- {eb:.4} (8 seeds)");
        assert!(
            b < a - 3.0 * (ea * ea + eb * eb).sqrt(),
            "CCA {b} +- {eb} not below PCA {a} +- {ea}"
        );
    }
}
