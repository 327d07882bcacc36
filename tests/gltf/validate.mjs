// Runs the Khronos glTF-Validator on each file named on the command line.
// Prints one line per file; lists every error and warning; exits 1 if any
// file has an error or a warning (infos and hints are reported, not failures).
//   node tests/gltf/validate.mjs OUT.gltf OUT.glb ...
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const validator = require('gltf-validator');

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node validate.mjs FILE.gltf|FILE.glb...');
  process.exit(2);
}

let failed = false;
for (const file of files) {
  let report;
  try {
    const bytes = new Uint8Array(await readFile(file));
    report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      format: file.toLowerCase().endsWith('.glb') ? 'glb' : 'gltf',
      maxIssues: 0,  // no limit
      // External buffers and images are checked too, relative to the asset.
      externalResourceFunction: (uri) =>
        readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
    });
  } catch (error) {
    console.log(`FAIL ${file}: the validator could not run: ${error}`);
    failed = true;
    continue;
  }
  const { numErrors, numWarnings, numInfos, numHints, messages } = report.issues;
  const bad = numErrors + numWarnings > 0;
  failed ||= bad;
  console.log(`${bad ? 'FAIL' : 'ok'} ${file}: ${numErrors} errors, ${numWarnings} warnings, ` +
              `${numInfos} infos, ${numHints} hints; generator "${report.info?.generator ?? ''}"`);
  for (const m of messages) {
    const severity = ['error', 'warning', 'info', 'hint'][m.severity] ?? m.severity;
    if (bad || m.severity <= 2) console.log(`  ${severity} ${m.code} at ${m.pointer ?? m.offset ?? ''}: ${m.message}`);
  }
}
process.exit(failed ? 1 : 0);
