//! `dustagg`: the command-line front end of the dustagg library. It parses arguments, reports
//! progress and writes files; the science lives in the library.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

mod analyze;
mod disk;
mod export;
mod flags;
mod grow;
mod info;
mod input;
mod interrupt;
mod paper;
mod plot;
mod progress;
mod render;
mod run_file;
mod sweep;
mod view;
mod zeta;

#[derive(Parser)]
#[command(
    name = "dustagg",
    version,
    about = "Grow dust aggregates by hit-and-stick collisions and measure their structure",
    long_about = "Grow dust aggregates by ballistic hit-and-stick collisions (PCA, CCA) and measure \
                  their structure, after Dominik, Paszun & Borel and Paszun & Dominik (2006). \
                  Lengths are in units of the monomer radius r0."
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Grow an aggregate (with no arguments: the embedded default run, a BPCA of 10^5 monomers).
    Grow(grow::GrowArgs),
    /// Print the size, radii and filling factors of an aggregate file.
    Info(info::InfoArgs),
    /// Measure an aggregate's structure: filling factors, profile, Df, transition, toothing.
    Analyze(analyze::AnalyzeArgs),
    /// Fit the paper's zeta (eq. phi-fit) across hierarchical runs' analyze reports.
    Zeta(zeta::ZetaArgs),
    /// Convert an aggregate file for MSTM, DDSCAT, ADDA, ParaView (VTK, PLY) or a sphere list.
    Export(export::ExportArgs),
    /// Write a self-contained HTML page that draws the aggregate in 3-D (WebGL2).
    View(view::ViewArgs),
    /// Disk relevance model: gas, drag, relative velocities, accretion, restructuring.
    Disk(disk::DiskArgs),
    /// Render aggregates as a PNG picture with a scale bar (several files: panels).
    Render(render::RenderArgs),
    /// Plot analysis results (density profiles, filling factors, transition layer, toothing).
    Plot(plot::PlotArgs),
    /// Grow and analyse an ensemble of runs (a sweep plan) on all cores or as a Slurm job array.
    Sweep(sweep::SweepArgs),
    /// Reproduce the paper: every run of Table agg-mass, every figure, report.md with the claims.
    Paper(paper::PaperArgs),
}

/// With the `mimalloc` feature, the process's allocator is mimalloc, whose 2 MiB-aligned spans
/// the kernel can back with transparent huge pages: a BPCA cast reads a few dozen lines from
/// random places on the aggregate's surface, and with 4 KB pages each costs a page walk as well
/// (docs/performance.md, "Huge pages through the allocator").
#[cfg(feature = "mimalloc")]
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() -> ExitCode {
    // A file-size limit (`ulimit -f`) must make a write fail, so that it is reported and its
    // temporary file removed, rather than kill the process in the middle of it.
    // SAFETY: setting a signal's disposition to "ignore" before any thread starts.
    #[cfg(unix)]
    unsafe {
        libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
    }
    // Before any thread starts: freed collision buffers go back to the system.
    dustagg::allocator::return_large_blocks_when_freed();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(error) => return report_usage_error(error),
    };
    let result = match cli.command {
        None => grow::run(grow::GrowArgs::default()),
        Some(Command::Grow(args)) => grow::run(args),
        Some(Command::Info(args)) => info::run(args),
        Some(Command::Export(args)) => export::run(args),
        Some(Command::View(args)) => view::run(args),
        Some(Command::Analyze(args)) => analyze::run(args),
        Some(Command::Zeta(args)) => zeta::run(args),
        Some(Command::Disk(args)) => disk::run(args),
        Some(Command::Render(args)) => render::run(args),
        Some(Command::Plot(args)) => plot::run(args),
        Some(Command::Paper(args)) => paper::run(args),
        Some(Command::Sweep(args)) => sweep::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // A closed pipe (`dustagg info ... | head`) is not a failure of the command.
        Err(error) if is_broken_pipe(&error) => ExitCode::SUCCESS,
        Err(error) if error.downcast_ref::<interrupt::Interrupted>().is_some() => {
            eprintln!("{error}");
            ExitCode::from(interrupt::Interrupted::exit_code())
        }
        Err(error) => {
            eprintln!("error: {error:#}{}", flags::hint(&error));
            ExitCode::from(2)
        }
    }
}

fn is_broken_pipe(error: &anyhow::Error) -> bool {
    error.chain().any(|cause| {
        cause
            .downcast_ref::<std::io::Error>()
            .is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

/// Prints help and version as clap does, and any usage error as one line, exit code 2.
fn report_usage_error(error: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match error.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = error.print();
            ExitCode::SUCCESS
        }
        _ => {
            let rendered = error.render().to_string();
            let first = rendered
                .lines()
                .next()
                .unwrap_or("invalid arguments")
                .trim_start_matches("error: ");
            eprintln!("error: {first} (see dustagg --help)");
            ExitCode::from(2)
        }
    }
}
