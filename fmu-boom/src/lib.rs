//! Boom FMU: the six-section concrete pump truck boom of the paper as an FMI 2.0
//! co-simulation component.
//!
//! Linear dynamics about a working pose, `M θ'' + C θ' + K θ = Jᵀ F`, integrated with
//! Newmark-β, with the exact upper and lower bounds of every output over the interval
//! process of the pipe-bend forces (`../shared/design/bounds.md`, section 4).
//!
//! Units: SI throughout the code (m, kg, s, N, rad); the FMU's angle variables are in
//! degrees and converted at the boundary ([`model`]).
//!
//! Modules, one concern each: [`params`] (parameters and their checks), [`kinematics`]
//! (planar D-H chain, Jacobians, consistent mass), [`structure`] (M, C, K),
//! [`newmark`] (the integrator), [`bounds`] (the covariance recursion), [`simulation`]
//! (one run with held inputs), [`model`] (the FMI adapter).

// `!(x > 0.0)` is deliberate throughout: it rejects NaN together with the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod bounds;
pub mod kinematics;
pub mod model;
pub mod newmark;
pub mod params;
pub mod simulation;
pub mod structure;

/// Names and value references generated from `modelDescription/Boom.xml`.
pub mod variables {
    include!(concat!(env!("OUT_DIR"), "/boom_variables.rs"));
}

/// Fixed-size matrix type used throughout (nalgebra, stack-allocated).
pub type Mat<const R: usize, const C: usize> = nalgebra::SMatrix<f64, R, C>;
/// Fixed-size column vector.
pub type Vector<const N: usize> = nalgebra::SVector<f64, N>;

/// Number of in-plane degrees of freedom (joints 2..7; joint 1 is disregarded as in the paper).
pub const DOF: usize = 6;
/// Number of force channels (pipe bends at joints 2..7).
pub const BENDS: usize = 6;

fmi2_export::export_fmu!(model::BoomModel);
