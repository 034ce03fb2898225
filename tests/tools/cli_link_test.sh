#!/usr/bin/env bash
# How `meo` links (docs/ARCHITECTURE.md, "The command line"): the program itself loads libmeo.so (the
# core) and the C++ runtime, and the commands that need cairo, cpp-httplib/OpenSSL or libedit bring them in their CLI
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
[ "$count" -le 6 ] || fail "meo links $count libraries: $(awk '{print $1}' "$work/ldd" | tr '\n' ' ')"
core=$(realpath "$lib/libmeo.so")
grep -q "libmeo.so.0 => $(realpath -s "$lib")/libmeo.so.0\|libmeo.so.0 => .*/lib/libmeo.so.0" "$work/ldd" ||
  fail "meo does not load libmeo.so from $lib: $(grep meo "$work/ldd" || echo 'no libmeo')"

# One core in the process (docs/ARCHITECTURE.md, "Modules"): every module, and every CLI module, needs
# libmeo.so and holds no copy of the core's code (the log sink, the limits, the program parser).
nm -C "$core" >"$work/nm" || fail "nm $core failed"
grep -Eq ' T meo::set_log_sink\(' "$work/nm" || fail "$core does not define the core's log sink"
for m in "$lib"/libmeo_*.so; do
  readelf -d "$m" | grep -q 'NEEDED.*\[libmeo\.so\.0\]' || fail "$m does not link libmeo.so: $(readelf -d "$m" | grep NEEDED)"
  nm -C "$m" >"$work/nm" || fail "nm $m failed"
  if grep -Eq ' [Tt] meo::(set_log_sink|limits|program::parse_program)\(' "$work/nm"; then
    fail "$m carries its own copy of the core: $(grep -E ' [Tt] meo::(set_log_sink|limits|program::parse_program)\(' "$work/nm" | head -3)"
  fi
done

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
