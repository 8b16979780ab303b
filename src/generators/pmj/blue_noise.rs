//! pmj02bn's candidate search: [`BLUE_NOISE_CANDIDATES`] candidates per point, a
//! rank-1 lattice in the box that the (forced) strata leave, ranked by their distance to
//! the nearest earlier point, capped, all at once on a coarse grid of the box (see the
//! module docs of [`super`]).

use super::neighbours::{MAX_NEIGHBOURS, Neighbours};
use super::strata::within;
use super::{BLUE_NOISE_CANDIDATES, Pmj02Iter, PmjError};

impl Pmj02Iter<'_> {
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
    pub(super) fn place_blue(
        &mut self,
        index: u32,
        cells: &[[u32; 2]],
    ) -> Result<[u32; 2], PmjError> {
        let m = self.level;
        let per_cell = BLUE_NOISE_CANDIDATES / (cells.len() as u32).max(1);
        let cap = cap_d2(m.min(16));
        let mut best: Option<([u32; 2], u64)> = None;
        let mut gathered = Neighbours::new();
        let mut quantized = Quantized::new();
        for &cell in cells {
            let Some(strata) = self.pick_strata(cell) else {
                continue;
            };
            let origin = strata.map(|s| within(s, m, 0));
            let lattice = Lattice::new([self.rng.next_u32(), self.rng.next_u32()], per_cell);
            // First only the points that can come within the cap (plus the coarse
            // grid's error) of the box; if the coarse grid does not cover those, the
            // full gather, so that the exact path sees what it always saw. One case can
            // pick differently from the unpruned search: no earlier point within the
            // prune radius (every candidate at the cap: the centre wins) where the full
            // gather would have failed and the uncapped exact path decided. No hashed
            // point set has such a box (`pmj_timing -- --hash`); falling back to the full
            // gather on an empty pruned set would rule it out, at 44% more instructions
            // at 4,096 points (callgrind), since empty sets are common.
            let prune = prune_d2(m);
            let mut found = self.neighbours(origin, m, &mut gathered, prune);
            let mut coarse = found && gathered.quantize_into(m, &mut quantized);
            if !coarse && prune < u64::MAX {
                found = self.neighbours(origin, m, &mut gathered, u64::MAX);
                coarse = found && gathered.quantize_into(m, &mut quantized);
            }
            let near = found.then_some(&gathered);
            let (off, d2) = match near {
                Some(near) if coarse => {
                    let off = lattice.offset(quantized.farthest(&lattice, per_cell, m), m);
                    // The exact distance of the winner, to compare the two cells.
                    (off, near.nearest_d2(off, 0))
                }
                _ => self.best_exact(&lattice, per_cell, origin, near),
            };
            // Capped as the candidates were: a tie at the cap keeps the first cell.
            let d2 = d2.min(cap);
            if best.is_none_or(|(_, b)| d2 > b) {
                best = Some((at_offset(origin, off), d2));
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
                None => self.nearest_d2(at_offset(origin, off), best.1),
            };
            if k == 0 || d2 > best.1 {
                best = (off, d2);
            }
        }
        best
    }
}

/// The box point at offset `off` from `origin`, round the torus.
#[inline]
const fn at_offset(origin: [u32; 2], off: [u32; 2]) -> [u32; 2] {
    [
        origin[0].wrapping_add(off[0]),
        origin[1].wrapping_add(off[1]),
    ]
}

impl Neighbours {
    /// The points in the coarse units of [`Quantized`] for a box of side `2^(32-m)`,
    /// or `None` if one of them is too far for its invariant.
    #[cfg(test)]
    fn quantized(&self, m: u32) -> Option<Quantized> {
        let mut q = Quantized::new();
        self.quantize_into(m, &mut q).then_some(q)
    }

