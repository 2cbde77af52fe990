//! `dustagg grow`: grow an aggregate from flags or a TOML run file and write it as `.npz`.
//! Every run writes checkpoints and can be resumed.

use crate::{progress::Bar, run_file};
use anyhow::{bail, Context};
use clap::{Args, ValueEnum};
use dustagg::growth::{Advanced, Growth, GrowthMode, GrowthParams, RunFile};
use dustagg::io::{
    check_destination, checkpoint_path, read_checkpoint, read_npz, write_checkpoint, write_npz,
    AggregateFile, Overwrite,
};
use std::io::Write;
use std::path::{Path, PathBuf};

/// The embedded default run: a BPCA of 10^5 monomers.
fn default_run() -> GrowthParams {
    GrowthParams::new(GrowthMode::Pca, 100_000, 1)
}
/// Where the default run writes.
const DEFAULT_OUTPUT: &str = "out/bpca-100000-seed1.npz";
/// Monomers (CCA: collisions) between checkpoints by default (about half a minute of BPCA on
/// two cores).
const DEFAULT_CHECKPOINT_MONOMERS: u64 = 10_000_000;

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum ModeArg {
    /// Ballistic particle-cluster aggregation (monomers one by one).
    Pca,
    /// Ballistic cluster-cluster aggregation (2^k monomers).
    Cca,
    /// Hierarchical growth from projectiles of --projectile-size monomers.
    Hierarchical,
    /// BAM1 (Shen, Draine & Johnson 2008): PCA whose monomers roll to a second contact.
    Bam1,
    /// BAM2 (Shen, Draine & Johnson 2008): BAM1 whose monomers roll on to a third contact.
    Bam2,
    /// Tunable particle-cluster aggregation following N = kf (R_g / r0)^df (--df, --kf).
    Tunable,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum ProjectileArg {
    /// Projectiles built by ballistic PCA.
    Pca,
    /// Projectiles built by ballistic CCA (power-of-two sizes).
    Cca,
}

/// How bodies move (`--trajectory`).
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum TrajectoryArg {
    /// Straight lines (default).
    Ballistic,
    /// Straight steps of one mean free path, each in a new random direction.
    Brownian,
}

/// How a Brownian walk is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum WalkArg {
    /// Every step walked and cast (the reference).
    Steps,
    /// First-passage jumps across free space, exact steps near the target (default).
    Jumps,
}

/// How a tunable aggregate is built.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum TunableMethodArg {
    /// Particle-cluster: monomers one at a time, every prefix on the law (default).
    Pc,
    /// Cluster-cluster (FracVAL): subclusters joined pairwise, every join on the law.
    Cc,
}

