//! Heitz's low-distortion map against the exact rational formula: exactness of both
//! directions, uniformity, f32 agreement.

mod common;
mod mapping_common;

use common::TestRng;
use mapping_common::{assert_uniform_over_cells, max_mean, sample_pairs};
use proptest::prelude::*;
use rand::RngCore;
use trisample::{Barycentric, LengthError, low_distortion, sample_to_f32};

/// Heitz's formula in exact rationals: `[b0, b1, b2]` in units of `2^-33`.
fn heitz_exact(u: [u32; 2]) -> [i128; 3] {
    let (u0, u1) = (2 * i128::from(u[0]), 2 * i128::from(u[1]));
    let (b0, b1) = if u0 < u1 {
        (u0 / 2, u1 - u0 / 2)
    } else {
        (u0 - u1 / 2, u1 / 2)
    };
    [b0, b1, (1i128 << 33) - b0 - b1]
}

/// The documented effective sample: the halved coordinate's lowest bit cleared, and
/// `[0, 0]` moved to `[1, 0]`.
fn effective(u: [u32; 2]) -> [u32; 2] {
    match u {
        [0, 0] => [1, 0],
        [u0, u1] if u0 < u1 => [u0 & !1, u1],
        [u0, u1] => [u0, u1 & !1],
    }
}

fn check(u: [u32; 2]) {
    let b = low_distortion::sample(u);
    let e = effective(u);
    // The halved coordinate is even, so the exact image is on the 0.32 grid.
    let exact = heitz_exact(e).map(|x| {
        assert_eq!(x & 1, 0);
        x >> 1
    });
    assert_eq!(b.to_bits().map(i128::from), exact, "{u:?}");
    assert_eq!(low_distortion::invert(b), e, "{u:?}");
}

/// A random point of the triangle with b2 > 0.
fn random_point(rng: &mut TestRng) -> Barycentric {
    loop {
        let (b0, b1) = (rng.next_u32(), rng.next_u32());
        let s = u64::from(b0) + u64::from(b1);
        if s < 1 << 32 && s > 0 {
            return Barycentric::from_bits(b0, b1, (1u64 << 32).wrapping_sub(s) as u32).unwrap();
        }
    }
}

proptest! {
    #[test]
    fn forward_is_the_exact_image_and_inverse_recovers_it(u0: u32, u1: u32) {
        check([u0, u1]);
    }

    #[test]
    fn forward_of_inverse_is_the_identity(b0: u32, b1: u32) {
        let s = u64::from(b0) + u64::from(b1);
        prop_assume!(s > 0 && s < 1 << 32);
        let b = Barycentric::from_bits(b0, b1, ((1u64 << 32) - s) as u32).unwrap();
        prop_assert_eq!(low_distortion::sample(low_distortion::invert(b)), b);
    }
}

#[test]
fn edges_corners_and_the_diagonal() {
    for u in sample_pairs(11, 0) {
        check(u);
    }
    let mut rng = common::rng(12);
    for _ in 0..100_000 {
        let a = rng.next_u32();
        for u in [[a, a], [a, a.wrapping_add(1)], [a.wrapping_add(1), a]] {
            check(u);
        }
        let b = random_point(&mut rng);
        assert_eq!(low_distortion::sample(low_distortion::invert(b)), b);
    }
}

#[test]
fn uniform_over_the_basu_owen_cells() {
    assert_uniform_over_cells(0x5eed_0002, low_distortion::sample);
}

#[test]
fn fixed_point_and_f32_agree() {
    // f32 samples are multiples of 2^-24 (exact in both paths); f32 halving is exact
    // and each f32 result is within one rounding (2^-24, results below one) of the
    // exact value the fixed-point map gives for the same (even-rounded) sample.
    for u in sample_pairs(13, 200_000) {
        let u = u.map(|x| x & !0x1FF); // multiples of 2^-23: halving stays on the grid
        let f = low_distortion::sample_f32(u.map(sample_to_f32));
        let fixed = low_distortion::sample(u).to_bits();
        for (a, x) in f.iter().zip(fixed) {
            let d = (f64::from(*a) - f64::from(x) / 4_294_967_296.0).abs();
            assert!(d <= 2f64.powi(-24), "{u:?}: {f:?}");
        }
        let back = low_distortion::invert_f32(f);
        let expect = low_distortion::invert(low_distortion::sample(u)).map(sample_to_f32);
        for (a, x) in back.iter().zip(expect) {
            assert!(
                (a - x).abs() <= 2.0 * f32::EPSILON,
                "{u:?}: {back:?} {expect:?}"
            );
        }
    }
}

#[test]
fn slices_are_the_scalar_map() {
    let input = sample_pairs(14, 100);
    let mut out = vec![low_distortion::sample([0, 0]); input.len()];
    <trisample::LowDistortion as trisample::Mapping>::sample_slice(&input, &mut out).unwrap();
    assert!(
        input
            .iter()
            .zip(&out)
            .all(|(&u, &b)| low_distortion::sample(u) == b)
    );
    let mut back = vec![[0u32; 2]; out.len()];
    <trisample::LowDistortion as trisample::Mapping>::invert_slice(&out, &mut back).unwrap();
    assert!(back.iter().zip(&input).all(|(&v, &u)| v == effective(u)));
    assert_eq!(
        <trisample::LowDistortion as trisample::Mapping>::invert_slice(&out[1..], &mut back),
        Err(LengthError {
            needed: input.len() - 1,
            given: input.len()
        })
    );
}

/// The measured round-trip errors quoted in the README:
/// `cargo test --test low_distortion_mapping -- --ignored --nocapture`.
#[test]
#[ignore = "report: prints measured errors"]
fn report_round_trip_errors() {
    let pairs = sample_pairs(15, 4_000_000);
    let d = |u: [u32; 2], v: [u32; 2]| [u[0].abs_diff(v[0]), u[1].abs_diff(v[1])].map(f64::from);
    let (m, t) = max_mean(
        pairs
            .iter()
            .flat_map(|&u| d(u, low_distortion::invert(low_distortion::sample(u)))),
    );
    println!(
        "low-distortion fixed invert(sample(u)) - u, {} pairs: max {m} mean {t:.3} (units 2^-32; the dropped low bit)",
        pairs.len()
    );
    let (mf, tf) = max_mean(pairs.iter().flat_map(|&u| {
        let f = u.map(sample_to_f32);
        let back = low_distortion::invert_f32(low_distortion::sample_f32(f));
        [(back[0] - f[0]) as f64, (back[1] - f[1]) as f64].map(|d| d / 2f64.powi(-24))
    }));
    println!(
        "low-distortion f32 invert_f32(sample_f32(u)) - u: max {mf} mean {tf:.3} (units 2^-24)"
    );
    let (ms, ts) = max_mean(pairs.iter().map(|&u| {
        let b = low_distortion::sample_f32(u.map(sample_to_f32));
        (b.iter().map(|&x| f64::from(x)).sum::<f64>() - 1.0) / 2f64.powi(-24)
    }));
    println!("low-distortion f32 |b0 + b1 + b2 - 1|: max {ms} mean {ts:.3} (units 2^-24)");
}
