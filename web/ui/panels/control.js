// Control: the arm under a controller, simulated (arm.simulate, Craig chapters
// 9-11). The reader picks the controller (PD, PD plus gravity, computed torque,
// impedance), its natural frequency and damping (the gains follow from them), a
// payload the controller's model does not know of, a wall to push on and the
// control rate, then runs; the simulated arm is shown at the time on the slider,
// or played in real time (its q goes into the state, so the page's own view draws
// it), with the reference arm q_r = q + error at the same instant drawn pale
// beside it (`state.reference`); and the run is summed up per joint: the worst and
// the final tracking error, the largest commanded and applied torques, the
// contact force; a wall is drawn in the view as a hatched square. With the
// option `runOnBuild` (a widget's view="control") it runs as soon as it is built.
//
// The reference is the Motion panel's motion (state.motion) when there is one,
// else a quintic from the pose the panel first saw to joints 2 and 3 moved by
// 30 degrees. The simulation runs in the lazily loaded package web/pkg-extra
// (web/ui/extra.js): the page's first load does not carry it. The plots (the
// tracking error, the torques commanded and applied, the contact force) are uPlot's,
// loaded lazily by the Motion panel's plotting module (motion-plots.js) on the
// first run.

import { registerPanel } from "./index.js";
import { esc, fmt, jointUnit, parseNumber, sig } from "../format.js";
import { extraRobot } from "../extra.js";
import { play, sampleAt, stop } from "../playback.js";
import { coreConstants } from "../session.js";

const DEFAULT = { controller: "computed-torque", naturalFrequency: 20, damping: 1, payload: 0, wall: false, controlRate: 0, time: 0 };

/** The choices now: the state's, else the defaults. */
const choicesOf = (ctx) => ({ ...DEFAULT, ...(ctx.state.control || {}) });

/** The core's run of the panel (page_state::control): its step, sample spacing and default move. */
const runRules = (ctx) => coreConstants(ctx.rules).controlRun;

/** A number as shown: small ones (a tracking error of 1e-7) in powers of ten,
 * below 1e-12 (rounding) as 0. */
const num = (x) => (Math.abs(x) < 1e-12 ? "0" : Math.abs(x) < 0.01 ? x.toExponential(2).replace("-", "−") : fmt(x, 3));

/**
 * The state at time `time` of a run: the simulated arm's q, the reference's
 * q_r = q + (q_r - q) (the run's `error`) for the pale arm beside it, the time.
 */
function instantOf(ctx, run, time) {
  const n = ctx.model.joints.length;
  const k = sampleAt(run, time);
  const q = Array.from(run.q.subarray(k * n, (k + 1) * n));
  const reference = q.map((x, i) => x + run.error[k * n + i]);
  return { q, reference, control: { ...choicesOf(ctx), time } };
}

/** Plays the run from the time shown (from 0 at the end), or pauses it. */
function toggle(ctx) {
  const { local } = ctx;
  const r = local.run;
  if (!r) return;
  if (local.playing) {
    stop(local);
    ctx.set({}, "control");
    return;
  }
  play(local, {
    start: choicesOf(ctx).time,
    total: r.t[r.samples - 1],
    alive: () => local.run === r,
    show: (time) => ctx.set(instantOf(ctx, r, time), "control"),
  });
  ctx.set({}, "control");
}

