# The flags that decide how a model looks and where its camera is: light (--env, --env-rotation,
# --env-intensity), picture (--tonemap, --exposure, --background), the camera (--up-axis, the orbit
# flags, --fov alone, --print-camera), sequences (--frames lists, --skip-existing, the turntable)
# and the output formats (JPEG, TIFF, HDR, --exr-compression, the EXR camera attributes).
# Pixels are read with oiiotool (openimageio-tools, tools/setup.sh).
source "$(dirname "$0")/common.bash"

M=$MODELS/spheres.glb
L=$SCRATCH/look
mkdir -p "$L"
O=$SCRATCH/out/f.png

# pixel FILE X Y: the 8-bit values of pixel (X, Y) (top-left origin), e.g. "12 40 200 255".
pixel() { oiiotool --dumpdata "$1" | awk -v p="Pixel ($2, $3):" 'index($0, p) { sub(/^.*: /, ""); sub(/ \(.*$/, ""); print }'; }
# brighter A B: the sum of every 8-bit value of PNG A exceeds B's.
total() { oiiotool --dumpdata "$1" | awk -F': ' '/Pixel/ { split($2, v, " "); s += v[1] + v[2] + v[3] } END { print s }'; }
brighter() { [ "$(total "$1")" -gt "$(total "$2")" ]; }

render_ok() {  # render_ok CONTEXT ARGS...
  local context=$1
  shift
  run render --model "$M" --size 48x36 "$@"
  expect_status 0 "$context"
}

# ---- Tone curve and exposure: PNG only; EXR stays linear.
render_ok "default tone curve" --out "$L/neutral.png" --out "$L/neutral.exr"
render_ok "--tonemap none" --tonemap none --out "$L/none.png" --out "$L/none.exr"
render_ok "--tonemap aces" --tonemap aces --out "$L/aces.png"
render_ok "--tonemap agx" --tonemap agx --out "$L/agx.png"
render_ok "--tonemap khronos-neutral" --tonemap khronos-neutral --out "$L/neutral2.png"
check "khronos-neutral is the default for PNG" cmp -s "$L/neutral.png" "$L/neutral2.png"
check "--tonemap none differs from the default" files_differ "$L/none.png" "$L/neutral.png"
check "aces differs from agx" files_differ "$L/aces.png" "$L/agx.png"
# (Pixels compared: OpenImageIO stamps each file with the time it was written.)
check "EXR is linear whatever the tone curve" sh -c "oiiotool --diff '$L/none.exr' '$L/neutral.exr' | grep -q PASS"
render_ok "--exposure 1" --exposure 1 --out "$L/ev1.png"
check "--exposure 1 is brighter than EV 0" brighter "$L/ev1.png" "$L/neutral.png"
expect_error 2 "--tonemap filmic: no such tone curve (none, khronos-neutral, aces, agx)" "bad tone curve" \
  render --model "$M" --tonemap filmic --out "$O"
expect_error 2 "--exposure must be a finite number" "exposure inf" render --model "$M" --exposure inf --out "$O"

# ---- The environment: an HDR file (rasterkit's own .hdr output of the basic scene serves).
run render --scene basic --size 64x32 --out "$L/env.hdr"
expect_status 0 "an .hdr to light with"
expect_file "$L/env.hdr" "an .hdr to light with"
render_ok "--env FILE" --env "$L/env.hdr" --out "$L/env.png"
check "--env lights differently from the studio" files_differ "$L/env.png" "$L/neutral.png"
render_ok "--env-rotation 90" --env "$L/env.hdr" --env-rotation 90 --out "$L/env90.png"
check "--env-rotation turns the light" files_differ "$L/env90.png" "$L/env.png"
render_ok "--env-intensity 0.25" --env-intensity 0.25 --out "$L/dim.png"
check "--env-intensity 0.25 is darker" brighter "$L/neutral.png" "$L/dim.png"
expect_error 1 "no-such.hdr: no such file" "missing environment" \
  render --model "$M" --env "$SCRATCH/no-such.hdr" --out "$O"
