//! `DistanceBound`: a cheap lower bound on the distance from any point to the nearest stored
//! monomer centre, for the first-passage jumps of Brownian walks (walk-on-spheres: a walker
//! farther than `d` from every monomer may jump to a uniform point of a free sphere; Tolman &
//! Meakin 1989, Phys. Rev. A 40, 428, for off-lattice DLA).
//!
//! It is a pyramid of coarse distance maps: level `k` has cubic cells of `FINEST_CELL * 2^k`
//! r0. The finest level (`k = 0`, where the walks near the monomers ask) keeps in each cell
//! the squared Euclidean distance from the cell to the nearest centre, rounded down to
//! `EXACT_UNIT_SQ` and capped just below `((CAP - 1) s)^2` (squares need no root to insert,
//! and are finest near the 8 r0 a monomer's walk needs to jump at `L = 1`): a point of the
//! cell at distance `g` from the cell's nearest face is at least that distance plus `g` from
//! every centre outside the cell (the segment to the centre leaves the cell through a face).
//! The coarser levels keep each cell's Chebyshev distance, in cells, to the nearest cell that
//! holds a centre, capped at `CAP`: a point whose cell has distance `D >= 1` is at least
//! `(D - 1) s + g` from every centre (`s` the cell edge), since every occupied cell lies `D`
//! or more cells away along some axis. The levels are read from the finest one that can
//! beat the distance to the points' bounding box up to the first that is below its cap, and
//! the largest bound is kept. It never exceeds the true distance. Within the finest level's
//! reach it is within the cell's diagonal (`2 sqrt(3)` r0) of it, about 1 r0 on average;
//! farther out within about `sqrt(3)` of it plus two cells of the level that answers.
//!
//! Insertion lowers the `9^3` cells of the finest level about the point's cell, then marks
//! the point's cell at each coarser level, stopping at the first level where the cell was
//! already occupied (its parents are then too), and lowers the Chebyshev distances of the
//! `9^3` cells about each newly occupied cell: O(1) per monomer. Cells are kept in blocks of
//! `8^3` (one byte each), hashed by their integer coordinates packed into one word, so memory
//! follows the volume within `CAP` cells of the monomers at each scale, not the bounding box.

use crate::math::{floor_to_i64, Point, Real};
use rustc_hash::FxHashMap;

/// Edge of a cell of the finest level, in r0.
pub const FINEST_CELL: Real = 2.0;
/// Levels of the pyramid: the coarsest cells are `2^20` r0, past any grown aggregate, and
/// their reach (`CAP` cells, 5.2e6 r0) stays well inside the cells' range ([`CELL_RANGE`]).
const LEVELS: usize = 20;
/// Largest stored Chebyshev distance, in cells (must stay below the block edge).
const CAP: u8 = 5;
/// Cells along each axis, about an inserted point's cell, whose distance it may lower: cells
/// `CAP` or more away keep the cap.
const STENCIL_REACH: i64 = CAP as i64 - 1;
/// Unit (r0^2) of the squared distances of the finest level: they are rounded down to it.
const EXACT_UNIT_SQ: Real = 0.25;
/// Cap of the finest level, in `EXACT_UNIT_SQ` (7.98 r0): a cell more than `STENCIL_REACH`
/// cells away (along some axis) from a centre's cell is at least `STENCIL_REACH FINEST_CELL`
/// = 8 r0 from it, so cells outside the `9^3` about every centre may hold the cap.
/// (The cap is `u8::MAX`, where the saturating sums of `Level::lower_exact` stop.)
const EXACT_CAP: u8 = u8::MAX;
const _: () = assert!(
    EXACT_CAP as Real * EXACT_UNIT_SQ
        <= (STENCIL_REACH as Real * FINEST_CELL) * (STENCIL_REACH as Real * FINEST_CELL)
);
/// log2 of the cells along a block edge.
const BLOCK_SHIFT: u32 = 3;
/// Cells along a block edge.
const BLOCK_CELLS: i64 = 1 << BLOCK_SHIFT;
/// Cells per block.
const BLOCK_LEN: usize = 1 << (3 * BLOCK_SHIFT);
const _: () = assert!((CAP as i64) < BLOCK_CELLS);

