//! The per-stroke bound of the models' default case (no FMU): `cargo run --release -p
//! orchestrator --example per_stroke_cost -- [JOBS] [density] [--table FILE]` prints the
//! tip's and rods' bounds from rest (30 s at 10 ms) and in steady pumping, the time and the
//! search's work; and, at the tip's steady upper bound, the same sum over a coarse grid of
//! each stroke's parameters (11 changeover times × 3 stalls, ρ q̄ at its upper end) and the
//! attaining sequence's own sum (which must equal the bound). With `--table FILE` it writes
//! that attaining history as a PipelineForce force table (one row per communication point,
//! every summed stroke, the oldest first) and prints when it reaches the bound, to run it
//! through the co-simulated system (`boomsim run … --param pf.force_table=FILE`), whose
//! forces turn with the sections (the linear model's directions are fixed at the pose).
use boom_model::params::BoomParams;
use cosim::master::{Algorithm, RunOptions};
use orchestrator::per_stroke::attained::steady_history;
use orchestrator::per_stroke::{compute, Attained, PerStroke, Setup, Varying};
use pipeline_force_model::params::PipelineParams;
use std::io::Write;

fn main() {
    let jobs: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1);
    let density = std::env::args().any(|a| a == "density");
    let setup = Setup::new(
        BoomParams::defaults(),
        PipelineParams::defaults(),
        Varying { density },
    )
    .unwrap();
    let run = RunOptions {
        start: 0.0,
        stop: 30.0,
        step: 0.01,
        algorithm: Algorithm::Jacobi,
    };
    let b = compute(&setup, &run, 0.01, jobs).unwrap();
    print_bounds(&b);
    // at the tip's steady upper phase: each stroke's largest over an 11 x 3 grid, and the
    // attaining sequence summed
    let up = &b.quantities[0].steady[1];
    let (grid_sum, seq_sum) = grid_and_sequence(&setup, &b, up);
    println!(
        "tip steady upper {:.6}: grid 11x3 {:.6}, sequence {:.6}",
        up.value, grid_sum, seq_sum
    );
    println!(
        "{} strokes summed, tail {:.1e}, resolution {:.1e}, {:?}, {:.2} s",
        b.strokes_summed, b.tail, b.resolution, b.cost, b.seconds
    );
    let args: Vec<String> = std::env::args().collect();
    if let Some(k) = args.iter().position(|a| a == "--table") {
        write_table(args.get(k + 1).expect("--table FILE"), &setup, &b, up);
    }
}

/// Every quantity's bounds from rest and in steady pumping.
fn print_bounds(b: &PerStroke) {
    for q in &b.quantities {
        println!(
            "{:9} rest [{:.5}, {:.5}] at {:.2}/{:.2} s, steady [{:.5}, {:.5}] {}",
            q.name,
            q.rest[0].value,
            q.rest[1].value,
            q.rest[0].time,
            q.rest[1].time,
            q.steady[0].value,
            q.steady[1].value,
            q.unit
        );
    }
}

/// Adds to `sum` stroke `j`'s contribution to the tip at the steady phase `index`: the
/// `pump`'s flow-rate derivative at the period's `times` through the held responses `h`,
/// times `coefficient` (n: the period's steps).
fn add_stroke(
    sum: &mut f64,
    coefficient: f64,
    pump: &pipeline_force_model::pump::Pump,
    (times, h): (&[f64], &[[f64; 7]]),
    (index, j, n): (usize, usize, usize),
) {
    for (m, &t) in times.iter().enumerate() {
        let lag = index as isize + 1 + (j * n) as isize - m as isize;
        if lag >= 1 {
            *sum += coefficient * h[lag as usize - 1][6] * pump.flow_rate_derivative(t);
        }
    }
}

/// At the tip's steady upper bound `up`: the sum of each stroke's largest over a grid of
/// 11 changeover times × 3 stalls (ρ q̄ at its upper end), and the attaining sequence's sum.
fn grid_and_sequence(setup: &Setup, b: &PerStroke, up: &Attained) -> (f64, f64) {
    let (n, step) = b.period_steps;
    let pf = &setup.pf;
    let times: Vec<f64> = (0..n).map(|k| k as f64 * step).collect();
    let lags = n * (b.strokes_summed + 1);
    let h = boom_model::impulse::held_response(
        &setup.boom,
        step,
        setup
            .directions
            .as_slice()
            .try_into()
            .expect("the shipped boom's six sections"),
        &pf.pipe.length,
        lags,
    )
    .unwrap();
    let kappa = pf.uncertain.density.upper * pf.uncertain.flow.upper;
    let mut grid_sum = 0.0;
    let mut seq_sum = 0.0;
    for j in 0..b.strokes_summed {
        let mut best = f64::NEG_INFINITY;
        for a in 0..11 {
            for sdx in 0..3 {
                let tc = 0.2 + 0.01 * a as f64;
                let s = 0.8 + 0.1 * sdx as f64;
                let mut c = 0.0;
                add_stroke(
                    &mut c,
                    -kappa,
                    &pf.pump.at(tc, s),
                    (&times, &h),
                    (up.index, j, n),
                );
                best = best.max(c);
            }
        }
        grid_sum += best;
        if let Some(sc) = up.strokes.iter().find(|s| s.stroke == j) {
            let pump = pf.pump.at(sc.changeover, sc.flow_stall);
            let coefficient = -sc.density * up.flow / 3600.0;
            add_stroke(
                &mut seq_sum,
                coefficient,
                &pump,
                (&times, &h),
                (up.index, j, n),
            );
        }
    }
    (grid_sum, seq_sum)
}

/// Writes the tip's steady worst history `up` as a force table to `file` (one row per
/// communication point, the oldest stroke first) and says when it reaches the bound.
fn write_table(file: &str, setup: &Setup, b: &PerStroke, up: &Attained) {
    let step = b.period_steps.1;
    let history = steady_history(setup, b, up);
    let mut out = std::io::BufWriter::new(std::fs::File::create(file).unwrap());
    writeln!(out, "time,F2,F3,F4,F5,F6,F7").unwrap();
    for (k, f) in history.iter().chain([vec![0.0; 6]].iter()).enumerate() {
        write!(out, "{:?}", k as f64 * step).unwrap();
        for x in f {
            write!(out, ",{x:?}").unwrap();
        }
        writeln!(out).unwrap();
    }
    println!(
        "{file}: the tip's steady worst history reaches {} m at t = {:?} s ({} steps)",
        up.value,
        history.len() as f64 * step,
        history.len()
    );
}
