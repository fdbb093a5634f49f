// The viewer of report.html: draws the map, the assignment and the routes on a canvas and
// replays schedule.json. Everything it shows comes from the JSON block #actmap-data, which
// actmap/report_html.py writes; no network. `window.actmap` exposes what is drawn (time,
// each robot's position) so that a test can read it.
"use strict";
(function () {
  const state = { ready: false, t: 0, makespan: 0, robots: [], actuated: 0, readyMs: null };
  state.startMs = performance.now();
  window.actmap = state;
  const D = JSON.parse(document.getElementById("actmap-data").textContent);
  const M = D.map;
  const box = M.box; // r0, c0, r1, c1 of the crop in map pixels
  const W = M.width;
  const H = M.height;
  const S = D.view_scale; // canvas px per map px
  state.makespan = D.makespan_s || 0;

  const canvas = document.getElementById("view");
  canvas.width = Math.max(1, Math.round(W * S));
  canvas.height = Math.max(1, Math.round(H * S));
  const ctx = canvas.getContext("2d");

  // Map pixel (row, col), fractions allowed (integers are centres) -> canvas (x, y).
  function toCanvas(row, col) {
    return [(col - box[1] + 0.5) * S, (row - box[0] + 0.5) * S];
  }
  const A = D.world_to_pixel; // row = a (x - x0) + b (y - y0), col = c (x - x0) + d (y - y0)
  function worldToPixel(x, y) {
    const dx = x - A.origin[0];
    const dy = y - A.origin[1];
    return [A.m[0][0] * dx + A.m[0][1] * dy, A.m[1][0] * dx + A.m[1][1] * dy];
  }

  function layer() {
    const c = document.createElement("canvas");
    c.width = canvas.width;
    c.height = canvas.height;
    return c;
  }

  // The occupancy, from its run lengths (free first), one canvas pixel per map pixel.
  function mapImage() {
    const c = document.createElement("canvas");
    c.width = Math.max(1, M.image[1]); // every M.step-th map pixel
    c.height = Math.max(1, M.image[0]);
    const g = c.getContext("2d");
    const img = g.createImageData(c.width, c.height);
    const px = new Uint32Array(img.data.buffer);
    const free = 0xffffffff;
    const occ = 0xff464646;
    let i = 0;
    let obstacle = false;
    for (const n of M.runs) {
      px.fill(obstacle ? occ : free, i, i + n);
      i += n;
      obstacle = !obstacle;
    }
    // Zones tint the free pixels, in file order (RGBA bytes, little-endian words).
    const TINT = { cover: 0xffd8efd8, skip: 0xffe0e0e0, keepout: 0xffb4b4f0 };
    for (const z of D.zones || []) {
      let j = 0;
      let on = false;
      for (const n of z.runs) {
        if (on) for (let k = j; k < j + n; k++) if (px[k] === free) px[k] = TINT[z.kind];
        j += n;
        on = !on;
      }
    }
    g.putImageData(img, 0, 0);
    return c;
  }

  const robots = D.robots;
  // Each robot's segments (report_html._compact) with the cumulative lengths of navigate
  // paths (world metres); p is a view of the segment's x, y pairs.
  const KINDS = { n: "navigate", a: "actuate", w: "wait" };
  for (const r of robots) {
    const S = r.segments;
    const xy = Float64Array.from(S.xy);
    r.timed = S.t1.map((t1, i) => {
      const first = i === 0 ? 0 : S.shared[i] === "1" ? S.b[i - 1] : S.b[i - 1] + 1;
      const p = xy.subarray(2 * first, 2 * S.b[i] + 2);
      const t0 = S.contiguous ? (i === 0 ? S.t0[0] : S.t1[i - 1]) : S.t0[i];
      const kind = KINDS[S.kind[i]];
      const cum = [0];
      if (kind === "navigate") for (let j = 2; j + 1 < p.length; j += 2) cum.push(cum[cum.length - 1] + Math.hypot(p[j] - p[j - 2], p[j + 1] - p[j - 1]));
      return { t0, t1, kind, p, cum };
    });
  }
  const G = D.goals; // rows, cols, owner (robot index, -1 none), done (s, -1 never), unfeasible
  const half = Math.max(0.8, (D.spacing || 1) * S * 0.24);
  // A goal's square, on whole canvas pixels.
  const side = Math.max(1, Math.round(2 * half));
  function square(i) {
    const [x, y] = toCanvas(G.rows[i], G.cols[i]);
    return [Math.round(x - side / 2), Math.round(y - side / 2)];
  }

  function drawArrow(g, x, y, dx, dy, size) {
    const n = Math.hypot(dx, dy);
    if (n === 0) return;
    const ux = dx / n;
    const uy = dy / n;
    const bx = x - ux * size * 0.4;
    const by = y - uy * size * 0.4;
    g.beginPath();
    g.moveTo(x + ux * size * 0.6, y + uy * size * 0.6);
    g.lineTo(bx - uy * size * 0.45, by + ux * size * 0.45);
    g.lineTo(bx + uy * size * 0.45, by - ux * size * 0.45);
    g.closePath();
    g.fill();
  }

  // What does not change with time: map, assigned goals (light), unfeasible and hidden goals.
  const base = layer();
  (function () {
    const g = base.getContext("2d");
    g.imageSmoothingEnabled = false;
    g.drawImage(mapImage(), 0, 0, base.width, base.height);
    const byOwner = new Map();
    for (let i = 0; i < G.rows.length; i++) {
      const o = G.unfeasible[i] ? -2 : G.owner[i];
      if (!byOwner.has(o)) byOwner.set(o, []);
      byOwner.get(o).push(i);
    }
    for (const [o, list] of byOwner) {
      if (o === -2) continue;
      g.fillStyle = o >= 0 ? robots[o].light : "#c8c8c8";
      for (const i of list) {
        const [x, y] = square(i);
        g.fillRect(x, y, side, side);
      }
    }
    g.lineWidth = Math.max(1, half * 0.5);
    for (const [r, i] of D.hidden) {
      g.strokeStyle = robots[r].dark;
      const [x, y] = toCanvas(G.rows[i], G.cols[i]);
      const h = half + 1.5;
      g.strokeRect(x - h, y - h, 2 * h, 2 * h);
    }
    g.strokeStyle = "#960000";
    g.lineWidth = Math.max(1.2, half * 0.5);
    g.beginPath();
    for (const i of byOwner.get(-2) || []) {
      const [x, y] = toCanvas(G.rows[i], G.cols[i]);
      const h = half + 1.5;
      g.moveTo(x - h, y - h);
      g.lineTo(x + h, y + h);
      g.moveTo(x - h, y + h);
      g.lineTo(x + h, y - h);
    }
    g.stroke();
  })();

  // The pixels of a robot's navigate segments, one after the other.
  function drivenRoute(r) {
    const out = [];
    for (const { kind, p } of r.timed) {
      if (kind !== "navigate") continue;
      for (let i = out.length ? 2 : 0; i + 1 < p.length; i += 2) out.push(worldToPixel(p[i], p[i + 1]));
    }
    return out;
  }

  // Routes with their direction (arrow heads) and start markers, a layer of its own.
  const routes = layer();
  (function () {
    const g = routes.getContext("2d");
    const width = Math.max(1.5, Math.min(6, S * 0.5 + 1));
    g.lineJoin = "round";
    g.lineCap = "round";
    robots.forEach((r) => {
      const pts = (r.route.length ? r.route : drivenRoute(r)).map(([row, col]) => toCanvas(row, col));
      g.globalAlpha = 0.85;
      g.strokeStyle = r.dark;
      g.fillStyle = r.dark;
      g.lineWidth = width;
      if (pts.length > 1) {
        g.beginPath();
        g.moveTo(pts[0][0], pts[0][1]);
        for (let i = 1; i < pts.length; i++) g.lineTo(pts[i][0], pts[i][1]);
        g.stroke();
        // Arrow heads about every 60 canvas px of route.
        let run = 30;
        for (let i = 1; i < pts.length; i++) {
          const dx = pts[i][0] - pts[i - 1][0];
          const dy = pts[i][1] - pts[i - 1][1];
          run += Math.hypot(dx, dy);
          if (run >= 60 && Math.hypot(dx, dy) > width * 2) {
            drawArrow(g, (pts[i][0] + pts[i - 1][0]) / 2, (pts[i][1] + pts[i - 1][1]) / 2, dx, dy, width * 3 + 4);
            run = 0;
          }
        }
      }
      g.globalAlpha = 1;
      const [sx, sy] = toCanvas(r.start[0], r.start[1]);
      g.lineWidth = 2;
      g.strokeStyle = "#000";
      g.fillStyle = r.colour;
      g.beginPath();
      g.arc(sx, sy, Math.max(4, width + 2), 0, 2 * Math.PI);
      g.fill();
      g.stroke();
    });
  })();

  // Goals turn to their robot's colour when actuated: painted in order of their time, and
  // cleared again in reverse when the clock goes back, so a move of the slider costs what it
  // changes (squares on whole pixels, so that clearing leaves nothing behind).
  const doneLayer = layer();
  const doneCtx = doneLayer.getContext("2d");
  const order = [];
  for (let i = 0; i < G.done.length; i++) if (G.done[i] >= 0) order.push(i);
  order.sort((a, b) => G.done[a] - G.done[b]);
  let painted = 0;
  function paintDone(t) {
    while (painted < order.length && G.done[order[painted]] <= t) {
      const i = order[painted];
      const [x, y] = square(i);
      doneCtx.fillStyle = robots[G.actuator[i]].colour;
      doneCtx.fillRect(x, y, side, side);
      painted++;
    }
    while (painted > 0 && G.done[order[painted - 1]] > t) {
      painted--;
      const [x, y] = square(order[painted]);
      doneCtx.clearRect(x, y, side, side);
    }
    return painted;
  }

  const timed = robots.map((r) => r.timed);
  // Where schedule.json puts a robot at t: the first segment ending at or after t; along a
  // navigate path at constant speed, otherwise at its first point; parked after the last.
  function positionAt(k, t) {
    const segs = timed[k];
    if (!segs.length) return robots[k].start_world;
    let lo = 0;
    let hi = segs.length;
    while (lo < hi) {
      const m = (lo + hi) >> 1;
      if (t <= segs[m].t1) hi = m;
      else lo = m + 1;
    }
    if (lo === segs.length) {
      const p = segs[segs.length - 1].p;
      return [p[p.length - 2], p[p.length - 1]];
    }
    const s = segs[lo];
    const p = s.p;
    if (s.kind !== "navigate" || p.length < 4) return [p[0], p[1]];
    const total = s.cum[s.cum.length - 1];
    const span = s.t1 - s.t0;
    const along = span > 0 ? (total * (Math.max(t, s.t0) - s.t0)) / span : total;
    let i = 0;
    let j = s.cum.length; // last i with cum[i] <= along
    while (i + 1 < j) {
      const m = (i + j) >> 1;
      if (s.cum[m] <= along) i = m;
      else j = m;
    }
    i = Math.min(Math.max(i, 0), s.cum.length - 2);
    const len = s.cum[i + 1] - s.cum[i];
    const f = len > 0 ? Math.min(Math.max((along - s.cum[i]) / len, 0), 1) : 0;
    return [p[2 * i] + (p[2 * i + 2] - p[2 * i]) * f, p[2 * i + 1] + (p[2 * i + 3] - p[2 * i + 1]) * f];
  }

  const showRoutes = document.getElementById("show-routes");
  const slider = document.getElementById("time");
  const clock = document.getElementById("clock");
  const playButton = document.getElementById("play");
  const speed = document.getElementById("speed");
  slider.max = String(state.makespan);
  slider.step = "any";

  function fmt(s) {
    if (s < 60) return s.toFixed(1) + " s";
    const m = Math.floor(s / 60);
    const sec = s - 60 * m;
    if (m < 60) return m + ":" + sec.toFixed(1).padStart(4, "0");
    return Math.floor(m / 60) + ":" + String(m % 60).padStart(2, "0") + ":" + sec.toFixed(0).padStart(2, "0");
  }

  function draw(t) {
    state.t = t;
    const actuated = paintDone(t);
    state.actuated = actuated;
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ctx.drawImage(base, 0, 0);
    ctx.drawImage(doneLayer, 0, 0);
    if (showRoutes.checked) ctx.drawImage(routes, 0, 0);
    state.robots = robots.map((r, k) => {
      const [x, y] = positionAt(k, t);
      const [row, col] = worldToPixel(x, y);
      const [cx, cy] = toCanvas(row, col);
      const radius = Math.max(2, (r.radius_m / D.resolution) * S);
      ctx.beginPath();
      ctx.arc(cx, cy, radius, 0, 2 * Math.PI);
      ctx.fillStyle = r.colour;
      ctx.globalAlpha = 0.9;
      ctx.fill();
      ctx.globalAlpha = 1;
      ctx.lineWidth = 1.5;
      ctx.strokeStyle = "#000";
      ctx.stroke();
      return { name: r.name, x, y, row, col, cx, cy, radius_px: radius };
    });
    clock.textContent = "t = " + fmt(t) + " / " + fmt(state.makespan) + "  ·  " + actuated + " of " + order.length + " goals actuated";
  }

  function setTime(t) {
    const v = Math.min(Math.max(Number(t) || 0, 0), state.makespan);
    slider.value = String(v);
    draw(v);
  }
  state.setTime = setTime;
  slider.addEventListener("input", () => draw(Number(slider.value)));
  showRoutes.addEventListener("change", () => draw(state.t));

  let playing = false;
  let last = 0;
  function frame(now) {
    if (!playing) return;
    const dt = (now - last) / 1000;
    last = now;
    const v = speed.value === "fit" ? state.makespan / 30 : Number(speed.value);
    const t = state.t + dt * v;
    if (t >= state.makespan) {
      setTime(state.makespan);
      playing = false;
      playButton.textContent = "▶ play";
      return;
    }
    setTime(t);
    requestAnimationFrame(frame);
  }
  playButton.addEventListener("click", () => {
    playing = !playing;
    playButton.textContent = playing ? "❚❚ pause" : "▶ play";
    if (playing) {
      if (state.t >= state.makespan) setTime(0);
      last = performance.now();
      requestAnimationFrame(frame);
    }
  });
  if (!state.makespan) {
    slider.disabled = true;
    playButton.disabled = true;
  }

  setTime(0);
  state.readyMs = performance.now();
  state.ready = true;
})();
