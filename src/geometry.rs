//! The one geometry kernel of world-space triangles: area, normal and the barycentrics of
//! a projection, for `f32` and `i32` vertices in any dimension. [`Triangle`],
//! [`FixedTriangle`], [`Mesh`] and [`light_choice`] all use it (and through them the C
//! library and the npm package), so a thin triangle has one area everywhere.
//!
//! Everything is built on the 2×2 minors `m_ij = e0_i·e1_j − e0_j·e1_i` of the edges
//! `e0 = A − C`, `e1 = B − C` (the components of the cross product in 3-D), never on the
//! Gram form `|e0|²·|e1|² − (e0·e1)²`, whose subtraction cancels for thin triangles
//! (`[[1, 0, 0], [1, 1e-9, 0], [0, 0, 0]]` would have area 0). By
//! Lagrange's identity `|e0|²·|e1|² − (e0·e1)² = Σ_{i<j} m_ij²`, and by Cauchy–Binet the
//! least-squares barycentrics are ratios of sums of products of minors.
//!
//! # Error bound (`f32` vertices)
//!
//! Let `u = 2^-53`. Each coordinate difference of two `f32` is computed in `f64` and is
//! exact unless the two magnitudes are more than about `2^29` apart (then it is rounded
//! once, relative error `≤ u`). Each minor is computed by Kahan's FMA algorithm,
//! relative error `≤ 2u` on its inputs (Jeannerod, Louvet and Muller, *Further analysis
//! of Kahan's algorithm for the accurate computation of 2×2 determinants*, Math. Comp.
//! 2013), so an exact minor of zero is exactly zero. With `K = |e0|·|e1| / |e0 × e1|`
//! (`1/sin` of the angle at `C`), the computed `2·area = √(Σ m_ij²)` is within
//!
//! `(4 + n/2 + 3·K·[a difference was rounded]) · u` relative, `n = N(N−1)/2` minors,
//!
//! of the exact value (the `3K` term: `√2·|e0||e1|` bounds the minors' sensitivity to
//! the rounded differences, doubled for the two factors, plus second-order terms).
//! [`Triangle::area`](crate::Triangle::area) rounds that to `f32`, adding `2^-24`: for
//! 3-D vertices the bound is `2^-24 + (5.5 + 3K)·2^-53`, which is below `4·10^-7` for a
//! triangle whose height is `10^-9` of its base (`K ≈ 10^9`) and below `6.1·10^-8`
//! whenever the differences are exact. (An area in `f32`'s subnormal range, below
//! `2^-126`, is rounded absolutely instead: within `2^-150`; below that it is `0`.) `tests/world_triangle.rs` checks it against exact
//! rational arithmetic, and `fuzz/fuzz_targets/area.rs` on random vertices.
//!
//! Nothing overflows or underflows in `f64`: differences of finite `f32` are below
//! `2^129` and multiples of `2^-149`, so products lie in `[2^-298, 2^258]`, minors'
//! squares below `2^520`, and the FMA's error terms are exact.
//!
//! # `i32` vertices
//!
//! Differences (below `2^32`) and minors (below `2^65`) are exact in `i128`. Each minor
//! is then rounded once to `f64`, squared and summed: the area is within
//! `(3 + n)·u` relative (below `10^-15` in 3-D).
//!
//! A triangle is degenerate exactly when every minor is zero (collinear or coincident
//! vertices), or, for `f32`, when its area underflows.
//!
//! [`Triangle`]: crate::Triangle
//! [`FixedTriangle`]: crate::FixedTriangle
//! [`Mesh`]: crate::Mesh
//! [`light_choice`]: crate::light_choice

/// `a·b − c·d` by Kahan's algorithm: `w = c·d` rounded, `e = w − c·d` exactly (an FMA),
/// `f = a·b − w` rounded once (an FMA), result `f + e`. Invariant: relative error at most
/// `2u` for finite inputs whose products neither overflow nor lose bits to underflow
/// (true for every input here: module docs); exact zero when `a·b = c·d` exactly.
#[inline]
fn det2(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let w = c * d;
    let e = libm::fma(-c, d, w);
    let f = libm::fma(a, b, -w);
    f + e
}

