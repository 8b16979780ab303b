//! Points of a real triangle from barycentric coordinates: `b0·A + b1·B + b2·C` for
//! vertices given in 2-D or 3-D (any `N`), as fixed-point integers or `f32`.
//!
//! | function | vertices | arithmetic |
//! |---|---|---|
//! | [`point`] | `[[i32; N]; 3]` (any fixed-point format) | exact in `i128`, one rounding |
//! | [`point_f32`] | `[[f32; N]; 3]` | `f64` inside, one rounding to `f32` |
//! | [`point_slice`], [`point_f32_slice`] | slices | the scalar maps over slices |
//!
//! # Fixed point
//!
//! The vertex coordinates are `i32` in whatever fixed-point format the caller uses (the
//! result is in the same format). Each coordinate `Σ bᵢ·vᵢ` is computed exactly: every
//! product of a `U0.32` weight and an `i32` needs 64 bits, their sum 66, so `i128` never
//! overflows. It is then rounded once to the nearest integer, ties towards `+∞`
//! (`⌊x + ½⌋`). The exact value is a convex combination, so it lies between the
//! smallest and the largest vertex coordinate, and so does its rounding (both bounds
//! are integers): the result always fits `i32`, for every input, and lies in the
//! triangle's bounding box.
//!
//! # Degenerate triangles
//!
//! Nothing divides by the area, so zero-area, collinear and coincident triangles need no
//! special case: the result is the same weighted combination, a point of the segment or
//! the single point the triangle has collapsed to.
//!
//! # Example
//!
//! ```
//! use trisample::{basu_owen, vertices};
//!
//! // Sample 0 is the centre cell at every level: the triangle's centroid.
//! let b = basu_owen::sample(0);
//! // A triangle in 16.16 fixed point: the centroid (1, 1) is (1 << 16, 1 << 16).
//! let [x, y] = vertices::point(b, &[[0, 0], [3 << 16, 0], [0, 3 << 16]]);
//! assert!(x.abs_diff(1 << 16) <= 1 && y.abs_diff(1 << 16) <= 1);
//! // f32 vertices.
//! let p = vertices::point_f32(basu_owen::sample_f32(0.0), &[[0.0, 0.0], [3.0, 0.0], [0.0, 3.0]]);
//! let [px, py] = p.expect("finite vertices");
//! assert!((px - 1.0).abs() < 1e-6 && (py - 1.0).abs() < 1e-6);
//! ```

use crate::barycentric::{Barycentric, Barycentric64};
use crate::batch::{LengthError, map_slice};

/// The point `b0·A + b1·B + b2·C` of the triangle `[A, B, C]` with `i32` fixed-point
/// coordinates, each rounded to nearest with ties towards `+∞`.
///
/// Total: never overflows or panics; the result lies in the bounding box of the
/// vertices (see the [module docs](self)).
#[inline]
#[must_use]
pub fn point<const N: usize>(b: Barycentric, triangle: &[[i32; N]; 3]) -> [i32; N] {
    let [w0, w1, w2] = b.to_bits().map(i128::from);
    let [a, bv, c] = triangle;
    core::array::from_fn(|i| {
        let get = |v: &[i32; N]| v.get(i).map_or(0, |&x| i128::from(x));
        // |each product| < 2^63 and the weights sum to 2^32: |sum| ≤ 2^63.
        let sum = w0 * get(a) + w1 * get(bv) + w2 * get(c);
        // ⌊(sum + 2^31) / 2^32⌋: `>>` on i128 is a floor division.
        let rounded = (sum + (1 << 31)) >> 32;
        // In [min, max] of the three coordinates (module docs), so the clamp never
        // changes the value; it only makes the conversion visibly total.
        rounded.clamp(i128::from(i32::MIN), i128::from(i32::MAX)) as i32
    })
}

/// [`point`] for the 64-bit weights of a [`Barycentric64`] (the mesh sampler's and
/// `FixedTriangle::sample::<BasuOwen64>`'s), with the same rounding: to nearest, ties
/// towards `+∞`, exact in `i128` (`|each product| < 2^95`, the weights sum to `2^64`).
#[inline]
#[must_use]
pub(crate) fn point_64<const N: usize>(b: Barycentric64, triangle: &[[i32; N]; 3]) -> [i32; N] {
    let [w0, w1, w2] = b.to_bits().map(i128::from);
    let [a, bv, c] = triangle;
    core::array::from_fn(|i| {
        let get = |v: &[i32; N]| v.get(i).map_or(0, |&x| i128::from(x));
        let sum = w0 * get(a) + w1 * get(bv) + w2 * get(c);
        let rounded = (sum + (1 << 63)) >> 64;
        rounded.clamp(i128::from(i32::MIN), i128::from(i32::MAX)) as i32
    })
}

