//! `trisample._trisample`: the native half of the Python package `trisample`.
//!
//! Every function here takes flat, C-contiguous numpy arrays of exactly the dtype it
//! needs (`uint32`, `float32`, ...) and writes into an output array the caller made;
//! `python/trisample/__init__.py` checks the user's arguments (types, shapes, ranges),
//! converts what converts exactly, allocates the outputs and reshapes them. This half
//! checks again what it relies on (lengths, counts) and reports, never panics.
//!
//! Large inputs go through in chunks of [`CHUNK`] items: the GIL is released for each
//! chunk (other Python threads run meanwhile) and signals are checked between chunks
//! (Ctrl-C stops a long call with `KeyboardInterrupt`). Nothing is allocated per
//! point beyond the caller's output arrays: a chunk-sized buffer at most.
#![forbid(unsafe_code)]

use numpy::{PyArray1, PyReadonlyArray1, PyReadwriteArray1};
use pyo3::exceptions::{PyIndexError, PyValueError};
use pyo3::prelude::*;
use trisample::generators::Sequence;
use trisample::generators::pmj::{self, Variant};
use trisample::generators::radical_inverse::{VanDerCorput4, van_der_corput_base4};
use trisample::generators::random::Pcg32;
use trisample::generators::scramble::{Randomization, cranley_patterson, owen_base4};
use trisample::generators::sobol::Sobol02;
use trisample::mesh::{self, MeshError, MeshSample, Vertex};
use trisample::{
    Barycentric, BasuOwen, LowDistortion, Mapping, SquareRoot, basu_owen, low_distortion,
    square_root,
};

/// Items per chunk: the GIL is released once per chunk.
const CHUNK: usize = 1 << 16;

fn value_error(msg: impl Into<String>) -> PyErr {
    PyValueError::new_err(msg.into())
}

fn slice<'a, T: numpy::Element>(a: &'a PyReadonlyArray1<'_, T>, name: &str) -> PyResult<&'a [T]> {
    a.as_slice()
        .map_err(|_| value_error(format!("{name}: not a contiguous array")))
}

fn slice_mut<'a, T: numpy::Element>(
    a: &'a mut PyReadwriteArray1<'_, T>,
    name: &str,
) -> PyResult<&'a mut [T]> {
    a.as_slice_mut()
        .map_err(|_| value_error(format!("{name}: not a contiguous writable array")))
}

/// `f` on matching chunks of `inp` (`iw` words an item) and `out` (`ow` words an
/// item), the GIL released for each; `f` returns the chunk-relative index of the first
/// item it refused, and this the absolute one (`Ok(None)`: every item done).
fn chunked<I, O, F>(
    py: Python<'_>,
    inp: &[I],
    iw: usize,
    out: &mut [O],
    ow: usize,
    f: F,
) -> PyResult<Option<usize>>
where
    I: Sync,
    O: Send,
    F: Fn(&[I], &mut [O]) -> Option<usize> + Sync,
{
    if !inp.len().is_multiple_of(iw)
        || !out.len().is_multiple_of(ow)
        || inp.len() / iw != out.len() / ow
    {
        return Err(value_error(format!(
            "internal: {} input words ({iw} an item) for {} output words ({ow} an item)",
            inp.len(),
            out.len()
        )));
    }
    let mut start = 0;
    for (ci, co) in inp.chunks(CHUNK * iw).zip(out.chunks_mut(CHUNK * ow)) {
        if let Some(k) = py.detach(|| f(ci, co)) {
            return Ok(Some(start + k));
        }
        py.check_signals()?;
        start += ci.len() / iw;
    }
    Ok(None)
}

