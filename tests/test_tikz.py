"""The TikZ backend (``--format tikz``, ``tex``): the label strings as LaTeX, the picture's
structure against the render model and the style table, and, compiled by pdflatex, every
catalogue plate and figure against the project's own PDF (page size, line work, searchable labels).
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from drafting.render import model as m
from drafting.render.latex import latex
from drafting.render.style import CLASS_ORDER, COLOURS, dash_array, weight
from drafting.sheet import Group, Lettering, lettering
from plates.catalogue import PLATES
from plates.cli import main

PDFLATEX = shutil.which("pdflatex")
needs_pdflatex = pytest.mark.skipif(
    PDFLATEX is None,
    reason="pdflatex is missing: install Debian's texlive-latex-base, texlive-latex-recommended and texlive-pictures",
)
#: every plate and figure of the catalogue, and a figure set to a book's column
CASES = [(name, ()) for name in PLATES] + [("hashish-shebl-fig4", ("--width", "120mm"))]


def _build(tmp: Path, name: str, fmts: str, *extra: str) -> Path:
    assert main(["build", name, "--format", fmts, "--out", str(tmp), *extra]) == 0
    return tmp


def _doc_and_plate(name: str, *extra: str) -> tuple[m.Doc, Any]:
    """The plate as the CLI builds it and its render-model document (the one the TikZ draws)."""
    from drafting.render.backends import docs
    from plates import api

    width = extra[extra.index("--width") + 1] if "--width" in extra else None
    plate = api.make(name, width=width).plate
    return docs(plate, cache={})[0], plate


# --- the label strings as LaTeX ----------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "tex"),
    [
        ("P₁′", "$P_{1}'$"),
        ("P₁″", "$P_{1}''$"),
        ("E‴", "$E'''$"),
        ("Γ1", "$\\Gamma_{1}$"),
        ("h_ρ", "$h_{\\rho}$"),
        ("v_α", "$v_{\\alpha}$"),
        ("x′_B′", "$x'_{B}{}'$"),  # as the lettering draws it: the second prime after the subscript
        ("x_{B′}", "$x_{B'}$"),
        ("x_{12}", "$x_{12}$"),
        ("(B)″", "$(B)''$"),
        ("[A₁B₁]", "$[A_{1}B_{1}]$"),
        ("5ₛ″", "$5_{s}''$"),
        ("θ", "$\\theta$"),
        ("A₂ = B₂", "$A_{2} = B_{2}$"),
        ("20.03°", "$20.03^{\\circ}$"),
        ("−12.635", "$-12.635$"),
        ("α (with H)", "$\\alpha$ (with $H)$"),
        ("∠(ABC, ABD)", "$\\angle(ABC, ABD)$"),
        ("Results read on the sheet", "Results read on the sheet"),
        ("MONGE 01", "MONGE $01$"),
        ("A3", "A3"),
        ("Géométrie", "G\\'eom\\'etrie"),
        ("Hashish & Shebl, §3.2", "Hashish \\& Shebl, $\\S$3.2"),
        ("100 % of 50_%", "$100$ \\% of 50$_{\\%}$"),
        ("H′ at c = 20 cm from O.", "$H'$ at $c = 20$ cm from $O$."),
        ("x\\_y", "$x\\_y$"),
        ("a plane", "a plane"),
    ],
)
def test_latex_spells_the_labels_as_the_paper_does(text: str, tex: str) -> None:
    assert latex(text) == tex


@pytest.mark.parametrize("text", ["{x}", "50 %", "a#b", "$5", "~", "x^2", "\\LaTeX", "{", "}}"])
def test_latex_escapes_every_special_character(text: str) -> None:
    out = latex(text)
    # no TeX special character unescaped: every brace balanced, %, #, &, ~ and $ only as \%, \# …
    depth = 0
    for i, ch in enumerate(out):
        if ch in "{}" and (i == 0 or out[i - 1] != "\\"):
            depth += 1 if ch == "{" else -1
            assert depth >= 0, out
        if ch in "%#&":
            assert out[i - 1] == "\\", out
    assert depth == 0, out
    assert out.count("$") - out.count("\\$") == 2 * (out.count("$") - out.count("\\$")) // 2


def test_latex_is_ascii_for_the_catalogue_alphabet() -> None:
    alphabet = "′″‴₀₁₂₃ₛ−°·∠–—§éΓΔαβγεθνπρφ"
    assert latex(" ".join(alphabet)).isascii()


def _texts(node: object, out: list[str]) -> None:
    if isinstance(node, (m.Layer, Group)):
        for n in node.items:
            _texts(n, out)
    elif isinstance(node, m.Label | Lettering):
        out.append(node.text)


def test_every_catalogue_text_is_ascii_latex() -> None:
    """Every label, lettering, step text and table cell of the catalogue comes out as ASCII
    LaTeX: nothing a pdflatex without extra fonts cannot set (① as 1, as the lettering draws it)."""
    bad = []
    for name, extra in CASES:
        doc, plate = _doc_and_plate(name, *extra)
        texts: list[str] = [s.text for s in plate.steps]
        texts += [c for t in plate.tables for row in t.rows for c in (t.title, *row)]
        for layer in doc.layers:
            _texts(layer, texts)
        bad += [(name, t, latex(t)) for t in texts if not latex(t).isascii()]
    assert not bad, bad[:5]


# --- the picture -------------------------------------------------------------------------------


def _num(v: float) -> str:
    s = f"{v:.3f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def test_picture_needs_only_tikz_and_is_bounded_by_the_sheet(tmp_path: Path) -> None:
    text = (_build(tmp_path, "hashish-shebl", "tikz") / "hashish-shebl.tikz").read_text()
    assert "\\usetikzlibrary" not in text and "\\usepackage" not in text.replace("\\usepackage{tikz}", "")
    assert "\\documentclass" not in text
    assert text.count("\\begin{tikzpicture}") == 1 and text.endswith("\\end{tikzpicture}%\n")
    assert "\\path[use as bounding box] (0,0) rectangle (420,297);" in text
    assert "Do not scale this picture" in text
    assert "\\resizebox" not in text.split("\\begin{tikzpicture}")[1]


def test_line_class_styles_come_from_the_style_table(tmp_path: Path) -> None:
    text = (_build(tmp_path, "hashish-shebl", "tikz") / "hashish-shebl.tikz").read_text()
    for cls in CLASS_ORDER:
        style = re.search(rf"monge {cls.value}/\.style=\{{([^}}]*)\}}", text)
        assert style is not None, cls
        body = style.group(1)
        assert f"draw=monge-{cls.value}" in body
        w = float(re.search(r"line width=([0-9.]+)mm", body).group(1))  # type: ignore[union-attr]
        assert w == pytest.approx(weight(cls, 0.5), abs=1e-3)
        dashes = [float(v) for v in re.findall(r"(?:on|off) ([0-9.]+)mm", body)]
        assert dashes == pytest.approx(list(dash_array(cls, 0.5)), abs=1e-3)
        colour = re.search(rf"\\definecolor\{{monge-{cls.value}\}}\{{HTML\}}\{{([0-9A-F]+)\}}", text)
        assert colour is not None and "#" + colour.group(1) == COLOURS[cls].upper()
    # every class layer of the model draws under its class's style
    assert text.count("\\begin{scope}[monge result") >= 1 and text.count("\\begin{scope}[monge given") >= 1


def _labels(node: object, out: list[m.Label]) -> None:
    if isinstance(node, m.Layer):
        for n in node.items:
            _labels(n, out)
    elif isinstance(node, m.Label):
        out.append(node)


def test_every_label_is_a_node_where_the_svg_centres_it(tmp_path: Path) -> None:
    doc, _ = _doc_and_plate("hashish-shebl")
    text = (_build(tmp_path, "hashish-shebl", "tikz") / "hashish-shebl.tikz").read_text()
    labels: list[m.Label] = []
    for layer in doc.layers:
        _labels(layer, labels)
    assert len(labels) > 20
    for lab in labels:
        bx, by, bw, bh = lab.bbox
        assert bx <= lab.x <= bx + bw and by <= lab.y <= by + bh  # the SVG's ink box is around (x, y)
        at = f"anchor=center] at ({_num(lab.x)},{_num(297 - lab.y)}) {{{latex(lab.text)}}};"
        assert at in text, lab.text


def test_lettering_heights_set_the_font_size(tmp_path: Path) -> None:
    text = (_build(tmp_path, "hashish-shebl", "tikz") / "hashish-shebl.tikz").read_text()
    sizes = {float(v) for v in re.findall(r"monge lettering=([0-9.]+)pt", text)}
    # cap height h mm = font size × 0.683 (Computer Modern): 2.5 mm and 3.5 mm lettering at least
    caps = {round(s * 0.683 * 25.4 / 72.27, 2) for s in sizes}
    assert {2.5, 3.5} <= caps


def test_tikz_is_deterministic(tmp_path: Path) -> None:
    a = (_build(tmp_path / "a", "true-length", "tikz,tex") / "true-length.tikz").read_bytes()
    b = (_build(tmp_path / "b", "true-length", "tikz,tex") / "true-length.tikz").read_bytes()
    assert a == b
    assert (tmp_path / "a" / "true-length.tex").read_bytes() == (
        tmp_path / "b" / "true-length.tex"
    ).read_bytes()


def test_tikz_is_not_slower_than_svg() -> None:
    """Writing the picture from the render model takes no longer than writing the SVG from it (the
    layout before both is shared). Measured: HS plate 1.0 ms against 1.4 ms, map net 0.7 against
    1.5 ms, true-length 0.4 against 0.7 ms (best of 5)."""
    import time

    from drafting.render.svg import emit
    from drafting.render.tikz import picture

    doc, plate = _doc_and_plate("hashish-shebl")
    best = {"svg": float("inf"), "tikz": float("inf")}
    for _ in range(9):  # interleaved, the best of each: a shared machine's noise only adds time
        for fmt, write in (("svg", lambda: emit(doc)), ("tikz", lambda: picture(doc, plate))):
            t = time.perf_counter()
            write()
            best[fmt] = min(best[fmt], time.perf_counter() - t)
    assert best["tikz"] <= best["svg"], best


# --- compiled by pdflatex ----------------------------------------------------------------------

DPI = 100
INK = 160  #: grey below this is ink
#: grey below this is a trace of ink: a thin grey line (#707070) astride two pixel columns comes out
#: at about 184 in one renderer and darker in the other (as in test_pdf_backend)
TRACE = 224


def _compile(folder: Path, tex: str, runs: int = 1) -> Path:
    for _ in range(runs):
        proc = subprocess.run(
            [str(PDFLATEX), "-interaction=nonstopmode", "-halt-on-error", tex],
            cwd=folder,
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert proc.returncode == 0, proc.stdout[-3000:]
    return folder / (Path(tex).stem + ".pdf")


def _grey(pdf: bytes, page: int = 0) -> np.ndarray:
    import pypdfium2 as pdfium

    doc = pdfium.PdfDocument(pdf)
    return np.asarray(doc[page].render(scale=DPI / 72).to_pil().convert("L"), dtype=np.int16)


def _lettering_boxes(node: object, out: list[tuple[float, float, float, float]]) -> None:
    """The boxes (x, y, w, h, sheet mm) of everything lettered: TeX sets it in other shapes."""
    if isinstance(node, (m.Layer, Group)):
        for n in node.items:
            _lettering_boxes(n, out)
    elif isinstance(node, m.Label):
        out.append(node.bbox)
    elif isinstance(node, m.Marker):
        out.append((node.x - 2, node.y - 2, 4, 4))
    elif isinstance(node, Lettering) and node.text.strip():
        out.append(
            lettering.place(node.text, node.x, node.y, node.height, node.anchor, allow_small=True).bbox
        )


def _line_work(
    grey: np.ndarray, boxes: list[tuple[float, float, float, float]], pad: float, level: int = INK
) -> np.ndarray:
    ink = grey < level
    px = DPI / 25.4
    for x, y, w, h in boxes:
        x0, y0 = max(0, int((x - pad) * px)), max(0, int((y - pad) * px))
        ink[y0 : int((y + h + pad) * px) + 1, x0 : int((x + w + 3 * pad) * px) + 1] = False
    return ink


def _near(a: np.ndarray, b: np.ndarray, px: int = 2) -> float:
    """The share of ``a``'s ink within ``px`` pixels of ``b``'s."""
    if not a.any():
        return 1.0
    return float((a & dilate(b, px)).sum() / a.sum())


def dilate(mask: np.ndarray, px: int) -> np.ndarray:
    """``mask`` grown by ``px`` pixels in x and in y (a square of side 2 px + 1), with numpy alone."""
    out = mask.copy()
    for k in range(1, px + 1):
        out[k:, :] |= mask[:-k, :]
        out[:-k, :] |= mask[k:, :]
    rows = out.copy()
    for k in range(1, px + 1):
        out[:, k:] |= rows[:, :-k]
        out[:, :-k] |= rows[:, k:]
    return out


def _plain(text: str) -> str:
    """A label as pdftotext reads the compiled TikZ: no markup, no spaces, ″ as two primes."""
    s = "".join(ch for ch, _ in lettering.runs(lettering.composed(text)))
    return re.sub(r"\s", "", s.replace("‴", "′′′").replace("″", "′′").replace("°", "◦"))


_WORD = re.compile(
    r'<word xMin="([-0-9.]+)" yMin="([-0-9.]+)" xMax="([-0-9.]+)" yMax="([-0-9.]+)">([^<]*)</word>'
)


def _unread_labels(pdf_path: Path, doc: m.Doc, pad: float = 1.5) -> list[str]:
    """The labels whose characters ``pdftotext -bbox`` does not find in the words about the
    label's box (the box of the SVG's lettering, ``pad`` mm larger). TeX sets a prime before a
    subscript (P, ′′, 1), so the characters are compared as a multiset."""
    import html
    from collections import Counter

    out = subprocess.run(
        ["pdftotext", "-bbox", str(pdf_path), "-"], capture_output=True, text=True, check=True
    )
    k = 72 / 25.4
    words = [
        (float(a) / k, float(b) / k, float(c) / k, float(d) / k, html.unescape(t))
        for a, b, c, d, t in _WORD.findall(out.stdout)
    ]
    labels: list[m.Label] = []
    for layer in doc.layers:
        _labels(layer, labels)
    missing = []
    for lab in labels:
        x, y, w, h = lab.bbox
        x0, y0, x1, y1 = x - pad, y - pad, x + w + pad, y + h + pad
        near = "".join(t for a, b, c, d, t in words if a < x1 and c > x0 and b < y1 and d > y0)
        if Counter(_plain(lab.text)) - Counter(_plain(near)):
            missing.append(lab.text)
    return missing


@needs_pdflatex
@pytest.mark.parametrize(("name", "extra"), CASES, ids=[n + "".join(e) for n, e in CASES])
def test_compiled_tikz_is_the_plate(tmp_path: Path, name: str, extra: tuple[str, ...]) -> None:
    from pypdf import PdfReader

    _build(tmp_path, name, "tex,pdf", *extra)
    (tmp_path / "own.pdf").write_bytes((tmp_path / f"{name}.pdf").read_bytes())
    pdf = _compile(tmp_path, f"{name}.tex").read_bytes()
    doc, _plate = _doc_and_plate(name, *extra)
    # the page is the sheet (or the figure) to 1 mm
    box = PdfReader(tmp_path / f"{name}.pdf").pages[0].mediabox
    assert len(PdfReader(tmp_path / f"{name}.pdf").pages) == 1
    assert float(box.width) * 25.4 / 72 == pytest.approx(doc.width, abs=1.0)
    assert float(box.height) * 25.4 / 72 == pytest.approx(doc.height, abs=1.0)
    # its line work lies on the project's PDF, and the project's on it (lettering masked out)
    ours, theirs = _grey(pdf), _grey((tmp_path / "own.pdf").read_bytes())
    assert ours.shape == theirs.shape
    boxes: list[tuple[float, float, float, float]] = []
    for layer in doc.layers:
        _lettering_boxes(layer, boxes)
    a, b = _line_work(ours, boxes, 1.5), _line_work(theirs, boxes, 1.5)
    ta, tb = _line_work(ours, boxes, 1.5, TRACE), _line_work(theirs, boxes, 1.5, TRACE)
    assert b.sum() > 1000  # there is line work to compare
    # ink within 2 px of a trace of ink: measured 0.9994 to 1 (HS plate, map net, fig4 at 120 mm,
    # true-length); the picture shifted by 1.5 mm: 0.69 or less
    assert _near(a, tb) > 0.99 and _near(b, ta) > 0.99, (_near(a, tb), _near(b, ta))
    # its labels are text (pdftotext finds them), each where the SVG letters it
    missing = _unread_labels(tmp_path / f"{name}.pdf", doc)
    assert not missing, missing[:10]


@needs_pdflatex
def test_the_picture_inputs_into_a_document_that_loads_only_tikz(tmp_path: Path) -> None:
    _build(tmp_path, "hashish-shebl-fig4", "tikz", "--width", "120mm")
    (tmp_path / "book.tex").write_text(
        "\\documentclass{article}\n\\usepackage{tikz}\n\\begin{document}\n"
        "Figure 4 at its width:\n\n\\input{hashish-shebl-fig4.tikz}\n\\end{document}\n"
    )
    (tmp_path / "red.tex").write_text(
        "\\documentclass{article}\n\\usepackage{tikz}\n"
        "\\tikzset{every monge picture/.style={monge result/.append style={draw=red}}}\n"
        "\\begin{document}\n\\input{hashish-shebl-fig4.tikz}\n\\end{document}\n"
    )

    def red(path: Path) -> int:
        import pypdfium2 as pdfium

        rgb = np.asarray(
            pdfium.PdfDocument(path)[0].render(scale=DPI / 72).to_pil().convert("RGB"), dtype=np.int16
        )
        return int(((rgb[..., 0] > 150) & (rgb[..., 1] < 90) & (rgb[..., 2] < 90)).sum())

    # an author restyles a line class from the document: the result point P1 turns red
    assert red(_compile(tmp_path, "red.tex")) > 20
    pdf = _compile(tmp_path, "book.tex")
    assert red(pdf) == 0
    text = subprocess.run(["pdftotext", str(pdf), "-"], capture_output=True, text=True, check=True).stdout
    assert "Figure 4" in text
    # the picture is 120 mm wide on the page: its ink spans at most that
    grey = _grey(pdf.read_bytes())
    cols = np.nonzero((grey < INK).any(axis=0))[0]
    doc, _ = _doc_and_plate("hashish-shebl-fig4", "--width", "120mm")
    assert doc.width == pytest.approx(120.0, abs=0.01)
    assert (cols[-1] - cols[0]) / DPI * 25.4 <= 120.0 + 1.0


@needs_pdflatex
def test_the_scale_bar_measures_100_mm_in_the_compiled_picture(tmp_path: Path) -> None:
    _build(tmp_path, "abdel-messih-image-net", "tex")
    pdf = _compile(tmp_path, "abdel-messih-image-net.tex").read_bytes()
    _doc, plate = _doc_and_plate("abdel-messih-image-net")
    bar = plate.scale_bar
    length = plate.scale.to_sheet(bar.model_length)
    assert length == pytest.approx(100.0)
    ink = _grey(pdf) < INK
    px = DPI / 25.4
    # the bar's top edge: the longest run of ink from its left end, on the rows about its top
    best = 0
    for row in range(int(bar.y * px) - 1, int(bar.y * px) + 2):
        col = int(bar.x * px) - 2
        while not ink[row, col] and col < int(bar.x * px) + 3:
            col += 1
        start = col
        while ink[row, col]:
            col += 1
        best = max(best, col - start)
    assert best / px == pytest.approx(100.0, abs=0.6)  # a pixel is 0.254 mm, the stroke 0.25 mm


@needs_pdflatex
@pytest.mark.parametrize(
    ("name", "extra"), [("hashish-shebl", ()), ("hashish-shebl-fig4", ("--width", "120mm"))]
)
def test_the_picture_box_is_the_sheet_or_the_figure(
    tmp_path: Path, name: str, extra: tuple[str, ...]
) -> None:
    """The box TeX makes of the picture, which ``standalone`` (or any document) turns into a page:
    the sheet's, or the figure's, width and height to 0.01 mm."""
    _build(tmp_path, name, "tikz", *extra)
    (tmp_path / "box.tex").write_text(
        "\\documentclass{article}\n\\usepackage{tikz}\n\\begin{document}\n"
        f"\\setbox0\\hbox{{\\input{{{name}.tikz}}}}\n"
        "\\typeout{BOX \\the\\wd0\\space\\the\\ht0\\space\\the\\dp0}\n\\end{document}\n"
    )
    _compile(tmp_path, "box.tex")
    log = (tmp_path / "box.log").read_text(errors="replace")
    w, h, d = (float(v) for v in re.search(r"BOX ([0-9.]+)pt\s*([0-9.]+)pt\s*([0-9.]+)pt", log).groups())  # type: ignore[union-attr]
    doc, _ = _doc_and_plate(name, *extra)
    mm = 25.4 / 72.27
    assert w * mm == pytest.approx(doc.width, abs=0.01) and h * mm == pytest.approx(doc.height, abs=0.01)
    assert d == 0.0
