# rasterkit explain: one pixel's history as text, JSON and a crop; bad input is a one-line usage
# error before anything is rendered.
source "$(dirname "$0")/common.bash"

run explain --help
expect_status 0 "explain --help"
expect_stdout_has "Usage: rasterkit explain" "explain --help"

run explain --scene basic --size 64x64 --pixel 32,32
expect_status 0 "explain --scene basic"
expect_stdout_has "Pixel (32, 32) of scene basic" "explain text"
expect_stdout_has "= the colour attachment of pass" "explain: the frame's colour is the pass's"
expect_stdout_has "early depth test GL_LESS" "explain: the depth test"
check "explain writes nothing to stderr" test -z "$err"

run explain --scene basic --size 64x64 --pixel 32,32 --json --crop-out "$SCRATCH/crop.png"
expect_status 0 "explain --json --crop-out"
check "explain --json is JSON with its schema" python3 -c '
import json, sys
j = json.loads(sys.stdin.read())
assert j["schema"] == "rasterkit-explain/1", j["schema"]
assert j["pixel"] == {"x": 32, "y": 32, "window_y": 31}, j["pixel"]
assert j["direct"] and len(j["fragments"]) > 0
' <<<"$out"
expect_file "$SCRATCH/crop.png" "--crop-out"
check "the crop is 33 pixels of 8x8, 264x264" python3 -c '
import struct, sys
d = open(sys.argv[1], "rb").read(24)
assert struct.unpack(">II", d[16:24]) == (264, 264)
' "$SCRATCH/crop.png"

expect_error 2 "outside the 64x64 frame" "pixel past the right edge" explain --scene basic --size 64x64 --pixel 64,0
expect_error 2 "outside the 64x64 frame" "negative pixel" explain --scene basic --size 64x64 --pixel 0,-1
expect_error 2 "expected X,Y" "malformed pixel" explain --scene basic --pixel 3
expect_error 2 "--pixel is required" "no pixel" explain --scene basic
expect_error 2 "no such scene" "unknown scene" explain --scene nope --pixel 1,1
expect_error 2 "no frame 'nope'" "unknown frame" explain --scene shadow --frame nope --pixel 1,1
expect_error 2 "the crop is a .png file" "crop not png" explain --scene basic --pixel 1,1 --crop-out x.exr

finish
