// Types for `trisample/core`: the core module (Basu–Owen both ways).
export { TrisampleError, ErrorCode, type Core } from './index.js';
import type { Core } from './index.js';

/** Loads the core module (from next to this file, or from the given bytes). */
export function load(source?: BufferSource): Promise<Core>;
