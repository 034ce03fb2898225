#!/usr/bin/env bash
# Runs the model sidecar fuzzer for a bounded time, seeded at run time from the shipped sidecars
# (models/*.json, whole and without their long file lists) in a temporary corpus.
# Usage: run_sidecar_fuzz.sh FUZZER MODELS_DIR SECONDS
set -euo pipefail
fuzzer=$1 models=$2 seconds=${3:-30}
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
for f in "$models"/*.json; do
  cp "$f" "$corpus/$(basename "$f")"
  /usr/bin/python3 - "$f" "$corpus/short_$(basename "$f")" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for k in ("data", "history", "fine_tune"):
    j.pop(k, None)
json.dump(j, open(sys.argv[2], "w"))
PY
done
"$fuzzer" "$corpus" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 2>&1 | tail -n 15
