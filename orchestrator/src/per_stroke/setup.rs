//! What the per-stroke bound is computed for: which ranges vary per stroke ([`Varying`]),
//! the two models' parameters at the pose ([`Setup`]), and one stroke of an attaining
//! sequence ([`StrokeChoice`]).

use crate::at_pose::{no_such_boom, section_angles};
use crate::error::{Error, Result};
use crate::worst_case::boom_params;
use boom_model::impulse::{held_response_of, ModalResponse};
use boom_model::params::BoomParams;
use cosim::fmu_cache::FmuCache;
use cosim::settings::Setting;
use cosim::ssp::SystemSpec;
use pipeline_force_model::params::{ForceModel, PipelineParams};

/// The most outputs of a boom: rods 2..N+1 and the tip of the most sections the models take.
const MOST_OUTPUTS: usize = *model_params::SECTION_COUNTS.end() + 1;

/// The held responses in modal form of a boom of any section count N: its N + 1 outputs
/// (rods 2..N+1, then the tip) first, the coefficients of the others zero.
pub(super) type Modal = ModalResponse<MOST_OUTPUTS>;

/// The parameters that vary per stroke by default (`--per-stroke`).
pub const DEFAULT_VARYING: &str = "changeover_time,flow_stall";

/// The tail of the steady sum: past strokes are summed until what is left is below this
/// fraction of the bound.
pub const TAIL: f64 = 1e-9;

/// Which of the pump box's parameters vary from stroke to stroke: the changeover time and
/// the flow stall always, the density when `density`; the others are fixed for the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Varying {
    /// The density varies per stroke too.
    pub density: bool,
}

impl Varying {
    /// `--per-stroke NAMES` (comma-separated range names of the PipelineForce): None for
    /// `none`. Names that would make a stroke's load depend on its neighbours', or the
    /// strokes' maxima on each other, are refused with the reason.
    pub fn parse(text: &str) -> Result<Option<Varying>> {
        let names: Vec<&str> = text
            .split(',')
            .map(str::trim)
            .filter(|n| !n.is_empty())
            .collect();
        if names == ["none"] {
            return Ok(None);
        }
        let mut density = false;
        let (mut changeover, mut stall) = (false, false);
        for n in &names {
            match *n {
                "changeover_time" => changeover = true,
                "flow_stall" => stall = true,
                "density" => density = true,
                "flow" => return Err(Error::Input(
                    "--per-stroke flow: the mean flow cannot vary from stroke to stroke here: a flow that changes between strokes accelerates the whole line between them, a load that depends on two neighbouring strokes, which the separable bound does not cover; it is fixed for the run, anywhere in its range".into(),
                )),
                "p_outlet" | "friction" => {
                    return Err(Error::Input(format!(
                        "--per-stroke {n}: {n} does not enter the section load (force_model = 0): varying it per stroke changes nothing"
                    )))
                }
                other => {
                    return Err(Error::Input(format!(
                        "--per-stroke {other}: not a range of the PipelineForce's load (known: changeover_time, flow_stall, density; flow is refused; `none` for no per-stroke bound)"
                    )))
                }
            }
        }
        if !(changeover && stall) {
            return Err(Error::Input(format!(
                "--per-stroke {text}: changeover_time and flow_stall vary per stroke together: the stall's factor s/(1 − s t_c/(2T)) joins them in every stroke, so one fixed for the run while the other varies would make the strokes' maxima depend on each other (not separable)"
            )));
        }
        Ok(Some(Varying { density }))
    }

    /// The names as `--per-stroke` takes them.
    pub fn argument(&self) -> &'static str {
        if self.density {
            "changeover_time,flow_stall,density"
        } else {
            DEFAULT_VARYING
        }
    }

    /// The names that vary per stroke, as the report states them.
    pub fn names(&self) -> &'static str {
        if self.density {
            "changeover time, flow stall and density"
        } else {
            "changeover time and flow stall"
        }
    }

    /// The names fixed for the run.
    pub fn per_run(&self) -> &'static str {
        if self.density {
            "mean flow"
        } else {
            "density and mean flow"
        }
    }
}

/// One stroke of an attaining sequence.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StrokeChoice {
    /// From rest: the stroke's index from the start (stroke k is [kT, (k+1)T)); in steady
    /// pumping: how many strokes before the current one (0: the current stroke).
    pub stroke: usize,
    /// Its changeover time (s).
    pub changeover: f64,
    /// Its flow stall.
    pub flow_stall: f64,
    /// Its density (kg/m³): the run's unless the density varies per stroke.
    pub density: f64,
}

/// Everything the bound needs: the two models' parameters at the pose.
#[derive(Debug, Clone)]
pub struct Setup {
    /// The Boom's parameters.
    pub boom: BoomParams,
    /// The PipelineForce's parameters.
    pub pf: PipelineParams,
    /// What varies per stroke.
    pub varying: Varying,
    /// Directions of the forces at the pose (the section axes): unit (x, z) per bend,
    /// bends 2..N+1.
    pub directions: Vec<[f64; 2]>,
}

