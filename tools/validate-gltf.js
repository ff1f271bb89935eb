#!/usr/bin/env node
// Validates a .gltf or .glb with the Khronos glTF-Validator and prints one line of JSON:
//   {"file": ..., "errors": N, "warnings": N, "infos": N, "hints": N,
//    "issues": [{"code", "severity", "pointer", "message"}, ...]}
// (issues lists errors and warnings only). Exit status: 0 when there are no errors, 1 when
// there are, 2 when the file cannot be read or is not glTF at all.
// Usage: node tools/validate-gltf.js FILE
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

const SEVERITY = ['error', 'warning', 'info', 'hint'];

async function main() {
  const file = process.argv[2];
  if (!file) {
    console.error('usage: validate-gltf.js FILE.gltf|FILE.glb');
    return 2;
  }
  let bytes;
  try {
    bytes = fs.readFileSync(file);
  } catch (e) {
    console.error(`validate-gltf: ${file}: ${e.message}`);
    return 2;
  }
  const dir = path.dirname(path.resolve(file));
  let report;
  try {
    report = await validator.validateBytes(new Uint8Array(bytes), {
      uri: path.basename(file),
      maxIssues: 0,
      writeTimestamp: false,
      // Side buffers (FILE.bin next to FILE.gltf) are validated too.
      externalResourceFunction: (uri) => new Promise((resolve, reject) => {
        fs.readFile(path.resolve(dir, decodeURIComponent(uri)), (err, data) => {
          if (err) reject(err.toString()); else resolve(new Uint8Array(data));
        });
      }),
    });
  } catch (e) {
    console.error(`validate-gltf: ${file}: ${e}`);
    return 2;
  }
  const issues = report.issues;
  const out = {
    file,
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    hints: issues.numHints,
    issues: issues.messages
      .filter((m) => m.severity <= 1)
      .map((m) => ({code: m.code, severity: SEVERITY[m.severity], pointer: m.pointer || '',
                    message: m.message})),
  };
  console.log(JSON.stringify(out));
  return out.errors > 0 ? 1 : 0;
}

main().then((code) => { process.exitCode = code; });
