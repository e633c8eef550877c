"""PDF output through cairosvg (imported here, lazily: it costs about 0.2 s to import).

Each page is the SVG drawn by cairosvg onto one cairo PDF surface (cairocffi, which cairosvg
already depends on), so a step series becomes one multi-page PDF without any PDF merging
library. The page size is the sheet's (A3 landscape: 420 × 297 mm = 1190.55 × 841.89 pt).
The metadata are fixed (title, author, subject, creator) and the creation date, which cairo
would otherwise stamp with the clock, is suppressed: the same plate gives the same bytes on
every run.
"""

from __future__ import annotations

import io
import re
from collections.abc import Sequence
from typing import Any

from drafting import __version__
from drafting.plate import Plate

CREATOR = f"Monge {__version__}"


def _svg_meta(svg: str) -> tuple[str, str]:
    """The ``<title>`` and ``<desc>`` of an SVG written by :mod:`drafting.render.svg`, unescaped."""
    from html import unescape

    t = re.search(r"<title>(.*?)</title>", svg, re.S)
    d = re.search(r"<desc>(.*?)</desc>", svg, re.S)
    return (unescape(t.group(1)) if t else ""), (unescape(d.group(1)) if d else "")


def svg_to_pdf(
    svg: str, *, title: str | None = None, author: str = "", subject: str | None = None, keywords: str = ""
) -> bytes:
    """A one-page PDF of an SVG document, the page the size of the SVG (in mm).

    ``title`` and ``subject`` default to the SVG's ``<title>`` and ``<desc>``.
    """
    return svgs_to_pdf([svg], title=title, author=author, subject=subject, keywords=keywords)


def svgs_to_pdf(
    pages: Sequence[str],
    *,
    title: str | None = None,
    author: str = "",
    subject: str | None = None,
    keywords: str = "",
) -> bytes:
    """One PDF with a page per SVG document, each page the size of its SVG (in mm).

    ``title`` and ``subject`` default to the first page's ``<title>`` and ``<desc>``.
    """
    if not pages:
        raise ValueError("a PDF needs at least one page")
    if isinstance(pages, str):
        raise TypeError("svgs_to_pdf() takes a sequence of SVG documents; use svg_to_pdf() for one")
    t0, d0 = _svg_meta(pages[0])
    title = t0 if title is None else title
    subject = d0 if subject is None else subject
    import cairocffi
    from cairosvg.parser import Tree
    from cairosvg.surface import PDFSurface

    buf = io.BytesIO()
    # the first page's size is set again for each page below
    surface = cairocffi.PDFSurface(buf, 595.0, 842.0)
    for key, value in (
        (cairocffi.PDF_METADATA_TITLE, title),
        (cairocffi.PDF_METADATA_AUTHOR, author),
        (cairocffi.PDF_METADATA_SUBJECT, subject),
        (cairocffi.PDF_METADATA_KEYWORDS, keywords),
        (cairocffi.PDF_METADATA_CREATOR, CREATOR),
    ):
        if value:
            surface.set_metadata(key, value)
    surface.set_metadata(cairocffi.PDF_METADATA_CREATE_DATE, "")
    surface.set_metadata(cairocffi.PDF_METADATA_MOD_DATE, "")

    class _Page(PDFSurface):
        """cairosvg's PDF surface, drawing onto the shared multi-page surface."""

        def _create_surface(self, width: float, height: float) -> tuple[Any, float, float]:
            surface.set_size(width, height)
            return surface, width, height

    for svg in pages:
        _Page(Tree(bytestring=svg.encode("utf-8")), None, 96)
        surface.show_page()
    surface.finish()
    return buf.getvalue()


def plate_metadata(plate: Plate) -> dict[str, str]:
    """The PDF metadata of a plate: title, author, subject (construction — source), keywords (scale)."""
    tb = plate.title_block
    subject = " — ".join(t for t in (tb.construction, tb.source) if t)
    return {"title": tb.title, "author": tb.author, "subject": subject, "keywords": plate.scale.text}


def render_pdf(plate: Plate) -> bytes:
    """The plate as a one-page PDF."""
    from drafting.render.svg import render_svg

    return svg_to_pdf(render_svg(plate, merge_strokes=True), **plate_metadata(plate))


def render_series_pdf(plate: Plate, pages: Sequence[str] | None = None) -> bytes:
    """The step series of ``plate`` as one PDF, a page per step prefix.

    ``pages`` may pass the SVGs of :func:`drafting.render.svg.render_series` already made.
    """
    from drafting.render.svg import render_series

    return svgs_to_pdf(
        pages if pages is not None else render_series(plate, merge_strokes=True), **plate_metadata(plate)
    )
