//! What the fuzz targets feed the library: one enum per target, one variant per public
//! entry point, each variant running that entry point's contract check from
//! `tests/invariants/` (the same checks the property tests run).
//!
//! Inputs are raw bit patterns and lengths, so libFuzzer reaches NaN, infinities,
//! subnormals, the edges and corners of the triangle and mismatched slices on its own.
//! To cover a new entry point, add a variant and its arm to the enum of its kind.

use arbitrary::Arbitrary;
use trisample::generators::scramble::Randomization;

#[path = "../../tests/invariants/mod.rs"]
pub mod invariants;

use invariants::{
    area, barycentric, basu_owen, bits, generators, low_distortion, mesh, sample_format, sequences,
    spherical, square_root, vertices,
};

/// Integer entry points: samples, points (from any two words) and raw triples.
#[derive(Arbitrary, Debug)]
pub enum FixedPoint {
    BarycentricConstructors(u32, u32, u32),
    Barycentric64Constructors(u64, u64, u64),
    SampleToF32(u32),
    SampleToF32Monotone(u32, u32),
    BasuOwenSample(u32),
    BasuOwenSample64(u64),
    BasuOwenInvert(u32, u32),
    BasuOwenInvert64(u64, u64),
    UniformSample(u32, u32),
    UniformInvert(u32, u32),
    LowDistortionSample(u32, u32),
    LowDistortionInvert(u32, u32),
    BitPermutations(u64),
}

impl FixedPoint {
    pub fn check(&self) {
        match *self {
            Self::BarycentricConstructors(a, b, c) => {
                barycentric::constructors(a, b, c);
                barycentric::constructors(a, b, a.wrapping_add(b).wrapping_neg());
            }
            Self::Barycentric64Constructors(a, b, c) => {
                barycentric::constructors_64(a, b, c);
                barycentric::constructors_64(a, b, a.wrapping_add(b).wrapping_neg());
            }
            Self::SampleToF32(u) => sample_format::to_f32(u),
            Self::SampleToF32Monotone(a, b) => sample_format::to_f32_monotone(a, b),
            Self::BasuOwenSample(u) => basu_owen::sample(u),
            Self::BasuOwenSample64(u) => basu_owen::sample_64(u),
            Self::BasuOwenInvert(x, y) => basu_owen::invert(x, y),
            Self::BasuOwenInvert64(x, y) => basu_owen::invert_64(x, y),
            Self::UniformSample(a, b) => square_root::sample(a, b),
            Self::UniformInvert(x, y) => square_root::invert(x, y),
            Self::LowDistortionSample(a, b) => low_distortion::sample(a, b),
            Self::LowDistortionInvert(x, y) => low_distortion::invert(x, y),
            Self::BitPermutations(x) => bits::permutations(x),
        }
    }
}

/// `f32` / `f64` entry points, every argument an arbitrary bit pattern (NaN, ±∞,
/// subnormals, negative zero).
#[derive(Arbitrary, Debug)]
pub enum Float {
    SampleFromF32(u32),
    SampleFromF32Monotone(u32, u32),
    SampleFromF64(u64),
    BasuOwenSampleF32(u32),
    BasuOwenSample64F64(u64),
    BasuOwenBarycentricFromF32(u32, u32),
    BasuOwenInvertF32(u32, u32),
    UniformSampleF32(u32, u32),
    UniformInvertF32([u32; 3]),
    LowDistortionSampleF32(u32, u32),
    LowDistortionInvertF32([u32; 3]),
}

impl Float {
    pub fn check(&self) {
        match *self {
            Self::SampleFromF32(bits) => sample_format::from_f32(bits),
            Self::SampleFromF32Monotone(a, b) => sample_format::from_f32_monotone(a, b),
            Self::SampleFromF64(bits) => sample_format::from_f64(bits),
            Self::BasuOwenSampleF32(bits) => basu_owen::sample_f32(bits),
            Self::BasuOwenSample64F64(bits) => basu_owen::sample_64_f64(bits),
            Self::BasuOwenBarycentricFromF32(a, b) => {
                basu_owen::barycentric_from_f32(a, b);
            }
            Self::BasuOwenInvertF32(a, b) => basu_owen::invert_f32(a, b),
            Self::UniformSampleF32(a, b) => square_root::sample_f32(a, b),
            Self::UniformInvertF32(b) => square_root::invert_f32(b),
            Self::LowDistortionSampleF32(a, b) => low_distortion::sample_f32(a, b),
            Self::LowDistortionInvertF32(b) => low_distortion::invert_f32(b),
        }
    }
}

