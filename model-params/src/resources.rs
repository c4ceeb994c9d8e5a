//! The FMU's resource folder as the environment names it: a `file:` URI (FMI 2.0's
//! `fmuResourceLocation`; FMI 3.0's `resourcePath`, encoded as one) turned into a path.

use std::path::PathBuf;

/// `file:///a/b%20c` → `/a/b c` (also `file:/a/b`); None for other schemes. On Windows
/// `file:///C:/a` → `C:/a`.
pub fn file_uri_to_path(uri: &str) -> Option<PathBuf> {
    uri_to_path(uri, cfg!(windows))
}

/// As [`file_uri_to_path`], for Windows paths (a drive letter after the URI's slash) when
/// `windows` is true.
pub fn uri_to_path(uri: &str, windows: bool) -> Option<PathBuf> {
    let rest = uri
        .strip_prefix("file://")
        .or_else(|| uri.strip_prefix("file:"))?;
    // "file://localhost/x" and "file:///x" both name /x
    let rest = rest.strip_prefix("localhost").unwrap_or(rest);
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).unwrap_or("");
            if let Ok(v) = u8::from_str_radix(hex, 16) {
                out.push(v);
                i += 3;
                continue;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    // "/C:/a" names the drive path "C:/a"
    if windows && out.len() >= 3 && out[0] == b'/' && out[1].is_ascii_alphabetic() && out[2] == b':'
    {
        out.remove(0);
    }
    Some(PathBuf::from(String::from_utf8_lossy(&out).into_owned()))
}
