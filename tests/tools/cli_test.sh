#!/usr/bin/env bash
# The meo command line on real files: what users run first, and its errors.
set -euo pipefail
meo=$1 mocap=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "cli test: FAILED: $*"; exit 1; }

info=$("$meo" info "$mocap/cmu-daz/martial/03.bvh")
grep -q "rig          daz" <<<"$info" || fail "info does not name the daz rig"
grep -q "2750 at 120 fps" <<<"$info" || fail "info frame count / rate"
grep -q "left_wrist      lHand" <<<"$info" || fail "info mapping table"

"$meo" info "$mocap/cmu-daz/salsa/01.bvh" --input-fps 60 | grep -q "at 60 fps (--input-fps)" || fail "--input-fps"

"$meo" convert "$mocap/cmu-mb/01_01.bvh" "$work/c.bvh" --canonical --fps 20 >/dev/null
"$meo" info "$work/c.bvh" | grep -q "rig          smpl" || fail "canonical BVH is not recognised as the canonical body"
"$meo" info "$work/c.bvh" | grep -q "at 20 fps" || fail "converted frame rate"

"$meo" render "$mocap/cmu-daz/martial/03.bvh" "$work/c.bvh" -o "$work/p.png" --frames 4 >/dev/null
head -c 8 "$work/p.png" | od -An -c | grep -q "P   N   G" || fail "render did not write a PNG"

# Errors: non-zero exit and a message naming the problem; nothing written.
if "$meo" info /no/such.bvh 2>"$work/err"; then fail "missing file accepted"; fi
grep -q "/no/such.bvh: cannot open" "$work/err" || fail "missing-file message"
printf 'HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n0\n' >"$work/t.bvh"
if "$meo" convert "$work/t.bvh" "$work/out.bvh" 2>"$work/err"; then fail "truncated file accepted"; fi
grep -q "truncated" "$work/err" || fail "truncated-file message"
[ ! -e "$work/out.bvh" ] || fail "an output file was written for bad input"
if "$meo" render "$mocap/cmu-daz/standard.bvh" -o "$work/x.png" --frames zero 2>"$work/err"; then fail "bad --frames accepted"; fi
grep -q -- "--frames expects a number" "$work/err" || fail "bad-number message"
if "$meo" frobnicate 2>/dev/null; then fail "unknown command accepted"; fi
echo "cli test: ok"
