//! The boom's mass, damping and stiffness matrices (paper section 5.2) in the absolute
//! section coordinates θ_2..θ_7 of [`crate::kinematics`].
//!
//! - K: the chain of joint springs, potential ½ Σ_j k_j (θ_j − θ_{j−1})² with θ_1 ≡ 0:
//!   K = [k2+k3, −k3; −k3, k3+k4, −k4; …; −k7, k7] (N·m/rad).
//! - C: the same chain in c (N·m·s/rad).
//! - M: the paper's diagonal I_j = ⅓ m_j l_j² (kg·m²), or the consistent mass matrix.

use crate::kinematics::Chain;
use crate::params::{BoomParams, MassModel};
use crate::{Mat, DOF};

/// The linear structure M θ'' + C θ' + K θ = τ.
#[derive(Debug, Clone)]
pub struct Structure {
    /// Mass (inertia) matrix, kg·m².
    pub mass: Mat<DOF, DOF>,
    /// Damping matrix, N·m·s/rad.
    pub damping: Mat<DOF, DOF>,
    /// Stiffness matrix, N·m/rad.
    pub stiffness: Mat<DOF, DOF>,
}

/// The tridiagonal chain matrix of joint coefficients x_2..x_7 (x_1 unused).
pub fn chain_matrix(x: &[f64; 7]) -> Mat<DOF, DOF> {
    let mut m = Mat::<DOF, DOF>::zeros();
    for i in 0..DOF {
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

impl Structure {
    /// Builds M, C, K and checks that M and K are positive definite.
    pub fn new(p: &BoomParams, chain: &Chain) -> Result<Structure, String> {
        let mut rods = [0.0; DOF];
        rods.copy_from_slice(&p.mass[1..]);
        let mass = match p.mass_model {
            MassModel::PaperDiagonal => {
                Mat::<DOF, DOF>::from_diagonal(&crate::Vector::<DOF>::from_fn(|i, _| {
                    rods[i] * chain.length[i].powi(2) / 3.0
                }))
            }
            MassModel::Consistent => chain.consistent_mass(&rods),
        };
        let stiffness = chain_matrix(&p.stiffness);
        let damping = chain_matrix(&p.damping);
        if nalgebra::Cholesky::new(stiffness).is_none() {
            return Err(format!(
                "stiffness matrix is not positive definite (k[2..7] = {:?} N.m/rad; every k[2..7] must be > 0)",
                &p.stiffness[1..]
            ));
        }
        if nalgebra::Cholesky::new(mass).is_none() {
            return Err("mass matrix is not positive definite".into());
        }
        Ok(Structure {
            mass,
            damping,
            stiffness,
        })
    }

    /// Undamped natural frequencies (Hz, ascending) from K φ = ω² M φ.
    pub fn natural_frequencies(&self) -> [f64; DOF] {
        let l = nalgebra::Cholesky::new(self.mass)
            .expect("M checked positive definite")
            .l();
        let li = l.try_inverse().expect("triangular factor is invertible");
        let a = li * self.stiffness * li.transpose();
        let mut w: Vec<f64> = nalgebra::SymmetricEigen::new(a)
            .eigenvalues
            .iter()
            .map(|x| x.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
            .collect();
        w.sort_by(f64::total_cmp);
        let mut out = [0.0; DOF];
        out.copy_from_slice(&w);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chain_matrix_is_the_papers() {
        let k = [0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let m = chain_matrix(&k);
        assert_eq!(m[(0, 0)], 3.0);
        assert_eq!(m[(0, 1)], -2.0);
        assert_eq!(m[(4, 4)], 11.0);
        assert_eq!(m[(5, 5)], 6.0);
        assert_eq!(m[(5, 4)], -6.0);
        assert_eq!(m[(0, 2)], 0.0);
    }

    #[test]
    fn paper_case_frequencies_match_paper_data_notes() {
        // paper-data.md: about 0.03, 0.09, 0.13, 0.17, 0.20, 0.30 Hz for the text reading
        let p = BoomParams::defaults();
        let s = Structure::new(&p, &Chain::new(&p.length, &p.pose)).unwrap();
        let f = s.natural_frequencies();
        let want = [0.03, 0.09, 0.13, 0.17, 0.20, 0.30];
        for (g, w) in f.iter().zip(want) {
            assert!((g - w).abs() < 0.006, "{f:?}");
        }
    }

    #[test]
    fn zero_joint_stiffness_is_rejected_by_name() {
        let mut p = BoomParams::defaults();
        p.stiffness[3] = 0.0;
        let err = Structure::new(&p, &Chain::new(&p.length, &p.pose)).unwrap_err();
        assert!(
            err.contains("stiffness matrix is not positive definite"),
            "{err}"
        );
    }
}
