"""The ISO 128 style table: line weights, dash patterns and colours of each line class.

One table that every backend reads (SVG, PDF, DXF, HTML): wide and thin lines in a 2:1 ratio
(:attr:`~drafting.sheet.plate.Plate.line_width`, thin half of it); given lines wide; result lines
extra wide, the next ISO 128 width above wide (1.4 × wide: 0.7 mm on a 0.5 mm plate), as
descriptive geometry draws its results boldest; construction, recall, auxiliary, reference and
dimension lines thin; hidden lines thin dashed (dash 12d, gap 3d), axes thin long-dash–dot (24d,
3d, dot, 3d), auxiliary lines thin dotted (ISO 128 type 07: dots 4d apart, a gap of 3d), the
dashes corrected for the round caps. So the classes a plate must tell apart differ in weight or
dash, not only in colour, and read in a black-and-white print: given wide, result extra wide,
construction thin solid, auxiliary thin dotted, hidden thin dashed (tested). Colour on top:
given black, result a mid-dark blue (grey level 82 of 255 in print; result points are ringed),
construction, recall and auxiliary lines mid grey (112); the highlighted step of a series dark
red (56), so that in a black-and-white print it stands out darker than the grey line work of the
steps before it.
"""

from __future__ import annotations

from drafting.tools.steps import LineClass

_ORDER = (
    "reference",
    "axis",
    "recall",
    "construction",
    "auxiliary",
    "hidden",
    "fold",
    "glue_tab",
    "dimension",
    "given",
    "result",
)
#: Draw order of the line classes inside a step (wide lines last, on top); a class this module
#: does not know is drawn thin, after the thin ones it knows.
CLASS_ORDER = tuple(
    sorted(
        LineClass,
        key=lambda c: (
            _ORDER.index(c.value) if c.value in _ORDER else _ORDER.index("dimension") - 0.5,
            c.value,
        ),
    )
)
WIDE_CLASSES = frozenset({LineClass.GIVEN, LineClass.RESULT})
_COLOURS = {
    "given": "#000000",
    "result": "#1d56c4",
    "construction": "#707070",
    "recall": "#707070",
    "auxiliary": "#707070",
    "glue_tab": "#707070",
}
COLOURS = {c: _COLOURS.get(c.value, "#000000") for c in LineClass}
HIGHLIGHT = "#b0001e"  #: the newest step of a series: dark red, printing about 78 % grey
LABEL_COLOUR = "#000000"
ARROW_LENGTH = 3.0  #: mm, ISO 129 closed filled arrowhead
ARROW_HALF_ANGLE = 15.0  #: degrees
RESULT_RING = 1.3  #: mm, radius of the ring around a result point
POINT_CROSS = 1.0  #: mm, half the arm of a point's cross
MARKER_RADIUS = 3.0  #: mm, the circle of a step number


#: result lines: the ISO 128 width one step (√2, rounded as ISO rounds it: 1.4) above wide
EXTRA_WIDE = 1.4


def weight(cls: LineClass, line_width: float = 0.5) -> float:
    """The stroke width (mm) of a line class: extra wide (results), wide, or thin = half of wide."""
    if cls is LineClass.RESULT:
        return round(EXTRA_WIDE * line_width, 3)
    return line_width if cls in WIDE_CLASSES else line_width / 2


def dash_array(cls: LineClass, line_width: float = 0.5) -> tuple[float, ...]:
    """The ISO 128 dash pattern of a class, scaled to its weight d and corrected for round caps."""
    d = weight(cls, line_width)
    if cls is LineClass.HIDDEN:
        return (12 * d - d, 3 * d + d)
    if cls is LineClass.AXIS:
        # the dot: a dash of 0.1 d, drawn as a round dot by its caps (renderers drop 0-length dashes)
        return (24 * d - d, 3 * d + d, 0.1 * d, 3 * d + d)
    if cls is LineClass.FOLD:
        # ISO 128-20 type 05: long dash, gap, dot, gap, dot, gap
        return (24 * d - d, 3 * d + d, 0.1 * d, 3 * d + d, 0.1 * d, 3 * d + d)
    if cls is LineClass.AUXILIARY:
        return (0.1 * d, 3 * d + d)  # a dot every 4.1 d: 3 d of white between the round dots
    return ()


def rgb(colour: str) -> tuple[float, float, float]:
    """``"#1d56c4"`` → (r, g, b) in 0…1."""
    c = colour.lstrip("#")
    return int(c[0:2], 16) / 255, int(c[2:4], 16) / 255, int(c[4:6], 16) / 255
