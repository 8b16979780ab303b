//! Basu & Owen's second construction: a rotated square lattice cut to the triangle.
//!
//! Basu & Owen ("Low discrepancy constructions in the triangle", SIAM J. Numer. Anal.
//! 53, 2015, section on the rotated lattice; arXiv 1403.2649) take an integer lattice
//! rotated by an angle `θ` whose tangent is a quadratic irrational, scaled so that `N`
//! points fall in the triangle; the discrepancy is `O(log N / N)`, the best possible
//! rate, but the set is not extensible in `N`.
//!
//! **This construction** (the parameters are this crate's choice):
//! - the triangle is the crate's `(b0, b1)` triangle `{b0 > 0, b1 > 0, b0 + b1 < 1}`
//!   (a right isosceles triangle in these coordinates; any triangle is its affine image);
//! - `tan θ = √2 - 1` (`θ = π/8`), a quadratic irrational, so every edge direction of
//!   the triangle has an irrational slope in lattice coordinates;
//! - the lattice is `Z² + (1/2, 1/2)`, rotated by `θ`: a point with odd integers
//!   `P, Q` is `X = ((P + Q) - Q√2)/2`, `Y = ((Q - P) + P√2)/2` (the rotation
//!   `(p, q) ↦ (p - q tan θ, p tan θ + q)` up to the factor `cos θ`, which the scale
//!   absorbs). The half-integer offset keeps every lattice point off the two legs
//!   (`X = 0` or `Y = 0` would need `√2` rational), so none is at a vertex;
//! - the scale: the cone points sorted by `S = X + Y = Q + (P - Q)/√2` have distinct
//!   `S` (again because `√2` is irrational), so the hypotenuse can be put between the
//!   `N`-th and `(N+1)`-th: the point set is `(X, Y) / T` for the `N` points with
//!   `S < T`, with `T` midway between `S_N` and `S_{N+1}` (found by bisection on a
//!   `2^-32` grid; the gap between consecutive `S` is far wider).
//!
//! All arithmetic is integer: membership tests and row bounds are exact (integer
//! square roots of `2n²`), coordinates use `√2` to 63 fractional bits and are then
//! truncated to `U0.32`, so the output is the same on every target. Points come row by
//! row (`Q` ascending, then `P`). Counts up to [`MAX_COUNT`] (`2^24`) are supported,
//! and there all three coordinates provably stay positive: with `|P|, |Q| < 2T` and
//! `T² ≈ 2.34 N`, `|a - b√2| ≥ 1 / |a + b√2|` for integers gives `X/T, Y/T ≥ 1/(32 N)`
//! (8 units of `2^-32` at `2^24`) and `1 - S/T ≥ 1/(180 N)` (1.4 units). Cost: `O(√N)` per bisection step (a count over
//! the rows), about 128 steps, then `O(N)` for the points.
//!
//! # Example
//!
//! ```
//! use trisample::generators::lattice::RotatedLattice;
//!
//! let points = RotatedLattice::new(16)?;
//! assert_eq!(points.len(), 16);
//! for b in points {
//!     assert!(b.to_bits().iter().all(|&x| x > 0)); // strictly inside the triangle
//! }
//! # Ok::<(), trisample::generators::GeneratorError>(())
//! ```

use super::GeneratorError;
use crate::Barycentric;

/// Largest supported point count.
pub const MAX_COUNT: u32 = 1 << 24;

/// `⌊√2 · 2^63⌋`.
const SQRT2_Q63: i128 = u128::isqrt(2 << 126) as i128;

/// `⌊n√2⌋` for a non-zero integer `n` (irrational, so no tie).
fn floor_times_sqrt2(n: i128) -> i128 {
    let r = (2 * n.unsigned_abs() * n.unsigned_abs()).isqrt() as i128;
    if n > 0 { r } else { -r - 1 }
}

/// `⌊r√2 / 2^32⌋` for an integer `r` (irrational unless `r = 0`).
fn floor_times_sqrt2_q32(r: i128) -> i128 {
    let a = r.unsigned_abs();
    let s = ((2 * a * a).isqrt() >> 32) as i128;
    if r >= 0 { s } else { -s - 1 }
}

/// The odd `P` of row `Q` (odd) inside the cone `X > 0, Y > 0`: `P >= lo(Q)`.
fn row_low(q: i128) -> i128 {
    // X > 0  <=>  P > Q√2 - Q;   Y > 0  <=>  P > -Q√2 - Q.
    let x = floor_times_sqrt2(q) - q + 1;
    let y = floor_times_sqrt2(-q) - q + 1;
    x.max(y)
}

