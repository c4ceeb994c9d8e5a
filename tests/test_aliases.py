"""Alias names of other tools' FMUs: FMI 3.0 <Alias> elements and FMI 2.0
variables that share a value reference stand for their variable in --output, --param, SSP
connections and parameter bindings, and in `boomsim info`; a run's default recording has
fmpy 0.3.32's column names, aliases included, with fmpy's values; bad aliases are refused
by name.

BouncingBall is built here with pythonfmu3 after the Modelica Reference FMU of that name
(its variables, units and the alias h_ft of h in feet): the Reference FMUs' sources are
not fetched at test time. Stair and Stair3 are the C test FMUs of cosim/tests/fixtures."""
import csv
import os
import re
import shutil
import tempfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from conftest import boomsim, build_python_fmu, python_host_env, read_csv
from fmi3_fmus import build_everything, build_gain, build_stair, fmpy_problems, with_model_description

BOUNCING_BALL = '''
from pythonfmu3 import Float64, Fmi3Causality, Fmi3Initial, Fmi3Slave, Fmi3Variability, Unit


class BouncingBall(Fmi3Slave):
    """A ball dropped from 1 m, with the variables of the Modelica Reference FMU
    BouncingBall: h' = v, v' = g by explicit Euler in internal steps of at most 1 ms; at the
    floor (h <= 0, falling) v := -e v, and a ball slower than v_min stays at rest."""

    author = "boomsim tests"
    description = "A bouncing ball (the variables of the Reference FMU BouncingBall)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.time = 0.0
        self.h = 1.0
        self.v = 0.0
        self.g = -9.81
        self.e = 0.7
        self.v_min = 0.1
        self.register_units([Unit("m", m=1), Unit("m/s", m=1, s=-1), Unit("m/s2", m=1, s=-2)])
        self.register_variable(Float64("time", causality=Fmi3Causality.independent,
                                       variability=Fmi3Variability.continuous))
        self.register_variable(Float64("h", causality=Fmi3Causality.output, variability=Fmi3Variability.continuous,
                                       initial=Fmi3Initial.exact, start=1.0, unit="m",
                                       description="Position of the ball"))
        self.register_variable(Float64("v", causality=Fmi3Causality.output, variability=Fmi3Variability.continuous,
                                       initial=Fmi3Initial.exact, start=0.0, unit="m/s",
                                       description="Velocity of the ball"))
        self.register_variable(Float64("g", causality=Fmi3Causality.parameter, variability=Fmi3Variability.fixed,
                                       start=-9.81, unit="m/s2", description="Gravity acting on the ball"))
        self.register_variable(Float64("e", causality=Fmi3Causality.parameter, variability=Fmi3Variability.tunable,
                                       start=0.7, description="Coefficient of restitution"))
        self.register_variable(Float64("v_min", causality=Fmi3Causality.local, variability=Fmi3Variability.constant,
                                       start=0.1, unit="m/s",
                                       description="Velocity below which the ball stops bouncing"))

    def do_step(self, current_time, step_size):
        n = max(1, int(round(step_size / 1e-3)))
        dt = step_size / n
        for _ in range(n):
            self.h += self.v * dt
            self.v += self.g * dt
            if self.h <= 0 and self.v < 0:
                self.h = 0.0
                self.v = -self.e * self.v
                if self.v < self.v_min:
                    self.v = 0.0
                    self.g = 0.0
        return True
'''


def reference_aliases(text):
    """The Reference FMU's alias and display unit: h_ft, h in feet (pythonfmu3 writes
    neither)."""
    text = text.replace('<BaseUnit m="1"/>', '<BaseUnit m="1"/><DisplayUnit name="ft" factor="3.28084"/>', 1)
    return re.sub(r'(<Float64 name="h" [^>]*)/>',
                  r'\1><Alias name="h_ft" description="Position of the ball in feet" displayUnit="ft"/></Float64>',
                  text)


def more_aliases(text):
    """Beyond the Reference FMU: gravity, an alias of the parameter g; minimum_speed, an alias
    of the constant v_min."""
    text = reference_aliases(text)
    text = re.sub(r'(<Float64 name="g" [^>]*)/>', r'\1><Alias name="gravity"/></Float64>', text)
    return re.sub(r'(<Float64 name="v_min" [^>]*)/>', r'\1><Alias name="minimum_speed"/></Float64>', text)


