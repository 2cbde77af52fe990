//! Runs that keep a snapshot every so many events, for the resume tests, and runs on a given
//! number of threads, for the thread-independence tests.

use dustagg::growth::{grow, Advanced, Checkpoint, Grown, Growth, GrowthParams, NoProgress};

/// Grows `params` in steps of `every` events, snapshotting after each step but the last;
/// returns the finished run and the snapshots.
pub fn grow_with_snapshots(params: &GrowthParams, every: u64) -> (Grown, Vec<Checkpoint>) {
    let mut growth = Growth::start(params).expect("valid parameters");
    let mut snapshots = Vec::new();
    while growth.advance(every, &NoProgress) != Advanced::Finished {
        snapshots.push(growth.snapshot());
    }
    (growth.finish().expect("finished"), snapshots)
}

/// Continues `checkpoint` to the end.
pub fn finish_from(checkpoint: Checkpoint) -> Grown {
    let mut growth = Growth::resume(checkpoint).expect("a checkpoint of a valid run");
    growth.advance(u64::MAX, &NoProgress);
    growth.finish().expect("finished")
}

/// Grows `params` in a pool of `threads` threads.
pub fn grow_on_threads(threads: usize, params: &GrowthParams) -> Grown {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool")
        .install(|| grow(params).expect("valid parameters"))
}
