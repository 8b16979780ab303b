//! `basu_owen::sample` in `simd128`: four samples per `i32x4` vector (the full module,
//! built with `-C target-feature=+simd128`). Tested equal to the scalar map (the
//! golden vectors, every length 0..=9 and random words) by the package's tests
//! (`platforms/npm/test/into.test.mjs`).

use core::arch::wasm32::v128;

/// `basu_owen::sample` of the `n` words at `inp` to the `3n` words at `out`, four at a
/// time ([`sample4`]); the last `n % 4` (and so a single sample, a scalar call from JS)
/// through the crate's scalar `basu_owen::sample`, which is cheaper to enter.
///
/// # Safety
/// `inp .. inp + n` and `out .. out + 3n` must be valid, disjoint words.
#[inline(always)]
pub(super) unsafe fn sample(inp: *const u32, n: usize, out: *mut u32) {
    let whole = n - n % 4;
    // SAFETY: group g (g < n / 4) reads words inp + 4g .. + 4 and writes out + 12g ..
    // + 12, sample k reads inp + k and writes out + 3k .. + 3: inside the caller's
    // ranges.
    unsafe {
        if whole != 0 {
            let consts = Consts::new();
            let (mut src, mut dst) = (inp, out);
            let end = src.add(whole);
            while src != end {
                sample4(src, dst, consts);
                src = src.add(4);
                dst = dst.add(12);
            }
        }
        for k in whole..n {
            let b = trisample::basu_owen::sample(inp.add(k).read()).to_bits();
            let o = out.add(3 * k);
            o.write(b[0]);
            o.add(1).write(b[1]);
            o.add(2).write(b[2]);
        }
    }
}

/// The constants of [`sample4`], as vectors made once per call of
/// [`sample`]: through [`core::hint::black_box`], so that they stay in
/// locals (registers) instead of being rematerialised in the loop, which V8 compiles to
/// several instructions per use.
#[derive(Clone, Copy)]
struct Consts([v128; 6]);

impl Consts {
    fn new() -> Self {
        use core::arch::wasm32::u32x4_splat;
        let c = core::hint::black_box([
            0x2222_2222,
            0x0C0C_0C0C,
            0x00F0_00F0,
            0xFFFF_0000,
            0x5555,
            0xAAAA,
        ]);
        Self(c.map(|w| u32x4_splat(w)))
    }
}

/// `basu_owen::sample` of the 4 words at `inp` to the 12 words at `out`, in `i32x4`
/// lanes: the crate's closed form (`forward_map!` in `src/triangle/basu_owen/forward.rs`:
/// the unzip of `!u`, the suffix-XOR scan of `h & l`, one mask-and-subtract per
/// coordinate) written out on vectors, then interleaved to `[b0, b1, b2]` per sample.
/// Tested equal to the scalar map (the golden vectors, every tail length, random
/// words) by the package's tests.
///
/// # Safety
/// `inp .. inp + 4` and `out .. out + 12` must be valid, disjoint words.
#[inline(always)]
unsafe fn sample4(inp: *const u32, out: *mut u32, k: Consts) {
    use core::arch::wasm32::{
        i8x16_shuffle, i32x4_shuffle, u32x4_add, u32x4_shl, u32x4_shr, u32x4_sub, v128_and,
        v128_load, v128_not, v128_or, v128_store, v128_xor,
    };
    let [m1, m2, m4, high, third, two_thirds] = k.0;
    // SAFETY: the caller's (wasm loads and stores need no alignment).
    let x = v128_not(unsafe { v128_load(inp.cast::<v128>()) });
    // unzip_u32: delta swaps with shifts 1, 2, 4, 8 (written out, not a loop over the
    // pairs, which opt-level "z" keeps as a loop).
    let swap = |x: v128, s: u32, m: v128| {
        let t = v128_and(v128_xor(x, u32x4_shr(x, s)), m);
        v128_xor(x, v128_xor(t, u32x4_shl(t, s)))
    };
    let x = swap(x, 1, m1);
    let x = swap(x, 2, m2);
    let x = swap(x, 4, m4);
    // The last swap (shift 8, mask 0x0000_FF00) exchanges bytes 1 and 2 of each word:
    // one byte shuffle.
    let x = i8x16_shuffle::<0, 2, 1, 3, 4, 6, 5, 7, 8, 10, 9, 11, 12, 14, 13, 15>(x, x);
    let h = v128_and(x, high);
    let l = u32x4_shl(x, 16);
    // xor_scan_down_u32.
    let mut scan = v128_and(h, l);
    scan = v128_xor(scan, u32x4_shr(scan, 1));
    scan = v128_xor(scan, u32x4_shr(scan, 2));
    scan = v128_xor(scan, u32x4_shr(scan, 4));
    scan = v128_xor(scan, u32x4_shr(scan, 8));
    scan = v128_xor(scan, u32x4_shr(scan, 16));
    let coordinate = |c: v128| {
        let m = v128_and(v128_or(u32x4_shl(c, 1), two_thirds), scan);
        u32x4_sub(u32x4_add(c, third), m)
    };
    let (b0, b1) = (coordinate(h), coordinate(l));
    let b2 = u32x4_sub(v128_xor(b0, b0), u32x4_add(b0, b1));
    // Interleave: [b0 b1 b2 b0] [b1 b2 b0 b1] [b2 b0 b1 b2] (lanes 0, 0, 0, 1 | 1, 1, 2, 2
    // | 2, 3, 3, 3).
    let t01 = i32x4_shuffle::<0, 4, 1, 5>(b0, b1);
    let t23 = i32x4_shuffle::<2, 6, 3, 7>(b0, b1);
    let o0 = i32x4_shuffle::<0, 1, 4, 2>(t01, b2);
    let o1 = i32x4_shuffle::<0, 1, 4, 5>(i32x4_shuffle::<1, 5, 1, 5>(b1, b2), t23);
    let o2 = i32x4_shuffle::<6, 2, 3, 7>(t23, b2);
    let out = out.cast::<v128>();
    // SAFETY: the caller's.
    unsafe {
        v128_store(out, o0);
        v128_store(out.add(1), o1);
        v128_store(out.add(2), o2);
    }
}
