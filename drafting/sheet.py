"""The drawing sheet: ISO sizes, frame, title block, scale and scale bar.

- Sizes: ISO 216 A0–A4, portrait or landscape (:class:`Sheet`).
- Border and frame: ISO 5457. The frame line is 0.7 mm, 20 mm from the left (filing) edge and
  10 mm from the others; centring marks (0.7 mm) run from the trimmed edge to 5 mm inside the
  frame at the ends of the sheet's axes of symmetry; optional grid reference zones, 50 mm fields
  counted from the centring marks, lettered A, B, … (without I and O) down the sides and 1, 2, …
  along the top and bottom, in 3.5 mm lettering in the border.
- Title block: ISO 7200, in the bottom right corner of the frame, at most 180 mm wide, each
  field a 2.5 mm caption above its 3.5 mm value (the title in 5 mm); A4 sheets get a compact
  three-row layout.
- Scales: ISO 5455 preferred scales (:func:`choose_scale`), any forced ratio such as the
  ``1:3.852`` printed under Hashish & Shebl's Fig. 5 (:func:`parse_scale`).
- The scale bar, after the same Fig. 5: alternating filled and open segments, labelled in model
  units at round values, the ratio beside it.

The sheet furniture is returned as primitives (:class:`Stroke`, :class:`Box`, :class:`Lettering`
grouped in :class:`Group`), in sheet millimetres with y down; the SVG writer draws them. This
module imports nothing heavy: a plate can be described without loading any renderer.
"""

from __future__ import annotations

import itertools
import math
import re
from dataclasses import dataclass
from typing import Literal

from drafting import lettering
from drafting.errors import UserError

#: ISO 216 sizes (short side, long side) in mm.
SIZES: dict[str, tuple[float, float]] = {
    "A0": (841.0, 1189.0),
    "A1": (594.0, 841.0),
    "A2": (420.0, 594.0),
    "A3": (297.0, 420.0),
    "A4": (210.0, 297.0),
}
FILING_MARGIN = 20.0  #: ISO 5457: left border, for filing
MARGIN = 10.0  #: ISO 5457: the other borders
FRAME_WIDTH = 0.7  #: ISO 5457: frame and centring marks
ZONE_FIELD = 50.0  #: ISO 5457: length of a grid reference field
TITLE_BLOCK_MAX_WIDTH = 180.0  #: ISO 7200
AREA_INSET = 5.0  #: clearance between the frame (or title block) and the drawing area
CAPTION_H = 2.5
VALUE_H = 3.5
TITLE_H = 5.0

Orientation = Literal["landscape", "portrait"]


@dataclass(frozen=True, slots=True)
class Rect:
    """An axis-aligned rectangle in sheet mm (y down): top-left corner, width, height.

    Also a bounding box: :meth:`from_bounds`, the bounds ``x0 … x1``, ``y0 … y1`` and :meth:`union`.
    """

    x: float
    y: float
    w: float
    h: float

    @classmethod
    def from_bounds(cls, x0: float, y0: float, x1: float, y1: float) -> Rect:
        """The rectangle from ``x0`` to ``x1`` across and ``y0`` to ``y1`` down."""
        return cls(x0, y0, x1 - x0, y1 - y0)

    @property
    def right(self) -> float:
        return self.x + self.w

    @property
    def bottom(self) -> float:
        return self.y + self.h

    @property
    def x0(self) -> float:
        return self.x

    @property
    def y0(self) -> float:
        return self.y

    @property
    def x1(self) -> float:
        return self.right

    @property
    def y1(self) -> float:
        return self.bottom

    def union(self, other: Rect) -> Rect:
        """The smallest rectangle holding both."""
        return Rect.from_bounds(
            min(self.x, other.x),
            min(self.y, other.y),
            max(self.right, other.right),
            max(self.bottom, other.bottom),
        )

    def contains(self, other: Rect, tol: float = 1e-9) -> bool:
        return (
            other.x >= self.x - tol
            and other.y >= self.y - tol
            and other.right <= self.right + tol
            and other.bottom <= self.bottom + tol
        )

    def intersects(self, other: Rect) -> bool:
        """Whether the interiors overlap (touching edges do not count)."""
        return (
            self.x < other.right and other.x < self.right and self.y < other.bottom and other.y < self.bottom
        )

    def inset(self, d: float) -> Rect:
        return Rect(self.x + d, self.y + d, self.w - 2 * d, self.h - 2 * d)

    def astuple(self) -> tuple[float, float, float, float]:
        return (self.x, self.y, self.w, self.h)


