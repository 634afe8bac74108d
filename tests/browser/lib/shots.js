// Screenshots of the page's 3D view (#canvas) once the GPU has caught up, shared
// by the page's suites (page.test.js, control.test.js).

import { countDiff, decodePng } from "./png.js";
import { ART } from "./paths.js";


/** Waits for the view to draw a frame after the last change. */
export async function settle(page) {
  const n = await page.evaluate(() => window.littlera.frames || 0);
  await page.waitForFunction(() => !window.littlera.viewer.needsRender);
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  return n;
}

/** The canvas alone: overlays hidden while the screenshot is taken. */
export async function canvasShot(page, name) {
  await page.evaluate(() => {
    window.scrollTo(0, 0);
    for (const e of document.querySelectorAll("#view .labels, #view .legend, #view .badge, #view .frame-button")) e.style.visibility = "hidden";
  });
  const png = await page.locator("#canvas").screenshot({ path: name ? `${ART}${name}` : undefined });
  await page.evaluate(() => {
    for (const e of document.querySelectorAll("#view .labels, #view .legend, #view .badge, #view .frame-button")) e.style.visibility = "";
  });
  return decodePng(png);
}

/**
 * The canvas once the GPU has caught up: screenshots until two in a row are the
 * same (SwiftShader may show a frame a few compositor frames after it was drawn).
 * With `unlike`, also until the picture differs from that one.
 */
export async function stableShot(page, name, unlike = null) {
  await settle(page);
  let last = await canvasShot(page);
  for (let k = 0; k < 40; k++) {
    const next = await canvasShot(page);
    if (countDiff(last, next, 0) === 0 && (!unlike || countDiff(unlike, next) > 0)) break;
    last = next;
  }
  return canvasShot(page, name);
}

