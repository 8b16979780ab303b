//! The pbrt-style sampler against independent constructions: the permutation is a
//! bijection (sorted, it is `0..n`), the 1-D samples are pbrt's `(perm(i) + δ) / spp`
//! as a set, which for `spp = 4^k` is the crate's base-4 van der Corput with a
//! Cranley–Patterson rotation by `δ / spp`, and the 2-D samples are the shared table
//! toroidally shifted, a (0, 2)-net on the torus at every power-of-two prefix.

use trisample::LengthError;
use trisample::generators::GeneratorError;
use trisample::generators::IteratorExt as _;
use trisample::generators::Sequence as _;
use trisample::generators::blue_noise::blue_noise_offset;
use trisample::generators::pmj::{self, PmjError, Variant};
use trisample::generators::pmj02bn_sampler::{Pmj02BnSampler, permutation_element};
use trisample::generators::radical_inverse::VanDerCorput4;
use trisample::generators::scramble::Randomization;

fn tables(sets: usize, len: usize, seed: u32) -> Vec<[u32; 2]> {
    let mut t = vec![[0u32; 2]; sets * len];
    let mut scratch = vec![0u32; pmj::scratch_words(len, Variant::Pmj02Bn)];
    Pmj02BnSampler::tables_into(&mut t, &mut scratch, sets, seed).unwrap();
    t
}

#[test]
fn permutation_element_is_a_bijection_of_0_to_n() {
    let ns: Vec<u32> = (0..=70)
        .chain([100, 255, 256, 257, 1000, 4096, 5000])
        .collect();
    for n in ns {
        for hash in [0u32, 1, 0xdead_beef, 0x8000_0000, u32::MAX] {
            let mut v: Vec<u32> = (0..n).map(|i| permutation_element(i, n, hash)).collect();
            v.sort_unstable();
            let expected: Vec<u32> = (0..n).collect();
            assert_eq!(v, expected, "n = {n}, hash = {hash:#x}");
        }
    }
    // Out-of-range indices reduce modulo n; n = 0 gives 0.
    assert_eq!(
        permutation_element(13, 10, 5),
        permutation_element(3, 10, 5)
    );
    assert_eq!(permutation_element(7, 0, 5), 0);
}

#[test]
fn permutations_differ_between_hashes() {
    // A random order: two hashes give the same permutation of 64 elements with
    // probability 1/64!, so any two of these must differ.
    let perms: Vec<Vec<u32>> = (0..8u32)
        .map(|h| {
            (0..64)
                .map(|i| permutation_element(i, 64, h.wrapping_mul(0x9e37_79b9)))
                .collect()
        })
        .collect();
    for a in 0..perms.len() {
        for b in a + 1..perms.len() {
            assert_ne!(perms[a], perms[b]);
        }
    }
}

#[test]
fn one_dimensional_samples_are_pbrts_strata_with_the_blue_noise_offset() {
    let t = tables(1, 16, 1);
    let sampler = Pmj02BnSampler::new(&t, 1, 9).unwrap();
    for spp in [1u32, 2, 3, 5, 7, 16, 100, 1000] {
        for (pixel, dim) in [([0, 0], 0), ([3, 7], 2), ([63, 64], 5)] {
            let delta = blue_noise_offset(pixel[0], pixel[1], dim);
            let mut got: Vec<u32> = sampler.pixel_1d(pixel, dim, spp).collect();
            assert_eq!(got.len(), spp as usize);
            got.sort_unstable();
            // pbrt: (j + δ/2^32) / spp in exact rationals, floored to 0.32 fixed point.
            for (j, &g) in got.iter().enumerate() {
                let exact = (u128::from(j as u32) << 32 | u128::from(delta)) / u128::from(spp);
                assert_eq!(u128::from(g), exact, "spp {spp}, stratum {j}");
            }
        }
    }
}

