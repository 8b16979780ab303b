//! The fallback for triangles that fill a hemisphere to within
//! [`HEMISPHERE_FALLBACK_MAX_DEFICIT`](super::HEMISPHERE_FALLBACK_MAX_DEFICIT).
//!
//! Such a triangle has its three vertices within `2π - Ω` of one great circle, and each
//! side's plane within `2π - Ω` of the plane through `a`, `b`, `c` (the angles at the
//! vertices are `π` minus at most `2π - Ω`). So the hemisphere on the triangle's side of
//! that plane differs from the triangle by slivers narrower than `2π - Ω < 1.5·10^-8`
//! rad, below `f32`'s resolution on the sphere (`2^-24 ≈ 6·10^-8`). It is sampled by
//! Archimedes' area-preserving map: height `u1` above the plane, azimuth `2π·u0` from
//! `a`'s direction.

use super::SphericalTriangle;
use crate::vector::{V3, add, cross, dot, normalize, scale, sub};
use core::f64::consts::TAU;

impl SphericalTriangle {
    /// The unit normal of the plane through the vertices, on the triangle's side, and
    /// the in-plane unit vector towards `a`: the fallback's frame `(e1, n × e1, n)`.
    fn hemisphere_frame(&self) -> (V3, V3) {
        let n = normalize(scale(self.normal, self.orientation)).unwrap_or([0.0, 0.0, 1.0]);
        let e1 = normalize(sub(self.a, scale(n, dot(self.a, n)))).unwrap_or(self.a);
        (n, e1)
    }

    pub(super) fn hemisphere_sample(&self, [u0, u1]: [f64; 2]) -> V3 {
        let (n, e1) = self.hemisphere_frame();
        let e2 = cross(n, e1);
        let r = libm::sqrt((1.0 - u1) * (1.0 + u1));
        let phi = TAU * u0;
        let w = add(
            scale(n, u1),
            add(scale(e1, r * libm::cos(phi)), scale(e2, r * libm::sin(phi))),
        );
        normalize(w).unwrap_or(n)
    }

    pub(super) fn hemisphere_invert(&self, w: V3) -> [f64; 2] {
        let (n, e1) = self.hemisphere_frame();
        let e2 = cross(n, e1);
        let phi = libm::atan2(dot(w, e2), dot(w, e1));
        let u0 = if phi < 0.0 {
            phi / TAU + 1.0
        } else {
            phi / TAU
        };
        [u0, dot(w, n)]
    }
}
