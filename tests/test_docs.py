"""The README and the pages under docs/ say what exists: every relative link (`[..](path)`,
`![..](path)`) points to a file of the checkout, and a `#anchor` into a Markdown page to one
of its headings (GitHub's slugs); every `boomsim` command line shown — in code blocks and in
inline code — names a subcommand that exists and only options that `boomsim <sub> --help`
lists for it. The truth comes from target/release/boomsim itself."""
import functools
import re

import pytest

from conftest import ROOT, boomsim

PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
FENCE = re.compile(r"^\s{0,3}(```|~~~)")


def rel(path):
    return path.relative_to(ROOT)


def split_code(text):
    """(code, prose) of a Markdown text, each a list of (line number, line) — code: the
    lines of fenced and indented code blocks (an indented block's four spaces removed);
    prose: every other line (code lines blank, so that offsets in the joined prose keep
    their line numbers)."""
    code, prose = [], []
    fence, previous_blank, in_indented = None, True, False
    for n, line in enumerate(text.split("\n"), 1):
        m = FENCE.match(line)
        if fence:
            if m and m.group(1) == fence:
                fence = None
            else:
                code.append((n, line))
            prose.append((n, ""))
            continue
        if m:
            fence = m.group(1)
            prose.append((n, ""))
            continue
        indented = line.startswith("    ") and line.strip() and (previous_blank or in_indented)
        if indented:
            code.append((n, line[4:]))
            prose.append((n, ""))
        else:
            prose.append((n, line))
        in_indented = bool(indented) or (in_indented and not line.strip())
        previous_blank = not line.strip()
    return code, prose


# --- links -------------------------------------------------------------------------------

INLINE_CODE = re.compile(r"(`+)(.+?)\1", re.S)
LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
REFERENCE = re.compile(r"^\s{0,3}\[[^\]]+\]:\s+<?(\S+?)>?(?:\s|$)", re.M)
SCHEME = re.compile(r"^[a-zA-Z][a-zA-Z0-9+.-]*:")
HEADING = re.compile(r"^\s{0,3}(#{1,6})\s+(.*?)\s*#*\s*$")


def prose_text(page):
    """The page's prose, inline code blanked (a link inside code is not a link)."""
    _, prose = split_code(page.read_text())
    text = "\n".join(line for _, line in prose)
    return INLINE_CODE.sub(lambda m: " " * len(m.group(0)), text)


def slug(heading):
    """GitHub's anchor of a heading: markup dropped, lower case, every character but
    letters, digits, `_`, `-` and spaces removed, spaces turned into hyphens."""
    s = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # links and images: their text
    s = re.sub(r"<[^>]+>", "", s).replace("`", "").strip().lower()
    s = "".join(c for c in s if c.isalnum() or c in "_- ")
    return s.replace(" ", "-")


@functools.lru_cache(maxsize=None)
def anchors(page):
    """Every heading anchor of a Markdown page (duplicates get -1, -2, … as on GitHub)."""
    seen, out = {}, set()
    _, prose = split_code(page.read_text())
    for _, line in prose:
        m = HEADING.match(line)
        if not m:
            continue
        s = slug(m.group(2))
        k = seen.get(s, 0)
        seen[s] = k + 1
        out.add(s if k == 0 else f"{s}-{k}")
    return frozenset(out)


def links(page):
    """(line number, target) of every link in the page."""
    text = prose_text(page)
    for m in [*LINK.finditer(text), *REFERENCE.finditer(text)]:
        yield text.count("\n", 0, m.start(1)) + 1, m.group(1)


def link_problem(page, target):
    """Why `target` (a link in `page`) does not resolve, or None."""
    if SCHEME.match(target) or target.startswith("//"):
        return None  # not relative
    path, _, anchor = target.partition("#")
    dest = (page.parent / path).resolve() if path else page
    try:
        dest.relative_to(ROOT)
    except ValueError:
        return f"{path} lies outside the checkout"
    if not dest.exists():
        return f"{path} does not exist"
    if anchor and dest.suffix == ".md" and anchor not in anchors(dest):
        return f"{rel(dest)} has no heading with the anchor #{anchor}"
    return None


