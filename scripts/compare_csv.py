#!/usr/bin/env python3
"""How far two result tables of the same run are apart, column by column: a before/after check
of a change that must keep every number (e.g. the shipped system's 3000 s run and an
envelope, before and after a faster bound step).

usage: python3 scripts/compare_csv.py BEFORE.csv AFTER.csv [--per range|value] [--worst 8]

  --per range  (default; `boomsim run` tables) each column's largest |after - before| over
               the column's range (max - min of BEFORE): differences measured against what
               the column spans over the run;
  --per value  (`envelope.csv`) each row's |after - before| / max(|before|, |after|): relative
               to the value itself, with the rows where it exceeds 1e-12 and 1e-13 counted.

Both tables must have the same header and rows; text cells (status, valid) must be equal; a
cell empty or NaN in one must be so in the other. Prints the worst columns and exits 1 if
the tables differ in shape or text."""
import argparse
import csv
import math
import sys


def number(cell):
    try:
        return float(cell)
    except ValueError:
        return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--per", choices=["range", "value"], default="range")
    ap.add_argument("--worst", type=int, default=8)
    args = ap.parse_args()
    a = list(csv.reader(open(args.before, newline="")))
    b = list(csv.reader(open(args.after, newline="")))
    if a[0] != b[0] or len(a) != len(b):
        sys.exit(f"the tables differ in shape: {len(a[0])} and {len(b[0])} columns, {len(a)} and {len(b)} rows")
    header, a, b = a[0], a[1:], b[1:]
    worst = {}
    counts = {"rows compared": 0, "above 1e-13": 0, "above 1e-12": 0}
    for c, name in enumerate(header):
        xs, ys = [number(r[c]) for r in a], [number(r[c]) for r in b]
        for i, (x, y) in enumerate(zip(xs, ys)):
            blank = (x is None or math.isnan(x), y is None or math.isnan(y))
            if blank[0] != blank[1] or (x is None and a[i][c] != b[i][c]):
                sys.exit(f"row {i + 1}, column {name}: {a[i][c]!r} against {b[i][c]!r}")
        pairs = [(x, y) for x, y in zip(xs, ys) if x is not None and not math.isnan(x)]
        if not pairs:
            continue
        if args.per == "range":
            span = max(x for x, _ in pairs) - min(x for x, _ in pairs)
            diff = max(abs(x - y) for x, y in pairs)
            worst[name] = (diff / span if span > 0 else (0.0 if diff == 0 else math.inf), diff, span)
        else:
            rel = [abs(x - y) / max(abs(x), abs(y)) if x != y else 0.0 for x, y in pairs]
            worst[name] = (max(rel), max(abs(x - y) for x, y in pairs), 0.0)
            counts["rows compared"] += len(rel)
            counts["above 1e-13"] += sum(r > 1e-13 for r in rel)
            counts["above 1e-12"] += sum(r > 1e-12 for r in rel)
    ordered = sorted(worst.items(), key=lambda kv: -kv[1][0])
    what = "of the column's range" if args.per == "range" else "relative, largest of a row"
    for name, (ratio, diff, span) in ordered[: args.worst]:
        extra = f", range {span:.3e}" if args.per == "range" else ""
        print(f"{name:32s} {ratio:.3e} {what} (largest |difference| {diff:.3e}{extra})")
    identical = sum(1 for _, (_, d, _) in worst.items() if d == 0)
    print(f"{len(worst)} numeric columns, {identical} identical to the bit")
    if args.per == "value":
        print(", ".join(f"{k}: {v}" for k, v in counts.items()) + " (cells)")


if __name__ == "__main__":
    main()
