//! `ch2-tooth`: toothing of the projectiles into the aggregate, and the zeta fit.

use super::{list, missing, monotone, over, says, spearman, Rows, Value, ONE, PROJECTILE_NP};
use crate::claims::{sig, Check};
use crate::experiments::Column;
use crate::measure::Measured;
use crate::results::Results;
use dustagg::analysis::ZetaFit;

/// `ch2-tooth`.
pub(super) fn tooth_claims(results: &Results, rows: &mut Rows) {
    let run = |c: Column, np: u64| results.run(c, np);
    let fractal: Vec<&Measured> = [Column::Cca, Column::CcaRotation]
        .into_iter()
        .flat_map(|c| PROJECTILE_NP.iter().filter_map(move |&np| run(c, np)))
        .collect();
    rows.add(
        says(
            "tooth-ratio-rises",
            "ch2-tooth",
            "\"The deviation from the phi/phi_p = 0.15 line is evidently increasing with decreasing filling factor. The exception of PCA particles ...\"",
            "rank correlation of phi_core/phi_p with phi_p < 0",
            "Rule 5 for a scatter: the CCA and CCA^a runs with N_p >= 2 (Fig. tooth a without the \
             PCA points the paper excepts); 'evidently' is not given a number.",
        ),
        if fractal.len() >= 3 {
            let x: Vec<f64> = fractal.iter().map(|m| m.phi_p).collect();
            let y: Vec<f64> = fractal.iter().map(|m| m.phi_core / m.phi_p).collect();
            let rho = spearman(&x, &y);
            (
                format!("Spearman {} over {} runs", sig(rho), x.len()),
                format!("- ({ONE} per run)"),
                Check::Holds {
                    holds: rho < 0.0,
                    why: format!("rho = {}", sig(rho)),
                },
            )
        } else {
            missing("fewer than 3 CCA runs")
        },
    );
    rows.add(
        says(
            "cca-projectile-phi-falls",
            "ch2-tooth",
            "\"CCA projectiles on the other hand have a fractal nature and thus their filling factor decreases with increasing size\"",
            "phi_p falls at every doubling of N_p",
            "Rule 5 over the CCA projectiles of N_p = 2 .. 256.",
        ),
        match over(&PROJECTILE_NP, |np| run(Column::Cca, np).map(|m| m.phi_p)) {
            Some(v) => monotone(&v, false, "s.e. of each mean in the runs table"),
            None => missing("CCA runs missing"),
        },
    );
    rows.add(
        says(
            "cca-ratio-rises",
            "ch2-tooth",
            "\"This results in a continuous increase of the ratio of the aggregate to the projectile filling factor\"",
            "phi_core/phi_p rises at every doubling of N_p",
            "Rule 5 over the CCA runs of N_p = 2 .. 256. The paper itself notes a 'flattening in \
             Fig. tooth a' at the end, 'probably caused by chance effects'.",
        ),
        match over(&PROJECTILE_NP, |np| {
            run(Column::Cca, np).map(|m| m.phi_core / m.phi_p)
        }) {
            Some(v) => monotone(&v, true, &format!("- ({ONE} per N_p)")),
            None => missing("CCA runs missing"),
        },
    );
    rows.add(
        says(
            "zeta",
            "ch2-tooth",
            "\"phi = 0.15 phi_p - zeta phi_p log phi_p, where zeta = 0.368 +- 0.012 is a constant obtained from the least square fit\"",
            "0.368 +- 0.012",
            "Fitted to the 16 non-rotating runs with N_p >= 2 (PCA and CCA, the interpolated \
             CCA-128 included), residuals in phi. The paper does not name the log's base: log10 \
             reproduces its value, ln gives about 0.4 times it. The margin is 2 sigma of both \
             errors combined.",
        ),
        zeta_claim(results.zeta.as_ref()),
    );
    rows.add(
        says(
            "tooth-pca-above-cca",
            "ch2-tooth",
            "\"PCA particles are characterized by rather large toothing radii, meaning that the penetration must be relatively shallow\"",
            "r_tooth/r_out(PCA) > r_tooth/r_out(CCA)",
            "'Rather large' read against the fractal projectiles the paragraph contrasts them \
             with: PCA above CCA at every N_p = 16 .. 256, where the projectiles differ (at 4 and \
             8 they 'hardly differ').",
        ),
        match over(&[16, 32, 64, 128, 256], |np| {
            Some(run(Column::Pca, np)?.r_tooth_over_r_out? - run(Column::Cca, np)?.r_tooth_over_r_out?)
        }) {
            Some(d) => (
                format!("PCA - CCA: {}", list(&d)),
                format!("- ({ONE} each)"),
                Check::Holds {
                    holds: d.iter().all(|&x| x > 0.0),
                    why: format!(
                        "smallest difference {}",
                        sig(d.iter().copied().fold(f64::INFINITY, f64::min))
                    ),
                },
            ),
            None => missing("toothing radius undefined"),
        },
    );
    rows.add(
        says(
            "tooth-pca-128-256",
            "ch2-tooth",
            "\"the average penetration depth is relatively deep (r_tooth/r_out < 0.65 for N_p >= 2^7)\"",
            "< 0.65",
            "",
        ),
        {
            let values: Vec<f64> = [128u64, 256]
                .iter()
                .filter_map(|&np| run(Column::Pca, np)?.r_tooth_over_r_out)
                .collect();
            let samples = run(Column::Pca, 256).map_or(0, |m| m.samples);
            match values.iter().copied().reduce(f64::max) {
                Some(max) if values.len() == 2 => (
                    list(&values),
                    format!("- ({ONE} each; {samples} regenerated projectiles)"),
                    Check::AtMost {
                        bound: 0.65,
                        precision: 0.0,
                        measured: max,
                        sigma: 0.0,
                    },
                ),
                _ => missing("toothing radius undefined"),
            }
        },
    );
    rows.add(
        says(
            "tooth-pca-rises",
            "ch2-tooth",
            "\"the toothing radius increases very steeply for PCA particles\"",
            "r_tooth/r_out rises at every doubling of N_p",
            "Rule 5 over the PCA projectiles of N_p = 2 .. 256 where the toothing radius is \
             defined; 'very steeply' is not given a number.",
        ),
        {
            let v: Vec<f64> = PROJECTILE_NP
                .iter()
                .filter_map(|&np| run(Column::Pca, np)?.r_tooth_over_r_out)
                .collect();
            monotone(&v, true, &format!("- ({ONE} per N_p)"))
        },
    );
    rows.add(
        says(
            "tooth-cca-deepens",
            "ch2-tooth",
            "\"Fractal projectiles on the other hand show very different behavior. In this case the penetration depth increases with the increasing size\"",
            "1 - r_tooth/r_out rises at every doubling of N_p",
            "Penetration depth read as (r_out - r_tooth)/r_out (\"a low toothing radius means that \
             the penetration is deep\"); rule 5 over the CCA projectiles of N_p = 2 .. 256 where it \
             is defined. The paper notes a 'final increase of the relative toothing radius for CCA \
             aggregates', 'probably caused by chance effects'.",
        ),
        {
            let v: Vec<f64> = PROJECTILE_NP
                .iter()
                .filter_map(|&np| Some(1.0 - run(Column::Cca, np)?.r_tooth_over_r_out?))
                .collect();
            monotone(&v, true, &format!("- ({ONE} per N_p)"))
        },
    );
    rows.add(
        says(
            "tooth-cca-256",
            "ch2-tooth",
            "\"the penetration depth increases with the increasing size up to 70% of their outer radius for largest aggregates (N_p = 2^8)\"",
            "penetration depth 0.7 r_out (+-0.05)",
            "Read as the penetration depth (r_out - r_tooth)/r_out = 0.7, i.e. r_tooth/r_out = 0.3. \
             The sentence is about the depth, which 'increases with the increasing size'; the \
             paper calls a low toothing radius a deep penetration and writes the PCA case as \
             r_tooth/r_out < 0.65 for a 'relatively deep' one. This row read r_tooth/r_out = 0.7 \
             before, which would make the CCA penetration shallower than the PCA one.",
        ),
        match run(Column::Cca, 256).and_then(|m| m.r_tooth_over_r_out) {
            Some(v) => (
                format!("{} (r_tooth/r_out = {})", sig(1.0 - v), sig(v)),
                format!("- ({ONE})"),
                Check::Near {
                    paper: 0.7,
                    precision: 0.05,
                    measured: 1.0 - v,
                    sigma: 0.0,
                },
            ),
            None => missing("toothing radius undefined"),
        },
    );
    for (id, column, paper, text, what) in [
        (
            "cca-projectile-df",
            Column::Cca,
            2.0,
            "\"these [CCA particles] formed without rotation have D_f ~ 2.0\"",
            "without rotation",
        ),
        (
            "rot-projectile-df",
            Column::CcaRotation,
            1.5,
            "\"CCA particles formed in the presence of rotation are characterized by D_f ~ 1.5\"",
            "with rotation",
        ),
    ] {
        rows.add(
            says(
                id,
                "ch2-tooth",
                text,
                &format!("{paper:.1} (+-0.05)"),
                &format!(
                    "Measured on the regenerated CCA 256-mer projectiles {what} (the largest of \
                     the runs): eq. Df over each projectile's sub-cluster blocks of >= 16 \
                     monomers, averaged."
                ),
            ),
            match run(column, 256).and_then(|m| Some((m.projectile_df?, m.projectile_df_err?))) {
                Some((df, err)) => (
                    sig(df),
                    format!(
                        "{} (s.e. over {} projectiles)",
                        sig(err),
                        run(column, 256).map_or(0, |m| m.samples)
                    ),
                    Check::Near {
                        paper,
                        precision: 0.05,
                        measured: df,
                        sigma: err,
                    },
                ),
                None => missing("no N_p = 256 projectiles"),
            },
        );
    }
}

fn zeta_claim(fit: Option<&ZetaFit>) -> Value {
    match fit {
        Some(f) => {
            let e = f.phi_log10;
            (
                format!("{} (log10; ln gives {})", sig(e.zeta), sig(f.phi_ln.zeta)),
                format!(
                    "{} (fit s.e., {} aggregates; margin uses both errors)",
                    sig(e.zeta_err),
                    f.points
                ),
                Check::Near {
                    paper: 0.368,
                    precision: 0.0005,
                    measured: e.zeta,
                    sigma: e.zeta_err.hypot(0.012),
                },
            )
        }
        None => missing("zeta fit failed"),
    }
}
