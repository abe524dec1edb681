# Each command does its job and is quiet on success: scenes, info, render (built-in scene and
# model files, PNG and EXR, AOVs, the stage, glTF cameras, stats) and figures.
source "$(dirname "$0")/common.bash"

# ---- scenes: one line per scene, camera and frame --------------------------------------------
run scenes
expect_status 0 "scenes"
for line in "basic — " "shadow — " "fireplace — " "  camera default: " "  frame  default: "; do
  expect_stdout_has "$line" "scenes"
done
scene_count=$(grep -c '^[a-z]' <<<"$out")
frame_count=$(grep -c '^  frame ' <<<"$out")
check "scenes lists at least 3 scenes (got $scene_count)" test "$scene_count" -ge 3

# ---- info -------------------------------------------------------------------------------------
run info "$MODELS/hierarchy.gltf"
expect_status 0 "info hierarchy.gltf"
for text in "meshes     1" "'Quad': 2 triangles, 4 vertices, POSITION, NORMAL, TEXCOORD_0" "triangles  2 drawn" \
            "'Checker': base colour (1, 0.5, 0.25, 1) x texture 0, metallic 1 roughness 1, MASK cutoff 0.3, double-sided" \
            "'Glass':" "BLEND" "checker.png: 2x2, sRGB" "cameras    2" "0 'Lens': perspective, yfov 45.8°, aspect 1.5" \
            "1 'OrthoNode': orthographic, xmag 2, ymag 1" "lights     2 (KHR_lights_punctual" "'Spot': spot" \
            "bounds     (6, 0, 0) .. (8, 2, 0)" "warnings   0" "rasterkit renders:"; do
  expect_stdout_has "$text" "info hierarchy.gltf"
done
check "info writes nothing to stderr" test -z "$err"
run info "$MODELS/panel.obj"
expect_status 0 "info panel.obj"
expect_stdout_has "'Pentagon': 3 triangles" "info panel.obj"
expect_stdout_has "(no normals: flat-shaded)" "info panel.obj"
expect_stdout_has "line and point elements" "info panel.obj (its warning)"

# ---- render: the README's command -------------------------------------------------------------
mkdir -p "$SCRATCH/readme"
run render --out "$SCRATCH/readme/default.png" --out "$SCRATCH/readme/default.exr"
expect_status 0 "render (default scene)"
expect_quiet "render (default scene)"
expect_file "$SCRATCH/readme/default.png" "render (default scene)"
expect_file "$SCRATCH/readme/default.exr" "render (default scene)"
check "default.png is 512x512 (got $(png_size "$SCRATCH/readme/default.png"))" \
  test "$(png_size "$SCRATCH/readme/default.png")" = 512x512
check "only the two files are written" test "$(ls -A "$SCRATCH/readme" | wc -l)" -eq 2
# The default is the landscape's final frame.
run render --size 64x64 --out "$SCRATCH/readme/default64.png"
run render --scene landscape --frame final --size 64x64 --out "$SCRATCH/readme/final64.png"
check "render without --scene is --scene landscape --frame final" \
  cmp -s "$SCRATCH/readme/default64.png" "$SCRATCH/readme/final64.png"
run render --scene basic --size 64x64 --out "$SCRATCH/readme/basic64.png"
check "the basic scene stays a named one, and differs from the default" \
  files_differ "$SCRATCH/readme/basic64.png" "$SCRATCH/readme/default64.png"

# ---- render a model: stage, every AOV, PNG and EXR, stats -------------------------------------
mkdir -p "$SCRATCH/model"
run render --model "$MODELS/hierarchy.gltf" --stage --size 96x64 --aov all \
  --out "$SCRATCH/model/quad.png" --out "$SCRATCH/model/quad.exr" --stats
expect_status 0 "render --model --stage --aov all"
check "--stats goes to stderr, stdout stays empty" test -z "$out"
for text in "pass" "triangles" "dropped" "clipped" "culled" "rasterized" "spp" "shaded px" "depth-rej" "written" \
            "shadow map" "colour" "total" "env prefilter" "time: load"; do
  expect_stderr_has "$text" "--stats"
