#!/usr/bin/env python3
"""Every source file of src/ and capi/ has a test (ctest test_map; docs/CONVENTIONS.md, "Tests").

Usage: test_map_test.py REPO

For each tracked src/**/*.cpp and capi/*.cpp with stem S, one of
  a tracked file named S_test.cpp, S_test.sh, S_test.py, S_test.mjs or test_S.py under tests/ or bindings/;
  a line "# covers PATH: TEST..." in tests/CMakeLists.txt, PATH the file's path from the root, naming
    one or more tests, each registered in a tests/**/CMakeLists.txt (add_test(NAME TEST ...) or
    meo_add_test(TEST ...), outside comments).
A covers line for a file that is not such a source, a second covers line for one file, a covers line
naming no test or a test not registered, and a "# covers" line not of that form are errors too.
Prints each problem and exits 1; prints "test map: ok" when there is none. Files are the ones git
tracks; outside a git checkout (a source archive), the files on disk.
"""
import os
import re
import subprocess
import sys

TEST_SUFFIXES = ("_test.cpp", "_test.sh", "_test.py", "_test.mjs")
SKIP_DIRS = {".git", "node_modules", "models", "__pycache__"}
COVERS_FILE = "tests/CMakeLists.txt"
COVERS = re.compile(r"^\s*#\s*covers\b(.*)$")
COVERS_FORM = re.compile(r"^\s+(?P<path>[^\s:]+):(?P<tests>(?:\s+[A-Za-z0-9_.-]+)+)\s*$")
ADD_TEST = re.compile(r"\badd_test\s*\(\s*NAME\s+([A-Za-z0-9_.-]+)(?=[\s)])")
MEO_ADD_TEST = re.compile(r"\bmeo_add_test\s*\(\s*([A-Za-z0-9_.-]+)(?=[\s)])")


def is_source(rel):
    """src/**/*.cpp and capi/*.cpp (capi's subfolders, if any, are not the C ABI's sources)."""
    if not rel.endswith(".cpp"):
        return False
    parts = rel.split("/")
    return (parts[0] == "src" and len(parts) >= 2) or (parts[0] == "capi" and len(parts) == 2)


def stem(rel):
    return os.path.basename(rel)[: -len(".cpp")]


def own_test_names(rel):
    """The file names a test of this source's own name may have."""
    s = stem(rel)
    return {s + suffix for suffix in TEST_SUFFIXES} | {"test_" + s + ".py"}


def strip_comments(text):
    """CMake text without its comments (a "#" outside a quoted string to the end of its line)."""
    out = []
    for line in text.split("\n"):
        quoted = False
        for i, ch in enumerate(line):
            if ch == '"' and (i == 0 or line[i - 1] != "\\"):
                quoted = not quoted
            elif ch == "#" and not quoted:
                line = line[:i]
                break
        out.append(line)
    return "\n".join(out)


def registered_tests(cmake_texts):
    """The ctest names the CMake files register; names built from variables are left out."""
    names = set()
    for text in cmake_texts.values():
        code = strip_comments(text)
        names.update(ADD_TEST.findall(code))
        names.update(MEO_ADD_TEST.findall(code))
    return names


def check(sources, files, cmake_texts):
    """The problems of a tree: `sources` its source paths, `files` every tracked path under tests/
    and bindings/, `cmake_texts` {path: text} of tests/**/CMakeLists.txt. Returns (errors, counts)."""
    errors = []
    test_files = {os.path.basename(f) for f in files}
    registered = registered_tests(cmake_texts)
    source_set = set(sources)
    covered = {}
    for number, line in enumerate(cmake_texts.get(COVERS_FILE, "").split("\n"), 1):
        m = COVERS.match(line)
        if not m:
            continue
        where = "%s:%d" % (COVERS_FILE, number)
        form = COVERS_FORM.match(m.group(1))
        if not form:
            errors.append('%s: "%s" is not of the form "# covers PATH: TEST..."' % (where, line.strip()))
            continue
        path, tests = form.group("path"), form.group("tests").split()
        if path not in source_set:
            errors.append("%s: covers %s, which is no tracked source file of src/ or capi/" % (where, path))
            continue
        if path in covered:
            errors.append("%s: a second covers line for %s (the first is line %d)" % (where, path, covered[path][0]))
            continue
        missing = [t for t in tests if t not in registered]
        if missing:
            errors.append("%s: covers %s with %s, registered by no add_test or meo_add_test in tests/"
                          % (where, path, ", ".join(missing)))
        covered[path] = (number, tests)
    own = 0
    for src in sorted(sources):
        if own_test_names(src) & test_files:
            own += 1
        elif src not in covered:
            errors.append("%s: no test named %s_test.* or test_%s.py under tests/ or bindings/, and no "
                          '"# covers %s: TEST..." line in %s' % (src, stem(src), stem(src), src, COVERS_FILE))
    return errors, {"sources": len(sources), "own": own, "covered": len(covered)}


