//! Randomizations of 0.32 samples: Cranley–Patterson rotation, random digit scrambling,
//! and Owen (nested uniform) scrambling in base 2 and base 4.
//!
//! | function | what it does | keeps |
//! |---|---|---|
//! | [`cranley_patterson`] | `u + offset` modulo 1 | distances modulo 1 (a rotation of the circle) |
//! | [`digit_xor`] | `u ^ mask`: the same flip of every digit | every base-2 and base-4 elementary interval |
//! | [`owen_base2`] | each bit flipped by a hash of the seed and the higher bits | every base-2 (and so base-4) elementary interval; `(0, m, 2)`-nets |
//! | [`owen_base4`] | each base-4 digit permuted by one of all 24 permutations, chosen by a hash of the seed and the higher digits | every base-4 elementary interval (so the Basu–Owen sub-triangle counts); **not** base-2 intervals of odd level |
//!
//! The two Owen scrambles are *nested*: output digit `k` depends only on the seed and
//! input digits `0..=k`, and for fixed higher digits it is a bijection of digit `k`. So
//! the first `k` digits of the output are a bijection of the first `k` digits of the
//! input, which is why `4^k` scrambled base-4 van der Corput points still put one point
//! in each level-`k` sub-triangle. A true base-4 scramble draws from all 24
//! permutations of a digit; a base-2 scramble, read in base 4, reaches only the 8
//! permutations that act bit by bit.
//!
//! [`Randomization`] bundles one of these with its parameter, so a generator can carry
//! "how its points are randomized" as a value.
//!
//! # Example
//!
//! ```
//! use trisample::generators::radical_inverse::van_der_corput_base4;
//! use trisample::generators::scramble::{Randomization, cranley_patterson, owen_base4};
//!
//! // A Cranley–Patterson rotation adds an offset modulo one: 3/4 + 1/2 = 1/4.
//! assert_eq!(cranley_patterson(3 << 30, 1 << 31), 1 << 30);
//! // An Owen scramble permutes the cells of every level: 16 base-4 van der Corput points
//! // keep one point in each sixteenth.
//! let mut seen = [false; 16];
//! for i in 0..16 {
//!     seen[(owen_base4(van_der_corput_base4(i), 9) >> 28) as usize] = true;
//! }
//! assert!(seen.iter().all(|&s| s));
//! assert_eq!(Randomization::Xor(0b11 << 30).apply(0), 0b11 << 30);
//! ```

use super::random::{hash32, hash32_pair};

/// Cranley–Patterson rotation: `u + offset` modulo 1, i.e. a wrapping add in 0.32
/// fixed point.
#[inline]
#[must_use]
pub const fn cranley_patterson(u: u32, offset: u32) -> u32 {
    u.wrapping_add(offset)
}

/// Random digit scrambling: every bit of `u` flipped where `mask` has a one (the same
/// flip for every point, in every base-2 or base-4 digit position).
#[inline]
#[must_use]
pub const fn digit_xor(u: u32, mask: u32) -> u32 {
    u ^ mask
}

/// Owen scrambling in base 2 (Laine–Karras / Burley hash-based form with Vegdahl's
/// improved hash, as in sobol_burley and pbrt-v4's `FastOwenScrambler`).
///
/// After reversing the bits, a sample's most significant bit is bit 0. Each step of
/// the hash (`x ^= x · even`, `x += s`, `x *= odd`) changes bit `k` only by a function
/// of bits `< k` (products and carries only move information upwards), so in the
/// original order each bit is flipped by a function of the seed and the bits above it:
/// a nested scramble. The seed is hashed first (the hash wants random seeds). Cost:
/// two bit reversals and about ten integer operations.
#[inline]
#[must_use]
pub const fn owen_base2(u: u32, seed: u32) -> u32 {
    let s = hash32(seed);
    let mut x = u.reverse_bits();
    x ^= x.wrapping_mul(0x3d20_adea);
    x = x.wrapping_add(s);
    x = x.wrapping_mul((s >> 16) | 1);
    x ^= x.wrapping_mul(0x0552_6c56);
    x ^= x.wrapping_mul(0x53a2_2864);
    x.reverse_bits()
}

/// Swaps the base-4 digits at positions `i` and `j` of a packed list (digit `k` in
/// bits `2k, 2k + 1`); a no-op when `i == j`. Branch-free delta swap.
#[inline]
const fn swap_packed(list: u32, i: u32, j: u32) -> u32 {
    let t = ((list >> (2 * i)) ^ (list >> (2 * j))) & 3;
    list ^ (t << (2 * i)) ^ (t << (2 * j))
}

