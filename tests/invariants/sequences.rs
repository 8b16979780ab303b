//! Radical inverses, scrambles, Sobol' and the `Sequence` adapters, with arbitrary
//! indices, seeds and counts.

use trisample::LengthError;
use trisample::generators::radical_inverse::{
    VanDerCorput2, VanDerCorput4, van_der_corput_base2, van_der_corput_base4,
};
use trisample::generators::random::hash32_pair;
use trisample::generators::scramble::{
    Randomization, cranley_patterson, digit_xor, owen_base2, owen_base4,
};
use trisample::generators::sobol::{Sobol02, sobol_dimension1, sobol02};
use trisample::generators::{GeneratorError, IteratorExt, Sequence};

/// The radical inverse in base `2^digit_bits` the slow way: peel digits off `i`.
fn radical_inverse_plain(mut i: u32, digit_bits: u32) -> u32 {
    let mut out = 0u32;
    for _ in 0..32 / digit_bits {
        out = (out << digit_bits) | (i & ((1 << digit_bits) - 1));
        i >>= digit_bits;
    }
    out
}

/// Both radical inverses match the digit-peeling definition and are their own inverses.
pub fn radical_inverses(i: u32) {
    assert_eq!(van_der_corput_base2(i), radical_inverse_plain(i, 1));
    assert_eq!(van_der_corput_base4(i), radical_inverse_plain(i, 2));
    assert_eq!(van_der_corput_base2(van_der_corput_base2(i)), i);
    assert_eq!(van_der_corput_base4(van_der_corput_base4(i)), i);
}

/// The leading `bits` bits of `x`.
fn top(x: u32, bits: u32) -> u32 {
    x.checked_shr(32 - bits).unwrap_or(0)
}

/// Scrambles: Cranley–Patterson is addition modulo 1, digit XOR is XOR; the Owen
/// scrambles are nested (output prefixes are a function of input prefixes of the same
/// length, and a changed next digit changes the next output digit), checked on `u` and
/// `w`, which share the first `shared` bits (rounded down to whole digits for base 4).
pub fn scrambles(u: u32, other: u32, shared: u32, seed: u32) {
    assert_eq!(
        u64::from(cranley_patterson(u, seed)),
        (u64::from(u) + u64::from(seed)) % (1 << 32)
    );
    assert_eq!(digit_xor(u, seed) ^ seed, u);
    for (digit_bits, f) in [
        (1, owen_base2 as fn(u32, u32) -> u32),
        (2, owen_base4 as fn(u32, u32) -> u32),
    ] {
        let bits = (shared % 33) / digit_bits * digit_bits;
        let keep = u32::MAX.checked_shl(32 - bits).unwrap_or(0);
        let w = (u & keep) | (other & !keep);
        let (fu, fw) = (f(u, seed), f(w, seed));
        assert_eq!(
            top(fu, bits),
            top(fw, bits),
            "prefix of {bits} bits not kept"
        );
        let next = bits + digit_bits;
        if next <= 32 && top(u, next) != top(w, next) {
            assert_ne!(top(fu, next), top(fw, next), "digit map not a bijection");
        }
    }
    let all = [
        (Randomization::None, u),
        (
            Randomization::CranleyPatterson(seed),
            cranley_patterson(u, seed),
        ),
        (Randomization::Xor(seed), digit_xor(u, seed)),
        (Randomization::Owen2(seed), owen_base2(u, seed)),
        (Randomization::Owen4(seed), owen_base4(u, seed)),
    ];
    for (r, expected) in all {
        assert_eq!(r.apply(u), expected);
    }
    assert_eq!(
        Randomization::None.for_dimension(other),
        Randomization::None
    );
    assert_eq!(
        Randomization::Owen4(seed).for_dimension(other),
        Randomization::Owen4(hash32_pair(seed, other))
    );
}

/// Sobol' dimension 1 against Pascal's matrix mod 2 (Lucas: output bit `j`, weight
/// `2^-(j+1)`, is the XOR of the index bits `k ⊇ j`); dimension 0 is the bit reversal.
pub fn sobol(i: u32) {
    let plain = (0..32).fold(0u32, |acc, j| {
        let parity = (0..32)
            .filter(|&k| k & j == j)
            .fold(0, |p, k| p ^ (i >> k) & 1);
        acc | parity << (31 - j)
    });
    assert_eq!(sobol_dimension1(i), plain);
    assert_eq!(sobol02(i), [i.reverse_bits(), plain]);
}

