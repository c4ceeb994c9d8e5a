"""The study's report as a reader gets it: report.html opened in headless Chromium with the
network blocked (scripts/browser_check.py: no console error, no request leaving the file, every
figure and table laid out inside the page width on screen and at the A4 print width), and
report.pdf as printed (pages rendered and not blank, A4, fonts embedded, the figures vectors,
the text searchable: the verdict, the Result section, the budget table and every figure's
caption). On the default study (scripts/study.sh's case) and on a study whose containment fails
(a system whose Boom gets no force radius), which must say FAIL in the first lines of page 1.
The screenshots and first pages are kept in target/report-check/."""
import pathlib
import re
import shutil
import subprocess
import sys
import zipfile

import pytest

from conftest import ROOT, boomsim

sys.path.insert(0, str(ROOT / "scripts"))
import browser_check  # noqa: E402

ARTIFACTS = ROOT / "target" / "report-check"
SSP = ROOT / "target" / "systems" / "boom-pumping.ssp"


def need(program):
    if shutil.which(program) is None:
        pytest.fail(f"{program} is missing: bash scripts/setup.sh report")


@pytest.fixture(scope="module")
def studies(tmp_path_factory):
    """The default study and a failing one, each with --pdf."""
    for p in ("chromium", "pdftoppm", "pdftotext", "pdfinfo", "pdffonts", "pdfimages"):
        need(p)
    base = tmp_path_factory.mktemp("report")
    default = base / "default study #1"  # a folder name a URL must encode
    r = boomsim("study", "--sweep", "pf.stroke_period=1.5..8:53", "--pdf", "--out", default)
    assert r.returncode == 0, r.stderr
    # the same system with the Boom's force radius inputs unconnected: bounds of zero width
    miswired = base / "miswired.ssp"
    with zipfile.ZipFile(SSP) as src, zipfile.ZipFile(miswired, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "SystemStructure.ssd":
                data = re.sub(rb'\s*<ssd:Connection [^>]*startConnector="F_rad\[\d\]"[^>]*/>',
                              b"", data)
            dst.writestr(item, data)
    failing = base / "failing"
    r = boomsim("study", miswired, "--samples", "20", "--per-stroke", "none", "--pdf",
                "--out", failing)
    assert r.returncode == 1 and "study check failed (containment" in r.stderr, r.stderr
    return {"default": default, "failing": failing}


def text(pdf, *pages):
    args = ["pdftotext"] + (["-f", str(pages[0]), "-l", str(pages[1])] if pages else [])
    out = subprocess.run(args + [str(pdf), "-"], capture_output=True, text=True, check=True)
    return out.stdout


def squeeze(s):
    return " ".join(s.split())


def pgm_dark_fraction(path):
    """The share of a greyscale PGM's pixels darker than near-white."""
    data = path.read_bytes()
    fields = data.split(maxsplit=4)
    assert fields[0] == b"P5", path
    width, height, depth = int(fields[1]), int(fields[2]), int(fields[3])
    pixels = fields[4][: width * height]
    return sum(1 for p in pixels if p < 0.9 * depth) / (width * height)


@pytest.mark.parametrize("which", ["default", "failing"])
def test_the_html_opens_in_a_browser_with_nothing_fetched(studies, which):
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    shot = ARTIFACTS / f"{which}-screenshot.png"
    findings = browser_check.check(studies[which] / "report.html", screenshot=shot)
    assert findings["problems"] == [], findings
    assert findings["console_errors"] == [] and findings["blocked_requests"] == []
    assert findings["requests"] == [(studies[which] / "report.html").resolve().as_uri()]
    want = ["figure5", "figure6"] + (["sweep"] if which == "default" else [])
    assert [f["id"] for f in findings["figures"]] == want
    assert all(f["width"] > 300 and f["height"] > 100 for f in findings["figures"])
    assert findings["tables"] >= 8
    assert shot.read_bytes().startswith(b"\x89PNG\r\n\x1a\n") and shot.stat().st_size > 10_000
    html = (studies[which] / "report.html").read_text()
    assert "<p>|" not in html, "every Markdown table became a table"


@pytest.mark.parametrize("which", ["default", "failing"])
def test_the_pdf_is_a_searchable_a4_document_with_vector_figures(studies, which, tmp_path):
    pdf = studies[which] / "report.pdf"
    assert pdf.read_bytes().startswith(b"%PDF-")
    info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True, check=True).stdout
    pages = int(re.search(r"^Pages:\s+(\d+)", info, re.M).group(1))
    assert 3 <= pages <= 40, info
    assert re.search(r"^Page size:\s+59[45]\.\d+ x 84[12]\.\d+ pts \(A4\)", info, re.M), info
    fonts = subprocess.run(["pdffonts", str(pdf)], capture_output=True, text=True,
                           check=True).stdout.splitlines()[2:]
    assert fonts and all(line.split()[-5] == "yes" for line in fonts), fonts  # emb column
    images = subprocess.run(["pdfimages", "-list", str(pdf)], capture_output=True, text=True,
                            check=True).stdout.splitlines()[2:]
    assert images == [], "the figures are vectors, no picture in the PDF"
    # every page rendered and not blank
    subprocess.run(["pdftoppm", "-r", "20", "-gray", str(pdf), str(tmp_path / "p")], check=True)
    rendered = sorted(tmp_path.glob("p-*.pgm"))
    assert len(rendered) == pages
    for page in rendered:
        assert pgm_dark_fraction(page) > 0.002, f"{page.name} is blank"
    subprocess.run(["pdftoppm", "-r", "60", "-png", "-f", "1", "-l", "1", "-singlefile",
                    str(pdf), str(ARTIFACTS / f"{which}-page1")], check=True)
    # the text: verdict, Result, budget table, every figure's caption, page numbers
    whole = squeeze(text(pdf))
    report = (studies[which] / "report.md").read_text()
    verdict = "PASS" if which == "default" else "FAIL"
    for want in [f"Verdict: {verdict}", "Result", "Containment: " + verdict,
                 "What the bound rests on: the uncertainty budget", "everything (the study)",
                 f"page 1 of {pages}", f"page {pages} of {pages}", "Written by boomsim"]:
        assert want in whole, f"{which}: the PDF's text lacks {want!r}"
    captions = re.findall(r"^!\[(.*)\]\(\w+\.svg\)$", report, re.M)
    assert len(captions) == (3 if which == "default" else 2)
    for caption in captions:
        assert squeeze(caption) in whole, f"{which}: caption {caption[:40]!r} not in the PDF"
    first = [line for line in text(pdf, 1, 1).splitlines() if line.strip()][:12]
    assert any(f"Verdict: {verdict}" in line for line in first), first
    if which == "failing":
        assert any("FAIL" in line and "containment" in line for line in first), first
