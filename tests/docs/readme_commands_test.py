#!/usr/bin/env python3
"""Runs every fenced shell block of README.md, and its Python blocks, on the repository's own data
(ctest readme_commands; README.md, "Layout", says so to the reader).

Usage: readme_commands_test.py REPO BUILD MOCAP

The commands run in a scratch copy of the checkout's layout: REPO's entries linked, `build` linked to
BUILD, `../shared` to the shared folder holding MOCAP, and `my.bvh` a copy of a real clip
(cmu-daz/martial/04.bvh, a take with kicks). Each ```sh / ```bash block runs, in README order, in one
bash process (`set -eo pipefail`, so `export PATH=...` in one block holds for the next); each
```python block runs with /usr/bin/python3, and each ```c block is compiled inside main() against this
build's libmeo and run (`kick.bvh` a copy of my.bvh). A command writing `-o FILE` must leave FILE
non-empty.

An HTML comment right before a block, invisible on the rendered page, changes how a command
starting with PREFIX is run:
  <!-- readme-test: skip PREFIX: REASON -->    not run; listed as SKIPPED with REASON
  <!-- readme-test: server PREFIX: REASON -->  a server: started with --port 0 added (a free port,
      never one in use), its page fetched once the URL is printed, then stopped
Other fenced blocks are listed as not run, with their language.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

SHELL = ("sh", "bash", "shell")
CLIP = "cmu-daz/martial/04.bvh"
DIRECTIVE = re.compile(r"<!--\s*readme-test:\s*(skip|server)\s+(.+?):\s*(.+?)\s*-->")

PRELUDE = r"""
readme_skip() { echo "SKIPPED: $1 -- $2"; }
readme_server() {
  local log; log=$(mktemp)
  echo "+ $1 --port 0   (a server: started, its page fetched, stopped)"
  eval "$1 --port 0" >"$log" 2>&1 &
  local pid=$! url="" i
  for i in $(seq 1 600); do
    url=$(grep -o 'http://[^ ]*/' "$log" | head -1) && [ -n "$url" ] && break
    kill -0 "$pid" 2>/dev/null || { cat "$log"; echo "server exited before printing its URL"; return 1; }
    sleep 0.1
  done
  [ -n "$url" ] || { kill "$pid"; cat "$log"; echo "no URL after 60 s"; return 1; }
  /usr/bin/python3 -c 'import sys, urllib.request; b = urllib.request.urlopen(sys.argv[1], timeout=30).read(); \
assert b"<html" in b.lower(), b[:200]; print("  fetched", sys.argv[1], len(b), "bytes")' "$url" || { kill "$pid"; return 1; }
  kill "$pid"; wait "$pid" 2>/dev/null || true
}
readme_output() { [ -s "$1" ] || { echo "FAILED: '$2' did not write $1"; exit 1; }; }
"""


def blocks(readme_text):
    """(language, first line number, [lines], [(kind, prefix, reason)]) for every fenced block."""
    out, pending, current = [], [], None
    for number, line in enumerate(readme_text.splitlines(), 1):
        if current is not None:
            if line.startswith("```"):
                out.append(current)
                current = None
            else:
                current[2].append(line)
            continue
        m = DIRECTIVE.search(line)
        if m:
            pending.append(m.groups())
        elif line.startswith("```"):
            current = (line[3:].strip(), number + 1, [], pending)
            pending = []
        elif line.strip():
            pending = []
    return out


def commands(lines):
    """The block's lines with backslash continuations joined."""
    joined, buf = [], ""
    for line in lines:
        if line.rstrip().endswith("\\"):
            buf += line.rstrip()[:-1] + " "
            continue
        joined.append(buf + line)
        buf = ""
    return joined


def quote(text):
    return "'" + text.replace("'", "'\\''") + "'"


def shell_line(command, directives, counts):
    """The bash text that runs one README command (or says why it does not)."""
    text = command.strip()
    if not text or text.startswith("#"):
        return ""
    code = text.split(" #")[0].rstrip()  # the command without its trailing comment
    for kind, prefix, reason in directives:
        if code.startswith(prefix):
            counts[kind] += 1
            return f"readme_skip {quote(code)} {quote(reason)}\n" if kind == "skip" else f"readme_server {quote(code)}\n"
    counts["run"] += 1
    out = f"echo {quote('+ ' + code)}\n{code}\n"
    for target in re.findall(r"(?:^|\s)-o\s+(\S+)", code):
        out += f"readme_output {quote(target)} {quote(code)}\n"
    return out


