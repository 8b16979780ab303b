//! Calls every public function of `trisample` on inputs the optimiser cannot see
//! (`black_box`), keeps every result, and links for a Cortex-M0 with a panic handler
//! that calls `trisample_panic_is_reachable`, a symbol defined nowhere.
//!
//! With fat LTO the whole program is one module: a panic path that some input can reach
//! keeps the handler alive, and the link fails with an undefined symbol. A successful
//! link is the proof that no input reaches a panic in any of the calls below, in the
//! `release` profile (arithmetic overflow checks off, as shipped). Only this checker
//! uses `unsafe` (to declare and call the missing symbol); the library keeps
//! `forbid(unsafe_code)`.
//!
//! `--features deliberate-panic` adds one `unwrap` of an opaque `None`, which must make
//! the link fail (the CI step checks that it does); `--features locate` swaps in a
//! looping handler so a failing build links and the panic calls can be found with
//! `llvm-objdump -dl` (build with `debug = "line-tables-only"`).
//!
//! To cover a new public function, call it in `exercise` with `any(..)` inputs and pass
//! the result to `keep`.
#![no_std]
#![no_main]

use core::fmt::Write;
use core::hint::black_box;
use trisample::fixed::types::{U0F32, U0F64};
use trisample::generators::blue_noise::{
    blue_noise_offset, blue_noise_rank, fill_blue_noise_row, white_noise_offset,
};
use trisample::generators::lattice::RotatedLattice;
use trisample::generators::pmj::{self, Pmj02Iter, Variant};
use trisample::generators::pmj02bn_sampler::{Pmj02BnSampler, permutation_element};
use trisample::generators::radical_inverse::{
    VanDerCorput2, VanDerCorput4, van_der_corput_base2, van_der_corput_base4,
};
use trisample::generators::random::{Pcg32, hash32, hash32_pair};
use trisample::generators::scramble::{
    Randomization, cranley_patterson, digit_xor, owen_base2, owen_base4,
};
use trisample::generators::sobol::{Sobol02, sobol_dimension1, sobol02};
use trisample::generators::stratified::{Random1d, Random2d, Stratified1d, Stratified2d};
use trisample::generators::{IteratorExt, Sequence};
use trisample::light_choice::{LightGeometry, TwoDimensionalSamples};
use trisample::light_sampling::{
    TriangleLightSampler, bilinear_pdf, invert_bilinear, sample_bilinear,
};
use trisample::mesh::{self, Mesh, MeshError};
use trisample::spherical::SphericalTriangle;
use trisample::{
    Barycentric, Barycentric64, basu_owen, bits, low_distortion, sample_from_f32, sample_from_f64,
    sample_to_f32, square_root, vertices,
};
use trisample::{BasuOwen, BasuOwen64, LowDistortion, SquareRoot};
use trisample::{Error, FixedTriangle, Triangle, TriangleError};

/// An input the optimiser knows nothing about.
fn any<T>(x: T) -> T {
    black_box(x)
}

/// A result the optimiser must compute.
fn keep<T>(x: T) {
    black_box(x);
}

/// A `fmt::Write` sink, to run the `Display` impls.
struct Sink;

impl Write for Sink {
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        keep(s.len());
        Ok(())
    }
}

fn display(x: impl core::fmt::Display) {
    keep(write!(Sink, "{x}"));
}

fn sequence<S: Sequence>(s: S) {
    keep(s.point(any(0)));
    keep(s.iter_from(any(0)).next());
    keep(s.iter_from(any(0)).size_hint());
    let mut out = any([s.point(0); 8]);
    keep(s.points_from(any(0), any(&mut out[..])));
    keep(s.points_at(any(&[0u32; 8][..]), any(&mut out[..])));
    keep(s.iter_from(any(0)).take(any(8)).collect_heapless::<8>());
}

fn randomization() -> Randomization {
    match any(0u8) {
        0 => Randomization::None,
        1 => Randomization::CranleyPatterson(any(0)),
        2 => Randomization::Xor(any(0)),
        3 => Randomization::Owen2(any(0)),
        _ => Randomization::Owen4(any(0)),
    }
}

