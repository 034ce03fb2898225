#!/usr/bin/env bash
# scripts/setup.sh's profiles (docs/INSTALL.md, "The packages"): demo (what scripts/demo.sh uses)
# lists no test host, no libtorch and no node; build adds libtorch and node (three.js for meo view);
# test adds every host the tests run meo in.
# Also that demo.sh and test.sh ask for the profile they need. Usage: setup_profiles_test.sh REPO
set -uo pipefail
repo=$1
fail() { echo "setup profiles test: FAILED: $*"; exit 1; }
list() { "$repo/scripts/setup.sh" "$1" --print || fail "setup.sh $1 --print exited $?"; }
demo=" $(list demo) " build=" $(list build) " test=" $(list test) "
# The demo builds without the tests and the optional modules (scripts/demo.sh): none of their packages.
for p in blender chromium mono-mcs mono-runtime nodejs npm clang libtorch-dev python3-pytest libgtest-dev \
  libcurl4-openssl-dev libassimp-dev libcpp-httplib-dev python3 git; do
  [[ $demo != *" $p "* ]] || fail "the demo profile installs $p"
done
grep -q -- '-DMEO_BUILD_TESTS=OFF' "$repo/scripts/demo.sh" || fail "demo.sh configures the tests, which need GoogleTest"
grep -q -- '-DMEO_BUILD_TESTS=ON' "$repo/scripts/test.sh" || fail "test.sh does not turn the tests on over a demo build"
for p in libgtest-dev libcurl4-openssl-dev libassimp-dev python3-numpy; do
  [[ $build == *" $p "* ]] || fail "the build profile lacks $p"
done
for p in blender chromium mono-mcs mono-runtime clang python3-pytest; do
  [[ $build != *" $p "* ]] || fail "the build profile installs the test host $p"
done
for p in libtorch-dev libopenblas0-openmp nodejs; do
  [[ $build == *" $p "* ]] || fail "the build profile lacks $p"
done
# Every package of build is in test, and test has the hosts the host-labelled tests need.
for p in $build blender chromium mono-mcs mono-runtime nodejs clang python3-pytest python3-venv python3-wheel \
  python3-distributed; do
  [[ $test == *" $p "* ]] || fail "the test profile lacks $p"
done
for p in $demo; do [[ $build == *" $p "* ]] || fail "$p is in demo but not in build"; done
"$repo/scripts/setup.sh" bogus --print >/dev/null 2>&1 && fail "setup.sh accepted the profile 'bogus'"
grep -q '^scripts/setup.sh demo ' "$repo/scripts/demo.sh" || fail "demo.sh does not install the demo profile"
grep -q '^scripts/setup.sh test ' "$repo/scripts/test.sh" || fail "test.sh does not install the test profile"
echo "setup profiles test: ok"
