//! Steady pumping, computed directly: the periodic steady state of the bound recursion and
//! of the midpoint under a periodic held input (one pump stroke), and the largest bound
//! over one period of it.
//!
//! Pumping goes on for minutes, so the bound that matters is that of the periodic steady
//! state, not of a transient from rest. With the force directions fixed (the linear model
//! about the pose) and the radius and midpoint periodic with n communication steps of Δ,
//! the augmented state x_k = (z_k, u_{k−1}) (z = (d, v, a), `bounds.md` §4) moves by
//! x_{k+1} = Φ_k x_k + Γ_k ε_k, Φ_k = [[A, a W_k], [0, a I]], Γ_k = [[W_k], [I]],
//! Cov ε = (1 − a²) R_c, with the lifted Newmark map A = A^m, W_k = L_m G D_k and
//! a = exp(−Δ/ℓ). Over one stroke the second moment maps Σ ↦ 𝒜 Σ 𝒜ᵀ + Q (𝒜 = Π Φ_k); its
//! periodic fixed point solves the discrete Lyapunov equation Σ* = 𝒜 Σ* 𝒜ᵀ + Q, here by
//! the doubling iteration (Smith): X ← X + B X Bᵀ, B ← B², quadratic in the number of
//! strokes it covers. Runs of steps with the same radius share one Φ and are composed by
//! squaring. Every Φ and every composition keeps the block form [[A, X], [0, α I]], so a
//! composition is 18 × 18 products and one congruence of the second moment by the bound's
//! kernel ([`Covariance::transform`]), not 24 × 24 products. One stroke of the ordinary
//! recursion from Σ* gives the half-width at every phase; the midpoint's periodic state is
//! z* = (I − A^n)⁻¹ b (b one stroke from rest) and one stroke from it gives the midpoint at
//! every phase.
//!
//! The result is the same as a time-marched run long enough for the start-up to die out
//! (tested to 1e-6), at the cost of a few strokes.

use crate::bounds::{uniform_correlation, Covariance, KernelMatrix, Lift};
use crate::kinematics::Chain;
use crate::newmark::Newmark;
use crate::params::BoomParams;
use crate::simulation::{substeps, BendInputs};
use crate::structure::Structure;
use crate::{Mat, Vector, DOF};

/// Most doublings of the Lyapunov sum: a steady state that needs more than 2^40 strokes to
/// settle (a damping ratio of about 1e-12) is refused as undamped.
const MAX_DOUBLINGS: usize = 40;

/// One period of the inputs the Boom holds: at t_k = k Δ (k = 0..n−1) the midpoint and the
/// radius of the six forces (N), held until t_{k+1}; the directions are fixed.
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodicInputs<const N: usize = DOF> {
    /// Communication step Δ (s).
    pub step: f64,
    /// Midpoints per step of the period (N).
    pub mid: Vec<[f64; N]>,
    /// Radii per step of the period (N).
    pub radius: Vec<[f64; N]>,
    /// Unit directions (x, z) of the forces.
    pub directions: [[f64; 2]; N],
}

impl<const N: usize> PeriodicInputs<N> {
    /// The Boom's inputs at communication step `k` from the start, the period repeated
    /// (the midpoint sample: no sample force).
    pub fn at_step(&self, k: usize) -> BendInputs<N> {
        let phase = k % self.mid.len();
        BendInputs {
            mid: self.mid[phase],
            radius: self.radius[phase],
            sample: [0.0; N],
            directions: self.directions,
        }
    }
}

/// The steady pumping bounds: per output — rods 2..N+1 (index 0..N−1, rad) and the tip's
/// vertical displacement (index N, m) — over one period of the periodic steady state.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyState {
    /// Largest half-width.
    pub half_width: Vec<f64>,
    /// Largest |midpoint|.
    pub mid_amplitude: Vec<f64>,
    /// Largest |bound|, max(|mid − hw|, |mid + hw|).
    pub bound: Vec<f64>,
    /// (midpoint, half-width) of every output at the end of each step of the period
    /// (phase k: t = (k + 1) Δ into the stroke).
    pub phases: Vec<Vec<(f64, f64)>>,
}

