//! The Boom's response to one load held over one communication step: the impulse response
//! of its held-input map, from which the response to any load history with fixed
//! directions is a sum (the Boom is linear about the pose).
//!
//! With the forces' directions fixed at the pose (the linear model, as in
//! [`crate::steady`]), the Boom's state after a communication step Δ is
//! z_{n+1} = A z_n + L G u_n: A the lifted Newmark map of the m sub-steps, G the force map,
//! u_n the six force magnitudes held over [t_n, t_n + Δ) (N). A load u_n = x_n · shape (a
//! scalar history x times a fixed shape over the six bends) gives every output
//! y_n = Σ_{m < n} h(n − m) x_m with h(j) = cᵀ A^{j−1} L G shape: [`held_response`].
//! Rods 2..7 in rad, the tip's vertical displacement in m (positive up).
//!
//! The start of a run is the one exception: the FMU starts at rest with the acceleration
//! of its first inputs, M⁻¹ G u_0, so a load at t_0 itself is not a sum of `h` (every
//! caller here has u_0 = 0: a pump's changeover never falls on the first instant).

use crate::params::BoomParams;
use crate::steady::StrokeMap;
use crate::{Mat, Vector, BENDS, DOF};

/// The outputs of the shipped boom: its six rotations and the tip.
const OUTPUTS: usize = DOF + 1;
use nalgebra::{Complex, DMatrix, DVector};

/// Largest Schur iterations for the held-input map's eigenvalues.
const SCHUR_ITERATIONS: usize = 10_000;

/// The first lag of the modal form: from h(2) on every response is a sum of the map's
/// nonzero modes (the state after one step still carries the held load's acceleration).
pub const MODAL_FROM: usize = 2;

/// The held responses in modal form: h_o(j) = Re Σ_r β_{o,r} z_r^j for j ≥
/// [`MODAL_FROM`], z_r the nonzero eigenvalues of the held-input map A (one of each complex
/// pair; a real eigenvalue is a mode of its own). The coefficients are fitted to the direct
/// responses and checked against them ([`ModalResponse::fit`]).
/// `O` outputs: the N rotations and the tip (the shipped boom's seven by default).
#[derive(Debug, Clone, PartialEq)]
pub struct ModalResponse<const O: usize = OUTPUTS> {
    /// The modes' eigenvalues z_r (per communication step), |z_r| < 1 for a damped boom.
    pub z: Vec<Complex<f64>>,
    /// β_{o,r}: per mode, per output (rods 2..7, tip).
    pub beta: Vec<[Complex<f64>; O]>,
    /// The largest |modal − direct| over the checked lags, relative to each output's
    /// largest |h| there (the largest over the outputs).
    pub fit_error: f64,
    /// The lags checked: MODAL_FROM..=checked.
    pub checked: usize,
}

/// An eigenvalue of `a` near `z0` to rounding: two-sided Rayleigh quotient iteration (the
/// Schur estimate alone is good to about 1e-13, which 10⁵ steps of the map raise to 1e-8).
fn refine_eigenvalue<const Z: usize>(a: &Mat<Z, Z>, z0: Complex<f64>) -> Complex<f64> {
    type C<const Z: usize> = nalgebra::SMatrix<Complex<f64>, Z, Z>;
    type V<const Z: usize> = nalgebra::SVector<Complex<f64>, Z>;
    // the LU solves on run-time sized copies (nalgebra's needs the typenum of a fixed size;
    // the same bits), the products on the fixed sizes
    let dynamic = |m: &C<Z>| nalgebra::DMatrix::from_column_slice(Z, Z, m.as_slice());
    let solve = |m: &C<Z>, x: &V<Z>| {
        dynamic(m)
            .lu()
            .solve(&nalgebra::DVector::from_column_slice(x.as_slice()))
            .map(|y| V::<Z>::from_column_slice(y.as_slice()))
    };
    let ac: C<Z> = a.map(|x| Complex::new(x, 0.0));
    let mut z = z0;
    let mut v = V::<Z>::from_fn(|i, _| Complex::new(1.0 + 0.1 * i as f64, 0.3));
    let mut u = v;
    for _ in 0..4 {
        // shifted a little off z so that the solve stays regular
        let shift = z + Complex::new(1e-12, 1e-12) * z.norm().max(1e-300);
        let m = ac - C::<Z>::identity() * shift;
        let (Some(v1), Some(u1)) = (solve(&m, &v), solve(&m.adjoint(), &u)) else {
            return z;
        };
        v = v1 / Complex::new(v1.norm(), 0.0);
        u = u1 / Complex::new(u1.norm(), 0.0);
        let denominator = u.dotc(&v);
        if denominator.norm() == 0.0 {
            return z;
        }
        let next = u.dotc(&(ac * v)) / denominator;
        if !(next.re.is_finite() && next.im.is_finite()) {
            return z;
        }
        z = next;
    }
    z
}