/// The largest `P` of row `Q` with `S < T` (`t_raw = T · 2^32`): `P - Q < √2 (T - Q)`.
fn row_high(q: i128, t_raw: u64) -> i128 {
    let r = i128::from(t_raw) - (q << 32);
    if r == 0 {
        q - 1
    } else {
        q + floor_times_sqrt2_q32(r)
    }
}

/// The number of odd integers in `[lo, hi]`.
fn odd_count(lo: i128, hi: i128) -> i128 {
    if hi < lo {
        0
    } else {
        (hi + 1).div_euclid(2) - lo.div_euclid(2)
    }
}

/// Odd `Q` can only be in `[-q_max, q_max]`: `|(X, Y)| < T` and the rotation back to
/// `(P/2, Q/2)` shrinks lengths by `cos θ`, so `|Q| < 2T`.
fn q_max(t_raw: u64) -> i128 {
    2 * (i128::from(t_raw >> 32) + 1) + 1
}

/// The number of lattice points in the cone with `S < T`.
fn count_below(t_raw: u64) -> i128 {
    let m = q_max(t_raw);
    let mut total = 0;
    let mut q = -m;
    while q <= m {
        total += odd_count(row_low(q), row_high(q, t_raw));
        q += 2;
    }
    total
}

/// The smallest grid value `T` in `[lo, hi]` with `count_below(T) >= n`, given that
/// `count_below(hi) >= n`.
fn first_reaching(n: i128, mut lo: u64, mut hi: u64) -> u64 {
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if count_below(mid) >= n {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    lo
}

/// The rotated-lattice point set of a given size, as an iterator of [`Barycentric`]
/// points (row by row).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RotatedLattice {
    t_raw: u64,
    q: i128,
    q_max: i128,
    p: i128,
    p_end: i128,
    remaining: u32,
}

impl RotatedLattice {
    /// The `count` points; [`GeneratorError::IndexOverflow`] if `count > MAX_COUNT`.
    /// `count = 0` gives an empty set.
    pub fn new(count: u32) -> Result<Self, GeneratorError> {
        if count > MAX_COUNT {
            return Err(GeneratorError::IndexOverflow);
        }
        let t_raw = if count == 0 {
            0
        } else {
            let n = i128::from(count);
            // The area argument gives T ≈ 1.53 √N; this bound has room to spare.
            let hi = (u64::from((count + 1).isqrt()) * 2 + 4) << 32;
            // first grid point past S_N, and first past S_{N+1}: the midpoint of the
            // two has exactly N points below it.
            let a = first_reaching(n, 0, hi);
            let b = first_reaching(n + 1, a, hi);
            let t = a + (b - a) / 2;
            if count_below(t) != n {
                // Not reachable: consecutive S differ by far more than 2^-32 here.
                return Err(GeneratorError::IndexOverflow);
            }
            t
        };
        let q_max = q_max(t_raw);
        let mut lattice = Self {
            t_raw,
            q: -q_max - 2,
            q_max,
            p: 0,
            p_end: -1,
            remaining: count,
        };
        lattice.advance_row();
        Ok(lattice)
    }

    /// Writes the whole set of `out.len()` points into `out` (see
    /// [`RotatedLattice::new`] for the errors, which are reported before anything is
    /// written). The construction yields exactly `count` points (tested); should it ever
    /// run short, the rest of `out` is left as it was and [`GeneratorError::Ended`] is
    /// returned.
    pub fn points_into(out: &mut [Barycentric]) -> Result<(), GeneratorError> {
        let count = u32::try_from(out.len()).map_err(|_| GeneratorError::IndexOverflow)?;
        let mut points = Self::new(count)?;
        for (produced, o) in out.iter_mut().enumerate() {
            match points.next() {
                Some(p) => *o = p,
                None => return Err(GeneratorError::Ended { produced }),
            }
        }
        Ok(())
    }

    /// The scale `T` as a 32.32 fixed-point value: the points are `(X, Y) / T`.
    #[must_use]
    pub const fn scale_bits(&self) -> u64 {
        self.t_raw
    }

    /// Moves to the next non-empty row (or past the last one).
    fn advance_row(&mut self) {
        while self.p > self.p_end && self.q <= self.q_max {
            self.q += 2;
            let lo = row_low(self.q);
            // The first odd P >= lo.
            self.p = lo | 1;
            self.p_end = row_high(self.q, self.t_raw);
        }
    }

