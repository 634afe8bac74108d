// The hidden-answer scan of the coursework tests (tests/browser/page/coursework.test.js,
// tests/browser/widget/exercise.test.js): run in the browser by page.evaluate, so it is
// one self-contained function.

/**
 * In the page, or in the widget `widget` (a selector): the hidden values of
 * exercise `desc`'s items at its state (SI, and lengths in mm) that can be
 * read anywhere in it: its text (every text node, open or not, the 3D labels
 * included), its fields, the attributes a panel keeps values in. A number
 * printed with 4 or more significant figures counts as the value if it is the
 * value rounded so. Values of the state itself, the model's constants, the
 * sines and cosines of the joint angles (the D-H panel's link transforms),
 * gravity, 0 and ±1 are left out (shown for what they are).
 */
export function findLeaks({ desc, widget = null }) {
  const el = widget ? document.querySelector(widget) : null;
  const { robot, state } = el ?? window.littlera;
  const root = el ? el.shadowRoot : document.body;
  const n = robot.dof;
  const fk = robot.fk(state.q);
  const rne = robot.rne(state.q, state.qd, state.qdd);
  const flat = (m) => (Array.isArray(m[0]) ? m.flat() : Array.from(m));
  const hidden = [];
  const add = (what, values) => flat(values).forEach((v) => hidden.push({ what, v }));
  const frame = (f) => (f === "tool" ? fk.tool : f === 0 ? [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1] : fk.frames[f - 1]);
  const inv = (T) => {
    // The inverse of a row-major rigid transform: [Rᵀ, -Rᵀp].
    const R = [[T[0], T[1], T[2]], [T[4], T[5], T[6]], [T[8], T[9], T[10]]];
    const p = [T[3], T[7], T[11]];
    const out = [];
    for (let r = 0; r < 3; r++) out.push(R[0][r], R[1][r], R[2][r], -(R[0][r] * p[0] + R[1][r] * p[1] + R[2][r] * p[2]));
    return out.concat([0, 0, 0, 1]);
  };
  const mul = (A, B) => Array.from({ length: 16 }, (_, k) => [0, 1, 2, 3].reduce((s, j) => s + A[4 * Math.floor(k / 4) + j] * B[4 * j + (k % 4)], 0));
  for (const item of desc.items) {
    const q = item.quantity;
    if (item.symbolic || q.kind === "ik" || q.kind === "link-transform") continue;
    if (q.kind === "transform") {
      const T = mul(inv(frame(q.from)), frame(q.to));
      const at = { rotation: [0, 1, 2, 4, 5, 6, 8, 9, 10], position: [3, 7, 11] }[q.part] ?? [...Array(12).keys()];
      add(`${q.from}T${q.to}`, at.map((k) => T[k]));
    }
    if (q.kind === "jacobian") add("J", robot.jacobian(state.q));
    if (q.kind === "tau") add("τ", rne.tau);
    if (q.kind === "gravity") add("g", robot.gravity(state.q));
    if (q.kind === "mass-matrix") add("M", robot.massMatrix(state.q));
    if (q.kind === "rne") {
      const st = rne.steps.find((x) => x.quantity === q.quantity && x.link === q.link);
      add(`${q.quantity}${q.link}`, st.value);
    }
  }
  const model = robot.model();
  // The D-H panel shows each link transform in numbers: the sines and cosines of θᵢ are on the page for what they are.
  const angles = state.q.flatMap((x, i) => [x, x + (model.joints[i].theta ?? 0)]);
  const given = [...state.q, ...state.qd, ...state.qdd, ...JSON.stringify(model).match(/-?\d+\.?\d*(e-?\d+)?/g).map(Number),
    ...angles.flatMap((a) => [Math.sin(a), Math.cos(a), -Math.sin(a), -Math.cos(a)]),
    // Gravity, shown as the base's acceleration ⁰v̇₀ (Craig section 6.5).
    ...(model.gravity ?? [0, 0, -9.81]).flatMap((g) => [g, -g])];
  const plain = (v) => Math.abs(v) < 1e-3 || Math.abs(Math.abs(v) - 1) < 1e-9 ||
    given.some((g) => Math.abs(g - v) <= 1e-9 * Math.max(1, Math.abs(v)) || Math.abs(g * 180 / Math.PI - v) < 1e-9);
  const candidates = hidden.filter((h) => !plain(h.v));
  // Every number: each text node but the styles' (the 3D labels are text too), the fields, values kept in attributes.
  const texts = [...root.querySelectorAll("input, textarea")].map((i) => i.value);
  const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    if (!n.parentElement?.closest("style, script")) texts.push(n.textContent);
  }
  for (const e of root.querySelectorAll("[data-si], [data-value], [title], [aria-label]")) {
    for (const a of ["data-si", "data-value", "title", "aria-label"]) if (e.hasAttribute(a)) texts.push(e.getAttribute(a));
  }
  const SUP = { "⁰": "0", "¹": "1", "²": "2", "³": "3", "⁴": "4", "⁵": "5", "⁶": "6", "⁷": "7", "⁸": "8", "⁹": "9", "⁻": "-" };
  const numbers = [];
  for (const text of texts) {
    const re = /[-−]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?(\s*×\s*10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+))?/g;
    for (const m of text.matchAll(re)) {
      const mantissa = m[1];
      const digits = mantissa.replace(".", "").replace(/^0+/, "").length;
      if (digits < 4) continue;
      let x = Number(m[0].split("×")[0].replace("−", "-"));
      if (m[4]) x *= 10 ** Number([...m[4]].map((c) => SUP[c]).join(""));
      numbers.push({ x, digits, text: m[0] });
    }
  }
  const leaks = [];
  for (const h of candidates) {
    for (const scale of [1, 1000]) {
      const v = h.v * scale;
      const hit = numbers.find((p) => Number(v.toPrecision(Math.min(p.digits, 15))) === p.x);
      if (hit) leaks.push(`${h.what} = ${h.v} shown as ${hit.text}`);
    }
  }
  return [...new Set(leaks)];
}
