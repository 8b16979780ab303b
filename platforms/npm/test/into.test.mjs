// Issue 24 against the installed package (run by platforms/npm/test.sh): the `…Into`
// forms of every batch function and the scalar `out` forms equal the allocating forms
// (and so the golden vectors those are checked against), fill the caller's array and
// return it, work in place on views of `ts.memory` (valid again after the memory
// grows), and check their arguments with the same codes.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { load, TrisampleError } from 'trisample';
import { load as loadCore } from 'trisample/core';

const C = { LENGTH: -3, OVERLAP: -4, INVALID_ARGUMENT: -12 };
function throwsCode(f, code, message) {
  assert.throws(f, (e) => {
    assert.ok(e instanceof TrisampleError, `a TrisampleError, got ${e}`);
    assert.equal(e.code, code, `code of "${e.message}"`);
    if (message) assert.match(e.message, message);
    return true;
  });
}
let seed = 0x2545f491;
const next = () => {
  seed ^= seed << 13; seed >>>= 0; seed ^= seed >>> 17; seed ^= seed << 5; seed >>>= 0;
  return seed;
};
const words = (n) => Uint32Array.from({ length: n }, next);
// Every length 0..=9 (the SIMD kernel's groups of four and every tail), a long one, and
// one past the staging area (chunked).
const LENGTHS = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 1001, 70001];

const golden = readFileSync(process.env.GOLDEN, 'utf8')
  .split('\n')
  .map((line) => line.match(/^basu_owen::sample \[(\w+)\] -> \[(.*)\]$/))
  .filter(Boolean)
  .map((m) => [parseInt(m[1], 16), m[2].split(', ').map((w) => parseInt(w, 16))]);

