//! Force histories from a CSV file (e.g. exported from a DEM run) as an interval process.
//!
//! Format: a header line naming the columns, then one row per sample, comma-separated;
//! blank lines and lines starting with `#` are skipped. Required columns: `time` (s) and
//! `F2` … `F7` (N, force magnitude at the bend of each joint); optional `run` (an integer
//! id). Within each run the times must increase strictly. The value at time t is the linear
//! interpolation of each run (before its first time: the first value; after its last: the
//! last value, unless the table is periodic with its own length as period).
//!
//! - Several runs: the midpoint and radius at t are those of the per-time envelope over the
//!   runs, (max + min)/2 and (max − min)/2.
//! - One run: the midpoint is the run and the radius is `relative_radius` · |F|.

use crate::bends::BENDS;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One run: times and the six force columns.
#[derive(Debug, Clone, PartialEq)]
struct Run<const N: usize> {
    time: Vec<f64>,
    force: Vec<[f64; N]>,
}

impl<const N: usize> Run<N> {
    fn at(&self, t: f64) -> [f64; N] {
        let n = self.time.len();
        if t <= self.time[0] {
            return self.force[0];
        }
        if t >= self.time[n - 1] {
            return self.force[n - 1];
        }
        let k = self.time.partition_point(|&x| x <= t) - 1;
        let w = (t - self.time[k]) / (self.time[k + 1] - self.time[k]);
        std::array::from_fn(|b| self.force[k][b] * (1.0 - w) + self.force[k + 1][b] * w)
    }
}

/// The `# key = value` parameters of a force table's comment lines (what a table binds
/// beside its forces: `corr_time`, `table_periodic`, `force_model`, … as `boomsim dem pipe`
/// writes them); other comment lines are passed over. The table reader itself skips every
/// comment line.
pub fn table_parameters(text: &str) -> Vec<(String, String)> {
    text.lines()
        .filter_map(|l| l.trim().strip_prefix('#'))
        .filter_map(|l| l.split_once('='))
        .map(|(k, v)| (k.trim().to_string(), v.trim().to_string()))
        .filter(|(k, _)| !k.is_empty() && !k.contains(' '))
        .collect()
}

/// A loaded force table.
#[derive(Debug, Clone, PartialEq)]
pub struct ForceTable<const N: usize = BENDS> {
    runs: Vec<Run<N>>,
    relative_radius: f64,
    periodic: bool,
    start: f64,
    period: f64,
}

/// Resolves `name` against the FMU's resource location (a `file:` URI), unless absolute.
pub fn resolve(name: &str, resource_location: Option<&str>) -> PathBuf {
    let path = Path::new(name);
    if path.is_absolute() {
        return path.to_path_buf();
    }
    match resource_location.and_then(file_uri_to_path) {
        Some(dir) => dir.join(path),
        None => path.to_path_buf(),
    }
}

pub use model_params::resources::{file_uri_to_path, uri_to_path};

impl ForceTable<BENDS> {
    /// [`ForceTable::load_of`] of the shipped boom's six bends (columns F2..F7).
    pub fn load(path: &Path, relative_radius: f64, periodic: bool) -> Result<ForceTable, String> {
        ForceTable::load_of(path, relative_radius, periodic)
    }

    /// [`ForceTable::parse_of`] of six bends.
    pub fn parse(
        text: &str,
        origin: &str,
        relative_radius: f64,
        periodic: bool,
    ) -> Result<ForceTable, String> {
        ForceTable::parse_of(text, origin, relative_radius, periodic)
    }
}

