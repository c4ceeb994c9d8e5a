//! `boomsim envelope`: the library path equals a co-simulation of the FMUs, shards merge to
//! the one-process results byte for byte, sweeps and parameter boxes, bad input.

use clap::Parser;
use cosim::fmu_cache::FmuCache;
use cosim::master::{Algorithm, RunOptions};
use cosim::settings::Setting;
use cosim::system::open_system;
use orchestrator::envelope::evaluate::{march, prepare};
use orchestrator::envelope::{build, RunArgs};
use orchestrator::study::{column, run_once};
mod common;
use common::{boomsim_env, fails, ssp, succeeds};
use std::path::Path;

/// The run arguments as the command line would give them.
#[derive(Parser)]
struct Cli {
    #[command(flatten)]
    run: RunArgs,
}

#[test]
fn the_library_path_equals_a_cosimulation_of_the_fmus() {
    // a handful of poses of a hypercube and the default pose: the envelope's library run
    // (the PipelineForce load at the pose, the Boom's run with held inputs) against the two
    // FMUs co-simulated with the PipelineForce's section angles held at the pose
    let ssp = ssp();
    let cli = Cli::parse_from([
        "envelope",
        ssp.to_str().unwrap(),
        "--poses",
        "40",
        "--out",
        "/nonexistent",
    ]);
    let run = build(&cli.run).unwrap();
    let opened = open_system(&ssp).unwrap();
    let mut spec = opened.spec.clone();
    spec.connections
        .retain(|c| !(c.to.0 == "pf" && c.to.1.starts_with("section_angle")));
    let mut cache = FmuCache::default();
    cache.preload(&spec).unwrap();
    let mut names = vec![];
    for q in ["tip", "theta[3]", "theta[7]"] {
        for k in ["lower", "mid", "upper"] {
            names.push(column(q, k));
        }
    }
    let mut checked = 0;
    for i in [3, 11, 17, 29] {
        let (point, _) = run.point(i);
        let prepared = prepare(run.case(), &point).unwrap();
        let chain = boom_model::kinematics::Chain::new(&prepared.boom.length, &prepared.boom.pose);
        let mut overrides = vec![
            Setting::new("boom", "bounds_enabled", "true"),
            Setting::new("pf", "sample_enabled", "false"),
        ];
        for (d, q) in point.pose.iter().enumerate() {
            overrides.push(Setting::new(
                "boom",
                format!("pose[{}]", d + 2),
                format!("{q:?}"),
            ));
            overrides.push(Setting::new(
                "pf",
                format!("section_angle[{}]", d + 2),
                format!("{:?}", chain.elevation()[d].to_degrees()),
            ));
        }
        overrides.push(Setting::new("pf", "section_angle[1]", "90.0"));
        let step = prepared.stroke.step;
        let horizon = 5.0;
        let cosim = run_once(
            &spec,
            &cache,
            &overrides,
            &RunOptions {
                start: 0.0,
                stop: horizon,
                step,
                algorithm: Algorithm::Jacobi,
            },
            &names,
        )
        .unwrap();
        let lib = march(&prepared, horizon).unwrap();
        assert_eq!(cosim.rows.len(), lib.len(), "pose {i}");
        let scale = lib.iter().map(|o| o.tip_upper.abs()).fold(0.0, f64::max);
        assert!(scale > 1e-3, "pose {i} should move");
        for (row, o) in cosim.rows.iter().zip(&lib) {
            let want = [
                o.tip_lower,
                o.tip_mid,
                o.tip_upper,
                o.theta_lower[2],
                o.theta_mid[2],
                o.theta_upper[2],
                o.theta_lower[6],
                o.theta_mid[6],
                o.theta_upper[6],
            ];
            for (c, (got, w)) in row.iter().zip(want).enumerate() {
                let tol = 1e-9 * if c < 3 { scale } else { 1.0 };
                assert!(
                    (got - w).abs() <= tol,
                    "pose {i}, {}: {got} vs {w}",
                    names[c]
                );
            }
        }
        checked += 1;
    }
    assert_eq!(checked, 4);
}

