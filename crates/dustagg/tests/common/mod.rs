//! Helpers shared by the integration tests: statistics of the release-mode physics tests,
//! synthetic aggregates for the analysis tests, and runs that keep snapshots. Each test binary
//! uses only some of them.
#![allow(dead_code)]

pub mod checkpoints;
pub mod shapes;

#[allow(unused_imports)]
pub use shapes::*;

/// Mean and standard error of the mean (sample variance with `n - 1`; a single value has
/// error 0).
pub fn mean_and_error(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let variance = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    (mean, (variance / n).sqrt())
}

/// Least-squares line `y = intercept + slope x` through `points`: `(slope, intercept)`. The
/// fractal-law fits of the tests (`ln N = ln k_f + D_f ln R_g`) all use it.
pub fn least_squares_line(points: &[(f64, f64)]) -> (f64, f64) {
    let m = points.len() as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (mx, my) = (sx / m, sy / m);
    let sxx: f64 = points.iter().map(|(x, _)| (x - mx).powi(2)).sum();
    let sxy: f64 = points.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
    let slope = sxy / sxx;
    (slope, my - slope * mx)
}
