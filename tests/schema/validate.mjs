// Validates preset files against docs/preset.schema.json with Ajv, a JSON Schema
// 2020-12 validator that shares no code with Shadelab's loader.
//
//   node validate.mjs SCHEMA FILE_OR_FOLDER...
//
// Prints one line per file, "valid<TAB>FILE" or "invalid<TAB>FILE<TAB>where: why",
// and exits 0 when every file is valid, 1 when one is not, 2 on bad usage.
import Ajv2020 from "ajv/dist/2020.js";
import { readFileSync, readdirSync, statSync } from "node:fs";
import { join } from "node:path";

const [schemaPath, ...inputs] = process.argv.slice(2);
if (!schemaPath || inputs.length === 0) {
  console.error("usage: node validate.mjs SCHEMA FILE_OR_FOLDER...");
  process.exit(2);
}

// strict: the schema itself must be clean; strictNumbers: NaN and Infinity (1e999 in
// JSON.parse) are not numbers, as they are not for Shadelab; allErrors off: the first
// problem is enough for a verdict.
const ajv = new Ajv2020({ strict: true, strictNumbers: true, allowUnionTypes: false });
const validate = ajv.compile(JSON.parse(readFileSync(schemaPath, "utf8")));

function* jsonFiles(path) {
  if (statSync(path).isDirectory()) {
    for (const name of readdirSync(path).sort()) yield* jsonFiles(join(path, name));
  } else if (path.endsWith(".json")) {
    yield path;
  }
}

let allValid = true;
for (const input of inputs) {
  for (const file of jsonFiles(input)) {
    let document;
    try {
      document = JSON.parse(readFileSync(file, "utf8"));
    } catch (e) {
      console.log(`invalid\t${file}\tnot JSON: ${e.message}`);
      allValid = false;
      continue;
    }
    if (validate(document)) {
      console.log(`valid\t${file}`);
    } else {
      const e = validate.errors[0];
      console.log(`invalid\t${file}\t${e.instancePath || "/"}: ${e.message}`);
      allValid = false;
    }
  }
}
process.exit(allValid ? 0 : 1);
