#!/usr/bin/env bash
# The meo command line on real files: what users run first, and its errors.
set -euo pipefail
meo=$1 mocap=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "cli test: FAILED: $*"; exit 1; }

info=$("$meo" info "$mocap/cmu-daz/martial/03.bvh")
grep -q "rig          daz" <<<"$info" || fail "info does not name the daz rig"
grep -q "2750 at 120 fps" <<<"$info" || fail "info frame count / rate"
grep -q "left_wrist      lHand" <<<"$info" || fail "info mapping table"

"$meo" info "$mocap/cmu-daz/salsa/01.bvh" --input-fps 60 | grep -q "at 60 fps (--input-fps)" || fail "--input-fps"

# docs/RIGS.md's example rig map works on the file it names (a map replaces detection).
sed -n '/^## A JSON rig map/,$p' "$(dirname "$0")/../../docs/RIGS.md" | sed -n '/^```json/,/^```$/p' | sed '1d;$d' >"$work/map.json"
"$meo" info "$mocap/bandai-eval/dataset-1_walk_normal_001.bvh" --rig "$work/map.json" 2>"$work/err" \
  | grep -q "rig          bandai_by_hand (21 of 22" || fail "docs/RIGS.md's rig map: $(cat "$work/err")"

# A body of implausible size (under 0.5 m or over 2.5 m) warns, naming --units; a plausible one does not.
"$meo" info "$mocap/bandai-eval/dataset-1_walk_normal_001.bvh" --units m >/dev/null 2>"$work/err"
grep -q "warning: .*the body is 1[0-9][0-9]\.[0-9][0-9] m tall.*--units" "$work/err" || fail "no size warning for --units m: $(cat "$work/err")"
"$meo" info "$mocap/bandai-eval/dataset-1_walk_normal_001.bvh" >/dev/null 2>"$work/err"
[ ! -s "$work/err" ] || fail "a warning for a plausible body: $(cat "$work/err")"

"$meo" convert "$mocap/cmu-mb/01_01.bvh" "$work/c.bvh" --canonical --fps 20 >/dev/null
"$meo" info "$work/c.bvh" | grep -q "rig          smpl" || fail "canonical BVH is not recognised as the canonical body"
"$meo" info "$work/c.bvh" | grep -q "at 20 fps" || fail "converted frame rate"

"$meo" render "$mocap/cmu-daz/martial/03.bvh" "$work/c.bvh" -o "$work/p.png" --frames 4 >/dev/null
head -c 8 "$work/p.png" | od -An -c | grep -q "P   N   G" || fail "render did not write a PNG"

# meo run: a program edits a clip and writes it on the clip's own rig, with a report.
cat >"$work/kick.py" <<'P'
def edit():
    # kick higher
    load_motion("motion_0")
    do_translate("left_foot", "up", when_joint("left_foot", "highest"), amount="a_lot")
    save_motion("motion_1")
P
"$meo" run "$work/kick.py" "$mocap/cmu-daz/martial/03.bvh" --start 13.5 --end 16.5 -o "$work/kick.bvh" \
  --report "$work/kick.json" >"$work/out" || fail "meo run"
grep -q "ok   do_translate(\"left_foot\", \"up\"" "$work/out" || fail "meo run summary: $(cat "$work/out")"
grep -q '"format": "meo-edit-report"' "$work/kick.json" || fail "edit report"
"$meo" info "$work/kick.bvh" | grep -q "rig          daz" || fail "meo run did not write the daz rig"
"$meo" info "$work/kick.bvh" | grep -q "361 at 120 fps" || fail "meo run frame count"
# The infill choice: spline on request; a model that cannot load is a clear error with --infiller
# diffusion; an unknown choice is refused.
"$meo" run "$work/kick.py" "$mocap/cmu-daz/martial/03.bvh" --start 13.5 --end 16.5 -o "$work/kick_s.bvh" \
  --infiller spline >"$work/out" || fail "meo run --infiller spline"
grep -q "infill spline" "$work/out" || fail "infill spline summary: $(cat "$work/out")"
if "$meo" run "$work/kick.py" "$mocap/cmu-daz/martial/03.bvh" -o "$work/x.bvh" --infiller diffusion \
  --model-dir "$work/no-model" 2>"$work/err"; then
  fail "a missing model was accepted"
fi
grep -Eq "no-model/root.json|built without libtorch" "$work/err" || fail "missing model message: $(cat "$work/err")"
if "$meo" run "$work/kick.py" "$mocap/cmu-daz/martial/03.bvh" -o "$work/x.bvh" --infiller splines 2>"$work/err"; then
  fail "--infiller splines accepted"
