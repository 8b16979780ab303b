// Triangles in world space (`Triangle`, `FixedTriangle`): their contract is on `Triangle`.

use super::mapping::{Mapping, Point};
use super::vertices::combine_f32;
#[allow(unused_imports)] // the docs' links
use crate::barycentric::{Barycentric, Barycentric64};
use crate::batch::{LengthError, map_slice};
use crate::geometry;

/// Why three vertices do not make a [`Triangle`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum TriangleError {
    /// A vertex coordinate is NaN or infinite.
    NonFinite,
}

impl core::fmt::Display for TriangleError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("a vertex coordinate is NaN or infinite")
    }
}

impl core::error::Error for TriangleError {}

/// A triangle with `f32` vertices `[A, B, C]` in `N` dimensions (default 3), for
/// renderers; [`FixedTriangle`] is the same with `i32` fixed-point vertices, for firmware.
///
/// Built once from three vertices, then sampled by any [`Mapping`], with its area,
/// density and inverse; [`sample_slice`](Self::sample_slice) and
/// [`invert_slice`](Self::invert_slice) are the batch forms.
///
/// ```
/// use trisample::{BasuOwen, SquareRoot, Triangle};
///
/// let light = Triangle::new([[0.0, 2.0, 0.0], [1.0, 2.0, 0.0], [0.0, 2.0, 1.0]])?;
/// assert_eq!(light.area(), 0.5);
/// assert_eq!(light.pdf(), 2.0); // 1 / area, with respect to world-space area
///
/// // A u32 sample goes straight to a world point: all 32 bits are used.
/// // 0x8000_0000 is the base-4 digit 2 first: the corner cell at the second vertex.
/// let p = light.sample::<BasuOwen>(0x8000_0000);
/// assert!(p[0] > 0.5 && p[1] == 2.0);
/// // The inverse from a point (projected onto the plane, clamped into the triangle).
/// assert_eq!(light.invert::<BasuOwen>(p), 0x8000_0000);
/// // Other mappings the same way; an f32 point holds about 24 bits of a 2-D sample.
/// let q = light.sample::<SquareRoot>([1 << 31, 1 << 30]);
/// let [s0, s1] = light.invert::<SquareRoot>(q);
/// assert!(s0.abs_diff(1 << 31) < 1 << 10 && s1.abs_diff(1 << 30) < 1 << 10);
/// # Ok::<(), trisample::Error>(())
/// ```
///
/// # Accuracy
///
/// A point is the convex combination of the vertices with the mapping's exact
/// fixed-point weights, computed in `f64` and rounded once to `f32` (for `i32` vertices:
/// exactly in `i128`, rounded once): see [`vertices`](crate::vertices). The area is
/// `½·|e0 × e1|` (edges from the third vertex) from the cross product's minors, each
/// computed with one rounding in `f64`, then rounded to `f32`: within
/// `2^-24 + (5.5 + 3K)·2^-53` relative of the exact area, `K = 1/sin` of the angle at
/// `C`, and the `3K` term only when vertex coordinates differ by more than `2^29` in
/// magnitude (the derivation is in the crate's geometry kernel, `src/geometry.rs`), so a
/// triangle whose height is `10^-9` of its base still has its area within `4·10^-7`.
/// `FixedTriangle`'s minors are exact in integers: within `6·2^-53`. The inverse solves
/// for the barycentrics of the point's projection onto the triangle's plane from the
/// same minors (Cauchy–Binet), clamps them into the triangle and hands them to the
/// mapping's inverse; a point that `sample` produced comes back to its sample when the
/// triangle resolves the mapping's cells at `f32` precision (cells of side `2^-16` of
/// the triangle, i.e. any triangle whose size is within about `2^7` of its distance
/// from the origin).
///
/// # Degenerate triangles
///
/// A triangle is degenerate exactly when its vertices are collinear or coincident, or
/// (for `f32`) when its area underflows `f32`: thinness alone never makes it so.
/// Zero-area vertices are accepted: `area` is `0`, `pdf` is
/// `0` (there is no density to speak of; a renderer should skip the triangle), samples
/// land on the segment or point the triangle collapsed to, and the inverse treats every
/// point as the point `C` (the third vertex) and returns the sample of the point one
/// unit from it (see [`Barycentric::from_f64`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Triangle<const N: usize = 3> {
    vertices: [[f32; N]; 3],
    area: f32,
}

