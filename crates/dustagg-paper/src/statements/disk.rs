//! `ch2-relevance`: the disk model of `relevance.rs` against the paper.

use super::{list, missing, monotone, says, Rows};
use crate::claims::{sig, Check};
use crate::relevance::{Relevance, NT_MAX};

pub(super) fn relevance_claims(r: &Relevance, rows: &mut Rows) {
    const SECTION: &str = "ch2-relevance";
    let model = || "- (deterministic model)".to_string();
    for au in [1.0, 10.0] {
        let entries: Vec<_> = r.table.iter().filter(|e| e.au == au).collect();
        let worst = entries.iter().copied().max_by(|a, b| {
            ((a.model - a.table).abs() / a.precision)
                .total_cmp(&((b.model - b.table).abs() / b.precision))
        });
        let id = format!("mdot-model-{au}au");
        let text = format!(
            "Table mdot-model, {au} AU: rho_g, c_s, lambda, T, tau_L of \"a minimum-mass solar nebula model with total mass of 2.5x10^-2 M_sun within 100 AU\" (Sigma ~ r^-1, T ~ r^-0.5)"
        );
        rows.add(
            says(
                &id,
                SECTION,
                &text,
                "each entry +- half its last digit",
                "The caption's disk computed (Sigma ~ r^-1 holding 0.025 M_sun within 100 AU, T ~ \
                 r^-0.5 with Hayashi's 280 K at 1 AU, mu = 2.34, sigma_H2 = 2e-15 cm^2) against \
                 every printed entry; trailing zeros of integers (1230, 280) are not counted as \
                 digits. T at 1 AU is an input.",
            ),
            match worst {
                Some(w) => (
                    entries
                        .iter()
                        .map(|e| format!("{} {} ({})", e.symbol, sig(e.model), sig(e.table)))
                        .collect::<Vec<_>>()
                        .join("; "),
                    model(),
                    Check::Holds {
                        holds: entries
                            .iter()
                            .all(|e| (e.model - e.table).abs() <= e.precision),
                        why: format!(
                            "worst {}: {} from the table's {} (precision {})",
                            w.symbol,
                            sig(w.model - w.table),
                            sig(w.table),
                            sig(w.precision)
                        ),
                    },
                ),
                None => missing("no table"),
            },
        );
    }
    rows.add(
        says(
            "mdot-model-tau-s",
            SECTION,
            "Table mdot-model: \"Smallest eddy turnover time tau_s 1.3/131 [10^3 s]\" with alpha = 10^-2, tau_s = Re^-1/2 tau_L, Re = nu_T / nu_m",
            "1.3e3 s (+-50), 1.31e5 s (+-500)",
            "tau_s from eqs. nu-T and tau-s with the table's own rho_g, c_s, lambda and tau_L at \
             alpha = 1e-2. (The table's values are what alpha = 1e-4 gives; the disk numbers of \
             the report use the equations, as `dustagg disk` does by default.)",
        ),
        if r.tau_s_from_table_gas.is_empty() {
            missing("no table")
        } else {
            let worst = r
                .tau_s_from_table_gas
                .iter()
                .map(|&(_, ours, table, _)| ours / table)
                .fold(f64::INFINITY, f64::min);
            (
                r.tau_s_from_table_gas
                    .iter()
                    .map(|&(au, ours, table, _)| {
                        format!("{au} AU: {} s ({})", sig(ours), sig(table))
                    })
                    .collect::<Vec<_>>()
                    .join("; "),
                model(),
                Check::Holds {
                    holds: r
                        .tau_s_from_table_gas
                        .iter()
                        .all(|&(_, ours, table, precision)| (ours - table).abs() <= precision),
                    why: format!("ours / table down to {}", sig(worst)),
                },
            )
        },
    );
    let v = r.brownian_monomers_cm_s;
    rows.add(
        says(
            "brownian-mm-s",
            SECTION,
            "\"These relative velocities are very low (~mm/s for micron-sized particles)\"",
            "~0.1 cm/s (+-0.5 dex)",
            "Two 0.5 um silicate monomers at 1 AU (the paper calls r0 = 0.5 um monomers 'about \
             micron-sized'); ~mm/s read as 1 mm/s to half a decade (rule 2; this row accepted \
             0.5-10 mm/s before). Read as 'on the mm/s scale' (1-10 mm/s) it would agree.",
        ),
        (
            format!("{} cm/s", sig(v)),
            model(),
            Check::Log {
                paper: 0.1,
                dex: 0.5,
                measured: v,
            },
        ),
    );
    rows.add(
        says(
            "brownian-decreases",
            SECTION,
            "\"... and decrease further for larger sizes\"",
            "falls with size",
            "Two equal PCA aggregates of 1, 10, 100, 1000, 10^4 monomers at 1 AU; rule 5.",
        ),
        {
            let velocities: Vec<f64> = r.brownian_by_size.iter().map(|p| p.1).collect();
            let (text, _, check) = monotone(&velocities, false, "");
            (format!("{text} cm/s"), model(), check)
        },
    );
    rows.add(
        says(
            "st12-small",
            SECTION,
            "\"St12* ~ 1.6 max(tau_1, tau_2)/tau_L for small particles (tau_L >> tau_f)\"",
            "1.6 (+-0.05)",
            "St12*/St1 from our solution of Ormel & Cuzzi's eq. 21d at St1 -> 0.",
        ),
        (
            sig(r.st12_small_ratio),
            model(),
            Check::Near {
                paper: 1.6,
                precision: 0.05,
                measured: r.st12_small_ratio,
                sigma: 0.0,
            },
        ),
    );
    rows.add(
        says(
            "st12-unit",
            SECTION,
            "\"St12* ~ max(tau_1, tau_2)/tau_L for tau_f ~ tau_L\"",
            "1 (one digit: 0.95-1.5)",
            "St12*/St1 from our solution of eq. 21d at St1 = 1 - 1e-6; a factor 1 written without \
             digits covers the numbers that round to 1 (rule 1).",
        ),
        (
            sig(r.st12_unit_ratio),
            model(),
            Check::Range {
                low: 0.95,
                high: 1.5,
                precision: 0.0,
                points: vec![(r.st12_unit_ratio, 0.0)],
            },
        ),
    );
    let big: Vec<&_> = r.accretion.iter().filter(|c| c.n_target >= 1e5).collect();
    let worst = big
        .iter()
        .map(|c| c.fraction_below_1_percent)
        .fold(f64::INFINITY, f64::min);
    rows.add(
        says(
            "mdot-small-projectiles",
            SECTION,
            "\"aggregates made of more than ~10^5 monomers collect over 60% of the total coagulated material from particles of masses smaller than 0.01 of their own\"",
            "> 0.6",
            "1 AU, r0 = 0.5 um silicate, flat mass spectrum, every target from 10^5 to 10^8 \
             monomers (the worst one counts).",
        ),
        (
            format!("min {} over N_t = 1e5..1e8", sig(worst)),
            model(),
            Check::AtLeast {
                bound: 0.6,
                precision: 0.0,
                measured: worst,
                sigma: 0.0,
            },
        ),
    );
    rows.add(
        says(
            "mdot-decoupling",
            SECTION,
            "\"The change in the mass accumulation rate at about N_t ~ 10^5 indicates a change in relative velocities due to decoupling of aggregates from the smallest eddies\" (Fig. mdot)",
            "~1e5 (+-0.5 dex)",
            "Measured as the target whose stopping time reaches the smallest eddy's (St12* = \
             Re^-1/2), 1 AU, r0 = 0.5 um.",
        ),
        match r.decoupling_n_target {
            Some(n) => (
                sig(n),
                model(),
                Check::Log {
                    paper: 1e5,
                    dex: 0.5,
                    measured: n,
                },
            ),
            None => missing("no decoupling found"),
        },
    );
    let line = |au, material, r0| r.line(au, material, r0);
    let onset_text = |o: Option<f64>| o.map_or_else(|| format!("none below {}", sig(NT_MAX)), sig);
    rows.add(
        says(
            "restructuring-fluffier-later",
            SECTION,
            "\"If more fluffy particles form due to hierarchical growth ... relative velocities will decrease, allowing hit-and-stick growth to proceed to even larger masses\"",
            "lower velocity and later onset at phi = 0.02",
            "Aggregates of phi = 0.02 (the hierarchical PCA core of ch2-pca) against the PCA phi = \
             0.15 of Fig. rel-vel: the relative velocity of N_t = 10^4 and N_p = 100, and the onset \
             of restructuring (1 AU, 0.5 um silicate).",
        ),
        match (r.fluffy_onset, line(1.0, "silicate", 0.5).and_then(|l| l.onset)) {
            (Some(fluffy), Some(compact)) => (
                format!(
                    "velocity x{}; onset {} (phi = 0.15: {})",
                    sig(r.fluffy_velocity_ratio),
                    sig(fluffy),
                    sig(compact)
                ),
                model(),
                Check::Holds {
                    holds: r.fluffy_velocity_ratio < 1.0 && fluffy > compact,
                    why: format!("onset x{}", sig(fluffy / compact)),
                },
            ),
            (None, Some(compact)) => (
                format!(
                    "velocity x{}; no onset below {} (phi = 0.15: {})",
                    sig(r.fluffy_velocity_ratio),
                    sig(NT_MAX),
                    sig(compact)
                ),
                model(),
                Check::Holds {
                    holds: r.fluffy_velocity_ratio < 1.0,
                    why: "the onset moves beyond the search".into(),
                },
            ),
            _ => missing("no onset"),
        },
    );
    rows.add(
        says(
            "restructuring-1au-0.5um",
            SECTION,
            "\"Aggregates made of about micron-sized silicate monomers (r0 = 0.5 um) can grow to about N_t = 10^4 grains, before any restructuring can occur\"",
            "~1e4 (+-0.5 dex)",
            "Onset: the smallest target that some projectile brings to E = 5 E_roll (1 AU).",
        ),
        match line(1.0, "silicate", 0.5).and_then(|l| l.onset) {
            Some(n) => (
                sig(n),
                model(),
                Check::Log {
                    paper: 1e4,
                    dex: 0.5,
                    measured: n,
                },
            ),
            None => missing("no onset below the search limit"),
        },
    );
    rows.add(
        says(
            "restructuring-1au-np10",
            SECTION,
            "\"Smaller aggregates, of the order of N_p ~ 10 monomers, have impact energies above the threshold value when they collide with very large targets made of over N_t ~ 10^6 grains\"",
            "~1e6 (+-0.5 dex)",
            "The smallest target that a 10-monomer projectile restructures (1 AU, 0.5 um silicate).",
        ),
        match line(1.0, "silicate", 0.5).and_then(|l| l.restructured_by_10) {
            Some(n) => (
                sig(n),
                model(),
                Check::Log {
                    paper: 1e6,
                    dex: 0.5,
                    measured: n,
                },
            ),
            None => missing("no such target below the search limit"),
        },
    );
    for (r0, bound, text) in [(0.1, 1e6, "0.1 um"), (0.03, 1e7, "300 A")] {
        let onset = line(1.0, "silicate", r0).and_then(|l| l.onset);
        rows.add(
            says(
                &format!("restructuring-1au-{r0}um"),
                SECTION,
                &format!(
                    "\"No restructuring occurs, regardless of the projectile mass, for target aggregates made of ... up to over {} monomers for grain size of {text}\"",
                    sig(bound)
                ),
                &format!("> {}", sig(bound)),
                "",
            ),
            (
                onset_text(onset),
                model(),
                Check::AtLeast {
                    bound,
                    precision: 0.0,
                    measured: onset.unwrap_or(f64::INFINITY),
                    sigma: 0.0,
                },
            ),
        );
    }
    if let (Some(ice), Some(sil)) = (line(1.0, "ice", 0.5), line(1.0, "silicate", 0.5)) {
        let ratio = ice.threshold_energy_erg / sil.threshold_energy_erg;
        rows.add(
            says(
                "restructuring-ice-ratio",
                SECTION,
                "\"The higher surface energy of ice results in a threshold energy higher by about an order of magnitude (... gamma_ice/gamma_sil = 14.8)\"",
                "14.8 (+-0.05)",
                "",
            ),
            (
                sig(ratio),
                model(),
                Check::Near {
                    paper: 14.8,
                    precision: 0.05,
                    measured: ratio,
                    sigma: 0.0,
                },
            ),
        );
    }
    rows.add(
        says(
            "relvel-10au-higher",
            SECTION,
            "\"In this case [10 AU], lower densities ... result in longer stopping times of aggregates and thus higher relative velocities\"",
            "10 AU / 1 AU > 1 for both",
            "Pairs N_t = 10^2, 10^4, 10^6, 10^8 with N_p = N_t/100 (0.5 um silicate): the \
             target's stopping time and the total relative velocity at 10 AU over 1 AU.",
        ),
        if r.ten_au_pairs.is_empty() {
            missing("no pairs")
        } else {
            let stopping: Vec<f64> = r.ten_au_pairs.iter().map(|p| p.stopping_time_ratio).collect();
            let velocity: Vec<f64> = r.ten_au_pairs.iter().map(|p| p.velocity_ratio).collect();
            let low = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
            (
                format!("stopping time x{}; velocity x{}", list(&stopping), list(&velocity)),
                model(),
                Check::Holds {
                    holds: low(&stopping) > 1.0 && low(&velocity) > 1.0,
                    why: format!(
                        "lowest ratios {} (stopping time), {} (velocity), pairs N_t/N_p = {}",
                        sig(low(&stopping)),
                        sig(low(&velocity)),
                        r.ten_au_pairs
                            .iter()
                            .map(|p| format!("{}/{}", sig(p.n_target), sig(p.n_projectile)))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                },
            )
        },
    );
    rows.add(
        says(
            "restructuring-10au",
            SECTION,
            "\"The onset of restructuring at 10 AU, however, is only slightly different. The maximum number of monomers that can be reached without the onset of restructuring is only slightly smaller\"",
            "slightly below 1 (taken as 10^-0.5 to 1)",
            "Onset at 10 AU over onset at 1 AU (0.5 um silicate); 'slightly smaller' on the log-log \
             Fig. rel-vel taken as less than half a decade below (rule 2's half decade; this row \
             used 0.3 before).",
        ),
        match (
            line(10.0, "silicate", 0.5).and_then(|l| l.onset),
            line(1.0, "silicate", 0.5).and_then(|l| l.onset),
        ) {
            (Some(ten), Some(one)) => (
                format!("{} ({} / {})", sig(ten / one), sig(ten), sig(one)),
                model(),
                Check::Range {
                    low: 10f64.powf(-0.5),
                    high: 1.0,
                    precision: 0.0,
                    points: vec![(ten / one, 0.0)],
                },
            ),
            _ => missing("no onset at 1 or 10 AU"),
        },
    );
    let smallest_onset = r
        .thresholds
        .iter()
        .filter_map(|l| l.onset)
        .fold(f64::INFINITY, f64::min);
    rows.add(
        says(
            "restructuring-several-orders",
            SECTION,
            "\"These results show that dust aggregates can grow several orders of magnitude in mass before any restructuring can occur\"",
            ">= 1e3 (several taken as at least three orders)",
            "The smallest onset of any line of Fig. rel-vel (both radii, both materials, the \
             three monomer sizes); 'several' taken as at least three orders of magnitude.",
        ),
        (
            onset_text(smallest_onset.is_finite().then_some(smallest_onset)),
            model(),
            Check::AtLeast {
                bound: 1e3,
                precision: 0.0,
                measured: smallest_onset,
                sigma: 0.0,
            },
        ),
    );
    rows.add(
        says(
            "restructuring-alpha-1e-4",
            SECTION,
            "\"For the parameter alpha = 10^-4 particles will grow to masses about two orders of magnitude larger\"",
            "100x (+-0.5 dex)",
            "Onset at alpha = 1e-4 over that at 1e-2 (1 AU, 0.5 um silicate).",
        ),
        match (
            r.onset_alpha_1e4,
            line(1.0, "silicate", 0.5).and_then(|l| l.onset),
        ) {
            (Some(weak), Some(one)) => (
                format!("{}x ({} / {})", sig(weak / one), sig(weak), sig(one)),
                model(),
                Check::Log {
                    paper: 100.0,
                    dex: 0.5,
                    measured: weak / one,
                },
            ),
            _ => missing("no onset"),
        },
    );
}
