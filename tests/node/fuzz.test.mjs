// A seeded-mutation fuzz test of the JavaScript API, a fixed number of calls: random
// calls of every method with good arguments mutated (wrong types, NaN, huge
// numbers, long strings, sparse and typed arrays) or made to throw (revoked
// Proxies, throwing getters and traps, a throwing toJSON, getters that call back
// into the Robot). Every call must answer finite numbers or throw an Error (no
// TypeError or RuntimeError from inside the module), messages stay short, the
// same Robot keeps giving its reference answer, and the module's shadow stack
// and memory do not move.
//
//   node --test tests/node/fuzz.test.mjs                  (20,000 calls)
//   LITTLERA_FUZZ_CASES=1000000 LITTLERA_FUZZ_SECONDS=600 LITTLERA_FUZZ_SEED=7 node --test tests/node/fuzz.test.mjs
//
// Every run makes the same calls, on any machine: the time (default 60 s) is
// only a cap, and a run it stops says so. A finding fails with the seed and the
// number of the call; the same seed replays the same calls.

import { test } from "node:test";
import assert from "node:assert/strict";
import { load } from "./package.mjs";

const { Robot, wasm } = await load();
const seconds = Number(process.env.LITTLERA_FUZZ_SECONDS ?? 60);
const cases = Number(process.env.LITTLERA_FUZZ_CASES ?? 20000);
const seed = Number(process.env.LITTLERA_FUZZ_SEED ?? 1);

