# Files shaped like third-party ones (tests/data/third_party/, written by make_third_party.py)
# where rasterkit once misled or stayed silent: errors that say what the file is and what is not
# supported, warnings where a frame would show nothing or a texture would be lost, and --stats
# whose counts add up.
source "$(dirname "$0")/common.bash"

T=$TESTS/data/third_party
O=$SCRATCH/out/frame.png

# ---- Errors: what the file is, and what is not supported.
# Draco files whose extension's buffer view holds no Draco stream (plain floats).
expect_error 1 "draco.gltf: mesh 0 primitive 0 (KHR_draco_mesh_compression) cannot be decoded: not a Draco stream" \
  "Draco required, no Draco stream" render --model "$T/draco.gltf" --out "$O"
expect_error 1 "draco_used.gltf: mesh 0 primitive 0 (KHR_draco_mesh_compression) cannot be decoded: not a Draco stream" \
  "Draco used, no Draco stream" render --model "$T/draco_used.gltf" --out "$O"
# Compressed files as draco_encoder and gltfpack write them (tests/data/compressed/), and corrupt ones.
C=$TESTS/data/compressed
for f in sphere_draco.glb sphere_draco_q.glb sphere_meshopt.glb sphere_meshopt_q.glb; do
  run render --model "$C/$f" --size 32x32 --out "$SCRATCH/$f.png"
  expect_status 0 "render $f"
  expect_file "$SCRATCH/$f.png" "render $f"
done
expect_error 1 "sphere_draco_bad.glb: mesh 'sphere' primitive 0 (KHR_draco_mesh_compression) cannot be decoded: Draco: " \
  "a truncated Draco stream" render --model "$C/sphere_draco_bad.glb" --out "$O"
expect_error 1 "sphere_meshopt_bad.glb: buffer view 0 (EXT_meshopt_compression) cannot be decoded: meshoptimizer cannot decode it (malformed or truncated data)" \
  "a corrupt meshopt buffer view" render --model "$C/sphere_meshopt_bad.glb" --out "$O"
for f in gltf1.gltf gltf1_versioned.gltf gltf1.glb; do
  expect_error 1 "$f: glTF 1.0 is not supported (glTF 2.0 needed)" "$f" render --model "$T/$f" --out "$O"
done
head -c 100 "$MODELS/textured.glb" >"$SCRATCH/trunc.glb"
expect_error 1 "trunc.glb: not a usable environment image: OpenImageIO reads no '.glb' images (a .glb file is a 3D model)" \
  "a model as --env" render --model "$MODELS/spheres.glb" --env "$SCRATCH/trunc.glb" --out "$O"
check "the --env error names no internal file" test "${err/memory/}" = "$err"

# ---- MTL as established importers read it: info shows a dielectric, Blender's roughness, Ks 0.
run info "$T/skin.obj"
expect_status 0 "info of an exporter-shaped OBJ"
expect_stdout_has "'Skin': base colour (1, 1, 1, 1) x texture 0, metallic 0 roughness 0.9, specular 0, OPAQUE" \
  "info of an exporter-shaped OBJ"

# ---- Silent nothing: warnings.
run render --model "$T/back_facing.obj" --size 32x32 --out "$SCRATCH/back.png"
expect_status 0 "a model whose only triangle faces away"
expect_stderr_has "warning: nothing of the model is drawn: of its 1 triangle 1 face away from the camera" \
  "a model whose only triangle faces away"
run render --model "$T/back_facing.obj" --size 32x32 --double-sided --out "$SCRATCH/back2.png"
expect_status 0 "--double-sided"
check "--double-sided draws the triangle facing away: no warning" test -z "$err"
check "--double-sided draws the triangle facing away: a different frame" files_differ "$SCRATCH/back.png" "$SCRATCH/back2.png"
run render --model "$T/octahedron.obj" --size 48x48 --out "$SCRATCH/flat.png"
expect_status 0 "an OBJ without normals"
run render --model "$T/octahedron.obj" --size 48x48 --smooth-normals --out "$SCRATCH/smooth60.png"
expect_status 0 "--smooth-normals without an angle (60: the octahedron's 109° edges stay sharp)"
check "--smooth-normals 60 keeps the octahedron flat" cmp -s "$SCRATCH/flat.png" "$SCRATCH/smooth60.png"
run render --model "$T/octahedron.obj" --size 48x48 --smooth-normals 120 --out "$SCRATCH/smooth120.png"
expect_status 0 "--smooth-normals 120"
check "--smooth-normals 120 rounds the octahedron" files_differ "$SCRATCH/flat.png" "$SCRATCH/smooth120.png"
expect_error 2 "--smooth-normals" "--smooth-normals 200" render --model "$T/ring.obj" --smooth-normals 200 --out "$O"
expect_error 2 "--double-sided" "--double-sided on a built-in scene" render --scene basic --double-sided --out "$O"
run render --model "$MODELS/spheres.glb" --size 32x32 --out "$SCRATCH/spheres.png"
check "no such warning where the model is drawn" test -z "$err"
run info "$T/no_texcoords.gltf"
expect_status 0 "info of a textured primitive without TEXCOORD_0"
expect_stdout_has "material 'Painted' has textures (base colour) but the mesh has no TEXCOORD_0" \
  "info of a textured primitive without TEXCOORD_0"
run render --model "$T/no_texcoords.gltf" --size 32x32 --out "$SCRATCH/painted.png"
expect_stderr_has "warning: $T/no_texcoords.gltf: mesh 'mesh 0': material 'Painted' has textures" \
  "render of a textured primitive without TEXCOORD_0"
# info names KHR_materials_volume only for a file that uses it.
run info "$MODELS/spheres.glb"
check "info of a file without volume does not mention KHR_materials_volume" test "${out/KHR_materials_volume/}" = "$out"
run info "$MODELS/hierarchy.gltf"
expect_stdout_has "KHR_materials_volume (checked and listed above)" "info of a file with volume"

# ---- --stats adds up: every submitted triangle is dropped, culled or rasterized; the
# environment's prefilter has its row. On the stage with point and spot shadows (clipped faces).
run render --model "$MODELS/shadows.glb" --stage --size 64x64 --stats --out "$SCRATCH/stats.png"
expect_status 0 "--stats"
# A pass row ends in 11 numbers: triangles dropped culled rasterized clipped spp shaded depth-rej
# written geom-ms raster-ms (its name may be two words).
rows=$(awk 'NF >= 12 && $NF ~ /^[0-9.]+$/ && $(NF-10) ~ /^[0-9]+$/ {print $(NF-10), $(NF-9), $(NF-8), $(NF-7), $(NF-5), $1}' <<<"$err")
check "--stats has a row per pass and a total (5)" test "$(wc -l <<<"$rows")" -eq 5
while read -r submitted dropped culled rasterized spp name; do
  check "--stats $name: submitted $submitted = dropped $dropped + culled $culled + rasterized $rasterized" \
    test "$submitted" -eq $((dropped + culled + rasterized))
done <<<"$rows"
check "the colour pass says its samples per pixel (4)" test "$(awk '$6 == "colour" {print $5}' <<<"$rows")" = 4
expect_stderr_has "depth-rej and written count samples" "--stats says its units"
check "the environment prefilter has a row" grep -Eq '^  env prefilter +[0-9.]+$' <<<"$err"
finish
