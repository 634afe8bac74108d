// <littlera-arm> in a real browser: Debian's Chromium driven by Playwright, on
// WebGPU (SwiftShader) and on WebGL2 (WebGPU off), as tests/browser/page/ does. Pixels are
// counted in screenshots of each widget's 3D view with the HTML overlays hidden;
// numbers are read from the widgets' shadow DOM and compared with the JS API.
// Screenshots go to test-artifacts/widget-*.png, measurements to
// test-artifacts/widget-perf-*.json.
//
//   node --test --test-concurrency=1 tests/browser/widget/    (make test-widget builds first)

import { after, before, describe, test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, writeFileSync } from "node:fs";
import { gzipSync } from "node:zlib";

import { BACKENDS, launch, logicOnly } from "../lib/chromium.js";
import { serve, serveWidget } from "../lib/server.js";
import { armPixels, countDiff, open, reveal, settle, viewShot, widgetShot } from "../lib/widget.js";
import { VIEWPORTS, assertAxeClean, assertFocusRing, assertLabelsApart, assertNoHorizontalOverflow, assertTheme, axeViolations } from "../lib/checks.js";
import { ART, WEB } from "../lib/paths.js";

const DEMO = ["arm1", "arm2", "arm3", "arm4", "arm5", "arm6", "arm7", "arm8", "arm9"];
/** A widget's 3D view counts as drawn with at least this share of arm pixels. */
const MIN_ARM_SHARE = 0.004;

const shadowText = (page, sel) => page.locator(sel).evaluate((e) => e.shadowRoot.textContent);
const part = (page, sel, name) => page.locator(sel).evaluate((e, n) => e.shadowRoot.querySelector(`[data-part="${n}"]`)?.textContent ?? null, name);

function assertDrawn(img, what) {
  const share = armPixels(img) / (img.width * img.height);
  assert.ok(share >= MIN_ARM_SHARE, `${what}: ${(share * 100).toFixed(2)} % arm pixels, expected a drawn arm`);
}

/** Console errors other than the ones a test expects. */
const unexpected = (errors, allowed = []) => errors.filter((e) => !allowed.some((re) => re.test(e)));

/** gzip -9 sizes of what a page server logged, by kind. */
function downloads(log) {
  const out = { files: 0, raw: 0, gzip: 0, wasmGzip: 0, byKind: {} };
  for (const entry of log) {
    if (!entry.file) continue;
    const body = readFileSync(entry.file);
    const gz = gzipSync(body, { level: 9 }).length;
    const kind = entry.path.endsWith(".wasm") ? "wasm" : entry.path.split(".").pop();
    out.files += 1;
    out.raw += body.length;
    out.gzip += gz;
    out.byKind[kind] = (out.byKind[kind] || 0) + gz;
    if (kind === "wasm") out.wasmGzip += gz;
  }
  return out;
}

/** A page of `k` small widgets (more than Chromium's WebGL contexts per page when k > 16). */
function manyWidgets(k, script) {
  const arms = Array.from({ length: k }, (_, i) =>
    `<littlera-arm id="m${i + 1}" q="${(i * 17) % 90 - 45} 30 -45 20 0" view="frames" joint="${(i % 5) + 1}" height="150"></littlera-arm>`).join("\n");
  return `<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,">
    <title>${k} widgets</title><script type="module" src="${script}"></script>
    <style>body{margin:0} littlera-arm{display:block;width:300px;float:left;margin:4px}</style></head>
    <body>${arms}</body></html>`;
}

const perf = {};
/** No test may hang the suite: each gets minutes, the lessons a few more. */
const T = { timeout: 180_000 };

