// Exercises an instructor sends as a link (the code, fetched when the panel is
// first shown: see exercise.js; the core: src/check/exercise.rs, the
// `Exercise` class of the extra package).
//
// - The instructor (the page, no exercise open; options.compose): the arm is
//   the page's (a preset or an edited model), the state the page's if given;
//   items are added one by one (a link transform, a chain, the Jacobian, a
//   Newton-Euler quantity or step, τ, g(q), M(q), the IK branches for the
//   target), each symbolic or at the state; "Make the link" gives
//   `...#exercise=v1....`. A student's verification code is checked here too.
// - The student (state.exercise set, from the link or a widget's `exercise`
//   attribute): each item with its answer box, Check and Reveal. Until an item
//   is checked right or revealed, its values are hidden in every panel and its
//   vectors in the 3D view (exercise-items.js). A summary with the
//   verification code can be copied for the instructor.
//
// The link carries no answer: the student's page computes them, as it always does.
// The student's work (each item's answer and status, their name) is kept in this
// browser's localStorage under the exercise's code, so a reload, or coming back
// the next day, finds it as it was; nothing of it leaves the browser.

import { heading } from "./index.js";
import { esc, fieldText, fmt, jointUnit, sig } from "../format.js";
import { loadExtra } from "../extra.js";
import { EFFORTS, answerForm, effortOptions, effortsOf, errorHtml, fillForm, parseSymbols, readForm, reportHtml, saveForm } from "./check-form.js";
import { decodeExercise, hiddenOf, isSymbolic, itemTitle, maskAnswers, quantityTitle } from "./exercise-items.js";
import { stepGroup } from "./rne.js";
import { classAction, classHtml, download, readHandInFiles } from "./exercise-class.js";
import { handoutHtml } from "./exercise-handout.js";

const KINDS = ["link-transform", "transform", "jacobian", "rne", "tau", "gravity", "mass-matrix", "ik"];
const RNE = ["omega", "v", "vc", "omegadot", "vdot", "vcdot", "F", "N", "f", "n", "tau"];
let forms = 0; // ids for the labels of every exercise form on the page

/** The exercise of a code, the extra package's, made once per code. */
const exercises = new Map();
async function exerciseOf(code) {
  if (!exercises.has(code)) {
    exercises.set(code, loadExtra().then(({ Exercise }) => {
      const ex = Exercise.fromLink(code);
      return { ex, robot: ex.robot() };
    }));
    exercises.get(code).catch(() => exercises.delete(code));
  }
  return exercises.get(code);
}

/** Where the student's work on the exercise of `code` is kept. */
const storeKey = (code) => `littlera.exercise.${code}`;

/** The work kept for `code`, or null (none, unreadable, or storage refused). */
function kept(code) {
  try {
    const w = JSON.parse(localStorage.getItem(storeKey(code)));
    return w && Array.isArray(w.items) ? w : null;
  } catch {
    return null;
  }
}

/** Keeps the student's work: each item's status and form, and their name. */
function keep(local) {
  if (!local.code || !local.desc) return;
  try {
    const items = local.items.map(({ status, form }) => ({ status, form }));
    localStorage.setItem(storeKey(local.code), JSON.stringify({ student: local.student ?? "", id: local.studentId ?? "", items }));
  } catch {
    // Storage full or refused (a private window): the work lasts as long as the page.
  }
}

const STATUSES = ["open", "right", "revealed"];

/** The student's progress on the exercise of `code`: one { status, form, report } per item. */
function progress(ctx) {
  const { local, state } = ctx;
  if (local.code !== state.exercise) {
    local.code = state.exercise;
    local.problem = null;
    try {
      local.desc = decodeExercise(state.exercise);
      local.items = local.desc.items.map(() => ({ status: "open", form: null, report: "" }));
      // The work kept from an earlier visit: its reports are made again on build.
      const w = kept(state.exercise);
      if (w && w.items.length === local.items.length) {
        w.items.forEach((x, k) => {
          if (STATUSES.includes(x?.status)) local.items[k].status = x.status;
          if (x?.form && typeof x.form.text === "string") local.items[k].form = x.form;
        });
        local.student = typeof w.student === "string" ? w.student : "";
        local.studentId = typeof w.id === "string" ? w.id : "";
      }
      // A personal link's ID wins over the one kept.
      if (state.student) local.studentId = state.student;
    } catch (e) {
      local.desc = null;
      local.items = [];
      local.problem = e.message;
    }
  }
  return local;
}

/**
 * Checks item k's answer as the form `li` holds it: its report shown and kept
 * with the item; whether it is all right. Throws what the checker throws.
 */
function checkItem(ctx, ex, robot, li, k) {
  const item = ctx.local.items[k];
  const { text, options } = readForm(li);
  const report = ex.check(robot, k, text, overExercise(options, ctx.local.desc), ctx.local.studentId || undefined);
  item.report = reportHtml(report, ctx.t);
  li.querySelector('[data-part="report"]').innerHTML = item.report;
  return report.allRight;
}

/** The options that say the units of dynamics (src/check/dynamics_units.rs). */
const UNIT_KEYS = ["velocity", "acceleration", "force", "torque", "inertia"];

/** The exercise's own units of dynamics (those its options give). */
const pickUnits = (options = {}) => Object.fromEntries(UNIT_KEYS.filter((key) => options[key]).map((key) => [key, options[key]]));

