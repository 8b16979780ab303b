//! An area light in a renderer loop: irradiance at a row of shading points from one
//! triangular emitter, estimated progressively by sampling the light by area, and
//! printed beside the exact value (Lambert's polygon formula).
//!
//! ```text
//! cargo run --example area_light
//! ```
//!
//! Each pass draws 64 more points of an Owen-scrambled base-4 van der Corput sequence
//! (a scramble seed per pixel, so that neighbouring pixels are decorrelated), maps them
//! onto the light with the Basu–Owen mapping in one batch call
//! ([`Triangle::sample_slice`]) and adds `L·cos θ·cos θ' / r² / pdf` per point. Any
//! prefix of `4^k` points puts one point in each level-`k` sub-triangle of the light,
//! so the estimate converges much faster than with independent random points.
//!
//! `tools/check_examples.py` recomputes the exact irradiance from the printed scene and
//! checks every estimate against it.

use trisample::generators::Sequence;
use trisample::generators::radical_inverse::VanDerCorput4;
use trisample::generators::scramble::Randomization;
use trisample::{BasuOwen, Triangle};

/// Points per pass and passes: 16 passes of 64 give 1024 samples per pixel.
const BATCH: usize = 64;
const PASSES: u32 = 16;

/// The emitter: a horizontal triangle one unit above the floor, two-sided, of
/// radiance `RADIANCE` (all coordinates are exact in `f32`).
const LIGHT: [[f32; 3]; 3] = [[-0.5, 1.0, -0.25], [0.75, 1.0, -0.125], [0.125, 1.0, 0.875]];
const RADIANCE: f64 = 5.0;

/// The shading points: a row of pixels on the floor `y = 0`, facing up.
const PIXELS: [[f32; 3]; 5] = [
    [-1.0, 0.0, 0.0],
    [-0.5, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.5, 0.0, 0.0],
    [1.0, 0.0, 0.25],
];
const NORMAL: [f64; 3] = [0.0, 1.0, 0.0];

fn main() -> Result<(), trisample::Error> {
    // Built once per light (an error for a non-finite vertex).
    let light = Triangle::new(LIGHT)?;
    let light_normal = unit(cross(
        sub(d(LIGHT[1]), d(LIGHT[0])),
        sub(d(LIGHT[2]), d(LIGHT[0])),
    ));
    let pdf = f64::from(light.pdf()); // 1 / area, per unit of area on the light

    // The renderer's buffers, reused by every pass and pixel.
    let mut samples = [0u32; BATCH];
    let mut points = [[0.0f32; 3]; BATCH];
    let mut sums = [0.0f64; PIXELS.len()];

    for pass in 0..PASSES {
        for (pixel, (&x, sum)) in PIXELS.iter().zip(&mut sums).enumerate() {
            // The pixel's own scramble; the pass continues its sequence where the
            // previous one stopped.
            let sequence = VanDerCorput4::randomized(Randomization::Owen4(pixel_seed(pixel)));
            sequence.points_from(pass * BATCH as u32, &mut samples)?;
            light.sample_slice::<BasuOwen>(&samples, &mut points)?;
            for p in &points {
                let w = sub(d(*p), d(x)); // shading point to light point
                let r2 = dot(w, w);
                let cos_surface = dot(NORMAL, w).max(0.0); // · r
                let cos_light = dot(light_normal, w).abs(); // · r
                *sum += RADIANCE * cos_surface * cos_light / (r2 * r2) / pdf;
            }
        }
    }

    let n = PASSES as usize * BATCH;
    println!("light {LIGHT:?} radiance {RADIANCE} area {}", light.area());
    println!("samples per pixel {n} (Owen-scrambled base-4 van der Corput, Basu-Owen mapping)");
    let mut worst = 0.0f64;
    for (pixel, (&x, sum)) in PIXELS.iter().zip(&sums).enumerate() {
        let estimate = sum / n as f64;
        let exact = lambert_irradiance(d(x), NORMAL, LIGHT.map(d), RADIANCE);
        let error = (estimate - exact).abs() / exact;
        worst = worst.max(error);
        println!(
            "pixel {pixel} point {x:?} normal {NORMAL:?} estimate {estimate:.7} \
             exact {exact:.7} relative_error {error:.1e}"
        );
    }
    println!("worst relative error {worst:.1e}");
    Ok(())
}

/// A scramble seed per pixel (any distinct values do).
fn pixel_seed(pixel: usize) -> u32 {
    (pixel as u32).wrapping_mul(0x9e37_79b9) ^ 0x5eed
}

/// The irradiance at `x` (normal `n`) from a uniform emitter of radiance `radiance`
/// over the polygon `vertices`, entirely above `x`'s horizon: Lambert's formula
/// `E = L/2 · |Σ θ_i · n·ĝ_i|`, where `θ_i` is the angle the edge `i → i+1` subtends at
/// `x` and `ĝ_i` the unit normal of the plane through `x` and that edge.
fn lambert_irradiance(x: [f64; 3], n: [f64; 3], vertices: [[f64; 3]; 3], radiance: f64) -> f64 {
    let v = vertices.map(|p| unit(sub(p, x)));
    let mut sum = 0.0;
    for i in 0..3 {
        let (a, b) = (v[i], v[(i + 1) % 3]);
        let theta = dot(a, b).clamp(-1.0, 1.0).acos();
        sum += theta * dot(n, unit(cross(a, b)));
    }
    radiance / 2.0 * sum.abs()
}

fn d(p: [f32; 3]) -> [f64; 3] {
    p.map(f64::from)
}
fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn unit(a: [f64; 3]) -> [f64; 3] {
    let l = dot(a, a).sqrt();
    a.map(|c| c / l)
}
