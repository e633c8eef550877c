"""The drawing sheet: ISO sizes, frame, title block, scale and scale bar.

- Sizes: ISO 216 A0–A4, portrait or landscape (:class:`Sheet`, in :mod:`drafting.sheet.paper`).
- Border and frame: ISO 5457. The frame line is 0.7 mm, 20 mm from the left (filing) edge and
  10 mm from the others; centring marks (0.7 mm) run from the trimmed edge to 5 mm inside the
  frame at the ends of the sheet's axes of symmetry; optional grid reference zones, 50 mm fields
  counted from the centring marks, lettered A, B, … (without I and O) down the sides and 1, 2, …
  along the top and bottom, in 3.5 mm lettering in the border.
- Title block: ISO 7200, in the bottom right corner of the frame (:mod:`drafting.sheet.title_block`).
- Scales: ISO 5455 preferred scales (:func:`choose_scale`), any forced ratio such as the
  ``1:3.852`` printed under Hashish & Shebl's Fig. 5 (:func:`parse_scale`), in
  :mod:`drafting.sheet.scale`.
- The scale bar, after the same Fig. 5: alternating filled and open segments, labelled in model
  units at round values, the ratio beside it.

The sheet furniture is returned as primitives (:class:`Stroke`, :class:`Box`, :class:`Lettering`
grouped in :class:`Group`), in sheet millimetres with y down; the SVG writer draws them. This
module imports nothing heavy: a plate can be described without loading any renderer. Every
public name of :mod:`drafting.sheet.paper`, :mod:`drafting.sheet.scale` and :mod:`drafting.sheet.title_block` is
importable from here.
"""

from __future__ import annotations

import itertools
import math

from drafting.core.record import record
from drafting.sheet import lettering
from drafting.sheet.paper import (
    FILING_MARGIN,
    FRAME_WIDTH,
    MARGIN,
    SIZES,
    Box,
    FilledPath,
    Group,
    Lettering,
    Orientation,
    Prim,
    Rect,
    Sheet,
    Stroke,
)
from drafting.sheet.scale import PREFERRED, Fit, Scale, check_fit, choose_scale, number_text, parse_scale
from drafting.sheet.title_block import (
    CAPTION_H,
    TITLE_BLOCK_MAX_WIDTH,
    TITLE_H,
    VALUE_H,
    TitleBlock,
    title_block,
    title_block_rect,
)
from drafting.sheet.title_block import fit_line as fit_line

ZONE_FIELD = 50.0  #: ISO 5457: length of a grid reference field
AREA_INSET = 5.0  #: clearance between the frame (or title block) and the drawing area

# --- frame, centring marks, zones ---------------------------------------------------------

_ZONE_LETTERS = "ABCDEFGHJKLMNPQRSTUVWXYZ"  # ISO 5457: no I, no O


def _zone_edges(lo: float, hi: float, centre: float) -> list[float]:
    """Field boundaries: ``centre`` ± k·50 mm inside (lo, hi), plus lo and hi."""
    out = {lo, hi}
    k = 0
    while centre - k * ZONE_FIELD > lo or centre + k * ZONE_FIELD < hi:
        for v in (centre - k * ZONE_FIELD, centre + k * ZONE_FIELD):
            if lo < v < hi:
                out.add(v)
        k += 1
    return sorted(out)


