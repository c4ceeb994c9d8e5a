//! One admissible realisation of the unit interval process, streamed in time.
//!
//! The process u (six channels) has covariance ρ_t(t, t') R_c with ρ_t = exp(−|t − t'|/ℓ)
//! and uniform cross-correlation R_c. A history is admissible when its values on the
//! communication grid satisfy uᵀ P⁻¹ u ≤ 1 (`bounds.md` §2).
//!
//! Construction (truncated Karhunen–Loève basis, coefficients on the unit sphere): on the
//! horizon [t₀, t₀ + H] the kernel has the analytic eigenpairs (λ_k, φ_k) below. With
//! whitened channels ũ_c(t) = Σ_k a_ck sqrt(λ_k) φ_k(t), Σ a_ck² = 1 (a uniform direction in
//! 6·K dimensions from the seed), and u = R_c^{1/2} ũ. Why it is admissible on *any* grid:
//! Σ_k a_k sqrt(λ_k) φ_k has norm² Σ a_k² = 1 in the kernel's reproducing-kernel Hilbert
//! space, and for any points t_1..t_n the quadratic form vᵀ K⁻¹ v of the values
//! v_i = f(t_i) is the smallest RKHS norm² of a function through them, hence ≤ ‖f‖² = 1;
//! the channel factor R_c^{1/2} maps the whitened norm onto uᵀ (P ⊗ R_c)⁻¹ u. So the
//! sample is a function of (seed, t) only — independent of the step sizes — and admissible
//! for whatever grid the master uses. After the horizon the sample decays,
//! u(t) = u(t₀+H) e^{−(t − t₀ − H)/ℓ}: on the grid with t₀+H added, those points add zero
//! innovations to the norm (below), so admissibility carries over.
//!
//! Eigenpairs of exp(−c|s − s'|), c = 1/ℓ, on s ∈ [−a, a] (Van Trees; Ghanem & Spanos §2.3):
//! even φ = cos(ω s)/sqrt(a + sin(2ωa)/(2ω)) with c − ω tan(ωa) = 0; odd
//! φ = sin(ω s)/sqrt(a − sin(2ωa)/(2ω)) with ω + c tan(ωa) = 0; λ = 2c/(ω² + c²). The K
//! largest λ (smallest ω) are kept per channel.
//!
//! `sample_norm`: for the exponential kernel P⁻¹ is tridiagonal in time, so on the grid
//! t₀ < t₁ < … the norm is Σ_c [ũ_c(t₀)² + Σ_n (ũ_c(t_n) − a_n ũ_c(t_{n−1}))² / (1 − a_n²)],
//! a_n = exp(−(t_n − t_{n−1})/ℓ), updated in O(1) per communication point.

use crate::bends::BENDS;
use nalgebra::{SMatrix, SVector};
use rand::{Rng, SeedableRng};

/// One eigenpair of the exponential kernel on the centred horizon.
#[derive(Debug, Clone, Copy)]
struct Mode {
    omega: f64,
    even: bool,
    norm: f64,
    sqrt_lambda: f64,
}

impl Mode {
    fn value(&self, s: f64) -> f64 {
        let x = self.omega * s;
        self.sqrt_lambda * if self.even { x.cos() } else { x.sin() } / self.norm
    }
}

