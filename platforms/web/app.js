// The page: reads the settings (form, or URL query on load), asks the npm package for
// the samples and the points of the three mappings, checks the cells, draws SVG.
import { load } from '../npm/package/index.js';

const form = document.getElementById('controls');
const SVG = 'http://www.w3.org/2000/svg';
// A = (1, 0), B = (0, 1), C = (0, 0) in (b0, b1), drawn as an equilateral triangle.
const A = [1, 0];
const B = [0.5, -Math.sqrt(3) / 2];
const C = [0, 0];
const xy = ([b0, b1, b2]) => [b0 * A[0] + b1 * B[0] + b2 * C[0], b0 * A[1] + b1 * B[1] + b2 * C[1]];
const toFloat = (words) => Array.from(words, (w) => w / 2 ** 32);
const hex = (w) => w.toString(16).padStart(8, '0');

function settings() {
  const f = new FormData(form);
  const int = (name, lo, hi) => Math.min(hi, Math.max(lo, parseInt(f.get(name), 10) || lo));
  return { generator: f.get('generator'), n: int('n', 1, 16384), k: int('k', 1, 8), seed: int('seed', 0, 0xffffffff) };
}

/** 1-D samples for Basu–Owen and 2-D samples for the other two maps. */
function samples(ts, { generator, n, seed }) {
  switch (generator) {
    case 'vdc4':
      return [ts.vanDerCorput4(n), ts.sobol02(n)];
    case 'owen4':
      return [ts.vanDerCorput4(n, { randomization: 'owen4', parameter: seed }), ts.sobol02(n, { randomization: 'owen2', parameter: seed })];
    case 'pmj02bn': {
      // pmj02bn needs a power of two; the 1-D form is the matching CP-rotated base-4 set.
      const m = 2 ** Math.ceil(Math.log2(n));
      const two = ts.pmj02(m, { seed: BigInt(seed), blueNoise: true }).subarray(0, 2 * n);
      return [ts.vanDerCorput4(n, { randomization: 'cranley-patterson', parameter: seed }), two];
    }
    default: {
      const r = ts.pcg32(3 * n, { seed: BigInt(seed) });
      return [r.subarray(0, n), r.subarray(n, 3 * n)];
    }
  }
}

/** How many of the 4^k level-k cells hold exactly one of `points` (3 raw words each). */
function cellsWithOnePoint(ts, points, k) {
  const counts = new Uint32Array(4 ** k);
  for (const s of ts.basuOwenInvertSlice(points)) counts[s >>> (32 - 2 * k)]++;
  return counts.reduce((one, c) => one + (c === 1), 0);
}

function draw(svg, points, k) {
  const line = (p, q) => {
    const l = document.createElementNS(SVG, 'line');
    const [[x1, y1], [x2, y2]] = [xy(p), xy(q)];
    Object.entries({ x1, y1, x2, y2, class: 'grid' }).forEach(([a, v]) => l.setAttribute(a, v));
    svg.append(l);
  };
  svg.replaceChildren();
  const m = 2 ** Math.min(k, 6);
  for (let i = 1; i < m; i++) {
    const t = i / m;
    line([t, 1 - t, 0], [t, 0, 1 - t]);
    line([1 - t, t, 0], [0, t, 1 - t]);
    line([1 - t, 0, t], [0, 1 - t, t]);
  }
  const tri = document.createElementNS(SVG, 'polygon');
  tri.setAttribute('points', [A, B, C].map((p) => p.join(',')).join(' '));
  tri.setAttribute('class', 'edge');
  svg.append(tri);
  const r = Math.min(0.012, 0.35 / Math.sqrt(points.length / 3));
  for (let i = 0; i < points.length; i += 3) {
    const [x, y] = xy(toFloat(points.subarray(i, i + 3)));
    const c = document.createElementNS(SVG, 'circle');
    Object.entries({ cx: x, cy: y, r, class: 'pt' }).forEach(([a, v]) => c.setAttribute(a, v));
    svg.append(c);
  }
}

let ts;
function update() {
  const s = settings();
  const [one, two] = samples(ts, s);
  const maps = {
    'basu-owen': ts.basuOwenSampleSlice(one),
    'square-root': ts.squareRootSampleSlice(two),
    'low-distortion': ts.lowDistortionSampleSlice(two),
  };
  for (const [name, points] of Object.entries(maps)) {
    draw(document.getElementById(`plot-${name}`), points, s.k);
    const id = name === 'basu-owen' ? 'cells' : `cells-${name}`;
    document.getElementById(id).textContent = `${cellsWithOnePoint(ts, points, s.k)} of ${4 ** s.k}`;
  }
  const first = Array.from(maps['basu-owen'].subarray(0, 3));
  document.getElementById('first').textContent = first.map(hex).join(' ');
  document.getElementById('first-decimal').textContent = toFloat(first).map((x) => x.toFixed(9)).join(' ');
  document.getElementById('status').textContent =
    `ready: ${s.generator}, N = ${s.n}, k = ${s.k}, seed = ${s.seed}`;
}

try {
  const query = new URLSearchParams(location.search);
  for (const el of form.elements) if (query.has(el.name)) el.value = query.get(el.name);
  ts = await load();
  update();
  form.addEventListener('input', update);
} catch (e) {
  document.getElementById('status').textContent = `error: ${e.message}`;
}
