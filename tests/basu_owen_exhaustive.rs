//! Properties checked on every one of the 2^32 inputs (and 10^8 of the 64-bit ones),
//! and the slice form against the scalar form on every input.
//!
//! The work is split over all available cores; with the test profile's opt-level 3 it
//! takes seconds. Under Miri a strided subset is checked instead.

use std::thread;
use trisample::{Barycentric, basu_owen};

/// Run `check` over `0..=u32::MAX` (stepping by `stride`) on every core.
fn for_all_u32(stride: u64, check: impl Fn(u32) + Sync) {
    let threads = thread::available_parallelism().map_or(2, |n| n.get()) as u64;
    let total = 1u64 << 32;
    let chunk = total.div_ceil(threads);
    thread::scope(|s| {
        for t in 0..threads {
            let check = &check;
            s.spawn(move || {
                let mut u = t * chunk;
                let end = ((t + 1) * chunk).min(total);
                while u < end {
                    check(u as u32);
                    u += stride;
                }
            });
        }
    });
}

#[test]
fn all_u32_round_trip_sum_to_one_and_stay_strictly_inside() {
    let stride = if cfg!(miri) { (1 << 32) / 64 + 1 } else { 1 };
    for_all_u32(stride, |u| {
        let b = basu_owen::sample(u);
        let [b0, b1, b2] = b.to_bits();
        // Strictly inside the triangle: no coordinate is 0 (none can be 1 in U0.32).
        assert!(b0 != 0 && b1 != 0 && b2 != 0, "u = {u:#x} on the boundary");
        // The sum is exactly one, as a 33-bit integer.
        assert_eq!(
            u64::from(b0) + u64::from(b1) + u64::from(b2),
            1 << 32,
            "u = {u:#x}"
        );
        assert_eq!(basu_owen::invert(b), u, "round trip failed for u = {u:#x}");
    });
}

#[test]
fn a_hundred_million_u64_round_trip_sum_to_one_and_stay_strictly_inside() {
    let n: u64 = if cfg!(miri) { 64 } else { 100_000_000 };
    let threads = thread::available_parallelism().map_or(2, |n| n.get()) as u64;
    thread::scope(|s| {
        for t in 0..threads {
            s.spawn(move || {
                // A Weyl sequence with an odd golden-ratio increment visits distinct u64s
                // spread over the whole range; the first few hit the extremes.
                let mut u = t.wrapping_mul(0x9e37_79b9_7f4a_7c15);
                for i in (t..n).step_by(threads as usize) {
                    let input = match i {
                        0 => 0,
                        1 => u64::MAX,
                        _ => u,
                    };
                    let b = basu_owen::sample_64(input);
                    let [b0, b1, b2] = b.to_bits();
                    assert!(b0 != 0 && b1 != 0 && b2 != 0, "u = {input:#x}");
                    assert_eq!(u128::from(b0) + u128::from(b1) + u128::from(b2), 1 << 64);
                    assert_eq!(basu_owen::invert_64(b), input, "u = {input:#x}");
                    u = u.wrapping_add(threads.wrapping_mul(0x9e37_79b9_7f4a_7c15));
                }
            });
        }
    });
}

#[test]
fn the_slice_form_equals_the_scalar_map_on_all_u32() {
    // sample_slice and sample_slice_soa compute in blocks with 16-bit lanes
    // (forward.rs): the same bits as sample, on every input. Batches of 4,099 (not a multiple of the block) so that
    // short last blocks are covered at every offset.
    // Under Miri, short batches: the interpreter runs about a thousand times slower.
    const BATCH: u64 = if cfg!(miri) { 131 } else { 4_099 };
    let threads = thread::available_parallelism().map_or(2, |n| n.get()) as u64;
    let total = 1u64 << 32;
    let step = if cfg!(miri) { total / 8 } else { BATCH };
    let chunk = total.div_ceil(threads);
    thread::scope(|s| {
        for t in 0..threads {
            s.spawn(move || {
                let mut inputs = Vec::with_capacity(BATCH as usize);
                let mut out = vec![Barycentric::CENTROID; BATCH as usize];
                let mut soa = [(); 3].map(|()| vec![0u32; BATCH as usize]);
                let mut start = t * chunk;
                let end = ((t + 1) * chunk).min(total);
                while start < end {
                    let n = BATCH.min(end - start);
                    inputs.clear();
                    inputs.extend((start..start + n).map(|u| u as u32));
                    let out = &mut out[..n as usize];
                    <trisample::BasuOwen as trisample::Mapping>::sample_slice(&inputs, out)
                        .unwrap();
                    let [s0, s1, s2] = &mut soa;
                    let n = n as usize;
                    basu_owen::sample_slice_soa(
                        &inputs,
                        [&mut s0[..n], &mut s1[..n], &mut s2[..n]],
                    )
                    .unwrap();
                    for (i, (&u, b)) in inputs.iter().zip(out.iter()).enumerate() {
                        let expected = basu_owen::sample(u);
                        assert_eq!(*b, expected, "u = {u:#x}");
                        assert_eq!([s0[i], s1[i], s2[i]], expected.to_bits(), "soa, u = {u:#x}");
                    }
                    start += step;
                }
            });
        }
    });
}

#[test]
fn the_f32_slice_form_equals_the_scalar_map_on_every_f32_below_one() {
    // sample_f32_slice uses the blocked form and a division-free conversion (float.rs):
    // the same bits as sample_f32 on every f32 in [0, 1) (bit patterns 0 ..
    // 0x3f80_0000) and on the special values.
    const BATCH: u32 = if cfg!(miri) { 131 } else { 4_099 };
    let end = 1.0f32.to_bits();
    let threads = thread::available_parallelism().map_or(2, |n| n.get()) as u32;
    let step = if cfg!(miri) { end / 8 } else { BATCH };
    let chunk = end.div_ceil(threads);
    thread::scope(|s| {
        for t in 0..threads {
            s.spawn(move || {
                let mut inputs = Vec::with_capacity(BATCH as usize);
                let mut out = vec![[0.0f32; 3]; BATCH as usize + 8];
                let mut start = t * chunk;
                let stop = ((t + 1) * chunk).min(end);
                while start < stop {
                    let n = BATCH.min(stop - start);
                    inputs.clear();
                    inputs.extend((start..start + n).map(f32::from_bits));
                    if t == 0 && start == 0 {
                        inputs.extend([f32::NAN, -0.0, -1.0, 1.0, 2.0, f32::INFINITY]);
                        inputs.push(f32::NEG_INFINITY);
                    }
                    let out = &mut out[..inputs.len()];
                    basu_owen::sample_f32_slice(&inputs, out).unwrap();
                    for (&u, b) in inputs.iter().zip(out.iter()) {
                        assert_eq!(
                            b.map(f32::to_bits),
                            basu_owen::sample_f32(u).map(f32::to_bits),
                            "u = {u:e}"
                        );
                    }
                    start += step;
                }
            });
        }
    });
}
