#!/usr/bin/env python3
"""Every citation of a documentation section in the tree names a heading that exists (ctest
doc_refs; docs/ARCHITECTURE.md says source comments cite the docs by section name).

Usage: doc_refs_test.py REPO

A citation is one of
  (docs/X.md, "Section")                 and (docs/X.md section N, "Section"), "A" and "B" both checked
  docs/X.md section N                    a heading numbered "N." must exist in docs/X.md
  "Section" (docs/X.md)                  and section "Section" of docs/X.md
and, inside docs/, the same forms with X.md for a sibling page. A citation may run over a line break
in a comment (`//`, `#`, ` *` continuation). "Section" matches a heading of any level whose text,
without a leading "N. ", is "Section" or starts with "Section (" (a heading that names its file or
command in parentheses). Headings inside fenced code blocks do not count. Prints each broken
citation with its file and line and exits 1; prints "doc refs: ok" when there is none.
"""
import os
import re
import sys

EXTENSIONS = (".c", ".h", ".cpp", ".hpp", ".cc", ".py", ".sh", ".cmake", ".md", ".cs", ".js", ".mjs",
              ".html", ".css", ".txt", ".in", ".config")
SKIP_DIRS = {".git", "node_modules", "models", "__pycache__"}
SCANNED = ("src", "include", "capi", "tools", "bindings", "tests", "scripts", "cmake", "bench", "docs",
           "examples")
TOP_FILES = ("CMakeLists.txt", "README.md")
SELF = "tests/docs/doc_refs_test.py"  # its self-test cites missing sections on purpose

PAGE = r"(?P<page>(?:docs/)?[A-Z][A-Z_]*\.md)"
NAME = r'"(?P<name>[^"\n]+)"'
MORE = r'(?P<more>(?:\s*(?:,|and)\s*"[^"\n]+")*)'
NAMED = re.compile(PAGE + r"(?:\s+section\s+(?P<num>\d+))?\s*,\s*" + NAME + MORE)
NUMBERED = re.compile(PAGE + r"\s+sections?\s+(?P<num>\d+)(?!\s*,\s*\")")
NAME_BEFORE = re.compile(r"\"(?P<name>[A-Z][^\"\n=<]*)\"" + r"\s*\(" + PAGE + r"\)")
SECTION_OF = re.compile(r'section\s+' + NAME + r"\s+of\s+" + PAGE)
# A line break inside a comment: the newline, indentation and the comment marker.
CONTINUATION = re.compile(r"\n[ \t]*(?://+|#+|\*(?!/)|--)?[ \t]*")


def headings(path):
    """The heading texts of a Markdown file, each with and without its leading number, and the numbers."""
    names, numbers = set(), set()
    fenced = False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("```"):
                fenced = not fenced
                continue
            m = re.match(r"#{1,6}\s+(.*?)\s*#*\s*$", line)
            if fenced or not m:
                continue
            text = m.group(1)
            num = re.match(r"(\d+)\.\s+(.*)", text)
            if num:
                numbers.add(num.group(1))
                text = num.group(2)
            names.add(text)
    return names, numbers


def name_exists(name, names):
    return any(h == name or h.startswith(name + " (") for h in names)


