//! The `f32` façade for renderer code: `f32` sample in, `f32` barycentrics out.
//!
//! Both directions go through the exact integer mapping; the floats are only the
//! interface. Each output coordinate is the correctly rounded `f32` of the *exact*
//! rational centroid (not of its 0.32 approximation), so the façade is at least as
//! accurate as the seed's float loop on every input.

use super::{invert, sample, sample_64};
use crate::barycentric::Barycentric;
use crate::sample_format::{sample_from_f32, sample_from_f64, sample_to_f32};

/// The Basu–Owen mapping for `f32` code: `u` in `[0, 1)` to `[b0, b1, b2]`.
///
/// `u` is first converted by [`sample_from_f32`]: exact for `u` in `[0, 1)`; NaN,
/// `-0.0`, negative values and `-∞` give sample 0; values `≥ 1` and `+∞` give the last
/// sample `u32::MAX` (the limit as `u → 1⁻`, so `1.0` does not wrap to the first cell as
/// the seed's `uint32_t(u * 2^32)` conversion may). Every coordinate is the correctly
/// rounded `f32` of the exact centroid, positive and below one; their `f32` sum is within
/// a few units in the last place of one (the exact sum is one in the fixed-point
/// [`sample`]).
#[inline]
#[must_use]
pub fn sample_f32(u: f32) -> [f32; 3] {
    sample(sample_from_f32(u))
        .to_bits()
        .map(centroid_coordinate_to_f32)
}

/// The 64-bit mapping for `f64` code: `u` in `[0, 1)` to `[b0, b1, b2]`, each the
/// correctly rounded `f64` of the exact level-32 centroid.
///
/// `u` is converted by [`sample_from_f64`] with the same rules as [`sample_f32`]
/// (NaN and negatives to 0, `≥ 1` to `u64::MAX`).
#[inline]
#[must_use]
pub fn sample_64_f64(u: f64) -> [f64; 3] {
    sample_64(sample_from_f64(u))
        .to_bits()
        .map(centroid_coordinate_to_f64)
}

/// The inverse of [`sample_f32`] for a point given by `f32` barycentrics
/// `b = [b0, b1, b2]` (the shape of every family's `invert_f32`; `b2` is not read, it
/// is implied by `b0` and `b1`): the sample, as `f32` in `[0, 1)`, whose level-16 cell
/// contains the point (rounded down to a multiple of `2^-24`, the `f32` grid below one).
///
/// `b0` and `b1` are clamped into `[0, 1]` (NaN counts as 0) and truncated to 0.32
/// fixed point; a pair with `b0 + b1 > 1` is first projected onto the edge `b2 = 0` by
/// lowering `b1`, and a vertex (not representable in 0.32) is moved inside by `2^-32`.
#[inline]
#[must_use]
pub fn invert_f32(b: [f32; 3]) -> f32 {
    // b2 is implied by b0 and b1 (the same shape as the other families' invert_f32).
    sample_to_f32(invert(Barycentric::from_f32(b[0], b[1])))
}

/// `b0`, `b1` as `f32` to the nearest valid [`Barycentric`], with the total rules of
/// [`invert_f32`]: the same as [`Barycentric::from_f32`], which is where it lives now.
#[must_use]
pub fn barycentric_from_f32(b0: f32, b1: f32) -> Barycentric {
    Barycentric::from_f32(b0, b1)
}

/// A centroid coordinate in 0.32 fixed point to the correctly rounded `f32` of the
/// exact value it approximates.
///
/// Every level-16 centroid coordinate is `n / (3·2^16)` for an integer `n < 3·2^16`
/// and its 0.32 value is within `2^-32` of it, i.e. within `3·2^-16` of `n` in units
/// of `1/(3·2^16)`: rounding `3·raw / 2^16` recovers `n` exactly. `n` fits in 18 bits,
/// so `n as f32` is exact, the division by 3 is one correctly rounded IEEE operation and
/// the scaling by `2^-16` is exact (no subnormals: `n ≥ 1`).
#[inline]
fn centroid_coordinate_to_f32(raw: u32) -> f32 {
    let n = ((3 * u64::from(raw) + (1 << 15)) >> 16) as u32;
    n as f32 / 3.0 * (1.0 / 65536.0)
}

/// [`centroid_coordinate_to_f32`] at level 32: the coordinate is `n / (3·2^32)` with
/// `n < 3·2^32 < 2^34` (exact in `f64`), recovered from the 0.64 value by rounding
/// `3·raw / 2^32`.
#[inline]
fn centroid_coordinate_to_f64(raw: u64) -> f64 {
    let n = ((3 * u128::from(raw) + (1 << 31)) >> 32) as u64;
    n as f64 / 3.0 * (1.0 / 4_294_967_296.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centroid_rounding_recovers_the_rational_numerator() {
        // n·2^32/(3·2^16) rounded to an integer, for every admissible n.
        for n in 1..3 * (1u64 << 16) {
            let raw =
                ((n << 32) / (3 << 16) + u64::from((n << 32) % (3 << 16) * 2 >= (3 << 16))) as u32;
            let expected = ((n as f64) / (3.0 * 65536.0)) as f32;
            assert_eq!(centroid_coordinate_to_f32(raw), expected, "n = {n}");
            assert_eq!(centroid_coordinate_to_f32(raw.wrapping_add(1)), expected);
            assert_eq!(centroid_coordinate_to_f32(raw.wrapping_sub(1)), expected);
        }
    }

    #[test]
    fn barycentric_from_f32_is_total() {
        let odd = [
            f32::NAN,
            -f32::INFINITY,
            -1.0,
            -0.0,
            0.0,
            f32::MIN_POSITIVE,
            1e-40,
            0.5,
            1.0,
            2.0,
            f32::INFINITY,
        ];
        for &a in &odd {
            for &b in &odd {
                let p = barycentric_from_f32(a, b);
                let s: u64 = p.to_bits().iter().map(|&x| u64::from(x)).sum();
                assert_eq!(s, 1 << 32);
            }
        }
        assert_eq!(
            barycentric_from_f32(0.25, 0.5).to_bits(),
            [1 << 30, 1 << 31, 1 << 30]
        );
        assert_eq!(
            barycentric_from_f32(0.75, 0.75).to_bits(),
            [3 << 30, 1 << 30, 0]
        );
    }

    #[test]
    fn barycentric_from_f32_keeps_b1_on_the_edge_b0_zero() {
        // Regression (found by tests/properties.rs): with b0 = 0 the cap on b1 wrapped to
        // 0, so every point of the edge b0 = 0 (and NaN or negative b0) went to vertex C.
        assert_eq!(
            barycentric_from_f32(0.0, 0.5).to_bits(),
            [0, 1 << 31, 1 << 31]
        );
        assert_eq!(
            barycentric_from_f32(f32::NAN, 2f32.powi(-32)).to_bits()[1],
            1
        );
        assert_eq!(barycentric_from_f32(-1.0, 1.0).to_bits(), [0, u32::MAX, 1]);
        // The sample of a point on that edge, not of the cell at vertex C.
        assert_eq!(invert_f32([0.0, 0.5, 0.5]), invert_f32([1e-9, 0.5, 0.5]));
    }
}
