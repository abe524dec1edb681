# Broken model files: a one-line error naming the file and the defect, exit status 1, no crash,
# and nothing written — for the hand-made files of tests/data/bad (see make_models.py) and for
# more made here. One file per kind of defect: tests/test_model_loading.cpp checks every file
# of tests/data/bad through the loader itself; this checks the command line's handling of them.
source "$(dirname "$0")/common.bash"

O=$SCRATCH/out/frame.png

# expect_bad_model FILE PHRASE: `render --model FILE` fails with "rasterkit: FILE: ...PHRASE".
expect_bad_model() {
  expect_error 1 "rasterkit: $1: " "render $(basename "$1")" render --model "$1" --out "$O" --aov depth
  expect_stderr_has "$2" "render $(basename "$1")"
}

expect_bad_model "$BAD/does_not_exist.gltf" "no such file"
expect_bad_model "$BAD/directory.gltf" "is a directory"
expect_bad_model "$BAD/empty.gltf" "the file is empty"
expect_bad_model "$BAD/model.fbx" "unsupported file extension '.fbx'"
expect_bad_model "$BAD/truncated.glb" "tinygltf (GLB): Invalid glTF binary"
expect_bad_model "$BAD/bad_magic.glb" "tinygltf (GLB): Invalid magic"
expect_bad_model "$BAD/malformed_json.gltf" "malformed JSON"
expect_bad_model "$BAD/wrong_types.gltf" "contains no triangles"
expect_bad_model "$BAD/wrong_field_type.gltf" "tinygltf: 'count' property is not a positive integer"
expect_bad_model "$BAD/required_extension.gltf" "requires the extension KHR_texture_basisu"
expect_bad_model "$BAD/bad_reference.gltf" "refers to accessor 9"
expect_bad_model "$BAD/index_out_of_range.gltf" "index out of range"
expect_bad_model "$BAD/accessor_past_end.gltf" "reads past the end of buffer view 0"
expect_bad_model "$BAD/missing_bin.gltf" "'nowhere.bin': file not found"
expect_bad_model "$BAD/short_bin.gltf" "requestedBytes 42, but got 20"
expect_bad_model "$BAD/nan_position.gltf" "is not finite (1, nan, 0)"
expect_bad_model "$BAD/inf_position.gltf" "is not finite (1, inf, 0)"
expect_bad_model "$BAD/recursive_nodes.gltf" "is its own ancestor"
expect_bad_model "$BAD/no_triangles.gltf" "contains no triangles"
expect_bad_model "$BAD/bad_face_index.obj" "face refers to vertex 7"
expect_bad_model "$BAD/bad_number.obj" "malformed vertex position"
expect_bad_model "$BAD/no_faces.obj" "contains no triangles"

# ---- More broken files, made here ------------------------------------------------------------
G=$SCRATCH/made
mkdir -p "$G"
head -c 300 "$MODELS/hierarchy.gltf" >"$G/cut_short.gltf"          # truncated mid-JSON
head -c 600 "$MODELS/textured.glb" >"$G/cut_short.glb"             # truncated GLB
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' | head -c 30 >"$G/cut_short.obj"
printf '[1, 2, 3]\n' >"$G/array.gltf"                                # JSON, but not an object
printf '{"asset": {"version": "2.0"}, "meshes": [{"primitives": [{"attributes": {"POSITION": "zero"}}]}]}' >"$G/string_index.gltf"
cp "$MODELS/textured.glb" "$G/binary.obj"                            # a GLB named .obj
printf '{"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,@@@@"}],"bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]}' >"$G/bad_base64.gltf"
# An accessor of 3 million vertices over a 36-byte buffer: refused before anything is allocated.
printf '{"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA"}],"bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,"componentType":5126,"count":3000000,"type":"VEC3"}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]}' >"$G/huge_count.gltf"

expect_bad_model "$G/cut_short.gltf" "malformed JSON"
expect_bad_model "$G/cut_short.glb" "tinygltf (GLB): Invalid glTF binary"
expect_bad_model "$G/cut_short.obj" "a face needs at least 3"
expect_bad_model "$G/array.gltf" "tinygltf: Root element is not a JSON object"
expect_bad_model "$G/string_index.gltf" "meshes[0].primitives must not be empty"
expect_bad_model "$G/binary.obj" "not a text OBJ file"
expect_bad_model "$G/bad_base64.gltf" "tinygltf: Failed to decode 'uri'"
expect_bad_model "$G/huge_count.gltf" "reads past the end of buffer view 0"

# info reports the same errors the same way.
expect_error 1 "rasterkit: $BAD/recursive_nodes.gltf: node 0 is its own ancestor" "info recursive" info "$BAD/recursive_nodes.gltf"
expect_error 1 "rasterkit: $BAD/empty.obj: the file is empty" "info empty.obj" info "$BAD/empty.obj"

# A sequence of a broken model writes no frame.
expect_error 1 "contains no triangles" "sequence of a broken model" \
  render --model "$BAD/no_triangles.gltf" --frames 1-3 --out "$SCRATCH/out/f_##.png"

finish