def test_pages_exist():
    names = {p.name for p in PAGES}
    for page in ("study.md", "envelope.md", "dem.md", "fmus.md", "orchestrator.md",
                 "windows.md", "development.md"):
        assert page in names, f"docs/{page} is missing"


def test_every_relative_link_points_to_what_exists():
    bad = [f"{rel(page)}:{n}: ({target}): {why}"
           for page in PAGES for n, target in links(page)
           for why in [link_problem(page, target)] if why]
    assert not bad, "broken links:\n" + "\n".join(bad)


def test_the_link_check_sees_links_and_anchors():
    """The checks above would catch a broken link: the README links the docs pages and the
    pictures, and anchors are checked."""
    readme = ROOT / "README.md"
    targets = {t for _, t in links(readme)}
    assert "docs/images/figure6.png" in targets and "docs/images/sweep.png" in targets
    assert "docs/study.md" in targets
    assert link_problem(readme, "docs/no-such-page.md") is not None
    assert link_problem(readme, "docs/study.md#no-such-heading") is not None
    assert link_problem(readme, "docs/study.md#the-uncertainty-budget") is None
    assert slug("Boom FMU (`Boom.fmu`)") == "boom-fmu-boomfmu"
    assert slug("SSP 1.0: what is followed") == "ssp-10-what-is-followed"


# --- boomsim command lines ---------------------------------------------------------------

OPTION_IN_HELP = re.compile(r"^\s+(?:-\w, )?(--[a-z0-9][a-z0-9-]*)", re.M)
COMMAND_IN_HELP = re.compile(r"^  ([a-z][a-z0-9-]*)\s{2,}\S", re.M)
# `boomsim` (any path before it, `.exe` after) followed by a word on the same logical line
INVOCATION = re.compile(r"(?<![\w$-])boomsim(?:\.exe)?[ \t]+(?=\S)")
OPTION_SHOWN = re.compile(r"(?<![\w-])--[a-z0-9][a-z0-9-]*")
# where a shown command ends: a shell separator, a quote, a comment, or a pipe into a program
END = re.compile(r"&&|;|\"|'|`|\s#\s|\s#$|\|\s+[a-z]")
COMMENT = re.compile(r"(^|\s)#(\s|$)")


@functools.lru_cache(maxsize=None)
def help_text(command):
    """`boomsim <command> --help` (command: a tuple of words, () for the top level)."""
    p = boomsim(*command, "--help")
    assert p.returncode == 0, f"boomsim {' '.join(command)} --help failed: {p.stderr}"
    return p.stdout


def help_section(text, title):
    """The lines of a clap help section (`Commands:`, `Options:`)."""
    m = re.search(rf"^{title}:\n(.*?)(?:\n\n(?=\S)|\Z)", text, re.S | re.M)
    return m.group(1) if m else ""


@functools.lru_cache(maxsize=None)
def subcommands(command=()):
    return frozenset(COMMAND_IN_HELP.findall(help_section(help_text(command), "Commands")))


@functools.lru_cache(maxsize=None)
def options(command):
    return frozenset(OPTION_IN_HELP.findall(help_section(help_text(command), "Options")))


def logical_lines(page):
    """(segments, text) of every place a command can be shown: code lines and inline code
    spans. A code line continues the one before it when that one ends in `\\` (a shell
    continuation) or when it starts with white space (a synopsis wrapped over lines).
    segments maps offsets of text to line numbers: a list of (offset, line number)."""
    code, prose = split_code(page.read_text())
    pending, previous = None, None
    for n, line in code:
        continues = pending is not None and previous == n - 1 and (
            pending[1].endswith("\\") or line[:1].isspace())
        if continues:
            segments, text = pending
            text = text[:-1] if text.endswith("\\") else text
            segments.append((len(text) + 1, n))
            pending = (segments, text + " " + line)
        else:
            if pending:
                yield pending
            pending = ([(0, n)], line)
        previous = n
    if pending:
        yield pending
    text = "\n".join(line for _, line in prose)
    for m in INLINE_CODE.finditer(text):
        start = m.start(2)
        first = text.count("\n", 0, start) + 1
        span = m.group(2)
        segments = [(0, first)] + [(i + 1, first + k + 1)
                                   for k, i in enumerate(j for j, c in enumerate(span) if c == "\n")]
        yield segments, span.replace("\n", " ")


