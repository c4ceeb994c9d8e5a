"""FMI 3.0 acceptance of the project's FMUs: target/fmu3/Boom.fmu and
PipelineForce.fmu in fmpy 0.3.32, each held against its FMI 2.0 twin in target/fmu (the
same shared library, through its fmi2* functions). Asserted, and why:

- the archives: fmpy's validation reports no problem; each holds
  binaries/x86_64-linux/<id>.so, documentation/index.html and, as modelDescription.xml,
  modelDescription/fmi3/<id>.xml byte for byte (the committed, generated description is
  the one shipped);
- twins: the shipped FMI 2.0 system (target/systems/boom-pumping.ssp) run by boomsim for
  10 s at its 0.01 s step records every input each FMU received and every output. Each FMU
  in fmpy's FMU3Slave (arrays set and got whole, nValues given) and its 2.0 twin in
  FMU2Slave, fed those same inputs on boomsim's time grid, give every output - the bounds,
  the mode frequencies and `valid` included, bounds enabled - at every communication
  point to 1e-12 (|a - b| <= 1e-12 max(1, |b|)); the 2.0 twin repeats boomsim's record
  bitwise (so the inputs are those the FMUs received). An FMU state taken at 5 s in both,
  restored after the run, replays the second half bitwise as the first pass, equal to the
  2.0 twin's replay: the 3.0 interface is a view of the same model, not a second one;
- the PipelineForce's tunable sample_seed set in Step Mode (fmi3SetInt32) from 0 changes
  the sample exactly as fmi2SetInteger does in the twin, and a change the description does
  not allow (not from 0) fails the next step in both with the same message;
- the Boom's validity guard: a rotation bound beyond validity_limit makes one fmi3DoStep
  return fmi3Warning with the 2.0 twin's message, and `valid` false in both;
- wrong calls are refused with fmi3Error and a logged message naming the variable: a wrong
  value count, a fixed parameter in Step Mode, NaN / +inf / -inf on an input, a value
  outside its declared range, an unknown value reference, Int32 access of a Float64, a
  wrong instantiationToken (no instance); with loggingOn = false nothing at all is logged;
- the functions the FMU does not support (Model Exchange, Scheduled Execution, event mode,
  derivatives, serialisation, ...) return fmi3Error or NULL when called through ctypes,
  and all 75 functions of the standard's fmi3Functions.h are exported.
"""
import ctypes as C
import math
import re
import shutil
import tempfile
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from conftest import ROOT, Instance, boomsim, fmu_path, read_csv
from test_fmi3_host import FMU3_DIR, fmi3_headers

SYSTEM = ROOT / "target" / "systems" / "boom-pumping.ssp"
COMPONENT = {"Boom": "boom", "PipelineForce": "pf"}
FMUS = list(COMPONENT)
STOP, H = 10.0, 0.01
N_STEPS = 1000
STATE_STEP = 500  # the FMU state is taken at t = 5 s
TOL = 1e-12
OK, WARNING, ERROR = 0, 1, 3
UNKNOWN_VR = 4000000000
ELEMENT = re.compile(r"(\w+)\[(\d+)\]")
FALSE_TOKEN = "{00000000-0000-0000-0000-000000000000}"


def fmu3_path(name):
    path = FMU3_DIR / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/package.sh first")
    return path


def count(v):
    """The number of values of a variable (1 for a scalar)."""
    n = 1
    for d in v.dimensions:
        n *= int(d.start)
    return n


def grid(n_steps, stop):
    """boomsim's time grid (cosim master `advance`): t_k = k H, never a sum of steps, the
    last step ending at `stop`; [(t_k, h_k)]."""
    ts = [k * H for k in range(n_steps)]
    return [(t, H if k + 1 < n_steps else stop - t) for k, t in enumerate(ts)]


