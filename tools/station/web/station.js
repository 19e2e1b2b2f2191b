// shipsim station: the page. Plain JavaScript, no library, nothing fetched but this station's own files and its
// WebSocket (docs/station.md has the messages). Chart frame: local x north, y east (metres, from the scenario's
// geodetic origin), as ShipState; screen: y east to the right, x north up.
"use strict";

const DEG = Math.PI / 180, KNOT = 1852 / 3600;
const COLOURS = ["#ffcf5a", "#7fd8ff", "#ff8fb1", "#a7f07a", "#d0a0ff"];
const MAX_TRACK = 20000;

const S = {
  ships: new Map(),    // ship_id -> {id, colour, info, state, status, waves, track: [[t, x, y]], seenRejections}
  selected: null,
  view: {x_m: 0, y_m: 0, scale: 0.5},  // the chart's centre and pixels per metre
  follow: true,
  ws: null, connected: false, matched: false,
  nextId: 1, pending: new Map(),
  drawn: {},           // ship_id -> what the chart last drew: {tick, sim_time_s, x_m, y_m, heading_rad, sx, sy}
};

const $ = (id) => document.getElementById(id);
const fmt = (v, d) => (typeof v === "number" && isFinite(v) ? v.toFixed(d) : "–");
const wrap360 = (deg) => ((deg % 360) + 360) % 360;

function ship(id) {
  let s = S.ships.get(id);
  if (!s) {
    s = {id, colour: COLOURS[S.ships.size % COLOURS.length], info: null, state: null, status: null, waves: null,
         track: [], seenRejections: 0};
    S.ships.set(id, s);
    const o = document.createElement("option");
    o.value = id; o.textContent = id;
    $("ship-select").appendChild(o);
    if (!S.selected) select(id);
  }
  return s;
}

function select(id) {
  S.selected = id;
  $("ship-select").value = id;
  $("controls-ship").textContent = id;
  renderPanels();
  renderRejections();
}

function log(text) {
  const li = document.createElement("li");
  li.textContent = new Date().toLocaleTimeString() + "  " + text;
  const ul = $("log");
  ul.insertBefore(li, ul.firstChild);
  while (ul.children.length > 30) ul.removeChild(ul.lastChild);
}

// ---- the WebSocket ----------------------------------------------------------------------------------------------
function connect() {
  const token = new URLSearchParams(location.search).get("token");
  const url = `ws://${location.host}/ws` + (token ? `?token=${encodeURIComponent(token)}` : "");
  const ws = new WebSocket(url);
  S.ws = ws;
  ws.onopen = () => { S.connected = true; log("connected to the station"); renderLink(); };
  ws.onclose = () => {
    if (S.connected) log("connection to the station lost; retrying");
    S.connected = false; S.ws = null; renderLink();
    setTimeout(connect, 1000);
  };
  ws.onmessage = (ev) => {
    let m;
    try { m = JSON.parse(ev.data); } catch (e) { log("bad message from the station"); return; }
    onMessage(m);
  };
}

function onMessage(m) {
  switch (m.type) {
    case "link": S.matched = m.simulator_matched; S.linkInfo = m; renderLink(); break;
    case "ship_info": ship(m.data.ship_id).info = m.data; renderPanels(); break;
    case "track": {
      const s = ship(m.ship_id);
      s.track = m.points.slice();
      break;
    }
    case "ship_state": {
      const s = ship(m.data.ship_id), d = m.data;
      if (s.state && d.sim_time_s < s.state.sim_time_s) s.track = [];  // the simulator was reset
      const last = s.track[s.track.length - 1];
      if (!last || d.sim_time_s - last[0] >= 0.5) s.track.push([d.sim_time_s, d.x_m, d.y_m]);
      if (s.track.length > MAX_TRACK) s.track.splice(0, MAX_TRACK / 10);
      s.state = d;
      if (s.id === S.selected) $("sim-clock").textContent = `sim ${fmt(d.sim_time_s, 1)} s  tick ${d.tick}`;
      renderPanels();
      break;
    }
    case "sim_status": ship(m.data.ship_id).status = m.data; renderPanels(); renderRejections(); break;
    case "wave_field": ship(m.data.ship_id).waves = m.data; renderWaveLegend(); break;
    case "command_result": {
      const el = $("last-result");
      if (m.ok) { el.className = "ok"; el.textContent = `sent to ${m.ship_id}: ${m.sent}`; }
      else { el.className = "bad"; el.textContent = `not sent: ${m.error}`; }
      log(el.textContent);
      S.pending.delete(m.id);
      break;
    }
    case "error": log("station: " + m.error); break;
  }
}

