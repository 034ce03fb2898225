#!/usr/bin/env bash
# Runs the FBX reader fuzzer for a bounded time, seeded at run time with files the FBX test
# generator makes (the fuzzer writes them when MEO_FUZZ_SEED_DIR is set) in a temporary corpus.
# Usage: run_fbx_fuzz.sh FUZZER SECONDS
set -euo pipefail
fuzzer=$1 seconds=${2:-30}
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
MEO_FUZZ_SEED_DIR="$corpus" "$fuzzer" "$corpus" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 \
  -timeout=10 -print_final_stats=1 2>&1 | tail -n 15
