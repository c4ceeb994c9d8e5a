//! The nonlinear reference: the same planar chain of uniform rods with large rotations,
//! gravity, joint springs preloaded so that the working pose is the equilibrium, and bend
//! forces that turn with the sections — the model the linear Boom FMU is the linearisation
//! of. It says how far the linearisation is from the truth at the amplitudes the bounds
//! predict.
//!
//! Coordinates: φ_i = φ⁰_i + θ_i, the absolute elevations of sections 2..7 (rad), θ the
//! rotations of the linear model ([`crate::kinematics`]). Section i (uniform rod of mass
//! m_i, line mass included, length l_i, centroidal inertia I_i = m_i l_i²/12) has its centre
//! at c_i = Σ_{k<i} l_k e(φ_k) + ½ l_i e(φ_i), e(φ) = (cos φ, sin φ). Lagrange's equations:
//!
//! ```text
//! Σ_k M_jk(φ) θ''_k + Σ_k μ_jk l_j l_k sin(φ_j − φ_k) θ'_k² = Q_j − g μ'_j l_j cos φ_j
//!                                                             + τ⁰_j − (K θ)_j − (C θ')_j
//! M_jk(φ) = μ_jk l_j l_k cos(φ_j − φ_k) + δ_jk I_j,   μ_jk = Σ_r m_r a_rj a_rk,
//! a_rj = 1 (j < r), ½ (j = r), 0 (j > r),   μ'_j = ½ m_j + Σ_{r>j} m_r,
//! ```
//!
//! with K the joint-spring chain, C the linear model's damping (the damper chain, or α M(φ⁰)
//! with mass-proportional damping: a viscous law whose linearisation is the linear
//! model's), τ⁰_j = g μ'_j l_j cos φ⁰_j the spring
//! preload that holds the weight at the pose (so θ = 0 is an equilibrium), and the bend
//! force F_b = |F_b| d_b(φ) at the pin of joint b+2, whose direction turns with section b+2:
//! d_b(φ) = R(θ_{b+2}) d⁰_b. Its generalised force is Q_k = F_b · l_k e⊥(φ_k) for every
//! section k proximal to that pin, e⊥(φ) = (−sin φ, cos φ).
//!
//! Linearised about θ = 0 this is exactly the linear model with the consistent mass matrix
//! and the gravity stiffness K_g, with the directions held at d⁰ ([`Dynamics::Linearised`]
//! integrates that, with the same integrator, so that the difference of the two is the
//! nonlinearity alone). Integration: classical Runge–Kutta (order 4) with the force held
//! over each interval of the given time grid (as the FMU holds its inputs), each interval
//! split into equal sub-steps no longer than the given maximum.

use crate::kinematics::{Chain, GRAVITY};
use crate::params::{BoomParams, MassModel};
use crate::simulation::substeps;
use crate::structure::chain_matrix;
use crate::{Mat, Vector, DOF};
use nalgebra::{Cholesky, Const};

/// Which equations [`NonlinearChain::simulate`] integrates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dynamics {
    /// Large rotations, gravity, preloaded springs, forces that turn with the sections.
    Nonlinear,
    /// The linearisation about the pose: M(φ⁰) θ'' + C θ' + (K + K_g) θ = J(φ⁰)ᵀ F(d⁰).
    Linearised,
}

/// A bend-force history on a time grid: magnitude `magnitudes[n][b]` (N) acts over
/// [times[n], times[n+1]) at the pin of joint b+2 along `directions[b]` at the pose
/// (unit, x horizontal away from the truck, z up).
#[derive(Debug, Clone, PartialEq)]
pub struct ForceHistory<const N: usize = DOF> {
    /// Grid times (s), increasing.
    pub times: Vec<f64>,
    /// Magnitudes per grid time (N); the last one is not used.
    pub magnitudes: Vec<[f64; N]>,
    /// Unit directions at the pose.
    pub directions: [[f64; 2]; N],
}

