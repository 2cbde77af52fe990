//! `SpatialGrid`: a sparse hash grid over monomer centres, the index behind every contact
//! search. Cells are `CELL_SIZE = 2.125 r0` on a side (a little more than the contact distance,
//! so any monomer touching a point lies in the point's cell or one of its 26 neighbours, with a
//! margin that absorbs rounding at cell faces) and are grouped into blocks of `8^3` cells. Only blocks within one cell of a monomer are stored (a hash map from
//! block to block storage), so a fractal aggregate whose bounding box is mostly empty costs
//! memory in proportion to its monomers.
//!
//! A block keeps its monomers sorted by cell in one array (insertion shifts the block's tail,
//! a few kilobytes), so a cell, and a row of three cells along x, is one contiguous run: a
//! query reads memory in runs instead of chasing pointers. Sparse blocks (fluffy aggregates)
//! find a cell's run through a bitmask of occupied cells; blocks of at least `DENSE_FROM`
//! monomers keep, for each z-plane of 64 cells, one cache line with the plane's occupied
//! bits, a 4-bit count per cell and the start of each row of 8 cells, so that a row's run is
//! found from that line alone. Each block also keeps one *near* bit
//! per cell, set when a monomer lies in the cell's 3x3x3 neighbourhood: ray casts skip absent
//! blocks and cells whose bit is clear, which makes empty space cheap to cross. An occupied bit
//! per cell settles an empty row of a query before its run is looked up. (A block with a cell
//! of more than 15 monomers, which only heavily overlapping input makes, stays sparse.)
//!
//! Compact grids look blocks up in a dense array over the blocks' box (module `dense_index`) as
//! well as the hash map, one load instead of a probe of a table that outgrows the caches.
//!
//! A grid that expects [`HUGE_PAGES_FROM`] points or more takes its blocks' storage and dense
//! index from mimalloc whatever the process's allocator, and has its reserved exact centres
//! advised too (module `huge_pages`): on transparent huge pages a cast's random reads of a
//! large grid do not walk the page tables.

use crate::math::{floor_to_i64, Point, Real};
use block::{Block, DenseBlock, DenseMasks, DensePlane, Entry};
use dense_index::DenseBlockIndex;
use rustc_hash::FxHashMap;

mod block;
mod dense_index;
mod huge_pages;
use huge_pages::{advise_huge_pages, GridAllocator, GridVec};
mod insertion;
pub(crate) use insertion::InsertSite;
mod lookahead;

/// Edge length of a grid cell, in units of `r0`.
pub const CELL_SIZE: Real = 2.125;
/// log2 of the number of cells along a block edge.
const BLOCK_SHIFT: u32 = 3;
/// Number of cells along a block edge.
const BLOCK_CELLS: i64 = 1 << BLOCK_SHIFT;
/// Edge length of a block, in units of `r0`.
pub const BLOCK_SIZE: Real = CELL_SIZE * BLOCK_CELLS as Real;
/// Cells per block.
const CELLS_PER_BLOCK: usize = 1 << (3 * BLOCK_SHIFT);
/// Words of the near bitmask of a block.
const NEAR_WORDS: usize = CELLS_PER_BLOCK / 64;
// `mark_near` relies on one near word being one z-plane of a block.
const _: () = assert!(NEAR_WORDS == BLOCK_CELLS as usize);
/// Block cache value of a block that is not stored.
pub(crate) const ABSENT: u32 = u32::MAX;

/// Integer coordinates of a cell or block.
pub(crate) type CellCoord = [i64; 3];

/// Bound on the distance between a monomer's exact centre and its coarse one (block corner plus
/// quantized offset) near the origin: the quantization's error (2.25e-4 r0) with room for
/// the rounding of the corner and the offset's decoding. Far from the origin the
/// double-precision rounding of the corner adds to it; see [`SpatialGrid::coarse_error`].
const COARSE_ERROR: Real = 2.5e-4;
const _: () = assert!(block::QUANTIZATION_ERROR < COARSE_ERROR);

/// The grid cannot take another point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("too many monomers in one place for the spatial grid (over 65535 within 17 r0, or over 2^32 - 1 in all): the positions overlap heavily")]
pub struct GridFull;

