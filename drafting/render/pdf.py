"""The PDF backend: the render model (:mod:`drafting.render.model`) drawn straight into a PDF.

reportlab's canvas (imported here, lazily) draws every node as PDF path operators in sheet
millimetres: the page is the sheet (A3 landscape: 420 × 297 mm = 1190.55 × 841.89 pt), one
coordinate transform maps millimetres with y down onto PDF points, and the line weights, dash
patterns and colours are those of the ISO 128 table (:mod:`drafting.render.style`) that the SVG
uses. The stroked lettering is drawn glyph by glyph: each glyph's strokes are written in its own
units, the same text wherever it is lettered, and placed by a scaling and a shift
(:func:`drafting.sheet.lettering.glyph_runs`), so that a table of figures costs a few numbers a glyph
and compresses to little (the map net's PDF: 23 kB, 78 kB with every point in sheet mm). Under
it the same text is written invisibly (text render mode 3, Helvetica, not embedded), so that a
reader can search and copy the plate's labels, titles and tables.

``invariant=1`` leaves the clock and random document ids out of the file: the same plate gives
the same bytes on every run. A step series is one PDF, a page per step.

Why reportlab: it installs from wheels on every platform, is maintained, writes reproducible
files, and its canvas is a thin layer over PDF's own operators (about 25 ms to import); drawing
the model directly avoids cairosvg's re-parsing of our own SVG (170 ms for the map net).
"""

from __future__ import annotations

import functools
import io
import math
from collections.abc import Iterable, Sequence
from typing import Any

from drafting import __version__
from drafting.render import model as m
from drafting.render.style import RESULT_RING, rgb
from drafting.sheet import Box, Group, Lettering, Stroke, lettering
from drafting.sheet.paper import FilledPath
from drafting.sheet.plate import Plate

CREATOR = f"Monge {__version__}"
PT_PER_MM = 72.0 / 25.4
#: sub- and superscripts, which the standard fonts lack, searchable as plain characters (P₁ → P1)
_PLAIN = str.maketrans("₀₁₂₃₄₅₆₇₈₉₊₋ₐₑₒₓₕₖₗₘₙₚₛₜ⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻ⁿ", "0123456789+-aeoxhklmnpst0123456789+-n")


