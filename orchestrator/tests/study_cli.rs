//! `boomsim study` end to end: results, figures, determinism, bad input, interruption.

mod common;
use common::{boomsim, boomsim_env, fails, root, succeeds};
use std::path::Path;
use std::process::Command;

/// Parses the SVG fully (valid XML) and returns the number of panels (x-axis labels) and
/// of curves (polylines) drawn in each of `colours`.
fn svg_counts(path: &Path, colours: &[&str]) -> (usize, Vec<usize>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut curves = vec![0; colours.len()];
    for e in xml::reader::EventReader::new(text.as_bytes()) {
        if let xml::reader::XmlEvent::StartElement {
            name, attributes, ..
        } = e.expect("valid SVG")
        {
            if name.local_name == "polyline" {
                if let Some(stroke) = attributes.iter().find(|a| a.name.local_name == "stroke") {
                    if let Some(k) = colours
                        .iter()
                        .position(|c| c.eq_ignore_ascii_case(&stroke.value))
                    {
                        curves[k] += 1;
                    }
                }
            }
        }
    }
    (text.matches("t (s)").count(), curves)
}

#[test]
fn short_study_writes_everything_and_is_deterministic_across_jobs() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    for (out, jobs) in [(&a, "1"), (&b, "2")] {
        let o = succeeds(&[
            "study",
            "--samples",
            "20",
            "--stop-time",
            "3",
            "--jobs",
            jobs,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(String::from_utf8_lossy(&o.stdout).contains("containment PASS (0 points outside"));
    }
    for f in [
        "bounds.csv",
        "mc_envelope.csv",
        "table8.csv",
        "per_stroke.csv",
        "per_stroke/tip_rest.csv",
        "per_stroke/theta_7_steady_strokes.csv",
    ] {
        assert_eq!(
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
            "{f} differs between --jobs 1 and 2"
        );
    }
    // the per-stroke bound: one row per quantity, each lower ≤ upper, the offsets l sin θ
    let per_stroke = std::fs::read_to_string(a.join("per_stroke.csv")).unwrap();
    let mut lines = per_stroke.lines();
    assert_eq!(
        lines.next(),
        Some("quantity,unit,rest_lower,rest_upper,steady_lower,steady_upper")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let names: Vec<&str> = rows.iter().map(|r| r[0]).collect();
    let mut want = vec!["tip".to_string()];
    want.extend((2..=7).map(|j| format!("theta[{j}]")));
    want.extend((2..=7).map(|j| format!("offset[{j}]")));
    assert_eq!(names, want, "{per_stroke}");
    for r in &rows {
        let v: Vec<f64> = r[2..].iter().map(|x| x.parse().unwrap()).collect();
        assert!(
            v[0] < 0.0 && v[0] <= v[1] && v[2] <= v[3] && v[1] > 0.0,
            "{r:?}"
        );
        assert_eq!(
            r[1],
            if r[0].starts_with("theta") {
                "deg"
            } else {
                "m"
            }
        );
    }
    let theta3: Vec<f64> = rows[2][2..].iter().map(|x| x.parse().unwrap()).collect();
    let offset3: Vec<f64> = rows[8][2..].iter().map(|x| x.parse().unwrap()).collect();
    for (t, o) in theta3.iter().zip(&offset3) {
        assert!(
            (o - 9.25 * t.to_radians().sin()).abs() < 1e-12,
            "{o} vs θ {t}"
        );
    }
    let table = std::fs::read_to_string(a.join("table8.csv")).unwrap();
    assert_eq!(
        table
            .lines()
            .filter(|l| l.split(',').next().unwrap().parse::<usize>().is_ok())
            .count(),
        7,
        "{table}"
    );
    let report = std::fs::read_to_string(a.join("report.md")).unwrap();
    for want in [
        "Containment: **PASS**",
        "| theta[3] (deg) | 0 |",
        "Where the forces come from",
        "Reproduce:",
        "| boom | `k[2]` | 15735500.0 |",
    ] {
        assert!(report.contains(want), "report lacks {want:?}");
    }
    // coverage > 0 for the joint angles
    let row = report
        .lines()
        .find(|l| l.starts_with("| theta[4] (deg)"))
        .unwrap();
    let coverage: f64 = row.split('|').nth(4).unwrap().trim().parse().unwrap();
    assert!(coverage > 0.0 && coverage <= 1.0 + 1e-9, "{row}");
    let (p5, c5) = svg_counts(&a.join("figure5.svg"), &["#5A78C8", "#141414"]);
    assert_eq!(
        (p5, c5),
        (6, vec![12, 6]),
        "figure 5: six panels, two band edges and a midpoint each"
    );
    let (p6, c6) = svg_counts(
        &a.join("figure6.svg"),
        &["#A0A0A0", "#FF0000", "#0000FF", "#009600"],
    );
    assert_eq!(
        (p6, c6),
        (7, vec![7 * 20, 7, 7, 7]),
        "figure 6: joints 2–7 and the tip, 20 samples grey, upper red, lower blue, worst case green"
    );
    // the worst cases: one force table per quantity, bound attained, norm 1
    for q in [
        "tip", "theta_2", "theta_3", "theta_4", "theta_5", "theta_6", "theta_7",
    ] {
        let t = std::fs::read_to_string(a.join(format!("worst_case/{q}.csv"))).unwrap();
        assert!(t.contains("\ntime,F2,F3,F4,F5,F6,F7\n"), "{q}: {t}");
        assert_eq!(
            t.lines().filter(|l| !l.starts_with('#')).count(),
            302,
            "{q}"
        );
    }
    for want in [
        "Per-stroke bound attained: **PASS**",
        "## The per-stroke bound: every stroke its own changeover",
        "What each bound is over",
        "| tip (m) | from rest |",
        "| tip (m) | steady pumping |",
        "Neither set contains the other",
        "Bound attained: **PASS**",
        "Linear validity: **PASS**",
        "| 1.000000000000 | `worst_case/tip.csv` |",
        "Nonlinear check: the nonlinear chain",
        "Rows 2 and 7 of the paper's Table 8",
        "| mode | frequency (Hz) | damping ratio |",
    ] {
        assert!(report.contains(want), "report lacks {want:?}");
    }
    for f in ["figure5.png", "figure6.png"] {
        assert!(
            std::fs::read(a.join(f))
                .unwrap()
                .starts_with(b"\x89PNG\r\n\x1a\n"),
            "{f}"
        );
    }
    // every figure prints legibly with no text cut at its edge
    for f in ["figure5.svg", "figure6.svg"] {
        let svg = std::fs::read_to_string(a.join(f)).unwrap();
        let problems = orchestrator::plot::layout_problems(&svg).unwrap();
        assert!(problems.is_empty(), "{f}: {problems:#?}");
    }
    the_report_html_holds_the_report(&a, &report, &["figure5", "figure6"]);
}

/// `report.html` beside `report.md`: the same title, verdict and sections, each figure
/// inline once with its caption, nothing linked; `boomsim report DIR` writes it again to
/// the byte from the folder's files.
fn the_report_html_holds_the_report(dir: &Path, report: &str, figures: &[&str]) {
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(
        report.contains("\nVerdict: **PASS** — every check passed"),
        "{report}"
    );
    assert!(html.contains("<p>Verdict: <strong>PASS</strong> — every check passed"));
    for line in report.lines().filter(|l| l.starts_with("## ")) {
        let heading = format!("<h2>{}</h2>", orchestrator::html::escape(&line[3..]));
        assert!(html.contains(&heading), "report.html lacks {heading}");
    }
    for f in figures {
        assert_eq!(
            html.matches(&format!("<figure id=\"{f}\">")).count(),
            1,
            "{f}"
        );
        let caption = report
            .lines()
            .find_map(|l| l.strip_suffix(&format!("]({f}.svg)")))
            .and_then(|l| l.strip_prefix("!["))
            .unwrap_or_else(|| panic!("report.md names no {f}.svg"));
        assert!(
            html.contains(&format!(
                "<figcaption>{}</figcaption>",
                orchestrator::html::escape(caption)
            )),
            "{f}: {caption}"
        );
        let svg = std::fs::read_to_string(dir.join(format!("{f}.svg"))).unwrap();
        assert!(html.contains(svg.trim_end()), "{f} inline as written");
    }
    for linked in ["<img", "<script", "<link", "src=\"", "href=\"http"] {
        assert!(!html.contains(linked), "report.html holds {linked}");
    }
    let first = std::fs::read(dir.join("report.html")).unwrap();
    std::fs::remove_file(dir.join("report.html")).unwrap();
    let o = succeeds(&["report", dir.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("wrote "));
    assert_eq!(std::fs::read(dir.join("report.html")).unwrap(), first);
}

/// `boomsim report`: a folder that is no results folder is refused by name; `--pdf` without
/// a browser says what to install and leaves report.html written.
#[test]
fn report_refuses_what_it_cannot_write() {
    let dir = tempfile::tempdir().unwrap();
    let o = boomsim(&["report", dir.path().to_str().unwrap()]);
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("is not a results folder of boomsim study or boomsim envelope"),
        "{e}"
    );
    let out = dir.path().join("s");
    succeeds(&[
        "study",
        "--samples",
        "4",
        "--stop-time",
        "1",
        "--per-stroke",
        "none",
        "--out",
        out.to_str().unwrap(),
    ]);
    std::fs::remove_file(out.join("report.html")).unwrap();
    let o = boomsim_env(
        &["report", out.to_str().unwrap(), "--pdf"],
        &[("BOOMSIM_CHROMIUM", "/nonexistent/chromium")],
    );
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains(
            "report.pdf not written (BOOMSIM_CHROMIUM = /nonexistent/chromium: no such program)"
        ),
        "{e}"
    );
    assert!(
        out.join("report.html").is_file(),
        "the HTML is written first"
    );
    assert!(!out.join("report.pdf").exists());
    // no browser on the PATH: what to install
    let o = boomsim_env(
        &["report", out.to_str().unwrap(), "--pdf"],
        &[("PATH", "/nonexistent"), ("BOOMSIM_CHROMIUM", "")],
    );
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("install Chromium (Debian: apt-get install chromium"),
        "{e}"
    );
}

