//! Concrete pumped through a Z-bend pipe (the paper's Figure 4): the force-time history on
//! each mesh, the net load on the DEM section (bend 1 + middle + bend 2) against the
//! physics plug inertia, the PipelineForce force table, and the interval process identified
//! from several seeds.
//!
//! Flow (deck `dem/decks/pipe.lmp`): particles are inserted at v̄ in the first
//! `drive_length` of the inlet (aggregate at its share of the demand, mortar at twice
//! its share, so the zone stays full) and every particle is relaxed towards the pump
//! velocity along the local centre-line tangent t: f = m (v(t) − v·t)/τ t, a distributed
//! pressure gradient (the plug is driven along its whole length, as the pressure gradient
//! of a pumped line drives it, not pushed from the inlet against the wall friction of
//! bend 1). v(t) is the PipelineForce pump law v̄ (1 − s w(t)) / (1 − s t_c/2T), w the
//! raised-cosine changeover window of period T and length t_c, s the flow stall.
//! Particles leave through a disk at the outlet end (counted and deleted). After
//! `fill_time` the deck writes `forces.txt` every `force_every` steps for `measure_time`,
//! each row the mean over the preceding `force_every` steps (instantaneous atoms, mass and
//! momentum; cumulative counts).
//!
//! Sign convention: forces are those exerted BY the particles ON each mesh, N, in the
//! frame x horizontal (inlet flow direction), z up; the weight of a resting fill shows as
//! f_z < 0.
//!
//! Mapping to the boom (documented in `dem/decks/README.md`): the force table means
//! what the PipelineForce FMU's `force_model = 0` means, the net load of the concrete in one
//! boom section's pipe, from swivel to swivel, along the section's axis
//! (`pipeline_force_model::section`). Pressure and steady flow give no such load; what is
//! left is the plug inertia −ρ A l a(t), zero mean over a stroke.
//!
//! - The DEM section is bend 1 + the middle straight + bend 2 ([`SECTION_MESHES`]): the
//!   middle straight plays the boom section's straight pipe and the two bends its elbows at
//!   the swivels, so the section resultant holds what a boom section's pipe holds (the
//!   bends' wall forces, which alone are the elbow thrusts of `force_model = 1`, and the
//!   straight's friction). Its axis t = (cos α, sin α) is the middle straight's flow
//!   direction.
//! - Section resultant along t (N), per output interval: the sum of the three meshes'
//!   forces, plus the weight of the concrete in them (m_s g ẑ, with m_s from the deck's
//!   `bend1_mass`, `middle_mass`, `bend2_mass`: a static load held at the loaded pose),
//!   minus the deck's drive on the section's particles (`section_drive_*`). The drive is the
//!   deck's stand-in for the pressure gradient; in a real line the reaction of the pressure
//!   gradient is carried by the pipe wall's tension (N = pA at the couplings), which the
//!   DEM's unconnected meshes lack. Without it the meshes see the wall friction only and
//!   the drive, not the walls, takes the plug inertia. By the particles' momentum balance
//!   the resultant is then −dP_s/dt + the contact forces and momentum fluxes across the two
//!   cuts (at the bends' outer ends, along x): at α = 90° these are normal to t and drop
//!   out of the projection; otherwise they enter with cos α, and the fluxes cancel for an
//!   incompressible plug (ρAv² in = out).
//! - The fluctuation (the resultant less its time mean over the run: the mean is the
//!   static/steady part, not an excitation) is scaled to boom section j by l_j / l_DEM:
//!   plug inertia is proportional to the plug's length. l_DEM = [`section_length`], the
//!   section's extent along t, middle + 2 R_b sin α: the bends' concrete accelerates
//!   along the local tangent, and its inertia projected on t integrates to ρ A a (P4 − P1)·t,
//!   not ρ A a times the centre-line length middle + 2 R_b α. l_j are the PipelineForce
//!   defaults ([`boom_section_lengths`]). The table does not depend on the pose: the FMU
//!   applies force j along section j's axis at the pin of joint j (force_model 0), so it
//!   carries `# force_model = 0`.
//!
//! The bends' forces on their bisectors ([`PipeRun::along_bisector`], `bend_forces.csv`)
//! are information (the elbow load a clamp takes), not the table.

use super::engine::{self, DeckCase, Launch, RunRequest};
use super::error::{Error, Result};
use super::material::Concrete;
use super::mesh::{disk_x, ZBend, SEGMENTS};
use super::parse::Table;
use pipeline_force_model::pump::Pump;
use std::path::{Path, PathBuf};

/// The deck body.
pub const DECK: &str = include_str!("../decks/pipe.lmp");

/// Gravity (m/s²), along −z in the decks.
pub const GRAVITY: f64 = 9.81;

/// Largest accepted fraction of the inserted particles lost through the walls.
pub const MAX_LOST_FRACTION: f64 = 0.01;

/// The D-H joint angles of the Boom FMU's default pose (deg): the start values of its
/// modelDescription (the single source of truth), as the Boom's model library reads them.
pub fn default_pose() -> Vec<f64> {
    use model_params::Parameters;
    let starts = model_params::Starts(boom_model::starts::STARTS);
    (1..=7)
        .map(|i| {
            starts
                .real(&format!("pose[{i}]"))
                .expect("Boom.xml gives every pose start value")
        })
        .collect()
}

/// Turn angles (deg, counter-clockwise positive) of the boom's bends (joints 2..N+1: six
/// for the shipped boom) for D-H joint angles `pose` (deg, N + 1 of them): section
/// elevations ψ_1 = 90° (the vertical turret), ψ_i = Σ_{j=2..i} pose_j, and the bend of
/// joint j turns from ψ_{j−1} to ψ_j.
pub fn boom_turns(pose: &[f64]) -> Vec<f64> {
    let mut elevation = vec![90.0; pose.len()];
    let mut psi = 0.0;
    for i in 1..pose.len() {
        psi += pose[i];
        elevation[i] = psi;
    }
    elevation.windows(2).map(|w| w[1] - w[0]).collect()
}

/// One pipe case.
#[derive(Debug, Clone, PartialEq)]
pub struct PipeCase {
    /// The concrete.
    pub concrete: Concrete,
    /// The pipe.
    pub pipe: ZBend,
    /// Mean pump velocity v̄ (m/s).
    pub v_mean: f64,
    /// Stroke period T (s).
    pub stroke_period: f64,
    /// Changeover time t_c (s).
    pub changeover: f64,
    /// Flow stall s (fraction of the velocity lost mid-changeover).
    pub flow_stall: f64,
    /// Length of the driven inlet zone (m).
    pub drive_length: f64,
    /// Relaxation time of the drive (s).
    pub drive_tau: f64,
    /// Fill time before the measurement (s).
    pub fill_time: f64,
    /// Measurement time (s).
    pub measure_time: f64,
    /// Force output interval (s); the forces are averaged over it.
    pub output_interval: f64,
    /// Time step as a fraction of the Rayleigh time.
    pub dt_fraction: f64,
    /// Thermo output interval (steps).
    pub thermo_every: u64,
}