impl SteadyState {
    /// The largest |rotation bound| of rods 2..N+1 (rad).
    pub fn max_rotation(&self) -> f64 {
        self.bound[..self.bound.len() - 1]
            .iter()
            .fold(0.0, |m, &b| m.max(b))
    }
}

/// The augmented state's map over one or more held steps, Σ ↦ Φ Σ Φᵀ + Q, in the block
/// form that every step's map has and every composition keeps: Φ = [[A, X], [0, α I]]
/// (A 3N × 3N, X 3N × C, α the process's decay over the steps) and Q held as moments
/// (its blocks P, S and R).
#[derive(Clone)]
struct Affine<const N: usize, const Z: usize> {
    phi: Phi<N, Z>,
    q: Covariance<N, N>,
}

/// Φ = [[A, X], [0, α I]] of an [`Affine`], A also in the bound kernel's storage.
#[derive(Clone)]
struct Phi<const N: usize, const Z: usize> {
    a: Box<Mat<Z, Z>>,
    kernel_a: KernelMatrix,
    x: Mat<Z, N>,
    alpha: f64,
}

impl<const N: usize, const Z: usize> Phi<N, Z> {
    /// Φ from its blocks A (3N × 3N), X (3N × C) and the decay α.
    fn new(a: Mat<Z, Z>, x: Mat<Z, N>, alpha: f64) -> Phi<N, Z> {
        Phi {
            kernel_a: KernelMatrix::new(3 * N, |i, j| a[(i, j)]),
            a: Box::new(a),
            x,
            alpha,
        }
    }

    /// Σ ↦ Φ Σ Φᵀ applied to the moments `sigma`.
    fn transform(&self, sigma: &mut Covariance<N, N>) {
        sigma.transform(&self.kernel_a, |i, k| self.x[(i, k)], self.alpha);
    }

    /// `self` then `next`: [[A₂A₁, A₂X₁ + α₁X₂], [0, α₁α₂ I]].
    fn then(&self, next: &Phi<N, Z>) -> Phi<N, Z> {
        Phi::new(
            *next.a * *self.a,
            *next.a * self.x + next.x * self.alpha,
            self.alpha * next.alpha,
        )
    }
}

impl<const N: usize, const Z: usize> Affine<N, Z> {
    /// `self` then `next`.
    fn then(&self, next: &Affine<N, Z>) -> Affine<N, Z> {
        let mut q = self.q.clone();
        next.phi.transform(&mut q);
        q.add(&next.q);
        Affine {
            phi: self.phi.then(&next.phi),
            q,
        }
    }

    /// The maps one after the other (None if there are none).
    fn compose(maps: impl IntoIterator<Item = Affine<N, Z>>) -> Option<Affine<N, Z>> {
        maps.into_iter().reduce(|done, next| done.then(&next))
    }

    /// `self` applied `count` ≥ 1 times (squaring).
    fn power(&self, mut count: usize) -> Affine<N, Z> {
        let mut factors = vec![];
        let mut base = self.clone();
        while count > 0 {
            if count & 1 == 1 {
                factors.push(base.clone());
            }
            count >>= 1;
            if count > 0 {
                base = base.then(&base);
            }
        }
        Affine::compose(factors).expect("count ≥ 1")
    }
}

/// The outputs: rods 2..7 then the tip's vertical displacement, as gradients on d.
fn output_gradients<const N: usize>(chain: &Chain<N>) -> Vec<Vector<N>> {
    (0..=N)
        .map(|o| {
            if o < N {
                Vector::<N>::from_fn(|j, _| (j == o) as u8 as f64)
            } else {
                chain.tip_vertical_gradient()
            }
        })
        .collect()
}

/// What a stroke of the Boom's held-input map needs: the lifted Newmark map over one
/// communication step, the force map at the pose and the outputs.
pub(crate) struct StrokeMap<const N: usize = DOF, const Z: usize = 18> {
    /// The lifted map of one communication step (m sub-steps).
    lift: Lift<N>,
    /// A^m as one 18 × 18 matrix.
    big_a: Mat<Z, Z>,
    /// L_m G: the held force's effect on the three blocks of z.
    lg: [Mat<N, N>; 3],
    /// G: the force map at the pose.
    g: Mat<N, N>,
    /// Output gradients on d.
    pub(crate) outputs: Vec<Vector<N>>,
}

