//! Where Basu–Owen wins: the MSE ratio traditional / Basu–Owen for one unoccluded
//! receiver under an equilateral triangle light, against the light's size over its
//! height (`R/h`) and the receiver's horizontal offset over the size (`d/R`), for both
//! baselines; and the check of the linear-part law.
//!
//! The receiver sits at the origin facing up; the light is horizontal at height `h`,
//! circumradius `R = 1`, centroid at `(d, h, 0)`, emitting downwards. The integrand of
//! area sampling is `g = cos θ_r cos θ_l / r² · area`; its exact mean is Lambert's
//! closed form ([`cosine_integral`]).
//!
//! **The law.** With a Cranley–Patterson rotation, the `N = 4^k` points of base-4 van
//! der Corput put the same relative point `q` into every level-`k` sub-triangle; the
//! sub-triangles are homotheties of ratio `±2^-k`, and upright ones outnumber inverted
//! ones by `2^k`, so the linear part `L` of `g` leaves the error `∇L·(q − c)/N`, and
//! the variance over the rotation is `Var(L)/N²`. `Var(L)` is computed here from the
//! least-squares linear fit of `g` on the triangle (Gauss–Legendre), independently of
//! the sampler.

use crate::geometry::{V3, cosine_integral, triangle_mean};
use crate::progress;
use std::time::Instant;
use trisample::basu_owen;
use trisample::generators::pmj::{self, Variant};
use trisample::generators::pmj02bn_sampler::Pmj02BnSampler;
use trisample::generators::random::hash32_pair;
use trisample::square_root;

pub const R_OVER_H: [f64; 7] = [0.125, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0];
pub const D_OVER_R: [f64; 7] = [0.0, 0.25, 0.5, 1.0, 1.5, 2.0, 3.0];
pub const NS: [usize; 2] = [16, 64];
pub const BASELINES: [&str; 2] = ["pbrt-style", "fresh"];
/// Shared tables behind the pbrt-style rows (one is picked per repetition).
const TABLE_SEEDS: u64 = 8;

pub struct Cell {
    pub r_over_h: f64,
    pub d_over_r: f64,
    pub n: usize,
    /// MSE(traditional) / MSE(Basu–Owen), per baseline.
    pub ratio: [f64; 2],
    /// Measured Basu–Owen variance and the law's `Var(L)/N²`.
    pub bo_variance: f64,
    pub law: f64,
}

pub struct Map {
    pub cells: Vec<Cell>,
    pub reps: usize,
    pub seconds: f64,
}

/// The light of one map cell (`R = 1`).
fn light(r_over_h: f64, d_over_r: f64) -> [V3; 3] {
    let h = 1.0 / r_over_h;
    // A fixed orientation that is not symmetric about the offset's axis.
    let theta0: f64 = 0.3;
    std::array::from_fn(|k| {
        let t = theta0 + k as f64 * std::f64::consts::TAU / 3.0;
        V3(d_over_r + t.cos(), h, t.sin())
    })
}

/// `g` at barycentric `b` for the receiver at the origin facing up.
fn integrand(tri: &[V3; 3], area: f64, b: [f64; 3]) -> f64 {
    let p = tri[0] * b[0] + tri[1] * b[1] + tri[2] * b[2];
    let r2 = p.dot(p);
    // cos θ_r = p.y / r, cos θ_l = p.y / r (horizontal light, emitting down).
    p.1 * p.1 / (r2 * r2) * area
}

/// `Var(L)` of the least-squares linear part of `g` in `(b0, b1)` over the triangle.
fn linear_part_variance(tri: &[V3; 3], area: f64) -> f64 {
    let q = 48;
    let g = |b: [f64; 3]| integrand(tri, area, b);
    let mg = triangle_mean(q, g);
    let c0 = triangle_mean(q, |b| (b[0] - 1.0 / 3.0) * (g(b) - mg));
    let c1 = triangle_mean(q, |b| (b[1] - 1.0 / 3.0) * (g(b) - mg));
    // Covariance of (b0, b1) under the uniform triangle: 1/18 on the diagonal, -1/36 off.
    let (s00, s01, s11) = (1.0 / 18.0, -1.0 / 36.0, 1.0 / 18.0);
    let det = s00 * s11 - s01 * s01;
    (c0 * (s11 * c0 - s01 * c1) + c1 * (s00 * c1 - s01 * c0)) / det
}