def tracked_files(repo):
    """The paths git tracks in REPO, or None outside a git checkout."""
    try:
        out = subprocess.run(["git", "-C", repo, "ls-files", "-z"], stdout=subprocess.PIPE,
                             stderr=subprocess.DEVNULL, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    return [p for p in out.decode("utf-8", "replace").split("\0") if p]


def files_on_disk(repo):
    for top in ("src", "capi", "tests", "bindings"):
        for root, dirs, names in os.walk(os.path.join(repo, top)):
            dirs[:] = sorted(d for d in dirs if d not in SKIP_DIRS and not d.startswith("build"))
            for n in sorted(names):
                yield os.path.relpath(os.path.join(root, n), repo).replace(os.sep, "/")


def read_tree(repo):
    paths = tracked_files(repo)
    if paths is None:
        paths = list(files_on_disk(repo))
    paths = [p for p in paths if os.path.isfile(os.path.join(repo, p))]  # tracked but deleted: gone
    sources = [p for p in paths if is_source(p)]
    files = [p for p in paths if p.startswith(("tests/", "bindings/"))]
    cmake_texts = {}
    for p in files:
        if p.startswith("tests/") and os.path.basename(p) == "CMakeLists.txt":
            with open(os.path.join(repo, p), encoding="utf-8") as f:
                cmake_texts[p] = f.read()
    return sources, files, cmake_texts


def self_test():
    """The checker finds each kind of problem, and passes a good map (so this test can fail)."""
    sources = ["src/core/a.cpp", "src/core/b.cpp", "src/x/c.cpp", "capi/d.cpp", "src/e.cpp", "src/f.cpp",
               "src/g.cpp", "capi/h.cpp"]
    files = ["tests/core/a_test.cpp", "bindings/python/tests/test_d.py", "tests/capi/CMakeLists.txt",
             "tests/CMakeLists.txt", "tests/core/ab_test.cpp"]
    cmake = {
        "tests/CMakeLists.txt": "\n".join([
            "meo_add_test(a_test LABELS unit SOURCES core/a_test.cpp)",
            'add_test(NAME cli_smoke COMMAND x) # meo_add_test(only_in_a_comment',
            "# meo_add_test(commented_test LABELS unit SOURCES x.cpp)",
            "# covers src/core/b.cpp: a_test capi_test",          # good: two registered tests
            "# covers src/x/c.cpp: a_test unknown_test",          # 5: unknown_test is not registered
            "# covers src/gone.cpp: a_test",                      # 6: no such source
            "# covers src/core/b.cpp: cli_smoke",                 # 7: a second line for b.cpp
            "# covers src/e.cpp:",                                # 8: no test named
            "# covers src/f.cpp: commented_test",                 # 9: registered only in a comment
            "# covers src/g.cpp: only_in_a_comment",              # 10: registered only in a comment
        ]),
        "tests/capi/CMakeLists.txt": "add_test(NAME capi_test COMMAND capi_test)\n",
    }
    errors, counts = check(sources, files, cmake)
    want = ["tests/CMakeLists.txt:5: covers src/x/c.cpp with unknown_test",
            "tests/CMakeLists.txt:6: covers src/gone.cpp",
            "tests/CMakeLists.txt:7: a second covers line for src/core/b.cpp",
            'tests/CMakeLists.txt:8: "# covers src/e.cpp:" is not of the form',
            "tests/CMakeLists.txt:9: covers src/f.cpp with commented_test",
            "tests/CMakeLists.txt:10: covers src/g.cpp with only_in_a_comment",
            "src/e.cpp: no test", "capi/h.cpp: no test"]
    ok = len(errors) == len(want) and all(any(e.startswith(w) for e in errors) for w in want)
    ok = ok and counts == {"sources": 8, "own": 2, "covered": 4}
    # The good part alone passes.
    good, _ = check(["src/core/a.cpp", "src/core/b.cpp", "capi/d.cpp"], files,
                    {"tests/CMakeLists.txt": cmake["tests/CMakeLists.txt"].split("\n# covers src/x")[0],
                     "tests/capi/CMakeLists.txt": cmake["tests/capi/CMakeLists.txt"]})
    ok = ok and good == []
    if not ok:
        print("test map: FAILED: the checker's self-test found %s (counts %s) and, on the good map, %s"
              % (errors, counts, good))
    return ok


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    repo = sys.argv[1]
    if not self_test():
        return 1
    sources, files, cmake_texts = read_tree(repo)
    if len(sources) < 50 or COVERS_FILE not in cmake_texts:
        print("test map: FAILED: only %d source files found and %s %s; is %s the repository?"
              % (len(sources), COVERS_FILE, "read" if COVERS_FILE in cmake_texts else "missing", repo))
        return 1
    errors, counts = check(sources, files, cmake_texts)
    for e in errors:
        print(e)
    if errors:
        print("test map: FAILED: %d problems" % len(errors))
        return 1
    print("test map: ok (%d source files: %d with a test of their name, %d by covers lines)"
          % (counts["sources"], counts["own"], counts["covered"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