/// Every aligned block of `2^m` indices of a (randomized) Sobol' sequence is a
/// (0, m, 2)-net: each elementary interval `2^-a × 2^-(m-a)` holds one point.
pub fn sobol_net(block: u32, m: u32, randomization: Randomization) {
    let m = m % 9;
    let seq = Sobol02::randomized(randomization);
    let start = block & (u32::MAX << m);
    let mut out = vec![[0u32; 2]; 1 << m];
    seq.points_from(start, &mut out)
        .expect("an aligned block fits");
    let kind_keeps_nets = matches!(
        randomization,
        Randomization::None | Randomization::Xor(_) | Randomization::Owen2(_)
    );
    if !kind_keeps_nets {
        return;
    }
    for a in 0..=m {
        let mut seen = vec![false; 1 << m];
        for &[x, y] in &out {
            let cell = (top(x, a) << (m - a)) | top(y, m - a);
            assert!(
                !seen[cell as usize],
                "block {start}, m {m}, a {a}: two points in a cell"
            );
            seen[cell as usize] = true;
        }
    }
}

/// The `Sequence` adapters on any sequence, start and length: `fill` is `point` over
/// the range or `IndexOverflow` (nothing written) when it runs past `u32::MAX`;
/// `points_at` is `point` per index or `LengthError`; `iter_from` counts exactly to
/// the end; `first::<8>` is `CapacityExceeded` past 8.
pub fn sequence<S: Sequence>(seq: S, start: u32, len: usize, indices: &[u32], out_len: usize)
where
    S::Sample: PartialEq + core::fmt::Debug,
{
    let len = len % 64;
    let sentinel = seq.point(start.wrapping_sub(1));
    let mut out = vec![sentinel; len];
    match seq.points_from(start, &mut out) {
        Ok(()) => {
            assert!(u64::from(start) + len as u64 <= 1 << 32);
            for (k, p) in out.iter().enumerate() {
                assert_eq!(*p, seq.point(start + k as u32));
            }
        }
        Err(e) => {
            assert_eq!(e, GeneratorError::IndexOverflow);
            assert!(u64::from(start) + len as u64 > 1 << 32);
            assert!(out.iter().all(|p| *p == sentinel));
        }
    }
    let mut iter = seq.iter_from(start);
    let left = (1u64 << 32) - u64::from(start);
    if usize::BITS == 64 {
        assert_eq!(iter.size_hint(), (left as usize, Some(left as usize)));
    }
    let taken = iter.by_ref().take(len).collect::<Vec<_>>();
    assert_eq!(taken.len() as u64, left.min(len as u64));
    if left <= len as u64 {
        assert_eq!(iter.next(), None);
    }
    super::slices::check(
        indices,
        out_len,
        [seq.point(0), seq.point(1)],
        |i, o| seq.points_at(i, o),
        |i| seq.point(i),
    );
    match seq.iter_from(0).take(len).collect_heapless::<8>() {
        Ok(v) => {
            assert!(len <= 8);
            assert_eq!(
                v.as_slice(),
                &seq.iter_from(0).take(len).collect::<Vec<_>>()[..]
            );
        }
        Err(e) => assert_eq!(
            (e, len > 8),
            (
                GeneratorError::Length(LengthError {
                    needed: 9,
                    given: 8
                }),
                true
            )
        ),
    }
    assert_eq!(
        seq.iter_from(start)
            .take(len)
            .collect_heapless::<4>()
            .map(|v| v.len()),
        if taken.len() <= 4 {
            Ok(taken.len())
        } else {
            Err(GeneratorError::Length(LengthError {
                needed: 5,
                given: 4,
            }))
        }
    );
}

/// The three indexed sequences with the randomization `r`.
pub fn sequences(r: Randomization, start: u32, len: usize, indices: &[u32], out_len: usize) {
    let vdc2 = VanDerCorput2::randomized(r);
    let vdc4 = VanDerCorput4::randomized(r);
    for i in [start, start.wrapping_add(1), u32::MAX] {
        assert_eq!(vdc2.point(i), r.apply(van_der_corput_base2(i)));
        assert_eq!(vdc4.point(i), r.apply(van_der_corput_base4(i)));
        let [x, y] = sobol02(i);
        let s = Sobol02::randomized(r);
        assert_eq!(
            s.point(i),
            [r.for_dimension(0).apply(x), r.for_dimension(1).apply(y)]
        );
    }
    sequence(vdc2, start, len, indices, out_len);
    sequence(vdc4, start, len, indices, out_len);
    sequence(Sobol02::randomized(r), start, len, indices, out_len);
}
