//! Branch-free bit permutations shared by the mappings and the generators.
//!
//! A 32-bit sample is read as 16 base-4 digits; each digit is a pair of adjacent bits.
//! The closed forms in [`crate::triangle::basu_owen`] need the two bits of every digit
//! gathered into separate halves of a word ([`unzip_u32`]) and put back ([`zip_u32`]),
//! and the parity of a run of digits ([`xor_scan_down_u32`]). Each function is a fixed
//! sequence of shifts, masks and XORs (no loop, no branch, no table), and each is tested
//! against a plain bit-by-bit version.
//!
//! # Example
//!
//! ```
//! use trisample::bits::{nonzero_u32, unzip_u32, zip_u32};
//!
//! // unzip: even bits to the low half, odd bits to the high half; zip undoes it.
//! assert_eq!(unzip_u32(0b01), 1);
//! assert_eq!(unzip_u32(0b10), 1 << 16);
//! assert_eq!(zip_u32(unzip_u32(0xdead_beef)), 0xdead_beef);
//! // [x != 0] without a branch.
//! assert_eq!((nonzero_u32(0), nonzero_u32(7)), (0, 1));
//! ```

macro_rules! bit_permutations {
    (@reverse $x:ident, [], [$(($shift:expr, $mask:expr)),*]) => {{
        let mut x = $x;
        $(
            let t = (x ^ (x >> $shift)) & $mask;
            x ^= t ^ (t << $shift);
        )*
        x
    }};
    (@reverse $x:ident, [($s0:expr, $m0:expr) $(, ($shift:expr, $mask:expr))*], [$(($done_s:expr, $done_m:expr)),*]) => {
        bit_permutations!(@reverse $x, [$(($shift, $mask)),*], [($s0, $m0) $(, ($done_s, $done_m))*])
    };
    ($word:ty, $unzip:ident, $zip:ident, $scan:ident, $nonzero:ident, [$(($shift:expr, $mask:expr)),+ $(,)?]) => {
        /// Gathers the even bits of `x` into the low half and the odd bits into the high
        /// half, keeping their order: bit `2j` goes to bit `j`, bit `2j + 1` to bit
        /// `HALF + j` (the inverse perfect shuffle).
        ///
        /// Invariant: each step `t = (x ^ (x >> s)) & m; x ^= t ^ (t << s)` swaps the bit
        /// groups selected by `m` with those `s` places above them (a "delta swap"); the
        /// steps with `s = 1, 2, 4, ...` move every bit to its place in `log2(bits)` rounds
        /// (Hacker's Delight, section 7-2).
        #[inline]
        #[must_use]
        pub const fn $unzip(mut x: $word) -> $word {
            $(
                let t = (x ^ (x >> $shift)) & $mask;
                x ^= t ^ (t << $shift);
            )+
            x
        }

        /// The inverse of the unzip: bit `j` of the low half goes to bit `2j`, bit
        /// `HALF + j` to bit `2j + 1` (the perfect shuffle, i.e. Morton interleaving with
        /// the high half on the odd bits).
        ///
        /// Invariant: a delta swap is its own inverse, so applying the unzip's swaps in
        /// reverse order undoes it.
        #[inline]
        #[must_use]
        pub const fn $zip(x: $word) -> $word {
            bit_permutations!(@reverse x, [$(($shift, $mask)),+], [])
        }

        /// Bit `j` of the result is the XOR of the bits of `x` at positions `>= j`
        /// (a suffix parity, scanned from the most significant bit down).
        ///
        /// Invariant: after the steps with shifts `1, 2, ..., 2^(r-1)`, bit `j` holds the
        /// parity of bits `j .. j + 2^r`; doubling the window each step covers the whole
        /// word after `log2(bits)` steps. The steps are written out (the same shifts as
        /// the unzip's) so that no optimisation level turns them into a loop.
        #[inline]
        #[must_use]
        pub const fn $scan(mut x: $word) -> $word {
            $(
                x ^= x >> $shift;
            )+
            x ^= x >> (<$word>::BITS / 2);
            x
        }

        /// `1` if `x != 0`, else `0`, without a comparison the compiler could turn into a
        /// branch (Thumb-1 has no conditional select).
        ///
        /// Invariant: for `x != 0` one of `x` and `-x` (mod 2^BITS) has its top bit set
        /// (both do unless `x = 2^(BITS-1)`, which is its own negation), and for `x = 0`
        /// neither does; so the top bit of `x | -x` is `[x != 0]`.
        #[inline]
        #[must_use]
        pub const fn $nonzero(x: $word) -> $word {
            (x | x.wrapping_neg()) >> (<$word>::BITS - 1)
        }
    };
}

