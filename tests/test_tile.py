"""``monge build PLATE --tile A4``: the tiling's geometry (pages cover the sheet, neighbours share
the overlap, every registration mark is on both pages of its strip), and the PDF as a reader sees
it: A4 pages, a 100 mm bar measuring 100 mm on every page (poppler's rendering, measured in
pixels), the drawing on a page the plate's own at the same size."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
from classic_support import run_cli
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

from drafting.sheet import Rect, Sheet, TitleBlock
from plates.catalogue import PLATES
from plates.tile import BAR_MM, MARGIN_MM, OVERLAP_MM, Tiling, drawing_region, tiling

A4 = (210.0, 297.0)
FRAME = Sheet("A3", "landscape").frame  #: the developments' plates' frame


def _region(name: str) -> Rect:
    """The drawing region the catalogue plate ``name`` is tiled over."""
    pdef = PLATES[name]
    assert pdef.construction is not None
    sheet = Sheet(pdef.sheet, pdef.orientation)  # type: ignore[arg-type]
    block = TitleBlock(pdef.title, pdef.name, pdef.source)
    plate = pdef.load()(dict(pdef.construction.defaults), sheet, None, block)
    return drawing_region(plate)


poppler = pytest.mark.skipif(
    shutil.which("pdftoppm") is None, reason="poppler-utils (pdftoppm) not installed"
)


@settings(max_examples=60, deadline=None)
@given(w=st.floats(20.0, 1200.0), h=st.floats(20.0, 850.0), size=st.sampled_from(("A4", "A3")))
def test_the_pages_cover_the_sheet_and_share_their_overlap(w: float, h: float, size: str) -> None:
    t = tiling(Rect(10.0, 10.0, w, h), size)
    assert sorted(t.page) == sorted({"A4": A4, "A3": (297.0, 420.0)}[size])
    last = t.tile(t.cols - 1, t.rows - 1)
    assert last.x + last.w >= 10.0 + w - 1e-9 and last.y + last.h >= 10.0 + h - 1e-9
    # one page fewer in either direction would not cover it
    sx, sy = t.step
    assert t.cols == 1 or (t.cols - 2) * sx + t.window[0] < w
    assert t.rows == 1 or (t.rows - 2) * sy + t.window[1] < h
    if t.cols > 1:
        a, b = t.tile(0, 0), t.tile(1, 0)
        assert a.x + a.w - b.x == pytest.approx(OVERLAP_MM)
    for p in t.marks():
        holding = [cr for cr in t.pages() if _inside(p, t.tile(*cr))]
        assert len(holding) >= 2, f"mark {p} on {holding} only"


def _inside(p: tuple[float, float], r: Rect) -> bool:
    return r.x <= p[0] <= r.x + r.w and r.y <= p[1] <= r.y + r.h


def test_the_orientation_needing_fewer_pages_wins() -> None:
    wide = tiling(Rect(0.0, 0.0, 400.0, 170.0))  # two landscape pages, three portrait
    assert wide.page == (297.0, 210.0) and (wide.cols, wide.rows) == (2, 1)
    tall = tiling(Rect(0.0, 0.0, 170.0, 400.0))  # two portrait pages, three landscape
    assert tall.page == (210.0, 297.0) and (tall.cols, tall.rows) == (1, 2)


def _pages(pdf: Path, dpi: int, tmp: Path) -> list[Image.Image]:
    subprocess.run(["pdftoppm", "-r", str(dpi), "-gray", "-png", str(pdf), str(tmp / "p")], check=True)
    return [Image.open(p).convert("L") for p in sorted(tmp.glob("p-*.png"))]


def _longest_dark_run(im: Image.Image, top_px: int, bottom_px: int) -> int:
    """The longest horizontal run of black pixels in rows top … bottom."""
    px = im.load()
    best = 0
    for y in range(top_px, bottom_px):
        run = 0
        for x in range(im.width):
            if px[x, y] < 80:
                run += 1
                best = max(best, run)
            else:
                run = 0
    return best


@poppler
def test_a_tiled_development_is_a4_pages_whose_bar_measures_100_mm(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, _ = run_cli(
        capsys, "build", "development-cone", "--format", "svg", "--tile", "a4", "--out", str(tmp_path)
    )
    assert code == 0
    pdf = tmp_path / "development-cone-tiles.pdf"
    info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True, check=True).stdout
    t = tiling(_region("development-cone"))
    assert t.cols * t.rows == 2  # the drawing, not the A3 sheet (which takes 4)
    assert "Pages:           2" in info and "(A4)" in info
    dpi = 254  # 10 pixels a millimetre
    pages = _pages(pdf, dpi, tmp_path)
    assert len(pages) == 2
    strip = round((MARGIN_MM + t.window[1]) * 10) + 2
    for k, im in enumerate(pages, start=1):
        assert [round(v, -1) for v in sorted((im.width, im.height))] == [2100, 2970]  # poppler rounds up
        bar = _longest_dark_run(im, strip, strip + 120) / 10.0
        assert abs(bar - BAR_MM) < 0.5, f"page {k}: the bar measures {bar} mm"


@poppler
def test_a_page_shows_the_plate_at_its_own_size(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Page 1 shows the sheet from the frame's corner at (MARGIN, MARGIN): its dark pixels are the
    plate's own (rendered by another program, at the same dpi) where the page shows the sheet."""
    code, _, _ = run_cli(
        capsys, "build", "development-prism", "--format", "pdf", "--tile", "A4", "--out", str(tmp_path)
    )
    assert code == 0
    dpi = 100
    page = _pages(tmp_path / "development-prism-tiles.pdf", dpi, tmp_path)[0]
    subprocess.run(
        [
            "pdftoppm",
            "-r",
            str(dpi),
            "-gray",
            "-png",
            str(tmp_path / "development-prism.pdf"),
            str(tmp_path / "s"),
        ],
        check=True,
    )
    sheet = Image.open(next(tmp_path.glob("s-*.png"))).convert("L")
    region = _region("development-prism")
    t: Tiling = tiling(region)
    k = dpi / 25.4
    w, h = int((t.window[0] - 2) * k), int((t.window[1] - 2) * k)
    o = int((MARGIN_MM + 1) * k)
    a = page.crop((o, o, o + w, o + h))
    # the sheet's pixel under the page's pixel o (the page shows the sheet from region's corner at
    # MARGIN_MM): the nearest one, o having been truncated
    x0, y0 = round(o + (region.x - MARGIN_MM) * k), round(o + (region.y - MARGIN_MM) * k)
    b = sheet.crop((x0, y0, x0 + w, y0 + h))
    da = {(x, y) for x in range(w) for y in range(h) if a.getpixel((x, y)) < 100}
    db = {(x, y) for x in range(w) for y in range(h) if b.getpixel((x, y)) < 100}
    assert len(db) > 2000, "the compared part of the plate is nearly empty"
    near = {(x + dx, y + dy) for x, y in db for dx in (-1, 0, 1) for dy in (-1, 0, 1)}
    assert len(da - near) < 0.05 * len(da) and len(da & db) > 0.8 * len(
        db
    )  # the marks and trim lines are extra
    # scaled by 2 % (a "fit to page" print), the same test fails
    c = page.resize((round(page.width * 1.02), round(page.height * 1.02))).crop((o, o, o + w, o + h))
    dc = {(x, y) for x in range(w) for y in range(h) if c.getpixel((x, y)) < 100}
    assert len(dc - near) > 0.3 * len(dc), len(dc - near) / len(dc)


def test_tile_refuses_an_unknown_page_and_a_figure(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, err = run_cli(capsys, "build", "development-prism", "--tile", "A5", "--out", str(tmp_path))
    assert code == 2 and "--tile A5: allowed page sizes are A4, A3" in err and err.count("\n") == 1
    code, _, err = run_cli(capsys, "build", "hashish-shebl-fig1", "--tile", "A4", "--out", str(tmp_path))
    assert code == 2 and "--tile" in err and err.count("\n") == 1
    assert not any(tmp_path.iterdir())


def test_tiles_are_the_same_bytes_twice(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    for out in ("a", "b"):
        assert (
            run_cli(
                capsys,
                "build",
                "development-pyramid",
                "--format",
                "svg",
                "--tile",
                "A4",
                "--out",
                str(tmp_path / out),
            )[0]
            == 0
        )
    assert (tmp_path / "a" / "development-pyramid-tiles.pdf").read_bytes() == (
        tmp_path / "b" / "development-pyramid-tiles.pdf"
    ).read_bytes()
