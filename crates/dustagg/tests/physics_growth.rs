//! Physics of ballistic PCA and CCA against published values, over many seeds.
//!
//! These tests grow up to 10^6 monomers and belong in release builds (`cargo test --release`);
//! in debug builds they are ignored. Tolerances are the published ranges widened by three
//! standard errors of the mean measured over the seeds, never fitted to the result.

mod common;
use common::mean_and_error;

use dustagg::analysis::{fractal_dimension_blocks, fractal_dimension_stages, growth_stages};
use dustagg::growth::{grow, GrowthMode, GrowthParams};

fn grown(mode: GrowthMode, n: u64, seed: u64) -> dustagg::aggregate::Aggregate {
    grow(&GrowthParams::new(mode, n, seed))
        .expect("valid parameters")
        .aggregate
}

fn phi_c(mode: GrowthMode, n: u64, seed: u64) -> f64 {
    grown(mode, n, seed)
        .filling_factor_characteristic()
        .expect("more than one monomer")
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn bpca_of_256_monomers_has_phi_out_near_004() {
    // Paper, ch2-pca: PCA projectiles' filling factor falls "to about 0.04 (for 256-mers)".
    let values: Vec<f64> = (0..80)
        .map(|seed| grown(GrowthMode::Pca, 256, seed).filling_factor_outer())
        .collect();
    let (mean, error) = mean_and_error(&values);
    eprintln!("BPCA N=256: phi_out = {mean:.4} +- {error:.4} (80 seeds)");
    // "About 0.04" read as 0.04 to one significant figure: [0.035, 0.045).
    assert!(
        mean > 0.035 - 3.0 * error && mean < 0.045 + 3.0 * error,
        "phi_out = {mean} +- {error}"
    );
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn bpca_phi_c_is_in_the_published_range_and_drifts_as_its_fractal_dimension_says() {
    // Literature (Kozasa et al. 1992; Mukai et al. 1992): BPCA phi at the
    // characteristic radius is 0.13-0.15 for large N; we accept 0.12-0.15.
    let mut means = Vec::new();
    for (n, seeds) in [(1_000u64, 24u64), (10_000, 8), (100_000, 3), (1_000_000, 1)] {
        let values: Vec<f64> = (0..seeds)
            .map(|seed| phi_c(GrowthMode::Pca, n, seed))
            .collect();
        let (mean, error) = mean_and_error(&values);
        eprintln!("BPCA N={n}: phi_c = {mean:.4} +- {error:.4} ({seeds} seeds)");
        let error = if seeds > 1 {
            error
        } else {
            means.last().map_or(0.0, |&(_, _, e): &(u64, f64, f64)| e)
        };
        assert!(
            mean > 0.12 - 3.0 * error && mean < 0.15 + 3.0 * error,
            "N = {n}: phi_c = {mean} +- {error}"
        );
        means.push((n, mean, error));
    }
    // phi_c does not settle exactly: it drifts as N^(1 - 3/Df). The drift between 10^4 and
    // 10^6 must correspond to a non-fractal Df (2.85-3.05, as the growth-history fit).
    let (_, phi_4, _) = means[1];
    let (_, phi_6, _) = means[3];
    let df_effective = 3.0 / (1.0 - (phi_6 / phi_4).ln() / 100f64.ln());
    eprintln!("BPCA effective Df from the phi_c drift 1e4 -> 1e6: {df_effective:.3}");
    assert!(
        (2.85..3.05).contains(&df_effective),
        "effective Df = {df_effective}"
    );
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn bpca_is_not_fractal() {
    // Df from the growth history, fitted over the outer half of the mass (eq. Df).
    let values: Vec<f64> = (0..4)
        .map(|seed| {
            let a = grown(GrowthMode::Pca, 100_000, seed);
            let stages = growth_stages(a.positions(), a.events(), Some(16)).unwrap();
            fractal_dimension_stages(&stages).unwrap().df
        })
        .collect();
    let (mean, error) = mean_and_error(&values);
    eprintln!("BPCA N=1e5: Df = {mean:.3} +- {error:.3} (4 seeds)");
    assert!(
        mean > 2.85 - 3.0 * error && mean < 3.05 + 3.0 * error,
        "Df = {mean} +- {error}"
    );
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn bcca_has_fractal_dimension_near_19() {
    // Mukai et al. 1992, Tazaki et al. 2016: BCCA Df = 1.9 (1.85-2.0), from sub-cluster blocks
    // of at least 16 monomers.
    let fits: Vec<_> = (0..8)
        .map(|seed| {
            fractal_dimension_blocks(grown(GrowthMode::Cca, 1 << 14, seed).positions(), 16).unwrap()
        })
        .collect();
    let (df, df_error) = mean_and_error(&fits.iter().map(|f| f.df).collect::<Vec<_>>());
    let (k0, k0_error) = mean_and_error(&fits.iter().map(|f| f.k0).collect::<Vec<_>>());
    eprintln!(
        "BCCA N=2^14: Df = {df:.3} +- {df_error:.3}, k0 = {k0:.3} +- {k0_error:.3} (8 seeds)"
    );
    assert!(
        df > 1.85 - 3.0 * df_error && df < 2.0 + 3.0 * df_error,
        "Df = {df} +- {df_error}"
    );
}
