# The guide's references stay true: every figure a page of docs/ shows (![...](figures/X.png)) exists in docs/figures/;
# every `rasterkit render --scene S --frame F [--camera C]` that docs/course.md's slide map gives
# names a scene, frame and camera `rasterkit scenes` lists; every file the map names exists, and
# every function or type it names (`name`, `Type::member`) is defined in the sources.
source "$(dirname "$0")/common.bash"

REPO=$(cd "$TESTS/.." && pwd)
COURSE=$REPO/docs/course.md

for page in "$REPO"/docs/*.md "$REPO"/README.md; do
  for figure in $(grep -o '](figures/[A-Za-z0-9_.-]*\.png)' "$page" | tr -d '])(' | sort -u); do
    check "$(basename "$page") shows $figure, which does not exist" test -f "$REPO/docs/$figure"
  done
done

run scenes
expect_status 0 "scenes"
listing=$out
scene_of() {  # scene_of NAME: the listing's block of scene NAME
  awk -v s="$1" '/^[^ ]/ { on = ($1 == s) } on' <<<"$listing"
}
commands=$(grep -o 'rasterkit render --scene [^`]*' "$COURSE" | sed 's/ --out .*//' | sort -u)
check "course.md gives render commands" test "$(wc -l <<<"$commands")" -gt 20
while read -r line; do
  read -ra words <<<"$line"
  scene= frame= camera=
  for ((i = 2; i + 1 < ${#words[@]}; ++i)); do
    case ${words[i]} in
      --scene) scene=${words[i + 1]} ;;
      --frame) frame=${words[i + 1]} ;;
      --camera) camera=${words[i + 1]} ;;
    esac
  done
  block=$(scene_of "$scene")
  check "course.md: '$line': no scene '$scene'" test -n "$block"
  [ -z "$frame" ] || check "course.md: '$line': scene $scene has no frame '$frame'" grep -q "^  frame  $frame:" <<<"$block"
  [ -z "$camera" ] || check "course.md: '$line': scene $scene has no camera '$camera'" grep -q "^  camera $camera:" <<<"$block"
done <<<"$commands"

map=$(sed -n '/^## The slide map/,$p' "$COURSE")
check "course.md has the slide map" test -n "$map"
for file in $(grep -o '`\(raster\|pipeline\|scenes\|tools\)/[A-Za-z0-9_/.*-]*`' <<<"$map" | tr -d '`' | sort -u); do
  check "course.md names $file, which does not exist" compgen -G "$REPO/$file"
done
# Names in backticks, as `shadow_visibility` or `Heightfield::normal` (GL names and flags aside).
for name in $(grep -o '`[A-Za-z_][A-Za-z0-9_]*\(::[A-Za-z_][A-Za-z0-9_]*\)\?`' <<<"$map" | tr -d '`' | sort -u); do
  [[ $name == GL_* || $name == gl* ]] && continue
  check "course.md names '$name', which no source under raster/ pipeline/ scenes/ defines or mentions" \
    grep -rqw -- "${name##*::}" "$REPO/raster" "$REPO/pipeline" "$REPO/scenes"
done

finish
