use super::block::MAX_DENSE_CELL;
use super::*;

#[test]
fn insertion_and_neighbour_queries() {
    let points = [
        Point::new(0.0, 0.0, 0.0),
        Point::new(2.0, 0.0, 0.0),
        Point::new(-30.0, 5.0, 1.0),
        Point::new(1e6, -1e6, 3.0),
    ];
    let grid = SpatialGrid::from_points(&points);
    assert_eq!(grid.len(), 4);
    assert_eq!(grid.positions_in_order(), points.to_vec());
    for (i, p) in points.iter().enumerate() {
        assert_eq!(grid.nearest_within(*p, 0.5), Some((i as u32, 0.0)));
    }
    let mut found = Vec::new();
    grid.for_each_within(Point::new(1.0, 0.0, 0.0), 1.0, |i, _| found.push(i));
    found.sort();
    assert_eq!(found, vec![0, 1]);
    assert!(grid.any_closer_than(Point::new(1.0, 0.0, 0.0), 1.01));
    assert!(!grid.any_closer_than(Point::new(1.0, 0.0, 0.0), 1.0));
    assert_eq!(
        grid.bounds(),
        Some((Point::new(-30.0, -1e6, 0.0), Point::new(1e6, 5.0, 3.0)))
    );
}

#[test]
fn negative_coordinates_map_to_their_own_cells() {
    assert_eq!(cell_of(Point::new(-0.1, -2.125, -2.2)), [-1, -1, -2]);
    assert_eq!(block_of_cell([-1, -8, -9]), [-1, -1, -2]);
    assert_eq!(local_index([-1, 0, 0]), 7);
}

/// The coarse test never drops a point the exact one keeps: clouds near the origin and
/// as far as 1e12 r0 (where coordinates wrap and blocks alias), with query radii that put
/// points exactly on the sphere, against a scan of every point.
#[test]
fn within_queries_agree_with_a_scan_near_and_far_from_the_origin() {
    use crate::math::random_unit_vector;
    use crate::rng::{event_stream, StreamKind};
    use rand::RngExt;
    for (case, shift) in [0.0, 1e3, 1e6, 3.4e7, 1e9, 1e12].into_iter().enumerate() {
        let mut rng = event_stream(case as u64, StreamKind::Analysis, 7);
        let origin = random_unit_vector(&mut rng) * shift;
        let points: Vec<Point> = (0..400)
            .map(|_| origin + random_unit_vector(&mut rng) * 40.0 * rng.random::<f64>())
            .collect();
        let grid = SpatialGrid::from_points(&points);
        assert_eq!(grid.positions(), &points[..]);
        for k in 0..200 {
            let center = points[k % points.len()]
                + random_unit_vector(&mut rng) * rng.random_range(0.0..3.0);
            // Every fourth query puts a point exactly on the boundary.
            let radius = if k % 4 == 0 {
                (points[(k * 7) % points.len()] - center).length()
            } else {
                rng.random_range(0.0..6.0)
            };
            let mut found = Vec::new();
            grid.for_each_within(center, radius, |i, p| {
                assert_eq!(p, points[i as usize]);
                found.push(i);
            });
            found.sort_unstable();
            let expected: Vec<u32> = (0..points.len() as u32)
                .filter(|&i| (points[i as usize] - center).length_squared() <= radius * radius)
                .collect();
            assert_eq!(found, expected, "shift {shift}, query {k}");
        }
    }
}

#[test]
fn positions_come_back_in_insertion_order_without_a_copy() {
    let points = [Point::new(3.0, 1.0, -2.0), Point::new(-40.0, 0.5, 9.0)];
    let grid = SpatialGrid::from_points(&points);
    let before = grid.positions().as_ptr();
    let positions = grid.into_positions();
    assert_eq!(positions, points.to_vec());
    assert_eq!(positions.as_ptr(), before);
}

