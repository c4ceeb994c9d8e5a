//! The virtual slump ("collapse") test of the paper's Figure 2 and Table 7, and the
//! calibration of the cohesion scale κ to a target slump.
//!
//! Procedure (deck `dem/decks/slump.lmp`): a column of radius r_bottom is filled
//! with the mix and settled, then cut to the cone (so the aggregate share is not biased
//! by inserting into a full region), the cone mesh is added and the cone lifted at
//! `lift_speed`, and the pile flows until it rests.
//!
//! Measurement (from `final.dump`): the slump is the cone height minus the top of the pile
//! near the axis, the highest particle top z + r among the particles whose centre lies
//! within `axis_radius` = 0.3 r_bottom of the axis (0 when none does; the deck prints the
//! same measure from its own reduction as `BOOMSIM value slump`);
//! the spread is the diameter 2 · P95(ρ + r) of the pile (ρ the horizontal distance of a
//! particle from the axis; the 95th percentile ignores the few particles that roll away).

use super::engine::{self, DeckCase, Launch, RunRequest};
use super::error::{Error, Result};
use super::material::Concrete;
use super::mesh;
use super::parse::{read_dump, Particle};
use std::path::PathBuf;

/// The deck body.
pub const DECK: &str = include_str!("../decks/slump.lmp");

/// Largest accepted fraction of particles lost from the domain in a slump run.
pub const MAX_LOST_FRACTION: f64 = 0.01;

/// One slump case (the cone, the procedure and the time step).
#[derive(Debug, Clone, PartialEq)]
pub struct SlumpCase {
    /// The concrete.
    pub concrete: Concrete,
    /// Cone bottom radius, top radius, height (m); the Abrams cone is 0.1, 0.05, 0.3.
    pub cone: [f64; 3],
    /// Lift speed of the cone (m/s).
    pub lift_speed: f64,
    /// Settling time of the filled column (s).
    pub fill_time: f64,
    /// Settling time after the cut, before the lift (s).
    pub cut_settle_time: f64,
    /// Flow time after the cone is clear (s).
    pub flow_time: f64,
    /// Time step as a fraction of the Rayleigh time.
    pub dt_fraction: f64,
    /// Thermo output interval (steps).
    pub thermo_every: u64,
}

impl SlumpCase {
    /// The Abrams cone scaled by `scale` with the default procedure.
    pub fn abrams(concrete: Concrete, scale: f64) -> SlumpCase {
        SlumpCase {
            concrete,
            cone: [0.1 * scale, 0.05 * scale, 0.3 * scale],
            lift_speed: 0.2,
            fill_time: 0.6,
            cut_settle_time: 0.05,
            flow_time: 0.6,
            dt_fraction: 0.15,
            thermo_every: 200,
        }
    }

