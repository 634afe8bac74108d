// The model: preset picker, the D-H table and the links as editable grids (in
// the shown units), the base frame ^W T_0 (where frame {0} stands in the world),
// import and export of the model JSON. A change of convention asks whether to
// convert the arm (arm.toConvention: the same arm, a new table, shown beside the
// old one) or to read the same numbers in the other convention (another arm),
// with the tool's position each way. Every edit is checked,
// first here against ranges a robot arm can have (so 1e9 mm is refused with the
// range, in the unit it was typed in), then by the core (Robot.fromJson); a bad
// entry marks its cell with the message and the last good model stays.

import { registerPanel } from "./index.js";
import { esc, fieldText, fmt, parseNumber, sub } from "../format.js";
import { math, matrix, mi, mn, mo, mrow, pre } from "../mathml.js";
import { transformCells } from "./dh.js";
import { coreConstants } from "../session.js";
import { listenUrdf, urdfSection } from "../urdf-section.js";

const INERTIA = ["ixx", "iyy", "izz", "ixy", "ixz", "iyz"];

const toSi = (u, kind, x) => ({ angle: u.fromAng, length: u.fromLen, inertia: u.fromInert }[kind] || ((v) => v))(x);
const fromSi = (u, kind, x) => ({ angle: u.ang, length: u.len, inertia: u.inert }[kind] || ((v) => v))(x);
const digits = (u, kind) => (kind === "inertia" ? (u.si ? 10 : 4) : kind === "mass" ? 4 : u.si ? 6 : 3);

/** The range a cell's value must lie in (SI), or null: the core's own (StateRules.constants().modelLimits, read once). */
function rangeOf(ctx, kind) {
  const limits = coreConstants(ctx.rules).modelLimits;
  if (kind === "length") return [-limits.length, limits.length];
  if (kind === "mass") return [-Infinity, limits.mass]; // a mass <= 0 is the core's to refuse
  if (kind === "inertia") return [-limits.inertia, limits.inertia];
  return null;
}

