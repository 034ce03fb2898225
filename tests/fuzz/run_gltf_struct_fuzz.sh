#!/usr/bin/env bash
# Runs the structure-aware glTF fuzzer (tests/fuzz/gltf_struct_fuzz.cpp) for a bounded time from an
# empty temporary corpus: its inputs are choices, not files, so no seeds are needed.
# Usage: run_gltf_struct_fuzz.sh FUZZER SECONDS
set -euo pipefail
fuzzer=$1 seconds=${2:-30}
corpus=$(mktemp -d)
trap 'rm -rf "$corpus" "$corpus.log"' EXIT
"$fuzzer" "$corpus" -max_total_time="$seconds" -max_len=4096 -rss_limit_mb=2048 -timeout=10 \
  -print_final_stats=1 2>&1 | tee "$corpus.log" | tail -n 15
# The coverage reached (edges and features), for docs/BENCHMARKS.md.
grep -E "#[0-9]+[[:space:]]+DONE" "$corpus.log" || true
