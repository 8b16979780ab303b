//! Points on a whole indexed triangle mesh from one 1-D sample: the top of the sample
//! picks a triangle by the area CDF, the rest of it is a Basu–Owen point inside.
//!
//! Feed it a base-4 van der Corput sequence (with a Cranley–Patterson rotation or an
//! Owen scramble per set): every triangle then gets its area's share of the points,
//! within one, and inside each triangle the points are stratified, with no allocation.
//!
//! ```
//! use trisample::mesh::{self, Mesh};
//!
//! // A unit square as two triangles, plus a degenerate one that is never chosen.
//! let positions = [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]];
//! let indices = [[0u32, 1, 2], [0, 2, 0], [0, 2, 3]];
//! let mut table = [0u64; mesh::table_len(3)];
//! let mesh = Mesh::new(&positions, &indices, &mut table)?;
//! assert_eq!(mesh.total_area(), 1.0);
//! assert_eq!(mesh.pdf(), 1.0);
//!
//! // The first half of the sample range is triangle 0, the second triangle 2.
//! let s = mesh.sample(0x4000_0000_0000_0000);
//! assert_eq!(s.triangle, 0);
//! assert_eq!(mesh.sample(0xc000_0000_0000_0000).triangle, 2);
//! assert!(s.point[0] >= s.point[1]); // inside triangle 0
//!
//! // Exactly 10 points, 5 per square half, stratified within each.
//! let mut counts = [0u64; 3];
//! let mut out = [mesh::MeshSample::default(); 10];
//! assert_eq!(mesh.sample_exact(10, 0, &mut counts, &mut out)?, 10);
//! assert_eq!(counts, [5, 0, 5]);
//! # Ok::<(), trisample::Error>(())
//! ```
//!
//! # The area table and its arithmetic
//!
//! [`Mesh::new`] writes one `u64` per triangle into the caller's table
//! ([`table_len`]): the cumulative weights `end_i = ⌊(C_i / S)·2^63⌋`, where `C_i` is
//! the sum of the areas of triangles `0..=i` and `S` the total, so triangle `i` owns
//! the samples `u` with `2·end_{i-1} ≤ u < 2·end_i` (a share `q_i = end_i - end_{i-1}`
//! of `2^63`). Everything is deterministic and bit-identical on every target: an area
//! is `½·|e0 × e1|` from the crate's one geometry kernel (the one
//! [`Triangle::area`](crate::Triangle::area) uses, before its rounding to `f32`), with only correctly rounded
//! IEEE-754 `f64` operations (subtraction, multiplication, fused multiply-add, addition,
//! `sqrt`), in a fixed order, for `f32` positions (whose `f64` conversion is exact):
//! each component of the cross product is rounded once (Kahan's FMA determinant), so thin
//! triangles keep their area; for `i32` fixed-point positions the cross product is
//! exact in `i128` and only its conversion to `f64`, the squares, sum and `sqrt` round.
//! The prefix sums are `f64` additions in triangle order, and `end_{T-1} = 2^63`
//! exactly (`S / S = 1`). The table is monotone, so a triangle of zero area has
//! `q_i = 0` and is never chosen (nor is a positive-area triangle whose area is lost to
//! rounding, below about `2^-53` of the running sum: a negligible share).
//!
//! # Sampling
//!
//! [`Mesh::sample`] finds the triangle by binary search (`O(log T)`), rescales the
//! offset of `u` inside the triangle's share to a full `u64`
//! (`⌊(u - 2·end_{i-1})·2^64 / (2·q_i)⌋`, exact in `u128`) and maps it with
//! [`basu_owen::sample_64`](crate::basu_owen::sample_64); the world point is the convex combination of the
//! triangle's vertices with those exact weights (as in [`Triangle::point`] for `f32`,
//! and exactly in `i128` with one rounding for `i32`, as in [`FixedTriangle::point`]
//! but with the 64-bit weights). The share of triangle `i` is `2·q_i` sample values,
//! so [`Mesh::digits`] `= ⌊log4(2·q_i)⌋` (at most 32) base-4 digits of the sample are
//! left to place the point inside it: about `32 + log4(A_i / A)`, e.g. 22 digits for a
//! triangle holding a millionth of the area (a 32-bit sample would leave 6).
//!
//! [`Mesh::pdf`] is `1 / total area` everywhere on the surface, as an `f32`.
//!
//! # Exactly `N` points
//!
//! [`Mesh::apportion`] gives triangle `i` the integer part of `N·q_i / 2^63` and the
//! `N - Σ⌊·⌋` remaining points to the triangles with the largest remainders (ties to
//! the lower index): exact integer arithmetic, deterministic, `O(64·T)`, no allocation.
//! [`Mesh::sample_exact`] then places the `n_i` points of triangle `i` at the
//! equally spaced 1-D samples `(k + shift/2^64) / n_i`, `k < n_i`, through the same
//! per-triangle map, so every level-`m` Basu–Owen cell of a triangle with `4^m ≤ n_i`
//! gets `⌊n_i/4^m⌋` or `⌈n_i/4^m⌉` of its points.
//!
//! [`Triangle::point`]: crate::Triangle::point
//! [`FixedTriangle::point`]: crate::FixedTriangle::point

