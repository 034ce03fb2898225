#!/usr/bin/env bash
# Runs the program parser fuzzer for a bounded time from a few seed programs (in a temporary corpus).
# Usage: run_program_fuzz.sh FUZZER SECONDS
set -euo pipefail
fuzzer=$1 seconds=${2:-30}
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
cat >"$corpus/rotate" <<'P'
def edit():
    # kick higher
    load_motion("motion_0")
    do_rotate("right_hip", "flex", when_joint("right_foot", "highest", is_verb=True), amount="a_lot")
    save_motion("motion_1")
P
cat >"$corpus/fence" <<'P'
Here is the program:
```python
def edit():
    t = after_joint("right_foot", "touches_ground")
    load_motion("motion_1")
    do_relative_translate("left_hand", "head", "in_front", t, at_global_moment("end_of_motion"))
    do_fix_joint("left_foot", "ground", at_frame(3), at_frame(40))
    do_change_speed("pause", get_current_frame())
    save_motion("motion_2")
```
P
printf '{"format":"meo-program","version":1,"load":"motion_0","save":"motion_1","ops":[{"op":"translate","joint":"waist","direction":"down","time":{"fn":"at_global_moment","moment":"entire_motion"}}]}' >"$corpus/json"
"$fuzzer" "$corpus" -max_total_time="$seconds" -max_len=8192 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 2>&1 | tail -n 15
