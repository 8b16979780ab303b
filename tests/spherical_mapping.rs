//! Spherical triangle sampling against f64 references: containment, uniformity over
//! geodesic cells with f64 solid angles, the density integrating to one, round trips,
//! the Basu–Owen cell structure, and stress on nearly degenerate triangles.

mod common;
mod mapping_common;

use common::TestRng;
use mapping_common::{Z_P001, chi_square_equal, chi_square_quantile, max_mean};
use proptest::prelude::*;
use rand::{Rng, RngCore};
use trisample::spherical::{SphericalTriangle, SphericalTriangleError};

type D3 = [f64; 3];

fn d(v: [f32; 3]) -> D3 {
    v.map(f64::from)
}
fn sub(a: D3, b: D3) -> D3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: D3, b: D3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: D3, b: D3) -> D3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn norm(a: D3) -> D3 {
    let l = dot(a, a).sqrt();
    a.map(|x| x / l)
}
fn det(a: D3, b: D3, c: D3) -> f64 {
    dot(a, cross(sub(b, a), sub(c, a)))
}
/// The triangle's unit vertices, renormalized in f64 (the f32 ones are unit to ~6e-8).
fn unit_vertices(t: &SphericalTriangle) -> [D3; 3] {
    t.vertices().map(|v| norm(d(v)))
}

/// Van Oosterom–Strackee in f64 for unit vectors.
fn area64(a: D3, b: D3, c: D3) -> f64 {
    2.0 * det(a, b, c)
        .abs()
        .atan2(1.0 + dot(a, b) + dot(b, c) + dot(c, a))
}

/// How far (radians) `w` lies outside the spherical triangle: the largest distance to
/// the wrong side of an edge's great circle (0 inside).
fn outside(t: &[D3; 3], w: D3) -> f64 {
    let s = det(t[0], t[1], t[2]).signum();
    let mut worst = 0.0f64;
    for (p, q) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
        let n = cross(p, sub(q, p));
        let ln = dot(n, n).sqrt();
        if ln > 0.0 {
            worst = worst.max(-s * dot(n, w) / ln);
        }
    }
    // Non-negative distances to all three planes make w a non-negative combination of
    // a, b, c (Cramer), so the antipodal cone is excluded without a separate test.
    worst
}

fn random_unit(rng: &mut TestRng) -> D3 {
    loop {
        let v = [0, 1, 2].map(|_| rng.next_u32() as f64 / 2f64.powi(31) - 1.0);
        let l = dot(v, v);
        if l > 1e-4 && l <= 1.0 {
            return norm(v);
        }
    }
}

fn f(v: D3) -> [f32; 3] {
    v.map(|x| x as f32)
}

/// Triangles of several kinds: generic, tiny (size `eps`), thin (a vertex near an
/// edge), and nearly a hemisphere (vertices within `eps` of a great circle).
fn triangle(rng: &mut TestRng, kind: usize, eps: f64) -> [[f32; 3]; 3] {
    let a = random_unit(rng);
    let b = random_unit(rng);
    let c = random_unit(rng);
    match kind {
        0 => [f(a), f(b), f(c)],
        1 => {
            let p = |v: D3| f(norm([0, 1, 2].map(|i| a[i] + eps * v[i])));
            [p(a), p(b), p(c)]
        }
        2 => {
            let m = norm([0, 1, 2].map(|i| 0.5 * (a[i] + b[i]) + eps * c[i]));
            [f(a), f(b), f(m)]
        }
        _ => {
            // Three points 120° apart on the great circle ⊥ a, lifted by eps.
            let u = norm(cross(a, b));
            let v = cross(a, u);
            let at = |ang: f64| {
                let (s, co) = ang.sin_cos();
                f(norm([0, 1, 2].map(|i| co * u[i] + s * v[i] + eps * a[i])))
            };
            let r = rng.next_u32() as f64 / 2f64.powi(32);
            [at(r), at(r + 2.1), at(r + 4.2)]
        }
    }
}

fn triangles() -> Vec<[[f32; 3]; 3]> {
    let mut rng = common::rng(31);
    let mut v = Vec::new();
    for _ in 0..20 {
        v.push(triangle(&mut rng, 0, 0.0));
    }
    for eps in [1e-1, 1e-2, 1e-3, 1e-4, 1e-5] {
        for kind in 1..=3 {
            for _ in 0..4 {
                v.push(triangle(&mut rng, kind, eps));
            }
        }
    }
    v
}

/// Each triangle through both constructors: `new` (the `f32` fast path where it
/// applies) and `new_precise` (the `f64` path always); the checks below hold for both.
fn both_constructors(
    triangles: impl IntoIterator<Item = [[f32; 3]; 3]>,
) -> Vec<([[f32; 3]; 3], SphericalTriangle)> {
    let mut fast = 0;
    let built: Vec<_> = triangles
        .into_iter()
        .flat_map(|t| {
            let tri = SphericalTriangle::new(t).unwrap();
            let precise = SphericalTriangle::new_precise(t).unwrap();
            assert!(!precise.uses_f32_fast_path(), "{t:?}");
            if tri.uses_f32_fast_path() {
                fast += 1;
            } else {
                // Off the fast path the two constructors build the same triangle.
                assert_eq!(tri, precise, "{t:?}");
            }
            [(t, tri), (t, precise)]
        })
        .collect();
    assert!(fast > 0, "no triangle took the fast path");
    built
}

