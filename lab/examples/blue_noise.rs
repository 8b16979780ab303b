//! How blue is pmj02bn? Nearest-neighbour distances and a radially averaged power
//! spectrum of pmj02bn, pmj02, Owen-scrambled Sobol' and independent random points at
//! 1,024 points (issue 14, goal 3).
//!
//! ```text
//! cargo run --release -p trisample-lab --example blue_noise                      # the table
//! cargo run --release -p trisample-lab --example blue_noise -- --csv s.csv --svg s.svg
//! ```
//!
//! Both measures are plain and independent of the generator's own search: the toroidal
//! nearest-neighbour distance is a brute-force O(N²) scan in `f64`; the spectrum is a
//! direct DFT `P(k) = |Σ_j exp(-2πi k·p_j)|² / N` at every integer frequency `k` with
//! `|k| < 64` (O(N·K²)), averaged over annuli of width 1 and over the seeds. White noise
//! has `P = 1` everywhere; blue noise is low at low frequencies.

use std::fmt::Write as _;
use trisample::generators::Sequence;
use trisample::generators::pmj::{self, Variant};
use trisample::generators::random::Pcg32;
use trisample::generators::sobol::Sobol02;

/// The default point count; `--n 4096` (with `--seeds 16`) measures another.
const N: usize = 1024;
static COUNT: std::sync::OnceLock<usize> = std::sync::OnceLock::new();

fn count() -> usize {
    *COUNT.get().unwrap_or(&N)
}
/// Seeds for the distances; the spectrum averages the first [`SPECTRUM_SEEDS`].
const SEEDS: u64 = 64;
const SPECTRUM_SEEDS: u64 = 16;
/// Spectrum up to this radius (exclusive), in integer frequencies.
const K: i32 = 64;

fn pmj_points(variant: Variant, seed: u32) -> Vec<[u32; 2]> {
    let mut out = vec![[0u32; 2]; count()];
    let mut scratch = vec![0u32; pmj::scratch_words(count(), variant)];
    pmj::points_into(&mut out, &mut scratch, variant, seed).expect("generation succeeds");
    out
}

fn sobol_points(seed: u32) -> Vec<[u32; 2]> {
    let mut out = vec![[0u32; 2]; count()];
    Sobol02::owen(seed)
        .points_from(0, &mut out)
        .expect("in range");
    out
}

fn random_points(seed: u32) -> Vec<[u32; 2]> {
    let mut rng = Pcg32::from_seed(seed);
    (0..count())
        .map(|_| [rng.next_u32(), rng.next_u32()])
        .collect()
}

fn unit(points: &[[u32; 2]]) -> Vec<(f64, f64)> {
    let s = 1.0 / 4_294_967_296.0;
    points
        .iter()
        .map(|&[x, y]| (f64::from(x) * s, f64::from(y) * s))
        .collect()
}

/// Toroidal nearest-neighbour distance of every point (brute force).
fn nn_distances(p: &[(f64, f64)]) -> Vec<f64> {
    let wrap = |d: f64| {
        let d = d.abs();
        d.min(1.0 - d)
    };
    (0..p.len())
        .map(|i| {
            let mut best = f64::INFINITY;
            for (j, q) in p.iter().enumerate() {
                if i != j {
                    let dx = wrap(p[i].0 - q.0);
                    let dy = wrap(p[i].1 - q.1);
                    best = best.min(dx * dx + dy * dy);
                }
            }
            best.sqrt()
        })
        .collect()
}

/// Radially averaged power spectrum: entry `r` is the mean of `P(k)` over integer
/// frequencies with `r <= |k| < r + 1`, `k != 0`.
fn radial_spectrum(p: &[(f64, f64)]) -> Vec<f64> {
    let tau = std::f64::consts::TAU;
    let mut sum = vec![0.0; K as usize];
    let mut cnt = vec![0u32; K as usize];
    // P(-k) = P(k): half the plane (ky > 0, or ky = 0 and kx > 0), each counted twice.
    for ky in 0..K {
        for kx in -K + 1..K {
            if ky == 0 && kx <= 0 {
                continue;
            }
            let r = f64::from(kx * kx + ky * ky).sqrt();
            let bin = r as usize;
            if bin >= K as usize {
                continue;
            }
            let (mut re, mut im) = (0.0, 0.0);
            for &(x, y) in p {
                let phase = tau * (f64::from(kx) * x + f64::from(ky) * y);
                re += phase.cos();
                im -= phase.sin();
            }
            sum[bin] += 2.0 * (re * re + im * im) / p.len() as f64;
            cnt[bin] += 2;
        }
    }
    sum.iter()
        .zip(&cnt)
        .map(|(s, &c)| if c == 0 { 0.0 } else { s / f64::from(c) })
        .collect()
}