/// Points of real triangles: any barycentrics on any vertices (extreme, coincident,
/// collinear, NaN and infinite ones included), in 2-D and 3-D.
#[derive(Arbitrary, Debug)]
pub enum Triangles {
    Point2(u32, u32, [[i32; 2]; 3]),
    Point3(u32, u32, [[i32; 3]; 3]),
    /// The same vertex three times: a triangle collapsed to a point.
    PointCollapsed(u32, u32, [i32; 2]),
    PointF32_2([u32; 3], [[u32; 2]; 3]),
    PointF32_3([u32; 3], [[u32; 3]; 3]),
    PointF32Collapsed([u32; 3], [u32; 2]),
    /// `Triangle` (world space) through every mapping, and its inverse.
    World([[u32; 3]; 3], u32, [u32; 2], [u32; 3]),
}

impl Triangles {
    pub fn check(&self) {
        match *self {
            Self::Point2(x, y, t) => vertices::point_fixed(x, y, t),
            Self::Point3(x, y, t) => vertices::point_fixed(x, y, t),
            Self::PointCollapsed(x, y, v) => vertices::point_fixed(x, y, [v; 3]),
            Self::PointF32_2(b, t) => vertices::point_f32(b, t),
            Self::PointF32_3(b, t) => vertices::point_f32(b, t),
            Self::PointF32Collapsed(b, v) => vertices::point_f32(b, [v; 3]),
            Self::World(v, u, pair, p) => vertices::world_triangle(v, u, pair, p),
        }
    }
}

/// Slice forms: any input, an output of any length up to 255 (mostly not the input's).
#[derive(Arbitrary, Debug)]
pub enum Slices {
    BasuOwenSample(Vec<u32>, u8),
    BasuOwenSampleF32(Vec<u32>, u8),
    BasuOwenInvert(Vec<(u32, u32)>, u8),
    BasuOwen64(Vec<u64>, u8),
    Uniform(Vec<(u32, u32)>, u8),
    LowDistortion(Vec<(u32, u32)>, u8),
    Vertices(Vec<(u32, u32)>, u8, [[i32; 2]; 3], [[u32; 2]; 3]),
}

impl Slices {
    pub fn check(&self) {
        match self {
            Self::BasuOwenSample(input, len) => basu_owen::sample_slice(input, (*len).into()),
            Self::BasuOwenSampleF32(input, len) => {
                basu_owen::sample_f32_slice(input, (*len).into());
            }
            Self::BasuOwenInvert(input, len) => basu_owen::invert_slice(input, (*len).into()),
            Self::BasuOwen64(input, len) => basu_owen::slices_64(input, (*len).into()),
            Self::Uniform(input, len) => square_root::slices(input, (*len).into()),
            Self::LowDistortion(input, len) => low_distortion::slices(input, (*len).into()),
            Self::Vertices(input, len, t, f) => vertices::slices(input, (*len).into(), *t, *f),
        }
    }
}

/// A randomization with an arbitrary parameter.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum AnyRandomization {
    None,
    CranleyPatterson(u32),
    Xor(u32),
    Owen2(u32),
    Owen4(u32),
}

impl From<AnyRandomization> for Randomization {
    fn from(r: AnyRandomization) -> Self {
        match r {
            AnyRandomization::None => Self::None,
            AnyRandomization::CranleyPatterson(p) => Self::CranleyPatterson(p),
            AnyRandomization::Xor(p) => Self::Xor(p),
            AnyRandomization::Owen2(p) => Self::Owen2(p),
            AnyRandomization::Owen4(p) => Self::Owen4(p),
        }
    }
}

