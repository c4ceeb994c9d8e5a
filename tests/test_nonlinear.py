"""The nonlinear reference chain (`boomsim nonlinear`, boom-model's Rust code) against an
independent implementation: the same planar chain written here from its Lagrangian and
integrated with scipy's solve_ivp (DOP853, tight tolerances).

The chain: sections 2..N+1 as uniform rods (mass m_i + line_mass · l_i, length l_i) at absolute
elevations φ_i = φ⁰_i + θ_i; joint springs k and dampers c between neighbouring sections (the
turret is fixed), preloaded so that the pose is the equilibrium under gravity; force j at the
pin of joint j (the far end of section j−1), magnitude from the table held over each row,
direction the axis of section j at the pose (PipelineForce's default section model),
turning with section j. Energies instead of the Rust code's matrices: T = ½ Σ m_r |ċ_r|² +
½ Σ I_r φ̇_r², V = g Σ m_r z_r + ½ Δθᵀ K Δθ − θᵀ τ⁰.
The shipped boom, and trucks of 3, 4, 5 and 7 sections packaged from boom files
(tests/test_section_counts.py's), each by its own packaged system and FMU start values.
"""
import math
import os
import pathlib

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from conftest import ROOT, boomsim, chain_matrix, fmu_path, read_csv, start_values
G = 9.80665


def boom_parameters(fmu):
    """(l, m with the line's concrete, k[1..N+1], c[1..N+1], φ⁰) of the Boom FMU `fmu`'s
    start values, for as many sections as it has."""
    sv = start_values(fmu)
    r = lambda n: float(sv[n])
    J = range(2, 2 + sum(1 for name in sv if name.startswith("m[")) - 1)
    l = np.array([r(f"l[{i}]") for i in J])
    m = np.array([r(f"m[{i}]") for i in J]) + r("line_mass") * l
    k = [r(f"k[{i}]") for i in range(1, J.stop)]
    c = [r(f"c[{i}]") for i in range(1, J.stop)]
    phi0 = np.cumsum([math.radians(r(f"pose[{i}]")) for i in J])
    return l, m, k, c, phi0


class Chain:
    def __init__(self, fmu):
        self.l, self.m, k, c, self.phi0 = boom_parameters(fmu)
        self.n = n = len(self.l)
        self.K, self.C = chain_matrix(k), chain_matrix(c)
        self.I = self.m * self.l ** 2 / 12
        # the centre of rod r moves with a[r][j] l_j e⊥(φ_j): a = 1 below r, ½ at r
        self.a = np.array([[1.0 if j < r else 0.5 if j == r else 0.0 for j in range(n)] for r in range(n)])
        # the preload holds the weight at the pose: −∂V_g/∂φ at φ⁰
        self.tau0 = self.gravity_gradient(self.phi0)
        # PipelineForce's section model: force j along section j's axis at the pose
        self.d0 = np.array([[math.cos(p), math.sin(p)] for p in self.phi0])

    def gravity_gradient(self, phi):
        # ∂/∂φ_j of g Σ_r m_r z_r, z_r = Σ_j a_rj l_j sin φ_j
        return G * np.array([sum(self.m[r] * self.a[r, j] for r in range(self.n)) * self.l[j] * math.cos(phi[j])
                             for j in range(self.n)])

    def rhs(self, t, y, f):
        n = self.n
        theta, omega = y[:n], y[n:]
        phi = self.phi0 + theta
        e_perp = np.stack([-np.sin(phi), np.cos(phi)], axis=1)  # (n, 2)
        # M(φ) and the velocity-squared terms from T = ½ Σ_r m_r |Σ_j a_rj l_j φ̇_j e⊥_j|²
        Jc = [self.a[r][:, None] * self.l[:, None] * e_perp for r in range(n)]  # ∂c_r/∂φ (n,2)
        M = sum(self.m[r] * Jc[r] @ Jc[r].T for r in range(n)) + np.diag(self.I)
        # d/dt(∂c_r/∂φ_j) = −a_rj l_j φ̇_j e(φ_j): the centripetal part of c̈_r
        e = np.stack([np.cos(phi), np.sin(phi)], axis=1)
        quad = np.zeros(n)
        for r in range(n):
            cdd = -(self.a[r] * self.l * omega ** 2) @ e  # Σ_j a_rj l_j φ̇_j² (−e_j)
            quad += self.m[r] * Jc[r] @ cdd
        rhs = self.tau0 - self.gravity_gradient(phi) - self.K @ theta - self.C @ omega - quad
        for b in range(n):
            # force b at the pin of joint b+2: the far end of sections with index < b;
            # its direction turns with section b+2 (index b)
            s, co = math.sin(theta[b]), math.cos(theta[b])
            dx, dz = self.d0[b]
            fx, fz = f[b] * (co * dx - s * dz), f[b] * (s * dx + co * dz)
            for kk in range(b):
                rhs[kk] += self.l[kk] * (-fx * math.sin(phi[kk]) + fz * math.cos(phi[kk]))
        return np.concatenate([omega, np.linalg.solve(M, rhs)])

    def tip(self, theta):
        return float(np.sum(self.l * (np.sin(self.phi0 + theta) - np.sin(self.phi0))))


