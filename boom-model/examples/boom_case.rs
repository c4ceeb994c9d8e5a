//! Figures for the Boom FMU's documentation (`fmu-boom/documentation/model.md`): the modes
//! of the readings of the paper's data, the self-weight and the stiffness eigenvalue at the
//! default pose, the bound under a reference interval load for each coupling, and how the
//! held-input bound depends on the communication step.
//!
//! Run: `cargo run --release -p boom-model --example boom_case`

use boom_model::kinematics::Chain;
use boom_model::params::{BoomParams, Coupling, MassModel};
use boom_model::simulation::{BendInputs, BoomSimulation};
use boom_model::structure::Structure;
use boom_model::{BENDS, DOF};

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

fn modes_line(p: &BoomParams) -> String {
    match Structure::new(p, &Chain::new(&p.length, &p.pose)) {
        Ok(s) => s
            .modes()
            .iter()
            .map(|m| format!("{:.3} Hz / {:.2} %", m.frequency, 100.0 * m.damping))
            .collect::<Vec<_>>()
            .join(", "),
        Err(e) => format!("refused: {e}"),
    }
}

fn main() {
    let defaults = BoomParams::defaults();
    let literal = BoomParams {
        stiffness: defaults.stiffness.iter().map(|k| k / 1000.0).collect(),
        mass_model: MassModel::PaperDiagonal,
        line_mass: 0.0,
        gravity_stiffness: false,
        ..defaults.clone()
    };
    print_modes(&defaults, &literal);
    let chain = Chain::new(&defaults.length, &defaults.pose);
    print_default_pose(&defaults, &chain);
    print_self_weight(&defaults, &chain);
    print_reference_bounds(&defaults, &literal);
    print_step_dependence(&defaults);
}

/// The modes of the readings of the paper's data, from the literal one to the default.
fn print_modes(defaults: &BoomParams, literal: &BoomParams) {
    println!("## Modes (|λ|/2π, damping ratio −Re λ/|λ|)\n");
    for (name, p) in [
        (
            "literal: k as printed (N·m/rad), diagonal I, empty line, no K_g (paper-literal)",
            literal.clone(),
        ),
        (
            "literal with K_g",
            BoomParams {
                gravity_stiffness: true,
                ..literal.clone()
            },
        ),
        (
            "k × 1000, diagonal I, empty line, no K_g",
            BoomParams {
                mass_model: MassModel::PaperDiagonal,
                line_mass: 0.0,
                gravity_stiffness: false,
                ..defaults.clone()
            },
        ),
        (
            "k × 1000, consistent M, empty line, no K_g",
            BoomParams {
                line_mass: 0.0,
                gravity_stiffness: false,
                ..defaults.clone()
            },
        ),
        (
            "k × 1000, consistent M, full line, K_g (the default)",
            defaults.clone(),
        ),
    ] {
        println!("- {name}: {}", modes_line(&p));
    }
}

/// The modes at the default pose, the smallest stiffness eigenvalue and K_g's diagonal.
fn print_default_pose(defaults: &BoomParams, chain: &Chain) {
    let s = Structure::new(defaults, chain).expect("defaults");
    println!("\n## Default pose\n");
    println!("| mode | f (Hz) | ζ (%) |\n|---|---|---|");
    for (i, m) in s.modes().iter().enumerate() {
        println!(
            "| {} | {:.4} | {:.3} |",
            i + 1,
            m.frequency,
            100.0 * m.damping
        );
    }
    let (lowest, _) = boom_model::structure::smallest_eigen(&s.stiffness);
    let (lowest_joint, _) = boom_model::structure::smallest_eigen(&s.joint_stiffness);
    println!(
        "\nSmallest eigenvalue of K + K_g: {lowest:.4e} N·m/rad (of K alone: {lowest_joint:.4e})"
    );
    println!(
        "K_g diagonal (N·m/rad): {}",
        s.gravity_stiffness
            .iter()
            .map(|x| format!("{x:.4e}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
}

/// The self-weight with the full line and of the sections only (for information).
fn print_self_weight(defaults: &BoomParams, chain: &Chain) {
    for (name, p) in [
        ("full line", defaults.clone()),
        (
            "sections only",
            BoomParams {
                line_mass: 0.0,
                ..defaults.clone()
            },
        ),
    ] {
        let st = Structure::new(&p, chain).expect("defaults");
        let [theta, joint, moment] = st.self_weight(chain, &p.section_masses());
        println!("\nSelf-weight, {name} (for information):\n");
        println!("| joint | 2 | 3 | 4 | 5 | 6 | 7 |\n|---|---|---|---|---|---|---|");
        let row = |v: &[f64; DOF], f: &dyn Fn(f64) -> String| {
            v.iter().map(|x| f(*x)).collect::<Vec<_>>().join(" | ")
        };
        println!(
            "| gravity moment (kN·m) | {} |",
            row(&moment, &|x| format!("{:.1}", x / 1e3))
        );
        println!(
            "| joint rotation M/k (deg) | {} |",
            row(&joint, &|x| format!("{:.3}", x.to_degrees()))
        );
        println!(
            "| section rotation (deg) | {} |",
            row(&theta, &|x| format!("{:.3}", x.to_degrees()))
        );
    }
}

/// The largest half-widths under the reference load for each coupling.
fn print_reference_bounds(defaults: &BoomParams, literal: &BoomParams) {
    println!("\n## Max half-width over 60 s, Fr = 1 kN at every bend (straight down), Fm = 0, corr_time 2 s, comm step 0.01 s\n");
    println!("| case | θ2 | θ3 | θ4 | θ5 | θ6 | θ7 (deg) | tip (m) |");
    println!("|---|---|---|---|---|---|---|---|");
    for (name, p) in [
        ("default, joint, corr_cross 0", defaults.clone()),
        (
            "default, joint, corr_cross 0.9",
            BoomParams {
                corr_cross: 0.9,
                ..defaults.clone()
            },
        ),
        (
            "default, independent",
            BoomParams {
                coupling: Coupling::Independent,
                ..defaults.clone()
            },
        ),
        ("literal (paper-literal)", literal.clone()),
    ] {
        let (t, tip) = max_half_widths(&p, 0.01, 60.0);
        let cells: Vec<String> = t[1..].iter().map(|x| format!("{x:.4}")).collect();
        println!("| {name} | {} | {tip:.4} |", cells.join(" | "));
    }
}

/// The held-input bound of the tip against the communication step.
fn print_step_dependence(defaults: &BoomParams) {
    println!(
        "\n## Held-input bound against the communication step (tip, max over 60 s, default)\n"
    );
    println!("| comm step (s) | tip half-width (m) | relative to 0.001 s |");
    println!("|---|---|---|");
    let reference = max_half_widths(defaults, 0.001, 60.0).1;
    for comm in [0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001] {
        let tip = max_half_widths(defaults, comm, 60.0).1;
        println!(
            "| {comm} | {tip:.5} | {:+.2} % |",
            100.0 * (tip / reference - 1.0)
        );
    }
}
