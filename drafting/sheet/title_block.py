"""The ISO 7200 title block: its fields, where it sits, and how a long value is fitted.

In the bottom right corner of the frame, at most 180 mm wide, each field a 2.5 mm caption above
its 3.5 mm value (the title in 5 mm); A4 sheets get a compact three-row layout. A value too long
for its field is lettered smaller, then cut with an ellipsis (:func:`fit_line`); a Source first
loses what follows its citation's colon (:func:`_citation`). A value the stroke lettering cannot
draw (``Groß``, ``Nguyễn``, ``محمد``) is set in outlines (:mod:`drafting.sheet.freetext`) by the same
rule; a right-to-left value is aligned to its field's right edge.

:mod:`drafting.sheet` re-exports every public name here.
"""

from __future__ import annotations

import math

from drafting.core.record import record
from drafting.sheet import freetext, lettering
from drafting.sheet.paper import FRAME_WIDTH, Box, Group, Lettering, Prim, Rect, Sheet, Stroke

TITLE_BLOCK_MAX_WIDTH = 180.0  #: ISO 7200
CAPTION_H = 2.5
VALUE_H = 3.5
TITLE_H = 5.0
#: The least room (mm) between the ink of a value set in outlines and its field's bottom line.
_OUTLINE_CLEARANCE = 0.6


@record
class TitleBlock:
    """The ISO 7200 title block's fields. ``date`` is printed only when given (never a clock).

    ``scale`` empty means the plate's own scale text; ``sheet_k`` of ``sheet_n`` numbers the
    sheets of a step series.
    """

    title: str
    construction: str = ""
    source: str = ""  #: the paper and figure, e.g. "Hashish & Shebl (1989), Fig. 5"
    scale: str = ""
    drawing_number: str = ""
    author: str = ""
    institution: str = ""
    date: str | None = None
    sheet_k: int = 1
    sheet_n: int = 1


def title_block_rect(sheet: Sheet) -> Rect:
    """Where the title block sits: the bottom right corner of the frame."""
    f = sheet.frame
    w = min(TITLE_BLOCK_MAX_WIDTH, f.w)
    h = 36.0 if sheet.compact else 47.0
    return Rect(f.right - w, f.bottom - h, w, h)


def fit_line(text: str, width: float, nominal: float) -> tuple[str, float]:
    """The text and height (≥ 2.5 mm, ≤ ``nominal``) at which a title-block value fits ``width``.

    The rule for a value too long for its field: it is lettered smaller, at the largest height
    (rounded down to 0.1 mm) at which it fits, but never below 2.5 mm (ISO 3098's smallest); if it
    does not fit at 2.5 mm it is cut after the last whole character that leaves room for an
    ellipsis, trailing spaces dropped, and ``…`` appended (``"A very long title …"`` →
    ``"A very long ti…"``). A cut never falls inside lettering markup (``_{…}``, ``_x``, ``\\_``):
    a subscript is kept whole or dropped. Any length is accepted; the work is linear in it (a
    10,000-character title fits in milliseconds).
    """
    if not text:
        return text, nominal
    adv = lettering.advance(text, nominal)
    if adv <= width:
        return text, nominal
    h = max(lettering.MIN_HEIGHT_MM, math.floor(nominal * width / adv * 10) / 10)
    if lettering.advance(text, h) <= width:
        return text, h
    text = lettering.composed(text)
    ellipsis = lettering.advance("…", 1.0)
    cut = ""
    for end, a in reversed(lettering.cut_points(text)):
        if (a + ellipsis) * h <= width:  # the sum advance() makes of text[:end] + "…"
            cut = text[:end]
            break
    cut = cut.rstrip()
    if cut.endswith("_") and not cut.endswith("\\_"):
        cut = cut[:-1] + "\\_"  # a lone underscore stays one: "_…" would subscript the ellipsis
    return cut + "…", h


def _citation(value: str, width: float, outlines: bool = False) -> str:
    """A Source too long for its field at 2.5 mm, kept to its citation: the part before ``": "``
    (``"Monge (1799), §§ 27–28: the plane perpendicular to a line"`` → ``"Monge (1799), §§ 27–28"``),
    so that it is cut there rather than in the middle of a word."""
    head, sep, _ = value.partition(": ")
    advance = freetext.shaped_advance if outlines else lettering.advance
    if sep and advance(value, lettering.MIN_HEIGHT_MM) > width:
        return head
    return value


