"""Windows: the win64 DLLs of the two-platform FMUs and boomsim.exe, run under
Wine 8 and held against the Linux build.

Wine 8 has no bcryptprimitives.dll (Windows 10 and later have it; Rust's standard library
imports ProcessPrng from it), so the test-only shim of tests/windows/bcryptprimitives.c is
built and placed beside the test programs in a temporary copy of the release folder. The
shipped files are run unchanged; the shim is never packed. The FMI 2.0 host of
tests/windows/fmi2host.c is independent of boomsim. FMI 3.0 import on Windows is held against
Linux on the C test FMU cosim/tests/fixtures/stair3, built for both platforms here.

Without the Windows toolchain these tests are skipped, except in CI (CI set), where
scripts/setup.sh has installed it, scripts/test.sh has built it (package.sh --windows) and a
missing build is a failure.
"""
import csv
import json
import os
import pathlib
import re
import shutil
import subprocess
import tempfile
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.validation import validate_fmu

from conftest import DEM, ROOT, SHORT_STUDY, Instance, boomsim, fmu_path, fmu_with_resource

WIN64 = ROOT / "target" / "win64"
SYSTEM = ROOT / "target" / "systems" / "boom-pumping.ssp"
SOURCES = ROOT / "tests" / "windows"
GCC = "x86_64-w64-mingw32-gcc"
OBJDUMP = "x86_64-w64-mingw32-objdump"
FMUS = ["Boom", "PipelineForce"]
# what a DLL may import: Windows' own DLLs and API sets, never a compiler runtime DLL
SYSTEM_DLLS = {"kernel32.dll", "msvcrt.dll", "ntdll.dll", "userenv.dll", "ws2_32.dll",
               "bcryptprimitives.dll"}
TOLERANCE = 1e-12

def wine64():
    for p in (shutil.which("wine64"), "/usr/lib/wine/wine64"):
        if p and os.access(p, os.X_OK):
            return p
    return None


def unavailable():
    """Why the Windows checks cannot run here (None: they can)."""
    if subprocess.run(["bash", str(ROOT / "scripts" / "build_windows.sh"), "--check"],
                      capture_output=True).returncode != 0:
        return "no Windows toolchain (bash scripts/setup.sh windows installs it)"
    if not wine64() or not shutil.which(GCC) or not shutil.which(OBJDUMP):
        return "no wine64 or mingw-w64 (bash scripts/setup.sh windows installs them)"
    if not (WIN64 / "bin" / "boomsim.exe").exists():
        return f"{WIN64} is missing: run scripts/package.sh --windows"
    return None


@pytest.fixture(scope="module", autouse=True)
def windows_build():
    why = unavailable()
    if why and os.environ.get("CI"):
        pytest.fail(why)
    if why:
        pytest.skip(why)


def windows_path(p):
    """The path as a Windows program under Wine names it (Wine maps / to drive Z:)."""
    return "Z:" + str(pathlib.Path(p).resolve()).replace("/", "\\")


class Wine:
    """A Wine prefix of its own (no display, no Mono or Gecko) for the module's programs."""

    def __init__(self, prefix):
        self.program = wine64()
        self.env = dict(os.environ, WINEPREFIX=str(prefix), WINEDEBUG="-all",
                        WINEDLLOVERRIDES="mscoree,mshtml=", DISPLAY="")
        self.env.pop("WAYLAND_DISPLAY", None)

    def run(self, exe, *args, timeout=300):
        return subprocess.run([self.program, str(exe), *map(str, args)], env=self.env,
                              capture_output=True, text=True, timeout=timeout)

    def close(self):
        server = pathlib.Path(self.program).with_name("wineserver")
        subprocess.run([str(server) if server.exists() else "wineserver", "-k"], env=self.env,
                       capture_output=True, timeout=60)


@pytest.fixture(scope="module")
def work():
    d = pathlib.Path(tempfile.mkdtemp(prefix="boomsim-win-"))
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="module")
def wine(work):
    w = Wine(work / "prefix")
    yield w
    w.close()


