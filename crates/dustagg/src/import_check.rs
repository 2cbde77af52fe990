//! The check of an aggregate made elsewhere: an imported file may be sintered (overlapping
//! monomers), hold loose parts, or have been rounded when printed. dustagg's own aggregates are
//! exact hit-and-stick bodies (touching pairs at 2 r0, one connected body); this says how far an
//! imported one is from that, and which measures of `analyze` rely on it.

use crate::contact::sphere_contact_graph;
use crate::grid::{GridFull, SpatialGrid};
use crate::math::{Point, Real, CONTACT_DISTANCE};
use rayon::prelude::*;
use serde::Serialize;

/// Tolerance of the check, in r0: pairs within `2 +- IMPORT_TOLERANCE` touch. Printed files
/// carry a few significant digits (AggScatVIR's hold about six), so exact contacts come back
/// within about 1e-5 r0; 1e-3 leaves room for coarser files.
pub const IMPORT_TOLERANCE: Real = 1e-3;

/// Measures of `dustagg analyze` that count every monomer's full volume `4 pi r0^3 / 3`, and so
/// assume non-overlapping spheres: with overlaps they overstate the filling factor.
pub const ASSUME_NON_OVERLAPPING: &[&str] = &[
    "phi_out",
    "phi_c",
    "phi_core",
    "profile (density profile)",
    "r_tr_over_r_out, v_tr_over_v (transition layer, from the profile)",
];

/// How an imported aggregate departs from an exact hit-and-stick body.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ImportCheck {
    /// Pairs whose centres are closer than `2 - tolerance` (overlapping monomers).
    pub overlapping_pairs: usize,
    /// Largest overlap `2 - d_min` in r0 (0 when none).
    pub deepest_overlap: Real,
    /// Pairs at `2 +- tolerance` (touching).
    pub touching_pairs: usize,
    /// Connected parts, counting overlapping and touching pairs as joined.
    pub components: usize,
    /// Monomers that touch no other.
    pub isolated: usize,
    /// The tolerance used, in r0.
    pub tolerance: Real,
}

impl ImportCheck {
    /// Whether the aggregate is one body of non-overlapping, touching spheres.
    pub fn is_clean(&self, n: usize) -> bool {
        self.overlapping_pairs == 0 && self.components == 1.min(n)
    }
}

/// Checks unit spheres at `positions` for overlaps and disconnected parts. Fails only for input
/// so heavily overlapping that it cannot be indexed.
pub fn check_import(positions: &[Point], tolerance: Real) -> Result<ImportCheck, GridFull> {
    check_import_spheres(positions, None, tolerance)
}

/// [`check_import`] for spheres of radii `radii` (`None`: unit spheres): pairs with a gap
/// `d_ij - a_i - a_j` below `-tolerance` overlap, within `+- tolerance` touch.
pub fn check_import_spheres(
    positions: &[Point],
    radii: Option<&[Real]>,
    tolerance: Real,
) -> Result<ImportCheck, GridFull> {
    let mut check = ImportCheck {
        overlapping_pairs: 0,
        deepest_overlap: 0.0,
        touching_pairs: 0,
        components: 0,
        isolated: 0,
        tolerance,
    };
    let (isolated, components) = sphere_contact_graph(positions, radii, tolerance, |gap| {
        if gap < -tolerance {
            check.overlapping_pairs += 1;
            check.deepest_overlap = check.deepest_overlap.max(-gap);
        } else {
            check.touching_pairs += 1;
        }
    })?;
    check.isolated = isolated;
    check.components = components;
    Ok(check)
}

/// Contacts of each monomer of radii `radii` (`None`: unit spheres, [`contact_counts`]): how
/// many others lie within `a_i + a_j + tolerance`, overlapping ones included.
pub fn sphere_contact_counts(
    positions: &[Point],
    radii: Option<&[Real]>,
    tolerance: Real,
) -> Result<Vec<u32>, GridFull> {
    let Some(radii) = radii else {
        return contact_counts(positions, tolerance);
    };
    let grid = crate::sphere_grid::SphereGrid::from_spheres(positions, radii);
    Ok(positions
        .par_iter()
        .zip(radii)
        .enumerate()
        .map(|(i, (p, a))| {
            let mut count = 0;
            grid.for_each_near(*p, |j, q, b| {
                count += u32::from(j as usize != i && (q - *p).length() < a + b + tolerance);
            });
            count
        })
        .collect())
}

