// trisample for JavaScript: the Rust crate's wasm module (no allocator) behind typed
// arrays. `const ts = await load();` in node or a browser (or `load(bytes)` with the
// module's bytes). Every argument is checked first (a bad one throws a TrisampleError
// naming it; nothing wraps). Inputs are copied into the module's reserved buffer,
// outputs copied out: every function returns fresh typed arrays. Batches larger than
// the buffer are processed in chunks.

// The error codes are the C library's (platforms/c/include/trisample.h,
// `TRISAMPLE_ERROR_*`) for the same cause.
export const ErrorCode = Object.freeze({
  LENGTH: -3,
  NOT_A_POINT: -5,
  NON_FINITE: -6,
  ZERO_LENGTH: -7,
  INDEX_OVERFLOW: -8,
  UNSUPPORTED_COUNT: -9,
  SCRATCH_TOO_SMALL: -10,
  NO_VALID_STRATUM: -11,
  INVALID_ARGUMENT: -12,
});
const E = ErrorCode;
const MESSAGES = {
  [E.LENGTH]: 'a length is wrong or a count is out of range',
  [E.NOT_A_POINT]: 'barycentric words must sum to exactly 2^32',
  [E.NON_FINITE]: 'a vertex coordinate is NaN or infinite',
  [E.ZERO_LENGTH]: 'a vertex is the zero vector',
  [E.INDEX_OVERFLOW]: 'the indices run past 2^32 - 1 (start + n > 2^32)',
  [E.UNSUPPORTED_COUNT]: 'the count is not one the generator supports (pmj02: a power of two in 1..=65536)',
  [E.SCRATCH_TOO_SMALL]: 'the scratch buffer is too small',
  [E.NO_VALID_STRATUM]: 'pmj02 found no valid stratum',
  [E.INVALID_ARGUMENT]: 'an argument is outside its domain',
};

/**
 * The error every function throws: for a code the module returned, and for an argument
 * the JS side refused (`INVALID_ARGUMENT`, or `LENGTH` for a wrong length; the message
 * then names the function and the argument).
 */
export class TrisampleError extends Error {
  constructor(code, message) {
    super(message ?? MESSAGES[code] ?? `trisample error ${code}`);
    this.name = 'TrisampleError';
    this.code = code;
  }
}

// ---- Argument checks: every argument of every function, before anything runs.

/** A short rendering of a bad value for a message. */
function show(x) {
  let s;
  if (typeof x === 'string') s = JSON.stringify(x);
  else if (typeof x === 'bigint') s = `${x}n`;
  else if (typeof x === 'number' || typeof x === 'boolean' || x == null) s = String(x);
  else if (typeof x === 'symbol' || typeof x === 'function') s = typeof x;
  else if (Array.isArray(x)) s = `an array of ${x.length}`;
  else s = Object.prototype.toString.call(x);
  return s.length > 40 ? `${s.slice(0, 37)}...` : s;
}
const invalid = (fn, what, x) => new TrisampleError(E.INVALID_ARGUMENT, `${fn}: ${what}, got ${show(x)}`);
const isU32 = (x) => typeof x === 'number' && Number.isInteger(x) && x >= 0 && x <= 0xffffffff;

/** A u32: an integer number in 0..2^32 (never wrapped). */
function u32Arg(fn, name, x) {
  if (!isU32(x)) throw invalid(fn, `${name} must be an integer in 0..2^32`, x);
  return x;
}
/** A count: a non-negative integer number (the generator decides how many it has). */
function countArg(fn, name, x) {
  if (!(Number.isSafeInteger(x) && x >= 0)) throw invalid(fn, `${name} must be a non-negative integer`, x);
  return x;
}
/** A float (an f32 sample, coordinate or direction): any number, never a non-number. */
function numberArg(fn, name, x) {
  if (typeof x !== 'number') throw invalid(fn, `${name} must be a number`, x);
  return x;
}
/** A 64-bit seed: a bigint in 0..2^64 or a safe non-negative integer number. */
function u64Arg(fn, name, x) {
  if (typeof x === 'bigint' ? x >= 0n && x < 1n << 64n : Number.isSafeInteger(x) && x >= 0) return BigInt(x);
  throw invalid(fn, `${name} must be an integer in 0..2^64 (a bigint or a safe integer)`, x);
}
const isArrayLike = (a) =>
  Array.isArray(a) ||
  (ArrayBuffer.isView(a) && !(a instanceof DataView)) ||
  (typeof a === 'object' && a !== null && Number.isSafeInteger(a.length) && a.length >= 0);
