// The checks the page and the widget both pass, written once (issue 9: "the
// browser tests run the same checks on the page and the widget"): no horizontal
// overflow, no overlapping labels and none outside the view (from the boxes the
// overlay computed, and from the label spans as the browser laid them out), a
// visible focus ring on the 3D view, the theme (light and dark, the view's
// background too), and axe-core with no violations.
//
// A "target" names what is checked: { kind: "page" } or { kind: "widget", sel }.

import assert from "node:assert/strict";
import { createRequire } from "node:module";

import { decodePng } from "./png.js";

const require = createRequire(import.meta.url);
/** axe-core's browser build, injected into the page by Playwright. */
export const AXE = require.resolve("axe-core/axe.min.js");

/** The viewports every check runs at: a laptop and a phone. */
export const VIEWPORTS = [
  { name: "desktop", width: 1280, height: 800 },
  { name: "phone", width: 390, height: 844 },
];

/** Runs `fn(root, view)` in the page with the target's shadow root (or document) and its .view box. */
function inTarget(page, target, fn, arg) {
  return page.evaluate(([t, src, a]) => {
    const root = t.kind === "page" ? document : document.querySelector(t.sel).shadowRoot;
    const view = root.querySelector(".view");
    // eslint-disable-next-line no-new-func
    return new Function("root", "view", "arg", `return (${src})(root, view, arg);`)(root, view, a);
  }, [target, fn.toString(), arg]);
}

