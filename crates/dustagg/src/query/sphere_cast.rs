//! Sphere cast: the first contact of a unit sphere moving along a ray with the unit spheres
//! of a `SpatialGrid`.
//!
//! The ray is walked through the grid at two resolutions (a 3-D DDA, Amanatides & Woo 1987):
//! blocks first, skipping inactive ones, then cells inside active blocks. Entering a cell adds
//! the candidates of its 3x3x3 neighbourhood; since the walk is monotone along each axis, after
//! the first cell of a block only the 3x3 slab ahead of each step is new. The walk stops as soon
//! as the best contact found lies before the exit from the current cell: every monomer that
//! could touch the ray earlier has then been tested.

use super::{
    ray_sphere::{time_of_approach, time_of_impact},
    BestHit, CastHit,
};
use crate::grid::{
    block_of_cell, local_index, BlockCache, CellCoord, SpatialGrid, ABSENT, BLOCK_SIZE, CELL_SIZE,
};
use crate::math::{floor_to_i64, Point, Real, Vector, CONTACT_DISTANCE};

/// First contact of a unit sphere starting at `origin` and moving along the unit vector
/// `direction` by at most `max_distance`, with any sphere of `grid`.
pub fn sphere_cast(
    grid: &SpatialGrid,
    origin: Point,
    direction: Vector,
    max_distance: Real,
) -> Option<CastHit> {
    let mut best = BestHit::new(max_distance);
    cast_into(grid, origin, direction, 0, &mut best);
    best.hit()
}

/// First point along the segment from `origin` in the unit vector `direction`, of length
/// `max_distance`, that lies within `distance` of a centre of `grid` (`0 < distance <=
/// CELL_SIZE`): a sphere cast with an inflated contact distance in which a start within
/// `distance` of a centre is a hit at 0 whatever the direction. The swept test of the rotating
/// cast.
pub(crate) fn segment_cast(
    grid: &SpatialGrid,
    origin: Point,
    direction: Vector,
    max_distance: Real,
    distance: Real,
) -> Option<CastHit> {
    debug_assert!(distance > 0.0 && distance <= CELL_SIZE);
    let mut best = BestHit::new(max_distance);
    cast_at::<true>(grid, origin, direction, 0, distance, &mut best);
    best.hit()
}

/// Brute-force twin of [`sphere_cast`]: tests every sphere.
pub fn sphere_cast_brute_force(
    targets: &[Point],
    origin: Point,
    direction: Vector,
    max_distance: Real,
) -> Option<CastHit> {
    let mut best = BestHit::new(max_distance);
    for (i, c) in targets.iter().enumerate() {
        if let Some(t) = time_of_impact(origin, direction, *c) {
            best.offer(CastHit {
                time_of_impact: t,
                target: i as u32,
                projectile: 0,
            });
        }
    }
    best.hit()
}

/// The ray's parameter interval inside the grid's bounding box and its sphere about the
/// origin, both grown by the contact distance.
#[inline]
pub(super) fn clip_to_bounds(
    grid: &SpatialGrid,
    origin: Point,
    direction: Vector,
    inverse: Vector,
    contact: Real,
) -> Option<(Real, Real)> {
    let (lower, upper) = grid.bounds()?;
    let lower = lower - Vector::splat(contact);
    let upper = upper + Vector::splat(contact);
    let (mut t_in, mut t_out) = (0.0, Real::INFINITY);
    for axis in 0..3 {
        let (o, inv) = (origin[axis], inverse[axis]);
        if inv.is_infinite() {
            if o < lower[axis] || o > upper[axis] {
                return None;
            }
            continue;
        }
        // Finite differences times a finite inverse: never NaN.
        let (a, b) = ((lower[axis] - o) * inv, (upper[axis] - o) * inv);
        t_in = later(t_in, earlier(a, b));
        t_out = earlier(t_out, later(a, b));
    }
    if t_in > t_out {
        return None;
    }
    // The sphere about the origin that holds every centre, grown by the contact distance and
    // a relative margin far above the rounding of the intersection below.
    let radius = grid.radius_about_origin()?;
    let radius = (radius + contact) * (1.0 + 1e-6);
    let b = origin.dot(direction);
    let discriminant = b * b - (origin.length_squared() - radius * radius);
    if discriminant < 0.0 {
        return None;
    }
    let half_chord = discriminant.sqrt();
    let (t_in, t_out) = (
        later(t_in, -b - half_chord),
        earlier(t_out, -b + half_chord),
    );
    (t_in <= t_out).then_some((t_in, t_out))
}

