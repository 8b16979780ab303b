//! What a sample is: a `u32` (or `u64`) read as the binary fraction `u / 2^32`, and how
//! floats enter and leave that format.

/// A float sample in `[0, 1)` to the 0.32 fixed-point sample `⌊u · 2^32⌋`.
///
/// Exact for every `f32` in `[0, 1)` (scaling by `2^32` is exact and the largest `f32`
/// below one gives `2^32 - 2^8`). Total on every bit pattern: NaN, `-0.0`, negatives
/// and `-∞` give `0`; subnormals and other values below `2^-32` give `0`; values `≥ 1`
/// and `+∞` saturate to `u32::MAX`, the last sample (the limit from below), instead of
/// overflowing the conversion.
#[inline]
#[must_use]
pub fn sample_from_f32(u: f32) -> u32 {
    // Rust's float-to-int `as` is defined to saturate and to send NaN to 0.
    (u * 4_294_967_296.0) as u32
}

/// A float sample in `[0, 1)` to the 0.64 fixed-point sample `⌊u · 2^64⌋`, with the
/// rules of [`sample_from_f32`]: exact on `[0, 1)`, NaN and values `≤ 0` give `0`,
/// values `≥ 1` and `+∞` give `u64::MAX`.
#[inline]
#[must_use]
pub fn sample_from_f64(u: f64) -> u64 {
    (u * 18_446_744_073_709_551_616.0) as u64
}

/// A 0.32 fixed-point sample to `f32`, rounded *down* to the `f32` grid (a multiple of
/// `2^-24`), so the result is always in `[0, 1)`; round-to-nearest would turn samples
/// within `2^-25` of one into `1.0`.
#[inline]
#[must_use]
pub fn sample_to_f32(u: u32) -> f32 {
    (u >> 8) as f32 * (1.0 / 16_777_216.0)
}

/// The largest `f32` below one, `1 - 2^-24`.
pub(crate) const F32_BELOW_ONE: f32 = 1.0 - f32::EPSILON / 2.0;

/// An `f32` sample clamped into `[0, 1)` without quantising it: NaN, `-0.0` and values
/// `≤ 0` give `0.0`; values `≥ 1` (and `+∞`) give [`F32_BELOW_ONE`]; everything else is
/// returned unchanged. The `f32` mappings apply it to every input coordinate.
#[inline]
#[must_use]
pub(crate) fn clamp_unit_f32(u: f32) -> f32 {
    // Two selects, which vectorize (`u > 0.0` is false for NaN and for both zeros); the
    // same cases as `if u.is_nan() || u <= 0.0 { 0.0 } else if u < 1.0 { u } else { .. }`,
    // whose `||` kept the loops of the f32 maps scalar. Each select has the shape
    // `if a OP b { a } else { b }`, which x86 does in one instruction (`maxps`, `minps`:
    // they return the second operand when the comparison is false, so NaN and -0.0 give
    // +0.0 here exactly as the select does). The second compares with F32_BELOW_ONE
    // rather than 1.0: `positive` is never NaN, and `positive < 1` and
    // `positive < F32_BELOW_ONE` differ only at `positive == F32_BELOW_ONE`, which both
    // forms return (checked against the `< 1.0` form on every f32 by test).
    let positive = if u > 0.0 { u } else { 0.0 };
    if positive < F32_BELOW_ONE {
        positive
    } else {
        F32_BELOW_ONE
    }
}

/// `x` clamped to `u32::MAX`: the fixed-point maps saturate at the top of the sample
/// range instead of wrapping to its bottom.
#[inline]
pub(crate) const fn saturate_u32(x: u64) -> u32 {
    if x > u32::MAX as u64 {
        u32::MAX
    } else {
        x as u32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_f32_class_has_a_defined_sample() {
        assert_eq!(sample_from_f32(f32::NAN), 0);
        assert_eq!(sample_from_f32(-f32::NAN), 0);
        assert_eq!(sample_from_f32(-0.0), 0);
        assert_eq!(sample_from_f32(-1.0), 0);
        assert_eq!(sample_from_f32(f32::NEG_INFINITY), 0);
        assert_eq!(sample_from_f32(f32::from_bits(1)), 0); // smallest subnormal
        assert_eq!(sample_from_f32(2.0f32.powi(-32)), 1);
        assert_eq!(sample_from_f32(0.5), 1 << 31);
        assert_eq!(sample_from_f32(1.0 - f32::EPSILON / 2.0), u32::MAX - 255);
        assert_eq!(sample_from_f32(1.0), u32::MAX);
        assert_eq!(sample_from_f32(f32::INFINITY), u32::MAX);
        assert_eq!(sample_from_f32(f32::MAX), u32::MAX);
    }

    #[test]
    fn every_f64_class_has_a_defined_sample() {
        assert_eq!(sample_from_f64(f64::NAN), 0);
        assert_eq!(sample_from_f64(-0.0), 0);
        assert_eq!(sample_from_f64(f64::NEG_INFINITY), 0);
        assert_eq!(sample_from_f64(0.5), 1 << 63);
        assert_eq!(sample_from_f64(1.0 - f64::EPSILON / 2.0), u64::MAX - 2047);
        assert_eq!(sample_from_f64(1.0), u64::MAX);
        assert_eq!(sample_from_f64(f64::INFINITY), u64::MAX);
    }

    #[test]
    fn clamp_unit_f32_is_the_plain_clamp_on_every_f32() {
        // The plain form the min/max-shaped selects replace (see clamp_unit_f32).
        fn plain(u: f32) -> f32 {
            if u.is_nan() || u <= 0.0 {
                0.0
            } else if u < 1.0 {
                u
            } else {
                F32_BELOW_ONE
            }
        }
        let stride = if cfg!(miri) { (1 << 22) + 1 } else { 1 };
        for bits in (0..=u32::MAX).step_by(stride) {
            let u = f32::from_bits(bits);
            assert_eq!(clamp_unit_f32(u).to_bits(), plain(u).to_bits(), "{bits:#x}");
        }
    }

    #[test]
    fn clamp_unit_f32_is_total_and_keeps_the_unit_interval() {
        assert_eq!(clamp_unit_f32(f32::NAN).to_bits(), 0);
        assert_eq!(clamp_unit_f32(-0.0).to_bits(), 0);
        assert_eq!(clamp_unit_f32(-3.0), 0.0);
        assert_eq!(clamp_unit_f32(f32::NEG_INFINITY), 0.0);
        assert_eq!(clamp_unit_f32(f32::from_bits(1)), f32::from_bits(1));
        assert_eq!(clamp_unit_f32(0.75), 0.75);
        assert_eq!(clamp_unit_f32(1.0), F32_BELOW_ONE);
        assert_eq!(clamp_unit_f32(f32::INFINITY), F32_BELOW_ONE);
        assert_eq!(F32_BELOW_ONE.to_bits() + 1, 1.0f32.to_bits());
    }

    #[test]
    fn f32_samples_round_trip_and_stay_below_one() {
        assert_eq!(sample_to_f32(u32::MAX), 1.0 - f32::EPSILON / 2.0);
        for u in (0..=u32::MAX).step_by(65_537) {
            let f = sample_to_f32(u);
            assert!((0.0..1.0).contains(&f));
            assert_eq!(sample_from_f32(f), u & !0xFF);
        }
    }
}
