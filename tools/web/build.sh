#!/usr/bin/env bash
# Builds the web page (docs/web.md) into a folder that any static web host can serve:
#   tools/web/build.sh [OUT]            (default OUT: build-web/site)
# OUT/index.html and its scripts, OUT/st/ the single-threaded module, OUT/mt/ the pthreads one
# (used where the page is cross-origin isolated: tools/web/serve.sh sends the headers).
# RASTERKIT_WEB_VARIANTS=st builds only the single-threaded module. Installs Debian's emscripten
# when missing (tools/setup.sh web). ccache is used when installed.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
out=${1:-build-web/site}
tools/setup.sh web
# Debian's emcc finds its JavaScript modules (acorn, terser, ...) only through NODE_PATH.
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
generator=()
if command -v ninja >/dev/null; then generator=(-G Ninja); fi
for variant in ${RASTERKIT_WEB_VARIANTS:-st mt}; do
  dir=build-web/$variant
  threads=OFF
  [ "$variant" = mt ] && threads=ON
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    emcmake cmake "${generator[@]}" -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DRASTERKIT_WEB_THREADS=$threads \
      "${launcher[@]}" >/dev/null
  fi
  cmake --build "$dir" -j"$(nproc)" --target rasterkit_web
  mkdir -p "$out/$variant"
  cp "$dir"/rasterkit.js "$dir"/rasterkit.wasm "$out/$variant/"
  if [ -f "$dir/rasterkit.worker.js" ]; then cp "$dir/rasterkit.worker.js" "$out/$variant/"; fi
done
cp "$root"/tools/web/page/* "$out/"
echo "build.sh: the page is in $out (serve it with tools/web/serve.sh $out)"
