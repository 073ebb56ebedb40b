// SPDX-License-Identifier: MIT
// node validate.js FILE...: runs the Khronos glTF validator (validateBytes) on each file and
// prints one JSON line per file {file, errors, warnings, infos, messages}; exits 1 when any
// file has an error.
const fs = require("fs");
const validator = require("gltf-validator");

async function main() {
  let failed = false;
  for (const file of process.argv.slice(2)) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
      maxIssues: 100,
    });
    const issues = report.issues;
    const line = {
      file,
      errors: issues.numErrors,
      warnings: issues.numWarnings,
      infos: issues.numInfos,
      messages: issues.messages.map((m) => `${m.severity} ${m.code} ${m.pointer || ""}: ${m.message}`),
    };
    console.log(JSON.stringify(line));
    failed = failed || issues.numErrors > 0;
  }
  process.exit(failed ? 1 : 0);
}

main().catch((e) => {
  console.error(e);
  process.exit(2);
});
