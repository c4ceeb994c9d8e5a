//! `boomsim package --boom FILE --out DIR`: a truck's FMUs and systems from its boom file
//! (`boom_file`), made from the shipped ones without a compiler.
//!
//! The shipped systems (`boom-pumping.ssp`, `boom-pumping-fmi3.ssp` beside boomsim) hold the
//! Boom and PipelineForce FMUs. Each FMU's model description gets the file's values as its
//! start values and, if any changed, a guid of its own; `resources/start-values.txt`
//! (`model_params::packaged`) gives the same values to the library, which accepts the new
//! guid only with that file. The libraries are copied unchanged: one per platform serves
//! every truck. DIR gets `fmu/` (FMI 2.0), `fmu3/` (FMI 3.0), `systems/` (both systems) and
//! the boom file as `boom.toml`, written atomically.

use crate::boom_file::BoomFile;
use crate::error::{file_error, Error, Result};
use model_params::packaged::{self, PackagedStarts};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// `boomsim package`'s arguments.
#[derive(clap::Args)]
pub struct PackageArgs {
    /// The boom file (TOML, docs/boom-file.md), e.g. booms/paper-53m.toml.
    #[arg(long)]
    pub boom: PathBuf,
    /// Output directory: fmu/, fmu3/, systems/ and boom.toml (written atomically).
    #[arg(long)]
    pub out: PathBuf,
    /// Replace DIR even if it is not a previous package.
    #[arg(long)]
    pub force: bool,
}

/// The sections the shipped FMUs are built for.
const BUILT_SECTIONS: usize = 6;

