// trisample for JavaScript: the Rust crate's wasm module (no allocator) behind typed
// arrays. `const ts = await load();` in node or a browser (or `load(bytes)` with the
// module's bytes). Inputs are copied into the module's reserved buffer, outputs copied
// out: every function returns fresh typed arrays. Batches larger than the buffer are
// processed in chunks.

const RANGE = -1, INVALID = -2, NON_FINITE = -3, ZERO = -4, GENERATOR = -5;
const MESSAGES = {
  [RANGE]: 'a count or offset is out of range',
  [INVALID]: 'barycentric words must sum to exactly 2^32',
  [NON_FINITE]: 'a vertex coordinate is NaN or infinite',
  [ZERO]: 'a vertex is the zero vector',
  [GENERATOR]: 'the generator refused the request (count, index range or scratch)',
};

/** The error every function throws for a code the module returned. */
export class TrisampleError extends Error {
  constructor(code) {
    super(MESSAGES[code] ?? `trisample error ${code}`);
    this.name = 'TrisampleError';
    this.code = code;
  }
}

async function bytesOf(file, source) {
  if (source !== undefined) return source;
  const url = new URL(file, import.meta.url);
  if (typeof process !== 'undefined' && process.versions?.node && url.protocol === 'file:') {
    const { readFile } = await import('node:fs/promises');
    return readFile(url);
  }
  const response = await fetch(url);
  return response.arrayBuffer();
}

