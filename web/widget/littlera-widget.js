// <littlera-arm>: the LittleRA kit as an embeddable figure. One module script
// defines the element; the WebAssembly module is loaded once per page (relative
// to this file's URL), when the first widget comes near the screen.
//
//   <script type="module" src="widget/littlera-widget.js"></script>
//   <littlera-arm model="littlera" q="0 30 -45 20 0" units="deg" view="frames"
//                 joint="4" step="7" controls="sliders" height="360" lang="en" theme="auto"></littlera-arm>
//
// Attributes (all optional, all may change at run time): model (a preset name,
// the URL of a model JSON, or of a URDF: then tip, base, tool name its links,
// mesh-base its meshes' folder, and meshes is both, meshes or skeleton), q, qd, qdd (in `units`), units (deg or rad), view
// (frames, fk, ik, rne, motion), joint, step (from 1), controls (none, sliders, all),
// height (px), lang (en or zh-CN; default: the nearest lang of the page), theme
// (light, dark, auto: the page's, e.g. mdBook's dark themes), motion (for
// view="motion": "quintic 0 0 0 0 0 to 0 60 -90 30 0 in 2 s" in `units`, kinds
// quintic, cubic, lspb, line; or the URL of a JSON spec { kind, from, to,
// duration } in SI; never plays by itself), exercise (an exercise
// link's code, v1....: its items, with their answers hidden until checked right or
// revealed; its arm and state replace model and q, qd, qdd). Their defaults,
// checks and meaning are the core's (src/page_state/attributes.rs), as the
// state's are; the panels, the view's labels and legend, the strings and the
// styles are the page's own modules (web/ui/). This file is the element's
// lifecycle and attributes only.
//
// JavaScript: el.setJoints(q) (SI: rad, m), el.q, el.robot (the JS API's Robot),
// el.ready (a promise: the first frame, or the reason there is none), and a
// `change` event, detail { q, qd, qdd, step, source }, when the reader moves something.

import { runtime, sheet, stage, stats, watch } from "./runtime.js";
import { ViewParts } from "../ui/view.js";
import { OrbitControls } from "../ui/orbit.js";
import { PanelHost } from "../ui/host.js";
import { adopt, fitted } from "../ui/session.js";
import { fetchText, loadRobot } from "./models.js";
import { pickLang, translator, translatorFor } from "../ui/i18n.js";
import { units } from "../ui/format.js";
import { resolveTheme, watchTheme } from "../ui/theme.js";
import "../ui/panels/joints.js";
import "../ui/panels/dh.js";
import "../ui/panels/fk.js";
import "../ui/panels/ik.js";
import "../ui/panels/rne.js";
import "../ui/panels/control.js";
import "../ui/panels/motion.js";
import "../ui/panels/check.js";
import "../ui/panels/exercise.js";
import { exerciseItems } from "../ui/panels/exercise.js";

const ATTRIBUTES = ["model", "q", "qd", "qdd", "units", "view", "joint", "step", "controls", "height", "lang", "theme", "motion", "exercise", "meshes", "control"];
/** The chain and the meshes' folder of a URDF model (`model="…/arm.urdf"`): read when the model is loaded. */
const URDF_ATTRIBUTES = ["base", "tip", "tool", "mesh-base"];
/**
 * The panel each view shows with controls="all" (and its options), whether its
 * equations show without, and `check`: the "Check my derivation" box under it
 * with controls="all".
 */
const PANELS = {
  frames: { name: "dh", options: { allowNone: true }, check: "link" },
  fk: { name: "fk", options: {}, check: "tool" },
  ik: { name: "ik", options: { solveOnBuild: true } },
  rne: { name: "rne", options: { stepper: true, rates: true }, always: { stepper: false }, check: "dynamics" },
  // The play button and the timeline always; the plots with controls="all".
  motion: { name: "motion", options: { editor: false, plots: true }, always: { editor: false, plots: false, title: false } },
  control: { name: "control", options: { runOnBuild: true }, always: { runOnBuild: true } },
};

const widgets = new Set();
// "auto" follows the page: every widget looks again when the page's theme changes.
watchTheme(() => widgets.forEach((w) => w.queueSync()));

