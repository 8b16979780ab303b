// trisample.wgsl: the integer kernels of the Rust crate `trisample`, in WGSL.
//
// A library, not a shader: no entry point, no binding, every item named `trisample_*`.
// Append it to a shader (or import it, see docs/gpu.md) and call the functions.
//
// Fixed point: a sample `u: u32` is the fraction u / 2^32; a point of the reference
// triangle A = (1, 0), B = (0, 1), C = (0, 0) is three 0.32 words `vec3<u32>(b0, b1, b2)`
// whose exact (unwrapped) sum is 2^32. Every integer function returns the same bits as
// the crate function of the same name (checked through wgpu against the crate on the
// golden vectors and on 2^24 inputs each, platforms/gpu/check/tests/). The `_f32`
// functions at the end are conveniences whose rounding WGSL leaves to the device:
// see docs/gpu.md for the error measured.
//
// WGSL has no 64-bit integer: where the crate uses u64/u128 (the square-root map), a
// 64-bit value is a `vec2<u32>(low, high)`.
//
// Licensed MIT OR Apache-2.0, like the crate.

// ---------------------------------------------------------------------------------
// Bit permutations (the crate's `bits` module)

// Even bits to the low half, odd bits to the high half, order kept (`bits::unzip_u32`).
fn trisample_unzip(x0: u32) -> u32 {
    var x = x0;
    var t = (x ^ (x >> 1u)) & 0x22222222u;
    x = x ^ t ^ (t << 1u);
    t = (x ^ (x >> 2u)) & 0x0C0C0C0Cu;
    x = x ^ t ^ (t << 2u);
    t = (x ^ (x >> 4u)) & 0x00F000F0u;
    x = x ^ t ^ (t << 4u);
    t = (x ^ (x >> 8u)) & 0x0000FF00u;
    x = x ^ t ^ (t << 8u);
    return x;
}

// The inverse of `trisample_unzip` (`bits::zip_u32`): the same swaps in reverse order.
fn trisample_zip(x0: u32) -> u32 {
    var x = x0;
    var t = (x ^ (x >> 8u)) & 0x0000FF00u;
    x = x ^ t ^ (t << 8u);
    t = (x ^ (x >> 4u)) & 0x00F000F0u;
    x = x ^ t ^ (t << 4u);
    t = (x ^ (x >> 2u)) & 0x0C0C0C0Cu;
    x = x ^ t ^ (t << 2u);
    t = (x ^ (x >> 1u)) & 0x22222222u;
    x = x ^ t ^ (t << 1u);
    return x;
}

// Bit j of the result is the XOR of the bits of x at positions >= j
// (`bits::xor_scan_down_u32`).
fn trisample_xor_scan_down(x0: u32) -> u32 {
    var x = x0;
    x = x ^ (x >> 1u);
    x = x ^ (x >> 2u);
    x = x ^ (x >> 4u);
    x = x ^ (x >> 8u);
    x = x ^ (x >> 16u);
    return x;
}

// 1u if x != 0u, else 0u, with no comparison (`bits::nonzero_u32`).
fn trisample_nonzero(x: u32) -> u32 {
    return (x | (0u - x)) >> 31u;
}

// ---------------------------------------------------------------------------------
// The Basu–Owen triangular van der Corput map (`basu_owen::sample`, `basu_owen::invert`)

// A 0.32 sample, read as 16 base-4 digits, to the centroid of its level-16
// sub-triangle: `basu_owen::sample(u).to_bits()`. About forty integer operations, no
// loop, no branch. The three words add up to exactly 2^32 (wrapping).
fn trisample_basu_owen_sample(u: u32) -> vec3<u32> {
    let v = trisample_unzip(~u);
    let h = v & 0xFFFF0000u;
    let l = v << 16u;
    let scan = trisample_xor_scan_down(h & l);
    let b0 = h + 0x5555u - (((h << 1u) | 0xAAAAu) & scan);
    let b1 = l + 0x5555u - (((l << 1u) | 0xAAAAu) & scan);
    let b2 = 0u - (b0 + b1);
    return vec3<u32>(b0, b1, b2);
}

