// Debian's Chromium, headless, with the flags of shared/notes/browser.md: WebGPU
// through SwiftShader (all five flags, no --disable-gpu), or WebGL2 through
// ANGLE/SwiftShader with WebGPU left off (so the page falls back to its WebGL2 build).

import { chromium } from "playwright-core";

export const BACKENDS = ["webgpu", "webgl"];

const BASE = ["--headless=new", "--no-sandbox", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync"];
const WEBGPU = ["--enable-unsafe-webgpu", "--enable-features=Vulkan", "--use-vulkan=swiftshader",
  "--enable-unsafe-swiftshader", "--use-angle=swiftshader"];
const WEBGL = ["--disable-gpu", "--disable-features=WebGPU"];

/** Chromium for `backend`: "webgpu", "webgl", or "none" (no WebGPU, no WebGL either). */
export async function launch(backend) {
  // Playwright gives each launch a fresh temporary profile (the --user-data-dir of the notes).
  const extra = { webgpu: WEBGPU, webgl: WEBGL, none: [...WEBGL, "--disable-3d-apis"] }[backend];
  const args = [...BASE, ...extra];
  return chromium.launch({ executablePath: process.env.CHROMIUM || "/usr/bin/chromium", args });
}

/** A page that records console errors and page errors; `locale` sets the browser's language (navigator.languages). */
export async function openPage(browser, url, { width = 1400, height = 1000, locale = undefined } = {}) {
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1, ...(locale ? { locale } : {}) });
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForFunction(() => window.littlera && (window.littlera.ready || window.littlera.fatal));
  const fatal = await page.evaluate(() => window.littlera.fatal);
  if (fatal) throw new Error(`page failed: ${fatal}`);
  return { page, errors };
}

/** Waits until the view has drawn at least `n` frames in total. */
export async function framesAtLeast(page, n) {
  await page.waitForFunction((k) => (window.littlera.frames || 0) >= k, n);
}

/**
 * Options for a test whose subject is the same on either backend (the panels'
 * logic, the checker, the grading): it runs on WebGPU; on WebGL2 it is listed as
 * skipped, saying why. Every test of what is drawn runs on both.
 */
export function logicOnly(backend) {
  return backend === "webgpu" ? {} : { skip: "the same panels and API on either backend: run on WebGPU" };
}
