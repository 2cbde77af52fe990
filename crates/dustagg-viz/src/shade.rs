//! Shading of a [`DepthImage`]: Lambert diffuse light from the upper left, a weak specular
//! highlight, a mild depth cue (farther surfaces slightly darker), and **screen-space ambient
//! occlusion** so that pores and creases between monomers read as dark.
//!
//! The occlusion of a visible point is estimated from the depth buffer alone (the horizon idea
//! of Bavoil & Sainz 2008, in its simplest form): around the pixel, `SAMPLES` offsets on a
//! golden-angle spiral, rotated per pixel, look up the visible depth; a sample nearer to the
//! viewer by `dz` at screen distance `d` blocks the sky by about `dz / sqrt(dz^2 + d^2)` (the
//! sine of its elevation), faded out when `dz` exceeds a range, so that a body far in front does
//! not cast a halo. Two radii are used: a small one (about three monomer radii: contacts and
//! small pores) and a large one (a twentieth of the picture: deep pores, the porous interior).
//! The per-pixel rotation of the pattern trades banding for fine noise, which a 3x3 average of
//! the occlusion over visible pixels removes. The cost is `O(pixels)`, independent of the
//! number of monomers, and needs no 3-D acceleration structure.

use crate::image::RgbImage;
use crate::raster::{DepthImage, BACKGROUND};
use rayon::prelude::*;

/// Samples per occlusion radius.
const SAMPLES: usize = 12;

/// Light direction (toward the light), screen coordinates `x` right, `y` up, `z` to the viewer.
const LIGHT: [f32; 3] = [-0.45, 0.55, 0.70];

/// Shades `depth` into an RGB image: `color(i)` is the base colour (linear `[0, 1]`) of sphere
/// `i`, `spheres[i]` its screen sphere, `unit` the monomer radius in pixels (the geometric-mean
/// radius for unequal monomers), which sets the scale of the small occlusion radius.
pub(crate) fn shade(
    depth: &DepthImage,
    spheres: &[crate::raster::ScreenSphere],
    unit: f32,
    color: &(dyn Fn(usize) -> [f32; 3] + Sync),
    background: [u8; 3],
) -> RgbImage {
    let (width, height) = (depth.width, depth.height);
    let small = (3.0 * unit).clamp(2.0, 60.0);
    let large = (0.05 * width.min(height) as f32).max(2.0 * small);
    let raw: Vec<f32> = (0..height)
        .into_par_iter()
        .flat_map_iter(|row| {
            (0..width).map(move |col| {
                let occ_small = occlusion(depth, col, row, small, 0);
                let occ_large = occlusion(depth, col, row, large, 1);
                (1.0 - 0.75 * occ_small) * (1.0 - 0.65 * occ_large)
            })
        })
        .collect();
    let ambient = blur_visible(depth, &raw);
    drop(raw);
    let (z_near, z_far) = depth_range(depth);
    let light = normalize(LIGHT);
    let half = normalize([light[0], light[1], light[2] + 1.0]);
    let mut image = RgbImage::filled(width, height, background);
    image
        .pixels
        .par_chunks_mut(width * 3)
        .enumerate()
        .for_each(|(row, out)| {
            for col in 0..width {
                let p = row * width + col;
                let index = depth.hit[p];
                if index == BACKGROUND {
                    continue;
                }
                let s = spheres[index as usize];
                let n = [
                    (col as f32 + 0.5 - s.x) / s.r,
                    -(row as f32 + 0.5 - s.y) / s.r,
                    (depth.depth[p] - s.z) / s.r,
                ];
                let n = normalize(n);
                let diffuse = dot(n, light).max(0.0);
                let specular = dot(n, half).max(0.0).powi(40);
                let ao = ambient[p];
                let cue = if z_near > z_far {
                    0.78 + 0.22 * (depth.depth[p] - z_far) / (z_near - z_far)
                } else {
                    1.0
                };
                let base = color(index as usize);
                let lit = (0.38 * ao + 0.72 * diffuse * (0.5 + 0.5 * ao)) * cue;
                for c in 0..3 {
                    let v = base[c] * lit + 0.18 * specular * ao;
                    out[col * 3 + c] = (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
                }
            }
        });
    image
}

/// Fraction of the sky hidden at pixel `(col, row)`, sampled within `radius` pixels.
fn occlusion(depth: &DepthImage, col: usize, row: usize, radius: f32, salt: usize) -> f32 {
    let width = depth.width;
    let p = row * width + col;
    if depth.hit[p] == BACKGROUND {
        return 0.0;
    }
    let z = depth.depth[p];
    let range = 2.0 * radius;
    // Interleaved 4x4 rotation of the spiral, different for the two radii.
    let cell = ((row + 2 * salt) % 4) * 4 + (col + salt) % 4;
    let rotation = (BAYER[cell] as f32 + 0.5) / 16.0 * std::f32::consts::TAU;
    let mut blocked = 0.0;
    for k in 0..SAMPLES {
        let t = (k as f32 + 0.5) / SAMPLES as f32;
        let d = radius * t.sqrt();
        let angle = rotation + k as f32 * 2.399_963;
        let x = col as f32 + 0.5 + d * angle.cos();
        let y = row as f32 + 0.5 + d * angle.sin();
        if x < 0.0 || y < 0.0 || x >= width as f32 || y >= depth.height as f32 {
            continue;
        }
        let q = y as usize * width + x as usize;
        if depth.hit[q] == BACKGROUND {
            continue;
        }
        let dz = depth.depth[q] - z;
        if dz <= 0.0 {
            continue;
        }
        let fade = (2.0 - dz / range).clamp(0.0, 1.0);
        blocked += fade * dz / (dz * dz + d * d).sqrt();
    }
    blocked / SAMPLES as f32
}

/// The 4x4 Bayer matrix, a well-spread order of 16 rotations.
const BAYER: [u8; 16] = [0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5];

/// 3x3 average of `values` over visible pixels (background neighbours are skipped).
fn blur_visible(depth: &DepthImage, values: &[f32]) -> Vec<f32> {
    let (width, height) = (depth.width, depth.height);
    (0..height)
        .into_par_iter()
        .flat_map_iter(|row| {
            (0..width).map(move |col| {
                let mut sum = 0.0;
                let mut count = 0.0;
                for r in row.saturating_sub(1)..(row + 2).min(height) {
                    for c in col.saturating_sub(1)..(col + 2).min(width) {
                        let q = r * width + c;
                        if depth.hit[q] != BACKGROUND {
                            sum += values[q];
                            count += 1.0;
                        }
                    }
                }
                if count > 0.0 {
                    sum / count
                } else {
                    1.0
                }
            })
        })
        .collect()
}

/// Nearest and farthest visible depth (`(0, 0)` when nothing is visible).
fn depth_range(depth: &DepthImage) -> (f32, f32) {
    let mut near = f32::NEG_INFINITY;
    let mut far = f32::INFINITY;
    for (&z, &h) in depth.depth.iter().zip(&depth.hit) {
        if h != BACKGROUND {
            near = near.max(z);
            far = far.min(z);
        }
    }
    if near < far {
        (0.0, 0.0)
    } else {
        (near, far)
    }
}

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn normalize(a: [f32; 3]) -> [f32; 3] {
    let l = dot(a, a).sqrt();
    if l > 0.0 {
        [a[0] / l, a[1] / l, a[2] / l]
    } else {
        [0.0, 0.0, 1.0]
    }
}
