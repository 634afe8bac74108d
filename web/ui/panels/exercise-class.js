// The instructor's class tools beside the compose view (the core:
// src/check/variant.rs, src/check/hand_in.rs, through the extra package's
// Exercise): a roster (name,id lines) read into each student's variant and a
// CSV of personal links; hand-ins (files dropped or chosen, or pasted)
// re-graded by the same checker at each student's own variant into a table
// and a gradebook CSV. Nothing leaves the browser.

import { esc, fmt, jointUnit } from "../format.js";
import { loadExtra } from "../extra.js";

/** The class tools' HTML: what a static page can and cannot prevent, the roster, the grading. */
export function classHtml(t, id) {
  return `<fieldset class="class-tools"><legend>${esc(t("exercise.classTitle"))}</legend>
      <p class="hint" data-part="class-honesty">${esc(t("exercise.honesty"))}</p>
      <div class="row"><label for="${id}-roster">${esc(t("exercise.roster"))}</label></div>
      <textarea id="${id}-roster" data-part="roster" rows="3" spellcheck="false" placeholder="name,id&#10;Ana Li,s1001"></textarea>
      <div class="row"><button type="button" data-action="roster">${esc(t("exercise.listVariants"))}</button>
        <button type="button" data-action="download-links" disabled>${esc(t("exercise.downloadLinks"))}</button></div>
      <p class="status" data-part="roster-status" role="status"></p>
      <div class="scroll"><table class="grid roster" data-part="roster-table"></table></div>
      <div class="row"><label for="${id}-hand-ins">${esc(t("exercise.handIns"))}</label>
        <input type="file" id="${id}-hand-in-files" data-part="hand-in-files" multiple accept=".json,application/json"
          aria-label="${esc(t("exercise.handInFiles"))}"></div>
      <textarea id="${id}-hand-ins" data-part="hand-ins" rows="3" spellcheck="false" placeholder="{ &quot;handIn&quot;: 1, ... }"></textarea>
      <div class="row"><button type="button" data-action="grade">${esc(t("exercise.grade"))}</button>
        <button type="button" data-action="download-gradebook" disabled>${esc(t("exercise.downloadGradebook"))}</button></div>
      <p class="status" data-part="grade-status" role="status"></p>
      <div class="scroll"><table class="grid gradebook" data-part="gradebook"></table></div>
      <textarea readonly rows="3" data-part="gradebook-csv" hidden aria-label="${esc(t("exercise.gradebookCsv"))}"></textarea>
    </fieldset>`;
}

/** The exercise of the link in the compose view's link field, from the extra package. */
async function exerciseOfLink(root) {
  const link = root.querySelector('[data-part="verify-link"]').value || root.querySelector('[data-part="exercise-link"]').value;
  const { Exercise } = await loadExtra();
  return { ex: Exercise.fromLink(link), link };
}

