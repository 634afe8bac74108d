// The built package (web/pkg, from `make build`) in Node: one call of each method
// of the JavaScript API, each checked against a value it must have.
//
//   node --test tests/node/smoke.test.mjs          (LITTLERA_PKG=dir to test another build,
//                                             LITTLERA_PKG_EXTRA=dir another web/pkg-extra)
//
// The module is loaded as a page or a Worker would load it, from its bytes:
// `await init({ module_or_path: bytes })`. Nothing here needs a DOM.

import { test } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import { fileURLToPath, pathToFileURL } from "node:url";
import path from "node:path";
import { Worker } from "node:worker_threads";

const here = path.dirname(fileURLToPath(import.meta.url));
const pkg = path.resolve(process.env.LITTLERA_PKG ?? path.join(here, "../../web/pkg"));
const { default: init, Robot, StateRules } = await import(pathToFileURL(path.join(pkg, "littlera.js")).href);
await init({ module_or_path: await readFile(path.join(pkg, "littlera_bg.wasm")) });

/** Asserts two numbers agree to `tol`. */
function close(a, b, tol, what) {
  assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b} (tol ${tol})`);
}

/** Asserts two arrays of numbers agree entry by entry. */
function allClose(a, b, tol, what) {
  assert.equal(a.length, b.length, `${what}: lengths`);
  a.forEach((x, k) => close(x, b[k], tol, `${what}[${k}]`));
}

const zeros = [0, 0, 0, 0, 0];
const q = [0.3, 0.6, -0.9, 0.4, 0.2];
const qd = [0.5, -0.4, 0.8, -1.0, 0.7];
const qdd = [-0.6, 0.9, 0.3, 0.5, -0.8];
const arm = Robot.preset("littlera");

test("presets and the arm's description", () => {
  assert.deepEqual(Robot.presets(), ["littlera", "puma560", "stanford", "ur5e", "panda", "planar2r", "craig2r", "so101"]);
  // The core's model ranges, which the page's D-H grid checks a cell against
  // (src/model/validate.rs); a length of 1 km is the most a model takes.
  assert.deepEqual(StateRules.constants().modelLimits, { length: 1e3, angle: 1e3, mass: 1e6, minMass: 1e-6, inertia: 1e9, gravity: 1e3, drive: 1e9 });
  assert.throws(() => Robot.fromJson(JSON.stringify({ ...JSON.parse(arm.toJson()), joints: JSON.parse(arm.toJson()).joints.map((j, k) => (k === 1 ? { ...j, a: 1001 } : j)) })), /joints\[1\]\.a/);
  assert.equal(arm.name, "littlera");
  assert.equal(arm.dof, 5);
  const limits = arm.limits();
  assert.equal(limits.length, 5);
  limits.forEach(([lo, hi]) => assert.ok(lo < hi));
});

test("the model round-trips through JSON and as an object", () => {
  const model = arm.model();
  assert.deepEqual(model, JSON.parse(arm.toJson()));
  assert.equal(model.joints.length, 5);
  assert.equal(model.convention, "modified");
  assert.equal(Robot.fromJson(arm.toJson()).toJson(), arm.toJson());
  assert.equal(Robot.fromJson(model).toJson(), arm.toJson());
  // The limits are the model's.
  assert.deepEqual(arm.limits(), model.joints.map((j) => [j.lower, j.upper]));
});

test("fk: LittleRA's tool at q = 0 is at (0.290, 0, 0.070) m", () => {
  const fk = arm.fk(zeros);
  assert.equal(fk.frames.length, 5);
  assert.equal(fk.links.length, 5);
  fk.frames.forEach((t) => assert.equal(t.length, 16));
  allClose([fk.tool[3], fk.tool[7], fk.tool[11]], [0.29, 0, 0.07], 1e-12, "tool");
  assert.deepEqual(fk.tool.slice(12), [0, 0, 0, 1]);
  // ^0T_1 is the first link's transform; ^0T_2 = ^0T_1 ^1T_2.
  allClose(fk.frames[0], fk.links[0], 1e-15, "frames[0]");
  const mul = (a, b) => a.map((_, k) => [0, 1, 2, 3].reduce((s, m) => s + a[4 * (k >> 2) + m] * b[4 * m + (k & 3)], 0));
  allClose(fk.frames[1], mul(fk.frames[0], fk.links[1]), 1e-15, "frames[1]");
});

test("jacobian: its linear rows are the tool's velocity (finite differences)", () => {
  const J = arm.jacobian(q);
  assert.equal(J.length, 6);
  J.forEach((row) => assert.equal(row.length, 5));
  const h = 1e-6;
  for (let j = 0; j < 5; j++) {
    const plus = q.slice(), minus = q.slice();
    plus[j] += h;
    minus[j] -= h;
    const tp = arm.fk(plus).tool, tm = arm.fk(minus).tool;
    [3, 7, 11].forEach((e, r) => close(J[r][j], (tp[e] - tm[e]) / (2 * h), 1e-8, `J[${r}][${j}]`));
  }
});

test("rne: tau = M qdd + C qd + g, and every step's terms add up", () => {
  const r = arm.rne(q, qd, qdd);
  assert.equal(r.tau.length, 5);
  assert.equal(r.links.length, 5);
  assert.equal(r.steps.length, 55); // 8 per link outward, 3 per link inward
  // At rest, the torques are the gravity torques.
  allClose(arm.rne(q, zeros, zeros).tau, arm.gravity(q), 1e-12, "tau at rest");
  // tau(q, 0, qdd) = M qdd + g.
  const M = arm.massMatrix(q);
  const g = arm.gravity(q);
  const Mqdd = M.map((row, i) => row.reduce((s, m, j) => s + m * qdd[j], g[i]));
  allClose(arm.rne(q, zeros, qdd).tau, Mqdd, 1e-12, "M qdd + g");
  for (const step of r.steps) {
    step.value.forEach((v, c) => {
      const sum = step.terms.reduce((s, t) => s + t.value[c], 0);
      close(sum, v, 1e-12 * Math.max(1, Math.abs(v)), `${step.equation}`);
    });
  }
  const first = r.steps[0];
  assert.equal(first.pass, "outward");
  assert.equal(first.quantity, "omega");
  assert.equal(first.equation, "¹ω₁ = ¹₀R ⁰ω₀ + θ̇₁ ¹Ẑ₁");
  assert.equal(first.source, "Craig (6.45)");
  const last = r.steps.at(-1);
  assert.equal(last.quantity, "tau");
  assert.equal(last.link, 1);
  assert.deepEqual(last.value, [r.tau[0]]);
  // Without steps: the same torques.
  const fast = arm.rne(q, qd, qdd, { steps: false });
  assert.equal(fast.steps, undefined);
  assert.deepEqual(fast.tau, r.tau);
});

test("rne with a tip wrench: the joints add J^T times the wrench", () => {
  // A force and moment the tool exerts on its environment, in the tool frame.
  const force = [1.5, -2, 3], moment = [0.2, 0.1, -0.3];
  const tau0 = arm.rne(q, zeros, zeros).tau;
  const tau1 = arm.rne(q, zeros, zeros, { tipWrench: { force, moment } }).tau;
  // The wrench in the base frame: R f, R n (R = the tool's rotation).
  const t = arm.fk(q).tool;
  const R = (v) => [0, 1, 2].map((r) => t[4 * r] * v[0] + t[4 * r + 1] * v[1] + t[4 * r + 2] * v[2]);
  const w = [...R(force), ...R(moment)];
  const J = arm.jacobian(q);
  const JTw = [0, 1, 2, 3, 4].map((j) => J.reduce((s, row, r) => s + row[j] * w[r], 0));
  allClose(tau1.map((x, i) => x - tau0[i]), JTw, 1e-12, "J^T w");
});

test("massMatrix is symmetric positive definite; kinetic energy is qd' M qd / 2", () => {
  const M = arm.massMatrix(q);
  assert.equal(M.length, 5);
  M.forEach((row, i) => {
    assert.ok(row[i] > 0);
    row.forEach((m, j) => close(m, M[j][i], 1e-15, `M[${i}][${j}]`));
  });
  const T = 0.5 * qd.reduce((s, a, i) => s + a * M[i].reduce((t, m, j) => t + m * qd[j], 0), 0);
  close(arm.kineticEnergy(q, qd), T, 1e-12, "kinetic energy");
});

test("gravity is the slope of the potential energy", () => {
  const g = arm.gravity(q);
  const h = 1e-6;
  for (let j = 0; j < 5; j++) {
    const plus = q.slice(), minus = q.slice();
    plus[j] += h;
    minus[j] -= h;
    const slope = (arm.potentialEnergy(plus) - arm.potentialEnergy(minus)) / (2 * h);
    close(g[j], slope, 1e-8, `g[${j}]`);
  }
  // The shoulder holds the arm up when it is raised.
  assert.ok(arm.gravity([0, 0.5, 0, 0, 0])[1] > 0.1);
});

test("forwardDynamics undoes rne", () => {
  const tau = arm.rne(q, qd, qdd).tau;
  allClose(arm.forwardDynamics(q, qd, tau), qdd, 1e-9, "qdd");
});

test("ik: a target made from a pose is reached, and the tool is on it", () => {
  const t = arm.fk(q).tool;
  const target = {
    mode: "position+axis",
    position: [t[3], t[7], t[11]],
    rotation: [t[0], t[1], t[2], t[4], t[5], t[6], t[8], t[9], t[10]],
  };
  const a = arm.ik(target, { all: true });
  assert.equal(a.status, "reached");
  assert.equal(a.solver, "closed");
  assert.ok(a.positionError < 1e-9);
  assert.ok(a.solutions.length >= 1);
  const reached = arm.fk(a.q).tool;
  allClose([reached[3], reached[7], reached[11]], target.position, 1e-9, "tool");
  // The approach (the tool's z axis, column 3) is the target's.
  allClose([reached[2], reached[6], reached[10]], [t[2], t[6], t[10]], 1e-9, "approach");
});

test("bad input throws an Error naming the argument, and the arm keeps working", () => {
  const cases = [
    [() => arm.fk([1, 2, 3]), "q: 3 entries but littlera has 5 joints"],
    [() => arm.rne(zeros, [0, 0, NaN, 0, 0], zeros), "qd[2]: not a finite number (NaN)"],
    [() => arm.gravity("q"), 'q: expected an array of numbers, got the text "q"'],
    [() => arm.massMatrix([0, 0, "1", 0, 0]), 'q[2]: expected a number, got the text "1"'],
    [() => Robot.preset("kuka"), 'preset: unknown preset "kuka" (known: littlera, puma560, stanford, ur5e, panda, planar2r, craig2r, so101)'],
    [() => Robot.fromJson("{"), "malformed JSON: EOF while parsing an object at line 1 column 1"],
    [() => arm.rne(zeros, zeros, zeros, { tipwrench: {} }), "options.tipwrench: unknown option (expected one of tipWrench, steps)"],
    [() => arm.ik({ mode: "pose", position: [0, 0, 0] }), 'target.rotation: missing (9 numbers, row-major, or rpy: [roll, pitch, yaw]; needed for mode "pose")'],
    [() => arm.ik({ mode: "position", position: [0.2, 0, 0.1] }, { seed: [0] }), "options.seed: 1 entries but littlera has 5 joints"],
  ];
  for (const [call, message] of cases) {
    assert.throws(call, (e) => e instanceof Error && e.message === message, message);
    // The same arm still answers.
    const tool = arm.fk(zeros).tool;
    close(tool[3], 0.29, 1e-12, "tool x after an error");
  }
});

// The URDF importer is in the lazily loaded package web/pkg-extra, loaded only to import a URDF.
const urdfPkg = path.resolve(process.env.LITTLERA_PKG_EXTRA ?? path.join(here, "../../web/pkg-extra"));
const urdfModule = await import(pathToFileURL(path.join(urdfPkg, "littlera.js")).href);
await urdfModule.default({ module_or_path: await readFile(path.join(urdfPkg, "littlera_bg.wasm")) });

test("a URDF as a Robot (web/pkg-extra), its meshes as triangles", async () => {
  // The default package leaves the importer out; web/pkg-extra has it.
  assert.equal(typeof Robot.fromUrdf, urdfPkg === pkg ? "function" : "undefined");
  const UrdfRobot = urdfModule.Robot;
  const dir = path.join(here, "../fixtures/urdf/so101");
  const text = await readFile(path.join(dir, "so101_new_calib.urdf"), "utf8");
  const imported = UrdfRobot.fromUrdf(text, { tip: "gripper_link", tool: "gripper_frame_link", name: "so101" });
  // The so101 preset is this import (written natively: the last bits of the
  // engine's sin and cos may differ).
  const got = imported.robot.model(), want = Robot.preset("so101").model();
  got.joints.forEach((j, i) => ["alpha", "a", "theta", "d"].forEach((k) => close(j[k], want.joints[i][k], 1e-12, `joints[${i}].${k}`)));
  assert.equal(imported.robot.dof, 5);
  assert.equal(imported.explain.length, 5);
  assert.equal(UrdfRobot.urdfLinks(text)[0].name, "base_link");
  // The model moves to the page's own package through its JSON.
  assert.equal(Robot.fromJson(imported.robot.toJson()).dof, 5);
  const mesh = imported.meshes[0];
  assert.equal(mesh.kind, "mesh");
  const bytes = await readFile(path.join(dir, mesh.url));
  const t = UrdfRobot.meshTriangles(bytes, { url: mesh.url, scale: mesh.scale, maxTriangles: 500 });
  assert.ok(t.positions instanceof Float32Array && t.indices instanceof Uint32Array);
  assert.ok(t.triangles <= 500 && t.indices.length === 3 * t.triangles);
  assert.equal(UrdfRobot.shapeTriangles({ kind: "box", size: [1, 1, 1] }).triangles, 12);
  assert.throws(() => UrdfRobot.fromUrdf("<robot>"), (e) => e instanceof Error && e.message.startsWith("URDF line 1: malformed XML"));
});

test("Float64Array joint values work like arrays", () => {
  assert.deepEqual(arm.fk(new Float64Array(q)), arm.fk(q));
});

test("the module touches no DOM: it loads and answers in a worker thread", async () => {
  // A worker loads the module from its bytes, as a Web Worker would, with traps
  // on the browser's globals: loading and calling the API must touch none.
  const code = `
    const { parentPort, workerData } = require("node:worker_threads");
    const fs = require("node:fs");
    const touched = [];
    for (const name of ["window", "document", "navigator", "location", "HTMLCanvasElement"]) {
      Object.defineProperty(globalThis, name, { configurable: true, get() { touched.push(name); } });
    }
    import(workerData.js).then(async ({ default: init, Robot }) => {
      await init({ module_or_path: fs.readFileSync(workerData.wasm) });
      const arm = Robot.preset("littlera");
      const tool = arm.fk([0, 0, 0, 0, 0]).tool;
      arm.rne([0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]);
      parentPort.postMessage({ tool, touched });
    });`;
  const worker = new Worker(code, {
    eval: true,
    workerData: {
      js: pathToFileURL(path.join(pkg, "littlera.js")).href,
      wasm: path.join(pkg, "littlera_bg.wasm"),
    },
  });
  const { tool, touched } = await new Promise((resolve, reject) => {
    worker.once("message", resolve);
    worker.once("error", reject);
  });
  await worker.terminate();
  assert.deepEqual(touched, []);
  allClose([tool[3], tool[7], tool[11]], [0.29, 0, 0.07], 1e-12, "tool in the worker");
});