/// The integer maps: `u` (1 or 2 words a sample) to raw barycentric words (3 a point).
#[pyfunction]
fn map_sample(
    py: Python<'_>,
    family: &str,
    u: PyReadonlyArray1<'_, u32>,
    mut out: PyReadwriteArray1<'_, u32>,
) -> PyResult<()> {
    let u = slice(&u, "u")?;
    let out = slice_mut(&mut out, "out")?;
    match family {
        "basu_owen" => chunked(py, u, 1, out, 3, |u, out| {
            // The blocked slice form (equal to the scalar map), through a chunk buffer.
            let mut points = vec![Barycentric::CENTROID; u.len()];
            if BasuOwen::sample_slice(u, &mut points).is_err() {
                return Some(0);
            }
            for (o, p) in out.chunks_exact_mut(3).zip(&points) {
                o.copy_from_slice(&p.to_bits());
            }
            None
        }),
        "square_root" | "low_distortion" => {
            let f = if family == "square_root" {
                square_root::sample
            } else {
                low_distortion::sample
            };
            chunked(py, u, 2, out, 3, |u, out| {
                for (o, s) in out.chunks_exact_mut(3).zip(u.chunks_exact(2)) {
                    o.copy_from_slice(&f([s[0], s[1]]).to_bits());
                }
                None
            })
        }
        _ => return Err(value_error(format!("internal: unknown family {family}"))),
    }?;
    Ok(())
}

/// The inverses: raw barycentric words (3 a point) to samples (1 or 2 words); the index
/// of the first point whose words do not add up to `2^32`, if any.
#[pyfunction]
fn map_invert(
    py: Python<'_>,
    family: &str,
    b: PyReadonlyArray1<'_, u32>,
    mut out: PyReadwriteArray1<'_, u32>,
) -> PyResult<Option<usize>> {
    let b = slice(&b, "b")?;
    let out = slice_mut(&mut out, "out")?;
    let point = |w: &[u32]| Barycentric::from_bits(w[0], w[1], w[2]);
    match family {
        "basu_owen" => chunked(py, b, 3, out, 1, |b, out| {
            for (k, (o, w)) in out.iter_mut().zip(b.chunks_exact(3)).enumerate() {
                let Some(p) = point(w) else {
                    return Some(k);
                };
                *o = basu_owen::invert(p);
            }
            None
        }),
        "square_root" | "low_distortion" => {
            let f = if family == "square_root" {
                <SquareRoot as Mapping>::invert
            } else {
                <LowDistortion as Mapping>::invert
            };
            chunked(py, b, 3, out, 2, |b, out| {
                for (k, (o, w)) in out.chunks_exact_mut(2).zip(b.chunks_exact(3)).enumerate() {
                    let Some(p) = point(w) else {
                        return Some(k);
                    };
                    o.copy_from_slice(&f(p));
                }
                None
            })
        }
        _ => Err(value_error(format!("internal: unknown family {family}"))),
    }
}

/// The `f32` maps: samples in `[0, 1)` (1 or 2 a point; finite values clamped as the
/// crate documents) to barycentric `f32` (3 a point); the index of the first NaN or
/// infinite value, if any.
#[pyfunction]
fn map_sample_f32(
    py: Python<'_>,
    family: &str,
    u: PyReadonlyArray1<'_, f32>,
    mut out: PyReadwriteArray1<'_, f32>,
) -> PyResult<Option<usize>> {
    let u = slice(&u, "u")?;
    let out = slice_mut(&mut out, "out")?;
    match family {
        "basu_owen" => chunked(py, u, 1, out, 3, |u, out| {
            for (k, (o, &s)) in out.chunks_exact_mut(3).zip(u).enumerate() {
                if !s.is_finite() {
                    return Some(k);
                }
                o.copy_from_slice(&basu_owen::sample_f32(s));
            }
            None
        }),
        "square_root" | "low_distortion" => {
            let f = if family == "square_root" {
                square_root::sample_f32
            } else {
                low_distortion::sample_f32
            };
            chunked(py, u, 2, out, 3, |u, out| {
                for (k, (o, s)) in out.chunks_exact_mut(3).zip(u.chunks_exact(2)).enumerate() {
                    if !(s[0].is_finite() && s[1].is_finite()) {
                        return Some(k);
                    }
                    o.copy_from_slice(&f([s[0], s[1]]));
                }
                None
            })
        }
        _ => Err(value_error(format!("internal: unknown family {family}"))),
    }
}