for (const [label, loader] of [['full', load], ['core', loadCore]]) {
  test(`${label}: basuOwenSampleInto and basuOwenInvertInto equal the slice forms, into the caller's array`, async () => {
    const ts = await loader();
    assert.ok(golden.length > 0);
    const g = ts.basuOwenSampleInto(Uint32Array.from(golden, ([u]) => u), new Uint32Array(3 * golden.length));
    assert.deepEqual([...g], golden.flatMap(([, o]) => o), 'golden vectors');
    for (const n of LENGTHS) {
      const u = words(n);
      if (n > 1) [u[0], u[1]] = [0, 0xffffffff];
      const out = new Uint32Array(3 * n).fill(7);
      assert.equal(ts.basuOwenSampleInto(u, out), out, 'returns the caller\'s array');
      const slice = ts.basuOwenSampleSlice(u);
      assert.deepEqual(out, slice, `n = ${n}`);
      for (const k of [0, n - 1].filter((k) => k >= 0 && k < n)) assert.deepEqual([...out.subarray(3 * k, 3 * k + 3)], [...ts.basuOwenSample(u[k])]);
      // The same array again, other samples: filled again.
      const v = words(n);
      ts.basuOwenSampleInto(v, out);
      assert.deepEqual(out, ts.basuOwenSampleSlice(v));
      const back = new Uint32Array(n);
      assert.equal(ts.basuOwenInvertInto(out, back), back);
      assert.deepEqual(back, ts.basuOwenInvertSlice(out));
      assert.deepEqual(back, v, 'the inverse recovers the samples');
    }
    // Plain arrays as input are checked and accepted (copied).
    assert.deepEqual(ts.basuOwenSampleInto([1, 2], new Uint32Array(6)), ts.basuOwenSampleSlice([1, 2]));
  });

  test(`${label}: the scalar out form`, async () => {
    const ts = await loader();
    const out = new Uint32Array(3);
    for (const [u, o] of golden) {
      assert.equal(ts.basuOwenSample(u, out), out);
      assert.deepEqual([...out], o);
    }
    throwsCode(() => ts.basuOwenSample(1, new Uint32Array(4)), C.LENGTH, /^basuOwenSample: out must hold exactly 3 numbers, got 4$/);
    throwsCode(() => ts.basuOwenSample(1, [0, 0, 0]), C.INVALID_ARGUMENT, /^basuOwenSample: out must be a Uint32Array/);
    throwsCode(() => ts.basuOwenSample(2 ** 32, out), C.INVALID_ARGUMENT, /basuOwenSample: u /);
  });

  test(`${label}: the Into forms check their arguments`, async () => {
    const ts = await loader();
    const u = Uint32Array.of(1, 2);
    throwsCode(() => ts.basuOwenSampleInto(u, new Uint32Array(5)), C.LENGTH, /^basuOwenSampleInto: out must hold exactly 6 numbers, got 5$/);
    throwsCode(() => ts.basuOwenSampleInto(u, new Uint32Array(7)), C.LENGTH, /out must hold exactly 6/);
    throwsCode(() => ts.basuOwenSampleInto(u, new Float32Array(6)), C.INVALID_ARGUMENT, /^basuOwenSampleInto: out must be a Uint32Array, got \[object Float32Array\]$/);
    throwsCode(() => ts.basuOwenSampleInto(u, [0, 0, 0, 0, 0, 0]), C.INVALID_ARGUMENT, /out must be a Uint32Array/);
    throwsCode(() => ts.basuOwenSampleInto(u), C.INVALID_ARGUMENT, /out must be a Uint32Array, got undefined/);
    throwsCode(() => ts.basuOwenSampleInto([0, 1.5], new Uint32Array(6)), C.INVALID_ARGUMENT, /^basuOwenSampleInto: u\[1\] must be an integer in 0\.\.2\^32/);
    throwsCode(() => ts.basuOwenSampleInto('abc', new Uint32Array(9)), C.INVALID_ARGUMENT, /basuOwenSampleInto: u must be/);
    throwsCode(() => ts.basuOwenInvertInto([0, 0], new Uint32Array(1)), C.LENGTH, /basuOwenInvertInto: b must hold a multiple of 3/);
    throwsCode(() => ts.basuOwenInvertInto([0, 2 ** 31, 2 ** 31], new Uint32Array(2)), C.LENGTH, /basuOwenInvertInto: out must hold exactly 1/);
    throwsCode(() => ts.basuOwenInvertInto([1, 2, 3], new Uint32Array(1)), -5);
  });

  test(`${label}: ts.memory: in place, overlap refused, valid again after the memory grows`, async () => {
    const ts = await loader();
    const m = ts.memory;
    assert.equal(m.words, 1 << 18);
    assert.equal(m.u32.length, m.words);
    assert.equal(m.f32.buffer, m.u32.buffer);
    assert.equal(m.u32, m.u32, 'the same view each time');
    const n = 1003;
    const u = words(n);
    const io = m.u32.subarray(0, n), out = m.u32.subarray(n, 4 * n);
    io.set(u);
    assert.equal(ts.basuOwenSampleInto(io, out), out);
    assert.deepEqual(out, ts.basuOwenSampleSlice(u));
    const back = m.u32.subarray(4 * n, 5 * n);
    ts.basuOwenInvertInto(out, back);
    assert.deepEqual(back, u);
    // Mixed: an arena input to a JS output, and the reverse.
    assert.deepEqual(ts.basuOwenSampleInto(io, new Uint32Array(3 * n)), out);
    const out2 = m.u32.subarray(5 * n, 8 * n);
    ts.basuOwenSampleInto(u, out2);
    assert.deepEqual(out2, out);
    // The whole arena at the largest size: 65,536 samples and their 196,608 words.
    const big = m.u32.subarray(0, 1 << 16), bigOut = m.u32.subarray(1 << 16);
    big.set(words(1 << 16));
    ts.basuOwenSampleInto(big, bigOut);
    assert.deepEqual(bigOut.subarray(-3), ts.basuOwenSample(big[(1 << 16) - 1]));
    // Overlapping input and output in the arena: the C library's OVERLAP.
    throwsCode(() => ts.basuOwenSampleInto(m.u32.subarray(0, 4), m.u32.subarray(3, 15)), C.OVERLAP, /^basuOwenSampleInto: the input and out overlap in ts\.memory$/);
    throwsCode(() => ts.basuOwenInvertInto(m.u32.subarray(0, 6), m.u32.subarray(5, 7)), C.OVERLAP);
    // Growth (the package never grows the memory; a caller can): the old views are
    // detached, ts.memory hands out new ones, and every path still works.
    const old = m.u32;
    io.set(u);
    m.wasm.grow(1);
    assert.equal(old.length, 0, 'a view from before the growth is detached');
    assert.equal(m.u32.length, m.words);
    assert.notEqual(m.u32, old);
    const io2 = m.u32.subarray(0, n), out3 = m.u32.subarray(n, 4 * n);
    assert.deepEqual(io2, u, 'the arena keeps its contents');
    ts.basuOwenSampleInto(io2, out3);
    assert.deepEqual(out3, ts.basuOwenSampleSlice(u));
    assert.deepEqual([...ts.basuOwenSample(u[0])], [...out3.subarray(0, 3)]);
    // A detached view (taken before the growth) is refused, naming the argument.
    throwsCode(() => ts.basuOwenSampleInto(io, out3), C.INVALID_ARGUMENT, /^basuOwenSampleInto: u must not be a detached view/);
  });
}

