// The lessons' figures in a real browser (Debian's Chromium, WebGPU on SwiftShader):
// every figure of every lesson, in English and Chinese, drawn and screenshotted
// (test-artifacts/lessons-<lang>-<lesson>-fig-<n>.png, the whole widget as a reader
// sees it), and each figure checked against what its caption says. The generator
// (scripts/lessons/build.py) writes, from the kit's own numbers, what each figure must
// show into its data-expect attribute; this test reads the widget and compares:
//   label      [symbol, degrees]: the D-H arc's label in the 3D view
//   tool       [x, y, z] mm: the tool point the widget reads out
//   q5_still   moving q5 leaves the tool point where it is
//   q5_circle  r mm: moving q5 swings the tool point on a circle of radius r
//   solutions  n: the inverse kinematics lists n solutions
//   at         [[step, quantity, value], ...]: the Newton-Euler step's total (SI)
//   exercise   n: the widget shows an exercise of n items (tests/browser/widget/exercise.test.js checks them)
//   control    { worst, contact, final_deg, touch }: once run (its Run button pressed,
//              unless it ran by itself), the Control panel's status line gives the worst
//              tracking error (rad) and the largest contact force (N) of the kit's run of
//              the same spec; final_deg [joint, degrees]: the table's final error of that
//              joint (0-based); touch (s): an event says the tool touches the wall then
//
//   node --test --test-concurrency=1 tests/browser/lessons/lessons.test.js   (make test-widget builds first)

import { after, before, describe, test } from "node:test";
import assert from "node:assert/strict";

import { writeFileSync } from "node:fs";

import { serve } from "../lib/server.js";
import { launch } from "../lib/chromium.js";
import { axeViolations } from "../lib/checks.js";
import { armPixels, open, reveal, settle, viewShot, widgetShot } from "../lib/widget.js";
import { ART, WEB } from "../lib/paths.js";

const LESSONS = ["01-dh-frames", "02-forward-kinematics", "03-newton-euler", "04-motion", "05-control"];
const LANGS = ["en", "zh-CN"];
const T = { timeout: 300_000 };
const MIN_ARM_SHARE = 0.004;

