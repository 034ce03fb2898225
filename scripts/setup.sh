#!/usr/bin/env bash
# Installs the Debian packages meo needs. Usage: scripts/setup.sh [demo|build|test] [--print]
#   demo  (scripts/demo.sh): only what the demo builds and runs: the compilers, cmake, the core's
#         header libraries, cairo and the notes reader's language libraries (the offline rules and
#         the spline infill). No libtorch, libcurl, Assimp, GoogleTest, Python or node: the demo's
#         build leaves the tests and those modules out, and meo view and meo serve refuse to run (no
#         three.js), each saying so.
#   build (the default; a plain build): what building and running every part of meo needs: the
#         compilers, the libraries it links or loads (libtorch, libcurl, Assimp, cairo), the Python
#         the binding runs on, and node with the pinned npm tools (three.js for meo view).
#   test  (scripts/test.sh, and so CI): build, plus the hosts the tests run meo in: Blender,
#         Chromium, mono, clang's libFuzzer, pytest, venv and wheel, dask.
#   --print  lists the profile's packages, one line, and installs nothing.
# Idempotent: packages already installed are skipped, so a second run costs a second or two.
# Measured times per profile: docs/BENCHMARKS.md, "Installing the packages".
set -euo pipefail
profile=build
print=0
for a in "$@"; do
  case "$a" in
    demo | build | test) profile=$a ;;
    --print) print=1 ;;
    *)
      echo "usage: scripts/setup.sh [demo|build|test] [--print]" >&2
      exit 2
      ;;
  esac
done

# What the demo builds and runs: the core, the CLI and its chat module (the session's picture is
# drawn with cairo), configured by scripts/demo.sh without the tests and the optional modules.
packages=(
  build-essential cmake pkg-config
  libeigen3-dev nlohmann-json3-dev
  libtinygltf-dev                    # glTF 2.0 in and out
  libcairo2-dev                      # meo render's filmstrips, and :strip in meo chat
)
if [ "$profile" != demo ]; then
  packages+=(
    git
    libgtest-dev libgmock-dev        # `cmake -S . -B build` configures the tests too
    libcurl4-openssl-dev libcpp-httplib-dev   # the LLM client module; meo serve
    libassimp-dev                    # FBX in (a module)
    libedit-dev                      # line editing and history in `meo chat`
    python3 python3-numpy            # the Python binding
  )
fi
# The notes reader's language libraries, opened at run time with dlopen (docs/NATURAL_LANGUAGE.md,
# "The language libraries"); without them the rule translator reads notes as before. Every profile:
# the demo's edits read notes too.
packages+=(libhunspell-dev hunspell-en-us wordnet-base libstemmer-dev liblink-grammar5 link-grammar-dictionaries-en)
if [ "$profile" != demo ]; then
  # The learned infill's module and meo train: 244 MB of the build profile's download on a fresh
  # Debian 12 (docs/BENCHMARKS.md, "Installing the packages").
  packages+=(libtorch-dev libopenblas0-openmp)  # OpenBLAS: Debian's libtorch is ~15x slower on reference BLAS
  packages+=(nodejs)                            # npm ci: three.js, bundled into meo view and meo serve
  # npm comes with some nodejs builds (NodeSource's) and is its own Debian package otherwise.
  command -v npm >/dev/null 2>&1 || packages+=(npm)
fi
if [ "$profile" = test ]; then
  packages+=(
    clang                            # libFuzzer targets (-fsanitize=fuzzer)
    libspdlog-dev libbenchmark-dev
    python3-pytest
    python3-venv python3-wheel       # the fresh-venv pip test (without python3-wheel: "invalid command 'bdist_wheel'")
    python3-distributed              # meo.batch on a dask LocalCluster
    blender                          # the Blender add-on test and Blender reading meo's glTF
    mono-mcs mono-runtime            # the C# binding, built and run in ctest
    chromium                         # the viewer and web editor tests (puppeteer-core drives it)
  )
fi

if [ "$print" -eq 1 ]; then
  echo "${packages[*]}"
  exit 0
fi
echo "setup ($profile): ${packages[*]}"

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup ($profile): all ${#packages[@]} packages already installed"
else
  echo "setup ($profile): installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Node tools pinned in package.json / package-lock.json: three.js (bundled into `meo view` pages by esbuild),
# puppeteer-core (drives the system Chromium; it must never download a browser), gltf-validator.
# Skipped when node_modules already matches the lock file. Without three.js (the demo profile),
# meo view and meo serve build but refuse to run, saying so (`meo doctor` lists it).
[ "$profile" != demo ] || exit 0
cd "$(dirname "$0")/.."
if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  echo "setup: npm ci (three, esbuild, puppeteer-core, gltf-validator)"
  PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error
fi