export default registerPanel({
  name: "model",

  build(root, ctx) {
    const { t } = ctx;
    if (ctx.local.keepGrid && root.querySelector('[data-part="dh-table"]')) {
      // An edit in the grid itself: the cells keep what was typed (and the focus).
      ctx.local.keepGrid = false;
      refreshShown(root, ctx);
      drawBase(root, ctx, true);
      drawOther(root, ctx);
      showMessage(root, ctx);
      return;
    }
    ctx.local.keepGrid = false;
    const presets = ctx.Robot.presets().map((p) => `<option value="${esc(p)}">${esc(p)}</option>`).join("");
    root.innerHTML = `<div class="row">
        <label><span>${esc(t("model.preset"))}</span> <select data-action="preset">${presets}
          <option value="custom">${esc(t("model.edited"))}</option></select></label>
        <label><span>${esc(t("model.convention"))}</span> <select data-action="convention">
          <option value="modified">${esc(t("model.modified"))}</option><option value="standard">${esc(t("model.standard"))}</option></select></label>
      </div>
      <div class="convention-ask" data-part="convention-ask" role="group" hidden></div>
      <p class="note" data-part="model-note"></p>
      <div class="dh-pair">
        <div class="scroll" role="region" aria-label="${esc(t("model.dhTable"))}"><table class="grid" data-part="dh-table"></table></div>
        <div class="scroll dh-other" role="region" aria-label="${esc(t("model.otherTable"))}" data-part="dh-other" hidden></div>
      </div>
      <fieldset class="base-frame" data-part="base"></fieldset>
      <div class="scroll" role="region" aria-label="${esc(t("model.linksTable"))}"><table class="grid" data-part="link-table"></table></div>
      <p class="model-message" data-part="model-message" role="status" aria-live="polite"></p>
      <details class="io"><summary>${esc(t("model.io"))}</summary>
        <textarea data-part="model-json" rows="6" aria-label="${esc(t("model.json"))}" spellcheck="false"></textarea>
        <div class="row">
          <button type="button" data-action="export-json">${esc(t("model.export"))}</button>
          <button type="button" data-action="import-json">${esc(t("model.import"))}</button>
          <label><span>${esc(t("model.file"))}</span> <input type="file" data-action="import-file" accept=".json,application/json"></label>
        </div>
      </details>
      ${urdfSection(ctx)}`;
    drawGrids(root, ctx);
    drawBase(root, ctx, false);
    drawOther(root, ctx);
    showMessage(root, ctx);
  },

  update(root, ctx) {
    // The grids follow the model (build); only the preset shown follows the state.
    root.querySelector('[data-action="preset"]').value = ctx.state.model;
  },

  listen(root, ctx) {
    listenUrdf(root, ctx);
    root.addEventListener("change", async (e) => {
      const el = e.target;
      const action = el.dataset.action;
      if (action === "preset" && el.value !== "custom") {
        ctx.local.message = null;
        ctx.local.pair = null;
        ctx.loadModel(ctx.Robot.preset(el.value), { name: el.value });
      } else if (action === "convention") {
        askConvention(root, ctx, el.value);
      } else if (el.matches("[data-place], [data-base]")) {
        tryEdit(root, ctx);
      } else if (action === "import-file" && el.files[0]) {
        const text = await el.files[0].text();
        root.querySelector('[data-part="model-json"]').value = text;
        tryJson(root, ctx, text, el.files[0].name);
      }
    });
    root.addEventListener("click", (e) => {
      const action = e.target.closest?.("button[data-action]")?.dataset.action;
      const box = root.querySelector('[data-part="model-json"]');
      if (action === "convert" || action === "reinterpret" || action === "keep-convention") {
        answerConvention(root, ctx, action);
      } else if (action === "use-other") {
        useOther(ctx);
      } else if (action === "hide-other") {
        ctx.local.pair = null;
        drawOther(root, ctx);
      } else if (action === "export-json") {
        box.value = ctx.robot.toJson();
        const a = document.createElement("a");
        a.href = URL.createObjectURL(new Blob([box.value], { type: "application/json" }));
        a.download = `${ctx.robot.name}.json`;
        a.click();
        URL.revokeObjectURL(a.href);
      } else if (action === "import-json") {
        tryJson(root, ctx, box.value, null);
      }
    });
  },
});

/** The message under the grids, kept so a change of language redraws it. */
function showMessage(root, ctx) {
  const m = ctx.local.message;
  const box = root.querySelector('[data-part="model-message"]');
  box.textContent = m ? m.text(ctx.t) : "";
  box.classList.toggle("bad", Boolean(m?.bad));
  box.classList.toggle("warn", Boolean(m?.warn));
}

function say(root, ctx, message) {
  ctx.local.message = message;
  showMessage(root, ctx);
}

/** Loads a model JSON; `what` is the file's name, or null for the pasted text. */
function tryJson(root, ctx, text, what) {
  const name = (t) => (what === null ? t("model.pasted") : what);
  try {
    const robot = ctx.Robot.fromJson(text);
    ctx.local.message = { text: (t) => t("model.loaded", { what: name(t) }) };
    ctx.loadModel(robot, { name: "custom" });
  } catch (e) {
    // The core's message stays as it wrote it (English).
    say(root, ctx, { text: (t) => `${name(t)}: ${e.message}`, bad: true });
  }
}

