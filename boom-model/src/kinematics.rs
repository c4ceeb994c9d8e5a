//! Planar Denavit–Hartenberg kinematics of the boom about its working pose.
//!
//! Reading of Table 2 (`paper-data.md`): joint 1 slews about the vertical axis and is
//! disregarded; joints 2–7 are parallel horizontal pitch axes, so the in-plane chain uses
//! the D-H link lengths a_i = l_i along each section with α = 0 between the pitch axes;
//! the offsets d_i are lateral (along the pitch axes) and do not change in-plane motion.
//!
//! Coordinates in the vertical plane: x horizontal (away from the truck), z up, origin at
//! joint 2 (top of the turret). Section i (i = 2..7) has absolute elevation
//! φ_i = Σ_{j=2..i} q_j, q_j the D-H joint angles of the pose.
//!
//! Generalised coordinates θ_i (i = 2..7, index i−2 in vectors): the absolute rotation of
//! section i about its working elevation, positive counter-clockwise (raising a section
//! that points in +x). These are the coordinates in which the paper's chain stiffness
//! `K = [k2+k3, −k3; −k3, k3+k4, …]` is the joint springs: joint j's rotation is
//! θ_j − θ_{j−1} (θ_1 ≡ 0, the turret).
//!
//! Pipe bends: the bend of joint j sits on the pin of joint j, the base of section j
//! (end of section j−1). Its position is p_j = Σ_{i=2..j−1} l_i (cos φ_i, sin φ_i), so
//! ∂p_j/∂θ_i = l_i (−sin φ_i, cos φ_i) for 2 ≤ i < j and 0 otherwise. A force F at the
//! bend does virtual work δW = F·δp_j, so its generalised force is τ = J_jᵀ F:
//! τ_i = l_i (−F_x sin φ_i + F_z cos φ_i) for every section i proximal to the bend.
//! The paper's eq. 8, Q = F_x l sin θ + F_y l cos θ, is the single term of rod i with
//! its own length (and its own sign convention for x); the exact Jᵀ F also loads every
//! proximal section. The bend of joint 2 sits on the turret pin: it does no work on the
//! in-plane coordinates (its reaction goes into the turret).

use crate::{Mat, Vector, DOF};

/// Standard gravity (m/s²).
pub const GRAVITY: f64 = 9.80665;