fi
grep -q "auto, diffusion or spline" "$work/err" || fail "infiller message: $(cat "$work/err")"
# Two edits of the same clip over the source, one block each.
"$meo" render "$work/kick.bvh" "$work/kick_s.bvh" "$work/kick.bvh" -o "$work/cmp.png" --frames 3 >/dev/null ||
  fail "render comparison"
head -c 8 "$work/cmp.png" | od -An -c | grep -q "P   N   G" || fail "comparison is not a PNG"
# The same program as JSON, from stdin; a speed change changes the length.
printf '{"format":"meo-program","version":1,"load":"motion_0","save":"motion_1","ops":[{"op":"change_speed","speed":"slow","start":{"fn":"at_global_moment","moment":"entire_motion"}}]}' |
  "$meo" run - "$mocap/cmu-cc/002_01.bvh" -o "$work/slow.bvh" --quiet >/dev/null || fail "meo run with a JSON program"
"$meo" info "$work/slow.bvh" | grep -q "341 at 60 fps" || fail "slow motion frame count: $("$meo" info "$work/slow.bvh" | grep frames)"

# meo edit and meo chat: plain language, offline.
"$meo" edit "$mocap/cmu-daz/martial/03.bvh" "kick higher" --context "a person kicks with the left leg" \
  --start 13.5 --end 16.5 -o "$work/higher.bvh" >"$work/out" || fail "meo edit"
grep -q 'do_translate("left_foot", "up", when_joint("left_foot", "highest"))' "$work/out" || fail "meo edit program"
"$meo" info "$work/higher.bvh" | grep -q "rig          daz" || fail "meo edit rig"
if "$meo" edit "$mocap/cmu-cc/002_01.bvh" "do a backflip" -o "$work/flip.bvh" 2>"$work/err"; then fail "backflip accepted"; fi
grep -q 'did not understand "do a backflip"' "$work/err" || fail "refusal message: $(cat "$work/err")"
[ ! -e "$work/flip.bvh" ] || fail "an output file was written for an instruction not understood"
printf 'raise your left hand\nno, the other hand\nundo\n:history\n:save %s\n:strip %s\n:quit\n' "$work/chat.bvh" "$work/strip.png" |
  "$meo" chat "$mocap/cmu-cc/002_01.bvh" >"$work/chat.txt" || fail "meo chat"
grep -q 'motion_3  "undo" on motion_0' "$work/chat.txt" || fail "chat history: $(cat "$work/chat.txt")"
[ -s "$work/chat.bvh" ] && [ -s "$work/strip.png" ] || fail "chat :save / :strip"

# meo dataset (and meo train, where libtorch is there): a tiny set, a few resumable steps.
"$meo" dataset --split train --manifest "$mocap/MANIFEST.tsv" -o "$work/ds" --max-files 2 --quiet >"$work/out" ||
  fail "meo dataset: $(cat "$work/out")"
grep -q '"format": "meo-dataset"' "$work/ds/dataset.json" || fail "dataset header"
if "$meo" dataset --split eval-only --manifest "$mocap/MANIFEST.tsv" -o "$work/bad" 2>"$work/err"; then fail "eval-only accepted"; fi
grep -q "never used" "$work/err" || fail "eval-only message"
if [ -x "$(dirname "$meo")/meo-train" ]; then
  "$meo" train --data "$work/ds" -o "$work/model" --steps 4 --every 2 --width 32 --layers 1 --batch 4 >"$work/out" ||
    fail "meo train: $(cat "$work/out")"
  grep -q "step      4/4" "$work/out" || fail "train progress: $(cat "$work/out")"
  "$meo" train --data "$work/ds" -o "$work/model" --steps 6 --every 2 >"$work/out" || fail "meo train resume"
  grep -q "resuming at step 4" "$work/out" || fail "train resume: $(cat "$work/out")"
  # Limb masks are for the body model only, and a share is a share.
  if "$meo" train --data "$work/ds" -o "$work/model" --steps 8 --limb-share 0.4 2>"$work/err"; then fail "limb masks on --role all"; fi
  grep -q "limb-share is for the body model" "$work/err" || fail "limb-share message: $(cat "$work/err")"
  "$meo" train --data "$work/ds" -o "$work/body" --role body --steps 2 --every 2 --width 32 --layers 1 --batch 4 \
    --limb-share 0.5 >"$work/out" || fail "meo train --limb-share: $(cat "$work/out")"
  grep -q '"limb_share": 0.5' "$work/body/body.json" || fail "limb_share not in the sidecar"
  if "$meo" train --data "$work/ds" -o "$work/body" --role body --steps 4 --limb-share 1.5 2>"$work/err"; then
    fail "--limb-share 1.5 accepted"
  fi
  grep -q "must be in \[0, 1\], not 1.5" "$work/err" || fail "limb-share range message: $(cat "$work/err")"