use crate::barycentric::Barycentric64;
use crate::batch::{LengthError, map_slice};
use crate::triangle::mapping::{BasuOwen64, Mapping};
use crate::triangle::vertices::combine_f32;

/// Why a mesh cannot be prepared or a mesh call cannot proceed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum MeshError {
    /// The mesh has no triangles.
    Empty,
    /// Every triangle has zero area.
    ZeroArea,
    /// A vertex used by a triangle has a NaN or infinite coordinate.
    NonFiniteVertex {
        /// The position index of the vertex.
        vertex: u32,
    },
    /// A triangle refers to a position that does not exist.
    IndexOutOfRange {
        /// The triangle (0-based, in index order).
        triangle: usize,
        /// The offending index.
        index: u32,
        /// How many positions there are.
        positions: usize,
    },
    /// A caller-provided buffer (table, counts, output) is shorter than needed.
    Length(LengthError),
}

impl core::fmt::Display for MeshError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match *self {
            Self::Empty => f.write_str("the mesh has no triangles"),
            Self::ZeroArea => f.write_str("the mesh has zero total area"),
            Self::NonFiniteVertex { vertex } => {
                write!(f, "vertex {vertex} has a NaN or infinite coordinate")
            }
            Self::IndexOutOfRange {
                triangle,
                index,
                positions,
            } => write!(
                f,
                "triangle {triangle} uses vertex {index}, but there are {positions} positions"
            ),
            Self::Length(e) => write!(f, "{e}"),
        }
    }
}

impl core::error::Error for MeshError {}

/// The length of the area table [`Mesh::new`] needs for `triangles` triangles: one
/// `u64` per triangle.
#[must_use]
pub const fn table_len(triangles: usize) -> usize {
    triangles
}

/// A vertex position type a [`Mesh`] accepts: `[f32; 3]` or `[i32; 3]` (fixed point,
/// any format; points come back in the same format). Sealed.
pub trait Vertex: Copy + sealed::Sealed {
    /// `[0, 0, 0]`.
    const ORIGIN: Self;
    /// Whether every coordinate is finite (always for `i32`).
    fn is_finite(&self) -> bool;
    /// The triangle's area, deterministic (module docs).
    fn area(triangle: &[Self; 3]) -> f64;
    /// `b0·A + b1·B + b2·C`, rounded once.
    fn point(b: Barycentric64, triangle: &[Self; 3]) -> Self;
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for [f32; 3] {}
    impl Sealed for [i32; 3] {}
}

impl Vertex for [f32; 3] {
    const ORIGIN: Self = [0.0; 3];
    #[inline]
    fn is_finite(&self) -> bool {
        self.iter().all(|x| x.is_finite())
    }

    fn area(t: &[Self; 3]) -> f64 {
        crate::geometry::area_f32(t)
    }

    #[inline]
    fn point(b: Barycentric64, t: &[Self; 3]) -> Self {
        combine_f32(b.to_f64(), t)
    }
}

impl Vertex for [i32; 3] {
    const ORIGIN: Self = [0; 3];
    #[inline]
    fn is_finite(&self) -> bool {
        true
    }

    fn area(t: &[Self; 3]) -> f64 {
        crate::geometry::area_i32(t)
    }

    #[inline]
    fn point(b: Barycentric64, t: &[Self; 3]) -> Self {
        crate::triangle::vertices::point_64(b, t)
    }
}