type Key = [i64; 3];

/// Bits of each packed block coordinate ([`block_key`]).
const KEY_BITS: u32 = 21;
/// Cells kept along each axis about the origin, at every level: `|cell| < CELL_RANGE`, so a
/// block coordinate fits [`KEY_BITS`] signed bits (`1.7e7` r0 at level 0). Points without a
/// cell at the finest level kept are kept in the bounding box only, and a reading of the
/// pyramid at `q` is capped by the Chebyshev distance from `q` to the range's faces, the least
/// distance to any of them.
const CELL_RANGE: Real = (1u64 << (KEY_BITS - 1 + BLOCK_SHIFT)) as Real;

/// The hash key of a block: its three coordinates, each below `2^(KEY_BITS - 1)` in
/// magnitude ([`CELL_RANGE`]), packed one-to-one into a word (a third of the key's bytes, and
/// one multiplication to hash).
#[inline]
fn block_key(block: Key) -> u64 {
    const MASK: u64 = (1 << KEY_BITS) - 1;
    (block[0] as u64 & MASK)
        | ((block[1] as u64 & MASK) << KEY_BITS)
        | ((block[2] as u64 & MASK) << (2 * KEY_BITS))
}

/// One level: blocks of capped distances (the finest level's squared ones in `EXACT_UNIT_SQ`,
/// the others' Chebyshev ones in cells), found through a hash of their coordinates.
#[derive(Clone, Debug)]
struct Level {
    index: FxHashMap<u64, u32>,
    blocks: Vec<[u8; BLOCK_LEN]>,
    /// The distance of a cell no centre lowered.
    cap: u8,
}

/// Storage index of a block that is not stored.
const ABSENT: u32 = u32::MAX;
/// Levels whose last block a [`BoundCache`] remembers.
const CACHED_LEVELS: usize = 4;

/// The last block looked up at each of the finest levels, for queries near each other (one
/// walker's): a query in the same block skips the hash look-up.
#[derive(Clone, Copy, Debug)]
pub struct BoundCache {
    blocks: [(u64, u32); CACHED_LEVELS],
}

impl Default for BoundCache {
    fn default() -> Self {
        Self {
            blocks: [(u64::MAX, ABSENT); CACHED_LEVELS],
        }
    }
}

impl Level {
    fn new(cap: u8) -> Self {
        Self {
            index: FxHashMap::default(),
            blocks: Vec::new(),
            cap,
        }
    }

    /// The storage index of a block, or `ABSENT`.
    #[inline]
    fn find(&self, block: u64) -> u32 {
        self.index.get(&block).copied().unwrap_or(ABSENT)
    }

    /// The distance of a cell (the cap where no block is stored).
    #[inline]
    fn distance(&self, cell: Key) -> u8 {
        let (block, i) = split(cell);
        match self.find(block) {
            ABSENT => self.cap,
            b => self.blocks[b as usize][i],
        }
    }

    /// [`Level::distance`] through the cache slot of this level.
    #[inline]
    fn distance_cached(&self, cell: Key, slot: &mut (u64, u32)) -> u8 {
        let (block, i) = split(cell);
        if slot.0 != block {
            *slot = (block, self.find(block));
        }
        match slot.1 {
            ABSENT => self.cap,
            b => self.blocks[b as usize][i],
        }
    }

    fn block_mut(&mut self, block: Key) -> &mut [u8; BLOCK_LEN] {
        let next = self.blocks.len() as u32;
        let b = *self.index.entry(block_key(block)).or_insert(next);
        if b == next {
            self.blocks.push([self.cap; BLOCK_LEN]);
        }
        &mut self.blocks[b as usize]
    }

