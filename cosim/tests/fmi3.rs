//! FMI 3.0 import on the project's own FMI 3.0 test FMUs (Rust, `tests/fixtures/fmi3`,
//! compiled here with rustc): every variable type, fixed and structurally sized arrays,
//! terminateSimulation after a complete step, a discarded step, FMU state save and restore,
//! a logged error; a system mixing FMI 2.0 and 3.0, arrays connected whole and element by
//! element; and the bad inputs, each a clear error naming what is wrong.

use cosim::fmu_cache::FmuCache;
use cosim::master::{Algorithm, Simulation};
use cosim::series::Series;
use cosim::ssp::{ComponentSpec, ConnectionSpec, SystemSpec};
use cosim::system::open_system;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

#[path = "fixtures/fmi3/fmi3_fmus.rs"]
mod fmi3_fmus;
#[path = "fixtures/run_system.rs"]
mod run_system;
use run_system::run_system as run;

/// The FMUs built once for every test of this program (a folder kept until the end).
struct Built {
    _dir: tempfile::TempDir,
    everything: PathBuf,
    gain2: PathBuf,
    gain3: PathBuf,
    dir: PathBuf,
}

fn built() -> &'static Built {
    static B: OnceLock<Built> = OnceLock::new();
    B.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().to_path_buf();
        Built {
            everything: fmi3_fmus::everything_fmu(&p),
            gain2: fmi3_fmus::gain_fmu(&p, 2),
            gain3: fmi3_fmus::gain_fmu(&p, 3),
            dir: p,
            _dir: dir,
        }
    })
}

/// A system of `components` (name, FMU) and `connections` (a.x -> b.y).
fn system(components: &[(&str, &Path)], connections: &[(&str, &str)]) -> SystemSpec {
    let split = |s: &str| {
        let (c, v) = s.split_once('.').unwrap();
        (c.to_string(), v.to_string())
    };
    SystemSpec {
        name: "test".into(),
        components: components
            .iter()
            .map(|(n, p)| ComponentSpec {
                name: n.to_string(),
                source: p.to_path_buf(),
                parameters: vec![],
            })
            .collect(),
        connections: connections
            .iter()
            .map(|(a, b)| ConnectionSpec {
                from: split(a),
                to: split(b),
            })
            .collect(),
        start_time: None,
        stop_time: None,
        step: None,
        bound_sets: vec![],
    }
}

fn alone(fmu: &Path) -> SystemSpec {
    system(&[("e", fmu)], &[])
}

fn column(s: &Series, name: &str) -> Vec<f64> {
    let c = s.col(name).unwrap();
    s.rows.iter().map(|r| r[c]).collect()
}

#[cfg(unix)]
#[test]
fn every_type_crosses_the_boundary_with_its_own_values() {
    let b = built();
    let settings = [
        "e.u_f32=0.25",
        "e.u_f64=-1.5",
        "e.u_i8=-100",
        "e.u_u8=100",
        "e.u_i16=-30000",
        "e.u_u16=10000",
        "e.u_i32=-200000000",
        "e.u_u32=300000000",
        "e.u_i64=-200000000000000000",
        "e.u_u64=400000000000000000",
        "e.u_bool=true",
        "e.u_enum=3",
        "e.p_u8=201",
    ];
    let outs = [
        "e.y_f32", "e.y_f64", "e.y_i8", "e.y_u8", "e.y_i16", "e.y_u16", "e.y_i32", "e.y_u32",
        "e.y_i64", "e.y_u64", "e.y_bool", "e.y_enum",
    ];
    let (s, end) = run(&alone(&b.everything), &settings, &outs, 1.0, 0.1).unwrap();
    assert!(end.is_none());
    assert_eq!(s.times.len(), 11);
    let last = s.rows.last().unwrap();
    let t = *s.times.last().unwrap();
    let expected = [
        (1.5f32 + 0.25f32) as f64,
        2.25 - 1.5 + t,
        (-8i8).wrapping_add(-100) as f64,
        201u8.wrapping_add(100) as f64,
        (-1600i16).wrapping_add(-30000) as f64,
        60000u16.wrapping_add(10000) as f64,
        (-2000000000i32).wrapping_add(-200000000) as f64,
        4000000000u32.wrapping_add(300000000) as f64,
        (-9000000000000000000i64).wrapping_add(-200000000000000000) as f64,
        18000000000000000000u64.wrapping_add(400000000000000000) as f64,
        0.0, // true XOR true
        3.0,
    ];
    for ((name, got), want) in outs.iter().zip(last).zip(expected) {
        assert_eq!(*got, want, "{name}");
    }
}

