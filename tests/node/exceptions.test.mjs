// JavaScript exceptions at the API's boundary (issue 11): arguments whose reading
// throws (revoked Proxies, throwing getters and traps, a toJSON that throws),
// callbacks into the same Robot, calls on a freed Robot, answers that would
// overflow, and echoed names. Each must give an Error naming the argument, the
// Robot must keep answering, and the module's memory and shadow stack must not
// move. Before the fix one such argument locked the Robot ("recursive use of an
// object detected ...") and a thousand or two killed the module.
//
//   node --test tests/node/exceptions.test.mjs     (LITTLERA_PKG=dir to test another build)

import { test } from "node:test";
import assert from "node:assert/strict";
import { load } from "./package.mjs";

const { Robot, wasm } = await load();
const stackPointer = () => wasm.__stack_pointer.value;
const memory = () => wasm.memory.buffer.byteLength;

const zeros = [0, 0, 0, 0, 0];
const q = [0.3, 0.6, -0.9, 0.4, 0.2];

/** Asserts `arm` (LittleRA) still gives the right tool position at q = 0. */
function assertStillWorks(arm) {
  const tool = arm.fk(zeros).tool;
  assert.ok(Math.abs(tool[3] - 0.29) < 1e-12 && Math.abs(tool[11] - 0.07) < 1e-12, `tool ${tool}`);
}

/** A Proxy revoked at once: every operation on it throws, even Array.isArray. */
function revoked(target = []) {
  const { proxy, revoke } = Proxy.revocable(target, {});
  revoke();
  return proxy;
}

/** An array of five zeros whose entry `k` has a getter that throws `thrown()`. */
function throwingEntry(k, thrown = () => new Error("boom")) {
  const a = [0, 0, 0, 0, 0];
  Object.defineProperty(a, k, { get() { throw thrown(); } });
  return a;
}

/** An object whose getter `key` throws. */
function throwingField(key, thrown = () => new Error("boom")) {
  return Object.defineProperty({}, key, { enumerable: true, get() { throw thrown(); } });
}

const revokedMessage = "TypeError: Cannot perform 'IsArray' on a proxy that has been revoked";

test("every argument whose reading throws is an Error naming it", () => {
  const arm = Robot.preset("littlera");
  const sp = stackPointer();
  const target = { mode: "position", position: [0.2, 0, 0.1] };
  const deep = () => deep();
  const cases = [
    [() => arm.fk(revoked()), `q: could not be read (${revokedMessage})`],
    [() => arm.jacobian(throwingEntry(2)), "q[2]: could not be read (its getter threw Error: boom)"],
    [() => arm.rne(zeros, throwingEntry(0), zeros), "qd[0]: could not be read (its getter threw Error: boom)"],
    [() => arm.rne(zeros, zeros, revoked()), `qdd: could not be read (${revokedMessage})`],
    [() => arm.massMatrix(new Proxy([], { get(t, k) { if (k === "length") throw new Error("no length"); return t[k]; } })),
      "q: its length could not be read (Error: no length)"],
    [() => arm.rne(zeros, zeros, zeros, revoked({})), `options: could not be read (${revokedMessage})`],
    [() => arm.rne(zeros, zeros, zeros, throwingField("steps")), "options.steps: could not be read (its getter threw Error: boom)"],
    [() => arm.rne(zeros, zeros, zeros, { tipWrench: throwingField("force") }),
      "options.tipWrench.force: could not be read (its getter threw Error: boom)"],
    [() => arm.rne(zeros, zeros, zeros, new Proxy({}, { ownKeys() { throw new Error("no keys"); } })),
      "options: its fields could not be read (Error: no keys)"],
    [() => arm.ik(revoked({})), `target: could not be read (${revokedMessage})`],
    [() => arm.ik(throwingField("mode")), "target.mode: could not be read (its getter threw Error: boom)"],
    [() => arm.ik({ mode: "position", position: revoked() }), `target.position: could not be read (${revokedMessage})`],
    [() => arm.ik(target, { seed: throwingEntry(4) }), "options.seed[4]: could not be read (its getter threw Error: boom)"],
    [() => arm.gravity(throwingEntry(1, () => "a string")), 'q[1]: could not be read (its getter threw "a string")'],
    [() => arm.gravity(throwingEntry(1, () => 42)), "q[1]: could not be read (its getter threw a thrown the number 42)"],
    [() => arm.gravity(throwingEntry(1, () => undefined)), "q[1]: could not be read (its getter threw a thrown undefined)"],
    [() => arm.gravity(throwingEntry(1, () => revoked({}))),
      "q[1]: could not be read (its getter threw a thrown an object that cannot be read (a revoked Proxy?))"],
    // What is thrown has a message whose getter throws too.
    [() => arm.gravity(throwingEntry(1, () => throwingField("message"))),
      "q[1]: could not be read (its getter threw a thrown an object)"],
    // A getter that runs out of stack: its RangeError is caught like any other.
    [() => arm.potentialEnergy(Object.defineProperty([0, 0, 0, 0, 0], 3, { get: deep })),
      "q[3]: could not be read (its getter threw RangeError: Maximum call stack size exceeded)"],
    [() => arm.kineticEnergy(zeros, revoked(new Float64Array(5))), `qd: could not be read (${revokedMessage})`],
    [() => Robot.fromJson({ toJSON() { throw new Error("no JSON"); } }),
      "text: this object cannot be written as JSON (Error: no JSON)"],
    [() => Robot.fromJson(revoked({})),
      "text: this object cannot be written as JSON (TypeError: Cannot perform 'get' on a proxy that has been revoked)"],
    [() => Robot.preset(revoked({})), "name: expected a string, got an object that cannot be read (a revoked Proxy?)"],
  ];
  for (const [call, message] of cases) {
    assert.throws(call, (e) => {
      assert.ok(e instanceof Error, `not an Error: ${e}`);
      assert.equal(e.message, message);
      return true;
    });
    assertStillWorks(arm);
    assert.equal(stackPointer(), sp, `the shadow stack moved after: ${message}`);
  }
  arm.free();
});

