//! Visibility: which sphere each pixel sees, and at what depth, for an orthographic view of
//! spheres (each of its own radius).
//!
//! An orthographic ray through pixel centre `(u, v)` meets a sphere of centre `(x, y, z)` (screen
//! coordinates, depth `z` toward the viewer) and radius `R` first at depth
//! `z + sqrt(R^2 - (u-x)^2 - (v-y)^2)`, so casting one ray per pixel and keeping the nearest
//! hit is exactly a depth-buffered rasterisation of the front hemispheres. To avoid testing every
//! sphere per pixel, the projected discs are **bucketed into 16x16-pixel tiles** (a counting
//! sort: every tile lists the spheres whose disc overlaps it). Each tile then sorts its list
//! nearest first (by the front point `z + R`) and rasterises it into a small depth buffer; once
//! every pixel of the tile is covered and the next sphere's front lies behind the farthest
//! visible depth of the tile, no later sphere can be seen and the tile is done. Rows of tiles run
//! in parallel (rayon). The result does not depend on the thread count: ties in depth go to the
//! sphere that sorts first (nearer front, then lower index).
//!
//! Memory: 16 bytes per sphere for the projected centres and radii plus 4 bytes per tile entry (about 1-2
//! per sphere), and 8 bytes per pixel.

use rayon::prelude::*;

/// Tile edge in pixels.
pub const TILE: usize = 16;

/// No sphere at this pixel.
pub const BACKGROUND: u32 = u32::MAX;

/// A sphere in pixel coordinates: centre `x` to the right, `y` down (image rows), `z` toward
/// the viewer, and radius `r`, all in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScreenSphere {
    /// Column coordinate of the centre (pixel `i` spans `[i, i+1)`).
    pub x: f32,
    /// Row coordinate of the centre.
    pub y: f32,
    /// Depth toward the viewer.
    pub z: f32,
    /// Radius.
    pub r: f32,
}

impl ScreenSphere {
    /// Depth of the sphere's front point, the nearest any pixel can see it.
    #[inline]
    pub fn front(&self) -> f32 {
        self.z + self.r
    }
}

/// What every pixel sees.
#[derive(Clone, Debug, PartialEq)]
pub struct DepthImage {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Depth of the visible surface (toward the viewer); `-inf` for background.
    pub depth: Vec<f32>,
    /// Index of the visible sphere, or [`BACKGROUND`].
    pub hit: Vec<u32>,
}

/// Casts one orthographic ray through the centre of every pixel of a `width x height` image and
/// records the nearest sphere it meets.
pub fn rasterize(spheres: &[ScreenSphere], width: usize, height: usize) -> DepthImage {
    let tiles_x = width.div_ceil(TILE);
    let tiles_y = height.div_ceil(TILE);
    let tile_range = |s: &ScreenSphere| -> Option<(usize, usize, usize, usize)> {
        let (x0, x1) = (s.x - s.r, s.x + s.r);
        let (y0, y1) = (s.y - s.r, s.y + s.r);
        if !(x1 > 0.0 && y1 > 0.0 && x0 < width as f32 && y0 < height as f32) {
            return None;
        }
        let clamp = |v: f32, n: usize| ((v.max(0.0) as usize) / TILE).min(n - 1);
        Some((
            clamp(x0, tiles_x),
            clamp(x1, tiles_x),
            clamp(y0, tiles_y),
            clamp(y1, tiles_y),
        ))
    };
    // Counting sort of (tile, sphere) pairs: count, prefix sum, fill (in index order).
    let mut start = vec![0usize; tiles_x * tiles_y + 1];
    for s in spheres {
        if let Some((tx0, tx1, ty0, ty1)) = tile_range(s) {
            for ty in ty0..=ty1 {
                for tx in tx0..=tx1 {
                    start[ty * tiles_x + tx + 1] += 1;
                }
            }
        }
    }
    for t in 1..start.len() {
        start[t] += start[t - 1];
    }
    let mut cursor = start.clone();
    let mut entries = vec![0u32; start[start.len() - 1]];
    for (index, s) in spheres.iter().enumerate() {
        if let Some((tx0, tx1, ty0, ty1)) = tile_range(s) {
            for ty in ty0..=ty1 {
                for tx in tx0..=tx1 {
                    let t = ty * tiles_x + tx;
                    entries[cursor[t]] = index as u32;
                    cursor[t] += 1;
                }
            }
        }
    }
    drop(cursor);

    let mut depth = vec![f32::NEG_INFINITY; width * height];
    let mut hit = vec![BACKGROUND; width * height];
    // Split the entries into the contiguous runs of each row of tiles.
    let mut rows: Vec<&mut [u32]> = Vec::with_capacity(tiles_y);
    let mut rest = entries.as_mut_slice();
    for ty in 0..tiles_y {
        let len = start[(ty + 1) * tiles_x] - start[ty * tiles_x];
        let (row, tail) = rest.split_at_mut(len);
        rows.push(row);
        rest = tail;
    }
    rows.into_par_iter()
        .zip(depth.par_chunks_mut(width * TILE))
        .zip(hit.par_chunks_mut(width * TILE))
        .enumerate()
        .for_each(|(ty, ((row_entries, depth_rows), hit_rows))| {
            let row_start = start[ty * tiles_x];
            let mut tile = TileBuffer::new();
            for tx in 0..tiles_x {
                let t = ty * tiles_x + tx;
                let list = &mut row_entries[start[t] - row_start..start[t + 1] - row_start];
                let x0 = tx * TILE;
                let y0 = ty * TILE;
                let w = TILE.min(width - x0);
                let h = TILE.min(height - y0);
                tile.draw(spheres, list, x0, y0, w, h);
                for row in 0..h {
                    let to = row * width + x0;
                    depth_rows[to..to + w].copy_from_slice(&tile.depth[row * TILE..row * TILE + w]);
                    hit_rows[to..to + w].copy_from_slice(&tile.hit[row * TILE..row * TILE + w]);
                }
            }
        });
    DepthImage {
        width,
        height,
        depth,
        hit,
    }
}