/** The model the grids say, and the problems found before the core sees it. */
function gridModel(root, ctx) {
  const { u, t } = ctx;
  const model = ctx.robot.model();
  const problems = [];
  readBase(root, ctx, model, problems);
  for (const cell of root.querySelectorAll("[data-place]")) {
    const place = cell.dataset.place;
    const [, group, i, field, k] = /^(joints|links)\[(\d+)\]\.(\w+)(?:\[(\d+)\])?$/.exec(place);
    const row = model[group][Number(i)];
    let value;
    if (cell.tagName === "SELECT") {
      value = cell.value;
    } else if (cell.value === cell.dataset.shown) {
      continue; // untouched: keep the model's own SI value, unrounded
    } else {
      const x = parseNumber(cell.value);
      const kind = cell.dataset.kind;
      const range = rangeOf(ctx, kind);
      if (x !== null && range && (toSi(u, kind, x) < range[0] || toSi(u, kind, x) > range[1])) {
        const [lo, hi] = range.map((r) => (Number.isFinite(r) ? fmt(fromSi(u, kind, r), 0) : "…"));
        problems.push(`${place}: ${t("model.outOfRange", { value: cell.value, lo, hi, unit: unitOf(u, kind) })}`);
        continue;
      }
      // Not a number: the text goes to the core, which says what is wrong with it.
      value = x === null ? cell.value : toSi(u, kind, x);
    }
    if (k === undefined) row[field] = value; else row[field][Number(k)] = value;
  }
  // Limits in the unit they were typed in.
  model.joints.forEach((j, i) => {
    if (typeof j.lower === "number" && typeof j.upper === "number" && j.lower > j.upper) {
      const kind = j.type === "prismatic" ? "length" : "angle";
      const show = (x) => `${fieldText(fromSi(u, kind, x), digits(u, kind))}${kind === "angle" && !u.si ? "°" : ` ${unitOf(u, kind)}`}`;
      problems.push(`joints[${i}].lower: ${t("model.limitsCrossed", { lower: show(j.lower), upper: show(j.upper) })}`);
    }
  });
  return { model, problems };
}

const unitOf = (u, kind) => ({ angle: u.angle, length: u.length, inertia: u.inertia, mass: "kg" }[kind] || "");

function tryEdit(root, ctx) {
  clearMarks(root);
  const { model, problems } = gridModel(root, ctx);
  if (problems.length) {
    markProblems(root, ctx, problems.join("; "));
    return;
  }
  try {
    const robot = ctx.Robot.fromJson(JSON.stringify(model));
    ctx.local.message = null;
    ctx.local.keepGrid = true;
    ctx.local.pair = null; // an edited arm is no longer the arm beside it
    ctx.loadModel(robot, { name: "custom", keepState: true });
  } catch (e) {
    markProblems(root, ctx, e.message);
  }
}

function clearMarks(root) {
  for (const c of root.querySelectorAll("[aria-invalid]")) {
    c.removeAttribute("aria-invalid");
    c.removeAttribute("aria-describedby");
  }
  for (const m of root.querySelectorAll(".cell-message")) m.remove();
}

/** Puts each problem ("joints[1].alpha: not a finite number ...") at its cell. */
function markProblems(root, ctx, text) {
  let n = 0;
  for (const problem of text.split("; ")) {
    const colon = problem.indexOf(": ");
    let place = colon > 0 ? problem.slice(0, colon) : "";
    // "links[0].inertia (ixy)" names a component of the inertia.
    const named = /^(links\[\d+\]\.inertia) \((\w+)\)$/.exec(place);
    if (named) place = `${named[1]}[${INERTIA.indexOf(named[2])}]`;
    let cells = [...root.querySelectorAll(`[data-place="${CSS.escape(place)}"], [data-base="${CSS.escape(place)}"]`)];
    if (!cells.length && place) cells = [...root.querySelectorAll(`[data-place^="${CSS.escape(place)}["]`)];
    for (const cell of cells) {
      const id = `cell-message-${n++}`;
      cell.setAttribute("aria-invalid", "true");
      cell.setAttribute("aria-describedby", id);
      const m = document.createElement("span");
      m.className = "cell-message";
      m.id = id;
      m.setAttribute("role", "alert");
      m.textContent = problem;
      cell.after(m);
    }
  }
  say(root, ctx, { text: (t) => t("model.notApplied", { problems: text }), bad: true });
}

