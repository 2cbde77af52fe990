//! `DenseBlockIndex`: the block-to-storage map of a compact grid as a dense array over the
//! blocks' bounding box, beside the hash map that owns it.
//!
//! A ray asks for the storage of about ten blocks. In a hash map of 10^6 blocks (BPCA of 10^8
//! monomers) each answer is a probe of a table of tens of megabytes, a cache and TLB miss;
//! the dense array of a compact aggregate holds 4 bytes per block of its box, about twice as
//! many blocks as are stored (a ball fills half its cube), so it is a few megabytes and one
//! load. Fluffy aggregates, whose box is mostly empty, keep the hash map alone: the array is
//! dropped as soon as it would hold more than [`MAX_SLOTS_PER_BLOCK`] slots per stored block.

use super::huge_pages::{GridAllocator, GridVec};
use super::{CellCoord, ABSENT};

/// Largest ratio of array slots to stored blocks kept.
const MAX_SLOTS_PER_BLOCK: usize = 8;
/// Slots allowed whatever the number of blocks (a small grid's box).
const MIN_SLOTS: usize = 1 << 15;

/// Storage index of every block of a box, [`ABSENT`] for those not stored.
#[derive(Clone, Debug)]
pub(super) struct DenseBlockIndex {
    lower: [i64; 3],
    dims: [i64; 3],
    slots: GridVec<u32>,
}

impl DenseBlockIndex {
    /// An index of the box from `lower` of `dims` blocks, all absent, in memory from
    /// `allocator`.
    fn with_box(lower: [i64; 3], dims: [i64; 3], allocator: GridAllocator) -> Self {
        let volume = (dims[0] * dims[1] * dims[2]) as usize;
        let mut slots = GridVec::with_capacity_in(volume, allocator);
        slots.resize(volume, ABSENT);
        Self { lower, dims, slots }
    }

    /// An empty index around `block`, in memory from `allocator`.
    pub(super) fn around(block: CellCoord, allocator: GridAllocator) -> Self {
        const SIDE: i64 = 16;
        Self::with_box(block.map(|b| b - SIDE / 2), [SIDE; 3], allocator)
    }

    #[inline(always)]
    fn slot(&self, block: CellCoord) -> Option<usize> {
        // One unsigned comparison per axis: a block below the box wraps to a large offset.
        let offset = |axis: usize| block[axis].wrapping_sub(self.lower[axis]) as u64;
        let (x, y, z) = (offset(0), offset(1), offset(2));
        let [nx, ny, nz] = self.dims.map(|d| d as u64);
        if x >= nx || y >= ny || z >= nz {
            return None;
        }
        Some(((z * ny + y) * nx + x) as usize)
    }

    /// The storage of `block`; [`ABSENT`] for a block outside the box, which lies farther
    /// than one cell from every monomer.
    #[inline(always)]
    pub(super) fn get(&self, block: CellCoord) -> u32 {
        self.slot(block).map_or(ABSENT, |s| self.slots[s])
    }

    /// Records the storage of `block`, growing the box if needed; `None` when the box would
    /// be too sparse for `stored` blocks, and the index should be dropped.
    pub(super) fn set(mut self, block: CellCoord, storage: u32, stored: usize) -> Option<Self> {
        if self.slot(block).is_none() {
            self = self.grown_to(block, stored)?;
        }
        let s = self.slot(block).expect("the box holds the block");
        self.slots[s] = storage;
        Some(self)
    }

    /// This index with its box grown to hold `block`, by a quarter of its extent at least on
    /// the side that grows (so rebuilds are rare), or `None` when too sparse.
    fn grown_to(self, block: CellCoord, stored: usize) -> Option<Self> {
        let mut lower = self.lower;
        let mut dims = self.dims;
        for axis in 0..3 {
            let margin = (dims[axis] / 4).max(4);
            let upper = lower[axis] + dims[axis];
            if block[axis] < lower[axis] {
                lower[axis] = block[axis].checked_sub(margin)?;
            } else if block[axis] >= upper {
                let new_upper = block[axis].checked_add(margin + 1)?;
                dims[axis] = new_upper - lower[axis];
                continue;
            }
            dims[axis] = upper - lower[axis];
        }
        // Blocks 2^21 apart share a hash key (and storage); a box narrower than that holds no
        // two of them, so each slot is the one block's.
        if dims.iter().any(|&d| d > 1 << 21) {
            return None;
        }
        let volume = dims
            .iter()
            .try_fold(1i64, |v, &d| v.checked_mul(d))
            .and_then(|v| usize::try_from(v).ok())?;
        if volume > (MAX_SLOTS_PER_BLOCK * stored.max(1)).max(MIN_SLOTS) {
            return None;
        }
        let mut grown = Self::with_box(lower, dims, *self.slots.allocator());
        for z in 0..self.dims[2] {
            for y in 0..self.dims[1] {
                let from = ((z * self.dims[1] + y) * self.dims[0]) as usize;
                let row = &self.slots[from..from + self.dims[0] as usize];
                let first = [self.lower[0], self.lower[1] + y, self.lower[2] + z];
                let to = grown.slot(first).expect("the grown box holds the old one");
                grown.slots[to..to + row.len()].copy_from_slice(row);
            }
        }
        Some(grown)
    }

    /// Bytes held.
    pub(super) fn memory_bytes(&self) -> usize {
        self.slots.capacity() * std::mem::size_of::<u32>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grows_to_hold_every_block_and_keeps_what_it_held() {
        let mut index = DenseBlockIndex::around([0, 0, 0], GridAllocator::HugePages);
        let mut blocks = Vec::new();
        for (i, b) in (-30i64..30).step_by(7).enumerate() {
            let block = [b, -b / 2, b / 3];
            index = index.set(block, i as u32, 100_000).expect("compact enough");
            blocks.push((block, i as u32));
        }
        for &(block, storage) in &blocks {
            assert_eq!(index.get(block), storage);
        }
        assert_eq!(index.get([1, 1, 1]), ABSENT);
        assert_eq!(index.get([1000, 0, 0]), ABSENT);
    }

    #[test]
    fn is_dropped_when_the_box_is_too_sparse() {
        let index = DenseBlockIndex::around([0, 0, 0], GridAllocator::Process);
        let index = index.set([0, 0, 0], 0, 1).expect("a small box is kept");
        assert!(index.set([100_000, 0, 0], 1, 2).is_none());
    }
}
