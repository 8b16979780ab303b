//! Progressive multi-jittered (0,2) sequences: pmj02 and its blue-noise variant pmj02bn
//! (Christensen, Kensler & Kilpatrick, "Progressive Multi-Jittered Sample Sequences",
//! EGSR 2018).
//!
//! **Limits:** counts are powers of two from 1 to 65,536 ([`MAX_COUNT`]); anything else
//! is [`PmjError::UnsupportedCount`]. The generator keeps its bookkeeping in a
//! caller-provided `&mut [u32]` scratch buffer of [`scratch_words`] words (136 KiB for
//! 65,536 pmj02 points, 392 KiB for pmj02bn; 6.5 KiB / 22.5 KiB for 4,096); the library
//! never allocates. Its own stack use is about 3 KiB by the sizes of its arrays (two
//! strata lists of 256 `u16`; for pmj02bn the gathered neighbours, 512 bytes, and the
//! coarse coordinates, distances and centre keys of 100 candidates, 1,000 bytes; plus a recursion at
//! most 9 frames deep that a complete (0,2) net never enters);
//! `lab/examples/pmj_timing.rs -- --stack 16384` runs 65,536 pmj02bn points in a thread
//! with a 16 KiB stack, the smallest that glibc hands out.
//!
//! # The construction
//!
//! Points are `[x, y]` in 0.32 fixed point. The first point is random; then, each time
//! the count reaches a power of four `n`,
//!
//! 1. every existing point (visited in a shuffled order) gets a partner in the
//!    diagonally opposite sub-quadrant of its cell of the `2√n × 2√n` grid (points
//!    `n..2n`);
//! 2. half of the existing points (one per `√n × √n` cell) get a partner in the
//!    horizontally adjacent sub-quadrant (points `2n..3n`), and the same points a
//!    partner in the vertically adjacent one (points `3n..4n`): this is the balanced
//!    "swap x, then its diagonal" choice of Helmer's pmj-cpp, which keeps each of the
//!    three sub-sequences well spread.
//!
//! Inside its sub-quadrant a new point must avoid every elementary interval
//! `2^a × 2^b` (`a + b = m`, `2^m` the count at the end of the current doubling) that
//! already holds a point. Following Pharr ("Efficient Generation of Points that Satisfy
//! Two-Dimensional Elementary Intervals", 2019), the valid `x` strata (at resolution
//! `2^-m`) are found by descending the intervals with more columns, the valid `y` strata
//! by descending those with more rows, and *any* pair of a valid `x` and a valid `y`
//! stratum is valid. The point is uniform inside the chosen pair of strata.
//!
//! In a (0,2) net these strata turn out to be forced (each descent has exactly one free
//! child once the previous doubling is complete), so a point's freedom is the choice of
//! sub-quadrant and its position inside its strata. pmj02bn tries
//! [`BLUE_NOISE_CANDIDATES`] (100, as Helmer's pmj-cpp) candidates per point and keeps
//! the one farthest (toroidal distance) from the points already placed, with the
//! distance capped at `1 / (4·sqrt(2^m))`: among candidates at least that far from every
//! earlier point the one nearest its box's centre wins (uncapped, the greedy search
//! pushed points to the boxes' edges and corners, and at 4,096 points the closest pair
//! ended up closer than in plain pmj02; see the private `cap_d2`); for points
//! `2n..3n` the candidates are split over both empty sub-quadrants of the cell (points
//! `3n..4n` take the one left). Since the strata are forced, the candidates of one
//! sub-quadrant all lie in one box of `2^-m × 2^-m`, which makes the search cheap:
//!
//! 1. the earlier points that can be nearest to *some* point of the box are gathered
//!    once, by rings of the sub-quadrant grid (at most one point per cell) until the
//!    ring is farther than the best upper bound, dropping every point farther from the
//!    box than that bound (on average one point survives at 4,096 points); in the
//!    doublings ending at 2^8 to 2^14 points the bound starts at the cap's radius
//!    plus the coarse grid's error (a point farther than that changes no capped
//!    score), so the rings stop after the box's own cell and the 8 around it (the
//!    same points: see the private `prune_d2`);
//! 2. the candidates are a Fibonacci-style rank-1 lattice (`k / c`, `k·φ`) in the box
//!    under a random toroidal shift, so they cover it evenly;
//! 3. their distances are computed all at once on a `32 × 32` grid of the box in
//!    `i16`/`i32` lanes (the invariant that keeps them within a unit of the exact ones
//!    and free of overflow is stated at the private `Quantized`), capped, with the
//!    centre as the tie-break; the winner's exact integer distance, capped the same
//!    way, then decides between the two sub-quadrants (the first on a tie). Boxes that the
//!    coarse grid cannot cover (the first doublings, whose boxes span much of the
//!    torus) use exact distances for every candidate, uncapped.
//!
//! The gain shrinks as the count grows: at 1,024 points the closest pair is about 1.2x
//! to 1.4x farther apart than in pmj02 (depending on the seeds averaged), at 4,096
//! about 1.1x (each late point's box is a small fraction of the nearest-neighbour
//! distance, and where it lies is fixed by the earlier points). Measured in
//! `tests/pmj02.rs` and `docs/BENCHMARKS.md`.
//!
//! Every prefix of `2^m` points is then a (0, m, 2)-net in base 2: each elementary
//! interval of area `2^-m` holds exactly one point (tested for every prefix up to
//! 65,536). All arithmetic is integer, the random numbers come from [`Pcg32`], so a
//! seed gives the same bits on every target.
//!
//! ```
//! use trisample::generators::pmj::{self, Variant};
//!
//! let mut points = [[0u32; 2]; 16];
//! let mut scratch = [0u32; pmj::scratch_words(16, Variant::Pmj02Bn)];
//! pmj::points_into(&mut points, &mut scratch, Variant::Pmj02Bn, 7).unwrap();
//! // The 16 points stratify the 4 x 4 grid: one point per cell.
//! let mut cells = [false; 16];
//! for [x, y] in points {
//!     cells[((y >> 30) * 4 + (x >> 30)) as usize] = true;
//! }
//! assert!(cells.iter().all(|&c| c));
//! ```

