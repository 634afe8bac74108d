// What the widget's tests share: opening a page and recording its console,
// bringing a widget into view and waiting for its first frame, screenshots of a
// widget's 3D view with the HTML overlays hidden (so the pixels counted are the
// GPU's), and the pixel tests.

import { decodePng, countUnlike, countDiff } from "./png.js";
import { ART } from "./paths.js";

/** The view's clear colour, sRGB #f4f6fa (the same pixels on WebGPU and WebGL2). */
export const BACKGROUND = [244, 246, 250];

/** Opens `url`, recording console errors, warnings and page errors from the start. */
export async function open(browser, url, { width = 1000, height = 800, colorScheme = "light" } = {}) {
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1, colorScheme });
  const errors = [];
  const warnings = [];
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(m.text());
    if (m.type() === "warning") warnings.push(m.text());
  });
  page.on("pageerror", (e) => errors.push(String(e)));
  // Main-thread tasks over 50 ms, from the start (responsiveness).
  await page.addInitScript(() => {
    window.__longTasks = [];
    try {
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) window.__longTasks.push(e.duration);
      }).observe({ type: "longtask", buffered: true });
    } catch {
      // No long-task timing in this browser.
    }
  });
  // Chromium asks every page without an icon for /favicon.ico; that 404 is not the page's.
  await page.route("**/favicon.ico", (route) => route.fulfill({ status: 204, body: "" }));
  await page.goto(url);
  await page.waitForFunction(() => customElements.get("littlera-arm") !== undefined);
  return { page, errors, warnings };
}

/** Scrolls widget `sel` into view and waits for its first frame (or the reason there is none). */
export async function reveal(page, sel) {
  const el = page.locator(sel);
  // Widgets above grow as they start (their panels appear), so scroll again until
  // this one has started, is on screen, and has drawn or given up.
  const deadline = Date.now() + 30000;
  let ready = null;
  while (!ready && Date.now() < deadline) {
    await el.scrollIntoViewIfNeeded();
    ready = await el.evaluate((e) => Promise.race([e.ready, new Promise((ok) => setTimeout(() => ok(null), 1000))]));
  }
  if (!ready) return { error: "no first frame within 30 s" };
  if (!ready.error) await settle(page, sel);
  return ready;
}

/** Waits until `sel` has drawn everything asked of it, then for the compositor. */
export async function settle(page, sel) {
  await page.waitForFunction((s) => {
    const el = document.querySelector(s);
    const stage = customElements.get("littlera-arm").stage;
    return el && el.frames > 0 && !(stage && stage.dirty.has(el));
  }, sel);
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
}

/** A screenshot of a widget's 3D view alone: the labels, legend, badge and target marker hidden. */
export async function viewShot(page, sel, name) {
  const overlays = ".labels, .legend, .badge, .target, .frame-button";
  await page.locator(sel).evaluate((e, o) => {
    for (const x of e.shadowRoot.querySelectorAll(o)) x.style.visibility = "hidden";
  }, overlays);
  // The view's canvas (a motion widget's plots are canvases too).
  const png = await page.locator(`${sel} canvas#canvas`).screenshot({ path: name ? `${ART}${name}` : undefined });
  await page.locator(sel).evaluate((e, o) => {
    for (const x of e.shadowRoot.querySelectorAll(o)) x.style.visibility = "";
  }, overlays);
  return decodePng(png);
}

/** A screenshot of the whole widget, as a reader sees it. */
export async function widgetShot(page, sel, name) {
  await page.locator(sel).screenshot({ path: `${ART}${name}` });
}

/**
 * Pixels of the arm and its frames: unlike the background by more than the grid
 * lines are (a canvas with only the clear colour and the grid counts almost none).
 */
export const armPixels = (img) => countUnlike(img, BACKGROUND, 60);

export { countDiff, countUnlike, decodePng };