/// Generators with arbitrary seeds, streams, counts and indices.
#[derive(Arbitrary, Debug)]
pub enum Generators {
    Pcg32 {
        seed: u64,
        stream: u64,
        bounds: Vec<u32>,
    },
    Hash32(u32, u32, u32),
    RadicalInverses(u32),
    Scrambles {
        u: u32,
        other: u32,
        shared: u32,
        seed: u32,
    },
    Sobol(u32),
    SobolNet(u32, u32, AnyRandomization),
    Sequences {
        randomization: AnyRandomization,
        start: u32,
        len: u8,
        indices: Vec<u32>,
        out_len: u8,
    },
    Stratified1d(u32, u32, u8),
    Stratified2d(u32, u32, u32, u8, u8),
    RandomStreams(u32, u8),
    ToroidalD2([u32; 2], [u32; 2]),
    CollectHeapless(Vec<u32>),
    BlueNoise(u32, u32, u32, u32, u8),
    RotatedLattice(u32),
    /// `IteratorExt::fill` / `collect_heapless` (the shape every generator shares).
    Shape(u32, u8, u8),
}

impl Generators {
    pub fn check(&self) {
        match self {
            Self::Pcg32 {
                seed,
                stream,
                bounds,
            } => generators::pcg32(*seed, *stream, bounds),
            &Self::Hash32(x, other, b) => generators::hash(x, other, b),
            &Self::RadicalInverses(i) => sequences::radical_inverses(i),
            &Self::Scrambles {
                u,
                other,
                shared,
                seed,
            } => sequences::scrambles(u, other, shared, seed),
            &Self::Sobol(i) => sequences::sobol(i),
            &Self::SobolNet(block, m, r) => sequences::sobol_net(block, m, r.into()),
            Self::Sequences {
                randomization,
                start,
                len,
                indices,
                out_len,
            } => sequences::sequences(
                (*randomization).into(),
                *start,
                (*len).into(),
                indices,
                (*out_len).into(),
            ),
            &Self::Stratified1d(seed, count, take) => generators::stratified_1d(seed, count, take),
            &Self::Stratified2d(seed, nx, ny, take, out_len) => {
                generators::stratified_2d(seed, nx, ny, take, out_len)
            }
            &Self::RandomStreams(seed, len) => generators::random_streams(seed, len),
            &Self::ToroidalD2(a, b) => generators::toroidal(a, b),
            Self::CollectHeapless(items) => generators::collect(items),
            &Self::BlueNoise(x, y, dim, seed, len) => generators::blue_noise(x, y, dim, seed, len),
            &Self::RotatedLattice(count) => generators::lattice(count),
            &Self::Shape(seed, count, out_len) => generators::generator_shape(seed, count, out_len),
        }
    }
}

/// pmj02 / pmj02bn with any seed, any length below 1025 and any scratch size (a target
/// of its own: one input costs up to a few milliseconds).
#[derive(Arbitrary, Debug)]
pub struct Pmj {
    pub blue_noise: bool,
    pub seed: u32,
    pub len: u16,
    pub scratch_len: u32,
}

impl Pmj {
    pub fn check(&self) {
        generators::pmj(self.blue_noise, self.seed, self.len, self.scratch_len);
    }
}

/// Spherical triangles from arbitrary directions (NaN, ±∞, zero, subnormal, antipodal
/// and coincident vertices), with arbitrary samples and query directions.
#[derive(Arbitrary, Debug)]
pub enum Spherical {
    Triangle([[u32; 3]; 3], [u32; 2], u32, [u32; 3]),
    /// Vertices from small integers: mostly proper triangles, exact axes and antipodes.
    SmallIntegers([[i8; 3]; 3], [u32; 2], u32, [u32; 3]),
    Slices([[i8; 3]; 3], Vec<u32>, u8),
}

impl Spherical {
    pub fn check(&self) {
        let bits = |v: [[i8; 3]; 3]| v.map(|p| p.map(|x| f32::from(x).to_bits()));
        match self {
            &Self::Triangle(v, u, s, w) => spherical::triangle(v, u, s, w),
            &Self::SmallIntegers(v, u, s, w) => spherical::triangle(bits(v), u, s, w),
            Self::Slices(v, samples, len) => spherical::slices(bits(*v), samples, (*len).into()),
        }
    }
}

