//! Sharding indexed runs over processes, without cluster code of our own: a run of `total`
//! points, each a pure function of its index, is split among N processes by index (shard K
//! takes the indices i with i mod N = K). Each shard writes a part file; a merge checks that
//! the parts belong to one run (the same case fingerprint, total and columns, every index
//! exactly once) and gives back the rows in index order — the same rows, byte for byte, as
//! one process computes, because a row's text is a function of its index alone.
//!
//! The shard comes from `--shard K/N`, else from the scheduler: Slurm job arrays
//! (`SLURM_ARRAY_TASK_ID` − `SLURM_ARRAY_TASK_MIN` of `SLURM_ARRAY_TASK_COUNT`) or
//! Kubernetes indexed jobs (`JOB_COMPLETION_INDEX`, with the number of shards given).
//!
//! Part file: `# boomsim part`, `# case = <fingerprint>`, `# shard = K/N`, `# total = T`, then
//! a CSV header whose first column is `index`, then the shard's rows in index order.

use crate::error::{file_error, Error, Result};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One process's share of a run: shard `index` of `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// K, in 0..count.
    pub index: usize,
    /// N ≥ 1.
    pub count: usize,
}

impl Shard {
    /// Parses `K/N`; the error quotes the option.
    pub fn parse(text: &str) -> Result<Shard> {
        let bad = |why: &str| {
            Error::Input(format!(
                "--shard {text:?}: {why} (expected K/N with 0 <= K < N)"
            ))
        };
        let (k, n) = text.split_once('/').ok_or_else(|| bad("no '/'"))?;
        let index: usize = k
            .trim()
            .parse()
            .map_err(|_| bad("K is not a whole number"))?;
        let count: usize = n
            .trim()
            .parse()
            .map_err(|_| bad("N is not a whole number"))?;
        Shard::new(index, count).map_err(|e| bad(&e))
    }

    fn new(index: usize, count: usize) -> std::result::Result<Shard, String> {
        if count == 0 {
            return Err("N = 0".into());
        }
        if index >= count {
            return Err(format!("shard {index} >= N = {count}"));
        }
        Ok(Shard { index, count })
    }

    /// The shard of this process: `explicit` (`--shard`) if given, else the scheduler's
    /// (Slurm array task, or Kubernetes completion index with `shards` = N), else none.
    pub fn resolve(explicit: Option<Shard>, shards: Option<usize>) -> Result<Option<Shard>> {
        Shard::resolve_from(explicit, shards, &|name| std::env::var(name).ok())
    }

