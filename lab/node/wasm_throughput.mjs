// Throughput of the npm package's wasm module in node against JS a JS developer would
// write instead (issue 14, goal 4; issue 24's goals at the end). Ratios only: run
// everything in one process.
//
//   bash lab/node/wasm-throughput.sh      (builds the module, then runs this)
//   node lab/node/wasm_throughput.mjs path/to/trisample.wasm
//
// Cases (all over the same N samples, best of REPEATS runs, ns per sample):
// - wasm raw:     the module's export basu_owen_sample(in, n, out) on samples already in
//                 its arena (the module's own speed, no copies, no checks);
// - wasm memory:  ts.basuOwenSampleInto on views of ts.memory (in place, no copies);
// - wasm into:    ts.basuOwenSampleInto(u32s, out) with JS arrays (copy in and out);
// - wasm slice:   the package's ts.basuOwenSampleSlice(u32s) (a fresh output array);
// - wasm scalar:  ts.basuOwenSample(u) once per sample (a fresh Uint32Array(3) each),
//                 and ts.basuOwenSample(u, out) (into one array);
// - wasm f32 slice: ts.basuOwenSampleF32Slice(f32s);
// - JS sqrt:      the traditional map with Math.sqrt from u32 pairs into a Float32Array
//                 (BASELINE, what a JS developer writes);
// - JS seed loop: the seed's 16-step loop with its switch, ported to JS (PORT).
import { readFile } from 'node:fs/promises';
import { instantiate } from '../../platforms/npm/package/index.js';

const N = 1 << 16;
const REPEATS = 15;
const wasmPath = process.argv[2];
const ts = await instantiate(wasmPath, await readFile(wasmPath));

// An xorshift32 stream (any fixed stream will do; the same inputs for every case).
const u32s = new Uint32Array(N);
const pairs = new Uint32Array(2 * N);
let x = 0x2545f491;
const next = () => {
  x ^= x << 13; x >>>= 0; x ^= x >>> 17; x ^= x << 5; x >>>= 0;
  return x;
};
for (let i = 0; i < N; i++) u32s[i] = next();
for (let i = 0; i < 2 * N; i++) pairs[i] = next();
const f32s = Float32Array.from(u32s, (u) => (u >>> 8) * 2 ** -24);

function best(run) {
  run();
  let b = Infinity;
  for (let r = 0; r < REPEATS; r++) {
    const t = process.hrtime.bigint();
    run();
    b = Math.min(b, Number(process.hrtime.bigint() - t));
  }
  return b / N;
}

// BASELINE: traditional square-root map, Math.sqrt, from u32 pairs.
function jsSqrt(p, out) {
  for (let i = 0, n = p.length / 2; i < n; i++) {
    const u0 = (p[2 * i] >>> 8) * 2 ** -24;
    const u1 = (p[2 * i + 1] >>> 8) * 2 ** -24;
    const su = Math.sqrt(u0);
    out[3 * i] = 1 - su;
    out[3 * i + 1] = u1 * su;
    out[3 * i + 2] = su - u1 * su;
  }
}

// PORT: the seed's LowDiscrepancySampleTriangle loop (Pharr 2019) in JS numbers, from
// float samples like the original.
function jsSeed(us, out) {
  for (let i = 0; i < us.length; i++) {
    const uf = (us[i] * 4294967296) >>> 0; // the seed's uint32_t(u * 2^32)
    let ax = 1, ay = 0, bx = 0, by = 1, cx = 0, cy = 0;
    for (let k = 0; k < 16; k++) {
      const d = (uf >>> (2 * (15 - k))) & 3;
      let nax, nay, nbx, nby, ncx, ncy;
      switch (d) {
        case 0:
          nax = (bx + cx) / 2; nay = (by + cy) / 2;
          nbx = (ax + cx) / 2; nby = (ay + cy) / 2;
          ncx = (ax + bx) / 2; ncy = (ay + by) / 2;
          break;
        case 1:
          nax = ax; nay = ay;
          nbx = (ax + bx) / 2; nby = (ay + by) / 2;
          ncx = (ax + cx) / 2; ncy = (ay + cy) / 2;
          break;
        case 2:
          nax = (bx + ax) / 2; nay = (by + ay) / 2;
          nbx = bx; nby = by;
          ncx = (bx + cx) / 2; ncy = (by + cy) / 2;
          break;
        default:
          nax = (cx + ax) / 2; nay = (cy + ay) / 2;
          nbx = (cx + bx) / 2; nby = (cy + by) / 2;
          ncx = cx; ncy = cy;
      }
      ax = nax; ay = nay; bx = nbx; by = nby; cx = ncx; cy = ncy;
    }
    const r0 = (ax + bx + cx) / 3, r1 = (ay + by + cy) / 3;
    out[3 * i] = r0;
    out[3 * i + 1] = r1;
    out[3 * i + 2] = 1 - r0 - r1;
  }
}

// The seed port agrees with the module (exact centroids) to f32 rounding.
{
  const m = 4096;
  const exact = ts.basuOwenSampleF32Slice(f32s.subarray(0, m));
  const seed = new Float32Array(3 * m);
  jsSeed(f32s.subarray(0, m), seed);
  for (let i = 0; i < 3 * m; i++) {
    if (Math.abs(seed[i] - exact[i]) > 1e-6) throw new Error(`seed port differs at ${i}`);
  }
}

