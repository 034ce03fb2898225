#!/usr/bin/env python3
"""meo serve under slow, idle and greedy clients, and its session's memory budget (docs/LIMITS.md,
"meo serve" and "Session memory budget").

serve_test.py MEO CLIP [--edits N] [--budget BYTES|default]

Starts `meo serve CLIP --port 0` on 127.0.0.1 itself, then:
1. 16 slow clients (one header byte a second, from 127.0.0.2) and 16 idle connections (from
   127.0.0.3) are opened; a 17th client (127.0.0.1) must still be answered (printed: the time; the
   check is only "within 5 s").
2. Connections past the per-address cap get a 503 at once.
3. The slow and idle connections are closed by the server (request and keep-alive deadlines); a
   compressed body is refused (415), a 3 MiB chunked body is refused and a 5 MiB header line cut off.
4. With --edits N (and MEO_LIMITS=session_bytes=BUDGET set here, unless --budget default), N edits are posted to one session:
   every one must succeed, the session must stay within its budget (old motions dropped, the
   session JSON says how many), and the server's RSS growth is printed against the budget.
Prints "serve test: ok" at the end.
"""
import http.client
import json
import os
import re
import socket
import subprocess
import sys
import threading
import time

SLOW, IDLE, PER_ADDRESS = 16, 16, 16


def fail(message):
    print("serve test: FAILED: " + message)
    sys.exit(1)


def start(meo, clip, env):
    proc = subprocess.Popen([meo, "serve", clip, "--port", "0"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            env=env, text=True)
    deadline = time.time() + 60
    while time.time() < deadline:
        line = proc.stdout.readline()
        if not line:
            break
        m = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        if m:
            threading.Thread(target=lambda: [None for _ in proc.stdout], daemon=True).start()
            return proc, int(m.group(1))
    proc.kill()
    fail("meo serve did not start")


def connect(port, source):
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.bind((source, 0))
    s.connect(("127.0.0.1", port))
    return s


def request(port, method, path, body=None, timeout=5.0):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=timeout)
    headers = {"Content-Type": "application/json"} if body is not None else {}
    c.request(method, path, body=json.dumps(body) if body is not None else None, headers=headers)
    r = c.getresponse()
    data = r.read()
    c.close()
    return r.status, data


def rss_kb(pid, field="VmRSS"):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1])
    return 0


def closed_by_server(s, wait):
    """True when the server closed `s` within `wait` seconds (recv gives EOF or an error)."""
    s.settimeout(wait)
    try:
        while True:
            data = s.recv(4096)
            if not data:
                return True
    except socket.timeout:
        return False
    except OSError:
        return True


def connections(port):
    stop = threading.Event()
    slow = [connect(port, "127.0.0.2") for _ in range(SLOW)]
    idle = [connect(port, "127.0.0.3") for _ in range(IDLE)]
    header = f"GET /api/session HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nX-Slow: " + "a" * 100

    def drip():  # one header byte a second on every slow socket, never finishing the header
        for i in range(len(header)):
            if stop.wait(1.0 if i else 0.0):
                return
            for s in slow:
                try:
                    s.send(header[i].encode())
                except OSError:
                    pass

    t = threading.Thread(target=drip, daemon=True)
    t.start()
    time.sleep(1.5)
    t0 = time.monotonic()
    try:
        status, data = request(port, "GET", "/api/session", timeout=5.0)
    except OSError as e:
        fail(f"the 17th client was not answered within 5 s with {SLOW} slow and {IDLE} idle connections open: {e}")
    took = time.monotonic() - t0
    print(f"17th client answered in {took:.3f} s (HTTP {status}) with {SLOW} slow and {IDLE} idle connections open")
    if status != 200:
        fail(f"the 17th client got HTTP {status}: {data[:200]!r}")

    # Past the per-address cap: an immediate 503 (the first PER_ADDRESS stay open, idle).
    greedy = [connect(port, "127.0.0.4") for _ in range(PER_ADDRESS + 2)]
    extra = greedy[-1]
    extra.settimeout(2.0)
    t0 = time.monotonic()
    try:
        reply = extra.recv(4096)
    except OSError as e:
        reply = repr(e).encode()
    first_line = reply.split(b"\r\n")[0]
    print(f"connection {PER_ADDRESS + 2} from one address: {first_line!r} in {time.monotonic() - t0:.3f} s")
    if not reply.startswith(b"HTTP/1.1 503"):
        fail(f"a connection past the per-address cap was not refused with 503: {reply[:200]!r}")

    # The deadlines free the workers: idle connections after the keep-alive wait (5 s), slow ones
    # after the request deadline (10 s from their first byte).
    t0 = time.monotonic()
    if not all(closed_by_server(s, 8.0) for s in idle):
        fail("idle connections were not closed by the server within 8 s")
    print(f"idle connections closed by the server after {time.monotonic() - t0 + 1.5:.1f} s")
    if not all(closed_by_server(s, 12.0) for s in slow):
        fail("slow connections were not closed by the server within 12 s")
    print(f"slow connections closed by the server after {time.monotonic() - t0 + 1.5:.1f} s")
    stop.set()
    for s in slow + idle + greedy:
        s.close()
    bodies(port)
    status, _ = request(port, "GET", "/api/session")
    if status != 200:
        fail(f"after the slow clients, HTTP {status}")


def raw(port, data, wait=5.0):
    """What the server answers to `data` sent as is on a new connection (b"" when it just closes)."""
    s = connect(port, "127.0.0.5")
    s.settimeout(wait)
    try:
        s.sendall(data)
        out = b""
        while True:
            chunk = s.recv(65536)
            if not chunk:
                return out
            out += chunk
            if b"\r\n\r\n" in out:
                return out
    except OSError:
        return b""
    finally:
        s.close()


