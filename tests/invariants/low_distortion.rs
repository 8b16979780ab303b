//! `trisample::low_distortion`: Heitz's map, fixed point and `f32`.

use super::barycentric::{assert_exact_sum, point};
use super::slices;
use trisample::{Barycentric, low_distortion};

/// `sample` has an exact sum and `invert(sample(u))` is `u` with the halved coordinate's
/// lowest bit cleared (`u0` when `u0 < u1`, else `u1`; `[0, 0]` gives `[1, 0]`).
pub fn sample(u0: u32, u1: u32) {
    let b = low_distortion::sample([u0, u1]);
    assert_exact_sum(b);
    let expected = match (u0, u1) {
        (0, 0) => [1, 0],
        _ if u0 < u1 => [u0 & !1, u1],
        _ => [u0, u1 & !1],
    };
    assert_eq!(low_distortion::invert(b), expected, "[{u0}, {u1}]");
    assert_eq!(low_distortion::pdf(b), 2.0);
}

/// `sample(invert(b)) == b` for every point with `b2 > 0`; on the edge `b2 = 0` one
/// coordinate saturates to `u32::MAX`.
pub fn invert(x: u32, y: u32) {
    let b = point(x, y);
    let u = low_distortion::invert(b);
    if b.to_bits()[2] > 0 {
        assert_eq!(low_distortion::sample(u), b);
    } else {
        assert!(u.contains(&u32::MAX), "{b:?} -> {u:?}");
    }
}

/// `sample_f32` on any bit patterns: finite, in `[0, 1]`, summing to one within `2^-24`.
pub fn sample_f32(bits0: u32, bits1: u32) {
    let u = [f32::from_bits(bits0), f32::from_bits(bits1)];
    let got = low_distortion::sample_f32(u);
    assert!(
        got.iter().all(|&x| (0.0..=1.0).contains(&x)),
        "{u:?} -> {got:?}"
    );
    let sum = f64::from(got[0]) + f64::from(got[1]) + f64::from(got[2]);
    assert!(
        (sum - 1.0).abs() <= 2f64.powi(-24),
        "{u:?}: {got:?} sum {sum}"
    );
}

/// `invert_f32` on any three bit patterns: finite, in `[0, 1)`.
pub fn invert_f32(bits: [u32; 3]) {
    let b = bits.map(f32::from_bits);
    let u = low_distortion::invert_f32(b);
    assert!(u.iter().all(|&x| (0.0..1.0).contains(&x)), "{b:?} -> {u:?}");
}

/// The slice forms are the scalar maps, or `LengthError` leaving `out` alone.
pub fn slices(samples: &[(u32, u32)], out_len: usize) {
    let samples: Vec<[u32; 2]> = samples.iter().map(|&(a, b)| [a, b]).collect();
    let edge = [point(1 << 31, 1 << 31), point(u32::MAX, 1)];
    slices::check(
        &samples,
        out_len,
        edge,
        <trisample::LowDistortion as trisample::Mapping>::sample_slice,
        low_distortion::sample,
    );
    let points: Vec<Barycentric> = samples.iter().map(|&[a, b]| point(a, b)).collect();
    let fills = [[0; 2], [3; 2]];
    slices::check(
        &points,
        out_len,
        fills,
        <trisample::LowDistortion as trisample::Mapping>::invert_slice,
        low_distortion::invert,
    );
}
