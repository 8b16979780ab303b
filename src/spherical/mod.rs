//! Spherical triangles: uniform (area-preserving) sampling of the directions a planar
//! triangle subtends, its inverse, solid angle and density, in `f32` with `libm`; and a
//! low-discrepancy sampler driven by one `u32` that carries the Basu–Owen cells to the
//! sphere.
//!
//! | item | what |
//! |---|---|
//! | [`SphericalTriangle::new`] | three directions (any length) → a triangle, or [`SphericalTriangleError`] |
//! | [`solid_angle`], [`SphericalTriangle::solid_angle`] | Van Oosterom–Strackee, `2·atan2(\|a·(b×c)\|, 1 + a·b + b·c + c·a)` |
//! | [`SphericalTriangle::sample`] / [`invert`](SphericalTriangle::invert) / [`pdf`](SphericalTriangle::pdf) | Arvo's map `[f32; 2]` ↔ unit direction, density `1/Ω` |
//! | [`SphericalTriangle::sample_basu_owen`] / [`invert_basu_owen`](SphericalTriangle::invert_basu_owen) | `u32` ↔ unit direction, equal-area Basu–Owen cells |
//!
//! # Arvo's map, written for `f32`
//!
//! Arvo (1995) samples the sub-triangle `(a, b, c')` of area `u0·Ω`, with `c'` on the arc
//! `a → c`, then the point along the arc `b → c'` with `1 - cos θ = u1·(1 - c'·b)`
//! (pbrt-v4 `SampleSphericalTriangle`). Two changes keep it accurate in `f32`:
//!
//! - the arc length `b'` from `a` to `c'` comes from the area of a triangle with two
//!   sides and their included angle, `tan(Ω'/2) = tan(b'/2)·tan(c/2)·sin α / (1 +
//!   tan(b'/2)·tan(c/2)·cos α)`, solved for `b'`:
//!   `b' = 2·atan2(sin(Ω'/2)·(1 + a·b), |a×b|·sin(α - Ω'/2))`. Both arguments are
//!   non-negative (`α - Ω/2 = (α - β - γ + π)/2 > 0` for every spherical triangle), so
//!   there is no `cos β'` to come out of `[-1, 1]` or NaN (pbrt-v4 issue 211), and the
//!   result is clamped to the side `[0, |ac|]`;
//! - every cross product and every point is formed from *differences* of nearby unit
//!   vectors (`a × (b - a)`, `c' = a + (cos b' - 1)·a + sin b'·t`), which keeps tiny
//!   triangles accurate to a few `f32` units instead of losing digits to cancellation.
//!
//! # Fallback for tiny and degenerate triangles
//!
//! When every side is shorter than [`PLANAR_FALLBACK_MAX_SIDE`] (chord length), and
//! for degenerate triangles (`a·(b×c) = 0`), `sample` uses the small-triangle limit of
//! the same construction on the planar triangle `abc`: `c' = (1 - u0)·a + u0·c`,
//! `p = b + √u1·(c' - b)`, normalized. It is area-uniform on the planar triangle, so its
//! solid-angle density varies across the triangle by less than `side²/2 < 5·10^-7`
//! relative, and [`pdf`](SphericalTriangle::pdf) reports its exact density,
//! `2·(a·(b×c))² / (N·w)³` with `N = (b - a)×(c - a)`. Because it is the limit of Arvo's
//! map, the cell structure of [`sample_basu_owen`](SphericalTriangle::sample_basu_owen)
//! carries over. The fallback is chosen by size, not by solid angle: a long sliver of
//! tiny solid angle keeps Arvo's map, where the planar projection would not be uniform.
//!
//! # No fallback near a hemisphere
//!
//! pbrt-v4 switches to area sampling above 6.22 sr because its `cos β'` can be NaN
//! there. The formula above cannot, so triangles up to a whole hemisphere keep Arvo's
//! map: still uniform and inside (chi-square tested at `2π - 2·10^-3`). What degrades is
//! conditioning, not correctness: the arc `ac` then passes close to `-b`, where all great
//! circles from `b` meet, so neighbouring `f32` samples land up to `~10^-6/(2π - Ω)`
//! radians apart and the inverse recovers `u0` only to about that accuracy.
//!
//! # The low-discrepancy sampler
//!
//! `u32` → [`basu_owen::sample`](crate::basu_owen::sample) (a point of the reference triangle, the centroid of
//! its level-16 cell) → [`low_distortion::invert`](crate::low_distortion::invert) (triangle → unit square, exact,
//! Jacobian 2 on each half) → [`SphericalTriangle::sample`] (Arvo: square → spherical
//! triangle, uniform in solid angle). Each map preserves area up to a constant factor,
//! so the image of a level-`k` Basu–Owen cell is a spherical cell of solid angle
//! exactly `Ω/4^k`, and `4^k` base-4 van der Corput samples put one point in each of the
//! `4^k` equal-solid-angle cells.
//!
//! **Preserved:** the nested equal-area partition, one point per cell for van der
//! Corput blocks, and therefore the stratification of any integrand.
//! **Not preserved:** cell shapes (the cells are curved quadrilaterals and triangles,
//! not spherical sub-triangles; the low-distortion fold keeps them compact), the
//! centroid (points sit at the image of the planar centroid, not the spherical one),
//! and exactness: the square coordinates are rounded down to `f32` (`2^-24`), so the
//! inverse is exact only to the level the `f32` path resolves (measured: at least 11 of
//! the 16 base-4 digits, typically all, for solid angles 0.1–6 sr; fewer for slivers
//! and near-hemisphere triangles, where the inverse is ill-conditioned, see below). In
//! the planar fallback the cells are equal in area on the planar triangle, equal in
//! solid angle to `5·10^-7` relative.
//!
//! # Accuracy and edge cases
//!
//! Results are unit vectors (to `f32` rounding) in the closed triangle up to rounding:
//! the tests measure how far outside a direction can be (see the README). Samples are
//! clamped into `[0, 1)` (NaN to 0). Vertices must be finite and non-zero
//! ([`SphericalTriangleError`]); they need not be unit length. Two antipodal or
//! coincident vertices give a degenerate triangle: solid angle 0, density 0 (as pbrt),
//! and samples on the arc or point it collapses to. A spherical triangle is always the
//! smaller one, inside a hemisphere.

