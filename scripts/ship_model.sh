#!/usr/bin/env bash
# Copies a training run's best weights (ROLE.best.pt, the lowest holdout loss) and sidecars into
# models/, where the engine finds them. Usage: scripts/ship_model.sh RUN_DIR [ROOT_RUN_DIR]
# (ROOT_RUN_DIR: take the root model from another run).
set -euo pipefail
cd "$(dirname "$0")/.."
run=$1
root_run=${2:-$1}
mkdir -p models
for role in root body; do
  dir=$run
  [ "$role" = root ] && dir=$root_run
  [ -f "$dir/$role.best.pt" ] && [ -f "$dir/$role.json" ] || { echo "no $dir/$role.best.pt / $role.json" >&2; exit 1; }
  cp "$dir/$role.best.pt" "models/$role.pt"
  /usr/bin/python3 - "$dir/$role.json" "models/$role.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
m["shipped"] = {"weights": "best", **m.get("best", {"step": m["steps"]})}
m["data"]["train"] = "meo dataset --split train (../shared/data/mocap/MANIFEST.tsv)"
m["data"]["holdout"] = "meo dataset --split holdout --normalisation-from the train set"
json.dump(m, open(sys.argv[2], "w"), indent=1)
PY
done
ls -l models
