// Runs the Khronos glTF validator on one file: `node validate.mjs FILE`.
// Prints the error and warning counts and every message; exits 1 when there is an error, 2 when the
// validator could not run (unreadable file, unknown format). The C++ export tests call it.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

const severities = ['error', 'warning', 'info', 'hint'];

async function main() {
  const file = process.argv[2];
  if (!file) {
    console.error('usage: node validate.mjs FILE.glb|FILE.gltf');
    return 2;
  }
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 200,
    // Embedded (data URI) buffers need no loader; external ones are read beside the file.
    externalResourceFunction: (uri) =>
      readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints`);
  for (const m of issues.messages) {
    console.log(`  ${severities[m.severity] ?? m.severity} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  }
  return issues.numErrors > 0 ? 1 : 0;
}

main().then((code) => process.exit(code), (error) => {
  console.error(`validate.mjs: ${error}`);
  process.exit(2);
});
