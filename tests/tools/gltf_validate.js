// Runs the Khronos glTF-Validator (npm package gltf-validator) on one .gltf or .glb file:
//   node gltf_validate.js FILE
// Prints "errors N warnings N infos N hints N" and every issue; exits 0 when there are no
// errors and no warnings, 1 otherwise, 77 when the validator package cannot be found
// (NODE_PATH or GAC_GLTF_VALIDATOR_DIR, see scripts/install-deps --clients).
'use strict';
const fs = require('fs');
const path = require('path');

function loadValidator() {
  const places = [];
  if (process.env.GAC_GLTF_VALIDATOR_DIR) places.push(path.join(process.env.GAC_GLTF_VALIDATOR_DIR, 'node_modules', 'gltf-validator'));
  const cache = process.env.XDG_CACHE_HOME || path.join(process.env.HOME || '/root', '.cache');
  places.push(path.join(cache, 'gac', 'npm', 'node_modules', 'gltf-validator'));
  places.push('gltf-validator');
  for (const place of places) {
    try { return require(place); } catch (e) { /* try the next */ }
  }
  return null;
}

const validator = loadValidator();
if (!validator) {
  console.log('SKIP: the npm package gltf-validator is not installed (scripts/install-deps --clients)');
  process.exit(77);
}
const file = process.argv[2];
const bytes = new Uint8Array(fs.readFileSync(file));
validator.validateBytes(bytes, {
  uri: path.basename(file),
  maxIssues: 100,
  externalResourceFunction: (uri) => new Promise((resolve, reject) => {
    fs.readFile(path.join(path.dirname(file), decodeURIComponent(uri)), (error, data) => error ? reject(error) : resolve(new Uint8Array(data)));
  }),
}).then((report) => {
  const issues = report.issues;
  console.log(`errors ${issues.numErrors} warnings ${issues.numWarnings} infos ${issues.numInfos} hints ${issues.numHints}`);
  for (const message of issues.messages) console.log(`  ${message.code} (severity ${message.severity}) ${message.pointer || ''}: ${message.message}`);
  process.exit(issues.numErrors === 0 && issues.numWarnings === 0 ? 0 : 1);
}).catch((error) => {
  console.log(`validator failed: ${error}`);
  process.exit(1);
});
