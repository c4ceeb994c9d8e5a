#!/usr/bin/env python3
"""A boom file of N sections by the illustrative rule (docs/boom-file.md): the paper's
sections 1..N-1 and its tip section 6 (N = 7: its six and the tip section again), scaled geometrically to the reach REACH (m) by
s = REACH / their reach (lengths x s, masses x s^3, joint stiffnesses x s^3, dampers x s^4:
the same damping ratios, frequencies x 1/s); poses and ranges kept, the line DN125.
ILLUSTRATIVE, not a vendor's data. The shipped illustrative trucks (booms/) follow it; the
tests and scripts/bench_study_sections.sh make their 3- and 7-section trucks with it.

Usage: scripts/illustrative_boom.py N REACH OUT.toml"""
import sys
import tomllib
from pathlib import Path

PAPER = Path(__file__).resolve().parent.parent / "booms" / "paper-53m.toml"


def scaled(n, reach):
    """The sections of the rule for `n` sections and `reach` (m), as the boom file's tables."""
    sections = tomllib.loads(PAPER.read_text())["section"]
    if not 3 <= n <= 7:
        raise ValueError(f"{n} sections: a boom file takes 3 to 7")
    # seven sections: the paper's six and its tip section once more
    chosen = sections[: n - 1] + [sections[-1]]
    s = reach / sum(x["length"] for x in chosen)
    return [dict(length=x["length"] * s, mass=x["mass"] * s ** 3, stiffness=x["stiffness"] * s ** 3,
                 damping=x["damping"] * s ** 4, pose=x["pose"], range=x["range"]) for x in chosen]


def boom_text(n, reach, name, note):
    """The boom file's text."""
    lines = [f'name = "{name}"', f'note = "{note}"']
    for x in scaled(n, reach):
        lines += ["[[section]]"] + [f"{k} = {v!r}" for k, v in x.items()]
    return "\n".join(lines + ["[line]", "diameter = 0.125", ""])


def main(argv):
    if len(argv) != 4:
        sys.exit(__doc__.split("\n\n")[-1])
    n, reach, out = int(argv[1]), float(argv[2]), Path(argv[3])
    out.write_text(boom_text(n, reach, f"illustrative-{n}-section-{reach:g}m",
                             f"ILLUSTRATIVE, not a vendor's data: the illustrative rule for {n} sections"))


if __name__ == "__main__":
    main(sys.argv)
