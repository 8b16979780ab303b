//! What the report compares: the library's mappings (samples → triangle) and
//! generators (point sets and their randomizations), one table line each.
//!
//! Nothing here re-implements a mapping or a generator: every entry calls
//! `trisample`. A piece the library does not have yet is simply not in the tables
//! (`docs/report.md`, "Limits of this report", lists what was left out), so a new piece
//! is one line to add.

use trisample::Barycentric;
use trisample::generators::IteratorExt as _;
use trisample::generators::blue_noise::{blue_noise_offset, white_noise_offset};
use trisample::generators::pmj::{self, Variant};
use trisample::generators::radical_inverse::{VanDerCorput2, VanDerCorput4};
use trisample::generators::random::{Pcg32, hash32_pair};
use trisample::generators::scramble::Randomization;
use trisample::generators::sobol::Sobol02;
use trisample::generators::{Sequence, stratified};
use trisample::spherical::SphericalTriangle;
use trisample::{basu_owen, low_distortion, sample_to_f32, square_root};

/// Which randomization of a point set to draw: `seed` tells independent replicates
/// apart; `pixel` is where a per-pixel table (the blue-noise tile) is read.
#[derive(Clone, Copy, Debug)]
pub struct Rand {
    pub seed: u64,
    pub pixel: [u32; 2],
}

impl Rand {
    /// Replicate `index` of an experiment named `salt`, at a pixel scattered by a hash
    /// (so table-driven randomizations see many different table entries).
    pub fn replicate(salt: u32, index: u32) -> Self {
        let h = hash32_pair(salt, index);
        Self {
            seed: (u64::from(salt) << 32) | u64::from(index),
            pixel: [h & 0xffff, h >> 16],
        }
    }

    /// A 32-bit seed for the scrambles and offsets.
    pub fn seed32(self) -> u32 {
        hash32_pair(self.seed as u32, (self.seed >> 32) as u32)
    }

    /// A PCG32 stream private to this randomization.
    pub fn rng(self) -> Pcg32 {
        Pcg32::new(
            self.seed,
            u64::from(self.pixel[0]) << 32 | u64::from(self.pixel[1]),
        )
    }
}

/// A generator: fills `out` with `n` samples of the set selected by `Rand`.
#[derive(Clone, Copy)]
pub enum Gen {
    /// 1-D samples (for the Basu–Owen mappings).
    One(fn(Rand, usize, &mut Vec<u32>)),
    /// 2-D samples (for square-to-triangle mappings).
    Two(fn(Rand, usize, &mut Vec<[u32; 2]>)),
}

pub struct Generator {
    /// Short name used in tables and file names.
    pub name: &'static str,
    /// What it is, for the README and the report.
    pub about: &'static str,
    pub gen_fn: Gen,
    /// Whether different seeds give different sets. Fixed sets (plain van der Corput, a
    /// grid) appear in the figures but not in the studies over randomizations.
    pub randomized: bool,
    /// Whether it takes part in the studies over randomizations (convergence,
    /// discrepancy, spherical). The blue-noise offsets do not: the tile holds 4,096
    /// 12-bit ranks, so for `N >= 4^6` the offset no longer moves points inside their
    /// cells and every replicate is the same set; they are a per-pixel device, used in
    /// the render (at most 256 samples, where 4 of their bits still randomize).
    pub studies: bool,
}

/// A mapping from samples to the reference triangle `A = (1,0)`, `B = (0,1)`, `C = (0,0)`.
#[derive(Clone, Copy)]
pub enum Map {
    One(fn(u32) -> Barycentric),
    Two(fn([u32; 2]) -> Barycentric),
}

pub struct Mapping {
    pub name: &'static str,
    pub about: &'static str,
    pub map: Map,
}

// ---------------------------------------------------------------------------------
// The tables. One line per library piece.
// ---------------------------------------------------------------------------------

pub const MAPPINGS: &[Mapping] = &[
    Mapping {
        name: "traditional",
        about: "trisample::square_root::sample (the seed's sqrt map: b0 = 1 - sqrt(u0), b1 = u1 sqrt(u0))",
        map: Map::Two(square_root::sample),
    },
    Mapping {
        name: "low-distortion",
        about: "trisample::low_distortion::sample (Heitz 2019, pbrt-v4's SampleUniformTriangle)",
        map: Map::Two(low_distortion::sample),
    },
    Mapping {
        name: "basu-owen",
        about: "trisample::basu_owen::sample (1-D sample, base-4 digits pick sub-triangles)",
        map: Map::One(basu_owen::sample),
    },
];

