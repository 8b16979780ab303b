//! The seed's rendering experiment under the seed's own conditions (issue 12).
//!
//! The scene of [`render`](crate::render), rendered as Pharr's post did: `spp` pixel
//! samples per pixel with a box pixel filter (each sample's camera ray through a point
//! of the pixel), one light sample per pixel sample, and optionally multiple importance
//! sampling with a cosine-weighted BSDF sample and the power heuristic. Every sample
//! dimension comes from one sampler per baseline:
//!
//! - **pbrt-style** ("the seed's conditions"): pbrt-v4's `PMJ02BNSampler` design,
//!   [`Pmj02BnSampler`]: three shared pmj02bn sequences (pixel position, light, BSDF),
//!   the first `spp` points per pixel, shifted per pixel and dimension by the
//!   blue-noise tile;
//! - **fresh** ("strong baseline"): a freshly randomized pmj02bn net per pixel and
//!   dimension, its order shuffled per pixel and dimension so that the dimensions'
//!   point `k`s are not correlated.
//!
//! The traditional map reads the light dimensions' 2-D points; Basu–Owen reads the
//! sampler's 1-D form at the same dimension (pbrt's `(perm(i) + δ)/spp` with the
//! pixel's blue-noise `δ`: for `spp = 4^k` exactly base-4 van der Corput with a
//! blue-noise Cranley–Patterson rotation, the seed's input). Pixel and BSDF points are the same
//! for both, so each baseline's rows differ only in the light samples. The hybrid takes
//! Basu–Owen's or the traditional map's light samples, as [`trisample::light_choice`]
//! says for that baseline at the pixel's first shading point, for the whole pixel.
//!
//! **Reference:** the exact radiance (as in `render`) averaged over each pixel: 4 x 4
//! Gauss–Legendre where every probe of a 7 x 7 grid sees the same surface, a 48 x 48
//! midpoint grid where a silhouette crosses the pixel. A repetition uses other shared
//! tables (pbrt-style), other seeds (fresh) and a toroidal shift of the blue-noise
//! lookups, so repetitions are independent.
//!
//! This file is the experiment; its images, `seed_conditions.csv`, Markdown tables and
//! page section are written by [`seed_output`](crate::seed_output).

// Numeric tables indexed by light, MIS, method and region read clearest as index loops.
#![allow(clippy::needless_range_loop)]

use crate::geometry::{Tri, V3, gauss_legendre};
use crate::progress;
use crate::render::{self, BOX, Hit, LIT, PENUMBRA, Scene};
use crate::seed_output;
use std::path::Path;
use std::time::Instant;
use trisample::Triangle;
use trisample::generators::IteratorExt as _;
use trisample::generators::pmj::{self, Variant};
use trisample::generators::pmj02bn_sampler::{Pmj02BnSampler, permutation_element};
use trisample::generators::random::hash32_pair;
use trisample::light_choice::{Choice, LightGeometry, TwoDimensionalSamples};
use trisample::{basu_owen, square_root};

pub struct Config {
    pub width: usize,
    pub height: usize,
    pub spps: Vec<usize>,
    pub reps: usize,
    pub threads: usize,
    /// The spp whose first repetition is written as images.
    pub image_spp: usize,
}

pub const BASELINES: [&str; 2] = ["pbrt-style", "fresh"];
pub const METHODS: [&str; 3] = ["traditional", "basu-owen", "hybrid"];
pub const MIS: [&str; 2] = ["off", "on"];
/// The CSV's regions: the whole image, then three of `render::REGIONS`.
pub const REGIONS: [&str; 4] = ["image", "box", "lit-ground", "penumbra"];
/// Sample dimensions, numbered as in pbrt (a 2-D request takes two).
pub const DIM_PIXEL: u32 = 0;
pub const DIM_LIGHT: u32 = 2;
pub const DIM_BSDF: u32 = 4;
pub const SETS: usize = 3;