    /// Refuses non-physical values, naming them.
    pub fn validate(&self) -> Result<()> {
        self.concrete.validate()?;
        let [rb, rt, h] = self.cone;
        if !(rb > 0.0 && rt > 0.0 && h > 0.0 && rt <= rb) {
            return Err(Error::Input(format!(
                "cone radii {rb}, {rt} m and height {h} m: must be > 0 with the top radius not above the bottom one"
            )));
        }
        let r_max = self
            .concrete
            .particle_radius(0)
            .max(self.concrete.particle_radius(1));
        if !(rt > 2.0 * r_max) {
            return Err(Error::Input(format!(
                "cone top radius {rt} m holds no particle of radius {r_max} m (scale the cone up or the radii down)"
            )));
        }
        for (name, v) in [
            ("lift speed", self.lift_speed),
            ("fill time", self.fill_time),
            ("flow time", self.flow_time),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(Error::Input(format!("{name} = {v}: must be > 0")));
            }
        }
        if !(self.cut_settle_time >= 0.0) {
            return Err(Error::Input(format!(
                "cut settle time = {}: must be >= 0",
                self.cut_settle_time
            )));
        }
        self.concrete.check_time_step(self.dt())
    }

    /// The time step (s).
    pub fn dt(&self) -> f64 {
        self.dt_fraction * self.concrete.rayleigh_time()
    }

    /// Lift distance: the cone height plus two aggregate diameters (m).
    fn lift_distance(&self) -> f64 {
        self.cone[2] + 4.0 * self.concrete.particle_radius(0)
    }

    /// Steps of the phases fill, cut-settle, lift, flow.
    pub fn phase_steps(&self) -> [u64; 4] {
        let n = |t: f64| (t / self.dt()).ceil() as u64;
        [
            n(self.fill_time),
            n(self.cut_settle_time),
            n(self.lift_distance() / self.lift_speed),
            n(self.flow_time),
        ]
    }

    /// Particles expected in the cone (packing 0.6 of the cone volume).
    pub fn expected_particles(&self) -> f64 {
        let [rb, rt, h] = self.cone;
        let v = std::f64::consts::PI * h * (rb * rb + rb * rt + rt * rt) / 3.0;
        0.6 * v / self.concrete.mean_particle_volume()
    }

    /// The run folder's deck (header + `body`, normally [`DECK`]) and files for `seed`.
    pub fn request(&self, name: &str, seed: u64, body: &str) -> RunRequest {
        let [rb, rt, h] = self.cone;
        let mut deck = self.concrete.deck_header(
            "Virtual slump test (boomsim dem slump).",
            seed,
            self.dt(),
            self.dt_fraction,
        );
        deck.text("cone_file", "cone.stl");
        deck.num("cone_rb", rb);
        deck.num("cone_rt", rt);
        deck.num("cone_h", h);
        // the settled column overfills the cone; the box leaves room for the loose
        // insertion above it and for the lifted cone
        let column = 1.15 * h;
        deck.num("column_height", column);
        deck.num("box_half", 3.0 * rb + h);
        deck.num(
            "box_zhi",
            (2.2 * column).max(h + self.lift_distance() + 0.1 * h),
        );
        let [fill, settle, lift, flow] = self.phase_steps();
        deck.int("fill_steps", fill);
        deck.int("cut_settle_steps", settle);
        deck.num("lift_speed", self.lift_speed);
        deck.int("lift_steps", lift);
        deck.int("flow_steps", flow);
        deck.int("thermo_every", self.thermo_every.max(1));
        let cone = mesh::slump_cone(rb, rt, h, 48, false);
        RunRequest {
            name: name.into(),
            deck: deck.render(body),
            files: vec![("cone.stl".into(), cone.to_stl("cone"))],
            total_steps: fill + settle + lift + flow,
        }
    }

    /// Axis radius of the top measurement (m): 0.3 r_bottom, as in the deck.
    pub fn axis_radius(&self) -> f64 {
        0.3 * self.cone[0]
    }
}

impl DeckCase for SlumpCase {
    fn validate(&self) -> Result<()> {
        SlumpCase::validate(self)
    }

    fn request(&self, name: &str, seed: u64, body: &str) -> RunRequest {
        SlumpCase::request(self, name, seed, body)
    }
}

/// The result of one slump run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlumpResult {
    /// Slump (m): cone height minus the pile top at the axis.
    pub slump: f64,
    /// Pile top at the axis (m).
    pub top: f64,
    /// Top of the cut fill at the axis before the lift (m), the same measure on
    /// `initial.dump`: the slump is counted from the mould height (the standard), and the
    /// fill's top is this close to it.
    pub initial_top: f64,
    /// Spread diameter (m).
    pub spread: f64,
    /// Particles in the cone after the cut.
    pub particles: usize,
    /// Particles at the end.
    pub final_particles: usize,
    /// Aggregate mass fraction of the cut cone (the fill's bias check).
    pub aggregate_mass_fraction: f64,
}