#[inline(never)]
fn exercise() {
    // Points and samples.
    let p = any(Barycentric::from_bits(1, 0, u32::MAX).unwrap_or(basu_owen::sample(0)));
    let p64 = any(basu_owen::sample_64(0));
    keep(Barycentric::from_bits(any(0), any(0), any(0)));
    keep(Barycentric::new(
        any(U0F32::ZERO),
        any(U0F32::ZERO),
        any(U0F32::ZERO),
    ));
    keep(Barycentric::from_b0_b1(any(U0F32::ZERO), any(U0F32::ZERO)));
    keep((p.b0(), p.b1(), p.b2(), p.to_array(), p.to_bits()));
    keep(Barycentric64::from_bits(any(0), any(0), any(0)));
    keep(Barycentric64::new(
        any(U0F64::ZERO),
        any(U0F64::ZERO),
        any(U0F64::ZERO),
    ));
    keep(Barycentric64::from_b0_b1(
        any(U0F64::ZERO),
        any(U0F64::ZERO),
    ));
    keep((p64.b0(), p64.b1(), p64.b2(), p64.to_array(), p64.to_bits()));
    keep(sample_from_f32(any(0.0)));
    keep(sample_from_f64(any(0.0)));
    keep(sample_to_f32(any(0)));

    // Bit permutations.
    keep((
        bits::nonzero_u32(any(0)),
        bits::nonzero_u64(any(0)),
        bits::unzip_u32(any(0)),
        bits::zip_u32(any(0)),
        bits::xor_scan_down_u32(any(0)),
    ));
    keep((
        bits::unzip_u64(any(0)),
        bits::zip_u64(any(0)),
        bits::xor_scan_down_u64(any(0)),
    ));

    // Mappings, both ways, fixed point, f32 and slices.
    keep(basu_owen::sample(any(0)));
    keep(basu_owen::sample_64(any(0)));
    keep(basu_owen::invert(p));
    keep(basu_owen::invert_64(p64));
    keep(basu_owen::sample_f32(any(0.0)));
    keep(basu_owen::invert_f32(any([0.0; 3])));
    keep(trisample::Barycentric::from_f32(any(0.0), any(0.0)));
    keep(basu_owen::sample_64_f64(any(0.0)));
    keep(basu_owen::invert_64_f64(any([0.0; 3])));
    keep(basu_owen::pdf(p));
    let mut points64 = any([p64; 8]);
    let mut samples64 = any([0u64; 8]);
    keep(<trisample::BasuOwen64 as trisample::Mapping>::sample_slice(
        any(&samples64[..]),
        any(&mut points64[..]),
    ));
    keep(<trisample::BasuOwen64 as trisample::Mapping>::invert_slice(
        any(&points64[..]),
        any(&mut samples64[..]),
    ));
    let mut points = any([p; 8]);
    let mut samples = any([0u32; 8]);
    let mut pairs = any([[0u32; 2]; 8]);
    let mut f3 = any([[0.0f32; 3]; 8]);
    keep(<trisample::BasuOwen as trisample::Mapping>::sample_slice(
        any(&samples[..]),
        any(&mut points[..]),
    ));
    keep(basu_owen::sample_f32_slice(
        any(&[0.0f32; 8][..]),
        any(&mut f3[..]),
    ));
    let (mut s0, mut s1, mut s2) = (any([0u32; 8]), any([0u32; 8]), any([0u32; 8]));
    keep(basu_owen::sample_slice_soa(
        any(&samples[..]),
        [any(&mut s0[..]), any(&mut s1[..]), any(&mut s2[..])],
    ));
    keep(<trisample::BasuOwen as trisample::Mapping>::invert_slice(
        any(&points[..]),
        any(&mut samples[..]),
    ));

    keep(square_root::sample(any([0; 2])));
    keep(square_root::invert(p));
    keep(square_root::pdf(p));
    keep(square_root::sample_f32(any([0.0; 2])));
    keep(square_root::invert_f32(any([0.0; 3])));
    keep(<trisample::SquareRoot as trisample::Mapping>::sample_slice(
        any(&pairs[..]),
        any(&mut points[..]),
    ));
    keep(<trisample::SquareRoot as trisample::Mapping>::invert_slice(
        any(&points[..]),
        any(&mut pairs[..]),
    ));

    keep(low_distortion::sample(any([0; 2])));
    keep(low_distortion::invert(p));
    keep(low_distortion::pdf(p));
    keep(low_distortion::sample_f32(any([0.0; 2])));
    keep(low_distortion::invert_f32(any([0.0; 3])));
    keep(
        <trisample::LowDistortion as trisample::Mapping>::sample_slice(
            any(&pairs[..]),
            any(&mut points[..]),
        ),
    );
    keep(
        <trisample::LowDistortion as trisample::Mapping>::invert_slice(
            any(&points[..]),
            any(&mut pairs[..]),
        ),
    );

    // Points of real triangles, 2-D and 3-D.
    keep(vertices::point(p, any(&[[0i32; 2]; 3])));
    keep(vertices::point(p, any(&[[0i32; 3]; 3])));
    keep(vertices::point_f32(any([0.0; 3]), any(&[[0.0f32; 2]; 3])));
    keep(vertices::point_f32(any([0.0; 3]), any(&[[0.0f32; 3]; 3])));
    let mut fixed2 = any([[0i32; 2]; 8]);
    let mut float3 = any([None::<[f32; 3]>; 8]);
    keep(vertices::point_slice(
        any(&points[..]),
        any(&[[0i32; 2]; 3]),
        any(&mut fixed2[..]),
    ));
    keep(vertices::point_f32_slice(
        any(&f3[..]),
        any(&[[0.0f32; 3]; 3]),
        any(&mut float3[..]),
    ));

    // World-space triangles through every mapping, and the Mapping slice adapter.
    if let Ok(t) = Triangle::new(any([[0.0f32; 3]; 3])) {
        keep((t.area(), t.pdf(), t.is_degenerate(), t.vertices()));
        keep(t.sample::<BasuOwen>(any(0)));
        keep(t.sample::<BasuOwen64>(any(0)));
        keep(t.sample::<SquareRoot>(any([0; 2])));
        keep(t.sample::<LowDistortion>(any([0; 2])));
        keep(t.invert::<BasuOwen>(any([0.0; 3])));
        keep(t.barycentric::<Barycentric64>(any([0.0; 3])));
        keep(t.invert::<BasuOwen64>(any([0.0; 3])));
        keep(t.invert::<SquareRoot>(any([0.0; 3])));
        keep(t.invert::<LowDistortion>(any([0.0; 3])));
        let mut world = [[0.0f32; 3]; 4];
        keep(t.sample_slice::<BasuOwen>(any(&[0u32; 4][..]), any(&mut world[..])));
        keep(t.invert_slice::<SquareRoot>(any(&world[..]), any(&mut [[0u32; 2]; 4][..])));
        let samples = if any(false) {
            TwoDimensionalSamples::PbrtStyle
        } else {
            TwoDimensionalSamples::FreshNets
        };
        keep(LightGeometry::new(&t, any([0.0; 3]), any([0.0; 3])).choose(samples));
    }
    if let Ok(t) = Triangle::new(any([[0.0f32; 2]; 3])) {
        keep(t.sample::<BasuOwen>(any(0)));
        keep(t.invert::<BasuOwen>(any([0.0; 2])));
    }
    let ft = FixedTriangle::new(any([[0i32; 3]; 3]));
    keep((ft.area(), ft.pdf(), ft.vertices()));
    keep(ft.sample::<BasuOwen>(any(0)));
    keep(ft.sample::<LowDistortion>(any([0; 2])));
    keep(ft.invert::<BasuOwen>(any([0; 3])));
    keep(ft.invert::<BasuOwen64>(any([0; 3])));
    keep(ft.sample::<BasuOwen64>(any(0)));
    let mut fixed_world = [[0i32; 3]; 4];
    keep(ft.sample_slice::<LowDistortion>(any(&[[0u32; 2]; 4][..]), any(&mut fixed_world[..])));
    keep(ft.invert_slice::<BasuOwen>(any(&fixed_world[..]), any(&mut [0u32; 4][..])));
    keep((Barycentric::default(), Barycentric64::default()));
    keep((
        ft.is_degenerate(),
        ft.barycentric::<Barycentric>(any([0; 3])),
    ));
    keep(trisample::Point::combine_fixed(
        any(Barycentric64::from_f64(0.5, 0.25)),
        &any([[0i32; 3]; 3]),
    ));
    keep(Barycentric::from_f64(any(0.0), any(0.0)));
    keep(Barycentric::from_f32(any(0.0), any(0.0)));
    keep(Barycentric64::from_f64(any(0.0), any(0.0)));
    keep((p.to_f32(), p.to_f64()));
    keep(<BasuOwen as trisample::Mapping>::sample_slice(
        any(&samples[..]),
        any(&mut points[..]),
    ));
    keep(<SquareRoot as trisample::Mapping>::invert_slice(
        any(&points[..]),
        any(&mut pairs[..]),
    ));
    keep(write!(Sink, "{}", Error::from(TriangleError::NonFinite)));

    // Meshes, f32 and i32 positions.
    mesh_calls::<[f32; 3]>(any(&[[0.0f32; 3]; 4][..]));
    mesh_calls::<[i32; 3]>(any(&[[0i32; 3]; 4][..]));
    keep(mesh::table_len(any(0)));
    display(Error::from(MeshError::ZeroArea));

    // Generators.
    let mut rng = Pcg32::new(any(0), any(0));
    keep(Pcg32::from_seed(any(0)));
    keep(rng.next_u32());
    keep(rng.next_below(any(0)));
    keep(rng.next());
    keep((hash32(any(0)), hash32_pair(any(0), any(0))));
    keep((van_der_corput_base2(any(0)), van_der_corput_base4(any(0))));
    keep((cranley_patterson(any(0), any(0)), digit_xor(any(0), any(0))));
    keep((owen_base2(any(0), any(0)), owen_base4(any(0), any(0))));
    let r = randomization();
    keep((r.apply(any(0)), r.for_dimension(any(0))));
    keep((sobol_dimension1(any(0)), sobol02(any(0))));
    keep((
        VanDerCorput2::new(),
        VanDerCorput4::new(),
        Sobol02::new(),
        Sobol02::owen(any(0)),
    ));
    sequence(VanDerCorput2::randomized(r));
    sequence(VanDerCorput4::randomized(r));
    sequence(Sobol02::randomized(r));
    keep(
        Pcg32::from_seed(any(0))
            .take(any(0))
            .collect_heapless::<4>(),
    );

    let mut s1 = Stratified1d::new(any(0), rng.clone());
    keep(s1.next());
    keep(Stratified1d::points_into(
        any(&mut samples[..]),
        rng.clone(),
    ));
    let mut s2 = Stratified2d::new(any(0), any(0), rng.clone());
    keep(s2.next());
    keep(Stratified2d::points_into(
        any(&mut pairs[..]),
        any(0),
        any(0),
        rng.clone(),
    ));
    let mut r1 = Random1d(rng.clone());
    keep(r1.next());
    keep(r1.fill(any(&mut samples[..])));
    let mut r2 = Random2d(rng.clone());
    keep(r2.next());
    keep(r2.fill(any(&mut pairs[..])));
    keep(Stratified1d::new(any(4), rng.clone()).fill(any(&mut samples[..])));
    keep(Stratified2d::new(any(2), any(2), rng.clone()).collect_heapless::<4>());
    keep(
        VanDerCorput4::new()
            .iter_from(any(0))
            .fill(any(&mut samples[..])),
    );

    let variant = if any(false) {
        Variant::Pmj02Bn
    } else {
        Variant::Pmj02
    };
    let mut scratch = any([0u32; 64]);
    let mut pmj_out = any([[0u32; 2]; 16]);
    keep(pmj::scratch_words(any(0), variant));
    keep(pmj::points_into(
        any(&mut pmj_out[..]),
        any(&mut scratch[..]),
        variant,
        any(0),
    ));
    keep(pmj::toroidal_d2(any([0; 2]), any([0; 2])));
    if let Ok(mut it) = Pmj02Iter::new(
        any(&mut pmj_out[..]),
        any(&mut scratch[..]),
        variant,
        any(0),
    ) {
        keep(it.next());
        keep(it.error());
        keep(it.points().len());
    }

    keep(Pmj02BnSampler::tables_into(
        any(&mut pmj_out[..]),
        any(&mut scratch[..]),
        any(2),
        any(0),
    ));
    if let Ok(sampler) = Pmj02BnSampler::new(any(&pmj_out[..]), any(2), any(0)) {
        keep(sampler.set_len());
        keep(
            sampler
                .pixel_2d(any([0; 2]), any(0))
                .fill(any(&mut pairs[..])),
        );
        keep(
            sampler
                .pixel_1d(any([0; 2]), any(0), any(16))
                .fill(any(&mut samples[..])),
        );
    }
    keep(permutation_element(any(0), any(16), any(0)));

    keep(blue_noise_rank(any(0), any(0), any(0)));
    keep(blue_noise_offset(any(0), any(0), any(0)));
    fill_blue_noise_row(any(0), any(0), any(0), any(&mut samples[..]));
    keep(white_noise_offset(any(0), any(0), any(0), any(0)));
    if let Ok(mut lattice) = RotatedLattice::new(any(0)) {
        keep(lattice.scale_bits());
        keep(lattice.len());
        keep(lattice.next());
    }
    keep(RotatedLattice::points_into(any(&mut points[..])));

    // Spherical triangles from any directions.
    let v = any([[0.0f32; 3]; 3]);
    for t in [
        SphericalTriangle::new([v[0], v[1], v[2]]),
        SphericalTriangle::new_precise([v[0], v[1], v[2]]),
    ]
    .into_iter()
    .flatten()
    {
        keep((t.vertices(), t.solid_angle(), t.uses_planar_fallback()));
        keep((
            t.uses_hemisphere_fallback(),
            t.is_degenerate(),
            t.hemisphere_deficit(),
            t.uses_f32_fast_path(),
        ));
        keep(t.sample(any([0u32; 2])));
        keep(t.sample_f32(any([0.0; 2])));
        keep(t.invert(any([0.0; 3])));
        keep(t.invert_f32(any([0.0; 3])));
        keep(t.pdf(any([0.0; 3])));
        keep(t.sample_basu_owen(any(0)));
        keep(t.invert_basu_owen(any([0.0; 3])));
        let mut dirs = any([[0.0f32; 3]; 8]);
        keep(t.sample_slice(any(&[[0u32; 2]; 8][..]), any(&mut dirs[..])));
        keep(t.sample_f32_slice(any(&[[0.0f32; 2]; 8][..]), any(&mut dirs[..])));
        keep(t.sample_basu_owen_slice(any(&samples[..]), any(&mut dirs[..])));
    }

    // Triangle lights as pbrt-v4 samples them (light_sampling), on any inputs.
    keep(sample_bilinear(any([0.0; 2]), any([0.0; 4])));
    keep(invert_bilinear(any([0.0; 2]), any([0.0; 4])));
    keep(bilinear_pdf(any([0.0; 2]), any([0.0; 4])));
    if let Ok(t) = Triangle::new(any(v)) {
        let light = TriangleLightSampler::new(&t, any([0.0; 3]), any([0.0; 3]));
        keep((light.strategy(), light.solid_angle(), light.weights()));
        keep(light.sample(any([0.0; 2])));
        keep(light.sample_basu_owen(any(0)));
        keep(light.pdf(any([0.0; 3])));
    }

    // Error messages.
    if let Err(e) = <trisample::BasuOwen as trisample::Mapping>::sample_slice(
        any(&[0u32; 1][..]),
        any(&mut points[..]),
    ) {
        display(e);
    }
    if let Err(e) = Barycentric::from_b0_b1(any(U0F32::ZERO), any(U0F32::ZERO)) {
        display(e);
    }
    if let Err(e) = VanDerCorput2::new()
        .iter_from(0)
        .take(any(9))
        .collect_heapless::<1>()
    {
        display(e);
    }
    if let Err(e) = SphericalTriangle::new([v[0], v[1], v[2]]) {
        display(e);
    }
    if let Err(e) = SphericalTriangle::new_precise([v[0], v[1], v[2]]) {
        display(e);
    }
    if let Err(e) = pmj::points_into(
        any(&mut pmj_out[..]),
        any(&mut scratch[..]),
        variant,
        any(0),
    ) {
        display(e);
    }

    #[cfg(feature = "deliberate-panic")]
    keep(any(None::<u32>).unwrap());
}

