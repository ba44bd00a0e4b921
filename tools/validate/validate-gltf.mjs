#!/usr/bin/env node
// Runs the Khronos glTF validator on one .glb or .gltf file (external buffers
// of a .gltf are loaded from beside it). Prints one summary line
//   FILE: errors N, warnings N, infos N, hints N
// then one line per reported issue, and exits 1 when there is any error,
// 2 when the file or the validator cannot be loaded.
import { readFile } from "node:fs/promises";
import path from "node:path";

const file = process.argv[2];
if (!file || process.argv.length > 3) {
  console.error("usage: validate-gltf.mjs FILE.glb|FILE.gltf");
  process.exit(2);
}

let validator;
try {
  validator = (await import("gltf-validator")).default;
} catch {
  console.error("gltf-validator is not installed: run scripts/setup.sh");
  process.exit(2);
}

let bytes;
try {
  bytes = new Uint8Array(await readFile(file));
} catch (error) {
  console.error(`${file}: cannot read: ${error.message}`);
  process.exit(2);
}

const folder = path.dirname(path.resolve(file));
let report;
try {
  report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0, // report every issue
    externalResourceFunction: async (uri) => new Uint8Array(await readFile(path.resolve(folder, decodeURIComponent(uri)))),
  });
} catch (error) {
  console.error(`${file}: the validator could not read the file: ${error}`);
  process.exit(2);
}

const issues = report.issues;
console.log(
  `${file}: errors ${issues.numErrors}, warnings ${issues.numWarnings}, infos ${issues.numInfos}, hints ${issues.numHints}`
);
const severity = ["error", "warning", "info", "hint"];
for (const message of issues.messages) {
  console.log(`  ${severity[message.severity]} ${message.code} ${message.pointer ?? ""}: ${message.message}`);
}
process.exit(issues.numErrors > 0 ? 1 : 0);