/// `a − b` per coordinate, in `f64`. (Zipped iterators, not indices: at opt-level "s"
/// an index in an `array::from_fn` closure kept its bounds check, a panic path the
/// no-panic link check found.)
#[inline]
fn sub<const N: usize>(a: &[f32; N], b: &[f32; N]) -> [f64; N] {
    let mut out = [0.0; N];
    for ((o, x), y) in out.iter_mut().zip(a).zip(b) {
        *o = f64::from(*x) - f64::from(*y);
    }
    out
}

/// The edges `e0 = A − C`, `e1 = B − C` in `f64`.
#[inline]
fn edges<const N: usize>(v: &[[f32; N]; 3]) -> [[f64; N]; 2] {
    [sub(&v[0], &v[2]), sub(&v[1], &v[2])]
}

/// `Σ_{i<j} m_ij(a, b)·m_ij(c, d)`: the inner product of the bivectors `a∧b` and `c∧d`.
/// With `(a, b) = (c, d)` it is `|a × b|²` (Lagrange's identity).
#[inline]
fn wedge_dot<const N: usize>(a: &[f64; N], b: &[f64; N], c: &[f64; N], d: &[f64; N]) -> f64 {
    let mut sum = 0.0;
    let rows = a.iter().zip(b).zip(c.iter().zip(d));
    for (k, ((&ai, &bi), (&ci, &di))) in rows.clone().enumerate() {
        for ((&aj, &bj), (&cj, &dj)) in rows.clone().skip(k + 1) {
            sum += det2(ai, bj, aj, bi) * det2(ci, dj, cj, di);
        }
    }
    sum
}

/// The area of an `f32` triangle `[A, B, C]` in `f64` (module docs for the bound).
/// The vertices must be finite (callers check).
#[inline]
pub(crate) fn area_f32<const N: usize>(v: &[[f32; N]; 3]) -> f64 {
    let [e0, e1] = edges(v);
    0.5 * libm::sqrt(wedge_dot(&e0, &e1, &e0, &e1))
}

fn fixed_edges<const N: usize>(v: &[[i32; N]; 3]) -> [[i128; N]; 2] {
    let sub = |a: &[i32; N], b: &[i32; N]| {
        let mut out = [0i128; N];
        for ((o, x), y) in out.iter_mut().zip(a).zip(b) {
            *o = i128::from(*x) - i128::from(*y);
        }
        out
    };
    [sub(&v[0], &v[2]), sub(&v[1], &v[2])]
}

/// The area of an `i32` triangle in squared raw units (module docs for the bound): each
/// minor exact in `i128` (`|e| < 2^32`, products `< 2^64`, differences `< 2^65`), then
/// rounded once to `f64`, squared and summed.
pub(crate) fn area_i32<const N: usize>(v: &[[i32; N]; 3]) -> f64 {
    let [e0, e1] = fixed_edges(v);
    let mut sum = 0.0;
    let rows = e0.iter().zip(&e1);
    for (k, (&ai, &bi)) in rows.clone().enumerate() {
        for (&aj, &bj) in rows.clone().skip(k + 1) {
            let m = (ai * bj - aj * bi) as f64;
            sum += m * m;
        }
    }
    0.5 * libm::sqrt(sum)
}

/// The unnormalized normal `(A − C) × (B − C)` of a 3-D `f32` triangle, each component
/// a minor with relative error `≤ 2u` (module docs). The vertices must be finite.
pub(crate) fn normal_f32(v: &[[f32; 3]; 3]) -> [f64; 3] {
    let [e0, e1] = edges(v);
    [
        det2(e0[1], e1[2], e0[2], e1[1]),
        det2(e0[2], e1[0], e0[0], e1[2]),
        det2(e0[0], e1[1], e0[1], e1[0]),
    ]
}

