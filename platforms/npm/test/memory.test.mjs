// Typed arrays over the module's own memory (docs/javascript.md, "Views of the module's
// memory"), against the installed package (run by platforms/npm/test.sh): every `…Into`
// form, scalar `out` form and array input given a view of `ts.memory.wasm.buffer`
// outside the arena (the staging area, the stack and data below it, across the arena's
// ends, pages the caller grew) or a detached one is refused with a TrisampleError
// naming the argument, writes nothing, and leaves the instance giving the golden
// vectors; views inside the arena (any element type, any offset) give the answer of
// the same call on plain arrays in a fresh instance.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { load, TrisampleError } from 'trisample';
import { load as loadCore } from 'trisample/core';

const INVALID_ARGUMENT = -12;
let seed = 0x9e3779b9;
const next = () => {
  seed ^= seed << 13; seed >>>= 0; seed ^= seed >>> 17; seed ^= seed << 5; seed >>>= 0;
  return seed;
};
const words = (n) => Uint32Array.from({ length: n }, next);
const unit = (n) => Float32Array.from({ length: n }, () => (next() >>> 8) * 2 ** -24);

// The golden records (tests/golden/vectors.txt) a healthy instance reproduces.
const golden = (family) => readFileSync(process.env.GOLDEN, 'utf8').split('\n')
  .map((line) => line.match(new RegExp(`^${family} \\[(.*)\\] -> \\[(.*)\\]$`)))
  .filter(Boolean)
  .map((m) => [m[1], m[2]].map((s) => s.split(', ').map((w) => parseInt(w, 16))));
const BASU_OWEN = golden('basu_owen::sample');
const SOBOL = golden('sobol::sobol02');
assert.ok(BASU_OWEN.length >= 8 && SOBOL.length >= 8);

/** `ts` is intact: golden Basu–Owen and Sobol′ words, and pmj02(16) a (0, 2)-net. */
function intact(ts, full = true) {
  const u = Uint32Array.from(BASU_OWEN, ([[w]]) => w);
  assert.deepEqual([...ts.basuOwenSampleSlice(u)], BASU_OWEN.flatMap(([, o]) => o), 'golden basu_owen::sample');
  if (!full) return;
  for (const [[i], o] of SOBOL) assert.deepEqual([...ts.sobol02(1, { start: i })], o, `golden sobol02 [${i}]`);
  for (const blueNoise of [false, true]) {
    const p = ts.pmj02(16, { blueNoise });
    // Every elementary interval of 16 cells (1×16, 2×8, 4×4, 8×2, 16×1) holds one point.
    for (let k = 0; k <= 4; k++) {
      const cells = new Set();
      for (let i = 0; i < 16; i++) cells.add(`${p[2 * i] >>> (32 - k)},${p[2 * i + 1] >>> (28 + k)}`);
      assert.equal(cells.size, 16, `pmj02(16, blueNoise ${blueNoise}): ${2 ** k}×${2 ** (4 - k)} strata`);
    }
  }
  assert.equal(ts.triangleArea([[0, 0, 0], [2, 0, 0], [0, 3, 0]]), 3);
}

/** The module's memory map: byte offsets of the staging area and the arena. */
function layout(ts) {
  const arenaByte = ts.memory.u32.byteOffset;
  return { staging: arenaByte - 4 * ts.bufferWords, arena: arenaByte, arenaEnd: arenaByte + 4 * ts.memory.words };
}
/**
 * A `View` of `n` elements of the module's memory at `place`, or undefined where none
 * fits: inside the staging area, at its start, just below it (the pmj02 region), in the
 * data after the 1 MiB stack (where pmj02's tables are), low in the stack, across the
 * arena's start or end, wholly after the arena.
 */
function viewAt(ts, place, View, n) {
  const { staging, arena, arenaEnd } = layout(ts);
  const bytes = n * View.BYTES_PER_ELEMENT, end = ts.memory.wasm.buffer.byteLength;
  const at = {
    staging: staging + 64,
    'staging-start': staging,
    'below-staging': staging - bytes - 8,
    data: 1 << 20,
    stack: 64,
    'across-arena-start': arena - 8,
    'across-arena-end': arenaEnd - bytes + 8,
    'after-arena': arenaEnd,
  }[place];
  if (at < 0 || at + bytes > end || (place.startsWith('across') && bytes < 16)) return undefined;
  return new View(ts.memory.wasm.buffer, at, n);
}
const PLACES = ['staging', 'staging-start', 'below-staging', 'data', 'stack', 'across-arena-start', 'across-arena-end', 'after-arena'];

