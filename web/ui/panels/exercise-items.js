// An exercise's description read in the browser without the checker: the link's
// code decoded (it is base64url JSON, see src/check/exercise.rs), the arm it
// names, each item's title, and what the page hides while an item is open (its
// values in the panels, its vectors in the 3D view). So the page can load the
// exercise's arm and hide its answers before the first frame, and the extra
// package (the checker, the verification codes) is fetched only to check.

import { esc, sub, sup } from "../format.js";

/** The description a code holds (throws, naming the problem, as the core does). */
export function decodeExercise(code) {
  if (!code?.startsWith("v1.")) throw new Error("exercise link: not an exercise code (it starts with v1.)");
  let text;
  try {
    const b64 = code.slice(3).replace(/-/g, "+").replace(/_/g, "/");
    const bytes = Uint8Array.from(atob(b64 + "=".repeat((4 - (b64.length % 4)) % 4)), (c) => c.charCodeAt(0));
    text = new TextDecoder("utf-8", { fatal: true }).decode(bytes);
  } catch {
    throw new Error("exercise link: damaged (not base64url of UTF-8 text)");
  }
  let desc;
  try {
    desc = JSON.parse(text);
  } catch (e) {
    throw new Error(`exercise link: damaged (${e.message})`);
  }
  if (!desc || typeof desc !== "object" || !Array.isArray(desc.items) || !desc.arm) {
    throw new Error("exercise link: damaged (no arm or items)");
  }
  return desc;
}

/** The Robot of an exercise's arm in package `mod` (the page's own), and the name the state gives it. */
export function exerciseRobot(mod, desc) {
  if (typeof desc.arm === "string") return { robot: mod.Robot.preset(desc.arm), name: desc.arm };
  return { robot: mod.Robot.fromJson(JSON.stringify(desc.arm)), name: "custom" };
}

/**
 * The state a page or a widget opens an exercise at: its q, q̇, q̈ over `state`
 * (unless `keep`: the page's own link, or the author's q), fitted by `rules`
 * (StateRules), with every item's vectors hidden from the first frame.
 */
export function exerciseStart(desc, state, rules, robot, keep) {
  const s = keep ? state : rules.fit(withExerciseState(state, desc)).state;
  const steps = robot.rne(s.q, s.qd, s.qdd).steps;
  return { ...s, hidden: hiddenOf(desc, desc.items.map(() => true), steps, robot.model().joints).vectors };
}

/** The exercise's state over `state` (its q, q̇, q̈, SI), when it gives one. */
export function withExerciseState(state, desc) {
  const s = desc.state;
  if (!s) return state;
  return { ...state, q: s.q ?? state.q, qd: s.qd ?? state.qd, qdd: s.qdd ?? state.qdd };
}

const SYMBOL = {
  omega: "ω", v: "v", vc: "v_C", omegadot: "ω̇", vdot: "v̇", vcdot: "v̇_C", F: "F", N: "N", f: "f", n: "n", tau: "τ",
};

/** A Newton-Euler quantity's name as text: ⁴f₄, τ₃, ²ω̇₂. */
export function rneName(quantity, link) {
  return quantity === "tau" ? `τ${sub(link)}` : `${sup(link)}${SYMBOL[quantity] ?? quantity}${sub(link)}`;
}

/** What an item asks, as text: "³₄T", "⁰T_tool (rotation)", "step 7 (⁴f₄)", "τ". */
export function quantityTitle(q, t, rneSteps = []) {
  const part = q.part && q.part !== "full" ? ` (${t(`exercise.part.${q.part}`)})` : "";
  const tool = t("sym.tool");
  const frame = (f, up) => (f === "tool" ? (up ? tool : `_${tool}`) : (up ? sup(f) : sub(f)));
  switch (q.kind) {
    case "link-transform": return `${sup(q.joint - 1)}${sub(q.joint)}T${part}`;
    case "transform": return `${frame(q.from, true)}T${frame(q.to, false)}${part}`;
    case "jacobian": return q.column ? t("exercise.jacobianColumn", { k: q.column }) : t("exercise.jacobian");
    case "rne": {
      if (q.step) {
        const st = rneSteps[q.step - 1];
        return t("exercise.rneStep", { k: q.step, name: st ? rneName(st.quantity, st.link) : "" });
      }
      return rneName(q.quantity, q.link);
    }
    case "tau": return "τ";
    case "gravity": return "g(q)";
    case "mass-matrix": return "M(q)";
    case "ik": return t("exercise.ik");
    default: return q.kind;
  }
}

