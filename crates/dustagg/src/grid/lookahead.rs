//! Prefetches for a cast that has not begun: the first lines it reads in a stored block.

use super::{prefetch_lines, CellCoord, SpatialGrid, ABSENT, DENSE_FLAG};

impl SpatialGrid {
    /// Asks for the lines a cast reads first in stored block `block`: its near mask, its
    /// entries' header and its cell tables. Returns whether the block is stored. A hint only.
    #[inline]
    pub(crate) fn prefetch_block_for_cast(&self, block: CellCoord) -> bool {
        let b = self.block_storage(block);
        if b == ABSENT {
            return false;
        }
        if b & DENSE_FLAG != 0 {
            let d = (b & !DENSE_FLAG) as usize;
            prefetch_lines(std::slice::from_ref(&self.dense_masks[d]));
            prefetch_lines(std::slice::from_ref(&self.dense[d]));
            prefetch_lines(&self.dense_planes[d][..]);
        } else {
            prefetch_lines(std::slice::from_ref(&self.blocks[b as usize]));
        }
        true
    }
}