impl<const N: usize> Triangle<N> {
    /// The triangle `[A, B, C]`.
    ///
    /// # Errors
    /// [`TriangleError::NonFinite`] when a coordinate is NaN or infinite. Degenerate
    /// triangles are accepted (module docs).
    pub fn new(vertices: [[f32; N]; 3]) -> Result<Self, TriangleError> {
        if !vertices.iter().flatten().all(|x| x.is_finite()) {
            return Err(TriangleError::NonFinite);
        }
        Ok(Self {
            vertices,
            area: geometry::area_f32(&vertices) as f32,
        })
    }

    /// The vertices `[A, B, C]`.
    #[must_use]
    pub const fn vertices(&self) -> [[f32; N]; 3] {
        self.vertices
    }

    /// The area in squared vertex units, `0` for a degenerate triangle (an area beyond
    /// `f32`'s range, from vertices near `±f32::MAX`, is `+∞`, and then `pdf` is `0`).
    #[must_use]
    pub const fn area(&self) -> f32 {
        self.area
    }

    /// The density of every mapping's samples with respect to area: `1/area`, capped
    /// at `f32::MAX`; `0` for a degenerate triangle.
    #[must_use]
    pub fn pdf(&self) -> f32 {
        // 1/∞ = 0 too: an area too large for f32 has no usable density.
        if self.area > 0.0 {
            (1.0 / self.area).min(f32::MAX)
        } else {
            0.0
        }
    }

    /// Whether the area is zero (collinear or coincident vertices, or an area below
    /// `f32`'s smallest positive value).
    #[must_use]
    pub fn is_degenerate(&self) -> bool {
        self.area == 0.0
    }

    /// The world point `b0·A + b1·B + b2·C` of a point of the reference triangle
    /// ([`Barycentric`] or [`Barycentric64`]), rounded once to `f32`.
    #[must_use]
    pub fn point<P: Point>(&self, b: P) -> [f32; N] {
        combine_f32(b.to_f64(), &self.vertices)
    }

    /// The world point of sample `u` under the mapping `M`:
    /// `self.point(M::sample(u))`.
    #[must_use]
    pub fn sample<M: Mapping>(&self, u: M::Sample) -> [f32; N] {
        self.point(M::sample(u))
    }

    /// The barycentrics of `p`'s projection onto the triangle's plane, clamped into
    /// the triangle (module docs). A non-finite `p` counts as the vertex `C`.
    #[must_use]
    pub fn barycentric<P: Point>(&self, p: [f32; N]) -> P {
        let (b0, b1) = geometry::barycentric_f32(&self.vertices, p);
        P::from_f64(b0, b1)
    }

    /// The sample of mapping `M` whose cell contains `p` (projected and clamped as in
    /// [`barycentric`](Self::barycentric)).
    #[must_use]
    pub fn invert<M: Mapping>(&self, p: [f32; N]) -> M::Sample {
        M::invert(self.barycentric(p))
    }

    /// [`sample`](Self::sample) over a slice: `out[i] = self.sample::<M>(samples[i])`,
    /// the batch form for a renderer's sample buffers.
    ///
    /// # Errors
    /// [`LengthError`] when the lengths differ; `out` is then left untouched.
    pub fn sample_slice<M: Mapping>(
        &self,
        samples: &[M::Sample],
        out: &mut [[f32; N]],
    ) -> Result<(), LengthError> {
        map_slice(samples, out, |u| self.sample::<M>(u))
    }

    /// [`invert`](Self::invert) over a slice: `out[i] = self.invert::<M>(points[i])`.
    ///
    /// # Errors
    /// [`LengthError`] when the lengths differ; `out` is then left untouched.
    pub fn invert_slice<M: Mapping>(
        &self,
        points: &[[f32; N]],
        out: &mut [M::Sample],
    ) -> Result<(), LengthError> {
        map_slice(points, out, |p| self.invert::<M>(p))
    }
}

