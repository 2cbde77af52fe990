//! BA (BPCA), BAM1 and BAM2 ensembles against those of Shen, Draine & Johnson (2008, ApJ 689,
//! 260): mean radius of gyration (and the porosity from it), coordination numbers, and the
//! fractal dimension and prefactor of `N = k_f (R_g / r0)^D_f` over N = 2^6 .. 2^14.
//!
//! The reference is Draine's own ensembles: the 16 target files per type and size that his
//! `agglom` code (Shen et al.'s) wrote, as distributed with the GGADT code (repository
//! `johnh2o2/ggadt`, `data/clusters/{BA,BAM1,BAM2}.N.k.targ`). Each file's header gives the
//! principal moments `alpha_j` (in `0.4 M a_eff^2`, monomer self-moments included), from which
//! the point-mass `R_g^2 = (3/5) N^(2/3) <alpha> - 3/5` (in `r0`); the constants below are
//! their mean and standard error over the 16 files. The files of N = 4096 are left out: all
//! three types there are markedly looser than at 1024 (BA porosity 0.888 against 0.866,
//! where BPCA's stays at 0.86-0.87 from N = 64 to 2^14, here and in the literature).
//!
//! Release builds only (`cargo test --release`). Tolerances are three combined standard
//! errors of the two ensemble means.

mod common;
use common::mean_and_error;

use dustagg::analysis::coordination_number;
use dustagg::growth::{grow, GrowthMode, GrowthParams};

const SEEDS: u64 = 16;
const SIZES: [u64; 5] = [1 << 6, 1 << 8, 1 << 10, 1 << 12, 1 << 14];

/// One row of the table: the ensemble at one size.
struct Row {
    n: u64,
    /// Mean radius of gyration and its standard error.
    r_g: (f64, f64),
    /// `1 - N / R_c^3` with `R_c = sqrt(5/3) <R_g>`, and its standard error.
    porosity: (f64, f64),
    /// Mean coordination number and its standard error.
    coordination: (f64, f64),
}

fn ensemble(mode: GrowthMode, n: u64) -> Row {
    let (mut r_g, mut coordination) = (Vec::new(), Vec::new());
    for seed in 0..SEEDS {
        let a = grow(&GrowthParams::new(mode, n, seed))
            .expect("valid parameters")
            .aggregate;
        r_g.push(a.radius_of_gyration());
        coordination.push(coordination_number(a.positions()).expect("indexable"));
    }
    let r_g = mean_and_error(&r_g);
    let r_c = (5.0f64 / 3.0).sqrt() * r_g.0;
    let phi = n as f64 / r_c.powi(3);
    Row {
        n,
        r_g,
        porosity: (1.0 - phi, 3.0 * phi * r_g.1 / r_g.0),
        coordination: mean_and_error(&coordination),
    }
}

/// Least-squares `ln N = ln k_f + D_f ln <R_g>` over the rows: `(D_f, k_f)`.
fn fractal_fit(rows: &[Row]) -> (f64, f64) {
    let points: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| (r.r_g.0.ln(), (r.n as f64).ln()))
        .collect();
    let (df, intercept) = common::least_squares_line(&points);
    (df, intercept.exp())
}