    /// Marks `cell` occupied; returns whether it was already.
    fn occupy(&mut self, cell: Key) -> bool {
        if self.distance(cell) == 0 {
            return true;
        }
        // A cell's Chebyshev distance to `cell`: the largest of the axes' distances.
        let along = |axis: usize, i: i64| {
            let d = (i - cell[axis]).abs();
            if d <= STENCIL_REACH {
                d as u8
            } else {
                u8::MAX
            }
        };
        self.lower_about(cell, along, u8::max);
        false
    }

    /// Lowers the finest level's cells about `cell`, which holds `p`, to their squared
    /// distance to `p` (module docs). Each axis's squared gap is rounded down to units on its
    /// own and the three are added with saturation at the cap: the sum is at most the
    /// rounded-down total (two units, 0.03 r0 at 8 r0, below it at worst).
    fn lower_exact(&mut self, cell: Key, p: Point) {
        let coordinates = p.to_array();
        let gap_units = |axis: usize, i: i64| gap_units(cell[axis], coordinates[axis], i);
        self.lower_about(cell, gap_units, u8::saturating_add);
    }

    /// Lowers each cell `(x, y, z)` within `STENCIL_REACH` cells of `cell` along every axis to
    /// `combine(along(0, x), combine(along(2, z), along(1, y)))`. Cells farther away cannot
    /// be lowered (no stored distance exceeds the cap), so only the `9^3` nearer ones are
    /// visited, and blocks holding none of them are not created; `along` gives `u8::MAX`
    /// beyond the reach, which `combine` must keep, so that a block row is lowered as one
    /// 8-byte lane.
    #[inline(always)]
    fn lower_about(
        &mut self,
        cell: Key,
        along: impl Fn(usize, i64) -> u8,
        combine: impl Fn(u8, u8) -> u8,
    ) {
        let reach = STENCIL_REACH;
        let low = cell.map(|c| (c - reach) >> BLOCK_SHIFT);
        let high = cell.map(|c| (c + reach) >> BLOCK_SHIFT);
        for bz in low[2]..=high[2] {
            for by in low[1]..=high[1] {
                for bx in low[0]..=high[0] {
                    let origin = [bx, by, bz].map(|b| b << BLOCK_SHIFT);
                    let range = |axis: usize| {
                        let lo = (cell[axis] - reach).max(origin[axis]);
                        let hi = (cell[axis] + reach).min(origin[axis] + BLOCK_CELLS - 1);
                        lo..=hi
                    };
                    let (ys, zs) = (range(1), range(2));
                    let across: [u8; BLOCK_CELLS as usize] =
                        std::array::from_fn(|i| along(0, origin[0] + i as i64));
                    let block = self.block_mut([bx, by, bz]);
                    for z in zs {
                        let zv = along(2, z);
                        for y in ys.clone() {
                            let yz = combine(zv, along(1, y));
                            let row = (((z - origin[2]) << (2 * BLOCK_SHIFT))
                                | ((y - origin[1]) << BLOCK_SHIFT))
                                as usize;
                            let lane = &mut block[row..row + BLOCK_CELLS as usize];
                            for (slot, x) in lane.iter_mut().zip(across) {
                                *slot = (*slot).min(combine(x, yz));
                            }
                        }
                    }
                }
            }
        }
    }
}

/// The squared gap, in `EXACT_UNIT_SQ` rounded down, along one axis between the finest cell
/// `i` and a centre at `x` in cell `own` (`EXACT_CAP` beyond the stencil's reach).
#[inline]
fn gap_units(own: i64, x: Real, i: i64) -> u8 {
    if (i - own).abs() > STENCIL_REACH {
        return EXACT_CAP;
    }
    let low = i as Real * FINEST_CELL;
    let gap = (low - x).max(x - (low + FINEST_CELL)).max(0.0);
    // Rounded down; `as` saturates at 255, the cap.
    (gap * gap * (1.0 / EXACT_UNIT_SQ)) as u8
}

