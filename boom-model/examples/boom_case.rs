//! Figures for the Boom FMU's documentation: modal properties of both mass models, the
//! bound under a reference interval load for each mass model and coupling, and how the
//! held-input bound depends on the communication step.
//!
//! Run: `cargo run --release -p boom-model --example boom_case`

use boom_model::params::{BoomParams, Coupling, MassModel};
use boom_model::simulation::{BendInputs, BoomSimulation};
use boom_model::{Mat, BENDS, DOF};

/// Reference load: Fm = 0, Fr = 1 kN at every bend, straight down, over `stop` seconds.
fn max_half_widths(p: &BoomParams, comm: f64, stop: f64) -> ([f64; 7], f64) {
    let mut sim = BoomSimulation::new(p.clone()).expect("valid case");
    let inputs = BendInputs {
        radius: [1000.0; BENDS],
        directions: [[0.0, -1.0]; BENDS],
        ..BendInputs::zero()
    };
    let mut theta = [0.0f64; 7];
    let mut tip = 0.0f64;
    let n = (stop / comm).round() as usize;
    for k in 0..n {
        sim.step(k as f64 * comm, comm, &inputs).expect("step");
        let o = sim.outputs();
        for (t, (hi, mid)) in theta.iter_mut().zip(o.theta_upper.iter().zip(&o.theta_mid)) {
            *t = t.max(hi - mid);
        }
        tip = tip.max(o.tip_upper - o.tip_mid);
    }
    (theta, tip)
}

fn modal(p: &BoomParams) -> Vec<(f64, f64)> {
    let sim = BoomSimulation::new(p.clone()).unwrap();
    let s = sim.structure();
    let minv = s.mass.try_inverse().unwrap();
    let mut a = nalgebra::SMatrix::<f64, 12, 12>::zeros();
    for i in 0..DOF {
        a[(i, i + DOF)] = 1.0;
    }
    let (mk, mc): (Mat<DOF, DOF>, Mat<DOF, DOF>) = (-minv * s.stiffness, -minv * s.damping);
    for i in 0..DOF {
        for j in 0..DOF {
            a[(i + DOF, j)] = mk[(i, j)];
            a[(i + DOF, j + DOF)] = mc[(i, j)];
        }
    }
    let mut modes: Vec<(f64, f64)> = a
        .complex_eigenvalues()
        .iter()
        .filter(|l| l.im >= 0.0)
        .map(|l| (l.norm() / (2.0 * std::f64::consts::PI), -l.re / l.norm()))
        .collect();
    modes.sort_by(|x, y| x.0.total_cmp(&y.0));
    modes
}

fn main() {
    let paper = BoomParams::defaults();
    let consistent = BoomParams {
        mass_model: MassModel::Consistent,
        ..paper.clone()
    };
    println!("## Modes (|λ|/2π in Hz, damping ratio −Re λ/|λ|; overdamped modes show ratio 1)\n");
    for (name, p) in [
        ("paper diagonal (mass_model 0)", &paper),
        ("consistent (mass_model 1)", &consistent),
    ] {
        let m: Vec<String> = modal(p)
            .iter()
            .map(|(f, z)| format!("{f:.3} Hz / {z:.2}"))
            .collect();
        println!("- {name}: {}", m.join(", "));
    }
    println!("\n## Max half-width over 60 s, Fr = 1 kN at every bend (straight down), Fm = 0, corr_time 2 s, comm step 0.01 s\n");
    println!("| case | θ2 | θ3 | θ4 | θ5 | θ6 | θ7 (deg) | tip (m) |");
    println!("|---|---|---|---|---|---|---|---|");
    let independent = BoomParams {
        coupling: Coupling::Independent,
        ..paper.clone()
    };
    let correlated = BoomParams {
        corr_cross: 0.9,
        ..paper.clone()
    };
    for (name, p) in [
        ("mass_model 0, joint, corr_cross 0", &paper),
        ("mass_model 0, joint, corr_cross 0.9", &correlated),
        ("mass_model 0, independent", &independent),
        ("mass_model 1, joint, corr_cross 0", &consistent),
    ] {
        let (t, tip) = max_half_widths(p, 0.01, 60.0);
        let cells: Vec<String> = t[1..].iter().map(|x| format!("{x:.4}")).collect();
        println!("| {name} | {} | {tip:.4} |", cells.join(" | "));
    }
    println!(
        "\n## Held-input bound against the communication step (tip, max over 60 s, mass_model 0)\n"
    );
    println!("| comm step (s) | tip half-width (m) | relative to 0.001 s |");
    println!("|---|---|---|");
    let reference = max_half_widths(&paper, 0.001, 60.0).1;
    for comm in [0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001] {
        let tip = max_half_widths(&paper, comm, 60.0).1;
        println!(
            "| {comm} | {tip:.5} | {:+.2} % |",
            100.0 * (tip / reference - 1.0)
        );
    }
}