/** The document is no wider than the viewport. */
export async function assertNoHorizontalOverflow(page, what) {
  const { scroll, width, widest } = await page.evaluate(() => {
    const wide = [...document.querySelectorAll("body *")].filter((e) => e.getBoundingClientRect().right > innerWidth + 1)
      .slice(0, 5).map((e) => `${e.tagName.toLowerCase()}${e.id ? `#${e.id}` : ""}.${e.className}`);
    return { scroll: document.documentElement.scrollWidth, width: innerWidth, widest: wide };
  });
  assert.ok(scroll <= width, `${what}: the page lays out at ${scroll} px in a ${width} px viewport (${widest.join(", ")})`);
}

/**
 * No two labels overlap and every one is inside the view: the overlay's boxes,
 * and the spans as laid out (so the boxes are what the reader sees). Returns the count.
 */
export async function assertLabelsApart(page, target, what) {
  const r = await inTarget(page, target, (root, view) => {
    const base = view.getBoundingClientRect();
    const spans = [...view.querySelectorAll(".labels .label")].map((s) => {
      const b = s.getBoundingClientRect();
      return { text: s.textContent, x: b.left - base.left, y: b.top - base.top, w: b.width, h: b.height };
    });
    return { spans, width: base.width, height: base.height };
  });
  const boxes = target.kind === "page"
    ? await page.evaluate(() => window.littlera.labelBoxes())
    : await page.locator(target.sel).evaluate((e) => e.labelBoxes);
  const check = (list, which) => {
    for (const [i, a] of list.entries()) {
      assert.ok(a.x >= -0.5 && a.y >= -0.5 && a.x + a.w <= r.width + 0.5 && a.y + a.h <= r.height + 0.5,
        `${what}: ${which} label "${a.text}" leaves the ${r.width}x${r.height} view at (${a.x}, ${a.y}, ${a.w}x${a.h})`);
      for (const b of list.slice(i + 1)) {
        const apart = a.x + a.w <= b.x + 0.5 || b.x + b.w <= a.x + 0.5 || a.y + a.h <= b.y + 0.5 || b.y + b.h <= a.y + 0.5;
        assert.ok(apart, `${what}: ${which} labels "${a.text}" and "${b.text}" overlap`);
      }
    }
  };
  assert.equal(boxes.length, r.spans.length, `${what}: one span per box`);
  check(boxes, "computed");
  check(r.spans, "laid-out");
  return boxes.length;
}

/**
 * The 3D view's focus ring, reached with the keyboard: drawn (the accent colour
 * along the canvas's edges in a screenshot) and not clipped.
 */
export async function assertFocusRing(page, target, what) {
  const canvas = target.kind === "page" ? page.locator("#view canvas") : page.locator(`${target.sel} canvas`);
  await canvas.evaluate((c) => c.blur());
  const before = decodePng(await canvas.screenshot());
  // Focus by keyboard: from the element just before the canvas, Tab.
  await canvas.evaluate((c) => {
    const probe = document.createElement("button");
    probe.textContent = "probe";
    probe.className = "focus-probe";
    probe.style.position = "fixed";
    probe.style.left = "0";
    probe.style.top = "0";
    c.getRootNode() === document ? c.before(probe) : c.getRootNode().host.before(probe);
    probe.focus();
  });
  let focused = false;
  for (let k = 0; k < 40 && !focused; k++) {
    await page.keyboard.press("Tab");
    focused = await canvas.evaluate((c) => c.getRootNode().activeElement === c && c.matches(":focus-visible"));
  }
  await page.evaluate(() => document.querySelector(".focus-probe")?.remove());
  assert.ok(focused, `${what}: the 3D view takes the keyboard focus`);
  const style = await canvas.evaluate((c) => {
    const s = getComputedStyle(c);
    return { style: s.outlineStyle, width: parseFloat(s.outlineWidth), offset: parseFloat(s.outlineOffset) };
  });
  assert.equal(style.style, "solid", `${what}: a focus outline`);
  assert.ok(style.width >= 2, `${what}: outline ${style.width} px`);
  assert.ok(style.offset <= -style.width + 0.5, `${what}: the ring is drawn inside the view (offset ${style.offset}), so it is not clipped`);
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  const after = decodePng(await canvas.screenshot());
  // Every edge row and column changed: the ring goes all round.
  const changedShare = (img, ref, pick) => {
    let n = 0;
    let all = 0;
    for (let y = 0; y < img.height; y++) {
      for (let x = 0; x < img.width; x++) {
        if (!pick(x, y)) continue;
        const k = (y * img.width + x) * 4;
        all += 1;
        if (Math.abs(img.data[k] - ref.data[k]) + Math.abs(img.data[k + 1] - ref.data[k + 1]) + Math.abs(img.data[k + 2] - ref.data[k + 2]) > 60) n += 1;
      }
    }
    return n / all;
  };
  const edges = {
    top: (x, y) => y === 1, bottom: (x, y) => y === after.height - 2, left: (x, y) => x === 1, right: (x, y) => x === after.width - 2,
  };
  for (const [side, pick] of Object.entries(edges)) {
    const share = changedShare(after, before, pick);
    assert.ok(share > 0.9, `${what}: the focus ring shows along the ${side} edge (${(share * 100).toFixed(0)} %)`);
  }
  await canvas.evaluate((c) => c.blur());
}

/** The resolved theme of the target and its view's background colour (sRGB), from a screenshot corner. */
export async function themeOf(page, target) {
  const theme = await inTarget(page, target, (root) => (root === document
    ? document.documentElement.dataset.theme
    : root.querySelector(".box").dataset.theme));
  const canvas = target.kind === "page" ? page.locator("#view canvas") : page.locator(`${target.sel} canvas`);
  const img = decodePng(await canvas.screenshot());
  const k = (4 * img.width + 4) * 4;
  const ink = await inTarget(page, target, (root) => getComputedStyle(root === document ? document.body : root.querySelector(".box")).color);
  return { theme, corner: [img.data[k], img.data[k + 1], img.data[k + 2]], ink };
}

/** Asserts the target is drawn in `theme` ("light" or "dark"): its panels' ink and the 3D view's background. */
export async function assertTheme(page, target, theme, what) {
  const got = await themeOf(page, target);
  assert.equal(got.theme, theme, `${what}: data-theme`);
  const lum = (rgb) => 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
  const ink = got.ink.match(/\d+/g).map(Number);
  if (theme === "dark") {
    assert.ok(lum(got.corner) < 80, `${what}: a dark 3D background (${got.corner})`);
    assert.ok(lum(ink) > 170, `${what}: light ink (${got.ink})`);
  } else {
    assert.ok(lum(got.corner) > 200, `${what}: a light 3D background (${got.corner})`);
    assert.ok(lum(ink) < 80, `${what}: dark ink (${got.ink})`);
  }
}

/**
 * axe-core on the whole page (open shadow roots included), every rule of its
 * default set; `exclude` leaves out what is not the kit's (mdBook's chrome).
 */
export async function axeViolations(page, { exclude = [] } = {}) {
  if (!(await page.evaluate(() => typeof window.axe === "object"))) await page.addScriptTag({ path: AXE });
  const found = await page.evaluate(async (ex) => {
    const r = await window.axe.run(ex.length ? { exclude: ex.map((s) => [s]) } : document, { resultTypes: ["violations"] });
    return r.violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help, nodes: v.nodes.slice(0, 4).map((n) => n.target.join(" > ")) }));
  }, exclude);
  return found;
}

/** Asserts axe-core finds nothing, listing what it found if it does. */
export async function assertAxeClean(page, what, options) {
  const v = await axeViolations(page, options);
  assert.deepEqual(v.map((x) => `${x.id} (${x.impact}): ${x.help} at ${x.nodes.join("; ")}`), [], `${what}: axe-core violations`);
}
