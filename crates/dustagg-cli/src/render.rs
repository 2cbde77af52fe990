//! `dustagg render`: pictures of aggregates (one, or a grid of panels at one common scale) with a
//! physical scale bar, as PNG, or as SVG (one circle per visible monomer, back to front).

use anyhow::{bail, Context};
use clap::{Args, ValueEnum};
use dustagg::io::{check_destination, write_atomically, Overwrite};
use dustagg_viz::render::{
    render, render_with_vector, RenderOptions, ScaleBar, Scene, ViewDirection,
};
use dustagg_viz::{ColorMode, SvgOptions};
use std::io::Write;
use std::path::PathBuf;

/// How monomers are coloured.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ColorArg {
    /// `projectile` when events hold several monomers (hierarchical files), else `none`.
    Auto,
    /// Gradient (viridis) over the growth events: the growth history.
    Event,
    /// A distinct colour per projectile (per event id).
    Projectile,
    /// One grey for all monomers.
    None,
}

/// Arguments of `dustagg render`.
#[derive(Args, Debug)]
#[command(after_help = "Examples:\n  \
    dustagg render a.npz -o a.png\n  \
    dustagg render a.npz -o cut.png --slice 20 --view-seed 3 --color event\n  \
    dustagg render a.npz b.npz c.npz d.npz e.npz f.npz --grid 3x2 -o panel.png\n  \
    dustagg render a.npz -o a.svg\n\n\
    The view is orthographic; the image is centred on the centre of mass. With several files \
    every panel has the same physical scale, is --size pixels square and is labelled A, B, C... \
    unless --labels says otherwise. A scale bar that does not fit is replaced by a 1-2-5 length \
    (a note says so). An .svg output holds one circle per monomer visible in the raster render \
    (flat, shaded colour, back to front), at most --max-circles of them.")]
pub struct RenderArgs {
    /// Aggregate files (.npz, .txt, .pos, .mstm, .sph/.targ); several make a panel grid.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Layout of the input files (default: from each extension).
    #[arg(long, value_enum, visible_alias = "format")]
    pub input_format: Option<crate::input::InputFormat>,
    /// Output file: .png (raster) or .svg (vector: a circle per visible monomer).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Edge of each (square) panel, in pixels.
    #[arg(long, default_value_t = 1024)]
    pub size: usize,
    /// View from this direction X,Y,Z (default 0,0,1: the x-y plane).
    #[arg(
        long,
        value_name = "X,Y,Z",
        conflicts_with = "view_seed",
        allow_hyphen_values = true
    )]
    pub view: Option<String>,
    /// View from a random direction drawn from this seed.
    #[arg(long, value_name = "S")]
    pub view_seed: Option<u64>,
    /// Show only a slab of this width (in r0) through the centre of mass, facing the viewer.
    #[arg(long, value_name = "WIDTH_R0", allow_negative_numbers = true)]
    pub slice: Option<f64>,
    /// Colouring of the monomers.
    #[arg(long, value_enum, default_value_t = ColorArg::Auto)]
    pub color: ColorArg,
    /// Monomer radius in micrometres (for the scale bar).
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
    pub r0_um: f64,
    /// Length of the scale bar in micrometres (0: no bar).
    #[arg(long, default_value_t = 100.0, allow_negative_numbers = true)]
    pub scale_bar_um: f64,
    /// Panel grid COLUMNSxROWS (default: 3x2 for six files, columns = ceil(sqrt(n))).
    #[arg(long, value_name = "CxR")]
    pub grid: Option<String>,
    /// Comma-separated panel labels (default A, B, C... for several files, none for one).
    #[arg(long, value_name = "a,b,c")]
    pub labels: Option<String>,
    /// SVG only: most circles in the file. Beyond it a coarser level of detail is written (for
    /// each cell of c x c pixels, the monomer that owns most of it), and only past the coarsest
    /// level are the least visible monomers left out; a note says which.
    #[arg(long, value_name = "N", default_value_t = SvgOptions::default().max_circles)]
    pub max_circles: usize,
    /// Replace the output file if it exists.
    #[arg(long)]
    pub force: bool,
}