// The sample whose level-16 sub-triangle contains the point b (`basu_owen::invert`).
// Defined for points (see `trisample_is_point`); other words give some u32.
fn trisample_basu_owen_invert(b: vec3<u32>) -> u32 {
    let vertex = 1u ^ trisample_nonzero((b.x | b.y) & 0x0000FFFFu);
    let k_positive = trisample_nonzero(b.z);
    let b2 = b.z - ((vertex & k_positive) << 16u);
    let b0 = b.x - ((vertex & ~k_positive & 1u) << 16u);
    let high_bits = (b.y ^ b2) & 0xFFFF0000u;
    let low_bits = (b0 ^ b2) >> 16u;
    return trisample_zip(high_bits | low_bits);
}

// Whether three words are a point: their exact sum is 2^32 (`Barycentric::from_bits`
// returns Some). The inverses read only points.
fn trisample_is_point(b: vec3<u32>) -> bool {
    let s = b.x + b.y;
    let t = s + b.z;
    let carries = u32(s < b.x) + u32(t < s);
    return t == 0u && carries == 1u;
}

// ---------------------------------------------------------------------------------
// 64-bit helpers for the square-root map: vec2<u32>(low, high)

// The full 64-bit product of two u32.
fn trisample_mul_wide(a: u32, b: u32) -> vec2<u32> {
    let a0 = a & 0xFFFFu;
    let a1 = a >> 16u;
    let b0 = b & 0xFFFFu;
    let b1 = b >> 16u;
    let p00 = a0 * b0;
    let p01 = a0 * b1;
    let p10 = a1 * b0;
    let p11 = a1 * b1;
    let mid = p01 + p10;
    let mid_carry = u32(mid < p01);
    let lo = p00 + (mid << 16u);
    let lo_carry = u32(lo < p00);
    let hi = p11 + (mid >> 16u) + (mid_carry << 16u) + lo_carry;
    return vec2<u32>(lo, hi);
}

// a - b modulo 2^64.
fn trisample_sub64(a: vec2<u32>, b: vec2<u32>) -> vec2<u32> {
    let lo = a.x - b.x;
    let borrow = u32(a.x < b.x);
    return vec2<u32>(lo, a.y - b.y - borrow);
}

// One exact rounding step: s (an estimate within one of round(√n), or u32 max) moved
// to round(√n) saturated to u32 max. With d = n - s² (signed): s is round(√n) iff
// -s < d <= s; d > s means round(√n) > s, d <= -s means round(√n) < s.
fn trisample_sqrt_fix(n: vec2<u32>, s: u32) -> u32 {
    let d = trisample_sub64(n, trisample_mul_wide(s, s));
    let dh = bitcast<i32>(d.y);
    let above = dh > 0 || (dh == 0 && d.x > s);
    let below = dh < -1 || (dh == -1 && d.x <= 0u - s);
    let up = u32(above && s != 0xFFFFFFFFu);
    let down = u32(below);
    return s + up - down;
}

// ---------------------------------------------------------------------------------
// The square-root map (`square_root::sample`, `square_root::invert`)

// b0 = 1 - √u0, b1 = u1·√u0, b2 = 1 - b0 - b1 in fixed point, each sample read at the
// midpoint of its 2^-32 cell: `square_root::sample([u.x, u.y]).to_bits()`. s = round(√N)
// for N = (2·u0 + 1)·2^31 (saturated to u32 max) is exact: an f32 estimate, one Newton
// step in f32, then two exact integer rounding steps (each moves s by at most one).
fn trisample_square_root_sample(u: vec2<u32>) -> vec3<u32> {
    let n = vec2<u32>(0x80000000u, u.x);
    // Estimate, relative error about 2^-21: at most ~2^11 units.
    let r0 = u32(min(sqrt(f32(u.x) + 0.5) * 65536.0, 4294967040.0));
    // Newton in f32: correction d / (2 r0), d = n - r0² exact (|d| < 2^45).
    let d = trisample_sub64(n, trisample_mul_wide(r0, r0));
    let df = f32(bitcast<i32>(d.y)) * 4294967296.0 + f32(d.x);
    let c = round(df / (2.0 * f32(r0)));
    let up = u32(max(c, 0.0));
    let down = u32(max(-c, 0.0));
    let r1 = r0 + min(up, 0xFFFFFFFFu - r0) - min(down, r0);
    let s = trisample_sqrt_fix(n, trisample_sqrt_fix(n, r1));
    // b1 = round((u1 + ½)·s) = ⌊((2u1 + 1)·s + 2^32) / 2^33⌋: a 65-bit product.
    let m_low = (u.y << 1u) | 1u;
    let m_high = u.y >> 31u;
    let p = trisample_mul_wide(m_low, s);
    let q = p.y + m_high * s;
    let c1 = u32(q < p.y);
    let q2 = q + 1u;
    let c2 = u32(q2 < q);
    let b1 = (q2 >> 1u) | ((c1 + c2) << 31u);
    let b0 = 0u - s;
    let b2 = s - b1;
    return vec3<u32>(b0, b1, b2);
}