def frame(sheet: Sheet) -> Group:
    """The ISO 5457 frame, centring marks and (if ``sheet.zones``) grid reference zones."""
    f = sheet.frame
    W, H = sheet.width, sheet.height
    cx, cy = W / 2, H / 2
    tb = title_block_rect(sheet)
    items: list[Prim] = [Box(f.x, f.y, f.w, f.h, stroke_width=FRAME_WIDTH)]
    bottom_end = f.bottom if tb.x <= cx <= tb.right else f.bottom - 5
    marks = (
        Stroke(((0.0, cy), (f.x + 5, cy)), FRAME_WIDTH),
        Stroke(((W, cy), (f.right - 5, cy)), FRAME_WIDTH),
        Stroke(((cx, 0.0), (cx, f.y + 5)), FRAME_WIDTH),
        Stroke(((cx, H), (cx, bottom_end)), FRAME_WIDTH),
    )
    groups: list[Prim] = [
        Group("frame-line", "frame", tuple(items)),
        Group("centring-marks", "centring", marks),
    ]
    if sheet.zones:
        zone: list[Prim] = []
        thin = FRAME_WIDTH / 2
        xs = _zone_edges(f.x, f.right, cx)
        ys = _zone_edges(f.y, f.bottom, cy)
        for x in xs[1:-1]:
            zone += [Stroke(((x, f.y), (x, f.y - 5)), thin), Stroke(((x, f.bottom), (x, f.bottom + 5)), thin)]
        for y in ys[1:-1]:
            zone += [Stroke(((f.x, y), (f.x - 5, y)), thin), Stroke(((f.right, y), (f.right + 5, y)), thin)]
        for i, (a, b) in enumerate(itertools.pairwise(xs)):
            m = (a + b) / 2
            zone += [
                Lettering(str(i + 1), m, f.y - 5, VALUE_H, "c"),
                Lettering(str(i + 1), m, f.bottom + 5, VALUE_H, "c"),
            ]
        for i, (a, b) in enumerate(itertools.pairwise(ys)):
            m = (a + b) / 2
            letter = _ZONE_LETTERS[i % len(_ZONE_LETTERS)]
            zone += [
                Lettering(letter, f.x - 5, m, VALUE_H, "c"),
                Lettering(letter, f.right + 5, m, VALUE_H, "c"),
            ]
        groups.append(Group("zones", "zones", tuple(zone), label="Grid reference zones"))
    return Group("frame", "frame", tuple(groups))


# --- drawing area and scale bar ------------------------------------------------------------

SCALE_BAR_H = 2.0  #: height of the bar (mm)
SCALE_BAR_STRIP = 16.0  #: room the bar and its lettering take, vertically (mm)


def _bar_beside_title_block(sheet: Sheet) -> bool:
    f = sheet.frame
    return f.w - title_block_rect(sheet).w >= 120.0


def drawing_area(sheet: Sheet) -> Rect:
    """The rectangle a construction may fill: inside the frame, above the title block.

    On sheets whose title block leaves no room beside it for the scale bar (A4 portrait), the
    bar's strip is kept free at the bottom of the area too.
    """
    f = sheet.frame
    tb = title_block_rect(sheet)
    bottom = tb.y - AREA_INSET
    if not _bar_beside_title_block(sheet):
        bottom -= SCALE_BAR_STRIP
    return Rect(f.x + AREA_INSET, f.y + AREA_INSET, f.w - 2 * AREA_INSET, bottom - f.y - AREA_INSET)


def scale_bar_slot(sheet: Sheet) -> tuple[float, float, float]:
    """Where the scale bar goes by default: (x of its left end, y of its top, the most mm it may take)."""
    f = sheet.frame
    tb = title_block_rect(sheet)
    if _bar_beside_title_block(sheet):
        return f.x + 10.0, f.bottom - AREA_INSET - SCALE_BAR_H - 3.0, tb.x - f.x - 60.0
    return f.x + 10.0, tb.y - AREA_INSET - SCALE_BAR_H - 3.0, f.w - 60.0


@record
class ScaleBar:
    """A scale bar: ``model_length`` in model units (named ``unit``, "" for none), at (x, y).

    ``x`` is the bar's left end, ``y`` its top edge, in sheet mm. ``divisions`` 0 chooses them
    from the length (5 for 1·10ⁿ and 5·10ⁿ, 4 for 2·10ⁿ).
    """

    model_length: float
    x: float
    y: float
    unit: str = ""
    divisions: int = 0
    height: float = SCALE_BAR_H
    label_height: float = CAPTION_H
    ratio_height: float = VALUE_H


def round_length(scale: Scale, max_mm: float = 100.0) -> float:
    """The largest model length of the form 1, 2 or 5 × 10ⁿ whose bar is at most ``max_mm`` long."""
    limit = scale.to_model(max_mm)
    k = math.floor(math.log10(limit))
    best = 10.0**k
    for m in (1, 2, 5, 10):
        v = m * 10.0**k
        if v <= limit * (1 + 1e-12):
            best = v
    return float(number_text(best)) if best >= 1e-9 else best


def default_scale_bar(sheet: Sheet, scale: Scale, unit: str = "", max_mm: float = 100.0) -> ScaleBar:
    """A round scale bar in the sheet's default slot (see :func:`scale_bar_slot`)."""
    x, y, room = scale_bar_slot(sheet)
    return ScaleBar(round_length(scale, min(max_mm, room)), x, y, unit)


