//! `trisample::mesh`: any positions (f32 bit patterns or i32), any indices, any table
//! length, any samples. Errors are predicted by a plain reference; on success every
//! sample lands in a triangle of positive weight whose share of the sample range
//! contains it, inside that triangle's bounding box, and the apportionment sums to `n`
//! with each count within one of `n·q_i/2^63`.

use trisample::mesh::{self, Mesh, MeshError, MeshSample, Vertex};
use trisample::{LengthError, basu_owen};

/// The first documented error for this mesh, by a plain loop; `None` when it is
/// accepted, as far as the structure goes (zero area is judged by `exact_zero`).
fn expected_error<V: Copy>(
    positions: &[V],
    indices: &[[u32; 3]],
    table_len: usize,
    finite: impl Fn(&V) -> bool,
) -> Option<MeshError> {
    if indices.is_empty() {
        return Some(MeshError::Empty);
    }
    if table_len < indices.len() {
        return Some(MeshError::Length(trisample::LengthError {
            needed: indices.len(),
            given: table_len,
        }));
    }
    for (i, tri) in indices.iter().enumerate() {
        for &k in tri {
            if k as usize >= positions.len() {
                return Some(MeshError::IndexOutOfRange {
                    triangle: i,
                    index: k,
                    positions: positions.len(),
                });
            }
            if !finite(&positions[k as usize]) {
                return Some(MeshError::NonFiniteVertex { vertex: k });
            }
        }
    }
    None
}

/// The common checks on a prepared mesh.
fn check_prepared<V: Vertex + PartialEq + core::fmt::Debug + Default>(
    m: &Mesh<'_, V>,
    corners: impl Fn(usize) -> [V; 3],
    in_box: impl Fn(&V, &[V; 3]) -> bool,
    zero_area: impl Fn(usize) -> bool,
    samples: &[u64],
    n: u16,
) {
    let t = m.triangle_count();
    let table = m.table();
    assert_eq!(table.len(), t);
    assert!(table.windows(2).all(|w| w[0] <= w[1]), "{table:?}");
    assert_eq!(table[t - 1], 1 << 63);
    assert!(m.total_area() > 0.0 && m.total_area().is_finite());
    assert_eq!(m.pdf(), ((1.0 / m.total_area()) as f32).min(f32::MAX));
    for i in 0..t {
        let start = if i == 0 { 0 } else { table[i - 1] };
        assert_eq!(m.weight(i), table[i] - start);
        if zero_area(i) {
            assert_eq!(m.weight(i), 0, "zero-area triangle {i} has weight");
        }
        let q = u128::from(m.weight(i));
        let want = if q == 0 {
            0
        } else {
            ((2 * q).ilog2() / 2).min(32)
        };
        assert_eq!(m.digits(i), want);
        assert_eq!(m.triangle(i), Some(corners(i)));
    }
    assert_eq!(m.triangle(t), None);
    for &u in samples {
        let got = m.sample(u);
        let i = got.triangle;
        assert!(i < t);
        let start = u128::from(if i == 0 { 0 } else { table[i - 1] }) * 2;
        let end = u128::from(table[i]) * 2;
        assert!(
            start <= u128::from(u) && u128::from(u) < end,
            "{u:x} not in {i}"
        );
        let s = ((u128::from(u) - start) << 64) / (end - start);
        assert_eq!(m.locate(u), (i, s as u64));
        assert_eq!(got.barycentric, basu_owen::sample_64(s as u64));
        assert!(in_box(&got.point, &corners(i)), "{got:?}");
        // sample is locate then sample_triangle, and sample_triangle maps the
        // per-triangle sample with basu_owen::sample_64.
        let direct = m.sample_triangle(i, s as u64);
        assert_eq!((direct.triangle, direct.barycentric), (i, got.barycentric));
    }
    // Slices: the scalar form per element.
    let mut out = vec![MeshSample::default(); samples.len()];
    assert_eq!(m.sample_slice(samples, &mut out), Ok(()));
    for (&u, o) in samples.iter().zip(&out) {
        assert_eq!(*o, m.sample(u));
    }
    let mut short = vec![MeshSample::default(); samples.len() + 1];
    assert_eq!(
        m.sample_slice(samples, &mut short),
        Err(LengthError {
            needed: samples.len(),
            given: samples.len() + 1
        })
    );
    // Apportionment.
    let n = u64::from(n);
    let mut counts = vec![u64::MAX; t];
    assert_eq!(m.apportion(n, &mut counts), Ok(()));
    assert_eq!(counts.iter().sum::<u64>(), n);
    for (i, &c) in counts.iter().enumerate() {
        let exact = u128::from(n) * u128::from(m.weight(i)); // share · 2^63
        let c = u128::from(c) << 63;
        assert!(
            c + (1 << 63) > exact && c < exact + (1 << 63),
            "triangle {i}"
        );
        if m.weight(i) == 0 {
            assert_eq!(c, 0);
        }
    }
    if t > 0 {
        let mut few = vec![0; t - 1];
        assert!(matches!(
            m.apportion(n, &mut few),
            Err(MeshError::Length(_))
        ));
    }
    let mut points = vec![MeshSample::default(); n as usize];
    let mut counts2 = vec![0; t];
    assert_eq!(
        m.sample_exact(
            n,
            samples.first().copied().unwrap_or(0),
            &mut counts2,
            &mut points
        ),
        Ok(n as usize)
    );
    assert_eq!(counts2, counts);
    let mut seen = vec![0u64; t];
    let mut last = 0;
    for p in &points {
        assert!(p.triangle >= last, "not in triangle order");
        last = p.triangle;
        seen[p.triangle] += 1;
        assert!(in_box(&p.point, &corners(p.triangle)));
    }
    assert_eq!(seen, counts);
    if n > 0 {
        let mut small: Vec<MeshSample<V>> = vec![MeshSample::default(); n as usize - 1];
        assert!(matches!(
            m.sample_exact(n, 0, &mut counts2, &mut small),
            Err(MeshError::Length(_))
        ));
    }
}

