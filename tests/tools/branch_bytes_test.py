"""Branching by index, through every front end (docs/HOSTS.md, "Branching"): after two edits, an
edit from motion_0 gives the same BVH bytes through the Python package (Session.edit(start=0)) and
`meo serve` (POST /api/edit with "from": 0), and differs from the same note on the latest motion, so
the comparison is not of two copies. The Blender add-on's branch is compared with the package inside
Blender (tests/blender/addon_test.py). Also checks that no front end rewrites program text to branch
(load_motion/save_motion names edited after translation).

Usage: branch_bytes_test.py MEO REPO CLIP  (PYTHONPATH and MEO_LIBRARY from ctest)
"""
import hashlib
import json
import pathlib
import re
import subprocess
import sys
import threading
import time
import http.client

import meo

NOTES = ["kick higher", "raise your right hand"]
BRANCH = "raise your left hand"


def fail(message):
    print("branch bytes test: FAILED: " + message)
    sys.exit(1)


def request(port, method, path, body=None):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
    c.request(method, path, body=json.dumps(body) if body is not None else None,
              headers={"Content-Type": "application/json"} if body is not None else {})
    r = c.getresponse()
    data = r.read()
    c.close()
    return r.status, data


def serve_bytes(meo_cli, clip):
    proc = subprocess.Popen([meo_cli, "serve", clip, "--port", "0"], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    try:
        port = None
        deadline = time.time() + 60
        while time.time() < deadline and port is None:
            line = proc.stdout.readline()
            if not line:
                break
            m = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
            port = int(m.group(1)) if m else None
        if port is None:
            fail("meo serve did not start")
        threading.Thread(target=lambda: [None for _ in proc.stdout], daemon=True).start()
        for note in NOTES:
            status, data = request(port, "POST", "/api/edit", {"instruction": note})
            if status != 200:
                fail(f"meo serve: {note!r}: {status} {data[:200]!r}")
        status, data = request(port, "POST", "/api/edit", {"instruction": BRANCH, "from": 0})
        if status != 200:
            fail(f"meo serve: {BRANCH!r} from motion_0: {status} {data[:200]!r}")
        entry = json.loads(data)
        status, bvh = request(port, "GET", "/api/motions/3/bvh")
        if status != 200:
            fail(f"meo serve: GET /api/motions/3/bvh: {status}")
        return bvh, entry
    finally:
        proc.kill()
        proc.wait()


def package_bytes(clip, start):
    with meo.load(clip) as m, meo.Session(m) as s:
        for note in NOTES:
            s.edit(note)
        s.edit(BRANCH, start=start)
        load = s.report(3)["load"]
        with s.motion(3) as out:
            return out.to_bvh_bytes(), load


def no_text_rewrites(repo):
    """Front ends branch by index: none edits a program's motion names after translation."""
    patterns = [re.compile(r"re\.sub\([^\n]*(load|save)_motion"), re.compile(r"replace\([^\n]*(load|save)_motion"),
                re.compile(r"\bprogram\.(load|save)\s*="), re.compile(r"SelectedTranslator")]
    files = list((repo / "bindings").rglob("*.py")) + list((repo / "bindings").rglob("*.cs")) + \
        list((repo / "tools").glob("*.cpp")) + list((repo / "tools").glob("*.hpp")) + list((repo / "capi").glob("*.cpp"))
    found = []
    for f in files:
        for n, line in enumerate(f.read_text(errors="replace").splitlines(), 1):
            if any(p.search(line) for p in patterns):
                found.append(f"{f.relative_to(repo)}:{n}: {line.strip()}")
    if found:
        fail("program text is rewritten to branch: " + "; ".join(found))
    print(f"branch bytes test: {len(files)} front-end files branch by index (no program text rewritten)")


def main():
    meo_cli, repo, clip = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3]
    no_text_rewrites(repo)
    package, load = package_bytes(clip, 0)
    if load != "motion_0":
        fail(f"the package's branch loads {load}, not motion_0")
    latest, _ = package_bytes(clip, -1)
    if latest == package:
        fail("the edit from motion_0 equals the edit on the latest motion: the test compares copies")
    served, entry = serve_bytes(meo_cli, clip)
    sha = lambda b: hashlib.sha256(b).hexdigest()[:16]
    if served != package:
        fail(f"meo serve's branch ({len(served)} bytes, {sha(served)}) differs from the package's "
             f"({len(package)} bytes, {sha(package)})")
    print(f"branch bytes test: motion_3 from motion_0 is {len(package)} bytes ({sha(package)}) through the "
          f"package and meo serve; on the latest motion it differs ({sha(latest)})")
    print("branch bytes test: ok")


if __name__ == "__main__":
    main()