/// A monotone walk of a ray through a regular lattice of cubes of edge `size`.
pub(super) struct Walk {
    pub(super) cell: CellCoord,
    step: [i64; 3],
    next: [Real; 3],
}

impl Walk {
    #[inline]
    pub(super) fn new(
        origin: Point,
        direction: Vector,
        inverse: Vector,
        start: Real,
        size: Real,
    ) -> Self {
        let p = origin + direction * start;
        let cell = [
            floor_to_i64(p.x / size),
            floor_to_i64(p.y / size),
            floor_to_i64(p.z / size),
        ];
        let mut walk = Self {
            cell,
            step: [0; 3],
            next: [Real::INFINITY; 3],
        };
        // An axis whose inverse is infinite (a zero or subnormal component) is never crossed,
        // as in `clip_to_bounds`: so every face time is finite or infinite, never NaN.
        for axis in 0..3 {
            if inverse[axis].is_finite() {
                walk.step[axis] = if direction[axis] > 0.0 { 1 } else { -1 };
                walk.next[axis] = walk.boundary(axis, origin, inverse, size);
            }
        }
        walk
    }

    /// Ray parameter at which the walk leaves the current cube along `axis`.
    #[inline]
    fn boundary(&self, axis: usize, origin: Point, inverse: Vector, size: Real) -> Real {
        face_time(
            self.cell[axis],
            self.step[axis],
            origin[axis],
            inverse[axis],
            size,
        )
    }

    /// Ray parameter at which the walk leaves the current cube.
    #[inline]
    pub(super) fn exit(&self) -> Real {
        earlier(earlier(self.next[0], self.next[1]), self.next[2])
    }

    /// Moves to the next cube; returns the axis crossed. Each axis has its own branch, with
    /// constant indices: indexing the walk by a computed axis kept it in memory, and each
    /// step waited on the store of the one before.
    #[inline]
    pub(super) fn advance(&mut self, origin: Point, inverse: Vector, size: Real) -> usize {
        let [nx, ny, nz] = self.next;
        if nx <= ny && nx <= nz {
            self.cell[0] += self.step[0];
            self.next[0] = face_time(self.cell[0], self.step[0], origin.x, inverse.x, size);
            0
        } else if ny <= nz {
            self.cell[1] += self.step[1];
            self.next[1] = face_time(self.cell[1], self.step[1], origin.y, inverse.y, size);
            1
        } else {
            self.cell[2] += self.step[2];
            self.next[2] = face_time(self.cell[2], self.step[2], origin.z, inverse.z, size);
            2
        }
    }
}

/// The smaller of two ray parameters that are never NaN, as one `minsd`: `f64::min` also
/// settles NaN, with four more instructions each time, and a walk step takes two (4% of a BPCA
/// run's instructions).
#[inline(always)]
fn earlier(a: Real, b: Real) -> Real {
    if a < b {
        a
    } else {
        b
    }
}

/// The larger of two ray parameters that are never NaN ([`earlier`]).
#[inline(always)]
fn later(a: Real, b: Real) -> Real {
    if a > b {
        a
    } else {
        b
    }
}

/// Ray parameter at which a walk in cube `cell` along one axis, stepping by `step`, leaves it:
/// where the ray (coordinate `origin`, inverse direction `inverse` on that axis) meets the
/// cube's far face.
#[inline(always)]
fn face_time(cell: i64, step: i64, origin: Real, inverse: Real, size: Real) -> Real {
    let face = cell + i64::from(step > 0);
    (face as Real * size - origin) * inverse
}

/// Casts the sphere with id `projectile` and offers its contacts to `best`.
pub(crate) fn cast_into(
    grid: &SpatialGrid,
    origin: Point,
    direction: Vector,
    projectile: u32,
    best: &mut BestHit,
) {
    cast_at::<false>(grid, origin, direction, projectile, CONTACT_DISTANCE, best);
}