/// Centres read as if they were inserted ([`DistanceBound::probe_with`]): the points, and the
/// bounding box of every centre added with them (the box of a reading counts them all).
#[derive(Clone, Copy, Debug)]
pub struct Pending<'a> {
    points: &'a [Point],
    lower: Point,
    upper: Point,
}

impl<'a> Pending<'a> {
    /// `points`, of which the centres in `bounding_box` (`lower > upper` for none) are added.
    pub fn new(points: &'a [Point], bounding_box: (Point, Point)) -> Self {
        Self {
            points,
            lower: bounding_box.0,
            upper: bounding_box.1,
        }
    }

    /// The bounding box of `points`.
    pub fn bounding_box(points: &[Point]) -> (Point, Point) {
        points.iter().fold(
            (
                Point::splat(Real::INFINITY),
                Point::splat(Real::NEG_INFINITY),
            ),
            |(lower, upper), p| (lower.min(*p), upper.max(*p)),
        )
    }

    /// The distance of `cell` at level `k` once the points are inserted into a bound whose
    /// finest level is `finest`, from its stored one `stored`: what `Level::lower_exact` or
    /// `Level::occupy` would leave in it. (A point without a cell at `finest` is inserted
    /// into no level.)
    #[inline]
    fn lowered(&self, stored: u8, cell: Key, k: usize, finest: usize) -> u8 {
        self.points.iter().fold(stored, |d, p| {
            let (Some(own), Some(_)) = (cell_of(*p, k), cell_of(*p, finest)) else {
                return d;
            };
            let lower = if k == 0 {
                let x = p.to_array();
                let unit = |axis: usize| gap_units(own[axis], x[axis], cell[axis]);
                unit(0).saturating_add(unit(2).saturating_add(unit(1)))
            } else {
                let far = (0..3).map(|a| (cell[a] - own[a]).abs()).max().unwrap_or(0);
                if far <= STENCIL_REACH {
                    far as u8
                } else {
                    u8::MAX
                }
            };
            d.min(lower)
        })
    }
}

/// A bound read at a point, with what later insertions could change it: inserting a point `c`
/// with `|c - p|_inf >= reach` leaves every cell distance the query read (a coarse cell's
/// distance `d` only drops for a point fewer than `d` cells away along every axis, and `d s`
/// apart along one axis puts the cells `d` apart; a finest cell's distance `r` only drops for
/// a point within `r` of the cell, so within `r + s` of `p`), and inserting a point inside the
/// bounding box leaves the box; if `outside` is false the point lies in the box, whose
/// distance (zero) no insertion changes. Both together leave `value` bit for bit (the
/// speculative Brownian walks of `growth::speculation`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Probe {
    /// The lower bound ([`DistanceBound::lower_bound`]).
    pub value: Real,
    /// Chebyshev radius about the query point within which an insertion may change `value`.
    pub reach: Real,
    /// Whether the point lay outside the bounding box (an insertion that grows the box may
    /// then change `value`).
    pub outside: bool,
}

/// A lower bound on the distance to the nearest of a growing set of points (module docs).
#[derive(Clone, Debug)]
pub struct DistanceBound {
    levels: Vec<Level>,
    /// The finest level kept: finer ones stay empty and are not read.
    finest: usize,
    /// Bounding box of the points.
    lower: Point,
    upper: Point,
    len: usize,
}

impl Default for DistanceBound {
    fn default() -> Self {
        Self::new()
    }
}

/// The cell edge of level `k`.
fn cell_size(k: usize) -> Real {
    FINEST_CELL * (1u64 << k) as Real
}