impl PipeCase {
    /// Refuses non-physical values, naming them.
    pub fn validate(&self) -> Result<()> {
        self.concrete.validate()?;
        self.pipe.validate()?;
        let r_max = self
            .concrete
            .particle_radius(0)
            .max(self.concrete.particle_radius(1));
        if !(self.pipe.radius > 2.0 * r_max) {
            return Err(Error::Input(format!(
                "pipe radius {} m holds no particle of radius {r_max} m",
                self.pipe.radius
            )));
        }
        for (name, v) in [
            ("mean velocity", self.v_mean),
            ("stroke period", self.stroke_period),
            ("drive length", self.drive_length),
            ("drive relaxation time", self.drive_tau),
            ("fill time", self.fill_time),
            ("measurement time", self.measure_time),
            ("output interval", self.output_interval),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(Error::Input(format!("{name} = {v}: must be > 0")));
            }
        }
        if !(self.changeover > 0.0 && self.changeover < self.stroke_period) {
            return Err(Error::Input(format!(
                "changeover time = {} s: must be in (0, stroke period {} s) (the deck's changeover window divides by it)",
                self.changeover, self.stroke_period
            )));
        }
        if !(self.flow_stall >= 0.0 && self.flow_stall < 1.0) {
            return Err(Error::Input(format!(
                "flow stall = {}: must be in [0, 1)",
                self.flow_stall
            )));
        }
        if !(self.drive_length < self.pipe.inlet) {
            return Err(Error::Input(format!(
                "drive length {} m must be shorter than the inlet straight {} m",
                self.drive_length, self.pipe.inlet
            )));
        }
        if self.pipe.angle > std::f64::consts::FRAC_PI_2 + 1e-12 {
            return Err(Error::Input(format!(
                "bend angle = {}°: the pipe deck supports bends up to 90° (it assigns particles to the segments by their x position and their projection on the middle straight, which holds only up to 90°)",
                self.pipe.angle.to_degrees()
            )));
        }
        self.concrete.check_time_step(self.dt())
    }

    /// The force output interval (s): the requested one rounded so that a stroke holds a
    /// whole number of them (the table then repeats with the stroke period exactly).
    pub fn output_interval(&self) -> f64 {
        self.stroke_period / (self.stroke_period / self.output_interval).round().max(1.0)
    }

    /// Steps per output interval: the interval over the largest step allowed by
    /// `dt_fraction` of the Rayleigh time, rounded up.
    pub fn output_steps(&self) -> u64 {
        let dt_max = self.dt_fraction * self.concrete.rayleigh_time();
        ((self.output_interval() / dt_max).ceil() as u64).max(1)
    }

    /// The time step (s): the output interval over [`PipeCase::output_steps`] (at most
    /// `dt_fraction` of the Rayleigh time).
    pub fn dt(&self) -> f64 {
        self.output_interval() / self.output_steps() as f64
    }

    /// Output intervals of the fill and of the measurement (at least one each).
    pub fn phase_intervals(&self) -> [u64; 2] {
        let n = |t: f64| ((t / self.output_interval()).round() as u64).max(1);
        [n(self.fill_time), n(self.measure_time)]
    }

    /// Steps of the fill and measurement phases.
    pub fn phase_steps(&self) -> [u64; 2] {
        let [f, m] = self.phase_intervals();
        [f * self.output_steps(), m * self.output_steps()]
    }

    /// Output intervals per stroke.
    pub fn intervals_per_stroke(&self) -> u64 {
        (self.stroke_period / self.output_interval()).round() as u64
    }

    /// Whether the measurement spans whole strokes (then the table is periodic).
    pub fn measures_whole_strokes(&self) -> bool {
        self.phase_intervals()[1].is_multiple_of(self.intervals_per_stroke())
    }

    /// The pump phase (s) at the start of the measurement: the fill time modulo the
    /// stroke period (the deck's pump clock starts with the fill).
    pub fn measurement_phase(&self) -> f64 {
        (self.phase_intervals()[0] % self.intervals_per_stroke()) as f64 * self.output_interval()
    }

    /// The pump velocity (m/s) at time t, the PipelineForce pump law.
    pub fn pump_velocity(&self, t: f64) -> f64 {
        let (p, c) = (self.stroke_period, self.changeover);
        let tau = t.rem_euclid(p);
        let w = if c <= 0.0 || tau < p - c {
            0.0
        } else {
            0.5 * (1.0 - (std::f64::consts::TAU * (tau - (p - c)) / c).cos())
        };
        self.v_mean * (1.0 - self.flow_stall * w) / (1.0 - self.flow_stall * c / (2.0 * p))
    }

    /// The pump law the deck drives, as the PipelineForce [`Pump`] (stroke period,
    /// changeover, flow stall; `pressure_drop` 0: the deck prescribes the flow only):
    /// [`PipeCase::pump_velocity`] is v̄ times its flow factor.
    pub fn pump(&self) -> Pump {
        Pump {
            stroke_period: self.stroke_period,
            changeover: self.changeover,
            pressure_drop: 0.0,
            flow_stall: self.flow_stall,
        }
    }

    /// The physics plug inertia of the DEM section along its axis (N, positive along the
    /// flow), `pipeline_force_model::section::plug_force` −ρ A l a with ρ = `density`
    /// (kg/m³), A the pipe area, l = [`section_length`] and a the concrete's acceleration
    /// from [`PipeCase::pump`] at the mean velocity v̄, averaged like the DEM rows over
    /// each output interval: the interval ending at measurement time t (s, as
    /// [`PipeRun::time`]) has a = v̄ (s_q(t) − s_q(t − Δ))/Δ on the pump clock.
    pub fn plug_inertia(&self, density: f64, times: &[f64]) -> Vec<f64> {
        let pump = self.pump();
        let dt = self.output_interval();
        let start = self.measurement_phase();
        let area = std::f64::consts::PI * self.pipe.radius * self.pipe.radius;
        let length = section_length(&self.pipe);
        times
            .iter()
            .map(|t| {
                let (b, a) = (start + t, start + t - dt);
                let rate = (pump.at(b).flow - pump.at(a).flow) / dt;
                pipeline_force_model::section::plug_force(density, self.v_mean * area, length, rate)
            })
            .collect()
    }

    /// Particles expected in the full pipe (packing 0.6).
    pub fn expected_particles(&self) -> f64 {
        0.6 * self.pipe.volume() / self.concrete.mean_particle_volume()
    }

    /// The run folder's deck (header + `body`, normally [`DECK`]) and meshes for `seed`.
    pub fn request(&self, name: &str, seed: u64, body: &str) -> RunRequest {
        let z = &self.pipe;
        let mut deck = self.concrete.deck_header(
            "Z-bend pipe (boomsim dem pipe); forces by the particles on each mesh (N).",
            seed,
            self.dt(),
            self.dt_fraction,
        );
        deck.num("pipe_radius", z.radius);
        deck.num("bend_radius", z.bend_radius);
        deck.num("bend_angle", z.angle.to_degrees());
        deck.num("inlet_length", z.inlet);
        deck.num("middle_length", z.middle);
        deck.num("outlet_length", z.outlet);
        let p = z.points();
        for (k, q) in p.iter().enumerate() {
            deck.num(&format!("p{k}x"), q[0]);
            deck.num(&format!("p{k}z"), q[2]);
        }
        let margin = z.radius + 4.0 * self.concrete.particle_radius(0);
        let zmax = p.iter().map(|q| q[2]).fold(0.0, f64::max);
        deck.num("xlo", -margin);
        deck.num("xhi", p[5][0] + margin);
        deck.num("ylo", -margin);
        deck.num("yhi", margin);
        deck.num("zlo", -margin);
        deck.num("zhi", zmax + margin);
        deck.num("v_mean", self.v_mean);
        deck.num("stroke_period", self.stroke_period);
        deck.num("changeover_time", self.changeover);
        deck.num("flow_stall", self.flow_stall);
        deck.num("drive_length", self.drive_length);
        deck.num("drive_tau", self.drive_tau);
        let [fill, measure] = self.phase_steps();
        deck.int("fill_steps", fill);
        deck.int("measure_steps", measure);
        deck.int("force_every", self.output_steps());
        deck.int("thermo_every", self.thermo_every);
        let mut files: Vec<(String, String)> = z
            .segment_meshes(32, 12)
            .iter()
            .zip(SEGMENTS)
            .map(|(m, name)| (format!("{name}.stl"), m.to_stl(name)))
            .collect();
        files.push((
            "outlet_disk.stl".into(),
            // flat, slightly wider than the pipe; the deck moves it upstream by r_agg
            disk_x(p[5], z.radius * 1.02, 32).to_stl("outlet_disk"),
        ));
        RunRequest {
            name: name.into(),
            deck: deck.render(body),
            files,
            total_steps: fill + measure,
        }
    }
}

