//! Cost of the paper's 6-DOF boom's steps, release build: the midpoint and sample
//! trajectories per internal Newmark step; the bound recursion in its sub-step reference
//! form (joint and independent ellipsoids); and the lifted step the runs take, per
//! communication step of ten 1 ms sub-steps (a 10 ms step, the FMU's) and of one, with the
//! operation count of its arithmetic and the floating-point rate it reaches.
//!
//! Then the whole step of a run, `BoomSimulation::step` with the bounds on (a 10 ms
//! communication step of ten 1 ms sub-steps, both trajectories and the lifted bound), for
//! booms of 3 to 7 sections: the shipped boom's first N sections (N ≤ 6; N = 7 with its
//! tip section twice).
//!
//! Run: `cargo bench -p boom-model --bench step_cost`. Prints the fastest of several
//! repetitions (the figure of a quiet machine). A figure to record, not a test: nothing
//! fails on wall time.

use boom_model::bounds::{uniform_correlation, Covariance, Lift};
use boom_model::kinematics::Chain;
use boom_model::newmark::{Motion, Newmark};
use boom_model::params::BoomParams;
use boom_model::simulation::{BendInputs, BoomSimulation};
use boom_model::structure::Structure;
use boom_model::{Mat, Vector, BENDS, DOF};
use std::hint::black_box;
use std::time::Instant;

const STEPS: usize = 200_000;
const REPEATS: usize = 7;

/// The fastest of [`REPEATS`] runs, in ns per one of `per` steps.
fn best_ns_per_step(per: usize, mut run: impl FnMut() -> f64) -> f64 {
    (0..REPEATS)
        .map(|_| {
            let t = Instant::now();
            black_box(run());
            t.elapsed().as_secs_f64() * 1e9 / per as f64
        })
        .fold(f64::INFINITY, f64::min)
}

/// Multiply-adds of the lifted step's arithmetic for z of `z` entries, `n` = z/3 degrees
/// of freedom and `c` channels: W = L_m F and W R (z·n·c each), A^m P (z³), A^m S (z²c),
/// and the upper triangle of P' = [A^m P | X | W] [A^mᵀ; Wᵀ; Xᵀ] (z(z+1)/2 entries of
/// z + 2c terms each).
fn lifted_multiply_adds(z: usize, n: usize, c: usize) -> usize {
    2 * z * n * c + z * z * z + z * z * c + z * (z + 1) / 2 * (z + 2 * c)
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

    let mid_only = best_ns_per_step(STEPS, || {
        let (mut a, mut b) = (Motion::<DOF>::rest(), Motion::<DOF>::rest());
        for _ in 0..STEPS {
            a = nm.step_preloaded(&a, &load_mid);
            b = nm.step_preloaded(&b, &load_sample);
        }
        a.d[0] + b.d[0]
    });
    let joint = best_ns_per_step(STEPS, || {
        let mut c = Covariance::<DOF, BENDS>::start(r, &per_u);
        for _ in 0..STEPS {
            c.substep(&nm, &w, &wr);
        }
        c.component_variance(2)
    });
    let cols: Vec<Mat<DOF, 1>> = (0..BENDS)
        .map(|b| Mat::<DOF, 1>::from_column_slice(w.column(b).as_slice()))
        .collect();
    let independent = best_ns_per_step(STEPS, || {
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
    // the runs' path: one lifted update per communication step, of ten sub-steps (a 10 ms
    // step with 1 ms sub-steps, the FMU's) and of one
    let gd = g * radius;
    let lifted = |m: usize| {
        let lift = Lift::new(&nm, m);
        best_ns_per_step(STEPS / 10, || {
            let mut c = Covariance::<DOF, BENDS>::start(r, &per_u);
            for _ in 0..STEPS / 10 {
                c.advance_process(0.99);
                c.lifted_step(&lift, &gd);
            }
            c.component_variance(2)
        })
    };
    let (lifted10, lifted1) = (lifted(10), lifted(1));
    let ops = lifted_multiply_adds(3 * DOF, DOF, BENDS);
    println!("best of {REPEATS} runs of {STEPS} internal steps");
    println!("midpoint + sample trajectories:            {mid_only:8.1} ns per internal step");
    println!("bound recursion, sub-step form, joint:     {joint:8.1} ns per internal step");
    println!(
        "bound recursion, sub-step form, 6 ellipsoids: {independent:8.1} ns per internal step"
    );
    println!("lifted step of the bound, m = 10:          {lifted10:8.1} ns per communication step");
    println!("lifted step of the bound, m = 1:           {lifted1:8.1} ns per communication step");
    println!(
        "its arithmetic: {ops} multiply-adds ({} flops): {:.1} GFlop/s",
        2 * ops,
        2.0 * ops as f64 / lifted10
    );
    println!(
        "the two trajectories' ten sub-steps and the bound's lifted step: {:.2} µs",
        (10.0 * mid_only + lifted10) / 1e3
    );
    println!("a run's 10 ms step (BoomSimulation::step, bounds on), by sections:");
    for (n, ns) in [
        (3, run_step::<3>()),
        (4, run_step::<4>()),
        (5, run_step::<5>()),
        (6, run_step::<6>()),
        (7, run_step::<7>()),
    ] {
        println!("  N = {n}: {:8.2} µs per communication step", ns / 1e3);
    }
}

/// ns per 10 ms communication step of a run of the shipped boom's first `N` sections (the
/// tip section repeated for N = 7), bounds on, a sample different from the midpoint.
fn run_step<const N: usize>() -> f64 {
    let six = BoomParams::defaults();
    let joints = |x: &[f64]| -> Vec<f64> { (0..=N).map(|i| x[i.min(6)]).collect() };
    let p = BoomParams {
        mass: joints(&six.mass),
        length: joints(&six.length),
        stiffness: joints(&six.stiffness),
        damping: joints(&six.damping),
        pose: joints(&six.pose),
        pose_range: (0..=N).map(|i| six.pose_range[i.min(6)]).collect(),
        ..six
    };
    let inputs = BendInputs::<N> {
        mid: [3000.0; N],
        radius: [600.0; N],
        sample: [3300.0; N],
        directions: [[0.0, 1.0]; N],
    };
    let steps = STEPS / 100;
    best_ns_per_step(steps, || {
        let mut sim = BoomSimulation::<N>::of_sections(p.clone()).unwrap();
        for k in 0..steps {
            sim.step(k as f64 * 0.01, 0.01, &inputs).unwrap();
        }
        sim.outputs().tip_upper
    })
}
