// Validates a .glb or .gltf with the Khronos glTF validator (npm gltf-validator) and prints
// "errors=N warnings=N infos=N hints=N", then one line per issue. Exit code 0 iff no errors.
// Run from the build tree's test-tools-npm folder, beside its node_modules.
import { readFile } from 'node:fs/promises';
import validator from 'gltf-validator';

const file = process.argv[2];
if (!file) {
  console.error('usage: node validate_gltf.mjs MODEL.glb');
  process.exit(2);
}
const report = await validator.validateBytes(new Uint8Array(await readFile(file)), {
  uri: file,
  maxIssues: 100,
  // A GLB has no external resources; any other URI would be an error we want to see.
  externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}`)),
});
const { numErrors, numWarnings, numInfos, numHints, messages } = report.issues;
console.log(`errors=${numErrors} warnings=${numWarnings} infos=${numInfos} hints=${numHints}`);
const severity = ['error', 'warning', 'info', 'hint'];
for (const m of messages)
  console.log(`${severity[m.severity]} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
process.exit(numErrors === 0 ? 0 : 1);
