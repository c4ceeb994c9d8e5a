//! The per-stroke bound against independent references: every sequence of a coarse grid
//! of stroke parameters simulated whole (brute force), random stroke sequences, the box's
//! fixed-parameter loads, and its own attaining histories run through the Boom's stepping.
//! The library path, and every steady history through the Boom FMU of the shipped system.

use boom_model::impulse::held_response;
use boom_model::params::BoomParams;
use boom_model::simulation::{BendInputs, BoomSimulation};
use boom_model::steady::{steady_midpoint, PeriodicInputs};
use boom_model::{BENDS, DOF};
use cosim::master::{Algorithm, RunOptions};
use orchestrator::per_stroke::attained::{rest_history, steady_history};
use orchestrator::per_stroke::{compute, steady_tip, Attained, PerStroke, Setup, Varying};
use pipeline_force_model::params::PipelineParams;
use pipeline_force_model::section::plug_force;
use rand::{Rng, SeedableRng};
mod common;

fn setup(density: bool) -> Setup {
    Setup::new(
        BoomParams::defaults(),
        PipelineParams::defaults(),
        Varying { density },
    )
    .unwrap()
}

fn run(stop: f64) -> RunOptions {
    RunOptions {
        start: 0.0,
        stop,
        step: 0.01,
        algorithm: Algorithm::Jacobi,
    }
}

/// The force directions of the shipped boom's six bends.
fn directions(setup: &Setup) -> [[f64; 2]; BENDS] {
    setup.directions.as_slice().try_into().expect("six bends")
}

/// A force history of the shipped boom's six bends as arrays.
fn arrays(history: &[Vec<f64>]) -> Vec<[f64; BENDS]> {
    history
        .iter()
        .map(|f| f.as_slice().try_into().expect("six bends"))
        .collect()
}

/// The forces (N) of a stroke with parameters (t_c, s, ρ) and mean flow q̄ (m³/s) at t.
fn forces(setup: &Setup, (tc, s, rho): (f64, f64, f64), flow: f64, t: f64) -> [f64; BENDS] {
    let rate = setup.pf.pump.at(tc, s).flow_rate_derivative(t);
    std::array::from_fn(|b| plug_force(rho, flow, setup.pf.pipe.length[b], rate))
}

/// The Boom's run (the FMU's own stepping, bounds off) from rest under held forces along
/// the pose's axes: every output (rods rad, tip m) at t_1 .. t_N.
fn simulate(setup: &Setup, step: f64, history: &[[f64; BENDS]]) -> Vec<[f64; DOF + 1]> {
    let mut sim = BoomSimulation::new(BoomParams {
        bounds_enabled: false,
        ..setup.boom.clone()
    })
    .unwrap();
    history
        .iter()
        .enumerate()
        .map(|(k, f)| {
            let inputs = BendInputs {
                mid: *f,
                directions: directions(setup),
                ..BendInputs::zero()
            };
            sim.step(k as f64 * step, step, &inputs).unwrap();
            let o = sim.outputs();
            std::array::from_fn(|i| {
                if i < DOF {
                    o.theta_mid[i + 1].to_radians()
                } else {
                    o.tip_mid
                }
            })
        })
        .collect()
}

/// The tip (m) or a rod (deg) as the bound reports it, from a simulated output (rad, m).
fn reported(o: usize, x: f64) -> f64 {
    if o < DOF {
        x.to_degrees()
    } else {
        x
    }
}

/// The response of output `o` (as reported) at the end of the attaining history `e` from
/// rest, stepped as the FMU steps.
fn rest_response(setup: &Setup, r: &RunOptions, e: &Attained, o: usize) -> f64 {
    let history: Vec<[f64; BENDS]> = rest_history(setup, r, e)
        .iter()
        .take(e.index)
        .map(|(_, f)| f.as_slice().try_into().expect("six bends"))
        .collect();
    reported(o, simulate(setup, r.step, &history)[e.index - 1][o])
}

/// Asserts that the response `y` to the history attaining `e`, one of the bound's `ends`,
/// meets it to 1e-9 of the bound's half-width.
fn assert_attains(y: f64, e: &Attained, ends: &[Attained; 2], what: &str) {
    let half = 0.5 * (ends[1].value - ends[0].value);
    assert!(
        (y - e.value).abs() <= 1e-9 * half,
        "{what}: {y} against {}",
        e.value
    );
}

/// The bound's output index of its quantity k (the tip first, then rods 2..7).
fn output_of(k: usize) -> usize {
    if k == 0 {
        DOF
    } else {
        k - 1
    }
}

