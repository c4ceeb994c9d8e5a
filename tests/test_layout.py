"""The workspace's layout: no source file imports another that (through any chain) imports
it back, and the co-simulation engine depends on no model crate."""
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
