"""The Boom FMU's defaults in fmpy, as a user would check them: a short force pulse, then the
free vibration's frequency and decay against the FMU's own calculated parameters; the
validity guard; the first version's reading refused with gravity stiffness on."""
import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from scipy.optimize import least_squares
from scipy.signal import butter, filtfilt

from conftest import PAPER_K_STARTS, Instance, assert_initialisation_fails, fmu_path


@pytest.fixture(scope="module")
def boom():
    return fmu_path("Boom")


def pulse(times, values, name="F_mid[5]"):
    signal = np.array(list(zip(times, values)), dtype=[("time", np.float64), (name, np.float64)])
    return signal


def free_decay(boom, start_values, window, joint=5, cutoff=0.6):
    """A 20 kN pulse up at the pin of `joint` for 0.2 s, then free vibration for 200 s; the
    first mode read off the tip's motion (zero-phase low-pass at `cutoff` Hz, between the
    first and the second mode, one damped sinusoid fitted over `window`): (measured
    frequency, measured damping ratio, relative rms of the fit, the FMU's calculated
    parameters)."""
    dt = 0.02
    res = simulate_fmu(boom, fmi_type="CoSimulation", stop_time=200.0, output_interval=dt,
                       start_values=start_values,
                       input=pulse([0.0, 0.2, 0.2, 200.0], [2e4, 2e4, 0.0, 0.0], f"F_mid[{joint}]"),
                       output=["tip_mid", "mode_frequency[1]", "mode_damping[1]", "mode_frequency[2]",
                               "damping_alpha_used"])
    t, y = res["time"], res["tip_mid"]
    b, a = butter(4, cutoff / (0.5 / dt))
    yf = filtfilt(b, a, y)
    inside = (t > window[0]) & (t < window[1])
    tw, yw = t[inside], yf[inside]
    # start values from zero crossings and the envelope
    crossings = tw[1:][np.sign(yw[1:]) != np.sign(yw[:-1])]
    wd0 = math.pi / np.mean(np.diff(crossings))

    def residual(p):
        amp, sigma, wd, phase = p
        return amp * np.exp(-sigma * (tw - tw[0])) * np.cos(wd * (tw - tw[0]) + phase) - yw

    fit = least_squares(residual, [np.max(np.abs(yw)), 0.005, wd0, 0.0], x_scale="jac")
    amp, sigma, wd, _ = fit.x
    omega = math.hypot(wd, sigma)
    calculated = {n: res[n][0] for n in ["mode_frequency[1]", "mode_damping[1]", "mode_frequency[2]",
                                         "damping_alpha_used"]}
    return omega / (2 * math.pi), sigma / omega, np.sqrt(np.mean(fit.fun ** 2)) / abs(amp), calculated


def test_free_vibration_after_a_pulse_gives_the_first_mode(boom):
    f_measured, zeta_measured, rms, c = free_decay(boom, {}, (20.0, 180.0))
    f1, z1 = c["mode_frequency[1]"], c["mode_damping[1]"]
    # the FMU's own figures are credible: first mode 0.2–0.35 Hz, 0.2–3 % damping
    assert 0.2 < f1 < 0.35 and 0.002 < z1 < 0.03, (f1, z1)
    assert c["mode_frequency[2]"] > 2.5 * f1
    assert c["damping_alpha_used"] == 0.0, "joint dampers by default"
    assert rms < 0.01, "one damped mode should describe it"
    assert 0.2 < f_measured < 0.35 and 0.002 < zeta_measured < 0.03, (f_measured, zeta_measured)
    assert abs(f_measured - f1) <= 0.02 * f1, (f_measured, f1)
    assert abs(zeta_measured - z1) <= 0.02 * z1, (zeta_measured, z1)


@pytest.mark.parametrize("target", [0.01, 0.02])
def test_mass_proportional_damping_gives_the_target_ratio_seen_from_outside(boom, target):
    """C = alpha M with alpha from a target first-mode damping ratio: the free decay fitted
    here from the FMU's output has that ratio to 2 %."""
    start = {"damping_model": 1, "damping_ratio_target": target}
    # fit while the first mode is well above the filter's noise: about 3 decay times
    horizon = min(180.0, 20.0 + 3.0 / (target * 2 * math.pi * 0.2475))
    f_measured, zeta_measured, rms, c = free_decay(boom, start, (20.0, horizon))
    assert rms < 0.01, rms
    assert abs(zeta_measured - target) <= 0.02 * target, (zeta_measured, target)
    assert abs(c["mode_damping[1]"] - target) < 1e-9, c
    # alpha = 2 zeta omega_1 (omega_1 undamped; |lambda| of a classically damped mode)
    assert abs(c["damping_alpha_used"] - 2 * target * 2 * math.pi * c["mode_frequency[1]"]) \
        < 1e-9 * c["damping_alpha_used"]
    assert abs(f_measured - c["mode_frequency[1]"]) <= 0.02 * c["mode_frequency[1]"]


BAD_DAMPING = [
    ({"damping_model": 1, "damping_alpha": -0.1}, "damping_alpha = -0.1 is outside its declared range"),
    ({"damping_model": 1, "damping_ratio_target": 1.0}, "damping_ratio_target = 1 must lie in [0, 1)"),
    ({"damping_model": 1, "damping_alpha": 0.5, "damping_ratio_target": 0.02}, "are both set: give one"),
    ({"damping_model": 1}, "is an undamped boom: give damping_alpha > 0"),
    ({"damping_ratio_target": 0.05}, "which damping_model = 0 (joint dampers c) does not use"),
]


@pytest.mark.parametrize("values,message", BAD_DAMPING)
def test_bad_damping_parameters_give_clean_errors(boom, values, message):
    assert_initialisation_fails(boom, values, message)


def test_validity_guard_warns_once_and_clears_valid(boom):
    inst = Instance(boom)
    try:
        inst.initialize({"F_mid[5]": 3e5, "validity_limit": 2.0})
        vr_valid = inst.vr["valid"]
        assert inst.slave.getBoolean([vr_valid]) == [True]
        t = 0.0
        for _ in range(300):
            inst.slave.doStep(t, 0.01)
            t += 0.01
        assert inst.slave.getBoolean([vr_valid]) == [False]
        warnings = [m for s, c, m in inst.messages if s == 1]
        assert len(warnings) == 1, inst.messages
        assert "outside its range" in warnings[0] and "validity_limit = ±2 deg" in warnings[0], warnings
        assert [c for s, c, m in inst.messages if s == 1] == ["logStatusWarning"]
    finally:
        inst.close()


def test_literal_reading_is_refused_with_gravity_stiffness_and_runs_without(boom):
    literal = {**PAPER_K_STARTS, "mass_model": 0, "line_mass": 0.0}
    inst = Instance(boom)
    try:
        with pytest.raises(Exception):
            inst.initialize(literal)
        assert any("the boom cannot hold the pose" in m and "softest mode" in m for m in inst.errors()), inst.messages
    finally:
        inst.close()
    res = simulate_fmu(boom, fmi_type="CoSimulation", stop_time=2.0, output_interval=0.01,
                       start_values={**literal, "gravity_stiffness": False},
                       output=["mode_frequency[1]", "stiffness_min_eigenvalue"])
    # paper-data.md: about 0.036 Hz for the literal reading with the paper's diagonal inertia
    assert abs(res["mode_frequency[1]"][0] - 0.036) < 0.002
    assert res["stiffness_min_eigenvalue"][0] > 0
