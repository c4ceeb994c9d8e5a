"""Shared helpers: where the packed FMUs and boomsim are, running boomsim, a short study
shared by the tests that read one, CSV results, the boom's chain matrix, the paper's
literal stiffness, a PipelineForce FMU with a force table in its resources, and FMU
instances with a capturing logger."""
import csv
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE,
                       fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE)
from fmpy.fmi1 import calloc, free

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMU_DIR = pathlib.Path(os.environ.get("BOOMSIM_FMU_DIR", ROOT / "target" / "fmu"))


BOOMSIM = ROOT / "target" / "release" / "boomsim"
# Table 4 as printed, k[1..7] in N·m/rad: the paper-literal reading (cannot hold the weight)
PAPER_K = [0.55125, 15735.5, 29246.8, 46476.7, 51541.595, 8147.526, 1248.642]
# the literal k[2..7] as FMU start values
PAPER_K_STARTS = {f"k[{i}]": k for i, k in zip(range(2, 8), PAPER_K[1:])}
# a PipelineForce force table: two runs, 0 to 3 s, run r at t: 1000 (b+1) + 100 r + 100 t
DEM = "# two DEM runs\nrun,time,F2,F3,F4,F5,F6,F7\n" + "".join(
    f"{r},{k * 0.1:.1f}," + ",".join(f"{1000 * (b + 1) + 100 * r + 10 * k:.1f}" for b in range(6)) + "\n"
    for r in (0, 1) for k in range(31))


def require_boomsim():
    if not BOOMSIM.exists():
        pytest.fail(f"{BOOMSIM} is missing: run scripts/package.sh first")


def boomsim(*args, env=None):
    """Runs the Linux boomsim with `args` (any type, as text); its CompletedProcess."""
    require_boomsim()
    return subprocess.run([str(BOOMSIM), *map(str, args)], capture_output=True, text=True, env=env)


def python_host_env():
    """pythonfmu's binary expects its host process to provide libpython's symbols (it is
    made for Python hosts such as fmpy): a native host like boomsim preloads libpython and
    points the embedded interpreter at this venv's packages."""
    import sysconfig
    lib = os.path.join(sysconfig.get_config_var("LIBDIR"), sysconfig.get_config_var("LDLIBRARY"))
    if not os.path.exists(lib):
        pytest.skip(f"this Python has no shared libpython ({lib}) for pythonfmu FMUs in a native host")
    env = dict(os.environ)
    env["LD_PRELOAD"] = lib
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    return env