impl<const N: usize, const Z: usize> StrokeMap<N, Z> {
    fn new(params: &BoomParams, inputs: &PeriodicInputs<N>) -> Result<StrokeMap<N, Z>, String> {
        StrokeMap::<N, Z>::check(inputs)?;
        StrokeMap::held(params, inputs.step, &inputs.directions)
    }

    /// A period has as many radius rows as midpoint rows, at least one.
    fn check(inputs: &PeriodicInputs<N>) -> Result<(), String> {
        let n = inputs.mid.len();
        if n == 0 || inputs.radius.len() != n {
            return Err("a period needs as many radius rows as midpoint rows, at least one".into());
        }
        Ok(())
    }

    /// The held-input map of communication step `step` (s) with the forces along
    /// `directions` (unit (x, z) per bend) at the pose of `params`.
    pub(crate) fn held(
        params: &BoomParams,
        step: f64,
        directions: &[[f64; 2]; N],
    ) -> Result<StrokeMap<N, Z>, String> {
        const { assert!(Z == 3 * N, "the state z = (d, v, a) has 3 N entries") };
        if params.sections() != N {
            return Err(format!(
                "a boom of {} sections in a stroke map of {N}",
                params.sections()
            ));
        }
        if !(step > 0.0) {
            return Err(format!("step = {step} s must be positive"));
        }
        let chain = Chain::<N>::of_sections(&params.length, &params.pose);
        let s = Structure::new(params, &chain)?;
        let m = substeps(step, params.h_internal)?;
        let nm = Newmark::new(
            &s.mass,
            &s.damping,
            &s.stiffness,
            step / m as f64,
            params.beta,
            params.gamma,
        )?;
        let lift = Lift::new(&nm, m);
        let g = chain.force_map(directions);
        let big_a = Mat::<Z, Z>::from_fn(|i, j| lift.am[i / N][j / N][(i % N, j % N)]);
        let lg: [Mat<N, N>; 3] = std::array::from_fn(|b| lift.lm[b] * g);
        Ok(StrokeMap {
            lift,
            big_a,
            lg,
            g,
            outputs: output_gradients(&chain),
        })
    }

    /// z after one held step from z under the force magnitudes f.
    pub(crate) fn mid_step(&self, z: &Vector<Z>, f: &[f64; N]) -> Vector<Z> {
        let tau = Vector::<N>::from(*f);
        let blocks: [Vector<N>; 3] = std::array::from_fn(|b| self.lg[b] * tau);
        let load = Vector::<Z>::from_fn(|i, _| blocks[i / N][i % N]);
        self.big_a * z + load
    }

    /// The map A^m of one communication step as one matrix.
    pub(crate) fn matrix(&self) -> Mat<Z, Z> {
        self.big_a
    }

    /// z after one held step from z without a force.
    pub(crate) fn free_step(&self, z: &Vector<Z>) -> Vector<Z> {
        self.big_a * z
    }

    /// The midpoint's outputs at the end of every step of the period in its periodic
    /// state z* = (I − A^n)⁻¹ b (b one stroke from rest).
    fn midpoint(&self, mid: &[[f64; N]]) -> Result<Vec<Vec<f64>>, String> {
        let mut z = Vector::<Z>::zeros();
        for f in mid {
            z = self.mid_step(&z, f);
        }
        let mut an = Mat::<Z, Z>::identity();
        let (mut base, mut count) = (self.big_a, mid.len());
        while count > 0 {
            if count & 1 == 1 {
                an = base * an;
            }
            count >>= 1;
            base = base * base;
        }
        // LU on the run-time sized copy (the same bits: `structure::dynamic`)
        let solved = crate::structure::dynamic(&(Mat::<Z, Z>::identity() - an))
            .lu()
            .solve(&crate::structure::dynamic(&z))
            .ok_or("I − A^n is singular: the midpoint has no periodic state")?;
        let mut z = Vector::<Z>::from_column_slice(solved.as_slice());
        Ok(mid
            .iter()
            .map(|f| {
                z = self.mid_step(&z, f);
                let d = Vector::<N>::from_fn(|i, _| z[i]);
                self.outputs.iter().map(|g| g.dot(&d)).collect()
            })
            .collect())
    }
}

