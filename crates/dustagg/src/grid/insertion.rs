//! Insertion into a [`SpatialGrid`]: a monomer's entry in its block, the near bits of its
//! neighbourhood, the prefetches of the serial commit, and the moves of a block between the
//! sparse and dense layouts.

use super::block::{
    insert_with_little_slack, Block, DenseBlock, DenseMasks, DensePlane, Entry, MAX_DENSE_CELL,
};
use super::dense_index::DenseBlockIndex;
use super::huge_pages::GridVec;
use super::{
    block_corner, block_key, block_of_cell, cell_of, local_index, prefetch_lines, CellCoord,
    GridFull, SpatialGrid, ABSENT, BLOCK_CELLS, CELLS_PER_BLOCK, DENSE_FLAG, NEAR_WORDS,
};
use crate::math::Point;

/// Where a point's insertion will go, as [`SpatialGrid::prefetch_insert_early`] found it: the
/// storage of its block and its local cell, if the block was stored then. The second step of
/// the prefetch reads this instead of looking the block up again; insertions made in between
/// can only make the hint miss.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct InsertSite(Option<(u32, usize)>);

impl SpatialGrid {
    /// Stores a point and returns its index (insertion order).
    ///
    /// # Panics
    /// If the grid is full (see [`SpatialGrid::try_insert`]); growth never fills it, since
    /// non-overlapping unit spheres are far fewer than the limits.
    pub fn insert(&mut self, p: Point) -> u32 {
        self.try_insert(p).expect("SpatialGrid capacity exceeded")
    }

    /// Stores a point and returns its index, or fails if `2^32 - 1` points are stored or one
    /// block (a cube of 17 r0) would hold more than 65535 points, which only heavily
    /// overlapping input can do.
    pub fn try_insert(&mut self, p: Point) -> Result<u32, GridFull> {
        let index = u32::try_from(self.positions.len())
            .ok()
            .filter(|&i| i != u32::MAX)
            .ok_or(GridFull)?;
        let cell = cell_of(p);
        let mut b = self.storage_of(cell);
        let c = local_index(cell);
        let offset = p - block_corner(block_of_cell(cell));
        let entry = Entry::new(offset, index);
        // The cell's z-plane and its index in the plane.
        let (z, j) = (c / 64, c % 64);
        if b & DENSE_FLAG != 0
            && self.dense_planes[(b & !DENSE_FLAG) as usize][z].count(j) == MAX_DENSE_CELL
        {
            b = self.make_sparse(block_of_cell(cell), b);
        }
        if b & DENSE_FLAG != 0 {
            // A dense block holds at most 512 x 15 entries, so its `u16` row starts never
            // overflow.
            const _: () = assert!(CELLS_PER_BLOCK * MAX_DENSE_CELL < u16::MAX as usize);
            let d = (b & !DENSE_FLAG) as usize;
            let block = &mut self.dense[d];
            let planes = &mut self.dense_planes[d];
            let end = planes[z].run(j / 8, 0, j % 8 + 1).end;
            insert_with_little_slack(&mut block.entries, end, entry);
            planes[z].add(j);
            planes[z].shift_rows_from(j / 8 + 1);
            planes[z + 1..]
                .iter_mut()
                .for_each(DensePlane::shift_all_rows);
        } else {
            let block = &mut self.blocks[b as usize];
            if block.entries.len() >= u16::MAX as usize {
                return Err(GridFull);
            }
            block.insert(c, entry);
            if block.entries.len() >= self.dense_from {
                b = self.make_dense(block_of_cell(cell), b);
            }
        }
        self.positions.push(p);
        self.lower = self.lower.min(p);
        self.upper = self.upper.max(p);
        self.max_norm_squared = self.max_norm_squared.max(p.length_squared());
        self.mark_near(cell, b);
        Ok(index)
    }

    /// The storage of the block holding `p` and `p`'s local cell in it, if that block is
    /// stored.
    #[inline]
    fn stored_cell_of(&self, p: Point) -> Option<(u32, usize)> {
        let cell = cell_of(p);
        let b = self.block_storage(block_of_cell(cell));
        (b != ABSENT).then(|| (b, local_index(cell)))
    }

