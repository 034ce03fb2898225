#!/usr/bin/env bash
# Copies a residual in-betweener run's best weights (inbetween.best.pt, the lowest holdout loss) and
# its sidecar into models/ (docs/DIFFUSION.md, "Residual in-betweener"). Usage:
# scripts/ship_inbetweener.sh RUN_DIR
set -euo pipefail
cd "$(dirname "$0")/.."
run=$1
[ -f "$run/inbetween.best.pt" ] && [ -f "$run/inbetween.json" ] || { echo "no $run/inbetween.best.pt / inbetween.json" >&2; exit 1; }
mkdir -p models
cp "$run/inbetween.best.pt" models/inbetween.pt
/usr/bin/python3 - "$run/inbetween.json" models/inbetween.json <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
m["shipped"] = {"weights": "best", **m.get("best", {"step": m["steps"]})}
m["data"]["train"] = "meo dataset --split train --window 80 --stride 10 --speeds 0.8,1,1.25"
m["data"]["holdout"] = "meo dataset --split holdout --window 80 --normalisation-from the train set"
json.dump(m, open(sys.argv[2], "w"), indent=1)
PY
ls -l models
