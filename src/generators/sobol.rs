//! The first two dimensions of Sobol' (a `(0, 2)`-sequence in base 2), with optional
//! randomization.
//!
//! Dimension 0 is the bit reversal of the index (base-2 van der Corput). Dimension 1
//! uses the direction numbers of the primitive polynomial `x + 1` with `m_1 = 1`
//! (`m_k = 2 m_{k-1} XOR m_{k-1}`: `v = 1/2, 3/4, 5/8, 15/16, …`). Its generator
//! matrix is Pascal's triangle modulo 2: output bit `j` (weight `2^-(j+1)`) is the XOR
//! of the index bits `k` with `C(k, j)` odd, i.e. (Lucas' theorem) with the binary
//! digits of `j` a subset of those of `k`. [`sobol_dimension1`] computes that
//! superset-parity transform in five shift-mask-XOR steps instead of a loop over the
//! 32 direction numbers.
//!
//! **Property:** for every `m ≤ 32` and every block of indices `[q·2^m, (q+1)·2^m)`,
//! the `2^m` points put exactly one point in each elementary interval
//! `[a/2^i, (a+1)/2^i) × [b/2^j, (b+1)/2^j)` with `i + j = m` (a `(0, m, 2)`-net).
//! Base-2 digit scrambles ([`Randomization::Xor`], [`Randomization::Owen2`]) keep that
//! property; a Cranley–Patterson rotation and the base-4 scramble do not in general.
//!
//! # Example
//!
//! ```
//! use trisample::generators::sobol::sobol02;
//!
//! // The first 4 points of the (0, 2)-sequence: one in each quadrant.
//! let mut quadrants = [false; 4];
//! for i in 0..4 {
//!     let [x, y] = sobol02(i);
//!     quadrants[((x >> 31) * 2 + (y >> 31)) as usize] = true;
//! }
//! assert!(quadrants.iter().all(|&q| q));
//! ```

use super::Sequence;
use super::radical_inverse::van_der_corput_base2;
use super::scramble::Randomization;

/// The second Sobol' dimension of `index` (see the module docs).
///
/// Invariant: with index bit `k` stored at bit position `k`, the step for bit `b` of
/// the positions (`x ^= (x >> 2^b) & M_b`, `M_b` = positions whose bit `b` is clear)
/// XORs into every position `j` the value at `j + 2^b`, its superset in bit `b`. After
/// the five steps `b = 0..5`, position `j` holds the XOR over all supersets `k ⊇ j`
/// (the subset-sum transform over GF(2), one bit dimension at a time); the final bit
/// reversal puts bit `j` at weight `2^-(j+1)`.
#[inline]
#[must_use]
pub const fn sobol_dimension1(index: u32) -> u32 {
    let mut x = index;
    x ^= (x >> 1) & 0x5555_5555;
    x ^= (x >> 2) & 0x3333_3333;
    x ^= (x >> 4) & 0x0f0f_0f0f;
    x ^= (x >> 8) & 0x00ff_00ff;
    x ^= (x >> 16) & 0x0000_ffff;
    x.reverse_bits()
}

/// The first two Sobol' dimensions of `index`, unrandomized.
#[inline]
#[must_use]
pub const fn sobol02(index: u32) -> [u32; 2] {
    [van_der_corput_base2(index), sobol_dimension1(index)]
}

/// The 2-D Sobol' `(0, 2)`-sequence with a randomization per dimension.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Sobol02 {
    /// Applied to dimension 0 and dimension 1 respectively.
    pub randomizations: [Randomization; 2],
}

impl Sobol02 {
    /// The plain sequence.
    #[must_use]
    pub const fn new() -> Self {
        Self {
            randomizations: [Randomization::None; 2],
        }
    }

    /// Owen-scrambled (base 2) with independent per-dimension seeds derived from `seed`
    /// (`hash32_pair(seed, dim)`, see [`Randomization::for_dimension`]).
    #[must_use]
    pub const fn owen(seed: u32) -> Self {
        Self::randomized(Randomization::Owen2(seed))
    }

    /// `randomization`'s kind in both dimensions, with per-dimension parameters derived
    /// from its parameter by [`Randomization::for_dimension`].
    #[must_use]
    pub const fn randomized(randomization: Randomization) -> Self {
        Self {
            randomizations: [
                randomization.for_dimension(0),
                randomization.for_dimension(1),
            ],
        }
    }
}

impl Sequence for Sobol02 {
    type Sample = [u32; 2];

