// Validates glTF files with the Khronos glTF Validator (npm gltf-validator).
// Usage: node validate.js FILE...   Prints one summary line per file; exits 1
// when any file has errors (the messages are printed), 2 on usage errors.
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (error, data) =>
          error ? reject(error.toString()) : resolve(new Uint8Array(data)));
      }),
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ${issues.numInfos} infos, ` +
              `${issues.numHints} hints (validator ${report.validatorVersion})`);
  for (const message of issues.messages)
    if (message.severity <= 1) console.log(`  ${message.severity === 0 ? 'error' : 'warning'} ${message.code} ${message.pointer || ''}: ${message.message}`);
  return issues.numErrors;
}

(async () => {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: node validate.js FILE...');
    process.exit(2);
  }
  let errors = 0;
  for (const file of files) errors += await validate(file);
  process.exit(errors > 0 ? 1 : 0);
})().catch((error) => {
  console.error(`validate.js: ${error}`);
  process.exit(2);
});
