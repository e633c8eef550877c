"""Slides and animations of a step series: ``--format beamer`` compiled by pdflatex (a slide per
step, the steps appearing one per click, captions, the results frame) and ``--format gif`` /
``apng`` (a distinct frame per step, looping, the last held longer, only changed regions)."""

from __future__ import annotations

import io
import itertools
import re
import shutil
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from drafting.render.gif import LAST_MS, STEP_MS
from plates.catalogue import PLATES
from plates.cli import main

PDFLATEX = shutil.which("pdflatex")
needs_pdflatex = pytest.mark.skipif(
    PDFLATEX is None,
    reason="pdflatex is missing: install Debian's texlive-latex-base, texlive-latex-recommended and texlive-pictures",
)
Image = pytest.importorskip("PIL.Image", reason="Pillow draws the animations")


def _build(tmp: Path, name: str, fmts: str, *extra: str) -> Path:
    assert main(["build", name, "--format", fmts, "--out", str(tmp), *extra]) == 0
    return tmp


def _steps(name: str) -> int:
    from drafting.sheet import Sheet, TitleBlock

    pdef = PLATES[name]
    c = pdef.construction
    values = c.defaults if c is not None else {}
    sheet = Sheet(pdef.sheet, pdef.orientation) if pdef.sheet else None  # type: ignore[arg-type]
    plate: Any = pdef.load()(values, sheet, None, TitleBlock(pdef.title, pdef.name, pdef.source))
    return len(plate.steps)


# --- beamer ------------------------------------------------------------------------------------


def _compile(folder: Path, tex: str) -> bytes:
    proc = subprocess.run(
        [str(PDFLATEX), "-interaction=nonstopmode", "-halt-on-error", tex],
        cwd=folder,
        capture_output=True,
        text=True,
        timeout=180,
    )
    assert proc.returncode == 0, proc.stdout[-3000:]
    return (folder / (Path(tex).stem + ".pdf")).read_bytes()


def _pictures(pdf: bytes, n: int, dpi: float = 60) -> list[np.ndarray]:
    """Slides 1..n rendered, each cut above its caption ("Step k."): the picture alone."""
    import pypdfium2 as pdfium

    doc = pdfium.PdfDocument(pdf)
    out: list[tuple[int, np.ndarray]] = []
    for k in range(n):
        page = doc[k]
        text = page.get_textpage()
        found = text.search("Step ").get_next()
        assert found is not None, f"slide {k + 1} has no caption"
        top = text.get_charbox(found[0])[3]  # PDF points from the bottom
        rgb = np.asarray(page.render(scale=dpi / 72).to_pil().convert("RGB"), dtype=np.int16)
        out.append((int((page.get_height() - top) * dpi / 72) - 2, rgb))
    cut = min(c for c, _ in out)  # the overprint area's top: the same on every slide, but for rounding
    return [rgb[:cut] for _, rgb in out]


def _red(rgb: np.ndarray) -> int:
    """Pixels in the highlight colour (dark red #b0001e, anti-aliased lighter)."""
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return int(((r > 120) & (r - g > 80) & (r - b > 60)).sum())


@needs_pdflatex
@pytest.mark.parametrize(
    ("name", "extra"),
    [
        ("hashish-shebl", ()),
        ("true-length", ()),
        ("abdel-messih-map-net", ()),
        ("hashish-shebl-fig4", ("--width", "120mm")),
    ],
)
def test_beamer_has_a_slide_per_step_and_a_results_frame(
    tmp_path: Path, name: str, extra: tuple[str, ...]
) -> None:
    tex = (_build(tmp_path, name, "beamer", *extra) / f"{name}-slides.tex").read_text()
    n = _steps(name)
    assert tex.count("\\only<") >= n and "\\begin{overprint}" in tex
    pdf = _compile(tmp_path, f"{name}-slides.tex")
    import pypdfium2 as pdfium

    tables = tex.count("\\begin{tabular}")
    assert len(pdfium.PdfDocument(pdf)) == n + tables  # a slide per step, a frame per table of results
    if PLATES[name].sheet:
        assert tables >= 1
    # the steps appear one per click: each slide's picture has the ink of the one before, and more
    pictures = _pictures(pdf, n)
    from test_tikz import dilate

    # luminance: the highlight red of slide k turns the lighter grey of construction on slide k+1
    inked = [(p @ np.array([0.299, 0.587, 0.114])) < 200 for p in pictures]
    for k, (a, b) in enumerate(itertools.pairwise(inked), 2):
        assert b.sum() > a.sum(), k
        lost = a & ~dilate(b, 1)
        assert lost.sum() < 0.02 * a.sum(), (k, int(lost.sum()), int(a.sum()))
    # the newest step stands out in the highlight colour on its own slide
    assert all(_red(p) > 0 for p in pictures)
    # the step's text is the caption of its slide
    text = subprocess.run(
        ["pdftotext", "-f", "1", "-l", str(n), "-", "-"], input=pdf, capture_output=True, check=True
    ).stdout.decode()
    assert len(re.findall(r"Step \d+\.", text)) >= n


