//! A report's Markdown as one self-contained HTML document, `report.html`: the same text and
//! tables, each figure that `report.md` names on a line of its own (`![caption](name.svg)`)
//! inline as SVG beside the text that explains it, the styles inline, no script and nothing
//! fetched. Printed (or as `report.pdf`, [`crate::pdf`]) it is an A4 document: figures and
//! short tables kept on one page, a running header with the report's title and boom and the
//! version and date of its `Written by boomsim …` line, and a footer with the command that
//! reproduces it and the page numbers.

use crate::error::{file_error, Error, Result};
use crate::provenance::WRITTEN_BY;
use pulldown_cmark::{html, Event, Options, Parser, Tag, TagEnd};

/// What the running header shows, read off the report's Markdown.
#[derive(Debug, Clone, PartialEq)]
pub struct Header {
    /// The first `# ` heading.
    pub title: String,
    /// The `Written by boomsim …` line (empty if the report has none).
    pub written: String,
    /// The command of the `Reproduce: `…`` line (empty if the report has none).
    pub command: String,
}

impl Header {
    /// The written line's two parts: `boomsim VERSION, DATE` and the subject (empty if the
    /// line is not there or not of that form).
    pub fn parts(&self) -> (String, String) {
        let Some(rest) = self.written.strip_prefix(WRITTEN_BY) else {
            return (String::new(), String::new());
        };
        let (by, subject) = rest.split_once("; ").unwrap_or((rest, ""));
        (
            format!("boomsim {}", by.replacen(" on ", ", ", 1)),
            subject.trim_end_matches('.').to_string(),
        )
    }

    /// The header of `markdown`.
    pub fn of(markdown: &str) -> Header {
        let title = markdown
            .lines()
            .find_map(|l| l.strip_prefix("# "))
            .unwrap_or("boomsim report")
            .trim()
            .to_string();
        let written = markdown
            .lines()
            .find(|l| l.starts_with(WRITTEN_BY))
            .unwrap_or("")
            .trim()
            .to_string();
        let command = markdown
            .lines()
            .find_map(|l| l.strip_prefix("Reproduce: `")?.strip_suffix('`'))
            .unwrap_or("")
            .to_string();
        Header {
            title,
            written,
            command,
        }
    }
}

/// The figure line of a report, `![caption](name.svg)` alone on its line: (caption, name).
fn figure_line(line: &str) -> Option<(&str, &str)> {
    let rest = line.trim().strip_prefix("![")?;
    let (caption, rest) = rest.split_once("](")?;
    let name = rest.strip_suffix(')')?;
    (name.ends_with(".svg") && !name.contains(['/', '\\', ' '])).then_some((caption, name))
}

/// `text` with `&`, `<`, `>` and `"` escaped for HTML.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