/// Depth buffer of one tile.
struct TileBuffer {
    depth: [f32; TILE * TILE],
    hit: [u32; TILE * TILE],
}

impl TileBuffer {
    fn new() -> Self {
        Self {
            depth: [f32::NEG_INFINITY; TILE * TILE],
            hit: [BACKGROUND; TILE * TILE],
        }
    }

    /// Rasterises the spheres of `list` (sorted here, nearest front first) into the `w x h`
    /// tile whose top-left pixel is `(x0, y0)`.
    fn draw(
        &mut self,
        spheres: &[ScreenSphere],
        list: &mut [u32],
        x0: usize,
        y0: usize,
        w: usize,
        h: usize,
    ) {
        self.depth.fill(f32::NEG_INFINITY);
        self.hit.fill(BACKGROUND);
        list.sort_unstable_by(|&a, &b| {
            let (za, zb) = (spheres[a as usize].front(), spheres[b as usize].front());
            zb.total_cmp(&za).then(a.cmp(&b))
        });
        let area = w * h;
        let mut covered = 0;
        let mut farthest_visible = f32::NEG_INFINITY;
        for (k, &index) in list.iter().enumerate() {
            let s = spheres[index as usize];
            if covered == area {
                if k % 32 == 0 || farthest_visible == f32::NEG_INFINITY {
                    farthest_visible = (0..h)
                        .flat_map(|r| self.depth[r * TILE..r * TILE + w].iter().copied())
                        .fold(f32::INFINITY, f32::min);
                }
                if s.front() < farthest_visible {
                    break;
                }
            }
            let (radius, r2) = (s.r, s.r * s.r);
            // Rows and columns whose centres may fall inside the disc (one pixel of slack; the
            // exact test below uses global coordinates, as the brute-force oracle does).
            let local_y = s.y - y0 as f32;
            let local_x = s.x - x0 as f32;
            let row_lo = (local_y - radius - 1.0).floor().max(0.0) as usize;
            let row_hi = ((local_y + radius + 1.0).ceil().max(0.0) as usize).min(h);
            let col_lo = (local_x - radius - 1.0).floor().max(0.0) as usize;
            let col_hi = ((local_x + radius + 1.0).ceil().max(0.0) as usize).min(w);
            for row in row_lo..row_hi {
                let dy = (y0 + row) as f32 + 0.5 - s.y;
                let dy2 = dy * dy;
                if dy2 > r2 {
                    continue;
                }
                for col in col_lo..col_hi {
                    let dx = (x0 + col) as f32 + 0.5 - s.x;
                    let d2 = dx * dx + dy2;
                    if d2 > r2 {
                        continue;
                    }
                    let z = s.z + (r2 - d2).sqrt();
                    let p = row * TILE + col;
                    if z > self.depth[p] {
                        if self.hit[p] == BACKGROUND {
                            covered += 1;
                        }
                        self.depth[p] = z;
                        self.hit[p] = index;
                    }
                }
            }
        }
    }
}