def line_at(segments, offset):
    return max(n for o, n in segments if o <= offset)


def shown_commands(page):
    """(line number, command words, [(line number, option)]) of every boomsim command line
    shown in the page."""
    for segments, text in logical_lines(page):
        for m in INVOCATION.finditer(text):
            if COMMENT.search(text[:m.start()]):
                continue  # inside a comment (`# boomsim part`, the header of a part file)
            rest = text[m.end():]
            end = END.search(rest)
            rest = rest[:end.start()] if end else rest
            # stop at the next boomsim on the same line
            nxt = INVOCATION.search(rest)
            rest = rest[:nxt.start()] if nxt else rest
            words = rest.split()
            command = [words[0]] if words else []
            if words and words[0] in ("envelope", "dem") and len(words) > 1 \
                    and words[1] in subcommands((words[0],)):
                command.append(words[1])
            shown = [(line_at(segments, m.end() + o.start()), o.group(0))
                     for o in OPTION_SHOWN.finditer(rest)]
            yield line_at(segments, m.start()), command, shown


def command_problems(page):
    for n, command, shown in shown_commands(page):
        if not command:
            continue
        if command[0].startswith("-"):
            known = options(())
            command = []
        elif command[0] not in subcommands():
            yield (f"{rel(page)}:{n}: `boomsim {command[0]}`: no such subcommand "
                   f"(boomsim has {', '.join(sorted(subcommands()))})")
            continue
        else:
            known = options(tuple(command))
        for line, option in shown:
            if option not in known:
                yield (f"{rel(page)}:{line}: `boomsim {' '.join(command)}` has no option {option} "
                       f"(it has {', '.join(sorted(known))})")


def test_help_is_parsed():
    """The truth is read from the tool: the subcommands and a few options of each."""
    assert {"run", "study", "envelope", "dem", "nonlinear", "info", "check"} <= subcommands()
    assert "merge" in subcommands(("envelope",))
    assert {"slump", "pipe"} <= subcommands(("dem",))
    assert {"--stop-time", "--step", "--param", "--out"} <= options(("run",))
    assert {"--sweep", "--samples", "--force-table"} <= options(("study",))
    assert {"--shard", "--shards", "--poses"} <= options(("envelope",))
    assert options(("envelope", "merge")) == {"--out", "--force", "--help"}
    assert {"--calibrate", "--target-mm"} <= options(("dem", "slump"))
    assert {"--bend-radius", "--drive-tau"} <= options(("dem", "pipe"))
    assert "--calibrate" not in options(("dem", "pipe"))


def test_every_shown_command_is_found():
    """The scan finds the command lines of code blocks (continued with `\\`) and of inline
    code, with their options."""
    found = {}
    for page in PAGES:
        for _, c, s in shown_commands(page):
            found.setdefault((rel(page).as_posix(), " ".join(c)), []).extend(o for _, o in s)
    assert ("README.md", "study") in found
    assert "--sweep" in found[("README.md", "study")]
    assert ("docs/envelope.md", "envelope merge") in found
    assert ("docs/dem.md", "dem pipe") in found and ("docs/dem.md", "dem slump") in found
    pipe = [o for page in PAGES for _, c, s in shown_commands(page) if c == ["dem", "pipe"] for _, o in s]
    assert "--drive-tau" in pipe and "--fill-time" in pipe  # on continuation lines


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(rel(p)))
def test_every_boomsim_command_line_names_what_exists(page):
    bad = list(command_problems(page))
    assert not bad, "command lines that boomsim does not accept:\n" + "\n".join(bad)
