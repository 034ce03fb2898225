// A meo view page with the viewer of another commit, for before/after pictures (docs/WEB_EDITOR.md,
// "What the page shows"): the data and three.js of a page today's meo wrote, the HTML shell, CSS and
// viewer.js of COMMIT (from git, in this repository). Works for commits whose page data has today's
// form (the deflated joints).
// node scripts/view_page_at.mjs COMMIT PAGE.html OUT.html
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';

const [commit, src, outPath] = process.argv.slice(2);
if (!outPath) {
  console.error('usage: node scripts/view_page_at.mjs COMMIT PAGE.html OUT.html');
  process.exit(2);
}
const show = (path) => execFileSync('git', ['show', `${commit}:tools/view/${path}`], { encoding: 'utf8' });
const html = readFileSync(src, 'utf8');
const dataTag = '<script type="application/json" id="meo-data">';
const d0 = html.indexOf(dataTag) + dataTag.length;
const data = html.slice(d0, html.indexOf('</script>', d0));
const s0 = html.indexOf('<script type="module">') + '<script type="module">'.length;
const script = html.slice(s0, html.lastIndexOf('</script>'));
// three.js is everything before the viewer: its first comment, or (minified) its opening `(()=>{`.
let v = script.indexOf("// meo's motion viewer and web editor");
if (v < 0) v = script.lastIndexOf('(()=>{"use strict"');
if (v < 0) throw new Error(`${src}: the viewer's script was not found in the page`);
const title = /<title>([^<]*)<\/title>/.exec(html)[1];
let page = show('page.html').replace('{{TITLE}}', title).replace('{{MODE}}', 'view').replace('{{STYLE}}', show('viewer.css'));
const a = page.indexOf('{{DATA}}'), b = page.indexOf('{{SCRIPT}}');
page = page.slice(0, a) + data + page.slice(a + 8, b) + script.slice(0, v) + show('viewer.js') + page.slice(b + 10);
writeFileSync(outPath, page);
console.log(`wrote ${outPath} with the viewer of ${commit}`);
