//! The two limits of Brownian trajectories (`growth::brownian`), over many seeds.
//!
//! - Large mean free path (`L = 10^6 r0`): the growth is ballistic. BPCA `phi_c` and `D_f` and
//!   BCCA `D_f` agree with the ballistic runs of the same sizes within four combined standard
//!   errors of the mean (measured over the seeds).
//! - Small mean free path (`L = 1 r0`, half a monomer diameter): the growth is
//!   diffusion-limited. Monomers onto a cluster give DLA, off-lattice 3-D `D_f = 2.50`
//!   (Meakin 1983, Phys. Rev. A 27, 1495; Tolman & Meakin 1989, Phys. Rev. A 40, 428:
//!   2.50 +- 0.05 for large clusters). Equal clusters pairwise give hierarchical DLCA,
//!   `D_f = 1.78-1.80` (Meakin 1983, Phys. Rev. Lett. 51, 1119; Kolb, Botet & Jullien 1983,
//!   Phys. Rev. Lett. 51, 1123; Jullien & Botet 1987, "Aggregation and Fractal Aggregates"),
//!   accepted here as 1.75-1.85. Small DLA clusters have a size-dependent effective `D_f`
//!   (Lopez-Quintela & Bujan-Nunez 1991, J. Phys. I 1, 1251), so the published ranges are
//!   widened by three standard errors of the mean over the seeds, never fitted to the result.
//!
//! These tests belong in release builds (`cargo test --release`); in debug builds they are
//! ignored. Sizes are chosen so that the file runs in about 20 s on two cores.

mod common;
use common::mean_and_error;

use dustagg::analysis::{fractal_dimension_blocks, fractal_dimension_stages, growth_stages};
use dustagg::growth::{grow, GrowthMode, GrowthParams};
use rayon::prelude::*;

fn grown(mode: GrowthMode, n: u64, seed: u64, l: Option<f64>) -> dustagg::aggregate::Aggregate {
    let params = GrowthParams::new(mode, n, seed);
    let params = l.map_or(params, |l| params.with_brownian(l));
    grow(&params).expect("valid parameters").aggregate
}

/// `(D_f, phi_c)` of a PCA-mode aggregate: `D_f` over the outer half of the mass (`ch2-pca`).
fn pca_statistics(n: u64, seed: u64, l: Option<f64>) -> (f64, f64) {
    let a = grown(GrowthMode::Pca, n, seed, l);
    let stages = growth_stages(a.positions(), a.events(), Some(16)).unwrap();
    let df = fractal_dimension_stages(&stages).unwrap().df;
    (df, a.filling_factor_characteristic().unwrap())
}

/// `D_f` of a CCA-mode aggregate from its sub-cluster blocks of at least 16 monomers.
fn cca_df(n: u64, seed: u64, l: Option<f64>) -> f64 {
    let a = grown(GrowthMode::Cca, n, seed, l);
    fractal_dimension_blocks(a.positions(), 16).unwrap().df
}

