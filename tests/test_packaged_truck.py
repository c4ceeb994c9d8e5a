"""A truck packaged from its boom file (`boomsim package --boom FILE --out DIR`), used as a
tool would use it: both versions of both FMUs pass fmpy's validation; every parameter an
instance starts with is its model description's start value (the truck's, not the
library's built-in boom); its free vibration, seen from outside, has its own first mode;
without its resources it refuses to be instantiated rather than run as another boom; and
the paper's boom file packages the shipped FMUs unchanged."""
import pathlib
import shutil
import zipfile

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from conftest import ROOT, Instance, boomsim, fmu_path
from test_boom_modes import free_decay

PAPER = ROOT / "booms" / "paper-53m.toml"


def truck_text():
    """The paper's boom made another truck: every joint 1.4 times as stiff, the first section
    a fifth heavier, the fourth joint folded 5 degrees further, a DN100 line."""
    text = PAPER.read_text()
    for k in ["15735500.0", "29246800.0", "46476700.0", "51541595.0", "8147526.0", "1248642.0"]:
        text = text.replace(f"stiffness = {k}", f"stiffness = {float(k) * 1.4!r}", 1)
    text = text.replace("mass = 3352.785", "mass = 4023.342", 1)
    text = text.replace("pose = -10.0", "pose = -15.0", 1)
    text = text.replace("diameter = 0.125", "diameter = 0.1", 1)
    return text.replace('name = "paper-53m"', 'name = "stiff-truck"', 1)


@pytest.fixture(scope="module")
def truck(tmp_path_factory):
    folder = tmp_path_factory.mktemp("truck")
    file = folder / "stiff-truck.toml"
    file.write_text(truck_text())
    out = folder / "package"
    r = boomsim("package", "--boom", file, "--out", out)
    assert r.returncode == 0, r.stderr
    assert "9 Boom and 4 PipelineForce start values differ" in r.stdout, r.stdout
    return out


FMUS = [f"{d}/{n}.fmu" for d in ("fmu", "fmu3") for n in ("Boom", "PipelineForce")]


@pytest.mark.parametrize("fmu", FMUS)
def test_the_trucks_fmus_pass_fmpys_validation(truck, fmu):
    assert validate_fmu(str(truck / fmu)) == []


def float_starts(md):
    """{name: [start values]} of the Float64/Real parameters and inputs (FMI 3.0 arrays as
    lists)."""
    out = {}
    for v in md.modelVariables:
        if v.causality in ("parameter", "input") and v.type in ("Real", "Float64") and v.start is not None:
            out[v.name] = [float(x) for x in str(v.start).split()]
    return out


@pytest.mark.parametrize("name", ["Boom", "PipelineForce"])
def test_an_fmi2_instance_starts_from_the_trucks_start_values(truck, name):
    fmu = str(truck / "fmu" / f"{name}.fmu")
    inst = Instance(fmu)
    try:
        starts = float_starts(inst.md)
        inst.slave.setupExperiment(startTime=0.0)
        inst.slave.enterInitializationMode()
        got = inst.get(list(starts))
        assert dict(zip(starts, got)) == {n: s[0] for n, s in starts.items()}
    finally:
        inst.close()
    if name == "Boom":
        assert starts["k[2]"] == [15735500.0 * 1.4] and starts["m[2]"] == [4023.342]
        assert starts["line_mass"][0] == pytest.approx(2400 * 3.141592653589793 * 0.1 ** 2 / 4, rel=1e-15)
    else:
        # the section angles the PipelineForce starts from are the truck's pose
        assert starts["pipe_diameter"] == [0.1]
        assert [starts[f"section_angle[{j}]"][0] for j in range(1, 8)] == [90.0, 50.0, 20.0, -10.0, -25.0, -50.0, -85.0]


@pytest.mark.parametrize("name", ["Boom", "PipelineForce"])
def test_an_fmi3_instance_starts_from_the_trucks_start_values(truck, name):
    fmu = str(truck / "fmu3" / f"{name}.fmu")
    md = read_model_description(fmu)
    unzipped = extract(fmu)
    slave = FMU3Slave(guid=md.guid, unzipDirectory=unzipped,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="t")
    try:
        slave.instantiate()
        slave.enterInitializationMode()
        for v in md.modelVariables:
            if v.causality not in ("parameter", "input") or v.type != "Float64" or v.start is None:
                continue
            want = [float(x) for x in str(v.start).split()]
            got = slave.getFloat64([v.valueReference], nValues=len(want))
            assert list(got) == want, v.name
        slave.exitInitializationMode()
        slave.terminate()
        slave.freeInstance()
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)


