// Renders a list of frames with the WebAssembly module under node, through the page's API
// (tools/web/web_api.h), and writes each as NAME.png (the PNG `rasterkit render` writes),
// NAME.rgba (the linear float colour) and NAME.depth (the depth buffer), floats little-endian,
// rows bottom first. frame_dump.cpp writes the same files natively.
//   node --no-experimental-fetch render_frames.mjs MODULE_DIR OUT_DIR < requests
// One request a line: NAME SCENE FRAME WIDTHxHEIGHT [TIME [PARAMETERS]], PARAMETERS as
// name=value,name=value. Prints each frame's milliseconds.
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';

const [moduleDir, outDir] = process.argv.slice(2);
const require = createRequire(import.meta.url);
const createRasterkit = require(path.resolve(moduleDir, 'rasterkit.js'));
const rk = await createRasterkit();
const call = (name, ret, types, args) => rk.ccall(name, ret, types, args);

let failed = 0;
for (const line of fs.readFileSync(0, 'utf8').split('\n')) {
  const f = line.trim().split(/\s+/);
  if (f.length < 4) continue;
  const [name, scene, frame, size, time = '0', parameters = ''] = f;
  const [w, h] = size.split('x').map(Number);
  if (call('rk_render', 'number', ['string', 'string', 'string', 'number', 'number', 'number', 'string', 'number'],
           [scene, frame, '', w, h, Number(time), parameters, 1]) !== 0) {
    console.error(`render_frames: ${name}: ${call('rk_error', 'string', [], [])}`);
    failed = 1;
    continue;
  }
  const bytes = (ptr, n) => Buffer.from(rk.HEAPU8.buffer, ptr, n);
  const color = call('rk_color', 'number', [], []), depth = call('rk_depth', 'number', [], []);
  const png = call('rk_png', 'number', [], []), pngSize = call('rk_png_size', 'number', [], []);
  fs.writeFileSync(path.join(outDir, `${name}.rgba`), bytes(color, w * h * 16));
  fs.writeFileSync(path.join(outDir, `${name}.depth`), depth ? bytes(depth, w * h * 4) : Buffer.alloc(0));
  fs.writeFileSync(path.join(outDir, `${name}.png`), bytes(png, pngSize));
  console.log(`${name} ${call('rk_frame_ms', 'number', [], []).toFixed(1)} ms`);
}
process.exit(failed);
