#!/usr/bin/env python3
"""Keeps a hand-edited modelDescription.xml consistent after variables are added or removed.

Usage: python3 scripts/renumber_model_description.py modelDescription/Boom.xml [...]

- rewrites the `<!-- n -->` comment in front of every ScalarVariable with its 1-based
  position (the index ModelStructure refers to);
- regenerates <ModelStructure>: <Outputs> lists every causality="output" variable,
  <InitialUnknowns> every output and every causality="calculatedParameter" variable
  (FMI 2.0 section 2.2.8), in file order. The `dependencies` attribute of an entry is kept
  from the previous file (matched by variable name); new outputs get dependencies=""
  (no direct feedthrough: a co-simulation output depends on the inputs only through a step),
  new initial unknowns none (they may depend on every known).

The file is rewritten in place (write then rename).
"""
import os
import re
import sys
import tempfile

VAR = re.compile(r'(?:<!-- \d+ -->)?<ScalarVariable name="([^"]+)"([^>]*)>')
UNKNOWN = re.compile(r'<Unknown index="(\d+)"([^/]*)/>')


def attributes(text):
    return dict(re.findall(r'(\w+)="([^"]*)"', text))


def renumber(path, quiet=False):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    old = {}
    for pos, m in enumerate(VAR.finditer(text), start=1):
        old[pos] = m.group(1)
    head, sep, tail = text.partition("<ModelStructure>")
    if not sep:
        sys.exit(f"{path}: no <ModelStructure>")
    structure, _, rest = tail.partition("</ModelStructure>")
    kept = {"Outputs": {}, "InitialUnknowns": {}}
    for section in kept:
        m = re.search(rf"<{section}>(.*?)</{section}>", structure, re.S)
        if m:
            for u in UNKNOWN.finditer(m.group(1)):
                kept[section][old[int(u.group(1))]] = u.group(2).strip()

    variables = []

    def number(m):
        variables.append((m.group(1), attributes(m.group(2))))
        return f'<!-- {len(variables)} --><ScalarVariable name="{m.group(1)}"{m.group(2)}>'

    head = VAR.sub(number, head)
    outputs, initial = [], []
    for pos, (name, attrs) in enumerate(variables, start=1):
        causality = attrs.get("causality", "local")
        if causality == "output":
            deps = kept["Outputs"].get(name, 'dependencies=""')
            outputs.append(f'      <Unknown index="{pos}" {deps}/>'.replace(" /", "/"))
        if causality in ("output", "calculatedParameter"):
            deps = kept["InitialUnknowns"].get(name, "")
            initial.append(f'      <Unknown index="{pos}" {deps}/>'.replace(" /", "/"))
    lines = ["<ModelStructure>", "    <Outputs>", *outputs, "    </Outputs>"]
    if initial:
        lines += ["    <InitialUnknowns>", *initial, "    </InitialUnknowns>"]
    lines.append("  </ModelStructure>")
    out = head + "\n".join(lines) + rest
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(path)))
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(out)
    os.replace(tmp, path)
    if not quiet:
        print(f"{path}: {len(variables)} variables, {len(outputs)} outputs, {len(initial)} initial unknowns")


if __name__ == "__main__":
    for p in sys.argv[1:]:
        renumber(p)
