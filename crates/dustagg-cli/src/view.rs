//! `dustagg view`: one self-contained HTML page that draws an aggregate in 3-D (WebGL2).

use crate::input::{self, InputFormat};
use anyhow::bail;
use clap::{Args, ValueEnum};
use dustagg::io::{check_destination, write_atomically, Overwrite};
use dustagg_viz::{view_page, PageOptions};
use std::io::Write;
use std::path::PathBuf;

/// Initial colouring of the page (it can be changed there).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ViewColor {
    /// `projectile` when events hold several monomers (hierarchical files), else `event`.
    Auto,
    /// Gradient over the growth events: the growth history.
    Event,
    /// Gradient over the distance from the viewer.
    Depth,
    /// A distinct colour per projectile (per event id).
    Projectile,
}

/// Arguments of `dustagg view`.
#[derive(Args, Debug)]
#[command(after_help = "Examples:\n  \
    dustagg view a.npz -o a.html\n  \
    dustagg view BAM2.pos -o bam2.html --r0-um 0.1 --color depth\n\n\
    The page needs no network: positions, script and shaders are inside it. Drag to orbit, \
    use the wheel to zoom, double-click to reset. Above --max-monomers an even random subset is \
    embedded (the page says so); while dragging, slow frames draw a smaller subset.")]
pub struct ViewArgs {
    /// Aggregate file (.npz, .txt, .pos, .mstm, .sph/.targ).
    pub file: PathBuf,
    /// Layout of the input file (default: from its extension).
    #[arg(long, value_enum, visible_alias = "format")]
    pub input_format: Option<InputFormat>,
    /// Output HTML file.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Initial colouring.
    #[arg(long, value_enum, default_value_t = ViewColor::Auto)]
    pub color: ViewColor,
    /// Monomer radius in micrometres: the scale bar is in um (else in r0).
    #[arg(long, allow_negative_numbers = true)]
    pub r0_um: Option<f64>,
    /// Most monomers embedded in the page; beyond it an even random subset is.
    #[arg(long, value_name = "N", default_value_t = 1_000_000)]
    pub max_monomers: usize,
    /// Replace the output file if it exists.
    #[arg(long)]
    pub force: bool,
}

/// Runs `dustagg view`.
pub fn run(args: ViewArgs) -> anyhow::Result<()> {
    if let Some(r0) = args.r0_um {
        if !(r0 > 0.0 && r0.is_finite()) {
            bail!("--r0-um {r0}: the monomer radius must be a positive number of micrometres");
        }
    }
    if args.max_monomers == 0 {
        bail!("--max-monomers 0: give at least 1");
    }
    let overwrite = if args.force {
        Overwrite::Allow
    } else {
        Overwrite::Refuse
    };
    check_destination(&args.output, overwrite)?;
    let input = input::open(&args.file, args.input_format)?;
    let a = &input.file.aggregate;
    let color = match args.color {
        ViewColor::Event => "event",
        ViewColor::Depth => "depth",
        ViewColor::Projectile => "projectile",
        ViewColor::Auto if a.event_count() < a.len() => "projectile",
        ViewColor::Auto => "event",
    };
    let title = args
        .file
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "aggregate".to_string());
    let page = view_page(
        a.positions(),
        a.events(),
        a.radii(),
        &PageOptions {
            title,
            r0_um: args.r0_um,
            max_monomers: args.max_monomers,
            color,
        },
    );
    write_atomically(&args.output, overwrite, |w| {
        w.write_all(page.html.as_bytes())
    })?;
    input.note_on_stderr(&args.file);
    let size = page.html.len() as f64;
    let size = if size < 1e6 {
        format!("{:.0} kB", size / 1e3)
    } else {
        format!("{:.1} MB", size / 1e6)
    };
    writeln!(
        std::io::stdout(),
        "wrote {} ({} monomers{}, {size})",
        args.output.display(),
        a.len(),
        if page.shown < a.len() {
            format!(", an even subset of {} embedded", page.shown)
        } else {
            String::new()
        }
    )?;
    Ok(())
}
