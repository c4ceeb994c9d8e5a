//! The boom's own uncertainty, the paper's m^I, k^I, c^I beside its f^I
//! (`../shared/design/structure.md`): a box of structures — a common scale of the joint
//! stiffnesses, a scale per joint, a scale of the damping and the density of the concrete in
//! the filled line — and a global search of a quantity's largest value over it.
//!
//! Over the load the bound of each structure is exact ([`crate::bounds`],
//! [`crate::steady`]); over the structure [`search`] finds the largest value by a stated
//! method: every vertex of the box, given candidates (the structures that put a mode on a
//! stroke harmonic, [`resonant_points`]: a vertex misses a peak inside the box), Latin-
//! hypercube points, then a pattern search from the best points down to a step of
//! [`SearchOptions::resolution`] of each range. Every value it returns is reached by an
//! actual structure: an inner bound of the maximum, not a proof.
//!
//! Known exactly: with K(s) = Σ s_j K_j + K_g, every natural frequency is non-decreasing in
//! each stiffness scale (Rayleigh quotient), so over the stiffness scales alone each
//! frequency's range is attained at two vertices ([`frequency_ranges`]). The density moves
//! the mass and gravity's stiffness together: no monotonicity there.

use crate::kinematics::Chain;
use crate::params::{Alpha, BoomParams, DampingModel};
use crate::structure::Structure;
use crate::DOF;
use model_params::{for_sections, Parameters};

/// A closed interval [lower, upper]; equal ends: a known value.
pub type Range = (f64, f64);

/// Index of the common stiffness scale in a [`StructurePoint`]; the scales of joints
/// 2..N+1 follow it (indices 1..=N), then the damping scale (N + 1) and the line's concrete
/// density (N + 2): [`StructureBox::damping_index`], [`StructureBox::density_index`].
pub const STIFFNESS: usize = 0;

/// One structure of a boom of N sections: the values of the box's N + 3 dimensions in
/// their order — the common stiffness scale, the scales of joints 2..N+1, the damping
/// scale (dimensionless) and the line's concrete density (kg/m³).
pub type StructurePoint = Vec<f64>;

/// The box of admissible structures of a boom of N sections.
#[derive(Debug, Clone, PartialEq)]
pub struct StructureBox {
    /// Common scale of the joint stiffnesses k_2..k_{N+1}.
    pub stiffness_scale: Range,
    /// Scale of each joint's stiffness, joints 2..N+1 (index 0..N−1), on top of the common
    /// one: one per section.
    pub k_scale: Vec<Range>,
    /// Scale of the damping: the joint dampers c_2..c_{N+1}, or α of C = α M.
    pub damping_scale: Range,
    /// Density of the concrete in the filled line (kg/m³); the line's mass per metre scales
    /// with it.
    pub line_density: Range,
}

impl StructureBox {
    /// The box of one structure of a boom of `sections` sections: every scale 1, the
    /// density `density` (kg/m³).
    pub fn known_of(sections: usize, density: f64) -> StructureBox {
        StructureBox {
            stiffness_scale: (1.0, 1.0),
            k_scale: vec![(1.0, 1.0); sections],
            damping_scale: (1.0, 1.0),
            line_density: (density, density),
        }
    }

    /// [`StructureBox::known_of`] the shipped boom's six sections.
    pub fn known(density: f64) -> StructureBox {
        StructureBox::known_of(DOF, density)
    }

    /// The boom's number of sections N.
    pub fn sections(&self) -> usize {
        self.k_scale.len()
    }

    /// The number of dimensions, N + 3.
    pub fn dimensions(&self) -> usize {
        self.sections() + 3
    }

    /// Index of the damping scale in a [`StructurePoint`] (N + 1).
    pub fn damping_index(&self) -> usize {
        self.sections() + 1
    }

    /// Index of the line's concrete density in a [`StructurePoint`] (N + 2).
    pub fn density_index(&self) -> usize {
        self.sections() + 2
    }

    /// The ranges in the order of a [`StructurePoint`].
    pub fn ranges(&self) -> Vec<Range> {
        let mut r = vec![self.stiffness_scale];
        r.extend_from_slice(&self.k_scale);
        r.extend([self.damping_scale, self.line_density]);
        r
    }

    /// This box with dimension `i`'s range (in the order of a [`StructurePoint`]) set to
    /// `range`.
    pub fn with_range(&self, i: usize, range: Range) -> StructureBox {
        let mut b = self.clone();
        match i {
            STIFFNESS => b.stiffness_scale = range,
            j if j == self.damping_index() => b.damping_scale = range,
            j if j == self.density_index() => b.line_density = range,
            j => b.k_scale[j - 1] = range,
        }
        b
    }

    /// The names of the dimensions, as a report says them (`stiffness_scale`,
    /// `k_scale[2]` … `k_scale[N+1]`, `damping_scale`, `line_density`).
    pub fn names(&self) -> Vec<String> {
        (0..self.dimensions())
            .map(|i| name_of(i, self.sections()))
            .collect()
    }

    /// The Boom parameter that holds the `end` (`lower` or `upper`) of dimension `i`'s range
    /// (`stiffness_scale_lower`, `k_scale_upper[3]`, …).
    pub fn parameter(&self, i: usize, end: &str) -> String {
        parameter_of(i, self.sections(), end)
    }

