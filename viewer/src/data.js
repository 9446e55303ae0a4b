// The data writeHtmlViewer embeds in the page: the glTF document, the time
// series (TimeSeries::writeJsonLines's format) and the viewer's options.

function embeddedText(id) {
  const element = document.getElementById(id);
  if (!element) throw new Error(`the page has no #${id} element`);
  return element.textContent;
}

/// The glTF document's JSON text, as GLTFLoader.parse takes it.
export function readGltf() {
  const text = embeddedText('oce-gltf').trim();
  if (!text) throw new Error('the page holds no glTF scene');
  return text;
}

/// { plotColumns: [names] }.
export function readOptions() {
  const text = embeddedText('oce-options').trim();
  return text ? JSON.parse(text) : {};
}

/// The series as columns of numbers: { columns: [{ name, unit, values }],
/// times }, with null (a value that was not finite) read as NaN; null when
/// the page holds no series. The first line lists the columns, t first.
export function readSeries() {
  const lines = embeddedText('oce-series')
    .split('\n')
    .filter((line) => line.trim() !== '');
  if (lines.length === 0) return null;
  const header = JSON.parse(lines[0]);
  if (!Array.isArray(header.columns) || header.columns[0]?.name !== 't')
    throw new Error('the series does not start with its columns, t first');
  const records = lines.slice(1).map((line) => JSON.parse(line));
  const number = (v) => (v === null || v === undefined ? NaN : v);
  return {
    times: Float64Array.from(records, (r) => number(r.t)),
    columns: header.columns.slice(1).map(({ name, unit }) => ({
      name,
      unit,
      values: Float64Array.from(records, (r) => number(r[name])),
    })),
  };
}
