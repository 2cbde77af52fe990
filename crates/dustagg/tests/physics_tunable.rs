//! Tunable aggregates (Filippov et al. 2000) over the grid of laws, monodisperse:
//! every aggregate's radius of gyration on the law `N = k_f (R_g / r0)^D_f`, exact contacts,
//! and the fractal dimension fitted over several sizes equal to the target.
//!
//! Release builds only (`cargo test --release`).

mod common;

use dustagg::contact::check_contacts;
use dustagg::growth::{grow, GrowthError, GrowthParams};

const SIZES: [u64; 3] = [256, 1024, 4096];

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn tunable_aggregates_follow_their_law_at_every_size() {
    for df in [1.5, 1.8, 2.1, 2.5] {
        for kf in [1.0, 1.3, 1.6] {
            let mut points = Vec::new();
            for &n in &SIZES {
                let mut sum = 0.0;
                for seed in 0..4 {
                    let a = grow(&GrowthParams::tunable(n, df, kf, seed))
                        .unwrap_or_else(|e| panic!("df {df} kf {kf} N {n}: {e}"))
                        .aggregate;
                    let r_g = a.radius_of_gyration();
                    let law = (n as f64 / kf).powf(1.0 / df);
                    assert!(
                        (r_g / law - 1.0).abs() < 1e-3,
                        "df {df} kf {kf} N {n} seed {seed}: R_g {r_g} against {law}"
                    );
                    let check = check_contacts(a.positions(), 1e-9).unwrap();
                    assert!(check.is_valid(a.len(), 1e-9), "{check:?}");
                    sum += r_g;
                }
                points.push(((sum / 4.0f64).ln(), (n as f64).ln()));
            }
            // ln N = ln k_f + D_f ln <R_g> over the sizes.
            let (slope, intercept) = common::least_squares_line(&points);
            let prefactor = intercept.exp();
            eprintln!("target df {df} kf {kf}: fitted D_f {slope:.5}, k_f {prefactor:.5}");
            assert!((slope - df).abs() < 0.02, "D_f {slope} against {df}");
            assert!(
                (prefactor / kf - 1.0).abs() < 0.02,
                "k_f {prefactor} against {kf}"
            );
        }
    }
}

#[test]
fn laws_no_aggregate_of_unit_spheres_can_follow_fail_with_a_message() {
    // D_f = 2.1, k_f = 2.5 asks three monomers for R_g = 1.09; a touching triangle, the most
    // compact, has 1.15.
    let error = grow(&GrowthParams::tunable(100, 2.1, 2.5, 1)).unwrap_err();
    assert!(
        matches!(error, GrowthError::TunableInfeasible { placed: 2, .. }),
        "{error}"
    );
    assert_eq!(error.field(), Some("df"));
    assert!(
        error.to_string().contains("cannot go past 2 monomers"),
        "{error}"
    );
}
