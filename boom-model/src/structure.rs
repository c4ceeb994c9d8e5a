//! The boom's mass, damping and stiffness matrices (paper section 5.2) in the absolute
//! section coordinates θ_2..θ_7 of [`crate::kinematics`], about the loaded working pose.
//!
//! - Section masses: m_i + line_mass · l_i (the concrete in the delivery line is spread
//!   along every section, so the rod formulas hold for the filled section).
//! - M: the consistent mass matrix of the planar chain (default), or the paper's diagonal
//!   I_j = ⅓ m_j l_j² (kg·m²), which leaves out the distal sections.
//! - K = K_joint + K_g (N·m/rad): the chain of joint springs, potential
//!   ½ Σ_j k_j (θ_j − θ_{j−1})² with θ_1 ≡ 0, K_joint = [k2+k3, −k3; −k3, k3+k4, −k4; …;
//!   −k7, k7], plus the geometric stiffness of gravity K_g = diag(−g sin φ_i l_i μ'_i)
//!   ([`Chain::gravity_stiffness`]) when `gravity_stiffness` is on. The pose is the loaded
//!   equilibrium: the cylinders hold the static load (the weight's generalised force
//!   [`Chain::gravity_load`]), so θ is the vibration about it and the weight's first-order
//!   term does not appear; its second-order term is K_g.
//! - C (N·m·s/rad): the same chain in c (joint dampers, the default), or mass-proportional
//!   damping C = α M (paper section 2; α in 1/s, given or set so that the first mode has a
//!   target damping ratio: α = 2 ζ₁ ω₁ with ω₁ the first undamped natural frequency, since
//!   C = α M is diagonal in the undamped modes with ζ_n = α / (2 ω_n)).

use crate::kinematics::Chain;
use crate::params::{Alpha, BoomParams, DampingModel, MassModel};
use crate::{Mat, Vector, DOF};

/// One mode of the damped structure at the pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// Natural frequency |λ|/2π (Hz).
    pub frequency: f64,
    /// Damping ratio −Re λ / |λ|.
    pub damping: f64,
}

/// The linear structure M θ'' + C θ' + K θ = τ of a boom of `N` sections (the shipped
/// boom's six by default).
#[derive(Debug, Clone)]
pub struct Structure<const N: usize = DOF> {
    /// Mass (inertia) matrix, kg·m².
    pub mass: Mat<N, N>,
    /// Damping matrix, N·m·s/rad.
    pub damping: Mat<N, N>,
    /// Stiffness matrix used by the dynamics, K_joint + K_g (N·m/rad).
    pub stiffness: Mat<N, N>,
    /// The joint springs alone, K_joint (N·m/rad).
    pub joint_stiffness: Mat<N, N>,
    /// Diagonal of the gravity stiffness K_g (N·m/rad; zero when it is switched off).
    pub gravity_stiffness: Vector<N>,
    /// α of C = α M in use (1/s); 0 with joint dampers.
    pub mass_damping_alpha: f64,
}

/// The tridiagonal chain matrix of joint coefficients x_2..x_{N+1} (x_1 unused: `x` has
/// N + 1 entries).
pub fn chain_matrix<const N: usize>(x: &[f64]) -> Mat<N, N> {
    assert_eq!(
        x.len(),
        N + 1,
        "the chain of {N} sections has {} joints",
        N + 1
    );
    let mut m = Mat::<N, N>::zeros();
    for i in 0..N {
        // joint i+2 connects θ_{i+1} (or the turret) with θ_{i+2}
        let xi = x[i + 1];
        m[(i, i)] += xi;
        if i > 0 {
            m[(i - 1, i - 1)] += xi;
            m[(i - 1, i)] -= xi;
            m[(i, i - 1)] -= xi;
        }
    }
    m
}

/// Most QR iterations of the modes' Schur decomposition (a 12 x 12 system converges in a
/// few dozen).
pub const SCHUR_ITERATIONS: usize = 10_000;

