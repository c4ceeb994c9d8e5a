//! `report.pdf` from `report.html` by headless Chromium (`--print-to-pdf`): the browser's
//! print layout of the same document, its text real text with the fonts embedded, the
//! figures the SVG's vectors. Chromium is found as `BOOMSIM_CHROMIUM`, else `chromium`,
//! `chromium-browser`, `google-chrome` on the PATH (an empty `BOOMSIM_CHROMIUM` counts as
//! unset); without it the error says what to
//! install. The browser runs with a fresh profile, no network (every host resolves to
//! nothing) and a time limit; the PDF is written beside its final name, then renamed.

use crate::error::{file_error, Error, Result};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// How long the browser may take to print one report.
const TIME_LIMIT: Duration = Duration::from_secs(120);

/// What to install when no browser is found.
pub const INSTALL_HINT: &str = "install Chromium (Debian: apt-get install chromium; or bash scripts/setup.sh report), or name its program in BOOMSIM_CHROMIUM";

/// The Chromium program: `BOOMSIM_CHROMIUM`, else the first of the usual names on the PATH.
pub fn chromium() -> Result<PathBuf> {
    if let Some(p) = std::env::var_os("BOOMSIM_CHROMIUM").filter(|p| !p.is_empty()) {
        let p = PathBuf::from(p);
        return if p.is_file() {
            Ok(p)
        } else {
            Err(Error::Output(format!(
                "BOOMSIM_CHROMIUM = {}: no such program",
                p.display()
            )))
        };
    }
    let path = std::env::var_os("PATH").unwrap_or_default();
    #[cfg(not(windows))]
    let names = ["chromium", "chromium-browser", "google-chrome"];
    #[cfg(windows)]
    let names = ["chrome.exe", "msedge.exe", "chromium.exe"];
    for name in names {
        for dir in std::env::split_paths(&path) {
            let p = dir.join(name);
            if p.is_file() {
                return Ok(p);
            }
        }
    }
    Err(Error::Output(format!(
        "report.pdf needs a browser to print report.html and none was found: {INSTALL_HINT}"
    )))
}

/// The `file:` URL of an absolute path: every byte but the unreserved ones, `/` and `:`
/// percent-encoded (a folder named `a b#1` stays one path); a Windows path without its
/// `\\?\` prefix and with `/` for `\` (`file:///C:/…`).
pub fn file_url(path: &Path) -> String {
    let text = path.to_string_lossy();
    let text = text
        .strip_prefix(r"\\?\")
        .unwrap_or(&text)
        .replace('\\', "/");
    let mut url = String::from(if text.starts_with('/') {
        "file://"
    } else {
        "file:///"
    });
    for b in text.bytes() {
        match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'.' | b'_' | b'~' | b'/' | b':' => {
                url.push(char::from(b))
            }
            _ => url.push_str(&format!("%{b:02X}")),
        }
    }
    url
}

/// Prints the HTML file `html` as the PDF `pdf` (A4, the document's own header and page
/// numbers, not the browser's), atomically: a failed or interrupted print leaves no `pdf`.
pub fn print_to_pdf(html: &Path, pdf: &Path) -> Result<()> {
    let browser = chromium()?;
    let html = html
        .canonicalize()
        .map_err(|e| file_error(html, e.to_string()))?;
    let dir = pdf.parent().unwrap_or(Path::new("."));
    let partial = tempfile::Builder::new()
        .prefix(".report.pdf.")
        .tempfile_in(dir)
        .map_err(|e| file_error(dir, e.to_string()))?;
    let profile = tempfile::tempdir().map_err(|e| Error::Output(e.to_string()))?;
    // the browser's messages into a file (a pipe not read while it runs could fill)
    let log_path = profile.path().join("browser.log");
    let log = std::fs::File::create(&log_path).map_err(|e| Error::Output(e.to_string()))?;
    let mut child = Command::new(&browser)
        .args([
            "--headless",
            "--disable-gpu",
            // the sandbox guards against web content; this is our own file, the network
            // off, and Chromium refuses to start as root with it
            "--no-sandbox",
            "--no-first-run",
            "--no-default-browser-check",
            "--disable-extensions",
            "--disable-background-networking",
            "--host-resolver-rules=MAP * ~NOTFOUND",
            "--no-pdf-header-footer",
            "--run-all-compositor-stages-before-draw",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .arg(format!("--print-to-pdf={}", partial.path().display()))
        .arg(file_url(&html))
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(log)
        .spawn()
        .map_err(|e| file_error(&browser, e.to_string()))?;
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().map_err(|e| Error::Output(e.to_string()))? {
            break s;
        }
        if start.elapsed() > TIME_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(Error::Output(format!(
                "{} did not print {} within {} s",
                browser.display(),
                html.display(),
                TIME_LIMIT.as_secs()
            )));
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let stderr = std::fs::read_to_string(&log_path).unwrap_or_default();
    let written = std::fs::metadata(partial.path()).map_or(0, |m| m.len());
    if !status.success() || written < 5 {
        let last: Vec<&str> = stderr.lines().rev().take(5).collect();
        return Err(Error::Output(format!(
            "{} could not print {} ({status}, {written} bytes): {}",
            browser.display(),
            html.display(),
            last.into_iter().rev().collect::<Vec<_>>().join(" | ")
        )));
    }
    let mut head = [0u8; 5];
    std::fs::File::open(partial.path())
        .and_then(|mut f| f.read_exact(&mut head))
        .map_err(|e| Error::Output(e.to_string()))?;
    if &head != b"%PDF-" {
        return Err(Error::Output(format!(
            "{} wrote something that is not a PDF for {}",
            browser.display(),
            html.display()
        )));
    }
    // readable as the other results are (a temporary file is the owner's alone)
    #[cfg(unix)]
    std::fs::set_permissions(
        partial.path(),
        std::os::unix::fs::PermissionsExt::from_mode(0o644),
    )
    .map_err(|e| Error::Output(e.to_string()))?;
    partial
        .persist(pdf)
        .map_err(|e| file_error(pdf, e.to_string()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_url_keeps_a_path_with_any_characters_one_path() {
        assert_eq!(
            file_url(Path::new("/tmp/a b#1/100%/ü.html")),
            "file:///tmp/a%20b%231/100%25/%C3%BC.html"
        );
        assert_eq!(
            file_url(Path::new(r"\\?\C:\Users\x y\report.html")),
            "file:///C:/Users/x%20y/report.html"
        );
    }
}
