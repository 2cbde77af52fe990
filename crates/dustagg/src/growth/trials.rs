//! Parallel search for the first successful trial of a sequence, with a result that does not
//! depend on the thread count.

use rayon::prelude::*;

/// Tries `attempt(0)`, `attempt(1)`, ... until one succeeds, `width` at a time in parallel, and
/// returns the lowest successful attempt's index and result: the same for every `width`, so
/// trajectories that are each drawn from their own stream can be searched on all cores.
pub(crate) fn first_success<T: Send>(
    width: usize,
    attempt: impl Fn(u64) -> Option<T> + Sync,
) -> (u64, T) {
    let width = width.max(1) as u64;
    let mut first = 0;
    loop {
        let found = if width == 1 {
            attempt(first).map(|t| (first, t))
        } else {
            (first..first + width)
                .into_par_iter()
                .filter_map(|k| attempt(k).map(|t| (k, t)))
                .find_first(|_| true)
        };
        if let Some(found) = found {
            return found;
        }
        first += width;
    }
}
