"""The README's variable tables are the ones generated from the model descriptions."""
import re
import subprocess
import sys

from conftest import ROOT


def test_readme_variable_table_matches_model_description():
    readme = (ROOT / "README.md").read_text()
    for block in re.finditer(r"<!-- variables:(\w+):begin -->\n(.*?)\n<!-- variables:\1:end -->", readme, re.S):
        name, table = block.group(1), block.group(2)
        generated = subprocess.run(
            [sys.executable, str(ROOT / "scripts" / "variables_table.py"),
             str(ROOT / "modelDescription" / f"{name}.xml")],
            capture_output=True, text=True, check=True).stdout.strip()
        assert table.strip() == generated, f"README table for {name} is stale: regenerate it"
    assert "<!-- variables:Boom:begin -->" in readme
