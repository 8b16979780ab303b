//! pmj02bn's neighbour grid: one cell per sub-quadrant of the current doubling holds
//! the index of the point in it (a (0,2) net has at most one per cell), which makes the
//! nearest earlier point of a position, or of a whole box of candidates, a search over
//! a few rings of cells.

use super::strata::{strata_words, top};
use super::{Pmj02Iter, toroidal_d2};

/// Words of the nearest-neighbour grid (pmj02bn): one word per cell of the largest
/// sub-quadrant grid, `2^ceil(m/2)` cells on a side.
pub(super) const fn grid_words(m: u32) -> usize {
    1 << (2 * m.div_ceil(2))
}

/// Side of the neighbour grid, as a power of two, during the doubling ending at `2^m`.
const fn grid_bits(m: u32) -> u32 {
    m.div_ceil(2)
}

impl Pmj02Iter<'_> {
    /// Record point `index` at `p` in the neighbour grid (stored as `index + 1`; 0 is
    /// an empty cell).
    pub(super) fn mark_grid(&mut self, p: [u32; 2], index: u32) {
        let m = self.level;
        let g = grid_bits(m);
        let cell = (top(p[1], g) << g) | top(p[0], g);
        if let Some(slot) = self.scratch.get_mut(strata_words(m) + cell as usize) {
            *slot = index + 1;
        }
    }

    /// The earlier points that can be the nearest neighbour of some point of the box
    /// `[origin, origin + 2^(32-m))²` (toroidal), relative to `origin`, into `near`;
    /// `false` if more than [`Neighbours`] holds (the caller then searches the grid per
    /// candidate). With `within < u64::MAX`, points farther than `within` (squared)
    /// from every point of the box are left out too, and the rings stop there (the
    /// capped search's shortcut: see `place_blue`).
    ///
    /// Rings of grid cells are visited outwards from the box's cell. Every gathered
    /// point `q` gives an upper bound on the nearest distance of *every* box point (its
    /// distance to the farthest corner of the box); the search stops once the next
    /// ring is at least that far (`r` cells plus the box's margin inside its cell), and
    /// a point whose distance to the box exceeds the bound is dropped: it is never the
    /// nearest.
    pub(super) fn neighbours(
        &self,
        origin: [u32; 2],
        m: u32,
        near: &mut Neighbours,
        within: u64,
    ) -> bool {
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
        let mut bound = within;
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

    /// Whether cell `[cx, cy]` of the neighbour grid is empty (pmj02bn only).
    pub(super) fn grid_cell_empty(&self, [cx, cy]: [u32; 2]) -> bool {
        let g = grid_bits(self.level);
        let slot = strata_words(self.level) + ((cy << g) | cx) as usize;
        self.scratch.get(slot).is_none_or(|&i| i == 0)
    }

    /// Squared toroidal distance from `p` to the nearest point in the grid, or any value
    /// `<= give_up` once a point that close is found (`give_up = 0`: always exact).
    pub(super) fn nearest_d2(&self, p: [u32; 2], give_up: u64) -> u64 {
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
}

/// Room for the neighbour candidates of one box (pmj02bn). A (0,2) net leaves a few
/// (typically 1 to 4) after pruning; more than this falls back to the grid search.
pub(super) const MAX_NEIGHBOURS: usize = 32;

/// Earlier points near one candidate box: offsets from the box's origin, each with a
/// lower bound on its squared distance to the box.
pub(super) struct Neighbours {
    pub(super) items: [([u32; 2], u64); MAX_NEIGHBOURS],
    pub(super) len: usize,
    overflow: bool,
}

impl Neighbours {
    pub(super) const fn new() -> Self {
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

    /// Squared toroidal distance from the box point at offset `off` to the nearest
    /// gathered point, or any value `<= give_up` once one that close is found. Equal
    /// to [`toroidal_d2`] of the absolute points: the origin cancels in the wrapped
    /// differences.
    #[inline]
    pub(super) fn nearest_d2(&self, off: [u32; 2], give_up: u64) -> u64 {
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

#[cfg(test)]
mod tests {
    use super::super::{Pmj02Iter, Variant, scratch_words, toroidal_d2};
    use super::*;
    use crate::generators::random::Pcg32;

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
}