    /// The first of two steps of [`SpatialGrid::prefetch_insert`], made further ahead: asks
    /// for the block's near mask, its cell table from `p`'s plane on and its entry vector's
    /// header, so that the second step reads them without waiting. A hint only; returns the
    /// site it found, for the second step.
    pub(crate) fn prefetch_insert_early(&self, p: Point) -> InsertSite {
        let site = InsertSite(self.stored_cell_of(p));
        let Some((b, c)) = site.0 else {
            return site;
        };
        if b & DENSE_FLAG != 0 {
            let d = (b & !DENSE_FLAG) as usize;
            prefetch_lines(std::slice::from_ref(&self.dense_masks[d]));
            prefetch_lines(&self.dense_planes[d][c / 64..]);
            prefetch_lines(std::slice::from_ref(&self.dense[d]));
        } else {
            let block = &self.blocks[b as usize];
            prefetch_lines(std::slice::from_ref(block));
        }
        site
    }

    /// Asks the memory system for what inserting at `site` will touch: the entries that the
    /// insertion shifts, found from the cell table that [`SpatialGrid::prefetch_insert_early`]
    /// asked for. The in-order commit of a batch calls this a few arrivals ahead, so that its
    /// serial insertions do not each wait on memory in turn. A hint only: it changes nothing.
    pub(crate) fn prefetch_insert(&self, site: InsertSite) {
        let Some((b, c)) = site.0 else {
            return;
        };
        // Storage indices stay valid as the grid grows; a block moved to the other layout
        // since is left empty there, and a range that no longer exists is skipped.
        let entries = if b & DENSE_FLAG != 0 {
            let d = (b & !DENSE_FLAG) as usize;
            let (plane, j) = (&self.dense_planes[d][c / 64], c % 64);
            self.dense[d].entries.get(plane.run(j / 8, 0, j % 8).end..)
        } else {
            let block = &self.blocks[b as usize];
            block.entries.get(block.start(c)..)
        };
        prefetch_lines(entries.unwrap_or_default());
    }

    /// Sets the near bit of the 27 cells around `cell`, whose block has storage `own`: one
    /// masked OR per z-plane of each block the neighbourhood reaches (one block unless the
    /// cell lies on a block face).
    fn mark_near(&mut self, cell: CellCoord, own: u32) {
        let last = BLOCK_CELLS - 1;
        let [x, y, z] = [cell[0] & last, cell[1] & last, cell[2] & last];
        if (1..last).contains(&x) && (1..last).contains(&y) && (1..last).contains(&z) {
            // Inside its block (about two cells in five): one box, without the spans below.
            self.mark_near_box(own, [x - 1, y - 1, z - 1], [x + 1, y + 1, z + 1]);
            return;
        }
        // Per axis, the blocks the neighbourhood reaches: (block offset, first and last local
        // coordinate inside that block).
        let spans = |axis: usize| -> ([(i64, i64, i64); 2], usize) {
            match cell[axis] & last {
                0 => ([(-1, last, last), (0, 0, 1)], 2),
                l if l == last => ([(0, last - 1, last), (1, 0, 0)], 2),
                l => ([(0, l - 1, l + 1), (0, 0, 0)], 1),
            }
        };
        let (xs, nx) = spans(0);
        let (ys, ny) = spans(1);
        let (zs, nz) = spans(2);
        for &(bz, z0, z1) in &zs[..nz] {
            for &(by, y0, y1) in &ys[..ny] {
                for &(bx, x0, x1) in &xs[..nx] {
                    let b = if (bx, by, bz) == (0, 0, 0) {
                        own
                    } else {
                        self.storage_of([cell[0] + bx, cell[1] + by, cell[2] + bz])
                    };
                    self.mark_near_box(b, [x0, y0, z0], [x1, y1, z1]);
                }
            }
        }
    }

    /// Sets the near bits of the local cells `lower ..= upper` (at most three a side) of block
    /// storage `b`: one masked OR per z-plane.
    #[inline(always)]
    fn mark_near_box(&mut self, b: u32, lower: CellCoord, upper: CellCoord) {
        let ([x0, y0, z0], [x1, y1, z1]) = (lower, upper);
        // One byte a row: the row's bits, repeated in the bytes of rows y0..=y1 (a product of
        // a byte and 0x01, 0x0101 or 0x010101 never carries).
        let row = ((1u64 << (x1 - x0 + 1)) - 1) << x0;
        let rows = [0x01, 0x0101, 0x01_0101][(y1 - y0) as usize] << (BLOCK_CELLS * y0);
        let plane = row * rows;
        for word in &mut self.near_mut(b)[z0 as usize..z1 as usize + 1] {
            *word |= plane;
        }
    }