    /// The box the Boom's parameters give for a boom of `sections` sections
    /// (`stiffness_scale_lower`/`_upper`, `k_scale_lower[2..N+1]`/`_upper`,
    /// `damping_scale_lower`/`_upper`, `line_density_lower`/`_upper`), validated
    /// ([`StructureBox::validate`]); errors name the parameter. `k_scale_*[1]` are unused
    /// (the slewing joint is disregarded).
    pub fn from_parameters_of(
        store: &impl Parameters,
        sections: usize,
    ) -> Result<StructureBox, String> {
        let r = ranges_from_parameters(store, sections)?;
        Ok(StructureBox {
            stiffness_scale: r[STIFFNESS],
            k_scale: r[1..=sections].to_vec(),
            damping_scale: r[sections + 1],
            line_density: r[sections + 2],
        })
    }

    /// [`StructureBox::from_parameters_of`] the shipped boom's six sections.
    pub fn from_parameters(store: &impl Parameters) -> Result<StructureBox, String> {
        StructureBox::from_parameters_of(store, DOF)
    }

    /// The box, or an error naming the parameter: a lower end above its upper end, an end
    /// not finite or not above zero.
    pub fn validate(&self) -> Result<(), String> {
        validate_ranges(&self.ranges())
    }

    /// True if `p` lies in the box (every dimension within its range).
    pub fn contains(&self, p: &[f64]) -> bool {
        p.len() == self.dimensions()
            && self
                .ranges()
                .iter()
                .zip(p)
                .all(|((lo, hi), x)| lo <= x && x <= hi)
    }

    /// The dimensions whose range is not a point.
    pub fn free(&self) -> Vec<usize> {
        let r = self.ranges();
        (0..r.len()).filter(|&i| r[i].0 < r[i].1).collect()
    }

    /// The box's midpoint.
    pub fn midpoint(&self) -> StructurePoint {
        self.ranges()
            .iter()
            .map(|(lo, hi)| 0.5 * (lo + hi))
            .collect()
    }

    /// Every vertex of the box (2^free of them; a fixed dimension at its value).
    pub fn vertices(&self) -> Vec<StructurePoint> {
        vertices_of(&self.ranges())
    }

    /// `p` moved into the box, dimension by dimension.
    pub fn clamp(&self, p: &[f64]) -> StructurePoint {
        let r = self.ranges();
        p.iter()
            .zip(&r)
            .map(|(x, (lo, hi))| x.clamp(*lo, *hi))
            .collect()
    }
}

/// The name of dimension `i` of a box over a boom of `sections` sections, as a report says
/// it (`stiffness_scale`, `k_scale[2]` … `k_scale[sections + 1]`, `damping_scale`,
/// `line_density`).
pub fn name_of(i: usize, sections: usize) -> String {
    match i {
        STIFFNESS => "stiffness_scale".to_string(),
        j if j == sections + 1 => "damping_scale".to_string(),
        j if j == sections + 2 => "line_density".to_string(),
        j => format!("k_scale[{}]", j + 1),
    }
}

/// The Boom parameter that holds the `end` (`lower` or `upper`) of dimension `i`'s range in
/// a box over a boom of `sections` sections.
pub fn parameter_of(i: usize, sections: usize, end: &str) -> String {
    match i {
        STIFFNESS => format!("stiffness_scale_{end}"),
        j if j == sections + 1 => format!("damping_scale_{end}"),
        j if j == sections + 2 => format!("line_density_{end}"),
        j => format!("k_scale_{end}[{}]", j + 1),
    }
}

/// The ranges of the structure box over a boom of `sections` sections that the Boom's
/// parameters give (`stiffness_scale_*`, `k_scale_*[2..sections+1]`, `damping_scale_*`,
/// `line_density_*`), in a point's order, validated; errors name the parameter.
/// `k_scale_*[1]` are unused (the slewing joint is disregarded) and still refused when they
/// could not be scales.
pub fn ranges_from_parameters(
    store: &impl Parameters,
    sections: usize,
) -> Result<Vec<Range>, String> {
    check_range(
        ("k_scale_lower[1]", "k_scale_upper[1]"),
        (
            store.real("k_scale_lower[1]")?,
            store.real("k_scale_upper[1]")?,
        ),
    )?;
    let ranges = (0..sections + 3)
        .map(|i| {
            Ok((
                store.real(&parameter_of(i, sections, "lower"))?,
                store.real(&parameter_of(i, sections, "upper"))?,
            ))
        })
        .collect::<Result<Vec<Range>, String>>()?;
    validate_ranges(&ranges)?;
    Ok(ranges)
}

/// The ranges of a box over a boom of any number of sections (N + 3, a point's order), or
/// an error naming the parameter ([`StructureBox::validate`]).
fn validate_ranges(ranges: &[Range]) -> Result<(), String> {
    let sections = ranges.len() - 3;
    for (i, range) in ranges.iter().enumerate() {
        check_range(
            (
                &parameter_of(i, sections, "lower"),
                &parameter_of(i, sections, "upper"),
            ),
            *range,
        )?;
    }
    Ok(())
}

