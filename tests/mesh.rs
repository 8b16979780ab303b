//! `trisample::mesh` against independent references: plain `f64` areas, an exact
//! largest-remainder apportionment by sorting, point-in-triangle tests in `f64`, and
//! every bad mesh's error.

mod common;

use rand::RngCore;
use trisample::generators::radical_inverse::van_der_corput_base4;
use trisample::generators::scramble::{cranley_patterson, owen_base4};
use trisample::mesh::{self, Mesh, MeshError, MeshSample};
use trisample::{Error, basu_owen};

/// A deliberately uneven closed-ish mesh: a fan of triangles of very different sizes
/// around the origin, lifted into 3-D, plus a degenerate triangle and a sliver.
fn uneven() -> (Vec<[f32; 3]>, Vec<[u32; 3]>) {
    let mut rng = common::rng(7);
    let mut pos = vec![[0.0f32, 0.0, 0.0]];
    let mut angle = 0.0f64;
    for _ in 0..24 {
        angle += 0.02 + f64::from(rng.next_u32()) / f64::from(u32::MAX) * 0.5;
        let r = 0.5 + f64::from(rng.next_u32()) / f64::from(u32::MAX) * 3.0;
        let z = f64::from(rng.next_u32()) / f64::from(u32::MAX) - 0.5;
        pos.push([(r * angle.cos()) as f32, (r * angle.sin()) as f32, z as f32]);
    }
    let mut idx: Vec<[u32; 3]> = (1..24).map(|k| [0, k, k + 1]).collect();
    idx.push([3, 3, 5]); // zero area
    idx.push([1, 2, 1]); // zero area
    pos.push([100.0, 0.0, 0.0]);
    pos.push([100.0, 1e-3, 0.0]);
    idx.push([0, 25, 26]); // a long sliver
    (pos, idx)
}

fn area_f64(t: [[f32; 3]; 3]) -> f64 {
    // Gram form, unlike the library's cross product.
    let [a, b, c] = t.map(|v| v.map(f64::from));
    let e0: [f64; 3] = std::array::from_fn(|i| a[i] - c[i]);
    let e1: [f64; 3] = std::array::from_fn(|i| b[i] - c[i]);
    let d = |x: &[f64; 3], y: &[f64; 3]| (0..3).map(|i| x[i] * y[i]).sum::<f64>();
    0.5 * (d(&e0, &e0) * d(&e1, &e1) - d(&e0, &e1).powi(2))
        .max(0.0)
        .sqrt()
}

fn corners(pos: &[[f32; 3]], t: [u32; 3]) -> [[f32; 3]; 3] {
    t.map(|k| pos[k as usize])
}

/// Barycentric coordinates of `p` in `t` in `f64` (least squares), for "inside" tests.
fn bary_f64(t: [[f32; 3]; 3], p: [f32; 3]) -> [f64; 3] {
    let [a, b, c] = t.map(|v| v.map(f64::from));
    let p = p.map(f64::from);
    let e0: [f64; 3] = std::array::from_fn(|i| a[i] - c[i]);
    let e1: [f64; 3] = std::array::from_fn(|i| b[i] - c[i]);
    let d: [f64; 3] = std::array::from_fn(|i| p[i] - c[i]);
    let dot = |x: &[f64; 3], y: &[f64; 3]| (0..3).map(|i| x[i] * y[i]).sum::<f64>();
    let (d00, d01, d11) = (dot(&e0, &e0), dot(&e0, &e1), dot(&e1, &e1));
    let (r0, r1) = (dot(&d, &e0), dot(&d, &e1));
    let det = d00 * d11 - d01 * d01;
    let b0 = (d11 * r0 - d01 * r1) / det;
    let b1 = (d00 * r1 - d01 * r0) / det;
    [b0, b1, 1.0 - b0 - b1]
}