/** Each cell's shown text of the model's own value, so untouched cells keep the unrounded SI value. */
function refreshShown(root, ctx) {
  const model = ctx.model;
  root.querySelector('[data-action="preset"]').value = "custom";
  for (const c of root.querySelectorAll("input[data-place]")) {
    const [, group, i, field, k] = /^(joints|links)\[(\d+)\]\.(\w+)(?:\[(\d+)\])?$/.exec(c.dataset.place);
    const v = model[group][Number(i)][field];
    const value = k === undefined ? v : v[Number(k)];
    const text = fieldText(fromSi(ctx.u, c.dataset.kind, value), digits(ctx.u, c.dataset.kind));
    if (c.value === c.dataset.shown || Number(c.value) === Number(text)) c.value = text;
    c.dataset.shown = text;
  }
}

function cell(place, kind, value, label, u) {
  const text = kind === "text" ? value : fieldText(fromSi(u, kind, value), digits(u, kind));
  return `<input type="text" inputmode="decimal" spellcheck="false" data-place="${place}" data-kind="${kind}"
    value="${esc(text)}" data-shown="${esc(text)}" aria-label="${esc(label)}" size="6">`;
}

/** Column order as each convention writes its row: [field, symbol, index offset, kind]. */
function dhColumns(modified) {
  return modified
    ? [["alpha", "α", -1, "angle"], ["a", "a", -1, "length"], ["theta", "θ", 0, "angle"], ["d", "d", 0, "length"]]
    : [["theta", "θ", 0, "angle"], ["d", "d", 0, "length"], ["a", "a", 0, "length"], ["alpha", "α", 0, "angle"]];
}

/**
 * The D-H table of `model` as HTML: editable cells, or (`editable` false) the
 * values as text, for the table of the same arm in the other convention.
 */
function dhTableHtml(model, ctx, { editable, caption }) {
  const { t, u } = ctx;
  const modified = model.convention === "modified";
  const ang = `(${u.angle})`;
  const len = `(${u.length})`;
  const cols = dhColumns(modified);
  const head = cols.map(([, sym, off, kind]) =>
    `<th scope="col">${sym}<sub>i${off ? "−1" : ""}</sub> ${kind === "angle" ? ang : len}</th>`).join("");
  const shown = (kind, x) => esc(fieldText(fromSi(u, kind, x), digits(u, kind)));
  const rows = model.joints.map((j, i) => {
    const prism = j.type === "prismatic";
    const limKind = prism ? "length" : "angle";
    const value = (field, kind, label) => (editable ? cell(`joints[${i}].${field}`, kind, j[field], label, u) : shown(kind, j[field]));
    const cells = cols.map(([field, sym, off, kind]) =>
      `<td>${value(field, kind, t("model.jointParam", { i: i + 1, sym: `${sym}${sub(i + 1 + off)}` }))}</td>`).join("");
    const type = editable
      ? `<select data-place="joints[${i}].type" aria-label="${esc(t("model.jointType", { i: i + 1 }))}">
        <option value="revolute"${prism ? "" : " selected"}>${esc(t("model.revolute"))}</option>
        <option value="prismatic"${prism ? " selected" : ""}>${esc(t("model.prismatic"))}</option></select>`
      : esc(t(prism ? "model.prismatic" : "model.revolute"));
    return `<tr><th scope="row">${i + 1}</th>
      <td>${type}</td>
      ${cells}
      <td>${value("lower", limKind, t("model.jointLower", { i: i + 1 }))}</td>
      <td>${value("upper", limKind, t("model.jointUpper", { i: i + 1 }))}</td></tr>`;
  }).join("");
  return `<caption>${caption}</caption>
    <thead><tr><th scope="col">i</th><th scope="col">${esc(t("model.type"))}</th>${head}
    <th scope="col">${esc(t("model.lower"))} ${ang}/${len}</th><th scope="col">${esc(t("model.upper"))}</th></tr></thead>
    <tbody>${rows}</tbody>`;
}