struct Family {
    name: &'static str,
    points: fn(u32) -> Vec<[u32; 2]>,
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let flag = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1).cloned())
    };
    let families = [
        Family {
            name: "pmj02bn",
            points: |s| pmj_points(Variant::Pmj02Bn, s),
        },
        Family {
            name: "pmj02",
            points: |s| pmj_points(Variant::Pmj02, s),
        },
        Family {
            name: "sobol-owen",
            points: sobol_points,
        },
        Family {
            name: "random",
            points: random_points,
        },
    ];
    let spectrum = flag("--csv").is_some() || flag("--svg").is_some();
    if let Some(n) = flag("--n") {
        COUNT
            .set(n.parse().expect("--n takes a power of two"))
            .expect("set once");
    }
    let seeds: u64 = flag("--seeds").map_or(SEEDS, |s| s.parse().expect("--seeds takes a count"));
    println!(
        "N = {}: toroidal nearest-neighbour distance x sqrt(N); min = the closest pair of a \
         set, averaged over seeds",
        count()
    );
    println!(
        "{:<11} {:>15} {:>15} {:>10} {:>9}",
        "generator", "min, seeds 0-3", "min, all seeds", "mean, all", "min seed"
    );
    let scale = (count() as f64).sqrt();
    let mut spectra = Vec::new();
    for f in &families {
        let mut mins = Vec::new();
        let mut mean = 0.0;
        let mut spec = vec![0.0; K as usize];
        for seed in 0..seeds {
            let p = unit(&(f.points)(seed as u32));
            let d = nn_distances(&p);
            mins.push(d.iter().copied().fold(f64::INFINITY, f64::min) * scale);
            mean += d.iter().sum::<f64>() / d.len() as f64 * scale;
            if spectrum && seed < SPECTRUM_SEEDS {
                for (a, b) in spec.iter_mut().zip(radial_spectrum(&p)) {
                    *a += b / SPECTRUM_SEEDS as f64;
                }
            }
        }
        let avg = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        println!(
            "{:<11} {:>15.3} {:>15.3} {:>10.3} {:>9.3}",
            f.name,
            avg(&mins[..4]),
            avg(&mins),
            mean / seeds as f64,
            mins.iter().copied().fold(f64::INFINITY, f64::min)
        );
        spectra.push(spec);
    }
    if !spectrum {
        return;
    }
    println!(
        "\nradially averaged power spectrum (mean over {SPECTRUM_SEEDS} seeds), selected radii:"
    );
    print!("{:>6}", "radius");
    for f in &families {
        print!(" {:>11}", f.name);
    }
    println!();
    for r in [2usize, 4, 8, 12, 16, 20, 24, 28, 32, 40, 48, 63] {
        print!("{r:>6}");
        for s in &spectra {
            print!(" {:>11.3}", s[r]);
        }
        println!();
    }
    if let Some(path) = flag("--csv") {
        let mut csv = String::from("radius");
        for f in &families {
            let _ = write!(csv, ",{}", f.name);
        }
        csv.push('\n');
        for r in 1..K as usize {
            let _ = write!(csv, "{r}");
            for s in &spectra {
                let _ = write!(csv, ",{:.4}", s[r]);
            }
            csv.push('\n');
        }
        std::fs::write(&path, csv).expect("CSV written");
        println!("wrote {path}");
    }
    if let Some(path) = flag("--svg") {
        std::fs::write(&path, svg(&families, &spectra)).expect("SVG written");
        println!("wrote {path}");
    }
}

/// A line chart of the spectra (radius 1..K on x, power 0..2 on y).
fn svg(families: &[Family], spectra: &[Vec<f64>]) -> String {
    let (w, h, pad) = (640.0, 360.0, 40.0);
    let colours = ["#1f77b4", "#ff7f0e", "#2ca02c", "#7f7f7f"];
    let x = |r: f64| pad + (r - 1.0) / f64::from(K - 2) * (w - 2.0 * pad);
    let y = |p: f64| h - pad - p.min(2.0) / 2.0 * (h - 2.0 * pad);
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" \
         font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" \
         fill=\"white\"/>\n"
    );
    let _ = writeln!(
        s,
        "<text x=\"{pad}\" y=\"20\">Radially averaged power spectrum, N = {n}, {SPECTRUM_SEEDS} seeds \
         (white noise = 1)</text>",
        n = count()
    );
    for p in [0.0, 0.5, 1.0, 1.5, 2.0] {
        let _ = writeln!(
            s,
            "<line x1=\"{pad}\" x2=\"{}\" y1=\"{y:.1}\" y2=\"{y:.1}\" stroke=\"#ddd\"/>\
             <text x=\"8\" y=\"{:.1}\">{p:.1}</text>",
            w - pad,
            y(p) + 4.0,
            y = y(p)
        );
    }
    for r in [1, 16, 32, 48, 63] {
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{}\">{r}</text>",
            x(f64::from(r)) - 6.0,
            h - pad + 16.0
        );
    }
    for (i, (f, spec)) in families.iter().zip(spectra).enumerate() {
        let pts: Vec<String> = (1..K as usize)
            .map(|r| format!("{:.1},{:.1}", x(r as f64), y(spec[r])))
            .collect();
        let _ = writeln!(
            s,
            "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\" points=\"{}\"/>\
             <text x=\"{}\" y=\"{}\" fill=\"{}\">{}</text>",
            colours[i % 4],
            pts.join(" "),
            w - pad - 90.0,
            pad + 14.0 * i as f64,
            colours[i % 4],
            f.name
        );
    }
    s.push_str("</svg>\n");
    s
}
