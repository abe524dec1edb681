#!/usr/bin/env bash
# Bit-identity of the WebAssembly build (docs/web.md): every request of requests.bash, rendered by
# the WebAssembly module under node (render_frames.mjs, the page's API), gives the PNG that the
# native `rasterkit render` writes for it, byte for byte (a failure otherwise). It also compares
# the linear float colour and depth buffers with the native build's (web_frame_dump: the same API
# compiled natively) and prints how many are identical: they differ below 8 bits where glibc's
# sincosf and musl's sin/cos disagree (docs/web.md, "Bit-identity").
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
count=0 floats=0
float_differ=()
while read -r name scene frame size time parameters; do
  count=$((count + 1))
  if ! native_png "$rk" "$scratch/cli" "$name" "$scene" "$frame" "$size" "$time" "$parameters"; then
    echo "FAIL: $name: rasterkit render failed"
    failures=$((failures + 1))
    continue
  fi
  if ! cmp -s "$scratch/cli/$name.png" "$scratch/wasm/$name.png"; then
    echo "FAIL: $name: $scratch/cli/$name.png and $scratch/wasm/$name.png differ"
    failures=$((failures + 1))
  fi
  if cmp -s "$scratch/native/$name.rgba" "$scratch/wasm/$name.rgba" &&
    cmp -s "$scratch/native/$name.depth" "$scratch/wasm/$name.depth"; then
    floats=$((floats + 1))
  else
    float_differ+=("$name")
  fi
done <"$scratch/requests"
echo "test_wasm_frames: float colour and depth identical in $floats of $count requests; below 8 bits" \
  "(sincosf) in: ${float_differ[*]:-none}"
echo "test_wasm_frames: $count requests, $failures failures"
[ "$failures" -eq 0 ]