#[test]
fn a_full_block_is_an_error_not_an_overflow() {
    // Every point in one cell: a block holds at most `u16::MAX` entries (its cell table is
    // of `u16`).
    let mut grid = SpatialGrid::new_compact();
    let p = Point::new(1.0, 1.0, 1.0);
    for i in 0..u16::MAX as u32 {
        assert_eq!(grid.try_insert(p), Ok(i));
    }
    assert_eq!(grid.try_insert(p), Err(GridFull));
    // Other blocks still take points, and queries see every point stored.
    let q = p + Point::new(0.0, 0.0, 3.0 * BLOCK_SIZE);
    assert_eq!(grid.try_insert(q), Ok(u16::MAX as u32));
    let mut count = 0;
    grid.for_each_within(p, 0.1, |_, _| count += 1);
    assert_eq!(count, u16::MAX as usize);
    assert_eq!(grid.nearest_within(q, 0.1), Some((u16::MAX as u32, 0.0)));
}

/// A cell of a dense block that receives more monomers than the dense layout counts per
/// cell (heavily overlapping input) moves its block to the sparse layout for good, and a sparse
/// block with such a cell stays sparse. Queries and casts see every point before and after:
/// in a compact grid (dense from the first monomer) and in a default one (dense from 64, so
/// the conversion carries cells of several monomers).
#[test]
fn a_crowded_cell_moves_its_block_to_the_sparse_layout() {
    use crate::math::random_unit_vector;
    use crate::query::{sphere_cast, sphere_cast_brute_force};
    use crate::rng::{event_stream, StreamKind};
    use rand::RngExt;
    let crowd = Point::new(5.3, 6.1, 7.2);
    let crowd_block = block_of_cell(cell_of(crowd));
    // (grid, one point in `every` goes to the crowded cell, points, when the block is dense)
    let cases = [
        (
            SpatialGrid::new_compact(),
            2,
            60,
            0..2 * MAX_DENSE_CELL as u32,
        ),
        (
            SpatialGrid::new(),
            8,
            200,
            DENSE_FROM as u32 - 1..8 * MAX_DENSE_CELL as u32,
        ),
    ];
    for (case, (mut grid, every, n, dense_while)) in cases.into_iter().enumerate() {
        let mut rng = event_stream(3 + case as u64, StreamKind::Analysis, 11);
        let mut points = Vec::new();
        for k in 0..n {
            let p = if k % every == 0 {
                crowd + random_unit_vector(&mut rng) * 0.05
            } else {
                // Anywhere in the block but the crowded cell.
                loop {
                    let p = Point::new(
                        rng.random_range(0.0..BLOCK_SIZE),
                        rng.random_range(0.0..BLOCK_SIZE),
                        rng.random_range(0.0..BLOCK_SIZE),
                    );
                    if cell_of(p) != cell_of(crowd) {
                        break p;
                    }
                }
            };
            assert_eq!(grid.try_insert(p), Ok(k));
            points.push(p);
            let dense = grid.block_storage(crowd_block) & DENSE_FLAG != 0;
            assert_eq!(
                dense,
                dense_while.contains(&k),
                "case {case}, after point {k}"
            );
            for _ in 0..20 {
                let center = crowd + random_unit_vector(&mut rng) * rng.random_range(0.0..10.0);
                let radius = rng.random_range(0.0..6.0);
                let mut found = Vec::new();
                grid.for_each_within(center, radius, |i, _| found.push(i));
                found.sort_unstable();
                let expected: Vec<u32> = (0..points.len() as u32)
                    .filter(|&i| (points[i as usize] - center).length_squared() <= radius * radius)
                    .collect();
                assert_eq!(found, expected);
                let direction = random_unit_vector(&mut rng);
                let origin = center - direction * 30.0;
                let cast = sphere_cast(&grid, origin, direction, 100.0);
                let brute = sphere_cast_brute_force(&points, origin, direction, 100.0);
                assert_eq!(cast.map(|h| h.target), brute.map(|h| h.target));
            }
        }
    }
}