/**
 * A form's options over the exercise's: where the student left the units of
 * dynamics at the exercise's choice, the exercise's own stay (its velocity,
 * acceleration and inertia units as it set them, not the form's reading of the
 * torque's choice).
 */
function overExercise(options, desc) {
  if (effortsOf(options) !== effortsOf(desc.options)) return options;
  return Object.fromEntries(Object.entries(options).filter(([key]) => !UNIT_KEYS.includes(key)));
}

/** The items still open (neither checked right nor revealed). */
const openItems = (local) => local.items.map((i) => i.status === "open");

/** "2 of 5 right, 1 revealed". */
function progressText(local, t) {
  const count = (status) => local.items.filter((i) => i.status === status).length;
  return t("exercise.progress", { right: count("right"), n: local.items.length, revealed: count("revealed") });
}

export default {
  name: "exercise",

  build(root, ctx) {
    ctx.local.id ||= `exercise-${++forms}`;
    if (ctx.state.exercise) buildStudent(root, ctx);
    else if (ctx.options.compose) buildCompose(root, ctx);
    else root.innerHTML = "";
  },

  update(root, ctx) {
    const mode = ctx.state.exercise ? "student" : ctx.options.compose ? "compose" : "none";
    if ((root.dataset.mode || "none") !== mode || (mode === "student" && root.dataset.code !== ctx.state.exercise)) {
      this.build(root, ctx);
    }
    if (mode === "student") updateStudent(root, ctx);
    else if (mode === "compose") updateCompose(root, ctx);
  },

  listen(root, ctx) {
    root.addEventListener("click", (e) => {
      const b = e.target.closest?.("button[data-action]");
      if (b) act(root, ctx, b).catch((err) => console.error(err));
    });
    root.addEventListener("change", (e) => {
      if (e.target.dataset.part === "student-id") {
        const id = e.target.value.trim();
        if (id !== (ctx.local.studentId ?? "") && ctx.local.desc?.variants) reopenAtState(root, ctx);
        ctx.local.studentId = id;
        keep(ctx.local);
        applyVariant(ctx).catch((err) => console.error(err));
        showTargets(root, ctx).catch((err) => console.error(err));
      }
      if (e.target.dataset.part === "hand-in-files") readHandInFiles(e.target, ctx).catch((err) => console.error(err));
      if (e.target.dataset.action === "compose-kind") {
        ctx.local.kind = e.target.value;
        showKindFields(root, ctx.local.kind);
      }
    });
    root.addEventListener("input", (e) => {
      if (e.target.dataset.part === "student") updateSummary(root, ctx).then(() => keep(ctx.local));
      // An answer being typed is kept too (checked or not).
      const li = e.target.closest?.("li[data-item]");
      if (li && ctx.local.items?.[Number(li.dataset.item)]) {
        ctx.local.items[Number(li.dataset.item)].form = saveForm(li);
        keep(ctx.local);
      }
    });
  },

  /** After every panel drew: the open items' values hidden in all of them. */
  finish(roots, ctx) {
    if (!ctx.state.exercise) return;
    const local = progress(ctx);
    if (!local.desc) return;
    const { keys } = hiddenOf(local.desc, openItems(local), ctx.results.rne().steps, ctx.model.joints);
    maskAnswers(roots, keys, ctx.state, ctx.t);
  },

  /** The widget's line: the exercise's title and how many items are right. */
  summary(ctx) {
    if (!ctx.state.exercise) return "";
    const local = progress(ctx);
    if (!local.desc) return esc(local.problem);
    return `${esc(local.desc.title || ctx.t("exercise.untitled"))} · <span data-part="exercise-progress">` +
      `${esc(progressText(local, ctx.t))}</span>`;
  },
};

// ---- the student -------------------------------------------------------------

