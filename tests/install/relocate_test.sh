#!/usr/bin/env bash
# The moved-prefix test (docs/INSTALL.md, "Installing the build"): installs the build tree into a
# prefix P, moves P to Q, then as a host would, with nothing pointing at Q but the build tools:
#   (a) builds the consumers with pkg-config (PKG_CONFIG_PATH=Q/<libdir>/pkgconfig, no
#       --define-prefix) and runs them with LD_LIBRARY_PATH;
#   (b) builds them with find_package(meo) (CMAKE_PREFIX_PATH=Q) and runs them (CMake's rpath);
#   (c) runs an edit through the installed library with infiller "diffusion" ("auto", the default,
#       is the spline) and no MEO_MODEL_DIR: its report must say "infiller": "diffusion", with the
#       model loaded from Q/share/meo/models
#       (not from the source tree, which the library also knows) and no spline fallback warning.
# Also checks that meo.pc and the CMake package name no absolute path of P, the build or the
# source tree, and that the docs are under Q/share/doc/meo.
# Usage: relocate_test.sh BUILD_DIR SOURCE_DIR CLIP.bvh
set -euo pipefail
build_dir=$(realpath "$1") source_dir=$(realpath "$2") bvh=$3
fail() {
  echo "relocate test: FAIL: $*" >&2
  exit 1
}
[[ -f $bvh ]] || fail "no clip at $bvh"
work=$(realpath "$(mktemp -d)")
trap 'rm -rf "$work"' EXIT
unset MEO_MODEL_DIR MEO_LIBRARY

cmake --install "$build_dir" --prefix "$work/P" >/dev/null
mv "$work/P" "$work/Q"
Q=$work/Q
lib=$(find "$Q" -name 'libmeo.so' | head -1)
[[ -n $lib ]] || fail "no libmeo.so under the installed prefix"
libdir=$(dirname "$lib")
# Every module the build made is installed beside libmeo.so, where libmeo looks for it.
for m in "$build_dir"/lib/libmeo_*.so; do
  [[ -f $m ]] || continue
  [[ -f $libdir/$(basename "$m") ]] || fail "the module $(basename "$m") is not installed beside $lib"
done
pc=$(find "$Q" -name meo.pc | head -1)
[[ -n $pc ]] || fail "no meo.pc under the installed prefix"
config_dir=$(dirname "$(find "$Q" -name meoConfig.cmake | head -1)")