#[test]
fn square_table_is_exact_and_zero_area_is_never_chosen() {
    let pos = [
        [0.0f32, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
    ];
    let idx = [[0u32, 1, 2], [0, 2, 0], [0, 2, 3]];
    let mut table = [0u64; 4];
    let m = Mesh::new(&pos, &idx, &mut table).unwrap();
    assert_eq!(m.table(), &[1 << 62, 1 << 62, 1 << 63]);
    assert_eq!(table[3], 0, "only the prefix is written");
    let m = Mesh::new(&pos, &idx, &mut table).unwrap();
    assert_eq!(
        (m.weight(0), m.weight(1), m.weight(2)),
        (1 << 62, 0, 1 << 62)
    );
    assert_eq!((m.digits(0), m.digits(1), m.min_digits()), (31, 0, 31));
    for u in [0, (1 << 63) - 1, 1 << 63, u64::MAX] {
        assert_ne!(m.sample(u).triangle, 1);
    }
    assert_eq!(m.sample(u64::MAX).triangle, 2);
    assert_eq!(m.sample((1 << 63) - 1).triangle, 0);
}

#[test]
fn every_triangle_gets_its_share_of_a_van_der_corput_block_within_one() {
    let (pos, idx) = uneven();
    let mut table = vec![0; mesh::table_len(idx.len())];
    let m = Mesh::new(&pos, &idx, &mut table).unwrap();
    let areas: Vec<f64> = idx.iter().map(|&t| area_f64(corners(&pos, t))).collect();
    let total: f64 = areas.iter().sum();
    assert!((m.total_area() - total).abs() <= total * 1e-12);
    // pdf integrates to one over the surface (to f32's rounding of 1 / total).
    let pdf = f64::from(m.pdf());
    assert!((areas.iter().map(|a| a * pdf).sum::<f64>() - 1.0).abs() < 1e-7);
    let mut rng = common::rng(3);
    for k in [2u32, 4, 6, 8] {
        let n = 1u32 << (2 * k);
        for set in 0..4 {
            let (cp, owen) = (rng.next_u32(), rng.next_u32());
            let mut plain = vec![0u32; idx.len()];
            let mut rotated = vec![0u32; idx.len()];
            let mut scrambled = vec![0u32; idx.len()];
            for i in 0..n {
                let v = van_der_corput_base4(i);
                let low = u64::from(rng.next_u32());
                for (u, counts) in [
                    (v, &mut plain),
                    (cranley_patterson(v, cp), &mut rotated),
                    (owen_base4(v, owen), &mut scrambled),
                ] {
                    let s = m.sample((u64::from(u) << 32) | low);
                    counts[s.triangle] += 1;
                    let b = bary_f64(corners(&pos, idx[s.triangle]), s.point);
                    if areas[s.triangle] > 1e-2 {
                        assert!(b.iter().all(|&x| x > -1e-5), "{b:?}");
                    }
                }
            }
            for i in 0..idx.len() {
                let want = f64::from(n) * areas[i] / total;
                let slack = 1e-9 * f64::from(n);
                assert!((f64::from(plain[i]) - want).abs() < 1.0 + slack, "{k} {i}");
                assert!(
                    (f64::from(rotated[i]) - want).abs() < 1.0 + slack,
                    "{k} {set} {i}"
                );
                // An Owen scramble keeps one point per cell, not equal spacing: an
                // interval cut through two cells at its ends is off by less than two.
                assert!(
                    (f64::from(scrambled[i]) - want).abs() < 2.0 + slack,
                    "{k} {i}"
                );
                if areas[i] == 0.0 {
                    assert_eq!(plain[i] + rotated[i] + scrambled[i], 0);
                }
            }
        }
    }
}

/// Largest remainder by sorting (the textbook algorithm) on the mesh's weights.
fn apportion_reference(weights: &[u64], n: u64) -> Vec<u64> {
    let quota: Vec<u128> = weights
        .iter()
        .map(|&q| u128::from(n) * u128::from(q))
        .collect();
    let mut counts: Vec<u64> = quota.iter().map(|q| (q >> 63) as u64).collect();
    let extra = n - counts.iter().sum::<u64>();
    let mut order: Vec<usize> = (0..weights.len()).collect();
    order.sort_by_key(|&i| (std::cmp::Reverse(quota[i] & ((1 << 63) - 1)), i));
    for &i in order.iter().take(extra as usize) {
        counts[i] += 1;
    }
    counts
}

#[test]
fn exactly_n_points_apportioned_by_largest_remainder_and_stratified() {
    let (pos, idx) = uneven();
    let mut table = vec![0; idx.len()];
    let m = Mesh::new(&pos, &idx, &mut table).unwrap();
    let weights: Vec<u64> = (0..idx.len()).map(|i| m.weight(i)).collect();
    let areas: Vec<f64> = idx.iter().map(|&t| area_f64(corners(&pos, t))).collect();
    let total: f64 = areas.iter().sum();
    for n in [0u64, 1, 2, 3, 7, 100, 1000, 1024, 4097, 65_536] {
        let mut counts = vec![0; idx.len()];
        m.apportion(n, &mut counts).unwrap();
        assert_eq!(counts, apportion_reference(&weights, n), "n = {n}");
        assert_eq!(counts.iter().sum::<u64>(), n);
        for i in 0..idx.len() {
            let want = n as f64 * areas[i] / total;
            assert!((counts[i] as f64 - want).abs() < 1.0 + 1e-9 * n as f64);
        }
        let mut out = vec![MeshSample::default(); n as usize];
        assert_eq!(
            m.sample_exact(n, 12345, &mut counts, &mut out),
            Ok(n as usize)
        );
        let mut start = 0;
        for (i, &c) in counts.iter().enumerate() {
            let pts = &out[start..start + c as usize];
            start += c as usize;
            assert!(pts.iter().all(|p| p.triangle == i));
            for p in pts {
                let b = bary_f64(corners(&pos, idx[i]), p.point);
                assert!(b.iter().all(|&x| x > -1e-5), "{b:?}");
            }
            // Stratified: with 4^j ≤ c, each level-j cell holds ⌊c/4^j⌋ or ⌈c/4^j⌉.
            let j = if c == 0 { 0 } else { c.ilog2() / 2 };
            let cells = 1usize << (2 * j);
            let mut per_cell = vec![0u64; cells];
            for p in pts {
                let s = basu_owen::invert_64(p.barycentric);
                let cell = if j == 0 {
                    0
                } else {
                    (s >> (64 - 2 * j)) as usize
                };
                per_cell[cell] += 1;
            }
            let lo = c / cells as u64;
            assert!(
                per_cell.iter().all(|&x| x == lo || x == lo + 1),
                "{per_cell:?}"
            );
        }
    }
}

#[test]
fn fixed_point_positions_sample_exactly_like_the_float_ones_on_integers() {
    let (posf, idx) = uneven();
    // The same mesh scaled to integers, both ways.
    let posi: Vec<[i32; 3]> = posf
        .iter()
        .map(|p| p.map(|x| (x * 1024.0).round() as i32))
        .collect();
    let posf: Vec<[f32; 3]> = posi.iter().map(|p| p.map(|x| x as f32)).collect();
    let (mut ti, mut tf) = (vec![0; idx.len()], vec![0; idx.len()]);
    let mi = Mesh::new(&posi, &idx, &mut ti).unwrap();
    let mf = Mesh::new(&posf, &idx, &mut tf).unwrap();
    // Cross products of integers below 2^24 are exact in f64 too.
    assert_eq!(mi.table(), mf.table());
    assert_eq!(mi.total_area(), mf.total_area());
    let mut rng = common::rng(1);
    for _ in 0..1000 {
        let u = rng.next_u64();
        let (a, b) = (mi.sample(u), mf.sample(u));
        assert_eq!((a.triangle, a.barycentric), (b.triangle, b.barycentric));
        for k in 0..3 {
            assert!((a.point[k] as f32 - b.point[k]).abs() <= 0.5 + b.point[k].abs() * 1e-7);
        }
    }
}

#[test]
fn every_bad_mesh_gets_its_error() {
    let pos = [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    let ok = [[0u32, 1, 2]];
    let mut table = [0u64; 2];
    assert_eq!(
        Mesh::new(&pos, &[], &mut table).unwrap_err(),
        MeshError::Empty
    );
    assert_eq!(
        Mesh::new(&pos, &[[0, 1, 1], [2, 2, 2]], &mut table).unwrap_err(),
        MeshError::ZeroArea
    );
    let mut nan = pos;
    nan[2][1] = f32::NAN;
    assert_eq!(
        Mesh::new(&nan, &ok, &mut table).unwrap_err(),
        MeshError::NonFiniteVertex { vertex: 2 }
    );
    nan[2][1] = f32::NEG_INFINITY;
    assert_eq!(
        Mesh::new(&nan, &ok, &mut table).unwrap_err(),
        MeshError::NonFiniteVertex { vertex: 2 }
    );
    assert_eq!(
        Mesh::new(&pos, &[[0, 1, 2], [0, 3, u32::MAX]], &mut table).unwrap_err(),
        MeshError::IndexOutOfRange {
            triangle: 1,
            index: 3,
            positions: 3
        }
    );
    assert_eq!(
        Mesh::new(&pos, &[[0, 1, 2]; 3], &mut table).unwrap_err(),
        MeshError::Length(trisample::LengthError {
            needed: 3,
            given: 2
        })
    );
    let m = Mesh::new(&pos, &ok, &mut table).unwrap();
    assert_eq!(
        m.apportion(5, &mut []).unwrap_err(),
        MeshError::Length(trisample::LengthError {
            needed: 1,
            given: 0
        })
    );
    let mut out = [trisample::MeshSample::default(); 4];
    assert_eq!(
        m.sample_exact(5, 0, &mut [0], &mut out).unwrap_err(),
        MeshError::Length(trisample::LengthError {
            needed: 5,
            given: 4
        })
    );
    // Messages name the problem; the crate error wraps them.
    let e = Error::from(MeshError::IndexOutOfRange {
        triangle: 1,
        index: 3,
        positions: 3,
    });
    assert_eq!(
        e.to_string(),
        "triangle 1 uses vertex 3, but there are 3 positions"
    );
    // Display carries the message, so the source does not repeat it.
    assert!(core::error::Error::source(&e).is_none());
    // i32 meshes: the same structural errors.
    let ipos = [[0i32, 0, 0], [5, 0, 0], [0, 5, 0]];
    let mut t1 = [0u64; 1];
    assert_eq!(
        Mesh::new(&ipos, &[[0, 0, 1]], &mut t1).unwrap_err(),
        MeshError::ZeroArea
    );
    assert!(Mesh::new(&ipos, &ok, &mut t1).is_ok());
}

#[test]
fn a_million_small_triangles_still_leave_many_digits() {
    // 2^20 equal triangles: each a 2^-20 share, so 32 - 10 = 22 digits are left.
    let side = 1024u32;
    let pos: Vec<[i32; 3]> = (0..=side)
        .flat_map(|y| (0..=side).map(move |x| [x as i32, y as i32, 0]))
        .collect();
    let at = |x: u32, y: u32| y * (side + 1) + x;
    let idx: Vec<[u32; 3]> = (0..side)
        .flat_map(|y| (0..side / 2).map(move |x| (x, y)))
        .flat_map(|(x, y)| {
            let (x0, x1) = (2 * x, 2 * x + 1);
            [
                [at(x0, y), at(x1, y), at(x0, y + 1)],
                [at(x1, y), at(x1, y + 1), at(x0, y + 1)],
            ]
        })
        .collect();
    assert_eq!(idx.len(), 1 << 20);
    let mut table = vec![0; idx.len()];
    let m = Mesh::new(&pos, &idx, &mut table).unwrap();
    assert_eq!(m.min_digits(), 22);
    assert_eq!(m.weight(12345), 1 << 43);
}