@dataclass(frozen=True, slots=True)
class Sheet:
    """An ISO 216 sheet: ``size`` A0–A4, ``orientation``, optional grid reference ``zones``."""

    size: str = "A3"
    orientation: Orientation = "landscape"
    zones: bool = False

    def __post_init__(self) -> None:
        if self.size not in SIZES:
            raise UserError(f"sheet {self.size!r}: allowed sizes are {', '.join(SIZES)}")
        if self.orientation not in ("landscape", "portrait"):
            raise UserError(f"orientation {self.orientation!r}: allowed are landscape, portrait")

    @property
    def width(self) -> float:
        short, long = SIZES[self.size]
        return long if self.orientation == "landscape" else short

    @property
    def height(self) -> float:
        short, long = SIZES[self.size]
        return short if self.orientation == "landscape" else long

    @property
    def frame(self) -> Rect:
        """The ISO 5457 frame: 20 mm from the left edge, 10 mm from the others."""
        return Rect(FILING_MARGIN, MARGIN, self.width - FILING_MARGIN - MARGIN, self.height - 2 * MARGIN)

    @property
    def compact(self) -> bool:
        """A4 sheets use the compact title block."""
        return self.size == "A4"


# --- primitives the SVG writer draws ------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Stroke:
    """A stroked polyline (closed with ``closed``), ``width`` mm, with an optional dash pattern."""

    points: tuple[tuple[float, float], ...]
    width: float
    closed: bool = False
    dash: tuple[float, ...] = ()


@dataclass(frozen=True, slots=True)
class Box:
    """A rectangle: filled black when ``fill``, outlined when ``stroke_width`` > 0."""

    x: float
    y: float
    w: float
    h: float
    stroke_width: float = 0.0
    fill: bool = False


@dataclass(frozen=True, slots=True)
class Lettering:
    """Text to be lettered (see :func:`drafting.lettering.text_path` for ``anchor``)."""

    text: str
    x: float
    y: float
    height: float
    anchor: lettering.Anchor = "start"
    allow_small: bool = False


@dataclass(frozen=True, slots=True)
class Group:
    """Primitives under one SVG group with a stable ``id`` and a ``cls`` (the class attribute)."""

    id: str
    cls: str
    items: tuple[Stroke | Box | Lettering | Group, ...]
    attrs: tuple[tuple[str, str], ...] = ()
    label: str = ""  #: an accessible name (aria-label and <title>)


Prim = Stroke | Box | Lettering | Group


# --- scales --------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Scale:
    """A drawing scale: ``model_per_mm`` model units per sheet millimetre, and its ratio text.

    ``1:5`` is ``Scale(5.0, "1:5")``; ``2:1`` is ``Scale(0.5, "2:1")``.
    """

    model_per_mm: float
    text: str

    def __post_init__(self) -> None:
        if not (self.model_per_mm > 0 and math.isfinite(self.model_per_mm)):
            raise ValueError(f"a scale needs model units per mm > 0, got {self.model_per_mm!r}")

    def to_sheet(self, model_length: float) -> float:
        """Sheet mm for a model length."""
        return model_length / self.model_per_mm

    def to_model(self, sheet_mm: float) -> float:
        """Model length for sheet mm."""
        return sheet_mm * self.model_per_mm


def _num(v: float) -> str:
    """A short exact-looking decimal: 5 → "5", 3.852 → "3.852", 0.25 → "0.25"."""
    r = round(v, 9)
    if r == int(r) and abs(r) < 1e15:
        return str(int(r))
    return f"{r:.9f}".rstrip("0").rstrip(".")


def _preferred() -> list[tuple[float, str]]:
    """ISO 5455 preferred scales, from the largest enlargement to the smallest reduction."""
    out: list[tuple[float, str]] = []
    for k in range(9, -1, -1):
        for m in (5, 2, 1):
            if k == 0 and m == 1:
                continue
            if m * 10**k >= 2:
                out.append((1.0 / (m * 10**k), f"{m * 10**k}:1"))
    out.append((1.0, "1:1"))
    for k in range(0, 10):
        for m in (2, 5, 10):
            out.append((float(m * 10**k), f"1:{m * 10**k}"))
    return out


PREFERRED: tuple[tuple[float, str], ...] = tuple(_preferred())


def choose_scale(extent_w: float, extent_h: float, area_w: float, area_h: float) -> Scale:
    """The largest ISO 5455 preferred scale at which an extent (model units) fits an area (mm).

    Preferred scales: 50:1, 20:1, 10:1, 5:1, 2:1, 1:1, 1:2, 1:5, 1:10, 1:20, 1:50 … (and their
    decades). A zero extent fits at any scale: 1:1 is returned.
    """
    if extent_w < 0 or extent_h < 0 or not (area_w > 0 and area_h > 0):
        raise ValueError(f"extent {extent_w} x {extent_h} and area {area_w} x {area_h} mm must be positive")
    if extent_w == 0 and extent_h == 0:
        return Scale(1.0, "1:1")
    for model_per_mm, text in PREFERRED:
        if extent_w / model_per_mm <= area_w * (1 + 1e-12) and extent_h / model_per_mm <= area_h * (
            1 + 1e-12
        ):
            return Scale(model_per_mm, text)
    raise ValueError(f"extent {extent_w} x {extent_h} is too large for any scale down to 1:10^10")


