"""The FMUs' variable tables in docs/fmus.md are the ones generated from the model
descriptions (scripts/variables_table.py), and no other page holds a stale copy."""
import re
import subprocess
import sys

from conftest import ROOT

BLOCK = re.compile(r"<!-- variables:(\w+):begin -->\n(.*?)\n<!-- variables:\1:end -->", re.S)
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def generated(name):
    return subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "variables_table.py"),
         str(ROOT / "modelDescription" / f"{name}.xml")],
        capture_output=True, text=True, check=True).stdout.strip()


def test_fmus_page_has_both_variable_tables():
    blocks = dict((m.group(1), m.group(2)) for m in BLOCK.finditer((ROOT / "docs" / "fmus.md").read_text()))
    assert set(blocks) == {"Boom", "PipelineForce"}, f"docs/fmus.md has tables for {sorted(blocks)}"


def test_variable_tables_match_model_descriptions():
    for page in PAGES:
        for block in BLOCK.finditer(page.read_text()):
            name, table = block.group(1), block.group(2)
            assert table.strip() == generated(name), (
                f"{page.relative_to(ROOT)}: the table for {name} is stale: regenerate it with "
                f"python3 scripts/variables_table.py modelDescription/{name}.xml")
