//! The golden vectors: fixed inputs run through every mapping and generator, one
//! [`Record`] per result.
//!
//! This is the ONE generator of the vectors. The host test (`tests/golden.rs` in the
//! library) includes this file as a module, writes the vectors to
//! `tests/golden/vectors.txt` and checks them against independent references; the
//! firmware demos and the wasm module call the same [`for_each_record`] through the
//! `no_std` crate `platforms/golden` (which includes this file too) on their own target,
//! and their output is compared with that file bit for bit. The file lives under
//! `tests/` so that the packaged crate's tests have it.
//!
//! Adding a mapping or a generator is one line in [`for_each_record`] (plus, in the
//! host test, the independent check of its family).
//!
//! A line is `name [inputs] -> [outputs]`, every value a 32-bit word in 8 lowercase hex
//! digits (64-bit values as two words, high first; `f32` as its bit pattern). This is
//! exactly what `defmt::println!("{=str} {=[?]:08x} -> {=[?]:08x}", ..)` prints through
//! `defmt-print`, so the text and the `defmt` firmware give the same lines.
//!
//! `no_std` code: only `core` is used (the including crate sets the attributes).

use core::fmt;
use trisample::basu_owen;
use trisample::generators::radical_inverse::{van_der_corput_base2, van_der_corput_base4};
use trisample::generators::random::{Pcg32, hash32, hash32_pair};
use trisample::generators::sobol::sobol02;
use trisample::mesh::{Mesh, MeshSample};
use trisample::spherical::SphericalTriangle;
use trisample::{Barycentric, Barycentric64};
use trisample::{low_distortion, square_root};

/// One golden result: a function name, its input words and its output words.
#[derive(Clone, Copy, Debug)]
pub struct Record<'a> {
    /// What was computed, e.g. `basu_owen::sample`.
    pub name: &'static str,
    /// The input words.
    pub input: &'a [u32],
    /// The output words.
    pub output: &'a [u32],
}

impl fmt::Display for Record<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name)?;
        f.write_str(" ")?;
        write_words(f, self.input)?;
        f.write_str(" -> ")?;
        write_words(f, self.output)
    }
}

fn write_words(f: &mut fmt::Formatter<'_>, words: &[u32]) -> fmt::Result {
    f.write_str("[")?;
    for (i, w) in words.iter().enumerate() {
        if i > 0 {
            f.write_str(", ")?;
        }
        write!(f, "{w:08x}")?;
    }
    f.write_str("]")
}

/// The 32-bit samples every `u32` mapping is run on: the ends, digit patterns, and the
/// first outputs of `Pcg32::new(42, 54)` (whose values are published).
pub const SAMPLES: [u32; 16] = [
    0x0000_0000,
    0xffff_ffff,
    0x8000_0000,
    0x0000_0001,
    0x5555_5555,
    0xaaaa_aaaa,
    0x1b1b_1b1b,
    0xe4e4_e4e4,
    0x0123_4567,
    0x89ab_cdef,
    0xa15c_02b7,
    0x7b47_f409,
    0xba1d_3330,
    0x83d2_f293,
    0xbfa4_784b,
    0xcbed_606e,
];

/// The `f32` samples of the float façade (exactly representable, plus the clamped
/// cases NaN, -1, 1, +inf).
pub const SAMPLES_F32: [f32; 10] = [
    0.0,
    0.5,
    0.25,
    0.1,
    0.999_999_94,
    0.333_333_34,
    f32::NAN,
    -1.0,
    1.0,
    f32::INFINITY,
];

/// How many outputs of each generator are recorded.
pub const SEQUENCE_LEN: usize = 8;