class LittleraArm extends HTMLElement {
  static get observedAttributes() {
    return [...ATTRIBUTES, ...URDF_ATTRIBUTES];
  }

  /** Timings and counts shared by every widget of the page (tests read them). */
  static get stats() {
    return stats;
  }

  /** The shared viewer and its queue (internal; tests use it to lose the WebGL context). */
  static get stage() {
    return stage();
  }

  constructor() {
    super();
    this.robotObj = null;
    this.rules = null;
    this.model = null;
    this.modelName = null;
    /** An imported URDF's meshes, for the shared viewer (`viewer.setMeshes`). */
    this.meshes = [];
    this.modelJson = null;
    this.state = null;
    this.figure = null;
    this.changedAttrs = new Set(ATTRIBUTES);
    this.problems = [];
    this.camera = null;
    this.version = 0;
    this.visible = false;
    this.started = false;
    this.rt = null;
    this.frames = 0;
    this.chain = Promise.resolve();
    this.syncQueued = false;
    this.readyPromise = new Promise((ok) => { this.resolveReady = ok; });
    this.t = translator("en");
    this.build();
  }

  // ---- public API ------------------------------------------------------------

  /** The `Robot` of the JS API this widget computes with (null until it has loaded). */
  get robot() {
    return this.robotObj;
  }

  /** The joint values now, SI (rad, m). */
  get q() {
    return this.state ? [...this.state.q] : [];
  }

  set q(_) {
    throw new Error("littlera-arm: use setJoints(q) (rad, m) or the q attribute");
  }

  /** Resolves once the first frame is on screen (or the view cannot be drawn: the reason). */
  get ready() {
    return this.readyPromise;
  }

  /** The boxes of the labels over the view, as the overlay placed them (for tests). */
  get labelBoxes() {
    return this.parts.overlay.boxes;
  }

  /**
   * Sets the joint values, SI (rad for revolute, m for prismatic); clamped to the
   * limits. Throws on a wrong count or a non-number; before the model has loaded
   * the values are kept and applied (or reported in the widget) once it has.
   */
  setJoints(q) {
    const list = Array.from(q, Number);
    if (!this.robotObj) {
      this.pendingQ = list;
      return;
    }
    const n = this.model.joints.length;
    if (list.length !== n) throw new Error(`q: ${list.length} entries but ${this.robotObj.name} has ${n} joints`);
    list.forEach((x, i) => {
      if (!Number.isFinite(x)) throw new Error(`q[${i}]: not a finite number (${x})`);
    });
    this.apply({ q: list });
  }

  // ---- lifecycle ---------------------------------------------------------------

  connectedCallback() {
    widgets.add(this);
    watch(this);
    this.resizer ||= new ResizeObserver(() => this.resized());
    this.resizer.observe(this.parts.box);
    this.rt?.stage.register(this);
    this.queueSync();
  }

  disconnectedCallback() {
    widgets.delete(this);
    observer?.unobserve(this);
    this.resizer?.disconnect();
    this.visible = false;
    this.rt?.stage.unregister(this);
  }

  attributeChangedCallback(name) {
    this.changedAttrs.add(name);
    this.queueSync();
  }

  visibilityChanged(on) {
    this.visible = on;
    if (on && !this.started) this.start();
    if (on && this.rt) this.rt.stage.request(this);
  }

  /** Attributes are read together, after the current task: `q` and `units` set one after the other agree. */
  queueSync() {
    if (this.syncQueued) return;
    this.syncQueued = true;
    queueMicrotask(() => {
      this.syncQueued = false;
      this.chain = this.chain.then(() => this.sync()).catch((e) => this.fail(e));
    });
  }

  async start() {
    this.started = true;
    try {
      this.rt = await runtime();
    } catch (e) {
      this.parts.showMessage(this.t("widget.noWasm", { why: e?.message || String(e) }));
      this.resolveReady({ error: String(e?.message || e) });
      return;
    }
    if (this.isConnected) this.rt.stage.register(this);
    this.queueSync();
  }

  // ---- attributes ------------------------------------------------------------

