//! A model for the crate's tests: no variables, guid `{toy}` (and a second description, `{toy-4}`), and a step that panics.

use crate::{Context, Description, Experiment, Model, Store, VariableInfo};

/// Steps by panicking.
#[derive(Clone)]
pub struct Toy;

impl Model for Toy {
    const MODEL_IDENTIFIER: &'static str = "Toy";
    const GUID: &'static str = "{toy}";
    fn variables() -> &'static [VariableInfo] {
        &[]
    }
    fn other_descriptions() -> &'static [Description] {
        &[Description {
            guid: "{toy-4}",
            variables: &[],
        }]
    }
    fn new(_: &Context) -> Result<Toy, String> {
        Ok(Toy)
    }
    fn initialize(&mut self, _: &mut Store, _: &Experiment) -> Result<(), String> {
        Ok(())
    }
    fn do_step(&mut self, _: &mut Store, _: f64, _: f64) -> Result<(), String> {
        panic!("the toy broke")
    }
}
