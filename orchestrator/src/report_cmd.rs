//! `boomsim report DIR [--pdf]`: a results folder's `report.html` written again from its
//! `report.md` and SVG figures (a study's or an envelope's, of this version or an earlier
//! one), and with `--pdf` its `report.pdf` ([`crate::pdf`]). Each file is written beside
//! its name, then renamed.

use crate::error::{file_error, Error, Result};
use std::path::PathBuf;

/// The arguments of `boomsim report`.
#[derive(Debug, Clone, clap::Args)]
pub struct ReportArgs {
    /// The results folder of `boomsim study` or `boomsim envelope`.
    pub dir: PathBuf,
    /// Also write report.pdf (headless Chromium prints report.html).
    #[arg(long)]
    pub pdf: bool,
}

/// Writes the folder's report.html (and report.pdf); returns what was written and the time
/// each took.
pub fn execute(args: &ReportArgs) -> Result<String> {
    let dir = &args.dir;
    let is_results = [crate::study_cmd::MARKER, crate::envelope::MARKER]
        .iter()
        .any(|m| dir.join(m).is_file());
    if !is_results {
        return Err(file_error(
            dir,
            "is not a results folder of boomsim study or boomsim envelope (no .boomsim-study or .boomsim-envelope in it)",
        ));
    }
    let start = std::time::Instant::now();
    let html = crate::html::report_html_of(dir)?;
    let html_path = dir.join("report.html");
    cosim::output::write_atomically(&html_path, html.as_bytes())?;
    let mut done = format!(
        "{} ({:.2} s)",
        html_path.display(),
        start.elapsed().as_secs_f64()
    );
    if args.pdf {
        let start = std::time::Instant::now();
        let pdf_path = dir.join("report.pdf");
        crate::pdf::print_to_pdf(&html_path, &pdf_path)
            .map_err(|e| Error::Output(format!("report.pdf not written ({e}); {done} is")))?;
        done.push_str(&format!(
            ", {} ({:.2} s)",
            pdf_path.display(),
            start.elapsed().as_secs_f64()
        ));
    }
    Ok(format!("wrote {done}"))
}

/// `boomsim report` on the command line: prints what it wrote.
pub fn from_command_line(args: &ReportArgs) -> Result<()> {
    println!("{}", execute(args)?);
    Ok(())
}
