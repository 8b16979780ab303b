//! World-space triangles (`Triangle`, `FixedTriangle`) and the `Mapping` contract,
//! against independent references: areas from the cross product, points inside their
//! triangle with the mapping's weights, round trips through the inverse, and the
//! documented answers for degenerate and non-finite input.

mod common;

use common::TestRng;
use rand::{Rng, RngCore};
use trisample::{Barycentric, Error, FixedTriangle, Triangle, TriangleError, basu_owen, vertices};
use trisample::{BasuOwen, BasuOwen64, LowDistortion, Mapping, SquareRoot};

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Area from the cross product (not the Gram form the library uses).
fn area_cross(v: [[f32; 3]; 3]) -> f64 {
    let v = v.map(|p| p.map(f64::from));
    let e0 = [0, 1, 2].map(|i| v[1][i] - v[0][i]);
    let e1 = [0, 1, 2].map(|i| v[2][i] - v[0][i]);
    let n = cross(e0, e1);
    0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
}

/// A triangle with coordinates uniform in `[-10, 10)`.
fn random_triangle(rng: &mut TestRng) -> [[f32; 3]; 3] {
    let mut coord = || (rng.random::<f32>() - 0.5) * 20.0;
    [0, 1, 2].map(|_| [coord(), coord(), coord()])
}

#[test]
fn area_and_pdf_match_the_cross_product() {
    let mut rng = common::rng(1);
    for _ in 0..1000 {
        let v = random_triangle(&mut rng);
        let t = Triangle::new(v).unwrap();
        let want = area_cross(v);
        assert!((f64::from(t.area()) - want).abs() <= 1e-6 * want, "{v:?}");
        assert!((f64::from(t.pdf()) * want - 1.0).abs() < 1e-6);
    }
    let unit = Triangle::new([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]).unwrap();
    assert_eq!((unit.area(), unit.pdf()), (0.5, 2.0));
}

/// Every mapping's world point lies on the triangle at the mapping's weights, and the
/// inverse recovers the sample (triangles of size ~10, where f32 resolves the cells).
#[test]
fn points_carry_the_mapping_weights_and_invert_back() {
    fn check<M: Mapping>(t: &Triangle, u: M::Sample)
    where
        M::Sample: PartialEq + core::fmt::Debug,
    {
        let p = t.sample::<M>(u);
        let w = trisample::Point::to_f64(M::sample(u));
        let v = t.vertices().map(|x| x.map(f64::from));
        for i in 0..3 {
            let exact = w[0] * v[0][i] + w[1] * v[1][i] + w[2] * v[2][i];
            // One f32 rounding of a value of magnitude < 10.
            assert!((f64::from(p[i]) - exact).abs() <= 1e-6, "{u:?}");
        }
        let back = t.invert::<M>(p);
        // The f32 point resolves the cell, but not always the last bits of a 2-D sample.
        let again = t.sample::<M>(back);
        let d = (0..3)
            .map(|i| (again[i] - p[i]).abs())
            .fold(0.0f32, f32::max);
        assert!(d <= 1e-5, "{u:?} -> {p:?} -> {back:?} -> {again:?}");
    }
    let mut rng = common::rng(2);
    for _ in 0..200 {
        let t = Triangle::new(random_triangle(&mut rng)).unwrap();
        if t.area() < 1.0 {
            continue;
        }
        for _ in 0..50 {
            let (a, b) = (rng.next_u32(), rng.next_u32());
            check::<BasuOwen>(&t, a);
            check::<BasuOwen64>(&t, u64::from(a) << 32 | u64::from(b));
            check::<SquareRoot>(&t, [a, b]);
            check::<LowDistortion>(&t, [a, b]);
        }
    }
}

/// Basu–Owen's inverse recovers the exact `u32` sample: the cells (side 2^-16 of a
/// triangle of size ~10) are far larger than f32's resolution.
#[test]
fn basu_owen_round_trips_exactly_in_world_space() {
    let t = Triangle::new([[1.0, 2.0, 3.0], [9.0, 2.5, 3.0], [2.0, 8.0, -1.0]]).unwrap();
    let mut rng = common::rng(3);
    for _ in 0..20_000 {
        // Level-8 cells (the top 16 bits): the point is the cell's centroid.
        let u = rng.next_u32() & 0xffff_0000 | 0x5555;
        assert_eq!(t.invert::<BasuOwen>(t.sample::<BasuOwen>(u)) >> 16, u >> 16);
    }
}

