//! Spherical triangles: uniform (area-preserving) sampling of the directions a planar
//! triangle subtends, its inverse, solid angle and density, with `libm`; and a
//! low-discrepancy sampler driven by one `u32` that carries the Basu–Owen cells to the
//! sphere.
//!
//! | item | what |
//! |---|---|
//! | [`SphericalTriangle::new`] | three directions (any length) → a triangle, or [`SphericalTriangleError`] |
//! | [`SphericalTriangle::solid_angle`] | Van Oosterom–Strackee, `2·atan2(\|a·(b×c)\|, 1 + a·b + b·c + c·a)` |
//! | [`SphericalTriangle::sample`] / [`invert`](SphericalTriangle::invert) / [`pdf`](SphericalTriangle::pdf) | Arvo's map `[u32; 2]` ↔ unit direction, density `1/Ω` |
//! | [`SphericalTriangle::sample_f32`] / [`invert_f32`](SphericalTriangle::invert_f32) | the same map on `[f32; 2]` samples in `[0, 1)` |
//! | [`SphericalTriangle::sample_basu_owen`] / [`invert_basu_owen`](SphericalTriangle::invert_basu_owen) | `u32` ↔ unit direction, equal-area Basu–Owen cells |
//!
//! # Arvo's map, computed in `f64`
//!
//! Arvo (1995) samples the sub-triangle `(a, b, c')` of area `u0·Ω`, with `c'` on the arc
//! `a → c`, then the point along the arc `b → c'` with `1 - cos θ = u1·(1 - c'·b)`
//! (pbrt-v4 `SampleSphericalTriangle`). Inputs and results are `f32`; everything in
//! between is `f64` (the vertices normalized again in `f64`), rounded to `f32` once at
//! the end, so that rounding, not the construction, sets the accuracy. On top of that:
//!
//! - the arc length `b'` from `a` to `c'` comes from the area of a triangle with two
//!   sides and their included angle, `tan(Ω'/2) = tan(b'/2)·tan(c/2)·sin α / (1 +
//!   tan(b'/2)·tan(c/2)·cos α)`, solved for `b'`:
//!   `b' = 2·atan2(sin(Ω'/2)·(1 + a·b), |a×b|·sin(α - Ω'/2))`. Both arguments are
//!   non-negative (`α - Ω/2 = (α - β - γ + π)/2 > 0` for every spherical triangle), so
//!   there is no `cos β'` to come out of `[-1, 1]` or NaN (reported against pbrt-v4 as
//!   mmp/pbrt-v4#211), and the result is clamped to the side `[0, |ac|]`;
//! - every cross product and every point is formed from *differences* of nearby unit
//!   vectors (`a × (b - a)`, `c' = a + (cos b' - 1)·a + sin b'·t`), which keeps tiny
//!   triangles accurate instead of losing digits to cancellation;
//! - the sign of `a·(b×c)`, which says which side of the arcs the triangle is, is
//!   computed *exactly* (an expansion sum of the exact products of the `f32`
//!   coordinates): near a hemisphere it is far below any rounding error, and a wrong
//!   sign samples the other hemisphere (a fuzz finding put samples 0.94 rad outside);
//! - Arvo's construction is ill-conditioned where the arc `ac` passes near `-b`. When a
//!   side is longer than about 165.6° (its unit end points add up to less than 0.25),
//!   the vertices are relabelled cyclically so that this side is `ac`; samples then
//!   follow the relabelled construction (the orientation, the density and the cells
//!   are unchanged; [`vertices`](SphericalTriangle::vertices) keeps the caller's order).
//!
//! # The `f32` fast path
//!
//! A well-conditioned triangle ([`uses_f32_fast_path`](SphericalTriangle::uses_f32_fast_path))
//! has `f32` unit vertices normalized in `f32` and samples by the same construction in
//! `f32` (no `atan2`, `asin` or `cos` of an arc: one `sin`/`cos` pair, two square roots).
//! Its solid angle is `2·atan2f(|a·((b - a)×(c - a))|, 1 + a·b + b·c + c·a)` in `f32`;
//! its inverse runs the `f64` inverse on a setup rebuilt from the vertices.
//!
//! **Selection**, computed in `f32` on the unit `f32` vertices (`u = 2^-24`; every
//! margin is many times the rounding error of the quantity it tests, so what it
//! guarantees holds exactly for those vertices):
//!
//! | test | guarantees |
//! |---|---|
//! | every chord `\|v_i - v_j\|² ≥ 2^-18` | sides `≥ 1.95·10^-3` (disjoint from the planar fallback); `sin` of a side `≥ 2^-9.1` |
//! | every `\|v_i + v_j\|² ≥ 1` | sides `≤ 120°`: no relabelling, far from antipodal |
//! | `\|a·(b×c)\| ≥ 2^-3·(longest chord)²` | the sign is exact (its `f32` error is at most `21u·(longest chord)²`); the triangle is fat (height `≳ 2^-4` of its longest side), which bounds the solid angle's error (below) |
//! | `\|a·(b×c)\| + 14.25·(1 + a·b + b·c + c·a) ≥ 2^-10` | `2π - Ω ≥ 3`: with `d = 1 + a·b + b·c + c·a < 0`, `(2π - Ω)/2 = atan(\|det\|/\|d\|)` and `\|det\| > 14.25·\|d\| > tan(3/2)·\|d\|`; with `d ≥ 0`, `Ω ≤ π` |
//!
//! [`SphericalTriangle::new`] selects it; [`SphericalTriangle::new_precise`] never does
//! (the `f64` path for every triangle, bit-identical on every target and to `new`
//! before the fast path). The golden vectors record both: `spherical::*` lines through
//! `new_precise`, `spherical::fast::*` lines through `new` for the triangles that take
//! the fast path.
//!
//! Its three bounds (`u = 2^-24`, the triangle being the one of its `f32` unit
//! [`vertices`](SphericalTriangle::vertices)):
//!
//! | bound | what |
//! |---|---|
//! | [`FAST_PATH_BOUND`] = `18u ≈ 1.07·10^-6` rad | how far outside the triangle a sample can be |
//! | [`FAST_PATH_SAMPLE_BOUND`] = `40u ≈ 2.38·10^-6` rad | how far a sample can be from the exact map's sample of the same `u` |
//! | [`FAST_PATH_SOLID_ANGLE_BOUND`] = `40u ≈ 2.38·10^-6` | the relative error of [`solid_angle`](SphericalTriangle::solid_angle), and so of [`pdf`](SphericalTriangle::pdf) `= 1/Ω` (plus its rounding) |
//!
//! **Containment** does not rest on an error analysis of the construction: every result
//! is checked before it is returned, `fl(m̃_i·w) ≥ -T` with `T = 8u` for the three
//! inward unit edge normals `m̃_i`, and `|fl(w·w) - 1| ≤ 2^-20`; a result that fails (or
//! is NaN) is recomputed by the `f64` path. With `m` the exact unit normal of an edge
//! plane and `ŵ = w/|w|`:
//!
//! - `m̃`: each component of `v_i × v_j` is `(p1 - p2) + (e1 - e2)` from Dekker's exact
//!   products (`p + e = x·y`, Veltkamp's split, no FMA). When `p1 - p2` is exact
//!   (Sterbenz) the error is `u·|n_k| + 2u²`; otherwise `|e1 - e2| ≤ 4u·|p1 - p2|` and it is
//!   at most `2.01u·|n_k|`. With `|n| ≥ 2^-9.1` the `2u²` and underflow terms are below
//!   `0.001u·|n|`, so the direction is within `2.01u`; `v/√fl(v·v)` adds `3.5u`:
//!   `|m̃ - m| ≤ 5.6u < 6.6u`.
//! - the check's dot product: `|fl(m̃·w) - m̃·w| ≤ γ3·|m̃|·|w| ≤ 3.0001u·|w|`.
//! - `m·ŵ ≥ -T·(1 + 2^-19.9) - 3.0001u - 6.6u > -17.7u`, using `|w| ≥ 1 - 2^-20.9`.
//!
//! The triangle being fat and far from a hemisphere, `m_i·w ≥ -18u` is the
//! `18u`-neighbourhood of the triangle and nothing else.
//!
//! **The sample** (to first order in `u`). The construction computes `c'` on the arc
//! `a → c` (from `Ω' = u0·Ω`, `sin α`, `cos α`, `1 + a·b`, `|a×b|` and the tangent at
//! `a`), then `w = (1 - 2u1·q)·b + √(u1·(1 - u1·q)/(1 - q))·e` with `d = c' - b`,
//! `q = |d|²/4 = sin²(φ/2)` (`φ = |bc'|`) and `e = d - (d·b)·b`, `|e| = sin φ`. Two
//! quantities set the conditioning:
//!
//! - `1 - q = |c' + b|²/4`, which `√(1 - q)` divides: an error `δq` of `q` moves `w`
//!   by `sin θ·δq/(2(1 - q))` (`θ = |bw|`). `q` is a rounded sum of squares of
//!   rounded differences, `δq ≤ 5u·q`. Over the triangles the rule selects (sides up to
//!   120°, `2π - Ω ≥ 3`), `q ≤ 0.8625`: the arc `ac` comes closest to `-b` when
//!   `|ab| = |bc| = 120°` and the deficit is at its limit (the maximum of `q` over the
//!   arc, a maximization over the apex angle and the two sides at `b`; it grows to
//!   `0.980` at a deficit of 1). So this term is at most `2.5u·0.8625/0.1375 ≤ 15.7u`.
//! - `sin θ/sin φ ≤ 1.46`: an error of `c'` or of `e` across the arc `b → c'` turns
//!   it by at most its size over `sin φ`, which moves `w` by that times `sin θ`; with
//!   `θ ≤ φ` the ratio is at most 1 for `φ ≤ π/2`, and beyond it `sin φ = 2√(q(1 - q))
//!   ≥ 2√(0.8625·0.1375) = 0.69`. An error along the arc moves `θ` by at most itself
//!   (`dθ/dφ = √u1·cos(φ/2)/cos(θ/2) ≤ 1`). So the errors of `c'` (`≤ 8u`: `b'` from
//!   `x`, `y` to `3u`, the tangent to `4u`, the sum to `1u`) and of `e` (`≤ 5u`) move
//!   `w` by at most `1.46·13u ≤ 19u`.
//!
//! The square roots, the division, the final sum and the Newton step to unit length add
//! at most `5u`: `15.7u + 19u + 5u < 40u` = [`FAST_PATH_SAMPLE_BOUND`]. Errors of `Ω`
//! and of `sin α` enter `Ω'` and `b'` together (both scale with `|a·(b×c)|`) and cancel
//! to first order on thin triangles; on fat ones they are a few `u`, inside the
//! allowance of `c'`.
//!
//! **The solid angle** (to first order). With `L` the longest chord, `n = (b - a)×(c -
//! a)` and `y = |a·n| ≥ L²/8` (the fatness test), the differences `b - a` and `c - a`
//! (each component within `u` of itself) move `y` by at most `u·(|b - a|·|a×c| + |c -
//! a|·|a×b|) ≤ 2u·L²`, and the products of the cross product, weighted by `|a_i|`, by at
//! most `√2·u·|b - a|·|c - a| ≤ 1.42u·L²`: `3.42u·L²/y ≤ 27.4u` relative, the term that
//! grows as the fatness limit falls (`219u` at a limit of `2^-6`). The roundings of the cross product's differences and
//! of the dot product, the `f32` vertices' lengths (within `3.5u` of 1), the error of `x
//! = 1 + a·b + b·c + c·a` (which enters `Ω = 2·atan2(y, x)` as `sin(Ω/2)·δx/r` with `r =
//! √(x² + y²) = 4·∏cos(s_i/2) ≥ 0.69` here) and `atan2f` (`2u`) add a budget of `12.6u`
//! (a count of the operations at their typical alignment, not their worst one):
//! `27.4u + 12.6u = 40u` = [`FAST_PATH_SOLID_ANGLE_BOUND`]. Measurements of all three
//! bounds, on generated triangles around every threshold of the rule, are in
//! `docs/spherical-accuracy.md`.
//!
//! # Fallbacks
//!
//! - **Tiny and degenerate triangles.** When every side is shorter than
//!   [`PLANAR_FALLBACK_MAX_SIDE`] (chord length), and when the three directions lie on
//!   one great circle (`a·(b×c) = 0` exactly), `sample` uses the small-triangle limit of
//!   the same construction on the planar triangle `abc`: `c' = (1 - u0)·a + u0·c`,
//!   `p = b + √u1·(c' - b)`, normalized. It is area-uniform on the planar triangle, so
//!   its solid-angle density varies across the triangle by less than `side²/2 < 5·10^-7`
//!   relative, and [`pdf`](SphericalTriangle::pdf) reports its exact density,
//!   `2·(a·(b×c))² / (N·w)³` with `N = (b - a)×(c - a)`. Because it is the limit of
//!   Arvo's map, the cell structure of
//!   [`sample_basu_owen`](SphericalTriangle::sample_basu_owen) carries over. The
//!   fallback is chosen by size, not by solid angle: a long sliver of tiny solid angle
//!   keeps Arvo's map, where the planar projection would not be uniform.
//! - **Near a hemisphere.** pbrt-v4 switches to area sampling above 6.22 sr because its
//!   `cos β'` can be NaN there. The formula above cannot, and in `f64` Arvo's map stays
//!   accurate (uniform and inside, chi-square tested at `2π - 2·10^-3`) down to a
//!   deficit `2π - Ω` of [`HEMISPHERE_FALLBACK_MAX_DEFICIT`] (`2^-26`). Below that the
//!   triangle *is* a hemisphere to within its deficit, far below `f32`'s `6·10^-8` rad,
//!   and `sample` samples that hemisphere (Archimedes: height `u1`, azimuth `2π·u0`),
//!   with density `1/Ω`. [`hemisphere_deficit`](SphericalTriangle::hemisphere_deficit)
//!   gives `2π - Ω` without cancellation.
//! - **Antipodal vertices.** Two vertices antipodal to within [`ANTIPODAL_MAX_CHORD`]
//!   (about `2^-30` rad, exactly antipodal ones included) leave the triangle undefined
//!   at `f64` precision (which lune it is depends on lower digits). It is then
//!   [degenerate](SphericalTriangle::is_degenerate): solid angle and density `0` (as
//!   pbrt), samples on the path along the other two sides, inverse `[0, 0]`.
//!
//! # Accuracy: how far outside a sample can be
//!
//! A sample is a unit `f32` direction (to `f32` rounding) that lies inside the triangle
//! or within this many radians of it, with `s` the smallest `sin` of a side and
//! `δ = 2π - Ω`:
//!
//! | construction | bound (rad) |
//! |---|---|
//! | Arvo's map in `f32` (fast path) | [`FAST_PATH_BOUND`] = `18·2^-24` |
//! | Arvo's map | `2^-24 + 2^-46·(1/s + 2π/δ)` |
//! | hemisphere fallback | `2^-24 + 2^-46 + 2δ` |
//! | planar fallback | `2^-24 + 2^-46` |
//!
//! Where it comes from: the final rounding of the three coordinates to `f32` moves a
//! unit vector by at most `√3·2^-25 < 2^-24`. The `f64` steps (a few dozen operations,
//! each within `2^-53` relative) are amplified only where the construction is
//! ill-conditioned: the great circle of a side is found from its end points to
//! `2^-53/s`, and near a hemisphere `c'` sits within about `δ` of `-b`, so the direction
//! of the arc `b → c'` is known to `2^-53/δ`; `2^-46 = 128·2^-53` covers the operation
//! count. The hemisphere fallback adds the slivers by which a triangle of deficit `δ`
//! differs from its hemisphere (each side's plane is within `δ` of the plane through
//! the vertices). The planar fallback samples the cone over the planar triangle, which
//! *is* the spherical triangle. For ordinary triangles the bound is `2^-24 + 2^-46·(1/s
//! + 2π/δ) ≈ 6·10^-8` rad; it exceeds `10^-6` only for a side within `10^-8` of `π` or a
//! deficit below `10^-7` (which the hemisphere fallback takes from `1.5·10^-8`).
//!
//! Tested (`tests/invariants/spherical.rs`, run by the property tests and by the fuzz
//! target `spherical` on every input): every sample of a grid of `u` and of the first
//! Basu–Owen samples lies within exactly this bound, for arbitrary `f32` vertices, with
//! the orientation taken from exact rational arithmetic; `tests/spherical_mapping.rs`
//! scans the fuzz findings on a 400 × 400 grid and near-hemisphere and near-antipodal
//! families down to `δ = 10^-12`.
//!
//! # The low-discrepancy sampler
//!
//! `u32` → [`basu_owen::sample`](crate::basu_owen::sample) (a point of the reference triangle, the centroid of
//! its level-16 cell) → [`low_distortion::invert`](crate::low_distortion::invert) (triangle → unit square, exact,
//! Jacobian 2 on each half) → [`SphericalTriangle::sample`] (Arvo: square → spherical
//! triangle, uniform in solid angle). Each map preserves area up to a constant factor,
//! so the image of a level-`k` Basu–Owen cell is a spherical cell of solid angle
//! exactly `Ω/4^k`, and `4^k` base-4 van der Corput samples put one point in each of the
//! `4^k` equal-solid-angle cells.
//!
//! **Preserved:** the nested equal-area partition, one point per cell for van der
//! Corput blocks, and therefore the stratification of any integrand.
//! **Not preserved:** cell shapes (the cells are curved quadrilaterals and triangles,
//! not spherical sub-triangles; the low-distortion fold keeps them compact), the
//! centroid (points sit at the image of the planar centroid, not the spherical one),
//! and exactness: the square point enters Arvo's map with all 32 bits (in `f64`), but
//! the direction comes out as `f32`, so the inverse recovers the cell only to the level
//! an `f32` direction resolves (about 11 of the 16 base-4 digits for solid angles
//! 0.1–6 sr; fewer for slivers and near-hemisphere triangles, where the inverse is
//! ill-conditioned). In the planar fallback the cells are equal in area on the planar
//! triangle, equal in solid angle to `5·10^-7` relative.
//!
//! # Accuracy of the inverse
//!
//! [`invert_f32`](SphericalTriangle::invert_f32) also computes in `f64` and rounds
//! `[u0, u1]` to `f32` once ([`invert`](SphericalTriangle::invert) floors the same
//! `f64` values to the 0.32 grid). Against an independent `f64` inverse of Arvo's
//! construction on the same `f32` direction, its `u0` is within
//! `2^-23 + 2^-50/(2π - Ω)²` (tested at the worst points near a hemisphere: `u1` near 1,
//! where `w` lies near the arc `ac` close to `-b`). Measured: the `f32` rounding (`6·10^-8`) down to `2π - Ω = 10^-4`,
//! `1.2·10^-7` at `10^-5`, `8.7·10^-7` at `10^-6`
//! (`cargo test --test spherical_mapping inverse_near -- --nocapture`). What remains is
//! the conditioning of the question itself: an `f32` direction is only known to
//! `6·10^-8` rad, and near a hemisphere that moves `u0` by up to about `10^-7/(2π - Ω)`.
//!
//! # Accuracy and edge cases
//!
//! Results are unit vectors (to `f32` rounding) in the closed triangle within the bound
//! above. Samples are clamped into `[0, 1)` (NaN to 0). Vertices must be finite and non-zero
//! ([`SphericalTriangleError`]); they need not be unit length. Two antipodal or
//! coincident vertices give a degenerate triangle: solid angle 0, density 0 (as pbrt),
//! and samples on the arc or point it collapses to (antipodal to within
//! [`ANTIPODAL_MAX_CHORD`] counts as antipodal). A spherical triangle is always the
//! smaller one, inside a hemisphere.
//!
//! # Example
//!
//! ```
//! use trisample::spherical::SphericalTriangle;
//!
//! // The octant x, y, z ≥ 0, as seen from the origin: solid angle π/2.
//! let t = SphericalTriangle::new([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])?;
//! assert!((t.solid_angle() - core::f32::consts::FRAC_PI_2).abs() < 1e-6);
//! // Arvo's map: a 2-D sample to a unit direction, uniform in solid angle.
//! // Samples are 0.32 fixed point, as for the planar maps: [1 << 30, 1 << 31] is (1/4, 1/2).
//! let w = t.sample([1 << 30, 1 << 31]);
//! assert!(w.iter().all(|&x| x > 0.0));
//! assert_eq!(t.pdf(w), 1.0 / t.solid_angle());
//! let u = t.invert(w);
//! assert!(u[0].abs_diff(1 << 30) < 1 << 16 && u[1].abs_diff(1 << 31) < 1 << 16);
//! // The f32 façade: the same map on floats in [0, 1) (bit for bit on this sample).
//! assert_eq!(t.sample_f32([0.25, 0.5]), w);
//! let v = t.invert_f32(w);
//! assert!((v[0] - 0.25).abs() < 1e-5 && (v[1] - 0.5).abs() < 1e-5);
//! // One u32 through the Basu–Owen cells, and back to its level-8 cell.
//! let d = t.sample_basu_owen(0x1234_5678);
//! assert_eq!(t.invert_basu_owen(d) >> 16, 0x1234);
//! # Ok::<(), trisample::spherical::SphericalTriangleError>(())
//! ```