/// The point `b0·A + b1·B + b2·C` of a triangle with `f32` vertices; `None` when a
/// vertex coordinate is NaN or infinite.
///
/// The weights are made total first: NaN and negatives count as 0, values above one as
/// one, and they are divided by their sum (so `[f32; 3]` from a `sample_f32` whose sum is
/// one up to rounding needs no care; all-zero weights give vertex `C`). Each coordinate
/// is then computed in `f64` (products of an `f32` and a normalised weight, summed),
/// rounded once to `f32` and kept in the vertices' bounding box: within half an `f32`
/// unit in the last place of the result plus `2^-50` times the largest vertex
/// coordinate magnitude (the `f64` rounding, which cancellation between vertices of
/// opposite signs can expose) of the exact convex combination of the normalised
/// weights; never overflowing, never NaN.
/// Degenerate triangles are handled as in the [module docs](self).
#[inline]
#[must_use]
pub fn point_f32<const N: usize>(b: [f32; 3], triangle: &[[f32; N]; 3]) -> Option<[f32; N]> {
    if !triangle.iter().flatten().all(|x| x.is_finite()) {
        return None;
    }
    let w = b.map(|x| if x > 0.0 { f64::from(x.min(1.0)) } else { 0.0 });
    let total = w[0] + w[1] + w[2];
    let [w0, w1, w2] = if total > 0.0 {
        w.map(|x| x / total)
    } else {
        [0.0, 0.0, 1.0]
    };
    Some(combine_f32([w0, w1, w2], triangle))
}

/// `w0·A + w1·B + w2·C` for finite `f32` vertices and non-negative `f64` weights that
/// sum to one, in `f64`, rounded once to `f32` and kept in the vertices' bounding box
/// (the error bound of [`point_f32`]). Shared by [`point_f32`] and
/// [`Triangle`](crate::Triangle).
#[inline]
pub(crate) fn combine_f32<const N: usize>(w: [f64; 3], triangle: &[[f32; N]; 3]) -> [f32; N] {
    let [w0, w1, w2] = w;
    let [a, bv, c] = triangle;
    core::array::from_fn(|i| {
        let get = |v: &[f32; N]| v.get(i).map_or(0.0, |&x| f64::from(x));
        let (x, y, z) = (get(a), get(bv), get(c));
        let p = w0 * x + w1 * y + w2 * z;
        // The exact value is in [min, max]; f64 rounding may step past by a hair.
        // `max`/`min` rather than `f64::clamp`, whose `min <= max` assertion is a panic
        // path the optimiser cannot remove (the no-panic check in `platforms/no-panic`).
        p.max(x.min(y).min(z)).min(x.max(y).max(z)) as f32
    })
}

/// [`point`] over a slice of barycentrics on one triangle.
///
/// # Errors
/// [`LengthError`] when the lengths differ; `out` is then left untouched.
pub fn point_slice<const N: usize>(
    points: &[Barycentric],
    triangle: &[[i32; N]; 3],
    out: &mut [[i32; N]],
) -> Result<(), LengthError> {
    map_slice(points, out, |b| point(b, triangle))
}

/// [`point_f32`] over a slice of barycentrics on one triangle; `out` holds `None` for
/// every element when a vertex is not finite.
///
/// # Errors
/// [`LengthError`] when the lengths differ; `out` is then left untouched.
pub fn point_f32_slice<const N: usize>(
    points: &[[f32; 3]],
    triangle: &[[f32; N]; 3],
    out: &mut [Option<[f32; N]>],
) -> Result<(), LengthError> {
    map_slice(points, out, |b| point_f32(b, triangle))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extreme_coordinates_do_not_overflow() {
        let b = Barycentric::from_bits(u32::MAX, 1, 0).unwrap();
        let t = [[i32::MAX, i32::MIN], [i32::MIN, i32::MAX], [0, 0]];
        // x = 2^31 - 2 + 2^-32 and y = -2^31 + 1 - 2^-32, to the nearest integers.
        assert_eq!(point(b, &t), [i32::MAX - 1, i32::MIN + 1]);
        let c = Barycentric::from_bits(1 << 31, 0, 1 << 31).unwrap();
        // Exactly halfway: -0.5 rounds towards +∞.
        assert_eq!(point(c, &[[-1], [7], [0]]), [0]);
        assert_eq!(point(c, &[[1], [7], [0]]), [1]);
    }

    #[test]
    fn f32_form_rejects_non_finite_vertices_only() {
        let t = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        assert_eq!(point_f32([0.5, 0.25, 0.25], &t), Some([0.25, 0.25, 0.0]));
        let mut bad = t;
        bad[1][2] = f32::NAN;
        assert_eq!(point_f32([0.5, 0.25, 0.25], &bad), None);
        bad[1][2] = f32::INFINITY;
        assert_eq!(point_f32([0.5, 0.25, 0.25], &bad), None);
        assert_eq!(point_f32([f32::NAN, -1.0, 0.0], &t), Some([0.0, 1.0, 0.0]));
        let big = [[f32::MAX; 2], [f32::MAX; 2], [-f32::MAX; 2]];
        let p = point_f32([0.6, 0.6, 0.0], &big).unwrap();
        assert_eq!(p, [f32::MAX; 2]);
    }
}
