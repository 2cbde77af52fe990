//! The vector form of a render ([`crate::render::render_with_vector`]): every monomer that the
//! raster render shows, as a flat disc in panel pixels, listed back to front, plus the panel's
//! captions (label, scale bar). [`VectorPicture::to_svg`](crate::svg) writes it as SVG.
//!
//! **Visibility** comes from the raster render itself: a monomer is kept when it is the nearest
//! surface at the centre of at least one pixel of its panel (the depth buffer's `hit` index), so
//! the vector picture holds at most one disc per pixel, however many monomers the aggregate has
//! (a hidden monomer is never listed).
//!
//! **Colour**: a disc is filled with the mean colour of the raster pixels it owns (shading,
//! occlusion and depth cue included), so the vector picture reads like the raster one with the
//! shading flattened per monomer.
//!
//! **Levels of detail**: besides every visible monomer (level 0, cells of one pixel), each panel
//! keeps coarser lists for cells of `c x c` pixels ([`CELLS`]): in each cell the visible monomer
//! that owns most of its pixels stands for the cell, coloured with the mean of the cell's covered
//! pixels. A large aggregate with sub-pixel monomers has about one visible monomer per covered
//! pixel; a coarser level keeps its tone and outline with a fraction of the circles (the SVG
//! writer takes the finest level that fits its cap). A panel's levels stop at the first with at
//! most [`FEW`] circles.
//!
//! **Drawn radius** ([`Circle::radius`]): the projected radius, except for a monomer smaller
//! than its cell (every sub-pixel monomer, even at level 0), which owns whole pixels in the
//! raster. Such a disc is drawn larger: inside a solid region (its cells and their neighbours
//! all fully covered) it reaches the farthest corner of its cells, so that solid regions have
//! no gaps; elsewhere it is the disc around its cell ([`MIN_RADIUS`]) shrunk with the square
//! root of the cell's coverage. Checked on the quick paper's image figures (monomers of 0.28 and
//! 0.44 px), on those of `paper --scale-down 5` and on six panels of a 3 x 10^6 BPCA (0.69 px):
//! the SVG, rasterised by librsvg, has the PNG's mean darkness (255 minus the mean brightness)
//! within 4 % at every level; discs of the true radius are 20-50 % too pale.
//!
//! **Order**: discs are sorted by the depth of their centres, farthest first (ties: higher index
//! first, so the lower index ends on top, as in the raster). For spheres that do not overlap,
//! of equal radii or not, this painter's order is exact: the radical plane of two spheres
//! (where their power distances agree) separates them, and a view ray coming from the viewer
//! starts on the side of the sphere with the nearer centre, so it meets that one first.

use crate::image::RgbImage;
use crate::raster::{DepthImage, ScreenSphere, BACKGROUND};
use rayon::prelude::*;

/// One visible monomer, in the pixel coordinates of its panel (`x` right, `y` down; pixel `i`
/// spans `[i, i+1)`), as the raster render sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    /// Index of the monomer in its scene's `positions`.
    pub index: u32,
    /// Column coordinate of the centre.
    pub x: f32,
    /// Row coordinate of the centre.
    pub y: f32,
    /// Depth of the centre toward the viewer, in pixels (larger is nearer).
    pub depth: f32,
    /// Radius to draw, in pixels: the projected radius, or more for a monomer smaller than its
    /// cell (see the module notes).
    pub radius: f32,
    /// Covered pixels of the cells this monomer stands for: at level 0, the pixels where it is
    /// the visible surface (at least 1).
    pub pixels: u32,
    /// Fill: the mean colour of those pixels.
    pub color: [u8; 3],
}

/// Cell edges, in pixels, of the levels of detail (level 0 is every visible monomer).
pub const CELLS: [usize; 10] = [1, 2, 3, 4, 6, 8, 12, 16, 24, 32];

/// A panel's levels stop at the first with at most this many circles.
pub const FEW: usize = 64;