/// `text` as a CSS string literal (the running header's `content`).
fn css_string(text: &str) -> String {
    let mut out = String::from("\"");
    for c in text.chars() {
        match c {
            '"' | '\\' => {
                out.push('\\');
                out.push(c);
            }
            '\n' | '\r' => out.push(' '),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// An SVG document as an inline element: the XML declaration and blank lines left out.
fn inline_svg(svg: &str) -> String {
    let start = svg.find("<svg").unwrap_or(0);
    svg[start..]
        .lines()
        .filter(|l| !l.trim().is_empty())
        .collect::<Vec<_>>()
        .join("\n")
}

/// The document's styles: on screen a readable column; printed, A4 with the running header
/// and page numbers, figures at the text width, nothing split that fits on a page.
fn styles(header: &Header) -> String {
    let (by, subject) = header.parts();
    format!(
        r#"
:root {{ color-scheme: light; }}
body {{ font-family: "DejaVu Sans", "Liberation Sans", Arial, sans-serif; font-size: 10.5pt;
  line-height: 1.4; color: #111; background: #fff; max-width: 190mm; margin: 0 auto;
  padding: 8mm 10mm; }}
h1 {{ font-size: 17pt; margin: 2mm 0 3mm; }}
h2 {{ font-size: 13.5pt; margin: 6mm 0 2mm; border-bottom: 1px solid #ccc;
  break-after: avoid; }}
h3 {{ font-size: 11.5pt; margin: 4mm 0 2mm; break-after: avoid; }}
p, li {{ overflow-wrap: break-word; }}
code {{ font-family: "DejaVu Sans Mono", monospace; font-size: 0.9em;
  overflow-wrap: break-word; }}
p > code {{ overflow-wrap: anywhere; }}
table {{ border-collapse: collapse; width: 100%; font-size: 8pt; margin: 2mm 0 4mm; }}
table.short {{ break-inside: avoid; }}
thead {{ display: table-header-group; }}
tr {{ break-inside: avoid; }}
th, td {{ border: 1px solid #bbb; padding: 1px 4px; text-align: left; vertical-align: top;
  overflow-wrap: break-word; }}
th {{ background: #eee; }}
figure {{ margin: 3mm 0 5mm; break-inside: avoid; }}
figure svg {{ display: block; width: 100%; height: auto; max-height: 240mm; }}
figcaption {{ font-size: 9pt; color: #222; margin-top: 1.5mm; }}
@page {{ size: A4; margin: 16mm 15mm 15mm 15mm;
  @top-left {{ content: {title}; font-size: 8pt; color: #444; }}
  @top-right {{ content: {by}; font-size: 8pt; color: #444; white-space: nowrap; }}
  @bottom-left {{ content: {command}; font-size: 6.5pt; color: #444; }}
  @bottom-right {{ content: "page " counter(page) " of " counter(pages); font-size: 8pt;
    color: #444; white-space: nowrap; }} }}
@media print {{
  body {{ max-width: none; margin: 0; padding: 0; font-size: 9.5pt; }}
  table {{ font-size: 7.5pt; }}
  th, td {{ padding: 1px 3px; }}
  a {{ color: inherit; text-decoration: none; }}
}}
"#,
        title = css_string(&match subject.as_str() {
            "" => header.title.clone(),
            boom => format!("{} — {boom}", header.title),
        }),
        by = css_string(&by),
        command = css_string(&match header.command.as_str() {
            "" => String::new(),
            c => format!("reproduce: {c}"),
        }),
    )
}

/// The longest text (characters) of a table cell kept on one line.
const SHORT_CELL: usize = 12;

/// Rows a table may have and still be kept on one page when printed.
const SHORT_TABLE_ROWS: usize = 30;

/// `html` with the tables of at most [`SHORT_TABLE_ROWS`] rows marked `class="short"`:
/// those are kept on one page; a longer one breaks between rows (kept whole, it would be
/// pushed to the next page and leave the page before it empty).
fn mark_short_tables(html: &str) -> String {
    let mut out = String::with_capacity(html.len() + 256);
    let mut rest = html;
    while let Some(start) = rest.find("<table>") {
        let end = rest[start..]
            .find("</table>")
            .map_or(rest.len(), |e| start + e);
        let rows = rest[start..end].matches("<tr>").count();
        out.push_str(&rest[..start]);
        out.push_str(if rows <= SHORT_TABLE_ROWS {
            "<table class=\"short\">"
        } else {
            "<table>"
        });
        rest = &rest[start + "<table>".len()..];
    }
    out.push_str(rest);
    out
}

/// The report's Markdown as the self-contained HTML document; `figure(name)` gives the SVG
/// text of each figure the Markdown names (an error names the figure and its line). HTML in
/// the Markdown itself (from a model description's text, say) is shown as text, not
/// interpreted.
pub fn report_html(markdown: &str, figure: impl Fn(&str) -> Result<String>) -> Result<String> {
    let header = Header::of(markdown);
    // each figure line becomes a paragraph of its own holding a marker, replaced after
    let marker = |k: usize| format!("BOOMSIM-FIGURE-{k}");
    let mut figures = Vec::new();
    let mut body_md = String::with_capacity(markdown.len());
    for (n, line) in markdown.lines().enumerate() {
        match figure_line(line) {
            Some((caption, name)) => {
                let svg = figure(name).map_err(|e| {
                    Error::Output(format!("report.md line {}: figure {name}: {e}", n + 1))
                })?;
                body_md.push_str(&format!("\n{}\n\n", marker(figures.len())));
                figures.push(format!(
                    "<figure id=\"{}\">\n{}\n<figcaption>{}</figcaption>\n</figure>\n",
                    escape(name.trim_end_matches(".svg")),
                    inline_svg(&svg),
                    escape(caption)
                ));
            }
            None => {
                body_md.push_str(line);
                body_md.push('\n');
            }
        }
    }
    // HTML in the Markdown shown as text; an image that is not a figure line left as its
    // text (nothing of the document may be fetched)
    // a short text in a table cell (`0.37 %`, `±0.8308`) kept on one line: a narrow
    // column must not split a number from its unit
    let mut in_cell = false;
    let events = Parser::new_ext(&body_md, Options::ENABLE_TABLES).filter_map(|e| match e {
        Event::Html(s) | Event::InlineHtml(s) => Some(Event::Text(s)),
        Event::Start(Tag::Image { .. }) | Event::End(TagEnd::Image) => None,
        Event::Start(Tag::TableCell) => {
            in_cell = true;
            Some(e)
        }
        Event::End(TagEnd::TableCell) => {
            in_cell = false;
            Some(e)
        }
        Event::Text(s) if in_cell && s.chars().count() <= SHORT_CELL => {
            Some(Event::Text(s.replace(' ', "\u{a0}").into()))
        }
        // a path in a cell may break after its slashes, nowhere else
        Event::Code(s) if in_cell && s.contains('/') => Some(Event::InlineHtml(
            format!("<code>{}</code>", escape(&s).replace('/', "/<wbr>")).into(),
        )),
        e => Some(e),
    });
    let mut body = String::with_capacity(2 * body_md.len());
    html::push_html(&mut body, events);
    for (k, f) in figures.iter().enumerate() {
        let paragraph = format!("<p>{}</p>\n", marker(k));
        if !body.contains(&paragraph) {
            return Err(Error::Output(format!(
                "report.md: figure {} is not on a line of its own outside code or a quote",
                k + 1
            )));
        }
        body = body.replacen(&paragraph, f, 1);
    }
    let body = mark_short_tables(&body);
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<meta name=\"generator\" content=\"boomsim {}\">\n<title>{}</title>\n<style>{}</style>\n</head>\n<body>\n<main>\n{body}</main>\n</body>\n</html>\n",
        env!("CARGO_PKG_VERSION"),
        escape(&header.title),
        styles(&header),
    ))
}

/// `report.html` of a results folder from its `report.md` and the SVG figures beside it.
pub fn report_html_of(dir: &std::path::Path) -> Result<String> {
    let md_path = dir.join("report.md");
    let markdown =
        std::fs::read_to_string(&md_path).map_err(|e| file_error(&md_path, e.to_string()))?;
    report_html(&markdown, |name| {
        std::fs::read_to_string(dir.join(name))
            .map_err(|e| file_error(dir.join(name), e.to_string()))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SVG: &str = "<?xml version=\"1.0\"?>\n<svg width=\"10\" height=\"5\" viewBox=\"0 0 10 5\" xmlns=\"http://www.w3.org/2000/svg\">\n\n<rect width=\"10\" height=\"5\"/>\n</svg>\n";

    fn doc() -> String {
        format!(
            "# Title & more\n\n{WRITTEN_BY}9.9 on 2026-12-24 at 00:00 UTC; boom \"x\".\n\nReproduce: `boomsim study --out d`\n\n## Result\n\n- Containment: **FAIL**\n\n| a | b |\n|---|---|\n| 1 | <2> |\n| 0.37 % | `a/b` |\n\n![Figure 6: the \"bounds\" & samples](figure6.svg)\n\nAfter ![a picture](http://example.com/x.png).\n\n<script>x</script>\n"
        )
    }

    #[test]
    fn the_markdown_becomes_one_document_with_its_figures_inline() {
        let html = report_html(&doc(), |name| {
            assert_eq!(name, "figure6.svg");
            Ok(SVG.to_string())
        })
        .unwrap();
        assert!(html.starts_with("<!DOCTYPE html>"));
        assert!(html.contains("<title>Title &amp; more</title>"));
        assert!(html.contains("<h2>Result</h2>"));
        assert!(html.contains("<strong>FAIL</strong>"));
        assert!(html.contains("<td>1</td>"), "{html}");
        assert!(
            html.contains("<td>0.37\u{a0}%</td>"),
            "a number kept with its unit"
        );
        assert!(
            html.contains("<table class=\"short\">"),
            "a two-row table kept whole"
        );
        assert!(!html.contains("<2>"), "raw text escaped or dropped");
        // the figure inline, its caption escaped, no declaration, no blank line in it
        let fig = &html[html.find("<figure id=\"figure6\">").unwrap()..];
        let fig = &fig[..fig.find("</figure>").unwrap()];
        assert!(fig.contains("<svg width=\"10\""));
        assert!(!fig.contains("<?xml"));
        assert!(!fig.contains("\n\n"));
        assert!(
            fig.contains("<figcaption>Figure 6: the &quot;bounds&quot; &amp; samples</figcaption>")
        );
        assert!(!html.contains("<img"), "no figure left as a link");
        assert!(
            html.contains("<p>After a picture.</p>"),
            "an image left as its text"
        );
        assert!(
            html.contains("&lt;script&gt;x&lt;/script&gt;"),
            "raw HTML shown as text"
        );
        // the running header: the title and the written line, as CSS strings
        assert!(html.contains("content: \"boomsim 9.9, 2026-12-24 at 00:00 UTC\""));
        assert!(
            html.contains("content: \"Title & more — boom \\\"x\\\"\""),
            "{html}"
        );
        assert!(
            html.contains("content: \"reproduce: boomsim study --out d\""),
            "{html}"
        );
        // self-contained: nothing fetched, no script
        for needle in ["<script", "http://", "https://", "src=", "@import", "url("] {
            let outside_svg_namespace = html.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
            assert!(!outside_svg_namespace.contains(needle), "{needle}");
        }
    }

    #[test]
    fn a_missing_figure_is_an_error_naming_it_and_its_line() {
        let e = report_html(&doc(), |_| Err(Error::Output("no such file".into())))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("report.md line 16: figure figure6.svg: no such file"),
            "{e}"
        );
    }

    #[test]
    fn a_figure_inside_code_is_an_error_not_a_lost_figure() {
        let e = report_html("# T\n\n```\n![a](f.svg)\n```\n", |_| Ok(SVG.to_string()))
            .unwrap_err()
            .to_string();
        assert!(e.contains("figure 1 is not on a line of its own"), "{e}");
    }

    #[test]
    fn long_tables_may_break_short_ones_not() {
        let rows = |n: usize| "<tr><td>x</td></tr>".repeat(n);
        let html = format!(
            "<table>{}</table><p>a</p><table>{}</table>",
            rows(3),
            rows(31)
        );
        assert_eq!(
            mark_short_tables(&html),
            format!(
                "<table class=\"short\">{}</table><p>a</p><table>{}</table>",
                rows(3),
                rows(31)
            )
        );
    }

    #[test]
    fn only_a_line_of_its_own_naming_an_svg_is_a_figure() {
        assert_eq!(figure_line("![a b](f.svg)"), Some(("a b", "f.svg")));
        assert_eq!(figure_line("text ![a](f.svg)"), None);
        assert_eq!(figure_line("![a](f.png)"), None);
        assert_eq!(figure_line("![a](../f.svg)"), None);
    }
}