class _Painter:
    """Draws render-model nodes on a reportlab canvas whose user space is sheet mm, y down."""

    def __init__(self, canvas: Any) -> None:
        self.c = canvas
        self.colour = "#000000"
        self.width = 0.25
        self.dash: tuple[float, ...] = ()

    # -- state -------------------------------------------------------------------------------

    def _stroke_state(self, colour: str | None, width: float | None, dash: tuple[float, ...] | None) -> None:
        c = self.c
        if colour is not None:
            self.colour = colour
        if width is not None:
            self.width = width
        if dash is not None:
            self.dash = dash
        c.setStrokeColorRGB(*rgb(self.colour))
        c.setLineWidth(self.width)
        c.setDash(list(self.dash) if self.dash else [], 0)

    def _stroke(self, path: Any) -> None:
        self.c.drawPath(path, stroke=1, fill=0)

    def text(self, text: str, x: float, y: float, h: float, font: str = "Helvetica") -> None:
        """The invisible, searchable copy of a lettered text, its base line at (x, y)."""
        if not text.strip():
            return
        c = self.c
        c.saveState()
        c.translate(x, y)
        c.scale(1, -1)
        t = c.beginText(0, 0)
        t.setTextRenderMode(3)
        t.setFont(font, h * 1.4)
        t.textOut(text.translate(_PLAIN))
        c.drawText(t)
        c.restoreState()

    def letters(
        self, text: str, x: float, y: float, h: float, anchor: Any, allow_small: bool = False
    ) -> None:
        """Lettering glyph by glyph: each glyph's strokes in its own units (:func:`_glyph_path`,
        written once), placed by a scaling and a shift, its stroke width in the glyph's units;
        the invisible text under it."""
        pl = lettering.place(text, x, y, h, anchor, allow_small=allow_small)
        if not pl.strokes:
            return
        (ox, oy), u = pl.origin, pl.unit
        w = lettering.stroke_width(h)
        ops = ["q [] 0 d"]
        for ch, gx, dy, s in lettering.glyph_runs(text):
            k = u * s
            ops.append(
                f"q {k:.5g} 0 0 {k:.5g} {ox + gx * u:.3f} {oy + dy * u:.3f} cm {w / k:.4f} w {_glyph_path(ch)} Q"
            )
        ops.append("Q")
        self.c.addLiteral("\n".join(ops))
        bx, by, _bw, bh = pl.bbox
        self.text(text, bx, by + bh, h)

    def filled(self, n: FilledPath) -> None:
        """A filled outline (free text set in outlines), by the nonzero rule; under it the
        invisible searchable copy: in Helvetica when its encoding has the text's characters,
        else in the shipped font (embedded, subset by reportlab), in visual order as a PDF
        text extractor expects (it puts right-to-left runs back in reading order)."""
        if not n.contours:
            return
        from reportlab.pdfgen.canvas import FILL_NON_ZERO

        c = self.c
        c.saveState()
        c.setFillColorRGB(*rgb(n.colour))
        p = c.beginPath()
        for contour in n.contours:
            p.moveTo(*contour[0])
            for seg in contour[1:]:
                if len(seg) == 2:
                    p.lineTo(*seg)
                else:
                    p.curveTo(*seg)
            p.close()
        c.drawPath(p, stroke=0, fill=1, fillMode=FILL_NON_ZERO)
        c.restoreState()
        plain = n.text.translate(_PLAIN)
        bx, by, _bw, bh = n.bbox
        try:
            plain.encode("cp1252")
        except UnicodeEncodeError:
            from drafting.sheet.freetext import visual_text

            self.text(visual_text(n.text), bx, by + bh, bh / 1.4, _free_font())
        else:
            self.text(plain, bx, by + bh, bh / 1.4)

    # -- nodes -------------------------------------------------------------------------------

    def layer(self, layer: m.Layer) -> None:
        c = self.c
        c.saveState()
        saved = (self.colour, self.width, self.dash)
        st = layer.style
        self._stroke_state(st.colour, st.width, st.dash if (st.dash or st.width is not None) else None)
        for n in layer.items:
            self.node(n)
        self.colour, self.width, self.dash = saved
        c.restoreState()

    def node(self, n: object) -> None:
        c = self.c
        if isinstance(n, m.Layer):
            self.layer(n)
        elif isinstance(n, m.Mark):
            c.saveState()
            c.setLineWidth(n.width)
            c.setDash([], 0)
            p = c.beginPath()
            p.moveTo(n.x - 1, n.y)
            p.lineTo(n.x + 1, n.y)
            p.moveTo(n.x, n.y - 1)
            p.lineTo(n.x, n.y + 1)
            if n.ring:
                p.circle(n.x, n.y, RESULT_RING)
            self._stroke(p)
            c.restoreState()
        elif isinstance(n, m.Reading):
            self._body(n.body)
            c.saveState()
            c.setFillColorRGB(*rgb(n.colour))
            for tip, a, b in n.heads:
                p = c.beginPath()
                p.moveTo(*tip)
                p.lineTo(*a)
                p.lineTo(*b)
                p.close()
                c.drawPath(p, stroke=0, fill=1)
            c.restoreState()
        elif isinstance(n, m.Line | m.Arc | m.Poly):
            if isinstance(n, m.Poly) and n.fill is not None:
                c.saveState()
                c.setFillColorRGB(*rgb(n.fill))
                p = c.beginPath()
                p.moveTo(*n.points[0])
                for q in n.points[1:]:
                    p.lineTo(*q)
                p.close()
                c.drawPath(p, stroke=0, fill=1)
                c.restoreState()
            else:
                self._body(n)
        elif isinstance(n, m.Circle):
            p = c.beginPath()
            p.circle(n.center[0], n.center[1], n.r)
            self._stroke(p)
        elif isinstance(n, m.Ellipse):
            c.saveState()
            c.translate(*n.center)
            c.rotate(-n.angle)  # counter-clockwise on the sheet is clockwise in y-down space
            p = c.beginPath()
            p.ellipse(-n.rx, -n.ry, 2 * n.rx, 2 * n.ry)
            self._stroke(p)
            c.restoreState()
        elif isinstance(n, m.Merged):
            c.addLiteral(
                "\n".join(f"{a[0]:.3f} {a[1]:.3f} m {b[0]:.3f} {b[1]:.3f} l" for a, b in n.segments) + "\nS"
            )
        elif isinstance(n, m.Label):
            c.saveState()
            self._stroke_state(n.colour, None, ())
            if n.leader:
                c.setLineWidth(n.leader_width)
                p = c.beginPath()
                p.moveTo(*n.leader[0])
                p.lineTo(*n.leader[1])
                self._stroke(p)
            self.letters(n.text, n.x, n.y, n.height, "c")
            c.restoreState()
        elif isinstance(n, m.Marker):
            c.saveState()
            c.setLineWidth(n.width)
            c.setDash([], 0)
            p = c.beginPath()
            p.circle(n.x, n.y, n.r)
            if n.leader:
                p.moveTo(*n.leader[0])
                p.lineTo(*n.leader[1])
            self._stroke(p)
            self.letters(str(n.step), n.x, n.y, 3.5, "c")
            c.restoreState()
        else:
            self.prim(n)

    def _body(self, n: m.Line | m.Arc | m.Poly) -> None:
        if isinstance(n, m.Line):  # the commonest node: raw operators, no path object
            (x1, y1), (x2, y2) = n.p, n.q
            self.c.addLiteral(f"{x1:.3f} {y1:.3f} m {x2:.3f} {y2:.3f} l S")
            return
        p = self.c.beginPath()
        if isinstance(n, m.Arc):
            # sheet-counter-clockwise angles (y up) are clockwise in the y-down user space
            cx, cy = n.center
            a0 = math.radians(n.start)
            p.moveTo(cx + n.r * math.cos(a0), cy - n.r * math.sin(a0))
            p.arcTo(cx - n.r, cy - n.r, cx + n.r, cy + n.r, -n.start, -n.sweep)
        else:
            p.moveTo(*n.points[0])
            for q in n.points[1:]:
                p.lineTo(*q)
            if n.closed:
                p.close()
        self._stroke(p)

    def prim(self, n: object) -> None:
        """The sheet furniture of :mod:`drafting.sheet` (frame, title block, scale bar, tables)."""
        c = self.c
        if isinstance(n, Group):
            for q in n.items:
                self.prim(q)
        elif isinstance(n, Stroke):
            c.saveState()
            c.setLineWidth(n.width)
            c.setDash(list(n.dash) if n.dash else [], 0)
            p = c.beginPath()
            p.moveTo(*n.points[0])
            for pt in n.points[1:]:
                p.lineTo(*pt)
            if n.closed:
                p.close()
            self._stroke(p)
            c.restoreState()
        elif isinstance(n, Box):
            c.saveState()
            if n.fill:
                c.setFillColorRGB(0, 0, 0)
            if n.stroke_width > 0:
                c.setLineWidth(n.stroke_width)
                c.setDash([], 0)
            c.rect(n.x, n.y, n.w, n.h, stroke=1 if n.stroke_width > 0 else 0, fill=1 if n.fill else 0)
            c.restoreState()
        elif isinstance(n, Lettering):
            self.letters(n.text, n.x, n.y, n.height, n.anchor, n.allow_small)
        elif isinstance(n, FilledPath):
            self.filled(n)
        else:  # pragma: no cover - exhaustive
            raise TypeError(f"unknown primitive {n!r}")