function send(action, args) {
  const el = $("last-result");
  if (!S.selected) { el.className = "bad"; el.textContent = "no ship to command yet"; return; }
  if (!S.ws || !S.connected) { el.className = "bad"; el.textContent = "not connected to the station"; return; }
  const id = S.nextId++;
  S.pending.set(id, {action, args});
  S.ws.send(JSON.stringify({type: "command", id, ship_id: S.selected, action, args}));
}

function renderLink() {
  const el = $("link");
  if (!S.connected) { el.className = "bad"; el.textContent = "station: not connected"; return; }
  el.className = S.matched ? "ok" : "bad";
  el.textContent = S.matched ? `station: connected, simulator on DDS domain ${S.linkInfo ? S.linkInfo.dds_domain : "?"}`
                             : "station: connected, no simulator on DDS";
}

// ---- panels -----------------------------------------------------------------------------------------------------
let panelsDue = false;
function renderPanels() {
  if (panelsDue) return;
  panelsDue = true;
  requestAnimationFrame(() => { panelsDue = false; drawPanels(); });
}

function drawPanels() {
  const box = $("conning");
  for (const s of S.ships.values()) {
    let card = document.getElementById("card-" + s.id);
    if (!card) {
      card = document.createElement("div");
      card.id = "card-" + s.id;
      card.className = "card";
      card.onclick = () => select(s.id);
      box.appendChild(card);
    }
    card.classList.toggle("selected", s.id === S.selected);
    const d = s.state || {}, st = s.status || {}, info = s.info || {};
    const flags = d.status_flags || 0;
    const stw = Math.hypot(d.u_mps, d.v_mps);
    const rows = [
      ["heading", `${fmt(wrap360(d.heading_rad / DEG), 1)}°`, "ROT", `${fmt(d.r_radps / DEG * 60, 1)}°/min`],
      ["SOG", `${fmt(d.sog_mps / KNOT, 2)} kn`, "STW", `${fmt(stw / KNOT, 2)} kn`],
      ["COG", `${fmt(wrap360(d.cog_rad / DEG), 1)}°`, "roll", `${fmt(d.roll_rad / DEG, 1)}°`],
      ["rudder ord", `${fmt(d.rudder_ordered_rad / DEG, 1)}°`, "actual", `${fmt(d.rudder_actual_rad / DEG, 1)}°`],
      ["engine ord", `${fmt(d.rps_ordered * 60, 1)} rpm`, "actual", `${fmt(d.rps_actual * 60, 1)} rpm`],
      ["drift X", `${fmt(d.wave_x_n / 1e3, 1)} kN`, "Y", `${fmt(d.wave_y_n / 1e3, 1)} kN`],
      ["drift N", `${fmt(d.wave_n_nm / 1e3, 0)} kNm`, "pitch", `${fmt(d.pitch_rad / DEG, 1)}°`],
      ["position", `x ${fmt(d.x_m, 0)} m`, "", `y ${fmt(d.y_m, 0)} m`],
      ["tick p50/p99", `${fmt(st.tick_compute_us_p50, 1)}/${fmt(st.tick_compute_us_p99, 1)} µs`,
       "overruns", `${st.overruns ?? "–"}`],
      ["wake p99", `${fmt(st.wake_latency_us_p99, 1)} µs`, "loop", `${st.mode ?? "–"} ${fmt(st.rate_hz, 0)} Hz`],
    ];
    const keys = ["heading", "rot", "sog", "stw", "cog", "roll", "rudder_ordered", "rudder_actual", "engine_ordered",
                  "engine_actual", "drift_x", "drift_y", "drift_n", "pitch", "x", "y", "tick", "overruns", "wake",
                  "loop"];
    // a ship with a seakeeping worker (the live panel solver): its weight in the drift, and its own faults
    if (st.worker_results > 0) {
      rows.push(["panel weight", `${fmt(st.worker_weight, 2)}`, "faults",
                 `div ${st.worker_diverged ?? 0} · rej ${(st.worker_rejected_nonfinite ?? 0) +
                   (st.worker_rejected_implausible ?? 0)} · exc ${st.worker_exceptions ?? 0} · ` +
                 `stall ${st.worker_stalls ?? 0} · restarts ${st.worker_restarts ?? 0}`]);
      keys.push("worker_weight", "worker_faults");
    }
    let k = 0, html = "";
    for (const r of rows) {
      html += `<tr><td class="k">${r[0]}</td><td class="v" data-field="${keys[k++]}">${r[1]}</td>` +
              `<td class="k">${r[2]}</td><td class="v" data-field="${keys[k++]}">${r[3]}</td></tr>`;
    }
    let title = `${s.id}` + (info.name ? ` — ${info.name}` : "") + (info.lpp_m ? ` (${fmt(info.lpp_m, 0)} m)` : "");
    let fl = "";
    if ((flags & 4) || st.paused) fl += `<span class="flag" data-flag="paused">PAUSED</span>`;
    if (flags & 1) fl += `<span class="flag">RUDDER WATCHDOG</span>`;
    if (flags & 16) fl += `<span class="flag">PROGRAM OWNS RUDDER</span>`;
    // the seakeeping worker (ShipState status_flags bits 5-7, docs/dds.md)
    if (flags & 128) {
      fl += `<span class="flag" data-flag="seakeeping-table" title="the live panel solver has no usable answer ` +
            `(warming up, restarting, near tau = 1/4, diverged, rejected or stalled): the drift is the table ` +
            `model's">SEAKEEPING ON TABLE</span>`;
    }
    if (flags & 32) fl += `<span class="flag" data-flag="worker-rejected">WORKER ANSWER REJECTED</span>`;
    if (flags & 64) fl += `<span class="flag" data-flag="worker-stalled">WORKER STALLED</span>`;
    // another simulator publishes this ship id: the card shows both processes' samples, mixed
    if (st.ship_id_clashes > 0) {
      fl += `<span class="flag" data-flag="ship-id-clash" title="another simulator publishes ship id ` +
            `${escapeHtml(s.id)}: give each process its own --ship-id">SHIP ID CLASH (${st.ship_id_clashes})</span>`;
    }
    card.innerHTML = `<h3 style="color:${s.colour}">${escapeHtml(title)}${fl}</h3><table>${html}</table>`;
  }
}