    /// The point of odd lattice coordinates `(P, Q)`.
    fn point(&self, p: i128, q: i128) -> Barycentric {
        // 2X and 2Y with 63 fractional bits (error below |P| + |Q| units of 2^-63).
        let two_x = ((p + q) << 63) - q * SQRT2_Q63;
        let two_y = ((q - p) << 63) + p * SQRT2_Q63;
        let t = i128::from(self.t_raw);
        // X / T · 2^32 = 2X·2^63 / (T · 2^32), truncated.
        // t > 0 whenever a point is produced (count > 0); checked_div only lets the
        // optimiser drop the division-by-zero panic (the no-panic check).
        let b0 = two_x.checked_div(t).unwrap_or(0) as u32;
        let b1 = two_y.checked_div(t).unwrap_or(0) as u32;
        // b0 + b1 < 2^32 for every point with S < T (see the module docs).
        let b2 = (u64::from(b0) + u64::from(b1)).wrapping_neg() as u32;
        Barycentric::from_bits_unchecked_sum(b0, b1, b2)
    }
}

impl Iterator for RotatedLattice {
    type Item = Barycentric;

    fn next(&mut self) -> Option<Barycentric> {
        if self.remaining == 0 || self.p > self.p_end {
            return None;
        }
        let b = self.point(self.p, self.q);
        self.remaining -= 1;
        self.p += 2;
        self.advance_row();
        Some(b)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let n = self.remaining as usize;
        (n, Some(n))
    }
}

