//! The boom file: a truck's boom in TOML (documented in `docs/boom-file.md`), its sections
//! from the turret outwards with their lengths, masses, joint stiffnesses and dampers,
//! working angles and admissible ranges, and the delivery line. It becomes the start values
//! of that truck's Boom and PipelineForce FMUs (`boomsim package`, `--boom FILE`).
//!
//! Units: m, kg, N·m/rad, N·m·s/rad, deg (the FMUs' own). Every error names the file, the
//! section (1 = the first section above the turret, at joint 2) and the field; an unknown
//! field is an error (a typo must not be ignored).

use crate::error::{file_error, Result};
use model_params::{Parameters, Starts};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The fewest and the most sections a boom file may have.
pub use model_params::SECTION_COUNTS as SECTIONS;

/// One section as written: every field optional here, so that a missing one is named by
/// [`BoomFile::parse`] with its section and unit.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSection {
    length: Option<f64>,
    mass: Option<f64>,
    stiffness: Option<f64>,
    damping: Option<f64>,
    pose: Option<f64>,
    range: Option<[f64; 2]>,
}

/// The delivery line as written.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLine {
    diameter: Option<f64>,
    mass_per_metre: Option<f64>,
}

/// The turret (joint 1, the slew; disregarded in plane) as written.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTurret {
    mass: Option<f64>,
    length: Option<f64>,
    radius: Option<f64>,
    stiffness: Option<f64>,
    damping: Option<f64>,
    slew: Option<f64>,
    slew_range: Option<[f64; 2]>,
}

/// The pipe from the pump to the first bend as written.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawInlet {
    length: Option<f64>,
    rise: Option<f64>,
}

/// The file as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    name: Option<String>,
    note: Option<String>,
    #[serde(default)]
    section: Vec<RawSection>,
    #[serde(default)]
    line: RawLine,
    #[serde(default)]
    turret: RawTurret,
    #[serde(default)]
    inlet: RawInlet,
}

/// One boom section (from the turret outwards) with the joint at its root.
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    /// Length (m): the D-H link length, and the pipe's length along the section.
    pub length: f64,
    /// Mass of the section's steel and cylinders (kg), without the concrete in the line.
    pub mass: f64,
    /// Stiffness of the joint at the section's root (N·m/rad), > 0.
    pub stiffness: f64,
    /// That joint's damper (N·m·s/rad), ≥ 0.
    pub damping: f64,
    /// The joint's working angle (deg, D-H: relative to the previous section; the first
    /// section's from the horizontal).
    pub pose: f64,
    /// The joint's admissible angles (deg, lower and upper end).
    pub range: (f64, f64),
}

/// A boom read from its file, checked.
#[derive(Debug, Clone, PartialEq)]
pub struct BoomFile {
    /// The file it was read from.
    pub path: PathBuf,
    /// Its text, as read (what a package keeps as its `boom.toml`).
    pub text: String,
    /// Its name (free text, shown in reports; the file's stem if not given).
    pub name: String,
    /// Free text about where the values come from, if given.
    pub note: Option<String>,
    /// The sections, from the turret outwards (3 to 7).
    pub sections: Vec<Section>,
    /// The Boom FMU's parameters the file sets.
    boom: Values,
    /// The PipelineForce FMU's parameters the file sets.
    pipeline: Values,
}

/// The default working range of a joint (deg) that the file does not give: the shipped
/// Boom's, by role — the first section luffs as joint 2 does, every other folds as joint 3.
fn default_range(section: usize) -> std::result::Result<(f64, f64), String> {
    let joint = if section == 1 { 2 } else { 3 };
    Ok((
        boom_start(&format!("pose_lower[{joint}]"))?,
        boom_start(&format!("pose_upper[{joint}]"))?,
    ))
}

/// `(FMI 2.0 name, value)` of FMU parameters.
type Values = Vec<(String, f64)>;

/// A start value of the shipped Boom FMU (the default of a field).
fn boom_start(name: &str) -> std::result::Result<f64, String> {
    Starts(boom_model::starts::STARTS).real(name)
}

/// A start value of the shipped PipelineForce FMU.
fn pipeline_start(name: &str) -> std::result::Result<f64, String> {
    Starts(pipeline_force_model::starts::STARTS).real(name)
}

/// `value`, which must be positive (`positive`) or not negative, as field `field` (unit).
fn check_sign(
    field: &str,
    value: f64,
    unit: &str,
    positive: bool,
) -> std::result::Result<(), String> {
    match positive {
        true if !(value > 0.0) || !value.is_finite() => {
            Err(format!("{field} = {value} {unit} must be positive"))
        }
        false if !(value >= 0.0) || !value.is_finite() => {
            Err(format!("{field} = {value} {unit} must not be negative"))
        }
        _ => Ok(()),
    }
}

