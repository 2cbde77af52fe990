//! The bodies that arrive in sequential growth: a [`Projectile`] (monomer centres about its
//! centre of mass) and a [`ProjectileSource`], which supplies projectile `index` of a run;
//! [`Monomers`] is the source of PCA. Sources that build aggregates live with the hierarchical
//! driver, above the engines.

use crate::aggregate::max_center_distance;
use crate::math::{Point, Real};

/// One projectile: monomer centres about its centre of mass, and the largest centre distance.
#[derive(Clone, Debug, PartialEq)]
pub struct Projectile {
    /// Monomer centres, centre of mass at the origin.
    pub members: Vec<Point>,
    /// Largest distance of a centre from the centre of mass.
    pub radius: Real,
}

impl Projectile {
    /// A projectile from monomer centres (moved so that the centre of mass is at the origin).
    pub fn new(mut members: Vec<Point>) -> Self {
        let com = crate::aggregate::center_of_mass(&members);
        members.iter_mut().for_each(|p| *p -= com);
        let radius = max_center_distance(&members, Point::ZERO);
        Self { members, radius }
    }
}

/// Supplies projectile `index` of a run: the same index always gives the same projectile.
pub trait ProjectileSource: Send + Sync {
    /// Number of monomers of every projectile.
    fn size(&self) -> usize;
    /// Projectile `index` (event `index` of the run adds it).
    fn projectile(&self, index: u64) -> Projectile;
}

/// Single monomers: PCA.
pub struct Monomers;

impl ProjectileSource for Monomers {
    fn size(&self) -> usize {
        1
    }

    fn projectile(&self, _index: u64) -> Projectile {
        Projectile {
            members: vec![Point::ZERO],
            radius: 0.0,
        }
    }
}