export default registerPanel({
  name: "control",

  build(root, ctx) {
    const { t, local } = ctx;
    const c = choicesOf(ctx);
    local.home ||= [...(ctx.state.motion?.from || ctx.state.q)];
    if (local.model !== ctx.model) {
      local.model = ctx.model;
      local.home = [...(ctx.state.motion?.from || ctx.state.q)];
      local.run = null;
      stop(local);
    }
    const options = coreConstants(ctx.rules).controllers.map((k) => `<option value="${k}"${k === c.controller ? " selected" : ""}>${esc(t(`control.kind.${k}`))}</option>`).join("");
    const number = (key, value, unit) => `<label><span>${esc(t(`control.${key}`))}${unit ? ` (${esc(unit)})` : ""}</span>
      <input type="text" inputmode="decimal" size="6" data-control="${key}" value="${esc(String(value))}"></label>`;
    root.innerHTML = `<p class="hint">${esc(t("control.intro"))}</p>
      <div class="row control-form">
        <label><span>${esc(t("control.controller"))}</span> <select data-control="controller">${options}</select></label>
        ${number("naturalFrequency", c.naturalFrequency, "rad/s")}
        ${number("damping", c.damping, "")}
        ${number("payload", c.payload, "kg")}
        ${number("controlRate", c.controlRate, "Hz")}
        <label><input type="checkbox" data-control="wall"${c.wall ? " checked" : ""}> <span>${esc(t("control.wall"))}</span></label>
        <button type="button" data-action="control-run">${esc(t("control.run"))}</button>
      </div>
      <p class="hint" data-part="control-reference"></p>
      <div class="row motion-timeline control-timeline">
        <button type="button" data-action="control-play" aria-pressed="false" disabled>${esc(t("motion.play"))}</button>
        <label class="control-time"><span>${esc(t("control.time"))}</span>
          <input type="range" min="0" max="1" step="${runRules(ctx).outputStep}" value="0" data-control="time" disabled></label>
        <output data-part="control-time"></output>
      </div>
      <p class="hint" data-part="control-arms" hidden>${esc(t("control.arms"))}</p>
      <p class="status" data-part="control-status" role="status" aria-live="polite"></p>
      <div class="scroll" role="group" aria-label="${esc(t("control.summary"))}"><table class="grid" data-part="control-table"></table></div>
      <ul class="events" data-part="control-events"></ul>
      <div data-part="control-charts"></div>`;
    local.charts = [];
    local.chartsRun = null;
    // A widget's Control figure runs at once (a lesson's caption quotes the run).
    if (ctx.options.runOnBuild && !local.run && !local.busy && !local.error) {
      local.busy = true;
      queueMicrotask(() => run(ctx));
    }
  },

  update(root, ctx) {
    const { t, u, local, model } = ctx;
    const n = model.joints.length;
    const part = (name) => root.querySelector(`[data-part="${name}"]`);
    const duration = ctx.state.motion?.duration ?? runRules(ctx).moveDuration;
    part("control-reference").textContent = t(ctx.state.motion ? "control.fromMotion" : "control.defaultReference", { duration: fmt(duration, 2) });
    const status = part("control-status");
    const slider = root.querySelector('[data-control="time"]');
    const playButton = root.querySelector('[data-action="control-play"]');
    const run = local.run;
    if (local.error) {
      status.textContent = local.error;
      status.className = "status bad";
    } else if (local.busy) {
      status.textContent = t("control.running");
      status.className = "status";
    } else if (!run) {
      status.textContent = t("control.notRun");
      status.className = "status";
    }
    playButton.disabled = !run;
    playButton.textContent = t(local.playing ? "motion.pause" : "motion.play");
    playButton.setAttribute("aria-pressed", String(Boolean(local.playing)));
    part("control-arms").hidden = !run;
    if (!run) {
      part("control-time").textContent = "";
      slider.disabled = true;
      part("control-table").innerHTML = "";
      part("control-events").innerHTML = "";
      return;
    }
    slider.disabled = false;
    slider.max = String(run.t[run.samples - 1]);
    if (ctx.active() !== slider) slider.value = String(choicesOf(ctx).time);
    const k = sampleAt(run, choicesOf(ctx).time);
    const timeText = t("motion.at", { t: fmt(run.t[k], 2), total: fmt(run.t[run.samples - 1], 2) });
    slider.setAttribute("aria-valuetext", timeText);
    part("control-time").textContent = timeText;
    // The run summed up by the core (Simulation::summary): the table's rows, the status line's worst.
    const sum = run.summary;
    const worstError = sum.worstError;
    const finalError = sum.finalError;
    const worstCommanded = sum.worstTauCommanded;
    const worstApplied = sum.worstTauApplied;
    const now = Array.from(run.error.subarray(k * n, (k + 1) * n));
    const angle = (x, j) => (model.joints[j].type === "prismatic" ? `${num(u.len(x))} ${u.length}` : u.si ? `${num(x)} rad` : `${num(x * 180 / Math.PI)}°`);
    const row = (label, values, show) => `<tr><th scope="row">${label}</th>${values.map((x, j) => `<td>${show(x, j)}</td>`).join("")}</tr>`;
    const torque = (x, j) => `${fmt(x, 3)} ${model.joints[j].type === "prismatic" ? "N" : "N·m"}`;
    const head = `<caption>${esc(t("control.caption", { time: fmt(run.t[k], 3) }))}</caption><thead><tr><th scope="col"><span class="sr-only">${esc(t("control.quantity"))}</span></th>${
      model.joints.map((_, j) => `<th scope="col">${esc(t("control.joint", { joint: j + 1 }))}</th>`).join("")}</tr></thead>`;
    part("control-table").innerHTML = `${head}<tbody>
      ${row(esc(t("control.errorNow")), now, angle)}
      ${row(esc(t("control.errorWorst")), worstError, angle)}
      ${row(esc(t("control.errorFinal")), finalError, angle)}
      ${row(esc(t("control.tauCommanded")), worstCommanded, torque)}
      ${row(esc(t("control.tauApplied")), worstApplied, torque)}</tbody>`;
    const contact = sum.maxContact;
    if (!local.error && !local.busy) {
      const worstAll = sum.worst.value;
      status.textContent = t("control.done", {
        samples: run.samples, error: angle(worstAll, sum.worst.joint),
        contact: fmt(contact, 3), ms: fmt(local.ms, 0),
      });
      status.className = run.completed ? "status good" : "status warn";
      status.dataset.worst = String(worstAll);
      status.dataset.runs = String(local.runs);
      status.dataset.contact = String(contact);
    }
    const notes = [...run.warnings.map((w) => warningText(t, w)), ...run.events.slice(0, 8).map((e) => eventText(t, e))];
    part("control-events").innerHTML = notes.map((m) => `<li>${esc(m)}</li>`).join("");
    drawCharts(root, ctx, run, k);
  },

  listen(root, ctx) {
    const { local } = ctx;
    const choose = (patch) => ctx.set({ control: { ...choicesOf(ctx), ...patch } }, "control");
    root.addEventListener("change", (e) => {
      const key = e.target.dataset?.control;
      if (!key || key === "time") return;
      if (key === "controller") choose({ controller: e.target.value });
      else if (key === "wall") choose({ wall: e.target.checked });
      else {
        const x = parseNumber(e.target.value);
        if (Number.isFinite(x)) choose({ [key]: x });
      }
      if (local.run) run(ctx); // a change re-runs at once: fast enough to feel live
    });
    root.addEventListener("input", (e) => {
      if (e.target.dataset?.control !== "time" || !local.run) return;
      stop(local);
      ctx.set(instantOf(ctx, local.run, Number(e.target.value)), "control");
    });
    root.addEventListener("click", (e) => {
      if (e.target.closest?.('[data-action="control-run"]')) run(ctx);
      if (e.target.closest?.('[data-action="control-play"]')) toggle(ctx);
    });
    root.addEventListener("keydown", (e) => {
      // On the timeline, K plays and pauses (as on the Motion panel's).
      if ((e.key === "k" || e.key === "K") && e.target.dataset?.control === "time") {
        e.preventDefault();
        toggle(ctx);
      }
    });
  },

  /** The widget's line: the controller and the run's worst tracking error. */
  summary(ctx) {
    const c = choicesOf(ctx);
    const run = ctx.local?.run;
    const text = ctx.t(`control.kind.${c.controller}`);
    if (!run) return esc(text);
    const worstAll = run.summary.worst.value;
    // In the units the panel's table and status use.
    const shown = ctx.u?.si === false ? `${num(worstAll * 180 / Math.PI)}°` : `${num(worstAll)} rad`;
    return `${esc(text)} · ${esc(ctx.t("control.errorWorst"))}${ctx.t("colon")}<strong data-part="control-worst">${esc(shown)}</strong>`;
  },
});