#[cfg(unix)]
#[test]
fn strings_and_binaries_are_set_and_read() {
    let b = built();
    let spec = alone(&b.everything);
    let mut cache = FmuCache::default();
    let settings = [
        cosim::settings::parse_setting("e.u_str= world").unwrap(),
        cosim::settings::parse_setting("e.u_bin=ff00").unwrap(),
    ];
    let mut sim = Simulation::new(&spec, &mut cache, &settings).unwrap();
    sim.initialize(0.0, Some(1.0)).unwrap();
    let y_str = sim.components[0].port("y_str").unwrap();
    let y_bin = sim.components[0].port("y_bin").unwrap();
    assert_eq!(
        sim.get(0, &y_str).unwrap(),
        cosim::values::Values::String(vec!["hello world".into()])
    );
    assert_eq!(
        sim.get(0, &y_bin).unwrap(),
        cosim::values::Values::Binary(vec![vec![0x0a, 0x0b, 0x0c, 0xff, 0x00]])
    );
    sim.terminate().unwrap();
}

#[cfg(unix)]
#[test]
fn arrays_fixed_and_structural_have_a_column_per_element() {
    let b = built();
    let (s, _) = run(
        &alone(&b.everything),
        &["e.u_vec=1 2 3", "e.u_vec[3]=5", "e.n=6", "e.u_ivec[2]=-7"],
        &["e.y_vec", "e.y_mat", "e.y_dyn", "e.y_ivec", "e.y_vec[2]"],
        1.0,
        0.1,
    )
    .unwrap();
    let headers: Vec<&str> = s.headers.iter().map(String::as_str).collect();
    assert_eq!(
        &headers[..9],
        [
            "e.y_vec[1]",
            "e.y_vec[2]",
            "e.y_vec[3]",
            "e.y_mat[1,1]",
            "e.y_mat[1,2]",
            "e.y_mat[1,3]",
            "e.y_mat[2,1]",
            "e.y_mat[2,2]",
            "e.y_mat[2,3]"
        ]
    );
    // the structural parameter n = 6 sizes y_dyn
    assert!(headers.contains(&"e.y_dyn[6]") && !headers.contains(&"e.y_dyn[7]"));
    for (k, t) in s.times.iter().enumerate() {
        let row = &s.rows[k];
        let at = |h: &str| row[s.col(h).unwrap()];
        // y_vec integrates u_vec = (1, 2, 5) by explicit Euler: k h u
        let mut x = [0.0f64; 3];
        for _ in 0..k {
            for (xi, u) in x.iter_mut().zip([1.0, 2.0, 5.0]) {
                *xi += u * 0.1;
            }
        }
        assert_eq!(at("e.y_vec[3]"), x[2], "t = {t}");
        assert_eq!(at("e.y_vec[2]"), x[1]);
        // row-major: y_mat[i,j] = 10 i + j + t
        // (the FMU's clock is its own sum of steps: to rounding)
        let near = |a: f64, b: f64| assert!((a - b).abs() < 1e-12, "{a} {b} at t = {t}");
        near(at("e.y_mat[2,3]"), 23.0 + t);
        near(at("e.y_mat[1,2]"), 12.0 + t);
        near(at("e.y_dyn[6]"), 6.0 * t);
        // u_ivec = (5, -7) (an element of its start values set)
        assert_eq!((at("e.y_ivec[1]"), at("e.y_ivec[2]")), (10.0, -14.0));
    }
}