/// A triangle with `i32` fixed-point vertices `[A, B, C]` in `N` dimensions (any
/// fixed-point format; results are in the same format), for firmware. Every `i32` is
/// valid, so construction cannot fail. Accuracy and degenerate triangles: as
/// [`Triangle`]'s, with the minors exact in integers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FixedTriangle<const N: usize = 3> {
    vertices: [[i32; N]; 3],
}

impl<const N: usize> FixedTriangle<N> {
    /// The triangle `[A, B, C]`.
    #[must_use]
    pub const fn new(vertices: [[i32; N]; 3]) -> Self {
        Self { vertices }
    }

    /// The vertices `[A, B, C]`.
    #[must_use]
    pub const fn vertices(&self) -> [[i32; N]; 3] {
        self.vertices
    }

    /// The area in squared vertex units (raw integer units), in `f64` (module docs);
    /// `0` for a degenerate triangle.
    #[must_use]
    pub fn area(&self) -> f64 {
        geometry::area_i32(&self.vertices)
    }

    /// `1/area` with respect to area in squared raw units, as `f32` like
    /// [`Triangle::pdf`] (capped at `f32::MAX`); `0` for a degenerate triangle.
    #[must_use]
    pub fn pdf(&self) -> f32 {
        let a = self.area();
        if a > 0.0 {
            ((1.0 / a) as f32).min(f32::MAX)
        } else {
            0.0
        }
    }

    /// Whether the area is zero (collinear or coincident vertices; exactly, from the
    /// integer cross product).
    #[must_use]
    pub fn is_degenerate(&self) -> bool {
        self.area() == 0.0
    }

    /// The point `b0·A + b1·B + b2·C` of a point of the reference triangle
    /// ([`Barycentric`] or [`Barycentric64`]), computed exactly and rounded once to
    /// nearest (ties towards `+∞`): [`vertices::point`](super::vertices::point).
    #[must_use]
    pub fn point<P: Point>(&self, b: P) -> [i32; N] {
        b.combine_fixed(&self.vertices)
    }

    /// The point of sample `u` under the mapping `M` (any family, 32- or 64-bit):
    /// `self.point(M::sample(u))`.
    #[must_use]
    pub fn sample<M: Mapping>(&self, u: M::Sample) -> [i32; N] {
        self.point(M::sample(u))
    }

    /// The barycentrics of `p`'s projection onto the triangle's plane, clamped into the
    /// triangle (computed in `f64` from the exact integer edges); the vertex `C` for a
    /// degenerate triangle.
    #[must_use]
    pub fn barycentric<P: Point>(&self, p: [i32; N]) -> P {
        let (b0, b1) = geometry::barycentric_i32(&self.vertices, p);
        P::from_f64(b0, b1)
    }

    /// The sample of mapping `M` whose cell contains `p`'s projection onto the plane,
    /// clamped into the triangle ([`barycentric`](Self::barycentric)).
    #[must_use]
    pub fn invert<M: Mapping>(&self, p: [i32; N]) -> M::Sample {
        M::invert(self.barycentric(p))
    }

    /// [`sample`](Self::sample) over a slice: `out[i] = self.sample::<M>(samples[i])`.
    ///
    /// # Errors
    /// [`LengthError`] when the lengths differ; `out` is then left untouched.
    pub fn sample_slice<M: Mapping>(
        &self,
        samples: &[M::Sample],
        out: &mut [[i32; N]],
    ) -> Result<(), LengthError> {
        map_slice(samples, out, |u| self.sample::<M>(u))
    }

    /// [`invert`](Self::invert) over a slice: `out[i] = self.invert::<M>(points[i])`.
    ///
    /// # Errors
    /// [`LengthError`] when the lengths differ; `out` is then left untouched.
    pub fn invert_slice<M: Mapping>(
        &self,
        points: &[[i32; N]],
        out: &mut [M::Sample],
    ) -> Result<(), LengthError> {
        map_slice(points, out, |p| self.invert::<M>(p))
    }
}