/// The periodic steady state of the Boom's midpoint alone under the held load `inputs.mid`
/// (the radius is not used): rods 2..7 (rad) and the tip's vertical displacement (m) at the
/// end of every step of the period. The response to a known periodic load. The shipped
/// boom's six sections; [`steady_midpoint_of`] for any number.
pub fn steady_midpoint(
    params: &BoomParams,
    inputs: &PeriodicInputs,
) -> Result<Vec<Vec<f64>>, String> {
    steady_midpoint_of::<DOF, 18>(params, inputs)
}

/// [`steady_midpoint`] of a boom of `N` sections (`Z` = 3 N, the state's size).
pub fn steady_midpoint_of<const N: usize, const Z: usize>(
    params: &BoomParams,
    inputs: &PeriodicInputs<N>,
) -> Result<Vec<Vec<f64>>, String> {
    StrokeMap::<N, Z>::new(params, inputs)?.midpoint(&inputs.mid)
}

/// The periodic steady state of the Boom of `params` under `inputs` (six sections;
/// [`steady_state_of`] for any number).
pub fn steady_state(params: &BoomParams, inputs: &PeriodicInputs) -> Result<SteadyState, String> {
    steady_state_of::<DOF, 18>(params, inputs)
}

/// [`steady_state`] of a boom of `N` sections (`Z` = 3 N).
pub fn steady_state_of<const N: usize, const Z: usize>(
    params: &BoomParams,
    inputs: &PeriodicInputs<N>,
) -> Result<SteadyState, String> {
    steady_on(&StrokeMap::<N, Z>::new(params, inputs)?, params, inputs)
}

/// The periodic steady states of the Boom of `params` under each of `periods`, which share
/// their step and directions (e.g. one load with and without an allowance): the held-step
/// map is built once. Each is [`steady_state`]'s to the bit (six sections).
pub fn steady_states(
    params: &BoomParams,
    periods: &[&PeriodicInputs],
) -> Result<Vec<SteadyState>, String> {
    steady_states_of::<DOF, 18>(params, periods)
}

/// [`steady_states`] of a boom of `N` sections (`Z` = 3 N).
pub fn steady_states_of<const N: usize, const Z: usize>(
    params: &BoomParams,
    periods: &[&PeriodicInputs<N>],
) -> Result<Vec<SteadyState>, String> {
    let Some(first) = periods.first() else {
        return Ok(vec![]);
    };
    for (k, p) in periods.iter().enumerate() {
        if p.step != first.step {
            return Err(format!(
                "period {k}'s step {} s is not period 0's {} s: they share no stroke map",
                p.step, first.step
            ));
        }
        if p.directions != first.directions {
            return Err(format!(
                "period {k}'s force directions are not period 0's: they share no stroke map"
            ));
        }
    }
    let map = StrokeMap::<N, Z>::new(params, first)?;
    periods
        .iter()
        .map(|inputs| {
            StrokeMap::<N, Z>::check(inputs)?;
            steady_on(&map, params, inputs)
        })
        .collect()
}

/// The periodic steady state under `inputs` with the held-step map `map` of their step and
/// directions: the stroke's map, its stationary covariance, the variance at every phase, the
/// half-widths and bounds with the midpoint.
fn steady_on<const N: usize, const Z: usize>(
    map: &StrokeMap<N, Z>,
    params: &BoomParams,
    inputs: &PeriodicInputs<N>,
) -> Result<SteadyState, String> {
    let n = inputs.mid.len();
    let r = uniform_correlation::<N>(params.corr_cross);
    let a = (-inputs.step / params.corr_time).exp();
    let stroke = stroke_map(map, &r, a, inputs);
    let stationary = stationary_covariance(stroke)?;
    let variance = phase_variances(map, &r, a, inputs, stationary);
    let mid = map.midpoint(&inputs.mid)?;
    let mut result = SteadyState {
        half_width: vec![0.0; N + 1],
        mid_amplitude: vec![0.0; N + 1],
        bound: vec![0.0; N + 1],
        phases: Vec::with_capacity(n),
    };
    for (k, y) in mid.iter().enumerate() {
        let phase: Vec<(f64, f64)> = (0..=N)
            .map(|o| (y[o], variance[k][o].max(0.0).sqrt()))
            .collect();
        for (o, (mid, hw)) in phase.iter().enumerate() {
            result.half_width[o] = result.half_width[o].max(*hw);
            result.mid_amplitude[o] = result.mid_amplitude[o].max(mid.abs());
            let bound = (mid - hw).abs().max((mid + hw).abs());
            result.bound[o] = result.bound[o].max(bound);
        }
        result.phases.push(phase);
    }
    Ok(result)
}