/// The `f32` inverses: barycentric `f32` (3 a point) to samples (1 or 2); the index of
/// the first point with a NaN or infinite coordinate, if any.
#[pyfunction]
fn map_invert_f32(
    py: Python<'_>,
    family: &str,
    b: PyReadonlyArray1<'_, f32>,
    mut out: PyReadwriteArray1<'_, f32>,
) -> PyResult<Option<usize>> {
    let b = slice(&b, "b")?;
    let out = slice_mut(&mut out, "out")?;
    let finite = |w: &[f32]| w.iter().all(|x| x.is_finite());
    match family {
        "basu_owen" => chunked(py, b, 3, out, 1, |b, out| {
            for (k, (o, w)) in out.iter_mut().zip(b.chunks_exact(3)).enumerate() {
                if !finite(w) {
                    return Some(k);
                }
                *o = basu_owen::invert_f32([w[0], w[1], w[2]]);
            }
            None
        }),
        "square_root" | "low_distortion" => {
            let f = if family == "square_root" {
                square_root::invert_f32
            } else {
                low_distortion::invert_f32
            };
            chunked(py, b, 3, out, 2, |b, out| {
                for (k, (o, w)) in out.chunks_exact_mut(2).zip(b.chunks_exact(3)).enumerate() {
                    if !finite(w) {
                        return Some(k);
                    }
                    o.copy_from_slice(&f([w[0], w[1], w[2]]));
                }
                None
            })
        }
        _ => Err(value_error(format!("internal: unknown family {family}"))),
    }
}

/// A randomization by its Python name (the npm package's names).
fn randomization(kind: &str, parameter: u32) -> PyResult<Randomization> {
    Ok(match kind {
        "none" => Randomization::None,
        "cranley-patterson" => Randomization::CranleyPatterson(parameter),
        "xor" => Randomization::Xor(parameter),
        "owen2" => Randomization::Owen2(parameter),
        "owen4" => Randomization::Owen4(parameter),
        _ => {
            return Err(value_error(format!(
                "internal: unknown randomization {kind}"
            )));
        }
    })
}

