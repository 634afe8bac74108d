// The kit's page in a real browser: Debian's Chromium driven by Playwright, once
// on WebGPU (SwiftShader) and once on WebGL2 (WebGPU off, so the page loads its
// WebGL2 build). Pixels are counted from screenshots, numbers read from the DOM
// and compared with the JS API's own answers. Screenshots go to test-artifacts/.
//
//   npm test            (make test-browser builds first)

import { after, before, describe, test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, writeFileSync } from "node:fs";
import { gzipSync } from "node:zlib";

import { serve } from "../lib/server.js";
import { BACKENDS, framesAtLeast, launch, logicOnly, openPage } from "../lib/chromium.js";
import { decodePng, countUnlike, countDiff } from "../lib/png.js";
import { VIEWPORTS, assertAxeClean, assertFocusRing, assertLabelsApart, assertNoHorizontalOverflow, assertTheme } from "../lib/checks.js";
import { canvasShot, settle, stableShot } from "../lib/shots.js";
import { ART, WEB } from "../lib/paths.js";

const BACKGROUND = [244, 246, 250]; // the view's clear colour, sRGB #f4f6fa

/** A moving state: every Newton-Euler vector is non-zero. */
const MOVING = "#model=littlera&q=20,60,-40,30,45&qd=30,-20,40,15,-25&qdd=60,40,-50,30,20&joint=3&step=0" +
  "&view=frames,labels,dh,com,grid,rne";

/** Deep equality of numbers that takes -0 for 0 (JSON writes both as 0). */
function sameNumbers(a, b, what) {
  assert.equal(JSON.stringify(a), JSON.stringify(b), what);
}

const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);