/// Calls `f` with every golden record, in file order.
pub fn for_each_record(f: &mut dyn FnMut(&Record<'_>)) {
    mapping(f, "basu_owen::sample", basu_owen::sample);
    inverse(f, "basu_owen::invert", basu_owen::sample, basu_owen::invert);
    mapping_64(f, "basu_owen::sample_64", basu_owen::sample_64);
    inverse_64(
        f,
        "basu_owen::invert_64",
        basu_owen::sample_64,
        basu_owen::invert_64,
    );
    mapping_f32(f, "basu_owen::sample_f32", basu_owen::sample_f32);
    inverse_f32(
        f,
        "basu_owen::invert_f32",
        basu_owen::sample_f32,
        basu_owen::invert_f32,
    );
    mapping_2d(f, "square_root::sample", square_root::sample);
    inverse_2d(
        f,
        "square_root::invert",
        square_root::sample,
        square_root::invert,
    );
    mapping_2d(f, "low_distortion::sample", low_distortion::sample);
    inverse_2d(
        f,
        "low_distortion::invert",
        low_distortion::sample,
        low_distortion::invert,
    );
    index_map(f, "radical_inverse::van_der_corput_base2", |i| {
        [van_der_corput_base2(i)]
    });
    index_map(f, "radical_inverse::van_der_corput_base4", |i| {
        [van_der_corput_base4(i)]
    });
    index_map(f, "sobol::sobol02", sobol02);
    sequence(f, "random::Pcg32::new", &[42, 0, 54, 0], Pcg32::new(42, 54));
    sequence(f, "random::Pcg32::from_seed", &[7, 0], Pcg32::from_seed(7));
    word_map(f, "random::hash32", hash32);
    word_map(f, "random::hash32_pair", |u| hash32_pair(u, !u));
    spherical(f);
    meshes(f);
}

/// Spherical triangles, one of each construction: the octant and a generic triangle
/// (Arvo's map), a tiny one (the planar fallback), the near-hemisphere fuzz finding of
/// issue 16 (Arvo's map in its ill-conditioned range) and one within `2^-26` of a
/// hemisphere (the hemisphere fallback). Vertices as given (not unit length).
pub const SPHERICAL_TRIANGLES: [[[f32; 3]; 3]; 5] = [
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    [[0.2, 0.3, 0.9], [0.8, -0.1, 0.4], [-0.3, 0.7, 0.5]],
    [[1.0, 0.0, 0.0], [1.0, 0.000_1, 0.0], [1.0, 0.0, 0.000_1]],
    [
        [33.0, 112.0, -4.0],
        [-78.0, 48.0, 72.0],
        [73.0, -73.0, -73.0],
    ],
    [
        [1.0, 0.0, 1e-9],
        [-0.5, 0.866_025_4, 1e-9],
        [-0.5, -0.866_025_4, 1e-9],
    ],
];

/// The `[u0, u1]` samples of the spherical records.
pub const SPHERICAL_SAMPLES: [[f32; 2]; 4] =
    [[0.0, 0.0], [0.5, 0.5], [0.25, 0.75], [0.999_999_9, 0.1]];

/// The names of one set of spherical records: `solid_angle`, `sample`, `invert`,
/// `sample_basu_owen`.
type SphericalNames = [&'static str; 4];

/// The `f64` path's records ([`SphericalTriangle::new_precise`]), bit-identical to the
/// lines before the `f32` fast path (issue 24).
pub const SPHERICAL_PRECISE: SphericalNames = [
    "spherical::solid_angle",
    "spherical::sample",
    "spherical::invert",
    "spherical::sample_basu_owen",
];

/// The `f32` fast path's records ([`SphericalTriangle::new`]), for the triangles that
/// take it.
pub const SPHERICAL_FAST: SphericalNames = [
    "spherical::fast::solid_angle",
    "spherical::fast::sample",
    "spherical::fast::invert",
    "spherical::fast::sample_basu_owen",
];

/// `spherical::solid_angle`, `sample`, `sample_basu_owen` and `invert` (of the sampled
/// directions) on [`SPHERICAL_TRIANGLES`] through `new_precise` (the `f64` path), each
/// triangle followed by the same records through `new` under the `spherical::fast::`
/// names when `new` takes the `f32` fast path; inputs are the 9 vertex words first.
fn spherical(f: &mut dyn FnMut(&Record<'_>)) {
    for v in SPHERICAL_TRIANGLES {
        let v = [v[0], v[1], v[2]];
        if let Ok(t) = SphericalTriangle::new_precise(v) {
            spherical_records(f, SPHERICAL_PRECISE, &v, &t);
        }
        if let Ok(t) = SphericalTriangle::new(v)
            && t.uses_f32_fast_path()
        {
            spherical_records(f, SPHERICAL_FAST, &v, &t);
        }
    }
}

fn spherical_records(
    f: &mut dyn FnMut(&Record<'_>),
    [solid_angle, sample, invert, sample_basu_owen]: SphericalNames,
    v: &[[f32; 3]; 3],
    t: &SphericalTriangle,
) {
    let mut input = [0u32; 12];
    for (slot, x) in input.iter_mut().zip(v.iter().flatten()) {
        *slot = x.to_bits();
    }
    f(&Record {
        name: solid_angle,
        input: &input[..9],
        output: &[t.solid_angle().to_bits()],
    });
    for u in SPHERICAL_SAMPLES {
        input[9] = u[0].to_bits();
        input[10] = u[1].to_bits();
        let w = t.sample_f32(u);
        f(&Record {
            name: sample,
            input: &input[..11],
            output: &w.map(f32::to_bits),
        });
        input[9..12].copy_from_slice(&w.map(f32::to_bits));
        f(&Record {
            name: invert,
            input: &input[..12],
            output: &t.invert_f32(w).map(f32::to_bits),
        });
    }
    for u in [0, 0x8000_0000, 0x1234_5678, u32::MAX] {
        input[9] = u;
        f(&Record {
            name: sample_basu_owen,
            input: &input[..10],
            output: &t.sample_basu_owen(u).map(f32::to_bits),
        });
    }
}

/// The golden mesh with `f32` positions: tilted, uneven triangles (irrational areas, so
/// `sqrt` and the prefix sums are exercised) and one of zero area (index 4).
pub const MESH_POSITIONS: [[f32; 3]; 7] = [
    [0.0, 0.0, 0.0],
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [0.3, 0.7, 2.5],
    [-1.25, 0.5, 0.125],
    [3.0, -2.0, 1.1],
];

/// The golden mesh with `i32` positions (a different shape, in 16.16-like units).
pub const MESH_POSITIONS_I32: [[i32; 3]; 7] = [
    [0, 0, 0],
    [65_536, 0, 0],
    [0, 65_536, 0],
    [0, 0, 65_536],
    [-20_000, 45_875, 163_840],
    [-81_920, 32_768, 8_192],
    [196_608, -131_072, 72_090],
];

/// The golden mesh's triangles (shared by both position sets).
pub const MESH_INDICES: [[u32; 3]; 7] = [
    [0, 1, 2],
    [0, 1, 3],
    [1, 2, 3],
    [3, 4, 5],
    [0, 0, 4],
    [2, 5, 6],
    [4, 5, 6],
];

/// The point counts the apportionment is recorded for.
pub const MESH_COUNTS: [u32; 6] = [1, 7, 100, 1000, 1024, 65_536];

fn mesh_sample_words<const N: usize>(s: &MeshSample<[u32; N]>) -> [u32; 10] {
    let b = bary64_words(s.barycentric);
    let mut out = [0u32; 10];
    out[0] = s.triangle as u32;
    for (o, w) in out.iter_mut().skip(1).zip(b.iter().chain(s.point.iter())) {
        *o = *w;
    }
    out
}

/// `mesh::Mesh::new` (the table), `sample` at [`samples_64`] and `apportion` at
/// [`MESH_COUNTS`], on both golden meshes. A mesh line's output is the triangle, the
/// six words of the 64-bit barycentrics and the point (`f32` bits or `i32` as `u32`).
fn meshes(f: &mut dyn FnMut(&Record<'_>)) {
    let mut table = [0u64; MESH_INDICES.len()];
    if let Ok(m) = Mesh::new(&MESH_POSITIONS, &MESH_INDICES, &mut table) {
        mesh_records(
            f,
            ["mesh::table", "mesh::sample", "mesh::apportion"],
            &m,
            |p| p.map(f32::to_bits),
        );
    }
    let mut table = [0u64; MESH_INDICES.len()];
    if let Ok(m) = Mesh::new(&MESH_POSITIONS_I32, &MESH_INDICES, &mut table) {
        mesh_records(
            f,
            ["mesh::table_i32", "mesh::sample_i32", "mesh::apportion_i32"],
            &m,
            |p| p.map(|x| x as u32),
        );
    }
}

fn mesh_records<V: trisample::mesh::Vertex>(
    f: &mut dyn FnMut(&Record<'_>),
    names: [&'static str; 3],
    m: &Mesh<'_, V>,
    words: fn(V) -> [u32; 3],
) {
    let mut out = [0u32; 2 * MESH_INDICES.len() + 2];
    let area = split(m.total_area().to_bits());
    out[0] = area[0];
    out[1] = area[1];
    for (o, &e) in out[2..].chunks_mut(2).zip(m.table()) {
        o.copy_from_slice(&split(e));
    }
    f(&Record {
        name: names[0],
        input: &[MESH_INDICES.len() as u32],
        output: &out,
    });
    for u in samples_64().chain([0, u64::MAX, 1 << 63]) {
        let s = m.sample(u);
        let s = MeshSample {
            triangle: s.triangle,
            barycentric: s.barycentric,
            point: words(s.point),
        };
        f(&Record {
            name: names[1],
            input: &split(u),
            output: &mesh_sample_words(&s),
        });
    }
    for n in MESH_COUNTS {
        let mut counts = [0u64; MESH_INDICES.len()];
        if m.apportion(n.into(), &mut counts).is_ok() {
            f(&Record {
                name: names[2],
                input: &[n],
                output: &counts.map(|c| c as u32),
            });
        }
    }
}

/// Writes every record as a line (`record\n`) to `w`.
///
/// # Errors
/// When `w` fails.
pub fn write_lines(w: &mut dyn fmt::Write) -> fmt::Result {
    let mut result = Ok(());
    for_each_record(&mut |r| {
        if result.is_ok() {
            result = writeln!(w, "{r}");
        }
    });
    result
}

fn bary_words(b: Barycentric) -> [u32; 3] {
    b.to_bits()
}

fn split(x: u64) -> [u32; 2] {
    [(x >> 32) as u32, x as u32]
}

fn bary64_words(b: Barycentric64) -> [u32; 6] {
    let [b0, b1, b2] = b.to_bits().map(split);
    [b0[0], b0[1], b1[0], b1[1], b2[0], b2[1]]
}

/// 64-bit samples: each 32-bit sample in the high half, a scrambled copy below.
fn samples_64() -> impl Iterator<Item = u64> {
    SAMPLES
        .iter()
        .map(|&u| (u64::from(u) << 32) | u64::from(hash32(u)))
}

fn mapping(f: &mut dyn FnMut(&Record<'_>), name: &'static str, map: fn(u32) -> Barycentric) {
    for &u in &SAMPLES {
        f(&Record {
            name,
            input: &[u],
            output: &bary_words(map(u)),
        });
    }
}

/// The inverse at every forward image of [`SAMPLES`] (a round trip), then at points
/// that are no centroid: raw words from `Pcg32::new(1, 1)` halved so that they lie in
/// the triangle.
fn inverse(
    f: &mut dyn FnMut(&Record<'_>),
    name: &'static str,
    forward: fn(u32) -> Barycentric,
    inverse: fn(Barycentric) -> u32,
) {
    let mut emit = |b: Barycentric| {
        f(&Record {
            name,
            input: &bary_words(b),
            output: &[inverse(b)],
        });
    };
    for &u in &SAMPLES {
        emit(forward(u));
    }
    let mut rng = Pcg32::new(1, 1);
    for _ in 0..SAMPLES.len() {
        let b0 = rng.next_u32() >> 1;
        let b1 = rng.next_u32() >> 1;
        if let Some(b) = Barycentric::from_bits(b0, b1, b0.wrapping_add(b1).wrapping_neg()) {
            emit(b);
        }
    }
}

/// 2-D samples: [`SAMPLES`] paired with a permutation of themselves (no pair equal).
fn samples_2d() -> impl Iterator<Item = [u32; 2]> {
    (0..SAMPLES.len()).map(|i| {
        let j = (7 * i + 3) % SAMPLES.len();
        [
            SAMPLES.get(i).copied().unwrap_or(0),
            SAMPLES.get(j).copied().unwrap_or(0),
        ]
    })
}

fn mapping_2d(
    f: &mut dyn FnMut(&Record<'_>),
    name: &'static str,
    map: fn([u32; 2]) -> Barycentric,
) {
    for u in samples_2d() {
        f(&Record {
            name,
            input: &u,
            output: &bary_words(map(u)),
        });
    }
}

/// The inverse of a 2-D mapping at the forward images of the 2-D samples.
fn inverse_2d(
    f: &mut dyn FnMut(&Record<'_>),
    name: &'static str,
    forward: fn([u32; 2]) -> Barycentric,
    inverse: fn(Barycentric) -> [u32; 2],
) {
    for u in samples_2d() {
        let b = forward(u);
        f(&Record {
            name,
            input: &bary_words(b),
            output: &inverse(b),
        });
    }
}

/// An index-to-sample map (a sequence's point `i`) at indices `0..8` and at [`SAMPLES`].
fn index_map<const N: usize>(
    f: &mut dyn FnMut(&Record<'_>),
    name: &'static str,
    map: impl Fn(u32) -> [u32; N],
) {
    for i in (0..8).chain(SAMPLES) {
        f(&Record {
            name,
            input: &[i],
            output: &map(i),
        });
    }
}

fn mapping_64(f: &mut dyn FnMut(&Record<'_>), name: &'static str, map: fn(u64) -> Barycentric64) {
    for u in samples_64() {
        f(&Record {
            name,
            input: &split(u),
            output: &bary64_words(map(u)),
        });
    }
}

fn inverse_64(
    f: &mut dyn FnMut(&Record<'_>),
    name: &'static str,
    forward: fn(u64) -> Barycentric64,
    inverse: fn(Barycentric64) -> u64,
) {
    for u in samples_64() {
        let b = forward(u);
        f(&Record {
            name,
            input: &bary64_words(b),
            output: &split(inverse(b)),
        });
    }
}

fn mapping_f32(f: &mut dyn FnMut(&Record<'_>), name: &'static str, map: fn(f32) -> [f32; 3]) {
    for &u in &SAMPLES_F32 {
        f(&Record {
            name,
            input: &[u.to_bits()],
            output: &map(u).map(f32::to_bits),
        });
    }
}

/// The `f32` inverse at the forward images of [`SAMPLES_F32`] (`b0`, `b1` in, the
/// sample out).
fn inverse_f32(
    f: &mut dyn FnMut(&Record<'_>),
    name: &'static str,
    forward: fn(f32) -> [f32; 3],
    inverse: fn([f32; 3]) -> f32,
) {
    for &u in &SAMPLES_F32 {
        let [b0, b1, _] = forward(u);
        f(&Record {
            name,
            input: &[b0.to_bits(), b1.to_bits()],
            // b2 does not enter the inverse: the record keeps its two inputs.
            output: &[inverse([b0, b1, 1.0 - b0 - b1]).to_bits()],
        });
    }
}

/// The first [`SEQUENCE_LEN`] outputs of a generator; `seed` names its parameters
/// (64-bit ones as two words, low first).
fn sequence(
    f: &mut dyn FnMut(&Record<'_>),
    name: &'static str,
    seed: &[u32],
    generator: impl Iterator<Item = u32>,
) {
    let mut out = [0u32; SEQUENCE_LEN];
    for (slot, value) in out.iter_mut().zip(generator) {
        *slot = value;
    }
    f(&Record {
        name,
        input: seed,
        output: &out,
    });
}

fn word_map(f: &mut dyn FnMut(&Record<'_>), name: &'static str, map: impl Fn(u32) -> u32) {
    for &u in &SAMPLES {
        f(&Record {
            name,
            input: &[u],
            output: &[map(u)],
        });
    }
}

/// A [`fmt::Write`] sink that compares everything written to it with an expected text
/// (the golden file embedded in a firmware image), so a target can tell pass or fail
/// on its own.
#[derive(Debug)]
pub struct Compare<'a> {
    rest: &'a str,
    mismatch: bool,
    lines: u32,
}

impl<'a> Compare<'a> {
    /// A comparer against `expected`.
    #[must_use]
    pub const fn new(expected: &'a str) -> Self {
        Self {
            rest: expected,
            mismatch: false,
            lines: 0,
        }
    }

    /// `true` when everything written so far equals the whole expected text.
    #[must_use]
    pub fn matches(&self) -> bool {
        !self.mismatch && self.rest.is_empty()
    }

    /// The number of lines that matched before the first difference.
    #[must_use]
    pub const fn matching_lines(&self) -> u32 {
        self.lines
    }
}

impl fmt::Write for Compare<'_> {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        if self.mismatch {
            return Ok(());
        }
        match self.rest.strip_prefix(s) {
            Some(rest) => {
                self.rest = rest;
                self.lines += s.matches('\n').count() as u32;
            }
            None => self.mismatch = true,
        }
        Ok(())
    }
}
