#!/usr/bin/env bash
# The whole test: installs what is missing, then
#   1. builds everything (Release, every compiler warning an error: RASTERKIT_WERROR) and runs the
#      whole suite through CTest (unit tests per stage, the OpenGL-oracle tests on Mesa llvmpipe,
#      the command-line tests);
#   2. the whole suite again in an AddressSanitizer + UndefinedBehaviorSanitizer build
#      (every report stops the test: halt_on_error, -fno-sanitize-recover), compiled by clang-14
#      with the fuzzers' coverage instrumentation, so that one tree serves parts 2 and 4;
#   3. the multi-threaded render tests in a ThreadSanitizer build (clang-14 too, when installed);
#   4. every committed fuzz input once, then each fuzz target for FUZZ_SECONDS (default 20) on
#      its corpus, so that every crash found once stays a regression test (in part 2's tree);
#   5. `web`: the WebAssembly build's frames against the native ones and the page in headless
#      Chromium (tests/web/; installs emscripten and Chromium: tools/setup.sh web; docs/web.md).
# Without clang-14 (tools/setup.sh installs it) part 2 is built by g++ and part 4 is skipped.
# Mesa's own sanitizer reports are suppressed by tests/sanitizers/*.supp, nothing of rasterkit's.
# Parts can be chosen: tools/test.sh release asan tsan fuzz web (default: all). Each part prints
# its time. ccache is used when installed.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
parts=("$@")
[ ${#parts[@]} -gt 0 ] || parts=(release asan tsan fuzz web)
jobs=$(nproc)
if command -v ccache >/dev/null; then export CMAKE_CXX_COMPILER_LAUNCHER=ccache; fi
supp=$PWD/tests/sanitizers
# The tests that render with several threads (frames must not depend on the thread count).
threaded_tests=(test_coverage test_model_render test_fireplace)
# Whole-frame bit-identity tests, run in the Release part only: every scene and frame rendered
# twice (the wide lanes against the reference; the traced instantiation against the normal one).
# Their code runs under the sanitizers through the command-line tests, which render every scene
# (cli_commands, cli_samples) and explain pixels (cli_explain), at a fraction of their cost.
release_only='^(test_lane_paths|test_explain)$'

# Ninja when it is installed (tools/setup.sh installs it): it keeps both cores busy across
# targets (a target's objects do not wait for the libraries it links, as with Makefiles). A tree
# configured before keeps its generator.
configure() {  # configure DIR CMAKE_ARGS...
  local dir=$1 generator=()
  shift
  if [ ! -f "$dir/CMakeCache.txt" ] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
  cmake "${generator[@]}" -S . -B "$dir" "$@" >/dev/null
}

cpu_file=$(mktemp)
trap 'rm -f "$cpu_file"' EXIT
cpu_seconds() {  # sets cpu to the user + sys CPU seconds of this shell's finished child processes
  times >"$cpu_file"  # in this shell: a subshell would count only its own children
  cpu=$(tail -1 "$cpu_file" | awk '{ t = 0; for (i = 1; i <= 2; ++i) { split($i, a, "m"); t += a[1] * 60 + a[2] }
                                     printf "%d", t }')
}

timed() {  # timed NAME COMMAND...: runs, then prints how long it took (wall, and CPU of all its processes)
  local name=$1 start=$SECONDS start_cpu
  cpu_seconds
  start_cpu=$cpu
  shift
  "$@"
  cpu_seconds
  echo "test.sh: $name took $((SECONDS - start)) s (CPU $((cpu - start_cpu)) s user+sys," \
    "load average $(cut -d' ' -f1-3 /proc/loadavg))"
}

release() {
  tools/build.sh -DRASTERKIT_WERROR=ON  # a new warning fails CI
  ctest --test-dir build --output-on-failure -j"$jobs"
}

# The ASan + UBSan tree. With clang-14 it is also the fuzzers' tree (-DRASTERKIT_FUZZ=ON adds
# libFuzzer's coverage instrumentation, fuzzer-no-link, to every object; the test executables
# link without libFuzzer): one build instead of two, which is most of what the fuzz part cost.
have_clang() { command -v clang++-14 >/dev/null; }
configure_asan() {
  # -O1: the sanitizers' recommended level; the frames are not compared here, the checks are.
  # -g1 and no NDEBUG: assertions are checked, and it compiles faster than -O2 -g.
  local args=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1" -DRASTERKIT_SANITIZE=address,undefined)
  if have_clang; then
    CC=clang-14 CXX=clang++-14 configure build-asan "${args[@]}" -DRASTERKIT_FUZZ=ON
  else
    configure build-asan "${args[@]}"
  fi
}

asan() {
  configure_asan
  cmake --build build-asan -j"$jobs"
  ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0 \
    LSAN_OPTIONS=suppressions=$supp/lsan.supp:print_suppressions=0 \
    UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -E "$release_only"
}

tsan() {
  # clang-14 when installed, as the ASan tree: it builds this tree faster than g++ (a fresh clone:
  # 131 s wall, 238 CPU s, against 144 s, 281 CPU s).
  local args=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1" -DRASTERKIT_SANITIZE=thread)
  if have_clang; then
    CC=clang-14 CXX=clang++-14 configure build-tsan "${args[@]}"
  else
    configure build-tsan "${args[@]}"
  fi
  cmake --build build-tsan -j"$jobs" --target "${threaded_tests[@]}"
  local regex
  regex="^($(IFS='|'; echo "${threaded_tests[*]}"))\$"
  TSAN_OPTIONS="halt_on_error=1:suppressions=$supp/tsan.supp" \
    ctest --test-dir build-tsan --output-on-failure -j"$jobs" -R "$regex"
}

web() {
  tools/setup.sh web
  tools/build.sh -DRASTERKIT_WERROR=ON
  ctest --test-dir build --output-on-failure -R '^web_'
}

fuzz() {
  if ! have_clang; then
    echo "test.sh: clang++-14 is not installed: the fuzz regression pass is skipped"
    return 0
  fi
  configure_asan
  cmake --build build-asan -j"$jobs" --target fuzz_all  # nothing to do after the asan part
  rm -rf build-asan/fuzz-ci
  # The regression pass: every committed input (seeds, and each crash found before) once; any
  # crash fails the run, so a crash found once stays a test.
  local t
  for t in gltf obj image raster cli env env_cache; do
    if ! build-asan/fuzz/fuzz_$t -runs=0 -timeout=20 -rss_limit_mb=2560 tests/fuzz/corpus/$t \
      >"build-asan/replay_$t.log" 2>&1; then
      tail -40 "build-asan/replay_$t.log"
      echo "test.sh: fuzz_$t fails on its committed corpus (build-asan/replay_$t.log)"
      return 1
    fi
  done
  # Exploration from that corpus for FUZZ_SECONDS each. A crash found here is new (no committed
  # input shows it): printed with its input's path; under CI it is reported without failing the
  # run, since a random find is not a regression of this change (commit the input and fix it).
  if ! JOBS=$jobs tests/fuzz/run.sh build-asan/fuzz "${FUZZ_SECONDS:-20}" build-asan/fuzz-ci; then
    [ "${CI:-}" = true ] || return 1
    echo "test.sh: the fuzzers found NEW crashing inputs (above, in build-asan/fuzz-ci/crashes): not a regression;" \
      "add each to tests/fuzz/corpus and fix it"
  fi
}

total=$SECONDS
for part in "${parts[@]}"; do
  case $part in
    release | asan | tsan | fuzz | web) timed "$part" "$part" ;;
    *) echo "test.sh: unknown part '$part' (parts: release asan tsan fuzz web)" >&2; exit 2 ;;
  esac
done
cpu_seconds
echo "test.sh: all parts took $((SECONDS - total)) s (CPU $cpu s user+sys)"
