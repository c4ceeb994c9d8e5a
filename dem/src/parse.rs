//! Readers of LIGGGHTS output: thermo tables in the screen/log text, the decks' `BOOMSIM`
//! marker lines, `ERROR` lines, custom dumps (`id type x y z radius`) and the pipe deck's
//! whitespace force table. Every reader names the file and line of what it cannot read.

use super::error::{file_error, Result};
use std::collections::BTreeMap;
use std::path::Path;

/// One line of engine text, classified.
#[derive(Debug, Clone, PartialEq)]
pub enum Line {
    /// A thermo header (`Step Atoms KinEng ...`).
    ThermoHeader(Vec<String>),
    /// A thermo row under the last header.
    ThermoRow(Vec<f64>),
    /// `BOOMSIM phase <name> <steps>`.
    Phase(String, u64),
    /// `BOOMSIM value <name> <number>`.
    Value(String, f64),
    /// An engine error (the whole line, from `ERROR`).
    Error(String),
    /// Anything else.
    Other,
}

/// Classifies engine lines one at a time (thermo rows need the last header's width).
#[derive(Debug, Default)]
pub struct LineReader {
    columns: usize,
}

impl LineReader {
    /// Classifies one line.
    pub fn read(&mut self, line: &str) -> Line {
        let t = line.trim();
        if let Some(i) = t.find("ERROR") {
            // "ERROR: ..." or "ERROR on proc 0: ..."
            if i == 0 || t[..i].trim().is_empty() {
                return Line::Error(t.to_string());
            }
        }
        let tokens: Vec<&str> = t.split_whitespace().collect();
        if tokens.first() == Some(&"BOOMSIM") && tokens.len() == 4 {
            match (tokens[1], tokens[3].parse::<f64>()) {
                ("phase", Ok(n)) if n >= 0.0 => return Line::Phase(tokens[2].into(), n as u64),
                ("value", Ok(v)) => return Line::Value(tokens[2].into(), v),
                _ => {}
            }
        }
        if tokens.first() == Some(&"Step") && tokens.len() > 1 {
            self.columns = tokens.len();
            return Line::ThermoHeader(tokens.iter().map(|s| s.to_string()).collect());
        }
        if self.columns > 0 && tokens.len() == self.columns {
            let row: std::result::Result<Vec<f64>, _> =
                tokens.iter().map(|s| s.parse::<f64>()).collect();
            if let Ok(row) = row {
                return Line::ThermoRow(row);
            }
        }
        if t.starts_with("Loop time") {
            self.columns = 0;
        }
        Line::Other
    }
}

/// What a run printed: thermo columns (by header name, rows of every block concatenated),
/// marker values and phases, and the first error line.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EngineText {
    /// Thermo rows per column name.
    pub thermo: BTreeMap<String, Vec<f64>>,
    /// `BOOMSIM value` markers in order.
    pub values: Vec<(String, f64)>,
    /// `BOOMSIM phase` markers in order.
    pub phases: Vec<(String, u64)>,
    /// The first `ERROR` line.
    pub error: Option<String>,
}

impl EngineText {
    /// Reads a whole screen or log text.
    pub fn parse(text: &str) -> EngineText {
        let mut out = EngineText::default();
        let mut reader = EngineReader::default();
        for line in text.lines() {
            reader.feed(&mut out, line);
        }
        out
    }

    /// The last value of marker `name`.
    pub fn value(&self, name: &str) -> Option<f64> {
        self.values
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map(|(_, v)| *v)
    }

    /// The largest time step fraction of the Rayleigh time that `check/timestep/gran`
    /// reported (its first output, a thermo column `…ts[1]`), if present.
    pub fn rayleigh_fraction(&self) -> Option<f64> {
        self.thermo
            .keys()
            .find(|k| k.ends_with("ts[1]"))
            .and_then(|k| self.max_of(k))
    }

    /// The largest value of a thermo column, if present.
    pub fn max_of(&self, column: &str) -> Option<f64> {
        self.thermo
            .get(column)
            .map(|c| c.iter().cloned().fold(f64::NEG_INFINITY, f64::max))
    }
}

