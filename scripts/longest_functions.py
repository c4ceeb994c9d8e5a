#!/usr/bin/env python3
"""The N longest functions of the Rust workspace (the members of the root Cargo.toml), tests
excluded: files under a `tests/` folder, `#[cfg(test)]` modules and `#[test]` functions. A
function's length is its lines from the one holding `fn` to the one holding the body's
closing brace; strings, characters and comments are skipped when the braces are matched.

usage: python3 scripts/longest_functions.py [N] [ROOT]   (N: 10 unless given)
prints one line a function, longest first: LENGTH  FILE:LINE  NAME"""
import os, re, sys

N = int(sys.argv[1]) if len(sys.argv) > 1 else 10
ROOT = sys.argv[2] if len(sys.argv) > 2 else "."


def members(root):
    """The workspace's member folders, as the root Cargo.toml lists them."""
    with open(os.path.join(root, "Cargo.toml"), encoding="utf-8") as f:
        text = f.read()
    m = re.search(r"members\s*=\s*\[(.*?)\]", text, re.S)
    return re.findall(r'"([^"]+)"', m.group(1)) if m else ["."]


def masked(text):
    """The text with comments, strings and character literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)

    def blank(s):
        return re.sub(r"[^\n]", " ", s)

    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(blank(text[i:j]))
            i = j
        elif text.startswith("/*", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if text.startswith("/*", j):
                    depth, j = depth + 1, j + 2
                elif text.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            out.append(blank(text[i:j]))
            i = j
        elif (m := re.match(r'b?r(#*)"', text[i:i + 300])) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            end = '"' + m.group(1)
            j = text.find(end, i + m.end())
            j = n if j < 0 else j + len(end)
            out.append(blank(text[i:j]))
            i = j
        elif c == '"' or (c == "b" and text.startswith('b"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_"))):
            j = i + (2 if c == "b" else 1)
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append(blank(text[i:j + 1]))
            i = j + 1
        elif c == "'":
            m = re.match(r"'(\\[^']{1,10}|[^\\'\n])'", text[i:i + 14])
            if m:
                out.append(blank(m.group(0)))
                i += m.end()
            else:
                out.append(c)
                i += 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def closing(text, open_at):
    """The index of the brace closing the one at open_at."""
    depth = 0
    for j in range(open_at, len(text)):
        if text[j] == "{":
            depth += 1
        elif text[j] == "}":
            depth -= 1
            if depth == 0:
                return j
    return len(text) - 1


def test_spans(text):
    """The spans of `#[cfg(test)]` items and `#[test]` functions."""
    spans = []
    for m in re.finditer(r"#\[\s*(cfg\s*\(\s*test\s*\)|test)\s*\]", text):
        b = text.find("{", m.end())
        s = text.find(";", m.end())
        if b >= 0 and (s < 0 or b < s):
            spans.append((m.start(), closing(text, b)))
    return spans


def functions(path):
    """(length, line, name) of every function with a body in the file, tests excluded."""
    with open(path, encoding="utf-8") as f:
        text = masked(f.read())
    skip = test_spans(text)
    found = []
    for m in re.finditer(r"\bfn\s+(\w+)", text):
        if any(a <= m.start() <= b for a, b in skip):
            continue
        depth, j = 0, m.end()
        while j < len(text):
            c = text[j]
            if c in "([":
                depth += 1
            elif c in ")]":
                depth -= 1
            elif depth == 0 and c in "{;":
                break
            j += 1
        if j >= len(text) or text[j] == ";":
            continue
        first = text.count("\n", 0, m.start()) + 1
        last = text.count("\n", 0, closing(text, j)) + 1
        found.append((last - first + 1, first, m.group(1)))
    return found


rows = []
for member in members(ROOT):
    for dirpath, dirs, files in os.walk(os.path.join(ROOT, member)):
        dirs[:] = [d for d in dirs if d not in ("target", "tests", ".git")]
        for f in files:
            if f.endswith(".rs"):
                p = os.path.join(dirpath, f)
                rel = os.path.relpath(p, ROOT)
                rows += [(n, rel, line, name) for n, line, name in functions(p)]
rows.sort(key=lambda r: (-r[0], r[1], r[2]))
for n, rel, line, name in rows[:N]:
    print(f"{n:5}  {rel}:{line}  {name}")
