//! The traditional square-root mapping (pbrt-v3 `UniformSampleTriangle`, the
//! baseline of Pharr's note): `b0 = 1 - √u0`, `b1 = u1·√u0`, `b2 = (1 - u1)·√u0`.
//!
//! `√u0` picks the distance from vertex `A` (the triangle's area grows as its square) and
//! `u1` the position across; the density is uniform, `2` with respect to area on the
//! reference triangle `A = (1, 0)`, `B = (0, 1)`, `C = (0, 0)` (area `1/2`).
//!
//! | function | direction | arithmetic |
//! |---|---|---|
//! | [`sample`] / [`invert`] | `[u32; 2]` ↔ [`Barycentric`] | integers, exact integer square root |
//! | [`sample_f32`] / [`invert_f32`] | `[f32; 2]` ↔ `[f32; 3]` | `f32` (`libm::sqrtf`, or std's with the `std` feature), pbrt's formula |
//! | [`pdf`] | density | `2` |
//! | [`SquareRoot`](crate::SquareRoot)`::{sample_slice, invert_slice}` ([`Mapping`](crate::Mapping)) | slices | the scalar maps over slices |
//!
//! # Rounding of the fixed-point map
//!
//! A 2-D sample `[u0, u1]` of raw `u32`s is read at the *midpoint* of its `2^-32` cell,
//! `(u + ½)/2^32`, so `√u0` is never `0` and the map never lands on a vertex (which
//! [`Barycentric`] cannot hold). With `N = (2·u0 + 1)·2^31`:
//!
//! - `s`, the raw `0.32` value of `√u0`, is the nearest integer to `√N` (exact, from
//!   [`u64::isqrt`]; `√N` is never a half-integer), except that the one input
//!   `u0 = u32::MAX`, where it would be `2^32`, gets `2^32 - 1`;
//! - `b0 = 2^32 - s` (as exact as `s`: error `≤ ½` unit in the last place, `¾` for
//!   `u0 = u32::MAX`);
//! - `b1` is `(2·u1 + 1)·s / 2^33` rounded to nearest, ties up (error `≤ ½` unit
//!   against the exactly computed `s`);
//! - `b2 = s - b1`, so `b1 + b2 = s` and the raw sum is exactly `2^32`.
//!
//! Against the exact `1 - √u0`, `u1·√u0`, `(1 - u1)·√u0` this puts `b0` within half a
//! unit in the last place and `b1`, `b2` within one unit (each carries a share of
//! `s`'s half unit); checked by test against exact integer and `f64` references.
//!
//! # The inverse and its round trip
//!
//! [`invert`] uses `s = b1 + b2 = 2^32 - b0` and returns `⌊s²/2^32⌋` and
//! `⌊b1·2^32/s⌋` (saturated to `u32::MAX`): the samples whose midpoints map nearest.
//! The square root halves resolution near `u0 = 1` and `u1` is lost near vertex `A`
//! (where all of `[0, 1)` shrinks onto a few points), so `invert(sample(u))` is exact
//! only where the forward map is injective; the bounds, checked by test, are
//! `|Δu0| ≤ 1` and `|Δu1| ≤ 2^31/s + 1` units of `2^-32`. The other way round is exact
//! on the image: `sample(invert(b)) == b` for every point `sample` produces (tested on
//! random samples and the edges of the square), so `invert` only loses which of the
//! merged samples it was.
//!
//! # Example
//!
//! ```
//! use trisample::square_root;
//!
//! // u0 = 1/2, u1 = 1/4 (read at the middle of their 2^-32 cells).
//! let b = square_root::sample([1 << 31, 1 << 30]);
//! let b0 = b.b0().to_num::<f64>();
//! assert!((b0 - (1.0 - 0.5f64.sqrt())).abs() < 1e-9); // b0 = 1 - √u0
//! // The inverse, within one unit in the last place.
//! let [s0, s1] = square_root::invert(b);
//! assert!(s0.abs_diff(1 << 31) <= 1 && s1.abs_diff(1 << 30) <= 1);
//! // pbrt's f32 formula.
//! let p = square_root::sample_f32([0.5, 0.25]);
//! assert!((p[0] + p[1] + p[2] - 1.0).abs() < 1e-6);
//! ```

use crate::barycentric::Barycentric;
use crate::sample_format::clamp_unit_f32;
use crate::sample_format::saturate_u32;

/// The traditional mapping in fixed point: a 2-D sample `[u0, u1]` (each `u/2^32`, read
/// at the midpoint of its cell) to `b0 = 1 - √u0`, `b1 = u1·√u0`, `b2 = 1 - b0 - b1`.
///
/// Total and branch-free; rounding as in the [module docs](self): every coordinate
/// within one unit in the last place of the exact value, the raw sum exactly `2^32`, and
/// never a vertex.
#[inline]
#[must_use]
pub const fn sample(u: [u32; 2]) -> Barycentric {
    let [u0, u1] = u;
    // N = (u0 + 1/2)·2^32 in units of 2^-64, below 2^64.
    let n = ((u0 as u64) << 32) | (1 << 31);
    let r = n.isqrt();
    // √N lies in [r, r + 1); it is nearer r + 1 iff N > (r + ½)² = r² + r + ¼, i.e. (N an
    // integer) iff N - r² > r. N - r² ≤ 2r, no overflow.
    let s = r + ((n - r * r > r) as u64);
    // Only u0 = u32::MAX rounds to 2^32 (b0 = 0 would be fine, but then b1 or b2 could
    // be one, a vertex): keep s below 2^32.
    let s = if s > u32::MAX as u64 {
        u32::MAX as u64
    } else {
        s
    };
    // b1 = round((u1 + ½)·s) = ⌊((2u1 + 1)·s + 2^32) / 2^33⌋; the product needs 65 bits.
    let b1 = (((((u1 as u128) << 1) | 1) * s as u128 + (1 << 32)) >> 33) as u64;
    // (2u1 + 1) < 2^33, so b1 ≤ s < 2^32: all three fit, none is 2^32.
    let b0 = (1u64 << 32) - s;
    let b2 = s - b1;
    Barycentric::from_bits_unchecked_sum(b0 as u32, b1 as u32, b2 as u32)
}

