#!/usr/bin/env bash
# The help a user meets first (tools/commands.cpp): `meo` and `meo help` list every command; for
# each one `meo help CMD`, `meo CMD --help` and `meo CMD -h` print its usage to stdout and exit 0;
# an unknown option prints the error and the usage to stderr and exits 2.
set -uo pipefail
meo=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "cli help test: FAILED: $*"; exit 1; }

"$meo" help >"$work/list" 2>"$work/err" || fail "meo help exited $?"
[ ! -s "$work/err" ] || fail "meo help wrote to stderr: $(cat "$work/err")"
# The commands, as `meo help` lists them (the indented lines under "commands:").
mapfile -t listed < <(sed -n '/^commands:/,/^$/p' "$work/list" | sed -n 's/^  \([a-z][a-z-]*\) .*/\1/p')
[ "${#listed[@]}" -ge 9 ] || fail "meo help lists ${#listed[@]} commands: $(cat "$work/list")"
for want in info convert render run query edit chat dataset train doctor help version; do
  printf '%s\n' "${listed[@]}" | grep -qx "$want" || fail "meo help does not list '$want'"
done
# A bare `meo` is a usage error with the same list.
"$meo" >"$work/out" 2>"$work/bare"
rc=$?
[ "$rc" = 2 ] || fail "bare meo exited $rc, not 2"
[ ! -s "$work/out" ] || fail "bare meo wrote to stdout"
cmp -s "$work/list" "$work/bare" || fail "bare meo and meo help differ"

checked=0
for cmd in "${listed[@]}"; do
  [ "$cmd" = help ] || [ "$cmd" = version ] && continue
  for form in "help $cmd" "$cmd --help" "$cmd -h"; do
    # shellcheck disable=SC2086
    "$meo" $form >"$work/out" 2>"$work/err"
    rc=$?
    [ "$rc" = 0 ] || fail "meo $form exited $rc: $(cat "$work/err")"
    [ ! -s "$work/err" ] || fail "meo $form wrote to stderr: $(cat "$work/err")"
    grep -q "^usage: meo $cmd " "$work/out" || fail "meo $form does not show 'usage: meo $cmd': $(head -3 "$work/out")"
    grep -q -- "--" "$work/out" || [ "$cmd" = info ] || fail "meo $form lists no options"
  done
  # --help after other arguments still asks for help, and runs nothing.
  "$meo" "$cmd" no-such-file.bvh --help >"$work/out" 2>"$work/err" || fail "meo $cmd FILE --help exited $?"
  grep -q "^usage: meo $cmd " "$work/out" || fail "meo $cmd FILE --help"
  # An unknown option: the error and the usage on stderr, nothing on stdout, exit 2. (train runs
  # meo-train, which exists only in builds with libtorch.)
  if [ "$cmd" != train ] || [ -x "$(dirname "$meo")/meo-train" ]; then
    "$meo" "$cmd" --no-such-option >"$work/out" 2>"$work/err"
    rc=$?
    [ "$rc" = 2 ] || fail "meo $cmd --no-such-option exited $rc"
    [ ! -s "$work/out" ] || fail "meo $cmd --no-such-option wrote to stdout: $(cat "$work/out")"
    grep -q "unknown option --no-such-option" "$work/err" || fail "meo $cmd: no error for the option: $(cat "$work/err")"
    grep -q "^usage: meo $cmd " "$work/err" || fail "meo $cmd --no-such-option shows no usage: $(cat "$work/err")"
  fi
  checked=$((checked + 1))
done

# meo edit without -o: one line naming the fix, exit 2, nothing run (the clip need not exist).
"$meo" edit clip.bvh "raise your right arm" out.glb >"$work/out" 2>"$work/err"
rc=$?
[ "$rc" = 2 ] || fail "meo edit with a positional output exited $rc"
[ "$(wc -l <"$work/err")" = 1 ] && grep -q 'needs -o: meo edit clip.bvh "raise your right arm" -o out.glb' "$work/err" \
  || fail "meo edit with a positional output: $(cat "$work/err")"
"$meo" edit clip.bvh "raise your right arm" >"$work/out" 2>"$work/err"
[ $? = 2 ] && [ "$(wc -l <"$work/err")" = 1 ] && grep -q "no output file: add -o" "$work/err" \
  || fail "meo edit without an output: $(cat "$work/err")"
"$meo" edit clip.bvh raise your arm >"$work/out" 2>"$work/err"
[ $? = 2 ] && grep -q "quote it" "$work/err" || fail "meo edit with an unquoted instruction: $(cat "$work/err")"

# Help for a command that does not exist: an error and the list, exit 2.
"$meo" help no-such-command >"$work/out" 2>"$work/err"
rc=$?
[ "$rc" = 2 ] || fail "meo help no-such-command exited $rc"
grep -q "no command 'no-such-command'" "$work/err" || fail "meo help no-such-command message"
"$meo" no-such-command >"$work/out" 2>"$work/err"
[ $? = 2 ] && grep -q "unknown command 'no-such-command'" "$work/err" || fail "unknown command"
# A wrong number of arguments prints the usage too.
"$meo" info >"$work/out" 2>"$work/err"
[ $? = 2 ] && grep -q "^usage: meo info " "$work/err" || fail "meo info without a file"
# The query help lists the joints and moments a program may name.
"$meo" query --help | grep -q "^moments: highest" || fail "meo query --help lists no moments"
echo "cli help test: ok ($checked commands)"
