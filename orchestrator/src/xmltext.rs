//! XML helpers shared by the model-description and SSP readers: a well-formedness pass that
//! reports line and column, and prefix stripping so that readers are namespace-agnostic
//! (serde-xml-rs matches element names with their prefix: `ssd:System` and `System`
//! would otherwise be different elements).

use xml::common::Position;
use xml::reader::{EventReader, XmlEvent as ReadEvent};
use xml::writer::{EmitterConfig, XmlEvent as WriteEvent};

/// Re-emits `text` with every element and attribute name reduced to its local part and the
/// namespace declarations dropped. Errors carry `line:column` of the original text.
pub fn strip_prefixes(text: &str) -> Result<String, String> {
    let reader = EventReader::new(text.as_bytes());
    let mut out = Vec::with_capacity(text.len());
    let mut writer = EmitterConfig::new()
        .perform_indent(false)
        .write_document_declaration(false)
        .keep_element_names_stack(false)
        .create_writer(&mut out);
    for event in reader {
        let event = event.map_err(|e| {
            let p = e.position();
            let full = e.msg().to_string();
            let msg = full.as_str();
            // the message may start with its own "row:col " position
            let msg = match msg.split_once(' ') {
                Some((pos, rest))
                    if pos.contains(':') && pos.chars().all(|c| c.is_ascii_digit() || c == ':') =>
                {
                    rest
                }
                _ => msg,
            };
            format!("line {}, column {}: {msg}", p.row + 1, p.column + 1)
        })?;
        let written = match event {
            ReadEvent::StartElement {
                name, attributes, ..
            } => {
                let attrs: Vec<(String, String)> = attributes
                    .into_iter()
                    .map(|a| (a.name.local_name, a.value))
                    .collect();
                let mut start = WriteEvent::start_element(name.local_name.as_str());
                for (k, v) in &attrs {
                    start = start.attr(k.as_str(), v);
                }
                writer.write(start)
            }
            ReadEvent::EndElement { name } => {
                writer.write(WriteEvent::end_element().name(name.local_name.as_str()))
            }
            ReadEvent::Characters(s) | ReadEvent::CData(s) => {
                writer.write(WriteEvent::characters(&s))
            }
            _ => Ok(()),
        };
        written.map_err(|e| format!("cannot re-emit XML: {e}"))?;
    }
    drop(writer);
    String::from_utf8(out).map_err(|e| format!("XML is not UTF-8: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prefixes_and_namespaces_are_removed() {
        let s = r#"<?xml version="1.0"?><ssd:System xmlns:ssd="http://x" ssd:name="a"><ssd:Elements/></ssd:System>"#;
        let out = strip_prefixes(s).unwrap();
        assert!(out.contains(r#"<System name="a">"#), "{out}");
        assert!(out.contains("<Elements"), "{out}");
        assert!(!out.contains("xmlns"), "{out}");
    }

    #[test]
    fn malformed_xml_reports_line_and_column() {
        let e = strip_prefixes("<a>\n  <b>\n</a>").unwrap_err();
        assert!(e.starts_with("line 3, column"), "{e}");
    }
}