fi

# meo query: the frames time functions resolve to.
"$meo" query "$mocap/cmu-daz/martial/03.bvh" --joint left_foot --moment highest | grep -q "frame 1786 (14.883 s)" ||
  fail "meo query highest"
"$meo" query "$mocap/cmu-cc/002_01.bvh" --contacts | grep -q "^right_foot on the ground: 0.00-" || fail "meo query contacts"

# Errors: non-zero exit and a message naming the problem; nothing written.
printf 'def edit():\n    load_motion("motion_0")\n    do_translate("right_elbow", "up", at_frame(0))\n    save_motion("motion_1")\n' >"$work/bad.py"
if "$meo" run "$work/bad.py" "$mocap/cmu-cc/002_01.bvh" -o "$work/bad.bvh" 2>"$work/err"; then fail "bad program accepted"; fi
grep -q "line 3: do_translate(): right_elbow cannot be translated" "$work/err" || fail "bad-program message: $(cat "$work/err")"
[ ! -e "$work/bad.bvh" ] || fail "an output file was written for a bad program"
if "$meo" query "$mocap/cmu-cc/002_01.bvh" --joint left_pinky --moment highest 2>"$work/err"; then fail "bad joint accepted"; fi
grep -q "'left_pinky' is not a joint" "$work/err" || fail "bad-joint message"
if "$meo" info /no/such.bvh 2>"$work/err"; then fail "missing file accepted"; fi
grep -q "/no/such.bvh: cannot open" "$work/err" || fail "missing-file message"
printf 'HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n0\n' >"$work/t.bvh"
if "$meo" convert "$work/t.bvh" "$work/out.bvh" 2>"$work/err"; then fail "truncated file accepted"; fi
grep -q "truncated" "$work/err" || fail "truncated-file message"
[ ! -e "$work/out.bvh" ] || fail "an output file was written for bad input"
if "$meo" render "$mocap/cmu-daz/standard.bvh" -o "$work/x.png" --frames zero 2>"$work/err"; then fail "bad --frames accepted"; fi
grep -q -- "--frames expects a number" "$work/err" || fail "bad-number message"
if "$meo" frobnicate 2>/dev/null; then fail "unknown command accepted"; fi

# Hostile files and flags (issue 17), each case generated here: no large files in git.
walk="$mocap/cmu-cc/002_01.bvh"
hs="$work/hostile"
mkdir -p "$hs"
cp "$work/kick.py" "$hs/kick.py"
# A symlink at the old predictable temporary name is not followed; its target stays as it was.
echo precious >"$hs/victim"
ln -s "$hs/victim" "$hs/c.bvh.meo-tmp"
"$meo" convert "$walk" "$hs/c.bvh" >/dev/null || fail "convert beside a symlinked temporary name"
[ "$(cat "$hs/victim")" = precious ] || fail "the symlink at OUT.meo-tmp was followed"
"$meo" info "$hs/c.bvh" | grep -q "at 60 fps" || fail "convert output beside a symlinked temporary name"
[ -z "$(find "$hs" -name '.c.bvh.meo-*')" ] || fail "a temporary was left behind"
# A symlink or a directory as the output is refused and left alone.
ln -s "$hs/victim" "$hs/link.bvh"
if "$meo" convert "$walk" "$hs/link.bvh" 2>"$work/err"; then fail "wrote through a symlink"; fi
grep -q "link.bvh: is a symbolic link" "$work/err" || fail "symlink output message: $(cat "$work/err")"
[ "$(cat "$hs/victim")" = precious ] && [ -L "$hs/link.bvh" ] || fail "the symlinked output was changed"
mkdir "$hs/dir.bvh"
if "$meo" convert "$walk" "$hs/dir.bvh" 2>"$work/err"; then fail "wrote over a directory"; fi
grep -q "dir.bvh: is a directory" "$work/err" || fail "directory output message: $(cat "$work/err")"
# All of a command's outputs or none: a report that cannot be written leaves OUT.bvh unwritten,
# and an OUT.bvh that was there unchanged.
if "$meo" run "$hs/kick.py" "$walk" -o "$hs/r.bvh" --report /nonexistent/r.json --infiller spline 2>"$work/err"; then
  fail "run with an unwritable report succeeded"