impl ModalResponse<OUTPUTS> {
    /// [`ModalResponse::fit_of`] of the shipped boom's six sections.
    pub fn fit(
        params: &BoomParams,
        step: f64,
        directions: &[[f64; 2]; BENDS],
        direct: &[[f64; OUTPUTS]],
    ) -> Result<ModalResponse, String> {
        ModalResponse::fit_of::<DOF, { 3 * DOF }>(params, step, directions, direct)
    }
}

impl<const O: usize> ModalResponse<O> {
    /// The modal form of the map of `params` (a boom of `N` sections, `Z` = 3 N, `O` =
    /// N + 1 outputs) at `step` and `directions`, fitted (least squares over the first
    /// lags) to `direct` = [`held_response_of`] of the same map and checked against all of
    /// it; an error if the map's eigenvalues cannot be computed.
    ///
    /// The map's modes, their coefficients fitted, the fit checked.
    pub fn fit_of<const N: usize, const Z: usize>(
        params: &BoomParams,
        step: f64,
        directions: &[[f64; 2]; N],
        direct: &[[f64; O]],
    ) -> Result<ModalResponse<O>, String> {
        const { assert!(O == N + 1, "the outputs are the N rotations and the tip") };
        let map = StrokeMap::<N, Z>::held(params, step, directions)?;
        let a: Mat<Z, Z> = map.matrix();
        let z = modal_eigenvalues(&a)?;
        let beta = fit_coefficients(&z, direct)?;
        let mut modal = ModalResponse {
            z,
            beta,
            fit_error: 0.0,
            checked: direct.len(),
        };
        modal.fit_error = fit_error(&modal, direct);
        Ok(modal)
    }

    /// μ_{o,r}(j) = β_{o,r} z_r^j for every mode: h_o(j) = Σ_r Re μ_{o,r}(j).
    pub fn coefficients(&self, o: usize, j: usize) -> impl Iterator<Item = Complex<f64>> + '_ {
        self.beta
            .iter()
            .zip(&self.z)
            .map(move |(b, z)| b[o] * z.powi(j as i32))
    }

    /// h_o(j) from the modal form (j ≥ [`MODAL_FROM`]).
    pub fn value(&self, o: usize, j: usize) -> f64 {
        self.coefficients(o, j).map(|m| m.re).sum()
    }
}