/// Asserts that two sets of measurements have the same mean within four combined errors.
fn assert_same(what: &str, ballistic: &[f64], brownian: &[f64]) {
    let (a, da) = mean_and_error(ballistic);
    let (b, db) = mean_and_error(brownian);
    let tolerance = 4.0 * (da * da + db * db).sqrt();
    eprintln!("{what}: ballistic {a:.4} +- {da:.4}, L = 1e6 {b:.4} +- {db:.4}");
    assert!(
        (a - b).abs() < tolerance,
        "{what}: {a} vs {b} (tolerance {tolerance})"
    );
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn large_mean_free_path_reproduces_ballistic_pca() {
    let seeds = 48u64;
    let (n, l) = (3000, 1e6);
    let ballistic: Vec<(f64, f64)> = (0..seeds)
        .into_par_iter()
        .map(|s| pca_statistics(n, s, None))
        .collect();
    let brownian: Vec<(f64, f64)> = (0..seeds)
        .into_par_iter()
        .map(|s| pca_statistics(n, 1000 + s, Some(l)))
        .collect();
    let pick = |v: &[(f64, f64)], k: usize| -> Vec<f64> {
        v.iter().map(|p| if k == 0 { p.0 } else { p.1 }).collect()
    };
    assert_same("BPCA N=3000 Df", &pick(&ballistic, 0), &pick(&brownian, 0));
    assert_same(
        "BPCA N=3000 phi_c",
        &pick(&ballistic, 1),
        &pick(&brownian, 1),
    );
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn large_mean_free_path_reproduces_ballistic_cca() {
    let seeds = 48u64;
    let ballistic: Vec<f64> = (0..seeds)
        .into_par_iter()
        .map(|s| cca_df(2048, s, None))
        .collect();
    let brownian: Vec<f64> = (0..seeds)
        .into_par_iter()
        .map(|s| cca_df(2048, 1000 + s, Some(1e6)))
        .collect();
    assert_same("BCCA N=2048 Df", &ballistic, &brownian);
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn small_mean_free_path_gives_dla() {
    let values: Vec<f64> = (0..8u64)
        .into_par_iter()
        .map(|s| pca_statistics(3000, s, Some(1.0)).0)
        .collect();
    let (mean, error) = mean_and_error(&values);
    eprintln!("DLA (L = 1) N=3000: Df = {mean:.3} +- {error:.3} (8 seeds)");
    assert!(
        mean > 2.45 - 3.0 * error && mean < 2.55 + 3.0 * error,
        "DLA Df = {mean} +- {error}"
    );
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn small_mean_free_path_gives_dlca() {
    let values: Vec<f64> = (0..8u64)
        .into_par_iter()
        .map(|s| cca_df(4096, s, Some(1.0)))
        .collect();
    let (mean, error) = mean_and_error(&values);
    eprintln!("DLCA (L = 1) N=4096: Df = {mean:.3} +- {error:.3} (8 seeds)");
    assert!(
        mean > 1.75 - 3.0 * error && mean < 1.85 + 3.0 * error,
        "DLCA Df = {mean} +- {error}"
    );
}

/// Brownian CCA with both clusters spinning, at a mean free path small against the clusters:
/// the aggregates come out much fluffier than DLCA, with `D_f` about 1.5, the value the paper
/// quotes for CCA with rotation (`ch2-methods`, after Krause & Blum 2004 and Paszun & Dominik
/// 2006; the latter find rotation matters little on ballistic trajectories and produces
/// elongated aggregates once the stopping length is below the aggregate size). "About 1.5"
/// is read as 1.45-1.55, widened by three standard errors as above (measured: 1.567 +- 0.035
/// at N = 1024 over these 12 seeds, against 1.740 +- 0.022 without rotation).
#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn small_mean_free_path_with_rotation_gives_df_about_one_and_a_half() {
    let seeds = 12u64;
    let df = |rotation: bool| -> Vec<f64> {
        (0..seeds)
            .into_par_iter()
            .map(|s| {
                let mut params =
                    GrowthParams::new(GrowthMode::Cca, 1024, 100 + s).with_brownian(1.0);
                params.rotation = rotation.then_some(true);
                let a = grow(&params).expect("valid parameters").aggregate;
                fractal_dimension_blocks(a.positions(), 16).unwrap().df
            })
            .collect()
    };
    let (spun, spun_error) = mean_and_error(&df(true));
    let (plain, plain_error) = mean_and_error(&df(false));
    eprintln!(
        "Brownian CCA (L = 1) N=1024: Df = {spun:.3} +- {spun_error:.3} spinning, {plain:.3} +- {plain_error:.3} not ({seeds} seeds)"
    );
    let combined = (spun_error * spun_error + plain_error * plain_error).sqrt();
    assert!(
        spun < plain - 3.0 * combined,
        "rotation does not make DLCA fluffier"
    );
    assert!(
        spun > 1.45 - 3.0 * spun_error && spun < 1.55 + 3.0 * spun_error,
        "Df with rotation = {spun} +- {spun_error}"
    );
}