test("after 100,000 calls with throwing arguments the Robot answers right and the memory is flat", (t) => {
  const arm = Robot.preset("littlera");
  const good = arm.rne(q, q, q).tau;
  const throwing = [revoked(), throwingEntry(3), revoked({}), throwingField("steps")];
  const calls = [
    (x) => arm.fk(x),
    (x) => arm.rne(q, x, q),
    (x) => arm.rne(q, q, q, x),
    (x) => arm.ik(x),
    (x) => arm.ik({ mode: "position", position: [0.2, 0, 0.1] }, x),
    (x) => arm.forwardDynamics(q, q, x),
    (x) => Robot.fromJson(x),
  ];
  const round = (n) => {
    let errors = 0;
    for (let i = 0; i < n; i++) {
      try {
        calls[i % calls.length](throwing[(i / calls.length | 0) % throwing.length]);
      } catch (e) {
        assert.ok(e instanceof Error && !(e instanceof RangeError), String(e));
        errors++;
      }
    }
    return errors;
  };
  round(1000); // warm up: the first calls size the heap
  const [sp, before] = [stackPointer(), memory()];
  const start = performance.now();
  const errors = round(100_000);
  const seconds = (performance.now() - start) / 1000;
  const after = memory();
  t.diagnostic(`memory.buffer.byteLength ${before} -> ${after} bytes over 100,000 throwing calls (${errors} Errors, ${seconds.toFixed(2)} s)`);
  assert.equal(errors, 100_000);
  assert.equal(after, before, "the module's memory grew");
  assert.equal(stackPointer(), sp, "the shadow stack moved");
  assert.deepEqual(arm.rne(q, q, q).tau, good);
  assertStillWorks(arm);
  arm.free(); // and it can be freed
});

