// What every <littlera-arm> on a page shares: the WebAssembly module (loaded once,
// relative to this file's own URL, so the widget works from any folder or CDN
// path) and one 3D viewer that draws every widget.
//
// The WebGL context limit (Chromium keeps about 16 per page and drops the oldest)
// is met by never holding more than one: a single `Viewer` draws on one canvas
// that is not in the page, and each widget's picture is copied from it into the
// widget's own 2D canvas (drawImage, in the same task as the draw, while the
// drawing buffer is still valid). The same is done on WebGPU: one device for the
// page instead of one per widget, and widgets after the first start at once.
// A widget's state (model, q, camera, size) is loaded into the viewer before its
// frame; only widgets that changed and are on screen are drawn, a few per
// animation frame, so a page with many widgets stays responsive. One stylesheet
// and one visibility observer serve them all too.

const PKG_WEBGPU = new URL("../pkg/littlera.js", import.meta.url);
const PKG_WEBGL = new URL("../pkg-webgl/littlera.js", import.meta.url);

// The one stylesheet (web/ui/style.css), fetched once and adopted by every widget.
export const sheet = fetch(new URL("../ui/style.css", import.meta.url))
  .then((r) => r.text())
  .then((css) => {
    const s = new CSSStyleSheet();
    s.replaceSync(css);
    return s;
  })
  .catch(() => null);

// Every widget's visibility from one observer, with a margin so the module and
// the first frame are under way just before a widget scrolls in.
let observer = null;
/** Tells `el` (its `visibilityChanged(on)`) when it comes near the screen or leaves it. */
export function watch(el) {
  observer ||= new IntersectionObserver((entries) => {
    for (const e of entries) e.target.visibilityChanged(e.isIntersecting);
  }, { rootMargin: "150px 0px" });
  observer.observe(el);
}

/** Timings and counts, for tests and the curious (`customElements.get("littlera-arm").stats`). */
export const stats = {
  backend: null,
  moduleUrl: null,
  moduleLoads: 0,
  moduleReadyAt: null,
  viewerCreatedAt: null,
  firstFrameAt: null,
  frames: 0,
  drawMs: [],
  viewerError: null,
  viewersCreated: 0,
  contextLosses: 0,
};

let runtimePromise = null;
let theStage = null;

/** The shared stage, once the module has loaded (null before). */
export const stage = () => theStage;

/**
 * The module, loaded once: WebGPU's build (pkg/) where the browser gives a WebGPU
 * adapter, else the WebGL2 build (pkg-webgl/). Both have the JS API (`Robot`) and
 * the `Viewer`. Resolves to `{ mod, backend, stage }`.
 */
export function runtime() {
  runtimePromise ||= (async () => {
    let adapter = null;
    if (globalThis.navigator?.gpu) {
      try {
        adapter = await navigator.gpu.requestAdapter();
      } catch {
        adapter = null;
      }
    }
    const backend = adapter ? "webgpu" : "webgl";
    const mod = await loadModule(backend);
    stats.moduleReadyAt = performance.now();
    theStage = new Stage(mod, backend);
    return { mod, backend, stage: theStage };
  })();
  return runtimePromise;
}

const modules = new Map();
function loadModule(backend) {
  const url = (backend === "webgpu" ? PKG_WEBGPU : PKG_WEBGL).href;
  if (!modules.has(url)) {
    modules.set(url, (async () => {
      const mod = await import(url);
      await mod.default();
      stats.moduleLoads += 1;
      stats.moduleUrl ||= url;
      return mod;
    })());
  }
  return modules.get(url);
}

/** The shared viewer, and the queue of widgets waiting for a frame. */
class Stage {
  constructor(mod, backend) {
    this.mod = mod;
    this.backend = backend;
    this.viewer = null;
    this.canvas = null;
    this.creating = null;
    this.failed = null;
    this.dirty = new Set();
    this.scheduled = false;
    this.loaded = null; // { widget, version, model } the viewer holds now
    this.registered = new Set();
  }

