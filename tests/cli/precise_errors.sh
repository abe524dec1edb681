# Messages that name what is wrong, not a later symptom of it: a truncated texture, an orbit
# distance beyond float precision, a tiny but valid coordinate, a flag that applies to EXR only,
# and a memory limit too small for the OpenImageIO module.
source "$(dirname "$0")/common.bash"

M=$MODELS/hierarchy.gltf
O=$SCRATCH/out/frame.png

# ---- a truncated PNG texture: "truncated", not "unknown PNG chunk type" ----------------------
mkdir -p "$SCRATCH/panel"
cp "$MODELS/panel.obj" "$MODELS/panel.mtl" "$SCRATCH/panel/"
size=$(stat -c %s "$MODELS/checker.png")
for cut in 12 20 40; do  # (cut by fewer, only the IEND chunk's CRC is missing: the image is all there)
  head -c $((size - cut)) "$MODELS/checker.png" >"$SCRATCH/panel/checker.png"
  run render --model "$SCRATCH/panel/panel.obj" --size 8x8 --out "$SCRATCH/panel/p.png"
  expect_status 0 "a texture cut by $cut bytes (drawn without it)"
  expect_stderr_has "map_Kd 'checker.png' cannot be used (cannot decode the image: Corrupt PNG (" "a texture cut by $cut bytes"
  checks=$((checks + 1))
  grep -qE "the file ends before its IEND chunk: it is truncated|more than the file holds" <<<"$err" ||
    fail "a texture cut by $cut bytes: the message does not say it is cut short: $err"
done

# ---- orbit distances float cannot hold ---------------------------------------------------------
expect_error 2 "--zoom 1e+30: the eye would be" "a huge --zoom" render --model "$M" --zoom 1e30 --out "$O"
expect_error 2 "too close to render in float precision" "a huge --zoom" render --model "$M" --zoom 1e30 --out "$O"
expect_error 2 "--distance 1e+30: the eye would be 1e+30 from the target, too far to render in float precision" \
  "a huge --distance" render --model "$M" --distance 1e30 --out "$O"
expect_error 2 "--zoom 1e-30: the eye would be" "a tiny --zoom" render --model "$M" --zoom 1e-30 --out "$O"
# Ordinary values still render.
run render --model "$M" --zoom 2 --size 8x8 --out "$SCRATCH/zoom.png"
expect_status 0 "--zoom 2"
run render --model "$M" --distance 40 --size 8x8 --out "$SCRATCH/distance.png"
expect_status 0 "--distance 40"

# ---- a tiny coordinate is a number --------------------------------------------------------------
run render --model "$M" --eye 1e-45,0,0 --size 8x8 --out "$SCRATCH/tiny.png"
expect_status 0 "--eye 1e-45,0,0 (the smallest subnormal float)"
expect_file "$SCRATCH/tiny.png" "--eye 1e-45,0,0"
expect_error 2 "--eye 1e39,0,0: expected three finite numbers" "an --eye beyond float" \
  render --model "$M" --eye 1e39,0,0 --out "$O"
# The other flags that take numbers read them the same way.
run render --model "$M" --background 1e-45,0,0 --size 8x8 --out "$SCRATCH/tiny_background.png"
expect_status 0 "--background 1e-45,0,0 (the smallest subnormal float)"
expect_file "$SCRATCH/tiny_background.png" "--background 1e-45,0,0"
run render --scene shadow --set bias.constant=1e-45 --size 8x8 --out "$SCRATCH/tiny_set.png"
expect_status 0 "--set bias.constant=1e-45 (the smallest subnormal float)"
expect_error 2 "--set bias.constant=1e39: expected NAME=NUMBER" "a --set value beyond float" \
  render --scene shadow --set bias.constant=1e39 --out "$O"

# ---- EXR-only flags with no EXR output: both usage errors --------------------------------------
expect_error 2 "--half applies to .exr output only" "--half with PNG" render --half --out "$O"
expect_error 2 "--exr-compression applies to .exr output only" "--exr-compression with PNG" \
  render --exr-compression piz --out "$O"
run render --exr-compression piz --size 8x8 --out "$SCRATCH/piz.exr" --out "$SCRATCH/piz.png"
expect_status 0 "--exr-compression with an EXR among the outputs"

# ---- a memory limit too small for the OpenImageIO module: said before rendering ---------------
if grep -qaE '__(asan|tsan)_init' "$RK"; then
  echo "note: a sanitized build reserves terabytes of address space: the ulimit -v checks are skipped"
else
  # Before: the frame passed the memory check, then the module's libraries failed to map.
  for limit in 400000 500000; do
    checks=$((checks + 1))
    err=$( (ulimit -v $limit && "$RK" render --size 2048x2048 --out "$SCRATCH/out/big.exr") 2>&1 >/dev/null)
    status=$?
    [ "$status" -eq 1 ] && [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] ||
      fail "ulimit -v $limit: exit status $status, expected 1 and one line ($err)"
    expect_stderr_has "big.exr: writing EXR needs the OpenImageIO module, which maps about 512 MiB of address space, but the memory limit (ulimit -v) leaves" "ulimit -v $limit"
  done
  expect_no_file "$SCRATCH/out/big.exr" "ulimit -v"
fi

finish