/// One held step's map at the bends' `radius`: Φ = [[A, a W], [0, a I]] and
/// Q = (1 − a²) Γ R Γᵀ with Γ = [[W], [I]], W = L_m G diag(radius) as one 18 × 6 matrix
/// (`r`: the loads' correlation, `a`: the process's decay over the step).
fn held_step<const N: usize, const Z: usize>(
    map: &StrokeMap<N, Z>,
    r: &Mat<N, N>,
    a: f64,
    radius: &[f64; N],
) -> Affine<N, Z> {
    let (big_a, lg, r) = (&map.big_a, &map.lg, *r);
    let d = Mat::<N, N>::from_diagonal(&Vector::from(*radius));
    let blocks: [Mat<N, N>; 3] = std::array::from_fn(|b| lg[b] * d);
    let w = Mat::<Z, N>::from_fn(|i, j| blocks[i / N][(i % N, j)]);
    let innovation = 1.0 - a * a;
    let wr = w * r * innovation;
    let wrw = wr * w.transpose();
    let block = |i: usize, j: usize| Mat::<N, N>::from_fn(|p, q| wrw[(i * N + p, j * N + q)]);
    let cross = |i: usize| Mat::<N, N>::from_fn(|p, q| wr[(i * N + p, q)]);
    Affine {
        phi: Phi::new(*big_a, w * a, a),
        q: Covariance::from_blocks(
            std::array::from_fn(|i| std::array::from_fn(|j| block(i, j))),
            std::array::from_fn(cross),
            r * innovation,
        ),
    }
}

/// The map of one stroke of `inputs`: runs of equal radius composed by squaring.
fn stroke_map<const N: usize, const Z: usize>(
    map: &StrokeMap<N, Z>,
    r: &Mat<N, N>,
    a: f64,
    inputs: &PeriodicInputs<N>,
) -> Affine<N, Z> {
    let n = inputs.mid.len();
    let mut runs = vec![];
    let mut k = 0;
    while k < n {
        let mut run = 1;
        while k + run < n && inputs.radius[k + run] == inputs.radius[k] {
            run += 1;
        }
        runs.push(held_step(map, r, a, &inputs.radius[k]).power(run));
        k += run;
    }
    Affine::compose(runs).expect("a period has at least one step")
}

/// The stationary covariance Σ* = Σ_j 𝒜^j Q 𝒜^jᵀ of the `stroke` map, by doubling; an error
/// if it does not contract.
fn stationary_covariance<const N: usize, const Z: usize>(
    stroke: Affine<N, Z>,
) -> Result<Covariance<N, N>, String> {
    let mut x = stroke.q;
    let mut b = stroke.phi;
    let mut converged = false;
    for doublings in 0..64 {
        let mut bx = x.clone();
        b.transform(&mut bx);
        x.add(&bx);
        if bx.norm() <= 1e-16 * x.norm() {
            // 2^40 strokes to settle is a damping ratio of about 1e-12: an undamped boom
            // whose rounding, not its damping, ends the sum
            converged = doublings <= MAX_DOUBLINGS;
            break;
        }
        b = b.then(&b);
        if !b.a.iter().chain(b.x.iter()).all(|v| v.is_finite()) {
            break;
        }
    }
    if !converged {
        return Err(format!(
            "the stroke map does not contract within 2^{MAX_DOUBLINGS} strokes: no periodic steady state (the boom is undamped or nearly so: every mode needs damping)"
        ));
    }
    Ok(x)
}

