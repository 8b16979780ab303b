//! Baselines: stratified (jittered) and independent random samples in 1-D and 2-D, from
//! [`Pcg32`].
//!
//! Stratified sets have a count fixed up front: `n` 1-D samples put one sample
//! uniformly in each interval `[⌊i·2^32/n⌋, ⌊(i+1)·2^32/n⌋)`; `nx · ny` 2-D samples put
//! one in each cell of an `nx × ny` grid (row-major, `x` fastest). Random streams are
//! endless. Every generator is an iterator and fills a caller's slice with the same
//! values in the same order; the strata bounds use 64-bit integers, so the output is
//! the same on every target for the same seed.
//!
//! # Example
//!
//! ```
//! use trisample::generators::random::Pcg32;
//! use trisample::generators::stratified::Stratified1d;
//!
//! // 4 jittered samples, in stratum order: one in each quarter of [0, 1).
//! for (i, u) in Stratified1d::new(4, Pcg32::from_seed(1)).enumerate() {
//!     assert_eq!((u >> 30) as usize, i);
//! }
//! ```

use super::GeneratorError;
use super::random::Pcg32;

/// The bounds `[lo, hi)` of stratum `i` of `n` (as 0.32 values widened to u64, `hi`
/// up to `2^32`); requires `i < n < 2^32` (so `(i + 1) << 32` fits in u64 and every
/// stratum is at least one unit wide).
#[inline]
const fn stratum(i: u64, n: u64) -> (u64, u64) {
    // The last stratum ends at 2^32 exactly; computing (i + 1)·2^32 for it would
    // overflow u64 when n = 2^32 (a fill of 2^32 samples).
    let hi = if i + 1 >= n {
        1 << 32
    } else {
        ((i + 1) << 32) / n
    };
    ((i << 32) / n, hi)
}

/// One jittered sample in stratum `i` of `n`.
#[inline]
fn jitter(rng: &mut Pcg32, i: u64, n: u64) -> u32 {
    let (lo, hi) = stratum(i, n);
    // hi - lo is in 1..=2^32; a width of 2^32 (n = 1) takes the raw 32 bits.
    let width = hi - lo;
    let offset = if width >> 32 == 0 {
        rng.next_below(width as u32)
    } else {
        rng.next_u32()
    };
    (lo + u64::from(offset)) as u32
}

/// A slice length as a stratum count: at most `u32::MAX`, the largest count
/// [`Stratified1d::new`] takes (a length of `2^32` would overflow the strata bounds).
fn count_of(len: usize) -> Result<u64, GeneratorError> {
    match u64::try_from(len) {
        Ok(n) if n <= u64::from(u32::MAX) => Ok(n),
        _ => Err(GeneratorError::IndexOverflow),
    }
}

/// `count` jittered 1-D samples, one per stratum, in stratum order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Stratified1d {
    rng: Pcg32,
    next: u64,
    count: u64,
}

impl Stratified1d {
    /// `count` samples drawn with `rng`.
    #[must_use]
    pub const fn new(count: u32, rng: Pcg32) -> Self {
        Self {
            rng,
            next: 0,
            count: count as u64,
        }
    }

    /// Writes the whole set of `out.len()` stratified samples into `out` (strata of
    /// width `1/out.len()`).
    ///
    /// # Errors
    /// [`GeneratorError::IndexOverflow`] if `out` has more than `u32::MAX` elements.
    pub fn points_into(out: &mut [u32], rng: Pcg32) -> Result<(), GeneratorError> {
        let count = count_of(out.len())?;
        let mut it = Self {
            rng,
            next: 0,
            count,
        };
        for o in out.iter_mut() {
            *o = it.next().unwrap_or(0);
        }
        Ok(())
    }
}

impl Iterator for Stratified1d {
    type Item = u32;

    fn next(&mut self) -> Option<u32> {
        if self.next >= self.count {
            return None;
        }
        let u = jitter(&mut self.rng, self.next, self.count);
        self.next += 1;
        Some(u)
    }
}

/// `nx · ny` jittered 2-D samples, one per cell of an `nx × ny` grid, row-major.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Stratified2d {
    rng: Pcg32,
    next: u64,
    nx: u64,
    ny: u64,
}

impl Stratified2d {
    /// An `nx × ny` grid drawn with `rng`; a zero dimension gives no samples.
    #[must_use]
    pub const fn new(nx: u32, ny: u32, rng: Pcg32) -> Self {
        Self {
            rng,
            next: 0,
            nx: nx as u64,
            ny: ny as u64,
        }
    }

    /// Writes the whole set of `nx · ny` samples into `out`.
    ///
    /// # Errors
    /// [`GeneratorError::Length`] (writing nothing) if `out.len() != nx · ny`.
    pub fn points_into(
        out: &mut [[u32; 2]],
        nx: u32,
        ny: u32,
        rng: Pcg32,
    ) -> Result<(), GeneratorError> {
        let cells = u64::from(nx) * u64::from(ny);
        if count_of(out.len())? != cells {
            return Err(GeneratorError::Length(crate::LengthError {
                needed: usize::try_from(cells).unwrap_or(usize::MAX),
                given: out.len(),
            }));
        }
        let mut it = Self::new(nx, ny, rng);
        for o in out.iter_mut() {
            *o = it.next().unwrap_or([0; 2]);
        }
        Ok(())
    }
}

impl Iterator for Stratified2d {
    type Item = [u32; 2];