# --- GIF and APNG ------------------------------------------------------------------------------


def _frames(data: bytes) -> tuple[Any, list[np.ndarray], list[int], list[tuple[int, int, int, int]]]:
    im = Image.open(io.BytesIO(data))
    frames, durations, boxes = [], [], []
    for k in range(im.n_frames):
        im.seek(k)
        boxes.append(tuple(im.tile[0][1]) if im.tile else (0, 0, *im.size))
        durations.append(int(im.info.get("duration", 0)))
        frames.append(np.asarray(im.convert("RGB"), dtype=np.int16))
    return im, frames, durations, boxes


@pytest.mark.parametrize("fmt", ["gif", "apng"])
def test_animation_has_one_distinct_frame_per_step(tmp_path: Path, fmt: str) -> None:
    data = (_build(tmp_path, "hashish-shebl", fmt, "--dpi", "60") / f"hashish-shebl.{fmt}").read_bytes()
    im, frames, durations, boxes = _frames(data)
    n = _steps("hashish-shebl")
    assert im.format == ("GIF" if fmt == "gif" else "PNG") and len(frames) == n
    assert im.info.get("loop") == 0  # loops for ever
    assert im.size == (round(420 / 25.4 * 60), round(297 / 25.4 * 60))  # the sheet at --dpi
    assert len({f.tobytes() for f in frames}) == n
    assert durations[:-1] == [STEP_MS] * (n - 1) and durations[-1] == LAST_MS > STEP_MS
    # only the region that changed is stored after the first frame
    assert all((x1 - x0) * (y1 - y0) < 0.8 * im.size[0] * im.size[1] for x0, y0, x1, y1 in boxes[1:])
    # frame k is page k of the step series: its ink where the series' PNG has ink
    series = _build(tmp_path / "series", "hashish-shebl", "png", "--steps", "--dpi", "60")
    for k in (1, n):
        png = np.asarray(Image.open(series / f"hashish-shebl-step-{k}.png").convert("RGB"), dtype=np.int16)
        a, b = frames[k - 1].min(axis=2) < 160, png.min(axis=2) < 160
        assert (a != b).mean() < 0.002, (k, (a != b).mean())


def test_gif_is_small_and_deterministic_and_so_are_the_slides(tmp_path: Path) -> None:
    a = (_build(tmp_path / "a", "true-length", "gif", "--dpi", "72") / "true-length.gif").read_bytes()
    b = (_build(tmp_path / "b", "true-length", "gif", "--dpi", "72") / "true-length.gif").read_bytes()
    assert a == b
    sa = (_build(tmp_path / "a", "true-length", "beamer") / "true-length-slides.tex").read_bytes()
    assert sa == (_build(tmp_path / "b", "true-length", "beamer") / "true-length-slides.tex").read_bytes()
    assert len(a) < 400_000  # an A3 plate at 72 dpi, a frame per step: a web page's size
    im = Image.open(io.BytesIO(a))
    assert im.mode == "P" and len(im.getpalette() or []) // 3 <= 256


def test_a_figure_animates_its_steps(tmp_path: Path) -> None:
    data = (
        _build(tmp_path, "abdel-messih-fig1", "gif", "--dpi", "100") / "abdel-messih-fig1.gif"
    ).read_bytes()
    _im, frames, _d, _b = _frames(data)
    n = _steps("abdel-messih-fig1")
    assert len(frames) == n >= 1
    ink = [int((f.min(axis=2) < 160).sum()) for f in frames]
    assert all(b >= a for a, b in itertools.pairwise(ink)) and len({f.tobytes() for f in frames}) == n


@pytest.mark.parametrize("name", list(PLATES))
def test_every_catalogue_plate_animates_a_frame_per_step(tmp_path: Path, name: str) -> None:
    data = (_build(tmp_path, name, "gif", "--dpi", "20") / f"{name}.gif").read_bytes()
    _im, frames, durations, _b = _frames(data)
    n = max(1, _steps(name))
    assert len(frames) == n and len({f.tobytes() for f in frames}) == n
    assert durations[-1] == LAST_MS
