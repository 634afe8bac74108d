// Motion over time: a trajectory between two poses (from the current pose, an
// IK solution, or typed), its kind and duration; a timeline to play, pause and
// scrub (the keyboard works on the slider and the button); plots versus time of
// q, q̇, q̈, τ and τ's split into M(q)q̈, C(q,q̇)q̇ and g(q) for one joint, with a
// cursor at the current instant that can be dragged; the values as a table on
// demand (for screen readers).
//
// The motion is planned by `arm.trajectory` of the lazily loaded package
// (web/pkg-extra, via extra.js) the first time there is one to show; the plots
// (motion-plots.js with uPlot, web/vendor/uplot/, about 22 KB gzip) are
// imported the first time they are drawn. Neither is part of the page's first load. The state holds the
// motion and its instant (`state.motion`, in the link) and the tool's path for
// the 3D view; the instant's q, q̇, q̈ go into the state's own, so the arm in the
// view, the kinematics panel and the Newton-Euler stepper all show that instant
// (τ in the stepper is the plotted τ: the same sample, the same core).

import { heading, registerPanel } from "./index.js";
import { esc, fieldText, fmt, jointUnit, parseNumber, sig, sub } from "../format.js";
import { extraRobot } from "../extra.js";
import { play, sampleAt, stop } from "../playback.js";
import { coreConstants } from "../session.js";

/** Samples of a planned motion, both ends counted (the timeline's steps + 1). */
const SAMPLES = 201;

/** The plan's spec for `motion` on the page's robot (a line ends at `to`'s tool pose). */
function specOf(motion, robot) {
  const spec = { kind: motion.kind, from: motion.from, duration: motion.duration, samples: SAMPLES };
  if (motion.kind !== "line") return { ...spec, to: motion.to };
  const T = robot.fk(motion.to).tool;
  return { ...spec, to: { position: [T[3], T[7], T[11]], rotation: [T[0], T[1], T[2], T[4], T[5], T[6], T[8], T[9], T[10]] } };
}

/** A number per model object (a new model, a new number). */
const MODELS = new WeakMap();
let models = 0;
/** What identifies a plan: the model and the motion without its instant. */
function keyOf(ctx, m) {
  if (!MODELS.has(ctx.model)) MODELS.set(ctx.model, ++models);
  return JSON.stringify([MODELS.get(ctx.model), m.kind, m.from, m.to, m.duration]);
}

/** Row k of a samples × dof array. */
const row = (a, k, dof) => Array.from(a.subarray(k * dof, (k + 1) * dof));

/** The state's patch for the instant of sample k: the motion's time, q, q̇, q̈. */
function instant(ctx, p, k) {
  const dof = p.dof;
  return {
    motion: { ...ctx.state.motion, time: p.t[k] },
    q: row(p.q, k, dof),
    qd: row(p.qd, k, dof),
    qdd: row(p.qdd, k, dof),
  };
}

/** A default end: each joint moved a little from `q`, inside its limits. */
function nearbyEnd(ctx, q) {
  return q.map((x, i) => {
    const [lo, hi] = ctx.limits[i];
    const step = ctx.model.joints[i].type === "prismatic" ? 0.05 : 0.6;
    return Math.min(hi, Math.max(lo, x + (i % 2 ? -step : step)));
  });
}

/** Joint values as the fields show them: "0, 30, −45". */
function jointsText(ctx, q) {
  return q.map((x, i) => {
    const ju = jointUnit(ctx.u, ctx.model.joints[i].type);
    return fieldText(ju.show(x), ju.digits);
  }).join(", ");
}

/** The joint values of a field, SI, or null. */
function readJoints(ctx, text) {
  const parts = String(text).split(/[\s,;]+/).filter(Boolean).map(parseNumber);
  if (parts.length !== ctx.model.joints.length || parts.some((x) => x === null)) return null;
  return parts.map((x, i) => jointUnit(ctx.u, ctx.model.joints[i].type).read(x));
}

