//! The `f32` façade for renderer code: `f32` sample in, `f32` barycentrics out.
//!
//! Both directions go through the exact integer mapping; the floats are only the
//! interface. Each output coordinate is the correctly rounded `f32` of the *exact*
//! rational centroid (not of its 0.32 approximation), so the façade is at least as
//! accurate as the float loop of Pharr's reference code on every input.

use super::{invert, invert_64, sample, sample_64};
use crate::barycentric::Barycentric;
use crate::sample_format::{sample_from_f32, sample_from_f64, sample_to_f32};

/// The Basu–Owen mapping for `f32` code: `u` in `[0, 1)` to `[b0, b1, b2]`.
///
/// `u` is first converted by [`sample_from_f32`]: exact for `u` in `[0, 1)`; NaN,
/// `-0.0`, negative values and `-∞` give sample 0; values `≥ 1` and `+∞` give the last
/// sample `u32::MAX` (the limit as `u → 1⁻`, so `1.0` does not wrap to the first cell as
/// the reference code's `uint32_t(u * 2^32)` conversion may). Every coordinate is the correctly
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

/// The inverse of [`sample_64_f64`] for a point given by `f64` barycentrics
/// `b = [b0, b1, b2]` (`b2` is not read): the sample, as `f64` in `[0, 1)`, whose
/// level-32 cell contains the point, rounded down to a multiple of `2^-53` (the `f64`
/// grid below one). `b0`, `b1` follow [`Barycentric64::from_f64`](crate::Barycentric64::from_f64)'s
/// total rules (clamped, NaN as 0, projected onto `b2 = 0` when `b0 + b1 > 1`).
#[inline]
#[must_use]
pub fn invert_64_f64(b: [f64; 3]) -> f64 {
    let u = invert_64(crate::Barycentric64::from_f64(b[0], b[1]));
    (u >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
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

/// [`super::sample_f32_slice`]: [`sample_f32`] element by element, computed in the
/// blocked 16-bit form of the forward map (`forward.rs`) with a cheaper exact
/// conversion. `out.len()` must equal `samples.len()`.
pub(super) fn sample_f32_blocked(samples: &[f32], out: &mut [[f32; 3]]) {
    super::forward::blocked(samples, sample_from_f32_lanes, out, |a, b, m| {
        let c = super::forward::high_b2(a, b, m);
        [a, b, c].map(|hi| centroid_from_high_half(hi, m))
    });
}

/// [`sample_from_f32`] in operations that vectorize (Rust's saturating `as` from `f32`
/// is done lane by lane on SSE2): the same result for every `f32`.
///
/// Invariant: `x = max(u·2^32, 0)` is exact (a power-of-two scaling) and sends NaN and
/// negatives to 0. Below `2^32`, `x = h·2^16 + l` with `h = ⌊x/2^16⌋` and `l = x - h·2^16`
/// (exact: `l` is made of bits of `x`), both in `[0, 2^16)`; each is floored by
/// [`floor_small`] and read as an integer from the bits of `v + 2^23`. From `2^32` up the
/// result saturates to `u32::MAX`. Checked against `sample_from_f32` by the tests.
#[inline(always)]
fn sample_from_f32_lanes(u: f32) -> u32 {
    const TWO_32: f32 = 4_294_967_296.0;
    let x = (u * TWO_32).max(0.0);
    let h = floor_small(x * (1.0 / 65_536.0));
    let l = floor_small(x - h * 65_536.0);
    let t = (integer_bits(h) << 16) | integer_bits(l);
    t | u32::from(x >= TWO_32).wrapping_neg()
}

/// `2^23`: adding it to a float in `[0, 2^23)` rounds it to an integer in the low
/// mantissa bits.
const TWO_23: f32 = 8_388_608.0;

/// `⌊v⌋` for `v` in `[0, 2^16]`: `v + 2^23 - 2^23` is `v` rounded to the nearest integer
/// (exact operations: the sum has unit 1), one too big when it exceeds `v`. (Values of
/// `v` above `2^16` only occur for `x ≥ 2^32`, whose result is replaced.)
#[inline(always)]
fn floor_small(v: f32) -> f32 {
    let r = (v + TWO_23) - TWO_23;
    r - if r > v { 1.0 } else { 0.0 }
}

/// The integer value of an integral `v` in `[0, 2^23)`: the low mantissa bits of
/// `v + 2^23` (exact).
#[inline(always)]
fn integer_bits(v: f32) -> u32 {
    (v + TWO_23).to_bits() & 0x7F_FFFF
}

/// `-5/12` and `-1/12` rounded to `f32`: `r/3 - 3/4` for `r = 1, 2`.
const THIRD_LESS_THREE_QUARTERS: [f32; 2] = [-5.0 / 12.0, -1.0 / 12.0];

/// The correctly rounded `f32` of a level-16 centroid coordinate from the high half `hi`
/// of its 0.32 value and `m = -p`: the same value as [`centroid_coordinate_to_f32`],
/// without a division.
///
/// Invariant: the low half of every coordinate is `0x5555`/`0x5556` when `p = 0` and
/// `0xAAAB`/`0xAAAA` when `p = 1` (`forward.rs`), so the coordinate is exactly
/// `(3·hi + r) / (3·2^16)` with `r = 1 + p`, i.e. `(hi + r/3)·2^-16`. `hi + 3/4` is
/// exact in `f32` (18 bits) and adding `fl(r/3 - 3/4)` rounds once to the correctly
/// rounded `hi + r/3`: checked for every `hi < 2^16` and both `r` by the test
/// `high_half_conversion_is_the_correctly_rounded_division` (a plain `hi + fl(r/3)`
/// fails at `hi = 1`, `r = 2`, a tie). The scaling by `2^-16` is exact.
#[inline(always)]
fn centroid_from_high_half(hi: u16, m: u16) -> f32 {
    let [c1, c2] = THIRD_LESS_THREE_QUARTERS.map(f32::to_bits);
    // c1 or c2 without a branch: m is 0 or 0xFFFF, widened to 0 or all 32 ones.
    let c = f32::from_bits(c1 ^ ((c1 ^ c2) & (u32::from(m) * 0x1_0001)));
    ((f32::from(hi) + 0.75) + c) * (1.0 / 65536.0)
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
    fn lane_conversion_equals_sample_from_f32() {
        let stride = if cfg!(miri) { 1 << 24 } else { 61 };
        let specials = [
            0,
            1,
            0x3f7f_ffff,
            0x3f80_0000,
            0x4f00_0000,
            0x4f80_0000,
            0x7f80_0000,
        ];
        for bits in (0..=u32::MAX).step_by(stride).chain(specials) {
            for u in [f32::from_bits(bits), -f32::from_bits(bits)] {
                assert_eq!(sample_from_f32_lanes(u), sample_from_f32(u), "{bits:#x}");
            }
        }
        assert_eq!(sample_from_f32_lanes(f32::NAN), 0);
    }

    #[test]
    fn high_half_conversion_is_the_correctly_rounded_division() {
        for hi in 0..=u16::MAX {
            for (r, m) in [(1, 0), (2, u16::MAX)] {
                let n = 3 * u32::from(hi) + r;
                let exact = n as f32 / 3.0 * (1.0 / 65536.0);
                assert_eq!(
                    centroid_from_high_half(hi, m).to_bits(),
                    exact.to_bits(),
                    "hi = {hi}, r = {r}"
                );
            }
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
                let p = Barycentric::from_f32(a, b);
                let s: u64 = p.to_bits().iter().map(|&x| u64::from(x)).sum();
                assert_eq!(s, 1 << 32);
            }
        }
        assert_eq!(
            Barycentric::from_f32(0.25, 0.5).to_bits(),
            [1 << 30, 1 << 31, 1 << 30]
        );
        assert_eq!(
            Barycentric::from_f32(0.75, 0.75).to_bits(),
            [3 << 30, 1 << 30, 0]
        );
    }

    #[test]
    fn barycentric_from_f32_keeps_b1_on_the_edge_b0_zero() {
        // Regression (found by tests/properties.rs): with b0 = 0 the cap on b1 wrapped to
        // 0, so every point of the edge b0 = 0 (and NaN or negative b0) went to vertex C.
        assert_eq!(
            Barycentric::from_f32(0.0, 0.5).to_bits(),
            [0, 1 << 31, 1 << 31]
        );
        assert_eq!(
            Barycentric::from_f32(f32::NAN, 2f32.powi(-32)).to_bits()[1],
            1
        );
        assert_eq!(Barycentric::from_f32(-1.0, 1.0).to_bits(), [0, u32::MAX, 1]);
        // The sample of a point on that edge, not of the cell at vertex C.
        assert_eq!(invert_f32([0.0, 0.5, 0.5]), invert_f32([1e-9, 0.5, 0.5]));
    }
}
