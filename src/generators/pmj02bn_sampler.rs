//! pbrt-v4's `PMJ02BNSampler` design: a few shared pmj02bn sequences, the first `spp`
//! points of one per pixel, toroidally shifted per pixel by the blue-noise tile.
//!
//! This is what a renderer that follows pbrt-v4 (`src/pbrt/samplers.h`) feeds its
//! light samples with, and the conditions under which Pharr's note measured Basu–Owen's
//! 2.17x: not a fresh randomized net per pixel, but one precomputed sequence for every
//! pixel, moved by a per-pixel Cranley–Patterson shift. The shift keeps each pixel's
//! points well spread on the torus, but it breaks their stratification against an
//! integrand that is not periodic (a mapped triangle), so the error falls more slowly
//! than with a fresh net (measured in `docs/report.md`).
//!
//! - **Tables:** the caller owns them (the library never allocates): `sets` sequences
//!   of `set_len` points, one after the other, filled by [`Pmj02BnSampler::tables_into`]
//!   (or any pmj02bn points of the caller's).
//! - **Dimensions** are numbered as in pbrt: a 2-D request at dimension `d` reads
//!   sequence `(d / 2) mod sets` and shifts it by the blue-noise offsets of dimensions
//!   `d` and `d + 1`; the next free dimension is then `d + 2`. A 1-D request at `d`
//!   takes one dimension.
//! - **1-D samples** are pbrt's `(perm(i) + δ) / spp`: one sample per stratum, all at
//!   the blue-noise offset `δ` of dimension `d` inside their stratum, in an order
//!   permuted per pixel and dimension. For `spp = 4^k` the set is exactly base-4 van
//!   der Corput with a Cranley–Patterson rotation by `δ / spp`, the input Pharr's note
//!   feeds [`basu_owen`](crate::basu_owen).
//!
//! Both forms are iterators, so [`IteratorExt::fill`](super::IteratorExt::fill) and
//! [`collect_heapless`](super::IteratorExt::collect_heapless) apply.
//!
//! ```
//! use trisample::generators::IteratorExt;
//! use trisample::generators::pmj02bn_sampler::Pmj02BnSampler;
//! use trisample::generators::pmj::{self, Variant};
//!
//! // Two shared sequences of 16 points (pbrt uses 5 of 65,536).
//! let mut tables = [[0u32; 2]; 2 * 16];
//! let mut scratch = [0u32; pmj::scratch_words(16, Variant::Pmj02Bn)];
//! Pmj02BnSampler::tables_into(&mut tables, &mut scratch, 2, 7)?;
//! let sampler = Pmj02BnSampler::new(&tables, 2, 0)?;
//!
//! // Pixel (3, 5): 16 light samples at dimensions 2 and 3, 16 1-D samples at 4.
//! let mut light = [[0u32; 2]; 16];
//! sampler.pixel_2d([3, 5], 2).fill(&mut light)?;
//! let mut one = [0u32; 16];
//! sampler.pixel_1d([3, 5], 4, 16).fill(&mut one)?;
//! // One sample in each sixteenth of [0, 1).
//! let mut seen = [false; 16];
//! for u in one {
//!     seen[(u >> 28) as usize] = true;
//! }
//! assert!(seen.iter().all(|&s| s));
//! // A 2-D request past the tables' length is an error, not a wrap-around.
//! let mut too_many = [[0u32; 2]; 17];
//! assert!(sampler.pixel_2d([3, 5], 2).fill(&mut too_many).is_err());
//! # Ok::<(), trisample::Error>(())
//! ```

use super::GeneratorError;
use super::blue_noise::blue_noise_offset;
use super::pmj::{self, PmjError, Variant};
use super::random::hash32_pair;
use crate::LengthError;

/// Shared pmj02bn sequences read per pixel with a blue-noise toroidal shift (see the
/// [module docs](self)).
#[derive(Clone, Copy, Debug)]
pub struct Pmj02BnSampler<'t> {
    tables: &'t [[u32; 2]],
    set_len: usize,
    sets: usize,
    seed: u32,
}

