//! The storage of one block of a [`SpatialGrid`](super::SpatialGrid): its monomers as coarse
//! entries sorted by cell, with the masks and cell tables that find a cell's run.

use super::huge_pages::{GridAllocator, GridVec};
use super::{BLOCK_SIZE, CELLS_PER_BLOCK, NEAR_WORDS};
use crate::math::{Real, Vector};

/// A monomer as a block stores it: its index, and its centre relative to the block's lower
/// corner quantized to 16 bits an axis (steps of `17 / 65535 = 2.6e-4 r0`). The offset locates
/// the monomer within [`super::COARSE_ERROR`], enough to reject almost every candidate of a
/// query without reading its exact centre, which lives in the grid's insertion-ordered array.
/// Ten bytes (sixteen with `f32` offsets, 32 with the exact centre): a BPCA cast reads its
/// entries from memory rather than the caches, and fewer bytes mean fewer misses (BPCA 10^7
/// ran faster with them; at 10^8 each miss's page walk dominates and the time stayed the same).
#[derive(Clone, Copy, Debug)]
#[repr(C, packed(2))]
pub(super) struct Entry {
    offset: [u16; 3],
    index: u32,
}

/// Length of one quantization step of an [`Entry`]'s offset, in r0: the block edge over the
/// largest `u16`.
const OFFSET_STEP: Real = BLOCK_SIZE / u16::MAX as Real;

/// Largest distance (r0) between an offset and its quantized value: half a step on each axis,
/// with room for the rounding of the division and the clamp at the block's faces.
pub(super) const QUANTIZATION_ERROR: Real = 0.5 * OFFSET_STEP * 1.7321 * 1.001;

/// `x.round().clamp(0.0, 65535.0) as u16`, bit for bit, without the library call that
/// `round` compiles to on baseline x86-64 (about a twentieth of an insertion's instructions):
/// on `[0, 65535]` the truncation is exact, and the fraction left decides, half away from
/// zero. NaN goes to 0, as the cast of the clamped NaN does.
#[inline]
fn quantize_step(x: Real) -> u16 {
    let x = x.clamp(0.0, u16::MAX as Real);
    let whole = x as u32;
    (whole + u32::from(x - Real::from(whole) >= 0.5)) as u16
}

impl Entry {
    /// The entry of monomer `index` at `offset` from its block's lower corner (each
    /// coordinate in `[0, 17]` up to rounding; what lies outside is clamped to the block).
    #[inline]
    pub(super) fn new(offset: Vector, index: u32) -> Self {
        let quantize = |v: Real| quantize_step(v / OFFSET_STEP);
        Self {
            offset: [quantize(offset.x), quantize(offset.y), quantize(offset.z)],
            index,
        }
    }

    /// The offset from the block's lower corner, within [`QUANTIZATION_ERROR`] of the one
    /// stored.
    #[inline(always)]
    pub(super) fn offset(&self) -> Vector {
        let [x, y, z] = self.offset;
        Vector::new(Real::from(x), Real::from(y), Real::from(z)) * OFFSET_STEP
    }

    /// The index of the monomer (its insertion order in the grid).
    #[inline(always)]
    pub(super) fn index(&self) -> u32 {
        self.index
    }
}

/// The monomers of one block, sorted by cell. Cell runs are found from a bitmask of occupied
/// cells and the start of each occupied cell, so a sparse block costs memory for the cells it
/// uses only (about 200 bytes plus 2 per occupied cell).
///
/// A sparse block begins with its near and occupied masks, side by side: a ray that crosses
/// a block reads them first, and most of the cells and rows it tests are settled by them
/// alone. (A dense block keeps its near mask apart, in [`DenseMasks`], and its occupied bits
/// in its [`DensePlane`]s.)
#[derive(Clone, Debug)]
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
    pub(super) entries: GridVec<Entry>,
}

