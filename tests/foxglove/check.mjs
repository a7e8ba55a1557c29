// Reads MCAP files as Foxglove does: @mcap/core's McapIndexedReader (the reader Foxglove opens
// a local file with; it needs the summary, the chunk indexes and each chunk's message indexes),
// chunks decompressed by the wasm lz4/zstd decoders Foxglove ships, every ros2msg message
// decoded by @foxglove/rosmsg2-serialization from its channel's schema and every json one by
// JSON.parse. Checks, for every file: each channel's decoded messages are as many as the file's
// statistics say the writer wrote, every message decodes to every field of its schema, every
// metadata record and attachment reads.
// A pose's channels (schemas foxglove.*, JSON): the schema text is @foxglove/schemas' own (less its
// descriptions), and every message validates against the package's schema (ajv). The files given
// after --pose must have what Foxglove's 3-D panel draws: /tf (foxglove.FrameTransform, world ->
// glider) at every point of the outputs, each equal to the pose computed here from the outputs
// (position to ENU, the body's forward and up axes from the NED or ENU Euler angles by the rotation
// matrix), and /track (foxglove.SceneUpdate) ending at the last transform.
//   node check.mjs <file.mcap | folder>... [--pose <file.mcap | folder>...]
//   (a folder: every *.mcap in it, recursively)
// Prints one line per file; exits 1 if any file fails.
import { createRequire } from "node:module";
import { promises as fs } from "node:fs";
import path from "node:path";
import { isDeepStrictEqual } from "node:util";

const require = createRequire(import.meta.url);
const { McapIndexedReader } = require("@mcap/core");
const { FileHandleReadable } = require("@mcap/nodejs");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");
const { parse: parseMessageDefinition } = require("@foxglove/rosmsg");
const foxgloveSchemas = require("@foxglove/schemas/jsonschema");
const Ajv = require("ajv");
const lz4 = require("@foxglove/wasm-lz4");
const zstd = require("@foxglove/wasm-zstd");

await lz4.isLoaded;
await zstd.isLoaded;
const decompressHandlers = {
  lz4: (buffer, size) => lz4(buffer, Number(size)),
  zstd: (buffer, size) => zstd.decompress(buffer, Number(size)),
};

async function files(args) {
  const out = [];
  for (const a of args) {
    const st = await fs.stat(a);
    if (st.isDirectory()) {
      const entries = await fs.readdir(a, { recursive: true });
      out.push(...entries.filter((e) => e.endsWith(".mcap")).sort().map((e) => path.join(a, e)));
    } else {
      out.push(a);
    }
  }
  return out;
}

const ajv = new Ajv({ allErrors: true, strict: true });
const validators = new Map();

/// `o` without its `description` keys, at every depth.
function withoutDescriptions(o) {
  if (Array.isArray(o)) return o.map(withoutDescriptions);
  if (o && typeof o === "object") {
    return Object.fromEntries(Object.entries(o).filter(([k]) => k !== "description").map(([k, v]) => [k, withoutDescriptions(v)]));
  }
  return o;
}

/// The validator of a Foxglove schema the file carries: the package's schema of that name, which
/// the file's text must equal (less the descriptions).
function foxgloveValidator(channel, schema, text) {
  const name = schema.name.slice("foxglove.".length);
  const published = foxgloveSchemas[name];
  if (!published) throw new Error(`${channel.topic}: ${schema.name} is not a schema of @foxglove/schemas`);
  if (schema.encoding !== "jsonschema" || channel.messageEncoding !== "json") {
    throw new Error(`${channel.topic}: ${schema.name} as ${schema.encoding}/${channel.messageEncoding}, not jsonschema/json`);
  }
  if (!isDeepStrictEqual(JSON.parse(text), withoutDescriptions(published))) {
    throw new Error(`${channel.topic}: the schema text of ${schema.name} is not @foxglove/schemas' (less its descriptions)`);
  }
  if (!validators.has(name)) validators.set(name, ajv.compile(published));
  return validators.get(name);
}

/// The decoder of a channel and the field names its messages must have.
function decoderOf(channel, schema) {
  const text = new TextDecoder().decode(schema?.data ?? new Uint8Array());
  if (channel.messageEncoding === "cdr" && schema?.encoding === "ros2msg") {
    const defs = parseMessageDefinition(text, { ros2: true });
    const reader = new MessageReader(defs);
    const fields = defs[0].definitions.filter((d) => !d.isConstant).map((d) => d.name);
    return { fields, decode: (data) => reader.readMessage(data) };
  }
  if (channel.messageEncoding === "json" && schema?.name.startsWith("foxglove.")) {
    const validate = foxgloveValidator(channel, schema, text);
    const decode = (data) => {
      const msg = JSON.parse(new TextDecoder().decode(data));
      if (!validate(msg)) throw new Error(`a message on ${channel.topic} is not a ${schema.name}: ${ajv.errorsText(validate.errors)}`);
      return msg;
    };
    return { fields: [], decode, foxglove: schema.name };
  }
  if (channel.messageEncoding === "json") {
    const props = schema?.encoding === "jsonschema" ? Object.keys(JSON.parse(text).properties ?? {}) : [];
    return { fields: props, decode: (data) => JSON.parse(new TextDecoder().decode(data)) };
  }
  throw new Error(`channel ${channel.topic}: message encoding ${channel.messageEncoding} with schema encoding ` +
    `${schema?.encoding} is not one the runner writes`);
}