#[cfg(unix)]
#[test]
fn a_request_to_terminate_ends_the_run_after_or_before_its_step() {
    let b = built();
    // fmi3OK with terminateSimulation: the step to 0.6 s completed, the results include it
    let (s, end) = run(
        &alone(&b.everything),
        &["e.terminate_at=0.55"],
        &["e.y_vec[1]"],
        2.0,
        0.1,
    )
    .unwrap();
    let end = end.expect("asked to terminate");
    assert!(end.completed);
    assert!((end.time - 0.6).abs() < 1e-15);
    assert!((s.times.last().unwrap() - 0.6).abs() < 1e-15);
    assert_eq!(end.last_successful_time, Some(end.time));
    assert!(
        end.note().contains("at the end of the step to t = 0.6"),
        "{}",
        end.note()
    );
    // fmi3Discard: the standard leaves the out-arguments undefined (terminateSimulation
    // included) and asks to treat it as an error; a fixed-step master cannot retry
    let e = run(
        &alone(&b.everything),
        &["e.discard_at=0.55"],
        &["e.y_vec[1]"],
        2.0,
        0.1,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("e: fmi3DoStep returned fmi3Discard at t = 0.5 s"),
        "{e}"
    );
}

/// Steps 0..`before` (0.1 s each, `prepare(sim, k)` before step k), saves every FMU state,
/// records `after` steps, restores the states and records the same steps again: both
/// records (rows of `plan`).
fn around_a_restore(
    sim: &mut Simulation,
    plan: &cosim::recording::SamplePlan,
    before: usize,
    after: usize,
    algorithm: Algorithm,
    prepare: impl Fn(&mut Simulation, usize),
) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let steps = |sim: &mut Simulation, from: usize, n: usize| {
        let mut rows = vec![];
        for k in from..from + n {
            prepare(sim, k);
            assert!(sim.step(k as f64 * 0.1, 0.1, algorithm).unwrap().is_none());
            let mut row = vec![];
            sim.sample_with(plan, &mut row).unwrap();
            rows.push(row);
        }
        rows
    };
    steps(sim, 0, before);
    let saved = sim.save_states().unwrap();
    let first = steps(sim, before, after);
    sim.restore_states(&saved, before as f64 * 0.1).unwrap();
    let again = steps(sim, before, after);
    sim.free_states(saved).unwrap();
    (first, again)
}

#[cfg(unix)]
#[test]
fn a_saved_state_restored_repeats_the_run() {
    let b = built();
    let spec = alone(&b.everything);
    let mut cache = FmuCache::default();
    let settings = [cosim::settings::parse_setting("e.u_vec=1 2 3").unwrap()];
    let mut sim = Simulation::new(&spec, &mut cache, &settings).unwrap();
    let plan = sim.plan_for(&["e.y_vec".to_string()]).unwrap();
    sim.initialize(0.0, Some(2.0)).unwrap();
    let (first, again) = around_a_restore(&mut sim, &plan, 5, 5, Algorithm::Jacobi, |_, _| {});
    assert_eq!(first, again);
    assert_eq!(first[4][2], (0..10).fold(0.0, |x, _| x + 3.0 * 0.1));
    sim.terminate().unwrap();
}

#[cfg(unix)]
#[test]
fn an_fmu_error_carries_its_logged_message() {
    let b = built();
    let e = run(
        &alone(&b.everything),
        &["e.fail_at=0.3"],
        &["e.y_f64"],
        1.0,
        0.1,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("e: fmi3DoStep returned fmi3Error"), "{e}");
    assert!(e.contains("fail_at reached"), "{e}");
}