/// Prefetches every cache line of `items` (a hint; x86-64 only).
#[inline]
fn prefetch_lines<T>(items: &[T]) {
    #[cfg(target_arch = "x86_64")]
    {
        let bytes = std::mem::size_of_val(items);
        let start = items.as_ptr().cast::<i8>();
        for offset in (0..bytes).step_by(64) {
            // SAFETY: `offset` lies inside `items`; a prefetch reads nothing and cannot fault.
            unsafe {
                std::arch::x86_64::_mm_prefetch::<{ std::arch::x86_64::_MM_HINT_T0 }>(
                    start.add(offset),
                )
            };
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = items;
}

/// Points a grid must expect ([`SpatialGrid::reserve`]) to keep its block storage on huge
/// pages: about 170 MB of BPCA grid, some forty times the last-level cache that one process
/// sees here.
pub const HUGE_PAGES_FROM: usize = 1 << 22;

/// Monomers from which a sparse block becomes a [`DenseBlock`], by default (unless a cell of
/// it is crowded, see `MAX_DENSE_CELL`).
const DENSE_FROM: usize = 64;
/// Flag of a map value that indexes `dense` rather than `blocks`.
const DENSE_FLAG: u32 = 1 << 31;

/// A sparse hash grid of unit-sphere centres with O(1) insertion.
#[derive(Clone, Debug)]
pub struct SpatialGrid {
    /// Block coordinates to the block's storage: an index of `blocks`, or of `dense` with
    /// `DENSE_FLAG` set.
    index_of_block: FxHashMap<u64, u32>,
    /// The same map as a dense array over the blocks' box, for the lookups of compact grids
    /// (`None` for the others, or once the box grew too sparse).
    dense_index: Option<DenseBlockIndex>,
    /// Whether the grid keeps `dense_index` (from its first block on).
    index_densely: bool,
    blocks: GridVec<Block>,
    dense: GridVec<DenseBlock>,
    /// The near masks of `dense`, index for index.
    dense_masks: GridVec<DenseMasks>,
    /// The cell tables of `dense`, plane by plane, index for index.
    dense_planes: GridVec<[DensePlane; NEAR_WORDS]>,
    /// Where new block storage comes from ([`SpatialGrid::reserve`]).
    allocator: GridAllocator,
    /// Monomers from which a block switches to the dense layout.
    dense_from: usize,
    lower: Point,
    upper: Point,
    /// Largest squared distance of a stored centre from the coordinate origin.
    max_norm_squared: Real,
    /// Exact centres in insertion order.
    positions: Vec<Point>,
}

impl Default for SpatialGrid {
    fn default() -> Self {
        Self::new()
    }
}

/// Packs block coordinates into a map key. Coordinates wrap modulo 2^21 blocks (3.4e7 r0):
/// blocks that far apart share storage, which costs speed, never correctness, because every
/// candidate is tested against its exact position.
fn block_key(block: CellCoord) -> u64 {
    const MASK: u64 = (1 << 21) - 1;
    (block[0] as u64 & MASK) | ((block[1] as u64 & MASK) << 21) | ((block[2] as u64 & MASK) << 42)
}

/// The cell containing a point.
pub(crate) fn cell_of(p: Point) -> CellCoord {
    [
        floor_to_i64(p.x / CELL_SIZE),
        floor_to_i64(p.y / CELL_SIZE),
        floor_to_i64(p.z / CELL_SIZE),
    ]
}

/// The lower corner of a block.
#[inline]
fn block_corner(block: CellCoord) -> Point {
    Point::new(block[0] as Real, block[1] as Real, block[2] as Real) * BLOCK_SIZE
}

pub(crate) fn block_of_cell(cell: CellCoord) -> CellCoord {
    [
        cell[0] >> BLOCK_SHIFT,
        cell[1] >> BLOCK_SHIFT,
        cell[2] >> BLOCK_SHIFT,
    ]
}

pub(crate) fn local_index(cell: CellCoord) -> usize {
    let m = BLOCK_CELLS - 1;
    ((cell[0] & m) | ((cell[1] & m) << BLOCK_SHIFT) | ((cell[2] & m) << (2 * BLOCK_SHIFT))) as usize
}

/// Remembers recent block lookups of one query, one slot per parity class of block
/// coordinates, so the (up to 8) blocks around a cell never evict each other.
pub(crate) struct BlockCache {
    keys: [u64; 8],
    blocks: [u32; 8],
}

impl BlockCache {
    pub(crate) fn new() -> Self {
        Self {
            keys: [u64::MAX; 8],
            blocks: [ABSENT; 8],
        }
    }

    /// Records that `block` has storage `storage` (from [`SpatialGrid::block_storage`]), so
    /// that the queries inside it do not look it up again.
    #[inline]
    pub(crate) fn remember(&mut self, block: CellCoord, storage: u32) {
        let slot = parity_slot(block);
        self.keys[slot] = block_key(block);
        self.blocks[slot] = storage;
    }
}

/// The slot of a [`BlockCache`] that holds `block`: one per parity class of its coordinates.
#[inline]
fn parity_slot(block: CellCoord) -> usize {
    ((block[0] & 1) | ((block[1] & 1) << 1) | ((block[2] & 1) << 2)) as usize
}

impl SpatialGrid {
    /// An empty grid.
    pub fn new() -> Self {
        Self {
            index_of_block: FxHashMap::default(),
            dense_index: None,
            index_densely: false,
            blocks: GridVec::new_in(GridAllocator::Process),
            dense: GridVec::new_in(GridAllocator::Process),
            dense_masks: GridVec::new_in(GridAllocator::Process),
            dense_planes: GridVec::new_in(GridAllocator::Process),
            allocator: GridAllocator::Process,
            dense_from: DENSE_FROM,
            lower: Point::splat(Real::INFINITY),
            upper: Point::splat(Real::NEG_INFINITY),
            max_norm_squared: Real::NEG_INFINITY,
            positions: Vec::new(),
        }
    }

    /// An empty grid for a compact aggregate (BPCA-like filling factors): every block that
    /// holds a monomer uses the dense layout at once (but for crowded cells of heavily
    /// overlapping input), the fastest to query; fluffy aggregates
    /// are better served by [`SpatialGrid::new`], whose sparse blocks cost less memory.
    pub fn new_compact() -> Self {
        Self {
            dense_from: 1,
            index_densely: true,
            ..Self::new()
        }
    }

    /// A grid holding `points`, indexed in their order.
    ///
    /// # Panics
    /// If the points overlap so heavily that the grid is full; see [`SpatialGrid::try_from_points`].
    pub fn from_points(points: &[Point]) -> Self {
        Self::try_from_points(points).expect("SpatialGrid capacity exceeded")
    }

    /// A grid holding `points`, or an error if they overlap too heavily to index.
    pub fn try_from_points(points: &[Point]) -> Result<Self, GridFull> {
        let mut grid = Self::new();
        for p in points {
            grid.try_insert(*p)?;
        }
        Ok(grid)
    }

    /// Makes room for `additional` more points in the array of exact centres, if the system
    /// grants it (a hint: the array grows as needed either way). A run that knows its final
    /// size calls it once, so the array is never moved: an allocator that moves a large block
    /// by copying it (mimalloc, unlike glibc's `mremap`) would otherwise hold the old and the
    /// new array at once, which set the peak memory of BPCA 10^7 there (58 bytes a monomer,
    /// 48 with the room made).
    ///
    /// A grid told to expect [`HUGE_PAGES_FROM`] points or more puts its block storage on
    /// transparent huge pages from then on, and asks for them for the reserved centres (module
    /// `huge_pages`): BPCA of 10^8 grew 18-25% faster so. Smaller grids stay on the process's
    /// allocator, where huge pages cost memory (24 MiB more at 10^6) and gain nothing measurable.
    pub fn reserve(&mut self, additional: usize) {
        if self.len().saturating_add(additional) >= HUGE_PAGES_FROM {
            self.use_huge_pages();
        }
        // A refusal leaves the array as it was, to grow as it would have.
        if self.positions.try_reserve_exact(additional).is_ok()
            && self.allocator == GridAllocator::HugePages
        {
            advise_huge_pages(self.positions.spare_capacity_mut());
        }
    }

    /// New block storage from mimalloc's huge pages. The arrays that are still empty are made
    /// anew there; what is stored already stays where it is.
    fn use_huge_pages(&mut self) {
        self.allocator = GridAllocator::HugePages;
        let allocator = self.allocator;
        if self.blocks.is_empty() {
            self.blocks = GridVec::new_in(allocator);
        }
        if self.dense.is_empty() {
            self.dense = GridVec::new_in(allocator);
            self.dense_masks = GridVec::new_in(allocator);
            self.dense_planes = GridVec::new_in(allocator);
        }
    }

    /// Number of points stored.
    pub fn len(&self) -> usize {
        self.positions.len()
    }

    /// Whether no point is stored.
    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// All positions in insertion order.
    pub fn positions(&self) -> &[Point] {
        &self.positions
    }

    /// All positions in insertion order, as a copy.
    pub fn positions_in_order(&self) -> Vec<Point> {
        self.positions.clone()
    }

    /// The positions in insertion order, giving the rest of the grid back.
    pub fn into_positions(self) -> Vec<Point> {
        self.positions
    }

    /// Calls `visit(position)` for every stored point, in insertion order.
    pub fn for_each_position(&self, visit: impl FnMut(Point)) {
        self.positions.iter().copied().for_each(visit);
    }

    /// Bound on the distance between any stored point's coarse and exact centres: the
    /// quantization of the offset, and the double-precision rounding of subtracting and adding
    /// back the block corner (half an ulp of the coordinate each, bounded with room by
    /// `2^-48 |p|`).
    #[inline]
    pub(crate) fn coarse_error(&self) -> Real {
        COARSE_ERROR + self.max_norm_squared.max(0.0).sqrt() * Real::powi(2.0, -48)
    }

    /// The indices of all stored points, block by block (each block's in cell order): nearby
    /// points come close together, so per-point queries made in this order find their
    /// neighbours' memory already in cache.
    pub fn indices_in_spatial_order(&self) -> Vec<u32> {
        let mut order = Vec::with_capacity(self.positions.len());
        for entries in self
            .dense
            .iter()
            .map(|b| &b.entries)
            .chain(self.blocks.iter().map(|b| &b.entries))
        {
            order.extend(entries.iter().map(Entry::index));
        }
        order
    }

    /// The exact centre of stored point `index`.
    #[inline]
    pub(crate) fn position(&self, index: u32) -> Point {
        self.positions[index as usize]
    }

    /// Axis-aligned bounds `(lower, upper)` of the stored centres; `None` when empty.
    pub fn bounds(&self) -> Option<(Point, Point)> {
        (!self.is_empty()).then_some((self.lower, self.upper))
    }

    /// Radius of the sphere about the coordinate origin that holds every stored centre; `None`
    /// when empty. Growth keeps aggregates near the origin, where this sphere is much tighter
    /// than the bounding box: ray casts clip to both.
    pub fn radius_about_origin(&self) -> Option<Real> {
        (!self.is_empty()).then(|| self.max_norm_squared.sqrt())
    }

    /// Bytes of memory the grid holds (capacity, not just length).
    pub fn memory_bytes(&self) -> usize {
        let entries: usize = self
            .blocks
            .iter()
            .map(|b| b.entries.capacity())
            .sum::<usize>()
            + self
                .dense
                .iter()
                .map(|b| b.entries.capacity())
                .sum::<usize>();
        let offsets: usize = self.blocks.iter().map(|b| b.offsets.capacity()).sum();
        entries * std::mem::size_of::<Entry>()
            + self.positions.capacity() * std::mem::size_of::<Point>()
            + offsets * std::mem::size_of::<u16>()
            + self.blocks.capacity() * std::mem::size_of::<Block>()
            + self.dense.capacity() * std::mem::size_of::<DenseBlock>()
            + self.dense_masks.capacity() * std::mem::size_of::<DenseMasks>()
            + self.dense_planes.capacity() * std::mem::size_of::<[DensePlane; NEAR_WORDS]>()
            + self.index_of_block.capacity() * (std::mem::size_of::<(u64, u32)>() + 1)
            + self
                .dense_index
                .as_ref()
                .map_or(0, DenseBlockIndex::memory_bytes)
    }

    /// The storage of `block`: [`ABSENT`] when it is not stored, i.e. lies farther than one
    /// cell from every monomer. Pass it to [`BlockCache::remember`] before querying inside.
    #[inline]
    pub(crate) fn block_storage(&self, block: CellCoord) -> u32 {
        match &self.dense_index {
            Some(index) => index.get(block),
            None => self
                .index_of_block
                .get(&block_key(block))
                .copied()
                .unwrap_or(ABSENT),
        }
    }

    /// The near mask of block storage `b` (not [`ABSENT`]).
    #[inline]
    fn near(&self, b: u32) -> &[u64; NEAR_WORDS] {
        if b & DENSE_FLAG != 0 {
            &self.dense_masks[(b & !DENSE_FLAG) as usize].near
        } else {
            &self.blocks[b as usize].near
        }
    }

    /// Word `word` (z-plane) of the occupied mask of block storage `b` (not [`ABSENT`]).
    #[inline]
    fn occupied(&self, b: u32, word: usize) -> u64 {
        if b & DENSE_FLAG != 0 {
            self.dense_planes[(b & !DENSE_FLAG) as usize][word].occupied
        } else {
            self.blocks[b as usize].occupied[word]
        }
    }

    /// The storage index of the block holding `cell`, or `ABSENT`.
    #[inline]
    fn block_index(&self, cell: CellCoord, cache: &mut BlockCache) -> u32 {
        let block = block_of_cell(cell);
        let key = block_key(block);
        let slot = parity_slot(block);
        if cache.keys[slot] != key {
            cache.keys[slot] = key;
            cache.blocks[slot] = self.block_storage(block);
        }
        cache.blocks[slot]
    }

    /// Whether a monomer lies in the 3x3x3 neighbourhood of `cell`.
    #[inline]
    pub(crate) fn cell_is_near(&self, cell: CellCoord, cache: &mut BlockCache) -> bool {
        let block = self.block_index(cell, cache);
        let bit = local_index(cell);
        block != ABSENT && self.near(block)[bit / 64] & (1 << (bit % 64)) != 0
    }

    /// A copy of the near mask of block storage `b` (not [`ABSENT`]), for a ray that walks
    /// the cells of that block.
    #[inline]
    pub(crate) fn near_mask(&self, b: u32) -> [u64; NEAR_WORDS] {
        *self.near(b)
    }

    /// [`SpatialGrid::for_each_coarse_in_row`] for a row that lies inside block `block`, of
    /// storage `b` (not [`ABSENT`]): local cells `middle - 1 ..= middle + 1` of one x-row
    /// (`1 <= middle % 8 <= 6`). A ray walking that block already knows its storage.
    #[inline]
    pub(crate) fn for_each_coarse_in_block_row(
        &self,
        b: u32,
        block: CellCoord,
        middle: usize,
        visit: impl FnMut(u32, Point),
    ) {
        debug_assert!((1..=6).contains(&(middle % 8)));
        if self.occupied(b, middle / 64) & (0b111 << (middle % 64 - 1)) == 0 {
            return;
        }
        self.visit_run(b, block, middle - 1, middle + 2, visit);
    }

    /// [`SpatialGrid::for_each_coarse_in_cell`] for local cell `c` of block `block`, of
    /// storage `b` (not [`ABSENT`]).
    #[inline]
    pub(crate) fn for_each_coarse_in_block_cell(
        &self,
        b: u32,
        block: CellCoord,
        c: usize,
        visit: impl FnMut(u32, Point),
    ) {
        if self.occupied(b, c / 64) & (1 << (c % 64)) == 0 {
            return;
        }
        self.visit_run(b, block, c, c + 1, visit);
    }

    /// Calls `visit(index, coarse)` for every point stored in `cell`, with its coarse centre
    /// (within [`SpatialGrid::coarse_error`] of the exact one, [`SpatialGrid::position`]).
    #[inline]
    pub(crate) fn for_each_coarse_in_cell(
        &self,
        cell: CellCoord,
        cache: &mut BlockCache,
        visit: impl FnMut(u32, Point),
    ) {
        let block = self.block_index(cell, cache);
        let c = local_index(cell);
        if block == ABSENT || self.occupied(block, c / 64) & (1 << (c % 64)) == 0 {
            return;
        }
        self.visit_run(block, block_of_cell(cell), c, c + 1, visit);
    }

    /// Calls `visit(index, coarse)` for every point stored in the three cells `cell - x`,
    /// `cell`, `cell + x`: one contiguous run when they share a block.
    #[inline]
    pub(crate) fn for_each_coarse_in_row(
        &self,
        cell: CellCoord,
        cache: &mut BlockCache,
        mut visit: impl FnMut(u32, Point),
    ) {
        let x = cell[0] & (BLOCK_CELLS - 1);
        if x == 0 || x == BLOCK_CELLS - 1 {
            for dx in [-1, 0, 1] {
                self.for_each_coarse_in_cell([cell[0] + dx, cell[1], cell[2]], cache, &mut visit);
            }
            return;
        }
        let block = self.block_index(cell, cache);
        let c = local_index(cell);
        // The three cells share one word of the occupied mask (x varies fastest in it).
        if block == ABSENT || self.occupied(block, c / 64) & (0b111 << (c % 64 - 1)) == 0 {
            return;
        }
        self.visit_run(block, block_of_cell(cell), c - 1, c + 2, visit);
    }

    /// Visits the monomers of cells `first_cell .. end_cell` of block storage `b`, which holds
    /// block `block`, with their coarse centres. A run of a block that shares storage with a
    /// far one (coordinates wrap) may hold that block's monomers, given wrong coarse centres:
    /// they lie far from any query of this block, and every caller tests the exact centre of
    /// what it keeps.
    #[inline]
    fn visit_run(
        &self,
        b: u32,
        block: CellCoord,
        first_cell: usize,
        end_cell: usize,
        mut visit: impl FnMut(u32, Point),
    ) {
        let run = match b {
            ABSENT => return,
            b if b & DENSE_FLAG != 0 => {
                // Every caller's cells lie in one row.
                debug_assert_eq!(first_cell / 8, (end_cell - 1) / 8);
                let d = (b & !DENSE_FLAG) as usize;
                let plane = &self.dense_planes[d][first_cell / 64];
                let row = (first_cell % 64) / 8;
                let (x0, x1) = (first_cell % 8, (end_cell - 1) % 8 + 1);
                &self.dense[d].entries[plane.run(row, x0, x1)]
            }
            b => {
                let block = &self.blocks[b as usize];
                &block.entries[block.start(first_cell)..block.start(end_cell)]
            }
        };
        let corner = block_corner(block);
        for entry in run {
            visit(entry.index(), corner + entry.offset());
        }
    }

    /// Calls `visit(index, position)` for every stored point within `radius` of `center`
    /// (distance `<= radius`).
    pub fn for_each_within(&self, center: Point, radius: Real, mut visit: impl FnMut(u32, Point)) {
        let low = cell_of(center - Point::splat(radius));
        let high = cell_of(center + Point::splat(radius));
        let radius2 = radius * radius;
        let coarse_reach = radius.max(0.0) + self.coarse_error();
        let coarse_reach2 = coarse_reach * coarse_reach;
        let mut cache = BlockCache::new();
        for z in low[2]..=high[2] {
            for y in low[1]..=high[1] {
                // The cells of a row that share a block are one run (x varies fastest in a
                // block's cell order), visited in the same order as cell by cell.
                let mut x = low[0];
                while x <= high[0] {
                    let last = high[0].min(x | (BLOCK_CELLS - 1));
                    let block = self.block_index([x, y, z], &mut cache);
                    let first_cell = local_index([x, y, z]);
                    let end_cell = first_cell + (last - x) as usize + 1;
                    let corner = block_of_cell([x, y, z]);
                    self.visit_run(block, corner, first_cell, end_cell, |i, coarse| {
                        if (coarse - center).length_squared() > coarse_reach2 {
                            return;
                        }
                        let p = self.position(i);
                        if (p - center).length_squared() <= radius2 {
                            visit(i, p);
                        }
                    });
                    x = last + 1;
                }
            }
        }
    }

    /// The stored point nearest to `center` within `radius`, with its distance.
    pub fn nearest_within(&self, center: Point, radius: Real) -> Option<(u32, Real)> {
        let mut best: Option<(u32, Real)> = None;
        self.for_each_within(center, radius, |i, p| {
            let d2 = (p - center).length_squared();
            if best.is_none_or(|(j, b)| d2 < b || (d2 == b && i < j)) {
                best = Some((i, d2));
            }
        });
        best.map(|(i, d2)| (i, d2.sqrt()))
    }

    /// Whether any stored point is closer than `distance` to `center`.
    pub fn any_closer_than(&self, center: Point, distance: Real) -> bool {
        let mut found = false;
        self.for_each_within(center, distance, |_, p| {
            found |= (p - center).length_squared() < distance * distance;
        });
        found
    }
}

#[cfg(test)]
mod tests;