/// Where each pose key's variable is in the outputs: the channel and the message key whose field
/// metadata names it.
function poseSources(reader, tf) {
  const frame = tf.metadata.get("pose.frame");
  if (frame !== "NED" && frame !== "ENU") throw new Error(`/tf: pose.frame ${frame}, not NED or ENU`);
  const sources = {};
  for (const key of ["x", "y", "z", "roll", "pitch", "yaw"]) {
    const variable = tf.metadata.get(`pose.${key}`);
    for (const [id, ch] of reader.channelsById) {
      for (const [k, v] of ch.metadata) {
        if (k.startsWith("field.") && JSON.parse(v).variable === variable) sources[key] = { id, key: k.slice(6) };
      }
    }
    if (!sources[key]) throw new Error(`/tf: the pose's ${key} (${variable}) is in no outputs channel`);
  }
  return { frame, sources };
}

/// The body's forward and up axes in the world (ENU) of Euler ZYX angles given in `frame`, from
/// the rotation matrix Rz(yaw) Ry(pitch) Rx(roll)'s first and third columns.
function axesByHand(frame, roll, pitch, yaw) {
  const [sf, cf, st, ct, sp, cp] = [Math.sin(roll), Math.cos(roll), Math.sin(pitch), Math.cos(pitch), Math.sin(yaw), Math.cos(yaw)];
  const first = [ct * cp, ct * sp, -st];
  const third = [cp * st * cf + sp * sf, sp * st * cf - cp * sf, ct * cf];
  // NED (n, e, d) is ENU (e, n, -d); NED's body z is down, so up is its opposite.
  if (frame === "NED") return [[first[1], first[0], -first[2]], [-third[1], -third[0], third[2]]];
  return [first, third];
}

function rotate(q, v) {
  const [x, y, z, w] = [q.x, q.y, q.z, q.w];
  // v + 2 w (u x v) + 2 u x (u x v), u the vector part
  const c1 = [y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0]];
  const c2 = [y * c1[2] - z * c1[1], z * c1[0] - x * c1[2], x * c1[1] - y * c1[0]];
  return [0, 1, 2].map((i) => v[i] + 2 * w * c1[i] + 2 * c2[i]);
}

/// What Foxglove's 3-D panel needs of a file with a pose, and the transforms equal to the pose of
/// the outputs at the same log time.
function checkPose(reader, messages) {
  const byTopic = (t) => [...reader.channelsById.values()].filter((c) => c.topic === t);
  const [tf] = byTopic("/tf");
  const [track] = byTopic("/track");
  if (!tf || reader.schemasById.get(tf.schemaId)?.name !== "foxglove.FrameTransform") throw new Error("no /tf of foxglove.FrameTransform");
  if (!track || reader.schemasById.get(track.schemaId)?.name !== "foxglove.SceneUpdate") throw new Error("no /track of foxglove.SceneUpdate");
  const { frame, sources } = poseSources(reader, tf);
  const at = (key, time) => messages.get(sources[key].id)?.get(time)?.[sources[key].key];
  const tfs = [...(messages.get(tf.id) ?? new Map())];
  const points = messages.get(sources.x.id)?.size ?? 0;
  if (tfs.length === 0 || tfs.length !== points) throw new Error(`${tfs.length} transforms for ${points} points of the outputs`);
  for (const [time, m] of tfs) {
    if (m.parent_frame_id !== "world" || m.child_frame_id !== "glider") throw new Error(`/tf at ${time}: ${m.parent_frame_id} -> ${m.child_frame_id}, not world -> glider`);
    if (BigInt(m.timestamp.sec) * 1000000000n + BigInt(m.timestamp.nsec) !== time) throw new Error(`/tf at ${time}: stamped ${JSON.stringify(m.timestamp)}`);
    const [x, y, z, roll, pitch, yaw] = ["x", "y", "z", "roll", "pitch", "yaw"].map((k) => at(k, time));
    const want = frame === "NED" ? [y, x, -z] : [x, y, z];
    const got = [m.translation.x, m.translation.y, m.translation.z];
    if (want.some((w, i) => w !== got[i])) throw new Error(`/tf at ${time}: translation ${got}, the outputs give ${want}`);
    const [forward, up] = axesByHand(frame, roll, pitch, yaw);
    for (const [axis, body, w] of [["forward", [1, 0, 0], forward], ["up", [0, 0, 1], up]]) {
      const g = rotate(m.rotation, body);
      if (g.some((gi, i) => Math.abs(gi - w[i]) > 1e-9)) throw new Error(`/tf at ${time}: the body's ${axis} axis ${g}, the outputs give ${w}`);
    }
  }
  const tracks = [...(messages.get(track.id) ?? new Map())];
  const [lastTime, last] = tracks[tracks.length - 1] ?? [];
  const [tfTime, tfLast] = tfs[tfs.length - 1];
  const line = last?.entities.find((e) => e.id === "track")?.lines[0];
  if (lastTime !== tfTime || !line || last.entities[0].frame_id !== "world") throw new Error("/track does not end at the last transform, in world");
  const end = line.points[line.points.length - 1];
  if (["x", "y", "z"].some((c) => Math.abs(end[c] - tfLast.translation[c]) > 0.0005)) throw new Error(`/track ends at ${JSON.stringify(end)}, the vehicle at ${JSON.stringify(tfLast.translation)}`);
  return `pose ${frame}: ${tfs.length} transforms equal to the outputs' pose, ${tracks.length} track updates (${line.points.length} points at the end)`;
}

