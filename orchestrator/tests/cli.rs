//! `boomsim` end to end, and every bad input of the issue with its message.
//! Needs the packed FMUs (`scripts/package.sh`, which `scripts/test.sh` runs first).

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn fmu(name: &str) -> PathBuf {
    let p = root().join("target/fmu").join(format!("{name}.fmu"));
    assert!(
        p.exists(),
        "{} is missing: run scripts/package.sh first",
        p.display()
    );
    p
}

fn ssp() -> PathBuf {
    let p = root().join("target/systems/boom-pumping.ssp");
    assert!(
        p.exists(),
        "{} is missing: run scripts/package.sh first",
        p.display()
    );
    p
}

fn boomsim(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_boomsim"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn fails_with(args: &[&str], want: &str) {
    let (ok, _, err) = boomsim(args);
    assert!(!ok, "expected failure for {args:?}");
    assert!(
        err.contains(want),
        "stderr of {args:?} lacks {want:?}:\n{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "one line on stderr: {err}");
    assert!(!err.contains("panicked"), "{err}");
}

/// A copy of `src` with entries replaced (Some) or removed (None).
fn rewrite_zip(src: &Path, dst: &Path, changes: &[(&str, Option<Vec<u8>>)]) {
    let mut input = zip::ZipArchive::new(std::fs::File::open(src).unwrap()).unwrap();
    let mut out = zip::ZipWriter::new(std::fs::File::create(dst).unwrap());
    let opts = zip::write::SimpleFileOptions::default();
    for i in 0..input.len() {
        let mut e = input.by_index(i).unwrap();
        let name = e.name().to_string();
        let mut bytes = Vec::new();
        e.read_to_end(&mut bytes).unwrap();
        match changes.iter().find(|(n, _)| *n == name) {
            Some((_, None)) => continue,
            Some((_, Some(new))) => bytes = new.clone(),
            None => {}
        }
        out.start_file(name, opts).unwrap();
        out.write_all(&bytes).unwrap();
    }
    for (n, c) in changes {
        if let Some(c) = c {
            if input.by_name(n).is_err() {
                out.start_file(*n, opts).unwrap();
                out.write_all(c).unwrap();
            }
        }
    }
    out.finish().unwrap();
}

fn boom_md() -> String {
    std::fs::read_to_string(root().join("modelDescription/Boom.xml")).unwrap()
}

#[test]
fn the_shipped_system_runs_end_to_end_with_both_algorithms() {
    let dir = tempfile::tempdir().unwrap();
    for alg in ["jacobi", "gauss-seidel"] {
        let out = dir.path().join(format!("{alg}.csv"));
        let (ok, _, err) = boomsim(&[
            "run",
            ssp().to_str().unwrap(),
            "--stop-time",
            "2",
            "--step",
            "0.01",
            "--algorithm",
            alg,
            "--output",
            "boom.theta_mid[3],boom.theta_upper[3],pf.F_mid[4],pf.sample_norm",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(ok, "{err}");
        let text = std::fs::read_to_string(&out).unwrap();
        let mut lines = text.lines();
        assert_eq!(
            lines.next().unwrap(),
            "time,boom.theta_mid[3],boom.theta_upper[3],pf.F_mid[4],pf.sample_norm"
        );
        let rows: Vec<Vec<f64>> = lines
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows.len(), 201);
        assert!((rows[200][0] - 2.0).abs() < 1e-12);
        // the force reached the boom: it moved, and the bound is above the midpoint
        assert!(rows[200][1].abs() > 0.0 && rows[200][2] > rows[200][1]);
        assert!(rows.iter().all(|r| r[4] <= 1.0 + 1e-9));
    }
}

#[test]
fn info_and_check_describe_our_fmus() {
    let (ok, out, _) = boomsim(&["info", fmu("Boom").to_str().unwrap()]);
    assert!(ok);
    assert!(out.contains("canGetAndSetFMUstate=true"));
    assert!(
        out.lines()
            .any(|l| l.starts_with("F_mid[3]") && l.contains("input") && l.contains(" N ")),
        "{out}"
    );
    let (ok, out, err) = boomsim(&["check", fmu("PipelineForce").to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(out.contains(": ok"));
}

#[test]
fn bad_archives_and_libraries() {
    let dir = tempfile::tempdir().unwrap();
    let p = |n: &str| dir.path().join(n);
    let out = p("o.csv");
    let o = out.to_str().unwrap();
    fails_with(
        &[
            "run",
            "/nonexistent/x.fmu",
            "--step",
            "0.1",
            "--stop-time",
            "1",
            "--out",
            o,
        ],
        "/nonexistent/x.fmu: no such file",
    );
    std::fs::write(p("notzip.fmu"), b"hello").unwrap();
    fails_with(
        &[
            "run",
            p("notzip.fmu").to_str().unwrap(),
            "--step",
            "0.1",
            "--stop-time",
            "1",
            "--out",
            o,
        ],
        "not a zip archive",
    );
    rewrite_zip(
        &fmu("Boom"),
        &p("nomd.fmu"),
        &[("modelDescription.xml", None)],
    );
    fails_with(
        &[
            "run",
            p("nomd.fmu").to_str().unwrap(),
            "--step",
            "0.1",
            "--stop-time",
            "1",
            "--out",
            o,
        ],
        "has no modelDescription.xml",
    );
    rewrite_zip(
        &fmu("Boom"),
        &p("nobin.fmu"),
        &[("binaries/linux64/Boom.so", None)],
    );
    fails_with(
        &[
            "run",
            p("nobin.fmu").to_str().unwrap(),
            "--step",
            "0.1",
            "--stop-time",
            "1",
            "--out",
            o,
        ],
        "no binary for this platform (binaries/linux64/Boom.so)",
    );
    // a real shared library without the FMI functions
    let md = boom_md().replace(r#"modelIdentifier="Boom""#, r#"modelIdentifier="Other""#);
    rewrite_zip(
        &fmu("Boom"),
        &p("nosym.fmu"),
        &[
            ("modelDescription.xml", Some(md.into_bytes())),
            ("binaries/linux64/Boom.so", None),
            ("binaries/linux64/Other.so", Some(libm())),
        ],
    );
    fails_with(
        &[
            "run",
            p("nosym.fmu").to_str().unwrap(),
            "--step",
            "0.1",
            "--stop-time",
            "1",
            "--out",
            o,
        ],
        "missing required symbol(s): fmi2GetTypesPlatform",
    );
    let broken = boom_md().replacen("<ModelVariables>", "<ModelVariables>\n<Broken", 1);
    rewrite_zip(
        &fmu("Boom"),
        &p("badxml.fmu"),
        &[("modelDescription.xml", Some(broken.into_bytes()))],
    );
    fails_with(
        &[
            "run",
            p("badxml.fmu").to_str().unwrap(),
            "--step",
            "0.1",
            "--stop-time",
            "1",
            "--out",
            o,
        ],
        "malformed XML: line ",
    );
    // the binary refuses a guid from another build: fmi2Instantiate returns NULL
    let md = boom_md().replace(
        "{6b1f4a52-3c7e-4d0a-9b8e-5a2f0c1d7e31}",
        "{00000000-0000-0000-0000-000000000000}",
    );
    rewrite_zip(
        &fmu("Boom"),
        &p("guid.fmu"),
        &[("modelDescription.xml", Some(md.into_bytes()))],
    );
    fails_with(
        &[
            "run",
            p("guid.fmu").to_str().unwrap(),
            "--step",
            "0.1",
            "--stop-time",
            "1",
            "--out",
            o,
        ],
        "fmi2Instantiate returned NULL at t = 0 s: fmi2Instantiate: fmuGUID",
    );
    let evil = dir.path().join("evil.fmu");
    rewrite_zip(
        &fmu("Boom"),
        &evil,
        &[("../escape.txt", Some(b"x".to_vec()))],
    );
    fails_with(
        &[
            "run",
            evil.to_str().unwrap(),
            "--step",
            "0.1",
            "--stop-time",
            "1",
            "--out",
            o,
        ],
        "refusing unsafe entry name \"../escape.txt\"",
    );
    assert!(!out.exists(), "nothing written on failure");
}

fn libm() -> Vec<u8> {
    for p in [
        "/lib/x86_64-linux-gnu/libm.so.6",
        "/usr/lib/x86_64-linux-gnu/libm.so.6",
        "/lib64/libm.so.6",
    ] {
        if let Ok(b) = std::fs::read(p) {
            return b;
        }
    }
    panic!("no libm to stand in for a library without FMI symbols");
}

fn ssd_with(dir: &Path, name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let src =
        std::fs::read_to_string(root().join("systems/boom-pumping/SystemStructure.ssd")).unwrap();
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    std::fs::copy(
        root().join("systems/boom-pumping/resources/process.ssv"),
        dir.join("resources/process.ssv"),
    )
    .unwrap();
    std::fs::copy(fmu("Boom"), dir.join("resources/Boom.fmu")).unwrap();
    std::fs::copy(
        fmu("PipelineForce"),
        dir.join("resources/PipelineForce.fmu"),
    )
    .unwrap();
    let p = dir.join(format!("{name}.ssd"));
    std::fs::write(&p, edit(src)).unwrap();
    p
}

#[test]
fn bad_systems_and_commands() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o.csv");
    let o = out.to_str().unwrap();
    let run = |ssd: &Path, extra: &[&str], want: &str| {
        let mut args = vec![
            "run",
            ssd.to_str().unwrap(),
            "--step",
            "0.01",
            "--stop-time",
            "0.1",
            "--out",
            o,
        ];
        args.extend_from_slice(extra);
        fails_with(&args, want);
    };
    let good = ssd_with(dir.path(), "s1", |s| s);
    let (ok, _, err) = boomsim(&[
        "run",
        good.to_str().unwrap(),
        "--step",
        "0.01",
        "--stop-time",
        "0.1",
        "--out",
        o,
    ]);
    assert!(ok, "a bare .ssd beside its FMUs runs: {err}");
    std::fs::remove_file(&out).unwrap();
    let s = ssd_with(dir.path(), "s2", |s| {
        s.replacen(
            r#"endElement="boom" endConnector="F_mid[2]""#,
            r#"endElement="crane" endConnector="F_mid[2]""#,
            1,
        )
    });
    run(&s, &[], "unknown component \"crane\"");
    let s = ssd_with(dir.path(), "s3", |s| {
        s.replacen(
            r#"endConnector="F_mid[2]""#,
            r#"endConnector="F_middle[2]""#,
            1,
        )
    });
    run(&s, &[], "component boom: no variable named \"F_middle[2]\"");
    let s = ssd_with(dir.path(), "s4", |s| {
        s.replacen(
            r#"startElement="pf" startConnector="F_mid[2]""#,
            r#"startElement="boom" startConnector="F_rad[2]""#,
            1,
        )
    });
    run(&s, &[], "boom.F_rad[2] -> boom.F_mid[2]: F_rad[2] has causality input and cannot drive a connection");
    let s = ssd_with(dir.path(), "s5", |s| {
        s.replacen(
            r#"startConnector="F_mid[2]""#,
            r#"startConnector="sample_seed""#,
            1,
        )
    });
    run(
        &s,
        &[],
        "types differ: sample_seed is Integer, F_mid[2] is Real",
    );
    run(
        &good,
        &["--param", "boom.theta_mid[3]=1"],
        "boom.theta_mid[3] is not settable (causality output",
    );
    run(
        &good,
        &["--param", "boom.m[3]=heavy"],
        "boom.m[3]: \"heavy\" is not a valid Real",
    );
    run(
        &good,
        &["--param", "crane.m[3]=1"],
        "unknown component \"crane\"",
    );
    fails_with(
        &[
            "run",
            good.to_str().unwrap(),
            "--step",
            "0",
            "--stop-time",
            "1",
            "--out",
            o,
        ],
        "--step 0: the communication step must be positive",
    );
    fails_with(
        &[
            "run",
            good.to_str().unwrap(),
            "--step",
            "0.1",
            "--stop-time",
            "-1",
            "--out",
            o,
        ],
        "--stop-time -1: the stop time must be after the start time 0",
    );
    // an FMU error mid-run names the component, the time and the FMU's message
    run(
        &good,
        &["--param", "boom.m[3]=-5"],
        "boom: fmi2GetReal returned fmi2Error at t = 0 s: fmi2Get*: m[3] = -5 kg must be positive",
    );
    let b = fmu("Boom");
    fails_with(
        &["run", b.to_str().unwrap(), "--step", "0.1", "--stop-time", "1", "--param", "Boom.dir_x[4]=0.5", "--out", o],
        "Boom: fmi2DoStep returned fmi2Error at t = 0 s: fmi2DoStep: dir_x[4] = 0.5, dir_z[4] = 1 is not a unit direction",
    );
    assert!(!out.exists(), "nothing written on failure");
}

#[test]
fn algebraic_loop_that_does_not_settle_is_reported() {
    // PipelineForce's outputs depend on section_angle (in the elbow model the force
    // magnitude too); feeding its own F_mid back into its section angle makes a loop through
    // a direct feed-through that keeps changing
    let dir = tempfile::tempdir().unwrap();
    let s = ssd_with(dir.path(), "s6", |s| {
        s.replacen(
            r#"<ssd:Connection startElement="boom" startConnector="section_angle[3]" endElement="pf" endConnector="section_angle[3]"/>"#,
            r#"<ssd:Connection startElement="pf" startConnector="F_mid[4]" endElement="pf" endConnector="section_angle[3]"/>"#,
            1,
        )
    });
    let o = dir.path().join("o.csv");
    let args = [
        "run",
        s.to_str().unwrap(),
        "--param",
        "pf.force_model=1",
        // the elbow thrust takes a known changeover
        "--param",
        "pf.changeover_time_lower=0.25",
        "--param",
        "pf.changeover_time_upper=0.25",
        "--param",
        "pf.flow_stall_lower=0.9",
        "--param",
        "pf.flow_stall_upper=0.9",
        "--step",
        "0.01",
        "--stop-time",
        "0.1",
        "--out",
        o.to_str().unwrap(),
    ];
    fails_with(
        &args,
        "an algebraic loop did not settle in 50 passes (still changing: ",
    );
    let (_, _, err) = boomsim(&args);
    assert!(err.contains("pf.F_mid[4] -> pf.section_angle[3]"), "{err}");
}

#[test]
fn a_run_outside_the_linear_range_prints_the_fmus_warning_once() {
    let dir = tempfile::tempdir().unwrap();
    let o = dir.path().join("o.csv");
    let (ok, _, err) = boomsim(&[
        "run",
        ssp().to_str().unwrap(),
        "--param-set",
        "paper-literal",
        "--stop-time",
        "2",
        "--output",
        "boom.valid,boom.theta_upper[6]",
        "--out",
        o.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert_eq!(
        err.matches("boomsim: warning: boom: the linear model is outside its range")
            .count(),
        1,
        "{err}"
    );
    let text = std::fs::read_to_string(&o).unwrap();
    let last = text.lines().last().unwrap();
    assert!(
        last.split(',').nth(1) == Some("0.0"),
        "valid is false at the end: {last}"
    );
}

// ---- FMUs that end early, broken binaries, a closed stdout ----

// The test FMU `stair` (cosim/tests/fixtures/stair: C, compiled here with the system's cc):
// modelName "Stair (ends at 9 s)", modelIdentifier "stair".
#[path = "../../cosim/tests/fixtures/stair/stair_fmu.rs"]
mod stair;
use stair::stair_fmu;

#[test]
fn an_fmu_that_asks_to_terminate_ends_the_run_with_its_results() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = stair_fmu(dir.path());
    let out = dir.path().join("stair.csv");
    let (ok, _, err) = boomsim(&["run", fmu.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(ok, "a terminating FMU is a normal end: {err}");
    assert!(
        err.contains("boomsim: note: stair asked to terminate in the step from t = 8.8 s")
            && err.contains("last successful time 9 s")
            && err.contains("results up to t = 8.8 s"),
        "{err}"
    );
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    // the instance is named after the modelIdentifier, not the model name
    assert_eq!(lines.next(), Some("time,stair.y"));
    let rows: Vec<(f64, f64)> = lines
        .map(|l| {
            let (t, y) = l.split_once(',').unwrap();
            (t.parse().unwrap(), y.parse().unwrap())
        })
        .collect();
    // 0, 0.4, ..., 8.8: every complete communication point, none of the discarded step
    assert_eq!(rows.len(), 23, "{text}");
    assert!(
        (rows[22].0 - 8.8).abs() < 1e-9 && rows[22].1 == 8.0,
        "{text}"
    );
    for (t, y) in &rows {
        assert_eq!(*y, (t + 1e-9).floor(), "{text}");
    }
}

#[test]
fn a_discard_without_termination_is_an_error_naming_fmu_and_time() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = stair_fmu(dir.path());
    let out = dir.path().join("stair.csv");
    fails_with(
        &[
            "run",
            fmu.to_str().unwrap(),
            "--param",
            "stair.terminate=false",
            "--out",
            out.to_str().unwrap(),
        ],
        "stair: fmi2DoStep returned fmi2Discard at t = 8.8 s without asking to terminate (fmi2Terminated false): the fixed-step master cannot retry the step with a smaller one",
    );
    assert!(!out.exists(), "a failed run leaves no result file");
}

#[test]
fn a_truncated_library_is_refused_before_loading() {
    let dir = tempfile::tempdir().unwrap();
    let lib = {
        let mut z = zip::ZipArchive::new(std::fs::File::open(fmu("Boom")).unwrap()).unwrap();
        let mut e = z.by_name("binaries/linux64/Boom.so").unwrap();
        let mut b = Vec::new();
        e.read_to_end(&mut b).unwrap();
        b
    };
    let o = dir.path().join("o.csv");
    for (name, cut) in [("half.fmu", lib.len() / 2), ("head.fmu", 4096)] {
        let p = dir.path().join(name);
        rewrite_zip(
            &fmu("Boom"),
            &p,
            &[("binaries/linux64/Boom.so", Some(lib[..cut].to_vec()))],
        );
        for cmd in ["run", "info", "check"] {
            let mut args = vec![cmd, p.to_str().unwrap()];
            if cmd == "run" {
                args.extend(["--stop-time", "1", "--out", o.to_str().unwrap()]);
            }
            fails_with(
                &args,
                "binaries/linux64/Boom.so is truncated or corrupt, not loaded: ",
            );
        }
    }
}

#[test]
fn a_closed_stdout_ends_every_printing_command_quietly() {
    use std::os::unix::process::ExitStatusExt;
    for cmd in ["info", "check"] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_boomsim"))
            .args([cmd, fmu("Boom").to_str().unwrap()])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // close the reading end before boomsim has opened the FMU (| head -0)
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.is_empty(), "{cmd}: quiet, yet stderr says: {err}");
        assert!(
            out.status.success() || out.status.signal() == Some(13),
            "{cmd}: ended by {:?}",
            out.status
        );
    }
}

/// Every help text says what is true now: the tool and its engine speak FMI 2.0 and 3.0,
/// and no line names FMI 2.0 alone.
#[test]
fn help_names_both_fmi_versions() {
    let (ok, top, _) = boomsim(&["--help"]);
    assert!(ok);
    assert!(top.contains("FMI 2.0 and 3.0"), "{top}");
    let commands = [
        &["run"][..],
        &["study"],
        &["dem"],
        &["dem", "slump"],
        &["dem", "pipe"],
        &["envelope"],
        &["envelope", "merge"],
        &["nonlinear"],
        &["report"],
        &["package"],
        &["info"],
        &["check"],
    ];
    for c in commands {
        let (ok, help, err) = boomsim(&[c, &["--help"]].concat());
        assert!(ok, "{c:?}: {err}");
        for line in help.lines().filter(|l| l.contains("FMI 2.0")) {
            assert!(line.contains("3.0"), "{c:?}: {line}");
        }
        // the commands that take FMUs or a system of them say which versions
        if ["run", "study", "info", "check"].contains(&c[0]) {
            let first = help.lines().next().unwrap_or("");
            assert!(
                first.contains("FMI 2.0") && first.contains("3.0"),
                "{c:?}: {first}"
            );
        }
    }
}
