//! The study's uncertainty budget: every entry equals a separate study run with its
//! settings (the other sources off), whose own figures come from its main bounds run and
//! steady state; collapsing every range without the allowance leaves the midpoint alone;
//! a wider changeover-time range widens the bound.

mod common;
use common::{ssp, succeeds};
use std::collections::BTreeMap;

/// budget.csv by case id: (settings, the numeric cells from zeta1 to the steady rods).
type Budget = BTreeMap<String, (String, Vec<String>)>;

fn budget(dir: &std::path::Path) -> Budget {
    let text = std::fs::read_to_string(dir.join("budget.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let last = header.iter().position(|h| *h == "share_rest").unwrap();
    lines
        .map(|l| {
            // the label (last, quoted) may hold commas: only the cells before it are read
            let cells: Vec<&str> = l.split(',').collect();
            (
                cells[0].to_string(),
                (
                    cells[1].to_string(),
                    cells[2..last].iter().map(|c| c.to_string()).collect(),
                ),
            )
        })
        .collect()
}

fn study(out: &std::path::Path, extra: &[String]) -> Budget {
    let ssp = ssp();
    let mut args: Vec<String> = [
        "study",
        ssp.to_str().unwrap(),
        "--samples",
        "2",
        "--stop-time",
        "6",
        "--jobs",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]
    .map(String::from)
    .to_vec();
    args.extend(extra.iter().cloned());
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    succeeds(&refs);
    budget(out)
}

fn number(cells: &[String], i: usize) -> f64 {
    cells[i].parse().unwrap()
}

#[test]
fn every_budget_entry_equals_a_separate_study_with_its_settings() {
    let dir = tempfile::tempdir().unwrap();
    let main = study(&dir.path().join("main"), &[]);
    assert_eq!(main.len(), 14, "{:?}", main.keys());
    for (id, (settings, cells)) in &main {
        if id == "everything" {
            continue;
        }
        let params: Vec<String> = settings
            .split(';')
            .flat_map(|s| ["--param".to_string(), s.to_string()])
            .collect();
        let separate = study(&dir.path().join(id.replace(':', "_")), &params);
        let (_, own) = &separate["everything"];
        assert_eq!(
            own, cells,
            "{id}: the budget entry against a study with {settings}"
        );
    }
    // the midpoint alone has no half-width; the sources are each below everything
    let (_, mid) = &main["midpoint"];
    assert_eq!(number(mid, 3), 0.0, "rest tip half-width");
    let (_, all) = &main["everything"];
    let hw = |c: &[String]| number(c, 3);
    for id in [
        "allowance",
        "physical",
        "range:changeover_time",
        "range:density",
    ] {
        assert!(hw(&main[id].1) > 0.0 && hw(&main[id].1) <= hw(all), "{id}");
    }
    // the damping halved widens the steady bound, doubled narrows it
    let steady = |c: &[String]| number(c, 11);
    assert!(steady(&main["damping:0.5"].1) > steady(all));
    assert!(steady(&main["damping:2"].1) < steady(all));
    let zeta = |id: &str| number(&main[id].1, 0);
    assert!((zeta("damping:0.5") / zeta("everything") - 0.5).abs() < 0.01);
    assert!((zeta("damping:2") / zeta("everything") - 2.0).abs() < 0.02);
}

#[test]
fn a_wider_changeover_range_widens_the_bound_and_no_source_leaves_the_midpoint() {
    let dir = tempfile::tempdir().unwrap();
    let set = |pairs: &[(&str, &str)]| -> Vec<String> {
        pairs
            .iter()
            .flat_map(|(n, v)| ["--param".to_string(), format!("pf.{n}={v}")])
            .collect()
    };
    let narrow = study(
        &dir.path().join("narrow"),
        &set(&[
            ("changeover_time_lower", "0.24"),
            ("changeover_time_upper", "0.26"),
        ]),
    );
    let wide = study(&dir.path().join("wide"), &[]);
    for id in ["physical", "everything"] {
        let (a, b) = (&narrow[id].1, &wide[id].1);
        // rest and steady tip half-widths
        for i in [3, 11] {
            assert!(
                number(b, i) > number(a, i),
                "{id}, column {i}: {} vs {}",
                number(b, i),
                number(a, i)
            );
        }
    }
    // every range collapsed and no allowance: half-width 0, the bound is the midpoint
    let none = study(
        &dir.path().join("none"),
        &set(&[
            ("radius_floor", "0"),
            ("density_lower", "2400"),
            ("density_upper", "2400"),
            ("flow_lower", "60"),
            ("flow_upper", "60"),
            ("changeover_time_lower", "0.25"),
            ("changeover_time_upper", "0.25"),
            ("flow_stall_lower", "0.9"),
            ("flow_stall_upper", "0.9"),
        ]),
    );
    let (_, c) = &none["everything"];
    assert_eq!(number(c, 3), 0.0, "rest half-width");
    assert_eq!(number(c, 11), 0.0, "steady half-width");
    // the tip bound is the midpoint's excursion
    assert_eq!(number(c, 1).abs().max(number(c, 2).abs()), number(c, 4));
}