mod arvo;
mod basu_owen;
mod vector;

use vector::{V3, cross, dot, length, normalize, sub, tangent_towards};

/// When every side (as a chord of the unit sphere) is shorter than this,
/// [`SphericalTriangle::sample`] uses the planar small-triangle limit of Arvo's map (see
/// the [module docs](self)).
pub const PLANAR_FALLBACK_MAX_SIDE: f32 = 1e-3;

/// The largest `f32` below `2π` (the `f32` nearest `2π`, `TAU`, is above it).
const TWO_PI_BELOW: f32 = core::f32::consts::TAU.next_down();

/// Why three directions do not make a spherical triangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum SphericalTriangleError {
    /// A vertex coordinate is NaN or infinite.
    NonFinite,
    /// A vertex is the zero vector (it has no direction).
    ZeroLength,
}

impl core::fmt::Display for SphericalTriangleError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            Self::NonFinite => "a vertex coordinate is NaN or infinite",
            Self::ZeroLength => "a vertex is the zero vector",
        })
    }
}

impl core::error::Error for SphericalTriangleError {}

/// The spherical triangle spanned by three directions, with what sampling needs
/// precomputed.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SphericalTriangle {
    a: V3,
    b: V3,
    c: V3,
    /// Solid angle Ω (Van Oosterom–Strackee).
    area: f32,
    /// The angle at vertex `a`.
    alpha: f32,
    /// `1 + a·b` and `|a × b|`: `tan(c/2)` as a ratio, for the arc length `b'`.
    one_plus_ab: f32,
    sin_ab: f32,
    /// The side `|ac|` (radians) and the unit tangent at `a` towards `c`.
    side_ac: f32,
    sin_ac: f32,
    t_ac: V3,
    /// `a·(b×c)` and `N = (b - a)×(c - a)`, for the planar fallback's density.
    det: f32,
    normal: V3,
    planar: bool,
}

