// trisample for JavaScript: the Rust crate's wasm module (no allocator) behind typed
// arrays. `const ts = await load();` in node or a browser (or `load(bytes)` with the
// module's bytes). Every argument is checked first (a bad one throws a TrisampleError
// naming it; nothing wraps). Inputs are copied into the module's staging area and
// outputs copied out, in chunks: the plain and `…Slice` forms return fresh typed
// arrays, the `…Into` forms fill the caller's. Views of the module's arena
// (`ts.memory.u32`, `.f32`) given to an `…Into` form are used in place, no copies; a
// typed array over any other part of the module's memory (the staging area, the stack,
// the data) is refused, and so is a detached one (`viewArg`, the one place that decides).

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
// The typed arrays' own accessors, taken once: what the checks see of a typed array is
// its internal state, which no subclass, own property or Proxy can misreport.
// (One function each, not closures of one maker: each call site then sees one getter.)
const TypedArray = Object.getPrototypeOf(Uint8Array.prototype);
const [TAG, LENGTH, BUFFER, BYTE_OFFSET, BYTE_LENGTH] = [Symbol.toStringTag, 'length', 'buffer', 'byteOffset', 'byteLength']
  .map((key) => Object.getOwnPropertyDescriptor(TypedArray, key).get);
/** A typed array's element type ('Uint32Array', ...), or undefined for anything else. */
const tagOf = (a) => Reflect.apply(TAG, a, []);
const sizeOf = (a) => Reflect.apply(LENGTH, a, []);
const bufferOf = (a) => Reflect.apply(BUFFER, a, []);
const byteOffsetOf = (a) => Reflect.apply(BYTE_OFFSET, a, []);
const byteLengthOf = (a) => Reflect.apply(BYTE_LENGTH, a, []);
/** `target.set(source, at)`, the typed arrays' own method. */
const setInto = (target, source, at) => Reflect.apply(TypedArray.set, target, [source, at]);
/** Elements `from .. to` of a Uint32Array or Float32Array `a`, a view of the same bytes. */
const part = (a, from, to) => {
  const View = tagOf(a) === 'Float32Array' ? Float32Array : Uint32Array;
  return new View(bufferOf(a), byteOffsetOf(a) + 4 * from, to - from);
};
/** Whether an ArrayBuffer is detached (its views then have length 0 and no bytes). */
function isDetached(b) {
  try {
    new Uint8Array(b, 0, 0); // eslint-disable-line no-new
    return false;
  } catch {
    return true;
  }
}
const isArrayLike = (a) =>
  Array.isArray(a) ||
  tagOf(a) !== undefined ||
  (!ArrayBuffer.isView(a) && typeof a === 'object' && a !== null && Number.isSafeInteger(a.length) && a.length >= 0);
/**
 * Checks an array argument's length (a typed array's own, `tag` its `tagOf`, whatever
 * its `length` property says): exactly `exact` numbers, or a multiple of `width`.
 * Returns it.
 */