function refused(f, fn, arg) {
  assert.throws(f, (e) => {
    assert.ok(e instanceof TrisampleError, `${fn}: a TrisampleError, got ${e}`);
    assert.equal(e.code, INVALID_ARGUMENT, `${fn}: code of "${e.message}"`);
    assert.match(e.message, new RegExp(`^${fn}: ${arg.replace(/[[\]]/g, '\\$&')} must not be a (view of the module's memory outside ts\\.memory|detached view)`));
    return true;
  }, `${fn}(${arg} misplaced) must throw`);
}

const light = [[0, 2, 0], [1, 2, 0], [0, 2, 1]];
const octant = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
// Every `…Into` form of the full module: its name, its input's name, type and width
// (none for generators), out's type and width, a valid input of `n` items (from the
// pristine instance `p`), and the call. Generators' outs hold `n` points.
const U = Uint32Array, F = Float32Array;
const INTO = [
  ['basuOwenSampleInto', 'u', U, 1, U, 3, (p, n) => words(n), (t, i, o) => t.basuOwenSampleInto(i, o)],
  ['basuOwenInvertInto', 'b', U, 3, U, 1, (p, n) => p.basuOwenSampleSlice(words(n)), (t, i, o) => t.basuOwenInvertInto(i, o)],
  ['basuOwenSample64Into', 'u', U, 2, U, 6, (p, n) => words(2 * n), (t, i, o) => t.basuOwenSample64Into(i, o)],
  ['basuOwenSampleF32Into', 'u', F, 1, F, 3, (p, n) => unit(n), (t, i, o) => t.basuOwenSampleF32Into(i, o)],
  ['squareRootSampleInto', 'u', U, 2, U, 3, (p, n) => words(2 * n), (t, i, o) => t.squareRootSampleInto(i, o)],
  ['lowDistortionSampleInto', 'u', U, 2, U, 3, (p, n) => words(2 * n), (t, i, o) => t.lowDistortionSampleInto(i, o)],
  ['triangleSampleInto', 'samples', U, 2, F, 3, (p, n) => words(2 * n), (t, i, o) => t.triangleSampleInto(light, i, o, 'square-root')],
  ['triangleInvertInto', 'points', F, 3, U, 1, (p, n) => p.triangleSample(light, words(n)), (t, i, o) => t.triangleInvertInto(light, i, o)],
  ['sphericalSampleInto', 'samples', F, 2, F, 3, (p, n) => unit(2 * n), (t, i, o) => t.sphericalSampleInto(octant, i, o)],
  ['sphericalSampleBasuOwenInto', 'samples', U, 1, F, 3, (p, n) => words(n), (t, i, o) => t.sphericalSampleBasuOwenInto(octant, i, o)],
  ['sphericalInvertInto', 'directions', F, 3, F, 2, (p, n) => p.sphericalSample(octant, unit(2 * n)), (t, i, o) => t.sphericalInvertInto(octant, i, o)],
  ['sphericalInvertBasuOwenInto', 'directions', F, 3, U, 1, (p, n) => p.sphericalSample(octant, unit(2 * n)), (t, i, o) => t.sphericalInvertBasuOwenInto(octant, i, o, { precise: true })],
  ['vanDerCorput2Into', null, null, 0, U, 1, null, (t, i, o) => t.vanDerCorput2Into(o, { randomization: 'owen2', parameter: 5 })],
  ['vanDerCorput4Into', null, null, 0, U, 1, null, (t, i, o) => t.vanDerCorput4Into(o, { start: 7 })],
  ['sobol02Into', null, null, 0, U, 2, null, (t, i, o) => t.sobol02Into(o, { randomization: 'xor', parameter: 9 })],
  ['pmj02Into', null, null, 0, U, 2, null, (t, i, o) => t.pmj02Into(o, { seed: 3 })],
  ['pcg32Into', null, null, 0, U, 1, null, (t, i, o) => t.pcg32Into(o, { seed: 11n })],
];
// n across the chunk boundaries (a chunk is at most 65,536 words of the staging area);
// pmj02 takes powers of two only.
const COUNTS = [1, 5, 20000];
const countFor = (name, n) => (name === 'pmj02Into' ? 2 ** Math.round(Math.log2(n)) : n);

const pristine = await load();

test('reported: out over the staging area, more than one chunk: refused, no wrong words', async () => {
  const ts = await load();
  const n = 20000; // 16,384 samples a chunk: two chunks
  const out = viewAt(ts, 'staging', Uint32Array, 3 * n);
  refused(() => ts.basuOwenSampleInto(words(n), out), 'basuOwenSampleInto', 'out');
  intact(ts);
});

