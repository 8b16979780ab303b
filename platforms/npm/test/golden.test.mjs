// The installed package against tests/golden/vectors.txt (GOLDEN names the file), as a
// user's project would import it; and the golden generator itself compiled to wasm32
// (GOLDEN_WASM names the module, platforms/npm/golden-wasm), whose text must be the
// file's, bit for bit. Run by platforms/npm/test.sh under `node --test`.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { load, TrisampleError } from 'trisample';
import { load as loadCore } from 'trisample/core';

const golden = readFileSync(process.env.GOLDEN, 'utf8');
const words = (s) => (s === '[]' ? [] : s.slice(1, -1).split(', ').map((w) => parseInt(w, 16)));
// The names records() was asked for: the last test fails on any other name in the file
// that is not in ABSENT.
const asked = new Set();
function records(name) {
  asked.add(name);
  return golden
    .trimEnd()
    .split('\n')
    .map((line) => line.match(/^(\S+) (\[.*\]) -> (\[.*\])$/))
    .filter((m) => m && m[1] === name)
    .map((m) => [words(m[2]), words(m[3])]);
}
const f32 = (w) => new Float32Array(Uint32Array.of(...w).buffer);
const bitsOf = (a) => [...new Uint32Array(Float32Array.from(a).buffer)];

// Every golden record of `name`, through a batch function of the package.
function each(name, inWidth, run) {
  const rs = records(name);
  assert.ok(rs.length > 0, `${name}: golden records present`);
  const input = rs.flatMap(([i]) => i);
  assert.equal(input.length, rs.length * inWidth);
  const out = [...run(input)];
  assert.deepEqual(out, rs.flatMap(([, o]) => o), name);
}

for (const [label, loader] of [['full', load], ['core', loadCore]]) {
  test(`${label}: Basu–Owen both ways, scalar and slice, match the golden vectors`, async () => {
    const ts = await loader();
    for (const [[u], out] of records('basu_owen::sample')) {
      assert.deepEqual([...ts.basuOwenSample(u)], out);
    }
    each('basu_owen::sample', 1, (i) => ts.basuOwenSampleSlice(Uint32Array.from(i)));
    for (const [b, [u]] of records('basu_owen::invert')) assert.equal(ts.basuOwenInvert(b), u);
    each('basu_owen::invert', 3, (i) => ts.basuOwenInvertSlice(i));
    assert.throws(() => ts.basuOwenInvert([1, 2, 3]), TrisampleError);
    // Larger than the module's buffer: chunked, and still the scalar map.
    const many = Uint32Array.from({ length: ts.bufferWords }, (_, k) => (k * 2654435769) >>> 0);
    const all = ts.basuOwenSampleSlice(many);
    assert.equal(all.length, 3 * many.length);
    assert.deepEqual([...all.subarray(-3)], [...ts.basuOwenSample(many[many.length - 1])]);
  });
}

test('full: every other family in the golden vectors', async () => {
  const ts = await load();
  each('basu_owen::sample_64', 2, (i) => ts.basuOwenSample64Slice(i));
  for (const [b, out] of records('basu_owen::invert_64')) assert.deepEqual([...ts.basuOwenInvert64(b)], out);
  each('basu_owen::sample_f32', 1, (i) => bitsOf(ts.basuOwenSampleF32Slice(f32(i))));
  for (const [b, out] of records('basu_owen::invert_f32')) {
    // The golden record has b0, b1; b2 is not read.
    assert.deepEqual(bitsOf([ts.basuOwenInvertF32([...f32(b), 0])]), out);
  }
  each('square_root::sample', 2, (i) => ts.squareRootSampleSlice(i));
  for (const [b, out] of records('square_root::invert')) assert.deepEqual([...ts.squareRootInvert(b)], out);
  each('low_distortion::sample', 2, (i) => ts.lowDistortionSampleSlice(i));
  for (const [b, out] of records('low_distortion::invert')) assert.deepEqual([...ts.lowDistortionInvert(b)], out);
  for (const [[i], out] of records('radical_inverse::van_der_corput_base2')) {
    assert.deepEqual([...ts.vanDerCorput2(1, { start: i })], out);
  }
  for (const [[i], out] of records('radical_inverse::van_der_corput_base4')) {
    assert.deepEqual([...ts.vanDerCorput4(1, { start: i })], out);
  }
  for (const [[i], out] of records('sobol::sobol02')) assert.deepEqual([...ts.sobol02(1, { start: i })], out);
});