/// The cell of `p` at level `k`, or `None` beyond [`CELL_RANGE`] cells (such a point is never
/// stored; queries there get the bounding-box bound). Cell edges are powers of two, so the
/// product with the inverse is the exact quotient.
#[inline]
fn cell_of(p: Point, k: usize) -> Option<Key> {
    let v = p * (1.0 / cell_size(k));
    (v.is_finite() && v.abs().max_element() < CELL_RANGE)
        .then(|| [floor_to_i64(v.x), floor_to_i64(v.y), floor_to_i64(v.z)])
}

/// The key of a cell's block and the cell's index in it.
#[inline]
fn split(cell: Key) -> (u64, usize) {
    let m = BLOCK_CELLS - 1;
    let block = block_key(cell.map(|c| c >> BLOCK_SHIFT));
    let i = ((cell[0] & m) | ((cell[1] & m) << BLOCK_SHIFT) | ((cell[2] & m) << (2 * BLOCK_SHIFT)))
        as usize;
    (block, i)
}

impl DistanceBound {
    /// An empty set.
    pub fn new() -> Self {
        Self {
            levels: (0..LEVELS)
                .map(|k| Level::new(if k == 0 { EXACT_CAP } else { CAP }))
                .collect(),
            finest: 0,
            lower: Point::splat(Real::INFINITY),
            upper: Point::splat(Real::NEG_INFINITY),
            len: 0,
        }
    }

    /// The bound for `points`.
    pub fn from_points(points: &[Point]) -> Self {
        let mut bound = Self::new();
        points.iter().for_each(|p| bound.insert(*p));
        bound
    }

    /// The bound for `points` without the levels finer than `finest` (cells of `FINEST_CELL
    /// 2^finest` r0 and up): looser within a few of its finest cells, but the dilation of
    /// each point by `CAP` cells at the finest level, most of the memory of a fluffy
    /// aggregate's bound, shrinks with it.
    pub fn from_points_from_level(points: &[Point], finest: usize) -> Self {
        let mut bound = Self::new();
        bound.finest = finest.min(LEVELS - 1);
        points.iter().for_each(|p| bound.insert(*p));
        bound
    }

    /// Points inserted.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether no point is stored.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Adds a point (a monomer centre). Points too far out for the cells (`CELL_RANGE` cells
    /// of the finest level kept, 1.7e7 r0 at level 0) are kept in the bounding box only,
    /// which still bounds the distance to them.
    pub fn insert(&mut self, p: Point) {
        self.extend_box(std::slice::from_ref(&p));
        let (fine, coarse) = self.levels.split_at_mut(1);
        Self::insert_finest(fine, self.finest, p);
        Self::insert_coarse(coarse, self.finest, p);
    }

    /// Inserts `points` in order, as [`DistanceBound::insert`] each, with the finest level on
    /// one rayon task and the coarser ones on another, which then runs `beside` (the levels
    /// are independent, so this is the same bound bit for bit).
    pub fn extend_beside(&mut self, points: &[Point], beside: impl FnOnce() + Send) {
        self.extend_box(points);
        let finest = self.finest;
        let (fine, coarse) = self.levels.split_at_mut(1);
        rayon::join(
            || {
                points
                    .iter()
                    .for_each(|p| Self::insert_finest(fine, finest, *p))
            },
            || {
                beside();
                points
                    .iter()
                    .for_each(|p| Self::insert_coarse(coarse, finest, *p));
            },
        );
    }

    fn extend_box(&mut self, points: &[Point]) {
        for p in points {
            self.len += 1;
            self.lower = self.lower.min(*p);
            self.upper = self.upper.max(*p);
        }
    }

    /// Inserts `p` into level 0 (`fine`, one level) if kept (`finest == 0`) and `p` has a cell.
    fn insert_finest(fine: &mut [Level], finest: usize, p: Point) {
        if let (0, Some(cell)) = (finest, cell_of(p, 0)) {
            fine[0].lower_exact(cell, p);
        }
    }