printf 'not an image' >"$SCRATCH/junk.hdr"
expect_error 1 "junk.hdr: not a usable environment image" "junk environment" \
  render --model "$M" --env "$SCRATCH/junk.hdr" --out "$O"
expect_error 2 "--env-intensity must be a finite number >= 0" "negative intensity" \
  render --model "$M" --env-intensity -1 --out "$O"
expect_error 2 "light a --model" "env on a scene" render --scene basic --env "$L/env.hdr" --out "$O"

# ---- Background: a colour, or none (PNG RGBA with straight alpha; EXR alpha = coverage).
render_ok "--background 1,0,0" --background 1,0,0 --tonemap none --out "$L/red.png"
check "the corner shows the red background" test "$(pixel "$L/red.png" 0 0)" = "255 0 0"
render_ok "--background none" --background none --out "$L/clear.png" --out "$L/clear.exr"
check "PNG colour type 6 (RGBA)" test "$(od -An -tu1 -j25 -N1 "$L/clear.png" | tr -d ' ')" = 6
check "the corner is transparent" test "$(pixel "$L/clear.png" 0 0)" = "0 0 0 0"
check "the middle (a sphere) is opaque" test "$(pixel "$L/clear.png" 24 18 | awk '{print $4}')" = 255
check "EXR alpha 0 at the corner" test "$(oiiotool --dumpdata "$L/clear.exr" | awk '/Pixel \(0, 0\)/ {print $7 + 0; exit}')" = 0
# The background is display-referred: laid under the frame after the tone curve, so white is
# 255 under the default curve (khronos-neutral made it 240 when the background went through it),
# and the EXR gets the same values, linear.
render_ok "--background 1,1,1" --background 1,1,1 --out "$L/white.png" --out "$L/white.exr"
check "white background: 255 in the PNG" test "$(pixel "$L/white.png" 0 0)" = "255 255 255"
check "white background: 1 in the EXR" test \
  "$(oiiotool --dumpdata "$L/white.exr" | awk '/Pixel \(0, 0\)/ {print $4 + 0, $5 + 0, $6 + 0, $7 + 0; exit}')" = "1 1 1 1"
# Partly covered pixels (4× MSAA edges) blend in display light: white = c·α + 1 − α with c the
# transparent frame's straight colour (oiiotool reads a PNG with alpha premultiplied, hence v/α).
# Largest difference observed 0.011 (8-bit rounding of c at small α); allowed 0.015.
blend_error() {  # blend_error CLEAR.png WHITE.png: largest difference (linear) and partly covered pixels
  paste <(oiiotool --dumpdata "$1" | awk -F': ' '/Pixel/ {split($2, v, " "); print v[1], v[2], v[3], v[4]}') \
        <(oiiotool --dumpdata "$2" | awk -F': ' '/Pixel/ {split($2, v, " "); print v[1], v[2], v[3]}') |
    awk 'function lin(b, x) { x = b / 255; return x <= 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055) ^ 2.4 }
         { a = $4 / 255; if ($4 > 0 && $4 < 255) edge++
           for (k = 1; k <= 3; ++k) { e = lin($(k + 4)) - (a > 0 ? lin($k / a) * a : 0) - (1 - a)
                                      if (e < 0) e = -e; if (e > m) m = e } }
         END { printf "%.4f %d\n", m, edge }'
}
read -r worst edges <<<"$(blend_error "$L/clear.png" "$L/white.png")"
check "partly covered pixels to compare ($edges)" test "$edges" -gt 50
check "edges blend with the background in display light (largest difference $worst)" \
  awk -v e="$worst" 'BEGIN { exit !(e < 0.015) }'