/// The two FMUs of a system and the file's values for each: (entry name, FMU, values).
fn fmus(boom: &BoomFile) -> [(&'static str, &[(String, f64)]); 2] {
    [
        ("Boom.fmu", boom.boom_values()),
        ("PipelineForce.fmu", boom.pipeline_values()),
    ]
}

/// What [`package`] wrote.
#[derive(Debug, Clone)]
pub struct Packaged {
    /// The FMI 2.0 system (`systems/boom-pumping.ssp`).
    pub system: PathBuf,
    /// The FMI 3.0 system (`systems/boom-pumping-fmi3.ssp`).
    pub system_fmi3: PathBuf,
    /// Start values changed from the shipped FMUs', Boom's and PipelineForce's.
    pub changed: [usize; 2],
}

/// `boomsim package`.
pub fn from_command_line(args: &PackageArgs) -> Result<()> {
    let boom = BoomFile::load(&args.boom)?;
    let done = package(&boom, &args.out, args.force)?;
    println!(
        "Packaged boom {:?} ({} sections, reach {:.3} m) from {}: {} Boom and {} PipelineForce start values differ from the shipped boom's{}. FMUs in {}/fmu (FMI 2.0) and {}/fmu3 (FMI 3.0); systems {} and {}.",
        boom.name,
        boom.sections.len(),
        boom.reach(),
        args.boom.display(),
        done.changed[0],
        done.changed[1],
        if done.changed == [0, 0] { " (the shipped FMUs, unchanged)" } else { "" },
        args.out.display(),
        args.out.display(),
        done.system.display(),
        done.system_fmi3.display()
    );
    Ok(())
}

/// Writes `out` (fmu/, fmu3/, systems/, boom.toml) for `boom`; an existing `out` is
/// replaced only if it is a previous package, or with `force`.
pub fn package(boom: &BoomFile, out: &Path, force: bool) -> Result<Packaged> {
    let n = boom.sections.len();
    if n != BUILT_SECTIONS {
        return Err(file_error(
            &boom.path,
            format!(
                "{n} sections: the Boom and PipelineForce FMUs this boomsim packages are built for {BUILT_SECTIONS} sections (booms of 3 to 7 sections are not yet supported)"
            ),
        ));
    }
    check_holds(boom)?;
    let shipped = crate::shipped::default_system();
    let shipped3 = shipped.with_file_name("boom-pumping-fmi3.ssp");
    let dir = cosim::outdir::ResultDir::open(out, ".package", "package", force)?;
    for d in ["fmu", "fmu3", "systems"] {
        dir.create_dir(d)?;
    }
    let mut changed = [0; 2];
    // the FMI 2.0 descriptions give the FMI 3.0 arrays their element names, by FMU
    let mut elements: std::collections::BTreeMap<&str, Elements> = Default::default();
    let mut systems = Vec::new();
    for (ssp, fmu_dir, name) in [
        (&shipped, "fmu", "boom-pumping.ssp"),
        (&shipped3, "fmu3", "boom-pumping-fmi3.ssp"),
    ] {
        let mut entries = read_zip(ssp)?;
        for (i, (file, values)) in fmus(boom).into_iter().enumerate() {
            let entry = format!("resources/{file}");
            let Some(slot) = entries.iter_mut().find(|e| e.name == entry) else {
                return Err(file_error(
                    ssp,
                    format!("the shipped system has no {entry} (run scripts/package.sh)"),
                ));
            };
            let which = format!("{}!{entry}", ssp.display());
            let arrays = elements.entry(file).or_default();
            let (b, count) = rewrite_fmu(&slot.bytes, values, boom, arrays, &which)?;
            changed[i] = count;
            dir.write_bytes(&format!("{fmu_dir}/{file}"), &b)?;
            slot.bytes = b;
        }
        systems.push((name, entries));
    }
    for (name, mut entries) in systems {
        if changed != [0, 0] {
            // the paper's literal reading sets the paper's stiffnesses: not this truck's
            entries.retain(|e| !e.name.ends_with("paper-literal.ssv"));
        }
        dir.write_bytes(&format!("systems/{name}"), &write_zip(&entries)?)?;
    }
    dir.write("boom.toml", &boom.text)?;
    dir.finish()?;
    Ok(Packaged {
        system: out.join("systems").join("boom-pumping.ssp"),
        system_fmi3: out.join("systems").join("boom-pumping-fmi3.ssp"),
        changed,
    })
}

/// The FMI 2.0 scalar names of the FMI 3.0 arrays, in order (`m` → `m[1]`…`m[7]`),
/// collected from the FMI 2.0 descriptions.
type Elements = Vec<(String, Vec<String>)>;

/// `fmu` (an FMU archive) with `values` as start values of its model description; returns
/// the archive and how many values changed. Unchanged, the archive is returned as it is.
fn rewrite_fmu(
    fmu: &[u8],
    values: &[(String, f64)],
    boom: &BoomFile,
    elements: &mut Elements,
    which: &str,
) -> Result<(Vec<u8>, usize)> {
    let entries = read_zip_bytes(fmu, which)?;
    let bad = |m: String| Error::Input(format!("{which}: {m}"));
    let md = entries
        .iter()
        .find(|e| e.name == "modelDescription.xml")
        .ok_or_else(|| bad("no modelDescription.xml".into()))?;
    let mut xml = String::from_utf8(md.bytes.clone()).map_err(|e| bad(e.to_string()))?;
    let fmi3 = xml.contains("fmiVersion=\"3.0\"");
    if !fmi3 {
        elements.extend(array_elements(&xml));
    }
    let mut changes = Vec::new();
    for (name, value) in values {
        let text = format!("{value:?}");
        // an unchanged value keeps the description's own spelling
        let differs =
            |old: &str| old.trim().parse::<f64>().map(f64::to_bits) != Ok(value.to_bits());
        let changed = if fmi3 {
            set_start_3(&mut xml, name, &text, differs, elements)
        } else {
            set_start_2(&mut xml, name, &text, differs)
        }
        .map_err(bad)?;
        if changed {
            changes.push((name.clone(), text));
        }
    }
    if changes.is_empty() {
        return Ok((fmu.to_vec(), 0));
    }
    let key = if fmi3 { "instantiationToken" } else { "guid" };
    let old_guid = attribute(&xml, key).ok_or_else(|| bad(format!("no {key}")))?;
    let guid = derived_guid(&old_guid, &changes);
    xml = xml.replacen(
        &format!("{key}=\"{old_guid}\""),
        &format!("{key}=\"{guid}\""),
        1,
    );
    if let Some(d) = attribute(&xml, "description") {
        let mine = format!("{}: {d}", crate::html::escape(&boom.name));
        xml = xml.replacen(
            &format!("description=\"{d}\""),
            &format!("description=\"{mine}\""),
            1,
        );
    }
    let count = changes.len();
    let starts = PackagedStarts {
        guid,
        base: old_guid,
        values: changes,
    };
    let comment = format!(
        "The start values of boom {:?} (boomsim package of {}) that differ from the library's built-in ones.",
        boom.name,
        boom.path.display()
    );
    let file = format!("resources/{}", packaged::FILE);
    let mut out: Vec<Entry> = entries.into_iter().filter(|e| e.name != file).collect();
    for e in &mut out {
        if e.name == "modelDescription.xml" {
            e.bytes = xml.clone().into_bytes();
        }
    }
    out.push(Entry {
        name: file,
        bytes: packaged::render(&comment, &starts).into_bytes(),
        mode: None,
    });
    Ok((write_zip(&out)?, count))
}

/// The value of attribute `key` on the root element (the first occurrence).
fn attribute(xml: &str, key: &str) -> Option<String> {
    let at = xml.find(&format!(" {key}=\""))? + key.len() + 3;
    let end = xml[at..].find('"')?;
    Some(xml[at..at + end].to_string())
}

/// Sets the start of FMI 2.0 scalar `name` to `text` if `differs` says so of the old one;
/// returns whether it did.
fn set_start_2(
    xml: &mut String,
    name: &str,
    text: &str,
    differs: impl Fn(&str) -> bool,
) -> std::result::Result<bool, String> {
    let open = xml
        .find(&format!("<ScalarVariable name=\"{name}\""))
        .ok_or_else(|| format!("the model description has no variable {name}"))?;
    let close = open
        + xml[open..]
            .find("</ScalarVariable>")
            .ok_or_else(|| format!("{name}: unterminated"))?;
    let (at, end) = start_span(xml, open, close, name)?;
    let changed = differs(&xml[at..end]);
    if changed {
        xml.replace_range(at..end, text);
    }
    Ok(changed)
}

/// Sets the start of `name` (FMI 2.0 spelling: an array element `m[2]` or a scalar) in an
/// FMI 3.0 description to `text` if `differs` says so of the old one; returns whether it
/// did. `elements` are the FMU's arrays with their FMI 2.0 element names.
fn set_start_3(
    xml: &mut String,
    name: &str,
    text: &str,
    differs: impl Fn(&str) -> bool,
    elements: &Elements,
) -> std::result::Result<bool, String> {
    let (base, position) = match name.split_once('[') {
        Some((base, _)) => {
            let list = elements
                .iter()
                .find(|(b, _)| b == base)
                .ok_or_else(|| format!("no array {base} in the FMI 2.0 description"))?;
            let p = list.1.iter().position(|e| e == name);
            (base, Some(p.ok_or_else(|| format!("no element {name}"))?))
        }
        None => (name, None),
    };
    let open = xml
        .find(&format!("<Float64 name=\"{base}\""))
        .ok_or_else(|| format!("the model description has no Float64 variable {base}"))?;
    let close = open
        + xml[open..]
            .find('>')
            .ok_or_else(|| format!("{base}: unterminated"))?;
    let (at, end) = start_span(xml, open, close, base)?;
    let start = xml[at..end].to_string();
    let new = match position {
        None if differs(&start) => text.to_string(),
        None => return Ok(false),
        Some(p) => {
            let mut parts: Vec<&str> = start.split_whitespace().collect();
            let slot = parts
                .get_mut(p)
                .ok_or_else(|| format!("{base}: the start has no element {}", p + 1))?;
            if !differs(slot) {
                return Ok(false);
            }
            *slot = text;
            parts.join(" ")
        }
    };
    xml.replace_range(at..end, &new);
    Ok(true)
}

/// Where the value of `start="…"` between `open` and `close` is.
fn start_span(
    xml: &str,
    open: usize,
    close: usize,
    name: &str,
) -> std::result::Result<(usize, usize), String> {
    let at = open
        + xml[open..close]
            .find(" start=\"")
            .ok_or_else(|| format!("{name} has no start value"))?
        + 8;
    let end = at
        + xml[at..]
            .find('"')
            .ok_or_else(|| format!("{name}: unterminated start"))?;
    Ok((at, end))
}

/// The arrays of an FMI 2.0 description: each base name with its element names in order.
fn array_elements(xml: &str) -> Elements {
    let mut out: Elements = Vec::new();
    for part in xml.split("<ScalarVariable name=\"").skip(1) {
        let Some(name) = part.split('"').next() else {
            continue;
        };
        if let Some((base, _)) = name.split_once('[') {
            match out.iter_mut().find(|(b, _)| b == base) {
                Some((_, list)) => list.push(name.to_string()),
                None => out.push((base.to_string(), vec![name.to_string()])),
            }
        }
    }
    out
}

/// A guid for a description changed from `old` by `changes` (deterministic: the same
/// truck packages to the same guid).
fn derived_guid(old: &str, changes: &[(String, String)]) -> String {
    let mut text = old.to_string();
    for (n, v) in changes {
        text.push_str(&format!("\n{n}={v}"));
    }
    // FNV-1a, 64 bits, twice with different offsets: 128 bits
    let fnv = |offset: u64| {
        text.bytes().fold(offset, |h, b| {
            (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
        })
    };
    let (a, b) = (fnv(0xcbf2_9ce4_8422_2325), fnv(0x6c62_272e_07bb_0142));
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

/// One file of a zip archive: its name, its bytes and its Unix permissions if it has them
/// (an FMU's library keeps its mode bits).
struct Entry {
    name: String,
    bytes: Vec<u8>,
    mode: Option<u32>,
}

/// Every entry of the zip archive at `path`, in order.
fn read_zip(path: &Path) -> Result<Vec<Entry>> {
    let bytes = std::fs::read(path).map_err(|e| {
        file_error(
            path,
            format!("cannot read the shipped system (run scripts/package.sh): {e}"),
        )
    })?;
    read_zip_bytes(&bytes, &path.display().to_string())
}

/// Every entry of a zip archive in memory; errors name `which`.
fn read_zip_bytes(bytes: &[u8], which: &str) -> Result<Vec<Entry>> {
    let bad = |e: String| Error::Input(format!("{which}: {e}"));
    let mut zip =
        zip::ZipArchive::new(std::io::Cursor::new(bytes)).map_err(|e| bad(e.to_string()))?;
    let mut out = Vec::with_capacity(zip.len());
    for i in 0..zip.len() {
        let mut f = zip.by_index(i).map_err(|e| bad(e.to_string()))?;
        if f.is_dir() {
            continue;
        }
        let mut b = Vec::with_capacity(f.size() as usize);
        f.read_to_end(&mut b).map_err(|e| bad(e.to_string()))?;
        out.push(Entry {
            name: f.name().to_string(),
            bytes: b,
            mode: f.unix_mode(),
        });
    }
    Ok(out)
}

/// A zip archive (deflated) of `entries`.
fn write_zip(entries: &[Entry]) -> Result<Vec<u8>> {
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let deflated = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let fail = |e: String| Error::Input(format!("cannot write an archive: {e}"));
    for e in entries {
        let options = match e.mode {
            Some(mode) => deflated.unix_permissions(mode),
            None => deflated,
        };
        zip.start_file(e.name.as_str(), options)
            .map_err(|x| fail(x.to_string()))?;
        zip.write_all(&e.bytes).map_err(|x| fail(x.to_string()))?;
    }
    Ok(zip.finish().map_err(|e| fail(e.to_string()))?.into_inner())
}

/// Refuses a six-section truck whose Boom the FMU would refuse at initialisation (its
/// parameters, a pose its structure cannot hold, its structure box), naming the file.
fn check_holds(boom: &BoomFile) -> Result<()> {
    let mut named: Vec<(String, String)> = boom_model::starts::STARTS
        .iter()
        .map(|(n, v)| (n.to_string(), v.to_string()))
        .collect();
    named.extend(
        boom.boom_values()
            .iter()
            .map(|(n, x)| (n.clone(), format!("{x:?}"))),
    );
    let refuse = |e: String| {
        file_error(
            &boom.path,
            format!("the Boom FMU would refuse this boom: {e}"),
        )
    };
    let params = boom_model::params::BoomParams::from_parameters(&model_params::Named(named))
        .map_err(refuse)?;
    let chain = boom_model::kinematics::Chain::new(&params.length, &params.pose);
    boom_model::structure::Structure::new(&params, &chain).map_err(refuse)?;
    Ok(())
}

/// A truck of `--boom FILE` packaged for one command into a temporary folder, which lives
/// as long as this value.
pub struct Truck {
    _folder: tempfile::TempDir,
    /// The boom file.
    pub boom: BoomFile,
    /// Its packaged FMUs and systems.
    pub packaged: Packaged,
}

impl Truck {
    /// `file` read and packaged.
    pub fn package(file: &Path) -> Result<Truck> {
        let boom = BoomFile::load(file)?;
        let folder = tempfile::Builder::new()
            .prefix("boomsim-boom-")
            .tempdir()
            .map_err(|e| Error::Input(format!("cannot create a temporary folder: {e}")))?;
        let packaged = package(&boom, &folder.path().join("package"), false)?;
        Ok(Truck {
            _folder: folder,
            boom,
            packaged,
        })
    }

    /// `boom NAME (FILE)`, for summaries.
    pub fn label(&self) -> String {
        format!("boom {:?} ({})", self.boom.name, self.boom.path.display())
    }

    /// `boom NAME`: the truck without where its file is (its values are in the settings).
    pub fn name(&self) -> String {
        format!("boom {:?}", self.boom.name)
    }
}

/// The system a command runs: `system` (default the shipped one), or the FMI 2.0 system of
/// the truck of `boom` (then `system` must not be given: the truck is the system).
pub fn system_of(system: Option<PathBuf>, boom: Option<&Path>) -> Result<(PathBuf, Option<Truck>)> {
    match (system, boom) {
        (Some(s), Some(b)) => Err(Error::Input(format!(
            "both a system ({}) and --boom {}: give one (--boom packages that truck's system)",
            s.display(),
            b.display()
        ))),
        (_, Some(b)) => {
            let truck = Truck::package(b)?;
            Ok((truck.packaged.system.clone(), Some(truck)))
        }
        (s, None) => Ok((s.unwrap_or_else(crate::shipped::default_system), None)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MD2: &str = r#"<fmiModelDescription fmiVersion="2.0" guid="{g}" description="Boom">
    <ScalarVariable name="m[1]" valueReference="1"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="m[2]" valueReference="2"><Real unit="kg" start="3352.785"/></ScalarVariable>
    <ScalarVariable name="d1" valueReference="9"><Real start="1.05"/></ScalarVariable>"#;
    const MD3: &str = r#"<fmiModelDescription fmiVersion="3.0" instantiationToken="{g}">
    <Float64 name="m" valueReference="1" unit="kg" start="1 3352.785"><Dimension start="2"/></Float64>
    <Float64 name="d1" valueReference="9" start="1.05"/>"#;

    #[test]
    fn start_values_are_set_by_name_in_both_versions() {
        let elements = array_elements(MD2);
        assert_eq!(
            elements,
            vec![(
                "m".to_string(),
                vec!["m[1]".to_string(), "m[2]".to_string()]
            )]
        );
        let differs = |old: &str| old != "3352.785" && old != "1.05";
        let mut x2 = MD2.to_string();
        assert!(!set_start_2(&mut x2, "m[2]", "3352.785", differs).unwrap());
        assert_eq!(x2, MD2);
        assert!(set_start_2(&mut x2, "m[2]", "5000.0", |_| true).unwrap());
        assert!(x2.contains(r#"<Real unit="kg" start="5000.0"/>"#), "{x2}");
        assert!(x2.contains(r#"name="m[1]" valueReference="1"><Real start="1"/>"#));
        let mut x3 = MD3.to_string();
        assert!(!set_start_3(&mut x3, "m[2]", "3352.785", differs, &elements).unwrap());
        assert_eq!(x3, MD3);
        assert!(set_start_3(&mut x3, "m[2]", "5000.0", |_| true, &elements).unwrap());
        assert!(set_start_3(&mut x3, "d1", "2.0", |_| true, &elements).unwrap());
        assert!(
            x3.contains(r#"start="1 5000.0""#)
                && x3.contains(r#"name="d1" valueReference="9" start="2.0""#),
            "{x3}"
        );
        assert!(set_start_2(&mut x2, "m[9]", "1", |_| true)
            .unwrap_err()
            .contains("no variable m[9]"));
        assert!(set_start_3(&mut x3, "m[9]", "1", |_| true, &elements)
            .unwrap_err()
            .contains("no element m[9]"));
        assert_eq!(attribute(MD2, "guid").as_deref(), Some("{g}"));
    }

    #[test]
    fn a_changed_truck_gets_its_own_stable_guid() {
        let a = derived_guid("{g}", &[("m[2]".into(), "5000.0".into())]);
        assert_eq!(a, derived_guid("{g}", &[("m[2]".into(), "5000.0".into())]));
        assert_ne!(a, derived_guid("{g}", &[("m[2]".into(), "5000.5".into())]));
        assert_eq!(a.len(), 38, "{a}");
        assert!(
            a.starts_with('{') && a.ends_with('}') && a.matches('-').count() == 4,
            "{a}"
        );
    }
}