for (const backend of BACKENDS) {
  describe(`the page on ${backend}`, () => {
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

    test("loads with no console errors, draws, and redraws when a slider moves", async () => {
      const { page, errors } = await openPage(browser, server.url);
      assert.equal(await page.evaluate(() => window.littlera.backend), backend);
      assert.equal(await page.locator("#view .badge").textContent(), `Drawn with ${backend === "webgpu" ? "WebGPU" : "WebGL2"}`);
      await framesAtLeast(page, 1);
      const before = await stableShot(page, `${backend}-1-loaded.png`);
      const drawn = countUnlike(before, BACKGROUND);
      assert.ok(drawn > 0.05 * before.width * before.height, `only ${drawn} pixels drawn`);
      await page.locator("#view").screenshot({ path: `${ART}${backend}-1-loaded-with-labels.png` });

      // Joint 2 to 60 degrees with the keyboard on its slider.
      const frames = await page.evaluate(() => window.littlera.frames);
      await page.locator("#q-1").focus();
      for (let k = 0; k < 20; k++) await page.keyboard.press("PageUp");
      await page.waitForFunction((f) => window.littlera.frames > f, frames);
      const moved = await stableShot(page, `${backend}-2-joint2-moved.png`, before);
      const changed = countDiff(before, moved);
      assert.ok(changed > 2000, `only ${changed} pixels changed`);
      const q2 = await page.evaluate(() => window.littlera.state.q[1]);
      assert.ok(q2 > 0.5, `q2 = ${q2}`);
      // Labels follow: {tool} moved on screen.
      const labels = await page.locator("#view .labels .label-frame").allTextContents();
      assert.ok(labels.includes("{tool}") && labels.includes("{3}"), labels.join(" "));
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("the D-H table shows LittleRA's rows and the kinematics panel equals arm.fk", logicOnly(backend), async () => {
      const { page, errors } = await openPage(browser, `${server.url}#model=littlera&q=15,50,-35,25,40&joint=4`);
      const cell = (place) => page.locator(`[data-place="${place}"]`).inputValue();
      // LittleRA's modified D-H table, in degrees and millimetres (the document's).
      const rows = [
        ["0", "0", "0", "0"], ["90", "20", "0", "0"], ["0", "105", "0", "0"],
        ["-180", "95", "-90", "0"], ["-90", "70", "90", "10"],
      ];
      for (let i = 0; i < 5; i++) {
        const got = [await cell(`joints[${i}].alpha`), await cell(`joints[${i}].a`),
          await cell(`joints[${i}].theta`), await cell(`joints[${i}].d`)];
        assert.deepEqual(got, rows[i], `row ${i + 1}`);
      }
      // The numbers shown are arm.fk's: every entry of ^3T_4 and ^0T_tool.
      const { shown, fk } = await page.evaluate(() => {
        const read = (sel) => [...document.querySelectorAll(`${sel} [data-si]`)].map((e) => ({ si: Number(e.dataset.si), text: e.textContent }));
        const s = window.littlera.state;
        return { shown: { link: read("#kin-link [data-part=link-numeric]"), tool: read("#kin-tool [data-part=tool-matrix]"), pos: read("#kin-tool [data-part=tool-position]") },
          fk: window.littlera.robot.fk(s.q) };
      });
      assert.equal(shown.link.length, 16);
      assert.equal(shown.tool.length, 16);
      shown.link.forEach((e, k) => assert.ok(e.si === fk.links[3][k], `3T4[${k}]: ${e.si} vs ${fk.links[3][k]}`));
      shown.tool.forEach((e, k) => assert.ok(e.si === fk.tool[k], `0Ttool[${k}]: ${e.si} vs ${fk.tool[k]}`));
      // The text is the value, rounded: translations in mm, rotations to 4 decimals.
      shown.tool.forEach((e, k) => {
        const mm = k % 4 === 3 && k < 12;
        const value = Number(e.text.replace("−", "-"));
        close(value, mm ? fk.tool[k] * 1000 : fk.tool[k], mm ? 0.005 : 0.00005, `0Ttool[${k}] text ${e.text}`);
      });
      sameNumbers(shown.pos.map((e) => e.si), [fk.tool[3], fk.tool[7], fk.tool[11]], "tool position");
      // The symbolic form names row 4's values: alpha3 = -180 deg, a3 = 95 mm, theta4 = q4 - 90 deg.
      const text = await page.locator("#kin-link").textContent();
      assert.match(text, /α₃ = −180\.0°, a₃ = 95\.0 mm/);
      assert.match(text, /θ₄ = q₄ − 90\.0°/);
      await page.locator("#panel-kinematics").screenshot({ path: `${ART}${backend}-3-kinematics.png` });
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("the stepper walks all 2n steps, each showing arm.rne's values, and the view changes", async () => {
      const { page, errors } = await openPage(browser, server.url + MOVING);
      await framesAtLeast(page, 1);
      const n = 5;
      let previous = null;
      const seen = [];
      for (let s = 0; s < 2 * n; s++) {
        if (s > 0) await page.getByRole("button", { name: "Next step" }).click();
        const { text, blocks, expected } = await page.evaluate(() => {
          const st = window.littlera.state;
          const rne = window.littlera.robot.rne(st.q, st.qd, st.qdd, {});
          return {
            text: document.querySelector("#dyn-body [data-part=step-title]").textContent,
            blocks: [...document.querySelectorAll("#dyn-body .eq")].map((b) => ({
              quantity: b.dataset.quantity, link: Number(b.dataset.link), value: JSON.parse(b.dataset.value),
              terms: [...b.querySelectorAll(".terms tr:not(.total) .v")].map((v) => JSON.parse(v.dataset.si)),
            })),
            expected: rne.steps,
          };
        });
        const pass = s < n ? "outward" : "inward";
        const link = s < n ? s + 1 : 2 * n - s;
        assert.equal(text, `Step ${s + 1} of ${2 * n}: ${pass}, link ${link}`);
        const want = expected.filter((e) => e.pass === pass && e.link === link);
        assert.deepEqual(blocks.map((b) => b.quantity),
          pass === "outward" ? ["omega", "v", "vc", "omegadot", "vdot", "vcdot", "F", "N"] : ["f", "n", "tau"]);
        blocks.forEach((b, k) => {
          assert.equal(b.link, link);
          sameNumbers(b.value, want[k].value, `${b.quantity}${link}`);
          sameNumbers(b.terms, want[k].terms.map((t) => t.value), `${b.quantity}${link} terms`);
          // ¹v₁ is zero: frame 1's origin stays where joint 1 turns it.
          if (!(b.quantity === "v" && link === 1)) assert.ok(b.value.some((x) => x !== 0), `${b.quantity}${link} is not all zero`);
        });
        seen.push(`${pass} ${link}`);
        const img = await stableShot(page, `${backend}-4-step-${String(s + 1).padStart(2, "0")}.png`, previous);
        if (previous) {
          const d = countDiff(previous, img);
          assert.ok(d > 300, `step ${s + 1}: only ${d} pixels changed`);
        }
        previous = img;
      }
      assert.equal(new Set(seen).size, 2 * n);
      // The keyboard: arrow keys in the stepper go back, Home to the start.
      await page.locator("#dyn-body [data-part=stepper]").focus();
      await page.keyboard.press("ArrowLeft");
      assert.equal(await page.locator("#dyn-body [data-part=step-title]").textContent(), `Step 9 of 10: inward, link 2`);
      await page.keyboard.press("Home");
      assert.equal(await page.locator("#dyn-body [data-part=step-title]").textContent(), `Step 1 of 10: outward, link 1`);
      await page.locator("#panel-dynamics").screenshot({ path: `${ART}${backend}-5-dynamics.png` });
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("a shared URL restores q, the step and the toggles", async () => {
      // Change things on one page, take its link, open the link in another.
      const { page: a, errors } = await openPage(browser, server.url);
      await a.locator("#q-0").focus();
      for (let k = 0; k < 7; k++) await a.keyboard.press("PageUp");
      await a.locator('input[type=number][data-joint="2"]').fill("-42.5");
      await a.getByRole("button", { name: "Next step" }).click();
      await a.getByRole("button", { name: "Next step" }).click();
      await a.getByRole("button", { name: "Next step" }).click();
      await a.locator("#toggle-grid").uncheck();
      await a.locator("#toggle-com").uncheck();
      await a.locator("#kin-link [data-action=choose-joint]").selectOption("3");
      const shotA = await stableShot(a, `${backend}-6-shared-original.png`);
      const want = await a.evaluate(() => structuredClone(window.littlera.state));
      const url = await a.evaluate(() => new Promise((ok) => requestAnimationFrame(() => ok(location.href))));
      await a.close();

      const { page: b, errors: errorsB } = await openPage(browser, url);
      await framesAtLeast(b, 1);
      const got = await b.evaluate(() => window.littlera.state);
      assert.deepEqual(got.q, want.q);
      close(got.q[2], -42.5 * Math.PI / 180, 1e-12, "q3");
      assert.equal(got.step, 4, "the link counts steps from 1");
      assert.match(url, /&step=4&/);
      assert.equal(got.joint, 3);
      assert.deepEqual(got.view, ["frames", "labels", "dh", "rne"]);
      assert.equal(await b.locator("#dyn-body [data-part=step-title]").textContent(), "Step 4 of 10: outward, link 4");
      assert.equal(await b.locator("#toggle-grid").isChecked(), false);
      assert.equal(await b.locator("#toggle-com").isChecked(), false);
      assert.equal(await b.locator("#toggle-frames").isChecked(), true);
      assert.equal(await b.locator('input[type=number][data-joint="2"]').inputValue(), "-42.5");
      // The view is the same picture.
      const shotB = await stableShot(b, `${backend}-6-shared-restored.png`);
      const differ = countDiff(shotA, shotB);
      assert.ok(differ < 50, `the restored view differs in ${differ} pixels`);
      // With the centres of mass off, no C labels.
      assert.equal(await b.locator("#view .labels .label-com").count(), 0);
      assert.deepEqual([...errors, ...errorsB], []);
      await b.close();
    });

    test("a bad cell shows the core's message there and keeps the last good model", logicOnly(backend), async () => {
      const { page, errors } = await openPage(browser, server.url);
      const alpha = page.locator('[data-place="joints[1].alpha"]');
      await alpha.fill("ninety");
      await alpha.press("Enter");
      await assert.doesNotReject(page.waitForSelector('[data-place="joints[1].alpha"][aria-invalid="true"]'));
      const message = await page.locator('[data-place="joints[1].alpha"] + .cell-message').textContent();
      assert.match(message, /^joints\[1\]\.alpha: not a finite number/);
      // The last good model is still in use: alpha1 = 90 deg in the kinematics panel.
      await page.locator("#kin-link [data-action=choose-joint]").selectOption("2");
      assert.match(await page.locator("#kin-link").textContent(), /α₁ = 90\.0°/);
      // A negative mass, too.
      const mass = page.locator('[data-place="links[2].mass"]');
      await mass.fill("-0.12");
      await mass.press("Enter");
      const massMessage = await page.locator('[data-place="links[2].mass"] + .cell-message').textContent();
      assert.match(massMessage, /links\[2\]\.mass: must be >= 0/);
      assert.match(await page.locator("#model-body [data-part=model-message]").textContent(), /last good model/);
      await page.locator("#panel-model").screenshot({ path: `${ART}${backend}-7-bad-cells.png` });
      // The page is alive: a slider still moves the view.
      const frames = await page.evaluate(() => window.littlera.frames);
      await page.locator("#q-0").focus();
      await page.keyboard.press("PageUp");
      await page.waitForFunction((f) => window.littlera.frames > f, frames);
      // Fixing both cells applies the edit and clears the marks.
      await alpha.fill("45");
      await mass.fill("0.2");
      await mass.press("Enter");
      assert.equal(await page.locator("[aria-invalid=true]").count(), 0);
      const model = await page.evaluate(() => window.littlera.robot.model());
      close(model.joints[1].alpha, Math.PI / 4, 1e-15, "alpha1");
      assert.equal(model.links[2].mass, 0.2);
      assert.equal(await page.evaluate(() => window.littlera.state.model), "custom");
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("changing the convention asks: convert (the same arm, both tables) or keep the numbers (another arm)", logicOnly(backend), async () => {
      const { page, errors } = await openPage(browser, `${server.url}#model=littlera&q=0,0,0,0,0`);
      const convention = page.locator("#model-body [data-action=convention]");
      const ask = page.locator("#model-body [data-part=convention-ask]");
      const tool = () => page.evaluate(() => {
        const m = window.littlera.robot.fk(window.littlera.state.q).tool;
        return [m[3], m[7], m[11]];
      });
      const before = await tool();
      // Asked, with the tool's position each way; "convert" is the default (focused).
      await convention.selectOption("standard");
      await ask.waitFor({ state: "visible" });
      assert.equal(await page.evaluate(() => document.activeElement.dataset.action), "convert");
      assert.match(await page.locator("[data-part=convert-tool]").textContent(),
        /\(290\.0, 0\.0, 70\.0\) mm now, \(290\.0, 0\.0, 70\.0\) mm after/);
      assert.match(await page.locator("[data-part=reinterpret-tool]").textContent(),
        /from \(290\.0, 0\.0, 70\.0\) mm to \(55\.0, 10\.0, −35\.0\) mm/);
      await page.locator("#panel-model").screenshot({ path: `${ART}${backend}-12-convention-asked.png` });
      // Cancel: nothing changes.
      await page.locator("[data-action=keep-convention]").click();
      assert.equal(await convention.inputValue(), "modified");
      assert.ok(await ask.isHidden());
      // Convert: the same arm (tool, torques), the standard table, the modified one beside it.
      const tauBefore = await page.evaluate(() => window.littlera.robot.rne([0.3, 0.6, -0.9, 0.4, 0.2], [0.5, 0.1, 0.2, 0.3, 0.4], [1, 2, 3, 4, 5], { steps: false }).tau);
      await convention.selectOption("standard");
      await page.locator("[data-action=convert]").click();
      await page.waitForFunction(() => window.littlera.robot.model().convention === "standard");
      const after = await tool();
      after.forEach((x, k) => close(x, before[k], 1e-12, `tool ${"xyz"[k]} after converting`));
      const tauAfter = await page.evaluate(() => window.littlera.robot.rne([0.3, 0.6, -0.9, 0.4, 0.2], [0.5, 0.1, 0.2, 0.3, 0.4], [1, 2, 3, 4, 5], { steps: false }).tau);
      tauAfter.forEach((x, k) => close(x, tauBefore[k], 1e-12, `tau${k + 1} after converting`));
      assert.equal(await page.locator('[data-place="joints[0].a"]').inputValue(), "20"); // standard a1 = 20 mm
      const other = page.locator("#model-body [data-part=dh-other]");
      assert.ok(await other.isVisible());
      assert.match(await other.locator("caption").textContent(), /modified D-H/);
      // The modified table beside it: row 2 is (90, 20, 0, 0).
      assert.deepEqual(await other.locator("tbody tr").nth(1).locator("td").allTextContents(), ["revolute", "90", "20", "0", "0", "-30", "210"]);
      assert.match(await page.locator("#model-body [data-part=model-message]").textContent(), /the same arm/);
      await page.locator("#panel-model").screenshot({ path: `${ART}${backend}-13-converted.png` });
      // The other table's frames on request: the two swap, the arm stays.
      await page.locator("[data-action=use-other]").click();
      await page.waitForFunction(() => window.littlera.robot.model().convention === "modified");
      assert.match(await other.locator("caption").textContent(), /standard D-H/);
      (await tool()).forEach((x, k) => close(x, before[k], 1e-12, `tool ${"xyz"[k]} back in modified`));
      await page.locator("[data-action=hide-other]").click();
      assert.ok(await other.isHidden());
      // Keep the numbers: another arm, said so, the tool where the issue measured it.
      await convention.selectOption("standard");
      await page.locator("[data-action=reinterpret]").click();
      await page.waitForFunction(() => window.littlera.robot.model().convention === "standard");
      const moved = await tool();
      [0.055, 0.010, -0.035].forEach((x, k) => close(moved[k], x, 1e-12, `tool ${"xyz"[k]} with the numbers kept`));
      assert.match(await page.locator("#model-body [data-part=model-message]").textContent(), /another arm/);
      assert.ok(await other.isHidden());
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("the base frame: its fields set the model's base, the view draws {world} and {0}, fk is in the world", async () => {
      const { page, errors } = await openPage(browser, `${server.url}#model=littlera&q=0,0,0,0,0&view=frames,labels,grid`);
      const field = (name) => page.locator(`[data-base="base.${name}"]`);
      assert.match(await page.locator("[data-part=base-state]").textContent(), /identity/);
      let labels = await page.evaluate(() => window.littlera.labelBoxes().map((b) => b.text));
      assert.ok(!labels.some((t) => t.includes("world")), labels.join(" "));
      // {0} raised 100 mm and turned 90 degrees about the world's z.
      await field("z").fill("100");
      await field("z").press("Enter");
      await field("yaw").fill("90");
      await field("yaw").press("Enter");
      await page.waitForFunction(() => window.littlera.robot.model().base[2][3] === 0.1);
      const base = await page.evaluate(() => window.littlera.robot.model().base);
      [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0.1], [0, 0, 0, 1]].forEach((row, r) => row.forEach((x, c) =>
        close(base[r][c], x, 1e-15, `base[${r}][${c}]`)));
      // The tool (0.29, 0, 0.07) in {0} is (0, 0.29, 0.17) in the world.
      const m = await page.evaluate(() => window.littlera.robot.fk([0, 0, 0, 0, 0]).tool);
      [[m[3], 0], [m[7], 0.29], [m[11], 0.17]].forEach(([a, b], k) => close(a, b, 1e-12, `tool ${"xyz"[k]}`));
      assert.match(await page.locator("[data-part=base-state]").textContent(), /\{world\} and \{0\}/);
      await page.evaluate(() => window.littlera.set({ camera: null }));
      await settle(page);
      labels = await page.evaluate(() => window.littlera.labelBoxes().map((b) => b.text));
      assert.ok(labels.includes("{world}"), labels.join(" "));
      assert.ok(labels.some((t) => t.startsWith("{0}")), labels.join(" "));
      await stableShot(page, `${backend}-14-base-frame.png`);
      await page.locator("#view").screenshot({ path: `${ART}${backend}-14-base-frame-with-labels.png` });
      // A field that is not a number is marked, and the last good base stays.
      await field("x").fill("left");
      await field("x").press("Enter");
      await page.waitForSelector('[data-base="base.x"][aria-invalid="true"]');
      assert.equal(await page.evaluate(() => window.littlera.robot.model().base[2][3]), 0.1);
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("the outward step draws v and v_C with the legend's scale; noise reads 0; the Viewer survives exceptions", async () => {
      const { page, errors } = await openPage(browser, `${server.url}${MOVING.replace("step=0", "step=2")}`);
      await settle(page);
      const legend = await page.locator("#view .legend li").evaluateAll((lis) => lis.map((li) => li.dataset.quantity));
      assert.deepEqual(legend, ["omega", "v", "vc", "omegadot", "vdot", "vcdot", "F", "N"]);
      assert.match(await page.locator('#view .legend li[data-quantity="v"]').textContent(), /v 1 m\/s ≙ [\d.]+ mm/);
      let labels = await page.evaluate(() => window.littlera.labelBoxes().map((b) => b.text));
      assert.ok(labels.some((t) => /^³v₃ [\d.]+ m\/s$/.test(t)), labels.join(" | "));
      assert.ok(labels.some((t) => /^³vC₃ [\d.]+ m\/s$/.test(t)), labels.join(" | "));
      assert.equal(await page.evaluate(() => window.littlera.state.step), 3); // the link's step=2 counts from 0
      // The steps' v and v_C are in the panel, under "Velocities".
      assert.equal(await page.locator('#dyn-body [data-part-of-step="velocity"]').textContent(), "Velocities");
      await page.locator("#view").screenshot({ path: `${ART}${backend}-15-velocities.png` });
      // LittleRA at rest, straight up: tau1 is -6.16e-33 in the recursion and reads 0.
      await page.evaluate(() => window.littlera.set({ q: [0, 0, 0, 0, 0], qd: [0, 0, 0, 0, 0], qdd: [0, 0, 0, 0, 0], step: 10 }));
      await settle(page);
      labels = await page.evaluate(() => window.littlera.labelBoxes().map((b) => b.text));
      assert.ok(labels.includes("τ₁ = 0 N·m"), labels.join(" | "));
      assert.ok(!labels.some((t) => /e[−-]\d/.test(t)), labels.join(" | "));

      // The guard on the Viewer class (issue 11): a state whose getter throws is an
      // Error and the viewer answers after it; 20,000 calls on a freed Viewer throw
      // through the module and leave it working (before the guard, a few thousand
      // ran the wasm stack out and killed it).
      const guard = await page.evaluate(async () => {
        const L = window.littlera;
        const bad = Object.defineProperty({ ...L.state }, "q", { enumerable: true, get() { throw new Error("boom"); } });
        let message = null;
        try { L.viewer.show(bad); } catch (e) { message = e.message; }
        L.viewer.show({ ...L.state, theme: "light" });
        const canvas = document.createElement("canvas");
        canvas.width = 64;
        canvas.height = 48;
        document.body.append(canvas);
        const spare = await L.mod.Viewer.create(canvas, L.backend);
        spare.free();
        let thrown = 0;
        let last = "";
        for (let i = 0; i < 20000; i++) {
          // camera() returns through the wasm stack: unguarded, these 20,000 ran it out.
          try { spare.camera(); } catch (e) { thrown += 1; last = e.message; }
        }
        canvas.remove();
        const fresh = L.mod.Robot.preset("littlera");
        const tool = fresh.fk([0, 0, 0, 0, 0]).tool;
        fresh.free();
        L.viewer.orbit(5, 0);
        return { message, thrown, last, x: tool[3], rendered: L.viewer.render() };
      });
      assert.equal(guard.message, "state: could not be read (Error: boom)");
      assert.equal(guard.thrown, 20000);
      assert.match(guard.last, /null pointer passed to rust/);
      close(guard.x, 0.29, 1e-12, "fk after the exceptions");
      assert.equal(typeof guard.rendered, "boolean");
      await page.evaluate(() => window.littlera.set({ step: 3 }));
      await settle(page);
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("the IK panel reaches a reachable pose and reports an unreachable one as such", logicOnly(backend), async () => {
      const { page, errors } = await openPage(browser, `${server.url}#model=littlera&q=10,70,-50,30,20`);
      const tool = await page.evaluate(() => window.littlera.robot.fk(window.littlera.state.q).tool);
      // Reachable: the current tool pose, from zero.
      await page.getByRole("button", { name: "Use the tool's pose" }).click();
      await page.evaluate(() => window.littlera.set({ q: [0, 0, 0, 0, 0] }));
      await page.getByRole("button", { name: "Solve" }).click();
      assert.equal(await page.locator("#ik-body [data-part=ik-status]").getAttribute("data-status"), "reached");
      const reached = await page.evaluate(() => window.littlera.robot.fk(window.littlera.state.q).tool);
      for (const k of [3, 7, 11]) close(reached[k], tool[k], 1e-6, `tool[${k}]`);
      assert.ok(await page.locator("#ik-body [data-part=ik-solutions] li").count() >= 1);
      // Out of reach: a metre away.
      await page.locator("#ik-body [data-ik=x]").fill("1000");
      await page.getByRole("button", { name: "Solve" }).click();
      assert.equal(await page.locator("#ik-body [data-part=ik-status]").getAttribute("data-status"), "nearest");
      assert.match(await page.locator("#ik-body [data-part=ik-status]").textContent(),
        /^This pose is out of littlera's reach \(or of its joint limits\); nearest pose shown, \d+\.\d mm and \d+\.\d° off\.$/);
      await page.locator("#panel-ik").screenshot({ path: `${ART}${backend}-8-ik-unreachable.png` });
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("in Chinese (a zh-CN browser) the page's texts are Chinese, the numbers arm.fk's and arm.rne's; the switch goes back", logicOnly(backend), async () => {
      const url = `${server.url}#model=littlera&q=15,50,-35,25,40&qd=30,-20,40,15,-25&qdd=60,40,-50,30,20&joint=4&step=7`;
      const { page, errors } = await openPage(browser, url, { locale: "zh-CN" });
      await framesAtLeast(page, 1);
      assert.deepEqual(await page.evaluate(() => navigator.languages), ["zh-CN"]);
      assert.equal(await page.evaluate(() => document.documentElement.lang), "zh-CN");
      assert.equal(await page.getByRole("button", { name: "简体中文" }).getAttribute("aria-pressed"), "true");
      const texts = (sel) => page.locator(sel).allTextContents();
      const headings = ["关节", "练习", "模型", "运动学", "逆运动学", "随时间的运动", "动力学：牛顿-欧拉法", "控制：控制器下的机械臂"];
      assert.deepEqual((await texts("h2")).map((x) => x.trim()), headings);
      assert.deepEqual((await texts("#panel-kinematics > h3")).map((x) => x.trim()), ["连杆变换矩阵", "工具", "雅可比矩阵"]);
      // Every button but the English half of the switch, every caption, legend and summary: Chinese.
      const han = /[\u4e00-\u9fff]/;
      const worded = await page.evaluate(() => [...document.querySelectorAll(
        "button:not([data-lang]), caption, legend, summary, label, #view-help, .intro, #ik-body [data-part=ik-status], .eq-title, #theme option")]
        .map((e) => {
          const copy = e.cloneNode(true);
          for (const x of copy.querySelectorAll("select, math")) x.remove(); // preset names; symbols
          if (e.matches("option") && e.closest("[data-action=preset]")) return ""; // the presets' names
          return copy.textContent.trim();
        }).filter((x) => /[A-Za-z]{4,}/.test(x.replace(/Craig|WebGPU|WebGL2|JSON|URDF|Shift|littlera|RotX|TransX|RotZ|TransZ/g, ""))));
      assert.deepEqual(worded, [], "English words left");
      for (const sel of ["#copy-link", "#ik-body [data-action=ik-solve]", "#dyn-body [data-action=next]", "#view .frame-button", "h1"]) {
        assert.match(await page.locator(sel).textContent(), han, sel);
      }
      assert.equal(await page.locator("#dyn-body [data-action=next]").getAttribute("aria-label"), "下一步");
      assert.equal(await page.locator("#dyn-body [data-part=step-title]").textContent(), "第 8 步（共 10 步）：向内递推，连杆 3");
      assert.equal(await page.locator("#view .badge").textContent(), `由 ${backend === "webgpu" ? "WebGPU" : "WebGL2"} 绘制`);
      assert.match(await page.locator("#view .legend").textContent(), /坐标系：/);
      assert.ok((await texts("#view .labels .label-frame")).includes("{工具}"));
      assert.equal(await page.locator("#lessons-link").getAttribute("href"), "lessons/zh-CN/index.html");
      assert.equal(await page.locator("#lessons-link").textContent(), "课程");
      // The numbers are the core's, whatever the language.
      const numbers = () => page.evaluate(() => {
        const read = (sel) => [...document.querySelectorAll(`${sel} [data-si]`)].map((e) => Number(e.dataset.si));
        const s = window.littlera.state;
        return {
          link: read("#kin-link [data-part=link-numeric]"), tool: read("#kin-tool [data-part=tool-matrix]"), tau: JSON.parse(document.querySelector("#dyn-body [data-part=tau] [data-si]").dataset.si),
          blocks: [...document.querySelectorAll("#dyn-body .eq")].map((b) => JSON.parse(b.dataset.value)),
          fk: window.littlera.robot.fk(s.q), rne: window.littlera.robot.rne(s.q, s.qd, s.qdd, {}),
        };
      });
      const zh = await numbers();
      sameNumbers(zh.link, zh.fk.links[3], "3T4");
      sameNumbers(zh.tool, zh.fk.tool, "0Ttool");
      sameNumbers(zh.tau, zh.rne.tau, "tau");
      sameNumbers(zh.blocks, zh.rne.steps.filter((e) => e.pass === "inward" && e.link === 3).map((e) => e.value), "step 8");
      // An IK answer in Chinese, then the same answer in English after the switch.
      await page.locator("#ik-body [data-ik=x]").fill("1000");
      await page.getByRole("button", { name: "求解" }).click();
      assert.match(await page.locator("#ik-body [data-part=ik-status]").textContent(),
        /^此位姿超出 littlera 的工作空间（或其关节限位）；显示最接近的位姿，偏差 \d+\.\d mm、\d+\.\d°。$/);
      await page.evaluate(() => window.scrollTo(0, 0));
      await settle(page);
      if (backend === "webgpu") await page.screenshot({ path: `${ART}zh-CN-page.png` });
      await page.screenshot({ path: `${ART}${backend}-9-zh-CN-full.png`, fullPage: true });
      const before = await page.evaluate(() => structuredClone(window.littlera.state));
      const shownBefore = await numbers();

      await page.getByRole("button", { name: "English" }).click();
      assert.equal(await page.evaluate(() => document.documentElement.lang), "en");
      assert.deepEqual((await texts("h2")).map((x) => x.trim()),
        ["Joints", "Exercise", "Model", "Kinematics", "Inverse kinematics", "Motion over time", "Dynamics: Newton-Euler", "Control: the arm under a controller"]);
      assert.equal(await page.locator("#dyn-body [data-part=step-title]").textContent(), "Step 8 of 10: inward, link 3");
      assert.equal(await page.locator("#ik-body [data-ik=x]").inputValue(), "1000");
      assert.match(await page.locator("#ik-body [data-part=ik-status]").textContent(),
        /^This pose is out of littlera's reach \(or of its joint limits\); nearest pose shown, \d+\.\d mm and \d+\.\d° off\.$/);
      assert.equal(await page.locator("#ik-body [data-part=ik-status]").getAttribute("data-status"), "nearest");
      assert.equal(await page.locator("#lessons-link").getAttribute("href"), "lessons/en/index.html");
      await settle(page);
      assert.ok((await texts("#view .labels .label-frame")).includes("{tool}"));
      const after = await page.evaluate(() => structuredClone(window.littlera.state));
      assert.deepEqual({ ...after, lang: null }, { ...before, lang: null }, "the state is kept");
      assert.equal(after.lang, "en");
      const shownAfter = await numbers();
      sameNumbers(shownAfter.tau, shownBefore.tau, "tau after the switch");
      sameNumbers(shownAfter.tau, shownAfter.rne.tau, "tau after the switch is arm.rne's");
      sameNumbers(shownAfter.tool, shownAfter.fk.tool, "0Ttool after the switch");

      // The chosen language travels in the link: a 简体中文 link opens in Chinese in an English browser.
      await page.getByRole("button", { name: "简体中文" }).click();
      assert.equal(await page.locator("#dyn-body [data-part=step-title]").textContent(), "第 8 步（共 10 步）：向内递推，连杆 3");
      const link = await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => ok(location.href))));
      assert.match(link, /&lang=zh-CN/);
      await page.close();
      const { page: b, errors: errorsB } = await openPage(browser, link, { locale: "en-US" });
      assert.equal(await b.evaluate(() => document.documentElement.lang), "zh-CN");
      assert.deepEqual((await b.locator("h2").allTextContents()).map((x) => x.trim()), headings);
      await b.close();
      assert.deepEqual([...errors, ...errorsB], []);
    });

    for (const vp of VIEWPORTS) {
      test(`the shared checks at ${vp.width}x${vp.height}: no overflow, labels apart and inside, focus ring, theme, axe-core`, async () => {
        const target = { kind: "page" };
        const { page, errors } = await openPage(browser, server.url + MOVING, { width: vp.width, height: vp.height });
        await framesAtLeast(page, 1);
        await settle(page);
        await assertNoHorizontalOverflow(page, `page ${vp.name}`);
        // The view comes first on a phone; on a desktop the view's column fits the window.
        const layout = await page.evaluate(() => {
          const v = document.querySelector("#view").getBoundingClientRect();
          const p = document.querySelector("#panels").getBoundingClientRect();
          const col = document.querySelector("#view-column");
          return { viewBottom: v.bottom, panelsTop: p.top, sticky: getComputedStyle(col).position,
            colHeight: col.getBoundingClientRect().height, scroll: col.scrollHeight, client: col.clientHeight };
        });
        if (vp.name === "phone") {
          assert.ok(layout.viewBottom <= layout.panelsTop, "the view comes before the panels");
          assert.equal(layout.sticky, "static", "nothing sticks on a phone");
        } else {
          assert.equal(layout.sticky, "sticky");
          assert.ok(layout.colHeight <= vp.height, `the view's column fits the window (${layout.colHeight} px)`);
          assert.ok(layout.scroll <= layout.client + 1, `everything in it shows, the last joint's row too (${layout.scroll} > ${layout.client})`);
        }
        // Labels at steps of both passes (step 1 is where they collided).
        let count = 0;
        for (const s of [1, 2, 5, 6, 10]) {
          await page.evaluate((k) => window.littlera.set({ step: k }), s);
          await settle(page);
          count += await assertLabelsApart(page, target, `page ${vp.name} step ${s}`);
        }
        assert.ok(count > 30, `${count} labels placed over 5 steps`);
        await page.evaluate(() => window.scrollTo(0, 0));
        await settle(page);
        await page.screenshot({ path: `${ART}${backend}-page-${vp.name}.png` });
        await assertFocusRing(page, target, `page ${vp.name}`);
        await assertTheme(page, target, "light", `page ${vp.name} light`);
        await assertAxeClean(page, `page ${vp.name} light`);
        await page.locator("#theme").selectOption("dark");
        await settle(page);
        await assertTheme(page, target, "dark", `page ${vp.name} dark`);
        await page.screenshot({ path: `${ART}${backend}-page-${vp.name}-dark.png` });
        await assertAxeClean(page, `page ${vp.name} dark`);
        assert.deepEqual(errors, []);
        await page.close();
      });
    }

    test("links: compact for an edited arm, tampered or cut links said and never half-applied, the step from 1", logicOnly(backend), async () => {
      const { page, errors } = await openPage(browser, `${server.url}#model=ur5e&q=0,-60,90,-30,90,0`);
      // An edited 6-joint arm: every mass changed, so the model must travel whole.
      const link = await page.evaluate(async () => {
        const m = window.littlera.robot.model();
        m.name = "my ur5e";
        m.links.forEach((l, i) => { l.mass += 0.1 * (i + 1); });
        const robot = window.littlera.mod.Robot.fromJson(JSON.stringify(m));
        const json = document.querySelector("#model-body [data-part=model-json]");
        json.value = robot.toJson();
        document.querySelector("#model-body [data-action=import-json]").click();
        // The model is packed asynchronously (CompressionStream): wait for the hash
        // to hold it, as long as a loaded machine needs.
        for (let k = 0; k < 200 && !/&m=/.test(location.hash); k++) {
          await new Promise((ok) => setTimeout(ok, 50));
        }
        await new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
        return location.href;
      });
      const hash = new URL(link).hash;
      assert.match(hash, /&m=[A-Za-z0-9_-]+&/, "the model packed");
      assert.ok(hash.length < 1600, `the link's hash is ${hash.length} characters`);
      writeFileSync(`${ART}link-sizes-${backend}.json`, `${JSON.stringify({ customUr5eHashChars: hash.length }, null, 2)}\n`);
      await page.close();
      // The link restores the edited arm.
      const { page: b } = await openPage(browser, link);
      assert.equal(await b.evaluate(() => window.littlera.robot.name), "my ur5e");
      assert.equal(await b.evaluate(() => window.littlera.state.model), "custom");
      assert.equal(await b.locator("#link-message").isHidden(), true, "a whole link says nothing");
      await b.close();
      // Cut inside the packed model: nothing of the link is applied, and it is said.
      const cutModel = link.slice(0, link.indexOf("&m=") + 40);
      const { page: c } = await openPage(browser, cutModel);
      assert.equal(await c.evaluate(() => window.littlera.robot.name), "littlera");
      assert.match(await c.locator("#link-message").textContent(), /model could not be read .*nothing of the link was applied/);
      await c.close();
      // A field cut short: q = "1,2" is left out whole, and named.
      const { page: d } = await openPage(browser, `${server.url}#v=2&model=littlera&q=1,2&step=3`);
      assert.deepEqual(await d.evaluate(() => window.littlera.state.q), [0, 0, 0, 0, 0]);
      assert.equal(await d.evaluate(() => window.littlera.state.step), 3, "step counts from 1");
      assert.equal(await d.locator("#dyn-body [data-part=step-title]").textContent(), "Step 3 of 10: outward, link 3");
      assert.match(await d.locator("#link-message").textContent(), /q: 2 values but littlera has 5 joints; ignored/);
      await d.close();
      // Cut after a field: the check says so.
      const whole = await (async () => {
        const { page: e } = await openPage(browser, `${server.url}#v=2&model=littlera&q=10,20,30,40,50&step=6`);
        const h = await e.evaluate(() => location.href);
        await e.close();
        return h;
      })();
      const { page: f } = await openPage(browser, whole.slice(0, whole.indexOf("&view=")));
      assert.match(await f.locator("#link-message").textContent(), /cut short or changed/);
      assert.equal(await f.evaluate(() => window.littlera.state.step), 6);
      await f.close();
      assert.deepEqual(errors, []);
    });

    test("the camera frames every new arm; an absurd entry is refused with its range; units and the slider steps", async () => {
      const { page, errors } = await openPage(browser, `${server.url}#model=puma560`);
      // Every frame of the arm on screen after each preset, whatever came before.
      for (const name of ["ur5e", "panda", "planar2r", "stanford", "littlera"]) {
        await page.locator("#model-body [data-action=preset]").selectOption(name);
        await settle(page);
        const off = await page.evaluate(() => {
          const { w, h } = window.littlera.viewSize();
          return window.littlera.viewer.labels().filter((l) => l.kind === "frame" && (l.x < 0 || l.y < 0 || l.x > w || l.y > h))
            .map((l) => `${l.text} at ${Math.round(l.x)},${Math.round(l.y)}`);
        });
        assert.deepEqual(off, [], `${name}: frames outside the view`);
        await page.locator("#view canvas").screenshot({ path: `${ART}${backend}-framed-${name}.png` });
      }
      // A joint move that takes the arm away, and the one button that brings it back.
      await page.evaluate(() => window.littlera.viewer.zoom(0.2));
      await page.locator("#view .frame-button").click();
      await settle(page);
      const camera = await page.evaluate(() => window.littlera.state.camera[2]);
      assert.ok(camera > 0.3, `framed again (distance ${camera} m)`);
      // a = 1e9 mm is refused, with the range in the unit it was typed in.
      const a = page.locator('[data-place="joints[1].a"]');
      await a.fill("1e9");
      await a.press("Enter");
      assert.match(await page.locator('[data-place="joints[1].a"] + .cell-message').textContent(),
        /^joints\[1\]\.a: 1e9 mm is outside −1000000 to 1000000 mm/);
      assert.equal(await page.evaluate(() => window.littlera.state.model), "littlera", "not applied");
      // A limit typed in degrees is reported in degrees.
      const lower = page.locator('[data-place="joints[0].lower"]');
      await a.fill("20");
      await lower.fill("200");
      await lower.press("Enter");
      assert.match(await page.locator('[data-place="joints[0].lower"] + .cell-message').textContent(), /lower limit 200° is above the upper limit 170°/);
      await lower.fill("-170");
      await lower.press("Enter");
      // SI: the legend's grid in m.
      await page.locator("#units-si").check();
      await settle(page);
      assert.match(await page.locator("#view .legend").textContent(), /Grid 0\.05 m\./);
      await page.locator("#units-si").uncheck();
      await settle(page);
      assert.match(await page.locator("#view .legend").textContent(), /Grid 50 mm\./);
      // The slider: 1° an arrow key, 10° with Shift.
      await page.locator("#q-1").focus();
      await page.keyboard.press("ArrowRight");
      assert.equal(Math.round(await page.evaluate(() => window.littlera.state.q[1] * 180 / Math.PI) * 1e6) / 1e6, 1);
      await page.keyboard.press("Shift+ArrowRight");
      assert.equal(Math.round(await page.evaluate(() => window.littlera.state.q[1] * 180 / Math.PI) * 1e6) / 1e6, 11);
      // A prismatic joint's tau is a force, in N (the Stanford arm's joint 3, inward step 10 of 12).
      await page.locator("#model-body [data-action=preset]").selectOption("stanford");
      await page.evaluate(() => window.littlera.set({ step: 10 }));
      assert.equal(await page.locator('#dyn-body .eq[data-quantity="tau"] tr.total .unit').textContent(), "N");
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("IK: the PUMA's 8 branches counted, no branch twice, the target marked in the view", async () => {
      const { page, errors } = await openPage(browser, `${server.url}#model=puma560&q=10,-40,20,30,40,50`);
      await page.locator("#ik-body [data-action=ik-mode]").selectOption("pose");
      await page.getByRole("button", { name: "Use the tool's pose" }).click();
      const before = await stableShot(page);
      await page.getByRole("button", { name: "Solve" }).click();
      assert.equal(await page.locator("#ik-body [data-part=ik-status]").getAttribute("data-status"), "reached");
      assert.match(await page.locator("#ik-body [data-part=ik-branches]").textContent(), /^The closed form has 8 branches for this target; \d within the joint limits\.$/);
      const target = await page.evaluate(() => window.littlera.state.target);
      assert.equal(target.mode, "pose");
      const after = await stableShot(page, `${backend}-ik-target.png`);
      assert.ok(countDiff(before, after) > 100, "the target's marker is drawn");
      assert.ok((await page.locator("#view .labels .label-target").count()) === 1, "and named");
      // Position only: every solution listed once.
      await page.locator("#ik-body [data-action=ik-mode]").selectOption("position");
      await page.getByRole("button", { name: "Solve" }).click();
      const solutions = await page.locator("#ik-body [data-part=ik-solutions] li .q").allTextContents();
      assert.equal(new Set(solutions).size, solutions.length, `duplicates in ${solutions.join(" | ")}`);
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("measures: first-load download, time to first frame, frame time while dragging", async () => {
      server.log.length = 0;
      const { page, errors } = await openPage(browser, server.url + MOVING.replace("step=0", "step=7"));
      await framesAtLeast(page, 1);
      await page.waitForFunction(() => window.littlera.perf.firstFrame !== undefined);
      // The first load: what the page fetched to show its first frame, i.e. every
      // request the browser began before that frame (its resource timings; the
      // panels' code follows the frame). `withPanels`: with what the page
      // fetched until it was ready (the panels drawn), reported beside it.
      await page.waitForFunction(() => window.littlera.ready === true);
      const before = new Set(await page.evaluate(() => [
        "/",
        ...performance.getEntriesByType("resource")
          .filter((e) => e.startTime <= window.littlera.perf.firstFrame)
          .map((e) => new URL(e.name).pathname),
      ]));
      const gz = (file) => gzipSync(readFileSync(file), { level: 9 }).length;
      const first = server.log.filter((r) => before.has(r.path));
      const files = first.map((r) => ({ path: r.path, bytes: r.bytes }));
      const total = first.reduce((s, r) => s + gz(r.file), 0);
      const withPanels = server.log.reduce((s, r) => s + gz(r.file), 0);
      const wasm = server.log.filter((r) => r.path.endsWith(".wasm")).map((r) => r.path);
      assert.deepEqual(wasm, [backend === "webgpu" ? "/pkg/littlera_bg.wasm" : "/pkg-webgl/littlera_bg.wasm"]);
      assert.ok(files.some((f) => f.path.endsWith("littlera_bg.wasm")), "the wasm is in the first load");
      if (backend === "webgpu") assert.ok(total < 300 * 1024, `first load ${total} bytes gzip`);

      // Drag joint 2's slider across with the mouse, every overlay on: 120 pointer
      // moves sent as fast as the browser takes them; the page times its own frames.
      await stableShot(page);
      const box = await page.locator("#q-1").boundingBox();
      const y = box.y + box.height / 2;
      const start = await page.evaluate(() => (window.littlera.perf.dragStart = window.littlera.frames));
      const t0 = await page.evaluate(() => performance.now());
      await page.mouse.move(box.x + 2, y);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width - 2, y, { steps: 120 });
      await page.mouse.up();
      await page.waitForFunction(() => !window.littlera.viewer.needsRender);
      const perf = await page.evaluate((since) => {
        const st = window.littlera.stats;
        const sorted = (a) => [...a].sort((x, y) => x - y);
        const median = (a) => sorted(a)[Math.floor(a.length / 2)];
        const p95 = (a) => sorted(a)[Math.min(a.length - 1, Math.floor(a.length * 0.95))];
        const k = window.littlera.frames - window.littlera.perf.dragStart;
        const upd = window.littlera.perf.updates.slice(-k);
        const ren = st.renderMs.slice(-k);
        const gaps = st.intervals.slice(-(k - 1));
        return {
          firstFrameMs: window.littlera.perf.firstFrame, moduleReadyMs: window.littlera.perf.moduleReady,
          triangles: window.littlera.viewer.triangles, samples: window.littlera.viewer.samples,
          canvas: [window.littlera.viewer.ratio, document.querySelector("#canvas").width, document.querySelector("#canvas").height],
          framesWhileDragging: k, dragMs: performance.now() - since,
          updateMs: { median: median(upd), p95: p95(upd) }, renderCallMs: { median: median(ren), p95: p95(ren) },
          frameIntervalMs: { median: median(gaps), p95: p95(gaps) },
        };
      }, t0);
      assert.ok(perf.framesWhileDragging >= 5, `${perf.framesWhileDragging} frames while dragging`);
      void start;
      const report = { backend, firstLoadGzipBytes: total, withPanelsGzipBytes: withPanels, files, ...perf };
      writeFileSync(`${ART}perf-${backend}.json`, `${JSON.stringify(report, null, 2)}\n`);
      console.log(`perf ${backend}: ${JSON.stringify(report)}`);
      assert.deepEqual(errors, []);
      await page.close();
    });
  });
}

describe("the page without WebGPU or WebGL", () => {
  test("shows why there is no view, and every panel still works", async () => {
    const server = await serve(WEB);
    const browser = await launch("none");
    try {
      const { page } = await openPage(browser, `${server.url}#model=littlera&q=15,50,-35,25,40&step=3`);
      const message = page.locator("#view .message");
      assert.equal(await message.isVisible(), true);
      assert.match(await message.textContent(), /^The 3D view cannot start in this browser \(.+\)\. Every panel still works/);
      assert.equal(await page.locator("#view .badge").textContent(), "No 3D view");
      // The panels: numbers, the stepper, a slider.
      assert.equal(await page.locator("#dyn-body [data-part=step-title]").textContent(), "Step 4 of 10: outward, link 4");
      await page.getByRole("button", { name: "Next step" }).click();
      assert.equal(await page.locator("#dyn-body [data-part=step-title]").textContent(), "Step 5 of 10: outward, link 5");
      const before = await page.locator("#kin-tool [data-part=tool-position]").textContent();
      await page.locator("#q-0").focus();
      await page.keyboard.press("PageUp");
      assert.notEqual(await page.locator("#kin-tool [data-part=tool-position]").textContent(), before);
      await page.screenshot({ path: `${ART}none-no-view.png` });
      await page.close();
    } finally {
      await browser.close();
      await server.close();
    }
  });
});