#[test]
fn samples_are_unit_directions_inside_the_triangle() {
    let mut rng = common::rng(32);
    let mut worst = (0.0f64, [[0.0f32; 3]; 3]);
    for (t, tri) in both_constructors(triangles()) {
        let td = unit_vertices(&tri);
        for _ in 0..5_000 {
            let u: [f32; 2] = rng.random();
            let w = tri.sample_f32(u);
            assert!(w.iter().all(|x| x.is_finite()), "{t:?} {u:?}");
            let wd = d(w);
            assert!((dot(wd, wd).sqrt() - 1.0).abs() < 4e-7, "{t:?} {u:?}");
            let o = outside(&td, wd);
            if o > worst.0 {
                worst = (o, t);
            }
        }
    }
    println!(
        "worst outside distance {:.3e} rad for {:?}",
        worst.0, worst.1
    );
    assert!(worst.0 < 1e-6, "{worst:?}");
}

/// The vertices in the order Arvo's construction uses them, by the documented rule:
/// when the unit end points of some side add up to less than 0.25 (a side longer than
/// about 165.6°), the most nearly antipodal such side becomes `ac`, by a cyclic shift.
fn arvo_order(t: &[D3; 3]) -> [D3; 3] {
    let chord = |p: D3, q: D3| {
        dot(
            [0, 1, 2].map(|i| p[i] + q[i]),
            [0, 1, 2].map(|i| p[i] + q[i]),
        )
        .sqrt()
    };
    let c = [chord(t[0], t[1]), chord(t[1], t[2]), chord(t[2], t[0])];
    let most = (0..3).min_by(|&i, &j| c[i].total_cmp(&c[j])).unwrap();
    // Side (0, 1) → (c, a): start at vertex 1; side (1, 2) → start at vertex 2.
    let start = if c[most] < 0.25 { (most + 1) % 3 } else { 0 };
    [0, 1, 2].map(|k| t[(k + start) % 3])
}

/// The f64 inverse of Arvo's construction: for a direction `w`, the area fraction of
/// `(a, b, c')` and `|w - b|² / |c' - b|²`.
fn invert64(t: &[D3; 3], w: D3) -> [f64; 2] {
    let [a, b, c] = arvo_order(t);
    let mut cp = norm(cross(cross(b, w), cross(a, c)));
    if dot(cp, [0, 1, 2].map(|i| a[i] + c[i])) < 0.0 {
        cp = cp.map(|x| -x);
    }
    let u0 = area64(a, b, cp) / area64(a, b, c);
    let (dw, dc) = (sub(w, b), sub(cp, b));
    [u0, dot(dw, dw) / dot(dc, dc)]
}

#[test]
fn forward_map_agrees_with_an_f64_inverse_of_arvo() {
    // Only triangles where Arvo's map (not the planar fallback) is used, and
    // directions not within 1e-3 of b (where c' is ill-conditioned in f64 too).
    let mut rng = common::rng(33);
    // The f32 direction itself is only known to ~6e-8 rad: moving it that far across
    // a triangle of solid angle Ω changes u by up to ~π·6e-8/Ω, hence the tolerance.
    let (mut e0, mut e1) = (0.0f64, 0.0f64);
    for (t, tri) in both_constructors(triangles()) {
        if tri.uses_planar_fallback() {
            continue;
        }
        // Near a hemisphere Arvo's u0 is ill-conditioned as well: c' hardly moves while
        // u0 sweeps (Ω = 2π - 1e-4: db'/du0 ≈ 1e-4), so u0 is known to ~1e-7 / (2π - Ω).
        let omega = f64::from(tri.solid_angle());
        let tol = 5e-4 + 2e-6 / omega + 1e-6 / (2.0 * std::f64::consts::PI - omega);
        let td = unit_vertices(&tri);
        for _ in 0..2_000 {
            let u: [f32; 2] = rng.random();
            if u[1] < 1e-3 {
                continue;
            }
            let r = invert64(&td, d(tri.sample_f32(u)));
            let (a0, a1) = (
                (r[0] - f64::from(u[0])).abs(),
                (r[1] - f64::from(u[1])).abs(),
            );
            assert!(a0 < tol && a1 < tol, "{t:?} {u:?}: {a0} {a1} (tol {tol})");
            if omega > 0.1 && omega < 6.0 {
                e0 = e0.max(a0);
                e1 = e1.max(a1);
            }
        }
    }
    println!("forward vs f64 inverse, 0.1 < Ω < 6: max |du0| {e0:.2e}, max |du1| {e1:.2e}");
    assert!(e0 < 5e-4 && e1 < 5e-4, "{e0} {e1}");
}