/// Section `i` (0 = the first above the turret) checked.
fn section(i: usize, s: &RawSection) -> std::result::Result<Section, String> {
    let at = |field: &str| format!("section {} (joint {}): {field}", i + 1, i + 2);
    let need = |value: Option<f64>, field: &str, unit: &str| {
        value.ok_or_else(|| format!("{} is missing ({unit}; it has no default)", at(field)))
    };
    let section = Section {
        length: need(s.length, "length", "m")?,
        mass: need(s.mass, "mass", "kg")?,
        stiffness: need(s.stiffness, "stiffness", "N·m/rad")?,
        damping: need(s.damping, "damping", "N·m·s/rad")?,
        pose: need(s.pose, "pose", "deg")?,
        range: match s.range {
            Some([lo, hi]) => (lo, hi),
            None => default_range(i + 1)?,
        },
    };
    check_sign(&at("length"), section.length, "m", true)?;
    check_sign(&at("mass"), section.mass, "kg", true)?;
    check_sign(&at("stiffness"), section.stiffness, "N·m/rad", true)?;
    check_sign(&at("damping"), section.damping, "N·m·s/rad", false)?;
    check_angle(&at("pose"), &at("range"), section.pose, section.range)?;
    Ok(section)
}

/// The Boom's turret entries (index 1, `d1`), checked.
fn turret(t: &RawTurret) -> std::result::Result<Values, String> {
    let or = |value: Option<f64>, start: &str| value.map_or_else(|| boom_start(start), Ok);
    let slew = or(t.slew, "pose[1]")?;
    let slew_range = match t.slew_range {
        Some([lo, hi]) => (lo, hi),
        None => (boom_start("pose_lower[1]")?, boom_start("pose_upper[1]")?),
    };
    check_angle("turret: slew", "turret: slew_range", slew, slew_range)?;
    let (mass, length) = (or(t.mass, "m[1]")?, or(t.length, "l[1]")?);
    let (stiffness, damping, radius) = (
        or(t.stiffness, "k[1]")?,
        or(t.damping, "c[1]")?,
        or(t.radius, "d1")?,
    );
    check_sign("turret: mass", mass, "kg", true)?;
    check_sign("turret: length", length, "m", true)?;
    check_sign("turret: stiffness", stiffness, "N·m/rad", false)?;
    check_sign("turret: damping", damping, "N·m·s/rad", false)?;
    check_sign("turret: radius", radius, "m", false)?;
    Ok([
        ("m[1]", mass),
        ("l[1]", length),
        ("k[1]", stiffness),
        ("c[1]", damping),
        ("d1", radius),
        ("pose[1]", slew),
        ("pose_lower[1]", slew_range.0),
        ("pose_upper[1]", slew_range.1),
    ]
    .map(|(n, x)| (n.to_string(), x))
    .to_vec())
}

/// The Boom's and the PipelineForce's entries of the line and the inlet, checked:
/// (`line_mass`, the PipelineForce's `pipe_diameter`, `inlet_length`, `inlet_rise`).
fn line_and_inlet(
    line: &RawLine,
    inlet: &RawInlet,
) -> std::result::Result<((String, f64), Values), String> {
    let diameter = line
        .diameter
        .map_or_else(|| pipeline_start("pipe_diameter"), Ok)?;
    check_sign("line: diameter", diameter, "m", true)?;
    let line_mass = match line.mass_per_metre {
        Some(x) => x,
        None => line_mass_of(diameter)?,
    };
    check_sign("line: mass_per_metre", line_mass, "kg/m", false)?;
    let length = inlet
        .length
        .map_or_else(|| pipeline_start("inlet_length"), Ok)?;
    let rise = inlet
        .rise
        .map_or_else(|| pipeline_start("inlet_rise"), Ok)?;
    check_sign("inlet: length", length, "m", false)?;
    check_sign("inlet: rise", rise, "m", false)?;
    let pipeline = [
        ("pipe_diameter", diameter),
        ("inlet_length", length),
        ("inlet_rise", rise),
    ]
    .map(|(n, x)| (n.to_string(), x))
    .to_vec();
    Ok((("line_mass".to_string(), line_mass), pipeline))
}

