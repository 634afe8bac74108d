// What the "Check my derivation" boxes and an exercise's items share: the
// answer form (the text, how it is read), the report of arm.check drawn as the
// typed matrix with each entry marked right, wrong or unparsed, its hints and
// the state where an entry differs, and the LittleRA document's own matrices
// (the demonstration). The checking itself is the core's (src/check/), in the
// extra package (web/ui/extra.js), fetched the first time a box checks.

import { esc, sig } from "../format.js";

/**
 * The LittleRA document's ³₄T and ⁴₅T exactly as its author typed them
 * (tests/fixtures/littlera_document.tex): ³₄T is wrong at (3,3) alone, ⁴₅T at
 * (1,4), (2,4) and (3,4) alone (shared/seed/NOTES.md).
 */
export const DOCUMENT = {
  4: String.raw`{}^3_4T = Rot(x, -180)Trans(95, 0, 0)Rot(z, \theta_4(-90))Trans(0, 0, 0) = \begin{pmatrix} s\theta_4 & c\theta_4 & 0 & 95 \\ c\theta_4 & -s\theta_4 & 0 & 0 \\ 0 & 0 & 1 & 0 \\ 0 & 0 & 0 & 1 \end{pmatrix}`,
  5: String.raw`{}^4_5T = Rot(x, -90)Trans(70, 0, 0)Rot(z, \theta_5(90))Trans(10, 0, 0) = \begin{pmatrix} -s\theta_5 & -c\theta_5 & 0 & 70 - 10s\theta_5 \\ 0 & 0 & 1 & 0 \\ -c\theta_5 & s\theta_5 & 0 & -10c\theta_5 \\ 0 & 0 & 0 & 1 \end{pmatrix}`,
};

/** The document's notation for Newton-Euler: ω_i the joint rate, ψ_i its acceleration. */
export const DOCUMENT_SYMBOLS = String.raw`\omega_i = qd_i; \psi_i = qdd_i`;

/**
 * The form's HTML: the answer's text area, the length unit, how θ reads, the
 * student's own symbols, and the Check button (plus `buttons`, HTML). `id`
 * makes the labels' ids unique in the page; `units` is the default unit.
 */
export function answerForm(t, { id, units = "mm", label, buttons = "", theta = "joint", symbols = "", efforts = "N m" }) {
  const opt = (value, text, chosen) => `<option value="${value}"${value === chosen ? " selected" : ""}>${esc(text)}</option>`;
  const effortOptions = EFFORTS.map((e) => opt(e, t(`check.efforts.${e || "consistent"}`), efforts)).join("");
  return `<label class="answer-label" for="${id}-text">${esc(label)}</label>
    <textarea id="${id}-text" data-part="answer" rows="4" spellcheck="false" autocomplete="off"
      placeholder="${esc(t("check.placeholder"))}"></textarea>
    <div class="row check-options">
      <label><span>${esc(t("check.units"))}</span> <select data-option="units">${opt("mm", "mm", units)}${opt("m", "m", units)}</select></label>
      <label><span>${esc(t("check.theta"))}</span> <select data-option="theta">${opt("joint", t("check.thetaJoint"), theta)}${opt("dh", t("check.thetaDh"), theta)}</select></label>
      <label><span>${esc(t("check.efforts"))}</span> <select data-option="efforts">${effortOptions}</select></label>
      <label class="symbols"><span>${esc(t("check.symbols"))}</span> <input type="text" data-option="symbols" size="22" value="${esc(symbols)}"
        placeholder="\\omega_i = qd_i; \\psi_i = qdd_i" spellcheck="false"></label>
    </div>
    <div class="row"><button type="button" data-action="check">${esc(t("check.check"))}</button>${buttons}</div>
    <div class="check-report" data-part="report" aria-live="polite"></div>`;
}

/**
 * The units of dynamics a form offers (src/check/dynamics_units.rs), named by
 * the torque's: with N·m or kg·cm the rest is SI (N, m/s, m/s², kg·m²), with
 * N·mm forces are in N and the rest follows the lengths; "" keeps every one
 * consistent with the lengths.
 */
export const EFFORTS = ["N m", "N mm", "kg cm", ""];

const SI_REST = { force: "N", velocity: "m/s", acceleration: "m/s²", inertia: "kg m²" };
const CONSISTENT = { torque: "consistent", force: "consistent", velocity: "consistent", acceleration: "consistent", inertia: "consistent" };

/** The options `torque`, `force`, `velocity`, `acceleration`, `inertia` of a form's choice ("": consistent with the lengths, said so over an exercise's own). */
export function effortOptions(choice) {
  if (!choice) return { ...CONSISTENT };
  return choice === "N mm" ? { ...CONSISTENT, torque: choice, force: "N" } : { ...CONSISTENT, ...SI_REST, torque: choice };
}

/** The form's choice for options that say `torque` (an exercise's): "" where they say none. */
export function effortsOf(options) {
  return options?.torque && options.torque !== "consistent" ? options.torque : "";
}

/**
 * The student's symbols as arm.check takes them: a JSON object, or
 * `name = expression` pairs between semicolons or on their own lines.
 */
