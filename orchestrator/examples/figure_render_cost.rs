//! What rendering a figure's SVG as PNG costs (the study's figures go through
//! [`orchestrator::plot::svg_to_png`]): the mean wall time of five renderings of each SVG
//! given, after one that loads the fonts.
//!
//! `cargo run --release -p orchestrator --example figure_render_cost -- results/default-study/*.svg`

fn main() -> Result<(), Box<dyn std::error::Error>> {
    const REPEATS: u32 = 5;
    let mut total = 0.0;
    for path in std::env::args().skip(1) {
        let svg = std::fs::read_to_string(&path).map_err(|e| format!("{path}: {e}"))?;
        orchestrator::plot::svg_to_png(&svg)?;
        let start = std::time::Instant::now();
        for _ in 0..REPEATS {
            orchestrator::plot::svg_to_png(&svg)?;
        }
        let each = start.elapsed().as_secs_f64() / f64::from(REPEATS);
        total += each;
        println!("{path}: {:.1} ms", each * 1e3);
    }
    println!("total: {:.1} ms", total * 1e3);
    Ok(())
}
