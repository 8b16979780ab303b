// Issue 20, defects 5-7, against the installed package (run by platforms/npm/test.sh):
// every argument is checked (nothing wraps), every count the crate accepts works, and
// the error codes are the C library's (platforms/c/include/trisample.h).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { load, TrisampleError } from 'trisample';
import { load as loadCore } from 'trisample/core';

const C = {
  LENGTH: -3, NOT_A_POINT: -5, NON_FINITE: -6, ZERO_LENGTH: -7, INDEX_OVERFLOW: -8,
  UNSUPPORTED_COUNT: -9, INVALID_ARGUMENT: -12,
};
const ts = await load();
const core = await loadCore();

// `f()` throws a TrisampleError with `code` whose message matches `message`.
function throwsCode(f, code, message) {
  assert.throws(f, (e) => {
    assert.ok(e instanceof TrisampleError, `a TrisampleError, got ${e}`);
    assert.equal(e.code, code, `code of "${e.message}"`);
    if (message) assert.match(e.message, message);
    return true;
  });
}
const invalid = (f, message) => throwsCode(f, C.INVALID_ARGUMENT, message);
const length = (f, message) => throwsCode(f, C.LENGTH, message);

const BAD_U32 = [2 ** 32, -1, NaN, 'abc', {}, 1.9, undefined, null, Infinity, 2 ** 53, 1n, [1], true];

test('defect 5: a bad u32 sample throws and names the argument (both modules)', () => {
  for (const m of [ts, core]) {
    for (const u of BAD_U32) invalid(() => m.basuOwenSample(u), /^basuOwenSample: u must be an integer in 0\.\.2\^32, got /);
    assert.equal(
      (() => { try { m.basuOwenSample(2 ** 32); } catch (e) { return e.message; } })(),
      'basuOwenSample: u must be an integer in 0..2^32, got 4294967296',
    );
    // The edges are valid.
    assert.equal(m.basuOwenSample(0).length, 3);
    assert.equal(m.basuOwenSample(2 ** 32 - 1).length, 3);
    assert.equal(m.basuOwenSample(-0).length, 3);
  }
});

test('defect 5: slices check every element of plain arrays and non-u32 typed arrays', () => {
  for (const m of [ts, core]) {
    for (const bad of [1.9, -1, 2 ** 32, NaN, 'abc', undefined]) {
      invalid(() => m.basuOwenSampleSlice([0, 1, bad]), /basuOwenSampleSlice: u\[2\] must be an integer in 0\.\.2\^32/);
    }
    invalid(() => m.basuOwenSampleSlice(Float64Array.of(0.5)), /u\[0\]/);
    invalid(() => m.basuOwenSampleSlice(Int32Array.of(-1)), /u\[0\]/);
    invalid(() => m.basuOwenSampleSlice('abc'), /basuOwenSampleSlice: u must be/);
    invalid(() => m.basuOwenSampleSlice(7), /basuOwenSampleSlice: u must be/);
    invalid(() => m.basuOwenSampleSlice(undefined), /basuOwenSampleSlice: u must be/);
    assert.equal(m.basuOwenSampleSlice(Uint32Array.of(0, 0xffffffff)).length, 6);
    assert.equal(m.basuOwenSampleSlice([]).length, 0);
    // Barycentric triples: exactly 3 words (a slice: a multiple of 3), each a u32.
    length(() => m.basuOwenInvert([]), /basuOwenInvert: b must hold exactly 3 numbers, got 0/);
    length(() => m.basuOwenInvert([1, 2]), /basuOwenInvert: b /);
    length(() => m.basuOwenInvert([1, 2, 3, 4]), /basuOwenInvert: b /);
    // 2^32 would wrap to 0, and [0, 2^31, 2^31] is a point.
    invalid(() => m.basuOwenInvert([2 ** 32, 2 ** 31, 2 ** 31]), /basuOwenInvert: b\[0\] must be an integer in 0\.\.2\^32/);
    invalid(() => m.basuOwenInvert([-1, 1, 0]), /b\[0\]/);
    throwsCode(() => m.basuOwenInvert([1, 2, 3]), C.NOT_A_POINT, /2\^32/);
    length(() => m.basuOwenInvertSlice([0, 0]), /basuOwenInvertSlice: b must hold a multiple of 3 numbers, got 2/);
    invalid(() => m.basuOwenInvertSlice([0, 2 ** 31, 2 ** 31 + 0.5]), /b\[2\]/);
  }
});