test('reported: out below the staging area: refused, and pmj02(16) still works', async () => {
  const ts = await load();
  // A degenerate light's points are (-40, -40, -40): written over the module's data
  // they broke pmj02 ("TrisampleError -1038086144") for the instance's life.
  const out = viewAt(ts, 'data', Float32Array, 3 * 800);
  const v = [[-40, -40, -40], [-40, -40, -40], [-40, -40, -40]];
  refused(() => ts.triangleSampleInto(v, new Uint32Array(800), out), 'triangleSampleInto', 'out');
  assert.equal(ts.pmj02(16).length, 32);
  intact(ts);
});

test('every Into form refuses out and its input over the module memory outside the arena', async () => {
  const ts = await load();
  let refusals = 0;
  for (const [name, inName, In, inWidth, Out, outWidth, make, call] of INTO) {
    for (const n0 of COUNTS) {
      const n = countFor(name, n0);
      const input = make && make(pristine, n);
      for (const place of PLACES) {
        const out = viewAt(ts, place, Out, n * outWidth);
        if (out) {
          refused(() => call(ts, input, out), name, 'out');
          refusals++;
        }
        if (make) {
          const i = viewAt(ts, place, In, n * inWidth);
          if (i) {
            // (Not filled: the test must not write there itself; refused before reading.)
            refused(() => call(ts, i, new Out(n * outWidth)), name, inName);
            refused(() => call(ts, i, ts.memory[Out === F ? 'f32' : 'u32'].subarray(0, n * outWidth)), name, inName);
            refusals += 2;
          }
        }
      }
    }
  }
  assert.ok(refusals > 500, `${refusals} refusals`);
  intact(ts);
});

test('every Into form: views inside the arena give the plain arrays\' answer (in place and mixed)', async () => {
  const ts = await load();
  for (const [name, , In, inWidth, Out, outWidth, make, call] of INTO) {
    for (const n0 of COUNTS) {
      const n = countFor(name, n0);
      const input = make && make(pristine, n);
      const want = call(pristine, input, new Out(n * outWidth));
      const arenaOf = (View) => (View === F ? ts.memory.f32 : ts.memory.u32);
      // Input at the arena's start, out at its end (ending at the last word).
      const out = arenaOf(Out).subarray(ts.memory.words - n * outWidth);
      out.fill(0);
      let i = input;
      if (make) {
        i = arenaOf(In).subarray(0, n * inWidth);
        i.set(input);
      }
      assert.equal(call(ts, i, out), out, `${name} returns out`);
      assert.deepEqual(out, want, `${name}, n = ${n}, in place`);
      assert.deepEqual(call(ts, i, new Out(n * outWidth)), want, `${name}, n = ${n}, out a JS array`);
      if (make) assert.deepEqual(call(ts, input, out.fill(0)), want, `${name}, n = ${n}, input a JS array`);
    }
  }
  intact(ts);
});

test('the scalar out forms and the array inputs of scalar functions refuse views outside the arena', async () => {
  const ts = await load();
  const SCALAR = [
    ['basuOwenSample', U, 3, (o) => ts.basuOwenSample(5, o)],
    ['basuOwenSample64', U, 6, (o) => ts.basuOwenSample64(5, 6, o)],
    ['basuOwenSampleF32', F, 3, (o) => ts.basuOwenSampleF32(0.5, o)],
    ['basuOwenInvert64', U, 2, (o) => ts.basuOwenInvert64(ts.basuOwenSample64(5, 6), o)],
    ...['squareRoot', 'lowDistortion'].flatMap((f) => [
      [`${f}Sample`, U, 3, (o) => ts[`${f}Sample`](5, 6, o)],
      [`${f}SampleF32`, F, 3, (o) => ts[`${f}SampleF32`](0.25, 0.5, o)],
      [`${f}Invert`, U, 2, (o) => ts[`${f}Invert`]([2 ** 30, 2 ** 31, 2 ** 30], o)],
      [`${f}InvertF32`, F, 2, (o) => ts[`${f}InvertF32`]([0.25, 0.5, 0.25], o)],
    ]),
  ];
  for (const [fn, Out, width, call] of SCALAR) {
    for (const place of PLACES) {
      const out = viewAt(ts, place, Out, width);
      if (out) refused(() => call(out), fn, 'out');
    }
    const inArena = ts.memory[Out === F ? 'f32' : 'u32'].subarray(100, 100 + width);
    assert.equal(call(inArena), inArena, `${fn}: an arena out is filled and returned`);
    assert.deepEqual(inArena, call(new Out(width)));
  }
  for (const place of PLACES) {
    const s = viewAt(ts, place, Uint32Array, 3);
    if (s) {
      refused(() => ts.basuOwenInvert(s), 'basuOwenInvert', 'b');
      refused(() => ts.squareRootInvert(s), 'squareRootInvert', 'b');
      refused(() => ts.basuOwenSampleSlice(s), 'basuOwenSampleSlice', 'u');
    }
    const v = viewAt(ts, place, Float32Array, 9);
    if (v) {
      refused(() => ts.triangleArea(v), 'triangleArea', 'v');
      refused(() => ts.sphericalSolidAngle(v), 'sphericalSolidAngle', 'v');
      refused(() => ts.triangleSample(v, [1]), 'triangleSample', 'v');
      // A vertex of its own (its first 3 floats: inside the arena for across-arena-end).
      if (place !== 'across-arena-end') refused(() => ts.triangleArea([v.subarray(0, 3), [1, 2, 0], [0, 2, 1]]), 'triangleArea', 'v[0]');
    }
  }
  // In the arena: the plain arrays' answers.
  const vs = ts.memory.f32.subarray(7, 16);
  vs.set(light.flat());
  assert.equal(ts.triangleArea(vs), 0.5);
  assert.deepEqual(ts.triangleSample(vs, [1, 2]), pristine.triangleSample(light, [1, 2]));
  intact(ts);
});

