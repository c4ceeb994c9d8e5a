//! Newmark-β integration of `M d'' + C d' + K d = τ(t)` for N degrees of freedom.
//!
//! One step of size h maps the state z_k = (d, v, a) and the load τ_{k+1} to z_{k+1}
//! (Chopra, Table 5.4.2; `bounds.md` section 1):
//!
//! ```text
//! K̂ = K + a1 C + a0 M,        a0 = 1/(βh²), a1 = γ/(βh), a2 = 1/(βh),
//!                              a3 = 1/(2β) − 1, a4 = γ/β − 1, a5 = h (γ/(2β) − 1)
//! d' = K̂⁻¹ [τ' + M (a0 d + a2 v + a3 a) + C (a1 d + a4 v + a5 a)]
//! v' = a1 (d' − d) + (1 − γ/β) v + h (1 − γ/(2β)) a
//! a' = a0 (d' − d) − a2 v − a3 a
//! ```
//!
//! Written with the increment δ = d' − d = Σ_c Ad_c z_c + K̂⁻¹ τ' (Ad_0 = −K̂⁻¹K,
//! Ad_1 = K̂⁻¹(a2 M + a4 C), Ad_2 = K̂⁻¹(a3 M + a5 C)) and z'_b = e_b δ + Σ_c f_bc z_c, the
//! step has a block structure (three N×N blocks plus scalar combinations) that the bound
//! recursion exploits. Computing δ directly, rather than d' and then d' − d, avoids the
//! cancellation that would otherwise cost digits in v' and a' at small h. K̂ is factorised once (Cholesky) when the step is built; K̂⁻¹ is formed once
//! from that factorisation, never per step. Units are those of the caller (the boom uses
//! rad, rad/s, rad/s², N·m, kg·m²).

use crate::{Mat, Vector};

/// Displacement, velocity and acceleration of every degree of freedom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion<const N: usize> {
    /// Displacement d.
    pub d: Vector<N>,
    /// Velocity d'.
    pub v: Vector<N>,
    /// Acceleration d''.
    pub a: Vector<N>,
}

impl<const N: usize> Motion<N> {
    /// At rest, undeformed.
    pub fn rest() -> Self {
        Motion {
            d: Vector::zeros(),
            v: Vector::zeros(),
            a: Vector::zeros(),
        }
    }

    /// The three blocks in the order (d, v, a).
    pub fn blocks(&self) -> [&Vector<N>; 3] {
        [&self.d, &self.v, &self.a]
    }
}

/// The Newmark-β step for one step size, built once and applied many times.
#[derive(Debug, Clone)]
pub struct Newmark<const N: usize> {
    /// Step size h (s).
    pub h: f64,
    /// δ = d' − d = Σ_c ad[c] z_c + khat_inv τ', with z = (d, v, a).
    pub ad: [Mat<N, N>; 3],
    /// The transposes of `ad` (used by the bound recursion).
    pub ad_t: [Mat<N, N>; 3],
    /// K̂⁻¹.
    pub khat_inv: Mat<N, N>,
    /// z'_b = e[b] δ + Σ_c f[b][c] z_c.
    pub e: [f64; 3],
    /// Scalar coefficients of the old state in the new one.
    pub f: [[f64; 3]; 3],
}

/// Checks that γ and β give an unconditionally stable scheme (γ ≥ ½, β ≥ γ/2), or, if
/// `allow_conditional` is set, at least a well-defined one (β > 0, γ ≥ 0).
pub fn check_parameters(beta: f64, gamma: f64, allow_conditional: bool) -> Result<(), String> {
    if !(beta > 0.0) || !(gamma >= 0.0) || !beta.is_finite() || !gamma.is_finite() {
        return Err(format!(
            "beta = {beta}, gamma = {gamma}: Newmark needs beta > 0 and gamma >= 0"
        ));
    }
    let stable = gamma >= 0.5 && beta >= gamma / 2.0;
    if !stable && !allow_conditional {
        return Err(format!(
            "beta = {beta}, gamma = {gamma} is not unconditionally stable (needs gamma >= 1/2 and beta >= gamma/2); set allow_conditional_stability = true to accept it"
        ));
    }
    Ok(())
}

