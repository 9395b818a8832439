// The animated viewer: robots and payloads where the schedule has them at
// time t over the map, which fits the window and zooms and pans; a slider,
// play and pause at a chosen speed, a timeline strip with the hand-offs,
// the events (click one to go to it), a robot to follow, and details of a
// robot under the pointer, robots down or late and placements closed
// (plan.faults). #t=SECONDS follows the slider.
// Data: #plan (plan.json as written) and #scene (the map's frame, footprints, colours).
(function () {
  "use strict";
  const plan = JSON.parse(document.getElementById("plan").textContent);
  const scene = JSON.parse(document.getElementById("scene").textContent);
  const NS = "http://www.w3.org/2000/svg";
  const $ = (id) => document.getElementById(id);
  const stage = $("stage"), live = $("live"), slider = $("slider"), clock = $("clock"), play = $("play");
  const speed = $("speed"), follow = $("follow"), tip = $("tip"), scalebar = $("scalebar");
  const base = document.querySelector("#base svg");
  const f = scene.frame;
  // World metres to the map's own pixels (the frame plan.svg is drawn in).
  const px = (x, y) => [f.left + (x - f.xmin) * f.scale, f.top + (f.ymax - y) * f.scale];
  const schedule = plan.schedule || { makespan: 0, robots: [], events: [] };
  const trajectories = {};
  for (const r of schedule.robots) trajectories[r.robot] = r.trajectory;
  const horizon = Math.max(schedule.makespan || 0,
    ...schedule.robots.map((r) => (r.trajectory.length ? r.trajectory[r.trajectory.length - 1][0] : 0)),
    ...schedule.events.map((e) => e.time + (e.duration || 0)), 0.001);

  // Seconds as people read them: "42.50 s" under an hour, "1:51:23" from one on.
  function time_text(t, digits) {
    if (t < 3600) return t.toFixed(digits === undefined ? 2 : digits) + " s";
    const s = Math.round(t), h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), r = s % 60;
    return `${h}:${String(m).padStart(2, "0")}:${String(r).padStart(2, "0")}`;
  }
  // Metres in m under a kilometre, else in km.
  const length_text = (m) => (m < 1000 ? `${+m.toPrecision(3)} m` : `${+(m / 1000).toPrecision(3)} km`);

  // The pose of a robot at time t: linear between samples, the shorter way round in heading.
  function pose(name, t) {
    const s = trajectories[name];
    if (!s || s.length === 0) return null;
    if (t <= s[0][0]) return s[0].slice(1);
    const last = s[s.length - 1];
    if (t >= last[0]) return last.slice(1);
    let lo = 0, hi = s.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (s[mid][0] <= t) lo = mid; else hi = mid;
    }
    const a = s[lo], b = s[hi];
    const u = b[0] > a[0] ? (t - a[0]) / (b[0] - a[0]) : 1;
    let dt = b[3] - a[3];
    dt = Math.atan2(Math.sin(dt), Math.cos(dt));
    return [a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2]), a[3] + u * dt];
  }

  function element(name, attributes, parent) {
    const e = document.createElementNS(NS, name);
    for (const k in attributes) e.setAttribute(k, attributes[k]);
    (parent || live).appendChild(e);
    return e;
  }

  // The camera: the part of the map's pixels shown (a viewBox on both the
  // map and the overlay), fitted to the stage at first.
  const W = f.width, H = f.height;
  let view = { x: 0, y: 0, w: W, h: H };
  // Screen pixels a map pixel, as the viewBox is fitted (meet: the whole view shows).
  const zoom = () => Math.min(stage.clientWidth / view.w, stage.clientHeight / view.h);

  // A robot smaller than this on screen (its bounding radius, and its width
  // across its heading, in pixels) is drawn this large, its shape kept: on a
  // map of kilometres a truck at its true size is a pixel or two, and nobody
  // could see which ferry carries what. Zoomed in far enough, its true size.
  // A larger type's least radius grows with the square root of its size,
  // so that a ferry drawn beside its truck at a hand-off still shows round it.
  const MIN_RADIUS_PX = 14, MIN_WIDTH_PX = 12;
  const smallest = Math.min(...scene.types.map((type) => type.radius || 1));
  function pixels_a_metre(type, z) {
    const width = type.circle ? 2 * type.circle
      : Math.max(...type.polygon.map((p) => p[1])) - Math.min(...type.polygon.map((p) => p[1]));
    const radius = type.radius || 1, least = MIN_RADIUS_PX * Math.sqrt(radius / smallest);
    return Math.max(f.scale, least / (radius * z), MIN_WIDTH_PX / ((width || 1) * z));
  }

  // One group per robot, drawn in its own frame (x ahead) and moved as a
  // whole; its shape is drawn again when the zoom changes. Its name beside it.
  const robots = scene.robots.map((r) => {
    const type = scene.types[r.type];
    const g = element("g", { class: "live-robot", "data-robot": r.name });
    const style = { fill: type.colour, stroke: "#222", "vector-effect": "non-scaling-stroke", "stroke-width": 1.5 };
    const body = type.circle ? element("circle", Object.assign({ cx: 0, cy: 0 }, style), g)
      : element("polygon", style, g);
    const bow = element("polygon", { fill: "#fff" }, g);
    const ring = element("circle", { cx: 0, cy: 0, fill: "none", stroke: "#ffb000", "stroke-width": 3,
      "vector-effect": "non-scaling-stroke", visibility: "hidden" }, g);
    // Down (red) or late (amber): a thick ring outside the event ring (plan.faults).
    const fault = element("circle", { cx: 0, cy: 0, fill: "none", "stroke-width": 4, class: "live-fault",
      "vector-effect": "non-scaling-stroke", visibility: "hidden" }, g);
    const label = element("text", { class: "live-label" });
    label.textContent = r.name;
    return { name: r.name, type, g, body, bow, ring, fault, label, k: f.scale };
  });

  // What the fleet was told or what happened (plan.faults, docs/formats.md
  // section 11): a robot down from a breakdown's start to its end (null:
  // for good); stopped by a delay (a late report: from the time it was
  // planned to be where it was, to the report), and late by the delays so
  // far from then on; a placement closed from its start to its end.
  const faults = plan.faults || [];
  const FAULT_RED = "#d00000", LATE_AMBER = "#e08000";
  function robot_fault(name, t) {
    let down = null, stopped = false, late = 0;
    for (const f of faults) {
      if (f.robot !== name || t < f.start) continue;
      const over = f.end !== null && t >= f.end;
      if (f.kind === "breakdown" && !over) down = f.end === null ? "down for good" : "down";
      if (f.kind === "delay") {
        if (over) late += f.end - f.start; else stopped = true;
      }
    }
    if (down) return { text: down, colour: FAULT_RED };
    if (stopped) return { text: "stopped", colour: LATE_AMBER };
    if (late > 0) return { text: `late ${late.toFixed(0)} s`, colour: LATE_AMBER };
    return null;
  }
  // A closed placement: a red no-entry sign over its dock while it is closed.
  const closures = faults.filter((f) => f.kind === "closure" && plan.placements && plan.placements[f.placement])
    .map((f) => {
      const g = element("g", { class: "live-closed", "data-placement": f.placement, visibility: "hidden" });
      const disc = element("circle", { cx: 0, cy: 0, fill: "none", stroke: FAULT_RED, "stroke-width": 4,
        "vector-effect": "non-scaling-stroke" }, g);
      const bar = element("line", { stroke: FAULT_RED, "stroke-width": 4, "vector-effect": "non-scaling-stroke" }, g);
      const label = element("text", { class: "live-label", fill: FAULT_RED });
      label.textContent = `closed until ${f.end === null ? "further notice" : time_text(f.end, 0)}`;
      return { f, g, disc, bar, label, at: plan.placements[f.placement].pose };
    });
  function draw_closures(z) {
    for (const c of closures) {
      const [x, y] = px(c.at[0], c.at[1]), r = 12 / z;
      c.g.setAttribute("transform", `translate(${x},${y})`);
      c.disc.setAttribute("r", r);
      c.bar.setAttribute("x1", -0.7 * r);
      c.bar.setAttribute("y1", -0.7 * r);
      c.bar.setAttribute("x2", 0.7 * r);
      c.bar.setAttribute("y2", 0.7 * r);
      c.label.setAttribute("x", x + r + 4 / z);
      c.label.setAttribute("y", y + r);
      c.label.setAttribute("font-size", 12 / z);
      c.label.setAttribute("stroke-width", 3 / z);
    }
  }

  function draw_shapes(z) {
    // Drawn larger than they are, robots meeting at a hand-off overlap: the
    // larger ones go below, so that a truck beside its ferry stays in view.
    for (const r of robots) r.k = pixels_a_metre(r.type, z);
    const drawn = (r) => r.type.radius * r.k;
    for (const r of robots.slice().sort((a, b) => drawn(a) - drawn(b))) live.insertBefore(r.g, live.firstChild);
    for (const r of robots) {
      const k = r.k;
      let front;
      if (r.type.circle) {
        r.body.setAttribute("r", r.type.circle * k);
        front = r.type.circle * k;
      } else {
        r.body.setAttribute("points", r.type.polygon.map((p) => `${p[0] * k},${-p[1] * k}`).join(" "));
        front = Math.max(...r.type.polygon.map((p) => p[0])) * k;
      }
      // The bow: a white notch at the front, 5 px long on screen.
      const n = 5 / z, w = 3 / z;
      r.bow.setAttribute("points", `${front},0 ${front - n},${-w} ${front - n},${w}`);
      r.ring.setAttribute("r", r.type.radius * k + 6 / z);
      r.fault.setAttribute("r", r.type.radius * k + 11 / z);
      r.label.setAttribute("font-size", 12 / z);
      r.label.setAttribute("stroke-width", 3 / z);
    }
    draw_closures(z);
    // The payload: a diamond 8 px across on whoever holds it.
    for (const p of payloads) p.d.setAttribute("d", `M0,${-4 / z} L${4 / z},0 L0,${4 / z} L${-4 / z},0 Z`);
  }

  // Where each task's payload is: who holds it from each event on.
  const payloads = (plan.tasks || []).map((t, k) => {
    const events = schedule.events.filter((e) => e.task === t.task);
    const d = element("path", { fill: scene.task_colours[k % scene.task_colours.length], stroke: "#fff",
      "stroke-width": 1.5, "vector-effect": "non-scaling-stroke", class: "live-payload", "data-task": t.task });
    const first = t.subtasks && t.subtasks.length ? t.subtasks[0].path[0] : null;
    // A payload that arrives later (online operation) is not there before its release.
    return { task: t.task, events, d, first, release: t.release || 0 };
  });

  function payload_at(p, t) {
    let where = p.first ? [p.first[0], p.first[1]] : null;
    for (const e of p.events) {
      if (e.time > t) break;
      if (e.event === "pickup" || e.event === "dropoff") where = pose(e.robot, e.event === "dropoff" ? e.time : t);
      if (e.event === "handoff") {
        const done = t >= e.time + e.duration;
        const a = pose(e.robot, t), b = pose(e.to, t);
        where = done ? b : [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
      }
    }
    return where;
  }

  // What a robot is doing at t, for its details: the task it carries (from
  // a pickup or a hand-off to it, to a dropoff or a hand-off from it), or
  // the hand-off it takes part in.
  function doing(name, t) {
    let task = null, what = null;
    for (const e of schedule.events) {
      if (e.time > t) break;
      const end = e.time + (e.duration || 0);
      if (e.event === "handoff" && (e.robot === name || e.to === name) && t <= end) what = `handing over ${e.task}`;
      if ((e.event === "pickup" && e.robot === name) || (e.event === "handoff" && e.to === name && t > end))
        task = e.task;
      if ((e.event === "dropoff" && e.robot === name) || (e.event === "handoff" && e.robot === name && t > end))
        if (task === e.task) task = null;
    }
    return { task, what };
  }

  // The map and the overlay show the same part of the map's pixels.
  function set_view_box() {
    const box = `${view.x} ${view.y} ${view.w} ${view.h}`;
    base.setAttribute("viewBox", box);
    live.setAttribute("viewBox", box);
  }

  function apply_view() {
    set_view_box();
    const z = zoom();
    draw_shapes(z);
    // A scale bar of a round length near 120 px.
    const metres_a_px = 1 / (f.scale * z), want = 120 * metres_a_px;
    const step = Math.pow(10, Math.floor(Math.log10(want)));
    const length = [5, 2, 1].map((m) => m * step).find((l) => l <= want) || step;
    scalebar.style.width = `${length / metres_a_px}px`;
    scalebar.textContent = length_text(length);
    show(t);
  }

  function fit() {
    view = { x: 0, y: 0, w: W, h: H };
    apply_view();
  }

  // Zooms by `factor` keeping the map point under (sx, sy) (stage pixels) where it is.
  function zoom_at(sx, sy, factor) {
    const z = zoom();
    // The viewBox is centred in the stage (xMidYMid meet).
    const ox = (stage.clientWidth - view.w * z) / 2, oy = (stage.clientHeight - view.h * z) / 2;
    const mx = view.x + (sx - ox) / z, my = view.y + (sy - oy) / z;
    const w = Math.min(Math.max(view.w / factor, W / 1e6), W * 4), h = (w / view.w) * view.h;
    view = { x: mx - (mx - view.x) * (w / view.w), y: my - (my - view.y) * (h / view.h), w, h };
    apply_view();
  }

  const items = Array.from(document.querySelectorAll("#events li"));
  let t = 0, playing = false, last = null, hovered = null, hover_at = null;

  function centre_on(name) {
    const p = pose(name, t);
    if (!p) return;
    const [x, y] = px(p[0], p[1]);
    view = { x: x - view.w / 2, y: y - view.h / 2, w: view.w, h: view.h };
    set_view_box();
  }

  function show(time) {
    t = Math.min(Math.max(time, 0), horizon);
    if (follow.value) centre_on(follow.value);
    const z = zoom();
    for (const r of robots) {
      const p = pose(r.name, t);
      if (!p) continue;
      const [x, y] = px(p[0], p[1]);
      r.g.setAttribute("transform", `translate(${x},${y}) rotate(${(-p[2] * 180) / Math.PI})`);
      r.ring.setAttribute("visibility", "hidden");
      const fault = robot_fault(r.name, t);
      r.fault.setAttribute("visibility", fault ? "visible" : "hidden");
      if (fault) r.fault.setAttribute("stroke", fault.colour);
      r.label.textContent = fault ? `${r.name} (${fault.text})` : r.name;
      r.label.setAttribute("x", x + (r.type.radius * r.k + 4 / z));
      r.label.setAttribute("y", y - (r.type.radius * r.k + 2 / z));
    }
    for (const c of closures)
      c.g.setAttribute("visibility", t >= c.f.start && (c.f.end === null || t < c.f.end) ? "visible" : "hidden");
    for (const c of closures) c.label.setAttribute("visibility", c.g.getAttribute("visibility"));
    for (const p of payloads) {
      const w = payload_at(p, t);
      p.d.setAttribute("visibility", w && t >= p.release ? "visible" : "hidden");
      if (!w) continue;
      const [x, y] = px(w[0], w[1]);
      p.d.setAttribute("transform", `translate(${x},${y})`);
    }
    // An event is highlighted from its time for its duration, at least a second.
    schedule.events.forEach((e, i) => {
      const now = t >= e.time && t <= e.time + Math.max(e.duration || 0, 1);
      items[i].classList.toggle("now", now);
      if (!now) return;
      for (const r of robots) if (r.name === e.robot || r.name === e.to) r.ring.setAttribute("visibility", "visible");
    });
    slider.value = t;
    clock.textContent = time_text(t);
    playhead.setAttribute("x1", strip_x(t));
    playhead.setAttribute("x2", strip_x(t));
    if (hovered) details(hovered, hover_at);
  }

  // The timeline strip: the time axis, every event on it (hand-offs tall,
  // in their task's colour), and the playhead; a click goes to that time.
  const strip = $("strip");
  const STRIP_PAD = 12;
  const strip_x = (time) => STRIP_PAD + (time / horizon) * (strip.clientWidth - 2 * STRIP_PAD);
  let playhead;
  function draw_strip() {
    while (strip.firstChild) strip.removeChild(strip.firstChild);
    const w = strip.clientWidth;
    strip.setAttribute("viewBox", `0 0 ${w} 44`);
    element("line", { x1: STRIP_PAD, y1: 30, x2: w - STRIP_PAD, y2: 30, stroke: "#888" }, strip);
    const ticks = 6;
    for (let i = 0; i <= ticks; ++i) {
      const time = (horizon * i) / ticks;
      element("line", { x1: strip_x(time), y1: 30, x2: strip_x(time), y2: 34, stroke: "#888" }, strip);
      const label = element("text", { x: strip_x(time), y: 43, "font-size": 10, "text-anchor": "middle",
        fill: "#444" }, strip);
      label.textContent = time_text(time, 0);
    }
    const colour = {};
    (plan.tasks || []).forEach((task, k) => (colour[task.task] = scene.task_colours[k % scene.task_colours.length]));
    for (const e of schedule.events) {
      const x = strip_x(e.time), tall = e.event === "handoff";
      const mark = element("rect", { x: x - (tall ? 2 : 1), y: tall ? 6 : 18, width: tall ? 4 : 2,
        height: tall ? 24 : 12, fill: colour[e.task] || "#444", class: `strip-${e.event}` }, strip);
      const title = element("title", {}, mark);
      title.textContent = `${time_text(e.time)} ${e.task}: ${e.event} (${e.robot}${e.to ? " to " + e.to : ""})`;
    }
    playhead = element("line", { y1: 2, y2: 36, stroke: "#d62728", "stroke-width": 2, id: "playhead" }, strip);
    playhead.setAttribute("x1", strip_x(t));
    playhead.setAttribute("x2", strip_x(t));
  }

  function pause() {
    playing = false;
    play.textContent = "Play";
  }
  function go_to(time) {
    pause();
    show(time);
    keep_hash();
  }
  // #t= follows the slider: the address opens the viewer where it was.
  function keep_hash() {
    history.replaceState(null, "", `#t=${t.toFixed(2)}`);
  }

  function frame(now) {
    if (!playing) return;
    const rate = speed.value === "auto" ? scene.speed : parseFloat(speed.value);
    if (last !== null) show(t + ((now - last) / 1000) * rate);
    last = now;
    if (t >= horizon) { pause(); keep_hash(); return; }
    requestAnimationFrame(frame);
  }

  // The details of the robot under the pointer: its name and type, the task
  // it carries, its speed and what it is doing.
  function details(r, at) {
    const p = pose(r.name, t), q = pose(r.name, Math.min(t + 0.5, horizon)), o = pose(r.name, Math.max(t - 0.5, 0));
    const span = Math.min(t + 0.5, horizon) - Math.max(t - 0.5, 0);
    const v = p && span > 0 ? Math.hypot(q[0] - o[0], q[1] - o[1]) / span : 0;
    const now = doing(r.name, t);
    const what = now.what || (v > 1e-3 ? (now.task ? `carrying ${now.task}` : "driving")
      : now.task ? `holding ${now.task}` : "standing");
    tip.textContent = "";
    const lines = [`${r.name} (${r.type.name})`, what, `${v.toFixed(2)} m/s`];
    if (p) lines.push(`at (${p[0].toFixed(1)}, ${p[1].toFixed(1)})`);
    const fault = robot_fault(r.name, t);
    if (fault) lines.splice(1, 0, fault.text);
    for (const line of lines) {
      const div = document.createElement("div");
      div.textContent = line;
      tip.appendChild(div);
    }
    const rect = stage.getBoundingClientRect();
    tip.style.left = `${Math.min(at[0] - rect.left + 14, stage.clientWidth - 180)}px`;
    tip.style.top = `${Math.max(at[1] - rect.top - 10, 0)}px`;
    tip.hidden = false;
  }
  for (const r of robots) {
    r.g.addEventListener("pointermove", (ev) => {
      hovered = r;
      hover_at = [ev.clientX, ev.clientY];
      details(r, hover_at);
    });
    r.g.addEventListener("pointerleave", () => {
      hovered = null;
      tip.hidden = true;
    });
    const option = document.createElement("option");
    option.value = r.name;
    option.textContent = r.name;
    follow.appendChild(option);
  }

  play.addEventListener("click", () => {
    playing = !playing;
    play.textContent = playing ? "Pause" : "Play";
    if (playing) { if (t >= horizon) show(0); last = null; requestAnimationFrame(frame); }
  });
  slider.max = horizon;
  slider.addEventListener("input", () => { pause(); show(parseFloat(slider.value)); keep_hash(); });
  schedule.events.forEach((e, i) => items[i].addEventListener("click", () => go_to(e.time)));
  const seek = (ev) => {
    const rect = strip.getBoundingClientRect();
    go_to(((ev.clientX - rect.left - STRIP_PAD) / (rect.width - 2 * STRIP_PAD)) * horizon);
  };
  strip.addEventListener("pointerdown", (ev) => { seek(ev); strip.setPointerCapture(ev.pointerId); });
  strip.addEventListener("pointermove", (ev) => { if (ev.buttons) seek(ev); });
  $("fit").addEventListener("click", () => { follow.value = ""; fit(); });
  follow.addEventListener("change", () => show(t));
  $("zoom-in").addEventListener("click", () => zoom_at(stage.clientWidth / 2, stage.clientHeight / 2, 2));
  $("zoom-out").addEventListener("click", () => zoom_at(stage.clientWidth / 2, stage.clientHeight / 2, 0.5));
  stage.addEventListener("wheel", (ev) => {
    ev.preventDefault();
    const rect = stage.getBoundingClientRect();
    zoom_at(ev.clientX - rect.left, ev.clientY - rect.top, Math.exp(-ev.deltaY / 300));
  }, { passive: false });
  // Dragging the map pans it.
  let drag = null;
  stage.addEventListener("pointerdown", (ev) => {
    drag = { x: ev.clientX, y: ev.clientY, view: Object.assign({}, view) };
    stage.setPointerCapture(ev.pointerId);
  });
  stage.addEventListener("pointermove", (ev) => {
    if (!drag || !ev.buttons) return;
    const z = zoom();
    follow.value = "";
    view = Object.assign({}, drag.view, { x: drag.view.x - (ev.clientX - drag.x) / z,
      y: drag.view.y - (ev.clientY - drag.y) / z });
    set_view_box();
  });
  stage.addEventListener("pointerup", () => { drag = null; });
  // The layout follows the window: the map keeps its zoom, the strip is drawn again.
  window.addEventListener("resize", () => { draw_strip(); apply_view(); });

  // #t=SECONDS opens (paused) at that time.
  function from_hash() {
    const m = /(?:^#|&)t=([0-9.eE+-]+)/.exec(window.location.hash);
    show(m ? parseFloat(m[1]) || 0 : 0);
  }
  window.addEventListener("hashchange", from_hash);
  draw_strip();
  fit();
  from_hash();
  document.body.setAttribute("data-ready", "true");
})();