impl DeckCase for PipeCase {
    fn validate(&self) -> Result<()> {
        PipeCase::validate(self)
    }

    fn request(&self, name: &str, seed: u64, body: &str) -> RunRequest {
        PipeCase::request(self, name, seed, body)
    }
}

/// The measured histories of one run (measurement phase only).
#[derive(Debug, Clone, PartialEq)]
pub struct PipeRun {
    /// Time since the start of the measurement (s).
    pub time: Vec<f64>,
    /// Force (x, z) by the particles on bend 1 and bend 2 (N).
    pub bend: [Vec<[f64; 2]>; 2],
    /// Mass of the particles in bend 1 and bend 2 (kg), at the end of each interval.
    pub bend_mass: [Vec<f64>; 2],
    /// Force (x, z) by the particles on the middle straight (N).
    pub middle: Vec<[f64; 2]>,
    /// Mass of the particles in the middle straight (kg), at the end of each interval.
    pub middle_mass: Vec<f64>,
    /// Drive force (x, z) applied to the particles of the DEM section (bend 1 + middle +
    /// bend 2) (N), part of `drive`.
    pub section_drive: Vec<[f64; 2]>,
    /// Total force (x, z) on all five meshes (N).
    pub walls: Vec<[f64; 2]>,
    /// Particle mass in the domain (kg).
    pub mass: Vec<f64>,
    /// Total momentum (x, z) (kg m/s) at the end of each interval.
    pub momentum: Vec<[f64; 2]>,
    /// Drive force (x, z) applied to the particles (N).
    pub drive: Vec<[f64; 2]>,
    /// Cumulative inserted mass (kg).
    pub inserted_mass: Vec<f64>,
    /// Cumulative mass through the outlet (kg).
    pub outflow_mass: Vec<f64>,
    /// Particles inserted, passed the outlet, present, at the end.
    pub counts: [f64; 3],
}

impl PipeRun {
    /// Reads `forces.txt`.
    pub fn read(path: &Path) -> Result<PipeRun> {
        let t = Table::read(path)?;
        PipeRun::from_table(&t).map_err(|m| super::error::file_error(path, m))
    }

    /// The histories from the table's columns; every row closes one output interval of
    /// the measurement, times are counted from its start.
    pub fn from_table(t: &Table) -> std::result::Result<PipeRun, String> {
        if t.rows.len() < 3 {
            return Err(format!(
                "{} force rows: the measurement needs at least 3",
                t.rows.len()
            ));
        }
        let c = |n: &str| t.column(n);
        let time = c("time")?;
        let t0 = time[0] - (time[1] - time[0]);
        let xz = |name: &str| -> std::result::Result<Vec<[f64; 2]>, String> {
            let (x, z) = (c(&format!("{name}_fx"))?, c(&format!("{name}_fz"))?);
            Ok(x.into_iter().zip(z).map(|(a, b)| [a, b]).collect())
        };
        let mut walls = vec![[0.0; 2]; time.len()];
        for name in SEGMENTS {
            for (w, f) in walls.iter_mut().zip(xz(name)?) {
                w[0] += f[0];
                w[1] += f[1];
            }
        }
        let last =
            |n: &str| -> std::result::Result<f64, String> { Ok(*c(n)?.last().expect("rows")) };
        // the section columns came with the section mapping: an older deck body lacks them
        let newer = |e: String| {
            format!("{e}; the section mapping needs middle_mass and section_drive_fx/fz (written by the current dem/decks/pipe.lmp: update a --deck copy)")
        };
        Ok(PipeRun {
            // times relative to the first output, which closes the first interval
            time: time.iter().map(|x| x - t0).collect(),
            bend: [xz("bend1")?, xz("bend2")?],
            bend_mass: [c("bend1_mass")?, c("bend2_mass")?],
            middle: xz("middle")?,
            middle_mass: c("middle_mass").map_err(newer)?,
            section_drive: xz("section_drive").map_err(newer)?,
            walls,
            mass: c("mass")?,
            momentum: c("px")?
                .into_iter()
                .zip(c("pz")?)
                .map(|(a, b)| [a, b])
                .collect(),
            drive: xz("drive")?,
            inserted_mass: c("inserted_mass")?,
            outflow_mass: c("outflow_mass")?,
            counts: [last("inserted")?, last("outflow")?, last("atoms")?],
        })
    }

    /// Particles lost through the walls: inserted − passed the outlet − present.
    pub fn lost(&self) -> f64 {
        (self.counts[0] - self.counts[1] - self.counts[2]).max(0.0)
    }

    /// The pumping force of bend k (0, 1) on its outward bisector (N): the wall force
    /// less the weight of the concrete in the bend (m_b g downwards, a static load that
    /// would otherwise enter with the sign of the DEM pipe's orientation), projected on
    /// the bisector t_in − t_out.
    pub fn along_bisector(&self, pipe: &ZBend, k: usize) -> Vec<f64> {
        let (a, b) = pipe.bend_directions()[k];
        let d = [a[0] - b[0], a[1] - b[1]];
        let n = d[0].hypot(d[1]);
        self.bend[k]
            .iter()
            .zip(&self.bend_mass[k])
            .map(|(f, m)| (f[0] * d[0] + (f[1] + m * GRAVITY) * d[1]) / n)
            .collect()
    }

