//! Areas of `Triangle`, `FixedTriangle` and `Mesh` against exact rational arithmetic
//! (big integers), within the bound the geometry kernel derives (`src/geometry.rs`):
//! `2^-24 + (5.5 + 3K)·2^-53` relative for `f32` vertices with an area in `f32`'s normal
//! range (`K = |e0||e1| / |e0 × e1|`), `2^-150` absolute below it, and `6·2^-53` for
//! `i32` vertices. Degenerate exactly when the exact area is zero or underflows.

use num_bigint::BigInt;
use trisample::{FixedTriangle, Mesh, Triangle};

/// `x · 2^149` as an exact integer (every finite f32 is a multiple of `2^-149`).
pub fn scaled(x: f32) -> BigInt {
    let bits = x.to_bits();
    let exp = ((bits >> 23) & 0xff) as i32;
    let frac = bits & 0x7f_ffff;
    let (m, e) = if exp == 0 {
        (frac, 1)
    } else {
        (frac | 0x80_0000, exp)
    };
    let n = BigInt::from(m) << ((e - 1) as usize);
    if x.is_sign_negative() { -n } else { n }
}

/// `(2·area)^2` exactly, in units of `2^-596` (f32 inputs) or 1 (i32 inputs given as
/// integers), from the cross product.
pub fn twice_area_squared(v: [[BigInt; 3]; 3]) -> BigInt {
    let e0: Vec<BigInt> = (0..3).map(|i| &v[0][i] - &v[2][i]).collect();
    let e1: Vec<BigInt> = (0..3).map(|i| &v[1][i] - &v[2][i]).collect();
    let m = [
        &e0[1] * &e1[2] - &e0[2] * &e1[1],
        &e0[2] * &e1[0] - &e0[0] * &e1[2],
        &e0[0] * &e1[1] - &e0[1] * &e1[0],
    ];
    m.iter().map(|x| x * x).sum()
}

/// `got / exact_area - 1`, where the exact area is `√(s · 2^-scale) / 2`: computed as
/// the exact ratio `(2·got)^2 / s` (to 2^-100), then its square root.
fn relative_error(got: f64, s: &BigInt, scale: u32) -> f64 {
    assert!(got.is_finite() && got > 0.0, "area {got}");
    // got = g · 2^ge exactly.
    let (g, ge) = {
        let bits = got.to_bits();
        let e = ((bits >> 52) & 0x7ff) as i64;
        let f = bits & ((1 << 52) - 1);
        if e == 0 {
            (f, -1074)
        } else {
            (f | (1 << 52), e - 1075)
        }
    };
    // (2 got)^2 · 2^scale / s = 4 g^2 2^(2ge + scale) / s.
    let shift = 2 * ge + i64::from(scale) + 100;
    let mut num = BigInt::from(g) * BigInt::from(g) * 4;
    let mut den = s.clone();
    if shift >= 0 {
        num <<= shift as usize
    } else {
        den <<= (-shift) as usize
    }
    let q: BigInt = num / den;
    let ratio = q.to_string().parse::<f64>().unwrap() * 2f64.powi(-100);
    ratio.sqrt() - 1.0
}