#[test]
fn shards_merge_to_the_results_of_one_process_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let (one, parts, merged) = (
        dir.path().join("one"),
        dir.path().join("parts"),
        dir.path().join("merged"),
    );
    let base = ["envelope", "--poses", "120", "--seed", "3", "--worst", "5"];
    succeeds(&[&base[..], &["--out", one.to_str().unwrap()]].concat());
    for k in 0..3 {
        let shard = format!("{k}/3");
        succeeds(
            &[
                &base[..],
                &["--shard", &shard, "--out", parts.to_str().unwrap()],
            ]
            .concat(),
        );
    }
    succeeds(&[
        "envelope",
        "merge",
        parts.to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    for f in [
        "envelope.csv",
        "worst.md",
        "reach_diagram.svg",
        "reach_diagram.png",
    ] {
        assert_eq!(
            std::fs::read(one.join(f)).unwrap(),
            std::fs::read(merged.join(f)).unwrap(),
            "{f} differs"
        );
    }
    // the reach diagram prints legibly, no label cut at its edges, and sits in report.html
    let svg = std::fs::read_to_string(one.join("reach_diagram.svg")).unwrap();
    let problems = orchestrator::plot::layout_problems(&svg).unwrap();
    assert!(problems.is_empty(), "{problems:#?}");
    // no text of the plot runs into the colour scale to its right
    let (_, texts) = orchestrator::png::text_boxes(&svg).unwrap();
    assert!(texts.iter().any(|t| t.text.contains("default pose: ±")));
    let edge = orchestrator::plot::REACH_PLOT_WIDTH as f32;
    for t in texts.iter().filter(|t| t.extent[0] < edge) {
        assert!(t.extent[2] <= edge, "{:?} at {:?}", t.text, t.extent);
    }
    let html = std::fs::read_to_string(merged.join("report.html")).unwrap();
    assert_eq!(html.matches("<figure id=\"reach_diagram\">").count(), 1);
    assert!(html.contains(svg.trim_end()));
    let csv = std::fs::read_to_string(one.join("envelope.csv")).unwrap();
    assert_eq!(csv.lines().count(), 121);
    let report = std::fs::read_to_string(merged.join("report.md")).unwrap();
    assert!(report.contains("| 120 |"), "{report}");
    // the environment gives the shard as a scheduler would
    let env_parts = dir.path().join("env-parts");
    for id in 10..12 {
        let id = id.to_string();
        let o = boomsim_env(
            &[&base[..], &["--out", env_parts.to_str().unwrap()]].concat(),
            &[
                ("SLURM_ARRAY_TASK_ID", &id),
                ("SLURM_ARRAY_TASK_MIN", "10"),
                ("SLURM_ARRAY_TASK_COUNT", "2"),
            ],
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let merged2 = dir.path().join("merged2");
    succeeds(&[
        "envelope",
        "merge",
        env_parts.to_str().unwrap(),
        "--out",
        merged2.to_str().unwrap(),
    ]);
    assert_eq!(
        std::fs::read(one.join("envelope.csv")).unwrap(),
        std::fs::read(merged2.join("envelope.csv")).unwrap()
    );
}

#[test]
fn sweeps_and_parameter_boxes_are_points_too() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    succeeds(&[
        "envelope",
        "--sweep",
        "pf.stroke_period=2..6:9",
        "--out",
        out.to_str().unwrap(),
    ]);
    let csv = std::fs::read_to_string(out.join("envelope.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(header[2], "pf.stroke_period");
    let mid = header
        .iter()
        .position(|h| *h == "tip_mid_amplitude_m")
        .unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 9);
    // in steady pumping the midpoint resonates where the stroke meets the first mode (4.04 s)
    let peak = rows
        .iter()
        .max_by(|a, b| {
            a[mid]
                .parse::<f64>()
                .unwrap()
                .total_cmp(&b[mid].parse::<f64>().unwrap())
        })
        .unwrap();
    assert_eq!(peak[2], "4.0", "{peak:?}");
    for f in ["sweep.svg", "sweep.png", "worst.md", "report.md"] {
        assert!(out.join(f).exists(), "{f}");
    }
    let out = dir.path().join("b");
    succeeds(&[
        "envelope",
        "--param-interval",
        "boom.k=0.9..1.1",
        "--param-interval",
        "pf.density_upper=1..1.02",
        "--lhs",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    let csv = std::fs::read_to_string(out.join("envelope.csv")).unwrap();
    assert!(
        csv.starts_with("index,status,boom.k_factor,pf.density_upper_factor,q2_deg"),
        "{csv}"
    );
    assert_eq!(csv.lines().count(), 1 + 4 + 2);
    // a stiffer boom swings less: the vertex with k × 1.1 below the one with k × 0.9
    let tip = |factor: &str| -> f64 {
        let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
        let c = header
            .iter()
            .position(|h| *h == "tip_half_width_m")
            .unwrap();
        csv.lines()
            .skip(1)
            .map(|l| l.split(',').collect::<Vec<_>>())
            .find(|r| r[2] == factor && r[3] == "1.0")
            .map(|r| r[c].parse().unwrap())
            .unwrap()
    };
    assert!(tip("1.1") < tip("0.9"));
}

#[test]
fn bad_input_is_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("e");
    let o = out.to_str().unwrap();
    fails(
        &["envelope", "--poses", "0", "--out", o],
        "--poses 0: choose between 1 and 100000000",
    );
    fails(
        &["envelope", "--poses", "1000000000", "--out", o],
        "--poses 1000000000: choose between 1 and",
    );
    fails(
        &["envelope", "--ranges", "3=-200..0", "--out", o],
        "outside joint 3's range [-90, 30]",
    );
    fails(
        &["envelope", "--ranges", "2=60..40", "--out", o],
        "the range is empty",
    );
    fails(&["envelope", "--grid", "0", "--out", o], "--grid 0");
    fails(
        &[
            "envelope",
            "--param-interval",
            "boom.gravity_stiffness=0.9..1.1",
            "--out",
            o,
        ],
        "--param-interval boom.gravity_stiffness: gravity_stiffness = \"true\" is not a real number to scale",
    );
    fails(
        &["envelope", "--shard", "3/3", "--out", o],
        "--shard \"3/3\": shard 3 >= N = 3",
    );
    fails(
        &["envelope", "--poses", "5", "--grid", "2", "--out", o],
        "choose one of --poses, --grid",
    );
    let poses = dir.path().join("p.csv");
    std::fs::write(
        &poses,
        "q2,q3,q4,q5,q6,q7\n50,-30,-30,-10,-25,-35\n50,-30,-30,x,-25,-35\n",
    )
    .unwrap();
    fails(
        &[
            "envelope",
            "--pose-file",
            poses.to_str().unwrap(),
            "--out",
            o,
        ],
        "p.csv: line 3: q5 = \"x\" is not a number",
    );
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("precious.txt"), "x").unwrap();
    fails(
        &["envelope", "--poses", "3", "--out", o],
        "exists and is not a previous envelope",
    );
    fails(
        &["envelope", "--poses", "3", "--shard", "0/2", "--out", o],
        "is not a directory of envelope parts",
    );
    // merging: a missing shard, a repeated one, parts of two runs
    let parts = dir.path().join("parts");
    for (k, seed) in [(0, "1"), (1, "1")] {
        let s = format!("{k}/3");
        succeeds(&[
            "envelope",
            "--poses",
            "9",
            "--seed",
            seed,
            "--shard",
            &s,
            "--out",
            parts.to_str().unwrap(),
        ]);
    }
    let m = dir.path().join("m").to_str().unwrap().to_string();
    fails(
        &["envelope", "merge", parts.to_str().unwrap(), "--out", &m],
        "3 of 9 indices are missing (a shard did not finish?): 2, 5, 8",
    );
    std::fs::copy(
        parts.join("part-00000-of-00003.csv"),
        parts.join("part-again.csv"),
    )
    .unwrap();
    fails(
        &["envelope", "merge", parts.to_str().unwrap(), "--out", &m],
        "a shard was merged twice",
    );
    std::fs::remove_file(parts.join("part-again.csv")).unwrap();
    let other = dir.path().join("other");
    succeeds(&[
        "envelope",
        "--poses",
        "9",
        "--seed",
        "2",
        "--shard",
        "2/3",
        "--out",
        other.to_str().unwrap(),
    ]);
    fails(
        &[
            "envelope",
            "merge",
            parts.to_str().unwrap(),
            other.to_str().unwrap(),
            "--out",
            &m,
        ],
        "belongs to another run",
    );
    assert!(!Path::new(&m).exists());
}

#[test]
fn a_default_pose_below_the_ground_is_reported_as_such() {
    // a 9 m tip section takes the default pose's tip below the ground plane
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("e");
    succeeds(&[
        "envelope",
        "--poses",
        "20",
        "--param",
        "boom.l[7]=9",
        "--out",
        out.to_str().unwrap(),
    ]);
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("height; not computed: below ground."),
        "{report}"
    );
    assert!(!report.contains("NaN"), "{report}");
}

#[test]
fn the_physical_only_half_width_is_the_run_without_the_allowance() {
    // every row's physical-only columns equal the same point computed with radius_floor = 0
    let ssp = ssp();
    let args = |extra: &[&str]| {
        let mut a = vec![
            "envelope",
            ssp.to_str().unwrap(),
            "--sweep",
            "pf.stroke_period=2..4.5:4",
        ];
        a.extend_from_slice(extra);
        a.extend(["--out", "/nonexistent"]);
        build(&Cli::parse_from(a).run).unwrap()
    };
    let (with, without) = (args(&[]), args(&["--param", "pf.radius_floor=0"]));
    let parse = |run: &orchestrator::envelope::Run| {
        orchestrator::envelope::results::parse(&run.compute((0..4).collect(), 2).unwrap()).unwrap()
    };
    let (a, b) = (parse(&with), parse(&without));
    for (p, q) in a.iter().zip(&b) {
        assert_eq!(
            p.get("physical_tip_half_width_m"),
            q.get("tip_half_width_m")
        );
        assert_eq!(p.get("physical_tip_bound_m"), q.get("tip_bound_m"));
        assert_eq!(
            q.get("physical_tip_half_width_m"),
            q.get("tip_half_width_m")
        );
        assert!(p.get("physical_tip_half_width_m") < p.get("tip_half_width_m"));
        assert!(p.get("physical_tip_half_width_m") > 0.0);
    }
}

/// `--per-stroke NAMES`: every row carries the tip's per-stroke steady bound (the library's
/// `steady_tip` at that point), and without the option the two cells are empty; shards and
/// merge keep it; names that would not separate are refused.
#[test]
fn the_per_stroke_columns_are_filled_on_request() {
    let dir = tempfile::tempdir().unwrap();
    let (with, without) = (dir.path().join("with"), dir.path().join("without"));
    let base = ["envelope", "--poses", "3", "--seed", "5", "--jobs", "1"];
    succeeds(
        &[
            &base[..],
            &[
                "--per-stroke",
                "changeover_time,flow_stall",
                "--out",
                with.to_str().unwrap(),
            ],
        ]
        .concat(),
    );
    succeeds(&[&base[..], &["--out", without.to_str().unwrap()]].concat());
    let cells = |dir: &Path| -> Vec<(String, String, String)> {
        let csv = std::fs::read_to_string(dir.join("envelope.csv")).unwrap();
        let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
        let at = |name: &str| header.iter().position(|h| *h == name).unwrap();
        let (status, lo, hi) = (
            at("status"),
            at("per_stroke_tip_lower_m"),
            at("per_stroke_tip_upper_m"),
        );
        csv.lines()
            .skip(1)
            .map(|l| {
                let c: Vec<&str> = l.split(',').collect();
                (c[status].to_string(), c[lo].to_string(), c[hi].to_string())
            })
            .collect()
    };
    let (a, b) = (cells(&with), cells(&without));
    assert_eq!(a.len(), 3);
    for ((status, lo, hi), (_, lo0, hi0)) in a.iter().zip(&b) {
        assert!(lo0.is_empty() && hi0.is_empty());
        if status == "ok" {
            let (lo, hi): (f64, f64) = (lo.parse().unwrap(), hi.parse().unwrap());
            assert!(lo < 0.0 && hi > 0.0 && hi < 5.0, "{lo} {hi}");
        }
    }
    // the default pose's value is the library's
    let mut cli = Cli::parse_from([
        "envelope",
        ssp().to_str().unwrap(),
        "--sweep",
        "pf.stroke_period=2.2..3.2:2",
        "--per-stroke",
        "changeover_time,flow_stall",
        "--out",
        "/nonexistent",
    ]);
    cli.run.jobs = Some(1);
    let run = build(&cli.run).unwrap();
    let rows = run.compute(vec![0], 1).unwrap();
    let parsed = orchestrator::envelope::results::parse(&rows).unwrap();
    let prepared = prepare(run.case(), &run.point(0).0).unwrap();
    let setup = orchestrator::per_stroke::Setup::new(
        prepared.boom,
        prepared.pf,
        orchestrator::per_stroke::Varying { density: false },
    )
    .unwrap();
    let tip = orchestrator::per_stroke::steady_tip(&setup, 0.01).unwrap();
    assert_eq!(parsed[0].get("per_stroke_tip_upper_m"), tip[1]);
    assert_eq!(parsed[0].get("per_stroke_tip_lower_m"), tip[0]);
    fails(
        &[
            &base[..],
            &["--per-stroke", "flow", "--out", with.to_str().unwrap()],
        ]
        .concat(),
        "--per-stroke flow",
    );
}
