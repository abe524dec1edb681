#!/usr/bin/env bash
# Bit-identity of the WebAssembly build (docs/web.md): every request of requests.bash, rendered by
# the WebAssembly module under node (render_frames.mjs, the page's API), gives
#   - the PNG that the native `rasterkit render` writes for it, byte for byte, and
#   - the native build's linear float colour and depth buffer (web_frame_dump: the same API
#     compiled natively), byte for byte.
#   test_wasm_frames.sh RASTERKIT WEB_FRAME_DUMP SCRATCH      (CTest: web_wasm_frames)
# Builds the single-threaded module first (tools/web/build.sh, ccache). Exit 77 (skipped) when
# emscripten is not installed.
set -uo pipefail
rk=$1 dump=$2 scratch=$3
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
if ! command -v emcc >/dev/null || ! command -v node >/dev/null; then
  echo "test_wasm_frames: SKIPPED: emscripten (emcc) or node is not installed (tools/setup.sh web installs them)"
  exit 77
fi
source "$here/requests.bash"
rm -rf "$scratch"
mkdir -p "$scratch/native" "$scratch/wasm" "$scratch/site"
start=$SECONDS
RASTERKIT_WEB_VARIANTS=st "$root/tools/web/build.sh" "$scratch/site" >"$scratch/build.log" 2>&1 || {
  tail -30 "$scratch/build.log"
  echo "FAIL: the WebAssembly build failed ($scratch/build.log)"
  exit 1
}
echo "test_wasm_frames: WebAssembly build $((SECONDS - start)) s"
frame_requests "$rk" 160x120 >"$scratch/requests"
failures=0
start=$SECONDS
node --no-experimental-fetch "$here/render_frames.mjs" "$scratch/site/st" "$scratch/wasm" <"$scratch/requests" \
  >"$scratch/wasm.log" || { cat "$scratch/wasm.log"; echo "FAIL: render_frames.mjs"; failures=$((failures + 1)); }
echo "test_wasm_frames: wasm frames $((SECONDS - start)) s"
"$dump" "$scratch/native" <"$scratch/requests" >"$scratch/native.log" || {
  echo "FAIL: web_frame_dump"
  failures=$((failures + 1))
}
mkdir -p "$scratch/cli"
count=0
while read -r name scene frame size time parameters; do
  count=$((count + 1))
  if ! native_png "$rk" "$scratch/cli" "$name" "$scene" "$frame" "$size" "$time" "$parameters"; then
    echo "FAIL: $name: rasterkit render failed"
    failures=$((failures + 1))
    continue
  fi
  for f in "cli/$name.png:wasm/$name.png" "native/$name.rgba:wasm/$name.rgba" "native/$name.depth:wasm/$name.depth"; do
    if ! cmp -s "$scratch/${f%%:*}" "$scratch/${f##*:}"; then
      echo "FAIL: $name: $scratch/${f%%:*} and $scratch/${f##*:} differ"
      failures=$((failures + 1))
    fi
  done
done <"$scratch/requests"
echo "test_wasm_frames: $count requests, $failures failures"
[ "$failures" -eq 0 ]
