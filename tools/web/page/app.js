// The page: loads the WebAssembly module (st/: single-threaded; mt/: pthreads, used when the
// page is cross-origin isolated, as tools/web/serve.sh serves it), lists the scenes, frames and
// parameters the module reports (tools/web/web_api.h), and renders on every change. The controls
// set the same parameters as `rasterkit render --set NAME=VALUE` (scenes/scene_parameters.h).
'use strict';

const page = {
  ready: false,        // the module is loaded and the first frame is drawn
  rendering: false,
  frames: 0,           // frames drawn
  lastError: '',
  firstFrameMs: null,  // from the navigation's start to the first frame on the canvas
  threads: 1,
};
window.rkPage = page;  // for the browser test (tests/web/test_web_page.py)

const $ = (id) => document.getElementById(id);
const sceneOrder = ['shadow', 'fireplace', 'landscape', 'raster-stages', 'basic'];
let rk = null, catalog = [], values = {}, pending = false;

function variant() {
  return self.crossOriginIsolated && typeof SharedArrayBuffer !== 'undefined' ? 'mt' : 'st';
}

function loadScript(src) {
  return new Promise((resolve, reject) => {
    const s = document.createElement('script');
    s.src = src;
    s.onload = resolve;
    s.onerror = () => reject(new Error('cannot load ' + src));
    document.head.appendChild(s);
  });
}

async function start() {
  const dir = variant() + '/';
  await loadScript(dir + 'rasterkit.js');
  // Absolute: the pthreads' workers resolve it from their own folder.
  const script = new URL(dir + 'rasterkit.js', location.href).href;
  rk = await createRasterkit({ locateFile: (f) => dir + f, mainScriptUrlOrBlob: script });
  page.threads = dir === 'mt/' ? Math.min(navigator.hardwareConcurrency || 1, 4) : 1;
  catalog = JSON.parse(rk.ccall('rk_catalog', 'string', [], []));
  catalog.sort((a, b) => sceneOrder.indexOf(a.name) - sceneOrder.indexOf(b.name));
  for (const s of catalog) $('scene').add(new Option(s.name, s.name));
  const query = new URLSearchParams(location.search);
  if (query.get('scene')) $('scene').value = query.get('scene');
  if (query.get('size')) {
    if (![...$('size').options].some((o) => o.value === query.get('size'))) $('size').add(new Option(query.get('size')));
    $('size').value = query.get('size');
  }
  if (query.get('time')) { $('time').value = query.get('time'); $('timeValue').value = query.get('time'); }
  fillFrames(query.get('frame'));
  if (query.get('camera')) $('camera').value = query.get('camera');
  // set=name=value,name=value: the controls start there (as --set on the command line).
  for (const item of (query.get('set') || '').split(',').filter(Boolean)) {
    const [k, v] = item.split('=');
    const input = $('param-' + k);
    if (input) { input.value = v; values[k] = Number(v); }
  }
  $('scene').onchange = () => { fillFrames(); schedule(); };
  $('frameName').onchange = () => { fillParameters(); schedule(); };
  $('camera').onchange = schedule;
  $('size').onchange = schedule;
  $('time').oninput = () => { $('timeValue').value = $('time').value; schedule(); };
  $('reset').onclick = () => { fillParameters(); schedule(); };
  setupOrbit();
  $('status').textContent = `module ${dir} loaded (${page.threads === 1 ? 'single-threaded' : page.threads + ' threads'})`;
  render();
}

function scene() { return catalog.find((s) => s.name === $('scene').value); }
function frame() { return scene().frames.find((f) => f.name === $('frameName').value); }

function fillFrames(name) {
  const sel = $('frameName');
  sel.length = 0;
  for (const f of scene().frames) sel.add(new Option(f.name, f.name));
  if (name && scene().frames.some((f) => f.name === name)) sel.value = name;
  $('timeRow').hidden = scene().name === 'raster-stages';
  const cams = $('camera');
  cams.length = 0;
  cams.add(new Option("the frame's own", ''));
  for (const c of scene().cameras) cams.add(new Option(c.name, c.name));
  fillParameters();
}

// One control per parameter of the frame, starting at the frame's own value. Only values the
// user changed are sent, so an untouched frame is exactly the named one.
function fillParameters() {
  values = {};
  const box = $('parameters');
  box.textContent = '';
  $('frameDescription').textContent = frame().description;
  for (const p of frame().parameters) {
    const label = document.createElement('label');
    label.title = p.description;
    const name = document.createElement('span');
    name.textContent = p.name;
    let input, shown = document.createElement('output');
    if (p.choices.length) {
      input = document.createElement('select');
      p.choices.forEach((c, i) => input.add(new Option(c, String(i))));
      input.value = String(p.value);
    } else {
      input = document.createElement('input');
      input.type = 'range';
      input.min = p.min;
      input.max = p.max;
      input.step = p.step > 0 ? p.step : (p.max - p.min) / 1000;
      input.value = p.value;
      shown.value = +p.value.toPrecision(6);  // the float's value, without its binary tail
    }
    input.id = 'param-' + p.name;
    input.dataset.parameter = p.name;
    input.addEventListener('input', () => {
      values[p.name] = Number(input.value);
      shown.value = p.choices.length ? '' : input.value;
      schedule();
    });
    label.append(name, input, shown);
    const about = document.createElement('p');
    about.className = 'description';
    about.textContent = p.description;
    box.append(label, about);
  }
}