test('full: every other Into form equals its allocating form', async () => {
  const ts = await load();
  const light = [[0, 2, 0], [1, 2, 0], [0, 2, 1]];
  const octant = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  const into = (name, args, out) => {
    const r = ts[name](...args.slice(0, -1), out, ...args.slice(-1));
    assert.equal(r, out, `${name} returns out`);
    return r;
  };
  for (const n of [0, 1, 5, 70001]) {
    const u = words(n), u2 = words(2 * n);
    const f = Float32Array.from(u, (w) => (w >>> 8) * 2 ** -24);
    assert.deepEqual(ts.basuOwenSample64Into(u2, new Uint32Array(6 * n)), ts.basuOwenSample64Slice(u2));
    assert.deepEqual(ts.basuOwenSampleF32Into(f, new Float32Array(3 * n)), ts.basuOwenSampleF32Slice(f));
    assert.deepEqual(ts.squareRootSampleInto(u2, new Uint32Array(3 * n)), ts.squareRootSampleSlice(u2));
    assert.deepEqual(ts.lowDistortionSampleInto(u2, new Uint32Array(3 * n)), ts.lowDistortionSampleSlice(u2));
    for (const [mapping, s] of [['basu-owen', u], ['square-root', u2], ['low-distortion', u2]]) {
      const p = ts.triangleSample(light, s, mapping);
      assert.deepEqual(into('triangleSampleInto', [light, s, mapping], new Float32Array(3 * n)), p, mapping);
      assert.deepEqual(into('triangleInvertInto', [light, p, mapping], new Uint32Array(s.length)), ts.triangleInvert(light, p, mapping));
    }
    const f2 = Float32Array.from(u2, (w) => (w >>> 8) * 2 ** -24);
    const d = ts.sphericalSample(octant, f2);
    assert.deepEqual(ts.sphericalSampleInto(octant, f2, new Float32Array(3 * n)), d);
    assert.deepEqual(ts.sphericalSampleBasuOwenInto(octant, u, new Float32Array(3 * n)), ts.sphericalSampleBasuOwen(octant, u));
    assert.deepEqual(ts.sphericalInvertInto(octant, d, new Float32Array(2 * n)), ts.sphericalInvert(octant, d));
    assert.deepEqual(ts.sphericalInvertBasuOwenInto(octant, d, new Uint32Array(n)), ts.sphericalInvertBasuOwen(octant, d));
    const o = { randomization: 'owen4', parameter: 7, start: 3 };
    assert.deepEqual(ts.vanDerCorput2Into(new Uint32Array(n), o), ts.vanDerCorput2(n, o));
    assert.deepEqual(ts.vanDerCorput4Into(new Uint32Array(n), o), ts.vanDerCorput4(n, o));
    assert.deepEqual(ts.sobol02Into(new Uint32Array(2 * n), o), ts.sobol02(n, o));
    assert.deepEqual(ts.pcg32Into(new Uint32Array(n), { seed: 42n }), ts.pcg32(n, { seed: 42n }));
  }
  for (const blueNoise of [false, true]) {
    const out = new Uint32Array(2 * 1024);
    assert.equal(ts.pmj02Into(out, { seed: 5, blueNoise }), out);
    assert.deepEqual(out, ts.pmj02(1024, { seed: 5, blueNoise }));
  }
  // Generators straight into the arena.
  const m = ts.memory.u32;
  assert.deepEqual(ts.vanDerCorput4Into(m.subarray(10, 20)), ts.vanDerCorput4(10));
  assert.deepEqual(ts.sobol02Into(m.subarray(20, 40), { start: 9 }), ts.sobol02(10, { start: 9 }));
  assert.deepEqual(ts.pcg32Into(m.subarray(40, 50)), ts.pcg32(10));
  // A mapping from the arena into the arena.
  const s = m.subarray(100, 200), q = m.subarray(200, 350);
  s.set(words(100));
  ts.squareRootSampleInto(s, q);
  assert.deepEqual(q, ts.squareRootSampleSlice(s));
  throwsCode(() => ts.squareRootSampleInto(m.subarray(0, 4), m.subarray(2, 8)), C.OVERLAP);
});