/// The modes of the held-input map `a`: its eigenvalues (one of each conjugate pair, the
/// upper one), refined, largest first; real ones exactly real.
fn modal_eigenvalues<const Z: usize>(a: &Mat<Z, Z>) -> Result<Vec<Complex<f64>>, String> {
    // on the run-time sized copy (the same bits: `structure::dynamic`)
    let eig =
        nalgebra::Schur::try_new(crate::structure::dynamic(a), f64::EPSILON, SCHUR_ITERATIONS)
            .ok_or("the held-input map's eigenvalues did not converge")?
            .complex_eigenvalues();
    let scale = eig.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let mut z: Vec<Complex<f64>> = eig
        .iter()
        .filter(|z| z.norm() > 1e-9 * scale && z.im >= -1e-14 * scale)
        .filter(|z| z.im > 1e-14 * scale || z.im.abs() <= 1e-14 * scale)
        .map(|z| {
            if z.im.abs() <= 1e-14 * scale {
                Complex::new(z.re, 0.0)
            } else {
                *z
            }
        })
        .collect();
    for zr in &mut z {
        *zr = refine_eigenvalue(a, *zr);
        if zr.im.abs() <= 1e-14 * scale {
            zr.im = 0.0;
        }
    }
    z.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
    Ok(z)
}

/// The modes' coefficients β fitted by least squares to the lags of `direct` from
/// MODAL_FROM on (at most 4000); an error with too few lags.
fn fit_coefficients<const O: usize>(
    z: &[Complex<f64>],
    direct: &[[f64; O]],
) -> Result<Vec<[Complex<f64>; O]>, String> {
    // unknowns: (Re β, Im β) per complex mode, Re β per real mode
    let columns: Vec<(usize, bool)> = z
        .iter()
        .enumerate()
        .flat_map(|(r, zr)| {
            if zr.im == 0.0 {
                vec![(r, false)]
            } else {
                vec![(r, false), (r, true)]
            }
        })
        .collect();
    let fit_rows = direct.len().saturating_sub(MODAL_FROM - 1).min(4000);
    if fit_rows < 2 * columns.len() {
        return Err(format!(
            "{} lags are too few to fit {} modal coefficients",
            direct.len(),
            columns.len()
        ));
    }
    let basis = |j: usize, (r, imaginary): (usize, bool)| {
        let p = z[r].powi(j as i32);
        if imaginary {
            -p.im
        } else {
            p.re
        }
    };
    let design = DMatrix::from_fn(fit_rows, columns.len(), |row, c| {
        basis(row + MODAL_FROM, columns[c])
    });
    let svd = design.svd(true, true);
    let mut beta = vec![[Complex::new(0.0, 0.0); O]; z.len()];
    for o in 0..O {
        let rhs = DVector::from_fn(fit_rows, |row, _| direct[row + MODAL_FROM - 1][o]);
        let x = svd.solve(&rhs, 1e-15).map_err(|e| e.to_string())?;
        for (c, &(r, imaginary)) in columns.iter().enumerate() {
            if imaginary {
                beta[r][o].im = x[c];
            } else {
                beta[r][o].re = x[c];
            }
        }
    }
    Ok(beta)
}

/// The modal form's largest error against all of `direct`, relative to each output's
/// largest value.
fn fit_error<const O: usize>(modal: &ModalResponse<O>, direct: &[[f64; O]]) -> f64 {
    let mut largest = [0.0_f64; O];
    let mut worst = [0.0_f64; O];
    let mut mu: Vec<[Complex<f64>; O]> = modal
        .beta
        .iter()
        .zip(&modal.z)
        .map(|(b, zr)| b.map(|x| x * zr.powi(MODAL_FROM as i32)))
        .collect();
    for j in MODAL_FROM..=direct.len() {
        for o in 0..O {
            let v: f64 = mu.iter().map(|m| m[o].re).sum();
            let d = direct[j - 1][o];
            largest[o] = largest[o].max(d.abs());
            worst[o] = worst[o].max((v - d).abs());
        }
        for (m, zr) in mu.iter_mut().zip(&modal.z) {
            for x in m.iter_mut() {
                *x *= zr;
            }
        }
    }
    (0..O)
        .map(|o| worst[o] / largest[o].max(f64::MIN_POSITIVE))
        .fold(0.0, f64::max)
}

