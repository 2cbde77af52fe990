//! Rendered pictures of aggregates: one aggregate, or a grid of panels at one common physical
//! scale, each with a scale bar of a physical length and an optional label, like the paper's
//! Figs. `PCA-img-nr` and `CCA-img-nr`.
//!
//! Layout of a panel of `size x size` pixels: a side margin of 4 %, a band at the top for the
//! label (when there is one) and a band at the bottom for the scale bar (when there is one); the
//! aggregate's centre of mass sits at the centre of what remains, and the pixel scale is the
//! largest at which every panel's aggregate (its projected extent about its centre of mass, each
//! monomer with its radius) fits. Lengths are in `r0` inside (for unequal monomers, in units of
//! their geometric-mean radius, each drawn with its own radius); micrometres appear only in the
//! bar.

use crate::camera::Camera;
use crate::color::{base_color, ColorMode};
use crate::image::RgbImage;
use crate::raster::{rasterize, ScreenSphere};
use crate::vector::{levels, Anchor, Bar, Caption, VectorPanel, VectorPicture};
use crate::VizError;
use glam::DVec3;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use rayon::prelude::*;

pub use crate::camera::ViewDirection;

/// One aggregate to draw.
#[derive(Clone, Copy, Debug)]
pub struct Scene<'a> {
    /// Monomer centres, in `r0`.
    pub positions: &'a [DVec3],
    /// Growth event of each monomer (same length as `positions`).
    pub events: &'a [u64],
    /// Radius of each monomer (same length as `positions`), in the unit of `positions`;
    /// `None`: unit spheres.
    pub radii: Option<&'a [f64]>,
    /// Panel label (e.g. `A`), drawn top left.
    pub label: Option<&'a str>,
}

/// A scale bar of a physical length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScaleBar {
    /// Length of the bar, in micrometres (paper: 100).
    pub length_um: f64,
    /// Monomer radius, in micrometres (paper: 0.5, i.e. 1 um diameter silica).
    pub r0_um: f64,
}

/// Parameters of [`render`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderOptions {
    /// Edge of each (square) panel in pixels (default 1024).
    pub size: usize,
    /// View direction, the same for every panel.
    pub view: ViewDirection,
    /// Show only monomers whose centres lie within a slab of this full width (in `r0`) through
    /// the centre of mass, perpendicular to the view: a cut that shows the interior.
    pub slice_width: Option<f64>,
    /// Colouring of the monomers.
    pub color: ColorMode,
    /// Background colour (default white).
    pub background: [u8; 3],
    /// Scale bar, if any.
    pub scale_bar: Option<ScaleBar>,
    /// Panel grid `(columns, rows)`; `None` chooses one (3x2 for six aggregates).
    pub grid: Option<(usize, usize)>,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            size: 1024,
            view: ViewDirection::default(),
            slice_width: None,
            color: ColorMode::Uniform,
            background: [255, 255, 255],
            scale_bar: Some(ScaleBar {
                length_um: 100.0,
                r0_um: 0.5,
            }),
            grid: None,
        }
    }
}

/// Where the scale bar was drawn (in the first panel; every panel has the same one).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrawnScaleBar {
    /// Length asked for, in micrometres.
    pub requested_um: f64,
    /// Length drawn, in micrometres (a 1-2-5 length when the requested one does not fit).
    pub length_um: f64,
    /// Length drawn, in pixels (`length_um / r0_um * pixels_per_r0`, rounded).
    pub length_px: usize,
    /// First column of the bar.
    pub x0: usize,
    /// First row of the bar.
    pub y0: usize,
    /// Thickness in pixels.
    pub thickness: usize,
}

