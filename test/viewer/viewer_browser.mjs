// The HTML viewer in a real headless Chromium, driven by playwright-core:
//
//   node viewer_browser.mjs <chromium> <viewer dir> <page.html>
//
// The page is WriteViewerSample.cpp's: a red box moving along +x from
// x = -1 to 1 m over 2 s, a green quad whose morph target doubles its height
// from t = 1 s (STEP), a camera at z = 5 with a vertical field of view of
// 0.8 rad, and a series of x [m] and v [m/s]. Exits non-zero on the first
// check that fails.
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { changed, launchBrowser } from './browser.mjs';

const [chromiumPath, viewerDir, pagePath] = process.argv.slice(2);
if (!pagePath) {
  console.error('usage: node viewer_browser.mjs <chromium> <viewer dir> <page.html>');
  process.exit(2);
}

const DURATION = 2;
const CAMERA_DISTANCE = 5;
const CAMERA_YFOV = 0.8;

let failures = 0;
function check(condition, what, detail = '') {
  console.log(`${condition ? 'ok  ' : 'FAIL'} ${what}${detail ? `: ${detail}` : ''}`);
  if (!condition) failures += 1;
}

/// In the page: what the scene canvas shows. The counts and centroid of the
/// red (box) and green (quad) pixels, the pixels that are not background,
/// and a coarse grid of samples to compare two pictures by.
function readPicture(canvasSelector) {
  const source = document.querySelector(canvasSelector);
  const copy = document.createElement('canvas');
  copy.width = source.width;
  copy.height = source.height;
  const g = copy.getContext('2d');
  g.drawImage(source, 0, 0);
  const { data, width, height } = g.getImageData(0, 0, copy.width, copy.height);
  const at = (i) => [data[i], data[i + 1], data[i + 2]];
  const background = at(0);
  let differing = 0;
  let red = 0;
  let redX = 0;
  let green = 0;
  const grid = [];
  for (let y = 0; y < height; ++y)
    for (let x = 0; x < width; ++x) {
      const i = 4 * (y * width + x);
      const [r, gr, b] = at(i);
      const d = Math.abs(r - background[0]) + Math.abs(gr - background[1]) +
        Math.abs(b - background[2]);
      if (d > 24) differing += 1;
      if (r > 120 && gr < 80 && b < 80) {
        red += 1;
        redX += x;
      }
      if (gr > 100 && r < 80 && b < 80) green += 1;
      if (x % 8 === 0 && y % 8 === 0) grid.push(r, gr, b);
    }
  return { width, height, background, differing, red, redX: redX / red, green, grid };
}