/// `--per-stroke`: `none` computes no per-stroke bound and says so; the density per stroke
/// is stated; names that would not separate are refused naming the reason (a force table
/// has none, and the report says why: tests/dem.rs).
#[test]
fn the_per_stroke_choice_is_honoured_and_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let (none, density) = (dir.path().join("none"), dir.path().join("density"));
    let short = ["study", "--samples", "2", "--stop-time", "5"];
    let o = succeeds(
        &[
            &short[..],
            &["--per-stroke", "none", "--out", none.to_str().unwrap()],
        ]
        .concat(),
    );
    assert!(!String::from_utf8_lossy(&o.stdout).contains("per stroke ("));
    assert!(!none.join("per_stroke.csv").exists());
    let report = std::fs::read_to_string(none.join("report.md")).unwrap();
    assert!(
        report.contains("Per-stroke bound: none (not computed (--per-stroke none))"),
        "{report}"
    );
    let o = succeeds(
        &[
            &short[..],
            &[
                "--per-stroke",
                "changeover_time,flow_stall,density",
                "--out",
                density.to_str().unwrap(),
            ],
        ]
        .concat(),
    );
    let summary = String::from_utf8_lossy(&o.stdout);
    assert!(summary.contains("every stroke's changeover time, flow stall and density anywhere in their ranges, mean flow fixed for the run"), "{summary}");
    let report = std::fs::read_to_string(density.join("report.md")).unwrap();
    assert!(
        report.contains("density [2350, 2450] kg/m3 lie anywhere in their ranges"),
        "{report}"
    );
    for (names, want) in [
        (
            "changeover_time,flow_stall,flow",
            "a flow that changes between strokes",
        ),
        (
            "flow_stall",
            "changeover_time and flow_stall vary per stroke together",
        ),
        (
            "stall",
            "--per-stroke stall: not a range of the PipelineForce's load",
        ),
    ] {
        let out = dir.path().join("refused");
        fails(
            &[
                &short[..],
                &["--per-stroke", names, "--out", out.to_str().unwrap()],
            ]
            .concat(),
            want,
        );
        assert!(!out.exists());
    }
}