/// The outputs — rods 2..7 (rad), then the tip's vertical displacement (m) — at
/// t_m + (j + 1) Δ, j = 0..count, after the force magnitudes `shape` (N) held over one
/// communication step [t_m, t_m + Δ) along `directions` (unit (x, z) per bend), the Boom at
/// rest before t_m. Element j is h(j + 1) of the module documentation. The shipped boom's
/// six sections ([`held_response_of`] for any number).
pub fn held_response(
    params: &BoomParams,
    step: f64,
    directions: &[[f64; 2]; BENDS],
    shape: &[f64],
    count: usize,
) -> Result<Vec<[f64; OUTPUTS]>, String> {
    held_response_of::<DOF, { 3 * DOF }, OUTPUTS>(params, step, directions, shape, count)
}

/// [`held_response`] of a boom of `N` sections (`Z` = 3 N, `O` = N + 1 outputs).
pub fn held_response_of<const N: usize, const Z: usize, const O: usize>(
    params: &BoomParams,
    step: f64,
    directions: &[[f64; 2]; N],
    shape: &[f64],
    count: usize,
) -> Result<Vec<[f64; O]>, String> {
    const { assert!(O == N + 1, "the outputs are the N rotations and the tip") };
    let shape: [f64; N] = shape.try_into().map_err(|_| {
        format!(
            "a load shape of {} bends on a boom of {N} sections",
            shape.len()
        )
    })?;
    let map = StrokeMap::<N, Z>::held(params, step, directions)?;
    let mut z = map.mid_step(&Vector::<Z>::zeros(), &shape);
    let mut out = Vec::with_capacity(count);
    for _ in 0..count {
        let d = Vector::<N>::from_fn(|i, _| z[i]);
        out.push(std::array::from_fn(|o| map.outputs[o].dot(&d)));
        z = map.free_step(&z);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::{BendInputs, BoomSimulation};

    fn directions() -> [[f64; 2]; BENDS] {
        std::array::from_fn(|b| {
            let psi = (50.0 - 25.0 * b as f64).to_radians();
            [psi.cos(), psi.sin()]
        })
    }

    /// The modal form reproduces the direct responses far beyond the lags it was fitted on
    /// (the default boom: six damped modes, 1e-11 of each output's largest response).
    #[test]
    fn the_modal_form_is_the_direct_response() {
        let p = BoomParams::defaults();
        let shape = [11.85, 9.25, 9.0, 11.635, 7.31, 4.25];
        let direct = held_response(&p, 0.01, &directions(), &shape, 60_000).unwrap();
        let modal = ModalResponse::fit(&p, 0.01, &directions(), &direct[..6000]).unwrap();
        assert_eq!(modal.z.len(), DOF, "{:?}", modal.z);
        assert!(modal.fit_error < 1e-11, "{}", modal.fit_error);
        for o in 0..=DOF {
            let largest = direct.iter().map(|h| h[o].abs()).fold(0.0, f64::max);
            for j in (MODAL_FROM..=60_000).step_by(7) {
                let e = (modal.value(o, j) - direct[j - 1][o]).abs();
                assert!(
                    e <= 1e-10 * largest,
                    "output {o}, lag {j}: {e:e} of {largest:e}"
                );
            }
        }
    }

    /// The Boom run the FMU does, driven by a load history x_n · shape (x_0 = 0), equals
    /// the sum Σ h(n − m) x_m at every communication point, for every output.
    #[test]
    fn the_sum_of_held_responses_is_the_boom_run() {
        let p = BoomParams::defaults();
        let step = 0.01;
        let shape = [1200.0, -300.0, 800.0, 450.0, -90.0, 600.0];
        let n = 900;
        let x: Vec<f64> = (0..n)
            .map(|k| {
                if k == 0 {
                    0.0
                } else {
                    (k as f64 * 0.037).sin() + if k % 97 == 5 { 3.0 } else { 0.0 }
                }
            })
            .collect();
        let h = held_response(&p, step, &directions(), &shape, n).unwrap();
        let mut sim = BoomSimulation::new(BoomParams {
            bounds_enabled: false,
            ..p
        })
        .unwrap();
        let mut largest = [0.0_f64; DOF + 1];
        let mut worst = [0.0_f64; DOF + 1];
        for k in 0..n {
            let inputs = BendInputs {
                mid: shape.map(|s| s * x[k]),
                directions: directions(),
                ..BendInputs::zero()
            };
            sim.step(k as f64 * step, step, &inputs).unwrap();
            let o = sim.outputs();
            let fmu: [f64; DOF + 1] = std::array::from_fn(|i| {
                if i < DOF {
                    o.theta_mid[i + 1].to_radians()
                } else {
                    o.tip_mid
                }
            });
            // the output at t_{k+1}: Σ_{m ≤ k} h(k + 1 − m) x_m
            for i in 0..=DOF {
                let sum: f64 = (0..=k).map(|m| h[k - m][i] * x[m]).sum();
                largest[i] = largest[i].max(sum.abs());
                worst[i] = worst[i].max((sum - fmu[i]).abs());
            }
        }
        for i in 0..=DOF {
            assert!(largest[i] > 1e-4, "output {i}: {}", largest[i]);
            assert!(
                worst[i] <= 1e-11 * largest[i],
                "output {i}: {} of {}",
                worst[i],
                largest[i]
            );
        }
    }

    /// For a boom of `N` sections (`Z` = 3 N, `O` = N + 1): the sum of held responses is
    /// the Boom's run, and the modal form fitted to them reproduces them.
    fn held_responses_of<const N: usize, const Z: usize, const O: usize>() {
        let p = BoomParams {
            bounds_enabled: false,
            ..crate::test_booms::sections(N)
        };
        let (step, n) = (0.01, 700);
        let six = [1200.0, -300.0, 800.0, 450.0, -90.0, 600.0];
        let shape: [f64; N] = std::array::from_fn(|b| six[b % 6]);
        let dirs: [[f64; 2]; N] = std::array::from_fn(|b| directions()[b % 6]);
        let x: Vec<f64> = (0..n)
            .map(|k| {
                if k == 0 {
                    0.0
                } else {
                    (k as f64 * 0.037).sin()
                }
            })
            .collect();
        let h = held_response_of::<N, Z, O>(&p, step, &dirs, &shape, n).unwrap();
        let mut sim = BoomSimulation::<N>::of_sections(p.clone()).unwrap();
        let (mut largest, mut worst) = ([0.0_f64; O], [0.0_f64; O]);
        for k in 0..n {
            let inputs = BendInputs::<N> {
                mid: shape.map(|s| s * x[k]),
                directions: dirs,
                ..BendInputs::zero()
            };
            sim.step(k as f64 * step, step, &inputs).unwrap();
            let o = sim.outputs();
            for i in 0..O {
                let run = if i < N {
                    o.theta_mid[i + 1].to_radians()
                } else {
                    o.tip_mid
                };
                let sum: f64 = (0..=k).map(|m| h[k - m][i] * x[m]).sum();
                largest[i] = largest[i].max(sum.abs());
                worst[i] = worst[i].max((sum - run).abs());
            }
        }
        for i in 0..O {
            assert!(
                largest[i] > 1e-5 && worst[i] <= 1e-11 * largest[i],
                "{N}: output {i}: {} of {}",
                worst[i],
                largest[i]
            );
        }
        let modal = ModalResponse::<O>::fit_of::<N, Z>(&p, step, &dirs, &h[..600]).unwrap();
        assert_eq!(modal.z.len(), N, "{N}: {:?}", modal.z);
        assert!(modal.fit_error < 1e-9, "{N}: {}", modal.fit_error);
    }

    #[test]
    fn held_responses_of_three_to_seven_sections() {
        held_responses_of::<3, 9, 4>();
        held_responses_of::<4, 12, 5>();
        held_responses_of::<5, 15, 6>();
        held_responses_of::<6, 18, 7>();
        held_responses_of::<7, 21, 8>();
    }
}
