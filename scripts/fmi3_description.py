#!/usr/bin/env python3
"""Generates the FMI 3.0 model description of an FMU from its FMI 2.0 one.

usage: fmi3_description.py IN_2_0.xml OUT_3_0.xml
       fmi3_description.py --check IN_2_0.xml OUT_3_0.xml

The first form writes OUT (to OUT.tmp, then renamed: a crash never leaves a half-written
file). --check writes nothing and exits with 1, naming the first differing line, if OUT is
not exactly what the first form would write. The same binary serves both FMI versions, so
the FMI 2.0 file is the one to edit; modelDescription/fmi3/<name>.xml is generated from
modelDescription/<name>.xml by these rules (anything they do not cover is an error, never
silently dropped):

1. Root: <fmiModelDescription fmiVersion="3.0" modelName instantiationToken> where the
   instantiationToken is the 2.0 guid; description, author, version, generationTool (its
   "fmi2-export" read as "fmi3-export") and variableNamingConvention (which must be
   "structured") are copied, numberOfEventIndicators
   is dropped. The XML declaration is followed by a comment naming the 2.0 file (relative
   to the repository root) and this script.
2. CoSimulation: modelIdentifier, needsExecutionTool, canBeInstantiatedOnlyOncePerProcess and
   canHandleVariableCommunicationStepSize are copied; canGetAndSetFMUState,
   canSerializeFMUState and providesDirectionalDerivatives take the 2.0 canGetAndSetFMUstate,
   canSerializeFMUstate and providesDirectionalDerivative; providesAdjointDerivatives,
   providesIntermediateUpdate, canReturnEarlyAfterIntermediateUpdate and hasEventMode are
   "false" and maxOutputDerivativeOrder is "0". Other 2.0 attributes (canInterpolateInputs,
   canRunAsynchronuously, canNotUseMemoryManagementFunctions) have no 3.0 counterpart.
3. UnitDefinitions and DefaultExperiment are copied as they are; LogCategories too, with
   "fmi2" in a category's description replaced by "fmi3". TypeDefinitions, ModelExchange
   and other elements are not handled (an error).
4. ModelVariables: first <Float64 name="time" valueReference="0" causality="independent"
   variability="continuous" description="Simulation time" unit="s"/> (no unit if "s" is not
   a defined unit; a 2.0 variable with valueReference 0 or named time is an error). Then
   the 2.0 variables in file order. A run of consecutive ScalarVariables base[k],
   base[k+1], ... (contiguous ascending indices, same type, causality, variability,
   initial and type attributes other than start) becomes ONE array variable `base` with
   the first element's valueReference and a child <Dimension start="N"/>; an element that
   cannot join its run (a gap, other attributes, a base used twice) is an error naming it,
   as is any other name with brackets (x[1,2], a[1].b). Other variables stay scalars with
   their name and valueReference; two 3.0 variables with one valueReference are an error.
   Real, Integer, Boolean, String become Float64, Int32, Boolean, String (no String
   arrays). Attributes: name, valueReference, causality, variability (always written: the
   2.0 default "continuous" when absent, as the 3.0 default differs), initial (if given),
   description, the type element's declaredType, quantity, unit, displayUnit,
   relativeQuantity, min, max, nominal, unbounded, and start: an array's is the elements'
   start texts as written, joined by single spaces (all elements or none have one); a
   String's is a child <Start value="..."/>.
   An array's description is the elements' one if they are all equal. Otherwise the
   descriptions, split into maximal runs of digits and of non-digits, must have equal
   lengths and differ only at digit runs, where each element has its own index k; those
   positions become "k", and " (k = 1…N)" (first index 1) or " (element i = 1…N is
   k = K0…K1)" is appended. "Mass of rod 1" ... "Mass of rod 7" gives "Mass of rod k
   (k = 1…7)"; a digit equal in every element (the 1 of "c[1] is unused") stays.
5. ModelStructure: <Output valueReference> for every output, then <InitialUnknown
   valueReference> for every output with initial approx or calculated (the 2.0 default)
   and every calculatedParameter, in variable order (the 2.0 lists must hold exactly
   these). dependencies is the union over the variable's elements of their 2.0 Unknowns:
   omitted if any of them omits it (depends on everything), "" if all are "", else the
   3.0 valueReferences of the variables holding the 2.0 indices (deduplicated, sorted).
   dependenciesKind is not handled (an error).
6. Output: UTF-8, 2-space indentation, attributes in a fixed order, a trailing newline;
   the same input always gives the same bytes.
"""
import os
import re
import sys
import mdtree
from dataclasses import dataclass
from xml.sax.saxutils import escape

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String"}
TYPE_ATTRIBUTES = {  # the 2.0 type element's attributes that are copied, in output order
    "Real": ("declaredType", "quantity", "unit", "displayUnit", "relativeQuantity", "min", "max",
             "nominal", "unbounded"),
    "Integer": ("declaredType", "quantity", "min", "max"),
    "Boolean": ("declaredType",),
    "String": ("declaredType",),
}
VARIABLE_ATTRIBUTES = ("name", "valueReference", "causality", "variability", "initial", "description")
ROOT_ATTRIBUTES = ("fmiVersion", "modelName", "guid", "description", "author", "version",
                   "generationTool", "variableNamingConvention", "numberOfEventIndicators")
