// Validates glTF files with the Khronos glTF validator (npm gltf-validator): prints each file's
// counts and every issue, and exits 1 when any file has an error or a warning.
//   node validate.js NODE_MODULES FILE...
const fs = require('fs');
const path = require('path');
const validator = require(path.resolve(process.argv[2], 'gltf-validator'));

(async () => {
  let bad = 0;
  const files = process.argv.slice(3);
  if (files.length === 0) throw new Error('no files to validate');
  for (const file of files) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)),
                                                 {uri: path.basename(file), maxIssues: 1000});
    const n = report.issues;
    console.log(`${file}: ${n.numErrors} errors, ${n.numWarnings} warnings, ${n.numInfos} infos, ${n.numHints} hints`);
    for (const m of n.messages) console.log(`  [${['error', 'warning', 'info', 'hint'][m.severity]}] ${m.code} ${m.pointer || ''}: ${m.message}`);
    if (n.numErrors > 0 || n.numWarnings > 0) bad += 1;
  }
  if (bad > 0) {
    console.log(`${bad} of ${files.length} files have errors or warnings`);
    process.exit(1);
  }
})().catch((e) => { console.error(e); process.exit(1); });
