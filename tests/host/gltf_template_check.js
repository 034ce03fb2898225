// Checks meo's output written through a --template (tests/host/gltf_template_test.sh): the
// Khronos validator gives 0 errors, 0 warnings and no UNUSED_OBJECT; the first key time is the
// template's (as float32); one animation; no more accessors than the template held.
// Usage: node gltf_template_check.js NODE_MODULES TEMPLATE.glb OUT.glb
const fs = require('fs');
const path = require('path');
const validator = require(path.resolve(process.argv[2], 'gltf-validator'));

function gltfJson(file) {
  const b = fs.readFileSync(file);
  return JSON.parse(b.subarray(20, 20 + b.readUInt32LE(12)).toString());
}
function firstKey(j) {
  return Math.min(...j.animations[0].samplers.map((s) => j.accessors[s.input].min[0]));
}

async function main() {
  const [tplFile, outFile] = process.argv.slice(3);
  const failures = [];
  const tpl = gltfJson(tplFile), out = gltfJson(outFile);
  for (const [name, file] of [['template', tplFile], ['output', outFile]]) {
    const r = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), { uri: path.basename(file), maxIssues: 5000 });
    const unused = r.issues.messages.filter((m) => m.code === 'UNUSED_OBJECT');
    console.log(`${name} ${path.basename(file)}: ${r.issues.numErrors} errors, ${r.issues.numWarnings} warnings, ` +
      `${r.issues.numInfos} infos (${unused.length} UNUSED_OBJECT), ${gltfJson(file).accessors.length} accessors, ` +
      `${fs.statSync(file).size} bytes`);
    for (const m of r.issues.messages.slice(0, 8)) console.log(`  ${m.severity} ${m.code} ${m.pointer || ''}: ${m.message}`);
    if (name === 'output') {
      if (r.issues.numErrors || r.issues.numWarnings) failures.push('the output has errors or warnings');
      if (unused.length) failures.push(`the output has ${unused.length} UNUSED_OBJECT infos`);
    }
  }
  const t0 = firstKey(tpl), t1 = firstKey(out);
  console.log(`first key: template ${t0}, output ${t1}`);
  if (t0 <= 0) failures.push('the template\'s keys start at 0: the test needs a later start');
  if (Math.fround(t0) !== Math.fround(t1)) failures.push(`the first key moved: ${t0} -> ${t1}`);
  if (out.animations.length !== 1) failures.push(`${out.animations.length} animations`);
  if (out.accessors.length > tpl.accessors.length) failures.push(`${tpl.accessors.length} -> ${out.accessors.length} accessors`);
  if (!out.meshes || out.meshes.length !== tpl.meshes.length) failures.push('the mesh was not kept');
  for (const f of failures) console.log(`FAIL ${f}`);
  process.exit(failures.length ? 1 : 0);
}
main().catch((e) => { console.error(e); process.exit(2); });