function lengthOf(fn, name, a, tag, { width = 1, exact } = {}) {
  const n = tag === undefined ? a.length : sizeOf(a);
  if (exact !== undefined && n !== exact) {
    throw new TrisampleError(E.LENGTH, `${fn}: ${name} must hold exactly ${exact} numbers, got ${n}`);
  }
  if (n % width !== 0) {
    throw new TrisampleError(E.LENGTH, `${fn}: ${name} must hold a multiple of ${width} numbers, got ${n}`);
  }
  return n;
}
// The array checks below take arguments that passed the instance's `viewArg`, and the
// `tag` it returned. The package reads and writes the typed arrays they return only
// through the typed arrays' own accessors and methods (`sizeOf`, `setInto`, `part`,
// ...), never the object's.
/** u32 words: a Uint32Array as it is (valid by type), anything else element by element. */
function u32Words(fn, name, a, tag, shape) {
  if (!isArrayLike(a)) throw invalid(fn, `${name} must be an array of integers in 0..2^32 (a Uint32Array or an array)`, a);
  const n = lengthOf(fn, name, a, tag, shape);
  if (tag === 'Uint32Array') return a;
  const out = new Uint32Array(n);
  for (let k = 0; k < n; k++) out[k] = u32Arg(fn, `${name}[${k}]`, a[k]);
  return out;
}
/** f32 values: a Float32Array as it is, anything else element by element (numbers only). */
function f32Values(fn, name, a, tag, shape) {
  if (!isArrayLike(a)) throw invalid(fn, `${name} must be an array of numbers (a Float32Array or an array)`, a);
  const n = lengthOf(fn, name, a, tag, shape);
  if (tag === 'Float32Array') return a;
  const out = new Float32Array(n);
  for (let k = 0; k < n; k++) out[k] = numberArg(fn, `${name}[${k}]`, a[k]);
  return out;
}
/** An array-like's length: a typed array's own (`tag` its `tagOf`), else its `length`. */
const lengthOfArray = (a, tag) => (tag === undefined ? a.length : sizeOf(a));
/**
 * Three vertices: [[x, y, z] × 3] or 9 numbers, as 9 fresh f32 (`views`: the instance's
 * `viewArg`, applied to `v` and to each vertex). Elements are read by index (an
 * array-like need not be iterable), each vertex's as soon as it is checked.
 */