async function check(file, pose) {
  const handle = await fs.open(file, "r");
  try {
    const reader = await McapIndexedReader.Initialize({ readable: new FileHandleReadable(handle), decompressHandlers });
    if (!reader.statistics) throw new Error("no statistics record");
    const decoders = new Map();
    for (const [id, channel] of reader.channelsById) {
      decoders.set(id, decoderOf(channel, reader.schemasById.get(channel.schemaId)));
    }
    const counts = new Map();
    const kept = new Map(); // channel id -> log time -> message, for the pose check
    let lastTime = -1n;
    for await (const m of reader.readMessages()) {
      const d = decoders.get(m.channelId);
      if (!d) throw new Error(`a message on unknown channel ${m.channelId}`);
      const msg = d.decode(m.data);
      if (pose) {
        if (!kept.has(m.channelId)) kept.set(m.channelId, new Map());
        kept.get(m.channelId).set(m.logTime, msg);
      }
      for (const f of d.fields) {
        if (!(f in msg)) throw new Error(`a message on ${reader.channelsById.get(m.channelId).topic} lacks field ${f}`);
      }
      if (m.logTime < lastTime) throw new Error(`log times out of order at ${m.logTime}`);
      lastTime = m.logTime;
      counts.set(m.channelId, (counts.get(m.channelId) ?? 0) + 1);
    }
    let total = 0;
    for (const [id, channel] of reader.channelsById) {
      const want = Number(reader.statistics.channelMessageCounts.get(id) ?? 0n);
      const got = counts.get(id) ?? 0;
      if (got !== want) throw new Error(`${channel.topic}: ${got} messages read, the writer wrote ${want}`);
      total += got;
    }
    if (total !== Number(reader.statistics.messageCount)) {
      throw new Error(`${total} messages read, the statistics say ${reader.statistics.messageCount}`);
    }
    let metadata = 0;
    for (const idx of reader.metadataIndexes) {
      for await (const _ of reader.readMetadata({ name: idx.name })) metadata++;
    }
    let attachments = 0;
    for (const idx of reader.attachmentIndexes) {
      for await (const _ of reader.readAttachments({ name: idx.name })) attachments++;
    }
    const poseText = pose ? `; ${checkPose(reader, kept)}` : "";
    const compression = [...new Set(reader.chunkIndexes.map((c) => c.compression || "none"))].join("+") || "no chunks";
    const encodings = [...new Set([...reader.channelsById.values()].map((c) => c.messageEncoding))].join("+");
    console.log(`ok ${file}: ${total} messages on ${reader.channelsById.size} channels (${encodings}, ` +
      `${reader.chunkIndexes.length} chunks ${compression}), ${metadata} metadata, ${attachments} attachments${poseText}`);
    return total;
  } finally {
    await handle.close();
  }
}

const args = process.argv.slice(2);
const split = args.indexOf("--pose");
const plain = await files(split < 0 ? args : args.slice(0, split));
const withPose = split < 0 ? [] : await files(args.slice(split + 1));
const list = [...plain.map((f) => [f, false]), ...withPose.map((f) => [f, true])];
if (list.length === 0) {
  console.error("no MCAP file given");
  process.exit(2);
}
let failed = 0;
for (const [f, pose] of list) {
  try {
    await check(f, pose);
  } catch (e) {
    failed++;
    console.error(`FAILED ${f}: ${e.message ?? e}`);
  }
}
console.log(`${list.length - failed} of ${list.length} files read by Foxglove's indexed reader`);
process.exit(failed ? 1 : 0);