    #[inline]
    fn point(&self, index: u32) -> [u32; 2] {
        let [x, y] = sobol02(index);
        let [r0, r1] = self.randomizations;
        [r0.apply(x), r1.apply(y)]
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::vec::Vec;

    /// The textbook construction: direction numbers from the recurrence of the
    /// primitive polynomial x + 1 (degree 1, m_1 = 1: m_k = 2 m_{k-1} ^ m_{k-1}), and
    /// the point as the XOR of v_k = m_k / 2^k over the set bits of the index.
    fn sobol_dimension1_plain(index: u32) -> u32 {
        let mut m = 1u64;
        let mut out = 0u64;
        for k in 1..=32u32 {
            if k > 1 {
                m = (m << 1) ^ m;
            }
            if (index >> (k - 1)) & 1 == 1 {
                // v_k as a 0.32 fraction: m_k · 2^(32 - k) (m_k < 2^k).
                out ^= m << (32 - k);
            }
        }
        out as u32
    }

    /// The same matrix from Lucas' theorem: bit j (weight 2^-(j+1)) is the XOR of the
    /// index bits k with C(k, j) odd, computed by Pascal's rule.
    fn sobol_dimension1_pascal(index: u32) -> u32 {
        let mut row = [0u8; 33]; // row[j] = C(k, j) mod 2
        let mut out = 0u32;
        row[0] = 1;
        for k in 0..32 {
            if (index >> k) & 1 == 1 {
                for (j, &c) in row.iter().enumerate().take(32) {
                    out ^= u32::from(c) << (31 - j);
                }
            }
            for j in (1..33).rev() {
                row[j] ^= row[j - 1];
            }
        }
        out
    }

    #[test]
    fn dimension1_matches_the_direction_numbers_and_pascals_triangle() {
        let inputs = (0..5000u32)
            .chain((0..32).map(|b| 1 << b))
            .chain([u32::MAX])
            .chain(crate::generators::random::Pcg32::from_seed(0x1357_9bdf).take(5000));
        for i in inputs {
            assert_eq!(sobol_dimension1(i), sobol_dimension1_plain(i), "{i}");
            assert_eq!(sobol_dimension1(i), sobol_dimension1_pascal(i), "{i}");
        }
        // The published direction numbers v_1..v_4 = 1/2, 3/4, 5/8, 15/16.
        let v: Vec<u32> = (0..4).map(|k| sobol_dimension1(1 << k)).collect();
        assert_eq!(v, [0x8000_0000, 0xc000_0000, 0xa000_0000, 0xf000_0000]);
    }

    /// Every elementary interval 2^-i × 2^-j (i + j = m) holds exactly one of the
    /// points with indices in [start, start + 2^m).
    fn assert_net(points: &[[u32; 2]], m: u32, what: &str) {
        let n = 1usize << m;
        assert_eq!(points.len(), n);
        let mut seen = std::vec![false; n];
        for i in 0..=m {
            let j = m - i;
            seen.iter_mut().for_each(|s| *s = false);
            for &[x, y] in points {
                let cx = if i == 0 { 0 } else { (x >> (32 - i)) as usize };
                let cy = if j == 0 { 0 } else { (y >> (32 - j)) as usize };
                let cell = (cx << j) | cy;
                assert!(
                    !seen[cell],
                    "{what}: m = {m}, {i}+{j}: two points in a cell"
                );
                seen[cell] = true;
            }
        }
    }

    fn check_sequence(s: Sobol02, what: &str) {
        let max_m = if cfg!(miri) { 6 } else { 16 };
        let mut pts = std::vec![[0u32; 2]; 1 << max_m];
        s.points_from(0, &mut pts).unwrap();
        for m in 0..=max_m {
            assert_net(&pts[..1 << m], m, what);
        }
        // Later aligned blocks are nets too (the sequence property).
        for (start, m) in [(3u32 << 10, 10u32), (0xffff_0000, 16), (12345 << 8, 8)] {
            let mut block = std::vec![[0u32; 2]; 1 << m];
            s.points_from(start, &mut block).unwrap();
            assert_net(&block, m, what);
        }
    }

    #[test]
    fn plain_sobol_is_a_02_sequence_for_every_power_of_two_prefix() {
        check_sequence(Sobol02::new(), "plain");
    }

    #[test]
    fn base2_scrambles_keep_the_02_property() {
        for seed in [0, 1, 2, 0xdead_beef] {
            check_sequence(Sobol02::owen(seed), "owen2");
            check_sequence(Sobol02::randomized(Randomization::Xor(seed)), "xor");
        }
    }

    #[test]
    fn the_net_check_can_fail() {
        // Cranley-Patterson rotation breaks elementary intervals: the checker must see it.
        let s = Sobol02::randomized(Randomization::CranleyPatterson(0x1234_5678));
        let mut pts = std::vec![[0u32; 2]; 1 << 8];
        s.points_from(0, &mut pts).unwrap();
        let broken = std::panic::catch_unwind(|| assert_net(&pts, 8, "cp"));
        assert!(broken.is_err());
    }

    #[test]
    fn owen_seeds_are_per_dimension() {
        let s = Sobol02::owen(9);
        assert_eq!(
            s.randomizations,
            [
                Randomization::Owen2(crate::generators::random::hash32_pair(9, 0)),
                Randomization::Owen2(crate::generators::random::hash32_pair(9, 1))
            ]
        );
        let p = s.point(77);
        let [x, y] = sobol02(77);
        assert_eq!(
            p,
            [s.randomizations[0].apply(x), s.randomizations[1].apply(y)]
        );
    }
}
