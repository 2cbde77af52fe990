//! `ch2-results`: the sizes of the largest runs.

use super::{list, missing, says, Rows};
use crate::claims::Check;
use crate::experiments::Column;
use crate::results::Results;

/// `ch2-results`: the sizes of the largest runs.
pub(super) fn results_claims(results: &Results, rows: &mut Rows) {
    let largest = [Column::Pca, Column::Cca];
    let n256: Option<Vec<f64>> = largest
        .iter()
        .map(|&c| results.run(c, 256).map(|m| m.n as f64))
        .collect();
    rows.add(
        says(
            "size-256-about-6.5e6",
            "ch2-results",
            "\"the largest aggregates ... reaching about 6.5x10^6 monomers for the aggregates grown from 256-mers\"",
            "about 6.5e6 (+-0.05e6)",
            "Both N_p = 256 columns (PCA, CCA). Table agg-mass itself gives 25,900 x 256 = 6.63e6 and \
             26,500 x 256 = 6.78e6 monomers; the runs follow the table, so at full size this row \
             compares the text with the table.",
        ),
        match n256 {
            Some(n) => (
                list(&n),
                "- (exact counts)".into(),
                Check::Range {
                    low: 6.5e6,
                    high: 6.5e6,
                    precision: 0.05e6,
                    points: n.iter().map(|&x| (x, 0.0)).collect(),
                },
            ),
            None => missing("no N_p = 256 runs"),
        },
    );
    let k256: Option<Vec<f64>> = largest
        .iter()
        .map(|&c| results.experiment(c, 256).map(|e| e.projectiles as f64))
        .collect();
    rows.add(
        says(
            "size-256-25000-projectiles",
            "ch2-results",
            "\"The growth of largest particles is limited to 25000 projectiles\"",
            "25000 (+-500)",
            "'Largest particles' read as the N_p = 256 runs (PCA, CCA); 25000 has two significant \
             digits. The table gives 25,900 and 26,500 projectiles, which the runs follow.",
        ),
        match k256 {
            Some(k) => (
                list(&k),
                "- (exact counts)".into(),
                Check::Range {
                    low: 25_000.0,
                    high: 25_000.0,
                    precision: 500.0,
                    points: k.iter().map(|&x| (x, 0.0)).collect(),
                },
            ),
            None => missing("no N_p = 256 runs"),
        },
    );
}
