// The core module only (Basu–Owen sample and invert, under 1 KiB of wasm).
import { instantiate } from './index.js';
export { TrisampleError, ErrorCode } from './index.js';

/** Loads the core module: basuOwenSample(Slice) and basuOwenInvert(Slice) only. */
export async function load(source) {
  return instantiate('./trisample-core.wasm', source);
}