@pytest.fixture(scope="module")
def fmus():
    """The FMUs of these tests, built once: {name: path}."""
    d = tempfile.mkdtemp(prefix="boomsim-aliases-")
    plain = build_python_fmu("pythonfmu3", BOUNCING_BALL, "BouncingBall", d)
    os.makedirs(os.path.join(d, "more"))
    yield {"BouncingBall": str(with_model_description(plain, reference_aliases, os.path.join(d, "BB.fmu"))),
           "BouncingBallMore": str(with_model_description(plain, more_aliases,
                                                          os.path.join(d, "more", "BouncingBall.fmu"))),
           "Stair": str(build_stair(d, 2)), "Stair3": str(build_stair(d, 3)),
           "Everything": str(build_everything(d)), "Gain2": str(build_gain(d, 2)), "Gain3": str(build_gain(d, 3)),
           "dir": d}
    shutil.rmtree(d)


def fmpy_columns(ref, prefix):
    """The columns of an fmpy result as boomsim names them: `prefix.name`, an array's
    elements `prefix.name[i]` (1-based); {column: values}."""
    out = {}
    for name in ref.dtype.names[1:]:
        values = np.asarray(ref[name].tolist(), dtype=float)
        if values.ndim == 1:
            out[f"{prefix}.{name}"] = values
        for idx in np.ndindex(*values.shape[1:]) if values.ndim > 1 else ():
            out[f"{prefix}.{name}[" + ",".join(str(i + 1) for i in idx) + "]"] = values[(slice(None), *idx)]
    return out


def run(fmu, tmp, *args, env=None, stop=3.0, h=0.01):
    """boomsim run of `fmu` over [0, stop] at step h with `args`; its CSV {column: values}
    and the column names in order."""
    out = os.path.join(tmp, "run.csv")
    r = boomsim("run", fmu, "--step", h, "--stop-time", stop, *args, "--out", out, env=env)
    assert r.returncode == 0, r.stderr
    with open(out) as f:
        header = next(row for row in csv.reader(f) if row and not row[0].startswith("#"))
    return read_csv(out), header


@pytest.mark.parametrize("name, stop, same_order", [
    ("BouncingBall", 3.0, True), ("Stair", 3.0, True), ("Stair3", 3.0, True),
    ("Gain2", 1.0, True), ("Gain3", 1.0, True), ("Everything", 1.0, False),
])
def test_the_default_recording_is_fmpys(fmus, tmp, name, stop, same_order):
    """Every FMU here, run without --output: fmpy's default columns (outputs, then the FMI
    3.0 aliases of outputs), each equal to fmpy's to 1e-12. fmpy orders its FMI 3.0 columns
    by type (Float32 first) and does not record String and Binary outputs, which a run keeps
    as empty (NaN) columns in file order: for Everything, the same columns otherwise."""
    fmu = fmus[name]
    prefix = read_model_description(fmu).coSimulation.modelIdentifier
    env = python_host_env() if name.startswith("BouncingBall") else None
    ref = fmpy_columns(simulate_fmu(fmu, fmi_type="CoSimulation", stop_time=stop, output_interval=0.01), prefix)
    got, header = run(fmu, tmp, env=env, stop=stop)
    names = header[1:]
    if same_order:
        assert names == list(ref), (names, list(ref))
    else:
        text = {f"{prefix}.{v}" for v in ("y_str", "y_bin", "out_str")}
        assert set(names) - set(ref) == text and set(ref) <= set(names)
        assert all(np.isnan(got[c]).all() for c in text)
    for column, want in ref.items():
        scale = max(1.0, np.max(np.abs(want)))
        assert np.max(np.abs(got[column] - want)) <= 1e-12 * scale, column
    if name == "BouncingBall":
        assert names == ["BouncingBall.h", "BouncingBall.v", "BouncingBall.h_ft"]
        # h_ft is h itself (its display unit is for display): it bounced, in metres
        assert np.array_equal(got["BouncingBall.h_ft"], got["BouncingBall.h"])
        assert got["BouncingBall.h"].min() < 0.05 and got["BouncingBall.v"].max() > 2.0


def test_h_ft_is_an_output_and_listed_under_h(fmus, tmp):
    fmu = fmus["BouncingBall"]
    env = python_host_env()
    ref = simulate_fmu(fmu, fmi_type="CoSimulation", stop_time=3.0, output_interval=0.01, output=["h_ft"])
    got, header = run(fmu, tmp, "--output", "BouncingBall.h_ft", env=env)
    assert header == ["time", "BouncingBall.h_ft"]
    assert np.max(np.abs(got["BouncingBall.h_ft"] - ref["h_ft"])) <= 1e-12
    r = boomsim("info", fmu, env=env)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    h = next(i for i, line in enumerate(lines) if line.startswith("h "))
    alias = lines[h + 1].split()
    assert alias[:7] == ["h_ft", "1", "output", "continuous", "Float64", "m", "(ft)"], lines[h + 1]
    assert lines[h + 1].startswith("  ") and "alias of h: Position of the ball in feet" in lines[h + 1]
    assert fmpy_problems(fmu) == []