#[test]
fn sweep_writes_the_resonance_chart() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    succeeds(&[
        "study",
        "--samples",
        "2",
        "--stop-time",
        "20",
        "--sweep",
        "pf.stroke_period=2..6:9",
        "--out",
        out.to_str().unwrap(),
    ]);
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "pf.stroke_period,strokes_per_minute,tip_half_width_m,tip_mid_amplitude_m,tip_bound_m,rod_half_width_deg,valid,physical_tip_half_width_m,physical_tip_bound_m,per_stroke_tip_lower_m,per_stroke_tip_upper_m,near_harmonic,box_tip_bound_m,box_max_rotation_deg"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .map(|x| match x {
                    "true" => 1.0,
                    "false" => 0.0,
                    _ => x.parse().unwrap(),
                })
                .collect()
        })
        .collect();
    // the grid's 9 values, and 17 near the stroke period 1/f1 = 4.04 s where the stroke
    // meets the first mode (its second harmonic, at 8.08 s, is beyond the sweep)
    let grid: Vec<&Vec<f64>> = rows.iter().filter(|r| r[11] == 0.0).collect();
    let fine: Vec<&Vec<f64>> = rows.iter().filter(|r| r[11] == 1.0).collect();
    assert_eq!((rows.len(), grid.len(), fine.len()), (26, 9, 17));
    assert!(
        rows.windows(2).all(|w| w[0][0] <= w[1][0]),
        "in order of the value"
    );
    assert!(fine.iter().all(|r| (r[0] - 4.04).abs() < 0.13), "{fine:?}");
    for (k, r) in grid.iter().enumerate() {
        assert!((r[0] - (2.0 + 0.5 * k as f64)).abs() < 1e-12, "{r:?}");
    }
    for r in &rows {
        assert!((r[1] - 60.0 / r[0]).abs() < 1e-12, "{r:?}");
        assert!(
            r[2] > 0.0 && r[3] >= 0.0 && r[4] >= r[2].max(r[3]) - 1e-12,
            "{r:?}"
        );
        // the linear model is valid on the grid; only at the resonance itself may a
        // rotation bound leave the validity limit
        assert!(r[6] == 1.0 || r[11] == 1.0, "valid: {r:?}");
        // the physical sources alone: below the total, and their bound covers their half-width
        assert!(r[7] > 0.0 && r[7] < r[2] && r[8] >= r[7], "{r:?}");
        // the per-stroke bound: lower < 0 < upper, and wider than the fixed-parameter loads'
        // midpoint alone
        assert!(r[9] < 0.0 && r[10] > 0.0, "{r:?}");
    }
    // the per-stroke bound resonates where the stroke rate meets the first mode too
    let per_stroke_peak = rows
        .iter()
        .fold(&rows[0], |a, r| if r[10] > a[10] { r } else { a });
    assert!(
        (per_stroke_peak[0] - 4.04).abs() < 0.02,
        "per-stroke peak at {per_stroke_peak:?}"
    );
    // the midpoint resonates where the stroke rate meets the first mode (4.04 s), and the
    // added values resolve the peak the grid misses
    let peak = rows
        .iter()
        .fold(&rows[0], |a, r| if r[3] > a[3] { r } else { a });
    assert!((peak[0] - 4.04).abs() < 0.01, "peak at {peak:?}");
    let grid_peak = grid.iter().map(|r| r[4]).fold(0.0, f64::max);
    assert!(peak[4] > 1.5 * grid_peak, "{} vs {grid_peak}", peak[4]);
    for f in ["sweep.svg", "sweep.png"] {
        assert!(out.join(f).exists(), "{f}");
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("## Resonance chart"), "{report}");
    let invalid = rows.iter().filter(|r| r[6] == 0.0).count();
    if invalid > 0 {
        assert!(
            report.contains(&format!(
                "At {invalid} of the values the rotation bound leaves the validity limit"
            )),
            "{report}"
        );
    }
    assert!(report.contains("14.8 strokes per minute"), "{report}");
    // over the shipped structure box (damping ×0.5 among it): above the nominal bound at
    // every value, and largest where a boom of the box has its first mode on the stroke
    // (the band 14.0–15.6 strokes per minute: stroke periods 3.84–4.28 s)
    for r in &rows {
        assert!(r[12] >= r[4] && r[13] > 0.0, "{r:?}");
    }
    let box_peak = rows
        .iter()
        .fold(&rows[0], |a, r| if r[12] > a[12] { r } else { a });
    assert!(
        box_peak[0] > 3.84 && box_peak[0] < 4.28,
        "box peak at {box_peak:?}"
    );
    assert!(
        report.contains("## Over an uncertain structure")
            && report.contains("the rates to avoid at this pose are bands, not values: 7.0–7.8 strokes per minute (harmonic 2; nominal structure 7.4); 14.0–15.6 strokes per minute"),
        "{report}"
    );
    // structure.csv: what it rests on, then every quantity's two sides
    let structure = std::fs::read_to_string(out.join("structure.csv")).unwrap();
    let lines: Vec<&str> = structure.lines().collect();
    assert!(
        lines[0].starts_with("# The bound over the structure box")
            && lines[0].ends_with("not a proof")
    );
    assert_eq!(lines.len(), 2 + 2 * 20, "{structure}");
    let tip_rest_upper: Vec<&str> = lines
        .iter()
        .find(|l| l.starts_with("tip,from_rest,m,upper,"))
        .unwrap()
        .split(',')
        .collect();
    // the tip's worst from rest: the soft, lightly damped end of the box
    assert_eq!(
        (tip_rest_upper[5], tip_rest_upper[12]),
        ("0.9", "0.5"),
        "{structure}"
    );
}

