//! The process's allocator, set up for runs that build and free buffers of tens of MB.
//!
//! A collision's grid and distance bound (tens of MB each at 10^6 monomers) are freed when it
//! ends. With glibc's default, the first such frees raise its mmap threshold (up to 32 MiB),
//! and later buffers of that size stay in its heaps once freed, fragmenting them: DLCA of 2^20
//! peaked 20-25 MiB higher. A fixed threshold maps every block of [`MMAP_THRESHOLD_BYTES`] or
//! more on its own and returns it when freed (BPCA of 10^7 makes as many page faults either
//! way). The `dustagg` command and the benchmarks call [`return_large_blocks_when_freed`];
//! a program using the library chooses for itself.
//!
//! Whatever the process's allocator, a grid that expects 2^22 points or more takes its block
//! storage from mimalloc, for its transparent huge pages (module `grid::huge_pages`). Built
//! with their `mimalloc` features, the command and the benchmarks run wholly on mimalloc
//! instead, which makes small or Brownian runs larger (docs/performance.md, "Huge pages
//! through the allocator"). The library never sets the process's allocator.

/// Blocks of this size and more are mapped on their own.
pub const MMAP_THRESHOLD_BYTES: i32 = 1 << 20;

/// Fixes glibc's mmap threshold at [`MMAP_THRESHOLD_BYTES`] (module docs); nothing on other
/// allocators. Call it at start, before any thread runs.
pub fn return_large_blocks_when_freed() {
    // SAFETY: `mallopt` only sets a parameter of glibc's allocator.
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES);
    }
}