/// The permutation of `{0, 1, 2, 3}` number `index` (`0..24`), packed so that the
/// image of `d` is bits `2d, 2d + 1`.
///
/// `index` is read in the factorial number system (`r3 = index mod 4`,
/// `r2 = index / 4 mod 3`, `r1 = index / 12`) and drives a Fisher–Yates shuffle of the
/// identity `[0, 1, 2, 3]`: the three digits range over `4 · 3 · 2 = 24` values and
/// Fisher–Yates maps them one to one onto the 24 permutations.
#[inline]
const fn permutation4(index: u32) -> u32 {
    let identity = 0b11_10_01_00;
    let list = swap_packed(identity, 3, index % 4);
    let list = swap_packed(list, 2, (index / 4) % 3);
    swap_packed(list, 1, index / 12)
}

/// True base-4 nested uniform (Owen) scrambling: each of the 16 base-4 digits of `u`
/// is permuted by one of the 24 permutations of `{0, 1, 2, 3}`, chosen by a hash of
/// `seed`, the digit's position and the digits above it.
///
/// The key hashed for digit `k` is the `k` higher digits with a leading marker one,
/// which is distinct for every (position, prefix) pair. The hash picks the
/// permutation by multiply-shift (`⌊h · 24 / 2^32⌋`; its bias, below `2^-27`, is
/// negligible). Cost: a fixed loop of 16 steps, each one 32-bit hash (the seed's own
/// hash is loop-invariant) plus about twenty shifts, masks and small multiplies, with
/// no branch and no table, against a single hash for [`owen_base2`].
#[inline]
#[must_use]
pub const fn owen_base4(u: u32, seed: u32) -> u32 {
    let mut out = 0;
    let mut k = 0;
    while k < 16 {
        let shift = 30 - 2 * k;
        let digit = (u >> shift) & 3;
        // The k digits above this one, under a marker bit at position 2k.
        let key = ((u as u64 | 1 << 32) >> (shift + 2)) as u32;
        let h = hash32_pair(key, seed);
        let index = ((h as u64 * 24) >> 32) as u32;
        out |= ((permutation4(index) >> (2 * digit)) & 3) << shift;
        k += 1;
    }
    out
}

/// A randomization of 0.32 samples together with its parameter.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Randomization {
    /// The samples as they are.
    #[default]
    None,
    /// [`cranley_patterson`] with this offset.
    CranleyPatterson(u32),
    /// [`digit_xor`] with this mask.
    Xor(u32),
    /// [`owen_base2`] with this seed.
    Owen2(u32),
    /// [`owen_base4`] with this seed.
    Owen4(u32),
}

impl Randomization {
    /// The randomized sample.
    #[inline]
    #[must_use]
    pub const fn apply(self, u: u32) -> u32 {
        match self {
            Self::None => u,
            Self::CranleyPatterson(offset) => cranley_patterson(u, offset),
            Self::Xor(mask) => digit_xor(u, mask),
            Self::Owen2(seed) => owen_base2(u, seed),
            Self::Owen4(seed) => owen_base4(u, seed),
        }
    }

