//! `trisample::basu_owen`: the mapping both ways, 32 and 64 bits, and the `f32` façade.

use super::barycentric::{assert_exact_sum, point, point_64};
use super::slices;
use trisample::{Barycentric, basu_owen, sample_from_f32, sample_to_f32};

/// The level-`d` cell that the inverse's documentation assigns to a point with raw
/// coordinates `bits` (`d` = half the word size), as the floors `(I, J, K)` of its
/// coordinates scaled by `2^d`: a point not on the grid lies in the upright cell
/// (floors sum to `2^d - 1`) or strictly inside an inverted one (`2^d - 2`); a grid
/// vertex (floors sum to `2^d`) goes to the upright cell having it as `C` corner (`K`
/// lowered), or as `A` corner (`I` lowered) on the edge `b2 = 0`.
fn documented_cell(floors: [u64; 3], d: u32) -> [u64; 3] {
    let [i, j, k] = floors;
    let sum = i + j + k;
    let side = 1u64 << d;
    if sum == side {
        if k > 0 { [i, j, k - 1] } else { [i - 1, j, k] }
    } else {
        assert!(sum == side - 1 || sum == side - 2, "floors {floors:?}");
        floors
    }
}

/// `sample(u)`: strictly inside, exact sum, `invert` undoes it, and `pdf` is 2.
pub fn sample(u: u32) {
    let b = basu_owen::sample(u);
    assert_exact_sum(b);
    assert!(b.to_bits().iter().all(|&x| x != 0), "u = {u:#x}: {b:?}");
    assert_eq!(basu_owen::invert(b), u);
    assert_eq!(basu_owen::pdf(b), 2.0);
}

/// `sample_64(u)`: the same for 64 bits.
pub fn sample_64(u: u64) {
    let [b0, b1, b2] = basu_owen::sample_64(u).to_bits();
    assert_eq!(u128::from(b0) + u128::from(b1) + u128::from(b2), 1 << 64);
    assert!(b0 != 0 && b1 != 0 && b2 != 0, "u = {u:#x}");
    assert_eq!(basu_owen::invert_64(basu_owen::sample_64(u)), u);
}

/// `invert(b)` for any point (built from two arbitrary words): the returned sample's
/// cell is the one the documented boundary rule assigns to `b`, and re-inverting its
/// centroid gives the same sample.
pub fn invert(x: u32, y: u32) {
    let b = point(x, y);
    let s = basu_owen::invert(b);
    let centroid = basu_owen::sample(s);
    assert_eq!(basu_owen::invert(centroid), s);
    // The centroid is strictly inside its cell, so its floors are the cell's indices.
    let cell = centroid.to_bits().map(|c| u64::from(c >> 16));
    let floors = b.to_bits().map(|c| u64::from(c >> 16));
    assert_eq!(cell, documented_cell(floors, 16), "{b:?} -> {s:#x}");
}

/// `invert_64` for any 64-bit point, with the same rule at level 32.
pub fn invert_64(x: u64, y: u64) {
    let b = point_64(x, y);
    let s = basu_owen::invert_64(b);
    let centroid = basu_owen::sample_64(s);
    assert_eq!(basu_owen::invert_64(centroid), s);
    let cell = centroid.to_bits().map(|c| c >> 32);
    let floors = b.to_bits().map(|c| c >> 32);
    assert_eq!(cell, documented_cell(floors, 32), "{b:?} -> {s:#x}");
}

/// `sample_f32` on any bit pattern: finite coordinates in `(0, 1)`, each the correctly
/// rounded value of the exact centroid of the cell of `sample_from_f32(u)` (so within
/// half an `f32` ulp plus `2^-32` of its 0.32 value), summing to one within `2^-22`.
pub fn sample_f32(bits: u32) {
    let u = f32::from_bits(bits);
    let got = basu_owen::sample_f32(u);
    let raw = basu_owen::sample(sample_from_f32(u)).to_bits();
    for (&f, &r) in got.iter().zip(&raw) {
        assert!(f.is_finite() && f > 0.0 && f < 1.0, "u = {u:?}: {got:?}");
        let exact = f64::from(r) / 4_294_967_296.0;
        let tolerance = f64::from(f) * f64::from(f32::EPSILON) / 2.0 + 2f64.powi(-32);
        assert!(
            (f64::from(f) - exact).abs() <= tolerance,
            "u = {u:?}: {f} vs {exact}"
        );
    }
    let sum = got[0] + got[1] + got[2];
    assert!(
        (sum - 1.0).abs() <= 2.0 * f32::EPSILON,
        "u = {u:?}: sum {sum}"
    );
    // The f32 round trip: the point falls back into the cell it came from.
    assert_eq!(
        basu_owen::invert_f32(got),
        sample_to_f32(sample_from_f32(u)),
        "u = {u:?}"
    );
}