class Layout:
    """A 3.0 description beside its 2.0 twin's: each 3.0 array is the run of 2.0 scalars
    base[k0] ... base[k0+N-1] (element i is base[k0+i-1], the array's value reference the
    first element's). `inputs` (Float64) and `outputs` (Float64 outputs and calculated
    parameters, then the Boolean outputs) in value order, `keys` naming every value."""

    def __init__(self, name):
        self.name = name
        self.md3 = read_model_description(str(fmu3_path(name)))
        self.md2 = read_model_description(fmu_path(name))
        assert self.md3.fmiVersion == "3.0" and self.md2.fmiVersion == "2.0"
        self.ident = self.md3.coSimulation.modelIdentifier
        self.vars = {v.name: v for v in self.md3.modelVariables}
        vars2 = {v.name: v for v in self.md2.modelVariables}
        families = {}
        for v in self.md2.modelVariables:
            m = ELEMENT.fullmatch(v.name)
            if m:
                families.setdefault(m.group(1), []).append((int(m.group(2)), v))
        self.names2 = {}
        for v in self.md3.modelVariables:
            if v.name == "time":
                assert v.valueReference == 0 and v.causality == "independent"
                continue
            if v.dimensions:
                members = sorted(families[v.name], key=lambda x: x[0])
                k0 = members[0][0]
                assert [k for k, _ in members] == list(range(k0, k0 + count(v))), v.name
                assert members[0][1].valueReference == v.valueReference, v.name
                self.names2[v.name] = [m.name for _, m in members]
            else:
                assert vars2[v.name].valueReference == v.valueReference, v.name
                self.names2[v.name] = [v.name]
        self.vr2 = {v.name: v.valueReference for v in self.md2.modelVariables}
        self.inputs = [v for v in self.md3.modelVariables if v.causality == "input"]
        assert all(v.type == "Float64" for v in self.inputs)
        outs = [v for v in self.md3.modelVariables if v.causality in ("output", "calculatedParameter")]
        assert {v.type for v in outs} <= {"Float64", "Boolean"}, "an output type the twins do not compare"
        self.floats = [v for v in outs if v.type == "Float64"]
        self.bools = [v for v in outs if v.type == "Boolean"]
        self.outputs = self.floats + self.bools
        self.keys = [n for v in self.outputs for n in self.names2[v.name]]
        self.input_keys = [n for v in self.inputs for n in self.names2[v.name]]


class Fmu3:
    """An FMU3Slave of the 3.0 archive unpacked in `unzipdir`, instantiated with a capturing
    logger (`messages`: (status, category, text))."""

    def __init__(self, layout, unzipdir, logging_on=True, token=None, name="fmu3"):
        self.layout = layout
        self.messages = []

        def log(env, status, category, message):
            self.messages.append((status, (category or b"").decode(), (message or b"").decode()))

        self.slave = FMU3Slave(guid=token or layout.md3.guid, unzipDirectory=unzipdir,
                               modelIdentifier=layout.ident, instanceName=name)
        try:
            self.slave.instantiate(loggingOn=logging_on, logMessage=log)
        except Exception:
            self.slave.freeLibrary()
            raise

    def vr(self, name):
        return self.layout.vars[name].valueReference

    def set(self, name, values):
        v = self.layout.vars[name]
        {"Float64": self.slave.setFloat64, "Int32": self.slave.setInt32,
         "Boolean": self.slave.setBoolean}[v.type]([v.valueReference], list(values))

    def start(self, params, inputs, stop):
        for name, value in params.items():
            self.set(name, value)
        self.slave.enterInitializationMode(startTime=0.0, stopTime=stop)
        self.set_inputs(inputs)
        self.slave.exitInitializationMode()

    def set_inputs(self, values):
        # the arrays whole in one call: their value references, all their values
        self.slave.setFloat64([v.valueReference for v in self.layout.inputs], list(values))

    def outputs(self):
        floats = self.slave.getFloat64([v.valueReference for v in self.layout.floats],
                                       nValues=sum(count(v) for v in self.layout.floats))
        bools = self.slave.getBoolean([v.valueReference for v in self.layout.bools],
                                      nValues=sum(count(v) for v in self.layout.bools))
        return list(floats) + [float(bool(b)) for b in bools]

    def step(self, t, h):
        """fmi3DoStep's status (fmpy raises above fmi3Warning); its out-arguments checked."""
        event, terminate, early, last = C.c_bool(), C.c_bool(), C.c_bool(), C.c_double()
        s = self.slave
        try:
            status = s.fmi3DoStep(s.component, t, h, False, C.byref(event), C.byref(terminate),
                                  C.byref(early), C.byref(last))
        except FMICallException as e:
            pytest.fail(f"fmi3DoStep({t!r}, {h!r}) returned {e.status}; logged: {self.messages[-3:]}")
        assert not (event.value or terminate.value or early.value), (t, event, terminate, early)
        assert abs(last.value - (t + h)) <= 1e-12 * max(1.0, t), (t, h, last.value)
        return status

    def get_state(self):
        return self.slave.getFMUState()

    def set_state(self, state):
        self.slave.setFMUState(state)

    def free_state(self, state):
        self.slave.freeFMUState(state)

    def close(self):
        try:
            self.slave.terminate()
        except Exception:
            pass
        self.slave.freeInstance()