// This file holds the public API and the construction's loop (`Pmj02Iter::step`: which
// sub-quadrant each new point goes to). The rest is split by concept: `strata.rs` (the
// occupied-interval bits and the descent to the valid strata, one code path for both
// axes), `neighbours.rs` (pmj02bn's nearest-neighbour grid and the gathering of a box's
// neighbours), `blue_noise.rs` (pmj02bn's candidates and their coarse search) and
// `shuffle.rs` (the block-preserving visiting order).

mod blue_noise;
mod neighbours;
mod shuffle;
mod strata;

use super::random::{Pcg32, hash32_pair};
use crate::LengthError;
use neighbours::grid_words;
use shuffle::shuffle_index;
use strata::{strata_words, top, within};

/// The largest supported point count.
pub const MAX_COUNT: usize = 1 << 16;

/// How many candidates pmj02bn tries for every point (as the reference implementation,
/// Helmer's pmj-cpp; the paper's typical value is 10).
pub const BLUE_NOISE_CANDIDATES: u32 = 100;

/// Which sequence to generate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Variant {
    /// pmj02: each point uniform among its valid strata.
    Pmj02,
    /// pmj02bn: best of [`BLUE_NOISE_CANDIDATES`] valid candidates by distance to the
    /// nearest earlier point.
    Pmj02Bn,
}

/// Why a pmj02 sequence could not be generated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum PmjError {
    /// The count is not a power of two in `1..=65_536`.
    UnsupportedCount(usize),
    /// The scratch buffer is shorter than [`scratch_words`] requires (`needed` words).
    Length(LengthError),
    /// A new point found no valid stratum. The construction above never gets here (every
    /// seed tried in the tests succeeds); the variant exists so that an impossible state
    /// is an error instead of a panic.
    NoValidStratum {
        /// Index of the point that could not be placed.
        index: u32,
    },
}

impl core::fmt::Display for PmjError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::UnsupportedCount(n) => {
                write!(f, "pmj02 count {n} is not a power of two in 1..=65536")
            }
            Self::Length(e) => write!(f, "pmj02 scratch: {e}"),
            Self::NoValidStratum { index } => write!(f, "pmj02 point {index}: no valid stratum"),
        }
    }
}

impl core::error::Error for PmjError {}

/// `log2(count)` for a supported count, else `None`.
const fn log2_count(count: usize) -> Option<u32> {
    if count == 0 || !count.is_power_of_two() || count > MAX_COUNT {
        None
    } else {
        Some(count.trailing_zeros())
    }
}

/// Length of the scratch buffer (in `u32` words) that [`points_into`] and [`Pmj02Iter`] need
/// for `count` points, or 0 for an unsupported count.
///
/// pmj02 needs `ceil((m + 1) · 2^m / 32)` words (`count = 2^m`): 34,816 (136 KiB) at
/// 65,536 points, 1,664 (6.5 KiB) at 4,096, 1 at 1 point. pmj02bn adds
/// `4^ceil(m/2)` words for the neighbour grid: 100,352 (392 KiB) at 65,536 points,
/// 5,760 (22.5 KiB) at 4,096.
#[must_use]
pub const fn scratch_words(count: usize, variant: Variant) -> usize {
    match log2_count(count) {
        None => 0,
        Some(m) => match variant {
            Variant::Pmj02 => strata_words(m),
            Variant::Pmj02Bn => strata_words(m) + grid_words(m),
        },
    }
}