/// `sample_f32(sample_to_f32(u))` keeps 24 bits of `u`; a world triangle keeps all 32.
#[test]
fn a_u32_sample_keeps_its_low_bits() {
    let t = Triangle::new([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]).unwrap();
    let (u, v) = (0x1234_5600, 0x1234_56ff); // differ only in the low 8 bits
    assert_eq!(
        basu_owen::sample_f32(trisample::sample_to_f32(u)),
        basu_owen::sample_f32(trisample::sample_to_f32(v))
    );
    assert_ne!(t.sample::<BasuOwen>(u), t.sample::<BasuOwen>(v));
}

#[test]
fn degenerate_and_non_finite_triangles_have_documented_answers() {
    assert_eq!(
        Triangle::new([[f32::NAN, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
        Err(TriangleError::NonFinite)
    );
    assert_eq!(
        Triangle::new([[0.0, 0.0], [f32::INFINITY, 0.0], [0.0, 1.0]]),
        Err(TriangleError::NonFinite)
    );
    let e: Error = Triangle::<3>::new([[0.0, 0.0, f32::NEG_INFINITY]; 3])
        .unwrap_err()
        .into();
    assert_eq!(e, Error::Triangle(TriangleError::NonFinite));
    // Collinear: area 0, pdf 0, samples on the segment.
    let t = Triangle::new([[0.0, 0.0, 0.0], [2.0, 2.0, 2.0], [1.0, 1.0, 1.0]]).unwrap();
    assert!(t.is_degenerate());
    assert_eq!((t.area(), t.pdf()), (0.0, 0.0));
    let p = t.sample::<BasuOwen>(12345);
    assert!(p[0] == p[1] && p[1] == p[2] && (0.0..=2.0).contains(&p[0]));
    // The inverse treats every point as C and returns the sample next to it.
    assert_eq!(
        t.barycentric::<Barycentric>([5.0, 0.0, 0.0]),
        Barycentric::from_f64(0.0, 0.0)
    );
    let point = Triangle::new([[3.0, 4.0]; 3]).unwrap();
    assert_eq!(point.sample::<SquareRoot>([7, 9]), [3.0, 4.0]);
    // Non-finite query points count as C.
    let t = Triangle::new([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]).unwrap();
    assert_eq!(
        t.barycentric::<Barycentric>([f32::NAN, 1.0]),
        Barycentric::from_f64(0.0, 0.0)
    );
    // Huge vertices: area overflows f32 to +∞, pdf 0, samples finite.
    let big = Triangle::new([
        [-f32::MAX, -f32::MAX],
        [f32::MAX, -f32::MAX],
        [0.0, f32::MAX],
    ])
    .unwrap();
    assert_eq!((big.area(), big.pdf()), (f32::INFINITY, 0.0));
    assert!(big.sample::<BasuOwen>(7).iter().all(|x| x.is_finite()));
}

#[test]
fn fixed_triangles_are_the_exact_vertices_point() {
    let v = [
        [1 << 20, -(3 << 18), 5],
        [-(1 << 22), 1 << 21, 0],
        [7, 7, 1 << 23],
    ];
    let t = FixedTriangle::new(v);
    let mut rng = common::rng(4);
    for _ in 0..10_000 {
        let u = rng.next_u32();
        assert_eq!(
            t.sample::<BasuOwen>(u),
            vertices::point(basu_owen::sample(u), &v)
        );
        // The fixed point round trips at level 8 (cells of 2^14 raw units).
        let u = u & 0xffff_0000 | 0x5555;
        assert_eq!(t.invert::<BasuOwen>(t.sample::<BasuOwen>(u)) >> 16, u >> 16);
    }
    // Area: the integer cross product in i128.
    let e0 = [0, 1, 2].map(|i| i128::from(v[0][i] - v[2][i]));
    let e1 = [0, 1, 2].map(|i| i128::from(v[1][i] - v[2][i]));
    let n = [
        e0[1] * e1[2] - e0[2] * e1[1],
        e0[2] * e1[0] - e0[0] * e1[2],
        e0[0] * e1[1] - e0[1] * e1[0],
    ];
    let twice_sq = n.iter().map(|x| x * x).sum::<i128>() as f64;
    assert!((t.area() - 0.5 * twice_sq.sqrt()).abs() <= 1e-9 * t.area());
    assert_eq!(FixedTriangle::new([[5, 5]; 3]).pdf(), 0.0);
}

#[test]
fn the_slice_adapter_is_the_scalar_map_or_a_length_mismatch() {
    let mut rng = common::rng(7);
    let u: Vec<[u32; 2]> = (0..64).map(|_| rng.random()).collect();
    let mut out = vec![Barycentric::CENTROID; 64];
    <LowDistortion as trisample::Mapping>::sample_slice(&u, &mut out).unwrap();
    for (x, p) in u.iter().zip(&out) {
        assert_eq!(*p, trisample::low_distortion::sample(*x));
    }
    let mut back = vec![[0u32; 2]; 64];
    <LowDistortion as trisample::Mapping>::invert_slice(&out, &mut back).unwrap();
    for (p, x) in out.iter().zip(&back) {
        assert_eq!(*x, trisample::low_distortion::invert(*p));
    }
    let mut short = vec![Barycentric::CENTROID; 3];
    let e = <SquareRoot as trisample::Mapping>::sample_slice(&u, &mut short).unwrap_err();
    assert_eq!((e.needed, e.given), (64, 3));
    assert!(
        short.iter().all(|p| *p == Barycentric::CENTROID),
        "left untouched"
    );
}

#[test]
fn barycentric_float_conversions() {
    let mut rng = common::rng(5);
    for _ in 0..100_000 {
        let b = basu_owen::sample(rng.next_u32());
        let [r0, r1, r2] = b.to_bits();
        let f = b.to_f64();
        // Exact: r / 2^32.
        assert_eq!(f, [r0, r1, r2].map(|r| r as f64 / 4_294_967_296.0));
        assert_eq!(b.to_f32(), f.map(|x| x as f32));
        // from_f64 of an exact value is the value.
        assert_eq!(Barycentric::from_f64(f[0], f[1]), b);
        // The old trisample::Barycentric::from_f32 is the same function.
        let (x, y) = (
            f32::from_bits(rng.next_u32()),
            f32::from_bits(rng.next_u32()),
        );
        assert_eq!(
            Barycentric::from_f32(x, y),
            trisample::Barycentric::from_f32(x, y)
        );
    }
    let b64 = basu_owen::sample_64(0x0123_4567_89ab_cdef);
    let [r0, ..] = b64.to_bits();
    assert_eq!(b64.to_f64()[0], r0 as f64 / 18_446_744_073_709_551_616.0);
}

/// `FixedTriangle` has what `Triangle` has (issue 21): every mapping's `sample`
/// (the 64-bit one through `Point::combine_fixed`, against an exact `i128` reference),
/// `barycentric` back to the point's cell, `is_degenerate` and an `f32` pdf.
#[test]
fn fixed_triangles_sample_every_mapping_and_find_barycentrics() {
    use trisample::Barycentric64;
    use trisample::Point;
    let v = [
        [1 << 20, 0, -(1 << 19)],
        [0, 3 << 20, 7],
        [-(1 << 21), -5, 1 << 22],
    ];
    let t = FixedTriangle::new(v);
    assert!(!t.is_degenerate());
    assert_eq!(t.pdf(), (1.0 / t.area()) as f32);
    for u in [0u64, 1 << 63, u64::MAX, 0x0123_4567_89ab_cdef] {
        let b = basu_owen::sample_64(u);
        // The exact convex combination, rounded to nearest with ties up, by hand.
        let w = b.to_bits().map(i128::from);
        let expected: [i32; 3] = core::array::from_fn(|i| {
            let sum: i128 = (0..3).map(|k| w[k] * i128::from(v[k][i])).sum();
            ((sum + (1 << 63)) >> 64) as i32
        });
        assert_eq!(t.sample::<BasuOwen64>(u), expected);
        assert_eq!(b.combine_fixed(&v), expected);
        // Back to the 32-bit cell of the point (the point is rounded to integers, far
        // finer than the level-16 cells of a 2^20-unit triangle).
        let u32_sample = (u >> 32) as u32;
        let p = t.sample::<BasuOwen>(u32_sample);
        assert_eq!(t.invert::<BasuOwen>(p), u32_sample);
        let bary: Barycentric = t.barycentric(p);
        assert_eq!(basu_owen::invert(bary), u32_sample);
        let _: Barycentric64 = t.barycentric(p);
    }
    assert_eq!(
        t.sample::<SquareRoot>([1 << 31, 1 << 30]),
        t.point(SquareRoot::sample([1 << 31, 1 << 30]))
    );
    let flat = FixedTriangle::new([[0, 0, 0], [5, 5, 5], [10, 10, 10]]);
    assert!(flat.is_degenerate() && flat.pdf() == 0.0);
}

#[test]
fn slice_forms_are_the_scalar_forms_element_by_element() {
    let mut rng = common::rng(6);
    let mut word = move || rng.next_u32();
    let t = Triangle::new([[0.5, -2.0, 1.0], [3.0, 0.25, -1.5], [-1.0, 1.0, 4.0]]).unwrap();
    let ft = FixedTriangle::new([[0, 0, 7], [1 << 20, -3, 5], [-(1 << 19), 1 << 21, 0]]);
    let u: Vec<u32> = (0..257).map(|_| word()).collect();
    let uv: Vec<[u32; 2]> = (0..257).map(|_| [word(), word()]).collect();

    let mut world = vec![[0.0f32; 3]; u.len()];
    t.sample_slice::<BasuOwen>(&u, &mut world).unwrap();
    assert!(
        world
            .iter()
            .zip(&u)
            .all(|(w, &s)| *w == t.sample::<BasuOwen>(s))
    );
    t.sample_slice::<LowDistortion>(&uv, &mut world).unwrap();
    assert!(
        world
            .iter()
            .zip(&uv)
            .all(|(w, &s)| *w == t.sample::<LowDistortion>(s))
    );
    let mut back = vec![0u32; u.len()];
    t.invert_slice::<BasuOwen>(&world, &mut back).unwrap();
    assert!(
        back.iter()
            .zip(&world)
            .all(|(b, &p)| *b == t.invert::<BasuOwen>(p))
    );

    let mut fixed = vec![[0i32; 3]; u.len()];
    ft.sample_slice::<BasuOwen>(&u, &mut fixed).unwrap();
    assert!(
        fixed
            .iter()
            .zip(&u)
            .all(|(w, &s)| *w == ft.sample::<BasuOwen>(s))
    );
    ft.sample_slice::<SquareRoot>(&uv, &mut fixed).unwrap();
    assert!(
        fixed
            .iter()
            .zip(&uv)
            .all(|(w, &s)| *w == ft.sample::<SquareRoot>(s))
    );
    let mut back2 = vec![[0u32; 2]; u.len()];
    ft.invert_slice::<SquareRoot>(&fixed, &mut back2).unwrap();
    assert!(
        back2
            .iter()
            .zip(&fixed)
            .all(|(b, &p)| *b == ft.invert::<SquareRoot>(p))
    );

    // A mismatch names both lengths and writes nothing.
    let mut short = [[9.0f32; 3]; 2];
    assert_eq!(
        t.sample_slice::<BasuOwen>(&u[..3], &mut short),
        Err(trisample::LengthError {
            needed: 3,
            given: 2
        })
    );
    assert_eq!(short, [[9.0; 3]; 2]);
    let mut none = [[5i32; 3]; 1];
    assert_eq!(
        ft.invert_slice::<BasuOwen64>(&fixed[..4], &mut [0u64; 0]),
        Err(trisample::LengthError {
            needed: 4,
            given: 0
        })
    );
    assert_eq!(
        ft.sample_slice::<BasuOwen>(&[], &mut none),
        Err(trisample::LengthError {
            needed: 0,
            given: 1
        })
    );
    assert_eq!(none, [[5; 3]; 1]);
}

#[test]
fn the_centroid_is_a_third_each_within_one_unit_and_the_default() {
    // 2^32 = 3 * 1431655765 + 1 and 2^64 = 3 * 6148914691236517205 + 1.
    assert_eq!(
        Barycentric::CENTROID.to_bits(),
        [1_431_655_766, 1_431_655_765, 1_431_655_765]
    );
    assert_eq!(
        trisample::Barycentric64::CENTROID.to_bits(),
        [
            6_148_914_691_236_517_206,
            6_148_914_691_236_517_205,
            6_148_914_691_236_517_205
        ]
    );
    assert_eq!(Barycentric::default(), Barycentric::CENTROID);
    assert_eq!(
        trisample::Barycentric64::default(),
        trisample::Barycentric64::CENTROID
    );
}