/// The oracle of [`rasterize`]: every sphere tested at every pixel.
pub fn rasterize_brute_force(spheres: &[ScreenSphere], width: usize, height: usize) -> DepthImage {
    let mut depth = vec![f32::NEG_INFINITY; width * height];
    let mut hit = vec![BACKGROUND; width * height];
    for row in 0..height {
        for col in 0..width {
            let p = row * width + col;
            for (index, s) in spheres.iter().enumerate() {
                let dx = col as f32 + 0.5 - s.x;
                let dy = row as f32 + 0.5 - s.y;
                let d2 = dx * dx + dy * dy;
                let r2 = s.r * s.r;
                if d2 <= r2 {
                    let z = s.z + (r2 - d2).sqrt();
                    // Ties as in the tiles: the nearer front, then the lower index.
                    let better = z > depth[p]
                        || (z == depth[p] && hit[p] != BACKGROUND && {
                            let other = &spheres[hit[p] as usize];
                            (s.front(), std::cmp::Reverse(index as u32))
                                > (other.front(), std::cmp::Reverse(hit[p]))
                        });
                    if better {
                        depth[p] = z;
                        hit[p] = index as u32;
                    }
                }
            }
        }
    }
    DepthImage {
        width,
        height,
        depth,
        hit,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` random spheres of radii between `radius` and `radius * (1 + spread)`.
    fn cloud(n: usize, seed: u64, extent: f32, radius: f32, spread: f32) -> Vec<ScreenSphere> {
        let mut state = seed;
        let mut unit = || (crate::camera::splitmix64(&mut state) >> 40) as f32 / (1 << 24) as f32;
        (0..n)
            .map(|_| ScreenSphere {
                x: unit() * extent - 5.0,
                y: unit() * extent - 5.0,
                z: unit() * 50.0,
                r: radius * (1.0 + spread * unit()),
            })
            .collect()
    }

    #[test]
    fn bucketed_rasterisation_agrees_with_brute_force() {
        for (n, radius, seed) in [(1, 7.3, 1), (40, 3.1, 2), (400, 1.2, 3), (300, 9.7, 4)] {
            for spread in [0.0, 3.0] {
                let spheres = cloud(n, seed, 70.0, radius, spread);
                let fast = rasterize(&spheres, 61, 45);
                let slow = rasterize_brute_force(&spheres, 61, 45);
                assert_eq!(fast.hit, slow.hit, "n = {n}, radius = {radius}, {spread}");
                assert_eq!(fast.depth, slow.depth);
            }
        }
    }

    /// A large sphere behind a small one: the small one is seen where it lies in front, the
    /// large one around it, each over the disc of its own radius.
    #[test]
    fn unequal_spheres_cover_their_own_discs() {
        let s = [
            ScreenSphere {
                x: 20.0,
                y: 20.0,
                z: 0.0,
                r: 12.0,
            },
            ScreenSphere {
                x: 20.0,
                y: 20.0,
                z: 15.0,
                r: 3.0,
            },
        ];
        let image = rasterize(&s, 40, 40);
        let count = |k: u32| image.hit.iter().filter(|&&h| h == k).count() as f64;
        let pi = std::f64::consts::PI;
        assert!((count(1) - pi * 9.0).abs() < 6.0, "{}", count(1));
        assert!((count(0) - pi * (144.0 - 9.0)).abs() < 20.0, "{}", count(0));
        assert_eq!(image.hit[20 * 40 + 20], 1);
        // The pixel centre (20.5, 20.5) is 0.5 px^2 off the axis.
        assert!((image.depth[20 * 40 + 20] - (15.0 + 8.5f32.sqrt())).abs() < 1e-4);
    }

    #[test]
    fn one_sphere_covers_its_disc() {
        let s = [ScreenSphere {
            x: 20.0,
            y: 20.0,
            z: 0.0,
            r: 10.0,
        }];
        let image = rasterize(&s, 40, 40);
        assert_eq!(image.hit[20 * 40 + 20], 0);
        assert_eq!(image.hit[0], BACKGROUND);
        let covered = image.hit.iter().filter(|&&h| h == 0).count() as f64;
        assert!(
            (covered - std::f64::consts::PI * 100.0).abs() < 15.0,
            "{covered}"
        );
        assert!((image.depth[20 * 40 + 20] - 99.5f32.sqrt()).abs() < 1e-4);
    }
}
