//! The bound over the typical structure box for every quantity the study reports, timed:
//! `cargo run --release -p orchestrator --example structure_cost -- [SYSTEM]` (default: the
//! packed `target/systems/boom-pumping.ssp`; run `scripts/package.sh` first).
//!
//! Per quantity (θ and offsets of rods 2..7 and the tip from rest over 30 s; rods 2..7 and
//! the tip in steady pumping), its largest upper and smallest lower bound over the box
//! (stiffness ×0.9–1.1, damping ×0.5–2, line concrete 2350–2450 kg/m³), searched one after
//! side by side on every core with the evaluations shared, and beside it the nominal structure's (every
//! scale 1, 2400 kg/m³ in the line and in the load); then the
//! structures computed, their cost and the whole time.
use boom_model::uncertain::{SearchOptions, StructureBox, STIFFNESS};

/// The six-section box's damping scale and density indices.
const DAMPING: usize = boom_model::DOF + 1;
const DENSITY: usize = boom_model::DOF + 2;
use cosim::fmu_cache::FmuCache;
use orchestrator::structure::{searched_quantities, Objective, Regime, Subject};
use orchestrator::study::default_run;

fn main() {
    let ssp = std::env::args()
        .nth(1)
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| {
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../target/systems/boom-pumping.ssp")
        });
    let opened = cosim::system::open_system(&ssp).expect("the system");
    let overrides = cosim::system::overrides(&opened, &[], &[]).expect("its settings");
    let mut cache = FmuCache::default();
    cache.preload(&opened.spec).expect("its FMUs");
    let structures = StructureBox {
        stiffness_scale: (0.9, 1.1),
        damping_scale: (0.5, 2.0),
        line_density: (2350.0, 2450.0),
        ..StructureBox::known(2400.0)
    };
    let started = std::time::Instant::now();
    let s = Subject::new(
        &opened.spec,
        &cache,
        &overrides,
        default_run(&opened.spec, None, None),
        structures.clone(),
    )
    .expect("the subject");
    let nominal = s
        .bounds(&StructureBox::known(2400.0).midpoint())
        .expect("the nominal structure");
    let wanted = searched_quantities(6);
    println!("| quantity | lower over the box | upper over the box | nominal structure | worst upper at (stiffness, damping, density) | evaluations |");
    println!("|---|---|---|---|---|---|");
    let options = SearchOptions::default();
    let jobs = std::thread::available_parallelism().map_or(1, |n| n.get());
    let objectives: Vec<Objective> = wanted
        .iter()
        .flat_map(|q| [q.objective(true), q.objective(false)])
        .collect();
    let outcomes = s
        .search_many(&options, &objectives, jobs)
        .expect("the searches");
    for (q, pair) in wanted.iter().zip(outcomes.chunks(2)) {
        let (upper, lower) = (&pair[0], &pair[1]);
        let (lo, hi) = (
            -q.objective(false).of(&nominal),
            q.objective(true).of(&nominal),
        );
        let (w, unit) = (upper.best.clone(), q.unit);
        let regime = match q.regime {
            Regime::Rest => "from rest",
            Regime::Steady => "steady",
        };
        println!(
            "| {} {regime} | {:.4} {unit} | {:.4} {unit} | [{lo:.4}, {hi:.4}] {unit} | ({:.3}, {:.3}, {:.0}) | {} + {} |",
            q.name,
            -lower.value,
            upper.value,
            w[STIFFNESS],
            w[DAMPING],
            w[DENSITY],
            upper.evaluations(),
            lower.evaluations()
        );
    }
    let seconds = started.elapsed().as_secs_f64();
    let (rest, steady) = s.evaluations();
    println!(
        "\n{rest} bounds runs from rest and {steady} steady states in {seconds:.1} s on {jobs} threads, {} searches",
        2 * wanted.len()
    );
}
