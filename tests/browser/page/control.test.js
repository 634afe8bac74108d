// The Control panel (web/ui/panels/control.js) in a real browser, on WebGPU and on
// WebGL2: on the page (#panel-control) and in a widget with view="control". A run
// happens in the lazily loaded package web/pkg-extra; the numbers the panel shows
// are compared with the same simulation run by the API (arm.simulate) in the page,
// the arm is drawn where the run ends with the reference arm (q_r = q + error) pale
// beside it, the play button plays the run in real time, and a payload the model
// lacks makes computed torque track worse. Screenshots go to test-artifacts/.
//
//   node --test tests/browser/page/control.test.js        (after make build)

import { after, before, describe, test } from "node:test";
import assert from "node:assert/strict";


import { BACKENDS, launch, openPage, framesAtLeast } from "../lib/chromium.js";
import { serve, serveWidget } from "../lib/server.js";
import { countDiff, open, reveal } from "../lib/widget.js";
import { stableShot } from "../lib/shots.js";
import { ART, WEB } from "../lib/paths.js";


/** Presses Run in `root`; the status line's worst error (rad) once that run has finished. */
async function runAndWait(page, root) {
  const sel = `${root} [data-part="control-status"]`;
  const before = Number((await page.locator(sel).getAttribute("data-runs")) ?? 0);
  await page.locator(`${root} [data-action="control-run"]`).click();
  await page.waitForFunction(([s, b]) => Number(document.querySelector(s)?.dataset.runs ?? 0) > b, [sel, before], { timeout: 60000 });
  return Number(await page.locator(sel).getAttribute("data-worst"));
}

