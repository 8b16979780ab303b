//! `trisample::vertices`: points of real triangles, with extreme and degenerate vertices.

use super::barycentric::point;
use super::slices;
use trisample::{Barycentric, vertices};

/// `point` on any `i32` vertices: each coordinate is the exact `Σ bᵢ·vᵢ` (in `i128`)
/// rounded to nearest with ties up, so inside the bounding box (no overflow).
pub fn point_fixed<const N: usize>(x: u32, y: u32, triangle: [[i32; N]; 3]) {
    let b = point(x, y);
    let got = vertices::point(b, &triangle);
    let w = b.to_bits().map(i128::from);
    for (i, &r) in got.iter().enumerate() {
        let v = [triangle[0][i], triangle[1][i], triangle[2][i]].map(i128::from);
        let exact = w[0] * v[0] + w[1] * v[1] + w[2] * v[2]; // value · 2^32
        let r = i128::from(r);
        assert!(
            (r << 32) - (1 << 31) <= exact && exact < (r << 32) + (1 << 31),
            "{b:?} {triangle:?}"
        );
        assert!(v.iter().min() <= Some(&r) && Some(&r) <= v.iter().max());
    }
}

/// `point_f32` on any bit patterns: `None` exactly when a vertex coordinate is not
/// finite; otherwise finite coordinates inside the bounding box, close to the convex
/// combination with the documented weights (clamped into `[0, 1]`, normalised; all zero
/// gives vertex `C`), evaluated here in another order (`C + w0·(A - C) + w1·(B - C)`).
pub fn point_f32<const N: usize>(b: [u32; 3], triangle: [[u32; N]; 3]) {
    let b = b.map(f32::from_bits);
    let t = triangle.map(|v| v.map(f32::from_bits));
    let got = vertices::point_f32(b, &t);
    if !t.iter().flatten().all(|x| x.is_finite()) {
        assert_eq!(got, None);
        return;
    }
    let got = got.expect("finite vertices give a point");
    let w = b.map(|x| if x > 0.0 { f64::from(x.min(1.0)) } else { 0.0 });
    let total: f64 = w.iter().sum();
    let w = if total > 0.0 {
        w.map(|x| x / total)
    } else {
        [0.0, 0.0, 1.0]
    };
    for (i, &p) in got.iter().enumerate() {
        let v = [t[0][i], t[1][i], t[2][i]].map(f64::from);
        let (lo, hi) = (v[0].min(v[1]).min(v[2]), v[0].max(v[1]).max(v[2]));
        let p = f64::from(p);
        assert!(
            p.is_finite() && lo <= p && p <= hi,
            "{b:?} {t:?} -> {got:?}"
        );
        let other = v[2] + w[0] * (v[0] - v[2]) + w[1] * (v[1] - v[2]);
        let scale = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let tolerance =
            p.abs() * 2f64.powi(-24) + scale * 2f64.powi(-48) + f64::from(f32::MIN_POSITIVE);
        assert!(
            (p - other).abs() <= tolerance,
            "{b:?} {t:?}: {p} vs {other}"
        );
    }
}

/// The slice forms are the scalar maps on one triangle, or `LengthError`.
pub fn slices(pairs: &[(u32, u32)], out_len: usize, triangle: [[i32; 2]; 3], f: [[u32; 2]; 3]) {
    let points: Vec<Barycentric> = pairs.iter().map(|&(x, y)| point(x, y)).collect();
    let fills = [[i32::MIN; 2], [7; 2]];
    slices::check(
        &points,
        out_len,
        fills,
        |p, o| vertices::point_slice(p, &triangle, o),
        |b| vertices::point(b, &triangle),
    );
    let t = f.map(|v| v.map(f32::from_bits));
    let weights: Vec<[f32; 3]> = pairs
        .iter()
        .map(|&(x, y)| [f32::from_bits(x), f32::from_bits(y), 0.25])
        .collect();
    // NaN never comes out, so `==` on `Option<[f32; 2]>` is a fair comparison.
    slices::check(
        &weights,
        out_len,
        [None, Some([-0.5; 2])],
        |p, o| vertices::point_f32_slice(p, &t, o),
        |b| vertices::point_f32(b, &t),
    );
}

/// `Triangle::new` on any bit patterns: `NonFinite` exactly when a coordinate is NaN or
/// infinite; otherwise an area `≥ 0` (`+∞` only past `f32`'s range), `pdf` finite and
/// `≥ 0` (`0` exactly for a zero or infinite area), and every mapping's point finite
/// and inside the vertices' bounding box; inverses of any point total.
pub fn world_triangle(v: [[u32; 3]; 3], u: u32, pair: [u32; 2], p: [u32; 3]) {
    use trisample::{BasuOwen, BasuOwen64, LowDistortion, SquareRoot};
    use trisample::{Triangle, TriangleError};
    let v = v.map(|x| x.map(f32::from_bits));
    let finite = v.iter().flatten().all(|x| x.is_finite());
    let t = match Triangle::new(v) {
        Err(TriangleError::NonFinite) => return assert!(!finite),
        Err(e) => panic!("undocumented error {e:?}"),
        Ok(t) => t,
    };
    assert!(finite);
    let (area, pdf) = (t.area(), t.pdf());
    assert!(area >= 0.0 && !area.is_nan(), "{area}");
    assert!(pdf.is_finite() && pdf >= 0.0);
    assert_eq!(
        pdf == 0.0,
        area == 0.0 || area.is_infinite(),
        "{area} {pdf}"
    );
    let inside = |q: [f32; 3]| {
        for i in 0..3 {
            let lo = v[0][i].min(v[1][i]).min(v[2][i]);
            let hi = v[0][i].max(v[1][i]).max(v[2][i]);
            assert!(lo <= q[i] && q[i] <= hi, "{q:?} outside the box of {v:?}");
        }
    };
    inside(t.sample::<BasuOwen>(u));
    inside(t.sample::<BasuOwen64>(u64::from(u) << 32 | u64::from(pair[0])));
    inside(t.sample::<SquareRoot>(pair));
    inside(t.sample::<LowDistortion>(pair));
    let p = p.map(f32::from_bits);
    let _ = (
        t.invert::<BasuOwen>(p),
        t.invert::<SquareRoot>(p),
        t.invert::<BasuOwen64>(p),
    );
}
