//! `trisample::generators`: every generator with arbitrary seeds, counts and indices.

use trisample::LengthError;
use trisample::generators::pmj::{self, PmjError, Variant};
use trisample::generators::random::{Pcg32, hash32, hash32_pair};
use trisample::generators::stratified::{Random1d, Random2d, Stratified1d, Stratified2d};
use trisample::generators::{GeneratorError, IteratorExt};

/// PCG32 on any seed and stream: clones replay the same stream, the iterator is
/// `next_u32`, `from_seed` is stream `0xda3e39cb94b95bdb`, and `next_below(bound)` is
/// Lemire's rule checked from outside: below `bound` (0 for bound 0), equal to
/// `⌊x·bound / 2^32⌋` for the last word `x` drawn, every earlier word rejected because
/// `x·bound mod 2^32 < 2^32 mod bound`.
pub fn pcg32(seed: u64, stream: u64, bounds: &[u32]) {
    let mut rng = Pcg32::new(seed, stream);
    // from_seed takes the crate's u32 seed: the reference's default stream.
    assert_eq!(
        Pcg32::from_seed(seed as u32),
        Pcg32::new(u64::from(seed as u32), 0xda3e_39cb_94b9_5bdb)
    );
    let mut twin = rng.clone();
    assert_eq!(rng.next_u32(), twin.next().unwrap());
    for &bound in bounds {
        let before = rng.clone();
        let r = rng.next_below(bound);
        if bound == 0 {
            assert_eq!((r, &rng), (0, &before), "bound 0 draws nothing");
            continue;
        }
        assert!(r < bound);
        let threshold = (1u64 << 32) % u64::from(bound);
        let mut replay = before;
        for draws in 1.. {
            assert!(draws < 200, "next_below drew more than 200 words");
            let m = u64::from(replay.next_u32()) * u64::from(bound);
            if replay == rng {
                assert!(m % (1 << 32) >= threshold);
                assert_eq!(m >> 32, u64::from(r));
                break;
            }
            assert!(m % (1 << 32) < threshold, "an acceptable word was skipped");
        }
    }
}

/// `x^(-1) mod 2^32` for odd `x`, by Newton's iteration (each step doubles the correct
/// low bits; 5 steps from 3 correct bits give 96 > 32).
fn inverse_mod_2_32(a: u32) -> u32 {
    let mut x = a; // correct to 3 bits for odd a
    for _ in 0..5 {
        x = x.wrapping_mul(2u32.wrapping_sub(a.wrapping_mul(x)));
    }
    assert_eq!(a.wrapping_mul(x), 1);
    x
}

/// The inverse of `y = x ^ (x >> s)` for `s >= 1`: iterate the xor of shifted copies.
fn unxorshift(y: u32, s: u32) -> u32 {
    let mut x = y;
    let mut shift = s;
    while shift < 32 {
        x ^= y >> shift;
        shift += s;
    }
    x
}

/// `hash32` is a bijection: the published lowbias32 steps (xorshift 16, multiply by
/// `0x21f0aaad`, xorshift 15, multiply by `0x735a2d97`, xorshift 15) undone one by one
/// give `x` back; `hash32_pair(a, b)` is a bijection in `a` for fixed `b`.
pub fn hash(x: u32, other: u32, b: u32) {
    let mut y = hash32(x);
    y = unxorshift(y, 15);
    y = y.wrapping_mul(inverse_mod_2_32(0x735a_2d97));
    y = unxorshift(y, 15);
    y = y.wrapping_mul(inverse_mod_2_32(0x21f0_aaad));
    y = unxorshift(y, 16);
    assert_eq!(y, x);
    assert_eq!(hash32_pair(x, b) == hash32_pair(other, b), x == other);
}