fn mesh_calls<V: mesh::Vertex>(positions: &[V]) {
    keep(positions.first().map(mesh::Vertex::is_finite));
    let indices = any(&[[0u32, 1, 2], [1, 2, 3], [0, 0, 3]][..]);
    let mut table = any([0u64; 3]);
    match Mesh::new(positions, indices, any(&mut table[..])) {
        Ok(m) => {
            keep((m.triangle_count(), m.total_area(), m.pdf(), m.table()));
            keep((m.weight(any(0)), m.digits(any(0)), m.min_digits()));
            keep(m.triangle(any(0)));
            keep(m.locate(any(0)));
            let s = m.sample(any(0));
            keep(s);
            keep(m.sample_triangle(any(0), any(0)));
            let mut out = any([s; 8]);
            keep(m.sample_slice(any(&[0u64; 8][..]), any(&mut out[..])));
            let mut counts = any([0u64; 3]);
            keep(m.apportion(any(0), any(&mut counts[..])));
            let exact = m.sample_exact(any(0), any(0), any(&mut counts[..]), any(&mut out[..]));
            if let Err(e) = exact {
                display(e);
            }
        }
        Err(e) => display(e),
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn _start() -> ! {
    loop {
        exercise();
    }
}

#[cfg(feature = "locate")]
#[panic_handler]
#[inline(never)]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {
        keep(0);
    }
}

#[cfg(not(feature = "locate"))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    unsafe extern "C" {
        fn trisample_panic_is_reachable() -> !;
    }
    // SAFETY: never runs; the symbol does not exist, so the program only links when
    // the optimiser has proven this handler unreachable.
    unsafe { trisample_panic_is_reachable() }
}
