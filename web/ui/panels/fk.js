// Forward kinematics: ^0T_tool as the product of the link transforms and in
// numbers, the tool point, its roll-pitch-yaw angles and approach (all from
// arm.fk), and every frame's origin. The Jacobian is its own panel (jacobian.js).

import { registerPanel } from "./index.js";
import { esc, fmt, numberSpan, sub } from "../format.js";
import { math, matrix, mi, mn, mo, mrow, pre } from "../mathml.js";
import { transformCells } from "./dh.js";

/** The tool point as the widget writes it: "(290.0, 0.0, 70.0) mm". */
export function pointText(tool, u) {
  const d = u.si ? 4 : 1;
  return `(${[tool[3], tool[7], tool[11]].map((x) => fmt(u.len(x), d)).join(", ")}) ${u.length}`;
}

export default registerPanel({
  name: "fk",

  build(root, ctx) {
    const { t } = ctx;
    root.innerHTML = `<div data-part="tool-matrix"></div>
      <p class="readout" data-part="tool-position"></p>
      <p class="readout" data-part="tool-rpy"></p>
      <p class="readout" data-part="tool-approach"></p>
      <details data-part="origins-box"${ctx.options.originsOpen ? " open" : ""}><summary>${esc(t("fk.origins"))}</summary>
        <table class="grid origins" data-part="origins"></table></details>`;
  },

  update(root, ctx) {
    const { t, u, model } = ctx;
    const fk = ctx.results.fk();
    const n = model.joints.length;
    const tool = fk.tool;
    const rpy = fk.toolRpy;
    const toolName = t("sym.tool");
    // Craig's ^{a}_{b}T: both indices before the T.
    const T = (a, b) => pre(mi("T"), mn(a), "<none/>", mn(b));
    const part = (name) => root.querySelector(`[data-part="${name}"]`);
    // The product, then the matrix: two lines, so each fits a phone.
    const lhs = pre(mi("T"), mn("0"), "<none/>", mi(toolName));
    part("tool-matrix").innerHTML = math(mrow(lhs, mo("="), T("0", "1"), mo("⋯"),
      T(String(n - 1), String(n)), pre(mi("T"), mn(String(n)), "<none/>", mi(toolName)))) + math(mrow(lhs, mo("="), matrix(transformCells(tool, u))));
    const digits = u.si ? 5 : 2;
    part("tool-position").innerHTML = t("fk.positionHtml", {
      x: numberSpan(tool[3], u.len(tool[3]), digits), y: numberSpan(tool[7], u.len(tool[7]), digits),
      z: numberSpan(tool[11], u.len(tool[11]), digits), unit: u.length,
    });
    part("tool-rpy").innerHTML = t("fk.rpyHtml", {
      g: numberSpan(rpy[0], u.ang(rpy[0]), 2), b: numberSpan(rpy[1], u.ang(rpy[1]), 2),
      a: numberSpan(rpy[2], u.ang(rpy[2]), 2), unit: u.si ? " rad" : "°",
    });
    // The approach is the tool's z axis: the third column of its rotation.
    part("tool-approach").innerHTML = t("fk.approachHtml", {
      v: [tool[2], tool[6], tool[10]].map((x) => numberSpan(x, x, 3)).join(", "),
    });
    const head = `<caption>${esc(t("fk.originsCaption", { unit: u.length }))}</caption><thead><tr>` +
      `<th scope="col">${esc(t("fk.frame"))}</th><th scope="col">x</th><th scope="col">y</th><th scope="col">z</th></tr></thead>`;
    const row = (name, m) => `<tr><th scope="row">${esc(name)}</th>${[3, 7, 11].map((c) =>
      `<td>${numberSpan(m[c], u.len(m[c]), u.si ? 4 : 1)}</td>`).join("")}</tr>`;
    const rows = fk.frames.map((f, k) => row(`{${k + 1}}`, f)).concat(row(`{${toolName}}`, tool));
    part("origins").innerHTML = `${head}<tbody>${rows.join("")}</tbody>`;
  },

  listen() {},

  /** The widget's line: the tool point, its approach and roll-pitch-yaw. */
  summary(ctx) {
    const { t, u } = ctx;
    const fk = ctx.results.fk();
    const tool = fk.tool;
    return `${esc(t("fk.toolPoint"))}${t("colon")}<strong data-part="tool-point" data-si="${esc(JSON.stringify([tool[3], tool[7], tool[11]]))}">` +
      `${esc(pointText(tool, u))}</strong> · ${esc(t("fk.approach"))} <span data-part="tool-approach">(${[tool[2], tool[6], tool[10]].map((x) => fmt(x, 3)).join(", ")})</span>` +
      ` · ${esc(t("fk.rpy"))} <span data-part="tool-rpy">(${fk.toolRpy.map((r) => u.angText(r)).join(", ")})</span>`;
  },
});

/** The Jacobian of the tool origin, a table: rows v_x..ω_z, a column per joint rate. */
export const jacobianPanel = registerPanel({
  name: "jacobian",
  build(root, ctx) {
    root.innerHTML = `<p>${esc(ctx.t("kin.jacobianText"))}</p><div class="scroll" role="region" aria-label="${esc(ctx.t("kin.jacobian"))}"><table class="grid jacobian" data-part="jacobian"></table></div>`;
  },
  update(root, ctx) {
    const jac = ctx.results.jacobian();
    const rowNames = ["v<sub>x</sub>", "v<sub>y</sub>", "v<sub>z</sub>", "ω<sub>x</sub>", "ω<sub>y</sub>", "ω<sub>z</sub>"];
    const head = ctx.model.joints.map((_, k) => `<th scope="col">q̇${sub(k + 1)}</th>`).join("");
    const body = jac.map((r, k) => `<tr><th scope="row">${rowNames[k]}</th>${r.map((x) =>
      `<td>${numberSpan(x, x, 4)}</td>`).join("")}</tr>`).join("");
    root.querySelector('[data-part="jacobian"]').innerHTML =
      `<thead><tr><th scope="col"><span class="sr-only">${esc(ctx.t("kin.jacobianRow"))}</span></th>${head}</tr></thead><tbody>${body}</tbody>`;
  },
  listen() {},
});