/// `a` as a matrix of run-time size: nalgebra's decompositions need the dimension's typenum
/// for a fixed size, which a generic `N` does not have. They give the same bits on either
/// (the products, which differ, stay on the fixed sizes).
pub(crate) fn dynamic<const R: usize, const C: usize>(a: &Mat<R, C>) -> nalgebra::DMatrix<f64> {
    nalgebra::DMatrix::from_column_slice(R, C, a.as_slice())
}

/// Smallest eigenvalue of a symmetric matrix and its unit eigenvector.
pub fn smallest_eigen<const N: usize>(a: &Mat<N, N>) -> (f64, Vector<N>) {
    let e = nalgebra::SymmetricEigen::new(dynamic(a));
    let i = e.eigenvalues.imin();
    (
        e.eigenvalues[i],
        Vector::<N>::from_column_slice(e.eigenvectors.column(i).as_slice()),
    )
}

/// Undamped natural frequencies (Hz, ascending) of K φ = ω² M φ, M positive definite.
fn undamped<const N: usize>(mass: &Mat<N, N>, stiffness: &Mat<N, N>) -> [f64; N] {
    let l = nalgebra::Cholesky::new(*mass)
        .expect("M checked positive definite")
        .l();
    let li = l.try_inverse().expect("triangular factor is invertible");
    let a = li * stiffness * li.transpose();
    let mut w: Vec<f64> = nalgebra::SymmetricEigen::new(dynamic(&a))
        .eigenvalues
        .iter()
        .map(|x| x.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    w.sort_by(f64::total_cmp);
    let mut out = [0.0; N];
    out.copy_from_slice(&w);
    out
}

fn degrees(x: &[f64]) -> String {
    let parts: Vec<String> = x.iter().map(|v| format!("{:.4}", v.to_degrees())).collect();
    parts.join(", ")
}

impl<const N: usize> Structure<N> {
    /// Builds M, C, K about the pose; fails if M is not positive definite or if K (with K_g)
    /// is not: the error then names the pose and the softest mode (the boom cannot hold it).
    /// `p` is a boom of `N` sections.
    pub fn new(p: &BoomParams, chain: &Chain<N>) -> Result<Structure<N>, String> {
        let rods = p.section_masses::<N>();
        let mass = match p.mass_model {
            MassModel::PaperDiagonal => {
                Mat::<N, N>::from_diagonal(&Vector::<N>::from_fn(|i, _| {
                    rods[i] * chain.length()[i].powi(2) / 3.0
                }))
            }
            MassModel::Consistent => chain.consistent_mass(&rods),
        };
        let joint_stiffness = chain_matrix(&p.stiffness);
        if nalgebra::Cholesky::new(joint_stiffness).is_none() {
            return Err(format!(
                "stiffness matrix is not positive definite (k[2..{last}] = {:?} N.m/rad; every k[2..{last}] must be > 0)",
                &p.stiffness[1..],
                last = N + 1
            ));
        }
        let gravity_stiffness = if p.gravity_stiffness {
            chain.gravity_stiffness(&rods)
        } else {
            Vector::<N>::zeros()
        };
        let stiffness = joint_stiffness + Mat::<N, N>::from_diagonal(&gravity_stiffness);
        let (lowest, shape) = smallest_eigen(&stiffness);
        if !(lowest > 0.0) || nalgebra::Cholesky::new(stiffness).is_none() {
            let dominant = shape.iamax();
            let shape = shape / shape[dominant];
            let parts: Vec<String> = shape.iter().map(|x| format!("{x:.2}")).collect();
            return Err(format!(
                "the boom cannot hold the pose pose[2..{last}] = [{}] deg (section elevations [{}] deg): K + K_g is not positive definite; softest mode: eigenvalue {lowest:.4e} N.m/rad, shape theta[2..{last}] = ({}), mostly section {}, whose gravity stiffness {:.4e} N.m/rad the joint springs k[2..{last}] = {:?} N.m/rad cannot carry (gravity_stiffness = false drops K_g)",
                degrees(&p.pose[1..]),
                degrees(chain.elevation()),
                parts.join(", "),
                dominant + 2,
                gravity_stiffness[dominant],
                &p.stiffness[1..],
                last = N + 1
            ));
        }
        if nalgebra::Cholesky::new(mass).is_none() {
            return Err("mass matrix is not positive definite".into());
        }
        let (damping, mass_damping_alpha) = match p.damping_model {
            DampingModel::Joints => (chain_matrix(&p.damping), 0.0),
            DampingModel::MassProportional(alpha) => {
                let alpha = match alpha {
                    Alpha::Given(a) => a,
                    Alpha::FirstModeRatio(zeta) => {
                        2.0 * zeta * 2.0 * std::f64::consts::PI * undamped(&mass, &stiffness)[0]
                    }
                };
                (mass * alpha, alpha)
            }
        };
        Ok(Structure {
            mass,
            damping,
            stiffness,
            joint_stiffness,
            gravity_stiffness,
            mass_damping_alpha,
        })
    }

    /// Undamped natural frequencies (Hz, ascending) from K φ = ω² M φ.
    pub fn natural_frequencies(&self) -> [f64; N] {
        undamped(&self.mass, &self.stiffness)
    }

    /// The six modes of the damped structure, ascending in frequency: the eigenvalues λ of
    /// the first-order system [[0, I], [−M⁻¹K, −M⁻¹C]]. An underdamped mode is a complex pair
    /// (f = |λ|/2π, ζ = −Re λ/|λ|); an overdamped mode is a pair of real eigenvalues λ₁, λ₂,
    /// read as ω = sqrt(λ₁λ₂), ζ = −(λ₁+λ₂)/(2ω) (real eigenvalues are paired in order of
    /// magnitude, exact for one overdamped mode).
    ///
    /// A first-order system whose Schur decomposition does not converge (extreme parameter
    /// scales: the QR iteration is bounded) gives NaN modes; [`Structure::try_modes`] says so.
    pub fn modes(&self) -> [Mode; N] {
        self.try_modes().unwrap_or(
            [Mode {
                frequency: f64::NAN,
                damping: f64::NAN,
            }; N],
        )
    }

    /// As [`Structure::modes`], or an error if the eigenvalues cannot be computed (a
    /// non-finite system matrix, or a Schur iteration that does not converge in
    /// [`SCHUR_ITERATIONS`]; nalgebra's own `complex_eigenvalues` iterates without bound and
    /// hung on such a case, found by fuzzing the Boom FMU with a section length of 1.6e-83 m).
    pub fn try_modes(&self) -> Result<[Mode; N], String> {
        let minv = self
            .mass
            .try_inverse()
            .ok_or("the mass matrix is singular")?;
        let mut a = nalgebra::DMatrix::<f64>::zeros(2 * N, 2 * N);
        a.view_mut((0, N), (N, N))
            .copy_from(&Mat::<N, N>::identity());
        a.view_mut((N, 0), (N, N))
            .copy_from(&(-minv * self.stiffness));
        a.view_mut((N, N), (N, N))
            .copy_from(&(-minv * self.damping));
        if !a.iter().all(|x| x.is_finite()) {
            return Err("the modes cannot be computed: M^-1 K or M^-1 C is not finite (parameters of extreme scale)".into());
        }
        let lambda = nalgebra::Schur::try_new(a, f64::EPSILON, SCHUR_ITERATIONS)
            .ok_or_else(|| format!("the modes did not converge in {SCHUR_ITERATIONS} iterations (parameters of extreme scale)"))?
            .complex_eigenvalues();
        let scale = lambda.iter().map(|l| l.norm()).fold(0.0, f64::max);
        let mut modes = Vec::with_capacity(N);
        let mut real = Vec::new();
        for l in lambda.iter() {
            if l.im.abs() <= 1e-12 * scale {
                real.push(l.re);
            } else if l.im > 0.0 {
                modes.push(Mode {
                    frequency: l.norm() / (2.0 * std::f64::consts::PI),
                    damping: -l.re / l.norm(),
                });
            }
        }
        real.sort_by(|a, b| b.total_cmp(a));
        for pair in real.chunks(2) {
            if let [l1, l2] = pair {
                let w = (l1 * l2).abs().sqrt();
                modes.push(Mode {
                    frequency: w / (2.0 * std::f64::consts::PI),
                    damping: -(l1 + l2) / (2.0 * w),
                });
            }
        }
        modes.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
        let mut out = [Mode {
            frequency: f64::NAN,
            damping: f64::NAN,
        }; N];
        for (o, m) in out.iter_mut().zip(modes) {
            *o = m;
        }
        Ok(out)
    }

    /// The rotations the weight would cause if the cylinders did not hold it at the pose
    /// (for information: the loaded pose absorbs them), first order: θ = K_joint⁻¹ τ_g
    /// (absolute section rotations, rad) and the joint rotations θ_j − θ_{j−1}, which are
    /// the gravity moment about each joint over its stiffness, M_j / k_j. Returns
    /// (section rotations, joint rotations, moments M_j in N·m).
    pub fn self_weight(&self, chain: &Chain<N>, section_masses: &[f64; N]) -> [[f64; N]; 3] {
        let tau = chain.gravity_load(section_masses);
        let theta = self
            .joint_stiffness
            .cholesky()
            .expect("K_joint checked positive definite")
            .solve(&tau);
        let joint: [f64; N] =
            std::array::from_fn(|j| theta[j] - if j > 0 { theta[j - 1] } else { 0.0 });
        // the moment about joint j is the generalised force summed over the distal sections
        let moment: [f64; N] = std::array::from_fn(|j| tau.rows(j, N - j).sum());
        [theta.into(), joint, moment]
    }

    /// Smallest eigenvalue of K + K_g (N·m/rad): positive when the boom holds the pose.
    pub fn stiffness_min_eigenvalue(&self) -> f64 {
        smallest_eigen(&self.stiffness).0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The first version's reading: k as printed in N·m/rad, diagonal inertia, empty line.
    fn literal() -> BoomParams {
        let mut p = BoomParams::defaults();
        for k in &mut p.stiffness {
            *k /= 1000.0;
        }
        p.mass_model = MassModel::PaperDiagonal;
        p.line_mass = 0.0;
        p.gravity_stiffness = false;
        p
    }

    #[test]
    fn chain_matrix_is_the_papers() {
        let k = [0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let m = chain_matrix::<6>(&k);
        assert_eq!(m[(0, 0)], 3.0);
        assert_eq!(m[(0, 1)], -2.0);
        assert_eq!(m[(4, 4)], 11.0);
        assert_eq!(m[(5, 5)], 6.0);
        assert_eq!(m[(5, 4)], -6.0);
        assert_eq!(m[(0, 2)], 0.0);
    }

    #[test]
    fn literal_reading_frequencies_match_paper_data_notes() {
        // paper-data.md: about 0.03, 0.09, 0.13, 0.17, 0.20, 0.30 Hz for the text reading
        let p = literal();
        let s = Structure::new(&p, &Chain::new(&p.length, &p.pose)).unwrap();
        let f = s.natural_frequencies();
        let want = [0.03, 0.09, 0.13, 0.17, 0.20, 0.30];
        for (g, w) in f.iter().zip(want) {
            assert!((g - w).abs() < 0.006, "{f:?}");
        }
    }

    #[test]
    fn default_modes_match_the_independent_model_of_physics_md() {
        // physics.md §2, k × 1000, consistent M, full line, K_g: 0.247, 1.04, 2.61 Hz,
        // modes 4–6 in 4.97–13.4 Hz, damping 0.4–2.3 %
        let p = BoomParams::defaults();
        let s = Structure::new(&p, &Chain::new(&p.length, &p.pose)).unwrap();
        let modes = s.modes();
        for (m, want) in modes.iter().zip([0.247, 1.04, 2.61]) {
            assert!(
                (m.frequency - want).abs() < 0.006 * want.max(1.0),
                "{modes:?}"
            );
        }
        assert!(
            modes[3].frequency > 4.9 && modes[5].frequency < 13.5,
            "{modes:?}"
        );
        assert!(
            modes.iter().all(|m| m.damping > 0.003 && m.damping < 0.025),
            "{modes:?}"
        );
        // the undamped frequencies are within the light damping of |λ|
        for (m, f) in modes.iter().zip(s.natural_frequencies()) {
            assert!((m.frequency - f).abs() < 0.01 * f, "{} vs {f}", m.frequency);
        }
        assert!(s.stiffness_min_eigenvalue() > 0.0);
    }

    /// C = α M: every mode has ζ_n = α/(2 ω_n) exactly (the damped eigenvalues of the
    /// first-order system against the undamped frequencies); a target first-mode ratio
    /// gives that ratio and α = 2 ζ₁ ω₁; an α of the paper's range (0.01–10 1/s) as given.
    #[test]
    fn mass_proportional_damping_gives_alpha_over_two_omega() {
        let chain = |p: &BoomParams| Chain::new(&p.length, &p.pose);
        for damping_model in [
            DampingModel::MassProportional(Alpha::FirstModeRatio(0.02)),
            DampingModel::MassProportional(Alpha::FirstModeRatio(0.5)),
            DampingModel::MassProportional(Alpha::Given(0.01)),
            DampingModel::MassProportional(Alpha::Given(0.5)),
        ] {
            let p = BoomParams {
                damping_model,
                ..BoomParams::defaults()
            };
            let s = Structure::new(&p, &chain(&p)).unwrap();
            let alpha = s.mass_damping_alpha;
            let w1 = 2.0 * std::f64::consts::PI * s.natural_frequencies()[0];
            match damping_model {
                DampingModel::MassProportional(Alpha::FirstModeRatio(z)) => {
                    assert!((alpha - 2.0 * z * w1).abs() < 1e-12 * alpha)
                }
                DampingModel::MassProportional(Alpha::Given(a)) => assert_eq!(alpha, a),
                DampingModel::Joints => unreachable!(),
            }
            assert_eq!(s.damping, s.mass * alpha);
            for (m, f) in s.modes().iter().zip(s.natural_frequencies()) {
                let w = 2.0 * std::f64::consts::PI * f;
                assert!((m.frequency - f).abs() < 1e-9 * f, "{} vs {f}", m.frequency);
                assert!(
                    (m.damping - alpha / (2.0 * w)).abs() < 1e-9,
                    "{damping_model:?}: {} vs {}",
                    m.damping,
                    alpha / (2.0 * w)
                );
            }
        }
        // the joint dampers of Table 3 stay the default
        let d = BoomParams::defaults();
        assert_eq!(d.damping_model, DampingModel::Joints);
        assert_eq!(
            Structure::new(&d, &chain(&d)).unwrap().mass_damping_alpha,
            0.0
        );
    }

    #[test]
    fn bad_damping_parameters_name_the_parameter() {
        let mut all: Vec<(String, String)> = crate::starts::STARTS
            .iter()
            .map(|(n, v)| (n.to_string(), v.to_string()))
            .collect();
        let with = |extra: &[(&str, &str)], all: &mut Vec<(String, String)>| {
            let mut a = all.clone();
            a.extend(extra.iter().map(|(n, v)| (n.to_string(), v.to_string())));
            BoomParams::from_parameters(&model_params::Named(a))
        };
        let cases: &[(&[(&str, &str)], &str)] = &[
            (
                &[("damping_model", "1"), ("damping_alpha", "-0.5")],
                "damping_alpha = -0.5 1/s must not be negative",
            ),
            (
                &[("damping_model", "1"), ("damping_ratio_target", "1")],
                "damping_ratio_target = 1 must lie in [0, 1)",
            ),
            (
                &[("damping_model", "1"), ("damping_ratio_target", "1.5")],
                "damping_ratio_target = 1.5 must lie in [0, 1)",
            ),
            (
                &[
                    ("damping_model", "1"),
                    ("damping_ratio_target", "0.02"),
                    ("damping_alpha", "0.1"),
                ],
                "are both set: give one",
            ),
            (&[("damping_model", "2")], "damping_model = 2 must be 0"),
            (
                &[("damping_model", "1")],
                "is an undamped boom: give damping_alpha > 0",
            ),
            (
                &[("damping_ratio_target", "0.05")],
                "which damping_model = 0 (joint dampers c) does not use",
            ),
        ];
        for (extra, want) in cases {
            let e = with(extra, &mut all).unwrap_err();
            assert!(e.contains(want), "{extra:?}: {e}");
        }
        assert!(with(&[("damping_model", "1"), ("damping_alpha", "10")], &mut all).is_ok());
    }

    #[test]
    fn modes_of_a_single_oscillator_are_exact() {
        // an uncoupled diagonal system: each mode is ω = sqrt(k/m), ζ = c/(2 sqrt(km)),
        // including an overdamped one (ζ = 2)
        let m = Mat::<DOF, DOF>::from_diagonal(&Vector::from([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]));
        let k = Mat::<DOF, DOF>::from_diagonal(&Vector::from([1.0, 8.0, 27.0, 64.0, 125.0, 216.0]));
        let zeta = [0.01, 0.02, 0.05, 0.1, 0.3, 2.0];
        let c = Mat::<DOF, DOF>::from_fn(|i, j| {
            if i == j {
                2.0 * zeta[i] * (k[(i, i)] * m[(i, i)]).sqrt()
            } else {
                0.0
            }
        });
        let s = Structure {
            mass: m,
            damping: c,
            stiffness: k,
            joint_stiffness: k,
            gravity_stiffness: Vector::zeros(),
            mass_damping_alpha: 0.0,
        };
        for (i, mode) in s.modes().iter().enumerate() {
            let w = (k[(i, i)] / m[(i, i)]).sqrt();
            assert!(
                (mode.frequency - w / (2.0 * std::f64::consts::PI)).abs() < 1e-9,
                "{i}"
            );
            assert!(
                (mode.damping - zeta[i]).abs() < 1e-9,
                "{i}: {}",
                mode.damping
            );
        }
    }

    #[test]
    fn literal_reading_with_gravity_cannot_hold_the_pose() {
        let mut p = literal();
        p.gravity_stiffness = true;
        let err = Structure::new(&p, &Chain::new(&p.length, &p.pose)).unwrap_err();
        assert!(
            err.contains("the boom cannot hold the pose pose[2..7] = [50.0000, -30.0000"),
            "{err}"
        );
        assert!(err.contains("softest mode"), "{err}");
        assert!(err.contains("mostly section 2"), "{err}");
    }

    #[test]
    fn zero_joint_stiffness_is_rejected_by_name() {
        let mut p = BoomParams::defaults();
        p.stiffness[3] = 0.0;
        let err = p.check().unwrap_err();
        assert!(err.contains("k[4] = 0 N.m/rad must be positive"), "{err}");
    }

    #[test]
    fn self_weight_moments_and_rotations_match_physics_md() {
        // physics.md §1: the sections alone 1287, 750, 376, 156, 22.9, 0.8 kN·m about
        // joints 2..7 and M/k of 4.7°, 1.5°, 0.46°, 0.17°, 0.16°, 0.03° with k × 1000; with
        // the full line 1622, 981, 514, 223, 35, 1.2 kN·m
        let mut p = BoomParams::defaults();
        let chain = Chain::new(&p.length, &p.pose);
        let s = Structure::new(&p, &chain).unwrap();
        let [_, _, full] = s.self_weight(&chain, &p.section_masses());
        for (m, want) in full.iter().zip([1622.0, 981.0, 514.0, 223.0, 35.0, 1.2]) {
            assert!((-m / 1e3 - want).abs() < 0.01 * want + 0.1, "{full:?}");
        }
        p.line_mass = 0.0;
        let s = Structure::new(&p, &chain).unwrap();
        let [_, joint, moment] = s.self_weight(&chain, &p.section_masses());
        let want_m = [1287.0, 750.0, 376.0, 156.0, 22.9, 0.8];
        let want_deg = [4.7, 1.5, 0.46, 0.17, 0.16, 0.03];
        for j in 0..DOF {
            // a downward moment (negative) about every joint
            assert!(
                (-moment[j] / 1e3 - want_m[j]).abs() < 0.01 * want_m[j] + 0.1,
                "M{}: {}",
                j + 2,
                moment[j]
            );
            let deg = joint[j].to_degrees();
            assert!(
                (-deg - want_deg[j]).abs() < 0.02 * want_deg[j] + 0.01,
                "joint {}: {deg}",
                j + 2
            );
            assert!((joint[j] - moment[j] / p.stiffness[j + 1]).abs() < 1e-12);
        }
    }

    #[test]
    fn line_mass_adds_along_every_section_and_lowers_the_frequencies() {
        let mut p = BoomParams::defaults();
        let chain = Chain::new(&p.length, &p.pose);
        let full = Structure::new(&p, &chain).unwrap().natural_frequencies();
        p.line_mass = 0.0;
        let empty = Structure::new(&p, &chain).unwrap().natural_frequencies();
        // physics.md §5: a full line lowers the frequencies by 10–15 %
        for (f, e) in full.iter().zip(&empty) {
            assert!(f < e && *f > 0.8 * e, "{full:?} vs {empty:?}");
        }
        let m = BoomParams::defaults().section_masses::<6>();
        assert!((m[0] - (3352.785 + 29.45243112740431 * 11.85)).abs() < 1e-9);
    }

    use crate::test_booms::sections;

    /// Natural frequencies (Hz) and modes of `p`, a boom of `N` sections.
    fn frequencies<const N: usize>(p: &BoomParams) -> (Vec<f64>, Vec<Mode>) {
        let chain = Chain::<N>::of_sections(&p.length, &p.pose);
        let s = Structure::<N>::new(p, &chain).unwrap();
        (
            s.natural_frequencies().to_vec(),
            s.try_modes().unwrap().to_vec(),
        )
    }

    #[test]
    fn booms_of_three_to_seven_sections_have_their_modes() {
        let all = [
            frequencies::<3>(&sections(3)),
            frequencies::<4>(&sections(4)),
            frequencies::<5>(&sections(5)),
            frequencies::<6>(&sections(6)),
            frequencies::<7>(&sections(7)),
        ];
        for (n, (undamped, modes)) in (3..=7).zip(&all) {
            assert_eq!(undamped.len(), n);
            assert_eq!(modes.len(), n);
            for (w, m) in undamped.iter().zip(modes) {
                // lightly damped: the damped modes sit on the undamped frequencies
                assert!(
                    m.frequency > 0.0 && (m.frequency - w).abs() < 0.01 * w,
                    "{n}: {modes:?} vs {undamped:?}"
                );
                assert!(m.damping > 0.0 && m.damping < 0.1, "{n}: {modes:?}");
            }
            assert!(
                undamped.windows(2).all(|w| w[0] <= w[1]),
                "{n}: {undamped:?}"
            );
        }
        // each section added beyond the tip lowers the first mode (more reach, more mass)
        let first: Vec<f64> = all.iter().map(|(u, _)| u[0]).collect();
        assert!(first.windows(2).all(|w| w[1] < w[0]), "{first:?}");
    }

    /// Continuity: a boom whose last section shrinks to nearly nothing (its length and mass
    /// to a thousandth, its inertia to a billionth, its joint spring then carrying nothing)
    /// approaches the boom without it; the shrunk section's own mode goes off to high
    /// frequency. (Smaller still, M's condition number leaves double precision.)
    #[test]
    fn a_vanishing_last_section_leaves_the_boom_without_it() {
        for n in [4usize, 5, 6, 7] {
            let mut shrunk = sections(n);
            shrunk.length[n] *= 1e-3;
            shrunk.mass[n] *= 1e-3;
            let without = sections(n - 1);
            let (a, b) = match n {
                4 => (frequencies::<4>(&shrunk).0, frequencies::<3>(&without).0),
                5 => (frequencies::<5>(&shrunk).0, frequencies::<4>(&without).0),
                6 => (frequencies::<6>(&shrunk).0, frequencies::<5>(&without).0),
                _ => (frequencies::<7>(&shrunk).0, frequencies::<6>(&without).0),
            };
            for i in 0..3 {
                assert!(
                    (a[i] - b[i]).abs() < 0.005 * b[i],
                    "{n} sections, mode {}: {} against {}",
                    i + 1,
                    a[i],
                    b[i]
                );
            }
            assert!(
                a[n - 1] > 100.0 * b[n - 2],
                "{n}: the vanishing section's mode {a:?}"
            );
        }
    }
}
