//! A figure's SVG as PNG (resvg, with the system's fonts), behind the default feature `png`.
//! A build without it (the fuzz targets', which parse and never draw) spares the font and
//! SVG stack; its [`svg_to_png`] refuses by name, so no study writes a figure without its
//! picture unnoticed.

use crate::error::{Error, Result};
#[cfg(feature = "png")]
use resvg::{tiny_skia, usvg};
#[cfg(feature = "png")]
use std::sync::{Arc, OnceLock};

/// Where Debian's fonts-dejavu-core puts DejaVu Sans, the face the figures' text uses.
#[cfg(feature = "png")]
const DEJAVU_DIR: &str = "/usr/share/fonts/truetype/dejavu";

/// The font database of the PNG rendering, loaded once per process: the system's fonts, with
/// the generic family `sans-serif` (the figures' text) resolved to DejaVu Sans, else to the
/// first family found; `serif` (resvg's fallback) too if its default face is missing.
/// Without any font it is empty and the PNG has no text.
#[cfg(feature = "png")]
fn fonts() -> Arc<usvg::fontdb::Database> {
    static FONTS: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    FONTS
        .get_or_init(|| {
            use usvg::fontdb::{Database, Family, Query};
            let mut db = Database::new();
            db.load_system_fonts();
            let has = |db: &Database, family: Family| {
                let families = [family];
                db.query(&Query {
                    families: &families,
                    ..Query::default()
                })
                .is_some()
            };
            if !has(&db, Family::Name("DejaVu Sans")) {
                db.load_fonts_dir(DEJAVU_DIR);
            }
            let sans = if has(&db, Family::Name("DejaVu Sans")) {
                Some("DejaVu Sans".to_string())
            } else {
                db.faces()
                    .find_map(|f| f.families.first().map(|(name, _)| name.clone()))
            };
            if let Some(sans) = sans {
                if !has(&db, Family::Serif) {
                    db.set_serif_family(sans.clone());
                }
                db.set_sans_serif_family(sans);
            }
            Arc::new(db)
        })
        .clone()
}

/// The SVG parsed with the PNG's fonts (its text laid out as it is drawn).
#[cfg(feature = "png")]
fn parse(svg: &str) -> std::result::Result<usvg::Tree, usvg::Error> {
    let options = usvg::Options {
        font_family: "DejaVu Sans".into(),
        fontdb: fonts(),
        ..usvg::Options::default()
    };
    usvg::Tree::from_str(svg, &options)
}

/// Renders SVG text to PNG bytes at the SVG's own pixel size (scale 1, 96 dpi) on a white
/// background. Text needs system fonts (DejaVu Sans for `sans-serif`); without them the
/// PNG is still written, without text.
#[cfg(feature = "png")]
pub fn svg_to_png(svg: &str) -> Result<Vec<u8>> {
    let png_error =
        |e: &dyn std::fmt::Display| Error::Output(format!("cannot render the figure as PNG: {e}"));
    let tree = parse(svg).map_err(|e| png_error(&e))?;
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height()).ok_or_else(|| {
        png_error(&format!(
            "{} x {} pixels is not a drawable size",
            size.width(),
            size.height()
        ))
    })?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::identity(),
        &mut pixmap.as_mut(),
    );
    pixmap.encode_png().map_err(|e| png_error(&e))
}

/// One text of an SVG as laid out with the PNG's fonts.
#[derive(Debug, Clone, PartialEq)]
pub struct TextBox {
    /// The characters.
    pub text: String,
    /// Its box [x0, y0, x1, y1] in the SVG's user units (px), y downwards.
    pub extent: [f32; 4],
    /// Its smallest font size (px).
    pub font_size: f32,
}

/// The SVG's size (px) and every text in it, laid out with the PNG's fonts: what the
/// figures' checks measure ([`crate::plot::layout_problems`]).
#[cfg(feature = "png")]
pub fn text_boxes(svg: &str) -> Result<((f32, f32), Vec<TextBox>)> {
    fn collect(group: &usvg::Group, out: &mut Vec<TextBox>) {
        for node in group.children() {
            match node {
                usvg::Node::Group(g) => collect(g, out),
                usvg::Node::Text(t) => {
                    let b = t.abs_bounding_box();
                    out.push(TextBox {
                        text: t.chunks().iter().map(|c| c.text()).collect(),
                        extent: [b.left(), b.top(), b.right(), b.bottom()],
                        font_size: t
                            .chunks()
                            .iter()
                            .flat_map(|c| c.spans())
                            .map(|s| s.font_size().get())
                            .fold(f32::INFINITY, f32::min),
                    });
                }
                _ => {}
            }
        }
    }
    let tree =
        parse(svg).map_err(|e| Error::Output(format!("cannot read the figure's SVG: {e}")))?;
    let mut out = Vec::new();
    collect(tree.root(), &mut out);
    Ok(((tree.size().width(), tree.size().height()), out))
}

/// Without the feature `png`: no fonts to lay the text out with (see the module
/// documentation).
#[cfg(not(feature = "png"))]
pub fn text_boxes(_svg: &str) -> Result<((f32, f32), Vec<TextBox>)> {
    Err(Error::Output(
        "cannot lay out the figure's text: this build has no fonts (the orchestrator crate's feature `png`, on by default)".into(),
    ))
}

/// Without the feature `png`: an error that says so (see the module documentation).
#[cfg(not(feature = "png"))]
pub fn svg_to_png(_svg: &str) -> Result<Vec<u8>> {
    Err(Error::Output(
        "cannot render the figure as PNG: this build has no PNG rendering (the orchestrator crate's feature `png`, on by default)".into(),
    ))
}

#[cfg(all(test, feature = "png"))]
mod tests {
    use super::*;

    #[test]
    fn an_svg_renders_to_a_png_and_bad_svg_is_an_error() {
        let svg = r##"<svg width="30" height="20" xmlns="http://www.w3.org/2000/svg"><rect x="5" y="5" width="10" height="10" fill="#FF0000"/></svg>"##;
        let png = svg_to_png(svg).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        assert_eq!(
            &png[16..24],
            &[0, 0, 0, 30, 0, 0, 0, 20],
            "IHDR width, height"
        );
        let e = svg_to_png("not an svg").unwrap_err().to_string();
        assert!(e.starts_with("cannot render the figure as PNG: "), "{e}");
        let e = svg_to_png(r#"<svg width="0" height="0" xmlns="http://www.w3.org/2000/svg"/>"#)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("cannot render the figure as PNG: "), "{e}");
    }
}