    /// The same kind of randomization with a parameter derived for dimension `dim`
    /// (`hash32_pair(parameter, dim)`), so that the dimensions of a multi-dimensional
    /// point are randomized independently.
    #[must_use]
    pub const fn for_dimension(self, dim: u32) -> Self {
        match self {
            Self::None => Self::None,
            Self::CranleyPatterson(p) => Self::CranleyPatterson(hash32_pair(p, dim)),
            Self::Xor(p) => Self::Xor(hash32_pair(p, dim)),
            Self::Owen2(p) => Self::Owen2(hash32_pair(p, dim)),
            Self::Owen4(p) => Self::Owen4(hash32_pair(p, dim)),
        }
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::vec::Vec;

    /// A seeded stream of test inputs.
    fn random_inputs(seed: u32) -> impl Iterator<Item = u32> {
        crate::generators::random::Pcg32::from_seed(seed)
    }

    /// All bits at and above `2^(32 - bits)`: the first `bits` binary digits.
    fn top(x: u32, bits: u32) -> u32 {
        if bits == 0 { 0 } else { x >> (32 - bits) }
    }

    #[test]
    fn permutation4_enumerates_all_24_permutations() {
        let mut seen = std::collections::HashSet::new();
        for i in 0..24 {
            let p = permutation4(i);
            let images: Vec<u32> = (0..4).map(|d| (p >> (2 * d)) & 3).collect();
            let mut sorted = images.clone();
            sorted.sort();
            assert_eq!(sorted, [0, 1, 2, 3], "index {i} is not a permutation");
            seen.insert(images);
        }
        assert_eq!(seen.len(), 24);
    }

    /// Output prefixes depend only on input prefixes, and each digit is a bijection
    /// given the higher digits: the definition of a nested scramble, for `digit_bits`
    /// = 1 (base 2) or 2 (base 4).
    fn check_nested(f: impl Fn(u32) -> u32, digit_bits: u32) {
        let mut rng = random_inputs(7);
        for _ in 0..20_000 {
            let u = rng.next().unwrap();
            let v = rng.next().unwrap();
            let digits = rng.next().unwrap() % (32 / digit_bits);
            let bits = digits * digit_bits;
            // v shares the first `bits` bits of u, then is arbitrary.
            let keep = if bits == 0 {
                0
            } else {
                u32::MAX << (32 - bits)
            };
            let w = (u & keep) | (v & !keep);
            assert_eq!(top(f(u), bits), top(f(w), bits));
            // Changing the next digit changes the next output digit.
            let next = bits + digit_bits;
            if top(u, next) != top(w, next) {
                assert_ne!(top(f(u), next), top(f(w), next));
            }
        }
    }

    #[test]
    fn owen_base2_is_a_nested_scramble() {
        for seed in [0, 1, 0xdead_beef] {
            check_nested(|u| owen_base2(u, seed), 1);
        }
    }

    #[test]
    fn owen_base4_is_a_nested_scramble() {
        for seed in [0, 1, 0xdead_beef] {
            check_nested(|u| owen_base4(u, seed), 2);
        }
    }

    #[test]
    fn owen_base2_flips_each_bit_with_probability_one_half() {
        // For random prefixes and seeds, bit k of the output differs from bit k of the
        // input about half the time, at every position k.
        let mut rng = random_inputs(11);
        let trials = 20_000;
        let mut flips = [0u32; 32];
        for _ in 0..trials {
            let (u, seed) = (rng.next().unwrap(), rng.next().unwrap());
            let d = owen_base2(u, seed) ^ u;
            for (k, f) in flips.iter_mut().enumerate() {
                *f += (d >> k) & 1;
            }
        }
        for (k, &f) in flips.iter().enumerate() {
            let p = f64::from(f) / f64::from(trials);
            // 5 standard deviations of a fair coin over 20,000 trials is 0.018.
            assert!((p - 0.5).abs() < 0.018, "bit {k}: flip rate {p}");
        }
    }

    #[test]
    fn owen_base4_draws_all_24_permutations_uniformly() {
        // The permutation of the first digit, read off the images of 0.0, 0.1, 0.2, 0.3.
        let seeds = 24_000u32;
        let mut counts = std::collections::HashMap::new();
        for seed in 0..seeds {
            let perm: Vec<u32> = (0..4).map(|d| owen_base4(d << 30, seed) >> 30).collect();
            *counts.entry(perm).or_insert(0u32) += 1;
        }
        assert_eq!(counts.len(), 24);
        // Expected 1000 each, standard deviation about 31.
        for (perm, &c) in &counts {
            assert!((840..1160).contains(&c), "{perm:?}: {c}");
        }
        // Deeper digits too: the permutation of digit 5 under a fixed prefix.
        let mut deep = std::collections::HashSet::new();
        for seed in 0..2000 {
            let perm: Vec<u32> = (0..4)
                .map(|d| (owen_base4(0x1280_0000 | d << 20, seed) >> 20) & 3)
                .collect();
            deep.insert(perm);
        }
        assert_eq!(deep.len(), 24);
    }

    #[test]
    fn owen_base4_is_not_a_base2_scramble() {
        // The points 0.0 and 0.1 (base 4) share their first bit. A base-2 scramble
        // keeps them in one half, always; a uniform base-4 permutation sends digits 0
        // and 1 to the same half with probability 1/3 (2·2·1 of the 4·3 ordered image
        // pairs), so it breaks the base-2 interval [0, 1/2) two times in three.
        let seeds = 30_000u32;
        let same_half = (0..seeds)
            .filter(|&s| owen_base4(0, s) >> 31 == owen_base4(1 << 30, s) >> 31)
            .count();
        let p = same_half as f64 / f64::from(seeds);
        assert!((p - 1.0 / 3.0).abs() < 0.015, "{p}");
        assert!((0..seeds).all(|s| owen_base2(0, s) >> 31 == owen_base2(1 << 30, s) >> 31));
    }

    #[test]
    fn cranley_patterson_is_a_rotation_of_the_circle() {
        // Differences modulo 1 are unchanged, and it wraps instead of overflowing.
        let mut rng = random_inputs(3);
        for _ in 0..10_000 {
            let (u, v, d) = (
                rng.next().unwrap(),
                rng.next().unwrap(),
                rng.next().unwrap(),
            );
            assert_eq!(
                cranley_patterson(u, d).wrapping_sub(cranley_patterson(v, d)),
                u.wrapping_sub(v)
            );
        }
        assert_eq!(cranley_patterson(u32::MAX, 1), 0);
        assert_eq!(cranley_patterson(3 << 30, 1 << 31), 1 << 30);
        // So a rotated set of 4^k van der Corput points is still equally spaced on the
        // circle: every gap between sorted neighbours is 2^32 / 4^k.
        let k = 5;
        let mut pts: Vec<u32> = (0..1u32 << (2 * k))
            .map(|i| {
                cranley_patterson(
                    crate::generators::radical_inverse::van_der_corput_base4(i),
                    0x9e37_79b9,
                )
            })
            .collect();
        pts.sort();
        for w in pts.windows(2) {
            assert_eq!(w[1] - w[0], 1 << (32 - 2 * k));
        }
        assert_eq!(pts[0].wrapping_sub(*pts.last().unwrap()), 1 << (32 - 2 * k));
    }

    #[test]
    fn digit_xor_flips_exactly_the_mask() {
        let mut rng = random_inputs(5);
        for _ in 0..1000 {
            let (u, m) = (rng.next().unwrap(), rng.next().unwrap());
            assert_eq!(digit_xor(u, m) ^ u, m);
            assert_eq!(digit_xor(digit_xor(u, m), m), u);
        }
    }

    /// Independent randomizations: for a fixed input, the outputs under seeds
    /// 0, 1, 2, ... (consecutive, the hardest case for a hash) are uniform, pairwise
    /// uncorrelated between neighbouring seeds and almost never equal; and the
    /// estimates of an integral from two seeds' point sets are uncorrelated.
    fn check_decorrelated(name: &str, randomization: impl Fn(u32) -> Randomization) {
        let seeds = 4096u32;
        for input in [0u32, 1 << 30, 0x8765_4321] {
            let out: Vec<f64> = (0..seeds)
                .map(|s| f64::from(randomization(s).apply(input)) / 4_294_967_296.0)
                .collect();
            let mut bins = [0u32; 16];
            for &x in &out {
                bins[(x * 16.0) as usize] += 1;
            }
            // Expected 256 per bin, standard deviation about 15.5.
            assert!(
                bins.iter().all(|&b| (180..332).contains(&b)),
                "{name}: {bins:?}"
            );
            let r = correlation(&out[..out.len() - 1], &out[1..]);
            // 5 / sqrt(4096) = 0.078.
            assert!(
                r.abs() < 0.078,
                "{name}: neighbouring seeds correlate, r = {r}"
            );
            let equal = out.windows(2).filter(|w| w[0] == w[1]).count();
            assert!(equal <= 2, "{name}: {equal} equal neighbours");
        }
        // Estimates of the integral of u^2 from 64 van der Corput points, per seed.
        let estimates: Vec<f64> = (0..seeds)
            .map(|s| {
                let r = randomization(s);
                (0..64)
                    .map(|i| {
                        let u = f64::from(
                            r.apply(crate::generators::radical_inverse::van_der_corput_base4(i)),
                        ) / 4_294_967_296.0;
                        u * u
                    })
                    .sum::<f64>()
                    / 64.0
            })
            .collect();
        let r = correlation(&estimates[..estimates.len() - 1], &estimates[1..]);
        assert!(r.abs() < 0.078, "{name}: estimates correlate, r = {r}");
    }

    fn correlation(a: &[f64], b: &[f64]) -> f64 {
        let n = a.len() as f64;
        let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
        let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
        let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
        let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
        cov / (va * vb).sqrt()
    }

    #[test]
    fn distinct_seeds_give_decorrelated_randomizations() {
        // Parameters derived from the seed as the sample tool does: hash32_pair.
        check_decorrelated("cranley-patterson", |s| {
            Randomization::CranleyPatterson(hash32_pair(s, 0))
        });
        check_decorrelated("xor", |s| Randomization::Xor(hash32_pair(s, 0)));
        // The Owen scrambles hash their seed themselves: raw consecutive seeds.
        check_decorrelated("owen2", Randomization::Owen2);
        check_decorrelated("owen4", Randomization::Owen4);
    }

    #[test]
    fn randomization_dispatches_and_derives_per_dimension_parameters() {
        let u = 0x1234_5678;
        assert_eq!(Randomization::None.apply(u), u);
        assert_eq!(Randomization::CranleyPatterson(7).apply(u), u + 7);
        assert_eq!(Randomization::Xor(7).apply(u), u ^ 7);
        assert_eq!(Randomization::Owen2(7).apply(u), owen_base2(u, 7));
        assert_eq!(Randomization::Owen4(7).apply(u), owen_base4(u, 7));
        let r = Randomization::Owen2(7);
        assert_ne!(r.for_dimension(0), r.for_dimension(1));
        assert_eq!(r.for_dimension(1), Randomization::Owen2(hash32_pair(7, 1)));
        assert_eq!(Randomization::None.for_dimension(3), Randomization::None);
    }
}
