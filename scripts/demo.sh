#!/usr/bin/env bash
# The main job, on real data: import a CMU kick clip, print its summary, write it back as BVH
# (its own rig) and as the canonical body at 20 fps, and draw filmstrip pictures of the kicks.
# Outputs go to out/ (or the folder given as the first argument).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
mocap=../shared/data/mocap
clip=$mocap/cmu-daz/martial/03.bvh

scripts/setup.sh >/dev/null
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$(nproc)" --target meo_cli >/dev/null
mkdir -p "$out"
meo=build/bin/meo

"$meo" info "$clip"
"$meo" convert "$clip" "$out/martial03.bvh"
"$meo" convert "$clip" "$out/martial03_canonical_20fps.bvh" --canonical --fps 20
"$meo" render "$clip" -o "$out/martial03_kicks.png" --frames 8 --peaks feet --size 170 \
  --title "cmu-daz/martial/03.bvh: the 8 moments a foot is highest (kicks)"
"$meo" render "$clip" "$out/martial03_canonical_20fps.bvh" -o "$out/martial03_source_vs_canonical.png" \
  --frames 8 --start 14.2 --end 15.4 --size 150 --title "source rig (grey) vs canonical body at 20 fps (colour)"
echo "demo outputs in $out/"
