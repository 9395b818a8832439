#!/usr/bin/env node
// Reads an itplan MCAP export with the MCAP reference reader (@mcap/core)
// and decodes every message with Foxglove's ROS 2 CDR deserialiser
// (@foxglove/rosmsg2-serialization, schemas parsed by @foxglove/rosmsg),
// then checks it against plan.json: each robot's poses at its sample times
// equal the trajectory interpolated here (to 1e-6), /tf the same, each
// /<robot>/plan the trajectory's samples, the summary's index and counts
// right, the chunks' CRCs valid (the stream reader checks them), and each
// payload put down at its goal and midway between the robots at a hand-off.
//
// Usage: node check_mcap.cjs NODE_MODULES PLAN.json FILE.mcap RATE
"use strict";
const fs = require("fs");
const path = require("path");
const { createRequire } = require("module");

const [modules, planFile, mcapFile, rateText] = process.argv.slice(2);
const load = createRequire(path.join(path.resolve(modules), "index.js"));
const { McapIndexedReader, McapStreamReader } = load("@mcap/core");
const { MessageReader } = load("@foxglove/rosmsg2-serialization");
const { parse } = load("@foxglove/rosmsg");
const { crc32 } = load("@foxglove/crc");

const problems = [];
const fail = (message) => problems.push(message);
const plan = JSON.parse(fs.readFileSync(planFile, "utf8"));
const bytes = fs.readFileSync(mcapFile);
const rate = Number(rateText);

// The pose at t, from plan.json's samples: linear, the heading the short way round.
function poseAt(trajectory, t) {
  if (t <= trajectory[0][0]) return trajectory[0].slice(1);
  const last = trajectory[trajectory.length - 1];
  if (t >= last[0]) return last.slice(1);
  let k = 0;
  while (trajectory[k + 1][0] < t) k++;
  // Waiting (equal times) and moving alike: the segment that holds t.
  while (k + 1 < trajectory.length - 1 && trajectory[k + 1][0] === t) k++;
  const [t0, x0, y0, a0] = trajectory[k];
  const [t1, x1, y1, a1] = trajectory[k + 1];
  const f = t1 > t0 ? (t - t0) / (t1 - t0) : 1;
  // The short way round; an exact half turn the way its difference says (as geometry::angle_difference).
  let turn = a1 - a0;
  if (Math.abs(turn) > Math.PI) turn -= 2 * Math.PI * Math.round(turn / (2 * Math.PI));
  return [x0 + f * (x1 - x0), y0 + f * (y1 - y0), a0 + f * turn];
}
const yawOf = (q) => 2 * Math.atan2(q.z, q.w);
const angleGap = (a, b) => Math.abs(Math.atan2(Math.sin(a - b), Math.cos(a - b)));
const stampSeconds = (s) => s.sec + s.nanosec * 1e-9;
const rosName = (n) => { let o = n.replace(/[^A-Za-z0-9_]/g, "_"); return /^[0-9]/.test(o) || o === "" ? "_" + o : o; };

function close(what, pose, expected) {
  if (Math.abs(pose[0] - expected[0]) > 1e-6 || Math.abs(pose[1] - expected[1]) > 1e-6 ||
      angleGap(pose[2], expected[2]) > 1e-6)
    fail(`${what}: (${pose}) but plan.json has (${expected})`);
}

