// The Motion panel's plots (panels/motion.js imports this module the first time
// it shows plots, so neither it nor uPlot is part of a first load): q, q̇, q̈ and
// τ of every joint against time, τ's split into M(q)q̈, C(q,q̇)q̇ and g(q) for one
// joint, a dashed cursor at the instant shown that follows a drag on any plot,
// legends that give the values at that instant, and the same numbers as a table.

import { esc, fmt, jointUnit, sig, sub } from "../format.js";
import { sampleAt } from "../playback.js";

/** One colour per joint (Okabe-Ito, told apart with colour-blindness). */
const COLORS = ["#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#7f7f7f"];
/** τ's parts: the API's field, the string key, the colour. */
const SPLIT = [["tau", "motion.tau", "#222"], ["tauInertial", "motion.inertial", "#0072b2"],
  ["tauCoriolis", "motion.coriolis", "#009e73"], ["tauGravity", "motion.gravity", "#d55e00"]];

const UPLOT = new URL("../../vendor/uplot/uPlot.js", import.meta.url);
const UPLOT_CSS = new URL("../../vendor/uplot/uPlot.min.css", import.meta.url);
let uplotLoading = null;
/** uPlot and its stylesheet, loaded once per page. */
export function loadUplot() {
  uplotLoading ??= Promise.all([
    import(UPLOT.href).then((m) => m.default),
    fetch(UPLOT_CSS).then((r) => r.text()).then((css) => {
      const sheet = new CSSStyleSheet();
      sheet.replaceSync(css);
      return sheet;
    }),
  ]).catch((e) => {
    uplotLoading = null;
    throw e;
  });
  return uplotLoading;
}

/** The plots' series: [title, unit, [label, colour, values(k)] ...] per plot. */
function plotsOf(ctx, p) {
  const { t, u, model } = ctx;
  const dof = p.dof;
  // [legend label, colour, value at sample k, the table's column symbol]
  const perJoint = (a, show, symbol) => model.joints.map((j, i) => [
    `${t("motion.joint", { i: i + 1 })}`, COLORS[i % COLORS.length], (k) => show(j, a[k * dof + i]), `${symbol}${sub(i + 1)}`,
  ]);
  const q = (j, x) => jointUnit(u, j.type).show(x);
  const units = (suffix) => [...new Set(model.joints.map((j) => jointUnit(u, j.type).unit + suffix))].join(", ");
  const torque = model.joints.some((j) => j.type === "prismatic") ? "N·m, N" : "N·m";
  const j = Math.min(ctx.local.joint ?? 0, dof - 1);
  return [
    ["q", t("motion.plot.q"), units(""), perJoint(p.q, q, "q")],
    ["qd", t("motion.plot.qd"), units("/s"), perJoint(p.qd, q, "q̇")],
    ["qdd", t("motion.plot.qdd"), units("/s²"), perJoint(p.qdd, q, "q̈")],
    ["tau", t("motion.plot.tau"), torque, perJoint(p.tau, (_, x) => x, "τ")],
    ["split", t("motion.plot.split", { i: j + 1 }), model.joints[j].type === "prismatic" ? "N" : "N·m",
      SPLIT.map(([field, key, color]) => [t(key), color, (k) => p[field][k * dof + j], `${t(key)} (${sub(j + 1)})`])],
  ];
}

/** The plots (made once per plan, joint, units and language), and the cursor at
 * sample k; `seek(k)` shows another sample (a drag on a plot). */
