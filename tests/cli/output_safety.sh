# Output that is never wrong: a full disk, signals during a sequence, paths that are folders,
# links or read-only, outputs that clash, typos in flags, decoder messages — each a one-line
# error naming the user's path (or a clean exit 128 + signal), and never a partial or hidden
# temporary file left behind.
source "$(dirname "$0")/common.bash"

O=$SCRATCH/out

# ---- A full disk: a 16 KiB tmpfs (where this test may mount one) ---------------------------
D=$SCRATCH/full
mkdir -p "$D"
if mount -t tmpfs -o size=16k tmpfs "$D" 2>/dev/null; then
  run render --scene basic --size 1024x1024 --out "$D/x.png"
  expect_status 1 "full disk"
  expect_stderr_has "$D/x.png: cannot write: No space left on device" "full disk"
  expect_empty_dir "$D" "full disk"
  # A sequence stops at the first frame that does not fit; the frames before it are whole.
  run render --scene basic --size 24x24 --frames 1-400 --out "$D/f_###.png"
  expect_status 1 "full disk, sequence"
  expect_stderr_has "cannot write: No space left on device" "full disk, sequence"
  checks=$((checks + 1))
  for f in "$D"/f_*.png; do
    [ "$(tail -c 8 "$f" | head -c 4)" = "IEND" ] || fail "full disk, sequence: $f is not a whole PNG"
  done
  checks=$((checks + 1))
  [ -z "$(ls -A "$D" | grep '^\.')" ] || fail "full disk, sequence: temporaries left: $(ls -A "$D")"
  umount "$D"
else
  echo "note: cannot mount a tmpfs here; the full disk is tested with an injected writer (test_image_output)"
fi