// The inverse: with s = 1 - b0, [⌊s²/2^32⌋, ⌊b1·2^32/s⌋] saturated to u32 max
// (`square_root::invert`). The division is a fixed 32-step loop.
fn trisample_square_root_invert(b: vec3<u32>) -> vec2<u32> {
    // s = 2^32 - b0; s = 2^32 only for b0 = 0 (then u0 = u32 max, u1 = b1).
    let s = 0u - b.x;
    let full = b.x == 0u;
    let u0 = select(trisample_mul_wide(s, s).y, 0xFFFFFFFFu, full);
    // (b1·2^32) / s with b1 <= s: restoring division, the remainder kept below s.
    var rem = b.y;
    var q = 0u;
    for (var i = 0u; i < 32u; i = i + 1u) {
        let top = rem >> 31u;
        rem = rem << 1u;
        let ge = top == 1u || rem >= s;
        rem = select(rem, rem - s, ge);
        q = (q << 1u) | u32(ge);
    }
    // b1 = s gives 2^32: saturated.
    let u1 = select(select(q, 0xFFFFFFFFu, b.y >= s), b.y, full);
    return vec2<u32>(u0, u1);
}

// ---------------------------------------------------------------------------------
// Heitz's low-distortion map (`low_distortion::sample`, `low_distortion::invert`)

// The exact image of the sample with the halved coordinate's lowest bit cleared:
// `low_distortion::sample([u.x, u.y]).to_bits()`.
fn trisample_low_distortion_sample(u: vec2<u32>) -> vec3<u32> {
    let above = u.x < u.y;
    let a0 = u.x >> 1u;
    let a = vec3<u32>(a0, u.y - a0, 0u - u.y);
    let v0 = max(u.x, 1u);
    let c1 = u.y >> 1u;
    let c = vec3<u32>(v0 - c1, c1, 0u - v0);
    return select(c, a, above);
}

fn trisample_saturating_add(a: u32, b: u32) -> u32 {
    let s = a + b;
    return select(s, 0xFFFFFFFFu, s < a);
}

// b0 >= b1 gives [b0 + b1, 2·b1], otherwise [2·b0, b0 + b1], saturated
// (`low_distortion::invert`).
fn trisample_low_distortion_invert(b: vec3<u32>) -> vec2<u32> {
    let sum = trisample_saturating_add(b.x, b.y);
    let first = vec2<u32>(sum, trisample_saturating_add(b.y, b.y));
    let second = vec2<u32>(trisample_saturating_add(b.x, b.x), sum);
    return select(second, first, b.x >= b.y);
}

// ---------------------------------------------------------------------------------
// Generators and randomizations (`generators::radical_inverse`, `scramble`, `sobol`,
// `random`)

// The base-4 radical inverse of the index (`radical_inverse::van_der_corput_base4`):
// the 16 base-4 digits mirrored, the two bits inside each digit kept.
fn trisample_van_der_corput_base4(i: u32) -> u32 {
    let x = reverseBits(i);
    return ((x >> 1u) & 0x55555555u) | ((x & 0x55555555u) << 1u);
}

// The base-2 radical inverse, the bit reversal (`radical_inverse::van_der_corput_base2`).
fn trisample_van_der_corput_base2(i: u32) -> u32 {
    return reverseBits(i);
}

// The crate's 32-bit integer hash (`random::hash32`).
fn trisample_hash32(x0: u32) -> u32 {
    var x = x0;
    x = x ^ (x >> 16u);
    x = x * 0x21f0aaadu;
    x = x ^ (x >> 15u);
    x = x * 0x735a2d97u;
    x = x ^ (x >> 15u);
    return x;
}

// A hash of two words (`random::hash32_pair`).
fn trisample_hash32_pair(a: u32, b: u32) -> u32 {
    return trisample_hash32(a ^ trisample_hash32(b + 0x9e3779b9u));
}

