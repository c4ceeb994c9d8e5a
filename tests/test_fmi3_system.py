"""The system of the two FMI 3.0 FMUs (target/systems/boom-pumping-fmi3.ssp, arrays connected
whole) against the shipped FMI 2.0 system, through boomsim.

- `boomsim run` of both systems, every output recorded: each 2.0 column (`pf.F_mid[2]`, the
  joint) equals its 3.0 column (`pf.F_mid[1]`, the array's first element) bitwise at every
  communication point. The element a 2.0 column maps to is read from the two model
  descriptions (the name `base[k]` of the 2.0 run that starts at k0 is element k - k0 + 1),
  not from boomsim's own table.
- `boomsim study` of both systems: every result file is identical byte for byte but the
  report, whose figures (every number outside the timing table and the lines that name the
  command or time the parts) are the same; the parameter table lists the same parameters
  with the same values.
- A parameter set of the system (paper-literal, written in 3.0 names) and `--param` in study
  names (`pf.l[3]`: the study's names are the FMI 2.0 ones) act on the 3.0 system as on 2.0.
"""
import csv
import re
import xml.etree.ElementTree as ET

import pytest

from conftest import ROOT, boomsim

SYSTEMS = ROOT / "target" / "systems"
TWO, THREE = SYSTEMS / "boom-pumping.ssp", SYSTEMS / "boom-pumping-fmi3.ssp"
COMPONENTS = {"boom": "Boom", "pf": "PipelineForce"}


def first_indices(model):
    """{array base: first 2.0 index} of modelDescription/<model>.xml."""
    root = ET.parse(ROOT / "modelDescription" / f"{model}.xml").getroot()
    first = {}
    for v in root.iter("ScalarVariable"):
        m = re.fullmatch(r"(\w+)\[(\d+)\]", v.get("name"))
        if m:
            first.setdefault(m.group(1), int(m.group(2)))
    return first


def three_name(column):
    """The 3.0 system's name of a 2.0 column `component.base[k]` (`time` is `time`)."""
    if "." not in column:
        return column
    component, name = column.split(".", 1)
    m = re.fullmatch(r"(\w+)\[(\d+)\]", name)
    if not m:
        return column
    k0 = first_indices(COMPONENTS[component])[m.group(1)]
    return f"{component}.{m.group(1)}[{int(m.group(2)) - k0 + 1}]"


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def test_every_output_of_the_fmi3_system_equals_the_fmi2_system(tmp):
    runs = {}
    for name, system in (("2", TWO), ("3", THREE)):
        out = f"{tmp}/{name}.csv"
        p = boomsim("run", system, "--stop-time", 20, "--out", out)
        assert p.returncode == 0, p.stderr
        runs[name] = read(out)
    (h2, rows2), (h3, rows3) = runs["2"], runs["3"]
    assert len(rows2) == len(rows3) == 2001
    assert len(h2) == len(h3) > 100
    column3 = {h: i for i, h in enumerate(h3)}
    mapped = [column3[three_name(h)] for h in h2]
    assert sorted(mapped) == list(range(len(h3))), "every 3.0 column is some 2.0 column"
    for r2, r3 in zip(rows2, rows3):
        assert r2 == [r3[i] for i in mapped]
    # the run is not trivial: the bounds open and the forces pulse
    upper = [float(r[h2.index("boom.tip_upper")]) for r in rows2]
    force = [float(r[h2.index("pf.F_mid[4]")]) for r in rows2]
    assert max(upper) > 0.1 and max(force) - min(force) > 100


FIGURE = re.compile(r"-?\d+(?:\.\d+)?(?:e-?\d+)?")


def figures(report):
    """The report's numbers, but for the timing table and the lines that name the command,
    the system or a part's time, and the parameter descriptions (3.0 arrays have one)."""
    keep = []
    for line in report.splitlines():
        if ("Reproduce" in line or " s)" in line or "seconds" in line.lower()
                or line.startswith("Written by")  # the time written: two studies, two minutes
                or re.search(r"\| \d+\.\d+ \|$", line) or "Bounds run in Monte Carlo" in line
                or line.startswith("Study of")):
            continue
        if line.startswith("| boom |") or line.startswith("| pf |"):
            line = "|".join(line.split("|")[:4])
        keep.append(FIGURE.findall(line))
    return keep


@pytest.fixture(scope="module")
def studies(tmp_path_factory):
    d = tmp_path_factory.mktemp("studies")
    for name, system in (("2", TWO), ("3", THREE)):
        p = boomsim("study", system, "--samples", 8, "--stop-time", 12, "--out", d / name)
        assert p.returncode == 0, p.stderr
    return d


def test_the_study_on_the_fmi3_system_gives_the_same_figures(studies):
    files2 = sorted(p.relative_to(studies / "2") for p in (studies / "2").rglob("*") if p.is_file())
    files3 = sorted(p.relative_to(studies / "3") for p in (studies / "3").rglob("*") if p.is_file())
    assert files2 == files3 and len(files2) > 8
    for f in files2:
        if f.name in ("report.md", "report.html"):  # the system's path, the time written
            continue
        assert (studies / "2" / f).read_bytes() == (studies / "3" / f).read_bytes(), f
    r2 = (studies / "2" / "report.md").read_text()
    r3 = (studies / "3" / "report.md").read_text()
    assert figures(r2) == figures(r3)
    params2 = [line.split("|")[1:4] for line in r2.splitlines() if line.startswith(("| boom |", "| pf |"))]
    params3 = [line.split("|")[1:4] for line in r3.splitlines() if line.startswith(("| boom |", "| pf |"))]
    assert params2 == params3 and len(params2) > 50
    assert "| pf | `l[2]` | 11.85 |" in r3


def test_parameter_sets_and_study_names_act_on_the_fmi3_system(tmp):
    tips = {}
    for name, system in (("2", TWO), ("3", THREE)):
        p = boomsim("study", system, "--samples", 2, "--stop-time", 2, "--param", "pf.l[3]=9.5",
                    "--param", "boom.l[3]=9.5", "--param", "boom.k[2]=9e7", "--out", f"{tmp}/{name}")
        assert p.returncode == 0, p.stderr
        report = open(f"{tmp}/{name}/report.md").read()
        assert "| pf | `l[3]` | 9.5 | command line" in report
        # l[3] is not the paper's: the rods' bounds, not Table 8 beside the paper
        tips[name] = open(f"{tmp}/{name}/rods.csv").read()
    assert tips["2"] == tips["3"]
    # paper-literal: the boom cannot hold its weight, on either system, with the same words
    errors = {}
    for name, system in (("2", TWO), ("3", THREE)):
        p = boomsim("study", system, "--samples", 2, "--stop-time", 1, "--param-set", "paper-literal",
                    "--param", "boom.gravity_stiffness=true", "--out", f"{tmp}/p{name}")
        assert p.returncode != 0
        # the same model's words, after the call that carried them (fmi2GetReal, fmi3GetFloat64)
        errors[name] = p.stderr.split("the boom cannot hold", 1)[-1]
    assert errors["2"] == errors["3"] and "K + K_g is not positive definite" in errors["2"], errors
    # an index outside a 2.0 run is refused by name
    p = boomsim("study", THREE, "--samples", 2, "--stop-time", 1, "--param", "pf.l[1]=3", "--out", f"{tmp}/bad")
    assert p.returncode != 0
    assert "pf.l[1]: l runs from l[2] to l[7]" in p.stderr, p.stderr
