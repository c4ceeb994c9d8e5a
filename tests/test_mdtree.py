"""The scripts read model descriptions through the project's one reader (`boomsim info
--xml-tree`, scripts/mdtree.py): the tree it gives is ElementTree's, element for element
and attribute for attribute in order, for every committed model description and for a
file with escapes; a malformed file is refused naming line and column."""
import sys
import xml.etree.ElementTree as ET

import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "scripts"))
import mdtree  # noqa: E402

FILES = sorted((ROOT / "modelDescription").glob("**/*.xml"))


def same(ours, theirs, where):
    assert ours.tag == theirs.tag, where
    assert list(ours.attrib.items()) == list(theirs.attrib.items()), f"{where}/{ours.tag}"
    assert len(ours) == len(theirs), f"{where}/{ours.tag}"
    for a, b in zip(ours, theirs):
        same(a, b, f"{where}/{ours.tag}")


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_the_tree_is_elementtrees(path):
    same(mdtree.parse(path), ET.parse(path).getroot(), path.name)


def test_escapes_and_nesting(tmp_path):
    path = tmp_path / "m.xml"
    path.write_text('<?xml version="1.0" encoding="UTF-8"?>\n<!-- a comment -->\n'
                    '<r b="&quot;&lt;&amp;&#10;&#9;é" a="2">text<c><d x="1"/></c><c/></r>\n',
                    encoding="utf-8")
    root = mdtree.parse(path)
    same(root, ET.parse(path).getroot(), "m.xml")
    assert root.get("b") == '"<&\n\té'
    assert [e.tag for e in root.iterfind("c/d")] == ["d"] and len(root.findall("c")) == 2


def test_a_malformed_file_names_line_and_column(tmp_path):
    path = tmp_path / "bad.xml"
    path.write_text("<a>\n  <b>\n</a>\n", encoding="utf-8")
    with pytest.raises(mdtree.ParseError, match=r"line 3, column"):
        mdtree.parse(path)
