//! Tunable cluster-cluster aggregates (`tunable_method = "cc"`, FracVAL's method: Morán et
//! al. 2019) over the grid of laws D_f in {1.5, 1.8, 2.1, 2.5} x k_f in {1.0, 1.3, 1.6}, of
//! equal monomers and of lognormal ones (sigma_g = 1.5): the aggregate is a hierarchy of
//! contiguous blocks, found here from the positions alone, whose every joined block follows
//! `N = k_f (R_g / a)^D_f` to 1e-9; contacts are exact, nothing overlaps, the aggregate is
//! connected and keeps every drawn monomer; runs give the same bytes on one thread and two
//! and resume bit for bit. A last test measures what the method changes against the
//! particle-cluster one: the shape (the spread of the gyration tensor's eigenvalues).
//!
//! Release builds only (`cargo test --release`).

use dustagg::analysis::filling::principal_moments;
use dustagg::contact::check_sphere_contacts;
use dustagg::growth::{default_subcluster_size, grow, Growth, GrowthError, GrowthParams};
use dustagg::mass::{center_of_mass, radius_of_gyration, second_moments_about};
use dustagg::math::Point;
use dustagg::{Advanced, NoProgress};
use glam::DMat3;

const LAWS: [(f64, f64); 12] = [
    (1.5, 1.0),
    (1.5, 1.3),
    (1.5, 1.6),
    (1.8, 1.0),
    (1.8, 1.3),
    (1.8, 1.6),
    (2.1, 1.0),
    (2.1, 1.3),
    (2.1, 1.6),
    (2.5, 1.0),
    (2.5, 1.3),
    (2.5, 1.6),
];

fn cc(n: u64, df: f64, kf: f64, seed: u64, sigma: Option<f64>) -> GrowthParams {
    GrowthParams {
        radius_sd: sigma,
        ..GrowthParams::tunable(n, df, kf, seed)
    }
    .with_cluster_cluster(None)
}

/// Relative distance of the `R_g` of `block` from the law.
fn off_law(block: &[Point], df: f64, kf: f64) -> f64 {
    let law = (block.len() as f64 / kf).powf(1.0 / df);
    (radius_of_gyration(block) / law - 1.0).abs()
}

/// Splits `positions[lo..hi]` into the two contiguous blocks it was joined from: the first
/// split where each part is either at most `sub` monomers (a subcluster) or follows the law
/// (to 1e-6 by running sums, then checked directly to 1e-9). Returns the number of
/// subclusters found; panics where a block of more than `sub` monomers has no such split.
fn subclusters(
    positions: &[Point],
    sums: &[(Point, f64)],
    (lo, hi): (usize, usize),
    sub: usize,
    law: (f64, f64),
) -> usize {
    if hi - lo <= sub {
        return 1;
    }
    let (df, kf) = law;
    let approx_off = |a: usize, b: usize| {
        let m = (b - a) as f64;
        let s1 = sums[b].0 - sums[a].0;
        let s2 = sums[b].1 - sums[a].1;
        let r_g = (s2 / m - s1.length_squared() / (m * m)).max(0.0).sqrt();
        (r_g / (m / kf).powf(1.0 / df) - 1.0).abs()
    };
    let fits = |a: usize, b: usize| b - a <= sub || approx_off(a, b) < 1e-6;
    let split = (lo + 1..hi)
        .find(|&m| fits(lo, m) && fits(m, hi))
        .unwrap_or_else(|| panic!("block {lo}..{hi} is no join of two blocks on the law"));
    for (a, b) in [(lo, split), (split, hi)] {
        if b - a > sub {
            let off = off_law(&positions[a..b], df, kf);
            assert!(off < 1e-9, "joined block {a}..{b} off the law by {off}");
        }
    }
    subclusters(positions, sums, (lo, split), sub, law)
        + subclusters(positions, sums, (split, hi), sub, law)
}