/// A finished picture.
#[derive(Clone, Debug, PartialEq)]
pub struct Rendered {
    /// The image (`columns * size` by `rows * size`).
    pub image: RgbImage,
    /// Pixels per monomer radius, common to all panels.
    pub pixels_per_r0: f64,
    /// The scale bar, if drawn.
    pub scale_bar: Option<DrawnScaleBar>,
    /// Monomers drawn (after slicing) in each panel.
    pub monomers_shown: Vec<usize>,
    /// The grid used, `(columns, rows)`.
    pub grid: (usize, usize),
}

/// The panel frame: margins and the picture rectangle.
struct Frame {
    margin: f64,
    top: f64,
    bottom: f64,
}

impl Frame {
    fn new(size: usize, label: bool, bar: bool) -> Self {
        let s = size as f64;
        let margin = (0.04 * s).round();
        Self {
            margin,
            top: if label { (0.09 * s).round() } else { margin },
            bottom: if bar { (0.12 * s).round() } else { margin },
        }
    }

    /// Half the edge of the largest square inside the picture rectangle, and its centre.
    fn picture(&self, size: usize) -> (f64, f64, f64) {
        let s = size as f64;
        let w = s - 2.0 * self.margin;
        let h = s - self.top - self.bottom;
        (0.5 * w.min(h), 0.5 * s, self.top + 0.5 * h)
    }
}

/// Renders one or several aggregates (panels of a grid) at one common scale.
pub fn render(scenes: &[Scene], options: &RenderOptions) -> Result<Rendered, VizError> {
    render_panels(scenes, options, false).map(|(rendered, _)| rendered)
}

/// [`render`], and the same picture as vector shapes ([`VectorPicture`]: the monomers visible
/// in the raster render as discs, back to front, with the same captions), e.g. for
/// [`VectorPicture::to_svg`].
pub fn render_with_vector(
    scenes: &[Scene],
    options: &RenderOptions,
) -> Result<(Rendered, VectorPicture), VizError> {
    let (rendered, panels) = render_panels(scenes, options, true)?;
    let vector = VectorPicture {
        width: rendered.image.width,
        height: rendered.image.height,
        panel_size: options.size,
        background: options.background,
        panels,
    };
    Ok((rendered, vector))
}

