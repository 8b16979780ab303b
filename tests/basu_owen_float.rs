//! The f32 façade against a faithful f32 port of the seed's code, and against the exact
//! rational centroid.

mod common;

use common::seed_loop_exact;
use trisample::{basu_owen, sample_from_f32};

/// The seed's `LowDiscrepancySampleTriangle`, line by line in f32, including its
/// conversion `uint32_t uf = u * (1ull << 32)`. That conversion is undefined in C when
/// `u * 2^32 >= 2^32`; on x86-64 compilers emit a conversion through a 64-bit integer,
/// which wraps 2^32 to 0. That behaviour is emulated here.
fn seed_f32(u: f32) -> [f32; 3] {
    let product = u * 4_294_967_296.0f32;
    let uf = (product as u64) as u32;
    type P = (f32, f32);
    let add = |p: P, q: P| (p.0 + q.0, p.1 + q.1);
    let half = |p: P| (p.0 / 2.0, p.1 / 2.0);
    let (mut a, mut b, mut c): (P, P, P) = ((1.0, 0.0), (0.0, 1.0), (0.0, 0.0));
    for i in 0..16 {
        let d = (uf >> (2 * (15 - i))) & 0x3;
        let (an, bn, cn) = match d {
            0 => (half(add(b, c)), half(add(a, c)), half(add(a, b))),
            1 => (a, half(add(a, b)), half(add(a, c))),
            2 => (half(add(b, a)), b, half(add(b, c))),
            _ => (half(add(c, a)), half(add(c, b)), c),
        };
        a = an;
        b = bn;
        c = cn;
    }
    let r = add(add(a, b), c);
    let r = (r.0 / 3.0, r.1 / 3.0);
    [r.0, r.1, 1.0 - r.0 - r.1]
}

/// The exact centroid of `u`'s cell, correctly rounded to f32 (via f64: the value
/// n/(3·2^16) is never within 2^-53 relative of an f32 rounding boundary, so the double
/// rounding is exact).
fn exact_f32(u: u32) -> [f32; 3] {
    seed_loop_exact(u.into(), 16).map(|n| (n as f64 / (3.0 * 65536.0)) as f32)
}

#[test]
fn facade_is_the_correctly_rounded_exact_centroid_and_differs_from_the_seed_only_in_b2() {
    // Every f32 in [0, 1) that is a multiple of 2^-24 (16,777,216 inputs), and every
    // f32 below 2^-8 on a coarser stride (the dense small values).
    let step = if cfg!(miri) { 1 << 18 } else { 1 };
    let mut differs = [0u64; 3];
    let mut total = 0u64;
    let mut worst_b2_ulps = 0i64;
    let inputs = (0..1u32 << 24)
        .step_by(step)
        .map(|i| i as f32 / 16_777_216.0)
        .chain((0..0x3b80_0000u32).step_by(step * 997).map(f32::from_bits));
    for u in inputs {
        let ours = basu_owen::sample_f32(u);
        let seed = seed_f32(u);
        let exact = exact_f32(sample_from_f32(u));
        assert_eq!(ours, exact, "u = {u:e}: not the correctly rounded centroid");
        for k in 0..3 {
            if ours[k] != seed[k] {
                differs[k] += 1;
            }
        }
        worst_b2_ulps =
            worst_b2_ulps.max((i64::from(seed[2].to_bits()) - i64::from(exact[2].to_bits())).abs());
        total += 1;
    }
    println!(
        "inputs {total}; differences from the seed's f32 loop: b0 {}, b1 {}, b2 {}; seed's worst b2 error {worst_b2_ulps} ulp",
        differs[0], differs[1], differs[2]
    );
    // The seed's b0, b1 are (A+B+C)/3 with exact sums: correctly rounded, like ours.
    assert_eq!(differs[0], 0);
    assert_eq!(differs[1], 0);
    // Its b2 = 1 - b0 - b1 rounds twice; ours is correctly rounded, so they differ.
    if !cfg!(miri) {
        assert!(differs[2] > 0 && worst_b2_ulps >= 1);
    }
}