mod arvo;
mod basu_owen;
mod fast;
mod hemisphere;
mod orientation;

use crate::vector::{self, V3, cross, dot, length, narrow, normalize, sub, tangent_towards, widen};

/// When every side (as a chord of the unit sphere) is shorter than this,
/// [`SphericalTriangle::sample`] uses the planar small-triangle limit of Arvo's map (see
/// the [module docs](self)).
pub const PLANAR_FALLBACK_MAX_SIDE: f32 = 1e-3;

/// When the solid angle is within this of `2π` (steradians), [`SphericalTriangle::sample`]
/// samples the hemisphere the triangle fills instead of running Arvo's map, whose
/// `f64` evaluation loses accuracy as `2^-53/(2π - Ω)` there (see the [module
/// docs](self)). `2^-26 ≈ 1.5·10^-8`: at that deficit both errors are about `10^-8` rad.
pub const HEMISPHERE_FALLBACK_MAX_DEFICIT: f64 = 1.0 / 67_108_864.0;

/// Two vertices whose unit vectors add up to less than this (in `f64`), that is,
/// antipodal to within about `2^-30` rad, make a degenerate triangle: which of the
/// lunes between them the triangle is, and its solid angle, depend on digits below
/// `f64`'s resolution. [`SphericalTriangle::sample`] then returns points on the two
/// other sides (the path from one of them through the third vertex to the other),
/// which lie in the triangle whichever lune it is.
pub const ANTIPODAL_MAX_CHORD: f64 = 1.0 / 1_073_741_824.0;