#[test]
fn at_powers_of_four_the_set_is_rotated_base_4_van_der_corput() {
    let t = tables(1, 16, 1);
    let sampler = Pmj02BnSampler::new(&t, 1, 3).unwrap();
    for k in 0..6 {
        let spp = 1u32 << (2 * k);
        for pixel in [[0u32, 0], [11, 40], [1000, 3]] {
            let delta = blue_noise_offset(pixel[0], pixel[1], 2);
            let mut got: Vec<u32> = sampler.pixel_1d(pixel, 2, spp).collect();
            let rotation = Randomization::CranleyPatterson(delta >> (2 * k));
            let mut vdc = vec![0u32; spp as usize];
            VanDerCorput4::randomized(rotation)
                .points_from(0, &mut vdc)
                .unwrap();
            got.sort_unstable();
            vdc.sort_unstable();
            assert_eq!(got, vdc, "spp {spp}, pixel {pixel:?}");
        }
    }
}

#[test]
fn two_dimensional_samples_are_the_shared_table_shifted_and_stay_a_toroidal_net() {
    let len = 256;
    let t = tables(3, len, 42);
    let sampler = Pmj02BnSampler::new(&t, 3, 0).unwrap();
    for (dim, set) in [(0u32, 0usize), (1, 0), (2, 1), (4, 2), (6, 0), (9, 1)] {
        let pixel = [5u32, 9];
        let shift = [
            blue_noise_offset(pixel[0], pixel[1], dim),
            blue_noise_offset(pixel[0], pixel[1], dim + 1),
        ];
        let got: Vec<[u32; 2]> = sampler.pixel_2d(pixel, dim).collect();
        assert_eq!(got.len(), len);
        for (g, p) in got.iter().zip(&t[set * len..(set + 1) * len]) {
            assert_eq!(g[0].wrapping_sub(shift[0]), p[0]);
            assert_eq!(g[1].wrapping_sub(shift[1]), p[1]);
        }
        // Every power-of-two prefix: one point in each elementary box of area 1/n of
        // the grid moved by the shift (boxes wrap around the torus).
        for m in 0..=8u32 {
            let n = 1usize << m;
            for a in 0..=m {
                let mut seen = vec![false; n];
                for g in &got[..n] {
                    let x = g[0].wrapping_sub(shift[0]);
                    let y = g[1].wrapping_sub(shift[1]);
                    let cx = if a == 0 { 0 } else { (x >> (32 - a)) as usize };
                    let cy = if a == m {
                        0
                    } else {
                        (y >> (32 - (m - a))) as usize
                    };
                    let cell = (cy << a) | cx;
                    assert!(!seen[cell], "dim {dim}: prefix {n}, box {a}x{}", m - a);
                    seen[cell] = true;
                }
            }
        }
    }
}

#[test]
fn misuse_is_an_error_not_a_panic() {
    let t = tables(2, 4, 0);
    // 8 points: no sets fit no length; 3 sets need 9 (3 each); 1 set of none needs 1.
    let length = |needed, given| Err(GeneratorError::Length(LengthError { needed, given }));
    assert_eq!(Pmj02BnSampler::new(&t, 0, 0).map(|_| ()), length(0, 8));
    assert_eq!(Pmj02BnSampler::new(&t, 3, 0).map(|_| ()), length(9, 8));
    assert_eq!(Pmj02BnSampler::new(&[], 1, 0).map(|_| ()), length(1, 0));
    let sampler = Pmj02BnSampler::new(&t, 2, 0).unwrap();
    assert_eq!(sampler.set_len(), 4);
    let mut five = [[0u32; 2]; 5];
    assert!(sampler.pixel_2d([0, 0], 0).fill(&mut five).is_err());
    assert_eq!(sampler.pixel_1d([0, 0], 0, 0).count(), 0);
    let mut odd = vec![[0u32; 2]; 6];
    let mut scratch = vec![0u32; 64];
    assert_eq!(
        Pmj02BnSampler::tables_into(&mut odd, &mut scratch, 2, 0),
        Err(PmjError::UnsupportedCount(3))
    );
    assert!(Pmj02BnSampler::tables_into(&mut odd, &mut scratch, 0, 0).is_err());
    let mut big = vec![[0u32; 2]; 64];
    assert!(matches!(
        Pmj02BnSampler::tables_into(&mut big, &mut [0u32; 1], 1, 0),
        Err(PmjError::Length(_))
    ));
}
