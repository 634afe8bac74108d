// Coursework on the kit's page (issue 14), in a real browser on WebGPU and on
// WebGL2: "Check my derivation" beside the matrices, with the demonstration of
// the LittleRA document's own ³₄T and ⁴₅T flagged at exactly their wrong
// entries; then an exercise's round trip: the instructor composes it and makes
// the link, the student opens it and finds its answers hidden (in the panels
// and the 3D view), checks one wrong then right, answers one at the state,
// reveals one, copies the summary, and the instructor verifies its code.
// Screenshots go to test-artifacts/coursework-*.png.

import { after, before, describe, test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { pathToFileURL } from "node:url";

import { serve } from "../lib/server.js";
import { BACKENDS, launch, logicOnly, openPage } from "../lib/chromium.js";
import { assertAxeClean, assertNoHorizontalOverflow } from "../lib/checks.js";
import { findLeaks } from "../lib/leaks.js";
import { ART, WEB } from "../lib/paths.js";


/** The right ³₄T of LittleRA in the document's reading (θ₄ the joint variable, its −90° offset inside), mm. */
const RIGHT_T34 = String.raw`\begin{pmatrix} s\theta_4 & c\theta_4 & 0 & 95 \\ c\theta_4 & -s\theta_4 & 0 & 0 \\ 0 & 0 & -1 & 0 \\ 0 & 0 & 0 & 1 \end{pmatrix}`;

/** Resolves after two animation frames: a view drawn on demand has drawn what the last change asked. */
const afterFrames = (page) => page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));

/** The (row, col) of every entry a report marks other than right. */
const flagged = (box) => box.locator('td.entry:not([data-status="right"])').evaluateAll((tds) =>
  tds.map((td) => [Number(td.dataset.row), Number(td.dataset.col), td.dataset.status]));

/** Waits for a check's verdict in `box` (a locator) after `click`. */
async function verdictAfter(box, click) {
  await box.locator('[data-part="report"]').evaluate((r) => { r.innerHTML = ""; });
  await click();
  await box.locator('[data-part="verdict"], [data-part="check-error"]').first().waitFor();
  const error = await box.locator('[data-part="check-error"]').count();
  assert.equal(error, 0, error ? await box.locator('[data-part="check-error"]').textContent() : "");
  return box.locator('[data-part="verdict"]').getAttribute("data-all-right");
}

