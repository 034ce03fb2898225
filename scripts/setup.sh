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
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