def scratch_checkout(repo, build, mocap):
    """A folder laid out like the checkout, holding my.bvh; returns its path."""
    root = tempfile.mkdtemp(prefix="meo-readme-")
    work = os.path.join(root, "meo")
    os.mkdir(work)
    for name in os.listdir(repo):
        if name in (".git", "out") or name.startswith("build"):
            continue
        os.symlink(os.path.join(repo, name), os.path.join(work, name))
    os.symlink(build, os.path.join(work, "build"))
    os.symlink(os.path.realpath(os.path.join(mocap, "..", "..")), os.path.join(root, "shared"))
    shutil.copyfile(os.path.join(mocap, CLIP), os.path.join(work, "my.bvh"))
    return root, work


def run_c(repo, work, code):
    """Compiles a README C fragment inside main() against this build's libmeo and runs it in `work`."""
    lib = os.path.dirname(os.path.realpath(os.environ["MEO_LIBRARY"]))
    source, program = os.path.join(work, "readme_block.c"), os.path.join(work, "readme_block")
    with open(source, "w", encoding="utf-8") as f:
        f.write("#include <stdio.h>\n#include <meo/meo.h>\nint main(void) {\n" + code + "\nreturn 0;\n}\n")
    shutil.copyfile(os.path.join(work, "my.bvh"), os.path.join(work, "kick.bvh"))
    built = subprocess.run(["cc", "-std=c99", "-Wall", "-Werror", "-I", os.path.join(repo, "include"), source,
                            "-o", program, "-L", lib, "-lmeo", "-Wl,-rpath," + lib])
    if built.returncode != 0:
        return built.returncode
    out = os.path.join(work, "kick_higher.bvh")
    if os.path.exists(out):
        os.remove(out)  # the Python block writes it too
    ran = subprocess.run([program], cwd=work)
    if ran.returncode != 0:
        return ran.returncode
    if not os.path.exists(out) or os.path.getsize(out) == 0:
        print("the C block wrote no kick_higher.bvh")
        return 1
    return 0


def main():
    repo, build, mocap = (os.path.realpath(a) for a in sys.argv[1:4])
    with open(os.path.join(repo, "README.md"), encoding="utf-8") as f:
        found = blocks(f.read())
    root, work = scratch_checkout(repo, build, mocap)
    print(f"readme commands: in {work}; my.bvh is a copy of {CLIP}")
    counts = {"run": 0, "skip": 0, "server": 0}
    script, python_blocks, c_blocks = "set -eo pipefail\n" + PRELUDE, [], []
    for language, line, lines, directives in found:
        if language in SHELL:
            script += f"echo '=== README.md line {line} ({language})'\n"
            script += "".join(shell_line(c, directives, counts) for c in commands(lines))
        elif language == "python":
            python_blocks.append((line, "\n".join(lines)))
        elif language == "c":
            c_blocks.append((line, "\n".join(lines)))
        else:
            print(f"NOT RUN: the {language or 'plain'} block at README.md line {line} (not shell, Python or C)")
    try:
        env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
        shell = subprocess.run(["bash", "-c", script], cwd=work, env=env)
        if shell.returncode != 0:
            print(f"readme commands: FAILED (a shell block exited {shell.returncode})")
            return 1
        for line, code in python_blocks:
            print(f"=== README.md line {line} (python)")
            py = subprocess.run(["/usr/bin/python3", "-c", code], cwd=work,
                                env=dict(env, PYTHONPATH=os.path.join(work, "bindings", "python")))
            if py.returncode != 0:
                print(f"readme commands: FAILED (the Python block at line {line} exited {py.returncode})")
                return 1
        for line, code in c_blocks:
            print(f"=== README.md line {line} (c, inside main(), kick.bvh a copy of my.bvh)")
            if run_c(repo, work, code) != 0:
                print(f"readme commands: FAILED (the C block at line {line})")
                return 1
    finally:
        shutil.rmtree(root, ignore_errors=True)
    if counts["run"] < 8:
        print(f"readme commands: FAILED: only {counts['run']} commands found to run")
        return 1
    print(f"readme commands: {counts['run']} run, {counts['server']} servers started and stopped, "
          f"{len(python_blocks)} Python and {len(c_blocks)} C blocks run, {counts['skip']} skipped (listed above)")
    print("readme commands: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