/// The level-k geodesic cell (midpoint subdivision) of `w`, found by descent with f64
/// sign tests; `None` if it is not inside (tolerance-free, rare on edges).
fn geodesic_cell(t: [D3; 3], w: D3, k: u32) -> Option<(usize, [D3; 3])> {
    let mut tri = t;
    let mut index = 0usize;
    for _ in 0..k {
        let [a, b, c] = tri;
        let mid = |p: D3, q: D3| norm([0, 1, 2].map(|i| p[i] + q[i]));
        let (ab, bc, ca) = (mid(a, b), mid(b, c), mid(c, a));
        let kids = [[ab, bc, ca], [a, ab, ca], [ab, b, bc], [ca, bc, c]];
        let (j, kid) = kids
            .iter()
            .enumerate()
            .min_by(|x, y| outside(x.1, w).total_cmp(&outside(y.1, w)))?;
        index = 4 * index + j;
        tri = *kid;
    }
    Some((index, tri))
}

#[test]
fn uniform_in_solid_angle_over_geodesic_cells() {
    // Expected counts from the f64 solid angle of each geodesic cell; chi-square with
    // 4^k - 1 degrees of freedom below the p = 0.001 quantile.
    let mut rng = common::rng(34);
    let mut tris = vec![
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        [[1.0, 0.0, 0.02], [-0.5, 0.866, 0.02], [-0.5, -0.866, 0.02]], // Ω ≈ 2π - 0.21
        [[1.0, 0.0, 2e-4], [-0.5, 0.866, 2e-4], [-0.5, -0.866, 2e-4]], // Ω ≈ 2π - 2.1e-3
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.5, 0.5, 0.01]],          // thin
    ];
    tris.push(triangle(&mut rng, 0, 0.0));
    tris.push(triangle(&mut rng, 1, 1e-2));
    for t in tris {
        let tri = SphericalTriangle::new([t[0], t[1], t[2]]).unwrap();
        let td = unit_vertices(&tri);
        for k in 3..=5u32 {
            let cells = 1usize << (2 * k);
            let n = 64 * cells;
            let mut counts = vec![0u64; cells];
            let mut areas = vec![0.0f64; cells];
            for _ in 0..n {
                let u: [f32; 2] = rng.random();
                let (i, cell) = geodesic_cell(td, d(tri.sample_f32(u)), k).unwrap();
                counts[i] += 1;
                areas[i] = area64(cell[0], cell[1], cell[2]);
            }
            let total = area64(td[0], td[1], td[2]);
            let chi2: f64 = counts
                .iter()
                .zip(&areas)
                .filter(|(_, a)| **a > 0.0)
                .map(|(&c, &a)| {
                    let e = n as f64 * a / total;
                    (c as f64 - e).powi(2) / e
                })
                .sum();
            let limit = chi_square_quantile((cells - 1) as f64, Z_P001);
            assert!(chi2 < limit, "{t:?} k = {k}: {chi2:.1} >= {limit:.1}");
        }
    }
}

#[test]
fn density_integrates_to_one() {
    // Monte Carlo over a spherical cap around the triangle (uniform in the cap, whose
    // solid angle 2π(1 - cos r) is exact) estimating ∫ pdf dω over the triangle, found by
    // f64 sign tests; 200k points, tolerance 5 binomial standard errors + 0.1 %.
    let mut rng = common::rng(35);
    let mut tris = triangles();
    tris.truncate(60); // generic, tiny, thin and near-hemisphere kinds down to 1e-3
    let mut worst = 0.0f64;
    for t in tris {
        let tri = SphericalTriangle::new([t[0], t[1], t[2]]).unwrap();
        // Renormalized in f64: the f32 unit vertices are off by ~6e-8, as much as the
        // cap of a tiny triangle is deep.
        let td = unit_vertices(&tri);
        if area64(td[0], td[1], td[2]) == 0.0 {
            continue;
        }
        // The circumscribed cap {w : n·w ≥ n·a}, n the unit normal of the plane abc
        // oriented to the triangle, holds the whole spherical triangle (a non-negative
        // combination of a, b, c, normalized, only moves away from that plane).
        let mut centre = norm(cross(sub(td[1], td[0]), sub(td[2], td[0])));
        if dot(centre, td[0]) < 0.0 {
            centre = centre.map(|x| -x);
        }
        let depth = td.iter().map(|v| 1.0 - dot(centre, *v)).fold(0.0, f64::max);
        let one_minus_cos = (depth * 1.001 + 1e-15).min(2.0);
        let cap = 2.0 * std::f64::consts::PI * one_minus_cos;
        let e1 = norm(cross(centre, random_unit(&mut rng)));
        let e2 = cross(centre, e1);
        let n = 200_000;
        let (mut sum, mut hits) = (0.0, 0u64);
        for _ in 0..n {
            let z = 1.0 - (rng.next_u32() as f64 + 0.5) / 2f64.powi(32) * one_minus_cos;
            let phi = 2.0 * std::f64::consts::PI * rng.next_u32() as f64 / 2f64.powi(32);
            let s = (1.0 - z * z).max(0.0).sqrt();
            let w = [0, 1, 2].map(|i| z * centre[i] + s * (phi.cos() * e1[i] + phi.sin() * e2[i]));
            if outside(&td, w) == 0.0 {
                sum += f64::from(tri.pdf(f(w)));
                hits += 1;
            }
        }
        let integral = sum * cap / n as f64;
        // Binomial standard error of the hit fraction p: √((1 - p)/(n·p)); allow 5 of them.
        let p = hits as f64 / n as f64;
        let tol = 5.0 * ((1.0 - p) / (n as f64 * p)).sqrt() + 1e-3;
        worst = worst.max((integral - 1.0).abs() / tol);
        assert!(
            (integral - 1.0).abs() < tol,
            "{t:?}: {integral} (tol {tol})"
        );
    }
    println!("density integral: worst |∫pdf - 1| = {worst:.3} of the tolerance");
}