test('defect 5: every other function checks its arguments', () => {
  const light = [[0, 2, 0], [1, 2, 0], [0, 2, 1]];
  // Two-word samples and 64-bit words.
  invalid(() => ts.squareRootSample(1.9, 0), /squareRootSample: u0 /);
  invalid(() => ts.squareRootSample(0, -1), /squareRootSample: u1 /);
  invalid(() => ts.lowDistortionSample(0, 2 ** 32), /lowDistortionSample: u1 /);
  invalid(() => ts.basuOwenSample64(2 ** 32, 0), /basuOwenSample64: hi /);
  invalid(() => ts.basuOwenSample64(0, 'x'), /basuOwenSample64: lo /);
  length(() => ts.squareRootSampleSlice([1, 2, 3]), /squareRootSampleSlice: u must hold a multiple of 2 numbers, got 3/);
  length(() => ts.lowDistortionSampleSlice([1]), /lowDistortionSampleSlice: u /);
  length(() => ts.basuOwenSample64Slice([1, 2, 3]), /basuOwenSample64Slice: u /);
  length(() => ts.basuOwenInvert64([0, 0, 0]), /basuOwenInvert64: b must hold exactly 6/);
  length(() => ts.squareRootInvert([0, 0]), /squareRootInvert: b must hold exactly 3/);
  invalid(() => ts.lowDistortionInvert([2 ** 32, 2 ** 31, 2 ** 31]), /lowDistortionInvert: b\[0\]/);
  // f32 samples: any number (the crate's conversion), never a non-number.
  invalid(() => ts.basuOwenSampleF32('abc'), /basuOwenSampleF32: u must be a number/);
  invalid(() => ts.basuOwenSampleF32Slice([0.5, 'x']), /basuOwenSampleF32Slice: u\[1\] must be a number/);
  invalid(() => ts.squareRootSampleF32(0.5, undefined), /squareRootSampleF32: u1 /);
  length(() => ts.basuOwenInvertF32([0.5]), /basuOwenInvertF32: b must hold exactly 3/);
  // Vertices: 3 × 3 or 9 numbers.
  length(() => ts.triangleArea([[0, 0, 0], [1, 0, 0]]), /triangleArea: v must be/);
  length(() => ts.triangleArea([0, 0, 0, 1, 0, 0, 0, 1]), /triangleArea: v must be/);
  length(() => ts.triangleArea([[0, 0], [1, 0], [0, 1]]), /triangleArea: v must be/);
  invalid(() => ts.triangleArea([[0, 0, 0], [1, 'a', 0], [0, 1, 0]]), /triangleArea: v\[4\] must be a number/);
  invalid(() => ts.triangleArea('abcdefghi'), /triangleArea: v must be/);
  length(() => ts.sphericalSolidAngle([1, 0, 0]), /sphericalSolidAngle: v must be/);
  // Samples of the world-space and spherical maps.
  invalid(() => ts.triangleSample(light, [1.9]), /triangleSample: samples\[0\] must be an integer in 0\.\.2\^32/);
  invalid(() => ts.triangleSample(light, [-1]), /triangleSample: samples\[0\]/);
  length(() => ts.triangleSample(light, [1, 2, 3], 'square-root'), /triangleSample: samples must hold a multiple of 2 numbers, got 3/);
  invalid(() => ts.triangleSample(light, [1], 'bogus'), /triangleSample: mapping must be/);
  length(() => ts.triangleInvert(light, [0, 2]), /triangleInvert: points must hold a multiple of 3/);
  invalid(() => ts.triangleInvert(light, [0, 2, 'z']), /triangleInvert: points\[2\] must be a number/);
  length(() => ts.sphericalSample(light, [0.5]), /sphericalSample: samples must hold a multiple of 2/);
  invalid(() => ts.sphericalSampleBasuOwen(light, [2 ** 32]), /sphericalSampleBasuOwen: samples\[0\]/);
  length(() => ts.sphericalInvert(light, [1, 0]), /sphericalInvert: directions must hold a multiple of 3/);
  length(() => ts.sphericalInvertBasuOwen(light, [1, 0, 0, 1]), /sphericalInvertBasuOwen: directions /);
  // Counts, indices and options of the generators.
  for (const n of [-1, 1.5, NaN, 'abc', undefined, Infinity, {}, 2n]) {
    invalid(() => ts.vanDerCorput4(n), /vanDerCorput4: n must be a non-negative integer/);
    invalid(() => ts.sobol02(n), /sobol02: n /);
    invalid(() => ts.pmj02(n), /pmj02: n /);
    invalid(() => ts.pcg32(n), /pcg32: n /);
  }
  for (const start of [2 ** 32, -1, 1.5, NaN, 'abc']) {
    invalid(() => ts.vanDerCorput2(1, { start }), /vanDerCorput2: start must be an integer in 0\.\.2\^32/);
    invalid(() => ts.sobol02(1, { start }), /sobol02: start /);
  }
  invalid(() => ts.vanDerCorput4(1, { parameter: 2 ** 32 }), /vanDerCorput4: parameter /);
  invalid(() => ts.vanDerCorput4(1, { randomization: 'bogus' }), /vanDerCorput4: randomization must be one of/);
  invalid(() => ts.vanDerCorput4(1, { randomization: 'toString' }), /randomization/);
  invalid(() => ts.vanDerCorput4(1, { stat: 3 }), /vanDerCorput4: unknown option 'stat'/);
  invalid(() => ts.vanDerCorput4(1, 5), /vanDerCorput4: options must be an object/);
  for (const seed of [-1n, 2n ** 64n, 1.5, -1, 'abc', NaN, 2 ** 53]) {
    invalid(() => ts.pmj02(64, { seed }), /pmj02: seed must be an integer in 0\.\.2\^32/);
    invalid(() => ts.pcg32(1, { seed }), /pcg32: seed /);
    invalid(() => ts.pcg32(1, { stream: seed }), /pcg32: stream /);
  }
  // The crate's seed type is u32 (0.2): 2^32 is refused, the largest u32 (as a number
  // or a bigint) gives the same points.
  invalid(() => ts.pmj02(64, { seed: 2 ** 32 }), /pmj02: seed must be an integer in 0\.\.2\^32/);
  assert.deepEqual(ts.pmj02(4, { seed: 2 ** 32 - 1 }), ts.pmj02(4, { seed: 2n ** 32n - 1n }));
  invalid(() => ts.pmj02(64, { blueNoise: 'yes' }), /pmj02: blueNoise must be a boolean/);
  invalid(() => ts.blueNoiseOffset(-1, 0, 0), /blueNoiseOffset: x /);
  invalid(() => ts.blueNoiseOffset(0, 2 ** 32, 0), /blueNoiseOffset: y /);
  invalid(() => ts.blueNoiseOffset(0, 0, 0.5), /blueNoiseOffset: dim /);
});

