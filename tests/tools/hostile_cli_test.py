#!/usr/bin/env python3
"""The second hardening round's hostile files, rerun through the CLI (docs/LIMITS.md, "Hostile files,
rerun").

hostile_cli_test.py MEO HOSTILE_FILES CLIP.bvh

HOSTILE_FILES (tests/tools/hostile_files.cpp) writes each input into a fresh folder; each case runs
`meo` on one and checks what the issue asks: a refusal exits 1 (never a signal) with a message naming
the limit or the problem, leaves no output file, peaks under 500 MB of RSS and ends within 5 s; a valid
input converts and what meo wrote converts again. Prints one line per case (exit,
seconds, peak RSS) and "hostile cli test: ok".
"""
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import threading
import time

MAX_RSS_MB, MAX_SECONDS = 500, 5.0
# Under the sanitizer stage (scripts/sanitize.sh sets ASAN_OPTIONS) ASan's shadow memory and quarantine
# change RSS and time: they are printed, not checked.
SANITIZED = "ASAN_OPTIONS" in os.environ


def run(cmd, env=None, stack_kb=None, limit=60.0):
    """(exit status or -signal, seconds, peak RSS in MB, stderr) of one command."""
    def small_stack():
        if stack_kb:
            resource.setrlimit(resource.RLIMIT_STACK, (stack_kb * 1024, stack_kb * 1024))

    full_env = dict(os.environ)
    full_env.pop("MEO_LIMITS", None)
    full_env.update(env or {})
    t0 = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=full_env,
                            preexec_fn=small_stack)
    timer = threading.Timer(limit, proc.kill)
    timer.start()
    err = proc.stderr.read().decode(errors="replace")
    _, status, usage = os.wait4(proc.pid, 0)
    timer.cancel()
    seconds = time.monotonic() - t0
    code = os.waitstatus_to_exitcode(status)
    proc.returncode = code
    return code, seconds, usage.ru_maxrss / 1024.0, err


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        sys.exit(2)
    meo, generator, clip = sys.argv[1:]
    work = tempfile.mkdtemp(prefix="meo_hostile_cli_")
    files = os.path.join(work, "in")
    subprocess.run([generator, files], check=True, stdout=subprocess.DEVNULL)
    out_dir = os.path.join(work, "out")
    os.makedirs(out_dir)
    passwd_size = str(os.path.getsize("/etc/passwd"))
    failures = []

    def case(label, args, expect, words=(), env=None, stack_kb=None, forbidden=(), output=None):
        """args: meo's arguments, with {in} a file in HOSTILE_FILES' folder and {out} the output."""
        out = os.path.join(out_dir, output) if output else None
        cmd = [meo] + [a.replace("{in}", files).replace("{out}", out or "") for a in args]
        code, seconds, rss, err = run(cmd, env, stack_kb)
        message = err.strip().splitlines()[-1] if err.strip() else ""
        print(f"{label:<34} exit {code:>3}  {seconds:5.2f} s  {rss:6.1f} MB  {message[:150]}")
        problems = []
        if code != expect:
            problems.append(f"exit {code}, expected {expect}")
        if seconds > MAX_SECONDS and not SANITIZED:
            problems.append(f"{seconds:.1f} s, more than {MAX_SECONDS} s")
        if rss > MAX_RSS_MB and not SANITIZED:
            problems.append(f"peak RSS {rss:.0f} MB, more than {MAX_RSS_MB} MB")
        for w in words:
            if w not in err:
                problems.append(f"the message does not say {w!r}")
        for w in forbidden:
            if w in err:
                problems.append(f"the message reveals {w!r}")
        if out and expect != 0 and os.path.exists(out):
            problems.append(f"{output} was written")
        if out and expect != 0:
            leftovers = [f for f in os.listdir(out_dir) if ".meo-" in f]
            if leftovers:
                problems.append(f"temporaries left: {leftovers}")
        if out and expect == 0:  # what meo wrote, meo reads back (and writes again)
            again = os.path.join(out_dir, "again.bvh")
            back, _, _, back_err = run([meo, "convert", out, again])
            if back != 0:
                problems.append(f"meo convert of the file it wrote: exit {back}: {back_err.strip()[:200]}")
            if os.path.exists(again):
                os.remove(again)
        if problems:
            failures.append(f"{label}: " + "; ".join(problems))
        if out and os.path.exists(out):
            os.remove(out)

    case("1 repeated channels", ["convert", "{in}/d01_repeated_channels.gltf", "{out}"], 0, output="d01.bvh")
    case("1 repeated channels, to glTF", ["convert", "{in}/d01_repeated_channels.gltf", "{out}"], 0,
         output="d01.gltf")
    case("2 JSON 20,000 deep", ["convert", "{in}/d02_deep_json.gltf", "{out}"], 1, ["json_depth"], output="d02.bvh")
    case("2 JSON 20,000 deep, 1 MiB stack", ["convert", "{in}/d02_deep_json.gltf", "{out}"], 1, ["json_depth"],
         stack_kb=1024, output="d02.bvh")
    case("2 JSON 20,000 deep, info", ["info", "{in}/d02_deep_json.gltf"], 1, ["json_depth"])
    case("3 20,000 channels x 100k keys", ["convert", "{in}/d03_shared_sampler.gltf", "{out}"], 1,
         ["animation_keys"], env={"MEO_LIMITS": "joints=30000"}, output="d03.bvh")
    case("3 the same, default limits", ["convert", "{in}/d03_shared_sampler.gltf", "{out}"], 1, output="d03.bvh")
    case("4 60k still ancestors x 30k frames", ["convert", "{in}/d04_tall_still.gltf", "{out}"], 0, output="d04.bvh")
    case("4 60k animated ancestors", ["convert", "{in}/d04_tall_animated.gltf", "{out}"], 1, ["frame_joints"],
         output="d04a.bvh")
    case("5 buffer symlinked to /etc/passwd", ["convert", "{in}/d05/outside_link.gltf", "{out}"], 1,
         ["link.bin", "inside the glTF's folder"], forbidden=["/etc/passwd", passwd_size, "root:"],
         output="d05.bvh")
    case("5 ... as --template", ["convert", clip, "{out}", "--template", "{in}/d05/outside_link.gltf"], 1,
         ["link.bin"], forbidden=["/etc/passwd", passwd_size, "root:"], output="d05.gltf")
    case("5 buffer inside the folder", ["convert", "{in}/d05/good.gltf", "{out}"], 0, output="d05good.bvh")
    for depth in (1500, 10000):
        for ext in ("fbx", "bin.fbx"):
            case(f"6 FBX chain {depth} deep .{ext}", ["convert", f"{{in}}/d06_chain{depth}.{ext}", "{out}"], 1,
                 ["node_depth"], stack_kb=1024 if depth == 1500 else None, output="d06.bvh")
    case("9 names and End Sites", ["convert", "{in}/d09_names_end_sites.gltf", "{out}"], 0, output="d09.bvh")
    for name in ("d10_translation_1e308", "d10_translation_3e38", "d10_scale_1e300"):
        case(f"10 {name[4:]}", ["convert", f"{{in}}/{name}.gltf", "{out}"], 1, output="d10.bvh")
    case("10 info on 1e308", ["info", "{in}/d10_translation_1e308.gltf"], 1, forbidden=["nan"])
    case("11 MEO_LIMITS=frames=abc", ["info", clip], 0, ["warning", "frames"],
         env={"MEO_LIMITS": "frames=abc,joints=5000"})

    shutil.rmtree(work, ignore_errors=True)
    if failures:
        print("hostile cli test: FAILED\n  " + "\n  ".join(failures))
        sys.exit(1)
    print("hostile cli test: ok")


if __name__ == "__main__":
    main()
