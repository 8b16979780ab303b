//! pmj02bn under a random digital shift (XOR of the top `k` bits of each coordinate with
//! a per-seed random mask): the closest pair against `k`, and an unbiasedness check
//! (issue 24, goal 3).
//!
//! ```text
//! cargo run --release -p trisample-lab --example pmj_shift                  # 1,024 points, 64 seeds
//! cargo run --release -p trisample-lab --example pmj_shift -- --n 4096 --seeds 48
//! cargo run --release -p trisample-lab --example pmj_shift -- --bias 20000  # the bias check's seeds
//! ```
//!
//! A digital shift maps every elementary interval onto one of the same shape, so every
//! power-of-two prefix stays a (0,m,2)-net (checked here for each shifted set); with all
//! 32 bits random, each point is exactly uniform whatever the generator did, so every
//! estimate is unbiased. The closest pair is the brute-force toroidal scan of
//! `blue_noise`. The bias check integrates `f(x, y) = tent(frac(2^K x)) · tent(frac(2^K y))`
//! (`tent(t) = 1 - |2t - 1|`, exact integral 1/4) with the whole set, over many seeds: a
//! generator that pulls points towards the centres of the `2^-K` boxes (as pmj02bn's
//! centre tie-break does) reads high.

use trisample::generators::pmj::{self, Variant};
use trisample::generators::random::hash32_pair;

fn points(variant: Variant, n: usize, seed: u32) -> Vec<[u32; 2]> {
    let mut out = vec![[0u32; 2]; n];
    let mut scratch = vec![0u32; pmj::scratch_words(n, variant)];
    pmj::points_into(&mut out, &mut scratch, variant, seed).expect("generation succeeds");
    out
}

/// The shift's mask for `seed`: `k` random top bits per axis (independent of the points'
/// own random stream: a hash of the seed with a fixed key).
fn mask(seed: u32, k: u32) -> [u32; 2] {
    let keep = if k == 0 { 0 } else { u32::MAX << (32 - k) };
    [
        hash32_pair(seed, 0x5348_4946) & keep,
        hash32_pair(seed, 0x5348_4947) & keep,
    ]
}

fn shifted(p: &[[u32; 2]], m: [u32; 2]) -> Vec<[u32; 2]> {
    p.iter().map(|&[x, y]| [x ^ m[0], y ^ m[1]]).collect()
}

/// Closest toroidal pair of the set, brute force in `f64`, times `sqrt(N)`.
fn min_nn(p: &[[u32; 2]]) -> f64 {
    let s = 1.0 / 4_294_967_296.0;
    let u: Vec<(f64, f64)> = p
        .iter()
        .map(|&[x, y]| (f64::from(x) * s, f64::from(y) * s))
        .collect();
    let wrap = |d: f64| {
        let d = d.abs();
        d.min(1.0 - d)
    };
    let mut best = f64::INFINITY;
    for i in 0..u.len() {
        for j in i + 1..u.len() {
            let (dx, dy) = (wrap(u[i].0 - u[j].0), wrap(u[i].1 - u[j].1));
            best = best.min(dx * dx + dy * dy);
        }
    }
    best.sqrt() * (p.len() as f64).sqrt()
}

/// Whether every power-of-two prefix is a (0,m,2)-net in base 2.
fn is_net(p: &[[u32; 2]]) -> bool {
    let mut len = 1;
    while len <= p.len() {
        let m = len.trailing_zeros();
        for a in 0..=m {
            let mut seen = vec![false; len];
            for &[x, y] in &p[..len] {
                let (cx, cy) = (
                    (u64::from(x) >> (32 - a)) as usize,
                    (u64::from(y) >> (32 - (m - a))) as usize,
                );
                let cell = (cy << a) | cx;
                if std::mem::replace(&mut seen[cell], true) {
                    return false;
                }
            }
        }
        len *= 2;
    }
    true
}

fn tent_integrand(p: &[[u32; 2]], k: u32) -> f64 {
    // frac(2^k x) is the bits below the top k, as a 0.32 fraction.
    let tent = |v: u32| {
        let t = f64::from(v << k) / 4_294_967_296.0;
        1.0 - (2.0 * t - 1.0).abs()
    };
    p.iter().map(|&[x, y]| tent(x) * tent(y)).sum::<f64>() / p.len() as f64
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let flag = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1).cloned())
    };
    let n: usize = flag("--n").map_or(1024, |v| v.parse().expect("--n takes a power of two"));
    let seeds: u32 = flag("--seeds").map_or(64, |v| v.parse().expect("--seeds takes a count"));
    let m = n.trailing_zeros();
    if let Some(bias_seeds) = flag("--bias") {
        let bias_seeds: u32 = bias_seeds.parse().expect("--bias takes a count");
        println!(
            "N = {n}: mean over {bias_seeds} seeds of the set's estimate of the tent product \
             at 2^-K boxes (exact 0.25), in standard errors from the exact value"
        );
        println!(
            "{:<24} {:>3} {:>10} {:>10} {:>8}",
            "generator", "K", "mean", "std err", "z"
        );
        for (name, variant, k_shift) in [
            ("pmj02bn", Variant::Pmj02Bn, 0),
            ("pmj02bn, XOR 32 bits", Variant::Pmj02Bn, 32),
            ("pmj02", Variant::Pmj02, 0),
        ] {
            for k in [m - 2, m - 1, m] {
                let (mut sum, mut sq) = (0.0, 0.0);
                for seed in 0..bias_seeds {
                    let p = shifted(&points(variant, n, seed), mask(seed, k_shift));
                    let v = tent_integrand(&p, k);
                    sum += v;
                    sq += v * v;
                }
                let s = f64::from(bias_seeds);
                let mean = sum / s;
                let se = ((sq / s - mean * mean) / (s - 1.0)).sqrt();
                println!(
                    "{name:<24} {k:>3} {mean:>10.6} {se:>10.6} {:>8.1}",
                    (mean - 0.25) / se
                );
            }
        }
        return;
    }
    println!(
        "N = {n}, seeds 0-{}: closest pair x sqrt(N), mean over the seeds (standard error), \
         with the top k bits of each axis XORed by a random mask",
        seeds - 1
    );
    let mut ks: Vec<u32> = (0..=m + 2).step_by(2).collect();
    ks.push(32);
    println!(
        "{:>3} {:>17} {:>17} {:>7}",
        "k", "pmj02bn", "pmj02", "ratio"
    );
    let sets: Vec<[Vec<[u32; 2]>; 2]> = (0..seeds)
        .map(|s| [points(Variant::Pmj02Bn, n, s), points(Variant::Pmj02, n, s)])
        .collect();
    for k in ks {
        let mut stats = [(0.0, 0.0); 2];
        for (seed, set) in (0..).zip(&sets) {
            for (st, p) in stats.iter_mut().zip(set) {
                let q = shifted(p, mask(seed, k));
                if seed < 4 {
                    assert!(is_net(&q), "seed {seed} k {k}: not a net");
                }
                let d = min_nn(&q);
                st.0 += d;
                st.1 += d * d;
            }
        }
        let s = f64::from(seeds);
        let ms = stats.map(|(a, b)| {
            let mean = a / s;
            (mean, ((b / s - mean * mean) / (s - 1.0)).sqrt())
        });
        println!(
            "{k:>3} {:>9.4} ({:.4}) {:>9.4} ({:.4}) {:>7.3}",
            ms[0].0,
            ms[0].1,
            ms[1].0,
            ms[1].1,
            ms[0].0 / ms[1].0
        );
    }
}