/** Whether an item is checked at random states: its `symbolic`, else (as the core reads it) when the exercise has no state. */
export const isSymbolic = (item, desc) => item.symbolic ?? !desc.state;

/** An item's title: the instructor's prompt, else what it asks and how it is checked (`desc`: its exercise). */
export function itemTitle(item, t, rneSteps, desc = { state: true }) {
  if (item.prompt) return item.prompt;
  const what = quantityTitle(item.quantity, t, rneSteps);
  if (item.quantity.kind === "ik") return what;
  return t(isSymbolic(item, desc) ? "exercise.symbolic" : "exercise.atState", { what });
}

/**
 * The Newton-Euler steps whose terms use link `i`'s `quantity` (Craig
 * (6.45)-(6.53)): shown, each would give it away as one of its terms.
 */
function consumers(quantity, i, joints) {
  const sliding = joints[i - 1]?.type === "prismatic";
  return {
    // A sliding joint's own v̇ᵢ has 2 ⁱωᵢ × ḋᵢ Ẑᵢ (Craig (6.47)'s prismatic form).
    omega: [["omega", i + 1], ["omegadot", i + 1], ["v", i + 1], ["vc", i], ["vdot", i + 1], ["vcdot", i], ["N", i],
      ...(sliding ? [["vdot", i]] : [])],
    v: [["v", i + 1], ["vc", i]],
    omegadot: [["omegadot", i + 1], ["vdot", i + 1], ["vcdot", i], ["N", i]],
    vdot: [["vdot", i + 1], ["vcdot", i]],
    vcdot: [["F", i]],
    F: [["f", i], ["n", i]],
    N: [["n", i]],
    f: [["f", i - 1], ["n", i - 1], ...(sliding ? [["tau", i]] : [])],
    n: [["n", i - 1], ...(sliding ? [] : [["tau", i]])],
  }[quantity] ?? [];
}

/**
 * The quantities that hold link `i`'s `quantity` whole: τᵢ is the z component
 * of ⁱnᵢ (of ⁱfᵢ for a sliding joint), Craig (6.53); ⁱFᵢ = m ⁱv̇_Cᵢ (6.49).
 */
function holders(quantity, i, joints) {
  if (quantity === "tau") return [[joints[i - 1]?.type === "prismatic" ? "f" : "n", i]];
  if (quantity === "vcdot") return [["F", i]];
  if (quantity === "F") return [["vcdot", i]];
  return [];
}

/**
 * What the page hides while the items `open` (booleans) are open: `keys`, the
 * panels' parts (link:4, fk, jacobian, rne:f:4, tauReadout, gravity, mass,
 * ik), and `vectors`, the Newton-Euler vectors the 3D view leaves out
 * (PageState.hidden: "f:4", "tau:2"). `rneSteps` is the breakdown's steps
 * (arm.rne's), for an item asking for step k; `joints` the model's joints.
 *
 * A Newton-Euler quantity asked is hidden with what holds it whole (τᵢ inside
 * ⁱnᵢ) and with the steps one further that take it as a term (³f₃ has
 * ³₄R ⁴f₄ among its terms), so no neighbouring step shows it.
 */
