# `rasterkit bench`'s scene and model frames: every built-in scene's final frame and a model's
# frame print their RESULT line with a passing check (the frame on two threads equals the
# reference path's on one, bit for bit), `--only` selects all scenes, one scene or the model, and
# a bad --model is a one-line error with a non-zero exit before anything is timed; W5 and W6 pass
# their checks. The hidden
# --size 64x64 keeps this fast: at the benchmark's own sizes (512² and 1920×1080),
# `bench --only scenes --frames 1 --warmup 0` took 25.6 s of wall time in the Release build and
# 125 s under ASan + UBSan (-O1, clang 14), load average 6-7; this script takes 5.4 s and 21 s.
source "$(dirname "$0")/common.bash"

B=(bench --frames 1 --warmup 0 --threads 2 --size 64x64)

# result_ids: the ids of the RESULT lines in $out, space-separated.
result_ids() { grep '^RESULT,' <<<"$out" | cut -d, -f2 | tr '\n' ' '; }

run "${B[@]}" --only scenes
expect_status 0 "--only scenes"
for id in S_basic_default S_fireplace_default S_shadow_shadows S_landscape_final S_raster-stages_tiles; do
  expect_stdout_has "RESULT,${id}_64x64,2," "--only scenes"
done
check "--only scenes: five RESULT lines, all checks ok" \
  test "$(grep -c '^RESULT,S_' <<<"$out")" -eq 5 -a "$(grep -c 'check ok' <<<"$out")" -eq 5
check "--only scenes: no model line" test -z "$(grep -i model <<<"$out")"

run "${B[@]}" --only landscape
expect_status 0 "--only landscape"
check "--only landscape: only the landscape frame (got: $(result_ids))" \
  test "$(result_ids)" = "S_landscape_final_64x64 "

run "${B[@]}" --only basic,model --model "$MODELS/features.glb"
expect_status 0 "--only basic,model --model features.glb"
check "--only basic,model: the basic and the model frame (got: $(result_ids))" \
  test "$(result_ids)" = "S_basic_default_64x64 M_features_64x64 "
expect_stdout_has "M_features_64x64" "--model features.glb"
check "--model: both checks ok" test "$(grep -c 'check ok' <<<"$out")" -eq 2

# RESULT's twelve fields: RESULT, id, threads, median, min, max, cpu, thr1, unit1, thr2, unit2, faults.
check "RESULT lines have twelve fields" \
  test -z "$(grep '^RESULT,' <<<"$out" | awk -F, 'NF != 12')"
check "RESULT units are Mfrag/s and Mtri/s" \
  test -z "$(grep '^RESULT,' <<<"$out" | awk -F, '$9 != "Mfrag/s" || $11 != "Mtri/s"')"

# W5 and W6 at their own size (1920×1080, shadow map 2048²): one timed frame each, and the check
# frame after it compares fragment counts, texture checksums and means with the reference's.
run bench --frames 1 --warmup 0 --threads 2 --only W5,W6
expect_status 0 "--only W5,W6"
check "--only W5,W6: the four measurements (got: $(result_ids))" \
  test "$(result_ids)" = "W5_particles_trilinear W6_terrain_both W6_terrain_shadow_pass W6_terrain_camera_pass "
check "--only W5,W6: all checks ok" test "$(grep -c 'check ok' <<<"$out")" -eq 4

expect_error 1 "$BAD/does_not_exist.gltf: no such file" "bench --model missing" "${B[@]}" --only model \
  --model "$BAD/does_not_exist.gltf"
check "bench --model missing: nothing timed" test -z "$out"
expect_error 1 "Invalid glTF binary" "bench --model truncated" "${B[@]}" --only scenes --model "$BAD/truncated.glb"
check "bench --model truncated: nothing timed" test -z "$(grep RESULT <<<"$out")"
expect_error 2 "--only model needs --model FILE" "bench --only model without --model" "${B[@]}" --only model
expect_error 2 "unknown workload 'nowhere'" "bench --only nowhere" "${B[@]}" --only nowhere
expect_error 2 "--size" "bench --size 0x64" bench --frames 1 --only basic --size 0x64

finish
