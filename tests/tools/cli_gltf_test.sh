#!/usr/bin/env bash
# The CLI with glTF (docs/FORMATS.md, "glTF 2.0"): convert both ways, info lists a glTF's
# animations and skins, --animation/--sample-fps, an edit from and to .glb (with --template),
# refusals naming the supported extensions. Usage: cli_gltf_test.sh MEO_CLI MOCAP_DIR
set -euo pipefail
meo=$1 mocap=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "cli gltf test: FAILED: $*"; exit 1; }
clip="$mocap/cmu-daz/martial/03.bvh"
"$meo" convert "$clip" "$work/a.glb" --start 13.5 --end 16.5 >/dev/null || fail "convert to glb"
"$meo" convert "$work/a.glb" "$work/a.gltf" >/dev/null || fail "glb to gltf"
"$meo" info "$work/a.gltf" >"$work/info" || fail "info on gltf"
grep -q "^animation    0 'meo motion' (read)" "$work/info" || fail "info animations: $(cat "$work/info")"
grep -q "^skin         0 'meo skeleton' (read)" "$work/info" || fail "info skins"
grep -q "361 at 120 fps" "$work/info" || fail "glTF frame count: $(grep frames "$work/info")"
"$meo" info "$work/a.glb" --sample-fps 30 | grep -q "91 at 30 fps" || fail "--sample-fps"
"$meo" convert "$work/a.glb" "$work/b.bvh" --animation 0 >/dev/null || fail "glb to bvh"
"$meo" info "$work/b.bvh" | grep -q "rig          daz" || fail "bvh from glb lost the rig"
if "$meo" info "$work/a.glb" --animation walk 2>"$work/err"; then fail "a missing animation was read"; fi
grep -q "no animation 'walk'; the file has 0 'meo motion'" "$work/err" || fail "animation message: $(cat "$work/err")"
if "$meo" convert "$clip" "$work/x.fbx" 2>"$work/err"; then fail "wrote fbx"; fi
grep -q "does not write FBX" "$work/err" || fail "fbx message: $(cat "$work/err")"
if "$meo" convert "$clip" "$work/x.obj" 2>"$work/err"; then fail "wrote obj"; fi
grep -q "meo writes bvh, gltf, glb" "$work/err" || fail "extension message: $(cat "$work/err")"
[ ! -e "$work/x.obj" ] || fail "a refused output exists"
# glTF-only options on a BVH input are refused, not ignored.
if "$meo" convert "$work/b.bvh" "$work/c.bvh" --animation 1 2>"$work/err"; then fail "--animation on a BVH was ignored"; fi
grep -q "\-\-animation applies to glTF and FBX input" "$work/err" || fail "--animation on bvh: $(cat "$work/err")"
if "$meo" info "$work/b.bvh" --sample-fps 30 2>"$work/err"; then fail "--sample-fps on a BVH was ignored"; fi
grep -q "\-\-sample-fps applies to glTF and FBX input" "$work/err" || fail "--sample-fps on bvh: $(cat "$work/err")"
[ ! -e "$work/c.bvh" ] || fail "a refused conversion wrote its output"
if "$meo" info "$work/a.glb" --input-fps 30 2>"$work/err"; then fail "--input-fps on a glTF was ignored"; fi
grep -q "\-\-input-fps applies to BVH input" "$work/err" || fail "--input-fps on glb: $(cat "$work/err")"
cat >"$work/kick.py" <<'P'
def edit():
    load_motion("motion_0")
    do_translate("left_foot", "up", when_joint("left_foot", "highest"), amount="a_lot")
    save_motion("motion_1")
P
"$meo" run "$work/kick.py" "$work/a.glb" -o "$work/kick.glb" --template "$work/a.glb" --infiller spline >"$work/out" \
  || fail "meo run from and to glb: $(cat "$work/out")"
grep -q "ok   do_translate" "$work/out" || fail "run summary: $(cat "$work/out")"
"$meo" info "$work/kick.glb" | grep -q "361 at 120 fps" || fail "edited glb frame count"
echo "cli gltf test: ok"
