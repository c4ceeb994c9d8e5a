//! The start values of a packaged FMU (`boomsim package`): the text file
//! `resources/start-values.txt` that the FMU's library reads at instantiation, so that an
//! FMU packaged for one truck starts from that truck's values, as its model description
//! says, although the library was built with the shipped boom's.
//!
//! Format: `#` comment lines, then `guid = {…}` (the model description's guid, FMI 3.0's
//! instantiationToken, which the file belongs to), `base = {…}` (the guid of the shipped
//! description the FMU was packaged from: the library's own, so that a library of another
//! build is refused), then one `name = value` line per variable whose start value differs
//! from the library's built-in one (FMI 2.0 scalar names, e.g. `m[2] = 3352.785`). Both the writer ([`render`]) and the reader ([`parse`])
//! are here, so the packager and the FMU cannot read the format differently.

/// The file's name in the FMU's `resources/` folder.
pub const FILE: &str = "start-values.txt";

/// The packaged start values: the guid they belong to and `(name, value as text)` pairs.
#[derive(Debug, Clone, PartialEq)]
pub struct PackagedStarts {
    /// The model description's guid (FMI 3.0: instantiationToken).
    pub guid: String,
    /// The guid of the shipped description it was packaged from (the library's own).
    pub base: String,
    /// The start values, by FMI 2.0 scalar name, in file order.
    pub values: Vec<(String, String)>,
}

/// The file's text for `starts`, headed by `comment` (one `#` line per line of it).
pub fn render(comment: &str, starts: &PackagedStarts) -> String {
    let mut s: String = comment.lines().map(|l| format!("# {l}\n")).collect();
    s.push_str(&format!("guid = {}\nbase = {}\n", starts.guid, starts.base));
    for (name, value) in &starts.values {
        s.push_str(&format!("{name} = {value}\n"));
    }
    s
}

/// Reads the file's text; an error names the line and what is wrong with it.
pub fn parse(text: &str) -> Result<PackagedStarts, String> {
    let (mut guid, mut base) = (None, None);
    let mut values = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let Some((name, value)) = line.split_once('=') else {
            return Err(format!("line {}: expected name = value", i + 1));
        };
        let (name, value) = (name.trim(), value.trim());
        if name.is_empty() || value.is_empty() {
            return Err(format!("line {}: expected name = value", i + 1));
        }
        match (&guid, &base) {
            (None, _) if name == "guid" => guid = Some(value.to_string()),
            (None, _) => return Err(format!("line {}: the first entry must be guid", i + 1)),
            (Some(_), None) if name == "base" => base = Some(value.to_string()),
            (Some(_), None) => {
                return Err(format!("line {}: the second entry must be base", i + 1))
            }
            _ => values.push((name.to_string(), value.to_string())),
        }
    }
    let guid = guid.ok_or("no guid line")?;
    let base = base.ok_or("no base line")?;
    Ok(PackagedStarts { guid, base, values })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn what_is_rendered_parses_back() {
        let starts = PackagedStarts {
            guid: "{abc}".into(),
            base: "{shipped}".into(),
            values: vec![
                ("m[2]".into(), "3352.785".into()),
                ("pose[3]".into(), "-20.0".into()),
            ],
        };
        let text = render("truck x\nboomsim package", &starts);
        assert!(text.starts_with("# truck x\n# boomsim package\nguid = {abc}\nbase = {shipped}\n"));
        assert_eq!(parse(&text).unwrap(), starts);
    }

    #[test]
    fn bad_lines_are_named() {
        let cases = [
            ("m[2] = 1\n", "line 1: the first entry must be guid"),
            (
                "guid = {a}\nm[2] = 1\n",
                "line 2: the second entry must be base",
            ),
            (
                "guid = {a}\nbase = {b}\n\nm[2] 1\n",
                "line 4: expected name = value",
            ),
            ("# only\n", "no guid line"),
            ("guid = {a}\n", "no base line"),
            (
                "guid = {a}\nbase = {b}\nm[2] =\n",
                "line 3: expected name = value",
            ),
        ];
        for (text, want) in cases {
            assert_eq!(parse(text).unwrap_err(), want, "{text:?}");
        }
    }
}
