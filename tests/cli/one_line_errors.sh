# Every error is one line, whatever the values it quotes hold: a newline in a flag's value or a
# path goes through the function that keeps model files' messages on one line (a line break
# becomes "; ", another control character '?'), in every command.
source "$(dirname "$0")/common.bash"

M=$MODELS/hierarchy.gltf
O=$SCRATCH/out/frame.png
NL=$'a\nb'

expect_error 1 "no/a; b.png: cannot write: folder 'no' does not exist" "newline in --out" \
  render --model "$M" --out "no/$NL.png"
expect_error 2 "--camera a; b: " "newline in --camera" render --model "$M" --camera "$NL" --out "$O"
expect_error 2 "--scene a; b: no such scene" "newline in --scene" render --scene "$NL" --out "$O"
expect_error 2 "has no frame 'a; b'" "newline in --frame" render --frame "$NL" --out "$O"
expect_error 1 "a; b.exr: no such file" "newline in --env" render --model "$M" --env "$NL.exr" --out "$O"
expect_error 2 "--aov a; b: this frame has no such AOV" "newline in --aov" render --aov "$NL" --out "$O"
expect_error 2 "--tonemap a; b: no such tone curve" "newline in --tonemap" render --tonemap "$NL" --out "$O"
expect_error 2 "--frames a; b: expected N, A-B or A-BxSTEP" "newline in --frames" \
  render --frames "$NL" --out "$SCRATCH/out/f_#.png"
expect_error 2 "--size a; b: expected WIDTHxHEIGHT" "newline in --size" render --size "$NL" --out "$O"
expect_error 1 "a; b.glb: no such file" "newline in --model" render --model "$NL.glb" --out "$O"
expect_error 2 "--eye a; b: expected three finite numbers" "newline in --eye" render --model "$M" --eye "$NL" --out "$O"
expect_error 2 "--scene a; b: no such scene" "newline in matrices --scene" matrices --scene "$NL"
expect_error 2 "unknown workload 'a; b'" "newline in bench --only" bench --only "$NL"
expect_error 1 "a; b.glb: no such file" "newline in info FILE" info "$NL.glb"
# A warning quotes the model's path too: panel.obj draws with warnings (its line elements are
# skipped); each stays one line.
mkdir -p "$SCRATCH/nl"
cp "$MODELS/panel.obj" "$SCRATCH/nl/pa${NL}nel.obj"
cp "$MODELS/panel.mtl" "$MODELS/checker.png" "$SCRATCH/nl/"
run render --model "$SCRATCH/nl/pa${NL}nel.obj" --size 8x8 --out "$SCRATCH/nl/p.png"
expect_status 0 "a warning about a model whose name holds a newline"
check "every warning is one line: $err" test -z "$(printf '%s\n' "$err" | grep -v '^rasterkit: warning: ')"
expect_stderr_has "rasterkit: warning: $SCRATCH/nl/paa; bnel.obj: skipped" "the warning quotes the name on one line"

# A carriage return and an escape character: no terminal control reaches stderr either.
expect_error 2 "--scene a?b: no such scene" "escape in --scene" render --scene $'a\033b' --out "$O"
expect_error 2 "--scene a; b: no such scene" "carriage return in --scene" render --scene $'a\rb' --out "$O"

finish
