#!/usr/bin/env bash
# Installs what is missing, configures and builds rasterkit (Release) into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
# Ninja when installed (both cores busy across targets); an existing build/ keeps its generator.
generator=()
if [ ! -f build/CMakeCache.txt ] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
cmake "${generator[@]}" -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