/// A side whose unit end points add up to less than this (a side longer than about
/// 165.6°) is made the side `ac` of Arvo's construction (module docs).
const NEAR_ANTIPODAL_CHORD: f64 = 0.25;

/// How far outside the triangle (radians) a sample of the `f32` fast path can be:
/// `18·2^-24 ≈ 1.07·10^-6` (the check's tolerance `8·2^-24`, its own rounding
/// `3·2^-24` and the error of its edge normals `6.6·2^-24`; derivation in the [module
/// docs](self#the-f32-fast-path)). How far a sample can be from the exact map's is
/// [`FAST_PATH_SAMPLE_BOUND`]. See [`SphericalTriangle::uses_f32_fast_path`].
pub const FAST_PATH_BOUND: f64 = 18.0 / 16_777_216.0;

/// How far (radians) a sample of the `f32` fast path can be from the exact map's sample
/// of the same `u` (Arvo's map on the triangle's `f32` unit
/// [`vertices`](SphericalTriangle::vertices)): `40·2^-24 ≈ 2.38·10^-6`, a first-order
/// bound from the selection rule's side and deficit limits (the arc `ac` stays away from
/// `-b`); derivation in the [module docs](self#the-f32-fast-path). Applies to
/// [`SphericalTriangle::sample`] wherever
/// [`uses_f32_fast_path`](SphericalTriangle::uses_f32_fast_path) is true; the `f64`
/// path's samples are the exact map's to within the rounding of their result to `f32`.
pub const FAST_PATH_SAMPLE_BOUND: f64 = 40.0 / 16_777_216.0;