/// One point of a mesh: the triangle (0-based, in index order), its barycentric
/// coordinates on that triangle's vertices `[A, B, C]` (as indexed) and the world point.
///
/// Its [`Default`] (triangle 0, [`Barycentric64::CENTROID`], the origin) fills an output
/// buffer before a batch call overwrites it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct MeshSample<V> {
    /// The triangle index.
    pub triangle: usize,
    /// The exact weights of the triangle's vertices.
    pub barycentric: Barycentric64,
    /// `b0·A + b1·B + b2·C`.
    pub point: V,
}

/// A prepared mesh: borrowed positions and indices, and the area table (module docs).
#[derive(Clone, Copy, Debug)]
pub struct Mesh<'a, V: Vertex> {
    positions: &'a [V],
    indices: &'a [[u32; 3]],
    table: &'a [u64],
    total_area: f64,
}

/// `2^63`, the total weight of the table.
const TOTAL: u64 = 1 << 63;

impl<'a, V: Vertex> Mesh<'a, V> {
    /// Checks the mesh and writes its area table into `table` (at least
    /// [`table_len`]`(indices.len())` long; only that prefix is written and used).
    ///
    /// # Errors
    /// In this order: [`MeshError::Empty`] without triangles,
    /// [`MeshError::Length`] for a short table, then for the first triangle
    /// with a bad corner [`MeshError::IndexOutOfRange`] or
    /// [`MeshError::NonFiniteVertex`], and [`MeshError::ZeroArea`] when the total area
    /// is zero.
    pub fn new(
        positions: &'a [V],
        indices: &'a [[u32; 3]],
        table: &'a mut [u64],
    ) -> Result<Self, MeshError> {
        let t = indices.len();
        if t == 0 {
            return Err(MeshError::Empty);
        }
        let len = table.len();
        let Some(table) = table.get_mut(..table_len(t)) else {
            return Err(MeshError::Length(LengthError {
                needed: t,
                given: len,
            }));
        };
        // Pass 1: validate, total area.
        let mut total = 0.0f64;
        for (i, tri) in indices.iter().enumerate() {
            total += V::area(&corners(positions, tri, i)?);
        }
        // `total` is a sum of finite non-negative areas: never NaN.
        if total <= 0.0 || total.is_nan() {
            return Err(MeshError::ZeroArea);
        }
        // Pass 2: the same sums again, in the same order, to the cumulative weights.
        let mut running = 0.0f64;
        for (slot, tri) in table.iter_mut().zip(indices) {
            let area = get_corners(positions, tri).map_or(0.0, |c| V::area(&c));
            running += area;
            // The quotient is in [0, 1] (running ≤ total, both sums in the same
            // order); the scaling by 2^63 is exact and `as` saturates.
            let end = ((running / total) * (TOTAL as f64)) as u64;
            *slot = end.min(TOTAL);
        }
        Ok(Self {
            positions,
            indices,
            table,
            total_area: total,
        })
    }

    /// The number of triangles.
    #[must_use]
    pub fn triangle_count(&self) -> usize {
        self.indices.len()
    }

    /// The total area (squared position units; raw units for `i32`).
    #[must_use]
    pub fn total_area(&self) -> f64 {
        self.total_area
    }

    /// The density of the samples with respect to surface area: `1 / total area`,
    /// rounded once to `f32` like [`Triangle::pdf`](crate::Triangle::pdf) (capped at
    /// `f32::MAX`; `0` when the area is beyond `f32`'s range). The area itself stays
    /// `f64` ([`total_area`](Self::total_area)): it is the sum the area table is built
    /// from, and a sum of many triangles in `f32` would lose the small ones.
    #[must_use]
    pub fn pdf(&self) -> f32 {
        // total_area > 0 and finite (checked in `new`): the quotient is positive.
        ((1.0 / self.total_area) as f32).min(f32::MAX)
    }