/// Writes the `out.len()` points of the set for `seed` into `out`.
///
/// # Errors
/// [`PmjError::UnsupportedCount`] unless `out.len()` is a power of two up to 65,536;
/// [`PmjError::Length`] if `scratch` is shorter than
/// [`scratch_words`]`(out.len(), variant)`; nothing is written then.
pub fn points_into(
    out: &mut [[u32; 2]],
    scratch: &mut [u32],
    variant: Variant,
    seed: u32,
) -> Result<(), PmjError> {
    let mut iter = Pmj02Iter::new(out, scratch, variant, seed)?;
    for _ in iter.by_ref() {}
    iter.error().map_or(Ok(()), Err)
}

/// The sequence as an iterator: each `next` places one more point into the output
/// buffer and yields it. The buffer's length is the count (a power of two); the points
/// stay readable there afterwards.
///
/// The iterator ends after `out.len()` points, or early if [`PmjError::NoValidStratum`]
/// happens (see [`Pmj02Iter::error`]).
#[derive(Debug)]
pub struct Pmj02Iter<'a> {
    out: &'a mut [[u32; 2]],
    scratch: &'a mut [u32],
    variant: Variant,
    rng: Pcg32,
    /// Keys for the per-pass index shuffles.
    shuffle_key: u32,
    next: u32,
    count: u32,
    /// `2^level` is the count at the end of the current doubling.
    level: u32,
    error: Option<PmjError>,
}

impl<'a> Pmj02Iter<'a> {
    /// A generator that writes `out.len()` points into `out`.
    ///
    /// # Errors
    /// As [`points_into`].
    pub fn new(
        out: &'a mut [[u32; 2]],
        scratch: &'a mut [u32],
        variant: Variant,
        seed: u32,
    ) -> Result<Self, PmjError> {
        let count = out.len();
        let Some(m) = log2_count(count) else {
            return Err(PmjError::UnsupportedCount(count));
        };
        let needed = scratch_words(count, variant);
        if scratch.len() < needed {
            return Err(PmjError::Length(LengthError {
                needed,
                given: scratch.len(),
            }));
        }
        Ok(Self {
            out,
            scratch,
            variant,
            // The seed was a u64 before 0.2; for every seed below 2^32 these are the
            // same values, so the points are unchanged.
            rng: Pcg32::new(u64::from(seed), 0x706d_6a30_3262_6e00),
            shuffle_key: hash32_pair(seed, 0),
            next: 0,
            count: 1 << m,
            level: 0,
            error: None,
        })
    }

    /// The error that ended the iteration early, if any.
    #[must_use]
    pub const fn error(&self) -> Option<PmjError> {
        self.error
    }

    /// The points placed so far.
    #[must_use]
    pub fn points(&self) -> &[[u32; 2]] {
        self.out.get(..self.next as usize).unwrap_or(&[])
    }

    fn point(&self, index: u32) -> [u32; 2] {
        self.out.get(index as usize).copied().unwrap_or([0, 0])
    }

    /// Start a doubling that ends at `2^level` points: clear the strata (and grid) and
    /// mark the points placed so far.
    fn subdivide(&mut self, level: u32) {
        self.level = level;
        let words = strata_words(level);
        let grid_len = match self.variant {
            Variant::Pmj02 => 0,
            Variant::Pmj02Bn => grid_words(level),
        };
        for w in self.scratch.iter_mut().take(words + grid_len) {
            *w = 0;
        }
        for index in 0..self.next {
            let p = self.point(index);
            self.mark(p, index);
        }
    }

    /// Record point `index` at `p` in the strata bits and the neighbour grid.
    fn mark(&mut self, p: [u32; 2], index: u32) {
        self.mark_strata(p);
        if self.variant == Variant::Pmj02Bn {
            self.mark_grid(p, index);
        }
    }

    /// Place point `index` in one of `cells` (cells of the sub-quadrant grid): pmj02
    /// uses the first; pmj02bn spreads its candidates over all of them.
    fn place(&mut self, index: u32, cells: &[[u32; 2]]) -> Result<[u32; 2], PmjError> {
        if self.variant == Variant::Pmj02Bn {
            return self.place_blue(index, cells);
        }
        let m = self.level;
        for &cell in cells {
            let Some(strata) = self.pick_strata(cell) else {
                continue;
            };
            // The stratum in the top `m` bits, uniform random bits below (`x`'s first).
            let p = strata.map(|s| within(s, m, self.rng.next_u32()));
            self.mark(p, index);
            return Ok(p);
        }
        Err(PmjError::NoValidStratum { index })
    }