export async function drawPlots(root, ctx, p, k, seek) {
  const { local } = ctx;
  const box = root.querySelector('[data-part="motion-charts"]');
  const key = JSON.stringify([local.key, local.joint, ctx.u.si, ctx.t.lang]);
  local.cursor = p.t[k];
  local.cursorIdx = k;
  if (local.chartsKey === key && local.chartsPlan === p) {
    for (const c of local.charts) {
      c.setLegend({ idx: k }, false); // the legend gives the values at the instant
      c.redraw(false, false);
    }
    return;
  }
  local.chartsKey = key;
  local.chartsPlan = p;
  let uPlot, sheet;
  try {
    [uPlot, sheet] = await loadUplot();
  } catch (e) {
    local.chartsKey = null; // tried again at the next change
    box.textContent = ctx.t("motion.noPlots", { why: e.message || String(e) });
    return;
  }
  if (local.chartsKey !== key) return;
  const rootNode = root.getRootNode();
  if (!rootNode.adoptedStyleSheets.includes(sheet)) rootNode.adoptedStyleSheets = [...rootNode.adoptedStyleSheets, sheet];
  for (const c of local.charts) c.destroy();
  local.charts = [];
  box.replaceChildren();
  const ink = getComputedStyle(root).color || "#222";
  const width = Math.max(240, box.clientWidth || root.clientWidth || 480);
  const time = Array.from(p.t);
  for (const [name, title, unit, series] of plotsOf(ctx, p)) {
    const figure = document.createElement("figure");
    figure.className = "motion-plot";
    figure.dataset.plot = name;
    figure.setAttribute("role", "img");
    figure.setAttribute("aria-label", ctx.t("motion.plotLabel", { title, unit }));
    box.append(figure);
    const data = [time, ...series.map(([, , f]) => time.map((_, i) => f(i)))];
    const axis = { stroke: ink, grid: { stroke: "rgba(127,127,127,0.25)" }, ticks: { stroke: "rgba(127,127,127,0.4)" } };
    const chart = new uPlot({
      title: `${title} (${unit})`,
      width,
      height: 170,
      scales: { x: { time: false } },
      axes: [{ ...axis, label: "t (s)" }, { ...axis, size: 56 }],
      series: [{ label: "t (s)", value: (_, v) => (v == null ? "–" : fmt(v, 2)) },
        ...series.map(([label, color]) => ({ label, stroke: color, width: 1.6, value: (_, v) => (v == null ? "–" : sig(v, 4)) }))],
      legend: { live: true },
      cursor: { drag: { x: false, y: false }, points: { show: false } },
      hooks: {
        draw: [(u) => cursorLine(u, local.cursor, ink)],
        // The legend gives the values at the instant shown (uPlot's own cursor
        // clears it when the pointer leaves a plot).
        setCursor: [(u) => { if (u.cursor.left < 0 && local.cursorIdx != null) u.setLegend({ idx: local.cursorIdx }, false); }],
        ready: [(u) => u.setLegend({ idx: local.cursorIdx }, false)],
      },
    }, data, figure);
    // Dragging on the plot moves the instant (the cursor is drawn at it).
    const over = chart.over;
    const drag = (e) => {
      if (e.type !== "pointerdown" && !(e.buttons & 1)) return;
      const x = chart.posToVal(e.offsetX, "x");
      seek(sampleAt(p, Math.max(0, x)));
    };
    over.addEventListener("pointerdown", (e) => { over.setPointerCapture?.(e.pointerId); drag(e); });
    over.addEventListener("pointermove", drag);
    local.charts.push(chart);
  }
  local.resize ??= new ResizeObserver(() => {
    const w = Math.max(240, box.clientWidth);
    for (const c of local.charts) if (Math.abs(c.width - w) > 2) c.setSize({ width: w, height: 170 });
  });
  local.resize.disconnect();
  local.resize.observe(box);
}

/** The current instant's vertical line on a plot. */
export function cursorLine(u, time, ink) {
  if (time == null) return;
  const x = Math.round(u.valToPos(time, "x", true));
  const { ctx, bbox } = u;
  ctx.save();
  ctx.strokeStyle = ink;
  ctx.lineWidth = 1.5 * devicePixelRatio;
  ctx.setLineDash([4 * devicePixelRatio, 3 * devicePixelRatio]);
  ctx.beginPath();
  ctx.moveTo(x, bbox.top);
  ctx.lineTo(x, bbox.top + bbox.height);
  ctx.stroke();
  ctx.restore();
}

/** The values as a table: every tenth sample, q and τ per joint and τ's split for the chosen joint. */
export function fillTable(details, ctx, p) {
  const { t } = ctx;
  const plots = plotsOf(ctx, p).filter(([name]) => name !== "qd" && name !== "qdd");
  const head = plots.flatMap(([name, , unit, series]) => series.map(([, , , symbol], i) => {
    const u = name === "q" ? jointUnit(ctx.u, ctx.model.joints[i].type).unit : unit;
    return `<th scope="col">${esc(symbol)} (${esc(u)})</th>`;
  }));
  const rows = [];
  const every = Math.max(1, Math.round((p.samples - 1) / 20));
  for (let k = 0; k < p.samples; k += every) {
    const cells = plots.flatMap(([, , , series]) => series.map(([, , f]) => `<td>${esc(sig(f(k), 4))}</td>`));
    rows.push(`<tr><th scope="row">${esc(fmt(p.t[k], 2))}</th>${cells.join("")}</tr>`);
  }
  details.querySelector(".scroll").innerHTML = `<table class="motion-values"><caption>${esc(t("motion.tableCaption", { n: rows.length }))}</caption>` +
    `<thead><tr><th scope="col">t (s)</th>${head.join("")}</tr></thead><tbody>${rows.join("")}</tbody></table>`;
}
