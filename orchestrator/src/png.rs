//! A figure's SVG as PNG (resvg, with the system's fonts), behind the default feature `png`.
//! A build without it (the fuzz targets', which parse and never draw) spares the font and
//! SVG stack; its [`svg_to_png`] refuses by name, so no study writes a figure without its
//! picture unnoticed.

use cosim::error::{Error, Result};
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

/// Renders SVG text to PNG bytes at the SVG's own pixel size (scale 1, 96 dpi) on a white
/// background. Text needs system fonts (DejaVu Sans for `sans-serif`); without them the
/// PNG is still written, without text.
#[cfg(feature = "png")]
pub fn svg_to_png(svg: &str) -> Result<Vec<u8>> {
    let png_error =
        |e: &dyn std::fmt::Display| Error::System(format!("cannot render the figure as PNG: {e}"));
    let options = usvg::Options {
        font_family: "DejaVu Sans".into(),
        fontdb: fonts(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| png_error(&e))?;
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

/// Without the feature `png`: an error that says so (see the module documentation).
#[cfg(not(feature = "png"))]
pub fn svg_to_png(_svg: &str) -> Result<Vec<u8>> {
    Err(Error::System(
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
