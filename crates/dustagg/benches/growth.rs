//! Growth benchmark: wall time, ns per monomer and peak memory of BPCA, BCCA, BAM1, BAM2,
//! tunable aggregates (`tunable`: D_f = 1.8, k_f = 1.3 of unit spheres; `poly`: the same law
//! with lognormal monomers of sigma_g = 1.5; `tunable-cc` and `poly-cc`: the same two built by
//! cluster-cluster joins of subclusters, `tunable_method = "cc"`), and of DLA and DLCA (Brownian walks of step
//! 1 r0, walked with first-passage jumps, or with every step for `dla-steps` and `dlca-steps`).
//!
//! `cargo bench -p dustagg --bench growth` runs the default sizes; arguments select cases,
//! e.g. `cargo bench -p dustagg --bench growth -- pca:1000000 cca:1048576 poly:100000
//! dla:100000 dla-steps:10000 dlca:65536`; `CASE:N@T` runs on `T` threads (default: all cores),
//! e.g. `dla:1000000@1 dla:1000000@2`. Each case runs in a fresh process so that its peak
//! resident memory (VmHWM) is its own. The Brownian cases also report jumps per collision.

use dustagg::growth::{grow, Grown, GrowthMode, GrowthParams, WalkKind};
use std::time::Instant;

fn peak_rss_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// The allocator of the `dustagg` command built with its `mimalloc` feature, with this
/// crate's feature of that name.
#[cfg(feature = "mimalloc")]
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    // As the `dustagg` command does, so the peak memory measured is the one it sees.
    dustagg::allocator::return_large_blocks_when_freed();
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a.contains(':'))
        .collect();
    let cases: Vec<String> = if args.is_empty() {
        [
            "pca:100000",
            "pca:1000000",
            "pca:10000000",
            "cca:65536",
            "cca:1048576",
            "bam1:1000000",
            "bam2:1000000",
            "tunable:10000",
            "tunable:100000",
            "poly:10000",
            "poly:100000",
            "tunable-cc:10000",
            "tunable-cc:100000",
            "poly-cc:10000",
            "poly-cc:100000",
        ]
        .map(String::from)
        .to_vec()
    } else {
        args
    };
    if std::env::var_os("DUSTAGG_BENCH_CHILD").is_none() {
        println!(
            "{:<10} {:>10} {:>9} {:>12} {:>10} {:>10} {:>12} {:>10}",
            "case", "n", "wall_s", "ns/monomer", "traj/coll", "jump/coll", "peak_MiB", "B/monomer"
        );
        let exe = std::env::current_exe().expect("own path");
        for case in &cases {
            let status = std::process::Command::new(&exe)
                .arg(case)
                .env("DUSTAGG_BENCH_CHILD", "1")
                .status()
                .expect("benchmark child runs");
            assert!(status.success(), "case {case} failed");
        }
        return;
    }
    for case in cases {
        let (name, size) = case.split_once(':').expect("case is MODE:N or MODE:N@T");
        let (n, threads) = match size.split_once('@') {
            Some((n, t)) => (n, Some(t.parse::<usize>().expect("T is an integer"))),
            None => (size, None),
        };
        let n: u64 = n.parse().expect("N is an integer");
        let brownian = |mode, walk| {
            GrowthParams::new(mode, n, 1)
                .with_brownian(1.0)
                .with_walk(walk)
        };
        let params = match name {
            "pca" => GrowthParams::new(GrowthMode::Pca, n, 1),
            "cca" => GrowthParams::new(GrowthMode::Cca, n, 1),
            "bam1" => GrowthParams::new(GrowthMode::Bam1, n, 1),
            "bam2" => GrowthParams::new(GrowthMode::Bam2, n, 1),
            "tunable" => GrowthParams::tunable(n, 1.8, 1.3, 1),
            "poly" => GrowthParams {
                radius_sd: Some(1.5),
                ..GrowthParams::tunable(n, 1.8, 1.3, 1)
            },
            "tunable-cc" => GrowthParams::tunable(n, 1.8, 1.3, 1).with_cluster_cluster(None),
            "poly-cc" => GrowthParams {
                radius_sd: Some(1.5),
                ..GrowthParams::tunable(n, 1.8, 1.3, 1)
            }
            .with_cluster_cluster(None),
            "dla" => brownian(GrowthMode::Pca, WalkKind::Jumps),
            "dla-steps" => brownian(GrowthMode::Pca, WalkKind::Steps),
            "dlca" => brownian(GrowthMode::Cca, WalkKind::Jumps),
            "dlca-steps" => brownian(GrowthMode::Cca, WalkKind::Steps),
            other => panic!("unknown case {other}"),
        };
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads.unwrap_or(0))
            .build()
            .expect("a thread pool");
        let start = Instant::now();
        let Grown {
            aggregate, stats, ..
        } = pool.install(|| grow(&params).expect("valid parameters"));
        let wall = start.elapsed().as_secs_f64();
        let peak = peak_rss_bytes().unwrap_or(0);
        let name = match threads {
            Some(t) => format!("{name}@{t}"),
            None => name.to_string(),
        };
        println!(
            "{:<10} {:>10} {:>9.3} {:>12.0} {:>10.3} {:>10.3} {:>12.1} {:>10.1}",
            name,
            n,
            wall,
            wall * 1e9 / n as f64,
            stats.trajectories as f64 / stats.collisions.max(1) as f64,
            stats.jumps as f64 / stats.collisions.max(1) as f64,
            peak as f64 / (1 << 20) as f64,
            peak as f64 / n as f64,
        );
        drop(aggregate);
    }
}