/// The planar chain with its constants, ready to integrate.
#[derive(Debug, Clone)]
pub struct NonlinearChain<const N: usize = DOF> {
    /// The geometry at the pose: section lengths and elevations φ⁰.
    chain: Chain<N>,
    mu: Mat<N, N>,
    lever: [f64; N],
    inertia: [f64; N],
    stiffness: Mat<N, N>,
    damping: Mat<N, N>,
    preload: Vector<N>,
    linear: crate::structure::Structure<N>,
    /// Cholesky factor of the linear model's mass matrix (constant).
    linear_mass: Cholesky<f64, Const<N>>,
}

/// The state (θ, θ') of the chain.
type State<const N: usize> = (Vector<N>, Vector<N>);

impl NonlinearChain<DOF> {
    /// The shipped boom's chain of six sections ([`NonlinearChain::of_sections`]).
    pub fn new(p: &BoomParams) -> Result<NonlinearChain, String> {
        NonlinearChain::of_sections(p)
    }
}

impl<const N: usize> NonlinearChain<N> {
    /// The chain of `p`, a boom of `N` sections; it is the nonlinear model of the linear one
    /// only with the consistent mass matrix and the gravity stiffness, so other settings
    /// are refused.
    pub fn of_sections(p: &BoomParams) -> Result<NonlinearChain<N>, String> {
        if p.sections() != N {
            return Err(format!(
                "a boom of {} sections in a chain of {N}",
                p.sections()
            ));
        }
        if p.mass_model != MassModel::Consistent || !p.gravity_stiffness {
            return Err("the nonlinear chain is the model that the linear one with mass_model = 1 (consistent mass) and gravity_stiffness = true linearises; set both".into());
        }
        let chain = Chain::<N>::of_sections(&p.length, &p.pose);
        let linear = crate::structure::Structure::new(p, &chain)?;
        let m = p.section_masses::<N>();
        let a = |r: usize, j: usize| match j.cmp(&r) {
            std::cmp::Ordering::Less => 1.0,
            std::cmp::Ordering::Equal => 0.5,
            std::cmp::Ordering::Greater => 0.0,
        };
        let mu = Mat::<N, N>::from_fn(|j, k| (0..N).map(|r| m[r] * a(r, j) * a(r, k)).sum());
        let linear_mass = linear
            .mass
            .cholesky()
            .ok_or("the linear model's mass matrix is not positive definite")?;
        Ok(NonlinearChain {
            mu,
            lever: Chain::weight_levers(&m),
            inertia: std::array::from_fn(|i| m[i] * chain.length()[i].powi(2) / 12.0),
            stiffness: chain_matrix(&p.stiffness),
            // the linear model's C: joint dampers (the chain in c) or C = α M at the pose
            damping: linear.damping,
            // the spring preload holds the weight at the pose: τ⁰ = −τ_g
            preload: -chain.gravity_load(&m),
            linear,
            linear_mass,
            chain,
        })
    }

    /// θ'' of the linearised model at state (θ, θ') under the generalised force `load`
    /// (N·m, J(φ⁰)ᵀ F at the pose).
    fn linear_acceleration(&self, (theta, omega): &State<N>, load: &Vector<N>) -> Vector<N> {
        let rhs = load - self.linear.stiffness * theta - self.linear.damping * omega;
        self.linear_mass.solve(&rhs)
    }