/// The relative error of the `f32` fast path's solid angle
/// ([`SphericalTriangle::solid_angle`], and so of [`SphericalTriangle::pdf`] `= 1/Ω`)
/// against the exact solid angle of the triangle's `f32` unit
/// [`vertices`](SphericalTriangle::vertices): `40·2^-24 ≈ 2.38·10^-6`, a first-order
/// bound from the selection rule's fatness limit (the cancellation in `a·((b - a)×(c -
/// a))`); derivation in the [module docs](self#the-f32-fast-path). Applies wherever
/// [`uses_f32_fast_path`](SphericalTriangle::uses_f32_fast_path) is true; the `f64`
/// path's solid angle is the exact one rounded to `f32`.
pub const FAST_PATH_SOLID_ANGLE_BOUND: f64 = 40.0 / 16_777_216.0;

/// The largest `f32` below `2π` (the `f32` nearest `2π`, `TAU`, is above it).
const TWO_PI_BELOW: f32 = core::f32::consts::TAU.next_down();

/// Why three directions do not make a spherical triangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum SphericalTriangleError {
    /// A vertex coordinate is NaN or infinite.
    NonFinite,
    /// A vertex is the zero vector (it has no direction).
    ZeroLength,
}

impl core::fmt::Display for SphericalTriangleError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            Self::NonFinite => "a vertex coordinate is NaN or infinite",
            Self::ZeroLength => "a vertex is the zero vector",
        })
    }
}