test('full: the scalar out forms', async () => {
  const ts = await load();
  const u3 = new Uint32Array(3), u2 = new Uint32Array(2), u6 = new Uint32Array(6), f3 = new Float32Array(3), f2 = new Float32Array(2);
  assert.equal(ts.basuOwenSample64(1, 2, u6), u6);
  assert.deepEqual(u6, ts.basuOwenSample64(1, 2));
  assert.deepEqual(ts.basuOwenInvert64(u6, u2), ts.basuOwenInvert64(u6));
  assert.deepEqual([...u2], [1, 2]);
  assert.equal(ts.basuOwenSampleF32(0.3, f3), f3);
  assert.deepEqual(f3, ts.basuOwenSampleF32(0.3));
  for (const fam of ['squareRoot', 'lowDistortion']) {
    assert.equal(ts[`${fam}Sample`](5, 6, u3), u3);
    assert.deepEqual(u3, ts[`${fam}Sample`](5, 6));
    assert.deepEqual(ts[`${fam}Invert`](u3, u2), ts[`${fam}Invert`](u3));
    assert.deepEqual(ts[`${fam}SampleF32`](0.25, 0.5, f3), ts[`${fam}SampleF32`](0.25, 0.5));
    assert.deepEqual(ts[`${fam}InvertF32`](f3, f2), ts[`${fam}InvertF32`](f3));
  }
  throwsCode(() => ts.squareRootSample(1, 2, new Uint32Array(2)), C.LENGTH, /squareRootSample: out must hold exactly 3/);
  throwsCode(() => ts.squareRootSampleF32(0.1, 0.2, new Uint32Array(3)), C.INVALID_ARGUMENT, /squareRootSampleF32: out must be a Float32Array/);
  throwsCode(() => ts.basuOwenSample64(1, 2, new Uint32Array(3)), C.LENGTH, /basuOwenSample64: out /);
});

test('full: the Into forms check their arguments', async () => {
  const ts = await load();
  const light = [[0, 2, 0], [1, 2, 0], [0, 2, 1]];
  throwsCode(() => ts.squareRootSampleInto([1, 2, 3], new Uint32Array(3)), C.LENGTH, /squareRootSampleInto: u must hold a multiple of 2/);
  throwsCode(() => ts.squareRootSampleInto([1, 2], new Uint32Array(2)), C.LENGTH, /squareRootSampleInto: out must hold exactly 3/);
  throwsCode(() => ts.basuOwenSampleF32Into([0.5], new Uint32Array(3)), C.INVALID_ARGUMENT, /basuOwenSampleF32Into: out must be a Float32Array/);
  throwsCode(() => ts.basuOwenSampleF32Into([0.5, 'x'], new Float32Array(6)), C.INVALID_ARGUMENT, /basuOwenSampleF32Into: u\[1\] must be a number/);
  throwsCode(() => ts.triangleSampleInto(light, [1], new Float32Array(2)), C.LENGTH, /triangleSampleInto: out must hold exactly 3/);
  throwsCode(() => ts.triangleSampleInto(light, [1], new Float32Array(3), 'bogus'), C.INVALID_ARGUMENT, /triangleSampleInto: mapping/);
  throwsCode(() => ts.triangleSampleInto(light, [-1], new Float32Array(3)), C.INVALID_ARGUMENT, /triangleSampleInto: samples\[0\]/);
  throwsCode(() => ts.triangleSampleInto([[0, 0], [1, 0], [0, 1]], [1], new Float32Array(3)), C.LENGTH, /triangleSampleInto: v must be/);
  throwsCode(() => ts.triangleInvertInto(light, [0, 2, 0], new Uint32Array(2)), C.LENGTH, /triangleInvertInto: out must hold exactly 1/);
  throwsCode(() => ts.sphericalSampleInto(light, [0.5], new Float32Array(3)), C.LENGTH, /sphericalSampleInto: samples must hold a multiple of 2/);
  throwsCode(() => ts.sphericalInvertBasuOwenInto(light, [1, 0, 0], new Float32Array(1)), C.INVALID_ARGUMENT, /sphericalInvertBasuOwenInto: out must be a Uint32Array/);
  throwsCode(() => ts.sphericalSampleInto([[0, 0, 0], [0, 1, 0], [0, 0, 1]], [0.5, 0.5], new Float32Array(3)), -7);
  throwsCode(() => ts.vanDerCorput4Into([0, 0]), C.INVALID_ARGUMENT, /vanDerCorput4Into: out must be a Uint32Array/);
  throwsCode(() => ts.vanDerCorput4Into(new Uint32Array(1), { stat: 3 }), C.INVALID_ARGUMENT, /vanDerCorput4Into: unknown option 'stat'/);
  throwsCode(() => ts.vanDerCorput2Into(new Uint32Array(3), { start: 2 ** 32 - 2 }), -8);
  throwsCode(() => ts.sobol02Into(new Uint32Array(3)), C.LENGTH, /sobol02Into: out must hold a multiple of 2/);
  throwsCode(() => ts.pmj02Into(new Uint32Array(3)), C.LENGTH, /pmj02Into: out /);
  throwsCode(() => ts.pmj02Into(new Uint32Array(6)), -9);
  throwsCode(() => ts.pmj02Into(new Uint32Array(8), { seed: -1 }), C.INVALID_ARGUMENT, /pmj02Into: seed/);
  throwsCode(() => ts.pcg32Into(new Float32Array(2)), C.INVALID_ARGUMENT, /pcg32Into: out must be a Uint32Array/);
  throwsCode(() => ts.pcg32Into(new Uint32Array(2), { seed: -1n }), C.INVALID_ARGUMENT, /pcg32Into: seed/);
});
