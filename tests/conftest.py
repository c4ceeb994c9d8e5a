"""Shared helpers: where the packed FMUs and boomsim are, CSV results, the boom's chain
matrix, and FMU instances with a capturing logger."""
import csv
import os
import pathlib
import shutil
import tempfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE,
                       fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE)
from fmpy.fmi1 import calloc, free

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMU_DIR = pathlib.Path(os.environ.get("BOOMSIM_FMU_DIR", ROOT / "target" / "fmu"))


BOOMSIM = ROOT / "target" / "release" / "boomsim"


def read_csv(path):
    """A CSV result (comment lines `#` skipped) as {column: array}."""
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {h: data[:, i] for i, h in enumerate(header)}


def chain_matrix(x):
    """The boom's 6×6 chain matrix of joint coefficients x[1..6] (x[0], joint 1, unused):
    joint i+2 couples the absolute rotations θ_{i+1} (or the turret) and θ_{i+2}."""
    K = np.zeros((6, 6))
    for n in range(6):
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
