# The examples of docs/command-line.md stay true: every line of each fenced block opened with
# "```sh example" is a rasterkit command, run here against the built executable in a scratch
# folder (where tests/ is the repository's, so the examples name the repository's files and
# write their outputs in the scratch folder). A line ending in "# exit N: TEXT" must exit with N
# and say TEXT on stderr; every other line must exit 0 and write every --out it names (for a
# pattern with '#', at least one frame; for `figures`, the folder with PNGs in it).
source "$(dirname "$0")/common.bash"

REPO=$(cd "$TESTS/.." && pwd)
DOC=$REPO/docs/command-line.md
WORK=$SCRATCH/work
mkdir -p "$WORK"
ln -s "$REPO/tests" "$WORK/tests"

mapfile -t lines < <(awk '/^```sh example$/ { inside = 1; next } /^```/ { inside = 0 } inside' "$DOC")
check "docs/command-line.md has example blocks (\`\`\`sh example)" test "${#lines[@]}" -gt 10

for line in "${lines[@]}"; do
  [[ $line =~ ^[[:space:]]*$ ]] && continue
  command=$line comment=
  if [[ $line =~ ^(.*[^[:space:]])[[:space:]]+#[[:space:]](.*)$ ]]; then  # " # " starts a comment; f_####.png does not
    command=${BASH_REMATCH[1]} comment=${BASH_REMATCH[2]}
  fi
  if [[ $command != "rasterkit "* ]]; then
    fail "an example line that is not a rasterkit command: $line"
    continue
  fi
  eval "args=(${command#rasterkit })"
  (cd "$WORK" && "$RK" "${args[@]}") >"$SCRATCH/.out" 2>"$SCRATCH/.err"
  status=$? err=$(cat "$SCRATCH/.err")
  if [[ $comment =~ ^exit\ ([0-9]+):\ (.*)$ ]]; then
    expect_status "${BASH_REMATCH[1]}" "$command"
    expect_stderr_has "${BASH_REMATCH[2]}" "$command"
    continue
  fi
  expect_status 0 "$command"
  for ((i = 0; i + 1 < ${#args[@]}; ++i)); do
    [[ ${args[i]} == --out || ${args[i]} == -o ]] || continue
    out=${args[i + 1]}
    if [[ ${args[0]} == figures ]]; then
      check "$command: no PNG in $out" compgen -G "$WORK/$out/*.png"
    elif [[ $out == *"#"* ]]; then
      check "$command: no frame of $out written" compgen -G "$WORK/${out//#/[0-9]}"
    else
      expect_file "$WORK/$out" "$command"
    fi
  done
done

finish