/// Measures the slump and spread of the final pile (module doc).
pub fn measure(
    initial: &[Particle],
    last: &[Particle],
    cone_height: f64,
    axis_radius: f64,
    densities: [f64; 2],
) -> SlumpResult {
    let rho = |p: &Particle| p.position[0].hypot(p.position[1]);
    let top_of = |ps: &[Particle]| {
        ps.iter()
            .filter(|p| rho(p) <= axis_radius)
            .map(|p| p.position[2] + p.radius)
            .fold(0.0f64, f64::max)
    };
    let top = top_of(last);
    let mut reach: Vec<f64> = last.iter().map(|p| rho(p) + p.radius).collect();
    reach.sort_by(f64::total_cmp);
    let p95 = if reach.is_empty() {
        0.0
    } else {
        reach[((reach.len() - 1) as f64 * 0.95).round() as usize]
    };
    let mass = |p: &Particle| {
        let d = if p.kind == 1 {
            densities[0]
        } else {
            densities[1]
        };
        d * p.radius.powi(3)
    };
    let total: f64 = initial.iter().map(mass).sum();
    let agg: f64 = initial.iter().filter(|p| p.kind == 1).map(mass).sum();
    SlumpResult {
        slump: cone_height - top.min(cone_height),
        top,
        initial_top: top_of(initial),
        spread: 2.0 * p95,
        particles: initial.len(),
        final_particles: last.len(),
        aggregate_mass_fraction: if total > 0.0 { agg / total } else { 0.0 },
    }
}

/// Runs one slump case for `seed` in `parent/NAME`; checks particle loss; writes
/// `result.toml` into the run folder.
pub fn run_one(
    launch: &Launch,
    case: &SlumpCase,
    name: &str,
    seed: u64,
    progress: &(dyn Fn(u64, u64) + Sync),
) -> Result<(SlumpResult, PathBuf)> {
    launch.run(case, name, seed, progress, |out| {
        let initial = read_dump(&out.dir.join("initial.dump"))?;
        let last = read_dump(&out.dir.join("final.dump"))?;
        if initial.is_empty() {
            return Err(Error::Results(format!(
                "no particles in the cone after the cut (deck: {})",
                out.dir.join("deck.in").display()
            )));
        }
        let lost = initial.len().saturating_sub(last.len());
        engine::check_loss(
            lost as f64,
            initial.len() as f64,
            MAX_LOST_FRACTION,
            "left the domain",
            &out.dir,
        )?;
        let c = &case.concrete;
        let r = measure(
            &initial,
            &last,
            case.cone[2],
            case.axis_radius(),
            [c.materials[0].density, c.materials[1].density],
        );
        // the deck's own reduction of the same measure, a cross-check of the dump reading
        let engine_slump = match out.text.value("slump") {
            Some(v) => v.to_string(),
            None => "nan".to_string(), // TOML's NaN: a modified deck printed none
        };
        let toml = format!(
            "# slump run (SI units)\nseed = {seed}\nkappa = {:e}\nslump_m = {}\nengine_slump_m = {engine_slump}\ntop_m = {}\ninitial_top_m = {}\nspread_m = {}\nparticles = {}\nfinal_particles = {}\naggregate_mass_fraction = {}\nsimulated_time_s = {}\n",
            c.cohesion_scale,
            r.slump,
            r.top,
            r.initial_top,
            r.spread,
            r.particles,
            r.final_particles,
            r.aggregate_mass_fraction,
            case.phase_steps().iter().sum::<u64>() as f64 * case.dt()
        );
        cosim::output::write_atomically(&out.dir.join("result.toml"), toml.as_bytes())?;
        Ok(r)
    })
}

/// One evaluation of the calibration: κ and the mean slump over the seeds (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Iterate {
    /// Cohesion scale κ (1/m).
    pub kappa: f64,
    /// Mean slump over the seeds (m).
    pub slump: f64,
}

/// The outcome of a calibration.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    /// Every evaluation in order.
    pub iterates: Vec<Iterate>,
    /// Whether the last iterate is within the tolerance.
    pub reached: bool,
}