pub struct Results {
    pub lights: Vec<&'static str>,
    pub spps: Vec<usize>,
    pub reps: usize,
    pub width: usize,
    pub height: usize,
    /// `mse[index(light, spp, baseline, mis, method, region)][rep]`.
    pub mse: Vec<Vec<f64>>,
    /// Per light, baseline and region: the fraction of shading points where the hybrid
    /// chose Basu–Owen.
    pub hybrid_share: Vec<[[f64; 4]; 2]>,
    /// `bias[light][baseline][mis][rep]`: the traditional map's mean signed error over
    /// the image at the largest spp (0 within its standard error if unbiased).
    pub bias: Vec<[[Vec<f64>; 2]; 2]>,
    /// The mean image radiance of the reference, and its own mean squared error
    /// (against a finer rule), per light.
    pub mean_reference: Vec<f64>,
    pub reference_error: Vec<f64>,
    /// The error images' colour scale (±), per light and baseline.
    pub error_scale: Vec<[f64; 2]>,
    pub reference_seconds: f64,
    pub seconds: f64,
    /// The box-filtered reference and region of every pixel, per light (shared with
    /// [`light_sampling`](crate::light_sampling)).
    pub references: Vec<Vec<(f64, usize)>>,
}

impl Results {
    pub fn index(
        &self,
        light: usize,
        spp: usize,
        baseline: usize,
        mis: usize,
        method: usize,
        region: usize,
    ) -> usize {
        ((((light * self.spps.len() + spp) * 2 + baseline) * 2 + mis) * 3 + method) * 4 + region
    }

    /// MSE(traditional) / MSE(method) over the repetitions, with its standard error
    /// (the ratio estimator's: `sqrt(Σ (A_k − r B_k)² / (m (m − 1))) / mean(B)`, paired
    /// repetitions).
    pub fn ratio(
        &self,
        light: usize,
        spp: usize,
        baseline: usize,
        mis: usize,
        method: usize,
        region: usize,
    ) -> (f64, f64) {
        let a = &self.mse[self.index(light, spp, baseline, mis, 0, region)];
        let b = &self.mse[self.index(light, spp, baseline, mis, method, region)];
        let m = a.len() as f64;
        let (sa, sb) = (a.iter().sum::<f64>(), b.iter().sum::<f64>());
        let r = sa / sb;
        if a.len() < 2 {
            return (r, f64::NAN);
        }
        let ss: f64 = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - r * y) * (x - r * y))
            .sum();
        (r, (ss / (m * (m - 1.0))).sqrt() / (sb / m))
    }
}