def _field(fid: str, caption: str, value: str, x: float, y: float, w: float, h: float, vh: float) -> Group:
    items: list[Prim] = [Lettering(caption, x + 1.5, y + 1.3 + CAPTION_H, CAPTION_H)]
    if value and freetext.needs_outlines(value):
        freetext.check(value)
        src = _citation(value, w - 3.0, outlines=True) if fid == "source" else value
        text, th = freetext.fit_line(src, w - 3.0, vh, lettering.MIN_HEIGHT_MM)
        at, anchor = (x + w - 1.5, "end") if freetext.is_rtl(text) else (x + 1.5, "start")
        base = y + h - max(1.25, 0.4 * th)
        fp = freetext.set_text(text, at, base, th, anchor)
        below = fp.bbox[1] + fp.bbox[3] - (y + h - _OUTLINE_CLEARANCE)
        if below > 0:  # deep descenders (Arabic ي ج, a dot below ệ): raised off the field's line
            fp = freetext.set_text(text, at, base - below, th, anchor)
        items.append(fp)
    elif value:
        text, th = fit_line(_citation(value, w - 3.0) if fid == "source" else value, w - 3.0, vh)
        items.append(Lettering(text, x + 1.5, y + h - max(1.25, 0.4 * th), th))
    return Group(f"tb-{fid}", "tb-field", tuple(items), label=f"{caption}: {value}" if value else caption)


def title_block(sheet: Sheet, block: TitleBlock, scale_text: str = "") -> Group:
    """The title block's lines and lettering (ISO 7200; the compact layout on A4)."""
    r = title_block_rect(sheet)
    x0, y0, w = r.x, r.y, r.w
    scale = block.scale or scale_text
    sheet_no = f"{block.sheet_k}/{block.sheet_n}"
    # (id, caption, value, column start, column width, value height) per row; widths fractions of w
    rows: list[tuple[float, list[tuple[str, str, str, float, float]]]]
    if sheet.compact:
        rows = [
            (14.0, [("title", "Title", block.title, 130 / 180, TITLE_H),
                    ("number", "Drawing number", block.drawing_number, 50 / 180, VALUE_H)]),
            (11.0, [("construction", "Construction", block.construction, 63 / 180, VALUE_H),
                    ("source", "Source", block.source, 117 / 180, VALUE_H)]),
            (11.0, [("author", "Author", block.author, 45 / 180, VALUE_H),
                    ("institution", "Institution", block.institution, 45 / 180, VALUE_H),
                    ("scale", "Scale", scale, 25 / 180, VALUE_H),
                    ("size", "Size", sheet.size, 15 / 180, VALUE_H),
                    ("date", "Date", block.date or "", 25 / 180, VALUE_H),
                    ("sheet", "Sheet", sheet_no, 25 / 180, VALUE_H)]),
        ]  # fmt: skip
    else:
        rows = [
            (11.0, [("source", "Source", block.source, 120 / 180, VALUE_H),
                    ("institution", "Institution", block.institution, 60 / 180, VALUE_H)]),
            (11.0, [("construction", "Construction", block.construction, 120 / 180, VALUE_H),
                    ("author", "Author", block.author, 60 / 180, VALUE_H)]),
            (14.0, [("title", "Title", block.title, 1.0, TITLE_H)]),
            (11.0, [("scale", "Scale", scale, 30 / 180, VALUE_H),
                    ("size", "Size", sheet.size, 25 / 180, VALUE_H),
                    ("date", "Date", block.date or "", 30 / 180, VALUE_H),
                    ("number", "Drawing number", block.drawing_number, 60 / 180, VALUE_H),
                    ("sheet", "Sheet", sheet_no, 35 / 180, VALUE_H)]),
        ]  # fmt: skip
    thin = FRAME_WIDTH / 2
    items: list[Prim] = [Box(x0, y0, w, r.h, stroke_width=FRAME_WIDTH)]
    y = y0
    for i, (rh, cols) in enumerate(rows):
        if i:
            items.append(Stroke(((x0, y), (x0 + w, y)), thin))
        x = x0
        for j, (fid, caption, value, frac, vh) in enumerate(cols):
            cw = frac * w
            if j:
                items.append(Stroke(((x, y), (x, y + rh)), thin))
            items.append(_field(fid, caption, value, x, y, cw, rh, vh))
            x += cw
        y += rh
    return Group("title-block", "title-block", tuple(items), label=f"Title block: {block.title}")
