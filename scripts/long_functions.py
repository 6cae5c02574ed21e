#!/usr/bin/python3
"""Lists C++ functions longer than a limit (default 80 lines), longest first.

Usage: /usr/bin/python3 scripts/long_functions.py [--limit N] [--allow NAME ...] [PATH ...]  (default: src)

Exit status: 0 when every function over the limit is allowed (--allow, a
qualified name such as Renderer::render; may be repeated), 1 when any other is
over it, 2 for bad arguments. The ctest `long_functions` runs it on src/.

A simple brace counter, not a parser: comments, strings and character
literals are blanked first; a function is a top-level-in-its-scope brace block
whose opening is preceded by a ")" (optionally followed by const, noexcept,
override, an initializer list or a trailing return type) and which is not a
control statement, lambda or class body. Its length is counted from the line
holding its name to the line of its closing brace, both included.
"""
import os
import re
import sys

CONTROL = {"if", "for", "while", "switch", "catch", "do", "else", "return"}


def blank(text):
    """Comments, string and char literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = ")" + m.group(1) + '"'
            j = text.find(end, i + m.end())
            j = n if j < 0 else j + len(end)
            out.append('"' + re.sub(r"[^\n]", " ", text[i + 1:j - 1]) + '"')
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum() and i + 1 < n and text[i + 1].isalnum():
                out.append(c)  # digit separator 1'000
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (min(j, n) - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(text):
    """(name, first line, last line) of each function body in `text` (blanked)."""
    found = []
    stack = []  # (kind, name, start line)
    line = 1
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "{":
            kind, name, start = classify(text, i)
            if kind == "function" and any(k == "function" for k, _, _ in stack):
                kind = "block"  # a local class's method or a lambda inside a function counts to it
            stack.append((kind, name, start if start else line))
        elif c == "}":
            if stack:
                kind, name, start = stack.pop()
                if kind == "function":
                    found.append((name, start, line))
    return found


HEAD = re.compile(r"([A-Za-z_~][\w:<>,~ ]*?(?:operator\s*[^\s(]+)?)\s*\(")


def classify(text, brace):
    """Whether the "{" at `brace` opens a function body, and its name and first line."""
    j = brace - 1
    # Walk back over an initializer list / qualifiers to the ")" of the parameter list.
    before = text[max(0, brace - 3000):brace]
    stripped = before.rstrip()
    # trailing qualifiers
    tail = re.search(r"\)\s*((?:const|noexcept|override|final|mutable|&|&&|\s|->\s*[\w:<>,\s*&]+)*)$", stripped)
    if not tail:
        # constructor initializer list: ") : a_(x), b_(y) {"
        m = re.search(r"\)\s*:\s*[\w:]+[({][^;{}]*[)}]\s*$", stripped)
        if not m:
            return "block", None, None
        k = m.start()
    else:
        k = tail.start()
    # k indexes the ")" closing the parameter list (in `stripped`): find its "(".
    depth = 0
    p = k
    while p >= 0:
        ch = stripped[p]
        if ch == ")":
            depth += 1
        elif ch == "(":
            depth -= 1
            if depth == 0:
                break
        p -= 1
    if p < 0:
        return "block", None, None
    head = stripped[:p].rstrip()
    m = re.search(r"([A-Za-z_~][\w]*(?:::[~A-Za-z_]\w*)*|operator\s*\S+?)\s*$", head)
    if not m:
        return "block", None, None  # lambda "[..](..) {" or a cast
    name = m.group(1)
    if name in CONTROL or head.endswith("]"):
        return "block", None, None
    prev = head[:m.start()].rstrip()
    if prev.endswith("]") or prev.endswith("=") or prev.endswith("(") or prev.endswith(","):
        return "block", None, None
    if prev.endswith("new") or prev.endswith("return"):
        return "block", None, None
    start_offset = max(0, brace - 3000) + m.start()
    start_line = text.count("\n", 0, start_offset) + 1
    return "function", name, start_line


def main(argv):
    limit = 80
    paths, allowed = [], set()
    it = iter(argv)
    for a in it:
        if a in ("--limit", "--allow"):
            value = next(it, None)
            if value is None:
                print(f"long_functions: {a} needs a value", file=sys.stderr)
                return 2
            if a == "--allow":
                allowed.add(value)
                continue
            try:
                limit = int(value)
            except ValueError:
                limit = -1
            if limit < 1:
                print(f"long_functions: --limit must be a whole number >= 1, got {value!r}", file=sys.stderr)
                return 2
        elif a.startswith("-"):
            print(f"long_functions: unknown option {a!r} (--limit N, --allow NAME)", file=sys.stderr)
            return 2
        else:
            paths.append(a)
    paths = paths or ["src"]
    rows = []
    for root in paths:
        if not os.path.exists(root):
            print(f"long_functions: {root}: no such file or folder", file=sys.stderr)
            return 2
        files = [root] if os.path.isfile(root) else [
            os.path.join(d, f) for d, _, fs in os.walk(root) for f in fs if f.endswith((".cpp", ".cc", ".hpp", ".h"))]
        for path in sorted(files):
            with open(path, encoding="utf-8") as fh:
                text = blank(fh.read())
            for name, a, b in functions(text):
                n = b - a + 1
                if n > limit:
                    rows.append((n, path, a, name))
    over = 0
    for n, path, a, name in sorted(rows, key=lambda r: (-r[0], r[1], r[2])):
        mark = "  (allowed)" if name in allowed else ""
        over += not mark
        print(f"{n:5d}  {path}:{a}  {name}{mark}")
    print(f"{len(rows)} function(s) over {limit} lines, {over} not allowed")
    for name in sorted(allowed - {r[3] for r in rows}):
        print(f"note: {name} is allowed but not over {limit} lines: take it off the allow-list")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
