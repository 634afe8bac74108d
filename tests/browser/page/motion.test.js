// The Motion panel in a real browser, on the page and in a widget, once per
// backend (WebGPU, WebGL2) with one browser each: a motion from a link is planned
// (by web/pkg-extra, loaded only then), its plots drawn (uPlot, loaded only
// then), the timeline scrubbed with the keyboard and by dragging on a plot, and
// played; the arm in the view, the kinematics and the Newton-Euler panels follow
// the instant, and the link holds the motion and the time. A widget with
// view="motion" does not play by itself, plays from its button and shows its
// plots with controls="all". Screenshots go to test-artifacts/motion-*.png.

import { after, before, describe, test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";

import { BACKENDS, launch, openPage } from "../lib/chromium.js";
import { serveWidget } from "../lib/server.js";
import { armPixels, countDiff, reveal, settle, viewShot } from "../lib/widget.js";
import { decodePng } from "../lib/png.js";
import { ART, WEB } from "../lib/paths.js";

const TO_DEG = [0, 60, -90, 30, 0];
const TO = TO_DEG.map((d) => (d * Math.PI) / 180);
const LINK = "#model=littlera&motion=quintic,2,0,0,0,0,0,0,0,60,-90,30,0";
const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);

const WIDGETS = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Motion widgets</title>
<link rel="icon" href="data:,"><script type="module" src="/widget/littlera-widget.js"></script>
<style>littlera-arm { display: block; width: 720px; margin: 8px; }</style></head><body>
<littlera-arm id="all" view="motion" controls="all" height="300"
  motion="quintic 0 0 0 0 0 to 0 60 -90 30 0 in 2 s"></littlera-arm>