/// The box-filtered exact reference of every pixel and the region of its centre.
/// With `(gl, grid) = (4, 48)` the reference; with finer rules, its check. Only every
/// `stride`-th pixel is computed (the others are 0).
fn references(
    scene: &Scene,
    (w, h): (usize, usize),
    (gl_n, grid_n): (usize, usize),
    stride: usize,
    threads: usize,
) -> Vec<Vec<(f64, usize)>> {
    let gl = gauss_legendre(gl_n);
    let pb = progress::bar((w * h) as u64, "seed conditions: reference");
    let per_pixel = progress::par_map(w * h, threads, &pb, |i| {
        if i % stride != 0 {
            return vec![(0.0, usize::MAX); scene.lights.len()];
        }
        let (px, py) = ((i % w) as f64, (i / w) as f64);
        let surface = |fx: f64, fy: f64| {
            render::primary(scene, w, h, px + fx, py + fy).map(|hit| {
                (
                    hit.on_ground,
                    (hit.n.0 * 4.0 + hit.n.1 * 2.0 + hit.n.2) as i32,
                )
            })
        };
        let probe = surface(0.0, 0.0);
        let uniform = (0..7)
            .flat_map(|a| (0..7).map(move |b| (a as f64 / 6.0, b as f64 / 6.0)))
            .all(|(fx, fy)| surface(fx, fy) == probe);
        let centre = render::primary(scene, w, h, px + 0.5, py + 0.5);
        scene
            .lights
            .iter()
            .map(|light| {
                let radiance = |fx: f64, fy: f64| {
                    render::primary(scene, w, h, px + fx, py + fy)
                        .map_or(0.0, |hit| render::reference_radiance(scene, light, &hit).0)
                };
                let value = if uniform {
                    gl.iter()
                        .flat_map(|&(x, wx)| gl.iter().map(move |&(y, wy)| (x, y, wx * wy)))
                        .map(|(x, y, wt)| wt * radiance(x, y))
                        .sum()
                } else {
                    let n = grid_n;
                    let step = 1.0 / n as f64;
                    (0..n * n)
                        .map(|k| {
                            radiance(((k % n) as f64 + 0.5) * step, ((k / n) as f64 + 0.5) * step)
                        })
                        .sum::<f64>()
                        / (n * n) as f64
                };
                let region = centre.map_or(usize::MAX, |hit| {
                    render::reference_radiance(scene, light, &hit).1
                });
                (value, region)
            })
            .collect::<Vec<_>>()
    });
    (0..scene.lights.len())
        .map(|l| per_pixel.iter().map(|p| p[l]).collect())
        .collect()
}

/// `[0, 1)` from a 0.32 fixed-point sample.
pub fn unit(u: u32) -> f64 {
    f64::from(u) * (1.0 / 4_294_967_296.0)
}

/// A cosine-weighted direction about `n` (Malley's method on Shirley–Chiu's concentric
/// disk, as pbrt's `SampleCosineHemisphere`).
pub fn cosine_direction(n: V3, u: [u32; 2]) -> V3 {
    let (a, b) = (2.0 * unit(u[0]) - 1.0, 2.0 * unit(u[1]) - 1.0);
    let (r, phi) = if a == 0.0 && b == 0.0 {
        (0.0, 0.0)
    } else if a.abs() > b.abs() {
        (a, std::f64::consts::FRAC_PI_4 * (b / a))
    } else {
        (
            b,
            std::f64::consts::FRAC_PI_2 - std::f64::consts::FRAC_PI_4 * (a / b),
        )
    };
    let (x, y) = (r * phi.cos(), r * phi.sin());
    let z = (1.0 - x * x - y * y).max(0.0).sqrt();
    // An orthonormal basis about n (Duff et al. 2017).
    let s = 1f64.copysign(n.2);
    let aa = -1.0 / (s + n.2);
    let bb = n.0 * n.1 * aa;
    let t = V3(1.0 + s * n.0 * n.0 * aa, s * bb, -s * n.0);
    let bt = V3(bb, s + n.1 * n.1 * aa, -n.1);
    t * x + bt * y + n * z
}

/// Where the ray `o + t·d` meets the triangle, `t > 0` (Möller–Trumbore).
pub fn hit_triangle(tri: &Tri, o: V3, d: V3) -> Option<f64> {
    let e1 = tri.b - tri.a;
    let e2 = tri.c - tri.a;
    let p = d.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-300 {
        return None;
    }
    let inv = 1.0 / det;
    let s = o - tri.a;
    let u = s.dot(p) * inv;
    let q = s.cross(e1);
    let v = d.dot(q) * inv;
    if u < 0.0 || v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = e2.dot(q) * inv;
    (t > 0.0).then_some(t)
}

