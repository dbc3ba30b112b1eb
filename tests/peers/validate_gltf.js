// Validate .glb/.gltf files with the Khronos glTF-Validator; print one JSON report per line.
// usage: node validate_gltf.js FILE...   (external .bin and images load relative to each file)
"use strict";
const fs = require("fs");
const path = require("path");
const validator = require("gltf-validator");

async function validate(file) {
  const data = fs.readFileSync(file);
  const folder = path.dirname(file);
  const report = await validator.validateBytes(new Uint8Array(data), {
    uri: path.basename(file),
    format: file.toLowerCase().endsWith(".glb") ? "glb" : "gltf",
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.join(folder, decodeURIComponent(uri)), (error, bytes) =>
          error ? reject(error.toString()) : resolve(new Uint8Array(bytes)));
      }),
  });
  return { file, issues: report.issues, info: report.info };
}

(async () => {
  let status = 0;
  for (const file of process.argv.slice(2)) {
    try {
      process.stdout.write(JSON.stringify(await validate(file)) + "\n");
    } catch (error) {
      process.stdout.write(JSON.stringify({ file, error: String(error) }) + "\n");
      status = 1;
    }
  }
  process.exit(status);
})();