/// Radius, in cell edges, of the disc of a monomer smaller than its cell outside solid regions:
/// the disc around the cell (`sqrt(2)/2`), shrunk with the square root of the cell's coverage.
pub const MIN_RADIUS: f32 = std::f32::consts::FRAC_1_SQRT_2;

/// The circles of one level of detail, back to front.
#[derive(Clone, Debug, PartialEq)]
pub struct Level {
    /// Cell edge in pixels (1: every visible monomer).
    pub cell: usize,
    /// One circle per monomer that stands for at least one cell.
    pub circles: Vec<Circle>,
}

/// Where a caption's anchor point sits on its text.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// The anchor is the top-left corner of the text (panel labels).
    TopLeft,
    /// The anchor is the middle of the text's bottom edge (the scale bar's length).
    BottomCenter,
}

/// A line of black text, in panel pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct Caption {
    /// The text.
    pub text: String,
    /// Column of the anchor point.
    pub x: f64,
    /// Row of the anchor point.
    pub y: f64,
    /// Font size in pixels as the raster render uses it (plotters' size).
    pub font_px: f64,
    /// Bold (labels) or regular.
    pub bold: bool,
    /// Which point of the text `(x, y)` is.
    pub anchor: Anchor,
}

/// A black bar, in panel pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bar {
    /// First column.
    pub x0: f64,
    /// First row.
    pub y0: f64,
    /// Length in pixels.
    pub width: f64,
    /// Thickness in pixels.
    pub height: f64,
}

/// One panel of a vector picture.
#[derive(Clone, Debug, PartialEq)]
pub struct VectorPanel {
    /// Column of the panel's top-left corner in the whole picture.
    pub x0: usize,
    /// Row of the panel's top-left corner in the whole picture.
    pub y0: usize,
    /// Monomer radius in pixels (the same for every panel; for unequal monomers the geometric
    /// mean radius, each [`Circle`] having its own).
    pub radius: f32,
    /// Levels of detail, finest first: `levels[0]` has cells of one pixel, i.e. every visible
    /// monomer.
    pub levels: Vec<Level>,
    /// The scale bar and its length caption, if drawn.
    pub scale_bar: Option<(Bar, Caption)>,
    /// The panel label, if any.
    pub label: Option<Caption>,
}

/// A whole render as vector shapes: panels of `panel_size` pixels square on a background.
#[derive(Clone, Debug, PartialEq)]
pub struct VectorPicture {
    /// Width of the picture in pixels (columns of the grid times `panel_size`).
    pub width: usize,
    /// Height of the picture in pixels.
    pub height: usize,
    /// Edge of each panel in pixels.
    pub panel_size: usize,
    /// Background colour.
    pub background: [u8; 3],
    /// The panels, in the order of the scenes.
    pub panels: Vec<VectorPanel>,
}

impl VectorPanel {
    /// Every visible monomer, back to front (level 0).
    pub fn circles(&self) -> &[Circle] {
        self.levels.first().map_or(&[], |l| l.circles.as_slice())
    }

    /// Level `k`, or the coarsest there is.
    pub fn level(&self, k: usize) -> Option<&Level> {
        self.levels.get(k).or(self.levels.last())
    }
}

impl VectorPicture {
    /// Visible monomers over all panels.
    pub fn circle_count(&self) -> usize {
        self.panels.iter().map(|p| p.circles().len()).sum()
    }
}

/// The levels of detail of a rasterised panel ([`CELLS`], up to the first with at most
/// [`FEW`] circles); arguments as for [`cell_circles`].
pub(crate) fn levels(
    depth: &DepthImage,
    spheres: &[ScreenSphere],
    shaded: &RgbImage,
    original: Option<&[u32]>,
) -> Vec<Level> {
    let mut levels = Vec::new();
    for cell in CELLS {
        let circles = cell_circles(depth, spheres, shaded, original, cell);
        let few = circles.len() <= FEW;
        levels.push(Level { cell, circles });
        if few {
            break;
        }
    }
    levels
}

