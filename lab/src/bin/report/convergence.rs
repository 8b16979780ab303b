//! RMSE against exact values over independent randomizations, for N = 4^1 … 4^k, with
//! least-squares slopes in log-log, for every mapping × generator pair.

use crate::geometry::{Tri, V3, clip_by_plane, cosine_integral, triangle_mean};
use crate::methods::{self, Method, Rand, Scratch};
use crate::progress;
use crate::svg;
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

pub type Fun = Arc<dyn Fn([f64; 3]) -> f64 + Send + Sync>;

/// An integrand on the reference triangle with its exact mean.
pub struct Integrand {
    pub name: &'static str,
    pub about: &'static str,
    pub f: Fun,
    pub exact: f64,
    /// How `exact` was obtained.
    pub exact_how: &'static str,
    /// An independent check of `exact` (high-order quadrature) where it applies.
    pub check: Option<f64>,
}

/// The light-like configuration shared with the spherical section: a triangular
/// emitter seen from a tilted receiver close to it.
pub struct LightSetup {
    pub light: Tri,
    pub x: V3,
    pub n: V3,
    /// The straight shadow edge: points `p` with `edge · (p - x) >= 0` are lit.
    pub edge: V3,
}

pub fn light_setup() -> LightSetup {
    LightSetup {
        light: Tri {
            a: V3(1.1, 1.0, 0.2),
            b: V3(-0.7, 0.8, 0.9),
            c: V3(-0.2, 1.2, -0.9),
        },
        x: V3(0.35, 0.0, 0.15),
        n: V3(0.25, 1.0, -0.15).normalized(),
        edge: V3(0.9, 0.1, -0.4).normalized(),
    }
}

impl LightSetup {
    /// The emitter's normal facing the receiver.
    pub fn light_normal(&self) -> V3 {
        let nl = self.light.unit_normal();
        if nl.dot(self.x - self.light.a) > 0.0 {
            nl
        } else {
            -nl
        }
    }

    /// `∫ cos θ dω` over the light seen from `x`, optionally cut by the shadow edge.
    pub fn exact(&self, shadowed: bool) -> f64 {
        let mut poly = clip_by_plane(&self.light.vertices(), self.x, self.n);
        if shadowed {
            poly = clip_by_plane(&poly, self.x, self.edge);
        }
        cosine_integral(&poly, self.x, self.n)
    }

    /// The area-sampling integrand whose mean over the triangle is [`Self::exact`]:
    /// `area · cos θ_r · cos θ_l / r²`.
    pub fn area_integrand(&self, shadowed: bool) -> Fun {
        let (tri, x, n, edge, nl, area) = (
            self.light,
            self.x,
            self.n,
            self.edge,
            self.light_normal(),
            self.light.area(),
        );
        Arc::new(move |b| {
            let p = tri.at(b);
            let d = p - x;
            let r2 = d.dot(d);
            let c = n.dot(d).max(0.0) * nl.dot(-d).max(0.0);
            if shadowed && edge.dot(d) < 0.0 {
                return 0.0;
            }
            area * c / (r2 * r2)
        })
    }
}