/**
 * An event of the run in the reader's language: the core's sentence in English,
 * made again from its fields (kind, time, joint from 0, side, value) in the others.
 */
function eventText(t, e) {
  return t(`control.event.${e.kind}`, {
    message: e.message, t: e.t.toFixed(4), joint: (e.joint ?? 0) + 1, side: e.side, value: fmt(e.value, 4),
  });
}

/** A warning of the run: its kind's sentence in the reader's language, with the core's figures. */
const warningText = (t, w) => t(`control.warning.${w.kind}`, { message: w.message });

/** Runs the simulation in the extra package, then shows the arm at the run's end. */
async function run(ctx) {
  const { local, t } = ctx;
  stop(local);
  local.busy = true;
  local.error = null;
  try {
    const arm = await extraRobot(JSON.stringify(ctx.model));
    const start = performance.now();
    // The run the core makes of the choices (page_state::Control::run_spec): the
    // page's motion, else the default move from the pose the panel first saw.
    local.run = arm.simulateControl(choicesOf(ctx), ctx.state.motion ?? null, local.home);
    local.ms = performance.now() - start;
    local.runs = (local.runs || 0) + 1;
  } catch (e) {
    local.error = t("control.failed", { message: String(e?.message || e) });
  }
  // The wall is drawn in the view (`state.wall`: its point and normal) from the run on.
  ctx.set({ wall: local.run?.wall ?? [] }, null);
  local.busy = false;
  const r = local.run;
  if (r && !local.error) ctx.set(instantOf(ctx, r, r.t[r.samples - 1]), "control");
  else ctx.set({}, null);
}