/// `agglom`'s ensembles: (N, mean point-mass `R_g`, its standard error) over 16 files each,
/// for BA, BAM1 and BAM2 (see the module documentation).
const AGGLOM_R_G: [[(u64, f64, f64); 3]; 3] = [
    [
        (64, 6.0351, 0.1422),
        (256, 9.6008, 0.1084),
        (1024, 15.2364, 0.0853),
    ],
    [
        (64, 4.7776, 0.0613),
        (256, 7.8917, 0.0630),
        (1024, 12.7613, 0.0509),
    ],
    [
        (64, 4.0259, 0.0436),
        (256, 6.7488, 0.0458),
        (1024, 11.1141, 0.0557),
    ],
];

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn ba_bam1_bam2_porosity_and_coordination() {
    let modes = [GrowthMode::Pca, GrowthMode::Bam1, GrowthMode::Bam2];
    let table: Vec<Vec<Row>> = modes
        .iter()
        .map(|&mode| SIZES.iter().map(|&n| ensemble(mode, n)).collect())
        .collect();
    for (mode, rows) in modes.iter().zip(&table) {
        let (df, kf) = fractal_fit(rows);
        eprintln!("{mode:?}: D_f = {df:.3}, k_f = {kf:.3} (fit of <R_g> over N = 2^6 .. 2^14)");
        for r in rows {
            eprintln!(
                "  N = {:6}: <R_g> = {:8.3} +- {:.3}, P = {:.4} +- {:.4}, phi_c = {:.4}, coordination = {:.4} +- {:.4}",
                r.n, r.r_g.0, r.r_g.1, r.porosity.0, r.porosity.1, 1.0 - r.porosity.0,
                r.coordination.0, r.coordination.1
            );
        }
    }
    for (k, &n) in SIZES.iter().enumerate() {
        let n_f = n as f64;
        let [ba, bam1, bam2] = [&table[0][k], &table[1][k], &table[2][k]];
        // BA is a tree: N - 1 contacts, exactly, in every aggregate.
        assert!(ba.coordination.1 < 1e-12);
        assert!((ba.coordination.0 - 2.0 * (n_f - 1.0) / n_f).abs() < 1e-12);
        // Every BAM1 monomer after the second rolls to two contacts (`4 - 6/N`), bar a rare
        // site that touches a third by chance; every BAM2 monomer after the third to three
        // (`6 - 12/N`), bar the few whose two-contact circle meets no third monomer (0.5% of
        // them at N = 2^14) and the few sites touching four.
        assert!(
            bam1.coordination.0 >= 4.0 - 6.0 / n_f - 1e-9
                && bam1.coordination.0 < 4.0 - 6.0 / n_f + 0.01,
            "N = {n}: BAM1 coordination {:?}",
            bam1.coordination
        );
        assert!(
            (bam2.coordination.0 - (6.0 - 12.0 / n_f)).abs() < 0.03,
            "N = {n}: BAM2 coordination {:?}",
            bam2.coordination
        );
        // Migration compacts: porosity falls from BA to BAM1 to BAM2 at every size.
        for (more, less) in [(ba, bam1), (bam1, bam2)] {
            let sigma = (more.porosity.1.powi(2) + less.porosity.1.powi(2)).sqrt();
            assert!(
                more.porosity.0 - less.porosity.0 > 3.0 * sigma,
                "N = {n}: {:?} vs {:?}",
                more.porosity,
                less.porosity
            );
        }
    }
    // Against agglom's ensembles, size by size.
    for (rows, reference) in table.iter().zip(&AGGLOM_R_G) {
        for &(n, r_g, error) in reference {
            let ours = rows.iter().find(|r| r.n == n).expect("size in the table");
            let sigma = (ours.r_g.1.powi(2) + error.powi(2)).sqrt();
            eprintln!(
                "N = {n}: <R_g> {:.3} +- {:.3} against agglom's {r_g:.3} +- {error:.3} ({:+.1} sigma)",
                ours.r_g.0,
                ours.r_g.1,
                (ours.r_g.0 - r_g) / sigma
            );
            assert!(
                (ours.r_g.0 - r_g).abs() < 3.0 * sigma,
                "N = {n}: <R_g> = {:?} against agglom's {r_g} +- {error}",
                ours.r_g
            );
        }
    }
    // BA at N = 2^14 against the BPCA literature (phi_c 0.13-0.15, Kozasa et al. 1992, as in
    // physics_growth).
    let ba = table[0][SIZES.len() - 1].porosity;
    assert!(
        ba.0 > 0.85 - 3.0 * ba.1 && ba.0 < 0.87 + 3.0 * ba.1,
        "BA P = {ba:?}"
    );
}