/** Instantiates a module and wraps what it exports. @internal */
export async function instantiate(file, source) {
  const { instance } = await WebAssembly.instantiate(await bytesOf(file, source), {});
  const x = instance.exports;
  const base = x.buffer() / 4;
  const words = x.buffer_words();
  const u32 = () => new Uint32Array(x.memory.buffer);
  const f32 = () => new Float32Array(x.memory.buffer);
  const check = (code) => {
    if (code < 0) throw new TrisampleError(code);
  };

  // A batch: `input` (words, `inWidth` per item) through `fn(inOff, n, outOff)` into
  // `outWidth` words per item, in chunks that fit the buffer after `reserved` words.
  function batch(fn, input, inWidth, outWidth, Out, reserved = 0) {
    const n = input.length / inWidth;
    if (!Number.isInteger(n)) throw new TrisampleError(RANGE);
    const out = new Out(n * outWidth);
    const chunk = Math.max(1, Math.floor((words - reserved) / (inWidth + outWidth)));
    const view = Out === Float32Array ? f32 : u32;
    const inView = input instanceof Float32Array ? f32 : u32;
    for (let k = 0; k < n; k += chunk) {
      const m = Math.min(chunk, n - k);
      const inOff = reserved, outOff = reserved + m * inWidth;
      inView().set(input.subarray(k * inWidth, (k + m) * inWidth), base + inOff);
      check(fn(inOff, m, outOff));
      out.set(view().subarray(base + outOff, base + outOff + m * outWidth), k * outWidth);
    }
    return out;
  }
  const one = (fn, input, inWidth, outWidth, Out, reserved) =>
    batch(fn, input, inWidth, outWidth, Out, reserved);

  const ts = {
    bufferWords: words,
    basuOwenSample: (u) => one(x.basu_owen_sample, Uint32Array.of(u), 1, 3, Uint32Array),
    basuOwenSampleSlice: (u) => batch(x.basu_owen_sample, Uint32Array.from(u), 1, 3, Uint32Array),
    basuOwenInvert: (b) => one(x.basu_owen_invert, Uint32Array.from(b), 3, 1, Uint32Array)[0],
    basuOwenInvertSlice: (b) => batch(x.basu_owen_invert, Uint32Array.from(b), 3, 1, Uint32Array),
  };
  if (!x.basu_owen_sample_64) return ts; // the core module

  const vertices = (v) => {
    const flat = Float32Array.from(v.flat ? v.flat() : v);
    if (flat.length !== 9) throw new TrisampleError(RANGE);
    f32().set(flat, base);
    return 0; // word offset of the vertices; batches start after them
  };
  const generator = (fn, n, width, args) => {
    const out = new Uint32Array(n * width);
    if (n * width > words) throw new TrisampleError(RANGE);
    check(fn(...args, n, 0));
    out.set(u32().subarray(base, base + n * width));
    return out;
  };
  const RANDOMIZATION = { none: 0, 'cranley-patterson': 1, xor: 2, owen2: 3, owen4: 4 };
  const kind = (r = 'none') => {
    const k = RANDOMIZATION[r];
    if (k === undefined) throw new TrisampleError(RANGE);
    return k;
  };
  const MAPPING = { 'basu-owen': [0, 1], 'square-root': [1, 2], 'low-distortion': [2, 2] };
  const mapping = (m) => {
    const found = MAPPING[m];
    if (!found) throw new TrisampleError(RANGE);
    return found;
  };

  Object.assign(ts, {
    basuOwenSample64: (hi, lo) => one(x.basu_owen_sample_64, Uint32Array.of(hi, lo), 2, 6, Uint32Array),
    basuOwenSample64Slice: (u) => batch(x.basu_owen_sample_64, Uint32Array.from(u), 2, 6, Uint32Array),
    basuOwenInvert64: (b) => one(x.basu_owen_invert_64, Uint32Array.from(b), 6, 2, Uint32Array),
    basuOwenSampleF32: (u) => one(x.basu_owen_sample_f32, Float32Array.of(u), 1, 3, Float32Array),
    basuOwenSampleF32Slice: (u) => batch(x.basu_owen_sample_f32, Float32Array.from(u), 1, 3, Float32Array),
    basuOwenInvertF32: (b) => one(x.basu_owen_invert_f32, Float32Array.from(b), 3, 1, Float32Array)[0],
    squareRootSample: (u0, u1) => one(x.square_root_sample, Uint32Array.of(u0, u1), 2, 3, Uint32Array),
    squareRootSampleSlice: (u) => batch(x.square_root_sample, Uint32Array.from(u), 2, 3, Uint32Array),
    squareRootInvert: (b) => one(x.square_root_invert, Uint32Array.from(b), 3, 2, Uint32Array),
    squareRootSampleF32: (u0, u1) => one(x.square_root_sample_f32, Float32Array.of(u0, u1), 2, 3, Float32Array),
    squareRootInvertF32: (b) => one(x.square_root_invert_f32, Float32Array.from(b), 3, 2, Float32Array),
    lowDistortionSample: (u0, u1) => one(x.low_distortion_sample, Uint32Array.of(u0, u1), 2, 3, Uint32Array),
    lowDistortionSampleSlice: (u) => batch(x.low_distortion_sample, Uint32Array.from(u), 2, 3, Uint32Array),
    lowDistortionInvert: (b) => one(x.low_distortion_invert, Uint32Array.from(b), 3, 2, Uint32Array),
    lowDistortionSampleF32: (u0, u1) => one(x.low_distortion_sample_f32, Float32Array.of(u0, u1), 2, 3, Float32Array),
    lowDistortionInvertF32: (b) => one(x.low_distortion_invert_f32, Float32Array.from(b), 3, 2, Float32Array),

    triangleArea(v) {
      vertices(v);
      const a = x.triangle_area(0);
      if (a < 0) throw new TrisampleError(NON_FINITE);
      return a;
    },
    triangleSample(v, samples, m = 'basu-owen') {
      const [id, width] = mapping(m);
      vertices(v);
      return batch((i, n, o) => x.triangle_sample(0, id, i, n, o), Uint32Array.from(samples), width, 3, Float32Array, 9);
    },
    triangleInvert(v, points, m = 'basu-owen') {
      const [id, width] = mapping(m);
      vertices(v);
      return batch((i, n, o) => x.triangle_invert(0, id, i, n, o), Float32Array.from(points), 3, width, Uint32Array, 9);
    },
    sphericalSolidAngle(v) {
      vertices(v);
      const a = x.spherical_solid_angle(0);
      if (a < 0) throw new TrisampleError(NON_FINITE);
      return a;
    },
    sphericalSample(v, samples) {
      vertices(v);
      return batch((i, n, o) => x.spherical_sample(0, 0, i, n, o), Float32Array.from(samples), 2, 3, Float32Array, 9);
    },
    sphericalSampleBasuOwen(v, samples) {
      vertices(v);
      return batch((i, n, o) => x.spherical_sample(0, 1, i, n, o), Uint32Array.from(samples), 1, 3, Float32Array, 9);
    },
    sphericalInvert(v, directions) {
      vertices(v);
      return batch((i, n, o) => x.spherical_invert(0, 0, i, n, o), Float32Array.from(directions), 3, 2, Float32Array, 9);
    },
    sphericalInvertBasuOwen(v, directions) {
      vertices(v);
      return batch((i, n, o) => x.spherical_invert(0, 1, i, n, o), Float32Array.from(directions), 3, 1, Uint32Array, 9);
    },

    vanDerCorput2: (n, { start = 0, randomization, parameter = 0 } = {}) =>
      generator(x.van_der_corput, n, 1, [2, kind(randomization), parameter >>> 0, start >>> 0]),
    vanDerCorput4: (n, { start = 0, randomization, parameter = 0 } = {}) =>
      generator(x.van_der_corput, n, 1, [4, kind(randomization), parameter >>> 0, start >>> 0]),
    sobol02: (n, { start = 0, randomization, parameter = 0 } = {}) =>
      generator(x.sobol02, n, 2, [kind(randomization), parameter >>> 0, start >>> 0]),
    pmj02(n, { seed = 0n, blueNoise = false } = {}) {
      const bn = blueNoise ? 1 : 0;
      const scratch = x.pmj02_scratch_words(bn, n);
      if (scratch === 0 || 2 * n + scratch > words) throw new TrisampleError(GENERATOR);
      const s = BigInt.asUintN(64, BigInt(seed));
      check(x.pmj02(bn, Number(s & 0xffffffffn), Number(s >> 32n), n, 0, 2 * n, scratch));
      return u32().slice(base, base + 2 * n);
    },
    pcg32(n, { seed = 0n, stream = 54n } = {}) {
      const [s, t] = [seed, stream].map((x) => BigInt.asUintN(64, BigInt(x)));
      const hi = (x) => Number(x >> 32n), lo = (x) => Number(x & 0xffffffffn);
      return generator(x.pcg32, n, 1, [hi(s), lo(s), hi(t), lo(t)]);
    },
    blueNoiseOffset: (px, py, dim) => x.blue_noise(px >>> 0, py >>> 0, dim >>> 0) >>> 0,
  });
  return ts;
}

/** Loads the full module (every family). */
export async function load(source) {
  return instantiate('./trisample.wasm', source);
}
