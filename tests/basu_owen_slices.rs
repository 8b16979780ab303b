//! The slice forms are the scalar forms applied element-wise, and refuse mismatched
//! lengths without writing.

mod common;

use trisample::{Barycentric, Barycentric64, LengthError, basu_owen};

#[test]
fn slices_equal_the_scalar_map_element_wise() {
    let samples: Vec<u32> = common::random_u32s(5, 1000).chain([0, u32::MAX]).collect();
    let mut points = vec![Barycentric::CENTROID; samples.len()];
    <trisample::BasuOwen as trisample::Mapping>::sample_slice(&samples, &mut points).unwrap();
    for (&u, p) in samples.iter().zip(&points) {
        assert_eq!(*p, basu_owen::sample(u));
    }
    let mut back = vec![0u32; samples.len()];
    <trisample::BasuOwen as trisample::Mapping>::invert_slice(&points, &mut back).unwrap();
    assert_eq!(back, samples);

    let floats: Vec<f32> = samples
        .iter()
        .map(|&u| trisample::sample_to_f32(u))
        .chain([f32::NAN, 1.0, -1.0])
        .collect();
    let mut out = vec![[0.0f32; 3]; floats.len()];
    basu_owen::sample_f32_slice(&floats, &mut out).unwrap();
    for (&u, o) in floats.iter().zip(&out) {
        assert_eq!(
            o.map(f32::to_bits),
            basu_owen::sample_f32(u).map(f32::to_bits)
        );
    }

    let wide: Vec<u64> = samples
        .iter()
        .map(|&u| u64::from(u) << 32 | u64::from(!u))
        .collect();
    let mut wide_points = vec![basu_owen::sample_64(0); wide.len()];
    <trisample::BasuOwen64 as trisample::Mapping>::sample_slice(&wide, &mut wide_points).unwrap();
    let mut wide_back = vec![0u64; wide.len()];
    <trisample::BasuOwen64 as trisample::Mapping>::invert_slice(&wide_points, &mut wide_back)
        .unwrap();
    assert_eq!(wide_back, wide);
}

#[test]
fn mismatched_lengths_are_refused_and_nothing_is_written() {
    let sentinel = basu_owen::sample(12345);
    let mut out = [sentinel; 3];
    assert_eq!(
        <trisample::BasuOwen as trisample::Mapping>::sample_slice(&[1, 2], &mut out),
        Err(LengthError {
            needed: 2,
            given: 3
        })
    );
    assert_eq!(out, [sentinel; 3]);
    let mut short = [0u32; 1];
    let points: [Barycentric; 2] = [sentinel; 2];
    assert_eq!(
        <trisample::BasuOwen as trisample::Mapping>::invert_slice(&points, &mut short),
        Err(LengthError {
            needed: 2,
            given: 1
        })
    );
    assert_eq!(short, [0]);
    let (mut x, mut y, mut z) = ([7u32; 2], [7u32; 3], [7u32; 2]);
    assert_eq!(
        basu_owen::sample_slice_soa(&[1, 2], [&mut x, &mut y, &mut z]),
        Err(LengthError {
            needed: 2,
            given: 3
        })
    );
    assert_eq!((x, y, z), ([7; 2], [7; 3], [7; 2]));
    let mut f = [[9.0f32; 3]; 0];
    assert_eq!(
        basu_owen::sample_f32_slice(&[0.5], &mut f),
        Err(LengthError {
            needed: 1,
            given: 0
        })
    );
    let mut w: [Barycentric64; 0] = [];
    assert!(<trisample::BasuOwen64 as trisample::Mapping>::sample_slice(&[], &mut w).is_ok());
    assert_eq!(
        LengthError {
            needed: 2,
            given: 1
        }
        .to_string(),
        "a buffer of 1 elements where 2 are needed"
    );
}
