//! First-passage jumps of Brownian walks (`walk = "jumps"`, `growth::jumps`) against the
//! exact-step walk (`walk = "steps"`), and the distance bound they rely on
//! (`distance_bound::DistanceBound`) against a brute-force twin.
//!
//! - The bound never exceeds the true distance to the nearest point, and is within a small
//!   factor of it, on random, clustered and random-walk point sets; within 8 r0 of the points
//!   (where the finest level answers) it is short of the distance by less than the diagonal of
//!   a 2 r0 cell.
//! - With jumps, aggregates are exact hit-and-stick aggregates in every mode (PCA, CCA,
//!   hierarchical, with and without rotation), jumps are made where the walk is short against
//!   the target, the thread count changes no byte, and a resumed run equals an uninterrupted
//!   one.
//! - In the ballistic limit (`L = 10^6`) no jump is ever allowed (a jump needs a free ball of
//!   four steps), so both walks give the same bytes.
//! - Release only: ensembles of 16 seeds grown with jumps and with steps give the same `D_f`
//!   and `phi_c` within four combined standard errors of the mean (the tolerance of
//!   `brownian_limits.rs`), for DLA at `L = 10` and `L = 1`, DLCA at `L = 1`, and DLCA with
//!   rotation at `L = 1`. The seeds of the two walks differ, so the comparison is between
//!   independent ensembles.

mod common;
use common::checkpoints::{finish_from, grow_on_threads as on_threads, grow_with_snapshots};
use common::{mean_and_error, random_ball, random_walk};

use dustagg::analysis::{fractal_dimension_blocks, fractal_dimension_stages, growth_stages};
use dustagg::contact::check_contacts;
use dustagg::distance_bound::DistanceBound;
use dustagg::growth::{grow, GrowthMode, GrowthParams, ProjectileKind, Stop, WalkKind};
use dustagg::math::Point;
use dustagg::rng::{event_stream, StreamKind};
use rand::RngExt;
use rayon::prelude::*;

fn brute_force_distance(points: &[Point], q: Point) -> f64 {
    points
        .iter()
        .map(|p| (*p - q).length())
        .fold(f64::INFINITY, f64::min)
}

/// The bound against the brute force: never above it; over queries at true distances of
/// 8-200 r0, never below a fifth of it less 8 r0 and on average at least 0.4 of it.
/// A query point about a random one of `points`, offset within the cube of half-edge
/// `spread` scaled by a squared uniform (so that near points are frequent).
fn query_near(rng: &mut impl rand::Rng, points: &[Point], spread: f64) -> Point {
    points[rng.random_range(0..points.len())]
        + Point::new(
            rng.random_range(-spread..spread),
            rng.random_range(-spread..spread),
            rng.random_range(-spread..spread),
        ) * rng.random::<f64>().powi(2)
}

#[test]
fn distance_bound_is_a_lower_bound_and_reasonably_tight() {
    let mut rng = event_stream(3, StreamKind::Analysis, 1);
    let sets: Vec<Vec<Point>> = vec![
        random_ball(300, 60.0, 1),
        random_walk(2000, 2),
        random_ball(50, 5.0, 3)
            .into_iter()
            .chain(
                random_ball(50, 5.0, 4)
                    .into_iter()
                    .map(|p| p + Point::splat(120.0)),
            )
            .collect(),
    ];
    for (s, points) in sets.iter().enumerate() {
        // Built one point at a time, queried as it grows.
        let mut bound = DistanceBound::new();
        let (mut ratios, mut tight) = (Vec::new(), 0usize);
        for (i, p) in points.iter().enumerate() {
            bound.insert(*p);
            let prefix = &points[..=i];
            if i % 7 != 0 {
                continue;
            }
            for _ in 0..20 {
                let q = query_near(&mut rng, prefix, 150.0);
                let d = brute_force_distance(prefix, q);
                let b = bound.lower_bound(q);
                assert!(b <= d, "set {s}: bound {b} above distance {d} at {q}");
                if (8.0..200.0).contains(&d) {
                    assert!(b >= d / 5.0 - 8.0, "set {s}: bound {b} for distance {d}");
                    ratios.push(b / d);
                    tight += usize::from(b >= 0.5 * d);
                }
            }
        }
        let (mean, _) = mean_and_error(&ratios);
        eprintln!(
            "set {s}: {} queries, mean bound / distance {mean:.3}, {:.2} at least half",
            ratios.len(),
            tight as f64 / ratios.len() as f64
        );
        assert!(
            ratios.len() > 100 && mean >= 0.4,
            "set {s}: mean ratio {mean}"
        );
        // Without the finest levels (the walks of two clusters keep cells of 4 r0 and up) the
        // bound stays below the distance, and as tight as the full one (above) on the scale
        // of its finest cells.
        for finest in 1..=2 {
            let coarse = DistanceBound::from_points_from_level(points, finest);
            let cell = dustagg::distance_bound::FINEST_CELL * f64::from(1u32 << finest);
            for _ in 0..2000 {
                let q = query_near(&mut rng, points, 60.0);
                let d = brute_force_distance(points, q);
                let b = coarse.lower_bound(q);
                assert!(
                    b <= d,
                    "set {s}, level {finest}: bound {b} above distance {d}"
                );
                assert!(
                    b >= d / 5.0 - 4.0 * cell,
                    "set {s}, level {finest}: bound {b} for distance {d}"
                );
            }
        }
    }
}

