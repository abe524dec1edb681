# Frame captions: `figures` draws the captions a frame declares (FrameLabel) over its pixels;
# `render` writes the pixels only. The shadow scene's PCF frame has four captions, its
# `shadows` frame none.
source "$(dirname "$0")/common.bash"

run figures --scene shadow --size 128x128 --out "$SCRATCH/fig"
expect_status 0 "figures --scene shadow"
run render --scene shadow --frame pcf --size 128x128 --out "$SCRATCH/pcf.png"
expect_status 0 "render --frame pcf"
run render --scene shadow --frame shadows --size 128x128 --out "$SCRATCH/shadows.png"
expect_status 0 "render --frame shadows"
check "figures draws the PCF frame's captions (its PNG differs from render's)" \
  files_differ "$SCRATCH/fig/shadow-pcf.png" "$SCRATCH/pcf.png"
check "a frame without captions is the same file from figures and from render" \
  cmp -s "$SCRATCH/fig/shadow-shadows.png" "$SCRATCH/shadows.png"

finish