class Fmu2:
    """The 2.0 twin (conftest's Instance: FMU2Slave with a capturing logger) behind the
    interface of Fmu3, 3.0 names mapped to the 2.0 scalars."""

    def __init__(self, layout, unzipdir):
        self.layout = layout
        self.inst = Instance(fmu_path(layout.name), "fmu2", unzipdir=unzipdir)
        self.messages = self.inst.messages
        vr2 = layout.vr2
        self.in_vrs = [vr2[n] for n in layout.input_keys]
        self.float_vrs = [vr2[n] for v in layout.floats for n in layout.names2[v.name]]
        self.bool_vrs = [vr2[n] for v in layout.bools for n in layout.names2[v.name]]

    def set(self, name, values):
        for n, x in zip(self.layout.names2[name], values, strict=True):
            self.inst.set(n, x)

    def start(self, params, inputs, stop):
        for name, value in params.items():
            self.set(name, value)
        self.inst.slave.setupExperiment(startTime=0.0, stopTime=stop)
        self.inst.slave.enterInitializationMode()
        self.set_inputs(inputs)
        self.inst.slave.exitInitializationMode()

    def set_inputs(self, values):
        self.inst.slave.setReal(self.in_vrs, list(values))

    def outputs(self):
        s = self.inst.slave
        return list(s.getReal(self.float_vrs)) + [float(bool(b)) for b in s.getBoolean(self.bool_vrs)]

    def step(self, t, h):
        try:
            return self.inst.slave.fmi2DoStep(self.inst.slave.component, t, h, False)
        except FMICallException as e:
            pytest.fail(f"fmi2DoStep({t!r}, {h!r}) returned {e.status}; logged: {self.messages[-3:]}")

    def get_state(self):
        return self.inst.slave.getFMUstate()

    def set_state(self, state):
        self.inst.slave.setFMUstate(state)

    def free_state(self, state):
        self.inst.slave.freeFMUstate(state)

    def close(self):
        self.inst.close()


def assert_close(got, ref, keys, what):
    """Every value of `got` within TOL of `ref` (rows of values named by `keys`)."""
    got, ref = np.asarray(got, dtype=float), np.asarray(ref, dtype=float)
    assert got.shape == ref.shape, (what, got.shape, ref.shape)
    ok = np.abs(got - ref) <= TOL * np.maximum(1.0, np.abs(ref))
    if not ok.all():
        rows, cols = np.nonzero(~ok)
        first = [(int(r), keys[c], got[r, c], ref[r, c]) for r, c in zip(rows[:5], cols[:5])]
        pytest.fail(f"{what}: {len(rows)} values differ beyond {TOL} (row, variable, got, "
                    f"expected): {first}")


def run(fmu, params, rows, steps, state_at=None, on_step=None, stop=None):
    """Starts `fmu` with `params`, the inputs rows[0] and the stop time `stop` (default:
    the end of `steps`), then steps over `steps` with rows[k + 1] set before step k
    (`on_step(k)` called before it too). Returns the output rows (t_0 ... t_n) and, with
    `state_at`, the FMU state taken before step `state_at`."""
    fmu.start(params, rows[0], stop if stop is not None else steps[-1][0] + steps[-1][1])
    out, state = [fmu.outputs()], None
    for k, (t, h) in enumerate(steps):
        if k == state_at:
            state = fmu.get_state()
        if on_step:
            on_step(k)
        fmu.set_inputs(rows[k + 1])
        assert fmu.step(t, h) == OK, (t, fmu.messages)
        out.append(fmu.outputs())
    return out, state


def replay(fmu, state, rows, steps, first):
    """Restores `state` (taken before step `first`), checks the outputs are those of then
    and steps again to the end: the outputs of the replayed steps."""
    fmu.set_state(state)
    out = [fmu.outputs()]
    for k in range(first, len(steps)):
        t, h = steps[k]
        fmu.set_inputs(rows[k + 1])
        assert fmu.step(t, h) == OK, (t, fmu.messages)
        out.append(fmu.outputs())
    return out


@pytest.fixture(scope="module")
def work():
    d = tempfile.mkdtemp(prefix="boomsim-fmi3fmus-")
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="module")
def layouts():
    return {name: Layout(name) for name in FMUS}


@pytest.fixture(scope="module")
def unzipped(work):
    """{(name, version): unzip directory} of target/fmu3 (3) and target/fmu (2), unpacked once."""
    dirs = {}
    for name in FMUS:
        dirs[name, 3] = str(extract(str(fmu3_path(name)), f"{work}/{name}-3"))
        dirs[name, 2] = str(extract(fmu_path(name), f"{work}/{name}-2"))
    return dirs


