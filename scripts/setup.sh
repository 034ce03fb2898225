#!/usr/bin/env bash
# Installs every Debian package meo needs to build, test and run. Idempotent: packages that are
# already installed are skipped, so a second run costs a few seconds.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  clang                      # libFuzzer targets (-fsanitize=fuzzer)
  libeigen3-dev nlohmann-json3-dev libspdlog-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcurl4-openssl-dev libcpp-httplib-dev
  libcairo2-dev
  libtorch-dev libopenblas0-openmp   # OpenBLAS: Debian's libtorch is ~15x slower on reference BLAS
  python3 python3-numpy python3-pytest
  python3-venv python3-distributed   # the fresh-venv pip test; meo.batch on a dask LocalCluster
  libtinygltf-dev libassimp-dev      # glTF 2.0 in and out; FBX in
  libedit-dev                        # line editing and history in `meo chat`
  blender                            # the Blender add-on test and Blender reading meo's glTF
  mono-mcs mono-runtime              # the C# binding, built and run in ctest
  chromium nodejs                    # the viewer and web editor tests (puppeteer-core drives it)
)
# The notes reader's language libraries, opened at run time with dlopen (docs/NATURAL_LANGUAGE.md,
# "The language libraries"); without them the rule translator reads notes as before.
packages+=(libhunspell-dev hunspell-en-us wordnet-base libstemmer-dev)
# npm comes with some nodejs builds (NodeSource's) and is its own Debian package otherwise.
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
else
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Node tools pinned in package.json / package-lock.json: three.js (bundled into `meo view` pages),
# puppeteer-core (drives the system Chromium; it must never download a browser), gltf-validator.
# Skipped when node_modules already matches the lock file.
cd "$(dirname "$0")/.."
if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  echo "setup: npm ci (three, puppeteer-core, gltf-validator)"
  PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error
fi
