"""Booms of 3 to 7 sections from one library per platform: the model descriptions for each
section count are what scripts/section_descriptions.py generates from the six-section ones
(and are valid FMI 2.0 and 3.0); a truck of N = 3..7 sections packaged by `boomsim package`
passes fmpy's validation, runs in fmpy, and its first mode seen from outside (a free decay
after a pulse) is the FMU's own modal figure to 0.5 %; its FMI 2.0 and 3.0 systems give the
same numbers in `boomsim run`; an FMU state restores its run; its documentation says its
tables are the six-section boom's; the shipped illustrative trucks are the derivation their
comments state; the study of each passes containment, attainment and validity with its
tables and figures per joint, and the envelope takes its joints."""
import csv
import math
import re
import subprocess
import sys
import tomllib
import xml.etree.ElementTree as ET
import zipfile

import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import ROOT, Instance, boomsim
from test_boom_modes import free_decay

sys.path.insert(0, str(ROOT / "scripts"))
from illustrative_boom import boom_text, scaled  # noqa: E402

SCRIPT = ROOT / "scripts" / "section_descriptions.py"
PAPER = ROOT / "booms" / "paper-53m.toml"
ILLUSTRATIVE = {4: ("illustrative-4-section-28m.toml", 28.0), 5: ("illustrative-5-section-42m.toml", 42.0)}
# the test's own trucks of 3 and 7 sections, by the illustrative rule (the seven-section
# one's working pose puts its tip 3 m below the ground plane of the turret base)
DERIVED = {3: 20.0, 7: 62.0}


