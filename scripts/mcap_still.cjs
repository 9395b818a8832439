#!/usr/bin/env node
// What a player shows of an itplan MCAP bag at time T, decoded by the MCAP
// reference reader and Foxglove's ROS 2 CDR deserialiser: the /world
// markers, each robot's /plan, its last /pose at or before T and the last
// /payloads markers; as JSON on standard output, for docs-export-pictures.py.
//
// Usage: node scripts/mcap_still.cjs NODE_MODULES FILE.mcap T
"use strict";
const fs = require("fs");
const path = require("path");
const { createRequire } = require("module");

const [modules, file, at] = process.argv.slice(2);
const load = createRequire(path.join(path.resolve(modules), "index.js"));
const { McapIndexedReader } = load("@mcap/core");
const { MessageReader } = load("@foxglove/rosmsg2-serialization");
const { parse } = load("@foxglove/rosmsg");

async function main() {
  const bytes = fs.readFileSync(file);
  const reader = await McapIndexedReader.Initialize({
    readable: {
      size: async () => BigInt(bytes.length),
      read: async (o, n) => new Uint8Array(bytes.buffer, bytes.byteOffset + Number(o), Number(n)),
    },
  });
  const decoders = new Map();
  for (const [id, s] of reader.schemasById)
    decoders.set(id, new MessageReader(parse(new TextDecoder().decode(s.data), { ros2: true })));
  const until = BigInt(Math.round(Number(at) * 1e9));
  const still = { world: [], paths: {}, poses: {}, payloads: [] };
  const yaw = (q) => 2 * Math.atan2(q.z, q.w);
  for await (const m of reader.readMessages({ endTime: until })) {
    const channel = reader.channelsById.get(m.channelId);
    const msg = decoders.get(channel.schemaId).readMessage(m.data);
    const [, robot, kind] = channel.topic.split("/");
    if (channel.topic === "/world")
      still.world = msg.markers.map((k) => ({ ns: k.ns, type: k.type, points: k.points.map((p) => [p.x, p.y]),
        pose: [k.pose.position.x, k.pose.position.y, yaw(k.pose.orientation)] }));
    else if (channel.topic === "/payloads")
      still.payloads = msg.markers.map((k) => ({ task: k.text, at: [k.pose.position.x, k.pose.position.y],
        color: [k.color.r, k.color.g, k.color.b] }));
    else if (kind === "plan") still.paths[robot] = msg.poses.map((p) => [p.pose.position.x, p.pose.position.y]);
    else if (kind === "pose")
      still.poses[robot] = [msg.pose.position.x, msg.pose.position.y, yaw(msg.pose.orientation)];
  }
  console.log(JSON.stringify(still));
}
main().catch((e) => { console.error(e.stack || String(e)); process.exit(1); });
