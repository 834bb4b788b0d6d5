// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Validates glTF files with the Khronos glTF-Validator (npm package gltf-validator, found on
// NODE_PATH; scripts/install-dependencies.sh installs it). Usage: node validate.js PATH...
// where a folder stands for every .gltf and .glb file in it (none is an error).
// Prints each file's error, warning, info and hint counts and every error and warning
// message; exits 1 when any file has an error (or cannot be read or parsed), 2 for usage.
"use strict";
const fs = require("fs");
const path = require("path");

let validator;
try {
  validator = require("gltf-validator");
} catch (e) {
  console.error("validate.js: cannot load gltf-validator (set NODE_PATH): " + e.message);
  process.exit(2);
}

if (process.argv.length < 3) {
  console.error("usage: node validate.js PATH...");
  process.exit(2);
}
const files = [];
for (const arg of process.argv.slice(2)) {
  if (fs.existsSync(arg) && fs.statSync(arg).isDirectory()) {
    const inside = fs.readdirSync(arg).filter((f) => /\.(gltf|glb)$/i.test(f)).sort();
    if (inside.length === 0) {
      console.error(`validate.js: no .gltf or .glb file in ${arg}`);
      process.exit(1);
    }
    files.push(...inside.map((f) => path.join(arg, f)));
  } else {
    files.push(arg);
  }
}

async function validateFile(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        const resource = path.resolve(path.dirname(file), decodeURIComponent(uri));
        fs.readFile(resource, (err, data) => (err ? reject(err.toString()) : resolve(data)));
      }),
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
    `${issues.numInfos} infos, ${issues.numHints} hints`);
  const names = ["error", "warning"];
  for (const m of issues.messages) {
    if (m.severity <= 1) {
      console.log(`  ${names[m.severity]} ${m.code} at ${m.pointer || m.offset || "-"}: ${m.message}`);
    }
  }
  return issues.numErrors === 0;
}

(async () => {
  let ok = true;
  for (const file of files) {
    try {
      ok = (await validateFile(file)) && ok;
    } catch (e) {
      console.log(`${file}: cannot validate: ${e}`);
      ok = false;
    }
  }
  process.exit(ok ? 0 : 1);
})();