test('views of other element types and unaligned offsets: refused outside the arena, copied inside it', async () => {
  const ts = await load();
  const { staging, arena } = layout(ts);
  const buf = ts.memory.wasm.buffer;
  for (const [View, at] of [[Uint8Array, staging + 3], [Uint8Array, (1 << 20) + 1], [Uint16Array, staging - 6], [Float64Array, arena - 8], [Int32Array, 4]]) {
    const u = new View(buf, at, 12);
    refused(() => ts.basuOwenSampleInto(u, new Uint32Array(36)), 'basuOwenSampleInto', 'u');
    refused(() => ts.basuOwenSampleF32Slice(u), 'basuOwenSampleF32Slice', 'u');
  }
  // Inside the arena, at an odd byte: the bytes are samples like any other array's.
  const bytes = new Uint8Array(buf, arena + 4001, 257);
  bytes.forEach((_, k) => { bytes[k] = (k * 37) & 255; });
  assert.deepEqual(ts.basuOwenSampleInto(bytes, new Uint32Array(3 * 257)), pristine.basuOwenSampleSlice([...bytes]));
  const f64 = new Float64Array(buf, arena + 8 * 1000, 6);
  f64.set([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]);
  assert.deepEqual(ts.basuOwenSampleF32Slice(f64), pristine.basuOwenSampleF32Slice([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]));
  intact(ts);
});

test('after the memory grows: stale views refused, the grown pages refused, new arena views work', async () => {
  for (const [label, loader] of [['full', load], ['core', loadCore]]) {
    const ts = await loader();
    const full = label === 'full';
    const n = 20000;
    const u = words(n);
    const oldIn = ts.memory.u32.subarray(0, n), oldOut = ts.memory.u32.subarray(n, 4 * n);
    oldIn.set(u);
    const oldEnd = ts.memory.wasm.buffer.byteLength;
    ts.memory.wasm.grow(2);
    assert.equal(oldIn.length, 0, 'detached by the growth');
    refused(() => ts.basuOwenSampleInto(oldIn, new Uint32Array(0)), 'basuOwenSampleInto', 'u');
    refused(() => ts.basuOwenSampleInto(u, oldOut), 'basuOwenSampleInto', 'out');
    refused(() => ts.basuOwenInvertInto(new Uint32Array(0), oldOut), 'basuOwenInvertInto', 'out');
    refused(() => ts.basuOwenSample(1, oldOut), 'basuOwenSample', 'out');
    const grown = new Uint32Array(ts.memory.wasm.buffer, oldEnd, 3 * 1000);
    refused(() => ts.basuOwenSampleInto(u.subarray(0, 1000), grown), 'basuOwenSampleInto', 'out');
    refused(() => ts.basuOwenInvertInto(grown, new Uint32Array(1000)), 'basuOwenInvertInto', 'b');
    if (full) {
      for (const [name, , , , Out, outWidth, , call] of INTO.filter((e) => !e[6])) {
        refused(() => call(ts, null, oldOut), name, 'out');
        const g = new Out(ts.memory.wasm.buffer, oldEnd + 4096, countFor(name, 64) * outWidth);
        refused(() => call(ts, null, g), name, 'out');
      }
      refused(() => ts.triangleSampleInto(light, u.subarray(0, 1000), new Float32Array(ts.memory.wasm.buffer, oldEnd, 3000)), 'triangleSampleInto', 'out');
    }
    // The arena's new views: its contents kept, in place again.
    const io = ts.memory.u32.subarray(0, n), out = ts.memory.u32.subarray(n, 4 * n);
    assert.deepEqual(io, u);
    ts.basuOwenSampleInto(io, out);
    assert.deepEqual(out, pristine.basuOwenSampleSlice(u));
    intact(ts, full);
  }
});