impl ExactSizeIterator for RotatedLattice {}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::vec::Vec;

    /// Exact sign of `m + n√2` from integer squares only.
    fn positive(m: i128, n: i128) -> bool {
        match (m.signum(), n.signum()) {
            (1, 1) | (1, 0) | (0, 1) => true,
            (-1, -1) | (-1, 0) | (0, -1) | (0, 0) => false,
            (1, -1) => m * m > 2 * n * n,
            _ => 2 * n * n > m * m,
        }
    }

    /// Brute force over a box: every odd (P, Q) in the cone X > 0, Y > 0, with its S
    /// in floating point (consecutive S differ by far more than f64 error here).
    fn cone_points(box_half: i128) -> Vec<(i128, i128, f64)> {
        let mut out = Vec::new();
        for q in (-box_half..=box_half).filter(|q| q % 2 != 0) {
            for p in (-box_half..=box_half).filter(|p| p % 2 != 0) {
                // 2X = (P + Q) - Q√2 > 0 and 2Y = (Q - P) + P√2 > 0.
                if positive(p + q, -q) && positive(q - p, p) {
                    let s = (q as f64) + ((p - q) as f64) / std::f64::consts::SQRT_2;
                    out.push((p, q, s));
                }
            }
        }
        out.sort_by(|a, b| a.2.total_cmp(&b.2));
        out
    }

    #[test]
    fn exact_row_bounds_match_the_plain_predicates() {
        let t_raw = (37u64 << 32) | 0x8000_1234;
        for q in (-81i128..=81).filter(|q| q % 2 != 0) {
            let (lo, hi) = (row_low(q), row_high(q, t_raw));
            for p in (-200i128..=200).filter(|p| p % 2 != 0) {
                let in_cone = positive(p + q, -q) && positive(q - p, p);
                // S < T  <=>  2Q·2^32 + (P - Q)√2·2^32 < 2 t_raw.
                let below = positive(2 * i128::from(t_raw) - ((2 * q) << 32), -((p - q) << 32));
                assert_eq!(in_cone, p >= lo, "cone, p = {p}, q = {q}");
                if in_cone {
                    assert_eq!(below, p <= hi, "threshold, p = {p}, q = {q}");
                }
            }
        }
    }

    #[test]
    fn exactly_n_points_strictly_inside_for_every_n() {
        for n in (0..=300).chain([1000, 4096, 10_000, 65_536]) {
            let pts: Vec<Barycentric> = RotatedLattice::new(n).unwrap().collect();
            assert_eq!(pts.len(), n as usize, "n = {n}");
            for b in &pts {
                let [b0, b1, b2] = b.to_bits();
                assert!(b0 > 0 && b1 > 0 && b2 > 0, "n = {n}: {b:?} on the boundary");
            }
            let mut sorted = pts.clone();
            sorted.sort();
            sorted.dedup();
            assert_eq!(sorted.len(), pts.len(), "n = {n}: repeated points");
        }
        assert_eq!(
            RotatedLattice::new(MAX_COUNT + 1),
            Err(GeneratorError::IndexOverflow)
        );
    }

    #[test]
    fn the_largest_count_still_has_every_coordinate_positive() {
        // The module docs' bound says at least 8, 8 and 2 units; check it at 2^24.
        let count = if cfg!(miri) { 1000 } else { MAX_COUNT };
        let mut n = 0u32;
        let mut least = [u32::MAX; 3];
        for b in RotatedLattice::new(count).unwrap() {
            for (l, c) in least.iter_mut().zip(b.to_bits()) {
                *l = (*l).min(c);
            }
            n += 1;
        }
        assert_eq!(n, count);
        assert!(least[0] >= 8 && least[1] >= 8 && least[2] >= 2, "{least:?}");
    }

    #[test]
    fn the_points_are_the_n_lattice_points_nearest_the_right_angle() {
        // Independent reference: sort all cone points by S and take the first N. The
        // generated points must be those, and T must fall between S_N and S_{N+1}.
        let cone = cone_points(200);
        for n in [1u32, 2, 3, 10, 57, 256, 1000, 3000] {
            let lattice = RotatedLattice::new(n).unwrap();
            let t = lattice.scale_bits() as f64 / 4_294_967_296.0;
            let (s_n, s_next) = (cone[n as usize - 1].2, cone[n as usize].2);
            assert!(
                s_n < t && t < s_next,
                "n = {n}: T = {t} not in ({s_n}, {s_next})"
            );
            assert!(
                (t - (s_n + s_next) / 2.0).abs() < 1e-9,
                "n = {n}: T not midway"
            );
            let got: Vec<[f64; 2]> = lattice
                .map(|b| {
                    let [b0, b1, _] = b.to_bits();
                    [
                        f64::from(b0) / 4_294_967_296.0,
                        f64::from(b1) / 4_294_967_296.0,
                    ]
                })
                .collect();
            let mut want: Vec<[f64; 2]> = cone[..n as usize]
                .iter()
                .map(|&(p, q, _)| {
                    let r = std::f64::consts::SQRT_2;
                    let x = ((p + q) as f64 - q as f64 * r) / 2.0;
                    let y = ((q - p) as f64 + p as f64 * r) / 2.0;
                    [x / t, y / t]
                })
                .collect();
            let mut got_sorted = got.clone();
            got_sorted.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
            want.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
            for (g, w) in got_sorted.iter().zip(&want) {
                // Truncation to U0.32 loses less than 2^-32 per coordinate.
                assert!((g[0] - w[0]).abs() < 1e-9 && (g[1] - w[1]).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn nearest_neighbours_are_lattice_vectors_at_22_5_degrees() {
        // The minimum distance is the rotated lattice's spacing √(1 + tan²θ) / T, and
        // the closest pairs differ by a basis vector, at angle θ = 22.5° (mod 90°).
        let n = 1500;
        let lattice = RotatedLattice::new(n).unwrap();
        let t = lattice.scale_bits() as f64 / 4_294_967_296.0;
        let pts: Vec<[f64; 2]> = lattice
            .map(|b| {
                let [b0, b1, _] = b.to_bits();
                [
                    f64::from(b0) / 4_294_967_296.0,
                    f64::from(b1) / 4_294_967_296.0,
                ]
            })
            .collect();
        let tan = std::f64::consts::SQRT_2 - 1.0;
        let spacing = (1.0 + tan * tan).sqrt() / t;
        let mut min = f64::MAX;
        for (i, a) in pts.iter().enumerate() {
            for b in &pts[i + 1..] {
                let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                let d = (dx * dx + dy * dy).sqrt();
                if d < spacing * 1.000_001 {
                    let angle = dy.atan2(dx).to_degrees().rem_euclid(90.0);
                    assert!((angle - 22.5).abs() < 1e-3, "angle {angle}");
                }
                min = min.min(d);
            }
        }
        assert!(
            (min / spacing - 1.0).abs() < 1e-6,
            "min {min}, spacing {spacing}"
        );
        // Area check: N points at density 1/spacing² fill area about 1/2.
        let area = f64::from(n) * spacing * spacing;
        assert!((area - 0.5).abs() < 0.02, "area {area}");
    }

    #[test]
    fn fill_matches_the_iterator() {
        let mut out = [Barycentric::from_bits(1, 1, u32::MAX - 1).unwrap(); 77];
        RotatedLattice::points_into(&mut out).unwrap();
        let it: Vec<Barycentric> = RotatedLattice::new(77).unwrap().collect();
        assert_eq!(out[..], it[..]);
        use crate::generators::IteratorExt;
        let v = RotatedLattice::new(77).unwrap().collect_heapless::<77>();
        assert_eq!(v.unwrap()[..], it[..]);
        assert_eq!(
            RotatedLattice::new(77).unwrap().collect_heapless::<76>(),
            Err(GeneratorError::Length(crate::LengthError {
                needed: 77,
                given: 76
            }))
        );
    }
}