impl core::error::Error for SphericalTriangleError {}

/// Which construction [`SphericalTriangle::sample`] runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
enum Method {
    /// Arvo's map, in `f64`.
    Arvo,
    /// The planar small-triangle limit (tiny or degenerate triangles).
    Planar,
    /// The hemisphere the triangle fills to within [`HEMISPHERE_FALLBACK_MAX_DEFICIT`].
    Hemisphere,
    /// Vertices `i` and `j` antipodal to within [`ANTIPODAL_MAX_CHORD`]: degenerate,
    /// sampled on the path `i → k → j` along the other two sides.
    Antipodal(u8, u8, u8),
}

/// The spherical triangle spanned by three directions, with what sampling needs
/// precomputed (in `f64`, from the `f32` unit vertices, which define the triangle).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SphericalTriangle {
    /// The unit vertices as `f32`; `a`, `b`, `c` are the same directions normalized
    /// again in `f64`, possibly relabelled cyclically (see `new`).
    vertices: [[f32; 3]; 3],
    a: V3,
    b: V3,
    c: V3,
    /// Solid angle Ω (Van Oosterom–Strackee), and `2π - Ω` computed without cancellation.
    area: f64,
    deficit: f64,
    /// The angle at vertex `a`.
    alpha: f64,
    /// `1 + a·b` and `|a × b|`: `tan(c/2)` as a ratio, for the arc length `b'`.
    one_plus_ab: f64,
    sin_ab: f64,
    /// The side `|ac|` (radians), `sin |ac|`, `cos |ac|` and the unit tangent at `a`
    /// towards `c`.
    side_ac: f64,
    sin_ac: f64,
    cos_ac: f64,
    t_ac: V3,
    /// `a·(b×c)` in `f64`, and its sign computed exactly (`±1`, or `0` for three
    /// directions on one great circle): the `f64` value's sign is wrong when `|a·(b×c)|`
    /// is below its rounding error, and a wrong sign is the other hemisphere.
    det: f64,
    orientation: f64,
    normal: V3,
    method: Method,
    /// The `f32` fast path's setup, for well-conditioned triangles.
    fast: Option<fast::Fast>,
}

