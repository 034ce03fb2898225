#!/usr/bin/env bash
# No function over 80 lines in src/, capi/ and tools/ (C++), counted by Universal Ctags from a
# function's first line to its closing brace (a lambda counts toward the function holding it), except
# the data tables listed below, each with its reason. A listed table that is no longer over 80 lines
# fails too, so the list stays true. Usage: function_length_test.sh REPO. Exit 77 without ctags.
set -uo pipefail
repo=$1
limit=80
fail() { echo "function length test: FAILED: $*"; exit 1; }

# file function: why it is one long function (a table, read top to bottom).
allowed="
src/core/rig/rig_map.cpp make_builtins: the built-in rig maps, one entry per rig and joint
"

if ! command -v ctags >/dev/null 2>&1 || ! ctags --version 2>/dev/null | grep -q "Universal Ctags"; then
  echo "SKIP: Universal Ctags is not installed"
  exit 77
fi
cd "$repo" || fail "no repository at $repo"
tags=$(ctags --fields=+neK --kinds-C++=f -o - -R --languages=C++ src capi tools) || fail "ctags failed"
# "LENGTH FILE FUNCTION" for each function longer than the limit.
long=$(awk -F'\t' -v limit="$limit" '{
  n = ""; e = ""; k = "";
  for (i = 4; i <= NF; i++) {
    if ($i ~ /^line:/) n = substr($i, 6);
    if ($i ~ /^end:/) e = substr($i, 5);
    if ($i == "function") k = $i;
  }
  if (k != "" && n != "" && e != "" && e - n + 1 > limit) print e - n + 1, $2, $1
}' <<<"$tags" | sort -rn)
[ -n "$tags" ] || fail "ctags found no functions"

errors=0
while read -r len file fn; do
  [ -n "$len" ] || continue
  if ! grep -q "^$file $fn:" <<<"$allowed"; then
    echo "  $file: $fn() is $len lines (the limit is $limit); split it by meaning"
    errors=$((errors + 1))
  fi
done <<<"$long"
while IFS= read -r entry; do
  [ -n "$entry" ] || continue
  file=${entry%% *} rest=${entry#* } fn=${rest%%:*}
  if ! grep -q " $file $fn\$" <<<"$long"; then
    echo "  $file: $fn() is listed as a long data table but is not over $limit lines; remove it from the list"
    errors=$((errors + 1))
  fi
done <<<"$allowed"
[ "$errors" -eq 0 ] || fail "$errors problem(s) above"
echo "function length test: ok ($(grep -c . <<<"$long") listed data tables over $limit lines, none else)"
