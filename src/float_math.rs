//! The float functions the `f32` maps need, from std when the `std` feature is on and
//! from `libm` otherwise.
//!
//! `libm::sqrtf` on x86 is a `sqrtss` in inline assembly, which the compiler cannot
//! vectorize across a loop; std's `f32::sqrt` is the compiler's intrinsic and becomes
//! `sqrtps`. Both are correctly rounded (IEEE 754 requires it of square root), so the
//! results are bit-identical (tested on every `f32` in `[0, 1]` with the feature on).

/// `√x`, correctly rounded.
#[inline(always)]
pub(crate) fn sqrtf(x: f32) -> f32 {
    #[cfg(feature = "std")]
    {
        std::primitive::f32::sqrt(x)
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sqrtf(x)
    }
}

#[cfg(all(test, feature = "std"))]
mod tests {
    #[test]
    fn std_and_libm_square_roots_are_bit_identical_on_the_unit_interval() {
        let stride = if cfg!(miri) { 1 << 20 } else { 1 };
        for bits in (0..=1.0f32.to_bits()).step_by(stride) {
            let x = f32::from_bits(bits);
            assert_eq!(
                super::sqrtf(x).to_bits(),
                libm::sqrtf(x).to_bits(),
                "x = {x:e}"
            );
        }
    }
}