/// Stratified 1-D: `count` samples, sample `i` in `[⌊i·2^32/n⌋, ⌊(i+1)·2^32/n⌋)` (the
/// first `take` checked, `count` arbitrary); `fill` gives the iterator's values.
pub fn stratified_1d(seed: u32, count: u32, take: u8) {
    let n = u64::from(count);
    let mut it = Stratified1d::new(count, Pcg32::from_seed(seed));
    for i in 0..u64::from(take).min(n) {
        let x = u64::from(it.next().expect("count samples"));
        assert!(
            (i << 32) / n <= x && x < ((i + 1) << 32) / n,
            "sample {i} of {n}: {x}"
        );
    }
    if n <= u64::from(take) {
        assert_eq!(it.next(), None);
    }
    let len = usize::from(take);
    let mut out = vec![0; len];
    Stratified1d::points_into(&mut out, Pcg32::from_seed(seed)).expect("a short slice");
    let expected: Vec<u32> = Stratified1d::new(len as u32, Pcg32::from_seed(seed)).collect();
    assert_eq!(out, expected);
}

/// Stratified 2-D: `nx · ny` samples, row-major with `x` fastest, each in its grid
/// cell; `fill` is `LengthError` (nothing written) unless `out.len() = nx · ny`.
pub fn stratified_2d(seed: u32, nx: u32, ny: u32, take: u8, out_len: u8) {
    let (nxw, nyw) = (u64::from(nx), u64::from(ny));
    let cells = nxw * nyw;
    let mut it = Stratified2d::new(nx, ny, Pcg32::from_seed(seed));
    for k in 0..u64::from(take).min(cells) {
        let [x, y] = it.next().expect("nx·ny samples").map(u64::from);
        let (i, j) = (k % nxw, k / nxw);
        assert!(
            (i << 32) / nxw <= x && x < ((i + 1) << 32) / nxw,
            "x of {k}"
        );
        assert!(
            (j << 32) / nyw <= y && y < ((j + 1) << 32) / nyw,
            "y of {k}"
        );
    }
    if cells <= u64::from(take) {
        assert_eq!(it.next(), None);
    }
    // fill on small grids only (the output is nx·ny long).
    let (nx, ny) = (nx % 16, ny % 16);
    let cells = (nx * ny) as usize;
    for len in [usize::from(out_len), cells] {
        let mut out = vec![[7u32; 2]; len];
        let result = Stratified2d::points_into(&mut out, nx, ny, Pcg32::from_seed(seed));
        if len == cells {
            assert_eq!(result, Ok(()));
            let expected: Vec<_> = Stratified2d::new(nx, ny, Pcg32::from_seed(seed)).collect();
            assert_eq!(out, expected);
        } else {
            let mismatch = LengthError {
                needed: cells,
                given: len,
            };
            assert_eq!(result, Err(GeneratorError::Length(mismatch)));
            assert!(out.iter().all(|&p| p == [7, 7]));
        }
    }
}

/// The random streams are consecutive PCG32 outputs, by `fill` or by iterator.
pub fn random_streams(seed: u32, len: u8) {
    let len = usize::from(len);
    let words: Vec<u32> = Pcg32::from_seed(seed).take(2 * len).collect();
    let mut one = vec![0; len];
    Random1d(Pcg32::from_seed(seed)).fill(&mut one).unwrap();
    assert_eq!(one, words[..len]);
    let iter: Vec<u32> = Random1d(Pcg32::from_seed(seed)).take(len).collect();
    assert_eq!(iter, words[..len]);
    let mut two = vec![[0; 2]; len];
    Random2d(Pcg32::from_seed(seed)).fill(&mut two).unwrap();
    let pairs: Vec<[u32; 2]> = words.chunks(2).map(|c| [c[0], c[1]]).collect();
    assert_eq!(two, pairs);
    assert_eq!(
        Random2d(Pcg32::from_seed(seed))
            .take(len)
            .collect::<Vec<_>>(),
        pairs
    );
}