/// `barycentric_from_f32` on any two bit patterns follows its documented rules: clamp and
/// truncate each coordinate as `sample_from_f32` does, lower `b1` onto the edge `b2 = 0`
/// if `b0 + b1 > 1`, and move vertex `C` inside by `2^-32`.
pub fn barycentric_from_f32(bits0: u32, bits1: u32) -> Barycentric {
    let (f0, f1) = (f32::from_bits(bits0), f32::from_bits(bits1));
    let p = trisample::Barycentric::from_f32(f0, f1);
    assert_exact_sum(p);
    let [b0, b1, _] = p.to_bits().map(u64::from);
    let (x, y) = (
        u64::from(sample_from_f32(f0)),
        u64::from(sample_from_f32(f1)),
    );
    if x == 0 && y == 0 {
        assert_eq!(b0 + b1, 1, "({f0:?}, {f1:?}) -> {p:?}");
    } else {
        assert_eq!((b0, b1), (x, y.min((1 << 32) - x)), "({f0:?}, {f1:?})");
    }
    p
}

/// `invert_f32` on any two bit patterns: a finite sample in `[0, 1)` on the `2^-24`
/// grid, the one of the cell containing the clamped point.
pub fn invert_f32(bits0: u32, bits1: u32) {
    let (f0, f1) = (f32::from_bits(bits0), f32::from_bits(bits1));
    let p = barycentric_from_f32(bits0, bits1);
    let s = basu_owen::invert_f32([f0, f1, f32::NAN]); // b2 is not read
    assert!(
        s.is_finite() && (0.0..1.0).contains(&s),
        "({f0:?}, {f1:?}) -> {s}"
    );
    assert_eq!(s, sample_to_f32(basu_owen::invert(p)));
}

/// `sample_slice` is `sample` element-wise, or `LengthError` leaving `out` alone.
pub fn sample_slice(samples: &[u32], out_len: usize) {
    let fills = [point(1 << 31, 1 << 31), point(1, u32::MAX)];
    slices::check(
        samples,
        out_len,
        fills,
        <trisample::BasuOwen as trisample::Mapping>::sample_slice,
        basu_owen::sample,
    );
}

/// `sample_f32_slice` is `sample_f32` element-wise (inputs as arbitrary bit patterns).
pub fn sample_f32_slice(bits: &[u32], out_len: usize) {
    let samples: Vec<f32> = bits.iter().map(|&b| f32::from_bits(b)).collect();
    slices::check(
        &samples,
        out_len,
        [[-1.0; 3], [2.0; 3]],
        basu_owen::sample_f32_slice,
        basu_owen::sample_f32,
    );
}

/// `invert_slice` is `invert` element-wise (points from arbitrary pairs of words).
pub fn invert_slice(pairs: &[(u32, u32)], out_len: usize) {
    let points: Vec<Barycentric> = pairs.iter().map(|&(x, y)| point(x, y)).collect();
    slices::check(
        &points,
        out_len,
        [0, u32::MAX],
        <trisample::BasuOwen as trisample::Mapping>::invert_slice,
        basu_owen::invert,
    );
}

/// `sample_64_f64` on any bit pattern: finite coordinates in `(0, 1)` within an `f64`
/// rounding of the 0.64 centroid of `sample_from_f64(u)`, summing to one within `2^-51`.
pub fn sample_64_f64(bits: u64) {
    let u = f64::from_bits(bits);
    let got = basu_owen::sample_64_f64(u);
    let raw = basu_owen::sample_64(trisample::sample_from_f64(u)).to_bits();
    for (&f, &r) in got.iter().zip(&raw) {
        assert!(f.is_finite() && f > 0.0 && f < 1.0, "u = {u:?}: {got:?}");
        // r as f64 rounds (2^-53 relative) on top of the result's own rounding.
        let fixed = r as f64 / 18_446_744_073_709_551_616.0;
        assert!(
            (f - fixed).abs() <= f * 2f64.powi(-52) + 2f64.powi(-64),
            "u = {u:?}"
        );
    }
    let sum = got[0] + got[1] + got[2];
    assert!((sum - 1.0).abs() <= 2f64.powi(-51), "u = {u:?}: sum {sum}");
    // invert_64_f64 finds the cell back: the 64-bit sample of `u`, rounded down to the
    // f64 grid of 2^-53 below one (the level-32 cell's centroid, rounded to f64, stays
    // inside the cell: its sides are 2^-32, far above f64's 2^-53).
    let sample = trisample::sample_from_f64(u);
    let expected = (sample >> 11) as f64 * 2f64.powi(-53);
    assert_eq!(basu_owen::invert_64_f64(got), expected, "u = {u:?}");
}

/// `sample_64_slice` / `invert_64_slice` are the scalar maps, or `LengthError`.
pub fn slices_64(samples: &[u64], out_len: usize) {
    let fills = [point_64(1 << 63, 1 << 63), point_64(1, u64::MAX)];
    slices::check(
        samples,
        out_len,
        fills,
        <trisample::BasuOwen64 as trisample::Mapping>::sample_slice,
        basu_owen::sample_64,
    );
    let points: Vec<_> = samples
        .iter()
        .map(|&x| point_64(x, x.rotate_left(7)))
        .collect();
    slices::check(
        &points,
        out_len,
        [0, u64::MAX],
        <trisample::BasuOwen64 as trisample::Mapping>::invert_slice,
        basu_owen::invert_64,
    );
}