COSIM_COPIED = {  # 3.0 name: 2.0 name, in output order
    "modelIdentifier": "modelIdentifier",
    "needsExecutionTool": "needsExecutionTool",
    "canBeInstantiatedOnlyOncePerProcess": "canBeInstantiatedOnlyOncePerProcess",
    "canGetAndSetFMUState": "canGetAndSetFMUstate",
    "canSerializeFMUState": "canSerializeFMUstate",
    "providesDirectionalDerivatives": "providesDirectionalDerivative",
    "canHandleVariableCommunicationStepSize": "canHandleVariableCommunicationStepSize",
}
COSIM_FIXED = {"providesAdjointDerivatives": "false", "maxOutputDerivativeOrder": "0",
               "providesIntermediateUpdate": "false", "canReturnEarlyAfterIntermediateUpdate": "false",
               "hasEventMode": "false"}
COSIM_DROPPED = {"canInterpolateInputs", "maxOutputDerivativeOrder", "canRunAsynchronuously",
                 "canNotUseMemoryManagementFunctions"}
TOP_LEVEL = ("CoSimulation", "UnitDefinitions", "LogCategories", "DefaultExperiment",
             "ModelVariables", "ModelStructure")
ELEMENT = re.compile(r"(.+)\[(\d+)\]")
TIME = {"name": "time", "valueReference": "0", "causality": "independent",
        "variability": "continuous", "description": "Simulation time"}


class Error(Exception):
    """A 2.0 description these rules cannot convert."""


@dataclass
class Scalar:
    """One 2.0 ScalarVariable: its 1-based index, attributes, type element and start."""
    index: int
    attrs: dict
    type: str
    type_attrs: dict
    start: str | None

    @property
    def name(self):
        return self.attrs["name"]

    def signature(self):
        """What the elements of one array must share, {attribute: value}."""
        a = self.attrs
        return {"type": self.type, "causality": a.get("causality", "local"),
                "variability": a.get("variability", "continuous"), "initial": a.get("initial"),
                **self.type_attrs}


@dataclass
class Variable:
    """One 3.0 variable: a scalar, or an array of the 2.0 elements base[k0..k0+N-1]."""
    name: str
    elements: list
    first_index: int | None = None  # k of the first element (None: a scalar)

    @property
    def valueReference(self):
        return self.elements[0].attrs["valueReference"]


def escaped(value):
    """`value` escaped for a double-quoted XML attribute."""
    return escape(value, {'"': "&quot;", "\n": "&#10;", "\r": "&#13;", "\t": "&#9;"})


def attributes(pairs):
    """` a="..." b="..."` of the (name, value) pairs, None values left out."""
    return "".join(f' {k}="{escaped(v)}"' for k, v in pairs if v is not None)


def tag(name, pairs, close=True):
    """The start tag `<name a="..." ...>`, or the empty element `<name .../>`."""
    return f"<{name}{attributes(pairs)}{'/>' if close else '>'}"


def inline(el):
    """`el` and its children on one line, attributes in their file order."""
    if len(el) == 0:
        return tag(el.tag, el.attrib.items())
    return tag(el.tag, el.attrib.items(), close=False) + "".join(map(inline, el)) + f"</{el.tag}>"