/** One colour per joint (the Motion panel's, Okabe-Ito). */
const COLORS = ["#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#7f7f7f"];

/**
 * The run's plots against time: the tracking error per joint, the torques
 * commanded (solid) and applied after the drives' limits (dashed), and, with a
 * wall, the contact force's size; a dashed cursor at the time shown. Made once
 * per run (and units, language), the cursor moved after.
 */
async function drawCharts(root, ctx, run, k) {
  const { local, t, u, model } = ctx;
  const box = root.querySelector('[data-part="control-charts"]');
  if (!box) return;
  const key = JSON.stringify([u.si, t.lang]);
  local.cursor = run.t[k];
  if (local.chartsRun === run && local.chartsKey === key) {
    for (const c of local.charts) c.redraw(false, false);
    return;
  }
  local.chartsRun = run;
  local.chartsKey = key;
  let uPlot, sheet, cursorLine;
  try {
    const plots = await import("./motion-plots.js");
    cursorLine = plots.cursorLine;
    [uPlot, sheet] = await plots.loadUplot();
  } catch (e) {
    local.chartsRun = null;
    box.textContent = t("control.noPlots", { why: e.message || String(e) });
    return;
  }
  if (local.chartsRun !== run) return;
  const rootNode = root.getRootNode();
  if (!rootNode.adoptedStyleSheets.includes(sheet)) rootNode.adoptedStyleSheets = [...rootNode.adoptedStyleSheets, sheet];
  for (const c of local.charts) c.destroy();
  local.charts = [];
  box.replaceChildren();
  const n = run.dof;
  const time = Array.from(run.t);
  const column = (a, i, show = (x) => x) => time.map((_, s) => show(a[s * n + i]));
  const errorUnit = [...new Set(model.joints.map((j) => jointUnit(u, j.type).unit))].join(", ");
  const torqueUnit = model.joints.some((j) => j.type === "prismatic") ? "N·m, N" : "N·m";
  const joint = (i) => t("control.joint", { joint: i + 1 });
  const plots = [
    ["error", t("control.plot.error"), errorUnit, model.joints.map((j, i) =>
      [joint(i), COLORS[i % COLORS.length], column(run.error, i, jointUnit(u, j.type).show), null])],
    ["tau", t("control.plot.tau"), torqueUnit, model.joints.flatMap((_, i) => [
      [`${joint(i)}: ${t("control.commanded")}`, COLORS[i % COLORS.length], column(run.tauCommanded, i), null],
      [`${joint(i)}: ${t("control.applied")}`, COLORS[i % COLORS.length], column(run.tauApplied, i), [5, 4]],
    ])],
  ];
  if (ctx.state.control?.wall) {
    plots.push(["contact", t("control.plot.contact"), "N", [[t("control.contact"), "#222",
      time.map((_, s) => Math.hypot(run.contactForce[3 * s], run.contactForce[3 * s + 1], run.contactForce[3 * s + 2])), null]]]);
  }
  const ink = getComputedStyle(root).color || "#222";
  const width = Math.max(240, box.clientWidth || root.clientWidth || 480);
  for (const [name, title, unit, series] of plots) {
    const figure = document.createElement("figure");
    figure.className = "motion-plot";
    figure.dataset.plot = name;
    figure.setAttribute("role", "img");
    figure.setAttribute("aria-label", t("control.plotLabel", { title, unit }));
    box.append(figure);
    const axis = { stroke: ink, grid: { stroke: "rgba(127,127,127,0.25)" }, ticks: { stroke: "rgba(127,127,127,0.4)" } };
    local.charts.push(new uPlot({
      title: `${title} (${unit})`,
      width,
      height: 170,
      scales: { x: { time: false } },
      axes: [{ ...axis, label: "t (s)" }, { ...axis, size: 60 }],
      series: [{ label: "t (s)", value: (_, v) => (v == null ? "–" : fmt(v, 2)) },
        ...series.map(([label, stroke, , dash]) => ({ label, stroke, width: 1.6, ...(dash ? { dash } : {}), value: (_, v) => (v == null ? "–" : sig(v, 4)) }))],
      legend: { live: true },
      cursor: { drag: { x: false, y: false }, points: { show: false } },
      hooks: { draw: [(p) => cursorLine(p, local.cursor, ink)] },
    }, [time, ...series.map(([, , values]) => values)], figure));
  }
}