def process_parameters():
    """The parameter set resources/process.ssv both components of the system bind."""
    with zipfile.ZipFile(SYSTEM) as z:
        root = ET.fromstring(z.read("resources/process.ssv"))
    ns = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
    params = {p.get("name"): [float(p.find(f"{ns}Real").get("value"))] for p in root.iter(f"{ns}Parameter")}
    assert set(params) == {"corr_time", "corr_cross"}, params
    return params


@pytest.fixture(scope="module")
def system_record(layouts, work):
    """The 2.0 system run by boomsim for STOP s: every input and output of both components
    (calculated parameters too) as {column: array}."""
    if not SYSTEM.exists():
        pytest.fail(f"{SYSTEM} is missing: run scripts/package.sh first")
    columns = [f"{COMPONENT[name]}.{n}" for name, lay in layouts.items()
               for n in lay.input_keys + lay.keys]
    out = f"{work}/system.csv"
    p = boomsim("run", SYSTEM, "--stop-time", STOP, "--out", out, "--output", ",".join(columns))
    assert p.returncode == 0, p.stderr
    record = read_csv(out)
    assert set(columns) <= set(record), set(columns) - set(record)
    steps = grid(N_STEPS, STOP)
    assert list(record["time"]) == [t for t, _ in steps] + [STOP], "not boomsim's time grid"
    return record


def recorded(record, layout, keys):
    return np.column_stack([record[f"{COMPONENT[layout.name]}.{n}"] for n in keys])


@pytest.fixture(scope="module")
def twins(layouts, unzipped, system_record):
    """{name: the runs of the FMU and its 2.0 twin on the recorded inputs}, computed once."""
    cache = {}

    def get(name):
        if name not in cache:
            lay = layouts[name]
            rows = recorded(system_record, lay, lay.input_keys)
            steps = grid(N_STEPS, STOP)
            result = {"rows": rows, "steps": steps}
            for version, cls in ((3, Fmu3), (2, Fmu2)):
                fmu = cls(lay, unzipped[name, version])
                try:
                    out, state = run(fmu, process_parameters(), rows, steps, state_at=STATE_STEP)
                    again = replay(fmu, state, rows, steps, STATE_STEP)
                    fmu.free_state(state)
                    result[version] = {"out": out, "replay": again, "messages": list(fmu.messages)}
                finally:
                    fmu.close()
            cache[name] = result
        return cache[name]
    return get


# ---- the archives ----

@pytest.mark.parametrize("name", FMUS)
def test_validate_fmu_reports_no_problem(name):
    assert validate_fmu(str(fmu3_path(name))) == []


@pytest.mark.parametrize("name", FMUS)
def test_the_archive_holds_binary_description_and_documentation(name):
    with zipfile.ZipFile(fmu3_path(name)) as z:
        names = set(z.namelist())
        assert f"binaries/x86_64-linux/{name}.so" in names, sorted(names)
        assert "documentation/index.html" in names, sorted(names)
        assert z.read("modelDescription.xml") == (ROOT / "modelDescription" / "fmi3" / f"{name}.xml").read_bytes()
        assert read_model_description(str(fmu3_path(name))).coSimulation.modelIdentifier == name


# ---- the twins on the inputs the system gave ----

@pytest.mark.parametrize("name", FMUS)
def test_every_output_equals_the_fmi2_twin_at_every_point(name, layouts, twins, system_record):
    lay, r = layouts[name], twins(name)
    for v in (3, 2):
        assert not r[v]["messages"], (v, r[v]["messages"][:5])
    assert_close(r[3]["out"], r[2]["out"], lay.keys, f"{name}: FMU3Slave vs the FMI 2.0 twin")
    # the 2.0 twin repeats boomsim's record: the inputs fed are those the FMUs received
    ref = recorded(system_record, lay, lay.keys)
    assert np.array_equal(np.array(r[2]["out"]), ref), f"{name}: the 2.0 twin differs from boomsim's record"
    # the run is not trivial: the boom moves, its bounds open, the forces pulse
    out = {k: np.array(r[3]["out"])[:, i] for i, k in enumerate(lay.keys)}
    if name == "Boom":
        assert np.max(np.abs(out["theta_mid[3]"])) > 1e-4
        assert np.max(out["tip_upper"] - out["tip_mid"]) > 0 and np.max(out["tip_mid"] - out["tip_lower"]) > 0
        assert np.all(out["valid"] == 1.0)
        assert np.all(out["mode_frequency[1]"] > 0)
        for lo, mid, hi in (("theta_lower[5]", "theta_mid[5]", "theta_upper[5]"),
                            ("offset_lower[7]", "offset_mid[7]", "offset_upper[7]")):
            assert np.all(out[lo] <= out[mid]) and np.all(out[mid] <= out[hi]), mid
    else:
        assert np.max(np.abs(out["F_mid[4]"])) > 1e3 and np.max(np.abs(out["F_sample[4]"] - out["F_mid[4]"])) > 0


