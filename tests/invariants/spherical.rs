//! `trisample::spherical`: spherical triangles from arbitrary directions.

use super::slices;
use trisample::spherical::{
    ANTIPODAL_MAX_CHORD, FAST_PATH_BOUND, SphericalTriangle, SphericalTriangleError,
};

/// An `f64` 3-vector (the helpers below are shared with `tests/golden.rs`).
pub type D3 = [f64; 3];

fn d(v: [f32; 3]) -> D3 {
    v.map(f64::from)
}

pub fn dot(a: D3, b: D3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn cross(a: D3, b: D3) -> D3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub fn unit(v: D3) -> D3 {
    let l = dot(v, v).sqrt();
    v.map(|x| x / l)
}

/// A unit `f32` direction without NaN, within `10^-6` of unit length.
fn assert_unit(w: [f32; 3], what: &str) {
    assert!(w.iter().all(|x| x.is_finite()), "{what}: {w:?}");
    let l = dot(d(w), d(w)).sqrt();
    assert!((l - 1.0).abs() < 1e-6, "{what}: |w| = {l}");
}

/// The sign of `a·(b×c)` for `f32` vertices in exact rational arithmetic (every `f32`
/// is an integer multiple of `2^-149`), independent of the library's expansion sum.
pub fn exact_orientation(v: [[f32; 3]; 3]) -> i32 {
    use num_bigint::BigInt;
    let int = |x: f32| -> BigInt {
        // x = m·2^e exactly; as an integer multiple of 2^-149: m·2^(e + 149).
        let bits = x.to_bits();
        let (sign, exp, frac) = (bits >> 31, ((bits >> 23) & 0xff) as i32, bits & 0x7f_ffff);
        let (m, e) = if exp == 0 {
            (frac, -149)
        } else {
            (frac | 0x80_0000, exp - 150)
        };
        let n = BigInt::from(m) << ((e + 149) as usize);
        if sign == 1 { -n } else { n }
    };
    let [a, b, c] = v.map(|p| p.map(int));
    let det = &a[0] * (&b[1] * &c[2] - &b[2] * &c[1])
        + &a[1] * (&b[2] * &c[0] - &b[0] * &c[2])
        + &a[2] * (&b[0] * &c[1] - &b[1] * &c[0]);
    match det.sign() {
        num_bigint::Sign::Minus => -1,
        num_bigint::Sign::NoSign => 0,
        num_bigint::Sign::Plus => 1,
    }
}

/// How far (radians, to first order) `w` lies on the wrong side of an edge's great
/// circle, for the triangle of orientation `s` (its exact sign); 0 inside.
pub fn outside_oriented(t: [D3; 3], s: f64, w: D3) -> f64 {
    [(0, 1), (1, 2), (2, 0)]
        .iter()
        .fold(0.0f64, |worst, &(i, j)| {
            let n = cross(t[i], t[j]);
            let l = dot(n, n).sqrt();
            if l > 0.0 {
                worst.max(-s * dot(n, w) / l)
            } else {
                worst
            }
        })
}

/// Whether the triangle is degenerate, checking the library's claim against the
/// documented rule: exactly on one great circle, or two unit vertices adding up to less
/// than `ANTIPODAL_MAX_CHORD` (recomputed here in `f64`, with a factor 2 of slack for
/// the rounding of the two computations).
pub fn degenerate(t: &SphericalTriangle, sign: i32) -> bool {
    let td = t.vertices().map(|p| unit(d(p)));
    let chord = [(0, 1), (1, 2), (2, 0)].iter().fold(2.0f64, |m, &(i, j)| {
        let s = [0, 1, 2].map(|k| td[i][k] + td[j][k]);
        m.min(dot(s, s).sqrt())
    });
    let allowed = sign == 0 || chord < 2.0 * ANTIPODAL_MAX_CHORD;
    let required = sign == 0 || chord < 0.5 * ANTIPODAL_MAX_CHORD;
    let claimed = t.is_degenerate();
    assert!(
        !claimed || allowed,
        "degenerate without cause: {:?}",
        t.vertices()
    );
    assert!(claimed || !required, "not degenerate: {:?}", t.vertices());
    if claimed {
        assert_eq!(t.solid_angle(), 0.0);
    }
    claimed
}

/// The containment bound the module docs of `trisample::spherical` state, restated from
/// the triangle's geometry in `f64`: with `s` the smallest `sin` of a side and `δ = 2π -
/// Ω`, every sample lies within
/// - `2^-24 + 2^-46·(1/s + 2π/δ)` rad of the triangle for Arvo's map,
/// - `2^-24 + 2^-46 + 2δ` for the hemisphere fallback,
/// - `2^-24 + 2^-46` for the planar fallback,
/// - `FAST_PATH_BOUND` (`18·2^-24`) for the `f32` fast path (whose rejected results
///   come from Arvo's map in `f64`, within its smaller bound, checked here too).
pub fn containment_bound(t: &SphericalTriangle) -> f64 {
    let td = t.vertices().map(|p| unit(d(p)));
    let s = [(0, 1), (1, 2), (2, 0)].iter().fold(1.0f64, |m, &(i, j)| {
        let n = cross(td[i], td[j]);
        m.min(dot(n, n).sqrt())
    });
    let det = dot(td[0], cross(td[1], td[2])).abs();
    let denom = 1.0 + dot(td[0], td[1]) + dot(td[1], td[2]) + dot(td[2], td[0]);
    let deficit = 2.0 * det.atan2(-denom);
    let (round, f64_error) = (2f64.powi(-24), 2f64.powi(-46));
    if t.uses_f32_fast_path() {
        let arvo = round + f64_error * (1.0 / s + core::f64::consts::TAU / deficit);
        assert!(arvo <= FAST_PATH_BOUND, "fast path, f64 bound {arvo:e}");
        FAST_PATH_BOUND
    } else if t.uses_planar_fallback() {
        round + f64_error
    } else if t.uses_hemisphere_fallback() {
        round + f64_error + 2.0 * deficit
    } else {
        round + f64_error * (1.0 / s + core::f64::consts::TAU / deficit)
    }
}

/// Every sample on a `k × k` grid of `u` (cell centres, and the corners `0` and
/// `1 - 2^-24`) and the first `k²` Basu–Owen samples of base-4 van der Corput: unit
/// directions inside [`containment_bound`] (for a triangle of non-zero exact
/// orientation). Returns the largest ratio of distance outside to the bound.
pub fn grid_scan(t: &SphericalTriangle, k: u32) -> f64 {
    let sign = exact_orientation(t.vertices());
    if degenerate(t, sign) {
        return 0.0;
    }
    let td = t.vertices().map(|p| unit(d(p)));
    let bound = containment_bound(t);
    let mut worst = 0.0f64;
    let mut check = |x: [f32; 3], what: &dyn core::fmt::Debug| {
        assert_unit(x, "sample");
        let o = outside_oriented(td, f64::from(sign), unit(d(x)));
        assert!(
            o <= bound,
            "{x:?} ({what:?}) is {o:e} rad outside {:?}, bound {bound:e}",
            t.vertices()
        );
        worst = worst.max(o / bound);
    };
    let top = 1.0f32.next_down();
    let grid = (0..k)
        .map(|i| (i as f32 + 0.5) / k as f32)
        .chain([0.0, top]);
    for u0 in grid.clone() {
        for u1 in grid.clone() {
            check(t.sample_f32([u0, u1]), &[u0, u1]);
        }
    }
    for i in 0..k * k {
        // Base-4 van der Corput: the digits of i, reversed.
        let r = i.reverse_bits();
        let s = (r >> 1) & 0x5555_5555 | (r << 1) & 0xaaaa_aaaa;
        check(t.sample_basu_owen(s), &s);
    }
    worst
}

/// `SphericalTriangle::new` on any bit patterns: `NonFinite` exactly when a coordinate
/// is NaN or infinite, else `ZeroLength` exactly when a vertex is zero; otherwise unit
/// vertices, a solid angle in `[0, 2π)` equal to `solid_angle`, and for any samples and
/// directions: unit directions, never NaN, inside the triangle within the stated
/// [`containment_bound`] (checked on the given samples and on a [`grid_scan`]), inverses
/// in `[0, 1)²` (the `u32` inverse within `2^8` above the `f32` one's fixed-point
/// value), a finite non-negative density (`1/Ω` for Arvo's map and the
/// hemisphere fallback, at most `f32::MAX`).
///
/// Both constructors: `new` and `new_precise` (never the fast path; the same triangle
/// as `new` wherever `new` does not take it), each through every check above.
pub fn triangle(v: [[u32; 3]; 3], u: [u32; 2], s: u32, w: [u32; 3]) {
    let vertices = v.map(|p| p.map(f32::from_bits));
    let fast = SphericalTriangle::new(vertices);
    let precise = SphericalTriangle::new_precise(vertices);
    assert_eq!(
        fast.err(),
        precise.err(),
        "the constructors' errors for {vertices:?}"
    );
    if let (Ok(f), Ok(p)) = (fast, precise) {
        assert!(!p.uses_f32_fast_path(), "new_precise: {vertices:?}");
        if !f.uses_f32_fast_path() {
            assert_eq!(f, p, "off the fast path, new is new_precise: {vertices:?}");
        }
    }
    triangle_from(v, u, s, w, fast);
    triangle_from(v, u, s, w, precise);
}

fn triangle_from(
    v: [[u32; 3]; 3],
    u: [u32; 2],
    s: u32,
    w: [u32; 3],
    result: Result<SphericalTriangle, SphericalTriangleError>,
) {
    let [a, b, c] = v.map(|p| p.map(f32::from_bits));
    let finite = [a, b, c].iter().flatten().all(|x| x.is_finite());
    let zero = [a, b, c].iter().any(|p| p.iter().all(|&x| x == 0.0));
    let t = match result {
        Err(SphericalTriangleError::NonFinite) => return assert!(!finite),
        Err(SphericalTriangleError::ZeroLength) => return assert!(finite && zero),
        Err(e) => panic!("undocumented error {e:?}"),
        Ok(t) => t,
    };
    assert!(finite && !zero);
    let vertices = t.vertices();
    for p in vertices {
        assert_unit(p, "vertex");
    }
    let omega = t.solid_angle();
    assert!(
        (0.0..2.0 * core::f32::consts::PI).contains(&omega),
        "Ω = {omega}"
    );
    let td = vertices.map(|p| unit(d(p)));
    let sign = f64::from(exact_orientation(vertices));
    let bound = containment_bound(&t);
    // The same words as a 0.32 fixed-point sample and as f32 bit patterns.
    let samples = [
        t.sample(u),
        t.sample_f32(u.map(f32::from_bits)),
        t.sample_basu_owen(s),
    ];
    for x in samples {
        assert_unit(x, "sample");
        if !degenerate(&t, sign as i32) {
            let o = outside_oriented(td, sign, unit(d(x)));
            assert!(
                o <= bound,
                "{x:?} is {o:e} rad outside {vertices:?}, bound {bound:e}"
            );
        }
        assert_inverse(t.invert_f32(x));
        assert_fixed_inverse(&t, x);
        if !t.uses_planar_fallback() && omega > 0.0 {
            assert_eq!(t.pdf(x), (1.0 / omega).min(f32::MAX));
        }
    }
    // Under Miri (interpreted f64 libm) a 2 × 2 grid: the same checks, 10x cheaper.
    grid_scan(&t, if cfg!(miri) { 2 } else { 8 });
    let w = w.map(f32::from_bits);
    assert_inverse(t.invert_f32(w));
    assert_fixed_inverse(&t, w);
    let _ = t.invert_basu_owen(w);
    let p = t.pdf(w);
    assert!(p.is_finite() && p >= 0.0, "pdf({w:?}) = {p}");
}

fn assert_inverse(u: [f32; 2]) {
    assert!(u.iter().all(|x| (0.0..1.0).contains(x)), "inverse {u:?}");
}

/// `invert` is `⌊x·2^32⌋` of the `f64` inverse `x` that `invert_f32` rounds down to
/// `f32`: within `2^8` above `sample_from_f32` of `invert_f32`.
fn assert_fixed_inverse(t: &SphericalTriangle, w: [f32; 3]) {
    // Two evaluations of the same inverse: Miri adds non-deterministic rounding errors to
    // float operations, so at a direction on the seam of `[0, 1)` (where the inverse
    // jumps from just below 1 to 0) the two may land on either side. Natively (the
    // property tests, fuzzing, every target) they are the same computation.
    if cfg!(miri) {
        return;
    }
    let (fixed, float) = (t.invert(w), t.invert_f32(w));
    let s = float.map(trisample::sample_from_f32);
    assert!(
        (0..2).all(|i| fixed[i] >= s[i] && fixed[i] - s[i] <= 256),
        "invert({w:?}) = {fixed:?}, invert_f32 = {float:?}"
    );
}

/// The slice forms on one triangle are the scalar maps, or `LengthError`.
pub fn slices(v: [[u32; 3]; 3], samples: &[u32], out_len: usize) {
    let [a, b, c] = v.map(|p| p.map(f32::from_bits));
    let Ok(t) = SphericalTriangle::new([a, b, c]) else {
        return;
    };
    let pairs: Vec<[f32; 2]> = samples
        .iter()
        .map(|&x| [f32::from_bits(x), f32::from_bits(x.rotate_left(16))])
        .collect();
    // Never produced: a sample is a unit vector.
    let fills = [[0.0; 3], [2.0; 3]];
    slices::check(
        &pairs,
        out_len,
        fills,
        |i, o| t.sample_f32_slice(i, o),
        |u| t.sample_f32(u),
    );
    let fixed: Vec<[u32; 2]> = samples.iter().map(|&x| [x, x.rotate_left(16)]).collect();
    slices::check(
        &fixed,
        out_len,
        fills,
        |i, o| t.sample_slice(i, o),
        |u| t.sample(u),
    );
    slices::check(
        samples,
        out_len,
        fills,
        |i, o| t.sample_basu_owen_slice(i, o),
        |u| t.sample_basu_owen(u),
    );
}
