"""FMI 3.0 import: boomsim runs FMI 3.0 co-simulation FMUs nobody here wrote
(pythonfmu3) and the project's own (cosim/tests/fixtures/fmi3), equal to fmpy 0.3.32 on
every output at every communication point to 1e-12, and a system mixing FMI 2.0 and 3.0
equal to a hand-written fmpy master loop of the same Jacobi scheme."""
import os
import shutil
import tempfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from conftest import boomsim, build_python_fmu, python_host_env, read_csv
from fmi3_fmus import build_everything, build_gain

OSCILLATOR = '''
import numpy as np
from pythonfmu3 import (Boolean, Dimension, Float64, Fmi3Causality, Fmi3Slave, Fmi3Variability,
                        Int32, String)


class Oscillator(Fmi3Slave):
    """x'' = -k x - c x' + u by explicit Euler over each step; a step count, a flag, a label
    and the last three positions as an array."""

    author = "boomsim tests"
    description = "A damped oscillator"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.time = 0.0
        self.k = 4.0
        self.c = 0.2
        self.u = 0.0
        self.x = 1.0
        self.v = 0.0
        self.n = 0
        self.moving = False
        self.label = "osc"
        self.trail = np.zeros(3)
        self.register_variable(Float64("time", causality=Fmi3Causality.independent, variability=Fmi3Variability.continuous))
        self.register_variable(Float64("k", causality=Fmi3Causality.parameter, variability=Fmi3Variability.fixed))
        self.register_variable(Float64("c", causality=Fmi3Causality.parameter, variability=Fmi3Variability.fixed))
        self.register_variable(Float64("u", causality=Fmi3Causality.input))
        self.register_variable(Float64("x", causality=Fmi3Causality.output))
        self.register_variable(Float64("v", causality=Fmi3Causality.output))
        self.register_variable(Int32("n", causality=Fmi3Causality.output, variability=Fmi3Variability.discrete))
        self.register_variable(Boolean("moving", causality=Fmi3Causality.output, variability=Fmi3Variability.discrete))
        self.register_variable(String("label", causality=Fmi3Causality.output, variability=Fmi3Variability.discrete))
        self.register_variable(Float64("trail", causality=Fmi3Causality.output, dimensions=[Dimension(start="3")]))

    def do_step(self, current_time, step_size):
        a = -self.k * self.x - self.c * self.v + self.u
        self.x += self.v * step_size
        self.v += a * step_size
        self.n += 1
        self.moving = abs(self.v) > 0.5
        self.trail = np.array([self.trail[1], self.trail[2], self.x])
        return True
'''


TALLY = '''
from pythonfmu3 import Float64, Fmi3Causality, Fmi3Slave, Fmi3Variability, Int32, Int64, UInt64


class Tally(Fmi3Slave):
    """Counts steps (Int64, UInt64 above 2^32) and integrates rate * inc (Float64)."""

    author = "boomsim tests"
    description = "Counts"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.time = 0.0
        self.rate = 0.5
        self.inc = 1
        self.steps = 0
        self.big = 2 ** 40
        self.acc = 0.0
        self.register_variable(Float64("time", causality=Fmi3Causality.independent, variability=Fmi3Variability.continuous))
        self.register_variable(Float64("rate", causality=Fmi3Causality.parameter, variability=Fmi3Variability.tunable))
        self.register_variable(Int32("inc", causality=Fmi3Causality.input, variability=Fmi3Variability.discrete))
        self.register_variable(Int64("steps", causality=Fmi3Causality.output, variability=Fmi3Variability.discrete))
        self.register_variable(UInt64("big", causality=Fmi3Causality.output, variability=Fmi3Variability.discrete))
        self.register_variable(Float64("acc", causality=Fmi3Causality.output))

    def do_step(self, current_time, step_size):
        self.steps += self.inc
        self.big += 3 * self.inc
        self.acc += self.rate * self.inc * step_size
        return True
'''


@pytest.fixture(scope="module")
def fmus():
    """The FMI 3.0 FMUs of these tests, built once: {name: path}."""
    d = tempfile.mkdtemp(prefix="boomsim-fmi3-")
    oscillator = build_python_fmu("pythonfmu3", OSCILLATOR, "Oscillator", d)
    tally = build_python_fmu("pythonfmu3", TALLY, "Tally", d)
    yield {"Oscillator": oscillator, "Tally": tally, "Everything": str(build_everything(d)),
           "Gain2": str(build_gain(d, 2)), "Gain3": str(build_gain(d, 3)), "dir": d}
    shutil.rmtree(d)


