//! Helpers shared by the integration tests of `dustagg-paper`: a reporter that records what a
//! reproduction tells it, and options for a reproduction at the test size in a folder.
#![allow(dead_code)]

use dustagg_paper::{Message, Options, Reporter, Scale};
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

/// Final masses of Table `agg-mass` divided by this: every run of the table in about a second.
pub const TEST_DIVISOR: u64 = 2000;

/// Options for the test size into `folder`, on two threads.
pub fn test_options(folder: &Path) -> Options {
    Options {
        threads: Some(2),
        ..Options::new(Scale::Divided(TEST_DIVISOR), folder)
    }
}

/// Records the total, the monomers advanced and every message.
#[derive(Default)]
pub struct Recorder {
    pub total: AtomicU64,
    pub advanced: AtomicU64,
    pub messages: Mutex<Vec<Message>>,
}

impl Reporter for Recorder {
    fn start(&self, total_monomers: u64) {
        self.total.store(total_monomers, Ordering::Relaxed);
    }

    fn advance(&self, monomers: u64) {
        self.advanced.fetch_add(monomers, Ordering::Relaxed);
    }

    fn message(&self, message: &Message) {
        self.messages.lock().unwrap().push(message.clone());
    }
}

impl Recorder {
    /// The messages received so far.
    pub fn messages(&self) -> Vec<Message> {
        self.messages.lock().unwrap().clone()
    }
}
