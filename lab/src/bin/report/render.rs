//! The seed's rendering experiment: a ground plane and a floating box lit by one
//! triangular area light, direct lighting only, light samples drawn by each method.
//!
//! Every pixel has one primary ray through its centre, so the only randomness is in the
//! light samples. The reference is exact: for a ground point the light polygon minus
//! the box's shadow (the box's central projection onto the light plane, a convex
//! polygon) goes through Lambert's closed form; a point on the box sees the light
//! clipped by its own tangent plane (the box is convex, nothing else occludes it).

use crate::geometry::{Aabb, Tri, V3, clip_by_plane, convex_hull, cosine_integral};
use crate::images::write_png;
use crate::methods::{self, Method, Rand, Scratch};
use crate::progress;
use std::path::Path;
use std::time::Instant;
use trisample::generators::random::hash32_pair;

pub struct Config {
    pub width: usize,
    pub height: usize,
    pub spps: Vec<usize>,
    pub reps: usize,
    pub threads: usize,
}

/// The methods of the seed's experiment, by table names; one missing from the library
/// tables is reported as absent.
pub const RENDER_METHODS: &[(&str, &str, &str)] = &[
    ("a", "traditional", "pmj02bn"),
    ("b", "basu-owen", "vdc4+cp-blue"),
    ("c", "low-distortion", "pmj02bn"),
    ("d", "basu-owen", "vdc4+owen4"),
    ("e", "basu-owen", "random"),
    // Not in the seed: (b) with white-noise offsets, to separate the offsets' effect.
    ("f", "basu-owen", "vdc4+cp"),
];

pub struct Light {
    pub name: &'static str,
    pub tri: Tri,
    /// Emitted radiance, scaled so that both lights emit the same power.
    pub radiance: f64,
}

pub struct Scene {
    pub boxx: Aabb,
    pub lights: Vec<Light>,
    pub ground_albedo: f64,
    pub box_albedo: f64,
    pub camera: V3,
    pub look_at: V3,
    pub fov_y_degrees: f64,
}

pub fn scene() -> Scene {
    let big = Tri {
        a: V3(1.7, 2.2, -0.9),
        b: V3(-1.3, 2.2, -1.1),
        c: V3(-0.1, 2.2, 1.6),
    };
    let small_scale: f64 = 0.25;
    Scene {
        boxx: Aabb {
            lo: V3(-0.5, 0.35, -0.45),
            hi: V3(0.4, 0.95, 0.45),
        },
        lights: vec![
            Light {
                name: "large",
                tri: big,
                radiance: 1.0,
            },
            Light {
                name: "small",
                tri: big.scaled(small_scale),
                radiance: 1.0 / (small_scale * small_scale),
            },
        ],
        ground_albedo: 0.6,
        box_albedo: 0.8,
        camera: V3(0.4, 2.1, 3.9),
        look_at: V3(-0.1, 0.0, 0.2),
        fov_y_degrees: 50.0,
    }
}

/// What a primary ray sees.
#[derive(Clone, Copy)]
pub struct Hit {
    pub x: V3,
    pub n: V3,
    pub albedo: f64,
    pub on_ground: bool,
}

/// The hit of the primary ray through the point `(fx, fy)` of the image plane, in
/// pixels from the top left corner (`px + 0.5` is the centre of pixel column `px`).
pub fn primary(scene: &Scene, width: usize, height: usize, fx: f64, fy: f64) -> Option<Hit> {
    let forward = (scene.look_at - scene.camera).normalized();
    let right = forward.cross(V3(0.0, 1.0, 0.0)).normalized();
    let up = right.cross(forward);
    let tan = (scene.fov_y_degrees.to_radians() * 0.5).tan();
    let aspect = width as f64 / height as f64;
    let sx = (fx / width as f64 * 2.0 - 1.0) * tan * aspect;
    let sy = (1.0 - fy / height as f64 * 2.0) * tan;
    let d = (forward + right * sx + up * sy).normalized();
    let o = scene.camera;
    let box_hit = scene.boxx.hit(o, d, 1e-9, f64::INFINITY);
    let ground_t = if d.1 < 0.0 { -o.1 / d.1 } else { f64::INFINITY };
    match box_hit {
        Some((t, n)) if t < ground_t => Some(Hit {
            x: o + d * t,
            n,
            albedo: scene.box_albedo,
            on_ground: false,
        }),
        _ if ground_t.is_finite() => Some(Hit {
            x: o + d * ground_t,
            n: V3(0.0, 1.0, 0.0),
            albedo: scene.ground_albedo,
            on_ground: true,
        }),
        _ => None,
    }
}