def test_the_section_descriptions_are_what_the_script_generates():
    r = subprocess.run([sys.executable, str(SCRIPT), "--check"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


@pytest.mark.parametrize("n", [3, 4, 5, 7])
@pytest.mark.parametrize("name", ["Boom", "PipelineForce"])
def test_a_section_description_sizes_every_array_for_its_sections(name, n):
    """Joint and rod arrays N + 1 elements, bend arrays N, modes N; element k keeps the
    six-section file's value reference (first + k - first index); its own guid; valid in
    fmpy in both versions."""
    six = ET.parse(ROOT / "modelDescription" / f"{name}.xml").getroot()
    path = ROOT / "modelDescription" / "sections" / f"{name}-{n}.xml"
    mine = ET.parse(path).getroot()
    assert mine.get("guid") != six.get("guid")

    def arrays(root):
        out = {}
        for sv in root.iter("ScalarVariable"):
            base, _, k = sv.get("name").partition("[")
            if k:
                out.setdefault(base, []).append((int(k[:-1]), int(sv.get("valueReference"))))
        return out

    six_arrays, my_arrays = arrays(six), arrays(mine)
    assert six_arrays.keys() == my_arrays.keys()
    for base, elements in six_arrays.items():
        first, last = elements[0][0], elements[-1][0]
        want_last = {7: n + 1, 6: n}[last]
        got = my_arrays[base]
        assert [k for k, _ in got] == list(range(first, want_last + 1)), base
        assert all(vr == elements[0][1] + k - first for k, vr in got), base
    for p in (path, path.parent / "fmi3" / f"{name}-{n}.xml"):
        read_model_description(str(p), validate=True)


@pytest.mark.parametrize("n", sorted(ILLUSTRATIVE))
def test_the_illustrative_trucks_are_the_scaled_paper_boom_they_say(n):
    file, target = ILLUSTRATIVE[n]
    text = (ROOT / "booms" / file).read_text()
    assert text.startswith("# ILLUSTRATIVE, NOT A VENDOR'S DATA")
    boom = tomllib.loads(text)
    assert "ILLUSTRATIVE, not a vendor's data" in boom["note"]
    assert boom["section"] == scaled(n, target)
    assert sum(x["length"] for x in boom["section"]) == pytest.approx(target, rel=1e-12)


def boom_file(n, folder):
    if n == 6:
        return PAPER
    if n in ILLUSTRATIVE:
        return ROOT / "booms" / ILLUSTRATIVE[n][0]
    file = folder / f"derived-{n}.toml"
    file.write_text(boom_text(n, DERIVED[n], f"derived-{n}-section", f"test truck: the illustrative rule for {n} sections"))
    return file


@pytest.fixture(scope="module", params=[3, 4, 5, 6, 7])
def truck(request, tmp_path_factory):
    n = request.param
    folder = tmp_path_factory.mktemp(f"sections-{n}")
    out = folder / "package"
    r = boomsim("package", "--boom", boom_file(n, folder), "--out", out)
    assert r.returncode == 0, r.stderr
    assert f"({n} sections" in r.stdout, r.stdout
    return n, out


def test_every_fmu_of_the_truck_passes_fmpys_validation(truck):
    n, out = truck
    for fmu in ("fmu/Boom.fmu", "fmu/PipelineForce.fmu", "fmu3/Boom.fmu", "fmu3/PipelineForce.fmu"):
        assert validate_fmu(str(out / fmu)) == [], fmu
        md = read_model_description(str(out / fmu))
        names = {v.name for v in md.modelVariables}
        if md.fmiVersion == "2.0":
            assert f"F_mid[{n + 1}]" in names and f"F_mid[{n + 2}]" not in names, fmu
        page = zipfile.ZipFile(out / fmu).read("documentation/index.html").decode()
        if n != 6:
            # the shipped page's tables are the six-section boom's, and it says so first
            assert f"({n} sections) from " in page.split("<h1>")[0], fmu
        else:
            assert "Packaged by" not in page, "the paper's boom packages the shipped FMUs"


def calculated(fmu, n):
    inst = Instance(fmu)
    try:
        inst.initialize()
        return inst.get([f"mode_frequency[{i}]" for i in range(1, n + 1)])
    finally:
        inst.close()


def test_the_first_mode_seen_from_outside_is_the_fmus_to_half_a_percent(truck):
    """A pulse at the bend of joint N, free vibration: the fitted first mode against the
    FMU's mode_frequency[1] (0.5 %); the FMI 3.0 Boom reports the same modes; the modes
    are credible for the truck's size (the first between 0.1 and 1 Hz, ascending)."""
    n, out = truck
    fmu = str(out / "fmu" / "Boom.fmu")
    f = calculated(fmu, n)
    assert list(f) == sorted(f) and 0.1 < f[0] < 1.0, f
    assert 2.0 * f[0] < f[1], f
    f_measured, zeta, rms, c = free_decay(fmu, {}, (20.0, 180.0), joint=n, cutoff=math.sqrt(f[0] * f[1]))
    print(f"N = {n}: first mode {f_measured:.6f} Hz from the free decay, {f[0]:.6f} Hz the FMU's "
          f"(difference {abs(f_measured / f[0] - 1):.2e}), damping ratio {zeta:.4f}, fit rms {rms:.2e}")
    assert rms < 0.01
    assert abs(f_measured - f[0]) <= 0.005 * f[0], (f_measured, f[0])
    fmi3 = simulate_fmu(str(out / "fmu3" / "Boom.fmu"), stop_time=0.02, output=["mode_frequency"])
    assert list(fmi3["mode_frequency"][0]) == list(f)


def rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def test_the_trucks_fmi2_and_fmi3_systems_run_alike(truck, tmp_path):
    """`boomsim run` on both systems: the same numbers column by column (the FMI 3.0 arrays'
    columns count elements from 1)."""
    n, out = truck
    results = []
    for ssp in ("boom-pumping.ssp", "boom-pumping-fmi3.ssp"):
        csv_path = tmp_path / f"{ssp}.csv"
        r = boomsim("run", out / "systems" / ssp, "--stop-time", 5, "--out", csv_path)
        assert r.returncode == 0, r.stderr
        results.append(rows(csv_path))
    two, three = results
    assert f"boom.theta_upper[{n + 1}]" in two[0] and f"boom.theta_upper[{n + 2}]" not in two[0]
    assert len(two[0]) == len(three[0]) and two[1:] == three[1:]


def test_the_trucks_study_passes_containment_attainment_and_validity(truck, tmp_path):
    """`boomsim study` of the packaged truck (N ≠ 6; the paper's boom has its own study
    tests), its defaults: the verdict PASS with containment, the attained bound and the
    linear validity each PASS; every table and figure per joint 2..N+1 (the bounds per rod
    in rods.csv, not the paper's Table 8; one panel per joint; the budget's and the worst
    cases' columns); the modal table has N modes, the first the FMU's own."""
    n, out = truck
    if n == 6:
        pytest.skip("the paper's boom: tests/test_packaged_truck.py and the study's own tests")
    r = boomsim("study", out / "systems" / "boom-pumping.ssp", "--out", tmp_path / "study")
    assert r.returncode == 0, r.stderr
    report = (tmp_path / "study" / "report.md").read_text()
    assert "Verdict: **PASS**" in report, report[:600]
    for check in ("Containment: **PASS**", "Bound attained: **PASS**", "Linear validity: **PASS**"):
        assert check in report, check
    assert f"the boom: {n} sections" in report
    assert "NaN" not in report
    # the seven-section test truck's pose folds its tip 3 m below the ground plane: said,
    # and its steady state computed all the same
    assert ("below the ground plane of the turret base" in report) == (n == 7)
    assert not (tmp_path / "study" / "table8.csv").exists()
    rods = rows(tmp_path / "study" / "rods.csv")
    assert [row[0] for row in rods[1 : n + 2]] == [str(k) for k in range(1, n + 2)]
    titles = lambda name: re.findall(r">\s*([^<>]*?)\s*</text>", (tmp_path / "study" / name).read_text())
    assert [t for t in titles("figure6.svg") if t.startswith("joint ")] == [f"joint {j}" for j in range(2, n + 2)]
    assert [t for t in titles("figure5.svg") if t.startswith("bend of joint ")] == [
        f"bend of joint {j}" for j in range(2, n + 2)]
    budget = rows(tmp_path / "study" / "budget.csv")[0]
    assert f"rest_half_width_theta{n + 1}_deg" in budget and f"rest_half_width_theta{n + 2}_deg" not in budget
    table = (tmp_path / "study" / "worst_case" / f"theta_{n + 1}.csv").read_text()
    assert "time," + ",".join(f"F{j}" for j in range(2, n + 2)) + "\n" in table
    lines = report.splitlines()
    start = lines.index("| mode | frequency (Hz) | damping ratio |") + 2
    table = lines[start : next(k for k in range(start, len(lines)) if not lines[k].startswith("| "))]
    modes = [line.split("|")[2].strip() for line in table]
    assert len(modes) == n, modes
    first = float(r.stdout.split("first mode ")[1].split(" Hz")[0])
    assert abs(float(modes[0]) - first) <= 5e-4, (modes[0], first)


def test_the_studys_own_points_are_computed_at_its_pose_below_the_ground(truck, tmp_path):
    """The seven-section test truck's pose folds its tip below the ground plane: the
    study's resonance chart and parameter box are computed at that pose all the same (its
    report says where it is), not skipped as the envelope's reachable poses are."""
    n, out = truck
    if n != 7:
        pytest.skip("the seven-section test truck's pose is the one below the ground")
    # the structure known (its box a point: the search is not what this test is about)
    known = [f"boom.{name}_{end}=1" for name in ("stiffness_scale", "damping_scale") for end in ("lower", "upper")]
    known += ["pf.density_lower=2400", "pf.density_upper=2400"]
    r = boomsim("study", out / "systems" / "boom-pumping.ssp", "--samples", 10, "--per-stroke", "none",
                *[x for setting in known for x in ("--param", setting)],
                "--sweep", "pf.stroke_period=1.5..8:4", "--param-interval", "boom.c=0.5..2", "--lhs", 2,
                "--out", tmp_path / "study")
    assert r.returncode == 0, r.stderr
    sweep = rows(tmp_path / "study" / "sweep.csv")
    # the four values and the chart's points refined near the stroke's harmonics
    assert len(sweep) > 4 and all(math.isfinite(float(row[sweep[0].index("tip_bound_m")])) for row in sweep[1:])
    report = (tmp_path / "study" / "report.md").read_text()
    # the box of one interval: its two vertices and two Latin-hypercube points, all computed
    assert "the 2 vertices of the box and 2 Latin-hypercube points; 4 computed" in report
    assert "NaN" not in report and not re.search(r"\binf\b", report)


def test_the_envelope_of_a_truck_has_its_joints(tmp_path):
    """`boomsim envelope --boom` of the four-section truck: poses q2..q5 within the file's
    ranges, a half-width per rod 2..5; a range of a joint the boom lacks is refused naming
    the joints it has; the same envelope from the truck's unpacked system (an .ssd beside
    its FMUs)."""
    file = ROOT / "booms" / ILLUSTRATIVE[4][0]
    r = boomsim("envelope", "--boom", file, "--poses", 20, "--out", tmp_path / "env")
    assert r.returncode == 0, r.stderr
    table = rows(tmp_path / "env" / "envelope.csv")
    head = table[0]
    assert [h for h in head if h.startswith("q")] == ["q2_deg", "q3_deg", "q4_deg", "q5_deg"]
    assert "half_width_theta5_deg" in head and "half_width_theta6_deg" not in head
    ranges = [(s["range"][0], s["range"][1]) for s in tomllib.loads(file.read_text())["section"]]
    for row in table[1:]:
        for k, (lo, hi) in enumerate(ranges):
            assert lo <= float(row[head.index(f"q{k + 2}_deg")]) <= hi
    assert any(row[1] == "ok" for row in table[1:])
    r = boomsim("envelope", "--boom", file, "--ranges", "6=0..1", "--out", tmp_path / "bad")
    assert r.returncode != 0 and "no such joint (expected j=lo..hi with j in 2..5, deg)" in r.stderr, r.stderr
    out = tmp_path / "package"
    assert boomsim("package", "--boom", file, "--out", out).returncode == 0
    ssd = unpacked(out / "systems" / "boom-pumping.ssp", tmp_path / "unpacked")
    r = boomsim("envelope", ssd, "--poses", 20, "--out", tmp_path / "env-ssd")
    assert r.returncode == 0, r.stderr
    same = rows(tmp_path / "env-ssd" / "envelope.csv")
    assert same == table


def test_an_fmu_state_of_the_truck_restores_its_run(truck):
    """fmi2GetFMUstate after 1 s with a load held, two more seconds; back to the state, the
    same two seconds: the same outputs to the bit (the run of N sections is copied whole)."""
    n, out = truck
    inst = Instance(str(out / "fmu" / "Boom.fmu"))
    try:
        inst.initialize({f"F_mid[{j}]": 1000.0 * j for j in range(2, n + 2)} | {f"F_rad[{n + 1}]": 500.0})
        names = [f"theta_upper[{n + 1}]", "tip_lower", "tip_upper", f"offset_mid[{n}]"]
        t = 0.0
        for _ in range(100):
            inst.slave.doStep(t, 0.01)
            t += 0.01
        state = inst.slave.getFMUstate()

        def two_seconds(t):
            seen = []
            for _ in range(200):
                inst.slave.doStep(t, 0.01)
                t += 0.01
                seen.append(inst.get(names))
            return seen

        first = two_seconds(t)
        inst.slave.setFMUstate(state)
        assert two_seconds(t) == first
        assert first[0] != first[-1] and first[-1][1] < first[-1][2], "the boom moves, inside its bounds"
        inst.slave.freeFMUstate(state)
    finally:
        inst.close()


def test_every_admissible_sample_lies_inside_the_trucks_bounds(truck, tmp_path):
    """The bound's claim through the packaged system, for N sections: runs of 30 s with
    five admissible samples of the force process (pf.sample_seed 1..5), each recording the
    bounds and its sample; at every communication point every rotation, end offset and the
    tip's sample lies within [lower, upper]; the bounds are not trivial (the tip's widest
    half-width above 1 cm) and physical (below 3 % of the reach); the linear model stays
    valid."""
    n, out = truck
    reach = sum(x["length"] for x in tomllib.loads((out / "boom.toml").read_text())["section"])
    quantities = [f"{q}[{k}]" for q in ("theta", "offset") for k in range(1, n + 2)] + ["tip"]
    widest = 0.0
    for seed in range(1, 6):
        path = tmp_path / f"seed-{seed}.csv"
        r = boomsim("run", out / "systems" / "boom-pumping.ssp", "--stop-time", 30,
                    "--param", f"pf.sample_seed={seed}", "--out", path)
        assert r.returncode == 0, r.stderr
        table = rows(path)
        head, values = table[0], [[float(x) for x in row] for row in table[1:]]
        at = {name: i for i, name in enumerate(head)}
        assert {float(row[at["boom.valid"]]) for row in values} == {1.0}
        for q in quantities:
            base, _, k = q.partition("[")
            name = (lambda kind: f"boom.{base}_{kind}" + (f"[{k}" if k else ""))
            lo, hi, x = at[name("lower")], at[name("upper")], at[name("sample")]
            outside = [row[0] for row in values if not row[lo] <= row[x] <= row[hi]]
            assert not outside, f"N = {n}, seed {seed}: {q} leaves its bounds at t = {outside[:3]} s"
        tip = max(0.5 * (row[at["boom.tip_upper"]] - row[at["boom.tip_lower"]]) for row in values)
        widest = max(widest, tip)
    print(f"N = {n}: the tip's widest half-width over 30 s from rest {widest:.4f} m (reach {reach:.3f} m)")
    assert 0.01 < widest < 0.03 * reach, widest


def test_a_truck_whose_structure_box_it_cannot_hold_is_not_packaged(tmp_path):
    """The check the Boom FMU makes at initialisation, made by `package` first: a 4-section
    truck whose first joint holds the nominal pose but not the box's softest vertex
    (stiffness_scale 0.9) is refused with the FMU's message, and nothing is written."""
    text = (ROOT / "booms" / ILLUSTRATIVE[4][0]).read_text()
    first = tomllib.loads(text)["section"][0]["stiffness"]
    weak = tmp_path / "weak.toml"
    weak.write_text(text.replace(f"stiffness = {first!r}", "stiffness = 330000.0", 1))
    r = boomsim("package", "--boom", weak, "--out", tmp_path / "out")
    assert r.returncode != 0
    assert "the Boom FMU would refuse this boom: the structure box's vertex stiffness_scale = 0.9" in r.stderr, r.stderr
    assert not (tmp_path / "out").exists()


def test_a_force_table_of_another_boom_is_refused_by_column(truck, tmp_path):
    """A table of the shipped six bends (F2..F7) given to a truck of another count names the
    column it cannot use (its forces would otherwise be dropped or missing)."""
    n, out = truck
    table = tmp_path / "six.csv"
    table.write_text("time,F2,F3,F4,F5,F6,F7\n0,1,2,3,4,5,6\n1,1,2,3,4,5,6\n")
    r = boomsim("run", out / "systems" / "boom-pumping.ssp", "--stop-time", 0.1,
                "--param", f"pf.force_table={table}", "--out", tmp_path / "x.csv")
    if n == 6:
        assert r.returncode == 0, r.stderr
    elif n < 6:
        assert r.returncode != 0
        assert f'column "F{n + 2}" is not a bend of this boom: a boom of {n} sections has the bends F2..F{n + 1}' in r.stderr, r.stderr
    else:
        assert r.returncode != 0 and 'missing column "F8"' in r.stderr, r.stderr


def unpacked(ssp, folder):
    with zipfile.ZipFile(ssp) as z:
        z.extractall(folder)
    return folder / "SystemStructure.ssd"


def test_nonlinear_refuses_a_boom_and_a_pipeline_of_different_counts(tmp_path):
    """A 4-section Boom beside the shipped six-section PipelineForce: `nonlinear` names both
    counts instead of mapping six bends' directions onto four."""
    out = tmp_path / "package"
    assert boomsim("package", "--boom", ROOT / "booms" / ILLUSTRATIVE[4][0], "--out", out).returncode == 0
    ssd = unpacked(out / "systems" / "boom-pumping.ssp", tmp_path / "mixed")
    (ssd.parent / "resources" / "PipelineForce.fmu").write_bytes((ROOT / "target" / "fmu" / "PipelineForce.fmu").read_bytes())
    table = tmp_path / "f.csv"
    table.write_text("time,F2,F3,F4,F5\n0,0,100,100,100\n1,0,0,0,0\n")
    r = boomsim("nonlinear", ssd, "--force-table", table, "--out", tmp_path / "nl.csv")
    assert r.returncode != 0
    assert "the boom has 4 sections (m[1..5]) and the pipeline 6 (l[2..7])" in r.stderr, r.stderr