// O'Neill's pcg32 (pcg32_srandom_r, pcg32_random_r) in BigInt: the reference.
function pcgReference(seed, stream, count) {
  const M = 6364136223846793005n, mask = (1n << 64n) - 1n;
  const inc = ((stream << 1n) | 1n) & mask;
  let state = 0n;
  const step = () => { state = (state * M + inc) & mask; };
  step(); state = (state + seed) & mask; step();
  const out = [];
  for (let k = 0; k < count; k++) {
    const old = state;
    step();
    const xorshifted = Number((((old >> 18n) ^ old) >> 27n) & 0xffffffffn);
    const rot = Number(old >> 59n);
    out.push(((xorshifted >>> rot) | (xorshifted << ((32 - rot) & 31))) >>> 0);
  }
  return out;
}

test('defect 6: every count the crate accepts works (chunked), refusals are the crate\'s', () => {
  const v = ts.vanDerCorput4(65537);
  assert.equal(v.length, 65537);
  assert.equal(v[65536], ts.vanDerCorput4(1, { start: 65536 })[0]);
  assert.equal(v[65536], 2 ** 14); // index 4^8: the base-4 digit 1 at place 9
  const s = ts.sobol02(40000, { start: 7 });
  assert.equal(s.length, 80000);
  assert.deepEqual([...s.subarray(-2)], [...ts.sobol02(1, { start: 40006 })]);
  // The last points of the sequence, and one past it.
  assert.equal(ts.vanDerCorput2(2, { start: 2 ** 32 - 2 }).length, 2);
  throwsCode(() => ts.vanDerCorput2(3, { start: 2 ** 32 - 2 }), C.INDEX_OVERFLOW);
  throwsCode(() => ts.sobol02(2, { start: 2 ** 32 - 1 }), C.INDEX_OVERFLOW);
  throwsCode(() => ts.vanDerCorput4(2 ** 32 + 1), C.INDEX_OVERFLOW);
  // pcg32: one stream across chunks.
  const p = ts.pcg32(70000, { seed: 42n, stream: 54n });
  const ref = pcgReference(42n, 54n, 70000);
  for (const k of [0, 1, 65535, 65536, 65537, 69999]) assert.equal(p[k], ref[k], `pcg32 output ${k}`);
  // pmj02: every power of two up to 65,536, both variants; then the crate's refusal.
  for (const blueNoise of [false, true]) {
    for (const n of [1, 16384, 32768, 65536]) {
      const pts = ts.pmj02(n, { seed: 5n, blueNoise });
      assert.equal(pts.length, 2 * n);
      // (0,2): one point in each elementary interval of 2^m cells; check the square one
      // (for even m) or the 2:1 one.
      const m = Math.log2(n), a = Math.ceil(m / 2), b = m - a;
      const cells = new Set();
      for (let k = 0; k < n; k++) cells.add((pts[2 * k] >>> (32 - a)) * 2 ** b + (b ? pts[2 * k + 1] >>> (32 - b) : 0));
      assert.equal(cells.size, n, `pmj02 ${n} blueNoise ${blueNoise}`);
    }
  }
  for (const n of [0, 3, 131072, 2 ** 32, 2 ** 40]) throwsCode(() => ts.pmj02(n), C.UNSUPPORTED_COUNT);
});