/// Near the points the finest level answers: it keeps each cell's squared distance to the
/// nearest point, rounded down to 1/4 r0^2, so at true distance `d < 8` the bound is at least
/// `sqrt((d - 2 sqrt 3)^2 - 1/4)` (the cell's distance is at least `d` less the cell's
/// diagonal). A bound from cell counts alone (the coarser levels' Chebyshev distances) falls
/// below that along the diagonals.
#[test]
fn distance_bound_is_within_a_cell_diagonal_near_the_points() {
    let mut rng = event_stream(5, StreamKind::Analysis, 2);
    let diagonal = 2.0 * 3f64.sqrt();
    for (s, points) in [random_ball(400, 40.0, 6), random_walk(3000, 7)]
        .iter()
        .enumerate()
    {
        let bound = DistanceBound::from_points(points);
        let mut shortfalls = Vec::new();
        while shortfalls.len() < 4000 {
            let q = query_near(&mut rng, points, 12.0);
            let d = brute_force_distance(points, q);
            if !(0.0..8.0).contains(&d) {
                continue;
            }
            let b = bound.lower_bound(q);
            let least = ((d - diagonal).max(0.0).powi(2) - 0.25).max(0.0).sqrt();
            assert!(b <= d, "set {s}: bound {b} above distance {d} at {q}");
            assert!(
                b >= least * (1.0 - 1e-9),
                "set {s}: bound {b} at distance {d} (at least {least}) at {q}"
            );
            shortfalls.push(d - b);
        }
        let (mean, error) = mean_and_error(&shortfalls);
        eprintln!("set {s}: distance - bound within 8 r0: {mean:.3} +- {error:.3} r0");
    }
}

fn with_walk(params: GrowthParams, walk: WalkKind) -> GrowthParams {
    params.with_walk(walk)
}

/// Short-step runs of every mode, with jumps.
fn jump_runs() -> Vec<GrowthParams> {
    let mut runs = Vec::new();
    for rotation in [None, Some(true)] {
        let mut these = vec![
            GrowthParams::new(GrowthMode::Pca, 600, 21).with_brownian(1.0),
            GrowthParams::new(GrowthMode::Cca, 256, 22).with_brownian(1.0),
        ];
        for kind in [ProjectileKind::Pca, ProjectileKind::Cca] {
            let p = GrowthParams::hierarchical(kind, 8, Stop::Projectiles(60), 23);
            these.push(p.with_brownian(1.0));
        }
        for mut p in these {
            p.rotation = rotation;
            runs.push(p);
        }
    }
    runs
}

#[test]
fn jumping_walks_stick_exactly_in_every_mode_and_on_any_thread_count() {
    for params in jump_runs() {
        assert_eq!(params.walk, Some(WalkKind::Jumps));
        let one = on_threads(1, &params);
        let a = &one.aggregate;
        assert_eq!(a.len() as u64, params.final_size(), "{params:?}");
        let check = check_contacts(a.positions(), 1e-9).expect("indexable");
        assert!(check.is_valid(a.len(), 1e-9), "{params:?}: {check:?}");
        assert!(one.stats.jumps > 0, "{params:?}: no jump made");
        let two = on_threads(2, &params);
        assert_eq!(
            (a, one.stats),
            (&two.aggregate, two.stats),
            "{params:?}: thread count matters"
        );
    }
}

#[test]
fn resumed_jumping_runs_equal_uninterrupted_ones() {
    for p in [
        GrowthParams::new(GrowthMode::Pca, 500, 31).with_brownian(1.0),
        GrowthParams::new(GrowthMode::Cca, 256, 32).with_brownian(1.0),
    ] {
        let (whole, snapshots) = grow_with_snapshots(&p, 100);
        assert!(!snapshots.is_empty());
        assert_eq!(whole.aggregate, grow(&p).unwrap().aggregate);
        for checkpoint in snapshots {
            let resumed = finish_from(checkpoint);
            assert_eq!(
                (resumed.aggregate, resumed.stats),
                (whole.aggregate.clone(), whole.stats)
            );
        }
    }
}