#: the painter under its public name, for other pages drawn from the render model (``--tile``)
Painter = _Painter


def docs_to_pdf(
    docs: Sequence[m.Doc], *, title: str = "", author: str = "", subject: str = "", keywords: str = ""
) -> bytes:
    """One PDF, a page per render-model document, each page the size of its document (mm), with
    ``/ViewerPreferences << /PrintScaling /None >>`` (print at 100 %, not fitted to the paper)."""
    if not docs:
        raise ValueError("a PDF needs at least one page")
    from reportlab import rl_config
    from reportlab.pdfgen.canvas import Canvas

    rl_config.useA85 = 0  # compressed streams as binary: ASCII85 would only make them larger and slower
    buf = io.BytesIO()
    first = docs[0]
    c = Canvas(
        buf, pagesize=(first.width * PT_PER_MM, first.height * PT_PER_MM), invariant=1, pageCompression=1
    )
    c.setTitle(title or first.title)
    c.setAuthor(author)
    c.setSubject(subject or first.desc)
    c.setKeywords(keywords)
    c.setCreator(CREATOR)
    c.setProducer(CREATOR)
    # a plate is at its scale only when printed at 100 %: ask viewers not to fit it to the page
    c.setViewerPreference("PrintScaling", "None")
    for doc in docs:
        c.setPageSize((doc.width * PT_PER_MM, doc.height * PT_PER_MM))
        c.saveState()
        c.transform(PT_PER_MM, 0, 0, -PT_PER_MM, 0, doc.height * PT_PER_MM)  # mm, y down
        c.setLineCap(1)
        c.setLineJoin(1)
        c.setStrokeColorRGB(0, 0, 0)
        painter = _Painter(c)
        for layer in doc.layers:
            painter.layer(layer)
        c.restoreState()
        c.showPage()
    c.save()
    return buf.getvalue()


