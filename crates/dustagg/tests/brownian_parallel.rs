//! Speculative parallel Brownian arrivals (`growth::sequential`, `growth::speculation`): DLA
//! (steps of 1 r0, with and without first-passage jumps) and hierarchical Brownian growth give
//! the same aggregate and statistics on one thread (the serial engine, one walk at a time)
//! and on two and three, at several sizes and seeds, and after resuming from checkpoints.
//! About 2-5% of the speculative walks of these runs are disturbed by monomers committed
//! before them and walked again, so a validation that missed a disturbance would show here.

use dustagg::growth::{GrowthMode, GrowthParams, ProjectileKind, Stop, WalkKind};

mod common;
use common::checkpoints::{finish_from, grow_on_threads as on_threads, grow_with_snapshots};

fn dla(n: u64, seed: u64, walk: WalkKind) -> GrowthParams {
    GrowthParams::new(GrowthMode::Pca, n, seed)
        .with_brownian(1.0)
        .with_walk(walk)
}

fn assert_thread_count_free(params: &GrowthParams) {
    let serial = on_threads(1, params);
    assert_eq!(serial.aggregate.len() as u64, params.final_size());
    for threads in [2, 3] {
        let parallel = on_threads(threads, params);
        assert_eq!(
            (&parallel.aggregate, parallel.stats),
            (&serial.aggregate, serial.stats),
            "{params:?} on {threads} threads"
        );
    }
}

#[test]
fn dla_is_the_same_on_any_thread_count() {
    for (n, seed) in [(500, 1), (4000, 2), (12000, 3)] {
        assert_thread_count_free(&dla(n, seed, WalkKind::Jumps));
    }
    assert_thread_count_free(&dla(3000, 4, WalkKind::Steps));
}

#[test]
fn hierarchical_brownian_growth_is_the_same_on_any_thread_count() {
    let p = GrowthParams::hierarchical(ProjectileKind::Pca, 6, Stop::Projectiles(400), 7)
        .with_brownian(1.0);
    assert_thread_count_free(&p);
}

#[test]
fn resumed_parallel_dla_equals_the_serial_run() {
    let p = dla(5000, 5, WalkKind::Jumps);
    let serial = on_threads(1, &p);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .expect("a thread pool");
    let (whole, snapshots) = pool.install(|| grow_with_snapshots(&p, 1300));
    assert_eq!(
        (&whole.aggregate, whole.stats),
        (&serial.aggregate, serial.stats)
    );
    assert!(snapshots.len() >= 3, "{} checkpoints", snapshots.len());
    for checkpoint in snapshots {
        let resumed = pool.install(|| finish_from(checkpoint));
        assert_eq!(
            (&resumed.aggregate, resumed.stats),
            (&serial.aggregate, serial.stats)
        );
    }
}
