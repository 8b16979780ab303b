//! Triangle lights as pbrt-v4 samples them: the solid-angle gates, the bilinear warp by
//! the receiver's cosines, Arvo's spherical triangle, and the same with Basu–Owen's
//! points in place of the 2-D sample.
//!
//! | item | what |
//! |---|---|
//! | [`sample_bilinear`] / [`invert_bilinear`] / [`bilinear_pdf`] | the bilinear warp of the unit square by four corner weights (pbrt-v4 `SampleBilinear`, `InvertBilinearSample`, `BilinearPDF`) |
//! | [`TriangleLightSampler`] | one shading point and one triangle light: gates, warp weights, samples and the density in solid angle |
//!
//! # What pbrt-v4 does (`Triangle::Sample(ctx, u)`, `Triangle::PDF(ctx, wi)`)
//!
//! - **Gates.** With `Ω` the solid angle the light subtends at the receiver: below
//!   [`MIN_SPHERICAL_SAMPLE_AREA`] (3·10⁻⁴ sr) or above [`MAX_SPHERICAL_SAMPLE_AREA`]
//!   (6.22 sr) it samples the light *by area*, with Heitz's low-distortion map of `u`
//!   (`SampleUniformTriangle`), and converts the density to solid angle,
//!   `r² / (A·|cos θ_l|)`.
//! - **Warp.** Otherwise, when the receiver has a (shading) normal `n`, it warps `u` by
//!   [`sample_bilinear`] with the corner weights `max(0.01, |n·ω|)` at the directions
//!   `ω` to the vertices the corners of the square map to: `(0, 0)` and `(1, 0)` go to
//!   vertex `b` of Arvo's construction, `(0, 1)` to `a`, `(1, 1)` to `c`. The warp
//!   approximates the `cos θ` factor of the integrand, so the sample density is
//!   roughly proportional to it.
//! - **Arvo.** The warped point goes through Arvo's map
//!   ([`SphericalTriangle::sample`]); the density is
//!   `bilinear_pdf(u', w) / Ω` with `u'` the warped point (for a direction: its inverse
//!   under Arvo's map).
//!
//! The Basu–Owen form ([`TriangleLightSampler::sample_basu_owen`]) keeps the gates and
//! the warp and replaces the 2-D sample: one `u32` → [`basu_owen::sample`] (a point of
//! the reference triangle) → [`low_distortion::invert`] (the unit square, exact) →
//! the bilinear warp → Arvo, which is [`SphericalTriangle::sample_basu_owen`] with the
//! warp between its last two steps. Its square point is uniform on the square, as the
//! 2-D sample is, so its density is the same function: [`TriangleLightSampler::pdf`]
//! serves both. Outside the gates it samples the area with [`basu_owen::sample`]. The
//! warp does not keep the Basu–Owen cells' equal solid angles (it makes their
//! probabilities equal instead: each cell of the square keeps its probability `4^-k`
//! under any warp), which is what importance sampling wants.
//!
//! # Computation and precision
//!
//! Inputs and outputs are `f32`; the geometry (directions, areas, distances, the plane)
//! is computed in `f64` and the warp in `f64`, then rounded to `f32` once. The spherical
//! triangle is [`SphericalTriangle::new`]'s: for a well-conditioned one its solid angle
//! and samples come from the `f32` fast path (within
//! [`FAST_PATH_BOUND`](crate::spherical::FAST_PATH_BOUND)). The square
//! point enters [`SphericalTriangle::sample_f32`] as `f32` (24 bits), so the Basu–Owen
//! form keeps its cells to about level 11 (4^11 samples per pixel), far beyond a
//! renderer's sample counts. No allocation, no panic, no `unsafe`.
//!
//! The vertex each corner maps to follows the relabelling of
//! [`SphericalTriangle::new`] (a side longer than about 165.6° becomes Arvo's side
//! `ac`), recomputed here from the public vertices; a test checks it against
//! [`SphericalTriangle::sample`]. Were the two to disagree, samples and densities would
//! stay consistent (unbiased), only the warp would fit the cosine less well.
//!
//! # Every input
//!
//! - **NaN or infinite** coordinates of the receiver or the normal: the sampler is
//!   [`Strategy::None`]: no sample (`None`), density 0. The light's are refused once,
//!   by [`Triangle::new`].
//! - **Zero normal** (all three components zero, as pbrt's `ns == 0` for a point in a
//!   medium): no warp, the density is `1/Ω` (pbrt-v4 does the same). The normal need
//!   not be unit length; it is normalized in `f64`.
//! - **Degenerate light** (zero area: coincident or collinear vertices, in `f64`):
//!   [`Strategy::None`].
//! - **Receiver on the light's plane** (its signed distance to the plane, in `f64`
//!   from the `f32` inputs, exactly zero; at a vertex or inside the light included):
//!   [`Strategy::None`]; every direction to the light grazes it, so it sends no light
//!   there. Just off the plane, `Ω` is near 0 (outside the light) or near `2π` (over
//!   it) and the gates pick area sampling, as in pbrt.
//! - **Samples** outside `[0, 1)` are clamped into it, NaN to 0 (a `u32` is always a
//!   sample).
//! - **A sample whose density or distance is not finite and positive** in `f32` (a
//!   grazing direction, an overflowing coordinate) is `None`, as pbrt-v4 returns no
//!   sample for an infinite density. Coordinates whose differences overflow `f32` are
//!   handled in `f64`; only the results must fit in `f32`.
//! - **[`pdf`](TriangleLightSampler::pdf) of a direction** that misses the light (the
//!   ray from the receiver does not cross the triangle), or is zero or not finite: 0.
//!
//! # Example
//!
//! ```
//! use trisample::Triangle;
//! use trisample::light_sampling::{Strategy, TriangleLightSampler, bilinear_pdf, sample_bilinear};
//!
//! // The bilinear warp: more samples towards the heavier corners, density 4·bilerp/Σw.
//! let w = [1.0, 1.0, 0.01, 3.0];
//! let p = sample_bilinear([0.5, 0.5], w);
//! assert!(p[1] > 0.5 && bilinear_pdf(p, w) > 0.0);
//!
//! // A light 1 above a receiver on the ground, facing down: pbrt-v4's spherical branch.
//! let light = Triangle::new([[-1.0, 1.0, -1.0], [1.0, 1.0, -1.0], [0.0, 1.0, 1.0]])?;
//! let s = TriangleLightSampler::new(&light, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
//! assert_eq!(s.strategy(), Strategy::Spherical);
//! let x = s.sample([0.3, 0.7]).expect("a sample");
//! assert!((x.point[1] - 1.0).abs() < 1e-6 && x.direction[1] > 0.0);
//! assert!((s.pdf(x.direction) - x.pdf).abs() < 1e-4 * x.pdf);
//! // The Basu–Owen form: one u32 per sample, the same density.
//! let y = s.sample_basu_owen(0x9e37_79b9).expect("a sample");
//! assert!((s.pdf(y.direction) - y.pdf).abs() < 1e-4 * y.pdf);
//! // Far away (Ω < 3e-4 sr): area sampling.
//! let far = TriangleLightSampler::new(&light, [0.0, -300.0, 0.0], [0.0, 1.0, 0.0]);
//! assert_eq!(far.strategy(), Strategy::Area);
//! // On the light's plane: nothing to sample.
//! let on = TriangleLightSampler::new(&light, [5.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
//! assert!(on.sample([0.5, 0.5]).is_none() && on.pdf([1.0, 0.0, 0.0]) == 0.0);
//! # Ok::<(), trisample::Error>(())
//! ```