/** Checks an array argument's length: exactly `exact` numbers, or a multiple of `width`. */
function lengthOf(fn, name, a, { width = 1, exact } = {}) {
  if (exact !== undefined && a.length !== exact) {
    throw new TrisampleError(E.LENGTH, `${fn}: ${name} must hold exactly ${exact} numbers, got ${a.length}`);
  }
  if (a.length % width !== 0) {
    throw new TrisampleError(E.LENGTH, `${fn}: ${name} must hold a multiple of ${width} numbers, got ${a.length}`);
  }
}
/** u32 words: a Uint32Array as it is (valid by type), anything else element by element. */
function u32Array(fn, name, a, shape) {
  if (!isArrayLike(a)) throw invalid(fn, `${name} must be an array of integers in 0..2^32 (a Uint32Array or an array)`, a);
  lengthOf(fn, name, a, shape);
  if (a instanceof Uint32Array) return a;
  const out = new Uint32Array(a.length);
  for (let k = 0; k < a.length; k++) out[k] = u32Arg(fn, `${name}[${k}]`, a[k]);
  return out;
}
/** f32 values: a Float32Array as it is, anything else element by element (numbers only). */
function f32Array(fn, name, a, shape) {
  if (!isArrayLike(a)) throw invalid(fn, `${name} must be an array of numbers (a Float32Array or an array)`, a);
  lengthOf(fn, name, a, shape);
  if (a instanceof Float32Array) return a;
  const out = new Float32Array(a.length);
  for (let k = 0; k < a.length; k++) out[k] = numberArg(fn, `${name}[${k}]`, a[k]);
  return out;
}
/** Three vertices: [[x, y, z] × 3] or 9 numbers, as 9 f32. */
function verticesArg(fn, v) {
  const what = 'v must be 3 vertices of 3 numbers or 9 numbers';
  if (!isArrayLike(v)) throw invalid(fn, what, v);
  let flat = v;
  if (v.length === 3 && [...v].every(isArrayLike)) {
    if (![...v].every((p) => p.length === 3)) {
      throw new TrisampleError(E.LENGTH, `${fn}: ${what}, got vertices of ${[...v].map((p) => p.length).join(', ')}`);
    }
    flat = [...v].flatMap((p) => [...p]);
  } else if (v.length !== 9) {
    throw new TrisampleError(E.LENGTH, `${fn}: ${what}, got ${v.length} items`);
  }
  return f32Array(fn, 'v', flat, { exact: 9 });
}
/** An options object (or undefined) with only the keys in `allowed`. */
function optionsArg(fn, o, allowed) {
  if (o === undefined) return {};
  if (typeof o !== 'object' || o === null || Array.isArray(o)) throw invalid(fn, 'options must be an object', o);
  for (const key of Object.keys(o)) {
    if (!allowed.includes(key)) throw invalid(fn, `unknown option '${key}' (known: ${allowed.join(', ')})`, o[key]);
  }
  return o;
}
/** A name from `table` (own keys only), `fallback` when undefined. */
function nameArg(fn, name, x, table, fallback) {
  if (x === undefined) x = fallback;
  if (typeof x !== 'string' || !Object.hasOwn(table, x)) {
    throw invalid(fn, `${name} must be one of ${Object.keys(table).map((k) => `'${k}'`).join(', ')}`, x);
  }
  return table[x];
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

  // A batch: `input` (checked words, `inWidth` per item) through `fn(inOff, n, outOff)`
  // into `outWidth` words per item, in chunks that fit the buffer after `reserved` words.
  function batch(fn, input, inWidth, outWidth, Out, reserved = 0) {
    const n = input.length / inWidth;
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
  const words1 = (fn, name, u) => Uint32Array.of(u32Arg(fn, name, u));

  const ts = {
    bufferWords: words,
    basuOwenSample: (u) =>
      batch(x.basu_owen_sample, words1('basuOwenSample', 'u', u), 1, 3, Uint32Array),
    basuOwenSampleSlice: (u) =>
      batch(x.basu_owen_sample, u32Array('basuOwenSampleSlice', 'u', u), 1, 3, Uint32Array),
    basuOwenInvert: (b) =>
      batch(x.basu_owen_invert, u32Array('basuOwenInvert', 'b', b, { exact: 3 }), 3, 1, Uint32Array)[0],
    basuOwenInvertSlice: (b) =>
      batch(x.basu_owen_invert, u32Array('basuOwenInvertSlice', 'b', b, { width: 3 }), 3, 1, Uint32Array),
  };
  if (!x.basu_owen_sample_64) return ts; // the core module

  // The vertices at word 0 of the buffer; batches start after them (word 9).
  const vertices = (fn, v) => {
    f32().set(verticesArg(fn, v), base);
  };
  // Points `start .. start + n` of a sequence, `width` words each, by
  // `fill(start, m, out)` in chunks of the buffer. The whole range is checked first.
  const sequence = (fill, n, width, start) => {
    if (start + n > 2 ** 32) throw new TrisampleError(E.INDEX_OVERFLOW);
    const out = new Uint32Array(n * width);
    const chunk = Math.floor(words / width);
    for (let k = 0; k < n; k += chunk) {
      const m = Math.min(chunk, n - k);
      check(fill(start + k, m, 0));
      out.set(u32().subarray(base, base + m * width), k * width);
    }
    return out;
  };
  const RANDOMIZATION = { none: 0, 'cranley-patterson': 1, xor: 2, owen2: 3, owen4: 4 };
  const MAPPING = { 'basu-owen': [0, 1], 'square-root': [1, 2], 'low-distortion': [2, 2] };
  const SEQUENCE_OPTIONS = ['start', 'randomization', 'parameter'];
  // A sequence's options: [start, randomization kind, parameter].
  const sequenceOptions = (fn, o) => {
    const { start = 0, randomization, parameter = 0 } = optionsArg(fn, o, SEQUENCE_OPTIONS);
    return [
      u32Arg(fn, 'start', start),
      nameArg(fn, 'randomization', randomization, RANDOMIZATION, 'none'),
      u32Arg(fn, 'parameter', parameter),
    ];
  };
  const vanDerCorput = (fn, b) => (n, options) => {
    countArg(fn, 'n', n);
    const [start, kind, parameter] = sequenceOptions(fn, options);
    return sequence((i, m, o) => x.van_der_corput(b, kind, parameter, i, m, o), n, 1, start);
  };
  // A float (area, solid angle) the module leaves at word 9.
  const scalar = (fn, fnName, v) => {
    vertices(fnName, v);
    check(fn(0, 9));
    return f32()[base + 9];
  };
  const pair = (fn, u0, u1) => Uint32Array.of(u32Arg(fn, 'u0', u0), u32Arg(fn, 'u1', u1));
  const fpair = (fn, u0, u1) => Float32Array.of(numberArg(fn, 'u0', u0), numberArg(fn, 'u1', u1));
  const hiLo = (s) => [Number(s >> 32n), Number(s & 0xffffffffn)];

  Object.assign(ts, {
    basuOwenSample64: (hi, lo) =>
      batch(x.basu_owen_sample_64, Uint32Array.of(u32Arg('basuOwenSample64', 'hi', hi), u32Arg('basuOwenSample64', 'lo', lo)), 2, 6, Uint32Array),
    basuOwenSample64Slice: (u) =>
      batch(x.basu_owen_sample_64, u32Array('basuOwenSample64Slice', 'u', u, { width: 2 }), 2, 6, Uint32Array),
    basuOwenInvert64: (b) =>
      batch(x.basu_owen_invert_64, u32Array('basuOwenInvert64', 'b', b, { exact: 6 }), 6, 2, Uint32Array),
    basuOwenSampleF32: (u) =>
      batch(x.basu_owen_sample_f32, Float32Array.of(numberArg('basuOwenSampleF32', 'u', u)), 1, 3, Float32Array),
    basuOwenSampleF32Slice: (u) =>
      batch(x.basu_owen_sample_f32, f32Array('basuOwenSampleF32Slice', 'u', u), 1, 3, Float32Array),
    basuOwenInvertF32: (b) =>
      batch(x.basu_owen_invert_f32, f32Array('basuOwenInvertF32', 'b', b, { exact: 3 }), 3, 1, Float32Array)[0],
    squareRootSample: (u0, u1) =>
      batch(x.square_root_sample, pair('squareRootSample', u0, u1), 2, 3, Uint32Array),
    squareRootSampleSlice: (u) =>
      batch(x.square_root_sample, u32Array('squareRootSampleSlice', 'u', u, { width: 2 }), 2, 3, Uint32Array),
    squareRootInvert: (b) =>
      batch(x.square_root_invert, u32Array('squareRootInvert', 'b', b, { exact: 3 }), 3, 2, Uint32Array),
    squareRootSampleF32: (u0, u1) =>
      batch(x.square_root_sample_f32, fpair('squareRootSampleF32', u0, u1), 2, 3, Float32Array),
    squareRootInvertF32: (b) =>
      batch(x.square_root_invert_f32, f32Array('squareRootInvertF32', 'b', b, { exact: 3 }), 3, 2, Float32Array),
    lowDistortionSample: (u0, u1) =>
      batch(x.low_distortion_sample, pair('lowDistortionSample', u0, u1), 2, 3, Uint32Array),
    lowDistortionSampleSlice: (u) =>
      batch(x.low_distortion_sample, u32Array('lowDistortionSampleSlice', 'u', u, { width: 2 }), 2, 3, Uint32Array),
    lowDistortionInvert: (b) =>
      batch(x.low_distortion_invert, u32Array('lowDistortionInvert', 'b', b, { exact: 3 }), 3, 2, Uint32Array),
    lowDistortionSampleF32: (u0, u1) =>
      batch(x.low_distortion_sample_f32, fpair('lowDistortionSampleF32', u0, u1), 2, 3, Float32Array),
    lowDistortionInvertF32: (b) =>
      batch(x.low_distortion_invert_f32, f32Array('lowDistortionInvertF32', 'b', b, { exact: 3 }), 3, 2, Float32Array),

    triangleArea: (v) => scalar(x.triangle_area, 'triangleArea', v),
    triangleSample(v, samples, m) {
      const fn = 'triangleSample';
      const [id, width] = nameArg(fn, 'mapping', m, MAPPING, 'basu-owen');
      const input = u32Array(fn, 'samples', samples, { width });
      vertices(fn, v);
      return batch((i, n, o) => x.triangle_sample(0, id, i, n, o), input, width, 3, Float32Array, 9);
    },
    triangleInvert(v, points, m) {
      const fn = 'triangleInvert';
      const [id, width] = nameArg(fn, 'mapping', m, MAPPING, 'basu-owen');
      const input = f32Array(fn, 'points', points, { width: 3 });
      vertices(fn, v);
      return batch((i, n, o) => x.triangle_invert(0, id, i, n, o), input, 3, width, Uint32Array, 9);
    },
    sphericalSolidAngle: (v) => scalar(x.spherical_solid_angle, 'sphericalSolidAngle', v),
    sphericalSample(v, samples) {
      const input = f32Array('sphericalSample', 'samples', samples, { width: 2 });
      vertices('sphericalSample', v);
      return batch((i, n, o) => x.spherical_sample(0, 0, i, n, o), input, 2, 3, Float32Array, 9);
    },
    sphericalSampleBasuOwen(v, samples) {
      const input = u32Array('sphericalSampleBasuOwen', 'samples', samples);
      vertices('sphericalSampleBasuOwen', v);
      return batch((i, n, o) => x.spherical_sample(0, 1, i, n, o), input, 1, 3, Float32Array, 9);
    },
    sphericalInvert(v, directions) {
      const input = f32Array('sphericalInvert', 'directions', directions, { width: 3 });
      vertices('sphericalInvert', v);
      return batch((i, n, o) => x.spherical_invert(0, 0, i, n, o), input, 3, 2, Float32Array, 9);
    },
    sphericalInvertBasuOwen(v, directions) {
      const input = f32Array('sphericalInvertBasuOwen', 'directions', directions, { width: 3 });
      vertices('sphericalInvertBasuOwen', v);
      return batch((i, n, o) => x.spherical_invert(0, 1, i, n, o), input, 3, 1, Uint32Array, 9);
    },

    vanDerCorput2: vanDerCorput('vanDerCorput2', 2),
    vanDerCorput4: vanDerCorput('vanDerCorput4', 4),
    sobol02(n, options) {
      countArg('sobol02', 'n', n);
      const [start, kind, parameter] = sequenceOptions('sobol02', options);
      return sequence((i, m, o) => x.sobol02(kind, parameter, i, m, o), n, 2, start);
    },
    pmj02(n, options) {
      const fn = 'pmj02';
      countArg(fn, 'n', n);
      const { seed = 0, blueNoise = false } = optionsArg(fn, options, ['seed', 'blueNoise']);
      // The crate's one seed type is u32 (0.2); a bigint below 2^32 is accepted too.
      const s = u32Arg(fn, 'seed', typeof seed === 'bigint' && seed >= 0n && seed < 1n << 32n ? Number(seed) : seed);
      if (typeof blueNoise !== 'boolean') throw invalid(fn, 'blueNoise must be a boolean', blueNoise);
      // The crate decides which counts it supports (a count past u32 is past its limit).
      check(x.pmj02(blueNoise ? 1 : 0, s, Math.min(n, 0xffffffff)));
      const at = x.pmj02_points() / 4;
      return u32().slice(at, at + 2 * n);
    },
    pcg32(n, options) {
      const fn = 'pcg32';
      countArg(fn, 'n', n);
      const { seed = 0n, stream = 54n } = optionsArg(fn, options, ['seed', 'stream']);
      const [s, t] = [u64Arg(fn, 'seed', seed), u64Arg(fn, 'stream', stream)];
      const out = new Uint32Array(n);
      // One generator in the module, restarted here: the chunks are one stream.
      x.pcg32_seed(...hiLo(s), ...hiLo(t));
      for (let k = 0; k < n; k += words) {
        const m = Math.min(words, n - k);
        check(x.pcg32_next(m, 0));
        out.set(u32().subarray(base, base + m), k);
      }
      return out;
    },
    blueNoiseOffset: (px, py, dim) =>
      x.blue_noise(u32Arg('blueNoiseOffset', 'x', px), u32Arg('blueNoiseOffset', 'y', py), u32Arg('blueNoiseOffset', 'dim', dim)) >>> 0,
  });
  return ts;
}

/** Loads the full module (every family). */
export async function load(source) {
  return instantiate('./trisample.wasm', source);
}
