#!/usr/bin/env bash
# Installs what is missing, configures and builds rasterkit (Release) into build/.
# Extra arguments go to cmake's configure step, e.g. tools/build.sh -DRASTERKIT_WERROR=ON;
# without them a warning is not an error (RASTERKIT_WERROR=OFF, also in a tree configured before).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
# Ninja when installed (both cores busy across targets); an existing build/ keeps its generator.
generator=()
if [ ! -f build/CMakeCache.txt ] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
cmake "${generator[@]}" -S . -B build -DCMAKE_BUILD_TYPE=Release -DRASTERKIT_WERROR=OFF "$@" >/dev/null
cmake --build build -j"$(nproc)"