/// The derived bound for `v`, with `K = |e0||e1| / |e0 × e1|` from the exact `s`
/// (`(2·area)^2 · 2^596`), inflated by 1% for the f64 estimate of the edge lengths.
fn f32_bound(v: [[f32; 3]; 3], s: &BigInt) -> f64 {
    let v = v.map(|p| p.map(f64::from));
    let norm = |k: usize| {
        (0..3)
            .map(|i| (v[k][i] - v[2][i]).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let shift = s.bits().saturating_sub(60);
    let top: f64 = (s >> shift).to_string().parse().unwrap();
    let cross = top.sqrt() * 2f64.powf((shift as f64 - 596.0) / 2.0);
    let k = 1.01 * norm(0) * norm(1) / cross;
    2f64.powi(-24) + (5.5 + 3.0 * k) * 2f64.powi(-53)
}

/// Returns the relative error of `Triangle::area` (0 for a subnormal area, checked
/// absolutely).
pub fn check_f32(v: [[f32; 3]; 3], what: &str) -> f64 {
    let s = twice_area_squared(v.map(|p| p.map(scaled)));
    let t = Triangle::new(v).unwrap();
    let bound = f32_bound(v, &s);
    // Mesh: the same kernel, before the rounding to f32 (the f64 part of the bound).
    let tri = [[0u32, 1, 2]];
    let mut table = [0u64; 1];
    let mesh = Mesh::new(&v, &tri, &mut table).unwrap();
    let exact = mesh.total_area();
    let err64 = relative_error(exact, &s, 4 * 149);
    assert!(
        err64.abs() <= bound - 2f64.powi(-24) + 1e-18,
        "mesh {what} {v:?}: {err64:e}"
    );
    if exact < f64::from(f32::MIN_POSITIVE) {
        // A subnormal f32 area: the f32 rounding is absolute, half of 2^-149 (documented);
        // the f64 area above carries the relative bound.
        let abs = (f64::from(t.area()) - exact).abs();
        assert!(
            abs <= 2f64.powi(-150) * (1.0 + 1e-9),
            "{what} {v:?}: {abs:e}"
        );
        return 0.0;
    }
    let err = relative_error(t.area().into(), &s, 4 * 149);
    assert!(
        err.abs() <= bound,
        "{what} {v:?}: area {} off by {err:e} > {bound:e}",
        t.area()
    );
    assert!(!t.is_degenerate() && t.pdf() > 0.0);
    err
}

/// The f32 checks for any finite vertices: the exact area's zero (degenerate), its
/// bound otherwise; non-finite vertices are refused (`TriangleError::NonFinite`).
pub fn check_f32_any(v: [[f32; 3]; 3]) {
    if !v.iter().flatten().all(|x| x.is_finite()) {
        assert!(Triangle::new(v).is_err());
        return;
    }
    let s = twice_area_squared(v.map(|p| p.map(scaled)));
    if s == BigInt::from(0) {
        let t = Triangle::new(v).unwrap();
        assert!(
            t.area() == 0.0 && t.is_degenerate() && t.pdf() == 0.0,
            "{v:?}"
        );
        return;
    }
    // Beyond K ≈ 3·10^12 the promise is weaker than 0.1%: check only a finite,
    // non-negative area.
    if f32_bound(v, &s) > 1e-3 {
        let a = Triangle::new(v).unwrap().area();
        assert!(a >= 0.0 && !a.is_nan());
        return;
    }
    // An area beyond f32's range is +∞ with pdf 0 (documented).
    let t = Triangle::new(v).unwrap();
    if t.area().is_infinite() {
        assert_eq!(t.pdf(), 0.0);
        return;
    }
    let _ = check_f32(v, "any");
}

/// `FixedTriangle::area` (and a one-triangle `Mesh`'s) within `6·2^-53` of the exact
/// area; exactly 0 for collinear vertices.
pub fn check_i32(v: [[i32; 3]; 3]) {
    let s = twice_area_squared(v.map(|p| p.map(BigInt::from)));
    let got = FixedTriangle::new(v).area();
    let tri = [[0u32, 1, 2]];
    let mut table = [0u64; 1];
    match Mesh::new(&v, &tri, &mut table) {
        Ok(m) => assert_eq!(m.total_area(), got),
        Err(_) => assert_eq!(got, 0.0),
    }
    if s == BigInt::from(0) {
        assert_eq!(got, 0.0, "{v:?}");
        return;
    }
    let err = relative_error(got, &s, 0);
    assert!(
        err.abs() <= 6.0 * 2f64.powi(-53),
        "{v:?}: {got} off by {err:e}"
    );
}
