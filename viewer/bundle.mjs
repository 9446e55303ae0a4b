// Bundles the viewer's script with three.js into one minified IIFE for the
// page: `node bundle.mjs <out.js>` (the build runs it; see docs/viewer.md).
// esbuild's JS API, not its command, so that it works whether or not npm ran
// esbuild's install script (which swaps its command for the native binary).
import { build } from 'esbuild';
import { fileURLToPath } from 'node:url';

const [outfile] = process.argv.slice(2);
if (!outfile) {
  console.error('usage: node bundle.mjs <out.js>');
  process.exit(2);
}
await build({
  entryPoints: [fileURLToPath(new URL('src/main.js', import.meta.url))],
  outfile,
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  // three.js's licence comment stays, at the end of the bundle.
  legalComments: 'eof',
  logLevel: 'warning',
});