pub fn integrands() -> Vec<Integrand> {
    // Smooth: sin(a b0 + b b1); its mean over the triangle is
    // 2/b · (sin a / a − (sin a − sin b)/(a − b)) (integrate b1 first, then b0).
    let (a, b) = (3.0f64, 5.0f64);
    let smooth: Fun = Arc::new(move |p| (a * p[0] + b * p[1]).sin());
    let smooth_exact = 2.0 / b * (a.sin() / a - (a.sin() - b.sin()) / (a - b));
    // Discontinuous: the indicator of the half-plane b0 + 0.4142 b1 < 0.618, a straight
    // edge crossing CA at b0 = 0.618 and AB at b0 = 0.2038/0.5858: neither crossing nor
    // the slope is dyadic, so the edge is not aligned with any Basu–Owen cell or with the
    // elementary intervals of the 2-D nets. Its mean is the clipped polygon's area / (1/2).
    let (slope, cut) = (0.4142, 0.618);
    let edge: Fun = Arc::new(move |p| f64::from(u8::from(p[0] + slope * p[1] < cut)));
    let tri2d = [V3(1.0, 0.0, 0.0), V3(0.0, 1.0, 0.0), V3(0.0, 0.0, 0.0)];
    let clipped = clip_by_plane(&tri2d, V3(cut, 0.0, 0.0), V3(-1.0, -slope, 0.0));
    let edge_exact = 2.0 * shoelace(&clipped);
    let setup = light_setup();
    let light = setup.area_integrand(false);
    let shadowed = setup.area_integrand(true);
    let light_check = triangle_mean(400, &*light);
    vec![
        Integrand {
            name: "smooth",
            about: "sin(3 b0 + 5 b1)",
            check: Some(triangle_mean(60, &*smooth)),
            f: smooth,
            exact: smooth_exact,
            exact_how: "closed form",
        },
        Integrand {
            name: "edge",
            about: "indicator of b0 + 0.4142 b1 < 0.618 (a straight edge across the triangle)",
            f: edge,
            exact: edge_exact,
            exact_how: "area of the clipped polygon (shoelace)",
            check: None,
        },
        Integrand {
            name: "light",
            about: "area · cos θr · cos θl / r² for a triangular emitter near a tilted receiver",
            f: light,
            exact: setup.exact(false),
            exact_how: "Lambert's polygon formula",
            check: Some(light_check),
        },
        Integrand {
            name: "shadowed",
            about: "the light integrand cut by a straight shadow edge (a penumbra)",
            f: shadowed,
            exact: setup.exact(true),
            exact_how: "Lambert's formula on the clipped polygon",
            check: None,
        },
    ]
}

fn shoelace(poly: &[V3]) -> f64 {
    let mut s = 0.0;
    for i in 0..poly.len() {
        let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
        s += p.0 * q.1 - q.0 * p.1;
    }
    0.5 * s.abs()
}

/// Something that estimates several integrals from `n` points of randomization `r`.
pub trait Estimator: Sync {
    fn label(&self) -> String;
    /// `out[k]` = the estimate of integral `k`.
    fn estimate(&self, r: Rand, n: usize, out: &mut [f64]);
}

/// A planar method averaging the triangle integrands.
pub struct Planar<'a> {
    pub method: Method,
    pub integrands: &'a [Integrand],
}

impl Estimator for Planar<'_> {
    fn label(&self) -> String {
        self.method.label()
    }
    fn estimate(&self, r: Rand, n: usize, out: &mut [f64]) {
        let mut scratch = Scratch::default();
        let mut pts = Vec::with_capacity(n);
        self.method.points(r, n, &mut scratch, &mut pts);
        out.iter_mut().for_each(|o| *o = 0.0);
        for &b in &pts {
            let b = methods::to_f64(b);
            for (o, f) in out.iter_mut().zip(self.integrands) {
                *o += (f.f)(b);
            }
        }
        out.iter_mut().for_each(|o| *o /= n as f64);
    }
}

/// RMSE table: `rmse[estimator][integral][size]`.
pub struct Table {
    pub labels: Vec<String>,
    pub integrals: Vec<&'static str>,
    pub ns: Vec<usize>,
    pub reps: usize,
    pub rmse: Vec<Vec<Vec<f64>>>,
    pub seconds: f64,
}

impl Table {
    /// The least-squares slope of log RMSE against log N over every size.
    pub fn slope(&self, e: usize, k: usize) -> f64 {
        fit_slope(&self.ns, &self.rmse[e][k])
    }
}

pub fn fit_slope(ns: &[usize], ys: &[f64]) -> f64 {
    let pts: Vec<(f64, f64)> = ns
        .iter()
        .zip(ys)
        .filter(|(_, y)| **y > 0.0 && y.is_finite())
        .map(|(&n, &y)| ((n as f64).ln(), y.ln()))
        .collect();
    let m = pts.len() as f64;
    if pts.len() < 2 {
        return f64::NAN;
    }
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / m;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / m;
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    sxy / sxx
}