function buildStudent(root, ctx) {
  const { t, options } = ctx;
  const local = progress(ctx);
  root.dataset.mode = "student";
  root.dataset.code = ctx.state.exercise;
  if (!local.desc) {
    root.innerHTML = errorHtml(local.problem);
    return;
  }
  const steps = ctx.results.rne().steps;
  const units = local.desc.options?.units ?? "m";
  const theta = local.desc.options?.theta ?? "joint";
  const efforts = effortsOf(local.desc.options);
  // The student's ID: beside the state where it draws their variant, else with their name for the hand-in.
  const idField = `<label><span>${esc(t("exercise.studentId"))}</span> <input type="text" data-part="student-id" size="10" autocomplete="off" spellcheck="false"></label>`;
  // The exercise's own symbols, shown (and sent back unchanged) in each item's form.
  const symbols = Object.entries(local.desc.options?.symbols ?? {}).map(([k, v]) => `${k} = ${v}`).join("; ");
  const items = local.desc.items.map((item, k) => `<li class="exercise-item" data-item="${k}">
      ${heading(options.level ? options.level + 1 : 0, `<span data-part="item-title">${esc(itemTitle(item, t, steps, local.desc))}</span>
        <span class="item-status" data-part="item-status"></span>`, { html: true, cls: "item-title" })}
      ${answerForm(t, { id: `${local.id}-${k}`, units, theta, symbols, efforts, label: t("exercise.yourAnswer"),
        buttons: ` <button type="button" data-action="reveal" data-item="${k}">${esc(t("exercise.reveal"))}</button>` })}
      ${item.quantity.kind === "ik" ? '<p class="readout" data-part="item-target"></p>' : ""}
      <div data-part="revealed"></div>
    </li>`).join("");
  root.innerHTML = `${heading(options.level || 0, esc(local.desc.title || t("exercise.untitled")), { html: true, cls: "exercise-title" })}
    <p class="hint">${esc(t("exercise.studentIntro", { n: local.desc.items.length }))}</p>
    ${local.desc.graded === false ? `<p class="hint" data-part="practice-note">${esc(t("exercise.practiceNote"))}</p>` : ""}
    <p class="readout" data-part="exercise-state"></p>
    ${local.desc.variants ? `<div class="row">${idField}</div>` : ""}
    <p class="readout" data-part="progress" aria-live="polite"></p>
    <ol class="exercise-items">${items}</ol>
    <div class="exercise-summary">
      <div class="row"><label><span>${esc(t("exercise.name"))}</span> <input type="text" data-part="student" size="20" autocomplete="name"></label>
        ${local.desc.variants ? "" : idField}</div>
      <div class="row"><button type="button" data-action="copy-summary">${esc(t("exercise.copySummary"))}</button>
        <button type="button" data-action="download-hand-in">${esc(t("exercise.downloadHandIn"))}</button>
        <button type="button" data-action="copy-hand-in">${esc(t("exercise.copyHandIn"))}</button>
        <span role="status" data-part="copy-status"></span></div>
      <p class="hint">${esc(t("exercise.handInIntro"))}</p>
      <textarea readonly rows="5" data-part="summary-text" aria-label="${esc(t("exercise.summaryLabel"))}"></textarea>
    </div>`;
  local.items.forEach((item, k) => {
    const box = root.querySelector(`[data-item="${k}"]`);
    fillForm(box, item.form);
    box.querySelector('[data-part="report"]').innerHTML = item.report;
  });
  if (local.student) root.querySelector('[data-part="student"]').value = local.student;
  if (local.studentId) root.querySelector('[data-part="student-id"]').value = local.studentId;
  updateSummary(root, ctx);
  if (local.desc.variants && local.studentId) applyVariant(ctx).catch((err) => console.error(err));
  showTargets(root, ctx).catch((err) => console.error(err));
  showDone(root, ctx).catch((err) => console.error(err));
}

/**
 * Each inverse-kinematics item's target as the student is asked it (their own,
 * drawn by the core from their ID, where the exercise varies targets), in the
 * page's units: the tool's position and, by the target's mode, its z axis or
 * its roll, pitch and yaw.
 */
async function showTargets(root, ctx) {
  const { t, u, local } = ctx;
  const boxes = root.querySelectorAll('[data-part="item-target"]');
  if (!boxes.length) return;
  const { ex } = await exerciseOf(ctx.state.exercise);
  const length = (x) => (u.si ? fmt(x, 4) : fmt(x * 1000, 2));
  for (const box of boxes) {
    const k = Number(box.closest("li[data-item]").dataset.item);
    const target = ex.target(k, local.studentId || "");
    if (!target) continue;
    const orientation = target.mode === "position" ? ""
      : target.mode === "position+axis" ? t("exercise.targetAxis", { axis: target.axis.map((x) => fmt(x, 4)).join(", ") })
      : t("exercise.targetRpy", { rpy: target.rpy.map((x) => fmt(u.si ? x : (x * 180) / Math.PI, u.si ? 4 : 2)).join(", "), unit: u.si ? " rad" : "°" });
    box.textContent = t("exercise.target", { position: target.position.map(length).join(", "), unit: u.si ? "m" : "mm", orientation });
  }
}

/**
 * The reports of the items checked right and the values of those revealed, where
 * the panel has none (after a reload, or a rebuild): made again from the kept
 * answers by the same checker, once the extra package has the exercise.
 */
async function showDone(root, ctx) {
  const local = progress(ctx);
  if (!local.items.some((i) => (i.status === "right" && !i.report) || i.status === "revealed")) return;
  const { ex, robot } = await exerciseOf(ctx.state.exercise);
  let reopened = false;
  local.items.forEach((item, k) => {
    const li = root.querySelector(`li[data-item="${k}"]`);
    if (!li) return;
    if (item.status === "right" && !item.report) {
      // Right only if the kept answer checks right again (else it is open again).
      let right = false;
      try {
        right = checkItem(ctx, ex, robot, li, k);
      } catch (e) {
        item.report = errorHtml(e?.message || String(e));
        li.querySelector('[data-part="report"]').innerHTML = item.report;
      }
      if (!right) {
        item.status = "open";
        reopened = true;
      }
    }
    if (item.status === "revealed") {
      li.querySelector('[data-part="revealed"]').innerHTML = revealedHtml(ctx, local.desc.items[k], robot, ex);
    }
  });
  if (reopened) {
    keep(local);
    updateSummary(root, ctx);
    ctx.set({}, "exercise");
  }
}

function updateStudent(root, ctx) {
  const { t } = ctx;
  const local = progress(ctx);
  if (!local.desc) return;
  local.items.forEach((item, k) => {
    const li = root.querySelector(`li[data-item="${k}"]`);
    if (!li) return;
    li.dataset.status = item.status;
    li.querySelector('[data-part="item-status"]').textContent = t(`exercise.status.${item.status}`);
  });
  const stateLine = root.querySelector('[data-part="exercise-state"]');
  if (stateLine) {
    const variants = Boolean(local.desc.variants);
    stateLine.textContent = !local.desc.state ? ""
      : variants && !local.variant ? t("exercise.enterId")
      : t(variants ? "exercise.variantState" : "exercise.state", { id: local.studentId, state: stateText(ctx, local.variant ?? local.desc.state) });
  }
  const progressLine = root.querySelector('[data-part="progress"]');
  if (progressLine) progressLine.textContent = progressText(local, t);
  // The 3D view leaves the open items' vectors out.
  const { vectors } = hiddenOf(local.desc, openItems(local), ctx.results.rne().steps, ctx.model.joints);
  const same = JSON.stringify(vectors) === JSON.stringify(ctx.state.hidden ?? []);
  if (!same) queueMicrotask(() => ctx.set({ hidden: vectors }, "exercise"));
}