function parameterText() {
  return Object.entries(values).map(([k, v]) => `${k}=${v}`).join(',');
}

// Renders at most once per animation frame, however fast the controls move.
function schedule() {
  if (pending) return;
  pending = true;
  requestAnimationFrame(() => { pending = false; render(); });
}

function render() {
  const [w0, h0] = $('size').value.split('x').map(Number), time = Number($('time').value);
  const s = scene().name, f = frame().name, params = parameterText();
  page.rendering = true;
  const camera = $('camera').value;
  const failed = rk.ccall('rk_render', 'number',
                          ['string', 'string', 'string', 'number', 'number', 'number', 'string', 'number'],
                          [s, f, camera, w0, h0, time, params, page.threads]);
  page.rendering = false;
  if (failed) {
    page.lastError = rk.ccall('rk_error', 'string', [], []);
    $('status').textContent = page.lastError;
    $('status').className = 'error';
    return;
  }
  $('status').className = '';
  const w = rk.ccall('rk_width', 'number', [], []), h = rk.ccall('rk_height', 'number', [], []);
  const ptr = rk.ccall('rk_pixels', 'number', [], []);
  const canvas = $('frame');
  canvas.width = w;
  canvas.height = h;
  const bytes = new Uint8ClampedArray(w * h * 4);  // a copy: ImageData takes no shared memory (mt/)
  bytes.set(rk.HEAPU8.subarray(ptr, ptr + w * h * 4));
  const image = new ImageData(bytes, w, h);
  canvas.getContext('2d').putImageData(image, 0, 0);
  const ms = rk.ccall('rk_frame_ms', 'number', [], []);
  page.frames += 1;
  page.lastFrameMs = ms;
  if (page.firstFrameMs === null) page.firstFrameMs = performance.now();
  $('timing').textContent = `frame ${ms.toFixed(1)} ms (${(1000 / ms).toFixed(1)} fps) at ${w}×${h}` +
    `, ${page.threads === 1 ? 'single-threaded' : page.threads + ' threads'}; first frame ${page.firstFrameMs.toFixed(0)} ms after opening`;
  const set = Object.entries(values).map(([k, v]) => ` --set ${k}=${v}`).join('');
  $('command').textContent = `rasterkit render --scene ${s} --frame ${f}` + (camera ? ` --camera ${camera}` : '') +
    ` --size ${w}x${h}` +
    (time ? ` --time ${time}` : '') + set + ' --out frame.png';
  page.ready = true;
}

// The camera: drag to orbit (camera.yaw, camera.pitch), wheel for camera.distance — the same
// parameters as the sliders, so a dragged view is a command line too.
function setupOrbit() {
  const canvas = $('frame');
  let drag = null;
  const nudge = (name, delta, lo, hi) => {
    const input = $('param-' + name);
    if (!input) return false;
    input.value = Math.min(hi, Math.max(lo, Number(input.value) + delta));
    input.dispatchEvent(new Event('input'));
    return true;
  };
  canvas.addEventListener('pointerdown', (e) => { drag = { x: e.clientX, y: e.clientY, moved: false }; });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    if (Math.abs(dx) + Math.abs(dy) < 2) return;
    drag.moved = true;
    drag.x = e.clientX;
    drag.y = e.clientY;
    nudge('camera.yaw', -dx * 0.5, -180, 180);
    nudge('camera.pitch', dy * 0.3, -80, 80);
  });
  canvas.addEventListener('pointerup', (e) => {
    if (drag && !drag.moved) explainPixel(e);
    drag = null;
  });
  canvas.addEventListener('wheel', (e) => {
    if (nudge('camera.distance', e.deltaY > 0 ? 0.05 : -0.05, 0.25, 4)) e.preventDefault();
  }, { passive: false });
}

// HOOK (click-to-explain): a click on a pixel is meant to show its history — every fragment that
// reached it, its tests and blends — from `rasterkit explain --json` (the pixel-history command,
// not yet in the module). Until then it shows the pixel's position and value. To connect it:
// export an rk_explain(x, y) from tools/web/web_api.h returning that JSON, call it here and
// render the list next to the canvas.
function explainPixel(e) {
  const canvas = $('frame'), r = canvas.getBoundingClientRect();
  const x = Math.floor((e.clientX - r.left) * canvas.width / r.width);
  const y = Math.floor((e.clientY - r.top) * canvas.height / r.height);
  const [R, G, B] = canvas.getContext('2d').getImageData(x, y, 1, 1).data;
  // rasterkit's pixel (x, y) counts rows from the bottom (GL window coordinates).
  $('pixel').textContent = `pixel (${x}, ${canvas.height - 1 - y}) from the bottom left: sRGB ${R} ${G} ${B}`;
}

start().catch((e) => {
  page.lastError = String(e);
  $('status').textContent = String(e);
  $('status').className = 'error';
});