use crate::Triangle;
use crate::spherical::SphericalTriangle;
use crate::triangle::{basu_owen, low_distortion};
use crate::vector::{V3, axpy, cross, dot, narrow, sub, widen};

/// Below this solid angle (steradians) pbrt-v4 samples a triangle by area, not by solid
/// angle (`MinSphericalSampleArea`).
pub const MIN_SPHERICAL_SAMPLE_AREA: f32 = 3e-4;

/// Above this solid angle (steradians) pbrt-v4 samples a triangle by area, not by solid
/// angle (`MaxSphericalSampleArea`).
pub const MAX_SPHERICAL_SAMPLE_AREA: f32 = 6.22;

/// The smallest corner weight of pbrt-v4's cosine warp: `max(0.01, |n·ω|)`, so that a
/// corner below the horizon still gets samples.
pub const MIN_COSINE_WEIGHT: f32 = 0.01;

/// The largest `f32` below one (pbrt's `OneMinusEpsilon`).
const F32_BELOW_ONE: f32 = 1.0 - f32::EPSILON / 2.0;

type V = V3;

// Not `crate::vector::normalize`: this one divides each component by the length (that
// one multiplies by its reciprocal, a rounding apart, and checks every component for
// NaN), so switching would move the light samples' bits; it stays here.
/// `v / |v|` without overflow or underflow (scaled by its largest component first).
fn unit(v: V) -> Option<V> {
    let m = v[0].abs().max(v[1].abs()).max(v[2].abs());
    if !(m > 0.0 && m.is_finite()) {
        return None;
    }
    let s = v.map(|x| x / m);
    let l = libm::sqrt(dot(s, s));
    Some(s.map(|x| x / l))
}

