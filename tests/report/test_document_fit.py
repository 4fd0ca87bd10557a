"""Every catalogue document fits the page: pdflatex, no Overfull \\hbox, and a first page that is not blank.

Each serial catalogue robot x each --what (and --steps), the Euler-angle
documents and the closed mechanisms are compiled in A4 portrait and
landscape; the log must hold no ``Overfull \\hbox``. The first page of each
portrait document is rendered to PNG (pdftoppm, poppler-utils) under
``test-artifacts/pages/`` (or ``$SYMKIN_ARTIFACTS/pages``) for people to look
at, and a grey rendering is checked for ink; every equation tag is read back
from the PDF beside its equation (amsmath sets a tag that does not fit on a
line of its own). The README's fragment example
is run as a user would: the CLI writes the fragment, the user's own
document ``\\input``s it. The width estimate the layout relies on is checked
against widths pdflatex measures.
"""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from symkin import robots
from symkin.report.lecture_documents import WHAT, euler_derivation, robot_derivation
from symkin.core.latex import LectureLatexPrinter
from symkin.report.layout import _SAFETY
from symkin.report.tex_width import tex_width
from support import ROOT

pytestmark = [pytest.mark.symbolic, pytest.mark.slow]  # pdflatex, every robot x every --what

PDFLATEX = shutil.which("pdflatex")
PDFTOPPM = shutil.which("pdftoppm")
PDFTOTEXT = shutil.which("pdftotext")
ARTIFACTS = Path(os.environ.get("SYMKIN_ARTIFACTS", ROOT / "test-artifacts")) / "pages"


def _require(tool, name, package):
    if tool is None:
        if os.environ.get("CI"):
            pytest.fail(f"{name} is missing in CI: .ci/run must install {package}")
        pytest.skip(f"{name} not installed on this machine (CI installs {package})")


def _compile(tex_path: Path) -> tuple[str, int]:
    """``(log, pages)`` of a pdflatex run that must succeed."""
    _require(PDFLATEX, "pdflatex", "TeX Live")
    p = subprocess.run([PDFLATEX, "-interaction=nonstopmode", "-halt-on-error", tex_path.name],
                       cwd=tex_path.parent, capture_output=True, text=True, timeout=300)
    log = tex_path.with_suffix(".log").read_text(errors="replace")
    assert p.returncode == 0, log[-3000:]
    m = re.search(r"Output written on .*?\((\d+) pages?", log.replace("\n", ""))
    assert m, log[-2000:]
    return log, int(m.group(1))


def _overfull(log: str) -> list[str]:
    """Each ``Overfull \\hbox`` message with the line of the source it names."""
    return [m.group(0)[:300] for m in re.finditer(r"Overfull \\hbox \([\d.]+pt too wide\)[^\n]*\n[^\n]*", log)]


def _fits(doc, tmp_path: Path, stem: str, png: bool = False) -> None:
    for orientation in ("portrait", "landscape"):
        tex = tmp_path / f"{stem}_{orientation}.tex"
        doc.write(str(tex), orientation=orientation)
        log, pages = _compile(tex)
        bad = _overfull(log)
        assert not bad, f"{stem} ({orientation}): {len(bad)} overfull lines, e.g. {bad[:3]}"
        assert pages >= 1
        fallen = _fallen_tags(tex.with_suffix(".pdf"))
        assert not fallen, f"{stem} ({orientation}): tags on a line of their own: {fallen[:5]}"
        if png and orientation == "portrait":
            _first_page(tex.with_suffix(".pdf"), stem)


def _words(pdf: Path):
    """``[(page, x0, y0, x1, y1, word, page width)]`` of a PDF, from ``pdftotext -bbox``."""
    _require(PDFTOTEXT, "pdftotext", "poppler-utils")
    out = subprocess.run([PDFTOTEXT, "-bbox", str(pdf), "-"], capture_output=True, text=True, check=True,
                         timeout=120).stdout
    words = []
    for n, page in enumerate(out.split("<page")[1:], 1):
        width = float(re.search(r'width="([\d.]+)"', page).group(1))
        for x0, y0, x1, y1, w in re.findall(r'<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" '
                                            r'yMax="([\d.]+)">([^<]*)</word>', page):
            words.append((n, float(x0), float(y0), float(x1), float(y1), w, width))
    return words