    /// [`Self::quantized`] into `q` (reused across boxes: no copies of its array);
    /// `false`, with `q` unspecified, if a point is too far for the invariant.
    fn quantize_into(&self, m: u32, q: &mut Quantized) -> bool {
        let Some(shift) = 32u32.checked_sub(m + QUANT_BITS) else {
            return false;
        };
        let limit = (1i64 << (m + QUANT_BITS - 1).min(14)) - (1 << QUANT_BITS);
        q.len = 0;
        for ((rel, _), slot) in self.items.iter().take(self.len).zip(q.items.iter_mut()) {
            // The signed short-way offset, floored to the unit.
            let [x, y] = rel.map(|r| i64::from(r as i32) >> shift);
            if x.abs() > limit || y.abs() > limit {
                return false;
            }
            *slot = [x as i32, y as i32];
            q.len += 1;
        }
        true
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
    const fn new() -> Self {
        Self {
            items: [[0; 2]; MAX_NEIGHBOURS],
            len: 0,
        }
    }

    /// Index of the candidate, of the first `count`, whose coarse distance to its
    /// nearest neighbour, capped at [`cap_d2`]`(m)`, is largest; among several at the
    /// cap the one nearest the box's centre, else the first.
    fn farthest(&self, lattice: &Lattice, count: u32, m: u32) -> u32 {
        // Fixed lane counts, so that every loop below is whole vectors: the two counts
        // that `place_blue` uses (100 for one cell, 50 each for two), else 100 lanes
        // with the ones past `count` left out of the pick.
        const FULL: usize = BLUE_NOISE_CANDIDATES as usize;
        match count {
            BLUE_NOISE_CANDIDATES => self.farthest_in::<FULL>(lattice, FULL, m),
            c if c == BLUE_NOISE_CANDIDATES / 2 => {
                self.farthest_in::<{ FULL / 2 }>(lattice, FULL / 2, m)
            }
            c => self.farthest_in::<FULL>(lattice, (c as usize).min(FULL), m),
        }
    }

    /// [`Self::farthest`] on `L` lanes, of which the first `n` are candidates.
    fn farthest_in<const L: usize>(&self, lattice: &Lattice, n: usize, m: u32) -> u32 {
        // Coarse coordinates of candidate `k`: `Lattice::fraction(k)` in units of
        // `2^-QUANT_BITS` of the box (the same wrapping sums, by lane index rather than
        // by running sums, so that they vectorize).
        let mut xs = [0i16; L];
        let mut ys = [0i16; L];
        let [sx, sy] = lattice.shift;
        for (k, (x, y)) in (0u32..).zip(xs.iter_mut().zip(ys.iter_mut())) {
            *x = (sx.wrapping_add(k.wrapping_mul(lattice.step)) >> (32 - QUANT_BITS)) as i16;
            *y = (sy.wrapping_add(k.wrapping_mul(GOLDEN_STEP)) >> (32 - QUANT_BITS)) as i16;
        }
        // In range by the invariant: |q| <= 2^14, so `x - q` fits an `i16` and its
        // square an `i32`.
        let coarse = |x: i16, y: i16, [qx, qy]: [i32; 2]| {
            let dx = i32::from(x.wrapping_sub(qx as i16));
            let dy = i32::from(y.wrapping_sub(qy as i16));
            dx * dx + dy * dy
        };
        let mut d2 = [i32::MAX; L];
        for &q in self.items.iter().take(self.len) {
            for ((d, &x), &y) in d2.iter_mut().zip(&xs).zip(&ys) {
                *d = (*d).min(coarse(x, y, q));
            }
        }
        // [`cap_d2`] in coarse units: `2^(60 - m)` over the unit squared,
        // `2^(2·(32 - m - QUANT_BITS))`, is `2^(m + 2·QUANT_BITS - 4)`, exact, and at
        // most 2^22 for m <= 16.
        let cap = 1i32 << (m + 2 * QUANT_BITS - 4).min(22);
        // `CENTRE_SPAN` less the squared distance to the box's centre, in doubled
        // coarse units (coordinates `0..2^QUANT_BITS`, the centre `2^QUANT_BITS - 1`
        // doubled): at least `2^11 - 2·31² = 126`, so positive.
        const CENTRE_SPAN: i16 = 1 << 11;
        let mid = (1i16 << QUANT_BITS) - 1;
        let mut near_centre = [0i16; L];
        for ((nc, &x), &y) in near_centre.iter_mut().zip(&xs).zip(&ys) {
            let (cx, cy) = (2 * x - mid, 2 * y - mid);
            *nc = CENTRE_SPAN - (cx * cx + cy * cy);
        }
        // One key per candidate, branch-free: below the cap the coarse distance; at or
        // over it `cap + near_centre` (`near_centre` in `1..=CENTRE_SPAN`). So every
        // capped key is above every uncapped one, the capped ones rank by nearness to
        // the centre, and the first maximum is the pick (tested against a plain scan).
        // At most `2^22 + 2^11`: no overflow. Lanes past `n` get -1 and are never
        // picked.
        for (d, &nc) in d2.iter_mut().zip(&near_centre) {
            *d = if *d >= cap { cap + i32::from(nc) } else { *d };
        }
        for d in d2.iter_mut().skip(n) {
            *d = -1;
        }
        let max = d2.iter().copied().max().unwrap_or(0);
        d2.iter().position(|&d| d == max).unwrap_or(0) as u32
    }
}

/// The squared distance beyond which an earlier point cannot change the capped search
/// of a box at level `m`: the cap's radius (rounded up to `2^(30 - floor(m/2))`) plus
/// two coarse units (a coarse distance is within `sqrt(2)` units of the exact one), so a
/// point that far from every point of the box is at or over the cap for every
/// candidate, coarse or exact. `u64::MAX` (no pruning) outside `8..=14`: below, the
/// boxes are large and few; at 65,536 points the coarse grid's range is only a few
/// cells, and pruning could let a box take the coarse path where the full gather took
/// the exact one.
const fn prune_d2(m: u32) -> u64 {
    if m < 8 || m > 14 {
        return u64::MAX;
    }
    let radius = 1u64 << (30 - m / 2);
    let r = radius + 2 * (1 << (32 - m - QUANT_BITS));
    r * r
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
/// standard errors (`docs/BENCHMARKS.md`, "pmj02bn: blue noise, 100 candidates and a
/// capped score"). The exact path of the first doublings ([`Pmj02Iter::best_exact`]) is
/// not capped: centring those first few points raised the 4,096-point distance further
/// but cost about as much at 1,024.
const fn cap_d2(m: u32) -> u64 {
    1 << (60 - m)
}

#[cfg(test)]
mod tests {
    use super::super::{Variant, scratch_words, toroidal_d2};
    use super::*;
    use crate::generators::random::Pcg32;

    /// Squared toroidal distance from `p` to the nearest of `points`, plainly.
    fn brute_nearest(points: &[[u32; 2]], p: [u32; 2]) -> u64 {
        points.iter().map(|&q| toroidal_d2(p, q)).min().unwrap()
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
        let (mut coarse_cases, mut fallbacks, mut pruned_cases) = (0, 0, 0);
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
            if !it.neighbours(origin, m, &mut near, u64::MAX) {
                fallbacks += 1;
                continue;
            }
            let points = it.points();
            let abs = |off: [u32; 2]| at_offset(origin, off);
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
                // The pruned gather of `place_blue` gives the same pick, and the same
                // capped exact distance of the winner, as the full one.
                let mut pruned = Neighbours::new();
                if it.neighbours(origin, m, &mut pruned, prune_d2(m))
                    && let Some(p) = pruned.quantized(m)
                {
                    pruned_cases += 1;
                    let k = q.farthest(&lattice, BLUE_NOISE_CANDIDATES, m);
                    assert_eq!(p.farthest(&lattice, BLUE_NOISE_CANDIDATES, m), k);
                    let off = lattice.offset(k, m);
                    let capped = |n: &Neighbours| n.nearest_d2(off, 0).min(cap_d2(m));
                    assert_eq!(capped(&pruned), capped(&near), "after point {j}");
                    assert!(pruned.len <= near.len);
                }
            }
        }
        assert!(pruned_cases > 500, "{pruned_cases} pruned cases");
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
}