/// A sample coordinate in `[0, 1)`, NaN to 0.
fn clamp_unit(u: f32) -> f64 {
    if u.is_nan() || u <= 0.0 {
        0.0
    } else {
        f64::from(u.min(F32_BELOW_ONE))
    }
}

/// `[0, 1)` in `f64` to `[0, 1)` in `f32`, never rounding up to 1.
#[allow(clippy::cast_possible_truncation)] // rounding to f32 is the point
fn to_unit_f32(u: f64) -> f32 {
    if u.is_nan() || u <= 0.0 {
        return 0.0;
    }
    (u as f32).min(F32_BELOW_ONE)
}

/// A corner weight as the warp reads it: negative and NaN to 0, `+∞` to `f32::MAX`.
fn weight(w: f32) -> f64 {
    if w.is_nan() || w <= 0.0 {
        0.0
    } else {
        f64::from(w.min(f32::MAX))
    }
}

fn lerp(t: f64, a: f64, b: f64) -> f64 {
    (1.0 - t) * a + t * b
}

/// A sample of the density `∝ lerp(x, a, b)` on `[0, 1)` (`a, b ≥ 0`; uniform when
/// both are 0), in the stable form `u·(a + b) / (a + √lerp(u, a², b²))`.
fn sample_linear(u: f64, a: f64, b: f64) -> f64 {
    if a + b <= 0.0 {
        return u;
    }
    if u == 0.0 && a == 0.0 {
        return 0.0;
    }
    let x = u * (a + b) / (a + libm::sqrt(lerp(u, a * a, b * b)));
    x.clamp(0.0, 1.0)
}

/// The CDF of that density at `x` in `[0, 1]`: `x·(a·(2 - x) + b·x) / (a + b)`.
fn invert_linear(x: f64, a: f64, b: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    if a + b <= 0.0 {
        return x;
    }
    x * (a * (2.0 - x) + b * x) / (a + b)
}

fn sample_bilinear_f64([u0, u1]: [f64; 2], w: [f64; 4]) -> [f64; 2] {
    let y = sample_linear(u1, w[0] + w[1], w[2] + w[3]);
    let x = sample_linear(u0, lerp(y, w[0], w[2]), lerp(y, w[1], w[3]));
    [x, y]
}

