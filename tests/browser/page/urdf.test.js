// Importing a URDF in a real browser, on WebGPU and on WebGL2: the page's
// "Import URDF" (the SO-101 example from its URL, then the same URDF and its STL
// files from a file input), its D-H table explained row by row, its meshes drawn
// on the arm in the three ways (meshes over the skeleton, meshes, skeleton), and a
// widget with model="…/so101_new_calib.urdf". Screenshots go to test-artifacts/.
//
//   node --test tests/browser/page/urdf.test.js      (after make build)

import { after, before, describe, test } from "node:test";
import assert from "node:assert/strict";
import { readdirSync, readFileSync } from "node:fs";
import { execFileSync } from "node:child_process";

import { serveWidget } from "../lib/server.js";
import { BACKENDS, launch, openPage } from "../lib/chromium.js";
import { decodePng, countDiff, countUnlike } from "../lib/png.js";
import { ART, WEB } from "../lib/paths.js";

const SO101 = new URL("../../fixtures/urdf/so101/", import.meta.url).pathname;
const BACKGROUND = [244, 246, 250];

/** The SO-101's URDF and meshes zipped (Python's zipfile, deflated), as a student would send them. */
const ZIP = `${ART}so101.zip`;
execFileSync("python3", ["-c", `import sys, zipfile, os
root = sys.argv[1]
with zipfile.ZipFile(sys.argv[2], "w", zipfile.ZIP_DEFLATED) as z:
    for d, _, fs in os.walk(root):
        for f in fs:
            if f != "LICENSE":
                p = os.path.join(d, f)
                z.write(p, os.path.join("so101", os.path.relpath(p, root)))`, SO101, ZIP]);

test("web/vendor/fflate is npm's fflate, byte for byte (package.json pins it)", () => {
  const vendored = readFileSync(new URL("../../../web/vendor/fflate/browser.js", import.meta.url));
  const published = readFileSync(new URL("../../../node_modules/fflate/esm/browser.js", import.meta.url));
  assert.ok(vendored.equals(published), "copy node_modules/fflate/esm/browser.js to web/vendor/fflate/");
});

const WIDGET_PAGE = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>URDF widget</title>
<script type="module" src="widget/littlera-widget.js"></script></head><body>
<littlera-arm id="arm" model="examples/so101/so101_new_calib.urdf" tip="gripper_link" tool="gripper_frame_link"
  q="0 -30 40 20 0" units="deg" view="frames" height="360"></littlera-arm>
<littlera-arm id="bones" model="examples/so101/so101_new_calib.urdf" tip="gripper_link" tool="gripper_frame_link"
  q="0 -30 40 20 0" units="deg" view="frames" meshes="skeleton" height="360"></littlera-arm>
