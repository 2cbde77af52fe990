//! Random streams: every random draw of growth event `k` comes from its own stream, seeded by
//! `(seed, kind, k)`, so results never depend on the order in which events run, on the thread
//! count, or on a resume.

use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

/// The random number generator of one event.
pub type EventRng = Xoshiro256PlusPlus;

/// Which family of events a stream belongs to, so that streams of different purposes never
/// coincide for the same seed and index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u64)]
pub enum StreamKind {
    /// Addition of one monomer in particle-cluster aggregation.
    PcaMonomer = 1,
    /// One cluster-cluster collision (index enumerates collisions level by level).
    CcaCollision = 2,
    /// One collision of hierarchical growth.
    HierarchicalCollision = 3,
    /// The construction of one projectile of hierarchical growth.
    Projectile = 4,
    /// Analysis draws (random orientations and the like).
    Analysis = 5,
    /// The placement of one monomer of tunable aggregation.
    Tunable = 6,
    /// The radius of one monomer of polydisperse tunable aggregation.
    TunableRadius = 7,
    /// The placement of one monomer of a subcluster of cluster-cluster tunable aggregation
    /// (index: the monomer's index in the run).
    TunableSubcluster = 8,
    /// One join of cluster-cluster tunable aggregation (index enumerates joins level by level).
    TunableJoin = 9,
}

/// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective mixer of 64-bit words.
fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The stream of event `index` of family `kind` for the run seeded with `seed`.
pub fn event_stream(seed: u64, kind: StreamKind, index: u64) -> EventRng {
    Xoshiro256PlusPlus::seed_from_u64(derived_seed(seed, kind, index))
}

/// A seed for a whole sub-run (such as building projectile `index`), derived from the run's
/// seed so that sub-runs are independent of each other and of the run's own events.
pub fn derived_seed(seed: u64, kind: StreamKind, index: u64) -> u64 {
    splitmix64(splitmix64(splitmix64(seed) ^ kind as u64) ^ index)
}

/// The stream of trajectory `trajectory` of the event whose seed is `event_seed` (from
/// [`derived_seed`]): events whose trajectories are tried in parallel draw each trajectory
/// from its own stream, so the first hit does not depend on how many are tried at once.
pub fn trajectory_stream(event_seed: u64, trajectory: u64) -> EventRng {
    Xoshiro256PlusPlus::seed_from_u64(splitmix64(event_seed ^ splitmix64(trajectory)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let a = event_stream(7, StreamKind::PcaMonomer, 3).next_u64();
        assert_eq!(a, event_stream(7, StreamKind::PcaMonomer, 3).next_u64());
        assert_ne!(a, event_stream(7, StreamKind::PcaMonomer, 4).next_u64());
        assert_ne!(a, event_stream(8, StreamKind::PcaMonomer, 3).next_u64());
        assert_ne!(a, event_stream(7, StreamKind::CcaCollision, 3).next_u64());
    }
}
