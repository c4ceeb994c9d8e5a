//! Prints what keeps each SVG figure given from printing well (texts cut at the view box's
//! edge, text below 7 pt at the report's print width) and exits 1 if any:
//! `cargo run --release -p orchestrator --example figure_layout -- results/default-study/*.svg`.

fn main() {
    let mut bad = false;
    for path in std::env::args().skip(1) {
        let svg = match std::fs::read_to_string(&path) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("{path}: {e}");
                std::process::exit(2);
            }
        };
        match orchestrator::plot::layout_problems(&svg) {
            Ok(problems) if problems.is_empty() => println!("{path}: every text inside, legible"),
            Ok(problems) => {
                bad = true;
                for p in problems {
                    println!("{path}: {p}");
                }
            }
            Err(e) => {
                eprintln!("{path}: {e}");
                std::process::exit(2);
            }
        }
    }
    std::process::exit(i32::from(bad));
}
