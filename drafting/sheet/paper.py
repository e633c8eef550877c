"""The sheet's values: ISO 216 sizes, the ISO 5457 frame, rectangles, and the drawing primitives.

- Sizes: ISO 216 A0–A4, portrait or landscape (:class:`Sheet`).
- Border and frame: ISO 5457. The frame line is 0.7 mm, 20 mm from the left (filing) edge and
  10 mm from the others (:attr:`Sheet.frame`).
- :class:`Rect`: an axis-aligned rectangle (also a bounding box) in sheet mm, y down.
- The primitives sheet furniture is returned as (:class:`Stroke`, :class:`Box`,
  :class:`Lettering` grouped in :class:`Group`), in sheet millimetres with y down; the renderers
  draw them.

:mod:`drafting.sheet` re-exports every public name here.
"""

from __future__ import annotations

from typing import Literal

from drafting.core.boxes import Rect as Rect  # sheet code names it from here
from drafting.core.errors import UserError
from drafting.core.record import record
from drafting.sheet import lettering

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

Orientation = Literal["landscape", "portrait"]


@record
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


@record
class Stroke:
    """A stroked polyline (closed with ``closed``), ``width`` mm, with an optional dash pattern."""

    points: tuple[tuple[float, float], ...]
    width: float
    closed: bool = False
    dash: tuple[float, ...] = ()


@record
class Box:
    """A rectangle: filled black when ``fill``, outlined when ``stroke_width`` > 0."""

    x: float
    y: float
    w: float
    h: float
    stroke_width: float = 0.0
    fill: bool = False


@record
class Lettering:
    """Text to be lettered (see :func:`drafting.sheet.lettering.text_path` for ``anchor``)."""

    text: str
    x: float
    y: float
    height: float
    anchor: lettering.Anchor = "start"
    allow_small: bool = False


@record
class FilledPath:
    """A filled outline in sheet mm, y down: free text set in the shipped font (see
    :mod:`drafting.sheet.freetext`), filled by the nonzero rule in ``colour``, no stroke.

    Each contour is its start point ``(x, y)`` followed by its segments: ``(x, y)`` a straight
    line to that point, ``(x1, y1, x2, y2, x, y)`` a cubic Bézier curve with those control points;
    every contour is closed. ``text`` is what it reads (an accessible name, a searchable copy),
    ``bbox`` its ink box (x, y, w, h)."""

    text: str
    contours: tuple[tuple[tuple[float, ...], ...], ...]
    bbox: tuple[float, float, float, float]
    colour: str = "#000000"


@record
class Group:
    """Primitives under one SVG group with a stable ``id`` and a ``cls`` (the class attribute)."""

    id: str
    cls: str
    items: tuple[Stroke | Box | Lettering | FilledPath | Group, ...]
    attrs: tuple[tuple[str, str], ...] = ()
    label: str = ""  #: an accessible name (aria-label and <title>)


Prim = Stroke | Box | Lettering | FilledPath | Group