pub const GENERATORS: &[Generator] = &[
    Generator {
        name: "vdc4",
        about: "base-4 van der Corput, unrandomized (radical_inverse::van_der_corput_base4)",
        gen_fn: Gen::One(vdc4),
        randomized: false,
        studies: false,
    },
    Generator {
        name: "vdc4+cp",
        about: "base-4 van der Corput + Cranley-Patterson offset from white noise (blue_noise::white_noise_offset)",
        gen_fn: Gen::One(vdc4_cp),
        randomized: true,
        studies: true,
    },
    Generator {
        name: "vdc4+cp-blue",
        about: "base-4 van der Corput + Cranley-Patterson offset from the blue-noise tile at the set's pixel (blue_noise::blue_noise_offset)",
        gen_fn: Gen::One(vdc4_cp_blue),
        randomized: true,
        studies: false,
    },
    Generator {
        name: "vdc4+xor",
        about: "base-4 van der Corput + random digit scrambling (scramble::digit_xor)",
        gen_fn: Gen::One(vdc4_xor),
        randomized: true,
        studies: true,
    },
    Generator {
        name: "vdc4+owen4",
        about: "base-4 van der Corput + base-4 nested uniform (Owen) scrambling (scramble::owen_base4)",
        gen_fn: Gen::One(vdc4_owen4),
        randomized: true,
        studies: true,
    },
    Generator {
        name: "vdc2+owen2",
        about: "base-2 van der Corput + base-2 Owen scrambling (scramble::owen_base2)",
        gen_fn: Gen::One(vdc2_owen2),
        randomized: true,
        studies: true,
    },
    Generator {
        name: "stratified",
        about: "jittered 1-D samples, one per interval of length 1/N (stratified::Stratified1d)",
        gen_fn: Gen::One(stratified_1d),
        randomized: true,
        studies: true,
    },
    Generator {
        name: "random",
        about: "independent uniform 1-D samples (stratified::Random1d over random::Pcg32)",
        gen_fn: Gen::One(random_1d),
        randomized: true,
        studies: true,
    },
    Generator {
        name: "pmj02bn",
        about: "pmj02bn, a new sequence per seed (pmj::points_into, Variant::Pmj02Bn)",
        gen_fn: Gen::Two(pmj02bn),
        randomized: true,
        studies: true,
    },
    Generator {
        name: "pmj02",
        about: "pmj02, a new sequence per seed (pmj::fill, Variant::Pmj02)",
        gen_fn: Gen::Two(pmj02),
        randomized: true,
        studies: true,
    },
    Generator {
        name: "sobol+owen2",
        about: "Sobol' dimensions 0-1, base-2 Owen-scrambled (sobol::Sobol02::owen)",
        gen_fn: Gen::Two(sobol_owen),
        randomized: true,
        studies: true,
    },
    Generator {
        name: "stratified2",
        about: "jittered sqrt(N) x sqrt(N) grid (stratified::Stratified2d)",
        gen_fn: Gen::Two(stratified_2d),
        randomized: true,
        studies: true,
    },
    Generator {
        name: "random2",
        about: "independent uniform 2-D samples (stratified::Random2d over random::Pcg32)",
        gen_fn: Gen::Two(random_2d),
        randomized: true,
        studies: true,
    },
    Generator {
        name: "grid",
        about: "regular grid of cell centres, unjittered (the seed's figure input; not a library generator)",
        gen_fn: Gen::Two(grid),
        randomized: false,
        studies: false,
    },
];

fn sequence<S: Sequence>(s: S, n: usize, out: &mut Vec<S::Sample>) {
    out.clear();
    out.extend(s.iter_from(0).take(n));
}

fn vdc4(_: Rand, n: usize, out: &mut Vec<u32>) {
    sequence(VanDerCorput4::new(), n, out);
}

fn vdc4_cp(r: Rand, n: usize, out: &mut Vec<u32>) {
    let offset = white_noise_offset(r.pixel[0], r.pixel[1], 0, r.seed32());
    sequence(
        VanDerCorput4::randomized(Randomization::CranleyPatterson(offset)),
        n,
        out,
    );
}

fn vdc4_cp_blue(r: Rand, n: usize, out: &mut Vec<u32>) {
    let offset = blue_noise_offset(r.pixel[0], r.pixel[1], 0);
    sequence(
        VanDerCorput4::randomized(Randomization::CranleyPatterson(offset)),
        n,
        out,
    );
}

fn vdc4_xor(r: Rand, n: usize, out: &mut Vec<u32>) {
    sequence(
        VanDerCorput4::randomized(Randomization::Xor(r.seed32())),
        n,
        out,
    );
}

fn vdc4_owen4(r: Rand, n: usize, out: &mut Vec<u32>) {
    sequence(
        VanDerCorput4::randomized(Randomization::Owen4(r.seed32())),
        n,
        out,
    );
}