/// The light's normal on the side it emits (downwards).
pub fn emitting_normal(light: &Tri) -> V3 {
    let n = light.unit_normal();
    if n.1 > 0.0 { -n } else { n }
}

/// Where a pixel is, for the error breakdown: on the box, or on the ground fully lit,
/// in the penumbra, or in the umbra (where every estimator is exactly zero).
pub const REGIONS: [&str; 4] = ["box", "lit ground", "penumbra", "umbra"];
pub const BOX: usize = 0;
pub const LIT: usize = 1;
pub const PENUMBRA: usize = 2;
pub const UMBRA: usize = 3;

/// Exact outgoing radiance at a hit, `albedo/π · L_e · ∫_visible cos θ dω`, and the
/// hit's region (an index into [`REGIONS`]).
pub fn reference_radiance(scene: &Scene, light: &Light, hit: &Hit) -> (f64, usize) {
    let poly = clip_by_plane(&light.tri.vertices(), hit.x, hit.n);
    let mut e = cosine_integral(&poly, hit.x, hit.n);
    let mut region = BOX;
    if hit.on_ground {
        // The box lies strictly between the ground and the (horizontal) light plane,
        // so its shadow on the light plane is the convex hull of its projected corners.
        let h = light.tri.a.1;
        let x = hit.x;
        let shadow: Vec<[f64; 2]> = scene
            .boxx
            .corners()
            .iter()
            .map(|&v| {
                let t = (h - x.1) / (v.1 - x.1);
                let p = x + (v - x) * t;
                [p.0, p.2]
            })
            .collect();
        let hull = convex_hull(shadow);
        // Clip the visible light polygon by every (counter-clockwise) hull edge.
        let mut covered = poly.clone();
        for i in 0..hull.len() {
            let p = hull[i];
            let q = hull[(i + 1) % hull.len()];
            // Inside of a counter-clockwise edge in (x, z) is to its left.
            let inward = V3(-(q[1] - p[1]), 0.0, q[0] - p[0]);
            covered = clip_by_plane(&covered, V3(p[0], h, p[1]), inward);
            if covered.is_empty() {
                break;
            }
        }
        let shadowed = cosine_integral(&covered, hit.x, hit.n);
        region = if shadowed <= 1e-12 * e {
            LIT
        } else if shadowed >= (1.0 - 1e-12) * e {
            UMBRA
        } else {
            PENUMBRA
        };
        e -= shadowed;
    }
    let value = hit.albedo / std::f64::consts::PI * light.radiance * e.max(0.0);
    (value, region)
}

/// One light sample's contribution (area sampling: divide by the density `1/area`).
#[inline]
fn contribution(scene: &Scene, light: &Light, nl: V3, area: f64, hit: &Hit, bary: [f64; 3]) -> f64 {
    light_sample(scene, light, nl, area, hit, bary).0
}

/// One light sample by area sampling at barycentric `bary`: its contribution (divided
/// by the density `1/area`) and the sample's density with respect to solid angle at
/// the hit, `r² / (cos θ_l · area)` (for multiple importance sampling; 0 when the
/// sample faces away, whatever the visibility).
#[inline]
pub fn light_sample(
    scene: &Scene,
    light: &Light,
    nl: V3,
    area: f64,
    hit: &Hit,
    bary: [f64; 3],
) -> (f64, f64) {
    let p = light.tri.at(bary);
    let d = p - hit.x;
    let r2 = d.dot(d);
    let cos_r = hit.n.dot(d);
    let cos_l = -nl.dot(d);
    if cos_r <= 0.0 || cos_l <= 0.0 {
        return (0.0, 0.0);
    }
    // cos_r and cos_l are unnormalized (times r): the density is r³ / (cos_l · area).
    let pdf = r2 * r2.sqrt() / (cos_l * area);
    let o = hit.x + hit.n * 1e-7;
    if scene.boxx.blocks(o, p - o, 1e-9, 1.0) {
        return (0.0, pdf);
    }
    let value =
        hit.albedo / std::f64::consts::PI * light.radiance * cos_r * cos_l / (r2 * r2) * area;
    (value, pdf)
}

/// One row of the results: a method at one light and sample count.
pub struct Cell {
    /// MSE against the exact reference, one value per repetition.
    pub mse: Vec<f64>,
    /// The MSE over each region's pixels, one per repetition.
    pub region_mse: Vec<[f64; 4]>,
}

impl Cell {
    pub fn mean(&self) -> f64 {
        self.mse.iter().sum::<f64>() / self.mse.len() as f64
    }

