#!/usr/bin/env bash
# SIGTERM or SIGINT while meo writes leaves no hidden temporary (.NAME.meo-XXXXXX) beside the
# target, and the process still ends by that signal (docs/LIMITS.md, "Files").
# Part 1 holds each temporary open with the test-only MEO_TEST_WRITE_PAUSE_MS, so the signal lands
# mid-write every time. Part 2 sends the signal during a real large write (a real clip upsampled
# with meo convert --fps, no pause) as soon as its temporary shows up.
set -euo pipefail
meo=$1 mocap=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "signal cleanup test: FAILED: $*"; exit 1; }
clip=$mocap/cmu-cc/002_01.bvh
temporaries() { find "$work" -name '.*.meo-*'; }

# Whether process $1 still runs (a finished child stays a zombie until waited for).
running() {
  local state
  state=$(cut -d' ' -f3 "/proc/$1/stat" 2>/dev/null) || return 1
  [ "$state" != Z ]
}

# Runs meo convert in the background with SIGINT and SIGTERM at their default (a background job of
# a script starts with SIGINT ignored, which meo rightly leaves alone), waits until its temporary
# exists, sends the signal and checks that no temporary is left. Returns 3 when the write ended
# before the signal landed in it. $1: the signal, $2: the output, then variables for meo.
interrupt_write() {
  local sig=$1 out=$2 pid rc=0
  shift 2
  env --default-signal=INT,TERM "$@" "$meo" convert "$clip" "$out" --fps 2000 >/dev/null 2>"$work/err" &
  pid=$!
  while running "$pid" && [ -z "$(temporaries)" ]; do :; done
  [ -n "$(temporaries)" ] && kill -s "$sig" "$pid" 2>/dev/null
  wait "$pid" || rc=$?
  [ -z "$(temporaries)" ] || fail "SIG$sig left $(temporaries | xargs -n1 basename)"
  if [ "$rc" -eq 0 ] || [ -e "$out" ]; then return 3; fi  # the signal came after the write
  [ "$rc" -eq $((128 + $(kill -l "$sig"))) ] || fail "SIG$sig: exit status $rc, not 128 + SIG$sig ($(cat "$work/err"))"
  return 0
}

for sig in TERM INT; do
  interrupt_write "$sig" "$work/paused_$sig.bvh" MEO_TEST_WRITE_PAUSE_MS=60000 ||
    fail "SIG$sig: the paused write was not interrupted"
done

# Without the pause: the 14 MB write is short, so try a few times until the signal lands in it.
landed=0
for try in $(seq 10); do
  if interrupt_write TERM "$work/real_$try.bvh"; then
    landed=$try
    break
  fi
  rm -f "$work/real_$try.bvh"
done
[ "$landed" -gt 0 ] || fail "SIGTERM never landed during a real write in 10 tries"
echo "real write interrupted on try $landed"

# And a write that is not interrupted still leaves only its target.
"$meo" convert "$clip" "$work/whole.bvh" --fps 240 >/dev/null
[ -s "$work/whole.bvh" ] && [ -z "$(temporaries)" ] || fail "an uninterrupted write"
echo "signal cleanup test: ok"