/// `reserve` makes room for the exact centres a run will add (so a copying allocator never
/// holds two arrays at once), and a room that cannot be granted is only a hint refused.
#[test]
fn reserve_makes_room_for_the_centres_to_come() {
    let mut grid = SpatialGrid::new_compact();
    let empty = grid.memory_bytes();
    grid.reserve(100_000);
    let room = 100_000 * std::mem::size_of::<Point>();
    assert!(grid.memory_bytes() >= empty + room, "no room was made");
    let start = grid.positions().as_ptr();
    for i in 0..100_000 {
        grid.insert(Point::new(
            2.0 * (i % 50) as Real,
            2.0 * (i / 50 % 50) as Real,
            2.0 * (i / 2500) as Real,
        ));
    }
    assert_eq!(grid.positions().as_ptr(), start, "the array moved");
    grid.reserve(usize::MAX);
    assert_eq!(grid.len(), 100_000);
}

/// A grid told to expect `HUGE_PAGES_FROM` points takes new block storage from the huge-page
/// allocator, keeps what it stored before where it was, and answers queries as a grid that
/// never switched does; a grid that expects fewer stays on the process's allocator.
#[test]
fn a_large_reservation_moves_new_storage_to_huge_pages() {
    use super::huge_pages::GridAllocator;
    let point = |i: usize| {
        Point::new(
            2.0 * (i % 40) as Real,
            2.0 * (i / 40 % 40) as Real,
            2.0 * (i / 1600) as Real,
        )
    };
    let mut small = SpatialGrid::new_compact();
    small.reserve(HUGE_PAGES_FROM - 1);
    small.insert(point(0));
    assert_eq!(small.allocator, GridAllocator::Process);
    assert_eq!(*small.dense[0].entries.allocator(), GridAllocator::Process);

    let mut switched = SpatialGrid::new_compact();
    let mut plain = SpatialGrid::new_compact();
    for i in 0..3000 {
        switched.insert(point(i));
        plain.insert(point(i));
    }
    let before = switched.dense.len();
    switched.reserve(HUGE_PAGES_FROM);
    assert_eq!(switched.allocator, GridAllocator::HugePages);
    for i in 3000..20_000 {
        switched.insert(point(i));
        plain.insert(point(i));
    }
    let allocators: Vec<_> = (0..switched.dense.len())
        .map(|d| *switched.dense[d].entries.allocator())
        .collect();
    assert!(allocators[..before]
        .iter()
        .all(|&a| a == GridAllocator::Process));
    assert!(allocators[before..]
        .iter()
        .all(|&a| a == GridAllocator::HugePages));
    assert!(allocators.len() > before);
    assert_eq!(switched.positions(), plain.positions());
    let mut rng = crate::rng::event_stream(5, crate::rng::StreamKind::Analysis, 0);
    for _ in 0..2000 {
        use rand::RngExt;
        let q = Point::new(
            rng.random_range(-3.0..83.0),
            rng.random_range(-3.0..83.0),
            rng.random_range(-3.0..27.0),
        );
        assert_eq!(
            switched.nearest_within(q, 3.0),
            plain.nearest_within(q, 3.0)
        );
        let mut a = Vec::new();
        let mut b = Vec::new();
        switched.for_each_within(q, 4.5, |i, _| a.push(i));
        plain.for_each_within(q, 4.5, |i, _| b.push(i));
        assert_eq!(a, b);
        let direction = crate::math::Vector::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(0.1..1.0),
        )
        .normalize();
        let origin = q - direction * 40.0;
        let hit = crate::query::sphere_cast(&switched, origin, direction, 100.0);
        assert_eq!(
            hit,
            crate::query::sphere_cast(&plain, origin, direction, 100.0)
        );
    }
    let copy = switched.clone();
    assert_eq!(copy.positions(), plain.positions());
}