fn bilinear_pdf_f64([x, y]: [f64; 2], w: [f64; 4]) -> f64 {
    if !((0.0..=1.0).contains(&x) && (0.0..=1.0).contains(&y)) {
        return 0.0;
    }
    let sum = w[0] + w[1] + w[2] + w[3];
    if sum <= 0.0 {
        return 1.0;
    }
    4.0 * ((1.0 - x) * (1.0 - y) * w[0]
        + x * (1.0 - y) * w[1]
        + (1.0 - x) * y * w[2]
        + x * y * w[3])
        / sum
}

/// The bilinear warp of the unit square: a sample `u` (clamped into `[0, 1)²`, NaN to 0)
/// to a point of `[0, 1)²` with density [`bilinear_pdf`], proportional to the bilinear
/// interpolation of the corner weights `w = [w(0,0), w(1,0), w(0,1), w(1,1)]` (pbrt-v4's
/// order). It samples `y` from the marginal `∝ (1 - y)(w₀ + w₁) + y(w₂ + w₃)`, then
/// `x` from the conditional at that `y`, each by inverting a linear CDF.
///
/// Weights are clamped to `[0, f32::MAX]` (negative and NaN to 0); with all of them 0
/// the warp is the identity. Computed in `f64`, rounded to `f32` (never up to 1).
#[must_use]
pub fn sample_bilinear(u: [f32; 2], w: [f32; 4]) -> [f32; 2] {
    sample_bilinear_f64(u.map(clamp_unit), w.map(weight)).map(to_unit_f32)
}

/// The inverse of [`sample_bilinear`]: the sample `u` that warps to the point `p`
/// (coordinates clamped into `[0, 1]`, NaN to 0), that is, the marginal CDF of `y` and
/// the conditional CDF of `x`. Results in `[0, 1)`; weights as in [`sample_bilinear`].
#[must_use]
pub fn invert_bilinear(p: [f32; 2], w: [f32; 4]) -> [f32; 2] {
    let [x, y] = p.map(|c| if c.is_nan() { 0.0 } else { f64::from(c) });
    let w = w.map(weight);
    let y = y.clamp(0.0, 1.0);
    [
        invert_linear(x, lerp(y, w[0], w[2]), lerp(y, w[1], w[3])),
        invert_linear(y, w[0] + w[1], w[2] + w[3]),
    ]
    .map(to_unit_f32)
}

/// The density of [`sample_bilinear`] at `p`: `4·bilerp(p, w) / (w₀ + w₁ + w₂ + w₃)`
/// on `[0, 1]²`, 0 outside it (and for NaN), 1 when every weight is 0. Weights as in
/// [`sample_bilinear`].
#[must_use]
#[allow(clippy::cast_possible_truncation)] // rounding to f32 is the point
pub fn bilinear_pdf(p: [f32; 2], w: [f32; 4]) -> f32 {
    bilinear_pdf_f64(p.map(f64::from), w.map(weight)) as f32
}

/// How a [`TriangleLightSampler`] samples its light.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Strategy {
    /// By area (Heitz's low-distortion map, or Basu–Owen's for
    /// [`sample_basu_owen`](TriangleLightSampler::sample_basu_owen)): the solid angle
    /// is outside [`MIN_SPHERICAL_SAMPLE_AREA`]..=[`MAX_SPHERICAL_SAMPLE_AREA`].
    Area,
    /// By solid angle: the bilinear cosine warp (when the normal is not zero), then
    /// Arvo's map.
    Spherical,
    /// Nothing to sample: a non-finite receiver or normal, a degenerate light, or a
    /// receiver on the light's plane (module docs).
    None,
}

/// One light sample, seen from the receiver.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct LightSample {
    /// The point on the light.
    pub point: [f32; 3],
    /// The unit direction from the receiver to [`point`](Self::point).
    pub direction: [f32; 3],
    /// The distance from the receiver to [`point`](Self::point) (finite, positive).
    pub distance: f32,
    /// The sample's density with respect to solid angle at the receiver (finite,
    /// positive).
    pub pdf: f32,
}