impl<const N: usize> ForceTable<N> {
    /// Reads and checks a table of `N` bends (columns F2..F{N+1}); errors name the file and
    /// line.
    pub fn load_of(
        path: &Path,
        relative_radius: f64,
        periodic: bool,
    ) -> Result<ForceTable<N>, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("force_table {}: cannot read: {e}", path.display()))?;
        ForceTable::parse_of(
            &text,
            &path.display().to_string(),
            relative_radius,
            periodic,
        )
    }

    /// Parses table text; `origin` names the file in messages: the header, every row into its
    /// run (times increasing), the table's span.
    pub fn parse_of(
        text: &str,
        origin: &str,
        relative_radius: f64,
        periodic: bool,
    ) -> Result<ForceTable<N>, String> {
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let header = Header::parse(&mut lines, origin)?;
        let mut runs: BTreeMap<i64, Run<N>> = BTreeMap::new();
        for (line, row) in lines {
            let (id, t, f) = header.row(origin, line, row)?;
            let run = runs.entry(id).or_insert(Run {
                time: vec![],
                force: vec![],
            });
            if let Some(&last) = run.time.last() {
                if !(t > last) {
                    return Err(format!(
                        "{origin}:{line}: time {t} does not increase (previous {last} in run {id})"
                    ));
                }
            }
            run.time.push(t);
            run.force.push(f);
        }
        if runs.is_empty() {
            return Err(format!("{origin}: the table has a header but no rows"));
        }
        let runs: Vec<Run<N>> = runs.into_values().collect();
        let start = runs.iter().map(|r| r.time[0]).fold(f64::INFINITY, f64::min);
        let end = runs
            .iter()
            .map(|r| *r.time.last().unwrap())
            .fold(f64::NEG_INFINITY, f64::max);
        if periodic && !(end > start) {
            return Err(format!(
                "{origin}: a periodic table needs at least two distinct times"
            ));
        }
        Ok(ForceTable {
            runs,
            relative_radius,
            periodic,
            start,
            period: end - start,
        })
    }

    /// Number of runs.
    pub fn runs(&self) -> usize {
        self.runs.len()
    }

    /// Run `k` (in the order of the run ids): its times (s, increasing) and forces F2..F7 (N).
    pub fn run(&self, k: usize) -> (&[f64], &[[f64; N]]) {
        (&self.runs[k].time, &self.runs[k].force)
    }

    /// Midpoint and radius (N) of the six bend forces at time t (s).
    pub fn interval(&self, t: f64) -> ([f64; N], [f64; N]) {
        let t = if self.periodic {
            self.start + (t - self.start).rem_euclid(self.period)
        } else {
            t
        };
        if self.runs.len() == 1 {
            let f = self.runs[0].at(t);
            return (f, f.map(|x| self.relative_radius * x.abs()));
        }
        let mut lo = [f64::INFINITY; N];
        let mut hi = [f64::NEG_INFINITY; N];
        for run in &self.runs {
            let f = run.at(t);
            for b in 0..N {
                lo[b] = lo[b].min(f[b]);
                hi[b] = hi[b].max(f[b]);
            }
        }
        (
            std::array::from_fn(|b| 0.5 * (lo[b] + hi[b])),
            std::array::from_fn(|b| 0.5 * (hi[b] - lo[b])),
        )
    }
}

/// A table's header: its column names and where the time, the forces and the run id are.
struct Header<'a, const N: usize> {
    names: Vec<&'a str>,
    time_col: usize,
    force_cols: [usize; N],
    run_col: Option<usize>,
}