/// Points `start .. start + n` of a sequence (`w` words a point) into `out` (`n·w`
/// words).
fn sequence<S>(py: Python<'_>, s: S, start: u32, out: &mut [u32], w: usize) -> PyResult<()>
where
    S: Sequence + Sync,
    S::Sample: Into<Words>,
{
    let n = out.len() / w;
    if !out.len().is_multiple_of(w) || u64::from(start) + n as u64 > 1 << 32 {
        return Err(value_error(format!(
            "count: points {start} .. {start} + {n} run past the 2^32 of a sequence"
        )));
    }
    let mut start = u64::from(start);
    for c in out.chunks_mut(CHUNK * w) {
        py.detach(|| {
            for (k, o) in c.chunks_exact_mut(w).enumerate() {
                // start + k < start + n ≤ 2^32: a u32 index.
                let i = u32::try_from(start + k as u64).unwrap_or(u32::MAX);
                match s.point(i).into() {
                    Words::One(x) => o[0] = x,
                    Words::Two(p) => o.copy_from_slice(&p),
                }
            }
        });
        py.check_signals()?;
        start += (c.len() / w) as u64;
    }
    Ok(())
}

/// A sequence point's words.
enum Words {
    One(u32),
    Two([u32; 2]),
}

impl From<u32> for Words {
    fn from(x: u32) -> Self {
        Words::One(x)
    }
}

impl From<[u32; 2]> for Words {
    fn from(p: [u32; 2]) -> Self {
        Words::Two(p)
    }
}

/// Base-4 van der Corput points `start .. start + len(out)`, randomized.
#[pyfunction]
fn van_der_corput4(
    py: Python<'_>,
    kind: &str,
    parameter: u32,
    start: u32,
    mut out: PyReadwriteArray1<'_, u32>,
) -> PyResult<()> {
    let r = randomization(kind, parameter)?;
    sequence(
        py,
        VanDerCorput4::randomized(r),
        start,
        slice_mut(&mut out, "out")?,
        1,
    )
}

/// Sobol′ (0, 2) points `start .. start + len(out) / 2`, randomized.
#[pyfunction]
fn sobol02(
    py: Python<'_>,
    kind: &str,
    parameter: u32,
    start: u32,
    mut out: PyReadwriteArray1<'_, u32>,
) -> PyResult<()> {
    let r = randomization(kind, parameter)?;
    sequence(
        py,
        Sobol02::randomized(r),
        start,
        slice_mut(&mut out, "out")?,
        2,
    )
}

/// The pmj02 (or pmj02bn) set of `len(out) / 2` points for `seed`.
#[pyfunction]
fn pmj02(
    py: Python<'_>,
    blue_noise: bool,
    seed: u32,
    mut out: PyReadwriteArray1<'_, u32>,
) -> PyResult<()> {
    let out = slice_mut(&mut out, "out")?;
    let n = out.len() / 2;
    let variant = if blue_noise {
        Variant::Pmj02Bn
    } else {
        Variant::Pmj02
    };
    let result = py.detach(|| {
        let mut points = vec![[0u32; 2]; n];
        let mut scratch = vec![0u32; pmj::scratch_words(n, variant)];
        pmj::points_into(&mut points, &mut scratch, variant, seed).map(|()| points)
    });
    let points = result.map_err(|e| value_error(format!("count: {e}")))?;
    for (o, p) in out.chunks_exact_mut(2).zip(&points) {
        o.copy_from_slice(p);
    }
    Ok(())
}

/// An indexed triangle mesh: its positions and triangles (checked), their areas.
/// Sampling prepares a `trisample::Mesh` (its area table, 8 bytes a triangle) per
/// call.
#[pyclass(frozen, module = "trisample._trisample")]
struct NativeMesh {
    positions: Vec<[f32; 3]>,
    indices: Vec<[u32; 3]>,
    areas: Vec<f64>,
    total_area: f64,
}

fn mesh_error(e: MeshError) -> PyErr {
    match e {
        MeshError::Empty => value_error("faces: the mesh has no triangles"),
        MeshError::ZeroArea => value_error("faces: the mesh has zero total area"),
        MeshError::NonFiniteVertex { vertex } => value_error(format!(
            "vertices[{vertex}] has a NaN or infinite coordinate"
        )),
        MeshError::IndexOutOfRange {
            triangle,
            index,
            positions,
        } => PyIndexError::new_err(format!(
            "faces[{triangle}] uses vertex {index}, but there are {positions} vertices"
        )),
        e => value_error(format!("mesh: {e}")),
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Method {
    Cp,
    Owen,
    Exact,
    Random,
}

/// The per-set state of the sequence methods (not `exact`), exactly as the CLI's
/// `mesh` command: point `i`'s 64-bit sample, the high word picking the triangle.
struct Samples {
    rng: Pcg32,
    parameter: u32,
    method: Method,
}

impl Samples {
    fn new(seed: u32, set: u32, method: Method) -> Self {
        let mut rng = Pcg32::new(u64::from(seed), u64::from(set));
        let parameter = rng.next_u32();
        Samples {
            rng,
            parameter,
            method,
        }
    }

    /// The sample of point `i`; called for `i = 0, 1, 2, ...` in order.
    fn next(&mut self, i: u32) -> u64 {
        let high = match self.method {
            Method::Random => self.rng.next_u32(),
            Method::Owen => owen_base4(van_der_corput_base4(i), self.parameter),
            _ => cranley_patterson(van_der_corput_base4(i), self.parameter),
        };
        (u64::from(high) << 32) | u64::from(self.rng.next_u32())
    }
}

/// The shift of the strata of `exact` set `set` (the CLI's `exact_shift`).
fn exact_shift(seed: u32, set: u32) -> u64 {
    let mut rng = Pcg32::new(u64::from(seed), u64::from(set));
    let high = rng.next_u32();
    (u64::from(high) << 32) | u64::from(rng.next_u32())
}

/// One point into the three output rows.
fn store(s: &MeshSample<[f32; 3]>, p: &mut [f32], f: &mut i64, b: &mut [f64]) {
    p.copy_from_slice(&s.point);
    *f = i64::try_from(s.triangle).unwrap_or(i64::MAX);
    b.copy_from_slice(&s.barycentric.to_f64());
}

#[pymethods]
impl NativeMesh {
    /// `vertices`: `3·V` float32 (finite, checked by the caller and here); `faces`:
    /// `3·F` uint32 indices below `V`.
    #[new]
    fn new(
        py: Python<'_>,
        vertices: PyReadonlyArray1<'_, f32>,
        faces: PyReadonlyArray1<'_, u32>,
    ) -> PyResult<Self> {
        let v = slice(&vertices, "vertices")?;
        let f = slice(&faces, "faces")?;
        if !v.len().is_multiple_of(3) || !f.len().is_multiple_of(3) {
            return Err(value_error(
                "internal: vertices and faces must be 3 words an item",
            ));
        }
        let positions: Vec<[f32; 3]> = v.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect();
        let indices: Vec<[u32; 3]> = f.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect();
        let (areas, total_area) = py
            .detach(|| {
                let mut table = vec![0u64; mesh::table_len(indices.len())];
                let m = trisample::Mesh::new(&positions, &indices, &mut table)?;
                let areas: Vec<f64> = (0..indices.len())
                    .map(|i| {
                        m.triangle(i)
                            .map_or(0.0, |t| <[f32; 3] as Vertex>::area(&t))
                    })
                    .collect();
                Ok::<_, MeshError>((areas, m.total_area()))
            })
            .map_err(mesh_error)?;
        Ok(NativeMesh {
            positions,
            indices,
            areas,
            total_area,
        })
    }

    #[getter]
    fn area(&self) -> f64 {
        self.total_area
    }

    #[getter]
    fn pdf(&self) -> f64 {
        1.0 / self.total_area
    }

    #[getter]
    fn triangle_count(&self) -> usize {
        self.indices.len()
    }

    #[getter]
    fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// The area of every triangle (a new array).
    fn triangle_areas<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.areas)
    }

    /// `sets` sets of `count` points each into `points` (`3·count·sets` float32),
    /// `face` (`count·sets` int64) and `barycentric` (`3·count·sets` float64), in the
    /// CLI's order and with its values.
    #[allow(clippy::too_many_arguments)]
    fn sample(
        &self,
        py: Python<'_>,
        count: u64,
        sets: u32,
        seed: u32,
        method: &str,
        mut points: PyReadwriteArray1<'_, f32>,
        mut face: PyReadwriteArray1<'_, i64>,
        mut barycentric: PyReadwriteArray1<'_, f64>,
    ) -> PyResult<()> {
        let method = match method {
            "cp" => Method::Cp,
            "owen4" => Method::Owen,
            "exact" => Method::Exact,
            "random" => Method::Random,
            other => return Err(value_error(format!("internal: unknown method {other}"))),
        };
        if count > 1 << 32 {
            return Err(value_error(format!("count: {count} exceeds 2^32")));
        }
        let points = slice_mut(&mut points, "points")?;
        let face = slice_mut(&mut face, "face")?;
        let barycentric = slice_mut(&mut barycentric, "barycentric")?;
        let total = u128::from(count) * u128::from(sets);
        if total != face.len() as u128
            || points.len() as u128 != 3 * total
            || barycentric.len() as u128 != 3 * total
        {
            return Err(value_error("internal: output arrays of the wrong length"));
        }
        let mut table = vec![0u64; mesh::table_len(self.indices.len())];
        let m =
            trisample::Mesh::new(&self.positions, &self.indices, &mut table).map_err(mesh_error)?;
        let mut counts = vec![
            0u64;
            if method == Method::Exact {
                m.triangle_count()
            } else {
                0
            }
        ];
        // `count` points a set, at most 2^32: in usize on 64-bit targets; a 32-bit
        // target could not have allocated the outputs of more.
        let per_set = usize::try_from(count).map_err(|_| value_error("count: too large"))?;
        let (mut points, mut face, mut barycentric) = (points, face, barycentric);
        for set in 0..sets {
            let (p_set, p_rest) = points.split_at_mut(3 * per_set);
            let (f_set, f_rest) = face.split_at_mut(per_set);
            let (b_set, b_rest) = barycentric.split_at_mut(3 * per_set);
            (points, face, barycentric) = (p_rest, f_rest, b_rest);
            if method == Method::Exact {
                m.apportion(count, &mut counts).map_err(mesh_error)?;
                let shift = exact_shift(seed, set);
                let counts = &counts;
                let m = &m;
                // The CLI's `exact_points`: triangle by triangle, point k of the n_i at
                // (k + shift/2^64) / n_i.
                let mut it = counts.iter().enumerate().flat_map(move |(i, &c)| {
                    (0..c).map(move |k| {
                        #[allow(clippy::cast_possible_truncation)] // below 2^64
                        let s =
                            (((u128::from(k) << 64) | u128::from(shift)) / u128::from(c)) as u64;
                        m.sample_triangle(i, s)
                    })
                });
                for ((p, f), b) in p_set
                    .chunks_mut(3 * CHUNK)
                    .zip(f_set.chunks_mut(CHUNK))
                    .zip(b_set.chunks_mut(3 * CHUNK))
                {
                    let it = &mut it;
                    py.detach(move || {
                        for (((p, f), b), s) in p
                            .chunks_exact_mut(3)
                            .zip(f.iter_mut())
                            .zip(b.chunks_exact_mut(3))
                            .zip(it)
                        {
                            store(&s, p, f, b);
                        }
                    });
                    py.check_signals()?;
                }
                continue;
            }
            let mut samples = Samples::new(seed, set, method);
            let mut start = 0usize;
            for ((p, f), b) in p_set
                .chunks_mut(3 * CHUNK)
                .zip(f_set.chunks_mut(CHUNK))
                .zip(b_set.chunks_mut(3 * CHUNK))
            {
                let samples = &mut samples;
                let m = &m;
                let len = f.len();
                py.detach(move || {
                    for (k, ((p, f), b)) in p
                        .chunks_exact_mut(3)
                        .zip(f.iter_mut())
                        .zip(b.chunks_exact_mut(3))
                        .enumerate()
                    {
                        // start + k < count ≤ 2^32: the CLI's u32 index.
                        #[allow(clippy::cast_possible_truncation)]
                        let i = (start + k) as u32;
                        store(&m.sample(samples.next(i)), p, f, b);
                    }
                });
                py.check_signals()?;
                start += len;
            }
        }
        Ok(())
    }
}

/// Flat vertices and triangle indices.
type ObjArrays<'py> = (Bound<'py, PyArray1<f32>>, Bound<'py, PyArray1<u32>>);

/// An OBJ file's vertices (`3·V` float32) and triangles (`3·F` indices), as the CLI's
/// `mesh` command reads it: `tobj` with triangulation (polygons fanned into consecutive
/// triangles), line elements (`l`) not faces, the objects' positions concatenated in
/// file order. The file's bytes come from Python (`open(path, "rb")`, so that a missing
/// file or a directory is Python's own `OSError` with its `filename`); a file tobj
/// refuses is a `ValueError` whose message the Python side prefixes with the path. The
/// CLI's line-by-line diagnosis is not repeated here (`Mesh` checks the values).
#[pyfunction]
fn read_obj<'py>(py: Python<'py>, data: &[u8]) -> PyResult<ObjArrays<'py>> {
    let text = std::str::from_utf8(data).map_err(|_| value_error("is not UTF-8 text"))?;
    // Line elements are not faces: tobj would make triangles of those with three or
    // more vertices (the CLI blanks them, keeping the line numbers).
    let text: String = text
        .split_inclusive('\n')
        .map(|line| match line.split_whitespace().next() {
            Some("l") => "\n",
            _ => line,
        })
        .collect();
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ..tobj::LoadOptions::default()
    };
    let (models, _) = py
        .detach(|| {
            tobj::load_obj_buf(&mut text.as_bytes(), &options, |_| {
                Err(tobj::LoadError::OpenFileFailed)
            })
        })
        .map_err(|e| value_error(format!("is not a valid OBJ file ({e})")))?;
    let (mut positions, mut indices) = (Vec::new(), Vec::new());
    for m in &models {
        let base =
            u32::try_from(positions.len() / 3).map_err(|_| value_error("has too many vertices"))?;
        positions.extend_from_slice(&m.mesh.positions[..m.mesh.positions.len() / 3 * 3]);
        for &k in &m.mesh.indices[..m.mesh.indices.len() / 3 * 3] {
            indices.push(
                base.checked_add(k)
                    .ok_or_else(|| value_error("has too many vertices"))?,
            );
        }
    }
    Ok((
        PyArray1::from_vec(py, positions),
        PyArray1::from_vec(py, indices),
    ))
}

/// The native module.
#[pymodule]
fn _trisample(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(map_sample, m)?)?;
    m.add_function(wrap_pyfunction!(map_invert, m)?)?;
    m.add_function(wrap_pyfunction!(map_sample_f32, m)?)?;
    m.add_function(wrap_pyfunction!(map_invert_f32, m)?)?;
    m.add_function(wrap_pyfunction!(van_der_corput4, m)?)?;
    m.add_function(wrap_pyfunction!(sobol02, m)?)?;
    m.add_function(wrap_pyfunction!(pmj02, m)?)?;
    m.add_function(wrap_pyfunction!(read_obj, m)?)?;
    m.add_class::<NativeMesh>()?;
    m.add("CHUNK", CHUNK)?;
    Ok(())
}
