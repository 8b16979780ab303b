//! Triangle lights as pbrt-v4 samples them today (issue 23): the seed's scene at 4, 16
//! and 64 spp, both lights, MIS off and on, both sample sources of
//! [`seed_conditions`](crate::seed_conditions) (pbrt-style shared shifted pmj02bn, and
//! fresh per-pixel nets), seven light-sampling methods:
//!
//! - `area-square-root`, `area-basu-owen`: a point of the light by area (the seed's
//!   traditional map on the 2-D sample, Basu–Owen on the 1-D sample);
//! - `spherical-arvo`, `spherical-basu-owen`: a direction of the spherical triangle,
//!   uniform in solid angle ([`SphericalTriangle::sample`] on the 2-D sample,
//!   [`SphericalTriangle::sample_basu_owen`] on the 1-D sample), no gates, no warp;
//! - `pbrt-v4`, `pbrt-v4-basu-owen`: [`TriangleLightSampler`]: pbrt-v4's gates (area
//!   sampling outside 3e-4..6.22 sr) and its bilinear cosine warp, on the 2-D sample or
//!   the Basu–Owen square point;
//! - `hybrid`: one of the six per pixel and light, chosen at the pixel's first camera
//!   sample ([`choose`]).
//!
//! The pixel, BSDF and (per baseline) light samples are those of `seed_conditions`,
//! and so is the reference (shared, not recomputed). Every method's light sample and
//! the one BSDF sample per pixel sample are evaluated on the same camera ray, so a
//! repetition's rows differ only in the light samples (and, with MIS, in the BSDF
//! sample's weight, which uses each method's own density).

// Numeric tables indexed by light, MIS, method and region read clearest as index loops.
#![allow(clippy::needless_range_loop)]

use crate::geometry::V3;
use crate::images;
use crate::progress;
use crate::render::{self, Hit, Scene};
use crate::seed_conditions::{
    self, BASELINES, MIS, PixelSamples, REGIONS, SETS, cosine_direction, hit_triangle, region_slot,
    unit,
};
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;
use trisample::generators::pmj::{self, Variant};
use trisample::generators::pmj02bn_sampler::Pmj02BnSampler;
use trisample::generators::random::hash32_pair;
use trisample::light_sampling::{LightSample, Strategy, TriangleLightSampler};
use trisample::spherical::SphericalTriangle;
use trisample::{Triangle, basu_owen, square_root};

pub const METHODS: [&str; 7] = [
    "area-square-root",
    "area-basu-owen",
    "spherical-arvo",
    "spherical-basu-owen",
    "pbrt-v4",
    "pbrt-v4-basu-owen",
    "hybrid",
];
const PURE: usize = 6;
pub const PBRT: usize = 4;
pub const HYBRID: usize = 6;
pub const SPPS: [usize; 3] = [4, 16, 64];

pub struct Config {
    pub width: usize,
    pub height: usize,
    pub reps: usize,
    pub threads: usize,
    /// The spp whose first repetition is written as images.
    pub image_spp: usize,
}

pub struct Results {
    pub lights: Vec<&'static str>,
    pub reps: usize,
    pub width: usize,
    pub height: usize,
    /// `mse[index(light, spp, baseline, mis, method, region)][rep]`.
    pub mse: Vec<Vec<f64>>,
    /// `bias[light][baseline][mis][method][rep]`: the mean signed error over the image
    /// at 64 spp.
    pub bias: Vec<[[[Vec<f64>; 7]; 2]; 2]>,
    pub mean_reference: Vec<f64>,
    /// `share[light][baseline][method]`: the fraction of pixels (seeing the scene) for
    /// which the hybrid chose each pure method (all spp and repetitions).
    pub share: Vec<[[f64; PURE]; 2]>,
    /// Shading points where pbrt-v4's gates chose area sampling, of all, per light.
    pub area_gate: Vec<f64>,
    pub seconds: f64,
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
        ((((light * SPPS.len() + spp) * 2 + baseline) * 2 + mis) * 7 + method) * 4 + region
    }

    /// Mean MSE over the repetitions and its standard error.
    pub fn mse(&self, l: usize, s: usize, b: usize, mis: usize, m: usize, g: usize) -> (f64, f64) {
        let v = &self.mse[self.index(l, s, b, mis, m, g)];
        mean_se(v)
    }

    /// MSE(pbrt-v4) / MSE(method) with the paired ratio estimator's standard error
    /// (exactly 1 and 0 for pbrt-v4 itself).
    pub fn ratio(
        &self,
        l: usize,
        s: usize,
        b: usize,
        mis: usize,
        m: usize,
        g: usize,
    ) -> (f64, f64) {
        if m == PBRT {
            return (1.0, 0.0);
        }
        let a = &self.mse[self.index(l, s, b, mis, PBRT, g)];
        let v = &self.mse[self.index(l, s, b, mis, m, g)];
        ratio_se(a, v)
    }
}