def columns(ref, name, prefix):
    """The boomsim column names and fmpy values (time × values) of output `name` of an fmpy
    result: `prefix.name`, or `prefix.name[i]` / `[i,j]` (1-based, row-major) for an array."""
    values = np.asarray(ref[name].tolist(), dtype=float)
    if values.ndim == 1:
        return [f"{prefix}.{name}"], values[:, None]
    shape = values.shape[1:]
    flat = values.reshape(len(values), -1)
    heads = [f"{prefix}.{name}[" + ",".join(str(i + 1) for i in idx) + "]" for idx in np.ndindex(*shape)]
    return heads, flat


def assert_equal_to_fmpy(fmu, names, stop, h, start_values=None, env=None, tmp=None, prefix=None):
    """boomsim run of `fmu` equals fmpy's simulate_fmu on every output in `names` at every
    communication point to 1e-12 (relative to the output's largest magnitude, at least 1)."""
    start_values = start_values or {}
    prefix = prefix or read_model_description(fmu).coSimulation.modelIdentifier
    ref = simulate_fmu(fmu, fmi_type="CoSimulation", stop_time=stop, output_interval=h,
                       start_values=start_values, output=names)
    out = os.path.join(tmp, "run.csv")
    params = [a for k, v in start_values.items() for a in ("--param", f"{prefix}.{k}={v}")]
    r = boomsim("run", fmu, "--step", h, "--stop-time", stop, *params, "--out", out, env=env)
    assert r.returncode == 0, r.stderr
    got = read_csv(out)
    assert len(got["time"]) == len(ref["time"])
    assert np.max(np.abs(got["time"] - ref["time"])) <= 1e-12
    compared = 0
    for n in names:
        heads, want = columns(ref, n, prefix)
        for j, head in enumerate(heads):
            scale = max(1.0, np.max(np.abs(want[:, j])))
            assert np.max(np.abs(got[head] - want[:, j])) <= 1e-12 * scale, head
            compared += 1
    return compared


@pytest.mark.parametrize("name, names, start, columns", [
    ("Oscillator", ["x", "v", "n", "moving", "trail"], {"k": 9.0, "u": 0.5}, 7),
    ("Tally", ["steps", "big", "acc"], {"rate": 0.25, "inc": 3}, 3),
])
def test_pythonfmu3_fmus_equal_fmpy(fmus, tmp, name, names, start, columns):
    n = assert_equal_to_fmpy(fmus[name], names, 3.0, 0.01, start, env=python_host_env(), tmp=tmp)
    assert n == columns


def test_a_pythonfmu3_fmu_leaves_boomsim_cleanly_whatever_its_cache_path(fmus, tmp):
    """pythonfmu3 0.3.4 resets its interpreter state at library unload after its static
    destructor has freed it (a use after free, seen with valgrind); with the FMU unpacked
    under these cache paths the heap's layout made glibc abort boomsim at exit (status 134)
    after a complete run. boomsim ends without the libraries' exit-time teardown."""
    env = python_host_env()
    base = tempfile.mkdtemp(dir="/tmp", prefix="b")
    try:
        for n in (25, 29, 33, 37):  # the cache folder's path length
            cache = os.path.join(base, "c" * (n - len(base) - 1))
            out = os.path.join(tmp, f"o{n}.csv")
            r = boomsim("run", fmus["Oscillator"], "--step", 0.01, "--stop-time", 0.1, "--out", out,
                        env=dict(env, COSIM_FMU_CACHE=cache))
            assert r.returncode == 0, (n, r.returncode, r.stderr)
            assert len(read_csv(out)["time"]) == 11
    finally:
        shutil.rmtree(base)