#[cfg(unix)]
#[test]
fn a_mixed_system_runs_arrays_whole_and_by_element() {
    let b = built();
    // gain2 (FMI 2.0) -> a.u_vec[1..3] by element; a.y_vec -> c.u_vec whole (3.0 -> 3.0);
    // c.y_vec[2] -> gain2.u1 (3.0 -> 2.0); gain2.k = 2
    let spec = system(
        &[("g", &b.gain2), ("a", &b.everything), ("c", &b.everything)],
        &[
            ("g.y1", "a.u_vec[1]"),
            ("g.y2", "a.u_vec[2]"),
            ("g.y3", "a.u_vec[3]"),
            ("a.y_vec", "c.u_vec"),
            ("c.y_vec[2]", "g.u1"),
        ],
    );
    let (s, _) = run(
        &spec,
        &["g.u2=1", "g.u3=0.5"],
        &["g.y1", "g.y2", "g.y3", "a.y_vec", "c.y_vec"],
        1.0,
        0.1,
    )
    .unwrap();
    // the same scheme by hand (Jacobi): every source read at t_k (the Gain's outputs with
    // the inputs it holds), then every input set, then every component steps (the last
    // step is stop − t_k, as the master passes it)
    let n = s.times.len() - 1;
    let (mut gx, mut ax, mut cx) = ([0.0f64; 3], [0.0f64; 3], [0.0f64; 3]);
    let mut gu = [0.0, 1.0, 0.5];
    let g_y = |gx: &[f64; 3], gu: &[f64; 3]| {
        [
            2.0 * gu[0] + gx[0],
            2.0 * gu[1] + gx[1],
            2.0 * gu[2] + gx[2],
        ]
    };
    for k in 0..s.times.len() {
        let row = &s.rows[k];
        let at = |n: &str| row[s.col(n).unwrap()];
        assert_eq!(
            [at("g.y1"), at("g.y2"), at("g.y3")],
            g_y(&gx, &gu),
            "k = {k}"
        );
        assert_eq!([at("a.y_vec[1]"), at("a.y_vec[2]"), at("a.y_vec[3]")], ax);
        assert_eq!([at("c.y_vec[1]"), at("c.y_vec[2]"), at("c.y_vec[3]")], cx);
        let h = if k + 1 == n {
            1.0 - k as f64 * 0.1
        } else {
            0.1
        };
        let (au, cu) = (g_y(&gx, &gu), ax);
        gu[0] = cx[1];
        for i in 0..3 {
            gx[i] += gu[i] * h;
            ax[i] += au[i] * h;
            cx[i] += cu[i] * h;
        }
    }
    assert!(cx[1] > 0.0, "the loop carried values round");
}

/// The error of setting up `spec` (no settings).
fn refusal(spec: &SystemSpec) -> String {
    Simulation::new(spec, &mut FmuCache::default(), &[])
        .unwrap_err()
        .to_string()
}

/// The error of opening `fmu` and running it for a step.
fn failure(fmu: &Path) -> String {
    run(&alone(fmu), &[], &["e.y_f64"], 0.2, 0.1)
        .unwrap_err()
        .to_string()
}

#[cfg(unix)]
#[test]
fn bad_fmus_are_refused_by_name() {
    let b = built();
    let d = &b.dir;
    let edit = |name: &str, from: &'static str, to: &'static str| {
        fmi3_fmus::everything_fmu_with(
            d,
            name,
            move |s| {
                assert!(s.contains(from), "{from}");
                s.replacen(from, to, 1)
            },
            &[],
        )
    };
    let e = failure(&edit(
        "Token",
        "{e3a1c0de-0003-4000-8000-000000000001}",
        "{00000000-0003-4000-8000-000000000001}",
    ));
    assert!(
        e.contains("fmi3InstantiateCoSimulation returned NULL"),
        "{e}"
    );
    assert!(e.contains("instantiationToken"), "{e}");
    let e = failure(&fmi3_fmus::everything_fmu_with(
        d,
        "NoStep",
        |s| s.to_string(),
        &["omit_do_step"],
    ));
    assert!(e.contains("missing required symbol(s): fmi3DoStep"), "{e}");
    let e = failure(&edit("NoCs", "<CoSimulation", "<ModelExchange"));
    assert!(e.contains("not a co-simulation FMU"), "{e}");
    let e = failure(&edit(
        "Float128",
        "<Float64 name=\"terminate_at\"",
        "<Float128 name=\"terminate_at\"",
    ));
    assert!(
        e.contains("variable terminate_at: unknown variable type element <Float128>"),
        "{e}"
    );
    // the model description says y_vec has 4 values, the FMU has 3: the FMU refuses the
    // count, and the error carries its message
    let wrong = edit(
        "Count",
        r#"<Float64 name="y_vec" valueReference="61" causality="output" variability="continuous"><Dimension start="3"/>"#,
        r#"<Float64 name="y_vec" valueReference="61" causality="output" variability="continuous"><Dimension start="4"/>"#,
    );
    let e = run(&alone(&wrong), &[], &["e.y_vec"], 0.2, 0.1)
        .unwrap_err()
        .to_string();
    assert!(e.contains("fmi3GetFloat64 returned fmi3Error"), "{e}");
    assert!(e.contains("expected 3, got 4"), "{e}");
    // a truncated library is not loaded
    let truncated = d.join("Truncated.fmu");
    truncate_library(&b.everything, &truncated);
    let e = failure(&truncated);
    assert!(
        e.contains("binaries/x86_64-linux/everything.so is truncated or corrupt, not loaded"),
        "{e}"
    );
}