/// The inverse of [`sample`]: the 2-D sample whose cell midpoint maps nearest to `b`.
///
/// Total on [`Barycentric`]. With `s = b1 + b2` it returns `[⌊s²/2^32⌋, ⌊b1·2^32/s⌋]`,
/// saturated to `u32::MAX` (points with `b0 = 0` or `b2 = 0`, on the far edges, map to
/// the last sample). Round trip: see the [module docs](self).
#[inline]
#[must_use]
pub const fn invert(b: Barycentric) -> [u32; 2] {
    let [b0, b1, _] = b.to_bits();
    // s = 1 - b0 in [2^-32, 1]: b0 is at most 2^32 - 1, so s ≥ 1 (no division by zero).
    let s = (1u64 << 32) - b0 as u64;
    let u0 = ((s as u128 * s as u128) >> 32) as u64;
    let u1 = ((b1 as u64) << 32) / s;
    [saturate_u32(u0), saturate_u32(u1)]
}

/// The density of [`sample`] and [`sample_f32`] with respect to area on the reference
/// triangle: uniform, `1 / area = 2`, at every point.
#[inline]
#[must_use]
pub const fn pdf(_b: Barycentric) -> f32 {
    super::UNIFORM_DENSITY
}

/// The traditional mapping in `f32`, pbrt-v3's formula: `su = √u0`, `[1 - su, u1·su,
/// su - u1·su]`.
///
/// Each `u` is clamped into `[0, 1)` first (NaN and values `≤ 0` give `0`, values `≥ 1`
/// the largest `f32` below one). `b0 = 1 - √u0` is exactly `1.0` for `u0 = 0` (vertex
/// `A`). The three results are non-negative and at most one; their `f32` sum is within
/// `2^-23` of one (not exact: use [`sample`] for an exact sum).
#[inline]
#[must_use]
pub fn sample_f32(u: [f32; 2]) -> [f32; 3] {
    let su = crate::float_math::sqrtf(clamp_unit_f32(u[0]));
    let b1 = clamp_unit_f32(u[1]) * su;
    [1.0 - su, b1, su - b1]
}

/// The inverse of [`sample_f32`]: `[b0, b1, b2]` to `[u0, u1] = [(b1 + b2)², b1 / (b1 +
/// b2)]`.
///
/// Only `b1` and `b2` are read (`b1 + b2` is more accurate than `1 - b0` near vertex
/// `A`). Both are clamped into `[0, 1)` first (NaN and negatives to 0); on vertex `A`
/// (`b1 + b2 = 0`) `u1` is `0`. The results are clamped into `[0, 1)`.
#[inline]
#[must_use]
pub fn invert_f32(b: [f32; 3]) -> [f32; 2] {
    let b1 = clamp_unit_f32(b[1]);
    let s = b1 + clamp_unit_f32(b[2]);
    let u1 = if s > 0.0 { b1 / s } else { 0.0 };
    [clamp_unit_f32(s * s), clamp_unit_f32(u1)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_square_root_matches_a_plain_search() {
        // The rounding rule `N - r² > r` against the plain definition: the integer
        // among r, r + 1 whose square is nearer N (4N compared with (2s ± 1)²).
        for u0 in (0..=u32::MAX).step_by(9_973).chain([0, 1, 2, u32::MAX - 1]) {
            let s = (1u64 << 32) - u64::from(sample([u0, 0]).to_bits()[0]);
            let n = (u128::from(u0) << 32) | (1 << 31);
            if u0 < u32::MAX {
                let (lo, hi) = (2 * u128::from(s) - 1, 2 * u128::from(s) + 1);
                assert!(lo * lo < 4 * n && 4 * n < hi * hi, "u0 = {u0}");
            }
        }
        assert_eq!(sample([u32::MAX, 0]).to_bits()[0], 1);
    }

    #[test]
    fn corners_of_the_sample_square() {
        // u0 = 0: s = round(√2^31) = 46341 (46340.95...).
        assert_eq!(
            sample([0, 0]).to_bits(),
            [0u32.wrapping_sub(46_341), 0, 46_341]
        );
        assert_eq!(
            sample([0, u32::MAX]).to_bits(),
            [0u32.wrapping_sub(46_341), 46_341, 0]
        );
        assert_eq!(sample([u32::MAX, u32::MAX]).to_bits(), [1, u32::MAX, 0]);
        assert_eq!(invert(sample([0, 0])), [0, 0]);
        assert_eq!(pdf(sample([5, 7])), 2.0);
    }

    #[test]
    fn f32_form_is_total() {
        for u in [f32::NAN, -1.0, 0.0, 0.5, 1.0, f32::INFINITY] {
            for v in [f32::NAN, -1.0, 0.0, 0.5, 1.0, f32::INFINITY] {
                let b = sample_f32([u, v]);
                assert!(b.iter().all(|x| (0.0..=1.0).contains(x)), "{u} {v}: {b:?}");
                let w = invert_f32(b);
                assert!(w.iter().all(|x| (0.0..1.0).contains(x)));
            }
        }
        assert_eq!(sample_f32([0.25, 0.5]), [0.5, 0.25, 0.25]);
        assert_eq!(invert_f32([0.5, 0.25, 0.25]), [0.25, 0.5]);
    }
}