/// Collects an [`EngineText`] one line at a time (a run's screen output as it streams).
#[derive(Debug, Default)]
pub struct EngineReader {
    lines: LineReader,
    header: Vec<String>,
}

impl EngineReader {
    /// Adds one line to `out` and returns its classification.
    pub fn feed(&mut self, out: &mut EngineText, line: &str) -> Line {
        let kind = self.lines.read(line);
        match &kind {
            Line::ThermoHeader(h) => self.header = h.clone(),
            Line::ThermoRow(row) => {
                for (name, v) in self.header.iter().zip(row) {
                    out.thermo.entry(name.clone()).or_default().push(*v);
                }
            }
            Line::Phase(name, n) => out.phases.push((name.clone(), *n)),
            Line::Value(name, v) => out.values.push((name.clone(), *v)),
            Line::Error(e) => {
                out.error.get_or_insert_with(|| e.clone());
            }
            Line::Other => {}
        }
        kind
    }
}

/// One particle of a dump.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Particle {
    /// Atom id.
    pub id: u64,
    /// Atom type (1 aggregate, 2 mortar).
    pub kind: u32,
    /// Position (m).
    pub position: [f64; 3],
    /// Radius (m).
    pub radius: f64,
}

/// The last snapshot of a LIGGGHTS custom dump with (at least) `id type x y z radius`.
pub fn read_dump(path: &Path) -> Result<Vec<Particle>> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| file_error(path, format!("cannot read the dump: {e}")))?;
    parse_dump(&text).map_err(|(line, m)| file_error(path, format!("line {line}: {m}")))
}