#[test]
fn solid_angle_matches_f64_and_known_values() {
    let solid_angle = |v| SphericalTriangle::new(v).unwrap().solid_angle();
    let octant = solid_angle([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    assert!((f64::from(octant) - std::f64::consts::FRAC_PI_2).abs() < 1e-6);
    // Scaling the vertices changes nothing.
    let s = solid_angle([[3e30, 0.0, 0.0], [0.0, 1e-30, 0.0], [0.0, 0.0, 7.0]]);
    assert_eq!(s, octant);
    for (t, tri) in both_constructors(triangles()) {
        let td = unit_vertices(&tri);
        let r = area64(td[0], td[1], td[2]);
        let got = f64::from(tri.solid_angle());
        assert!((got - r).abs() <= 1e-5 * r + 5e-7, "{t:?}: {got} vs {r}");
    }
}

#[test]
fn non_finite_zero_and_degenerate_inputs_have_defined_answers() {
    let x = [1.0, 0.0, 0.0];
    let y = [0.0, 1.0, 0.0];
    assert_eq!(
        SphericalTriangle::new([[f32::NAN, 0.0, 0.0], x, y]),
        Err(SphericalTriangleError::NonFinite)
    );
    assert_eq!(
        SphericalTriangle::new([x, [f32::INFINITY, 0.0, 0.0], y]),
        Err(SphericalTriangleError::NonFinite)
    );
    assert_eq!(
        SphericalTriangle::new([x, y, [0.0; 3]]),
        Err(SphericalTriangleError::ZeroLength)
    );
    // Degenerate: collinear, coincident, antipodal, and three directions on one great
    // circle spread over more than half a turn (the arcs bound no region: zero solid
    // angle, not the 2π that atan2(0, negative) would give).
    let spread = [x, [-0.5, 0.866_025_4, 0.0], [-0.5, -0.866_025_4, 0.0]];
    assert_eq!(
        SphericalTriangle::new(spread).map(|t| t.solid_angle()),
        Ok(0.0)
    );
    for t in [
        [x, y, [1.0, 1.0, 0.0]],
        [x, x, x],
        [x, [-1.0, 0.0, 0.0], y],
        spread,
    ] {
        let tri = SphericalTriangle::new([t[0], t[1], t[2]]).unwrap();
        assert!(tri.solid_angle() < 1e-7);
        for u in [[0.0, 0.0], [0.3, 0.9], [0.999, 0.5], [f32::NAN, 2.0]] {
            let w = tri.sample_f32(u);
            assert!(w.iter().all(|c| c.is_finite()), "{t:?} {u:?} {w:?}");
            assert!(tri.invert_f32(w).iter().all(|c| (0.0..1.0).contains(c)));
            assert!(tri.pdf(w).is_finite());
        }
    }
    let tri = SphericalTriangle::new([x, y, [0.0, 0.0, 1.0]]).unwrap();
    assert_eq!(tri.invert_f32([0.0; 3]), [0.0, 0.0]);
    assert_eq!(tri.invert_f32([f32::NAN; 3]), [0.0, 0.0]);
    assert_eq!(tri.pdf([0.0; 3]), tri.pdf([0.0; 3]));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2_000))]
    #[test]
    fn never_nan_for_any_finite_input(
        t in prop::array::uniform3(prop::array::uniform3(
            prop_oneof![-1e30f32..1e30, -1.0f32..1.0, -1e-30f32..1e-30, Just(0.0f32)])),
        u in prop::array::uniform2(0.0f32..1.0),
        s: u32,
    ) {
        if let Ok(tri) = SphericalTriangle::new([t[0], t[1], t[2]]) {
            let w = tri.sample_f32(u);
            prop_assert!(w.iter().all(|c| c.is_finite()));
            let l = dot(d(w), d(w)).sqrt();
            prop_assert!((l - 1.0).abs() < 1e-6);
            let td = unit_vertices(&tri);
            // Only where the triangle is well defined at f32 precision (not antipodal or
            // collapsed vertices, whose spanned triangle is ambiguous).
            if area64(td[0], td[1], td[2]) > 1e-6 && dot(td[0], td[1]).min(dot(td[1], td[2])).min(dot(td[2], td[0])) > -0.999 {
                prop_assert!(outside(&td, d(w)) < 1e-6);
            }
            let w2 = tri.sample_basu_owen(s);
            prop_assert!(w2.iter().all(|c| c.is_finite()));
            prop_assert!(tri.invert_f32(w).iter().all(|c| (0.0..1.0).contains(c)));
            prop_assert!(tri.pdf(w).is_finite() && tri.pdf(w) >= 0.0);
        }
    }
}

