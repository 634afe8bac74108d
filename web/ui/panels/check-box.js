// "Check my derivation" (the code, fetched when a box is first opened: see
// check.js): a box beside a matrix of the page (the link transform,
// the tool's transform, the Jacobian, a Newton-Euler step) where a student
// pastes or types their own derivation (LaTeX as the LittleRA document writes
// it, rows of plain text, or JSON) and sees it back with each entry marked
// right, wrong (with the state where it differs) or unparsed (with where
// reading stopped), and a hint where the mistake is a known one. The checking
// is arm.check, in the extra package (web/ui/extra.js), fetched the first time
// a box checks. The options say which matrix the box is beside:
//
//   { target: "link" }       ^{i-1}_iT of the chosen joint (rotation or position alone too);
//                            with the LittleRA document's ³₄T and ⁴₅T as a demonstration
//   { target: "tool" }       ^iT_j, ⁰T_tool by default
//   { target: "jacobian" }   the Jacobian or one column
//   { target: "dynamics" }   a quantity of the step shown, τ, g(q) or M(q)

import { esc, sub, sup } from "../format.js";
import { extraRobot } from "../extra.js";
import { DOCUMENT, answerForm, errorHtml, fillForm, readForm, reportHtml, saveForm } from "./check-form.js";
import { decodeExercise } from "./exercise-items.js";
import { stepGroup } from "./rne.js";

let boxes = 0; // ids for the labels of every box on the page

/** `³₄T`, `⁰T_tool`: a transform's name as text. */
export function transformName(from, to, toolName = "tool") {
  const supOf = (f) => (f === "tool" ? toolName : sup(f));
  const subOf = (f) => (f === "tool" ? `_${toolName}` : sub(f));
  return from !== "tool" && to !== "tool" && to === from + 1 ? `${sup(from)}${sub(to)}T` : `${supOf(from)}T${subOf(to)}`;
}

/** The quantities the box offers now, each { key, quantity, label }. */
function choices(ctx) {
  const { t, model, state, options } = ctx;
  const n = model.joints.length;
  const toolName = t("sym.tool");
  const local = ctx.local;
  if (options.target === "link") {
    if (!state.joint) return [];
    const i = state.joint;
    const name = transformName(i - 1, i);
    return ["full", "rotation", "position"].map((part) => ({
      key: `link-${i}-${part}`,
      quantity: { kind: "link-transform", joint: i, ...(part === "full" ? {} : { part }) },
      label: part === "full" ? name : t(`check.part.${part}`, { name }),
    }));
  }
  if (options.target === "tool") {
    const from = local.from ?? 0;
    const to = local.to ?? "tool";
    const name = transformName(from, to, toolName);
    return ["full", "rotation", "position"].map((part) => ({
      key: `transform-${from}-${to}-${part}`,
      quantity: { kind: "transform", from, to, ...(part === "full" ? {} : { part }) },
      label: part === "full" ? name : t(`check.part.${part}`, { name }),
    }));
  }
  if (options.target === "jacobian") {
    return [{ key: "jacobian", quantity: { kind: "jacobian" }, label: t("check.jacobian") }]
      .concat(model.joints.map((_, k) => ({
        key: `jacobian-${k + 1}`, quantity: { kind: "jacobian", column: k + 1 }, label: t("check.jacobianColumn", { k: k + 1 }),
      })));
  }
  // Dynamics: the quantities of the step shown, then τ, g(q), M(q).
  const { steps } = stepGroup(ctx.results.rne(), state.step);
  return steps.map((st) => ({
    key: `rne-${st.quantity}-${st.link}`,
    quantity: { kind: "rne", quantity: st.quantity, link: st.link },
    label: st.symbol,
  })).concat([
    { key: "tau", quantity: { kind: "tau" }, label: t("check.tau", { n }) },
    { key: "gravity", quantity: { kind: "gravity" }, label: t("check.gravity") },
    { key: "mass-matrix", quantity: { kind: "mass-matrix" }, label: t("check.massMatrix") },
  ]);
}

/** The choice shown: the one picked, else the first. */
function chosen(ctx) {
  const list = choices(ctx);
  return list.find((c) => c.key === ctx.local.key) ?? list[0] ?? null;
}