/// The errors [`SphericalTriangle::new`] and [`SphericalTriangle::new_precise`] share.
fn validate(vertices: [[f32; 3]; 3]) -> Result<(), SphericalTriangleError> {
    if !vertices.iter().flatten().all(|x| x.is_finite()) {
        return Err(SphericalTriangleError::NonFinite);
    }
    if vertices.iter().any(|v| v.iter().all(|&x| x == 0.0)) {
        return Err(SphericalTriangleError::ZeroLength);
    }
    Ok(())
}

impl SphericalTriangle {
    /// The spherical triangle spanned by the directions `a`, `b`, `c` (normalized here,
    /// and rounded to `f32`: [`vertices`](Self::vertices) are the triangle sampled).
    /// A well-conditioned triangle takes the [`f32` fast path](self#the-f32-fast-path)
    /// (within [`FAST_PATH_BOUND`], [`FAST_PATH_SAMPLE_BOUND`] and
    /// [`FAST_PATH_SOLID_ANGLE_BOUND`]); [`new_precise`](Self::new_precise) never does.
    ///
    /// # Errors
    /// [`SphericalTriangleError::NonFinite`] when a coordinate is NaN or infinite,
    /// [`SphericalTriangleError::ZeroLength`] when a vertex is zero. Degenerate
    /// (collinear, coincident, antipodal) triangles are accepted (module docs).
    pub fn new(vertices: [[f32; 3]; 3]) -> Result<Self, SphericalTriangleError> {
        validate(vertices)?;
        // The fast path: f32 unit vertices, and the selection rule on them.
        let quick = vertices.map(fast::unit_any);
        if let Some(f) = fast::Fast::new(quick) {
            return Ok(Self::fast(quick, f));
        }
        Self::precise_checked(vertices)
    }

