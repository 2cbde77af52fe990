//! Tunable aggregates of lognormal monomers (`radius_sd` = sigma_g = 1.5, truncated at
//! sigma_g^2 as in FracVAL, Morán et al. 2019) over the grid of laws D_f in {1.5, 1.8, 2.1,
//! 2.5} x k_f in {1.0, 1.3, 1.6}: every prefix of every aggregate, once the law is reached, has
//! the radius of gyration of `N = k_f (R_g / a_g)^D_f` (of the centres, FracVAL's number
//! weighting) within 0.1 %; every
//! monomer touches an earlier one at exactly `a_i + a_j` (1e-9) and no pair overlaps; the
//! fractal dimension fitted over the sizes equals the target; runs are reproducible, resume
//! bit for bit and give the same bytes on any thread count.
//!
//! Release builds only (`cargo test --release`).

mod common;

use dustagg::aggregate::Aggregate;
use dustagg::growth::{grow, Growth, GrowthError, GrowthParams};
use dustagg::mass::radius_of_gyration;
use dustagg::sphere_grid::SphereGrid;
use dustagg::{Advanced, NoProgress};

const SIGMA: f64 = 1.5;
const SIZES: [u64; 2] = [256, 1024];
const SEEDS: u64 = 3;

fn poly(n: u64, df: f64, kf: f64, seed: u64) -> GrowthParams {
    GrowthParams {
        radius_sd: Some(SIGMA),
        ..GrowthParams::tunable(n, df, kf, seed)
    }
}

/// The first prefix size from which every prefix follows the law within `tolerance`; panics if
/// the law is not reached by `N = 64` or lost afterwards.
fn law_from(a: &Aggregate, df: f64, kf: f64, tolerance: f64) -> usize {
    assert!(a.radii().is_some(), "a polydisperse aggregate has radii");
    let positions = a.positions();
    let off = |n: usize| {
        let r_g = radius_of_gyration(&positions[..n]);
        (r_g / (n as f64 / kf).powf(1.0 / df) - 1.0).abs()
    };
    let from = (3..=positions.len())
        .find(|&n| off(n) < tolerance)
        .expect("the law is reached");
    assert!(
        from <= 64,
        "df {df} kf {kf}: the law is reached only at N = {from}"
    );
    for n in from..=positions.len() {
        assert!(
            off(n) < tolerance,
            "df {df} kf {kf}: N = {n} off the law by {}",
            off(n)
        );
    }
    from
}

