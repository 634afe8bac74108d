// The guard of src/api/guard.rs on every class of the package (issue 11): an
// exception that flies through the module's frames (wasm-bindgen's own "null
// pointer passed to rust" for a freed object, a RangeError when the JS stack runs
// out inside the module) must leave the wasm shadow stack where it was, so the
// module keeps working. The guard wraps `Robot` and, in a package with the
// `check` feature (web/pkg-extra), `Exercise` when the module starts; `Viewer`
// needs a canvas and a GPU, so the page's browser test covers it (tests/browser/page).
// Without the guard each such exception leaves some bytes of the stack behind,
// and a few thousand kill the module.
//
//   LITTLERA_PKG=web/pkg-extra node --test tests/node/guard.test.mjs

import { test } from "node:test";
import assert from "node:assert/strict";
import { load, pkg } from "./package.mjs";

const { Robot, wasm, api } = await load();
const stackPointer = () => wasm.__stack_pointer.value;

const description = {
  title: "The wrist",
  arm: "littlera",
  items: [{ quantity: { kind: "link-transform", joint: 4 }, symbolic: true }],
};

/** Recurses to the stack limit, calling `call` at every depth on the way back; how many threw. */
function nearTheLimit(call) {
  let thrown = 0;
  const deep = () => {
    try {
      deep();
    } catch {
      // the limit
    }
    try {
      call();
    } catch {
      thrown += 1;
    }
  };
  deep();
  return thrown;
}

const hasExercise = typeof api.Exercise === "function";

test("calls on a freed Exercise throw, and the shadow stack stays where it was", { skip: !hasExercise && `no Exercise in ${pkg}` }, (t) => {
  const { Exercise } = api;
  const ex = Exercise.fromJson(description);
  const link = ex.link();
  ex.free();
  const sp = stackPointer();
  for (let i = 0; i < 20_000; i++) {
    assert.throws(() => ex.link(), /null pointer passed to rust/);
    assert.throws(() => ex.itemTitle(0), /null pointer passed to rust/);
    assert.throws(() => ex.itemCount, /null pointer passed to rust/);
  }
  assert.equal(stackPointer(), sp, "the shadow stack moved");
  // The module lives on: a new Exercise from the same link, and a Robot.
  const again = Exercise.fromLink(link);
  assert.equal(again.title, "The wrist");
  assert.equal(again.itemCount, 1);
  const arm = again.robot();
  assert.ok(Math.abs(arm.fk([0, 0, 0, 0, 0]).tool[3] - 0.29) < 1e-12);
  t.diagnostic("60,000 calls on a freed Exercise: the stack pointer did not move");
  again.free();
  arm.free();
});

test("an Exercise called with the JS stack nearly spent keeps answering", { skip: !hasExercise && `no Exercise in ${pkg}` }, () => {
  const { Exercise } = api;
  const ex = Exercise.fromJson(description);
  const title = ex.itemTitle(0);
  const sp = stackPointer();
  for (let run = 0; run < 20; run++) {
    nearTheLimit(() => ex.itemTitle(0));
    nearTheLimit(() => ex.link());
  }
  assert.equal(stackPointer(), sp, "the shadow stack moved");
  assert.equal(ex.itemTitle(0), title);
  assert.equal(Exercise.fromJson(description).itemTitle(0), title);
  // Not freed: a call the stack's end abandoned inside the module leaves
  // wasm-bindgen's shared borrow of `ex` counted, so free() would say "attempted
  // to take ownership of Rust value while it was borrowed" (src/api/guard.rs).
});

test("the Robot's guard is there in this package too", () => {
  const arm = Robot.preset("littlera");
  arm.free();
  const sp = stackPointer();
  for (let i = 0; i < 20_000; i++) assert.throws(() => arm.fk([0, 0, 0, 0, 0]), /null pointer passed to rust/);
  assert.equal(stackPointer(), sp);
  const fresh = Robot.preset("littlera");
  assert.equal(fresh.dof, 5);
  fresh.free();
});