/// The BSDF sample's contribution weighted by the power heuristic against light
/// sampling (0 when it misses the light or is blocked).
fn bsdf_sample(
    scene: &Scene,
    light: &render::Light,
    nl: V3,
    area: f64,
    hit: &Hit,
    u: [u32; 2],
) -> f64 {
    let d = cosine_direction(hit.n, u);
    let o = hit.x + hit.n * 1e-7;
    let Some(t) = hit_triangle(&light.tri, o, d) else {
        return 0.0;
    };
    let cos_l = -nl.dot(d);
    let cos_r = hit.n.dot(d);
    if cos_l <= 0.0 || cos_r <= 0.0 {
        return 0.0;
    }
    if hit.on_ground && scene.boxx.blocks(o, d * t, 1e-9, 1.0) {
        return 0.0;
    }
    let p_b = cos_r / std::f64::consts::PI;
    let p_l = t * t / (cos_l * area);
    // f · cos / p_b = albedo/π · L · cos / (cos/π) = albedo · L.
    hit.albedo * light.radiance * p_b * p_b / (p_b * p_b + p_l * p_l)
}

/// The light sample at `bary`: (unweighted value, value with the MIS weight).
fn light_pair(
    scene: &Scene,
    light: &render::Light,
    nl: V3,
    area: f64,
    hit: &Hit,
    bary: [f64; 3],
) -> (f64, f64) {
    let (value, p_l) = render::light_sample(scene, light, nl, area, hit, bary);
    if value == 0.0 {
        return (0.0, 0.0);
    }
    // The power heuristic against the BSDF's density cos θ_r / π in the same direction.
    let d = light.tri.at(bary) - hit.x;
    let p_b = hit.n.dot(d) / d.len() / std::f64::consts::PI;
    (value, value * p_l * p_l / (p_l * p_l + p_b * p_b))
}

/// The slot of a `render` region in [`REGIONS`] (1, 2, 3), or 4 (none: the umbra and
/// pixels that see nothing).
pub fn region_slot(region: usize) -> usize {
    match region {
        BOX => 1,
        LIT => 2,
        PENUMBRA => 3,
        _ => 4,
    }
}

struct JobOut {
    /// `se[light][mis][method][region]` summed over pixels.
    se: Vec<[[[f64; 4]; 3]; 2]>,
    /// Shading points where the hybrid chose Basu–Owen, and all of them, per light and
    /// region of the pixel (as `se`).
    chose_bo: Vec<[[u64; 2]; 4]>,
    /// `signed[light][mis]`: the traditional map's error summed over pixels (bias check).
    signed: Vec<[f64; 2]>,
    /// `images[light][mis][method]`, only for the image spp's first repetition.
    images: Vec<[[Vec<f64>; 3]; 2]>,
}

