#!/usr/bin/env bash
# The main job, offline, on a real CMU kick: the Figure 1 session of the paper.
#   "kick higher" -> "kick faster" -> "after you kick, guard your face with your hands"
# Each instruction is read by the offline rule translator, becomes an MEO program and an edit of
# the previous motion. Every motion is written as a BVH of the clip's own rig (the Daz skeleton,
# fingers included) and the whole session as one picture, one row per motion.
# Outputs go to out/ (or the folder given as the first argument). Usage: scripts/demo.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
mocap=../shared/data/mocap
clip=$mocap/cmu-daz/martial/03.bvh

# The demo profile: the compilers and the libraries the demo builds and runs; no libtorch (the demo
# uses the spline infill) and no test hosts (docs/BENCHMARKS.md, "Installing the packages").
echo "demo: apt packages (scripts/setup.sh demo): $(scripts/setup.sh demo --print)"
scripts/setup.sh demo >/dev/null
# MEO_BUILD_DIR: an existing build folder to use (the README test passes its own); configured
# here only when it has not been.
build=${MEO_BUILD_DIR:-build}
# The demo's own configuration compiles only what it runs, for compile time (-O1, no debug info,
# precompiled headers), without the tests and benchmarks: the program and the chat module, not the
# other modules (docs/BENCHMARKS.md, "The demo's own build"). The optional modules are left out
# because their packages are (each with a warning, and found once installed: docs/INSTALL.md).
[ -f "$build/CMakeCache.txt" ] ||
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
    -DCMAKE_C_FLAGS_RELEASE="-O1 -DNDEBUG" -DMEO_BUILD_TESTS=OFF -DMEO_BUILD_BENCH=OFF -DMEO_PCH=ON \
    -DMEO_CLI_BUILDS_MODULES=OFF >/dev/null 2>&1
cmake --build "$build" -j"$(nproc)" --target meo_cli meo_cli_chat >/dev/null
mkdir -p "$out"
meo=$build/bin/meo

"$meo" info "$clip" | head -8
echo
# 3 s around the take's highest kick; the context string names the kicking leg, as in the paper.
"$meo" chat "$clip" --start 13.5 --end 16.5 --context "a person does a back kick with the left leg" <<CHAT
kick higher
kick faster
after you kick, guard your face with your hands
:history
:save $out/motion_0.bvh 0
:save $out/motion_1.bvh 1
:save $out/motion_2.bvh 2
:save $out/motion_3.bvh 3
:strip $out/figure1_session.png
:quit
CHAT
echo "demo outputs in $out/: motion_0..3.bvh (the Daz rig) and figure1_session.png"
