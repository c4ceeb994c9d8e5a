//! The boom model behind the Boom FMU, as a plain Rust library (no FFI): the FMU adapter
//! (`fmu-boom`) and the orchestrator's sweeps call the same code.
//!
//! Linear dynamics about a working pose, `M θ'' + C θ' + K θ = Jᵀ F`, integrated with
//! Newmark-β, with the exact upper and lower bounds of every output over the interval
//! process of the pipe-bend forces (`../shared/design/bounds.md`, section 4).
//!
//! Units: SI throughout (m, kg, s, N, rad); the FMU converts its angle variables to degrees
//! at its boundary.
//!
//! Modules, one concern each: [`params`] (parameters and their checks), [`kinematics`]
//! (planar D-H chain, Jacobians, consistent mass), [`structure`] (M, C, K),
//! [`newmark`] (the integrator), [`bounds`] (the covariance recursion; its dense kernel in
//! `kernel`), [`simulation`] (one run with held inputs), [`steady`] (the periodic steady
//! state), [`sine`] (the offsets' sine), [`impulse`] (the response to one held load),
//! [`worst_case`], [`nonlinear`], [`uncertain`] (a box of structures and the search of a
//! bound over it).

// `!(x > 0.0)` is deliberate throughout: it rejects NaN together with the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// Per-section and per-block quantities live in parallel arrays; indexed loops read as the
// formulas they implement.
#![allow(clippy::needless_range_loop)]

pub mod bounds;
pub mod impulse;
mod kernel;
pub mod kinematics;
pub mod newmark;
pub mod nonlinear;
pub mod params;
pub mod simulation;
pub mod sine;
pub mod steady;
pub mod structure;
#[cfg(test)]
mod test_booms;
pub mod uncertain;
pub mod worst_case;

/// Start values of `modelDescription/Boom.xml`: the model's defaults.
pub mod starts {
    include!(concat!(env!("OUT_DIR"), "/boom_starts.rs"));
}

/// Fixed-size matrix type used throughout (nalgebra, stack-allocated).
pub type Mat<const R: usize, const C: usize> = nalgebra::SMatrix<f64, R, C>;
/// Fixed-size column vector.
pub type Vector<const N: usize> = nalgebra::SVector<f64, N>;

/// Number of in-plane degrees of freedom (joints 2..7; joint 1 is disregarded as in the paper).
pub const DOF: usize = 6;
/// Number of force channels (pipe bends at joints 2..7).
pub const BENDS: usize = 6;