    /// The spherical triangle spanned by `a`, `b`, `c` on the `f64` path only, never
    /// the [`f32` fast path](self#the-f32-fast-path):
    /// [`uses_f32_fast_path`](Self::uses_f32_fast_path) is `false`, and every result of
    /// [`sample`](Self::sample), [`invert`](Self::invert),
    /// [`sample_basu_owen`](Self::sample_basu_owen) and [`solid_angle`](Self::solid_angle)
    /// is computed in `f64` and rounded to `f32` once ([`pdf`](Self::pdf) is `1/Ω` of
    /// that rounded solid angle, in `f32`, off the planar fallback), within
    /// the `f64` constructions' [containment
    /// bound](self#accuracy-how-far-outside-a-sample-can-be) (`2^-24 + 2^-46·(1/s +
    /// 2π/δ)` for Arvo's map, about `6·10^-8` rad for an ordinary triangle, where the
    /// fast path's is [`FAST_PATH_BOUND`], `1.07·10^-6`, and its samples and solid
    /// angle are within [`FAST_PATH_SAMPLE_BOUND`] and [`FAST_PATH_SOLID_ANGLE_BOUND`]
    /// of the exact ones). Its vertices are normalized in `f64`, and its outputs are
    /// bit-identical on every target and equal to those `new` gave before the fast
    /// path; the golden vectors' `spherical::*` lines are computed through it.
    ///
    /// Prefer it when results must match the `f64` path or another build bit for bit
    /// (golden files, lock-step simulations, caches keyed by sample), or when the
    /// tighter bounds matter more than speed. [`new`](Self::new) is faster where `f64`
    /// is slow (costs in `docs/spherical-accuracy.md`); for a triangle the fast path
    /// rejects, the two constructors give the same triangle.
    ///
    /// # Errors
    /// As [`new`](Self::new): [`SphericalTriangleError::NonFinite`] when a coordinate
    /// is NaN or infinite, [`SphericalTriangleError::ZeroLength`] when a vertex is zero.
    pub fn new_precise(vertices: [[f32; 3]; 3]) -> Result<Self, SphericalTriangleError> {
        validate(vertices)?;
        Self::precise_checked(vertices)
    }

    /// The `f64` path from validated vertices: normalized in `f64` (no `f32` input
    /// overflows or underflows when squared there), rounded to `f32`, then
    /// [`precise`](Self::precise).
    fn precise_checked(vertices: [[f32; 3]; 3]) -> Result<Self, SphericalTriangleError> {
        let unit = |v| {
            normalize(widen(v))
                .map(narrow)
                .ok_or(SphericalTriangleError::ZeroLength)
        };
        let [a, b, c] = vertices;
        Ok(Self::precise([unit(a)?, unit(b)?, unit(c)?]))
    }

    /// A fast-path triangle: the `f32` setup, and of the `f64` fields only what the
    /// accessors read (`area`, `deficit`, `orientation`, `method`); the others are
    /// built by [`precise`](Self::precise) when needed (the inverse, and a sample the
    /// fast path's check rejects).
    fn fast(vertices: [[f32; 3]; 3], f: fast::Fast) -> Self {
        let (area, deficit, orientation) = f.area_deficit_orientation();
        Self {
            vertices,
            a: [0.0; 3],
            b: [0.0; 3],
            c: [0.0; 3],
            area,
            deficit,
            alpha: 0.0,
            one_plus_ab: 0.0,
            sin_ab: 0.0,
            side_ac: 0.0,
            sin_ac: 0.0,
            cos_ac: 0.0,
            t_ac: [0.0; 3],
            det: 0.0,
            orientation,
            normal: [0.0; 3],
            method: Method::Arvo,
            fast: Some(f),
        }
    }