pub fn mean_se(v: &[f64]) -> (f64, f64) {
    let m = v.len() as f64;
    let mean = v.iter().sum::<f64>() / m;
    if v.len() < 2 {
        return (mean, f64::NAN);
    }
    let var = v.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (m - 1.0);
    (mean, (var / m).sqrt())
}

/// `Σa / Σb` over paired repetitions, with `sqrt(Σ (a_k − r b_k)² / (m (m − 1))) / mean(b)`.
pub fn ratio_se(a: &[f64], b: &[f64]) -> (f64, f64) {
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

/// One light sample as a direction from the hit: (unweighted contribution, with the
/// light-sample MIS weight), 0 when blocked, facing away or below the horizon.
fn direction_sample(
    scene: &Scene,
    light: &render::Light,
    nl: V3,
    hit: &Hit,
    d: V3,
    p: V3,
    pdf: f64,
) -> (f64, f64) {
    let cos_r = hit.n.dot(d);
    let cos_l = -nl.dot(d);
    if cos_r <= 0.0 || cos_l <= 0.0 || pdf.is_nan() || pdf <= 0.0 || !pdf.is_finite() {
        return (0.0, 0.0);
    }
    let o = hit.x + hit.n * 1e-7;
    if scene.boxx.blocks(o, p - o, 1e-9, 1.0) {
        return (0.0, 0.0);
    }
    let value = hit.albedo / std::f64::consts::PI * light.radiance * cos_r / pdf;
    let p_b = cos_r / std::f64::consts::PI;
    (value, value * pdf * pdf / (pdf * pdf + p_b * p_b))
}

fn from_sample(s: Option<LightSample>) -> Option<(V3, V3, f64)> {
    s.map(|s| {
        (
            V3::from_f32(s.direction),
            V3::from_f32(s.point),
            f64::from(s.pdf),
        )
    })
}

/// The point where the ray from `x` along `d` meets the light's plane.
fn on_plane(tri: &crate::geometry::Tri, nl: V3, x: V3, d: V3) -> V3 {
    let t = nl.dot(tri.a - x) / nl.dot(d);
    x + d * t
}

fn to_f32(u: u32) -> f32 {
    (u >> 8) as f32 * (1.0 / 16_777_216.0)
}

/// What the hybrid sees at a pixel's first shading point, per light.
pub struct Features {
    /// How many of the [`PROBES`] lie above the receiver's tangent plane.
    pub seen: usize,
    /// How many of the [`PROBES`] shadow rays (towards points near the vertices, the
    /// edges' midpoints and the centroid) the box blocks.
    pub blocked: usize,
    /// Whether the receiver's tangent plane cuts the light (a vertex above it, one at
    /// or below).
    pub horizon_cut: bool,
}

/// The hybrid's visibility probes, barycentric on the light.
pub const PROBES: [[f64; 3]; 7] = [
    [0.9, 0.05, 0.05],
    [0.05, 0.9, 0.05],
    [0.05, 0.05, 0.9],
    [0.45, 0.45, 0.1],
    [0.1, 0.45, 0.45],
    [0.45, 0.1, 0.45],
    [1.0 / 3.0; 3],
];

pub fn features(scene: &Scene, light: &render::Light, hit: &Hit) -> Features {
    let t = &light.tri;
    let o = hit.x + hit.n * 1e-7;
    // Only probes above the tangent plane: below it the surface itself (a box face)
    // hides the light, which is the horizon cut, not an occluder.
    let (mut seen, mut blocked) = (0, 0);
    for b in &PROBES {
        let p = t.at(*b);
        if hit.n.dot(p - hit.x) <= 0.0 {
            continue;
        }
        seen += 1;
        blocked += usize::from(scene.boxx.blocks(o, p - o, 1e-9, 1.0));
    }
    let above: Vec<bool> = t
        .vertices()
        .iter()
        .map(|v| hit.n.dot(*v - hit.x) > 0.0)
        .collect();
    let horizon_cut = above.iter().any(|&a| a) && !above.iter().all(|&a| a);
    Features {
        seen,
        blocked,
        horizon_cut,
    }
}

/// The hybrid's rule: one pure method per pixel and light, from the first camera
/// sample's shading point (7 shadow rays and 3 dot products per pixel and light,
/// whatever the spp). Measured in this scene (full run, 16 spp, MIS on; docs/report.md):
/// in the penumbra `area-basu-owen` beats pbrt-v4 (1.05x to 1.57x) where the warped
/// spherical Basu–Owen form loses (0.54x to 0.90x); on a surface whose tangent plane
/// cuts the light (the box) `pbrt-v4-basu-owen` wins against the pbrt-style tables
/// (1.02x to 1.23x) but not against fresh nets; on the fully lit ground pbrt-v4's
/// cosine warp is as good as any. Fitted on this scene.
pub fn choose(f: &Features, baseline: usize) -> usize {
    let partly_visible = f.blocked > 0 && f.blocked < f.seen;
    if partly_visible {
        1 // area-basu-owen
    } else if f.horizon_cut && baseline == 0 {
        5 // pbrt-v4-basu-owen
    } else {
        PBRT
    }
}

struct JobOut {
    /// `se[light][mis][method][region]` summed over pixels.
    se: Vec<[[[f64; 4]; 7]; 2]>,
    signed: Vec<[[f64; 7]; 2]>,
    chose: Vec<[u64; PURE]>,
    area_gate: Vec<[u64; 2]>,
    images: Vec<[[Vec<f64>; 7]; 2]>,
}

pub fn run(cfg: &Config, seed: &seed_conditions::Results, out: &Path) -> std::io::Result<Results> {
    let started = Instant::now();
    let scene = render::scene();
    let (w, h) = (cfg.width, cfg.height);
    let refs = &seed.references;
    assert_eq!(
        (seed.width, seed.height),
        (w, h),
        "the seed's references are per pixel"
    );
    let nl = scene.lights.len();
    let max_spp = *SPPS.iter().max().expect("spps");
    let lights: Vec<(V3, f64, Triangle<3>)> = scene
        .lights
        .iter()
        .map(|l| {
            (
                render::emitting_normal(&l.tri),
                l.tri.area(),
                Triangle::new([l.tri.a.f32(), l.tri.b.f32(), l.tri.c.f32()])
                    .expect("the scene's lights are finite"),
            )
        })
        .collect();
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
        for spp in 0..SPPS.len() {
            for rep in 0..cfg.reps {
                jobs.push((baseline, spp, rep));
            }
        }
    }
    jobs.sort_by_key(|&(b, s, _)| std::cmp::Reverse(SPPS[s] * (1 + b)));
    let pb = progress::bar(jobs.len() as u64, "light sampling: render");
    let outputs = progress::par_map(jobs.len(), cfg.threads, &pb, |ji| {
        let (baseline, si, rep) = jobs[ji];
        let n = SPPS[si];
        let sampler = Pmj02BnSampler::new(&tables[rep], SETS, rep as u32).expect("whole sets");
        let keep_images = rep == 0 && n == cfg.image_spp;
        let mut o = JobOut {
            se: vec![[[[0.0; 4]; 7]; 2]; nl],
            signed: vec![[[0.0; 7]; 2]; nl],
            chose: vec![[0; PURE]; nl],
            area_gate: vec![[0; 2]; nl],
            images: seed_conditions::image_buffers(nl, keep_images, w * h),
        };
        let shift = hash32_pair(rep as u32, 0x5eed);
        let mut pixel_samples = PixelSamples::new(n);
        let mut est = vec![[[0.0f64; 7]; 2]; nl];
        let mut choice: Vec<Option<usize>> = vec![None; nl];
        for i in 0..w * h {
            let (px, py) = (i % w, i / w);
            let pixel = [
                (px as u32).wrapping_add(shift & 0xffff),
                (py as u32).wrapping_add(shift >> 16),
            ];
            // The samples of seed_conditions, dimension by dimension (the same code).
            pixel_samples.draw(&sampler, baseline, (i, pixel), (rep, si));
            let (dims, one) = (&pixel_samples.dims, &pixel_samples.one);
            est.iter_mut().for_each(|e| *e = [[0.0; 7]; 2]);
            choice.iter_mut().for_each(|c| *c = None);
            for k in 0..n {
                let [ux, uy] = dims[0][k];
                let Some(hit) =
                    render::primary(&scene, w, h, px as f64 + unit(ux), py as f64 + unit(uy))
                else {
                    continue;
                };
                let u2 = dims[1][k].map(to_f32);
                let u1 = one[k];
                for (li, light) in scene.lights.iter().enumerate() {
                    let (nrm, area, light_f32) = lights[li];
                    let lf32 = light_f32.vertices();
                    let x32 = hit.x.f32();
                    let dirs = lf32.map(|v| [v[0] - x32[0], v[1] - x32[1], v[2] - x32[2]]);
                    let sph = SphericalTriangle::new(dirs).ok();
                    let pbrt = TriangleLightSampler::new(&light_f32, x32, hit.n.f32());
                    o.area_gate[li][0] += u64::from(pbrt.strategy() == Strategy::Area);
                    o.area_gate[li][1] += 1;
                    let area_pair = |bary: [f64; 3]| {
                        let (value, p_l) =
                            render::light_sample(&scene, light, nrm, area, &hit, bary);
                        if value == 0.0 {
                            return (0.0, 0.0);
                        }
                        let d = light.tri.at(bary) - hit.x;
                        let p_b = hit.n.dot(d) / d.len() / std::f64::consts::PI;
                        (value, value * p_l * p_l / (p_l * p_l + p_b * p_b))
                    };
                    let dir_pair = |s: Option<(V3, V3, f64)>| {
                        s.map_or((0.0, 0.0), |(d, p, pdf)| {
                            direction_sample(&scene, light, nrm, &hit, d, p, pdf)
                        })
                    };
                    let sph_pair = |d: [f32; 3], t: &SphericalTriangle| {
                        let d = V3::from_f32(d);
                        let p = on_plane(&light.tri, nrm, hit.x, d);
                        dir_pair(Some((d, p, f64::from(t.pdf(d.f32())))))
                    };
                    let pairs: [(f64, f64); PURE] = [
                        area_pair(square_root::sample(dims[1][k]).to_f64()),
                        area_pair(basu_owen::sample(u1).to_f64()),
                        sph.as_ref()
                            .map_or((0.0, 0.0), |t| sph_pair(t.sample_f32(u2), t)),
                        sph.as_ref()
                            .map_or((0.0, 0.0), |t| sph_pair(t.sample_basu_owen(u1), t)),
                        dir_pair(from_sample(pbrt.sample(u2))),
                        dir_pair(from_sample(pbrt.sample_basu_owen(u1))),
                    ];
                    let c = *choice[li].get_or_insert_with(|| {
                        let c = choose(&features(&scene, light, &hit), baseline);
                        o.chose[li][c] += 1;
                        c
                    });
                    // The BSDF sample, weighted against each method's own density.
                    let mut bsdf = [0.0f64; PURE];
                    let d = cosine_direction(hit.n, dims[2][k]);
                    let origin = hit.x + hit.n * 1e-7;
                    if let Some(t) = hit_triangle(&light.tri, origin, d) {
                        let cos_l = -nrm.dot(d);
                        let cos_r = hit.n.dot(d);
                        if cos_l > 0.0
                            && cos_r > 0.0
                            && !(hit.on_ground && scene.boxx.blocks(origin, d * t, 1e-9, 1.0))
                        {
                            let p_b = cos_r / std::f64::consts::PI;
                            let p_area = t * t / (cos_l * area);
                            let p_sph = sph.as_ref().map_or(0.0, |s| f64::from(s.pdf(d.f32())));
                            let p_pbrt = f64::from(pbrt.pdf(d.f32()));
                            let base = hit.albedo * light.radiance;
                            let wgt = |p: f64| base * p_b * p_b / (p_b * p_b + p * p);
                            bsdf = [
                                wgt(p_area),
                                wgt(p_area),
                                wgt(p_sph),
                                wgt(p_sph),
                                wgt(p_pbrt),
                                wgt(p_pbrt),
                            ];
                        }
                    }
                    let e = &mut est[li];
                    for m in 0..7 {
                        let src = if m == HYBRID { c } else { m };
                        e[0][m] += pairs[src].0;
                        e[1][m] += pairs[src].1 + bsdf[src];
                    }
                }
            }
            for li in 0..nl {
                let (reference, region) = refs[li][i];
                for mis in 0..2 {
                    for m in 0..7 {
                        let v = est[li][mis][m] / n as f64;
                        o.signed[li][mis][m] += v - reference;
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
        reps: cfg.reps,
        width: w,
        height: h,
        mse: vec![vec![0.0; cfg.reps]; nl * SPPS.len() * 2 * 2 * 7 * 4],
        bias: (0..nl)
            .map(|_| {
                std::array::from_fn(|_| {
                    std::array::from_fn(|_| std::array::from_fn(|_| vec![0.0; cfg.reps]))
                })
            })
            .collect(),
        mean_reference: seed.mean_reference.clone(),
        share: vec![[[0.0; PURE]; 2]; nl],
        area_gate: vec![0.0; nl],
        seconds,
    };
    let mut chose = vec![[[0u64; PURE]; 2]; nl];
    let mut gate = vec![[0u64; 2]; nl];
    for (&(baseline, si, rep), o) in jobs.iter().zip(&outputs) {
        for li in 0..nl {
            for mis in 0..2 {
                for m in 0..7 {
                    for g in 0..4 {
                        let idx = res.index(li, si, baseline, mis, m, g);
                        res.mse[idx][rep] = o.se[li][mis][m][g] / counts[li][g].max(1) as f64;
                    }
                    if si + 1 == SPPS.len() {
                        res.bias[li][baseline][mis][m][rep] = o.signed[li][mis][m] / (w * h) as f64;
                    }
                }
            }
            for m in 0..PURE {
                chose[li][baseline][m] += o.chose[li][m];
            }
            gate[li][0] += o.area_gate[li][0];
            gate[li][1] += o.area_gate[li][1];
        }
        if o.images.first().is_some_and(|i| !i[0][0].is_empty()) {
            write_images(out, &res, refs, baseline, &o.images)?;
        }
    }
    for li in 0..nl {
        for b in 0..2 {
            let total = chose[li][b].iter().sum::<u64>().max(1) as f64;
            for m in 0..PURE {
                res.share[li][b][m] = chose[li][b][m] as f64 / total;
            }
        }
        res.area_gate[li] = gate[li][0] as f64 / gate[li][1].max(1) as f64;
    }
    // The bias self-check, every method: a wrong density or MIS weight shows as a mean
    // error of several percent of the mean radiance; noise at 64 spp is far below 1%.
    for (li, light) in res.lights.iter().enumerate() {
        for b in 0..2 {
            for mis in 0..2 {
                for m in 0..7 {
                    let (bias, _) = mean_se(&res.bias[li][b][mis][m]);
                    if bias.abs() > 0.01 * res.mean_reference[li] {
                        return Err(std::io::Error::other(format!(
                            "light sampling: {light} light, {} MIS {}, {}: mean error {bias:.3e} is over 1% of the mean radiance {:.3e}",
                            BASELINES[b], MIS[mis], METHODS[m], res.mean_reference[li]
                        )));
                    }
                }
            }
        }
    }
    Ok(res)
}

/// `ls_{light}_{baseline}_mis-{on|off}_{method}.png` and the signed error, one colour
/// scale per light and baseline.
fn write_images(
    out: &Path,
    res: &Results,
    refs: &[Vec<(f64, usize)>],
    baseline: usize,
    job_images: &[[[Vec<f64>; 7]; 2]],
) -> std::io::Result<()> {
    let (w, h) = (res.width, res.height);
    for (li, light) in res.lights.iter().enumerate() {
        let reference: Vec<f64> = refs[li].iter().map(|r| r.0).collect();
        let ex = 0.85 / render::percentile(&reference, 0.99).max(1e-12);
        let mut all: Vec<f64> = job_images[li]
            .iter()
            .flatten()
            .flat_map(|img| img.iter().zip(&reference).map(|(a, b)| (a - b).abs()))
            .collect();
        all.sort_by(f64::total_cmp);
        let scale = all
            .get(all.len() * 99 / 100)
            .copied()
            .unwrap_or(1.0)
            .max(1e-12);
        for mis in 0..2 {
            for m in 0..7 {
                let stem = format!(
                    "ls_{light}_{}_mis-{}_{}",
                    BASELINES[baseline], MIS[mis], METHODS[m]
                );
                images::write_render_and_error(
                    out,
                    &stem,
                    (w, h),
                    (&job_images[li][mis][m], &reference),
                    (ex, scale),
                )?;
            }
        }
    }
    Ok(())
}

pub const CSV_HEADER: &str =
    "light,spp,baseline,mis,method,region,mse,mse_stderr,ratio,ratio_stderr";

/// `light_sampling.csv`: every light, spp, baseline, MIS, method and region.
pub fn csv(res: &Results) -> String {
    let mut s = String::from(CSV_HEADER);
    s.push('\n');
    for (li, light) in res.lights.iter().enumerate() {
        for (si, spp) in SPPS.iter().enumerate() {
            for b in 0..2 {
                for mis in 0..2 {
                    for m in 0..7 {
                        for g in 0..4 {
                            let (mse, mse_se) = res.mse(li, si, b, mis, m, g);
                            let (r, r_se) = res.ratio(li, si, b, mis, m, g);
                            let _ = writeln!(
                                s,
                                "{light},{spp},{},{},{},{},{mse:.6e},{mse_se:.3e},{r:.4},{r_se:.4}",
                                BASELINES[b], MIS[mis], METHODS[m], REGIONS[g]
                            );
                        }
                    }
                }
            }
        }
    }
    s
}

/// Whether the hybrid loses to a pure method beyond 2 standard errors of the paired
/// difference: the worst such method and its ratio MSE(method)/MSE(hybrid) ± se, or
/// `None`.
pub fn hybrid_loss(
    res: &Results,
    l: usize,
    s: usize,
    b: usize,
    mis: usize,
    g: usize,
) -> Option<(usize, f64, f64)> {
    let hy = &res.mse[res.index(l, s, b, mis, HYBRID, g)];
    let mut worst: Option<(usize, f64, f64)> = None;
    for m in 0..PURE {
        let v = &res.mse[res.index(l, s, b, mis, m, g)];
        let (r, se) = ratio_se(v, hy); // < 1: the method beats the hybrid
        if r + 2.0 * se < 1.0 && worst.is_none_or(|w| r < w.1) {
            worst = Some((m, r, se));
        }
    }
    worst
}

/// The Markdown section: the 16-spp table with MIS on by region, the full tables, the
/// hybrid's choices and losses, the bias checks.
pub fn markdown(res: &Results, quick: bool) -> String {
    let mut s = String::from("## Triangle lights as pbrt-v4 samples them (issue 23)\n\n");
    let _ = writeln!(
        s,
        "Ratio = MSE(pbrt-v4) / MSE(method), mean of {} repetitions ± standard error (paired){}; above 1 the method beats pbrt-v4's `Triangle::Sample`. {}×{} pixels, box filter, one light and one BSDF sample per pixel sample. `{}`.\n",
        res.reps,
        if quick { ", quick run" } else { "" },
        res.width,
        res.height,
        if quick { "report --quick" } else { "report" }
    );
    for (si, spp) in SPPS.iter().enumerate() {
        for mis in [1, 0] {
            let _ = writeln!(s, "### {spp} spp, MIS {}\n", MIS[mis]);
            s.push_str("| light | baseline | region |");
            for m in METHODS {
                let _ = write!(s, " {m} |");
            }
            s.push_str("\n|---|---|---|");
            s.push_str(&"---:|".repeat(7));
            s.push('\n');
            for (li, light) in res.lights.iter().enumerate() {
                for b in 0..2 {
                    for g in 0..4 {
                        let _ = write!(s, "| {light} | {} | {} |", BASELINES[b], REGIONS[g]);
                        for m in 0..7 {
                            let (r, se) = res.ratio(li, si, b, mis, m, g);
                            let _ = write!(s, " {r:.2} ± {se:.2} |");
                        }
                        s.push('\n');
                    }
                }
            }
            s.push('\n');
        }
    }
    s.push_str("### The hybrid against every pure method (MIS on)\n\n");
    s.push_str("Loses = some pure method has MSE below the hybrid's by more than 2 standard errors (paired ratio MSE(method)/MSE(hybrid) ± se).\n\n| light | spp | baseline | region | result |\n|---|---|---|---|---|\n");
    for (li, light) in res.lights.iter().enumerate() {
        for (si, spp) in SPPS.iter().enumerate() {
            for b in 0..2 {
                for g in 0..4 {
                    let r = match hybrid_loss(res, li, si, b, 1, g) {
                        None => "no loss".to_string(),
                        Some((m, r, se)) => format!("loses to {} ({r:.2} ± {se:.2})", METHODS[m]),
                    };
                    let _ = writeln!(
                        s,
                        "| {light} | {spp} | {} | {} | {r} |",
                        BASELINES[b], REGIONS[g]
                    );
                }
            }
        }
    }
    s.push_str(
        "\n### The hybrid's choices (share of pixels) and pbrt-v4's gates\n\n| light | baseline |",
    );
    for m in &METHODS[..PURE] {
        let _ = write!(s, " {m} |");
    }
    s.push_str(" area-gated shading points |\n|---|---|");
    s.push_str(&"---:|".repeat(PURE + 1));
    s.push('\n');
    for (li, light) in res.lights.iter().enumerate() {
        for b in 0..2 {
            let _ = write!(s, "| {light} | {} |", BASELINES[b]);
            for m in 0..PURE {
                let _ = write!(s, " {:.1}% |", 100.0 * res.share[li][b][m]);
            }
            let _ = writeln!(s, " {:.2}% |", 100.0 * res.area_gate[li]);
        }
    }
    s.push_str("\n### Bias self-check (64 spp, image): mean signed error / mean radiance, ± se\n\n| light | baseline | MIS |");
    for m in METHODS {
        let _ = write!(s, " {m} |");
    }
    s.push_str("\n|---|---|---|");
    s.push_str(&"---:|".repeat(7));
    s.push('\n');
    for (li, light) in res.lights.iter().enumerate() {
        for b in 0..2 {
            for mis in 0..2 {
                let _ = write!(s, "| {light} | {} | {} |", BASELINES[b], MIS[mis]);
                for m in 0..7 {
                    let (bias, se) = mean_se(&res.bias[li][b][mis][m]);
                    let mr = res.mean_reference[li];
                    let _ = write!(s, " {:+.4}% ± {:.4}% |", 100.0 * bias / mr, 100.0 * se / mr);
                }
                s.push('\n');
            }
        }
    }
    let _ = writeln!(
        s,
        "\nRender time {:.1} s (all jobs, all threads).",
        res.seconds
    );
    s
}

/// The 16-spp ratios (MIS on) as bars with ±1 standard error, log scale: one panel per
/// light and baseline, regions along x, one bar per method.
pub fn svg(res: &Results) -> String {
    let si = 1;
    let colors = [
        "#1f77b4", "#aec7e8", "#2ca02c", "#98df8a", "#7f7f7f", "#d62728", "#9467bd",
    ];
    let (pw, ph) = (560.0, 260.0);
    let (left, top, bottom) = (50.0, 30.0, 40.0);
    let panels: Vec<(usize, usize)> = (0..res.lights.len())
        .flat_map(|l| (0..2).map(move |b| (l, b)))
        .collect();
    let mut vals = Vec::new();
    for &(l, b) in &panels {
        for g in 0..4 {
            for m in 0..7 {
                let (r, se) = res.ratio(l, si, b, 1, m, g);
                vals.push(r + se.max(0.0));
                vals.push((r - se.max(0.0)).max(r / 4.0));
            }
        }
    }
    let fin = |v: &f64| v.is_finite() && *v > 0.0;
    let lo = vals
        .iter()
        .copied()
        .filter(fin)
        .fold(1.0f64, f64::min)
        .log10()
        .floor()
        .min(-1.0);
    let hi = vals
        .iter()
        .copied()
        .filter(fin)
        .fold(1.0f64, f64::max)
        .log10()
        .ceil()
        .max(1.0);
    let width = 2.0 * pw;
    let height = (panels.len() as f64 / 2.0).ceil() * (ph + top + bottom) + 40.0;
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    );
    for (pi, &(l, b)) in panels.iter().enumerate() {
        let (ox, oy) = (
            (pi % 2) as f64 * pw,
            (pi / 2) as f64 * (ph + top + bottom) + 30.0,
        );
        let plot_w = pw - left - 10.0;
        let y = |v: f64| oy + top + ph - (v.max(10f64.powf(lo)).log10() - lo) / (hi - lo) * ph;
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{}\" font-size=\"13\">{} light, {}, 16 spp, MIS on</text>",
            ox + left,
            oy + 15.0,
            res.lights[l],
            BASELINES[b]
        );
        let mut e = lo as i32;
        while e as f64 <= hi {
            let yy = y(10f64.powi(e));
            let _ = writeln!(
                s,
                "<line x1=\"{}\" x2=\"{}\" y1=\"{yy}\" y2=\"{yy}\" stroke=\"{}\"/><text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>",
                ox + left,
                ox + left + plot_w,
                if e == 0 { "#000" } else { "#ddd" },
                ox + left - 4.0,
                yy + 4.0,
                10f64.powi(e)
            );
            e += 1;
        }
        let group = plot_w / 4.0;
        let bar = group / 9.0;
        for g in 0..4 {
            let gx = ox + left + g as f64 * group;
            let _ = writeln!(
                s,
                "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
                gx + group / 2.0,
                oy + top + ph + 15.0,
                REGIONS[g]
            );
            for m in 0..7 {
                let (r, se) = res.ratio(l, si, b, 1, m, g);
                if !fin(&r) {
                    continue;
                }
                let x = gx + bar * (1.0 + m as f64);
                let (y0, y1) = (y(1.0), y(r));
                let _ = writeln!(
                    s,
                    "<rect x=\"{x:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"{}\"><title>{} {}: {r:.2} ± {se:.2}</title></rect>",
                    y0.min(y1),
                    bar * 0.9,
                    (y1 - y0).abs().max(0.5),
                    colors[m],
                    METHODS[m],
                    REGIONS[g]
                );
                if se.is_finite() && se > 0.0 {
                    let (ya, yb) = (y(r + se), y((r - se).max(r / 4.0)));
                    let cx = x + bar * 0.45;
                    let _ = writeln!(
                        s,
                        "<line x1=\"{cx:.1}\" x2=\"{cx:.1}\" y1=\"{ya:.1}\" y2=\"{yb:.1}\" stroke=\"#000\"/><line x1=\"{:.1}\" x2=\"{:.1}\" y1=\"{ya:.1}\" y2=\"{ya:.1}\" stroke=\"#000\"/><line x1=\"{:.1}\" x2=\"{:.1}\" y1=\"{yb:.1}\" y2=\"{yb:.1}\" stroke=\"#000\"/>",
                        cx - 2.0,
                        cx + 2.0,
                        cx - 2.0,
                        cx + 2.0
                    );
                }
            }
        }
    }
    // The legend.
    for (m, name) in METHODS.iter().enumerate() {
        let x = 10.0 + m as f64 * 150.0;
        let _ = writeln!(
            s,
            "<rect x=\"{x}\" y=\"6\" width=\"12\" height=\"12\" fill=\"{}\"/><text x=\"{}\" y=\"16\">{name}</text>",
            colors[m],
            x + 16.0
        );
    }
    s.push_str("</svg>\n");
    s
}

/// The page's section: the bar chart, the images of every method side by side with a
/// switch for baseline and MIS, then the tables (as HTML).
pub fn html(res: &Results, image_spp: usize, md: &str) -> String {
    let mut s = String::from("<h2>Triangle lights as pbrt-v4 samples them (issue 23)</h2>\n");
    s.push_str("<p>MSE(pbrt-v4) / MSE(method) at 16 spp with MIS on, ± one standard error (log scale; above 1 beats pbrt-v4).</p>\n<img src=\"light_sampling.svg\" width=\"1120\">\n");
    let _ = writeln!(
        s,
        "<p>{image_spp} spp, repetition 1: every method side by side, its signed error below (one scale per light and baseline).</p>"
    );
    s.push_str(LS_SCRIPT);
    let (w2, h2) = (res.width * 2, res.height * 2);
    for light in &res.lights {
        let _ = write!(
            s,
            "<h3>{light} light</h3>\n<form id=\"ls-{light}\" onchange=\"lsShow('{light}')\">"
        );
        for (name, options) in [("baseline", &BASELINES[..]), ("mis", &MIS[..])] {
            let _ = write!(
                s,
                "<fieldset style=\"display:inline\"><legend>{name}</legend>"
            );
            for (k, o) in options.iter().enumerate() {
                let checked = if (name == "mis" && *o == "on") || (name != "mis" && k == 0) {
                    " checked"
                } else {
                    ""
                };
                let _ = write!(
                    s,
                    "<label><input type=\"radio\" name=\"{name}\" value=\"{o}\"{checked}>{o}</label> "
                );
            }
            s.push_str("</fieldset>");
        }
        s.push_str("</form>\n<div style=\"display:flex;flex-wrap:wrap\">");
        for m in METHODS {
            let stem = format!("ls_{light}_pbrt-style_mis-on_{m}");
            let _ = write!(
                s,
                "<figure><img class=\"ls-{light}\" data-method=\"{m}\" src=\"{stem}.png\" width=\"{w2}\" height=\"{h2}\"><br><img class=\"lse-{light}\" data-method=\"{m}\" src=\"{stem}_error.png\" width=\"{w2}\" height=\"{h2}\"><figcaption>{m}</figcaption></figure>"
            );
        }
        s.push_str("</div>\n");
    }
    s.push_str(&crate::md_html::to_html(md));
    s
}

const LS_SCRIPT: &str = r#"<script>
function lsShow(light) {
  const f = document.getElementById('ls-' + light);
  const v = n => f.querySelector('input[name="' + n + '"]:checked').value;
  const stem = m => 'ls_' + light + '_' + v('baseline') + '_mis-' + v('mis') + '_' + m;
  document.querySelectorAll('img.ls-' + light).forEach(i => i.src = stem(i.dataset.method) + '.png');
  document.querySelectorAll('img.lse-' + light).forEach(i => i.src = stem(i.dataset.method) + '_error.png');
}
</script>
"#;