pub fn run(reps: usize, threads: usize) -> Map {
    let started = Instant::now();
    let max_n = *NS.iter().max().expect("NS is not empty");
    // The shared tables of the pbrt-style baseline: one sequence each, `max_n` points.
    let tables: Vec<Vec<[u32; 2]>> = (0..TABLE_SEEDS)
        .map(|s| {
            let mut t = vec![[0u32; 2]; max_n];
            let mut scratch = vec![0u32; pmj::scratch_words(max_n, Variant::Pmj02Bn)];
            Pmj02BnSampler::tables_into(&mut t, &mut scratch, 1, 0x7ab1e + s as u32)
                .expect("a power-of-two table");
            t
        })
        .collect();
    let mut jobs = Vec::new();
    for &r in &R_OVER_H {
        for &d in &D_OVER_R {
            for &n in &NS {
                jobs.push((r, d, n));
            }
        }
    }
    let pb = progress::bar(jobs.len() as u64, "geometry map");
    let cells = progress::par_map(jobs.len(), threads, &pb, |ji| {
        let (r_over_h, d_over_r, n) = jobs[ji];
        let tri = light(r_over_h, d_over_r);
        let area = 0.5 * (tri[1] - tri[0]).cross(tri[2] - tri[0]).len();
        let exact = cosine_integral(&tri, V3(0.0, 0.0, 0.0), V3(0.0, 1.0, 0.0));
        let est = |pts: &mut dyn Iterator<Item = [f64; 3]>| {
            pts.map(|b| integrand(&tri, area, b)).sum::<f64>() / n as f64
        };
        let mut se = [0.0f64; 3]; // pbrt-style traditional, fresh traditional, Basu–Owen
        let (mut s1, mut s2) = (0.0, 0.0);
        let mut scratch = vec![0u32; pmj::scratch_words(n, Variant::Pmj02Bn)];
        let mut fresh = vec![[0u32; 2]; n];
        for rep in 0..reps {
            let h = hash32_pair(ji as u32, rep as u32);
            let pixel = [h & 0xffff, h >> 16];
            let table = &tables[rep % TABLE_SEEDS as usize][..n];
            let sampler = Pmj02BnSampler::new(table, 1, rep as u32).expect("a non-empty table");
            let pbrt = est(&mut sampler
                .pixel_2d(pixel, 2)
                .map(|u| square_root::sample(u).to_f64()));
            pmj::points_into(
                &mut fresh,
                &mut scratch,
                Variant::Pmj02Bn,
                // The crate's u32 seed (0.2): fold what was a 64-bit seed.
                hash32_pair(h, rep as u32),
            )
            .expect("a power-of-two count");
            let fr = est(&mut fresh.iter().map(|&u| square_root::sample(u).to_f64()));
            let bo = est(&mut sampler
                .pixel_1d(pixel, 2, n as u32)
                .map(|u| basu_owen::sample(u).to_f64()));
            for (acc, v) in se.iter_mut().zip([pbrt, fr, bo]) {
                *acc += (v - exact) * (v - exact);
            }
            s1 += bo;
            s2 += bo * bo;
        }
        let m = reps as f64;
        let bo_variance = (s2 - s1 * s1 / m) / (m - 1.0);
        Cell {
            r_over_h,
            d_over_r,
            n,
            ratio: [se[0] / se[2], se[1] / se[2]],
            bo_variance,
            law: linear_part_variance(&tri, area) / (n * n) as f64,
        }
    });
    let seconds = progress::done(&pb, started);
    Map {
        cells,
        reps,
        seconds,
    }
}

/// `baseline,n,r_over_h,d_over_r,ratio`, one row per cell and baseline.
pub fn csv(map: &Map) -> String {
    let mut s = String::from("baseline,n,r_over_h,d_over_r,ratio\n");
    for (bi, b) in BASELINES.iter().enumerate() {
        for c in &map.cells {
            s += &format!(
                "{b},{},{},{},{:.4}\n",
                c.n, c.r_over_h, c.d_over_r, c.ratio[bi]
            );
        }
    }
    s
}

/// The law check: measured Basu–Owen variance against `Var(L)/N²`, one row per cell.
pub fn law_csv(map: &Map) -> String {
    let mut s = String::from("n,r_over_h,d_over_r,bo_variance,linear_law,measured_over_law\n");
    for c in &map.cells {
        s += &format!(
            "{},{},{},{:.6e},{:.6e},{:.4}\n",
            c.n,
            c.r_over_h,
            c.d_over_r,
            c.bo_variance,
            c.law,
            c.bo_variance / c.law
        );
    }
    s
}