// wasm raw: a second instance, to call its exports directly on its own arena.
const { instance } = await WebAssembly.instantiate(await readFile(wasmPath), {});
const xe = instance.exports;
const arena = xe.buffer_words(); // the arena's word offset
new Uint32Array(xe.memory.buffer, xe.buffer() + 4 * arena, N).set(u32s);
// wasm memory: the same through the package, on views of ts.memory.
const io = ts.memory.u32.subarray(0, N);
const ioOut = ts.memory.u32.subarray(N, 4 * N);
io.set(u32s);

const out = new Float32Array(3 * N);
const outU = new Uint32Array(3 * N);
const one = new Uint32Array(3);
const rows = [];
const time = (name, what, run) => rows.push([name, what, best(run)]);
time('wasm_raw', 'module export basu_owen_sample on its arena (no copies, no checks)', () => {
  if (xe.basu_owen_sample(arena, N, arena + N)) throw new Error('raw');
});
time('wasm_raw_one', 'module export basu_owen_sample(in, 1, out), one call per sample', () => {
  for (let i = 0; i < N; i++) xe.basu_owen_sample(arena + i, 1, arena + N + 3 * i);
});
time('wasm_memory', 'package basuOwenSampleInto on ts.memory views (in place)', () => ts.basuOwenSampleInto(io, ioOut));
time('wasm_into', 'package basuOwenSampleInto(u32s, out) (copy in, call, copy out)', () => ts.basuOwenSampleInto(u32s, outU));
time('wasm_slice', 'package basuOwenSampleSlice (a fresh output array)', () => ts.basuOwenSampleSlice(u32s));
time('wasm_f32_slice', 'package basuOwenSampleF32Slice', () => ts.basuOwenSampleF32Slice(f32s));
time('wasm_scalar', 'package basuOwenSample(u), one call per sample (fresh Uint32Array(3))', () => {
  for (let i = 0; i < N; i++) ts.basuOwenSample(u32s[i]);
});
time('wasm_scalar_into', 'package basuOwenSample(u, out), one call per sample', () => {
  for (let i = 0; i < N; i++) ts.basuOwenSample(u32s[i], one);
});
time('js_sqrt', 'BASELINE: JS traditional map, Math.sqrt, u32 pairs -> Float32Array', () => jsSqrt(pairs, out));
time('js_seed_loop', "PORT: the seed's loop in JS (switch per digit)", () => jsSeed(f32s, out));
// The forms agree with each other (and the scalar form) before anything is reported.
{
  const slice = ts.basuOwenSampleSlice(u32s);
  if (slice.some((w, k) => w !== outU[k] || w !== ioOut[k])) throw new Error('the batch forms differ');
  for (const i of [0, 1, N - 1]) if ([...ts.basuOwenSample(u32s[i])].some((w, k) => w !== slice[3 * i + k])) throw new Error('scalar');
}
const ref = rows.find((r) => r[0] === 'wasm_slice')[2];
console.log(`node ${process.version}, N = ${N}, best of ${REPEATS}`);
console.log('| case | what | ns per sample | / wasm_slice |');
console.log('|---|---|---:|---:|');
for (const [name, what, ns] of rows) console.log(`| \`${name}\` | ${what} | ${ns.toFixed(2)} | ${(ns / ref).toFixed(2)} |`);

// Issue 24's goals, as ratios of this run.
const ns = Object.fromEntries(rows.map(([name, , v]) => [name, v]));
const [bestName, bestNs] = ['wasm_memory', 'wasm_into'].map((k) => [k, ns[k]]).sort((a, b) => a[1] - b[1])[0];
const batch = bestNs / ns.js_sqrt;
const [scalarName, scalarNs] = ['wasm_scalar', 'wasm_scalar_into'].map((k) => [k, ns[k]]).sort((a, b) => a[1] - b[1])[0];
const verdict = (ok) => (ok ? 'met' : 'NOT MET');
console.log('');
console.log('| goal (issue 24) | measured | verdict |');
console.log('|---|---:|---|');
console.log(`| best batch form / \`js_sqrt\` <= 1.00 | ${batch.toFixed(2)} (\`${bestName}\`; \`wasm_into\` ${(ns.wasm_into / ns.js_sqrt).toFixed(2)}, \`wasm_slice\` ${(ns.wasm_slice / ns.js_sqrt).toFixed(2)}) | ${verdict(batch <= 1)} |`);
console.log(`| scalar call <= 100 ns | ${scalarNs.toFixed(1)} ns (\`${scalarName}\`; \`wasm_scalar\` ${ns.wasm_scalar.toFixed(1)} ns = ${(ns.wasm_scalar / ns.js_sqrt).toFixed(1)}x \`js_sqrt\`, \`wasm_scalar_into\` ${ns.wasm_scalar_into.toFixed(1)} ns = ${(ns.wasm_scalar_into / ns.js_sqrt).toFixed(1)}x) | ${verdict(scalarNs <= 100)} |`);