/** The grids from the model. */
function drawGrids(root, ctx) {
  const { t, u } = ctx;
  const model = ctx.model;
  root.querySelector('[data-action="preset"]').value = ctx.state.model;
  root.querySelector('[data-action="convention"]').value = model.convention;
  const modified = model.convention === "modified";
  const len = `(${u.length})`;
  root.querySelector('[data-part="dh-table"]').innerHTML = dhTableHtml(model, ctx, {
    editable: true, caption: t("model.dhCaptionHtml", { modified }),
  });
  const linkRows = model.links.map((l, i) => {
    const com = l.com.map((x, k) => `<td>${cell(`links[${i}].com[${k}]`, "length", x,
      t("model.linkCom", { i: i + 1, axis: "xyz"[k] }), u)}</td>`).join("");
    const inertia = l.inertia.map((x, k) => `<td>${cell(`links[${i}].inertia[${k}]`, "inertia", x,
      t("model.linkInertia", { i: i + 1, part: INERTIA[k] }), u)}</td>`).join("");
    return `<tr><th scope="row">${i + 1}</th>
      <td>${cell(`links[${i}].mass`, "mass", l.mass, t("model.linkMass", { i: i + 1 }), u)}</td>${com}${inertia}</tr>`;
  }).join("");
  root.querySelector('[data-part="link-table"]').innerHTML = `<caption>${esc(t("model.linksCaption"))}</caption>
    <thead><tr><th scope="col">i</th><th scope="col">m (kg)</th>
    <th scope="col">x<sub>C</sub> ${len}</th><th scope="col">y<sub>C</sub> ${len}</th><th scope="col">z<sub>C</sub> ${len}</th>
    ${INERTIA.map((n) => `<th scope="col">I<sub>${n.slice(1)}</sub> (${u.inertia})</th>`).join("")}</tr></thead>
    <tbody>${linkRows}</tbody>`;
  root.querySelector('[data-part="model-note"]').textContent = ctx.state.model === "custom"
    ? model.note || "" : ctx.t(`preset.${ctx.state.model}`, { note: model.note || "" });
}

// ---- the base frame ^W T_0 --------------------------------------------------

const BASE_FIELDS = [["x", "length"], ["y", "length"], ["z", "length"], ["roll", "angle"], ["pitch", "angle"], ["yaw", "angle"]];

/** The base's position (m) and roll-pitch-yaw angles (rad, Craig (2.66); the core's). */
function baseParts(ctx, base) {
  const rotation = [0, 1, 2].flatMap((r) => base[r].slice(0, 3));
  const [roll, pitch, yaw] = ctx.Robot.rpyFromRotation(rotation);
  return { x: base[0][3], y: base[1][3], z: base[2][3], roll, pitch, yaw };
}

const isIdentity = (m) => m.every((row, r) => row.every((x, c) => x === (r === c ? 1 : 0)));

/**
 * The base frame's fields (x, y, z in the shown length; roll, pitch, yaw in the
 * shown angle, X-Y-Z fixed angles as the IK target's) and the matrix ^W T_0 they
 * make. `keep`: an edit in these fields is being applied, keep what was typed.
 */