fn vdc2_owen2(r: Rand, n: usize, out: &mut Vec<u32>) {
    sequence(
        VanDerCorput2::randomized(Randomization::Owen2(r.seed32())),
        n,
        out,
    );
}

fn stratified_1d(r: Rand, n: usize, out: &mut Vec<u32>) {
    out.clear();
    out.resize(n, 0);
    stratified::Stratified1d::points_into(out, r.rng()).expect("a Vec of n samples has length n");
}

fn random_1d(r: Rand, n: usize, out: &mut Vec<u32>) {
    out.clear();
    out.resize(n, 0);
    let _ = stratified::Random1d(r.rng()).fill(out); // endless: never an error
}

fn random_2d(r: Rand, n: usize, out: &mut Vec<[u32; 2]>) {
    out.clear();
    out.resize(n, [0, 0]);
    let _ = stratified::Random2d(r.rng()).fill(out); // endless: never an error
}

fn pmj(variant: Variant, r: Rand, n: usize, out: &mut Vec<[u32; 2]>) {
    out.clear();
    out.resize(n, [0, 0]);
    let mut scratch = vec![0u32; pmj::scratch_words(n, variant)];
    pmj::points_into(out, &mut scratch, variant, r.seed32())
        .expect("pmj02 counts here are powers of two up to 65536");
}

fn pmj02bn(r: Rand, n: usize, out: &mut Vec<[u32; 2]>) {
    pmj(Variant::Pmj02Bn, r, n, out);
}

fn pmj02(r: Rand, n: usize, out: &mut Vec<[u32; 2]>) {
    pmj(Variant::Pmj02, r, n, out);
}

fn sobol_owen(r: Rand, n: usize, out: &mut Vec<[u32; 2]>) {
    sequence(Sobol02::owen(r.seed32()), n, out);
}

/// `⌈√n⌉` per side (`n` is a power of four in every study).
fn side(n: usize) -> u32 {
    (n as f64).sqrt().ceil() as u32
}

fn stratified_2d(r: Rand, n: usize, out: &mut Vec<[u32; 2]>) {
    let k = side(n);
    out.clear();
    out.resize((k * k) as usize, [0, 0]);
    stratified::Stratified2d::points_into(out, k, k, r.rng()).expect("the Vec holds k x k samples");
    out.truncate(n);
}

fn grid(_: Rand, n: usize, out: &mut Vec<[u32; 2]>) {
    let k = u64::from(side(n));
    out.clear();
    // Cell centres (2i + 1) / 2k in 0.32 fixed point.
    for j in 0..k {
        for i in 0..k {
            out.push([
                (((2 * i + 1) << 32) / (2 * k)) as u32,
                (((2 * j + 1) << 32) / (2 * k)) as u32,
            ]);
        }
    }
    out.truncate(n);
}

// ---------------------------------------------------------------------------------
// Pairs: a mapping fed by a generator of the matching dimension.
// ---------------------------------------------------------------------------------

/// A mapping × generator pair: a way of putting `n` points on the triangle.
#[derive(Clone, Copy)]
pub struct Method {
    pub mapping: &'static Mapping,
    pub generator: &'static Generator,
}

impl Method {
    pub fn label(&self) -> String {
        format!("{} / {}", self.mapping.name, self.generator.name)
    }

    /// The points as exact barycentric bits `[b0, b1, b2]` (sum `2^32`).
    pub fn points(&self, r: Rand, n: usize, scratch: &mut Scratch, out: &mut Vec<[u32; 3]>) {
        out.clear();
        match (self.mapping.map, self.generator.gen_fn) {
            (Map::One(m), Gen::One(g)) => {
                g(r, n, &mut scratch.one);
                out.extend(scratch.one.iter().map(|&u| m(u).to_bits()));
            }
            (Map::Two(m), Gen::Two(g)) => {
                g(r, n, &mut scratch.two);
                out.extend(scratch.two.iter().map(|&u| m(u).to_bits()));
            }
            _ => unreachable!("pairs are only formed for matching dimensions"),
        }
    }
}

/// Reusable buffers for [`Method::points`].
#[derive(Default)]
pub struct Scratch {
    one: Vec<u32>,
    two: Vec<[u32; 2]>,
}

/// Every mapping × generator pair (of those in the studies) of matching dimension, in table order.
pub fn all_methods() -> Vec<Method> {
    let mut v = Vec::new();
    for mapping in MAPPINGS {
        for generator in GENERATORS.iter().filter(|g| g.studies) {
            let fits = matches!(
                (mapping.map, generator.gen_fn),
                (Map::One(_), Gen::One(_)) | (Map::Two(_), Gen::Two(_))
            );
            if fits {
                v.push(Method { mapping, generator });
            }
        }
    }
    v
}