/// Four strokes from rest, a coarse grid of each stroke's parameters (3 changeover times ×
/// 2 stalls) and the run's ρ q̄ at either end of its box: the largest and smallest response
/// over all 2 × 6⁴ sequences, each simulated whole, equal the separable formula (the sum
/// over the strokes of each stroke's extreme over the grid, each stroke's contribution from
/// the Boom's held response) at every time, to rounding; and the per-stroke bound over the
/// whole box contains every one of them.
#[test]
fn brute_force_over_every_sequence_of_a_coarse_grid_is_the_separable_formula() {
    let s = setup(false);
    let period = s.pf.pump.stroke_period;
    let stop = 4.0 * period;
    let r = run(stop);
    let steps = (stop / r.step).round() as usize;
    let grid: Vec<(f64, f64)> = [0.2, 0.25, 0.3]
        .iter()
        .flat_map(|&tc| [0.8, 1.0].map(|st| (tc, st)))
        .collect();
    let u = s.pf.uncertain;
    let runs = [
        (u.density.lower, u.flow.lower),
        (u.density.upper, u.flow.upper),
    ];
    let stroke_of = |n: usize| ((n as f64 * r.step) / period + 1e-9).floor() as usize;
    // brute force: every sequence, simulated whole
    let mut brute = vec![[(f64::INFINITY, f64::NEG_INFINITY); DOF + 1]; steps];
    let mut sequences = 0;
    for &(rho, flow) in &runs {
        for code in 0..grid.len().pow(4) {
            let choice: Vec<(f64, f64)> = (0..4)
                .map(|k| grid[(code / grid.len().pow(k as u32)) % grid.len()])
                .collect();
            let history: Vec<[f64; BENDS]> = (0..steps)
                .map(|n| {
                    let (tc, st) = choice[stroke_of(n).min(3)];
                    forces(&s, (tc, st, rho), flow, n as f64 * r.step)
                })
                .collect();
            for (n, y) in simulate(&s, r.step, &history).iter().enumerate() {
                for o in 0..=DOF {
                    brute[n][o].0 = brute[n][o].0.min(y[o]);
                    brute[n][o].1 = brute[n][o].1.max(y[o]);
                }
            }
            sequences += 1;
        }
    }
    assert_eq!(sequences, 2 * 1296);
    // the separable formula: Σ over strokes of each stroke's grid extreme, via h
    let h = held_response(&s.boom, r.step, &directions(&s), &s.pf.pipe.length, steps).unwrap();
    let mut largest = [0.0_f64; DOF + 1];
    let mut worst = [0.0_f64; DOF + 1];
    for n in 1..=steps {
        for o in 0..=DOF {
            let mut sums = [f64::INFINITY, f64::NEG_INFINITY];
            for &(rho, flow) in &runs {
                let (mut lo, mut hi) = (0.0, 0.0);
                for k in 0..4 {
                    let contributions = grid.iter().map(|&(tc, st)| {
                        let pump = s.pf.pump.at(tc, st);
                        (0..n)
                            .filter(|&m| stroke_of(m) == k)
                            .map(|m| {
                                -rho * flow
                                    * h[n - m - 1][o]
                                    * pump.flow_rate_derivative(m as f64 * r.step)
                            })
                            .sum::<f64>()
                    });
                    let (a, b) = contributions
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), c| {
                            (a.min(c), b.max(c))
                        });
                    lo += a;
                    hi += b;
                }
                sums = [sums[0].min(lo), sums[1].max(hi)];
            }
            let (b_lo, b_hi) = brute[n - 1][o];
            largest[o] = largest[o].max(b_hi.abs()).max(b_lo.abs());
            worst[o] = worst[o]
                .max((sums[0] - b_lo).abs())
                .max((sums[1] - b_hi).abs());
        }
    }
    println!(
        "brute force against the separable formula: at most {:.1e} of the largest response",
        (0..=DOF).map(|o| worst[o] / largest[o]).fold(0.0, f64::max)
    );
    for o in 0..=DOF {
        assert!(largest[o] > 0.0);
        assert!(
            worst[o] <= 1e-9 * largest[o],
            "output {o}: brute force and the separable formula differ by {:e} of {:e}",
            worst[o],
            largest[o]
        );
    }
    // the bound over the whole box contains every sequence of the grid, and the grid comes
    // near it (the grid is coarse in the changeover time: within a few per cent)
    let b = compute(&s, &r, 0.01, 1).unwrap();
    for (k, q) in b.quantities.iter().enumerate() {
        let o = output_of(k);
        let lo = brute.iter().map(|x| x[o].0).fold(f64::INFINITY, f64::min);
        let hi = brute
            .iter()
            .map(|x| x[o].1)
            .fold(f64::NEG_INFINITY, f64::max);
        let (lo, hi) = (reported(o, lo), reported(o, hi));
        let tol = 1e-12 * hi.abs().max(lo.abs());
        assert!(
            q.rest[0].value <= lo + tol && q.rest[1].value >= hi - tol,
            "{}",
            q.name
        );
        assert!(
            q.rest[1].value <= 1.1 * hi && q.rest[0].value >= 1.1 * lo,
            "{}",
            q.name
        );
    }
}

