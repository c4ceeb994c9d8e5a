"""The workspace's layout: no source file imports another that (through any chain) imports
it back, the co-simulation engine depends on no model crate, and the layout table of
docs/development.md describes the tree as it is (its folders, crates and modules)."""
import subprocess
import sys

from conftest import ROOT


def test_no_file_level_import_cycle():
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "import_cycles.py"), str(ROOT)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert " 0 cycles" in r.stdout


def test_the_engine_depends_on_no_model_crate():
    r = subprocess.run(["cargo", "tree", "-p", "cosim", "--prefix", "none", "-e", "normal,build,dev"],
                       capture_output=True, text=True, cwd=ROOT, check=True)
    crates = {line.split()[0] for line in r.stdout.splitlines() if line.strip()}
    assert "cosim" in crates
    for model in ("boom-model", "pipeline-force-model", "model-params", "fmu-boom", "fmu-pipeline-force",
                  "dem-excitation", "orchestrator"):
        assert model not in crates, model


def layout_rows():
    """{path: (crate, what)} of the layout table in docs/development.md."""
    text = (ROOT / "docs" / "development.md").read_text(encoding="utf-8")
    section = text.split("\n## Layout\n", 1)[1].split("\n## ", 1)[0]
    rows = {}
    for line in section.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 3 and cells[0].startswith("`") and cells[0].endswith("/`"):
            rows[cells[0].strip("`")] = (cells[1], cells[2])
    return rows


def tracked_top_level_folders():
    out = subprocess.run(["git", "ls-files"], capture_output=True, text=True, cwd=ROOT, check=True).stdout
    return {p.split("/")[0] + "/" for p in out.splitlines() if "/" in p and not p.startswith(".")}


def modules(src):
    """The module names under a crate's src/: files and folders, lib.rs and main.rs aside."""
    names = {p.stem for p in src.glob("*.rs")} - {"lib", "main"}
    names |= {p.name for p in src.iterdir() if p.is_dir() and p.name != "bin"}
    return names


def test_the_layout_table_describes_the_tree():
    """docs/development.md's layout: a row for every tracked top-level folder (docs/ aside)
    and none for a folder that is not there; each crate's row names its package and every
    module of its src/ (a module added, renamed or removed must be written down)."""
    rows = layout_rows()
    folders = {p.split("/")[0] + "/" for p in rows}
    assert folders == tracked_top_level_folders() - {"docs/"}, "layout rows vs the tree"
    for path in rows:
        assert (ROOT / path).is_dir(), f"{path} has a row but is not in the tree"
    for path, (crate, what) in rows.items():
        manifest = ROOT / path / "Cargo.toml"
        if path.count("/") != 1 or not manifest.is_file():
            continue
        package = manifest.read_text(encoding="utf-8").split('name = "', 1)[1].split('"', 1)[0]
        assert crate.startswith(f"`{package}`"), f"{path}: the row says {crate}, Cargo.toml {package}"
        missing = sorted(m for m in modules(ROOT / path / "src") if f"`{m}`" not in what
                         and f"`{m}/`" not in what and f"`src/{m}.rs`" not in what)
        assert not missing, f"{path}: modules not in its layout row: {missing}"