test('defect 7: error codes are the C library\'s', () => {
  const zero = [[0, 0, 0], [0, 1, 0], [0, 0, 1]];
  const nan = [[NaN, 0, 0], [0, 1, 0], [0, 0, 1]];
  throwsCode(() => ts.sphericalSolidAngle(zero), C.ZERO_LENGTH, /zero/);
  throwsCode(() => ts.sphericalSample(zero, [0.5, 0.5]), C.ZERO_LENGTH);
  throwsCode(() => ts.sphericalSampleBasuOwen(zero, [1]), C.ZERO_LENGTH);
  throwsCode(() => ts.sphericalInvert(zero, [1, 0, 0]), C.ZERO_LENGTH);
  throwsCode(() => ts.sphericalSolidAngle(nan), C.NON_FINITE);
  throwsCode(() => ts.sphericalSample(nan, [0.5, 0.5]), C.NON_FINITE);
  throwsCode(() => ts.triangleArea(nan), C.NON_FINITE);
  throwsCode(() => ts.triangleArea([[Infinity, 0, 0], [0, 1, 0], [0, 0, 1]]), C.NON_FINITE);
  throwsCode(() => ts.triangleSample(nan, [1]), C.NON_FINITE);
  throwsCode(() => ts.basuOwenInvert([1, 2, 3]), C.NOT_A_POINT);
  throwsCode(() => core.basuOwenInvertSlice([1, 2, 3]), C.NOT_A_POINT);
  throwsCode(() => ts.basuOwenInvert64([0, 1, 0, 2, 0, 3]), C.NOT_A_POINT);
  throwsCode(() => ts.squareRootInvert([1, 2, 3]), C.NOT_A_POINT);
  throwsCode(() => ts.pmj02(3), C.UNSUPPORTED_COUNT);
  throwsCode(() => ts.vanDerCorput4(2, { start: 2 ** 32 - 1 }), C.INDEX_OVERFLOW);
  const e = new TrisampleError(-6);
  assert.equal(e.name, 'TrisampleError');
  assert.ok(e instanceof Error);
  assert.equal(e.code, -6);
  assert.match(e.message, /NaN or infinite/);
});

test('triangleArea is the library\'s Triangle::area (thin triangles, issue 20 defect 1)', () => {
  const rel = (a, x) => Math.abs(a - x) / x;
  assert.ok(rel(ts.triangleArea([[1000, 0, 0], [1000, 1e-5, 0], [0, 0, 0]]), Math.fround(1e-5) * 500) < 1e-6);
  assert.ok(ts.triangleArea([[1, 0, 0], [1, 1e-9, 0], [0, 0, 0]]) > 0);
});