#[test]
fn round_trip_within_tolerance() {
    // In direction space sample(invert(w)) returns to w within a few f32 units for every
    // triangle; in sample space the error is the direction error over the triangle's
    // size (see forward_map_agrees_with_an_f64_inverse_of_arvo), so it is bounded for
    // triangles of solid angle in [0.1, 6].
    let mut rng = common::rng(36);
    for (t, tri) in both_constructors(triangles()) {
        let td = unit_vertices(&tri);
        for _ in 0..2_000 {
            let u: [f32; 2] = rng.random();
            let w = tri.sample_f32(u);
            let back = tri.sample_f32(tri.invert_f32(w));
            let e = dot(sub(d(back), d(w)), sub(d(back), d(w))).sqrt();
            // Near a hemisphere the arc ac passes close to -b, where every great circle
            // from b meets: there w moves ~1/(2π - Ω) times faster than c' (module docs).
            // For slivers the great circle through b and w meets the arc ac at a grazing
            // angle ~Ω/L², so w's f32 rounding moves c' by ~6e-8·L²/Ω along the arc.
            let omega = area64(td[0], td[1], td[2]);
            let l2 = [(0, 1), (1, 2), (2, 0)]
                .map(|(i, j)| dot(td[i], td[j]).clamp(-1.0, 1.0).acos().powi(2))
                .iter()
                .sum::<f64>();
            let tol = 1e-5 + 3e-6 / (2.0 * std::f64::consts::PI - omega) + 1e-7 * l2 / omega;
            assert!(e < tol, "{t:?} {u:?}: {e:e}");
            if tri.solid_angle() > 0.1 && tri.solid_angle() < 6.0 && u[1] > 1e-3 {
                let v = tri.invert_f32(w);
                assert!(
                    (v[0] - u[0]).abs() < 1e-3 && (v[1] - u[1]).abs() < 1e-3,
                    "{t:?} {u:?} {v:?}"
                );
            }
        }
    }
}

/// `u / 2^32` in `f64` (exact).
fn unit64(u: u32) -> f64 {
    f64::from(u) / 4_294_967_296.0
}

