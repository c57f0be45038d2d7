// The convoy map: one page for a live run (frames pushed by the server as Server-Sent Events)
// and for a fleet log replayed (every frame fetched at once, a slider over them). World
// coordinates are metres, x east and y north; headings are compass degrees.
"use strict";

const SVG_NS = "http://www.w3.org/2000/svg";
const COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf",
                 "#bcbd22", "#ff7f0e", "#7f7f7f"];
const TRAIL_FRAMES = 240;   // frames of trail drawn behind each hull
const LIVE_FRAMES = 7200;   // frames a live page keeps
const CHART_WINDOW_S = 300; // sim seconds of r_e drawn

const state = {
  info: null,
  frames: [],
  index: -1,        // the frame shown (replay); the newest when live
  view: null,       // {cx, cy, scale}: world centre and pixels per metre
  playing: false,
  colours: new Map(),
};

function el(tag, attrs, parent) {
  const e = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function colour(name) {
  if (!state.colours.has(name)) {
    state.colours.set(name, COLOURS[state.colours.size % COLOURS.length]);
  }
  return state.colours.get(name);
}

function fmt(v, digits) {
  return v === undefined || v === null ? "–" : Number(v).toFixed(digits);
}

// ---- view: world <-> screen ------------------------------------------------------------

function mapSize() {
  const svg = document.getElementById("map");
  return { w: svg.clientWidth || 800, h: svg.clientHeight || 600 };
}

function toScreen(x, y) {
  const { w, h } = mapSize();
  const v = state.view;
  return [(x - v.cx) * v.scale + w / 2, -(y - v.cy) * v.scale + h / 2];
}

function toWorld(sx, sy) {
  const { w, h } = mapSize();
  const v = state.view;
  return [(sx - w / 2) / v.scale + v.cx, -(sy - h / 2) / v.scale + v.cy];
}

function fit() {
  const pts = [];
  for (const p of (state.info && state.info.region) || []) pts.push(p);
  for (const p of (state.info && state.info.route) || []) pts.push(p);
  const f = state.frames[state.index];
  if (f) for (const v of f.vehicles) if (v.x !== undefined) pts.push([v.x, v.y]);
  if (pts.length === 0) pts.push([-50, -50], [50, 50]);
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (const [x, y] of pts) {
    x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
  }
  const { w, h } = mapSize();
  const span = Math.max(x1 - x0, y1 - y0, 20);
  state.view = { cx: (x0 + x1) / 2, cy: (y0 + y1) / 2,
                 scale: 0.9 * Math.min(w / Math.max(x1 - x0, 20), h / Math.max(y1 - y0, 20),
                                       Math.max(w, h) / span) };
}

function gridStep() {
  for (const s of [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000]) {
    if (s * state.view.scale >= 60) return s;
  }
  return 2000;
}

function drawGrid() {
  const g = document.getElementById("grid");
  g.replaceChildren();
  const { w, h } = mapSize();
  const step = gridStep();
  const [x0, y1] = toWorld(0, 0);
  const [x1, y0] = toWorld(w, h);
  for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
    const [sx] = toScreen(x, 0);
    el("line", { x1: sx, y1: 0, x2: sx, y2: h, class: "grid-line" }, g);
    el("text", { x: sx + 2, y: h - 16, class: "grid-label" }, g).textContent = `${x} m`;
  }
  for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
    const [, sy] = toScreen(0, y);
    el("line", { x1: 0, y1: sy, x2: w, y2: sy, class: "grid-line" }, g);
    el("text", { x: 2, y: sy - 2, class: "grid-label" }, g).textContent = `${y} m`;
  }
}

function polyPoints(points) {
  return points.map(([x, y]) => toScreen(x, y).map((c) => c.toFixed(1)).join(",")).join(" ");
}