/// [`cast_into`] with contact at centre distance `contact` (at most `CELL_SIZE`, so that
/// every centre within `contact` of a cell lies in its 3x3x3 neighbourhood); with `SEGMENT`,
/// a start within `contact` of a centre is a hit at 0 (see [`segment_cast`]).
#[inline(always)]
fn cast_at<const SEGMENT: bool>(
    grid: &SpatialGrid,
    origin: Point,
    direction: Vector,
    projectile: u32,
    contact: Real,
    best: &mut BestHit,
) {
    debug_assert!(
        (direction.length() - 1.0).abs() < 1e-9,
        "direction must be a unit vector"
    );
    let inverse = Vector::ONE / direction;
    let Some((t_in, t_out)) = clip_to_bounds(grid, origin, direction, inverse, contact) else {
        return;
    };
    if t_in > best.bound() {
        return;
    }
    let ray = Ray::<SEGMENT> {
        origin,
        direction,
        inverse,
        projectile,
        contact,
        coarse_contact: contact + 2.0 * grid.coarse_error(),
    };
    let mut cache = BlockCache::new();
    let mut blocks = Walk::new(origin, direction, inverse, t_in, BLOCK_SIZE);
    let mut entered = t_in;
    // The last cell the walk covered (see `Fresh`), and the axis by which it entered the
    // current block (none for the first).
    let mut covered = None;
    let mut entry_axis = None;
    // The cell walk as it left the last block walked, to go on with in the next one.
    let mut carried = None;
    loop {
        let exit = blocks.exit();
        let storage = grid.block_storage(blocks.cell);
        if storage != ABSENT {
            cache.remember(blocks.cell, storage);
            let home = Home {
                block: blocks.cell,
                storage,
                near: grid.near_mask(storage),
            };
            let span = (entered, exit);
            let entry = (&mut covered, entry_axis, &mut carried);
            if walk_cells(grid, &ray, &home, span, entry, &mut cache, best) {
                return;
            }
        }
        if exit >= earlier(best.bound(), t_out) {
            return;
        }
        entry_axis = Some(blocks.advance(origin, inverse, BLOCK_SIZE));
        entered = exit;
    }
}

struct Ray<const SEGMENT: bool> {
    origin: Point,
    direction: Vector,
    inverse: Vector,
    projectile: u32,
    /// Centre distance of contact.
    contact: Real,
    /// Contact distance grown by the grid's coarse error: the reach of the coarse test.
    coarse_contact: Real,
}

impl<const SEGMENT: bool> Ray<SEGMENT> {
    /// Offers stored point `index` if its coarse centre `coarse` could touch the ray before
    /// the best contact so far. The exact centre lies within `coarse_contact - contact` of the
    /// coarse one, so the ball of radius `contact` about it lies inside the ball of radius
    /// `coarse_contact` about the coarse centre: a ray that misses the larger ball, or enters
    /// it after the best contact, cannot touch the exact one earlier, and only such points
    /// are left out. So are the points behind the start: a sphere cast has no contact with a
    /// centre it does not approach ([`time_of_approach`]), and a centre whose coarse position
    /// lies more than the coarse error behind the start is not approached. (A segment cast
    /// hits a start within reach whatever the direction, so it leaves out only the balls that
    /// lie wholly behind the start.) Brownian steps start next to monomers, and without this
    /// test most of their candidates were the monomers they move away from, each an exact
    /// centre read from memory.
    #[inline]
    fn offer_coarse(&self, grid: &SpatialGrid, best: &mut BestHit, index: u32, coarse: Point) {
        let v = coarse - self.origin;
        let along = v.dot(self.direction);
        let slack = self.coarse_contact - self.contact;
        if !SEGMENT && along < -slack {
            return;
        }
        let reach2 = self.coarse_contact * self.coarse_contact;
        let across2 = v.length_squared() - along * along;
        if across2 > reach2 {
            return;
        }
        let half_chord = (reach2 - across2).sqrt();
        if along - half_chord > best.bound() || along + half_chord < 0.0 {
            return;
        }
        self.offer(best, index, grid.position(index));
    }

    #[inline]
    fn offer(&self, best: &mut BestHit, index: u32, center: Point) {
        let inside =
            SEGMENT && (self.origin - center).length_squared() <= self.contact * self.contact;
        let time = if inside {
            Some(0.0)
        } else {
            time_of_approach(self.origin, self.direction, center, self.contact)
        };
        if let Some(t) = time {
            best.offer(CastHit {
                time_of_impact: t,
                target: index,
                projectile: self.projectile,
            });
        }
    }

