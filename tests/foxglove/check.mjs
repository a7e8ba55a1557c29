// Reads MCAP files as Foxglove does: @mcap/core's McapIndexedReader (the reader Foxglove opens
// a local file with; it needs the summary, the chunk indexes and each chunk's message indexes),
// chunks decompressed by the wasm lz4/zstd decoders Foxglove ships, every ros2msg message
// decoded by @foxglove/rosmsg2-serialization from its channel's schema and every json one by
// JSON.parse. Checks, for every file: each channel's decoded messages are as many as the file's
// statistics say the writer wrote, every message decodes to every field of its schema, every
// metadata record and attachment reads.
//   node check.mjs <file.mcap | folder>...   (a folder: every *.mcap in it, recursively)
// Prints one line per file; exits 1 if any file fails.
import { createRequire } from "node:module";
import { promises as fs } from "node:fs";
import path from "node:path";

const require = createRequire(import.meta.url);
const { McapIndexedReader } = require("@mcap/core");
const { FileHandleReadable } = require("@mcap/nodejs");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");
const { parse: parseMessageDefinition } = require("@foxglove/rosmsg");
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

/// The decoder of a channel and the field names its messages must have.
function decoderOf(channel, schema) {
  const text = new TextDecoder().decode(schema?.data ?? new Uint8Array());
  if (channel.messageEncoding === "cdr" && schema?.encoding === "ros2msg") {
    const defs = parseMessageDefinition(text, { ros2: true });
    const reader = new MessageReader(defs);
    const fields = defs[0].definitions.filter((d) => !d.isConstant).map((d) => d.name);
    return { fields, decode: (data) => reader.readMessage(data) };
  }
  if (channel.messageEncoding === "json") {
    const props = schema?.encoding === "jsonschema" ? Object.keys(JSON.parse(text).properties ?? {}) : [];
    return { fields: props, decode: (data) => JSON.parse(new TextDecoder().decode(data)) };
  }
  throw new Error(`channel ${channel.topic}: message encoding ${channel.messageEncoding} with schema encoding ` +
    `${schema?.encoding} is not one the runner writes`);
}

async function check(file) {
  const handle = await fs.open(file, "r");
  try {
    const reader = await McapIndexedReader.Initialize({ readable: new FileHandleReadable(handle), decompressHandlers });
    if (!reader.statistics) throw new Error("no statistics record");
    const decoders = new Map();
    for (const [id, channel] of reader.channelsById) {
      decoders.set(id, decoderOf(channel, reader.schemasById.get(channel.schemaId)));
    }
    const counts = new Map();
    let lastTime = -1n;
    for await (const m of reader.readMessages()) {
      const d = decoders.get(m.channelId);
      if (!d) throw new Error(`a message on unknown channel ${m.channelId}`);
      const msg = d.decode(m.data);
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
    const compression = [...new Set(reader.chunkIndexes.map((c) => c.compression || "none"))].join("+") || "no chunks";
    const encodings = [...new Set([...reader.channelsById.values()].map((c) => c.messageEncoding))].join("+");
    console.log(`ok ${file}: ${total} messages on ${reader.channelsById.size} channels (${encodings}, ` +
      `${reader.chunkIndexes.length} chunks ${compression}), ${metadata} metadata, ${attachments} attachments`);
    return total;
  } finally {
    await handle.close();
  }
}

const list = await files(process.argv.slice(2));
if (list.length === 0) {
  console.error("no MCAP file given");
  process.exit(2);
}
let failed = 0;
for (const f of list) {
  try {
    await check(f);
  } catch (e) {
    failed++;
    console.error(`FAILED ${f}: ${e.message ?? e}`);
  }
}
console.log(`${list.length - failed} of ${list.length} files read by Foxglove's indexed reader`);
process.exit(failed ? 1 : 0);
