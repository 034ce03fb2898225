#!/usr/bin/env bash
# Setup, configure, build and run every test: ctest (C++ unit and data tests, the C example, the
# strict-C header check, the install consumer, the CLI, the Python binding) and a bounded
# libFuzzer run of the BVH parser, the program parser, the model sidecar validator, the rig map
# reader and the glTF reader, then the suite under ASan and UBSan (scripts/sanitize.sh). Usage: scripts/test.sh [FUZZ_SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
fuzz_seconds=${1:-${MEO_FUZZ_SECONDS:-60}}

scripts/setup.sh test  # the build packages and every host the tests run meo in

# Everything, also over a build folder scripts/demo.sh configured with less.
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMEO_BUILD_TESTS=ON -DMEO_BUILD_BENCH=ON \
  -DMEO_WITH_TORCH=ON -DMEO_WITH_CURL=ON -DMEO_WITH_ASSIMP=ON -DMEO_CLI_BUILDS_MODULES=ON -DMEO_PCH=OFF
cmake --build build -j"$(nproc)"
(cd build && ctest --output-on-failure -j"$(nproc)")
tests/install/relocate_test.sh build . ../shared/data/mocap/cmu-cc/007_01.bvh  # a moved install prefix
# The Python package in a fresh venv (pip install, import from /, an in-memory edit, its tests).
bindings/python/tests/pip_install_test.sh build

# Fuzzing needs clang's libFuzzer: a separate build of the core only.
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DMEO_BUILD_FUZZERS=ON -DMEO_BUILD_TESTS=OFF -DMEO_BUILD_TOOLS=OFF \
  -DMEO_WITH_TORCH=OFF -DMEO_WITH_CURL=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target bvh_fuzz program_fuzz sidecar_fuzz rig_map_fuzz gltf_fuzz gltf_struct_fuzz fbx_fuzz
echo "fuzzing the BVH parser for ${fuzz_seconds} s"
(cd build-fuzz && ../tests/fuzz/run_fuzz.sh tests/fuzz/bvh_fuzz "$PWD/../../shared/data/mocap" "$fuzz_seconds")
echo "fuzzing the program parser for ${fuzz_seconds} s"
(cd build-fuzz && ../tests/fuzz/run_program_fuzz.sh tests/fuzz/program_fuzz "$fuzz_seconds")
echo "fuzzing the model sidecar validator for ${fuzz_seconds} s"
(cd build-fuzz && ../tests/fuzz/run_sidecar_fuzz.sh tests/fuzz/sidecar_fuzz "$PWD/../models" "$fuzz_seconds")
echo "fuzzing the rig map reader for ${fuzz_seconds} s"
(cd build-fuzz && ../tests/fuzz/run_rig_map_fuzz.sh tests/fuzz/rig_map_fuzz "$fuzz_seconds")
echo "fuzzing the glTF reader for ${fuzz_seconds} s"
(cd build-fuzz && ../tests/fuzz/run_gltf_fuzz.sh tests/fuzz/gltf_fuzz "$fuzz_seconds")
echo "fuzzing the glTF reader, structure-aware, for ${fuzz_seconds} s"
(cd build-fuzz && ../tests/fuzz/run_gltf_struct_fuzz.sh tests/fuzz/gltf_struct_fuzz "$fuzz_seconds")
echo "fuzzing the FBX reader for ${fuzz_seconds} s"
(cd build-fuzz && ../tests/fuzz/run_fbx_fuzz.sh tests/fuzz/fbx_fuzz "$fuzz_seconds")
if ls build-fuzz/crash-* >/dev/null 2>&1; then
  echo "fuzzer found a crash: build-fuzz/crash-*" >&2
  exit 1
fi

# The whole suite again under ASan and UBSan (docs/BENCHMARKS.md "Sanitizer stage").
scripts/sanitize.sh
echo "all tests passed"
