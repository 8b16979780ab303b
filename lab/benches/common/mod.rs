//! What both harnesses measure: the same inputs, the same cases, one list.
//!
//! `lab/benches/time.rs` times every case with criterion; `benches/instructions.rs` counts the
//! instructions of every case under callgrind. A case is a non-inlined function over a
//! batch of [`N`] black-boxed inputs, so both harnesses see exactly the same code.
//!
//! "scalar" cases call the one-sample function on each input behind `black_box` (no
//! vectorization across calls: the cost of one call in a loop); "slice" cases call the
//! library's slice form once (what a renderer filling a buffer gets).
#![allow(dead_code)]

pub mod point_sets;
pub mod ports;

use std::hint::black_box;
use trisample::generators::Sequence;
use trisample::generators::pmj::{self, Variant};
use trisample::generators::random::Pcg32;
use trisample::generators::sobol::Sobol02;
use trisample::spherical::SphericalTriangle;
use trisample::{
    Barycentric, Barycentric64, basu_owen, low_distortion, sample_to_f32, square_root,
};

/// Samples per batch: small enough to stay in L1 (4096 · 12 bytes of output).
pub const N: usize = 4096;
/// The larger point-set size of the generator comparisons.
pub const BIG: usize = 65_536;
/// The seed of every randomized generator.
pub const SEED: u32 = 0x2545_f491;

/// The inputs, generated once from a fixed seed.
pub struct Inputs {
    pub u32s: Vec<u32>,
    pub u64s: Vec<u64>,
    pub f32s: Vec<f32>,
    /// Points to invert: the images of `u32s`.
    pub points: Vec<Barycentric>,
    pub points_64: Vec<Barycentric64>,
    /// Two-dimensional samples (for the 2-D mappings).
    pub u32_pairs: Vec<[u32; 2]>,
    pub f32_pairs: Vec<[f32; 2]>,
    /// The octant `x, y, z ≥ 0` (solid angle π/2) for the spherical samplers.
    pub octant: SphericalTriangle,
}