/// pmj02 / pmj02bn with any length and scratch size: the documented errors (nothing
/// written), else every power-of-two prefix of `2^m` points is a (0, m, 2)-net, the
/// iterator gives the same points, and `toroidal_d2` is the exact shorter-way distance.
pub fn pmj(bn: bool, seed: u32, len: u16, scratch_len: u32) {
    let variant = if bn { Variant::Pmj02Bn } else { Variant::Pmj02 };
    let len = usize::from(len) % 1025;
    let needed = pmj::scratch_words(len, variant);
    let supported = len.is_power_of_two() && len <= pmj::MAX_COUNT;
    assert_eq!(needed == 0, !supported);
    // Mostly the needed size, sometimes any size.
    let scratch_len = if scratch_len.is_multiple_of(4) {
        scratch_len as usize % 8192
    } else {
        needed
    };
    let mut out = vec![[9u32; 2]; len];
    let mut scratch = vec![0u32; scratch_len];
    match pmj::points_into(&mut out, &mut scratch, variant, seed) {
        Err(PmjError::UnsupportedCount(n)) => assert_eq!((n, supported), (len, false)),
        Err(PmjError::Length(LengthError { needed: n, given })) => {
            assert!(supported && given < needed);
            assert_eq!((n, given), (needed, scratch_len));
        }
        Err(e) => panic!("{e}"),
        Ok(()) => {
            assert!(supported && scratch_len >= needed);
            let m = len.trailing_zeros();
            for k in 0..=m {
                assert_net(&out[..1 << k], k);
            }
            let mut again = vec![[0u32; 2]; len];
            let mut scratch = vec![0u32; needed];
            let mut it = pmj::Pmj02Iter::new(&mut again, &mut scratch, variant, seed).expect("ok");
            let mut yielded = Vec::new();
            for p in it.by_ref() {
                yielded.push(p);
            }
            assert_eq!(it.error(), None);
            assert_eq!(it.points(), &out[..]);
            assert_eq!(yielded, out);
            return;
        }
    }
    assert!(out.iter().all(|&p| p == [9, 9]), "written on error");
}

fn assert_net(points: &[[u32; 2]], m: u32) {
    for a in 0..=m {
        let mut seen = vec![false; 1 << m];
        for &[x, y] in points {
            let cx = x.checked_shr(32 - a).unwrap_or(0);
            let cy = y.checked_shr(32 - (m - a)).unwrap_or(0);
            let cell = ((cx << (m - a)) | cy) as usize;
            assert!(
                !seen[cell],
                "{} points, a = {a}: cell hit twice",
                points.len()
            );
            seen[cell] = true;
        }
    }
}

/// `toroidal_d2` is the squared distance the shorter way round on each axis.
pub fn toroidal(a: [u32; 2], b: [u32; 2]) {
    let axis = |p: u32, q: u32| {
        let d = (i64::from(p) - i64::from(q)).rem_euclid(1 << 32);
        let d = d.min((1 << 32) - d) as u64;
        d * d
    };
    assert_eq!(pmj::toroidal_d2(a, b), axis(a[0], b[0]) + axis(a[1], b[1]));
    assert_eq!(pmj::toroidal_d2(a, b), pmj::toroidal_d2(b, a));
}

/// `collect_heapless::<N>` is `Ok` with every item iff there are at most `N`, and a
/// length error naming `N + 1` and `N` otherwise.
pub fn collect(items: &[u32]) {
    let got = items.iter().copied().collect_heapless::<8>();
    if items.len() <= 8 {
        assert_eq!(got.expect("fits").as_slice(), items);
    } else {
        assert_eq!(
            got,
            Err(GeneratorError::Length(LengthError {
                needed: 9,
                given: 8
            }))
        );
    }
}