    pub fn region_mean(&self, region: usize) -> f64 {
        self.region_mse.iter().map(|r| r[region]).sum::<f64>() / self.region_mse.len() as f64
    }
}

pub struct MethodResult {
    pub key: &'static str,
    pub label: String,
    /// `None` when the library does not have this mapping or generator yet.
    pub cells: Option<Vec<Vec<Cell>>>, // [light][spp]
}

pub struct Results {
    pub methods: Vec<MethodResult>,
    pub lights: Vec<&'static str>,
    pub spps: Vec<usize>,
    pub width: usize,
    pub height: usize,
    pub reps: usize,
    /// Per light: observed MSE of independent random sampling at the largest spp over the
    /// MSE predicted from its per-pixel sample variance (near 1 when the reference is exact).
    /// With its standard error.
    pub reference_check: Vec<Option<(f64, f64)>>,
    /// Pixels per region, per light.
    pub region_pixels: Vec<[usize; 4]>,
    pub seconds: f64,
}

pub fn run(cfg: &Config, out: &Path) -> std::io::Result<Results> {
    let started = Instant::now();
    let scene = scene();
    let (w, h) = (cfg.width, cfg.height);
    let hits: Vec<Option<Hit>> = (0..w * h)
        .map(|i| primary(&scene, w, h, (i % w) as f64 + 0.5, (i / w) as f64 + 0.5))
        .collect();
    let classified: Vec<Vec<(f64, usize)>> = scene
        .lights
        .iter()
        .map(|l| {
            hits.iter()
                .map(|hit| {
                    hit.as_ref()
                        .map_or((0.0, BOX), |hit| reference_radiance(&scene, l, hit))
                })
                .collect()
        })
        .collect();
    let references: Vec<Vec<f64>> = classified
        .iter()
        .map(|c| c.iter().map(|v| v.0).collect())
        .collect();
    let regions: Vec<Vec<usize>> = classified
        .iter()
        .map(|c| c.iter().map(|v| v.1).collect())
        .collect();
    let region_pixels: Vec<[usize; 4]> = regions
        .iter()
        .map(|r| {
            let mut count = [0; 4];
            for (i, &g) in r.iter().enumerate() {
                if hits[i].is_some() {
                    count[g] += 1;
                }
            }
            count
        })
        .collect();
    // One exposure per light, from the reference, for every image of that light.
    let exposures: Vec<f64> = references
        .iter()
        .map(|r| 0.85 / percentile(r, 0.99).max(1e-12))
        .collect();
    for (light, (reference, &exposure)) in
        scene.lights.iter().zip(references.iter().zip(&exposures))
    {
        write_png(
            &out.join(format!("render_{}_reference.png", light.name)),
            w,
            h,
            reference,
            exposure,
        )?;
    }

    let available: Vec<(&'static str, String, Option<Method>)> = RENDER_METHODS
        .iter()
        .map(|&(key, m, g)| (key, format!("{m} / {g}"), methods::find(m, g)))
        .collect();
    struct Job {
        method: usize,
        light: usize,
        spp: usize,
        rep: usize,
    }
    let mut jobs = Vec::new();
    for (mi, (_, _, m)) in available.iter().enumerate() {
        if m.is_none() {
            continue;
        }
        for light in 0..scene.lights.len() {
            for spp in 0..cfg.spps.len() {
                for rep in 0..cfg.reps {
                    jobs.push(Job {
                        method: mi,
                        light,
                        spp,
                        rep,
                    });
                }
            }
        }
    }
    // Heaviest jobs first so the threads finish together.
    jobs.sort_by_key(|j| std::cmp::Reverse(cfg.spps[j.spp]));
    let total_work: u64 = jobs.iter().map(|j| cfg.spps[j.spp] as u64).sum();
    let pb = progress::bar(jobs.len() as u64, "render");
    pb.set_message(format!("{} shadow rays", total_work * (w * h) as u64));
    let outputs = progress::par_map(jobs.len(), cfg.threads, &pb, |ji| {
        let job = &jobs[ji];
        let method = available[job.method]
            .2
            .expect("jobs exist only for available methods");
        let light = &scene.lights[job.light];
        let nl = emitting_normal(&light.tri);
        let area = light.tri.area();
        let n = cfg.spps[job.spp];
        let mut scratch = Scratch::default();
        let mut pts = Vec::with_capacity(n);
        let mut image = vec![0.0; w * h];
        let (mut sum_var, mut sum_var2, mut se) = (0.0, 0.0, 0.0);
        let mut se_region = [0.0; 4];
        // A toroidal shift of the pixel grid per repetition, so that table-driven
        // randomizations (the blue-noise tile) give independent repetitions too.
        let shift = hash32_pair(job.rep as u32, 0x5eed);
        for (i, hit) in hits.iter().enumerate() {
            let Some(hit) = hit else { continue };
            let (px, py) = ((i % w) as u32, (i / w) as u32);
            let r = Rand {
                seed: u64::from(hash32_pair(i as u32, (job.rep * 64 + job.spp) as u32)) << 16
                    | (job.rep as u64),
                pixel: [
                    px.wrapping_add(shift & 0xffff),
                    py.wrapping_add(shift >> 16),
                ],
            };
            method.points(r, n, &mut scratch, &mut pts);
            let (mut s1, mut s2) = (0.0, 0.0);
            for &b in &pts {
                let f = contribution(&scene, light, nl, area, hit, methods::to_f64(b));
                s1 += f;
                s2 += f * f;
            }
            let est = s1 / n as f64;
            image[i] = est;
            let e = est - references[job.light][i];
            se += e * e;
            se_region[regions[job.light][i]] += e * e;
            if n > 1 {
                // The variance of this pixel's mean, from its own samples.
                let v = (s2 - s1 * s1 / n as f64) / (n as f64 - 1.0) / n as f64;
                sum_var += v;
                sum_var2 += v * v;
            }
        }
        let pixels = hits.iter().filter(|h| h.is_some()).count().max(1) as f64;
        let counts = region_pixels[job.light];
        let by_region: [f64; 4] = std::array::from_fn(|g| se_region[g] / counts[g].max(1) as f64);
        (se / pixels, by_region, [se, sum_var, sum_var2], image)
    });
    let seconds = progress::done(&pb, started);

    let mut cells: Vec<Option<Vec<Vec<Cell>>>> = available
        .iter()
        .map(|(_, _, m)| {
            m.map(|_| {
                (0..scene.lights.len())
                    .map(|_| {
                        (0..cfg.spps.len())
                            .map(|_| Cell {
                                mse: vec![0.0; cfg.reps],
                                region_mse: vec![[0.0; 4]; cfg.reps],
                            })
                            .collect()
                    })
                    .collect()
            })
        })
        .collect();
    let mut check_sums = vec![[0.0f64; 3]; scene.lights.len()];
    for (job, (mse, by_region, sums, image)) in jobs.iter().zip(outputs) {
        if let Some(c) = &mut cells[job.method] {
            c[job.light][job.spp].mse[job.rep] = mse;
            c[job.light][job.spp].region_mse[job.rep] = by_region;
        }
        let (key, _, m) = &available[job.method];
        let light = &scene.lights[job.light];
        if job.rep == 0 {
            let stem = format!("render_{}_{}spp_{}", light.name, cfg.spps[job.spp], key);
            write_png(
                &out.join(format!("{stem}.png")),
                w,
                h,
                &image,
                exposures[job.light],
            )?;
            let err: Vec<f64> = image
                .iter()
                .zip(&references[job.light])
                .map(|(a, b)| (a - b).abs())
                .collect();
            write_png(
                &out.join(format!("{stem}_error.png")),
                w,
                h,
                &err,
                4.0 * exposures[job.light],
            )?;
        }
        let is_random = m.is_some_and(|m| m.generator.name == "random");
        if is_random && job.spp + 1 == cfg.spps.len() {
            for (acc, v) in check_sums[job.light].iter_mut().zip(sums) {
                *acc += v;
            }
        }
    }
    // With an exact reference, each squared error has mean v_i (the pixel's variance) and,
    // near-Gaussian, variance 2 v_i²: the ratio is 1 ± sqrt(2 Σ v_i²) / Σ v_i.
    let reference_check = check_sums
        .iter()
        .map(|&[se, v, v2]| (v > 0.0).then(|| (se / v, (2.0 * v2).sqrt() / v)))
        .collect();
    Ok(Results {
        methods: available
            .into_iter()
            .zip(cells)
            .map(|((key, label, _), cells)| MethodResult { key, label, cells })
            .collect(),
        lights: scene.lights.iter().map(|l| l.name).collect(),
        spps: cfg.spps.clone(),
        width: w,
        height: h,
        reps: cfg.reps,
        reference_check,
        region_pixels,
        seconds,
    })
}

pub fn percentile(v: &[f64], q: f64) -> f64 {
    let mut s: Vec<f64> = v.iter().copied().filter(|x| *x > 0.0).collect();
    if s.is_empty() {
        return 1.0;
    }
    s.sort_by(f64::total_cmp);
    s[((s.len() - 1) as f64 * q) as usize]
}