/// pbrt-v4's sampling of one triangle light from one receiving point: the gates, the
/// cosine warp's weights and Arvo's spherical triangle, computed once by
/// [`new`](Self::new) for any number of samples (module docs: what it does, and what
/// it does with every input).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct TriangleLightSampler {
    vertices: [V; 3],
    receiver: V,
    /// The light's unit normal (either side) and area.
    plane: V,
    area: f64,
    solid_angle: f32,
    strategy: Strategy,
    spherical: Option<SphericalTriangle>,
    /// The warp's corner weights; `None` for a zero normal (no warp).
    weights: Option<[f32; 4]>,
}

impl TriangleLightSampler {
    /// The sampler of the triangle light `light` from the point `receiver` with the
    /// (shading) normal `normal` (any length; zero for no cosine warp). Never fails: an
    /// input with nothing to sample gives [`Strategy::None`] (module docs). The light's
    /// vertices are finite ([`Triangle::new`] refuses the others).
    #[must_use]
    pub fn new(light: &Triangle<3>, receiver: [f32; 3], normal: [f32; 3]) -> Self {
        let vertices = light.vertices().map(widen);
        let x = widen(receiver);
        let mut s = Self {
            vertices,
            receiver: x,
            plane: [0.0; 3],
            area: 0.0,
            solid_angle: 0.0,
            strategy: Strategy::None,
            spherical: None,
            weights: None,
        };
        let finite = receiver.iter().chain(&normal).all(|c| c.is_finite());
        if !finite {
            return s;
        }
        let [a, b, c] = vertices;
        let n = cross(sub(b, a), sub(c, a));
        let Some(plane) = unit(n) else {
            return s; // degenerate light (or its area overflows f64: impossible from f32)
        };
        let area = 0.5 * libm::sqrt(dot(n, n));
        if dot(plane, sub(x, a)) == 0.0 {
            return s; // on the light's plane
        }
        // Unit directions to the vertices, in f64 and then f32: no overflow.
        let mut dirs = [[0.0f32; 3]; 3];
        for (d, v) in dirs.iter_mut().zip(vertices) {
            match unit(sub(v, x)) {
                Some(u) => *d = narrow(u),
                None => return s,
            }
        }
        let Ok(t) = SphericalTriangle::new(dirs) else {
            return s;
        };
        s.plane = plane;
        s.area = area;
        s.solid_angle = t.solid_angle();
        s.strategy =
            if (MIN_SPHERICAL_SAMPLE_AREA..=MAX_SPHERICAL_SAMPLE_AREA).contains(&s.solid_angle) {
                Strategy::Spherical
            } else {
                Strategy::Area
            };
        // A zero normal: no warp (pbrt-v4's `ns == 0`).
        if let Some(nrm) = unit(widen(normal)) {
            let [va, vb, vc] = arvo_corners(t.vertices());
            #[allow(clippy::cast_possible_truncation)] // f32 weights, as pbrt
            let cos = |v: [f32; 3]| (dot(nrm, widen(v)).abs() as f32).max(MIN_COSINE_WEIGHT);
            s.weights = Some([cos(vb), cos(vb), cos(va), cos(vc)]);
        }
        s.spherical = Some(t);
        s
    }

    /// Which branch the gates chose (or [`Strategy::None`]).
    #[must_use]
    pub const fn strategy(&self) -> Strategy {
        self.strategy
    }

    /// The solid angle the light subtends at the receiver (steradians; 0 for
    /// [`Strategy::None`]).
    #[must_use]
    pub const fn solid_angle(&self) -> f32 {
        self.solid_angle
    }