_FREE_FONT = "MongeFreeText"


def _free_font() -> str:
    """The shipped free-text font registered with reportlab (once a process), for searchable text."""
    from reportlab.pdfbase import pdfmetrics
    from reportlab.pdfbase.ttfonts import TTFont

    from drafting.sheet.freetext import FONT_FILE

    if _FREE_FONT not in pdfmetrics.getRegisteredFontNames():
        pdfmetrics.registerFont(TTFont(_FREE_FONT, str(FONT_FILE)))
    return _FREE_FONT


@functools.lru_cache(maxsize=512)
def _glyph_path(ch: str) -> str:
    """A glyph's strokes as a stroked path in its own units (cap height 1, y down)."""
    ops = []
    for st in lettering.glyph(ch).strokes:
        ops.append(f"{st[0][0]:.5g} {st[0][1]:.5g} m")
        ops.extend(f"{px:.5g} {py:.5g} l" for px, py in (st[1:] or st))  # a dot: a zero-length stroke
    ops.append("S")
    return " ".join(ops)


def plate_metadata(plate: Plate) -> dict[str, str]:
    """The PDF metadata of a plate: title, author, subject (construction — source), keywords (scale)."""
    tb = plate.title_block
    subject = " — ".join(t for t in (tb.construction, tb.source) if t)
    return {"title": tb.title, "author": tb.author, "subject": subject, "keywords": plate.scale.text}


def render_pdf(plate: Plate) -> bytes:
    """The plate as a one-page PDF."""
    from drafting.render.scene import scene

    return docs_to_pdf([scene(plate, merge_strokes=True)], **plate_metadata(plate))


def render_series_pdf(plate: Plate, docs: Iterable[m.Doc] | None = None) -> bytes:
    """The step series of ``plate`` as one PDF, a page per step prefix (``docs``: the pages'
    documents, when already made)."""
    from drafting.render.scene import layout_plate, scene

    if docs is None:
        layout = layout_plate(plate)
        docs = [scene(plate.prefix(k), layout, merge_strokes=True) for k in range(1, len(plate.steps) + 1)]
    return docs_to_pdf(list(docs), **plate_metadata(plate))