impl<'t> Pmj02BnSampler<'t> {
    /// A sampler over `sets` sequences of `tables.len() / sets` points each, stored one
    /// after the other; `seed` picks the 1-D samples' permutations.
    ///
    /// # Errors
    /// [`GeneratorError::Length`] if `sets` is 0, `tables` is empty, or `tables.len()`
    /// is not a multiple of `sets`: `given` is `tables.len()`, `needed` the smallest
    /// non-zero multiple of `sets` at or above it (`0` when `sets` is 0, which no
    /// length satisfies).
    pub fn new(tables: &'t [[u32; 2]], sets: usize, seed: u32) -> Result<Self, GeneratorError> {
        if sets == 0 || tables.is_empty() || !tables.len().is_multiple_of(sets) {
            // `needed` is the nearest length at or above the tables' that holds a
            // whole, non-zero number of points per set (0 when `sets` is 0, since no
            // length would do), `given` the tables' length.
            let whole = tables.len().div_ceil(sets.max(1)).max(1) * sets;
            return Err(GeneratorError::Length(LengthError {
                needed: whole,
                given: tables.len(),
            }));
        }
        Ok(Self {
            tables,
            set_len: tables.len() / sets,
            sets,
            seed,
        })
    }

    /// Fills `tables` with `sets` pmj02bn sequences of `tables.len() / sets` points,
    /// sequence `s` from seed `seed + s` ([`pmj::points_into`]); `scratch` needs
    /// [`pmj::scratch_words`]`(tables.len() / sets, Variant::Pmj02Bn)` words.
    ///
    /// # Errors
    /// [`PmjError::UnsupportedCount`] if `sets` is 0 or does not divide `tables.len()`
    /// into power-of-two counts up to 65,536; [`PmjError::Length`] as
    /// [`pmj::points_into`]. Nothing is written then.
    pub fn tables_into(
        tables: &mut [[u32; 2]],
        scratch: &mut [u32],
        sets: usize,
        seed: u32,
    ) -> Result<(), PmjError> {
        let set_len = tables.len().checked_div(sets).unwrap_or(0);
        if set_len == 0 || set_len * sets != tables.len() {
            return Err(PmjError::UnsupportedCount(set_len));
        }
        let needed = pmj::scratch_words(set_len, Variant::Pmj02Bn);
        if needed == 0 {
            return Err(PmjError::UnsupportedCount(set_len));
        }
        if scratch.len() < needed {
            return Err(PmjError::Length(LengthError {
                needed,
                given: scratch.len(),
            }));
        }
        let mut s = seed;
        for set in tables.chunks_exact_mut(set_len) {
            pmj::points_into(set, scratch, Variant::Pmj02Bn, s)?;
            s = s.wrapping_add(1);
        }
        Ok(())
    }

    /// Points per sequence: the most samples a pixel can draw from one 2-D dimension.
    #[must_use]
    pub const fn set_len(&self) -> usize {
        self.set_len
    }

    /// The 2-D samples of `pixel` at dimensions `dimension` and `dimension + 1`: the
    /// points of sequence `(dimension / 2) mod sets`, in order, each shifted (wrapping,
    /// so toroidally) by the blue-noise offsets of the two dimensions at `pixel`. The
    /// iterator ends after [`set_len`](Self::set_len) points.
    #[must_use]
    pub fn pixel_2d(&self, pixel: [u32; 2], dimension: u32) -> PixelPoints2d<'t> {
        let set = (dimension / 2) as usize % self.sets;
        let start = set * self.set_len;
        let [x, y] = pixel;
        PixelPoints2d {
            points: self
                .tables
                .get(start..start + self.set_len)
                .unwrap_or(&[])
                .iter(),
            shift: [
                blue_noise_offset(x, y, dimension),
                blue_noise_offset(x, y, dimension.wrapping_add(1)),
            ],
        }
    }

    /// The `spp` 1-D samples of `pixel` at `dimension`, pbrt's
    /// `(perm(i) + δ) / spp`: sample `i` is `⌊(perm(i) · 2^32 + δ) / spp⌋` with `δ` the
    /// blue-noise offset of `dimension` at `pixel` and `perm` a permutation of
    /// `0..spp` hashed from the pixel, the dimension and the sampler's seed
    /// ([`permutation_element`]). As a set that is one sample in each of `spp` equal
    /// strata, all at the same place `δ / 2^32` inside their stratum; for `spp = 4^k`
    /// it is base-4 van der Corput with a Cranley–Patterson rotation by `δ / spp`. The
    /// permutation pairs the strata with the other dimensions' points in a random
    /// order, as pbrt does. `spp = 0` yields nothing.
    #[must_use]
    pub fn pixel_1d(&self, pixel: [u32; 2], dimension: u32, spp: u32) -> PixelPoints1d {
        let [x, y] = pixel;
        PixelPoints1d {
            next: 0,
            spp,
            offset: blue_noise_offset(x, y, dimension),
            hash: hash32_pair(hash32_pair(x, y), hash32_pair(dimension, self.seed)),
        }
    }
}

