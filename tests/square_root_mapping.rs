//! The traditional square-root mapping against exact integer arithmetic and f64
//! formulas: rounding, exact sum, round-trip bounds, uniformity, f32 agreement.

mod common;
mod mapping_common;

use mapping_common::{assert_uniform_over_cells, max_mean, sample_pairs};
use proptest::prelude::*;
use trisample::{Barycentric, LengthError, sample_to_f32, square_root};

const ULP32: f64 = 1.0 / 4_294_967_296.0;

/// `s`, the raw √u0 of `sample`, recovered from b0 (b1 + b2 = s by construction).
fn s_of(b: Barycentric) -> u64 {
    let [_, b1, b2] = b.to_bits();
    u64::from(b1) + u64::from(b2)
}

/// Checks one sample against the exact rational definition of the documented rounding.
fn check_rounding(u: [u32; 2]) {
    let b = square_root::sample(u);
    let [b0, b1, b2] = b.to_bits();
    assert_eq!(u64::from(b0) + u64::from(b1) + u64::from(b2), 1 << 32);
    let s = s_of(b);
    let n = (u128::from(u[0]) << 32) | (1 << 31); // (u0 + 1/2)·2^32 in units of 2^-64
    if u[0] == u32::MAX {
        assert_eq!(s, u64::from(u32::MAX));
    } else {
        // s is the nearest integer to √n: (2s - 1)² < 4n < (2s + 1)².
        let (lo, hi) = (2 * u128::from(s) - 1, 2 * u128::from(s) + 1);
        assert!(lo * lo < 4 * n && 4 * n < hi * hi, "{u:?}");
    }
    // b1 is (2u1 + 1)·s / 2^33 rounded to nearest, ties up: the remainder of
    // 2^33·b1 against the exact product lies in (-2^32, 2^32].
    let exact = (2 * i128::from(u[1]) + 1) * i128::from(s);
    let diff = exact - (i128::from(b1) << 33);
    assert!(
        (-(1i128 << 32)..(1i128 << 32)).contains(&diff),
        "{u:?}: {diff}"
    );
}

proptest! {
    #[test]
    fn rounding_is_as_documented(u0: u32, u1: u32) {
        check_rounding([u0, u1]);
    }

    #[test]
    fn round_trip_is_within_the_stated_bounds(u0: u32, u1: u32) {
        let b = square_root::sample([u0, u1]);
        let s = s_of(b);
        let [v0, v1] = square_root::invert(b);
        prop_assert!(u0.abs_diff(v0) <= 1);
        // |Δu1| ≤ 2^31/s + 1, in integers.
        prop_assert!(u64::from(u1.abs_diff(v1)) * s <= (1 << 31) + s);
    }
}

#[test]
fn edges_and_corners_round_and_round_trip() {
    for u in sample_pairs(1, 0) {
        check_rounding(u);
        let [v0, v1] = square_root::invert(square_root::sample(u));
        assert!(u[0].abs_diff(v0) <= 1, "{u:?}");
        let s = s_of(square_root::sample(u));
        assert!(u64::from(u[1].abs_diff(v1)) * s <= (1 << 31) + s, "{u:?}");
    }
}

#[test]
fn round_trip_is_exact_where_the_map_is_injective() {
    // Below u0 = 2^28, ds/du0 > 2 and the rounding cannot merge samples: invert
    // recovers u0 exactly; u1 exactly where s ≥ 2^31 (b0 ≤ 1/2).
    for [u0, u1] in sample_pairs(2, 200_000) {
        let u0 = u0 >> 4;
        assert_eq!(square_root::invert(square_root::sample([u0, u1]))[0], u0);
    }
    for [u0, u1] in sample_pairs(3, 200_000) {
        let u0 = u0 | 0xC000_0000; // u0 ≥ 3/4, s ≥ 0.866·2^32
        let v1 = square_root::invert(square_root::sample([u0, u1]))[1];
        assert!(u1.abs_diff(v1) <= 1, "{u0} {u1}");
    }
}

#[test]
fn forward_of_inverse_is_the_identity_on_the_image() {
    // For points the map produces, invert finds a sample with the same image: the
    // information lost by invert(sample(u)) is only which of the merged samples it was.
    for u in sample_pairs(4, 200_000) {
        let b = square_root::sample(u);
        assert_eq!(square_root::sample(square_root::invert(b)), b, "{u:?}");
    }
}

#[test]
fn uniform_over_the_basu_owen_cells() {
    assert_uniform_over_cells(0x5eed_0001, square_root::sample);
}

/// pbrt-v3's formula in f64 at sample values `x`, `y`.
fn reference(x: f64, y: f64) -> [f64; 3] {
    let su = x.sqrt();
    [1.0 - su, y * su, (1.0 - y) * su]
}