    /// The momentum balance of the particles over the measurement, x and z (N): the time
    /// mean of the force on all walls against what the other terms require,
    /// ΣF_walls = F_drive + m g (−ẑ) + J_in − J_out − ΔP/T, with J_in = v̄ Δm_in/T (the
    /// particles are inserted at v̄ along x) and J_out ≈ v̄ Δm_out/T (they leave along x
    /// at about the mean velocity; this neglects the covariance of the pulsating exit
    /// velocity and the outflow rate, a few % of J_out), ΔP the momentum change between the
    /// first and last rows.
    /// Returns ((walls, predicted), scale) per component, the scale being |ΣF_x| for x and
    /// the weight m g for z.
    pub fn balance(&self, v_mean: f64) -> [((f64, f64), f64); 2] {
        let n = self.time.len();
        let span = self.time[n - 1] - self.time[0];
        let mean = |v: &dyn Fn(usize) -> f64| (0..n).map(v).sum::<f64>() / n as f64;
        let dp = |i: usize| (self.momentum[n - 1][i] - self.momentum[0][i]) / span;
        let flux = v_mean
            * ((self.inserted_mass[n - 1] - self.inserted_mass[0])
                - (self.outflow_mass[n - 1] - self.outflow_mass[0]))
            / span;
        let walls_x = mean(&|k| self.walls[k][0]);
        let walls_z = mean(&|k| self.walls[k][1]);
        let weight = GRAVITY * mean(&|k| self.mass[k]);
        let expect_x = mean(&|k| self.drive[k][0]) + flux - dp(0);
        let expect_z = mean(&|k| self.drive[k][1]) - weight - dp(1);
        [
            ((walls_x, expect_x), walls_x.abs()),
            ((walls_z, expect_z), weight),
        ]
    }
}

/// The meshes of the DEM section, in flow order (names as in [`SEGMENTS`]): module doc.
pub const SECTION_MESHES: [&str; 3] = ["bend1", "middle", "bend2"];

/// The DEM section's axis t (x, z): the middle straight's flow direction (cos α, sin α).
pub fn section_axis(pipe: &ZBend) -> [f64; 2] {
    [pipe.angle.cos(), pipe.angle.sin()]
}

/// The DEM section's extent along its axis (m), l_DEM = (P4 − P1)·t = middle + 2 R_b sin α:
/// the length whose plug inertia ρ A l_DEM a equals the section's inertia projected on t
/// (module doc).
pub fn section_length(pipe: &ZBend) -> f64 {
    pipe.middle + 2.0 * pipe.bend_radius * pipe.angle.sin()
}

/// The DEM section's centre-line length (m): middle + 2 R_b α.
pub fn section_centre_line(pipe: &ZBend) -> f64 {
    pipe.middle + 2.0 * pipe.bend_radius * pipe.angle
}

/// The DEM section's inner volume (m³): π r² times its centre-line length (Pappus).
pub fn section_volume(pipe: &ZBend) -> f64 {
    std::f64::consts::PI * pipe.radius * pipe.radius * section_centre_line(pipe)
}

/// The lengths l_2..l_7 (m) of the boom sections' pipes: the PipelineForce defaults
/// (11.85, 9.25, 9, 11.635, 7.31, 4.25 m).
pub fn boom_section_lengths() -> Vec<f64> {
    pipeline_force_model::params::PipelineParams::defaults()
        .pipe
        .length
}

/// The DEM section's load histories (module doc), one value per output interval; forces
/// in N, positive along the axis t (the flow) or along n = (−sin α, cos α).
#[derive(Debug, Clone, PartialEq)]
pub struct SectionSeries {
    /// Net load along t: the three meshes' force plus the weight of the concrete in the
    /// section, minus the drive on its particles.
    pub resultant: Vec<f64>,
    /// `resultant` less its time mean over the run: the excitation the table carries.
    pub fluctuation: Vec<f64>,
    /// The three meshes' force plus the weight, along t, without the drive's share
    /// (information: what the walls alone see).
    pub walls: Vec<f64>,
    /// The drive on the section's particles along t.
    pub drive: Vec<f64>,
    /// The net load across the axis, along n (not carried by the table).
    pub across: Vec<f64>,
    /// Particle mass in the section (kg), at the end of each interval.
    pub mass: Vec<f64>,
}

impl SectionSeries {
    /// The concrete's bulk density in the section (kg/m³): time-mean mass over
    /// [`section_volume`].
    pub fn density(&self, pipe: &ZBend) -> f64 {
        mean(&self.mass) / section_volume(pipe)
    }
}

impl PipeRun {
    /// The DEM section's histories (module doc): meshes bend 1 + middle + bend 2, weight
    /// m_s g ẑ added back, the section's drive subtracted, projected on t and n.
    pub fn section(&self, pipe: &ZBend) -> SectionSeries {
        let t = section_axis(pipe);
        let n = [-t[1], t[0]];
        let dot = |a: [f64; 2], b: [f64; 2]| a[0] * b[0] + a[1] * b[1];
        let mut s = SectionSeries {
            resultant: Vec::new(),
            fluctuation: Vec::new(),
            walls: Vec::new(),
            drive: Vec::new(),
            across: Vec::new(),
            mass: Vec::new(),
        };
        // the deck's columns have equal lengths; a hand-made run is cut to its shortest
        let rows = [
            self.time.len(),
            self.bend[0].len(),
            self.bend[1].len(),
            self.bend_mass[0].len(),
            self.bend_mass[1].len(),
            self.middle.len(),
            self.middle_mass.len(),
            self.section_drive.len(),
        ]
        .into_iter()
        .min()
        .unwrap_or(0);
        for i in 0..rows {
            let m = self.bend_mass[0][i] + self.middle_mass[i] + self.bend_mass[1][i];
            let (b1, mid, b2) = (self.bend[0][i], self.middle[i], self.bend[1][i]);
            let walls = [b1[0] + mid[0] + b2[0], b1[1] + mid[1] + b2[1] + m * GRAVITY];
            let d = self.section_drive[i];
            let net = [walls[0] - d[0], walls[1] - d[1]];
            s.resultant.push(dot(net, t));
            s.walls.push(dot(walls, t));
            s.drive.push(dot(d, t));
            s.across.push(dot(net, n));
            s.mass.push(m);
        }
        s.fluctuation = fluctuation(&s.resultant);
        s
    }
}

/// The mean of `x` (0 for an empty series).
pub fn mean(x: &[f64]) -> f64 {
    if x.is_empty() {
        0.0
    } else {
        x.iter().sum::<f64>() / x.len() as f64
    }
}

/// `x` less its mean.
pub fn fluctuation(x: &[f64]) -> Vec<f64> {
    let m = mean(x);
    x.iter().map(|v| v - m).collect()
}

/// Statistics of a series' fluctuation about its mean (units of the series).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spread {
    /// Largest minus smallest value.
    pub peak_to_peak: f64,
    /// Root mean square of the deviation from the mean.
    pub rms: f64,
}

/// Peak-to-peak and RMS of `x` about its mean (both 0 for an empty series).
pub fn spread(x: &[f64]) -> Spread {
    if x.is_empty() {
        return Spread {
            peak_to_peak: 0.0,
            rms: 0.0,
        };
    }
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let f = fluctuation(x);
    Spread {
        peak_to_peak: hi - lo,
        rms: (f.iter().map(|v| v * v).sum::<f64>() / f.len() as f64).sqrt(),
    }
}

