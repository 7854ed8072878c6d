// validate.mjs FILE...: the Khronos glTF-Validator (npm gltf-validator) on each file, external resources
// (a .gltf's .bin) read from beside it. Prints one JSON line per file: {file, errors, warnings, infos,
// hints, messages}. Exit 0 when every file has 0 errors and 0 warnings, 1 when one has any, 2 when a file
// cannot be read.
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';

const validator = createRequire(import.meta.url)('gltf-validator');
const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node validate.mjs FILE...');
  process.exit(2);
}
let clean = true;
for (const file of files) {
  let bytes;
  try {
    bytes = new Uint8Array(fs.readFileSync(file));
  } catch (e) {
    console.error(`validate.mjs: cannot read ${file}: ${e.message}`);
    process.exit(2);
  }
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        try {
          resolve(new Uint8Array(fs.readFileSync(path.join(path.dirname(file), decodeURIComponent(uri)))));
        } catch (e) {
          reject(e.toString());
        }
      }),
  });
  const i = report.issues;
  console.log(JSON.stringify({ file, errors: i.numErrors, warnings: i.numWarnings, infos: i.numInfos, hints: i.numHints,
    messages: i.messages.map((m) => `${m.severity === 0 ? 'error' : m.severity === 1 ? 'warning' : 'info'} ${m.code} ${m.pointer || ''}: ${m.message}`) }));
  if (i.numErrors !== 0 || i.numWarnings !== 0) clean = false;
}
process.exit(clean ? 0 : 1);
