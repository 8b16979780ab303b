//! Every length and generator error the crate builds, with its fields checked against a
//! case whose right answer is written out by hand (not read back from the crate): an
//! error that names the wrong lengths, or swaps them, fails here. `LengthError`'s
//! contract (src/batch.rs): `needed` is what the call needs, `given` what it got.

use trisample::generators::lattice::{MAX_COUNT, RotatedLattice};
use trisample::generators::pmj::{self, PmjError, Variant};
use trisample::generators::pmj02bn_sampler::Pmj02BnSampler;
use trisample::generators::radical_inverse::VanDerCorput4;
use trisample::generators::random::Pcg32;
use trisample::generators::sobol::Sobol02;
use trisample::generators::stratified::{Random1d, Stratified2d};
use trisample::generators::{GeneratorError, IteratorExt, Sequence};
use trisample::mesh::{self, Mesh};
use trisample::spherical::SphericalTriangle;
use trisample::{
    Barycentric, BasuOwen, Error, LengthError, Mapping, MeshError, SquareRoot, basu_owen, vertices,
};

const fn len(needed: usize, given: usize) -> LengthError {
    LengthError { needed, given }
}

fn point() -> Barycentric {
    Barycentric::from_bits(1 << 30, 1 << 30, 1 << 31).unwrap()
}

#[test]
fn batch_forms_name_the_input_length_as_needed_and_the_output_length_as_given() {
    let mut out = [point(); 3];
    assert_eq!(BasuOwen::sample_slice(&[0u32; 5], &mut out), Err(len(5, 3)));
    assert_eq!(
        SquareRoot::sample_slice(&[[0u32; 2]; 2], &mut out),
        Err(len(2, 3))
    );
    let mut words = [0u32; 4];
    assert_eq!(BasuOwen::invert_slice(&out, &mut words), Err(len(3, 4)));
    let (mut a, mut b, mut c) = ([0u32; 7], [0u32; 7], [0u32; 6]);
    // The first output whose length is off is the one reported.
    assert_eq!(
        basu_owen::sample_slice_soa(&[0u32; 7], [&mut a, &mut b, &mut c]),
        Err(len(7, 6))
    );
    let mut f = [[0f32; 3]; 1];
    assert_eq!(
        basu_owen::sample_f32_slice(&[0.5f32; 2], &mut f),
        Err(len(2, 1))
    );
    let tri = [[0i32, 0], [10, 0], [0, 10]];
    let mut pts = [[0i32; 2]; 4];
    assert_eq!(vertices::point_slice(&out, &tri, &mut pts), Err(len(3, 4)));
    let ftri = [[0f32, 0.0], [1.0, 0.0], [0.0, 1.0]];
    let mut fpts = [None; 0];
    assert_eq!(
        vertices::point_f32_slice(&[[0.25f32; 3]; 2], &ftri, &mut fpts),
        Err(len(2, 0))
    );
    let s = SphericalTriangle::new([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]).unwrap();
    let mut dirs = [[0f32; 3]; 2];
    assert_eq!(
        s.sample_slice(&[[1u32 << 31; 2]; 3], &mut dirs),
        Err(len(3, 2))
    );
    assert_eq!(
        s.sample_f32_slice(&[[0.5f32; 2]; 3], &mut dirs),
        Err(len(3, 2))
    );
    assert_eq!(
        s.sample_basu_owen_slice(&[1u32; 1], &mut dirs),
        Err(len(1, 2))
    );
}