/// The correlation coefficient of two series of equal length (None when either is constant
/// or they are shorter than 2).
pub fn correlation(a: &[f64], b: &[f64]) -> Option<f64> {
    if a.len() != b.len() || a.len() < 2 {
        return None;
    }
    let (fa, fb) = (fluctuation(a), fluctuation(b));
    let sab: f64 = fa.iter().zip(&fb).map(|(x, y)| x * y).sum();
    let saa: f64 = fa.iter().map(|x| x * x).sum();
    let sbb: f64 = fb.iter().map(|x| x * x).sum();
    (saa > 0.0 && sbb > 0.0).then(|| sab / (saa * sbb).sqrt())
}

/// The boom table from the DEM section's fluctuation (N, along the section axis): F_j =
/// fluctuation × l_j / l_DEM for the boom sections' pipe lengths `lengths` (m, one per
/// bend: six for the shipped boom) and the DEM section's `dem_length` (m,
/// [`section_length`]); module doc. Refuses a non-positive or non-finite `dem_length`.
pub fn map_section_to_boom(
    fluctuation: &[f64],
    dem_length: f64,
    lengths: &[f64],
) -> Result<Vec<Vec<f64>>> {
    if !(dem_length > 0.0 && dem_length.is_finite()) {
        return Err(Error::Input(format!(
            "DEM section length l_DEM = {dem_length} m: must be > 0"
        )));
    }
    Ok(fluctuation
        .iter()
        .map(|f| lengths.iter().map(|l| f * l / dem_length).collect())
        .collect())
}

/// Maps the DEM bend histories (along their bisectors) to the boom's bends with the turn
/// angles `turns` (deg, one per bend), the elbow loads of the previous (bend) mapping, kept
/// as information: boom bend j takes the DEM bend turning the same way (bend 1 for
/// φ_j ≥ 0), scaled by sin(|φ_j|/2)/sin(α/2).
pub fn map_to_boom(bisector: &[Vec<f64>; 2], alpha: f64, turns: &[f64]) -> Vec<Vec<f64>> {
    let scale: Vec<(usize, f64)> = turns
        .iter()
        .map(|turn| {
            let k = if *turn >= 0.0 { 0 } else { 1 };
            (
                k,
                (turn.abs().to_radians() / 2.0).sin() / (alpha / 2.0).sin(),
            )
        })
        .collect();
    (0..bisector[0].len())
        .map(|i| scale.iter().map(|(k, x)| bisector[*k][i] * x).collect())
        .collect()
}

/// The interval process identified from several runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Identified {
    /// Runs used.
    pub runs: usize,
    /// Fitted correlation time l (s) of the exponential kernel exp(−|τ|/l).
    pub corr_time: f64,
    /// Mean envelope radius over the mean |midpoint(t)|, over time and the channels: the
    /// run-to-run spread relative to the common signal.
    pub radius_ratio: f64,
    /// Time-mean envelope midpoint of each channel (N).
    pub mean_mid: Vec<f64>,
    /// Time mean of the envelope midpoint's magnitude |midpoint(t)| of each channel (N).
    pub mean_abs_mid: Vec<f64>,
    /// Time-mean envelope radius of each channel (N).
    pub mean_rad: Vec<f64>,
    /// The normalised autocorrelation at lags 0, dt, 2 dt, … to its first zero crossing.
    pub autocorrelation: Vec<f64>,
}

/// Identifies the interval process from `runs`, each a list of channels (the same channels
/// in every run, on the same time grid of spacing `dt`, s): per channel the envelope over
/// runs gives midpoint and radius; the deviations of the runs from their mean over runs,
/// pooled over the channels, give the autocorrelation ρ(τ), and l is the least-squares fit
/// of ln ρ(τ) = −τ/l over the lags before ρ first drops below 0.1.
pub fn identify(runs: &[Vec<Vec<f64>>], dt: f64) -> Result<Identified> {
    let (channels, n) = checked_runs(runs)?;
    let envelope = Envelope::of(runs, channels, n);
    let energy: f64 = envelope.deviations.iter().flatten().map(|x| x * x).sum();
    if !(energy > 0.0) {
        return Err(Error::Results(
            "the runs are identical: no spread to identify (different seeds expected)".into(),
        ));
    }
    let autocorrelation = autocorrelation(&envelope.deviations, n, energy);
    let corr_time = correlation_time(&autocorrelation, dt);
    let Envelope {
        mean_mid,
        mean_abs_mid,
        mean_rad,
        ..
    } = envelope;
    let radius_ratio =
        mean_rad.iter().sum::<f64>() / mean_abs_mid.iter().sum::<f64>().max(f64::MIN_POSITIVE);
    Ok(Identified {
        runs: runs.len(),
        corr_time,
        radius_ratio,
        mean_mid,
        mean_abs_mid,
        mean_rad,
        autocorrelation,
    })
}