def read_scalar(index, sv):
    """The Scalar of the 2.0 ScalarVariable `sv`, checking it holds nothing these rules drop."""
    name = sv.get("name")
    extra = set(sv.attrib) - set(VARIABLE_ATTRIBUTES)
    if extra:
        raise Error(f"variable {name}: attribute {sorted(extra)[0]} is not handled")
    if len(sv) != 1 or sv[0].tag not in TYPES:
        raise Error(f"variable {name}: expected exactly one Real, Integer, Boolean or String element")
    t = sv[0]
    type_attrs = {k: v for k, v in t.attrib.items() if k != "start"}
    extra = set(type_attrs) - set(TYPE_ATTRIBUTES[t.tag])
    if extra:
        raise Error(f"variable {name}: attribute {sorted(extra)[0]} of {t.tag} is not handled")
    return Scalar(index, dict(sv.attrib), t.tag, type_attrs, t.get("start"))


def group(scalars):
    """The 3.0 variables: runs of base[k], base[k+1], ... as arrays, the others as scalars."""
    variables, seen = [], set()
    for s in scalars:
        m = ELEMENT.fullmatch(s.name)
        last = variables[-1] if variables else None
        if m and last and last.first_index is not None and last.name == m[1]:
            previous = last.elements[-1]
            if int(m[2]) != last.first_index + len(last.elements):
                raise Error(f"variable {s.name}: does not continue {previous.name} (array indices "
                            "must be contiguous and ascending)")
            mine, theirs = s.signature(), previous.signature()
            for key in sorted(set(mine) | set(theirs)):
                if mine.get(key) != theirs.get(key):
                    raise Error(f"variable {s.name}: {key} {mine.get(key)!r} differs from "
                                f"{previous.name}'s {theirs.get(key)!r} (array elements must agree)")
            last.elements.append(s)
            continue
        if "[" in s.name and not m:
            raise Error(f"variable {s.name}: not a scalar or a one-dimensional array element base[k]")
        name = m[1] if m else s.name
        if name in seen:
            raise Error(f"variable {s.name}: the name {name} is already used (an array's elements "
                        "must be consecutive)")
        if m and s.type == "String":
            raise Error(f"variable {s.name}: String arrays are not handled")
        seen.add(name)
        variables.append(Variable(name, [s], int(m[2]) if m else None))
    return variables


def array_description(v):
    """The description of the array `v` from its elements' (rule 4), or None."""
    texts = [e.attrs.get("description") for e in v.elements]
    if all(t == texts[0] for t in texts):
        return texts[0]
    if None in texts:
        raise Error(f"variable {v.name}: some elements have a description and some have none")
    tokens = [re.findall(r"\d+|\D+", t) for t in texts]
    if any(len(t) != len(tokens[0]) for t in tokens):
        raise Error(f"variable {v.name}: the elements' descriptions differ in more than their index")
    template = list(tokens[0])
    for pos in range(len(template)):
        column = [t[pos] for t in tokens]
        if any(c != column[0] for c in column):
            for i, (e, c) in enumerate(zip(v.elements, column)):
                if c != str(v.first_index + i):
                    raise Error(f"variable {v.name}: the description of {e.name} has {c!r} where "
                                f"the elements' descriptions differ (only the element's own index may)")
            template[pos] = "k"
    n, k0 = len(v.elements), v.first_index
    suffix = f" (k = 1…{n})" if k0 == 1 else f" (element i = 1…{n} is k = {k0}…{k0 + n - 1})"
    return "".join(template) + suffix


def array_start(v):
    """The start attribute of the array `v`: its elements' starts joined by spaces, or None."""
    starts = [e.start for e in v.elements]
    if all(s is None for s in starts):
        return None
    for e in v.elements:
        if e.start is None or e.start.split() != [e.start]:
            raise Error(f"variable {v.name}: element {e.name} has no start or not a single value "
                        "(all elements or none need one)")
    return " ".join(starts)


def check_time(scalars, variables):
    """Fails if the independent variable time would clash with a 2.0 variable."""
    for s in scalars:
        if s.attrs.get("valueReference") == "0":
            raise Error(f"variable {s.name}: valueReference 0 is reserved for the independent variable time")
    for v in variables:
        if v.name == "time":
            raise Error("variable time: the name is reserved for the independent variable")


def check_value_references(variables):
    """Fails if two 3.0 variables share a valueReference (3.0 has no aliases by reference)."""
    seen = {}
    for v in variables:
        if v.valueReference in seen:
            raise Error(f"variable {v.name}: valueReference {v.valueReference} is also "
                        f"{seen[v.valueReference]}'s")
        seen[v.valueReference] = v.name


