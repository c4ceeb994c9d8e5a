"""The Boom FMU in fmpy, the way standard tools use it."""
import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from conftest import PAPER_K_STARTS, Instance, assert_initialisation_fails, chain_matrix, fmu_path, start_values

JOINTS = range(2, 8)


@pytest.fixture(scope="module")
def boom():
    return fmu_path("Boom")


@pytest.fixture(scope="module")
def starts(boom):
    return start_values(boom)


def test_validate_fmu_reports_no_problems(boom):
    assert validate_fmu(boom) == []


def static_deflection(starts, forces):
    """K⁻¹ Jᵀ F from the documented conventions, written independently in numpy.

    θ_i (i = 2..7) are absolute section rotations; K is the joint-spring chain plus the
    geometric stiffness of gravity, diag(−g sin φ_i l_i (m_i/2 + Σ distal m)) with the line's
    mass added along every section; the bend of joint j sits at the base of section j, so its
    force loads sections 2..j−1 with lever l_i (−sin φ_i, cos φ_i). Returns (θ in degrees for
    rods 2..7, tip vertical displacement).
    """
    k = [starts[f"k[{i}]"] for i in range(1, 8)]
    l = np.array([starts[f"l[{i}]"] for i in JOINTS])
    phi = np.cumsum([math.radians(starts[f"pose[{i}]"]) for i in JOINTS])
    K = chain_matrix(k)
    if starts["gravity_stiffness"]:
        m = np.array([starts[f"m[{i}]"] for i in JOINTS]) + starts["line_mass"] * l
        lever = np.array([0.5 * m[i] + m[i + 1:].sum() for i in range(6)])
        K += np.diag(-9.80665 * np.sin(phi) * l * lever)
    tau = np.zeros(6)
    for j, (F, dx, dz) in forces.items():
        for i in range(j - 2):
            tau[i] += l[i] * (-math.sin(phi[i]) * dx + math.cos(phi[i]) * dz) * F
    theta = np.linalg.solve(K, tau)
    return np.degrees(theta), float(np.sum(l * np.cos(phi) * theta))


FORCES = {3: (4000.0, 0.6, 0.8), 4: (2500.0, -0.8, 0.6), 6: (3000.0, 0.0, -1.0), 7: (1500.0, 1.0, 0.0)}


def force_start_values(radius_fraction=0.2):
    sv = {}
    for j, (F, dx, dz) in FORCES.items():
        sv.update({f"F_mid[{j}]": F, f"F_rad[{j}]": radius_fraction * F,
                   f"dir_x[{j}]": dx, f"dir_z[{j}]": dz, f"F_sample[{j}]": F})
    return sv


def test_constant_force_gives_static_deflection_and_ordered_bounds(boom, starts):
    outputs = [f"theta_{w}[{i}]" for w in ("lower", "mid", "upper", "sample") for i in JOINTS]
    outputs += [f"offset_{w}[{i}]" for w in ("lower", "mid", "upper") for i in JOINTS]
    outputs += ["tip_lower", "tip_mid", "tip_upper"]
    # damping × 100 so that the free vibration dies out within the run (statics only)
    heavy = {f"c[{i}]": 100 * starts[f"c[{i}]"] for i in JOINTS}
    res = simulate_fmu(boom, fmi_type="CoSimulation", stop_time=400.0, output_interval=0.1,
                       start_values={**force_start_values(), **heavy}, output=outputs)
    theta_static, tip_static = static_deflection(starts, FORCES)
    theta_end = np.array([res[f"theta_mid[{i}]"][-1] for i in JOINTS])
    scale = np.max(np.abs(theta_static))
    assert scale > 1e-3, "the load case should deflect the boom"
    assert np.max(np.abs(theta_end - theta_static)) <= 1e-6 * scale, (theta_end, theta_static)
    assert abs(res["tip_mid"][-1] - tip_static) <= 1e-6 * abs(tip_static)
    # the sample input equals the midpoint here, so the sample trajectory is the midpoint's
    for i in JOINTS:
        assert np.array_equal(res[f"theta_sample[{i}]"], res[f"theta_mid[{i}]"])
    for what in [f"theta_{{}}[{i}]" for i in JOINTS] + [f"offset_{{}}[{i}]" for i in JOINTS] + ["tip_{}"]:
        lo, mid, hi = (res[what.format(w)] for w in ("lower", "mid", "upper"))
        assert np.all(np.isfinite(lo)) and np.all(np.isfinite(hi)), what
        assert np.all(lo <= mid) and np.all(mid <= hi), what
    # a positive radius gives a positive half-width once the boom has moved
    assert res["tip_upper"][-1] - res["tip_mid"][-1] > 0.0


