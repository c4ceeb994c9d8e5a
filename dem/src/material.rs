//! The concrete of the paper's Tables 5–6 as LIGGGHTS material properties, with every
//! deviation from the paper stated here and in the run folders' `deck.in`.
//!
//! Atom types: 1 coarse aggregate, 2 mortar, 3 steel (walls). Units SI.
//!
//! Deviations (all adjustable, the defaults are the paper's values unless said):
//! - LIGGGHTS takes Young's modulus: E = 2 G (1 + ν) from the paper's shear modulus G.
//! - The shear moduli are divided by `softening` (default 100) so the Rayleigh time step
//!   is 10× longer (t_R ∝ 1/√G); the engine's `check/timestep/gran` confirms the step.
//!   Softening changes contact stiffness and overlaps, not masses, friction or restitution.
//! - Cohesion: LIGGGHTS-PUBLIC has the simplified JKR model (`cohesion sjkr`: an attractive
//!   force k·A over the contact area A, k a cohesion energy density in J/m³), not full JKR
//!   with a surface energy γ (J/m²). The pair values are k_ij = κ γ_ij with one calibrated
//!   scale κ (1/m), so the paper's ratios between the pairs are kept; κ is what the slump
//!   calibration adjusts. Table 5 prints γ in J/mm², which would be 10⁶ times stronger than
//!   any fresh concrete; we read it as J/m² (`paper-data.md`).
//! - Rolling friction: the paper's coefficients with the `epsd2` model.
//! - Restitution: LIGGGHTS accepts only e > 0.05; Table 5's 0.05 (aggregate–mortar), 0.01
//!   (mortar–mortar) and 0.03 (mortar–steel) run at 0.051 (stated in each deck.in).
//! - κ is bounded so a resting cohesive contact overlaps at most 0.2 R* (10 % of the
//!   radius of equal spheres; [`Concrete::cohesion_overlap`]); stronger cohesion on the
//!   softened moduli makes the packing creep and never settle.
//! - The aggregate share is not in the paper: 45 % of the particle mass (a C30 mix has
//!   about 1000–1100 kg of coarse aggregate per m³ of concrete of 2400 kg).
//! - `radius_scale` > 1 coarse-grains the particles (both radii), used for the smoke runs
//!   and for the full-size pipe; 1 is the paper's radii.

use super::error::{Error, Result};

/// One material of Table 6.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Shear modulus G (Pa), as in the paper (before softening).
    pub shear_modulus: f64,
    /// Poisson's ratio ν.
    pub poisson: f64,
    /// Density (kg/m³).
    pub density: f64,
    /// Particle radius (m); for steel the paper's pipe radius (not used as a particle).
    pub radius: f64,
}

/// The contact properties of one pair of Table 5.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pair {
    /// Coefficient of static friction.
    pub friction: f64,
    /// Coefficient of rolling friction (epsd2).
    pub rolling_friction: f64,
    /// Coefficient of restitution, in (0, 1].
    pub restitution: f64,
    /// JKR surface energy γ (J/m², Table 5 read as J/m²).
    pub surface_energy: f64,
}

/// The three materials and the six pairs, plus the model choices stated in the module doc.
#[derive(Debug, Clone, PartialEq)]
pub struct Concrete {
    /// Aggregate, mortar, steel (atom types 1, 2, 3).
    pub materials: [Material; 3],
    /// Pairs 11, 12, 13, 22, 23, 33 (see [`PAIRS`]).
    pub pairs: [Pair; 6],
    /// Divisor of the shear moduli (≥ 1).
    pub softening: f64,
    /// Cohesion scale κ (1/m): cohesion energy density k_ij = κ γ_ij (J/m³).
    pub cohesion_scale: f64,
    /// Multiplier of both particle radii (≥ 1 coarse-grains).
    pub radius_scale: f64,
    /// Mass fraction of aggregate among the particles.
    pub aggregate_mass_fraction: f64,
}

/// Names of the atom types.
pub const TYPES: [&str; 3] = ["aggregate", "mortar", "steel"];

/// The pair order of [`Concrete::pairs`] as (type, type), 1-based.
pub const PAIRS: [(usize, usize); 6] = [(1, 1), (1, 2), (1, 3), (2, 2), (2, 3), (3, 3)];