/// The render, and with `with_vector` the vector form of each panel (else none).
fn render_panels(
    scenes: &[Scene],
    options: &RenderOptions,
    with_vector: bool,
) -> Result<(Rendered, Vec<VectorPanel>), VizError> {
    validate(scenes, options)?;
    let camera = Camera::new(options.view)?;
    let grid = match options.grid {
        Some(g) => g,
        None => default_grid(scenes.len()),
    };
    if grid.0 * grid.1 < scenes.len() {
        return Err(VizError::parameter(
            "--grid",
            format!("{}x{}", grid.0, grid.1),
            "has fewer cells than there are aggregates; give COLUMNSxROWS with enough cells",
        ));
    }
    let size = options.size;
    let labels = scenes.iter().any(|s| s.label.is_some());
    let frame = Frame::new(size, labels, options.scale_bar.is_some());
    let (half, center_x, center_y) = frame.picture(size);
    let centers: Vec<DVec3> = scenes
        .iter()
        .map(|s| dustagg::aggregate::center_of_mass(s.positions))
        .collect();
    let mut extent: f64 = 1.0;
    for (scene, &c) in scenes.iter().zip(&centers) {
        extent = extent.max(projected_extent(
            scene.positions,
            scene.radii,
            c,
            &camera,
            options.slice_width,
        )?);
    }
    let pixels_per_r0 = half / extent;
    let mut image = RgbImage::filled(grid.0 * size, grid.1 * size, options.background);
    let mut scale_bar = None;
    let mut monomers_shown = Vec::with_capacity(scenes.len());
    let mut vector_panels = Vec::new();
    for (k, (scene, &com)) in scenes.iter().zip(&centers).enumerate() {
        let (spheres, original) = project(
            scene.positions,
            scene.radii,
            com,
            &camera,
            options.slice_width,
            pixels_per_r0,
            (center_x, center_y),
        );
        if spheres.is_empty() {
            return Err(VizError::InvalidInput(format!(
                "the slice of width {} r0 through the centre of panel {} holds no monomer; \
                 give a wider --slice",
                options.slice_width.unwrap_or(0.0),
                k + 1
            )));
        }
        monomers_shown.push(spheres.len());
        let depth = rasterize(&spheres, size, size);
        let last_event = scene.events.iter().copied().max().unwrap_or(0);
        let events = scene.events;
        let mode = options.color;
        let color = |i: usize| {
            let original_index = original.as_ref().map_or(i, |o| o[i] as usize);
            base_color(mode, events[original_index], last_event)
        };
        let unit = pixels_per_r0 as f32;
        let mut panel = crate::shade::shade(&depth, &spheres, unit, &color, options.background);
        let (x0, y0) = ((k % grid.0) * size, (k / grid.0) * size);
        let mut vector = with_vector.then(|| VectorPanel {
            x0,
            y0,
            radius: unit,
            levels: levels(&depth, &spheres, &panel, original.as_deref()),
            scale_bar: None,
            label: None,
        });
        drop(depth);
        if let Some(bar) = options.scale_bar {
            let (drawn, caption) = draw_scale_bar(&mut panel, &frame, bar, pixels_per_r0)?;
            scale_bar.get_or_insert(drawn);
            if let Some(v) = vector.as_mut() {
                let rect = Bar {
                    x0: drawn.x0 as f64,
                    y0: drawn.y0 as f64,
                    width: drawn.length_px as f64,
                    height: drawn.thickness as f64,
                };
                v.scale_bar = Some((rect, caption));
            }
        }
        if let Some(label) = scene.label {
            let caption = Caption {
                text: label.to_string(),
                x: frame.margin,
                y: (0.5 * frame.margin).floor(),
                font_px: (0.06 * size as f64).max(10.0),
                bold: true,
                anchor: Anchor::TopLeft,
            };
            draw_text(&mut panel, &caption)?;
            if let Some(v) = vector.as_mut() {
                v.label = Some(caption);
            }
        }
        image.blit(&panel, x0, y0);
        vector_panels.extend(vector);
    }
    let rendered = Rendered {
        image,
        pixels_per_r0,
        scale_bar,
        monomers_shown,
        grid,
    };
    Ok((rendered, vector_panels))
}

/// 3x2 for six panels: columns `ceil(sqrt(n))`, rows as needed.
pub fn default_grid(n: usize) -> (usize, usize) {
    let columns = ((n as f64).sqrt().ceil() as usize).max(1);
    (columns, n.div_ceil(columns).max(1))
}