@pytest.mark.parametrize("name", FMUS)
def test_a_state_taken_half_way_replays_bitwise(name, layouts, twins):
    lay, r = layouts[name], twins(name)
    for v in (3, 2):
        first = r[v]["out"][STATE_STEP:]
        assert r[v]["replay"] == first, f"{name} FMI {v}.0: the replay from t = 5 s differs from the first pass"
    assert_close(r[3]["replay"], r[2]["replay"], lay.keys, f"{name}: the replays of FMI 3.0 and 2.0")


# ---- the tunable seed ----

@pytest.mark.parametrize("then,at", [(5, 300), (2, 150)])
def test_sample_seed_set_in_step_mode_changes_the_sample_as_in_fmi2(then, at, layouts, unzipped, system_record):
    """From 0 (the zero realisation) to `then` before step `at` (the branch of the
    description of sample_seed)."""
    lay = layouts["PipelineForce"]
    assert lay.vars["sample_seed"].type == "Int32" and lay.vars["sample_seed"].variability == "tunable"
    n = 600
    rows = recorded(system_record, lay, lay.input_keys)
    steps = grid(n, n * H)
    params = {**process_parameters(), "sample_seed": [0]}
    runs = {}
    for label, cls, change in ((3, Fmu3, True), (2, Fmu2, True), ("unchanged", Fmu2, False)):
        fmu = cls(lay, unzipped["PipelineForce", 3 if cls is Fmu3 else 2])
        try:
            def on_step(k):
                if change and k == at:
                    fmu.set("sample_seed", [then])  # 3.0: fmi3SetInt32 in Step Mode
            runs[label], _ = run(fmu, params, rows, steps, on_step=on_step)
            assert not fmu.messages, fmu.messages
        finally:
            fmu.close()
    assert_close(runs[3], runs[2], lay.keys, f"sample_seed 0 -> {then} at t = {at * H} s: FMI 3.0 vs 2.0")
    cols = [i for i, k in enumerate(lay.keys) if k.startswith("F_sample[")]
    changed, unchanged = np.array(runs[3])[:, cols], np.array(runs["unchanged"])[:, cols]
    assert np.array_equal(changed[:at + 1], unchanged[:at + 1])
    assert np.any(changed[at + 1:] != unchanged[at + 1:]), "setting sample_seed changed nothing"


def test_a_sample_seed_change_not_from_0_is_refused_as_in_fmi2(layouts, unzipped, system_record):
    """The description allows a change after initialisation only from 0: from 1 to 7 the
    next step fails in both, with the same message."""
    lay = layouts["PipelineForce"]
    rows = recorded(system_record, lay, lay.input_keys)
    steps = grid(100, 1.0)
    messages = {}
    for version, cls in ((3, Fmu3), (2, Fmu2)):
        fmu = cls(lay, unzipped["PipelineForce", version])
        try:
            # the stop time of the whole grid: the step after the change is within it
            run(fmu, {"sample_seed": [1]}, rows, steps[:50], stop=steps[-1][0] + steps[-1][1])
            fmu.set("sample_seed", [7])
            fmu.set_inputs(rows[51])
            slave = fmu.slave if version == 3 else fmu.inst.slave
            with pytest.raises(FMICallException) as e:
                slave.doStep(*steps[50])
            assert e.value.status == ERROR
            messages[version] = [(s, c, m) for s, c, m in fmu.messages]
        finally:
            fmu.close()
    assert len(messages[3]) == 1 and messages[3][0][:2] == (ERROR, "logStatusError"), messages[3]
    assert names_variable(messages[3][0][2], "sample_seed"), messages[3]
    assert [(s, c, m.replace("fmi2DoStep", "fmi3DoStep")) for s, c, m in messages[2]] == messages[3]


# ---- the validity guard ----

