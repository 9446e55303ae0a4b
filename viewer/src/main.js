// The viewer's entry point: reads what the page embeds, builds the player
// and the plot, wires the controls to them and runs the clock. Tests drive
// it through window.oceViewer (see README.md).
import { readGltf, readOptions, readSeries } from './data.js';
import { Player, parseGltf } from './player.js';
import { Plot, columnLabel } from './plot.js';

const byId = (id) => document.getElementById(id);

const viewer = {
  ready: false,
  error: null,
  duration: 0,
  time: () => 0,
  play() {},
  pause() {},
  seek() {},
  playing: () => false,
};
window.oceViewer = viewer;

/// Shows \p error on the page and on oceViewer.error (the first one wins:
/// later ones are usually its consequences).
function report(error) {
  const message = error instanceof Error ? error.message : String(error);
  if (viewer.error !== null) return;
  viewer.error = message;
  const box = byId('oce-error');
  box.textContent = `The viewer could not show this run:\n${message}`;
  box.style.display = 'block';
}
window.addEventListener('error', (e) => report(e.error ?? e.message));
window.addEventListener('unhandledrejection', (e) => report(e.reason));

/// The checkboxes choosing the plotted columns.
function buildColumnChooser(series, plot) {
  const list = byId('oce-columns');
  for (const column of series.columns) {
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.value = column.name;
    box.checked = plot.chosen.has(column.name);
    box.addEventListener('change', () =>
      plot.setChosen(column.name, box.checked),
    );
    const label = document.createElement('label');
    label.append(box, ` ${columnLabel(column)}`);
    list.append(label);
  }
}

function buildPlot(series, options) {
  const panel = byId('oce-plot-panel');
  if (!series || series.columns.length === 0) {
    panel.textContent = 'This run has no recorded series to plot.';
    return null;
  }
  const names = new Set(series.columns.map((c) => c.name));
  let chosen = (options.plotColumns ?? []).filter((n) => names.has(n));
  if (chosen.length === 0) chosen = [series.columns[0].name];
  const plot = new Plot(byId('oce-plot'), series, chosen);
  buildColumnChooser(series, plot);
  plot.redraw();
  return plot;
}

async function start() {
  const options = readOptions();
  const series = readSeries();
  const player = new Player(byId('oce-scene'), await parseGltf(readGltf()));
  const plot = buildPlot(series, options);

  const playButton = byId('oce-play');
  const slider = byId('oce-slider');
  const loop = byId('oce-loop');
  const cameraButton = byId('oce-camera');
  const timeText = byId('oce-time');
  const duration = player.duration;
  let playing = false;
  let lastFrame = 0;

  function show(t) {
    player.setTime(t);
    player.render();
    slider.value = String(player.time);
    const [now, end] = [player.time, duration].map((t) => t.toFixed(3));
    timeText.textContent = `t = ${now} s / ${end} s`;
    plot?.setTime(player.time);
  }

  function tick(now) {
    if (!playing) return;
    let t = player.time + (now - lastFrame) / 1000;
    lastFrame = now;
    if (t >= duration) {
      if (loop.checked && duration > 0) {
        t %= duration;
      } else {
        t = duration;
        pause();
      }
    }
    show(t);
    if (playing) requestAnimationFrame(tick);
  }

  function play() {
    if (playing || duration <= 0) return;
    // At the end with no loop, playing again starts over.
    if (player.time >= duration) show(0);
    playing = true;
    playButton.textContent = 'Pause';
    lastFrame = performance.now();
    requestAnimationFrame(tick);
  }

  function pause() {
    playing = false;
    playButton.textContent = 'Play';
  }

  playButton.addEventListener('click', () => (playing ? pause() : play()));
  slider.max = String(duration);
  slider.step = String(duration / 1000 || 'any');
  slider.addEventListener('input', () => show(Number(slider.value)));
  if (player.hasFileCamera) {
    cameraButton.addEventListener('click', () => {
      player.toggleCamera();
      cameraButton.textContent = player.useFileCamera
        ? 'Orbit camera'
        : 'Scene camera';
    });
    cameraButton.disabled = false;
  } else {
    cameraButton.textContent = 'Orbit camera (the file has none)';
  }
  playButton.disabled = slider.disabled = duration <= 0;
  show(0);

  Object.assign(viewer, {
    duration,
    time: () => player.time,
    play,
    pause,
    seek: (t) => show(t),
    playing: () => playing,
    usingFileCamera: () => player.useFileCamera,
    ready: true,
  });
}

start().catch(report);
