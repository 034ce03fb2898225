#!/usr/bin/env bash
# meo chat on a terminal (tools/line_reader.cpp): driven through a pseudo-terminal with script(1),
# the up arrow recalls the last instruction, which runs again; the history file ($MEO_HISTORY)
# keeps the lines and at most 1000 of them. Piped input keeps plain line reading, no history file.
set -uo pipefail
meo=$1 mocap=$2
command -v script >/dev/null || { echo "chat tty test: script(1) not installed"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "chat tty test: FAILED: $*"; exit 1; }
clip="$mocap/cmu-cc/002_01.bvh"
export MEO_HISTORY="$work/history"

# Keys as a user types them; a line typed before meo reads it waits in the terminal's queue.
(sleep 1; printf 'raise your left hand\r'; sleep 2; printf '\033[A\r'; sleep 2; printf ':history\r'; sleep 1
 printf ':quit\r'; sleep 3) |
  timeout 120 script -qfec "'$meo' chat '$clip' --quiet --infiller spline" /dev/null >"$work/out"
rc=$?
[ "$rc" = 0 ] || fail "meo chat on a pty exited $rc: $(tr -d '\r' <"$work/out")"
tr -d '\r' <"$work/out" >"$work/screen"
grep -q '^motion_2  "raise your left hand" on motion_1' "$work/screen" ||
  fail "the up arrow did not recall the instruction: $(cat "$work/screen")"
grep -q '^_HiStOrY_V2_' "$MEO_HISTORY" || fail "no history file at \$MEO_HISTORY"
[ "$(grep -c '^raise\\040your\\040left\\040hand$' "$MEO_HISTORY")" = 2 ] || fail "history: $(cat "$MEO_HISTORY")"

# The history is capped: an old file of 1200 lines keeps its last 1000 lines, the newest last.
{ echo _HiStOrY_V2_; for i in $(seq 1 1200); do echo "old\\040line\\040$i"; done; } >"$MEO_HISTORY"
(sleep 1; printf ':quit\r'; sleep 3) |
  timeout 120 script -qfec "'$meo' chat '$clip' --infiller spline" /dev/null >"$work/out" || fail "second chat"
[ "$(($(wc -l <"$MEO_HISTORY") - 1))" = 1000 ] || fail "history holds $(($(wc -l <"$MEO_HISTORY") - 1)) lines, not 1000"
[ "$(tail -n 1 "$MEO_HISTORY")" = ":quit" ] || fail "the newest line is not last: $(tail -n 2 "$MEO_HISTORY")"
grep -q 'old\\040line\\040201$' "$MEO_HISTORY" && fail "line 201 of 1200 was kept"
grep -q 'old\\040line\\040202$' "$MEO_HISTORY" || fail "line 202 of 1200 was dropped"

# Piped: plain reading (the escape sequence is just text), no history written.
rm -f "$MEO_HISTORY"
printf 'raise your left hand\n:history\n:quit\n' | "$meo" chat "$clip" --quiet --infiller spline >"$work/piped" ||
  fail "piped chat"
grep -q '^motion_1  "raise your left hand" on motion_0' "$work/piped" || fail "piped chat: $(cat "$work/piped")"
[ ! -e "$MEO_HISTORY" ] || fail "piped chat wrote a history file"
echo "chat tty test: ok"