/// Copies the FMU `from` to `to` with its library cut to a third.
fn truncate_library(from: &Path, to: &Path) {
    use std::io::{Read, Write};
    let mut zin = zip::ZipArchive::new(std::fs::File::open(from).unwrap()).unwrap();
    let mut out = zip::ZipWriter::new(std::fs::File::create(to).unwrap());
    for i in 0..zin.len() {
        let mut f = zin.by_index(i).unwrap();
        let mut bytes = vec![];
        f.read_to_end(&mut bytes).unwrap();
        if f.name().ends_with(".so") {
            bytes.truncate(bytes.len() / 3);
        }
        out.start_file(f.name(), zip::write::SimpleFileOptions::default())
            .unwrap();
        out.write_all(&bytes).unwrap();
    }
    out.finish().unwrap();
}

#[cfg(unix)]
#[test]
fn connections_of_other_shapes_or_types_are_refused() {
    let b = built();
    let bad = |from: &str, to: &str| {
        refusal(&system(
            &[("a", &b.everything), ("c", &b.everything)],
            &[(from, to)],
        ))
    };
    let e = bad("a.y_mat", "c.u_vec");
    assert!(e.contains("connection a.y_mat -> c.u_vec: shapes differ: y_mat is an array of shape [2,3], u_vec is an array of shape [3]"), "{e}");
    let e = bad("a.y_vec", "c.u_f64");
    assert!(e.contains("shapes differ"), "{e}");
    let e = bad("a.y_vec[4]", "c.u_f64");
    assert!(
        e.contains("y_vec[4]: no such element of y_vec, an array of shape [3]"),
        "{e}"
    );
    let e = bad("a.y_i8", "c.u_u8");
    assert!(
        e.contains("types differ: y_i8 is Int8, u_u8 is UInt8"),
        "{e}"
    );
    // FMI 2.0 Real and FMI 3.0 Float64 connect; Real and Int32 do not
    let spec = system(
        &[("g", &b.gain2), ("a", &b.everything)],
        &[("g.y1", "a.u_i32")],
    );
    let e = refusal(&spec);
    assert!(
        e.contains("types differ: y1 is Real, u_i32 is Int32"),
        "{e}"
    );
}

#[cfg(unix)]
#[test]
fn the_same_model_as_fmi2_and_fmi3_gives_the_same_numbers() {
    let b = built();
    let names = ["g.y1", "g.y8"];
    let settings = ["g.u1=1.25", "g.u8=-3", "g.k=0.5"];
    let (s2, _) = run(
        &system(&[("g", &b.gain2)], &[]),
        &settings,
        &names,
        1.0,
        0.01,
    )
    .unwrap();
    let (s3, _) = run(
        &system(&[("g", &b.gain3)], &[]),
        &settings,
        &names,
        1.0,
        0.01,
    )
    .unwrap();
    assert_eq!(s2, s3);
    assert_eq!(column(&s3, "g.y1")[1], 0.5 * 1.25 + 1.25 * 0.01);
}

#[test]
fn an_ssd_of_fmi3_components_opens() {
    let b = built();
    let ssd = b.dir.join("mixed.ssd");
    std::fs::write(
        &ssd,
        format!(
            r#"<?xml version="1.0"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="m">
  <ssd:System name="m">
    <ssd:Elements>
      <ssd:Component name="a" source="{}">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
          <ssv:Parameter name="u_vec[2]"><ssv:Float64 value="4"/></ssv:Parameter>
          <ssv:Parameter name="u_i8"><ssv:Int8 value="-5"/></ssv:Parameter>
        </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>"#,
            b.everything.file_name().unwrap().to_string_lossy()
        ),
    )
    .unwrap();
    let opened = open_system(&ssd).unwrap();
    let (s, _) = run(&opened.spec, &[], &["a.y_i8", "a.y_vec[2]"], 0.5, 0.1).unwrap();
    assert_eq!(column(&s, "a.y_i8")[0], -13.0);
    assert!((column(&s, "a.y_vec[2]")[5] - 2.0).abs() < 1e-12);
}

