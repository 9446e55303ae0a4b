// What the viewer's browser tests share: Chromium launched headless through
// the viewer's playwright-core, and comparing two pictures.
import { createRequire } from 'node:module';
import path from 'node:path';

/// Chromium (at chromiumPath) headless, WebGL on SwiftShader, Chromium's
/// software renderer: there is no GPU here.
export async function launchBrowser(chromiumPath, viewerDir) {
  // playwright-core is one of the viewer's npm packages.
  const require = createRequire(path.join(path.resolve(viewerDir), 'package.json'));
  const { chromium } = require('playwright-core');
  return chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    args: ['--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader',
           '--enable-unsafe-swiftshader'],
  });
}

/// How many samples of two pictures' coarse grids (r, g, b triples) differ.
export function changed(a, b) {
  let n = 0;
  for (let i = 0; i < a.grid.length; i += 3)
    if (Math.abs(a.grid[i] - b.grid[i]) + Math.abs(a.grid[i + 1] - b.grid[i + 1]) +
        Math.abs(a.grid[i + 2] - b.grid[i + 2]) > 24) n += 1;
  return n;
}
