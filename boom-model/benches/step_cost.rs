//! Cost per internal Newmark step of the paper's 6-DOF boom, release build:
//! midpoint and sample trajectories only, plus the bound recursion (joint and independent,
//! one update per sub-step, and lifted over the ten sub-steps of a 10 ms communication
//! step, which is what the FMU does for m ≥ 2).
//!
//! Run: `cargo bench -p boom-model --bench step_cost`. Prints ns per internal step (median of
//! several repetitions). A figure to record, not a test: nothing fails on wall time.

use boom_model::bounds::{uniform_correlation, Covariance, Lift};
use boom_model::kinematics::Chain;
use boom_model::newmark::{Motion, Newmark};
use boom_model::params::BoomParams;
use boom_model::structure::Structure;
use boom_model::{Mat, Vector, BENDS, DOF};
use std::hint::black_box;
use std::time::Instant;

const STEPS: usize = 200_000;
const REPEATS: usize = 7;

fn median_ns_per_step(mut run: impl FnMut() -> f64) -> f64 {
    let mut samples: Vec<f64> = (0..REPEATS)
        .map(|_| {
            let t = Instant::now();
            black_box(run());
            t.elapsed().as_secs_f64() * 1e9 / STEPS as f64
        })
        .collect();
    samples.sort_by(f64::total_cmp);
    samples[REPEATS / 2]
}

fn main() {
    let p = BoomParams::defaults();
    let chain = Chain::new(&p.length, &p.pose);
    let s = Structure::new(&p, &chain).unwrap();
    let nm = Newmark::<DOF>::new(&s.mass, &s.damping, &s.stiffness, 1e-3, 0.25, 0.5).unwrap();
    let dirs = [
        [0.0, 1.0],
        [0.6, 0.8],
        [-0.8, 0.6],
        [0.0, -1.0],
        [1.0, 0.0],
        [0.28, 0.96],
    ];
    let g = chain.force_map(&dirs);
    let kg = nm.khat_inv * g;
    let f_mid = Vector::<BENDS>::from_element(3000.0);
    let radius = Mat::<BENDS, BENDS>::from_diagonal_element(600.0);
    let (load_mid, load_sample) = (kg * f_mid, kg * (f_mid * 1.1));
    let w = kg * radius;
    let r = uniform_correlation::<BENDS>(0.3);
    let wr = w * r;
    let per_u = s.mass.try_inverse().unwrap() * g * radius;

    let mid_only = median_ns_per_step(|| {
        let (mut a, mut b) = (Motion::<DOF>::rest(), Motion::<DOF>::rest());
        for _ in 0..STEPS {
            a = nm.step_preloaded(&a, &load_mid);
            b = nm.step_preloaded(&b, &load_sample);
        }
        a.d[0] + b.d[0]
    });
    let joint = median_ns_per_step(|| {
        let mut c = Covariance::<DOF, BENDS>::start(r, &per_u);
        for _ in 0..STEPS {
            c.substep(&nm, &w, &wr);
        }
        c.component_variance(2)
    });
    let cols: Vec<Mat<DOF, 1>> = (0..BENDS)
        .map(|b| Mat::<DOF, 1>::from_column_slice(w.column(b).as_slice()))
        .collect();
    let independent = median_ns_per_step(|| {
        let mut cs: Vec<Covariance<DOF, 1>> = (0..BENDS)
            .map(|b| {
                Covariance::start(
                    Mat::<1, 1>::new(1.0),
                    &Mat::<DOF, 1>::from_column_slice(per_u.column(b).as_slice()),
                )
            })
            .collect();
        for _ in 0..STEPS {
            for (c, wb) in cs.iter_mut().zip(&cols) {
                c.substep(&nm, wb, wb);
            }
        }
        cs[0].component_variance(2)
    });
    // the FMU's path for a 10 ms communication step with 1 ms sub-steps: one lifted update
    // per communication step (ten internal steps)
    let m = 10;
    let lift = Lift::new(&nm, m);
    let wm: [Mat<DOF, BENDS>; 3] = std::array::from_fn(|b| lift.lm[b] * g * radius);
    let wm_r = wm.map(|x| x * r);
    let lifted = median_ns_per_step(|| {
        let mut c = Covariance::<DOF, BENDS>::start(r, &per_u);
        for _ in 0..STEPS / m {
            c.lifted_step(&lift, &wm, &wm_r);
        }
        c.component_variance(2)
    });
    println!("internal steps per run: {STEPS}, median of {REPEATS} runs");
    println!("midpoint + sample trajectories:            {mid_only:8.1} ns/step");
    println!("bound recursion, joint ellipsoid:          {joint:8.1} ns/step");
    println!("bound recursion, 6 independent ellipsoids: {independent:8.1} ns/step");
    println!(
        "total with bounds, one update per sub-step: {:8.1} ns/step",
        mid_only + joint
    );
    println!("bound recursion, lifted over m = {m}:        {lifted:8.1} ns/internal step");
    println!(
        "total with bounds as the FMU runs (m = {m}): {:8.1} ns/internal step",
        mid_only + lifted
    );
}
