"""The PipelineForce FMU in fmpy: validation, pulsation, table mode, bad parameters."""
import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from conftest import DEM, Instance, assert_initialisation_fails, fmu_path, fmu_with_resource

BENDS = range(2, 8)


@pytest.fixture(scope="module")
def pf():
    return fmu_path("PipelineForce")


def test_validate_fmu_reports_no_problems(pf):
    assert validate_fmu(pf) == []


def test_elbow_thrust_dips_once_per_stroke(pf):
    period = 2.2
    res = simulate_fmu(pf, fmi_type="CoSimulation", stop_time=2 * period, output_interval=0.005,
                       start_values={"stroke_period": period, "force_model": 1,
                                     # the elbow thrust takes a known changeover
                                     "changeover_time_lower": 0.25, "changeover_time_upper": 0.25,
                                     "flow_stall_lower": 0.9, "flow_stall_upper": 0.9},
                       output=["F_mid[4]", "p_outlet_mid", "sample_norm"])
    t, f = res["time"], res["F_mid[4]"]
    # the force dips once per stroke, at the middle of the changeover
    low = f < 0.5 * (f.max() + f.min())
    starts = t[1:][low[1:] & ~low[:-1]]
    assert len(starts) == 2, starts
    assert abs((starts[1] - starts[0]) - period) < 0.006
    dip = t[np.argmin(f[t < period])]
    assert abs(dip - (period - 0.125)) < 0.006, dip
    assert np.all(res["sample_norm"] <= 1.0 + 1e-9)


def flow_rate(t, period, tc, stall):
    """s_q'(t) of the pump with changeover time tc and flow stall `stall`, written here
    independently of the FMU (numpy broadcasting over t, tc and stall)."""
    tau = np.mod(t, period) - (period - tc)
    inside = (tau >= 0) & (tau < tc)
    wdot = np.where(inside, math.pi / tc * np.sin(2 * math.pi * np.clip(tau, 0, tc) / tc), 0.0)
    return -stall * wdot / (1 - stall * tc / (2 * period))


KNOWN_CHANGEOVER = {"changeover_time_lower": 0.25, "changeover_time_upper": 0.25,
                    "flow_stall_lower": 0.9, "flow_stall_upper": 0.9}


def test_section_load_is_the_plug_inertia_with_zero_mean(pf):
    """Default model with a known changeover: F_j = −ρ l_j q̄ s_q'(t) along section j,
    written independently here."""
    period, tc, stall = 2.2, 0.25, 0.9
    dt = 0.001
    res = simulate_fmu(pf, fmi_type="CoSimulation", stop_time=period, output_interval=dt,
                       start_values=KNOWN_CHANGEOVER,
                       output=["F_mid[3]", "F_rad[3]", "accel_mid", "dir_x[3]", "dir_z[3]"])
    t = res["time"]
    sdot = flow_rate(t, period, tc, stall)
    area = math.pi * 0.125 ** 2 / 4
    q_lo, q_hi = 55 / 3600, 65 / 3600
    mid = -9.25 * sdot * (2350 * q_lo + 2450 * q_hi) / 2
    rad = np.maximum(9.25 * np.abs(sdot) * (2450 * q_hi - 2350 * q_lo) / 2, 1000.0)
    assert np.allclose(res["F_mid[3]"], mid, rtol=1e-9, atol=1e-6)
    assert np.allclose(res["F_rad[3]"], rad, rtol=1e-9, atol=1e-6)
    assert np.allclose(res["accel_mid"], 60 / 3600 * sdot / area, rtol=1e-9, atol=1e-9)
    # zero mean over a stroke (the static part is held at the loaded pose), about 16 m/s²
    # and 4.4 kN at the deepest changeover (physics.md §3)
    assert abs(np.mean(res["F_mid[3]"][:-1])) < 1e-3 * np.max(np.abs(mid))
    assert 15.5 < np.max(np.abs(res["accel_mid"])) < 16.5
    assert 4.2e3 < np.max(np.abs(res["F_mid[3]"])) < 4.6e3
    # along section 3 (elevation 20° at the default pose)
    assert np.allclose(res["dir_x[3]"], math.cos(math.radians(20)), atol=1e-12)
    assert np.allclose(res["dir_z[3]"], math.sin(math.radians(20)), atol=1e-12)


def test_default_interval_is_the_exact_range_over_the_box(pf):
    """The default box — density, mean flow, changeover time 0.2–0.3 s, flow stall 0.8–1 —
    without the allowance: a dense numpy grid of the box (the plug force of every point)
    never leaves [F_mid − F_rad, F_mid + F_rad] and comes to both ends within its own
    resolution, over the changeovers of a stroke."""
    period = 2.2
    res = simulate_fmu(pf, fmi_type="CoSimulation", stop_time=period, output_interval=0.001,
                       start_values={"radius_floor": 0.0}, output=["F_mid[3]", "F_rad[3]"])
    t = res["time"]
    keep = np.mod(t, period) > period - 0.32
    t, mid, rad = t[keep], res["F_mid[3]"][keep], res["F_rad[3]"][keep]
    tc = np.linspace(0.2, 0.3, 801)[None, :, None]
    stall = np.linspace(0.8, 1.0, 11)[None, None, :]
    rate = flow_rate(t[:, None, None], period, tc, stall)
    corners = [rho * q / 3600 for rho in (2350, 2450) for q in (55, 65)]
    forces = np.stack([-9.25 * c * rate for c in corners])      # (corner, t, tc, stall)
    lo, hi = forces.min(axis=(0, 2, 3)), forces.max(axis=(0, 2, 3))
    resolution = np.abs(np.diff(forces, axis=2)).max(axis=(0, 2, 3))
    tol = 1e-9 * np.maximum(np.abs(mid) + rad, 1.0)
    assert np.all(lo >= mid - rad - tol) and np.all(hi <= mid + rad + tol)
    assert np.all(lo - (mid - rad) <= resolution + tol)
    assert np.all((mid + rad) - hi <= resolution + tol)
    # the changeover's uncertainty is felt: up to about the 4.4 kN peak itself
    assert 3e3 < rad.max() < 6e3, rad.max()