/// 10 000 random pump histories (every stroke's changeover time and stall drawn in their
/// ranges, the run's density and flow too), the box's own fixed-parameter loads and the
/// bound's attaining histories: none leaves the bound, from rest and in steady pumping, and
/// the attaining ones meet it (every quantity's, from rest and in steady pumping).
#[test]
fn random_histories_stay_inside_and_the_attaining_ones_meet_the_bound() {
    let s = setup(false);
    let r = run(30.0);
    let b = compute(&s, &r, 0.01, 2).unwrap();
    let steps = 3000;
    let period = s.pf.pump.stroke_period;
    let u = s.pf.uncertain;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(32);
    let h = held_response(&s.boom, r.step, &directions(&s), &s.pf.pipe.length, steps).unwrap();
    // each stroke's points (the last 0.3 s of it) on the grid
    let stroke_of = |m: usize| ((m as f64 * r.step) / period + 1e-9).floor() as usize;
    let loading: Vec<usize> = (0..steps)
        .filter(|&m| {
            s.pf.pump
                .at(0.3, 1.0)
                .flow_rate_derivative(m as f64 * r.step)
                != 0.0
        })
        .collect();
    let draw = |rng: &mut rand_chacha::ChaCha8Rng| {
        (
            rng.gen_range(s.pf.pump.changeover.lower..=s.pf.pump.changeover.upper),
            rng.gen_range(s.pf.pump.flow_stall.lower..=s.pf.pump.flow_stall.upper),
        )
    };
    let tip = &b.quantities[0];
    let (lo, hi) = (tip.rest[0].value, tip.rest[1].value);
    let mut reach: f64 = 0.0;
    for sequence in 0..10_000 {
        let rho = rng.gen_range(u.density.lower..=u.density.upper);
        let flow = rng.gen_range(u.flow.lower..=u.flow.upper);
        let strokes: Vec<(f64, f64)> = (0..15).map(|_| draw(&mut rng)).collect();
        let x: Vec<(usize, f64)> = loading
            .iter()
            .map(|&m| {
                let (tc, st) = strokes[stroke_of(m)];
                (
                    m,
                    -rho * flow * s.pf.pump.at(tc, st).flow_rate_derivative(m as f64 * r.step),
                )
            })
            .collect();
        // the tip at every tenth point and where the bound is reached
        let times = (1..=steps)
            .step_by(if sequence < 100 { 1 } else { 10 })
            .chain([tip.rest[0].index, tip.rest[1].index]);
        for n in times {
            let y: f64 = x
                .iter()
                .filter(|(m, _)| *m < n)
                .map(|(m, v)| h[n - m - 1][DOF] * v)
                .sum();
            assert!(
                y <= hi + 1e-12 && y >= lo - 1e-12,
                "sequence {sequence}: tip {y} at t = {} outside [{lo}, {hi}]",
                n as f64 * r.step
            );
            reach = reach.max(y / hi).max(y / lo);
        }
    }
    // random sequences do not come near the worst: each stroke would have to pick its own
    println!("random histories from rest reach {reach:.3} of the tip's bound");
    assert!(reach < 0.95 && reach > 0.3, "{reach}");
    // the box's fixed-parameter loads (its ends, the changeover at 11 values), from rest and
    // in steady pumping (the periodic state, computed independently of the stroke sums)
    let (n, step) = b.period_steps;
    for rho in u.density.ends() {
        for flow in u.flow.ends() {
            for tc in (0..11).map(|k| 0.2 + 0.01 * k as f64) {
                for st in s.pf.pump.flow_stall.ends() {
                    let history: Vec<[f64; BENDS]> = (0..steps)
                        .map(|m| forces(&s, (tc, st, rho), flow, m as f64 * r.step))
                        .collect();
                    let y = simulate(&s, r.step, &history);
                    let period_forces: Vec<[f64; BENDS]> = (0..n)
                        .map(|k| forces(&s, (tc, st, rho), flow, k as f64 * step))
                        .collect();
                    let periodic = steady_midpoint(
                        &s.boom,
                        &PeriodicInputs {
                            step,
                            mid: period_forces.clone(),
                            radius: vec![[0.0; BENDS]; n],
                            directions: directions(&s),
                        },
                    )
                    .unwrap();
                    for (k, q) in b.quantities.iter().enumerate() {
                        let o = output_of(k);
                        let tol = 1e-9 * q.rest[1].value.abs().max(q.steady[1].value.abs());
                        for v in y.iter().map(|v| reported(o, v[o])) {
                            assert!(v <= q.rest[1].value + tol && v >= q.rest[0].value - tol);
                        }
                        for v in periodic.iter().map(|v| reported(o, v[o])) {
                            assert!(
                                v <= q.steady[1].value + tol && v >= q.steady[0].value - tol,
                                "{} steady {v} outside [{}, {}]",
                                q.name,
                                q.steady[0].value,
                                q.steady[1].value
                            );
                        }
                    }
                }
            }
        }
    }
    // the attaining histories, stepped as the FMU steps: from rest for every quantity, in
    // steady pumping for the tip (all summed strokes, oldest first)
    for (k, q) in b.quantities.iter().enumerate() {
        let o = output_of(k);
        for (end, e) in q.rest.iter().enumerate() {
            let y = rest_response(&s, &r, e, o);
            assert_attains(y, e, &q.rest, &format!("{} from rest, end {end}", q.name));
        }
    }
    for (k, q) in b.quantities.iter().enumerate() {
        let o = output_of(k);
        let e = &q.steady[1];
        let y = reported(
            o,
            simulate(&s, step, &arrays(&steady_history(&s, &b, e)))
                .last()
                .unwrap()[o],
        );
        assert_attains(y, e, &q.steady, &format!("{} steady", q.name));
    }
    let e = &tip.steady[1];
    let history = steady_history(&s, &b, e);
    // and 10 000 random sequences over all the summed strokes, at the bound's phase: each
    // stroke's parameters drawn from 512 random points of the box (their rates computed once)
    let h = held_response(
        &s.boom,
        step,
        &directions(&s),
        &s.pf.pipe.length,
        history.len() + 1,
    )
    .unwrap();
    let phase_times: Vec<f64> = (0..n).map(|k| k as f64 * step).collect();
    let points: Vec<usize> = (0..n)
        .filter(|&k| s.pf.pump.at(0.3, 1.0).flow_rate_derivative(phase_times[k]) != 0.0)
        .collect();
    let pool: Vec<Vec<f64>> = (0..512)
        .map(|_| {
            let (tc, st) = draw(&mut rng);
            let pump = s.pf.pump.at(tc, st);
            points
                .iter()
                .map(|&k| pump.flow_rate_derivative(phase_times[k]))
                .collect()
        })
        .collect();
    let end = history.len();
    for sequence in 0..10_000 {
        let rho = rng.gen_range(u.density.lower..=u.density.upper);
        let flow = rng.gen_range(u.flow.lower..=u.flow.upper);
        let mut y = 0.0;
        for j in 0..b.strokes_summed {
            let rates = &pool[rng.gen_range(0..pool.len())];
            let start = (b.strokes_summed - 1 - j) * n;
            for (&k, rate) in points.iter().zip(rates) {
                let m = start + k;
                if m < end {
                    y += -rho * flow * h[end - m - 1][DOF] * rate;
                }
            }
        }
        assert!(
            y <= e.value + 1e-12 && y >= tip.steady[0].value - 1e-12,
            "sequence {sequence}: {y} outside [{}, {}]",
            tip.steady[0].value,
            e.value
        );
    }
}