def _fallen_tags(pdf: Path) -> list[str]:
    """Equation tags (``(23)`` at the right margin, with ``lecture eq. 13`` before it) with nothing beside them."""
    words = _words(pdf)
    bad = []
    for n, x0, y0, x1, y1, w, width in words:
        if not re.fullmatch(r"\(\d+\)", w) or x0 < 0.75 * width:
            continue
        page = [v for v in words if v[0] == n]
        tag = [v for v in page if abs(v[4] - y1) < 2.5 and x0 - 90 < v[1] <= x0
               and (v[5] in ("lecture", "eq.", w) or re.fullmatch(r"\d+(-\d+)?[a-z]?", v[5]))]
        left = min(v[1] for v in tag)
        if not any(v[3] < left - 2 and v[2] < y1 and v[4] > y0 for v in page):
            bad.append(f"page {n}: {w}")
    return bad


def _first_page(pdf: Path, stem: str) -> None:
    """Render page 1 to ``ARTIFACTS/<stem>.png`` and check a grey rendering for ink."""
    _require(PDFTOPPM, "pdftoppm", "poppler-utils")
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    subprocess.run([PDFTOPPM, "-f", "1", "-l", "1", "-r", "80", "-png", "-singlefile", str(pdf),
                    str(ARTIFACTS / stem)], check=True, timeout=120)
    assert (ARTIFACTS / f"{stem}.png").stat().st_size > 2000
    grey = pdf.with_name(pdf.stem + "_grey")
    subprocess.run([PDFTOPPM, "-f", "1", "-l", "1", "-r", "40", "-gray", "-singlefile", str(pdf), str(grey)],
                   check=True, timeout=120)
    data = grey.with_suffix(".pgm").read_bytes()
    m = re.match(rb"P5\s+(\d+)\s+(\d+)\s+255\s", data)
    assert m, data[:40]
    w, h = int(m.group(1)), int(m.group(2))
    img = np.frombuffer(data[m.end():m.end() + w * h], dtype=np.uint8).reshape(h, w)
    ink = img < 128
    rows = np.nonzero(ink.any(axis=1))[0]
    assert ink.mean() > 0.004, f"{stem}: page 1 is (nearly) blank ({ink.mean():.4f} dark)"
    assert rows.size and rows[-1] - rows[0] > 0.4 * h, f"{stem}: ink only in a band of page 1"


@pytest.mark.parametrize("what", WHAT)
@pytest.mark.parametrize("name", sorted(robots.CATALOGUE))
def test_catalogue_document_fits_the_page(name, what, tmp_path):
    _fits(robot_derivation(robots.get(name), what), tmp_path, f"{name}_{what}", png=True)


@pytest.mark.parametrize("name", ["planar-3r", "stanford", "panda"])
def test_propagation_steps_fit_the_page(name, tmp_path):
    _fits(robot_derivation(robots.get(name), "velocities", steps=True), tmp_path, f"{name}_velocities_steps",
          png=name == "planar-3r")


@pytest.mark.parametrize("seq,frame,intrinsic", [("ZYZ", "both", True), ("ZYX", "both", True),
                                                 ("XYZ", "space", False), ("YXY", "body", True)])
def test_euler_documents_with_steps_fit_the_page(seq, frame, intrinsic, tmp_path):
    stem = f"euler_{seq.lower()}_{frame}{'' if intrinsic else '_extrinsic'}"
    _fits(euler_derivation(seq, frame, intrinsic, steps=True), tmp_path, stem, png=seq == "ZYZ")


@pytest.mark.parametrize("name", ["four-bar", "five-bar", "3-rpr", "stewart"])
def test_closed_mechanism_documents_fit_the_page(name, tmp_path):
    from symkin.parallel.catalogue import get

    _fits(get(name)().to_derivation("all"), tmp_path, f"{name}_all")


def _readme_block(lang: str, after: str) -> str:
    text = (ROOT / "README.md").read_text()
    start = text.index(after)
    m = re.compile(r"```%s\n(.*?)```" % lang, re.S).search(text, start)
    assert m, f"no ```{lang} block after {after!r} in the README"
    return m.group(1)


def test_readme_fragment_in_a_users_own_document(tmp_path):
    """As the README shows: ``--fragment`` written by the CLI, ``\\input`` into one's own article."""
    cmd = _readme_block("sh", "### A fragment in your own notes").strip().splitlines()
    assert cmd[0].startswith("symkin derive ") and "--fragment" in cmd[0]
    args = cmd[0].split()[1:]
    p = subprocess.run([sys.executable, "-m", "symkin", *args], cwd=tmp_path, capture_output=True, text=True,
                       timeout=300)
    assert p.returncode == 0, p.stderr
    user = _readme_block("latex", "### A fragment in your own notes")
    assert r"\input{" in user and r"\documentclass" in user
    (tmp_path / "notes.tex").write_text(user)
    log, pages = _compile(tmp_path / "notes.tex")
    assert not _overfull(log), _overfull(log)[:3]
    assert "(./puma560_jacobian.tex" in log and pages >= 2  # the fragment was read