    /// The cosine warp's corner weights `[w(0,0), w(1,0), w(0,1), w(1,1)]` (for
    /// [`sample_bilinear`]); `None` without a warp (a zero normal, or
    /// [`Strategy::None`]). Used by [`Strategy::Spherical`] only.
    #[must_use]
    pub const fn weights(&self) -> Option<[f32; 4]> {
        self.weights
    }

    /// pbrt-v4's sample for the 2-D sample `u` (clamped into `[0, 1)²`, NaN to 0):
    /// `None` for [`Strategy::None`] and for a sample whose density or distance is not
    /// finite and positive (module docs).
    #[must_use]
    pub fn sample(&self, u: [f32; 2]) -> Option<LightSample> {
        let u = u.map(clamp_unit);
        match self.strategy {
            Strategy::None => None,
            Strategy::Area => {
                // Heitz's low-distortion map (pbrt-v4's SampleUniformTriangle).
                let (b0, b1) = if u[0] < u[1] {
                    let b0 = 0.5 * u[0];
                    (b0, u[1] - b0)
                } else {
                    let b1 = 0.5 * u[1];
                    (u[0] - b1, b1)
                };
                self.area_sample([b0, b1, 1.0 - b0 - b1])
            }
            Strategy::Spherical => self.spherical_sample(u),
        }
    }

    /// The Basu–Owen form of [`sample`](Self::sample) for one `u32` sample: the same
    /// gates and warp, with the square point of [`basu_owen::sample`] →
    /// [`low_distortion::invert`] in place of `u` (by area: [`basu_owen::sample`]'s
    /// barycentric coordinates). Its density is [`pdf`](Self::pdf) too.
    #[must_use]
    pub fn sample_basu_owen(&self, u: u32) -> Option<LightSample> {
        let b = basu_owen::sample(u);
        match self.strategy {
            Strategy::None => None,
            Strategy::Area => self.area_sample(b.to_f64()),
            Strategy::Spherical => {
                let square = low_distortion::invert(b).map(|x| f64::from(x) / 4_294_967_296.0);
                self.spherical_sample(square)
            }
        }
    }

    /// The density, with respect to solid angle at the receiver, with which
    /// [`sample`](Self::sample) and [`sample_basu_owen`](Self::sample_basu_owen) return
    /// the direction `direction` (any length): 0 when the ray from the receiver misses
    /// the light, for a zero or non-finite direction, and for [`Strategy::None`].
    #[must_use]
    #[allow(clippy::cast_possible_truncation)] // rounding to f32 is the point
    pub fn pdf(&self, direction: [f32; 3]) -> f32 {
        let Some(t) = self.spherical.as_ref() else {
            return 0.0;
        };
        if !direction.iter().all(|c| c.is_finite()) {
            return 0.0;
        }
        let Some(d) = unit(widen(direction)) else {
            return 0.0;
        };
        let Some(r) = self.hit(d) else {
            return 0.0;
        };
        let p = match self.strategy {
            Strategy::None => 0.0,
            Strategy::Area => {
                let cos = dot(self.plane, d).abs();
                r * r / (self.area * cos)
            }
            Strategy::Spherical => {
                let omega = f64::from(t.pdf(narrow(d)));
                match self.weights {
                    None => omega,
                    Some(w) => {
                        let u = t.invert_f32(narrow(d)).map(f64::from);
                        omega * bilinear_pdf_f64(u, w.map(weight))
                    }
                }
            }
        };
        let p = p as f32;
        if p.is_finite() && p > 0.0 { p } else { 0.0 }
    }

    /// The distance along the unit direction `d` from the receiver to the light, if the
    /// ray crosses the triangle (edges included).
    fn hit(&self, d: V) -> Option<f64> {
        let [a, b, c] = self.vertices;
        let x = self.receiver;
        // The signs of the ray's side of each edge (scalar triple products).
        let (pa, pb, pc) = (sub(a, x), sub(b, x), sub(c, x));
        let s0 = dot(d, cross(pb, pc));
        let s1 = dot(d, cross(pc, pa));
        let s2 = dot(d, cross(pa, pb));
        let inside = (s0 >= 0.0 && s1 >= 0.0 && s2 >= 0.0) || (s0 <= 0.0 && s1 <= 0.0 && s2 <= 0.0);
        let denom = dot(self.plane, d);
        let t = dot(self.plane, pa) / denom;
        (inside && t > 0.0 && t.is_finite()).then_some(t)
    }