#[test]
fn the_paper_literal_set_reproduces_the_first_version_and_fails_validity() {
    // the first version's reading (Table 4 in N.m/rad, diagonal inertia, empty line, no
    // gravity stiffness, elbow thrust): its bounds of the first version, to the digit the
    // first version printed, and the validity check fails (hundreds of degrees)
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let o = boomsim(&[
        "study",
        "--param-set",
        "paper-literal",
        "--samples",
        "4",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    // over the structure box it is outside the linear range too
    assert!(
        stderr.contains("study check failed (linear validity, structure box)"),
        "{stderr}"
    );
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("tip vertical displacement bounded in [-1305.4446, 243.1763] m"),
        "{stdout}"
    );
    assert!(stdout.contains("validity FAIL"), "{stdout}");
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("| 3 | [-1782.1647, 321.3702] | 843.4977 |"),
        "{report}"
    );
    assert!(report.contains("| boom | `k[2]` | 15735.5 | parameter set paper-literal"));
    // with the gravity stiffness on, the boom cannot hold the pose
    let o = boomsim(&[
        "study",
        "--param-set",
        "paper-literal",
        "--param",
        "boom.gravity_stiffness=true",
        "--samples",
        "2",
        "--out",
        dir.path().join("t").to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && stderr.contains("the boom cannot hold the pose pose[2..7]"),
        "{stderr}"
    );
}

#[test]
fn parameter_intervals_add_a_union_envelope() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    succeeds(&[
        "study",
        "--samples",
        "2",
        "--stop-time",
        "1",
        "--param-interval",
        "boom.k=0.9..1.1",
        "--lhs",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("4 points in steady pumping at the default pose (the periodic steady state, as `boomsim envelope --param-interval` computes and shards them): the 2 vertices of the box and 2 Latin-hypercube points; 4 computed"),
        "{report}"
    );
    assert!(report.contains("is an estimate of the bound over the box, not a guarantee"));
}

#[test]
fn bad_input_is_refused_with_a_message() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let o = out.to_str().unwrap();
    fails(
        &["study", "--samples", "0", "--out", o],
        "--samples 0: choose between 1 and 100000",
    );
    fails(
        &["study", "--samples", "1000000", "--out", o],
        "--samples 1000000: choose between 1 and 100000",
    );
    fails(
        &[
            "study",
            "--samples",
            "2",
            "--param-interval",
            "boom.stiffness=0.9..1.1",
            "--out",
            o,
        ],
        "boom.stiffness: no such parameter",
    );
    fails(
        &[
            "study",
            "--samples",
            "2",
            "--param-interval",
            "boom.k=1.1..0.9",
            "--out",
            o,
        ],
        "lower 1.1 exceeds upper 0.9",
    );
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("precious.txt"), "x").unwrap();
    fails(
        &["study", "--samples", "2", "--out", o],
        "exists and is not a previous study (use --force to replace it)",
    );
    assert!(out.join("precious.txt").exists());
    let boom = root().join("target/fmu/Boom.fmu");
    fails(
        &[
            "study",
            boom.to_str().unwrap(),
            "--samples",
            "2",
            "--out",
            dir.path().join("t").to_str().unwrap(),
        ],
        "the system has no component \"boom\"",
    );
    let fresh = dir.path().join("v");
    let o = fresh.to_str().unwrap();
    fails(
        &["study", "--samples", "2", "--param-set", "no-such-set", "--out", o],
        "--param-set no-such-set: neither a .ssv file nor a parameter set of the system (it ships: paper-literal)",
    );
    fails(
        &[
            "study",
            "--samples",
            "2",
            "--sweep",
            "pf.stroke_period=2..6",
            "--out",
            o,
        ],
        "--sweep \"pf.stroke_period=2..6\": no ':N'",
    );
    fails(
        &[
            "study",
            "--samples",
            "2",
            "--param",
            "boom.validity_limit=0",
            "--out",
            o,
        ],
        "validity_limit = 0 deg must be positive",
    );
    let toml = dir.path().join("study.toml");
    std::fs::write(&toml, "samples = 3\nstop_tme = 2\n").unwrap();
    fails(
        &[
            "study",
            "--config",
            toml.to_str().unwrap(),
            "--out",
            dir.path().join("u").to_str().unwrap(),
        ],
        "unknown field `stop_tme`",
    );
    assert!(!dir.path().join("t").exists() && !dir.path().join("u").exists());
}

