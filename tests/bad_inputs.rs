//! What each public function does with each kind of bad input, one named test per row
//! of the README's robustness table (the property tests and fuzzers check the same
//! rules on random inputs; these pin the named cases).

use trisample::spherical::SphericalTriangle;

#[test]
fn spherical_solid_angle_of_great_circle_vertices_is_zero_and_below_two_pi() {
    // Regression (found by tests/properties.rs): three directions on one great circle,
    // spanning more than half of it, have a·(b×c) = 0 (a degenerate triangle, whose
    // documented solid angle is 0), but 2·atan2(0, negative) gave the f32 nearest 2π.
    let (a, b, c) = ([0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [0.0, -0.6, -0.8]);
    let t = SphericalTriangle::new([a, b, c]).unwrap();
    assert_eq!(t.solid_angle(), 0.0);
    assert_eq!(t.pdf([0.0, 0.6, 0.8]), 0.0);
    assert!(t.uses_planar_fallback());
    // Nearly that, but not degenerate: just below a hemisphere, and still below 2π in f32.
    let almost = SphericalTriangle::new([[1e-7, 0.0, 1.0], [0.0, 1.0, 0.0], [0.0, -0.6, -0.8]])
        .unwrap()
        .solid_angle();
    assert!(almost < core::f32::consts::TAU, "{almost}");
    assert!(almost > core::f32::consts::TAU - 0.01);
}

#[test]
fn spherical_pdf_is_zero_for_zero_or_nan_directions_and_never_infinite() {
    // Regression (found by tests/properties.rs): Arvo's branch returned 1/Ω for any w,
    // so zero and NaN directions got a density (documented: 0), and a sliver of
    // subnormal solid angle got +∞.
    let t = SphericalTriangle::new([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]).unwrap();
    assert!(!t.uses_planar_fallback());
    assert_eq!(t.pdf([0.0; 3]), 0.0);
    assert_eq!(t.pdf([f32::NAN, 0.0, 1.0]), 0.0);
    assert_eq!(t.pdf([f32::INFINITY, 0.0, 1.0]), 0.0);
    assert_eq!(t.pdf([1.0, 1.0, 1.0]), 1.0 / t.solid_angle());
    // The sliver the property test found: Arvo's map, solid angle below 1/f32::MAX.
    let v = [
        [0, 1_975_600_956, 2_878_403_949],
        [37, 1, 0],
        [0, 947_337_823, 0],
    ];
    let [a, b, c] = v.map(|p: [u32; 3]| p.map(f32::from_bits));
    let sliver = SphericalTriangle::new([a, b, c]).unwrap();
    assert!(!sliver.uses_planar_fallback() && sliver.solid_angle() > 0.0);
    assert!(1.0 / sliver.solid_angle() == f32::INFINITY);
    assert_eq!(sliver.pdf(sliver.sample_f32([0.5, 0.5])), f32::MAX);
}

#[test]
fn f32_forms_map_nan_and_infinities_to_finite_points() {
    use trisample::{basu_owen, low_distortion, sample_from_f32, sample_from_f64, square_root};
    let odd = [
        f32::NAN,
        -f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        -0.0,
        -1.0,
        2.0,
    ];
    for &x in &odd {
        assert!(
            basu_owen::sample_f32(x)
                .iter()
                .all(|c| c.is_finite() && *c > 0.0)
        );
        assert!((0.0..1.0).contains(&basu_owen::invert_f32([x, x, x])));
        for &y in &odd {
            for out in [
                square_root::sample_f32([x, y]),
                low_distortion::sample_f32([x, y]),
            ] {
                assert!(
                    out.iter().all(|c| (0.0..=1.0).contains(c)),
                    "{x} {y}: {out:?}"
                );
            }
            for out in [
                square_root::invert_f32([x, y, x]),
                low_distortion::invert_f32([x, y, x]),
            ] {
                assert!(
                    out.iter().all(|c| (0.0..1.0).contains(c)),
                    "{x} {y}: {out:?}"
                );
            }
        }
    }
    // NaN and everything <= 0 give the first sample, >= 1 and +∞ the last.
    assert_eq!(sample_from_f32(f32::NAN), 0);
    assert_eq!(sample_from_f32(f32::INFINITY), u32::MAX);
    assert_eq!(sample_from_f64(f64::NAN), 0);
    assert_eq!(sample_from_f64(f64::NEG_INFINITY), 0);
    assert_eq!(sample_from_f64(2.0), u64::MAX);
    // The first and last samples are ordinary inputs of the integer maps.
    assert_eq!(basu_owen::sample_f32(f32::NAN), basu_owen::sample_f32(0.0));
    assert_eq!(
        basu_owen::sample_f32(f32::INFINITY),
        basu_owen::sample_f32(1.0)
    );
}

#[test]
fn every_slice_form_reports_a_mismatch_and_writes_nothing() {
    use trisample::{LengthError, basu_owen, vertices};
    let p = basu_owen::sample(7);
    let mismatch = LengthError {
        needed: 3,
        given: 2,
    };
    let mut points = [p; 2];
    assert_eq!(
        <trisample::BasuOwen as trisample::Mapping>::sample_slice(&[1, 2, 3], &mut points),
        Err(mismatch)
    );
    assert_eq!(
        <trisample::SquareRoot as trisample::Mapping>::sample_slice(&[[1, 2]; 3], &mut points),
        Err(mismatch)
    );
    assert_eq!(
        <trisample::LowDistortion as trisample::Mapping>::sample_slice(&[[1, 2]; 3], &mut points),
        Err(mismatch)
    );
    assert_eq!(points, [p; 2]);
    let mut f3 = [[9.0f32; 3]; 2];
    assert_eq!(
        basu_owen::sample_f32_slice(&[0.5; 3], &mut f3),
        Err(mismatch)
    );
    assert_eq!(f3, [[9.0; 3]; 2]);
    let mut u = [5u32; 2];
    assert_eq!(
        <trisample::BasuOwen as trisample::Mapping>::invert_slice(&[p; 3], &mut u),
        Err(mismatch)
    );
    assert_eq!(u, [5; 2]);
    let mut u2 = [[5u32; 2]; 2];
    assert_eq!(
        <trisample::SquareRoot as trisample::Mapping>::invert_slice(&[p; 3], &mut u2),
        Err(mismatch)
    );
    assert_eq!(
        <trisample::LowDistortion as trisample::Mapping>::invert_slice(&[p; 3], &mut u2),
        Err(mismatch)
    );
    assert_eq!(u2, [[5; 2]; 2]);
    let t = [[0, 0], [10, 0], [0, 10]];
    let mut out = [[-1i32; 2]; 2];
    assert_eq!(vertices::point_slice(&[p; 3], &t, &mut out), Err(mismatch));
    assert_eq!(out, [[-1; 2]; 2]);
    let tf = [[0.0f32; 2], [1.0, 0.0], [0.0, 1.0]];
    let mut outf = [None; 2];
    assert_eq!(
        vertices::point_f32_slice(&[[0.3f32; 3]; 3], &tf, &mut outf),
        Err(mismatch)
    );
    assert_eq!(outf, [None; 2]);
    let tri = SphericalTriangle::new([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]).unwrap();
    assert_eq!(tri.sample_slice(&[[1 << 31; 2]; 3], &mut f3), Err(mismatch));
    assert_eq!(tri.sample_f32_slice(&[[0.5; 2]; 3], &mut f3), Err(mismatch));
    assert_eq!(
        tri.sample_basu_owen_slice(&[1, 2, 3], &mut f3),
        Err(mismatch)
    );
    assert_eq!(f3, [[9.0; 3]; 2]);
    // Equal lengths: the scalar results.
    let mut one = [p; 1];
    assert_eq!(
        <trisample::BasuOwen as trisample::Mapping>::sample_slice(&[9], &mut one),
        Ok(())
    );
    assert_eq!(one, [basu_owen::sample(9)]);
}

#[test]
fn generators_refuse_overflow_capacity_and_bad_sizes() {
    use trisample::LengthError;
    use trisample::generators::lattice::{MAX_COUNT, RotatedLattice};
    use trisample::generators::pmj::{self, PmjError, Variant};
    use trisample::generators::radical_inverse::VanDerCorput4;
    use trisample::generators::random::Pcg32;
    use trisample::generators::stratified::Stratified2d;
    use trisample::generators::{GeneratorError, IteratorExt, Sequence};
    let seq = VanDerCorput4::new();
    // A range past u32::MAX: IndexOverflow, nothing written.
    let mut out = [7u32; 3];
    assert_eq!(
        seq.points_from(u32::MAX - 1, &mut out),
        Err(GeneratorError::IndexOverflow)
    );
    assert_eq!(out, [7; 3]);
    assert_eq!(seq.points_from(u32::MAX - 2, &mut out), Ok(()));
    assert_eq!(seq.iter_from(u32::MAX).count(), 1);
    // Capacity in the type: the one length error, N + 1 needed.
    let five = seq.iter_from(0).take(5);
    assert_eq!(
        five.collect_heapless::<4>(),
        Err(GeneratorError::Length(LengthError {
            needed: 5,
            given: 4
        }))
    );
    assert_eq!(
        seq.iter_from(0)
            .take(4)
            .collect_heapless::<4>()
            .map(|v| v.len()),
        Ok(4)
    );
    assert_eq!(
        [1u32, 2, 3].into_iter().collect_heapless::<2>(),
        Err(GeneratorError::Length(LengthError {
            needed: 3,
            given: 2
        }))
    );
    // A generator that ends before the buffer is full: Ended, not an index overflow
    // (issue 21), with the points it did yield written first.
    let mut buffer = [0u32; 4];
    assert_eq!(
        seq.iter_from(u32::MAX - 1).fill(&mut buffer),
        Err(GeneratorError::Ended { produced: 2 })
    );
    assert_eq!(buffer[..2], [seq.point(u32::MAX - 1), seq.point(u32::MAX)]);
    let mut short = [5u32; 2];
    assert_eq!(
        seq.points_at(&[1, 2, 3], &mut short),
        Err(LengthError {
            needed: 3,
            given: 2
        })
    );
    // Stratified 2-D: the output must hold nx·ny points.
    let mut grid = [[1u32; 2]; 5];
    let err = Stratified2d::points_into(&mut grid, 2, 3, Pcg32::from_seed(1));
    assert_eq!(
        err,
        Err(GeneratorError::Length(LengthError {
            needed: 6,
            given: 5
        }))
    );
    assert_eq!(grid, [[1; 2]; 5]);
    assert_eq!(Stratified2d::new(0, 3, Pcg32::from_seed(1)).count(), 0);
    assert_eq!(Stratified2d::new(3, 0, Pcg32::from_seed(1)).count(), 0);
    // pmj02: counts that are not powers of two up to 65,536, and short scratch.
    let mut pts = [[3u32; 2]; 12];
    let mut scratch = [0u32; 64];
    assert_eq!(
        pmj::points_into(&mut pts, &mut scratch, Variant::Pmj02, 1),
        Err(PmjError::UnsupportedCount(12))
    );
    assert_eq!(pmj::scratch_words(12, Variant::Pmj02), 0);
    let needed = pmj::scratch_words(8, Variant::Pmj02Bn);
    let small = &mut scratch[..needed - 1];
    assert_eq!(
        pmj::points_into(&mut pts[..8], small, Variant::Pmj02Bn, 1),
        Err(PmjError::Length(LengthError {
            needed,
            given: needed - 1
        }))
    );
    assert_eq!(pts, [[3; 2]; 12]);
    // The rotated lattice: at most 2^24 points; 0 is an empty set.
    assert_eq!(
        RotatedLattice::new(MAX_COUNT + 1).err(),
        Some(GeneratorError::IndexOverflow)
    );
    assert_eq!(RotatedLattice::new(0).map(|l| l.count()), Ok(0));
    let mut none: [trisample::Barycentric; 0] = [];
    assert_eq!(RotatedLattice::points_into(&mut none), Ok(()));
}

#[test]
fn spherical_triangle_refuses_non_finite_and_zero_vertices_only() {
    use trisample::spherical::SphericalTriangleError;
    let (x, y, z) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let e = SphericalTriangle::new([x, [0.0, bad, 0.0], z]).err();
        assert_eq!(e, Some(SphericalTriangleError::NonFinite));
        assert!(SphericalTriangle::new([x, y, [bad; 3]]).is_err());
    }
    assert_eq!(
        SphericalTriangle::new([x, y, [0.0, -0.0, 0.0]]).err(),
        Some(SphericalTriangleError::ZeroLength)
    );
    // Degenerate but accepted: coincident, antipodal, subnormal and huge vertices.
    for (a, b, c) in [
        (x, x, y),
        (x, [-1.0, 0.0, 0.0], y),
        ([1e-45, 0.0, 0.0], [0.0, 3e38, 0.0], z),
    ] {
        let t = SphericalTriangle::new([a, b, c]).unwrap();
        let w = t.sample_f32([0.5, 0.5]);
        assert!(w.iter().all(|c| c.is_finite()), "{w:?}");
        assert!(t.invert_f32(w).iter().all(|u| (0.0..1.0).contains(u)));
        assert!(t.pdf(w).is_finite());
    }
}
