#!/usr/bin/env bash
# meo doctor (tools/cmd_doctor.cpp; docs/INSTALL.md, "meo doctor"): what it finds in this build, and
# what it says when a part is missing or broken, each made so here: Blender and Chromium off PATH,
# an empty or a damaged module folder, an empty model folder, LLM settings with a secret in the URL,
# and rig maps with and without every required joint.
# Usage: doctor_test.sh MEO
set -uo pipefail
meo=$1
lib=$(cd "$(dirname "$meo")/../lib" && pwd -P)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "doctor test: FAILED: $*"; exit 1; }
# doctor [NAME=VALUE...] [ARG...]: meo doctor ARG... under `env -i` with those variables; its output
# in $work/out, its exit status in $rc.
doctor() {
  local vars=()
  while [ $# -gt 0 ] && [[ $1 == *=* ]]; do vars+=("$1"); shift; done
  env -i HOME="$work" "${vars[@]}" "$meo" doctor "$@" >"$work/out" 2>&1
  rc=$?
}
has() { grep -Eq "$1" "$work/out" || fail "$2: no line matching '$1' in: $(cat "$work/out")"; }

# No Blender, no Chromium: PATH holds neither; each says so and what it is needed for.
doctor PATH=/nonexistent
[ "$rc" = 0 ] || fail "plain doctor exited $rc: $(cat "$work/out")"
version=$("$meo" --version) || fail "meo --version exited $?"
[[ $version =~ ^meo\ [0-9]+\.[0-9]+\.[0-9]+$ ]] || fail "meo --version printed '$version'"
has "^meo doctor: $version at " "the header, with the version meo --version prints"
has '^missing  Blender +not on PATH and MEO_BLENDER not set; needed for the Blender add-on' "no Blender"
has 'fix: apt-get install blender \(scripts/setup.sh test\), or set MEO_BLENDER' "Blender's fix"
has '^missing  Chromium +not on PATH and MEO_CHROMIUM not set; needed for the browser tests' "no Chromium"
has '^missing  LLM settings +MEO_LLM_BASE_URL not set' "no LLM settings"
has '^found    rig maps +built in: cc, daz, cmu31, bandai, mixamo, smpl' "the rig maps"
has 'must name every one of: pelvis, left_hip, right_hip, .*head' "the required joints"
# What this build made, found where the command looks (the library folder beside bin/).
has "^found    libmeo.so +$lib/libmeo.so \(meo [0-9]" "the library"
for m in fbx:FBX llm:LLM diffusion:diffusion; do
  if [ -f "$lib/libmeo_${m%%:*}.so" ]; then
    has "^found    ${m#*:} module +$lib/libmeo_${m%%:*}.so: for " "the ${m#*:} module"
  else
    has "^missing  ${m#*:} module" "the ${m#*:} module this build did not make"
  fi
done
if [ -f "$lib/libmeo_diffusion.so" ]; then has '^found    diffusion model ' "the source tree's model"; fi

# The notes reader's language libraries: found where their packages are (scripts/setup.sh installs
# them), and each missing, with its package, under MEO_NLP=off.
if [ -f /usr/share/wordnet/data.noun ]; then
  has '^found    WordNet +WordNet 3.0 in /usr/share/wordnet: for reading notes' "WordNet"
fi
if [ -f /usr/share/hunspell/en_US.dic ] && ls /usr/lib/*/libhunspell-1.7.so.0 >/dev/null 2>&1; then
  has '^found    hunspell +libhunspell-1.7.so.0 with the en_US dictionary: for reading notes' "hunspell"
fi
doctor PATH=/nonexistent MEO_NLP=off
[ "$rc" = 0 ] || fail "doctor with MEO_NLP=off exited $rc"
has '^missing  hunspell +.* not loaded \(MEO_NLP=off turns them off\); needed for reading notes' "hunspell off"
has 'fix: apt-get install libhunspell-1.7-0 hunspell-en-us \(scripts/setup.sh\)' "hunspell's fix"
has '^missing  Snowball +libstemmer.so.0d \(English\) not loaded' "Snowball off"
has 'fix: apt-get install wordnet-base \(scripts/setup.sh\)' "WordNet's fix"

# Blender and Chromium found: on PATH, or named by MEO_BLENDER; a MEO_BLENDER that is no program.
mkdir "$work/bin"
printf '#!/bin/sh\nexit 0\n' >"$work/bin/blender" && cp "$work/bin/blender" "$work/bin/chromium"
chmod +x "$work/bin/blender" "$work/bin/chromium"
doctor PATH="$work/bin"
has "^found    Blender +$work/bin/blender: for the Blender add-on" "Blender on PATH"
has "^found    Chromium +$work/bin/chromium: for the browser tests" "Chromium on PATH"
doctor PATH=/nonexistent MEO_BLENDER="$work/bin/blender"
has "^found    Blender +$work/bin/blender: for " "MEO_BLENDER"
doctor PATH="$work/bin" MEO_BLENDER=/no/such/blender
has '^missing  Blender +MEO_BLENDER=/no/such/blender is not a program; needed for' "a bad MEO_BLENDER"

# An empty module folder: every module missing, with the fix; nothing broken, so exit 0.
mkdir "$work/modules"
doctor PATH=/nonexistent MEO_MODULE_DIR="$work/modules"
[ "$rc" = 0 ] || fail "doctor with no modules exited $rc"
has "^missing  FBX module +libmeo_fbx.so not in $work/modules; needed for reading .fbx files" "no FBX module"
has 'fix: install libassimp-dev \(scripts/setup.sh\), configure again .*MEO_MODULE_DIR' "the FBX fix"
has '^missing  diffusion model +not looked for: the diffusion module is missing' "no model without the module"
# A damaged module: broken, exit 1.
echo "not an ELF file" >"$work/modules/libmeo_fbx.so"
doctor PATH=/nonexistent MEO_MODULE_DIR="$work/modules"
[ "$rc" = 1 ] || fail "doctor with a damaged module exited $rc, not 1"
has "^broken   FBX module +.*$work/modules/libmeo_fbx.so: cannot be loaded" "a damaged module"

# A model folder without a model: broken (it is what the diffusion infill would load).
if [ -f "$lib/libmeo_diffusion.so" ]; then
  mkdir "$work/nomodel"
  doctor PATH=/nonexistent MEO_MODEL_DIR="$work/nomodel"
  [ "$rc" = 1 ] || fail "doctor with an empty MEO_MODEL_DIR exited $rc"
  has "^broken   diffusion model +.*$work/nomodel" "an empty model folder"
fi

# LLM settings: the scheme and host only, never the user name, password, path or key.
doctor PATH=/nonexistent MEO_LLM_BASE_URL="https://alice:hunter2@llm.example.com:8443/v1/secretpath" \
  MEO_LLM_MODEL=qwen MEO_LLM_API_KEY=sk-topsecret
has '^found    LLM settings +https://llm.example.com:8443, model qwen, MEO_LLM_API_KEY set' "LLM settings"
! grep -Eq 'hunter2|alice|secretpath|topsecret' "$work/out" || fail "a secret was printed: $(cat "$work/out")"

# Rig maps: one naming every required joint is found; one without the head and the wrists is broken.
joints='"pelvis":"Hips","left_hip":"LH","right_hip":"RH","left_knee":"LK","right_knee":"RK",
 "left_ankle":"LA","right_ankle":"RA","neck":"Neck","left_shoulder":"LS","right_shoulder":"RS",
 "left_elbow":"LE","right_elbow":"RE"'
echo "{\"format\":\"meo-rig-map\",\"version\":1,\"name\":\"full\",\"joints\":{$joints,
 \"head\":\"Head\",\"left_wrist\":\"LW\",\"right_wrist\":\"RW\"}}" >"$work/full.json"
echo "{\"format\":\"meo-rig-map\",\"version\":1,\"name\":\"short\",\"joints\":{$joints}}" >"$work/short.json"
doctor PATH=/nonexistent --rig "$work/full.json"
[ "$rc" = 0 ] || fail "doctor --rig full.json exited $rc: $(cat "$work/out")"
has "^found    rig map +$work/full.json \('full', every required joint named\)" "a full rig map"
doctor PATH=/nonexistent --rig "$work/short.json"
[ "$rc" = 1 ] || fail "doctor --rig short.json exited $rc, not 1"
has "^broken   rig map +$work/short.json names no joint for head, left_wrist, right_wrist" "a short rig map"
echo "doctor test: ok"