#[cfg(unix)]
#[test]
fn element_inputs_keep_the_step_mode_calling_sequence_through_a_restore() {
    // Everything refuses an fmi3Get after an fmi3Set in Step Mode before the next step, as
    // FMI 3.0 requires: element links and settings must write arrays without reading them
    let b = built();
    let spec = system(
        &[("g", &b.gain2), ("a", &b.everything), ("c", &b.everything)],
        &[
            ("g.y1", "a.u_vec[1]"),
            ("g.y2", "a.u_vec[3]"),
            ("a.y_vec", "c.u_vec"),
            ("c.y_vec[2]", "g.u1"),
        ],
    );
    let mut cache = FmuCache::default();
    let settings = [cosim::settings::parse_setting("g.u2=1").unwrap()];
    let mut sim = Simulation::new(&spec, &mut cache, &settings).unwrap();
    let plan = sim
        .plan_for(&["a.y_vec".into(), "c.y_vec".into(), "g.y1".into()])
        .unwrap();
    sim.initialize(0.0, Some(3.0)).unwrap();
    // two arrays set by element before every step
    let (first, again) =
        around_a_restore(&mut sim, &plan, 4, 6, Algorithm::GaussSeidel, |sim, k| {
            sim.set_now("a", "u_vec[2]", &format!("{}", k as f64 * 0.5))
                .unwrap();
            sim.set_now("a", "u_ivec[2]", &format!("{k}")).unwrap();
        });
    assert_eq!(first, again);
    assert!(first[5][1] > 0.0);
    sim.terminate().unwrap();
}

/// A system of Gain (FMI 2.0) `a` and Gain (FMI 3.0) `b` in a loop (a.y1 -> b.u1,
/// b.y2 -> a.u1, b.u2 = 1 drives it), run with `names` naming a.y1, b.u1, a.u1, a.k, b.k
/// and the recorded b.y1; its series.
fn gain_loop(b: &Built, names: [&str; 6]) -> Series {
    let [a_out, b_in, a_in, a_k, b_k, b_rec] = names;
    let spec = system(
        &[("a", &b.gain2), ("b", &b.gain3)],
        &[(a_out, b_in), ("b.y2", a_in)],
    );
    let (a_set, b_set) = (format!("{a_k}=0.5"), format!("{b_k}=3"));
    let (s, _) = run(
        &spec,
        &[&a_set, &b_set, "b.u2=1"],
        &[a_out, b_rec],
        1.0,
        0.1,
    )
    .unwrap();
    s
}

/// Alias names (FMI 2.0: variables that share a value reference; FMI 3.0: `<Alias>`)
/// stand for their variables as connection ends, settings and outputs: the run named by
/// aliases is the run named by the variables' own names, number for number.
#[cfg(unix)]
#[test]
fn alias_names_connect_set_and_record_their_variables() {
    let b = built();
    let own = gain_loop(b, ["a.y1", "b.u1", "a.u1", "a.k", "b.k", "b.y1"]);
    // a.u1_local is a local alias of the input u1 and a.gain a calculatedParameter alias of
    // the parameter k: the alias set's input receives, its parameter is set
    let aliased = gain_loop(
        b,
        [
            "a.y1_copy",
            "b.u1_local",
            "a.u1_local",
            "a.gain",
            "b.gain",
            "b.y1_copy",
        ],
    );
    assert_eq!(aliased.headers, ["a.y1_copy", "b.y1_copy"]);
    assert_eq!((&aliased.times, &aliased.rows), (&own.times, &own.rows));
    // the values are the loop's with the settings: at 0.1 s a.y1 = 0.5 u1 + x1 with
    // u1 = b.y2(0) = 3 · 1 held over the step and x1 = 0.1 u1
    let (ay, by) = (column(&own, "a.y1"), column(&own, "b.y1"));
    assert_eq!(ay[1], 0.5 * 3.0 + 0.1 * 3.0);
    assert!(
        ay[3] > ay[2] && by[3] > by[2] && by[3] > 0.0,
        "{ay:?} {by:?}"
    );
    // FMI 3.0 aliases of an array, its elements, a parameter, an input and an enumeration
    let settings_own = ["e.p_f64=-4", "e.u_f64=1.5", "e.u_enum=3", "e.u_vec[2]=7"];
    let settings_alias = [
        "e.gain_f64=-4",
        "e.in_f64=1.5",
        "e.in_mode=3",
        "e.u_vec[2]=7",
    ];
    let (s_own, _) = run(
        &alone(&b.everything),
        &settings_own,
        &["e.y_f64", "e.y_vec", "e.y_i32", "e.y_enum"],
        0.5,
        0.1,
    )
    .unwrap();
    let (s_alias, _) = run(
        &alone(&b.everything),
        &settings_alias,
        &["e.out_f64", "e.y_vector", "e.out_i32", "e.y_enum"],
        0.5,
        0.1,
    )
    .unwrap();
    assert_eq!(
        s_alias.headers,
        [
            "e.out_f64",
            "e.y_vector[1]",
            "e.y_vector[2]",
            "e.y_vector[3]",
            "e.out_i32",
            "e.y_enum"
        ]
    );
    assert_eq!(s_alias.rows, s_own.rows);
    // y_f64 = p_f64 + u_f64 + t
    assert_eq!(column(&s_own, "e.y_f64")[0], -4.0 + 1.5);
    assert_eq!(column(&s_own, "e.y_enum")[0], 3.0);
    let (one, _) = run(&alone(&b.everything), &[], &["e.y_vector[2]"], 0.2, 0.1).unwrap();
    assert_eq!(one.headers, ["e.y_vector[2]"]);
}

