"""The force table of a DEM pipe run (`boomsim dem pipe`, LIGGGHTS) loads in the
PipelineForce FMU through fmpy, and its outputs are the envelope of the runs
(computed here independently with numpy). The table is the DEM section's load fluctuation
scaled by the section lengths, for force_model 0: proportional channels with zero mean,
applied along the section axes. The table comes from the Rust smoke test
(target/dem-smoke/pipe, written by `cargo test`); if it is missing it is made here."""

import csv
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ROOT, fmu_path

SMOKE = ROOT / "target" / "dem-smoke" / "pipe"
SMOKE_ARGS = ["--diameter", "0.07", "--bend-radius", "0.12", "--inlet-length", "0.2",
              "--middle-length", "0.2", "--outlet-length", "0.2", "--radius-scale", "1.5",
              "--v-mean", "0.8", "--stroke-period", "0.6", "--changeover", "0.15",
              "--drive-length", "0.1", "--drive-tau", "0.005", "--fill-time", "1.3",
              "--measure-time", "0.6", "--seeds", "2"]


@pytest.fixture(scope="module")
def table():
    path = SMOKE / "force_table.csv"
    if not path.exists():
        boomsim = ROOT / "target" / "release" / "boomsim"
        subprocess.run([str(boomsim), "dem", "pipe", "--out", str(SMOKE)] + SMOKE_ARGS, check=True)
    return path


def read_runs(path):
    runs, params = {}, {}
    with open(path) as f:
        rows = [l for l in f]
    for l in rows:
        if l.startswith("#") and "=" in l:
            k, v = l[1:].split("=", 1)
            params[k.strip()] = v.strip()
    data = [l for l in rows if not l.startswith("#")]
    for r in csv.DictReader(data):
        runs.setdefault(int(r["run"]), []).append([float(r["time"])] + [float(r[f"F{j}"]) for j in range(2, 8)])
    return {k: np.array(v) for k, v in runs.items()}, params


# the PipelineForce defaults l[2..7] (m) and section_angle[1..7] start values (deg)
LENGTHS = [11.85, 9.25, 9.0, 11.635, 7.31, 4.25]
SECTION_ANGLES = [90.0, 50.0, 20.0, -10.0, -20.0, -45.0, -80.0]


def test_dem_force_table_is_the_scaled_section_fluctuation(table):
    runs, params = read_runs(table)
    assert params["force_model"] == "0" and "pose" not in params
    for r in runs.values():
        body = r[:-1]  # the periodic table closes with its first row repeated
        f = body[:, 1:]
        assert np.abs(f.mean(axis=0)).max() < 1e-9 * max(1.0, np.abs(f).max())
        for j in range(6):
            assert np.allclose(f[:, j], f[:, 0] * LENGTHS[j] / LENGTHS[0], rtol=1e-9, atol=1e-9)
        assert np.abs(f[:, 0]).max() > 1.0


def test_dem_force_table_loads_and_gives_the_envelope_of_the_runs(table):
    runs, params = read_runs(table)
    assert len(runs) == 2 and params["table_periodic"] in ("true", "false")
    assert float(params["corr_time"]) > 0
    pf = fmu_path("PipelineForce")
    t0, t1 = runs[1][0, 0], runs[1][-1, 0]
    res = simulate_fmu(pf, fmi_type="CoSimulation", start_time=0.0, stop_time=float(t1), output_interval=0.01,
                       start_values={"force_table": str(table), "corr_time": float(params["corr_time"]),
                                     "force_model": int(params["force_model"])},
                       output=[f"F_mid[{j}]" for j in range(2, 8)] + [f"F_rad[{j}]" for j in range(2, 8)]
                       + [f"dir_x[{j}]" for j in range(2, 8)] + [f"dir_z[{j}]" for j in range(2, 8)])
    t = res["time"]
    inside = (t >= t0) & (t <= t1)
    assert inside.sum() > 10
    for j in range(2, 8):
        a = np.interp(t, runs[1][:, 0], runs[1][:, j - 1])
        b = np.interp(t, runs[2][:, 0], runs[2][:, j - 1])
        mid, rad = (np.maximum(a, b) + np.minimum(a, b)) / 2, (np.maximum(a, b) - np.minimum(a, b)) / 2
        assert np.allclose(res[f"F_mid[{j}]"][inside], mid[inside], rtol=1e-9, atol=1e-9), j
        assert np.allclose(res[f"F_rad[{j}]"][inside], rad[inside], rtol=1e-9, atol=1e-9), j
        # force_model 0: along the axis of section j (the FMU's section_angle inputs)
        psi = np.radians(SECTION_ANGLES[j - 1])
        assert np.allclose(res[f"dir_x[{j}]"], np.cos(psi)) and np.allclose(res[f"dir_z[{j}]"], np.sin(psi)), j
    # the DEM forces are not all zero
    assert np.abs(res["F_mid[3]"][inside]).max() > 0.01


def test_dem_force_table_repeats_with_its_period(table):
    runs, params = read_runs(table)
    assert params["table_periodic"] == "true"
    first, last = runs[1][0, 0], runs[1][-1, 0]
    period = last - first
    # the table ends with its first row one period later: the wrap is continuous
    assert np.allclose(runs[1][-1, 1:], runs[1][0, 1:])
    pf = fmu_path("PipelineForce")
    res = simulate_fmu(pf, fmi_type="CoSimulation", start_time=0.0, stop_time=float(last + 2 * period),
                       output_interval=0.01,
                       start_values={"force_table": str(table), "table_periodic": True,
                                     "corr_time": float(params["corr_time"])},
                       output=["F_mid[3]"])
    t = res["time"]
    later = (t > last + 0.02) & (t < last + period - 0.02)
    assert later.sum() > 10
    a = np.interp(first + (t - first) % period, runs[1][:, 0], runs[1][:, 2])
    b = np.interp(first + (t - first) % period, runs[2][:, 0], runs[2][:, 2])
    assert np.allclose(res["F_mid[3]"][later], ((a + b) / 2)[later], rtol=1e-9, atol=1e-9)
