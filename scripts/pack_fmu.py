#!/usr/bin/env python3
"""Packs one FMI 2.0 or FMI 3.0 co-simulation FMU from a model description and a built
shared library (the project's libraries export both versions' functions).

usage: pack_fmu.py MODEL_DESCRIPTION.xml LIBRARY.so DOC_DIR OUT.fmu [LIBRARY.dll]

The archive holds modelDescription.xml (the file itself, byte for byte), the library as
binaries/linux64/<modelIdentifier>.so (FMI 2.0) or binaries/x86_64-linux/<modelIdentifier>.so
(FMI 3.0, by the description's fmiVersion), with LIBRARY.dll also binaries/win64/ or
binaries/x86_64-windows/<modelIdentifier>.dll, and documentation/ (index.html generated from
the model description, naming the platforms, plus every file of DOC_DIR). It is written to
OUT.fmu.tmp and renamed, so a crash never leaves a half-written FMU under the final name.
"""
import html
import os
import sys
import mdtree
import zipfile


# binaries/ folder names by FMI version: (Linux, Windows)
PLATFORMS = {"2.0": ("linux64", "win64"), "3.0": ("x86_64-linux", "x86_64-windows")}


def variable_row(v, version):
    """One variable's cells: name, vr, causality, variability, type, unit, start, description.
    In FMI 2.0 the type is a child element; in 3.0 the variable element itself, with an
    array's size in <Dimension> children."""
    if version == "2.0":
        t = next(iter(v))
        ty, start = t.tag, t.get("start", "")
    else:
        t = v
        dims = [d.get("start", d.get("valueReference", "?")) for d in v.findall("Dimension")]
        ty = v.tag + (f"[{','.join(dims)}]" if dims else "")
        start = v.get("start") or (v.find("Start").get("value") if v.find("Start") is not None else "")
    return (v.get("name"), v.get("valueReference"), v.get("causality", "local"),
            v.get("variability", "continuous"), ty, t.get("unit", ""), start,
            v.get("description", ""))


def index_html(md_path, doc_dir, platforms):
    root = mdtree.parse(md_path)
    version = root.get("fmiVersion")
    cs = root.find("CoSimulation")
    rows = []
    for v in root.find("ModelVariables"):
        rows.append("<tr>" + "".join(f"<td>{html.escape(str(x))}</td>"
                                     for x in variable_row(v, version)) + "</tr>")
    extra = ""
    notes = os.path.join(doc_dir, "model.md")
    if os.path.exists(notes):
        with open(notes, encoding="utf-8") as f:
            extra = f"<pre>{html.escape(f.read())}</pre>"
    return f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>{html.escape(root.get('modelName'))}</title>
<style>body{{font-family:sans-serif}} td,th{{border:1px solid #ccc;padding:2px 6px}} table{{border-collapse:collapse}}</style>
</head><body>
<h1>{html.escape(root.get('modelName'))} (FMI {html.escape(version)} co-simulation, modelIdentifier {html.escape(cs.get('modelIdentifier'))})</h1>
<p>{html.escape(root.get('description', ''))}</p>
<p>Platforms: {html.escape(", ".join(platforms))}</p>
{extra}
<h2>Variables</h2>
<table><tr><th>name</th><th>vr</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>start</th><th>description</th></tr>
{''.join(rows)}
</table></body></html>
"""


def main():
    if len(sys.argv) not in (5, 6):
        sys.exit(__doc__)
    md, lib, doc_dir, out = sys.argv[1:5]
    root = mdtree.parse(md)
    ident = root.find("CoSimulation").get("modelIdentifier")
    version = root.get("fmiVersion")
    if version not in PLATFORMS:
        sys.exit(f"pack_fmu.py: {md}: fmiVersion {version!r} is neither 2.0 nor 3.0")
    linux, windows = PLATFORMS[version]
    binaries = {f"binaries/{linux}/{ident}.so": lib}
    if len(sys.argv) == 6:
        binaries[f"binaries/{windows}/{ident}.dll"] = sys.argv[5]
    for path in binaries.values():
        if not os.path.isfile(path):
            sys.exit(f"pack_fmu.py: no such library {path}")
    platforms = [name.split("/")[1] for name in binaries]
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    tmp = out + ".tmp"
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(md, "modelDescription.xml")
        for name, path in binaries.items():
            z.write(path, name)
        z.writestr("documentation/index.html", index_html(md, doc_dir, platforms))
        if os.path.isdir(doc_dir):
            for name in sorted(os.listdir(doc_dir)):
                z.write(os.path.join(doc_dir, name), f"documentation/{name}")
    os.replace(tmp, out)
    print(f"wrote {out} ({', '.join(platforms)})")


if __name__ == "__main__":
    main()
