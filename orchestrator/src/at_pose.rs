//! The boom at its working pose, for any number of sections N (3 to 7): its section
//! angles, its modes, the stiffness margin, the self-weight and the mass-damping α, from the
//! Boom model's chain and structure (M, C, K) — what the study's modal table, self-weight
//! rows, budget, envelope points and per-stroke bound read. The one place the orchestrator
//! builds a chain or a structure of a run-time count.

use crate::error::{Error, Result};
use boom_model::kinematics::Chain;
use boom_model::params::BoomParams;
use boom_model::structure::{Mode, Structure};

/// The error of a section count the models do not take (3 to 7 do).
pub fn no_such_boom(sections: usize) -> Error {
    Error::Model(format!(
        "a boom of {sections} sections: the models take 3 to 7"
    ))
}

/// The elevations (rad) of the turret (π/2) and of sections 2..N+1 at the pose of
/// `params`: the PipelineForce's `section_angle[1..=N+1]` for the Boom at rest
/// ([`Chain::section_angles`]).
pub fn section_angles(params: &BoomParams) -> Result<Vec<f64>> {
    model_params::for_sections!(params.sections(),
        N => Ok(Chain::<N>::of_sections(&params.length, &params.pose).section_angles()),
        n => Err(no_such_boom(n)))
}

/// The damped modes (N, ascending) of the Boom of `params` at its pose, or why the boom
/// cannot hold it: [`Structure::modes`] (NaN where the eigenvalues cannot be computed) or,
/// `checked`, [`Structure::try_modes`] (an error there).
pub fn modes(params: &BoomParams, checked: bool) -> std::result::Result<Vec<Mode>, String> {
    fn of<const N: usize>(p: &BoomParams, checked: bool) -> std::result::Result<Vec<Mode>, String> {
        let structure = Structure::<N>::new(p, &Chain::<N>::of_sections(&p.length, &p.pose))?;
        Ok(if checked {
            structure.try_modes()?.to_vec()
        } else {
            structure.modes().to_vec()
        })
    }
    model_params::for_sections!(params.sections(), N => of::<N>(params, checked),
        n => Err(no_such_boom(n).to_string()))
}

/// The boom of some parameters at their pose.
#[derive(Debug, Clone, PartialEq)]
pub struct AtPose {
    /// The damped modes (N, by ascending frequency).
    pub modes: Vec<Mode>,
    /// Smallest eigenvalue of K + K_g (N·m/rad).
    pub stiffness_min: f64,
    /// Self-weight: section rotations, joint rotations (rad) and moments about the joints
    /// 2..N+1 (N·m), N each.
    pub self_weight: [Vec<f64>; 3],
    /// The α of C = α M in use (1/s; 0 with joint dampers).
    pub mass_damping_alpha: f64,
}

impl AtPose {
    /// The boom of `params` at its pose; an error if it cannot hold it.
    pub fn of(params: &BoomParams) -> Result<AtPose> {
        fn of<const N: usize>(params: &BoomParams) -> Result<AtPose> {
            let chain = Chain::<N>::of_sections(&params.length, &params.pose);
            let structure = Structure::<N>::new(params, &chain).map_err(Error::Model)?;
            Ok(AtPose {
                modes: structure.modes().to_vec(),
                stiffness_min: structure.stiffness_min_eigenvalue(),
                self_weight: structure
                    .self_weight(&chain, &params.section_masses::<N>())
                    .map(|row| row.to_vec()),
                mass_damping_alpha: structure.mass_damping_alpha,
            })
        }
        model_params::for_sections!(params.sections(), N => of::<N>(params),
            n => Err(no_such_boom(n)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The six-section boom through the dispatch is the six-section structure's, to the bit.
    #[test]
    fn the_paper_boom_is_the_six_section_structure() {
        let p = BoomParams::defaults();
        let at = AtPose::of(&p).unwrap();
        let s = Structure::new(&p, &Chain::new(&p.length, &p.pose)).unwrap();
        assert_eq!(at.modes, s.modes().to_vec());
        assert_eq!(at.stiffness_min, s.stiffness_min_eigenvalue());
        assert_eq!(at.mass_damping_alpha, s.mass_damping_alpha);
    }

    /// A boom of another count is refused with the counts the models take.
    #[test]
    fn a_count_beyond_the_models_is_named() {
        assert!(no_such_boom(8).to_string().contains("8 sections"));
    }
}
