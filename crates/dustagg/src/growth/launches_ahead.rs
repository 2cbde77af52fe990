//! First launches of the next batch's ballistic monomers, drawn while the commit of a batch
//! runs.
//!
//! During the serial commit of a batch (`growth::sequential`) the other workers make the
//! verdicts and then have nothing to do: the next batch's casts need the grid as the commit
//! leaves it. A monomer's first launch (its direction and a point of the unit disk, from its
//! event's stream) needs neither the grid nor the launch sphere, so those workers draw the
//! first launches of the events that the next batch is expected to hold, and the casts start
//! from them. A launch depends on its event alone, so it is the same whoever draws it and
//! whenever; an event left undrawn, or outside the range (a batch that stopped early),
//! draws its own as before.

use crate::math::LaunchDraw;
use crate::rng::{event_stream, EventRng, StreamKind};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::OnceLock;

/// An event's first launch and its stream after it.
pub(crate) type FirstLaunch = (EventRng, LaunchDraw);

/// First launches of events `first..first + len`, drawn by whichever worker claims each.
pub(crate) struct LaunchesAhead {
    seed: u64,
    kind: StreamKind,
    first: u64,
    slots: Vec<OnceLock<FirstLaunch>>,
    /// The first slot nobody has claimed.
    next: AtomicUsize,
}

impl LaunchesAhead {
    pub(crate) fn new(seed: u64, kind: StreamKind, first: u64, len: usize) -> Self {
        Self {
            seed,
            kind,
            first,
            slots: (0..len).map(|_| OnceLock::new()).collect(),
            next: AtomicUsize::new(0),
        }
    }

    /// Draws unclaimed launches in order until none is left or `go_on` is cleared.
    pub(crate) fn fill(&self, go_on: &AtomicBool) {
        while go_on.load(Ordering::Relaxed) {
            let k = self.next.fetch_add(1, Ordering::Relaxed);
            let Some(slot) = self.slots.get(k) else {
                return;
            };
            let mut rng = event_stream(self.seed, self.kind, self.first + k as u64);
            let launch = LaunchDraw::draw(&mut rng);
            // Only the claimant sets a slot.
            let _ = slot.set((rng, launch));
        }
    }

    /// Event `event`'s first launch, if it was drawn.
    pub(crate) fn get(&self, event: u64) -> Option<FirstLaunch> {
        let k = usize::try_from(event.checked_sub(self.first)?).ok()?;
        self.slots.get(k)?.get().cloned()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{launch_offset, random_unit_vector};
    use rand::Rng;

    /// A launch drawn ahead, scaled later, has the bits of one drawn in place, and leaves the
    /// stream where drawing in place leaves it; events outside the range or not drawn have
    /// none.
    #[test]
    fn a_launch_drawn_ahead_is_the_one_drawn_in_place() {
        let ahead = LaunchesAhead::new(5, StreamKind::PcaMonomer, 100, 40);
        let go_on = AtomicBool::new(true);
        std::thread::scope(|s| {
            s.spawn(|| ahead.fill(&go_on));
            ahead.fill(&go_on);
        });
        for event in 100..140 {
            let (mut drawn_rng, launch) = ahead.get(event).expect("drawn");
            let mut rng = event_stream(5, StreamKind::PcaMonomer, event);
            let direction = random_unit_vector(&mut rng);
            let offset = launch_offset(&mut rng, direction, 37.25, 40.5);
            assert_eq!(launch.direction.to_array(), direction.to_array());
            assert_eq!(launch.offset(37.25, 40.5).to_array(), offset.to_array());
            assert_eq!(drawn_rng.next_u64(), rng.next_u64());
        }
        assert!(ahead.get(99).is_none() && ahead.get(140).is_none());
        let stopped = LaunchesAhead::new(5, StreamKind::PcaMonomer, 0, 8);
        stopped.fill(&AtomicBool::new(false));
        assert!((0..8).all(|e| stopped.get(e).is_none()));
    }
}