def test_an_alias_sets_its_parameter_and_an_alias_of_a_constant_is_refused(fmus, tmp):
    fmu = fmus["BouncingBallMore"]
    env = python_host_env()
    ref = simulate_fmu(fmu, fmi_type="CoSimulation", stop_time=3.0, output_interval=0.01,
                       start_values={"g": -1.62})
    by_alias, _ = run(fmu, tmp, "--param", "BouncingBall.gravity=-1.62", env=env)
    by_name, _ = run(fmu, tmp, "--param", "BouncingBall.g=-1.62", env=env)
    for column, want in fmpy_columns(ref, "BouncingBall").items():
        assert np.array_equal(by_alias[column], by_name[column]), column
        assert np.max(np.abs(by_alias[column] - want)) <= 1e-12 * max(1.0, np.max(np.abs(want))), column
    # on the Moon the ball is still falling at 1 s: the setting took
    assert by_alias["BouncingBall.h"][100] > 0.1
    r = boomsim("run", fmu, "--stop-time", 1, "--param", "BouncingBall.minimum_speed=1",
                "--out", os.path.join(tmp, "x.csv"), env=env)
    assert r.returncode != 0
    assert "BouncingBall.minimum_speed (an alias of v_min) is not settable (causality local, " \
           "variability constant)" in r.stderr, r.stderr
    assert not os.path.exists(os.path.join(tmp, "x.csv"))


SSD = '''<?xml version="1.0"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="loop">
  <ssd:System name="loop">
    <ssd:Elements>
      <ssd:Component name="a" source="Gain2.fmu">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="a"><ssv:Parameters>
            <ssv:Parameter name="{a_k}"><ssv:Real value="0.5"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="b" source="Gain3.fmu">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="b"><ssv:Parameters>
            <ssv:Parameter name="{b_k}"><ssv:Real value="3"/></ssv:Parameter>
            <ssv:Parameter name="u2"><ssv:Real value="1"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="a" startConnector="{a_out}" endElement="b" endConnector="{b_in}"/>
      <ssd:Connection startElement="b" startConnector="y2" endElement="a" endConnector="{a_in}"/>
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>'''
OWN = dict(a_k="k", b_k="k", a_out="y1", b_in="u1", a_in="u1")
# FMI 2.0: gain, a calculatedParameter alias of k; y1_copy, an output alias of y1; u1_local,
# a local alias of the input u1. FMI 3.0: <Alias> gain of k, u1_local of u1
ALIASES = dict(a_k="gain", b_k="gain", a_out="y1_copy", b_in="u1_local", a_in="u1_local")


