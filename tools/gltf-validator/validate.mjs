// Validates one glTF file with the Khronos glTF validator, loading its external buffers and
// images from beside it. Prints the issue counts and the errors and warnings; exit status 1 when
// the validator reports an error.
//   node tools/gltf-validator/validate.mjs FILE.gltf
import validator from 'gltf-validator';
import fs from 'fs';
import path from 'path';

const file = process.argv[2];
if (!file) {
  console.error('usage: node validate.mjs FILE.gltf|FILE.glb');
  process.exit(2);
}
const data = new Uint8Array(fs.readFileSync(file));
const report = await validator.validateBytes(data, {
  uri: file,
  externalResourceFunction: (uri) =>
    new Promise((resolve, reject) => {
      fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (err, bytes) =>
        err ? reject(err.toString()) : resolve(new Uint8Array(bytes)));
    }),
});
const serious = report.issues.messages.filter((m) => m.severity <= 1);
console.log(`${file}: ${report.issues.numErrors} errors, ${report.issues.numWarnings} warnings`);
for (const m of serious) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer}: ${m.message}`);
process.exit(report.issues.numErrors > 0 ? 1 : 0);