expect_error 2 "JPEG has no alpha" "transparent JPEG" render --model "$M" --background none --out "$SCRATCH/out/f.jpg"
expect_error 2 "--background 2,0,0: expected R,G,B or R,G,B,A" "bad background" \
  render --model "$M" --background 2,0,0 --out "$O"

# ---- Output formats by extension, EXR compression and camera attributes.
render_ok "JPEG, TIFF, HDR" --out "$L/f.jpg" --out "$L/f.tif" --out "$L/f.hdr"
check "JPEG written" sh -c "oiiotool --info '$L/f.jpg' | grep -q 'jpeg'"
check "TIFF written, 4 channels" sh -c "oiiotool --info '$L/f.tif' | grep -q '4 channel'"
check "HDR written" sh -c "oiiotool --info '$L/f.hdr' | grep -q 'hdr'"
render_ok "--exr-compression piz" --exr-compression piz --out "$L/piz.exr"
check "compression piz" sh -c "oiiotool --info -v '$L/piz.exr' | grep -q 'compression: \"piz\"'"
render_ok "--exr-compression none" --exr-compression none --out "$L/raw.exr"
check "compression none" sh -c "oiiotool --info -v '$L/raw.exr' | grep -q 'compression: \"none\"'"
check "worldToCamera attribute" sh -c "oiiotool --info -v '$L/piz.exr' | grep -q 'worldToCamera:'"
check "worldToNDC attribute" sh -c "oiiotool --info -v '$L/piz.exr' | grep -q 'worldToNDC:'"
expect_error 2 "--exr-compression" "bad compression" render --model "$M" --exr-compression lzma --out "$SCRATCH/out/f.exr"

# ---- The camera: --print-camera reproduces the automatic camera; --fov alone zooms.
render_ok "--print-camera" --print-camera --out "$L/auto.png"
expect_stdout_has "--eye " "--print-camera"
printed=$out
# shellcheck disable=SC2086
render_ok "the printed flags" $printed --out "$L/again.png"
check "the printed camera renders the same picture" cmp -s "$L/auto.png" "$L/again.png"
render_ok "--fov 20 --print-camera" --fov 20 --print-camera --out "$L/fov20.png"
check "--fov alone keeps the eye (it zooms)" test "${out%% --fov*}" = "${printed%% --fov*}"
check "--fov 20 shows a different picture" files_differ "$L/fov20.png" "$L/auto.png"
render_ok "--azimuth 90 --elevation 10" --azimuth 90 --elevation 10 --print-camera --out "$L/side.png"
check "--azimuth 90 looks along -X (the eye's z is the target's)" \
  sh -c "echo '$out' | awk '{split(\$2, e, \",\"); split(\$4, t, \",\"); d = e[3] - t[3]; exit !(d < 1e-3 && d > -1e-3)}'"
render_ok "--zoom 2" --zoom 2 --out "$L/zoom.png"
check "--zoom 2 differs" files_differ "$L/zoom.png" "$L/auto.png"
render_ok "--distance 20" --distance 20 --print-camera --out "$L/far.png"
expect_error 2 "--distance and --zoom exclude each other" "distance and zoom" \
  render --model "$M" --distance 3 --zoom 2 --out "$O"
expect_error 2 "--elevation 90: the elevation must be in (-90, 90)" "elevation 90" \
  render --model "$M" --elevation 90 --out "$O"
expect_error 2 "--eye cannot be combined with --azimuth" "eye and azimuth" \
  render --model "$M" --eye 0,0,5 --azimuth 10 --out "$O"
expect_error 2 "--azimuth/--elevation/--distance/--zoom applies to --model" "orbit on a scene" \
  render --scene basic --azimuth 10 --out "$O"
render_ok "--up-axis z" --up-axis z --out "$L/zup.png"
check "--up-axis z turns the model" files_differ "$L/zup.png" "$L/auto.png"
expect_error 2 "--up-axis" "bad up axis" render --model "$M" --up-axis x --out "$O"