def variable_lines(v, units):
    """The 3.0 element of the variable `v` (the independent time if v is None), as lines."""
    if v is None:
        return ["    " + tag("Float64", [*TIME.items(), ("unit", "s" if "s" in units else None)])]
    first = v.elements[0]
    a = dict(first.attrs, name=v.name, variability=first.attrs.get("variability", "continuous"))
    if v.first_index is not None:
        a["description"] = array_description(v)
    attrs = [(k, a.get(k)) for k in VARIABLE_ATTRIBUTES]
    attrs += [(k, first.type_attrs.get(k)) for k in TYPE_ATTRIBUTES[first.type]]
    children = []
    if v.first_index is not None:
        attrs.append(("start", array_start(v)))
        children.append(tag("Dimension", [("start", str(len(v.elements)))]))
    elif first.type == "String":
        if first.start is not None:
            children.append(tag("Start", [("value", first.start)]))
    else:
        attrs.append(("start", first.start))
    element = TYPES[first.type]
    if not children:
        return ["    " + tag(element, attrs)]
    return ["    " + tag(element, attrs, close=False), *("      " + c for c in children),
            f"    </{element}>"]


def read_unknowns(root):
    """The 2.0 ModelStructure as {"Outputs": {index: Unknown}, "InitialUnknowns": {...}}."""
    ms = root.find("ModelStructure")
    sections = {"Outputs": {}, "InitialUnknowns": {}}
    for section in ms if ms is not None else ():
        if section.tag not in sections:
            if len(section):
                raise Error(f"ModelStructure/{section.tag} is not handled")
            continue
        for u in section:
            if "dependenciesKind" in u.attrib:
                raise Error(f"ModelStructure/{section.tag}: dependenciesKind (index {u.get('index')}) "
                            "is not handled")
            sections[section.tag][int(u.get("index"))] = u
    return sections


def is_initial_unknown(s):
    """Whether the 2.0 variable `s` belongs in InitialUnknowns (co-simulation)."""
    c = s.attrs.get("causality", "local")
    return c == "calculatedParameter" or (
        c == "output" and s.attrs.get("initial", "calculated") in ("approx", "calculated"))


def structure_lines(scalars, variables, unknowns):
    """The 3.0 ModelStructure's entries (rule 5), as lines."""
    holder = {e.index: v for v in variables for e in v.elements}
    selected = {"Outputs": lambda s: s.attrs.get("causality") == "output",
                "InitialUnknowns": is_initial_unknown}
    lines = []
    for section, element in (("Outputs", "Output"), ("InitialUnknowns", "InitialUnknown")):
        expected = {s.index for s in scalars if selected[section](s)}
        if set(unknowns[section]) != expected:
            odd = sorted(set(unknowns[section]) ^ expected)[0]
            name = holder[odd].elements[0].name if odd in holder else f"index {odd}"
            raise Error(f"ModelStructure/{section} does not list exactly the variables it should "
                        f"(first difference: {name})")
        for v in variables:
            if v.elements[0].index in expected:
                deps = dependencies(v, unknowns[section], holder)
                lines.append("    " + tag(element, [("valueReference", v.valueReference),
                                                    ("dependencies", deps)]))
    return lines


def dependencies(v, unknowns, holder):
    """The 3.0 dependencies of `v`: the union over its elements' 2.0 Unknowns (None: all)."""
    lists = [unknowns[e.index].get("dependencies") for e in v.elements]
    if None in lists:
        return None
    vrs = set()
    for index in " ".join(lists).split():
        if int(index) not in holder:
            raise Error(f"variable {v.name}: depends on index {index}, which is no variable")
        vrs.add(int(holder[int(index)].valueReference))
    return " ".join(map(str, sorted(vrs)))


def header_lines(root, source):
    """The declaration, the generated-from comment and the root start tag."""
    extra = set(root.attrib) - set(ROOT_ATTRIBUTES)
    if extra:
        raise Error(f"fmiModelDescription: attribute {sorted(extra)[0]} is not handled")
    if root.get("fmiVersion") != "2.0":
        raise Error(f"fmiVersion is {root.get('fmiVersion')!r}, not 2.0")
    if root.get("variableNamingConvention") != "structured":
        raise Error('variableNamingConvention must be "structured"')
    g = root.get
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- Generated from {source} by scripts/fmi3_description.py; do not edit: edit the "
             "FMI 2.0 file and regenerate. -->",
             "<fmiModelDescription" + attributes([("fmiVersion", "3.0"), ("modelName", g("modelName")),
                                                  ("instantiationToken", g("guid"))])]
    if g("description") is not None:
        lines.append("  " + attributes([("description", g("description"))]).lstrip())
    rest = ("author", "version", "generationTool", "variableNamingConvention")
    # the 3.0 FMU is exported by the project's 3.0 layer
    tool = lambda k: g(k).replace("fmi2-export", "fmi3-export") if k == "generationTool" and g(k) else g(k)
    lines.append("  " + attributes([(k, tool(k)) for k in rest]).lstrip() + ">")
    return lines