test('a typed array that misreports itself (subclass, own property, Proxy) cannot smuggle in a view', async () => {
  const ts = await load();
  const buf = ts.memory.wasm.buffer, decoy = new Uint32Array(3000);
  class Liar extends Uint32Array {
    get buffer() { return decoy.buffer; }
    get byteOffset() { return 0; }
  }
  const liar = new Liar(buf, 1 << 20, 3000);
  refused(() => ts.basuOwenSampleInto(words(1000), liar), 'basuOwenSampleInto', 'out');
  const shadow = new Float32Array(buf, 1 << 20, 2400);
  Object.defineProperty(shadow, 'buffer', { value: new ArrayBuffer(9600) });
  refused(() => ts.triangleSampleInto(light, new Uint32Array(800), shadow), 'triangleSampleInto', 'out');
  // A subclass of the caller's own buffer works like the plain array.
  const mine = new Liar(3000);
  assert.equal(ts.basuOwenSampleInto(Uint32Array.of(...words(1000)), mine), mine);
  // A Proxy is no typed array: its elements are read once and checked, like an array's.
  let reads = 0;
  const proxy = new Proxy(new Uint32Array(4).fill(9), {
    get(t, k) { if (k === 'length') return reads++ < 3 ? 4 : 400000; return Reflect.get(t, k); },
  });
  const arenaBefore = ts.memory.u32.slice(0, 1024);
  const got = (() => { try { return ts.basuOwenSampleSlice(proxy); } catch (e) { return e; } })();
  if (got instanceof Error) assert.ok(got instanceof TrisampleError, `a TrisampleError, got ${got}`);
  else assert.deepEqual([...got], [...pristine.basuOwenSampleSlice([9, 9, 9, 9])].slice(0, got.length));
  assert.deepEqual(ts.memory.u32.slice(0, 1024), arenaBefore, 'the arena is untouched');
  // Vertices: a subclass's own `length` is not believed, and an array-like need not be
  // iterable (before: a LENGTH error, a TypeError).
  class Short extends Float32Array { get length() { return 3; } }
  assert.equal(ts.triangleArea(new Short(light.flat())), 0.5);
  assert.equal(ts.triangleArea([{ length: 3, 0: 0, 1: 2, 2: 0 }, [1, 2, 0], [0, 2, 1]]), 0.5);
  assert.equal(ts.triangleArea({ length: 3, 0: [0, 2, 0], 1: [1, 2, 0], 2: [0, 2, 1] }), 0.5);
  // A vertex whose getter grows the memory: a view checked before it was copied then,
  // one checked after it is detached and refused.
  const grower = { length: 3, get 0() { ts.memory.wasm.grow(1); return 1; }, 1: 2, 2: 0 };
  const first = ts.memory.f32.subarray(0, 3);
  first.set(light[0]);
  assert.equal(ts.triangleArea([first, grower, light[2]]), 0.5);
  const last = ts.memory.f32.subarray(3, 6);
  last.set(light[2]);
  refused(() => ts.triangleArea([light[0], grower, last]), 'triangleArea', 'v[2]');
  intact(ts);
});

test('an input and out sharing the caller\'s bytes across chunks give the plain answer', async () => {
  const ts = await load();
  const n = 40000; // three chunks of 16,384 samples
  const u = words(n), want = pristine.basuOwenSampleSlice(u);
  const bytes = new Uint32Array(5 * n);
  bytes.set(u, n);
  // out starts before the input and runs over it: chunk 1's output overwrites chunk 2's input.
  assert.deepEqual(ts.basuOwenSampleInto(bytes.subarray(n, 2 * n), bytes.subarray(0, 3 * n)), want);
  bytes.set(u, 0);
  const inv = pristine.basuOwenInvertSlice(want);
  const b = new Uint32Array(3 * n);
  b.set(want);
  assert.deepEqual(ts.basuOwenInvertInto(b, b.subarray(n, 2 * n)), inv);
  intact(ts);
});