/// Runs `dustagg render`.
pub fn run(args: RenderArgs) -> anyhow::Result<()> {
    let overwrite = if args.force {
        Overwrite::Allow
    } else {
        Overwrite::Refuse
    };
    let extension = args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let svg = match extension.as_deref() {
        Some("png") => false,
        Some("svg") => true,
        _ => bail!(
            "{}: render writes PNG or SVG; give an output ending in .png or .svg",
            args.output.display()
        ),
    };
    if args.max_circles == 0 {
        bail!("--max-circles 0: give at least 1 (the SVG's most circles)");
    }
    let view = match (&args.view, args.view_seed) {
        (Some(text), _) => ViewDirection::Along(parse_vector(text)?),
        (None, Some(seed)) => ViewDirection::Seeded(seed),
        (None, None) => ViewDirection::default(),
    };
    let grid = args.grid.as_deref().map(parse_grid).transpose()?;
    if args.r0_um.is_nan() || args.scale_bar_um.is_nan() || args.scale_bar_um < 0.0 {
        bail!(
            "--scale-bar-um {}: give a length >= 0 in micrometres (0 turns the bar off)",
            args.scale_bar_um
        );
    }
    let scale_bar = (args.scale_bar_um > 0.0).then_some(ScaleBar {
        length_um: args.scale_bar_um,
        r0_um: args.r0_um,
    });
    let labels: Vec<String> = match &args.labels {
        Some(text) => text.split(',').map(|s| s.trim().to_string()).collect(),
        None if args.files.len() > 1 => (0..args.files.len()).map(default_label).collect(),
        None => Vec::new(),
    };
    if args.labels.is_some() && labels.len() != args.files.len() {
        bail!(
            "--labels gives {} labels for {} files; give one per file, separated by commas",
            labels.len(),
            args.files.len()
        );
    }
    check_destination(&args.output, overwrite)?;
    let inputs = args
        .files
        .iter()
        .map(|path| {
            crate::input::open(path, args.input_format).with_context(|| "cannot render".to_string())
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    let files: Vec<&dustagg::io::AggregateFile> = inputs.iter().map(|i| &i.file).collect();
    let color = match args.color {
        ColorArg::Event => ColorMode::Event,
        ColorArg::Projectile => ColorMode::Projectile,
        ColorArg::None => ColorMode::Uniform,
        ColorArg::Auto => {
            let shared = files
                .iter()
                .any(|f| f.aggregate.event_count() < f.aggregate.len());
            if shared {
                ColorMode::Projectile
            } else {
                ColorMode::Uniform
            }
        }
    };
    let scenes: Vec<Scene> = files
        .iter()
        .enumerate()
        .map(|(k, f)| Scene {
            positions: f.aggregate.positions(),
            events: f.aggregate.events(),
            radii: f.aggregate.radii(),
            label: labels.get(k).map(String::as_str),
        })
        .collect();
    let options = RenderOptions {
        size: args.size,
        view,
        slice_width: args.slice,
        color,
        scale_bar,
        grid,
        ..RenderOptions::default()
    };
    let started = std::time::Instant::now();
    let mut out = std::io::stdout();
    let (rendered, circles) = if svg {
        let (rendered, vector) = render_with_vector(&scenes, &options)?;
        let svg = vector.to_svg(&SvgOptions {
            max_circles: args.max_circles,
            ..SvgOptions::default()
        });
        write_atomically(&args.output, overwrite, |w| {
            w.write_all(svg.text.as_bytes())
        })?;
        if svg.left_out > 0 {
            writeln!(
                out,
                "note: {} visible monomers exceed --max-circles {}: wrote {} circles, each the \
                 monomer that owns most of a {}x{}-pixel cell{}",
                svg.circles + svg.left_out,
                args.max_circles,
                svg.circles,
                svg.cell,
                svg.cell,
                if svg.thinned {
                    " (and the least visible of those left out)"
                } else {
                    ""
                }
            )?;
        }
        (rendered, format!(", {} circles", svg.circles))
    } else {
        let rendered = render(&scenes, &options)?;
        let png = rendered.image.to_png()?;
        write_atomically(&args.output, overwrite, |w| w.write_all(&png))?;
        (rendered, String::new())
    };
    if let Some(bar) = rendered.scale_bar {
        if bar.length_um != bar.requested_um {
            writeln!(
                out,
                "note: a {} um bar does not fit at this scale; drew {} um instead",
                bar.requested_um, bar.length_um
            )?;
        }
    }
    for (input, path) in inputs.iter().zip(&args.files) {
        input.note_on_stderr(path);
    }
    let shown: usize = rendered.monomers_shown.iter().sum();
    writeln!(
        out,
        "wrote {} ({}x{} px, {} monomers shown{circles}, {:.3} px per r0, {:.2} s)",
        args.output.display(),
        rendered.image.width,
        rendered.image.height,
        shown,
        rendered.pixels_per_r0,
        started.elapsed().as_secs_f64()
    )?;
    Ok(())
}

/// `A`, `B`, ..., `Z`, `AA`, `AB`, ...
fn default_label(k: usize) -> String {
    let letter = |i: usize| char::from(b'A' + (i % 26) as u8);
    if k < 26 {
        letter(k).to_string()
    } else {
        format!("{}{}", letter(k / 26 - 1), letter(k))
    }
}

fn parse_vector(text: &str) -> anyhow::Result<glam::DVec3> {
    let parts: Vec<f64> = text
        .split(',')
        .map(|s| s.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| anyhow::anyhow!("--view {text}: give three numbers X,Y,Z, e.g. 1,0,0"))?;
    match parts.as_slice() {
        [x, y, z] => Ok(glam::DVec3::new(*x, *y, *z)),
        _ => bail!("--view {text}: give three numbers X,Y,Z, e.g. 1,0,0"),
    }
}

fn parse_grid(text: &str) -> anyhow::Result<(usize, usize)> {
    let bad = || anyhow::anyhow!("--grid {text}: give COLUMNSxROWS, e.g. 3x2");
    let (c, r) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let c = c.trim().parse().map_err(|_| bad())?;
    let r = r.trim().parse().map_err(|_| bad())?;
    Ok((c, r))
}