/** mulberry32: a small seeded generator. */
function generator(s) {
  return () => {
    s = (s + 0x6d2b79f5) | 0;
    let t = Math.imul(s ^ (s >>> 15), 1 | s);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

test(`seeded mutation of every method's arguments (seed ${seed}, ${seconds} s)`, (t) => {
  const random = generator(seed);
  const pick = (a) => a[Math.floor(random() * a.length)];
  const arm = Robot.preset("littlera");
  const q = [0.3, 0.6, -0.9, 0.4, 0.2];
  const reference = () => arm.rne(q, q, q, { steps: false }).tau;
  const want = reference();
  const revoked = (target) => { const { proxy, revoke } = Proxy.revocable(target, {}); revoke(); return proxy; };
  const throwing = () => {
    const thrown = pick([() => new Error("boom"), () => "text", () => 42, () => undefined, () => revoked({})]);
    return thrown();
  };
  const withGetter = (value) => {
    const copy = Array.isArray(value) ? value.slice() : { ...value };
    const keys = Object.keys(copy);
    const key = keys.length ? pick(keys) : "x";
    Object.defineProperty(copy, key, { enumerable: true, get: pick([
      () => { throw throwing(); },
      () => { arm.fk(q); return copy === null ? 0 : 0.1; }, // calls back into the Robot
    ]) });
    return copy;
  };
  const numbers = [0, -0, 1, -1, 0.5, 1e-300, 1e6, -1e6, 1e7, 1e12, 1e13, 1e155, 1e308, -1e308, NaN, Infinity, -Infinity, 2 ** 53];
  /** A value mutated from `good`, or one made to throw. */
  const mutated = (good) => {
    switch (Math.floor(random() * 14)) {
      case 0: return pick([undefined, null, true, "", "q", "x".repeat(100_000), 5n, Symbol("s"), () => 0, {}, []]);
      case 1: return revoked(Array.isArray(good) ? [] : {});
      case 2: return good === undefined || good === null || typeof good !== "object" ? good : withGetter(good);
      case 3: return new Proxy(typeof good === "object" && good !== null ? good : {}, { get() { throw throwing(); } });
      case 4: return new Proxy(typeof good === "object" && good !== null ? good : {}, { ownKeys() { throw throwing(); }, getPrototypeOf() { throw throwing(); } });
      case 5: if (Array.isArray(good)) { const a = good.slice(); a[Math.floor(random() * a.length)] = pick(numbers); return a; } return good;
      case 6: if (Array.isArray(good)) return good.slice(0, Math.floor(random() * good.length)); return good;
      case 7: if (Array.isArray(good)) return new Float64Array(good.map((x) => typeof x === "number" ? x * pick([1, 1e3, 1e9]) : x)); return good;
      case 8: if (Array.isArray(good)) { const a = new Array(good.length); return a; } return good;
      case 9: if (good && typeof good === "object" && !Array.isArray(good)) return { ...good, [pick(["extra", "steps", "mode", "z".repeat(1000)])]: pick(numbers) }; return good;
      case 10: return { toJSON() { throw throwing(); } };
      default: return good;
    }
  };
  const target = () => ({ mode: pick(["pose", "position", "position+axis"]), position: [0.2, 0, 0.1], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] });
  const methods = [
    () => ["fk", [q]], () => ["jacobian", [q]], () => ["massMatrix", [q]], () => ["gravity", [q]],
    () => ["potentialEnergy", [q]], () => ["kineticEnergy", [q, q]], () => ["forwardDynamics", [q, q, q]],
    () => ["rne", [q, q, q, { tipWrench: { force: [0, 0, 1], moment: [0, 0, 0] }, steps: random() < 0.5 }]],
    () => ["ik", [target(), { maxRestarts: 2, solver: pick(["auto", "numeric", "closed"]), seed: q }]],
    () => ["fromJson", [arm.model()]], () => ["preset", ["littlera"]],
  ];
  // arm.trajectory is in web/pkg-extra (the `motion` feature): `make test-wasm`
  // runs this test on it too (LITTLERA_PKG=web/pkg-extra).
  if (typeof arm.trajectory === "function") methods.push(
    () => ["trajectory", [pick([
      { kind: "quintic", from: q, to: [0.4, 0.7, -0.8, 0.3, 0.1], duration: 1, samples: 11, fromVelocity: q },
      { kind: "lspb", from: q, to: [0.4, 0.7, -0.8, 0.3, 0.1], velocity: [1, 1, 1, 1, 1], acceleration: [2, 2, 2, 2, 2], samples: 11 },
      { kind: "spline", via: [q, [0.4, 0.7, -0.8, 0.3, 0.1], q], times: [0, 1, 2], samples: 11, stretch: true },
      { kind: "line", from: q, to: { position: [0.2, 0.05, 0.12] }, duration: 1, samples: 11 },
    ])]],
    () => ["trajectoryBreakdown", [arm.trajectory({ kind: "cubic", from: q, to: q, duration: 1, samples: 3 }), pick([0, 1, 2])]],
  );
  // arm.simulate and arm.statics likewise (the `simulate` feature): short runs.
  if (typeof arm.simulate === "function") methods.push(
    () => ["simulate", [pick([
      { controller: { kind: "pd-gravity", naturalFrequency: 10 }, reference: { q: [0.4, 0.7, -0.8, 0.3, 0.1] }, from: q, duration: 0.05 },
      { controller: { kind: "computed-torque", kp: [100, 100, 100, 100, 100] }, reference: { kind: "quintic", from: q, to: [0.4, 0.7, -0.8, 0.3, 0.1], duration: 0.05, samples: 6 }, duration: 0.05, controlRate: 1000, payload: { mass: 0.1, com: [0, 0, 0.01] } },
      { controller: { kind: "impedance", stiffness: [300, 300, 300] }, from: q, duration: 0.02, wall: { point: [0.2, 0, 0], normal: [-1, 0, 0], stiffness: 1e4 }, friction: { viscous: 0.01, coulomb: [0, 0, 0, 0, 0] } },
      { from: q, duration: 0.02, integrator: "rk45", rtol: 1e-6, stops: { naturalFrequency: 50 }, torqueLimit: 1 },
    ])]],
    () => ["statics", [q, { force: [0, 0, 1], moment: [0.1, 0, 0], frame: pick(["tool", "base"]) }]],
  );
  const finite = (v, depth = 0) => {
    if (typeof v === "number") return Number.isFinite(v);
    if (depth > 6 || v === null || typeof v !== "object") return true;
    return Object.values(v).every((x) => finite(x, depth + 1));
  };
  const sp = wasm.__stack_pointer.value;
  let before = null;
  const deadline = performance.now() + seconds * 1000;
  let calls = 0, errors = 0;
  for (; calls < cases; calls++) {
    if (performance.now() >= deadline) {
      t.diagnostic(`the time cap of ${seconds} s stopped the run after ${calls} of ${cases} calls`);
      break;
    }
    const [name, good] = pick(methods)();
    const args = good.map((a) => (random() < 0.3 ? mutated(a) : a));
    const place = `call ${calls} (LITTLERA_FUZZ_SEED=${seed}): ${name}`;
    let answer;
    try {
      answer = name === "fromJson" || name === "preset" ? Robot[name](...args) : arm[name](...args);
    } catch (e) {
      errors++;
      assert.ok(e instanceof Error && e.constructor === Error, `${place}: threw ${e?.constructor?.name}: ${e?.message ?? e}`);
      assert.ok(e.message.length < 2000, `${place}: a message of ${e.message.length} characters`);
      continue;
    }
    if (answer instanceof Robot) answer.free();
    else assert.ok(finite(answer), `${place}: answered a number that is not finite: ${JSON.stringify(answer)}`);
    if (calls % 100 === 0) {
      assert.deepEqual(reference(), want, `${place}: the reference answer changed`);
      assert.equal(wasm.__stack_pointer.value, sp, `${place}: the shadow stack moved`);
    }
    if (calls === 300) before = wasm.memory.buffer.byteLength;
  }
  const after = wasm.memory.buffer.byteLength;
  t.diagnostic(`${calls} calls, ${errors} Errors; memory ${before} -> ${after} bytes after the first 300`);
  assert.equal(wasm.__stack_pointer.value, sp);
  assert.deepEqual(reference(), want);
  // Robots made by fromJson and preset are freed; the memory may still settle a
  // little in the allocator, never grow with the calls.
  if (before !== null) assert.ok(after - before <= 256 * 1024, `memory grew by ${after - before} bytes`);
});
