//! Radical inverses: the base-2 and base-4 van der Corput sequences, in O(1) bit
//! operations; each map is its own inverse (sample → index).
//!
//! The base-`b` van der Corput point of index `i` mirrors the base-`b` digits of `i`
//! about the radix point. As 0.32 samples:
//!
//! - **base 2** ([`van_der_corput_base2`]): reverse the 32 bits of `i`
//!   (`u32::reverse_bits`);
//! - **base 4** ([`van_der_corput_base4`]): reverse the order of the 16 base-4 digits
//!   (bit pairs) of `i` but keep the two bits *inside* each digit in place. That is the
//!   bit reversal followed by swapping the two bits of every pair.
//!
//! **Why the difference matters.** The Basu–Owen mapping reads a sample's bit pairs as
//! base-4 digits: 0 picks the central sub-triangle and 1, 2, 3 the corners at `A`, `B`,
//! `C`. Bit reversal swaps the two bits of every digit relative to the base-4 radical
//! inverse, exchanging digits 1 (`01`) and 2 (`10`), so it trades corners `A` and `B`
//! at every level. Both orders put `4^k` consecutive points one in each level-`k`
//! sub-triangle (the sets of leading digit strings are the same), so the quality is the
//! same, but the points differ. Written in base 4:
//!
//! | index | 0 | 1 | 2 | 3 | 4 | 5 | 6 | 7 |
//! |---|---|---|---|---|---|---|---|---|
//! | [`van_der_corput_base4`] | 0.0 | 0.1 | 0.2 | 0.3 | 0.01 | 0.11 | 0.21 | 0.31 |
//! | [`van_der_corput_base2`] | 0.0 | 0.2 | 0.1 | 0.3 | 0.02 | 0.22 | 0.12 | 0.32 |
//!
//! The seed document's list "0.0, 0.2, 0.1, 0.3, 0.02, …" is the second row: the bit
//! reversal. The tests of the crate's mapping use the first (the true radical inverse).
//!
//! Both maps are involutions on `u32` (reversing twice is the identity), so each is
//! its own inverse: `van_der_corput_base4(van_der_corput_base4(i)) == i`.
//!
//! # Example
//!
//! ```
//! use trisample::generators::Sequence;
//! use trisample::generators::radical_inverse::{VanDerCorput4, van_der_corput_base4};
//!
//! // The base-4 digits of the index, mirrored: 1 → 0.1₄ = 1/4, 4 = 10₄ → 0.01₄ = 1/16.
//! assert_eq!(van_der_corput_base4(1), 1 << 30);
//! assert_eq!(van_der_corput_base4(4), 1 << 28);
//! // Its own inverse: the index of the point 1/16 is 4.
//! assert_eq!(van_der_corput_base4(1 << 28), 4);
//! assert_eq!(VanDerCorput4::new().point(1), 1 << 30);
//! ```

use super::Sequence;
use super::scramble::Randomization;

/// Base-2 van der Corput: the 32 bits of `index` reversed (`index` read as a binary
/// integer, mirrored about the radix point). Defined for every `u32`, and its own
/// inverse: `van_der_corput_base2(sample)` is the index whose point is `sample`.
#[inline]
#[must_use]
pub const fn van_der_corput_base2(index: u32) -> u32 {
    index.reverse_bits()
}

/// Swaps the two bits of every base-4 digit (bit pair `2j + 1, 2j`).
///
/// Invariant: `0x5555_5555` selects the low bit of every pair; shifting it up by one
/// and the high bits down by one exchanges them, and the two halves do not overlap.
#[inline]
#[must_use]
const fn swap_bits_in_digits(x: u32) -> u32 {
    ((x >> 1) & 0x5555_5555) | ((x & 0x5555_5555) << 1)
}

/// Base-4 van der Corput (the radical inverse in base 4): the 16 base-4 digits of
/// `index` in reverse order, as the 0.32 sample `0.d0 d1 … d15` (base 4) where `d0` is
/// the least significant digit of `index`. Defined for every `u32`, and its own
/// inverse: `van_der_corput_base4(sample)` is the index whose point is `sample`.
///
/// Reversing all 32 bits reverses the digit order but also the two bits inside each
/// digit; swapping them back gives the digit reversal (no loop over digits).
#[inline]
#[must_use]
pub const fn van_der_corput_base4(index: u32) -> u32 {
    swap_bits_in_digits(index.reverse_bits())
}