def force_table(path, bends=6, scale=1.0):
    """Held pulses of a few kN (times `scale`) on a 0.05 s grid over 4 s at `bends` bends:
    large enough that the response is not linear (rotations of a few degrees)."""
    rng = np.random.default_rng(7)
    times = np.round(np.arange(0.0, 4.0 + 1e-9, 0.05), 10)
    forces = np.zeros((len(times), bends))
    amplitude = np.array([1, 60, 60, 50, 40, 30, 30][:bends]) * 1e3 * scale
    for n, t in enumerate(times):
        on = (t % 1.3) < 0.4
        forces[n] = on * rng.uniform(-1, 1, bends) * amplitude
    with open(path, "w") as f:
        f.write("# test history\ntime," + ",".join(f"F{j}" for j in range(2, bends + 2)) + "\n")
        for t, row in zip(times, forces):
            f.write(f"{float(t)!r}," + ",".join(repr(float(x)) for x in row) + "\n")
    return times, forces


@pytest.mark.parametrize("sections", [6, 3, 4, 5, 7])
def test_nonlinear_chain_equals_an_independent_scipy_model(tmp, sections):
    table = os.path.join(tmp, "forces.csv")
    out = os.path.join(tmp, "nl.csv")
    if sections == 6:
        fmu, system = fmu_path("Boom"), []
    else:
        from test_section_counts import boom_file
        package = os.path.join(tmp, "package")
        p = boomsim("package", "--boom", boom_file(sections, pathlib.Path(tmp)), "--out", package)
        assert p.returncode == 0, p.stderr
        fmu = os.path.join(package, "fmu", "Boom.fmu")
        system = [os.path.join(package, "systems", "boom-pumping.ssp")]
    c = Chain(fmu)
    # the forces scaled with the square of the reach (a rotation goes as F l / k, k as the
    # cube) and inversely with the bends: rotations of a few degrees on every truck
    times, forces = force_table(table, sections, (np.sum(c.l) / 53.295) ** 2 * 6 / sections)
    p = boomsim("nonlinear", *system, "--force-table", table, "--max-step", "2.5e-4", "--out", out)
    assert p.returncode == 0, p.stderr
    data = read_csv(out)
    rods = range(2, sections + 2)
    rust = np.radians(np.stack([data[f"theta_nonlinear[{i}]"] for i in rods], axis=1))
    rust_lin = np.radians(np.stack([data[f"theta_linear[{i}]"] for i in rods], axis=1))
    y = np.zeros(2 * sections)
    ref = [y[:sections].copy()]
    for n in range(len(times) - 1):
        sol = solve_ivp(c.rhs, (times[n], times[n + 1]), y, method="DOP853", rtol=1e-11, atol=1e-13,
                        args=(forces[n],))
        y = sol.y[:, -1]
        ref.append(y[:sections].copy())
    ref = np.array(ref)
    scale = np.max(np.abs(ref))
    assert scale > math.radians(1.0), f"the test should reach large rotations, {math.degrees(scale)} deg"
    # measured: 5.7° largest rotation, Rust against scipy 9e-10 of it, linearisation 4 %
    assert np.max(np.abs(rust - ref)) <= 1e-6 * scale, np.max(np.abs(rust - ref)) / scale
    tips = np.array([c.tip(th) for th in ref])
    assert np.max(np.abs(data["tip_nonlinear"] - tips)) <= 1e-6 * np.max(np.abs(tips))
    # at these amplitudes the linearisation is visibly different, but close
    nonlinearity = np.max(np.abs(rust_lin - ref)) / scale
    print(f"{sections} sections: largest rotation {math.degrees(scale):.2f} deg, Rust against scipy "
          f"{np.max(np.abs(rust - ref)) / scale:.1e} of it, linearisation {nonlinearity:.3f}")
    assert 1e-4 < nonlinearity < 0.2, nonlinearity