/// Every vertex of the box of `ranges` (2^free of them; a fixed dimension at its value), in
/// the order of [`StructureBox::vertices`].
fn vertices_of(ranges: &[Range]) -> Vec<Vec<f64>> {
    let free: Vec<usize> = (0..ranges.len())
        .filter(|&i| ranges[i].0 < ranges[i].1)
        .collect();
    (0..1usize << free.len())
        .map(|bits| {
            let mut p: Vec<f64> = ranges.iter().map(|(lo, _)| *lo).collect();
            for (k, &i) in free.iter().enumerate() {
                if bits >> k & 1 == 1 {
                    p[i] = ranges[i].1;
                }
            }
            p
        })
        .collect()
}

/// The range `(lo, hi)` of the parameters `(lower, upper)`, or an error naming them: an end
/// not finite, a lower end not above zero or above the upper end.
fn check_range((lower, upper): (&str, &str), (lo, hi): Range) -> Result<(), String> {
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(format!(
            "{lower} = {lo}, {upper} = {hi}: both must be finite"
        ));
    }
    if !(lo > 0.0) {
        return Err(format!("{lower} = {lo} must be above 0"));
    }
    if lo > hi {
        return Err(format!("{lower} = {lo} is above {upper} = {hi}"));
    }
    Ok(())
}

/// The Boom of `base` (its line filled with concrete of `base_density`, kg/m³) with the
/// structure `p`: k_j scaled by p's common and joint scales, the damping by its damping
/// scale (the joint dampers; or α of C = α M, resolved for `base` first — a first-mode ratio
/// becomes the α it gives there, for every structure but the nominal one: the dampers are
/// physical, the ratio follows from them), the line's mass per metre by p's density over
/// `base_density` (an empty line stays empty). `p` equal to every scale 1 and `base_density`
/// gives `base` itself.
pub fn apply(base: &BoomParams, base_density: f64, p: &[f64]) -> Result<BoomParams, String> {
    for_sections!(base.sections(), N => apply_of::<N>(base, base_density, p),
        n => Err(no_such_boom(n)))
}

/// [`apply`] for a boom of `N` sections: `p` holds the common stiffness scale, the scales
/// of joints 2..N+1, the damping scale and the density (N + 3 values, [`names_of`]).
pub fn apply_of<const N: usize>(
    base: &BoomParams,
    base_density: f64,
    p: &[f64],
) -> Result<BoomParams, String> {
    let (damping, density) = (N + 1, N + 2);
    if p.len() != N + 3 || base.sections() != N {
        return Err(format!(
            "a structure of {} values for a boom of {} sections (expected {} values, {N} sections)",
            p.len(),
            base.sections(),
            N + 3
        ));
    }
    let mut out = base.clone();
    for j in 1..=N {
        out.stiffness[j] = base.stiffness[j] * (p[STIFFNESS] * p[j]);
    }
    match base.damping_model {
        DampingModel::Joints => {
            for j in 1..=N {
                out.damping[j] = base.damping[j] * p[damping];
            }
        }
        DampingModel::MassProportional(alpha) => {
            let alpha = match alpha {
                Alpha::Given(a) => a,
                Alpha::FirstModeRatio(_) => {
                    Structure::new(base, &Chain::<N>::of_sections(&base.length, &base.pose))?
                        .mass_damping_alpha
                }
            };
            // the dampers are physical: α (the nominal one, scaled) holds for every other
            // structure, whose first-mode ratio it sets; the nominal structure keeps its
            // variant (and its bits)
            let nominal = (0..N + 3).all(|i| {
                if i == density {
                    p[i] == base_density
                } else {
                    p[i] == 1.0
                }
            });
            if !nominal {
                out.damping_model =
                    DampingModel::MassProportional(Alpha::Given(alpha * p[damping]));
            }
        }
    }
    if p[density] != base_density {
        out.line_mass = base.line_mass * (p[density] / base_density);
    }
    Ok(out)
}

/// The error of a boom of `n` sections, a count the model does not take.
fn no_such_boom(n: usize) -> String {
    format!("a boom of {n} sections: the model takes 3 to 7")
}

/// A damping ratio at or below this counts as undamped in [`check`] (the eigenvalues of an
/// undamped boom give ratios of order 1e-16, not exactly 0).
pub const UNDAMPED: f64 = 1e-9;

/// The structure `p` named by its free dimensions (`stiffness_scale = 0.9, line_density =
/// 2450 kg/m³`), for errors and reports.
pub fn describe(b: &StructureBox, p: &[f64]) -> String {
    describe_ranges(&b.ranges(), p)
}

