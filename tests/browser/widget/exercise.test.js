// <littlera-arm exercise="v1...."> in a real browser, on WebGPU and WebGL2 (issue
// 14): the widget shows the exercise's items, loads its arm and state, hides the
// open items' answers in its panel, its readout and its 3D view, checks an answer
// wrong then right, reveals one, and gives the summary's code; and lesson 2's
// three exercises, with the document's own ³₄T and ²Ψ₂ flagged where they are wrong.

import { after, before, describe, test } from "node:test";
import assert from "node:assert/strict";

import { BACKENDS, launch } from "../lib/chromium.js";
import { serveWidget } from "../lib/server.js";
import { open, reveal, settle, widgetShot } from "../lib/widget.js";
import { assertAxeClean } from "../lib/checks.js";
import { findLeaks } from "../lib/leaks.js";
import { ART, WEB } from "../lib/paths.js";


/** An exercise link's code, as Exercise.link writes it: v1. and base64url JSON. */
const codeOf = (description) => `v1.${Buffer.from(JSON.stringify(description)).toString("base64url")}`;

const STATE = { q: [0.3, 0.8, -0.6, 0.4, 0.2], qd: [0.5, -0.4, 0.9, 0.3, -0.2], qdd: [1, 0.5, -0.8, 0.2, 0.4] };
const EXERCISE = codeOf({
  title: "Joint 4", arm: "littlera", state: STATE, options: { units: "m" },
  items: [
    { quantity: { kind: "link-transform", joint: 4 }, symbolic: true },
    { quantity: { kind: "rne", quantity: "f", link: 4 }, symbolic: false },
    { quantity: { kind: "tau" }, symbolic: false },
  ],
});

/** Every kind at the state (and the IK branches), in a widget: what the student's page must hide. */
const EVERY = {
  title: "Every kind", arm: "littlera", state: STATE, options: { units: "mm", torque: "N m", force: "N" },
  items: [
    { quantity: { kind: "link-transform", joint: 3 }, symbolic: false },
    { quantity: { kind: "transform", from: 0, to: 5 }, symbolic: false },
    { quantity: { kind: "transform", from: 1, to: "tool", part: "position" }, symbolic: false },
    { quantity: { kind: "jacobian" }, symbolic: false },
    { quantity: { kind: "rne", quantity: "omegadot", link: 3 }, symbolic: false },
    { quantity: { kind: "rne", quantity: "F", link: 2 }, symbolic: false },
    { quantity: { kind: "rne", quantity: "n", link: 4 }, symbolic: false },
    { quantity: { kind: "tau" }, symbolic: false },
    { quantity: { kind: "gravity" }, symbolic: false },
    { quantity: { kind: "mass-matrix" }, symbolic: false },
    { quantity: { kind: "ik", target: { mode: "position", position: [0.2, 0.05, 0.1] } } },
  ],
};

const DOC_T34 = String.raw`\begin{pmatrix} s\theta_4 & c\theta_4 & 0 & 95 \\ c\theta_4 & -s\theta_4 & 0 & 0 \\ 0 & 0 & 1 & 0 \\ 0 & 0 & 0 & 1 \end{pmatrix}`;
const RIGHT_T34 = DOC_T34.replace("0 & 0 & 1 & 0", "0 & 0 & -1 & 0");
const DOC_PSI2 = String.raw`\begin{pmatrix} \psi_1(S_2 + C_2 \cdot \omega_2) \\ \psi_1(C_2 - S_2 \cdot \omega_2) \\ \psi_2 \end{pmatrix}`;

const PAGE = `<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,">
  <title>An exercise in a widget</title><script type="module" src="/widget/littlera-widget.js"></script></head>
  <body><main><h1>An exercise</h1>
  <littlera-arm id="ex" exercise="${EXERCISE}" view="rne" step="7" controls="all" height="300"></littlera-arm>
  <littlera-arm id="every" exercise="${codeOf(EVERY)}" view="rne" step="1" controls="all" height="300"></littlera-arm>
  </main></body></html>`;

/** The (row, col) of every entry a report marks other than right. */
const flagged = (box) => box.locator('td.entry:not([data-status="right"])').evaluateAll((tds) =>
  tds.map((td) => [Number(td.dataset.row), Number(td.dataset.col)]));

async function checkItem(item, text, { units } = {}) {
  if (units) await item.locator('[data-option="units"]').selectOption(units);
  await item.locator('[data-part="answer"]').fill(text);
  await item.locator('[data-part="report"]').evaluate((r) => { r.innerHTML = ""; });
  await item.locator('button[data-action="check"]').click();
  await item.locator('[data-part="verdict"], [data-part="check-error"]').first().waitFor();
  assert.equal(await item.locator('[data-part="check-error"]').count(), 0);
  return item.locator('[data-part="verdict"]').getAttribute("data-all-right");
}