# ---- Signals during a sequence: exit 128 + signal, no temporary, every file whole ----------
for sig in TERM INT HUP; do
  S=$SCRATCH/sig_$sig
  mkdir -p "$S"
  "$RK" render --scene basic --size 200x200 --aov depth --frames 1-100000 --out "$S/f_######.png" --out "$S/f_######.exr" \
    2>"$S.err" &
  pid=$!
  for _ in $(seq 1 200); do  # until a few frames exist (at most 20 s)
    [ "$(ls "$S" | wc -l)" -ge 6 ] && break
    sleep 0.1
  done
  kill -s "$sig" "$pid"
  wait "$pid"
  status=$?
  code=$((128 + $(kill -l "$sig")))
  checks=$((checks + 1))
  [ "$status" -eq "$code" ] || fail "SIG$sig: exit status $status, expected $code"
  checks=$((checks + 1))
  [ -z "$(ls -A "$S" | grep '^\.')" ] || fail "SIG$sig: temporaries left: $(ls -A "$S" | grep '^\.')"
  checks=$((checks + 1))
  for f in "$S"/*.png; do
    [ "$(tail -c 8 "$f" | head -c 4)" = "IEND" ] || fail "SIG$sig: $f is not a whole PNG"
  done
  # Each frame is whole: its PNG, depth PNG and EXR all exist, or none of them.
  checks=$((checks + 1))
  for f in "$S"/f_*.exr; do
    n=${f%.exr}
    [ -s "$n.png" ] && [ -s "$n.depth.png" ] || fail "SIG$sig: frame $n is incomplete"
  done
  checks=$((checks + 1))
  [ -s "$S.err" ] && fail "SIG$sig: printed $(cat "$S.err")"
done
# Two signals in a row: the second exits at once, still without temporaries.
S=$SCRATCH/sig_twice
mkdir -p "$S"
"$RK" render --scene basic --size 300x300 --frames 1-100000 --out "$S/f_######.png" &
pid=$!
sleep 1
kill -s INT "$pid"
kill -s INT "$pid" 2>/dev/null
wait "$pid"
status=$?
checks=$((checks + 1))
[ "$status" -eq 130 ] || fail "two SIGINTs: exit status $status, expected 130"
checks=$((checks + 1))
[ -z "$(ls -A "$S" | grep '^\.')" ] || fail "two SIGINTs: temporaries left"

# ---- Messages name the user's path ---------------------------------------------------------
expect_error 1 "/proc/x.png: cannot write" "an unwritable place" render --scene basic --size 8x8 --out /proc/x.png
checks=$((checks + 1))
[[ $err != *".rk-"* ]] || fail "the message names a temporary: $err"
mkdir -p "$SCRATCH/a_folder.png"
expect_error 1 "$SCRATCH/a_folder.png: cannot write: it is a folder" "--out is a folder" \
  render --scene basic --size 8x8 --out "$SCRATCH/a_folder.png"

# ---- A symbolic link is followed; a read-only file is refused -------------------------------
L=$SCRATCH/links
mkdir -p "$L/real"
run render --scene basic --size 8x8 --out "$L/real/a.png"
ln -s real/a.png "$L/link.png"
run render --scene basic --size 16x16 --out "$L/link.png"
expect_status 0 "--out is a symbolic link"
check "the link stays a link" test -L "$L/link.png"
check "the link's target was rewritten" test "$(png_size "$L/real/a.png")" = 16x16
chmod a-w "$L/real/a.png"
expect_error 1 "$L/link.png: cannot write: the file is read-only" "read-only target" render --scene basic --size 8x8 --out "$L/link.png"
check "the read-only file is unchanged" test "$(png_size "$L/real/a.png")" = 16x16

# ---- Outputs that would write one file twice ---------------------------------------------
expect_error 2 "two outputs would write the same file" "AOV file clashes with an --out" \
  render --scene basic --size 8x8 --out "$O/y.png" --aov depth --out "$O/y.depth.png"
expect_error 2 "two outputs would write the same file" "one --out twice" \
  render --scene basic --size 8x8 --out "$O/y.png" --out "$O/./y.png"

# ---- Typos: the unknown flag first, with the closest valid one -----------------------------
expect_error 2 "rasterkit render: unknown flag --ot (did you mean --out?)" "--ot" render --ot "$O/x.png"
expect_error 2 "unknown flag --modle (did you mean --model?)" "--modle" render --modle m.glb --out "$O/x.png"
expect_error 2 "unknown command 'rendr' (did you mean render?" "rendr" rendr --out "$O/x.png"
expect_error 2 "unknown flag --sise (did you mean --size?)" "--sise" render --sise 8x8 --out "$O/x.png"
# Found by fuzz_cli: a newline in an unknown name must not break the one-line message.
expect_error 2 "unknown command 'rendr?'" "a newline in a command" $'rendr\n' --out "$O/x.png"
expect_error 2 "unknown flag --o?t" "a newline in a flag" render $'--o\nt' "$O/x.png"

# ---- A truncated PNG texture: one line of rasterkit's, no decoder chatter -------------------
T=$SCRATCH/texture
mkdir -p "$T"
cp "$MODELS/panel.obj" "$MODELS/panel.mtl" "$T/"
head -c 60 "$MODELS/checker.png" >"$T/checker.png"
for cmd in info render; do
  if [ $cmd = info ]; then run info "$T/panel.obj"; else run render --model "$T/panel.obj" --size 8x8 --out "$O/t.png"; fi
  checks=$((checks + 1))
  [[ $err != *libpng* ]] || fail "$cmd: the decoder printed its own line: $err"
  checks=$((checks + 1))
  while IFS= read -r line; do
    [[ -z $line || $line == rasterkit* ]] || fail "$cmd: a line not of rasterkit's: $line"
  done <<<"$err"
  checks=$((checks + 1))
  grep -qF "map_Kd 'checker.png' cannot be used (cannot decode the image" <<<"$out$err" ||
    fail "$cmd: the texture's failure is not reported (stdout: $out; stderr: $err)"
done
run info "$MODELS/panel.obj"
expect_status 0 "info of a model with a good texture"
check "info of a good texture prints nothing on stderr" test -z "$err"

# ---- Missing OpenImageIO module: EXR is a one-line error, PNG works -------------------------
RASTERKIT_OIIO_MODULE=/nonexistent/rk.so run render --scene basic --size 8x8 --out "$O/m.exr"
expect_status 1 "EXR without the module"
expect_stderr_has "m.exr: writing EXR needs the OpenImageIO module" "EXR without the module"
RASTERKIT_OIIO_MODULE=/nonexistent/rk.so run render --scene basic --size 8x8 --out "$O/m.png"
expect_status 0 "PNG without the module"

# ---- A frame that would not fit in memory is refused, naming the size ----------------------
# A sanitized executable is recognised by its runtime's entry point: g++ links libasan/libtsan
# dynamically (ldd would show them), clang links the runtime into the executable.
if grep -qaE '__(asan|tsan)_init' "$RK"; then
  echo "note: a sanitized build reserves terabytes of address space: the ulimit -v check is skipped"
else
  checks=$((checks + 1))
  err=$( (ulimit -v 1000000 && "$RK" render --scene basic --size 16384x16384 --out "$O/huge.png") 2>&1 >/dev/null)
  status=$?
  [ "$status" -eq 1 ] || fail "a frame beyond memory: exit status $status, expected 1 ($err)"
  expect_stderr_has "--size 16384x16384: the frame needs about 6.6 GiB of memory, but only" "a frame beyond memory"
fi

finish