/**
 * The student's variant (their own state, drawn from their ID by the core)
 * set as the page's state, so every panel shows it; the exercise's own state
 * for an empty ID.
 */
async function applyVariant(ctx) {
  const local = progress(ctx);
  if (!local.desc?.variants) return;
  const { ex } = await exerciseOf(ctx.state.exercise);
  const s = ex.variant(local.studentId || "");
  local.variant = local.studentId ? s : null;
  // An exercise without a state (its IK targets vary alone) leaves the page's joints as they are.
  ctx.set({ student: local.studentId || null, ...(s ? { q: s.q, qd: s.qd, qdd: s.qdd } : {}) }, "exercise");
}

/** The form's symbols as the checker takes them, or none (none typed, or not readable: the checks said so). */
function symbolsOf(text) {
  try {
    const symbols = parseSymbols(text);
    return symbols ? { symbols } : {};
  } catch {
    return {};
  }
}

/**
 * Items at the state checked right at another ID's variant are open again (a
 * new ID is another state); their answers stay, to check again.
 */
function reopenAtState(root, ctx) {
  const { local } = ctx;
  local.items.forEach((item, k) => {
    const asked = local.desc.items[k];
    // An IK item is asked at the student's own target where targets vary; any other, at their state.
    const ik = asked.quantity.kind === "ik";
    if (item.status !== "right" || (ik ? !local.desc.variants?.targetJoints : isSymbolic(asked, local.desc) || !local.desc.variants?.q && !local.desc.variants?.qd && !local.desc.variants?.qdd)) return;
    item.status = "open";
    item.report = "";
    const report = root.querySelector(`li[data-item="${k}"] [data-part="report"]`);
    if (report) report.innerHTML = "";
  });
}

/** The student's hand-in: every answer as typed (checked or not), each item's outcome, their name and ID, the time. */
function handIn(root, ctx, ex) {
  const local = progress(ctx);
  local.student = root.querySelector('[data-part="student"]')?.value ?? "";
  const items = local.items.map((i) => ({
    answer: i.form?.text ?? "", units: i.form?.units ?? "", theta: i.form?.theta ?? "",
    ...symbolsOf(i.form?.symbols),
    // A form kept from before the kit offered torque units, or left at the exercise's choice: the exercise's own.
    ...(i.form?.efforts === undefined ? {} : overExercise(effortOptions(i.form.efforts), local.desc)), outcome: i.status,
  }));
  return ex.handIn(local.student, local.studentId ?? "", new Date().toISOString(), items);
}

/**
 * Copies `text` (the summary, a hand-in) and says so (`done`, a string key);
 * where the clipboard is refused, it stands selected in the summary's field
 * for the reader to copy.
 */
async function copyText(root, ctx, text, done) {
  const field = root.querySelector('[data-part="summary-text"]');
  let key = done;
  try {
    await navigator.clipboard.writeText(text);
  } catch {
    field.value = text;
    field.select();
    key = "header.pressCopy";
  }
  root.querySelector('[data-part="copy-status"]').textContent = ctx.t(key);
}

/** The summary and its code, once the extra package has the exercise. */
async function updateSummary(root, ctx) {
  const local = progress(ctx);
  const field = root.querySelector('[data-part="summary-text"]');
  if (!field || !local.desc) return;
  local.student = root.querySelector('[data-part="student"]')?.value ?? "";
  try {
    const { ex } = await exerciseOf(ctx.state.exercise);
    field.value = ex.summary(local.items.map((i) => i.status), local.student);
  } catch (e) {
    field.value = e?.message || String(e);
  }
}

/** The exercise's state in the page's units: "q = (10°, 20°, …), q̇ = (…) °/s, q̈ = (…) °/s²". */
function stateText(ctx, s) {
  const { u, model } = ctx;
  const list = (v, rate) => `(${v.map((x, i) => {
    const j = jointUnit(u, model.joints[i].type);
    const unit = rate ? ` ${j.rate}${rate === 2 ? "²" : ""}` : j.unit === "°" ? "°" : ` ${j.unit}`;
    return `${fmt(j.show(x), u.si ? 4 : 1)}${unit}`;
  }).join(", ")})`;
  const zero = (v) => !v || v.every((x) => x === 0);
  const parts = [`q = ${list(s.q)}`];
  parts.push(`q̇ = ${zero(s.qd) ? "0" : list(s.qd, 1)}`, `q̈ = ${zero(s.qdd) ? "0" : list(s.qdd, 2)}`);
  return parts.join(", ");
}

