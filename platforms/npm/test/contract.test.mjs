// The contract suite (tests/contract/README.md) on the installed package: every case of
// cases.txt (CONTRACT names the file) whose op npm has runs and must give the expected
// outcome; the others are skipped as "not applicable" and counted. Run by
// platforms/npm/test.sh under `node --test`.
//
// npm is a dynamic surface: every token reaches the function as a user would pass it
// (integers and floats as numbers, `nan`/`inf`/`-inf` as NaN/±Infinity, bare words as
// strings), so no case is skipped for its argument types. An expected `error KIND` is a
// TrisampleError whose code is the C code of KIND (invalid_argument: -12, the package's
// documented rule for refused arguments).
//
// Views of the module's memory (docs/javascript.md, the section of that name): every
// case whose op takes an array (basu_owen_invert's words, the 9 floats of triangle_area,
// spherical_solid_angle and triangle_roundtrip) or fills one (basu_owen_sample's `out`)
// runs again with that array as a typed array over the module's own memory, at each of
// PLACES: inside the arena it must give the case's outcome; anywhere else (the staging
// area, the pmj02 region and data below it, the stack, across the arena's end, after it,
// pages grown by the caller, or detached by the growth) `error invalid_argument` naming
// the argument. Then every case must still give its outcome on the same instance.
//
// Error fields: `error length needed N given M` is a TrisampleError of code -3 whose
// message states the lengths; FIELDS says how to read them from an op's message (npm
// counts words: 3 per point for basuOwenSampleInto's out), and the runner checks both
// numbers. An op whose message states no lengths checks the code and counts the case as
// "fields not exposed".
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { load, TrisampleError } from 'trisample';

const CODES = {
  null: -1, alignment: -2, length: -3, overlap: -4, not_a_point: -5, non_finite: -6,
  zero_length: -7, index_overflow: -8, unsupported_count: -9, scratch_too_small: -10,
  no_valid_stratum: -11, invalid_argument: -12,
};

/** A token as a user would pass it to a JS function. */
function token(t) {
  if (t === 'nan') return NaN;
  if (t === 'inf' || t === '+inf') return Infinity;
  if (t === '-inf') return -Infinity;
  if (/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(t)) return Number(t);
  return t; // a bare word
}
const number = (t, what) => {
  const x = token(t);
  if (typeof x !== 'number') throw new Error(`${what}: not a number: ${t}`);
  return x;
};