async function main() {
  // 1. The stream reader, CRCs checked: every record of the file.
  const stream = new McapStreamReader({ validateCrcs: true });
  stream.append(new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength));
  let records = 0, streamed = 0;
  for (let r; (r = stream.nextRecord()); ) {
    records++;
    if (r.type === "Message") streamed++;
  }
  if (!stream.done()) fail("the stream reader did not reach the end of the file");

  // 2. The indexed reader: the summary, chunk indexes and message indexes.
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => new Uint8Array(bytes.buffer, bytes.byteOffset + Number(offset), Number(size)),
  };
  const reader = await McapIndexedReader.Initialize({ readable });
  if (reader.header.profile !== "ros2") fail(`profile '${reader.header.profile}', expected ros2`);
  if (!reader.statistics) fail("no statistics in the summary");
  if (reader.chunkIndexes.length === 0) fail("no chunk index: players could not seek");
  // The data section's CRC, which the readers keep but do not check: from the
  // file's first byte to the Data End record, as the reference writer counts it.
  const dataEnd = Number(reader.footer.summaryStart) - (1 + 8 + 4);
  if (reader.dataSectionCrc === undefined) fail("no data section CRC");
  else if (crc32(new Uint8Array(bytes.buffer, bytes.byteOffset, dataEnd)) !== reader.dataSectionCrc)
    fail(`the data section's CRC ${reader.dataSectionCrc} is not its bytes'`);
  const decoders = new Map();
  for (const [id, schema] of reader.schemasById) {
    if (schema.encoding !== "ros2msg") fail(`schema ${schema.name}: encoding ${schema.encoding}`);
    decoders.set(id, new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })));
  }
  const topics = new Map();
  for (const [id, channel] of reader.channelsById) {
    if (channel.messageEncoding !== "cdr") fail(`${channel.topic}: message encoding ${channel.messageEncoding}`);
    topics.set(id, channel.topic);
  }
  const byTopic = new Map();
  let count = 0, lastTime = -1n;
  for await (const m of reader.readMessages()) {
    count++;
    if (m.logTime < lastTime) fail(`messages out of time order at ${m.logTime}`);
    lastTime = m.logTime;
    const channel = reader.channelsById.get(m.channelId);
    const decoded = decoders.get(channel.schemaId).readMessage(m.data);
    const topic = topics.get(m.channelId);
    if (!byTopic.has(topic)) byTopic.set(topic, []);
    byTopic.get(topic).push({ t: Number(m.logTime) * 1e-9, message: decoded });
  }
  if (count !== streamed) fail(`the index gives ${count} messages, the stream ${streamed}`);
  if (reader.statistics && Number(reader.statistics.messageCount) !== count)
    fail(`statistics say ${reader.statistics.messageCount} messages, the file holds ${count}`);

  // 3. Against plan.json.
  const robots = plan.schedule.robots.filter((r) => r.trajectory.length > 0);
  let horizon = plan.schedule.makespan;
  for (const r of plan.schedule.robots) if (r.trajectory.length) horizon = Math.max(horizon, r.trajectory[r.trajectory.length - 1][0]);
  for (const e of plan.schedule.events) horizon = Math.max(horizon, e.time + (e.duration || 0));
  const samples = Math.floor(horizon * rate + 1e-9) + 1 + (Math.abs(Math.floor(horizon * rate + 1e-9) / rate - horizon) > 1e-9 ? 1 : 0);
  for (const r of robots) {
    const name = rosName(r.robot);
    const poses = byTopic.get(`/${name}/pose`) || [];
    if (poses.length !== samples) fail(`/${name}/pose: ${poses.length} messages, expected ${samples}`);
    for (const { t, message } of poses) {
      if (Math.abs(stampSeconds(message.header.stamp) - t) > 1e-6) fail(`/${name}/pose: stamp apart from log time ${t}`);
      if (message.header.frame_id !== "map") fail(`/${name}/pose: frame ${message.header.frame_id}`);
      const p = message.pose;
      close(`/${name}/pose at ${t}`, [p.position.x, p.position.y, yawOf(p.orientation)], poseAt(r.trajectory, t));
    }
    const paths = byTopic.get(`/${name}/plan`) || [];
    if (paths.length !== 1) fail(`/${name}/plan: ${paths.length} messages, expected 1`);
    else {
      const got = paths[0].message.poses;
      if (got.length !== r.trajectory.length) fail(`/${name}/plan: ${got.length} poses, plan.json ${r.trajectory.length}`);
      got.forEach((ps, k) => close(`/${name}/plan[${k}]`, [ps.pose.position.x, ps.pose.position.y,
        yawOf(ps.pose.orientation)], r.trajectory[k].slice(1)));
    }
  }
  const tf = byTopic.get("/tf") || [];
  if (tf.length !== samples) fail(`/tf: ${tf.length} messages, expected ${samples}`);
  for (const { t, message } of tf)
    for (const tr of message.transforms) {
      const r = robots.find((x) => rosName(x.robot) === tr.child_frame_id);
      if (!r) { fail(`/tf: unknown frame ${tr.child_frame_id}`); continue; }
      if (tr.header.frame_id !== "map") fail(`/tf: parent ${tr.header.frame_id}`);
      close(`/tf ${tr.child_frame_id} at ${t}`, [tr.transform.translation.x, tr.transform.translation.y,
        yawOf(tr.transform.rotation)], poseAt(r.trajectory, t));
    }
  const world = byTopic.get("/world") || [];
  if (world.length !== 1 || world[0].message.markers.length < 1 + plan.placements.length)
    fail(`/world: expected one MarkerArray with the bounds and ${plan.placements.length} placements`);
  const payloads = byTopic.get("/payloads") || [];
  const eventTimes = new Set(plan.schedule.events.map((e) => e.time));
  if (payloads.length !== eventTimes.size) fail(`/payloads: ${payloads.length} messages, ${eventTimes.size} event times`);
  // At a dropoff the payload marker stands at the task's last path point.
  for (const e of plan.schedule.events.filter((x) => x.event === "dropoff")) {
    const at = payloads.find((p) => Math.abs(p.t - e.time) < 1e-6);
    const task = plan.tasks.find((x) => x.task === e.task);
    const last = task.subtasks[task.subtasks.length - 1].path.slice(-1)[0];
    const marker = at && at.message.markers.find((mk) => mk.text === e.task);
    if (!marker) fail(`/payloads: no marker of ${e.task} at its dropoff`);
    else if (Math.hypot(marker.pose.position.x - last[0], marker.pose.position.y - last[1]) > 1e-6)
      fail(`/payloads: ${e.task} dropped at (${marker.pose.position.x}, ${marker.pose.position.y}), not its goal`);
  }
  // At a hand-off's start the payload is midway between giver and receiver,
  // as the viewer and itplan's schedule::payload_position have it.
  let handoffs = 0;
  for (const e of plan.schedule.events.filter((x) => x.event === "handoff" && x.duration > 0)) {
    const at = payloads.find((p) => Math.abs(p.t - e.time) < 1e-6);
    const marker = at && at.message.markers.find((mk) => mk.text === e.task);
    const giver = robots.find((r) => r.robot === e.robot), receiver = robots.find((r) => r.robot === e.to);
    if (!marker || !giver || !receiver) { fail(`/payloads: no marker of ${e.task} at its hand-off at ${e.time}`); continue; }
    const a = poseAt(giver.trajectory, e.time), b = poseAt(receiver.trajectory, e.time);
    const mid = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
    if (Math.hypot(marker.pose.position.x - mid[0], marker.pose.position.y - mid[1]) > 1e-6)
      fail(`/payloads: ${e.task} at (${marker.pose.position.x}, ${marker.pose.position.y}) at its hand-off at ` +
           `${e.time}, not midway between ${e.robot} and ${e.to} (${mid[0]}, ${mid[1]})`);
    handoffs++;
  }
  console.log(JSON.stringify({ records, messages: count, chunks: reader.chunkIndexes.length, handoffs,
    topics: [...byTopic.keys()].length, problems: problems.length }));
  if (problems.length) {
    console.error(problems.slice(0, 30).join("\n"));
    process.exit(1);
  }
}
main().catch((e) => { console.error(e.stack || String(e)); process.exit(1); });