/// The density per stroke widens the set: its bound contains the default's, its steady tip
/// is the envelope's `steady_tip`, and with the density a point of its range the two agree.
#[test]
fn the_density_per_stroke_contains_the_default() {
    let r = run(12.0);
    let default = compute(&setup(false), &r, 0.01, 2).unwrap();
    let with = compute(&setup(true), &r, 0.01, 2).unwrap();
    for (a, b) in default.quantities.iter().zip(&with.quantities) {
        for (x, y) in [(&a.rest, &b.rest), (&a.steady, &b.steady)] {
            assert!(y[0].value <= x[0].value + 1e-12 && y[1].value >= x[1].value - 1e-12);
        }
    }
    let tip = steady_tip(&setup(true), 0.01).unwrap();
    assert!((tip[1] - with.quantities[0].steady[1].value).abs() <= 1e-12 * tip[1].abs());
    let point = |density: bool| {
        let mut pf = PipelineParams::defaults();
        pf.uncertain.density.lower = 2400.0;
        pf.uncertain.density.upper = 2400.0;
        Setup::new(BoomParams::defaults(), pf, Varying { density }).unwrap()
    };
    let (a, b): (PerStroke, PerStroke) = (
        compute(&point(false), &r, 0.01, 2).unwrap(),
        compute(&point(true), &r, 0.01, 2).unwrap(),
    );
    for (x, y) in a.quantities.iter().zip(&b.quantities) {
        let scale = x.steady[1].value.abs();
        assert!((x.rest[1].value - y.rest[1].value).abs() <= 1e-12 * scale);
        assert!((x.steady[0].value - y.steady[0].value).abs() <= 1e-12 * scale);
    }
}