for (const backend of BACKENDS) {
  describe(`an exercise in the widget, ${backend}`, () => {
    let server;
    let browser;
    before(async () => {
      server = await serveWidget({ mounts: { "/": WEB }, pages: { "/exercise.html": PAGE } });
      browser = await launch(backend);
    });
    after(async () => {
      await browser?.close();
      await server?.close();
    });

    test("the exercise attribute: items shown, answers hidden, checked, revealed, a code", async () => {
      const { page, errors } = await open(browser, `${server.url}/exercise.html`);
      const ready = await reveal(page, "#ex");
      assert.ok(!ready.error, ready.error);
      const el = page.locator("#ex");
      const state = await el.evaluate((e) => e.state);
      assert.deepEqual(state.q, STATE.q, "the exercise's state");
      // ⁴f₄ with the steps that take it as a term (³f₃, ³n₃); every τᵢ with ⁱnᵢ, whose z it is, and ⁱ⁻¹nᵢ₋₁.
      assert.deepEqual([...state.hidden].sort(), ["f:3", "f:4", "n:1", "n:2", "n:3", "n:4", "n:5",
        "tau:1", "tau:2", "tau:3", "tau:4", "tau:5"]);
      const items = el.locator("li.exercise-item");
      await items.nth(2).waitFor();
      assert.equal(await items.count(), 3);
      assert.match(await items.nth(0).locator('[data-part="item-title"]').textContent(), /³₄T, symbolically/);
      // Hidden in the readout (τ) and the panel (⁴f₄'s terms), and in the 3D labels.
      assert.equal(await el.locator('[part="readout"] [data-part="tau-readout"] .hidden-answer').count(), 1);
      assert.equal(await el.locator('section.eq[data-quantity="f"][data-link="4"] .hidden-answer').count(), 1);
      assert.equal(await el.locator('section.eq[data-quantity="n"][data-link="4"] .hidden-answer').count(), 1, "τ₄ is ⁴n₄'s z");
      assert.equal(await el.locator('section.eq[data-quantity="F"][data-link="4"] .hidden-answer').count(), 0, "⁴F₄ is not asked");
      // The 3D labels at step 7 (inward, link 4): none of ⁴f₄, ⁴n₄, τ₄; at step 4, ⁴F₄.
      const labelsOf = () => el.evaluate((e) => [...e.shadowRoot.querySelectorAll(".labels .label")].map((l) => l.textContent));
      let labels = await labelsOf();
      assert.ok(!labels.some((l) => /^⁴f₄|^⁴n₄|^τ/.test(l)), `labels: ${labels}`);
      await el.evaluate((e) => e.setAttribute("step", "4"));
      await page.waitForFunction(() => [...document.querySelector("#ex").shadowRoot.querySelectorAll(".labels .label")].some((l) => /^⁴F₄/.test(l.textContent)));
      await el.evaluate((e) => e.setAttribute("step", "7"));
      await page.waitForFunction(() => ![...document.querySelector("#ex").shadowRoot.querySelectorAll(".labels .label")].some((l) => /^⁴F₄/.test(l.textContent)));
      labels = await labelsOf();
      assert.ok(!labels.some((l) => /^⁴f₄|^⁴n₄|^τ/.test(l)), `labels: ${labels}`);
      assert.match(await el.locator('[data-part="exercise-progress"]').textContent(), /0 of 3 right/);

      // Item 1 wrong (the document's), then right; item 2 in numbers; item 3 revealed.
      assert.equal(await checkItem(items.nth(0), DOC_T34, { units: "mm" }), "false");
      assert.deepEqual(await flagged(items.nth(0)), [[3, 3]]);
      assert.equal(await items.nth(0).getAttribute("data-status"), "open");
      assert.equal(await checkItem(items.nth(0), RIGHT_T34, { units: "mm" }), "true");
      const f4 = await el.evaluate((e) => {
        const s = e.state;
        return e.robot.rne(s.q, s.qd, s.qdd).steps.find((st) => st.quantity === "f" && st.link === 4).value;
      });
      assert.equal(await checkItem(items.nth(1), f4.map((x) => x.toPrecision(12)).join("\n")), "true");
      await page.waitForFunction(() => !document.querySelector("#ex").state.hidden.includes("f:4"));
      // A wrong number at the state: right or wrong, never the kit's value.
      assert.equal(await checkItem(items.nth(2), "0, 0, 0, 0, 0"), "false");
      assert.equal(await items.nth(2).locator(".values").count(), 0, "no (the kit: …) beside a wrong entry");
      assert.match(await items.nth(2).locator(".check-details .message").first().textContent(), /^not the kit's value: 0 typed/);
      assert.equal(await el.locator('section.eq[data-quantity="f"][data-link="4"] .hidden-answer').count(), 0);
      await items.nth(2).locator('button[data-action="reveal"]').click();
      await items.nth(2).locator('[data-part="revealed-value"]').waitFor();
      await page.waitForFunction(() => document.querySelector("#ex").state.hidden.length === 0);
      assert.equal(await el.locator('[part="readout"] .hidden-answer').count(), 0);
      assert.match(await el.locator('[data-part="exercise-progress"]').textContent(), /2 of 3 right, 1 revealed/);
      // Revealed, then checked right: still revealed, and the code says so.
      const tau = await el.evaluate((e) => e.robot.rne(e.state.q, e.state.qd, e.state.qdd).tau);
      assert.equal(await checkItem(items.nth(2), tau.map((x) => x.toPrecision(12)).join(", ")), "true");
      assert.equal(await items.nth(2).getAttribute("data-status"), "revealed");
      assert.equal(await items.nth(2).locator('[data-part="revealed-note"]').count(), 1);
      await el.locator('[data-part="student"]').fill("Ana Li");
      await page.waitForFunction(() => /2 of 3 right, 1 revealed\. Code: [0-9A-Z]{4}-[0-9A-Z]{4}-[0-9A-Z]/.test(
        document.querySelector("#ex").shadowRoot.querySelector('[data-part="summary-text"]').value));
      await widgetShot(page, "#ex", `widget-exercise-${backend}.png`);
      await assertAxeClean(page, `the exercise widget (${backend})`);
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("every item kind taken in a widget: no hidden value in its text, fields or 3D labels at any step, no kit's value in a check", async () => {
      const { page, errors } = await open(browser, `${server.url}/exercise.html`);
      const ready = await reveal(page, "#every");
      assert.ok(!ready.error, ready.error);
      const el = page.locator("#every");
      const items = el.locator("li.exercise-item");
      await items.nth(EVERY.items.length - 1).waitFor();
      assert.equal(await items.count(), EVERY.items.length);
      for (let step = 1; step <= 10; step++) {
        await el.evaluate((e, st) => e.setAttribute("step", String(st)), step);
        await el.scrollIntoViewIfNeeded(); // a widget draws while on screen
        await settle(page, "#every");
        assert.deepEqual(await page.evaluate(findLeaks, { desc: EVERY, widget: "#every" }), [], `step ${step}`);
      }
      for (let k = 0; k < EVERY.items.length; k++) {
        const item = items.nth(k);
        assert.equal(await checkItem(item, EVERY.items[k].quantity.kind === "ik" ? "9, 9, 9, 9, 9" : "0"), "false", `item ${k + 1}`);
        assert.equal(await item.locator(".values").count(), 0, `item ${k + 1}: the kit's value printed`);
      }
      assert.deepEqual(await page.evaluate(findLeaks, { desc: EVERY, widget: "#every" }), [], "after the checks");
      await widgetShot(page, "#every", `widget-exercise-every-kind-${backend}.png`);
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("lesson 2's three exercises: the document's ³₄T and ²Ψ₂ flagged where they are wrong", async () => {
      const { page, errors } = await open(browser, `${server.url}/lessons/en/02-forward-kinematics.html`);
      const sel = "littlera-arm[exercise]";
      assert.equal(await page.locator(sel).count(), 1);
      const ready = await reveal(page, sel);
      assert.ok(!ready.error, ready.error);
      const items = page.locator(`${sel} li.exercise-item`);
      await items.nth(2).waitFor(); // the exercise's panel code arrives after the first frame
      assert.equal(await items.count(), 3);
      assert.equal(await checkItem(items.nth(0), DOC_T34), "false", "mm, the exercise's unit");
      assert.deepEqual(await flagged(items.nth(0)), [[3, 3]]);
      // The document's notation is the exercise's (ω_i the rate, ψ_i the acceleration).
      assert.equal(await checkItem(items.nth(2), DOC_PSI2), "false");
      assert.deepEqual(await flagged(items.nth(2)), [[1, 1], [2, 1]]);
      await widgetShot(page, sel, `widget-lesson2-exercise-${backend}.png`);
      assert.deepEqual(errors, []);
      await page.close();
    });
  });
}