impl BoomFile {
    /// Reads and checks `path`.
    pub fn load(path: &Path) -> Result<BoomFile> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| file_error(path, format!("cannot read the boom file: {e}")))?;
        BoomFile::parse(&text, path)
    }

    /// Parses and checks boom-file text; errors name `path`, the section and the field.
    pub fn parse(text: &str, path: &Path) -> Result<BoomFile> {
        let raw: RawFile =
            toml::from_str(text).map_err(|e| file_error(path, e.to_string().replace('\n', " ")))?;
        BoomFile::checked(raw, text, path).map_err(|e| file_error(path, e))
    }

    /// The boom of `raw`, read from `path`, checked.
    fn checked(raw: RawFile, text: &str, path: &Path) -> std::result::Result<BoomFile, String> {
        let n = raw.section.len();
        if !SECTIONS.contains(&n) {
            return Err(format!(
                "{n} [[section]] tables: a boom has {} to {} sections",
                SECTIONS.start(),
                SECTIONS.end()
            ));
        }
        let sections = raw
            .section
            .iter()
            .enumerate()
            .map(|(i, s)| section(i, s))
            .collect::<std::result::Result<Vec<_>, _>>()?;
        let mut boom = turret(&raw.turret)?;
        // the PipelineForce's section angles (an input, deg) start at the pose: the
        // turret's 90°, then each section's elevation, the D-H angles summed
        let mut pipeline = vec![("section_angle[1]".to_string(), 90.0)];
        let mut elevation = 0.0;
        for (i, s) in sections.iter().enumerate() {
            elevation += s.pose;
            pipeline.push((format!("section_angle[{}]", i + 2), elevation));
        }
        for (i, s) in sections.iter().enumerate() {
            let j = i + 2;
            boom.extend([
                (format!("m[{j}]"), s.mass),
                (format!("l[{j}]"), s.length),
                (format!("k[{j}]"), s.stiffness),
                (format!("c[{j}]"), s.damping),
                (format!("pose[{j}]"), s.pose),
                (format!("pose_lower[{j}]"), s.range.0),
                (format!("pose_upper[{j}]"), s.range.1),
            ]);
            pipeline.push((format!("l[{j}]"), s.length));
        }
        let (line_mass, rest) = line_and_inlet(&raw.line, &raw.inlet)?;
        boom.push(line_mass);
        pipeline.extend(rest);
        let name = match raw.name {
            Some(n) if !n.trim().is_empty() => n.trim().to_string(),
            Some(_) => return Err("name is empty".into()),
            None => path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "boom".into()),
        };
        Ok(BoomFile {
            path: path.to_path_buf(),
            text: text.to_string(),
            name,
            note: raw.note,
            sections,
            boom,
            pipeline,
        })
    }

    /// The Boom FMU's parameters the file sets, `(FMI 2.0 name, value)` in file order.
    pub fn boom_values(&self) -> &[(String, f64)] {
        &self.boom
    }

    /// The PipelineForce FMU's parameters the file sets.
    pub fn pipeline_values(&self) -> &[(String, f64)] {
        &self.pipeline
    }

    /// The boom's reach (m): the sum of its section lengths.
    pub fn reach(&self) -> f64 {
        self.sections.iter().map(|s| s.length).sum()
    }
}

/// Checks that `range` is a range (finite, lower end not above the upper) and holds
/// `angle`; messages name the two fields.
fn check_angle(
    angle_field: &str,
    range_field: &str,
    angle: f64,
    (lo, hi): (f64, f64),
) -> std::result::Result<(), String> {
    if !lo.is_finite() || !hi.is_finite() || !(lo <= hi) {
        return Err(format!(
            "{range_field} = [{lo}, {hi}] deg: the lower end must not be above the upper end"
        ));
    }
    if !angle.is_finite() || !(lo..=hi).contains(&angle) {
        return Err(format!(
            "{angle_field} = {angle} deg is outside the joint's range [{lo}, {hi}] deg"
        ));
    }
    Ok(())
}

