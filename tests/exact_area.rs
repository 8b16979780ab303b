//! Triangle, FixedTriangle and Mesh areas against exact rational arithmetic, on thin,
//! huge, tiny and nearly degenerate triangles down to height/base = 1e-9, within the
//! bound derived in the crate's geometry kernel (`src/geometry.rs`):
//! `2^-24 + (5.5 + 3K)·2^-53` for `f32` vertices (`K = |e0||e1| / |e0 × e1|`) and
//! `6·2^-53` for `i32` ones. Issue 20's defect 1 (the Gram form cancelled: area 0 for
//! `[[1,0,0],[1,1e-9,0],[0,0,0]]`, 10% off for a thin triangle far from the origin).

mod common;
mod invariants;

use invariants::area::{check_f32, check_i32, scaled, twice_area_squared};
use num_bigint::BigInt;
use rand::Rng;
use trisample::BasuOwen;
use trisample::{FixedTriangle, Triangle};

#[test]
fn the_issue_cases_have_their_exact_areas() {
    // Area 0, degenerate, pdf 0 and an inverse of 0xffffffff before the kernel.
    let thin = [[1.0, 0.0, 0.0], [1.0, 1e-9, 0.0], [0.0, 0.0, 0.0]];
    assert!(check_f32(thin, "issue").abs() < 1e-6);
    assert!(!Triangle::new(thin).unwrap().is_degenerate());
    let t = Triangle::new(thin).unwrap();
    for u in [0x1234_5678, 0x8000_0000, 0xdead_beef, 0] {
        assert_eq!(t.invert::<BasuOwen>(t.sample::<BasuOwen>(u)), u);
    }
    // 5.524e-3 where the exact area is 5.000e-3 (a 10% wrong pdf).
    check_f32(
        [[1000.0, 0.0, 0.0], [1000.0, 1e-5, 0.0], [0.0, 0.0, 0.0]],
        "issue",
    );
    // FixedTriangle: 0 where the exact area is 1e9.
    let f = FixedTriangle::new([[2_000_000_000, 0, 0], [2_000_000_000, 1, 0], [0, 0, 0]]);
    assert_eq!(f.area(), 1e9);
    assert_eq!(f.pdf(), 1e-9);
}

/// Random thin triangles: a base of random direction and length, the apex at a relative
/// height of 1e-9 to 1e-1, the whole translated by an offset up to 1e3 base lengths,
/// every vertex rounded to f32 (the exact area is of the rounded vertices).
#[test]
fn random_thin_triangles_are_within_the_derived_bound() {
    let mut rng = common::rng(20);
    let n = if cfg!(miri) { 20 } else { 20_000 };
    for _ in 0..n {
        let scale = 10f64.powf(rng.random_range(-15.0..15.0));
        let offset = scale * 10f64.powf(rng.random_range(-3.0..3.0));
        let rel_height = 10f64.powf(rng.random_range(-9.0..-1.0));
        let mut dir = || -> [f64; 3] { core::array::from_fn(|_| rng.random_range(-1.0..1.0)) };
        let (d, o, w) = (dir(), dir(), dir());
        let a = [0, 1, 2].map(|i| o[i] * offset);
        let b = [0, 1, 2].map(|i| a[i] + d[i] * scale);
        let along = rng.random_range(-0.5..1.5);
        // The apex: along the base, then off it by rel_height·|base| along w.
        let c = [0, 1, 2].map(|i| a[i] + along * d[i] * scale + w[i] * rel_height * scale);
        let v = [a, b, c].map(|p| p.map(|x| x as f32));
        let s = twice_area_squared(v.map(|p| p.map(scaled)));
        if s == BigInt::from(0) {
            continue; // rounding to f32 made it collinear: checked below as degenerate
        }
        let order = rng.random_range(0..3);
        let v = [v[order], v[(order + 1) % 3], v[(order + 2) % 3]];
        let err = check_f32(v, "random");
        // The issue's acceptance: within 1e-6 for height/base down to 1e-9.
        assert!(err.abs() < 1e-6, "{v:?}: {err:e}");
        assert!(!Triangle::new(v).unwrap().is_degenerate());
    }
}

#[test]
fn huge_tiny_and_exactly_degenerate_triangles() {
    check_f32(
        [[1e19, 0.0, 0.0], [0.0, 1e19, 0.0], [0.0, 0.0, 0.0]],
        "huge",
    );
    check_f32(
        [[1e19, 0.0, 0.0], [1e19, 1e10, 0.0], [0.0, 0.0, 0.0]],
        "huge thin",
    );
    check_f32(
        [[1e-18, 0.0, 0.0], [0.0, 1e-18, 0.0], [0.0, 0.0, 0.0]],
        "tiny",
    );
    check_f32([[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1e-9, 0.0]], "cap");
    // Exactly collinear or coincident: area exactly 0, however the vertices are spread.
    for v in [
        [[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [2.0, 2.0, 2.0]],
        [[1e-30, 1e-30, 0.0], [3e30, 3e30, 0.0], [-7.0, -7.0, 0.0]],
        [[5.0; 3]; 3],
    ] {
        let t = Triangle::new(v).unwrap();
        assert!(
            t.is_degenerate() && t.area() == 0.0 && t.pdf() == 0.0,
            "{v:?}"
        );
    }
    // An area that underflows f32 is degenerate (documented); one that overflows is ∞.
    let t = Triangle::new([[1e-30, 0.0, 0.0], [0.0, 1e-30, 0.0], [0.0; 3]]).unwrap();
    assert!(t.is_degenerate());
    let t = Triangle::new([[3e38, 0.0, 0.0], [0.0, 3e38, 0.0], [-3e38, -3e38, 0.0]]).unwrap();
    assert_eq!((t.area(), t.pdf()), (f32::INFINITY, 0.0));
}

#[test]
fn fixed_triangles_are_within_1e_15_of_the_exact_area() {
    let mut rng = common::rng(21);
    let n = if cfg!(miri) { 20 } else { 20_000 };
    for k in 0..n {
        let mut v: [[i32; 3]; 3] = core::array::from_fn(|_| core::array::from_fn(|_| rng.random()));
        if k % 2 == 0 {
            // Thin: the third vertex near the segment between the first two.
            let t = rng.random_range(0.0..1.0);
            v[2] = core::array::from_fn(|i| {
                let x = f64::from(v[0][i]) + t * (f64::from(v[1][i]) - f64::from(v[0][i]));
                (x as i64 + rng.random_range(-2..=2)).clamp(i32::MIN.into(), i32::MAX.into()) as i32
            });
        }
        check_i32(v);
    }
}