    /// θ'' of the nonlinear chain at state (θ, θ') under the magnitudes `f` (N) along
    /// `dirs` (at the pose, turning with their sections).
    fn nonlinear_acceleration(
        &self,
        (theta, omega): &State<N>,
        f: &[f64; N],
        dirs: &[[f64; 2]; N],
    ) -> Vector<N> {
        let phi = Vector::<N>::from_fn(|i, _| self.chain.elevation()[i] + theta[i]);
        let l = self.chain.length();
        let mut mass = Mat::<N, N>::zeros();
        let mut rhs = self.preload - self.stiffness * theta - self.damping * omega;
        for j in 0..N {
            rhs[j] -= GRAVITY * self.lever[j] * l[j] * phi[j].cos();
            for k in 0..N {
                let (s, c) = (phi[j] - phi[k]).sin_cos();
                let m = self.mu[(j, k)] * l[j] * l[k];
                mass[(j, k)] = m * c;
                rhs[j] -= m * s * omega[k] * omega[k];
            }
            mass[(j, j)] += self.inertia[j];
        }
        for b in 0..N {
            // the pin of joint b+2 is the far end of sections 2..b+1 (indices < b);
            // the force turns with section b+2 (index b)
            let (s, c) = theta[b].sin_cos();
            let [dx, dz] = dirs[b];
            let (fx, fz) = (f[b] * (c * dx - s * dz), f[b] * (s * dx + c * dz));
            for k in 0..b {
                let (sk, ck) = phi[k].sin_cos();
                rhs[k] += l[k] * (-fx * sk + fz * ck);
            }
        }
        mass.cholesky()
            .expect("the chain's mass matrix is positive definite")
            .solve(&rhs)
    }

    /// θ (rad) at every grid time of `history`, from rest at the pose (θ = θ' = 0), with
    /// Runge–Kutta sub-steps no longer than `max_step` (s).
    pub fn simulate(
        &self,
        history: &ForceHistory<N>,
        dynamics: Dynamics,
        max_step: f64,
    ) -> Result<Vec<Vector<N>>, String> {
        if !(max_step > 0.0) {
            return Err(format!("max_step = {max_step} s must be positive"));
        }
        if history.magnitudes.len() != history.times.len() {
            return Err(format!(
                "{} force rows for {} grid times",
                history.magnitudes.len(),
                history.times.len()
            ));
        }
        // the linearised model's force map, at the pose for the whole run
        let force_map = self.chain.force_map(&history.directions);
        let mut state: State<N> = (Vector::zeros(), Vector::zeros());
        let mut out = Vec::with_capacity(history.times.len());
        out.push(state.0);
        for n in 1..history.times.len() {
            let dt = history.times[n] - history.times[n - 1];
            if !(dt > 0.0) {
                return Err(format!(
                    "grid times must increase: {} s after {} s",
                    history.times[n],
                    history.times[n - 1]
                ));
            }
            let steps = substeps(dt, max_step)?;
            let h = dt / steps as f64;
            let f = &history.magnitudes[n - 1];
            let load = force_map * Vector::from(*f);
            let deriv = |s: &State<N>| {
                let a = match dynamics {
                    Dynamics::Linearised => self.linear_acceleration(s, &load),
                    Dynamics::Nonlinear => self.nonlinear_acceleration(s, f, &history.directions),
                };
                (s.1, a)
            };
            for _ in 0..steps {
                let (d1, a1) = deriv(&state);
                let s2 = (state.0 + d1 * (h / 2.0), state.1 + a1 * (h / 2.0));
                let (d2, a2) = deriv(&s2);
                let s3 = (state.0 + d2 * (h / 2.0), state.1 + a2 * (h / 2.0));
                let (d3, a3) = deriv(&s3);
                let s4 = (state.0 + d3 * h, state.1 + a3 * h);
                let (d4, a4) = deriv(&s4);
                state = (
                    state.0 + (d1 + d2 * 2.0 + d3 * 2.0 + d4) * (h / 6.0),
                    state.1 + (a1 + a2 * 2.0 + a3 * 2.0 + a4) * (h / 6.0),
                );
            }
            out.push(state.0);
        }
        Ok(out)
    }