/// [`describe`] for the ranges of a box over a boom of any number of sections (N + 3 of
/// them, in a point's order) and a point `p` of it.
fn describe_ranges(ranges: &[Range], p: &[f64]) -> String {
    let sections = ranges.len() - 3;
    let free: Vec<usize> = (0..ranges.len())
        .filter(|&i| ranges[i].0 < ranges[i].1)
        .collect();
    if free.is_empty() {
        return "the known structure".into();
    }
    free.iter()
        .map(|&i| {
            let unit = if i == sections + 2 { " kg/m³" } else { "" };
            format!("{} = {}{unit}", name_of(i, sections), p[i])
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The box checked against the boom of `base` (its line filled with concrete of
/// `base_density`, kg/m³): [`StructureBox::validate`]; at every vertex the boom holds its
/// pose (K + K_g positive definite: a vertex where it does not is refused by name, with the
/// reason [`Structure::new`] gives); and at the damping scale's lower end every mode of the
/// box's midpoint structure is damped (ζ above [`UNDAMPED`]), else the error names
/// `damping_scale_lower` and the mode.
pub fn check(base: &BoomParams, base_density: f64, b: &StructureBox) -> Result<(), String> {
    if b.sections() != base.sections() {
        return Err(format!(
            "a structure box of {} sections for a boom of {}",
            b.sections(),
            base.sections()
        ));
    }
    for_sections!(base.sections(), N => check_of::<N>(base, base_density, &b.ranges()),
        n => Err(no_such_boom(n)))
}

/// [`check`] for a boom of `N` sections and the ranges of its box (N + 3, in a point's
/// order: [`ranges_from_parameters`]).
pub fn check_of<const N: usize>(
    base: &BoomParams,
    base_density: f64,
    ranges: &[Range],
) -> Result<(), String> {
    validate_ranges(ranges)?;
    let structure = |params: &BoomParams| {
        Structure::new(
            params,
            &Chain::<N>::of_sections(&params.length, &params.pose),
        )
    };
    for v in vertices_of(ranges) {
        let params = apply_of::<N>(base, base_density, &v)?;
        structure(&params).map_err(|e| {
            format!(
                "the structure box's vertex {}: {e}",
                describe_ranges(ranges, &v)
            )
        })?;
    }
    let mut least: Vec<f64> = ranges.iter().map(|(lo, hi)| 0.5 * (lo + hi)).collect();
    least[N + 1] = ranges[N + 1].0;
    let params = apply_of::<N>(base, base_density, &least)?;
    let modes = structure(&params)?.try_modes()?;
    for (n, m) in modes.iter().enumerate() {
        if !(m.damping > UNDAMPED) {
            return Err(format!(
                "damping_scale_lower = {} leaves mode {} ({:.4} Hz) undamped (damping ratio {})",
                ranges[N + 1].0,
                n + 1,
                m.frequency,
                m.damping
            ));
        }
    }
    Ok(())
}

/// What the Boom FMU checks of a boom of any number of sections (3 to 7) at initialisation,
/// beyond its parameters: that the structure box of `store`'s parameters fits it
/// ([`ranges_from_parameters`], [`check_of`], with the line's density at the box's
/// midpoint) and that it holds its pose ([`Structure::new`]); the error is the one the FMU
/// gives.
pub fn check_parameters(params: &BoomParams, store: &impl Parameters) -> Result<(), String> {
    fn holds<const N: usize>(p: &BoomParams, store: &impl Parameters) -> Result<(), String> {
        let ranges = ranges_from_parameters(store, N)?;
        let (lower, upper) = ranges[N + 2];
        check_of::<N>(p, 0.5 * (lower + upper), &ranges)?;
        Structure::new(p, &Chain::<N>::of_sections(&p.length, &p.pose)).map(|_| ())
    }
    for_sections!(params.sections(), N => holds::<N>(params, store),
        n => Err(no_such_boom(n)))
}

/// The undamped natural frequencies (Hz, ascending; one per section) of the Boom of
/// `params`.
pub fn natural_frequencies(params: &BoomParams) -> Result<Vec<f64>, String> {
    fn of<const N: usize>(p: &BoomParams) -> Result<Vec<f64>, String> {
        let chain = Chain::<N>::of_sections(&p.length, &p.pose);
        Ok(Structure::<N>::new(p, &chain)?
            .natural_frequencies()
            .to_vec())
    }
    for_sections!(params.sections(), N => of::<N>(params),
        n => Err(no_such_boom(n)))
}

/// Each natural frequency's smallest and largest value (Hz) over the box's vertices: exact
/// over the stiffness scales (monotone), an estimate where the density varies.
pub fn frequency_ranges(
    base: &BoomParams,
    base_density: f64,
    b: &StructureBox,
) -> Result<Vec<Range>, String> {
    let mut out = vec![(f64::INFINITY, f64::NEG_INFINITY); base.sections()];
    for v in b.vertices() {
        let f = natural_frequencies(&apply(base, base_density, &v)?)?;
        for (o, f) in out.iter_mut().zip(f) {
            *o = (o.0.min(f), o.1.max(f));
        }
    }
    Ok(out)
}

/// The structures along the common stiffness scale — every other dimension at the box's
/// midpoint, and at each of the box's vertices in them (a mode's resonance ridge runs
/// across the box: the density moves the frequency too) — where one of the first `modes`
/// natural frequencies meets one of the first `harmonics` harmonics k / `stroke_period`
/// (s) of the stroke: the interior peaks a vertex misses. Each is found by bisection (the
/// frequency is monotone in the scale) to 1e-12 of the scale's range.
pub fn resonant_points(
    base: &BoomParams,
    base_density: f64,
    b: &StructureBox,
    stroke_period: f64,
    modes: usize,
    harmonics: usize,
) -> Result<Vec<StructurePoint>, String> {
    let (lo, hi) = b.stiffness_scale;
    let mut out = Vec::new();
    if !(hi > lo) {
        return Ok(out);
    }
    // the lines: through the midpoint and through every vertex of the other dimensions
    let mut lines = vec![b.midpoint()];
    for v in b.vertices() {
        if v[STIFFNESS] == lo && !lines.contains(&v) {
            lines.push(v);
        }
    }
    for line in lines {
        let at = |s: f64| {
            let mut p = line.clone();
            p[STIFFNESS] = s;
            p
        };
        let frequencies = |s: f64| natural_frequencies(&apply(base, base_density, &at(s))?);
        let (f_lo, f_hi) = (frequencies(lo)?, frequencies(hi)?);
        for n in 0..modes.min(base.sections()) {
            for k in 1..=harmonics {
                let target = k as f64 / stroke_period;
                if !(f_lo[n] <= target && target <= f_hi[n]) {
                    continue;
                }
                let (mut a, mut c) = (lo, hi);
                while c - a > 1e-12 * (hi - lo) {
                    let m = 0.5 * (a + c);
                    if frequencies(m)?[n] < target {
                        a = m;
                    } else {
                        c = m;
                    }
                }
                out.push(at(0.5 * (a + c)));
            }
        }
    }
    Ok(out)
}

/// How [`search`] searches.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchOptions {
    /// Latin-hypercube points beside the vertices and the candidates.
    pub lhs: usize,
    /// Seed of the Latin hypercube.
    pub seed: u64,
    /// The pattern search starts from this many of the best points found before it.
    pub starts: usize,
    /// The pattern search's first step, as a fraction of each range.
    pub first_step: f64,
    /// Its last step, as a fraction of each range: finer than a resonance's half-power
    /// width in a stiffness scale (4 ζ₁: 1.5 % at ζ₁ = 0.37 %).
    pub resolution: f64,
    /// A move counts only if it raises the value by more than this fraction of it (the
    /// refinement stops once the maximum moves by less).
    pub tolerance: f64,
}

impl Default for SearchOptions {
    fn default() -> Self {
        SearchOptions {
            lhs: 16,
            seed: 1,
            starts: 3,
            first_step: 0.1,
            resolution: 1e-3,
            tolerance: 1e-4,
        }
    }
}

/// The stages of [`search`], in order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// The box's vertices.
    Vertices,
    /// The given candidates (e.g. [`resonant_points`]).
    Candidates,
    /// The Latin-hypercube points.
    LatinHypercube,
    /// The pattern search from the best points.
    Refinement,
}

/// What [`search`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchOutcome {
    /// The structure with the largest value.
    pub best: StructurePoint,
    /// Its value.
    pub value: f64,
    /// Per stage: its evaluations and the largest value known after it.
    pub stages: Vec<(Stage, usize, f64)>,
}

impl SearchOutcome {
    /// Evaluations in all.
    pub fn evaluations(&self) -> usize {
        self.stages.iter().map(|s| s.1).sum()
    }
}

/// A deterministic generator of uniform numbers in [0, 1) (splitmix64).
struct Uniform(u64);

impl Uniform {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `n` Latin-hypercube points of the box: in every free dimension one point in each of `n`
/// equal strata, at a random place in it, the strata paired at random.
pub fn latin_hypercube(b: &StructureBox, n: usize, seed: u64) -> Vec<StructurePoint> {
    let (r, free) = (b.ranges(), b.free());
    let mut rng = Uniform(seed);
    let mut points = vec![b.midpoint(); n];
    for &i in &free {
        let mut strata: Vec<usize> = (0..n).collect();
        for k in (1..n).rev() {
            strata.swap(k, (rng.next() * (k + 1) as f64) as usize);
        }
        for (p, s) in points.iter_mut().zip(strata) {
            p[i] = r[i].0 + (s as f64 + rng.next()) / n as f64 * (r[i].1 - r[i].0);
        }
    }
    points
}

/// The largest value of `f` over the box (see the module documentation for the method):
/// the vertices, `candidates` (moved into the box), `options.lhs` Latin-hypercube points,
/// then from each of the `options.starts` best points a pattern search — each free
/// dimension stepped up and down, a move counting if it raises the value by more than
/// `options.tolerance` of it, a step that moved doubled (up to the first), one that found
/// nothing halved — from
/// `options.first_step` down to `options.resolution` of each range. An error of `f` ends the
/// search with it.
pub fn search(
    b: &StructureBox,
    candidates: &[StructurePoint],
    options: &SearchOptions,
    f: impl Fn(&StructurePoint) -> Result<f64, String>,
) -> Result<SearchOutcome, String> {
    b.validate()?;
    let mut known: Vec<(StructurePoint, f64)> = Vec::new();
    let mut stages = Vec::new();
    let mut evaluate = |points: Vec<StructurePoint>,
                        stage: Stage,
                        known: &mut Vec<(StructurePoint, f64)>|
     -> Result<(), String> {
        let count = points.len();
        for p in points {
            let v = f(&p)?;
            known.push((p, v));
        }
        let best = known.iter().map(|k| k.1).fold(f64::NEG_INFINITY, f64::max);
        stages.push((stage, count, best));
        Ok(())
    };
    evaluate(b.vertices(), Stage::Vertices, &mut known)?;
    evaluate(
        candidates.iter().map(|c| b.clamp(c)).collect(),
        Stage::Candidates,
        &mut known,
    )?;
    evaluate(
        latin_hypercube(b, options.lhs, options.seed),
        Stage::LatinHypercube,
        &mut known,
    )?;
    // the pattern search from the best points
    let mut order: Vec<usize> = (0..known.len()).collect();
    order.sort_by(|&x, &y| known[y].1.total_cmp(&known[x].1));
    let (r, free) = (b.ranges(), b.free());
    let mut refined = 0;
    let mut best = known[order[0]].clone();
    for &start in order.iter().take(options.starts) {
        let (mut x, mut value) = known[start].clone();
        let mut step = options.first_step;
        while step >= options.resolution && !free.is_empty() {
            let mut moved = false;
            for &i in &free {
                for sign in [1.0, -1.0] {
                    let mut y = x.clone();
                    y[i] = (x[i] + sign * step * (r[i].1 - r[i].0)).clamp(r[i].0, r[i].1);
                    if y[i] == x[i] {
                        continue;
                    }
                    let v = f(&y)?;
                    refined += 1;
                    if v > value + options.tolerance * value.abs() {
                        (x, value, moved) = (y, v, true);
                    }
                }
            }
            // a step that moved is doubled (a ridge is walked in few steps), one that
            // found nothing halved
            step = if moved {
                (2.0 * step).min(options.first_step)
            } else {
                0.5 * step
            };
        }
        if value > best.1 {
            best = (x, value);
        }
    }
    stages.push((Stage::Refinement, refined, best.1));
    Ok(SearchOutcome {
        best: best.0,
        value: best.1,
        stages,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The six-section box's damping scale and density indices.
    const DAMPING: usize = DOF + 1;
    const DENSITY: usize = DOF + 2;
    use crate::steady::{steady_state, PeriodicInputs};
    use crate::BENDS;

    const DENSITY_KG_M3: f64 = 2400.0;

    fn typical() -> StructureBox {
        StructureBox {
            stiffness_scale: (0.9, 1.1),
            damping_scale: (0.5, 2.0),
            ..StructureBox::known(DENSITY_KG_M3)
        }
    }

    #[test]
    fn the_shipped_box_is_the_typical_one_read_from_the_parameters() {
        use model_params::{Named, Starts};
        let shipped = StructureBox::from_parameters(&Starts(crate::starts::STARTS)).unwrap();
        assert_eq!(
            shipped,
            StructureBox {
                line_density: (2350.0, 2450.0),
                ..typical()
            }
        );
        // a reversed range, named by its parameters
        let mut named: Vec<(String, String)> = crate::starts::STARTS
            .iter()
            .map(|(n, v)| (n.to_string(), v.to_string()))
            .collect();
        named.push(("k_scale_lower[3]".into(), "1.05".into()));
        named.push(("k_scale_upper[3]".into(), "0.95".into()));
        assert_eq!(
            StructureBox::from_parameters(&Named(named)),
            Err("k_scale_lower[3] = 1.05 is above k_scale_upper[3] = 0.95".into())
        );
    }

    #[test]
    fn a_bad_range_is_refused_by_name() {
        let mut b = typical();
        assert_eq!(b.validate(), Ok(()));
        b.k_scale[2] = (1.2, 1.1);
        assert_eq!(
            b.validate(),
            Err("k_scale_lower[4] = 1.2 is above k_scale_upper[4] = 1.1".into())
        );
        let mut b = typical();
        b.damping_scale = (0.0, 2.0);
        assert_eq!(
            b.validate(),
            Err("damping_scale_lower = 0 must be above 0".into())
        );
        let mut b = typical();
        b.line_density = (f64::NAN, 2450.0);
        assert!(b
            .validate()
            .unwrap_err()
            .starts_with("line_density_lower = NaN"));
    }

    #[test]
    fn a_box_the_boom_cannot_hold_or_that_leaves_a_mode_undamped_is_refused_by_name() {
        let base = BoomParams::defaults();
        assert_eq!(check(&base, DENSITY_KG_M3, &typical()), Ok(()));
        // the softest vertex: every spring at a thousandth, the densest line
        let mut b = typical();
        b.stiffness_scale = (1e-3, 1.1);
        let e = check(&base, DENSITY_KG_M3, &b).unwrap_err();
        assert!(
            e.starts_with("the structure box's vertex stiffness_scale = 0.001, damping_scale = 0.5: the boom cannot hold the pose"),
            "{e}"
        );
        assert!(e.contains("K + K_g is not positive definite"), "{e}");
        // no joint damper: no scale of the dampers damps a mode
        let mut lame = base.clone();
        lame.damping_model = DampingModel::Joints;
        lame.damping = vec![0.0; 7];
        let e = check(&lame, DENSITY_KG_M3, &typical()).unwrap_err();
        assert!(
            e.starts_with("damping_scale_lower = 0.5 leaves mode "),
            "{e}"
        );
        assert!(e.contains("undamped"), "{e}");
    }

    #[test]
    fn the_known_structure_is_the_boom_itself_and_each_scale_acts_on_its_own() {
        let base = BoomParams::defaults();
        let known = StructureBox::known(DENSITY_KG_M3);
        assert_eq!(known.vertices().len(), 1);
        assert_eq!(
            apply(&base, DENSITY_KG_M3, &known.midpoint()).unwrap(),
            base
        );
        let mut p = known.midpoint();
        (p[STIFFNESS], p[3], p[DAMPING], p[DENSITY]) = (1.1, 0.8, 0.5, 2450.0);
        let q = apply(&base, DENSITY_KG_M3, &p).unwrap();
        for j in 1..7 {
            let scale = if j == 3 { 1.1 * 0.8 } else { 1.1 };
            assert_eq!(q.stiffness[j], base.stiffness[j] * scale, "k[{}]", j + 1);
            assert_eq!(q.damping[j], base.damping[j] * 0.5, "c[{}]", j + 1);
        }
        assert!((q.line_mass - base.line_mass * 2450.0 / 2400.0).abs() < 1e-12);
        // mass-proportional damping: the α of the nominal first-mode ratio, scaled
        let alpha_base = BoomParams {
            damping_model: DampingModel::MassProportional(Alpha::FirstModeRatio(0.02)),
            ..base
        };
        let nominal = Structure::new(
            &alpha_base,
            &Chain::new(&alpha_base.length, &alpha_base.pose),
        )
        .unwrap()
        .mass_damping_alpha;
        let q = apply(&alpha_base, DENSITY_KG_M3, &p).unwrap();
        assert_eq!(
            q.damping_model,
            DampingModel::MassProportional(Alpha::Given(0.5 * nominal))
        );
    }

    #[test]
    fn every_natural_frequency_rises_with_the_stiffness_scale() {
        let base = BoomParams::defaults();
        let b = typical();
        let mut last = vec![0.0; DOF];
        for k in 0..=8 {
            let mut p = b.midpoint();
            p[STIFFNESS] = 0.9 + 0.025 * k as f64;
            let f = natural_frequencies(&apply(&base, DENSITY_KG_M3, &p).unwrap()).unwrap();
            for n in 0..DOF {
                assert!(f[n] > last[n], "mode {} at scale {}", n + 1, p[STIFFNESS]);
            }
            last = f;
        }
        // the range over the box is at the stiffness scale's two ends (the damping, which
        // moves no undamped frequency, anywhere); not √s: gravity's K_g is not scaled
        let ranges = frequency_ranges(&base, DENSITY_KG_M3, &b).unwrap();
        let at = |s: f64| {
            let mut p = b.midpoint();
            p[STIFFNESS] = s;
            natural_frequencies(&apply(&base, DENSITY_KG_M3, &p).unwrap()).unwrap()
        };
        let (low, high) = (at(0.9), at(1.1));
        for n in 0..DOF {
            assert_eq!(ranges[n], (low[n], high[n]), "mode {}", n + 1);
            assert!(high[n] / low[n] != (1.1f64 / 0.9).sqrt());
        }
    }

    #[test]
    fn a_resonant_point_puts_the_mode_on_the_harmonic() {
        let base = BoomParams::defaults();
        let b = typical();
        let f1 = natural_frequencies(&base).unwrap()[0];
        let period = 1.0 / (1.03 * f1); // the first harmonic 3 % above the nominal mode
        let points = resonant_points(&base, DENSITY_KG_M3, &b, period, 1, 1).unwrap();
        // one on the line through the midpoint, one through each damping end (the density
        // is known here)
        assert_eq!(points.len(), 3);
        assert_eq!(points[0][DAMPING], 1.25);
        for p in &points {
            let f = natural_frequencies(&apply(&base, DENSITY_KG_M3, p).unwrap()).unwrap();
            assert!((f[0] * period - 1.0).abs() < 1e-9, "{}", f[0] * period);
            assert!(p[STIFFNESS] > 1.0 && p[STIFFNESS] < 1.1);
        }
        // a harmonic outside the box's frequency range gives none
        assert!(
            resonant_points(&base, DENSITY_KG_M3, &b, 1.0 / (1.2 * f1), 1, 1)
                .unwrap()
                .is_empty()
        );
    }

    /// The largest value of `f` over a grid of `n` × `m` points of the (stiffness, damping)
    /// plane of `b`.
    fn grid_max(b: &StructureBox, n: usize, m: usize, f: &dyn Fn(&StructurePoint) -> f64) -> f64 {
        let mut best = f64::NEG_INFINITY;
        for i in 0..n {
            for j in 0..m {
                let mut p = b.midpoint();
                p[STIFFNESS] = b.stiffness_scale.0
                    + (b.stiffness_scale.1 - b.stiffness_scale.0) * i as f64 / (n - 1) as f64;
                p[DAMPING] = b.damping_scale.0
                    + (b.damping_scale.1 - b.damping_scale.0) * j as f64 / (m - 1) as f64;
                best = best.max(f(&p));
            }
        }
        best
    }

    #[test]
    fn the_search_finds_a_narrow_interior_peak_the_vertices_miss() {
        let b = typical();
        // a resonance-like ridge at stiffness 1.0312, 1.5 % wide, larger at less damping
        let f = |p: &StructurePoint| {
            let x = (p[STIFFNESS] - 1.0312) / 0.0075;
            Ok(1.0 / (1.0 + x * x) / p[DAMPING])
        };
        let outcome = search(&b, &[], &SearchOptions::default(), f).unwrap();
        let truth = 1.0 / 0.5;
        assert!(outcome.stages[0].2 < 0.05 * truth, "the vertices miss it");
        assert!(outcome.value > truth * (1.0 - 1e-3), "{outcome:?}");
        let grid = grid_max(&b, 41, 21, &|p| f(p).unwrap());
        assert!(outcome.value >= grid * (1.0 - 1e-3));
        assert!(outcome.evaluations() < 41 * 21, "{}", outcome.evaluations());
    }

    /// One stroke of a load like the pump's: a pulse at each changeover on the six bends,
    /// radius 1 kN, along the sections of the default pose.
    fn stroke(period: f64, step: f64) -> PeriodicInputs {
        let n = (period / step).round() as usize;
        let base = BoomParams::defaults();
        let mut phi = 0.0;
        let directions: [[f64; 2]; BENDS] = std::array::from_fn(|b| {
            phi += base.pose[b + 1];
            [phi.cos(), phi.sin()]
        });
        let pulse = |t: f64| {
            if t < 0.25 {
                (std::f64::consts::PI * t / 0.25).sin()
            } else {
                0.0
            }
        };
        PeriodicInputs {
            step,
            mid: (0..n)
                .map(|k| {
                    std::array::from_fn(|b| {
                        2000.0 * pulse(k as f64 * step) * (1.0 - 0.1 * b as f64)
                    })
                })
                .collect(),
            radius: vec![[1000.0; BENDS]; n],
            directions,
        }
    }

    #[test]
    fn over_stiffness_and_damping_the_search_reaches_the_dense_grids_steady_maximum() {
        let base = BoomParams::defaults();
        let b = typical();
        let f1 = natural_frequencies(&base).unwrap()[0];
        let period = 1.0 / (1.04 * f1); // resonance inside the box, not at a vertex
        let load = stroke(period, 0.01);
        let tip = |p: &StructurePoint| -> Result<f64, String> {
            Ok(steady_state(&apply(&base, DENSITY_KG_M3, p)?, &load)?.bound[DOF])
        };
        let candidates = resonant_points(&base, DENSITY_KG_M3, &b, period, 2, 3).unwrap();
        assert!(!candidates.is_empty());
        let outcome = search(&b, &candidates, &SearchOptions::default(), tip).unwrap();
        let grid = grid_max(&b, 41, 21, &|p| tip(p).unwrap());
        assert!(
            outcome.value >= grid * (1.0 - 1e-3),
            "search {} against the grid's {grid}",
            outcome.value
        );
        assert!(outcome.evaluations() < 41 * 21, "{}", outcome.evaluations());
        eprintln!(
            "steady tip bound over the box: {} m at {:?} in {} evaluations ({:?}); grid {grid} m",
            outcome.value,
            (outcome.best[STIFFNESS], outcome.best[DAMPING]),
            outcome.evaluations(),
            outcome.stages
        );
        // at the resonance, less damping is worse: the damping range's lower end
        assert_eq!(outcome.best[DAMPING], b.damping_scale.0);
        // the bound of the nominal structure is below the box's
        assert!(tip(&StructureBox::known(DENSITY_KG_M3).midpoint()).unwrap() < outcome.value);
    }

    /// A box over a boom of four sections: four joint scales, its dimensions named for
    /// joints 2..5 and indexed N + 1, N + 2; its structures scale that boom's own k and c;
    /// it is checked against that boom and refused against another count; its search finds
    /// a function's maximum at the box's corner.
    #[test]
    fn a_box_over_four_sections_has_four_joint_scales() {
        let base = crate::test_booms::sections(4);
        let b = StructureBox {
            stiffness_scale: (0.9, 1.1),
            damping_scale: (0.5, 2.0),
            ..StructureBox::known_of(4, DENSITY_KG_M3)
        };
        assert_eq!(b.dimensions(), 7);
        assert_eq!((b.damping_index(), b.density_index()), (5, 6));
        assert_eq!(
            b.names(),
            [
                "stiffness_scale",
                "k_scale[2]",
                "k_scale[3]",
                "k_scale[4]",
                "k_scale[5]",
                "damping_scale",
                "line_density"
            ]
        );
        assert_eq!(b.parameter(4, "upper"), "k_scale_upper[5]");
        assert_eq!(b.vertices().len(), 4);
        assert_eq!(check(&base, DENSITY_KG_M3, &b), Ok(()));
        let e = check(&crate::test_booms::sections(5), DENSITY_KG_M3, &b).unwrap_err();
        assert!(
            e.contains("a structure box of 4 sections for a boom of 5"),
            "{e}"
        );
        let mut p = b.midpoint();
        (p[STIFFNESS], p[3], p[5]) = (1.1, 0.8, 0.5);
        let q = apply(&base, DENSITY_KG_M3, &p).unwrap();
        assert_eq!(q.stiffness[3], base.stiffness[3] * (1.1 * 0.8));
        assert_eq!(q.stiffness[4], base.stiffness[4] * 1.1);
        assert_eq!(q.damping[2], base.damping[2] * 0.5);
        assert_eq!(natural_frequencies(&q).unwrap().len(), 4);
        let outcome = search(&b, &[], &SearchOptions::default(), |p| {
            Ok(p[STIFFNESS] / p[b.damping_index()])
        })
        .unwrap();
        assert_eq!((outcome.best[STIFFNESS], outcome.best[5]), (1.1, 0.5));
    }
}