def test_width_estimate_against_pdflatex(tmp_path):
    """tex_width is never below the layout's margin of pdflatex's width (98 %) nor 20 % over (issue 25.3: was 35 %)."""
    p = LectureLatexPrinter()
    samples = []
    for name in ("puma560", "ur5", "stanford", "panda", "scara"):
        chain = robots.get(name)
        J = chain.jacobian().matrix
        for e in list(J)[:24]:
            if e != 0:
                samples.append(p.doprint(e))
                samples += [p.doprint(t) for t in getattr(e, "args", ())[:3] if e.is_Add]
        samples.append(p.doprint(J[:, 0]))
        samples.append(p.doprint(chain.transform(2)))
    samples.append(p.doprint(robots.ur5().jacobian(frame=4).matrix))  # issue 25.3: fits one line, closer columns
    samples += [r"{}^{4}[J] =", r"{}^{6}\omega_{6,x} =", r"x_{12345}", r"[J]_{\ast 1\ldots 2}"]
    samples += [r"{}^{0}\mathbf{V}_{\mathrm{Tool}}", r"{}^{0}[J]_{\ast 1\ldots 3}", r"\frac{a + b}{c}",
                r"\sqrt{x^{2} + y^{2}}", r"\alpha\beta\gamma\omega\theta\phi\psi", r"- \dot{\theta}_{1}",
                r"\left(\beta \in \{0, \pi\}\right)", r"u_{12} s_{1} + u_{3} c_{123}"]
    samples = list(dict.fromkeys(samples))
    body = "\n".join(r"\sbox0{$\displaystyle %s$}\typeout{SKW \the\wd0}" % s for s in samples)
    (tmp_path / "m.tex").write_text("\\documentclass[11pt]{article}\\usepackage{amsmath,amssymb}\n"
                                    "\\begin{document}\n%s\n\\end{document}\n" % body)
    _require(PDFLATEX, "pdflatex", "TeX Live")
    subprocess.run([PDFLATEX, "-interaction=nonstopmode", "m.tex"], cwd=tmp_path, capture_output=True, timeout=300)
    measured = [float(x) for x in re.findall(r"SKW ([\d.]+)pt", (tmp_path / "m.log").read_text())]
    assert len(measured) == len(samples)
    ratios = np.array([tex_width(s, 11) / w for s, w in zip(samples, measured) if w > 0])
    worst = samples[int(np.argmin(ratios))]
    assert ratios.min() >= _SAFETY, (ratios.min(), worst)
    assert ratios.max() <= 1.2, (ratios.max(), samples[int(np.argmax(ratios))])
    assert np.median(ratios) <= 1.03, np.median(ratios)  # calibrated: a matrix that fits is not split


@pytest.mark.parametrize("name", ["planar_3r", "puma560", "ur5"])
def test_link_acceleration_documents_fit(name, tmp_path):
    """Issue 14's accelerations, printed like the velocity equations (one equation per link quantity)."""
    doc = robots.get(name).link_accelerations().to_derivation()
    _fits(doc, tmp_path, f"{name}_accelerations")


def test_layout_details_on_the_page(tmp_path):
    """Issue 25.3, read back from the pages: PUMA --steps eq. 23's tag beside its row; the PUMA's ⁰J in
    three blocks of two columns (was 2 + 3 + 1); the UR5's ⁴J on one line with its tag (was split 3 + 3)."""
    steps = tmp_path / "puma_steps.tex"
    robot_derivation(robots.puma560(), "velocities", steps=True).write(str(steps))
    _compile(steps)
    assert not _fallen_tags(steps.with_suffix(".pdf"))
    tex = steps.read_text()
    first = next(l for l in tex.splitlines() if l.startswith(r"{}^{6}\omega_{6,x} &="))
    assert r"lecture eq.~13" in first
    jac = tmp_path / "puma_jacobian.tex"
    robot_derivation(robots.puma560(), "jacobian").write(str(jac))
    tex = jac.read_text()
    assert [m for m in re.findall(r"\{\}\^\{0\}\[J\]_\{\\ast ([^}]*)\}", tex)] == [
        r"1\ldots 2", r"3\ldots 4", r"5\ldots 6"]
    ur5 = tmp_path / "ur5_jacobian.tex"
    robot_derivation(robots.ur5(), "jacobian", frame=4).write(str(ur5))
    tex = ur5.read_text()
    assert r"{}^{4}[J] &= {\setlength{\arraycolsep}{" in tex and r"{}^{4}[J]_{\ast" not in tex
    for doc in (jac, ur5):
        log, _ = _compile(doc)
        assert not _overfull(log) and not _fallen_tags(doc.with_suffix(".pdf"))
    assert any(v[5] == "(1)" for v in _words(ur5.with_suffix(".pdf")))  # the tag is read back at all