def test_the_trucks_free_vibration_has_its_own_first_mode(truck):
    """Seen from outside: the truck's first mode is its own (stiffer: higher than the
    shipped boom's), and the free decay after a pulse has it to 2 %."""
    f_measured, _, rms, c = free_decay(str(truck / "fmu" / "Boom.fmu"), {}, (20.0, 180.0))
    f1 = c["mode_frequency[1]"]
    assert rms < 0.01
    assert abs(f_measured - f1) <= 0.02 * f1, (f_measured, f1)
    md = read_model_description(fmu_path("Boom"))
    inst = Instance(fmu_path("Boom"))
    try:
        inst.initialize()
        shipped_f1 = inst.get(["mode_frequency[1]"])[0]
    finally:
        inst.close()
    assert md.guid != read_model_description(str(truck / "fmu" / "Boom.fmu")).guid
    # 1.4 x stiffer joints, a heavier first section: about 1.14 x the shipped first mode
    assert 1.05 * shipped_f1 < f1 < 1.3 * shipped_f1, (f1, shipped_f1)


def test_without_its_resources_the_truck_refuses_to_be_instantiated(truck, tmp_path):
    """An importer that lost the resource folder cannot run the truck as the built-in boom."""
    stripped = tmp_path / "Boom.fmu"
    with zipfile.ZipFile(truck / "fmu" / "Boom.fmu") as src, zipfile.ZipFile(stripped, "w") as dst:
        for item in src.infolist():
            if not item.filename.startswith("resources/"):
                dst.writestr(item, src.read(item.filename))
    with pytest.raises(Exception):
        Instance(str(stripped))


def test_the_papers_boom_file_packages_the_shipped_fmus(tmp_path):
    out = tmp_path / "paper"
    r = boomsim("package", "--boom", PAPER, "--out", out)
    assert r.returncode == 0, r.stderr
    assert "0 Boom and 0 PipelineForce start values differ" in r.stdout, r.stdout
    for d, name in [(d, n) for d in ("fmu", "fmu3") for n in ("Boom", "PipelineForce")]:
        shipped = pathlib.Path(fmu_path(name)).parent.parent / d / f"{name}.fmu"
        assert (out / d / f"{name}.fmu").read_bytes() == shipped.read_bytes(), (d, name)


def test_bad_boom_files_are_refused_by_name(tmp_path):
    file = tmp_path / "bad.toml"
    file.write_text(PAPER.read_text().replace("damping = 30000.0", "dampnig = 30000.0", 1))
    r = boomsim("package", "--boom", file, "--out", tmp_path / "out")
    assert r.returncode == 1 and "bad.toml" in r.stderr and "unknown field `dampnig`" in r.stderr, r.stderr
    assert not (tmp_path / "out").exists()


def short_study(out, *args):
    env = dict(__import__("os").environ, SOURCE_DATE_EPOCH="1798070400")
    r = boomsim("study", "--samples", 20, "--stop-time", 8, "--jobs", 2, *args, "--out", out, env=env)
    assert r.returncode == 0, r.stderr
    return r


def test_the_papers_boom_file_gives_the_shipped_systems_study_bit_for_bit(tmp_path):
    """Every result file the same to the byte, timings and the boom file's own line aside
    (scripts/compare_results.py)."""
    short_study(tmp_path / "shipped")
    r = short_study(tmp_path / "file", "--boom", PAPER)
    assert 'Study of boom "paper-53m"' in r.stdout, r.stdout
    compared = __import__("subprocess").run(
        ["python3", str(ROOT / "scripts" / "compare_results.py"), str(tmp_path / "shipped"),
         str(tmp_path / "file")], capture_output=True, text=True)
    assert compared.returncode == 0, compared.stdout + compared.stderr
    assert "The boom: the boom file" in (tmp_path / "file" / "report.md").read_text()
    # the paper's boom is compared with the paper's Table 8
    assert "## Table 8 beside the paper" in (tmp_path / "file" / "report.md").read_text()
    assert (tmp_path / "file" / "table8.csv").exists() and not (tmp_path / "file" / "rods.csv").exists()


