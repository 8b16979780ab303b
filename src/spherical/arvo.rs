//! Arvo's area-preserving map of the unit square onto a spherical triangle, its inverse
//! and density (the formulas and their care are in the [module docs](super)). Everything
//! is computed in `f64` from the `f32` inputs and rounded to `f32` once, at the end.

use super::{Method, SphericalTriangle};
use crate::sample_format::{clamp_unit_f32, sample_from_f64};
use crate::vector::{
    V3, add, cross, dot, length, narrow, normalize, scale, sub, tangent_towards, widen,
};

/// `p + (cos θ - 1)·p + sin θ·t`: the point at angle `θ` from the unit vector `p` along
/// the unit tangent `t`, written as a correction to `p` (exact for small `θ`).
fn rotate(p: V3, t: V3, theta: f64) -> V3 {
    let s = libm::sin(0.5 * theta);
    add(p, add(scale(p, -2.0 * s * s), scale(t, libm::sin(theta))))
}

/// The largest `f64` below one.
const F64_BELOW_ONE: f64 = 1.0 - f64::EPSILON / 2.0;

/// `u` clamped into `[0, 1)` (NaN to 0), for the results of the inverse.
fn clamp_unit_f64(u: f64) -> f64 {
    if u.is_nan() || u <= 0.0 {
        0.0
    } else {
        u.min(F64_BELOW_ONE)
    }
}

/// `[0, 1)` in `f64` to `[0, 1)` in `f32`, rounding down so that nothing becomes 1.
#[allow(clippy::cast_possible_truncation)] // rounding to f32 is the point
fn to_unit_f32(u: f64) -> f32 {
    let r = u as f32;
    if f64::from(r) > u {
        r.next_down().max(0.0)
    } else {
        r
    }
}

/// `u / 2^32` rounded toward zero to `f32`: exact when `u < 2^24` (at most 24
/// significant bits) or when the low bits cleared here are zero; never `1.0`.
fn to_f32_toward_zero(u: u32) -> f32 {
    // Keep the top 24 significant bits; the scaling by 2^-32 is exact (no underflow).
    let shift = 8u32.saturating_sub(u.leading_zeros());
    ((u >> shift) << shift) as f32 * (1.0 / 4_294_967_296.0)
}

impl SphericalTriangle {
    /// Arvo's map: a 0.32 fixed-point sample `u` (the point `u / 2^32` of `[0, 1)²`) to
    /// a unit direction in the triangle, uniform in solid angle (density
    /// [`pdf`](Self::pdf) = `1/Ω`); tiny, degenerate and near-hemisphere triangles use
    /// the fallbacks of the [module docs](super). Never NaN; inside the triangle to the
    /// bound stated there.
    ///
    /// The `f64` path takes `u / 2^32` exactly; the `f32` fast path takes it rounded
    /// toward zero to `f32` (exact when `u < 2^24` or `u` is a multiple of `2^8`). So
    /// `sample(u)` equals [`sample_f32`](Self::sample_f32) of `u / 2^32` whenever that
    /// value is an `f32` (every multiple of `2^8`), and otherwise uses all 32 bits.
    #[must_use]
    pub fn sample(&self, u: [u32; 2]) -> [f32; 3] {
        let wide = || u.map(|x| f64::from(x) / 4_294_967_296.0);
        match self.fast {
            Some(f) => match f.sample(u.map(to_f32_toward_zero)) {
                Some(w) => w,
                None => narrow(Self::precise(self.vertices).sample_f64(wide())),
            },
            None => narrow(self.sample_f64(wide())),
        }
    }

    /// [`sample`](Self::sample) on a float sample `[u0, u1]` in `[0, 1)²` (clamped, NaN
    /// to 0), taken as it is: the fast path uses it in `f32`, the `f64` path widens it
    /// exactly.
    #[must_use]
    pub fn sample_f32(&self, u: [f32; 2]) -> [f32; 3] {
        let u = u.map(clamp_unit_f32);
        match self.fast {
            Some(f) => match f.sample(u) {
                Some(w) => w,
                None => narrow(Self::precise(self.vertices).sample_f64(u.map(f64::from))),
            },
            None => narrow(self.sample_f64(u.map(f64::from))),
        }
    }