export function parseSymbols(text) {
  const s = String(text || "").trim();
  if (!s) return undefined;
  if (s.startsWith("{")) return JSON.parse(s);
  const out = {};
  for (const pair of s.split(/[;\n]/)) {
    if (!pair.trim()) continue;
    const k = pair.indexOf("=");
    if (k < 1) throw new Error(`symbols: “${pair.trim()}” is not name = expression`);
    out[pair.slice(0, k).trim()] = pair.slice(k + 1).trim();
  }
  return out;
}

/** The form's answer and options (units, theta, symbols) as arm.check reads them. */
export function readForm(box) {
  const value = (name) => box.querySelector(`[data-option="${name}"]`)?.value;
  const options = { units: value("units") || "mm", theta: value("theta") || "joint", ...effortOptions(value("efforts") ?? "") };
  const symbols = parseSymbols(value("symbols"));
  if (symbols) options.symbols = symbols;
  return { text: box.querySelector('[data-part="answer"]').value, options };
}

/** The form's fields from what the panel keeps (`saved`: { text, units, theta, symbols }). */
export function fillForm(box, saved) {
  if (!saved) return;
  box.querySelector('[data-part="answer"]').value = saved.text ?? "";
  for (const name of ["units", "theta", "symbols", "efforts"]) {
    const el = box.querySelector(`[data-option="${name}"]`);
    if (el && saved[name] !== undefined) el.value = saved[name];
  }
}

/** What the form holds now, to be kept across a rebuild of the panel. */
export function saveForm(box) {
  const value = (name) => box.querySelector(`[data-option="${name}"]`)?.value;
  return { text: box.querySelector('[data-part="answer"]').value, units: value("units"), theta: value("theta"), symbols: value("symbols"), efforts: value("efforts") };
}

const MARK = { right: "✓", wrong: "✗", unparsed: "?" };

/** A state as the reader reads it: "q = (−31.9°, 110.0°, ...)" is the core's message; this is for the table's title. */
function entryLine(e, t) {
  const where = t("check.at", { row: e.row, col: e.col });
  const status = t(`check.${e.status}`);
  const parts = [`${where}: ${status}`];
  if (e.message) parts.push(e.message);
  return parts.join(t("colon"));
}

/**
 * The report as HTML: a line with the count, the typed matrix with each entry
 * marked (✓ right, ✗ wrong, ? unparsed; colour is never the only sign), then
 * each entry that is not right with what was expected, the state where it
 * differs and the hint, and the notes on the whole answer.
 */
export function reportHtml(report, t) {
  const entries = report.entries;
  const wrong = entries.filter((e) => e.status === "wrong").length;
  const unparsed = entries.filter((e) => e.status === "unparsed").length;
  const head = report.allRight
    ? `<p class="status good" data-part="verdict" data-all-right="true">${esc(t("check.allRight", { n: entries.length, title: report.title }))}</p>`
    : `<p class="status bad" data-part="verdict" data-all-right="false">${esc(t("check.someWrong", { n: entries.length, wrong, unparsed, title: report.title }))}</p>`;
  const rows = [];
  for (let r = 1; r <= report.rows; r++) {
    const cells = [];
    for (let c = 1; c <= report.cols; c++) {
      const e = entries.find((x) => x.row === r && x.col === c);
      if (!e) {
        cells.push("<td></td>");
        continue;
      }
      const label = `${t(`check.${e.status}`)}: ${e.text}`;
      cells.push(`<td class="entry ${e.status}" data-row="${r}" data-col="${c}" data-status="${e.status}" title="${esc(entryLine(e, t))}">` +
        `<span class="mark" aria-hidden="true">${MARK[e.status]}</span> <code>${esc(e.text)}</code><span class="sr-only"> (${esc(label)})</span></td>`);
    }
    rows.push(`<tr>${cells.join("")}</tr>`);
  }
  const grid = `<div class="scroll"><table class="grid check-grid" aria-label="${esc(t("check.gridLabel", { title: report.title }))}"><tbody>${rows.join("")}</tbody></table></div>`;
  const details = entries.filter((e) => e.status !== "right").map((e) => {
    const values = e.status === "wrong" && e.expected !== null && e.got !== null
      ? ` <span class="values">${esc(t("check.values", { expected: sig(e.expected, 6), got: sig(e.got, 6) }))}</span>` : "";
    const hint = e.hint ? `<br><span class="hint-line" data-part="hint">${esc(t("check.hint"))}${esc(t("colon"))}${esc(e.hint)}</span>` : "";
    return `<li data-row="${e.row}" data-col="${e.col}" data-status="${e.status}"><strong>${esc(t("check.at", { row: e.row, col: e.col }))}</strong> ` +
      `${esc(t(`check.${e.status}`))}${values}<br><span class="message">${esc(e.message)}</span>${hint}</li>`;
  }).join("");
  const notes = report.notes.map((n) => `<li>${esc(n)}</li>`).join("");
  return `${head}${grid}${details ? `<ul class="check-details">${details}</ul>` : ""}` +
    `${notes ? `<p class="hint">${esc(t("check.notes"))}</p><ul class="check-notes">${notes}</ul>` : ""}`;
}

/** An error of the checker (a bad option, the package not loading) as the report's place shows it. */
export const errorHtml = (message) => `<p class="status bad" data-part="check-error" role="alert">${esc(message)}</p>`;