/** The kit's value of item k, at the exercise's state (or the page's, for a symbolic item): after Reveal. */
function revealedHtml(ctx, item, robot, ex) {
  const { t } = ctx;
  const s = isSymbolic(item, ctx.local.desc) || !ctx.local.desc.state ? ctx.state : ex.variant(ctx.local.studentId || "");
  const state = { q: s.q, qd: s.qd ?? ctx.state.qd, qdd: s.qdd ?? ctx.state.qdd };
  const units = ctx.local.desc.options?.units ?? "m";
  // The checker's own expected values: an answer of zeros, checked at that one
  // state, in the exercise's own units, for what the student is asked (an IK
  // item at their own target).
  const efforts = pickUnits(ctx.local.desc.options);
  const k = ctx.local.desc.items.indexOf(item);
  const target = item.quantity.kind === "ik" && k >= 0 ? ex.target(k, ctx.local.studentId || "") : null;
  const quantity = target ? { kind: "ik", target: { mode: target.mode, position: target.position, rpy: target.rpy } } : item.quantity;
  const probe = robot.check(quantity, "0", { state, units, ...efforts });
  const answer = Array.from({ length: probe.rows }, () => Array(probe.cols).fill(0));
  const report = robot.check(quantity, answer, { state, units, ...efforts, tolerance: 1e-9 });
  const rows = [];
  for (let r = 1; r <= report.rows; r++) {
    const cells = [];
    for (let c = 1; c <= report.cols; c++) {
      const e = report.entries.find((x) => x.row === r && x.col === c);
      const x = e?.expected ?? (e?.status === "right" ? 0 : null);
      cells.push(x === null ? "<td></td>" : `<td data-value="${x}">${esc(sig(x, 6))}</td>`);
    }
    rows.push(`<tr>${cells.join("")}</tr>`);
  }
  const q = state.q.map((x, i) => fmt(jointUnit(ctx.u, ctx.model.joints[i].type).show(x), ctx.u.si ? 4 : 1)).join(", ");
  const torques = t(`check.efforts.${effortsOf(ctx.local.desc.options) || "consistent"}`);
  return `<p class="hint">${esc(t("exercise.revealedAt", { q: `${q}${ctx.u.si ? "" : "°"}`, units, torques }))}</p>
    <div class="scroll"><table class="grid revealed" data-part="revealed-value"><tbody>${rows.join("")}</tbody></table></div>`;
}

async function act(root, ctx, b) {
  const action = b.dataset.action;
  const local = ctx.local;
  if (action === "check" || action === "reveal") {
    const li = b.closest("li[data-item]");
    const k = Number(li.dataset.item);
    const item = local.items[k];
    item.form = saveForm(li);
    const out = li.querySelector('[data-part="report"]');
    try {
      const { ex, robot } = await exerciseOf(ctx.state.exercise);
      if (action === "check") {
        // A revealed item stays revealed: its value was shown.
        if (checkItem(ctx, ex, robot, li, k) && item.status === "open") item.status = "right";
        if (item.status === "revealed") out.insertAdjacentHTML("afterbegin", `<p class="hint" data-part="revealed-note">${esc(ctx.t("exercise.revealedNoCount"))}</p>`);
      } else {
        if (item.status === "open") item.status = "revealed";
        li.querySelector('[data-part="revealed"]').innerHTML = revealedHtml(ctx, local.desc.items[k], robot, ex);
      }
    } catch (e) {
      out.innerHTML = errorHtml(e?.message || String(e));
    }
    keep(local);
    updateSummary(root, ctx);
    ctx.set({}, "exercise"); // the panels draw what is no longer hidden
  } else if (action === "download-hand-in") {
    const { ex } = await exerciseOf(ctx.state.exercise);
    const h = handIn(root, ctx, ex);
    download(`${JSON.stringify(h, null, 1)}\n`, `hand-in-${(h.id || h.student || "exercise").replace(/[^\w.-]+/g, "_")}.json`, "application/json");
    root.querySelector('[data-part="copy-status"]').textContent = ctx.t("exercise.handInSaved");
  } else if (action === "copy-hand-in") {
    // The same JSON as the file, on one line: to paste into an LMS's answer box.
    const { ex } = await exerciseOf(ctx.state.exercise);
    await copyText(root, ctx, JSON.stringify(handIn(root, ctx, ex)), "exercise.handInCopied");
  } else if (await classAction(root, ctx, action)) {
    // the class tools' (exercise-class.js)
  } else if (action === "copy-summary") {
    await updateSummary(root, ctx);
    await copyText(root, ctx, root.querySelector('[data-part="summary-text"]').value, "exercise.copied");
  } else if (action === "handout") {
    printHandout(root, ctx);
  } else if (action === "state-from-page") {
    const { q, qd, qdd } = ctx.state;
    fillState(root, ctx, { q, qd, qdd });
  } else if (action === "add-item") {
    addItem(root, ctx);
  } else if (action === "remove-item") {
    local.draft.items.splice(Number(b.dataset.item), 1);
    updateCompose(root, ctx);
  } else if (action === "make-link") {
    await makeLink(root, ctx);
  } else if (action === "verify") {
    await verify(root, ctx);
  }
}

// ---- the instructor ------------------------------------------------------------