export default registerPanel({
  name: "motion",

  build(root, ctx) {
    const { t, local, options } = ctx;
    const editor = options.editor !== false;
    const kinds = coreConstants(ctx.rules).motions.map((k) => `<option value="${k}">${esc(t(`motion.kind.${k}`))}</option>`).join("");
    const joints = ctx.model.joints.map((j, i) => `<option value="${i}">${esc(t("motion.joint", { i: i + 1 }))}</option>`).join("");
    const units = ctx.model.joints.map((j) => jointUnit(ctx.u, j.type).unit);
    const unitText = [...new Set(units)].join(", ");
    root.innerHTML = `${options.title === false ? "" : heading(options.level, t("motion.title"))}
      ${editor ? `<div class="motion-form">
        <div class="row"><label><span>${esc(t("motion.from"))} (${esc(unitText)})</span>
          <input type="text" data-motion="from" size="24" aria-label="${esc(t("motion.fromLabel", { unit: unitText }))}"></label>
          <button type="button" data-action="motion-from-pose">${esc(t("motion.fromPose"))}</button></div>
        <div class="row"><label><span>${esc(t("motion.to"))} (${esc(unitText)})</span>
          <input type="text" data-motion="to" size="24" aria-label="${esc(t("motion.toLabel", { unit: unitText }))}"></label>
          <button type="button" data-action="motion-to-pose">${esc(t("motion.toPose"))}</button>
          <button type="button" data-action="motion-to-target">${esc(t("motion.toTarget"))}</button></div>
        <div class="row"><label><span>${esc(t("motion.kind"))}</span> <select data-motion="kind">${kinds}</select></label>
          <label><span>${esc(t("motion.duration"))} (s)</span>
            <input type="text" inputmode="decimal" data-motion="duration" size="5"></label>
          <button type="button" data-action="motion-plan">${esc(t("motion.plan"))}</button></div>
      </div>` : ""}
      <div class="row motion-timeline" data-part="motion-timeline" hidden>
        <button type="button" data-action="motion-play" aria-pressed="false">${esc(t("motion.play"))}</button>
        <input type="range" data-motion="time" min="0" max="${SAMPLES - 1}" step="1" value="0"
          aria-label="${esc(t("motion.time"))}">
        <output data-part="motion-time"></output>
      </div>
      <p class="status" data-part="motion-status" role="status" aria-live="polite"></p>
      ${options.plots === false ? "" : `<div data-part="motion-plots" class="motion-plots">
        <div class="row"><label><span>${esc(t("motion.splitOf"))}</span> <select data-motion="joint">${joints}</select></label></div>
        <div data-part="motion-charts"></div>
        <details data-part="motion-table"><summary>${esc(t("motion.table"))}</summary><div class="scroll"></div></details>
      </div>`}`;
    local.charts = [];
    local.chartsKey = null;
    local.joint ??= Math.min(1, ctx.model.joints.length - 1);
    const jointSelect = root.querySelector('[data-motion="joint"]');
    if (jointSelect) jointSelect.value = String(local.joint);
    if (editor) {
      const m = ctx.state.motion;
      const from = m?.from ?? ctx.state.q;
      root.querySelector('[data-motion="from"]').value = jointsText(ctx, from);
      root.querySelector('[data-motion="to"]').value = jointsText(ctx, m?.to ?? nearbyEnd(ctx, from));
      root.querySelector('[data-motion="kind"]').value = m?.kind ?? "quintic";
      root.querySelector('[data-motion="duration"]').value = String(m?.duration ?? 2);
    }
  },

  update(root, ctx) {
    const { t, local, state } = ctx;
    const m = state.motion;
    const target = root.querySelector('[data-action="motion-to-target"]');
    if (target) target.disabled = !state.target;
    const status = root.querySelector('[data-part="motion-status"]');
    const timeline = root.querySelector('[data-part="motion-timeline"]');
    const plots = root.querySelector('[data-part="motion-plots"]');
    if (!m) {
      stop(local);
      local.plan = null;
      local.key = null;
      timeline.hidden = true;
      if (plots) plots.hidden = true;
      const error = local.formError ?? local.error;
      status.textContent = error ?? (root.querySelector(".motion-form") ? t("motion.none") : "");
      status.className = `status ${error ? "bad" : ""}`;
      return;
    }
    const key = keyOf(ctx, m);
    if (key !== local.key) {
      local.key = key;
      local.plan = null;
      plan(root, ctx, key);
    }
    const p = local.plan;
    timeline.hidden = !p;
    if (plots) plots.hidden = !p;
    if (!p) {
      status.textContent = local.error ?? t("motion.planning");
      status.className = `status ${local.error ? "bad" : ""}`;
      return;
    }
    const k = sampleAt(p, m.time);
    const slider = root.querySelector('[data-motion="time"]');
    slider.max = String(p.samples - 1);
    if (slider !== ctx.active() || Number(slider.value) !== k) slider.value = String(k);
    const timeText = t("motion.at", { t: fmt(p.t[k], 2), total: fmt(p.t[p.samples - 1], 2) });
    slider.setAttribute("aria-valuetext", timeText);
    root.querySelector('[data-part="motion-time"]').textContent = timeText;
    const play = root.querySelector('[data-action="motion-play"]');
    play.textContent = t(local.playing ? "motion.pause" : "motion.play");
    play.setAttribute("aria-pressed", String(Boolean(local.playing)));
    status.textContent = local.formError ?? statusText(ctx, p);
    status.className = `status ${local.formError ? "bad" : p.status === "ok" ? "good" : "warn"}`;
    status.dataset.status = p.status;
    if (plots) showPlots(root, ctx, p, k);
  },

  listen(root, ctx) {
    root.addEventListener("click", (e) => {
      const button = e.target.closest?.("button[data-action]");
      if (!button) return;
      const a = button.dataset.action;
      const field = (name) => root.querySelector(`[data-motion="${name}"]`);
      if (a === "motion-from-pose") field("from").value = jointsText(ctx, ctx.state.q);
      if (a === "motion-to-pose") field("to").value = jointsText(ctx, ctx.state.q);
      if (a === "motion-to-target" && ctx.state.target) {
        // The IK solution nearest the start (seeded there), as the IK panel solves.
        const from = readJoints(ctx, field("from").value) ?? ctx.state.q;
        try {
          const r = ctx.robot.ik(ctx.state.target, { seed: from });
          field("to").value = jointsText(ctx, r.q);
        } catch (err) {
          ctx.local.formError = err.message;
          ctx.set({}, "motion");
        }
      }
      if (a === "motion-plan") planFromForm(root, ctx);
      if (a === "motion-play") toggle(ctx);
    });
    root.addEventListener("input", (e) => {
      const el = e.target;
      if (el.dataset?.motion === "time") seek(ctx, Number(el.value));
    });
    root.addEventListener("change", (e) => {
      if (e.target.dataset?.motion === "joint") {
        ctx.local.joint = Number(e.target.value);
        ctx.local.chartsKey = null; // the split's plot is made again
        ctx.set({}, "motion");
      }
    });
    root.addEventListener("keydown", (e) => {
      // In the form, Enter plans; on the timeline, Space or K plays and pauses.
      if (e.key === "Enter" && e.target.closest?.(".motion-form") && e.target.tagName === "INPUT") {
        e.preventDefault();
        planFromForm(root, ctx);
      } else if ((e.key === "k" || e.key === "K") && e.target.dataset?.motion === "time") {
        e.preventDefault();
        toggle(ctx);
      }
    });
    root.addEventListener("toggle", (e) => {
      if (e.target.dataset?.part === "motion-table" && e.target.open && ctx.local.plan) {
        plotting().then((m) => m.fillTable(e.target, ctx, ctx.local.plan));
      }
    }, true);
  },

  /** The widget's line: the motion, the instant, the largest torque. */
  summary(ctx) {
    const { t, local, state } = ctx;
    const m = state.motion;
    if (!m) return esc(t("motion.none"));
    const p = local.plan;
    if (!p) return esc(`${t(`motion.kind.${m.kind}`)} · ${t("motion.planning")}`);
    const k = sampleAt(p, m.time);
    const tau = row(p.tau, k, p.dof);
    const big = tau.reduce((b, x, i) => (Math.abs(x) > Math.abs(tau[b]) ? i : b), 0);
    return `${esc(t(`motion.kind.${m.kind}`))} · <span data-part="motion-summary-time">${esc(t("motion.at", { t: fmt(p.t[k], 2), total: fmt(p.t[p.samples - 1], 2) }))}</span> · ` +
      `τ${sub(big + 1)} = ${esc(sig(tau[big], 4))} ${esc(p.dof && ctx.model.joints[big].type === "prismatic" ? "N" : "N·m")}`;
  },
});