    #[inline]
    fn test_cell(
        &self,
        grid: &SpatialGrid,
        cell: CellCoord,
        cache: &mut BlockCache,
        best: &mut BestHit,
    ) {
        grid.for_each_coarse_in_cell(cell, cache, |index, coarse| {
            self.offer_coarse(grid, best, index, coarse)
        });
    }

    /// Tests the three cells `cell - x`, `cell`, `cell + x`.
    #[inline]
    fn test_row(
        &self,
        grid: &SpatialGrid,
        cell: CellCoord,
        cache: &mut BlockCache,
        best: &mut BestHit,
    ) {
        grid.for_each_coarse_in_row(cell, cache, |index, coarse| {
            self.offer_coarse(grid, best, index, coarse)
        });
    }
}

/// The block a ray is walking: its coordinates, storage and near mask. Cells and rows inside
/// it are tested without looking the block up again.
struct Home {
    block: CellCoord,
    storage: u32,
    near: [u64; 8],
}

impl Home {
    #[inline]
    fn contains(&self, cell: CellCoord) -> bool {
        // Axis by axis: comparing the arrays whole goes through memory (a stalled load).
        let block = block_of_cell(cell);
        block[0] == self.block[0] && block[1] == self.block[1] && block[2] == self.block[2]
    }
}

impl<const SEGMENT: bool> Ray<SEGMENT> {
    /// [`Ray::test_row`], read from `home` when the row lies inside it.
    #[inline]
    fn test_row_from(
        &self,
        grid: &SpatialGrid,
        home: &Home,
        row: CellCoord,
        cache: &mut BlockCache,
        best: &mut BestHit,
    ) {
        let x = row[0] & 7;
        if x != 0 && x != 7 && home.contains(row) {
            grid.for_each_coarse_in_block_row(
                home.storage,
                home.block,
                local_index(row),
                |index, coarse| self.offer_coarse(grid, best, index, coarse),
            );
        } else {
            self.test_row(grid, row, cache, best);
        }
    }

    /// [`Ray::test_cell`], read from `home` when the cell lies inside it.
    #[inline]
    fn test_cell_from(
        &self,
        grid: &SpatialGrid,
        home: &Home,
        cell: CellCoord,
        cache: &mut BlockCache,
        best: &mut BestHit,
    ) {
        if home.contains(cell) {
            grid.for_each_coarse_in_block_cell(
                home.storage,
                home.block,
                local_index(cell),
                |index, coarse| self.offer_coarse(grid, best, index, coarse),
            );
        } else {
            self.test_cell(grid, cell, cache, best);
        }
    }
}

/// What the 3x3x3 neighbourhood of the walk's current cell adds to the cells it has
/// *covered*: cells whose neighbourhood is tested or known empty. A cell whose near bit is
/// clear has an empty neighbourhood, and so has every cell of an absent block (blocks within
/// one cell of a monomer are stored), so every cell the ray crosses is covered, tested or not;
/// a step to the next cell along one axis adds only the 3x3 slab ahead of it.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Fresh {
    Whole,
    /// The slab at `cell[axis] + side`.
    Slab {
        axis: usize,
        side: i64,
    },
    Nothing,
}

impl Fresh {
    /// What the first cell `first` of a block's walk adds: nothing if it is the cell last
    /// covered, a slab if it neighbours that cell along one axis, or if the block was entered
    /// along `entry_axis` from a cell with an empty neighbourhood (an absent block's, or a
    /// cell of the block before whose near bit is clear); else the whole neighbourhood.
    fn at_entry(
        grid: &SpatialGrid,
        first: CellCoord,
        step: [i64; 3],
        (covered, entry_axis): (Option<CellCoord>, Option<usize>),
        cache: &mut BlockCache,
    ) -> Fresh {
        if let Some(last) = covered {
            let d = [first[0] - last[0], first[1] - last[1], first[2] - last[2]];
            let axis = match d.map(i64::abs) {
                [0, 0, 0] => return Fresh::Nothing,
                [1, 0, 0] => Some(0),
                [0, 1, 0] => Some(1),
                [0, 0, 1] => Some(2),
                _ => None,
            };
            if let Some(axis) = axis {
                return Fresh::Slab {
                    axis,
                    side: d[axis],
                };
            }
        }
        if let Some(axis) = entry_axis {
            let mut before = first;
            before[axis] -= step[axis];
            if !grid.cell_is_near(before, cache) {
                return Fresh::Slab {
                    axis,
                    side: step[axis],
                };
            }
        }
        Fresh::Whole
    }
}