impl Calibration {
    /// The iterate closest to `target`.
    pub fn closest(&self, target: f64) -> Iterate {
        *self
            .iterates
            .iter()
            .min_by(|a, b| {
                (a.slump - target)
                    .abs()
                    .total_cmp(&(b.slump - target).abs())
            })
            .expect("at least one iterate")
    }
}

/// Finds κ ≤ `kappa_max` with |slump(κ) − target| ≤ tolerance · target, slump decreasing
/// in κ: from `kappa0`, steps by ×/÷ 4 until the target is bracketed (an upward step stops
/// at `kappa_max`), then regula falsi on log κ (Illinois variant); at most
/// `max_evaluations` calls of `slump_of`.
pub fn calibrate(
    mut slump_of: impl FnMut(f64) -> Result<f64>,
    kappa0: f64,
    kappa_max: f64,
    target: f64,
    tolerance: f64,
    max_evaluations: usize,
) -> Result<Calibration> {
    let factor: f64 = 4.0;
    let mut cal = Calibration {
        iterates: Vec::new(),
        reached: false,
    };
    let mut eval = |kappa: f64, cal: &mut Calibration| -> Result<f64> {
        let s = slump_of(kappa)?;
        cal.iterates.push(Iterate { kappa, slump: s });
        Ok(s - target)
    };
    let ok = |f: f64| f.abs() <= tolerance * target;
    let kappa0 = kappa0.min(kappa_max);
    let mut a = (kappa0.ln(), eval(kappa0, &mut cal)?);
    if ok(a.1) {
        cal.reached = true;
        return Ok(cal);
    }
    // too much slump (f > 0) needs more cohesion
    let direction = if a.1 > 0.0 { factor.ln() } else { -factor.ln() };
    let mut b = a;
    while b.1.signum() == a.1.signum() {
        if cal.iterates.len() >= max_evaluations {
            return Ok(cal);
        }
        a = b;
        let x = (a.0 + direction).min(kappa_max.ln());
        if direction > 0.0 && x <= a.0 {
            // at the stability limit and still too much slump
            return Ok(cal);
        }
        b = (x, eval(x.exp(), &mut cal)?);
        if ok(b.1) {
            cal.reached = true;
            return Ok(cal);
        }
    }
    let mut side = 0i32;
    while cal.iterates.len() < max_evaluations {
        let x = (a.0 * b.1 - b.0 * a.1) / (b.1 - a.1);
        let f = eval(x.exp(), &mut cal)?;
        if ok(f) {
            cal.reached = true;
            return Ok(cal);
        }
        if f.signum() == b.1.signum() {
            b = (x, f);
            if side == -1 {
                a.1 /= 2.0;
            }
            side = -1;
        } else {
            a = (x, f);
            if side == 1 {
                b.1 /= 2.0;
            }
            side = 1;
        }
    }
    Ok(cal)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn particle(id: u64, kind: u32, x: f64, z: f64, r: f64) -> Particle {
        Particle {
            id,
            kind,
            position: [x, 0.0, z],
            radius: r,
        }
    }

    #[test]
    fn slump_is_the_drop_of_the_top_at_the_axis() {
        let initial = vec![
            particle(1, 1, 0.0, 0.29, 0.0075),
            particle(2, 2, 0.05, 0.1, 0.004),
        ];
        // a pile 0.1 m high at the axis, one stray particle far out
        let mut last = vec![particle(1, 1, 0.01, 0.0925, 0.0075)];
        for k in 0..40 {
            last.push(particle(10 + k, 2, 0.005 * k as f64, 0.004, 0.004));
        }
        last.push(particle(99, 2, 1.0, 0.004, 0.004));
        let r = measure(&initial, &last, 0.3, 0.025, [2600.0, 2200.0]);
        assert!((r.top - 0.1).abs() < 1e-12);
        assert!((r.initial_top - 0.2975).abs() < 1e-12, "the cut fill's top");
        assert!((r.slump - 0.2).abs() < 1e-12);
        // 42 reaches sorted: index round(41 · 0.95) = 39 is the mortar particle k = 38
        // (the aggregate one sits at index 3), 0.19 + 0.004; the stray one is ignored
        assert!((r.spread - 2.0 * 0.194).abs() < 1e-12, "{}", r.spread);
        assert_eq!((r.particles, r.final_particles), (2, 42));
        let w =
            2600.0 * 0.0075f64.powi(3) / (2600.0 * 0.0075f64.powi(3) + 2200.0 * 0.004f64.powi(3));
        assert!((r.aggregate_mass_fraction - w).abs() < 1e-12);
        // nothing left at the axis: the slump is the whole height
        let flat = vec![particle(1, 2, 0.2, 0.004, 0.004)];
        assert_eq!(measure(&initial, &flat, 0.3, 0.025, [1.0, 1.0]).slump, 0.3);
    }

    #[test]
    fn calibration_brackets_then_converges_on_a_monotone_model() {
        // slump(κ) = 0.3 / (1 + κ/2e4): 0.1975 m at κ = 1.0380e4
        let model = |k: f64| Ok(0.3 / (1.0 + k / 2e4));
        let cal = calibrate(model, 1e3, 1e9, 0.1975, 0.03, 12).unwrap();
        assert!(cal.reached, "{cal:?}");
        let last = cal.iterates.last().unwrap();
        assert!((last.slump - 0.1975).abs() <= 0.03 * 0.1975);
        assert!(cal.iterates.len() <= 6, "{}", cal.iterates.len());
        // from the other side
        let cal = calibrate(model, 1e6, 1e9, 0.1975, 0.005, 12).unwrap();
        assert!(cal.reached && cal.iterates.len() <= 10, "{cal:?}");
    }

    #[test]
    fn an_unreachable_target_reports_the_closest_value() {
        // cohesion cannot raise the slump above 0.15 m
        let model = |k: f64| Ok(0.15 / (1.0 + k / 2e4));
        let cal = calibrate(model, 1e4, 1e9, 0.1975, 0.03, 5).unwrap();
        assert!(!cal.reached);
        assert_eq!(cal.iterates.len(), 5);
        let best = cal.closest(0.1975);
        assert!(best.kappa < 1e2 && best.slump < 0.15);
        // too much slump even at the stability limit: stops there
        let runny = |k: f64| Ok(0.29 / (1.0 + k / 1e9));
        let cal = calibrate(runny, 1e4, 2e4, 0.1975, 0.03, 8).unwrap();
        assert!(!cal.reached);
        assert_eq!(cal.iterates.len(), 2);
        assert!((cal.iterates[1].kappa - 2e4).abs() < 1e-9);
    }

    #[test]
    fn steps_follow_the_time_step_and_the_cone_is_checked() {
        let case = SlumpCase::abrams(Concrete::paper(), 1.0);
        assert!(case.validate().is_ok());
        let [fill, _, lift, flow] = case.phase_steps();
        assert_eq!(fill, (0.6 / case.dt()).ceil() as u64);
        assert_eq!(flow, (0.6 / case.dt()).ceil() as u64);
        assert!(lift as f64 * case.dt() * 0.2 >= 0.3);
        let tiny = SlumpCase::abrams(Concrete::paper(), 0.1);
        assert!(tiny
            .validate()
            .unwrap_err()
            .to_string()
            .contains("holds no particle"));
        let fast = SlumpCase {
            dt_fraction: 0.5,
            ..case.clone()
        };
        assert!(fast
            .validate()
            .unwrap_err()
            .to_string()
            .contains("Rayleigh"));
        let req = case.request("run", 1, DECK);
        assert!(req.deck.contains("variable cone_h equal 0.3"));
        assert!(req.deck.contains("variable ced_22 equal 66900"));
        assert!(req.deck.contains(DECK));
    }
}
