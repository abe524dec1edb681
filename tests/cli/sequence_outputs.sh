# A sequence's outputs: every frame's file names are checked before the first frame renders, and
# EXR files are byte-reproducible under SOURCE_DATE_EPOCH (their one varying header, capDate).
source "$(dirname "$0")/common.bash"

M=$MODELS/hierarchy.gltf

# ---- clashes that appear only once frame numbers are filled in -------------------------------
# f_#.png and f_##.png differ for frame 9 (f_9, f_09) and agree from frame 10 on: before, frames
# 9 were written and the run stopped at frame 10.
expect_error 2 "--out $SCRATCH/out/f_10.png: two outputs would write the same file" "f_# and f_## at frame 10" \
  render --model "$M" --size 8x8 --frames 9-10 --out "$SCRATCH/out/f_#.png" --out "$SCRATCH/out/f_##.png"
# Across frames: frame 11's x#.png is frame 1's x1#.png.
expect_error 2 "--out $SCRATCH/out/x11.png: two outputs would write the same file" "x# and x1# across frames" \
  render --model "$M" --size 8x8 --frames 1,11 --out "$SCRATCH/out/x#.png" --out "$SCRATCH/out/x1#.png"
# An AOV file of one output that another names.
expect_error 2 "two outputs would write the same file" "an AOV file named by another output" \
  render --model "$M" --size 8x8 --frames 1-2 --aov depth --out "$SCRATCH/out/a_#.png" --out "$SCRATCH/out/a_#.depth.png"
# No clash: written.
run render --model "$M" --size 8x8 --frames 9-10 --out "$SCRATCH/f_#.png" --out "$SCRATCH/g_##.png"
expect_status 0 "f_# and g_##"
for f in f_9 f_10 g_09 g_10; do expect_file "$SCRATCH/$f.png" "f_# and g_##"; done

# ---- byte-reproducible EXR ------------------------------------------------------------------
for k in 1 2; do
  SOURCE_DATE_EPOCH=1700000000 "$RK" render --model "$M" --size 16x16 --aov depth --out "$SCRATCH/r$k.exr" ||
    fail "SOURCE_DATE_EPOCH render $k"
  [ $k = 1 ] && sleep 1.1  # the capDate's resolution is a second
done
check "two renders under SOURCE_DATE_EPOCH are byte-identical" cmp -s "$SCRATCH/r1.exr" "$SCRATCH/r2.exr"
check "capDate is SOURCE_DATE_EPOCH's time (2023-11-14 22:13:20 UTC)" grep -qa "2023:11:14 22:13:20" "$SCRATCH/r1.exr"
SOURCE_DATE_EPOCH=1700000000 "$RK" render --model "$M" --size 16x16 --frames 1-2 --out "$SCRATCH/s_#.exr" ||
  fail "SOURCE_DATE_EPOCH sequence"
rasterkit=$RK
RK=env
expect_error 2 "SOURCE_DATE_EPOCH=yesterday: expected a whole number of seconds since 1970-01-01 00:00 UTC" \
  "a malformed SOURCE_DATE_EPOCH" SOURCE_DATE_EPOCH=yesterday "$rasterkit" render --size 8x8 --out "$SCRATCH/out/e.exr"
RK=$rasterkit

finish
