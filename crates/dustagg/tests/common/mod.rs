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