const minus = (s) => s.replace(/−/g, "-");
const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b} (±${tol})`);

/** The widget's tool point, mm (from its SI data). */
const toolPoint = (page, sel) => page.locator(sel).evaluate((e) => {
  const el = e.shadowRoot.querySelector('[data-part="tool-point"]');
  return el ? JSON.parse(el.dataset.si).map((x) => x * 1000) : null;
});

/** Sets the joints (SI) and waits until the widget has drawn them. */
async function setJoints(page, sel, q) {
  const before = await page.locator(sel).evaluate((e) => e.frames);
  await page.locator(sel).evaluate((e, v) => e.setJoints(v), q);
  await page.waitForFunction(([s, n]) => document.querySelector(s).frames > n, [sel, before]);
  await settle(page, sel);
}

/** The total of quantity `q` at the widget's current step (SI; tau as a number). */
const total = (page, sel, q) => page.locator(sel).evaluate((e, name) => {
  const v = e.shadowRoot.querySelector(`.eq[data-quantity="${name}"] tr.total .v`);
  return v ? JSON.parse(v.dataset.si) : null;
}, q);

/** The Control panel's status line of widget `sel`: its numbers once a run is done. */
const controlStatus = (page, sel) => page.locator(sel).evaluate((e) => {
  const st = e.shadowRoot.querySelector('[data-part="control-status"]');
  if (!st) return null;
  return { runs: Number(st.dataset.runs || 0), worst: Number(st.dataset.worst), contact: Number(st.dataset.contact),
    text: st.textContent, bad: st.classList.contains("bad") };
});

/** Runs a control widget's simulation (its Run button, unless it ran by itself) and waits for the status line. */
async function controlRun(page, sel) {
  if (!(await controlStatus(page, sel))?.runs) {
    await page.waitForFunction((s) => document.querySelector(s).shadowRoot.querySelector('[data-action="control-run"]'), sel);
    await page.locator(sel).evaluate((e) => e.shadowRoot.querySelector('[data-action="control-run"]').click());
  }
  await page.waitForFunction((s) => {
    const st = document.querySelector(s).shadowRoot.querySelector('[data-part="control-status"]');
    return st && (st.dataset.runs || st.classList.contains("bad"));
  }, sel, { timeout: 60_000 });
  await settle(page, sel);
  return controlStatus(page, sel);
}

async function check(page, sel, expect, what) {
  if (expect.control) {
    const got = await controlRun(page, sel);
    assert.ok(!got.bad, `${what}: the run failed: ${got.text}`);
    const { worst, contact } = expect.control;
    // The browser's wasm and the native example run the same spec; a worst error at
    // the integrator's level (1e-11 rad) is compared in size only.
    close(got.worst, worst, Math.max(1e-9, Math.abs(worst) * 1e-4), `${what}: worst tracking error (rad)`);
    close(got.contact, contact, Math.max(1e-9, Math.abs(contact) * 1e-4), `${what}: largest contact force (N)`);
    const shown = await page.locator(sel).evaluate((e) => ({
      rows: [...e.shadowRoot.querySelectorAll('[data-part="control-table"] tbody tr')].map((r) => [...r.querySelectorAll("td")].map((c) => c.textContent)),
      events: [...e.shadowRoot.querySelectorAll('[data-part="control-events"] li')].map((l) => l.textContent),
    }));
    // The run's events and warnings read in the page's language.
    for (const m of shown.events) {
      if (what.startsWith("zh-CN")) assert.match(m, /[\u4e00-\u9fff]/, `${what}: "${m}" in Chinese`);
      else assert.doesNotMatch(m, /[\u4e00-\u9fff]/, `${what}: "${m}" in English`);
    }
    if (expect.control.final_deg) {
      // The table's rows: the error now, the worst, the final (degrees, three decimals).
      const [j, x] = expect.control.final_deg;
      const cell = minus(shown.rows[2][j]);
      assert.match(cell, /°$/, `${what}: the final error in degrees (${cell})`);
      close(Number(cell.replace("°", "")), x, 0.002, `${what}: joint ${j + 1}'s final error (°)`);
    }
    if (expect.control.touch !== undefined) {
      const times = shown.events.map((m) => Number((m.match(/t = ([\d.]+) s/) || [])[1]));
      assert.ok(times.some((x) => Math.abs(x - expect.control.touch) < 5e-4), `${what}: contact at ${expect.control.touch} s in ${JSON.stringify(shown.events)}`);
    }
  }
  if (expect.label) {
    const [symbol, deg] = expect.label;
    const text = minus(await page.locator(sel).evaluate((e) => e.shadowRoot.querySelector(".labels").textContent));
    const m = text.match(new RegExp(`${symbol} = (-?[\\d.]+)°`));
    assert.ok(m, `${what}: no “${symbol} = …°” label in ${JSON.stringify(text.slice(0, 200))}`);
    close(Number(m[1]), deg, 0.05, `${what} ${symbol}`);
  }
  if (expect.tool) {
    const p = await toolPoint(page, sel);
    expect.tool.forEach((x, k) => close(p[k], x, 0.05, `${what} tool point ${"xyz"[k]}`));
  }
  if (expect.q5_still || expect.q5_circle) {
    const q0 = await page.locator(sel).evaluate((e) => e.q);
    const points = [];
    for (const q5 of [0, Math.PI / 2, Math.PI]) {
      await setJoints(page, sel, [...q0.slice(0, 4), q5]);
      points.push(await toolPoint(page, sel));
    }
    const d = (a, b) => Math.hypot(...a.map((x, k) => x - b[k]));
    if (expect.q5_still) points.forEach((p) => close(d(p, points[0]), 0, 1e-6, `${what}: q5 moves the tool point`));
    // q5 = 0 and 180 deg are opposite points of the circle.
    if (expect.q5_circle) close(d(points[0], points[2]) / 2, expect.q5_circle, 0.05, `${what} circle radius`);
    await setJoints(page, sel, q0);
  }
  if (expect.solutions) {
    await page.waitForFunction((s) => document.querySelector(s).shadowRoot
      .querySelectorAll('[data-action="ik-apply"]').length > 0, sel);
    const n = await page.locator(sel).evaluate((e) => e.shadowRoot.querySelectorAll('[data-action="ik-apply"]').length);
    assert.equal(n, expect.solutions, `${what}: solutions listed`);
  }
  if (expect.exercise) {
    const n = await page.locator(sel).evaluate((e) => e.shadowRoot.querySelectorAll("li.exercise-item").length);
    assert.equal(n, expect.exercise, `${what}: exercise items`);
  }
  if (expect.at) {
    for (const [step, quantity, value] of expect.at) {
      const before = await page.locator(sel).evaluate((e) => e.frames);
      await page.locator(sel).evaluate((e, s) => e.setAttribute("step", String(s)), step);
      await page.waitForFunction(([s, n]) => document.querySelector(s).frames >= n, [sel, before]);
      await settle(page, sel);
      const got = await total(page, sel, quantity);
      assert.ok(got, `${what}: no ${quantity} at step ${step}`);
      const want = Array.isArray(value) ? value : [value];
      want.forEach((x, k) => close(got[k], x, Math.max(1e-9, Math.abs(x) * 5e-4), `${what} step ${step} ${quantity}[${k}]`));
    }
  }
}