# ---- Sequences: frame lists, the turntable, --skip-existing.
S=$L/seq
mkdir -p "$S"
render_ok "--frames 1-5x2" --frames 1-5x2 --out "$S/a_#.png"
check "--frames 1-5x2 writes 1, 3, 5" test "$(ls "$S" | tr '\n' ' ')" = "a_1.png a_3.png a_5.png "
render_ok "--frames 2,4" --frames 2,4 --out "$S/b_#.png"
check "--frames 2,4 writes 2 and 4" test "$(ls "$S" | grep '^b_' | tr '\n' ' ')" = "b_2.png b_4.png "
check "the turntable turns by default" files_differ "$S/a_1.png" "$S/a_3.png"
render_ok "a camera given: no turntable" --azimuth 30 --frames 1-2 --out "$S/c_#.png"
check "with a camera, frames are the same" cmp -s "$S/c_1.png" "$S/c_2.png"
render_ok "--turntable-frames 4" --turntable-frames 4 --frames 0-4 --out "$S/t_#.png"
render_ok "--turntable-speed 2160" --turntable-speed 2160 --frames 1 --out "$S/s_#.png"
check "4 frames a turn at 24 fps is 2160 degrees per second" cmp -s "$S/t_1.png" "$S/s_1.png"
check "frame 2 is half a turn away" files_differ "$S/t_0.png" "$S/t_2.png"
render_ok "--turntable-speed 0" --turntable-speed 0 --frames 1-2 --out "$S/z_#.png"
check "--turntable-speed 0 keeps still" cmp -s "$S/z_1.png" "$S/z_2.png"
render_ok "--turntable-axis 1,0,0" --turntable-axis 1,0,0 --turntable-frames 4 --frames 1 --out "$S/x_#.png"
check "--turntable-axis 1,0,0 turns about x" files_differ "$S/x_1.png" "$S/t_1.png"
expect_error 2 "--turntable-speed and --turntable-frames exclude each other" "speed and frames" \
  render --model "$M" --turntable-speed 10 --turntable-frames 4 --frames 1-2 --out "$SCRATCH/out/f_#.png"
printf 'kept' >"$S/a_3.png"
render_ok "--skip-existing" --frames 1-7x2 --skip-existing --out "$S/a_#.png"
check "--skip-existing leaves an existing frame alone" test "$(cat "$S/a_3.png")" = kept
expect_file "$S/a_7.png" "--skip-existing renders the missing frame"
# A frame is complete only with all of its files: a missing AOV file renders the frame again.
render_ok "frames with AOV files" --frames 1-3 --aov depth,normal --out "$S/v_#.png"
rm "$S/v_2.depth.png"
printf 'kept' >"$S/v_1.png"
printf 'kept' >"$S/v_3.png"
render_ok "--skip-existing with AOVs" --frames 1-3 --aov depth,normal --skip-existing --out "$S/v_#.png"
check "--skip-existing keeps a frame whose AOV files all exist" test "$(cat "$S/v_1.png")" = kept
expect_file "$S/v_2.depth.png" "--skip-existing renders a frame whose AOV file is missing"
check "the frame rendered again replaces its main image" test "$(head -c 4 "$S/v_2.png" | od -An -c | tr -d ' ')" = '211PNG'
# With --aov all the files are learnt from the first frame written.
render_ok "frames with every AOV" --frames 1-3 --aov all --out "$S/w_#.png"
rm "$S/w_3.albedo.png"
printf 'kept' >"$S/w_2.png"
render_ok "--skip-existing with --aov all" --frames 1-3 --aov all --skip-existing --out "$S/w_#.png"
expect_file "$S/w_3.albedo.png" "--skip-existing --aov all renders the frame whose albedo file is missing"
check "--skip-existing --aov all keeps a complete frame after the first" test "$(cat "$S/w_2.png")" = kept

finish
