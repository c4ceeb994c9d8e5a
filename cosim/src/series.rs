//! A time series of named columns on a run's communication grid, recorded from a
//! [`Simulation`] at each communication point and written as CSV.

use crate::error::{Error, Result};
use crate::master::Simulation;
use crate::recording::SamplePlan;

/// Time series of named columns on the communication grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Column names (`component.variable`).
    pub headers: Vec<String>,
    /// Communication points (s).
    pub times: Vec<f64>,
    /// rows[k][c]: column c at times[k].
    pub rows: Vec<Vec<f64>>,
}

impl Series {
    /// An empty series of these columns.
    pub fn new(headers: Vec<String>) -> Series {
        Series {
            headers,
            times: vec![],
            rows: vec![],
        }
    }

    /// Appends the values at time `t` that `plan` reads (made for this series' columns).
    pub fn record(&mut self, t: f64, sim: &mut Simulation, plan: &SamplePlan) -> Result<()> {
        let mut row = Vec::with_capacity(self.headers.len());
        sim.sample_with(plan, &mut row)?;
        self.times.push(t);
        self.rows.push(row);
        Ok(())
    }

    /// CSV text with a `time` column.
    pub fn to_csv(&self) -> String {
        let rows: Vec<(f64, Vec<f64>)> = self
            .times
            .iter()
            .copied()
            .zip(self.rows.iter().cloned())
            .collect();
        crate::output::csv(&self.headers, &rows)
    }

    /// Column index by name.
    pub fn col(&self, name: &str) -> Result<usize> {
        self.headers
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| Error::Variable(format!("no output {name} among the recorded columns")))
    }
}
