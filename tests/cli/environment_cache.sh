# The environment cache (tools/environment_cache.h) as the command line uses it: the folder
# from --env-cache, RASTERKIT_CACHE_DIR or XDG_CACHE_HOME (none: no cache); a warm run reads what
# a cold one wrote and draws the same bytes; two runs at once leave one whole file; a truncated
# file is recomputed and replaced; a folder that cannot be written is one warning line.
source "$(dirname "$0")/common.bash"
unset RASTERKIT_CACHE_DIR
export SOURCE_DATE_EPOCH=0  # EXR bytes without the time of writing

M=$MODELS/spheres.glb
E=$SCRATCH/env.hdr
oiiotool --pattern fill:top=0.2,0.3,1:bottom=1,0.8,0.5 256x128 3 -d float -o "$E"
render() {  # render CACHE OUT [ARGS...]
  local cache=$1 frame=$2
  shift 2
  run render --model "$M" --env "$E" --size 64x48 --samples 1 --env-cache "$cache" --out "$frame" "$@"
}
cache_files() { ls -A "$1" 2>/dev/null | tr '\n' ' '; }
has_cache_file() { ls "$1"/env-*.rkenv >/dev/null 2>&1; }

render none "$SCRATCH/uncached.exr"
expect_status 0 "a render without the cache"

C=$SCRATCH/cache
render "$C" "$SCRATCH/cold.exr" --stats
expect_status 0 "a cold cache"
check "a cold run prefilters (its --stats row)" grep -Eq '^  env prefilter +[0-9.]+$' <<<"$err"
check "a cold run leaves one cache file, no temporary (has: $(cache_files "$C"))" \
  grep -Eq '^env-[0-9a-f]{32}\.rkenv $' <<<"$(cache_files "$C")"
render "$C" "$SCRATCH/warm.exr" --stats
expect_status 0 "a warm cache"
check "a warm run reads the cache (its --stats row)" grep -Eq '^  env cached +[0-9.]+$' <<<"$err"
check "a warm run's frame is the cold one's" cmp -s "$SCRATCH/cold.exr" "$SCRATCH/warm.exr"
check "a cold run's frame is an uncached one's" cmp -s "$SCRATCH/cold.exr" "$SCRATCH/uncached.exr"

# ---- the studio (no --env) is cached as well ---------------------------------------------------
S=$SCRATCH/studio-cache
run render --model "$M" --size 64x48 --samples 1 --env-cache none --out "$SCRATCH/studio-uncached.exr"
run render --model "$M" --size 64x48 --samples 1 --env-cache "$S" --out "$SCRATCH/studio-cold.exr" --stats
check "the studio, cold: prefiltered" grep -Eq '^  env prefilter +[0-9.]+$' <<<"$err"
check "the studio, cold: one cache file" has_cache_file "$S"
run render --model "$M" --size 64x48 --samples 1 --env-cache "$S" --out "$SCRATCH/studio-warm.exr" --stats
check "the studio, warm: read from the cache" grep -Eq '^  env cached +[0-9.]+$' <<<"$err"
check "the studio, warm: the uncached frame" cmp -s "$SCRATCH/studio-warm.exr" "$SCRATCH/studio-uncached.exr"
check "the studio, cold: the uncached frame" cmp -s "$SCRATCH/studio-cold.exr" "$SCRATCH/studio-uncached.exr"

# ---- where the cache lives ------------------------------------------------------------------
RASTERKIT_CACHE_DIR=$SCRATCH/from-variable render "" "$SCRATCH/f.exr"
check "RASTERKIT_CACHE_DIR names the folder" has_cache_file "$SCRATCH/from-variable"
XDG_CACHE_HOME=$SCRATCH/xdg render "" "$SCRATCH/f.exr"
check "else \$XDG_CACHE_HOME/rasterkit" has_cache_file "$SCRATCH/xdg/rasterkit"
HOME=$SCRATCH/home XDG_CACHE_HOME= render "" "$SCRATCH/f.exr"
check "else ~/.cache/rasterkit" has_cache_file "$SCRATCH/home/.cache/rasterkit"
XDG_CACHE_HOME=$SCRATCH/xdg-none render none "$SCRATCH/f.exr"
RASTERKIT_CACHE_DIR=none XDG_CACHE_HOME=$SCRATCH/xdg-none render "" "$SCRATCH/f.exr"
expect_no_file "$SCRATCH/xdg-none" "--env-cache none and RASTERKIT_CACHE_DIR=none write no cache"

# ---- two processes at once: one whole file, both frames right -------------------------------
P=$SCRATCH/parallel
for i in 1 2; do
  "$RK" render --model "$M" --env "$E" --size 64x48 --samples 1 --env-cache "$P" --out "$SCRATCH/p$i.exr" \
    2>"$SCRATCH/p$i.err" &
done
wait %1
s1=$?
wait %2
s2=$?
check "two renders at once both succeed ($s1, $s2; $(cat "$SCRATCH"/p?.err))" [ "$s1$s2" = 00 ]
check "two renders at once draw the uncached frame" cmp -s "$SCRATCH/p1.exr" "$SCRATCH/uncached.exr"
check "(the second too)" cmp -s "$SCRATCH/p2.exr" "$SCRATCH/uncached.exr"
check "two renders at once leave one cache file, no temporary (has: $(cache_files "$P"))" \
  grep -Eq '^env-[0-9a-f]{32}\.rkenv $' <<<"$(cache_files "$P")"
check "that file is the cold run's" cmp -s "$P"/env-*.rkenv "$C"/env-*.rkenv

# ---- a truncated file: recomputed, no message, replaced -------------------------------------
f=$(ls "$C"/env-*.rkenv)
cp "$f" "$SCRATCH/good.rkenv"
truncate -s 100 "$f"
render "$C" "$SCRATCH/truncated.exr" --stats
expect_status 0 "a truncated cache file"
check "a truncated cache file is prefiltered again" grep -Eq '^  env prefilter +[0-9.]+$' <<<"$err"
check "a truncated cache file gives no warning ($err)" bash -c '! grep -q warning <<<"$1"' _ "$err"
check "a truncated cache file gives the same frame" cmp -s "$SCRATCH/truncated.exr" "$SCRATCH/uncached.exr"
check "a truncated cache file is replaced" cmp -s "$f" "$SCRATCH/good.rkenv"

# ---- a folder that cannot be written: one warning ---------------------------------------------
: >"$SCRATCH/a-file"
render "$SCRATCH/a-file/cache" "$SCRATCH/warned.exr"
expect_status 0 "an unwritable cache folder"
check "an unwritable cache folder is one warning line ($err)" \
  grep -Eq '^rasterkit: warning: environment cache: .*a-file/cache: Not a directory' <<<"$err"
check "(and only that line)" [ "$(wc -l <<<"$err")" = 1 ]
check "an unwritable cache folder gives the same frame" cmp -s "$SCRATCH/warned.exr" "$SCRATCH/uncached.exr"

run render --help
check "--help names --env-cache" grep -q -- "--env-cache DIR|none" <<<"$out"
finish
