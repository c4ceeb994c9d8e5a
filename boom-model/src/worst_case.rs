//! The admissible force history that attains a bound (`../shared/design/bounds.md` §3):
//! for an output y_k = gᵀ θ_k at communication point k, the unit-process history
//! u* = P s / sqrt(sᵀ P s), s the sensitivity of y_k to every u_{n,b}, drives the Boom to
//! exactly y_mid,k + half-width at step k, and its norm u*ᵀ P⁻¹ u* is 1. This is what shows
//! that the bound is not conservative.
//!
//! The sensitivity is that of the Boom's own discrete map (the held inputs of
//! co-simulation, `bounds.md` §4.1): over communication step n the state z = (d, v, a)
//! moves by the lifted Newmark map z_{n+1} = Φ_n z_n + W_n u_n, Φ_n = A^m, W_n = L_m G_n D_n
//! ([`crate::bounds::Lift`]), from z_0 = (0, 0, M⁻¹ G_0 D_0 u_0) (deviation part; the
//! midpoint is added by the run). One backward (adjoint) pass λ_n = Φ_nᵀ λ_{n+1},
//! s_n = W_nᵀ λ_{n+1} gives every s_n in O(k); P s is two exponential filters over the
//! grid (P = ρ_t ⊗ R_c, ρ_t(t, t') = exp(−|t − t'|/ℓ)), O(N).
//!
//! For the independent coupling (one ellipsoid per channel) the worst case is
//! u*_b = P_t s_b / sqrt(s_bᵀ P_t s_b) in every channel and the bound the sum over channels.

use crate::bounds::{uniform_correlation, Lift};
use crate::kinematics::Chain;
use crate::newmark::Newmark;
use crate::params::{BoomParams, Coupling};
use crate::simulation::substeps;
use crate::structure::Structure;
use crate::{Mat, Vector, DOF};

/// The inputs the Boom held over each communication step: at `times[n]` the radius and
/// directions of its `N` forces (the shipped boom's six by default), held until
/// `times[n+1]`.
#[derive(Debug, Clone, PartialEq)]
pub struct HeldHistory<const N: usize = DOF> {
    /// Communication points (s), increasing.
    pub times: Vec<f64>,
    /// Force radii (N) per communication point.
    pub radius: Vec<[f64; N]>,
    /// Unit force directions (x, z) per communication point.
    pub directions: Vec<[[f64; 2]; N]>,
}

/// A bounded output of the Boom.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// θ_{i+2}, the rotation of section i + 2 (index i in 0..N).
    Rotation(usize),
    /// The tip's vertical displacement (linearised kinematics).
    Tip,
}

/// The worst case of one output at one communication point.
#[derive(Debug, Clone, PartialEq)]
pub struct WorstCase<const N: usize = DOF> {
    /// The communication point k.
    pub step: usize,
    /// u*_{n,b} for every communication point n of the history.
    pub u: Vec<[f64; N]>,
    /// The half-width of the output at k (rad or m): sqrt(sᵀ P s) (joint coupling).
    pub half_width: f64,
}

/// (P_t x)_n = Σ_m exp(−|t_n − t_m|/ℓ) x_m for one channel: a forward and a backward
/// exponential filter.
fn time_correlate(times: &[f64], x: &[f64], corr_time: f64) -> Vec<f64> {
    let n = x.len();
    let decay: Vec<f64> = (1..n)
        .map(|i| (-(times[i] - times[i - 1]) / corr_time).exp())
        .collect();
    let mut forward = vec![0.0; n];
    let mut backward = vec![0.0; n];
    for i in 0..n {
        forward[i] = x[i]
            + if i > 0 {
                decay[i - 1] * forward[i - 1]
            } else {
                0.0
            };
    }
    for i in (0..n).rev() {
        backward[i] = x[i]
            + if i + 1 < n {
                decay[i] * backward[i + 1]
            } else {
                0.0
            };
    }
    (0..n).map(|i| forward[i] + backward[i] - x[i]).collect()
}