    /// [`Shard::resolve`] with the environment given as a lookup (for tests).
    pub fn resolve_from(
        explicit: Option<Shard>,
        shards: Option<usize>,
        env: &dyn Fn(&str) -> Option<String>,
    ) -> Result<Option<Shard>> {
        if explicit.is_some() {
            return Ok(explicit);
        }
        let number = |name: &str| -> Result<Option<usize>> {
            match env(name) {
                None => Ok(None),
                Some(v) => v.trim().parse().map(Some).map_err(|_| {
                    Error::Input(format!(
                        "environment variable {name} = {v:?} is not a whole number"
                    ))
                }),
            }
        };
        if let Some(id) = number("SLURM_ARRAY_TASK_ID")? {
            let min = number("SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
            let count = match (shards, number("SLURM_ARRAY_TASK_COUNT")?) {
                (Some(n), _) | (None, Some(n)) => n,
                (None, None) => return Err(Error::Input(
                    "SLURM_ARRAY_TASK_ID is set but not SLURM_ARRAY_TASK_COUNT: give --shards N"
                        .into(),
                )),
            };
            let index = id.checked_sub(min).ok_or_else(|| {
                Error::Input(format!(
                    "SLURM_ARRAY_TASK_ID {id} is below SLURM_ARRAY_TASK_MIN {min}"
                ))
            })?;
            return Shard::new(index, count).map(Some).map_err(|e| {
                Error::Input(format!(
                    "Slurm array task: {e} (the array must be 0..N-1 or give --shards)"
                ))
            });
        }
        if let Some(index) = number("JOB_COMPLETION_INDEX")? {
            let count = shards.ok_or_else(|| {
                Error::Input("JOB_COMPLETION_INDEX is set (a Kubernetes indexed job): give --shards N, the job's completions".into())
            })?;
            return Shard::new(index, count)
                .map(Some)
                .map_err(|e| Error::Input(format!("JOB_COMPLETION_INDEX: {e}")));
        }
        Ok(None)
    }

    /// True if index `i` is this shard's.
    pub fn owns(&self, i: usize) -> bool {
        i % self.count == self.index
    }

    /// The part file's name in a run's directory.
    pub fn file_name(&self) -> String {
        format!("part-{:05}-of-{:05}.csv", self.index, self.count)
    }
}

/// A run's rows: the CSV header (first column `index`) and each index's row text (the
/// line without its trailing newline, starting with the index).
#[derive(Debug, Clone, PartialEq)]
pub struct Rows {
    /// The case fingerprint all parts must share.
    pub case: String,
    /// The run's number of indices.
    pub total: usize,
    /// The CSV header line.
    pub header: String,
    /// Facts about the run that every part repeats (key, value), e.g. its description.
    pub meta: Vec<(String, String)>,
    /// Row lines by index.
    pub rows: BTreeMap<usize, String>,
    /// Wall time of the computation (s; summed over the parts by a merge).
    pub seconds: f64,
}

impl Rows {
    /// The value of a meta key.
    pub fn meta(&self, key: &str) -> Option<&str> {
        self.meta
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }
}

/// The part file text of `shard` (its rows must be the shard's own).
pub fn part_text(rows: &Rows, shard: Shard) -> String {
    let mut s = format!(
        "# boomsim part\n# case = {}\n# shard = {}/{}\n# total = {}\n# seconds = {:?}\n",
        rows.case, shard.index, shard.count, rows.total, rows.seconds
    );
    for (k, v) in &rows.meta {
        s.push_str(&format!("# meta.{k} = {v}\n"));
    }
    s.push_str(&rows.header);
    s.push('\n');
    for line in rows.rows.values() {
        s.push_str(line);
        s.push('\n');
    }
    s
}

/// A stable fingerprint (64-bit FNV-1a, hex) of a case description.
pub fn fingerprint(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

/// The part files (`part-*.csv`) in `dirs` (directories, or part files themselves).
pub fn part_files(dirs: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    for d in dirs {
        if d.is_file() {
            out.push(d.clone());
            continue;
        }
        let entries = std::fs::read_dir(d)
            .map_err(|e| file_error(d, format!("cannot read the directory: {e}")))?;
        for e in entries.flatten() {
            let p = e.path();
            let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
            if name.starts_with("part-") && name.ends_with(".csv") {
                out.push(p);
            }
        }
    }
    out.sort();
    if out.is_empty() {
        return Err(Error::Input(format!(
            "no part files (part-*.csv) in {}",
            dirs.iter()
                .map(|d| d.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    Ok(out)
}

/// Reads and merges part files: they must share the case, the total and the header, and
/// hold every index exactly once; errors name the file and the index.
pub fn merge(files: &[PathBuf]) -> Result<Rows> {
    let mut merged: Option<Rows> = None;
    let mut origin: BTreeMap<usize, PathBuf> = BTreeMap::new();
    for f in files {
        let part = read_part(f)?;
        match &mut merged {
            None => {
                for i in part.rows.keys() {
                    origin.insert(*i, f.clone());
                }
                merged = Some(part);
            }
            Some(m) => {
                if part.case != m.case
                    || part.total != m.total
                    || part.header != m.header
                    || part.meta != m.meta
                {
                    return Err(file_error(
                        f,
                        format!(
                            "belongs to another run (case {} of {} points) than {} (case {} of {} points)",
                            part.case,
                            part.total,
                            files[0].display(),
                            m.case,
                            m.total
                        ),
                    ));
                }
                for (i, line) in part.rows {
                    if let Some(first) = origin.get(&i) {
                        return Err(file_error(
                            f,
                            format!(
                                "index {i} is also in {}: a shard was merged twice",
                                first.display()
                            ),
                        ));
                    }
                    origin.insert(i, f.clone());
                    m.rows.insert(i, line);
                }
                m.seconds += part.seconds;
            }
        }
    }
    let m = merged.ok_or_else(|| Error::Input("no part files to merge".into()))?;
    let missing: Vec<usize> = (0..m.total).filter(|i| !m.rows.contains_key(i)).collect();
    if !missing.is_empty() {
        let shown: Vec<String> = missing.iter().take(10).map(|i| i.to_string()).collect();
        return Err(Error::Input(format!(
            "{} of {} indices are missing (a shard did not finish?): {}{}",
            missing.len(),
            m.total,
            shown.join(", "),
            if missing.len() > 10 { ", …" } else { "" }
        )));
    }
    Ok(m)
}

/// Reads one part file.
fn read_part(path: &Path) -> Result<Rows> {
    let text =
        std::fs::read_to_string(path).map_err(|e| file_error(path, format!("cannot read: {e}")))?;
    let mut lines = text.lines().enumerate();
    let mut meta = BTreeMap::new();
    let mut run_meta = Vec::new();
    let mut header = None;
    for (_, line) in lines.by_ref() {
        if let Some(c) = line.strip_prefix("# ") {
            if let Some((k, v)) = c.split_once(" = ") {
                match k.strip_prefix("meta.") {
                    Some(key) => run_meta.push((key.to_string(), v.to_string())),
                    None => {
                        meta.insert(k.to_string(), v.to_string());
                    }
                }
            }
            continue;
        }
        header = Some(line.to_string());
        break;
    }
    let need = |k: &str| {
        meta.get(k).cloned().ok_or_else(|| {
            file_error(
                path,
                format!("not a boomsim part file: no `# {k} = …` line"),
            )
        })
    };
    let case = need("case")?;
    let total: usize = need("total")?
        .parse()
        .map_err(|_| file_error(path, "`# total` is not a whole number"))?;
    let header = header.ok_or_else(|| file_error(path, "no header line"))?;
    if !header.starts_with("index,") {
        return Err(file_error(path, "the header's first column is not `index`"));
    }
    let mut rows = BTreeMap::new();
    for (n, line) in lines {
        let i: usize = line
            .split(',')
            .next()
            .and_then(|x| x.parse().ok())
            .ok_or_else(|| file_error(path, format!("line {}: no index", n + 1)))?;
        if i >= total {
            return Err(file_error(
                path,
                format!("line {}: index {i} is not below the total {total}", n + 1),
            ));
        }
        if rows.insert(i, line.to_string()).is_some() {
            return Err(file_error(path, format!("line {}: index {i} twice", n + 1)));
        }
    }
    let seconds = meta
        .get("seconds")
        .and_then(|x| x.parse().ok())
        .unwrap_or(0.0);
    Ok(Rows {
        case,
        total,
        header,
        meta: run_meta,
        rows,
        seconds,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows_of(shard: Option<Shard>, total: usize) -> Rows {
        Rows {
            case: fingerprint("case"),
            total,
            header: "index,x".into(),
            meta: vec![("about".into(), "a test run".into())],
            rows: (0..total)
                .filter(|i| shard.is_none_or(|s| s.owns(*i)))
                .map(|i| (i, format!("{i},{}", i * i)))
                .collect(),
            seconds: 0.0,
        }
    }

    #[test]
    fn shards_cover_every_index_once_and_merge_to_the_whole() {
        let dir = tempfile::tempdir().unwrap();
        for k in 0..3 {
            let s = Shard { index: k, count: 3 };
            std::fs::write(
                dir.path().join(s.file_name()),
                part_text(&rows_of(Some(s), 10), s),
            )
            .unwrap();
        }
        let merged = merge(&part_files(&[dir.path().to_path_buf()]).unwrap()).unwrap();
        assert_eq!(merged, rows_of(None, 10));
        // a missing shard, a repeated one, another run: each named
        std::fs::remove_file(dir.path().join(Shard { index: 1, count: 3 }.file_name())).unwrap();
        let e = merge(&part_files(&[dir.path().to_path_buf()]).unwrap())
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("3 of 10 indices are missing") && e.contains("1, 4, 7"),
            "{e}"
        );
        let s0 = Shard { index: 0, count: 3 };
        std::fs::write(
            dir.path().join("part-copy.csv"),
            part_text(&rows_of(Some(s0), 10), s0),
        )
        .unwrap();
        let e = merge(&part_files(&[dir.path().to_path_buf()]).unwrap())
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("index 0 is also in") && e.contains("merged twice"),
            "{e}"
        );
        let mut other = rows_of(Some(s0), 10);
        other.case = fingerprint("another case");
        std::fs::write(dir.path().join("part-copy.csv"), part_text(&other, s0)).unwrap();
        let e = merge(&part_files(&[dir.path().to_path_buf()]).unwrap())
            .unwrap_err()
            .to_string();
        assert!(e.contains("belongs to another run"), "{e}");
    }

    #[test]
    fn the_shard_comes_from_the_option_or_the_scheduler() {
        let env = |pairs: &'static [(&'static str, &'static str)]| {
            move |name: &str| {
                pairs
                    .iter()
                    .find(|(k, _)| *k == name)
                    .map(|(_, v)| v.to_string())
            }
        };
        let none = env(&[]);
        assert_eq!(Shard::resolve_from(None, None, &none).unwrap(), None);
        let slurm = env(&[
            ("SLURM_ARRAY_TASK_ID", "5"),
            ("SLURM_ARRAY_TASK_MIN", "4"),
            ("SLURM_ARRAY_TASK_COUNT", "3"),
        ]);
        assert_eq!(
            Shard::resolve_from(None, None, &slurm).unwrap(),
            Some(Shard { index: 1, count: 3 })
        );
        let explicit = Shard::parse("2/4").unwrap();
        assert_eq!(
            Shard::resolve_from(Some(explicit), None, &slurm).unwrap(),
            Some(explicit)
        );
        let k8s = env(&[("JOB_COMPLETION_INDEX", "2")]);
        assert!(Shard::resolve_from(None, None, &k8s)
            .unwrap_err()
            .to_string()
            .contains("give --shards N"));
        assert_eq!(
            Shard::resolve_from(None, Some(3), &k8s).unwrap(),
            Some(Shard { index: 2, count: 3 })
        );
        let bad = env(&[("JOB_COMPLETION_INDEX", "7")]);
        assert!(Shard::resolve_from(None, Some(3), &bad)
            .unwrap_err()
            .to_string()
            .contains("7 >= N = 3"));
        for (text, want) in [
            ("3/3", "shard 3 >= N = 3"),
            ("1/0", "N = 0"),
            ("a/2", "K is not"),
            ("12", "no '/'"),
        ] {
            let e = Shard::parse(text).unwrap_err().to_string();
            assert!(e.contains(want) && e.contains("--shard"), "{text}: {e}");
        }
    }
}
