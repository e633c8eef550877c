"""The render model: a plate laid out once into positioned primitives, which every backend draws.

:func:`drafting.render.scene.scene` turns a :class:`~drafting.sheet.plate.Plate` and its
:class:`~drafting.render.scene.Placement` into a :class:`Doc`: a tree of :class:`Layer` groups (the
sheet, one per step with one per line class and one for labels, the annotations) holding
primitives in sheet millimetres (y down): marks (points), lines, circles, arcs, ellipses,
polylines and filled areas, readings (a body with arrowheads), merged strokes, labels and step
numbers as lettering, and the sheet furniture of :mod:`drafting.sheet` (strokes, boxes,
lettering, filled outlines of free text (:class:`FilledPath`), groups). Each layer carries its stroke style (colour, width, dash) from the ISO 128
table (:mod:`drafting.render.style`) and the ``data-*`` attributes a reader of the output
re-measures with. Backends (:mod:`.svg`, :mod:`.pdf`, :mod:`.dxf`, :mod:`.html`) consume only this.
"""

from __future__ import annotations

from drafting.core.record import record
from drafting.sheet import Box, Group, Lettering, Stroke
from drafting.sheet.paper import FilledPath

__all__ = [
    "Arc",
    "Box",
    "Circle",
    "Doc",
    "Ellipse",
    "FilledPath",
    "Group",
    "Label",
    "Layer",
    "Lettering",
    "Line",
    "Mark",
    "Marker",
    "Merged",
    "Node",
    "Poly",
    "Reading",
    "Stroke",
    "Style",
]

XY = tuple[float, float]
Meta = tuple[tuple[str, str], ...]  #: ordered ``data-*`` attributes (name, text)


@record
class Style:
    """A layer's stroke: colour (``#rrggbb``), width in mm, dash pattern in mm (empty: solid)."""

    colour: str | None = None
    width: float | None = None
    dash: tuple[float, ...] = ()


@record
class Mark:
    """A point: a small cross, ringed when ``ring`` (a result)."""

    id: str
    meta: Meta
    x: float
    y: float
    ring: bool
    width: float


@record
class Line:
    """A straight segment from ``p`` to ``q``."""

    id: str
    meta: Meta
    p: XY
    q: XY


@record
class Circle:
    id: str
    meta: Meta
    center: XY
    r: float


@record
class Arc:
    """An arc from ``start`` degrees, ``sweep`` degrees sheet-counter-clockwise (y down)."""

    id: str
    meta: Meta
    center: XY
    r: float
    start: float
    sweep: float


@record
class Ellipse:
    """An ellipse by its semi-axes ``rx``, ``ry`` and the angle (degrees, counter-clockwise on
    the sheet) of its ``rx`` axis."""

    id: str
    meta: Meta
    center: XY
    rx: float
    ry: float
    angle: float


@record
class Poly:
    """A polyline, a closed polygon, or (``fill``) a filled area without stroke."""

    id: str
    meta: Meta
    points: tuple[XY, ...]
    closed: bool = False
    fill: str | None = None


@record
class Reading:
    """A reading drawn as a dimension: its body (without id) and closed filled arrowheads
    (triangles: tip, then the two base corners) in the layer's colour."""

    id: str
    meta: Meta
    body: Line | Arc | Poly
    heads: tuple[tuple[XY, XY, XY], ...]
    colour: str


@record
class Merged:
    """Many unlabelled segments of one layer as one path (fast to rasterise)."""

    id: str
    segments: tuple[tuple[XY, XY], ...]


@record
class Label:
    """A label: lettering centred on (x, y) at cap height ``height``, with its ink box and an
    optional leader line to its element."""

    id: str
    for_id: str
    text: str
    x: float
    y: float
    height: float
    bbox: tuple[float, float, float, float]
    leader: tuple[XY, XY] | None
    leader_width: float
    colour: str


@record
class Marker:
    """A circled step number, with its thin leader to the element the step drew (if any)."""

    id: str
    step: int
    x: float
    y: float
    r: float
    width: float
    leader: tuple[XY, XY] | None = None


Node = (
    "Layer | Mark | Line | Circle | Arc | Ellipse | Poly | Reading | Merged | Label | Marker"
    " | Stroke | Box | Lettering | FilledPath | Group"
)


@record
class Layer:
    """A group of nodes: ``attrs`` are its identifying attributes in order (id, class, data-*:
    names and plain values; a backend escapes them as its format needs), ``title`` its layer name
    in a drawing editor, ``style`` its stroke for what it holds; ``kind`` says what it is
    (``"sheet"``, ``"step"``, ``"class"``, ``"labels"``, ``"annotations"``) and ``cls`` the line
    class of a ``"class"`` layer, ``step`` the step number of a step's layers."""

    kind: str
    attrs: tuple[tuple[str, str], ...]
    items: tuple[object, ...]
    style: Style = Style()
    step: int | None = None
    cls: str | None = None
    tail: str = ""  #: text written after the group (a newline between top-level layers)
    title: str = ""  #: its name as a layer of a drawing editor ("": not a layer of its own)


@record
class Doc:
    """The whole plate: page size in mm, the root's attributes (``data-*`` names and their plain
    values), title, description."""

    width: float
    height: float
    root: tuple[tuple[str, str], ...]
    title: str
    desc: str
    layers: tuple[Layer, ...]
    figure: bool = False
