// Builds the dashboard into dist/ (what the daemon serves): index.html, app.js (one ES module,
// minified, preact + htm + uPlot inside) and app.css (ours + uPlot's). Fails on any error.
// Usage: node build.mjs [--out DIR]
import * as esbuild from 'esbuild';
import { copyFile, mkdir, readFile, rm, writeFile } from 'node:fs/promises';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const i = process.argv.indexOf('--out');
const out = i > 0 ? process.argv[i + 1] : join(here, 'dist');

await rm(out, { recursive: true, force: true });
await mkdir(out, { recursive: true });
await esbuild.build({
  entryPoints: [join(here, 'src/main.js')], bundle: true, format: 'esm', minify: true, target: ['chrome110', 'firefox110'],
  outfile: join(out, 'app.js'), legalComments: 'linked', logLevel: 'warning',
});
const css = [await readFile(join(here, 'node_modules/uplot/dist/uPlot.min.css'), 'utf8'), await readFile(join(here, 'src/style.css'), 'utf8')];
const min = await esbuild.transform(css.join('\n'), { loader: 'css', minify: true });
await writeFile(join(out, 'app.css'), min.code);
await copyFile(join(here, 'index.html'), join(out, 'index.html'));
console.log(`web: built ${out}`);
