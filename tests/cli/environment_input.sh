# --env and the files a model names get the checks of every input file: only a regular file is
# read (a FIFO would block forever, /dev/zero be read until memory runs out), a folder is named as
# such, and an image whose header declares more pixels than its file can hold is refused before
# it is decoded. The environment counts in the memory check made before rendering.
source "$(dirname "$0")/common.bash"

M=$MODELS/hierarchy.gltf
O=$SCRATCH/out/frame.png
E=$SCRATCH/env
mkdir -p "$E"

# ---- special files: refused at once ---------------------------------------------------------
mkfifo "$E/fifo.exr"
ln -s /dev/zero "$E/zero.hdr"
mkdir "$E/folder.exr"
# Under `timeout` (exit 124): before these checks a FIFO blocked for ever and /dev/zero was read
# for 30 s.
rasterkit=$RK
RK=timeout
expect_error 1 "$E/fifo.exr: is not a regular file" "a FIFO as --env" \
  20 "$rasterkit" render --model "$M" --env "$E/fifo.exr" --out "$O"
expect_error 1 "$E/zero.hdr: is not a regular file" "a link to /dev/zero as --env" \
  20 "$rasterkit" render --model "$M" --env "$E/zero.hdr" --out "$O"
RK=$rasterkit
expect_error 1 "$E/folder.exr: is a directory, not an environment image" "a folder as --env" \
  render --model "$M" --env "$E/folder.exr" --out "$O"
: >"$E/empty.hdr"
expect_error 1 "$E/empty.hdr: the environment file is empty" "an empty --env" \
  render --model "$M" --env "$E/empty.hdr" --out "$O"

# ---- a decompression bomb: 423 bytes declaring 16384 × 16384 (before: 7 s and 3.3 GB) -------
{
  printf '#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 16384 +X 16384\n'
  head -c 370 /dev/zero
} >"$E/bomb.hdr"
check "the bomb is 423 bytes" test "$(stat -c %s "$E/bomb.hdr")" -eq 423
start=$(date +%s%N)
expect_error 1 "$E/bomb.hdr: not a usable environment image: its header declares 16384x16384 pixels, more than a file of 423 bytes can hold" \
  "an HDR bomb" render --model "$M" --env "$E/bomb.hdr" --out "$O"
ms=$((($(date +%s%N) - start) / 1000000))
check "the bomb is refused in under 3 s (took $ms ms)" test "$ms" -lt 3000

# ---- every environment file of the fuzz corpus: the valid ones light the model, each corrupt
# one is one line and exit 1 (under the ASan build, with LeakSanitizer checking these paths) ---
for f in "$TESTS"/fuzz/corpus/env/*; do
  case $(basename "$f") in
    grad* | flat_* | gray_* | tiled.*)
      run render --model "$M" --size 8x8 --env "$f" --out "$SCRATCH/env-ok.png"
      expect_status 0 "a valid environment, $(basename "$f")"
      ;;
    *)
      expect_error 1 "$f: " "a corrupt environment, $(basename "$f")" render --model "$M" --size 8x8 --env "$f" --out "$O"
      ;;
  esac
done

# ---- a texture behind a link to /dev/zero: "is not a regular file", not "file not found" ---
mkdir -p "$SCRATCH/panel"
cp "$MODELS/panel.obj" "$MODELS/panel.mtl" "$SCRATCH/panel/"
ln -s /dev/zero "$SCRATCH/panel/checker.png"
run render --model "$SCRATCH/panel/panel.obj" --size 8x8 --out "$SCRATCH/panel/p.png"
expect_status 0 "a map_Kd linked to /dev/zero (the material renders without it)"
expect_stderr_has "map_Kd 'checker.png' cannot be used (is not a regular file)" "a map_Kd linked to /dev/zero"

# ---- the memory check counts the environment --------------------------------------------------
if grep -qaE '__(asan|tsan)_init' "$RK"; then
  echo "note: a sanitized build reserves terabytes of address space: the ulimit -v check is skipped"
else
  # A flat 8192 × 4096 HDR, run-length coded (0.6 MB), decodes to 32 M pixels of RGBA floats, twice.
  oiiotool --pattern constant:color=0.5,0.5,0.5 8192x4096 3 -d float -o "$E/large.hdr"
  checks=$((checks + 1))
  err=$( (ulimit -v 1500000 && "$RK" render --model "$M" --size 64x64 --env "$E/large.hdr" --out "$O") 2>&1 >/dev/null)
  status=$?
  [ "$status" -eq 1 ] || fail "an environment beyond memory: exit status $status, expected 1 ($err)"
  expect_stderr_has "--size 64x64 with --env $E/large.hdr (8192x4096): the frame needs about" "an environment beyond memory"
fi

finish
