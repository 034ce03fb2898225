#!/usr/bin/env bash
# Runs the paper's example programs (examples/programs/*.py) through `meo run` on real clips from
# ../shared/data/mocap and renders each result over its source into docs/examples/NAME.png.
# Usage: scripts/paper_examples.sh [BUILD_DIR] [OUT_DIR]   (OUT_DIR defaults to docs/examples)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-docs/examples}
meo="$build/bin/meo"
mocap=${MEO_MOCAP_DIR:-../shared/data/mocap}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
failed=""

# name | clip | clip start | clip end | render start | render end | title
while IFS='|' read -r name clip a b ra rb title; do
  [ -z "$name" ] && continue
  "$meo" convert "$mocap/$clip" "$work/$name.src.bvh" --start "$a" --end "$b" >/dev/null
  "$meo" run "examples/programs/$name.py" "$work/$name.src.bvh" -o "$work/$name.bvh" --report "$work/$name.json" --quiet >/dev/null
  "$meo" render "$work/$name.src.bvh" "$work/$name.bvh" -o "$out/$name.png" --start "$ra" --end "$rb" --frames 6 \
    --title "$title" >/dev/null
  # One "passed": true|false per MEO in the report.
  passed=$(grep -c '"passed": true' "$work/$name.json" || true)
  not_passed=$(grep -c '"passed": false' "$work/$name.json" || true)
  echo "$name: $(grep -o '"g_mpjpe": [0-9.e-]*' "$work/$name.json"), fidelity $passed/$((passed + not_passed)) -> $out/$name.png"
  [ "$not_passed" = 0 ] || failed="$failed $name"
done <<'LIST'
knee_to_chest|cmu-cc/001_01.bvh|2.4|5.0|0.9|1.7|knee to chest at the top of the jump (cmu-cc/001_01)
jump_at_start|cmu-cc/002_01.bvh|0|2.8|0.0|1.2|jump at the start (walk, cmu-cc/002_01)
squat_whole_time|cmu-cc/002_01.bvh|0|2.8|0.0|2.8|squat the whole time (walk, cmu-cc/002_01)
arms_out_as_you_jump|cmu-cc/001_01.bvh|2.4|5.0|0.9|1.7|arms out as you jump (cmu-cc/001_01)
hand_above_head|cmu-cc/005_03.bvh|0|3.0|1.2|3.0|right hand above the head, second half (dance, cmu-cc/005_03)
block_before_swing|cmu-cc/002_05.bvh|11.5|14.5|0.9|2.1|block the face before the swing (cmu-cc/002_05)
kick_faster|cmu-daz/martial/03.bvh|13.5|16.5|0.6|2.4|kick faster (cmu-daz/martial/03)
hand_on_hip|cmu-cc/002_01.bvh|0|2.8|0.0|2.8|left hand on the hip the whole time (walk, cmu-cc/002_01)
pause_at_frame|cmu-cc/005_03.bvh|0|3.0|1.2|3.0|pause for a second at frame 90 (dance, cmu-cc/005_03)
LIST
if [ -n "$failed" ]; then
  echo "fidelity checks failed:$failed" >&2
  exit 1
fi
echo "paper examples: ok"