function buildCompose(root, ctx) {
  const { t, model, state, local } = ctx;
  root.dataset.mode = "compose";
  delete root.dataset.code;
  const n = model.joints.length;
  local.draft ||= { items: [] };
  if (local.draftModel !== model) {
    // Items of another arm do not fit this one.
    local.draftModel = model;
    local.draft.items = [];
  }
  local.kind ||= "link-transform";
  const id = local.id;
  const opts = (list, chosen, text = (x) => x) => list.map((x) => `<option value="${esc(x)}"${String(x) === String(chosen) ? " selected" : ""}>${esc(text(x))}</option>`).join("");
  const joints = [...Array(n).keys()].map((k) => k + 1);
  const frames = [0, ...joints];
  const { link } = stepGroup(ctx.results.rne(), state.step);
  const field = (kinds, html) => `<span class="compose-field" data-for="${kinds}">${html}</span>`;
  root.innerHTML = `<p class="hint">${esc(t("exercise.composeIntro"))}</p>
    <div class="row"><label for="${id}-title">${esc(t("exercise.title"))}</label>
      <input type="text" id="${id}-title" data-part="compose-title" size="32" value="${esc(local.draft.title ?? "")}"></div>
    <p data-part="compose-arm"></p>
    <div class="row">
      <label><input type="checkbox" data-part="compose-state" checked> ${esc(t("exercise.withState"))}</label>
      <label><input type="checkbox" data-part="compose-graded" checked> ${esc(t("exercise.gradedBox"))}</label>
      <label><span>${esc(t("exercise.vary"))}</span> <input type="text" inputmode="decimal" data-part="compose-vary" size="4" value="0"> °</label>
      <label><span>${esc(t("check.units"))}</span> <select data-part="compose-units">${opts(["mm", "m"], ctx.u.si ? "m" : "mm")}</select></label>
      <label><span>${esc(t("check.efforts"))}</span> <select data-part="compose-efforts">${opts(EFFORTS, "N m", (e) => t(`check.efforts.${e || "consistent"}`))}</select></label>
      <label><span>${esc(t("check.theta"))}</span> <select data-part="compose-theta">${opts(["joint", "dh"], "joint", (x) => t(x === "joint" ? "check.thetaJoint" : "check.thetaDh"))}</select></label>
    </div>
    <fieldset class="compose-state" data-part="state-editor"><legend>${esc(t("exercise.stateTitle"))}</legend>
      ${["q", "qd", "qdd"].map((k) => `<div class="row"><label><span>${esc(t(`exercise.state.${k}`, { unit: rateUnit(ctx, k) }))}</span>
        <input type="text" data-state="${k}" size="34" spellcheck="false"></label></div>`).join("")}
      <div class="row"><button type="button" data-action="state-from-page">${esc(t("exercise.stateFromPage"))}</button></div>
    </fieldset>
    <fieldset class="compose-item"><legend>${esc(t("exercise.newItem"))}</legend>
      <div class="row">
        <label><span>${esc(t("exercise.kind"))}</span> <select data-action="compose-kind">${opts(KINDS, local.kind, (k) => t(`exercise.kind.${k}`))}</select></label>
        ${field("link-transform", `<label><span>${esc(t("kin.joint"))}</span> <select data-param="joint">${opts(joints, state.joint || 1)}</select></label>`)}
        ${field("transform", `<label><span>${esc(t("check.from"))}</span> <select data-param="from">${opts(frames, 0, (f) => `{${f}}`)}</select></label>
          <label><span>${esc(t("check.to"))}</span> <select data-param="to">${opts([...joints, "tool"], "tool", (f) => `{${f === "tool" ? t("sym.tool") : f}}`)}</select></label>`)}
        ${field("link-transform transform", `<label><span>${esc(t("exercise.part"))}</span> <select data-param="part">${opts(["full", "rotation", "position"], "full", (p) => t(`exercise.part.${p}`))}</select></label>`)}
        ${field("jacobian", `<label><span>${esc(t("exercise.column"))}</span> <select data-param="column">${opts(["", ...joints], "", (c) => (c === "" ? t("exercise.allColumns") : String(c)))}</select></label>`)}
        ${field("rne", `<label><span>${esc(t("exercise.quantity"))}</span> <select data-param="quantity">${opts(RNE, "f", (q) => `${q} (${quantityTitle({ kind: "rne", quantity: q, link: 1 }, t).replace(/[⁰-⁹₀-₉¹²³]/g, "")})`)}</select></label>
          <label><span>${esc(t("exercise.link"))}</span> <select data-param="link">${opts(joints, link)}</select></label>`)}
        ${field("ik", `<span class="hint">${esc(t("exercise.ikTarget"))}</span>`)}
        <label><input type="checkbox" data-param="symbolic"> ${esc(t("exercise.symbolicBox"))}</label>
      </div>
      <div class="row"><label for="${id}-prompt">${esc(t("exercise.prompt"))}</label>
        <input type="text" id="${id}-prompt" data-param="prompt" size="32">
        <button type="button" data-action="add-item">${esc(t("exercise.add"))}</button></div>
    </fieldset>
    <ol class="compose-items" data-part="compose-items"></ol>
    <div class="row"><label><span>${esc(t("exercise.base"))}</span> <input type="url" data-part="compose-base" size="36"
      value="${esc(location.href.split("#")[0])}" spellcheck="false"></label></div>
    <div class="row"><button type="button" data-action="make-link">${esc(t("exercise.makeLink"))}</button>
      <button type="button" data-action="handout">${esc(t("exercise.handout"))}</button></div>
    <p class="status" data-part="compose-status" role="status"></p>
    <div class="row" data-part="link-row" hidden>
      <input type="text" readonly data-part="exercise-link" size="40" aria-label="${esc(t("exercise.linkLabel"))}">
      <a data-part="open-link" href="#">${esc(t("exercise.openAsStudent"))}</a>
    </div>
    <fieldset class="verify"><legend>${esc(t("exercise.verifyTitle"))}</legend>
      <p class="hint">${esc(t("exercise.verifyIntro"))}</p>
      <div class="row"><label><span>${esc(t("exercise.verifyLink"))}</span> <input type="text" data-part="verify-link" size="28"></label>
        <label><span>${esc(t("exercise.studentName"))}</span> <input type="text" data-part="verify-name" size="16"></label>
        <label><span>${esc(t("exercise.code"))}</span> <input type="text" data-part="verify-code" size="10" spellcheck="false"></label>
        <button type="button" data-action="verify">${esc(t("exercise.verify"))}</button></div>
      <p class="status" data-part="verify-status" role="status"></p>
    </fieldset>
    ${classHtml(t, id)}`;
  showKindFields(root, local.kind);
  // The state asked: the joints' q now, no rates unless the instructor sets them.
  const zeros = state.q.map(() => 0);
  fillState(root, ctx, { q: state.q, qd: local.draftState?.qd ?? zeros, qdd: local.draftState?.qdd ?? zeros });
  const symbolic = root.querySelector('[data-param="symbolic"]');
  symbolic.checked = ["link-transform", "transform"].includes(local.kind);
  updateCompose(root, ctx);
}