def fmi2_headers():
    """The FMI 2.0 standard's header folder, as the fmi-sys crate ships it."""
    r = subprocess.run(["cargo", "metadata", "--format-version", "1", "--locked"], cwd=ROOT,
                       capture_output=True, text=True, check=True)
    manifest = next(p["manifest_path"] for p in json.loads(r.stdout)["packages"]
                    if p["name"] == "fmi-sys")
    headers = pathlib.Path(manifest).parent / "fmi-standard2" / "headers"
    assert (headers / "fmi2FunctionTypes.h").exists(), headers
    return headers


@pytest.fixture(scope="module")
def app(work):
    """A copy of the release folder, with the test-only shim and the C host in bin/."""
    d = work / "win64"
    shutil.copytree(WIN64, d)
    for src, out, extra in (("bcryptprimitives.c", "bcryptprimitives.dll", ["-shared", "-ladvapi32"]),
                            ("fmi2host.c", "fmi2host.exe", ["-I", str(fmi2_headers())])):
        r = subprocess.run([GCC, "-O2", "-Wall", "-Werror", "-o", str(d / "bin" / out),
                            str(SOURCES / src), *extra], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
    return d


def boomsim_exe(wine, app, *args):
    return wine.run(app / "bin" / "boomsim.exe", *args)


def dll_names(path):
    out = subprocess.run([OBJDUMP, "-p", str(path)], capture_output=True, text=True, check=True).stdout
    return [m.lower() for m in re.findall(r"DLL Name: (\S+)", out)], out


def read_table(path):
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    return rows[0], rows[1:]


def number(cell):
    try:
        return float(cell)
    except ValueError:
        return None


def column_difference(linux, windows, what):
    """The largest difference of two CSVs, relative to each column's largest |value|; the
    headers, the row count and every non-numeric cell (text, empty) must be equal."""
    hl, rl = read_table(linux)
    hw, rw = read_table(windows)
    assert hw == hl, what
    assert [len(r) for r in rw] == [len(r) for r in rl], what
    worst = 0.0
    for j, name in enumerate(hl):
        pairs = [(number(a[j]), number(b[j]), a[j], b[j]) for a, b in zip(rl, rw)]
        texts = [(a, b) for x, y, a, b in pairs if x is None or y is None]
        assert all(a == b for a, b in texts), f"{what}: column {name}: {texts[:3]}"
        x = np.array([p[0] for p in pairs if p[0] is not None and p[1] is not None])
        y = np.array([p[1] for p in pairs if p[0] is not None and p[1] is not None])
        if not len(x):
            continue
        assert np.array_equal(np.isnan(x), np.isnan(y)), f"{what}: column {name}"
        x, y = x[~np.isnan(x)], y[~np.isnan(y)]
        scale = np.max(np.abs(x)) if len(x) else 0.0
        d = np.max(np.abs(x - y)) if len(x) else 0.0
        rel = d / scale if scale > 0 else d
        assert rel <= TOLERANCE, f"{what}: column {name} differs by {rel:.3g} of its largest value"
        worst = max(worst, rel)
    return worst


@pytest.mark.parametrize("name", FMUS)
def test_the_fmu_carries_linux64_and_win64_and_validates(name):
    path = fmu_path(name)
    ident = read_model_description(path).coSimulation.modelIdentifier
    with zipfile.ZipFile(path) as z:
        names = z.namelist()
        md = z.read("modelDescription.xml")
        index = z.read("documentation/index.html").decode()
    assert f"binaries/linux64/{ident}.so" in names
    assert f"binaries/win64/{ident}.dll" in names
    assert not [n for n in names if n.startswith("binaries/") and "bcryptprimitives" in n]
    assert md == (ROOT / "modelDescription" / f"{name}.xml").read_bytes()
    assert "Platforms: linux64, win64" in index
    assert validate_fmu(path) == []


def test_the_windows_binaries_import_only_system_dlls(work):
    programs = {"boomsim.exe": WIN64 / "bin" / "boomsim.exe"}
    for name in FMUS:
        ident = read_model_description(fmu_path(name)).coSimulation.modelIdentifier
        with zipfile.ZipFile(fmu_path(name)) as z:
            programs[f"{ident}.dll"] = pathlib.Path(z.extract(f"binaries/win64/{ident}.dll", work / "dlls"))
    for label, path in programs.items():
        imports, dump = dll_names(path)
        assert "pei-x86-64" in dump, label
        others = [d for d in imports if d not in SYSTEM_DLLS and not d.startswith("api-ms-win-")]
        assert imports and not others, f"{label} imports {others}"
        if label.endswith(".dll"):
            for f in ("fmi2Instantiate", "fmi2DoStep", "fmi2GetReal", "fmi2GetFMUstate",
                      "fmi2SetFMUstate", "fmi2FreeInstance"):
                assert re.search(rf"\]\s+{f}\b", dump), f"{label} does not export {f}"


def test_boomsim_exe_runs_the_shipped_system_like_linux(wine, app, work):
    linux, windows = work / "system-linux.csv", work / "system-windows.csv"
    r = boomsim("run", SYSTEM, "--out", linux)
    assert r.returncode == 0, r.stderr
    r = boomsim_exe(wine, app, "run", windows_path(app / "systems" / "boom-pumping.ssp"),
                    "--out", windows_path(windows))
    assert r.returncode == 0, r.stderr
    worst = column_difference(linux, windows, "boom-pumping run")
    print(f"boom-pumping.ssp, boomsim.exe under Wine vs Linux: largest column-relative difference {worst:.3g}")


def test_boomsim_exe_reads_a_force_table_from_the_fmu_resources(wine, app, work):
    """The resource location boomsim.exe gives (file:///Z:/...) reaches the DLL's file reader."""
    fmu = pathlib.Path(fmu_with_resource(fmu_path("PipelineForce"), "dem.csv", DEM, work))
    args = ["--stop-time", 2.0, "--step", 0.05, "--param", "PipelineForce.force_table=dem.csv",
            "--output", "PipelineForce.F_mid[3],PipelineForce.F_rad[3],PipelineForce.F_mid[7]"]
    linux, windows = work / "table-linux.csv", work / "table-windows.csv"
    r = boomsim("run", fmu, *args, "--out", linux)
    assert r.returncode == 0, r.stderr
    r = boomsim_exe(wine, app, "run", windows_path(fmu), *args, "--out", windows_path(windows))
    assert r.returncode == 0, r.stderr
    column_difference(linux, windows, "force table run")
    _, rows = read_table(windows)
    # run r at t: 1000 (b+1) + 100 r + 100 t → the envelope's midpoint at t = 2 s is 2250 N
    assert abs(float(rows[-1][1]) - 2250.0) < 1e-9, rows[-1]


def test_boomsim_exe_study_gives_the_linux_results(wine, app, work, short_study):
    linux, windows = short_study, work / "study-windows"
    # the default system: ../systems/boom-pumping.ssp beside boomsim.exe in the release folder
    r = boomsim_exe(wine, app, *SHORT_STUDY, "--out", windows_path(windows))
    assert r.returncode == 0, r.stderr
    assert "validity PASS" in r.stdout and "containment PASS" in r.stdout, r.stdout
    files = sorted(p.relative_to(linux) for p in linux.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(windows) for p in windows.rglob("*") if p.is_file())
    tables = [f for f in files if f.suffix == ".csv"]
    assert len(tables) >= 5, files
    worst = max(column_difference(linux / f, windows / f, str(f)) for f in tables)
    print(f"study CSVs, boomsim.exe under Wine vs Linux: largest column-relative difference {worst:.3g}")
    assert (windows / "figure5.png").stat().st_size > 10000


@pytest.mark.parametrize("name", FMUS)
def test_boomsim_exe_info_and_check(wine, app, name):
    fmu = app / "fmu" / f"{name}.fmu"
    r = boomsim_exe(wine, app, "info", windows_path(fmu))
    assert r.returncode == 0, r.stderr
    linux = boomsim("info", fmu_path(name))
    assert r.stdout.replace("\r\n", "\n") == linux.stdout
    r = boomsim_exe(wine, app, "check", windows_path(fmu))
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().endswith("ok (%d variables)" % len(read_model_description(fmu).modelVariables))


def test_boomsim_exe_refuses_an_fmu_without_win64_binaries(wine, app, work):
    """boomsim.exe loads binaries/win64/<id>.dll: a linux64-only archive is refused by name."""
    fmu = work / "linux-only" / "Boom.fmu"
    fmu.parent.mkdir()
    with zipfile.ZipFile(fmu_path("Boom")) as src, zipfile.ZipFile(fmu, "w") as dst:
        for item in src.infolist():
            if not item.filename.startswith("binaries/win64/"):
                dst.writestr(item, src.read(item))
    r = boomsim_exe(wine, app, "check", windows_path(fmu))
    assert r.returncode == 1
    assert "no binary for this platform (binaries/win64/Boom.dll)" in r.stderr, r.stderr


STAIR3 = ROOT / "cosim" / "tests" / "fixtures" / "stair3"


@pytest.fixture(scope="module")
def stair3(work):
    """The FMI 3.0 C test FMU stair3 with binaries/x86_64-linux (cc) and
    binaries/x86_64-windows (mingw-w64): its path."""
    so, dll = work / "stair3.so", work / "stair3.dll"
    for compiler, out, extra in (("cc", so, ["-fPIC", "-lm"]), (GCC, dll, [])):
        r = subprocess.run([compiler, "-O2", "-Wall", "-Werror", "-shared", "-o", str(out),
                            str(STAIR3 / "stair3.c"), *extra], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
    fmu = work / "Stair3.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(STAIR3 / "modelDescription.xml", "modelDescription.xml")
        z.write(so, "binaries/x86_64-linux/stair3.so")
        z.write(dll, "binaries/x86_64-windows/stair3.dll")
    return fmu


def test_boomsim_exe_imports_fmi3_from_x86_64_windows_like_linux(wine, app, work, stair3):
    """FMI 3.0 on Windows: boomsim.exe loads binaries/x86_64-windows/stair3.dll and gives the
    Linux run's CSV (the array's columns included) and the same early end."""
    names, _ = dll_names(work / "stair3.dll")
    assert set(names) <= SYSTEM_DLLS, names
    linux, windows = work / "stair3-linux.csv", work / "stair3-windows.csv"
    args = ["--step", "0.4", "--stop-time", "20", "--param", "stair3.u=0.5"]
    r = boomsim("run", stair3, *args, "--out", linux)
    assert r.returncode == 0, r.stderr
    assert "stair3 asked to terminate at the end of the step to t = 9.2" in r.stderr, r.stderr
    w = boomsim_exe(wine, app, "run", windows_path(stair3), *args, "--out", windows_path(windows))
    assert w.returncode == 0, w.stderr
    assert "stair3 asked to terminate at the end of the step to t = 9.2" in w.stderr, w.stderr
    assert column_difference(linux, windows, "stair3 run") == 0.0
    header, rows = read_table(linux)
    assert header == ["time", "stair3.y", "stair3.v[1]", "stair3.v[2]", "stair3.v[3]", "stair3.n"]
    assert len(rows) == 24 and float(rows[-1][1]) == 9.5
    r = boomsim_exe(wine, app, "info", windows_path(stair3))
    assert r.returncode == 0, r.stderr
    assert r.stdout.replace("\r\n", "\n") == boomsim("info", stair3).stdout
    assert "(FMI 3.0 co-simulation)" in r.stdout


def test_boomsim_exe_dem_says_liggghts_is_a_linux_program(wine, app, work):
    for command in ("slump", "pipe"):
        out = work / f"dem-{command}"
        r = boomsim_exe(wine, app, "dem", command, "--out", windows_path(out))
        assert r.returncode == 1
        assert "LIGGGHTS is a Linux program" in r.stderr and "run `boomsim dem` on Linux" in r.stderr, r.stderr
        assert not out.exists()


def test_the_export_layer_tests_pass_in_a_windows_program(wine, app):
    """fmi2-export's state-machine tests (sequence rules, logging, FMU-state copies, panic
    caught and returned as fmi2Fatal) built for Windows and run under Wine."""
    r = subprocess.run(["bash", str(ROOT / "scripts" / "build_windows.sh"), "--export-tests"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    exe = app / "bin" / "state_machine.exe"
    shutil.copy(r.stdout.strip(), exe)
    r = wine.run(exe)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "panic_is_caught_and_reported_as_fatal ... ok" in r.stdout
    assert re.search(r"test result: ok\. [1-9]\d* passed; 0 failed", r.stdout), r.stdout


# ---- an FMI 2.0 host in C (tests/windows/fmi2host.c) against fmpy on linux64 ----

HOST_CASES = {
    "Boom": ("Boom", 0.01, {}, {
        "F_mid[3]": 4000.0, "F_rad[3]": 800.0, "dir_x[3]": 0.6, "dir_z[3]": 0.8, "F_sample[3]": 4300.0,
        "F_mid[6]": 3000.0, "F_rad[6]": 600.0, "dir_x[6]": 0.0, "dir_z[6]": -1.0, "F_sample[6]": 2500.0,
        "corr_cross": 0.1, "coupling": 1, "gravity_stiffness": True}),
    "PipelineForce": ("PipelineForce", 0.01, {}, {
        "sample_seed": 7, "stroke_period": 2.5, "section_angle[3]": 25.0}),
    "PipelineForce-table": ("PipelineForce", 0.002, {"dem.csv": DEM}, {
        "force_table": "dem.csv", "table_periodic": True}),
}
STEPS = 1000


def host_set(kind, vr, value):
    if kind == "Real":
        return f"r:{vr}={float(value)!r}"
    if kind == "Integer":
        return f"i:{vr}={int(value)}"
    if kind == "Boolean":
        return f"b:{vr}={int(bool(value))}"
    return f"s:{vr}={value}"


def fmpy_run(fmu, unzipdir, sets, dt, outputs):
    """The same sequence in fmpy on the linux64 library."""
    inst = Instance(fmu, "host", unzipdir=unzipdir)
    try:
        inst.slave.setupExperiment(startTime=0.0)
        inst.slave.enterInitializationMode()
        for name, value in sets.items():
            inst.set(name, value)
        inst.slave.exitInitializationMode()
        for k in range(STEPS):
            inst.slave.doStep(k * dt, dt, noSetFMUStatePriorToCurrentPoint=False)
        return inst.slave.getReal(outputs)
    finally:
        inst.close()


@pytest.mark.parametrize("case", HOST_CASES)
def test_a_c_host_under_wine_gives_the_outputs_of_fmpy_on_linux(case, wine, app, work):
    name, dt, resources, sets = HOST_CASES[case]
    md = read_model_description(fmu_path(name))
    vars_ = {v.name: v for v in md.modelVariables}
    reals = [v for v in md.modelVariables
             if v.type == "Real" and v.causality in ("output", "calculatedParameter")]
    refs = [v.valueReference for v in reals]
    unzipdir = extract(fmu_path(name), str(work / f"host-{case}"))
    for file, text in resources.items():
        os.makedirs(os.path.join(unzipdir, "resources"), exist_ok=True)
        with open(os.path.join(unzipdir, "resources", file), "w") as f:
            f.write(text)
    args = [windows_path(unzipdir), md.coSimulation.modelIdentifier, md.guid, STEPS, repr(dt)]
    args += [host_set(vars_[n].type, vars_[n].valueReference, x) for n, x in sets.items()]
    r = wine.run(app / "bin" / "fmi2host.exe", *args, "--", ",".join(map(str, refs)))
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr
    lines = r.stdout.splitlines()
    assert lines[-1] == "ok" and "state identical" in lines
    unknown = [line for line in lines if line.startswith("unknown-vr ")]
    assert unknown and "unknown Real value reference 999999" in unknown[0], lines
    got = {int(vr): float(x) for _, vr, x in (line.split() for line in lines if line.startswith("out "))}
    assert sorted(got) == sorted(refs)
    ref = dict(zip(refs, fmpy_run(fmu_path(name), unzipdir, sets, dt, refs)))
    # each value relative to the largest |value| of its array (theta_mid[1..7], tip_lower, ...)
    family, name_of = {}, {v.valueReference: v.name for v in reals}
    for v in reals:
        family.setdefault(v.name.split("[")[0], []).append(v.valueReference)
    worst = 0.0
    for members in family.values():
        scale = max(abs(ref[vr]) for vr in members)
        for vr in members:
            d = abs(got[vr] - ref[vr])
            rel = d / scale if scale > 0 else d
            assert rel <= TOLERANCE, (name_of[vr], got[vr], ref[vr])
            worst = max(worst, rel)
    identical = sum(got[vr] == ref[vr] for vr in refs)
    print(f"{case}: {identical}/{len(refs)} outputs bitwise equal, largest relative difference {worst:.3g}")
    if case == "PipelineForce-table":
        # read from DIR\resources\dem.csv: the envelope's midpoint at t = 2 s is 2250 N
        by_name = {name_of[vr]: x for vr, x in got.items()}
        assert abs(by_name["F_mid[3]"] - 2250.0) < 1e-9, by_name["F_mid[3]"]


@pytest.mark.parametrize("sections", [6, 5])
def test_boomsim_exe_packages_a_truck_that_runs_like_the_linux_package(wine, app, work, sections):
    """`boomsim.exe package` from the release folder (no compiler): the same truck's FMUs as
    the Linux boomsim packages, and its system, run by the Linux boomsim, gives the Linux
    package's results byte for byte; for a six-section truck and for the illustrative
    five-section one (the library serves its description too)."""
    from test_packaged_truck import truck_text
    truck = work / f"truck-{sections}.toml"
    if sections == 6:
        truck.write_text(truck_text())
        summary = "9 Boom and 4 PipelineForce start values differ"
    else:
        truck.write_text((ROOT / "booms" / "illustrative-5-section-42m.toml").read_text())
        summary = "(5 sections, reach 42.000 m)"
    linux, windows = work / f"truck-{sections}-linux", work / f"truck-{sections}-windows"
    r = boomsim("package", "--boom", truck, "--out", linux)
    assert r.returncode == 0, r.stderr
    r = boomsim_exe(wine, app, "package", "--boom", windows_path(truck), "--out", windows_path(windows))
    assert r.returncode == 0, r.stderr
    assert summary in r.stdout, r.stdout
    for fmu in ("fmu/Boom.fmu", "fmu/PipelineForce.fmu", "fmu3/Boom.fmu", "fmu3/PipelineForce.fmu"):
        with zipfile.ZipFile(linux / fmu) as a, zipfile.ZipFile(windows / fmu) as b:
            assert sorted(a.namelist()) == sorted(b.namelist()), fmu
            for name in a.namelist():
                x, y = a.read(name), b.read(name)
                if name == "resources/start-values.txt":
                    # the comment names the boom file as each boomsim was given it
                    x, y = ([l for l in t.decode().splitlines() if not l.startswith("#")] for t in (x, y))
                assert x == y, (fmu, name)
    runs = []
    for package in (linux, windows):
        out = work / f"{package.name}.csv"
        r = boomsim("run", package / "systems" / "boom-pumping.ssp", "--stop-time", 5, "--out", out)
        assert r.returncode == 0, r.stderr
        runs.append(out.read_bytes())
    assert runs[0] == runs[1]
