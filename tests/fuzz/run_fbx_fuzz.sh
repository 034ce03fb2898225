#!/usr/bin/env bash
# Runs the FBX reader fuzzer for a bounded time, seeded at run time with files the FBX test
# generator makes (the fuzzer writes them when MEO_FUZZ_SEED_DIR is set) in a temporary corpus.
# Assimp 5.2 (the system's, not instrumented) leaks what it had built when it throws on a bad file;
# leaks allocated inside libassimp are suppressed, meo's own are still reported.
# Usage: run_fbx_fuzz.sh FUZZER SECONDS
set -euo pipefail
fuzzer=$1 seconds=${2:-30}
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
echo "leak:libassimp.so" >"$corpus.lsan"
trap 'rm -rf "$corpus" "$corpus.lsan" "$corpus.log"' EXIT
LSAN_OPTIONS="suppressions=$corpus.lsan:print_suppressions=0" MEO_FUZZ_SEED_DIR="$corpus" "$fuzzer" "$corpus" \
  -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 2>&1 | tee "$corpus.log" | tail -n 15
# The coverage reached (edges and features), for docs/BENCHMARKS.md.
grep -E "#[0-9]+[[:space:]]+DONE" "$corpus.log" || true