_SCALE_RE = re.compile(r"\s*([0-9]+(?:\.[0-9]*)?|\.[0-9]+)\s*:\s*([0-9]+(?:\.[0-9]*)?|\.[0-9]+)\s*")
_ALLOWED = '"auto", "1:N" (a reduction) or "N:1" (an enlargement), N a number > 0, e.g. 1:5, 1:3.852, 2:1'


def parse_scale(text: str) -> Scale | None:
    """``"1:5"``, ``"1:3.852"``, ``"2:1"`` → a :class:`Scale`; ``"auto"`` → ``None``.

    Raises :class:`~drafting.errors.UserError` naming the value and the allowed forms.
    """
    if text.strip().lower() == "auto":
        return None
    m = _SCALE_RE.fullmatch(text)
    if not m:
        raise UserError(f"scale {text!r}: allowed forms are {_ALLOWED}")
    a, b = float(m.group(1)), float(m.group(2))
    if a <= 0 or b <= 0:
        raise UserError(f"scale {text!r}: both sides must be > 0; allowed forms are {_ALLOWED}")
    if a != 1 and b != 1:
        raise UserError(f"scale {text!r}: one side must be 1; allowed forms are {_ALLOWED}")
    return Scale(b / a, f"{_num(a)}:{_num(b)}")


@dataclass(frozen=True, slots=True)
class Fit:
    """Whether an extent fits an area at a scale, its drawn size, and the scale that would fit."""

    fits: bool
    drawn_w: float
    drawn_h: float
    would_fit: Scale

    def message(self, scale: Scale, area_w: float, area_h: float) -> str:
        return (
            f"the drawing does not fit the sheet at {scale.text}: it would be {self.drawn_w:.1f} x "
            f"{self.drawn_h:.1f} mm, the drawing area is {area_w:.1f} x {area_h:.1f} mm; "
            f"use --scale {self.would_fit.text} or smaller (or --scale auto)"
        )


def check_fit(extent_w: float, extent_h: float, area_w: float, area_h: float, scale: Scale) -> Fit:
    """Whether an extent (model units) fits an area (mm) at ``scale``; else the scale that fits."""
    dw, dh = scale.to_sheet(extent_w), scale.to_sheet(extent_h)
    ok = dw <= area_w * (1 + 1e-12) and dh <= area_h * (1 + 1e-12)
    return Fit(ok, dw, dh, choose_scale(extent_w, extent_h, area_w, area_h))


# --- title block ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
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


def _fit_line(text: str, width: float, nominal: float) -> tuple[str, float]:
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


def _field(fid: str, caption: str, value: str, x: float, y: float, w: float, h: float, vh: float) -> Group:
    items: list[Prim] = [Lettering(caption, x + 1.5, y + 1.3 + CAPTION_H, CAPTION_H)]
    if value:
        text, th = _fit_line(value, w - 3.0, vh)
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
            (11.0, [("construction", "Construction", block.construction, 0.5, VALUE_H),
                    ("source", "Source", block.source, 0.5, VALUE_H)]),
            (11.0, [("author", "Author", block.author, 45 / 180, VALUE_H),
                    ("institution", "Institution", block.institution, 45 / 180, VALUE_H),
                    ("scale", "Scale", scale, 25 / 180, VALUE_H),
                    ("size", "Size", sheet.size, 15 / 180, VALUE_H),
                    ("date", "Date", block.date or "", 25 / 180, VALUE_H),
                    ("sheet", "Sheet", sheet_no, 25 / 180, VALUE_H)]),
        ]  # fmt: skip
    else:
        rows = [
            (11.0, [("source", "Source", block.source, 110 / 180, VALUE_H),
                    ("institution", "Institution", block.institution, 70 / 180, VALUE_H)]),
            (11.0, [("construction", "Construction", block.construction, 110 / 180, VALUE_H),
                    ("author", "Author", block.author, 70 / 180, VALUE_H)]),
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


@dataclass(frozen=True, slots=True)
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
    return float(_num(best)) if best >= 1e-9 else best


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
    half_last = lettering.advance(_num(bar.model_length), bar.label_height) / 2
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
        items.append(Lettering(_num(v), bar.x + i * seg, base, bar.label_height, "middle"))
    unit_x, ratio_x = _bar_text_x(bar, length)
    if bar.unit:
        items.append(Lettering(bar.unit, unit_x, base, bar.label_height))
    items.append(Lettering(scale.text, ratio_x, bar.y + bar.height, bar.ratio_height))
    attrs = (
        ("data-model-length", _num(bar.model_length)),
        ("data-length-mm", _num(length)),
        ("data-unit", bar.unit),
        ("data-scale", scale.text),
    )
    unit = f" {bar.unit}" if bar.unit else ""
    return Group(
        "scale-bar",
        "scale-bar",
        tuple(items),
        attrs,
        label=f"Scale bar {_num(bar.model_length)}{unit}, {scale.text}",
    )


__all__ = [
    "PREFERRED",
    "SIZES",
    "Box",
    "Fit",
    "Group",
    "Lettering",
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
