#!/usr/bin/env bash
# Runs the BVH parser fuzzer for a bounded time, seeded with a few real files (copied to a
# temporary corpus, never into the repository). Usage: run_fuzz.sh FUZZER MOCAP_DIR SECONDS
set -euo pipefail
fuzzer=$1 mocap=$2 seconds=${3:-30}
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
head -c 20000 "$mocap/cmu-daz/standard.bvh" >"$corpus/daz" || true
head -c 20000 "$mocap/cmu-mb/01_01.bvh" >"$corpus/cmu_head" || true
head -c 30000 "$mocap/bandai-eval/dataset-1_bow_normal_001.bvh" >"$corpus/bandai_head" || true
printf 'HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 0 0 0\n' >"$corpus/tiny"
"$fuzzer" "$corpus" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 2>&1 | tail -n 15