test('full: world-space and spherical triangles, generators', async () => {
  const ts = await load();
  const light = [[0, 2, 0], [1, 2, 0], [0, 2, 1]];
  assert.equal(ts.triangleArea(light), 0.5);
  const u = ts.vanDerCorput4(16, { randomization: 'owen4', parameter: 7 });
  const p = ts.triangleSample(light, u);
  assert.equal(p.length, 48);
  for (let k = 0; k < 16; k++) assert.equal(p[3 * k + 1], 2);
  assert.deepEqual([...ts.triangleInvert(light, p)], [...u]);
  assert.throws(() => ts.triangleArea([[NaN, 0, 0], [1, 0, 0], [0, 1, 0]]), TrisampleError);
  const octant = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  assert.ok(Math.abs(ts.sphericalSolidAngle(octant) - Math.PI / 2) < 1e-6);
  const d = ts.sphericalSampleBasuOwen(octant, u);
  for (let k = 0; k < 16; k++) {
    const [x, y, z] = d.subarray(3 * k, 3 * k + 3);
    assert.ok(x >= 0 && y >= 0 && z >= 0 && Math.abs(x * x + y * y + z * z - 1) < 1e-6);
  }
  assert.deepEqual([...ts.sphericalInvertBasuOwen(octant, d)].map((s) => s >>> 16), [...u].map((s) => s >>> 16));
  const pts = ts.pmj02(64, { seed: 3n, blueNoise: true });
  assert.equal(pts.length, 128);
  // pmj02: one point in each of the 8 × 8 strata.
  const cells = new Set();
  for (let k = 0; k < 64; k++) cells.add(`${pts[2 * k] >>> 29},${pts[2 * k + 1] >>> 29}`);
  assert.equal(cells.size, 64);
  assert.throws(() => ts.pmj02(3), TrisampleError);
  assert.equal(typeof ts.blueNoiseOffset(1, 2, 0), 'number');
  // Pcg32(42, 54): its first output is O'Neill's published 0xa15c02b7.
  assert.equal(ts.pcg32(1, { seed: 42 })[0], 0xa15c02b7);
});

// Spherical triangles: the f64 path's lines (`spherical::`) through `{ precise: true }`,
// the f32 fast path's (`spherical::fast::`) through the default, scalar and batch.
test('full: spherical triangles on both paths match the golden vectors', async () => {
  const ts = await load();
  for (const [prefix, options] of [['spherical::', { precise: true }], ['spherical::fast::', undefined]]) {
    const opt = options === undefined ? [] : [options];
    const tri = (i) => f32(i.slice(0, 9));
    const solid = records(`${prefix}solid_angle`);
    assert.ok(solid.length > 0, `${prefix}solid_angle: golden records present`);
    for (const [i, out] of solid) assert.deepEqual(bitsOf([ts.sphericalSolidAngle(tri(i), ...opt)]), out);
    const families = [
      ['sample', 11, (t, rest) => ts.sphericalSample(t, f32(rest), ...opt)],
      ['invert', 12, (t, rest) => ts.sphericalInvert(t, f32(rest), ...opt)],
      ['sample_basu_owen', 10, (t, rest) => ts.sphericalSampleBasuOwen(t, Uint32Array.from(rest), ...opt)],
    ];
    for (const [family, width, run] of families) {
      const rs = records(`${prefix}${family}`);
      assert.ok(rs.length > 0, `${prefix}${family}: golden records present`);
      for (const [i, out] of rs) {
        assert.equal(i.length, width);
        assert.deepEqual(bitsOf(run(tri(i), i.slice(9))), out, `${prefix}${family} ${i}`);
      }
    }
  }
  // The Into forms take the options after `out`; a wrong option throws.
  const [[i, out]] = records('spherical::sample');
  const o = new Float32Array(3);
  assert.deepEqual(bitsOf(ts.sphericalSampleInto(f32(i.slice(0, 9)), f32(i.slice(9)), o, { precise: true })), out);
  assert.throws(() => ts.sphericalSample(f32(i.slice(0, 9)), f32(i.slice(9)), { precise: 1 }), TrisampleError);
  assert.throws(() => ts.sphericalSolidAngle(f32(i.slice(0, 9)), { fast: true }), TrisampleError);
});

// Every line of the file, the families below that the package has no function for
// included, computed on wasm32 by the generator the host test runs.
test('the golden generator on wasm32 prints the golden file, bit for bit', async () => {
  const { instance } = await WebAssembly.instantiate(readFileSync(process.env.GOLDEN_WASM), {});
  const { memory, golden: write, __heap_base: heapBase } = instance.exports;
  const base = heapBase.value;
  for (let capacity = 1 << 16; ; capacity *= 2) {
    const end = base + capacity;
    if (end > memory.buffer.byteLength) memory.grow(Math.ceil((end - memory.buffer.byteLength) / 65536));
    const len = write(base, capacity);
    if (len !== 0xffffffff) {
      assert.equal(new TextDecoder().decode(new Uint8Array(memory.buffer, base, len)), golden);
      break;
    }
    assert.ok(capacity < 1 << 26, 'the golden text fits in 64 MiB');
  }
});

// Families of the golden file the package does not check here, with the reason; any
// other name the tests above did not ask for fails.
const ABSENT = {
  'random::Pcg32::new': 'pcg32 is checked by its published first output (above)',
  'random::Pcg32::from_seed': 'no seed-only constructor in the package',
  'random::hash32': 'no hash in the package',
  'random::hash32_pair': 'no hash in the package',
  'mesh::table': 'no mesh in the package',
  'mesh::sample': 'no mesh in the package',
  'mesh::apportion': 'no mesh in the package',
  'mesh::table_i32': 'no mesh in the package',
  'mesh::sample_i32': 'no mesh in the package',
  'mesh::apportion_i32': 'no mesh in the package',
};
test('every golden family is checked above or listed as absent', () => {
  const names = new Set(golden.trimEnd().split('\n').map((line) => line.split(' ')[0]));
  const unknown = [...names].filter((n) => !asked.has(n) && !(n in ABSENT));
  assert.deepEqual(unknown, [], 'golden families no test checks');
  const stale = Object.keys(ABSENT).filter((n) => !names.has(n) || asked.has(n));
  assert.deepEqual(stale, [], 'ABSENT entries that are checked or gone');
});