pub fn run(cfg: &Config, out: &Path) -> std::io::Result<Results> {
    let started = Instant::now();
    let scene = render::scene();
    let (w, h) = (cfg.width, cfg.height);
    let refs = references(&scene, (w, h), (4, 48), 1, cfg.threads);
    let reference_seconds = started.elapsed().as_secs_f64();
    // The reference's own error: every 7th pixel again with 8 x 8 Gauss–Legendre and a
    // 96 x 96 grid; the mean squared difference, per light.
    let finer = references(&scene, (w, h), (8, 96), 7, cfg.threads);
    let reference_error: Vec<f64> = refs
        .iter()
        .zip(&finer)
        .map(|(a, b)| {
            let d: Vec<f64> = a
                .iter()
                .zip(b)
                .step_by(7)
                .map(|(x, y)| (x.0 - y.0).powi(2))
                .collect();
            d.iter().sum::<f64>() / d.len().max(1) as f64
        })
        .collect();
    let max_spp = *cfg.spps.iter().max().expect("at least one spp");
    let lights: Vec<(V3, f64, Triangle)> = scene
        .lights
        .iter()
        .map(|l| {
            let t = Triangle::new([l.tri.a.f32(), l.tri.b.f32(), l.tri.c.f32()])
                .expect("finite light vertices");
            (render::emitting_normal(&l.tri), l.tri.area(), t)
        })
        .collect();
    // The shared tables of each repetition (pbrt-style).
    let tables: Vec<Vec<[u32; 2]>> = (0..cfg.reps)
        .map(|rep| {
            let mut t = vec![[0u32; 2]; SETS * max_spp];
            let mut scratch = vec![0u32; pmj::scratch_words(max_spp, Variant::Pmj02Bn)];
            Pmj02BnSampler::tables_into(&mut t, &mut scratch, SETS, 0x5eed_0000 + 16 * rep as u32)
                .expect("power-of-two spp");
            t
        })
        .collect();
    let mut jobs = Vec::new();
    for baseline in 0..2 {
        for spp in 0..cfg.spps.len() {
            for rep in 0..cfg.reps {
                jobs.push((baseline, spp, rep));
            }
        }
    }
    jobs.sort_by_key(|&(b, s, _)| std::cmp::Reverse(cfg.spps[s] * (1 + 3 * b)));
    let pb = progress::bar(jobs.len() as u64, "seed conditions: render");
    let outputs = progress::par_map(jobs.len(), cfg.threads, &pb, |ji| {
        let (baseline, si, rep) = jobs[ji];
        let n = cfg.spps[si];
        let samples = if baseline == 0 {
            TwoDimensionalSamples::PbrtStyle
        } else {
            TwoDimensionalSamples::FreshNets
        };
        let sampler = Pmj02BnSampler::new(&tables[rep], SETS, rep as u32).expect("whole sets");
        let keep_images = rep == 0 && n == cfg.image_spp;
        let nl = scene.lights.len();
        let mut o = JobOut {
            se: vec![[[[0.0; 4]; 3]; 2]; nl],
            chose_bo: vec![[[0; 2]; 4]; nl],
            signed: vec![[0.0; 2]; nl],
            images: image_buffers(nl, keep_images, w * h),
        };
        let shift = hash32_pair(rep as u32, 0x5eed);
        let mut pixel_samples = PixelSamples::new(n);
        // Per pixel: est[light][mis][method] and the hybrid's choice per light.
        let mut est = vec![[[0.0f64; 3]; 2]; nl];
        let mut choices: Vec<Option<Choice>> = vec![None; nl];
        for i in 0..w * h {
            let (px, py) = (i % w, i / w);
            let pixel = [
                (px as u32).wrapping_add(shift & 0xffff),
                (py as u32).wrapping_add(shift >> 16),
            ];
            pixel_samples.draw(&sampler, baseline, (i, pixel), (rep, si));
            let (dims, one) = (&pixel_samples.dims, &pixel_samples.one);
            est.iter_mut().for_each(|e| *e = [[0.0; 3]; 2]);
            // The hybrid's choice per pixel and light, made at the first sample's
            // shading point: switching inside a pixel would split both stratified sets
            // (it cost 10% on the lit ground's silhouette pixels in a quick run).
            choices.iter_mut().for_each(|c| *c = None);
            for k in 0..n {
                let [ux, uy] = dims[0][k];
                let Some(hit) =
                    render::primary(&scene, w, h, px as f64 + unit(ux), py as f64 + unit(uy))
                else {
                    continue;
                };
                for (li, light) in scene.lights.iter().enumerate() {
                    let (nrm, area, ref tri) = lights[li];
                    let trad = light_pair(
                        &scene,
                        light,
                        nrm,
                        area,
                        &hit,
                        square_root::sample(dims[1][k]).to_f64(),
                    );
                    let bo = light_pair(
                        &scene,
                        light,
                        nrm,
                        area,
                        &hit,
                        basu_owen::sample(one[k]).to_f64(),
                    );
                    let choice = *choices[li].get_or_insert_with(|| {
                        LightGeometry::new(tri, hit.x.f32(), hit.n.f32()).choose(samples)
                    });
                    let chose_bo = u64::from(choice == Choice::BasuOwen);
                    for slot in [0, region_slot(refs[li][i].1)] {
                        if let Some(c) = o.chose_bo[li].get_mut(slot) {
                            c[0] += chose_bo;
                            c[1] += 1;
                        }
                    }
                    let hy = if choice == Choice::BasuOwen { bo } else { trad };
                    let bsdf = bsdf_sample(&scene, light, nrm, area, &hit, dims[2][k]);
                    let e = &mut est[li];
                    for (m, v) in [trad, bo, hy].into_iter().enumerate() {
                        e[0][m] += v.0;
                        e[1][m] += v.1 + bsdf;
                    }
                }
            }
            for li in 0..nl {
                let (reference, region) = refs[li][i];
                for mis in 0..2 {
                    for m in 0..3 {
                        let v = est[li][mis][m] / n as f64;
                        if m == 0 {
                            o.signed[li][mis] += v - reference;
                        }
                        let err = (v - reference) * (v - reference);
                        let slot = &mut o.se[li][mis][m];
                        slot[0] += err;
                        if let Some(s) = slot.get_mut(region_slot(region)) {
                            *s += err;
                        }
                        if keep_images {
                            o.images[li][mis][m][i] = v;
                        }
                    }
                }
            }
        }
        o
    });
    let seconds = progress::done(&pb, started);

    let nl = scene.lights.len();
    let mut counts = vec![[0usize; 4]; nl];
    for (li, c) in counts.iter_mut().enumerate() {
        c[0] = w * h;
        for &(_, region) in &refs[li] {
            if let Some(s) = c.get_mut(region_slot(region)) {
                *s += 1;
            }
        }
    }
    let mut res = Results {
        lights: scene.lights.iter().map(|l| l.name).collect(),
        spps: cfg.spps.clone(),
        reps: cfg.reps,
        width: w,
        height: h,
        mse: vec![vec![0.0; cfg.reps]; nl * cfg.spps.len() * 2 * 2 * 3 * 4],
        hybrid_share: vec![[[0.0; 4]; 2]; nl],
        error_scale: vec![[0.0; 2]; nl],
        bias: (0..nl)
            .map(|_| std::array::from_fn(|_| std::array::from_fn(|_| vec![0.0; cfg.reps])))
            .collect(),
        mean_reference: refs
            .iter()
            .map(|r| r.iter().map(|p| p.0).sum::<f64>() / (w * h) as f64)
            .collect(),
        reference_error,
        reference_seconds,
        seconds,
        references: Vec::new(),
    };
    let mut shares = vec![[[[0u64; 2]; 4]; 2]; nl];
    for (&(baseline, si, rep), o) in jobs.iter().zip(&outputs) {
        for li in 0..nl {
            for mis in 0..2 {
                for m in 0..3 {
                    for g in 0..4 {
                        let idx = res.index(li, si, baseline, mis, m, g);
                        res.mse[idx][rep] = o.se[li][mis][m][g] / counts[li][g].max(1) as f64;
                    }
                }
            }
            if si + 1 == cfg.spps.len() {
                for mis in 0..2 {
                    res.bias[li][baseline][mis][rep] = o.signed[li][mis] / (w * h) as f64;
                }
            }
            for g in 0..4 {
                shares[li][baseline][g][0] += o.chose_bo[li][g][0];
                shares[li][baseline][g][1] += o.chose_bo[li][g][1];
            }
        }
        if o.images.first().is_some_and(|i| !i[0][0].is_empty()) {
            let scales = seed_output::write_images(out, &res, &refs, baseline, &o.images)?;
            for (li, sc) in scales.into_iter().enumerate() {
                res.error_scale[li][baseline] = sc;
            }
        }
    }
    for li in 0..nl {
        for b in 0..2 {
            for g in 0..4 {
                res.hybrid_share[li][b][g] =
                    shares[li][b][g][0] as f64 / shares[li][b][g][1].max(1) as f64;
            }
        }
    }
    seed_output::write_references(out, &res, &refs)?;
    res.references = refs;
    // A wrong MIS weight or pdf shows as a bias of several percent; sampling noise at
    // the largest spp is below 0.1% of the mean radiance even in the quick run.
    for (li, light) in res.lights.iter().enumerate() {
        for b in 0..2 {
            for mis in 0..2 {
                let v = &res.bias[li][b][mis];
                let bias = v.iter().sum::<f64>() / v.len() as f64;
                if bias.abs() > 0.01 * res.mean_reference[li] {
                    return Err(std::io::Error::other(format!(
                        "seed conditions: {light} light, {} MIS {}: mean error {bias:.3e} is over 1% of the mean radiance {:.3e}",
                        BASELINES[b], MIS[mis], res.mean_reference[li]
                    )));
                }
            }
        }
    }
    Ok(res)
}