def test_interval_contains_the_sample_and_directions_are_unit(pf):
    out = [f"{n}[{j}]" for n in ("F_mid", "F_rad", "F_sample", "dir_x", "dir_z") for j in BENDS]
    res = simulate_fmu(pf, fmi_type="CoSimulation", stop_time=10.0, output_interval=0.01, output=out)
    for j in BENDS:
        assert np.allclose(np.hypot(res[f"dir_x[{j}]"], res[f"dir_z[{j}]"]), 1.0, atol=1e-12)
        assert np.all(res[f"F_rad[{j}]"] >= 0)
    # an admissible sample need not stay in the pointwise interval, but it is close to it
    worst = max(np.max(np.abs(res[f"F_sample[{j}]"] - res[f"F_mid[{j}]"]) / np.maximum(res[f"F_rad[{j}]"], 1e-9))
                for j in BENDS)
    assert 0.05 < worst < 3.0, worst


def test_table_mode_reads_resources_and_gives_the_envelope(pf, tmp):
    path = fmu_with_resource(pf, "dem.csv", DEM, tmp)
    res = simulate_fmu(path, fmi_type="CoSimulation", stop_time=2.0, output_interval=0.05,
                       start_values={"force_table": "dem.csv"},
                       output=["F_mid[3]", "F_rad[3]", "F_mid[7]", "dir_z[3]"])
    # run r at t: 1000 (b+1) + 100 r + 100 t → envelope mid +50, radius 50
    t = res["time"]
    assert np.allclose(res["F_mid[3]"], 2000 + 50 + 100 * t, atol=1e-9)
    assert np.allclose(res["F_rad[3]"], 50.0, atol=1e-9)
    assert np.allclose(res["F_mid[7]"], 6000 + 50 + 100 * t, atol=1e-9)


def test_malformed_table_names_file_and_line(pf, tmp):
    bad = "time,F2,F3,F4,F5,F6,F7\n0,1,2,3,4,5,6\n0.1,1,2,oops,4,5,6\n"
    inst = Instance(fmu_with_resource(pf, "bad.csv", bad, tmp))
    try:
        with pytest.raises(Exception):
            inst.initialize({"force_table": "bad.csv"})
        assert any("bad.csv:3: column \"F4\": \"oops\" is not a number" in m for m in inst.errors()), inst.messages
    finally:
        inst.close()


BAD = [
    ({"density_lower": 2500.0, "density_upper": 2400.0},
     "density_lower = 2500 kg/m3 must not exceed density_upper = 2400 kg/m3"),
    ({"p_outlet_lower": 7.0}, "p_outlet_lower = 7 MPa must not exceed p_outlet_upper = 6 MPa"),
    ({"pipe_diameter": 0.0}, "pipe_diameter = 0 m must be positive"),
    ({"density_lower": -1.0}, "density_lower = -1 kg/m3 must be positive"),
    ({"stroke_period": 0.0}, "stroke_period = 0 s must be positive"),
    ({"changeover_time_upper": 3.0}, "changeover_time_upper = 3 s must be shorter than stroke_period = 2.2 s"),
    ({"changeover_time_lower": 0.35}, "changeover_time_lower = 0.35 s must not exceed changeover_time_upper = 0.3 s"),
    ({"flow_stall_lower": 0.95, "flow_stall_upper": 0.85}, "flow_stall_lower = 0.95 must not exceed flow_stall_upper = 0.85"),
    ({"force_model": 1}, "force_model = 1 (elbow thrust) takes the changeover as known"),
    ({"corr_time": 0.0}, "corr_time = 0 s must be positive"),
    ({"corr_cross": -0.2}, "corr_cross = -0.2 must lie in (-0.2, 1]"),
    ({"force_table": "missing.csv"}, "missing.csv: cannot read"),
    ({"force_model": 2}, "force_model = 2 is outside its declared range"),
    ({"radius_floor": -1.0}, "radius_floor = -1 is outside its declared range"),
]


@pytest.mark.parametrize("values,message", BAD)
def test_bad_parameters_give_clean_errors(pf, values, message):
    assert_initialisation_fails(pf, values, message)


def test_non_finite_input_is_refused(pf):
    inst = Instance(pf)
    try:
        inst.initialize()
        with pytest.raises(Exception):
            inst.set("section_angle[3]", math.nan)
        assert any("section_angle[3] = NaN is not finite" in m for m in inst.errors())
    finally:
        inst.close()


def test_sample_is_independent_of_the_step_size(pf):
    a = simulate_fmu(pf, fmi_type="CoSimulation", stop_time=4.0, output_interval=0.02,
                     start_values={"sample_horizon": 10.0, "sample_seed": 3}, output=["F_sample[5]"])
    b = simulate_fmu(pf, fmi_type="CoSimulation", stop_time=4.0, output_interval=0.04,
                     start_values={"sample_horizon": 10.0, "sample_seed": 3}, output=["F_sample[5]"])
    assert np.allclose(a["F_sample[5]"][::2], b["F_sample[5]"], rtol=1e-12, atol=1e-9)