def validity_run(fmu, steps=300):
    """The Boom driven beyond validity_limit = 2 deg (test_boom_modes' case: 3e5 N at the
    bend of joint 5): the status of every step and `valid` after it."""
    lay = fmu.layout
    inputs = {v.name: [float(x) for x in str(v.start).split()] for v in lay.inputs}
    inputs["F_mid"][3] = 3e5  # element 4 is F_mid[5]
    flat = [x for v in lay.inputs for x in inputs[v.name]]
    fmu.start({"validity_limit": [2.0]}, flat, steps * H)
    valid_col = lay.keys.index("valid")
    statuses, valid = [], [fmu.outputs()[valid_col]]
    for t, h in grid(steps, steps * H):
        fmu.set_inputs(flat)
        statuses.append(fmu.step(t, h))
        valid.append(fmu.outputs()[valid_col])
    return statuses, valid


def test_validity_warning_is_fmi3warning_with_the_fmi2_message(layouts, unzipped):
    lay = layouts["Boom"]
    results = {}
    for version, cls in ((3, Fmu3), (2, Fmu2)):
        fmu = cls(lay, unzipped["Boom", version])
        try:
            results[version] = validity_run(fmu) + (list(fmu.messages),)
        finally:
            fmu.close()
    (s3, valid3, m3), (s2, valid2, m2) = results[3], results[2]
    assert s3.count(WARNING) == 1 and set(s3) == {OK, WARNING}, s3
    assert s3 == s2, "the 2.0 twin warns at another step"
    k = s3.index(WARNING)
    assert valid3 == valid2 == [1.0] * (k + 1) + [0.0] * (len(s3) - k)
    assert len(m3) == 1, m3
    status, category, message = m3[0]
    assert (status, category) == (WARNING, "logStatusWarning")
    assert "validity_limit = ±2 deg" in message and "outside its range" in message, message
    assert [(s, c, m) for s, c, m in m2] == [(WARNING, "logStatusWarning", message)], m2


def test_validity_warning_without_logging_is_the_status_alone(layouts, unzipped):
    fmu = Fmu3(layouts["Boom"], unzipped["Boom", 3], logging_on=False)
    try:
        statuses, valid = validity_run(fmu)
        assert statuses.count(WARNING) == 1 and valid[-1] == 0.0
        assert fmu.messages == []
    finally:
        fmu.close()


# ---- wrong calls ----

# per FMU: an array input, an array output, fixed parameters, values outside the
# declared range (Initialization Mode) and a Float64 for Int32 access
CASES = {
    "Boom": dict(input="F_mid", output="theta_mid", fixed=["m", "k", "beta"],
                 ranges=[("corr_cross", [2.0]), ("line_mass", [-1.0]), ("mass_model", [3])],
                 float64="tip_mid"),
    "PipelineForce": dict(input="section_angle", output="F_mid", fixed=["pipe_diameter", "l"],
                          ranges=[("pressure_drop", [1.5]), ("sample_modes", [201])],
                          float64="p_outlet_mid"),
}


def names_variable(message, name):
    """`name` in `message` as a word (an element `name[i]` counts)."""
    return re.search(rf"(?<![\w\[]){re.escape(name)}(?![\w])", message) is not None


def wrong_calls(fmu, case):
    """(phase, what, call, the variable the message must name) of every refusal checked."""
    s, lay = fmu.slave, fmu.layout
    vr = fmu.vr
    inp, n_in = case["input"], count(lay.vars[case["input"]])
    out, n_out = case["output"], count(lay.vars[case["output"]])
    start = [float(x) for x in str(lay.vars[inp].start).split()]
    assert len(start) == n_in
    calls = []
    for name, value in case["ranges"]:
        v = lay.vars[name]
        assert v.min is not None or v.max is not None, name
        setter = s.setInt32 if v.type == "Int32" else s.setFloat64
        calls.append(("init", f"{name} = {value[0]} outside [{v.min}, {v.max}]",
                      lambda setter=setter, r=v.valueReference, value=value: setter([r], value), name))
    calls += [
        ("step", f"getFloat64 {inp} nValues {n_in - 1}", lambda: s.getFloat64([vr(inp)], nValues=n_in - 1), inp),
        ("step", f"setFloat64 {inp} nValues {n_in - 1}", lambda: s.setFloat64([vr(inp)], start[:-1]), inp),
        ("step", f"getFloat64 {out} nValues {n_out - 1}", lambda: s.getFloat64([vr(out)], nValues=n_out - 1), out),
    ]
    for name in case["fixed"]:
        v = lay.vars[name]
        assert v.variability == "fixed", name
        values = [float(x) for x in str(v.start).split()]
        calls.append(("step", f"{name} set in Step Mode",
                      lambda r=v.valueReference, values=values: s.setFloat64([r], values), name))
    for x in (math.nan, math.inf, -math.inf):
        bad = list(start)
        bad[1] = x
        calls.append(("step", f"{inp} element 2 = {x}", lambda bad=bad: s.setFloat64([vr(inp)], bad), inp))
    f64 = case["float64"]
    calls += [
        ("step", "setFloat64 of an unknown value reference", lambda: s.setFloat64([UNKNOWN_VR], [1.0]), str(UNKNOWN_VR)),
        ("step", "getFloat64 of an unknown value reference", lambda: s.getFloat64([UNKNOWN_VR]), str(UNKNOWN_VR)),
        ("step", f"getInt32 of the Float64 {f64}", lambda: s.getInt32([vr(f64)]), f64),
        ("step", f"setInt32 of the Float64 {f64}", lambda: s.setInt32([vr(f64)], [1]), f64),
        ("step", f"getInt32 of the Float64 array {inp}", lambda: s.getInt32([vr(inp)], nValues=n_in), inp),
    ]
    return calls


