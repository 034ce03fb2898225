#!/usr/bin/env bash
# How `meo` links (docs/ARCHITECTURE.md, "The command line"): the program itself loads only the C++
# runtime, and the commands that need cairo, cpp-httplib/OpenSSL or libedit bring them in their CLI
# modules (libmeo_cli_render.so, libmeo_cli_web.so, libmeo_cli_chat.so), opened when they run. A
# missing module is a clear error that names the command and the file, not a crash.
set -uo pipefail
meo=$1
mocap=$2
lib=$(dirname "$meo")/../lib
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "cli link test: FAILED: $*"; exit 1; }
clip=$mocap/cmu-cc/007_01.bvh

ldd "$meo" >"$work/ldd" || fail "ldd $meo failed"
heavy='cairo|pixman|fontconfig|freetype|png|libX|xcb|ssl|crypto|httplib|brotli|libedit|tinfo|libbsd|libz\.'
if grep -Eq "$heavy" "$work/ldd"; then fail "meo links $(grep -E "$heavy" "$work/ldd" | awk '{print $1}' | tr '\n' ' ')"; fi
# The sanitizer stage's runtimes (libasan, libubsan) are the build's, not meo's: not counted.
count=$(grep '=>' "$work/ldd" | grep -Evc 'lib(a|ub|t|l)san\.')
[ "$count" -le 5 ] || fail "meo links $count libraries: $(awk '{print $1}' "$work/ldd" | tr '\n' ' ')"

# Each module carries what its commands need.
for pair in render:cairo web:httplib chat:cairo; do
  m=$lib/libmeo_cli_${pair%%:*}.so
  [ -f "$m" ] || fail "no $m"
  ldd "$m" >"$work/mldd" || fail "ldd $m failed"
  grep -q "${pair#*:}" "$work/mldd" || fail "$m does not link ${pair#*:}"
done

# The commands run from their modules.
"$meo" render "$clip" -o "$work/r.png" --frames 2 >"$work/out" 2>&1 || fail "meo render: $(cat "$work/out")"
[ -s "$work/r.png" ] || fail "meo render wrote no picture"
"$meo" view "$clip" -o "$work/v.html" >"$work/out" 2>&1 || fail "meo view: $(cat "$work/out")"
grep -q "<html" "$work/v.html" || fail "meo view wrote no page"

# Without its module a command says which file is missing; the core commands need none.
MEO_MODULE_DIR=$work/none "$meo" render "$clip" -o "$work/r2.png" >"$work/out" 2>"$work/err"
rc=$?
[ "$rc" = 1 ] || fail "render without its module exited $rc, not 1"
grep -q "libmeo_cli_render.so" "$work/err" || fail "render without its module said: $(cat "$work/err")"
[ ! -e "$work/r2.png" ] || fail "render without its module wrote a file"
MEO_MODULE_DIR=$work/none "$meo" edit "$clip" "raise your right hand" -o "$work/e.bvh" --infiller spline --quiet \
  >"$work/out" 2>&1 || fail "edit without the CLI modules: $(cat "$work/out")"
[ -s "$work/e.bvh" ] || fail "edit wrote nothing"
echo "cli link test: ok ($count libraries)"