fn validate(scenes: &[Scene], options: &RenderOptions) -> Result<(), VizError> {
    if scenes.is_empty() {
        return Err(VizError::InvalidInput("no aggregate to render".into()));
    }
    if !(16..=16384).contains(&options.size) {
        return Err(VizError::parameter(
            "--size",
            options.size,
            "must be between 16 and 16384 pixels",
        ));
    }
    if let Some(w) = options.slice_width {
        if !(w.is_finite() && w > 0.0) {
            return Err(VizError::parameter(
                "--slice",
                w,
                "must be a positive slab width in units of r0",
            ));
        }
    }
    if let Some(bar) = options.scale_bar {
        if !(bar.r0_um.is_finite() && bar.r0_um > 0.0) {
            return Err(VizError::parameter(
                "--r0-um",
                bar.r0_um,
                "must be a positive monomer radius in micrometres",
            ));
        }
        if !(bar.length_um.is_finite() && bar.length_um > 0.0) {
            return Err(VizError::parameter(
                "--scale-bar-um",
                bar.length_um,
                "must be a positive length in micrometres (0 turns the bar off)",
            ));
        }
    }
    if let Some((c, r)) = options.grid {
        if c == 0 || r == 0 || c * r > 64 {
            return Err(VizError::parameter(
                "--grid",
                format!("{c}x{r}"),
                "must have 1 to 64 cells, e.g. 3x2",
            ));
        }
    }
    for (k, s) in scenes.iter().enumerate() {
        if s.positions.is_empty() {
            return Err(VizError::InvalidInput(format!(
                "aggregate {} is empty",
                k + 1
            )));
        }
        if s.events.len() != s.positions.len() {
            return Err(VizError::InvalidInput(format!(
                "aggregate {}: {} events for {} monomers",
                k + 1,
                s.events.len(),
                s.positions.len()
            )));
        }
        if let Some(radii) = s.radii {
            if radii.len() != s.positions.len() {
                return Err(VizError::InvalidInput(format!(
                    "aggregate {}: {} radii for {} monomers",
                    k + 1,
                    radii.len(),
                    s.positions.len()
                )));
            }
            if let Some((i, r)) = radii
                .iter()
                .enumerate()
                .find(|(_, r)| !(r.is_finite() && **r > 0.0))
            {
                return Err(VizError::InvalidInput(format!(
                    "aggregate {}: monomer {i} has radius {r}; radii must be finite and positive",
                    k + 1
                )));
            }
        }
        if s.positions.len() >= BACKGROUND_INDEX_LIMIT {
            return Err(VizError::InvalidInput(format!(
                "aggregate {} has {} monomers; at most {} can be rendered",
                k + 1,
                s.positions.len(),
                BACKGROUND_INDEX_LIMIT - 1
            )));
        }
    }
    Ok(())
}

/// Sphere indices are `u32`, with `u32::MAX` meaning background.
const BACKGROUND_INDEX_LIMIT: usize = u32::MAX as usize;

/// The radius of monomer `i` (1 without radii).
#[inline]
fn radius_of(radii: Option<&[f64]>, i: usize) -> f64 {
    radii.map_or(1.0, |r| r[i])
}

/// Largest `|x|` or `|y|` on screen, plus its radius, of the monomers shown.
fn projected_extent(
    positions: &[DVec3],
    radii: Option<&[f64]>,
    com: DVec3,
    camera: &Camera,
    slice: Option<f64>,
) -> Result<f64, VizError> {
    let half_slab = slice.map_or(f64::INFINITY, |w| 0.5 * w);
    let extent = positions
        .par_iter()
        .enumerate()
        .map(|(i, &p)| {
            let s = camera.project(p - com);
            if !s.is_finite() {
                f64::NAN
            } else if s.z.abs() <= half_slab {
                s.x.abs().max(s.y.abs()) + radius_of(radii, i)
            } else {
                0.0
            }
        })
        .reduce(
            || 0.0,
            |a, b| {
                if a.is_nan() || b.is_nan() {
                    f64::NAN
                } else {
                    a.max(b)
                }
            },
        );
    if extent.is_nan() {
        return Err(VizError::InvalidInput(
            "an aggregate has a non-finite monomer position".into(),
        ));
    }
    Ok(extent)
}

/// Screen spheres (pixels) of the monomers shown, and their original indices when a slice
/// dropped some (`None`: all shown, in order).
fn project(
    positions: &[DVec3],
    radii: Option<&[f64]>,
    com: DVec3,
    camera: &Camera,
    slice: Option<f64>,
    scale: f64,
    (cx, cy): (f64, f64),
) -> (Vec<ScreenSphere>, Option<Vec<u32>>) {
    let to_screen = |i: usize| {
        let s = camera.project(positions[i] - com);
        ScreenSphere {
            x: (cx + s.x * scale) as f32,
            y: (cy - s.y * scale) as f32,
            z: (s.z * scale) as f32,
            r: (radius_of(radii, i) * scale) as f32,
        }
    };
    match slice {
        None => (
            (0..positions.len())
                .into_par_iter()
                .map(to_screen)
                .collect(),
            None,
        ),
        Some(width) => {
            let kept: Vec<u32> = (0..positions.len() as u32)
                .into_par_iter()
                .filter(|&i| camera.project(positions[i as usize] - com).z.abs() <= 0.5 * width)
                .collect();
            let spheres = kept.par_iter().map(|&i| to_screen(i as usize)).collect();
            (spheres, Some(kept))
        }
    }
}

