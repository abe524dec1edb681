# Bad requests: sizes, cameras, outputs and flag combinations. A usage error exits 2, an output
# error 1; either way one line on stderr and no file written — not even part of a frame's set of
# files (every output and AOV is staged under a temporary name and renamed only when all exist).
source "$(dirname "$0")/common.bash"

M=$MODELS/hierarchy.gltf
O=$SCRATCH/out/frame.png

# ---- --size ---------------------------------------------------------------------------------
expect_error 2 "--size 0x0: width and height must be 1..16384" "size 0x0" render --model "$M" --size 0x0 --out "$O"
expect_error 2 "--size -4x4: width and height must be 1..16384" "negative size" render --size=-4x4 --out "$O"
expect_error 2 "--size 16385x8: width and height must be 1..16384" "size over 16384" render --model "$M" --size 16385x8 --out "$O"
expect_error 2 "--size big: expected WIDTHxHEIGHT" "size not a size" render --size big --out "$O"
expect_error 2 "--size 64x: expected WIDTHxHEIGHT" "size without a height" render --size 64x --out "$O"

# ---- invalid cameras (OpenGL's: lookAt and perspective would produce NaN) -----------------------
expect_error 2 "eye and target are the same point" "eye = target" \
  render --model "$M" --eye 1,2,3 --target 1,2,3 --out "$O"
expect_error 2 "up is parallel to the view direction" "up parallel to the view" \
  render --model "$M" --eye 7,5,0 --target 7,1,0 --out "$O"
expect_error 2 "--near 0: the near plane must be > 0" "near = 0" render --model "$M" --near 0 --out "$O"
expect_error 2 "--near -1: the near plane must be > 0" "near < 0" render --model "$M" --near=-1 --out "$O"
expect_error 2 "--far 1: the far plane must be beyond --near 2" "far < near" render --model "$M" --near 2 --far 1 --out "$O"
expect_error 2 "--far 2: the far plane must be beyond --near 2" "far = near" render --model "$M" --near 2 --far 2 --out "$O"
expect_error 2 "--fov 0: the vertical field of view must be in (0, 180)" "fov 0" render --model "$M" --fov 0 --out "$O"
expect_error 2 "--fov 180: the vertical field of view must be in (0, 180)" "fov 180" render --model "$M" --fov 180 --out "$O"
expect_error 2 "eye and target are the same point" "scene camera eye = target" \
  render --scene basic --eye 0,1,0 --target 0,1,0 --out "$O"
expect_error 2 "--eye 1,2: expected three finite numbers" "eye with two numbers" render --model "$M" --eye 1,2 --out "$O"
expect_error 2 "--target 0,nan,0: expected three finite numbers" "NaN target" render --model "$M" --target 0,nan,0 --out "$O"
expect_error 2 "--camera 7: $M has no such camera (cameras: 0 'Lens', 1 'OrthoNode')" "unknown glTF camera" \
  render --model "$M" --camera 7 --out "$O"
expect_error 2 "cannot be combined" "--camera with --eye" render --model "$M" --camera Lens --eye 0,0,9 --out "$O"
expect_error 2 "--eye is needed" "scene camera without --eye" render --scene basic --fov 30 --out "$O"

# ---- outputs ----------------------------------------------------------------------------------
expect_error 2 "unknown extension '.bmp'" "unknown extension" render --model "$M" --out "$SCRATCH/out/frame.bmp"
expect_error 2 "no file extension" "no extension" render --out "$SCRATCH/out/frame"
expect_error 1 "cannot write: folder '$SCRATCH/out/missing' does not exist" "missing folder" \
  render --model "$M" --out "$SCRATCH/out/missing/frame.png"
touch "$SCRATCH/a-file"
expect_error 1 "cannot write: '$SCRATCH/a-file' is not a folder" "parent is a file" \
  render --out "$SCRATCH/a-file/frame.png"
rm "$SCRATCH/a-file"
mkdir -p "$SCRATCH/taken.png"
expect_error 1 "cannot write: it is a folder" "output is a folder" render --out "$SCRATCH/taken.png"
rmdir "$SCRATCH/taken.png"
# One good and one impossible output: neither is written.
expect_error 1 "does not exist" "second output unwritable" \
  render --out "$SCRATCH/out/good.png" --out "$SCRATCH/out/nowhere/bad.exr"
# Found only after rendering (a scene's AOVs are known once it has rendered): still nothing
# written, neither the PNG, its AOV files nor the EXR.
expect_error 2 "--aov normal: this frame has no such AOV (it has: depth" "AOV the scene lacks" \
  render --scene basic --aov depth,normal --out "$SCRATCH/out/a.png" --out "$SCRATCH/out/a.exr"
expect_error 2 "--aov glow: a model has no such AOV" "unknown model AOV" render --model "$M" --aov glow --out "$O"
expect_error 2 "--half applies to .exr output only" "--half with PNG" render --half --out "$O"

# ---- flag combinations and names ------------------------------------------------------------------
expect_error 2 "--scene excludes --model" "--scene with --model" render --scene basic --model "$M" --out "$O"
expect_error 2 "--scene atlantis: no such scene (scenes: basic" "unknown scene" render --scene atlantis --out "$O"
expect_error 2 "scene 'basic' has no frame 'sunset'" "unknown frame" render --scene basic --frame sunset --out "$O"
expect_error 2 "scene 'landscape' has no frame 'sunset'" "unknown frame of the default scene" render --frame sunset --out "$O"
expect_error 2 "scene 'basic' has no camera 'drone'" "unknown scene camera" render --scene basic --camera drone --out "$O"
expect_error 2 "--stage applies to --model" "--stage on a scene" render --stage --out "$O"
expect_error 2 "named frames belong to built-in scenes" "--frame on a model" render --model "$M" --frame default --out "$O"
expect_error 2 "--threads: Value -2 not in range" "negative threads" render --threads=-2 --out "$O"
expect_error 2 "Could not convert: --fov = wide" "fov not a number" render --model "$M" --fov wide --out "$O"

finish
