// A recorded sample in the HTML viewer, in a real headless Chromium:
//
//   node sample_browser.mjs <chromium> <viewer dir> <ball_off_table.html>
//
// The page is the one ball_off_table --pictures writes: its red ball rolls
// to the right along the table and falls off it. The page must load with no
// error, show the ball at the start and at the end, the ball must have moved
// right on the screen, playing must advance the time and change the
// picture, and the plot must draw. Exits non-zero if a check fails.
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { changed, launchBrowser } from './browser.mjs';

const [chromiumPath, viewerDir, pagePath] = process.argv.slice(2);
if (!pagePath) {
  console.error('usage: node sample_browser.mjs <chromium> <viewer dir> <page.html>');
  process.exit(2);
}

let failures = 0;
function check(condition, what, detail = '') {
  console.log(`${condition ? 'ok  ' : 'FAIL'} ${what}${detail ? `: ${detail}` : ''}`);
  if (!condition) failures += 1;
}

/// In the page: the red (ball) pixels' count and mean x, the pixels unlike
/// the corner's, and a coarse grid to compare two pictures by.
function readPicture(selector) {
  const source = document.querySelector(selector);
  const copy = document.createElement('canvas');
  copy.width = source.width;
  copy.height = source.height;
  const g = copy.getContext('2d');
  g.drawImage(source, 0, 0);
  const { data, width, height } = g.getImageData(0, 0, copy.width, copy.height);
  const bg = [data[0], data[1], data[2]];
  let differing = 0, red = 0, redX = 0;
  const grid = [];
  for (let y = 0; y < height; ++y)
    for (let x = 0; x < width; ++x) {
      const i = 4 * (y * width + x);
      const r = data[i], gr = data[i + 1], b = data[i + 2];
      if (Math.abs(r - bg[0]) + Math.abs(gr - bg[1]) + Math.abs(b - bg[2]) > 24)
        differing += 1;
      if (r > 100 && r > 1.8 * gr && r > 1.8 * b) {
        red += 1;
        redX += x;
      }
      if (x % 8 === 0 && y % 8 === 0) grid.push(r, gr, b);
    }
  return { width, height, differing, red, redX: red ? redX / red : NaN, grid };
}

const browser = await launchBrowser(chromiumPath, viewerDir);
try {
  const page = await browser.newPage({ viewport: { width: 1000, height: 720 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console error: ${m.text()}`);
  });
  await page.goto(pathToFileURL(path.resolve(pagePath)).href);
  await page.waitForFunction(() => window.oceViewer?.ready || window.oceViewer?.error,
                             null, { timeout: 20000 });
  const loadError = await page.evaluate(() => window.oceViewer.error);
  check(loadError === null, 'the sample\'s page loads its scene', loadError ?? '');
  if (loadError !== null) throw new Error('the scene did not load');

  const duration = await page.evaluate(() => window.oceViewer.duration);
  check(duration > 0.5 && duration < 1.5, 'the recorded run lasts about 1.2 s',
        String(duration));
  const picture = () => page.evaluate(readPicture, '#oce-scene canvas');
  await page.evaluate(() => window.oceViewer.seek(0));
  const start = await picture();
  check(start.differing > 0.01 * start.width * start.height, 'the picture is not blank',
        `${start.differing} pixels`);
  check(start.red > 20, 'the ball is seen at the start', `${start.red} red pixels`);
  await page.evaluate((t) => window.oceViewer.seek(t), duration);
  const end = await picture();
  check(end.red > 20, 'the ball is seen at the end', `${end.red} red pixels`);
  check(end.redX - start.redX > 0.1 * start.width, 'the ball has moved right',
        `x = ${start.redX.toFixed(1)} -> ${end.redX.toFixed(1)} of ${start.width}`);

  await page.evaluate(() => window.oceViewer.seek(0));
  const before = await picture();
  await page.click('#oce-play');
  await page.waitForTimeout(700);
  const t = await page.evaluate(() => window.oceViewer.time());
  const during = await picture();
  check(t > 0.1, 'playing advances the time', `t = ${t.toFixed(3)} s`);
  check(changed(before, during) > 0, 'playing changes the picture',
        `${changed(before, during)} grid samples changed`);
  const plot = await page.evaluate(readPicture, '#oce-plot');
  check(plot.differing > 0.01 * plot.width * plot.height, 'the plot draws',
        `${plot.differing} pixels`);
  check(errors.length === 0, 'no page or console errors', errors.join('; '));
} finally {
  await browser.close();
}
process.exit(failures ? 1 : 0);