/// The `u32` forms against the `f32` forms they sit beside: `sample(u)` is
/// `sample_f32(u / 2^32)` bit for bit wherever `u / 2^32` is an `f32` (every multiple of
/// `2^8`, every `u < 2^24`), on both paths of every triangle family; `invert(w)` is
/// `⌊x·2^32⌋` of the `f64` inverse `x` that `invert_f32` rounds down to `f32`, so it lies
/// in `[s, s + 2^8]` for `s = sample_from_f32(invert_f32(w))`.
#[test]
fn u32_forms_are_the_f32_forms_on_shared_values() {
    use trisample::sample_from_f32;
    let mut rng = common::rng(40);
    let exact = |u: [u32; 2]| u.map(|x| x as f32 / 4_294_967_296.0);
    let extra = [
        [[1.0f32, 0.0, 0.0], [1.0, 1e-4, 0.0], [1.0, 0.0, 1e-4]], // planar fallback
        [[1.0, 0.0, 0.0], [-0.5, 0.866, 0.0], [-0.5, -0.866, 1e-6]], // near a hemisphere
        [[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],     // antipodal, degenerate
    ];
    let mut checked = 0;
    for t in triangles().into_iter().chain(extra) {
        for tri in [
            SphericalTriangle::new(t).unwrap(),
            SphericalTriangle::new_precise(t).unwrap(),
        ] {
            let mut edge = vec![[0, 0], [0, 0xffff_ff00], [0xffff_ff00; 2], [1, 255]];
            edge.extend((0..500).map(|_| rng.random::<[u32; 2]>()));
            for k in edge {
                let on_grid = k.map(|x| x & !0xff);
                assert_eq!(
                    tri.sample(on_grid),
                    tri.sample_f32(exact(on_grid)),
                    "{t:?} {k:?}"
                );
                let small = k.map(|x| x >> 8);
                assert_eq!(
                    tri.sample(small),
                    tri.sample_f32(exact(small)),
                    "{t:?} {k:?}"
                );
                let w = tri.sample(k);
                let (inv, s) = (tri.invert(w), tri.invert_f32(w).map(sample_from_f32));
                for i in 0..2 {
                    assert!(
                        inv[i] >= s[i] && inv[i] - s[i] <= 256,
                        "{t:?} {k:?} {inv:?} {s:?}"
                    );
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 50_000, "{checked}");
}

/// The `u32` forms against the independent `f64` inverse of Arvo's construction, and
/// their round trip: on triangles of 0.1–6 sr, `invert(sample(u))` is within `2^-16`
/// of `u` (as fractions, `u1 > 2^-10`), and `sample(invert(w))` within the direction
/// tolerance of `round_trip_within_tolerance`.
#[test]
fn u32_forms_round_trip_against_an_f64_inverse() {
    let mut rng = common::rng(41);
    let (mut worst_ref, mut worst_trip) = (0.0f64, 0u32);
    for (t, tri) in both_constructors(triangles()) {
        let td = unit_vertices(&tri);
        let omega = area64(td[0], td[1], td[2]);
        let well = (0.1..6.0).contains(&tri.solid_angle());
        for _ in 0..2_000 {
            let u: [u32; 2] = rng.random();
            let w = tri.sample(u);
            if !tri.uses_planar_fallback() && u[1] >= 1 << 22 {
                // As forward_map_agrees_with_an_f64_inverse_of_arvo.
                let omega32 = f64::from(tri.solid_angle());
                let tol = 5e-4 + 2e-6 / omega32 + 1e-6 / (2.0 * std::f64::consts::PI - omega32);
                let r = invert64(&td, d(w));
                let e = (r[0] - unit64(u[0])).abs().max((r[1] - unit64(u[1])).abs());
                assert!(e < tol, "{t:?} {u:?}: {e:e} (tol {tol:e})");
                if well {
                    worst_ref = worst_ref.max(e);
                }
            }
            let v = tri.invert(w);
            if well && u[1] >= 1 << 22 {
                let e = v[0].abs_diff(u[0]).max(v[1].abs_diff(u[1]));
                assert!(e < 1 << 16, "{t:?} {u:?} {v:?}");
                worst_trip = worst_trip.max(e);
            }
            let back = tri.sample(v);
            let e = dot(sub(d(back), d(w)), sub(d(back), d(w))).sqrt();
            let l2 = [(0, 1), (1, 2), (2, 0)]
                .map(|(i, j)| dot(td[i], td[j]).clamp(-1.0, 1.0).acos().powi(2))
                .iter()
                .sum::<f64>();
            let tol = 1e-5 + 3e-6 / (2.0 * std::f64::consts::PI - omega) + 1e-7 * l2 / omega;
            assert!(e < tol, "{t:?} {u:?}: {e:e}");
        }
    }
    println!(
        "u32 forms, 0.1 < Ω < 6: max |u - f64 inverse| {worst_ref:.2e}, \
         max |invert(sample(u)) - u| {worst_trip} (units of 2^-32)"
    );
    assert!(worst_ref < 5e-4, "{worst_ref}");
}

/// Base-4 van der Corput, the slow way (reverse the 16 base-4 digits).
fn van_der_corput(i: u32) -> u32 {
    (0..16).fold(0, |acc, j| (acc << 2) | ((i >> (2 * j)) & 3))
}

#[test]
fn basu_owen_sampler_puts_one_point_per_equal_area_cell() {
    for (t, tri) in both_constructors(triangles().into_iter().step_by(7)) {
        // Cells narrower than ~30 f32 units cannot be told apart after rounding.
        let kmax = (1..=5u32)
            .take_while(|&k| f64::from(tri.solid_angle()).sqrt() / f64::from(1u32 << k) > 2e-6)
            .last()
            .unwrap_or(0);
        for k in 1..=kmax {
            let n = 1u32 << (2 * k);
            let mut seen = vec![false; n as usize];
            for i in 0..n {
                let w = tri.sample_basu_owen(van_der_corput(i));
                let cell = (tri.invert_basu_owen(w) >> (32 - 2 * k)) as usize;
                assert!(!seen[cell], "{t:?} k = {k}: cell {cell} twice");
                seen[cell] = true;
            }
        }
    }
}

#[test]
fn arvo_samples_are_uniform_over_the_spherical_basu_owen_cells() {
    // The images of the 4^k Basu–Owen cells have equal solid angle: uniform Arvo samples
    // must fill them evenly (chi-square, p = 0.001, k = 3..6).
    let mut rng = common::rng(37);
    for t in [
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        triangle(&mut rng, 0, 0.0),
    ] {
        let tri = SphericalTriangle::new([t[0], t[1], t[2]]).unwrap();
        for k in 3..=6u32 {
            let cells = 1usize << (2 * k);
            let mut counts = vec![0u64; cells];
            for _ in 0..64 * cells {
                let u: [f32; 2] = rng.random();
                counts[(tri.invert_basu_owen(tri.sample_f32(u)) >> (32 - 2 * k)) as usize] += 1;
            }
            let chi2 = chi_square_equal(&counts);
            let limit = chi_square_quantile((cells - 1) as f64, Z_P001);
            assert!(chi2 < limit, "{t:?} k = {k}: {chi2:.1} >= {limit:.1}");
        }
    }
}

/// The measured errors quoted in the README, by class of triangle:
/// `cargo test --test spherical_mapping -- --ignored --nocapture`.
#[test]
#[ignore = "report: prints measured errors"]
fn report_round_trip_errors() {
    let mut rng = common::rng(38);
    let classes = [
        "planar fallback (sides < 1e-3)",
        "Arvo, < 0.1 sr",
        "0.1..6 sr",
        "> 6 sr (near hemisphere)",
    ];
    /// Errors in u0, u1, direction; the worst direction error and where.
    type Stats = (Vec<f64>, Vec<f64>, Vec<f64>, f64, String);
    let mut stats: Vec<Stats> = (0..4)
        .map(|_| (vec![], vec![], vec![], 0.0, String::new()))
        .collect();
    let mut worst_out = (0.0f64, String::new());
    for t in triangles() {
        let tri = SphericalTriangle::new([t[0], t[1], t[2]]).unwrap();
        let td = unit_vertices(&tri);
        let om = tri.solid_angle();
        let class = if tri.uses_planar_fallback() {
            0
        } else if om < 0.1 {
            1
        } else if om < 6.0 {
            2
        } else {
            3
        };
        for _ in 0..20_000 {
            let u: [f32; 2] = rng.random();
            let w = tri.sample_f32(u);
            let v = tri.invert_f32(w);
            let w2 = tri.sample_f32(v);
            let e = dot(sub(d(w2), d(w)), sub(d(w2), d(w))).sqrt();
            let st = &mut stats[class];
            if u[1] > 1e-3 {
                st.0.push(f64::from((v[0] - u[0]).abs()));
            }
            st.1.push(f64::from((v[1] - u[1]).abs()));
            st.2.push(e);
            if e > st.3 {
                st.3 = e;
                st.4 = format!("{t:?} u = {u:?} (Ω = {om:e})");
            }
            let o = outside(&td, d(w));
            if o > worst_out.0 {
                worst_out = (o, format!("{t:?} u = {u:?} (Ω = {om:e})"));
            }
        }
    }
    for (name, st) in classes.iter().zip(&stats) {
        let (m0, t0) = max_mean(st.0.iter().cloned());
        let (m1, t1) = max_mean(st.1.iter().cloned());
        let (mw, tw) = max_mean(st.2.iter().cloned());
        println!(
            "spherical {name}: invert(sample(u)) - u: u0 max {m0:.2e} mean {t0:.2e}, u1 max {m1:.2e} mean {t1:.2e}; |sample(invert(w)) - w| max {mw:.2e} mean {tw:.2e} rad; worst at {}",
            st.4
        );
    }
    println!(
        "spherical: farthest outside the triangle {:.2e} rad at {}",
        worst_out.0, worst_out.1
    );
    // Basu–Owen sampler: how many leading base-4 digits survive the round trip.
    let mut digits = Vec::new();
    for t in triangles() {
        let tri = SphericalTriangle::new([t[0], t[1], t[2]]).unwrap();
        if !(0.1..6.0).contains(&tri.solid_angle()) {
            continue;
        }
        for _ in 0..2_000 {
            let s = rng.next_u32();
            let back = tri.invert_basu_owen(tri.sample_basu_owen(s));
            digits.push(f64::from((s ^ back).leading_zeros() / 2));
        }
    }
    let min = digits.iter().cloned().fold(16.0, f64::min);
    let mean = digits.iter().sum::<f64>() / digits.len() as f64;
    println!(
        "spherical basu-owen (0.1..6 sr): base-4 digits recovered by invert: min {min}, mean {mean:.2}"
    );
}

#[test]
fn slices_are_the_scalar_map() {
    let tri = SphericalTriangle::new([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.3, 0.2, 1.0]]).unwrap();
    let mut rng = common::rng(39);
    let us: Vec<u32> = (0..100).map(|_| rng.random()).collect();
    let mut out = vec![[0.0f32; 3]; us.len()];
    tri.sample_basu_owen_slice(&us, &mut out).unwrap();
    assert!(
        us.iter()
            .zip(&out)
            .all(|(&u, &w)| tri.sample_basu_owen(u) == w)
    );
    let pairs: Vec<[f32; 2]> = us
        .iter()
        .map(|&u| [u as f32 / 4.3e9, (u >> 3) as f32 / 5.4e8])
        .collect();
    tri.sample_f32_slice(&pairs, &mut out).unwrap();
    assert!(
        pairs
            .iter()
            .zip(&out)
            .all(|(&u, &w)| tri.sample_f32(u) == w)
    );
    assert_eq!(
        tri.sample_f32_slice(&pairs[1..], &mut out),
        Err(trisample::LengthError {
            needed: 99,
            given: 100
        })
    );
}

mod invariants;

use invariants::spherical::{containment_bound, grid_scan};

/// The three fuzz findings of issue 16 (in `fuzz/corpus/spherical/` too), vertices
/// from small integers: a triangle within `1.8·10^-7` sr of a hemisphere whose `f32`
/// determinant had the wrong sign (samples up to 0.94 rad outside), and two with a
/// vertex nearly antipodal to another (sides of 170–176°, samples `3–5·10^-6` rad out).
const FUZZ_FINDINGS: [[[f32; 3]; 3]; 3] = [
    [
        [33.0, 112.0, -4.0],
        [-78.0, 48.0, 72.0],
        [73.0, -73.0, -73.0],
    ],
    [
        [-14.0, 0.0, -114.0],
        [-32.0, -10.0, -114.0],
        [9.0, 0.0, 28.0],
    ],
    [
        [-73.0, -65.0, -73.0],
        [64.0, 58.0, 72.0],
        [95.0, 95.0, 95.0],
    ],
];

#[test]
fn fuzz_findings_are_inside_the_stated_bound_on_a_fine_grid() {
    for v in FUZZ_FINDINGS {
        let t = SphericalTriangle::new([v[0], v[1], v[2]]).unwrap();
        let worst = grid_scan(&t, 400);
        println!(
            "{v:?}: 2π - Ω = {:.2e}, bound {:.2e} rad, worst/bound {worst:.3}",
            t.hemisphere_deficit(),
            containment_bound(&t)
        );
    }
}

/// Triangles near a hemisphere (vertices lifted `eps` off one great circle, for `eps`
/// from `10^-1` down to `10^-12`, across the fallback threshold) and with a side near
/// π (a vertex `eps` from the antipode of another): every sample of a `96 × 96` grid
/// and 9,216 Basu–Owen samples inside the stated bound.
#[test]
fn ill_conditioned_triangles_are_inside_the_stated_bound() {
    let mut rng = common::rng(16);
    let (mut worst, mut hemisphere_fallbacks) = (0.0f64, 0);
    for k in 1..=24 {
        let eps = 10f64.powf(-(k as f64) / 2.0);
        for _ in 0..3 {
            let t = triangle(&mut rng, 3, eps);
            let tri = SphericalTriangle::new([t[0], t[1], t[2]]).unwrap();
            hemisphere_fallbacks += usize::from(tri.uses_hemisphere_fallback());
            worst = worst.max(grid_scan(&tri, 96));
            // A side near π: b within eps of -a.
            let a = random_unit(&mut rng);
            let c = random_unit(&mut rng);
            let b = norm([0, 1, 2].map(|i| -a[i] + eps * c[i] + 0.3 * eps * cross(a, c)[i]));
            let tri = SphericalTriangle::new([f(a), f(b), f(c)]).unwrap();
            worst = worst.max(grid_scan(&tri, 96));
        }
    }
    // Exactly structured near-antipodes, below f32's spacing at 1 (the fuzzers found
    // these through tiny components): b = (-1, t, t/2), with the third vertex generic
    // or on the great circle z = 0.
    let mut degenerate = 0;
    for t in [
        2f32.powi(-20),
        2f32.powi(-27),
        2f32.powi(-29),
        2f32.powi(-31),
        2f32.powi(-40),
        1e-30,
    ] {
        for _ in 0..4 {
            let c = f(random_unit(&mut rng));
            for c in [c, [c[0], c[1], t * t]] {
                let tri = SphericalTriangle::new([[1.0, 0.0, 0.0], [-1.0, t, 0.5 * t], c]).unwrap();
                degenerate += usize::from(tri.is_degenerate());
                worst = worst.max(grid_scan(&tri, 48));
            }
        }
    }
    println!(
        "worst distance outside / stated bound: {worst:.3}; hemisphere fallbacks: {hemisphere_fallbacks}; degenerate: {degenerate}"
    );
    assert!(degenerate > 0, "the families reach the antipodal rule");
    assert!(
        hemisphere_fallbacks > 0,
        "the families reach the hemisphere fallback"
    );
}

/// The inverse near a hemisphere, where the arc `ac` passes close to `-b`: `invert(w)`
/// against the independent `f64` inverse of Arvo's construction on the same `f32`
/// direction `w`, at the worst points (`u1` near 1, so `w` near the arc `ac`, for every
/// `u0`). Before the `f64` internals this error grew as about `7·10^-7/(2π - Ω)²`
/// (issue 13); now it is the `f32` rounding of the result plus `f64` rounding amplified
/// as `2^-50/(2π - Ω)²`, the bound asserted here and stated in the module docs.
#[test]
fn inverse_near_a_hemisphere_matches_an_f64_inverse() {
    let mut rng = common::rng(13);
    for k in 1..=14 {
        let eps = 10f64.powf(-(k as f64) / 2.0);
        let (mut worst, mut deficit) = (0.0f64, 0.0);
        for _ in 0..4 {
            let t = triangle(&mut rng, 3, eps);
            let tri = SphericalTriangle::new([t[0], t[1], t[2]]).unwrap();
            if tri.uses_hemisphere_fallback() || tri.is_degenerate() {
                continue;
            }
            let td = unit_vertices(&tri);
            let delta = tri.hemisphere_deficit();
            deficit = delta;
            let bound = 2f64.powi(-23) + 2f64.powi(-50) / (delta * delta);
            for i in 0..400 {
                let u0 = (i as f32 + 0.5) / 400.0;
                for u1 in [0.999f32, 0.99999, 1.0f32.next_down()] {
                    let w = tri.sample_f32([u0, u1]);
                    let got = tri.invert_f32(w).map(f64::from);
                    let want = invert64(&td, d(w));
                    let e = (got[0] - want[0]).abs();
                    assert!(
                        e <= bound,
                        "{t:?} δ = {delta:e}, u = {u0} {u1}: |Δu0| = {e:e} > {bound:e}"
                    );
                    worst = worst.max(e);
                }
            }
        }
        println!("2π - Ω ≈ {deficit:.1e}: max |invert(w)[0] - f64 inverse| = {worst:.2e}");
    }
}