/// LIGGGHTS accepts restitution coefficients in (0.05, 1] only; smaller ones (Table 5:
/// aggregate–mortar 0.05, mortar–mortar 0.01, mortar–steel 0.03) are raised to this.
pub const LIGGGHTS_MIN_RESTITUTION: f64 = 0.051;

/// Largest accepted equilibrium overlap δ/R* of a cohesive contact at rest (see
/// [`Concrete::cohesion_overlap`]; 0.2 R* is 10 % of the radius of two equal spheres).
/// Above it the softened packing never comes to rest: the deck author's runs settled at
/// κ = 1e4 (0.072 for mortar–mortar), crept at 3e4 (0.65) and exploded at 1e5.
pub const MAX_COHESION_OVERLAP: f64 = 0.2;

impl Concrete {
    /// Tables 5–6 with the default deviations of the module doc (κ = 1e4 1/m, the start
    /// of a calibration).
    pub fn paper() -> Concrete {
        let pair = |friction, rolling_friction, restitution, surface_energy| Pair {
            friction,
            rolling_friction,
            restitution,
            surface_energy,
        };
        Concrete {
            materials: [
                Material {
                    shear_modulus: 1e9,
                    poisson: 0.2,
                    density: 2600.0,
                    radius: 7.5e-3,
                },
                Material {
                    shear_modulus: 1e8,
                    poisson: 0.15,
                    density: 2200.0,
                    radius: 4e-3,
                },
                Material {
                    shear_modulus: 7e10,
                    poisson: 0.3,
                    density: 7850.0,
                    radius: 62.5e-3,
                },
            ],
            pairs: [
                pair(0.175, 0.15, 0.15, 10.0),
                pair(0.2, 0.15, 0.05, 3.07),
                pair(0.305, 0.115, 0.2, 1.5),
                pair(0.36, 0.09, 0.01, 6.69),
                pair(0.45, 0.425, 0.03, 2.0),
                // steel–steel never touches (walls only); defined because LIGGGHTS needs it
                pair(0.3, 0.1, 0.5, 0.0),
            ],
            softening: 100.0,
            cohesion_scale: 1e4,
            radius_scale: 1.0,
            aggregate_mass_fraction: 0.45,
        }
    }

    /// Refuses non-physical values, naming the parameter.
    pub fn validate(&self) -> Result<()> {
        let bad = |name: String, v: f64, rule: &str| {
            Err(Error::Input(format!("{name} = {v}: must be {rule}")))
        };
        for (m, name) in self.materials.iter().zip(TYPES) {
            if !(m.shear_modulus > 0.0 && m.shear_modulus.is_finite()) {
                return bad(format!("{name} shear modulus"), m.shear_modulus, "> 0 Pa");
            }
            if !(m.poisson > -1.0 && m.poisson < 0.5) {
                return bad(format!("{name} Poisson's ratio"), m.poisson, "in (-1, 0.5)");
            }
            if !(m.density > 0.0 && m.density.is_finite()) {
                return bad(format!("{name} density"), m.density, "> 0 kg/m3");
            }
            if !(m.radius > 0.0 && m.radius.is_finite()) {
                return bad(format!("{name} radius"), m.radius, "> 0 m");
            }
        }
        for (p, (i, j)) in self.pairs.iter().zip(PAIRS) {
            let pair = format!("{}-{}", TYPES[i - 1], TYPES[j - 1]);
            if !(p.restitution > 0.0 && p.restitution <= 1.0) {
                return bad(format!("{pair} restitution"), p.restitution, "in (0, 1]");
            }
            if !(p.friction >= 0.0 && p.friction.is_finite()) {
                return bad(format!("{pair} friction"), p.friction, ">= 0");
            }
            if !(p.rolling_friction >= 0.0 && p.rolling_friction.is_finite()) {
                return bad(
                    format!("{pair} rolling friction"),
                    p.rolling_friction,
                    ">= 0",
                );
            }
            if !(p.surface_energy >= 0.0 && p.surface_energy.is_finite()) {
                return bad(format!("{pair} surface energy"), p.surface_energy, ">= 0");
            }
        }
        if !(self.softening >= 1.0 && self.softening.is_finite()) {
            return bad("softening".into(), self.softening, ">= 1");
        }
        if !(self.cohesion_scale >= 0.0 && self.cohesion_scale.is_finite()) {
            return bad(
                "cohesion scale kappa".into(),
                self.cohesion_scale,
                ">= 0 1/m",
            );
        }
        if self.cohesion_overlap() > MAX_COHESION_OVERLAP {
            return Err(Error::Input(format!(
                "cohesion scale kappa = {} 1/m is too strong for the softened stiffness: a resting contact would overlap {:.1} % of its radius (at most {:.0} %; kappa <= {:.4e} 1/m at softening {})",
                self.cohesion_scale,
                100.0 * self.cohesion_overlap(),
                100.0 * MAX_COHESION_OVERLAP,
                self.max_cohesion_scale(),
                self.softening
            )));
        }
        if !(self.radius_scale > 0.0 && self.radius_scale.is_finite()) {
            return bad("radius scale".into(), self.radius_scale, "> 0");
        }
        if !(self.aggregate_mass_fraction >= 0.0 && self.aggregate_mass_fraction <= 1.0) {
            return bad(
                "aggregate mass fraction".into(),
                self.aggregate_mass_fraction,
                "in [0, 1]",
            );
        }
        Ok(())
    }