for (const backend of BACKENDS) {
  describe(`the widget on ${backend}`, () => {
    let server;
    let browser;
    perf[backend] = {};
    before(async () => {
      server = await serve(WEB);
      browser = await launch(backend);
    });
    after(async () => {
      await browser?.close();
      await server?.close();
      writeFileSync(`${ART}widget-perf-${backend}.json`, `${JSON.stringify(perf[backend], null, 2)}\n`);
    });

    test("a page with 9 widgets: each starts when scrolled into view and draws; one wasm download", T, async () => {
      server.log.length = 0;
      const { page, errors, warnings } = await open(browser, `${server.url}widget/demo.html`, { height: 800 });
      const first = await reveal(page, "#arm1");
      assert.equal(first.backend, backend, "the widget draws with the browser's backend");
      // Far below the fold, the last widgets have not started: nothing computed, nothing drawn.
      const below = await page.evaluate(() => ["arm7", "arm8"].map((id) => {
        const el = document.getElementById(id);
        return { started: el.started, frames: el.frames };
      }));
      assert.deepEqual(below, [{ started: false, frames: 0 }, { started: false, frames: 0 }], "widgets off screen wait");
      const stats0 = await page.evaluate(() => ({ ...customElements.get("littlera-arm").stats }));

      for (const [k, id] of DEMO.entries()) {
        const r = await reveal(page, `#${id}`);
        assert.ok(!r.error, `#${id}: ${r.error}`);
        const img = await viewShot(page, `#${id}`, `widget-${backend}-demo-${k + 1}-view.png`);
        assertDrawn(img, `#${id}`);
        await widgetShot(page, `#${id}`, `widget-${backend}-demo-${k + 1}.png`);
      }
      const stats = await page.evaluate(() => ({ ...customElements.get("littlera-arm").stats, drawMs: undefined }));
      assert.equal(stats.moduleLoads, 1, "the module is instantiated once");
      assert.equal(stats.viewersCreated, 1, "one viewer (one GPU context) for all eight widgets");
      const wasm = server.log.filter((e) => e.path.endsWith(".wasm"));
      assert.equal(wasm.length, 1, `one wasm download: ${wasm.map((e) => e.path).join(", ")}`);
      assert.equal(wasm[0].path, backend === "webgpu" ? "/pkg/littlera_bg.wasm" : "/pkg-webgl/littlera_bg.wasm");
      assert.deepEqual(unexpected(errors), [], "no console errors");
      assert.ok(!warnings.some((w) => /too many active webgl contexts/i.test(w)), "no WebGL context was dropped");

      // Off screen, a widget does not draw; back on screen, it does.
      const off = await page.evaluate(() => {
        const el = document.getElementById("arm1");
        const f = el.frames;
        el.setAttribute("q", "0 60 -30 0 0");
        return f;
      });
      await page.evaluate(() => new Promise((ok) => {
        let k = 0;
        const tick = () => (++k >= 10 ? ok() : requestAnimationFrame(tick));
        requestAnimationFrame(tick);
      }));
      assert.equal(await page.evaluate(() => document.getElementById("arm1").frames), off, "no frame while off screen");
      await page.locator("#arm1").scrollIntoViewIfNeeded();
      await page.waitForFunction((f) => document.getElementById("arm1").frames > f, off);

      // Responsiveness: a key on a slider until the widget's next frame is on screen.
      await page.locator("#arm2").scrollIntoViewIfNeeded();
      await settle(page, "#arm2");
      const latencies = [];
      for (let k = 0; k < 5; k++) {
        await page.evaluate(() => {
          const el = document.getElementById("arm2");
          window.__latency = null;
          const f0 = el.frames;
          window.addEventListener("keydown", (e) => {
            const t0 = e.timeStamp;
            const check = () => (el.frames > f0
              ? requestAnimationFrame(() => { window.__latency = performance.now() - t0; })
              : requestAnimationFrame(check));
            check();
          }, { once: true, capture: true });
        });
        await page.locator("#arm2 input[type=range]").nth(1).focus();
        await page.keyboard.press("ArrowRight");
        await page.waitForFunction(() => window.__latency !== null);
        latencies.push(await page.evaluate(() => window.__latency));
      }
      const longTasks = await page.evaluate(() => window.__longTasks);
      perf[backend].demo = {
        firstWidgetFrameMs: Math.round(stats0.firstFrameAt),
        moduleReadyMs: Math.round(stats0.moduleReadyAt),
        viewerCreatedMs: Math.round(stats0.viewerCreatedAt),
        download: downloads(server.log),
        medianDrawMs: median(await page.evaluate(() => customElements.get("littlera-arm").stats.drawMs)),
        keyToFrameMs: latencies.map(Math.round),
        longTasksOver50Ms: longTasks.length,
        longestTaskMs: Math.round(Math.max(0, ...longTasks)),
      };
      await page.close();
    });

    for (const vp of VIEWPORTS) {
      test(`the shared checks at ${vp.width}x${vp.height}: no overflow, labels apart and inside, focus ring, theme, axe-core`, T, async () => {
        const { page, errors } = await open(browser, `${server.url}widget/demo.html`, { width: vp.width, height: vp.height });
        for (const id of DEMO) {
          const r = await reveal(page, `#${id}`);
          assert.ok(!r.error, `#${id}: ${r.error}`);
          await assertLabelsApart(page, { kind: "widget", sel: `#${id}` }, `widget #${id} ${vp.name}`);
          if (["arm1", "arm4", "arm9"].includes(id)) await widgetShot(page, `#${id}`, `widget-${backend}-${vp.name}-${id}.png`);
        }
        await assertNoHorizontalOverflow(page, `widget demo ${vp.name}`);
        // The Newton-Euler widget at steps of both passes: its labels stay apart.
        await reveal(page, "#arm4");
        for (const s of [1, 3, 5, 6, 10]) {
          const f = await page.evaluate((k) => {
            const el = document.getElementById("arm4");
            const frames = el.frames;
            el.setAttribute("step", String(k));
            return frames;
          }, s);
          await page.waitForFunction((n) => document.getElementById("arm4").frames > n, f);
          await settle(page, "#arm4");
          await assertLabelsApart(page, { kind: "widget", sel: "#arm4" }, `widget #arm4 ${vp.name} step ${s}`);
        }
        await reveal(page, "#arm2");
        await assertFocusRing(page, { kind: "widget", sel: "#arm2" }, `widget ${vp.name}`);
        await assertTheme(page, { kind: "widget", sel: "#arm2" }, "light", `widget #arm2 ${vp.name}`);
        await reveal(page, "#arm9");
        await assertTheme(page, { kind: "widget", sel: "#arm9" }, "dark", `widget #arm9 (theme="dark") ${vp.name}`);
        await assertAxeClean(page, `widget demo ${vp.name}`);
        assert.deepEqual(unexpected(errors), []);
        await page.close();
      });
    }

    test("theme=\"auto\" follows the page: mdBook's coal, navy and ayu, the page's color-scheme", T, async () => {
      const { page, errors } = await open(browser, `${server.url}book/littlera.html`);
      const sel = "littlera-arm";
      await page.evaluate(() => { document.querySelector("littlera-arm").id = "first"; });
      await reveal(page, "#first");
      await assertTheme(page, { kind: "widget", sel: "#first" }, "light", "in mdBook's light theme");
      for (const dark of ["coal", "navy", "ayu"]) {
        await page.evaluate((c) => {
          const html = document.documentElement;
          html.classList.remove("light", "coal", "navy", "ayu", "rust");
          html.classList.add(c);
        }, dark);
        await page.waitForFunction(() => document.querySelector("#first").shadowRoot.querySelector(".box").dataset.theme === "dark");
        await settle(page, "#first");
        await assertTheme(page, { kind: "widget", sel: "#first" }, "dark", `in mdBook's ${dark} theme`);
      }
      await widgetShot(page, "#first", `widget-${backend}-in-coal-book.png`);
      await page.evaluate(() => {
        const html = document.documentElement;
        html.classList.remove("ayu");
        html.classList.add("light");
      });
      await page.waitForFunction(() => document.querySelector("#first").shadowRoot.querySelector(".box").dataset.theme === "light");
      void sel;
      // Another page, dark by its CSS color-scheme.
      const site = await serveWidget({
        mounts: { "/": WEB },
        pages: { "/dark.html": `<!DOCTYPE html><html lang="en" style="color-scheme: dark"><head><meta charset="utf-8"><title>dark</title>
          <link rel="icon" href="data:,"><script type="module" src="/widget/littlera-widget.js"></script></head>
          <body><h1>A dark page</h1><littlera-arm id="d" view="fk"></littlera-arm></body></html>` },
      });
      try {
        const { page: p2, errors: e2 } = await open(browser, `${site.url}/dark.html`);
        await reveal(p2, "#d");
        await assertTheme(p2, { kind: "widget", sel: "#d" }, "dark", "on a page whose color-scheme is dark");
        assert.deepEqual(unexpected(e2), []);
        await p2.close();
      } finally {
        await site.close();
      }
      assert.deepEqual(unexpected(errors), []);
      await page.close();
    });

    test("attributes change the widget at run time", T, async () => {
      const { page, errors } = await open(browser, `${server.url}widget/demo.html`);
      await reveal(page, "#arm1");
      const before0 = await viewShot(page, "#arm1");
      assert.match(await part(page, "#arm1", "dh-row"), /α₃ = −180\.0°, a₃ = 95\.0 mm, θ₄ = 20\.0° − 90\.0° = −70\.0°/);

      const change = async (attrs, label) => {
        const f = await page.evaluate((a) => {
          const el = document.getElementById("arm1");
          const frames = el.frames;
          for (const [k, v] of Object.entries(a)) el.setAttribute(k, v);
          return frames;
        }, attrs);
        await page.waitForFunction((n) => document.getElementById("arm1").frames > n, f);
        await settle(page, "#arm1");
        return viewShot(page, "#arm1", `widget-${backend}-attr-${label}.png`);
      };
      const moved = await change({ q: "0 60 -30 0 0" }, "q");
      assert.ok(countDiff(before0, moved) > 500, "q moves the arm");
      const joint2 = await change({ joint: "2" }, "joint");
      assert.ok(countDiff(moved, joint2) > 200, "joint shows another construction");
      assert.match(await part(page, "#arm1", "dh-row"), /^α₁ = 90\.0°, a₁ = 20\.0 mm, θ₂ = 60\.0°/);

      await change({ view: "rne", step: "3", controls: "all" }, "rne");
      const quantities = await page.locator("#arm1").evaluate((e) =>
        [...e.shadowRoot.querySelectorAll(".eq")].map((s) => `${s.dataset.quantity}@${s.dataset.link}`));
      assert.deepEqual(quantities, ["omega", "v", "vc", "omegadot", "vdot", "vcdot", "F", "N"].map((q) => `${q}@3`));
      assert.equal(await page.locator("#arm1 input[type=range]").count(), 5, "controls=all has the sliders");
      assert.match(await part(page, "#arm1", "step-title"), /Step 3 of 10: outward, link 3/);
      // The velocities drawn too (issue 17): v at frame 3's origin, v_C at C3, in the legend with their scale.
      const labelText = () => page.locator("#arm1").evaluate((e) => [...e.shadowRoot.querySelectorAll(".labels .label")].map((l) => l.textContent));
      let texts = await labelText();
      assert.ok(texts.some((x) => /^³v₃ [\d.]+ m\/s$/.test(x)) && texts.some((x) => /^³vC₃ [\d.]+ m\/s$/.test(x)), texts.join(" | "));
      const legend = await page.locator("#arm1").evaluate((e) => [...e.shadowRoot.querySelectorAll(".legend li")].map((li) => li.dataset.quantity));
      assert.deepEqual(legend, ["omega", "v", "vc", "omegadot", "vdot", "vcdot", "F", "N"]);
      // The sliders set q_i, and say which D-H variable it drives.
      assert.match(await page.locator("#arm1").evaluate((e) => e.shadowRoot.querySelector('label[for$="q-3"]').textContent),
        /q₄ Joint 4 angle\s*\(θ₄ = q₄ − 90\.0°\)/);
      // At rest with the arm straight up, tau1 is rounding noise (-6.16e-33): it reads 0.
      await change({ q: "0 0 0 0 0", qd: "0 0 0 0 0", qdd: "0 0 0 0 0", step: "10" }, "rne-rest");
      texts = await labelText();
      assert.ok(texts.includes("τ₁ = 0 N·m"), texts.join(" | "));
      assert.ok(!texts.some((x) => /e[−-]\d/.test(x)), texts.join(" | "));
      await change({ q: "0 60 -30 0 0", step: "3" }, "rne-back");

      await change({ lang: "zh-CN" }, "lang");
      assert.match(await part(page, "#arm1", "step-title"), /第 3 步（共 10 步）：向外递推，连杆 3/);
      await change({ units: "rad", view: "fk", lang: "en" }, "units");
      assert.match(await part(page, "#arm1", "tool-point"), /^\(−?\d\.\d{4}, 0\.0000, −?\d\.\d{4}\) m$/, "units=rad shows metres");

      await change({ model: "puma560", q: "0 -0.5 0.5 0 0.6 0", height: "240" }, "model");
      assert.equal(await page.locator("#arm1 input[type=range]").count(), 6, "the PUMA has six sliders");
      const box = await page.locator("#arm1 canvas").boundingBox();
      assert.equal(Math.round(box.height), 240, "height is the view's height in px");
      const tool = await page.locator("#arm1").evaluate((e) => {
        const t = e.robot.fk(e.q).tool;
        return [t[3], t[7], t[11]];
      });
      const shown = JSON.parse(await page.locator("#arm1").evaluate((e) => e.shadowRoot.querySelector('[data-part="tool-point"]').dataset.si));
      assert.deepEqual(shown, tool, "the readout is el.robot's forward kinematics");
      assert.equal(await page.evaluate(() => document.getElementById("arm1").robot.name), "puma560");

      // A bad attribute is reported in the widget, and the last good state stays.
      await page.evaluate(() => document.getElementById("arm1").setAttribute("q", "1 2 3"));
      await page.waitForFunction(() => /3 entries but puma560 has 6 joints/.test(
        document.getElementById("arm1").shadowRoot.querySelector(".note").textContent));
      assert.deepEqual(unexpected(errors), []);
      await page.close();
    });

    test("`change` fires when a slider moves; setJoints and el.robot", { ...T, ...logicOnly(backend) }, async () => {
      const { page, errors } = await open(browser, `${server.url}widget/demo.html`);
      await reveal(page, "#arm2");
      await page.evaluate(() => {
        window.__changes = [];
        document.getElementById("arm2").addEventListener("change", (e) => window.__changes.push(e.detail));
      });
      const before0 = await viewShot(page, "#arm2");
      const slider = page.locator("#arm2 input[type=range]").nth(1);
      await slider.focus();
      for (let k = 0; k < 12; k++) await page.keyboard.press("ArrowRight");
      await page.waitForFunction(() => window.__changes.length === 12);
      const changes = await page.evaluate(() => window.__changes);
      const last = changes.at(-1);
      assert.equal(last.source, "slider");
      assert.ok(Math.abs(last.q[1] - (12 * Math.PI) / 180) < 1e-9, `q[1] after 12 steps of 1°: ${last.q[1]}`);
      assert.deepEqual(last.q.filter((_, i) => i !== 1), [0, 0, 0, 0]);
      assert.equal(await slider.getAttribute("aria-valuetext"), "12 °");
      assert.equal(await page.locator("#arm2 input[type=number]").nth(1).inputValue(), "12");
      await settle(page, "#arm2");
      const after0 = await viewShot(page, "#arm2", `widget-${backend}-slider-moved.png`);
      assert.ok(countDiff(before0, after0) > 500, "the arm moved in the picture");

      // Typing a value outside the limits: clamped, and said so in the field.
      const field = page.locator("#arm2 input[type=number]").nth(1);
      await field.fill("500");
      await field.press("Tab");
      await page.waitForFunction(() => Math.abs(window.__changes.at(-1).q[1] - (210 * Math.PI) / 180) < 1e-9);
      assert.equal(await field.inputValue(), "210");

      // setJoints (SI) moves the widget and fires no `change`; el.robot is the JS API.
      const n = await page.evaluate(() => window.__changes.length);
      await reveal(page, "#arm3");
      await page.evaluate(() => document.getElementById("arm3").setJoints([0, 0.5, -0.8, 0.3, 0]));
      await page.waitForFunction(() => /^\(300\.2, 0\.0, 40\.5\) mm$/.test(
        document.getElementById("arm3").shadowRoot.querySelector('[data-part="tool-point"]').textContent));
      assert.equal(await page.evaluate(() => window.__changes.length), n, "setJoints fires no change");
      assert.equal(await page.evaluate(() => document.getElementById("arm3").robot.dof), 5);
      const err = await page.evaluate(() => {
        try {
          document.getElementById("arm3").setJoints([1, 2]);
          return null;
        } catch (e) {
          return e.message;
        }
      });
      assert.equal(err, "q: 2 entries but littlera has 5 joints");

      // setJoints on a widget that has not started (off screen): applied once it has.
      assert.equal(await page.evaluate(() => document.getElementById("arm7").started), false);
      await page.evaluate(() => document.getElementById("arm7").setJoints([0.1, -0.5, 0.5, 0, 0.6, 0]));
      await reveal(page, "#arm7");
      assert.deepEqual(await page.evaluate(() => document.getElementById("arm7").q), [0.1, -0.5, 0.5, 0, 0.6, 0]);
      assert.deepEqual(unexpected(errors), []);
      await page.close();
    });

    test("the zh-CN widget speaks Chinese, the others English", { ...T, ...logicOnly(backend) }, async () => {
      const { page, errors } = await open(browser, `${server.url}widget/demo.html`);
      await reveal(page, "#arm6");
      const zh = await shadowText(page, "#arm6");
      for (const word of ["关节", "向内递推", "连杆 4", "上一步", "下一步", "运动", "力矩", "作用于连杆 4 的力", "由 WebG"]) {
        assert.ok(zh.includes(word), `zh-CN widget shows “${word}”`);
      }
      for (const word of ["Joint", "Previous", "Next", "Step", "inward", "torque"]) {
        assert.ok(!zh.includes(word), `zh-CN widget has no English “${word}”`);
      }
      assert.match(await page.locator("#arm6 canvas").getAttribute("aria-label"), /^littlera 的三维视图/);
      assert.match(await page.locator("#arm6 input[type=range]").first().evaluate((e) => e.labels[0].textContent), /关节 1 角度/);
      await widgetShot(page, "#arm6", `widget-${backend}-zh-CN.png`);
      await reveal(page, "#arm4");
      assert.ok((await shadowText(page, "#arm4")).includes("Step 2 of 10"));
      assert.deepEqual(unexpected(errors), []);
      await page.close();
    });

    test("served from another path than the page, and a model by URL", T, async () => {
      const { default: init, Robot } = await import("../../../web/pkg/littlera.js");
      await init({ module_or_path: readFileSync(`${WEB}pkg/littlera_bg.wasm`) });
      const planar = Robot.preset("planar2r").toJson();
      const page1 = (src) => `<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,">
        <title>docs</title><script type="module" src="${src}"></script></head><body>
        <littlera-arm id="a" q="0 30 -45 20 0" view="fk" controls="sliders"></littlera-arm>
        <littlera-arm id="b" model="models/planar.json" q="30 60" view="frames" joint="2" lang="zh-CN"></littlera-arm>
        <littlera-arm id="c" model="models/missing.json" height="200"></littlera-arm>
        </body></html>`;
      const cdn = await serveWidget({
        mounts: { "/cdn/littlera/v1/": WEB },
        pages: {
          "/docs/guide/deep/page.html": page1("/cdn/littlera/v1/widget/littlera-widget.js"),
          "/docs/guide/deep/relative.html": page1("../../../cdn/littlera/v1/widget/littlera-widget.js"),
          "/docs/guide/deep/models/planar.json": planar,
        },
      });
      try {
        for (const name of ["page", "relative"]) {
          cdn.log.length = 0;
          const { page, errors } = await open(browser, `${cdn.url}/docs/guide/deep/${name}.html`);
          for (const id of ["a", "b"]) {
            const r = await reveal(page, `#${id}`);
            assert.ok(!r.error, `#${id}: ${r.error}`);
            assertDrawn(await viewShot(page, `#${id}`, `widget-${backend}-cdn-${name}-${id}.png`), `${name} #${id}`);
          }
          const wasm = cdn.log.filter((e) => e.path.endsWith(".wasm")).map((e) => e.path);
          assert.deepEqual(wasm, [`/cdn/littlera/v1/${backend === "webgpu" ? "pkg" : "pkg-webgl"}/littlera_bg.wasm`]);
          assert.equal(await page.evaluate(() => document.getElementById("b").robot.name), "planar2r");
          assert.equal(cdn.log.filter((e) => e.path.endsWith("planar.json")).length, 1);
          // A model URL that is not there: said in the widget (the 404 is the browser's console line).
          await page.locator("#c").scrollIntoViewIfNeeded();
          const missing = await page.locator("#c").evaluate((e) => e.ready);
          assert.match(missing.error, /HTTP 404/);
          assert.match(await page.locator("#c").evaluate((e) => e.shadowRoot.querySelector(".message").textContent),
            /Cannot load the model “models\/missing\.json”: HTTP 404/);
          assert.deepEqual(unexpected(errors, [/status of 404/]), []);
          await page.close();
        }
      } finally {
        await cdn.close();
      }
    });

    test("under a strict Content-Security-Policy", T, async () => {
      const strict = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' data:; " +
        "object-src 'none'; base-uri 'none'";
      const site = await serveWidget({ mounts: { "/": WEB }, csp: strict });
      try {
        const { page, errors } = await open(browser, `${site.url}/widget/demo.html`);
        for (const id of ["arm1", "arm4", "arm5"]) {
          const r = await reveal(page, `#${id}`);
          assert.ok(!r.error, `#${id}: ${r.error}`);
          assertDrawn(await viewShot(page, `#${id}`, `widget-${backend}-csp-${id}.png`), `CSP #${id}`);
        }
        // The panels and labels work too: a slider, the IK solver, the label layer.
        await page.locator("#arm5 [data-action=ik-solve]").click();
        await page.waitForFunction(() => document.getElementById("arm5").shadowRoot
          .querySelector('[data-part="ik-status"]').dataset.status === "reached");
        assert.ok(await page.locator("#arm1 .label").count() > 5, "labels are placed (CSSOM styles pass style-src)");
        assert.deepEqual(unexpected(errors), [], "no CSP violation, no error");
        await page.close();
      } finally {
        await site.close();
      }
      // Without 'wasm-unsafe-eval' Chromium refuses to compile WebAssembly: the widget says why.
      const noWasm = await serveWidget({ mounts: { "/": WEB }, csp: "script-src 'self'" });
      try {
        const { page, errors } = await open(browser, `${noWasm.url}/widget/demo.html`);
        await page.locator("#arm1").scrollIntoViewIfNeeded();
        const r = await page.locator("#arm1").evaluate((e) => e.ready);
        assert.ok(r.error, "no frame without 'wasm-unsafe-eval'");
        assert.match(await page.locator("#arm1").evaluate((e) => e.shadowRoot.querySelector(".message").textContent),
          /'wasm-unsafe-eval'/);
        assert.match(r.error, /Content Security polic/i, "the browser's reason is kept");
        await widgetShot(page, "#arm1", `widget-${backend}-csp-without-wasm-unsafe-eval.png`);
        assert.deepEqual(unexpected(errors), []);
        await page.close();
      } finally {
        await noWasm.close();
      }
    });

    // Every lesson's figures, in both languages, are tests/browser/lessons/ (on
    // WebGPU, checked against their captions); here: the mdBook sample on both
    // backends, and on WebGL2 two lessons (one in each language) with the numbers
    // they tell the reader to check.
    test("the mdBook sample, and on WebGL2 two lessons: every widget draws, no errors", { timeout: 480_000 }, async () => {
      const pages = (backend === "webgl" ? ["lessons/zh-CN/02-forward-kinematics.html", "lessons/en/03-newton-euler.html"] : [])
        .concat(["book/introduction.html", "book/littlera.html"]);
      const counts = {};
      for (const path of pages) {
        const { page, errors } = await open(browser, `${server.url}${path}`);
        const ids = await page.evaluate(() => [...document.querySelectorAll("littlera-arm")].map((e, k) => {
          e.dataset.testId = `w${k + 1}`;
          return `[data-test-id="w${k + 1}"]`;
        }));
        assert.ok(ids.length > 0, `${path} has widgets`);
        counts[path] = ids.length;
        const slug = path.replace(/\.html$/, "").replace(/\//g, "-");
        for (const [k, sel] of ids.entries()) {
          const r = await reveal(page, sel);
          assert.ok(!r.error, `${path} ${sel}: ${r.error}`);
          assertDrawn(await viewShot(page, sel), `${path} widget ${k + 1}`);
          const interactive = await page.locator(sel).evaluate((e) => (e.getAttribute("controls") || "none") !== "none");
          if (k === 0 || (backend === "webgpu" && interactive)) await widgetShot(page, sel, `widget-${backend}-${slug}-${k + 1}.png`);
        }
        const lang = path.includes("zh-CN") ? "zh-CN" : "en";
        const text = await shadowText(page, ids[0]);
        if (lang === "zh-CN") assert.match(text, /[\u4e00-\u9fff]/, `${path}: Chinese widget text`);
        else assert.doesNotMatch(text, /[\u4e00-\u9fff]/, `${path}: English widget text`);
        assert.deepEqual(unexpected(errors), [], `${path}: no console errors`);
        // axe-core: the widgets in the mdBook sample have no violation (mdBook's
        // own chrome aside; the lessons' are checked in tests/browser/lessons/).
        if (backend === "webgpu") {
          const found = await axeViolations(page, { exclude: ["#mdbook-sidebar", "#mdbook-sidebar-toggle-anchor", "#mdbook-sidebar-resize-handle", "#mdbook-menu-bar", "#mdbook-menu-bar-hover-placeholder", "#mdbook-search-wrapper", "#mdbook-help-container", ".nav-wrapper", ".nav-chapters", ".mobile-nav-chapters"] });
          const inWidgets = found.map((v) => ({ ...v, nodes: v.nodes.filter((n) => n.includes("littlera-arm")) })).filter((v) => v.nodes.length);
          assert.deepEqual(inWidgets.map((v) => `${v.id}: ${v.nodes.join("; ")}`), [], `${path}: axe-core in the widgets`);
        }

        // What the lessons tell the reader to check, checked.
        if (path.endsWith("02-forward-kinematics.html")) {
          assert.equal(await part(page, '[data-test-id="w1"]', "tool-point"), "(290.0, 0.0, 70.0) mm", "figure 2.1");
          assert.equal(await part(page, '[data-test-id="w3"]', "tool-point"), "(300.2, 0.0, 45.1) mm", "figure 2.3");
          // Figure 2.4: theta5 alone leaves the tool point where it is.
          const fig = '[data-test-id="w4"]';
          const theta5 = page.locator(`${fig} input[type=number]`).nth(4);
          await theta5.fill("40");
          await page.waitForFunction((f) => document.querySelector(f).q[4] > 0.69, fig);
          assert.equal(await part(page, fig, "tool-point"), "(300.2, 0.0, 45.1) mm", "figure 2.4 after θ5 = 40°");
          await widgetShot(page, fig, `widget-${backend}-${slug}-4-theta5.png`);
        }
        if (path.endsWith("03-newton-euler.html")) {
          // Figure 3.1: ^1vdot_1 = (0, 0, 9.81) at step 1.
          const v1 = await page.locator('[data-test-id="w1"]').evaluate((e) =>
            JSON.parse(e.shadowRoot.querySelector('.eq[data-quantity="vdot"] tr.total .v').dataset.si));
          assert.deepEqual(v1.map((x) => Math.round(x * 1000) / 1000), [0, 0, 9.81], "figure 3.1");
          // Figure 3.6: rates to zero, then steps 9, 8, 7 give g(theta) at pose A.
          const fig = '[data-test-id="w6"]';
          await page.locator(`${fig} details[data-part=motion] summary`).click();
          await page.locator(`${fig} [data-action=zero-rates]`).click();
          const tau = [];
          for (let k = 0; k < 3; k++) {
            await page.locator(`${fig} [data-action=prev]`).click();
            tau.push(await page.locator(fig).evaluate((e) =>
              JSON.parse(e.shadowRoot.querySelector('.eq[data-quantity="tau"] tr.total .v').dataset.si)[0]));
          }
          assert.deepEqual(tau.map((x) => Number(x.toPrecision(4))), [0.595, 0.2168, -0.02747], "figure 3.6");
          if (backend === "webgpu") await widgetShot(page, fig, `widget-${backend}-${slug}-6-gravity.png`);
        }
        await page.close();
      }
      perf[backend].lessonWidgets = counts;
    });

    if (backend === "webgl") {
      test("24 widgets on one page, more than Chromium's WebGL contexts: every one draws", T, async () => {
        const site = await serveWidget({
          mounts: { "/": WEB },
          pages: { "/many.html": manyWidgets(24, "/widget/littlera-widget.js") },
        });
        try {
          const { page, errors, warnings } = await open(browser, `${site.url}/many.html`, { width: 1000, height: 1400 });
          for (let k = 1; k <= 24; k++) {
            const r = await reveal(page, `#m${k}`);
            assert.ok(!r.error, `#m${k}: ${r.error}`);
          }
          // Back to the first ones: still there (no context of theirs was dropped).
          await page.evaluate(() => window.scrollTo(0, 0));
          for (const k of [1, 2, 3, 24]) {
            await page.locator(`#m${k}`).scrollIntoViewIfNeeded();
            assertDrawn(await viewShot(page, `#m${k}`, k === 1 || k === 24 ? `widget-webgl-many-${k}.png` : undefined), `#m${k}`);
          }
          await page.screenshot({ path: `${ART}widget-webgl-many.png` });
          const stats = await page.evaluate(() => customElements.get("littlera-arm").stats);
          assert.equal(stats.viewersCreated, 1, "one WebGL context for 24 widgets");
          assert.ok(!warnings.some((w) => /too many active webgl contexts/i.test(w)), "no context dropped");

          // A lost context (the host page used up the browser's): a new one, and the widgets still draw.
          await page.evaluate(() => {
            const stage = customElements.get("littlera-arm").stage;
            stage.canvas.getContext("webgl2").getExtension("WEBGL_lose_context").loseContext();
          });
          await page.waitForFunction(() => customElements.get("littlera-arm").stats.contextLosses === 1);
          await page.locator("#m1").scrollIntoViewIfNeeded();
          const f = await page.evaluate(() => {
            const el = document.getElementById("m1");
            const frames = el.frames;
            el.setAttribute("q", "45 60 -30 0 0");
            return frames;
          });
          await page.waitForFunction((n) => document.getElementById("m1").frames > n, f);
          await settle(page, "#m1");
          assertDrawn(await viewShot(page, "#m1", "widget-webgl-after-context-loss.png"), "#m1 after the context was lost");
          assert.equal(await page.evaluate(() => customElements.get("littlera-arm").stats.viewersCreated), 2);
          assert.deepEqual(unexpected(errors), []);
          await page.close();
        } finally {
          await site.close();
        }
      });
    }
  });
}

describe("the widget without WebGPU and WebGL", () => {
  test("says so clearly, and still computes", T, async () => {
    const server = await serve(WEB);
    const browser = await launch("none");
    try {
      const { page, errors } = await open(browser, `${server.url}widget/demo.html`);
      await page.locator("#arm3").scrollIntoViewIfNeeded();
      const r = await page.locator("#arm3").evaluate((e) => e.ready);
      assert.ok(r.error, "no frame");
      const message = await page.locator("#arm3").evaluate((e) => e.shadowRoot.querySelector(".message").textContent);
      assert.match(message, /neither WebGPU nor WebGL2/);
      assert.equal(await part(page, "#arm3", "tool-point"), "(300.2, 0.0, 45.1) mm", "the numbers are still there");
      await widgetShot(page, "#arm3", "widget-none-no-view.png");
      assert.deepEqual(unexpected(errors, [/WebGL|webgl|adapter|GPU/]), []);
      await page.close();
    } finally {
      await browser.close();
      await server.close();
    }
  });
});

function median(xs) {
  if (!xs?.length) return null;
  const s = [...xs].sort((a, b) => a - b);
  return Math.round(s[Math.floor(s.length / 2)] * 10) / 10;
}
