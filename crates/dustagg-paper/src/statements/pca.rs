//! `ch2-pca`: the PCA column.

use super::{
    core_sigma, df_range, flatness_claim, missing, monotone, over, relative_scatter, says, Rows,
    ALL_NP, FLAT_READING, ONE,
};
use crate::claims::{sig, Check};
use crate::experiments::Column;
use crate::results::Results;

/// `ch2-pca`.
pub(super) fn pca_claims(results: &Results, rows: &mut Rows) {
    let run = |np: u64| results.run(Column::Pca, np);
    rows.add(
        says(
            "pca-reference-5e5",
            "ch2-pca",
            "\"This particle [N_p = 1] consists of approximately N ~ 5x10^5 monomers\"",
            "5e5 (+-0.5e5)",
            "",
        ),
        match run(1) {
            Some(m) => (
                sig(m.n as f64),
                "- (exact count)".into(),
                Check::Near {
                    paper: 5e5,
                    precision: 0.5e5,
                    measured: m.n as f64,
                    sigma: 0.0,
                },
            ),
            None => missing("no PCA N_p = 1 run"),
        },
    );
    rows.add(
        says(
            "pca-256-over-6e6",
            "ch2-pca",
            "\"The largest aggregate consists of over N = 6x10^6 monomers\"",
            "> 6e6",
            "",
        ),
        match run(256) {
            Some(m) => (
                sig(m.n as f64),
                "- (exact count)".into(),
                Check::AtLeast {
                    bound: 6e6,
                    precision: 0.0,
                    measured: m.n as f64,
                    sigma: 0.0,
                },
            ),
            None => missing("no PCA N_p = 256 run"),
        },
    );
    rows.add(
        says(
            "pca-256-26000-projectiles",
            "ch2-pca",
            "\"... but merely ~26000 projectiles (each consisting of 256 grains)\"",
            "26000 (+-500)",
            "",
        ),
        match results.experiment(Column::Pca, 256) {
            Some(e) => (
                e.projectiles.to_string(),
                "- (exact count)".into(),
                Check::Near {
                    paper: 26_000.0,
                    precision: 500.0,
                    measured: e.projectiles as f64,
                    sigma: 0.0,
                },
            ),
            None => missing("no PCA N_p = 256 run"),
        },
    );
    let pair = run(1).zip(run(256));
    rows.add(
        says(
            "pca-mass-ratio",
            "ch2-pca",
            "\"The mass difference between the largest (Fig. F, N_p = 256) and the smallest (Fig. A, N_p = 1) aggregates is about one order of magnitude\"",
            "10x (+-0.5 dex)",
            "",
        ),
        match pair {
            Some((a, b)) => {
                let ratio = b.n as f64 / a.n as f64;
                (
                    format!("{}x", sig(ratio)),
                    "- (exact counts)".into(),
                    Check::Log {
                        paper: 10.0,
                        dex: 0.5,
                        measured: ratio,
                    },
                )
            }
            None => missing("no PCA N_p = 1 and 256 runs"),
        },
    );
    rows.add(
        says(
            "pca-size-ratio",
            "ch2-pca",
            "\"The physical size also differs about one order of magnitude\"",
            "10x (+-0.5 dex)",
            "Size read as the outer radius r_out (the extent the panels' scale bars measure).",
        ),
        match pair {
            Some((a, b)) => {
                let ratio = b.r_out / a.r_out;
                (
                    format!("{}x ({} -> {} r0)", sig(ratio), sig(a.r_out), sig(b.r_out)),
                    format!("- ({ONE} each)"),
                    Check::Log {
                        paper: 10.0,
                        dex: 0.5,
                        measured: ratio,
                    },
                )
            }
            None => missing("no PCA N_p = 1 and 256 runs"),
        },
    );
    rows.add(
        says(
            "pca-phi-decreases",
            "ch2-pca",
            "\"Also the overall filling factor decreases as the projectile size increases\"",
            "phi_out falls at every doubling of N_p",
            "Rule 5: phi_out of the PCA column at N_p = 1 .. 256 (Fig. ff-vs-np, solid black).",
        ),
        match over(&ALL_NP, |np| run(np).map(|m| m.phi_out)) {
            Some(v) => monotone(&v, false, &format!("- ({ONE} per N_p)")),
            None => missing("PCA runs missing"),
        },
    );
    rows.add(
        says(
            "pca-projectile-phi-256",
            "ch2-pca",
            "\"The filling factor of the PCA projectiles decreases from one (for monomers) to about 0.04 (for 256-mers)\"",
            "about 0.04 (+-0.005)",
            "",
        ),
        match run(256) {
            Some(m) if m.phi_p < 1.0 => (
                sig(m.phi_p),
                format!("{} (s.e. over {} projectiles)", sig(m.phi_p_err), m.samples),
                Check::Near {
                    paper: 0.04,
                    precision: 0.005,
                    measured: m.phi_p,
                    sigma: m.phi_p_err,
                },
            ),
            _ => missing("no PCA N_p = 256 run"),
        },
    );
    rows.add(
        says(
            "pca-projectile-phi-stabilizes",
            "ch2-pca",
            "\"... and clearly stabilizes at about this value\"",
            "stable (change from N_p = 128 to 256 taken as < 10%)",
            "'Stabilizes' needs a number: a change of less than 10% over the last doubling, the \
             10% the paper uses for the onset of its transition layer.",
        ),
        match (run(128), run(256)) {
            (Some(a), Some(b)) => {
                let change = (a.phi_p - b.phi_p) / b.phi_p;
                let sigma = (a.phi_p_err.hypot(b.phi_p_err)) / b.phi_p;
                (
                    format!(
                        "{:+.1}% ({} -> {})",
                        100.0 * change,
                        sig(a.phi_p),
                        sig(b.phi_p)
                    ),
                    format!("{:.1}% (s.e. of both means)", 100.0 * sigma),
                    Check::Near {
                        paper: 0.0,
                        precision: 0.10,
                        measured: change,
                        sigma,
                    },
                )
            }
            _ => missing("no PCA N_p = 128 and 256 runs"),
        },
    );
    rows.add(
        says(
            "pca-phi-drop",
            "ch2-pca",
            "\"The filling factor of the aggregates ... decreases by over an order of magnitude as the PCA projectile mass increases from 1 to 256 monomers\"",
            "> 10x",
            "",
        ),
        match pair {
            Some((a, b)) => {
                let ratio = a.phi_out / b.phi_out;
                (
                    format!("{}x ({} -> {})", sig(ratio), sig(a.phi_out), sig(b.phi_out)),
                    format!("- ({ONE} each)"),
                    Check::AtLeast {
                        bound: 10.0,
                        precision: 0.0,
                        measured: ratio,
                        sigma: 0.0,
                    },
                )
            }
            None => missing("no PCA N_p = 1 and 256 runs"),
        },
    );
    rows.add(
        says(
            "pca-phi-keeps-falling",
            "ch2-pca",
            "\"Moreover, the decrease of the overall filling factor does not slow down as in the case of projectiles\"",
            "not stable (change from N_p = 128 to 256 taken as >= 10%)",
            "The complement of pca-projectile-phi-stabilizes: the projectiles count as stable when \
             phi_p changes by less than 10% from N_p = 128 to 256, so 'does not slow down as in the \
             case of projectiles' is read as phi_out still changing by at least 10% there.",
        ),
        match (run(128), run(256)) {
            (Some(a), Some(b)) => {
                let change = (a.phi_out - b.phi_out) / b.phi_out;
                (
                    format!(
                        "{:+.1}% ({} -> {})",
                        100.0 * change,
                        sig(a.phi_out),
                        sig(b.phi_out)
                    ),
                    format!("- ({ONE} each)"),
                    Check::AtLeast {
                        bound: 0.10,
                        precision: 0.0,
                        measured: change,
                        sigma: 0.0,
                    },
                )
            }
            _ => missing("no PCA N_p = 128 and 256 runs"),
        },
    );
    rows.add(
        says(
            "pca-core-flat",
            "ch2-pca",
            "\"The filling factor is roughly constant throughout the inner region of aggregates\"",
            "outer core / inner core = 1 (taken as +-10%)",
            FLAT_READING,
        ),
        flatness_claim(results, Column::Pca),
    );
    rows.add(
        says(
            "pca-core-noise-rises",
            "ch2-pca",
            "\"These local density variations increase with increasing projectile mass\"",
            "shell scatter rises at every doubling of N_p",
            "Variations measured as the standard deviation over the mean of the 1 r0 shells' phi \
             at 0.1-0.5 r_out; rule 5 over the PCA column, N_p = 1 .. 256.",
        ),
        match over(&ALL_NP, |np| run(np).map(|m| relative_scatter(m, 0.1, 0.5))) {
            Some(v) => monotone(&v, true, &format!("- ({ONE} per N_p)")),
            None => missing("PCA runs missing"),
        },
    );
    rows.add(
        says(
            "pca-core-similar-128-256",
            "ch2-pca",
            "\"The core density structure of two aggregates made of the largest projectiles (N_p = 128 and N_p = 256) is very similar\"",
            "equal (taken as within 10%)",
            "'Very similar' taken as core filling factors (r < r_out/2) within 10% of each other \
             (the paper's transition-layer 10%).",
        ),
        match (run(128), run(256)) {
            (Some(a), Some(b)) => {
                let change = a.phi_core / b.phi_core - 1.0;
                let sigma = (a.phi_core / b.phi_core)
                    * (core_sigma(a) / a.phi_core).hypot(core_sigma(b) / b.phi_core);
                (
                    format!(
                        "{:+.1}% ({} vs {})",
                        100.0 * change,
                        sig(a.phi_core),
                        sig(b.phi_core)
                    ),
                    format!("{:.1}% (propagated core-shell s.e.)", 100.0 * sigma),
                    Check::Near {
                        paper: 0.0,
                        precision: 0.10,
                        measured: change,
                        sigma,
                    },
                )
            }
            _ => missing("no PCA N_p = 128 and 256 runs"),
        },
    );
    for np in [128u64, 256] {
        rows.add(
            says(
                &format!("pca-core-phi-{np}"),
                "ch2-pca",
                &format!(
                    "\"filling factor in the inner region has the value of about phi ~ 0.02\" (N_p = {np})"
                ),
                "about 0.02 (+-0.005)",
                "",
            ),
            match run(np) {
                Some(m) => {
                    let s = core_sigma(m);
                    (
                        sig(m.phi_core),
                        format!("{} ({ONE}: s.e. of the core shells)", sig(s)),
                        Check::Near {
                            paper: 0.02,
                            precision: 0.005,
                            measured: m.phi_core,
                            sigma: s,
                        },
                    )
                }
                None => missing("no run"),
            },
        );
    }
    rows.add(
        says(
            "pca-core-two-step",
            "ch2-pca",
            "\"we would expect phi = 0.04*0.15 = 0.006. The fact that the true value is much closer to 0.15^2 [= 0.0225]...\" (N_p = 256)",
            "closer to 0.0225",
            "",
        ),
        match run(256) {
            Some(m) => {
                let (a, b) = ((m.phi_core - 0.0225).abs(), (m.phi_core - 0.006).abs());
                (
                    sig(m.phi_core),
                    format!("{} ({ONE})", sig(core_sigma(m))),
                    Check::Holds {
                        holds: a < b,
                        why: format!("{} from 0.0225, {} from 0.006", sig(a), sig(b)),
                    },
                )
            }
            None => missing("no run"),
        },
    );
    rows.add(
        says(
            "pca-monomer-core-0.15",
            "ch2-pca",
            "\"The formation of the projectiles from monomers through PCA growth causes a filling factor of 0.15\"",
            "0.15 (+-0.005)",
            "Measured as the core filling factor (r < r_out/2) of the N_p = 1 run, its \
             constant-density part; its phi_out is lower because of the transition layer, which \
             ch2-surf-effect says vanishes in the limit where phi reaches \"about 0.15\".",
        ),
        match run(1) {
            Some(m) => {
                let s = core_sigma(m);
                (
                    sig(m.phi_core),
                    format!("{} ({ONE}: s.e. of the core shells)", sig(s)),
                    Check::Near {
                        paper: 0.15,
                        precision: 0.005,
                        measured: m.phi_core,
                        sigma: s,
                    },
                )
            }
            None => missing("no PCA N_p = 1 run"),
        },
    );
    rows.add(
        says(
            "pca-df",
            "ch2-pca",
            "\"The fractal dimension oscillates between D_f = 2.9 and D_f = 3.0\"",
            "2.9-3.0 (one decimal: +-0.05)",
            "",
        ),
        df_range(results, Column::Pca, 2.9, 3.0, 0.05),
    );
}
