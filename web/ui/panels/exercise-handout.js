// A printable handout of the exercise being composed: its title, the arm's
// D-H table, the state and the items, as a clean page for paper (the
// compose view's "Print a handout"; the browser's print dialog makes the PDF).

import { esc, sub } from "../format.js";
import { itemTitle } from "./exercise-items.js";

/** The handout's whole HTML document for description `desc` (the compose view's), in the page's units. */
export function handoutHtml(ctx, desc, stateLine) {
  const { t, u, model } = ctx;
  const modified = model.convention !== "standard";
  const rows = model.joints.map((j, k) => {
    const i = k + 1;
    // The row's indices as the convention writes them: α_{i-1}, a_{i-1} (Craig) or α_i, a_i.
    const before = modified ? k : i;
    const q = `q${sub(i)}`;
    // "q₄ − 90.0°", not "q₄ + −90.0°".
    const plus = (text) => (!text ? "" : text.startsWith("−") ? ` − ${text.slice(1)}` : ` + ${text}`);
    const theta = j.type === "revolute" ? `${q}${plus(j.theta ? u.angText(j.theta) : "")}` : u.angText(j.theta);
    const d = j.type === "prismatic" ? `${q}${plus(j.d ? u.lenText(j.d) : "")}` : u.lenText(j.d);
    return `<tr><td>${i}</td><td>${esc(t(`exercise.joint.${j.type}`))}</td><td>α${sub(before)} = ${esc(u.angText(j.alpha))}</td>` +
      `<td>a${sub(before)} = ${esc(u.lenText(j.a))}</td><td>θ${sub(i)} = ${esc(theta)}</td><td>d${sub(i)} = ${esc(d)}</td></tr>`;
  }).join("");
  const items = desc.items.map((item) => `<li>${esc(itemTitle(item, t, ctx.results.rne().steps, desc))}</li>`).join("");
  const title = desc.title || t("exercise.untitled");
  return `<!DOCTYPE html><html lang="${esc(document.documentElement.lang || "en")}"><head><meta charset="utf-8"><title>${esc(title)}</title>
    <style>body { font: 12pt/1.45 system-ui, sans-serif; margin: 2cm; color: #000; } h1 { font-size: 16pt; }
      table { border-collapse: collapse; margin: 0.5em 0 1em; } td, th { border: 1px solid #888; padding: 0.2em 0.6em; }
      li { margin: 0.6em 0 2.4em; } .hint { color: #444; }</style></head>
    <body><h1 data-part="handout-title">${esc(title)}</h1>
    <p>${esc(t("exercise.handoutArm", { name: ctx.robot.name, convention: t(modified ? "exercise.modified" : "exercise.standard") }))}</p>
    <table data-part="handout-dh"><thead><tr><th>i</th><th></th><th>α</th><th>a</th><th>θ</th><th>d</th></tr></thead><tbody>${rows}</tbody></table>
    ${stateLine ? `<p data-part="handout-state">${esc(stateLine)}</p>` : ""}
    <p data-part="handout-units">${esc(t("exercise.handoutUnits", { units: desc.options?.units ?? "m",
      torques: t(`check.efforts.${desc.options?.torque && desc.options.torque !== "consistent" ? desc.options.torque : "consistent"}`) }))}</p>
    <ol data-part="handout-items">${items}</ol>
    <p class="hint">${esc(t("exercise.handoutFoot"))}</p></body></html>`;
}