export default {
  name: "check",

  build(root, ctx) {
    const { t, model, options, local, u } = ctx;
    local.id ||= `check-${++boxes}`;
    local.forms ||= {};
    local.reports ||= {};
    const n = model.joints.length;
    const isLittlera = ctx.robot.name === "littlera";
    const demo = options.target === "link" && isLittlera
      ? ` <button type="button" data-action="demo" data-joint="4">${esc(t("check.demo", { name: transformName(3, 4) }))}</button>` +
        ` <button type="button" data-action="demo" data-joint="5">${esc(t("check.demo", { name: transformName(4, 5) }))}</button>`
      : "";
    let pick = `<label><span>${esc(t("check.what"))}</span> <select data-action="check-what"></select></label>`;
    if (options.target === "tool") {
      const frames = (list, v) => list.map((f) => `<option value="${f}"${String(f) === String(v) ? " selected" : ""}>` +
        `${esc(f === "tool" ? `{${t("sym.tool")}}` : `{${f}}`)}</option>`).join("");
      const all = [...Array(n + 1).keys()];
      pick = `<label><span>${esc(t("check.from"))}</span> <select data-action="check-from">${frames(all, local.from ?? 0)}</select></label>
        <label><span>${esc(t("check.to"))}</span> <select data-action="check-to">${frames([...all.slice(1), "tool"], local.to ?? "tool")}</select></label>
        ${pick}`;
    }
    root.innerHTML = `<details class="check-box" data-part="check-box"${local.open ? " open" : ""}>
      <summary>${esc(t("check.summary"))}</summary>
      <p class="hint">${esc(t("check.intro"))}</p>
      <div class="row">${pick}
        <label class="at-state"><input type="checkbox" data-option="at-state"${local.atState ? " checked" : ""}> ${esc(t("check.atState"))}</label></div>
      ${answerForm(t, { id: local.id, units: u.si ? "m" : "mm", label: t("check.yours"), buttons: demo })}
      <details class="grammar"><summary>${esc(t("check.grammarTitle"))}</summary><p class="hint">${esc(t("check.grammar"))}</p></details>
    </details>`;
    this.update(root, ctx);
  },

  update(root, ctx) {
    const { t, local } = ctx;
    const box = root.querySelector('[data-part="check-box"]');
    if (!box) return;
    const list = choices(ctx);
    box.hidden = !list.length;
    const select = box.querySelector('[data-action="check-what"]');
    const c = chosen(ctx);
    const keys = list.map((x) => x.key).join(" ");
    if (select.dataset.keys !== keys) {
      select.innerHTML = list.map((x) => `<option value="${esc(x.key)}">${esc(x.label)}</option>`).join("");
      select.dataset.keys = keys;
    }
    if (!c) return;
    if (select !== ctx.active()) select.value = c.key;
    // Each quantity keeps its own answer and report.
    if (box.dataset.key !== c.key) {
      if (box.dataset.key) local.forms[box.dataset.key] = saveForm(box);
      box.dataset.key = c.key;
      box.querySelector('[data-part="answer"]').value = "";
      fillForm(box, local.forms[c.key]);
      box.querySelector(".answer-label").textContent = t("check.yours", { name: c.label });
      box.querySelector('[data-part="report"]').innerHTML = local.reports[c.key] ?? "";
    }
  },

  listen(root, ctx) {
    root.addEventListener("input", () => {
      // The answer is kept per quantity (a rebuild, a language switch, another joint and back).
      const box = root.querySelector('[data-part="check-box"]');
      if (box?.dataset.key) ctx.local.forms[box.dataset.key] = saveForm(box);
    });
    root.addEventListener("toggle", (e) => {
      if (e.target.dataset?.part === "check-box") ctx.local.open = e.target.open;
    }, true);
    root.addEventListener("change", (e) => {
      const a = e.target.dataset.action;
      if (a === "check-what") {
        ctx.local.key = e.target.value;
        this.update(root, ctx);
      } else if (a === "check-from" || a === "check-to") {
        const v = e.target.value === "tool" ? "tool" : Number(e.target.value);
        ctx.local[a === "check-from" ? "from" : "to"] = v;
        ctx.local.key = null;
        this.update(root, ctx);
      } else if (e.target.dataset.option === "at-state") {
        ctx.local.atState = e.target.checked;
      }
    });
    root.addEventListener("click", async (e) => {
      const button = e.target.closest?.("button[data-action]");
      if (!button) return;
      const box = root.querySelector('[data-part="check-box"]');
      if (button.dataset.action === "demo") {
        // The document's own matrix: joint 4 or 5 chosen, the text in, checked in mm.
        const joint = Number(button.dataset.joint);
        ctx.local.key = `link-${joint}-full`;
        ctx.local.forms[ctx.local.key] = { text: DOCUMENT[joint], units: "mm", theta: "joint", symbols: "" };
        delete ctx.local.reports[ctx.local.key];
        box.dataset.key = ""; // filled again from the forms kept
        if (ctx.state.joint !== joint) ctx.set({ joint }, "joint");
        this.update(root, ctx);
        await check(root, ctx);
      } else if (button.dataset.action === "check") {
        await check(root, ctx);
      }
      box?.querySelector('[data-part="verdict"]')?.scrollIntoView?.({ block: "nearest" });
    });
  },
};

/** Checks the box's answer with arm.check (the extra package's Robot of the same model). */
async function check(root, ctx) {
  const box = root.querySelector('[data-part="check-box"]');
  const c = chosen(ctx);
  if (!c) return;
  const out = box.querySelector('[data-part="report"]');
  const key = c.key;
  let html;
  try {
    const { text, options } = readForm(box);
    if (ctx.local.atState) options.state = { q: ctx.state.q, qd: ctx.state.qd, qdd: ctx.state.qdd };
    // With a graded exercise open, the page's boxes follow its rule: right or
    // wrong, never the kit's value (a practice exercise's show it, as its items do).
    if (ctx.state.exercise) options.withhold = graded(ctx.state.exercise);
    const robot = await extraRobot(ctx.robot.toJson());
    html = reportHtml(robot.check(c.quantity, text, options), ctx.t);
  } catch (e) {
    html = errorHtml(e?.message || String(e));
  }
  ctx.local.reports[key] = html;
  ctx.local.forms[key] = saveForm(box);
  if (box.dataset.key === key) out.innerHTML = html;
  root.dispatchEvent(new CustomEvent("littlera-checked", { bubbles: true, composed: true, detail: { key } }));
}

/** Whether the exercise of link code `code` is graded (unless it says `graded: false`; a damaged link counts as graded). */
function graded(code) {
  try {
    return decodeExercise(code).graded !== false;
  } catch {
    return true;
  }
}