/// The per-pixel samples both experiments draw (here and in `light_sampling.rs`): the
/// camera, light and BSDF dimensions' 2-D points (`dims`) and the light's 1-D points
/// (`one`), from the pbrt-style sampler (baseline 0) or from fresh pmj02bn nets
/// (baseline 1), with the buffers reused from pixel to pixel.
pub struct PixelSamples {
    pub dims: [Vec<[u32; 2]>; 3],
    pub one: Vec<u32>,
    scratch: Vec<u32>,
    net: Vec<[u32; 2]>,
}

impl PixelSamples {
    pub fn new(n: usize) -> Self {
        Self {
            dims: [vec![[0u32; 2]; n], vec![[0u32; 2]; n], vec![[0u32; 2]; n]],
            one: vec![0u32; n],
            scratch: vec![0u32; pmj::scratch_words(n, Variant::Pmj02Bn)],
            net: vec![[0u32; 2]; n],
        }
    }

    /// Pixel `i` (at `pixel`, after the repetition's shift) of repetition `rep` and
    /// sample set `si`.
    pub fn draw(
        &mut self,
        sampler: &Pmj02BnSampler,
        baseline: usize,
        (i, pixel): (usize, [u32; 2]),
        (rep, si): (usize, usize),
    ) {
        let n = self.one.len();
        for (d, (buf, dim)) in self
            .dims
            .iter_mut()
            .zip([DIM_PIXEL, DIM_LIGHT, DIM_BSDF])
            .enumerate()
        {
            if baseline == 0 {
                sampler
                    .pixel_2d(pixel, dim)
                    .take(n)
                    .fill(buf)
                    .expect("spp <= table length");
            } else {
                // The crate's u32 seed (0.2): the pixel, repetition, sample set
                // and dimension hashed together (was a 64-bit concatenation).
                let seed = hash32_pair(hash32_pair(i as u32, (rep * 64 + si) as u32), d as u32);
                pmj::points_into(&mut self.net, &mut self.scratch, Variant::Pmj02Bn, seed)
                    .expect("power-of-two spp");
                // Point k of two independently randomized nets still share structure
                // (their strata follow k's bits), which correlates the pixel position
                // with the light sample; a per-pixel, per-dimension shuffle of the
                // order keeps each set and removes that.
                let order = hash32_pair(seed, 0x5eed);
                for (k, b) in buf.iter_mut().enumerate() {
                    *b = self.net[permutation_element(k as u32, n as u32, order) as usize];
                }
            }
        }
        sampler
            .pixel_1d(pixel, DIM_LIGHT, n as u32)
            .fill(&mut self.one)
            .expect("n samples");
    }
}

/// Per light, MIS off/on and method: a `pixels`-long image to accumulate into when this
/// job keeps images (the first repetition at the image spp), else an empty one.
pub fn image_buffers<const M: usize>(
    lights: usize,
    keep: bool,
    pixels: usize,
) -> Vec<[[Vec<f64>; M]; 2]> {
    let buffer = || if keep { vec![0.0; pixels] } else { Vec::new() };
    (0..lights)
        .map(|_| std::array::from_fn(|_| std::array::from_fn(|_| buffer())))
        .collect()
}