function drawBase(root, ctx, keep) {
  const { t, u } = ctx;
  const box = root.querySelector('[data-part="base"]');
  const base = ctx.model.base;
  const parts = baseParts(ctx, base);
  if (!keep || !box.querySelector("[data-base]")) {
    const fields = BASE_FIELDS.map(([name, kind]) => `<label><span>${esc(t(`model.base.${name}`))}</span>
      ${cell(`base.${name}`, kind, parts[name], t("model.baseField", { name: t(`model.base.${name}`), unit: unitOf(u, kind) }), u)
        .replace("data-place=", "data-base=")}<span class="unit">${esc(unitOf(u, kind))}</span></label>`).join("");
    box.innerHTML = `<legend>${esc(t("model.baseTitle"))}</legend>
      <p class="hint">${esc(t("model.baseHint"))}</p>
      <div class="row base-fields">${fields}</div>
      <div class="base-matrix" data-part="base-matrix"></div>`;
  } else {
    for (const c of box.querySelectorAll("input[data-base]")) {
      const name = c.dataset.base.slice(5);
      const text = fieldText(fromSi(u, c.dataset.kind, parts[name]), digits(u, c.dataset.kind));
      if (c.value === c.dataset.shown || Number(c.value) === Number(text)) c.value = text;
      c.dataset.shown = text;
    }
  }
  const lhs = pre(mi("T"), mi("W"), "<none/>", mn("0"));
  const flat = base.flat();
  box.querySelector('[data-part="base-matrix"]').innerHTML = `${math(mrow(lhs, mo("="), matrix(transformCells(flat, u))))}
    <p class="hint" data-part="base-state">${esc(t(isIdentity(base) ? "model.baseIdentity" : "model.baseDrawn"))}</p>`;
}

/** The base the fields say, into `model.base` (SI); problems for fields that are not numbers. */
function readBase(root, ctx, model, problems) {
  const cells = [...root.querySelectorAll("input[data-base]")];
  if (!cells.some((c) => c.value !== c.dataset.shown)) return; // untouched: the model's own base
  const parts = baseParts(ctx, model.base);
  for (const c of cells) {
    if (c.value === c.dataset.shown) continue;
    const x = parseNumber(c.value);
    if (x === null) {
      problems.push(`${c.dataset.base}: ${ctx.t("notNumber")}`);
      continue;
    }
    const si = toSi(ctx.u, c.dataset.kind, x);
    const range = rangeOf(ctx, c.dataset.kind);
    if (range && (si < range[0] || si > range[1])) {
      const [lo, hi] = range.map((r) => fmt(fromSi(ctx.u, c.dataset.kind, r), 0));
      problems.push(`${c.dataset.base}: ${ctx.t("model.outOfRange", { value: c.value, lo, hi, unit: unitOf(ctx.u, c.dataset.kind) })}`);
      continue;
    }
    parts[c.dataset.base.slice(5)] = si;
  }
  // R = RotZ(yaw) RotY(pitch) RotX(roll), Craig (2.64): the core's.
  const r = ctx.Robot.rotationFromRpy([parts.roll, parts.pitch, parts.yaw]);
  model.base = [
    [r[0], r[1], r[2], parts.x],
    [r[3], r[4], r[5], parts.y],
    [r[6], r[7], r[8], parts.z],
    [0, 0, 0, 1],
  ];
}

// ---- changing the convention -------------------------------------------------

/** The tool's position (m) of `robot` at the state's q. */
const toolAt = (robot, q) => {
  const m = robot.fk(q).tool;
  return [m[3], m[7], m[11]];
};

const pointText = (u, p) => `(${p.map((x) => fmt(u.len(x), u.si ? 4 : 1)).join(", ")}) ${u.length}`;

/**
 * The reader chose `convention` in the picker: ask whether to convert the arm
 * (the default: the same arm, a new table) or read the numbers in the other
 * convention (another arm), with where the tool goes each way.
 */