def test_two_instances_in_one_process_are_identical(boom):
    names = [f"theta_{w}[{i}]" for w in ("lower", "mid", "upper", "sample") for i in JOINTS]
    names += ["tip_lower", "tip_mid", "tip_upper"]
    a = Instance(boom, "a")
    b = Instance(boom, "b", unzipdir=a.unzipdir)
    try:
        for inst in (a, b):
            inst.initialize({"corr_time": 0.5, "corr_cross": 0.3})
        t, h = 0.0, 0.01
        ya, yb = [], []
        for n in range(500):
            for inst in (a, b):
                for j in JOINTS:
                    f = 2000.0 * (1.0 + math.sin(0.3 * n + j))
                    inst.set(f"F_mid[{j}]", f)
                    inst.set(f"F_rad[{j}]", 0.1 * f)
                    inst.set(f"F_sample[{j}]", f * (1.0 + 0.05 * math.cos(n)))
            a.slave.doStep(t, h)
            ya.append(a.get(names))
            b.slave.doStep(t, h)
            yb.append(b.get(names))
            t += h
        assert ya == yb
        assert max(abs(y[0]) for y in ya) > 0
    finally:
        b.close()
        a.close()


def test_fmu_state_branching_and_reset_repeat_the_run(boom):
    inst = Instance(boom)
    try:
        inst.initialize(force_start_values())
        t = 0.0
        for _ in range(100):
            inst.slave.doStep(t, 0.05)
            t += 0.05
        state = inst.slave.getFMUstate()
        names = ["theta_mid[3]", "theta_upper[5]", "tip_lower"]
        first = []
        t_branch = t
        for _ in range(50):
            inst.slave.doStep(t, 0.05)
            t += 0.05
            first.append(inst.get(names))
        inst.slave.setFMUstate(state)
        t = t_branch
        again = []
        for _ in range(50):
            inst.slave.doStep(t, 0.05)
            t += 0.05
            again.append(inst.get(names))
        assert first == again
        inst.slave.freeFMUstate(state)
        inst.slave.reset()
        inst.initialize(force_start_values())
        assert inst.get(names) == [0.0, 0.0, 0.0]
    finally:
        inst.close()


def test_bad_start_value_is_a_clean_error(boom):
    with pytest.raises(Exception, match="fmi2ExitInitializationMode"):
        simulate_fmu(boom, fmi_type="CoSimulation", stop_time=1.0, start_values={"m[3]": -1.0})
    inst = Instance(boom)
    try:
        with pytest.raises(Exception):
            inst.initialize({"m[3]": -1.0})
        assert any("m[3] = -1 kg must be positive" in m for m in inst.errors()), inst.messages
    finally:
        inst.close()


BAD_PARAMETERS = [
    ({"l[5]": 0.0}, "l[5] = 0 m must be positive"),
    ({"beta": 0.1}, "not unconditionally stable"),
    ({"gamma": 0.4}, "not unconditionally stable"),
    ({"k[4]": 0.0}, "k[4] = 0 N.m/rad must be positive"),
    ({"line_mass": -1.0}, "line_mass = -1 is outside its declared range"),
    ({"validity_limit": 0.0}, "validity_limit = 0 deg must be positive"),
    ({"validity_limit": -2.0}, "validity_limit = -2 deg must be positive"),
    # Table 4 as printed (N.m/rad): gravity makes the pose unstable
    (PAPER_K_STARTS,
     "the boom cannot hold the pose pose[2..7] = [50.0000, -30.0000, -30.0000, -10.0000, -25.0000, -35.0000] deg"),
    ({"h_internal": 0.0}, "h_internal = 0 s must be positive"),
    ({"corr_time": -1.0}, "corr_time = -1 s must be positive"),
]