fi
grep -q "/nonexistent/r.json" "$work/err" || fail "report folder message: $(cat "$work/err")"
[ ! -e "$hs/r.bvh" ] || fail "OUT.bvh was written although the report failed"
echo before >"$hs/r.bvh"
if "$meo" run "$hs/kick.py" "$walk" -o "$hs/r.bvh" --report "$hs/dir.bvh" --infiller spline 2>/dev/null; then
  fail "a report over a directory succeeded"
fi
[ "$(cat "$hs/r.bvh")" = before ] || fail "OUT.bvh was replaced although the report failed"
if "$meo" run "$hs/kick.py" "$walk" -o "$hs/same" --report "$hs/same" --infiller spline 2>"$work/err"; then
  fail "one file for the motion and the report"
fi
grep -q "named for two outputs" "$work/err" || fail "same-output message: $(cat "$work/err")"
# Inputs must be regular files: /dev/zero, a FIFO and a directory are refused at once, by name.
for input in /dev/zero "$hs/fifo" "$hs"; do
  [ "$input" != "$hs/fifo" ] || mkfifo "$hs/fifo"
  if timeout 20 "$meo" info "$input" 2>"$work/err"; then fail "info $input accepted"; fi
  grep -Eq "$input: is (a character device|a FIFO \(named pipe\)), not a regular file|$input: is a directory" \
    "$work/err" || fail "non-regular input message for $input: $(cat "$work/err")"
  ! grep -q "empty" "$work/err" || fail "$input reads as empty"
  if timeout 20 "$meo" run "$input" "$walk" -o "$hs/x.bvh" --infiller spline 2>"$work/err"; then
    fail "program $input accepted"
  fi
  grep -q "$input: is" "$work/err" || fail "non-regular program message for $input: $(cat "$work/err")"
done
mkfifo "$hs/fifo.json"
mkdir "$hs/dir.json"
for rig in "$hs/fifo.json" "$hs/dir.json"; do
  if timeout 20 "$meo" convert "$walk" "$hs/x.bvh" --canonical --rig "$rig" 2>"$work/err"; then fail "rig map $rig accepted"; fi
  grep -q "$rig: is" "$work/err" || fail "non-regular rig map message: $(cat "$work/err")"
done
head -c 1100000 /dev/zero | tr '\0' '#' >"$hs/big.py"
if "$meo" run "$hs/big.py" "$walk" -o "$hs/x.bvh" 2>"$work/err"; then fail "a 1.1 MB program accepted"; fi
grep -q "over the limit of 1048576 bytes" "$work/err" || fail "program size message: $(cat "$work/err")"
# Programs: a JSON frame of 2^64-1 is reported as given; a \u0000 in a string is shown escaped.
printf '{"format":"meo-program","version":1,"load":"motion_0","save":"motion_1","ops":[{"op":"rotate","joint":"head","direction":"flex","time":{"fn":"at_frame","frame":18446744073709551615}}]}' >"$hs/f.json"
if "$meo" run "$hs/f.json" "$walk" -o "$hs/x.bvh" --infiller spline 2>"$work/err"; then fail "frame 2^64-1 accepted"; fi
grep -q "frame 18446744073709551615 is out of range" "$work/err" || fail "huge frame message: $(cat "$work/err")"
printf '{"format":"meo-program","version":1,"load":"motion_0","save":"motion_1","ops":[{"op":"rotate","joint":"he\\u0000ad","direction":"flex","time":{"fn":"at_frame","frame":3}}]}' >"$hs/z.json"
if "$meo" run "$hs/z.json" "$walk" -o "$hs/x.bvh" --infiller spline 2>"$work/err"; then fail "a NUL in a joint accepted"; fi
grep -qF '"joint" contains a control character: "he\u0000ad"' "$work/err" || fail "NUL message: $(cat "$work/err")"
# Instructions in another script are not "empty".
for words in "подними левую руку" "抬起左手"; do
  if "$meo" edit "$walk" "$words" -o "$hs/x.bvh" --infiller spline 2>"$work/err"; then fail "'$words' accepted"; fi
  grep -q "has no words the rule translator knows: it reads English" "$work/err" || fail "script message: $(cat "$work/err")"
  ! grep -q "empty" "$work/err" || fail "'$words' reads as empty"