/// The pair `mapping / generator` if both are in the tables with matching dimensions.
pub fn find(mapping_name: &str, generator_name: &str) -> Option<Method> {
    let m = mapping(mapping_name)?;
    let g = generator(generator_name)?;
    let fits = matches!(
        (m.map, g.gen_fn),
        (Map::One(_), Gen::One(_)) | (Map::Two(_), Gen::Two(_))
    );
    fits.then_some(Method {
        mapping: m,
        generator: g,
    })
}

/// A generator by name.
pub fn generator(name: &str) -> Option<&'static Generator> {
    GENERATORS.iter().find(|g| g.name == name)
}

/// A mapping by name.
pub fn mapping(name: &str) -> Option<&'static Mapping> {
    MAPPINGS.iter().find(|m| m.name == name)
}

/// Barycentric bits to `(b0, b1, b2)` as `f64` (exact: 32 bits fit in the mantissa).
#[inline]
pub fn to_f64(b: [u32; 3]) -> [f64; 3] {
    b.map(|x| f64::from(x) * (1.0 / 4_294_967_296.0))
}

// ---------------------------------------------------------------------------------
// Spherical triangles: samplers from samples to unit directions.
// ---------------------------------------------------------------------------------

/// A sampler of the spherical triangle spanned by three unit directions.
#[derive(Clone, Copy)]
pub enum SphMap {
    One(fn(&SphericalTriangle, u32) -> [f32; 3]),
    Two(fn(&SphericalTriangle, [u32; 2]) -> [f32; 3]),
}

pub struct SphMapping {
    pub name: &'static str,
    pub about: &'static str,
    pub map: SphMap,
}

pub const SPH_MAPPINGS: &[SphMapping] = &[
    SphMapping {
        name: "arvo",
        about: "trisample::spherical::SphericalTriangle::sample (Arvo 1995; f32 samples from sample_to_f32)",
        map: SphMap::Two(arvo),
    },
    SphMapping {
        name: "basu-owen-sph",
        about: "trisample::spherical::SphericalTriangle::sample_basu_owen (Basu-Owen -> low-distortion inverse -> Arvo)",
        map: SphMap::One(SphericalTriangle::sample_basu_owen),
    },
];

fn arvo(t: &SphericalTriangle, u: [u32; 2]) -> [f32; 3] {
    t.sample_f32(u.map(sample_to_f32))
}

/// A spherical sampler fed by a generator of matching dimension.
#[derive(Clone, Copy)]
pub struct SphMethod {
    pub mapping: &'static SphMapping,
    pub generator: &'static Generator,
}

impl SphMethod {
    pub fn label(&self) -> String {
        format!("{} / {}", self.mapping.name, self.generator.name)
    }

    pub fn directions(
        &self,
        tri: &SphericalTriangle,
        r: Rand,
        n: usize,
        scratch: &mut Scratch,
        out: &mut Vec<[f32; 3]>,
    ) {
        out.clear();
        match (self.mapping.map, self.generator.gen_fn) {
            (SphMap::One(m), Gen::One(g)) => {
                g(r, n, &mut scratch.one);
                out.extend(scratch.one.iter().map(|&u| m(tri, u)));
            }
            (SphMap::Two(m), Gen::Two(g)) => {
                g(r, n, &mut scratch.two);
                out.extend(scratch.two.iter().map(|&u| m(tri, u)));
            }
            _ => unreachable!("pairs are only formed for matching dimensions"),
        }
    }
}

/// Every spherical sampler × generator pair (of those in the studies) of matching dimension.
pub fn all_sph_methods() -> Vec<SphMethod> {
    let mut v = Vec::new();
    for mapping in SPH_MAPPINGS {
        for generator in GENERATORS.iter().filter(|g| g.studies) {
            let fits = matches!(
                (mapping.map, generator.gen_fn),
                (SphMap::One(_), Gen::One(_)) | (SphMap::Two(_), Gen::Two(_))
            );
            if fits {
                v.push(SphMethod { mapping, generator });
            }
        }
    }
    v
}

/// The tables as a Markdown list, for the report.
pub fn describe() -> String {
    let mut s = String::from("Mappings:\n\n");
    for m in MAPPINGS {
        s += &format!("- `{}`: {}\n", m.name, m.about);
    }
    for m in SPH_MAPPINGS {
        s += &format!("- `{}` (spherical): {}\n", m.name, m.about);
    }
    s += "\nGenerators:\n\n";
    for g in GENERATORS {
        let dim = match g.gen_fn {
            Gen::One(_) => "1-D",
            Gen::Two(_) => "2-D",
        };
        let fixed = match (g.randomized, g.studies) {
            (false, _) => ", fixed set: figures only",
            (true, false) => ", per-pixel offsets: render only",
            (true, true) => "",
        };
        s += &format!("- `{}` ({dim}{fixed}): {}\n", g.name, g.about);
    }
    s
}