/// Checks one aggregate of a cluster-cluster run; `drawn` are the radii the particle-cluster
/// run of the same seed placed (the same draws, in another order).
fn check(grown: &dustagg::growth::Grown, drawn: Option<&[f64]>) {
    let p = &grown.params;
    let (n, df, kf) = (p.final_size() as usize, p.df.unwrap(), p.kf.unwrap());
    let a = &grown.aggregate;
    let positions = a.positions();
    assert_eq!(positions.len(), n);
    let off = off_law(positions, df, kf);
    assert!(
        off < 1e-9,
        "df {df} kf {kf} N {n}: R_g off the law by {off}"
    );
    let mut sums = vec![(Point::ZERO, 0.0)];
    for x in positions {
        let (s1, s2) = *sums.last().unwrap();
        sums.push((s1 + *x, s2 + x.length_squared()));
    }
    let sub = p.subcluster_monomers() as usize;
    let leaves = subclusters(positions, &sums, (0, n), sub, (df, kf));
    assert_eq!(
        leaves,
        n.div_ceil(sub),
        "df {df} kf {kf} N {n}: subclusters"
    );
    let check = check_sphere_contacts(positions, a.radii(), 1e-9).unwrap();
    assert!(check.is_valid(n, 1e-9), "df {df} kf {kf} N {n}: {check:?}");
    assert_eq!(check.components, 1);
    if let Some(drawn) = drawn {
        let mut mine = a.radii().unwrap().to_vec();
        let mut theirs = drawn.to_vec();
        mine.sort_by(f64::total_cmp);
        theirs.sort_by(f64::total_cmp);
        assert_eq!(mine, theirs, "the monomers are those drawn");
    }
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn every_join_follows_the_law_with_exact_contacts() {
    let mut failed = Vec::new();
    let mut grown_count = 0;
    for sigma in [None, Some(1.5)] {
        for (df, kf) in LAWS {
            for n in [256, 1024] {
                for seed in 0..2 {
                    let params = cc(n, df, kf, seed, sigma);
                    match grow(&params) {
                        Ok(g) => {
                            let drawn = sigma.map(|s| {
                                let pc = GrowthParams {
                                    radius_sd: Some(s),
                                    ..GrowthParams::tunable(n, df, kf, seed)
                                };
                                // The particle-cluster run of a compact law may fail; its
                                // radii are the same draws either way, so try a lax law.
                                let pc = grow(&pc).or_else(|_| {
                                    grow(&GrowthParams {
                                        radius_sd: Some(s),
                                        ..GrowthParams::tunable(n, 1.8, 1.3, seed)
                                    })
                                });
                                pc.unwrap().aggregate.radii().unwrap().to_vec()
                            });
                            check(&g, drawn.as_deref());
                            grown_count += 1;
                        }
                        Err(e @ GrowthError::TunableJoinInfeasible { .. }) => {
                            assert_eq!(e.field(), Some("df"));
                            failed.push(format!(
                                "sigma {sigma:?} df {df} kf {kf} N {n} seed {seed}: {e}"
                            ));
                        }
                        Err(e) => panic!("df {df} kf {kf} N {n}: {e}"),
                    }
                }
            }
        }
    }
    eprintln!("{grown_count} grown, {} infeasible", failed.len());
    for line in &failed {
        eprintln!("infeasible: {line}");
    }
    // Every law up to D_f = 2.1 is grown, equal or lognormal monomers.
    assert!(failed.iter().all(|l| l.contains("df 2.5")), "{failed:#?}");
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn runs_repeat_on_any_thread_count_and_resume_bit_for_bit() {
    for sigma in [None, Some(1.5)] {
        let params = cc(3000, 1.8, 1.3, 5, sigma);
        let on = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| grow(&params).unwrap())
        };
        let (one, two) = (on(1), on(2));
        assert_eq!(one.aggregate, two.aggregate);
        assert_eq!(one.stats, two.stats);
        let mut growth = Growth::start(&params).unwrap();
        assert_eq!(growth.advance(1100, &NoProgress), Advanced::Paused);
        // Through the checkpoint's bytes, as a file would carry it.
        let bytes = dustagg::io::checkpoint_to_bytes(&growth.snapshot());
        let checkpoint = dustagg::io::checkpoint_from_bytes(&bytes).unwrap();
        assert_eq!(checkpoint.params(), &params);
        let mut resumed = Growth::resume(checkpoint).unwrap();
        while resumed.advance(700, &NoProgress) != Advanced::Finished {}
        let resumed = resumed.finish().unwrap();
        assert_eq!(resumed.aggregate, one.aggregate);
        assert_eq!(resumed.stats, one.stats);
        // Another seed is another aggregate.
        assert_ne!(
            grow(&cc(3000, 1.8, 1.3, 6, sigma)).unwrap().aggregate,
            one.aggregate
        );
    }
}