  attr(name) {
    const v = this.getAttribute(name);
    return v === null || v.trim() === "" ? null : v.trim();
  }

  async sync() {
    // The language and the theme: the element's, else the page's around it.
    const lang = pickLang([this.attr("lang"), this.closest("[lang]")?.getAttribute("lang"), document.documentElement.lang]);
    const relabel = lang !== this.t.lang || !this.built;
    this.t = await translatorFor(lang);
    this.box.lang = lang;
    this.built = true;
    const theme = resolveTheme(this.attr("theme") || "auto", this);
    if (this.box.dataset.theme !== theme) this.box.dataset.theme = theme;
    // The height as written until the core has read it (attributes.rs keeps it in range).
    const height = this.figure?.height ?? (Number(this.attr("height")) || 360);
    this.parts.box.style.height = `${height}px`;
    if (relabel) this.parts.relabel(this.t);
    if (!this.rt) {
      // Not started (off screen): the frame is laid out, the numbers wait.
      if (!this.started) this.parts.showMessage(this.t("widget.loading"), { loading: true });
      this.parts.canvas.setAttribute("aria-label", this.t("widget.figure", { name: this.attr("model") || "littlera" }));
      return;
    }

    const changed = this.changedAttrs;
    this.changedAttrs = new Set();
    // An exercise brings its own arm (and state). A URDF's model is also its
    // chain's ends, its tool and its meshes' folder.
    const code = this.attr("exercise");
    const name = code ? `exercise=${code}` : this.attr("model") || "littlera";
    const urdf = !code && /\.urdf$/i.test(name);
    const key = urdf ? [name, ...URDF_ATTRIBUTES.map((a) => this.attr(a) || "")].join("\n") : name;
    let modelChanged = false;
    let exercise = null;
    let items = null; // exercise-items.js, fetched for an exercise only
    if (key !== this.modelName) {
      let loaded;
      try {
        if (code) {
          items = await exerciseItems();
          exercise = items.decodeExercise(code);
        }
        const chain = urdf ? Object.fromEntries(URDF_ATTRIBUTES.map((a) => [a, this.attr(a) || undefined])) : null;
        loaded = await loadRobot(this.rt.mod, { name, exercise, items, urdf: chain });
      } catch (e) {
        this.modelName = key;
        this.parts.showMessage(this.t("widget.badModel", { model: name, why: e?.message || String(e) }));
        this.resolveReady({ error: String(e?.message || e) });
        return;
      }
      this.meshes = loaded.meshes;
      this.modelName = key;
      const arm = adopt(this.rt.mod, loaded.robot, loaded.robot.name);
      this.robotObj = arm.robot;
      ({ modelJson: this.modelJson, model: this.model, limits: this.limits, rules: this.rules } = arm);
      this.state = null;
      this.camera = null;
      modelChanged = true;
    }
    // Every attribute for a new model; else those that changed (a slider the
    // reader moved is not undone by another attribute changing).
    const attrs = {};
    for (const a of ATTRIBUTES) if (modelChanged || changed.has(a)) attrs[a] = this.getAttribute(a);
    // A motion given by URL: its JSON spec (SI), fetched once per URL, read by the core.
    let fetchProblem = null;
    if (typeof attrs.motion === "string" && attrs.motion.trim() && !/^\s*(\{|[a-z]+\s)/i.test(attrs.motion)) {
      try {
        const json = await fetchText(new URL(attrs.motion.trim(), document.baseURI).href);
        attrs.motion = json;
      } catch (e) {
        fetchProblem = `motion: ${attrs.motion.trim()}: ${e?.message || e}`;
        delete attrs.motion;
      }
    }
    const before = this.figure;
    const r = this.rules.applyAttributes(this.state, this.figure, attrs);
    this.state = r.state;
    this.figure = r.figure;
    this.parts.box.style.height = `${this.figure.height}px`;
    // The problems of the attributes read now (none read: the last ones stand).
    if (Object.keys(attrs).length) this.problems = r.problems;
    if (fetchProblem) this.problems = [...this.problems, fetchProblem];
    if (this.pendingQ) {
      const q = this.pendingQ;
      this.pendingQ = null;
      if (q.length === this.model.joints.length && q.every(Number.isFinite)) this.state = fitted(this.rules, this.state, { q });
      else this.problems.push(`setJoints: ${q.length} entries but ${this.robotObj.name} has ${this.model.joints.length} joints`);
    }
    if (exercise) {
      // The exercise's state, unless the author gave q; its open items' vectors hidden from the first frame.
      this.state = items.exerciseStart(exercise, this.state, this.rules, this.robotObj, this.attr("q") !== null);
    }
    if (this.figure.view === "ik" && !this.state.target) {
      this.state = { ...this.state, target: this.rules.targetAtTool(this.state, "position+axis") };
    }
    this.parts.hideMessage();
    const structural = relabel || modelChanged || !before || before.view !== this.figure.view
      || before.controls !== this.figure.controls || changed.has("units") || changed.has("exercise");
    this.changed({ build: structural });
  }

  // ---- state changes ---------------------------------------------------------

  /** A change from a panel or setJoints: fitted to the arm, then shown. */
  apply(patch, source = null) {
    this.state = fitted(this.rules, this.state, patch);
    this.changed({});
    if (source) {
      const s = this.state;
      this.dispatchEvent(new CustomEvent("change", {
        bubbles: true,
        detail: { q: [...s.q], qd: [...s.qd], qdd: [...s.qdd], step: s.step, source },
      }));
    }
  }

  /** Everything follows the state: the panels (built again on `build`), the readout, the view. */
  changed({ build = false }) {
    this.version += 1;
    const { t, figure } = this;
    this.host.refresh();
    if (build) this.layout();
    this.host.update();
    const summary = PANELS[figure.view].name;
    this.readout.innerHTML = this.host.summary(summary);
    if (this.state.exercise) this.readout.innerHTML += `<br>${this.host.summary("exercise")}`;
    this.host.finish([this.readout]); // an exercise's open items stay hidden in the readout too
    this.box.setAttribute("aria-label", t("widget.figure", { name: this.robotObj.name }));
    this.parts.canvas.setAttribute("aria-label", t("widget.viewLabel", { name: this.robotObj.name, what: this.describe() }));
    this.note.hidden = !this.problems.length;
    this.note.textContent = this.problems.length ? t("widget.problems", { problems: this.problems.join(" · ") }) : "";
    this.rt?.stage.request(this);
  }

  /** What the view shows, in words (the canvas's accessible name). */
  describe() {
    const { t, state, figure } = this;
    const n = this.model.joints.length;
    if (figure.view === "frames" && state.joint) return t("widget.whatJoint", { joint: state.joint });
    if (figure.view === "ik") return t("widget.whatIk");
    if (figure.view === "rne") return t("widget.whatStep", { step: state.step, total: 2 * n });
    if (figure.view === "motion" && state.motion) return t("widget.whatMotion", { t: state.motion.time.toFixed(2) });
    return t("widget.whatFrames", { n });
  }

  /** The panels this widget shows, for its view and controls. */
  layout() {
    const { figure } = this;
    this.host.clear();
    this.sliders.hidden = figure.controls === "none";
    if (!this.sliders.hidden) this.host.add("joints", this.sliders, {});
    const p = PANELS[figure.view];
    const options = figure.controls === "all" ? p.options : p.always;
    this.panel.hidden = !options;
    this.panel.replaceChildren();
    if (options && figure.controls === "all" && p.check) {
      // The view's panel, then its "Check my derivation" box.
      const [main, box] = [document.createElement("div"), document.createElement("div")];
      this.panel.append(main, box);
      this.host.add(p.name, main, options);
      this.host.add("check", box, { target: p.check });
    } else if (options) {
      this.host.add(p.name, this.panel, options);
    }
    // An exercise's items, under everything else.
    this.exercisePanel.hidden = !this.state.exercise;
    this.exercisePanel.replaceChildren();
    if (this.state.exercise) this.host.add("exercise", this.exercisePanel, {});
    this.host.build();
  }

  fail(e) {
    console.warn("littlera-arm:", e);
    this.parts.showMessage(String(e?.message || e));
  }

  // ---- what the stage asks of a widget ---------------------------------------

  drawable() {
    return Boolean(this.robotObj && this.state && this.isConnected && this.size && this.size.cssW > 0);
  }

  pixelSize() {
    return this.size || { cssW: 1, cssH: 1, ratio: 1 };
  }

  /** The state the viewer is shown: the theme resolved, the camera the widget's own. */
  viewState() {
    return { ...this.state, theme: this.box.dataset.theme, camera: null };
  }

  resized() {
    const r = this.parts.box.getBoundingClientRect();
    this.size = { cssW: r.width, cssH: r.height, ratio: Math.min(2, window.devicePixelRatio || 1) };
    this.rt?.stage.request(this);
  }

  /** Copies the shared canvas's picture into this widget's canvas. */
  copy(source) {
    const c = this.parts.canvas;
    if (c.width !== source.width || c.height !== source.height) {
      c.width = source.width;
      c.height = source.height;
    }
    this.ctx2d ||= c.getContext("2d", { alpha: false });
    this.ctx2d.drawImage(source, 0, 0);
  }

  afterDraw(v) {
    const { cssW, cssH } = this.pixelSize();
    this.parts.afterDraw(v, {
      t: this.t, u: units(this.state.units === "si"), width: cssW, height: cssH,
      labels: this.state.view.includes("labels"), legend: this.figure.view === "rne" ? "vectors" : "none",
    });
    this.parts.badge.textContent = this.t("view.drawnWith", { api: stats.backend === "webgpu" ? "WebGPU" : "WebGL2" });
    this.frames += 1;
    if (this.frames === 1) requestAnimationFrame(() => this.resolveReady({ frames: 1, backend: stats.backend }));
  }

  noView(e) {
    if (this.noViewShown) return;
    this.noViewShown = true;
    this.parts.showMessage(this.t("widget.noGraphics"));
    this.parts.canvas.hidden = true;
    this.resolveReady({ error: String(e?.message || e) });
  }

  // ---- the DOM ---------------------------------------------------------------

  build() {
    const root = this.attachShadow({ mode: "open" });
    // First, before any sheet a lazily loaded panel adds (panels/coursework.js).
    sheet.then((s) => { if (s) root.adoptedStyleSheets = [s, ...root.adoptedStyleSheets]; });
    const div = (cls, attrs = {}) => {
      const el = document.createElement("div");
      el.className = cls;
      for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
      return el;
    };
    this.box = div("box", { part: "box", role: "group" });
    const viewBox = div("", { part: "view" });
    this.parts = new ViewParts(viewBox);
    this.note = document.createElement("p");
    this.note.className = "note";
    this.note.setAttribute("role", "status");
    this.note.hidden = true;
    this.readout = div("readout", { part: "readout" });
    this.sliders = div("panel sliders-panel", { part: "sliders" });
    this.panel = div("panel view-panel", { part: "panel" });
    this.exercisePanel = div("panel exercise-panel", { part: "exercise" });
    this.sliders.hidden = this.panel.hidden = this.exercisePanel.hidden = true;
    this.box.append(viewBox, this.note, this.readout, this.sliders, this.panel, this.exercisePanel);
    root.append(this.box);
    this.host = new PanelHost({
      scene: () => ({
        t: this.t, u: units(this.state.units === "si"), state: this.state, model: this.model,
        limits: this.limits, robot: this.robotObj, rules: this.rules, Robot: this.rt?.mod.Robot,
      }),
      set: (patch, source) => this.apply(patch, source),
      active: () => root.activeElement,
    });
    // The camera: through the shared viewer, with this widget's camera loaded.
    const camera = (fn) => {
      const s = this.rt?.stage;
      if (!s?.viewer || !this.drawable()) return;
      s.bind(this, fn);
      s.request(this);
    };
    this.controls = new OrbitControls(this.parts.canvas, { camera, wheel: "focused" });
    this.parts.frame.addEventListener("click", () => camera((v) => v.frameAll()));
  }
}

if (!customElements.get("littlera-arm")) customElements.define("littlera-arm", LittleraArm);

export { LittleraArm, stats };