impl Block {
    /// An empty block whose entries will come from `allocator`.
    pub(super) fn new_in(allocator: GridAllocator) -> Self {
        Self {
            near: [0; NEAR_WORDS],
            occupied: [0; NEAR_WORDS],
            rank_base: [0; NEAR_WORDS],
            offsets: Vec::new(),
            entries: GridVec::new_in(allocator),
        }
    }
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
        self.start_of_rank(self.rank(c))
    }

    /// Index in `entries` of the first monomer of the occupied cell of rank `rank` (the
    /// `rank`-th occupied cell in cell order), or their end when fewer cells are occupied.
    #[inline]
    fn start_of_rank(&self, rank: usize) -> usize {
        self.offsets
            .get(rank)
            .map_or(self.entries.len(), |&o| o as usize)
    }

    /// The cell tables of this block in the dense layout, plane by plane; `None` when a cell
    /// holds more than [`MAX_DENSE_CELL`] monomers.
    pub(super) fn dense_planes(&self) -> Option<[DensePlane; NEAR_WORDS]> {
        let mut planes = [DensePlane::default(); NEAR_WORDS];
        let mut rank = 0;
        for (z, plane) in planes.iter_mut().enumerate() {
            plane.occupied = self.occupied[z];
            let mut cells = self.occupied[z];
            while cells != 0 {
                let j = cells.trailing_zeros() as usize;
                cells &= cells - 1;
                let count = self.start_of_rank(rank + 1) - self.start_of_rank(rank);
                if count > MAX_DENSE_CELL {
                    return None;
                }
                plane.counts[j / 16] |= (count as u64) << (4 * (j % 16));
                rank += 1;
            }
        }
        let mut before = 0;
        for plane in &mut planes {
            for y in 0..8 {
                plane.row_starts[y] = before as u16;
                before += nibble_sum(plane.row_counts(y));
            }
        }
        Some(planes)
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
        let end = self.start_of_rank(rank + 1);
        insert_with_little_slack(&mut self.entries, end, entry);
        self.offsets[rank + 1..].iter_mut().for_each(|o| *o += 1);
    }
}

/// A block holding at least `DENSE_FROM` monomers: its entries, sorted by cell. Where each
/// cell's run begins is in the block's [`DensePlane`]s, its near mask in [`DenseMasks`]; each
/// of the three lives in an array of its own, index for index.
#[derive(Clone, Debug)]
pub(super) struct DenseBlock {
    pub(super) entries: GridVec<Entry>,
}

/// The cell table of one z-plane (64 cells, `x + 8 y`) of a dense block, in one cache line:
/// which cells hold a monomer, how many each holds (4 bits a cell), and where each of its
/// rows of 8 cells begins in the block's entries. A query of a row or a cell reads this line,
/// the entries' header and the entries; the table of cell starts that it replaces (1 KB a
/// block, beside the header) cost a line of its own, and a fifth more cache misses in a BPCA
/// grid larger than the last-level cache (modelled with cachegrind).
#[derive(Clone, Copy, Debug, Default)]
#[repr(C, align(64))]
pub(super) struct DensePlane {
    /// Bit `j` is set when cell `j` of the plane holds a monomer.
    pub(super) occupied: u64,
    /// The monomers of cell `j` are bits `4 (j % 16) ..` of `counts[j / 16]`.
    counts: [u64; 4],
    /// Index in the block's entries of the first monomer of each row `y`.
    row_starts: [u16; 8],
}

/// Most monomers a cell of a dense block holds (4 bits). Unit spheres that do not overlap
/// put at most 8 centres in a cell of edge `2.125 < 2 x 2 / sqrt 3`; only heavily overlapping
/// input needs more, and its block stays sparse.
pub(super) const MAX_DENSE_CELL: usize = 15;

/// The sum of the eight 4-bit counts packed in `v`.
#[inline(always)]
fn nibble_sum(v: u32) -> usize {
    let pairs = (v & 0x0F0F_0F0F) + ((v >> 4) & 0x0F0F_0F0F);
    (pairs.wrapping_mul(0x0101_0101) >> 24) as usize
}

impl DensePlane {
    /// The counts of row `y`, one nibble a cell.
    #[inline(always)]
    fn row_counts(&self, y: usize) -> u32 {
        (self.counts[y / 2] >> (32 * (y % 2))) as u32
    }

    /// The entries of cells `x0 .. x1` of row `y` (`x0 <= x1 <= 8`), as a range of the
    /// block's entries.
    #[inline(always)]
    pub(super) fn run(&self, y: usize, x0: usize, x1: usize) -> std::ops::Range<usize> {
        let counts = self.row_counts(y);
        let below = |x: usize| ((1u64 << (4 * x)) - 1) as u32;
        let start = self.row_starts[y] as usize + nibble_sum(counts & below(x0));
        start..start + nibble_sum(counts & below(x1) & !below(x0))
    }

    /// Monomers in cell `j` of the plane.
    #[inline(always)]
    pub(super) fn count(&self, j: usize) -> usize {
        ((self.counts[j / 16] >> (4 * (j % 16))) & 0xF) as usize
    }

    /// Records one more monomer in cell `j` (which holds fewer than [`MAX_DENSE_CELL`]).
    #[inline]
    pub(super) fn add(&mut self, j: usize) {
        debug_assert!(self.count(j) < MAX_DENSE_CELL);
        self.counts[j / 16] += 1 << (4 * (j % 16));
        self.occupied |= 1 << j;
    }

    /// Shifts the starts of rows `y..` of the plane by one entry. (The loop runs over all
    /// eight rows, one vector addition, rather than over a slice of variable length.)
    #[inline]
    pub(super) fn shift_rows_from(&mut self, y: usize) {
        for (row, start) in self.row_starts.iter_mut().enumerate() {
            *start += u16::from(row >= y);
        }
    }