<littlera-arm id="spec" view="motion" height="240" motion="lift.json"></littlera-arm>
</body></html>`;
const SPEC = JSON.stringify({ kind: "cubic", from: [0, 0, 0, 0, 0], to: [0, 1, -1.5, 0.5, 0], duration: 1.5 });

/** The canvas of the page's view, overlays hidden. */
async function pageView(page, name) {
  await page.evaluate(() => {
    for (const e of document.querySelectorAll("#view .labels, #view .legend, #view .badge, #view .frame-button")) e.style.visibility = "hidden";
  });
  await page.waitForFunction(() => !window.littlera.viewer.needsRender);
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  const png = decodePng(await page.locator("#canvas").screenshot({ path: `${ART}${name}` }));
  await page.evaluate(() => {
    for (const e of document.querySelectorAll("#view .labels, #view .legend, #view .badge, #view .frame-button")) e.style.visibility = "";
  });
  return png;
}

for (const backend of BACKENDS) {
  describe(`motion on ${backend}`, () => {
    let server;
    let browser;
    before(async () => {
      server = await serveWidget({ mounts: { "/": WEB }, pages: { "/motion-widgets.html": WIDGETS, "/lift.json": SPEC } });
      browser = await launch(backend);
    });
    after(async () => {
      await browser?.close();
      await server?.close();
    });

    test("the page: a motion from a link is planned, plotted, scrubbed, dragged and played", async () => {
      const { page, errors } = await openPage(browser, `${server.url}/index.html${LINK}`);
      const motion = page.locator("#motion-body");
      await page.waitForFunction(() => window.littlera.state.motion?.path?.length === 3 * 201);
      await motion.locator("figure[data-plot]").nth(4).waitFor();
      assert.deepEqual(await motion.locator("figure[data-plot]").evaluateAll((f) => f.map((x) => x.dataset.plot)),
        ["q", "qd", "qdd", "tau", "split"]);
      assert.equal(await motion.locator("canvas").count(), 5, "five uPlot canvases");
      assert.match(await motion.locator('[data-part="motion-status"]').textContent(), /201 samples/);
      // The extra package came with the motion; nothing of it before (the measured first load is without).
      assert.ok(server.log.some((e) => e.path.endsWith("pkg-extra/littlera_bg.wasm")));
      assert.ok(server.log.some((e) => e.path.endsWith("vendor/uplot/uPlot.js")));
      const start = await pageView(page, `motion-${backend}-page-start.png`);

      // Scrub to the end with the keyboard: the arm is at the end pose, at rest.
      await motion.locator('[data-motion="time"]').focus();
      await page.keyboard.press("End");
      await page.waitForFunction(() => window.littlera.state.motion.time === 2);
      const s = await page.evaluate(() => window.littlera.state);
      s.q.forEach((x, i) => close(x, TO[i], 1e-12, `q[${i}] at the end`));
      s.qd.forEach((x, i) => close(x, 0, 1e-12, `qd[${i}] at the end`));
      assert.equal(await motion.locator('[data-part="motion-time"]').textContent(), "t = 2.00 s of 2.00 s");
      const end = await pageView(page, `motion-${backend}-page-end.png`);
      assert.ok(countDiff(start, end) > 2000, "the arm moved in the view");
      // The link holds the motion and the time.
      await page.waitForFunction(() => location.hash.includes("motion=quintic,2,2,"));

      // Ten steps back, t = 1.9 s: the Newton-Euler stepper's τ (rne at the state's
      // instant) is the τ the plots and the table show for that sample.
      for (let k = 0; k < 10; k++) await page.keyboard.press("ArrowLeft");
      await page.waitForFunction(() => Math.abs(window.littlera.state.motion.time - 1.9) < 1e-9);
      const tau = await page.evaluate(() => {
        const st = window.littlera.state;
        return window.littlera.robot.rne(st.q, st.qd, st.qdd, { steps: false }).tau;
      });
      assert.ok(tau.some((x) => Math.abs(x) > 1e-3), "τ is not zero near the end");
      await motion.locator('[data-part="motion-table"] summary').click();
      await motion.locator("table.motion-values").waitFor();
      assert.equal(await motion.locator("table.motion-values tbody tr").count(), 21, "every tenth sample");
      const cells = await motion.locator("table.motion-values tbody tr").filter({ hasText: "1.90" }).first()
        .locator("td").allTextContents();
      const shown = cells.slice(5, 10).map((c) => Number(c.replace("−", "-")));
      shown.forEach((x, i) => close(x, tau[i], Math.max(1e-12, 6e-4 * Math.abs(tau[i])), `τ${i + 1} in the table`));

      // Dragging on the q plot moves the instant to where the pointer is.
      const over = motion.locator('figure[data-plot="q"] .u-over');
      await over.scrollIntoViewIfNeeded();
      const box = await over.boundingBox();
      await page.mouse.move(box.x + box.width * 0.25, box.y + box.height / 2);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2, { steps: 4 });
      await page.mouse.up();
      const dragged = await page.evaluate(() => window.littlera.state.motion.time);
      close(dragged, 1, 0.03, "the time after dragging to the plot's middle");

      // Play from the start (Home, then the button): the time runs to the end, the view redraws.
      await motion.locator('[data-motion="time"]').focus();
      await page.keyboard.press("Home");
      await page.waitForFunction(() => window.littlera.state.motion.time === 0);
      const frames = await page.evaluate(() => window.littlera.frames);
      await motion.locator('[data-action="motion-play"]').click();
      await page.waitForFunction(() => window.littlera.state.motion.time > 0, null, { timeout: 20000 });
      await page.waitForFunction(() => window.littlera.state.motion.time === 2, null, { timeout: 30000 });
      assert.equal(await motion.locator('[data-action="motion-play"]').getAttribute("aria-pressed"), "false");
      assert.ok(await page.evaluate((f) => window.littlera.frames > f + 2, frames), "the view redrew while playing");
      await page.locator("#panel-motion").screenshot({ path: `${ART}motion-${backend}-panel.png` });
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("the page: a motion planned from the form, ending at the current pose", async () => {
      const seen = server.log.length;
      const { page, errors } = await openPage(browser, `${server.url}/index.html#model=littlera&q=10,40,-60,20,0`);
      const motion = page.locator("#motion-body");
      // The panel's module comes when the panel is near the screen (not in the first load).
      assert.equal(await motion.locator('[data-part="motion-status"]').count(), 0);
      await page.locator("#panel-motion").scrollIntoViewIfNeeded();
      await motion.locator('[data-part="motion-status"]').waitFor();
      assert.match(await motion.locator('[data-part="motion-status"]').textContent(), /No motion yet/);
      // Without a motion, neither the extra package nor uPlot is downloaded.
      const fetched = server.log.slice(seen).map((e) => e.path);
      assert.ok(!fetched.some((p) => p.includes("pkg-extra") || p.includes("uplot")), fetched.join(" "));
      await motion.locator('[data-motion="from"]').fill("0, 30, -45, 20, 0");
      await motion.locator('[data-action="motion-to-pose"]').click();
      assert.equal(await motion.locator('[data-motion="to"]').inputValue(), "10, 40, -60, 20, 0");
      await motion.locator('[data-motion="kind"]').selectOption("line");
      await motion.locator('[data-motion="duration"]').fill("20");
      await motion.locator('[data-action="motion-plan"]').click();
      await page.waitForFunction(() => window.littlera.state.motion?.path?.length > 300);
      const st = await page.evaluate(() => window.littlera.state);
      assert.equal(st.motion.kind, "line");
      // A Cartesian line: the tool's path is straight.
      const p = [];
      for (let k = 0; k < st.motion.path.length; k += 3) p.push(st.motion.path.slice(k, k + 3));
      const [a, b] = [p[0], p[p.length - 1]];
      const d = b.map((x, i) => x - a[i]);
      const len = Math.hypot(...d);
      for (const x of p) {
        const r = x.map((v, i) => v - a[i]);
        const s = r.reduce((acc, v, i) => acc + v * d[i], 0) / len;
        const off = Math.hypot(...r.map((v, i) => v - (s * d[i]) / len));
        assert.ok(off < 1e-6, `a path point ${off} m off the line`);
      }
      // Play with K on the timeline, pause with K: the time stops.
      await motion.locator('[data-motion="time"]').focus();
      await page.keyboard.press("k");
      await page.waitForFunction(() => window.littlera.state.motion.time > 0.2, null, { timeout: 20000 });
      await page.keyboard.press("k");
      assert.equal(await motion.locator('[data-action="motion-play"]').getAttribute("aria-pressed"), "false");
      const paused = await page.evaluate(() => window.littlera.state.motion.time);
      assert.ok(paused > 0.2 && paused < 20, `paused at ${paused} s`);
      await page.waitForTimeout(300);
      assert.equal(await page.evaluate(() => window.littlera.state.motion.time), paused, "paused");
      // A bad field says so, and plans nothing.
      await motion.locator('[data-motion="to"]').fill("1, 2");
      await motion.locator('[data-action="motion-plan"]').click();
      assert.match(await motion.locator('[data-part="motion-status"]').textContent(), /Type 5 joint values/);
      assert.equal(await motion.locator('[data-motion="to"]').getAttribute("aria-invalid"), "");
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("the widget: view=motion waits for its play button, plays, and plots with controls=all", async () => {
      const page = await browser.newPage({ viewport: { width: 800, height: 1400 }, deviceScaleFactor: 1 });
      const errors = [];
      page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
      page.on("pageerror", (e) => errors.push(String(e)));
      await page.goto(`${server.url}/motion-widgets.html`);
      const ready = await reveal(page, "#all");
      assert.ok(!ready.error, ready.error);
      const shadow = (sel, fn) => page.locator(sel).evaluate((e, f) => new Function("root", f)(e.shadowRoot), fn);
      await page.waitForFunction(() => document.querySelector("#all").shadowRoot.querySelectorAll("figure[data-plot]").length === 5);
      await settle(page, "#all");
      const first = await viewShot(page, "#all", `motion-${backend}-widget-start.png`);
      assert.ok(armPixels(first) > 1000, "the arm is drawn");
      // No autoplay.
      await page.waitForTimeout(400);
      assert.equal(await page.locator("#all").evaluate((e) => e.state.motion.time), 0);
      // Play: the time runs and the arm moves.
      await shadow("#all", "root.querySelector('[data-action=\"motion-play\"]').click()");
      await page.waitForFunction(() => document.querySelector("#all").state.motion.time > 1.0, null, { timeout: 20000 });
      await page.waitForFunction(() => document.querySelector("#all").state.motion.time === 2, null, { timeout: 20000 });
      await settle(page, "#all");
      const last = await viewShot(page, "#all", `motion-${backend}-widget-end.png`);
      assert.ok(countDiff(first, last) > 1000, "the arm moved");
      const q = await page.locator("#all").evaluate((e) => e.q);
      q.forEach((x, i) => close(x, TO[i], 1e-12, `the widget's q[${i}] at the end`));
      assert.match(await page.locator("#all").evaluate((e) => e.shadowRoot.querySelector(".readout").textContent), /t = 2\.00 s of 2\.00 s/);
      await page.locator("#all").screenshot({ path: `${ART}motion-${backend}-widget.png` });

      // A spec by URL, without controls: the play button and the timeline, no plots.
      const ready2 = await reveal(page, "#spec");
      assert.ok(!ready2.error, ready2.error);
      await page.waitForFunction(() => document.querySelector("#spec").state.motion?.path?.length === 3 * 201);
      const spec = await page.locator("#spec").evaluate((e) => ({
        kind: e.state.motion.kind, duration: e.state.motion.duration,
        play: Boolean(e.shadowRoot.querySelector('[data-action="motion-play"]')),
        plots: e.shadowRoot.querySelectorAll("figure[data-plot]").length,
      }));
      assert.deepEqual(spec, { kind: "cubic", duration: 1.5, play: true, plots: 0 });
      // A bad motion attribute is reported, the last good motion stays.
      await page.locator("#spec").evaluate((e) => e.setAttribute("motion", "quintic 1 2 to 3 in 2 s"));
      await page.waitForFunction(() => /motion: the start: 2 entries/.test(document.querySelector("#spec").shadowRoot.textContent));
      assert.deepEqual(errors, []);
      await page.close();
    });
  });
}

test("the vendored uPlot is the version package.json pins", () => {
  const pinned = JSON.parse(readFileSync(new URL("../../../package.json", import.meta.url))).devDependencies.uplot;
  const vendored = readFileSync(new URL("../../../web/vendor/uplot/VERSION", import.meta.url), "utf8").trim();
  assert.equal(vendored, pinned, "run scripts/vendor-uplot.sh after changing uPlot's version");
  const installed = new URL("../../../node_modules/uplot/dist/uPlot.iife.min.js", import.meta.url);
  const copy = readFileSync(new URL("../../../web/vendor/uplot/uPlot.js", import.meta.url), "utf8");
  assert.equal(copy, `${readFileSync(installed, "utf8")}\nexport default uPlot;\n`);
});