/// `f32` positions from any bit patterns.
pub fn f32_mesh(
    positions: &[[u32; 3]],
    indices: &[[u32; 3]],
    table_len: usize,
    samples: &[u64],
    n: u16,
) {
    let pos: Vec<[f32; 3]> = positions.iter().map(|p| p.map(f32::from_bits)).collect();
    let mut table = vec![0u64; table_len];
    let result = Mesh::new(&pos, indices, &mut table);
    let finite = |v: &[f32; 3]| v.iter().all(|x| x.is_finite());
    let expected = expected_error(&pos, indices, table_len, finite);
    // A plain f64 area per triangle (Gram form, another formula).
    let area = |i: usize| -> f64 {
        let [a, b, c] = indices[i].map(|k| pos[k as usize].map(f64::from));
        let e: [[f64; 3]; 2] = [a, b].map(|v| std::array::from_fn(|j| v[j] - c[j]));
        let d = |x: &[f64; 3], y: &[f64; 3]| x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
        let g = d(&e[0], &e[0]) * d(&e[1], &e[1]) - d(&e[0], &e[1]).powi(2);
        0.5 * g.max(0.0).sqrt()
    };
    let m = match (result, expected) {
        (Err(e), Some(want)) => return assert_eq!(e, want),
        (Err(MeshError::ZeroArea), None) => {
            // Every reference area is zero, or negligible (the two formulas round
            // differently on near-degenerate input).
            let scale: f64 = indices
                .iter()
                .flatten()
                .map(|&k| {
                    pos[k as usize]
                        .iter()
                        .map(|x| f64::from(*x).powi(2))
                        .sum::<f64>()
                })
                .sum();
            let total: f64 = (0..indices.len()).map(area).sum();
            assert!(total <= scale * 1e-7, "{total} {scale}");
            return;
        }
        (r, e) => {
            assert_eq!(e, None, "{r:?}");
            r.expect("a valid mesh")
        }
    };
    let corners = |i: usize| indices[i].map(|k| pos[k as usize]);
    let in_box = |p: &[f32; 3], c: &[[f32; 3]; 3]| {
        (0..3).all(|j| {
            let lo = c[0][j].min(c[1][j]).min(c[2][j]);
            let hi = c[0][j].max(c[1][j]).max(c[2][j]);
            lo <= p[j] && p[j] <= hi
        })
    };
    // Exactly zero only when the vertices are collinear: a zero cross product of
    // exact differences (small integers make that decidable in f64).
    let zero = |i: usize| {
        let c = corners(i);
        c.iter()
            .flatten()
            .all(|x| x.fract() == 0.0 && x.abs() < 1e6)
            && area(i) == 0.0
    };
    check_prepared(&m, corners, in_box, zero, samples, n);
}

/// `i32` positions: the area and its zero test are exact here.
pub fn i32_mesh(
    positions: &[[i32; 3]],
    indices: &[[u32; 3]],
    table_len: usize,
    samples: &[u64],
    n: u16,
) {
    let mut table = vec![0u64; table_len];
    let result = Mesh::new(positions, indices, &mut table);
    let expected = expected_error(positions, indices, table_len, |_| true);
    let cross_zero = |i: usize| {
        let [a, b, c] = indices[i].map(|k| positions[k as usize].map(i128::from));
        let e0: [i128; 3] = std::array::from_fn(|j| a[j] - c[j]);
        let e1: [i128; 3] = std::array::from_fn(|j| b[j] - c[j]);
        e0[1] * e1[2] == e0[2] * e1[1]
            && e0[2] * e1[0] == e0[0] * e1[2]
            && e0[0] * e1[1] == e0[1] * e1[0]
    };
    let m = match (result, expected) {
        (Err(e), Some(want)) => return assert_eq!(e, want),
        (Err(MeshError::ZeroArea), None) => {
            return assert!((0..indices.len()).all(cross_zero));
        }
        (r, e) => {
            assert_eq!(e, None, "{r:?}");
            r.expect("a valid mesh")
        }
    };
    assert!(!(0..indices.len()).all(cross_zero));
    let corners = |i: usize| indices[i].map(|k| positions[k as usize]);
    let in_box = |p: &[i32; 3], c: &[[i32; 3]; 3]| {
        (0..3).all(|j| {
            let lo = c[0][j].min(c[1][j]).min(c[2][j]);
            let hi = c[0][j].max(c[1][j]).max(c[2][j]);
            lo <= p[j] && p[j] <= hi
        })
    };
    check_prepared(&m, corners, in_box, cross_zero, samples, n);
}

/// `table_len` is one word per triangle.
pub fn table_len(t: usize) {
    assert_eq!(mesh::table_len(t), t);
}