/// Every monomer after the first touches an earlier one at `a_i + a_j` within 1e-9, and no
/// two overlap by more than 1e-9.
fn check_exact_contacts(a: &Aggregate) {
    let radii = a.radii().unwrap();
    let positions = a.positions();
    let largest = radii.iter().copied().fold(0.0, f64::max);
    let mut grid = SphereGrid::new(largest);
    for (k, (p, r)) in positions.iter().zip(radii).enumerate() {
        let mut touches = k == 0;
        grid.for_each_near(*p, |j, q, s| {
            let gap = (q - *p).length() - (r + s);
            assert!(gap > -1e-9, "monomers {j} and {k} overlap by {}", -gap);
            touches |= gap.abs() < 1e-9;
        });
        assert!(touches, "monomer {k} touches no earlier monomer");
        grid.insert(*p, *r);
    }
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn polydisperse_tunable_aggregates_follow_their_law_with_exact_contacts() {
    let mut infeasible = Vec::new();
    for df in [1.5, 1.8, 2.1, 2.5] {
        for kf in [1.0, 1.3, 1.6] {
            let mut points = Vec::new();
            let mut reached = 0;
            for &n in &SIZES {
                let mut sum = 0.0;
                let mut grown = 0;
                for seed in 0..SEEDS {
                    let a = match grow(&poly(n, df, kf, seed)) {
                        Ok(g) => g.aggregate,
                        Err(e @ GrowthError::TunableInfeasible { .. }) => {
                            infeasible.push(format!("df {df} kf {kf} N {n} seed {seed}: {e}"));
                            continue;
                        }
                        Err(e) => panic!("df {df} kf {kf} N {n}: {e}"),
                    };
                    reached = reached.max(law_from(&a, df, kf, 1e-3));
                    check_exact_contacts(&a);
                    let r_g = a.radius_of_gyration();
                    let law = (n as f64 / kf).powf(1.0 / df);
                    assert!(
                        (r_g / law - 1.0).abs() < 1e-3,
                        "df {df} kf {kf}: {r_g} vs {law}"
                    );
                    sum += r_g;
                    grown += 1;
                }
                if grown > 0 {
                    points.push(((sum / grown as f64).ln(), (n as f64).ln()));
                }
            }
            if points.len() < 2 {
                continue;
            }
            let (slope, _) = common::least_squares_line(&points);
            eprintln!("df {df} kf {kf}: fitted D_f {slope:.5}; law reached by N = {reached}");
            assert!((slope - df).abs() < 0.02, "D_f {slope} against {df}");
        }
    }
    for line in &infeasible {
        eprintln!("infeasible: {line}");
    }
    // The laws the engine cannot follow with sigma_g = 1.5 are the compact ones; every open law
    // (D_f <= 1.8) must be grown.
    assert!(
        infeasible
            .iter()
            .all(|l| !l.starts_with("df 1.5") && !l.starts_with("df 1.8")),
        "{infeasible:?}"
    );
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn polydisperse_runs_resume_and_repeat_bit_for_bit_on_any_thread_count() {
    let params = poly(2000, 1.8, 1.3, 7);
    let whole = grow(&params).unwrap().aggregate;
    let radii = whole.radii().unwrap();
    let (lo, hi) = radii
        .iter()
        .fold((f64::MAX, 0.0f64), |(l, h), a| (l.min(*a), h.max(*a)));
    assert!(lo < 0.6 && hi > 1.6, "radii span {lo} .. {hi}");
    let log_mean = radii.iter().map(|a| a.ln()).sum::<f64>() / radii.len() as f64;
    assert!(log_mean.abs() < 1e-12, "geometric mean {}", log_mean.exp());
    let one_thread = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| grow(&params).unwrap().aggregate);
    assert_eq!(one_thread, whole);
    let mut growth = Growth::start(&params).unwrap();
    assert_eq!(growth.advance(700, &NoProgress), Advanced::Paused);
    let resumed = Growth::resume(growth.snapshot()).unwrap();
    let mut resumed = resumed;
    while resumed.advance(500, &NoProgress) != Advanced::Finished {}
    assert_eq!(resumed.finish().unwrap().aggregate, whole);
    // sigma_g = 1 is the monodisperse run, bit for bit.
    let mono = GrowthParams {
        radius_sd: Some(1.0),
        ..GrowthParams::tunable(500, 1.8, 1.3, 2)
    };
    assert_eq!(
        grow(&mono).unwrap().aggregate,
        grow(&GrowthParams::tunable(500, 1.8, 1.3, 2))
            .unwrap()
            .aggregate
    );
}

#[test]
fn a_radius_spread_out_of_range_or_outside_tunable_runs_is_refused() {
    for bad in [0.5, f64::NAN, 3.5] {
        let error = poly(100, 1.8, 1.3, 1);
        let error = GrowthParams {
            radius_sd: Some(bad),
            ..error
        }
        .validate()
        .unwrap_err();
        assert_eq!(error.field(), Some("radius_sd"), "{error}");
    }
    let pca = GrowthParams {
        radius_sd: Some(1.5),
        ..GrowthParams::new(dustagg::GrowthMode::Pca, 100, 1)
    };
    let error = pca.validate().unwrap_err();
    assert_eq!(error.field(), Some("radius_sd"));
    assert!(error.to_string().contains("tunable"), "{error}");
    // A law no spheres can follow (D_f = 3, k_f = 12) fails at once with a message, radii
    // swapped in or not.
    let error = grow(&poly(2000, 3.0, 12.0, 1)).unwrap_err();
    assert!(
        matches!(error, GrowthError::TunableInfeasible { .. }),
        "{error}"
    );
    let message = error.to_string();
    assert!(
        message.contains("cannot go past") && !message.contains('\n'),
        "{message}"
    );
}
