//! The strata bookkeeping: which elementary intervals of the current doubling already
//! hold a point (one bit each in the scratch buffer), and the descent that finds a new
//! point's valid `x` and `y` strata (Pharr 2019; see the module docs of [`super`]).
//!
//! The two axes are one code path with an [`Axis`] parameter: the `x` strata are found
//! by descending towards the intervals with more columns, the `y` strata towards those
//! with more rows.

use super::Pmj02Iter;

/// Largest number of valid strata along one axis for a point: `2^(16/2)` at 65,536
/// points (the sub-quadrant spans `2^(m/2)` strata of the finest resolution).
const MAX_VALID_STRATA: usize = 256;

/// Words of occupied-strata bits for a doubling that ends at `2^m` points: `m + 1`
/// interval shapes of `2^m` cells each, one bit per cell.
pub(super) const fn strata_words(m: u32) -> usize {
    (((m as usize) + 1) << m).div_ceil(32)
}

/// An elementary interval of the doubling ending at `2^m` points: of shape `shape`
/// (`2^(m-shape)` columns, `2^shape` rows), in column `col` and row `row`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Interval {
    shape: u32,
    col: u32,
    row: u32,
}

/// An axis of the unit square: the strata of `x` are columns, those of `y` rows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Axis {
    X,
    Y,
}

impl Axis {
    /// `x`, then `y`: the order of the coordinates, and of their random draws.
    const BOTH: [Self; 2] = [Self::X, Self::Y];

    /// Whether intervals of `shape` are the finest along this axis at level `m`: `2^m`
    /// columns (shape 0) for `x`, `2^m` rows (shape `m`) for `y`.
    const fn is_finest(self, shape: u32, m: u32) -> bool {
        match self {
            Self::X => shape == 0,
            Self::Y => shape == m,
        }
    }

    /// The two children that split `at` along this axis: intervals of the next shape
    /// (twice as many along the axis, half as many across), the second one step further
    /// along the axis. Not called on a finest interval ([`Self::is_finest`]).
    const fn children(self, at: Interval) -> [Interval; 2] {
        match self {
            Self::X => {
                let first = Interval {
                    shape: at.shape - 1,
                    col: 2 * at.col,
                    row: at.row / 2,
                };
                [
                    first,
                    Interval {
                        col: first.col + 1,
                        ..first
                    },
                ]
            }
            Self::Y => {
                let first = Interval {
                    shape: at.shape + 1,
                    col: at.col / 2,
                    row: 2 * at.row,
                };
                [
                    first,
                    Interval {
                        row: first.row + 1,
                        ..first
                    },
                ]
            }
        }
    }

    /// The interval's index along this axis: its column for `x`, its row for `y`.
    const fn index(self, at: Interval) -> u32 {
        match self {
            Self::X => at.col,
            Self::Y => at.row,
        }
    }

    /// Where the descent for sub-quadrant cell `[cx, cy]` starts at level `m`: the
    /// interval holding the cell among those with `2^ceil(m/2)` strata along this axis
    /// and `2^floor(m/2)` across it (the cell itself for an even `m`, where the cell
    /// grid is `2^(m/2)` on a side; for an odd `m` the grid is `2^ceil(m/2)`, so the
    /// cross index is halved).
    const fn start(self, m: u32, [cx, cy]: [u32; 2]) -> Interval {
        let odd = m % 2;
        match self {
            Self::X => Interval {
                shape: m / 2,
                col: cx,
                row: cy >> odd,
            },
            Self::Y => Interval {
                shape: m.div_ceil(2),
                col: cx >> odd,
                row: cy,
            },
        }
    }
}

/// Where the single-path descent from an interval ends, along one axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Descent {
    /// No valid stratum: the interval is occupied, or the path below it ends in an
    /// interval whose two children are both occupied.
    Empty,
    /// Exactly one valid stratum (its index at the finest resolution along the axis).
    Single(u32),
    /// Both children of this interval are free: the valid strata are the plain
    /// recursion's below both.
    Branch(Interval),
}

