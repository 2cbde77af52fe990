//! `ch2-cca`: the CCA column.

use super::{
    core_sigma, df_range, flatness_claim, largest_ratio_at_most_one, list, missing, monotone, over,
    relative_scatter, says, worst_near_one, Rows, ALL_NP, FLAT_READING, ONE,
};
use crate::claims::{sig, Check};
use crate::experiments::Column;
use crate::measure::Measured;
use crate::results::Results;

/// `ch2-cca`.
pub(super) fn cca_claims(results: &Results, rows: &mut Rows) {
    let pca = |np: u64| results.run(Column::Pca, np);
    let cca = |np: u64| results.run(Column::Cca, np);
    let both = |np: u64| pca(np).zip(cca(np));
    let large = [16u64, 32, 64, 128, 256];
    rows.add(
        says(
            "cca-projectiles-fluffier",
            "ch2-cca",
            "\"The filling factor of these particles [CCA] ... is lower than that of PCA clusters of equal mass\"",
            "phi_p(CCA) / phi_p(PCA) < 1",
            "Checked for N_p >= 16: at N_p = 2 the projectiles are the same dimer, and at 4 and 8 \
             the paper itself says they 'hardly differ' (row cca-projectile-phi-4-8).",
        ),
        match over(&large, both) {
            Some(pairs) => {
                let ratios: Vec<(f64, f64)> = pairs
                    .iter()
                    .map(|(p, c)| {
                        let r = c.phi_p / p.phi_p;
                        (r, r * (c.phi_p_err / c.phi_p).hypot(p.phi_p_err / p.phi_p))
                    })
                    .collect();
                largest_ratio_at_most_one(&ratios, "s.e. of the largest ratio")
            }
            None => missing("runs missing"),
        },
    );
    rows.add(
        says(
            "cca-phi-decreases",
            "ch2-cca",
            "\"All particles have an approximately spherical shape and indicate an increase of porosity with increasing bullet mass\"",
            "phi_out falls at every doubling of N_p",
            "Porosity 1 - phi_out; rule 5 over the CCA column, N_p = 1 .. 256.",
        ),
        match over(&ALL_NP, |np| cca(np).map(|m| m.phi_out)) {
            Some(v) => monotone(&v, false, &format!("- ({ONE} per N_p)")),
            None => missing("CCA runs missing"),
        },
    );
    rows.add(
        says(
            "cca-size-similar",
            "ch2-cca",
            "\"Even though the total mass of aggregates made of fractal (CCA) bullets is lower, the size ... is very similar to or even larger than in the case of PCA projectiles\"",
            "r_out(CCA) / r_out(PCA) >= 0.9 (taken)",
            "Panels B-F of Figs. CCA-img-nr and PCA-img-nr (N_p = 4, 16, 32, 64, 256); size read \
             as r_out; 'very similar' taken as within 10%, 'or even larger' needs no upper bound.",
        ),
        match over(&[4, 16, 32, 64, 256], both) {
            Some(pairs) => {
                let ratios: Vec<f64> = pairs.iter().map(|(p, c)| c.r_out / p.r_out).collect();
                (
                    list(&ratios),
                    format!("- ({ONE} each)"),
                    Check::AtLeast {
                        bound: 0.9,
                        precision: 0.0,
                        measured: ratios.iter().copied().fold(f64::INFINITY, f64::min),
                        sigma: 0.0,
                    },
                )
            }
            None => missing("runs missing"),
        },
    );
    let phi_out_ratio = |sizes: &[u64]| {
        over(sizes, |np| {
            let (p, c) = both(np)?;
            Some(c.phi_out / p.phi_out)
        })
    };
    let identical = |ratios: Option<Vec<f64>>| match ratios {
        Some(r) => worst_near_one(&r, 0.05, list(&r), format!("- ({ONE} each)")),
        None => missing("runs missing"),
    };
    rows.add(
        says(
            "cca-equals-pca-1-2",
            "ch2-cca",
            "\"For monomer and dimer bullets, the agglomerates are obviously identical since the bullets are identical as well\"",
            "phi_out ratio 1 (taken as +-5%)",
            "'Identical' taken as phi_out within 5%, as in cca-equals-pca-4-8. At N_p = 1 both \
             columns are the same run; the dimer runs draw their projectiles from different \
             streams, so they are equal in distribution, not bit for bit.",
        ),
        identical(phi_out_ratio(&[1, 2])),
    );
    rows.add(
        says(
            "cca-equals-pca-4-8",
            "ch2-cca",
            "\"even for quadrumer and octomer bullets, the filling factors of the final aggregates are identical both for CCA and PCA bullets\"",
            "phi_out ratio 1 (taken as +-5%)",
            "'Identical' taken as within 5% (lines that coincide in Fig. ff-vs-np); the CCA-4 and \
             CCA-8 runs of Table agg-mass are smaller than the PCA ones.",
        ),
        identical(phi_out_ratio(&[4, 8])),
    );
    rows.add(
        says(
            "cca-projectile-phi-4-8",
            "ch2-cca",
            "\"the filling factors of bullets themselves hardly differ from each other at these small sizes\" (N_p = 4, 8)",
            "phi_p ratio 1 (taken as +-10%)",
            "'Hardly differ' taken as within 10% (the paper's transition-layer 10%).",
        ),
        match over(&[4, 8], |np| {
            let (p, c) = both(np)?;
            Some(c.phi_p / p.phi_p)
        }) {
            Some(r) => worst_near_one(
                &r,
                0.10,
                list(&r),
                "- (means over the regenerated projectiles)".into(),
            ),
            None => missing("runs missing"),
        },
    );
    rows.add(
        says(
            "cca-differs-from-16",
            "ch2-cca",
            "\"Starting at N_p >= 2^4, the differences between the targets do become significant\" (\"the global filling factor ... is much lower now\")",
            "phi_out(CCA) / phi_out(PCA) < 0.95 (taken)",
            "'Significant' read as outside the +-5% band that 'identical' is given in \
             cca-equals-pca-4-8, on the low side ('much lower').",
        ),
        match phi_out_ratio(&large) {
            Some(r) => (
                list(&r),
                format!("- ({ONE} each)"),
                Check::AtMost {
                    bound: 0.95,
                    precision: 0.0,
                    measured: r.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                    sigma: 0.0,
                },
            ),
            None => missing("runs missing"),
        },
    );
    rows.add(
        says(
            "cca-core-decreases",
            "ch2-cca",
            "\"An increasing projectile size results in a decrease of the central filling factor\"",
            "phi_core falls at every doubling of N_p",
            "Rule 5: phi_core (r < r_out/2) of the CCA column at N_p = 1 .. 256.",
        ),
        match over(&ALL_NP, |np| cca(np).map(|m| m.phi_core)) {
            Some(v) => monotone(&v, false, &format!("- ({ONE} per N_p)")),
            None => missing("CCA runs missing"),
        },
    );
    rows.add(
        says(
            "cca-core-below-pca-32-256",
            "ch2-cca",
            "\"For large CCA projectiles (N_p = 2^5 ... 2^8) the filling factor decreases below the values obtained in the case of PCA projectiles\"",
            "phi_core(CCA) / phi_core(PCA) < 1",
            "The central filling factor (r < r_out/2), the quantity of Fig. CCAdensity-shells-nr.",
        ),
        match over(&[32, 64, 128, 256], |np| {
            let (p, c) = both(np)?;
            let r = c.phi_core / p.phi_core;
            Some((r, r * (core_sigma(c) / c.phi_core).hypot(core_sigma(p) / p.phi_core)))
        }) {
            Some(r) => largest_ratio_at_most_one(&r, "propagated core-shell s.e., largest ratio"),
            None => missing("runs missing"),
        },
    );
    rows.add(
        says(
            "cca-core-phi-256",
            "ch2-cca",
            "\"The aggregate made of the largest bullets has a central filling factor phi = 10^-2\"",
            "0.01 (one digit: 0.0095-0.015)",
            "10^-2 = 0.01 has one significant digit: the numbers that round to it (rule 1), \
             0.0095 to 0.015, asymmetric because below 0.01 the last digit is the 0.001 one. This \
             row used +-0.0025 before. The next row, 'about a factor 2 lower', tests the same \
             number against the PCA core.",
        ),
        match cca(256) {
            Some(m) => {
                let s = core_sigma(m);
                (
                    sig(m.phi_core),
                    format!("{} ({ONE}: s.e. of the core shells)", sig(s)),
                    Check::Range {
                        low: 0.0095,
                        high: 0.015,
                        precision: 0.0,
                        points: vec![(m.phi_core, s)],
                    },
                )
            }
            None => missing("no run"),
        },
    );
    rows.add(
        says(
            "cca-core-factor-2",
            "ch2-cca",
            "\"... about a factor 2 lower than the value obtained for the corresponding PCA projectiles\" (N_p = 256)",
            "2 (+-0.5)",
            "",
        ),
        match both(256) {
            Some((p, c)) => {
                let ratio = p.phi_core / c.phi_core;
                let s = ratio * (core_sigma(p) / p.phi_core).hypot(core_sigma(c) / c.phi_core);
                (
                    sig(ratio),
                    format!("{} (propagated core-shell s.e.)", sig(s)),
                    Check::Near {
                        paper: 2.0,
                        precision: 0.5,
                        measured: ratio,
                        sigma: s,
                    },
                )
            }
            None => missing("no N_p = 256 runs"),
        },
    );
    let scatter = |m: &Measured| relative_scatter(m, 0.0, 0.2);
    rows.add(
        says(
            "cca-core-noise",
            "ch2-cca",
            "\"The more irregular structure of the CCA projectiles also causes the stronger 'noise' in the filling factor in the inner regions of aggregates at r < 0.2 r_out\"",
            "scatter(CCA) > scatter(PCA)",
            "Noise measured as the standard deviation of the 1 r0 shells' phi within 0.2 r_out \
             over their mean, CCA-256 against PCA-256 (the aggregates the paragraph discusses).",
        ),
        match both(256) {
            Some((p, c)) => {
                let (sp, sc) = (scatter(p), scatter(c));
                (
                    format!("{} (CCA) vs {} (PCA)", sig(sc), sig(sp)),
                    format!("- ({ONE} each)"),
                    Check::Holds {
                        holds: sc > sp,
                        why: format!("ratio {}", sig(sc / sp)),
                    },
                )
            }
            None => missing("no N_p = 256 runs"),
        },
    );
    rows.add(
        says(
            "cca-core-flat",
            "ch2-cca",
            "\"The filling factor in a final agglomerate is approximately constant throughout the inner half of the aggregate's radius\"",
            "outer core / inner core = 1 (taken as +-10%)",
            FLAT_READING,
        ),
        flatness_claim(results, Column::Cca),
    );
    rows.add(
        says(
            "cca-df",
            "ch2-cca",
            "\"the fractal dimension determined for these hierarchical aggregates is very close to D_f = 3.0\"",
            "3.0 (taken as +-0.1)",
            "'Very close' taken as 2.9-3.1, each value within 2 sigma of that range.",
        ),
        df_range(results, Column::Cca, 2.9, 3.1, 0.0),
    );
}
