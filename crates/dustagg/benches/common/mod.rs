//! Helpers shared by the benchmarks.

use dustagg::growth::Progress;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::Instant;

/// Records when each tenth of the monomers was placed: `(monomers placed, seconds)`.
pub struct Tenths {
    pub start: Instant,
    total: AtomicU64,
    done: AtomicU64,
    marks: Mutex<Vec<(u64, f64)>>,
}

impl Tenths {
    /// Starts the clock.
    pub fn new() -> Self {
        Self {
            start: Instant::now(),
            total: AtomicU64::new(0),
            done: AtomicU64::new(0),
            marks: Mutex::new(Vec::new()),
        }
    }

    /// The marks so far.
    pub fn marks(&self) -> Vec<(u64, f64)> {
        self.marks.lock().expect("no panics while locked").clone()
    }
}

impl Progress for Tenths {
    fn start(&self, total: u64, done: u64) {
        self.total.store(total, Ordering::Relaxed);
        self.done.store(done, Ordering::Relaxed);
    }

    fn advance(&self, amount: u64) {
        let total = self.total.load(Ordering::Relaxed).max(1);
        let before = self.done.fetch_add(amount, Ordering::Relaxed);
        let after = before + amount;
        if (before * 10 / total) != (after * 10 / total) {
            let mut marks = self.marks.lock().expect("no panics while locked");
            marks.push((after, self.start.elapsed().as_secs_f64()));
        }
    }
}
