//! XML helpers shared by the model-description reader and the engine's SSP reader: a parsed tree (`roxmltree`)
//! with errors that give line and column, and lookups of elements and attributes by their
//! local name, so that the readers are namespace-agnostic (`ssd:System`, `x:System` and
//! `System` in a default namespace are the same element).

use roxmltree::{Document, Node};

/// The XML tree of `text` (a DTD allowed), or the error as `line L, column C: message`.
pub fn parse_tree(text: &str) -> Result<Document<'_>, String> {
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..Default::default()
    };
    Document::parse_with_options(text, options).map_err(|e| {
        let pos = e.pos();
        let full = e.to_string();
        let msg = full.strip_suffix(&format!(" at {pos}")).unwrap_or(&full);
        format!("line {}, column {}: {msg}", pos.row, pos.col)
    })
}

/// The value of the attribute of `node` whose local name is `name`.
pub fn attribute<'a>(node: Node<'a, '_>, name: &str) -> Option<&'a str> {
    node.attributes()
        .find(|a| a.name() == name)
        .map(|a| a.value())
}

/// The attribute of `node` called `name`, which must be there.
pub fn required(node: Node, name: &str) -> Result<String, String> {
    attribute(node, name)
        .map(str::to_string)
        .ok_or_else(|| format!("<{}> has no {name} attribute", node.tag_name().name()))
}

/// The attribute of `node` called `name`, if there, as a `T` (`what` names the type in the
/// error).
pub fn number<T: std::str::FromStr>(
    node: Node,
    name: &str,
    what: &str,
) -> Result<Option<T>, String> {
    attribute(node, name)
        .map(|v| {
            v.trim()
                .parse()
                .map_err(|_| format!("<{}> {name}={v:?} is not {what}", node.tag_name().name()))
        })
        .transpose()
}

/// The child elements of `node` whose local name is `name`, in document order.
pub fn children<'a, 'i>(
    node: Node<'a, 'i>,
    name: &'a str,
) -> impl Iterator<Item = Node<'a, 'i>> + 'a {
    node.children()
        .filter(move |c| c.is_element() && c.tag_name().name() == name)
}

/// The element tree of `text` as JSON, for scripts that read an XML file through this
/// reader: each element `{"tag": …, "attributes": [[name, value], …], "children": […]}`,
/// tags and attribute names as local names, attributes in document order; text, comments
/// and processing instructions are left out. Errors as [`parse_tree`]'s.
pub fn tree_json(text: &str) -> Result<String, String> {
    let doc = parse_tree(text)?;
    let mut out = String::with_capacity(text.len());
    element_json(doc.root_element(), &mut out);
    out.push('\n');
    Ok(out)
}

fn element_json(node: Node, out: &mut String) {
    out.push_str("{\"tag\":");
    json_string(node.tag_name().name(), out);
    out.push_str(",\"attributes\":[");
    for (i, a) in node.attributes().enumerate() {
        out.push_str(if i == 0 { "[" } else { ",[" });
        json_string(a.name(), out);
        out.push(',');
        json_string(a.value(), out);
        out.push(']');
    }
    out.push_str("],\"children\":[");
    for (i, c) in node.children().filter(|c| c.is_element()).enumerate() {
        if i > 0 {
            out.push(',');
        }
        element_json(c, out);
    }
    out.push_str("]}");
}

/// `s` as a JSON string literal (RFC 8259: `"`, `\` and control characters escaped).
fn json_string(s: &str, out: &mut String) {
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elements_and_attributes_are_found_by_local_name() {
        let s = r#"<?xml version="1.0"?><ssd:System xmlns:ssd="http://x" ssd:name="a" n="1.5"><ssd:Elements/><Elements/></ssd:System>"#;
        let doc = parse_tree(s).unwrap();
        let root = doc.root_element();
        assert_eq!(attribute(root, "name"), Some("a"));
        assert_eq!(number::<f64>(root, "n", "a number"), Ok(Some(1.5)));
        assert_eq!(number::<f64>(root, "m", "a number"), Ok(None));
        assert_eq!(
            number::<u32>(root, "name", "an integer"),
            Err("<System> name=\"a\" is not an integer".into())
        );
        assert_eq!(
            required(root, "guid"),
            Err("<System> has no guid attribute".into())
        );
        assert_eq!(children(root, "Elements").count(), 2);
    }

    #[test]
    fn the_tree_as_json_keeps_attribute_order_and_escapes() {
        let s = "<?xml version=\"1.0\"?>\n<!-- c --><a z=\"1\" b=\"q&quot;\\&#10;\">text<b/><c x=\"&#9;\"><d/></c></a>";
        assert_eq!(
            tree_json(s).unwrap(),
            r#"{"tag":"a","attributes":[["z","1"],["b","q\"\\\n"]],"children":[{"tag":"b","attributes":[],"children":[]},{"tag":"c","attributes":[["x","\t"]],"children":[{"tag":"d","attributes":[],"children":[]}]}]}"#
                .to_string()
                + "\n"
        );
        assert!(tree_json("<a><b></a>").unwrap_err().starts_with("line 1"));
    }

    #[test]
    fn malformed_xml_reports_line_and_column_once() {
        let e = parse_tree("<a>\n  <b>\n</a>").unwrap_err();
        assert!(e.starts_with("line 3, column"), "{e}");
        assert!(!e.contains(" at 3:"), "{e}");
    }
}
