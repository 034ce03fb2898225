#!/usr/bin/env bash
# Regenerates the diffusion section of docs/BENCHMARKS.md (between the diffusion-bench markers):
# the ablation (source / diffusion / single-stage / spline) and the DDIM step sweep, measured now
# with build/bench/diffusion_bench on the holdout split, plus the shipped model's training record.
# Usage: scripts/diffusion_bench.sh [BUILD_DIR] [extra diffusion_bench options, e.g. --sweep-edits 60]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
bench="$build/bench/diffusion_bench"
[ -x "$bench" ] || { echo "no $bench: build with libtorch first (cmake --build $build)" >&2; exit 1; }
out=$(mktemp)
trap 'rm -f "$out" "$out.md"' EXIT
{
  echo "<!-- diffusion-bench:begin (scripts/diffusion_bench.sh writes this section) -->"
  echo "Measured $(date -u +%Y-%m-%d) on $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs))."
  echo
  "$bench" "$@"
  echo
  echo "Training record of the shipped model (models/*.json):"
  echo
  /usr/bin/python3 - <<'PY'
import json
for role in ("root", "body"):
    m = json.load(open(f"models/{role}.json"))
    c, h = m["config"], m["history"]
    best = m.get("best", {})
    first, last = h[0], h[-1]
    print(f"- {role}: width {c['width']}, {c['layers']} layers, {m['steps']} steps of batch 64 in "
          f"{m['training_seconds'] / 60:.0f} min; holdout loss {first['holdout_loss']:.4f} at step {first['step']} -> "
          f"{last['holdout_loss']:.4f} at step {last['step']}; shipped: step {best.get('step', m['steps'])} "
          f"(holdout {best.get('holdout_loss', last['holdout_loss']):.4f})")
PY
  echo "<!-- diffusion-bench:end -->"
} >"$out"
/usr/bin/python3 - "$out" <<'PY'
import re, sys
section = open(sys.argv[1]).read()
doc = open("docs/BENCHMARKS.md").read()
pattern = re.compile(r"<!-- diffusion-bench:begin.*?<!-- diffusion-bench:end -->\n?", re.S)
if pattern.search(doc):
    doc = pattern.sub(lambda _: section, doc)
else:
    doc = doc.rstrip("\n") + "\n\n## Diffusion infill (`scripts/diffusion_bench.sh`)\n\n" + section
open("docs/BENCHMARKS.md", "w").write(doc)
PY
echo "updated docs/BENCHMARKS.md"