    /// Vertical displacement of the tip (m) at rotations θ: Σ l_i (sin φ_i − sin φ⁰_i)
    /// (exact); its linearisation is Σ l_i cos φ⁰_i θ_i.
    pub fn tip_vertical(&self, theta: &Vector<N>) -> f64 {
        (0..N)
            .map(|i| {
                let (l, pose) = (self.chain.length()[i], self.chain.elevation()[i]);
                l * ((pose + theta[i]).sin() - pose.sin())
            })
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{Alpha, DampingModel};
    use crate::simulation::{BendInputs, BoomSimulation};

    /// A pulse train at bends 3..7 along fixed directions on a 0.01 s grid over `stop` s.
    fn history(scale: f64, stop: f64) -> ForceHistory {
        let dt = 0.01;
        let n = (stop / dt).round() as usize;
        let times: Vec<f64> = (0..=n).map(|k| k as f64 * dt).collect();
        let magnitudes = times
            .iter()
            .map(|t| {
                let on = if (t % 2.2) < 0.25 { 1.0 } else { 0.0 };
                std::array::from_fn(|b| {
                    scale * on * 1000.0 * (1.0 + b as f64) * (0.3 * t + b as f64).sin()
                })
            })
            .collect();
        let dirs = [
            [0.0, 1.0],
            [0.6, 0.8],
            [-0.8, 0.6],
            [0.0, -1.0],
            [1.0, 0.0],
            [0.28, -0.96],
        ];
        ForceHistory {
            times,
            magnitudes,
            directions: dirs,
        }
    }

    fn max_abs(v: &[Vector<DOF>]) -> f64 {
        v.iter().map(|x| x.amax()).fold(0.0, f64::max)
    }

    #[test]
    fn the_pose_is_an_equilibrium() {
        let chain = NonlinearChain::new(&BoomParams::defaults()).unwrap();
        let h = history(0.0, 5.0);
        let theta = chain.simulate(&h, Dynamics::Nonlinear, 1e-3).unwrap();
        assert!(max_abs(&theta) < 1e-12, "{}", max_abs(&theta));
    }

    /// Largest |θ_Newmark − θ_RK4| over the run (rad) with Newmark sub-step `h`, and the
    /// largest |θ|.
    fn newmark_against_rk4(h_internal: f64, damping_model: DampingModel) -> (f64, f64) {
        let p = BoomParams {
            h_internal,
            bounds_enabled: false,
            damping_model,
            ..BoomParams::defaults()
        };
        let h = history(1.0, 6.0);
        let rk = NonlinearChain::new(&p)
            .unwrap()
            .simulate(&h, Dynamics::Linearised, 5e-4)
            .unwrap();
        let mut sim = BoomSimulation::new(p).unwrap();
        let mut worst: f64 = 0.0;
        for n in 1..h.times.len() {
            let inputs = BendInputs {
                mid: h.magnitudes[n - 1],
                directions: h.directions,
                ..BendInputs::zero()
            };
            sim.step(h.times[n - 1], h.times[n] - h.times[n - 1], &inputs)
                .unwrap();
            let nm = sim.outputs().theta_mid;
            for i in 0..DOF {
                worst = worst.max((nm[i + 1].to_radians() - rk[n][i]).abs());
            }
        }
        (worst, max_abs(&rk))
    }

    #[test]
    fn linearised_chain_equals_the_newmark_boom() {
        // the same held forces through the Boom's own Newmark run and through the linearised
        // equations with RK4 (independent integrations): they agree, and converge to each
        // other at first order in the Newmark step — a jump of a held input enters Newmark's
        // trapezoidal load as a ramp over one sub-step (a shift of half a sub-step)
        // (with either damping model: mass-proportional C = α M with ζ₁ = 2 % as well)
        let mass_proportional = DampingModel::MassProportional(Alpha::FirstModeRatio(0.02));
        for damping in [DampingModel::Joints, mass_proportional] {
            let (d1, scale) = newmark_against_rk4(2e-4, damping);
            let (d2, _) = newmark_against_rk4(1e-4, damping);
            assert!(scale > 1e-3, "the load should move the boom: {scale}");
            // measured: 1e-3 s → 4.0e-3, 2e-4 s → 7.3e-4, 1e-4 s → 3.6e-4 of the largest θ
            assert!(d1 < 1e-3 * scale, "{damping:?}: {d1:e} of {scale:e}");
            let order = (d1 / d2).log2();
            assert!(
                (0.8..1.3).contains(&order),
                "{damping:?}: observed order {order} ({d1:e} → {d2:e})"
            );
        }
    }

    #[test]
    fn nonlinear_difference_shrinks_quadratically_with_the_force() {
        let chain = NonlinearChain::new(&BoomParams::defaults()).unwrap();
        let diff = |scale: f64| {
            let h = history(scale, 8.0);
            let nl = chain.simulate(&h, Dynamics::Nonlinear, 2e-3).unwrap();
            let lin = chain.simulate(&h, Dynamics::Linearised, 2e-3).unwrap();
            let d: Vec<Vector<DOF>> = nl.iter().zip(&lin).map(|(a, b)| a - b).collect();
            (max_abs(&d), max_abs(&lin))
        };
        let (d1, a1) = diff(4.0);
        let (d2, a2) = diff(2.0);
        let (d3, a3) = diff(1.0);
        assert!((a1 / a2 - 2.0).abs() < 1e-9 && (a2 / a3 - 2.0).abs() < 1e-9);
        for (big, small) in [(d1, d2), (d2, d3)] {
            let ratio = big / small;
            assert!(
                (ratio - 4.0).abs() < 0.2,
                "difference ratio {ratio} (quadratic: 4)"
            );
        }
        assert!(
            d3 < 0.05 * a3,
            "small forces: nonlinear close to linear ({d3} vs {a3})"
        );
    }

    #[test]
    fn tip_is_exact_kinematics() {
        let chain = NonlinearChain::new(&BoomParams::defaults()).unwrap();
        let p = BoomParams::defaults();
        let lin = Chain::new(&p.length, &p.pose).tip_vertical_gradient();
        let theta = Vector::<DOF>::from_fn(|i, _| 1e-7 * (i as f64 + 1.0));
        assert!((chain.tip_vertical(&theta) - lin.dot(&theta)).abs() < 1e-10);
    }

    #[test]
    fn other_mass_models_are_refused() {
        let p = BoomParams {
            mass_model: MassModel::PaperDiagonal,
            ..BoomParams::defaults()
        };
        assert!(NonlinearChain::new(&p)
            .unwrap_err()
            .contains("mass_model = 1"));
    }

    /// For a boom of `N` sections: its pose is an equilibrium of the nonlinear chain, and
    /// the chain's difference from its linearisation shrinks quadratically with the force.
    fn chain_of<const N: usize>() {
        let chain = NonlinearChain::<N>::of_sections(&crate::test_booms::sections(N)).unwrap();
        let six = history(1.0, 6.0);
        let at = |scale: f64| ForceHistory::<N> {
            times: six.times.clone(),
            magnitudes: six
                .magnitudes
                .iter()
                .map(|m| std::array::from_fn(|b| scale * m[b % 6]))
                .collect(),
            directions: std::array::from_fn(|b| six.directions[b % 6]),
        };
        let largest = |v: &[Vector<N>]| v.iter().map(|x| x.amax()).fold(0.0, f64::max);
        let rest = chain.simulate(&at(0.0), Dynamics::Nonlinear, 1e-3).unwrap();
        assert!(largest(&rest) < 1e-12, "{N}: {}", largest(&rest));
        let diff = |scale: f64| {
            let h = at(scale);
            let nl = chain.simulate(&h, Dynamics::Nonlinear, 2e-3).unwrap();
            let lin = chain.simulate(&h, Dynamics::Linearised, 2e-3).unwrap();
            let d: Vec<Vector<N>> = nl.iter().zip(&lin).map(|(a, b)| a - b).collect();
            (largest(&d), largest(&lin))
        };
        let ((d1, a1), (d2, a2)) = (diff(4.0), diff(2.0));
        assert!(a1 > 1e-4 && d1 < 0.05 * a1, "{N}: {d1:e} of {a1:e}");
        let order = (d1 / d2).log2();
        assert!(
            (1.7..2.3).contains(&order) && (a1 / a2 - 2.0).abs() < 1e-9,
            "{N}: order {order}"
        );
    }

    #[test]
    fn booms_of_three_to_seven_sections_hold_their_pose_and_linearise() {
        crate::test_booms::for_three_to_seven!(chain_of);
    }
}