/** A personal link: the exercise's link with the student's ID (PageState's `student=`). */
export function personalLink(link, id) {
  const plain = link.replace(/&student=[^&#]*/g, "");
  return `${plain}&student=${encodeURIComponent(id)}`;
}

/** A state in the page's units: "20°, 35°, −40°, …". */
function stateCells(ctx, q) {
  return q.map((x, i) => {
    const j = jointUnit(ctx.u, ctx.model.joints[i].type);
    return `<td>${esc(fmt(j.show(x), ctx.u.si ? 4 : 0))}${j.unit === "°" ? "°" : ` ${esc(j.unit)}`}</td>`;
  }).join("");
}

/**
 * Every hand-in in `text`: JSON objects one after another (pasted from
 * several students), or an array of them. Each as its own text, for the core
 * to read and name by place.
 */
export function splitHandIns(text) {
  const s = String(text || "").trim();
  if (!s) return [];
  if (s.startsWith("[")) {
    try {
      return JSON.parse(s).map((h) => JSON.stringify(h));
    } catch {
      // not an array after all: read object by object
    }
  }
  const out = [];
  let depth = 0;
  let start = -1;
  let quoted = false;
  for (let k = 0; k < s.length; k++) {
    const c = s[k];
    if (quoted) {
      if (c === "\\") k++;
      else if (c === '"') quoted = false;
    } else if (c === '"') quoted = true;
    else if (c === "{") {
      if (depth++ === 0) start = k;
    } else if (c === "}" && depth > 0 && --depth === 0) out.push(s.slice(start, k + 1));
  }
  if (depth !== 0 || !out.length) out.push(s.slice(start < 0 ? 0 : start)); // the core says what is wrong with it
  return out;
}

const MARK = { right: "✓", wrong: "✗", blank: "–", revealed: "◉" };

/** Handles the class tools' buttons; true if `action` was one of theirs. */
export async function classAction(root, ctx, action) {
  const { t, local } = ctx;
  const part = (p) => root.querySelector(`[data-part="${p}"]`);
  if (action === "roster") {
    const status = part("roster-status");
    try {
      const { ex, link } = await exerciseOfLink(root);
      const rows = ex.roster(part("roster").value);
      local.links = [["Name", "ID", "Link"], ...rows.map((r) => [r.name, r.id, personalLink(link, r.id)])];
      local.linksCsv = (await loadExtra()).Exercise.toCsv(local.links);
      const head = `<thead><tr><th scope="col">${esc(t("exercise.studentName"))}</th><th scope="col">ID</th>` +
        ctx.model.joints.map((_, i) => `<th scope="col">q${i + 1}</th>`).join("") + "</tr></thead>";
      part("roster-table").innerHTML = head + `<tbody>${rows.map((r) => `<tr data-id="${esc(r.id)}"><th scope="row">${esc(r.name)}</th><td>${esc(r.id)}</td>` +
        `${r.state ? stateCells(ctx, r.state.q) : ""}</tr>`).join("")}</tbody>`;
      status.className = "status good";
      status.textContent = t(ex.hasVariants ? "exercise.rosterRead" : "exercise.rosterNoVariants", { n: rows.length });
      part("roster-table").closest(".class-tools").querySelector('[data-action="download-links"]').disabled = false;
      ex.free();
    } catch (e) {
      status.className = "status bad";
      status.textContent = e?.message || String(e);
    }
    return true;
  }
  if (action === "download-links") {
    download(local.linksCsv ?? "", "personal-links.csv", "text/csv");
    return true;
  }
  if (action === "grade") {
    const status = part("grade-status");
    try {
      const texts = splitHandIns(part("hand-ins").value).concat(local.handInFiles ?? []);
      const { ex } = await exerciseOfLink(root);
      const robot = ex.robot();
      const t0 = performance.now();
      const { rows, csv } = ex.grade(robot, texts);
      const ms = performance.now() - t0;
      const n = ex.itemCount;
      const head = `<thead><tr><th scope="col">${esc(t("exercise.studentName"))}</th><th scope="col">ID</th><th scope="col">${esc(t("exercise.score"))}</th>` +
        [...Array(n).keys()].map((k) => `<th scope="col">${k + 1}</th>`).join("") + `<th scope="col">${esc(t("exercise.flags"))}</th></tr></thead>`;
      const body = rows.map((r) => {
        const head = `<tr data-id="${esc(r.id)}"${r.problem ? ' data-problem=""' : ""}><th scope="row">${esc(r.student)}</th><td>${esc(r.id)}</td>`;
        // A hand-in that could not be graded: why, across its row.
        if (r.problem) return `${head}<td>–</td><td colspan="${n}"></td><td class="flags bad" data-part="flags">${esc(t("exercise.notGraded", { problem: r.problem }))}</td></tr>`;
        return `${head}<td>${r.score} / ${n}</td>` +
          r.marks.map((m, k) => `<td class="mark ${m}" data-mark="${m}" title="${esc(r.notes[k] || t(`exercise.mark.${m}`))}">` +
            `<span aria-hidden="true">${MARK[m]}</span> <span class="sr-only">${esc(t(`exercise.mark.${m}`))}</span></td>`).join("") +
          `<td class="flags" data-part="flags">${r.flags.map((f) => esc(f)).join("<br>")}</td></tr>`;
      }).join("");
      part("gradebook").innerHTML = head + `<tbody>${body}</tbody>`;
      local.gradebookCsv = csv;
      const area = part("gradebook-csv");
      area.value = csv;
      area.hidden = false;
      root.querySelector('[data-action="download-gradebook"]').disabled = false;
      status.className = "status good";
      status.dataset.ms = ms.toFixed(1);
      status.textContent = t("exercise.graded", { n: rows.length, flagged: rows.filter((r) => r.flags.length).length, ms: fmt(ms, 0) });
      robot.free();
      ex.free();
    } catch (e) {
      status.className = "status bad";
      status.textContent = e?.message || String(e);
    }
    return true;
  }
  if (action === "download-gradebook") {
    download(local.gradebookCsv ?? "", "gradebook.csv", "text/csv");
    return true;
  }
  return false;
}

/** Reads the chosen hand-in files' texts into the panel's data (each file one or more hand-ins). */
export async function readHandInFiles(input, ctx) {
  const texts = await Promise.all([...input.files].map((f) => f.text()));
  ctx.local.handInFiles = texts.flatMap(splitHandIns);
}

/** Saves `text` as a file named `name` (the browser's download); a CSV starts with a byte-order mark, so a spreadsheet reads it as UTF-8 (Chinese names). */
export function download(text, name, type) {
  const url = URL.createObjectURL(new Blob([type === "text/csv" ? "\ufeff" : "", text], { type }));
  const a = document.createElement("a");
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
