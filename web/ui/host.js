// What the page and a widget share to drive their panels: the panels' contexts
// (see panels/index.js), the results of one state computed once (fk, jacobian,
// rne, M, g, on first use), and building and updating every panel in turn.

import { panel } from "./panels/index.js";

/**
 * The state `patch` makes of `state`, before it is fitted. A new q from anywhere
 * but the Control panel (a slider, the IK panel, the Motion panel's timeline)
 * drops the Control panel's pale reference arm, which belongs to the instant of
 * the run it came with.
 */
export function patched(state, patch) {
  const next = { ...state, ...patch };
  if ("q" in patch && !("reference" in patch)) next.reference = [];
  return next;
}

/** The API's answers for one state, each computed on first use. */
export function results(robot, state) {
  const memo = {};
  const once = (key, fn) => () => (memo[key] ??= fn());
  const tip = { force: state.tip.slice(0, 3), moment: state.tip.slice(3) };
  return {
    fk: once("fk", () => robot.fk(state.q)),
    jacobian: once("jacobian", () => robot.jacobian(state.q)),
    rne: once("rne", () => robot.rne(state.q, state.qd, state.qdd, { tipWrench: tip })),
    massMatrix: once("massMatrix", () => robot.massMatrix(state.q)),
    gravity: once("gravity", () => robot.gravity(state.q)),
  };
}

export class PanelHost {
  /**
   * `scene()` gives what every panel reads now: { t, u, state, model, limits,
   * robot, rules, Robot }; `set(patch, source)` changes the state; `active()` is
   * the focused element where the panels live; `extra` goes into every context
   * (the page's `loadModel`).
   */
  constructor({ scene, set, active, extra = {} }) {
    this.scene = scene;
    this.instances = [];
    this.current = null;
    this.shared = { set, active, ...extra };
  }

  /** Shows panel `name` in `root` with `options`; returns its instance. */
  add(name, root, options = {}) {
    const p = panel(name);
    const ctx = this.context(options);
    const instance = { name, panel: p, root, ctx };
    p.listen(root, ctx);
    this.instances.push(instance);
    return instance;
  }

  /** A panel's context: its options, its own `local` data, and the host's state read live. */
  context(options) {
    const host = this;
    const ctx = { options, local: {}, ...this.shared };
    Object.defineProperty(ctx, "results", { get: () => host.current });
    for (const key of ["t", "u", "state", "model", "limits", "robot", "rules", "Robot"]) {
      Object.defineProperty(ctx, key, { get: () => host.scene()[key] });
    }
    return ctx;
  }

  /** Removes every panel (their roots are the caller's). */
  clear() {
    this.instances = [];
  }

  /** The results of the state now (computed on first use, once per change). */
  refresh() {
    const { robot, state } = this.scene();
    this.current = results(robot, state);
    return this.current;
  }

  /** Builds every panel (a new model, units, language, view), after `refresh()`. */
  build() {
    for (const i of this.instances) i.panel.build(i.root, i.ctx);
  }

  /**
   * Updates every panel's values, after `refresh()`. A panel that throws is
   * reported and the rest still draw; the exercise's hiding (`finish`) runs
   * whatever happened, so a fault never shows an answer.
   */
  update() {
    for (const i of this.instances) {
      try {
        i.panel.update(i.root, i.ctx);
        focusableScrolls(i.root);
      } catch (e) {
        console.error(`panel ${i.name}:`, e);
      }
    }
    this.finish();
  }

  /**
   * A panel's `finish(roots, ctx)`, after every panel has drawn, sees all their
   * roots and `more` (a widget's readout): the exercise's hides its open items'
   * values wherever they are shown.
   */
  finish(more = []) {
    const roots = [...this.instances.map((i) => i.root), ...more];
    for (const i of this.instances) i.panel.finish?.(roots, i.ctx);
  }

  /** The summary line of panel `name` (a widget's readout), "" if it has none. */
  summary(name) {
    const i = this.instances.find((x) => x.name === name);
    if (i?.panel.summary) return i.panel.summary(i.ctx);
    const p = panel(name);
    if (!p.summary) return "";
    // A panel not shown (controls="none") still gives its line.
    return p.summary(this.ghost(p));
  }

  ghost(p) {
    this.ghosts ||= new Map();
    if (!this.ghosts.has(p.name)) this.ghosts.set(p.name, this.context({}));
    return this.ghosts.get(p.name);
  }
}

/**
 * Wide content (an equation, a table) scrolls sideways in its box on a narrow
 * screen; such a box takes the keyboard focus, so a reader without a mouse can
 * scroll it too.
 */
function focusableScrolls(root) {
  for (const el of root.querySelectorAll('math[display="block"], .scroll')) {
    const wide = el.scrollWidth > el.clientWidth + 1;
    if (wide && !el.hasAttribute("tabindex")) el.setAttribute("tabindex", "0");
    else if (!wide && el.getAttribute("tabindex") === "0") el.removeAttribute("tabindex");
  }
}
