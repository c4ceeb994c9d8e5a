//! Small CSV inputs a user writes (pose lists, force histories): a header line naming the
//! columns, comma-separated rows, blank lines and `#` comment lines skipped. Errors name
//! the file, the line and the column.

use crate::error::{file_error, Result};
use std::path::{Path, PathBuf};

/// A CSV file read as text: its header and its rows with their line numbers.
#[derive(Debug, Clone)]
pub struct CsvText {
    path: PathBuf,
    header: Vec<String>,
    rows: Vec<(usize, Vec<String>)>,
}

impl CsvText {
    /// Reads `path`; at least a header line is required.
    pub fn read(path: &Path) -> Result<CsvText> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| file_error(path, format!("cannot read: {e}")))?;
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
        let (_, header) = lines
            .next()
            .ok_or_else(|| file_error(path, "no header line"))?;
        let split = |l: &str| {
            l.split(',')
                .map(|c| c.trim().to_string())
                .collect::<Vec<_>>()
        };
        Ok(CsvText {
            path: path.to_path_buf(),
            header: split(header),
            rows: lines.map(|(n, l)| (n + 1, split(l))).collect(),
        })
    }

    /// The index of column `name`; the error says what was expected (`hint`).
    pub fn column(&self, name: &str, hint: &str) -> Result<usize> {
        self.header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| file_error(&self.path, format!("no column {name} ({hint})")))
    }

    /// The header's column names, in order.
    pub fn headers(&self) -> &[String] {
        &self.header
    }

    /// The index of column `name`, if present.
    pub fn optional_column(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    /// The rows: (line number, cells).
    pub fn rows(&self) -> &[(usize, Vec<String>)] {
        &self.rows
    }

    /// The finite number in column `col` of the row at `line`; the error names the file,
    /// the line and the column.
    pub fn number(&self, line: usize, cells: &[String], col: usize) -> Result<f64> {
        let text = cells.get(col).map(String::as_str).unwrap_or("");
        text.parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| {
                self.error(
                    line,
                    &format!("{} = {text:?} is not a number", self.header[col]),
                )
            })
    }

    /// An error about `line`.
    pub fn error(&self, line: usize, what: &str) -> crate::error::Error {
        file_error(&self.path, format!("line {line}: {what}"))
    }

    /// An error about the whole file.
    pub fn file_error(&self, what: &str) -> crate::error::Error {
        file_error(&self.path, what)
    }
}