    /// The sample at barycentric coordinates `bary` of the light, by area.
    fn area_sample(&self, bary: [f64; 3]) -> Option<LightSample> {
        let [a, b, c] = self.vertices;
        let p: V = core::array::from_fn(|k| bary[0] * a[k] + bary[1] * b[k] + bary[2] * c[k]);
        let w = sub(p, self.receiver);
        let d = unit(w)?;
        let r = dot(w, d);
        let cos = dot(self.plane, d).abs();
        let pdf = r * r / (self.area * cos);
        finish(narrow(p), narrow(d), r, pdf)
    }

    /// The sample of the square point `u` in `[0, 1)²`: warp, Arvo, the plane.
    fn spherical_sample(&self, u: [f64; 2]) -> Option<LightSample> {
        let t = self.spherical.as_ref()?;
        let (u, warp_pdf) = match self.weights {
            None => (u, 1.0),
            Some(w) => {
                let w = w.map(weight);
                let v = sample_bilinear_f64(u, w);
                (v, bilinear_pdf_f64(v, w))
            }
        };
        let dir = t.sample_f32(u.map(to_unit_f32));
        let pdf = f64::from(t.pdf(dir)) * warp_pdf;
        let d = unit(widen(dir))?;
        let denom = dot(self.plane, d);
        let r = dot(self.plane, sub(self.vertices[0], self.receiver)) / denom;
        let p = axpy(self.receiver, r, d);
        finish(narrow(p), narrow(d), r, pdf)
    }
}

/// The sample, if its distance and density are finite and positive in `f32`.
#[allow(clippy::cast_possible_truncation)] // rounding to f32 is the point
fn finish(point: [f32; 3], direction: [f32; 3], r: f64, pdf: f64) -> Option<LightSample> {
    let (distance, pdf) = (r as f32, pdf as f32);
    let ok = |v: f32| v.is_finite() && v > 0.0;
    (ok(distance) && ok(pdf) && point.iter().all(|c| c.is_finite())).then_some(LightSample {
        point,
        direction,
        distance,
        pdf,
    })
}

/// The vertices `[a, b, c]` of Arvo's construction in [`SphericalTriangle::sample`]
/// for the unit vertices `v`: the caller's order, or its cyclic relabelling that makes
/// a side longer than about 165.6° (unit end points adding up to less than 0.25) the
/// side `ac` (as [`SphericalTriangle::new`] does; a test checks the two agree).
fn arvo_corners(v: [[f32; 3]; 3]) -> [[f32; 3]; 3] {
    let h = v.map(|x| unit(widen(x)).unwrap_or([0.0; 3]));
    let chord = |i: usize, j: usize| {
        let s = [h[i][0] + h[j][0], h[i][1] + h[j][1], h[i][2] + h[j][2]];
        libm::sqrt(dot(s, s))
    };
    let c = [chord(0, 1), chord(1, 2), chord(2, 0)];
    let (most, shortest) = if c[0] <= c[1] && c[0] <= c[2] {
        (0, c[0])
    } else if c[1] <= c[2] {
        (1, c[1])
    } else {
        (2, c[2])
    };
    let [v0, v1, v2] = v;
    if shortest >= 0.25 {
        return v;
    }
    // Pair (0, 1) becomes (c, a): a = v1; pair (1, 2): a = v2; pair (2, 0): a = v0.
    match most {
        0 => [v1, v2, v0],
        1 => [v2, v0, v1],
        _ => v,
    }
}