#[test]
fn mesh_errors_name_the_table_counts_and_output_lengths() {
    let positions = [
        [0.0f32, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
    ];
    let indices = [[0u32, 1, 2], [0, 2, 3]];
    let mut short = [0u64; 1];
    assert_eq!(
        Mesh::new(&positions, &indices, &mut short).err(),
        Some(MeshError::Length(len(2, 1)))
    );
    let mut table = [0u64; mesh::table_len(2)];
    let m = Mesh::new(&positions, &indices, &mut table).unwrap();
    let sample = m.sample(0);
    let mut out = [sample; 2];
    assert_eq!(m.sample_slice(&[0u64; 3], &mut out), Err(len(3, 2)));
    let mut counts = [0u64; 1];
    assert_eq!(
        m.apportion(10, &mut counts),
        Err(MeshError::Length(len(2, 1)))
    );
    // 5 points into 2 slots: the count is what is needed.
    let mut counts = [0u64; 2];
    assert_eq!(
        m.sample_exact(5, 0, &mut counts, &mut out),
        Err(MeshError::Length(len(5, 2)))
    );
    // A count beyond usize fits no buffer: it saturates (on a 64-bit host, u64::MAX).
    assert_eq!(
        m.sample_exact(u64::MAX, 0, &mut counts, &mut out),
        Err(MeshError::Length(len(
            usize::try_from(u64::MAX).unwrap_or(usize::MAX),
            2
        )))
    );
}

#[test]
fn generator_errors_name_the_count_the_capacity_and_what_was_produced() {
    // 3 x 4 strata into 11 slots.
    let mut out = [[0u32; 2]; 11];
    assert_eq!(
        Stratified2d::points_into(&mut out, 3, 4, Pcg32::from_seed(1)),
        Err(GeneratorError::Length(len(12, 11)))
    );
    // 9 points into a capacity of 8: needed is N + 1 (the count is not known sooner).
    assert_eq!(
        Random1d(Pcg32::from_seed(1))
            .take(9)
            .collect_heapless::<8>(),
        Err(GeneratorError::Length(len(9, 8)))
    );
    assert_eq!(
        VanDerCorput4::new()
            .iter_from(0)
            .take(20)
            .collect_heapless::<16>(),
        Err(GeneratorError::Length(len(17, 16)))
    );
    // Indices and outputs of different lengths.
    let mut pts = [0u32; 2];
    assert_eq!(
        VanDerCorput4::new().points_at(&[1, 2, 3], &mut pts),
        Err(len(3, 2))
    );
    // A range past u32::MAX: 3 points from index 2^32 - 2.
    let mut three = [[0u32; 2]; 3];
    assert_eq!(
        Sobol02::new().points_from(u32::MAX - 1, &mut three),
        Err(GeneratorError::IndexOverflow)
    );
    // The last two indices fill two of five slots.
    let mut five = [0u32; 5];
    assert_eq!(
        VanDerCorput4::new().iter_from(u32::MAX - 1).fill(&mut five),
        Err(GeneratorError::Ended { produced: 2 })
    );
    assert_eq!(
        RotatedLattice::new(3).unwrap().fill(&mut [point(); 4]),
        Err(GeneratorError::Ended { produced: 3 })
    );
    assert_eq!(
        RotatedLattice::new(MAX_COUNT + 1).err(),
        Some(GeneratorError::IndexOverflow)
    );
}

#[test]
fn pmj02bn_sampler_names_the_next_whole_length_as_needed_and_the_tables_as_given() {
    let t = [[0u32; 2]; 10];
    // 10 points in 3 sets: 12 would be 4 per set.
    assert_eq!(
        Pmj02BnSampler::new(&t, 3, 0).err(),
        Some(GeneratorError::Length(len(12, 10)))
    );
    // 10 points in 4 sets: 12 again (3 per set).
    assert_eq!(
        Pmj02BnSampler::new(&t, 4, 0).err(),
        Some(GeneratorError::Length(len(12, 10)))
    );
    // No tables at all in 2 sets: 2, one point per set.
    assert_eq!(
        Pmj02BnSampler::new(&[], 2, 0).err(),
        Some(GeneratorError::Length(len(2, 0)))
    );
    // No sets: no length will do.
    assert_eq!(
        Pmj02BnSampler::new(&t, 0, 0).err(),
        Some(GeneratorError::Length(len(0, 10)))
    );
    // The message says the same, the right way round.
    assert_eq!(
        Error::from(Pmj02BnSampler::new(&t, 3, 0).unwrap_err()).to_string(),
        "a buffer of 10 elements where 12 are needed"
    );
}

#[test]
fn pmj_errors_name_the_count_and_the_scratch_lengths() {
    let mut out = [[0u32; 2]; 16];
    let mut scratch = [0u32; 1];
    let needed = pmj::scratch_words(16, Variant::Pmj02Bn);
    assert!(needed > 1, "pmj02bn at 16 points needs scratch");
    assert_eq!(
        pmj::points_into(&mut out, &mut scratch, Variant::Pmj02Bn, 0),
        Err(PmjError::Length(len(needed, 1)))
    );
    assert_eq!(
        pmj::points_into(&mut out[..12], &mut scratch, Variant::Pmj02, 0),
        Err(PmjError::UnsupportedCount(12))
    );
    // 24 points in 2 sets: 12 per set is not a power of two.
    let mut tables = [[0u32; 2]; 24];
    assert_eq!(
        Pmj02BnSampler::tables_into(&mut tables, &mut scratch, 2, 0),
        Err(PmjError::UnsupportedCount(12))
    );
    assert_eq!(
        Pmj02BnSampler::tables_into(&mut tables[..16], &mut scratch, 1, 0),
        Err(PmjError::Length(len(needed, 1)))
    );
    assert_eq!(
        Pmj02BnSampler::tables_into(&mut tables, &mut scratch, 0, 0),
        Err(PmjError::UnsupportedCount(0))
    );
}