    /// Inserts `p` into the levels from 1 (`coarse`) that are kept (from `finest`): up to the
    /// first where its cell was already occupied, whose coarser cells are then too. A point
    /// without a cell at `finest` is inserted into none.
    fn insert_coarse(coarse: &mut [Level], finest: usize, p: Point) {
        if cell_of(p, finest).is_none() {
            return;
        }
        for (k, level) in (1..).zip(coarse.iter_mut()).skip(finest.saturating_sub(1)) {
            let Some(cell) = cell_of(p, k) else { return };
            if level.occupy(cell) {
                return;
            }
        }
    }

    /// A lower bound on the distance from `p` to every stored point (`Real::INFINITY` when
    /// none is stored): the larger of the distance to the points' bounding box and the
    /// pyramid's bound (module docs).
    pub fn lower_bound(&self, p: Point) -> Real {
        self.lower_bound_cached(p, &mut BoundCache::default())
    }

    /// [`DistanceBound::lower_bound`], remembering the blocks it reads in `cache` (which must
    /// not outlive an insertion: blocks are created by inserting).
    pub fn lower_bound_cached(&self, p: Point, cache: &mut BoundCache) -> Real {
        self.probe(p, cache).value
    }

    /// [`DistanceBound::lower_bound_cached`] with what later insertions could change it
    /// ([`Probe`]).
    #[inline]
    pub fn probe(&self, p: Point, cache: &mut BoundCache) -> Probe {
        self.probe_over(p, cache, None)
    }

    /// [`DistanceBound::probe`] as it would read with the centres of `pending` inserted, bit
    /// for bit, without inserting them (the speculative Brownian walks check their readings
    /// so before the monomers of the walks before them are inserted). Each pending centre
    /// lowers a cell to what its insertion would: insertion stops climbing at an occupied
    /// cell only where the coarser cells already hold what it would write.
    pub fn probe_with(&self, p: Point, cache: &mut BoundCache, pending: &Pending) -> Probe {
        self.probe_over(p, cache, Some(pending))
    }

    #[inline(always)]
    fn probe_over(&self, p: Point, cache: &mut BoundCache, pending: Option<&Pending>) -> Probe {
        let (lower, upper) = match pending {
            Some(more) => (self.lower.min(more.lower), self.upper.max(more.upper)),
            None => (self.lower, self.upper),
        };
        if lower.cmpgt(upper).any() {
            return Probe {
                value: Real::INFINITY,
                reach: Real::INFINITY,
                outside: true,
            };
        }
        // Rounding: bounds are shrunk by a relative 1e-12 so they never pass the true distance.
        const SHRINK: Real = 1.0 - 1e-12;
        let outside = (lower - p).max(p - upper).max(Point::ZERO);
        let from_box = outside.length() * SHRINK;
        let mut best = from_box;
        let mut reach: Real = 0.0;
        let outside = best > 0.0;
        if !best.is_finite() {
            return Probe {
                value: 0.0,
                reach: Real::INFINITY,
                outside: true,
            };
        }
        // From the finest level that can beat the box up to the first level whose distance
        // is not capped (coarser levels rarely bound more, and any level is a valid bound).
        for k in self.finest..LEVELS {
            let s = cell_size(k);
            // At least the largest bound the level can give (a point is at most `s / 2` from a
            // face).
            let most = if k == 0 {
                (Real::from(EXACT_CAP) * EXACT_UNIT_SQ).sqrt() + s
            } else {
                Real::from(CAP) * s
            };
            if most <= best {
                continue;
            }
            let Some(cell) = cell_of(p, k) else { break };
            let level = &self.levels[k];
            let mut d = match cache.blocks.get_mut(k) {
                Some(slot) => level.distance_cached(cell, slot),
                None => level.distance(cell),
            };
            if let Some(more) = pending {
                d = more.lowered(d, cell, k, self.finest);
            }
            // The point's distance to the nearest face of its cell. Computed whatever `d`
            // is: it then overlaps the load of the cell instead of waiting for it.
            let mut gap = s;
            for (axis, x) in p.to_array().into_iter().enumerate() {
                let low = cell[axis] as Real * s;
                gap = gap.min(x - low).min(low + s - x);
            }
            let gap = gap.max(0.0);
            if k == 0 {
                // A centre whose rounded square is below `d` units lies within `distance` of
                // the cell, so within `distance + s` of the point along every axis.
                let distance = (Real::from(d) * EXACT_UNIT_SQ).sqrt();
                reach = reach.max(distance + s);
                if d > 0 {
                    best = best.max((distance + gap) * SHRINK);
                }
            } else {
                // A point inserted `d` cells or more away (Chebyshev) leaves this cell's `d`.
                reach = reach.max(Real::from(d) * s);
                if d > 0 {
                    best = best.max((Real::from(d - 1) * s + gap) * SHRINK);
                }
            }
            if d < level.cap {
                break;
            }
        }
        // Points beyond the cells' range are at least this far (`CELL_RANGE`);
        // it binds only within the coarsest level's reach of the range's faces.
        let range = CELL_RANGE * cell_size(self.finest) - p.abs().max_element();
        Probe {
            value: best.min((range * SHRINK).max(from_box)),
            reach,
            outside,
        }
    }