/// (channels, samples per run) of `runs`: at least 2 runs of the same channels (at least 1),
/// at least 4 samples.
fn checked_runs(runs: &[Vec<Vec<f64>>]) -> Result<(usize, usize)> {
    if runs.len() < 2 {
        return Err(Error::Input(format!(
            "{} run(s): identifying an interval process needs at least 2 seeds",
            runs.len()
        )));
    }
    let channels = runs[0].len();
    if channels == 0 || runs.iter().any(|r| r.len() != channels) {
        return Err(Error::Results(format!(
            "runs with {} channels: every run needs the same number (at least 1)",
            runs.iter()
                .map(|r| r.len().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    let n = runs
        .iter()
        .flat_map(|r| r.iter().map(Vec::len))
        .min()
        .unwrap_or(0);
    if n < 4 {
        return Err(Error::Results(format!(
            "{n} force samples per run: too few to identify a correlation time"
        )));
    }
    Ok((channels, n))
}

/// The envelope over the runs, channel by channel: the time means of its midpoint, of the
/// midpoint's magnitude and of its radius; and every run's deviation from the runs' mean
/// (channel by channel, run by run).
struct Envelope {
    mean_mid: Vec<f64>,
    mean_abs_mid: Vec<f64>,
    mean_rad: Vec<f64>,
    deviations: Vec<Vec<f64>>,
}

impl Envelope {
    /// The envelope of the first `n` samples of the `channels` channels of `runs`.
    fn of(runs: &[Vec<Vec<f64>>], channels: usize, n: usize) -> Envelope {
        let mut mean_mid = vec![0.0; channels];
        let mut mean_abs_mid = vec![0.0; channels];
        let mut mean_rad = vec![0.0; channels];
        let mut deviations: Vec<Vec<f64>> = Vec::new();
        for k in 0..channels {
            let mut dev = vec![vec![0.0; n]; runs.len()];
            for i in 0..n {
                let values: Vec<f64> = runs.iter().map(|r| r[k][i]).collect();
                let (lo, hi) = values
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                        (a.min(v), b.max(v))
                    });
                mean_mid[k] += (hi + lo) / 2.0 / n as f64;
                mean_abs_mid[k] += ((hi + lo) / 2.0).abs() / n as f64;
                mean_rad[k] += (hi - lo) / 2.0 / n as f64;
                let mean = values.iter().sum::<f64>() / values.len() as f64;
                for (r, v) in values.iter().enumerate() {
                    dev[r][i] = v - mean;
                }
            }
            deviations.extend(dev);
        }
        Envelope {
            mean_mid,
            mean_abs_mid,
            mean_rad,
            deviations,
        }
    }
}

/// The normalised autocorrelation of the pooled `deviations` (`n` samples each, `energy`
/// their sum of squares) at lags up to half the record, stopping at the first zero crossing.
fn autocorrelation(deviations: &[Vec<f64>], n: usize, energy: f64) -> Vec<f64> {
    // lags up to half the record, stopping at the first zero crossing
    let mut autocorrelation = Vec::new();
    for lag in 0..n / 2 {
        let s: f64 = deviations
            .iter()
            .map(|d| (0..n - lag).map(|i| d[i] * d[i + lag]).sum::<f64>())
            .sum();
        // unbiased per lag, normalised by the lag-0 value
        let rho = s / (n - lag) as f64 / (energy / n as f64);
        autocorrelation.push(rho);
        if rho <= 0.0 {
            break;
        }
    }
    autocorrelation
}

/// The correlation time l (s): the least-squares fit of ln ρ(τ) = −τ/l over the lags (of
/// `dt` s) before ρ first drops below 0.1.
fn correlation_time(autocorrelation: &[f64], dt: f64) -> f64 {
    let (mut stt, mut stl) = (0.0, 0.0);
    for (lag, &rho) in autocorrelation.iter().enumerate().skip(1) {
        if rho < 0.1 {
            break;
        }
        let tau = lag as f64 * dt;
        stt += tau * tau;
        stl += tau * rho.ln();
    }
    if stl < 0.0 {
        -stt / stl
    } else {
        // ρ fell below 0.1 within one lag: shorter than the output interval
        dt / (0.1f64.ln().abs())
    }
}

/// One run of a force table: its id, times (s) and the six boom bend forces (N).
#[derive(Debug, Clone, PartialEq)]
pub struct TableRun {
    /// Run id (the seed).
    pub id: u64,
    /// Times (s).
    pub time: Vec<f64>,
    /// F2 … F{N+1} (N), one per bend (F2 … F7 for the shipped boom).
    pub force: Vec<Vec<f64>>,
}

/// The force table in the PipelineForce format: `run,time,F2..F{N+1}` (N; F2..F7 for the
/// shipped boom, N the runs' number of bends), preceded by
/// comment lines (`#`) with the provenance and the identified parameters as
/// `# key = value` lines that `boomsim study --force-table` binds. With `period` (s) each
/// run ends with its first row repeated one period later, so a periodic table (whose
/// period is its own length) repeats with exactly that period.
pub fn force_table_csv(comments: &[String], runs: &[TableRun], period: Option<f64>) -> String {
    let mut s = String::new();
    for c in comments {
        s.push_str(&format!("# {c}\n"));
    }
    let bends = runs
        .first()
        .and_then(|r| r.force.first())
        .map_or(6, Vec::len);
    s.push_str("run,time");
    for j in 2..bends + 2 {
        s.push_str(&format!(",F{j}"));
    }
    s.push('\n');
    for TableRun { id, time, force } in runs {
        let closing = period.map(|p| (time[0] + p, &force[0]));
        for (t, f) in time.iter().copied().zip(force).chain(closing) {
            s.push_str(&format!("{id},{t:?}"));
            for x in f {
                s.push_str(&format!(",{x:?}"));
            }
            s.push('\n');
        }
    }
    s
}

/// Runs one pipe case for `seed` in `parent/NAME`, checks the particle loss (particles
/// that left the box other than through the outlet, and those outside the pipe at the
/// end, at most [`MAX_LOST_FRACTION`] of the inserted ones), and returns
/// the measured histories.
pub fn run_one(
    launch: &Launch,
    case: &PipeCase,
    name: &str,
    seed: u64,
    progress: &(dyn Fn(u64, u64) + Sync),
) -> Result<(PipeRun, PathBuf)> {
    launch.run(case, name, seed, progress, |out| {
        let run = PipeRun::read(&out.dir.join("forces.txt"))?;
        // left the box, plus still in the box but outside the pipe at the end
        let lost = run.lost() + out.text.value("outside").unwrap_or(0.0);
        engine::check_loss(
            lost,
            run.counts[0],
            MAX_LOST_FRACTION,
            "inserted were lost through the pipe wall",
            &out.dir,
        )?;
        Ok(run)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_pose_turns_downwards_at_every_joint() {
        let pose = default_pose();
        assert_eq!(pose, [0.0, 50.0, -30.0, -30.0, -10.0, -25.0, -35.0]);
        let turns = boom_turns(&pose);
        // turret 90° → 50° is a turn of −40°, then the joint angles themselves
        assert_eq!(turns, [-40.0, -30.0, -30.0, -10.0, -25.0, -35.0]);
    }

    #[test]
    fn mapping_scales_by_the_half_angle_sine_and_picks_the_turn_sense() {
        let bis = [vec![100.0, 200.0], vec![-50.0, 10.0]];
        let turns = [90.0, -90.0, -45.0, 0.0, 30.0, -180.0];
        let m = map_to_boom(&bis, std::f64::consts::FRAC_PI_2, &turns);
        let s = |deg: f64| (deg.to_radians() / 2.0).sin() / (45f64.to_radians()).sin();
        assert!((m[0][0] - 100.0).abs() < 1e-12 && (m[1][0] - 200.0).abs() < 1e-12);
        assert!((m[0][1] + 50.0).abs() < 1e-12);
        assert!((m[1][2] - 10.0 * s(45.0)).abs() < 1e-12);
        assert_eq!(m[0][3], 0.0, "a straight joint carries nothing");
        assert!((m[1][4] - 200.0 * s(30.0)).abs() < 1e-12);
        assert!((m[0][5] + 50.0 * 2f64.sqrt()).abs() < 1e-12, "{}", m[0][5]);
    }

    #[test]
    fn bisector_projection_of_a_pure_momentum_force() {
        // a 90° bend: momentum flux Φ in along +x, out along +z: the force on the bend is
        // Φ (t_in − t_out) = Φ (1, −1), magnitude √2 Φ along the bisector; the weight of
        // the concrete in each bend (2 kg, 0.5 kg) is removed first
        let pipe = ZBend {
            radius: 0.06,
            bend_radius: 0.3,
            angle: std::f64::consts::FRAC_PI_2,
            inlet: 0.5,
            middle: 0.5,
            outlet: 0.5,
        };
        let run = PipeRun {
            time: vec![0.0],
            bend: [
                vec![[10.0, -10.0 - 2.0 * GRAVITY]],
                vec![[-10.0, 10.0 - 0.5 * GRAVITY]],
            ],
            bend_mass: [vec![2.0], vec![0.5]],
            middle: vec![[0.0; 2]],
            middle_mass: vec![0.0],
            section_drive: vec![[0.0; 2]],
            walls: vec![[0.0; 2]],
            mass: vec![0.0],
            momentum: vec![[0.0; 2]],
            drive: vec![[0.0; 2]],
            inserted_mass: vec![0.0],
            outflow_mass: vec![0.0],
            counts: [0.0; 3],
        };
        assert!((run.along_bisector(&pipe, 0)[0] - 10.0 * 2f64.sqrt()).abs() < 1e-12);
        // bend 2 turns from +z back to +x: bisector (−1, 1)
        assert!((run.along_bisector(&pipe, 1)[0] - 10.0 * 2f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn identify_recovers_the_correlation_time_of_an_ar1_process() {
        // runs = a common deterministic part + independent AR(1) noise with l = 0.2 s
        use rand::{Rng, SeedableRng};
        let (dt, l, n): (f64, f64, usize) = (0.01, 0.2, 4000);
        let a: f64 = (-dt / l).exp();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let runs: Vec<Vec<Vec<f64>>> = (0..6)
            .map(|_| {
                (0..2)
                    .map(|_| {
                        let mut x: f64 = 0.0;
                        (0..n)
                            .map(|i| {
                                let g: f64 = (0..12).map(|_| rng.gen::<f64>()).sum::<f64>() - 6.0;
                                x = a * x + (1.0 - a * a).sqrt() * g;
                                1000.0 + 100.0 * (i as f64 * dt).sin() + 50.0 * x
                            })
                            .collect()
                    })
                    .collect()
            })
            .collect();
        let id = identify(&runs, dt).unwrap();
        assert!((id.corr_time - l).abs() < 0.1 * l, "{}", id.corr_time);
        assert!((id.autocorrelation[0] - 1.0).abs() < 1e-12);
        assert!(id.mean_mid[0] > 900.0 && id.mean_mid[0] < 1100.0);
        assert!(
            id.radius_ratio > 0.01 && id.radius_ratio < 0.2,
            "{}",
            id.radius_ratio
        );
        assert!(identify(&runs[..1], dt)
            .unwrap_err()
            .to_string()
            .contains("at least 2"));
        let same = vec![runs[0].clone(), runs[0].clone()];
        assert!(identify(&same, dt)
            .unwrap_err()
            .to_string()
            .contains("identical"));
    }

    fn run(id: u64, time: Vec<f64>, force: Vec<[f64; 6]>) -> TableRun {
        let force = force.into_iter().map(Vec::from).collect();
        TableRun { id, time, force }
    }

    #[test]
    fn table_text_round_trips_parameters_and_rows() {
        let text = force_table_csv(
            &[
                "DEM force table".into(),
                "corr_time = 0.35".into(),
                "table_periodic = true".into(),
            ],
            &[
                run(1, vec![0.0, 0.1], vec![[1.0; 6], [2.0; 6]]),
                run(2, vec![0.0], vec![[3.0; 6]]),
            ],
            None,
        );
        assert!(text.contains("\nrun,time,F2,F3,F4,F5,F6,F7\n1,0.0,1.0,1.0"));
        assert_eq!(text.lines().filter(|l| l.starts_with("2,")).count(), 1);
        let periodic = force_table_csv(
            &[],
            &[run(1, vec![0.05, 0.15], vec![[1.0; 6], [2.0; 6]])],
            Some(0.2),
        );
        assert!(
            periodic.ends_with("1,0.15,2.0,2.0,2.0,2.0,2.0,2.0\n1,0.25,1.0,1.0,1.0,1.0,1.0,1.0\n"),
            "{periodic}"
        );
        let p = pipeline_force_model::table::table_parameters(&text);
        assert_eq!(
            p,
            vec![
                ("corr_time".to_string(), "0.35".to_string()),
                ("table_periodic".to_string(), "true".to_string())
            ]
        );
    }

    /// The default pipe case's timing on a small Z-bend of turn `angle_deg`.
    fn case_at(angle_deg: f64) -> PipeCase {
        PipeCase {
            concrete: Concrete::paper(),
            pipe: ZBend {
                radius: 0.0625,
                bend_radius: 0.275,
                angle: angle_deg.to_radians(),
                inlet: 0.5,
                middle: 0.5,
                outlet: 0.3,
            },
            v_mean: 1.2,
            stroke_period: 2.2,
            changeover: 0.25,
            flow_stall: 0.9,
            drive_length: 0.2,
            drive_tau: 0.005,
            fill_time: 1.0,
            measure_time: 2.2,
            output_interval: 0.01,
            dt_fraction: 0.15,
            thermo_every: 1000,
        }
    }

    #[test]
    fn a_table_of_another_boom_has_its_own_bends_and_reads_as_one() {
        let lengths = [10.0, 8.0, 7.5, 4.0];
        let force = map_section_to_boom(&[100.0, -50.0], 2.0, &lengths).unwrap();
        assert_eq!(
            force,
            [
                vec![500.0, 400.0, 375.0, 200.0],
                vec![-250.0, -200.0, -187.5, -100.0]
            ]
        );
        let text = force_table_csv(
            &[],
            &[TableRun {
                id: 1,
                time: vec![0.0, 0.1],
                force,
            }],
            None,
        );
        assert!(
            text.starts_with("run,time,F2,F3,F4,F5\n1,0.0,500.0,400.0,375.0,200.0\n"),
            "{text}"
        );
        let table =
            pipeline_force_model::table::ForceTable::<4>::parse_of(&text, "t", 0.0, false).unwrap();
        assert_eq!(table.run(0).1[1], [-250.0, -200.0, -187.5, -100.0]);
        assert!(
            pipeline_force_model::table::ForceTable::<6>::parse_of(&text, "t", 0.0, false).is_err()
        );
        assert_eq!(
            boom_turns(&[0.0, 50.0, -30.0, -30.0, -35.0]),
            [-40.0, -30.0, -30.0, -35.0]
        );
    }
    #[test]
    fn pump_velocity_has_the_mean_and_the_stall() {
        let case = case_at(90.0);
        let n = 22000;
        let mean: f64 = (0..n)
            .map(|i| case.pump_velocity(2.2 * i as f64 / n as f64))
            .sum::<f64>()
            / n as f64;
        assert!((mean - 1.2).abs() < 1e-6, "{mean}");
        let deepest = case.pump_velocity(2.2 - 0.125);
        assert!((deepest / case.pump_velocity(0.5) - 0.1).abs() < 1e-12);
        assert!(case.validate().is_ok());
        let bad = PipeCase {
            flow_stall: 1.0,
            ..case.clone()
        };
        assert!(bad
            .validate()
            .unwrap_err()
            .to_string()
            .contains("flow stall"));
        let [_, measure] = case.phase_steps();
        assert_eq!(measure % case.output_steps(), 0);
        let req = case.request("r", 1, DECK);
        assert_eq!(req.files.len(), 6);
        assert!(req.deck.contains("variable bend_angle equal 90.0"));
    }

    #[test]
    fn the_pump_is_the_pipeline_force_law_and_the_plug_inertia_its_interval_mean() {
        let case = case_at(90.0);
        let pump = case.pump();
        for k in 0..300 {
            let t = 0.0073 * k as f64;
            let v = case.v_mean * pump.at(t).flow;
            assert!((case.pump_velocity(t) - v).abs() < 1e-12, "t = {t}");
        }
        // the interval mean of −ρ A l v̄ s_q'(t), by the midpoint rule on 1000 sub-steps
        let (rho, dt) = (2100.0, case.output_interval());
        let area = std::f64::consts::PI * 0.0625f64.powi(2);
        let l = section_length(&case.pipe);
        let n = case.intervals_per_stroke() as usize;
        let times: Vec<f64> = (1..=n).map(|i| i as f64 * dt).collect();
        let plug = case.plug_inertia(rho, &times);
        let start = case.measurement_phase();
        for (t, f) in times.iter().zip(&plug) {
            let m = 1000;
            let avg = (0..m)
                .map(|k| {
                    pump.flow_rate_derivative(start + t - dt + (k as f64 + 0.5) * dt / m as f64)
                })
                .sum::<f64>()
                / m as f64;
            let want = -rho * area * l * case.v_mean * avg;
            assert!(
                (f - want).abs() < 1e-5 * (1.0 + want.abs()),
                "t = {t}: {f} vs {want}"
            );
        }
        // zero mean over a stroke, and a deceleration pushes the section forwards
        assert!(mean(&plug).abs() < 1e-9, "{}", mean(&plug));
        assert!(spread(&plug).peak_to_peak > 0.0);
        let deepest = plug.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        assert!(deepest > 0.0);
    }

    #[test]
    fn section_length_is_the_extent_along_the_middle_straight() {
        for deg in [90.0, 60.0, 30.0] {
            let pipe = case_at(deg).pipe;
            let p = pipe.points();
            let t = section_axis(&pipe);
            let along = (p[4][0] - p[1][0]) * t[0] + (p[4][2] - p[1][2]) * t[1];
            assert!((section_length(&pipe) - along).abs() < 1e-12, "{deg}°");
            assert!(section_length(&pipe) < section_centre_line(&pipe));
        }
        let pipe = case_at(90.0).pipe;
        assert!((section_length(&pipe) - (0.5 + 2.0 * 0.275)).abs() < 1e-12);
        assert!((section_centre_line(&pipe) - (0.5 + 0.275 * std::f64::consts::PI)).abs() < 1e-12);
        assert_eq!(
            boom_section_lengths(),
            [11.85, 9.25, 9.0, 11.635, 7.31, 4.25]
        );
    }

    /// A run of one stroke whose section meshes carry `plug` (N along t, split 3 : 5 : 2
    /// over bend 1, middle and bend 2), the weight of a time-varying fill, constant wall
    /// friction and a constant drive on the section (and a constant load across the axis).
    fn synthetic_run(case: &PipeCase, plug: &[f64]) -> PipeRun {
        let t = section_axis(&case.pipe);
        let n = plug.len();
        let time: Vec<f64> = (1..=n).map(|i| i as f64 * case.output_interval()).collect();
        let mass = |k: usize, i: usize| [1.0, 0.8, 1.1][k] * (1.0 + 0.05 * (i as f64).sin());
        let friction = [[3.0, 1.0], [0.5, 4.0], [2.0, -1.0]];
        let share = [0.3, 0.5, 0.2];
        let mesh = |k: usize| -> Vec<[f64; 2]> {
            (0..n)
                .map(|i| {
                    [
                        share[k] * plug[i] * t[0] + friction[k][0],
                        share[k] * plug[i] * t[1] + friction[k][1] - mass(k, i) * GRAVITY,
                    ]
                })
                .collect()
        };
        PipeRun {
            time: time.clone(),
            bend: [mesh(0), mesh(2)],
            bend_mass: [
                (0..n).map(|i| mass(0, i)).collect(),
                (0..n).map(|i| mass(2, i)).collect(),
            ],
            middle: mesh(1),
            middle_mass: (0..n).map(|i| mass(1, i)).collect(),
            section_drive: vec![[4.5, 2.0]; n],
            walls: vec![[0.0; 2]; n],
            mass: vec![3.0; n],
            momentum: vec![[0.0; 2]; n],
            drive: vec![[0.0; 2]; n],
            inserted_mass: vec![0.0; n],
            outflow_mass: vec![0.0; n],
            counts: [0.0; 3],
        }
    }

    #[test]
    fn pure_plug_inertia_with_weight_and_friction_maps_to_the_scaled_fluctuation() {
        let lengths = boom_section_lengths();
        for deg in [90.0, 60.0] {
            let case = case_at(deg);
            let n = case.intervals_per_stroke() as usize;
            let times: Vec<f64> = (1..=n).map(|i| i as f64 * case.output_interval()).collect();
            let plug = case.plug_inertia(2300.0, &times);
            let run = synthetic_run(&case, &plug);
            let s = run.section(&case.pipe);
            // the constant friction less the drive is the steady part; the rest is the plug
            let t = section_axis(&case.pipe);
            let steady = (5.5 - 4.5) * t[0] + (4.0 - 2.0) * t[1];
            for (i, p) in plug.iter().enumerate() {
                assert!((s.resultant[i] - p - steady).abs() < 1e-9, "{deg}° row {i}");
                assert!((s.fluctuation[i] - p).abs() < 1e-9, "{deg}° row {i}");
                let across = (5.5 - 4.5) * -t[1] + (4.0 - 2.0) * t[0];
                assert!((s.across[i] - across).abs() < 1e-9);
            }
            let l = section_length(&case.pipe);
            let table = map_section_to_boom(&s.fluctuation, l, &lengths).unwrap();
            for (row, p) in table.iter().zip(&plug) {
                for j in 0..6 {
                    assert!((row[j] - p * lengths[j] / l).abs() < 1e-9 * (1.0 + p.abs()));
                }
            }
            // the physics plug inertia at the section's bulk density is the same history
            let physics = case.plug_inertia(s.density(&case.pipe), &run.time);
            let scale = s.density(&case.pipe) / 2300.0;
            for (a, b) in physics.iter().zip(&plug) {
                assert!((a - scale * b).abs() < 1e-9 * (1.0 + b.abs()));
            }
            assert!((correlation(&s.fluctuation, &physics).unwrap() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn zero_fluctuation_gives_a_zero_table() {
        let case = case_at(90.0);
        let run = synthetic_run(&case, &[0.0; 20]);
        let s = run.section(&case.pipe);
        let table = map_section_to_boom(&s.fluctuation, 1.05, &boom_section_lengths()).unwrap();
        assert_eq!(table.len(), 20);
        assert!(table.iter().flatten().all(|f| f.abs() < 1e-12), "{table:?}");
        // the time-varying fill's weight comes back out to round-off
        assert!(spread(&s.fluctuation).peak_to_peak < 1e-12);
        assert!(
            map_section_to_boom(&s.fluctuation, 0.0, &boom_section_lengths())
                .unwrap_err()
                .to_string()
                .contains("l_DEM")
        );
    }

    #[test]
    fn spread_and_correlation_of_known_series() {
        let x = [1.0, -1.0, 1.0, -1.0];
        let s = spread(&x);
        assert_eq!((s.peak_to_peak, s.rms), (2.0, 1.0));
        let y = [-2.0, 2.0, -2.0, 2.0];
        assert!((correlation(&x, &y).unwrap() + 1.0).abs() < 1e-12);
        assert!(correlation(&x, &y[..3]).is_none());
        assert!(correlation(&x, &[2.0; 4]).is_none(), "a constant series");
        assert_eq!(spread(&[]).rms, 0.0);
    }
}