function verticesOf(fn, v, views) {
  const what = 'v must be 3 vertices of 3 numbers or 9 numbers';
  const tag = views(fn, 'v', v);
  if (!isArrayLike(v)) throw invalid(fn, what, v);
  const n = lengthOfArray(v, tag);
  // (A typed array's elements are numbers: it is 9 of them.)
  const items = tag === undefined && n === 3 ? [v[0], v[1], v[2]] : undefined;
  if (items !== undefined && items.every(isArrayLike)) {
    const flat = [], sizes = [];
    items.forEach((p, k) => {
      const t = views(fn, `v[${k}]`, p);
      const m = lengthOfArray(p, t);
      sizes.push(m);
      if (m === 3) flat.push(p[0], p[1], p[2]);
    });
    if (flat.length !== 9) throw new TrisampleError(E.LENGTH, `${fn}: ${what}, got vertices of ${sizes.join(', ')}`);
    return new Float32Array(f32Values(fn, 'v', flat, undefined, { exact: 9 }));
  }
  if (n !== 9) throw new TrisampleError(E.LENGTH, `${fn}: ${what}, got ${n} items`);
  // A copy: nothing a later argument's getter does (growing the memory) can reach it.
  return new Float32Array(f32Values(fn, 'v', v, tag, { exact: 9 }));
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
function outOf(fn, out, tag, Out, length) {
  // (Not `Out.name`: reading a function's name is slow in V8, and this runs every call.)
  if (tag !== (Out === Float32Array ? 'Float32Array' : 'Uint32Array')) throw invalid(fn, `out must be a ${Out.name}`, out);
  if (sizeOf(out) !== length) {
    throw new TrisampleError(E.LENGTH, `${fn}: out must hold exactly ${length} numbers, got ${sizeOf(out)}`);
  }
  return out;
}
/** `out` of a generator: a Uint32Array of any length that is a multiple of `width`. */
function generatorOutOf(fn, out, tag, width) {
  if (tag !== 'Uint32Array') throw invalid(fn, 'out must be a Uint32Array', out);
  lengthOf(fn, 'out', out, tag, { width });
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
  const viewOf = (a) => (tagOf(a) === 'Float32Array' ? f32() : u32());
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
  /**
   * The one rule for every typed array an argument holds (inputs, `out`, vertices),
   * applied before anything is staged: a view of the module's memory must lie wholly
   * in the arena (`ts.memory`; it is then used in place), and a detached view (one taken
   * before the memory grew) is refused: either is a TrisampleError INVALID_ARGUMENT
   * naming the argument. Views of the caller's own buffers (any element type, any
   * offset) are copied. What it reads is the typed array's own state (`bufferOf`, ...),
   * which no subclass, own property or Proxy can misreport. Returns `tagOf(a)`.
   */
  let foreign, foreignTag;
  const viewArg = (fn, name, a) => {
    // The last view found to be of another buffer stays so (a view's buffer and type
    // never change, and the module's memory is never a buffer made before): a scalar
    // call with the same `out` each time skips the slow reads (`buffer`, the type).
    if (a === foreign && sizeOf(a) !== 0) return foreignTag;
    const tag = tagOf(a);
    if (tag === undefined) return tag;
    refresh();
    const b = bufferOf(a);
    if (b !== buf && byteLengthOf(a) !== 0) {
      foreign = a;
      foreignTag = tag;
    }
    if (b === buf) {
      const at = byteOffsetOf(a), end = at + byteLengthOf(a);
      if (at < arenaByte || end > arenaEnd) {
        throw invalid(fn, `${name} must not be a view of the module's memory outside ts.memory (its bytes ${at}..${end}, the arena's ${arenaByte}..${arenaEnd})`, a);
      }
    } else if (byteLengthOf(a) === 0 && isDetached(b)) {
      throw invalid(fn, `${name} must not be a detached view (one taken before ts.memory.wasm grew: take it again from ts.memory)`, a);
    }
    return tag;
  };
  // The argument checks of index.js's top, each through `viewArg` first.
  const u32Array = (fn, name, a, shape) => u32Words(fn, name, a, viewArg(fn, name, a), shape);
  const f32Array = (fn, name, a, shape) => f32Values(fn, name, a, viewArg(fn, name, a), shape);
  const outArg = (fn, out, Out, length) => outOf(fn, out, viewArg(fn, 'out', out), Out, length);
  const generatorOut = (fn, out, width) => generatorOutOf(fn, out, viewArg(fn, 'out', out), width);
  const verticesArg = (fn, v) => verticesOf(fn, v, viewArg);
  /** The word offset (from the buffer's start) of a checked view inside the arena, or -1. */
  const arenaAt = (a) => {
    refresh();
    return bufferOf(a) === buf ? byteOffsetOf(a) / 4 - base : -1;
  };
  const check = (code) => {
    if (code < 0) throw new TrisampleError(code);
  };

  // A batch into `out`: `input` (checked, a typed array; `inWidth` words per item)
  // through `fn(inOff, n, outOff)` to `outWidth` words per item. Views of the arena
  // (`ts.memory`) are passed in place; anything else is staged in chunks that fit the
  // staging area after `reserved` words.
  function run(fnName, fn, input, inWidth, out, outWidth, reserved = 0) {
    const n = sizeOf(input) / inWidth;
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
    // An input and out that share the caller's bytes, in more than one chunk: a chunk's
    // output would overwrite later input, so the input is copied first.
    if (n > chunk && inAt < 0 && outAt < 0 && bufferOf(input) === bufferOf(out)) {
      const i = byteOffsetOf(input), o = byteOffsetOf(out);
      if (i < o + byteLengthOf(out) && o < i + byteLengthOf(input)) input = part(input, 0, sizeOf(input)).slice();
    }
    for (let k = 0; k < n; k += chunk) {
      const m = Math.min(chunk, n - k);
      let inOff = inAt + k * inWidth;
      if (inAt < 0) {
        inOff = reserved;
        viewOf(input).set(m === n ? input : part(input, k * inWidth, (k + m) * inWidth), base + inOff);
      }
      const outOff = outAt >= 0 ? outAt + k * outWidth : reserved + (inAt < 0 ? m * inWidth : 0);
      check(fn(inOff, m, outOff));
      if (outAt < 0) setInto(out, staged(viewOf(out), outOff, m * outWidth), k * outWidth);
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
      return run('basuOwenSampleSlice', x.basu_owen_sample, input, 1, new Uint32Array(3 * sizeOf(input)), 3);
    },
    basuOwenSampleInto(u, out) {
      const fn = 'basuOwenSampleInto';
      const input = u32Array(fn, 'u', u);
      return run(fn, x.basu_owen_sample, input, 1, outArg(fn, out, Uint32Array, 3 * sizeOf(input)), 3);
    },
    basuOwenInvert(b) {
      put(u32Array('basuOwenInvert', 'b', b, { exact: 3 }));
      check(x.basu_owen_invert(0, 1, 3));
      return U[base + 3];
    },
    basuOwenInvertSlice: (b) => {
      const input = u32Array('basuOwenInvertSlice', 'b', b, { width: 3 });
      return run('basuOwenInvertSlice', x.basu_owen_invert, input, 3, new Uint32Array(sizeOf(input) / 3), 1);
    },
    basuOwenInvertInto(b, out) {
      const fn = 'basuOwenInvertInto';
      const input = u32Array(fn, 'b', b, { width: 3 });
      return run(fn, x.basu_owen_invert, input, 3, outArg(fn, out, Uint32Array, sizeOf(input) / 3), 1);
    },
  };
  if (!x.basu_owen_sample_64) return ts; // the core module

  // The checked vertices at word 0 of the staging area; batches start after them (word 9).
  const vertices = (flat) => {
    f32().set(flat, base);
  };
  // Points `start .. start + sizeOf(out) / width` of a sequence, `width` words each, by
  // `fill(start, m, outOff)` into `out`: in place in the arena, else in chunks of the
  // staging area. The whole range is checked first.
  const sequence = (fill, out, width, start) => {
    const n = sizeOf(out) / width;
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
      setInto(out, staged(u32(), 0, m * width), k * width);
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
  // Options are read before `out` is checked: nothing a getter does can then change it.
  const vanDerCorputInto = (fn, b) => (out, options) => {
    const [start, kind, parameter] = sequenceOptions(fn, options);
    return sequence((i, m, o) => x.van_der_corput(b, kind, parameter, i, m, o), generatorOut(fn, out, 1), 1, start);
  };
  const sobol = (fn, options, out) => {
    const [start, kind, parameter] = sequenceOptions(fn, options);
    return sequence((i, m, o) => x.sobol02(kind, parameter, i, m, o), out(), 2, start);
  };
  // pmj02 or pmj02bn: the options read, then `count()` (which checks `out` for pmj02Into),
  // then that many points into the module's pmj02 region; returns its word index.
  const pmj = (fn, options, count) => {
    const { seed = 0, blueNoise = false } = optionsArg(fn, options, ['seed', 'blueNoise']);
    // The crate's one seed type is u32 (0.2); a bigint below 2^32 is accepted too.
    const s = u32Arg(fn, 'seed', typeof seed === 'bigint' && seed >= 0n && seed < 1n << 32n ? Number(seed) : seed);
    if (typeof blueNoise !== 'boolean') throw invalid(fn, 'blueNoise must be a boolean', blueNoise);
    const n = count();
    // The crate decides which counts it supports (a count past u32 is past its limit).
    check(x.pmj02(blueNoise ? 1 : 0, s, Math.min(n, 0xffffffff)));
    return x.pmj02_points() / 4;
  };
  const pcgSeeds = (fn, options) => {
    const { seed = 0n, stream = 54n } = optionsArg(fn, options, ['seed', 'stream']);
    return [u64Arg(fn, 'seed', seed), u64Arg(fn, 'stream', stream)];
  };
  const pcg = (out, [s, t]) => {
    const n = sizeOf(out), at = arenaAt(out);
    // One generator in the module, restarted here: the chunks are one stream.
    x.pcg32_seed(...hiLo(s), ...hiLo(t));
    if (at >= 0) {
      check(x.pcg32_next(n, at));
      return out;
    }
    for (let k = 0; k < n; k += words) {
      const m = Math.min(words, n - k);
      check(x.pcg32_next(m, 0));
      setInto(out, staged(u32(), 0, m), k);
    }
    return out;
  };
  // A float (area, solid angle) the module leaves at word 9.
  const scalar = (fn, fnName, v) => {
    vertices(verticesArg(fnName, v));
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
      return run(`${name}Slice`, exp, input, inWidth, new Out((sizeOf(input) / inWidth) * outWidth), outWidth);
    },
    [`${name}Into`]: (u, out) => {
      const fn = `${name}Into`;
      const input = arrayOf(fn, 'u', u, { width: inWidth });
      return run(fn, exp, input, inWidth, outArg(fn, out, Out, (sizeOf(input) / inWidth) * outWidth), outWidth);
    },
  });
  // World-space and spherical batches: the checked vertices staged, then the samples or
  // points. The callers check `v` first and `out` last.
  const world = (fn, flat, input, inWidth, out, outWidth, exp) => {
    vertices(flat);
    return run(fn, exp, input, inWidth, out, outWidth, 9);
  };
  const triangleSampleOf = (into) => function (v, samples, a, b) {
    const fn = into ? 'triangleSampleInto' : 'triangleSample';
    const [out, m] = into ? [a, b] : [undefined, a];
    const [id, width] = nameArg(fn, 'mapping', m, MAPPING, 'basu-owen');
    const flat = verticesArg(fn, v);
    const input = u32Array(fn, 'samples', samples, { width });
    const length = (sizeOf(input) / width) * 3;
    const o = into ? outArg(fn, out, Float32Array, length) : new Float32Array(length);
    return world(fn, flat, input, width, o, 3, (i, n, q) => x.triangle_sample(0, id, i, n, q));
  };
  const triangleInvertOf = (into) => function (v, points, a, b) {
    const fn = into ? 'triangleInvertInto' : 'triangleInvert';
    const [out, m] = into ? [a, b] : [undefined, a];
    const [id, width] = nameArg(fn, 'mapping', m, MAPPING, 'basu-owen');
    const flat = verticesArg(fn, v);
    const input = f32Array(fn, 'points', points, { width: 3 });
    const length = (sizeOf(input) / 3) * width;
    const o = into ? outArg(fn, out, Uint32Array, length) : new Uint32Array(length);
    return world(fn, flat, input, 3, o, width, (i, n, q) => x.triangle_invert(0, id, i, n, q));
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
        const flat = verticesArg(fn, v);
        const input = arrayOf(fn, arg, a, { width: inWidth });
        const length = (sizeOf(input) / inWidth) * outWidth;
        const o = into ? outArg(fn, out, Out, length) : new Out(length);
        return world(fn, flat, input, inWidth, o, outWidth, (i, n, q) => x[exp](0, m, i, n, q));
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
      return sobol('sobol02', options, () => new Uint32Array(2 * n));
    },
    sobol02Into: (out, options) => sobol('sobol02Into', options, () => generatorOut('sobol02Into', out, 2)),
    pmj02(n, options) {
      countArg('pmj02', 'n', n);
      const at = pmj('pmj02', options, () => n);
      return u32().slice(at, at + 2 * n);
    },
    pmj02Into(out, options) {
      const fn = 'pmj02Into';
      let o;
      const at = pmj(fn, options, () => sizeOf((o = generatorOut(fn, out, 2))) / 2);
      setInto(o, staged(u32(), at - base, sizeOf(o)), 0);
      return out;
    },
    pcg32(n, options) {
      countArg('pcg32', 'n', n);
      const seeds = pcgSeeds('pcg32', options);
      return pcg(new Uint32Array(n), seeds);
    },
    pcg32Into(out, options) {
      const seeds = pcgSeeds('pcg32Into', options);
      return pcg(generatorOut('pcg32Into', out, 1), seeds);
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
