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
    best = m.get("shipped", m.get("best", {}))
    print(f"- {role}: width {c['width']}, {c['layers']} layers, dropout {c.get('dropout', 0)}, {m['steps']} steps of "
          f"batch 64 in {m['training_seconds'] / 60:.0f} min in all; shipped: step {best.get('step', m['steps'])} "
          f"(holdout {best.get('holdout_loss', h[-1]['holdout_loss']):.4f}, {m.get('loss', 'l2')} loss)")
    # Phases: each change of guides, data, loss or root inputs restarts what the holdout loss means.
    cuts = {0: "first training (l2 loss, linear-interpolation guides)"}
    if "guide_change_at_step" in m:
        cuts[m["guide_change_at_step"]] = "guides: half interpolations, half displaced real motion"
    if "fine_tune" in m:
        cuts[m["fine_tune"]["from_step"]] = "fine-tuning: " + m["fine_tune"]["changes"]
    if "loss_change_at_step" in m:
        cuts[m["loss_change_at_step"]] = "loss: l1 (absolute error in the motion's units)"
    if "root_guess_from_step" in m:
        cuts[m["root_guess_from_step"]] = "a guessed root on unknown frames in 60% of windows"
    if "limb_share_from_step" in m:
        cuts[m["limb_share_from_step"]] = (f"limb masks: in {m['limb_share']:.0%} of windows only some limbs "
                                           "edited, the others known")
    starts = sorted(cuts)
    for i, s in enumerate(starts):
        end = starts[i + 1] if i + 1 < len(starts) else 10**9
        part = [e for e in h if s < e["step"] <= end]
        if not part:
            continue
        low = min(part, key=lambda e: e["holdout_loss"])
        print(f"  - steps {s}-{part[-1]['step']}, {cuts[s]}: holdout {part[0]['holdout_loss']:.4f} -> "
              f"{part[-1]['holdout_loss']:.4f} (lowest {low['holdout_loss']:.4f} at {low['step']})")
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
