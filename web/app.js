// The kit's page: the 3D view and every panel over one page state (src/page_state:
// its defaults, fitting, link and attributes are the core's), in English or
// Chinese, light or dark. This file is the page's shell only: the header's
// switches, the link (read, written, reported), the layout of the panels
// (web/ui/panels/, the same ones a widget shows) and the order things start in:
// the view first (its adapter was asked for by boot.js before this loaded), the
// panels once its first frame is on screen.

import { startView } from "./view.js";
import { ViewParts } from "./ui/view.js";
import { units } from "./ui/format.js";
import { langOf, pickLang, translateStatic, translatorFor } from "./ui/i18n.js";
import { resolveTheme, watchTheme } from "./ui/theme.js";
import { exerciseCode, packModel, unpackModel } from "./ui/link.js";
import { PanelHost } from "./ui/host.js";
import { adopt as adoptArm, fitted } from "./ui/session.js";
import { stepGroup } from "./ui/panels/rne.js";

const $ = (s) => document.querySelector(s);

// What tests and curious students can read: the state, the timings, errors.
const page = (window.littlera = { ready: false, backend: null, viewError: null, perf: {} });

// The first paint in the reader's language, before the core loads: the link's
// `lang`, else the browser's languages.
let t = await translatorFor(pickLang([new URLSearchParams(location.hash.slice(1)).get("lang")], navigator.languages));
const parts = new ViewParts($("#view"));
applyLang();

/** The page in the language of `t`: the static texts, <html lang>, the switch, the links. */
function applyLang() {
  document.documentElement.lang = t.lang;
  translateStatic(document, t);
  parts.relabel(t);
  for (const b of document.querySelectorAll(".lang-switch [data-lang]")) {
    b.setAttribute("aria-pressed", String(b.dataset.lang === t.lang));
  }
  $("#lessons-link").href = `lessons/${t.lang}/index.html`;
  page.lang = t.lang;
}

/** The wasm package for a backend: pkg/ (WebGPU) or pkg-webgl/ (WebGL2, bigger); `wasm`: its download, if begun. */
async function load(backend, wasm) {
  const mod = await import(backend === "webgl" ? "./pkg-webgl/littlera.js" : "./pkg/littlera.js");
  await mod.default(wasm ? { module_or_path: wasm } : undefined);
  return mod;
}

