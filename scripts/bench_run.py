#!/usr/bin/env python3
"""Wall time and overhead per communication step of `boomsim run` on boom-pumping.ssp,
beside libcosim (libcosimpy) on the same system, same step, same machine.

usage: .venv/bin/python scripts/bench_run.py [--stop-time 300] [--step 0.01] [--repeat 5]
                                            [--watch boom.tip_mid,boom.tip_upper]

Both record the same variables every step (default: two, the tip's midpoint and upper
bound) and step the same FMU binaries, so the difference per step is the masters' overhead.
Cases: bounds on (the default), and the Boom FMU in midpoint-only mode
(boom.bounds_enabled = false), where the master's own overhead dominates. The recorded
figure (docs/development.md): the shipped system over 300 s, two outputs recorded, bounds on.
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BOOMSIM = os.path.join(ROOT, "target", "release", "boomsim")
SYSTEM = os.path.join(ROOT, "target", "systems", "boom-pumping.ssp")
WATCH = [("boom", "tip_mid"), ("boom", "tip_upper")]


def unpack(bounds):
    d = tempfile.mkdtemp(prefix="boomsim-bench-")
    with zipfile.ZipFile(SYSTEM) as z:
        z.extractall(d)
    if not bounds:
        # libcosim applies only a component's first parameter set: give the boom its own
        ssd = os.path.join(d, "SystemStructure.ssd")
        text = open(ssd).read()
        b = '<ssd:ParameterBinding source="resources/process.ssv"/>'
        last = text.rindex(b)
        text = text[:last] + '<ssd:ParameterBinding source="resources/boom.ssv"/>' + text[last + len(b):]
        open(ssd, "w").write(text)
        ssv = open(os.path.join(d, "resources", "process.ssv")).read().replace(
            "</ssv:Parameters>", '<ssv:Parameter name="bounds_enabled"><ssv:Boolean value="false"/></ssv:Parameter></ssv:Parameters>')
        open(os.path.join(d, "resources", "boom.ssv"), "w").write(ssv)
    return d


def time_boomsim(d, stop, step):
    out = os.path.join(d, "out.csv")
    t = time.perf_counter()
    r = subprocess.run([BOOMSIM, "run", os.path.join(d, "SystemStructure.ssd"), "--stop-time", str(stop), "--step", str(step),
                        "--output", ",".join(f"{c}.{v}" for c, v in WATCH), "--out", out], capture_output=True, text=True)
    wall = time.perf_counter() - t
    if r.returncode != 0:
        sys.exit(r.stderr)
    return wall


def time_libcosim(d, stop, step):
    code = f"""
import time, sys
t = time.perf_counter()
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimLogging import log_output_level, CosimLogLevel
log_output_level(CosimLogLevel.ERROR)
ex = CosimExecution.from_ssp_file(ssp_path={os.path.join(d, 'SystemStructure.ssd')!r}, step_size={int(round(step * 1e9))})
obs = CosimObserver.create_time_series(buffer_size={int(round(stop / step)) + 10})
ex.add_observer(observer=obs)
for comp, var in {WATCH!r}:
    idx = ex.slave_index_from_instance_name(comp)
    vr = next(v.reference for v in ex.slave_variables(idx) if v.name.decode() == var)
    obs.start_time_series(idx, value_reference=vr, variable_type=CosimVariableType.REAL)
ex.step(step_count={int(round(stop / step))})
print(time.perf_counter() - t)
"""
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(r.stderr)
    # timed inside the Python process: from before importing libcosimpy to the end of the
    # run (the interpreter's own start-up is not charged to libcosim)
    return float(r.stdout.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--stop-time", type=float, default=300.0)
    ap.add_argument("--step", type=float, default=0.01)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--watch", default=None, help="comma-separated component.variable list")
    a = ap.parse_args()
    global WATCH
    if a.watch:
        WATCH = [tuple(w.split(".", 1)) for w in a.watch.split(",")]
    steps = int(round(a.stop_time / a.step))
    print(f"boom-pumping.ssp, {a.stop_time} s at {a.step} s = {steps} communication steps, "
          f"h_internal 1 ms, median of {a.repeat} runs; boomsim: wall time of the whole process; "
          f"libcosim: from importing libcosimpy to the end of the run")
    print("| case | boomsim (s) | per step (µs) | libcosim (s) | per step (µs) | libcosim / boomsim |")
    print("|---|---|---|---|---|---|")
    for bounds in (True, False):
        d = unpack(bounds)
        try:
            b = statistics.median(time_boomsim(d, a.stop_time, a.step) for _ in range(a.repeat))
            c = statistics.median(time_libcosim(d, a.stop_time, a.step) for _ in range(a.repeat))
        finally:
            shutil.rmtree(d)
        name = "bounds on" if bounds else "midpoint only"
        print(f"| {name} | {b:.3f} | {1e6 * b / steps:.1f} | {c:.3f} | {1e6 * c / steps:.1f} | {c / b:.2f} |")


if __name__ == "__main__":
    main()