impl<'a, const N: usize> Header<'a, N> {
    /// The first of `lines` (line number, text) as the header; an error without one, without
    /// the time and F2..F{N+1} columns, or with a force column `Fj` of a bend the boom does
    /// not have.
    fn parse(
        lines: &mut impl Iterator<Item = (usize, &'a str)>,
        origin: &str,
    ) -> Result<Header<'a, N>, String> {
        let (header_line, header) = lines
            .next()
            .ok_or_else(|| format!("{origin}: the table is empty (no header line)"))?;
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        let column = |name: &str| names.iter().position(|n| n.eq_ignore_ascii_case(name));
        let time_col = column("time").ok_or_else(|| {
            format!("{origin}:{header_line}: missing column \"time\" (header: {header})")
        })?;
        let mut force_cols = [0usize; N];
        for (b, col) in force_cols.iter_mut().enumerate() {
            let name = format!("F{}", b + 2);
            *col = column(&name).ok_or_else(|| {
                format!("{origin}:{header_line}: missing column \"{name}\" (header: {header})")
            })?;
        }
        // a force column of another boom's bends would be dropped silently: refuse it
        if let Some(extra) = names.iter().find(|n| {
            let bend = n
                .strip_prefix(['F', 'f'])
                .and_then(|j| j.parse::<usize>().ok());
            bend.is_some_and(|j| !(2..=N + 1).contains(&j))
        }) {
            return Err(format!(
                "{origin}:{header_line}: column \"{extra}\" is not a bend of this boom: a boom of {N} sections has the bends F2..F{} (header: {header})",
                N + 1
            ));
        }
        let run_col = column("run");
        Ok(Header {
            names,
            time_col,
            force_cols,
            run_col,
        })
    }

