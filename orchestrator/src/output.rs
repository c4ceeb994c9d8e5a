//! Writing results atomically: the file is written under a temporary name in the target
//! directory and renamed when complete, so an interrupted run never leaves a file that
//! looks complete.

use crate::error::{file_error, Result};
use std::io::Write;
use std::path::Path;

/// Writes `contents` to `path` atomically.
pub fn write_atomically(path: &Path, contents: &[u8]) -> Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    if !dir.is_dir() {
        return Err(file_error(
            path,
            format!("directory {} does not exist", dir.display()),
        ));
    }
    let mut tmp = tempfile::Builder::new()
        .prefix(".boomsim-partial-")
        .tempfile_in(dir)
        .map_err(|e| file_error(path, format!("cannot create a temporary file: {e}")))?;
    tmp.write_all(contents)
        .map_err(|e| file_error(path, e.to_string()))?;
    tmp.as_file()
        .sync_all()
        .map_err(|e| file_error(path, e.to_string()))?;
    tmp.persist(path)
        .map_err(|e| file_error(path, e.error.to_string()))?;
    Ok(())
}

/// CSV text: a `time` column, then one column per header; numbers in shortest round-trip form.
pub fn csv(headers: &[String], rows: &[(f64, Vec<f64>)]) -> String {
    let mut s = String::from("time");
    for h in headers {
        s.push(',');
        s.push_str(h);
    }
    s.push('\n');
    for (t, row) in rows {
        s.push_str(&format!("{t:?}"));
        for x in row {
            s.push(',');
            s.push_str(&format!("{x:?}"));
        }
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_round_trips_numbers() {
        let text = csv(&["a.x".into()], &[(0.1, vec![1.0 / 3.0])]);
        let line = text.lines().nth(1).unwrap();
        let x: f64 = line.split(',').nth(1).unwrap().parse().unwrap();
        assert_eq!(x, 1.0 / 3.0);
        assert!(text.starts_with("time,a.x\n"));
    }

    #[test]
    fn atomic_write_leaves_only_the_complete_file() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("out.csv");
        write_atomically(&p, b"time\n").unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "time\n");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
        let e = write_atomically(&dir.path().join("missing/out.csv"), b"x")
            .unwrap_err()
            .to_string();
        assert!(e.contains("does not exist"), "{e}");
    }
}