    /// The `f64` setup of the triangle with these unit `f32` vertices (no fast path).
    pub(crate) fn precise(vertices: [[f32; 3]; 3]) -> Self {
        // Unit to f64 precision, for the antipode test (|v + w| = 2·cos(|vw|/2)).
        let hat = vertices.map(|v| normalize(widen(v)).unwrap_or([0.0; 3]));
        let chord = |i: usize, j: usize| length(vector::add(hat[i], hat[j]));
        // Arvo's construction is ill-conditioned where the arc a → c passes near -b. A
        // side near π is made the side ac (a cyclic relabelling keeps the orientation),
        // so that the third vertex, b, is not near the antipode of either end.
        let (chords, rotation) = {
            let c = [chord(0, 1), chord(1, 2), chord(2, 0)];
            let most = if c[0] <= c[1] && c[0] <= c[2] {
                0
            } else if c[1] <= c[2] {
                1
            } else {
                2
            };
            // Pair (0, 1) becomes (c, a): a = v1, b = v2, c = v0; pair (1, 2): a = v2.
            let rotation = if c[most] < NEAR_ANTIPODAL_CHORD {
                (most + 1) % 3
            } else {
                0
            };
            (c, rotation)
        };
        // The formulas below assume unit vectors: the f32 vertices are unit only to
        // about 2^-24, which would put samples that far past the far side.
        let [a, b, c] = [0, 1, 2].map(|k| hat[(k + rotation) % 3]);
        // Two vertices antipodal to within f64 precision: degenerate (see the docs of
        // ANTIPODAL_MAX_CHORD); the path for the samples in the relabelled order.
        let antipodal = chords
            .iter()
            .position(|&x| x < ANTIPODAL_MAX_CHORD)
            .map(|pair| {
                let (i, j) = (pair, (pair + 1) % 3);
                let k = 3 - i - j;
                let relabel = |v: usize| ((v + 3 - rotation) % 3) as u8;
                (relabel(i), relabel(j), relabel(k))
            });
        let (ab, ac) = (sub(b, a), sub(c, a));
        // a·(b×c) = a·((b - a)×(c - a)): the differences keep small triangles accurate.
        // Its magnitude in f64, its sign exact: a wrong sign is the other hemisphere.
        let normal = cross(ab, ac);
        let sign = orientation::orientation(vertices[0], vertices[1], vertices[2]);
        let det = dot(a, normal);
        let denom = 1.0 + dot(a, b) + dot(b, c) + dot(c, a);
        // Van Oosterom–Strackee. With det = 0 (the three directions on one great circle)
        // atan2(0, denom) is π when denom < 0, a "hemisphere" that the arcs do not bound
        // (either half would do): such a triangle is degenerate, with zero solid angle.
        let (area, deficit) = if sign == 0.0 || antipodal.is_some() {
            (0.0, core::f64::consts::TAU)
        } else {
            // 2π - 2·atan2(y, x) = 2·atan2(y, -x) for y > 0: no cancellation near 2π.
            let y = det.abs();
            (2.0 * libm::atan2(y, denom), 2.0 * libm::atan2(y, -denom))
        };
        // α = angle between a×b and a×c; |(a×b)×(a×c)| = |a·(b×c)|.
        let (n_ab, n_ac) = (cross(a, ab), cross(a, ac));
        let alpha = libm::atan2(det.abs(), dot(n_ab, n_ac));
        let sin_ab = length(n_ab);
        let one_plus_ab = 0.5 * dot(vector::add(a, b), vector::add(a, b));
        let sin_ac = length(n_ac);
        let cos_ac = dot(a, c);
        let side_ac = libm::atan2(sin_ac, cos_ac);
        let t_ac = tangent_towards(a, c).unwrap_or([0.0; 3]);
        let longest = length(ab).max(length(ac)).max(length(sub(c, b)));
        let method = if let Some((i, j, k)) = antipodal {
            Method::Antipodal(i, j, k)
        } else if longest < f64::from(PLANAR_FALLBACK_MAX_SIDE) || sign == 0.0 || t_ac == [0.0; 3] {
            Method::Planar
        } else if deficit < HEMISPHERE_FALLBACK_MAX_DEFICIT {
            Method::Hemisphere
        } else {
            Method::Arvo
        };
        Self {
            vertices,
            a,
            b,
            c,
            area,
            deficit,
            alpha,
            one_plus_ab,
            sin_ab,
            side_ac,
            sin_ac,
            cos_ac,
            t_ac,
            det,
            orientation: sign,
            normal,
            method,
            fast: None,
        }
    }

    /// The unit vertices `[a, b, c]`.
    #[must_use]
    pub const fn vertices(&self) -> [[f32; 3]; 3] {
        self.vertices
    }

    /// The solid angle (steradians, Van Oosterom–Strackee, computed in `f64`, or in
    /// `f32` on the fast path), rounded to `f32` and kept in `[0, 2π)`.
    #[must_use]
    #[allow(clippy::cast_possible_truncation)] // rounding to f32 is the point
    pub fn solid_angle(&self) -> f32 {
        // The f32 nearest a solid angle just below 2π can be TAU, which is above 2π.
        (self.area as f32).min(TWO_PI_BELOW)
    }

    /// `2π - Ω` in `f64`, computed without cancellation (`2·atan2(|a·(b×c)|, -d)` with
    /// `d = 1 + a·b + b·c + c·a`): how close the triangle is to a hemisphere. `2π` for a
    /// degenerate triangle.
    #[must_use]
    pub const fn hemisphere_deficit(&self) -> f64 {
        self.deficit
    }

    /// Whether [`sample`](Self::sample) uses the planar fallback (every side shorter
    /// than [`PLANAR_FALLBACK_MAX_SIDE`], or degenerate) instead of Arvo's map.
    #[must_use]
    pub const fn uses_planar_fallback(&self) -> bool {
        matches!(self.method, Method::Planar)
    }

    /// Whether the triangle is degenerate: its directions lie on one great circle
    /// (`a·(b×c) = 0` exactly), or two of them are antipodal to within
    /// [`ANTIPODAL_MAX_CHORD`]. Its solid angle and density are then `0`, and samples
    /// lie on its sides.
    #[must_use]
    pub const fn is_degenerate(&self) -> bool {
        self.orientation == 0.0 || matches!(self.method, Method::Antipodal(..))
    }

    /// Whether [`sample`](Self::sample) and [`sample_basu_owen`](Self::sample_basu_owen)
    /// run Arvo's map in `f32` (a well-conditioned triangle, see the [module
    /// docs](self)); their samples are then within [`FAST_PATH_BOUND`] of the triangle
    /// and within [`FAST_PATH_SAMPLE_BOUND`] of the exact map's, and
    /// [`solid_angle`](Self::solid_angle) within [`FAST_PATH_SOLID_ANGLE_BOUND`]
    /// (relative) of the exact one.
    #[must_use]
    pub const fn uses_f32_fast_path(&self) -> bool {
        self.fast.is_some()
    }

    /// Whether [`sample`](Self::sample) samples the hemisphere the triangle fills
    /// ([`hemisphere_deficit`](Self::hemisphere_deficit) below
    /// [`HEMISPHERE_FALLBACK_MAX_DEFICIT`]) instead of Arvo's map.
    #[must_use]
    pub const fn uses_hemisphere_fallback(&self) -> bool {
        matches!(self.method, Method::Hemisphere)
    }
}