    /// Shifts the starts of every row of the plane by one entry: what `shift_rows_from(0)`
    /// does, without its comparisons (0.5% of a BPCA run's instructions when it was used for
    /// the planes after the insertion's).
    #[inline]
    pub(super) fn shift_all_rows(&mut self) {
        self.row_starts.iter_mut().for_each(|s| *s += 1);
    }
}

/// The near mask of a [`DenseBlock`], one cache line. The masks are kept in an array of their
/// own, in the blocks' order: a ray reads the mask of every block it crosses and the rest of
/// few, and the masks of all blocks together (4 MB at 10^7 monomers) fit the last-level
/// cache.
#[derive(Clone, Debug)]
#[repr(C, align(64))]
pub(super) struct DenseMasks {
    /// Bit `c` is set when a monomer lies in the 3x3x3 neighbourhood of local cell `c`.
    pub(super) near: [u64; NEAR_WORDS],
}

/// Inserts `entry` at `at`, growing a full vector by an eighth (at least 8 entries) rather
/// than doubling it: a block's entries are most of the grid's memory, and doubling leaves a
/// quarter of them unused on average. Inserting already shifts the block's tail, so the more
/// frequent reallocations cost little.
pub(super) fn insert_with_little_slack(entries: &mut GridVec<Entry>, at: usize, entry: Entry) {
    if entries.len() == entries.capacity() {
        entries.reserve_exact((entries.len() / 8).max(8));
    }
    entries.insert(at, entry);
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::RngExt;

    /// The quantization equals `round().clamp(0, 65535)` at and beside every half step, at
    /// the ends of the range, beyond them and for NaN.
    #[test]
    fn quantize_step_rounds_as_round_does() {
        let reference = |x: Real| x.round().clamp(0.0, u16::MAX as Real) as u16;
        let mut values = vec![
            Real::NAN,
            Real::NEG_INFINITY,
            Real::INFINITY,
            -0.0,
            -0.49,
            -0.5,
            -0.51,
            -1.5,
            65534.5,
            65535.0,
            65535.49,
            65535.5,
            65536.0,
            1e300,
        ];
        // The doubles just below and above a positive `x`.
        let below = |x: Real| Real::from_bits(x.to_bits() - 1);
        let above = |x: Real| Real::from_bits(x.to_bits() + 1);
        for k in (1..65536).step_by(7).chain([2, 3, 65533, 65534]) {
            let (whole, half) = (k as Real, k as Real + 0.5);
            values.extend([whole, below(whole), above(whole)]);
            values.extend([half, below(half), above(half)]);
        }
        values.extend([0.0, 0.5, below(0.5), above(0.5), above(0.0)]);
        let mut rng = crate::rng::event_stream(11, crate::rng::StreamKind::Analysis, 0);
        values.extend((0..100_000).map(|_| rng.random_range(-2.0..65537.0)));
        for x in values {
            assert_eq!(quantize_step(x), reference(x), "{x:e}");
        }
    }

    /// The decoded offset lies within `QUANTIZATION_ERROR` of the stored one everywhere in
    /// the block, at its faces and corners too, and at most a little beyond them (rounding).
    #[test]
    fn a_quantized_offset_stays_within_its_bound() {
        let mut rng = crate::rng::event_stream(7, crate::rng::StreamKind::Analysis, 0);
        let mut worst: Real = 0.0;
        let edges = [
            0.0,
            -1e-12,
            1e-12,
            BLOCK_SIZE,
            BLOCK_SIZE - 1e-12,
            BLOCK_SIZE + 1e-12,
        ];
        let mut check = |offset: Vector| {
            let error = (Entry::new(offset, 3).offset() - offset).length();
            assert!(error <= QUANTIZATION_ERROR, "{offset}: {error}");
            worst = worst.max(error);
        };
        for &x in &edges {
            for &y in &edges {
                for &z in &edges {
                    check(Vector::new(x, y, z));
                }
            }
        }
        for _ in 0..200_000 {
            check(Vector::new(
                rng.random_range(0.0..BLOCK_SIZE),
                rng.random_range(0.0..BLOCK_SIZE),
                rng.random_range(0.0..BLOCK_SIZE),
            ));
        }
        // Midway between steps on every axis, the worst case the bound is made for.
        let mid = 1000.5 * OFFSET_STEP;
        check(Vector::splat(mid));
        assert!(worst > 0.99 * 0.5 * OFFSET_STEP * 3f64.sqrt(), "{worst}");
        assert_eq!(Entry::new(Vector::ZERO, 42).index(), 42);
        assert_eq!(std::mem::size_of::<Entry>(), 10);
    }
}
