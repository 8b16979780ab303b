//! `trisample::square_root`: the square-root mapping, fixed point and `f32`.

use super::barycentric::{assert_exact_sum, point};
use super::slices;
use trisample::{Barycentric, square_root};

/// `sample([u0, u1])` follows the documented rounding, checked in exact integers:
/// `s = 1 - b0` is the nearest integer to `√((2u0 + 1)·2^31)` (`2^32 - 1` for
/// `u0 = u32::MAX`), `b1` is `(2u1 + 1)·s / 2^33` rounded (ties up), `b1 + b2 = s`; and
/// the round trip is within the documented bounds `|Δu0| ≤ 1`, `|Δu1| ≤ 2^31/s + 1`.
pub fn sample(u0: u32, u1: u32) {
    let b = square_root::sample([u0, u1]);
    assert_exact_sum(b);
    let [b0, b1, b2] = b.to_bits().map(u128::from);
    let s = (1 << 32) - b0;
    if u0 == u32::MAX {
        assert_eq!(s, (1 << 32) - 1);
    } else {
        let n4 = (2 * u128::from(u0) + 1) << 33; // 4·N
        // s is nearest to √N iff (s - ½)² < N < (s + ½)² (√N is never a half-integer).
        let (below, above) = ((2 * s - 1).pow(2), (2 * s + 1).pow(2));
        assert!(below < n4 && n4 < above, "u0 = {u0}: s = {s}");
    }
    let t = (2 * u128::from(u1) + 1) * s; // b1 = round(t / 2^33)
    assert!(
        (b1 << 33) <= t + (1 << 32) && t + (1 << 32) < ((b1 + 1) << 33),
        "u1 = {u1}"
    );
    assert_eq!(b1 + b2, s);
    let [v0, v1] = square_root::invert(b);
    assert!(u0.abs_diff(v0) <= 1, "u0 {u0} -> {v0}");
    assert!(
        u128::from(u1.abs_diff(v1)) <= (1 << 31) / s + 1,
        "u1 {u1} -> {v1}, s {s}"
    );
    assert_eq!(square_root::pdf(b), 2.0);
}

/// `invert(b)` is `[⌊s²/2^32⌋, ⌊b1·2^32/s⌋]` with `s = b1 + b2`, saturated.
pub fn invert(x: u32, y: u32) {
    let b = point(x, y);
    let [_, b1, b2] = b.to_bits().map(u128::from);
    let s = b1 + b2;
    let expected = [(s * s) >> 32, (b1 << 32) / s].map(|v| v.min(u32::MAX.into()) as u32);
    assert_eq!(square_root::invert(b), expected, "{b:?}");
}

/// `sample_f32` on any bit patterns: finite, in `[0, 1]`, summing to one within `2^-23`,
/// and within `2^-23` of the exact formula on the clamped inputs.
pub fn sample_f32(bits0: u32, bits1: u32) {
    let u = [f32::from_bits(bits0), f32::from_bits(bits1)];
    let got = square_root::sample_f32(u);
    assert!(
        got.iter().all(|&x| (0.0..=1.0).contains(&x)),
        "{u:?} -> {got:?}"
    );
    let sum = f64::from(got[0]) + f64::from(got[1]) + f64::from(got[2]);
    assert!((sum - 1.0).abs() <= 2f64.powi(-23), "{u:?}: sum {sum}");
    let clamp = |x: f32| {
        let x = f64::from(x);
        if x.is_nan() || x <= 0.0 {
            0.0
        } else {
            x.min(1.0 - 2f64.powi(-24))
        }
    };
    let su = clamp(u[0]).sqrt();
    let exact = [1.0 - su, clamp(u[1]) * su, (1.0 - clamp(u[1])) * su];
    for (&g, &e) in got.iter().zip(&exact) {
        assert!(
            (f64::from(g) - e).abs() <= 2f64.powi(-23),
            "{u:?}: {got:?} vs {exact:?}"
        );
    }
}

/// `invert_f32` on any three bit patterns: finite, in `[0, 1)`.
pub fn invert_f32(bits: [u32; 3]) {
    let b = bits.map(f32::from_bits);
    let u = square_root::invert_f32(b);
    assert!(u.iter().all(|&x| (0.0..1.0).contains(&x)), "{b:?} -> {u:?}");
}

/// The slice forms are the scalar maps, or `LengthError` leaving `out` alone.
pub fn slices(samples: &[(u32, u32)], out_len: usize) {
    let samples: Vec<[u32; 2]> = samples.iter().map(|&(a, b)| [a, b]).collect();
    let edge = [point(1 << 31, 1 << 31), point(1, u32::MAX)];
    slices::check(
        &samples,
        out_len,
        edge,
        <trisample::SquareRoot as trisample::Mapping>::sample_slice,
        square_root::sample,
    );
    let points: Vec<Barycentric> = samples.iter().map(|&[a, b]| point(a, b)).collect();
    slices::check(
        &points,
        out_len,
        [[0; 2], [u32::MAX; 2]],
        <trisample::SquareRoot as trisample::Mapping>::invert_slice,
        square_root::invert,
    );
}
