//! A discrepancy estimate in the triangle, computed exactly in integers.
//!
//! The measure: for each vertex `V` of the triangle, the parallelograms with a corner at
//! `V` and sides along the two edges at `V`, of side fractions `s = i/K`, `t = j/K`
//! (`1 <= i, j`, `i + j <= K`, `K = 61`). At `C` that is `{b0 < s, b1 < t}`, at `A`
//! `{b1 < s, b2 < t}`, at `B` `{b2 < s, b0 < t}`; its area fraction is exactly `2st`.
//! The estimate is the maximum over these `3 · K(K-1)/2` sets of
//! `|count / N − 2st|`. `K` is prime so that no test edge (other than the triangle's own)
//! lies on an edge of a dyadic Basu–Owen cell, which would favour that mapping. Counts are
//! exact: `b < i/K` is decided as `⌊K·b_bits / 2^32⌋ < i` on integers.
//!
//! This is a lower bound of the supremum over all anchored parallelograms (Basu & Owen's
//! parallelogram discrepancy uses all parallelograms with sides parallel to two edges).

use crate::methods::{self, Rand, Scratch};
use crate::progress;
use crate::svg;
use std::path::Path;
use std::time::Instant;

pub const K: usize = 61;

/// The estimate for one point set (barycentric bits).
pub fn parallelogram_discrepancy(points: &[[u32; 3]]) -> f64 {
    let n = points.len() as f64;
    if points.is_empty() {
        return 0.0;
    }
    let bucket = |b: u32| ((u64::from(b) * K as u64) >> 32) as usize;
    let mut worst = 0.0f64;
    // (first, second) coordinate of the parallelogram at C, A and B.
    for (p, q) in [(0usize, 1usize), (1, 2), (2, 0)] {
        let mut hist = vec![0u32; K * K];
        for b in points {
            hist[bucket(b[p]) * K + bucket(b[q])] += 1;
        }
        // cum[i][j] = #{bucket_p < i, bucket_q < j}.
        let mut cum = vec![0u32; (K + 1) * (K + 1)];
        for i in 1..=K {
            for j in 1..=K {
                cum[i * (K + 1) + j] = hist[(i - 1) * K + (j - 1)]
                    + cum[(i - 1) * (K + 1) + j]
                    + cum[i * (K + 1) + j - 1]
                    - cum[(i - 1) * (K + 1) + j - 1];
            }
        }
        for i in 1..K {
            for j in 1..=(K - i) {
                let s = i as f64 / K as f64;
                let t = j as f64 / K as f64;
                let d = (f64::from(cum[i * (K + 1) + j]) / n - 2.0 * s * t).abs();
                worst = worst.max(d);
            }
        }
    }
    worst
}

pub struct Table {
    pub labels: Vec<String>,
    pub ns: Vec<usize>,
    pub reps: usize,
    /// Mean over randomizations of the estimate, `[method][size]`.
    pub mean: Vec<Vec<f64>>,
    pub seconds: f64,
}

pub fn run(ns: &[usize], reps: usize, threads: usize, out: &Path) -> std::io::Result<Table> {
    let started = Instant::now();
    let methods = methods::all_methods();
    let pb = progress::bar(methods.len() as u64, "discrepancy");
    let mean = progress::par_map(methods.len(), threads, &pb, |mi| {
        let mut scratch = Scratch::default();
        let mut pts = Vec::new();
        ns.iter()
            .enumerate()
            .map(|(j, &n)| {
                let mut s = 0.0;
                for rep in 0..reps {
                    methods[mi].points(
                        Rand::replicate(0xd15c ^ j as u32, rep as u32),
                        n,
                        &mut scratch,
                        &mut pts,
                    );
                    s += parallelogram_discrepancy(&pts);
                }
                s / reps as f64
            })
            .collect::<Vec<f64>>()
    });
    let table = Table {
        labels: methods.iter().map(|m| m.label()).collect(),
        ns: ns.to_vec(),
        reps,
        mean,
        seconds: progress::done(&pb, started),
    };
    let mut series: Vec<svg::Series> = table
        .labels
        .iter()
        .zip(&table.mean)
        .map(|(label, ys)| svg::Series {
            name: format!("{label} ({:+.2})", crate::convergence::fit_slope(ns, ys)),
            points: ns.iter().zip(ys).map(|(&n, &y)| [n as f64, y]).collect(),
        })
        .collect();
    series.push(svg::Series {
        name: "12/sqrt(N) (Basu-Owen bound)".into(),
        points: ns
            .iter()
            .map(|&n| [n as f64, 12.0 / (n as f64).sqrt()])
            .collect(),
    });
    let title =
        format!("anchored-parallelogram discrepancy (K = {K}), mean of {reps} randomizations");
    std::fs::write(
        out.join("discrepancy.svg"),
        svg::loglog(&title, "N (points)", "discrepancy", &series),
    )?;
    Ok(table)
}

/// Checks the histogram form against a direct count over the same family (every set,
/// every point, compared as exact rationals `K·b_bits < i·2^32`) on a small random set.
pub fn self_check() -> Result<(), String> {
    let mut rng = trisample::generators::random::Pcg32::from_seed(7);
    let pts: Vec<[u32; 3]> = (0..40)
        .filter_map(|_| {
            let (b0, b1) = (rng.next_u32() >> 1, rng.next_u32() >> 1);
            let b2 = (1u64 << 32).checked_sub(u64::from(b0) + u64::from(b1))?;
            Some([b0, b1, u32::try_from(b2).ok()?])
        })
        .collect();
    let below = |b: u32, i: usize| u64::from(b) * (K as u64) < (i as u64) << 32;
    let mut want = 0.0f64;
    for (x, y) in [(0, 1), (1, 2), (2, 0)] {
        for i in 1..K {
            for j in 1..=(K - i) {
                let count = pts
                    .iter()
                    .filter(|b| below(b[x], i) && below(b[y], j))
                    .count();
                let area = 2.0 * (i * j) as f64 / (K * K) as f64;
                want = want.max((count as f64 / pts.len() as f64 - area).abs());
            }
        }
    }
    let got = parallelogram_discrepancy(&pts);
    if (got - want).abs() > 1e-12 {
        return Err(format!(
            "discrepancy self-check: {got} != direct count {want}"
        ));
    }
    Ok(())
}