/// `(b0, b1)` of the projection of `d = p − C` onto the plane spanned by `e0`, `e1`
/// (least squares on `d = b0·e0 + b1·e1`), by Cauchy–Binet:
/// `b0 = ⟨d∧e1, e0∧e1⟩ / |e0∧e1|²`, `b1 = ⟨e0∧d, e0∧e1⟩ / |e0∧e1|²`.
/// `(0, 0)` for a degenerate triangle or a non-finite result.
fn project<const N: usize>(e0: &[f64; N], e1: &[f64; N], d: &[f64; N]) -> (f64, f64) {
    let n2 = wedge_dot(e0, e1, e0, e1);
    let b0 = wedge_dot(d, e1, e0, e1) / n2;
    let b1 = wedge_dot(e0, d, e0, e1) / n2;
    // NaN (0/0, or a non-finite point) and ±∞ (n2 underflowed) fail is_finite.
    if n2 > 0.0 && b0.is_finite() && b1.is_finite() {
        (b0, b1)
    } else {
        (0.0, 0.0)
    }
}

/// The barycentrics `(b0, b1)` of the projection of `p` onto the plane of the `f32`
/// triangle `v`; `(0, 0)` (the vertex `C`) for a degenerate triangle or a non-finite `p`.
pub(crate) fn barycentric_f32<const N: usize>(v: &[[f32; N]; 3], p: [f32; N]) -> (f64, f64) {
    let [e0, e1] = edges(v);
    project(&e0, &e1, &sub(&p, &v[2]))
}

/// The barycentrics of the projection of `p` onto the plane of the `i32` triangle `v`
/// (edges exact in `i128`, then rounded once to `f64`); `(0, 0)` when degenerate.
pub(crate) fn barycentric_i32<const N: usize>(v: &[[i32; N]; 3], p: [i32; N]) -> (f64, f64) {
    let to_f64 = |e: [i128; N]| e.map(|x| x as f64);
    let [e0, e1] = fixed_edges(v).map(to_f64);
    let [d, _] = fixed_edges(&[p, v[2], v[2]]).map(to_f64);
    project(&e0, &e1, &d)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Kahan's determinant against the plain formula where the plain one is exact
    /// (small integers), and where the plain one cancels to a wrong value.
    #[test]
    fn det2_matches_the_plain_form_when_exact_and_beats_it_when_not() {
        for (a, b, c, d) in [
            (3.0, 4.0, 2.0, 5.0),
            (-7.0, 1.5, 0.25, 8.0),
            (0.0, 1.0, 1.0, 0.0),
        ] {
            assert_eq!(det2(a, b, c, d), a * b - c * d);
        }
        // (1 + 2^-30)^2 − (1 + 2^-29) = 2^-60 exactly; the plain form gives 0.
        let x = 1.0 + libm::ldexp(1.0, -30);
        let y = 1.0 + libm::ldexp(1.0, -29);
        assert_eq!(x * x - y, 0.0);
        assert_eq!(det2(x, x, y, 1.0), libm::ldexp(1.0, -60));
    }

    #[test]
    fn thin_triangle_areas_do_not_cancel() {
        // The cases, with their exact areas.
        let a = area_f32(&[[1.0, 0.0, 0.0], [1.0, 1e-9, 0.0], [0.0, 0.0, 0.0]]);
        assert!((a / (0.5 * f64::from(1e-9f32)) - 1.0).abs() < 1e-15, "{a}");
        let a = area_f32(&[[1000.0, 0.0, 0.0], [1000.0, 1e-5, 0.0], [0.0, 0.0, 0.0]]);
        assert!(
            (a / (500.0 * f64::from(1e-5f32)) - 1.0).abs() < 1e-15,
            "{a}"
        );
        assert_eq!(
            area_i32(&[[2_000_000_000, 0, 0], [2_000_000_000, 1, 0], [0, 0, 0]]),
            1e9
        );
    }

    #[test]
    fn projection_recovers_barycentrics_of_a_thin_triangle() {
        let v = [[1.0f32, 0.0, 0.0], [1.0, 1e-9, 0.0], [0.0, 0.0, 0.0]];
        let (b0, b1) = barycentric_f32(&v, [1.0, 0.5e-9, 0.0]);
        assert!(
            (b0 - 0.5).abs() < 1e-6 && (b1 - 0.5).abs() < 1e-6,
            "{b0} {b1}"
        );
    }
}