// Cranley–Patterson rotation: u + offset modulo 1 (`scramble::cranley_patterson`).
fn trisample_cranley_patterson(u: u32, offset: u32) -> u32 {
    return u + offset;
}

// Random digit scrambling: u XOR mask (`scramble::digit_xor`).
fn trisample_digit_xor(u: u32, mask: u32) -> u32 {
    return u ^ mask;
}

// Owen scrambling in base 2, hash-based (`scramble::owen_base2`).
fn trisample_owen_base2(u: u32, seed: u32) -> u32 {
    let s = trisample_hash32(seed);
    var x = reverseBits(u);
    x = x ^ (x * 0x3d20adeau);
    x = x + s;
    x = x * ((s >> 16u) | 1u);
    x = x ^ (x * 0x05526c56u);
    x = x ^ (x * 0x53a22864u);
    return reverseBits(x);
}

// Swaps the base-4 digits i and j of a packed list.
fn trisample_swap_packed(list: u32, i: u32, j: u32) -> u32 {
    let t = ((list >> (2u * i)) ^ (list >> (2u * j))) & 3u;
    return list ^ (t << (2u * i)) ^ (t << (2u * j));
}

// The permutation of {0, 1, 2, 3} number `index` (0..24), image of d in bits 2d, 2d+1.
fn trisample_permutation4(index: u32) -> u32 {
    var list = trisample_swap_packed(0xE4u, 3u, index % 4u);
    list = trisample_swap_packed(list, 2u, (index / 4u) % 3u);
    return trisample_swap_packed(list, 1u, index / 12u);
}

// Owen scrambling in base 4: every digit permuted by one of the 24 permutations,
// chosen by a hash of the seed and the digits above it (`scramble::owen_base4`).
// A fixed loop of 16 steps.
fn trisample_owen_base4(u: u32, seed: u32) -> u32 {
    var out = 0u;
    for (var k = 0u; k < 16u; k = k + 1u) {
        let shift = 30u - 2u * k;
        let digit = (u >> shift) & 3u;
        // The k digits above this one under a marker bit at 2k (for k = 0: just 1).
        let key = ((u >> 1u) >> (31u - 2u * k)) | (1u << (2u * k));
        let h = trisample_hash32_pair(key, seed);
        // ⌊h·24 / 2^32⌋
        let index = ((h >> 16u) * 24u + (((h & 0xFFFFu) * 24u) >> 16u)) >> 16u;
        out = out | (((trisample_permutation4(index) >> (2u * digit)) & 3u) << shift);
    }
    return out;
}

// The second Sobol' dimension (`sobol::sobol_dimension1`).
fn trisample_sobol_dimension1(i: u32) -> u32 {
    var x = i;
    x = x ^ ((x >> 1u) & 0x55555555u);
    x = x ^ ((x >> 2u) & 0x33333333u);
    x = x ^ ((x >> 4u) & 0x0f0f0f0fu);
    x = x ^ ((x >> 8u) & 0x00ff00ffu);
    x = x ^ ((x >> 16u) & 0x0000ffffu);
    return reverseBits(x);
}

// The first two Sobol' dimensions, unrandomized (`sobol::sobol02`).
fn trisample_sobol02(i: u32) -> vec2<u32> {
    return vec2<u32>(reverseBits(i), trisample_sobol_dimension1(i));
}

// ---------------------------------------------------------------------------------
// f32 conveniences (not bit-exact across devices: docs/gpu.md gives the measured error)

// The three 0.32 words as f32 fractions (the crate's `Barycentric::to_f32` rounds
// each correctly; here the device's u32-to-f32 conversion rounds).
fn trisample_barycentric_to_f32(b: vec3<u32>) -> vec3<f32> {
    return vec3<f32>(b) * (1.0 / 4294967296.0);
}

// The world-space point b0·v0 + b1·v1 + b2·v2 of a triangle with vertices v0, v1, v2
// (v0 is vertex A, v1 is B, v2 is C), computed in f32 from the fixed-point weights.
fn trisample_point_f32(b: vec3<u32>, v0: vec3<f32>, v1: vec3<f32>, v2: vec3<f32>) -> vec3<f32> {
    let w = trisample_barycentric_to_f32(b);
    return v0 * w.x + v1 * w.y + v2 * w.z;
}
