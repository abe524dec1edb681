# --aov with every output format: PNG, JPEG, TIFF and HDR write one file per AOV next to the main
# image, in its format ("f.jpg" + normal → "f.normal.jpg"), EXR holds them as channels. The 8-bit
# files encode alike (TIFF is lossless: byte-identical to PNG; JPEG is lossy: close on average),
# HDR holds the raw linear values (within RGBE's 8-bit mantissa), and what HDR cannot hold
# (signed normals and positions) is refused with one line before anything is rendered or written.
# Pixels are compared with oiiotool (openimageio-tools, tools/setup.sh).
source "$(dirname "$0")/common.bash"

M=$MODELS/shadows.glb
A=$SCRATCH/aov
mkdir -p "$A"
O=$SCRATCH/out/f.png

run render --model "$M" --stage --size 96x72 --aov depth,normal,position,albedo \
  --out "$A/t.png" --out "$A/t.jpg" --out "$A/t.tif" --out "$A/t.exr"
expect_status 0 "AOVs of png, jpg, tif and exr"
for ext in png jpg tif; do
  for aov in depth normal position albedo; do expect_file "$A/t.$aov.$ext" "--aov $aov with .$ext"; done
done
check "the EXR has its AOVs as channels, no files" test ! -e "$A/t.depth.exr"
run render --model "$M" --stage --size 96x72 --aov depth,albedo --out "$A/t.hdr"
expect_status 0 "AOVs of hdr"
expect_file "$A/t.depth.hdr" "--aov depth with .hdr"
expect_file "$A/t.albedo.hdr" "--aov albedo with .hdr"

below() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a <= b) }'; }
same() { oiiotool "$@" --diff >/dev/null 2>&1; }  # same A [--ch ...] B [--ch ...]: identical pixels

# TIFF (RGBA 8-bit) against PNG: the same bytes in R, G, B (depth: PNG has one grey channel).
check "tif depth = png depth" same "$A/t.depth.tif" --ch R "$A/t.depth.png"
for aov in normal position albedo; do
  check "tif $aov = png $aov" same "$A/t.$aov.tif" --ch R,G,B "$A/t.$aov.png"
done
# JPEG against PNG: lossy (quality 90 of OpenImageIO, chroma subsampled). Observed mean errors on
# this frame: normal 0.0111, albedo 0.00127, depth 0.00039 (of 1); limits are those plus 50 %.
m=$(oiiotool "$A/t.normal.jpg" "$A/t.normal.png" --diff 2>&1 | awk '/Mean error/ { print $4; exit }')
check "jpg normal close to png (mean $m)" below "$m" 0.0167
m=$(oiiotool "$A/t.albedo.jpg" "$A/t.albedo.png" --diff 2>&1 | awk '/Mean error/ { print $4; exit }')
check "jpg albedo close to png (mean $m)" below "$m" 0.0019
m=$(oiiotool "$A/t.depth.jpg" --ch R "$A/t.depth.png" --diff 2>&1 | awk '/Mean error/ { print $4; exit }')
check "jpg depth close to png (mean $m)" below "$m" 0.0006
# HDR: the raw values. RGBE keeps 8 mantissa bits per pixel (a shared exponent), truncating: the
# error is below 2⁻⁸ = 0.0039 of the largest channel, ≤ 1 here (observed 0.00386 on Z, 0.0031 on albedo).
m=$(oiiotool "$A/t.depth.hdr" --ch R "$A/t.exr" --ch Z --diff 2>&1 | awk '/Max error/ { print $4; exit }')
check "hdr depth = the EXR's Z within RGBE (max $m)" below "$m" 0.0039063
m=$(oiiotool "$A/t.albedo.hdr" "$A/t.exr" --ch albedo.R,albedo.G,albedo.B --diff 2>&1 |
  awk '/Max error/ { print $4; exit }')
check "hdr albedo = the EXR's albedo within RGBE (max $m)" below "$m" 0.0039063
# The normal file's background (nothing drawn) is black, the model's pixels ½·N + ½ are not.
check "normal.tif is not black everywhere" test "$(oiiotool --stats "$A/t.normal.tif" 2>&1 | awk '/Stats Max/ { print $3; exit }')" != 0

# Refused: signed data to HDR, before anything is written.
expect_error 2 "cannot be written to f.hdr: Radiance HDR holds no negative values" "--aov normal to .hdr" \
  render --model "$M" --size 32x24 --aov normal --out "$SCRATCH/out/f.hdr"
expect_error 2 "--aov position cannot be written to f.hdr" "--aov position to .hdr" \
  render --model "$M" --size 32x24 --aov depth,position --out "$SCRATCH/out/f.hdr"
expect_error 2 "--aov normal cannot be written to f.hdr" "--aov all to .hdr" \
  render --model "$M" --size 32x24 --aov all --out "$SCRATCH/out/f.hdr"
# ... while the same AOVs go to a PNG written beside it.
run render --model "$M" --size 32x24 --aov normal --out "$A/n.png"
expect_status 0 "--aov normal to .png"
finish
