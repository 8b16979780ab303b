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
//!    box than that bound (on average one point survives at 4,096 points);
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

use super::random::{Pcg32, hash32, hash32_pair};
use crate::LengthError;

/// The largest supported point count.
pub const MAX_COUNT: usize = 1 << 16;

/// How many candidates pmj02bn tries for every point (as the reference implementation,
/// Helmer's pmj-cpp; the paper's typical value is 10).
pub const BLUE_NOISE_CANDIDATES: u32 = 100;

/// Largest number of valid strata along one axis for a point: `2^(16/2)` at 65,536
/// points (the sub-quadrant spans `2^(m/2)` strata of the finest resolution).
const MAX_VALID_STRATA: usize = 256;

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

/// Words of occupied-strata bits for a doubling that ends at `2^m` points: `m + 1`
/// interval shapes of `2^m` cells each, one bit per cell.
const fn strata_words(m: u32) -> usize {
    (((m as usize) + 1) << m).div_ceil(32)
}

/// Words of the nearest-neighbour grid (pmj02bn): one word per cell of the largest
/// sub-quadrant grid, `2^ceil(m/2)` cells on a side.
const fn grid_words(m: u32) -> usize {
    1 << (2 * m.div_ceil(2))
}

/// Length of the scratch buffer (in `u32` words) that [`fill`] and [`Pmj02Iter`] need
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
            Variant::Pmj02Bn => 1 << (2 * grid_bits(level)),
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
        let m = self.level;
        for shape in 0..=m {
            set_bit(
                self.scratch,
                stratum_bit(m, shape, top(p[0], m - shape), top(p[1], shape)),
            );
        }
        if self.variant == Variant::Pmj02Bn {
            let g = grid_bits(m);
            let cell = (top(p[1], g) << g) | top(p[0], g);
            if let Some(slot) = self.scratch.get_mut(strata_words(m) + cell as usize) {
                *slot = index + 1;
            }
        }
    }

    fn occupied(&self, shape: u32, col: u32, row: u32) -> bool {
        get_bit(self.scratch, stratum_bit(self.level, shape, col, row))
    }

    /// Valid `x` strata (finest resolution) below interval (`col`, `row`) of `shape`.
    ///
    /// The descent follows a single path while only one child is free (always, in a
    /// complete (0,2) net: see the module docs) and recurses ([`Self::valid_x_all`])
    /// where both are; the list is the same, in the same order, as the plain recursion.
    fn valid_x(&self, mut shape: u32, mut col: u32, mut row: u32, list: &mut StrataList) {
        if self.occupied(shape, col, row) {
            return;
        }
        while shape > 0 {
            let (s, c, r) = (shape - 1, 2 * col, row / 2);
            match (self.occupied(s, c, r), self.occupied(s, c + 1, r)) {
                (false, false) => {
                    self.valid_x_all(s, c, r, list);
                    self.valid_x_all(s, c + 1, r, list);
                    return;
                }
                (false, true) => col = c,
                (true, false) => col = c + 1,
                (true, true) => return,
            }
            (shape, row) = (s, r);
        }
        list.push(col);
    }

    /// The plain recursive form of [`Self::valid_x`].
    fn valid_x_all(&self, shape: u32, col: u32, row: u32, list: &mut StrataList) {
        if self.occupied(shape, col, row) {
            return;
        }
        if shape == 0 {
            list.push(col);
        } else {
            self.valid_x_all(shape - 1, 2 * col, row / 2, list);
            self.valid_x_all(shape - 1, 2 * col + 1, row / 2, list);
        }
    }

    /// Valid `y` strata (finest resolution) below interval (`col`, `row`) of `shape`;
    /// single path and fallback as in [`Self::valid_x`].
    fn valid_y(&self, mut shape: u32, mut col: u32, mut row: u32, list: &mut StrataList) {
        if self.occupied(shape, col, row) {
            return;
        }
        while shape < self.level {
            let (s, c, r) = (shape + 1, col / 2, 2 * row);
            match (self.occupied(s, c, r), self.occupied(s, c, r + 1)) {
                (false, false) => {
                    self.valid_y_all(s, c, r, list);
                    self.valid_y_all(s, c, r + 1, list);
                    return;
                }
                (false, true) => row = r,
                (true, false) => row = r + 1,
                (true, true) => return,
            }
            (shape, col) = (s, c);
        }
        list.push(row);
    }

    /// The plain recursive form of [`Self::valid_y`].
    fn valid_y_all(&self, shape: u32, col: u32, row: u32, list: &mut StrataList) {
        if self.occupied(shape, col, row) {
            return;
        }
        if shape == self.level {
            list.push(row);
        } else {
            self.valid_y_all(shape + 1, col / 2, 2 * row, list);
            self.valid_y_all(shape + 1, col / 2, 2 * row + 1, list);
        }
    }

    /// The only valid `x` stratum below interval (`col`, `row`) of `shape` when the
    /// descent never finds both children free: `Ok(None)` if there is none, `Err(())`
    /// where it would branch (then [`Self::valid_x`] lists them).
    fn single_x(&self, mut shape: u32, mut col: u32, mut row: u32) -> Result<Option<u32>, ()> {
        if self.occupied(shape, col, row) {
            return Ok(None);
        }
        while shape > 0 {
            let (s, c, r) = (shape - 1, 2 * col, row / 2);
            match (self.occupied(s, c, r), self.occupied(s, c + 1, r)) {
                (false, false) => return Err(()),
                (false, true) => col = c,
                (true, false) => col = c + 1,
                (true, true) => return Ok(None),
            }
            (shape, row) = (s, r);
        }
        Ok(Some(col))
    }

    /// As [`Self::single_x`] for the `y` strata.
    fn single_y(&self, mut shape: u32, mut col: u32, mut row: u32) -> Result<Option<u32>, ()> {
        if self.occupied(shape, col, row) {
            return Ok(None);
        }
        while shape < self.level {
            let (s, c, r) = (shape + 1, col / 2, 2 * row);
            match (self.occupied(s, c, r), self.occupied(s, c, r + 1)) {
                (false, false) => return Err(()),
                (false, true) => row = r,
                (true, false) => row = r + 1,
                (true, true) => return Ok(None),
            }
            (shape, col) = (s, c);
        }
        Ok(Some(row))
    }

    /// A uniformly drawn pair of valid `x` and `y` strata of sub-quadrant cell
    /// (`cx`, `cy`), or `None` if either axis has none. When both are single (always,
    /// in a complete (0,2) net) no lists are built; the random draws are the same as
    /// drawing from one-element lists, so the points do not depend on the path.
    fn pick_strata(&mut self, cx: u32, cy: u32) -> Option<(u32, u32)> {
        let m = self.level;
        let single = if m.is_multiple_of(2) {
            (self.single_x(m / 2, cx, cy), self.single_y(m / 2, cx, cy))
        } else {
            (
                self.single_x((m - 1) / 2, cx, cy / 2),
                self.single_y(m.div_ceil(2), cx / 2, cy),
            )
        };
        if let (Ok(x), Ok(y)) = single {
            let (x, y) = (x?, y?);
            let _ = (self.rng.next_below(1), self.rng.next_below(1));
            return Some((x, y));
        }
        let mut xs = StrataList::new();
        let mut ys = StrataList::new();
        self.valid_strata(cx, cy, &mut xs, &mut ys);
        if xs.len == 0 || ys.len == 0 {
            return None;
        }
        Some((
            xs.get(self.rng.next_below(xs.len)),
            ys.get(self.rng.next_below(ys.len)),
        ))
    }

    /// The valid `x` and `y` strata (finest resolution) of sub-quadrant cell (`cx`, `cy`).
    fn valid_strata(&self, cx: u32, cy: u32, xs: &mut StrataList, ys: &mut StrataList) {
        let m = self.level;
        if m.is_multiple_of(2) {
            self.valid_x(m / 2, cx, cy, xs);
            self.valid_y(m / 2, cx, cy, ys);
        } else {
            self.valid_x((m - 1) / 2, cx, cy / 2, xs);
            self.valid_y(m.div_ceil(2), cx / 2, cy, ys);
        }
    }

    /// Place point `index` in one of `cells` (cells of the sub-quadrant grid): pmj02
    /// uses the first; pmj02bn spreads its candidates over all of them.
    fn place(&mut self, index: u32, cells: &[(u32, u32)]) -> Result<[u32; 2], PmjError> {
        if self.variant == Variant::Pmj02Bn {
            return self.place_blue(index, cells);
        }
        let m = self.level;
        for &(cx, cy) in cells {
            let Some((sx, sy)) = self.pick_strata(cx, cy) else {
                continue;
            };
            // The stratum in the top `m` bits, uniform random bits below.
            let p = [
                within(sx, m, self.rng.next_u32()),
                within(sy, m, self.rng.next_u32()),
            ];
            self.mark(p, index);
            return Ok(p);
        }
        Err(PmjError::NoValidStratum { index })
    }

    /// pmj02bn: [`BLUE_NOISE_CANDIDATES`] candidates, split evenly over `cells`, and the
    /// one farthest from its nearest earlier point wins.
    ///
    /// In each cell one pair of valid strata is drawn (in a (0,2) net it is the only
    /// pair), which fixes a box of `2^-m × 2^-m`. The candidates are a rank-1 lattice
    /// ([`Lattice`]: `k / c`, `k·φ`) in that box under a random toroidal shift, so they
    /// cover the box evenly; the shift's bits also fill the bits below the pattern. The
    /// earlier points that can be nearest to some point of the box are gathered once
    /// per cell ([`Self::neighbours`]); the candidates are then ranked by coarse
    /// distances all at once ([`Quantized::farthest`]), or, where the coarse grid does
    /// not apply, by exact distances ([`Self::best_exact`]). Between two cells the
    /// winners' exact distances decide.
    fn place_blue(&mut self, index: u32, cells: &[(u32, u32)]) -> Result<[u32; 2], PmjError> {
        let m = self.level;
        let per_cell = BLUE_NOISE_CANDIDATES / (cells.len() as u32).max(1);
        let cap = cap_d2(m.min(16));
        let mut best: Option<([u32; 2], u64)> = None;
        let mut gathered = Neighbours::new();
        for &(cx, cy) in cells {
            let Some((sx, sy)) = self.pick_strata(cx, cy) else {
                continue;
            };
            let origin = [within(sx, m, 0), within(sy, m, 0)];
            let lattice = Lattice::new([self.rng.next_u32(), self.rng.next_u32()], per_cell);
            let near = self
                .neighbours(origin, m, &mut gathered)
                .then_some(&gathered);
            let (off, d2) = match near.and_then(|n| n.quantized(m)) {
                Some(q) => {
                    let off = lattice.offset(q.farthest(&lattice, per_cell, m), m);
                    // The exact distance of the winner, to compare the two cells.
                    (off, near.map_or(0, |n| n.nearest_d2(off, 0)))
                }
                None => self.best_exact(&lattice, per_cell, origin, near),
            };
            // Capped as the candidates were: a tie at the cap keeps the first cell.
            let d2 = d2.min(cap);
            if best.is_none_or(|(_, b)| d2 > b) {
                best = Some((
                    [
                        origin[0].wrapping_add(off[0]),
                        origin[1].wrapping_add(off[1]),
                    ],
                    d2,
                ));
            }
        }
        let (p, _) = best.ok_or(PmjError::NoValidStratum { index })?;
        self.mark(p, index);
        Ok(p)
    }

    /// The candidate of `lattice` farthest from its nearest neighbour, by exact
    /// distances ([`Neighbours::nearest_d2`], or the grid when `near` is `None`): the
    /// path for boxes that [`Neighbours::quantized`] does not cover (the first few
    /// doublings). Returns the offset and its squared distance.
    fn best_exact(
        &self,
        lattice: &Lattice,
        count: u32,
        origin: [u32; 2],
        near: Option<&Neighbours>,
    ) -> ([u32; 2], u64) {
        let m = self.level;
        let mut best = ([0, 0], 0u64);
        for k in 0..count {
            let off = lattice.offset(k, m);
            let d2 = match near {
                Some(near) => near.nearest_d2(off, best.1),
                None => self.nearest_d2(
                    [
                        origin[0].wrapping_add(off[0]),
                        origin[1].wrapping_add(off[1]),
                    ],
                    best.1,
                ),
            };
            if k == 0 || d2 > best.1 {
                best = (off, d2);
            }
        }
        best
    }

    /// The earlier points that can be the nearest neighbour of some point of the box
    /// `[origin, origin + 2^(32-m))²` (toroidal), relative to `origin`, into `near`;
    /// `false` if more than [`Neighbours`] holds (the caller then searches the grid per
    /// candidate).
    ///
    /// Rings of grid cells are visited outwards from the box's cell. Every gathered
    /// point `q` gives an upper bound on the nearest distance of *every* box point (its
    /// distance to the farthest corner of the box); the search stops once the next
    /// ring is at least that far (`r` cells plus the box's margin inside its cell), and
    /// a point whose distance to the box exceeds the bound is dropped: it is never the
    /// nearest.
    fn neighbours(&self, origin: [u32; 2], m: u32, near: &mut Neighbours) -> bool {
        let g = grid_bits(m);
        let dim = 1u32 << g;
        let mask = dim - 1;
        let cell = 1u64 << (32 - g);
        let side = 1u64 << (32 - m);
        let base = strata_words(m);
        let (cx, cy) = (top(origin[0], g), top(origin[1], g));
        near.len = 0;
        near.overflow = false;
        // The box's smallest distance to an edge of its cell (the box lies inside it).
        let margin = origin
            .iter()
            .map(|&o| {
                let before = u64::from(o) & (cell - 1);
                before.min(cell.saturating_sub(before + side))
            })
            .min()
            .unwrap_or(0);
        let mut bound = u64::MAX;
        // Rings 0..=dim/2 reach every cell of the torus. Ring r: the rows -r and r in
        // full, the sides only in the rows between (offsets as wrapping u32).
        for r in 0..=dim / 2 {
            for row in 0..=2 * r {
                let dy = row.wrapping_sub(r);
                let y = cy.wrapping_add(dy) & mask;
                let step = if row == 0 || row == 2 * r { 1 } else { 2 * r };
                let mut col = 0;
                while col <= 2 * r {
                    let x = cx.wrapping_add(col.wrapping_sub(r)) & mask;
                    col += step;
                    // Without a branch on the (unpredictable) occupancy: an empty cell
                    // reads point 0 and is then neither a bound nor kept.
                    let slot = self.scratch.get(base + ((y << g) | x) as usize);
                    let slot = slot.copied().unwrap_or(0);
                    let q = self.point(slot.saturating_sub(1));
                    let rel = [q[0].wrapping_sub(origin[0]), q[1].wrapping_sub(origin[1])];
                    let (lo, hi) = box_d2_range(rel, side);
                    let occupied = slot != 0;
                    bound = bound.min(if occupied { hi } else { u64::MAX });
                    near.push_if(occupied & (lo <= bound), rel, lo, bound);
                }
            }
            // Every unvisited point lies in ring r+1 or beyond: r cells away from the
            // box's cell, plus the box's margin inside its cell.
            let reach = u64::from(r) * cell + margin;
            if bound <= reach.saturating_mul(reach) {
                break;
            }
        }
        near.retain_within(bound);
        !near.overflow
    }

    /// Whether cell (`cx`, `cy`) of the neighbour grid is empty (pmj02bn only).
    fn grid_cell_empty(&self, cx: u32, cy: u32) -> bool {
        let g = grid_bits(self.level);
        let slot = strata_words(self.level) + ((cy << g) | cx) as usize;
        self.scratch.get(slot).is_none_or(|&i| i == 0)
    }

    /// Squared toroidal distance from `p` to the nearest point in the grid, or any value
    /// `<= give_up` once a point that close is found (`give_up = 0`: always exact).
    fn nearest_d2(&self, p: [u32; 2], give_up: u64) -> u64 {
        let g = grid_bits(self.level);
        let dim = 1u32 << g;
        let cell = 1u64 << (32 - g);
        let base = strata_words(self.level);
        let (cx, cy) = (top(p[0], g), top(p[1], g));
        let mut best = u64::MAX;
        // Rings 0..=dim/2 reach every cell of the torus.
        for r in 0..=dim / 2 {
            let mut visit = |dx: u32, dy: u32| {
                let x = cx.wrapping_add(dx) & (dim - 1);
                let y = cy.wrapping_add(dy) & (dim - 1);
                let slot = self.scratch.get(base + ((y << g) | x) as usize).copied();
                if let Some(i) = slot.filter(|&i| i != 0) {
                    best = best.min(toroidal_d2(p, self.point(i - 1)));
                }
            };
            if r == 0 {
                visit(0, 0);
            } else {
                // Offsets -r..=r as wrapping u32; top and bottom rows, then the sides.
                for k in 0..=2 * r {
                    let d = k.wrapping_sub(r);
                    visit(d, r.wrapping_neg());
                    visit(d, r);
                }
                for k in 1..2 * r {
                    let d = k.wrapping_sub(r);
                    visit(r.wrapping_neg(), d);
                    visit(r, d);
                }
            }
            // Every unvisited point lies in ring r+1 or beyond, at least r cells away.
            let reach = u64::from(r) * cell;
            if best <= reach.saturating_mul(reach) || best <= give_up {
                break;
            }
        }
        best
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
        let cell_of = |p: [u32; 2]| (top(p[0], g), top(p[1], g));
        let i = j & (n - 1);
        match j >> log_n {
            1 => {
                if i == 0 {
                    self.subdivide(log_n + 1);
                }
                let src = shuffle_index(i, log_n, hash32_pair(self.shuffle_key, 2 * log_n));
                let (cx, cy) = cell_of(self.point(src));
                self.place(j, &[(cx ^ 1, cy ^ 1)])
            }
            quarter => {
                if j == 2 * n {
                    self.subdivide(log_n + 2);
                }
                // The first n of a block-preserving shuffle of the 2n points: one per
                // cell of the sqrt(n) grid.
                let key = hash32_pair(self.shuffle_key, 2 * log_n + 1);
                let (cx, cy) = cell_of(self.point(shuffle_index(i, log_n + 1, key)));
                // The cell of the sqrt(n) grid holding this point has two empty
                // sub-quadrants, (cx^1, cy) and (cx, cy^1). pmj02 puts point 2n+i in
                // the first and 3n+i in the second (Helmer's balanced "swap x"
                // choice); pmj02bn lets its candidates decide for 2n+i and gives 3n+i
                // whichever is left.
                let (sx, sy) = ((cx ^ 1, cy), (cx, cy ^ 1));
                match (quarter, self.variant) {
                    (2, Variant::Pmj02) => self.place(j, &[sx]),
                    (2, Variant::Pmj02Bn) => self.place(j, &[sx, sy]),
                    (_, Variant::Pmj02) => self.place(j, &[sy]),
                    (_, Variant::Pmj02Bn) => {
                        if self.grid_cell_empty(sx.0, sx.1) {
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

/// A short list of strata indices on the stack (at most [`MAX_VALID_STRATA`]).
struct StrataList {
    items: [u16; MAX_VALID_STRATA],
    len: u32,
}

impl StrataList {
    const fn new() -> Self {
        Self {
            items: [0; MAX_VALID_STRATA],
            len: 0,
        }
    }

    fn push(&mut self, v: u32) {
        // The sub-quadrant spans at most 256 finest strata, each below 2^16.
        if let Some(slot) = self.items.get_mut(self.len as usize) {
            *slot = v as u16;
            self.len += 1;
        }
    }

    fn get(&self, i: u32) -> u32 {
        self.items.get(i as usize).copied().map_or(0, u32::from)
    }
}

/// Room for the neighbour candidates of one box (pmj02bn). A (0,2) net leaves a few
/// (typically 1 to 4) after pruning; more than this falls back to the grid search.
const MAX_NEIGHBOURS: usize = 32;

/// Earlier points near one candidate box: offsets from the box's origin, each with a
/// lower bound on its squared distance to the box.
struct Neighbours {
    items: [([u32; 2], u64); MAX_NEIGHBOURS],
    len: usize,
    overflow: bool,
}

impl Neighbours {
    const fn new() -> Self {
        Self {
            items: [([0; 2], 0); MAX_NEIGHBOURS],
            len: 0,
            overflow: false,
        }
    }

    /// Add a point if `keep`; when full, first drop those farther than `bound` from
    /// the box. (The slot is written either way, so the common path has no branch.)
    #[inline]
    fn push_if(&mut self, keep: bool, rel: [u32; 2], lo: u64, bound: u64) {
        if self.len >= MAX_NEIGHBOURS {
            self.retain_within(bound);
        }
        if let Some(slot) = self.items.get_mut(self.len) {
            *slot = (rel, lo);
            self.len += usize::from(keep);
        } else {
            self.overflow |= keep;
        }
    }

    /// Keep only the points whose distance to the box can be `<= bound`, nearest first
    /// (so that [`Neighbours::nearest_d2`] can give up early more often).
    fn retain_within(&mut self, bound: u64) {
        let mut kept: usize = 0;
        for i in 0..self.len {
            let Some(&item) = self.items.get(i) else {
                break;
            };
            if item.1 > bound {
                continue;
            }
            // Insertion by the lower bound into items[..kept] (kept <= i).
            let mut j = kept;
            while let Some(&prev) = j.checked_sub(1).and_then(|k| self.items.get(k)) {
                if prev.1 <= item.1 {
                    break;
                }
                if let Some(slot) = self.items.get_mut(j) {
                    *slot = prev;
                }
                j -= 1;
            }
            if let Some(slot) = self.items.get_mut(j) {
                *slot = item;
            }
            kept += 1;
        }
        self.len = kept;
    }

    /// The points in the coarse units of [`Quantized`] for a box of side `2^(32-m)`,
    /// or `None` if one of them is too far for its invariant.
    fn quantized(&self, m: u32) -> Option<Quantized> {
        let shift = 32u32.checked_sub(m + QUANT_BITS)?;
        let limit = (1i64 << (m + QUANT_BITS - 1).min(14)) - (1 << QUANT_BITS);
        let mut q = Quantized {
            items: [[0; 2]; MAX_NEIGHBOURS],
            len: 0,
        };
        for ((rel, _), slot) in self.items.iter().take(self.len).zip(q.items.iter_mut()) {
            // The signed short-way offset, floored to the unit.
            let [x, y] = rel.map(|r| i64::from(r as i32) >> shift);
            if x.abs() > limit || y.abs() > limit {
                return None;
            }
            *slot = [x as i32, y as i32];
            q.len += 1;
        }
        Some(q)
    }

    /// Squared toroidal distance from the box point at offset `off` to the nearest
    /// gathered point, or any value `<= give_up` once one that close is found. Equal
    /// to [`toroidal_d2`] of the absolute points: the origin cancels in the wrapped
    /// differences.
    #[inline]
    fn nearest_d2(&self, off: [u32; 2], give_up: u64) -> u64 {
        let mut best = u64::MAX;
        for (rel, _) in self.items.iter().take(self.len) {
            best = best.min(toroidal_d2(off, *rel));
            if best <= give_up {
                break;
            }
        }
        best
    }
}

/// Bits of the coarse position of a candidate inside its box, per axis, for
/// [`Quantized`]: a `32 × 32` grid of the box.
const QUANT_BITS: u32 = 5;

/// The candidates of one box: a rank-1 lattice `(k / c, k·φ)` (the Fibonacci lattice's
/// construction) in 0.32 fractions of the box, under a random toroidal shift.
struct Lattice {
    shift: [u32; 2],
    step: u32,
}

/// `2^32 / φ`: the golden-ratio step, which spreads any number of points evenly.
const GOLDEN_STEP: u32 = 0x9e37_79b9;

impl Lattice {
    fn new(shift: [u32; 2], count: u32) -> Self {
        // 2^32 / count (0 when count is 1, and k is then only 0).
        let step = ((1u64 << 32) / u64::from(count.max(1))) as u32;
        Self { shift, step }
    }

    /// Candidate `k` as 0.32 fractions of the box.
    #[inline]
    fn fraction(&self, k: u32) -> [u32; 2] {
        [
            self.shift[0].wrapping_add(k.wrapping_mul(self.step)),
            self.shift[1].wrapping_add(k.wrapping_mul(GOLDEN_STEP)),
        ]
    }

    /// Candidate `k` as an offset inside the box of side `2^(32-m)`.
    #[inline]
    fn offset(&self, k: u32, m: u32) -> [u32; 2] {
        let [x, y] = self.fraction(k);
        [x >> m, y >> m]
    }
}

/// The neighbours of one box in units of `2^-QUANT_BITS` of the box side, small enough
/// that squared distances fit an `i32` and that no wrap round the torus is needed.
///
/// Invariant (checked by [`Neighbours::quantized`]): every coordinate `q` satisfies
/// `|q| + 2^QUANT_BITS <= min(2^(m + QUANT_BITS - 1), 2^14)`. A candidate's coarse
/// coordinate `c` is in `0..2^QUANT_BITS`, so `|c - q|` is at most half the torus
/// (the linear difference is the toroidal one) and below `2^15`, and
/// `(c - q)² + ...` stays below `2^31`. Coarse coordinates are the exact ones rounded
/// down to the unit, so a coarse distance is within `√2` units of the exact one.
struct Quantized {
    items: [[i32; 2]; MAX_NEIGHBOURS],
    len: usize,
}

impl Quantized {
    /// Index of the candidate, of the first `count`, whose coarse distance to its
    /// nearest neighbour, capped at [`cap_d2`]`(m)`, is largest; among several at the
    /// cap the one nearest the box's centre, else the first.
    fn farthest(&self, lattice: &Lattice, count: u32, m: u32) -> u32 {
        const LANES: usize = BLUE_NOISE_CANDIDATES as usize;
        // Interleaved coarse coordinates `x0, y0, x1, y1, ...`: with `i16` lanes the
        // squared distance is one multiply-add of pairs (x86's `pmaddwd`).
        // Only the first `count` lanes are used (50 each when two sub-quadrants share).
        let n = (count as usize).min(LANES);
        let mut c = [0i16; 2 * LANES];
        let c = c.get_mut(..2 * n).unwrap_or_default();
        // `CENTRE_SPAN` less the squared distance to the box's centre, in doubled
        // coarse units (coordinates `0..2^QUANT_BITS`, the centre `2^QUANT_BITS - 1`
        // doubled): at least `2^11 - 2·31² = 126`, so positive.
        const CENTRE_SPAN: i16 = 1 << 11;
        let mid = (1i16 << QUANT_BITS) - 1;
        let mut near_centre = [0i16; LANES];
        let near_centre = near_centre.get_mut(..n).unwrap_or_default();
        // `Lattice::fraction(k)` by running sums (the same values, without multiplies).
        let [mut fx, mut fy] = lattice.fraction(0);
        for (xy, nc) in c.chunks_exact_mut(2).zip(near_centre.iter_mut()) {
            let (x, y) = (fx >> (32 - QUANT_BITS), fy >> (32 - QUANT_BITS));
            xy[0] = x as i16;
            xy[1] = y as i16;
            let (x, y) = (2 * x as i16 - mid, 2 * y as i16 - mid);
            *nc = CENTRE_SPAN - (x * x + y * y);
            fx = fx.wrapping_add(lattice.step);
            fy = fy.wrapping_add(GOLDEN_STEP);
        }
        let mut d2 = [i32::MAX; LANES];
        let d2 = d2.get_mut(..n).unwrap_or_default();
        // In range by the invariant: |q| <= 2^14.
        let coarse = |xy: &[i16], [qx, qy]: [i32; 2]| {
            let dx = i32::from(xy[0].wrapping_sub(qx as i16));
            let dy = i32::from(xy[1].wrapping_sub(qy as i16));
            dx * dx + dy * dy
        };
        let mut near = self.items.iter().take(self.len);
        // The first point sets the distances, the others lower them.
        if let Some(&q) = near.next() {
            for (d, xy) in d2.iter_mut().zip(c.chunks_exact(2)) {
                *d = coarse(xy, q);
            }
        }
        for &q in near {
            for (d, xy) in d2.iter_mut().zip(c.chunks_exact(2)) {
                *d = (*d).min(coarse(xy, q));
            }
        }
        // [`cap_d2`] in coarse units: `2^(60 - m)` over the unit squared,
        // `2^(2·(32 - m - QUANT_BITS))`, is `2^(m + 2·QUANT_BITS - 4)`, exact, and at
        // most 2^22 for m <= 16.
        let cap = 1i32 << (m + 2 * QUANT_BITS - 4).min(22);
        // One key per candidate, branch-free: below the cap the coarse distance; at or
        // over it `cap + near_centre` (`near_centre` in `1..=CENTRE_SPAN`). So every
        // capped key is above every uncapped one, the capped ones rank by nearness to
        // the centre, and the first maximum is the pick (tested against a plain scan).
        // At most `2^22 + 2^11`: no overflow.
        for (d, &nc) in d2.iter_mut().zip(near_centre.iter()) {
            *d = if *d >= cap { cap + i32::from(nc) } else { *d };
        }
        let max = d2.iter().copied().max().unwrap_or(0);
        d2.iter().position(|&d| d == max).unwrap_or(0) as u32
    }
}

/// The cap on a candidate's squared nearest-neighbour distance during the doubling
/// ending at `2^m` points, in units of `2^-64`: a radius of `1 / (4·sqrt(2^m))` of the
/// unit torus, squared `2^-m / 16`, i.e. `2^(60 - m)` (exact; `m <= 16`).
///
/// Uncapped, the best of 100 candidates is wherever the box is farthest from its
/// neighbours, usually an edge or a corner; the later doublings' strata are forced by
/// those positions, and at 4,096 points the closest pair came out closer than in plain
/// pmj02 (0.95x over 256 seeds). Capped, any candidate at least the radius away from
/// every earlier point is as good as any other, and among those the one nearest the
/// box's centre wins ([`Quantized::farthest`]). The radius was chosen from 10/256 to
/// 58/256 (squared) over 256 seeds; 16/256 to 30/256 measure alike within their
/// standard errors (`docs/BENCHMARKS.md`, goal 3). The exact path of the first
/// doublings ([`Pmj02Iter::best_exact`]) is not capped: centring those first few points
/// raised the 4,096-point distance further but cost about as much at 1,024.
const fn cap_d2(m: u32) -> u64 {
    1 << (60 - m)
}

/// Lower and upper bounds on the squared toroidal distance from the point at offset
/// `rel` to the points `[0, side)²` (offsets from the same origin; `side <= 2^31`).
///
/// Per axis, with `u` the signed short-way offset: the linear distance from `u` to the
/// interval ranges over `[near, far]`; the toroidal distance is the shorter of the
/// linear one and the way round (`2^32 -` linear), so it lies in
/// `[min(near, 2^32 - far), min(far, 2^31)]`.
fn box_d2_range(rel: [u32; 2], side: u64) -> (u64, u64) {
    let axis = |r: u32| {
        let u = i64::from(r as i32);
        let last = side as i64 - 1;
        let near = (-u).max(u - last).max(0) as u64;
        let far = u.abs().max((last - u).abs()) as u64;
        let lo = near.min((1u64 << 32).saturating_sub(far));
        let hi = far.min(1 << 31);
        (lo * lo, hi * hi)
    };
    let (x, y) = (axis(rel[0]), axis(rel[1]));
    (x.0 + y.0, x.1 + y.1)
}

/// Side of the neighbour grid, as a power of two, during the doubling ending at `2^m`.
const fn grid_bits(m: u32) -> u32 {
    m.div_ceil(2)
}

/// The top `bits` bits of `v` (0 when `bits` is 0).
#[inline]
const fn top(v: u32, bits: u32) -> u32 {
    ((v as u64) >> (32 - bits)) as u32
}

/// A value whose top `m` bits are `stratum` and whose lower bits come from `noise`.
#[inline]
const fn within(stratum: u32, m: u32, noise: u32) -> u32 {
    if m == 0 {
        noise
    } else {
        (stratum << (32 - m)) | (noise >> m)
    }
}

/// Bit of interval (`col`, `row`) of shape `shape` (`2^(m-shape)` columns, `2^shape`
/// rows) in the strata bitset of level `m`.
#[inline]
const fn stratum_bit(m: u32, shape: u32, col: u32, row: u32) -> usize {
    ((shape as usize) << m) + (((row as usize) << (m - shape)) | col as usize)
}

fn set_bit(words: &mut [u32], bit: usize) {
    if let Some(w) = words.get_mut(bit / 32) {
        *w |= 1 << (bit % 32);
    }
}

fn get_bit(words: &[u32], bit: usize) -> bool {
    words
        .get(bit / 32)
        .is_some_and(|w| w >> (bit % 32) & 1 == 1)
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

/// A bijection of `0..2^bits` that maps aligned blocks of `2^k` indices onto aligned
/// blocks (a hash-driven nested flip of the index bits, most significant first, each
/// flip decided by the bits above it). So the first half of the shuffled order is one
/// half of the original block, which keeps every net property of the visiting order.
fn shuffle_index(i: u32, bits: u32, key: u32) -> u32 {
    let mut out = i;
    for b in 0..bits {
        let above = i >> b >> 1;
        let marker = (above << 5) | b;
        if hash32(hash32_pair(key, marker)) & 1 == 1 {
            out ^= 1 << b;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shuffle_is_a_block_preserving_bijection() {
        for bits in 0..8 {
            let n = 1u32 << bits;
            let mut seen = [false; 256];
            for i in 0..n {
                let s = shuffle_index(i, bits, 1234);
                assert!(s < n);
                assert!(!seen[s as usize]);
                seen[s as usize] = true;
                // Aligned blocks map onto aligned blocks: the bits above b of the image
                // depend only on the bits above b of the index.
                for b in 0..bits {
                    // k: same bits as i above bit b, bits 0..=b flipped.
                    let k = i ^ ((2 << b) - 1);
                    assert_eq!(shuffle_index(k, bits, 1234) >> (b + 1), s >> (b + 1));
                }
            }
        }
    }

    #[test]
    fn grid_search_finds_the_brute_force_nearest_neighbour() {
        const COUNT: usize = 1024;
        let mut out = [[0u32; 2]; COUNT];
        let mut scratch = [0u32; scratch_words(COUNT, Variant::Pmj02Bn)];
        let mut it = Pmj02Iter::new(&mut out, &mut scratch, Variant::Pmj02Bn, 3).unwrap();
        let mut probe = Pcg32::from_seed(99);
        for j in 0..COUNT {
            it.next().unwrap();
            // Point 0 enters the grid with the first doubling, when point 1 is placed.
            if j >= 1 && j % 7 == 1 {
                let q = [probe.next_u32(), probe.next_u32()];
                let slow = it
                    .points()
                    .iter()
                    .map(|&p| toroidal_d2(p, q))
                    .min()
                    .unwrap();
                assert_eq!(it.nearest_d2(q, 0), slow, "after point {j}");
                // Giving up early still reports a distance at or below the bound.
                assert!(it.nearest_d2(q, slow) <= slow);
            }
        }
    }

    /// Squared toroidal distance from `p` to the nearest of `points`, plainly.
    fn brute_nearest(points: &[[u32; 2]], p: [u32; 2]) -> u64 {
        points.iter().map(|&q| toroidal_d2(p, q)).min().unwrap()
    }

    #[test]
    fn box_bounds_hold_for_every_point_of_the_box() {
        let mut rng = Pcg32::from_seed(5);
        for m in 1..=16 {
            let side = 1u64 << (32 - m);
            for t in 0..2000 {
                // Near the box, far from it, and at the extremes of the torus.
                let rel = match t % 4 {
                    0 => [rng.next_u32(), rng.next_u32()],
                    1 => [rng.next_u32() >> (m - 1), rng.next_u32() >> (m - 1)],
                    2 => [(rng.next_u32() >> m).wrapping_neg(), 1u32 << 31],
                    _ => [(side as u32).wrapping_sub(1), 1u32 << 31 | 1],
                };
                let (lo, hi) = box_d2_range(rel, side);
                for _ in 0..8 {
                    let off = [rng.next_u32() >> m, rng.next_u32() >> m];
                    let d2 = toroidal_d2(off, rel);
                    assert!(lo <= d2 && d2 <= hi, "m {m} rel {rel:?} off {off:?}");
                }
                for corner in [[0, 0], [side - 1, side - 1], [0, side - 1], [side - 1, 0]] {
                    let d2 = toroidal_d2([corner[0] as u32, corner[1] as u32], rel);
                    assert!(lo <= d2 && d2 <= hi);
                }
            }
        }
    }

    /// Runs pmj02bn to 4,096 points and, at every 5th point, takes the box of a random
    /// stratum pair at the current level: the gathered neighbours must give the
    /// brute-force nearest distance for points of the box, and the coarse search must
    /// pick a candidate within its stated error of the exact best.
    #[test]
    fn neighbour_gathering_and_the_coarse_search_match_brute_force() {
        const COUNT: usize = 4096;
        let mut out = [[0u32; 2]; COUNT];
        let mut scratch = [0u32; scratch_words(COUNT, Variant::Pmj02Bn)];
        let mut it = Pmj02Iter::new(&mut out, &mut scratch, Variant::Pmj02Bn, 11).unwrap();
        let mut probe = Pcg32::from_seed(17);
        let (mut coarse_cases, mut fallbacks) = (0, 0);
        for j in 0..COUNT {
            it.next().unwrap();
            if j < 1 || j % 5 != 1 {
                continue;
            }
            let m = it.level;
            let origin = [
                within(probe.next_below(1 << m), m, 0),
                within(probe.next_below(1 << m), m, 0),
            ];
            let mut near = Neighbours::new();
            if !it.neighbours(origin, m, &mut near) {
                fallbacks += 1;
                continue;
            }
            let points = it.points();
            let abs = |off: [u32; 2]| {
                [
                    origin[0].wrapping_add(off[0]),
                    origin[1].wrapping_add(off[1]),
                ]
            };
            let lattice = Lattice::new([probe.next_u32(), probe.next_u32()], BLUE_NOISE_CANDIDATES);
            // Every candidate, and the box's corners.
            let last = ((1u64 << (32 - m)) - 1) as u32;
            let corners = [[0, 0], [last, 0], [0, last], [last, last]];
            let offsets = (0..BLUE_NOISE_CANDIDATES).map(|k| lattice.offset(k, m));
            for off in offsets.chain(corners) {
                assert_eq!(
                    near.nearest_d2(off, 0),
                    brute_nearest(points, abs(off)),
                    "after point {j}"
                );
            }
            if let Some(q) = near.quantized(m) {
                coarse_cases += 1;
                // Exact distances, capped as the search caps them.
                let cap = (cap_d2(m) as f64).sqrt();
                let mut exact = [0f64; BLUE_NOISE_CANDIDATES as usize];
                for (k, e) in (0..).zip(exact.iter_mut()) {
                    let d = (brute_nearest(points, abs(lattice.offset(k, m))) as f64).sqrt();
                    *e = d.min(cap);
                }
                let picked = exact[q.farthest(&lattice, BLUE_NOISE_CANDIDATES, m) as usize];
                let best = exact.iter().copied().fold(0.0, f64::max);
                // Each coarse distance is within sqrt(2) units of its exact one.
                let unit = (1u64 << (32 - m - QUANT_BITS)) as f64;
                assert!(
                    picked >= best - 2.0 * 2f64.sqrt() * unit,
                    "after point {j}: {picked} vs {best}"
                );
            }
        }
        // The coarse path is the common one; the grid fallback is rare.
        assert!(coarse_cases > 600, "{coarse_cases} coarse cases");
        assert!(fallbacks < 10, "{fallbacks} fallbacks");
    }

    /// The coarse cap is `cap_d2` in coarse units exactly, and `Quantized::farthest`
    /// picks what a plain scan picks: the largest capped coarse distance, then the
    /// smallest distance to the box's centre, then the first index.
    #[test]
    fn the_capped_coarse_search_matches_a_plain_scan() {
        let mut rng = Pcg32::from_seed(23);
        for m in 1..=16u32 {
            let unit = 1u64 << (32 - m - QUANT_BITS);
            let coarse_cap = 1u64 << (m + 2 * QUANT_BITS - 4);
            assert_eq!(coarse_cap * unit * unit, cap_d2(m));
            let limit = (1i64 << (m + QUANT_BITS - 1).min(14)) - (1 << QUANT_BITS);
            for t in 0..300 {
                let mut q = Quantized {
                    items: [[0; 2]; MAX_NEIGHBOURS],
                    len: 1 + (t % 4),
                };
                // Neighbours near the box (so that some candidates are under the cap
                // and some over), within the invariant's limit.
                let reach = (4 * (coarse_cap as f64).sqrt() as i64).min(limit).max(1);
                for item in q.items.iter_mut().take(q.len) {
                    *item = [0, 1]
                        .map(|_| (i64::from(rng.next_below(2 * reach as u32 + 1)) - reach) as i32);
                }
                let count = [BLUE_NOISE_CANDIDATES, BLUE_NOISE_CANDIDATES / 2][t % 2];
                let lattice = Lattice::new([rng.next_u32(), rng.next_u32()], count);
                let key = |k: u32| {
                    let [fx, fy] = lattice
                        .fraction(k)
                        .map(|f| i64::from(f >> (32 - QUANT_BITS)));
                    let d = q.items[..q.len]
                        .iter()
                        .map(|&[x, y]| (fx - i64::from(x)).pow(2) + (fy - i64::from(y)).pow(2))
                        .min()
                        .unwrap()
                        .min(coarse_cap as i64);
                    let mid = (1i64 << QUANT_BITS) - 1;
                    let centre = (2 * fx - mid).pow(2) + (2 * fy - mid).pow(2);
                    // At the cap the centre decides; below it only the distance.
                    let centre = if d == coarse_cap as i64 { centre } else { 0 };
                    (d, -centre, -i64::from(k))
                };
                let plain = (0..count).max_by_key(|&k| key(k)).unwrap();
                assert_eq!(q.farthest(&lattice, count, m), plain, "m {m} t {t}");
            }
        }
    }

    #[test]
    fn the_single_path_descent_lists_what_the_recursion_lists() {
        for variant in [Variant::Pmj02, Variant::Pmj02Bn] {
            const COUNT: usize = 1024;
            let mut out = [[0u32; 2]; COUNT];
            let mut scratch = [0u32; scratch_words(COUNT, Variant::Pmj02Bn)];
            let mut it = Pmj02Iter::new(&mut out, &mut scratch, variant, 4).unwrap();
            let mut probe = Pcg32::from_seed(8);
            for _ in 0..COUNT {
                it.next().unwrap();
                let m = it.level;
                // Any interval of any shape, occupied or not.
                let shape = probe.next_below(m + 1);
                let col = probe.next_below(1 << (m - shape));
                let row = probe.next_below(1 << shape);
                let (mut a, mut b) = (StrataList::new(), StrataList::new());
                it.valid_x(shape, col, row, &mut a);
                it.valid_x_all(shape, col, row, &mut b);
                assert_eq!(a.items[..a.len as usize], b.items[..b.len as usize]);
                let single = |found: Result<Option<u32>, ()>, list: &StrataList| match found {
                    Ok(Some(v)) => list.len == 1 && list.items[0] == v as u16,
                    Ok(None) => list.len == 0,
                    Err(()) => list.len >= 2,
                };
                assert!(single(it.single_x(shape, col, row), &b));
                let (mut a, mut b) = (StrataList::new(), StrataList::new());
                it.valid_y(shape, col, row, &mut a);
                it.valid_y_all(shape, col, row, &mut b);
                assert_eq!(a.items[..a.len as usize], b.items[..b.len as usize]);
                assert!(single(it.single_y(shape, col, row), &b));
            }
        }
    }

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
