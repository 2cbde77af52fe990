//! The storage of one block of a [`SpatialGrid`](super::SpatialGrid): its monomers as coarse
//! entries sorted by cell, with the masks and cell tables that find a cell's run.

use super::{CELLS_PER_BLOCK, NEAR_WORDS};

/// A monomer as a block stores it: its index, and its centre relative to the block's lower
/// corner in single precision. The offset locates the monomer within [`super::COARSE_ERROR`], enough
/// to reject almost every candidate of a query without reading its exact centre, which lives
/// in the grid's insertion-ordered array; 16 bytes instead of 32, so a query reads half the
/// memory and the finished run hands its positions over without a copy.
#[derive(Clone, Copy, Debug)]
pub(super) struct Entry {
    pub(super) offset: [f32; 3],
    pub(super) index: u32,
}

/// The monomers of one block, sorted by cell. Cell runs are found from a bitmask of occupied
/// cells and the start of each occupied cell, so a sparse block costs memory for the cells it
/// uses only (about 200 bytes plus 2 per occupied cell).
///
/// A sparse block begins with its near and occupied masks, side by side: a ray that crosses
/// a block reads them first, and most of the cells and rows it tests are settled by them
/// alone. (A dense block keeps its masks apart, [`DenseMasks`].)
#[derive(Clone, Debug, Default)]
#[repr(C)]
pub(super) struct Block {
    /// Bit `c` is set when a monomer lies in the 3x3x3 neighbourhood of local cell `c`.
    pub(super) near: [u64; NEAR_WORDS],
    /// Bit `c` is set when local cell `c` holds a monomer.
    pub(super) occupied: [u64; NEAR_WORDS],
    /// Occupied cells in the words before each word of `occupied`.
    pub(super) rank_base: [u16; NEAR_WORDS],
    /// Index in `entries` of the first monomer of each occupied cell, in cell order.
    pub(super) offsets: Vec<u16>,
    pub(super) entries: Vec<Entry>,
}

impl Block {
    /// Occupied cells before local cell `c`.
    #[inline]
    pub(super) fn rank(&self, c: usize) -> usize {
        let (word, bit) = (c / 64, c % 64);
        self.rank_base[word] as usize
            + (self.occupied[word] & ((1u64 << bit) - 1)).count_ones() as usize
    }

    /// Index in `entries` where the monomers of cells `>= c` begin (`c` may be one past the
    /// last cell).
    #[inline]
    pub(super) fn start(&self, c: usize) -> usize {
        if c >= CELLS_PER_BLOCK {
            return self.entries.len();
        }
        self.offsets
            .get(self.rank(c))
            .map_or(self.entries.len(), |&o| o as usize)
    }

    /// Inserts an entry at the end of local cell `c`'s run.
    pub(super) fn insert(&mut self, c: usize, entry: Entry) {
        let rank = self.rank(c);
        let (word, bit) = (c / 64, c % 64);
        if self.occupied[word] & (1 << bit) == 0 {
            let start = self.start(c) as u16;
            self.offsets.insert(rank, start);
            self.occupied[word] |= 1 << bit;
            self.rank_base[word + 1..].iter_mut().for_each(|r| *r += 1);
        }
        let end = self
            .offsets
            .get(rank + 1)
            .map_or(self.entries.len(), |&o| o as usize);
        insert_with_little_slack(&mut self.entries, end, entry);
        self.offsets[rank + 1..].iter_mut().for_each(|o| *o += 1);
    }
}

/// A block holding at least `DENSE_FROM` monomers: a direct table of cell starts, read with
/// one load, at 1 KB per block (a few bytes per monomer at such densities). Its masks live
/// apart, in [`DenseMasks`].
#[derive(Clone, Debug)]
pub(super) struct DenseBlock {
    /// `entries[starts[c] .. starts[c + 1]]` are the monomers of local cell `c`.
    pub(super) starts: [u16; CELLS_PER_BLOCK + 1],
    pub(super) entries: Vec<Entry>,
}

/// The near and occupied masks of a [`DenseBlock`], two cache lines. They are kept in an
/// array of their own, in the blocks' order: a ray reads the masks of every block it crosses
/// and the rest of few, and the masks of all blocks together (7 MB at 10^7 monomers) fit the
/// last-level cache, where the blocks' 1.2 KB records do not. (No change in speed was
/// measured at 10^6-10^7 monomers, on a machine whose runs vary by 10-35%.)
#[derive(Clone, Debug)]
#[repr(C, align(64))]
pub(super) struct DenseMasks {
    /// Bit `c` is set when a monomer lies in the 3x3x3 neighbourhood of local cell `c`.
    pub(super) near: [u64; NEAR_WORDS],
    /// Bit `c` is set when local cell `c` holds a monomer.
    pub(super) occupied: [u64; NEAR_WORDS],
}

/// Inserts `entry` at `at`, growing a full vector by an eighth (at least 8 entries) rather
/// than doubling it: a block's entries are most of the grid's memory, and doubling leaves a
/// quarter of them unused on average. Inserting already shifts the block's tail, so the more
/// frequent reallocations cost little.
pub(super) fn insert_with_little_slack(entries: &mut Vec<Entry>, at: usize, entry: Entry) {
    if entries.len() == entries.capacity() {
        entries.reserve_exact((entries.len() / 8).max(8));
    }
    entries.insert(at, entry);
}
