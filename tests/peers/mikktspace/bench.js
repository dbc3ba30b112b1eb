// Time MikkTSpace (npm `mikktspace`, the WebAssembly build) on one unindexed mesh.
// usage: node bench.js FOLDER REPEATS  — FOLDER holds positions.f32, normals.f32, uvs.f32
// (per corner, little-endian float32, uvs v up as the library stores them). Writes
// FOLDER/tangents.f32 (per corner xyzw; with v-up UVs MikkTSpace's w is already the library's
// and glTF's handedness, no negation needed) and prints one JSON line:
// {"seconds": [...], "triangles": N}.
"use strict";
const fs = require("fs");
const path = require("path");
const { generateTangents } = require("mikktspace");

function read(folder, name) {
  const bytes = fs.readFileSync(path.join(folder, name));
  return new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
}

const folder = process.argv[2];
const repeats = Number(process.argv[3] || 1);
const positions = read(folder, "positions.f32");
const normals = read(folder, "normals.f32");
const uvs = read(folder, "uvs.f32");
const seconds = [];
let tangents = null;
for (let i = 0; i < repeats; i++) {
  const start = process.hrtime.bigint();
  tangents = generateTangents(positions, normals, uvs);
  seconds.push(Number(process.hrtime.bigint() - start) / 1e9);
}
fs.writeFileSync(path.join(folder, "tangents.f32"), Buffer.from(tangents.buffer));
process.stdout.write(JSON.stringify({ seconds, triangles: positions.length / 9 }) + "\n");
