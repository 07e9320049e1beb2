// gnplab's replay page: animates the traces held in #gnplab-data on the pitch, drawn as the trace
// pictures are (same scale, margins and colours). No library and no request: the page is one file.
// Scripting contract (docs/replay.md): window.gnplabReplay and body[data-state].
"use strict";
(function () {
  const body = document.body;
  const errors = [];
  const noteError = (message) => {
    errors.push(String(message));
    body.dataset.errors = String(errors.length);
    body.dataset.lastError = String(message);
  };
  // Capturing: a resource that failed to load is reported too (its error event does not bubble).
  window.addEventListener("error", (e) => noteError(e.message || "failed to load " + (e.target && (e.target.src || e.target.href))), true);
  window.addEventListener("unhandledrejection", (e) => noteError(e.reason));
  // A request the page's policy refused: there should be none (a test checks).
  document.addEventListener("securitypolicyviolation", (e) => noteError("blocked request: " + e.blockedURI));

  const data = JSON.parse(document.getElementById("gnplab-data").textContent);
  const pitch = data.pitch;
  const field = data.field;
  const traces = data.traces;
  const PALETTE = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf"];
  const NODE_COLOURS = ["#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#edc948", "#b07aa1", "#ff9da7",
                        "#9c755f", "#bab0ac", "#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02"];
  const COLOURS = { pitch: "#184626", gridMinor: "#245834", gridMajor: "#3a744c", wall: "#505050", ink: "#1e1e1e",
                    paper: "#fafafa", white: "#ffffff", red: "#e62828", black: "#000000" };

  // ---- options from the URL: #autoplay&speed=max&trace=random1&step=120&trail=off
  const params = new URLSearchParams(location.hash.slice(1));
  const parseSpeed = (s) => (s === "max" ? "max" : Math.max(0.01, Number(s) || 1));

  // ---- state
  let shown = [];        // indices of the traces drawn, the first in focus
  let step = 0;          // the current step number
  let playing = false;
  let speed = params.has("speed") ? parseSpeed(params.get("speed")) : 1;
  let trail = params.get("trail") !== "off";
  let timer = null;
  let lastTick = 0;
  let carry = 0;         // fraction of a step not yet played

  const lastStep = () => Math.max(0, ...shown.map((i) => traces[i].step[traces[i].step.length - 1]));
  /// The last kept row of trace t at or before step s (binary search over its step numbers).
  const rowAt = (t, s) => {
    const steps = t.step;
    let lo = 0, hi = steps.length - 1;
    if (s >= steps[hi]) return hi;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (steps[mid] <= s) lo = mid; else hi = mid - 1;
    }
    return lo;
  };
  const lighten = (hex, t) => {
    const v = parseInt(hex.slice(1), 16);
    const mix = (c) => Math.round(c + (255 - c) * t);
    return "rgb(" + mix(v >> 16) + "," + mix((v >> 8) & 255) + "," + mix(v & 255) + ")";
  };
  // One trace shown: the thesis's white robot and red ball; several: a colour each (as the pictures).
  const robotColour = (k) => (shown.length <= 1 ? COLOURS.white : PALETTE[k % PALETTE.length]);
  const ballColour = (k) => (shown.length <= 1 ? COLOURS.red : lighten(PALETTE[k % PALETTE.length], 0.55));
  const seriesColour = (k) => PALETTE[k % PALETTE.length];

  // ---- the pitch
  const canvas = document.getElementById("pitch");
  canvas.width = pitch.width;
  canvas.height = pitch.height;
  const ctx = canvas.getContext("2d");
  const toPx = (x, y) => [pitch.left + x * pitch.scale, pitch.bottom - y * pitch.scale];
  const background = document.createElement("canvas");
  background.width = canvas.width;
  background.height = canvas.height;
  (function drawBackground() {
    const g = background.getContext("2d");
    const [x0, y0] = toPx(0, 0);
    const [x1, y1] = toPx(field.width, field.height);
    const w = pitch.wall;
    g.fillStyle = COLOURS.paper;
    g.fillRect(0, 0, background.width, background.height);
    g.fillStyle = COLOURS.pitch;
    g.fillRect(x0, y1, x1 - x0, y0 - y1);
    g.font = "14px 'DejaVu Sans', Arial, sans-serif";
    g.fillStyle = COLOURS.ink;
    if (pitch.grid) {
      for (const [c, every] of [[COLOURS.gridMinor, 10], [COLOURS.gridMajor, 50]]) {
        g.fillStyle = c;
        for (let x = every; x < field.width; x += every) g.fillRect(Math.floor(toPx(x, 0)[0]), y1, 1, y0 - y1);
        for (let y = every; y < field.height; y += every) g.fillRect(x0, Math.floor(toPx(0, y)[1]), x1 - x0, 1);
      }
      g.fillStyle = COLOURS.ink;
      g.textAlign = "center";
      g.textBaseline = "top";
      for (let x = 0; x <= field.width + 1e-9; x += 50) g.fillText(String(x), toPx(x, 0)[0], y0 + w + 8);
      g.textAlign = "right";
      g.textBaseline = "middle";
      for (let y = 0; y <= field.height + 1e-9; y += 50) g.fillText(String(y), x0 - w - 8, toPx(0, y)[1]);
    }
    g.fillStyle = COLOURS.wall;
    g.fillRect(x0 - w, y1 - w, x1 - x0 + 2 * w, w);  // Wall 1, top
    g.fillRect(x1, y1 - w, w, y0 - y1 + 2 * w);      // Wall 2, right
    g.fillRect(x0 - w, y0, x1 - x0 + 2 * w, w);      // Wall 3, bottom
    g.fillRect(x0 - w, y1 - w, w, y0 - y1 + 2 * w);  // Wall 4, left
    g.fillStyle = COLOURS.ink;
    g.textAlign = "center";
    g.textBaseline = "bottom";
    const midX = 0.5 * (x0 + x1), midY = 0.5 * (y0 + y1);
    g.fillText("Wall 1", midX, y1 - w - 8);
    g.textBaseline = "top";
    g.fillText("Wall 3", midX, y0 + w + (pitch.grid ? 30 : 8));
    for (const [label, x, angle] of [["Wall 2", x1 + w + 16, -Math.PI / 2], ["Wall 4", 16, -Math.PI / 2]]) {
      g.save();
      g.translate(x, midY);
      g.rotate(angle);
      g.textBaseline = "middle";
      g.fillText(label, 0, 0);
      g.restore();
    }
  })();

  function drawPitch() {
    ctx.drawImage(background, 0, 0);
    const scale = pitch.scale;
    const half = 0.5 * field.robot;
    shown.forEach((i, k) => {
      const t = traces[i];
      const row = rowAt(t, step);
      if (trail && row > 0) {
        for (const [xs, ys, colour] of [[t.rx, t.ry, robotColour(k)], [t.bx, t.by, ballColour(k)]]) {
          ctx.strokeStyle = colour;
          ctx.lineWidth = 1.5;
          ctx.lineJoin = "round";
          ctx.beginPath();
          for (let r = 0; r <= row; ++r) {
            const [px, py] = toPx(xs[r], ys[r]);
            if (r === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
          }
          ctx.stroke();
        }
      }
      // Start markers (with the trail): a ring the robot's half size round its start, one the ball's diameter round the ball's.
      ctx.lineWidth = 1.5;
      if (trail) for (const [x, y, radius, colour] of [[t.rx[0], t.ry[0], half * scale, robotColour(k)],
                                              [t.bx[0], t.by[0], field.ball * scale, ballColour(k)]]) {
        ctx.strokeStyle = colour;
        ctx.beginPath();
        ctx.arc(...toPx(x, y), radius, 0, 2 * Math.PI);
        ctx.stroke();
      }
      // The robot: a square with its heading marked; the ball: a disc with a dark rim.
      const th = (t.heading[row] * Math.PI) / 180;
      const fx = Math.cos(th), fy = Math.sin(th), sx = -fy, sy = fx;
      const cx = t.rx[row], cy = t.ry[row];
      ctx.fillStyle = robotColour(k);
      ctx.beginPath();
      [[1, 1], [-1, 1], [-1, -1], [1, -1]].forEach(([a, b], n) => {
        const [px, py] = toPx(cx + half * (a * fx + b * sx), cy + half * (a * fy + b * sy));
        if (n === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
      });
      ctx.closePath();
      ctx.fill();
      ctx.strokeStyle = COLOURS.pitch;
      ctx.lineWidth = Math.max(2, 0.4 * scale);
      ctx.lineCap = "butt";
      ctx.beginPath();
      ctx.moveTo(...toPx(cx, cy));
      ctx.lineTo(...toPx(cx + half * fx, cy + half * fy));
      ctx.stroke();
      const [bx, by] = toPx(t.bx[row], t.by[row]);
      const radius = 0.5 * field.ball * scale;
      ctx.fillStyle = COLOURS.black;
      ctx.beginPath();
      ctx.arc(bx, by, radius + 1, 0, 2 * Math.PI);
      ctx.fill();
      ctx.fillStyle = ballColour(k);
      ctx.beginPath();
      ctx.arc(bx, by, radius, 0, 2 * Math.PI);
      ctx.fill();
    });
  }

  // ---- the time series under the pitch: one strip each, a cursor at the current step
  const seriesCanvas = document.getElementById("series");
  const sctx = seriesCanvas.getContext("2d");
  const STRIPS = [
    { key: "ballAngle", label: "angle from ball (deg)", lo: -180, hi: 180, ticks: [-180, -90, 0, 90, 180] },
    { key: "speed", label: "speed (cm/step)", lo: 0, hi: null },
    { key: "wall", label: "nearest wall (cm)", lo: 0, hi: null },
  ];
  const STRIP_H = 70, TIMELINE_H = 26, MARGIN_L = 56, MARGIN_R = 12, GAP = 22;
  const seriesBackground = document.createElement("canvas");
  const focus = () => (shown.length ? traces[shown[0]] : null);
  const hasNodes = (t) => t && t.node.length > 0;
  const nodeColour = new Map();
  const colourOfNode = (id) => {
    if (!nodeColour.has(id)) nodeColour.set(id, NODE_COLOURS[nodeColour.size % NODE_COLOURS.length]);
    return nodeColour.get(id);
  };
  const stripX = (s) => MARGIN_L + (s / Math.max(1, lastStep())) * (seriesCanvas.width - MARGIN_L - MARGIN_R);

  function drawSeriesBackground() {
    const width = canvas.width;
    const timeline = hasNodes(focus());
    const height = GAP + STRIPS.length * (STRIP_H + GAP) + (timeline ? TIMELINE_H + GAP + 18 : 0);
    seriesCanvas.width = seriesBackground.width = width;
    seriesCanvas.height = seriesBackground.height = height;
    const g = seriesBackground.getContext("2d");
    g.fillStyle = COLOURS.paper;
    g.fillRect(0, 0, width, height);
    g.font = "12px 'DejaVu Sans', Arial, sans-serif";
    const right = width - MARGIN_R;
    STRIPS.forEach((strip, n) => {
      const top = GAP + n * (STRIP_H + GAP);
      let hi = strip.hi;
      if (hi === null) {
        hi = 1e-9;
        for (const i of shown) for (const v of traces[i][strip.key]) hi = Math.max(hi, v);
        hi = niceCeil(hi);
      }
      const y = (v) => top + STRIP_H - ((v - strip.lo) / (hi - strip.lo)) * STRIP_H;
      g.fillStyle = "#ffffff";
      g.fillRect(MARGIN_L, top, right - MARGIN_L, STRIP_H);
      g.strokeStyle = "#e1e1e1";
      g.fillStyle = COLOURS.ink;
      g.textAlign = "right";
      g.textBaseline = "middle";
      const ticks = strip.ticks || [strip.lo, 0.5 * (strip.lo + hi), hi];
      for (const v of ticks) {
        g.beginPath();
        g.moveTo(MARGIN_L, Math.round(y(v)) + 0.5);
        g.lineTo(right, Math.round(y(v)) + 0.5);
        g.stroke();
        g.fillText(formatTick(v), MARGIN_L - 4, y(v));
      }
      g.textAlign = "left";
      g.textBaseline = "bottom";
      g.fillText(strip.label, MARGIN_L, top - 3);
      shown.forEach((i, k) => {
        const t = traces[i];
        g.strokeStyle = seriesColour(k);
        g.lineWidth = 1.25;
        g.beginPath();
        t.step.forEach((s, r) => {
          if (r === 0) g.moveTo(stripX(s), y(t[strip.key][r])); else g.lineTo(stripX(s), y(t[strip.key][r]));
        });
        g.stroke();
      });
      g.strokeStyle = "#999";
      g.strokeRect(MARGIN_L + 0.5, top + 0.5, right - MARGIN_L - 1, STRIP_H - 1);
    });
    const axisTop = GAP + STRIPS.length * (STRIP_H + GAP) - GAP + 4;
    g.fillStyle = COLOURS.ink;
    g.textAlign = "center";
    g.textBaseline = "top";
    for (const s of stepTicks(lastStep())) g.fillText(String(s), stripX(s), axisTop);
    if (timeline) {
      // The node in charge per step (the focused trace), a colour per node, named on the right.
      const t = focus();
      const top = axisTop + 18 + GAP - 6;
      g.textAlign = "left";
      g.textBaseline = "bottom";
      g.fillText("node in charge (" + t.label + ")", MARGIN_L, top - 3);
      for (let r = 1; r < t.step.length; ++r) {
        if (t.node[r] < 0) continue;
        g.fillStyle = colourOfNode(t.node[r]);
        const x0 = stripX(t.step[r - 1]), x1 = stripX(t.step[r]);
        g.fillRect(x0, top, Math.max(1, x1 - x0), TIMELINE_H);
      }
      g.strokeStyle = "#999";
      g.strokeRect(MARGIN_L + 0.5, top + 0.5, right - MARGIN_L - 1, TIMELINE_H - 1);
    }
  }
  // The nodes of the timeline, named: each in its colour, with the steps it was in charge.
  function buildNodeLegend() {
    const legend = document.getElementById("nodeLegend");
    legend.textContent = "";
    const t = focus();
    if (!hasNodes(t)) return;
    // In the order the nodes first took charge; their steps counted from the whole log.
    const order = [...new Set([...t.node.filter((id) => id >= 0), ...Object.keys(t.nodeSteps).map(Number)])];
    for (const id of order) {
      const n = t.nodeSteps[String(id)] || 0;
      const item = document.createElement("span");
      item.dataset.node = String(id);
      const swatch = document.createElement("span");
      swatch.className = "swatch";
      swatch.style.background = colourOfNode(id);
      item.append(swatch, (t.nodeNames[String(id)] || "node " + id) + " (" + n + " steps)");
      legend.append(item);
    }
  }
  const niceCeil = (v) => {
    const p = Math.pow(10, Math.floor(Math.log10(v)));
    for (const m of [1, 2, 2.5, 5, 10]) if (m * p >= v) return m * p;
    return 10 * p;
  };
  const formatTick = (v) => (Math.abs(v - Math.round(v)) < 1e-9 ? String(Math.round(v)) : v.toFixed(2).replace(/0+$/, ""));
  const stepTicks = (last) => {
    const every = niceCeil(Math.max(1, last / 8));
    const out = [];
    for (let s = 0; s <= last; s += every) out.push(s);
    return out;
  };

  function drawSeries() {
    sctx.drawImage(seriesBackground, 0, 0);
    const x = Math.round(stripX(step)) + 0.5;
    sctx.strokeStyle = "#d62728";
    sctx.lineWidth = 1.5;
    sctx.beginPath();
    sctx.moveTo(x, GAP - 2);
    sctx.lineTo(x, seriesCanvas.height - 4);
    sctx.stroke();
  }

  // ---- the graph and the node in charge
  const graphBox = document.getElementById("graphBox");
  const graphNodes = new Map();  // node id → its <g> in the graph's SVG
  if (data.graph) {
    // Parsed as SVG (nothing in it runs) and cleaned of scripts, links and event handlers before
    // it joins the page: `gnplab replay` draws whatever individual.dot lies beside the traces.
    const svg = new DOMParser().parseFromString(data.graph, "image/svg+xml").documentElement;
    for (const el of svg.querySelectorAll("script, foreignObject, a")) el.replaceWith(...el.childNodes);
    for (const el of [svg, ...svg.querySelectorAll("*")]) {
      for (const a of [...el.attributes]) if (/^on/i.test(a.name) || /href$/i.test(a.name)) el.removeAttribute(a.name);
    }
    if (svg.localName === "svg") document.getElementById("graph").append(document.importNode(svg, true));
    for (const g of document.querySelectorAll("#graph g.node")) {
      const title = g.querySelector("title");
      if (title && /^n\d+$/.test(title.textContent)) graphNodes.set(Number(title.textContent.slice(1)), g);
    }
  }
  let highlighted = null;
  function drawNode() {
    const t = focus();
    graphBox.hidden = !hasNodes(t) && !data.graph;
    const now = document.getElementById("nodeNow");
    if (!hasNodes(t)) {
      now.textContent = "";
      if (highlighted) highlighted.classList.remove("incharge");
      highlighted = null;
      return;
    }
    const id = t.node[rowAt(t, step)];
    const name = id >= 0 ? t.nodeNames[String(id)] || "node " + id : rowAt(t, step) === 0 ? "(start)" : "(no node)";
    now.textContent = "";
    const swatch = document.createElement("span");
    swatch.className = "swatch";
    swatch.style.background = id >= 0 ? colourOfNode(id) : "transparent";
    now.append(swatch, name);
    for (const item of document.querySelectorAll("#nodeLegend > span")) item.classList.toggle("now", item.dataset.node === String(id));
    const g = graphNodes.get(id) || null;
    if (g !== highlighted) {
      if (highlighted) highlighted.classList.remove("incharge");
      if (g) g.classList.add("incharge");
      highlighted = g;
    }
  }

  // ---- the list of traces: sets, each a link that shows it, and a box per trace
  const list = document.getElementById("list");
  const sets = [];
  traces.forEach((t, i) => {
    let s = sets.find((x) => x.name === t.set);
    if (!s) sets.push((s = { name: t.set, traces: [] }));
    s.traces.push(i);
  });
  function buildList() {
    list.textContent = "";
    for (const s of sets) {
      const row = document.createElement("div");
      row.className = "set" + (s.traces.every((i) => shown.includes(i)) && shown.length === s.traces.length ? " current" : "");
      const link = document.createElement("a");
      link.textContent = s.name;
      link.title = "show this set alone";
      link.addEventListener("click", () => show(s.traces));
      row.append(link);
      for (const i of s.traces) row.append(traceBox(i, s.traces.length > 1 || traces[i].label !== s.name));
      list.append(row);
    }
    const all = document.createElement("div");
    all.className = "set";
    const link = document.createElement("a");
    link.textContent = "all";
    link.title = "overlay every trace";
    link.addEventListener("click", () => show(traces.map((_, i) => i)));
    all.append(link);
    list.append(all);
  }
  function traceBox(i, named) {
    const label = document.createElement("label");
    const box = document.createElement("input");
    box.type = "checkbox";
    box.checked = shown.includes(i);
    box.addEventListener("change", () => {
      show(box.checked ? [...shown, i] : shown.filter((j) => j !== i));
    });
    const k = shown.indexOf(i);
    const swatch = document.createElement("span");
    swatch.className = "swatch";
    swatch.style.background = k >= 0 ? seriesColour(k) : "transparent";
    label.append(box, swatch, named ? traces[i].label : "");
    return label;
  }

  // ---- metrics: the run's, and the trace's in focus
  const fillTable = (table, rows) => {
    table.textContent = "";
    for (const [k, v] of rows) {
      const tr = document.createElement("tr");
      for (const text of [k, v]) {
        const td = document.createElement("td");
        td.textContent = text;
        tr.append(td);
      }
      table.append(tr);
    }
  };
  fillTable(document.getElementById("metrics"), data.metrics);
  function showTraceMetrics() {
    const t = focus();
    const title = document.getElementById("traceMetricsTitle");
    title.hidden = !t || !t.metrics.length;
    if (t) title.textContent = "Trace " + t.label + (t.set !== t.label ? " (" + t.set + ")" : "");
    fillTable(document.getElementById("traceMetrics"), t ? t.metrics : []);
  }
  document.getElementById("title").textContent = data.title;

  // ---- controls
  const scrub = document.getElementById("scrub");
  const stepLabel = document.getElementById("stepLabel");
  const playButton = document.getElementById("play");
  const speedSelect = document.getElementById("speed");
  const trailBox = document.getElementById("trail");
  const SPEEDS = ["0.25", "0.5", "1", "2", "4", "8", "max"];
  speedSelect.value = SPEEDS.includes(String(speed)) ? String(speed) : "1";
  trailBox.checked = trail;

  function draw() {
    drawPitch();
    drawSeries();
    drawNode();
    scrub.max = String(lastStep());
    scrub.value = String(step);
    stepLabel.textContent = "step " + step + " / " + lastStep();
    body.dataset.step = String(step);
    playButton.textContent = playing ? "❚❚" : "▶";
  }
  function setState(s) {
    body.dataset.state = s;
  }
  function show(indices) {
    shown = [...new Set(indices)].filter((i) => i >= 0 && i < traces.length);
    if (!shown.length) shown = [0];
    step = Math.min(step, lastStep());
    buildList();
    showTraceMetrics();
    drawSeriesBackground();
    buildNodeLegend();
    draw();
  }
  function seek(n) {
    step = Math.max(0, Math.min(lastStep(), Math.round(Number(n) || 0)));
    if (step < lastStep() && body.dataset.state === "ended") setState("paused");
    draw();
    return step;
  }
  function tick() {
    timer = null;
    if (!playing) return;
    const now = performance.now();
    const elapsed = Math.min(250, now - lastTick);
    lastTick = now;
    // 60 steps a second at 1× (a step is 1/60 s); max: the whole trace in about 60 frames.
    let advance;
    if (speed === "max") {
      advance = Math.max(1, Math.ceil(lastStep() / 60));
    } else {
      carry += (elapsed / 1000) * 60 * speed;
      advance = Math.floor(carry);
      carry -= advance;
    }
    step = Math.min(lastStep(), step + advance);
    if (step >= lastStep()) {
      playing = false;
      draw();
      setState("ended");
      return;
    }
    draw();
    timer = setTimeout(tick, 16);
  }
  function play() {
    if (step >= lastStep()) step = 0;
    playing = true;
    carry = 0;
    lastTick = performance.now();
    setState("playing");
    draw();
    if (!timer) timer = setTimeout(tick, 16);
  }
  function pause() {
    playing = false;
    if (timer) clearTimeout(timer);
    timer = null;
    setState(step >= lastStep() ? "ended" : "paused");
    draw();
  }
  const stepBy = (n) => {
    if (playing) pause();
    seek(step + n);
  };
  playButton.addEventListener("click", () => (playing ? pause() : play()));
  document.getElementById("back").addEventListener("click", () => stepBy(-1));
  document.getElementById("forward").addEventListener("click", () => stepBy(1));
  document.getElementById("start").addEventListener("click", () => stepBy(-step));
  scrub.addEventListener("input", () => seek(scrub.value));
  speedSelect.addEventListener("change", () => (speed = parseSpeed(speedSelect.value)));
  trailBox.addEventListener("change", () => {
    trail = trailBox.checked;
    draw();
  });
  document.addEventListener("keydown", (e) => {
    if (e.target instanceof HTMLSelectElement || (e.target instanceof HTMLInputElement && e.target.type !== "checkbox" && e.target.type !== "range")) return;
    const k = e.key;
    if (k === " ") playing ? pause() : play();
    else if (k === "ArrowRight") stepBy(e.shiftKey ? 10 : 1);
    else if (k === "ArrowLeft") stepBy(e.shiftKey ? -10 : -1);
    else if (k === "Home") stepBy(-step);
    else if (k === "End") stepBy(lastStep() - step);
    else if (k === "+" || k === "-") {
      const at = Math.max(0, SPEEDS.indexOf(speedSelect.value)) + (k === "+" ? 1 : -1);
      speedSelect.value = SPEEDS[Math.max(0, Math.min(SPEEDS.length - 1, at))];
      speed = parseSpeed(speedSelect.value);
    } else return;
    e.preventDefault();
  });

  // ---- the contract
  window.gnplabReplay = {
    get steps() { return lastStep(); },
    get state() {
      return {
        step, playing, speed, ended: body.dataset.state === "ended", errors: errors.slice(),
        traces: shown.map((i) => {
          const t = traces[i];
          const r = rowAt(t, step);
          return { label: t.label, set: t.set, step: t.step[r], robot: { x: t.rx[r], y: t.ry[r], heading: t.heading[r] },
                   ball: { x: t.bx[r], y: t.by[r] }, node: t.node.length ? t.node[r] : null };
        }),
      };
    },
    get traces() { return traces.map((t) => t.label); },
    seek, play, pause,
    show: (labels) => show(traces.map((t, i) => (labels.includes(t.label) || labels.includes(t.set) ? i : -1)).filter((i) => i >= 0)),
  };

  // ---- start: the set named in the URL (trace=…), else the first set
  const wanted = params.get("trace");
  const start = wanted ? traces.map((t, i) => (t.label === wanted || t.set === wanted ? i : -1)).filter((i) => i >= 0) : [];
  if (wanted && !start.length) noteError("no trace " + wanted);
  show(start.length ? start : sets[0].traces);
  if (params.has("step")) seek(params.get("step"));
  setState("ready");
  if (params.has("autoplay")) play();
})();