/// The variance of every output at every phase of the stroke: one stroke of the recursion
/// from the `stationary` covariance (its u-block is R_c).
fn phase_variances<const N: usize, const Z: usize>(
    map: &StrokeMap<N, Z>,
    r: &Mat<N, N>,
    a: f64,
    inputs: &PeriodicInputs<N>,
    stationary: Covariance<N, N>,
) -> Vec<Vec<f64>> {
    let (lift, r, n) = (&map.lift, *r, inputs.mid.len());
    // one stroke of the recursion from Σ* (its u-block is R_c): the half-width at every phase
    let (p_star, s_star) = stationary.to_blocks();
    let mut cov = Covariance::<N, N>::from_blocks(p_star, s_star, r);
    let mut variance = vec![vec![0.0; N + 1]; n];
    for (k, radius) in inputs.radius.iter().enumerate() {
        cov.advance_process(a);
        cov.lifted_step(lift, &Mat::from_fn(|i, b| map.g[(i, b)] * radius[b]));
        for (o, gr) in map.outputs.iter().enumerate() {
            variance[k][o] = cov.displacement_variance(gr);
        }
    }
    variance
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::BoomSimulation;

    /// A stroke-like period: a midpoint pulse and a radius that varies in part of it.
    fn period(n: usize) -> PeriodicInputs {
        let mid = (0..n)
            .map(|k| {
                let x = k as f64 / n as f64;
                std::array::from_fn(|b| {
                    if x > 0.8 {
                        3000.0 * ((x - 0.8) * 31.4).sin() * (1.0 + 0.1 * b as f64)
                    } else {
                        0.0
                    }
                })
            })
            .collect();
        let radius = (0..n)
            .map(|k| {
                let x = k as f64 / n as f64;
                std::array::from_fn(|b| {
                    if x > 0.85 && x < 0.95 {
                        1500.0 + 100.0 * b as f64
                    } else {
                        800.0
                    }
                })
            })
            .collect();
        let dirs = std::array::from_fn(|b| {
            let psi = (50.0 - 15.0 * b as f64).to_radians();
            [psi.cos(), psi.sin()]
        });
        PeriodicInputs {
            step: 0.02,
            mid,
            radius,
            directions: dirs,
        }
    }

    #[test]
    fn steady_state_is_the_limit_of_a_long_run_from_rest() {
        // the default, lightly damped boom (first mode 0.25 Hz, ζ = 0.37 %: the start-up
        // decays as exp(−0.0058 t)): 2730 periods (3000 s) reach the steady state to 3e-8
        let p = BoomParams::defaults();
        let inputs = period(55);
        let steady = steady_state(&p, &inputs).unwrap();
        let mut sim = BoomSimulation::new(p.clone()).unwrap();
        let n = inputs.mid.len();
        let mut last = SteadyState {
            half_width: vec![0.0; DOF + 1],
            mid_amplitude: vec![0.0; DOF + 1],
            bound: vec![0.0; DOF + 1],
            phases: vec![],
        };
        let periods = 2730;
        let midpoint = steady_midpoint(&p, &inputs).unwrap();
        for k in 0..periods * n {
            sim.step(k as f64 * inputs.step, inputs.step, &inputs.at_step(k))
                .unwrap();
            if k >= (periods - 1) * n {
                let o = sim.outputs();
                // phase by phase: the tip's midpoint and half-width, and the midpoint alone
                let phase = k % n;
                let (mid, hw) = steady.phases[phase][DOF];
                let scale = steady.bound[DOF];
                assert!((mid - o.tip_mid).abs() <= 1e-6 * scale, "phase {phase}");
                assert!(
                    (hw - (o.tip_upper - o.tip_mid)).abs() <= 1e-6 * scale,
                    "phase {phase}"
                );
                assert_eq!(midpoint[phase][DOF], mid);
                for i in 0..=DOF {
                    let (lo, mid, hi) = if i < DOF {
                        (
                            o.theta_lower[i + 1].to_radians(),
                            o.theta_mid[i + 1].to_radians(),
                            o.theta_upper[i + 1].to_radians(),
                        )
                    } else {
                        (o.tip_lower, o.tip_mid, o.tip_upper)
                    };
                    last.half_width[i] = last.half_width[i].max(hi - mid);
                    last.mid_amplitude[i] = last.mid_amplitude[i].max(mid.abs());
                    last.bound[i] = last.bound[i].max(lo.abs().max(hi.abs()));
                }
            }
        }
        for i in 0..=DOF {
            for (what, a, b) in [
                ("half-width", steady.half_width[i], last.half_width[i]),
                ("midpoint", steady.mid_amplitude[i], last.mid_amplitude[i]),
                ("bound", steady.bound[i], last.bound[i]),
            ] {
                assert!(
                    (a - b).abs() <= 1e-6 * a.abs(),
                    "output {i} {what}: steady {a:e}, marched {b:e}"
                );
            }
        }
    }

    /// Two periods on one map are each period's own steady state to the bit.
    #[test]
    fn steady_states_share_the_map_and_change_nothing() {
        let p = BoomParams::defaults();
        let one = period(55);
        let mut two = one.clone();
        for r in &mut two.radius {
            r.iter_mut().for_each(|x| *x *= 0.5);
        }
        let both = steady_states(&p, &[&one, &two]).unwrap();
        assert_eq!(both[0], steady_state(&p, &one).unwrap());
        assert_eq!(both[1], steady_state(&p, &two).unwrap());
        assert_ne!(both[0], both[1]);
        let mut turned = one.clone();
        turned.directions[0] = [0.0, 1.0];
        assert!(steady_states(&p, &[&one, &turned]).is_err());
    }

    /// An undamped boom (every joint damper 0) has no periodic steady state: refused with
    /// a message, not a sum ended by rounding.
    #[test]
    fn an_undamped_boom_is_refused() {
        let p = BoomParams {
            damping: vec![0.0; 7],
            ..BoomParams::defaults()
        };
        let e = steady_state(&p, &period(55)).unwrap_err();
        assert!(e.contains("the boom is undamped or nearly so"), "{e}");
    }

    /// The six-section period's load cut or extended to `N` bends.
    fn period_of<const N: usize>(n: usize) -> PeriodicInputs<N> {
        let six = period(n);
        let take = |rows: &[[f64; 6]]| -> Vec<[f64; N]> {
            rows.iter()
                .map(|r| std::array::from_fn(|b| r[b % 6]))
                .collect()
        };
        PeriodicInputs {
            step: six.step,
            mid: take(&six.mid),
            radius: take(&six.radius),
            directions: std::array::from_fn(|b| six.directions[b % 6]),
        }
    }

    /// A boom of `N` sections (5 % damping in its first mode, so that a run from rest
    /// settles in minutes): the steady state against the last stroke of 250 s from rest.
    fn limit_of_a_run<const N: usize, const Z: usize>() {
        use crate::params::{Alpha, DampingModel};
        let p = BoomParams {
            damping_model: DampingModel::MassProportional(Alpha::FirstModeRatio(0.05)),
            ..crate::test_booms::sections(N)
        };
        let inputs = period_of::<N>(50);
        let steady = steady_state_of::<N, Z>(&p, &inputs).unwrap();
        let midpoint = steady_midpoint_of::<N, Z>(&p, &inputs).unwrap();
        assert_eq!((steady.bound.len(), midpoint[0].len()), (N + 1, N + 1));
        let mut sim = BoomSimulation::<N>::of_sections(p.clone()).unwrap();
        let n = inputs.mid.len();
        let periods = 250;
        for k in 0..periods * n {
            sim.step(k as f64 * inputs.step, inputs.step, &inputs.at_step(k))
                .unwrap();
            if k >= (periods - 1) * n {
                let (o, phase) = (sim.outputs(), k % n);
                let (mid, hw) = steady.phases[phase][N];
                let scale = steady.bound[N];
                assert!(
                    (o.tip_mid - mid).abs() < 1e-6 * scale,
                    "{N}: phase {phase} midpoint {} against {mid}",
                    o.tip_mid
                );
                assert!((o.tip_mid - midpoint[phase][N]).abs() < 1e-6 * scale);
                let run_hw = o.tip_upper - o.tip_mid;
                assert!(
                    (run_hw - hw).abs() < 1e-6 * scale,
                    "{N}: phase {phase} half-width {run_hw} against {hw}"
                );
            }
        }
    }

    #[test]
    fn the_steady_state_of_three_to_seven_sections_is_a_long_runs_limit() {
        limit_of_a_run::<3, 9>();
        limit_of_a_run::<4, 12>();
        limit_of_a_run::<5, 15>();
        limit_of_a_run::<6, 18>();
        limit_of_a_run::<7, 21>();
    }
}