    /// Young's modulus of type `t` (0-based) as given to LIGGGHTS: 2 G (1 + ν) / softening.
    pub fn youngs_modulus(&self, t: usize) -> f64 {
        let m = &self.materials[t];
        2.0 * m.shear_modulus * (1.0 + m.poisson) / self.softening
    }

    /// Particle radius of type `t` (0 aggregate, 1 mortar) after coarse-graining (m).
    pub fn particle_radius(&self, t: usize) -> f64 {
        self.materials[t].radius * self.radius_scale
    }

    /// The Rayleigh time (s) of the particles, the smallest over both particle types:
    /// t_R = π r √(ρ/G) / (0.1631 ν + 0.8766) with the softened G.
    pub fn rayleigh_time(&self) -> f64 {
        (0..2)
            .map(|t| {
                let m = &self.materials[t];
                let g = m.shear_modulus / self.softening;
                std::f64::consts::PI * self.particle_radius(t) * (m.density / g).sqrt()
                    / (0.1631 * m.poisson + 0.8766)
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// Refuses a time step above [`super::engine::MAX_RAYLEIGH_FRACTION`] of the Rayleigh time.
    pub fn check_time_step(&self, dt: f64) -> Result<()> {
        let t_r = self.rayleigh_time();
        if !(dt > 0.0) || dt > super::engine::MAX_RAYLEIGH_FRACTION * t_r {
            return Err(Error::Input(format!(
                "time step {dt:e} s is above the Rayleigh limit: it must be in (0, {:.0} % of the Rayleigh time {t_r:.3e} s] = (0, {:.3e} s]",
                super::engine::MAX_RAYLEIGH_FRACTION * 100.0,
                super::engine::MAX_RAYLEIGH_FRACTION * t_r
            )));
        }
        Ok(())
    }

    /// The equilibrium overlap δ/R* of an unloaded cohesive contact, largest over the
    /// particle pairs: the sjkr force k A, with A = 2π R* δ the area of the lens where the
    /// spheres intersect (LIGGGHTS' `cohesion_model_sjkr.h`), balances the Hertz force
    /// (4/3) E* √R* δ^{3/2} at δ/R* = (3π k / (2 E*))², E* the effective (softened)
    /// modulus of the pair and R* its effective radius.
    pub fn cohesion_overlap(&self) -> f64 {
        PAIRS
            .iter()
            .zip(&self.pairs)
            .filter(|((i, j), _)| *i < 3 && *j < 3)
            .map(|(&(i, j), p)| {
                let inv =
                    |t: usize| (1.0 - self.materials[t].poisson.powi(2)) / self.youngs_modulus(t);
                let e_star = 1.0 / (inv(i - 1) + inv(j - 1));
                let k = self.cohesion_scale * p.surface_energy;
                (3.0 * std::f64::consts::PI * k / (2.0 * e_star)).powi(2)
            })
            .fold(0.0, f64::max)
    }

    /// The largest κ whose [`Concrete::cohesion_overlap`] stays at [`MAX_COHESION_OVERLAP`].
    pub fn max_cohesion_scale(&self) -> f64 {
        let unit = Concrete {
            cohesion_scale: 1.0,
            ..self.clone()
        };
        // the overlap grows as κ²
        (MAX_COHESION_OVERLAP / unit.cohesion_overlap()).sqrt()
    }

    /// Mass-weighted mean particle volume (m³): the volume per particle of the mix.
    pub fn mean_particle_volume(&self) -> f64 {
        let vol = |t: usize| 4.0 / 3.0 * std::f64::consts::PI * self.particle_radius(t).powi(3);
        // number fractions from the mass fractions: n_t ∝ w_t / (ρ_t V_t)
        let w = [
            self.aggregate_mass_fraction,
            1.0 - self.aggregate_mass_fraction,
        ];
        let n: Vec<f64> = (0..2)
            .map(|t| w[t] / (self.materials[t].density * vol(t)))
            .collect();
        let total: f64 = n.iter().sum();
        (0..2).map(|t| n[t] / total * vol(t)).sum()
    }

    /// A deck header: `title`, the deviations from the paper, the seed (the seed-th prime
    /// above 10000, as LIGGGHTS needs), the time step `dt` (s, `dt_fraction` of the
    /// Rayleigh time) and the material variables.
    pub fn deck_header(
        &self,
        title: &str,
        seed: u64,
        dt: f64,
        dt_fraction: f64,
    ) -> super::engine::Deck {
        let mut deck = super::engine::Deck::default();
        deck.comment(title);
        deck.comment(
            "Materials: Tables 5-6 of the paper with the deviations of orchestrator/src/dem/material.rs:
             E = 2G(1+nu)/softening, cohesion sjkr with ced_ij = kappa * gamma_ij (gamma read as J/m^2),
             rolling friction epsd2.",
        );
        deck.comment(&format!(
            "softening {} ; kappa {} 1/m ; radius scale {} ; Rayleigh time {:.4e} s ; dt = {dt_fraction} t_R",
            self.softening,
            self.cohesion_scale,
            self.radius_scale,
            self.rayleigh_time(),
        ));
        deck.int("seed", super::engine::seed_prime(seed));
        deck.num("dt", dt);
        self.deck_variables(&mut deck);
        deck
    }

    /// The material variables of the deck header (names as in `dem/decks/README.md`).
    pub fn deck_variables(&self, deck: &mut super::engine::Deck) {
        for (t, short) in ["agg", "mor", "steel"].iter().enumerate() {
            deck.num(&format!("E_{short}"), self.youngs_modulus(t));
            deck.num(&format!("nu_{short}"), self.materials[t].poisson);
            deck.num(&format!("dens_{short}"), self.materials[t].density);
        }
        deck.num("r_agg", self.particle_radius(0));
        deck.num("r_mor", self.particle_radius(1));
        deck.num("agg_mass_fraction", self.aggregate_mass_fraction);
        let raised: Vec<String> = self
            .pairs
            .iter()
            .zip(PAIRS)
            .filter(|(p, _)| p.restitution < LIGGGHTS_MIN_RESTITUTION)
            .map(|(p, (i, j))| format!("{}-{} {}", TYPES[i - 1], TYPES[j - 1], p.restitution))
            .collect();
        if !raised.is_empty() {
            deck.comment(&format!(
                "restitution raised to {LIGGGHTS_MIN_RESTITUTION} (LIGGGHTS needs e > 0.05): {}",
                raised.join(", ")
            ));
        }
        for (p, (i, j)) in self.pairs.iter().zip(PAIRS) {
            deck.num(&format!("fric_{i}{j}"), p.friction);
            deck.num(&format!("rfric_{i}{j}"), p.rolling_friction);
            deck.num(
                &format!("rest_{i}{j}"),
                p.restitution.max(LIGGGHTS_MIN_RESTITUTION),
            );
            deck.num(
                &format!("ced_{i}{j}"),
                self.cohesion_scale * p.surface_energy,
            );
        }
    }
}

/// Partial material values of a `--materials` file (absent keys keep Table 6).
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct MaterialPatch {
    shear_modulus: Option<f64>,
    poisson: Option<f64>,
    density: Option<f64>,
    radius: Option<f64>,
}

/// Partial pair values of a `--materials` file (absent keys keep Table 5).
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct PairPatch {
    friction: Option<f64>,
    rolling_friction: Option<f64>,
    restitution: Option<f64>,
    surface_energy: Option<f64>,
}

/// A `--materials` TOML file: `[aggregate]`, `[mortar]`, `[steel]` tables with
/// shear_modulus (Pa), poisson, density (kg/m³), radius (m), and `[pairs.A-B]` tables
/// (A, B among aggregate, mortar, steel) with friction, rolling_friction, restitution,
/// surface_energy (J/m²).
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct MaterialsFile {
    aggregate: Option<MaterialPatch>,
    mortar: Option<MaterialPatch>,
    steel: Option<MaterialPatch>,
    #[serde(default)]
    pairs: std::collections::BTreeMap<String, PairPatch>,
}

impl Concrete {
    /// Applies a `--materials` TOML text (see the file format in `dem/decks/README.md`)
    /// over these values; unknown tables, keys or pair names are errors naming them, and
    /// the result is validated.
    pub fn with_file(mut self, text: &str, origin: &str) -> Result<Concrete> {
        let f: MaterialsFile = toml::from_str(text)
            .map_err(|e| Error::Input(format!("{origin}: {}", e.to_string().replace('\n', " "))))?;
        for (t, patch) in [f.aggregate, f.mortar, f.steel].into_iter().enumerate() {
            if let Some(p) = patch {
                let m = &mut self.materials[t];
                m.shear_modulus = p.shear_modulus.unwrap_or(m.shear_modulus);
                m.poisson = p.poisson.unwrap_or(m.poisson);
                m.density = p.density.unwrap_or(m.density);
                m.radius = p.radius.unwrap_or(m.radius);
            }
        }
        for (name, p) in f.pairs {
            let types: Vec<Option<usize>> = name
                .split('-')
                .map(|t| TYPES.iter().position(|x| *x == t.trim()).map(|i| i + 1))
                .collect();
            let (a, b) = match types.as_slice() {
                [Some(a), Some(b)] => (*a.min(b), *a.max(b)),
                _ => {
                    return Err(Error::Input(format!(
                        "{origin}: pair `{name}`: expected two of aggregate, mortar, steel joined by `-`"
                    )))
                }
            };
            let k = PAIRS
                .iter()
                .position(|&q| q == (a, b))
                .expect("all pairs listed");
            let q = &mut self.pairs[k];
            q.friction = p.friction.unwrap_or(q.friction);
            q.rolling_friction = p.rolling_friction.unwrap_or(q.rolling_friction);
            q.restitution = p.restitution.unwrap_or(q.restitution);
            q.surface_energy = p.surface_energy.unwrap_or(q.surface_energy);
        }
        self.validate()
            .map_err(|e| Error::Input(format!("{origin}: {e}")))?;
        Ok(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn youngs_modulus_from_shear_modulus_and_softening() {
        let c = Concrete::paper();
        // E = 2 G (1 + ν) / 100
        assert!((c.youngs_modulus(0) - 2.4e7).abs() < 1e-3);
        assert!((c.youngs_modulus(1) - 2.3e6).abs() < 1e-4);
        assert!((c.youngs_modulus(2) - 1.82e9).abs() < 1e-1);
    }

    #[test]
    fn rayleigh_time_by_hand_is_the_aggregates() {
        let c = Concrete::paper();
        // softened G: aggregate 1e7, mortar 1e6 Pa; the stiffer aggregate is the shorter
        let mortar = std::f64::consts::PI * 0.004 * (2200.0f64 / 1e6).sqrt() / 0.901065;
        let by_hand = std::f64::consts::PI * 0.0075 * (2600.0f64 / 1e7).sqrt() / 0.90922;
        assert!(by_hand < mortar);
        assert!((c.rayleigh_time() - by_hand).abs() < 1e-12 * by_hand);
        assert!(c.check_time_step(0.2 * by_hand).is_ok());
        let e = c.check_time_step(0.5 * by_hand).unwrap_err().to_string();
        assert!(e.contains("above the Rayleigh limit"), "{e}");
        // no softening: 10× shorter
        let hard = Concrete {
            softening: 1.0,
            ..Concrete::paper()
        };
        assert!((hard.rayleigh_time() * 10.0 - by_hand).abs() < 1e-12);
    }

    #[test]
    fn non_physical_values_are_refused_by_name() {
        let mut c = Concrete::paper();
        c.materials[1].radius = -0.004;
        assert!(c
            .validate()
            .unwrap_err()
            .to_string()
            .contains("mortar radius"));
        let mut c = Concrete::paper();
        c.pairs[3].restitution = 0.0;
        let e = c.validate().unwrap_err().to_string();
        assert!(
            e.contains("mortar-mortar restitution") && e.contains("(0, 1]"),
            "{e}"
        );
        let mut c = Concrete::paper();
        c.pairs[0].restitution = 1.2;
        assert!(c.validate().is_err());
        assert!(Concrete::paper().validate().is_ok());
    }

    #[test]
    fn materials_file_overrides_by_name_and_is_checked() {
        let c = Concrete::paper()
            .with_file(
                "[mortar]\nradius = 0.005\n[pairs.steel-mortar]\nfriction = 0.5\n",
                "m.toml",
            )
            .unwrap();
        assert_eq!(c.materials[1].radius, 0.005);
        assert_eq!(c.pairs[4].friction, 0.5);
        assert_eq!(c.pairs[4].restitution, 0.03, "untouched keys keep Table 5");
        let e = Concrete::paper()
            .with_file("[pairs.mortar-mortar]\nrestitution = 1.5\n", "m.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("m.toml") && e.contains("mortar-mortar restitution"),
            "{e}"
        );
        let e = Concrete::paper()
            .with_file("[aggregate]\nradius = -0.0075\n", "m.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("aggregate radius"), "{e}");
        for bad in [
            "[pairs.sand-mortar]\nfriction = 0.1\n",
            "[mortar]\nradiuss = 1\n",
        ] {
            assert!(Concrete::paper().with_file(bad, "m.toml").is_err(), "{bad}");
        }
    }

    #[test]
    fn cohesion_overlap_limits_kappa() {
        let c = Concrete::paper();
        // mortar–mortar: E* = E / (2 (1 − ν²)), k = 1e4 · 6.69
        let e_star = 2.3e6 / (2.0 * (1.0 - 0.15f64 * 0.15));
        let by_hand = (3.0 * std::f64::consts::PI * 6.69e4 / (2.0 * e_star)).powi(2);
        assert!((by_hand - 0.0719).abs() < 1e-3, "{by_hand}");
        assert!(
            (c.cohesion_overlap() - by_hand).abs() < 1e-9 * by_hand,
            "{}",
            c.cohesion_overlap()
        );
        let k_max = c.max_cohesion_scale();
        // the deck author's runs: 1e4 comes to rest, 3e4 never does
        assert!(k_max > 1e4 && k_max < 3e4, "{k_max}");
        let strong = Concrete {
            cohesion_scale: 3e4,
            ..c
        };
        let e = strong.validate().unwrap_err().to_string();
        assert!(e.contains("too strong") && e.contains("kappa <="), "{e}");
    }

    #[test]
    fn small_restitutions_are_raised_and_stated() {
        let mut d = crate::engine::Deck::default();
        Concrete::paper().deck_variables(&mut d);
        let s = d.render("");
        assert!(s.contains("variable rest_22 equal 0.051\n"));
        assert!(s.contains("variable rest_11 equal 0.15\n"));
        assert!(s.contains("# restitution raised to 0.051") && s.contains("mortar-mortar 0.01"));
    }

    #[test]
    fn mean_particle_volume_is_between_the_two_sizes() {
        let c = Concrete::paper();
        let v = c.mean_particle_volume();
        let vol = |r: f64| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
        assert!(v > vol(0.004) && v < vol(0.0075));
        let all_mortar = Concrete {
            aggregate_mass_fraction: 0.0,
            ..Concrete::paper()
        };
        assert!((all_mortar.mean_particle_volume() - vol(0.004)).abs() < 1e-18);
    }
}