function showKindFields(root, kind) {
  for (const el of root.querySelectorAll(".compose-field")) el.hidden = !el.dataset.for.split(" ").includes(kind);
  const symbolic = root.querySelector('[data-param="symbolic"]');
  if (symbolic) {
    symbolic.checked = ["link-transform", "transform"].includes(kind);
    symbolic.closest("label").hidden = kind === "ik";
  }
}

function updateCompose(root, ctx) {
  const { t, local, state } = ctx;
  const steps = ctx.results.rne().steps;
  root.querySelector('[data-part="compose-arm"]').textContent = t("exercise.arm", {
    name: ctx.robot.name, custom: state.model === "custom",
  });
  root.querySelector('[data-part="compose-items"]').innerHTML = local.draft.items.map((item, k) =>
    `<li>${esc(itemTitle(item, t, steps))} <button type="button" data-action="remove-item" data-item="${k}" aria-label="${esc(t("exercise.removeLabel", { k: k + 1 }))}">${esc(t("exercise.remove"))}</button></li>`).join("");
}

/** The item the form describes, added to the draft. */
function addItem(root, ctx) {
  const { t, local, state } = ctx;
  const param = (name) => root.querySelector(`[data-param="${name}"]`);
  const kind = local.kind;
  const quantity = { kind };
  const part = param("part").value;
  if (kind === "link-transform") quantity.joint = Number(param("joint").value);
  if (kind === "transform") {
    quantity.from = Number(param("from").value);
    quantity.to = param("to").value === "tool" ? "tool" : Number(param("to").value);
  }
  if ((kind === "link-transform" || kind === "transform") && part !== "full") quantity.part = part;
  if (kind === "jacobian" && param("column").value) quantity.column = Number(param("column").value);
  if (kind === "rne") {
    quantity.quantity = param("quantity").value;
    quantity.link = Number(param("link").value);
  }
  let note = "";
  if (kind === "ik") {
    // The target in the state (the IK panel's), else the tool's pose now. The
    // tool's pose now is the pose at the exercise's state when it takes the
    // page's: its answer is then that state, printed to the student, and it
    // gives away the chains at the state; said so.
    const goal = state.target ?? ctx.rules.targetAtTool(state, "position+axis");
    quantity.target = { mode: goal.mode, position: goal.position, rpy: goal.rpy };
    if (!state.target) note = t("exercise.ikAtTool");
  }
  const item = { quantity, symbolic: kind !== "ik" && param("symbolic").checked };
  const prompt = param("prompt").value.trim();
  if (prompt) item.prompt = prompt;
  local.draft.items.push(item);
  param("prompt").value = "";
  updateCompose(root, ctx);
  const status = root.querySelector('[data-part="compose-status"]');
  status.textContent = note;
  status.className = note ? "status warn" : "status";
}

/** The unit of the state editor's line `k` (q, qd, qdd) in the page's units: "°", "°/s", "rad/s²". */
function rateUnit(ctx, k) {
  const a = ctx.u.si ? "rad" : "°";
  return { q: a, qd: `${a}/s`, qdd: `${a}/s²` }[k];
}

/** The state editor's fields from `s` (SI), each keeping its SI values while its text is as written. */
function fillState(root, ctx, s) {
  for (const k of ["q", "qd", "qdd"]) {
    const input = root.querySelector(`[data-state="${k}"]`);
    if (!input) continue;
    const text = s[k].map((x, i) => {
      const j = jointUnit(ctx.u, ctx.model.joints[i].type);
      return fieldText(j.show(x), ctx.u.si ? 6 : 3);
    }).join(", ");
    input.value = text;
    input.dataset.shown = text;
    input.dataset.si = JSON.stringify(s[k]);
  }
}

/** The state editor's state, SI; throws naming the line that is not one value per joint. */
function readState(root, ctx) {
  const out = {};
  for (const k of ["q", "qd", "qdd"]) {
    const input = root.querySelector(`[data-state="${k}"]`);
    if (input.value === input.dataset.shown) {
      out[k] = JSON.parse(input.dataset.si);
      continue;
    }
    const parts = input.value.split(/[,\s]+/).filter(Boolean).map((x) => Number(x.replace("−", "-")));
    const n = ctx.model.joints.length;
    if (parts.length !== n || parts.some((x) => !Number.isFinite(x))) {
      throw new Error(ctx.t("exercise.stateBad", { k: ctx.t(`exercise.state.${k}`, { unit: rateUnit(ctx, k) }), n }));
    }
    out[k] = parts.map((x, i) => jointUnit(ctx.u, ctx.model.joints[i].type).read(x));
  }
  return out;
}