@pytest.mark.parametrize("values,message", BAD_PARAMETERS)
def test_bad_parameters_fail_initialisation_with_a_message(boom, values, message):
    assert_initialisation_fails(boom, values, message)


def test_conditionally_stable_newmark_needs_the_flag(boom):
    inst = Instance(boom)
    try:
        inst.initialize({"beta": 1.0 / 6.0, "allow_conditional_stability": True})
        inst.slave.doStep(0.0, 0.01)
    finally:
        inst.close()


REFUSED_SETS = [
    ("corr_cross", 2.0, "corr_cross = 2 is outside its declared range"),
    ("F_mid[3]", float("nan"), "F_mid[3] = NaN is not finite"),
    ("F_rad[4]", float("inf"), "F_rad[4] = inf is not finite"),
    ("theta_mid[3]", 1.0, "variable theta_mid[3] (causality Output"),
]


@pytest.mark.parametrize("name,value,message", REFUSED_SETS)
def test_refused_set_names_variable_and_value(boom, name, value, message):
    inst = Instance(boom)
    try:
        with pytest.raises(Exception):
            inst.slave.setReal([inst.vr[name]], [value])
        assert any(message in m for m in inst.errors()), inst.messages
    finally:
        inst.close()


def test_calls_out_of_order_and_bad_steps(boom):
    inst = Instance(boom)
    try:
        with pytest.raises(Exception):
            inst.slave.doStep(0.0, 0.1)
        assert any("fmi2DoStep: not allowed in state Instantiated" in m for m in inst.errors())
        with pytest.raises(Exception):
            inst.slave.setReal([9999], [1.0])
        assert any("unknown Real value reference 9999" in m for m in inst.errors())
        with pytest.raises(Exception):
            inst.slave.setInteger([inst.vr["mass_model"]], [3])
        assert any("mass_model = 3 is outside its declared range" in m for m in inst.errors())
        inst.initialize()
        with pytest.raises(Exception):
            inst.set("m[2]", 10.0)
        assert any("variable m[2]" in m and "cannot be set in state StepComplete" in m
                   for m in inst.errors())
        with pytest.raises(Exception):
            inst.slave.doStep(0.0, -0.1)
        assert any("communicationStepSize -0.1 must be positive" in m for m in inst.errors())
        with pytest.raises(Exception):
            inst.slave.doStep(1.0, 0.1)
        assert any("currentCommunicationPoint 1 does not match" in m for m in inst.errors())
        inst.slave.doStep(0.0, 0.1)  # still usable after refused calls
        inst.set("F_rad[5]", -3.0)
        with pytest.raises(Exception):
            inst.slave.doStep(0.1, 0.1)
        assert any("F_rad[5] = -3 N must not be negative" in m for m in inst.errors())
    finally:
        inst.close()


def test_non_unit_direction_is_refused(boom):
    inst = Instance(boom)
    try:
        inst.initialize()
        inst.set("dir_x[6]", 0.5)
        with pytest.raises(Exception):
            inst.slave.doStep(0.0, 0.1)
        assert any("dir_x[6] = 0.5, dir_z[6] = 1 is not a unit direction" in m for m in inst.errors())
    finally:
        inst.close()


def test_bounds_disabled_gives_nan_bounds_and_same_midpoint(boom):
    sv = force_start_values()
    on = simulate_fmu(boom, fmi_type="CoSimulation", stop_time=5.0, output_interval=0.05,
                      start_values=sv, output=["theta_mid[4]", "theta_upper[4]"])
    off = simulate_fmu(boom, fmi_type="CoSimulation", stop_time=5.0, output_interval=0.05,
                       start_values={**sv, "bounds_enabled": False},
                       output=["theta_mid[4]", "theta_upper[4]"])
    assert np.array_equal(on["theta_mid[4]"], off["theta_mid[4]"])
    assert np.all(np.isnan(off["theta_upper[4]"][1:]))
