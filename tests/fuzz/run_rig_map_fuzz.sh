#!/usr/bin/env bash
# Runs the rig map fuzzer for a bounded time, seeded at run time with the built-in rig maps written
# as JSON (the fuzzer writes them when MEO_FUZZ_SEED_DIR is set) in a temporary corpus.
# Usage: run_rig_map_fuzz.sh FUZZER SECONDS
set -euo pipefail
fuzzer=$1 seconds=${2:-30}
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
printf '{"format":"meo-rig-map","version":1,"name":"mine","joints":{"pelvis":"Hips","left_hip":["LeftUpLeg","L_Thigh"]}}' >"$corpus/small"
MEO_FUZZ_SEED_DIR="$corpus" "$fuzzer" "$corpus" -max_total_time="$seconds" -max_len=16384 -rss_limit_mb=2048 \
  -timeout=10 -print_final_stats=1 2>&1 | tail -n 15