done
# Whole-number flags: the value as given, never a wrapped or silently clamped one.
if "$meo" run "$hs/kick.py" "$walk" -o "$hs/x.bvh" --steps 1e12 2>"$work/err"; then fail "--steps 1e12 accepted"; fi
grep -q -- "--steps must be a whole number from 0 to 1000, got '1e12'" "$work/err" || fail "--steps message: $(cat "$work/err")"
if "$meo" run "$hs/kick.py" "$walk" -o "$hs/x.bvh" --playhead 1e12 --infiller spline 2>"$work/err"; then
  fail "--playhead 1e12 accepted"
fi
grep -q -- "--playhead must be a whole number from 0 to 170, got '1e12'" "$work/err" || fail "--playhead message: $(cat "$work/err")"
if "$meo" convert "$walk" "$hs/x.bvh" --end 1e300 2>"$work/err"; then fail "--end 1e300 accepted"; fi
grep -q -- "--start/--end must lie inside the clip" "$work/err" || fail "--end message: $(cat "$work/err")"
if "$meo" convert "$walk" "$hs/x.bvh" --fps 1e-300 2>"$work/err"; then fail "--fps 1e-300 accepted"; fi
grep -q -- "--fps must be between 1 and 10000, got '1e-300'" "$work/err" || fail "--fps message: $(cat "$work/err")"
if "$meo" render "$walk" -o "$hs/x.png" --size 1e12 2>"$work/err"; then fail "--size 1e12 accepted"; fi
grep -q -- "--size must be a whole number from 80 to 600, got '1e12'" "$work/err" || fail "--size message: $(cat "$work/err")"
[ ! -e "$hs/x.bvh" ] && [ ! -e "$hs/x.png" ] || fail "an output was written for a refused command"
# The LLM endpoint: http and https only (a file:// URL is not read), and a refused connection
# is given up within 2 s.
if "$meo" edit "$walk" "look down" --llm --llm-url "file://$hs/victim" --llm-model m -o "$hs/x.bvh" \
  --infiller spline 2>"$work/err"; then
  fail "file:// endpoint accepted"
fi
grep -Eq "must be an http:// or https:// URL|built without libcurl" "$work/err" || fail "file:// message: $(cat "$work/err")"
! grep -q precious "$work/err" || fail "the file:// URL was read"
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()')
t0=$(date +%s%N)
if "$meo" edit "$walk" "look down" --llm --llm-url "http://127.0.0.1:$port/v1" --llm-model m -o "$hs/x.bvh" \
  --infiller spline 2>"$work/err"; then
  fail "a refused endpoint succeeded"
fi
ms=$((($(date +%s%N) - t0) / 1000000))
if ! grep -q "built without libcurl" "$work/err"; then
  grep -q "connect" "$work/err" || fail "refused message: $(cat "$work/err")"
  # The command also loads and retargets the clip; the connection itself must not take seconds.
  [ "$ms" -lt 4000 ] || fail "a refused connection took $ms ms"
fi
# A question from the model is printed for the user (stdout), nothing is written, the exit is 1;
# --llm-structured grammar sends the GBNF grammar. The server: Python's, on a free loopback port.
if ! grep -q "built without libcurl" "$work/err"; then
  cat >"$work/ask.py" <<'PY'
import http.server, json, sys
class H(http.server.BaseHTTPRequestHandler):
    def do_POST(self):
        open(sys.argv[1], "wb").write(self.rfile.read(int(self.headers["Content-Length"])))
        content = json.dumps({"reasoning": "two hands", "kind": "question", "message": "Which hand, left or right?",
                              "load": None, "save": None, "ops": []})
        body = json.dumps({"choices": [{"message": {"role": "assistant", "content": content}}]}).encode()
        self.send_response(200); self.send_header("Content-Length", str(len(body))); self.end_headers()
        self.wfile.write(body)
    def log_message(self, *a): pass
