//! The study's figures: every SVG also as a valid, non-blank PNG of the same pixel size, and
//! the default study's Figure 6 small enough to open (every sample curve still drawn).

use cosim::series::Series;
use orchestrator::plot::{figure5, figure6, svg_to_png, Figure};
use orchestrator::study::{bounds_columns, sample_columns, StudyRuns};
use orchestrator::worst_case::{Attained, WorstCases};

mod common;
use common::{ssp, succeeds};
use std::path::Path;

/// The figures' size (px), two panels of 450 across (the print width's legibility, see
/// `orchestrator::plot::PRINT_WIDTH_PX`) and the title's 40 above: Figure 5 three panels
/// of 300 down, Figure 6 four of 260 (joints 2–7 and the tip).
const SIZE5: (u32, u32) = (900, 940);
const SIZE6: (u32, u32) = (900, 1080);

/// PNG CRC-32 (ISO-HDLC, reflected 0xEDB88320) of `bytes`.
fn crc32(bytes: &[u8]) -> u32 {
    let mut c = 0xFFFF_FFFFu32;
    for &b in bytes {
        c ^= u32::from(b);
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xEDB8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    !c
}

/// Checks the PNG's structure: signature, IHDR first (returns its width and height), every
/// chunk's CRC, IEND last with nothing after it.
fn png_structure(png: &[u8]) -> (u32, u32) {
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    let mut at = 8;
    let mut chunks = Vec::new();
    let mut size = None;
    while at < png.len() {
        assert!(at + 12 <= png.len(), "truncated chunk at byte {at}");
        let len = be(&png[at..]) as usize;
        let end = at + 8 + len;
        assert!(end + 4 <= png.len(), "truncated chunk at byte {at}");
        let kind = String::from_utf8_lossy(&png[at + 4..at + 8]).to_string();
        assert_eq!(
            crc32(&png[at + 4..end]),
            be(&png[end..]),
            "CRC of chunk {kind} at byte {at}"
        );
        if chunks.is_empty() {
            assert_eq!((kind.as_str(), len), ("IHDR", 13), "IHDR first");
            size = Some((be(&png[at + 8..]), be(&png[at + 12..])));
        }
        chunks.push(kind);
        at = end + 4;
    }
    assert_eq!(
        chunks.last().map(String::as_str),
        Some("IEND"),
        "{chunks:?}"
    );
    assert!(chunks.iter().any(|c| c == "IDAT"), "{chunks:?}");
    size.unwrap()
}

/// Decodes the PNG (8-bit RGBA) into its pixels.
fn pixels(png: &[u8]) -> Vec<[u8; 4]> {
    let mut reader = png::Decoder::new(std::io::Cursor::new(png))
        .read_info()
        .expect("decodable PNG");
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).expect("decodable PNG");
    assert_eq!(
        (info.color_type, info.bit_depth),
        (png::ColorType::Rgba, png::BitDepth::Eight)
    );
    buf[..info.buffer_size()]
        .chunks_exact(4)
        .map(|p| [p[0], p[1], p[2], p[3]])
        .collect()
}

/// Checks a figure: the SVG's and the PNG's pixel size are `size`, the PNG valid and opaque,
/// not blank, with pixels of every colour in `colours` (RGB) and, where DejaVu Sans is
/// installed, the title's text drawn.
fn check_figure(figure: &Figure, size: (u32, u32), colours: &[[u8; 3]]) {
    let root = format!(
        "<svg width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\"",
        size.0, size.1, size.0, size.1
    );
    assert!(figure.svg.starts_with(&root), "{}", &figure.svg[..100]);
    assert_eq!(png_structure(&figure.png), size, "IHDR width, height");
    let px = pixels(&figure.png);
    assert_eq!(px.len(), (size.0 * size.1) as usize);
    assert!(px.iter().all(|p| p[3] == 255), "opaque");
    let not_white = px.iter().filter(|p| p[..3] != [255, 255, 255]).count();
    assert!(not_white > px.len() / 50, "{not_white} pixels drawn");
    for c in colours {
        assert!(
            px.iter().any(|p| p[..3] == c[..]),
            "no pixel of colour {c:?}"
        );
    }
    if Path::new("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf").exists() {
        // the title is the only thing in the top 30 rows
        let title_ink = px[..(size.0 * 30) as usize]
            .iter()
            .filter(|p| p[0] < 128)
            .count();
        assert!(title_ink > 200, "title text: {title_ink} dark pixels");
    }
}

/// A small synthetic study: `n` samples of 3001 points (30 s at 0.01 s), every sample
/// between the bounds.
/// `n` samples of a study of a boom of `sections` sections, its curves made up.
fn synthetic(n: usize, sections: usize) -> StudyRuns {
    let times: Vec<f64> = (0..=3000).map(|k| k as f64 * 0.01).collect();
    let series = |headers: Vec<String>, value: &dyn Fn(&str, f64) -> f64| Series {
        rows: times
            .iter()
            .map(|&t| headers.iter().map(|h| value(h, t)).collect())
            .collect(),
        times: times.clone(),
        headers,
    };
    let bounds = series(bounds_columns(sections), &|h, t| {
        let wave = (1.5 * t).sin();
        if h.contains("_upper") {
            wave + 2.0
        } else if h.contains("_lower") {
            wave - 2.0
        } else if h.starts_with("pf.F_mid") {
            5e3 * (0.7 * t).cos()
        } else if h.starts_with("pf.F_rad") {
            1e3
        } else {
            wave
        }
    });
    let samples = (0..n)
        .map(|s| {
            let phase = s as f64;
            series(sample_columns(sections), &|_, t| {
                (1.5 * t).sin() + 0.8 * (7.0 * t + phase).sin() * (0.2 * t + phase).cos()
            })
        })
        .collect();
    StudyRuns {
        bounds,
        samples,
        bounds_seconds: 0.0,
        monte_carlo_seconds: 0.0,
        sections,
    }
}