def do_wrong_calls(fmu, case, check):
    """Makes every wrong call of `case` in its phase, `check(what, variable, exception,
    new messages)` after each; the instance still steps afterwards."""
    calls = wrong_calls(fmu, case)
    for phase in ("init", "step"):
        if phase == "init":
            fmu.slave.enterInitializationMode(startTime=0.0, stopTime=1.0)
        for p, what, call, variable in calls:
            if p != phase:
                continue
            before = len(fmu.messages)
            with pytest.raises(FMICallException) as e:
                call()
            check(what, variable, e.value, fmu.messages[before:])
        if phase == "init":
            fmu.slave.exitInitializationMode()
    assert fmu.step(0.0, H) == OK, fmu.messages[-3:]


@pytest.mark.parametrize("name", FMUS)
def test_wrong_calls_are_fmi3error_with_a_message_naming_the_variable(name, layouts, unzipped):
    fmu = Fmu3(layouts[name], unzipped[name, 3])
    try:
        def check(what, variable, exc, messages):
            assert exc.status == ERROR, (what, exc)
            errors = [m for s, c, m in messages if s == ERROR and c == "logStatusError"]
            assert errors and len(errors) == len(messages), (what, messages)
            assert any(names_variable(m, variable) for m in errors), (what, variable, errors)
        do_wrong_calls(fmu, CASES[name], check)
    finally:
        fmu.close()


@pytest.mark.parametrize("name", FMUS)
def test_without_logging_nothing_is_logged_even_for_errors(name, layouts, unzipped):
    fmu = Fmu3(layouts[name], unzipped[name, 3], logging_on=False)
    try:
        def check(what, variable, exc, messages):
            assert exc.status == ERROR, (what, exc)
        do_wrong_calls(fmu, CASES[name], check)
    finally:
        fmu.close()
    assert fmu.messages == []


def wrong_token_messages(layout, unzipdir, logging_on=True):
    """Instantiates with a wrong instantiationToken (which must fail): what was logged."""
    messages = []

    def log(env, status, category, message):
        messages.append((status, (category or b"").decode(), (message or b"").decode()))

    slave = FMU3Slave(guid=FALSE_TOKEN, unzipDirectory=unzipdir, modelIdentifier=layout.ident,
                      instanceName="wrong")
    try:
        with pytest.raises(Exception, match="Failed to instantiate"):
            slave.instantiate(loggingOn=logging_on, logMessage=log)
    finally:
        slave.freeLibrary()
    return messages


def wrong_token_message(layout, unzipdir):
    messages = wrong_token_messages(layout, unzipdir)
    assert len(messages) == 1, messages
    status, category, message = messages[0]
    assert (status, category) == (ERROR, "logStatusError")
    return message


@pytest.mark.parametrize("name", FMUS)
def test_a_wrong_instantiation_token_gives_no_instance_and_a_message(name, layouts, unzipped):
    message = wrong_token_message(layouts[name], unzipped[name, 3])
    assert "instantiationToken" in message and FALSE_TOKEN in message, message
    assert layouts[name].md3.guid in message, message
    assert wrong_token_messages(layouts[name], unzipped[name, 3], logging_on=False) == []


@pytest.mark.parametrize("name", FMUS)
def test_the_wrong_token_message_quotes_the_token_plainly(name, layouts, unzipped):
    """The message is for the user of the FMU: the token as given, not a Rust Option."""
    message = wrong_token_message(layouts[name], unzipped[name, 3])
    assert "Some(" not in message and "None" not in message, message


# ---- unsupported functions and exports ----