impl<const N: usize> Newmark<N> {
    /// Builds the step for mass M, damping C, stiffness K and step h; fails if K̂ is not
    /// symmetric positive definite.
    pub fn new(
        m: &Mat<N, N>,
        c: &Mat<N, N>,
        k: &Mat<N, N>,
        h: f64,
        beta: f64,
        gamma: f64,
    ) -> Result<Self, String> {
        if !(h > 0.0) || !h.is_finite() {
            return Err(format!("step h = {h} must be positive"));
        }
        let a0 = 1.0 / (beta * h * h);
        let a1 = gamma / (beta * h);
        let a2 = 1.0 / (beta * h);
        let a3 = 1.0 / (2.0 * beta) - 1.0;
        let a4 = gamma / beta - 1.0;
        let a5 = h * (gamma / (2.0 * beta) - 1.0);
        let khat = k + c * a1 + m * a0;
        let chol = nalgebra::Cholesky::new(khat).ok_or_else(|| {
            format!("effective stiffness K + gamma/(beta h) C + M/(beta h^2) is not positive definite (h = {h})")
        })?;
        let khat_inv = chol.inverse();
        let ad = [
            -(khat_inv * k),
            khat_inv * (m * a2 + c * a4),
            khat_inv * (m * a3 + c * a5),
        ];
        Ok(Newmark {
            h,
            ad_t: ad.map(|m| m.transpose()),
            ad,
            khat_inv,
            e: [1.0, a1, a0],
            f: [
                [1.0, 0.0, 0.0],
                [0.0, 1.0 - gamma / beta, h * (1.0 - gamma / (2.0 * beta))],
                [0.0, -a2, -a3],
            ],
        })
    }

    /// One step with the load already multiplied by K̂⁻¹ (`khat_inv_tau` = K̂⁻¹ τ_{k+1}),
    /// so that a load held over many steps is multiplied once.
    #[inline]
    pub fn step_preloaded(&self, z: &Motion<N>, khat_inv_tau: &Vector<N>) -> Motion<N> {
        let delta = self.ad[0] * z.d + self.ad[1] * z.v + self.ad[2] * z.a + khat_inv_tau;
        let [_, f1, f2] = self.f;
        Motion {
            d: z.d + delta,
            v: delta * self.e[1] + z.v * f1[1] + z.a * f1[2],
            a: delta * self.e[2] + z.v * f2[1] + z.a * f2[2],
        }
    }