describe("the lessons' figures", () => {
  let server;
  let browser;
  /** What axe-core finds in each lesson's own HTML (scripts/lessons/, the generator). */
  const axeLessons = {};
  before(async () => {
    server = await serve(WEB);
    browser = await launch("webgpu");
  });
  after(async () => {
    writeFileSync(`${ART}axe-lessons.json`, `${JSON.stringify(axeLessons, null, 2)}\n`);
    await browser?.close();
    await server?.close();
  });

  for (const lang of LANGS) {
    for (const lesson of LESSONS) {
      test(`${lang}/${lesson}: every figure draws, is screenshotted and shows what its caption says`, T, async () => {
        const { page, errors } = await open(browser, `${server.url}lessons/${lang}/${lesson}.html`);
        const figures = await page.evaluate(() => [...document.querySelectorAll("figure.widget")].map((f) => ({
          id: f.id,
          expect: f.dataset.expect ? JSON.parse(f.dataset.expect) : {},
          attrs: Object.fromEntries([...f.querySelector("littlera-arm").attributes].map((a) => [a.name, a.value])),
          caption: f.querySelector("figcaption").textContent,
        })));
        assert.ok(figures.length >= 4, `${lesson} has figures`);
        for (const [k, fig] of figures.entries()) {
          const sel = `#${fig.id} littlera-arm`;
          const what = `${lang}/${lesson} figure ${k + 1}`;
          // Each figure states its motion: a Newton-Euler figure carries qd and qdd.
          if (fig.attrs.view === "rne") assert.ok("qd" in fig.attrs && "qdd" in fig.attrs, `${what}: qd and qdd given`);
          assert.match(fig.caption, new RegExp(`^\\s*(Figure|图) ${lesson[1]}\\.${k + 1}\\b`), `${what}: numbered`);
          const r = await reveal(page, sel);
          assert.ok(!r.error, `${what}: ${r.error}`);
          const img = await viewShot(page, sel);
          const share = armPixels(img) / (img.width * img.height);
          assert.ok(share >= MIN_ARM_SHARE, `${what}: ${(share * 100).toFixed(2)} % arm pixels`);
          // A control figure is screenshotted after its run, with the plots drawn.
          if (fig.expect.control) await check(page, sel, fig.expect, what);
          await widgetShot(page, sel, `lessons-${lang}-${lesson}-fig-${k + 1}.png`);
          if (!fig.expect.control) await check(page, sel, fig.expect, what);
        }
        // The widgets speak the lesson's language.
        const text = await page.locator(`#${figures[0].id} littlera-arm`).evaluate((e) => e.shadowRoot.textContent);
        if (lang === "zh-CN") assert.match(text, /[\u4e00-\u9fff]/, `${lang}/${lesson}: Chinese widget text`);
        else assert.doesNotMatch(text, /[\u4e00-\u9fff]/, `${lang}/${lesson}: English widget text`);
        // axe-core: no violation inside a widget; what it finds in the lesson's own
        // HTML is written to test-artifacts/axe-lessons.json.
        const found = await axeViolations(page, {});
        const inWidgets = found.map((v) => ({ ...v, nodes: v.nodes.filter((n) => n.includes("littlera-arm")) })).filter((v) => v.nodes.length);
        assert.deepEqual(inWidgets.map((v) => `${v.id}: ${v.nodes.join("; ")}`), [], `${lang}/${lesson}: axe-core in the widgets`);
        axeLessons[`lessons/${lang}/${lesson}.html`] = found.map((v) => `${v.id} (${v.impact}): ${v.help} at ${v.nodes.join("; ")}`);
        assert.deepEqual(errors, [], `${lang}/${lesson}: no console errors`);
        await page.close();
      });
    }
  }
});

