//! `SphereGrid`: a hash grid over spheres of unequal radii (polydisperse monomers), the index
//! behind the contact search of tunable polydisperse growth and the contact check of files
//! with radii. Cells are `2 a_max` on a side (plus a small margin), so every sphere touching or
//! overlapping a sphere of radius up to `a_max` has its centre in the query's cell or one of
//! its 26 neighbours. [`crate::grid::SpatialGrid`] stays the index of equal unit spheres; this
//! one is simpler (a map from cell to indices) because polydisperse aggregates are grown only
//! by the tunable engine, which places each monomer once.

use crate::math::{floor_to_i64, Point, Real};
use std::collections::HashMap;

/// A hash grid of spheres with their radii.
#[derive(Clone, Debug)]
pub struct SphereGrid {
    cell: Real,
    cells: HashMap<[i64; 3], Vec<u32>>,
    centres: Vec<Point>,
    radii: Vec<Real>,
}

impl SphereGrid {
    /// Gaps up to this (in the radii's unit) beyond contact are still found by
    /// [`Self::for_each_near`].
    pub const MARGIN: Real = 0.01;

    /// An empty grid for spheres of radius at most `max_radius` (finite, > 0).
    pub fn new(max_radius: Real) -> Self {
        Self {
            cell: 2.0 * max_radius * (1.0 + 1e-6) + Self::MARGIN,
            cells: HashMap::new(),
            centres: Vec::new(),
            radii: Vec::new(),
        }
    }

    /// A grid holding `centres` with `radii` (equal lengths, radii finite and > 0).
    pub fn from_spheres(centres: &[Point], radii: &[Real]) -> Self {
        let max = radii.iter().copied().fold(0.0, Real::max).max(1e-12);
        let mut grid = Self::new(max);
        for (c, r) in centres.iter().zip(radii) {
            grid.insert(*c, *r);
        }
        grid
    }

    fn key(&self, p: Point) -> [i64; 3] {
        [
            floor_to_i64(p.x / self.cell),
            floor_to_i64(p.y / self.cell),
            floor_to_i64(p.z / self.cell),
        ]
    }

    /// Adds a sphere (its radius at most the grid's `max_radius`); returns its index.
    pub fn insert(&mut self, centre: Point, radius: Real) -> u32 {
        let index = self.centres.len() as u32;
        let key = self.key(centre);
        self.cells.entry(key).or_default().push(index);
        self.centres.push(centre);
        self.radii.push(radius);
        index
    }

    /// Number of spheres held.
    pub fn len(&self) -> usize {
        self.centres.len()
    }

    /// Whether the grid is empty.
    pub fn is_empty(&self) -> bool {
        self.centres.is_empty()
    }

    /// Calls `visit(index, centre, radius)` for every sphere whose centre may lie within
    /// `2 a_max + MARGIN` of `centre` (a superset: the caller tests the distance), so every
    /// sphere within [`Self::MARGIN`] of touching a query sphere of radius at most `a_max`.
    pub fn for_each_near(&self, centre: Point, mut visit: impl FnMut(u32, Point, Real)) {
        let [x, y, z] = self.key(centre);
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    if let Some(list) = self.cells.get(&[x + dx, y + dy, z + dz]) {
                        for &j in list {
                            visit(j, self.centres[j as usize], self.radii[j as usize]);
                        }
                    }
                }
            }
        }
    }

    /// Whether a sphere of `radius` at `centre` would come closer than `radius + a_j - slack`
    /// to any sphere `j` held (an overlap beyond `slack`).
    pub fn overlaps(&self, centre: Point, radius: Real, slack: Real) -> bool {
        let mut hit = false;
        self.for_each_near(centre, |_, c, r| {
            if !hit {
                let limit = radius + r - slack;
                hit = (c - centre).length_squared() < limit * limit;
            }
        });
        hit
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_overlaps_of_unequal_spheres_only() {
        let mut grid = SphereGrid::new(2.0);
        grid.insert(Point::ZERO, 2.0);
        grid.insert(Point::new(10.0, 0.0, 0.0), 0.5);
        // Touching the big one (distance 2 + 0.5) is not an overlap; 1e-3 closer is.
        assert!(!grid.overlaps(Point::new(2.5, 0.0, 0.0), 0.5, 1e-9));
        assert!(grid.overlaps(Point::new(2.499, 0.0, 0.0), 0.5, 1e-9));
        assert!(grid.overlaps(Point::new(9.2, 0.0, 0.0), 0.5, 1e-9));
        assert!(!grid.overlaps(Point::new(6.0, 0.0, 0.0), 1.0, 1e-9));
        assert_eq!(grid.len(), 2);
    }
}