function drawStatic() {
  const region = document.getElementById("region-layer");
  const route = document.getElementById("route-layer");
  region.replaceChildren();
  route.replaceChildren();
  const info = state.info || {};
  if (info.region && info.region.length > 2) {
    el("polygon", { points: polyPoints(info.region), class: "region" }, region);
  }
  if (info.route && info.route.length > 1) {
    el("polyline", { points: polyPoints(info.route.concat([info.route[0]])), class: "route" },
       route);
  }
}

// ---- one frame --------------------------------------------------------------------------

function drawFrame() {
  const f = state.frames[state.index];
  const hulls = document.getElementById("hull-layer");
  const links = document.getElementById("link-layer");
  const trails = document.getElementById("trail-layer");
  hulls.replaceChildren();
  links.replaceChildren();
  trails.replaceChildren();
  const notice = document.getElementById("notice");
  if (!f || f.vehicles.length === 0) {
    notice.textContent = state.info && state.info.mode === "replay"
      ? "the log holds no vehicle" : "no fleet heard yet";
    document.getElementById("time").textContent = f ? fmt(f.t, 1) : "–";
    drawTable(null);
    drawChart();
    return;
  }
  const silent = f.vehicles.filter((v) => v.silent).map((v) => v.name);
  notice.textContent = silent.length ? `silent: ${silent.join(", ")}` : "";
  document.getElementById("time").textContent = fmt(f.t, 1);
  document.getElementById("ptic").textContent =
    f.ptic === null || f.ptic === undefined ? "–" : `${(100 * f.ptic).toFixed(1)} %`;
  document.getElementById("chain").textContent = f.chain.length ? f.chain.join(" > ") : "–";

  // Trails from the frames before this one.
  const from = Math.max(0, state.index - TRAIL_FRAMES);
  const paths = new Map();
  for (let i = from; i <= state.index; ++i) {
    for (const v of state.frames[i].vehicles) {
      if (v.x === undefined) continue;
      if (!paths.has(v.name)) paths.set(v.name, []);
      paths.get(v.name).push([v.x, v.y]);
    }
  }
  for (const [name, pts] of paths) {
    if (pts.length > 1) {
      el("polyline", { points: polyPoints(pts), class: "trail", stroke: colour(name),
                       "data-vehicle": name }, trails);
    }
  }

  const byName = new Map(f.vehicles.map((v) => [v.name, v]));
  for (const v of f.vehicles) {
    const t = byName.get(v.target);
    if (v.role !== "follower" || !t || v.x === undefined || t.x === undefined) continue;
    const [ax, ay] = toScreen(v.x, v.y);
    const [bx, by] = toScreen(t.x, t.y);
    el("line", { x1: ax, y1: ay, x2: bx, y2: by, class: `link ${v.in_range ? "in" : "out"}`,
                 "data-from": v.name, "data-to": v.target }, links);
  }
  for (const v of f.vehicles) {
    if (v.x === undefined) continue;
    const [sx, sy] = toScreen(v.x, v.y);
    const g = el("g", { class: `hull${v.silent ? " silent" : ""}`, "data-vehicle": v.name,
                        "data-x": v.x, "data-y": v.y, "data-role": v.role,
                        transform: `translate(${sx.toFixed(1)},${sy.toFixed(1)})` }, hulls);
    if (v.role === "leader") el("circle", { r: 13, class: "leader-ring" }, g);
    el("polygon", { points: "0,-11 6,7 0,4 -6,7", fill: colour(v.name),
                    transform: `rotate(${v.hdg})` }, g);
    el("text", { x: 10, y: -8 }, g).textContent =
      v.silent ? `${v.name} (silent ${fmt(f.t - v.heard_s, 0)} s)` : v.name;
  }
  drawTable(f);
  drawChart();
}

