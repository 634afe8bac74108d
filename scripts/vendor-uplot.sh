#!/bin/sh
# Copies uPlot (the Motion panel's plots; package.json pins its version) from
# node_modules into web/vendor/uplot/, where the page and the widget load it
# lazily: its minified build made an ES module (`export default uPlot`), its CSS
# and its licence. The copy is committed, so `make serve` needs no npm; run this
# after changing uPlot's version in package.json (`npm ci` first), and
# tests/browser/page/motion.test.js checks the copy is the installed version's.
set -eu
cd "$(dirname "$0")/.."
src=node_modules/uplot
out=web/vendor/uplot
[ -f "$src/dist/uPlot.iife.min.js" ] || { echo "vendor-uplot: run npm ci first" >&2; exit 1; }
mkdir -p "$out"
{ cat "$src/dist/uPlot.iife.min.js"; printf '\nexport default uPlot;\n'; } > "$out/uPlot.js"
cp "$src/dist/uPlot.min.css" "$out/uPlot.min.css"
cp "$src/LICENSE" "$out/LICENSE"
node -e 'console.log(require("./'"$src"'/package.json").version)' > "$out/VERSION"
echo "vendor-uplot: uPlot $(cat "$out/VERSION") in $out"