/** The draft as the core's exercise description (src/check/exercise.rs). */
function description(root, ctx) {
  const { local, state } = ctx;
  const title = root.querySelector('[data-part="compose-title"]').value.trim();
  local.draft.title = title;
  const withState = root.querySelector('[data-part="compose-state"]').checked;
  const arm = state.model === "custom" ? JSON.parse(ctx.robot.toJson()) : state.model;
  const desc = {
    title, arm,
    options: {
      units: root.querySelector('[data-part="compose-units"]').value, theta: root.querySelector('[data-part="compose-theta"]').value,
      ...effortOptions(root.querySelector('[data-part="compose-efforts"]').value),
    },
    items: local.draft.items.map((i) => ({ ...i, symbolic: withState ? i.symbolic : i.quantity.kind !== "ik" })),
  };
  // Graded unless the instructor makes it practice (the core's default).
  if (!root.querySelector('[data-part="compose-graded"]').checked) desc.graded = false;
  const asked = withState ? readState(root, ctx) : null;
  if (asked) {
    desc.state = asked;
    local.draftState = asked;
  }
  // Each student's own q: the exercise's, ± the degrees asked, within the joints' limits (revolute joints).
  const vary = Number(root.querySelector('[data-part="compose-vary"]').value) || 0;
  if (withState && vary > 0) {
    const d = (vary * Math.PI) / 180;
    desc.variants = {
      q: ctx.model.joints.map((j, i) => (j.type === "revolute"
        ? [Math.max(ctx.limits[i][0], asked.q[i] - d), Math.min(ctx.limits[i][1], asked.q[i] + d)] : null)),
    };
  }
  // Each student's own IK targets too: the pose at the item's joint values, each ± the degrees asked.
  if (vary > 0 && desc.items.some((i) => i.quantity.kind === "ik")) {
    const d = (vary * Math.PI) / 180;
    desc.variants = { ...desc.variants, targetJoints: ctx.model.joints.map((j) => (j.type === "revolute" ? [-d, d] : null)) };
  }
  return desc;
}

/** The draft as a printable page, in a window of its own (the browser's print dialog makes the PDF). */
function printHandout(root, ctx) {
  const status = root.querySelector('[data-part="compose-status"]');
  try {
    if (!ctx.local.draft.items.length) throw new Error(ctx.t("exercise.noItems"));
    const desc = description(root, ctx);
    const line = desc.state ? ctx.t("exercise.state", { state: stateText(ctx, desc.state) }) : "";
    const w = window.open("", "_blank");
    if (!w) throw new Error(ctx.t("exercise.popupBlocked"));
    w.document.write(handoutHtml(ctx, desc, line));
    w.document.close();
    w.focus();
    w.print();
  } catch (e) {
    status.className = "status bad";
    status.textContent = e?.message || String(e);
  }
}

/** The link of the draft: the page's address with #exercise=... */
export function exerciseUrl(code, base = location.href) {
  const url = new URL(base);
  url.hash = `exercise=${code}`;
  return url.href;
}

async function makeLink(root, ctx) {
  const status = root.querySelector('[data-part="compose-status"]');
  const row = root.querySelector('[data-part="link-row"]');
  if (!ctx.local.draft.items.length) {
    status.className = "status bad";
    status.textContent = ctx.t("exercise.noItems");
    row.hidden = true;
    return;
  }
  try {
    const { Exercise } = await loadExtra();
    const ex = Exercise.fromJson(description(root, ctx));
    const url = exerciseUrl(ex.link(), root.querySelector('[data-part="compose-base"]').value || location.href);
    ex.free();
    root.querySelector('[data-part="exercise-link"]').value = url;
    root.querySelector('[data-part="open-link"]').href = url;
    root.querySelector('[data-part="verify-link"]').value = url;
    row.hidden = false;
    status.className = "status good";
    status.textContent = ctx.t("exercise.linkMade", { n: ctx.local.draft.items.length, chars: url.length });
  } catch (e) {
    status.className = "status bad";
    status.textContent = e?.message || String(e);
    row.hidden = true;
  }
}

async function verify(root, ctx) {
  const { t } = ctx;
  const value = (p) => root.querySelector(`[data-part="${p}"]`).value;
  const status = root.querySelector('[data-part="verify-status"]');
  try {
    const { Exercise } = await loadExtra();
    const ex = Exercise.fromLink(value("verify-link"));
    const outcome = ex.verify(value("verify-code"), value("verify-name"));
    if (outcome === null) {
      status.className = "status bad";
      status.textContent = t("exercise.notACode");
    } else {
      const items = (o) => outcome.map((x, k) => (x === o ? k + 1 : null)).filter((k) => k !== null);
      const [which, shown] = [items("right"), items("revealed")];
      status.className = "status good";
      status.textContent = t("exercise.verified", {
        right: which.length, n: outcome.length, which: which.join(", "), revealed: shown.length, shown: shown.join(", "),
      });
    }
    ex.free();
  } catch (e) {
    status.className = "status bad";
    status.textContent = e?.message || String(e);
  }
}