    /// The area table as written by [`new`](Self::new): cumulative weights out of
    /// `2^63`.
    #[must_use]
    pub fn table(&self) -> &'a [u64] {
        self.table
    }

    /// The share `q_i` of triangle `i` out of `2^63` (`0` for a zero-area triangle or
    /// an index past the end).
    #[must_use]
    pub fn weight(&self, triangle: usize) -> u64 {
        let end = self.table.get(triangle).copied().unwrap_or(0);
        let start = match triangle.checked_sub(1) {
            Some(j) => self.table.get(j).copied().unwrap_or(0),
            None => 0,
        };
        end.saturating_sub(start)
    }

    /// How many base-4 digits of a 64-bit sample are left to place a point inside
    /// triangle `i`: `⌊log4(2·q_i)⌋`, at most 32; `0` for a triangle never chosen.
    #[must_use]
    pub fn digits(&self, triangle: usize) -> u32 {
        let q = self.weight(triangle);
        // ⌊log2(2q) / 2⌋ = ⌈log2(q) / 2⌉ for the integer log.
        if q == 0 { 0 } else { q.ilog2().div_ceil(2) }
    }

    /// The fewest digits [`digits`](Self::digits) leaves on any triangle that can be
    /// chosen: the resolution the whole mesh is sampled at.
    #[must_use]
    pub fn min_digits(&self) -> u32 {
        (0..self.triangle_count())
            .filter(|&i| self.weight(i) > 0)
            .map(|i| self.digits(i))
            .min()
            .unwrap_or(0)
    }

    /// The vertices of triangle `i`, `None` past the end.
    #[must_use]
    pub fn triangle(&self, triangle: usize) -> Option<[V; 3]> {
        get_corners(self.positions, self.indices.get(triangle)?)
    }

    /// The triangle that owns sample `u` and the offset of `u` inside its share,
    /// rescaled to a full `u64` (module docs). `O(log T)`.
    #[must_use]
    pub fn locate(&self, u: u64) -> (usize, u64) {
        let p = u >> 1;
        let i = self.table.partition_point(|&end| end <= p);
        let start = match i.checked_sub(1) {
            Some(j) => self.table.get(j).copied().unwrap_or(0),
            None => 0,
        };
        let end = self.table.get(i).copied().unwrap_or(TOTAL);
        // start ≤ p < end, so 0 ≤ offset < 2·(end - start).
        let offset = u128::from(u.saturating_sub(start << 1));
        let share = u128::from(end.saturating_sub(start)) << 1;
        let s = (offset << 64).checked_div(share).unwrap_or(0);
        (i, s.min(u128::from(u64::MAX)) as u64) // capped: exact
    }

    /// The point of triangle `i` at the per-triangle sample `s`
    /// ([`basu_owen::sample_64`](crate::basu_owen::sample_64) on its vertices); the first triangle for an index past
    /// the end (not reachable from [`sample`](Self::sample)).
    #[must_use]
    pub fn sample_triangle(&self, triangle: usize, s: u64) -> MeshSample<V> {
        // The 64-bit Basu–Owen map through the one `Mapping` trait every world type uses.
        let barycentric = BasuOwen64::sample(s);
        // Every triangle was checked by `new`, so the first choice is always `Some`.
        let corners = self
            .triangle(triangle)
            .or_else(|| self.triangle(0))
            .unwrap_or([V::ORIGIN; 3]);
        let point = V::point(barycentric, &corners);
        MeshSample {
            triangle,
            barycentric,
            point,
        }
    }

    /// The mesh point of a 64-bit sample: [`locate`](Self::locate), then
    /// [`sample_triangle`](Self::sample_triangle).
    #[must_use]
    pub fn sample(&self, u: u64) -> MeshSample<V> {
        let (i, s) = self.locate(u);
        self.sample_triangle(i, s)
    }

    /// [`sample`](Self::sample) over a slice.
    ///
    /// # Errors
    /// [`LengthError`] when the lengths differ; `out` is then left untouched.
    pub fn sample_slice(&self, u: &[u64], out: &mut [MeshSample<V>]) -> Result<(), LengthError> {
        map_slice(u, out, |u| self.sample(u))
    }

    /// Writes into `counts[i]` how many of `n` points triangle `i` gets: `N·q_i/2^63`
    /// apportioned by largest remainder, ties to the lower index (module docs). The
    /// counts sum to `n` exactly; a zero-area triangle gets none.
    ///
    /// # Errors
    /// [`MeshError::Length`] when `counts` is shorter than the triangle count.
    pub fn apportion(&self, n: u64, counts: &mut [u64]) -> Result<(), MeshError> {
        let t = self.triangle_count();
        let len = counts.len();
        let Some(counts) = counts.get_mut(..t) else {
            return Err(MeshError::Length(LengthError {
                needed: t,
                given: len,
            }));
        };
        let mask = u128::from(TOTAL - 1);
        let product = |i: usize| u128::from(n) * u128::from(self.weight(i));
        let remainder = |i: usize| (product(i) & mask) as u64;
        let mut assigned: u128 = 0;
        for (i, c) in counts.iter_mut().enumerate() {
            let whole = (product(i) >> 63) as u64;
            *c = whole;
            assigned += u128::from(whole);
        }
        // Σ N·q_i = N·2^63, so the remainders sum to extra·2^63 with extra < T.
        let extra = u128::from(n).saturating_sub(assigned);
        if extra == 0 {
            return Ok(());
        }
        let count_at_least = |threshold: u64| -> u128 {
            (0..t).filter(|&i| remainder(i) >= threshold).count() as u128
        };
        // The largest threshold with at least `extra` remainders at or above it
        // (≥ 1: more than `extra` remainders are positive).
        let (mut lo, mut hi) = (1u64, TOTAL - 1);
        while lo < hi {
            let mid = lo + (hi - lo).div_ceil(2);
            if count_at_least(mid) >= extra {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        let threshold = lo;
        let above = count_at_least(threshold.saturating_add(1));
        let mut ties = extra.saturating_sub(above);
        for (i, c) in counts.iter_mut().enumerate() {
            let r = remainder(i);
            if r > threshold {
                *c += 1;
            } else if r == threshold && ties > 0 {
                *c += 1;
                ties -= 1;
            }
        }
        Ok(())
    }

    /// Exactly `n` points: [`apportion`](Self::apportion) into `counts`, then the
    /// `counts[i]` points of each triangle, in triangle order, at the equally spaced
    /// per-triangle samples `⌊(k·2^64 + shift) / counts[i]⌋`
    /// ([`sample_triangle`](Self::sample_triangle)). `shift` is a Cranley–Patterson
    /// rotation of the strata (`0` puts the first point of each triangle at the
    /// sample `0`). Returns `n`; only `out[..n]` is written.
    ///
    /// # Errors
    /// [`MeshError::Length`] when `counts` is shorter than the triangle count
    /// or `out` shorter than `n`.
    pub fn sample_exact(
        &self,
        n: u64,
        shift: u64,
        counts: &mut [u64],
        out: &mut [MeshSample<V>],
    ) -> Result<usize, MeshError> {
        if (out.len() as u64) < n {
            return Err(MeshError::Length(LengthError {
                // A count beyond usize fits no buffer: saturate.
                needed: usize::try_from(n).unwrap_or(usize::MAX),
                given: out.len(),
            }));
        }
        self.apportion(n, counts)?;
        let mut slots = out.iter_mut();
        for (i, &c) in counts.iter().take(self.triangle_count()).enumerate() {
            for k in 0..c {
                // k < c, so the quotient is below 2^64 and `as u64` exact.
                let s = ((u128::from(k) << 64) | u128::from(shift)) / u128::from(c);
                if let Some(slot) = slots.next() {
                    *slot = self.sample_triangle(i, s as u64);
                }
            }
        }
        Ok(n as usize) // n ≤ out.len()
    }
}

/// The three positions of `tri`, or the first problem with them.
fn corners<V: Vertex>(positions: &[V], tri: &[u32; 3], i: usize) -> Result<[V; 3], MeshError> {
    let mut out = [V::ORIGIN; 3];
    for (slot, &index) in out.iter_mut().zip(tri) {
        let Some(&v) = usize::try_from(index).ok().and_then(|k| positions.get(k)) else {
            return Err(MeshError::IndexOutOfRange {
                triangle: i,
                index,
                positions: positions.len(),
            });
        };
        if !v.is_finite() {
            return Err(MeshError::NonFiniteVertex { vertex: index });
        }
        *slot = v;
    }
    Ok(out)
}

fn get_corners<V: Vertex>(positions: &[V], tri: &[u32; 3]) -> Option<[V; 3]> {
    let get = |k: u32| {
        usize::try_from(k)
            .ok()
            .and_then(|k| positions.get(k))
            .copied()
    };
    Some([get(tri[0])?, get(tri[1])?, get(tri[2])?])
}