const browser = await launchBrowser(chromiumPath, viewerDir);
try {
  const page = await browser.newPage({ viewport: { width: 1000, height: 720 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console error: ${m.text()}`);
  });
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  const external = [];
  page.on('request', (r) => {
    if (!/^(file|data|blob):/.test(r.url())) external.push(r.url());
  });

  await page.goto(pathToFileURL(path.resolve(pagePath)).href);
  await page.waitForFunction(() => window.oceViewer?.ready || window.oceViewer?.error,
                             null, { timeout: 20000 });
  const loadError = await page.evaluate(() => window.oceViewer.error);
  check(loadError === null, 'the page loads the scene', loadError ?? '');
  if (loadError !== null)
    throw new Error('the scene did not load: the other checks cannot run');

  const viewer = {
    duration: () => page.evaluate(() => window.oceViewer.duration),
    time: () => page.evaluate(() => window.oceViewer.time()),
    seek: (t) => page.evaluate((t) => window.oceViewer.seek(t), t),
    playing: () => page.evaluate(() => window.oceViewer.playing()),
    picture: () => page.evaluate(readPicture, '#oce-scene canvas'),
  };
  const plotPicture = () => page.evaluate(readPicture, '#oce-plot');

  check(Math.abs((await viewer.duration()) - DURATION) < 1e-6, 'the run lasts 2 s',
        String(await viewer.duration()));
  check(await page.title() === 'Viewer test: a box moving along x', 'the title');

  // The start and the end, through the file's camera.
  await viewer.seek(0);
  const start = await viewer.picture();
  check(start.differing > 0.01 * start.width * start.height, 'the picture is not blank',
        `${start.differing} pixels differ from the background`);
  check(start.red > 100, 'the box is seen at t = 0', `${start.red} red pixels`);
  await viewer.seek(DURATION);
  const end = await viewer.picture();
  check(end.red > 100, 'the box is seen at the end', `${end.red} red pixels`);
  check(start.redX < start.width / 2 && end.redX > end.width / 2,
        'the box moves from the left half to the right half',
        `x = ${start.redX.toFixed(1)} -> ${end.redX.toFixed(1)} of ${start.width}`);
  // 2 m at 5 m from a camera whose view is 2 * 5 * tan(0.4) m high.
  const expected = (2 * start.height) / (2 * CAMERA_DISTANCE * Math.tan(CAMERA_YFOV / 2));
  const moved = end.redX - start.redX;
  check(Math.abs(moved - expected) < 0.15 * expected,
        'it moves by 2 m as the file\'s camera sees it',
        `${moved.toFixed(1)} px, expected ${expected.toFixed(1)} px`);

  // The morph target's weight steps from 0 to 1 at t = 1 s.
  await viewer.seek(0.5);
  const before = await viewer.picture();
  await viewer.seek(1.5);
  const after = await viewer.picture();
  check(before.green > 50 && after.green > 1.6 * before.green,
        'the quad doubles its height from t = 1 s (morph weight, STEP)',
        `${before.green} -> ${after.green} green pixels`);

  // Playing, with the page's own button.
  await viewer.seek(0);
  const stopped = await viewer.picture();
  await page.click('#oce-play');
  await page.waitForTimeout(700);
  const playingTime = await viewer.time();
  check(await viewer.playing(), 'the play button plays');
  check(playingTime > 0.2 && playingTime < DURATION, 'time advances while playing',
        `t = ${playingTime.toFixed(3)} s after 0.7 s`);
  check(await page.textContent('#oce-play') === 'Pause', 'the button then reads Pause');
  const moving = await viewer.picture();
  check(changed(stopped, moving) > 5, 'the picture changes while playing',
        `${changed(stopped, moving)} samples changed`);
  await page.click('#oce-play');
  const pausedAt = await viewer.time();
  await page.waitForTimeout(300);
  check(!(await viewer.playing()) && (await viewer.time()) === pausedAt,
        'the button pauses, and time stands still');

  // Dragging the slider's thumb to three quarters of its track.
  const slider = await page.locator('#oce-slider').boundingBox();
  const y = slider.y + slider.height / 2;
  await page.mouse.click(slider.x + 2, y);
  await page.mouse.move(slider.x + 4, y);
  await page.mouse.down();
  await page.mouse.move(slider.x + 0.75 * slider.width, y, { steps: 8 });
  await page.mouse.up();
  const dragged = await viewer.time();
  check(Math.abs(dragged - 0.75 * DURATION) < 0.1 * DURATION,
        'the time follows the slider', `t = ${dragged.toFixed(3)} s`);
  const shown = await page.textContent('#oce-time');
  check(shown.startsWith(`t = ${dragged.toFixed(3)} s`), 'the time is shown', shown);

  // The plot: x at first; the cursor moves with the time; v can be added.
  await viewer.seek(0);
  const plotStart = await plotPicture();
  check(plotStart.differing > 0.01 * plotStart.width * plotStart.height,
        'the plot is drawn', `${plotStart.differing} pixels`);
  await viewer.seek(1);
  const plotCursor = await plotPicture();
  check(changed(plotStart, plotCursor) > 0, 'the plot\'s cursor moves with the time',
        `${changed(plotStart, plotCursor)} samples changed`);
  const boxes = await page.$$eval('#oce-columns input', (inputs) =>
    inputs.map((i) => `${i.value}:${i.checked}`));
  check(boxes.join(' ') === 'x:true v:false', 'the columns to choose, x chosen',
        boxes.join(' '));
  await page.click('#oce-columns label:has-text("v [m/s]")');
  const plotBoth = await plotPicture();
  check(changed(plotCursor, plotBoth) > 20, 'choosing v changes the plot',
        `${changed(plotCursor, plotBoth)} samples changed`);

  // The orbit camera and back.
  await viewer.seek(DURATION / 2);
  const fileView = await viewer.picture();
  await page.click('#oce-camera');
  const orbitView = await viewer.picture();
  check(await page.evaluate(() => !window.oceViewer.usingFileCamera()) &&
        changed(fileView, orbitView) > 20 && orbitView.red > 100,
        'the camera button switches to the orbit camera, the box in view',
        `${changed(fileView, orbitView)} samples changed, ${orbitView.red} red pixels`);
  await page.click('#oce-camera');
  check(changed(fileView, await viewer.picture()) === 0,
        'and back to the file\'s camera');

  check(errors.length === 0, 'no page or console errors', errors.join('; '));
  check(external.length === 0, 'nothing fetched from elsewhere', external.join(' '));
} finally {
  await browser.close();
}
if (failures > 0) {
  console.error(`${failures} check(s) failed`);
  process.exit(1);
}
console.log('all checks passed');