/// Blue-noise offsets: ranks below 4,096 read from the tile with a per-dimension shift
/// (none for dimension 0), periodic with period 64 in `x` and `y`; the offset is the
/// rank centred in its `2^-12` interval; a row fill is the scalar lookup.
pub fn blue_noise(x: u32, y: u32, dim: u32, seed: u32, len: u8) {
    use trisample::generators::blue_noise::{
        TILE, TILE_SIDE, blue_noise_offset, blue_noise_rank, fill_blue_noise_row,
        white_noise_offset,
    };
    let r = blue_noise_rank(x, y, dim);
    assert!(r < 4096);
    assert_eq!(blue_noise_rank(x.wrapping_add(TILE_SIDE), y, dim), r);
    assert_eq!(blue_noise_rank(x, y.wrapping_sub(TILE_SIDE), dim), r);
    assert_eq!(
        blue_noise_rank(x, y, 0),
        TILE[((y % 64) * 64 + x % 64) as usize]
    );
    assert_eq!(
        blue_noise_offset(x, y, dim),
        u32::from(r) * (1 << 20) + (1 << 19)
    );
    let mut row = vec![0; usize::from(len)];
    fill_blue_noise_row(x, y, dim, &mut row);
    for (k, &o) in row.iter().enumerate() {
        assert_eq!(o, blue_noise_offset(x.wrapping_add(k as u32), y, dim));
    }
    let _ = white_noise_offset(x, y, dim, seed);
}

/// The rotated lattice: `IndexOverflow` exactly above `MAX_COUNT`; otherwise exactly
/// `count` distinct points with all three coordinates positive (checked for counts up to
/// 4,096), and `fill` gives the iterator's points.
pub fn lattice(count: u32) {
    use trisample::generators::lattice::{MAX_COUNT, RotatedLattice};
    if count > MAX_COUNT {
        assert_eq!(
            RotatedLattice::new(count).err(),
            Some(GeneratorError::IndexOverflow)
        );
        return;
    }
    let count = count % 4097;
    let set = RotatedLattice::new(count).expect("supported count");
    // The scale T (points are (X, Y) / T) grows with the count: a finer lattice.
    if count > 0 && count < MAX_COUNT {
        let next = RotatedLattice::new(count + 1).expect("supported count");
        assert!(
            set.scale_bits() > 0 && set.scale_bits() <= next.scale_bits(),
            "{count}"
        );
    }
    assert_eq!(set.len(), count as usize);
    let points: Vec<_> = set.collect();
    assert_eq!(points.len(), count as usize);
    let mut sorted = points.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), points.len(), "repeated points");
    for p in &points {
        assert!(p.to_bits().iter().all(|&x| x > 0), "{p:?} on the boundary");
    }
    let mut out = vec![
        points
            .first()
            .copied()
            .unwrap_or(super::barycentric::point(1, 1));
        points.len()
    ];
    RotatedLattice::points_into(&mut out).expect("supported count");
    assert_eq!(out, points);
}

/// `IteratorExt::fill` and `IteratorExt::collect_heapless` on any generator (here a
/// stratified set of `count` points): `fill` is `Ok` exactly when the buffer is no
/// longer than what is left, and writes the iterator's points in order (the ones it
/// had on error); `collect_heapless::<8>` is `Ok` with every point iff `count ≤ 8`.
pub fn generator_shape(seed: u32, count: u8, out_len: u8) {
    let (count, out_len) = (u32::from(count % 17), usize::from(out_len % 20));
    let make = || Stratified1d::new(count, Pcg32::from_seed(seed));
    let all: Vec<u32> = make().collect();
    assert_eq!(all.len(), count as usize);
    let mut out = vec![u32::MAX; out_len];
    let result = make().fill(&mut out);
    let n = out_len.min(all.len());
    assert_eq!(result.is_ok(), out_len <= all.len(), "{count} {out_len}");
    if result.is_err() {
        assert_eq!(
            result,
            Err(GeneratorError::Ended {
                produced: all.len()
            })
        );
    }
    assert_eq!(out[..n], all[..n]);
    match make().collect_heapless::<8>() {
        Ok(v) => assert_eq!(v.as_slice(), all.as_slice()),
        Err(e) => assert!(
            count > 8
                && e == GeneratorError::Length(LengthError {
                    needed: 9,
                    given: 8
                })
        ),
    }
}
