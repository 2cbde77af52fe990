//! Synthetic aggregates for the analysis tests.

use dustagg::math::Point;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// Simple-cubic lattice of touching unit spheres (spacing 2) inside a ball of `radius` about
/// the origin, sorted by distance from the origin (an "onion" growth order).
pub fn lattice_ball(radius: f64) -> Vec<Point> {
    let k = (radius / 2.0).ceil() as i64;
    let mut p = Vec::new();
    for i in -k..=k {
        for j in -k..=k {
            for l in -k..=k {
                let q = Point::new(i as f64, j as f64, l as f64) * 2.0;
                if q.length() <= radius {
                    p.push(q);
                }
            }
        }
    }
    p.sort_by(|a, b| a.length().total_cmp(&b.length()));
    p
}

/// A straight chain of `n` touching monomers along x.
pub fn chain(n: usize) -> Vec<Point> {
    (0..n).map(|i| Point::X * (2 * i) as f64).collect()
}

/// `n` points uniform in a ball of `radius` (overlaps allowed: a stand-in for a large
/// aggregate in the speed measurements and volume bookkeeping tests).
pub fn random_ball(n: usize, radius: f64, seed: u64) -> Vec<Point> {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let mut p = Vec::with_capacity(n);
    while p.len() < n {
        let q = Point::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        if q.length_squared() <= 1.0 {
            p.push(q * radius);
        }
    }
    p
}

/// A random walk of touching monomers (a loose, fractal-like cluster; overlaps allowed).
pub fn random_walk(n: usize, seed: u64) -> Vec<Point> {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let mut p = vec![Point::ZERO];
    while p.len() < n {
        let z: f64 = rng.random_range(-1.0..1.0);
        let a: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        let s = (1.0 - z * z).sqrt();
        let last = p[p.len() - 1];
        p.push(last + 2.0 * Point::new(s * a.cos(), s * a.sin(), z));
    }
    p
}

/// An exact "CCA-like" hierarchy: level j+1 is two translated copies of level j, placed so that
/// `r_g` grows by `2^(1/df)` per level from level 1 (a dimer, `r_g = 1`). Every block of `2^j`
/// contiguous monomers is a level-j cluster, as in a CCA file.
pub fn exact_hierarchy(levels: u32, df: f64, seed: u64) -> Vec<Point> {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let mut p = vec![Point::ZERO, Point::X * 2.0];
    let mut rg = 1.0f64;
    for _ in 1..levels {
        let s = 2.0 * rg * (2f64.powf(2.0 / df) - 1.0).sqrt();
        let z: f64 = rng.random_range(-1.0..1.0);
        let a: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        let r = (1.0 - z * z).sqrt();
        let shift = Point::new(r * a.cos(), r * a.sin(), z) * s;
        let copy: Vec<Point> = p.iter().map(|q| *q + shift).collect();
        p.extend(copy);
        rg *= 2f64.powf(1.0 / df);
    }
    p
}
