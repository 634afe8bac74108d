// Inverse kinematics: a target pose (position, roll-pitch-yaw), the mode and
// the solver; the answer in plain words with how many branches the solver
// found and how many fit the joint limits; every solution, each clickable to
// apply. The target goes into the state (and the link), and the 3D view marks it.

import { registerPanel } from "./index.js";
import { esc, fieldText, fmt, jointUnit, parseNumber } from "../format.js";

const KEYS = ["x", "y", "z", "roll", "pitch", "yaw"];
const MODES = ["position+axis", "pose", "position"];

/** The target's six SI numbers: position (m), roll, pitch, yaw (rad). */
const sixOf = (goal) => [...goal.position, ...goal.rpy];

/** What the last solve said, in the reader's language. */
function statusOf(local, ctx) {
  const { t, u } = ctx;
  if (local.error) return { text: local.error, kind: "bad" };
  const r = local.result;
  if (!r) return { text: "", kind: "" };
  const mode = local.mode;
  const off = t("ik.off", {
    position: `${fmt(u.len(r.positionError), u.si ? 5 : 1)} ${u.length}`,
    orientation: mode === "position" ? null : `${fmt(u.ang(r.orientationError), u.si ? 4 : 1)}${u.si ? " rad" : "°"}`,
  });
  const how = r.solver === "closed" ? t("ik.closed") : t("ik.numeric", { n: r.iterations });
  const name = ctx.robot.name;
  if (r.status === "reached") return { text: t("ik.reached", { how, n: local.solutions.length }), kind: "good", status: r.status };
  if (r.status === "nearest") return { text: t("ik.nearest", { name, off }), kind: "warn", status: r.status };
  return { text: t("ik.failed", { how, off }), kind: "bad", status: r.status };
}

export default registerPanel({
  name: "ik",

  build(root, ctx) {
    const { t, u, local } = ctx;
    const field = (k, unit) => `<label><span>${esc(t(`ik.${k}`))} (${esc(unit)})</span>
      <input type="text" inputmode="decimal" data-ik="${k}" size="7" aria-label="${esc(t(`ik.target.${k}`, { unit }))}"></label>`;
    const ang = u.si ? "rad" : "°";
    const modes = MODES.map((m) => `<option value="${m}">${esc(t(`ik.mode.${m}`))}</option>`).join("");
    const solvers = ["auto", "closed", "numeric"].map((s) => `<option value="${s}">${esc(t(`ik.solver.${s}`))}</option>`).join("");
    root.innerHTML = `<div class="ik-form">
        <fieldset><legend>${esc(t("ik.position"))}</legend>${field("x", u.length)}${field("y", u.length)}${field("z", u.length)}</fieldset>
        <fieldset><legend>${esc(t("ik.orientation"))}</legend>${field("roll", ang)}${field("pitch", ang)}${field("yaw", ang)}</fieldset>
      </div>
      <div class="row">
        <label><span>${esc(t("ik.mode"))}</span> <select data-action="ik-mode">${modes}</select></label>
        <label><span>${esc(t("ik.solver"))}</span> <select data-action="ik-solver">${solvers}</select></label>
        <button type="button" data-action="ik-from-tool">${esc(t("ik.fromTool"))}</button>
        <button type="button" data-action="ik-solve">${esc(t("ik.solve"))}</button>
      </div>
      <p class="status" data-part="ik-status" role="status" aria-live="polite"></p>
      <p class="hint" data-part="ik-branches"></p>
      <ol class="solutions" data-part="ik-solutions" aria-label="${esc(t("ik.solutions"))}"></ol>`;
    local.mode ||= ctx.state.target?.mode || "position+axis";
    local.solver ||= "auto";
    root.querySelector('[data-action="ik-mode"]').value = local.mode;
    root.querySelector('[data-action="ik-solver"]').value = local.solver;
    // The fields: the state's target, else the tool's pose now.
    if (!local.six || local.model !== ctx.model) {
      local.model = ctx.model;
      local.six = ctx.state.target ? sixOf(ctx.state.target) : sixOf(ctx.rules.targetAtTool(ctx.state, local.mode));
      local.result = null;
      local.solutions = [];
      local.error = null;
    }
    fill(root, ctx);
    // A widget's IK figure lists the solutions for its target at once (a lesson's
    // caption counts them); the arm stays where the figure put it.
    if (ctx.options.solveOnBuild && !local.result && !local.error) listSolutions(ctx);
  },

  update(root, ctx) {
    const { t, u, local, model } = ctx;
    const st = statusOf(local, ctx);
    const status = root.querySelector('[data-part="ik-status"]');
    status.textContent = st.text;
    status.className = `status ${st.kind}`;
    if (st.status) status.dataset.status = st.status; else delete status.dataset.status;
    const r = local.result;
    root.querySelector('[data-part="ik-branches"]').textContent = r && !local.error
      ? t(r.solver === "closed" ? "ik.branchesClosed" : "ik.branchesNumeric", { n: r.branches, within: r.withinLimits })
      : "";
    root.querySelector('[data-part="ik-solutions"]').innerHTML = (local.solutions || []).map((q, k) => {
      const text = q.map((x, i) => fmt(jointUnit(u, model.joints[i].type).show(x), 1)).join(", ");
      return `<li><button type="button" data-action="ik-apply" data-solution="${k}" aria-label="${esc(t("ik.apply", { k: k + 1 }))}">` +
        `${esc(t("ik.solution", { k: k + 1 }))}</button> <span class="q">q = (${esc(text)})</span></li>`;
    }).join("");
  },

  listen(root, ctx) {
    root.addEventListener("change", (e) => {
      const a = e.target.dataset.action;
      if (a === "ik-mode") ctx.local.mode = e.target.value;
      if (a === "ik-solver") ctx.local.solver = e.target.value;
    });
    root.addEventListener("click", (e) => {
      const button = e.target.closest?.("button[data-action]");
      if (!button) return;
      const { local } = ctx;
      const action = button.dataset.action;
      if (action === "ik-from-tool") {
        local.six = sixOf(ctx.rules.targetAtTool(ctx.state, local.mode));
        local.result = null;
        local.solutions = [];
        local.error = null;
        fill(root, ctx);
        ctx.set({}, "ik");
      } else if (action === "ik-solve") {
        solve(root, ctx);
      } else if (action === "ik-apply") {
        const q = local.solutions[Number(button.dataset.solution)];
        if (q) ctx.set({ q }, "ik");
      }
    });
  },

  /** The widget's line: the target, the tool point, the status. */
  summary(ctx) {
    const { t, u, local } = ctx;
    const tool = ctx.results.fk().tool;
    const p = local.six || (ctx.state.target ? sixOf(ctx.state.target) : []);
    const len = (m) => fmt(u.len(m), u.si ? 4 : 1);
    return `${esc(t("ik.targetLabel"))}${t("colon")}(${p.slice(0, 3).map(len).join(", ")}) ${esc(u.length)} · ` +
      `${esc(t("fk.toolPoint"))}${t("colon")}<span data-part="tool-point">(${[tool[3], tool[7], tool[11]].map(len).join(", ")}) ${esc(u.length)}</span>` +
      (local.result || local.error ? ` · <span data-part="ik-summary">${esc(statusOf(local, ctx).text)}</span>` : "");
  },
});