/// The mass per metre (kg/m) of a full line of inner diameter `diameter` (m) at the
/// Boom's line density midpoint (`line_density_lower`/`_upper`: fresh concrete).
fn line_mass_of(diameter: f64) -> std::result::Result<f64, String> {
    let rho = 0.5 * (boom_start("line_density_lower")? + boom_start("line_density_upper")?);
    Ok(rho * std::f64::consts::PI * diameter * diameter / 4.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAPER: &str = include_str!("../../booms/paper-53m.toml");

    fn parse(text: &str) -> Result<BoomFile> {
        BoomFile::parse(text, Path::new("booms/x.toml"))
    }

    /// The paper's file with `from` replaced by `to` (which must occur).
    fn edited(from: &str, to: &str) -> String {
        assert!(PAPER.contains(from), "{from}");
        PAPER.replacen(from, to, 1)
    }

    #[test]
    fn the_papers_file_is_the_shipped_booms_start_values() {
        let b = parse(PAPER).unwrap();
        assert_eq!(b.name, "paper-53m");
        assert_eq!(b.sections.len(), 6);
        assert!((b.reach() - 53.295).abs() < 1e-9, "{}", b.reach());
        let boom = Starts(boom_model::starts::STARTS);
        for (name, value) in b.boom_values() {
            assert_eq!(
                boom.real(name).unwrap().to_bits(),
                value.to_bits(),
                "boom {name}"
            );
        }
        let pf = Starts(pipeline_force_model::starts::STARTS);
        for (name, value) in b.pipeline_values() {
            assert_eq!(
                pf.real(name).unwrap().to_bits(),
                value.to_bits(),
                "pf {name}"
            );
        }
        // every joint parameter of the Boom is set
        for array in ["m", "l", "k", "c", "pose", "pose_lower", "pose_upper"] {
            for j in 1..=7 {
                let name = format!("{array}[{j}]");
                assert!(b.boom_values().iter().any(|(n, _)| *n == name), "{name}");
            }
        }
    }

    #[test]
    fn bad_input_names_the_file_the_section_and_the_field() {
        let cases = [
            (edited("stiffness = 29246800.0", "stiffnes = 29246800.0"), "unknown field `stiffnes`"),
            (edited("length = 9.25\n", ""), "section 2 (joint 3): length is missing (m; it has no default)"),
            (edited("mass = 2241.339", "mass = -2241.339"), "section 2 (joint 3): mass = -2241.339 kg must be positive"),
            (edited("length = 9.25", "length = 0"), "section 2 (joint 3): length = 0 m must be positive"),
            (edited("stiffness = 29246800.0", "stiffness = 0"), "section 2 (joint 3): stiffness = 0 N·m/rad must be positive"),
            (edited("damping = 30000.0", "damping = -1"), "section 2 (joint 3): damping = -1 N·m·s/rad must not be negative"),
            (edited("range = [-90.0, 30.0]", "range = [30.0, -90.0]"), "section 2 (joint 3): range = [30, -90] deg: the lower end must not be above the upper end"),
            (edited("pose = -30.0", "pose = 150.0"), "section 2 (joint 3): pose = 150 deg is outside the joint's range [-90, 30] deg"),
            (edited("diameter = 0.125", "diameter = 0.0"), "line: diameter = 0 m must be positive"),
            (edited("[line]", "[lines]"), "unknown field `lines`"),
        ];
        for (text, want) in cases {
            let e = parse(&text).unwrap_err().to_string();
            assert!(
                e.contains("booms/x.toml") && e.contains(want),
                "{want}: {e}"
            );
        }
        // too few and too many sections
        let one = PAPER.find("[[section]]").unwrap();
        let sections: Vec<&str> = PAPER[one..].split_inclusive("\n\n").collect();
        let head = &PAPER[..one];
        let two = format!("{head}{}{}", sections[0], sections[1]);
        let e = parse(&two).unwrap_err().to_string();
        assert!(
            e.contains("2 [[section]] tables: a boom has 3 to 7 sections"),
            "{e}"
        );
        let eight = format!("{PAPER}\n{}{}", sections[1], sections[2]);
        let e = parse(&eight).unwrap_err().to_string();
        assert!(e.contains("8 [[section]] tables"), "{e}");
    }

    #[test]
    fn defaults_fill_what_the_model_has_one_for() {
        let text = "[[section]]\nlength = 10\nmass = 2000\nstiffness = 2e7\ndamping = 5e4\npose = 45\n\
                    [[section]]\nlength = 9\nmass = 1000\nstiffness = 1e7\ndamping = 2e4\npose = -20\n\
                    [[section]]\nlength = 8\nmass = 500\nstiffness = 5e6\ndamping = 1e4\npose = -20\n";
        let b = BoomFile::parse(text, Path::new("dir/my-truck.toml")).unwrap();
        assert_eq!(b.name, "my-truck");
        assert_eq!(b.sections[0].range, (10.0, 85.0));
        assert_eq!(b.sections[2].range, (-90.0, 30.0));
        let get = |v: &[(String, f64)], n: &str| v.iter().find(|(x, _)| x == n).unwrap().1;
        // a full DN125 line at 2400 kg/m³: 2400 π 0.125²/4
        assert!((get(b.boom_values(), "line_mass") - 29.452431127404).abs() < 1e-9);
        assert_eq!(
            get(b.pipeline_values(), "section_angle[4]"),
            45.0 - 20.0 - 20.0
        );
        assert_eq!(get(b.pipeline_values(), "inlet_length"), 8.0);
        assert_eq!(get(b.pipeline_values(), "l[4]"), 8.0);
        assert!(!b.pipeline_values().iter().any(|(n, _)| n == "l[5]"));
    }
}
