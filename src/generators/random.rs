//! Baseline randomness: the PCG32 generator and a 32-bit mixing hash.
//!
//! These are for baselines (independent random samples), for seeding the scrambles and
//! for randomized constructions; they are not cryptographic.
//!
//! # Example
//!
//! ```
//! use trisample::generators::random::{Pcg32, hash32};
//!
//! // The same seed gives the same stream on every target.
//! let (mut a, mut b) = (Pcg32::from_seed(42), Pcg32::from_seed(42));
//! assert_eq!(a.next_u32(), b.next_u32());
//! assert!(a.next_below(10) < 10);
//! assert_ne!(hash32(1), hash32(2));
//! ```

/// O'Neill's PCG32 (`pcg32`, XSH-RR output on a 64-bit LCG): small, fast, statistically
/// sound and identical on every target.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Pcg32 {
    state: u64,
    increment: u64,
}

impl Pcg32 {
    const MULTIPLIER: u64 = 6_364_136_223_846_793_005;

    /// A generator on stream `stream` started from `seed`, as `pcg32_srandom_r(seed,
    /// stream)` in the reference implementation (so its outputs match that C code).
    #[must_use]
    pub const fn new(seed: u64, stream: u64) -> Self {
        let mut rng = Self {
            state: 0,
            increment: (stream << 1) | 1,
        };
        rng.step();
        rng.state = rng.state.wrapping_add(seed);
        rng.step();
        rng
    }

    /// A generator from a `u32` seed, the crate's one seed type (stream
    /// 0xda3e39cb94b95bdb, the reference default); [`new`](Self::new) takes the
    /// reference's full 64-bit state and stream.
    #[must_use]
    pub const fn from_seed(seed: u32) -> Self {
        Self::new(seed as u64, 0xda3e_39cb_94b9_5bdb)
    }

    const fn step(&mut self) {
        self.state = self
            .state
            .wrapping_mul(Self::MULTIPLIER)
            .wrapping_add(self.increment);
    }

    /// The next 32 random bits.
    #[inline]
    pub const fn next_u32(&mut self) -> u32 {
        let old = self.state;
        self.step();
        // XSH-RR: xorshift the high bits down, then rotate by the top 5 bits.
        let xorshifted = (((old >> 18) ^ old) >> 27) as u32;
        let rotation = (old >> 59) as u32;
        xorshifted.rotate_right(rotation)
    }

    /// A uniform integer in `0..bound` without modulo bias (Lemire's multiply-and-reject);
    /// `bound == 0` gives 0.
    #[inline]
    pub fn next_below(&mut self, bound: u32) -> u32 {
        if bound == 0 {
            return 0;
        }
        let threshold = bound.wrapping_neg() % bound;
        loop {
            let m = u64::from(self.next_u32()) * u64::from(bound);
            if (m as u32) >= threshold {
                return (m >> 32) as u32;
            }
        }
    }
}

impl Iterator for Pcg32 {
    type Item = u32;

    fn next(&mut self) -> Option<u32> {
        Some(self.next_u32())
    }
}

/// A 32-bit integer hash with good avalanche ("lowbias32", Wellons' hash-prospector:
/// bias about 0.17, near the best known for this shape).
#[inline]
#[must_use]
pub const fn hash32(mut x: u32) -> u32 {
    x ^= x >> 16;
    x = x.wrapping_mul(0x21f0_aaad);
    x ^= x >> 15;
    x = x.wrapping_mul(0x735a_2d97);
    x ^= x >> 15;
    x
}

/// Hash of two words, for deriving per-set or per-dimension seeds.
#[inline]
#[must_use]
pub const fn hash32_pair(a: u32, b: u32) -> u32 {
    hash32(a ^ hash32(b.wrapping_add(0x9e37_79b9)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pcg32_matches_the_reference_implementation() {
        // pcg32-demo from the PCG C library: pcg32_srandom_r(&rng, 42u, 54u) prints
        // 0xa15c02b7 0x7b47f409 0xba1d3330 0x83d2f293 0xbfa4784b 0xcbed606e.
        let mut rng = Pcg32::new(42, 54);
        let got: [u32; 6] = core::array::from_fn(|_| rng.next_u32());
        assert_eq!(
            got,
            [
                0xa15c02b7, 0x7b47f409, 0xba1d3330, 0x83d2f293, 0xbfa4784b, 0xcbed606e
            ]
        );
    }

    #[test]
    fn next_below_stays_below_and_covers_the_range() {
        let mut rng = Pcg32::from_seed(1);
        let mut seen = [0u32; 7];
        for _ in 0..7000 {
            let v = rng.next_below(7);
            seen[v as usize] += 1;
        }
        assert!(seen.iter().all(|&c| (800..1200).contains(&c)), "{seen:?}");
        assert_eq!(rng.next_below(0), 0);
        assert_eq!(rng.next_below(1), 0);
    }

    #[test]
    fn hash32_avalanches() {
        // Flipping one input bit flips about half the output bits on average.
        let mut total = 0u32;
        let mut count = 0u32;
        for x in (0..u32::MAX).step_by(9_999_991) {
            for bit in 0..32 {
                total += (hash32(x) ^ hash32(x ^ (1 << bit))).count_ones();
                count += 1;
            }
        }
        let mean = f64::from(total) / f64::from(count);
        assert!((15.5..16.5).contains(&mean), "mean flipped bits {mean}");
    }
}
