// Types for the npm package `trisample` (index.js; core.js exports the Core subset).

/**
 * The codes of `TrisampleError`: the C library's `TRISAMPLE_ERROR_*` for the same cause
 * (since 0.2; 0.1 had -1 .. -5). -3 LENGTH (a wrong array length: a barycentric triple
 * not 3 words, vertices not 3 × 3 or 9 numbers, samples of a 2-D map not a multiple of
 * 2, ...), -5 NOT_A_POINT (barycentric words not summing to 2^32), -6 NON_FINITE (a NaN
 * or infinite vertex coordinate), -7 ZERO_LENGTH (a zero spherical vertex), -8
 * INDEX_OVERFLOW (start + n > 2^32), -9 UNSUPPORTED_COUNT (pmj02: not a power of two in
 * 1..=65536), -10 SCRATCH_TOO_SMALL and -11 NO_VALID_STRATUM (pmj02; never seen), -12
 * INVALID_ARGUMENT (an argument outside its domain: a sample or index that is not an
 * integer in 0..2^32, a count that is not a non-negative integer, a non-number, a seed
 * outside 0..2^64, an unknown name or option), -4 OVERLAP (an `…Into` form given views
 * of `ts.memory` whose input and output overlap). -1 and -2 (NULL, alignment) cannot
 * happen in JS.
 */
export declare const ErrorCode: {
  readonly LENGTH: -3;
  readonly OVERLAP: -4;
  readonly NOT_A_POINT: -5;
  readonly NON_FINITE: -6;
  readonly ZERO_LENGTH: -7;
  readonly INDEX_OVERFLOW: -8;
  readonly UNSUPPORTED_COUNT: -9;
  readonly SCRATCH_TOO_SMALL: -10;
  readonly NO_VALID_STRATUM: -11;
  readonly INVALID_ARGUMENT: -12;
};

/**
 * Every error the package throws (for an argument the JS side refuses, the message names
 * the function and the argument: "basuOwenSample: u must be an integer in 0..2^32, got
 * 4294967296"). The only other errors are the engine's own, when it cannot allocate an
 * output (a RangeError).
 */
export class TrisampleError extends Error {
  constructor(code: number, message?: string);
  /** A value of `ErrorCode` (see there): the C library's code for the same cause. */
  readonly code: number;
}

/** Something array-like of numbers: a typed array or a plain array. */
export type Numbers = ArrayLike<number>;
/** Three vertices, as `[[x, y, z], [x, y, z], [x, y, z]]` or 9 numbers. */
export type Vertices = Numbers | ArrayLike<ArrayLike<number>>;
export type Mapping = 'basu-owen' | 'square-root' | 'low-distortion';
export type Randomization = 'none' | 'cranley-patterson' | 'xor' | 'owen2' | 'owen4';
/** The spherical functions' last argument. */
export interface SphericalOptions {
  /** The f64 path for every triangle (`SphericalTriangle::new_precise`); default false. */
  precise?: boolean;
}
export interface SequenceOptions {
  /** First index (default 0; start + n must not pass 2^32). */
  start?: number;
  randomization?: Randomization;
  /** The randomization's offset, mask or seed (a u32). */
  parameter?: number;
}

/**
 * The module's arena: 2^18 words of its linear memory that are the caller's. Views of it
 * given to an `…Into` form are read and written in place (no copies); the package writes
 * there only when asked to. The getters return the same view until the memory grows,
 * then a new one: a view taken before a growth is detached (length 0). Nothing in the
 * package or the module grows the memory; only a caller can, through `wasm`.
 */
export interface Memory {
  /** Words in the arena (262,144: 65,536 samples and their 196,608 output words fit). */
  readonly words: number;
  /** The whole arena as u32 words. */
  readonly u32: Uint32Array;
  /** The same bytes as f32. */
  readonly f32: Float32Array;
  /** The module's memory itself. */
  readonly wasm: WebAssembly.Memory;
}

/** Basu–Owen both ways: in both the core and the full module. */
export interface Core {
  /** Words in the module's staging area (copied batches are chunked to fit). */
  readonly bufferWords: number;
  /** The arena, for working in the module's memory. */
  readonly memory: Memory;
  /**
   * u32 sample → raw U0.32 barycentrics [b0, b1, b2] (sum exactly 2^32): a fresh array,
   * or written into `out` (exactly 3 words) and returned.
   */
  basuOwenSample(u: number, out?: Uint32Array): Uint32Array;
  /** n samples → 3n raw words (a fresh array). */
  basuOwenSampleSlice(u: Numbers): Uint32Array;
  /**
   * n samples → 3n raw words written into `out` (exactly 3n), which is returned. Allocates
   * nothing when `u` is a Uint32Array; in place when both are views of `memory`.
   */
  basuOwenSampleInto(u: Numbers, out: Uint32Array): Uint32Array;
  /** Raw [b0, b1, b2] → the sample whose cell holds it (throws unless they sum to 2^32). */
  basuOwenInvert(b: Numbers): number;
  basuOwenInvertSlice(b: Numbers): Uint32Array;
  /** 3n raw words → n samples into `out` (exactly n). */
  basuOwenInvertInto(b: Numbers, out: Uint32Array): Uint32Array;
}

/**
 * Every family. Each batch function has an `…Into` form that writes into a caller's
 * typed array of exactly the output's length and returns it (in place for views of
 * `memory`); each scalar map returning an array takes an optional `out` of its length.
 */