/// The circles of a rasterised panel at cells of `cell x cell` pixels, back to front: for each
/// cell with a covered pixel, the monomer that owns most of its pixels (ties: the nearer centre,
/// then the lower index), merged over the cells each stands for. With `cell = 1` these are the
/// visible monomers. `spheres` are the screen spheres that were rasterised, `shaded` the panel
/// as shaded (before captions are drawn), `original` the scene index of each sphere when a slice
/// dropped some (`None`: sphere `i` is monomer `i`).
pub(crate) fn cell_circles(
    depth: &DepthImage,
    spheres: &[ScreenSphere],
    shaded: &RgbImage,
    original: Option<&[u32]>,
    cell: usize,
) -> Vec<Circle> {
    let (width, height) = (depth.width, depth.height);
    let (columns, rows) = (width.div_ceil(cell), height.div_ceil(cell));
    let span = |i: usize, n: usize| (i * cell, ((i + 1) * cell).min(n));
    // One entry per covered cell, row by row: at most one per pixel, whatever the number of
    // monomers.
    let mut owners: Vec<CellOwner> = (0..rows)
        .into_par_iter()
        .flat_map_iter(|row| {
            let mut hits: Vec<u32> = Vec::with_capacity(cell * cell);
            (0..columns).filter_map(move |column| {
                let (x0, x1) = span(column, width);
                let (y0, y1) = span(row, height);
                hits.clear();
                let mut sum = [0u64; 3];
                for y in y0..y1 {
                    for x in x0..x1 {
                        let p = y * width + x;
                        let h = depth.hit[p];
                        if h == BACKGROUND {
                            continue;
                        }
                        hits.push(h);
                        for (c, s) in sum.iter_mut().enumerate() {
                            *s += u64::from(shaded.pixels[3 * p + c]);
                        }
                    }
                }
                hits.sort_unstable();
                let sphere = hits
                    .chunk_by(|a, b| a == b)
                    .map(|run| (run[0], run.len()))
                    .max_by(|a, b| {
                        let (za, zb) = (spheres[a.0 as usize].z, spheres[b.0 as usize].z);
                        a.1.cmp(&b.1).then(za.total_cmp(&zb)).then(b.0.cmp(&a.0))
                    })?
                    .0;
                let s = spheres[sphere as usize];
                let far = |lo: usize, hi: usize, at: f32| {
                    (lo as f32 - at).abs().max((hi as f32 - at).abs())
                };
                Some(CellOwner {
                    sphere,
                    cell: (row * columns + column) as u32,
                    covered: hits.len() as u32,
                    area: ((x1 - x0) * (y1 - y0)) as u32,
                    sum,
                    reach: far(x0, x1, s.x).hypot(far(y0, y1, s.y)),
                })
            })
        })
        .collect();
    // Cells whose every neighbour (and themselves) is fully covered: inside a solid region.
    let mut full = vec![false; rows * columns];
    for o in &owners {
        full[o.cell as usize] = o.covered == o.area;
    }
    let inside = |c: usize| {
        let (row, column) = (c / columns, c % columns);
        (row.saturating_sub(1)..(row + 2).min(rows)).all(|r| {
            (column.saturating_sub(1)..(column + 2).min(columns)).all(|q| full[r * columns + q])
        })
    };
    owners.par_sort_unstable_by_key(|o| (o.sphere, o.cell));
    let mut circles: Vec<Circle> = owners
        .chunk_by(|a, b| a.sphere == b.sphere)
        .map(|run| {
            let sphere = run[0].sphere;
            let mut sum = [0u64; 3];
            let (mut covered, mut area, mut reach) = (0u32, 0u32, 0f32);
            let mut solid = true;
            for o in run {
                covered += o.covered;
                area += o.area;
                reach = reach.max(o.reach);
                solid &= inside(o.cell as usize);
                for (total, part) in sum.iter_mut().zip(o.sum) {
                    *total += part;
                }
            }
            let n = u64::from(covered);
            let s = spheres[sphere as usize];
            let radius = s.r;
            let drawn = if radius < cell as f32 && solid {
                reach
            } else {
                MIN_RADIUS * cell as f32 * (covered as f32 / area as f32).sqrt()
            };
            Circle {
                index: original.map_or(sphere, |o| o[sphere as usize]),
                x: s.x,
                y: s.y,
                depth: s.z,
                radius: radius.max(drawn),
                pixels: covered,
                color: sum.map(|v| ((v + n / 2) / n) as u8),
            }
        })
        .collect();
    circles.sort_unstable_by(|a, b| a.depth.total_cmp(&b.depth).then(b.index.cmp(&a.index)));
    circles
}