/// A 4×4 homogeneous D-H transform, standard convention:
/// Rot_z(θ) · Trans_z(d) · Trans_x(a) · Rot_x(α).
pub fn dh_transform(theta: f64, d: f64, a: f64, alpha: f64) -> [[f64; 4]; 4] {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    [
        [ct, -st * ca, st * sa, a * ct],
        [st, ct * ca, -ct * sa, a * st],
        [0.0, sa, ca, d],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn mul4(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut c = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            c[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

/// In-plane positions (x, z) of the D-H frame origins of joints 2..8 (index 0 = joint 2
/// at the origin, index 6 = the boom tip) for joint angles q_2..q_7 (rad), by chaining D-H
/// transforms of the planar reading (α = 0, lateral offsets d_i).
pub fn frame_origins(
    q: &[f64; DOF],
    length: &[f64; DOF],
    lateral: &[f64; DOF],
) -> [[f64; 2]; DOF + 1] {
    let mut t = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let mut out = [[0.0; 2]; DOF + 1];
    for i in 0..DOF {
        t = mul4(&t, &dh_transform(q[i], lateral[i], length[i], 0.0));
        // the chain's x-y plane is the vertical plane: y of the D-H base is up (z here)
        out[i + 1] = [t[0][3], t[1][3]];
    }
    out
}

/// The in-plane geometry of a boom of `N` sections about the working pose (the shipped
/// boom's six by default).
#[derive(Debug, Clone)]
pub struct Chain<const N: usize = DOF> {
    /// Section lengths l_2..l_{N+1} (m).
    length: [f64; N],
    /// Absolute elevations φ_2..φ_{N+1} (rad).
    elevation: [f64; N],
    /// l_i (−sin φ_i, cos φ_i) of sections 2..N+1 (m), computed once from the two above
    /// (which are therefore read-only): see [`Chain::lever`].
    levers: [[f64; 2]; N],
}

impl Chain<DOF> {
    /// The shipped boom's chain of six sections for rod lengths l_1..l_7 and D-H joint
    /// angles q_1..q_7 (rad); [`Chain::of_sections`] for any number.
    pub fn new(length: &[f64], pose: &[f64]) -> Chain {
        Chain::of_sections(length, pose)
    }

    /// [`Chain::section_angles`] of the six sections as the PipelineForce model takes them
    /// (`section_angle[1..7]`, rad).
    pub fn section_angles_of_six(&self) -> [f64; 7] {
        let angles = self.section_angles();
        std::array::from_fn(|i| angles[i])
    }
}

impl<const N: usize> Chain<N> {
    /// The chain of N sections for rod lengths l_1..l_{N+1} and D-H joint angles
    /// q_1..q_{N+1} (rad): N + 1 joints each, index 0 the turret (unused in plane).
    pub fn of_sections(length: &[f64], pose: &[f64]) -> Chain<N> {
        assert!(
            length.len() == N + 1 && pose.len() == N + 1,
            "a chain of {N} sections takes {} rod lengths and joint angles, not {} and {}",
            N + 1,
            length.len(),
            pose.len()
        );
        let mut elevation = [0.0; N];
        let mut phi = 0.0;
        for i in 0..N {
            phi += pose[i + 1];
            elevation[i] = phi;
        }
        let mut l = [0.0; N];
        l.copy_from_slice(&length[1..]);
        let levers = std::array::from_fn(|i| {
            let (s, c) = elevation[i].sin_cos();
            [-l[i] * s, l[i] * c]
        });
        Chain {
            length: l,
            elevation,
            levers,
        }
    }

    /// Section lengths l_2..l_{N+1} (m).
    pub fn length(&self) -> &[f64; N] {
        &self.length
    }

    /// Absolute elevations φ_2..φ_{N+1} (rad), positive above the horizontal.
    pub fn elevation(&self) -> &[f64; N] {
        &self.elevation
    }

    /// ∂p/∂θ_i = l_i (−sin φ_i, cos φ_i): velocity of a point beyond section i per unit θ_i'.
    fn lever(&self, i: usize) -> [f64; 2] {
        self.levers[i]
    }

    /// Jacobian (2 × N, rows x and z) of the bend at joint `j` (2..=N+1) with respect to θ.
    pub fn bend_jacobian(&self, j: usize) -> Mat<2, N> {
        assert!(
            (2..=N + 1).contains(&j),
            "bend joint {j} out of 2..={}",
            N + 1
        );
        let mut jac = Mat::<2, N>::zeros();
        for i in 0..(j - 2) {
            let [x, z] = self.lever(i);
            jac[(0, i)] = x;
            jac[(1, i)] = z;
        }
        jac
    }

    /// Generalised force matrix G (N × N: one force channel per bend, joints 2..N+1):
    /// column b is τ per unit force magnitude at the bend of joint b+2 along the direction
    /// (dir_x, dir_z): τ = Σ_b G[:, b] F_b.
    pub fn force_map(&self, directions: &[[f64; 2]; N]) -> Mat<N, N> {
        // the bend of joint b + 2 moves with sections 2..b + 1: G[i, b] = lever(i) · dir_b, i < b
        Mat::<N, N>::from_fn(|i, b| {
            let ([x, z], [dx, dz]) = (self.lever(i), directions[b]);
            if i < b {
                x * dx + z * dz
            } else {
                0.0
            }
        })
    }

    /// Gradient of the tip's vertical position with respect to θ (m/rad):
    /// δz_tip = Σ_i l_i cos φ_i θ_i (linearised kinematics).
    pub fn tip_vertical_gradient(&self) -> Vector<N> {
        Vector::from_fn(|i, _| self.lever(i)[1])
    }

    /// The elevations (rad) of the turret (vertical, π/2) and of sections 2..N+1 at the
    /// pose: the PipelineForce model's `section_angle[1..]` for the Boom at rest (the Boom
    /// FMU outputs them in degrees, rotations added).
    pub fn section_angles(&self) -> Vec<f64> {
        std::iter::once(std::f64::consts::FRAC_PI_2)
            .chain(self.elevation)
            .collect()
    }

    /// Mass beyond the start of each section that its weight lever sees (kg):
    /// μ'_i = ½ m_i + Σ_{r>i} m_r (the centre of section i, and every distal section whole).
    pub fn weight_levers(mass: &[f64; N]) -> [f64; N] {
        std::array::from_fn(|i| 0.5 * mass[i] + mass[i + 1..].iter().sum::<f64>())
    }

    /// Generalised gravity force at the pose (N·m), τ_g,i = −∂V/∂θ_i = −g μ'_i l_i cos φ_i:
    /// the static load that the cylinders hold at the loaded pose (V = Σ_r m_r g z_r).
    pub fn gravity_load(&self, mass: &[f64; N]) -> Vector<N> {
        let mu = Chain::weight_levers(mass);
        Vector::from_fn(|i, _| -GRAVITY * mu[i] * self.length[i] * self.elevation[i].cos())
    }

    /// Geometric stiffness of gravity about the pose (N·m/rad), diagonal in the absolute
    /// coordinates: ∂²V/∂θ_i² = −g μ'_i l_i sin φ_i. Negative (softening) for a section that
    /// points up, positive for one that hangs down.
    pub fn gravity_stiffness(&self, mass: &[f64; N]) -> Vector<N> {
        let mu = Chain::weight_levers(mass);
        Vector::from_fn(|i, _| -GRAVITY * mu[i] * self.length[i] * self.elevation[i].sin())
    }

    /// Consistent mass matrix (kg·m²) of uniform rods: Σ_i m_i J_ciᵀ J_ci + diag(m_i l_i²/12),
    /// J_ci the Jacobian of the centre of section i (full lever for proximal sections, half
    /// for its own). Diagonal: ⅓ m_i l_i² + l_i² Σ_{k>i} m_k; off-diagonal coupling through
    /// cos(φ_i − φ_j).
    pub fn consistent_mass(&self, mass: &[f64; N]) -> Mat<N, N> {
        let mut m = Mat::<N, N>::zeros();
        for rod in 0..N {
            let mut jc = Mat::<2, N>::zeros();
            for i in 0..=rod {
                let [x, z] = self.lever(i);
                let share = if i == rod { 0.5 } else { 1.0 };
                jc[(0, i)] = share * x;
                jc[(1, i)] = share * z;
            }
            m += jc.transpose() * jc * mass[rod];
            m[(rod, rod)] += mass[rod] * self.length[rod].powi(2) / 12.0;
        }
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::BoomParams;

    fn pose_q(p: &BoomParams) -> [f64; DOF] {
        let mut q = [0.0; DOF];
        q.copy_from_slice(&p.pose[1..]);
        q
    }

    fn lengths(p: &BoomParams) -> [f64; DOF] {
        let mut l = [0.0; DOF];
        l.copy_from_slice(&p.length[1..]);
        l
    }

    /// Joint angles from absolute deviations: q_j = q0_j + θ_j − θ_{j−1}.
    fn q_of_theta(q0: &[f64; DOF], theta: &[f64; DOF]) -> [f64; DOF] {
        let mut q = *q0;
        for j in 0..DOF {
            q[j] += theta[j] - if j > 0 { theta[j - 1] } else { 0.0 };
        }
        q
    }

    /// Centres of the sections from D-H frame origins at deviation θ.
    fn centres(p: &BoomParams, theta: &[f64; DOF]) -> [[f64; 2]; DOF] {
        let o = frame_origins(
            &q_of_theta(&pose_q(p), theta),
            &lengths(p),
            &[-0.6, -0.3, 0.335, -0.235, 0.065, 0.01],
        );
        let mut c = [[0.0; 2]; DOF];
        for i in 0..DOF {
            c[i] = [(o[i][0] + o[i + 1][0]) / 2.0, (o[i][1] + o[i + 1][1]) / 2.0];
        }
        c
    }

    #[test]
    fn frame_origins_follow_the_elevations() {
        let p = BoomParams::defaults();
        let chain = Chain::new(&p.length, &p.pose);
        let o = frame_origins(&pose_q(&p), &lengths(&p), &[0.1; DOF]);
        let (mut x, mut z) = (0.0, 0.0);
        for i in 0..DOF {
            x += chain.length[i] * chain.elevation[i].cos();
            z += chain.length[i] * chain.elevation[i].sin();
            assert!((o[i + 1][0] - x).abs() < 1e-12 && (o[i + 1][1] - z).abs() < 1e-12);
        }
    }

    #[test]
    fn consistent_mass_equals_kinetic_energy_of_dh_chain() {
        // M_ij from central differences of the D-H centre positions (independent of the
        // analytic levers): T = ½ θ'ᵀ M θ' with v_c = ∂c/∂θ θ'.
        let p = BoomParams::defaults();
        let chain = Chain::new(&p.length, &p.pose);
        let mut m_rods = [0.0; DOF];
        m_rods.copy_from_slice(&p.mass[1..]);
        let analytic = chain.consistent_mass(&m_rods);
        let eps = 1e-6;
        let mut jac = vec![[[0.0; 2]; DOF]; DOF]; // jac[dof][rod] = ∂c_rod/∂θ_dof
        for k in 0..DOF {
            let mut tp = [0.0; DOF];
            let mut tm = [0.0; DOF];
            tp[k] = eps;
            tm[k] = -eps;
            let (cp, cm) = (centres(&p, &tp), centres(&p, &tm));
            for r in 0..DOF {
                jac[k][r] = [
                    (cp[r][0] - cm[r][0]) / (2.0 * eps),
                    (cp[r][1] - cm[r][1]) / (2.0 * eps),
                ];
            }
        }
        for i in 0..DOF {
            for j in 0..DOF {
                let mut mij: f64 = (0..DOF)
                    .map(|r| {
                        m_rods[r] * (jac[i][r][0] * jac[j][r][0] + jac[i][r][1] * jac[j][r][1])
                    })
                    .sum();
                if i == j {
                    mij += m_rods[i] * chain.length[i].powi(2) / 12.0;
                }
                let scale = analytic[(i, i)].max(analytic[(j, j)]);
                assert!(
                    (mij - analytic[(i, j)]).abs() < 1e-6 * scale,
                    "M[{i}][{j}]: {mij} vs {}",
                    analytic[(i, j)]
                );
            }
        }
    }

    #[test]
    fn force_map_is_virtual_work_of_the_dh_bend_points() {
        let p = BoomParams::defaults();
        let chain = Chain::new(&p.length, &p.pose);
        let dirs = [
            [0.6, 0.8],
            [0.0, 1.0],
            [-0.8, 0.6],
            [1.0, 0.0],
            [0.28, -0.96],
            [0.0, -1.0],
        ];
        let g = chain.force_map(&dirs);
        let eps = 1e-6;
        for k in 0..DOF {
            let mut tp = [0.0; DOF];
            let mut tm = [0.0; DOF];
            tp[k] = eps;
            tm[k] = -eps;
            let l = lengths(&p);
            let lat = [0.0; DOF];
            let op = frame_origins(&q_of_theta(&pose_q(&p), &tp), &l, &lat);
            let om = frame_origins(&q_of_theta(&pose_q(&p), &tm), &l, &lat);
            for b in 0..6 {
                // bend of joint b+2 = frame origin index b (joint 2 at the origin)
                let dx = (op[b][0] - om[b][0]) / (2.0 * eps);
                let dz = (op[b][1] - om[b][1]) / (2.0 * eps);
                let work = dx * dirs[b][0] + dz * dirs[b][1];
                assert!(
                    (work - g[(k, b)]).abs() < 1e-6,
                    "G[{k}][{b}] {} vs δW {work}",
                    g[(k, b)]
                );
            }
        }
        assert_eq!(
            g.column(0).norm(),
            0.0,
            "bend of joint 2 is on the turret pin"
        );
    }

    #[test]
    fn gravity_load_and_stiffness_are_derivatives_of_the_dh_potential() {
        // V(θ) = g Σ_r m_r z_r with the centres from chained D-H transforms (independent of
        // the lever formulas): τ_g = −∇V and K_g = ∇²V at the pose, by central differences
        let p = BoomParams::defaults();
        let chain = Chain::new(&p.length, &p.pose);
        let m = p.section_masses();
        let potential = |theta: &[f64; DOF]| -> f64 {
            let c = centres(&p, theta);
            (0..DOF).map(|r| m[r] * GRAVITY * c[r][1]).sum()
        };
        let (tau, kg) = (chain.gravity_load(&m), chain.gravity_stiffness(&m));
        let eps = 1e-4;
        for i in 0..DOF {
            let mut tp = [0.0; DOF];
            let mut tm = [0.0; DOF];
            tp[i] = eps;
            tm[i] = -eps;
            let grad = (potential(&tp) - potential(&tm)) / (2.0 * eps);
            assert!((-grad - tau[i]).abs() < 1e-6 * tau.abs().max(), "τ_g[{i}]");
            let hess =
                (potential(&tp) - 2.0 * potential(&[0.0; DOF]) + potential(&tm)) / eps.powi(2);
            assert!(
                (hess - kg[i]).abs() < 1e-4 * kg.abs().max(),
                "K_g[{i}]: {hess} vs {}",
                kg[i]
            );
            for j in 0..DOF {
                if i != j {
                    // off-diagonal: absolute coordinates decouple the weight levers
                    let mut tpp = [0.0; DOF];
                    tpp[i] = eps;
                    tpp[j] = eps;
                    let mut tpm = tpp;
                    tpm[j] = -eps;
                    let mut tmp = tpp;
                    tmp[i] = -eps;
                    let mut tmm = tpm;
                    tmm[i] = -eps;
                    let mixed = (potential(&tpp) - potential(&tpm) - potential(&tmp)
                        + potential(&tmm))
                        / (4.0 * eps * eps);
                    assert!(
                        mixed.abs() < 1e-4 * kg.abs().max(),
                        "K_g[{i}][{j}] = {mixed}"
                    );
                }
            }
        }
    }

    #[test]
    fn diagonal_of_consistent_mass_includes_distal_rods() {
        let p = BoomParams::defaults();
        let chain = Chain::new(&p.length, &p.pose);
        let mut m = [0.0; DOF];
        m.copy_from_slice(&p.mass[1..]);
        let mc = chain.consistent_mass(&m);
        for i in 0..DOF {
            let distal: f64 = m[i + 1..].iter().sum();
            let want = m[i] * chain.length[i].powi(2) / 3.0 + chain.length[i].powi(2) * distal;
            assert!((mc[(i, i)] - want).abs() < 1e-9 * want);
        }
    }
}
