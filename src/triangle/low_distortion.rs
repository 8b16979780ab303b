//! Heitz's low-distortion square-to-triangle map (Heitz 2019, "A Low-Distortion Map
//! Between Triangle and Square"; pbrt-v4 `SampleUniformTriangle`).
//!
//! The square is folded along its diagonal: above it (`u0 < u1`) `b0 = u0/2`,
//! `b1 = u1 - b0`; below it `b1 = u1/2`, `b0 = u0 - b1`; `b2 = 1 - b0 - b1`. Each half of
//! the square maps linearly (Jacobian `1/2`) onto the whole triangle, so the density is
//! uniform, `2` on the reference triangle `A = (1, 0)`, `B = (0, 1)`, `C = (0, 0)`, and
//! square cells stay nearly square (unlike the square root of [`square_root`](super::square_root)).
//!
//! | function | direction | arithmetic |
//! |---|---|---|
//! | [`sample`] / [`invert`] | `[u32; 2]` ↔ [`Barycentric`] | exact: a shift and subtractions |
//! | [`sample_f32`] / [`invert_f32`] | `[f32; 2]` ↔ `[f32; 3]` | `f32`, pbrt-v4's formulas |
//! | [`pdf`] | density | `2` |
//! | [`LowDistortion`](crate::LowDistortion)`::{sample_slice, invert_slice}` ([`Mapping`](crate::Mapping)) | slices | the scalar maps over slices |
//!
//! # Exactness of the fixed-point map
//!
//! The square holds `2^64` samples and the triangle about `2^63` points of the `0.32`
//! grid, so the map is two-to-one: it halves *down* (`⌊u0/2⌋`, or `⌊u1/2⌋` below the
//! diagonal), and every result is the exact Heitz image of the sample with that
//! coordinate's lowest bit cleared. The sum is exact (above the diagonal `b0 + b1 = u1`,
//! below it `b0 + b1 = u0`, so `b2 = 1 - u1` or `1 - u0` exactly).
//!
//! The one sample that would land on a vertex, `[0, 0]` (vertex `C`), is moved inside by
//! one unit to `b0 = 2^-32`, the image of `[1, 0]`.
//!
//! The inverse is exact the other way: `sample(invert(b)) == b` for every point with
//! `b2 > 0`, and `invert(sample(u))` is `u` with the halved coordinate's lowest bit
//! cleared (`[0, 0]` gives `[1, 0]`). Points on the edge `b2 = 0` correspond to a
//! coordinate equal to one, which saturates to `u32::MAX`.
//!
//! # Example
//!
//! ```
//! use trisample::low_distortion;
//!
//! let b = low_distortion::sample([3 << 30, 1 << 29]);
//! // The map is 2-to-1 onto the 0.32 grid, so the inverse returns a sample of the same
//! // point (not always the same sample).
//! assert_eq!(low_distortion::sample(low_distortion::invert(b)), b);
//! let p = low_distortion::sample_f32([0.75, 0.125]);
//! assert!((p[0] + p[1] + p[2] - 1.0).abs() < 1e-6);
//! ```

use crate::barycentric::Barycentric;
use crate::sample_format::clamp_unit_f32;
use crate::sample_format::saturate_u32;

/// Heitz's map in fixed point: `[u0, u1]` (each `u/2^32`) to the exact image of the
/// sample with the halved coordinate rounded down to even (see the [module
/// docs](self)). Total; the raw sum is exactly `2^32`; never a vertex.
#[inline]
#[must_use]
pub const fn sample(u: [u32; 2]) -> Barycentric {
    let [u0, u1] = u;
    let (b0, b1, b2) = if u0 < u1 {
        // u1 > u0 ≥ 0: b2 = 2^32 - u1 is in [1, 2^32 - 1]; b1 = u1 - ⌊u0/2⌋ ≤ u1.
        let b0 = u0 >> 1;
        (b0, u1 - b0, u1.wrapping_neg())
    } else {
        // u0 ≥ u1 ≥ 2⌊u1/2⌋, so b0 ≥ b1 ≥ 0; b2 = 2^32 - u0 is 2^32 only for u0 = 0.
        let b1 = u1 >> 1;
        // [0, 0] would be vertex C: give it the image of [1, 0], b0 = 1, b2 = 2^32 - 1.
        let u0 = if u0 == 0 { 1 } else { u0 };
        (u0 - b1, b1, u0.wrapping_neg())
    };
    Barycentric::from_bits_unchecked_sum(b0, b1, b2)
}

/// The inverse of [`sample`]: `b0 ≥ b1` gives `[b0 + b1, 2·b1]`, otherwise
/// `[2·b0, b0 + b1]` (pbrt-v4's `InvertUniformTriangleSample`, exact in integers).
///
/// Total on [`Barycentric`]; on the edge `b2 = 0` a coordinate would be one and is
/// saturated to `u32::MAX`. `sample(invert(b)) == b` whenever `b2 > 0`.
#[inline]
#[must_use]
pub const fn invert(b: Barycentric) -> [u32; 2] {
    let [b0, b1, _] = b.to_bits();
    let sum = b0 as u64 + b1 as u64; // ≤ 2^32, = 2^32 only when b2 = 0
    let (u0, u1) = if b0 >= b1 {
        (sum, 2 * b1 as u64) // 2·b1 ≤ b0 + b1
    } else {
        (2 * b0 as u64, sum) // 2·b0 < b0 + b1
    };
    [saturate_u32(u0), saturate_u32(u1)]
}