    /// [`sample`](Self::sample) on a sample already in `[0, 1)²`, as a unit `f64`
    /// direction (the Basu–Owen sampler feeds it all 32 bits of its square point).
    pub(crate) fn sample_f64(&self, [u0, u1]: [f64; 2]) -> V3 {
        let (a, b) = (self.a, self.b);
        match self.method {
            Method::Planar => {
                // c' = (1 - u0)·a + u0·c, then p = b + √u1·(c' - b); normalized.
                let cp = add(a, scale(sub(self.c, a), u0));
                let p = add(b, scale(sub(cp, b), libm::sqrt(u1)));
                return normalize(p).unwrap_or(b);
            }
            Method::Hemisphere => return self.hemisphere_sample([u0, u1]),
            Method::Antipodal(i, j, k) => {
                // From vertex i along the side to k (u0 < 1/2), then on to j.
                // A match, not an index: no bounds check (platforms/no-panic).
                let v = |n: u8| match n {
                    0 => self.a,
                    1 => self.b,
                    _ => self.c,
                };
                let (p, q, t) = if u0 < 0.5 {
                    (v(i), v(k), 2.0 * u0)
                } else {
                    (v(k), v(j), 2.0 * u0 - 1.0)
                };
                let Some(tangent) = tangent_towards(p, q) else {
                    return p;
                };
                let side = libm::atan2(length(cross(p, q)), dot(p, q));
                return normalize(rotate(p, tangent, t * side)).unwrap_or(p);
            }
            Method::Arvo => {}
        }
        let half = 0.5 * u0 * self.area; // Ω'/2
        let y = libm::sin(half) * self.one_plus_ab;
        // sin(α - Ω'/2) ≥ 0 mathematically; clamp the rounding.
        let x = self.sin_ab * libm::sin(self.alpha - half).max(0.0);
        // max/min, not f64::clamp: its `min <= max` assertion is a panic path the
        // optimiser cannot remove (the no-panic check in platforms/no-panic).
        let arc = (2.0 * libm::atan2(y, x)).max(0.0).min(self.side_ac);
        let cp = rotate(a, self.t_ac, arc);
        // 1 - cos θ = u1·(1 - c'·b) = u1·|c' - b|²/2, i.e. sin(θ/2) = √u1·|c' - b|/2.
        let chord = libm::sqrt(dot(sub(cp, b), sub(cp, b)));
        let theta = 2.0 * libm::asin((libm::sqrt(u1) * 0.5 * chord).min(1.0));
        let w = match tangent_towards(b, cp) {
            Some(t) => rotate(b, t, theta),
            None => b,
        };
        normalize(w).unwrap_or(b)
    }

    /// The inverse of [`sample`](Self::sample): a direction `w` (any non-zero length) to
    /// the 0.32 fixed-point sample that maps to it, `⌊u · 2^32⌋` of the inverse `u`
    /// computed in `f64` (the same `u` that [`invert_f32`](Self::invert_f32) rounds down
    /// to `f32`).
    ///
    /// For directions outside the triangle the result is that of the nearest point of
    /// the arc structure, clamped into `[0, 1)²`. A zero or non-finite `w`, and
    /// `w = b` (where `u0` is undefined), give `u0 = 0`.
    ///
    /// Cost: the inverse is computed in `f64`. On a triangle that
    /// [`uses_f32_fast_path`](Self::uses_f32_fast_path), each call first builds the `f64`
    /// setup that [`new_precise`](Self::new_precise) keeps (about 1.8 times the cost of
    /// inverting a `new_precise` triangle; measurements in `docs/spherical-accuracy.md`):
    /// build the triangle with `new_precise` when it is inverted more often than it is
    /// sampled.
    #[must_use]
    pub fn invert(&self, w: [f32; 3]) -> [u32; 2] {
        // ⌊u·2^32⌋ from ⌊u·2^64⌋: the high word.
        self.invert_f64(w)
            .map(|u| (sample_from_f64(u) >> 32) as u32)
    }

    /// [`invert`](Self::invert) as a float sample in `[0, 1)²`: the `f64` inverse rounded
    /// down to `f32` (so never `1.0`), the inverse of [`sample_f32`](Self::sample_f32).
    /// Same edge cases and cost as [`invert`](Self::invert).
    #[must_use]
    pub fn invert_f32(&self, w: [f32; 3]) -> [f32; 2] {
        self.invert_f64(w).map(to_unit_f32)
    }