/// What a study measures: integrals with exact values, sizes and randomizations.
pub struct Study<'a> {
    /// The progress bar's label.
    pub what: &'a str,
    /// Separates this study's randomizations from the others'.
    pub salt: u32,
    pub integrals: Vec<&'static str>,
    pub exact: &'a [f64],
    pub ns: &'a [usize],
    pub reps: usize,
    pub threads: usize,
}

/// Runs every estimator for every size over `reps` randomizations.
pub fn measure(study: Study, estimators: &[&dyn Estimator]) -> Table {
    let Study {
        what,
        salt,
        integrals,
        exact,
        ns,
        reps,
        threads,
    } = study;
    let started = Instant::now();
    const CHUNK: usize = 16;
    let chunks = reps.div_ceil(CHUNK);
    let pb = progress::bar((estimators.len() * chunks) as u64, what);
    let sums = progress::par_map(estimators.len() * chunks, threads, &pb, |job| {
        let (e, chunk) = (job / chunks, job % chunks);
        let mut sq = vec![vec![0.0; ns.len()]; exact.len()];
        let mut out = vec![0.0; exact.len()];
        for rep in chunk * CHUNK..((chunk + 1) * CHUNK).min(reps) {
            for (j, &n) in ns.iter().enumerate() {
                estimators[e].estimate(Rand::replicate(salt ^ j as u32, rep as u32), n, &mut out);
                for k in 0..exact.len() {
                    let err = out[k] - exact[k];
                    sq[k][j] += err * err;
                }
            }
        }
        sq
    });
    let mut rmse = vec![vec![vec![0.0; ns.len()]; exact.len()]; estimators.len()];
    for (job, sq) in sums.into_iter().enumerate() {
        let e = job / chunks;
        for k in 0..exact.len() {
            for j in 0..ns.len() {
                rmse[e][k][j] += sq[k][j];
            }
        }
    }
    for r in rmse.iter_mut().flatten().flatten() {
        *r = (*r / reps as f64).sqrt();
    }
    Table {
        labels: estimators.iter().map(|e| e.label()).collect(),
        integrals,
        ns: ns.to_vec(),
        reps,
        rmse,
        seconds: progress::done(&pb, started),
    }
}

/// The planar convergence study over every method in the tables.
pub fn run(
    ns: &[usize],
    reps: usize,
    threads: usize,
    out: &Path,
) -> std::io::Result<(Table, Vec<Integrand>)> {
    let integrands = integrands();
    let methods = methods::all_methods();
    let planar: Vec<Planar> = methods
        .iter()
        .map(|&method| Planar {
            method,
            integrands: &integrands,
        })
        .collect();
    let estimators: Vec<&dyn Estimator> = planar.iter().map(|p| p as &dyn Estimator).collect();
    let exact: Vec<f64> = integrands.iter().map(|i| i.exact).collect();
    let names = integrands.iter().map(|i| i.name).collect();
    let study = Study {
        what: "convergence",
        salt: 0xc0417e,
        integrals: names,
        exact: &exact,
        ns,
        reps,
        threads,
    };
    let table = measure(study, &estimators);
    write_plots(&table, "convergence", out)?;
    Ok((table, integrands))
}

/// One log-log SVG per integral, every estimator a curve, slopes in the legend.
pub fn write_plots(table: &Table, stem: &str, out: &Path) -> std::io::Result<()> {
    for (k, name) in table.integrals.iter().enumerate() {
        let series: Vec<svg::Series> = table
            .labels
            .iter()
            .enumerate()
            .map(|(e, label)| svg::Series {
                name: format!("{label} ({:+.2})", table.slope(e, k)),
                points: table
                    .ns
                    .iter()
                    .zip(&table.rmse[e][k])
                    .map(|(&n, &y)| [n as f64, y])
                    .collect(),
            })
            .collect();
        let title = format!(
            "{name}: RMSE over {} randomizations (slope in brackets)",
            table.reps
        );
        std::fs::write(
            out.join(format!("{stem}_{name}.svg")),
            svg::loglog(&title, "N (points)", "RMSE", &series),
        )?;
    }
    Ok(())
}