/// What a run records by default: each component's outputs in file order, then the FMI 3.0
/// aliases of its outputs (fmpy's `simulate_fmu` order of names; an FMI 2.0 alias output is
/// an output of its own, in file order).
#[test]
fn the_default_recording_lists_aliases_after_the_outputs() {
    let b = built();
    let spec = system(&[("a", &b.gain2), ("b", &b.gain3)], &[]);
    let mut cache = FmuCache::default();
    let sim = Simulation::new(&spec, &mut cache, &[]).unwrap();
    let headers: Vec<String> = sim.all_outputs().into_iter().map(|p| p.header).collect();
    let gains = |c: &str| {
        (1..=8)
            .map(|i| format!("{c}.y{i}"))
            .chain([format!("{c}.y1_copy")])
            .collect::<Vec<_>>()
    };
    assert_eq!(headers, [gains("a"), gains("b")].concat());
    let spec = alone(&b.everything);
    let sim = Simulation::new(&spec, &mut cache, &[]).unwrap();
    let headers: Vec<String> = sim.all_outputs().into_iter().map(|p| p.header).collect();
    let tail: Vec<&str> = headers[headers.len() - 6..]
        .iter()
        .map(String::as_str)
        .collect();
    assert_eq!(
        tail,
        [
            "e.out_f64",
            "e.out_i32",
            "e.out_str",
            "e.y_vector[1]",
            "e.y_vector[2]",
            "e.y_vector[3]"
        ]
    );
}

/// Bad alias input, refused by name: an alias set as a parameter that is none, an alias
/// of an input driving a connection, an alias set twice with its variable.
#[test]
fn aliases_that_cannot_do_what_they_are_asked_are_refused_by_name() {
    let b = built();
    let settings_error = |fmu: &Path, setting: &str| {
        let spec = alone(fmu);
        let s = cosim::settings::parse_setting(setting).unwrap();
        Simulation::new(&spec, &mut FmuCache::default(), &[s])
            .unwrap_err()
            .to_string()
    };
    let e = settings_error(&b.gain2, "e.y1_copy=1");
    assert!(
        e.contains("e.y1_copy (an alias of y1) is not settable (causality output"),
        "{e}"
    );
    let e = settings_error(&b.everything, "e.out_f64=1");
    assert!(
        e.contains("e.out_f64 (an alias of y_f64) is not settable (causality output"),
        "{e}"
    );
    let spec = system(
        &[("a", &b.gain3), ("c", &b.gain3)],
        &[("a.u1_local", "c.u2")],
    );
    let e = refusal(&spec);
    assert!(
        e.contains("u1 has causality input and cannot drive a connection"),
        "{e}"
    );
    // the same input connected under its name and its alias
    let spec = system(
        &[("a", &b.gain3), ("c", &b.gain3)],
        &[("a.y1", "c.u1"), ("a.y2", "c.u1_local")],
    );
    let e = refusal(&spec);
    assert!(
        e.contains("connection a.y2 -> c.u1_local: the input already has a connection"),
        "{e}"
    );
}
