//! Points of real triangles against exact rational references (i128 floor division)
//! and f64, including extreme and degenerate triangles.

mod common;
mod mapping_common;

use mapping_common::sample_pairs;
use proptest::prelude::*;
use rand::RngCore;
use trisample::{Barycentric, LengthError, basu_owen, low_distortion, vertices};

/// The documented rounding written plainly: the exact coordinate `x = num / 2^32`,
/// `q = ⌊x⌋`, then up when the fraction is at least a half.
fn reference<const N: usize>(b: Barycentric, t: &[[i32; N]; 3]) -> [i32; N] {
    let w = b.to_bits().map(i128::from);
    std::array::from_fn(|i| {
        let num: i128 = (0..3).map(|j| w[j] * i128::from(t[j][i])).sum();
        let (q, r) = (num.div_euclid(1 << 32), num.rem_euclid(1 << 32));
        i32::try_from(q + i128::from(2 * r >= 1 << 32)).expect("convex combination fits")
    })
}

fn barycentric(b0: u32, b1: u32) -> Option<Barycentric> {
    let s = u64::from(b0) + u64::from(b1);
    (s > 0 && s <= 1 << 32)
        .then(|| Barycentric::from_bits(b0, b1, (1u64 << 32).wrapping_sub(s) as u32).unwrap())
}

fn edge_i32() -> impl Strategy<Value = i32> {
    prop_oneof![
        any::<i32>(),
        Just(i32::MIN),
        Just(i32::MAX),
        Just(0),
        Just(-1),
        Just(1)
    ]
}

proptest! {
    #[test]
    fn fixed_point_2d_and_3d_match_the_exact_reference(
        b0: u32, b1: u32,
        t in prop::array::uniform3(prop::array::uniform3(edge_i32())),
    ) {
        let Some(b) = barycentric(b0, b1) else { return Ok(()) };
        prop_assert_eq!(vertices::point(b, &t), reference(b, &t));
        let t2 = t.map(|v| [v[0], v[1]]);
        prop_assert_eq!(vertices::point(b, &t2), reference(b, &t2));
        // And within half a unit of the f64 value (f64 error ~2^-21 at 2^31).
        let p = vertices::point(b, &t);
        let w = b.to_bits().map(|x| f64::from(x) / 4_294_967_296.0);
        for i in 0..3 {
            let x: f64 = (0..3).map(|j| w[j] * f64::from(t[j][i])).sum();
            prop_assert!((f64::from(p[i]) - x).abs() <= 0.5 + 1e-5);
        }
    }

    #[test]
    fn f32_matches_f64_within_half_an_ulp(
        b0: u32, b1: u32,
        t in prop::array::uniform3(prop::array::uniform3(
            prop_oneof![-1e6f32..1e6, -1e37f32..1e37, -1e-30f32..1e-30]
        )),
    ) {
        let Some(b) = barycentric(b0, b1) else { return Ok(()) };
        let w = b.to_bits().map(|x| x as f32 / 4_294_967_296.0);
        let p = vertices::point_f32(w, &t).unwrap();
        let total: f64 = w.iter().map(|&x| f64::from(x)).sum();
        for i in 0..3 {
            let x: f64 = (0..3).map(|j| f64::from(w[j]) / total * f64::from(t[j][i])).sum();
            let ulp = f64::from(f32::EPSILON) * x.abs().max(f64::from(f32::MIN_POSITIVE));
            let largest = (0..3).map(|j| f64::from(t[j][i]).abs()).fold(0.0, f64::max);
            prop_assert!((f64::from(p[i]) - x).abs() <= 0.5 * ulp + largest * 2f64.powi(-50));
        }
    }
}

#[test]
fn degenerate_triangles_give_points_of_the_collapsed_set() {
    let mut rng = common::rng(21);
    for u in sample_pairs(22, 20_000) {
        let b = low_distortion::sample(u);
        let p = [
            rng.next_u32() as i32,
            rng.next_u32() as i32,
            rng.next_u32() as i32,
        ];
        // Coincident: the point itself.
        assert_eq!(vertices::point(b, &[p, p, p]), p);
        // Collinear: A, B, C on a line through the origin, C = A + B scaled.
        let a = [3 * (p[0] >> 3), 3 * (p[1] >> 3)];
        let c = [-a[0], -a[1]];
        let q = vertices::point(b, &[a, [0, 0], c]);
        // The exact point is t·a with t = b0 - b2; the rounding keeps it within half a
        // unit per coordinate of that line.
        let t = (f64::from(b.to_bits()[0]) - f64::from(b.to_bits()[2])) / 4_294_967_296.0;
        assert!((f64::from(q[0]) - t * f64::from(a[0])).abs() <= 0.5 + 1e-3);
        assert!((f64::from(q[1]) - t * f64::from(a[1])).abs() <= 0.5 + 1e-3);
        // f32 forms: never NaN, in the bounding box, for degenerate and huge triangles.
        let f = [p[0] as f32 * 1e28, p[1] as f32, 0.0];
        let w = basu_owen::sample_f32(f32::from_bits(rng.next_u32() >> 9 | 0x3f00_0000) - 0.5);
        for tri in [
            [f, f, f],
            [f, [0.0; 3], f.map(|x| -x)],
            [[f32::MAX; 3], [-f32::MAX; 3], f],
        ] {
            let q = vertices::point_f32(w, &tri).unwrap();
            for i in 0..3 {
                let lo = tri.iter().map(|v| v[i]).fold(f32::INFINITY, f32::min);
                let hi = tri.iter().map(|v| v[i]).fold(f32::NEG_INFINITY, f32::max);
                assert!(q[i] >= lo && q[i] <= hi, "{tri:?} {w:?} {q:?}");
            }
        }
    }
}

#[test]
fn slices_are_the_scalar_map() {
    let pts: Vec<Barycentric> = sample_pairs(23, 100)
        .into_iter()
        .map(low_distortion::sample)
        .collect();
    let tri = [[-5, 9, 1 << 30], [i32::MAX, 0, 7], [3, i32::MIN, -2]];
    let mut out = vec![[0; 3]; pts.len()];
    vertices::point_slice(&pts, &tri, &mut out).unwrap();
    assert!(
        pts.iter()
            .zip(&out)
            .all(|(&b, &p)| vertices::point(b, &tri) == p)
    );
    let fl: Vec<[f32; 3]> = pts
        .iter()
        .map(|b| b.to_bits().map(|x| x as f32 / 4_294_967_296.0))
        .collect();
    let ftri = tri.map(|v| v.map(|x| x as f32));
    let mut fout = vec![None; fl.len()];
    vertices::point_f32_slice(&fl, &ftri, &mut fout).unwrap();
    assert!(
        fl.iter()
            .zip(&fout)
            .all(|(&b, &p)| vertices::point_f32(b, &ftri) == p)
    );
    assert_eq!(
        vertices::point_slice(&pts, &tri, &mut out[2..]),
        Err(LengthError {
            needed: pts.len(),
            given: pts.len() - 2
        })
    );
}
