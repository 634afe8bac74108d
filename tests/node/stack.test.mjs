// Calls made with the JS stack nearly spent (issue 11): a recursion down to the
// stack limit calls the API at every depth on its way back, so that some calls
// run out of stack inside the module. The guard (src/api/guard.rs) must rewind
// the wasm shadow stack after each, and the Robot must keep answering. Before
// the guard, the first such call locked the Robot ("recursive use of an object
// detected ...") and some 200 runs killed the module.
//
//   node --test tests/node/stack.test.mjs
//
// A separate file, so a process of its own: what remains possible (see the
// guard's docs) cannot reach the other tests.

import { test } from "node:test";
import assert from "node:assert/strict";
import { load } from "./package.mjs";

const { Robot, wasm } = await load();
const q = [0.3, 0.6, -0.9, 0.4, 0.2];

/** Recurses to the stack limit, calling `call` at every depth on the way back;
 *  returns how many calls threw, by kind. */
function nearTheLimit(call) {
  const thrown = new Map();
  const deep = () => {
    try {
      deep();
    } catch {
      // the limit
    }
    try {
      call();
    } catch (e) {
      const kind = `${e.constructor.name}: ${e.message}`;
      thrown.set(kind, (thrown.get(kind) ?? 0) + 1);
    }
  };
  deep();
  return thrown;
}

for (const [name, call, check] of [
  ["fk", (arm) => arm.fk(q).tool, (arm, want) => assert.deepEqual(arm.fk(q).tool, want)],
  ["rne", (arm) => arm.rne(q, q, q).tau, (arm, want) => assert.deepEqual(arm.rne(q, q, q).tau, want)],
]) {
  test(`${name} called at every depth near the JS stack limit`, (t) => {
    const arm = Robot.preset("littlera");
    const want = call(arm);
    const sp = wasm.__stack_pointer.value;
    const kinds = new Map();
    for (let run = 0; run < 10; run++) {
      for (const [kind, n] of nearTheLimit(() => call(arm))) kinds.set(kind, (kinds.get(kind) ?? 0) + n);
      assert.equal(wasm.__stack_pointer.value, sp, `run ${run}: the shadow stack moved`);
      check(arm, want);
    }
    t.diagnostic(`10 runs to the stack limit: ${[...kinds].map(([k, n]) => `${n} x ${k}`).join("; ")}`);
    // Only the stack running out, or an Error of ours saying so.
    for (const kind of kinds.keys()) {
      assert.match(kind, /^RangeError: Maximum call stack size exceeded$|^Error: .*Maximum call stack size exceeded/);
    }
    // What remains (src/api/guard.rs): a call the stack abandoned inside the
    // module leaves wasm-bindgen's borrow of the Robot counted, so free() may
    // report it; the Robot answered above all the same.
    try {
      arm.free();
    } catch (e) {
      assert.match(e.message, /attempted to take ownership of Rust value while it was borrowed/);
    }
    const fresh = Robot.preset("littlera");
    check(fresh, want);
    fresh.free();
  });
}