def bodies(port):
    """Bodies that would pass the size limit by other means: compressed, chunked, or endless headers."""
    head = f"POST /api/run HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Type: application/json\r\n"
    gz = raw(port, (head + "Content-Encoding: gzip\r\nContent-Length: 4\r\n\r\nabcd").encode())
    if not gz.startswith(b"HTTP/1.1 415"):
        fail(f"a gzip body was not refused with 415: {gz[:200]!r}")
    # A chunked body past the body bound: refused (413) or cut off, never held whole.
    t0 = time.monotonic()
    big = "".join("10000\r\n" + "a" * 0x10000 + "\r\n" for _ in range(48))  # 3 MiB in 64 KiB chunks
    chunked = raw(port, (head + "Transfer-Encoding: chunked\r\n\r\n" + big + "0\r\n\r\n").encode())
    if chunked.startswith(b"HTTP/1.1 200") or time.monotonic() - t0 > 5:
        fail(f"a 3 MiB chunked body was not cut off: {chunked[:200]!r}")
    t0 = time.monotonic()
    endless = raw(port, (f"GET /api/session HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nX-Long: " + "a" * (5 << 20)).encode())
    took = time.monotonic() - t0
    if endless.startswith(b"HTTP/1.1 200") or took > 5:
        fail(f"a 5 MiB header was not cut off: {endless[:100]!r} after {took:.1f} s")
    first = chunked.split(b"\r\n")[0] or b"closed"
    print(f"gzip body: 415; a 3 MiB chunked body: {first!r}; "
          f"a 5 MiB header line: connection closed after {took:.2f} s")


# Each edit slows the source down a lot (about 15 times as many frames, every block new), so a few
# dozen fill the budget; every fifth one is an undo.
PROGRAM = ("def edit():\n    load_motion(\"motion_0\")\n"
           + "    do_change_speed(\"slow\", at_global_moment(\"entire_motion\"), amount=\"a_lot\")\n" * 3
           + "    save_motion(\"motion_1\")\n")


def edits(port, pid, count, budget):
    status, data = request(port, "GET", "/api/session")
    before = rss_kb(pid)
    t0 = time.monotonic()
    for i in range(count):
        if i % 5 == 4:
            status, data = request(port, "POST", "/api/edit", {"instruction": "undo"}, timeout=60)
        else:
            status, data = request(port, "POST", "/api/run", {"program": PROGRAM, "from": 0}, timeout=60)
        if status != 200:
            fail(f"edit {i + 1} of {count}: HTTP {status}: {data[:300]!r}")
        if i % 20 == 19:  # the page shows the new motion
            index = json.loads(data)["index"]
            status, _ = request(port, "GET", f"/api/motions/{index}", timeout=60)
            if status != 200:
                fail(f"motion {index}: HTTP {status}")
    took = time.monotonic() - t0
    status, data = request(port, "GET", "/api/session")
    session = json.loads(data)
    memory = session["memory"]
    after, peak = rss_kb(pid), rss_kb(pid, "VmHWM")
    frames = sum(m["frames"] for m in session["motions"] if not m["dropped"])
    print(f"{count} edits in {took:.1f} s: {len(session['motions'])} motions, {memory['dropped']} dropped, "
          f"{frames} frames kept; kept {memory['kept_bytes'] / 2**20:.1f} MiB of a {budget / 2**20:.1f} MiB budget")
    print(f"RSS {before / 1024:.1f} MiB before, {after / 1024:.1f} MiB after (+{(after - before) / 1024:.1f} MiB, "
          f"{(after - before) * 1024 / budget:.2f} x the budget), peak {peak / 1024:.1f} MiB")
    if memory["budget_bytes"] != budget or memory["kept_bytes"] > budget:
        fail(f"the session passed its budget: {memory}")
    if memory["dropped"] == 0:
        fail("no motion was dropped: the edits did not reach the budget")
    # Under the sanitizer stage (ASAN_OPTIONS set) ASan's quarantine holds freed memory: printed only.
    if (after - before) * 1024 > 1.25 * budget and "ASAN_OPTIONS" not in os.environ:
        fail("RSS grew by more than 1.25 x the budget")
    # A dropped motion says so.
    first = next(m for m in session["motions"] if m["dropped"])
    status, data = request(port, "GET", f"/api/motions/{first['index']}")
    if status != 410 or b"memory budget" not in data:
        fail(f"a dropped motion: HTTP {status} {data[:200]!r}")


def main():
    args = sys.argv[1:]
    if len(args) < 2:
        print(__doc__)
        sys.exit(2)
    meo, clip = args[0], args[1]
    count = int(args[args.index("--edits") + 1]) if "--edits" in args else 0
    # --budget default: the library's default session budget (256 MiB), MEO_LIMITS left unset.
    budget_arg = args[args.index("--budget") + 1] if "--budget" in args else str(64 << 20)
    budget = 256 << 20 if budget_arg == "default" else int(budget_arg)
    env = dict(os.environ)
    env.pop("MEO_LIMITS", None)
    if count and budget_arg != "default":
        env["MEO_LIMITS"] = f"session_bytes={budget}"
    proc, port = start(meo, clip, env)
    try:
        connections(port)
        if count:
            edits(port, proc.pid, count, budget)
    finally:
        proc.terminate()
        proc.wait(timeout=10)
    print("serve test: ok")


if __name__ == "__main__":
    main()
