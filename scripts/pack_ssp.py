#!/usr/bin/env python3
"""Packs an SSP archive from a source folder and FMUs.

usage: pack_ssp.py SOURCE_DIR OUT.ssp FMU...

SOURCE_DIR holds SystemStructure.ssd and resources/ (parameter sets); each FMU is added
as resources/<name>.fmu. Written to OUT.ssp.tmp and renamed.
"""
import os
import sys
import zipfile


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    src, out, fmus = sys.argv[1], sys.argv[2], sys.argv[3:]
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    tmp = out + ".tmp"
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for root, _, files in os.walk(src):
            for f in sorted(files):
                path = os.path.join(root, f)
                z.write(path, os.path.relpath(path, src))
        for fmu in fmus:
            z.write(fmu, f"resources/{os.path.basename(fmu)}")
    os.replace(tmp, out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