# Nothing installed for a consumer may name where it was built or first installed.
for f in "$pc" "$config_dir"/*.cmake; do
  for p in "$work/P" "$build_dir" "$source_dir"; do
    if grep -qF "$p" "$f"; then fail "$f names $p: $(grep -nF "$p" "$f" | head -1)"; fi
  done
done
grep -q '^prefix=\${pcfiledir}' "$pc" || fail "$pc: prefix is not relative to the file: $(grep '^prefix=' "$pc")"
grep -q '_IMPORT_PREFIX' "$config_dir/meoTargets.cmake" || fail "meoTargets.cmake does not use _IMPORT_PREFIX"
for d in README.md docs/DIFFUSION.md docs/BENCHMARKS.md docs/diffusion/kick_higher.png; do
  [[ -f $Q/share/doc/meo/$d ]] || fail "the docs are not installed: no $Q/share/doc/meo/$d"
done

# (a) pkg-config.
pc_path=$(dirname "$pc")
flags=$(PKG_CONFIG_PATH="$pc_path" pkg-config --cflags --libs meo) || fail "pkg-config cannot read $pc"
for c in main edit; do
  # shellcheck disable=SC2086
  cc -std=c99 -Wall -Werror "$source_dir/tests/install/consumer/$c.c" -o "$work/pc_$c" $flags ||
    fail "the pkg-config consumer $c.c does not build with: $flags"
done
LD_LIBRARY_PATH="$libdir" "$work/pc_main" "$bvh" >/dev/null || fail "the pkg-config consumer did not run"

# (b) find_package(meo).
cmake -S "$source_dir/tests/install/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$Q" >/dev/null ||
  fail "find_package(meo) with CMAKE_PREFIX_PATH=$Q failed"
cmake --build "$work/consumer" >/dev/null || fail "the find_package consumer does not build"
"$work/consumer/consumer" "$bvh" >/dev/null || fail "the find_package consumer did not run"
linked=$(ldd "$work/consumer/edit_consumer")
grep -qF "=> $libdir/libmeo.so" <<<"$linked" ||
  fail "the find_package consumer does not load $libdir/libmeo.so: $(grep meo <<<"$linked")"

# (c) An edit through the moved library, by both consumers.
models=$Q/share/meo/models
[[ -f $models/root.json ]] || fail "the installed prefix holds no model ($models/root.json); was meo built with libtorch?"
check_edit() {  # NAME, then the command
  local name=$1
  shift
  "$@" "$bvh" diffusion >"$work/$name.json" 2>"$work/$name.log" || fail "$name: the edit failed: $(cat "$work/$name.log")"
  if grep -q 'diffusion infill unavailable' "$work/$name.log"; then
    fail "$name: the installed library fell back to the spline: $(grep 'unavailable' "$work/$name.log")"
  fi
  local infiller
  infiller=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1])).get("infiller", "(missing)"))' \
    "$work/$name.json") || fail "$name: the edit report is not JSON"
  [[ $infiller == diffusion ]] || fail "$name: the edit report says \"infiller\": \"$infiller\", not \"diffusion\""
  grep -qxF "meo log 1: diffusion model: $models" "$work/$name.log" ||
    fail "$name: the model was not loaded from the moved prefix ($models): $(grep 'diffusion model' "$work/$name.log" || echo 'no model line')"
  echo "relocate test: $name: \"infiller\": \"diffusion\", model from $models"
}
check_edit pkg-config env LD_LIBRARY_PATH="$libdir" "$work/pc_edit"
check_edit find_package "$work/consumer/edit_consumer"

# The check can fail: with Q's model moved aside the library must not claim Q's folder, and an
# explicit MEO_MODEL_DIR without a model is a clear error naming it.
mv "$models" "$models.aside"
"$work/consumer/edit_consumer" "$bvh" diffusion >/dev/null 2>"$work/aside.log" || true
if grep -qxF "meo log 1: diffusion model: $models" "$work/aside.log"; then
  fail "the library claims $models after it was moved aside"
fi
mv "$models.aside" "$models"
if MEO_MODEL_DIR="$work/none" "$work/consumer/edit_consumer" "$bvh" diffusion >/dev/null 2>"$work/none.log"; then
  fail "MEO_MODEL_DIR=$work/none (no model) did not fail with infiller diffusion"
fi
grep -qF "$work/none" "$work/none.log" || fail "the error does not name MEO_MODEL_DIR's folder: $(cat "$work/none.log")"
# (d) The installed meo program runs on the moved libmeo.so (which holds the core its modules link),
# finding its modules beside it and the model in Q/share/meo/models.
if [[ -x $Q/bin/meo ]]; then
  linked=$(ldd "$Q/bin/meo")
  loaded=$(awk '$1 == "libmeo.so.0" {print $3}' <<<"$linked")
  [[ -n $loaded && $(realpath "$loaded") == $(realpath "$libdir/libmeo.so.0") ]] ||
    fail "the moved meo does not load $libdir/libmeo.so.0: $(grep meo <<<"$linked" || echo 'no libmeo')"
  "$Q/bin/meo" doctor >"$work/doctor.txt" 2>&1 || true
  for want in "$libdir/libmeo_diffusion.so" "diffusion model   $models "; do
    grep -qF "$want" "$work/doctor.txt" || fail "meo doctor from the moved prefix does not report $want: $(cat "$work/doctor.txt")"
  done
  "$Q/bin/meo" edit "$bvh" "raise your arms" --infiller diffusion -o "$work/cli.bvh" --report "$work/cli.json" \
    >"$work/cli.log" 2>&1 || fail "the moved meo edit failed: $(cat "$work/cli.log")"
  grep -q '"infiller": "diffusion"' "$work/cli.json" || fail "the moved meo edit did not use the diffusion infill"
  echo "relocate test: the moved meo loads $libdir/libmeo.so, its modules and $models"
fi
echo "relocate test: a moved prefix builds with pkg-config and find_package and edits with its own model"