done
# A built-in scene reports its passes one by one too.
mkdir -p "$SCRATCH/stats"
run render --scene shadow --size 64x48 --out "$SCRATCH/stats/shadow.png" --stats
expect_status 0 "render --scene shadow --stats"
for text in "shadow map" "camera" "total"; do
  expect_stderr_has "$text" "--stats of a built-in scene"
done
for f in quad.png quad.depth.png quad.normal.png quad.position.png quad.albedo.png quad.exr; do
  expect_file "$SCRATCH/model/$f" "render --aov all"
done
check "quad.png is 96x64" test "$(png_size "$SCRATCH/model/quad.png")" = 96x64
check "AOV PNGs have the frame's size" test "$(png_size "$SCRATCH/model/quad.normal.png")" = 96x64
check "no temporary files are left" test "$(ls -A "$SCRATCH/model" | wc -l)" -eq 6
if command -v iinfo >/dev/null; then
  channels=$(iinfo -v "$SCRATCH/model/quad.exr" | grep "channel list")
  check "EXR channels R G B A Z N P albedo (got: $channels)" \
    grep -qF "R, G, B, A, Z, N.X, N.Y, N.Z, P.X, P.Y, P.Z, albedo.R, albedo.G, albedo.B" <<<"$channels"
fi

# A glTF camera: by name, and by index; without --size the picture takes its aspect ratio 1.5.
run render --model "$MODELS/hierarchy.gltf" --camera Lens --out "$SCRATCH/model/lens.png"
expect_status 0 "render --camera Lens"
check "--camera Lens renders 768x512 (aspect 1.5)" test "$(png_size "$SCRATCH/model/lens.png")" = 768x512
run render --model "$MODELS/hierarchy.gltf" --camera 1 --size 40x20 --out "$SCRATCH/model/ortho.png"
expect_status 0 "render --camera 1 (orthographic)"
check "--camera 1 renders at --size" test "$(png_size "$SCRATCH/model/ortho.png")" = 40x20

# OBJ, GLB, and the loader's warnings (stderr, but still exit 0).
run render --model "$MODELS/panel.obj" --size 64x64 --out "$SCRATCH/model/panel.png"
expect_status 0 "render panel.obj"
expect_stderr_has "warning:" "render panel.obj (a line element is skipped)"
expect_file "$SCRATCH/model/panel.png" "render panel.obj"
run render --model "$MODELS/textured.glb" --size 32x32 --half --out "$SCRATCH/model/glb.exr" --eye 0.3,0.3,-2
expect_status 0 "render textured.glb --half"
expect_quiet "render textured.glb"
expect_file "$SCRATCH/model/glb.exr" "render textured.glb"

# A built-in scene with a named frame and camera, and a custom camera.
run render --scene basic --frame default --camera low --size 64x48 --out "$SCRATCH/model/low.png"
expect_status 0 "render --scene basic --camera low"
run render --scene basic --eye 2,3,4 --target 0,0.5,0 --fov 30 --size 64x48 --aov all --out "$SCRATCH/model/eye.png"
expect_status 0 "render --scene basic --eye --target"
expect_file "$SCRATCH/model/eye.depth.png" "render --scene basic --aov all"

# ---- figures: with --size, one PNG per named frame ---------------------------------------------
# (The fireplace's panel frames need at least 72x24 pixels.)
run figures --out "$SCRATCH/figures" --size 80x48
expect_status 0 "figures"
expect_quiet "figures"
expect_file "$SCRATCH/figures/basic-default.png" "figures"
expect_file "$SCRATCH/figures/shadow-shadows.png" "figures"
made=$(find "$SCRATCH/figures" -name '*.png' | wc -l)
check "figures writes one PNG per frame of 'rasterkit scenes' ($made of $frame_count)" test "$made" -eq "$frame_count"
run figures --out "$SCRATCH/figures-basic" --scene basic --size 16x16
expect_status 0 "figures --scene basic"
check "figures --scene basic writes only basic-default.png" test "$(ls "$SCRATCH/figures-basic")" = basic-default.png
# All figures read the repository's model files and the course's images (--source): without
# them the run stops before writing any figure.
expect_error 1 "no such file" "figures --source without the repository's files" \
  figures --out "$SCRATCH/out" --source "$SCRATCH/nowhere"

finish