def test_the_trucks_study_passes_and_reports_its_own_first_mode(truck, tmp_path):
    r = short_study(tmp_path / "study", "--boom", truck / "boom.toml")
    inst = Instance(str(truck / "fmu" / "Boom.fmu"))
    try:
        inst.initialize()
        f1 = inst.get(["mode_frequency[1]"])[0]
    finally:
        inst.close()
    assert f"first mode {f1:.3f} Hz" in r.stdout, (f1, r.stdout)
    assert "containment PASS" in r.stdout and "bound attained PASS" in r.stdout, r.stdout
    report = (tmp_path / "study" / "report.md").read_text()
    # the parameter table gives the truck's values as its FMUs' defaults
    assert f"| boom | `k[2]` | {15735500.0 * 1.4!r} | FMU default:" in report, report
    # the paper's Table 8 is the paper's boom's: not compared with this one's
    assert "## Table 8 beside the paper" not in report and "## The bounds per rod" in report
    assert ("The paper's Table 8 is its own boom's, so it is not compared here: this boom is another "
            "(its m[2] = 4023.342 kg, the paper's 3352.785 kg)") in report, report
    files = {p.name for p in (tmp_path / "study").iterdir()}
    assert {"rods.csv", "rods.md"} <= files and not files & {"table8.csv", "table8.md"}, files
    rods = (tmp_path / "study" / "rods.csv").read_text().splitlines()
    assert rods[0] == "rod,angle_lower_deg,angle_upper_deg,angle_half_width_deg,offset_lower_m,offset_upper_m,offset_half_width_m"
    assert len(rods) == 1 + 7 + 2 and "paper" not in "".join(rods)


def test_the_trucks_systems_leave_out_the_papers_literal_set(truck):
    """The shipped parameter set `paper-literal` sets the paper's own stiffnesses: a truck's
    systems (FMI 2.0 and 3.0) do not carry it; the paper's own package does."""
    for ssp in ("boom-pumping.ssp", "boom-pumping-fmi3.ssp"):
        with zipfile.ZipFile(truck / "systems" / ssp) as z:
            names = z.namelist()
        assert "resources/paper-literal.ssv" not in names, (ssp, names)
        assert "resources/Boom.fmu" in names and "resources/process.ssv" in names, names


def test_a_reset_starts_the_truck_again_from_its_own_values(truck):
    inst = Instance(str(truck / "fmu" / "Boom.fmu"))
    try:
        inst.initialize({"k[3]": 1.0e8})
        inst.slave.reset()
        inst.slave.setupExperiment(startTime=0.0)
        inst.slave.enterInitializationMode()
        assert inst.get(["k[2]", "k[3]"]) == [15735500.0 * 1.4, 29246800.0 * 1.4]
    finally:
        inst.close()


def test_the_start_values_file_names_the_description_it_was_packaged_from(truck):
    shipped = read_model_description(fmu_path("Boom")).guid
    with zipfile.ZipFile(truck / "fmu" / "Boom.fmu") as z:
        lines = z.read("resources/start-values.txt").decode().splitlines()
    entries = [l for l in lines if not l.startswith("#")]
    assert entries[0] == f"guid = {read_model_description(str(truck / 'fmu' / 'Boom.fmu')).guid}"
    assert entries[1] == f"base = {shipped}"


def test_a_truck_its_own_fmu_would_refuse_is_not_packaged(tmp_path):
    file = tmp_path / "weak.toml"
    file.write_text(PAPER.read_text().replace("stiffness = 15735500.0", "stiffness = 1000.0", 1))
    r = boomsim("package", "--boom", file, "--out", tmp_path / "out")
    assert r.returncode == 1, r.stdout
    # the FMU's own message: it checks the structure box's vertices first
    assert "weak.toml" in r.stderr and "the Boom FMU would refuse this boom: the structure box's vertex" in r.stderr, r.stderr
    assert "the boom cannot hold the pose" in r.stderr, r.stderr
    assert not (tmp_path / "out").exists()