/// The map as Markdown tables (one per baseline and `N`) and the law's summary.
pub fn markdown(map: &Map) -> String {
    let mut s = format!(
        "MSE(traditional) / MSE(Basu–Owen) for one unoccluded receiver facing an equilateral light (circumradius R, height h, offset d), {} randomizations per cell; above 1 = Basu–Owen wins.\n\n",
        map.reps
    );
    for (bi, b) in BASELINES.iter().enumerate() {
        for &n in &NS {
            s += &format!("{b}, N = {n}:\n\n| R/h \\ d/R |");
            for d in D_OVER_R {
                s += &format!(" {d} |");
            }
            s += "\n|---|";
            s += &"---:|".repeat(D_OVER_R.len());
            s += "\n";
            for r in R_OVER_H {
                s += &format!("| {r} |");
                for d in D_OVER_R {
                    if let Some(c) = map
                        .cells
                        .iter()
                        .find(|c| c.n == n && c.r_over_h == r && c.d_over_r == d)
                    {
                        s += &format!(" {:.2} |", c.ratio[bi]);
                    }
                }
                s += "\n";
            }
            s += "\n";
        }
    }
    // The law where the linear part is not zero by symmetry (d > 0) and the light is
    // not wider than twice its height.
    let checked: Vec<f64> = map
        .cells
        .iter()
        .filter(|c| c.d_over_r > 0.0 && c.r_over_h <= 1.0)
        .map(|c| c.bo_variance / c.law)
        .collect();
    let (lo, hi) = checked
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    let mean = checked.iter().sum::<f64>() / checked.len().max(1) as f64;
    s += &format!(
        "The law: measured Basu–Owen variance over Var(linear part)/N² is {lo:.2} to {hi:.2} (mean {mean:.2}) over the {} cells with d/R > 0 and R/h ≤ 1 (`geometry_law.csv` has every cell; at d = 0 the equilateral light's symmetry makes the linear part vanish, and for wide lights curvature dominates). Wall time {:.1} s.\n",
        checked.len(),
        map.seconds
    );
    s
}

/// The map as an SVG heat map: one panel per baseline and `N`, cells coloured by
/// `log2(ratio)` (orange: Basu–Owen wins, blue: the traditional map wins), the ratio
/// written in each cell.
pub fn svg(map: &Map) -> String {
    let (cell, pad, top) = (44.0, 60.0, 40.0);
    let panel_w = pad + cell * D_OVER_R.len() as f64 + 20.0;
    let panel_h = top + cell * R_OVER_H.len() as f64 + 40.0;
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-family=\"sans-serif\" font-size=\"11\">\n",
        panel_w * 2.0,
        panel_h * 2.0 + 30.0
    );
    for (bi, b) in BASELINES.iter().enumerate() {
        for (ni, &n) in NS.iter().enumerate() {
            let (x0, y0) = (panel_w * ni as f64, panel_h * bi as f64);
            s += &format!(
                "<text x=\"{}\" y=\"{}\" font-size=\"13\">{b}, N = {n}: MSE(traditional)/MSE(Basu–Owen)</text>\n",
                x0 + 10.0,
                y0 + 20.0
            );
            for (ri, r) in R_OVER_H.iter().enumerate() {
                let y = y0 + top + cell * (R_OVER_H.len() - 1 - ri) as f64;
                s += &format!(
                    "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{r}</text>\n",
                    x0 + pad - 6.0,
                    y + cell / 2.0 + 4.0
                );
                for (di, d) in D_OVER_R.iter().enumerate() {
                    let Some(c) = map
                        .cells
                        .iter()
                        .find(|c| c.n == n && c.r_over_h == *r && c.d_over_r == *d)
                    else {
                        continue;
                    };
                    let v = c.ratio[bi];
                    let t = (v.log2() / 4.0).clamp(-1.0, 1.0);
                    let (rr, gg, bb) = if t >= 0.0 {
                        (255.0, 255.0 - 120.0 * t, 255.0 - 230.0 * t)
                    } else {
                        (255.0 + 215.0 * t, 255.0 + 120.0 * t, 255.0)
                    };
                    let x = x0 + pad + cell * di as f64;
                    s += &format!(
                        "<rect x=\"{x}\" y=\"{y}\" width=\"{cell}\" height=\"{cell}\" fill=\"rgb({:.0},{:.0},{:.0})\" stroke=\"white\"/><text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                        rr,
                        gg,
                        bb,
                        x + cell / 2.0,
                        y + cell / 2.0 + 4.0,
                        if v >= 10.0 {
                            format!("{v:.0}")
                        } else {
                            format!("{v:.2}")
                        }
                    );
                }
            }
            for (di, d) in D_OVER_R.iter().enumerate() {
                s += &format!(
                    "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{d}</text>\n",
                    x0 + pad + cell * (di as f64 + 0.5),
                    y0 + top + cell * R_OVER_H.len() as f64 + 14.0
                );
            }
            s += &format!(
                "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">d/R</text><text x=\"{}\" y=\"{}\" text-anchor=\"middle\">R/h</text>\n",
                x0 + pad + cell * D_OVER_R.len() as f64 / 2.0,
                y0 + top + cell * R_OVER_H.len() as f64 + 30.0,
                x0 + 18.0,
                y0 + top + cell * R_OVER_H.len() as f64 / 2.0
            );
        }
    }
    s += &format!(
        "<text x=\"10\" y=\"{}\">colour: log2 of the ratio, saturating at 16x; orange = Basu–Owen wins, blue = the traditional map wins</text>\n</svg>\n",
        panel_h * 2.0 + 20.0
    );
    s
}