def build_python_fmu(tool, source, name, dir):
    """The FMU of the Python class `name` in the script text `source`, built in `dir` by
    `tool` (`pythonfmu` for FMI 2.0, `pythonfmu3` for FMI 3.0) of this venv: its path."""
    script = os.path.join(dir, f"{name}.py")
    with open(script, "w") as f:
        f.write(source)
    exe = os.path.join(os.path.dirname(sys.executable), tool)
    r = subprocess.run([exe, "build", "-f", script, "--dest", dir], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return os.path.join(dir, f"{name}.fmu")


@pytest.fixture()
def tmp():
    """A temporary folder (a str), removed after the test."""
    d = tempfile.mkdtemp(prefix="boomsim-test-")
    yield d
    shutil.rmtree(d)


SHORT_STUDY = ["study", "--samples", 8, "--stop-time", 12]


@pytest.fixture(scope="session")
def short_study():
    """One short default study (`boomsim SHORT_STUDY --out DIR`) for every test that reads
    one; its folder (a pathlib.Path). Read it, never write into it."""
    d = pathlib.Path(tempfile.mkdtemp(prefix="boomsim-study-"))
    p = boomsim(*SHORT_STUDY, "--out", d / "study")
    assert p.returncode == 0, p.stderr
    yield d / "study"
    shutil.rmtree(d)


def fmu_with_resource(fmu, name, text, folder):
    """A copy of `fmu` in `folder` with `text` added as resources/`name`; its path."""
    path = os.path.join(folder, os.path.basename(fmu))
    shutil.copy(fmu, path)
    with zipfile.ZipFile(path, "a") as z:
        z.writestr(f"resources/{name}", text)
    return path


def read_csv(path):
    """A CSV result (comment lines `#` skipped) as {column: array}."""
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {h: data[:, i] for i, h in enumerate(header)}


def attained_time(table):
    """The time (s) a study's attaining force table names in its first line (`… at t = T s …`)."""
    with open(table) as f:
        comment = f.readline()
    return float(comment.split("at t = ")[1].split(" s")[0])


def input_signals(columns):
    """fmpy's input signals from {name: values} ("time" first): a structured array."""
    return np.array(list(zip(*columns.values())), dtype=[(n, np.float64) for n in columns])


def chain_matrix(x):
    """The boom's N×N chain matrix of joint coefficients x[1..N] (x[0], joint 1, unused; N = 6
    for the shipped boom): joint i+2 couples the absolute rotations θ_{i+1} (or the turret)
    and θ_{i+2}."""
    size = len(x) - 1
    K = np.zeros((size, size))
    for n in range(size):
        K[n, n] += x[n + 1]
        if n > 0:
            K[n - 1, n - 1] += x[n + 1]
            K[n - 1, n] -= x[n + 1]
            K[n, n - 1] -= x[n + 1]
    return K


def fmu_path(name):
    path = FMU_DIR / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/package.sh first (scripts/test.sh does)")
    return str(path)


def start_values(fmu):
    """The start values of `fmu`'s Real, Integer and Boolean variables, {name: value}."""
    md = read_model_description(fmu)
    parse = {"Real": float, "Integer": int, "Boolean": lambda x: x in ("true", "1", True)}
    return {v.name: parse[v.type](v.start) for v in md.modelVariables
            if v.start is not None and v.type in parse}


class Instance:
    """An FMU2Slave with its own unzip directory and a logger that keeps every message."""

    def __init__(self, fmu, name="inst", unzipdir=None):
        self.md = read_model_description(fmu)
        self.own_dir = unzipdir is None
        self.unzipdir = unzipdir or extract(fmu, tempfile.mkdtemp(prefix="boomsim-test-"))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.type = {v.name: v.type for v in self.md.modelVariables}
        self.messages = []

        # fmpy's addLoggerProxy (which formats printf arguments) keeps ONE global target
        # for all FMUs, so it is not used here. Our FMUs pass no printf arguments and escape
        # '%' as '%%', so the message is complete as received.
        def log(env, instance, status, category, message):
            self.messages.append((status, category.decode(), message.decode().replace("%%", "%")))

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                               modelIdentifier=self.md.coSimulation.modelIdentifier,
                               instanceName=name)
        self.slave.instantiate(callbacks=self.callbacks)

    def set(self, name, value):
        t = self.type[name]
        if t == "Real":
            self.slave.setReal([self.vr[name]], [float(value)])
        elif t == "Integer":
            self.slave.setInteger([self.vr[name]], [int(value)])
        elif t == "Boolean":
            self.slave.setBoolean([self.vr[name]], [bool(value)])
        else:
            self.slave.setString([self.vr[name]], [value])

    def get(self, names):
        return self.slave.getReal([self.vr[n] for n in names])

    def initialize(self, start_values=None, start_time=0.0):
        for k, v in (start_values or {}).items():
            self.set(k, v)
        self.slave.setupExperiment(startTime=start_time)
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()

    def errors(self):
        return [m for s, c, m in self.messages if s >= 3]

    def close(self):
        try:
            self.slave.terminate()
        except Exception:
            pass
        self.slave.freeInstance()
        if self.own_dir:
            shutil.rmtree(self.unzipdir, ignore_errors=True)


def assert_initialisation_fails(fmu, values, message):
    """Initialising `fmu` with `values` fails, and the FMU's log says `message`."""
    inst = Instance(fmu)
    try:
        with pytest.raises(Exception):
            inst.initialize(values)
        assert any(message in m for m in inst.errors()), inst.messages
    finally:
        inst.close()
