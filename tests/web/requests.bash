# The requests both web tests render (sourced): every scene and named frame at a small size, and
# one request per group of the page's controls (scenes/scene_parameters.h). A line:
#   NAME SCENE FRAME WIDTHxHEIGHT TIME [PARAMETERS]        (PARAMETERS: name=value,name=value)
# frame_requests RASTERKIT SIZE: prints them (the frames from `rasterkit scenes`).
frame_requests() {
  local rk=$1 size=$2
  "$rk" scenes | awk -v size="$size" '/^[a-z-]+ —/{s=$1} /^  frame /{sub(":","",$2); print s"_"$2, s, $2, size, 0}'
  cat <<LINES
shadow_controls shadow shadows $size 0 bias.mode=2,bias.slope=0.02,pcf=3,map.size=512,light.x=12,light.y=22,light.z=4
shadow_offset shadow polygon-offset $size 0 offset.factor=1,offset.units=16
shadow_normal shadow bias $size 0 bias.mode=4,normal-offset=2.5
fireplace_controls fireplace default $size 1.5 particles.smoke=100,particles.fire=300
fireplace_blend fireplace panels-alpha $size 0 blend=4
landscape_controls landscape final $size 2 clip=1,water.height=28,sigma_t.r=0.2,fresnel.r0=0.1,waves=0.2,lod.distance=60
landscape_sun landscape water $size 0 sun.azimuth=20,sun.elevation=40
basic_orbit basic default $size 0 camera.yaw=30,camera.pitch=10,camera.distance=1.5
LINES
}

# native_png RASTERKIT OUT NAME SCENE FRAME SIZE TIME [PARAMETERS]: `rasterkit render` of one request.
native_png() {
  local rk=$1 out=$2 name=$3 scene=$4 frame=$5 size=$6 time=$7 parameters=${8:-} set=()
  local p
  IFS=, read -r -a p <<<"$parameters"
  for item in "${p[@]}"; do set+=(--set "$item"); done
  "$rk" render --scene "$scene" --frame "$frame" --size "$size" --time "$time" "${set[@]}" --threads 1 --out "$out/$name.png"
}