function escapeHtml(t) {
  return String(t).replace(/[&<>"]/g, (c) => ({"&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;"}[c]));
}

function renderRejections() {
  const s = S.ships.get(S.selected);
  const ul = $("rejections");
  const rej = s && s.status && Array.isArray(s.status.recent_rejections) ? s.status.recent_rejections : [];
  ul.innerHTML = "";
  if (rej.length === 0) { ul.innerHTML = `<li class="none">none</li>`; return; }
  const total = s.status.dds_commands_rejected + s.status.can_rejected;
  const fresh = Math.max(0, total - s.seenRejections);
  for (let i = rej.length - 1; i >= 0; --i) {
    const r = rej[i];
    const li = document.createElement("li");
    li.textContent = `t ${fmt(r.sim_time_s, 1)} s  ${r.source}: ${r.reason}`;
    li.dataset.reason = r.reason;
    if (rej.length - 1 - i < fresh) li.className = "new";
    ul.appendChild(li);
  }
  setTimeout(() => { s.seenRejections = total; }, 5000);
}

function renderWaveLegend() {
  const s = S.ships.get(S.selected);
  const w = s && s.waves;
  const el = $("wave-legend");
  if (!w) { el.textContent = ""; return; }
  const kind = ["regular", "JONSWAP", "Pierson–Moskowitz"][w.spectrum] || "?";
  const hs = w.spectrum === 0 ? "H" : "Hs", tp = w.spectrum === 0 ? "T" : "Tp";
  el.textContent = w.height_m > 0
      ? `waves: ${kind} ${hs} ${fmt(w.height_m, 2)} m ${tp} ${fmt(w.period_s, 2)} s from ` +
        `${fmt(wrap360(w.direction_rad / DEG), 0)}°` + (w.ramp < 1 ? ` (ramping ${fmt(w.ramp * 100, 0)} %)` : "")
      : "waves: calm";
  el.dataset.height = w.height_m; el.dataset.period = w.period_s; el.dataset.direction = w.direction_rad;
  el.dataset.spectrum = w.spectrum;
}

// ---- the chart --------------------------------------------------------------------------------------------------
const chart = $("chart"), canvas = $("waves"), svg = $("overlay");
const SVGNS = "http://www.w3.org/2000/svg";

function size() { return {w: chart.clientWidth, h: chart.clientHeight}; }
function toScreen(x_m, y_m) {
  const {w, h} = size();
  return [w / 2 + (y_m - S.view.y_m) * S.view.scale, h / 2 - (x_m - S.view.x_m) * S.view.scale];
}
function toWorld(sx, sy) {
  const {w, h} = size();
  return [S.view.x_m - (sy - h / 2) / S.view.scale, S.view.y_m + (sx - w / 2) / S.view.scale];
}
function nice(v) {  // 1, 2, 5 x 10^n at or above v
  const p = Math.pow(10, Math.floor(Math.log10(v)));
  for (const m of [1, 2, 5, 10]) if (m * p >= v) return m * p;
  return 10 * p;
}
function el(name, attrs, text) {
  const e = document.createElementNS(SVGNS, name);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (text !== undefined) e.textContent = text;
  return e;
}

// WGS-84 radii at the origin's latitude: metres per radian of latitude (M) and of longitude (N cos lat)
function geoScale(lat0_deg) {
  const a = 6378137, e2 = 6.69437999014e-3, s = Math.sin(lat0_deg * DEG);
  const w = Math.sqrt(1 - e2 * s * s);
  return {m: a * (1 - e2) / (w * w * w), n: a / w * Math.cos(lat0_deg * DEG)};
}
function latLonText(deg, pos, neg) {
  const a = Math.abs(deg), d = Math.floor(a + 1e-9), mn = (a - d) * 60;
  return `${d}°${mn.toFixed(1).padStart(4, "0")}'${deg >= 0 ? pos : neg}`;
}

function draw() {
  const {w, h} = size();
  if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
  svg.setAttribute("viewBox", `0 0 ${w} ${h}`);
  const own = S.ships.get(S.selected);
  if (S.follow && own && own.state) { S.view.x_m = own.state.x_m; S.view.y_m = own.state.y_m; }
  drawWaves(own);
  while (svg.firstChild) svg.removeChild(svg.firstChild);
  drawGrid(w, h, own);
  for (const s of S.ships.values()) drawShip(s);
  drawScaleBar(h);
  requestAnimationFrame(draw);
}

function drawWaves(own) {
  const ctx = canvas.getContext("2d");
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const wf = own && own.waves;
  if (!wf || !wf.nx || !wf.ny || !wf.elevation_m || wf.elevation_m.length !== wf.nx * wf.ny) return;
  if (wf !== drawWaves.lastField) {  // colour the grid once per WaveField
    const img = new ImageData(wf.ny, wf.nx);
    const amp = Math.max(wf.height_m / 2, 0.05);
    for (let i = 0; i < wf.nx; ++i) {       // row i: x north, increasing
      for (let j = 0; j < wf.ny; ++j) {     // column j: y east, increasing
        const z = Math.max(-1, Math.min(1, wf.elevation_m[i * wf.ny + j] / amp));
        const p = ((wf.nx - 1 - i) * wf.ny + j) * 4;  // image row 0 = the northernmost
        // trough: deep blue, crest: pale foam
        img.data[p] = 30 + 110 * (z + 1);
        img.data[p + 1] = 70 + 90 * (z + 1);
        img.data[p + 2] = 120 + 65 * (z + 1);
        img.data[p + 3] = 210;
      }
    }
    const off = document.createElement("canvas");
    off.width = wf.ny; off.height = wf.nx;
    off.getContext("2d").putImageData(img, 0, 0);
    drawWaves.lastField = wf; drawWaves.image = off;
  }
  const half_x = (wf.nx - 1) / 2 * wf.spacing_m, half_y = (wf.ny - 1) / 2 * wf.spacing_m;
  const [sx0, sy0] = toScreen(wf.center_x_m + half_x + wf.spacing_m / 2, wf.center_y_m - half_y - wf.spacing_m / 2);
  const side = S.view.scale * wf.spacing_m;
  ctx.imageSmoothingEnabled = true;
  ctx.drawImage(drawWaves.image, sx0, sy0, wf.ny * side, wf.nx * side);
}

function drawGrid(w, h, own) {
  const step = nice(110 / S.view.scale);
  const [xTop, yLeft] = toWorld(0, 0), [xBottom, yRight] = toWorld(w, h);
  const g = el("g", {id: "grid"});
  for (let y = Math.ceil(yLeft / step) * step; y <= yRight; y += step) {
    const [sx] = toScreen(0, y);
    g.appendChild(el("line", {class: "grid", x1: sx, y1: 0, x2: sx, y2: h}));
    g.appendChild(el("text", {x: sx + 3, y: h - 24}, `y ${Math.round(y)} m`));
  }
  for (let x = Math.ceil(xBottom / step) * step; x <= xTop; x += step) {
    const [, sy] = toScreen(x, 0);
    g.appendChild(el("line", {class: "grid", x1: 0, y1: sy, x2: w, y2: sy}));
    g.appendChild(el("text", {x: 3, y: sy - 3}, `x ${Math.round(x)} m`));
  }
  // latitude and longitude from the scenario's geodetic origin (ShipInfo), a local tangent plane
  const info = own && own.info;
  if (info && isFinite(info.origin_lat_deg) && isFinite(info.origin_lon_deg)) {
    const gs = geoScale(info.origin_lat_deg);
    const lat = (x) => info.origin_lat_deg + x / gs.m / DEG, lon = (y) => info.origin_lon_deg + y / gs.n / DEG;
    const minutes = [0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 15, 30, 60, 120, 300, 600];
    const pick = (mPerMin) => minutes.find((m) => m * mPerMin * S.view.scale >= 160) || 600;
    const dLat = pick(gs.m * DEG / 60) / 60, dLon = pick(gs.n * DEG / 60) / 60;
    for (let la = Math.ceil(lat(xBottom) / dLat) * dLat; la <= lat(xTop); la += dLat) {
      const [, sy] = toScreen((la - info.origin_lat_deg) * DEG * gs.m, 0);
      g.appendChild(el("line", {class: "geo", x1: 0, y1: sy, x2: w, y2: sy}));
      g.appendChild(el("text", {class: "geo-label", x: w - 80, y: sy - 3}, latLonText(la, "N", "S")));
    }
    for (let lo = Math.ceil(lon(yLeft) / dLon) * dLon; lo <= lon(yRight); lo += dLon) {
      const [sx] = toScreen(0, (lo - info.origin_lon_deg) * DEG * gs.n);
      g.appendChild(el("line", {class: "geo", x1: sx, y1: 0, x2: sx, y2: h}));
      g.appendChild(el("text", {class: "geo-label", x: sx + 3, y: 12}, latLonText(lo, "E", "W")));
    }
  }
  svg.appendChild(g);
}

// Each ship's x/y are from its own scenario's geodetic origin; the chart's frame is the selected ship's. Another
// origin is placed by its latitude and longitude on the selected ship's tangent plane (exact when they agree).
function offsetOf(s) {
  const ref = S.ships.get(S.selected);
  const a = ref && ref.info, b = s.info;
  if (!a || !b || s === ref || (a.origin_lat_deg === b.origin_lat_deg && a.origin_lon_deg === b.origin_lon_deg))
    return [0, 0];
  const gs = geoScale(a.origin_lat_deg);
  return [(b.origin_lat_deg - a.origin_lat_deg) * DEG * gs.m, (b.origin_lon_deg - a.origin_lon_deg) * DEG * gs.n];
}

function drawShip(s) {
  const [ox, oy] = offsetOf(s);
  if (s.track.length > 1 || s.state) {
    const pts = s.track.map((p) => toScreen(p[1] + ox, p[2] + oy));
    if (s.state) pts.push(toScreen(s.state.x_m + ox, s.state.y_m + oy));
    svg.appendChild(el("polyline", {class: "track", stroke: s.colour, id: "track-" + s.id,
                                    points: pts.map((p) => `${p[0].toFixed(1)},${p[1].toFixed(1)}`).join(" ")}));
  }
  const d = s.state;
  if (!d) return;
  const [sx, sy] = toScreen(d.x_m + ox, d.y_m + oy);
  const L = (s.info && s.info.lpp_m) || 100, B = (s.info && s.info.breadth_m) || L / 7;
  const k = S.view.scale, hl = L / 2 * k, hb = B / 2 * k;
  // the hull to scale about the reference point (midship), bow up, then turned to the heading
  const hull = [[-hb, hl * 0.55], [-hb, hl], [hb, hl], [hb, hl * 0.55], [hb, -hl * 0.45], [0, -hl],
                [-hb, -hl * 0.45]];
  const g = el("g", {id: "ship-" + s.id, class: "ship",
                     transform: `translate(${sx.toFixed(2)},${sy.toFixed(2)}) ` +
                                `rotate(${(d.heading_rad / DEG).toFixed(3)})`});
  g.dataset.tick = d.tick; g.dataset.xM = d.x_m; g.dataset.yM = d.y_m; g.dataset.headingRad = d.heading_rad;
  g.appendChild(el("polygon", {class: "hull", fill: s.colour, points: hull.map((p) => p.join(",")).join(" ")}));
  // one minute ahead on the course over ground, in the chart's frame (so outside the rotation)
  svg.appendChild(g);
  const ahead = 60 * d.sog_mps;
  const [vx, vy] = toScreen(d.x_m + ox + ahead * Math.cos(d.cog_rad), d.y_m + oy + ahead * Math.sin(d.cog_rad));
  svg.appendChild(el("line", {class: "vector", stroke: s.colour, x1: sx, y1: sy, x2: vx, y2: vy}));
  svg.appendChild(el("circle", {class: "ref", id: "ref-" + s.id, cx: sx, cy: sy, r: 3}));
  svg.appendChild(el("text", {x: sx + Math.max(hb, 6) + 6, y: sy}, s.id));
  S.drawn[s.id] = {tick: d.tick, sim_time_s: d.sim_time_s, x_m: d.x_m, y_m: d.y_m, heading_rad: d.heading_rad,
                   chart_x_m: d.x_m + ox, chart_y_m: d.y_m + oy, sx, sy};
}

function drawScaleBar(h) {
  const len_m = nice(120 / S.view.scale), px = len_m * S.view.scale;
  const x0 = 14, y0 = h - 44;
  svg.appendChild(el("rect", {class: "scale-back", x: x0 - 6, y: y0 - 24, width: px + 12, height: 30, rx: 3}));
  svg.appendChild(el("path", {class: "scale-bar", id: "scale-bar",
                              d: `M${x0},${y0 - 6} V${y0} H${x0 + px} V${y0 - 6}`}));
  svg.appendChild(el("text", {x: x0 + 4, y: y0 - 8, id: "scale-label"},
                     len_m >= 1000 ? `${len_m / 1000} km` : `${len_m} m`));
}

// ---- pan, zoom, follow ------------------------------------------------------------------------------------------
function setFollow(on) { S.follow = on; $("btn-follow").classList.toggle("on", on); }
function zoomAt(factor, sx, sy) {
  const [x, y] = toWorld(sx, sy);
  S.view.scale = Math.max(0.005, Math.min(50, S.view.scale * factor));
  const [x2, y2] = toWorld(sx, sy);
  if (!S.follow) { S.view.x_m += x - x2; S.view.y_m += y - y2; }
}
let drag = null;
chart.addEventListener("mousedown", (e) => { drag = {x: e.clientX, y: e.clientY}; chart.style.cursor = "grabbing"; });
window.addEventListener("mouseup", () => { drag = null; chart.style.cursor = "grab"; });
window.addEventListener("mousemove", (e) => {
  const r = chart.getBoundingClientRect();
  const [x, y] = toWorld(e.clientX - r.left, e.clientY - r.top);
  if (e.clientX >= r.left && e.clientX <= r.right && e.clientY >= r.top && e.clientY <= r.bottom)
    $("cursor-pos").textContent = `cursor x ${x.toFixed(0)} m  y ${y.toFixed(0)} m`;
  if (!drag) return;
  setFollow(false);
  S.view.x_m += (e.clientY - drag.y) / S.view.scale;
  S.view.y_m -= (e.clientX - drag.x) / S.view.scale;
  drag = {x: e.clientX, y: e.clientY};
});
chart.addEventListener("wheel", (e) => {
  e.preventDefault();
  const r = chart.getBoundingClientRect();
  zoomAt(e.deltaY < 0 ? 1.25 : 0.8, e.clientX - r.left, e.clientY - r.top);
}, {passive: false});
$("btn-follow").onclick = () => setFollow(!S.follow);
$("btn-zoom-in").onclick = () => { const {w, h} = size(); zoomAt(1.5, w / 2, h / 2); };
$("btn-zoom-out").onclick = () => { const {w, h} = size(); zoomAt(1 / 1.5, w / 2, h / 2); };
$("btn-clear-track").onclick = () => { for (const s of S.ships.values()) s.track = []; };
$("ship-select").onchange = (e) => select(e.target.value);

// ---- controls ---------------------------------------------------------------------------------------------------
$("btn-pause").onclick = () => send("pause", []);
$("btn-resume").onclick = () => send("resume", []);
$("btn-reset").onclick = () => send("reset", []);
function spectrumChanged() {
  const sp = $("wave-spectrum").value;
  document.querySelector(".irregular").classList.toggle("hidden", sp === "regular");
  $("wave-h-label").textContent = sp === "regular" ? "H" : "Hs";
  $("wave-t-label").textContent = sp === "regular" ? "T" : "Tp";
}
$("wave-spectrum").onchange = spectrumChanged;
spectrumChanged();
// values go to the station as typed: it parses them as `shipsim instructor waves ...` does, the simulator checks them
$("apply-waves").onclick = () => {
  const sp = $("wave-spectrum").value, v = (id) => $(id).value.trim();
  const args = [v("wave-h"), v("wave-t"), v("wave-dir")];
  if (sp === "regular") return send("waves", args);
  const extra = sp === "jonswap" ? ["gamma", v("wave-gamma")] : [];
  send("waves", [sp, ...args, ...extra, "spreading", v("wave-spreading"), "seed", v("wave-seed")]);
};
$("calm-waves").onclick = () => send("waves", ["0", "10", "0"]);
$("order-rudder").onclick = () => send("rudder", [$("rudder-deg").value.trim()]);
$("order-telegraph").onclick = () => send("telegraph", [$("telegraph-rpm").value.trim()]);

// for tests and the curious: the chart's view and what it last drew
window.station = {
  state: S,
  view: () => ({...S.view, follow: S.follow, ...size()}),
  setView: (v) => { if ("follow" in v) setFollow(v.follow); Object.assign(S.view, {x_m: v.x_m ?? S.view.x_m,
                    y_m: v.y_m ?? S.view.y_m, scale: v.scale ?? S.view.scale}); },
  drawn: () => S.drawn,
};

connect();
requestAnimationFrame(draw);