/// The sensitivity s_{n,b} = ∂(gᵀ θ_k)/∂u_{n,b} of the Boom of `params` over `history`, for
/// every n (zero for n ≥ k: the output at k has not seen those inputs yet).
pub fn sensitivity<const N: usize>(
    params: &BoomParams,
    history: &HeldHistory<N>,
    g: &Vector<N>,
    k: usize,
) -> Result<Vec<[f64; N]>, String> {
    let n_points = history.times.len();
    if history.radius.len() != n_points || history.directions.len() != n_points {
        return Err(
            "radius, directions and times must have one row per communication point".into(),
        );
    }
    if !(k >= 1 && k < n_points) {
        return Err(format!(
            "communication point {k} is not after the start of a history of {n_points} points"
        ));
    }
    if params.sections() != N {
        return Err(format!(
            "a boom of {} sections and a history of {N} forces",
            params.sections()
        ));
    }
    let chain = Chain::<N>::of_sections(&params.length, &params.pose);
    let s = Structure::new(params, &chain)?;
    let minv = s.mass.try_inverse().ok_or("mass matrix is singular")?;
    // G_n D_n: generalised force per unit u at communication point n
    let gd = |n: usize| {
        chain.force_map(&history.directions[n])
            * Mat::<N, N>::from_diagonal(&Vector::from(history.radius[n]))
    };
    let mut lifts: Vec<((u64, usize), Lift<N>)> = Vec::new();
    let mut out = vec![[0.0; N]; n_points];
    let mut lambda = [*g, Vector::<N>::zeros(), Vector::<N>::zeros()];
    for n in (0..k).rev() {
        let step = history.times[n + 1] - history.times[n];
        if !(step > 0.0) {
            return Err(format!(
                "communication points must increase: {} s after {} s",
                history.times[n + 1],
                history.times[n]
            ));
        }
        let m = substeps(step, params.h_internal)?;
        let h = step / m as f64;
        let key = (h.to_bits(), m);
        let lift = match lifts.iter().position(|(k, _)| *k == key) {
            Some(i) => &lifts[i].1,
            None => {
                let nm = Newmark::new(
                    &s.mass,
                    &s.damping,
                    &s.stiffness,
                    h,
                    params.beta,
                    params.gamma,
                )?;
                lifts.push((key, Lift::new(&nm, m)));
                &lifts.last().expect("pushed").1
            }
        };
        let w = gd(n);
        let mut through = Vector::<N>::zeros();
        for a in 0..3 {
            through += lift.lm[a].transpose() * lambda[a];
        }
        let sn = w.transpose() * through;
        let next: [Vector<N>; 3] = std::array::from_fn(|c| {
            (0..3)
                .map(|a| lift.am_t[a][c] * lambda[a])
                .fold(Vector::<N>::zeros(), |acc, x| acc + x)
        });
        lambda = next;
        for b in 0..N {
            out[n][b] += sn[b];
        }
    }
    // u_0 also sets the initial acceleration a_0 = M⁻¹ G_0 (Fm + D_0 u_0)
    let s0 = (minv * gd(0)).transpose() * lambda[2];
    for b in 0..N {
        out[0][b] += s0[b];
    }
    Ok(out)
}

/// The worst case of `quantity` at communication point `k` for the Boom of `params` over
/// `history` (for the independent coupling, `half_width` is the sum over the channels).
pub fn worst_case<const N: usize>(
    params: &BoomParams,
    history: &HeldHistory<N>,
    quantity: Quantity,
    k: usize,
) -> Result<WorstCase<N>, String> {
    if params.sections() != N {
        return Err(format!(
            "a boom of {} sections and a history of {N} forces",
            params.sections()
        ));
    }
    let chain = Chain::<N>::of_sections(&params.length, &params.pose);
    let g = match quantity {
        Quantity::Rotation(i) if i < N => Vector::<N>::from_fn(|j, _| (j == i) as u8 as f64),
        Quantity::Rotation(i) => return Err(format!("no rotation {i} (0..{N})")),
        Quantity::Tip => chain.tip_vertical_gradient(),
    };
    let s = sensitivity(params, history, &g, k)?;
    let n = s.len();
    let t = &history.times;
    // P_t per channel, then R_c across channels (joint) — or per channel alone
    let pt: Vec<Vec<f64>> = (0..N)
        .map(|b| {
            let x: Vec<f64> = s.iter().map(|r| r[b]).collect();
            time_correlate(t, &x, params.corr_time)
        })
        .collect();
    let mut u = vec![[0.0; N]; n];
    let half_width = match params.coupling {
        Coupling::Joint => {
            let r = uniform_correlation::<N>(params.corr_cross);
            let mut quad = 0.0;
            for i in 0..n {
                let ps = r * Vector::<N>::from_fn(|b, _| pt[b][i]);
                for b in 0..N {
                    u[i][b] = ps[b];
                    quad += s[i][b] * ps[b];
                }
            }
            let hw = quad.max(0.0).sqrt();
            for row in &mut u {
                for x in row.iter_mut() {
                    *x = if hw > 0.0 { *x / hw } else { 0.0 };
                }
            }
            hw
        }
        Coupling::Independent => {
            let mut total = 0.0;
            for b in 0..N {
                let quad: f64 = (0..n).map(|i| s[i][b] * pt[b][i]).sum();
                let hw = quad.max(0.0).sqrt();
                total += hw;
                for i in 0..n {
                    u[i][b] = if hw > 0.0 { pt[b][i] / hw } else { 0.0 };
                }
            }
            total
        }
    };
    Ok(WorstCase {
        step: k,
        u,
        half_width,
    })
}