#[test]
fn one_and_above_saturate_to_the_last_cell_where_the_seed_wraps_to_the_first() {
    assert_eq!(
        basu_owen::sample_f32(1.0),
        basu_owen::sample_f32(f32::INFINITY)
    );
    assert_eq!(basu_owen::sample_f32(1.0), exact_f32(u32::MAX));
    // The largest f32 below one is exact: sample 2^32 - 2^8, its own cell.
    assert_eq!(
        basu_owen::sample_f32(0.999_999_94),
        exact_f32(u32::MAX - 255)
    );
    // The seed's conversion wraps u = 1.0 to sample 0: the centre cell, far away.
    assert_eq!(seed_f32(1.0), seed_f32(0.0));
    assert_ne!(basu_owen::sample_f32(1.0), basu_owen::sample_f32(0.0));
}

#[test]
fn every_special_f32_gives_a_point_inside_the_triangle() {
    let specials = [
        f32::NAN,
        -f32::NAN,
        f32::from_bits(0x7fc0_0001),
        f32::INFINITY,
        f32::NEG_INFINITY,
        -0.0,
        0.0,
        f32::from_bits(1),
        f32::MIN_POSITIVE,
        -1.0,
        1.0,
        1.5,
        f32::MAX,
        f32::MIN,
    ];
    for u in specials {
        let b = basu_owen::sample_f32(u);
        assert!(b.iter().all(|&x| x > 0.0 && x < 1.0), "u = {u}: {b:?}");
        assert!(
            (b[0] + b[1] + b[2] - 1.0).abs() <= 2.0 * f32::EPSILON,
            "u = {u}: {b:?}"
        );
    }
    // NaN and everything below 2^-32 is sample 0.
    assert_eq!(basu_owen::sample_f32(f32::NAN), exact_f32(0));
    assert_eq!(basu_owen::sample_f32(-5.0), exact_f32(0));
    assert_eq!(basu_owen::sample_f32(1e-30), exact_f32(0));
}

#[test]
fn invert_f32_returns_the_sample_of_the_cell() {
    for u in (0..u32::MAX).step_by(if cfg!(miri) { 1 << 28 } else { 40_009 }) {
        let u = u & !0xFF; // representable exactly as f32
        let back = basu_owen::invert_f32(basu_owen::sample_f32(trisample::sample_to_f32(u)));
        // The f32 centroid is within 2^-24 of the exact one, far inside the cell (its
        // centroid is at least 2^-16/3 from every edge), so the inverse finds u itself.
        assert_eq!(sample_from_f32(back), u, "u = {u:#x}");
    }
}

#[test]
fn f64_facade_is_the_correctly_rounded_level_32_centroid() {
    // n / (3·2^32) with n < 2^34: f64 division of exact integers is correctly rounded,
    // so the reference is n as f64 / (3·2^32) computed from the exact seed loop.
    let mut r = common::rng(99);
    for _ in 0..if cfg!(miri) { 20 } else { 200_000 } {
        let u: u64 = rand::Rng::random(&mut r);
        let f = (u >> 11) as f64 / 9_007_199_254_740_992.0; // exact, in [0, 1)
        let exact = seed_loop_exact(trisample::sample_from_f64(f), 32)
            .map(|n| n as f64 / 3.0 / 4_294_967_296.0);
        assert_eq!(basu_owen::sample_64_f64(f), exact, "u = {f}");
    }
    assert_eq!(
        basu_owen::sample_64_f64(f64::NAN),
        basu_owen::sample_64_f64(0.0)
    );
    assert_eq!(
        basu_owen::sample_64_f64(1.0),
        seed_loop_exact(u64::MAX, 32).map(|n| n as f64 / 3.0 / 4_294_967_296.0)
    );
}