test("a getter may call back into the same Robot", () => {
  const arm = Robot.preset("littlera");
  let inner = null;
  const a = [0, 0, 0, 0, 0];
  Object.defineProperty(a, 0, { get() { inner = arm.rne(q, q, q).tau; return 0; } });
  assert.deepEqual(arm.fk(a), arm.fk(zeros));
  assert.deepEqual(inner, arm.rne(q, q, q).tau);
  // ... even to free it: the call in progress finishes, and later calls throw.
  const freeing = [0, 0, 0, 0, 0];
  Object.defineProperty(freeing, 0, { get() { arm.free(); return 0; } });
  const sp = stackPointer();
  assert.throws(() => arm.fk(freeing), /^Error: q\[0\]: could not be read \(its getter threw Error: attempted to take ownership/);
  assert.throws(() => arm.fk(zeros), /null pointer passed to rust/);
  assert.equal(stackPointer(), sp);
});

test("calls on a freed Robot throw, and the module lives on", (t) => {
  const arm = Robot.preset("littlera");
  arm.free();
  const sp = stackPointer();
  // wasm-bindgen's glue throws this one through the module's frames; before the
  // guard each left 16 bytes of the shadow stack behind, and some 3,500 killed
  // the module ("unreachable" for every Robot).
  for (let i = 0; i < 100_000; i++) {
    assert.throws(() => arm.fk(zeros), /null pointer passed to rust/);
  }
  assert.equal(stackPointer(), sp);
  const fresh = Robot.preset("littlera");
  assertStillWorks(fresh);
  fresh.free();
  t.diagnostic("100,000 calls on a freed Robot: the stack pointer did not move");
});

test("a long name is echoed cut short", () => {
  const name = "r2d2".repeat(250_000);
  assert.throws(() => Robot.preset(name), (e) => {
    assert.equal(e.message, `preset: unknown preset "${"r2d2".repeat(10)}"... (1000000 characters) (known: littlera, puma560, stanford, ur5e, panda, planar2r, craig2r, so101)`);
    return true;
  });
  const arm = Robot.preset("littlera");
  assert.throws(() => arm.ik({ mode: "x".repeat(100_000), position: [0, 0, 0] }), (e) => e.message.length < 200);
  assert.throws(() => arm.ik({ mode: "position", position: [0, 0, 0] }, { solver: "y".repeat(100_000) }), (e) => e.message.length < 200);
  assert.throws(() => arm.rne(zeros, zeros, zeros, { ["z".repeat(100_000)]: 1 }), (e) => e.message.length < 200);
  arm.free();
});

test("arguments out of their physical range are Errors, so answers are never NaN or Infinity", () => {
  const arm = Robot.preset("littlera");
  const big = (x) => [x, 0, 0, 0, 0];
  const cases = [
    // Issue 11: qd >= 1e155 overflowed rne, kineticEnergy and forwardDynamics.
    [() => arm.rne(q, big(1e155), q), "qd[0]: 1e+155 is out of range (at most 1e6 in size, rad/s or m/s)"],
    [() => arm.kineticEnergy(q, big(-1e155)), "qd[0]: -1e+155 is out of range (at most 1e6 in size, rad/s or m/s)"],
    [() => arm.forwardDynamics(q, big(1e155), q), "qd[0]: 1e+155 is out of range (at most 1e6 in size, rad/s or m/s)"],
    [() => arm.rne(q, q, big(1e308)), "qdd[0]: 1e+308 is out of range (at most 1e12 in size, rad/s^2 or m/s^2)"],
    [() => arm.forwardDynamics(q, q, big(1e300)), "tau[0]: 1e+300 is out of range (at most 1e12 in size, N m or N)"],
    [() => arm.fk(big(1e300)), "q[0]: 1e+300 is out of range (at most 1e6 in size, rad or m)"],
    [() => arm.rne(q, q, q, { tipWrench: { force: [0, 1e300, 0] } }),
      "options.tipWrench.force[1]: 1e+300 is out of range (at most 1e12 in size, N)"],
    [() => arm.ik({ mode: "position", position: [1e300, 0, 0] }),
      "target.position[0]: 1e+300 is out of range (at most 1e6 in size, m)"],
    [() => arm.ik({ mode: "position", position: [0.2, 0, 0], positionWeight: 1e300 }),
      "target.positionWeight: must be from 1e-6 to 1e6 (got 1e+300)"],
  ];
  for (const [call, message] of cases) {
    assert.throws(call, (e) => e instanceof Error && e.message === message, message);
  }
  // At the edges of the ranges, the answers are finite.
  const edge = [1e6, -1e6, 1e6, -1e6, 1e6];
  const finite = (v) => [v].flat(Infinity).every(Number.isFinite);
  assert.ok(finite(arm.rne(edge, edge, edge.map((x) => x * 1e6), { steps: false }).tau));
  assert.ok(finite(arm.kineticEnergy(edge, edge)));
  assert.ok(finite(arm.forwardDynamics(edge, edge, edge.map((x) => x * 1e6))));
  arm.free();
});

test("an extreme model either is refused or answers finite numbers or an Error naming the overflow", () => {
  const model = Robot.preset("littlera").model();
  model.links.forEach((l) => { l.mass = 1e300; });
  let arm;
  try {
    arm = Robot.fromJson(model);
  } catch (e) {
    assert.ok(e instanceof Error && e.message.includes("mass"), e.message);
    return; // the loader bounds masses (issue 11's model half)
  }
  const overflow = /: the answer overflows \(.+ would be (Infinity|-Infinity|NaN)\): the arguments are too large for this arm$/;
  for (const call of [
    () => arm.rne(q, q, q).tau,
    () => arm.kineticEnergy(q, [1e6, 1e6, 1e6, 1e6, 1e6]),
    () => arm.massMatrix(q),
    () => arm.gravity(q),
  ]) {
    try {
      const answer = call();
      assert.ok([answer].flat(Infinity).every(Number.isFinite), `not finite: ${answer}`);
    } catch (e) {
      assert.match(e.message, overflow);
    }
  }
  assertStillWorks(Robot.preset("littlera"));
});