/// uᵀ P⁻¹ u of a unit-process history on the grid `times` (bounds.md §5: P⁻¹ is
/// tridiagonal in time for the exponential kernel): u_0ᵀ R⁻¹ u_0 + Σ_n e_nᵀ R⁻¹ e_n/(1 − a_n²),
/// e_n = u_n − a_n u_{n−1}, a_n = exp(−(t_n − t_{n−1})/ℓ). Joint coupling: R = R_c; for the
/// independent coupling the largest of the per-channel norms (each must be ≤ 1).
///
/// A singular R_c (corr_cross = 1: the channels one process, or −1/(N − 1)) makes the
/// ellipsoid flat: R⁻¹ is then the pseudo-inverse, and a history with a part outside R_c's
/// range (channels that should move together but do not) has an infinite norm.
pub fn process_norm<const N: usize>(
    times: &[f64],
    u: &[[f64; N]],
    corr_time: f64,
    corr_cross: f64,
    coupling: Coupling,
) -> f64 {
    let channels: Vec<Vec<usize>> = match coupling {
        Coupling::Joint => vec![(0..N).collect()],
        Coupling::Independent => (0..N).map(|b| vec![b]).collect(),
    };
    let (rinv, null) = match coupling {
        Coupling::Joint => pseudo_inverse(&uniform_correlation::<N>(corr_cross)),
        Coupling::Independent => (Mat::<N, N>::identity(), Mat::zeros()),
    };
    let quad = |e: &[f64; N], set: &[usize]| -> f64 {
        let v = Vector::<N>::from(*e);
        let outside = (null * v).norm();
        if outside > 1e-9 * v.norm().max(1e-300) {
            return f64::INFINITY;
        }
        let mut q = 0.0;
        for &i in set {
            for &j in set {
                q += e[i] * rinv[(i, j)] * e[j];
            }
        }
        q
    };
    channels
        .iter()
        .map(|set| {
            let mut q = quad(&u[0], set);
            for n in 1..u.len() {
                let a = (-(times[n] - times[n - 1]) / corr_time).exp();
                let e: [f64; N] = std::array::from_fn(|b| u[n][b] - a * u[n - 1][b]);
                q += quad(&e, set) / (1.0 - a * a);
            }
            q
        })
        .fold(0.0, f64::max)
}