/// The monomer that stands for one cell (index `cell`, row-major), the cell's covered pixels,
/// its area, their colour sum, and the distance from the monomer's centre to the cell's
/// farthest corner.
struct CellOwner {
    sphere: u32,
    cell: u32,
    covered: u32,
    area: u32,
    sum: [u64; 3],
    reach: f32,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::rasterize;

    #[test]
    fn hidden_spheres_are_dropped_and_the_rest_sorted_far_to_near() {
        let spheres = [
            ScreenSphere {
                x: 20.0,
                y: 20.0,
                z: 0.0,
                r: 8.0,
            },
            // Straight behind sphere 0: hidden.
            ScreenSphere {
                x: 20.0,
                y: 20.0,
                z: -10.0,
                r: 8.0,
            },
            // In front of sphere 0, half overlapping it.
            ScreenSphere {
                x: 28.0,
                y: 20.0,
                z: 8.0,
                r: 8.0,
            },
        ];
        let depth = rasterize(&spheres, 48, 40);
        let mut shaded = RgbImage::filled(48, 40, [255, 255, 255]);
        shaded.fill_rect(0, 0, 48, 40, [10, 20, 30]);
        let circles = cell_circles(&depth, &spheres, &shaded, Some(&[5, 6, 7]), 1);
        let order: Vec<u32> = circles.iter().map(|c| c.index).collect();
        assert_eq!(order, [5, 7]);
        assert!(circles.iter().all(|c| c.color == [10, 20, 30]));
        let owned: u32 = circles.iter().map(|c| c.pixels).sum();
        let covered = depth.hit.iter().filter(|&&h| h != BACKGROUND).count();
        assert_eq!(owned as usize, covered);
        assert!(
            circles[1].pixels > circles[0].pixels,
            "the front sphere is whole"
        );
    }

    #[test]
    fn coarse_cells_keep_the_main_owner_and_sub_pixel_discs_fill_solid_regions() {
        // A solid 12 x 12 block of sub-pixel spheres, each 0.3 px right of a pixel centre.
        let spheres: Vec<ScreenSphere> = (0..144)
            .map(|i| ScreenSphere {
                x: (4 + i % 12) as f32 + 0.8,
                y: (4 + i / 12) as f32 + 0.5,
                z: (i % 7) as f32,
                r: 0.4,
            })
            .collect();
        let depth = rasterize(&spheres, 20, 20);
        let shaded = RgbImage::filled(20, 20, [100, 100, 100]);
        let fine = cell_circles(&depth, &spheres, &shaded, None, 1);
        assert_eq!(fine.len(), 144, "one pixel each");
        let around = std::f32::consts::FRAC_1_SQRT_2;
        let reach = (0.8f32 * 0.8 + 0.5 * 0.5).sqrt();
        for c in &fine {
            let rim = c.x < 5.0 || c.x > 15.0 || c.y < 5.0 || c.y > 15.0;
            let expected = if rim { around } else { reach };
            assert!((c.radius - expected).abs() < 1e-5, "{c:?}");
        }
        // Cells of 4 px: one circle per cell, each standing for its 16 pixels.
        let coarse = cell_circles(&depth, &spheres, &shaded, None, 4);
        assert_eq!(coarse.len(), 9);
        assert!(coarse
            .iter()
            .all(|c| c.pixels == 16 && c.color == [100, 100, 100]));
        assert!(
            coarse.windows(2).all(|w| w[0].depth <= w[1].depth),
            "back to front"
        );
    }
}