    /// Moves sparse block `b` (at block coordinates `block`) to dense storage and returns its
    /// new storage index. A block with a cell of more than [`MAX_DENSE_CELL`] monomers
    /// (heavily overlapping input) stays sparse, and `b` is returned; it is asked again at
    /// each insertion, a scan of its occupied cells that only such input pays for.
    fn make_dense(&mut self, block: CellCoord, b: u32) -> u32 {
        let sparse = &mut self.blocks[b as usize];
        let Some(planes) = sparse.dense_planes() else {
            return b;
        };
        let allocator = *sparse.entries.allocator();
        let sparse = std::mem::replace(sparse, Block::new_in(allocator));
        let masks = DenseMasks { near: sparse.near };
        let dense = DenseBlock {
            entries: sparse.entries,
        };
        let index = u32::try_from(self.dense.len())
            .ok()
            .filter(|&i| i < DENSE_FLAG - 1)
            .expect("SpatialGrid holds at most 2^31 dense blocks");
        self.dense.push(dense);
        self.dense_masks.push(masks);
        self.dense_planes.push(planes);
        self.index_of_block
            .insert(block_key(block), index | DENSE_FLAG);
        self.record_storage(block, index | DENSE_FLAG);
        index | DENSE_FLAG
    }

    /// Moves dense block `b` (at block coordinates `block`), one of whose cells is full, to
    /// sparse storage for good (it stays crowded), and returns its new storage index. Its
    /// dense slot is left empty. Only heavily overlapping input comes here.
    fn make_sparse(&mut self, block: CellCoord, b: u32) -> u32 {
        let d = (b & !DENSE_FLAG) as usize;
        let planes = std::mem::take(&mut self.dense_planes[d]);
        let allocator = *self.dense[d].entries.allocator();
        let mut sparse = Block {
            near: self.dense_masks[d].near,
            entries: std::mem::replace(&mut self.dense[d].entries, GridVec::new_in(allocator)),
            ..Block::new_in(allocator)
        };
        let mut occupied_before = 0;
        for (z, plane) in planes.iter().enumerate() {
            sparse.occupied[z] = plane.occupied;
            sparse.rank_base[z] = occupied_before;
            occupied_before += plane.occupied.count_ones() as u16;
            for j in (0..64).filter(|&j| plane.occupied & (1 << j) != 0) {
                sparse.offsets.push(plane.run(j / 8, 0, j % 8).end as u16);
            }
        }
        self.dense_masks[d].near = [0; NEAR_WORDS];
        let index = u32::try_from(self.blocks.len())
            .ok()
            .filter(|&i| i < DENSE_FLAG)
            .expect("SpatialGrid holds at most 2^31 sparse blocks");
        self.blocks.push(sparse);
        self.index_of_block.insert(block_key(block), index);
        self.record_storage(block, index);
        index
    }

    /// Keeps the dense index in step with the hash map: `block` has storage `storage`.
    fn record_storage(&mut self, block: CellCoord, storage: u32) {
        if self.index_densely && self.index_of_block.len() == 1 && self.dense_index.is_none() {
            self.dense_index = Some(DenseBlockIndex::around(block, self.allocator));
        }
        if let Some(index) = self.dense_index.take() {
            if index.get(block) == storage {
                self.dense_index = Some(index);
            } else {
                self.dense_index = index.set(block, storage, self.index_of_block.len());
            }
        }
    }

    fn near_mut(&mut self, b: u32) -> &mut [u64; NEAR_WORDS] {
        if b & DENSE_FLAG != 0 {
            &mut self.dense_masks[(b & !DENSE_FLAG) as usize].near
        } else {
            &mut self.blocks[b as usize].near
        }
    }

    /// The storage index of the block holding `cell`, allocating it on first use.
    #[inline]
    fn storage_of(&mut self, cell: CellCoord) -> u32 {
        // A compact grid's dense index answers for stored blocks without a hash probe.
        if let Some(index) = &self.dense_index {
            let b = index.get(block_of_cell(cell));
            if b != ABSENT {
                return b;
            }
        }
        self.storage_from_map(cell)
    }

    /// [`SpatialGrid::storage_of`] past the dense index: the hash map, which allocates the
    /// block if it is new.
    #[inline(never)]
    fn storage_from_map(&mut self, cell: CellCoord) -> u32 {
        let next = self.blocks.len();
        let index = *self
            .index_of_block
            .entry(block_key(block_of_cell(cell)))
            .or_insert_with(|| {
                u32::try_from(next)
                    .ok()
                    .filter(|&i| i < DENSE_FLAG)
                    .expect("SpatialGrid holds at most 2^31 sparse blocks")
            });
        if index as usize == next {
            self.blocks.push(Block::new_in(self.allocator));
        }
        self.record_storage(block_of_cell(cell), index);
        index
    }
}