    /// One step under the load τ_{k+1}.
    pub fn step(&self, z: &Motion<N>, tau_next: &Vector<N>) -> Motion<N> {
        self.step_preloaded(z, &(self.khat_inv * tau_next))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Chopra, Examples 5.3/5.4: m = 0.2533, k = 10, ζ = 0.05, p = 10 sin(πt/0.6) for t ≤ 0.6.
    struct Chopra;
    impl Chopra {
        const M: f64 = 0.2533;
        const K: f64 = 10.0;
        const ZETA: f64 = 0.05;
        fn c() -> f64 {
            2.0 * Self::ZETA * (Self::K * Self::M).sqrt()
        }
        fn p(t: f64) -> f64 {
            if t <= 0.6 + 1e-12 {
                10.0 * (std::f64::consts::PI * t / 0.6).sin()
            } else {
                0.0
            }
        }
        /// Displacements at t = h, 2h, ... up to 1 s.
        fn newmark(h: f64, beta: f64) -> Vec<f64> {
            let m = Mat::<1, 1>::new(Self::M);
            let c = Mat::<1, 1>::new(Self::c());
            let k = Mat::<1, 1>::new(Self::K);
            let nm = Newmark::new(&m, &c, &k, h, beta, 0.5).unwrap();
            let mut z = Motion::<1>::rest();
            z.a[0] = Self::p(0.0) / Self::M;
            let n = (1.0 / h).round() as usize;
            (1..=n)
                .map(|i| {
                    z = nm.step(&z, &Vector::<1>::new(Self::p(i as f64 * h)));
                    z.d[0]
                })
                .collect()
        }
        /// Closed-form response (Duhamel: forced harmonic part plus free vibration).
        fn exact(t: f64) -> f64 {
            let (m, k, zeta) = (Self::M, Self::K, Self::ZETA);
            let wn = (k / m).sqrt();
            let wd = wn * (1.0 - zeta * zeta).sqrt();
            let w = std::f64::consts::PI / 0.6;
            let p0 = 10.0;
            let r = w / wn;
            let den = (1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2);
            let cc = p0 / k * (1.0 - r * r) / den;
            let dd = p0 / k * (-2.0 * zeta * r) / den;
            // particular x_p = cc sin(wt) + dd cos(wt); homogeneous fixes x(0) = v(0) = 0
            let a_ = -dd;
            let b_ = (zeta * wn * a_ - cc * w) / wd;
            let forced = |t: f64| {
                let e = (-zeta * wn * t).exp();
                cc * (w * t).sin()
                    + dd * (w * t).cos()
                    + e * (a_ * (wd * t).cos() + b_ * (wd * t).sin())
            };
            let forced_rate = |t: f64| {
                let e = (-zeta * wn * t).exp();
                cc * w * (w * t).cos() - dd * w * (w * t).sin()
                    + e * ((-zeta * wn * a_ + wd * b_) * (wd * t).cos()
                        + (-zeta * wn * b_ - wd * a_) * (wd * t).sin())
            };
            if t <= 0.6 {
                return forced(t);
            }
            let x0 = forced(0.6);
            let v0 = forced_rate(0.6);
            let s = t - 0.6;
            let e = (-zeta * wn * s).exp();
            e * (x0 * (wd * s).cos() + (v0 + zeta * wn * x0) / wd * (wd * s).sin())
        }
    }

    #[test]
    fn effective_stiffness_matches_chopra() {
        let (m, c, k) = (Chopra::M, Chopra::c(), Chopra::K);
        let kh = |beta: f64| k + 0.5 / (beta * 0.1) * c + m / (beta * 0.01);
        assert!((kh(0.25) - 114.50).abs() < 0.005, "{}", kh(0.25));
        assert!((kh(1.0 / 6.0) - 166.75).abs() < 0.005, "{}", kh(1.0 / 6.0));
    }

    #[test]
    fn chopra_table_average_acceleration() {
        let want = [
            0.0437, 0.2326, 0.6121, 1.0825, 1.4310, 1.4231, 0.9622, 0.1908, -0.6044, -1.1442,
        ];
        let got = Chopra::newmark(0.1, 0.25);
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 5e-5, "got {g:.5}, table {w}");
        }
    }

    #[test]
    fn chopra_table_linear_acceleration() {
        let want = [
            0.0300, 0.2193, 0.6166, 1.1130, 1.4782, 1.4625, 0.9514, 0.1273, -0.6954, -1.2208,
        ];
        let got = Chopra::newmark(0.1, 1.0 / 6.0);
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 5e-5, "got {g:.5}, table {w}");
        }
    }

    #[test]
    fn closed_form_reproduces_chopra_exact_column() {
        let want = [
            0.0328, 0.2332, 0.6487, 1.1605, 1.5242, 1.4814, 0.9245, 0.0593, -0.7752, -1.2718,
        ];
        for (i, w) in want.iter().enumerate() {
            let x = Chopra::exact(0.1 * (i + 1) as f64);
            assert!(
                (x - w).abs() < 5e-5,
                "t = {}: {x:.5} vs {w}",
                0.1 * (i + 1) as f64
            );
        }
    }

    #[test]
    fn second_order_convergence() {
        // max error over the grid points t = 0.1, 0.2, ..., 1.0 as h halves
        let err = |h: f64| {
            let d = Chopra::newmark(h, 0.25);
            let per = (0.1 / h).round() as usize;
            (1..=10)
                .map(|i| (d[i * per - 1] - Chopra::exact(0.1 * i as f64)).abs())
                .fold(0.0, f64::max)
        };
        let errors: Vec<f64> = [0.1, 0.05, 0.025, 0.0125, 0.00625]
            .iter()
            .map(|&h| err(h))
            .collect();
        for w in errors.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!(
                (order - 2.0).abs() < 0.15,
                "observed order {order:.3} from {errors:?}"
            );
        }
    }

    #[test]
    fn stability_rule() {
        assert!(check_parameters(0.25, 0.5, false).is_ok());
        assert!(check_parameters(1.0 / 6.0, 0.5, false)
            .unwrap_err()
            .contains("not unconditionally stable"));
        assert!(check_parameters(1.0 / 6.0, 0.5, true).is_ok());
        assert!(check_parameters(0.3, 0.4, false).is_err());
        assert!(check_parameters(0.0, 0.5, true).is_err());
    }
}
