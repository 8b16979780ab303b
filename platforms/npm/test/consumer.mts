// Type-checked by platforms/npm/test.sh (`tsc --noEmit`): the declarations as a user sees them.
import { load, ErrorCode, TrisampleError, type Trisample } from 'trisample';
import { load as loadCore, type Core } from 'trisample/core';

const ts: Trisample = await load();
const b: Uint32Array = ts.basuOwenSample(0x80000000);
const bs: Uint32Array = ts.basuOwenSampleSlice(new Uint32Array([0, 1, 2]));
const u: number = ts.basuOwenInvert(b);
const p: Float32Array = ts.triangleSample([[0, 2, 0], [1, 2, 0], [0, 2, 1]], ts.vanDerCorput4(16), 'basu-owen');
const core: Core = await loadCore();
try {
  core.basuOwenInvert([1, 2, 3]);
} catch (e) {
  if (e instanceof TrisampleError && e.code === ErrorCode.NOT_A_POINT) console.log(e.code, bs.length, u, p.length);
}
