# --samples: multisample anti-aliasing of model renders (default 4) and of the built-in scenes'
# camera passes (default 1: their figures); bad counts and frames that are single-sample passes
# are a one-line usage error (exit 2). Pixels are read with oiiotool.
source "$(dirname "$0")/common.bash"

M=$MODELS/spheres.glb
S=$SCRATCH/samples
mkdir -p "$S"
O=$SCRATCH/out/f.png

# edge_alphas EXR: the number of pixels whose alpha lies strictly between 0 and 1.
edge_alphas() { oiiotool --dumpdata "$1" | awk -F': ' '/Pixel/ { split($2, v, " "); if (v[4] > 0 && v[4] < 1) n++ } END { print n + 0 }'; }
# alpha_values EXR: the distinct alpha values, sorted, space-separated.
alpha_values() { oiiotool --dumpdata "$1" | awk -F': ' '/Pixel/ { split($2, v, " "); print v[4] + 0 }' | sort -u -n | tr '\n' ' '; }

for n in 1 2 4 8; do
  run render --model "$M" --size 40x30 --background none --samples "$n" --out "$S/s$n.png" --out "$S/s$n.exr"
  expect_status 0 "--samples $n"
  expect_file "$S/s$n.png" "--samples $n PNG"
done
run render --model "$M" --size 40x30 --background none --out "$S/default.exr"
expect_status 0 "default samples"

# EXR alpha is the covered fraction of the samples: 1 sample gives only 0 and 1, n samples only k/n.
check "1 sample: alpha is 0 or 1" test "$(alpha_values "$S/s1.exr")" = "0 1 "
check "4 samples: alpha in quarters at the silhouettes" test "$(alpha_values "$S/s4.exr")" = "0 0.25 0.5 0.75 1 "
check "2 samples: alpha in halves" test "$(alpha_values "$S/s2.exr")" = "0 0.5 1 "
check "8 samples have partly covered pixels" test "$(edge_alphas "$S/s8.exr")" -gt 0
check "the default is 4 samples" sh -c "oiiotool --diff '$S/default.exr' '$S/s4.exr' | grep -q PASS"
check "4 samples differ from 1" files_differ "$S/s1.png" "$S/s4.png"

# Built-in scenes: --samples 1 is the default frame.
run render --scene basic --size 32x32 --out "$S/basic.png"
expect_status 0 "built-in scene"
run render --scene basic --size 32x32 --samples 1 --out "$S/basic1.png"
expect_status 0 "built-in scene, --samples 1"
check "built-in scene: --samples 1 is the default" cmp -s "$S/basic.png" "$S/basic1.png"

# Multisampled camera passes: the frame renders, its edges change (anti-aliased), and pixels
# whose samples are all covered by one surface keep the 1-sample colour, the shader running
# once per pixel at its centre: the fireplace's blend panels are whole squares (no edge inside),
# so their 4-sample frame is the 1-sample frame.
for scene in landscape shadow fireplace basic; do
  run render --scene "$scene" --size 96x64 --out "$S/$scene-1.png"
  expect_status 0 "$scene, 1 sample"
  run render --scene "$scene" --size 96x64 --samples 4 --out "$S/$scene-4.png" --out "$S/$scene-4.exr"
  expect_status 0 "$scene, --samples 4"
  expect_file "$S/$scene-4.png" "$scene --samples 4 PNG"
  check "$scene: 4 samples anti-alias edges (differ from 1)" files_differ "$S/$scene-1.png" "$S/$scene-4.png"
done
run render --scene fireplace --frame panels-alpha --size 192x64 --out "$S/panels-1.exr"
expect_status 0 "fireplace panels, 1 sample"
run render --scene fireplace --frame panels-alpha --size 192x64 --samples 4 --out "$S/panels-4.exr"
expect_status 0 "fireplace panels, 4 samples"
check "fireplace panels (no edges inside): 4 samples give the 1-sample frame" \
  sh -c "oiiotool --diff '$S/panels-1.exr' '$S/panels-4.exr' | grep -q PASS"
expect_error 2 "reflection pass, which renders one sample per pixel" "--samples 4 on a reflection-map frame" \
  render --scene landscape --frame reflection-oblique --samples 4 --out "$O"
expect_error 2 "single-sample rasterization" "--samples 4 on raster-stages" \
  render --scene raster-stages --samples 4 --out "$O"

expect_error 2 "expected 1, 2, 4 or 8" "--samples 3" render --model "$M" --samples 3 --out "$O"
expect_error 2 "expected 1, 2, 4 or 8" "--samples 0" render --model "$M" --samples 0 --out "$O"
expect_error 2 "expected 1, 2, 4 or 8" "--samples 16" render --model "$M" --samples 16 --out "$O"
expect_error 2 "--samples" "--samples x" render --model "$M" --samples x --out "$O"
expect_error 2 "needs --samples 2, 4 or 8" "--alpha-to-coverage at one sample" \
  render --model "$M" --samples 1 --alpha-to-coverage --out "$O"
expect_error 2 "applies to --model" "--alpha-to-coverage on a built-in scene" \
  render --scene basic --alpha-to-coverage --out "$O"

run render --help
expect_stdout_has "--samples" "--help lists --samples"
finish