async function main() {
  // The backend: "webgpu" where the browser gives a WebGPU adapter, else "webgl"
  // (boot.js asked, and began the build's download, as the page started).
  const boot = window.littleraBoot;
  const { backend: chosen, response } = await boot.wasm;
  let backend = chosen;
  page.perf.backendChosen = performance.now();
  let mod;
  try {
    mod = await load(backend, response);
  } catch (e) {
    // The WebGL2 build is missing or broken: the panels still work on the other one.
    page.viewError = `cannot load the ${backend} build: ${e.message || e}`;
    backend = "none";
    mod = await load("webgpu");
  }
  page.perf.moduleReady = performance.now();
  const { Robot, StateRules } = mod;
  /** The view's toggles, the core's names (Toggles::NAMES), one switch each in index.html. */
  const TOGGLES = StateRules.constants().toggles;

  // ---- the state -----------------------------------------------------------
  let robot = null; // the JS API's Robot
  let rules = null; // the state's rules for it
  let model = null; // its JSON object
  let limits = null;
  let modelJson = null;
  let packed = null; // a promise of the packed model JSON, for an edited model
  let state = null;
  let view = null;
  let lastHash = null;
  let hashPending = false;
  let theme = "light"; // the resolved theme
  let exerciseShown = null; // the exercise the page last opened its panel for

  function adopt(r, name) {
    ({ robot, modelJson, model, limits, rules } = adoptArm(mod, r, name));
    packed = name === "custom" ? packModel(modelJson) : null;
    page.robot = r;
  }

  /** What a link holds: its model (unpacked and loaded) and its state, with every problem. */
  async function readLink(hash) {
    const src = mod.linkModel(hash);
    const code = exerciseCode(hash);
    let exercise = null; // its arm and state are the page's
    let items = null; // exercise-items.js, fetched for an exercise link only
    let r;
    let name;
    try {
      if (code !== null) {
        // The exercise module only for an exercise link: not part of the first load.
        items = await (await import("./ui/panels/exercise.js")).exerciseItems();
        exercise = items.decodeExercise(code);
        ({ robot: r, name } = items.exerciseRobot(mod, exercise));
      } else if (src.problem) throw new Error(src.problem);
      else if (src.packed || src.json) {
        const json = src.packed
          ? await unpackModel(src.packed).catch((e) => { throw new Error(`m: the model ${e.message}`); })
          : src.json;
        try {
          r = Robot.fromJson(json);
        } catch (e) {
          throw new Error(`m: ${e.message}`);
        }
        name = "custom";
      } else {
        name = src.preset || "littlera";
        r = Robot.preset(name);
      }
    } catch (e) {
      // A model that cannot be read: nothing of the link is applied.
      const fallback = Robot.preset("littlera");
      const fr = new StateRules(fallback.toJson(), "littlera");
      return { robot: fallback, name: "littlera", state: fr.defaults(), problems: [e.message], whole: true, check: null };
    }
    const fr = new StateRules(r.toJson(), name);
    const read = fr.fromLink(hash);
    // An instructor's link (#exercise= alone) starts at the exercise's state, the page's own (v=) where it was.
    const state = exercise ? items.exerciseStart(exercise, read.state, fr, r, /(^|[#&])v=/.test(hash)) : read.state;
    return { robot: r, name, state, problems: read.problems, check: read.check, whole: false };
  }

  /** Says what a link left out, or that it was cut short or changed; nothing when it was whole. */
  function reportLink(read) {
    const box = $("#link-message");
    let key = null;
    if (read.whole) key = "link.unreadable";
    else if (read.problems.length) key = "link.ignored";
    else if (read.check === false) key = "link.changed";
    page.linkProblems = read.problems;
    page.linkCheck = read.check;
    box.hidden = !key;
    linkReport = key ? { key, problems: read.problems.join("; ") } : null;
    showLinkReport();
  }
  let linkReport = null;
  const showLinkReport = () => {
    if (linkReport) $("#link-message p").textContent = t(linkReport.key, { problems: linkReport.problems });
  };
  $("#link-message-close").addEventListener("click", () => {
    linkReport = null;
    $("#link-message").hidden = true;
  });

  const restored = await readLink(location.hash);
  adopt(restored.robot, restored.name);
  state = restored.state;
  if (state.lang && langOf(state.lang) !== t.lang) {
    t = await translatorFor(state.lang);
    applyLang();
  }
  reportLink(restored);

  /** The state a patch makes, fitted to the arm. */
  function set(patch, source) {
    state = fitted(rules, state, patch);
    changed({ source });
  }

  /** A new model: a preset, an edited table or a loaded file (`keepState`: the pose stays where it fits). */
  function loadModel(r, { name, keepState = false }) {
    const previous = state;
    adopt(r, name);
    state = rules.carry(previous, keepState);
    view?.viewer.setModel(modelJson); // framed anew: every model change
    changed({ build: true });
  }

  // ---- the panels ---------------------------------------------------------
  const host = new PanelHost({
    scene: () => ({ t, u: units(state.units === "si"), state, model, limits, robot, rules, Robot }),
    set,
    active: () => document.activeElement,
    // An imported URDF's meshes, computed in web/pkg-extra, drawn by this page's viewer.
    extra: { loadModel, setMeshes: (meshes) => view?.viewer.setMeshes(meshes) },
  });
  // The panels' code (web/ui/panels/all.js) is fetched once the view's first
  // frame is on screen, with the panels themselves: the first frame waits only
  // for the view, the core and the Newton-Euler stepper's grouping (rne.js).
  const addPanels = () => {
    host.add("joints", $("#panel-joints"), { level: 2 });
    host.add("model", $("#model-body"), {});
    host.add("dh", $("#kin-link"), {});
    host.add("fk", $("#kin-tool"), {});
    host.add("jacobian", $("#kin-jacobian"), {});
    host.add("ik", $("#ik-body"), {});
    host.add("rne", $("#dyn-body"), { level: 3, stepper: true, rates: true, ratesOpen: true, chart: true, massGravity: true });
    // "Check my derivation" beside each matrix; the exercise (compose, or the student's).
    host.add("check", $("#kin-link-check"), { target: "link" });
    host.add("check", $("#kin-tool-check"), { target: "tool" });
    host.add("check", $("#kin-jacobian-check"), { target: "jacobian" });
    host.add("check", $("#dyn-check"), { target: "dynamics" });
    host.add("exercise", $("#exercise-body"), { compose: true, level: 3 });
    host.add("control", $("#control-body"), {});
  };
  let panelsOn = false; // the panels are drawn after the view's first frame

  // ---- the header and the view's switches ------------------------------------
  for (const name of TOGGLES) {
    $(`#toggle-${name}`).addEventListener("change", (e) => {
      const on = new Set(state.view);
      if (e.target.checked) on.add(name); else on.delete(name);
      set({ view: TOGGLES.filter((k) => on.has(k)) }, "toggle");
    });
  }
  $("#units-si").addEventListener("change", (e) => {
    state = { ...state, units: e.target.checked ? "si" : "mm" };
    changed({ build: true });
  });
  $("#theme").addEventListener("change", (e) => set({ theme: e.target.value }, "theme"));
  watchTheme(() => changed({}));
  for (const b of document.querySelectorAll(".lang-switch [data-lang]")) {
    b.addEventListener("click", async () => {
      if (b.dataset.lang === t.lang && state.lang === b.dataset.lang) return;
      state = { ...state, lang: b.dataset.lang };
      t = await translatorFor(b.dataset.lang);
      applyLang();
      showViewStatus();
      showCopyStatus();
      showLinkReport();
      changed({ build: true });
    });
  }
  let copyKey = null; // what the copy status says, kept for a change of language
  const showCopyStatus = () => { $("#copy-status").textContent = copyKey ? t(copyKey) : ""; };
  $("#exercise-jump").addEventListener("click", () => {
    const panel = $("#panel-exercise");
    panel.open = true;
    panel.scrollIntoView({ block: "start" });
    panel.querySelector("summary").focus({ preventScroll: true });
  });
  $("#copy-link").addEventListener("click", async () => {
    await writeHash();
    try {
      await navigator.clipboard.writeText(location.href);
      copyKey = "header.copied";
    } catch {
      // No clipboard permission: select the link for the student to copy.
      const field = $("#link-text");
      field.hidden = false;
      field.value = location.href;
      field.select();
      copyKey = "header.pressCopy";
    }
    showCopyStatus();
  });
  parts.frame.addEventListener("click", () => {
    if (!view) return;
    view.viewer.frameAll();
    view.moved();
  });
  // Alt+arrows step the recursion from anywhere on the page.
  document.addEventListener("keydown", (e) => {
    if (e.altKey && (e.key === "ArrowRight" || e.key === "ArrowLeft")) {
      set({ step: state.step + (e.key === "ArrowRight" ? 1 : -1) }, "step");
      e.preventDefault();
    }
  });
  window.addEventListener("hashchange", async () => {
    if (location.hash.slice(1) === lastHash) return;
    const read = await readLink(location.hash);
    adopt(read.robot, read.name);
    state = read.state;
    reportLink(read);
    if (state.lang && langOf(state.lang) !== t.lang) {
      t = await translatorFor(state.lang);
      applyLang();
    }
    view?.viewer.setModel(modelJson);
    changed({ build: true });
  });

  // ---- the view ------------------------------------------------------------
  let firstFrameShown = () => {};
  const firstFrame = new Promise((ok) => { firstFrameShown = ok; });
  const startOn = (m, b) => startView({
    Viewer: m.Viewer,
    backend: b,
    parts,
    onCamera: (camera) => {
      state = { ...state, camera };
      scheduleHash();
    },
    onFrame: (stats) => {
      page.frames = stats.frames;
      if (stats.firstFrameAt !== null && page.perf.firstFrame === undefined) {
        page.perf.firstFrame = stats.firstFrameAt;
        firstFrameShown();
      }
    },
    afterDraw: (viewer, size) => {
      parts.afterDraw(viewer, { t, u: units(state.units === "si"), width: size.w, height: size.h, labels: state.view.includes("labels") });
    },
  });
  try {
    if (backend === "none") throw new Error(page.viewError);
    try {
      view = await startOn(mod, backend);
    } catch (e) {
      page.viewError = String(e.message || e);
      if (backend !== "webgpu") throw e;
      // WebGPU gave no adapter or device: the WebGL2 build draws the view.
      backend = "webgl";
      view = await startOn(await load("webgl"), "webgl");
    }
    page.backend = backend;
    page.viewError = null;
  } catch (e) {
    page.viewError = page.viewError && page.viewError !== String(e.message || e)
      ? `${page.viewError}; WebGL2: ${e.message || e}` : String(e.message || e);
    view = null;
  }
  page.perf.viewStarted = performance.now();

  /** Which API draws the view, or why there is no view (the browser's reason stays as it gave it). */
  function showViewStatus() {
    if (page.perf.viewStarted === undefined) return;
    if (view) {
      parts.badge.textContent = t("view.drawnWith", { api: page.backend === "webgpu" ? "WebGPU" : "WebGL2" });
    } else {
      parts.showMessage(t("view.cannotStart", { why: page.viewError }));
      parts.badge.textContent = t("view.none");
      parts.legend.hidden = true;
    }
  }
  showViewStatus();
  if (view) {
    page.viewer = view.viewer;
    page.stats = view.stats;
    view.viewer.setModel(modelJson);
  }

  // ---- keeping everything in step ------------------------------------------
  async function writeHash() {
    hashPending = false;
    const p = packed ? await packed : null;
    lastHash = rules.toLink(state, p);
    history.replaceState(null, "", `#${lastHash}`);
  }

  function scheduleHash() {
    if (!hashPending) {
      hashPending = true;
      requestAnimationFrame(() => writeHash());
    }
  }

  let motionLoading = null;
  /** Imports the Motion panel (once) and shows it. */
  function loadMotion() {
    motionLoading ??= import("./ui/panels/motion.js").then(() => {
      // Built alone: building every panel again would undo what the reader is
      // typing in another (an IK target half entered).
      const motion = host.add("motion", $("#motion-body"), { title: false });
      host.refresh();
      motion.panel.build(motion.root, motion.ctx);
      changed({});
    }).catch((e) => {
      motionLoading = null;
      console.error(e);
    });
  }

  /** Everything follows the state: the panels (built again on `build`), the header, the view, the link. */
  function changed({ build = false } = {}) {
    const t0 = performance.now();
    theme = resolveTheme(state.theme);
    if (document.documentElement.dataset.theme !== theme) document.documentElement.dataset.theme = theme;
    const res = host.refresh();
    if (panelsOn && state.motion) loadMotion();
    if (panelsOn) {
      if (build) host.build();
      host.update();
    }
    const n = model.joints.length;
    for (const name of TOGGLES) $(`#toggle-${name}`).checked = state.view.includes(name);
    if (state.exercise && state.exercise !== exerciseShown) $("#panel-exercise").open = true;
    // Above the view, so a student on a phone finds the exercise (the panels are below it there).
    // A button, not a link to #panel-exercise: the address's hash is the page's state.
    $("#exercise-banner").hidden = !state.exercise;
    exerciseShown = state.exercise;
    $("#units-si").checked = state.units === "si";
    $("#theme").value = state.theme;
    const { pass, link } = stepGroup(res.rne(), state.step);
    const passName = t(`dyn.${pass}`);
    $("#view-step").textContent = t("view.step", { step: state.step, total: 2 * n, pass: passName, link });
    parts.canvas.setAttribute("aria-label", t("view.canvas", {
      name: robot.name, n, joint: state.joint, step: state.step, pass: passName, link,
    }));
    if (view) {
      view.viewer.show({ ...state, theme });
      if (!state.camera) {
        // A new arm, or a link without a camera: frame the arm as it stands.
        view.viewer.frameAll();
        state = { ...state, camera: Array.from(view.viewer.camera()) };
      }
      view.request();
    }
    page.state = state;
    page.rules = rules;
    scheduleHash();
    (page.perf.updates ||= []).push(performance.now() - t0);
  }

  // The view's state first; the panels (MathML, the slowest layout of the page)
  // once its first frame is on screen (at most a few seconds: a view that cannot
  // present must not hold the panels back).
  changed({});
  if (view) await Promise.race([firstFrame, new Promise((ok) => setTimeout(ok, 3000))]);
  await import("./ui/panels/all.js");
  addPanels();
  panelsOn = true;
  changed({ build: true });
  page.perf.panelsDrawn = performance.now();
  await writeHash();
  page.set = set;
  page.labelBoxes = () => parts.overlay.boxes;
  page.viewSize = () => view?.size();
  page.mod = mod;
  // The Motion panel when it comes near the screen, or at once for a link with a
  // motion: its module is not part of the first load (the budget of tests/browser/page).
  new IntersectionObserver((entries, o) => {
    if (entries.some((e) => e.isIntersecting)) {
      o.disconnect();
      loadMotion();
    }
  }, { rootMargin: "200px 0px" }).observe($("#panel-motion"));
  page.ready = true;
  document.body.dataset.ready = "true";
}

main().catch((e) => {
  console.error(e);
  page.fatal = String(e.message || e);
  const m = document.querySelector("#fatal");
  m.hidden = false;
  m.textContent = t("fatal", { why: page.fatal });
});
