//! Shared helpers for the mapping tests: the chi-square uniformity test over the
//! Basu–Owen cells and a seeded random source. Nothing here calls the mapping under
//! test; the cell of a point is found with `basu_owen::invert`, itself checked
//! exhaustively against the seed's loop in `basu_owen_exhaustive.rs`. The random source
//! is `common`'s, which every test that includes this module includes too.
#![allow(dead_code)]

use crate::common;
use rand::Rng;
use trisample::{Barycentric, basu_owen};

/// The standard normal quantile for an upper tail of `10^-3`.
pub const Z_P001: f64 = 3.090_232;

/// The upper `p`-quantile of the chi-square distribution with `df` degrees of freedom
/// by the Wilson–Hilferty approximation, `df·(1 - 2/(9df) + z·√(2/(9df)))³` (relative
/// error below 0.1 % for `df ≥ 30`; `df = 63, z = 3.0902` gives 103.5, tables 103.4).
pub fn chi_square_quantile(df: f64, z: f64) -> f64 {
    let v = 2.0 / (9.0 * df);
    df * (1.0 - v + z * v.sqrt()).powi(3)
}

/// Pearson's statistic for observed counts against equal expected counts.
pub fn chi_square_equal(counts: &[u64]) -> f64 {
    let n: u64 = counts.iter().sum();
    let e = n as f64 / counts.len() as f64;
    counts.iter().map(|&c| (c as f64 - e).powi(2) / e).sum()
}

/// The level-`k` Basu–Owen cell of a point: the top `2k` bits of its sample.
pub fn cell(b: Barycentric, k: u32) -> usize {
    (basu_owen::invert(b) >> (32 - 2 * k)) as usize
}

/// Counts of `n` points over the `4^k` level-`k` cells.
pub fn cell_counts(k: u32, points: impl Iterator<Item = Barycentric>) -> Vec<u64> {
    let mut counts = vec![0u64; 1 << (2 * k)];
    for b in points {
        counts[cell(b, k)] += 1;
    }
    counts
}

/// Chi-square check of `map` fed with independent random pairs: for `k = 3..=6`, `64`
/// expected points per cell, statistic below the `p = 10^-3` quantile. Returns the
/// statistics for the report.
pub fn assert_uniform_over_cells(seed: u64, map: impl Fn([u32; 2]) -> Barycentric) -> Vec<f64> {
    let mut rng = common::rng(seed);
    let mut stats = Vec::new();
    for k in 3..=6u32 {
        let cells = 1usize << (2 * k);
        let n = 64 * cells;
        let counts = cell_counts(k, (0..n).map(|_| map(rng.random())));
        let chi2 = chi_square_equal(&counts);
        let limit = chi_square_quantile((cells - 1) as f64, Z_P001);
        assert!(
            chi2 < limit,
            "k = {k}: chi-square {chi2:.1} >= {limit:.1} (p = 0.001)"
        );
        stats.push(chi2);
    }
    stats
}

/// Seeded `u32` pairs with the edges of the square mixed in.
pub fn sample_pairs(seed: u64, n: usize) -> Vec<[u32; 2]> {
    let mut rng = common::rng(seed);
    let edges = [0, 1, 2, 0x7FFF_FFFF, 0x8000_0000, u32::MAX - 1, u32::MAX];
    let mut v: Vec<[u32; 2]> = edges
        .iter()
        .flat_map(|&a| edges.iter().map(move |&b| [a, b]))
        .collect();
    v.extend((0..n).map(|_| rng.random::<[u32; 2]>()));
    v
}

/// Max and mean of absolute values.
pub fn max_mean(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut max, mut sum, mut n) = (0.0f64, 0.0, 0usize);
    for x in v {
        max = max.max(x.abs());
        sum += x.abs();
        n += 1;
    }
    (max, sum / n.max(1) as f64)
}