#[test]
fn figures_of_a_synthetic_study_are_valid_pngs_of_the_svgs_size() {
    let runs = synthetic(5, 6);
    let red = [255, 0, 0];
    let blue = [0, 0, 255];
    let grey = [160, 160, 160];
    // a worst case of rod 3 drawn beside the samples
    let trajectory: Vec<f64> = runs.bounds.times.iter().map(|t| 0.5 * t.sin()).collect();
    let worst = WorstCases {
        attained: vec![Attained {
            quantity: "theta[3]".into(),
            file: "theta_3".into(),
            unit: "deg",
            step: 1,
            time: 0.0,
            upper: 0.0,
            half_width: 0.0,
            constructed_half_width: 0.0,
            response: 0.0,
            relative_error: 0.0,
            norm: 1.0,
            trajectory,
            replayed: runs.bounds.clone(),
            forces: vec![],
            table: String::new(),
        }],
        nonlinear: Err("not run".into()),
    };
    check_figure(
        &figure6(&runs, &worst).unwrap(),
        SIZE6,
        &[red, blue, grey, [0, 150, 0]],
    );
    check_figure(
        &figure5(&runs.bounds, 6).unwrap(),
        SIZE5,
        &[[90, 120, 200], [20, 20, 20]],
    );
}

/// A boom of four sections: one panel per joint 2..5 and the tip (five panels, three rows of
/// two), and one per bend (four panels, two rows).
#[test]
fn figures_of_a_four_section_boom_have_a_panel_per_joint() {
    let runs = synthetic(2, 4);
    let worst = WorstCases {
        attained: vec![],
        nonlinear: Err("not run".into()),
    };
    let six = figure6(&runs, &worst).unwrap();
    assert!(six.svg.contains("joint 5") && !six.svg.contains("joint 6"));
    check_figure(&six, (900, 3 * 260 + 40), &[[255, 0, 0], [0, 0, 255]]);
    let five = figure5(&runs.bounds, 4).unwrap();
    assert!(five.svg.contains("bend of joint 5") && !five.svg.contains("bend of joint 6"));
    check_figure(&five, (900, 2 * 300 + 40), &[[90, 120, 200], [20, 20, 20]]);
    // a bend the boom lacks is an error naming its column
    let e = figure5(&runs.bounds, 5).unwrap_err().to_string();
    assert!(e.contains("F_mid[6]"), "{e}");
}

#[test]
fn figure_from_svg_renders_the_svg_it_is_given() {
    let svg = r##"<svg width="64" height="48" viewBox="0 0 64 48" xmlns="http://www.w3.org/2000/svg"><rect width="64" height="48" fill="#FFFFFF"/><polyline fill="none" stroke="#0000FF" stroke-width="3" points="4,4 60,44"/></svg>"##;
    let f = Figure::from_svg(svg.to_string()).unwrap();
    assert_eq!(f.svg, svg);
    assert_eq!(f.png, svg_to_png(svg).unwrap(), "deterministic");
    assert_eq!(png_structure(&f.png), (64, 48));
    let px = pixels(&f.png);
    assert!(px.iter().any(|p| p[..3] == [0, 0, 255]), "the line");
    assert_eq!(px[63], [255, 255, 255, 255], "white elsewhere");
    // a figure of a series without the figure's columns is an error, not a panic
    let mut runs = synthetic(1, 6);
    let c = runs.bounds.col("boom.theta_upper[2]").unwrap();
    runs.bounds.headers[c] = "renamed".into();
    let none = WorstCases {
        attained: vec![],
        nonlinear: Err("not run".into()),
    };
    let e = figure6(&runs, &none).unwrap_err().to_string();
    assert!(e.contains("boom.theta_upper[2]"), "{e}");
}

#[test]
fn the_default_study_writes_a_small_figure6_and_both_pngs() {
    ssp(); // the study's default system, built by scripts/package.sh
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    // the defaults: 30 s at 0.01 s, 200 samples
    let o = succeeds(&["study", "--out", out.to_str().unwrap()]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("(30 s at 0.01 s, 200 samples"), "{stdout}");
    let svg6 = std::fs::read_to_string(out.join("figure6.svg")).unwrap();
    assert!(
        svg6.len() < 3_000_000,
        "figure6.svg is {} bytes",
        svg6.len()
    );
    assert_eq!(
        svg6.matches("stroke=\"#A0A0A0\"").count(),
        7 * 200,
        "every sample drawn in every panel (joints 2–7 and the tip)"
    );
    for (name, size) in [("figure5.png", SIZE5), ("figure6.png", SIZE6)] {
        let png = std::fs::read(out.join(name)).unwrap();
        assert_eq!(png_structure(&png), size, "{name}");
        let px = pixels(&png);
        assert!(
            px.iter().filter(|p| p[..3] != [255, 255, 255]).count() > px.len() / 50,
            "{name} is blank"
        );
    }
}