/** cases.txt as [{ line, id, op, args, expect }] (throws on a malformed line). */
function parse(text) {
  const cases = [];
  const ids = new Set();
  text.split('\n').forEach((raw, k) => {
    const line = raw.replace(/#.*/, '').trim();
    if (!line) return;
    // Fields are separated by `|` (no token holds one); an empty args field is no args.
    const fields = line.split('|').map((f) => f.trim());
    if (fields.length !== 4) throw new Error(`cases.txt line ${k + 1}: ${fields.length} fields, not 4: ${raw}`);
    const [id, op, args, expect] = fields;
    if (!/^[a-z0-9-]+$/.test(id)) throw new Error(`cases.txt line ${k + 1}: bad id ${id}`);
    if (ids.has(id)) throw new Error(`cases.txt line ${k + 1}: duplicate id ${id}`);
    ids.add(id);
    const [kind, ...rest] = expect.split(/\s+/);
    let e;
    if (kind === 'error' && rest.length === 1 && rest[0] in CODES) e = { kind, code: CODES[rest[0]], name: rest[0] };
    else if (kind === 'error' && rest.length === 5 && rest[0] in CODES && rest[1] === 'needed' && rest[3] === 'given') {
      e = { kind, code: CODES[rest[0]], name: rest[0], needed: number(rest[2], id), given: number(rest[4], id) };
    }
    else if (kind === 'words' && rest.length > 0) e = { kind, words: rest.map((w) => number(w, id)) };
    else if (kind === 'value' && rest.length === 3 && rest[1] === 'rel') {
      e = { kind, value: number(rest[0], id), rel: number(rest[2], id) };
    } else if (kind === 'count' && rest.length === 1) e = { kind, count: number(rest[0], id) };
    else if (kind === 'choice' && rest.length === 1) e = { kind, choice: rest[0] };
    else throw new Error(`cases.txt line ${k + 1}: bad expect: ${expect}`);
    cases.push({ line: k + 1, id, op, args: args === '' ? [] : args.split(/\s+/).map(token), expect: e });
  });
  return cases;
}

const ts = await load();
const words = (a) => [...a];

// Every op npm has: the call, and what it yields (words, a value or a count of items).
// Scalar arguments are passed positionally (a missing one is undefined), arrays whole.
const OPS = {
  basu_owen_sample: (a) => words(ts.basuOwenSample(...a)),
  basu_owen_invert: (b) => [ts.basuOwenInvert(b)],
  triangle_area: (v) => ts.triangleArea(v),
  triangle_roundtrip: (a) => {
    // The triangle's own Basu–Owen sample of u, inverted: 9 floats, then u.
    const v = a.slice(0, -1), u = a.at(-1);
    return words(ts.triangleInvert(v, ts.triangleSample(v, [u])));
  },
  spherical_solid_angle: (v) => ts.sphericalSolidAngle(v),
  van_der_corput4: ([n]) => ({ count: ts.vanDerCorput4(n).length }),
  sobol02: ([n]) => ({ count: ts.sobol02(n).length / 2 }),
  pmj02: ([n]) => ({ count: ts.pmj02(n).length / 2 }),
  // `n` samples (k · 2654435769 mod 2^32) into an `out` with room for `m` points: the
  // points must be those of basuOwenSample, or on an error `out` untouched.
  basu_owen_sample_slice: ([n, m]) => {
    const u = weyl(n), out = new Uint32Array(3 * m).fill(FILLER);
    untouchedOnError(out, () => ts.basuOwenSampleInto(u, out));
    for (let k = 0; k < n; k++) assert.deepEqual(words(out.subarray(3 * k, 3 * k + 3)), words(ts.basuOwenSample(u[k])));
    return { count: out.length / 3 };
  },
  basu_owen_invert_slice: ([n, m]) => {
    const u = weyl(n), out = new Uint32Array(m).fill(FILLER);
    untouchedOnError(out, () => ts.basuOwenInvertInto(ts.basuOwenSampleSlice(u), out));
    assert.deepEqual(words(out), words(u));
    return { count: out.length };
  },
};
// How an op's length error states its fields: the message's two numbers (needed, then
// given) and the unit they count in, `scale` numbers per unit of the table's fields.
const FIELDS = {
  basu_owen_sample_slice: { pattern: /: out must hold exactly (\d+) numbers, got (\d+)$/, scale: 3 },
  basu_owen_invert_slice: { pattern: /: out must hold exactly (\d+) numbers, got (\d+)$/, scale: 1 },
};
const fieldRuns = { checked: new Set(), notExposed: new Set() }; // case ids
// The ops npm does not have (the contract's README): skipped, counted.
const ABSENT = {
  fixed_triangle_area: 'npm has no fixed-point (i32) triangle',
  light_choice: 'npm has no light_choice',
  bilinear_pdf: 'npm has no light sampling',
  light_strategy: 'npm has no light sampling',
  light_pdf: 'npm has no light sampling',
  pmj02bn_tables: 'npm has no Pmj02BnSampler (its pmj02 option blueNoise fills one sequence)',
};

const FILLER = 0xa5a5a5a5;
const weyl = (n) => Uint32Array.from({ length: n }, (_, k) => Math.imul(k, 2654435769) >>> 0);
/** Runs `call`; if it throws, `out` must still hold only FILLER (nothing written). */
function untouchedOnError(out, call) {
  try {
    call();
  } catch (err) {
    assert.ok(out.every((w) => w === FILLER), `an error (${err.message}), but out was written`);
    throw err;
  }
}

function check(c, run = () => OPS[c.op](c.args)) {
  const e = c.expect;
  if (e.kind === 'error') {
    assert.throws(run, (err) => {
      assert.ok(err instanceof TrisampleError, `${c.id}: a TrisampleError, got ${err}`);
      assert.equal(err.code, e.code, `${c.id}: code of "${err.message}" (expected ${e.name})`);
      if (e.needed !== undefined) {
        const f = FIELDS[c.op];
        if (f === undefined) {
          fieldRuns.notExposed.add(c.id);
          return true;
        }
        const m = f.pattern.exec(err.message);
        assert.ok(m, `${c.id}: "${err.message}" states no lengths (${f.pattern})`);
        assert.deepEqual([Number(m[1]), Number(m[2])], [f.scale * e.needed, f.scale * e.given],
          `${c.id}: "${err.message}": needed ${e.needed}, given ${e.given} (×${f.scale})`);
        fieldRuns.checked.add(c.id);
      }
      return true;
    });
    return;
  }
  const got = run();
  if (e.kind === 'words') assert.deepEqual(got, e.words, c.id);
  else if (e.kind === 'value') {
    assert.equal(typeof got, 'number', `${c.id}: a value`);
    if (Number.isNaN(e.value)) assert.ok(Number.isNaN(got), `${c.id}: NaN, got ${got}`);
    else if (!Number.isFinite(e.value)) assert.equal(got, e.value, c.id);
    else {
      assert.ok(Math.abs(got - e.value) <= e.rel * Math.abs(e.value),
        `${c.id}: ${got} not within ${e.rel} (relative) of ${e.value}`);
    }
  } else if (e.kind === 'count') assert.equal(got.count, e.count, c.id);
  else assert.fail(`${c.id}: npm's ${c.op} cannot give ${e.kind}`);
}

const file = process.env.CONTRACT;
assert.ok(file, 'CONTRACT names tests/contract/cases.txt');
const cases = parse(readFileSync(file, 'utf8'));
const applied = new Map(Object.keys(OPS).map((op) => [op, 0]));
const notApplicable = new Map();

for (const c of cases) {
  if (c.op in OPS) {
    applied.set(c.op, applied.get(c.op) + 1);
    test(`${c.id} (line ${c.line}: ${c.op})`, () => check(c));
  } else {
    const why = ABSENT[c.op] ?? `npm has no op ${c.op}`;
    notApplicable.set(c.op, (notApplicable.get(c.op) ?? 0) + 1);
    test(`${c.id} (line ${c.line}: ${c.op})`, { skip: `not applicable: ${why}` }, () => {});
  }
}

// The array each op takes (or fills) as a typed array: its type, its name in the
// package's messages, its tokens from the case, and the call with it.
const isU32 = (x) => Number.isInteger(x) && x >= 0 && x < 2 ** 32;
const VIEWED = {
  basu_owen_sample: {
    View: Uint32Array, arg: 'out', tokens: (a) => (a.length === 1 ? [0, 0, 0] : null),
    call: (a, view) => {
      const r = ts.basuOwenSample(a[0], view);
      assert.equal(r, view, 'returns the view');
      return words(view);
    },
  },
  basu_owen_invert: { View: Uint32Array, arg: 'b', tokens: (a) => (a.every(isU32) ? a : null), call: (a, view) => [ts.basuOwenInvert(view)] },
  triangle_area: { View: Float32Array, arg: 'v', tokens: (a) => (a.every((x) => typeof x === 'number') ? a : null), call: (a, view) => ts.triangleArea(view) },
  spherical_solid_angle: { View: Float32Array, arg: 'v', tokens: (a) => (a.every((x) => typeof x === 'number') ? a : null), call: (a, view) => ts.sphericalSolidAngle(view) },
  triangle_roundtrip: {
    View: Float32Array, arg: 'v', tokens: (a) => (a.length === 10 && a.every((x) => typeof x === 'number') ? a.slice(0, 9) : null),
    call: (a, view) => words(ts.triangleInvert(view, ts.triangleSample(view, [a[9]]))),
  },
};
const PLACES = ['arena', 'staging', 'below-staging', 'data', 'stack', 'across-arena-end', 'after-arena', 'grown', 'detached'];
const viewRuns = { arena: 0, refused: 0, unheld: 0 };

test('contract: views of the module\'s memory (every array case at every place), then every case again', async (t) => {
  const viewed = cases.filter((c) => c.op in VIEWED && VIEWED[c.op].tokens(c.args) !== null);
  viewRuns.unheld = cases.filter((c) => c.op in VIEWED).length - viewed.length;
  const arenaByte = ts.memory.u32.byteOffset, staging = arenaByte - 4 * ts.bufferWords;
  const arenaEnd = arenaByte + 4 * ts.memory.words;
  // Views to be detached: taken before the memory grows by a page (the 'grown' place).
  const stale = viewed.map((c) => new VIEWED[c.op].View(ts.memory.wasm.buffer, arenaByte + 64, VIEWED[c.op].tokens(c.args).length));
  const oldEnd = ts.memory.wasm.buffer.byteLength;
  ts.memory.wasm.grow(1);
  for (const [k, c] of viewed.entries()) {
    const { View, arg, tokens, call } = VIEWED[c.op];
    const values = tokens(c.args), bytes = values.length * View.BYTES_PER_ELEMENT;
    for (const place of PLACES) {
      const at = {
        arena: arenaByte + 4 * 4099, staging: staging + 16, 'below-staging': staging - bytes - 4, data: 1 << 20,
        stack: 4096, 'across-arena-end': bytes >= 8 ? arenaEnd - 4 : undefined, 'after-arena': arenaEnd + 4, grown: oldEnd,
      }[place];
      if (place !== 'detached' && at === undefined) continue;
      const view = place === 'detached' ? stale[k] : new View(ts.memory.wasm.buffer, at, values.length);
      if (place === 'arena') view.set(values); // the only place this test writes
      await t.test(`${c.id} (line ${c.line}): ${arg} ${place}`, () => {
        if (place === 'arena') {
          viewRuns.arena++;
          check(c, () => call(c.args, view));
          return;
        }
        viewRuns.refused++;
        assert.throws(() => call(c.args, view), (err) => {
          assert.ok(err instanceof TrisampleError, `${c.id}: a TrisampleError, got ${err}`);
          assert.equal(err.code, CODES.invalid_argument, `${c.id}: code of "${err.message}"`);
          // (A case refused for another argument may name that one first.)
          if (c.expect.name !== 'invalid_argument') {
            assert.match(err.message, new RegExp(`^\\w+: ${arg} must not be a (view of the module's memory|detached view)`));
          }
          return true;
        });
      });
    }
  }
  assert.ok(viewRuns.arena >= 30 && viewRuns.refused >= 200, `memory-view runs: ${JSON.stringify(viewRuns)}`);
  // The instance is intact: every case npm has gives its outcome again.
  for (const c of cases) if (c.op in OPS) check(c);
});

test('contract: every op npm has ran (not vacuous), and the count of what did not apply', (t) => {
  const total = [...applied.values()].reduce((a, b) => a + b, 0);
  const na = [...notApplicable.values()].reduce((a, b) => a + b, 0);
  t.diagnostic(`contract: ${cases.length} cases, ${total} applied, ${na} not applicable ` +
    `(${[...notApplicable].map(([op, n]) => `${op} ${n}`).join(', ') || 'none'})`);
  t.diagnostic(`contract: applied by op: ${[...applied].map(([op, n]) => `${op} ${n}`).join(', ')}`);
  t.diagnostic(`contract: error fields: ${fieldRuns.checked.size} cases checked from the message, ${fieldRuns.notExposed.size} not exposed`);
  assert.ok(fieldRuns.checked.size > 0, 'no error fields checked');
  t.diagnostic(`contract: views of the module's memory: ${viewRuns.arena} runs in the arena (the case's outcome), ` +
    `${viewRuns.refused} elsewhere (refused), ${viewRuns.unheld} cases whose tokens no typed array holds`);
  for (const [op, n] of applied) assert.ok(n > 0, `no case of ${op} in ${file}`);
  for (const op of notApplicable.keys()) {
    assert.ok(op in ABSENT, `cases.txt has op ${op}, which this runner does not know: add it to OPS or ABSENT`);
  }
});
