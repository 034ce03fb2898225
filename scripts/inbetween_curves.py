#!/usr/bin/env python3
"""Learning and data-scaling curves of residual in-betweener runs (docs/DIFFUSION.md, "Residual
in-betweener"), as Markdown tables, from the runs' inbetween.json sidecars.
Usage: /usr/bin/python3 scripts/inbetween_curves.py MAIN_RUN [FRACTION_RUN ...]"""
import json
import sys


def load(run):
    return json.load(open(run + "/inbetween.json"))


def learning(run):
    m = load(run)
    print("| step | train loss | train joint error: model / spline (m) | holdout loss | holdout joint error: model / spline (m) | holdout ratio |")
    print("|---|---|---|---|---|---|")
    for h in m["history"]:
        print("| %d | %.4f | %.4f / %.4f | %.4f | %.4f / %.4f | %.3f |" % (
            h["step"], h["loss"], h["position"], h["spline_position"], h["holdout_loss"],
            h["holdout_position"], h["holdout_spline_position"], h["holdout_ratio"]))
    print("\n%d steps, %.0f min of training; best holdout loss at step %d (ratio %.3f)\n" % (
        m["steps"], m["training_seconds"] / 60, m["best"]["step"], m["best"]["holdout_ratio"]))


def scaling(runs):
    print("| share of the train windows | windows | holdout ratio at the last step | lowest holdout ratio (step) | train ratio at the last step |")
    print("|---|---|---|---|---|")
    for run in runs:
        m = load(run)
        last = m["history"][-1]
        low = min(m["history"], key=lambda h: h["holdout_ratio"])
        print("| %.0f%% | %d | %.3f (step %d) | %.3f (%d) | %.3f |" % (
            100 * m["data"]["fraction"], m["data"]["windows"], last["holdout_ratio"], last["step"],
            low["holdout_ratio"], low["step"], last["position"] / last["spline_position"]))


if __name__ == "__main__":
    learning(sys.argv[1])
    if len(sys.argv) > 2:
        scaling(sys.argv[2:])