/// The density of [`sample`] and [`sample_f32`] with respect to area on the reference
/// triangle: uniform, `1 / area = 2`.
#[inline]
#[must_use]
pub const fn pdf(_b: Barycentric) -> f32 {
    super::UNIFORM_DENSITY
}

/// Heitz's map in `f32`, pbrt-v4's formula. Each `u` is clamped into `[0, 1)` first (NaN
/// and values `≤ 0` give `0`, values `≥ 1` the largest `f32` below one). The results are
/// in `[0, 1]` and `b2 = 1 - b0 - b1` is computed in `f32`, so the sum is within
/// `2^-24` of one rather than exact.
#[inline]
#[must_use]
pub fn sample_f32(u: [f32; 2]) -> [f32; 3] {
    let [u0, u1] = u.map(clamp_unit_f32);
    // pbrt-v4's `if u0 < u1 { b0 = u0/2, b1 = u1 - b0 } else { b1 = u1/2, b0 = u0 - b1 }`
    // with one halving and one subtraction on selected operands (the same operations on
    // the same values, so the same bits; checked against the two-branch form by test):
    // selects of the inputs and of the outputs vectorize where the two branches did not.
    let above = u0 < u1;
    let (halved, other) = if above { (u0, u1) } else { (u1, u0) };
    let half = halved / 2.0;
    let rest = other - half;
    let (b0, b1) = if above { (half, rest) } else { (rest, half) };
    [b0, b1, 1.0 - b0 - b1]
}

/// The inverse of [`sample_f32`] (pbrt-v4's `InvertUniformTriangleSample`); reads `b0`
/// and `b1`, clamped into `[0, 1)` first (NaN to 0), and clamps the results into
/// `[0, 1)`.
#[inline]
#[must_use]
pub fn invert_f32(b: [f32; 3]) -> [f32; 2] {
    let b0 = clamp_unit_f32(b[0]);
    let b1 = clamp_unit_f32(b[1]);
    let u = if b0 >= b1 {
        [b0 + b1, 2.0 * b1]
    } else {
        [2.0 * b0, b0 + b1]
    };
    u.map(clamp_unit_f32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corners_and_the_vertex_rule() {
        assert_eq!(sample([0, 0]).to_bits(), [1, 0, u32::MAX]);
        assert_eq!(sample([1, 0]), sample([0, 0]));
        assert_eq!(invert(sample([0, 0])), [1, 0]);
        assert_eq!(
            sample([u32::MAX, u32::MAX]).to_bits(),
            [1 << 31, (1 << 31) - 1, 1]
        );
        assert_eq!(sample([0, u32::MAX]).to_bits(), [0, u32::MAX, 1]);
        assert_eq!(sample([u32::MAX, 0]).to_bits(), [u32::MAX, 0, 1]);
        let edge = Barycentric::from_bits(1 << 31, 1 << 31, 0).unwrap();
        assert_eq!(invert(edge), [u32::MAX, u32::MAX]);
        assert_eq!(pdf(edge), 2.0);
    }

    #[test]
    fn f32_form_equals_pbrt_v4s_two_branches() {
        fn two_branches(u: [f32; 2]) -> [f32; 3] {
            let [u0, u1] = u.map(clamp_unit_f32);
            let (b0, b1) = if u0 < u1 {
                let b0 = u0 / 2.0;
                (b0, u1 - b0)
            } else {
                let b1 = u1 / 2.0;
                (u0 - b1, b1)
            };
            [b0, b1, 1.0 - b0 - b1]
        }
        let stride = if cfg!(miri) { (1 << 26) + 1 } else { 4_093 };
        let odd = [
            0,
            1,
            0x0080_0000,
            0x3f7f_ffff,
            0x3f80_0000,
            0x7fc0_0000,
            0x8000_0000,
        ];
        for a in (0..=u32::MAX).step_by(stride).chain(odd) {
            for b in [a, a ^ 1, a.rotate_left(7), !a, a.wrapping_add(0x0040_0000)]
                .into_iter()
                .chain(odd)
            {
                let u = [f32::from_bits(a), f32::from_bits(b)];
                for u in [u, [u[1], u[0]]] {
                    assert_eq!(
                        sample_f32(u).map(f32::to_bits),
                        two_branches(u).map(f32::to_bits),
                        "{a:#x} {b:#x}"
                    );
                }
            }
        }
    }

    #[test]
    fn f32_form_is_total() {
        for u in [f32::NAN, -1.0, 0.0, 0.5, 1.0, f32::INFINITY] {
            for v in [f32::NAN, -1.0, 0.0, 0.5, 1.0, f32::INFINITY] {
                let b = sample_f32([u, v]);
                assert!(b.iter().all(|x| (0.0..=1.0).contains(x)), "{u} {v}: {b:?}");
                assert!(invert_f32(b).iter().all(|x| (0.0..1.0).contains(x)));
            }
        }
        assert_eq!(sample_f32([0.5, 0.25]), [0.375, 0.125, 0.5]);
        assert_eq!(invert_f32([0.375, 0.125, 0.5]), [0.5, 0.25]);
    }
}