/// The pseudo-inverse of a symmetric positive semi-definite matrix and the projector onto
/// its null space (eigenvalues below 1e-12 of the largest count as zero).
fn pseudo_inverse<const N: usize>(r: &Mat<N, N>) -> (Mat<N, N>, Mat<N, N>) {
    // on the run-time sized copy (the same bits: `structure::dynamic`)
    let e = nalgebra::SymmetricEigen::new(crate::structure::dynamic(r));
    let largest = e.eigenvalues.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let (mut inverse, mut null) = (Mat::<N, N>::zeros(), Mat::<N, N>::zeros());
    for (k, lambda) in e.eigenvalues.iter().enumerate() {
        let v = Vector::<N>::from_column_slice(e.eigenvectors.column(k).as_slice());
        if *lambda > 1e-12 * largest {
            inverse += v * v.transpose() / *lambda;
        } else {
            null += v * v.transpose();
        }
    }
    (inverse, null)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::{BendInputs, BoomSimulation};
    use crate::BENDS;

    /// A run with time-varying radius and directions, a midpoint force and a communication
    /// step that changes once (two lifted maps).
    fn case<const N: usize>() -> (BoomParams, HeldHistory<N>, Vec<[f64; N]>) {
        let p = BoomParams {
            corr_cross: 0.3,
            corr_time: 0.7,
            ..crate::test_booms::sections(N)
        };
        let mut times = vec![0.0];
        for n in 1..400 {
            let dt = if n < 200 { 0.01 } else { 0.02 };
            times.push(times[n - 1] + dt);
        }
        let radius = times
            .iter()
            .map(|t| std::array::from_fn(|b| 800.0 + 300.0 * (t + b as f64).sin()))
            .collect();
        let directions = times
            .iter()
            .map(|t| {
                std::array::from_fn(|b| {
                    let a = 0.3 * t + b as f64;
                    [a.cos(), a.sin()]
                })
            })
            .collect();
        let mid = times
            .iter()
            .map(|t| std::array::from_fn(|b| 500.0 * (2.0 * t + b as f64).cos()))
            .collect();
        (
            p,
            HeldHistory {
                times,
                radius,
                directions,
            },
            mid,
        )
    }

    /// Runs the Boom over the history with the sample force Fm + D u; returns the outputs
    /// at every communication point.
    fn run<const N: usize>(
        p: &BoomParams,
        h: &HeldHistory<N>,
        mid: &[[f64; N]],
        u: &[[f64; N]],
    ) -> Vec<crate::simulation::BoomOutputs> {
        let mut sim = BoomSimulation::<N>::of_sections(p.clone()).unwrap();
        let mut out = vec![sim.outputs()];
        for n in 0..h.times.len() - 1 {
            let inputs = BendInputs {
                mid: mid[n],
                radius: h.radius[n],
                sample: std::array::from_fn(|b| mid[n][b] + h.radius[n][b] * u[n][b]),
                directions: h.directions[n],
            };
            sim.step(h.times[n], h.times[n + 1] - h.times[n], &inputs)
                .unwrap();
            out.push(sim.outputs());
        }
        out
    }

    /// For a boom of `N` sections.
    fn attains<const N: usize>() {
        // corr_cross = 1: the channels one process (a singular R_c, the flat ellipsoid)
        for (coupling, rho) in [
            (Coupling::Joint, 0.3),
            (Coupling::Independent, 0.3),
            (Coupling::Joint, 1.0),
        ] {
            let (mut p, h, mid) = case::<N>();
            p.coupling = coupling;
            p.corr_cross = rho;
            for (quantity, k) in [
                (Quantity::Tip, 150),
                (Quantity::Rotation(2), 390),
                (Quantity::Rotation(N - 1), 230),
            ] {
                let wc = worst_case(&p, &h, quantity, k).unwrap();
                let out = run(&p, &h, &mid, &wc.u);
                let (sample, mid_k, upper) = match quantity {
                    Quantity::Tip => (out[k].tip_sample, out[k].tip_mid, out[k].tip_upper),
                    Quantity::Rotation(i) => (
                        out[k].theta_sample[i + 1].to_radians(),
                        out[k].theta_mid[i + 1].to_radians(),
                        out[k].theta_upper[i + 1].to_radians(),
                    ),
                };
                let hw = upper - mid_k;
                assert!(
                    (wc.half_width - hw).abs() < 1e-9 * hw,
                    "{N}, {coupling:?} {quantity:?}: {} vs {hw}",
                    wc.half_width
                );
                assert!(
                    (sample - upper).abs() < 1e-9 * hw,
                    "{N}, {coupling:?} {quantity:?}: response {sample} vs bound {upper}"
                );
                let norm = process_norm(&h.times, &wc.u, p.corr_time, p.corr_cross, coupling);
                assert!((norm - 1.0).abs() < 1e-9, "{N}, {coupling:?}: norm {norm}");
            }
        }
    }

    #[test]
    fn worst_case_attains_the_bound_of_the_run_and_has_norm_one() {
        // the shipped six sections and booms of 3 to 7
        crate::test_booms::for_three_to_seven!(attains);
    }

    /// With a singular R_c a history whose channels do not move together lies outside the
    /// flat ellipsoid; one that does has the norm of its common process.
    #[test]
    fn the_norm_of_a_flat_ellipsoid_uses_its_range_only() {
        let times = [0.0, 0.1, 0.2];
        let together = [[0.5; BENDS], [0.4; BENDS], [-0.2; BENDS]];
        let one = process_norm(&times, &together, 1.0, 1.0, Coupling::Joint);
        let single: Vec<[f64; BENDS]> = together.to_vec();
        let a: f64 = (-0.1f64).exp();
        let want = 0.25
            + (0.4 - a * 0.5).powi(2) / (1.0 - a * a)
            + (-0.2 - a * 0.4).powi(2) / (1.0 - a * a);
        assert!((one - want).abs() < 1e-12, "{one} vs {want}");
        let mut apart = single.clone();
        apart[1][3] = 0.41;
        assert_eq!(
            process_norm(&times, &apart, 1.0, 1.0, Coupling::Joint),
            f64::INFINITY
        );
    }

    #[test]
    fn time_correlation_is_the_exponential_kernel() {
        let times = [0.0, 0.1, 0.35, 0.4, 1.0];
        let x = [1.0, -2.0, 0.5, 3.0, -1.0];
        let y = time_correlate(&times, &x, 0.3);
        for i in 0..5 {
            let want: f64 = (0..5)
                .map(|j| (-(times[i] - times[j]).abs() / 0.3).exp() * x[j])
                .sum();
            assert!((y[i] - want).abs() < 1e-12);
        }
    }
}
