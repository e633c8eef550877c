"""The direct PDF backend against the SVG (the reference, rasterised by cairosvg): pixels,
searchable text, page size, determinism."""

from __future__ import annotations

import io
from typing import Any

import numpy as np
import pytest

from drafting.sheet import Sheet, TitleBlock
from plates.catalogue import PLATES

pdfium = pytest.importorskip("pypdfium2", reason="pypdfium2 (dev extra) rasterises the PDF")

DPI = 100
#: the share of the sheet's pixels inked (grey < 160) in one rendering with not even a trace of
#: ink (grey < 224) within one pixel in the other: the PDF rendered by pdfium against the SVG
#: rendered by cairosvg. The pixel of slack and the faint trace absorb the renderers' different
#: anti-aliasing: a grey hairline on a pixel row comes out dark in one and light in the other.
TOLERANCE = 1e-5  # every catalogue plate: 0; one 53 mm axis line missing: 3.4e-5
INK, TRACE = 160, 224


def _dilate(mask: np.ndarray) -> np.ndarray:
    out = mask.copy()
    out[1:, :] |= mask[:-1, :]
    out[:-1, :] |= mask[1:, :]
    out[:, 1:] |= out[:, :-1].copy()
    out[:, :-1] |= out[:, 1:].copy()
    return out


def changed_share(a: np.ndarray, b: np.ndarray) -> float:
    """The share of pixels inked in one image where the other has no trace of ink near."""
    return float((((a < INK) & ~_dilate(b < TRACE)) | ((b < INK) & ~_dilate(a < TRACE))).mean())


def _plate(name: str) -> Any:
    pdef = PLATES[name]
    c = pdef.construction
    values = c.defaults if c is not None else {}
    sheet = Sheet(pdef.sheet, pdef.orientation) if pdef.sheet else None  # type: ignore[arg-type]
    return pdef.load()(values, sheet, None, TitleBlock(pdef.title, pdef.name, pdef.source))


def _grey_pdf(data: bytes) -> np.ndarray:
    doc = pdfium.PdfDocument(data)
    return np.asarray(doc[0].render(scale=DPI / 72).to_pil().convert("L"), dtype=np.int16)


def _grey_png(data: bytes, size: tuple[int, int]) -> np.ndarray:
    from PIL import Image

    img = Image.open(io.BytesIO(data)).convert("RGBA")  # a film overlay is transparent: on white
    img = Image.alpha_composite(Image.new("RGBA", img.size, "white"), img).convert("L").resize(size)
    return np.asarray(img, dtype=np.int16)


@pytest.mark.parametrize("name", list(PLATES))
def test_pdf_pixels_match_the_svg(name: str) -> None:
    from drafting.render import build_outputs

    files = build_outputs(_plate(name), name, ("pdf", "png"), dpi=DPI)
    pdf = _grey_pdf(files[f"{name}.pdf"])  # type: ignore[arg-type]
    png = _grey_png(files[f"{name}.png"], (pdf.shape[1], pdf.shape[0]))  # type: ignore[arg-type]
    changed = changed_share(pdf, png)
    ink = float((png < 128).mean())
    assert ink > 0.005  # the comparison is of a drawn plate, not of two blank pages
    assert changed < TOLERANCE, f"{name}: {changed:.4f} of the pixels differ"


def test_pdf_misses_a_line_that_the_svg_has() -> None:
    """The comparison can fail: a plate with one step fewer differs from the full one."""
    from drafting.render import build_outputs

    full = _plate("hashish-shebl")
    short = full.prefix(len(full.steps) - 1)
    a = _grey_pdf(build_outputs(short, "a", ("pdf",))["a.pdf"])  # type: ignore[arg-type]
    png = build_outputs(full, "b", ("png",), dpi=DPI)["b.png"]
    b = _grey_png(png, (a.shape[1], a.shape[0]))  # type: ignore[arg-type]
    assert changed_share(a, b) > 3 * TOLERANCE  # a step missing: 6.5e-4 at 100 dpi


def test_pdf_misses_one_line_that_the_svg_has() -> None:
    """The comparison sees a single line gone: the first step's chain-dotted axis (53 mm)."""
    from drafting.core.record import replace
    from drafting.render import build_outputs

    full = _plate("hashish-shebl")
    first = full.steps[0]
    axis = next(i for i, e in enumerate(first.elements) if e.cls.name == "AXIS")
    one = replace(first, elements=first.elements[:axis] + first.elements[axis + 1 :])
    a = _grey_pdf(build_outputs(replace(full, steps=(one, *full.steps[1:])), "a", ("pdf",))["a.pdf"])  # type: ignore[arg-type]
    b = _grey_png(build_outputs(full, "b", ("png",), dpi=DPI)["b.png"], (a.shape[1], a.shape[0]))  # type: ignore[arg-type]
    assert changed_share(a, b) > 2 * TOLERANCE


def test_pdf_text_is_searchable() -> None:
    import pypdf

    from drafting.render import build_outputs

    data = build_outputs(_plate("hashish-shebl"), "hs", ("pdf",))["hs.pdf"]
    text = pypdf.PdfReader(io.BytesIO(data)).pages[0].extract_text()  # type: ignore[arg-type]
    for want in ("Orientation of a tilted photograph", "Results read on the sheet", "P1″", "(A)", "Γ1", "θ"):
        assert want in text, want


def test_step_series_pdf_has_a_page_per_step() -> None:
    import pypdf

    from drafting.render import build_outputs

    p = _plate("hashish-shebl")
    data = build_outputs(p, "hs", ("pdf",), series=True)["hs.pdf"]
    assert len(pypdf.PdfReader(io.BytesIO(data)).pages) == len(p.steps)  # type: ignore[arg-type]


def test_pdf_bytes_are_deterministic() -> None:
    from drafting.render import build_outputs

    a = build_outputs(_plate("demo"), "d", ("pdf",))["d.pdf"]
    b = build_outputs(_plate("demo"), "d", ("pdf",))["d.pdf"]
    assert a == b


def test_lettering_is_each_glyph_placed_by_its_one_path() -> None:
    """Each glyph's strokes are written in its own units, the same text wherever the glyph is
    lettered, and placed by a scaling and a shift: the content stream repeats them verbatim."""
    import pypdf

    from drafting.render import build_outputs
    from drafting.render.pdf import _glyph_path

    data = build_outputs(_plate("abdel-messih-map-net"), "m", ("pdf",))["m.pdf"]
    content = pypdf.PdfReader(io.BytesIO(data)).pages[0].get_contents().get_data()  # type: ignore[union-attr,arg-type]
    zero = _glyph_path("0").encode()
    assert content.count(zero) >= 150  # the net's tables: some two hundred noughts, one path
    assert b"0 0 2.5 " in content  # a 2.5 mm glyph placed: q 2.5 0 0 2.5 x y cm


def test_lettering_by_glyph_makes_the_pdf_smaller() -> None:
    """The map net's PDF under 30 KB (78 KB with every stroke point written out in sheet mm):
    zlib takes the repeated glyph paths for almost nothing."""
    from drafting.render import build_outputs

    data = build_outputs(_plate("abdel-messih-map-net"), "m", ("pdf",))["m.pdf"]
    assert len(data) < 30_000