    fn step(&mut self) -> Result<[u32; 2], PmjError> {
        let j = self.next;
        if j == 0 {
            let p = [self.rng.next_u32(), self.rng.next_u32()];
            self.subdivide(0);
            return Ok(p);
        }
        // n: the largest power of four <= j.
        let log_n = (31 - j.leading_zeros()) & !1;
        let n = 1u32 << log_n;
        let g = log_n / 2 + 1;
        let cell_of = |p: [u32; 2]| p.map(|v| top(v, g));
        let i = j & (n - 1);
        match j >> log_n {
            1 => {
                if i == 0 {
                    self.subdivide(log_n + 1);
                }
                let src = shuffle_index(i, log_n, hash32_pair(self.shuffle_key, 2 * log_n));
                let [cx, cy] = cell_of(self.point(src));
                self.place(j, &[[cx ^ 1, cy ^ 1]])
            }
            quarter => {
                if j == 2 * n {
                    self.subdivide(log_n + 2);
                }
                // The first n of a block-preserving shuffle of the 2n points: one per
                // cell of the sqrt(n) grid.
                let key = hash32_pair(self.shuffle_key, 2 * log_n + 1);
                let [cx, cy] = cell_of(self.point(shuffle_index(i, log_n + 1, key)));
                // The cell of the sqrt(n) grid holding this point has two empty
                // sub-quadrants, (cx^1, cy) and (cx, cy^1). pmj02 puts point 2n+i in
                // the first and 3n+i in the second (Helmer's balanced "swap x"
                // choice); pmj02bn lets its candidates decide for 2n+i and gives 3n+i
                // whichever is left.
                let (sx, sy) = ([cx ^ 1, cy], [cx, cy ^ 1]);
                match (quarter, self.variant) {
                    (2, Variant::Pmj02) => self.place(j, &[sx]),
                    (2, Variant::Pmj02Bn) => self.place(j, &[sx, sy]),
                    (_, Variant::Pmj02) => self.place(j, &[sy]),
                    (_, Variant::Pmj02Bn) => {
                        if self.grid_cell_empty(sx) {
                            self.place(j, &[sx])
                        } else {
                            self.place(j, &[sy])
                        }
                    }
                }
            }
        }
    }
}

impl Iterator for Pmj02Iter<'_> {
    type Item = [u32; 2];

    fn next(&mut self) -> Option<[u32; 2]> {
        if self.next >= self.count || self.error.is_some() {
            return None;
        }
        match self.step() {
            Ok(p) => {
                if let Some(slot) = self.out.get_mut(self.next as usize) {
                    *slot = p;
                }
                self.next += 1;
                Some(p)
            }
            Err(e) => {
                self.error = Some(e);
                None
            }
        }
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = (self.count - self.next) as usize;
        (0, Some(left))
    }
}

/// Squared toroidal distance between two points in 0.32 fixed point (units `2^-64`).
#[inline]
#[must_use]
pub fn toroidal_d2(a: [u32; 2], b: [u32; 2]) -> u64 {
    let axis = |p: u32, q: u32| {
        // The wrapped difference read as signed is the shorter way round the circle.
        let d = u64::from((p.wrapping_sub(q) as i32).unsigned_abs());
        d * d
    };
    axis(a[0], b[0]) + axis(a[1], b[1])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn toroidal_distance_takes_the_short_way() {
        assert_eq!(toroidal_d2([0, 0], [u32::MAX, 0]), 1);
        assert_eq!(toroidal_d2([1 << 31, 0], [0, 0]), 1 << 62);
        assert_eq!(toroidal_d2([10, 20], [13, 16]), 25);
    }

    #[test]
    fn unsupported_counts_and_short_scratch_are_errors() {
        let mut scratch = [0u32; 64];
        for n in [0usize, 3, 6, 12] {
            let mut out = [[0u32; 2]; 12];
            assert_eq!(
                points_into(&mut out[..n], &mut scratch, Variant::Pmj02, 1),
                Err(PmjError::UnsupportedCount(n))
            );
        }
        let mut out = [[0u32; 2]; 16];
        let needed = scratch_words(16, Variant::Pmj02Bn);
        assert_eq!(
            points_into(&mut out, &mut scratch[..needed - 1], Variant::Pmj02Bn, 1),
            Err(PmjError::Length(LengthError {
                needed,
                given: needed - 1
            }))
        );
        assert_eq!(scratch_words(3, Variant::Pmj02), 0);
        assert_eq!(scratch_words(1 << 16, Variant::Pmj02), 34_816);
        assert_eq!(scratch_words(1 << 16, Variant::Pmj02Bn), 100_352);
        assert_eq!(scratch_words(1 << 17, Variant::Pmj02Bn), 0);
    }
}