    /// The bounding box of the points (`lower > upper` when empty).
    pub fn bounding_box(&self) -> (Point, Point) {
        (self.lower, self.upper)
    }

    /// Bytes of memory held (capacity).
    pub fn memory_bytes(&self) -> usize {
        self.levels
            .iter()
            .map(|l| {
                l.blocks.capacity() * BLOCK_LEN
                    + l.index.capacity() * (std::mem::size_of::<(u64, u32)>() + 1)
            })
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn empty_and_single_point() {
        let mut b = DistanceBound::new();
        assert_eq!(b.lower_bound(Point::ZERO), Real::INFINITY);
        b.insert(Point::new(0.5, 0.5, 0.5));
        assert_eq!(b.lower_bound(Point::new(0.5, 0.5, 0.5)), 0.0);
        let far = Point::new(1000.0, 0.0, 0.0);
        let d = b.lower_bound(far);
        assert!(d <= (far - Point::splat(0.5)).length());
        assert!(d > 900.0, "{d}");
        // Inside the bounding box of two points, the pyramid answers.
        b.insert(Point::new(200.5, 0.5, 0.5));
        let mid = Point::new(100.5, 0.5, 0.5);
        let d = b.lower_bound(mid);
        assert!(d <= 100.0 && d > 40.0, "{d}");
    }

    /// Blocks near the edge of the cells' range, on either side of the origin along each
    /// axis, keep keys of their own: the bound stays below the true distance and tight.
    #[test]
    fn blocks_at_the_edge_of_the_range_are_distinct() {
        let edge = CELL_RANGE * FINEST_CELL - 20.0;
        let corners: Vec<Point> = (0..8)
            .map(|c| {
                let sign = |bit: usize| if c >> bit & 1 == 1 { edge } else { -edge };
                Point::new(sign(0), sign(1), sign(2))
            })
            .collect();
        let bound = DistanceBound::from_points(&corners);
        for corner in &corners {
            for offset in [0.0, 3.0, 6.0] {
                let q = *corner - corner.signum() * offset;
                let nearest = corners
                    .iter()
                    .map(|c| (*c - q).length())
                    .fold(Real::INFINITY, Real::min);
                let d = bound.lower_bound(q);
                // Within the finest level's cap, within a cell's diagonal of the distance.
                let slack = if nearest < 7.0 {
                    2.0 * 3f64.sqrt()
                } else {
                    nearest
                };
                assert!(d <= nearest && d >= nearest - slack, "{q}: {d} {nearest}");
                assert!(d > 0.0 || offset == 0.0, "{q}: {d}");
            }
        }
        // A point beyond the range is kept in the box only, and the pyramid, which does not
        // hold it, is not read past it.
        let far = Point::new(0.0, 0.0, edge + 40.0);
        let beyond = DistanceBound::from_points(&[Point::ZERO, far]);
        assert_eq!(beyond.len(), 2);
        let d = beyond.lower_bound(Point::new(0.0, 0.0, edge + 80.0));
        assert!(d > 39.0 && d <= 40.0, "{d}");
        for z in [edge - 100.0, edge - 1e5, edge - 4e6] {
            let q = Point::new(0.0, 0.0, z);
            let d = beyond.lower_bound(q);
            assert!(d <= (far - q).length() && d <= q.length(), "{z}: {d}");
        }
        assert!(beyond.lower_bound(Point::new(0.0, 0.0, 1e4)) > 5e3);
    }

    /// A small DLA-like cluster: each point 2 r0 from a random earlier one.
    fn chain(n: usize, seed: u64) -> Vec<Point> {
        use rand::RngExt;
        let mut rng = crate::rng::event_stream(seed, crate::rng::StreamKind::Analysis, 0);
        let mut points = vec![Point::ZERO];
        while points.len() < n {
            let from = points[rng.random_range(0..points.len())];
            let u = crate::math::random_unit_vector_by_rejection(&mut rng);
            points.push(from + u * 2.0);
        }
        points
    }

    /// Reading with pending centres gives, bit for bit, what the bound with them inserted
    /// reads, and so does reading with only the pending centres within the reach of the
    /// reading without them; inserting in parallel builds the same levels as inserting one
    /// by one. Checked at both finest levels the walks use, with points far outside the
    /// cells' range among the pending ones.
    #[test]
    fn pending_centres_read_as_inserted() {
        use rand::RngExt;
        let mut rng = crate::rng::event_stream(5, crate::rng::StreamKind::Analysis, 1);
        let (mut checked, mut lowered) = (0, 0);
        for (round, finest) in (0..24).map(|r| (r, r % 2)) {
            let points = chain(60 + 20 * round, round as u64);
            let (stored, added) = points.split_at(points.len() - 1 - round % 7);
            let mut added = added.to_vec();
            if round % 5 == 0 {
                added.push(Point::new(3e16, 0.0, 0.0));
            }
            let mut bound = DistanceBound::from_points_from_level(stored, finest);
            let mut inserted = bound.clone();
            added.iter().for_each(|p| inserted.insert(*p));
            let pending = Pending::new(&added, Pending::bounding_box(&added));
            for _ in 0..400 {
                let p = Point::new(rng.random(), rng.random(), rng.random()) * 120.0
                    - Point::splat(60.0);
                let before = bound.probe(p, &mut BoundCache::default());
                let after = inserted.probe(p, &mut BoundCache::default());
                let with = bound.probe_with(p, &mut BoundCache::default(), &pending);
                assert_eq!(with, after, "{p}");
                let near: Vec<Point> = added
                    .iter()
                    .copied()
                    .filter(|c| (*c - p).abs().max_element() < before.reach)
                    .collect();
                let filtered = Pending::new(&near, Pending::bounding_box(&added));
                let value = bound
                    .probe_with(p, &mut BoundCache::default(), &filtered)
                    .value;
                assert_eq!(value.to_bits(), after.value.to_bits(), "{p}");
                checked += 1;
                lowered += usize::from(after.value < before.value);
            }
            bound.extend_beside(&added, || ());
            assert_eq!(bound.len, inserted.len);
            assert_eq!((bound.lower, bound.upper), (inserted.lower, inserted.upper));
            for (a, b) in bound.levels.iter().zip(&inserted.levels) {
                assert_eq!(a.index, b.index);
                assert!(a.blocks == b.blocks);
            }
        }
        assert!(lowered > checked / 20, "{lowered} of {checked}");
    }
}
