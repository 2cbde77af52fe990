//! `ch2-surf-effect`: the growth stages of the surface and transition layers.

use super::{missing, monotone, says, Rows, ONE};
use crate::experiments::Column;
use crate::results::Results;

/// `ch2-surf-effect`: the five growth stages of the PCA N_p = 1 run (Fig. `transition`).
pub(super) fn surface_claims(results: &Results, rows: &mut Rows) {
    let stages = results.run(Column::Pca, 1).map(|m| {
        m.stages
            .iter()
            .zip(&m.stage_r_tr_over_r_out)
            .filter_map(|(s, x)| Some((x.as_ref().copied()?, s)))
            .collect::<Vec<_>>()
    });
    let spread = "the +-10% criterion spread of Fig. transition";
    rows.add(
        says(
            "surface-phi-grows",
            "ch2-surf-effect",
            "\"PCA aggregates show a dependence of the global filling factor on the aggregate mass\"",
            "phi_out rises at every stage",
            "The dependence read as phi_out rising with mass (towards the limit 0.15), over the \
             five stages of the N_p = 1 run; rule 5.",
        ),
        match results.run(Column::Pca, 1) {
            Some(m) if m.stages.len() >= 2 => {
                let v: Vec<f64> = m
                    .stages
                    .iter()
                    .map(|s| s.phi_out)
                    .collect();
                monotone(&v, true, &format!("- ({ONE}, its growth stages)"))
            }
            _ => missing("no growth stages"),
        },
    );
    rows.add(
        says(
            "transition-thickens",
            "ch2-surf-effect",
            "\"Accumulation of monomers causes an increase of the outer radius r_out but also causes an increase of the thickness of the outer porous layer r_tr\"",
            "r_tr grows at every stage",
            "Rule 5 over the five stages of the N_p = 1 run (five halvings of its mass).",
        ),
        match &stages {
            Some(s) if s.len() >= 2 => {
                let thickness: Vec<f64> = s
                    .iter()
                    .map(|(x, stage)| x * stage.r_out)
                    .collect();
                monotone(&thickness, true, spread)
            }
            _ => missing("transition layer not found at two stages"),
        },
    );
    rows.add(
        says(
            "transition-shrinks",
            "ch2-surf-effect",
            "\"The thickness of the transition region relative to the outer radius of an aggregate decreases as the growth proceeds\"",
            "r_tr/r_out falls at every stage",
            "Rule 5 (every stage lower than the one before; this row compared only the first and \
             last stage before).",
        ),
        match &stages {
            Some(s) if s.len() >= 2 => {
                let v: Vec<f64> = s.iter().map(|(x, _)| *x).collect();
                monotone(&v, false, spread)
            }
            _ => missing("transition layer not found at two stages"),
        },
    );
    rows.add(
        says(
            "transition-volume-shrinks",
            "ch2-surf-effect",
            "\"Moreover we can show that the volume of the transition region is decreasing\"",
            "V_tr/V falls at every stage",
            "Read as the volume fraction V_tr/V of eq. transition-Vrat, as the next sentences \
             divide by V (the absolute V_tr grows with the aggregate). Rule 5 over the five stages.",
        ),
        match &stages {
            Some(s) if s.len() >= 2 => {
                let v: Vec<f64> = s
                    .iter()
                    .map(|(_, stage)| stage.v_tr_over_v.unwrap_or(f64::NAN))
                    .collect();
                monotone(&v, false, spread)
            }
            _ => missing("transition layer not found at two stages"),
        },
    );
}