def test_every_type_and_array_of_our_fmi3_fmu_equals_fmpy(fmus, tmp):
    md = read_model_description(fmus["Everything"])
    numeric = [v.name for v in md.modelVariables
               if v.causality == "output" and v.type not in ("String", "Binary")]
    start = {"u_f32": 0.25, "u_f64": -1.5, "u_i8": -100, "u_u16": 10000, "u_i64": -2 ** 60,
             "u_u64": 2 ** 62, "u_bool": "true", "u_enum": 3, "u_vec": "1 2 3"}
    fmpy_start = {k: (True if v == "true" else [1.0, 2.0, 3.0] if k == "u_vec" else v) for k, v in start.items()}
    ref = simulate_fmu(fmus["Everything"], fmi_type="CoSimulation", stop_time=1.0, output_interval=0.1,
                       start_values=fmpy_start, output=numeric)
    out = os.path.join(tmp, "e.csv")
    params = [a for k, v in start.items() for a in ("--param", f"everything.{k}={v}")]
    r = boomsim("run", fmus["Everything"], "--step", 0.1, "--stop-time", 1.0, *params, "--out", out)
    assert r.returncode == 0, r.stderr
    got = read_csv(out)
    assert np.max(np.abs(got["time"] - ref["time"])) <= 1e-12
    checked = 0
    for name in numeric:
        heads, want = columns(ref, name, "everything")
        for j, head in enumerate(heads):
            # integers beyond 2^53 are compared as the CSV holds them: doubles
            assert np.array_equal(got[head], want[:, j].astype(float)) or \
                np.max(np.abs(got[head] - want[:, j])) <= 1e-12 * max(1.0, np.max(np.abs(want[:, j]))), head
            checked += 1
    # y_dyn sized by the structural parameter n, its start 4 (fmpy does not set structural
    # parameters: it has no configuration mode; cosim/tests/fmi3.rs sets one)
    assert "everything.y_dyn[4]" in got and "everything.y_dyn[5]" not in got
    # 12 numeric scalars, y_vec, y_mat, y_dyn, y_ivec; the aliases out_f64, out_i32, y_vector
    assert checked == 12 + 3 + 6 + 4 + 2 + (1 + 1 + 3)


def test_a_terminating_fmi3_fmu_ends_where_fmpy_ends(fmus, tmp):
    fmu = fmus["Everything"]
    ref = simulate_fmu(fmu, fmi_type="CoSimulation", stop_time=2.0, output_interval=0.1,
                       start_values={"terminate_at": 0.55}, output=["y_f64", "y_vec"])
    out = os.path.join(tmp, "t.csv")
    r = boomsim("run", fmu, "--step", 0.1, "--stop-time", 2.0, "--param", "everything.terminate_at=0.55",
                "--output", "everything.y_f64,everything.y_vec", "--out", out)
    assert r.returncode == 0, r.stderr
    assert "asked to terminate at the end of the step to t = 0.6" in r.stderr, r.stderr
    got = read_csv(out)
    assert len(got["time"]) == len(ref["time"]) == 7
    assert np.max(np.abs(got["everything.y_f64"] - ref["y_f64"])) <= 1e-12


MIXED = '''<?xml version="1.0"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="mixed">
  <ssd:System name="mixed">
    <ssd:Elements>
      <ssd:Component name="g" source="Gain2.fmu"/>
      <ssd:Component name="a" source="Everything.fmu"/>
      <ssd:Component name="c" source="Everything.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="g" startConnector="y1" endElement="a" endConnector="u_vec[1]"/>
      <ssd:Connection startElement="g" startConnector="y2" endElement="a" endConnector="u_vec[2]"/>
      <ssd:Connection startElement="g" startConnector="y3" endElement="a" endConnector="u_vec[3]"/>
      <ssd:Connection startElement="a" startConnector="y_vec" endElement="c" endConnector="u_vec"/>
      <ssd:Connection startElement="c" startConnector="y_vec[2]" endElement="g" endConnector="u1"/>
      <ssd:Connection startElement="a" startConnector="y_i8" endElement="c" endConnector="u_i8"/>
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>'''


