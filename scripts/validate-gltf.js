// The Khronos glTF validator's verdict on glTF files (.glb, or .gltf with its files beside it):
//   node scripts/validate-gltf.js VALIDATOR_PACKAGE_DIR FILE...
// One JSON line per file: {"file", "errors", "warnings", "infos", "messages"} (messages: the
// errors and warnings, each "CODE POINTER MESSAGE"). Exits 1 when a file has an error or a
// warning, 2 when the validator cannot run. Used by scripts/export-figure.sh,
// scripts/export-table.sh and the GltfValidator test.
const v = require(process.argv[2]); const fs = require('fs'); const path = require('path');
(async () => {
  for (const f of process.argv.slice(3)) {
    const dir = path.dirname(f);
    const read = (u) => new Promise((ok, no) => {
      try { ok(new Uint8Array(fs.readFileSync(path.join(dir, decodeURIComponent(u))))); } catch (e) { no(e.message); }
    });
    const r = await v.validateBytes(new Uint8Array(fs.readFileSync(f)), {uri: path.basename(f), externalResourceFunction: read});
    const said = r.issues.messages.filter(m => m.severity <= 1).map(m => m.code + ' ' + (m.pointer || '') + ' ' + m.message);
    console.log(JSON.stringify({file: f, errors: r.issues.numErrors, warnings: r.issues.numWarnings,
                                infos: r.issues.numInfos, messages: said}));
    if (r.issues.numErrors + r.issues.numWarnings) process.exitCode = 1;
  }
})().catch(e => { console.error(String(e)); process.exit(2); });
