// Where a widget's arm comes from: a preset by name, a model's JSON by URL, a URDF
// by URL (with its meshes) or an exercise's arm; every URL fetched or imported
// once for every widget of the page.

// Model JSON fetched once per URL for every widget of the page.
const fetched = new Map();
/** The text at `url` (once per URL; an HTTP error is an Error naming its status). */
export function fetchText(url) {
  if (!fetched.has(url)) {
    fetched.set(url, fetch(url).then((r) => {
      if (!r.ok) throw new Error(`HTTP ${r.status}`);
      return r.text();
    }));
  }
  return fetched.get(url);
}

// A URDF imported once per URL and chain for every widget of the page (the
// importer is in web/pkg-extra, loaded only for it: web/ui/urdf-import.js).
const imports = new Map();
function importUrdf(url, { base, tip, tool, "mesh-base": meshBase }) {
  const key = JSON.stringify([url, base, tip, tool, meshBase]);
  if (!imports.has(key)) {
    imports.set(key, import("../ui/urdf-import.js").then(({ importUrdf: read, urlSource }) =>
      read(urlSource(url, meshBase ?? null), { base, tip, tool })));
    imports.get(key).catch(() => imports.delete(key));
  }
  return imports.get(key);
}

/**
 * The Robot a widget's source names, with the meshes a URDF brings: an
 * exercise's arm (`exercise`, its link code; `items`, exercise-items.js), a URDF
 * by URL (`urdf`: its chain's `base`, `tip`, `tool`, `mesh-base`), a preset by
 * name, or a model's JSON by URL (relative to the document).
 */
export async function loadRobot(mod, { name, exercise = null, items = null, urdf = null }) {
  const { Robot } = mod;
  if (exercise) return { robot: items.exerciseRobot(mod, exercise).robot, meshes: [] };
  if (urdf) {
    const r = await importUrdf(name, urdf);
    return { robot: Robot.fromJson(r.modelJson), meshes: r.meshes };
  }
  const robot = Robot.presets().includes(name) ? Robot.preset(name)
    : Robot.fromJson(await fetchText(new URL(name, document.baseURI).href));
  return { robot, meshes: [] };
}