/// A van der Corput sequence type: point `i` is `randomization.apply(radical(i))`.
macro_rules! van_der_corput_sequence {
    ($(#[$doc:meta])* $name:ident, $radical:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        #[cfg_attr(feature = "defmt", derive(defmt::Format))]
        pub struct $name {
            /// Applied to every point after the radical inverse.
            pub randomization: Randomization,
        }

        impl $name {
            /// The plain sequence.
            #[must_use]
            pub const fn new() -> Self {
                Self {
                    randomization: Randomization::None,
                }
            }

            /// The sequence with `randomization` applied to every point.
            #[must_use]
            pub const fn randomized(randomization: Randomization) -> Self {
                Self { randomization }
            }
        }

        impl Sequence for $name {
            type Sample = u32;

            #[inline]
            fn point(&self, index: u32) -> u32 {
                self.randomization.apply($radical(index))
            }
        }
    };
}

van_der_corput_sequence!(
    /// The base-2 van der Corput sequence with an optional randomization applied to every
    /// point (see [`Randomization`]).
    VanDerCorput2,
    van_der_corput_base2
);

van_der_corput_sequence!(
    /// The base-4 van der Corput sequence (the Basu–Owen mapping's input) with an optional
    /// randomization applied to every point (see [`Randomization`]).
    VanDerCorput4,
    van_der_corput_base4
);

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::vec::Vec;

    /// Plain radical inverse: peel base-`b` digits off `i` and push them after the
    /// radix point, in exact integer arithmetic (`b^k` divides `2^32` for b = 2, 4).
    fn radical_inverse_plain(mut i: u32, base: u32) -> u32 {
        let digits = 32 / base.trailing_zeros();
        let mut out = 0u64;
        let mut scale = 1u64 << 32;
        for _ in 0..digits {
            scale /= u64::from(base);
            out += u64::from(i % base) * scale;
            i /= base;
        }
        out as u32
    }

    fn inputs() -> impl Iterator<Item = u32> {
        (0..70_000u32)
            .chain((0..32).map(|b| 1 << b))
            .chain([u32::MAX])
            .chain(crate::generators::random::Pcg32::from_seed(0x2545_f491).take(100_000))
    }

    #[test]
    fn both_radical_inverses_match_the_digit_loop() {
        for i in inputs() {
            assert_eq!(van_der_corput_base2(i), radical_inverse_plain(i, 2), "{i}");
            assert_eq!(van_der_corput_base4(i), radical_inverse_plain(i, 4), "{i}");
        }
    }

    #[test]
    fn each_map_is_its_own_inverse() {
        for i in inputs() {
            assert_eq!(van_der_corput_base2(van_der_corput_base2(i)), i);
            assert_eq!(van_der_corput_base4(van_der_corput_base4(i)), i);
        }
    }

    #[test]
    fn seed_values_and_the_documented_difference() {
        // The base-4 radical inverse: 0.0, 0.1, 0.2, 0.3, 0.01, 0.11, 0.21, 0.31.
        let q = |digits: &[u32]| -> u32 {
            digits
                .iter()
                .enumerate()
                .map(|(k, d)| d << (30 - 2 * k))
                .sum()
        };
        let base4: Vec<u32> = (0..8).map(van_der_corput_base4).collect();
        assert_eq!(
            base4,
            [
                q(&[0]),
                q(&[1]),
                q(&[2]),
                q(&[3]),
                q(&[0, 1]),
                q(&[1, 1]),
                q(&[2, 1]),
                q(&[3, 1])
            ]
        );
        // Pharr's note's list, 0.0, 0.2, 0.1, 0.3, 0.02, ... (base 4), is the bit reversal.
        let base2: Vec<u32> = (0..8).map(van_der_corput_base2).collect();
        assert_eq!(
            base2,
            [
                q(&[0]),
                q(&[2]),
                q(&[1]),
                q(&[3]),
                q(&[0, 2]),
                q(&[2, 2]),
                q(&[1, 2]),
                q(&[3, 2])
            ]
        );
        // In general they differ exactly by swapping the bits inside every digit
        // (digits 1 and 2 trade places: corners A and B of the Basu-Owen map).
        for i in inputs() {
            let a = van_der_corput_base2(i);
            let b = van_der_corput_base4(i);
            for j in 0..16 {
                let (da, db) = ((a >> (2 * j)) & 3, (b >> (2 * j)) & 3);
                assert_eq!(da, [0, 2, 1, 3][db as usize]);
            }
        }
    }

    #[test]
    fn sequence_adapters_agree_with_the_point_function() {
        let s = VanDerCorput4::new();
        let mut out = [0u32; 100];
        s.points_from(u32::MAX - 99, &mut out).unwrap();
        assert!(
            out.iter()
                .zip(u32::MAX - 99..=u32::MAX)
                .all(|(&u, i)| u == van_der_corput_base4(i))
        );
        let mut one_more = [0u32; 101];
        assert_eq!(
            s.points_from(u32::MAX - 99, &mut one_more),
            Err(crate::generators::GeneratorError::IndexOverflow)
        );
        assert_eq!(s.iter_from(u32::MAX - 2).count(), 3);
        use crate::generators::{GeneratorError, IteratorExt};
        let v = s.iter_from(0).take(16).collect_heapless::<16>().unwrap();
        assert!(
            v.iter()
                .zip(0..)
                .all(|(&u, i)| u == van_der_corput_base4(i))
        );
        assert_eq!(
            s.iter_from(0).take(17).collect_heapless::<16>(),
            Err(GeneratorError::Length(crate::LengthError {
                needed: 17,
                given: 16
            }))
        );
        let idx = [5u32, 9, 1 << 31];
        let mut pts = [0u32; 3];
        VanDerCorput2::new().points_at(&idx, &mut pts).unwrap();
        assert_eq!(pts, idx.map(van_der_corput_base2));
        assert!(VanDerCorput2::new().points_at(&idx, &mut [0; 2]).is_err());
    }
}