/// The gyration tensor's smallest eigenvalue over its largest (1: isotropic, 0: a line).
fn flatness(positions: &[Point]) -> f64 {
    let [xx, yy, zz, xy, xz, yz] = second_moments_about(positions, center_of_mass(positions));
    let g = DMat3::from_cols_array(&[xx, xy, xz, xy, yy, yz, xz, yz, zz]);
    let [lo, _, hi] = principal_moments(g);
    lo / hi
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn cluster_cluster_aggregates_are_less_elongated_than_particle_cluster_ones() {
    // D_f = 1.8, k_f = 1.3, N = 2048: both methods put the aggregate exactly on the law; the
    // particle-cluster one grows it as a near line (each monomer must go out to the distance
    // the law asks), the cluster-cluster one as joined blobs.
    const SEEDS: u64 = 16;
    let stats = |method_cc: bool| {
        let values: Vec<f64> = (0..SEEDS)
            .map(|seed| {
                let pc = GrowthParams::tunable(2048, 1.8, 1.3, seed);
                let params = if method_cc {
                    pc.with_cluster_cluster(None)
                } else {
                    pc
                };
                flatness(grow(&params).unwrap().aggregate.positions())
            })
            .collect();
        let m = values.len() as f64;
        let mean = values.iter().sum::<f64>() / m;
        let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (m - 1.0);
        (mean, (var / m).sqrt())
    };
    let (pc, pc_err) = stats(false);
    let (cc, cc_err) = stats(true);
    eprintln!("lambda_min / lambda_max: pc {pc:.4} +- {pc_err:.4}, cc {cc:.4} +- {cc_err:.4}");
    let err = (pc_err.powi(2) + cc_err.powi(2)).sqrt();
    assert!(
        cc - pc > 3.0 * err,
        "pc {pc} +- {pc_err}, cc {cc} +- {cc_err}"
    );
}

#[test]
fn cluster_cluster_fields_are_checked() {
    assert_eq!(default_subcluster_size(40), 5);
    assert_eq!(default_subcluster_size(256), 25);
    assert_eq!(default_subcluster_size(10_000), 50);
    let pca = GrowthParams {
        subcluster_size: Some(10),
        ..GrowthParams::new(dustagg::GrowthMode::Pca, 100, 1)
    };
    assert_eq!(pca.validate().unwrap_err().field(), Some("subcluster_size"));
    let pc = GrowthParams {
        subcluster_size: Some(10),
        ..GrowthParams::tunable(100, 1.8, 1.3, 1)
    };
    assert_eq!(pc.validate().unwrap_err(), GrowthError::SubclusterWithoutCc);
    let tiny = GrowthParams::tunable(100, 1.8, 1.3, 1).with_cluster_cluster(Some(1));
    assert_eq!(
        tiny.validate().unwrap_err(),
        GrowthError::BadSubclusterSize { value: 1 }
    );
    // A run no larger than one subcluster is that subcluster; a law no unit spheres can
    // follow fails in it, naming it.
    let error =
        grow(&GrowthParams::tunable(40, 2.1, 2.5, 1).with_cluster_cluster(None)).unwrap_err();
    assert!(
        matches!(error, GrowthError::TunableJoinInfeasible { ref stage, .. } if stage.contains("subcluster 0 of 8")),
        "{error}"
    );
    assert_eq!(error.field(), Some("df"));
}

#[test]
fn parameters_without_a_method_are_particle_cluster() {
    // Files and checkpoints written before the field existed store no method: they read as
    // `pc`, and a `pc` run still writes no field.
    let pc = GrowthParams::tunable(100, 1.8, 1.3, 1);
    let json = serde_json::to_string(&pc).unwrap();
    assert!(
        !json.contains("tunable_method") && !json.contains("subcluster"),
        "{json}"
    );
    let read: GrowthParams = serde_json::from_str(&json).unwrap();
    assert_eq!(read.tunable_method(), dustagg::growth::TunableMethod::Pc);
    let cc = pc.with_cluster_cluster(Some(20));
    let json = serde_json::to_string(&cc).unwrap();
    assert!(json.contains("\"tunable_method\":\"cc\""), "{json}");
    assert_eq!(serde_json::from_str::<GrowthParams>(&json).unwrap(), cc);
}
