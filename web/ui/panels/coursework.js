// The coursework panels ("Check my derivation", the exercise) are registered at
// once but fetched when first needed: a check box when it is opened, the
// exercise when it is shown or an exercise is open. Their code (check-box.js,
// check-form.js, exercise-panel.js, exercise-items.js) and their strings
// (strings/coursework-*.js) stay out of the page's first load (its 300 KB gzip
// budget, tests/browser/page "measures"); the checker itself is the extra package's.

import { registerPanel } from "./index.js";
import { addStrings } from "../i18n.js";

let strings = null;
let sheet = null;

/** The coursework strings in both languages, added to the tables once. */
export function courseworkStrings() {
  strings ??= Promise.all([import("../strings/coursework-en.js"), import("../strings/coursework-zh-CN.js")])
    .then(([en, zh]) => addStrings({ en: en.default, "zh-CN": zh.default }))
    .catch((e) => {
      strings = null; // a failed download may be tried again
      throw e;
    });
  return strings;
}

/** coursework.css as a sheet, fetched once (null if it cannot be: the panels work unstyled). */
function courseworkSheet() {
  sheet ??= fetch(new URL("../coursework.css", import.meta.url)).then((r) => r.text()).then((css) => {
    const s = new CSSStyleSheet();
    s.replaceSync(css);
    return s;
  }).catch(() => null);
  return sheet;
}

/** Adopts `s` where `root` is drawn: the document, or a widget's shadow root. */
function adopt(root, s) {
  const at = root.getRootNode();
  if (s && at.adoptedStyleSheets && !at.adoptedStyleSheets.includes(s)) at.adoptedStyleSheets = [...at.adoptedStyleSheets, s];
}

/**
 * Registers panel `name` whose code `load()` fetches (a module whose default
 * export is the panel, unregistered) when `needed(root, ctx)` first says so.
 * Until then `stub(root, ctx)` draws it and `before(roots, ctx)` is its
 * `finish`. Once loaded, every root it was shown in is built again.
 */
export function lazyPanel({ name, load, needed, stub = (root) => { root.innerHTML = ""; }, before = () => {} }) {
  let impl = null;
  let loading = null;
  let cssSheet = null;
  const shown = new Map(); // root -> { ctx, listening }
  const start = () => {
    loading ??= Promise.all([load(), courseworkStrings(), courseworkSheet()]).then(([m, , css]) => {
      impl = m.default;
      cssSheet = css;
      let ctx = null;
      for (const [root, entry] of shown) {
        if (!root.isConnected) {
          shown.delete(root);
          continue;
        }
        adopt(root, css);
        if (!entry.listening) impl.listen(root, entry.ctx);
        entry.listening = true;
        impl.build(root, entry.ctx);
        ctx = entry.ctx;
      }
      // Every panel drawn again now the code is here (no change event: nothing moved).
      ctx?.set({}, null);
    }).catch((e) => {
      loading = null;
      console.error(`littlera: the ${name} panel could not load:`, e);
    });
    return loading;
  };
  return registerPanel({
    name,
    build(root, ctx) {
      if (!shown.has(root)) shown.set(root, { ctx, listening: false });
      if (impl) {
        adopt(root, cssSheet); // a widget made after the code came
        return impl.build(root, ctx);
      }
      stub(root, ctx);
      if (needed(root, ctx)) start();
    },
    update(root, ctx) {
      if (impl) impl.update(root, ctx);
      else if (needed(root, ctx)) start();
    },
    listen(root, ctx) {
      if (impl) {
        shown.set(root, { ctx, listening: true });
        impl.listen(root, ctx);
        return;
      }
      shown.set(root, { ctx, listening: false });
      // After the event's own listeners (the stub's records what was opened).
      const wake = () => setTimeout(() => { if (!impl && needed(root, ctx)) start(); });
      // Opened: the panel's own <details> (inside its root) or the one around it.
      root.addEventListener("toggle", wake, true);
      root.parentElement?.closest("details")?.addEventListener("toggle", wake);
    },
    finish(roots, ctx) {
      if (impl) impl.finish?.(roots, ctx);
      else before(roots, ctx);
    },
    summary(ctx) {
      return impl?.summary ? impl.summary(ctx) : "";
    },
  });
}
