//! The boom's discrete-element excitation (`boomsim dem`) with the open engine LIGGGHTS.
//! We do not solve DEM ourselves: this code generates the geometry and the input decks,
//! runs the engine, reads its output and turns it into the product's inputs.
//!
//! Modules: [`material`] (Tables 5–6 as LIGGGHTS properties, deviations stated),
//! [`mesh`] (slump cone and Z-bend pipe as STL), [`engine`] (decks, run folders, progress,
//! engine errors), [`parse`] (thermo, markers, dumps, tables), [`slump`] (virtual slump
//! test and its calibration), [`pipe`] (bend force histories, the force table and the
//! identified interval process), [`command`] (the two commands and their result files),
//! [`error`] (the cases the commands report).
//! The deck bodies are `dem/decks/*.lmp`, embedded in
//! the binary; `dem/decks/README.md` lists their variables and outputs.

// `!(x > 0.0)` is deliberate: it rejects NaN together with the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod command;
pub mod engine;
pub mod error;
pub mod material;
pub mod mesh;
pub mod parse;
pub mod pipe;
pub mod slump;