def library(layout, unzipdir):
    """The FMU's shared library by a ctypes handle of its own (fmpy's keeps its argtypes)."""
    return C.CDLL(f"{unzipdir}/binaries/x86_64-linux/{layout.ident}.so")


@pytest.mark.parametrize("name", FMUS)
def test_unsupported_functions_return_fmi3error(name, layouts, unzipped):
    lay = layouts[name]
    fmu = Fmu3(lay, unzipped[name, 3])
    try:
        fmu.start({}, [x for v in lay.inputs for x in map(float, str(v.start).split())], 1.0)
        lib, inst = library(lay, unzipped[name, 3]), C.c_void_p(fmu.slave.component)
        out_vr = (C.c_uint32 * 1)(lay.outputs[0].valueReference)
        in_vr = (C.c_uint32 * 1)(lay.inputs[0].valueReference)
        one, value, size = C.c_size_t(1), (C.c_double * 1)(), C.c_size_t(7)
        state = fmu.get_state()
        buf = (C.c_uint8 * 64)()
        flags = [C.c_bool() for _ in range(5)]
        calls = {
            "fmi3EnterEventMode": (inst,),
            "fmi3EnterStepMode": (inst,),
            "fmi3UpdateDiscreteStates": (inst, *map(C.byref, flags), C.byref(C.c_double())),
            "fmi3GetDirectionalDerivative": (inst, out_vr, one, in_vr, one, (C.c_double * 1)(1.0), one, value, one),
            "fmi3GetAdjointDerivative": (inst, out_vr, one, in_vr, one, (C.c_double * 1)(1.0), one, value, one),
            "fmi3SerializedFMUStateSize": (inst, C.c_void_p(state.value), C.byref(size)),
            "fmi3SerializeFMUState": (inst, C.c_void_p(state.value), buf, C.c_size_t(64)),
            "fmi3DeserializeFMUState": (inst, buf, C.c_size_t(64), C.byref(C.c_void_p())),
            "fmi3EnterConfigurationMode": (inst,),
            "fmi3GetOutputDerivatives": (inst, out_vr, one, (C.c_int32 * 1)(1), value, one),
            "fmi3EnterContinuousTimeMode": (inst,),
            "fmi3SetTime": (inst, C.c_double(0.5)),
            "fmi3GetNumberOfContinuousStates": (inst, C.byref(size)),
            "fmi3GetClock": (inst, out_vr, one, (C.c_bool * 1)()),
            "fmi3ActivateModelPartition": (inst, C.c_uint32(1), C.c_double(0.0)),
        }
        for fname, args in calls.items():
            f = getattr(lib, fname)
            f.restype = C.c_int
            before = len(fmu.messages)
            assert f(*args) == ERROR, fname
            assert any(s == ERROR and fname in m for s, _, m in fmu.messages[before:]), (fname, fmu.messages[before:])
        assert size.value == 7, "fmi3SerializedFMUStateSize wrote a size"
        # no Model Exchange or Scheduled Execution instance, even with the right token
        callback = fmu.slave.logMessage
        for fname, extra in (("fmi3InstantiateModelExchange", ()),
                             ("fmi3InstantiateScheduledExecution", (C.c_void_p(), C.c_void_p(), C.c_void_p()))):
            f = getattr(lib, fname)
            f.restype = C.c_void_p
            before = len(fmu.messages)
            got = f(b"other", lay.md3.guid.encode(), f"{unzipped[name, 3]}/resources/".encode(),
                    False, True, None, callback, *extra)
            assert got is None, fname
            assert any(s == ERROR and fname in m for s, _, m in fmu.messages[before:]), (fname, fmu.messages[before:])
        # the instance is unharmed
        fmu.free_state(state)
        assert fmu.step(0.0, H) == OK, fmu.messages[-3:]
    finally:
        fmu.close()


@pytest.mark.parametrize("name", FMUS)
def test_every_function_of_fmi3functions_h_is_exported(name, layouts, unzipped):
    header = (fmi3_headers() / "fmi3Functions.h").read_text()
    names = re.findall(r"^FMI3_Export\s+(\w+)TYPE\s+(\w+)\s*;", header, re.M)
    assert all(t == f for t, f in names), names
    names = [f for _, f in names]
    assert len(names) == len(set(names)) == 75, len(names)
    lib = library(layouts[name], unzipped[name, 3])
    missing = [f for f in names if not hasattr(lib, f)]
    assert not missing, missing
    # the FMI 2.0 interface of the same library stays
    assert hasattr(lib, "fmi2DoStep") and hasattr(lib, "fmi2Instantiate")
