// trisample for JavaScript: the Rust crate's wasm module (no allocator) behind typed
// arrays. `const ts = await load();` in node or a browser (or `load(bytes)` with the
// module's bytes). Every argument is checked first (a bad one throws a TrisampleError
// naming it; nothing wraps). Inputs are copied into the module's staging area and
// outputs copied out, in chunks: the plain and `…Slice` forms return fresh typed
// arrays, the `…Into` forms fill the caller's. Views of the module's arena
// (`ts.memory.u32`, `.f32`) given to an `…Into` form are used in place, no copies.

// The error codes are the C library's (platforms/c/include/trisample.h,
// `TRISAMPLE_ERROR_*`) for the same cause.
export const ErrorCode = Object.freeze({
  LENGTH: -3,
  OVERLAP: -4,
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
  [E.OVERLAP]: 'an input and an output overlap in the module\'s memory',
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

/** `out`: a `Out` (Uint32Array or Float32Array) of exactly `length` numbers. */
function outArg(fn, out, Out, length) {
  if (!(out instanceof Out)) throw invalid(fn, `out must be a ${Out.name}`, out);
  if (out.length !== length) {
    throw new TrisampleError(E.LENGTH, `${fn}: out must hold exactly ${length} numbers, got ${out.length}`);
  }
  return out;
}
/** `out` of a generator: a Uint32Array of any length that is a multiple of `width`. */
function generatorOut(fn, out, width) {
  if (!(out instanceof Uint32Array)) throw invalid(fn, 'out must be a Uint32Array', out);
  lengthOf(fn, 'out', out, { width });
  return out;
}

/** Instantiates a module and wraps what it exports. @internal */
export async function instantiate(file, source) {
  const { instance } = await WebAssembly.instantiate(await bytesOf(file, source), {});
  const x = instance.exports;
  const base = x.buffer() / 4; // the buffer's first word in memory
  const words = x.buffer_words(); // the staging area: the buffer's first `words` words
  const arenaWords = x.arena_words(); // the caller's arena after it
  const arenaByte = 4 * (base + words), arenaEnd = arenaByte + 4 * arenaWords;
  // Views of the memory, made again only when it has grown (growing detaches the old
  // ArrayBuffer and every view of it). Nothing in the package or the module grows it.
  // (A detached view has length 0: that test is cheaper than reading memory.buffer.)
  let buf, U, F, AU, AF;
  const refresh = () => {
    if (U === undefined || U.length === 0) {
      buf = x.memory.buffer;
      U = new Uint32Array(buf);
      F = new Float32Array(buf);
      AU = new Uint32Array(buf, arenaByte, arenaWords);
      AF = new Float32Array(buf, arenaByte, arenaWords);
    }
  };
  const u32 = () => (refresh(), U);
  const f32 = () => (refresh(), F);
  const viewOf = (a) => (a instanceof Float32Array ? f32() : u32());
  // Staging subarrays, kept while their place, length and memory stay the same, so
  // that repeated calls of one size make no new view objects.
  const cache = [];
  const staged = (view, at, len) => {
    for (const c of cache) if (c[0] === view && c[1] === at && c[2] === len) return c[3];
    const v = view.subarray(base + at, base + at + len);
    if (cache.length >= 8) cache.shift();
    cache.push([view, at, len, v]);
    return v;
  };
  /** The word offset (from the buffer's start) of a view inside the arena, or -1. */
  const arenaAt = (a) => {
    refresh();
    return a.buffer === buf && a.byteOffset >= arenaByte && a.byteOffset + a.byteLength <= arenaEnd
      ? a.byteOffset / 4 - base
      : -1;
  };
  const check = (code) => {
    if (code < 0) throw new TrisampleError(code);
  };

  // A batch into `out`: `input` (checked, a typed array; `inWidth` words per item)
  // through `fn(inOff, n, outOff)` to `outWidth` words per item. Views of the arena
  // (`ts.memory`) are passed in place; anything else is staged in chunks that fit the
  // staging area after `reserved` words.
  function run(fnName, fn, input, inWidth, out, outWidth, reserved = 0) {
    const n = input.length / inWidth;
    const inAt = arenaAt(input), outAt = arenaAt(out);
    if (inAt >= 0 && outAt >= 0) {
      if (n > 0 && inAt < outAt + n * outWidth && outAt < inAt + n * inWidth) {
        throw new TrisampleError(E.OVERLAP, `${fnName}: the input and out overlap in ts.memory`);
      }
      check(fn(inAt, n, outAt));
      return out;
    }
    const perItem = (inAt < 0 ? inWidth : 0) + (outAt < 0 ? outWidth : 0);
    const chunk = Math.max(1, Math.floor((words - reserved) / perItem));
    for (let k = 0; k < n; k += chunk) {
      const m = Math.min(chunk, n - k);
      let inOff = inAt + k * inWidth;
      if (inAt < 0) {
        inOff = reserved;
        const part = m === n ? input : input.subarray(k * inWidth, (k + m) * inWidth);
        viewOf(input).set(part, base + inOff);
      }
      const outOff = outAt >= 0 ? outAt + k * outWidth : reserved + (inAt < 0 ? m * inWidth : 0);
      check(fn(inOff, m, outOff));
      if (outAt < 0) out.set(staged(viewOf(out), outOff, m * outWidth), k * outWidth);
    }
    return out;
  }
  // One item (its `inWidth` words already at staging word 0): the result's `outWidth`
  // words into `out` (checked first by the caller) or a fresh `Out`.
  function one(fn, inWidth, outWidth, Out, out) {
    check(fn(0, 1, inWidth));
    const v = Out === Float32Array ? f32() : u32();
    const o = out ?? new Out(outWidth);
    for (let i = 0; i < outWidth; i++) o[i] = v[base + inWidth + i];
    return o;
  }
  const maybeOut = (fn, out, Out, length) => (out === undefined ? undefined : outArg(fn, out, Out, length));
  // The words of a checked triple (or sextuple) at staging word 0.
  const put = (a) => viewOf(a).set(a, base);

  const memory = {
    /** Words in the arena. */
    words: arenaWords,
    /** A Uint32Array of the whole arena (remade if the memory ever grows). */
    get u32() {
      refresh();
      return AU;
    },
    /** A Float32Array of the same bytes. */
    get f32() {
      refresh();
      return AF;
    },
    /** The module's WebAssembly.Memory (the package never grows it). */
    wasm: x.memory,
  };

  const ts = {
    bufferWords: words,
    memory,
    basuOwenSample(u, out) {
      const fn = 'basuOwenSample';
      u32Arg(fn, 'u', u);
      const o = maybeOut(fn, out, Uint32Array, 3);
      u32()[base] = u;
      return one(x.basu_owen_sample, 1, 3, Uint32Array, o);
    },
    basuOwenSampleSlice: (u) => {
      const input = u32Array('basuOwenSampleSlice', 'u', u);
      return run('basuOwenSampleSlice', x.basu_owen_sample, input, 1, new Uint32Array(3 * input.length), 3);
    },
    basuOwenSampleInto(u, out) {
      const fn = 'basuOwenSampleInto';
      const input = u32Array(fn, 'u', u);
      return run(fn, x.basu_owen_sample, input, 1, outArg(fn, out, Uint32Array, 3 * input.length), 3);
    },
    basuOwenInvert(b) {
      put(u32Array('basuOwenInvert', 'b', b, { exact: 3 }));
      check(x.basu_owen_invert(0, 1, 3));
      return U[base + 3];
    },
    basuOwenInvertSlice: (b) => {
      const input = u32Array('basuOwenInvertSlice', 'b', b, { width: 3 });
      return run('basuOwenInvertSlice', x.basu_owen_invert, input, 3, new Uint32Array(input.length / 3), 1);
    },
    basuOwenInvertInto(b, out) {
      const fn = 'basuOwenInvertInto';
      const input = u32Array(fn, 'b', b, { width: 3 });
      return run(fn, x.basu_owen_invert, input, 3, outArg(fn, out, Uint32Array, input.length / 3), 1);
    },
  };
  if (!x.basu_owen_sample_64) return ts; // the core module

  // The vertices at word 0 of the staging area; batches start after them (word 9).
  const vertices = (fn, v) => {
    f32().set(verticesArg(fn, v), base);
  };
  // Points `start .. start + out.length / width` of a sequence, `width` words each, by
  // `fill(start, m, outOff)` into `out`: in place in the arena, else in chunks of the
  // staging area. The whole range is checked first.
  const sequence = (fill, out, width, start) => {
    const n = out.length / width;
    if (start + n > 2 ** 32) throw new TrisampleError(E.INDEX_OVERFLOW);
    const at = arenaAt(out);
    if (at >= 0) {
      if (n > 0) check(fill(start, n, at));
      return out;
    }
    const chunk = Math.floor(words / width);
    for (let k = 0; k < n; k += chunk) {
      const m = Math.min(chunk, n - k);
      check(fill(start + k, m, 0));
      out.set(staged(u32(), 0, m * width), k * width);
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
    if (start + n > 2 ** 32) throw new TrisampleError(E.INDEX_OVERFLOW);
    return sequence((i, m, o) => x.van_der_corput(b, kind, parameter, i, m, o), new Uint32Array(n), 1, start);
  };
  const vanDerCorputInto = (fn, b) => (out, options) => {
    generatorOut(fn, out, 1);
    const [start, kind, parameter] = sequenceOptions(fn, options);
    return sequence((i, m, o) => x.van_der_corput(b, kind, parameter, i, m, o), out, 1, start);
  };
  const sobol = (fn, out, options) => {
    const [start, kind, parameter] = sequenceOptions(fn, options);
    return sequence((i, m, o) => x.sobol02(kind, parameter, i, m, o), out, 2, start);
  };
  // pmj02 or pmj02bn: `n` points into the module's pmj02 region; returns its word index.
  const pmj = (fn, n, options) => {
    const { seed = 0, blueNoise = false } = optionsArg(fn, options, ['seed', 'blueNoise']);
    // The crate's one seed type is u32 (0.2); a bigint below 2^32 is accepted too.
    const s = u32Arg(fn, 'seed', typeof seed === 'bigint' && seed >= 0n && seed < 1n << 32n ? Number(seed) : seed);
    if (typeof blueNoise !== 'boolean') throw invalid(fn, 'blueNoise must be a boolean', blueNoise);
    // The crate decides which counts it supports (a count past u32 is past its limit).
    check(x.pmj02(blueNoise ? 1 : 0, s, Math.min(n, 0xffffffff)));
    return x.pmj02_points() / 4;
  };
  const pcgSeeds = (fn, options) => {
    const { seed = 0n, stream = 54n } = optionsArg(fn, options, ['seed', 'stream']);
    return [u64Arg(fn, 'seed', seed), u64Arg(fn, 'stream', stream)];
  };
  const pcg = (out, [s, t]) => {
    const n = out.length, at = arenaAt(out);
    // One generator in the module, restarted here: the chunks are one stream.
    x.pcg32_seed(...hiLo(s), ...hiLo(t));
    if (at >= 0) {
      check(x.pcg32_next(n, at));
      return out;
    }
    for (let k = 0; k < n; k += words) {
      const m = Math.min(words, n - k);
      check(x.pcg32_next(m, 0));
      out.set(staged(u32(), 0, m), k);
    }
    return out;
  };
  // A float (area, solid angle) the module leaves at word 9.
  const scalar = (fn, fnName, v) => {
    vertices(fnName, v);
    check(fn(0, 9));
    return f32()[base + 9];
  };
  const hiLo = (s) => [Number(s >> 32n), Number(s & 0xffffffffn)];
  // A scalar of two u32 (or f32) arguments: checked, staged, mapped into `out` or a
  // fresh array.
  const pairOf = (fn, exp, outWidth, Out, argOf, In, [n0, n1] = ['u0', 'u1']) => (u0, u1, out) => {
    argOf(fn, n0, u0);
    argOf(fn, n1, u1);
    const o = maybeOut(fn, out, Out, outWidth);
    const v = In === Float32Array ? f32() : u32();
    v[base] = u0;
    v[base + 1] = u1;
    return one(exp, 2, outWidth, Out, o);
  };
  // A scalar inverse of a triple (or sextuple) `b` to `outWidth` words.
  const inverseOf = (fn, exp, inWidth, outWidth, Out, arrayOf) => (b, out) => {
    const input = arrayOf(fn, 'b', b, { exact: inWidth });
    const o = maybeOut(fn, out, Out, outWidth);
    put(input);
    return one(exp, inWidth, outWidth, Out, o);
  };
  // A mapping's batch forms: `…Slice(u)` and `…Into(u, out)`.
  const slices = (name, exp, inWidth, outWidth, Out, arrayOf) => ({
    [`${name}Slice`]: (u) => {
      const input = arrayOf(`${name}Slice`, 'u', u, { width: inWidth });
      return run(`${name}Slice`, exp, input, inWidth, new Out((input.length / inWidth) * outWidth), outWidth);
    },
    [`${name}Into`]: (u, out) => {
      const fn = `${name}Into`;
      const input = arrayOf(fn, 'u', u, { width: inWidth });
      return run(fn, exp, input, inWidth, outArg(fn, out, Out, (input.length / inWidth) * outWidth), outWidth);
    },
  });
  // World-space and spherical batches: vertices staged, then the samples or points.
  const world = (fn, v, input, inWidth, out, outWidth, exp) => {
    vertices(fn, v);
    return run(fn, exp, input, inWidth, out, outWidth, 9);
  };
  const triangleSampleOf = (into) => function (v, samples, a, b) {
    const fn = into ? 'triangleSampleInto' : 'triangleSample';
    const [out, m] = into ? [a, b] : [undefined, a];
    const [id, width] = nameArg(fn, 'mapping', m, MAPPING, 'basu-owen');
    const input = u32Array(fn, 'samples', samples, { width });
    const length = (input.length / width) * 3;
    const o = into ? outArg(fn, out, Float32Array, length) : new Float32Array(length);
    return world(fn, v, input, width, o, 3, (i, n, q) => x.triangle_sample(0, id, i, n, q));
  };
  const triangleInvertOf = (into) => function (v, points, a, b) {
    const fn = into ? 'triangleInvertInto' : 'triangleInvert';
    const [out, m] = into ? [a, b] : [undefined, a];
    const [id, width] = nameArg(fn, 'mapping', m, MAPPING, 'basu-owen');
    const input = f32Array(fn, 'points', points, { width: 3 });
    const length = (input.length / 3) * width;
    const o = into ? outArg(fn, out, Uint32Array, length) : new Uint32Array(length);
    return world(fn, v, input, 3, o, width, (i, n, q) => x.triangle_invert(0, id, i, n, q));
  };
  // Spherical: [name, input name, input array check, in width, out width, Out, mode,
  // export].
  const SPHERICAL = [
    ['sphericalSample', 'samples', f32Array, 2, 3, Float32Array, 0, 'spherical_sample'],
    ['sphericalSampleBasuOwen', 'samples', u32Array, 1, 3, Float32Array, 1, 'spherical_sample'],
    ['sphericalInvert', 'directions', f32Array, 3, 2, Float32Array, 0, 'spherical_invert'],
    ['sphericalInvertBasuOwen', 'directions', f32Array, 3, 1, Uint32Array, 1, 'spherical_invert'],
  ];
  // `{ precise: true }`: the f64 path for every triangle (SphericalTriangle::new_precise;
  // the golden `spherical::` lines), else `new` (the f32 fast path where it applies).
  const precise = (fn, options) => {
    const { precise: p = false } = optionsArg(fn, options, ['precise']);
    if (typeof p !== 'boolean') throw invalid(fn, 'precise must be a boolean', p);
    return p;
  };
  const spherical = {};
  for (const [name, arg, arrayOf, inWidth, outWidth, Out, mode, exp] of SPHERICAL) {
    for (const into of [false, true]) {
      const fn = into ? `${name}Into` : name;
      spherical[fn] = (v, a, ...rest) => {
        const [out, options] = into ? rest : [undefined, rest[0]];
        const m = mode | (precise(fn, options) ? 2 : 0);
        const input = arrayOf(fn, arg, a, { width: inWidth });
        const length = (input.length / inWidth) * outWidth;
        const o = into ? outArg(fn, out, Out, length) : new Out(length);
        return world(fn, v, input, inWidth, o, outWidth, (i, n, q) => x[exp](0, m, i, n, q));
      };
    }
  }

  Object.assign(ts, {
    basuOwenSample64: pairOf('basuOwenSample64', x.basu_owen_sample_64, 6, Uint32Array, u32Arg, Uint32Array, ['hi', 'lo']),
    ...slices('basuOwenSample64', x.basu_owen_sample_64, 2, 6, Uint32Array, u32Array),
    basuOwenInvert64: inverseOf('basuOwenInvert64', x.basu_owen_invert_64, 6, 2, Uint32Array, u32Array),
    basuOwenSampleF32(u, out) {
      const fn = 'basuOwenSampleF32';
      numberArg(fn, 'u', u);
      const o = maybeOut(fn, out, Float32Array, 3);
      f32()[base] = u;
      return one(x.basu_owen_sample_f32, 1, 3, Float32Array, o);
    },
    ...slices('basuOwenSampleF32', x.basu_owen_sample_f32, 1, 3, Float32Array, f32Array),
    basuOwenInvertF32(b) {
      put(f32Array('basuOwenInvertF32', 'b', b, { exact: 3 }));
      check(x.basu_owen_invert_f32(0, 1, 3));
      return F[base + 3];
    },
    squareRootSample: pairOf('squareRootSample', x.square_root_sample, 3, Uint32Array, u32Arg, Uint32Array),
    ...slices('squareRootSample', x.square_root_sample, 2, 3, Uint32Array, u32Array),
    squareRootInvert: inverseOf('squareRootInvert', x.square_root_invert, 3, 2, Uint32Array, u32Array),
    squareRootSampleF32: pairOf('squareRootSampleF32', x.square_root_sample_f32, 3, Float32Array, numberArg, Float32Array),
    squareRootInvertF32: inverseOf('squareRootInvertF32', x.square_root_invert_f32, 3, 2, Float32Array, f32Array),
    lowDistortionSample: pairOf('lowDistortionSample', x.low_distortion_sample, 3, Uint32Array, u32Arg, Uint32Array),
    ...slices('lowDistortionSample', x.low_distortion_sample, 2, 3, Uint32Array, u32Array),
    lowDistortionInvert: inverseOf('lowDistortionInvert', x.low_distortion_invert, 3, 2, Uint32Array, u32Array),
    lowDistortionSampleF32: pairOf('lowDistortionSampleF32', x.low_distortion_sample_f32, 3, Float32Array, numberArg, Float32Array),
    lowDistortionInvertF32: inverseOf('lowDistortionInvertF32', x.low_distortion_invert_f32, 3, 2, Float32Array, f32Array),

    triangleArea: (v) => scalar(x.triangle_area, 'triangleArea', v),
    triangleSample: triangleSampleOf(false),
    triangleSampleInto: triangleSampleOf(true),
    triangleInvert: triangleInvertOf(false),
    triangleInvertInto: triangleInvertOf(true),
    sphericalSolidAngle: (v, options) =>
      scalar(
        precise('sphericalSolidAngle', options) ? x.spherical_solid_angle_precise : x.spherical_solid_angle,
        'sphericalSolidAngle',
        v,
      ),
    ...spherical,

    vanDerCorput2: vanDerCorput('vanDerCorput2', 2),
    vanDerCorput4: vanDerCorput('vanDerCorput4', 4),
    vanDerCorput2Into: vanDerCorputInto('vanDerCorput2Into', 2),
    vanDerCorput4Into: vanDerCorputInto('vanDerCorput4Into', 4),
    sobol02(n, options) {
      countArg('sobol02', 'n', n);
      const [start] = sequenceOptions('sobol02', options);
      if (start + n > 2 ** 32) throw new TrisampleError(E.INDEX_OVERFLOW);
      return sobol('sobol02', new Uint32Array(2 * n), options);
    },
    sobol02Into: (out, options) => sobol('sobol02Into', generatorOut('sobol02Into', out, 2), options),
    pmj02(n, options) {
      countArg('pmj02', 'n', n);
      const at = pmj('pmj02', n, options);
      return u32().slice(at, at + 2 * n);
    },
    pmj02Into(out, options) {
      const fn = 'pmj02Into';
      generatorOut(fn, out, 2);
      const n = out.length / 2;
      const at = pmj(fn, n, options);
      out.set(staged(u32(), at - base, 2 * n));
      return out;
    },
    pcg32(n, options) {
      countArg('pcg32', 'n', n);
      const seeds = pcgSeeds('pcg32', options);
      return pcg(new Uint32Array(n), seeds);
    },
    pcg32Into: (out, options) => pcg(generatorOut('pcg32Into', out, 1), pcgSeeds('pcg32Into', options)),
    blueNoiseOffset: (px, py, dim) =>
      x.blue_noise(u32Arg('blueNoiseOffset', 'x', px), u32Arg('blueNoiseOffset', 'y', py), u32Arg('blueNoiseOffset', 'dim', dim)) >>> 0,
  });
  return ts;
}

/** Loads the full module (every family). */
export async function load(source) {
  return instantiate('./trisample.wasm', source);
}