#[test]
fn fixed_point_and_f32_agree_with_the_f64_formula_and_each_other() {
    for u in sample_pairs(5, 200_000) {
        let mid = u.map(|x| (f64::from(x) + 0.5) * ULP32);
        let fixed = square_root::sample(u)
            .to_bits()
            .map(|x| f64::from(x) * ULP32);
        for (a, r) in fixed.iter().zip(reference(mid[0], mid[1])) {
            // b0 is within 1/2 unit; b1, b2 within 1/2 of their rounding plus their
            // share of s's error: 1 unit in all, plus the f64 formula's own error.
            assert!((a - r).abs() <= 1.001 * ULP32, "{u:?}: {fixed:?}");
        }
        let f = u.map(sample_to_f32);
        let single = square_root::sample_f32(f);
        let r = reference(f64::from(f[0]), f64::from(f[1]));
        for (a, r) in single.iter().zip(r) {
            assert!(
                (f64::from(*a) - r).abs() <= 2f64.powi(-23),
                "{u:?}: {single:?}"
            );
        }
        let sum: f64 = single.iter().map(|&x| f64::from(x)).sum();
        assert!((sum - 1.0).abs() <= 2f64.powi(-23));
        // The two paths differ by the input quantisation δ ≤ 2^-24 (plus the
        // midpoint 2^-33), which √ amplifies to δ / (√x + √y), and the f32 rounding.
        let (x, y) = (mid[0], f64::from(f[0]));
        let tol = 2f64.powi(-22) + 2f64.powi(-24) / (x.sqrt() + y.sqrt());
        for (a, b) in fixed.iter().zip(single) {
            assert!((a - f64::from(b)).abs() <= tol, "{u:?}");
        }
    }
}

#[test]
fn f32_round_trip() {
    for u in sample_pairs(6, 200_000) {
        let f = u.map(sample_to_f32);
        let back = square_root::invert_f32(square_root::sample_f32(f));
        assert!(
            (back[0] - f[0]).abs() <= 4.0 * f32::EPSILON / 2.0,
            "{f:?} {back:?}"
        );
        // At u0 = 0 (vertex A) u1 is lost; the inverse then gives 0.
        if f[0] > 0.0 {
            assert!(
                (back[1] - f[1]).abs() <= 4.0 * f32::EPSILON / 2.0,
                "{f:?} {back:?}"
            );
        }
    }
}

#[test]
fn slices_are_the_scalar_map() {
    let input = sample_pairs(7, 100);
    let mut out = vec![square_root::sample([0, 0]); input.len()];
    <trisample::SquareRoot as trisample::Mapping>::sample_slice(&input, &mut out).unwrap();
    assert!(
        input
            .iter()
            .zip(&out)
            .all(|(&u, &b)| square_root::sample(u) == b)
    );
    let mut back = vec![[0u32; 2]; out.len()];
    <trisample::SquareRoot as trisample::Mapping>::invert_slice(&out, &mut back).unwrap();
    assert!(
        out.iter()
            .zip(&back)
            .all(|(&b, &u)| square_root::invert(b) == u)
    );
    assert_eq!(
        <trisample::SquareRoot as trisample::Mapping>::sample_slice(&input, &mut out[1..]),
        Err(LengthError {
            needed: input.len(),
            given: input.len() - 1
        })
    );
}

/// The measured round-trip errors quoted in the README:
/// `cargo test --test uniform_mapping -- --ignored --nocapture`.
#[test]
#[ignore = "report: prints measured errors"]
fn report_round_trip_errors() {
    let pairs = sample_pairs(8, 4_000_000);
    let trips: Vec<([u32; 2], [u32; 2])> = pairs
        .iter()
        .map(|&u| (u, square_root::invert(square_root::sample(u))))
        .collect();
    let (m0, t0) = max_mean(trips.iter().map(|(u, v)| f64::from(u[0].abs_diff(v[0]))));
    let (m1, t1) = max_mean(trips.iter().map(|(u, v)| f64::from(u[1].abs_diff(v[1]))));
    let exact = trips.iter().filter(|(u, v)| u == v).count();
    let (m1h, t1h) = max_mean(
        trips
            .iter()
            .filter(|(u, _)| s_of(square_root::sample(*u)) >= 1 << 31)
            .map(|(u, v)| f64::from(u[1].abs_diff(v[1]))),
    );
    println!("uniform fixed, where b0 <= 1/2: u1 max {m1h} mean {t1h:.3} (units 2^-32)");
    println!(
        "uniform fixed invert(sample(u)), {} pairs: u0 max {m0} mean {t0:.3}, u1 max {m1} mean {t1:.3} (units 2^-32); exact {:.1} %",
        pairs.len(),
        100.0 * exact as f64 / pairs.len() as f64
    );
    let (mp, tp) = max_mean(pairs.iter().flat_map(|&u| {
        let b = square_root::sample(u);
        let c = square_root::sample(square_root::invert(b));
        b.to_bits()
            .into_iter()
            .zip(c.to_bits())
            .map(|(x, y)| f64::from(x.abs_diff(y)))
    }));
    println!("uniform fixed sample(invert(b)) - b: max {mp} mean {tp:.3} (units 2^-32)");
    let (mf, tf) = max_mean(pairs.iter().filter(|u| u[0] >= 256).flat_map(|&u| {
        let f = u.map(sample_to_f32);
        let back = square_root::invert_f32(square_root::sample_f32(f));
        [(back[0] - f[0]) as f64, (back[1] - f[1]) as f64].map(|d| d / 2f64.powi(-24))
    }));
    println!(
        "uniform f32 invert_f32(sample_f32(u)) - u: max {mf} mean {tf:.3} (units 2^-24; u0 > 0, u1 is lost at vertex A)"
    );
    let (ms, ts) = max_mean(pairs.iter().map(|&u| {
        let b = square_root::sample_f32(u.map(sample_to_f32));
        (b.iter().map(|&x| f64::from(x)).sum::<f64>() - 1.0) / 2f64.powi(-24)
    }));
    println!("uniform f32 |b0 + b1 + b2 - 1|: max {ms} mean {ts:.3} (units 2^-24)");
}
