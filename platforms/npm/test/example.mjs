// docs/javascript.md's example, run by platforms/npm/test.sh in a project that installed
// the packed tarball.
import { load } from 'trisample';

const ts = await load();
// Basu–Owen: a u32 sample to exact barycentrics (raw U0.32 words summing to 2^32).
const [b0, b1, b2] = ts.basuOwenSample(0x80000000);
console.log('sum is 2^32:', b0 + b1 + b2 === 2 ** 32);
// 16 Owen-scrambled base-4 van der Corput samples onto a world-space light.
const light = [[0, 2, 0], [1, 2, 0], [0, 2, 1]];
const u = ts.vanDerCorput4(16, { randomization: 'owen4', parameter: 7 });
const points = ts.triangleSample(light, u); // Float32Array, 3 per point
console.log('area', ts.triangleArea(light), 'first point', [...points.subarray(0, 3)]);
// Directions on a spherical triangle (the octant), uniform in solid angle.
const dirs = ts.sphericalSampleBasuOwen([[1, 0, 0], [0, 1, 0], [0, 0, 1]], u);
console.log('directions', dirs.length / 3);