for (const backend of BACKENDS) {
  describe(`coursework on the page, ${backend}`, () => {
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

    test("the demonstration flags the document's ³₄T at (3,3) alone and its ⁴₅T at (1,4), (2,4), (3,4) alone", logicOnly(backend), async () => {
      const { page, errors } = await openPage(browser, `${server.url}index.html`);
      const box = page.locator("#kin-link-check");
      await box.locator(".check-box > summary").click();
      // The extra package is not part of the first load: fetched for the first check.
      const before = server.log.filter((e) => e.path.includes("pkg-extra")).length;
      assert.equal(before, 0, "the checker is not downloaded until a box checks");
      const demo = (joint) => box.locator(`button[data-action="demo"][data-joint="${joint}"]`);
      assert.equal(await verdictAfter(box, () => demo(4).click()), "false");
      assert.equal(await page.evaluate(() => window.littlera.state.joint), 4, "joint 4 chosen, so the matrix beside is ³₄T");
      assert.deepEqual(await flagged(box), [[3, 3, "wrong"]]);
      const hint = await box.locator('li[data-row="3"][data-col="3"] [data-part="hint"]').textContent();
      assert.match(hint, /sign/, hint);
      const note = await box.locator(".check-notes").textContent();
      assert.match(note, /determinant -1/, note);
      await box.locator('[data-part="check-box"]').screenshot({ path: `${ART}coursework-check-${backend}.png` });

      assert.equal(await verdictAfter(box, () => demo(5).click()), "false");
      assert.equal(await page.evaluate(() => window.littlera.state.joint), 5);
      assert.deepEqual(await flagged(box), [[1, 4, "wrong"], [2, 4, "wrong"], [3, 4, "wrong"]]);
      assert.match(await box.locator('li[data-row="1"][data-col="4"] [data-part="hint"]').textContent(), /along z/);

      // The right ³₄T typed by hand; then an entry that cannot be read, with its place.
      await page.evaluate(() => window.littlera.set({ joint: 4 }, "test"));
      await box.locator('[data-part="answer"]').fill(RIGHT_T34);
      assert.equal(await verdictAfter(box, () => box.locator('button[data-action="check"]').click()), "true");
      await box.locator('[data-part="answer"]').fill("s4, c4, 0, 95; c4, -s4, 0, 0; 0, 0, -1, (0 +)");
      assert.equal(await verdictAfter(box, () => box.locator('button[data-action="check"]').click()), "false");
      assert.deepEqual(await flagged(box), [[3, 4, "unparsed"]]);
      assert.match(await box.locator('li[data-row="3"] .message').textContent(), /character/);

      // A Newton-Euler step's box: ²ω̇₂ of the document, in its own notation, flagged at x and y.
      await page.evaluate(() => window.littlera.set({ step: 2 }, "test"));
      const dyn = page.locator("#dyn-check");
      await dyn.locator(".check-box > summary").click();
      await dyn.locator('select[data-action="check-what"]').selectOption("rne-omegadot-2");
      await dyn.locator('[data-part="answer"]').fill(String.raw`\begin{pmatrix} \psi_1(S_2 + C_2 \cdot \omega_2) \\ \psi_1(C_2 - S_2 \cdot \omega_2) \\ \psi_2 \end{pmatrix}`);
      await dyn.locator('[data-option="symbols"]').fill(String.raw`\omega_i = qd_i; \psi_i = qdd_i`);
      assert.equal(await verdictAfter(dyn, () => dyn.locator('button[data-action="check"]').click()), "false");
      assert.deepEqual(await flagged(dyn), [[1, 1, "wrong"], [2, 1, "wrong"]]);
      assert.match(await dyn.locator('li[data-row="1"] [data-part="hint"]').textContent(), /6\.46/);

      // τ as the Dynamics panel shows it (N·m), pasted with lengths in mm: right (torques in N·m, the box's
      // default); asked in kg·cm instead, wrong with a hint naming both units; typed with its unit, right again.
      await dyn.locator('select[data-action="check-what"]').selectOption("tau");
      await dyn.locator('[data-option="at-state"]').check();
      await dyn.locator('[data-option="units"]').selectOption("mm");
      const tauShown = await page.evaluate(() => JSON.parse(document.querySelector('#dyn-body [data-part="tau"] [data-si]').dataset.si));
      await dyn.locator('[data-part="answer"]').fill(tauShown.map((x) => x.toPrecision(10)).join(", "));
      assert.equal(await verdictAfter(dyn, () => dyn.locator('button[data-action="check"]').click()), "true", "τ in N·m with lengths in mm");
      await dyn.locator('[data-option="efforts"]').selectOption("kg cm");
      assert.equal(await verdictAfter(dyn, () => dyn.locator('button[data-action="check"]').click()), "false");
      assert.match(await dyn.locator('li[data-row="2"] [data-part="hint"]').textContent(), /right in N m, not kg cm/);
      await dyn.locator('[data-part="answer"]').fill(tauShown.map((x) => `${x.toPrecision(10)} N m`).join(", "));
      assert.equal(await verdictAfter(dyn, () => dyn.locator('button[data-action="check"]').click()), "true", "τ typed with N m, asked in kg·cm");
      await dyn.locator('[data-option="at-state"]').uncheck();

      await assertNoHorizontalOverflow(page, "the page with its check boxes open");
      await assertAxeClean(page, `the page with its check boxes (${backend})`);
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("an exercise's round trip: composed, linked, hidden, checked wrong then right, revealed, verified", async () => {
      // ---- the instructor
      const { page: teacher, errors: teacherErrors } = await openPage(browser,
        `${server.url}index.html#v=2&model=littlera&q=20,60,-40,30,45&qd=30,-20,40,15,-25&qdd=60,40,-50,30,20&step=7`);
      const compose = teacher.locator("#exercise-body");
      await teacher.locator("#panel-exercise > summary").click();
      await compose.locator('[data-part="compose-title"]').fill("The wrist, and the forces at joint 4");
      // The state editor starts with the joints' q and no rates; the instructor takes the page's.
      assert.equal(await compose.locator('[data-state="qd"]').inputValue(), "0, 0, 0, 0, 0", "no rates the instructor did not set");
      await compose.locator('[data-action="state-from-page"]').click();
      await compose.locator('[data-part="compose-units"]').selectOption("m");
      // Item 1: ³₄T symbolically.
      await compose.locator('[data-action="compose-kind"]').selectOption("link-transform");
      await compose.locator('[data-param="joint"]').selectOption("4");
      await compose.locator('[data-action="add-item"]').click();
      // Item 2: ⁴f₄ at the state (step 7 of the page is inward, link 4).
      await compose.locator('[data-action="compose-kind"]').selectOption("rne");
      await compose.locator('[data-param="quantity"]').selectOption("f");
      assert.equal(await compose.locator('[data-param="link"]').inputValue(), "4", "the link of the step shown");
      await compose.locator('[data-param="symbolic"]').uncheck();
      await compose.locator('[data-param="prompt"]').fill("⁴f₄ at this state, in N");
      await compose.locator('[data-action="add-item"]').click();
      // Item 3: τ at the state.
      await compose.locator('[data-action="compose-kind"]').selectOption("tau");
      await compose.locator('[data-action="add-item"]').click();
      assert.equal(await compose.locator('[data-part="compose-items"] li').count(), 3);
      await compose.locator('[data-action="make-link"]').click();
      await compose.locator('[data-part="link-row"]:not([hidden])').waitFor();
      const link = await compose.locator('[data-part="exercise-link"]').inputValue();
      assert.match(link, /#exercise=v1\.[A-Za-z0-9_-]+$/);
      // The link carries what is asked, never an answer.
      const description = JSON.parse(Buffer.from(link.split("exercise=v1.")[1], "base64url").toString());
      assert.deepEqual(description.items.map((i) => i.quantity.kind), ["link-transform", "rne", "tau"]);
      assert.deepEqual(description.items.map((i) => i.symbolic), [true, false, false]);
      const expectedState = await teacher.evaluate(() => window.littlera.state);
      assert.deepEqual(description.state.q, expectedState.q);
      assert.ok(!/value|expected|answer/i.test(JSON.stringify(description)), JSON.stringify(description));
      // The handout: the title, the arm's D-H table, the state and the items, on a page of its own.
      const [handout] = await Promise.all([teacher.waitForEvent("popup"), compose.locator('[data-action="handout"]').click()]);
      await handout.waitForLoadState();
      assert.equal(await handout.locator('[data-part="handout-title"]').textContent(), "The wrist, and the forces at joint 4");
      assert.equal(await handout.locator('[data-part="handout-dh"] tbody tr').count(), 5);
      assert.match(await handout.locator('[data-part="handout-dh"] tbody tr').nth(3).textContent(), /α₃ = −180\.0°.*a₃ = 95\.0 mm.*θ₄ = q₄ − 90\.0°.*d₄ = 0\.0 mm/);
      assert.match(await handout.locator('[data-part="handout-state"]').textContent(), /q = \(20\.0°, 60\.0°, −40\.0°, 30\.0°, 45\.0°\), q̇ = \(30\.0 °\/s/);
      assert.equal(await handout.locator('[data-part="handout-units"]').textContent(), "Answers: lengths in m, torques in N·m (forces in N, accelerations in m/s², M(q) in kg·m²).");
      assert.deepEqual(await handout.locator('[data-part="handout-items"] li').allTextContents(),
        ["³₄T, symbolically", "⁴f₄ at this state, in N", "τ, at the exercise's state"]);
      await handout.screenshot({ path: `${ART}coursework-handout-${backend}.png` });
      await handout.close();
      await compose.screenshot({ path: `${ART}coursework-compose-${backend}.png` });

      // ---- the student
      const { page, errors } = await openPage(browser, link);
      const state = await page.evaluate(() => window.littlera.state);
      assert.equal(state.exercise, link.split("exercise=")[1]);
      assert.deepEqual(state.q, expectedState.q, "the exercise's state");
      assert.deepEqual(state.hidden.filter((h) => h.startsWith("f:")).sort(), ["f:3", "f:4"], "⁴f₄, and ³f₃ which takes it as a term");
      assert.equal(state.hidden.filter((h) => h.startsWith("tau:")).length, 5, "every τ vector hidden");
      assert.equal(await page.locator("#panel-exercise").getAttribute("open"), "", "the exercise opens first");
      // The banner above the view jumps to the items and keeps the exercise (the address's hash is the state).
      await page.locator("#exercise-jump").click();
      assert.ok(await page.evaluate(() => document.querySelector("#panel-exercise").getBoundingClientRect().top < 50), "scrolled to the exercise");
      assert.equal(await page.evaluate(() => window.littlera.state.exercise), state.exercise);
      const items = page.locator("#exercise-body li.exercise-item");
      await items.nth(2).waitFor();
      assert.equal(await items.count(), 3);
      const item = (k) => items.nth(k);

      // Hidden: ³₄T beside joint 4, ⁴f₄'s terms at step 7, τ's readout and chart, ⁴n₄ (τ₄ is its z).
      await page.evaluate(() => window.littlera.set({ joint: 4, step: 7 }, "test"));
      const hidden = (sel) => page.locator(`${sel} .hidden-answer`).count();
      assert.equal(await hidden('#kin-link [data-part="link-matrix"]'), 1, "³₄T hidden");
      assert.equal(await hidden('#dyn-body section.eq[data-quantity="f"][data-link="4"]'), 1, "⁴f₄ hidden");
      assert.equal(await page.locator('#dyn-body section.eq[data-quantity="f"][data-link="4"]').getAttribute("data-value"), null);
      assert.equal(await hidden('#dyn-body section.eq[data-quantity="n"][data-link="4"]'), 1, "τ₄ is ⁴n₄'s z: hidden while τ is open");
      assert.equal(await hidden('#dyn-body section.eq[data-quantity="F"][data-link="4"]'), 0, "⁴F₄ is not asked");
      assert.equal(await hidden('#dyn-body [data-part="tau"]'), 1, "τ hidden");
      assert.equal(await page.locator('#dyn-body [data-part="tau"] [data-si]').count(), 0);
      // The view at step 7 (inward, link 4): ⁴f₄, ⁴n₄ and τ₄ all hidden, so none labelled;
      // at step 4 (outward, link 4) ⁴F₄ and ⁴N₄ are.
      const labelsNow = () => page.evaluate(() => [...document.querySelectorAll("#view .labels .label")].map((l) => l.textContent));
      await afterFrames(page);
      let labels = await labelsNow();
      assert.ok(!labels.some((l) => /^⁴f₄|^⁴n₄|^τ/.test(l)), `the 3D labels: ${labels}`);
      await page.evaluate(() => window.littlera.set({ step: 4 }, "test"));
      await page.waitForFunction(() => [...document.querySelectorAll("#view .labels .label")].some((l) => /^⁴F₄/.test(l.textContent)));
      labels = await labelsNow();
      assert.ok(labels.some((l) => /^⁴N₄/.test(l)), `the 3D labels: ${labels}`);
      await page.evaluate(() => window.littlera.set({ step: 7 }, "test"));
      await page.screenshot({ path: `${ART}coursework-student-${backend}.png`, fullPage: false });

      // Item 1: the document's ³₄T is wrong (at (3,3)); still hidden. The right one: right, shown.
      const check = (k) => item(k).locator('button[data-action="check"]').click();
      await item(0).locator('[data-option="units"]').selectOption("mm");
      await item(0).locator('[data-part="answer"]').fill(String.raw`\begin{pmatrix} s\theta_4 & c\theta_4 & 0 & 95 \\ c\theta_4 & -s\theta_4 & 0 & 0 \\ 0 & 0 & 1 & 0 \\ 0 & 0 & 0 & 1 \end{pmatrix}`);
      assert.equal(await verdictAfter(item(0), () => check(0)), "false");
      assert.deepEqual(await flagged(item(0)), [[3, 3, "wrong"]]);
      assert.equal(await item(0).getAttribute("data-status"), "open");
      assert.equal(await hidden('#kin-link [data-part="link-matrix"]'), 1, "still hidden after a wrong answer");
      await item(0).locator('[data-part="answer"]').fill(RIGHT_T34);
      assert.equal(await verdictAfter(item(0), () => check(0)), "true");
      await page.waitForFunction(() => document.querySelector('#exercise-body li[data-item="0"]').dataset.status === "right");
      assert.equal(await hidden('#kin-link [data-part="link-matrix"]'), 0, "³₄T shown once right");

      // Item 2: ⁴f₄ in numbers at the exercise's state (N), from the kit's page package.
      const f4 = await page.evaluate(() => {
        const s = window.littlera.state;
        return window.littlera.robot.rne(s.q, s.qd, s.qdd).steps.find((st) => st.quantity === "f" && st.link === 4).value;
      });
      await item(1).locator('[data-part="answer"]').fill(JSON.stringify(f4.map((x) => x.toPrecision(12))));
      assert.equal(await verdictAfter(item(1), () => check(1)), "true");
      await page.waitForFunction(() => !window.littlera.state.hidden.includes("f:4"));
      assert.equal(await hidden('#dyn-body section.eq[data-quantity="f"][data-link="4"]'), 0, "⁴f₄ shown once right");

      // Item 3: revealed; τ shown, and the kit's value at the state beside the item.
      await item(2).locator('button[data-action="reveal"]').click();
      await item(2).locator('[data-part="revealed-value"]').waitFor();
      assert.equal(await item(2).getAttribute("data-status"), "revealed");
      await page.waitForFunction(() => window.littlera.state.hidden.length === 0);
      assert.equal(await hidden('#dyn-body [data-part="tau"]'), 0);
      const tau = await page.evaluate(() => JSON.parse(document.querySelector('#dyn-body [data-part="tau"] [data-si]').dataset.si));
      const shown = await item(2).locator('[data-part="revealed-value"] td').evaluateAll((tds) => tds.map((td) => Number(td.dataset.value)));
      tau.forEach((x, k) => assert.ok(Math.abs(shown[k] - x) <= 1e-9 * Math.max(1, Math.abs(x)), `τ${k + 1}: ${shown[k]} vs ${x}`));

      // The summary and its code.
      await page.locator('#exercise-body [data-part="student"]').fill("Ana Li");
      await page.waitForFunction(() => /Code: [0-9A-Z]{4}-[0-9A-Z]{4}/.test(document.querySelector('#exercise-body [data-part="summary-text"]').value));
      const summary = await page.locator('#exercise-body [data-part="summary-text"]').inputValue();
      assert.match(summary, /^The wrist, and the forces at joint 4 — Ana Li\n/);
      assert.match(summary, /2 of 3 right/);
      const code = /Code: (\S+)/.exec(summary)[1];
      await page.locator("#exercise-body").screenshot({ path: `${ART}coursework-exercise-${backend}.png` });
      // A reload keeps the exercise (its code is in the page's own link) and the
      // student's work (this browser's localStorage): the answers, checked right
      // again, the revealed value, the name, the summary's count.
      await page.waitForFunction(() => location.hash.includes("&exercise=v1."));
      assert.match(await page.evaluate(() => location.hash), /^#c=[0-9a-f]{8}&v=2&/);
      await page.reload();
      await page.waitForFunction(() => window.littlera?.ready);
      assert.equal(await page.locator("#panel-exercise").getAttribute("open"), "", "the exercise opens first");
      await page.waitForFunction(() => document.querySelectorAll('#exercise-body li[data-item]').length === 3);
      await page.waitForFunction(() => document.querySelector('#exercise-body li[data-item="0"] [data-part="verdict"]')?.dataset.allRight === "true");
      assert.deepEqual(await page.locator("#exercise-body li[data-item]").evaluateAll((lis) => lis.map((li) => li.dataset.status)), ["right", "right", "revealed"]);
      assert.equal(await item(0).locator('[data-part="answer"]').inputValue(), RIGHT_T34);
      await item(2).locator('[data-part="revealed-value"]').waitFor();
      assert.equal(await page.locator('#exercise-body [data-part="student"]').inputValue(), "Ana Li");
      await page.waitForFunction(() => /2 of 3 right/.test(document.querySelector('#exercise-body [data-part="summary-text"]').value));
      assert.equal(await hidden('#kin-link [data-part="link-matrix"]'), 0, "³₄T still shown after the reload");
      await assertAxeClean(page, `the student's exercise (${backend})`);
      await assertNoHorizontalOverflow(page, "the student's page");
      assert.deepEqual(errors, []);
      await page.close();

      // ---- the instructor verifies the code, for this name only.
      await compose.locator('[data-part="verify-name"]').fill("ana  li");
      await compose.locator('[data-part="verify-code"]').fill(code.toLowerCase());
      await compose.locator('[data-action="verify"]').click();
      await teacher.waitForFunction(() => document.querySelector('#exercise-body [data-part="verify-status"]').textContent !== "");
      assert.equal(await compose.locator('[data-part="verify-status"]').textContent(), "The code stands for 2 of 3 items right (items 1, 2); 1 revealed, not counted (item 3).");
      await compose.locator('[data-part="verify-name"]').fill("Someone Else");
      await compose.locator('[data-action="verify"]').click();
      await teacher.waitForFunction(() => /Not a code/.test(document.querySelector('#exercise-body [data-part="verify-status"]').textContent));
      assert.deepEqual(teacherErrors, []);
      await teacher.close();
    });

    test("every item kind composed and taken: the page works, no check prints the kit's value, no open answer is on the page", logicOnly(backend), async () => {
      const { page: teacher, errors: teacherErrors } = await openPage(browser,
        `${server.url}index.html#v=2&model=littlera&q=20,60,-40,30,45&qd=30,-20,40,15,-25&qdd=60,40,-50,30,20&step=7`);
      await teacher.locator("#panel-exercise > summary").click();
      const compose = teacher.locator("#exercise-body");
      await compose.locator('[data-action="state-from-page"]').click();
      // Every kind, each part of a chain, and every Newton-Euler quantity, in two exercises (16 items at most each).
      const structural = [
        { kind: "link-transform", joint: "2" },
        { kind: "transform", from: "0", to: "5", symbolic: false },
        { kind: "transform", from: "0", to: "3", part: "rotation" },
        { kind: "transform", from: "1", to: "tool", part: "position", symbolic: false },
        { kind: "jacobian", symbolic: false },
        { kind: "jacobian", column: "3" },
        { kind: "rne", quantity: "f", link: "4", symbolic: false },
        { kind: "tau", symbolic: false },
        { kind: "gravity", symbolic: false },
        { kind: "mass-matrix", symbolic: false },
        { kind: "ik" },
      ];
      const newtonEuler = ["omega", "v", "vc", "omegadot", "vdot", "vcdot", "F", "N", "f", "n", "tau"]
        .map((quantity, k) => ({ kind: "rne", quantity, link: String(1 + (k % 5)), symbolic: false }));
      const links = [];
      for (const list of [structural, newtonEuler]) {
        for (const item of list) {
          // The IK item's target of its own (not the tool's pose at the state, which the
          // compose panel warns would give the chains at the state away).
          if (item.kind === "ik") await teacher.evaluate(() => window.littlera.set({ target: { mode: "position", position: [0.2, 0.03, 0.1], rpy: [0, 0, 0] } }, "test"));
          await compose.locator('[data-action="compose-kind"]').selectOption(item.kind);
          for (const p of ["joint", "from", "to", "part", "column", "quantity", "link"]) {
            if (item[p] !== undefined) await compose.locator(`[data-param="${p}"]`).selectOption(item[p]);
          }
          if (item.symbolic === false) await compose.locator('[data-param="symbolic"]').uncheck();
          await compose.locator('[data-action="add-item"]').click();
        }
        assert.equal(await compose.locator('[data-part="compose-items"] li').count(), list.length);
        await compose.locator('[data-part="compose-status"]').evaluate((e) => { e.textContent = ""; });
        await compose.locator('[data-action="make-link"]').click();
        await teacher.waitForFunction(() => document.querySelector('#exercise-body [data-part="compose-status"]').textContent !== "");
        assert.equal(await compose.locator('[data-part="compose-status"]').getAttribute("class"), "status good",
          await compose.locator('[data-part="compose-status"]').textContent());
        links.push(await compose.locator('[data-part="exercise-link"]').inputValue());
        while (await compose.locator('[data-action="remove-item"]').count()) await compose.locator('[data-action="remove-item"]').first().click();
      }
      assert.deepEqual(teacherErrors, []);
      await teacher.close();

      for (const [k, link] of links.entries()) {
        const { page, errors } = await openPage(browser, link);
        const items = page.locator("#exercise-body li.exercise-item");
        const n = [structural, newtonEuler][k].length;
        // The exercise's panel code arrives after the first frame: wait for its items.
        await items.nth(n - 1).waitFor();
        assert.equal(await items.count(), n);
        // The state, stated with its units.
        assert.match(await page.locator('#exercise-body [data-part="exercise-state"]').textContent(),
          /q = \(20\.0°, 60\.0°, −40\.0°, 30\.0°, 45\.0°\), q̇ = \(30\.0 °\/s, .*\), q̈ = \(60\.0 °\/s², /);
        // Every step of the stepper, every panel drawn: the hidden values nowhere.
        const desc = JSON.parse(Buffer.from(link.split("exercise=v1.")[1], "base64url").toString());
        // Every box open (a closed <details> is not in innerText): the frames' origins, M(q) and g(q) drawn too.
        await page.evaluate(() => document.querySelectorAll("details").forEach((d) => { d.open = true; }));
        for (let step = 1; step <= 10; step++) {
          await page.evaluate((st) => window.littlera.set({ step: st, joint: 1 + (st % 5) }, "test"), step);
          // The 3D labels are drawn with the next animation frame.
          await afterFrames(page);
          const leaks = await page.evaluate(findLeaks, { desc });
          assert.deepEqual(leaks, [], `exercise ${k + 1}, step ${step}: hidden values on the page`);
        }
        // Each item checked with a wrong answer: wrong, and no kit's value beside it.
        for (let i = 0; i < n; i++) {
          const item = items.nth(i);
          await item.locator('[data-part="answer"]').fill(desc.items[i].quantity.kind === "ik" ? "9, 9, 9, 9, 9" : "0");
          await item.locator('[data-part="report"]').evaluate((r) => { r.innerHTML = ""; });
          await item.locator('button[data-action="check"]').click();
          await item.locator('[data-part="verdict"], [data-part="check-error"]').first().waitFor();
          assert.equal(await item.locator('[data-part="check-error"]').count(), 0, `item ${i + 1}`);
          assert.equal(await item.locator('[data-part="verdict"]').getAttribute("data-all-right"), "false", `item ${i + 1}`);
          assert.equal(await item.locator(".values").count(), 0, `item ${i + 1}: the kit's value printed`);
          assert.equal(await item.getAttribute("data-status"), "open");
        }
        assert.deepEqual(await page.evaluate(findLeaks, { desc }), [], `exercise ${k + 1} after the checks`);
        // The page's own "Check my derivation" boxes follow the exercise's rule.
        const dyn = page.locator("#dyn-check");
        await dyn.locator(".check-box").evaluate((d) => { d.open = true; }); // opened above with every box
        await dyn.locator('[data-option="at-state"]').check();
        await dyn.locator('select[data-action="check-what"]').selectOption({ index: 0 });
        await dyn.locator('[data-part="answer"]').fill("0, 0, 0");
        await dyn.locator('button[data-action="check"]').click();
        await dyn.locator('[data-part="verdict"]').waitFor();
        assert.equal(await dyn.locator(".values").count(), 0, "the Dynamics panel's box prints no kit's value");
        await page.screenshot({ path: `${ART}coursework-every-kind-${k + 1}-${backend}.png`, fullPage: false });
        assert.deepEqual(errors, [], `exercise ${k + 1}`);
        await page.close();
      }
    });

    test("a class: variants from the roster and the ID, hand-ins downloaded, 60 re-graded into the gradebook", logicOnly(backend), async (t) => {
      // ---- the instructor: τ at the state and ³₄T; each student's q within ±15°.
      const { page: teacher, errors: teacherErrors } = await openPage(browser,
        `${server.url}index.html#v=2&model=littlera&q=20,60,-40,30,45&qd=30,-20,40,15,-25&qdd=60,40,-50,30,20&step=7`);
      await teacher.locator("#panel-exercise > summary").click();
      const compose = teacher.locator("#exercise-body");
      await compose.locator('[data-part="compose-title"]').fill("Torques, each their own");
      await compose.locator('[data-action="state-from-page"]').click();
      await compose.locator('[data-part="compose-units"]').selectOption("m");
      await compose.locator('[data-action="compose-kind"]').selectOption("tau");
      await compose.locator('[data-param="symbolic"]').uncheck();
      await compose.locator('[data-action="add-item"]').click();
      await compose.locator('[data-action="compose-kind"]').selectOption("link-transform");
      await compose.locator('[data-param="joint"]').selectOption("4");
      await compose.locator('[data-action="add-item"]').click();
      await compose.locator('[data-part="compose-vary"]').fill("15");
      await compose.locator('[data-part="compose-base"]').fill(`${server.url}index.html`);
      await compose.locator('[data-action="make-link"]').click();
      await compose.locator('[data-part="link-row"]:not([hidden])').waitFor();
      const link = await compose.locator('[data-part="exercise-link"]').inputValue();
      const description = JSON.parse(Buffer.from(link.split("exercise=v1.")[1], "base64url").toString());
      assert.equal(description.variants.q.length, 5);
      // The roster: each student's variant, and the personal links.
      await compose.locator('[data-part="roster"]').fill("name,id\nAna Li,s1001\n\"Chen, Bo\",s1002\n");
      await compose.locator('[data-action="roster"]').click();
      await compose.locator('[data-part="roster-table"] tbody tr').nth(1).waitFor();
      const rosterQ = await compose.locator('[data-part="roster-table"] tbody tr').evaluateAll((trs) =>
        trs.map((tr) => [...tr.querySelectorAll("td")].slice(1).map((td) => td.textContent)));
      assert.notDeepEqual(rosterQ[0], rosterQ[1], "two students, two states");
      const [dl] = await Promise.all([teacher.waitForEvent("download"), compose.locator('[data-action="download-links"]').click()]);
      const linksCsv = readFileSync(await dl.path(), "utf8");
      assert.ok(linksCsv.startsWith("\ufeff"), "a byte-order mark, so a spreadsheet reads UTF-8");
      assert.equal(linksCsv.slice(1).split("\r\n")[0], "Name,ID,Link");
      assert.ok(linksCsv.includes(`"Chen, Bo",s1002,${link}&student=s1002\r\n`), linksCsv);

      // ---- Ana opens her personal link: her own state, stated; τ there checks right.
      const { page: ana, errors: anaErrors } = await openPage(browser, `${link}&student=s1001`);
      assert.equal(await ana.evaluate(() => window.littlera.state.student), "s1001", "the link's student=");
      await ana.waitForFunction((q0) => /^Your own state \(ID s1001\)/.test(document.querySelector('#exercise-body [data-part="exercise-state"]')?.textContent) &&
        window.littlera.state.q[0] !== q0, description.state.q[0]);
      const anaState = await ana.evaluate(() => window.littlera.state);
      assert.notDeepEqual(anaState.q, description.state.q, "her variant, not the exercise's state");
      assert.deepEqual(anaState.q.map((x) => `${(x * 180 / Math.PI).toFixed(0)}°`), rosterQ[0].map((x) => x.replace("−", "-")), "the roster's state for s1001");
      assert.match(await ana.locator('#exercise-body [data-part="exercise-state"]').textContent(), /^Your own state \(ID s1001\): q = \(/);
      const tauOf = (page) => page.evaluate(() => {
        const s = window.littlera.state;
        return window.littlera.robot.rne(s.q, s.qd, s.qdd).tau.map((x) => x.toPrecision(12)).join(", ");
      });
      const anaTau = await tauOf(ana);
      const anaItems = ana.locator("#exercise-body li.exercise-item");
      await anaItems.nth(0).locator('[data-part="answer"]').fill(anaTau);
      assert.equal(await verdictAfter(anaItems.nth(0), () => anaItems.nth(0).locator('button[data-action="check"]').click()), "true");
      await anaItems.nth(1).locator('button[data-action="reveal"]').click();
      await anaItems.nth(1).locator('[data-part="revealed-value"]').waitFor();
      await ana.locator('#exercise-body [data-part="student"]').fill("Ana Li");
      await ana.waitForFunction(() => /1 of 2 right, 1 revealed/.test(document.querySelector('#exercise-body [data-part="progress"]').textContent));
      const [anaDl] = await Promise.all([ana.waitForEvent("download"), ana.locator('#exercise-body [data-action="download-hand-in"]').click()]);
      const anaHandIn = JSON.parse(readFileSync(await anaDl.path(), "utf8"));
      assert.equal(anaDl.suggestedFilename(), "hand-in-s1001.json");
      assert.deepEqual([anaHandIn.student, anaHandIn.id, anaHandIn.items.map((i) => i.outcome)], ["Ana Li", "s1001", ["right", "revealed"]]);
      await ana.screenshot({ path: `${ART}coursework-variant-${backend}.png` });
      assert.deepEqual(anaErrors, []);
      await ana.close();

      // ---- Bo opens the plain link, types his ID, then Ana's numbers: wrong for his variant.
      const { page: bo, errors: boErrors } = await openPage(browser, link);
      assert.match(await bo.locator('#exercise-body [data-part="exercise-state"]').textContent(), /enter your student ID/);
      await bo.locator('#exercise-body [data-part="student-id"]').fill("s1002");
      await bo.locator('#exercise-body [data-part="student-id"]').dispatchEvent("change");
      await bo.waitForFunction(() => window.littlera.state.student === "s1002");
      await bo.waitForFunction((q0) => /^Your own state \(ID s1002\)/.test(document.querySelector('#exercise-body [data-part="exercise-state"]')?.textContent) &&
        window.littlera.state.q[0] !== q0, description.state.q[0]);
      assert.deepEqual((await bo.evaluate(() => window.littlera.state.q)).map((x) => `${(x * 180 / Math.PI).toFixed(0)}°`), rosterQ[1].map((x) => x.replace("−", "-")));
      const boItems = bo.locator("#exercise-body li.exercise-item");
      await boItems.nth(0).locator('[data-part="answer"]').fill(anaTau);
      assert.equal(await verdictAfter(boItems.nth(0), () => boItems.nth(0).locator('button[data-action="check"]').click()), "false");
      await bo.locator('#exercise-body [data-part="student"]').fill("Chen, Bo");
      const [boDl] = await Promise.all([bo.waitForEvent("download"), bo.locator('#exercise-body [data-action="download-hand-in"]').click()]);
      const boHandIn = readFileSync(await boDl.path()); // read before the page closes (its downloads go with it)
      // Copied, the same hand-in as the file, on one line (to paste into an LMS); the code is the same.
      await bo.context().grantPermissions(["clipboard-read", "clipboard-write"]);
      await bo.locator('#exercise-body [data-action="copy-hand-in"]').click();
      await bo.waitForFunction(() => /copied/.test(document.querySelector('#exercise-body [data-part="copy-status"]').textContent));
      const copied = JSON.parse(await bo.evaluate(() => navigator.clipboard.readText()));
      const saved = JSON.parse(boHandIn.toString());
      assert.deepEqual({ ...copied, time: "" }, { ...saved, time: "" });
      assert.deepEqual(boErrors, []);
      await bo.close();

      // ---- 58 more hand-ins made with the same package: right, wrong, blank, revealed.
      const api = await import(pathToFileURL(`${WEB}pkg-extra/littlera.js`).href);
      await api.default({ module_or_path: readFileSync(`${WEB}pkg-extra/littlera_bg.wasm`) });
      const ex = api.Exercise.fromLink(link);
      const arm = ex.robot();
      const kinds = ["right", "wrong", "blank", "revealed"];
      const more = [];
      for (let k = 0; k < 58; k++) {
        const id = `s${2000 + k}`;
        const s = ex.variant(id);
        const tau = arm.rne(s.q, s.qd, s.qdd).tau.map((x) => x.toPrecision(12)).join(", ");
        const kind = kinds[k % 4];
        const items = [
          { answer: kind === "wrong" ? "1, 2, 3, 4, 5" : kind === "blank" ? "" : tau, outcome: kind === "right" ? "right" : kind === "revealed" ? "revealed" : "open" },
          { answer: "", outcome: "open" },
        ];
        more.push(JSON.stringify(ex.handIn(`Student ${k}`, id, "2026-12-25T10:00:00Z", items)));
      }
      await compose.locator('[data-part="hand-in-files"]').setInputFiles([
        { name: "hand-in-s1001.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify(anaHandIn)) },
        { name: "hand-in-s1002.json", mimeType: "application/json", buffer: boHandIn }]);
      // And one that is no hand-in of this kit's: a row says why, the 60 are graded.
      await compose.locator('[data-part="hand-ins"]').fill(`${more.join("\n")}\n{ "handIn": 2, "exercise": "v1.x", "items": [] }`);
      await compose.locator('[data-part="grade-status"]').evaluate((e) => { e.textContent = ""; });
      await compose.locator('[data-action="grade"]').click();
      await teacher.waitForFunction(() => document.querySelector('#exercise-body [data-part="grade-status"]').textContent !== "");
      assert.equal(await compose.locator('[data-part="grade-status"]').getAttribute("class"), "status good",
        await compose.locator('[data-part="grade-status"]').textContent());
      const ms = Number(await compose.locator('[data-part="grade-status"]').getAttribute("data-ms"));
      t.diagnostic(`graded 61 hand-ins (60 and one refused) in the page in ${ms} ms (${backend})`);
      const table = await compose.locator('[data-part="gradebook"] tbody tr').evaluateAll((trs) => trs.map((tr) => ({
        id: tr.dataset.id, marks: [...tr.querySelectorAll("td[data-mark]")].map((td) => td.dataset.mark),
        flags: tr.querySelector('[data-part="flags"]').textContent,
      })));
      assert.equal(table.length, 61);
      const refused = await compose.locator('[data-part="gradebook"] tbody tr[data-problem]').textContent();
      assert.match(refused, /not graded: handIns\[\d+\]\.handIn: format the number 2 is not one this kit reads/);
      const byId = Object.fromEntries(table.map((r) => [r.id, r]));
      assert.deepEqual(byId.s2000.marks, ["right", "blank"]);
      assert.deepEqual(byId.s2001.marks, ["wrong", "blank"]);
      assert.deepEqual(byId.s2002.marks, ["blank", "blank"]);
      assert.deepEqual(byId.s2003.marks, ["revealed", "blank"]);
      assert.deepEqual(byId.s1001.marks, ["right", "revealed"], "Ana: right, and the revealed item stays revealed");
      assert.deepEqual(byId.s1002.marks, ["wrong", "blank"]);
      assert.match(byId.s1002.flags, /item 1: right for Ana Li \(s1001\)'s variant, not their own/);
      assert.match(byId.s2001.flags, /^item 1: the same wrong answer as Student 5 \(s2005\), Student 9 \(s2009\), Student 13 \(s2013\) and 11 more$/);
      assert.equal(byId.s2000.flags, "");
      const [gradebook] = await Promise.all([teacher.waitForEvent("download"), compose.locator('[data-action="download-gradebook"]').click()]);
      const file = readFileSync(await gradebook.path(), "utf8");
      assert.ok(file.startsWith("\ufeff"));
      const csv = file.slice(1);
      // The page shows the same text (a text area's value has its line ends as LF).
      assert.equal(await compose.locator('[data-part="gradebook-csv"]').inputValue(), csv.replaceAll("\r\n", "\n"));
      const lines = csv.split("\r\n");
      assert.equal(lines[0], "Student,ID,Score,Out of,\"1. τ, at the exercise's state\",\"2. ³₄T, symbolically\",Handed in,Flags");
      assert.ok(lines.includes("Student 0,s2000,1,2,right,blank,2026-12-25T10:00:00Z,"), csv.slice(0, 400));
      await compose.locator(".class-tools").screenshot({ path: `${ART}coursework-gradebook-${backend}.png` });
      ex.free();
      arm.free();
      assert.deepEqual(teacherErrors, []);
      await teacher.close();
    });

    test("a practice exercise (graded unticked) shows the kit's value after a wrong try; a graded one never", logicOnly(backend), async () => {
      // The instructor unticks "Graded": the link says graded: false.
      const { page: teacher } = await openPage(browser, `${server.url}index.html`);
      const compose = teacher.locator("#exercise-body");
      await teacher.locator("#panel-exercise > summary").click();
      await compose.locator('[data-part="compose-graded"]').uncheck();
      await compose.locator('[data-action="compose-kind"]').selectOption("tau");
      await compose.locator('[data-action="add-item"]').click();
      await compose.locator('[data-action="make-link"]').click();
      await compose.locator('[data-part="link-row"]:not([hidden])').waitFor();
      const link = await compose.locator('[data-part="exercise-link"]').inputValue();
      const description = JSON.parse(Buffer.from(link.split("exercise=v1.")[1], "base64url").toString());
      assert.equal(description.graded, false);
      await teacher.close();
      // The student: told it is practice; a wrong τ shows the kit's value beside theirs.
      for (const graded of [false, true]) {
        const desc = { ...description, graded };
        const code = `v1.${Buffer.from(JSON.stringify(desc)).toString("base64url")}`;
        const { page, errors } = await openPage(browser, `${server.url}index.html#exercise=${code}`);
        const item = page.locator("#exercise-body li.exercise-item").first();
        await item.waitFor();
        assert.equal(await page.locator('#exercise-body [data-part="practice-note"]').count(), graded ? 0 : 1);
        await item.locator('[data-part="answer"]').fill("0, 0, 0, 0, 0");
        assert.equal(await verdictAfter(item, () => item.locator('button[data-action="check"]').click()), "false");
        const values = await item.locator('[data-part="report"] .values').count();
        const text = await item.locator('[data-part="report"]').textContent();
        if (graded) {
          assert.equal(values, 0, text);
          assert.match(text, /not the kit's value/);
        } else {
          assert.ok(values > 0, text);
        }
        assert.deepEqual(errors, []);
        await page.close();
      }
    });

    test("each student's own IK target: shown in the item, drawn from the ID, the same after a reload", logicOnly(backend), async () => {
      const desc = {
        title: "IK", arm: "littlera", options: { units: "mm" },
        items: [{ quantity: { kind: "ik", target: { mode: "position", position: [0.2, 0.03, 0.1] } }, symbolic: false }],
        variants: { targetJoints: [[-0.2, 0.2], [-0.2, 0.2], [-0.2, 0.2], null, null] },
      };
      const url = `${server.url}index.html#exercise=v1.${Buffer.from(JSON.stringify(desc)).toString("base64url")}`;
      const { page, errors } = await openPage(browser, url);
      const target = page.locator('#exercise-body li.exercise-item [data-part="item-target"]');
      await page.waitForFunction(() => /\(.+\) mm/.test(document.querySelector('#exercise-body [data-part="item-target"]')?.textContent ?? ""));
      assert.equal(await target.textContent(), "Target: the tool at (200.00, 30.00, 100.00) mm.", "no ID: the item's own");
      const asStudent = async (id) => {
        const field = page.locator('#exercise-body [data-part="student-id"]');
        const before = await target.textContent();
        await field.fill(id);
        await field.dispatchEvent("change");
        await page.waitForFunction((b) => document.querySelector('#exercise-body [data-part="item-target"]').textContent !== b, before);
        return target.textContent();
      };
      const a = await asStudent("s1001");
      const b = await asStudent("s1002");
      assert.notEqual(a, b);
      // Revealed: the branches of s1002's own target (their first branch's tool point is it).
      const li = page.locator("#exercise-body li.exercise-item").first();
      await li.locator('button[data-action="reveal"]').click();
      await li.locator('[data-part="revealed-value"]').waitFor();
      const first = await li.locator('[data-part="revealed-value"] tr').first().locator("td").evaluateAll((tds) => tds.map((td) => Number(td.dataset.value)));
      const reached = await page.evaluate((q) => { const T = window.littlera.robot.fk(q).tool; return [T[3], T[7], T[11]].map((x) => x * 1000); }, first);
      const shown = b.match(/\(([^)]+)\) mm/)[1].split(",").map(Number);
      reached.forEach((x, i) => assert.ok(Math.abs(x - shown[i]) < 0.01, `tool ${i}: ${x} mm vs the target's ${shown[i]} mm`));
      assert.match(a, /^Target: the tool at \(-?[\d.]+, -?[\d.]+, -?[\d.]+\) mm\.$/);
      await page.reload();
      await page.waitForFunction(() => window.littlera?.ready);
      await page.waitForFunction((b) => document.querySelector('#exercise-body [data-part="item-target"]')?.textContent === b, b);
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("a damaged exercise link says so and leaves the page working", logicOnly(backend), async () => {
      const { page, errors } = await openPage(browser, `${server.url}index.html#exercise=v1.bm90IGpzb24`);
      const message = await page.locator("#link-message").textContent();
      assert.match(message, /exercise link: damaged/);
      assert.equal(await page.evaluate(() => window.littlera.state.exercise), null);
      assert.equal(await page.evaluate(() => window.littlera.robot.name), "littlera");
      assert.deepEqual(errors, []);
      await page.close();
    });
  });
}
