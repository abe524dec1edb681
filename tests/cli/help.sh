# --help teaches: every command explains itself, exits 0 and prints to stdout; no command at
# all, or an unknown one, is a one-line usage error.
source "$(dirname "$0")/common.bash"

run --help
expect_status 0 "--help"
for word in render scenes figures info "Exit status" "docs/command-line.md"; do
  expect_stdout_has "$word" "--help"
done

run render --help
expect_status 0 "render --help"
for flag in --scene --frame --model --stage --eye --target --up --fov --near --far --camera --out --size \
            --aov --half --frames --fps --time --stats --threads "Examples:" "frames/bunny_####.png" \
            --env --env-rotation --env-intensity --tonemap --exposure --background --up-axis --azimuth \
            --elevation --distance --zoom --print-camera --turntable-speed --turntable-frames --turntable-axis \
            --skip-existing --exr-compression; do
  expect_stdout_has "$flag" "render --help"
done

for command in scenes figures info; do
  run "$command" --help
  expect_status 0 "$command --help"
  expect_stdout_has "Usage: rasterkit $command" "$command --help"
done
run figures --help
expect_stdout_has "--out" "figures --help"

run --version
expect_status 0 "--version"
expect_stdout_has "rasterkit" "--version"

expect_error 2 "a command is needed" "no command"
expect_error 2 "unknown command 'paint'" "unknown command" paint
expect_error 2 "--bogus" "unknown flag" render --bogus --out "$SCRATCH/out/x.png"
expect_error 2 "--out is required" "render without --out" render
expect_error 2 "were not expected" "an unexpected argument holding a newline stays one line" figures - "" $'\n' -o ""

finish