/// Meshes from arbitrary positions (f32 bit patterns, small integers, i32), indices
/// (in and out of range), table lengths, samples and point counts.
#[derive(Arbitrary, Debug)]
pub enum Mesh {
    F32Bits {
        positions: Vec<[u32; 3]>,
        indices: Vec<[u32; 3]>,
        table_slack: i8,
        samples: Vec<u64>,
        n: u8,
    },
    /// Small-integer positions and indices taken modulo the position count plus one:
    /// mostly valid meshes, with degenerate triangles and the odd bad index.
    SmallIntegers {
        positions: Vec<[i8; 3]>,
        indices: Vec<[u8; 3]>,
        samples: Vec<u64>,
        n: u16,
    },
    I32 {
        positions: Vec<[i32; 3]>,
        indices: Vec<[u8; 3]>,
        samples: Vec<u64>,
        n: u8,
    },
}

impl Mesh {
    pub fn check(&self) {
        // Keep one input cheap: the checks are linear in the triangles and in `n`.
        let cap = |v: &[u64]| v.iter().take(16).copied().collect::<Vec<_>>();
        match self {
            Self::F32Bits {
                positions,
                indices,
                table_slack,
                samples,
                n,
            } => {
                let indices = &indices[..indices.len().min(64)];
                let len = indices.len().saturating_add_signed((*table_slack).into());
                mesh::f32_mesh(positions, indices, len, &cap(samples), (*n).into());
            }
            Self::SmallIntegers {
                positions,
                indices,
                samples,
                n,
            } => {
                let m = positions.len() as u32 + 1;
                let idx: Vec<[u32; 3]> = indices
                    .iter()
                    .take(64)
                    .map(|t| t.map(|k| u32::from(k) % m))
                    .collect();
                let f: Vec<[u32; 3]> = positions
                    .iter()
                    .map(|p| p.map(|x| f32::from(x).to_bits()))
                    .collect();
                let n = n % 2048;
                mesh::f32_mesh(&f, &idx, idx.len(), &cap(samples), n);
                let i: Vec<[i32; 3]> = positions.iter().map(|p| p.map(i32::from)).collect();
                mesh::i32_mesh(&i, &idx, idx.len(), &cap(samples), n);
            }
            Self::I32 {
                positions,
                indices,
                samples,
                n,
            } => {
                let m = positions.len() as u32 + 1;
                let idx: Vec<[u32; 3]> = indices
                    .iter()
                    .take(64)
                    .map(|t| t.map(|k| u32::from(k) % m))
                    .collect();
                mesh::i32_mesh(positions, &idx, idx.len(), &cap(samples), (*n).into());
            }
        }
    }
}

/// World-space areas against exact rationals (issue 20): raw vertices, and thin ones
/// (the third vertex on the line through the first two, moved off it by a relative
/// `2^-e` of the base, `e` up to 40), where the old Gram form cancelled.
#[derive(Arbitrary, Debug)]
pub enum Area {
    F32([[u32; 3]; 3]),
    ThinF32([[u32; 3]; 2], u16, u8, [i8; 3]),
    I32([[i32; 3]; 3]),
    ThinI32([[i32; 3]; 2], u16, [i8; 3]),
}

impl Area {
    #[allow(clippy::cast_possible_truncation)]
    pub fn check(&self) {
        match *self {
            Self::F32(v) => area::check_f32_any(v.map(|p| p.map(f32::from_bits))),
            Self::ThinF32([a, b], along, e, off) => {
                let [a, b] = [a, b].map(|p| p.map(|x| f64::from(f32::from_bits(x))));
                let t = f64::from(along) / 65536.0;
                let base = (0..3).map(|i| (b[i] - a[i]).powi(2)).sum::<f64>().sqrt();
                let h = base * 2f64.powi(-i32::from(e % 41));
                let c: [f64; 3] = core::array::from_fn(|i| {
                    a[i] + t * (b[i] - a[i]) + h * f64::from(off[i]) / 128.0
                });
                let v = [a, b, c].map(|p| p.map(|x| x as f32));
                area::check_f32_any(v);
            }
            Self::I32(v) => area::check_i32(v),
            Self::ThinI32([a, b], along, off) => {
                let t = f64::from(along) / 65536.0;
                let c: [i32; 3] = core::array::from_fn(|i| {
                    let x = f64::from(a[i]) + t * (f64::from(b[i]) - f64::from(a[i]));
                    (x as i64 + i64::from(off[i] % 4)).clamp(i32::MIN.into(), i32::MAX.into())
                        as i32
                });
                area::check_i32([a, b, c]);
            }
        }
    }
}