</body></html>`;

/** The canvas once two screenshots in a row agree (the GPU caught up), overlays hidden. */
async function stableCanvas(page, name) {
  const shot = async (path) => {
    await page.evaluate(() => {
      for (const e of document.querySelectorAll("#view .labels, #view .legend, #view .badge, #view .frame-button")) e.style.visibility = "hidden";
    });
    const png = await page.locator("#canvas").screenshot({ path });
    await page.evaluate(() => {
      for (const e of document.querySelectorAll("#view .labels, #view .legend, #view .badge, #view .frame-button")) e.style.visibility = "";
    });
    return decodePng(png);
  };
  await page.waitForFunction(() => !window.littlera.viewer.needsRender);
  let last = await shot();
  for (let k = 0; k < 30; k++) {
    const next = await shot();
    if (countDiff(last, next, 0) === 0) break;
    last = next;
  }
  return shot(`${ART}${name}`);
}

for (const backend of BACKENDS) {
  describe(`a URDF on ${backend}`, () => {
    let server;
    let browser;
    before(async () => {
      server = await serveWidget({ mounts: { "/": WEB }, pages: { "/urdf-widget.html": WIDGET_PAGE } });
      browser = await launch(backend);
    });
    after(async () => {
      await browser?.close();
      await server?.close();
    });

    test("the page imports the SO-101 with its meshes, explains its table and draws it three ways", async () => {
      const { page, errors } = await openPage(browser, `${server.url}/index.html`);
      assert.equal(await page.evaluate(() => window.littlera.backend), backend);
      const before = server.log.filter((r) => r.path.includes("pkg-extra")).length;
      assert.equal(before, 0, "web/pkg-extra is not part of the first load");
      await page.locator('[data-part="urdf"] > summary').click();
      await page.locator('[data-urdf-action="example"]').click();
      await page.waitForFunction(() => /Imported/.test(document.querySelector('[data-part="urdf-status"]')?.textContent));
      // The model is the SO-101's 5 joints, in the page's own package.
      const model = await page.evaluate(() => window.littlera.robot.model());
      assert.equal(model.joints.length, 5);
      assert.deepEqual(model.joints.map((j) => j.name), ["shoulder_pan", "shoulder_lift", "elbow_flex", "wrist_flex", "wrist_roll"]);
      // Each row explained, row 3 by the parallel axes of the shoulder and the elbow.
      const rows = await page.locator('[data-part="urdf-rows"] tbody tr').allTextContents();
      assert.equal(rows.length, 5);
      assert.match(rows[1], /z₁ and z₂ are skew/);
      assert.match(rows[2], /z₂ ∥ z₃, so a₂ = 0\.116/);
      // The meshes went to the viewer as data: 17 visuals of 13 STL files, within the budget.
      const tris = await page.evaluate(() => window.littlera.viewer.meshTriangles);
      assert.ok(tris > 5000 && tris <= 200000, `mesh triangles ${tris}`);
      assert.match(await page.locator('[data-part="urdf-summary"]').textContent(), /17 meshes drawn, 24,385 triangles \(of 24,385 in the files\)/);
      // Three pictures: meshes over the skeleton, meshes alone, the skeleton alone.
      const pick = async (m) => {
        await page.locator('[data-urdf="meshes"]').selectOption(m);
        await page.waitForFunction((v) => window.littlera.state.meshes === v, m);
      };
      const both = await stableCanvas(page, `urdf-${backend}-1-both.png`);
      await pick("meshes");
      const meshes = await stableCanvas(page, `urdf-${backend}-2-meshes.png`);
      await pick("skeleton");
      const skeleton = await stableCanvas(page, `urdf-${backend}-3-skeleton.png`);
      const drawn = (img) => countUnlike(img, BACKGROUND, 12);
      assert.ok(drawn(meshes) > 2000, `the meshes cover ${drawn(meshes)} pixels`);
      assert.ok(countDiff(both, skeleton) > 1000, "the meshes show over the skeleton");
      assert.ok(countDiff(meshes, skeleton) > 1000, "the meshes alone differ from the skeleton");
      assert.ok(countDiff(both, meshes) > 500, "with both, the skeleton shows through");
      // The link carries the choice.
      await page.waitForFunction(() => location.hash.includes("meshes=skeleton"));
      await pick("both");
      await page.locator("#panel-model").screenshot({ path: `${ART}urdf-${backend}-4-panel.png` });
      // Bad meshes are Errors naming the mesh and the field; the viewer keeps the last good ones.
      const bad = await page.evaluate(() => {
        const v = window.littlera.viewer;
        const tri = { frame: 1, pose: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], color: [1, 0, 0, 1],
          positions: new Float32Array(9), normals: new Float32Array(9), indices: new Uint32Array([0, 1, 2]) };
        const message = (meshes) => { try { v.setMeshes(meshes); return "no error"; } catch (e) { return e.message; } };
        const out = [
          message([{ frame: 0 }]),
          message([tri, { ...tri, indices: new Uint32Array([0, 1, 3]) }]),
          message([tri, { ...tri, positions: [0, 0, 0] }]),
          message([Object.defineProperty({ ...tri }, "pose", { get() { throw new Error("no pose"); } })]),
          message("meshes"),
        ];
        return { out, kept: v.meshTriangles, alive: v.camera().length };
      });
      assert.deepEqual(bad.out, [
        "meshes[0].pose: expected 16 finite numbers",
        "meshes[1].indices: 3 but the mesh has 3 vertices",
        "meshes[1].positions: expected a Float32Array",
        "meshes[0].pose: could not be read (Error: no pose)",
        "meshes: expected an array of meshes",
      ]);
      assert.equal(bad.kept, tris, "the last good meshes stay");
      assert.equal(bad.alive, 6);
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("the page imports a URDF with its mesh files from a file input, and names a bad chain", async () => {
      const { page, errors } = await openPage(browser, `${server.url}/index.html`);
      await page.locator('[data-part="urdf"] > summary').click();
      const files = [`${SO101}so101_new_calib.urdf`, ...readdirSync(`${SO101}assets`).map((f) => `${SO101}assets/${f}`)];
      await page.locator('[data-urdf="files"]').setInputFiles(files);
      await page.waitForFunction(() => /Imported|so101_new_calib/.test(document.querySelector('[data-part="urdf-status"]')?.textContent));
      // Without a tip the importer takes the one leaf it reaches: the jaw (6 joints).
      const status = await page.locator('[data-part="urdf-status"]').textContent();
      assert.match(status, /Imported so101_new_calib\.urdf: 6 joints\./, status);
      assert.ok(await page.evaluate(() => window.littlera.viewer.meshTriangles) > 5000);
      // The tip picked from the link tree: the 5 arm joints.
      await page.locator('[data-urdf="tip"]').selectOption("gripper_link");
      await page.locator('[data-urdf-action="apply"]').click();
      await page.waitForFunction(() => /: 5 joints\./.test(document.querySelector('[data-part="urdf-status"]')?.textContent));
      assert.equal(await page.evaluate(() => window.littlera.robot.dof), 5);
      // A base below the tip is no chain: the importer's Error, and the last good model stays.
      await page.locator('[data-urdf="base"]').selectOption("gripper_link");
      await page.locator('[data-urdf="tip"]').selectOption("base_link");
      await page.locator('[data-urdf-action="apply"]').click();
      await page.waitForFunction(() => document.querySelector('[data-part="urdf-status"]')?.classList.contains("bad"));
      assert.match(await page.locator('[data-part="urdf-status"]').textContent(), /tip: link "base_link" is not below base "gripper_link"/);
      assert.equal(await page.evaluate(() => window.littlera.robot.dof), 5);
      // The same in a .zip (a folder inside it, as an archive of the folder has).
      await page.locator('[data-urdf="files"]').setInputFiles(ZIP);
      await page.waitForFunction(() => /Imported so101_new_calib\.urdf: 6 joints\./.test(document.querySelector('[data-part="urdf-status"]')?.textContent));
      assert.match(await page.locator('[data-part="urdf-summary"]').textContent(), /17 meshes drawn/);
      assert.deepEqual(errors, []);
      await page.close();
    });

    test("a widget shows model=…/arm.urdf with its meshes, another the skeleton only", async () => {
      const page = await browser.newPage({ viewport: { width: 900, height: 900 }, deviceScaleFactor: 1 });
      const errors = [];
      page.on("pageerror", (e) => errors.push(String(e)));
      page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
      // Chromium asks every page without an icon for /favicon.ico; that 404 is not the widget's.
      await page.route("**/favicon.ico", (route) => route.fulfill({ status: 204, body: "" }));
      await page.goto(`${server.url}/urdf-widget.html`);
      for (const id of ["arm", "bones"]) {
        await page.locator(`#${id}`).scrollIntoViewIfNeeded();
        const ready = await page.evaluate((i) => document.getElementById(i).ready, id);
        assert.equal(ready.error, undefined, `${id}: ${ready.error}`);
      }
      assert.equal(await page.evaluate(() => document.getElementById("arm").robot.dof), 5);
      const shot = async (id) => {
        await page.locator(`#${id}`).scrollIntoViewIfNeeded();
        await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
        return decodePng(await page.locator(`#${id}`).locator("canvas").first().screenshot({ path: `${ART}urdf-${backend}-widget-${id}.png` }));
      };
      const withMeshes = await shot("arm");
      const bones = await shot("bones");
      assert.ok(countDiff(withMeshes, bones) > 1000, "the meshes are drawn in the first widget only");
      assert.deepEqual(errors, []);
      await page.close();
    });
  });
}