export function hiddenOf(desc, open, rneSteps, joints) {
  const n = joints.length;
  const keys = new Set();
  const vectors = [];
  const vector = (quantity, link) => {
    if (link < 1 || link > n) return;
    keys.add(`rne:${quantity}:${link}`);
    if (!vectors.includes(`${quantity}:${link}`)) vectors.push(`${quantity}:${link}`);
    if (quantity === "tau") keys.add("tauReadout");
  };
  const asked = (quantity, link) => {
    const whole = [[quantity, link], ...holders(quantity, link, joints)];
    for (const [q, i] of whole) {
      vector(q, i);
      for (const [c, k] of consumers(q, i, joints)) vector(c, k);
    }
  };
  desc.items.forEach((item, k) => {
    if (!open[k]) return;
    const q = item.quantity;
    if (q.kind === "link-transform") keys.add(`link:${q.joint}`);
    else if (q.kind === "transform") {
      // The frames' origins and the Jacobian's columns (z axes, Craig (5.110)) hold the chain's parts.
      keys.add("fk");
      keys.add("jacobian");
    } else if (q.kind === "jacobian") {
      keys.add("jacobian");
      // With q̇ (or q̈, at rest) set to a unit vector, the last link's ω and v (ω̇ and v̇) are a column (in frame n).
      for (const quantity of ["omega", "v", "omegadot", "vdot"]) asked(quantity, n);
    } else if (q.kind === "gravity" || q.kind === "mass-matrix") {
      keys.add(q.kind === "gravity" ? "gravity" : "mass");
      // τ at rest is g(q), and τ with q̈ a unit vector less g(q) a column of M(q) (Craig (6.59)):
      // the torques stay hidden, whatever the rates are set to.
      for (let i = 1; i <= n; i++) asked("tau", i);
    }
    else if (q.kind === "ik") keys.add("ik");
    else if (q.kind === "tau") {
      for (let i = 1; i <= n; i++) asked("tau", i);
    } else if (q.kind === "rne") {
      const st = q.step ? rneSteps[q.step - 1] : q;
      if (st) asked(st.quantity, st.link);
    }
  });
  return { keys, vectors };
}

/** Where each key's values are in the panels (selectors in the panels' own markup). */
const PLACES = {
  fk: ['[data-part="tool-matrix"]', '[data-part="tool-position"]', '[data-part="tool-rpy"]', '[data-part="tool-approach"]',
    '[data-part="origins"]', '[data-part="tool-point"]'],
  jacobian: ['[data-part="jacobian"]'],
  tauReadout: ['[data-part="tau"]', '[data-part="tau-chart"]', '[data-part="tau-readout"]'],
  gravity: ['[data-part="gravity-vector"]'],
  mass: ['[data-part="mass-matrix"]'],
  ik: ['[data-part="ik-solutions"]', '[data-part="ik-branches"]', '[data-part="ik-status"]', '[data-part="ik-summary"]'],
};

/**
 * Hides the values of `keys` in every root (the panels, a widget's readout):
 * each place is emptied and says it is hidden; a Newton-Euler step's terms
 * and its value go, its heading stays. A panel draws its values again on its
 * next update, so revealing is one more update. Each place is an element its
 * panel writes whole on every update (never a box around another place, whose
 * emptying would leave the panel nothing to write to).
 */
export function maskAnswers(roots, keys, state, t) {
  const note = esc(t("exercise.hiddenValue"));
  const hide = (el) => {
    // Hidden already (a panel not drawn again since): nothing to do.
    if (el.childElementCount === 1 && el.firstElementChild.classList.contains("hidden-answer")) return;
    for (const a of ["data-si", "data-value", "title"]) el.removeAttribute(a);
    if (el.tagName === "TABLE") el.innerHTML = `<caption class="hidden-answer">${note}</caption>`;
    else el.innerHTML = `<span class="hidden-answer">${note}</span>`;
  };
  for (const root of roots) {
    if (!root) continue;
    for (const [key, selectors] of Object.entries(PLACES)) {
      if (!keys.has(key)) continue;
      for (const s of selectors) root.querySelectorAll(s).forEach(hide);
    }
    if (keys.has(`link:${state.joint}`)) root.querySelectorAll('[data-part="link-matrix"]').forEach(hide);
    for (const section of root.querySelectorAll("section.eq[data-quantity]")) {
      if (!keys.has(`rne:${section.dataset.quantity}:${section.dataset.link}`)) continue;
      section.removeAttribute("data-value");
      const terms = section.querySelector("table.terms");
      if (terms) hide(terms);
    }
    for (const b of root.querySelectorAll('[data-action="ik-solve"]')) b.disabled = keys.has("ik");
    // The IK panel's target starts at the tool's pose: a chain's position and orientation.
    if (keys.has("fk")) {
      for (const input of root.querySelectorAll("input[data-ik]")) {
        input.value = "";
        input.placeholder = t("exercise.hiddenValue");
      }
    }
  }
}