class Checker:
    def __init__(self, repo):
        self.repo = repo
        self.cache = {}
        self.count = 0
        self.errors = []

    def page(self, cited, source):
        """The docs page a citation names: docs/X.md from the root, X.md beside a page in docs/."""
        if cited.startswith("docs/"):
            rel = cited
        elif os.path.dirname(source) == "docs":
            rel = "docs/" + cited
        else:
            return None  # X.md outside docs/ is another directory's file (bindings/.../README.md)
        if rel not in self.cache:
            path = os.path.join(self.repo, rel)
            self.cache[rel] = headings(path) if os.path.isfile(path) else None
        return rel, self.cache[rel]

    def check(self, source, line, cited, names=(), number=None):
        found = self.page(cited, source)
        if found is None:
            return
        rel, heads = found
        self.count += 1
        where = "%s:%d" % (source, line)
        if heads is None:
            self.errors.append("%s: cites %s, which does not exist" % (where, rel))
            return
        if number is not None and number not in heads[1]:
            self.errors.append("%s: cites %s section %s, which has no heading numbered %s" % (where, rel, number, number))
        for name in names:
            if not name_exists(name, heads[0]):
                self.errors.append('%s: cites %s, "%s": no such heading' % (where, rel, name))

    def scan_text(self, source, text):
        # Join comment continuations into one line each, remembering where each original line starts
        # in the joined text, so a citation over a line break is found and reported at its first line.
        parts, line_starts, pos, last = [], [(0, 1)], 0, 0
        for m in CONTINUATION.finditer(text):
            parts.append(text[last:m.start()])
            pos += m.start() - last
            parts.append(" ")
            pos += 1
            last = m.end()
            line_starts.append((pos, text.count("\n", 0, m.end()) + 1))
        parts.append(text[last:])
        joined = "".join(parts)

        def line_at(at):
            line = 1
            for start, ln in line_starts:
                if start > at:
                    break
                line = ln
            return line

        for m in NAMED.finditer(joined):
            more = re.findall(r'"([^"\n]+)"', m.group("more") or "")
            self.check(source, line_at(m.start()), m.group("page"), [m.group("name")] + more, m.group("num"))
        for m in NUMBERED.finditer(joined):
            self.check(source, line_at(m.start()), m.group("page"), (), m.group("num"))
        for rx in (NAME_BEFORE, SECTION_OF):
            for m in rx.finditer(joined):
                self.check(source, line_at(m.start()), m.group("page"), [m.group("name")])

    def scan_file(self, rel):
        try:
            with open(os.path.join(self.repo, rel), encoding="utf-8") as f:
                text = f.read()
        except (UnicodeDecodeError, OSError):
            return
        self.scan_text(rel, text)


def files(repo):
    for top in TOP_FILES:
        if os.path.isfile(os.path.join(repo, top)):
            yield top
    for d in SCANNED:
        for root, dirs, names in os.walk(os.path.join(repo, d)):
            dirs[:] = sorted(x for x in dirs if x not in SKIP_DIRS and not x.startswith("build"))
            for n in sorted(names):
                rel = os.path.relpath(os.path.join(root, n), repo)
                if (n.endswith(EXTENSIONS) or n == "CMakeLists.txt") and rel != SELF:
                    yield rel


def self_test(repo):
    """The checker finds a broken citation of each form, and passes good ones (so this test can fail)."""
    c = Checker(repo)
    c.scan_text("src/x.cpp", '// a (docs/ARCHITECTURE.md, "No Such Section Here") b\n'
                             '// c (docs/ARCHITECTURE.md, "Typed\n// programs") d (docs/NO_PAGE.md, "X")\n'
                             "# docs/ARCHITECTURE.md section 99\n"
                             '"No such heading" (docs/ENGINE.md)\n')
    want = ["src/x.cpp:1", "src/x.cpp:3: cites docs/NO_PAGE.md", "src/x.cpp:4", "src/x.cpp:5"]
    ok = len(c.errors) == 4 and all(any(e.startswith(w) for e in c.errors) for w in want)
    if not ok:
        print("doc refs: FAILED: the checker's self-test found %s" % c.errors)
    return ok


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    repo = sys.argv[1]
    if not self_test(repo):
        return 1
    c = Checker(repo)
    n = 0
    for rel in files(repo):
        c.scan_file(rel)
        n += 1
    if c.count < 50:
        print("doc refs: FAILED: only %d citations found in %d files; is %s the repository?" % (c.count, n, repo))
        return 1
    for e in c.errors:
        print(e)
    if c.errors:
        print("doc refs: FAILED: %d broken citations of %d" % (len(c.errors), c.count))
        return 1
    print("doc refs: ok (%d citations in %d files)" % (c.count, n))
    return 0


if __name__ == "__main__":
    sys.exit(main())