/// Contacts of each monomer: how many others lie within `2 + tolerance` (overlapping ones
/// included). Fails only for input so heavily overlapping that it cannot be indexed.
pub fn contact_counts(positions: &[Point], tolerance: Real) -> Result<Vec<u32>, GridFull> {
    let grid = SpatialGrid::try_from_points(positions)?;
    // Counted in the grid's spatial order, so that each query reads memory that the one
    // before it brought into cache; a count does not depend on the order.
    let order = grid.indices_in_spatial_order();
    let counted: Vec<u32> = order
        .par_iter()
        .map(|&i| {
            let mut count = 0;
            grid.for_each_within(grid.position(i), CONTACT_DISTANCE + tolerance, |j, _| {
                count += u32::from(j != i);
            });
            count
        })
        .collect();
    let mut counts = vec![0; positions.len()];
    for (&i, count) in order.iter().zip(counted) {
        counts[i as usize] = count;
    }
    Ok(counts)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_overlaps_and_loose_parts() {
        let chain = [
            Point::ZERO,
            Point::new(2.0, 0.0, 0.0),
            Point::new(3.5, 0.0, 0.0),  // overlaps the second by 0.5
            Point::new(20.0, 0.0, 0.0), // a loose monomer
        ];
        let check = check_import(&chain, IMPORT_TOLERANCE).unwrap();
        assert_eq!(check.overlapping_pairs, 1);
        assert!((check.deepest_overlap - 0.5).abs() < 1e-12);
        assert_eq!(check.touching_pairs, 1);
        assert_eq!(check.components, 2);
        assert_eq!(check.isolated, 1);
        assert!(!check.is_clean(chain.len()));
        assert_eq!(
            contact_counts(&chain, IMPORT_TOLERANCE).unwrap(),
            vec![1, 2, 1, 0]
        );
    }

    #[test]
    fn unequal_spheres_touch_at_the_sum_of_their_radii() {
        let chain = [
            Point::ZERO,
            Point::new(3.0, 0.0, 0.0),  // radius 2 touching radius 1
            Point::new(5.5, 0.0, 0.0),  // radius 1 overlapping the second by 0.5
            Point::new(30.0, 0.0, 0.0), // loose
        ];
        let radii = [1.0, 2.0, 1.0, 0.5];
        let check = check_import_spheres(&chain, Some(&radii), IMPORT_TOLERANCE).unwrap();
        assert_eq!(check.overlapping_pairs, 1);
        assert!((check.deepest_overlap - 0.5).abs() < 1e-12);
        assert_eq!(check.touching_pairs, 1);
        assert_eq!((check.components, check.isolated), (2, 1));
        assert_eq!(
            sphere_contact_counts(&chain, Some(&radii), IMPORT_TOLERANCE).unwrap(),
            vec![1, 2, 1, 0]
        );
        let exact =
            crate::contact::check_sphere_contacts(&chain[..2], Some(&radii[..2]), 1e-9).unwrap();
        assert!(exact.is_valid(2, 1e-9), "{exact:?}");
        assert_eq!(
            check_import_spheres(&chain, None, IMPORT_TOLERANCE).unwrap(),
            check_import(&chain, IMPORT_TOLERANCE).unwrap()
        );
    }

    #[test]
    fn a_touching_pair_within_print_precision_is_clean() {
        let pair = [Point::ZERO, Point::new(2.0 - 1e-6, 0.0, 0.0)];
        let check = check_import(&pair, IMPORT_TOLERANCE).unwrap();
        assert!(check.is_clean(2), "{check:?}");
        assert_eq!(check.touching_pairs, 1);
    }
}