/** The status line: every warning once (the first sample where it appears), or that all is within limits. */
function statusText(ctx, p) {
  const { t } = ctx;
  if (!p.warnings.length) return t("motion.ok", { n: p.samples });
  return p.warnings.map((w) => t("motion.warning", { t: fmt(w.t, 2), message: w.message })).join(" ");
}

/** Plans the form's motion: it goes into the state (and the link), then `update` plans it. */
function planFromForm(root, ctx) {
  const { t, local } = ctx;
  const field = (name) => root.querySelector(`[data-motion="${name}"]`);
  const from = readJoints(ctx, field("from").value);
  const to = readJoints(ctx, field("to").value);
  const duration = parseNumber(field("duration").value);
  field("from").toggleAttribute("aria-invalid", !from);
  field("to").toggleAttribute("aria-invalid", !to);
  field("duration").toggleAttribute("aria-invalid", !(duration > 0));
  if (!from || !to || !(duration > 0)) {
    local.formError = t("motion.typeJoints", { n: ctx.model.joints.length });
    ctx.set({}, "motion");
    return;
  }
  local.formError = null;
  stop(local);
  ctx.set({ motion: { kind: field("kind").value, from, to, duration, time: 0, path: [] } }, "motion");
}

/** Plans the state's motion on the extra package's Robot; the answer goes to the panel and the state. */
async function plan(root, ctx, key) {
  const { local } = ctx;
  local.error = null;
  let p;
  try {
    const robot = await extraRobot(ctx.robot.toJson());
    if (local.key !== key) return; // another motion was asked for meanwhile
    p = robot.trajectory(specOf(ctx.state.motion, ctx.robot));
  } catch (e) {
    if (local.key !== key) return;
    local.error = e.message || String(e);
    ctx.set({}, "motion");
    return;
  }
  if (local.key !== key) return;
  local.plan = p;
  local.chartsKey = null;
  const path = Array.from(p.tool.subarray(0, 3 * p.samples));
  const patch = instant(ctx, p, sampleAt(p, ctx.state.motion.time));
  patch.motion.path = path;
  ctx.set(patch, "motion");
}

