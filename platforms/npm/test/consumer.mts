// Type-checked by platforms/npm/test.sh (`tsc --noEmit`): the declarations as a user sees them.
import { load, ErrorCode, TrisampleError, type Trisample } from 'trisample';
import { load as loadCore, type Core } from 'trisample/core';

const ts: Trisample = await load();
const b: Uint32Array = ts.basuOwenSample(0x80000000);
const bs: Uint32Array = ts.basuOwenSampleSlice(new Uint32Array([0, 1, 2]));
const u: number = ts.basuOwenInvert(b);
const p: Float32Array = ts.triangleSample([[0, 2, 0], [1, 2, 0], [0, 2, 1]], ts.vanDerCorput4(16), 'basu-owen');
// Issue 24: Into forms, the scalar out form, the arena.
const io: Uint32Array = ts.memory.u32.subarray(0, 16);
io.set(ts.vanDerCorput4Into(new Uint32Array(16)));
const filled: Uint32Array = ts.basuOwenSampleInto(io, ts.memory.u32.subarray(16, 64));
const one: Uint32Array = ts.basuOwenSample(7, new Uint32Array(3));
const q: Float32Array = ts.triangleSampleInto([0, 2, 0, 1, 2, 0, 0, 2, 1], io, new Float32Array(48), 'basu-owen');
const grown: number = ts.memory.wasm.grow(0) + ts.memory.words + filled.length + one.length + q.length;
const core: Core = await loadCore();
const coreOut: Uint32Array = core.basuOwenSampleInto([1, 2], new Uint32Array(6));
try {
  core.basuOwenInvert([1, 2, 3]);
} catch (e) {
  if (e instanceof TrisampleError && e.code === ErrorCode.NOT_A_POINT) console.log(e.code, bs.length, u, p.length, grown, coreOut.length, ErrorCode.OVERLAP);
}