function askConvention(root, ctx, convention) {
  const { t, u } = ctx;
  const box = root.querySelector('[data-part="convention-ask"]');
  const from = ctx.model.convention;
  if (convention === from) {
    box.hidden = true;
    return;
  }
  const q = ctx.state.q;
  const now = toolAt(ctx.robot, q);
  let converted = null;
  let reread = null;
  let convertedProblem = "";
  let rereadProblem = "";
  try {
    converted = ctx.robot.toConvention(convention);
  } catch (e) {
    convertedProblem = e.message;
  }
  try {
    const model = ctx.robot.model();
    model.convention = convention;
    reread = ctx.Robot.fromJson(JSON.stringify(model));
  } catch (e) {
    rereadProblem = e.message;
  }
  ctx.local.asked = { convention, converted, reread, from };
  const name = (c) => t(c === "modified" ? "model.modified" : "model.standard");
  const option = (action, robot, problem, title, what) => {
    const where = robot ? t(what, { now: pointText(u, now), then: pointText(u, toolAt(robot, q)) }) : problem;
    return `<li><button type="button" data-action="${action}"${robot ? "" : " disabled"}>${esc(title)}</button>
      <span class="hint" data-part="${action}-tool">${esc(where)}</span></li>`;
  };
  box.innerHTML = `<p><strong>${esc(t("model.askTitle", { from: name(from), to: name(convention) }))}</strong></p>
    <ul class="choices">
      ${option("convert", converted, convertedProblem, t("model.convert"), "model.convertTool")}
      ${option("reinterpret", reread, rereadProblem, t("model.reinterpret"), "model.reinterpretTool")}
      <li><button type="button" data-action="keep-convention">${esc(t("model.keepConvention", { from: name(from) }))}</button></li>
    </ul>`;
  box.hidden = false;
  box.setAttribute("aria-label", t("model.askTitle", { from: name(from), to: name(convention) }));
  (box.querySelector('[data-action="convert"]:not([disabled])') || box.querySelector("button"))?.focus();
}

function answerConvention(root, ctx, action) {
  const asked = ctx.local.asked;
  const box = root.querySelector('[data-part="convention-ask"]');
  box.hidden = true;
  box.innerHTML = "";
  ctx.local.asked = null;
  if (!asked || action === "keep-convention") {
    root.querySelector('[data-action="convention"]').value = ctx.model.convention;
    root.querySelector('[data-action="convention"]').focus();
    return;
  }
  const { t, u } = ctx;
  const q = ctx.state.q;
  const before = pointText(u, toolAt(ctx.robot, q));
  const name = (c) => t(c === "modified" ? "model.modified" : "model.standard");
  if (action === "convert") {
    const after = pointText(u, toolAt(asked.converted, q));
    // The old table stays beside the new one: the same arm, written both ways.
    ctx.local.pair = { json: ctx.robot.toJson(), showing: asked.converted.toJson() };
    ctx.local.message = { text: (tt) => tt("model.converted", { from: name(asked.from), to: name(asked.convention), before, after }) };
    ctx.loadModel(asked.converted, { name: "custom", keepState: true });
  } else {
    const after = pointText(u, toolAt(asked.reread, q));
    ctx.local.pair = null;
    ctx.local.message = { text: (tt) => tt("model.reinterpreted", { to: name(asked.convention), before, after }), warn: true };
    ctx.loadModel(asked.reread, { name: "custom", keepState: true });
  }
}

/** The table the arm had before a conversion, beside the one it has now (the same arm). */
function drawOther(root, ctx) {
  const box = root.querySelector('[data-part="dh-other"]');
  const pair = ctx.local.pair;
  // Only while the arm shown is the one converted to (not after an edit, a preset, a link).
  if (!pair || pair.showing !== ctx.robot.toJson()) {
    box.hidden = true;
    box.innerHTML = "";
    return;
  }
  const { t } = ctx;
  const other = JSON.parse(pair.json);
  const modified = other.convention === "modified";
  box.innerHTML = `<table class="grid" data-part="dh-other-table">${dhTableHtml(other, ctx, {
    editable: false, caption: esc(t("model.otherCaption", { modified })),
  })}</table>
    <p class="row"><button type="button" data-action="use-other">${esc(t("model.useOther", { modified }))}</button>
      <button type="button" data-action="hide-other">${esc(t("model.hideOther"))}</button></p>`;
  box.hidden = false;
}

/** Draws the other table's frames: the arm in that convention becomes the one shown, the two tables swap. */
function useOther(ctx) {
  const pair = ctx.local.pair;
  if (!pair) return;
  const robot = ctx.Robot.fromJson(pair.json);
  ctx.local.pair = { json: ctx.robot.toJson(), showing: robot.toJson() };
  ctx.local.message = null;
  ctx.loadModel(robot, { name: "custom", keepState: true });
}