def fmpy_mixed(fmus, stop, h):
    """The mixed system by hand with fmpy: Jacobi, every output read at t_k before any input
    is set, the initial values propagated as the master does; {column: values}."""
    def slave(path, name, cls):
        md = read_model_description(path)
        d = tempfile.mkdtemp(prefix="boomsim-fmpy-", dir=fmus["dir"])
        from fmpy import extract
        s = cls(guid=md.guid, unzipDirectory=extract(path, d), modelIdentifier=md.coSimulation.modelIdentifier,
                instanceName=name)
        s.instantiate()
        return s
    g = slave(fmus["Gain2"], "g", FMU2Slave)
    a = slave(fmus["Everything"], "a", FMU3Slave)
    c = slave(fmus["Everything"], "c", FMU3Slave)
    g.setupExperiment(startTime=0.0, stopTime=stop)
    g.setReal([12, 13], [1.0, 0.5])  # g.u2, g.u3
    g.enterInitializationMode()
    a.enterInitializationMode(startTime=0.0, stopTime=stop)
    c.enterInitializationMode(startTime=0.0, stopTime=stop)
    Y, U_VEC, Y_VEC, Y_I8, U_I8 = [21, 22, 23], 60, 61, 43, 23

    def exchange():
        gy = g.getReal(Y)
        ay = a.getFloat64([Y_VEC], 3)
        cy = c.getFloat64([Y_VEC], 3)
        ai8 = a.getInt8([Y_I8])
        a.setFloat64([U_VEC], gy)
        c.setFloat64([U_VEC], ay)
        g.setReal([11], [cy[1]])
        c.setInt8([U_I8], ai8)

    for _ in range(3):  # settles in two passes; a third changes nothing
        exchange()
    g.exitInitializationMode()
    a.exitInitializationMode()
    c.exitInitializationMode()
    rows = []

    def record(t):
        rows.append([t, *g.getReal(Y), *a.getFloat64([Y_VEC], 3), *c.getFloat64([Y_VEC], 3), *c.getInt8([43])])

    n = int(round(stop / h))
    record(0.0)
    for k in range(n):
        t = k * h
        step = stop - t if k + 1 == n else h
        exchange()
        g.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        a.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        c.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        record(stop if k + 1 == n else (k + 1) * h)
    for s in (g, a, c):
        s.terminate()
        s.freeInstance()
    heads = ["time", "g.y1", "g.y2", "g.y3", "a.y_vec[1]", "a.y_vec[2]", "a.y_vec[3]",
             "c.y_vec[1]", "c.y_vec[2]", "c.y_vec[3]", "c.y_i8"]
    data = np.array(rows)
    return {h_: data[:, i] for i, h_ in enumerate(heads)}


def test_a_mixed_fmi2_fmi3_system_equals_a_hand_written_fmpy_master(fmus, tmp):
    ssd = os.path.join(fmus["dir"], "mixed.ssd")
    with open(ssd, "w") as f:
        f.write(MIXED)
    out = os.path.join(tmp, "mixed.csv")
    r = boomsim("run", ssd, "--step", 0.05, "--stop-time", 2.0, "--param", "g.u2=1", "--param", "g.u3=0.5",
                "--param", "a.p_i8=100", "--param", "a.u_i8=100",
                "--output", "g.y1,g.y2,g.y3,a.y_vec,c.y_vec,c.y_i8", "--out", out)
    assert r.returncode == 0, r.stderr
    got = read_csv(out)
    # the same settings by hand: a.p_i8 = 100 and a.u_i8 = 100 (y_i8 = 200 wraps to -56)
    ref = fmpy_mixed_with_i8(fmus, 2.0, 0.05)
    assert len(got["time"]) == len(ref["time"]) == 41
    for head, want in ref.items():
        assert np.max(np.abs(got[head] - want)) <= 1e-12 * max(1.0, np.max(np.abs(want))), head
    assert got["c.y_vec[2]"][-1] > 0 and got["c.y_i8"][-1] == (-8 + -56 + 128) % 256 - 128


def fmpy_mixed_with_i8(fmus, stop, h):
    """fmpy_mixed with a.p_i8 = 100 and a.u_i8 = 100 set before initialisation."""
    orig = FMU3Slave.enterInitializationMode

    def enter(self, *args, **kwargs):
        if self.instanceName == "a":
            self.setInt8([3], [100])   # p_i8
            self.setInt8([23], [100])  # u_i8
        return orig(self, *args, **kwargs)
    FMU3Slave.enterInitializationMode = enter
    try:
        return fmpy_mixed(fmus, stop, h)
    finally:
        FMU3Slave.enterInitializationMode = orig


def test_info_and_check_take_fmi3_fmus(fmus):
    r = boomsim("info", fmus["Everything"])
    assert r.returncode == 0, r.stderr
    assert "(FMI 3.0 co-simulation)" in r.stdout
    assert "instantiationToken: {e3a1c0de-0003-4000-8000-000000000001}" in r.stdout
    assert "Float64[2,3]" in r.stdout and "Float64[4]" in r.stdout, r.stdout
    r = boomsim("check", fmus["Everything"])
    assert r.returncode == 0 and "ok (" in r.stdout, r.stderr
    bad = build_everything(fmus["dir"], "Clocked", edit=lambda s: s.replace(
        '<Float64 name="p_f64"', '<Clock name="tick" valueReference="99" causality="input"/>\n    <Float64 name="p_f64"', 1))
    r = boomsim("check", bad)
    assert r.returncode != 0
    assert "variable tick: Clock variables need event mode, which this master does not use" in r.stderr, r.stderr