#[test]
fn a_previous_study_is_replaced_and_a_toml_fixes_the_case() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let toml = dir.path().join("study.toml");
    std::fs::write(
        &toml,
        "samples = 3\nstop_time = 1.0\nseed = 7\nparams = [\"pf.corr_time=1.5\", \"boom.corr_time=1.5\"]\n",
    )
    .unwrap();
    for _ in 0..2 {
        succeeds(&[
            "study",
            "--config",
            toml.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("Samples 3, seed 7, stop time 1 s"),
        "{report}"
    );
    assert!(report.contains("| pf | `corr_time` | 1.5 | command line / study.toml"));
    // one side only would make the bounds and the samples describe different processes
    std::fs::write(
        &toml,
        "samples = 3\nstop_time = 1.0\nparams = [\"pf.corr_time=0.3\"]\n",
    )
    .unwrap();
    let o = boomsim(&[
        "study",
        "--config",
        toml.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("boom.corr_time = 2.0 but pf.corr_time = 0.3"),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn an_interrupted_study_leaves_no_directory() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let mut child = Command::new(env!("CARGO_BIN_EXE_boomsim"))
        .current_dir(root())
        .args([
            "study",
            "--samples",
            "5000",
            "--stop-time",
            "30",
            "--jobs",
            "1",
            "--out",
            out.to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    // SIGINT, as Ctrl-C sends it
    unsafe { libc_kill(child.id() as i32, 2) };
    let status = child.wait().unwrap();
    assert!(!status.success());
    assert!(!out.exists(), "no partial result directory");
    let leftovers: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

extern "C" {
    #[link_name = "kill"]
    fn libc_kill(pid: i32, sig: i32) -> i32;
}