  /** The viewer, created on first use: WebGPU, else the WebGL2 build; rejects if neither works. */
  ensure() {
    if (this.viewer) return Promise.resolve(this.viewer);
    if (this.failed) return Promise.reject(this.failed);
    this.creating ||= (async () => {
      const tries = this.backend === "webgpu" ? ["webgpu", "webgl"] : ["webgl"];
      const reasons = [];
      for (const b of tries) {
        try {
          const mod = b === this.backend ? this.mod : await loadModule(b);
          const canvas = document.createElement("canvas");
          canvas.width = 300;
          canvas.height = 150;
          const viewer = await mod.Viewer.create(canvas, b);
          canvas.addEventListener("webglcontextlost", (e) => {
            e.preventDefault();
            this.lost(viewer);
          });
          this.viewer = viewer;
          this.canvas = canvas;
          this.loaded = null;
          stats.backend = b;
          stats.viewersCreated += 1;
          stats.viewerCreatedAt ??= performance.now();
          return viewer;
        } catch (e) {
          reasons.push(`${b}: ${e?.message || e}`);
        }
      }
      this.failed = new Error(reasons.join("; "));
      stats.viewerError = this.failed.message;
      throw this.failed;
    })().finally(() => {
      this.creating = null;
    });
    return this.creating;
  }

  /** The context was lost (the host page used up the browser's WebGL contexts): start again. */
  lost(viewer) {
    if (this.viewer !== viewer) return;
    stats.contextLosses += 1;
    this.viewer = null;
    this.canvas = null;
    this.loaded = null;
    // The Viewer is not freed (its GL calls on a lost context must not run again);
    // the widgets keep their pictures, and the next frame asked for makes a new one.
    this.schedule();
  }

  widgets() {
    return [...this.registered];
  }

  register(w) {
    this.registered.add(w);
  }

  unregister(w) {
    this.registered.delete(w);
    this.dirty.delete(w);
    if (this.loaded?.widget === w) this.loaded = null;
  }

  /** Asks for a frame of `w` (drawn when it is on screen). */
  request(w) {
    if (this.failed) {
      // Neither backend works: a widget that starts later is told at once.
      if (w.drawable()) w.noView(this.failed);
      return;
    }
    this.dirty.add(w);
    this.schedule();
  }

  schedule() {
    if (this.scheduled || this.failed) return;
    this.scheduled = true;
    requestAnimationFrame((now) => this.frame(now));
  }

  async frame() {
    this.scheduled = false;
    const ready = [...this.dirty].filter((w) => w.visible && w.drawable());
    if (!ready.length) return;
    let viewer = this.viewer;
    if (!viewer) {
      if (this.creating) return; // the frame after creation draws what is waiting
      try {
        viewer = await this.ensure();
      } catch (e) {
        for (const w of this.widgets()) w.noView(e);
        return;
      }
    }
    // Widgets of one size together: the shared canvas is resized only between sizes.
    ready.sort((a, b) => a.pixelSize().cssW - b.pixelSize().cssW || a.pixelSize().cssH - b.pixelSize().cssH);
    const t0 = performance.now();
    for (const w of ready) {
      if (this.viewer !== viewer) break;
      // A few widgets per animation frame: the page keeps answering input.
      if (performance.now() - t0 > 12) break;
      const d0 = performance.now();
      this.bind(w);
      if (!viewer.render()) continue; // no texture this frame: next one
      w.copy(this.canvas);
      this.dirty.delete(w);
      w.afterDraw(viewer);
      stats.frames += 1;
      stats.drawMs.push(performance.now() - d0);
      if (stats.drawMs.length > 500) stats.drawMs.shift();
      if (stats.firstFrameAt === null) {
        // On screen once the browser composites: the next animation frame.
        requestAnimationFrame(() => {
          stats.firstFrameAt ??= performance.now();
        });
      }
    }
    if ([...this.dirty].some((w) => w.visible && w.drawable())) this.schedule();
  }

  /**
   * Loads `w` into the viewer: its model (only if the viewer holds another), its
   * size, its state (only if it changed: `viewer.show`, the whole state at once)
   * and its camera (framing the arm when it has none yet); runs `fn(viewer)` and
   * keeps the camera it leaves. Returns `fn`'s result.
   */
  bind(w, fn) {
    const v = this.viewer;
    if (!v) return undefined;
    const loaded = this.loaded;
    if (!loaded || loaded.model !== w.modelJson) v.setModel(w.modelJson);
    // An imported URDF's meshes (setModel drops them for another arm).
    if (!loaded || loaded.model !== w.modelJson || loaded.meshes !== w.meshes) v.setMeshes(w.meshes ?? []);
    const { cssW, cssH, ratio } = w.pixelSize();
    v.resize(cssW, cssH, ratio);
    if (!loaded || loaded.widget !== w || loaded.version !== w.version || loaded.model !== w.modelJson) {
      v.show(w.viewState());
    }
    this.loaded = { widget: w, version: w.version, model: w.modelJson, meshes: w.meshes };
    if (w.camera) {
      v.setCamera(w.camera);
    } else {
      v.frameAll();
      w.camera = Array.from(v.camera());
    }
    const out = fn?.(v);
    w.camera = Array.from(v.camera());
    return out;
  }
}