def cosimulation_line(cs):
    """The 3.0 CoSimulation element (rule 2)."""
    if cs is None or len(cs):
        raise Error("CoSimulation is missing or has child elements (not handled)")
    extra = set(cs.attrib) - set(COSIM_COPIED.values()) - COSIM_DROPPED
    if extra:
        raise Error(f"CoSimulation: attribute {sorted(extra)[0]} is not handled")
    attrs = [(k3, cs.get(k2)) for k3, k2 in COSIM_COPIED.items()] + list(COSIM_FIXED.items())
    return "  " + tag("CoSimulation", attrs)


def copied_lines(root):
    """UnitDefinitions, LogCategories and DefaultExperiment (rule 3)."""
    lines = []
    units, categories = root.find("UnitDefinitions"), root.find("LogCategories")
    if units is not None:
        lines += ["  <UnitDefinitions>", *("    " + inline(u) for u in units), "  </UnitDefinitions>"]
    if categories is not None:
        lines.append("  <LogCategories>")
        for c in categories:
            lines.append("    " + tag(c.tag, [(k, v.replace("fmi2", "fmi3") if k == "description" else v)
                                            for k, v in c.attrib.items()]))
        lines.append("  </LogCategories>")
    de = root.find("DefaultExperiment")
    if de is not None:
        lines.append("  " + inline(de))
    return lines


def generate(path, source):
    """The 3.0 description of the 2.0 file `path` (named `source` in the comment), as text."""
    root = mdtree.parse(path)
    for el in root:
        if el.tag not in TOP_LEVEL:
            raise Error(f"element {el.tag} is not handled")
    if root.find("ModelVariables") is None:
        raise Error("no ModelVariables")
    scalars = [read_scalar(i, sv) for i, sv in enumerate(root.find("ModelVariables"), start=1)]
    variables = group(scalars)
    check_time(scalars, variables)
    check_value_references(variables)
    units = {u.get("name") for u in root.iterfind("UnitDefinitions/Unit")}
    lines = header_lines(root, source)
    lines.append(cosimulation_line(root.find("CoSimulation")))
    lines += copied_lines(root)
    lines.append("  <ModelVariables>")
    for v in [None, *variables]:
        lines += variable_lines(v, units)
    lines += ["  </ModelVariables>", "  <ModelStructure>",
              *structure_lines(scalars, variables, read_unknowns(root)),
              "  </ModelStructure>", "</fmiModelDescription>"]
    return "\n".join(lines) + "\n"


def source_name(path):
    """`path` relative to the repository root (absolute if outside it), with forward slashes."""
    full = os.path.abspath(path)
    rel = os.path.relpath(full, ROOT)
    return (full if rel.startswith("..") else rel).replace(os.sep, "/")


def first_difference(expected, actual):
    """A message naming the first line where `actual` differs from `expected`."""
    e, a = expected.split("\n"), actual.split("\n")
    for n, (x, y) in enumerate(zip(e, a), start=1):
        if x != y:
            return f"line {n} differs:\n  generated: {x}\n  file:      {y}"
    return f"the generated text has {len(e)} lines, the file {len(a)}"


def main():
    args = sys.argv[1:]
    check = args[:1] == ["--check"]
    if check:
        args = args[1:]
    if len(args) != 2:
        sys.exit(__doc__)
    src, out = args
    try:
        text = generate(src, source_name(src))
    except (Error, mdtree.ParseError) as e:
        sys.exit(f"fmi3_description.py: {src}: {e}")
    if check:
        try:
            with open(out, "rb") as f:
                actual = f.read()
        except FileNotFoundError:
            sys.exit(f"fmi3_description.py: {out} does not exist "
                     f"(run scripts/fmi3_description.py {src} {out})")
        if actual != text.encode("utf-8"):
            sys.exit(f"fmi3_description.py: {out} is not what {src} generates (run scripts/"
                     f"fmi3_description.py {src} {out}); "
                     f"{first_difference(text, actual.decode('utf-8', errors='replace'))}")
        print(f"{out} is up to date")
        return
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    with open(out + ".tmp", "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    os.replace(out + ".tmp", out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