/// Names that would not give a separable bound are refused, each with its reason; `none`
/// is no per-stroke bound.
#[test]
fn inseparable_choices_are_refused_by_name() {
    assert_eq!(Varying::parse("none").unwrap(), None);
    assert_eq!(
        Varying::parse("changeover_time, flow_stall").unwrap(),
        Some(Varying { density: false })
    );
    assert_eq!(
        Varying::parse("density,changeover_time,flow_stall").unwrap(),
        Some(Varying { density: true })
    );
    for (names, want) in [
        (
            "changeover_time,flow_stall,flow",
            "a flow that changes between strokes",
        ),
        ("changeover_time", "vary per stroke together"),
        ("density", "vary per stroke together"),
        (
            "changeover_time,flow_stall,friction",
            "does not enter the section load",
        ),
        (
            "changeover_time,flow_stall,stroke_period",
            "not a range of the PipelineForce",
        ),
    ] {
        let e = Varying::parse(names).unwrap_err().to_string();
        assert!(e.contains(want), "{names}: {e}");
    }
    let mut table = PipelineParams::defaults();
    table.force_table = "forces.csv".into();
    let e = Setup::new(BoomParams::defaults(), table, Varying { density: false }).unwrap_err();
    assert!(e.to_string().contains("force table"), "{e}");
}

/// A stroke period that is no whole number of communication steps (2.205 s on 10 ms: the
/// strokes fall on the grid at two phases from rest, the steady period is cut into 221 steps
/// of 2.205/221 s): the attaining histories still meet the bound, stepped as the FMU steps.
#[test]
fn a_stroke_off_the_grid_is_bounded_and_attained() {
    let mut pf = PipelineParams::defaults();
    pf.pump.stroke_period = 2.205;
    let s = Setup::new(BoomParams::defaults(), pf, Varying { density: false }).unwrap();
    let r = run(12.0);
    let b = compute(&s, &r, 0.01, 2).unwrap();
    assert_eq!(b.period_steps.0, 221);
    for (k, q) in b.quantities.iter().enumerate().take(3) {
        let o = output_of(k);
        for e in &q.rest {
            assert_attains(rest_response(&s, &r, e, o), e, &q.rest, &q.name);
        }
    }
    let tip = &b.quantities[0];
    let e = &tip.steady[0];
    let y = simulate(&s, b.period_steps.1, &arrays(&steady_history(&s, &b, e)))
        .last()
        .unwrap()[DOF];
    assert_attains(y, e, &tip.steady, "tip steady, off the grid");
}

/// Through the FMUs of the shipped system, every quantity's steady attaining history (all
/// 2140 strokes, some 470 000 steps of the Boom FMU), not only the tip's that every study
/// replays: each meets its bound to 1e-9 of the half-width.
#[test]
fn every_steady_history_attains_its_bound_through_the_boom_fmu() {
    use orchestrator::per_stroke::attained::replay_steady;
    let opened = cosim::system::open_system(&common::ssp()).unwrap();
    let mut cache = cosim::fmu_cache::FmuCache::default();
    cache.preload(&opened.spec).unwrap();
    let s = Setup::of_study(&opened.spec, &cache, &[], Varying { density: false }).unwrap();
    let b = compute(&s, &run(6.0), 0.01, 2).unwrap();
    let mut worst: f64 = 0.0;
    for q in &b.quantities {
        let r = replay_steady(&opened.spec, &cache, &[], &s, &b, q).unwrap();
        worst = worst.max(r.relative_error);
        assert!(r.steps > 2139 * 220, "{}: {} steps", q.name, r.steps);
        assert!(
            r.relative_error <= 1e-9,
            "{}: FMU {} against {} ({:e})",
            q.name,
            r.response,
            r.bound,
            r.relative_error
        );
    }
    println!("steady histories through the Boom FMU: at most {worst:.1e} of the half-width");
}
