"""A model description's element tree as the project's one reader of model descriptions
parses it (`boomsim info --xml-tree`, the fmi-description crate), with the part of
ElementTree's Element interface the scripts use: tag, attrib (in document order), get,
iteration and indexing over the child elements, len, find, findall and iterfind with
paths of child tags ("A/B").

The boomsim binary is $BOOMSIM if set, else target/release/boomsim (scripts/package.sh
builds it).
"""
import json
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class ParseError(Exception):
    """The file is not well-formed XML (the message names line and column), or cannot be
    read."""


class Element:
    """One element of the tree."""

    def __init__(self, node):
        self.tag = node["tag"]
        self.attrib = dict(node["attributes"])
        self._children = [Element(c) for c in node["children"]]

    def get(self, key, default=None):
        return self.attrib.get(key, default)

    def __iter__(self):
        return iter(self._children)

    def __len__(self):
        return len(self._children)

    def __getitem__(self, i):
        return self._children[i]

    def iterfind(self, path):
        """The elements at `path`, child tags separated by "/", in document order."""
        found = [self]
        for tag in path.split("/"):
            found = [c for e in found for c in e._children if c.tag == tag]
        return iter(found)

    def findall(self, path):
        return list(self.iterfind(path))

    def find(self, path):
        return next(self.iterfind(path), None)


def boomsim():
    """The boomsim binary that reads the files."""
    path = os.environ.get("BOOMSIM") or os.path.join(ROOT, "target", "release", "boomsim")
    if not os.path.isfile(path):
        raise ParseError(f"{path} does not exist (build it: cargo build --release -p orchestrator, "
                         "or scripts/package.sh)")
    return path


def parse(path):
    """The root element of the model description at `path` (a .xml file or an FMU)."""
    r = subprocess.run([boomsim(), "info", "--xml-tree", os.fspath(path)], capture_output=True,
                       text=True, encoding="utf-8")
    if r.returncode != 0:
        message = r.stderr.strip().removeprefix("boomsim: ")
        raise ParseError(message.removeprefix(f"{os.fspath(path)}: "))
    return Element(json.loads(r.stdout))