/// Arguments of `dustagg grow`.
#[derive(Args, Debug, Default)]
pub struct GrowArgs {
    /// A TOML run file with the same fields as the flags (flags override it).
    pub run_file: Option<PathBuf>,
    /// Growth mode.
    #[arg(long, value_enum)]
    pub mode: Option<ModeArg>,
    /// Number of monomers (a power of two for CCA; hierarchical: stop at the first projectile
    /// that reaches it).
    #[arg(long, allow_negative_numbers = true)]
    pub n: Option<u64>,
    /// Random seed (default 1).
    #[arg(long, allow_negative_numbers = true)]
    pub seed: Option<u64>,
    /// Hierarchical: how projectiles are built.
    #[arg(long, value_enum)]
    pub projectile: Option<ProjectileArg>,
    /// Hierarchical: monomers per projectile N_p (default 1).
    #[arg(long, allow_negative_numbers = true)]
    pub projectile_size: Option<u64>,
    /// Hierarchical: number of projectiles, the initial one included (Table agg-mass).
    #[arg(long, allow_negative_numbers = true)]
    pub projectiles: Option<u64>,
    /// Hierarchical: draw projectiles from a pool of this many pre-built ones.
    #[arg(long, allow_negative_numbers = true)]
    pub pool: Option<u64>,
    /// Both bodies of every collision spin, with thermal velocities (ch2-rot): CCA with
    /// rotation, or hierarchical/PCA collisions onto a spinning target.
    #[arg(long)]
    pub rotation: bool,
    /// Hierarchical: build the projectiles with rotation (Table agg-mass, column CCA^a).
    #[arg(long)]
    pub projectile_rotation: bool,
    /// With --rotation (PCA, hierarchical): spin the projectile only, not the target (the
    /// paper's picture once the target has stopped rotating).
    #[arg(long)]
    pub no_target_spin: bool,
    /// How bodies move: ballistic (default) or brownian (steps of --mean-free-path).
    #[arg(long, value_enum)]
    pub trajectory: Option<TrajectoryArg>,
    /// Brownian: step length (mean free path) in r0; small values give DLA/DLCA.
    #[arg(long, allow_negative_numbers = true)]
    pub mean_free_path: Option<f64>,
    /// Brownian: jumps (default; first-passage jumps across free space, exact steps near the
    /// target) or steps (every step walked, the reference); the same physics.
    #[arg(long, value_enum)]
    pub walk: Option<WalkArg>,
    /// Brownian, instead of --mean-free-path: gas density in g/cm^3; each collision's steps
    /// are one stopping length of its bodies in this gas (drag law of the disk model).
    #[arg(long, allow_negative_numbers = true)]
    pub gas_density: Option<f64>,
    /// Brownian, with --gas-density: gas temperature in K.
    #[arg(long, allow_negative_numbers = true)]
    pub temperature: Option<f64>,
    /// Brownian, with the gas: monomer radius in micrometres (default 0.5, the paper's).
    #[arg(long, allow_negative_numbers = true)]
    pub monomer_radius_um: Option<f64>,
    /// Worker threads (default: all cores); results do not depend on it.
    #[arg(long, allow_negative_numbers = true)]
    pub threads: Option<usize>,
    /// Output file (.npz).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Replace the output file if it exists.
    #[arg(long)]
    pub force: bool,
    /// Tunable: fractal dimension df of N = kf (R_g / r0)^df (1 < df <= 3).
    #[arg(long, allow_negative_numbers = true)]
    pub df: Option<f64>,
    /// Tunable: prefactor kf of the law (> 0).
    #[arg(long, allow_negative_numbers = true)]
    pub kf: Option<f64>,
    /// Tunable: geometric standard deviation of lognormal monomer radii (1 = equal monomers,
    /// default; up to 3); lengths are then in units of the geometric mean radius.
    #[arg(long, allow_negative_numbers = true)]
    pub radius_sd: Option<f64>,
    /// Tunable: pc (default; particle-cluster, Filippov et al. 2000) or cc (cluster-cluster
    /// joins of subclusters, as FracVAL).
    #[arg(long, value_enum)]
    pub tunable_method: Option<TunableMethodArg>,
    /// Tunable cc: monomers per subcluster (default FracVAL's: 5 below N = 50, 50 above 500,
    /// else N / 10).
    #[arg(long, allow_negative_numbers = true)]
    pub subcluster_size: Option<u64>,
    /// Events between checkpoints (projectiles; CCA: collisions; default: 10^7 monomers' worth).
    #[arg(long, allow_negative_numbers = true)]
    pub checkpoint_every: Option<u64>,
    /// Continue from the checkpoint OUTPUT.checkpoint of an interrupted run.
    #[arg(long)]
    pub resume: bool,
}

/// The run-file name of a flag's value (the flag values are the run-file names).
fn value_name(value: impl ValueEnum) -> Option<String> {
    value.to_possible_value().map(|v| v.get_name().to_string())
}

/// The flags as a run file (given flags only), to be laid over the run file's fields.
fn flags_as_run_file(args: &GrowArgs) -> RunFile {
    RunFile {
        mode: args.mode.and_then(value_name),
        n: args.n,
        seed: args.seed,
        threads: args.threads,
        output: args.output.clone(),
        projectile: args.projectile.and_then(value_name),
        projectile_size: args.projectile_size,
        projectiles: args.projectiles,
        pool: args.pool,
        rotation: args.rotation.then_some(true),
        projectile_rotation: args.projectile_rotation.then_some(true),
        target_spin: args.no_target_spin.then_some(false),
        trajectory: args.trajectory.and_then(value_name),
        mean_free_path: args.mean_free_path,
        walk: args.walk.and_then(value_name),
        gas_density_g_cm3: args.gas_density,
        temperature_k: args.temperature,
        r0_um: args.monomer_radius_um,
        checkpoint_every: args.checkpoint_every,
        df: args.df,
        kf: args.kf,
        radius_sd: args.radius_sd,
        tunable_method: args.tunable_method.and_then(value_name),
        subcluster_size: args.subcluster_size,
    }
}