/**
 * Every solution for the panel's target (`local.six`) into `local.result` and
 * `local.solutions`, without moving the arm. Returns the target, or null with
 * `local.error` set to the core's message.
 */
function listSolutions(ctx) {
  const { local } = ctx;
  const target = { mode: local.mode, position: local.six.slice(0, 3), rpy: local.six.slice(3) };
  try {
    const r = ctx.robot.ik(target, { solver: local.solver, seed: ctx.state.q, all: true });
    local.error = null;
    local.result = r;
    local.solutions = r.solutions.length ? r.solutions : [r.q];
    return target;
  } catch (e) {
    local.error = e.message; // the core's message, as it wrote it
    local.result = null;
    local.solutions = [];
    return null;
  }
}

/** The target's fields from the panel's six SI numbers (each keeps its exact value beside the rounded text). */
function fill(root, ctx) {
  const { u, local } = ctx;
  KEYS.forEach((k, i) => {
    const f = root.querySelector(`[data-ik="${k}"]`);
    const x = local.six[i];
    const shown = fieldText(i < 3 ? u.len(x) : u.ang(x), u.si ? 5 : 2);
    f.value = shown;
    f.dataset.shown = shown;
    f.dataset.si = String(x);
    f.removeAttribute("aria-invalid");
  });
}

/** Solves for the fields' target from the current pose; the answer is applied and the target kept in the state. */
function solve(root, ctx) {
  const { t, u, local } = ctx;
  let bad = false;
  const six = KEYS.map((k, i) => {
    const f = root.querySelector(`[data-ik="${k}"]`);
    const v = parseNumber(f.value);
    f.toggleAttribute("aria-invalid", v === null);
    if (v === null) {
      bad = true;
      return 0;
    }
    // Solving the tool's own pose must not fail by the fields' rounding.
    if (f.value === f.dataset.shown) return Number(f.dataset.si);
    return i < 3 ? u.fromLen(v) : u.fromAng(v);
  });
  if (bad) {
    local.error = t("ik.typeNumbers");
    local.result = null;
    local.solutions = [];
    ctx.set({}, "ik");
    return;
  }
  local.six = six;
  const target = listSolutions(ctx);
  ctx.set(target ? { q: local.result.q, target } : {}, "ik");
}