function drawTable(f) {
  const body = document.querySelector("#vehicles tbody");
  body.replaceChildren();
  if (!f) return;
  for (const v of f.vehicles) {
    const tr = document.createElement("tr");
    tr.dataset.vehicle = v.name;
    if (v.silent) tr.classList.add("silent");
    if (v.role === "leader") tr.classList.add("leader");
    const convoying = v.role === "follower" && v.state === "convoying";
    const cells = [
      v.name, v.role || "?", v.k === undefined || (v.role !== "leader" && v.role !== "follower")
        ? "–" : v.k,
      v.target || "", convoying ? fmt(v.re, 2) : "–", convoying ? fmt(v.ue, 2) : "–",
      fmt(v.speed, 2), v.queue === undefined ? "–" : v.queue, v.state || "?",
      v.silent ? `silent ${fmt(f.t - v.heard_s, 0)} s` : "now"];
    cells.forEach((c, i) => {
      const td = document.createElement("td");
      td.textContent = c;
      if (i === 8) td.className = "state";
      if (i === 4 && convoying && !v.in_range) td.classList.add("out");
      tr.appendChild(td);
    });
    body.appendChild(tr);
  }
}

function drawChart() {
  const svg = document.getElementById("re-chart");
  svg.replaceChildren();
  const legend = document.getElementById("re-legend");
  legend.replaceChildren();
  const f = state.frames[state.index];
  if (!f) return;
  const w = svg.clientWidth || 500;
  const h = svg.clientHeight || 180;
  const t1 = f.t;
  const t0 = t1 - CHART_WINDOW_S;
  const series = new Map();
  let lim = Math.max(2, (state.info && state.info.in_range_m) || 0);
  for (let i = state.index; i >= 0 && state.frames[i].t >= t0; --i) {
    const fr = state.frames[i];
    for (const v of fr.vehicles) {
      if (v.role !== "follower" || v.state !== "convoying" || v.re === undefined) continue;
      if (!series.has(v.name)) series.set(v.name, []);
      series.get(v.name).push([fr.t, v.re]);
      lim = Math.max(lim, Math.min(Math.abs(v.re), 20));
    }
  }
  const sx = (t) => ((t - t0) / CHART_WINDOW_S) * (w - 30) + 30;
  const sy = (r) => h / 2 - (Math.max(-lim, Math.min(lim, r)) / lim) * (h / 2 - 8);
  const band = (state.info && state.info.in_range_m) || 0;
  if (band > 0) {
    el("rect", { x: 30, y: sy(band), width: w - 30, height: sy(-band) - sy(band), class: "band" },
       svg);
  }
  el("line", { x1: 30, y1: sy(0), x2: w, y2: sy(0), class: "axis" }, svg);
  el("text", { x: 2, y: sy(lim) + 8, class: "axis-label" }, svg).textContent = `+${lim.toFixed(0)}`;
  el("text", { x: 2, y: sy(-lim), class: "axis-label" }, svg).textContent = `-${lim.toFixed(0)}`;
  for (const [name, pts] of series) {
    pts.reverse();
    el("polyline", { points: pts.map(([t, r]) => `${sx(t).toFixed(1)},${sy(r).toFixed(1)}`)
      .join(" "), fill: "none", stroke: colour(name), "stroke-width": 1.5,
      "data-vehicle": name }, svg);
    const item = document.createElement("span");
    item.style.color = colour(name);
    item.textContent = `■ ${name}`;
    legend.appendChild(item);
  }
}

function redraw() {
  if (!state.view) fit();
  drawGrid();
  drawStatic();
  drawFrame();
}

// ---- pan and zoom -----------------------------------------------------------------------

function setupView() {
  const svg = document.getElementById("map");
  let drag = null;
  svg.addEventListener("mousedown", (e) => {
    drag = { x: e.clientX, y: e.clientY, cx: state.view.cx, cy: state.view.cy };
    svg.classList.add("dragging");
  });
  window.addEventListener("mouseup", () => { drag = null; svg.classList.remove("dragging"); });
  window.addEventListener("mousemove", (e) => {
    if (!drag) return;
    state.view.cx = drag.cx - (e.clientX - drag.x) / state.view.scale;
    state.view.cy = drag.cy + (e.clientY - drag.y) / state.view.scale;
    redraw();
  });
  svg.addEventListener("wheel", (e) => {
    e.preventDefault();
    const r = svg.getBoundingClientRect();
    const [wx, wy] = toWorld(e.clientX - r.left, e.clientY - r.top);
    const k = Math.exp(-e.deltaY * 0.0015);
    state.view.scale = Math.max(0.05, Math.min(200, state.view.scale * k));
    const [nx, ny] = toWorld(e.clientX - r.left, e.clientY - r.top);
    state.view.cx += wx - nx;
    state.view.cy += wy - ny;
    redraw();
  }, { passive: false });
  svg.addEventListener("dblclick", () => { fit(); redraw(); });
  window.addEventListener("resize", redraw);
}