/** The plots' module (with uPlot), imported the first time plots are shown. */
let plotsModule = null;
function plotting() {
  plotsModule ??= import("./motion-plots.js").catch((e) => {
    plotsModule = null;
    throw e;
  });
  return plotsModule;
}

/** The plots at sample k (made once per plan, joint, units and language), the table if open. */
async function showPlots(root, ctx, p, k) {
  let m;
  try {
    m = await plotting();
  } catch (e) {
    root.querySelector('[data-part="motion-charts"]').textContent = ctx.t("motion.noPlots", { why: e.message || String(e) });
    return;
  }
  await m.drawPlots(root, ctx, p, k, (i) => seek(ctx, i));
  const table = root.querySelector('[data-part="motion-table"]');
  if (table?.open && ctx.local.tablePlan !== p) {
    ctx.local.tablePlan = p;
    m.fillTable(table, ctx, p);
  }
}

/** Shows sample k. */
export function seek(ctx, k) {
  const p = ctx.local.plan;
  if (!p || !ctx.state.motion) return;
  ctx.set(instant(ctx, p, Math.max(0, Math.min(p.samples - 1, k))), "motion");
}

/** Plays from the instant shown (from the start when at the end), or pauses. */
function toggle(ctx) {
  const { local } = ctx;
  const p = local.plan;
  if (!p) return;
  if (local.playing) {
    stop(local);
    ctx.set({}, "motion");
    return;
  }
  play(local, {
    start: ctx.state.motion.time,
    total: p.t[p.samples - 1],
    alive: () => local.plan === p && Boolean(ctx.state.motion),
    show: (time) => {
      const patch = instant(ctx, p, sampleAt(p, time));
      patch.motion.time = time;
      ctx.set(patch, "motion");
    },
  });
  ctx.set({}, "motion");
}