/// Root of f on (lo, hi) where f changes sign, by bisection to machine precision.
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let flo = f(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (f(mid) > 0.0) == (flo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The `count` leading eigenpairs of exp(−|s − s'|/ℓ) on [−a, a].
fn modes(ell: f64, a: f64, count: usize) -> Vec<Mode> {
    let c = 1.0 / ell;
    let pi = std::f64::consts::PI;
    let eps = 1e-12;
    let mut out = Vec::with_capacity(2 * count);
    for k in 0..count {
        // even: ω tan(ωa) = c, root in (kπ/a, (k + ½)π/a)
        let lo = k as f64 * pi / a;
        let hi = (k as f64 + 0.5) * pi / a;
        let w = bisect(|w| w * (w * a).tan() - c, lo + eps / a, hi - eps / a);
        out.push((w, true));
        // odd: ω + c tan(ωa) = 0, root in ((k + ½)π/a, (k + 1)π/a)
        let lo = (k as f64 + 0.5) * pi / a;
        let hi = (k as f64 + 1.0) * pi / a;
        let w = bisect(|w| w + c * (w * a).tan(), lo + eps / a, hi - eps / a);
        out.push((w, false));
    }
    out.sort_by(|x, y| x.0.total_cmp(&y.0));
    out.truncate(count);
    out.into_iter()
        .map(|(omega, even)| {
            let sin_term = (2.0 * omega * a).sin() / (2.0 * omega);
            Mode {
                omega,
                even,
                norm: if even { a + sin_term } else { a - sin_term }.sqrt(),
                sqrt_lambda: (2.0 * c / (omega * omega + c * c)).sqrt(),
            }
        })
        .collect()
}

/// The `count` leading eigenpairs of the process started at zero, exp(−|s − s'|/ℓ) −
/// exp(−(s + s')/ℓ) on [0, L] (the exponential kernel conditioned on u(0) = 0):
/// φ = sin(ω s)/sqrt(L/2 − sin(2ωL)/(4ω)) with ω + c tan(ωL) = 0, λ = 2c/(ω² + c²).
fn conditioned_modes(ell: f64, length: f64, count: usize) -> Vec<Mode> {
    let c = 1.0 / ell;
    let pi = std::f64::consts::PI;
    let eps = 1e-12;
    (0..count)
        .map(|k| {
            let lo = (k as f64 + 0.5) * pi / length;
            let hi = (k as f64 + 1.0) * pi / length;
            let omega = bisect(
                |w| w + c * (w * length).tan(),
                lo + eps / length,
                hi - eps / length,
            );
            Mode {
                omega,
                even: false,
                norm: (length / 2.0 - (2.0 * omega * length).sin() / (4.0 * omega)).sqrt(),
                sqrt_lambda: (2.0 * c / (omega * omega + c * c)).sqrt(),
            }
        })
        .collect()
}

/// Coefficients uniform on the unit sphere of dimension `modes` × N, from `seed`.
fn sphere_coefficients<const N: usize>(seed: u64, modes: usize) -> Vec<[f64; N]> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    // standard normals by Box–Muller, then normalised: a uniform direction on the sphere
    let mut normal = || {
        let u1: f64 = 1.0 - rng.gen::<f64>();
        let u2: f64 = rng.gen();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    };
    let mut coefficients: Vec<[f64; N]> = (0..modes)
        .map(|_| std::array::from_fn(|_| normal()))
        .collect();
    let total: f64 = coefficients
        .iter()
        .flatten()
        .map(|x| x * x)
        .sum::<f64>()
        .sqrt();
    for row in &mut coefficients {
        for x in row.iter_mut() {
            *x /= total;
        }
    }
    coefficients
}

/// The symmetric square root of the uniform correlation matrix of `N` channels (valid for
/// ρ ∈ (−1/(N − 1), 1]). The eigen-decomposition on the run-time sized copy (nalgebra's
/// needs the dimension's typenum for a fixed size; the same bits), the products fixed.
fn correlation_root<const N: usize>(rho: f64) -> SMatrix<f64, N, N> {
    let r = SMatrix::<f64, N, N>::from_fn(|i, j| if i == j { 1.0 } else { rho });
    let eig =
        nalgebra::SymmetricEigen::new(nalgebra::DMatrix::from_column_slice(N, N, r.as_slice()));
    let vectors = SMatrix::<f64, N, N>::from_column_slice(eig.eigenvectors.as_slice());
    let sqrt_vals =
        SVector::<f64, N>::from_column_slice(eig.eigenvalues.as_slice()).map(|x| x.max(0.0).sqrt());
    vectors * SMatrix::from_diagonal(&sqrt_vals) * vectors.transpose()
}

/// A seeded admissible sample of the unit process of `N` channels (the shipped boom's six
/// by default), with its running norm.
#[derive(Debug, Clone)]
pub struct Sample<const N: usize = BENDS> {
    modes: Vec<Mode>,
    /// coefficients a[c][k], Σ a² = 1
    coefficients: Vec<[f64; N]>,
    root: SMatrix<f64, N, N>,
    start: f64,
    horizon: f64,
    ell: f64,
    /// modes of the centred interval (true) or of the process started at zero at `start`
    centred: bool,
    /// last grid point (time, whitened value) and the norm so far
    last: Option<(f64, SVector<f64, N>)>,
    norm: f64,
}

impl Sample<BENDS> {
    /// [`Sample::seeded`] of the shipped boom's six channels.
    pub fn new(seed: u64, ell: f64, rho: f64, start: f64, horizon: f64, count: usize) -> Sample {
        Sample::seeded(seed, ell, rho, start, horizon, count)
    }

    /// [`Sample::zeroed`] of six channels.
    pub fn zero(ell: f64, rho: f64, start: f64) -> Sample {
        Sample::zeroed(ell, rho, start)
    }
}

impl<const N: usize> Sample<N> {
    /// The sample for `seed` on [start, start + horizon] with `count` modes per channel.
    pub fn seeded(
        seed: u64,
        ell: f64,
        rho: f64,
        start: f64,
        horizon: f64,
        count: usize,
    ) -> Sample<N> {
        let modes = modes(ell, horizon / 2.0, count);
        Sample {
            coefficients: sphere_coefficients(seed, modes.len()),
            modes,
            root: correlation_root(rho),
            start,
            horizon,
            ell,
            centred: true,
            last: None,
            norm: 0.0,
        }
    }

    /// The zero realisation (F_sample = F_mid), e.g. for a shared warm-up before branching.
    pub fn zeroed(ell: f64, rho: f64, start: f64) -> Sample<N> {
        Sample {
            modes: vec![],
            coefficients: vec![],
            root: correlation_root(rho),
            start,
            horizon: 0.0,
            ell,
            centred: true,
            last: None,
            norm: 0.0,
        }
    }

    /// True for the zero realisation.
    pub fn is_zero(&self) -> bool {
        self.modes.is_empty()
    }

    /// Continues a zero realisation from time `t` with the sample `seed`, zero at `t` (the
    /// Karhunen–Loève basis of the process started at zero on [t, t + horizon]). The history
    /// so far is zero, so its norm and the tracker carry over unchanged: on any grid the
    /// whole history stays admissible (the conditioned kernel is the Schur complement of
    /// the full one at the point t, where the value is 0).
    pub fn branch(&mut self, seed: u64, t: f64, horizon: f64, count: usize) -> Result<(), String> {
        if !self.is_zero() {
            return Err("sample_seed can change after initialisation only from 0 (the zero realisation), at the branch time".into());
        }
        if !(horizon > 0.0) {
            return Err(format!(
                "no time left after the branch at t = {t} s for a sample"
            ));
        }
        self.modes = conditioned_modes(self.ell, horizon, count);
        self.coefficients = sphere_coefficients(seed, self.modes.len());
        self.start = t;
        self.horizon = horizon;
        self.centred = false;
        Ok(())
    }

    /// Whitened channels ũ(t).
    fn whitened(&self, t: f64) -> SVector<f64, N> {
        let end = self.start + self.horizon;
        let (tt, decay) = if self.is_zero() {
            return SVector::zeros();
        } else if t > end {
            (end, (-(t - end) / self.ell).exp())
        } else {
            (t, 1.0)
        };
        let s = if self.centred {
            tt - self.start - self.horizon / 2.0
        } else {
            tt - self.start
        };
        let mut u = SVector::<f64, N>::zeros();
        for (mode, a) in self.modes.iter().zip(&self.coefficients) {
            let phi = mode.value(s);
            for c in 0..N {
                u[c] += a[c] * phi;
            }
        }
        u * decay
    }

    /// The sample u(t) (unit process values, |u_c| ≤ 1 is not implied per point but the
    /// whole history is admissible).
    pub fn value(&self, t: f64) -> [f64; N] {
        (self.root * self.whitened(t)).into()
    }

    /// Records t as a communication point (strictly after the previous one) and returns the
    /// norm uᵀ P⁻¹ u of the history on the points recorded so far.
    pub fn record(&mut self, t: f64) -> f64 {
        let w = self.whitened(t);
        match self.last {
            None => self.norm = w.norm_squared(),
            Some((t_prev, w_prev)) if t > t_prev => {
                let a = (-(t - t_prev) / self.ell).exp();
                self.norm += (w - w_prev * a).norm_squared() / (1.0 - a * a);
            }
            Some(_) => return self.norm,
        }
        self.last = Some((t, w));
        self.norm
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn modes_are_eigenfunctions_of_the_kernel() {
        // ∫ exp(−|s − s'|/ℓ) φ(s') ds' = λ φ(s), checked by quadrature
        let (ell, a) = (2.0, 7.5);
        let n = 20_000;
        for m in modes(ell, a, 8) {
            let lambda = m.sqrt_lambda * m.sqrt_lambda;
            let phi = |s: f64| m.value(s) / m.sqrt_lambda;
            for s in [-6.0, -1.3, 0.0, 2.2, 7.0] {
                let h = 2.0 * a / n as f64;
                let integral: f64 = (0..n)
                    .map(|i| {
                        let x = -a + (i as f64 + 0.5) * h;
                        (-(s - x).abs() / ell).exp() * phi(x) * h
                    })
                    .sum();
                assert!(
                    (integral - lambda * phi(s)).abs() < 1e-5,
                    "ω {} at {s}: {integral} vs {}",
                    m.omega,
                    lambda * phi(s)
                );
            }
            // unit L2 norm
            let h = 2.0 * a / n as f64;
            let l2: f64 = (0..n)
                .map(|i| phi(-a + (i as f64 + 0.5) * h).powi(2) * h)
                .sum();
            assert!((l2 - 1.0).abs() < 1e-6);
        }
    }

    #[test]
    fn conditioned_modes_are_eigenfunctions_of_the_process_started_at_zero() {
        let (ell, len) = (1.5, 6.0);
        let n = 20_000;
        let h = len / n as f64;
        let kernel = |s: f64, x: f64| (-(s - x).abs() / ell).exp() - (-(s + x) / ell).exp();
        for m in conditioned_modes(ell, len, 6) {
            let lambda = m.sqrt_lambda * m.sqrt_lambda;
            let phi = |s: f64| m.value(s) / m.sqrt_lambda;
            for s in [0.3, 2.0, 5.9] {
                let integral: f64 = (0..n)
                    .map(|i| {
                        let x = (i as f64 + 0.5) * h;
                        kernel(s, x) * phi(x) * h
                    })
                    .sum();
                assert!(
                    (integral - lambda * phi(s)).abs() < 1e-5,
                    "{integral} vs {}",
                    lambda * phi(s)
                );
            }
            let l2: f64 = (0..n).map(|i| phi((i as f64 + 0.5) * h).powi(2) * h).sum();
            assert!((l2 - 1.0).abs() < 1e-6);
        }
    }

    #[test]
    fn branch_after_a_zero_warm_up_stays_admissible() {
        for (seed, dt) in [(3u64, 0.01), (4, 0.05)] {
            let mut s = Sample::zero(2.0, 0.3, 0.0);
            let mut t = 0.0;
            while t < 5.0 {
                assert_eq!(s.record(t), 0.0);
                assert_eq!(s.value(t), [0.0; BENDS]);
                t += dt;
            }
            s.branch(seed, t, 20.0, 10).unwrap();
            assert_eq!(s.value(t), [0.0; BENDS], "the branch starts from zero");
            let mut norm = 0.0;
            while t < 40.0 {
                norm = s.record(t);
                assert!(norm <= 1.0 + 1e-9, "norm {norm} at {t}");
                t += dt;
            }
            assert!(norm > 0.3, "{norm}");
            assert!(
                s.branch(5, t, 1.0, 3).is_err(),
                "only a zero realisation can branch"
            );
        }
    }

    #[test]
    fn reproducible_and_seed_dependent() {
        let a = Sample::new(7, 2.0, 0.3, 0.0, 30.0, 10);
        let b = Sample::new(7, 2.0, 0.3, 0.0, 30.0, 10);
        let c = Sample::new(8, 2.0, 0.3, 0.0, 30.0, 10);
        for t in [0.0, 1.7, 29.9, 45.0] {
            assert_eq!(a.value(t), b.value(t));
            assert_ne!(a.value(t), c.value(t));
        }
    }

    #[test]
    fn norm_stays_admissible_on_any_grid_and_long_runs() {
        for (seed, rho, dt) in [
            (1u64, 0.0, 0.01),
            (2, 0.6, 0.05),
            (3, -0.15, 0.003),
            (4, 1.0, 0.1),
        ] {
            let mut s = Sample::new(seed, 2.0, rho, 0.0, 20.0, 10);
            let mut t = 0.0;
            let mut norm = 0.0;
            while t < 60.0 {
                norm = s.record(t);
                assert!(norm <= 1.0 + 1e-9, "seed {seed}: norm {norm} at t = {t}");
                t += dt;
            }
            assert!(
                norm > 0.3,
                "seed {seed}: the sample should use most of its budget, norm {norm}"
            );
        }
    }

    /// The tracked norm of `N` channels against R_c⁻¹ on the correlated values u (not the
    /// whitened ones): an independent check of the channels' correlation root.
    fn norm_from_outputs<const N: usize>(rho: f64) {
        let mut s = Sample::<N>::seeded(5, 1.5, rho, 0.0, 10.0, 6);
        let rinv = SMatrix::<f64, N, N>::from_fn(|i, j| if i == j { 1.0 } else { rho })
            .try_inverse()
            .unwrap();
        let times: Vec<f64> = (0..400).map(|k| 0.025 * k as f64).collect();
        let mut q = 0.0;
        let mut prev: Option<(f64, SVector<f64, N>)> = None;
        let mut tracked = 0.0;
        for &t in &times {
            tracked = s.record(t);
            let u = SVector::<f64, N>::from(s.value(t));
            q += match prev {
                None => (u.transpose() * rinv * u)[(0, 0)],
                Some((tp, up)) => {
                    let a = (-(t - tp) / 1.5f64).exp();
                    let e = u - up * a;
                    (e.transpose() * rinv * e)[(0, 0)] / (1.0 - a * a)
                }
            };
            prev = Some((t, u));
        }
        assert!((q - tracked).abs() < 1e-9, "{N} channels: {q} vs {tracked}");
        assert!(
            tracked > 0.3 && tracked <= 1.0 + 1e-9,
            "{N} channels: {tracked}"
        );
    }

    #[test]
    fn norm_from_outputs_matches_the_tracked_norm() {
        norm_from_outputs::<BENDS>(0.4);
        // booms of 3 to 7 sections, at a correlation each admits (ρ > −1/(N − 1))
        norm_from_outputs::<3>(-0.3);
        norm_from_outputs::<4>(0.4);
        norm_from_outputs::<5>(0.7);
        norm_from_outputs::<7>(-0.1);
    }
}