/// The solid angle of the spherical triangle spanned by `a`, `b`, `c` (any non-zero
/// lengths) by Van Oosterom & Strackee's formula, in `[0, 2π)`; `None` when a vertex is
/// zero or not finite.
#[must_use]
pub fn solid_angle(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> Option<f32> {
    SphericalTriangle::new(a, b, c).ok().map(|t| t.area)
}

impl SphericalTriangle {
    /// The spherical triangle spanned by the directions `a`, `b`, `c` (normalized here).
    ///
    /// # Errors
    /// [`SphericalTriangleError::NonFinite`] when a coordinate is NaN or infinite,
    /// [`SphericalTriangleError::ZeroLength`] when a vertex is zero. Degenerate
    /// (collinear, coincident, antipodal) triangles are accepted (module docs).
    pub fn new(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> Result<Self, SphericalTriangleError> {
        if !a.iter().chain(&b).chain(&c).all(|x| x.is_finite()) {
            return Err(SphericalTriangleError::NonFinite);
        }
        let unit = |v| normalize(v).ok_or(SphericalTriangleError::ZeroLength);
        let (a, b, c) = (unit(a)?, unit(b)?, unit(c)?);
        let (ab, ac) = (sub(b, a), sub(c, a));
        // a·(b×c) = a·((b - a)×(c - a)): the differences keep small triangles accurate.
        let normal = cross(ab, ac);
        let det = dot(a, normal);
        let denom = 1.0 + dot(a, b) + dot(b, c) + dot(c, a);
        // Van Oosterom–Strackee. With det = 0 (the three directions on one great circle)
        // atan2(0, denom) is π when denom < 0, a "hemisphere" that the arcs do not bound
        // (either half would do): such a triangle is degenerate, with zero solid angle.
        // Otherwise Ω < 2π, but 2·atan2 can round up to the f32 nearest 2π (above it):
        // keep the largest f32 below 2π instead, so `solid_angle` stays in [0, 2π).
        let area = if det == 0.0 {
            0.0
        } else {
            (2.0 * libm::atan2f(det.abs(), denom)).min(TWO_PI_BELOW)
        };
        // α = angle between a×b and a×c; |(a×b)×(a×c)| = |a·(b×c)|.
        let (n_ab, n_ac) = (cross(a, ab), cross(a, ac));
        let alpha = libm::atan2f(det.abs(), dot(n_ab, n_ac));
        let sin_ab = length(n_ab);
        let one_plus_ab = 0.5 * dot(vector::add(a, b), vector::add(a, b));
        let sin_ac = length(n_ac);
        let side_ac = libm::atan2f(sin_ac, dot(a, c));
        let t_ac = tangent_towards(a, c).unwrap_or([0.0; 3]);
        let longest = length(ab).max(length(ac)).max(length(sub(c, b)));
        let planar = longest < PLANAR_FALLBACK_MAX_SIDE || det == 0.0 || t_ac == [0.0; 3];
        Ok(Self {
            a,
            b,
            c,
            area,
            alpha,
            one_plus_ab,
            sin_ab,
            side_ac,
            sin_ac,
            t_ac,
            det,
            normal,
            planar,
        })
    }

    /// The unit vertices `[a, b, c]`.
    #[must_use]
    pub const fn vertices(&self) -> [[f32; 3]; 3] {
        [self.a, self.b, self.c]
    }

    /// The solid angle (steradians, Van Oosterom–Strackee), in `[0, 2π)`.
    #[must_use]
    pub const fn solid_angle(&self) -> f32 {
        self.area
    }

    /// Whether [`sample`](Self::sample) uses the planar fallback (every side shorter
    /// than [`PLANAR_FALLBACK_MAX_SIDE`], or degenerate) instead of Arvo's map.
    #[must_use]
    pub const fn uses_planar_fallback(&self) -> bool {
        self.planar
    }
}