def _divisions(model_length: float) -> int:
    for n in (5, 4, 6, 3, 2):
        step = model_length / n
        k = math.floor(math.log10(step))
        mant = step / 10.0**k
        if any(abs(mant - m) < 1e-9 for m in (1, 2, 2.5, 5, 10)):
            return n
    return 1


def _bar_text_x(bar: ScaleBar, length: float) -> tuple[float, float]:
    """Where the unit name and the ratio start: after the last number, clear of it."""
    half_last = lettering.advance(number_text(bar.model_length), bar.label_height) / 2
    unit_x = bar.x + length + half_last + 1.0
    ratio_x = bar.x + length + max(4.0, half_last + 2.5)
    if bar.unit:
        ratio_x = max(ratio_x, unit_x + lettering.advance(bar.unit, bar.label_height) + 3.0)
    return unit_x, ratio_x


def scale_bar_extent(bar: ScaleBar, scale: Scale) -> Rect:
    """The rectangle the scale bar and its lettering take on the sheet."""
    length = scale.to_sheet(bar.model_length)
    _, ratio_x = _bar_text_x(bar, length)
    right = ratio_x + lettering.advance(scale.text, bar.ratio_height)
    left = bar.x - lettering.advance("0", bar.label_height) / 2
    top = bar.y - 1.2 - bar.label_height - 0.3
    return Rect(left, top, right - left, bar.y + bar.height + 0.3 - top)


def scale_bar(bar: ScaleBar, scale: Scale) -> Group:
    """The scale bar's primitives: alternating filled and open segments, numbers, unit, ratio.

    The group carries ``data-model-length`` and ``data-length-mm``; its boxes and strokes span
    exactly ``data-length-mm`` horizontally (the open segments are one outline box).
    """
    if not bar.model_length > 0:
        raise ValueError(f"scale bar length must be > 0, got {bar.model_length!r}")
    length = scale.to_sheet(bar.model_length)
    n = bar.divisions or _divisions(bar.model_length)
    seg = length / n
    thin = 0.25
    items: list[Prim] = []
    for i in range(0, n, 2):
        items.append(Box(bar.x + i * seg, bar.y, seg, bar.height, fill=True))
    items.append(Box(bar.x, bar.y, length, bar.height, stroke_width=thin))
    base = bar.y - 1.2
    for i in range(n + 1):
        v = bar.model_length * i / n
        items.append(Lettering(number_text(v), bar.x + i * seg, base, bar.label_height, "middle"))
    unit_x, ratio_x = _bar_text_x(bar, length)
    if bar.unit:
        items.append(Lettering(bar.unit, unit_x, base, bar.label_height))
    items.append(Lettering(scale.text, ratio_x, bar.y + bar.height, bar.ratio_height))
    attrs = (
        ("data-model-length", number_text(bar.model_length)),
        ("data-length-mm", number_text(length)),
        ("data-unit", bar.unit),
        ("data-scale", scale.text),
    )
    unit = f" {bar.unit}" if bar.unit else ""
    return Group(
        "scale-bar",
        "scale-bar",
        tuple(items),
        attrs,
        label=f"Scale bar {number_text(bar.model_length)}{unit}, {scale.text}",
    )


__all__ = [
    "AREA_INSET",
    "CAPTION_H",
    "FILING_MARGIN",
    "FRAME_WIDTH",
    "MARGIN",
    "PREFERRED",
    "SCALE_BAR_H",
    "SCALE_BAR_STRIP",
    "SIZES",
    "TITLE_BLOCK_MAX_WIDTH",
    "TITLE_H",
    "VALUE_H",
    "ZONE_FIELD",
    "Box",
    "FilledPath",
    "Fit",
    "Group",
    "Lettering",
    "Orientation",
    "Prim",
    "Rect",
    "Scale",
    "ScaleBar",
    "Sheet",
    "Stroke",
    "TitleBlock",
    "check_fit",
    "choose_scale",
    "default_scale_bar",
    "drawing_area",
    "frame",
    "parse_scale",
    "round_length",
    "scale_bar",
    "scale_bar_extent",
    "scale_bar_slot",
    "title_block",
    "title_block_rect",
]