bit_permutations!(
    u32,
    unzip_u32,
    zip_u32,
    xor_scan_down_u32,
    nonzero_u32,
    [
        (1, 0x2222_2222),
        (2, 0x0C0C_0C0C),
        (4, 0x00F0_00F0),
        (8, 0x0000_FF00)
    ]
);

bit_permutations!(
    u64,
    unzip_u64,
    zip_u64,
    xor_scan_down_u64,
    nonzero_u64,
    [
        (1, 0x2222_2222_2222_2222),
        (2, 0x0C0C_0C0C_0C0C_0C0C),
        (4, 0x00F0_00F0_00F0_00F0),
        (8, 0x0000_FF00_0000_FF00),
        (16, 0x0000_0000_FFFF_0000)
    ]
);

#[cfg(test)]
mod tests {
    use super::*;

    /// Plain versions, one bit at a time.
    fn unzip_plain(x: u64, bits: u32) -> u64 {
        let half = bits / 2;
        (0..half).fold(0, |acc, j| {
            acc | ((x >> (2 * j)) & 1) << j | ((x >> (2 * j + 1)) & 1) << (half + j)
        })
    }

    fn scan_plain(x: u64, bits: u32) -> u64 {
        (0..bits).fold(0, |acc, j| {
            let parity = (j..bits).fold(0, |p, i| p ^ ((x >> i) & 1));
            acc | parity << j
        })
    }

    fn inputs() -> impl Iterator<Item = u64> {
        // Single bits, all-ones and alternating patterns, and a PCG32 stream.
        let mut rng = crate::generators::random::Pcg32::from_seed(0x1234_5678);
        let random = core::iter::repeat_with(move || {
            u64::from(rng.next_u32()) << 32 | u64::from(rng.next_u32())
        });
        (0..64)
            .map(|i| 1u64 << i)
            .chain([0, u64::MAX, 0x5555_5555_5555_5555, 0xAAAA_AAAA_AAAA_AAAA])
            .chain(random.take(20_000))
    }

    #[test]
    fn unzip_and_zip_match_the_plain_permutation() {
        for x in inputs() {
            let x32 = x as u32;
            assert_eq!(u64::from(unzip_u32(x32)), unzip_plain(x32.into(), 32));
            assert_eq!(zip_u32(unzip_u32(x32)), x32);
            assert_eq!(unzip_u64(x), unzip_plain(x, 64));
            assert_eq!(zip_u64(unzip_u64(x)), x);
        }
    }

    #[test]
    fn nonzero_matches_the_comparison() {
        for x in inputs().chain([1 << 63, (1 << 63) + 1, 1 << 31, u64::from(u32::MAX)]) {
            let x32 = x as u32;
            assert_eq!(nonzero_u32(x32), u32::from(x32 != 0), "{x32:#x}");
            assert_eq!(nonzero_u64(x), u64::from(x != 0), "{x:#x}");
        }
    }

    #[test]
    fn xor_scan_matches_the_plain_suffix_parity() {
        for x in inputs() {
            let x32 = x as u32;
            assert_eq!(
                u64::from(xor_scan_down_u32(x32)),
                scan_plain(x32.into(), 32)
            );
            assert_eq!(xor_scan_down_u64(x), scan_plain(x, 64));
        }
    }
}
