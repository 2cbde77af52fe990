//! `HugePageVec`: the grid's block storage in memory from mimalloc, whatever the process's
//! allocator, so that a large grid lies on transparent huge pages.
//!
//! A BPCA cast reads a few dozen lines from random places of a grid of 0.4 GB (10^7 monomers)
//! to 4 GB (10^8), and on 4 KB pages nearly every one of them also walks the page tables,
//! which the hypervisor's nested paging makes dear (376 against 263 ns a miss at 4 GiB,
//! measured with huge pages and without). mimalloc takes its memory from large aligned spans
//! and advises huge pages for them, which Linux's default `madvise` setting grants. glibc's
//! heaps cannot be advised: a buffer advised in place is split in three mappings, and its next
//! `mremap` fails and copies it to fresh 4 KB pages.
//!
//! Only the block storage (entries, cell tables, near masks, block headers, the dense block
//! index) lives here. Everything else of a run stays on the process's allocator, because a
//! huge page is resident whole once any byte of it is touched: with the whole process on
//! mimalloc, small and Brownian runs grew by 16-65 MiB.

use allocator_api2::alloc::{AllocError, Allocator, GlobalAlloc, Layout};
use mimalloc::MiMalloc;
use std::ptr::NonNull;

/// mimalloc as an allocator for containers (module docs). mimalloc is not set as the
/// process's allocator by this: it serves only what is allocated through this value.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct HugePageAllocator;

// SAFETY: every block comes from `MiMalloc`'s `GlobalAlloc` methods with the layout the
// container passes, and goes back to it with that layout; zero-sized requests get a dangling,
// aligned pointer that is never passed to mimalloc.
unsafe impl Allocator for HugePageAllocator {
    #[inline]
    fn allocate(&self, layout: Layout) -> Result<NonNull<[u8]>, AllocError> {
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
        if layout.size() != 0 {
            // SAFETY: `ptr` was allocated by `MiMalloc` with `layout` (the trait's contract).
            unsafe { MiMalloc.dealloc(ptr.as_ptr(), layout) };
        }
    }

    /// mimalloc's `realloc`, which grows a block in place where it can.
    #[inline]
    unsafe fn grow(
        &self,
        ptr: NonNull<u8>,
        old_layout: Layout,
        new_layout: Layout,
    ) -> Result<NonNull<[u8]>, AllocError> {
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
        // SAFETY: `ptr` is a live block of `old_layout` from `MiMalloc`, and the new size is
        // non-zero and, rounded to the alignment, does not overflow (the caller made
        // `new_layout`).
        let p = unsafe { MiMalloc.realloc(ptr.as_ptr(), old_layout, new_layout.size()) };
        NonNull::new(p)
            .map(|p| NonNull::slice_from_raw_parts(p, new_layout.size()))
            .ok_or(AllocError)
    }
}

/// Asks the kernel to back the whole 2 MiB pages inside `buffer` with transparent huge pages
/// (`madvise(MADV_HUGEPAGE)`): for a large buffer of the process's allocator that will not move,
/// such as the exact centres once their final number is reserved. Call it before the pages are
/// first written, which is when the kernel gives them. A hint only, and nothing off Linux with glibc. (A
/// buffer that glibc later moves with `mremap` is split by the advice, so the move fails and
/// copies it instead, which is slower but correct.)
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

/// A `Vec` in memory from [`HugePageAllocator`].
pub(crate) type HugePageVec<T> = allocator_api2::vec::Vec<T, HugePageAllocator>;

/// An empty [`HugePageVec`].
#[inline]
pub(crate) fn huge_page_vec<T>() -> HugePageVec<T> {
    HugePageVec::new_in(HugePageAllocator)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A value of the alignment of the grid's cell tables.
    #[derive(Clone, Copy, Debug, PartialEq)]
    #[repr(C, align(64))]
    struct Line([u64; 8]);

    #[test]
    fn growth_keeps_the_contents_and_the_alignment() {
        let mut lines: HugePageVec<Line> = huge_page_vec();
        let mut small: HugePageVec<u16> = huge_page_vec();
        for i in 0..20_000u64 {
            lines.push(Line([i; 8]));
            assert_eq!(lines.as_ptr() as usize % 64, 0, "after {i} lines");
            small.insert(small.len() / 2, i as u16);
        }
        assert!(lines.iter().enumerate().all(|(i, l)| *l == Line([i as u64; 8])));
        let mut sorted: Vec<u16> = small.iter().copied().collect();
        sorted.sort_unstable();
        assert!(sorted.iter().enumerate().all(|(i, &v)| v == i as u16));
        // Growing by an eighth, as the blocks' entries do, and from nothing.
        let mut entries: HugePageVec<[u16; 5]> = huge_page_vec();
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
        let mut units: HugePageVec<()> = huge_page_vec();
        units.push(());
        assert_eq!(units.len(), 1);
        let empty: HugePageVec<Line> = HugePageVec::with_capacity_in(0, HugePageAllocator);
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
            assert!(buffer[..len].iter().enumerate().all(|(i, &v)| v == i as u64));
            assert!(buffer[len..].iter().enumerate().all(|(i, &v)| v == i as u64));
        }
    }
}
