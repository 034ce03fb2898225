#!/usr/bin/env bash
# The same edits with the spline infill and with the diffusion infill, drawn side by side over the
# source (one block of rows each) into docs/diffusion/NAME.png.
# Usage: scripts/diffusion_pictures.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-docs/diffusion}
meo="$build/bin/meo"
mocap=${MEO_MOCAP_DIR:-../shared/data/mocap}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
# name | clip | start | end | render start | render end | program body (one MEO)
while IFS='|' read -r name clip a b ra rb meo_line; do
  [ -z "$name" ] && continue
  "$meo" convert "$mocap/$clip" "$work/source.bvh" --start "$a" --end "$b" >/dev/null
  printf 'def edit():\n    load_motion("motion_0")\n    %s\n    save_motion("motion_1")\n' "$meo_line" >"$work/p.py"
  for inf in spline diffusion; do
    "$meo" run "$work/p.py" "$work/source.bvh" -o "$work/$inf.bvh" --infiller "$inf" --quiet >/dev/null
  done
  "$meo" render "$work/source.bvh" "$work/spline.bvh" "$work/diffusion.bvh" -o "$out/$name.png" --start "$ra" \
    --end "$rb" --frames 6 --title "$name: $meo_line ($clip)" >/dev/null
  echo "$out/$name.png"
done <<'LIST'
kick_higher|cmu-daz/martial/03.bvh|13.5|16.5|0.9|1.9|do_rotate("left_hip", "flex", when_joint("left_foot", "highest"), amount="a_lot")
squat|cmu-cc/002_01.bvh|0|2.8|0.6|2.2|do_translate("waist", "down", at_global_moment("middle_of_motion"), amount="a_lot")
hand_up|cmu-cc/005_03.bvh|0|3.0|0.8|2.2|do_translate("right_hand", "up", at_global_moment("middle_of_motion"), amount="a_lot")
LIST