impl Pmj02Iter<'_> {
    /// Record `p` in the strata bits: one interval of each of the `m + 1` shapes.
    pub(super) fn mark_strata(&mut self, p: [u32; 2]) {
        let m = self.level;
        for shape in 0..=m {
            set_bit(
                self.scratch,
                stratum_bit(m, shape, top(p[0], m - shape), top(p[1], shape)),
            );
        }
    }

    fn occupied(&self, at: Interval) -> bool {
        get_bit(
            self.scratch,
            stratum_bit(self.level, at.shape, at.col, at.row),
        )
    }

    /// Descends from `at` along `axis` while only one child is free (always, in a
    /// complete (0,2) net: see the module docs), without building a list.
    fn descend(&self, axis: Axis, mut at: Interval) -> Descent {
        if self.occupied(at) {
            return Descent::Empty;
        }
        while !axis.is_finest(at.shape, self.level) {
            let [a, b] = axis.children(at);
            match (self.occupied(a), self.occupied(b)) {
                (false, false) => return Descent::Branch(at),
                (false, true) => at = a,
                (true, false) => at = b,
                (true, true) => return Descent::Empty,
            }
        }
        Descent::Single(axis.index(at))
    }

    /// The valid strata along `axis` (finest resolution) that the descent `found`
    /// leads to, into `list`: where it branched, the plain recursion
    /// ([`Self::valid_all`]) below both children. The list is the same, in the same
    /// order, as the plain recursion's from the descent's start.
    fn list_strata(&self, axis: Axis, found: Descent, list: &mut StrataList) {
        match found {
            Descent::Empty => {}
            Descent::Single(v) => list.push(v),
            Descent::Branch(at) => {
                for child in axis.children(at) {
                    self.valid_all(axis, child, list);
                }
            }
        }
    }

    /// The plain recursive form: every valid stratum along `axis` below `at`, in order.
    /// At most 9 frames deep, and never entered in a complete (0,2) net.
    fn valid_all(&self, axis: Axis, at: Interval, list: &mut StrataList) {
        if self.occupied(at) {
            return;
        }
        if axis.is_finest(at.shape, self.level) {
            list.push(axis.index(at));
        } else {
            for child in axis.children(at) {
                self.valid_all(axis, child, list);
            }
        }
    }

    /// A uniformly drawn pair of valid `x` and `y` strata of sub-quadrant cell `cell`,
    /// or `None` if either axis has none. When both are single (always, in a complete
    /// (0,2) net) no lists are built; the random draws are the same as drawing from
    /// one-element lists, so the points do not depend on the path.
    pub(super) fn pick_strata(&mut self, cell: [u32; 2]) -> Option<[u32; 2]> {
        let m = self.level;
        let found = Axis::BOTH.map(|axis| self.descend(axis, axis.start(m, cell)));
        match found {
            [Descent::Single(x), Descent::Single(y)] => {
                let _ = (self.rng.next_below(1), self.rng.next_below(1));
                return Some([x, y]);
            }
            [Descent::Branch(_), _] | [_, Descent::Branch(_)] => {}
            _ => return None,
        }
        let mut lists = [StrataList::new(), StrataList::new()];
        for ((axis, found), list) in Axis::BOTH.into_iter().zip(found).zip(&mut lists) {
            self.list_strata(axis, found, list);
        }
        if lists.iter().any(|list| list.len == 0) {
            return None;
        }
        // `x`'s draw first, then `y`'s.
        Some(lists.map(|list| list.get(self.rng.next_below(list.len))))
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

/// The top `bits` bits of `v` (0 when `bits` is 0).
#[inline]
pub(super) const fn top(v: u32, bits: u32) -> u32 {
    ((v as u64) >> (32 - bits)) as u32
}

/// A value whose top `m` bits are `stratum` and whose lower bits come from `noise`.
#[inline]
pub(super) const fn within(stratum: u32, m: u32, noise: u32) -> u32 {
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

#[cfg(test)]
mod tests {
    use super::super::{Pmj02Iter, Variant, scratch_words};
    use super::*;
    use crate::generators::random::Pcg32;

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
                let at = Interval { shape, col, row };
                for axis in Axis::BOTH {
                    let (mut a, mut b) = (StrataList::new(), StrataList::new());
                    let found = it.descend(axis, at);
                    it.list_strata(axis, found, &mut a);
                    it.valid_all(axis, at, &mut b);
                    assert_eq!(a.items[..a.len as usize], b.items[..b.len as usize]);
                    assert!(match found {
                        Descent::Single(v) => b.len == 1 && b.items[0] == v as u16,
                        Descent::Empty => b.len == 0,
                        Descent::Branch(_) => b.len >= 2,
                    });
                }
            }
        }
    }

    /// The folded descent is the one the two mirrored functions of 0.1 spelled out:
    /// `x` halves the rows and doubles the columns down to shape 0, `y` the reverse up
    /// to shape `m`.
    #[test]
    fn the_axes_descend_in_mirror_image() {
        let at = Interval {
            shape: 3,
            col: 5,
            row: 6,
        };
        let [a, b] = Axis::X.children(at);
        assert_eq!((a.shape, a.col, a.row, b.col, b.row), (2, 10, 3, 11, 3));
        let [a, b] = Axis::Y.children(at);
        assert_eq!((a.shape, a.col, a.row, b.col, b.row), (4, 2, 12, 2, 13));
        assert!(Axis::X.is_finest(0, 6) && !Axis::X.is_finest(6, 6));
        assert!(Axis::Y.is_finest(6, 6) && !Axis::Y.is_finest(0, 6));
        // Even m: the cell itself on both axes; odd m: the cross index halved.
        for axis in Axis::BOTH {
            let s = axis.start(6, [5, 6]);
            assert_eq!((s.shape, s.col, s.row), (3, 5, 6));
        }
        let s = Axis::X.start(7, [5, 6]);
        assert_eq!((s.shape, s.col, s.row), (3, 5, 3));
        let s = Axis::Y.start(7, [5, 6]);
        assert_eq!((s.shape, s.col, s.row), (4, 2, 6));
    }
}
