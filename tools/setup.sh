#!/usr/bin/env bash
# Installs the Debian 12 packages rasterkit needs to build, run and test — only those missing.
# `tools/setup.sh web` installs the web page's instead (below). A no-op when everything is
# present. Run as root (or with sudo available).
set -euo pipefail
packages=(
  g++ cmake make ninja-build pkg-config
  libglm-dev libstb-dev libopenimageio-dev openimageio-tools doctest-dev libcli11-dev
  libtinygltf-dev nlohmann-json3-dev libtinyobjloader-dev
  libxxhash-dev                 # the environment cache's keys and checksums (tools/environment_cache.h)
  libjpeg62-turbo-dev           # JPEG textures (libjpeg-turbo, linked statically: scenes/image_files/jpeg_codec.h)
  fonts-dejavu-core
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libglu1-mesa-dev              # the GLU tessellator for concave OBJ faces (loaded on first use: scenes/model/input/polygon_triangulation.h)
  libdraco-dev libmeshoptimizer-dev  # compressed glTF meshes (the module rasterkit_mesh_codecs.so: scenes/model/input/mesh_codecs.h)
  draco gltfpack                # draco_encoder and gltfpack: tests/data/make_compressed.py writes the compressed test files
  clang-14 libclang-rt-14-dev   # libFuzzer and the sanitizer runtimes of the fuzz targets (tests/fuzz)
  hyperfine                     # start-up and write timings (docs/robustness.md)
  parallel                      # tools/render-farm.sh (GNU parallel), and its test
)
# `tools/setup.sh web`: what the web page needs instead (tools/web/build.sh), and its browser test.
web_packages=(
  emscripten                    # the WebAssembly build (Debian's emcc)
  chromium chromium-driver python3-selenium  # the page's test in a headless browser (tests/web)
)
[ "${1:-}" = web ] && packages=("${web_packages[@]}")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
