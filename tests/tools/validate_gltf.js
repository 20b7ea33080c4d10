// Validates one .glb/.gltf file with the Khronos glTF validator and prints its report as JSON.
// Exit status: 0 when the report has no errors, 1 when it has, 2 when the file cannot be read.
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

const file = process.argv[2];
if (!file) { console.error('usage: node validate_gltf.js FILE'); process.exit(2); }
let bytes;
try { bytes = new Uint8Array(fs.readFileSync(file)); } catch (e) { console.error(`${file}: ${e.message}`); process.exit(2); }

validator.validateBytes(bytes, {
  uri: path.basename(file),
  externalResourceFunction: (uri) => new Promise((resolve, reject) => {
    fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (err, data) => err ? reject(err) : resolve(new Uint8Array(data)));
  }),
}).then((report) => {
  const summary = { file, errors: report.issues.numErrors, warnings: report.issues.numWarnings,
                    infos: report.issues.numInfos, messages: report.issues.messages.filter(m => m.severity === 0) };
  console.log(JSON.stringify(summary));
  process.exit(report.issues.numErrors === 0 ? 0 : 1);
}).catch((e) => { console.error(`${file}: ${e.message || e}`); process.exit(2); });
