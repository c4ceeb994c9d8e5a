#!/usr/bin/env python3
"""Prints the variable table of a model description as Markdown (for docs/fmus.md).

usage: variables_table.py modelDescription/Boom.xml

Array variables x[i] with equal attributes are grouped into one row `x[a..b]`.
tests/test_readme.py checks that docs/fmus.md holds exactly this output.
"""
import re
import sys
import mdtree


def rows(path):
    root = mdtree.parse(path)
    groups = []
    for v in root.find("ModelVariables"):
        t = next(iter(v))
        m = re.fullmatch(r"(.*)\[(\d+)\]", v.get("name"))
        base, idx = (m.group(1), int(m.group(2))) if m else (v.get("name"), None)
        desc = re.sub(r"\b(rod|section|joint|bend of joint|pipe bend of joint) \d+\b",
                      lambda x: x.group(1) + " i", v.get("description", "")) if idx else v.get("description", "")
        key = (base, v.get("causality"), v.get("variability"), t.tag, t.get("unit", ""))
        if groups and idx is not None and groups[-1]["key"] == key:
            groups[-1]["last"] = idx
            groups[-1]["starts"].append(t.get("start", ""))
            continue
        groups.append({"key": key, "first": idx, "last": idx, "desc": desc,
                       "starts": [t.get("start", "")]})
    out = ["| name | causality | type | unit | start | description |", "|---|---|---|---|---|---|"]
    for g in groups:
        base, caus, var, ty, unit = g["key"]
        name = base if g["first"] is None else f"{base}[{g['first']}..{g['last']}]"
        starts = g["starts"]
        start = starts[0] if len(set(starts)) == 1 else ", ".join(starts)
        desc = g["desc"].replace("|", "\\|")
        out.append(f"| `{name}` | {caus} | {ty} | {unit} | {start} | {desc} |")
    return "\n".join(out)


if __name__ == "__main__":
    print(rows(sys.argv[1]))
