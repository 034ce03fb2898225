#!/usr/bin/python3
"""Golden outputs of a built meo: one sha256 per output, then one over all of them.

    scripts/golden_outputs.py BUILD_DIR [MOCAP_DIR] > hashes.txt

Runs the `meo` CLI of BUILD_DIR (bin/meo, bin/meo-train) on real clips and hashes what it writes:
the BVH of every generated MEO program (every operator, direction, time function, amount and the
argument spellings the parser accepts) on three clips on three rigs, with the spline infill, and a
few with the diffusion infill; the messages of programs the parser or the validator refuses; glTF
written and read back (.glb, .gltf, --template); an FBX Blender writes from meo's glTF (made once
and kept in $MEO_GOLDEN_CACHE, default /tmp/meo_golden_cache, so that every run reads the same
file); `meo edit` (the offline rules, and --llm against a loopback server replying a program);
`meo chat`, `meo render`, `meo view`, `meo dataset` and a few steps of `meo train`.

Run it on two builds and diff the outputs: a refactoring that keeps behaviour keeps every line.
Text printed by a command is hashed with the run's temporary folder replaced by WORK.
"""
import hashlib
import http.server
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading

ROTATING = ["waist", "head", "left_shoulder", "right_shoulder", "left_elbow", "right_elbow", "left_hip",
            "right_hip", "left_knee", "right_knee", "left_foot", "right_foot"]
MOVING = ["left_hand", "right_hand", "left_foot", "right_foot", "waist"]


def q(s):
    return '"' + s + '"'


def wrap(*calls):
    body = "".join("    " + c + "\n" for c in calls)
    return 'def edit():\n    load_motion("motion_0")\n' + body + '    save_motion("motion_1")\n'


def rotate_dirs(j):
    return ["flex", "extend", "abduct", "adduct"] if ("shoulder" in j or "hip" in j) else ["flex", "extend"]


def translate_dirs(j):
    return ["up", "down", "forward", "backward"] if j == "waist" else \
        ["up", "down", "forward", "backward", "outward", "inward"]


