// Validates glTF files with the Khronos glTF validator (npm gltf-validator), all in one process:
//   node validate.mjs FILE.gltf|FILE.glb ...
// Prints one line per file (errors, warnings, infos, hints and the messages above hints) and
// exits 1 if any file has an error or a warning, 0 otherwise.
import fs from 'node:fs';
import validator from 'gltf-validator';

let failed = false;
for (const file of process.argv.slice(2)) {
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: file,
    maxIssues: 1000,
    externalResourceFunction: (uri) => Promise.reject(new Error('no external resources: ' + uri)),
  });
  const i = report.issues;
  console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
  for (const m of i.messages)
    if (m.severity < 3) console.log(`  ${['error', 'warning', 'info'][m.severity]} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  if (i.numErrors > 0 || i.numWarnings > 0) failed = true;
}
process.exit(failed ? 1 : 0);