impl<const SEGMENT: bool> Ray<SEGMENT> {
    /// Tests what `fresh` says the neighbourhood of cell `c` adds. (The offsets are arrays:
    /// iterating `-1..=1` cost more instructions, and `-1..2` more still.)
    fn test_fresh(
        &self,
        grid: &SpatialGrid,
        home: &Home,
        c: CellCoord,
        fresh: Fresh,
        cache: &mut BlockCache,
        best: &mut BestHit,
    ) {
        match fresh {
            Fresh::Nothing => {}
            Fresh::Slab { axis: 0, side } => {
                let x = c[0] + side;
                for dz in [-1, 0, 1] {
                    for dy in [-1, 0, 1] {
                        self.test_cell_from(grid, home, [x, c[1] + dy, c[2] + dz], cache, best);
                    }
                }
            }
            Fresh::Slab { axis, side } => {
                let other = 3 - axis;
                let mut row = c;
                row[axis] += side;
                for d in [-1, 0, 1] {
                    row[other] = c[other] + d;
                    self.test_row_from(grid, home, row, cache, best);
                }
            }
            Fresh::Whole => {
                for dz in [-1, 0, 1] {
                    for dy in [-1, 0, 1] {
                        self.test_row_from(grid, home, [c[0], c[1] + dy, c[2] + dz], cache, best);
                    }
                }
            }
        }
    }
}

/// Walks the cells of the active block `home` over the ray parameters `start..block_exit`;
/// returns true when the best contact is final. Each cell tests only what its neighbourhood
/// adds to the cells covered before ([`Fresh`]), and a cell with a clear near bit tests
/// nothing. `covered` is the last cell covered, kept from block to block, and `carried` the
/// cell walk as it left the block before, with what its next cell adds: when that cell lies in
/// `home` (the blocks are neighbours; cell and block faces are the same planes,
/// `8 x 2.125 = 17` exactly), the walk goes on from there instead of starting again at
/// `start`. (A walk started again can begin in a neighbouring block by rounding; cells and
/// rows outside `home` are looked up in the grid.)
fn walk_cells<const SEGMENT: bool>(
    grid: &SpatialGrid,
    ray: &Ray<SEGMENT>,
    home: &Home,
    (start, block_exit): (Real, Real),
    (covered, entry_axis, carried): (&mut Option<CellCoord>, Option<usize>, &mut Carried),
    cache: &mut BlockCache,
    best: &mut BestHit,
) -> bool {
    let (mut walk, mut fresh) = match carried.take() {
        Some((walk, fresh)) if home.contains(walk.cell) => (walk, fresh),
        _ => {
            let walk = Walk::new(ray.origin, ray.direction, ray.inverse, start, CELL_SIZE);
            let entry = (*covered, entry_axis);
            let fresh = Fresh::at_entry(grid, walk.cell, walk.step, entry, cache);
            (walk, fresh)
        }
    };
    // Once the walk is in `home` it stays there until it returns: a step out of `home` crosses
    // a block face, whose time is the block walk's own for that face (the same plane, the same
    // arithmetic), so it is at least `block_exit`.
    let mut inside = home.contains(walk.cell);
    loop {
        let c = walk.cell;
        debug_assert_eq!(inside, home.contains(c));
        let near = if inside {
            let bit = local_index(c);
            home.near[bit / 64] & (1 << (bit % 64)) != 0
        } else {
            grid.cell_is_near(c, cache)
        };
        if near {
            ray.test_fresh(grid, home, c, fresh, cache, best);
        }
        *covered = Some(c);
        let exit = walk.exit();
        if best.bound() < exit {
            return true;
        }
        let axis = walk.advance(ray.origin, ray.inverse, CELL_SIZE);
        fresh = Fresh::Slab {
            axis,
            side: walk.step[axis],
        };
        if exit >= block_exit {
            *carried = Some((walk, fresh));
            return false;
        }
        if !inside {
            inside = home.contains(walk.cell);
        }
    }
}

/// A cell walk that left its block, and what its next cell adds ([`walk_cells`]).
type Carried = Option<(Walk, Fresh)>;

#[cfg(test)]
mod tests;