for (const backend of BACKENDS) {
  describe(`the Control panel on ${backend}`, () => {
    let server;
    let browser;
    before(async () => {
      server = await serve(WEB);
      browser = await launch(backend);
    });
    after(async () => {
      await browser?.close();
      await server?.close();
    });

    test("on the page: a run equals arm.simulate, moves the arm, and a payload the model lacks tracks worse", async () => {
      const { page, errors } = await openPage(browser, server.url);
      await framesAtLeast(page, 1);
      await page.locator("#panel-control summary").click();
      const root = "#panel-control";
      // The extra package is not fetched before the panel asks for it.
      assert.equal(await page.evaluate(() => performance.getEntriesByType("resource").some((r) => r.name.includes("pkg-extra"))), false);
      const home = await page.evaluate(() => window.littlera.state.q);
      const exact = await runAndWait(page, root);
      // The same run by the API, in the page's extra package: the default reference
      // moves joints 2 and 3 by 30 degrees in 1.5 s, and the run lasts 0.5 s more.
      const want = await page.evaluate(async (from) => {
        const { extraRobot } = await import("./ui/extra.js");
        const L = window.littlera;
        const arm = await extraRobot(JSON.stringify(L.robot.model()));
        const limits = arm.limits();
        const to = from.map((x, i) => Math.min(limits[i][1], Math.max(limits[i][0], x + (i === 1 ? Math.PI / 6 : i === 2 ? -Math.PI / 6 : 0))));
        const run = arm.simulate({
          controller: { kind: "computed-torque", naturalFrequency: 20, damping: 1 },
          reference: { kind: "quintic", from, to, duration: 1.5 }, duration: 2, step: 1e-3, outputStep: 5e-3,
        });
        const n = arm.dof;
        const end = Array.from(run.q.subarray((run.samples - 1) * n));
        const endError = Array.from(run.error.subarray((run.samples - 1) * n));
        return { worst: run.error.reduce((m, e) => Math.max(m, Math.abs(e)), 0), end, reference: end.map((x, i) => x + endError[i]) };
      }, home);
      assert.ok(Math.abs(want.worst - exact) <= 1e-12 * want.worst, `panel ${exact} vs API ${want.worst}`);
      // The arm is shown where the run ends.
      const q = await page.evaluate(() => window.littlera.state.q);
      q.forEach((x, i) => assert.ok(Math.abs(x - want.end[i]) < 1e-12, `q[${i}] ${x} vs ${want.end[i]}`));
      // ... with the reference arm there too: q_r = q + (q_r - q).
      const reference = await page.evaluate(() => window.littlera.state.reference);
      assert.equal(reference.length, q.length);
      reference.forEach((x, i) => assert.ok(Math.abs(x - want.reference[i]) < 1e-12, `reference[${i}] ${x} vs ${want.reference[i]}`));
      // Computed torque with the exact model, continuous control: the error is tiny.
      assert.ok(exact > 0 && exact < 1e-3, `worst error ${exact} rad`);
      const state = await page.evaluate(() => window.littlera.state);
      assert.equal(state.control.controller, "computed-torque");
      assert.ok(state.control.time > 1.9, `time ${state.control.time}`);
      // The plots: the error and the torques (no wall, so no contact force).
      await page.waitForFunction(() => document.querySelectorAll('#panel-control [data-plot] canvas').length === 2);
      assert.deepEqual(await page.locator("#panel-control [data-plot]").evaluateAll((f) => f.map((x) => x.dataset.plot)), ["error", "tau"]);
      // The link carries the choices.
      assert.match(await page.evaluate(() => location.hash), /control=computed-torque,20,1,0,0,0,/);
      await page.locator(`${root}`).screenshot({ path: `${ART}${backend}-control-panel.png` });
      // A 0.5 kg payload the controller's model lacks: tracking is far worse.
      await page.locator(`${root} [data-control="payload"]`).fill("0.5");
      await page.locator(`${root} [data-control="payload"]`).press("Enter");
      await page.locator(`${root} [data-control="payload"]`).blur();
      const loaded = await runAndWait(page, root);
      assert.ok(loaded > 100 * exact, `payload: worst ${loaded} rad vs ${exact} exact`);
      // PD plus gravity, and the time slider shows the run's start again.
      await page.locator(`${root} [data-control="controller"]`).selectOption("pd-gravity");
      const pd = await runAndWait(page, root);
      assert.ok(pd > exact, `PD plus gravity ${pd} vs computed torque ${exact}`);
      await page.locator(`${root} [data-control="time"]`).fill("0");
      await page.waitForFunction(() => window.littlera.state.control.time === 0);
      // Play: the time runs from 0 to the run's end (2 s) at the clock's pace, the
      // arm with it, and the button reads Play again at the end.
      const play = page.locator(`${root} [data-action="control-play"]`);
      assert.equal(await play.textContent(), "Play");
      const started = Date.now();
      await play.click();
      await page.waitForFunction(() => window.littlera.state.control.time > 0.5);
      assert.equal(await play.getAttribute("aria-pressed"), "true");
      await page.waitForFunction(() => window.littlera.state.control.time >= 2 - 1e-9, null, { timeout: 20000 });
      const took = (Date.now() - started) / 1000;
      assert.ok(took >= 1.5, `played 2 s of the run in ${took} s`);
      await page.waitForFunction((sel) => document.querySelector(sel).textContent === "Play", `${root} [data-action="control-play"]`);
      // Half way through PD plus gravity's move, the reference arm shows beside the
      // simulated one: the view without it differs by the pale arm's pixels.
      await page.locator(`${root} [data-control="time"]`).fill("0.75");
      await page.waitForFunction(() => window.littlera.state.control.time === 0.75 && window.littlera.state.reference.length > 0);
      const mid = await page.evaluate(() => window.littlera.state);
      const apart = Math.max(...mid.reference.map((x, i) => Math.abs(x - mid.q[i])));
      assert.ok(apart > 1e-3, `the reference is ${apart} rad from the arm at 0.75 s`);
      const withReference = await stableShot(page, `${backend}-control-reference.png`);
      await page.locator("#view").screenshot({ path: `${ART}${backend}-control-view.png` });
      // A joint moved by hand drops the reference arm (it belongs to the run's instant).
      await page.evaluate(() => window.littlera.set({ q: [...window.littlera.state.q] }, "test"));
      assert.deepEqual(await page.evaluate(() => window.littlera.state.reference), []);
      const without = await stableShot(page, null, withReference);
      const ghost = countDiff(withReference, without);
      assert.ok(ghost > 150, `the reference arm covers ${ghost} pixels`);
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("a widget with view=\"control\" runs, with a wall and impedance control", async () => {
      const site = await serveWidget({
        mounts: { "/": WEB },
        pages: {
          "/control.html": `<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>control</title>
            <link rel="icon" href="data:,"><script type="module" src="/widget/littlera-widget.js"></script></head>
            <body><h1>Control</h1><littlera-arm id="c" view="control" controls="none" control="impedance wn 10 wall"></littlera-arm></body></html>`,
        },
      });
      try {
        const { page, errors } = await open(browser, `${site.url}/control.html`);
        const ready = await reveal(page, "#c");
        assert.ok(!ready.error, String(ready.error));
        // It runs as soon as it is shown (no Run pressed): a lesson's figure.
        const run = await page.locator("#c").evaluate(async (el) => {
          const root = el.shadowRoot;
          for (let k = 0; k < 600; k++) {
            const s = root.querySelector('[data-part="control-status"]');
            const plots = root.querySelectorAll("[data-plot] canvas").length;
            if (s?.dataset.contact !== undefined && plots === 3) return { contact: Number(s.dataset.contact), text: s.textContent, plots };
            await new Promise((ok) => setTimeout(ok, 100));
          }
          return null;
        });
        assert.ok(run, "no run (and its three plots: error, torques, contact) within 60 s");
        // The tool meets the wall half way: a contact force of newtons.
        assert.ok(run.contact > 0.1, `contact ${run.contact} N: ${run.text}`);
        await page.locator("#c").screenshot({ path: `${ART}${backend}-control-widget.png` });
        assert.deepEqual(errors, []);
        await page.close();
      } finally {
        await site.close();
      }
    });
  });
}