impl Inputs {
    pub fn new() -> Self {
        let mut rng = Pcg32::from_seed(0x5eed);
        let u32s: Vec<u32> = (0..N).map(|_| rng.next_u32()).collect();
        let u64s: Vec<u64> = (0..N)
            .map(|_| u64::from(rng.next_u32()) << 32 | u64::from(rng.next_u32()))
            .collect();
        let f32s = u32s.iter().map(|&u| sample_to_f32(u)).collect();
        let points = u32s.iter().map(|&u| basu_owen::sample(u)).collect();
        let points_64 = u64s.iter().map(|&u| basu_owen::sample_64(u)).collect();
        let u32_pairs: Vec<[u32; 2]> = (0..N).map(|_| [rng.next_u32(), rng.next_u32()]).collect();
        let f32_pairs = u32_pairs.iter().map(|p| p.map(sample_to_f32)).collect();
        Self {
            u32s,
            u64s,
            f32s,
            points,
            points_64,
            u32_pairs,
            f32_pairs,
            octant: SphericalTriangle::new([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
                .expect("the octant is a valid spherical triangle"),
        }
    }
}

/// Output buffers, allocated once.
pub struct Outputs {
    pub bary: Vec<Barycentric>,
    pub bary_64: Vec<Barycentric64>,
    pub f32x3: Vec<[f32; 3]>,
    pub u32s: Vec<u32>,
    pub u64s: Vec<u64>,
    /// Structure-of-arrays coordinates (`basu_owen::sample_slice_soa`).
    pub soa: [Vec<u32>; 3],
    /// Generated 2-D points (up to [`BIG`]).
    pub u32_pairs: Vec<[u32; 2]>,
    pub f32_pairs: Vec<[f32; 2]>,
    /// pmj's caller-provided scratch, sized for the largest case.
    pub scratch: Vec<u32>,
    /// openqmc's 4-D table (it fills exactly 2^16 rows).
    pub qmc_table: Vec<[u32; 4]>,
}

impl Outputs {
    pub fn new() -> Self {
        let zero = basu_owen::sample(0);
        Self {
            bary: vec![zero; N],
            bary_64: vec![basu_owen::sample_64(0); N],
            f32x3: vec![[0.0; 3]; N],
            u32s: vec![0; N],
            u64s: vec![0; N],
            soa: [(); 3].map(|()| vec![0; N]),
            u32_pairs: vec![[0; 2]; BIG],
            f32_pairs: vec![[0.0; 2]; N],
            scratch: vec![0; pmj::scratch_words(BIG, Variant::Pmj02Bn)],
            qmc_table: vec![[0; 4]; BIG],
        }
    }
}

/// One measured case.
pub struct Case {
    /// Identifier (`[a-z0-9_]`): the criterion id and the function name callgrind sees.
    pub name: &'static str,
    /// What it is, for the tables.
    pub what: &'static str,
    /// Items produced per run (samples or points), for per-item figures.
    pub items: usize,
    pub run: fn(&Inputs, &mut Outputs),
}

/// `f(x)` for every input: the plain loop (what `map_slice` is), for the maps that have
/// no slice form in the library.
#[inline(always)]
fn slice_loop<I: Copy, O>(input: &[I], out: &mut [O], f: impl Fn(I) -> O) {
    for (o, &i) in out.iter_mut().zip(input) {
        *o = f(i);
    }
}

fn pmj_fill(variant: Variant, count: usize, o: &mut Outputs) {
    pmj::points_into(&mut o.u32_pairs[..count], &mut o.scratch, variant, SEED).unwrap();
}

/// `f(black_box(x))` for every input: one call per sample, no cross-call vectorization.
#[inline(always)]
fn scalar<I: Copy, O>(input: &[I], out: &mut [O], f: impl Fn(I) -> O) {
    for (o, &i) in out.iter_mut().zip(input) {
        *o = f(black_box(i));
    }
}

macro_rules! cases {
    ($($name:ident, $what:expr, $items:expr, |$i:ident, $o:ident| $body:expr;)+) => {
        $(
            #[inline(never)]
            pub fn $name($i: &Inputs, $o: &mut Outputs) {
                let $i = black_box($i);
                $body;
                black_box($o);
            }
        )+
        /// Every case, in table order.
        pub const CASES: &[Case] = &[
            $(Case { name: stringify!($name), what: $what, items: $items, run: $name },)+
        ];
    };
}

cases! {
    seed_loop_f32, "PORT: seed's f32 loop (switch per digit)", N,
        |i, o| scalar(&i.f32s, &mut o.f32x3, ports::seed_loop_f32);
    willmott_loop_f32, "PORT: Willmott's branchless f32 loop", N,
        |i, o| scalar(&i.f32s, &mut o.f32x3, ports::willmott_loop_f32);
    plain_std_sqrt_u32_loop, "BASELINE: plain std traditional map from u32 pairs, slice loop", N,
        |i, o| slice_loop(&i.u32_pairs, &mut o.f32x3, ports::plain_std_sqrt_u32);
    plain_std_sqrt_f32_loop, "BASELINE: plain std traditional map from f32 pairs, slice loop", N,
        |i, o| slice_loop(&i.f32_pairs, &mut o.f32x3, ports::plain_std_sqrt_f32);
    basu_owen_sample, "basu_owen::sample (scalar)", N,
        |i, o| scalar(&i.u32s, &mut o.bary, basu_owen::sample);
    basu_owen_sample_slice, "<trisample::BasuOwen as trisample::Mapping>::sample_slice", N,
        |i, o| <trisample::BasuOwen as trisample::Mapping>::sample_slice(&i.u32s, &mut o.bary).unwrap();
    basu_owen_sample_slice_soa, "basu_owen::sample_slice_soa (three u32 arrays, no AoS interleave)", N,
        |i, o| {
            let [b0, b1, b2] = &mut o.soa;
            basu_owen::sample_slice_soa(&i.u32s, [b0, b1, b2]).unwrap()
        };
    basu_owen_sample_loop, "basu_owen::sample over a slice (plain loop: sample_slice before issue 14)", N,
        |i, o| slice_loop(&i.u32s, &mut o.bary, basu_owen::sample);
    basu_owen_sample_f32, "basu_owen::sample_f32 (scalar)", N,
        |i, o| scalar(&i.f32s, &mut o.f32x3, basu_owen::sample_f32);
    basu_owen_sample_f32_slice, "basu_owen::sample_f32_slice", N,
        |i, o| basu_owen::sample_f32_slice(&i.f32s, &mut o.f32x3).unwrap();
    basu_owen_invert, "basu_owen::invert (scalar)", N,
        |i, o| scalar(&i.points, &mut o.u32s, basu_owen::invert);
    basu_owen_invert_slice, "<trisample::BasuOwen as trisample::Mapping>::invert_slice", N,
        |i, o| <trisample::BasuOwen as trisample::Mapping>::invert_slice(&i.points, &mut o.u32s).unwrap();
    basu_owen_sample_64, "basu_owen::sample_64 (scalar)", N,
        |i, o| scalar(&i.u64s, &mut o.bary_64, basu_owen::sample_64);
    basu_owen_sample_64_slice, "<trisample::BasuOwen64 as trisample::Mapping>::sample_slice", N,
        |i, o| <trisample::BasuOwen64 as trisample::Mapping>::sample_slice(&i.u64s, &mut o.bary_64).unwrap();
    basu_owen_invert_64, "basu_owen::invert_64 (scalar)", N,
        |i, o| scalar(&i.points_64, &mut o.u64s, basu_owen::invert_64);
    basu_owen_invert_64_slice, "<trisample::BasuOwen64 as trisample::Mapping>::invert_slice", N,
        |i, o| <trisample::BasuOwen64 as trisample::Mapping>::invert_slice(&i.points_64, &mut o.u64s).unwrap();
    uniform_sample, "square_root::sample, fixed point (scalar)", N,
        |i, o| scalar(&i.u32_pairs, &mut o.bary, square_root::sample);
    uniform_sample_slice, "<trisample::SquareRoot as trisample::Mapping>::sample_slice, fixed point", N,
        |i, o| <trisample::SquareRoot as trisample::Mapping>::sample_slice(&i.u32_pairs, &mut o.bary).unwrap();
    uniform_sample_f32, "square_root::sample_f32, traditional sqrt (scalar)", N,
        |i, o| scalar(&i.f32_pairs, &mut o.f32x3, square_root::sample_f32);
    uniform_sample_f32_loop, "crate's own square_root::sample_f32 (std sqrt: lab enables the std feature) over a slice (plain loop)", N,
        |i, o| slice_loop(&i.f32_pairs, &mut o.f32x3, square_root::sample_f32);
    low_distortion_sample, "low_distortion::sample, fixed point (scalar)", N,
        |i, o| scalar(&i.u32_pairs, &mut o.bary, low_distortion::sample);
    low_distortion_sample_slice, "<trisample::LowDistortion as trisample::Mapping>::sample_slice", N,
        |i, o| <trisample::LowDistortion as trisample::Mapping>::sample_slice(&i.u32_pairs, &mut o.bary).unwrap();
    low_distortion_sample_f32, "low_distortion::sample_f32 (scalar)", N,
        |i, o| scalar(&i.f32_pairs, &mut o.f32x3, low_distortion::sample_f32);
    low_distortion_sample_f32_loop, "low_distortion::sample_f32 over a slice (plain loop)", N,
        |i, o| slice_loop(&i.f32_pairs, &mut o.f32x3, low_distortion::sample_f32);
    arvo_sample, "spherical: Arvo's map, SphericalTriangle::sample (scalar)", N,
        |i, o| scalar(&i.f32_pairs, &mut o.f32x3, |u| i.octant.sample_f32(u));
    arvo_sample_slice, "spherical: SphericalTriangle::sample_slice (Arvo)", N,
        |i, o| i.octant.sample_f32_slice(&i.f32_pairs, &mut o.f32x3).unwrap();
    spherical_basu_owen, "spherical: sample_basu_owen (scalar)", N,
        |i, o| scalar(&i.u32s, &mut o.f32x3, |u| i.octant.sample_basu_owen(u));
    spherical_basu_owen_slice, "spherical: sample_basu_owen_slice", N,
        |i, o| i.octant.sample_basu_owen_slice(&i.u32s, &mut o.f32x3).unwrap();
    sobol02_owen_fill, "Sobol02::owen(seed).points_from: 2-D Owen-scrambled Sobol', u32", N,
        |_i, o| Sobol02::owen(black_box(SEED)).points_from(0, &mut o.u32_pairs[..N]).unwrap();
    sobol_burley_2d, "PEER sobol_burley::sample, dims 0 and 1, f32", N,
        |_i, o| {
            let seed = black_box(SEED);
            for (k, p) in o.f32_pairs.iter_mut().enumerate() {
                let k = k as u32;
                *p = [sobol_burley::sample(k, 0, seed), sobol_burley::sample(k, 1, seed)];
            }
        };
    sobol_burley_4d, "PEER sobol_burley::sample_4d (SIMD, 4 dims), first 2 kept", N,
        |_i, o| {
            let seed = black_box(SEED);
            for (k, p) in o.f32_pairs.iter_mut().enumerate() {
                let [x, y, _, _] = sobol_burley::sample_4d(k as u32, 0, seed);
                *p = [x, y];
            }
        };
    pmj02bn_4096, "pmj::points_into(Pmj02Bn), 4,096 points", N,
        |_i, o| pmj_fill(Variant::Pmj02Bn, N, o);
    pmj02_4096, "pmj::points_into(Pmj02), 4,096 points", N,
        |_i, o| pmj_fill(Variant::Pmj02, N, o);
    pmj02bn_65536, "pmj::points_into(Pmj02Bn), 65,536 points", BIG,
        |_i, o| pmj_fill(Variant::Pmj02Bn, BIG, o);
    pmj02_65536, "pmj::points_into(Pmj02), 65,536 points", BIG,
        |_i, o| pmj_fill(Variant::Pmj02, BIG, o);
    openqmc_pmj02_65536, "PEER openqmc stochastic pmj02 (no bn), 65,536 points", BIG,
        |_i, o| openqmc::stochastic::stochastic_pmj_init(BIG, &mut o.qmc_table);
}

/// Cases that take long per run (criterion is given fewer samples for them).
pub fn is_slow(case: &Case) -> bool {
    case.items >= BIG
}

/// The (0,2) property and nearest-neighbour distances of the generated point sets, as
/// report lines (and a panic if a set is not a (0, m, 2)-net).
pub fn check_point_sets() -> Vec<String> {
    let mut o = Outputs::new();
    let mut lines = Vec::new();
    let mut report = |name: &str, points: &[[u32; 2]]| {
        assert!(point_sets::is_02_net(points), "{name} is not a (0,m,2)-net");
        let (min, mean) = point_sets::nearest_neighbour_distances(points);
        lines.push(format!(
            "{name}: (0,2) net: yes; nearest-neighbour distance in cell sides min {min:.3}, mean {mean:.3}"
        ));
    };
    for (variant, label) in [(Variant::Pmj02Bn, "pmj02bn"), (Variant::Pmj02, "pmj02")] {
        for count in [N, BIG] {
            pmj_fill(variant, count, &mut o);
            report(&format!("trisample {label} {count}"), &o.u32_pairs[..count]);
        }
    }
    Sobol02::owen(SEED)
        .points_from(0, &mut o.u32_pairs[..N])
        .unwrap();
    report("trisample Sobol02::owen 4096", &o.u32_pairs[..N]);
    openqmc::stochastic::stochastic_pmj_init(BIG, &mut o.qmc_table);
    let qmc: Vec<[u32; 2]> = o.qmc_table.iter().map(|r| [r[0], r[1]]).collect();
    report("openqmc pmj02 65536", &qmc);
    lines
}

/// The ports agree with the library (so the comparison is between equivalent maps): the
/// seed's loop within `f32` rounding of the exact centroid, Willmott's within its
/// published offset.
pub fn check_ports(inputs: &Inputs) {
    check_baselines(inputs);
    for &u in &inputs.f32s {
        let exact = basu_owen::sample_f32(u);
        let seed = ports::seed_loop_f32(u);
        let willmott = ports::willmott_loop_f32(u);
        for k in 0..3 {
            assert!((seed[k] - exact[k]).abs() <= 2e-7, "seed port at u = {u}");
            assert!(
                (willmott[k] - exact[k]).abs() <= 2e-7 + 2f32.powi(-17),
                "Willmott port at u = {u}"
            );
        }
    }
}

/// The BASELINEs compute the crate's traditional map: equal to `square_root::sample_f32`
/// (libm's `sqrtf` and std's `sqrt` are both correctly rounded; the inputs are already in
/// `[0, 1)`, so the crate's clamps change nothing).
fn check_baselines(inputs: &Inputs) {
    for (&u, &f) in inputs.u32_pairs.iter().zip(&inputs.f32_pairs) {
        let ours = square_root::sample_f32(f);
        assert_eq!(ports::plain_std_sqrt_u32(u), ours, "u32 baseline at {u:?}");
        assert_eq!(ports::plain_std_sqrt_f32(f), ours, "f32 baseline at {f:?}");
    }
}

/// A speed bar (issues 8 and 14): `ours` at least `at_least` times as fast (per item) as
/// `theirs`, both measured in the same run (`at_least < 1` allows `ours` to be slower:
/// 1/1.5 is "within 1.5x the time").
pub struct Bar {
    pub ours: &'static str,
    pub theirs: &'static str,
    pub at_least: f64,
}

/// The bars that the cases present can check.
pub const BARS: &[Bar] = &[
    Bar {
        ours: "basu_owen_sample_slice",
        theirs: "seed_loop_f32",
        at_least: 100.0,
    },
    Bar {
        ours: "basu_owen_sample_slice",
        theirs: "uniform_sample_f32_loop",
        at_least: 1.0,
    },
    // Issue 14, goal 1: within 1.5x the time of the plain std map from u32, >= 70x the seed.
    Bar {
        ours: "basu_owen_sample_slice",
        theirs: "plain_std_sqrt_u32_loop",
        at_least: 1.0 / 1.5,
    },
    Bar {
        ours: "basu_owen_sample_slice",
        theirs: "seed_loop_f32",
        at_least: 70.0,
    },
    // Issue 14, goal 2: the f32 facade within 1.3x the fixed slice; the crate's own f32
    // maps no slower than the plain std loop.
    Bar {
        ours: "basu_owen_sample_f32_slice",
        theirs: "basu_owen_sample_slice",
        at_least: 1.0 / 1.3,
    },
    Bar {
        ours: "uniform_sample_f32_loop",
        theirs: "plain_std_sqrt_f32_loop",
        at_least: 1.0,
    },
    Bar {
        ours: "low_distortion_sample_f32_loop",
        theirs: "plain_std_sqrt_f32_loop",
        at_least: 1.0,
    },
    Bar {
        ours: "sobol02_owen_fill",
        theirs: "sobol_burley_2d",
        at_least: 1.0,
    },
];