/// A 1-2-5 length near a quarter of `available_um`.
fn nice_length(available_um: f64) -> f64 {
    let target = 0.25 * available_um;
    let decade = 10f64.powf(target.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * decade)
        .find(|&l| l <= target)
        .unwrap_or(decade)
}

/// Draws the bar (black) and its label in the bottom band of a panel.
fn draw_scale_bar(
    panel: &mut RgbImage,
    frame: &Frame,
    bar: ScaleBar,
    pixels_per_r0: f64,
) -> Result<(DrawnScaleBar, Caption), VizError> {
    let size = panel.width;
    let pixels_per_um = pixels_per_r0 / bar.r0_um;
    let available = size as f64 - 2.0 * frame.margin;
    let requested_px = bar.length_um * pixels_per_um;
    let length_um = if requested_px > available || requested_px < 3.0 {
        nice_length(available / pixels_per_um)
    } else {
        bar.length_um
    };
    let length_px = ((length_um * pixels_per_um).round() as usize).max(1);
    let thickness = ((size as f64 / 150.0).round() as usize).max(2);
    let x0 = frame.margin as usize;
    let y0 = size - (0.35 * frame.bottom) as usize - thickness;
    panel.fill_rect(x0, y0, x0 + length_px, y0 + thickness, [0, 0, 0]);
    let font_px = (0.035 * size as f64).max(9.0);
    let caption = Caption {
        text: format!("{} µm", format_length(length_um)),
        x: (x0 + length_px / 2) as f64,
        y: (y0 as i32 - (0.25 * font_px) as i32) as f64,
        font_px,
        bold: false,
        anchor: Anchor::BottomCenter,
    };
    draw_text(panel, &caption)?;
    let drawn = DrawnScaleBar {
        requested_um: bar.length_um,
        length_um,
        length_px,
        x0,
        y0,
        thickness,
    };
    Ok((drawn, caption))
}

/// `100`, `2.5`, `0.02`: a length without trailing zeros.
fn format_length(um: f64) -> String {
    let s = format!("{um:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// Draws a caption (black text) onto an image with the embedded font.
fn draw_text(image: &mut RgbImage, caption: &Caption) -> Result<(), VizError> {
    crate::fonts::ensure_registered();
    let (w, h) = (image.width as u32, image.height as u32);
    let root = BitMapBackend::with_buffer(&mut image.pixels, (w, h)).into_drawing_area();
    let style = if caption.bold {
        FontStyle::Bold
    } else {
        FontStyle::Normal
    };
    let font = FontDesc::new(
        FontFamily::Name(crate::fonts::FAMILY),
        caption.font_px,
        style,
    );
    let anchor = match caption.anchor {
        Anchor::TopLeft => Pos::new(HPos::Left, VPos::Top),
        Anchor::BottomCenter => Pos::new(HPos::Center, VPos::Bottom),
    };
    let text_style = TextStyle::from(font).color(&BLACK).pos(anchor);
    let at = (caption.x as i32, caption.y as i32);
    root.draw(&Text::new(caption.text.clone(), at, text_style))
        .map_err(|e| VizError::Drawing(e.to_string()))?;
    root.present().map_err(|e| VizError::Drawing(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_lengths_and_labels() {
        assert_eq!(nice_length(40.0), 10.0);
        assert_eq!(nice_length(9.0), 2.0);
        assert_eq!(nice_length(4.4), 1.0);
        assert_eq!(format_length(100.0), "100");
        assert_eq!(format_length(2.5), "2.5");
        assert_eq!(default_grid(6), (3, 2));
        assert_eq!(default_grid(1), (1, 1));
        assert_eq!(default_grid(4), (2, 2));
    }
}
