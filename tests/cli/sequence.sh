# Frame sequences: --frames A-B with a '#' pattern renders every frame (with its AOV files),
# time advances per frame (a model's camera orbits; the basic scene's camera turns with
# FrameRequest::time), and a range can be split across jobs with identical results.
source "$(dirname "$0")/common.bash"

M=$MODELS/hierarchy.gltf
S=$SCRATCH/seq
mkdir -p "$S"

run render --model "$M" --frames 1-3 --fps 2 --size 48x32 --aov depth --out "$S/quad_####.png"
expect_status 0 "model sequence"
expect_quiet "model sequence (no progress bar when stderr is not a terminal)"
for n in 0001 0002 0003; do
  expect_file "$S/quad_$n.png" "model sequence"
  expect_file "$S/quad_$n.depth.png" "model sequence"
done
expect_no_file "$S/quad_0000.png" "model sequence starts at frame 1"
expect_no_file "$S/quad_0004.png" "model sequence ends at frame 3"
check "the sequence writes exactly 6 files" test "$(ls -A "$S" | wc -l)" -eq 6
# The camera orbits 30°/s: at 2 fps consecutive frames differ.
check "frames 1 and 2 differ (the camera orbits)" files_differ "$S/quad_0001.png" "$S/quad_0002.png"
check "frames 2 and 3 differ (the camera orbits)" files_differ "$S/quad_0002.png" "$S/quad_0003.png"

# A single frame of the sequence rendered on its own (as one job of a split range) is the same.
mkdir -p "$S/job"
run render --model "$M" --frames 2-2 --fps 2 --size 48x32 --aov depth --out "$S/job/quad_####.png"
expect_status 0 "one frame of the range"
check "frame 2 alone equals frame 2 of the range" cmp -s "$S/quad_0002.png" "$S/job/quad_0002.png"
# … and --time n/fps renders the same still.
run render --model "$M" --time 1 --size 48x32 --out "$S/job/still.png"
expect_status 0 "--time 1"
check "--time 1 equals frame 2 at 2 fps" cmp -s "$S/quad_0002.png" "$S/job/still.png"

# A built-in scene to EXR, padding narrower than the numbers: nothing is cut.
run render --scene basic --frames 9-11 --size 40x30 --out "$S/basic_#.exr"
expect_status 0 "scene sequence"
for n in 9 10 11; do expect_file "$S/basic_$n.exr" "scene sequence"; done
check "scene frames 9 and 10 differ (the camera turns with time)" files_differ "$S/basic_9.exr" "$S/basic_10.exr"

# Patterns and ranges are checked before anything renders.
expect_error 2 "a sequence needs '#'" "sequence without a pattern" render --frames 1-3 --out "$SCRATCH/out/f.png"
expect_error 2 "give --frames A-B" "pattern without --frames" render --out "$SCRATCH/out/f_##.png"
expect_error 2 "--frames 5-2: expected N, A-B or A-BxSTEP items separated by commas, with 0 <= A <= B" "reversed range" \
  render --frames 5-2 --out "$SCRATCH/out/f_##.png"
expect_error 2 "--frames 1-x: expected N, A-B or A-BxSTEP" "bad range" render --frames 1-x --out "$SCRATCH/out/f_##.png"
expect_error 2 "--time and --frames exclude each other" "--time with --frames" \
  render --frames 1-2 --time 3 --out "$SCRATCH/out/f_##.png"
expect_error 2 "--fps must be a positive number" "fps 0" render --frames 1-2 --fps 0 --out "$SCRATCH/out/f_##.png"

finish