#[test]
fn in_the_ballistic_limit_jumps_and_steps_give_the_same_bytes() {
    for p in [
        GrowthParams::new(GrowthMode::Pca, 400, 41).with_brownian(1e6),
        GrowthParams::new(GrowthMode::Cca, 128, 42).with_brownian(1e6),
    ] {
        let jumps = grow(&with_walk(p, WalkKind::Jumps)).unwrap();
        let steps = grow(&with_walk(p, WalkKind::Steps)).unwrap();
        assert_eq!(jumps.stats.jumps, 0);
        assert_eq!(jumps.aggregate, steps.aggregate);
        assert_eq!(jumps.stats, steps.stats);
    }
}

/// The walk is a run parameter: it changes the bytes (a checkpoint of one is not the other).
#[test]
fn the_walk_is_part_of_the_run() {
    let p = GrowthParams::new(GrowthMode::Pca, 300, 5).with_brownian(1.0);
    let jumps = grow(&p).unwrap();
    let steps = grow(&with_walk(p, WalkKind::Steps)).unwrap();
    assert_ne!(jumps.aggregate, steps.aggregate);
    assert_eq!(steps.stats.jumps, 0);
    assert!(jumps.stats.trajectories < steps.stats.trajectories);
    let ballistic = GrowthParams::new(GrowthMode::Pca, 300, 5).with_walk(WalkKind::Jumps);
    let error = ballistic.validate().unwrap_err();
    assert_eq!(error.field(), Some("walk"));
}

/// `D_f` over the outer half of the mass and `phi_c` of a PCA-mode aggregate.
fn pca_statistics(p: &GrowthParams) -> (f64, f64) {
    let a = grow(p).expect("valid parameters").aggregate;
    let stages = growth_stages(a.positions(), a.events(), Some(16)).unwrap();
    let df = fractal_dimension_stages(&stages).unwrap().df;
    (df, a.filling_factor_characteristic().unwrap())
}

/// `D_f` from sub-cluster blocks of at least 16 and `phi_c` of a CCA-mode aggregate.
fn cca_statistics(p: &GrowthParams) -> (f64, f64) {
    let a = grow(p).expect("valid parameters").aggregate;
    let df = fractal_dimension_blocks(a.positions(), 16).unwrap().df;
    (df, a.filling_factor_characteristic().unwrap())
}

/// Grows 16 seeds of `base` with each walk (seeds 100.. with jumps, 200.. with steps) and
/// asserts equal means of both statistics within four combined standard errors.
fn assert_walks_agree(what: &str, base: GrowthParams, stats: fn(&GrowthParams) -> (f64, f64)) {
    let seeds = 16u64;
    let ensemble = |walk: WalkKind, first: u64| -> Vec<(f64, f64)> {
        (0..seeds)
            .into_par_iter()
            .map(|s| {
                stats(&GrowthParams {
                    seed: first + s,
                    ..base.with_walk(walk)
                })
            })
            .collect()
    };
    let jumps = ensemble(WalkKind::Jumps, 100);
    let steps = ensemble(WalkKind::Steps, 200);
    for (k, name) in ["Df", "phi_c"].into_iter().enumerate() {
        let pick = |v: &[(f64, f64)]| -> Vec<f64> {
            v.iter().map(|p| if k == 0 { p.0 } else { p.1 }).collect()
        };
        let (a, da) = mean_and_error(&pick(&jumps));
        let (b, db) = mean_and_error(&pick(&steps));
        let tolerance = 4.0 * (da * da + db * db).sqrt();
        eprintln!("{what} {name}: jumps {a:.4} +- {da:.4}, steps {b:.4} +- {db:.4}");
        assert!(
            (a - b).abs() < tolerance,
            "{what} {name}: jumps {a} vs steps {b} (tolerance {tolerance})"
        );
    }
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn jumps_and_steps_grow_the_same_dla() {
    assert_walks_agree(
        "DLA N=3000 L=10",
        GrowthParams::new(GrowthMode::Pca, 3000, 0).with_brownian(10.0),
        pca_statistics,
    );
    assert_walks_agree(
        "DLA N=1000 L=1",
        GrowthParams::new(GrowthMode::Pca, 1000, 0).with_brownian(1.0),
        pca_statistics,
    );
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn jumps_and_steps_grow_the_same_dlca() {
    assert_walks_agree(
        "DLCA N=2048 L=1",
        GrowthParams::new(GrowthMode::Cca, 2048, 0).with_brownian(1.0),
        cca_statistics,
    );
    let mut spinning = GrowthParams::new(GrowthMode::Cca, 512, 0).with_brownian(1.0);
    spinning.rotation = Some(true);
    assert_walks_agree("DLCA rotation N=512 L=1", spinning, cca_statistics);
}
