#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, then builds and runs an outside consumer
# against it twice: through the meo::meo CMake package and through pkg-config.
set -euo pipefail
build_dir=$1 source_dir=$2 bvh=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$source_dir/tests/install/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
libdir=$(dirname "$(find "$work/prefix" -name 'libmeo.so' | head -1)")
LD_LIBRARY_PATH="$libdir" "$work/consumer/consumer" "$bvh"
pc_dir=$(dirname "$(find "$work/prefix" -name meo.pc | head -1)")
# shellcheck disable=SC2046
cc -std=c99 -Wall -Werror "$source_dir/tests/install/consumer/main.c" -o "$work/consumer_pc" \
  $(PKG_CONFIG_PATH="$pc_dir" pkg-config --define-prefix --cflags --libs meo)
LD_LIBRARY_PATH="$libdir" "$work/consumer_pc" "$bvh"
echo "install test: CMake package and pkg-config consumers both ran"
