//! `GridAllocator`: where a grid's block storage lives. A large grid takes it from mimalloc,
//! whatever the process's allocator, so that it lies on transparent huge pages.
//!
//! A BPCA cast reads a few dozen lines from random places of a grid of 0.4 GB (10^7 monomers)
//! to 4 GB (10^8), and on 4 KB pages nearly every one of them also walks the page tables,
//! which the hypervisor's nested paging makes dear (376 against 263 ns a miss at 4 GiB,
//! measured with huge pages and without). mimalloc takes its memory from large aligned spans
//! and advises huge pages for them, which Linux's default `madvise` setting grants. glibc's
//! heaps cannot be advised: a buffer advised in place is split in three mappings, and its next
//! `mremap` fails and copies it to fresh 4 KB pages.
//!
//! Only the block storage (entries, cell tables, near masks, block records, the dense block
//! index) comes from here, and only for a grid that expects many points
//! ([`super::SpatialGrid::reserve`]): a huge page is resident whole once any byte of it is
//! touched, and with the whole process on mimalloc small and Brownian runs grew by 16-65 MiB.
//! The exact centres stay a `Vec` of the process's allocator, which the aggregate takes over
//! without a copy; a large run advises them once their room is reserved
//! ([`advise_huge_pages`]).

use allocator_api2::alloc::{AllocError, Allocator, Global, GlobalAlloc, Layout};
use mimalloc::MiMalloc;
use std::ptr::NonNull;

/// Where a grid's block storage comes from: the process's allocator, or mimalloc for huge
/// pages (module docs). Every vector keeps the value it was made with, so a grid that changes
/// its choice returns each block to the allocator that gave it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) enum GridAllocator {
    #[default]
    Process,
    /// mimalloc, which is not made the process's allocator by this: it serves only what is
    /// allocated through this value.
    HugePages,
}

// SAFETY: `Process` forwards every call to `Global`, the process's allocator. `HugePages`
// takes every block from `MiMalloc`'s `GlobalAlloc` methods with the layout the container
// passes and gives it back to them with that layout; its zero-sized requests get a dangling,
// aligned pointer that never reaches mimalloc. A vector's allocator value never changes, so
// each block goes back where it came from.
unsafe impl Allocator for GridAllocator {
    #[inline]
    fn allocate(&self, layout: Layout) -> Result<NonNull<[u8]>, AllocError> {
        if *self == Self::Process {
            return Global.allocate(layout);
        }
        if layout.size() == 0 {
            let dangling = NonNull::new(std::ptr::without_provenance_mut::<u8>(layout.align()))
                .ok_or(AllocError)?;
            return Ok(NonNull::slice_from_raw_parts(dangling, 0));
        }
        // SAFETY: the layout has a non-zero size.
        let p = unsafe { MiMalloc.alloc(layout) };
        NonNull::new(p)
            .map(|p| NonNull::slice_from_raw_parts(p, layout.size()))
            .ok_or(AllocError)
    }

    #[inline]
    unsafe fn deallocate(&self, ptr: NonNull<u8>, layout: Layout) {
        match self {
            // SAFETY: the trait's contract: `ptr` is a live block of `layout` from this value.
            Self::Process => unsafe { Global.deallocate(ptr, layout) },
            Self::HugePages if layout.size() != 0 => {
                // SAFETY: as above, and `MiMalloc` gave every non-empty block of `HugePages`.
                unsafe { MiMalloc.dealloc(ptr.as_ptr(), layout) };
            }
            Self::HugePages => {}
        }
    }

    /// The process allocator's `realloc`, or mimalloc's, which grow a block in place where
    /// they can (glibc remaps a large one).
    #[inline]
    unsafe fn grow(
        &self,
        ptr: NonNull<u8>,
        old_layout: Layout,
        new_layout: Layout,
    ) -> Result<NonNull<[u8]>, AllocError> {
        if *self == Self::Process {
            // SAFETY: the trait's contract, passed on.
            return unsafe { Global.grow(ptr, old_layout, new_layout) };
        }
        if old_layout.size() == 0 || old_layout.align() != new_layout.align() {
            let new = self.allocate(new_layout)?;
            // SAFETY: the old block holds `old_layout.size() <= new_layout.size()` bytes and
            // the new one is a different, live block; the old one is then returned.
            unsafe {
                std::ptr::copy_nonoverlapping(
                    ptr.as_ptr(),
                    new.as_ptr().cast::<u8>(),
                    old_layout.size(),
                );
                self.deallocate(ptr, old_layout);
            }
            return Ok(new);
        }
        // SAFETY: `ptr` is a live, non-empty block of `old_layout` from `MiMalloc`, and the
        // new size is non-zero and, rounded to the alignment, does not overflow (the caller
        // made `new_layout`).
        let p = unsafe { MiMalloc.realloc(ptr.as_ptr(), old_layout, new_layout.size()) };
        NonNull::new(p)
            .map(|p| NonNull::slice_from_raw_parts(p, new_layout.size()))
            .ok_or(AllocError)
    }
}