s = http.server.HTTPServer(("127.0.0.1", 0), H)
print(s.server_port, flush=True)
s.handle_request()
PY
  /usr/bin/python3 "$work/ask.py" "$work/asked.json" >"$work/port" &
  asker=$!
  for _ in $(seq 50); do [ -s "$work/port" ] && break; sleep 0.1; done
  if "$meo" edit "$walk" "raise a hand" --llm --llm-url "http://127.0.0.1:$(cat "$work/port")/v1" --llm-model m \
    --llm-structured grammar -o "$hs/asked.bvh" --infiller spline >"$work/out" 2>"$work/err"; then
    fail "a question was taken for an edit"
  fi
  wait "$asker" || true
  grep -q "the model asks: Which hand, left or right?" "$work/out" || fail "question: $(cat "$work/out" "$work/err")"
  grep -q "nothing was changed" "$work/out" || fail "question note: $(cat "$work/out")"
  [ ! -e "$hs/asked.bvh" ] || fail "a question wrote an output"
  grep -q '"grammar":"root ::= ' "$work/asked.json" || fail "no grammar sent: $(head -c 300 "$work/asked.json")"
  if "$meo" edit "$walk" "look down" --llm --llm-url http://127.0.0.1:9/v1 --llm-model m --llm-structured xml \
    -o "$hs/x.bvh" 2>"$work/err"; then fail "--llm-structured xml accepted"; fi
  grep -q "llm-structured must be schema, grammar or none" "$work/err" || fail "structured message: $(cat "$work/err")"
fi
# Without the modules (MEO_MODULE_DIR at an empty folder): an edit with the default ("auto", the
# spline) works and needs no module, and --infiller diffusion / --llm fail naming the missing module.
mkdir -p "$work/no-modules"
MEO_MODULE_DIR="$work/no-modules" "$meo" edit "$mocap/cmu-cc/007_01.bvh" "kick higher" -o "$work/m.bvh" \
  --report "$work/m.json" --quiet 2>"$work/err" || fail "meo edit without the modules: $(cat "$work/err")"
grep -q '"infiller": "spline"' "$work/m.json" || fail "fallback infiller: $(grep infiller "$work/m.json")"
if grep -q '"infiller_fallback": "[^"]' "$work/m.json"; then fail "auto reported a fallback: $(grep infiller "$work/m.json")"; fi
if MEO_MODULE_DIR="$work/no-modules" "$meo" edit "$mocap/cmu-cc/007_01.bvh" "kick higher" -o "$work/m.bvh" \
  --infiller diffusion 2>"$work/err"; then fail "--infiller diffusion without the module accepted"; fi
grep -q "libmeo_diffusion.so: not found" "$work/err" || fail "missing module message: $(cat "$work/err")"
if MEO_MODULE_DIR="$work/no-modules" "$meo" edit "$mocap/cmu-cc/007_01.bvh" "kick higher" -o "$work/m.bvh" \
  --llm --llm-url http://127.0.0.1:9/v1 --llm-model m 2>"$work/err"; then fail "--llm without the module accepted"; fi
grep -q "libmeo_llm.so: not found" "$work/err" || fail "missing LLM module message: $(cat "$work/err")"
# meo inbetween: the frames strictly inside the gap are regenerated, the rest and the key kept (the
# BVH text of every frame outside the gap and of the key is the source's, written back the same way).
"$meo" inbetween "$mocap/cmu-daz/martial/03.bvh" --from 14 --to 16 --key 15 -o "$work/ib.bvh" >"$work/out" ||
  fail "meo inbetween: $(cat "$work/out")"
grep -q "frames 1681-1919 regenerated (1 keys kept) by the spline infill" "$work/out" || fail "inbetween summary: $(cat "$work/out")"
"$meo" convert "$mocap/cmu-daz/martial/03.bvh" "$work/src.bvh" >/dev/null
diff <(sed -n '/^Frame Time/,$p' "$work/src.bvh" | sed -n '2,1682p;1922,$p;1802p') \
  <(sed -n '/^Frame Time/,$p' "$work/ib.bvh" | sed -n '2,1682p;1922,$p;1802p') >/dev/null ||
  fail "inbetween changed frames outside the gap or the key"
cmp -s <(sed -n '/^Frame Time/,$p' "$work/src.bvh" | sed -n '1702p') <(sed -n '/^Frame Time/,$p' "$work/ib.bvh" | sed -n '1702p') &&
  fail "inbetween left the gap as it was"
for bad in "--from 16 --to 14:must be before --to" "--from 14 --to 99:past the clip's end" \
  "--from 14 --to 16 --key 17:--key 17 s is outside the gap" "--from 14 --to 16 --infiller splines:auto, diffusion or spline"; do
  # shellcheck disable=SC2086
  if "$meo" inbetween "$mocap/cmu-daz/martial/03.bvh" ${bad%%:*} -o "$work/x.bvh" 2>"$work/err"; then fail "inbetween ${bad%%:*} accepted"; fi
  grep -qF -e "${bad#*:}" "$work/err" || fail "inbetween ${bad%%:*}: $(cat "$work/err")"
done
echo "cli test: ok"