    /// [`invert`](Self::invert) in `f64`, each coordinate in `[0, 1)`.
    pub(crate) fn invert_f64(&self, w: [f32; 3]) -> [f64; 2] {
        if self.fast.is_some() {
            return Self::precise(self.vertices).invert_f64(w);
        }
        let Some(w) = normalize(widen(w)) else {
            return [0.0; 2];
        };
        let (a, b, c) = (self.a, self.b, self.c);
        let sign = self.orientation;
        match self.method {
            Method::Planar => {
                // w ∝ x·a + y·b + z·c with u1 = (x + z)², u0 = z/(x + z) (x+y+z = 1).
                // Cramer on differences from w: x ∝ w·((b - w)×(c - w)), ...
                let x = dot(w, cross(sub(b, w), sub(c, w)));
                let y = dot(w, cross(sub(c, w), sub(a, w)));
                let z = dot(w, cross(sub(a, w), sub(b, w)));
                let s = x + y + z;
                if s == 0.0 || !s.is_finite() {
                    return [0.0; 2];
                }
                let (x, z) = (x / s, z / s);
                let xz = x + z;
                let u0 = if xz != 0.0 { z / xz } else { 0.0 };
                return [clamp_unit_f64(u0), clamp_unit_f64(xz * xz)];
            }
            Method::Hemisphere => return self.hemisphere_invert(w).map(clamp_unit_f64),
            Method::Antipodal(..) => return [0.0; 2],
            Method::Arvo => {}
        }
        // Write w = x·a + y·b + z·c (x, y, z ≥ 0 inside). Then w - y·b = x·a + z·c lies
        // in both the plane of b, w and the plane of a, c: it is the direction of c'.
        // Cramer on differences, each ∝ the same det(a, b, c) (whose sign is dropped):
        let x = dot(w, cross(sub(b, w), sub(c, w))) * sign;
        let z = dot(a, cross(sub(b, a), sub(w, a))) * sign;
        let (x, z) = (x.max(0.0), z.max(0.0));
        // The arc b' = |ac'|: tan b' = z·sin|ac| / (x + z·cos|ac|).
        let arc = libm::atan2(z * self.sin_ac, x + z * self.cos_ac)
            .max(0.0)
            .min(self.side_ac);
        // Invert the forward arc formula: with T = tan(b'/2), K = tan(|ab|/2),
        // tan(Ω'/2) = T·K·sin α / (1 + T·K·cos α).
        let (st, ct) = (libm::sin(arc), 1.0 + libm::cos(arc)); // T = st / ct
        let (sa, ca) = (libm::sin(self.alpha), libm::cos(self.alpha));
        let half = libm::atan2(
            st * self.sin_ab * sa,
            ct * self.one_plus_ab + st * self.sin_ab * ca,
        );
        let u0 = if self.area > 0.0 {
            2.0 * half / self.area
        } else {
            0.0
        };
        let cp = rotate(a, self.t_ac, arc);
        let d_w = sub(w, b);
        let d_c = sub(cp, b);
        let chord2 = dot(d_c, d_c);
        let u1 = if chord2 > 0.0 {
            dot(d_w, d_w) / chord2
        } else {
            0.0
        };
        [clamp_unit_f64(u0), clamp_unit_f64(u1)]
    }

    /// The density of [`sample`](Self::sample) with respect to solid angle at a
    /// direction `w` of the triangle: `1/Ω` for Arvo's map and the hemisphere fallback
    /// (with `Ω` = [`solid_angle`](Self::solid_angle), in `f32`), `2·(a·(b×c))²/(N·w)³`
    /// (`N = (b - a)×(c - a)`) for the planar fallback, `0` for a degenerate triangle.
    /// It does not test whether `w` is inside; zero or non-finite `w` give `0`. A solid
    /// angle so small that `1/Ω` overflows `f32` gives `f32::MAX` (never `∞`).
    #[must_use]
    #[allow(clippy::cast_possible_truncation)] // rounding to f32 is the point
    pub fn pdf(&self, w: [f32; 3]) -> f32 {
        let omega = self.solid_angle();
        if omega <= 0.0 {
            return 0.0;
        }
        let Some(w) = normalize(widen(w)) else {
            return 0.0;
        };
        if self.method != Method::Planar {
            return (1.0 / omega).min(f32::MAX);
        }
        let nw = dot(self.normal, w);
        let p = (2.0 * self.det * self.det / (nw * nw * nw)) as f32;
        if p.is_finite() { p.abs() } else { 0.0 }
    }
}