impl Setup {
    /// From the two components' settings; an error names why there is no per-stroke bound
    /// (a force table, or the elbow load model).
    pub fn new(boom: BoomParams, pf: PipelineParams, varying: Varying) -> Result<Setup> {
        if let Some(why) = Setup::not_applicable(&pf) {
            return Err(Error::Input(why));
        }
        let sections = boom.sections();
        if pf.pipe.length.len() != sections {
            return Err(Error::Input(format!(
                "the per-stroke bound: the PipelineForce's pipe has {} sections, the Boom {sections}",
                pf.pipe.length.len()
            )));
        }
        let elevation = section_angles(&boom)?;
        let directions = (0..sections)
            .map(|b| {
                let psi = elevation[b + 1];
                [psi.cos(), psi.sin()]
            })
            .collect();
        Ok(Setup {
            boom,
            pf,
            varying,
            directions,
        })
    }

    /// Why the PipelineForce of `pf` has no per-stroke bound (a force table, or the elbow
    /// load model), if it has none.
    pub fn not_applicable(pf: &PipelineParams) -> Option<String> {
        if !pf.force_table.is_empty() {
            Some("no per-stroke bound with a force table: the table is the load, there are no stroke parameters".into())
        } else if pf.force_model != ForceModel::Section {
            Some("no per-stroke bound with force_model = 1 (the elbow thrust): its changeover is known, there is nothing to vary per stroke".into())
        } else {
            None
        }
    }

    /// The study's: the system's `boom` and `pf` settings with `overrides`.
    pub fn of_study(
        spec: &SystemSpec,
        cache: &FmuCache,
        overrides: &[Setting],
        varying: Varying,
    ) -> Result<Setup> {
        let boom = boom_params(spec, cache, overrides)?;
        Setup::new(
            boom,
            crate::worst_case::pf_params(spec, cache, overrides)?,
            varying,
        )
    }

    /// The boom's number of sections N: the outputs are rods 2..N+1 (0..N) and the tip (N).
    pub fn sections(&self) -> usize {
        self.boom.sections()
    }

    /// The directions as the N-section models take them.
    fn directions_of<const N: usize>(&self) -> Result<[[f64; 2]; N]> {
        self.directions.as_slice().try_into().map_err(|_| {
            Error::Input(format!(
                "{} force directions on a boom of {N} sections",
                self.directions.len()
            ))
        })
    }

    /// The output responses h(j), j = 1..=count, to the load shape l (the PipelineForce's
    /// section lengths, N per unit of −ρ q̄ s_q') held over one step of `step` s: N + 1
    /// values per lag (rods 2..N+1, then the tip), lag after lag.
    pub(super) fn responses(&self, step: f64, count: usize) -> Result<Vec<f64>> {
        model_params::for_sections!(self.sections(),
            N => {
                const Z: usize = 3 * N;
                const O: usize = N + 1;
                let directions = self.directions_of::<N>()?;
                held_response_of::<N, Z, O>(
                    &self.boom,
                    step,
                    &directions,
                    &self.pf.pipe.length,
                    count,
                )
                .map(Vec::into_flattened)
                .map_err(Error::Model)
            },
            n => Err(no_such_boom(n)))
    }

    /// The modal form of the responses at `step`, fitted to `direct` (of
    /// [`Setup::responses`] at that step), the outputs beyond N + 1 zero; an error if the
    /// map's modes cannot be computed.
    pub(super) fn modal(&self, step: f64, direct: &[f64]) -> Result<Modal> {
        model_params::for_sections!(self.sections(),
            N => {
                const Z: usize = 3 * N;
                const O: usize = N + 1;
                let directions = self.directions_of::<N>()?;
                let (direct, _) = direct.as_chunks::<O>();
                ModalResponse::<O>::fit_of::<N, Z>(&self.boom, step, &directions, direct)
                    .map(|m| Modal {
                        z: m.z,
                        beta: m
                            .beta
                            .iter()
                            .map(|b| std::array::from_fn(|o| b.get(o).copied().unwrap_or_default()))
                            .collect(),
                        fit_error: m.fit_error,
                        checked: m.checked,
                    })
                    .map_err(Error::Model)
            },
            n => Err(no_such_boom(n)))
    }

    /// The slowest decay rate of the Boom's modes at the pose, min ζω (1/s).
    pub(super) fn slowest_decay(&self) -> Result<f64> {
        Ok(crate::at_pose::modes(&self.boom, false)
            .map_err(Error::Model)?
            .iter()
            .map(|m| m.damping * 2.0 * std::f64::consts::PI * m.frequency)
            .fold(f64::INFINITY, f64::min))
    }

    /// The run's range of ρ q̄ (kg/s), or of q̄ alone (m³/s) when the density varies per
    /// stroke: (lower end, upper end), each with its (density, flow).
    pub(super) fn run_factor(&self) -> [(f64, f64, f64); 2] {
        let u = &self.pf.uncertain;
        let (rho, q) = (u.density, u.flow);
        if self.varying.density {
            [(q.lower, f64::NAN, q.lower), (q.upper, f64::NAN, q.upper)]
        } else {
            [
                (rho.lower * q.lower, rho.lower, q.lower),
                (rho.upper * q.upper, rho.upper, q.upper),
            ]
        }
    }
}