/// Asks the kernel to back the whole 2 MiB pages inside `buffer` with transparent huge pages
/// (`madvise(MADV_HUGEPAGE)`): for a large buffer of the process's allocator that will not
/// move, such as the exact centres once their final number is reserved. Call it before the
/// pages are first written, which is when the kernel gives them. A hint only, and nothing off
/// Linux with glibc. (A buffer that glibc later moves with `mremap` is split by the advice, so
/// the move fails and copies it instead, which is slower but correct.)
pub(crate) fn advise_huge_pages<T>(buffer: &[std::mem::MaybeUninit<T>]) {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        const HUGE_PAGE: usize = 2 << 20;
        let start = buffer.as_ptr() as usize;
        let end = start + std::mem::size_of_val(buffer);
        let first = start.next_multiple_of(HUGE_PAGE);
        let last = end / HUGE_PAGE * HUGE_PAGE;
        if last > first {
            // SAFETY: `first..last` lies inside `buffer`, memory this process owns; the advice
            // changes how the kernel backs it, never its contents.
            unsafe {
                libc::madvise(
                    first as *mut libc::c_void,
                    last - first,
                    libc::MADV_HUGEPAGE,
                );
            }
        }
    }
    #[cfg(not(all(target_os = "linux", target_env = "gnu")))]
    let _ = buffer;
}

/// A `Vec` of a grid's block storage, in memory from its [`GridAllocator`].
pub(crate) type GridVec<T> = allocator_api2::vec::Vec<T, GridAllocator>;

#[cfg(test)]
mod tests {
    use super::*;

    /// A value of the alignment of the grid's cell tables.
    #[derive(Clone, Copy, Debug, PartialEq)]
    #[repr(C, align(64))]
    struct Line([u64; 8]);

    #[test]
    fn growth_keeps_the_contents_and_the_alignment() {
        for allocator in [GridAllocator::Process, GridAllocator::HugePages] {
            vectors_keep_their_contents(allocator);
        }
    }

    fn vectors_keep_their_contents(allocator: GridAllocator) {
        let mut lines: GridVec<Line> = GridVec::new_in(allocator);
        let mut small: GridVec<u16> = GridVec::new_in(allocator);
        for i in 0..20_000u64 {
            lines.push(Line([i; 8]));
            assert_eq!(lines.as_ptr() as usize % 64, 0, "after {i} lines");
            small.insert(small.len() / 2, i as u16);
        }
        assert!(lines
            .iter()
            .enumerate()
            .all(|(i, l)| *l == Line([i as u64; 8])));
        let mut sorted: Vec<u16> = small.iter().copied().collect();
        sorted.sort_unstable();
        assert!(sorted.iter().enumerate().all(|(i, &v)| v == i as u16));
        // Growing by an eighth, as the blocks' entries do, and from nothing.
        let mut entries: GridVec<[u16; 5]> = GridVec::new_in(allocator);
        for i in 0..5000u16 {
            if entries.len() == entries.capacity() {
                entries.reserve_exact((entries.len() / 8).max(8));
            }
            entries.push([i; 5]);
        }
        assert!(entries.iter().enumerate().all(|(i, e)| *e == [i as u16; 5]));
        let copy = entries.clone();
        drop(entries);
        assert_eq!(copy.len(), 5000);
        assert_eq!(copy[4999], [4999; 5]);
        // Zero-sized values and empty vectors never reach mimalloc.
        let mut units: GridVec<()> = GridVec::new_in(allocator);
        units.push(());
        assert_eq!(units.len(), 1);
        let empty: GridVec<Line> = GridVec::with_capacity_in(0, allocator);
        assert_eq!(empty.as_ptr() as usize % 64, 0);
    }

    #[test]
    fn advice_leaves_the_buffer_as_it_was() {
        // Large enough to hold whole huge pages, and small ones that hold none.
        for len in [0usize, 1, 1000, 3 << 20] {
            let mut buffer: Vec<u64> = (0..len as u64).collect();
            buffer.reserve_exact(1 << 19);
            advise_huge_pages(buffer.spare_capacity_mut());
            buffer.extend(0..1000);
            assert!(buffer[..len]
                .iter()
                .enumerate()
                .all(|(i, &v)| v == i as u64));
            assert!(buffer[len..]
                .iter()
                .enumerate()
                .all(|(i, &v)| v == i as u64));
        }
    }
}