def fmpy_loop(fmus, stop, h):
    """The SSD's loop by hand with fmpy (Jacobi: every output read at t_k, then every input
    set, then both step; a.k = 0.5, b.k = 3, b.u2 = 1, the initial values propagated);
    {column: values} for a.y1 and b.y1."""
    def slave(path, name, cls):
        md = read_model_description(path)
        from fmpy import extract
        s = cls(guid=md.guid, unzipDirectory=extract(path, tempfile.mkdtemp(dir=fmus["dir"])),
                modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        s.instantiate()
        return s
    a, b = slave(fmus["Gain2"], "a", FMU2Slave), slave(fmus["Gain3"], "b", FMU3Slave)
    a.setupExperiment(startTime=0.0, stopTime=stop)
    a.setReal([1], [0.5])
    b.setFloat64([1, 12], [3.0, 1.0])
    a.enterInitializationMode()
    b.enterInitializationMode(startTime=0.0, stopTime=stop)
    Y1, Y2, U1 = 21, 22, 11

    def exchange():
        ay1, by2 = a.getReal([Y1]), b.getFloat64([Y2])
        b.setFloat64([U1], ay1)
        a.setReal([U1], by2)

    for _ in range(3):
        exchange()
    a.exitInitializationMode()
    b.exitInitializationMode()
    rows = [[0.0, *a.getReal([Y1]), *b.getFloat64([Y1])]]
    n = int(round(stop / h))
    for k in range(n):
        t = k * h
        exchange()
        a.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        b.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows.append([(k + 1) * h, *a.getReal([Y1]), *b.getFloat64([Y1])])
    for s in (a, b):
        s.terminate()
        s.freeInstance()
    data = np.array(rows)
    return {"time": data[:, 0], "a.y1": data[:, 1], "b.y1": data[:, 2]}


def test_fmi2_and_fmi3_aliases_connect_and_bind_in_an_ssd_as_fmpy_runs_them(fmus, tmp):
    """One loop of Gain (FMI 2.0) and Gain (FMI 3.0) written twice, with the variables' own
    names and with their aliases in connections, parameter bindings and --output: the same
    numbers, and those of a hand-written fmpy master of the same scheme."""
    runs = {}
    for label, names in (("own", OWN), ("aliases", ALIASES)):
        ssd = os.path.join(fmus["dir"], f"{label}.ssd")
        with open(ssd, "w") as f:
            f.write(SSD.format(**names))
        outputs = f"a.{names['a_out']},b.{'y1_copy' if label == 'aliases' else 'y1'}"
        runs[label], header = run(ssd, tmp, "--output", outputs, stop=1.0, h=0.1)
        assert header == ["time", *outputs.split(",")]
    want = fmpy_loop(fmus, 1.0, 0.1)
    assert np.array_equal(runs["aliases"]["a.y1_copy"], runs["own"]["a.y1"])
    assert np.array_equal(runs["aliases"]["b.y1_copy"], runs["own"]["b.y1"])
    for column in ("a.y1", "b.y1"):
        assert np.max(np.abs(runs["own"][column] - want[column])) <= 1e-12 * np.max(np.abs(want[column])), column
    # the bindings took: a.y1 at 0.1 s = 0.5 u1 + 0.1 u1 with u1 = b.y2(0) = 3
    assert abs(want["a.y1"][1] - (0.5 * 3 + 0.1 * 3)) <= 1e-12


def test_fmi2_aliases_are_named_in_info(fmus):
    r = boomsim("info", fmus["Gain2"])
    assert r.returncode == 0, r.stderr
    rows = {line.split()[0]: line for line in r.stdout.splitlines() if line.strip()}
    assert "alias of y1: an alias of y1 (the same value reference)" in rows["y1_copy"]
    assert "alias of u1" in rows["u1_local"] and "alias of k" in rows["gain"]
    assert "alias of" not in rows["y1"] and "alias of" not in rows["k"]
    # Stair's y (Real) and terminate (Boolean) share value reference 0 but not a type:
    # not aliases
    r = boomsim("info", fmus["Stair"])
    assert r.returncode == 0 and "alias of" not in r.stdout, r.stdout


def test_a_negated_alias_is_refused_as_fmpy_refuses_it(fmus, tmp):
    """alias="negatedAlias" is FMI 1.0's: FMI 2.0 has no negated aliases (fmpy's FMI 2.0
    schema has no alias attribute). A Gain2 with y1_neg, a negated alias of y1: boomsim check
    and run name it and stop; fmpy's validation refuses the file."""
    def negated(text):
        return text.replace(
            '    <ScalarVariable name="y1_copy"',
            '    <ScalarVariable name="y1_neg" valueReference="21" causality="local" variability="continuous" '
            'alias="negatedAlias"><Real/></ScalarVariable>\n    <ScalarVariable name="y1_copy"', 1)
    fmu = with_model_description(fmus["Gain2"], negated, os.path.join(tmp, "Gain2.fmu"))
    out = os.path.join(tmp, "run.csv")
    for command in (["check"], ["run", "--stop-time", 1, "--out", out]):
        r = boomsim(*command[:1], fmu, *command[1:])
        assert r.returncode != 0, r.stdout
        assert 'variable y1_neg: alias="negatedAlias" is FMI 1.0\'s; FMI 2.0 has no negated aliases' in r.stderr, \
            r.stderr
    assert not os.path.exists(out)
    with pytest.raises(Exception, match="attribute 'alias' is not allowed"):
        read_model_description(str(fmu), validate=True)


@pytest.mark.parametrize("edit, message", [
    (lambda s: s.replace('<Alias name="out_f64"', '<Alias name="y_f32"', 1),
     "variable y_f64: its alias y_f32 takes the name of a variable"),
    (lambda s: s.replace('<Alias name="out_i32"/>', '<Alias name="out_f64"/>', 1),
     "variable y_i32: its alias out_f64 is already an alias of y_f64"),
    (lambda s: s.replace("  </ModelVariables>", '    <Alias name="lost"/>\n  </ModelVariables>', 1),
     '<Alias name="lost"> directly under <ModelVariables> names no variable'),
])
def test_bad_fmi3_aliases_are_refused_by_name(fmus, tmp, edit, message):
    fmu = with_model_description(fmus["Everything"], edit, os.path.join(tmp, "Everything.fmu"))
    r = boomsim("check", fmu)
    assert r.returncode != 0 and message in r.stderr, r.stderr