// ---- live and replay --------------------------------------------------------------------

function showFrame(i) {
  state.index = Math.max(0, Math.min(state.frames.length - 1, i));
  document.getElementById("slider").value = state.index;
  drawFrame();
}

function setupReplay() {
  document.getElementById("replay").hidden = false;
  const slider = document.getElementById("slider");
  slider.max = Math.max(0, state.frames.length - 1);
  slider.addEventListener("input", () => showFrame(Number(slider.value)));
  const play = document.getElementById("play");
  let last = null;
  let simT = 0;
  const step = (now) => {
    if (!state.playing) return;
    const speed = Number(document.getElementById("speed").value);
    if (last !== null) simT += ((now - last) / 1000) * speed;
    last = now;
    let i = state.index;
    while (i + 1 < state.frames.length && state.frames[i + 1].t <= simT) ++i;
    if (i !== state.index) showFrame(i);
    if (i + 1 >= state.frames.length) {
      state.playing = false;
      play.textContent = "play";
      return;
    }
    requestAnimationFrame(step);
  };
  play.addEventListener("click", () => {
    state.playing = !state.playing;
    play.textContent = state.playing ? "pause" : "play";
    if (state.playing) {
      if (state.index + 1 >= state.frames.length) showFrame(0);
      simT = state.frames.length ? state.frames[state.index].t : 0;
      last = null;
      requestAnimationFrame(step);
    }
  });
  showFrame(0);
}

function setupLive() {
  state.index = state.frames.length - 1;
  const source = new EventSource("/api/events");
  source.onmessage = (e) => {
    let frame;
    try {
      frame = JSON.parse(e.data);
    } catch (err) {
      return;
    }
    const last = state.frames[state.frames.length - 1];
    if (last && frame.t <= last.t) return;
    state.frames.push(frame);
    if (state.frames.length > LIVE_FRAMES) state.frames.shift();
    const first = state.index < 0;
    state.index = state.frames.length - 1;
    if (first) { fit(); redraw(); } else { drawFrame(); }
  };
  source.onerror = () => {
    document.getElementById("notice").textContent = "the ground station is not answering";
  };
}

function setupCommands() {
  if (!state.info.allow_commands) return;
  document.getElementById("commands").hidden = false;
  const result = document.getElementById("command-result");
  const send = async (kind) => {
    result.textContent = `${kind}: sending…`;
    try {
      const r = await fetch("/api/command", {
        method: "POST", headers: { "Content-Type": "application/json" },
        body: JSON.stringify({ kind, vehicle: "" }) });
      const body = await r.json();
      result.textContent = `${kind}: ${body.text || body.error || r.status}`;
      result.dataset.status = String(r.status);
    } catch (err) {
      result.textContent = `${kind}: ${err}`;
    }
  };
  document.getElementById("halt").addEventListener("click", () => send("halt"));
  document.getElementById("resume").addEventListener("click", () => send("resume"));
}

async function main() {
  state.info = await (await fetch("/api/info")).json();
  document.getElementById("mode").textContent = state.info.mode;
  state.frames = await (await fetch("/api/frames")).json();
  setupView();
  fit();
  setupCommands();
  if (state.info.mode === "replay") setupReplay(); else setupLive();
  if (state.index < 0 && state.frames.length) state.index = state.frames.length - 1;
  redraw();
  document.body.dataset.ready = "1";
}

main().catch((err) => {
  document.getElementById("notice").textContent = `cannot load the map: ${err}`;
});
