//! One import, many instances in parallel threads: identical results, no interference.

use cosim::fmu::Fmu;
use std::path::Path;

#[test]
fn many_instances_of_one_import_in_parallel() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/fmu/Boom.fmu");
    assert!(
        path.exists(),
        "{} is missing: run scripts/package.sh first",
        path.display()
    );
    let fmu = Fmu::open(&path).unwrap();
    let vr = |n: &str| fmu.variable(n).unwrap().vr;
    let (f_mid, f_rad, tip_upper) = (vr("F_mid[5]"), vr("F_rad[5]"), vr("tip_upper"));
    let run = |k: usize| {
        let mut inst = cosim::instance::Instance::new(&fmu, &format!("i{k}")).unwrap();
        inst.setup_experiment(0.0, Some(1.0)).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        inst.set_real(&[f_mid, f_rad], &[1000.0, 100.0 * (1 + k % 2) as f64])
            .unwrap();
        let mut out = Vec::new();
        for n in 0..100 {
            let end = inst.do_step(n as f64 * 0.01, 0.01).unwrap();
            assert_eq!(end, cosim::instance::StepEnd::Completed);
            let mut y = [0.0];
            inst.get_real(&[tip_upper], &mut y).unwrap();
            out.push(y[0]);
        }
        out
    };
    let results: Vec<Vec<f64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..16).map(|k| s.spawn(move || run(k))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (k, r) in results.iter().enumerate() {
        assert_eq!(r, &results[k % 2], "instance {k} differs from its twin");
    }
    assert_ne!(
        results[0], results[1],
        "different radii give different bounds"
    );
}
