//! The study core on the shipped system: every admissible sample inside the bounds, and
//! the Monte Carlo identical for 1 and 2 jobs.

use cosim::fmu_cache::FmuCache;
use cosim::system::open_system;
use orchestrator::study::{check, default_run, run_study, StudyOptions};
use std::path::Path;

#[test]
fn short_study_contains_every_sample_and_is_deterministic() {
    let ssp = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/systems/boom-pumping.ssp");
    assert!(
        ssp.exists(),
        "{} is missing: run scripts/package.sh first",
        ssp.display()
    );
    let opened = open_system(&ssp).unwrap();
    let mut cache = FmuCache::default();
    let mut opts = StudyOptions {
        samples: 12,
        seed: 1,
        run: default_run(&opened.spec, Some(3.0), Some(0.01)),
        jobs: 1,
        overrides: vec![],
        branch_at: None,
        sections: 6,
    };
    let one = run_study(&opened.spec, &mut cache, &opts, |_| {}).unwrap();
    opts.jobs = 2;
    let two = run_study(&opened.spec, &mut cache, &opts, |_| {}).unwrap();
    assert_eq!(
        one.samples, two.samples,
        "bitwise identical for any number of jobs"
    );
    assert_eq!(one.bounds, two.bounds);
    let c = check(&one).unwrap();
    assert!(c.passed(), "{c:#?}");
    assert!(c.max_sample_norm <= 1.0 + 1e-9 && c.max_sample_norm > 0.0);
    for q in &c.quantities[1..7] {
        assert!(q.coverage > 0.0, "{} coverage {}", q.name, q.coverage);
    }
    // samples differ from each other
    assert_ne!(one.samples[0].rows, one.samples[1].rows);
}

#[test]
fn cosimulated_bounds_equal_the_boom_driven_alone_with_the_same_forces() {
    use cosim::fmu::Fmu;
    use orchestrator::study::run_once;
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let opened = open_system(&root.join("target/systems/boom-pumping.ssp")).unwrap();
    let mut cache = FmuCache::default();
    cache.preload(&opened.spec).unwrap();
    let run = default_run(&opened.spec, Some(2.0), Some(0.02));
    let inputs: Vec<String> = ["F_mid", "F_rad", "dir_x", "dir_z", "F_sample"]
        .iter()
        .flat_map(|n| (2..=7).map(move |j| format!("{n}[{j}]")))
        .collect();
    let outputs = [
        "theta_lower[3]",
        "theta_upper[6]",
        "tip_upper",
        "theta_sample[4]",
    ];
    let mut names: Vec<String> = inputs.iter().map(|n| format!("pf.{n}")).collect();
    names.extend(outputs.iter().map(|n| format!("boom.{n}")));
    let cosim = run_once(&opened.spec, &cache, &[], &run, &names).unwrap();
    // the Boom alone, fed at each communication point with what PipelineForce produced there
    let boom = Fmu::open(&root.join("target/fmu/Boom.fmu")).unwrap();
    let vr = |n: &str| boom.variable(n).unwrap().vr;
    let in_vrs: Vec<u32> = inputs.iter().map(|n| vr(n)).collect();
    let out_vrs: Vec<u32> = outputs.iter().map(|n| vr(n)).collect();
    let ssv = [("corr_time", 2.0), ("corr_cross", 0.0)];
    let mut inst = cosim::instance::Instance::new(&boom, "alone").unwrap();
    inst.setup_experiment(0.0, Some(2.0)).unwrap();
    for (n, v) in ssv {
        inst.set_real(&[vr(n)], &[v]).unwrap();
    }
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    for k in 0..cosim.times.len() - 1 {
        let values: Vec<f64> = cosim.rows[k][..inputs.len()].to_vec();
        inst.set_real(&in_vrs, &values).unwrap();
        let (t, t1) = (cosim.times[k], cosim.times[k + 1]);
        let end = inst.do_step(t, t1 - t).unwrap();
        assert_eq!(end, cosim::instance::StepEnd::Completed);
        let mut y = vec![0.0; out_vrs.len()];
        inst.get_real(&out_vrs, &mut y).unwrap();
        assert_eq!(
            &y[..],
            &cosim.rows[k + 1][inputs.len()..],
            "step {k}: coupling added error"
        );
    }
}

#[test]
fn branched_samples_share_the_warm_up_and_stay_inside() {
    let ssp = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/systems/boom-pumping.ssp");
    let opened = open_system(&ssp).unwrap();
    let mut cache = FmuCache::default();
    let mut opts = StudyOptions {
        samples: 8,
        seed: 3,
        run: default_run(&opened.spec, Some(3.0), Some(0.01)),
        jobs: 2,
        overrides: vec![],
        branch_at: Some(1.0),
        sections: 6,
    };
    let runs = run_study(&opened.spec, &mut cache, &opts, |_| {}).unwrap();
    let c = check(&runs).unwrap();
    assert!(c.passed(), "{c:#?}");
    let kb = 100;
    let theta4 = runs.samples[0].col("boom.theta_sample[4]").unwrap();
    for s in &runs.samples[1..] {
        assert_eq!(s.rows[..=kb], runs.samples[0].rows[..=kb], "shared warm-up");
        assert_ne!(
            s.rows[kb + 20][theta4],
            runs.samples[0].rows[kb + 20][theta4],
            "samples differ after the branch"
        );
    }
    opts.jobs = 1;
    let again = run_study(&opened.spec, &mut cache, &opts, |_| {}).unwrap();
    assert_eq!(
        again.samples, runs.samples,
        "deterministic for any number of jobs"
    );
    opts.branch_at = Some(5.0);
    assert!(run_study(&opened.spec, &mut cache, &opts, |_| {})
        .unwrap_err()
        .to_string()
        .contains("--branch-at 5: must lie on the run"));
}