export interface Trisample extends Core {
  /** 64-bit sample (high, low words) → 3 coordinates as (high, low) word pairs. */
  basuOwenSample64(hi: number, lo: number, out?: Uint32Array): Uint32Array;
  basuOwenSample64Slice(u: Numbers): Uint32Array;
  basuOwenSample64Into(u: Numbers, out: Uint32Array): Uint32Array;
  basuOwenInvert64(b: Numbers, out?: Uint32Array): Uint32Array;
  basuOwenSampleF32(u: number, out?: Float32Array): Float32Array;
  basuOwenSampleF32Slice(u: Numbers): Float32Array;
  basuOwenSampleF32Into(u: Numbers, out: Float32Array): Float32Array;
  basuOwenInvertF32(b: Numbers): number;
  squareRootSample(u0: number, u1: number, out?: Uint32Array): Uint32Array;
  squareRootSampleSlice(u: Numbers): Uint32Array;
  squareRootSampleInto(u: Numbers, out: Uint32Array): Uint32Array;
  squareRootInvert(b: Numbers, out?: Uint32Array): Uint32Array;
  squareRootSampleF32(u0: number, u1: number, out?: Float32Array): Float32Array;
  squareRootInvertF32(b: Numbers, out?: Float32Array): Float32Array;
  lowDistortionSample(u0: number, u1: number, out?: Uint32Array): Uint32Array;
  lowDistortionSampleSlice(u: Numbers): Uint32Array;
  lowDistortionSampleInto(u: Numbers, out: Uint32Array): Uint32Array;
  lowDistortionInvert(b: Numbers, out?: Uint32Array): Uint32Array;
  lowDistortionSampleF32(u0: number, u1: number, out?: Float32Array): Float32Array;
  lowDistortionInvertF32(b: Numbers, out?: Float32Array): Float32Array;
  /** World-space triangle: area (throws for a non-finite vertex). */
  triangleArea(v: Vertices): number;
  /** World-space points (3 floats each) for u32 samples (1 per point for basu-owen, 2 otherwise). */
  triangleSample(v: Vertices, samples: Numbers, mapping?: Mapping): Float32Array;
  triangleSampleInto(v: Vertices, samples: Numbers, out: Float32Array, mapping?: Mapping): Float32Array;
  triangleInvert(v: Vertices, points: Numbers, mapping?: Mapping): Uint32Array;
  triangleInvertInto(v: Vertices, points: Numbers, out: Uint32Array, mapping?: Mapping): Uint32Array;
  /**
   * Spherical triangles: every function takes `{ precise: true }` last for the f64 path
   * on every triangle (the crate's `SphericalTriangle::new_precise`: the golden
   * `spherical::` lines, within ~6e-8 rad); without it, well-conditioned triangles take
   * the f32 fast path (`SphericalTriangle::new`, within 1.07e-6 rad).
   */
  sphericalSolidAngle(v: Vertices, options?: SphericalOptions): number;
  /** Arvo's map: 2 floats per sample → unit directions (3 floats). */
  sphericalSample(v: Vertices, samples: Numbers, options?: SphericalOptions): Float32Array;
  sphericalSampleInto(v: Vertices, samples: Numbers, out: Float32Array, options?: SphericalOptions): Float32Array;
  /** One u32 per sample through the Basu–Owen cells → unit directions. */
  sphericalSampleBasuOwen(v: Vertices, samples: Numbers, options?: SphericalOptions): Float32Array;
  sphericalSampleBasuOwenInto(v: Vertices, samples: Numbers, out: Float32Array, options?: SphericalOptions): Float32Array;
  sphericalInvert(v: Vertices, directions: Numbers, options?: SphericalOptions): Float32Array;
  sphericalInvertInto(v: Vertices, directions: Numbers, out: Float32Array, options?: SphericalOptions): Float32Array;
  sphericalInvertBasuOwen(v: Vertices, directions: Numbers, options?: SphericalOptions): Uint32Array;
  sphericalInvertBasuOwenInto(v: Vertices, directions: Numbers, out: Uint32Array, options?: SphericalOptions): Uint32Array;
  vanDerCorput2(n: number, options?: SequenceOptions): Uint32Array;
  /** `out.length` points from `start` into `out`. */
  vanDerCorput2Into(out: Uint32Array, options?: SequenceOptions): Uint32Array;
  vanDerCorput4(n: number, options?: SequenceOptions): Uint32Array;
  vanDerCorput4Into(out: Uint32Array, options?: SequenceOptions): Uint32Array;
  /** n points of Sobol′ (0, 2), 2 words each. */
  sobol02(n: number, options?: SequenceOptions): Uint32Array;
  /** `out.length / 2` points into `out` (an even length). */
  sobol02Into(out: Uint32Array, options?: SequenceOptions): Uint32Array;
  /** n (a power of two in 1..=65536) pmj02 or pmj02bn points, 2 words each; seed a u32. */
  pmj02(n: number, options?: { seed?: number | bigint; blueNoise?: boolean }): Uint32Array;
  /** `out.length / 2` points (a power of two in 1..=65536) into `out`. */
  pmj02Into(out: Uint32Array, options?: { seed?: number | bigint; blueNoise?: boolean }): Uint32Array;
  /** n outputs of PCG32 (O'Neill's pcg32, the crate's `Pcg32::new(seed, stream)`; stream defaults to 54). */
  pcg32(n: number, options?: { seed?: bigint | number; stream?: bigint | number }): Uint32Array;
  pcg32Into(out: Uint32Array, options?: { seed?: bigint | number; stream?: bigint | number }): Uint32Array;
  /** The blue-noise Cranley–Patterson offset of pixel (x, y) in dimension dim. */
  blueNoiseOffset(x: number, y: number, dim: number): number;
}

/** Loads the full module (from next to this file, or from the given bytes). */
export function load(source?: BufferSource): Promise<Trisample>;
