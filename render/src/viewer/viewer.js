// The animated viewer: robots and payloads where the schedule has them at
// time t, a slider, play and pause, and the events highlighted at their time.
// Data: #plan (plan.json as written) and #scene (the map's frame, footprints, colours).
(function () {
  "use strict";
  const plan = JSON.parse(document.getElementById("plan").textContent);
  const scene = JSON.parse(document.getElementById("scene").textContent);
  const NS = "http://www.w3.org/2000/svg";
  const live = document.getElementById("live");
  const slider = document.getElementById("slider");
  const clock = document.getElementById("clock");
  const play = document.getElementById("play");
  const f = scene.frame;
  const px = (x, y) => [f.left + (x - f.xmin) * f.scale, f.top + (f.ymax - y) * f.scale];
  const schedule = plan.schedule || { makespan: 0, robots: [], events: [] };
  const trajectories = {};
  for (const r of schedule.robots) trajectories[r.robot] = r.trajectory;
  const horizon = Math.max(schedule.makespan || 0,
    ...schedule.robots.map((r) => (r.trajectory.length ? r.trajectory[r.trajectory.length - 1][0] : 0)),
    ...schedule.events.map((e) => e.time + (e.duration || 0)), 0.001);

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

  // A robot smaller than this on screen (its bounding radius, and its width
  // across its heading, in pixels) is drawn this large, its shape kept: on a
  // map of kilometres a truck at its true size is a pixel or two, and nobody
  // could see which ferry carries what.
  const MIN_RADIUS_PX = 10, MIN_WIDTH_PX = 8;
  function pixels_a_metre(type) {
    const width = type.circle ? 2 * type.circle
      : Math.max(...type.polygon.map((p) => p[1])) - Math.min(...type.polygon.map((p) => p[1]));
    return Math.max(f.scale, MIN_RADIUS_PX / (type.radius || 1), MIN_WIDTH_PX / (width || 1));
  }

  // One group per robot, drawn in its own frame (x ahead) and moved as a whole.
  const robots = scene.robots.map((r) => {
    const type = scene.types[r.type];
    const k = pixels_a_metre(type);
    const g = element("g", { class: "live-robot", "data-robot": r.name });
    const style = { fill: type.colour, stroke: "#222", "stroke-width": 1.5 };
    let bow;
    if (type.circle) {
      element("circle", Object.assign({ cx: 0, cy: 0, r: type.circle * k }, style), g);
      bow = type.circle * k;
    } else {
      element("polygon", Object.assign({ points: type.polygon.map((p) => `${p[0] * k},${-p[1] * k}`).join(" ") }, style), g);
      bow = Math.max(...type.polygon.map((p) => p[0])) * k;
    }
    // The bow: a white notch at the front, away from the centre.
    element("polygon", { points: `${bow},0 ${bow - 5},-3 ${bow - 5},3`, fill: "#fff" }, g);
    const ring = element("circle", { cx: 0, cy: 0, r: type.radius * k + 6, fill: "none",
      stroke: "#ffb000", "stroke-width": 3, visibility: "hidden" }, g);
    return { name: r.name, g, ring };
  });

  // Where each task's payload is: who holds it from each event on.
  const payloads = (plan.tasks || []).map((t, k) => {
    const events = schedule.events.filter((e) => e.task === t.task);
    const d = element("path", { d: "M0,-5 L5,0 L0,5 L-5,0 Z", fill: scene.task_colours[k % scene.task_colours.length],
      stroke: "#fff", "stroke-width": 1.5, class: "live-payload", "data-task": t.task });
    const first = t.subtasks && t.subtasks.length ? t.subtasks[0].path[0] : null;
    // A payload that arrives later (online operation) is not there before its release.
    return { events, d, first, release: t.release || 0 };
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

  const items = Array.from(document.querySelectorAll("#events li"));
  let t = 0, playing = false, last = null;

  function show(time) {
    t = Math.min(Math.max(time, 0), horizon);
    for (const r of robots) {
      const p = pose(r.name, t);
      if (!p) continue;
      const [x, y] = px(p[0], p[1]);
      r.g.setAttribute("transform", `translate(${x},${y}) rotate(${(-p[2] * 180) / Math.PI})`);
      r.ring.setAttribute("visibility", "hidden");
    }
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
    clock.textContent = t.toFixed(2) + " s";
  }

  function frame(now) {
    if (!playing) return;
    if (last !== null) show(t + ((now - last) / 1000) * scene.speed);
    last = now;
    if (t >= horizon) { playing = false; play.textContent = "Play"; return; }
    requestAnimationFrame(frame);
  }

  play.addEventListener("click", () => {
    playing = !playing;
    play.textContent = playing ? "Pause" : "Play";
    if (playing) { if (t >= horizon) show(0); last = null; requestAnimationFrame(frame); }
  });
  slider.max = horizon;
  slider.addEventListener("input", () => { playing = false; play.textContent = "Play"; show(parseFloat(slider.value)); });

  // #t=SECONDS opens (paused) at that time.
  function from_hash() {
    const m = /(?:^#|&)t=([0-9.eE+-]+)/.exec(window.location.hash);
    show(m ? parseFloat(m[1]) || 0 : 0);
  }
  window.addEventListener("hashchange", from_hash);
  from_hash();
  document.body.setAttribute("data-ready", "true");
})();