/// Element `index` of a pseudo-random permutation of `0..n` chosen by `hash`
/// (Kensler 2013's construction, as pbrt-v4's `PermutationElement`): a bijection of
/// `w`-bit values (`2^w` the next power of two `>= n`) made of XORs, odd
/// multiplications and xorshifts, each invertible modulo `2^w`, walked along its cycle
/// until the value is below `n` (an expected fewer than two rounds; at most `2^w`).
/// An `index >= n` is reduced modulo `n` first; `n = 0` gives 0.
#[must_use]
pub fn permutation_element(index: u32, n: u32, hash: u32) -> u32 {
    if n <= 1 {
        return 0;
    }
    let mask = u32::MAX >> (n - 1).leading_zeros();
    // Each step below maps [0, mask] onto itself bijectively (mask = 2^w - 1): XOR with
    // a constant, multiplication by an odd constant modulo 2^w, and x ^= (x >> s) are
    // invertible there. So the cycle through `index % n` returns to values below n.
    let mut x = index % n;
    loop {
        x ^= hash;
        x = x.wrapping_mul(0xe170_893d);
        x ^= hash >> 16;
        x ^= (x & mask) >> 4;
        x ^= hash >> 8;
        x = x.wrapping_mul(0x0929_eb3f);
        x ^= hash >> 23;
        x ^= (x & mask) >> 1;
        x = x.wrapping_mul(1 | hash >> 27);
        x = x.wrapping_mul(0x6935_fa69);
        x ^= (x & mask) >> 11;
        x = x.wrapping_mul(0x74dc_b303);
        x ^= (x & mask) >> 2;
        x = x.wrapping_mul(0x9e50_1cc3);
        x ^= (x & mask) >> 2;
        x = x.wrapping_mul(0xc860_a3df);
        x &= mask;
        x ^= x >> 5;
        if x < n {
            return x;
        }
    }
}

/// The points of [`Pmj02BnSampler::pixel_2d`].
#[derive(Clone, Debug)]
pub struct PixelPoints2d<'t> {
    points: core::slice::Iter<'t, [u32; 2]>,
    shift: [u32; 2],
}

impl Iterator for PixelPoints2d<'_> {
    type Item = [u32; 2];

    #[inline]
    fn next(&mut self) -> Option<[u32; 2]> {
        let [x, y] = *self.points.next()?;
        Some([x.wrapping_add(self.shift[0]), y.wrapping_add(self.shift[1])])
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        self.points.size_hint()
    }
}

/// The samples of [`Pmj02BnSampler::pixel_1d`].
#[derive(Clone, Debug)]
pub struct PixelPoints1d {
    next: u32,
    spp: u32,
    offset: u32,
    hash: u32,
}

impl Iterator for PixelPoints1d {
    type Item = u32;

    #[inline]
    fn next(&mut self) -> Option<u32> {
        if self.next >= self.spp {
            return None;
        }
        let stratum = permutation_element(self.next, self.spp, self.hash);
        self.next += 1;
        // (stratum · 2^32 + δ) / spp < 2^32 because stratum < spp.
        let value = ((u64::from(stratum) << 32) | u64::from(self.offset)) / u64::from(self.spp);
        Some(u32::try_from(value).unwrap_or(u32::MAX))
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = usize::try_from(self.spp - self.next).unwrap_or(usize::MAX);
        (left, Some(left))
    }
}