/// Parses dump text; errors carry the 1-based line number.
pub fn parse_dump(text: &str) -> std::result::Result<Vec<Particle>, (usize, String)> {
    let lines: Vec<&str> = text.lines().collect();
    let start = lines
        .iter()
        .rposition(|l| l.starts_with("ITEM: ATOMS"))
        .ok_or((0, "no `ITEM: ATOMS` section".to_string()))?;
    let columns: Vec<&str> = lines[start].split_whitespace().skip(2).collect();
    let col = |name: &str| {
        columns
            .iter()
            .position(|c| *c == name)
            .ok_or((start + 1, format!("the dump has no `{name}` column")))
    };
    let (id, kind, x, y, z, r) = (
        col("id")?,
        col("type")?,
        col("x")?,
        col("y")?,
        col("z")?,
        col("radius")?,
    );
    // the atom count is two sections up: "ITEM: NUMBER OF ATOMS" then the number
    let count = lines[..start]
        .iter()
        .rposition(|l| l.starts_with("ITEM: NUMBER OF ATOMS"))
        .and_then(|i| lines.get(i + 1))
        .and_then(|l| l.trim().parse::<usize>().ok());
    let mut out = Vec::new();
    for (k, line) in lines.iter().enumerate().skip(start + 1) {
        if line.starts_with("ITEM:") {
            break;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() != columns.len() {
            return Err((
                k + 1,
                format!("{} fields, expected {}", f.len(), columns.len()),
            ));
        }
        let num = |i: usize| {
            f[i].parse::<f64>()
                .map_err(|_| (k + 1, format!("`{}` is not a number", f[i])))
        };
        if let Some(v) = f
            .iter()
            .find(|v| v.parse::<f64>().is_ok_and(|x| !x.is_finite()))
        {
            return Err((k + 1, format!("`{v}` is not finite (the run diverged)")));
        }
        out.push(Particle {
            id: num(id)? as u64,
            kind: num(kind)? as u32,
            position: [num(x)?, num(y)?, num(z)?],
            radius: num(r)?,
        });
    }
    if let Some(n) = count {
        if n != out.len() {
            return Err((
                start + 1,
                format!(
                    "{} atoms listed, the header says {n} (truncated dump?)",
                    out.len()
                ),
            ));
        }
    }
    Ok(out)
}

/// A whitespace table whose first `#` comment line names the columns.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Column names.
    pub columns: Vec<String>,
    /// Rows.
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// Reads the table file.
    pub fn read(path: &Path) -> Result<Table> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| file_error(path, format!("cannot read: {e}")))?;
        Table::parse(&text).map_err(|(line, m)| file_error(path, format!("line {line}: {m}")))
    }

    /// Parses the text; errors carry the 1-based line number.
    pub fn parse(text: &str) -> std::result::Result<Table, (usize, String)> {
        let mut columns: Option<Vec<String>> = None;
        let mut rows = Vec::new();
        for (k, line) in text.lines().enumerate() {
            let t = line.trim();
            if t.is_empty() {
                continue;
            }
            if let Some(rest) = t.strip_prefix('#') {
                if columns.is_none() {
                    columns = Some(rest.split_whitespace().map(String::from).collect());
                }
                continue;
            }
            let Some(cols) = &columns else {
                return Err((k + 1, "a data row before the `#` header line".into()));
            };
            let row: std::result::Result<Vec<f64>, _> =
                t.split_whitespace().map(|s| s.parse::<f64>()).collect();
            let row = row.map_err(|_| (k + 1, "a field is not a number".to_string()))?;
            if let Some(i) = row.iter().position(|x| !x.is_finite()) {
                let name = cols.get(i).map(String::as_str).unwrap_or("?");
                return Err((
                    k + 1,
                    format!("column `{name}` is {} (the run diverged)", row[i]),
                ));
            }
            if row.len() != cols.len() {
                return Err((
                    k + 1,
                    format!("{} fields, the header names {}", row.len(), cols.len()),
                ));
            }
            rows.push(row);
        }
        let columns = columns.ok_or((1, "no `#` header line naming the columns".to_string()))?;
        Ok(Table { columns, rows })
    }

    /// The column `name`, or an error naming it.
    pub fn column(&self, name: &str) -> std::result::Result<Vec<f64>, String> {
        let i =
            self.columns.iter().position(|c| c == name).ok_or_else(|| {
                format!("no column `{name}` (columns: {})", self.columns.join(" "))
            })?;
        Ok(self.rows.iter().map(|r| r[i]).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Recorded engine output (dem/tests/fixtures/dem, from smoke runs).
    fn fixture(name: &str) -> String {
        let p = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/dem")
            .join(name);
        std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
    }

    #[test]
    fn recorded_slump_output_has_its_phases_values_and_checks() {
        let t = EngineText::parse(&fixture("slump_stdout.txt"));
        let phases: Vec<&str> = t.phases.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(phases, ["fill", "cut", "settle", "lift", "flow", "done"]);
        let after_cut = t.value("after_cut").unwrap();
        assert!(t.error.is_none());
        // the thermo table of every run block, mapped by name
        let steps = &t.thermo["Step"];
        assert!(steps.len() > 50 && steps.windows(2).all(|w| w[1] >= w[0]));
        assert_eq!(t.thermo["Atoms"].len(), steps.len());
        let f = t.rayleigh_fraction().unwrap();
        assert!(f > 0.1 && f < 0.2, "{f}");
        // the dumps: the cut cone and the final pile hold the same particles
        let initial = parse_dump(&fixture("slump_initial.dump")).unwrap();
        let last = parse_dump(&fixture("slump_final.dump")).unwrap();
        assert_eq!(initial.len() as f64, after_cut);
        assert_eq!(last.len(), initial.len());
        assert!(
            initial
                .iter()
                .all(|p| p.position[2] + p.radius <= 0.15 + 1e-6),
            "cut at the cone height"
        );
    }

    #[test]
    fn recorded_pipe_output_parses_into_columns() {
        let t = Table::parse(&fixture("pipe_forces.txt")).unwrap();
        assert_eq!(t.columns.len(), 30);
        assert_eq!(t.columns[4], "bend1_fx");
        let bend = t.column("bend1_fx").unwrap();
        assert!(bend.iter().all(|x| x.is_finite()) && bend.iter().any(|x| x.abs() > 1.0));
        let s = EngineText::parse(&fixture("pipe_stdout.txt"));
        assert_eq!(
            s.phases.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>(),
            ["fill", "measure"]
        );
        assert_eq!(s.value("lost"), Some(0.0));
        assert!(s.thermo.contains_key("drivex") && s.rayleigh_fraction().is_some());
    }

    #[test]
    fn recorded_errors_and_time_step_warnings_are_found() {
        let t = EngineText::parse(&fixture("error_stdout.txt"));
        assert_eq!(
            t.error.as_deref(),
            Some("ERROR on proc 0: Cannot open mesh file cone.stl (./src/input_mesh_tri.cpp:105)")
        );
        // a deck run at 60 % of the Rayleigh time
        let t = EngineText::parse(&fixture("bigdt_stdout.txt"));
        assert!((t.rayleigh_fraction().unwrap() - 0.6).abs() < 1e-3);
    }

    #[test]
    fn lines_are_classified() {
        let mut r = LineReader::default();
        assert_eq!(
            r.read("Step Atoms KinEng"),
            Line::ThermoHeader(vec!["Step".into(), "Atoms".into(), "KinEng".into()])
        );
        assert_eq!(
            r.read("    1000    350   0.25 "),
            Line::ThermoRow(vec![1000.0, 350.0, 0.25])
        );
        assert_eq!(r.read("1000 350"), Line::Other, "wrong width");
        assert_eq!(
            r.read("BOOMSIM phase lift 5000"),
            Line::Phase("lift".into(), 5000)
        );
        assert_eq!(
            r.read("BOOMSIM value inserted 412"),
            Line::Value("inserted".into(), 412.0)
        );
        assert_eq!(
            r.read("ERROR: Cannot open mesh file cone.stl (../mesh.cpp:12)"),
            Line::Error("ERROR: Cannot open mesh file cone.stl (../mesh.cpp:12)".into())
        );
        assert!(matches!(r.read("ERROR on proc 0: x"), Line::Error(_)));
        assert_eq!(r.read("WARNING: no ERROR here"), Line::Other);
        assert_eq!(r.read("Loop time of 1.2 on 1 procs"), Line::Other);
        assert_eq!(r.read("1 2 3"), Line::Other, "no header after the loop");
    }

    #[test]
    fn dump_reads_the_last_snapshot_and_names_bad_lines() {
        let dump = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 2 0 0 0.1 0.004\n\
ITEM: TIMESTEP\n10\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 2 0 0 0.05 0.004\n2 1 0.1 0 0.0075 0.0075\n";
        let p = parse_dump(dump).unwrap();
        assert_eq!(p.len(), 2);
        assert_eq!(p[1].kind, 1);
        assert_eq!(p[0].position[2], 0.05);
        let truncated = &dump[..dump.len() - 23];
        let (line, m) = parse_dump(truncated).unwrap_err();
        assert!(
            line > 0 && (m.contains("truncated") || m.contains("fields")),
            "{m}"
        );
        let (_, m) = parse_dump("ITEM: ATOMS id type x y z\n1 1 0 0 0\n").unwrap_err();
        assert!(m.contains("radius"), "{m}");
    }

    #[test]
    fn table_maps_columns_by_the_header() {
        let t = Table::parse("# time fz\n0 1.5\n0.1 2.5\n").unwrap();
        assert_eq!(t.column("fz").unwrap(), vec![1.5, 2.5]);
        assert!(t.column("fx").unwrap_err().contains("no column `fx`"));
        assert_eq!(Table::parse("# a b\n1 2 3\n").unwrap_err().0, 2);
        let (line, m) = Table::parse("# a b\n1 2\n1 nan\n").unwrap_err();
        assert_eq!(line, 3);
        assert!(m.contains("column `b` is NaN"), "{m}");
        assert!(Table::parse("# a\n-inf\n").is_err());
        assert_eq!(Table::parse("1 2\n").unwrap_err().0, 1);
    }
}