/// Runs `dustagg grow`.
pub fn run(args: GrowArgs) -> anyhow::Result<()> {
    let embedded_default =
        args.run_file.is_none() && args.mode.is_none() && args.n.is_none() && args.output.is_none();
    let file = match &args.run_file {
        Some(path) => run_file::read(path)?,
        None => RunFile::default(),
    };
    let mut file = flags_as_run_file(&args).or(file);
    if embedded_default {
        let default = default_run();
        file.mode = Some(default.mode.name().to_string());
        file.n = default.n;
    }
    let params = file.params()?;
    let (threads, checkpoint_every) = (file.threads, file.checkpoint_every);
    let output = match file.output {
        Some(path) => path,
        None if embedded_default => PathBuf::from(DEFAULT_OUTPUT),
        None => bail!("no output file: give -o FILE.npz or `output` in the run file"),
    };
    if output.extension().and_then(|e| e.to_str()) != Some("npz") {
        bail!("output {}: grow writes .npz files; give a name ending in .npz (use `dustagg export` for text or PLY)", output.display());
    }
    let overwrite = if args.force {
        Overwrite::Allow
    } else {
        Overwrite::Refuse
    };
    if embedded_default {
        std::fs::create_dir_all(output.parent().unwrap_or(Path::new(".")))
            .context("cannot create folder out/")?;
        if !args.force && output.exists() {
            if let Ok(existing) = read_npz(&output) {
                if existing.metadata.holds_run(&params) {
                    writeln!(
                        std::io::stdout(),
                        "{} already holds this run (same parameters and seed); its summary:",
                        output.display()
                    )?;
                    print_summary(&existing)?;
                    return Ok(());
                }
            }
        }
    }
    check_destination(&output, overwrite)?;
    // Held until the file is written: a second `grow` into the same output is refused.
    let _lock = dustagg::io::OutputLock::file(&output)?;
    let checkpoint = checkpoint_path(&output);
    let resume = if args.resume {
        if !checkpoint.exists() {
            bail!(
                "--resume: {} does not exist; run without --resume to start afresh",
                checkpoint.display()
            );
        }
        let damaged =
            |e: &dyn std::fmt::Display| anyhow::anyhow!("{e}; delete it and run without --resume");
        let saved = read_checkpoint(&checkpoint).map_err(|e| damaged(&e))?;
        if *saved.params() != params {
            bail!(
                "--resume: {} belongs to another run ({}); give the same parameters or delete it",
                checkpoint.display(),
                serde_json::to_string(saved.params())?
            );
        }
        Some(
            Growth::resume(saved)
                .map_err(|e| damaged(&format!("{}: {e}", checkpoint.display())))?,
        )
    } else {
        None
    };
    if let Some(threads) = threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build_global()
            .context("cannot start worker threads")?;
    }

    let bar = Bar::new(&format!("{} n={}", params.mode.name(), params.final_size()));
    let mut growth = match resume {
        Some(growth) => growth,
        None => Growth::start(&params)?,
    };
    let every = checkpoint_every
        .unwrap_or((DEFAULT_CHECKPOINT_MONOMERS / params.projectile_monomers()).max(1));
    crate::interrupt::install().context("cannot watch for Ctrl-C")?;
    loop {
        match growth.advance(every, &bar) {
            Advanced::Finished => break,
            Advanced::Paused => write_checkpoint(&checkpoint, &growth.snapshot())?,
            Advanced::Stopped => {
                write_checkpoint(&checkpoint, &growth.snapshot())?;
                bar.finish();
                return Err(crate::interrupt::Interrupted {
                    message: format!(
                        "stopped at event {} of {}; wrote {}; resume with the same command and --resume",
                        growth.next_event(),
                        growth.total_events(),
                        checkpoint.display()
                    ),
                }
                .into());
            }
        }
    }
    bar.finish();
    let grown = growth.finish()?;
    let (stats, wall_time) = (grown.stats, grown.wall_time_s);
    let file = AggregateFile::from(grown);
    write_npz(&output, &file, overwrite)?;
    if checkpoint.exists() {
        std::fs::remove_file(&checkpoint)
            .with_context(|| format!("cannot remove {}", checkpoint.display()))?;
    }
    writeln!(std::io::stdout(), "wrote {}", output.display())?;
    print_summary(&file)?;
    let jumps = if stats.jumps > 0 {
        format!(", {} jumps", stats.jumps)
    } else {
        String::new()
    };
    writeln!(
        std::io::stdout(),
        "grown in {wall_time:.2} s ({} trajectories{jumps} for {} collisions)",
        stats.trajectories,
        stats.collisions
    )?;
    Ok(())
}

fn print_summary(file: &AggregateFile) -> std::io::Result<()> {
    let a = &file.aggregate;
    writeln!(
        std::io::stdout(),
        "{} monomers ({}): r_g = {:.3} r0, r_out = {:.3} r0, phi_out = {:.5}, phi_c = {}",
        a.len(),
        file.metadata.mode_name(),
        a.radius_of_gyration(),
        a.outer_radius(),
        a.filling_factor_outer(),
        a.filling_factor_characteristic()
            .map_or("-".to_string(), |phi| format!("{phi:.5}"))
    )
}