    fn next(&mut self) -> Option<[u32; 2]> {
        // Both zero tests: `nx · ny = 0` covers `ny = 0` too, but only the explicit test
        // lets the optimiser drop the division-by-zero panic in `jitter`.
        if self.nx == 0 || self.ny == 0 || self.next >= self.nx * self.ny {
            return None;
        }
        let (ix, iy) = (self.next % self.nx, self.next / self.nx);
        let x = jitter(&mut self.rng, ix, self.nx);
        let y = jitter(&mut self.rng, iy, self.ny);
        self.next += 1;
        Some([x, y])
    }
}

/// Independent uniform 1-D samples: the raw outputs of a [`Pcg32`] (endless; fill a
/// buffer with [`IteratorExt::fill`](super::IteratorExt::fill), which never fails here).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Random1d(pub Pcg32);

impl Iterator for Random1d {
    type Item = u32;

    fn next(&mut self) -> Option<u32> {
        Some(self.0.next_u32())
    }
}

/// Independent uniform 2-D samples: consecutive pairs of [`Pcg32`] outputs (endless;
/// [`IteratorExt::fill`](super::IteratorExt::fill) fills a buffer).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Random2d(pub Pcg32);

impl Iterator for Random2d {
    type Item = [u32; 2];

    fn next(&mut self) -> Option<[u32; 2]> {
        Some([self.0.next_u32(), self.0.next_u32()])
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use crate::generators::IteratorExt;

    use std::vec::Vec;

    #[test]
    fn the_last_of_2_32_strata_ends_at_one() {
        // Regression: (i + 1) << 32 overflowed for the last of 2^32 strata.
        assert_eq!(
            stratum(u64::from(u32::MAX), 1 << 32),
            (u64::from(u32::MAX), 1 << 32)
        );
        assert_eq!(stratum(0, 1), (0, 1 << 32));
        assert_eq!(stratum(2, 3), ((2 << 32) / 3, 1 << 32));
        assert_eq!(stratum(1, 3), ((1 << 32) / 3, (2 << 32) / 3));
    }

    #[test]
    fn one_sample_per_stratum_for_any_count() {
        for n in [1u32, 2, 3, 7, 64, 100, 1000, 4096] {
            let pts: Vec<u32> = Stratified1d::new(n, Pcg32::from_seed(n)).collect();
            assert_eq!(pts.len(), n as usize);
            for (i, &u) in pts.iter().enumerate() {
                // Stratum i of n in exact rationals: i/n <= u/2^32 < (i+1)/n.
                let (u, i, n) = (u128::from(u), i as u128, u128::from(n));
                assert!(
                    i << 32 < (u + 1) * n && (u + 1) * n <= (i + 1) << 32,
                    "n = {n}, i = {i}"
                );
            }
        }
    }

    #[test]
    fn jitter_is_uniform_within_a_stratum() {
        // One stratum of 3: offsets cover the whole stratum evenly (4 bins).
        let mut bins = [0u32; 4];
        for seed in 0..8000 {
            let u = Stratified1d::new(3, Pcg32::from_seed(seed)).nth(1).unwrap();
            let (lo, hi) = stratum(1, 3);
            let frac = (u64::from(u) - lo) * 4 / (hi - lo);
            bins[frac as usize] += 1;
        }
        assert!(bins.iter().all(|&b| (1800..2200).contains(&b)), "{bins:?}");
    }

    #[test]
    fn grid_samples_fall_in_their_cells() {
        let (nx, ny) = (5u32, 3u32);
        let pts: Vec<[u32; 2]> = Stratified2d::new(nx, ny, Pcg32::from_seed(4)).collect();
        assert_eq!(pts.len(), 15);
        for (k, &[x, y]) in pts.iter().enumerate() {
            let (ix, iy) = ((k as u64) % 5, (k as u64) / 5);
            let (x, y) = (u64::from(x), u64::from(y));
            assert!(stratum(ix, 5).0 <= x && x < stratum(ix, 5).1);
            assert!(stratum(iy, 3).0 <= y && y < stratum(iy, 3).1);
        }
        assert_eq!(Stratified2d::new(0, 3, Pcg32::from_seed(4)).count(), 0);
    }

    #[test]
    fn fill_matches_the_iterator_and_checks_lengths() {
        let mut a = [0u32; 37];
        Stratified1d::points_into(&mut a, Pcg32::from_seed(9)).unwrap();
        let b: Vec<u32> = Stratified1d::new(37, Pcg32::from_seed(9)).collect();
        assert_eq!(a[..], b[..]);
        let mut g = [[0u32; 2]; 12];
        Stratified2d::points_into(&mut g, 4, 3, Pcg32::from_seed(9)).unwrap();
        let h: Vec<[u32; 2]> = Stratified2d::new(4, 3, Pcg32::from_seed(9)).collect();
        assert_eq!(g[..], h[..]);
        assert!(matches!(
            Stratified2d::points_into(&mut g, 4, 4, Pcg32::from_seed(9)),
            Err(GeneratorError::Length(_))
        ));
        let mut r = [0u32; 5];
        Random1d(Pcg32::new(42, 54)).fill(&mut r).unwrap();
        // The PCG32 reference stream (see random.rs).
        assert_eq!(r[..2], [0xa15c02b7, 0x7b47f409]);
        let mut r2 = [[0u32; 2]; 2];
        Random2d(Pcg32::new(42, 54)).fill(&mut r2).unwrap();
        assert_eq!(r2, [[0xa15c02b7, 0x7b47f409], [0xba1d3330, 0x83d2f293]]);
        let v = Random1d(Pcg32::from_seed(1))
            .take(8)
            .collect_heapless::<8>()
            .unwrap();
        assert_eq!(v.len(), 8);
        assert_eq!(
            Random1d(Pcg32::from_seed(1))
                .take(9)
                .collect_heapless::<8>(),
            Err(GeneratorError::Length(crate::LengthError {
                needed: 9,
                given: 8
            }))
        );
    }
}