def programs(frames):
    """MEO programs for a clip of `frames` frames: (name, text)."""
    times = ["at_frame(%d)" % (frames // 3), 'at_global_moment("start_of_motion")',
             'at_global_moment("middle_of_motion")', 'at_global_moment("end_of_motion")',
             'at_global_moment("entire_motion")', 'when_joint("{self}", "highest")', 'as_joint("waist", "lowest")',
             'before_joint("{reach}", "furthest_from_body")', 'after_joint("left_foot", "leaves_ground")',
             "get_current_frame()", "at_frame(%d, is_verb=True)" % (frames // 4),
             'when_joint("{self}", "midrange_height", is_verb=True)', 'when_joint("right_foot", "touches_ground")',
             'as_joint("{reach}", "closest_to_body")', 'when_joint("left_foot", "highest", occurrence=2)',
             'when_joint("waist", "lowest", occurrence="all")', '"middle_of_motion"']
    intervals = ["at_frame(%d), at_frame(%d)" % (frames // 4, frames // 2), 'at_global_moment("entire_motion")',
                 'at_global_moment("start_of_motion"), at_global_moment("middle_of_motion")',
                 'when_joint("waist", "highest"), at_global_moment("end_of_motion")',
                 'after_joint("right_foot", "leaves_ground"), after_joint("left_foot", "touches_ground")',
                 'get_current_frame(), at_global_moment("end_of_motion")', "at_frame(%d)" % (frames // 2)]
    out = []
    i = 0

    def t(k, j):
        reach = "left_hand" if "left" in j else "right_hand"
        return times[k % len(times)].format(self=j, reach=reach)

    for j in ROTATING:
        for d in rotate_dirs(j):
            out.append(("rot_%s_%s" % (j, d), wrap("do_rotate(%s, %s, %s)" % (q(j), q(d), t(i, j)))))
            i += 1
    for j in MOVING:
        for d in translate_dirs(j):
            out.append(("tr_%s_%s" % (j, d), wrap("do_translate(%s, %s, %s)" % (q(j), q(d), t(i, j)))))
            i += 1
    # A second time and an amount for every joint.
    for j in ROTATING:
        d = rotate_dirs(j)[i % 2]
        out.append(("rot2_%s" % j, wrap("do_rotate(%s, %s, %s, amount=\"slightly\")" % (q(j), q(d), t(i + 5, j)))))
        i += 1
    for j in MOVING:
        for k in range(2):
            d = translate_dirs(j)[(i + k) % 4]
            out.append(("tr2_%s_%d" % (j, k), wrap("do_translate(%s, %s, %s, amount=\"a_lot\")" %
                                                   (q(j), q(d), t(i + 3 + k, j)))))
        i += 1
    rel = {"right_hand": ["towards", "above", "in_front", "contact"],
           "left_hand": ["towards", "away", "above", "below", "in_front", "behind", "contact", "next_to"],
           "right_foot": ["above", "towards", "next_to"], "waist": ["below", "in_front", "behind"]}
    for j, dirs in rel.items():
        for d in dirs:
            target = ("head" if d == "below" else "left_foot") if j == "waist" else \
                ("chest" if d == "below" else "head") if "hand" in j else \
                ("ground" if d in ("above", "contact", "towards", "away") else "left_knee")
            out.append(("rel_%s_%s" % (j, d), wrap("do_relative_translate(%s, %s, %s, %s)" %
                                                  (q(j), q(target), q(d), intervals[i % len(intervals)]))))
            i += 1
    fixes = [("left_hand", "in_place"), ("right_hand", "left_hip"), ("left_foot", "ground"),
             ("right_foot", "in_place"), ("waist", "in_place"), ("left_hand", "head")]
    for j, loc in fixes:
        out.append(("fix_%s_%s" % (j, loc), wrap("do_fix_joint(%s, %s, %s)" % (q(j), q(loc), intervals[i % 7]))))
        i += 1
    for s in ["fast", "slow", "pause"]:
        for k in range(3):
            out.append(("speed_%s_%d" % (s, k), wrap("do_change_speed(%s, %s)" % (q(s), intervals[(i + k) % 7]))))
        i += 1
    for a in ["slightly", "normal", "a_lot"]:
        out.append(("amt_rot_" + a, wrap('do_rotate("right_knee", "flex", at_global_moment("middle_of_motion"), '
                                         'amount=%s)' % q(a))))
        out.append(("amt_tr_" + a, wrap('do_translate("left_hand", "up", at_frame(%d), amount=%s)' % (frames // 2, q(a)))))
        out.append(("amt_sp_" + a, wrap('do_change_speed("fast", at_frame(%d), at_frame(%d), amount=%s)' %
                                        (frames // 4, frames // 2, q(a)))))
    # The spellings the parser accepts: keywords and their aliases, bindings, a docstring, pass,
    # return, ';', a reversed direction, a frame as a string, -> annotations, parameters.
    out += [
        ("kw_aliases", wrap('do_rotate(joint="left_knee", direction="flex", when=at_frame(frame=%d), magnitude="a_lot")'
                            % (frames // 2))),
        ("kw_rel", wrap('do_relative_translate(joint_a="right_hand", reference="head", relation="above", '
                        'start=at_frame(%d), end=at_frame(%d))' % (frames // 4, frames // 2))),
        ("kw_fix", wrap('do_fix_joint("left_foot", to="ground", start=at_global_moment(event="start_of_motion"), '
                        'end=None)')),
        ("kw_speed", wrap('do_change_speed(speed="slow", start_time=at_frame(index=%d), end_time=at_frame(%d), '
                          'amount="slightly")' % (frames // 5, frames // 2))),
        ("binding", 'def edit():\n    m = load_motion("motion_0")\n    t = when_joint("right_hand", "highest")\n'
                    '    do_translate("right_hand", "up", t)\n    do_rotate("head", "flex", t)\n'
                    '    save_motion("motion_1")\n'),
        ("docstring", 'def edit(motion) -> None:\n    """Raise the arm."""\n    load_motion("motion_0");\n    pass\n'
                      '    do_rotate("abduct", "left_shoulder", at_frame("%d"))\n    save_motion("motion_1")\n'
                      '    return\n' % (frames // 2)),
        ("verb_numeric", wrap('do_rotate("right_elbow", "flex", at_frame(%d, verb=1))' % (frames // 3))),
        ("two_ops", wrap('do_translate("left_foot", "up", when_joint("left_foot", "highest"))',
                         'do_rotate("waist", "flex", at_global_moment("middle_of_motion"))')),
        ("three_ops", wrap('do_translate("waist", "down", at_global_moment("entire_motion"))',
                           'do_fix_joint("left_foot", "ground", at_global_moment("entire_motion"))',
                           'do_change_speed("slow", at_frame(%d), at_frame(%d))' % (frames // 3, frames // 2))),
        ("occurrence_nth", wrap('do_rotate("left_knee", "flex", when_joint("left_foot", "highest", nth="1"))')),
        ("motion_names", 'def edit():\n    load_motion(motion="motion_3")\n'
                         '    do_rotate("head", "extend", get_current_frame(verb=False))\n'
                         '    save_motion(motion_name="motion_4")\n'),
        ("json_program", json.dumps({"format": "meo-program", "version": 1, "load": "motion_0", "save": "motion_1",
                                     "ops": [{"op": "rotate", "joint": "left_elbow", "direction": "flex",
                                              "time": {"fn": "at_frame", "frame": frames // 2}}]})),
        ("reply_fenced", "Here is the program:\n```python\n" + wrap('do_rotate("right_hip", "flex", at_frame(%d))'
                                                                    % (frames // 2)) + "```\nDone.\n"),
    ]
    return out


# Programs the parser, tokenizer or validator refuses: their messages are part of the output.
BAD = [
    "", "load_motion(\"motion_0\")\n", "def edit(:\n    pass\n", "def edit():\n    x = 1 +\n",
    "def edit():\n    load_motion(\"motion_0\")\n    save_motion(\"motion_1\")\n    do_rotate(\"head\", \"flex\", at_frame(1))\n",
    "def edit():\n    do_rotate(\"head\", \"flex\", at_frame(1))\n",
    "def edit():\n    load_motion(\"motion_0\")\n",
    wrap("do_rotate(\"head\", \"flex\", 5)"), wrap("do_rotate(\"head\", \"flex\", at_frame(1.5))"),
    wrap("do_rotate(\"head\", \"flex\", at_frame(-3))"), wrap("do_rotate(\"head\", \"flex\", at_frame(\"x\"))"),
    wrap("do_rotate(\"head\", \"sideways\", at_frame(1))"), wrap("do_rotate(\"nose\", \"flex\", at_frame(1))"),
    wrap("do_translate(\"left_elbow\", \"up\", at_frame(1))"), wrap("do_rotate(\"head\", \"flex\", at_frame(1), amount=\"huge\")"),
    wrap("do_change_speed(\"warp\", at_frame(1), at_frame(5))"), wrap("do_fix_joint(\"left_hand\", \"moon\", at_frame(1))"),
    wrap("do_relative_translate(\"left_hand\", \"head\", \"inside\", at_frame(1))"),
    wrap("do_rotate(\"head\", \"flex\", when_joint(\"head\", \"sleepy\"))"),
    wrap("do_rotate(\"head\", \"flex\", when_joint(\"head\", \"highest\", occurrence=0))"),
    wrap("do_rotate(\"head\", \"flex\", at_global_moment(\"teatime\"))"), wrap("do_jump(\"high\")"),
    wrap("at_frame(3)"), wrap("x.y()"), wrap("do_rotate(\"head\", \"flex\", at_frame(1))[0]"), wrap("import os"),
    wrap("for i in range(3): pass"), wrap("do_rotate(\"head\", \"flex\", at_frame(1), joint=\"head\")"),
    wrap("do_rotate(\"head\", direction=\"flex\", \"x\")"), wrap("do_rotate(\"head\", \"flex\", at_frame(1), colour=2)"),
    wrap("do_rotate(\"head\")"), wrap("do_rotate(\"head\", \"flex\", at_frame(1)"), wrap("do_rotate({\"a\": 1})"),
    wrap("do_rotate((1, 2))"), wrap("do_rotate(\"head\", \"flex\", at_frame(1e12))"), wrap("42"),
    wrap("do_rotate(head, \"flex\", at_frame(1))"), wrap("do_rotate(\"head\", \"flex\", at_frame(1)) + 1"),
    wrap("do_rotate(\"head\", \"flex\", at_frame(1, is_verb=\"yes\"))"), wrap("do_rotate(\"head\" \"flex\")"),
    wrap("do_rotate('head', 'flex', at_frame(1)) # comment"), wrap("do_rotate(\"h\\x00\", \"flex\", at_frame(1))"),
    wrap("do_rotate(\"head\", \"flex\", at_frame(0x10))"), wrap("do_rotate(\"head\", \"flex\", at_frame(99999))"),
    wrap("do_change_speed(\"fast\", at_frame(50), at_frame(10))"),
    wrap("do_rotate(\"" + "a" * 300 + "\", \"flex\", at_frame(1))"),
    "def edit():\n\tload_motion(\"motion_0\")\n  save_motion(\"motion_1\")\n",
    "def edit():\n    load_motion(\"motion_0\")\n    load_motion(\"motion_0\")\n    save_motion(\"motion_1\")\n",
    "def edit():\n    load_motion(\"take_0\")\n    save_motion(\"motion_1\")\n",
    json.dumps({"format": "meo-program", "version": 1, "load": "motion_0", "save": "motion_1",
                "ops": [{"op": "rotate", "joint": "head", "direction": "up", "time": {"fn": "at_frame", "frame": 3}}]}),
]

INSTRUCTIONS = ["kick higher", "raise your left hand", "walk faster", "bend the knees more", "look down",
                "keep the right foot on the ground", "slow down the second half", "lift the right foot higher",
                "lower the waist", "put the left hand above the head", "do a backflip", "pause in the middle"]


class Golden:
    def __init__(self, build, mocap):
        self.meo = os.path.join(build, "bin", "meo")
        self.train = os.path.join(build, "bin", "meo-train")
        self.mocap = mocap
        self.work = tempfile.mkdtemp(prefix="meo_golden_")
        self.lines = []
        self.env = dict(os.environ, MEO_HISTORY="", OMP_NUM_THREADS="1")
        self.env.pop("MEO_LLM_BASE_URL", None)
        self.env.pop("MEO_LLM_API_KEY", None)

    def digest(self, data):
        return hashlib.sha256(data).hexdigest()

    def record(self, name, data):
        self.lines.append("%s  %s" % (self.digest(data), name))

    def text(self, b):
        """Printed text and JSON with the temporary folder named WORK and wall-clock times masked."""
        b = b.replace(self.work.encode(), b"WORK").replace(self.mocap.encode(), b"MOCAP")
        b = re.sub(rb'"milliseconds":\s*\{[^}]*\}', b'"milliseconds":{}', b)
        b = re.sub(rb'"training_seconds":\s*[-+0-9.eE]+', b'"training_seconds":0', b)
        return re.sub(rb"[0-9.]+ s/step  ETA \S+", b"T s/step", b)

    def cmd(self, name, args, stdin=None, outputs=()):
        """Runs meo ARGS; records its exit code and printed text, then each output file (or MISSING)."""
        p = subprocess.run(args, input=stdin, capture_output=True, env=self.env, cwd=self.work)
        self.record(name + " rc=%d stdout+stderr" % p.returncode, self.text(p.stdout) + b"\0" + self.text(p.stderr))
        for o in outputs:
            path = os.path.join(self.work, o)
            if os.path.exists(path):
                with open(path, "rb") as f:
                    data = f.read()
                self.record(name + " " + o, self.text(data) if o.endswith((".json", ".html")) else data)
            else:
                self.record(name + " " + o + " MISSING", b"")
        return p

    def write(self, name, text):
        path = os.path.join(self.work, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def clip_args(self, clip):
        path, start, end, frames = clip
        a = [os.path.join(self.mocap, path)]
        if start is not None:
            a += ["--start", str(start), "--end", str(end)]
        return a


CLIPS = [("cmu-cc/002_01.bvh", None, None, 171),           # cc rig, a walk (train split)
         ("cmu-daz/martial/04.bvh", 2, 5, 361),            # daz rig, kicks (train split)
         ("cmu-mb/131_03.bvh", 1, 4, 361)]                 # cmu31 rig, a hop (the only other rig)


def run_programs(g):
    n = 0
    for ci, clip in enumerate(CLIPS):
        progs = programs(clip[3])
        if ci == 0:
            print("programs per clip: %d" % len(progs), file=sys.stderr)
        for name, text in progs:
            src = g.write("p.txt", text)
            out = "c%d_%s.bvh" % (ci, name)
            g.cmd("run c%d %s" % (ci, name), [g.meo, "run", src] + g.clip_args(clip) +
                  ["-o", out, "--infiller", "spline", "--report", "r.json"], outputs=(out, "r.json"))
            if os.path.exists(os.path.join(g.work, out)):
                os.remove(os.path.join(g.work, out))
            n += 1
    for k, (name, text) in enumerate(programs(171)[:: 12]):
        src = g.write("p.txt", text)
        out = "diff_%s.bvh" % name
        g.cmd("run diffusion " + name, [g.meo, "run", src] + g.clip_args(CLIPS[0]) +
              ["-o", out, "--infiller", "diffusion"], outputs=(out,))
        n += 1
    for k, text in enumerate(BAD):
        src = g.write("bad.txt", text)
        g.cmd("bad %d" % k, [g.meo, "run", src] + g.clip_args(CLIPS[0]) + ["-o", "bad.bvh"], outputs=("bad.bvh",))
        g.cmd("query bad %d" % k, [g.meo, "query", src] + g.clip_args(CLIPS[0]))
    for ci, clip in enumerate(CLIPS):
        src = g.write("q.txt", programs(clip[3])[5][1])
        g.cmd("query c%d" % ci, [g.meo, "query", src] + g.clip_args(clip))
    return n


def run_gltf_fbx(g):
    cache = os.environ.get("MEO_GOLDEN_CACHE", "/tmp/meo_golden_cache")
    for ci, clip in enumerate(CLIPS):
        g.cmd("to glb c%d" % ci, [g.meo, "convert"] + g.clip_args(clip) + ["a%d.glb" % ci], outputs=("a%d.glb" % ci,))
        g.cmd("glb to gltf c%d" % ci, [g.meo, "convert", "a%d.glb" % ci, "a%d.gltf" % ci],
              outputs=("a%d.gltf" % ci,))
        g.cmd("gltf to bvh c%d" % ci, [g.meo, "convert", "a%d.gltf" % ci, "b%d.bvh" % ci], outputs=("b%d.bvh" % ci,))
        g.cmd("glb 30 fps c%d" % ci, [g.meo, "convert", "a%d.glb" % ci, "s%d.bvh" % ci, "--sample-fps", "30"],
              outputs=("s%d.bvh" % ci,))
        g.cmd("info glb c%d" % ci, [g.meo, "info", "a%d.glb" % ci])
        src = g.write("k.py", programs(clip[3])[70][1])
        g.cmd("run glb c%d" % ci, [g.meo, "run", src, "a%d.glb" % ci, "-o", "e%d.glb" % ci, "--infiller", "spline"],
              outputs=("e%d.glb" % ci,))
        g.cmd("edit template c%d" % ci, [g.meo, "edit"] + g.clip_args(clip) +
              ["raise your left hand", "-o", "t%d.glb" % ci, "--template", "a%d.glb" % ci], outputs=("t%d.glb" % ci,))
        g.cmd("glb anim missing c%d" % ci, [g.meo, "info", "a%d.glb" % ci, "--animation", "walk"])
        # An FBX from Blender (made once from this glTF; every later run reads the cached file).
        fbx = os.path.join(cache, "c%d.fbx" % ci)
        if not os.path.exists(fbx) and shutil.which("blender"):
            os.makedirs(cache, exist_ok=True)
            script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "blender", "gltf_to_fbx.py")
            subprocess.run(["blender", "-b", "--factory-startup", "--python-exit-code", "1", "--python", script, "--",
                            os.path.join(g.work, "a%d.glb" % ci), fbx, "120" if ci else "60"],
                           capture_output=True)
        if os.path.exists(fbx):
            with open(fbx, "rb") as f:
                g.record("fbx input c%d" % ci, f.read())
            g.cmd("fbx to bvh c%d" % ci, [g.meo, "convert", fbx, "f%d.bvh" % ci, "--sample-fps", "120" if ci else "60"],
                  outputs=("f%d.bvh" % ci,))
            g.cmd("fbx info c%d" % ci, [g.meo, "info", fbx])
            g.cmd("fbx edit c%d" % ci, [g.meo, "edit", fbx, "kick higher", "-o", "fe%d.bvh" % ci],
                  outputs=("fe%d.bvh" % ci,))
        else:
            g.record("fbx c%d SKIPPED (no blender)" % ci, b"")


class Reply(http.server.BaseHTTPRequestHandler):
    """An OpenAI-compatible endpoint replying one program, as text or as the structured object."""
    frames = 171

    def do_POST(self):
        self.rfile.read(int(self.headers["Content-Length"]))
        if self.path.startswith("/text"):
            content = "```python\n" + wrap('do_rotate("left_knee", "flex", at_frame(40))') + "```"
        else:
            content = json.dumps({"reasoning": "bend", "kind": "program", "message": "", "load": "motion_0",
                                  "save": "motion_1", "ops": [{"op": "rotate", "joint": "right_knee",
                                                               "direction": "flex",
                                                               "time": {"fn": "at_frame", "frame": 50}}]})
        body = json.dumps({"choices": [{"message": {"role": "assistant", "content": content}}]}).encode()
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def log_message(self, *a):
        pass


def run_sessions(g):
    clip = CLIPS[0]
    for k, ins in enumerate(INSTRUCTIONS):
        g.cmd("edit %d" % k, [g.meo, "edit"] + g.clip_args(clip) +
              [ins, "--context", "a person walks", "-o", "ed%d.bvh" % k, "--report", "ed.json"],
              outputs=("ed%d.bvh" % k, "ed.json"))
    server = http.server.HTTPServer(("127.0.0.1", 0), Reply)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    port = server.server_port
    for k, (path, structured) in enumerate([("/v1", "schema"), ("/text/v1", "none")]):
        g.cmd("llm edit %d" % k, [g.meo, "edit"] + g.clip_args(clip) +
              ["bend a knee", "--llm", "--llm-url", "http://127.0.0.1:%d%s" % (port, path), "--llm-model", "m",
               "--llm-structured", structured, "-o", "llm%d.bvh" % k, "--infiller", "spline"],
              outputs=("llm%d.bvh" % k,))
    server.shutdown()
    chat = ("raise your left hand\nno, the other hand\n:history\n:program\nkick higher\nundo\n:playhead 40\n"
            "bend the knees\n:save chat1.bvh\n:save chat0.bvh 0\n:render chat.png\n:strip strip.png\n"
            ":context a person runs\nnonsense words here\n:run k.py\n:help\n:quit\n")
    g.write("k.py", programs(171)[3][1])
    g.cmd("chat", [g.meo, "chat"] + g.clip_args(clip), stdin=chat.encode(),
          outputs=("chat1.bvh", "chat0.bvh", "chat.png", "strip.png"))
    g.cmd("chat quiet", [g.meo, "chat"] + g.clip_args(CLIPS[1]) + ["--quiet"], stdin=chat.encode(),
          outputs=("chat1.bvh",))
    src = os.path.join(g.mocap, clip[0])
    g.cmd("render", [g.meo, "render", src, "ed0.bvh", "ed1.bvh", "-o", "r.png", "--frames", "4"], outputs=("r.png",))
    g.cmd("render peaks", [g.meo, "render", src, "-o", "rp.png", "--peaks", "feet", "--size", "100", "--title", "T"],
          outputs=("rp.png",))
    g.cmd("render at", [g.meo, "render", src, "-o", "ra.png", "--at", "1,50,90"], outputs=("ra.png",))
    g.cmd("render bad", [g.meo, "render", src, "-o", "rb.png", "--frames", "99"], outputs=("rb.png",))
    g.cmd("view", [g.meo, "view", src, "ed0.bvh", "--report", "ed.json", "-o", "v.html", "--title", "golden"],
          outputs=("v.html",))
    g.cmd("view reports", [g.meo, "view", src, "--report", "ed.json", "-o", "v2.html"], outputs=("v2.html",))
    g.cmd("view bad", [g.meo, "view", src, "ed0.bvh", "ed1.bvh", "--report", "ed.json", "-o", "v3.html"],
          outputs=("v3.html",))


def run_dataset_train(g):
    g.cmd("dataset", [g.meo, "dataset", "--split", "train", "-o", "ds", "--max-files", "2", "--quiet",
                      "--manifest", os.path.join(g.mocap, "MANIFEST.tsv")], outputs=())
    for root, _, files in sorted(os.walk(os.path.join(g.work, "ds"))):
        for f in sorted(files):
            with open(os.path.join(root, f), "rb") as fh:
                g.record("dataset " + f, g.text(fh.read()))
    if os.path.exists(g.train):
        g.cmd("train", [g.train, "--data", "ds", "-o", "model", "--role", "all", "--steps", "3", "--batch", "4",
                        "--width", "16", "--layers", "1", "--every", "1", "--threads", "1"], outputs=())
        for f in sorted(os.listdir(os.path.join(g.work, "model"))) if os.path.isdir(os.path.join(g.work, "model")) else []:
            if f.endswith((".json", ".pt")):
                with open(os.path.join(g.work, "model", f), "rb") as fh:
                    data = fh.read()
                    g.record("train " + f, g.text(data) if f.endswith(".json") else data)
        g.cmd("train bad", [g.train, "--data", "nowhere", "-o", "model2"], outputs=())


def main():
    if len(sys.argv) < 2:
        raise SystemExit("usage: golden_outputs.py BUILD_DIR [MOCAP_DIR]")
    build = os.path.abspath(sys.argv[1])
    here = os.path.dirname(os.path.abspath(__file__))
    mocap = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else os.path.join(here, "..", "..", "shared", "data", "mocap"))
    g = Golden(build, mocap)
    try:
        n = run_programs(g)
        run_gltf_fbx(g)
        run_sessions(g)
        run_dataset_train(g)
    finally:
        shutil.rmtree(g.work, ignore_errors=True)
    for line in g.lines:
        print(line)
    total = hashlib.sha256("\n".join(g.lines).encode()).hexdigest()
    print("%s  ALL (%d hashes, %d program runs)" % (total, len(g.lines), n))


if __name__ == "__main__":
    main()
