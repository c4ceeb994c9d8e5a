#!/usr/bin/env python3
"""Whether two results folders of the same case are the same to the byte, timings aside: a
before/after check of a change that must not move any result (a refactoring, a boom given as a
file instead of the shipped parameters).

usage: python3 scripts/compare_results.py BEFORE_DIR AFTER_DIR

Every file of either folder (the results of `boomsim study` or `boomsim envelope`, sub-folders
included) must be in both and equal byte for byte, except what a run cannot repeat, masked in
report.md and report.html before they are compared: the `Reproduce:` command (it names the
output folder), the `Written by boomsim …` line's date (set SOURCE_DATE_EPOCH for both runs to
keep it; its version is compared), the Timings section, and the sweep's durations
(`3.18 s in all, 0.0454 s per value`) and searches' (`(wall time 7.67 s)`), and the line that
names a boom file (`The boom: the boom file …`, present only when the study was given one); a
time of the results (`at t = 4.42 s`) is compared. Prints one line per differing file (the
first differing line for text) and exits 1 if any differs."""
import pathlib
import re
import sys

# the durations outside the Timings section: the sweep's "3.18 s in all, 0.0454 s per
# value" (a time of the results, "at t = 4.42 s", is compared)
DURATION = re.compile(r"\b\d+\.\d+ s (in all|per value)\b")
WRITTEN = re.compile(r"(Written by boomsim \S+) on \d{4}-\d{2}-\d{2} at \d{2}:\d{2} UTC")
WALL = re.compile(r"\(wall time \d+\.\d+ s\)")
BOOM_FILE = re.compile(r"(<p>)?The boom: the boom file .*?(</p>\n|\n\n)")
REPRODUCE = re.compile(r"Reproduce: `[^`]*`|reproduce: [^\"]*\"|Reproduce: <code>.*?</code>")


def masked(name, data):
    """The bytes of a report with what a rerun cannot repeat replaced."""
    if name not in ("report.md", "report.html"):
        return data
    text = data.decode("utf-8")
    text = REPRODUCE.sub("Reproduce: …", text)
    text = WRITTEN.sub(r"\1 on …", text)
    text = re.sub(r"boomsim (\S+), \d{4}-\d{2}-\d{2} at \d{2}:\d{2} UTC", r"boomsim \1, …", text)
    # the Timings section, to the next section
    text = re.sub(r"## Timings \(this machine\).*?(?=\n## |\Z)", "## Timings …", text, flags=re.S)
    text = re.sub(r"<h2>Timings \(this machine\)</h2>.*?(?=<h2>|</main>)", "<h2>Timings …</h2>",
                  text, flags=re.S)
    text = DURATION.sub(r"… s \1", text)
    text = WALL.sub("(wall time … s)", text)
    text = BOOM_FILE.sub("", text)
    return text.encode("utf-8")


def files(root):
    return {p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file()}


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__.split("\n\n")[1])
    a, b = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    for d in (a, b):
        if not d.is_dir():
            sys.exit(f"{d}: not a folder")
    fa, fb = files(a), files(b)
    bad = [f"{f}: only in {a}" for f in sorted(fa - fb)] + [f"{f}: only in {b}" for f in sorted(fb - fa)]
    same = 0
    for f in sorted(fa & fb):
        name = pathlib.PurePosixPath(f).name
        x, y = masked(name, (a / f).read_bytes()), masked(name, (b / f).read_bytes())
        if x == y:
            same += 1
            continue
        where = ""
        try:
            for k, (lx, ly) in enumerate(zip(x.decode().splitlines(), y.decode().splitlines())):
                if lx != ly:
                    where = f" (line {k + 1}: {lx[:80]!r} against {ly[:80]!r})"
                    break
        except UnicodeDecodeError:
            where = " (binary)"
        bad.append(f"{f}: differs{where}")
    for line in bad:
        print(line)
    print(f"{same} of {len(fa | fb)} files equal (timings aside)")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
