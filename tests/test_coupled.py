"""Both FMUs coupled both ways in fmpy (a plain Jacobi loop): every admissible sample the
PipelineForce FMU produces stays inside the bounds the Boom FMU computes."""
import numpy as np
import pytest

from conftest import PAPER_K, Instance, fmu_path

BENDS = range(2, 8)
PAPER_C = [0.0, 0.88e5, 3e4, 2e4, 2.9e4, 3e3, 1.5e3]


def coupled_run(seed, stop=8.0, h=0.02, corr_time=1.5, corr_cross=0.4):
    boom, pf = Instance(fmu_path("Boom"), "boom"), Instance(fmu_path("PipelineForce"), "pf")
    try:
        shared = {"corr_time": corr_time, "corr_cross": corr_cross}
        # a stiffer boom (k read in kN·m/rad) keeps the kN-scale pumping forces in the
        # small-angle range; the method does not depend on it
        stiff = {f"k[{i}]": 1000 * PAPER_K[i - 1] for i in range(1, 8)}
        stiff.update({f"c[{i}]": 30 * PAPER_C[i - 1] for i in range(1, 8)})
        pf.initialize({**shared, "sample_seed": seed}, )
        boom.initialize({**shared, **stiff})
        names = [f"{w}[{j}]" for w in ("F_mid", "F_rad", "dir_x", "dir_z", "F_sample") for j in BENDS]
        angles = [f"section_angle[{i}]" for i in range(1, 8)]
        watch = [f"theta_{w}[{i}]" for w in ("lower", "sample", "upper") for i in BENDS]
        watch += ["tip_lower", "tip_sample", "tip_upper"]
        rows, norms = [], []
        t = 0.0
        while t < stop - 1e-9:
            forces = pf.get(names)
            section = boom.get(angles)
            for n, v in zip(names, forces):
                boom.set(n, v)
            for n, v in zip(angles, section):
                pf.set(n, v)
            boom.slave.doStep(t, h)
            pf.slave.doStep(t, h)
            t += h
            rows.append(boom.get(watch))
            norms.append(pf.get(["sample_norm"])[0])
        return np.array(rows), np.array(norms)
    finally:
        boom.close()
        pf.close()


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_admissible_samples_stay_inside_the_bounds(seed):
    rows, norms = coupled_run(seed)
    assert np.all(norms <= 1.0 + 1e-9)
    n = len(BENDS) + 1
    lo, sample, hi = rows[:, :n - 1], rows[:, n - 1:2 * (n - 1)], rows[:, 2 * (n - 1):3 * (n - 1)]
    lo = np.column_stack([lo, rows[:, -3]])
    sample = np.column_stack([sample, rows[:, -2]])
    hi = np.column_stack([hi, rows[:, -1]])
    half = 0.5 * (hi - lo)
    tol = 1e-9 * np.max(half)
    assert np.all(sample >= lo - tol) and np.all(sample <= hi + tol)
    # the sample moves a visible fraction of the way to the bound
    mid = 0.5 * (hi + lo)
    coverage = np.max(np.abs(sample - mid)[10:] / half[10:])
    assert coverage > 0.05, coverage