    /// The run id (0 without a run column), the time and the forces F2..F7 of the `row` on
    /// `line`; errors name the line and the column.
    fn row(&self, origin: &str, line: usize, row: &str) -> Result<(i64, f64, [f64; N]), String> {
        let names = &self.names;
        let cells: Vec<&str> = row.split(',').map(str::trim).collect();
        if cells.len() != names.len() {
            return Err(format!(
                "{origin}:{line}: {} cells, the header has {}",
                cells.len(),
                names.len()
            ));
        }
        let number = |col: usize| -> Result<f64, String> {
            let x: f64 = cells[col].parse().map_err(|_| {
                format!(
                    "{origin}:{line}: column \"{}\": {:?} is not a number",
                    names[col], cells[col]
                )
            })?;
            if !x.is_finite() {
                return Err(format!(
                    "{origin}:{line}: column \"{}\": {x} is not finite",
                    names[col]
                ));
            }
            Ok(x)
        };
        let id = match self.run_col {
            Some(c) => {
                let x = number(c)?;
                if x.fract() != 0.0 {
                    return Err(format!(
                        "{origin}:{line}: column \"run\": {x} is not an integer"
                    ));
                }
                x as i64
            }
            None => 0,
        };
        let t = number(self.time_col)?;
        let mut f = [0.0; N];
        for (b, &c) in self.force_cols.iter().enumerate() {
            f[b] = number(c)?;
        }
        Ok((id, t, f))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TWO_RUNS: &str = "# DEM export\nrun,time,F2,F3,F4,F5,F6,F7\n0,0,0,10,20,30,40,50\n0,1,0,20,20,30,40,50\n1,0,0,14,20,30,40,50\n1,1,0,12,20,30,40,70\n";

    #[test]
    fn a_table_has_a_column_per_bend_of_its_boom() {
        // three sections: F2..F4
        let three = "run,time,F2,F3,F4\n0,0,0,10,20\n0,1,0,20,20\n1,0,0,14,20\n1,1,0,12,20\n";
        let t = ForceTable::<3>::parse_of(three, "x.csv", 0.1, false).unwrap();
        let (mid, rad) = t.interval(0.5);
        assert_eq!((mid, rad), ([0.0, 14.0, 20.0], [0.0, 1.0, 0.0]));
        // the shipped six's table is another boom's: its F5..F7 would be dropped
        let e = ForceTable::<3>::parse_of(TWO_RUNS, "x.csv", 0.1, false).unwrap_err();
        assert!(
            e.contains("x.csv:2: column \"F5\" is not a bend of this boom: a boom of 3 sections has the bends F2..F4"),
            "{e}"
        );
        // seven: F8 is missing
        let e = ForceTable::<7>::parse_of(TWO_RUNS, "x.csv", 0.1, false).unwrap_err();
        assert!(e.contains("missing column \"F8\""), "{e}");
    }

    #[test]
    fn envelope_of_runs_and_interpolation() {
        let t = ForceTable::parse(TWO_RUNS, "x.csv", 0.1, false).unwrap();
        assert_eq!(t.runs(), 2);
        let (mid, rad) = t.interval(0.5);
        // run 0 at 0.5: F3 = 15, run 1: 13 → mid 14, rad 1; F7: 50 and 60 → 55 ± 5
        assert_eq!((mid[1], rad[1]), (14.0, 1.0));
        assert_eq!((mid[5], rad[5]), (55.0, 5.0));
        assert_eq!(t.interval(2.0).0[1], 16.0, "holds the last values");
    }

    #[test]
    fn single_run_relative_radius_and_period() {
        let text = "time,F2,F3,F4,F5,F6,F7\n0,1,2,3,4,5,-6\n2,3,2,3,4,5,-6\n";
        let t = ForceTable::parse(text, "x.csv", 0.25, true).unwrap();
        let (mid, rad) = t.interval(1.0);
        assert_eq!(mid[0], 2.0);
        assert_eq!(rad[0], 0.5);
        assert_eq!(rad[5], 1.5, "radius of |F|");
        assert_eq!(t.interval(3.0).0[0], t.interval(1.0).0[0], "periodic");
    }

    #[test]
    fn malformed_tables_name_file_and_line() {
        let cases = [
            (
                "time,F2,F3,F4,F5,F6\n0,1,2,3,4,5\n",
                "x.csv:1: missing column \"F7\"",
            ),
            (
                "time,F2,F3,F4,F5,F6,F7\n0,1,2,x,4,5,6\n",
                "x.csv:2: column \"F4\": \"x\" is not a number",
            ),
            (
                "time,F2,F3,F4,F5,F6,F7\n0,1,2,3,4,5,6\n0,1,2,3,4,5,6\n",
                "x.csv:3: time 0 does not increase",
            ),
            (
                "time,F2,F3,F4,F5,F6,F7\n0,1,2,NaN,4,5,6\n",
                "x.csv:2: column \"F4\": NaN is not finite",
            ),
            (
                "time,F2,F3,F4,F5,F6,F7\n0,1,2,3\n",
                "x.csv:2: 4 cells, the header has 7",
            ),
            ("", "x.csv: the table is empty"),
        ];
        for (text, want) in cases {
            let e = ForceTable::parse(text, "x.csv", 0.1, false).unwrap_err();
            assert!(e.contains(want), "{e:?} should contain {want:?}");
        }
        let e = ForceTable::load(Path::new("/nonexistent/t.csv"), 0.1, false).unwrap_err();
        assert!(
            e.contains("force_table /nonexistent/t.csv: cannot read"),
            "{e}"
        );
    }

    #[test]
    fn resource_uris() {
        assert_eq!(
            file_uri_to_path("file:///tmp/a%20b/resources"),
            Some(PathBuf::from("/tmp/a b/resources"))
        );
        assert_eq!(
            file_uri_to_path("file:/tmp/r"),
            Some(PathBuf::from("/tmp/r"))
        );
        assert_eq!(
            resolve("t.csv", Some("file:///fmu/resources")),
            PathBuf::from("/fmu/resources/t.csv")
        );
        assert_eq!(
            resolve("/abs/t.csv", Some("file:///fmu/resources")),
            PathBuf::from("/abs/t.csv")
        );
    }

    #[test]
    fn windows_resource_uris_name_the_drive_path() {
        // as fmpy (pathlib's as_uri) and boomsim.exe give them on Windows
        assert_eq!(
            uri_to_path("file:///C:/Users/a%20b/resources", true),
            Some(PathBuf::from("C:/Users/a b/resources"))
        );
        assert_eq!(uri_to_path("file:/D:/r", true), Some(PathBuf::from("D:/r")));
        // on Linux "/C:/x" is a path like any other
        assert_eq!(
            uri_to_path("file:///C:/x", false),
            Some(PathBuf::from("/C:/x"))
        );
    }
}
