# rasterkit matrices: a scene's matrices for a camera on stdout; bad input is a one-line usage error.
source "$(dirname "$0")/common.bash"

run matrices --help
expect_status 0 "matrices --help"
expect_stdout_has "Usage: rasterkit matrices" "matrices --help"

run matrices --scene landscape
expect_status 0 "matrices --scene landscape"
for name in "V — " "P — " "V_reflected — " "P_oblique — " "RVP_to_tex — " "world_plane — " "view_plane — "; do
  expect_stdout_has "$name" "matrices --scene landscape"
done
# The sheet camera is above the water: the plane keeps y > 30.
expect_stdout_has "            0            1            0          -30" "matrices: world plane above"
check "matrices writes nothing to stderr" test -z "$err"

run matrices --scene landscape --camera underwater
expect_status 0 "matrices --camera underwater"
expect_stdout_has "            0           -1            0           30" "matrices: world plane flipped below"

expect_error 2 "no camera 'nope'" "unknown camera" matrices --scene landscape --camera nope
expect_error 2 "no such scene" "unknown scene" matrices --scene nope
expect_error 2 "has no matrices" "scene without matrices" matrices --scene shadow
expect_error 2 "--scene is required" "no scene" matrices

finish
