# Text a command is asked to print that cannot be written is an I/O error: exit 1 and one line
# on stderr, for a full disk (/dev/full) and for a closed stdout, in every command that prints.
source "$(dirname "$0")/common.bash"

M=$MODELS/hierarchy.gltf

# expect_stdout_error CONTEXT ARGS...: to /dev/full and to a closed stdout.
expect_stdout_error() {
  local context=$1
  shift
  for target in full closed; do
    checks=$((checks + 1))
    if [ $target = full ]; then
      "$RK" "$@" >/dev/full 2>"$SCRATCH/.err"
    else
      "$RK" "$@" >&- 2>"$SCRATCH/.err"
    fi
    status=$?
    err=$(cat "$SCRATCH/.err")
    # The reason is the failed write's when stdio kept it (a buffer that filled mid-command leaves
    # only "write error"); a closed stdout always says so.
    local reasons="No space left on device|write error"
    [ $target = closed ] && reasons="Bad file descriptor"
    [ "$status" -eq 1 ] && [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] &&
      [[ $err =~ ^"rasterkit: standard output: cannot write: "($reasons)$ ]] ||
      fail "$context, stdout $target: exit $status, stderr '$err'"
  done
}

expect_stdout_error "info" info "$M"
expect_stdout_error "scenes" scenes
expect_stdout_error "matrices" matrices --scene landscape
expect_stdout_error "--help" --help
expect_stdout_error "render --help" render --help
expect_stdout_error "--version" --version
# --print-camera: refused before rendering, so no file is written.
mkdir -p "$SCRATCH/out"
expect_stdout_error "render --print-camera" render --model "$M" --print-camera --size 8x8 --out "$SCRATCH/out/c.png"
expect_empty_dir "$SCRATCH/out" "render --print-camera to a failing stdout"
# What still works: stdout to a file.
run info "$M"
expect_status 0 "info to a file"

finish
