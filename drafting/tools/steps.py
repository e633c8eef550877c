"""What a construction drew: elements with a line class, a label and a step; steps; readings.

A construction is a sequence of :class:`Step` records. Each step holds the elements drawn in it
and the readings (measured lengths and angles) taken in it, so that any prefix of the steps can
be rendered and a test can check any one step.

Beside what it *drew* (:class:`Element`, for the plates), a step holds what it *did*: the log of
primitive drafting operations (:class:`Op`), each with the ids of the operations whose results it
took as inputs, and the given data and views it declared. :mod:`constructions.protocol_json`
turns that log into the checkable JSON protocol; every reading names the operations it measured.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from enum import Enum
from typing import Any

from drafting.core import geometry as g
from drafting.core.geometry import Circle, Ellipse, Line, Point, Shape
from drafting.core.record import field, record, replace
from drafting.core.seal import Sealed


class LineClass(Enum):
    """The role of a drawn element, which decides its ISO 128 line type and weight."""

    GIVEN = "given"  #: given data: wide continuous
    RESULT = "result"  #: what the construction finds: wide continuous
    CONSTRUCTION = "construction"  #: thin continuous: compass arcs, set-square lines
    RECALL = "recall"  #: thin continuous: recall (reference) lines joining two views
    AUXILIARY = "auxiliary"  #: thin continuous, auxiliary surfaces and views
    HIDDEN = "hidden"  #: thin dashed
    AXIS = "axis"  #: thin chain (long dash, dot): axes and centre lines
    DIMENSION = "dimension"  #: thin continuous with arrowheads: readings
    REFERENCE = "reference"  #: ground lines and fold lines: thin continuous
    #: the folds of a development (where the cut-out model is folded): ISO 128-20 type 05, thin
    #: long-dashed double-dotted, as ISO 128-24 draws bend lines on developed blanks (05.1)
    FOLD = "fold"
    #: the outline of a glue tab beside a development's seam: thin continuous (a cut line)
    GLUE_TAB = "glue_tab"


@record
class Element:
    """One drawn thing: a shape, its class, an optional label, the step that drew it.

    ``label`` is the text as the paper writes it (``"P′"``, ``"(A)"``, ``"h_ρ"``); an element with a
    label and a :class:`~drafting.core.geometry.Point` shape is a labelled point. ``id`` is stable: the
    step number and the element's index in the step. ``fill``: a closed polyline drawn as a
    filled area of that colour (e.g. ``"#ececec"``, light-grey shading of a plane), without stroke,
    whatever its class.
    """

    shape: Shape
    cls: LineClass
    step: int
    id: str
    label: str | None = None
    fill: str | None = None


@record
class Amount:
    """How an operation got a length or an angle: from the given data (``given``: an arithmetic
    expression of given names, in model units or degrees), as a compass, divider or protractor
    opening between two drawn elements (``between``: two point ids for a length, two line ids for
    an angle), from readings taken before (``readings``: an arithmetic expression of reading
    names, e.g. a protractor's proportion ``"alpha*delta_map/delta_image"``), or — unjustified,
    and rejected by every checker — as a bare ``number``."""

    given: str | None = None
    between: tuple[str, str] | None = None
    number: float | None = None
    readings: str | None = None


@record
class Op:
    """One primitive drafting operation: what the checkable protocol lists as an element.

    ``op`` is one of ``place``, ``free``, ``line``, ``parallel``, ``perpendicular``, ``segment``,
    ``circle``, ``arc``, ``intersect``, ``lay_off``, ``lay_off_arc``, ``lay_off_angle``, ``ellipse`` (and
    ``unlogged`` for a value the drafter was handed but did not make: a checker rejects it).
    ``inputs`` are the ids of earlier operations whose results it used; ``shape`` its result;
    ``group`` the compound operation it belongs to, in words; ``given`` the datum a ``place``
    puts down; ``amount`` the radius, length or angle of a ``circle``, ``arc``, ``lay_off`` or
    ``lay_off_angle``.
    """

    id: str
    step: int
    op: str
    inputs: tuple[str, ...]
    shape: Shape
    label: str | None = None
    cls: LineClass = LineClass.CONSTRUCTION
    group: str | None = None
    given: str | None = None
    amount: Amount | None = None
    #: an ``intersect`` of two curves with two roots: both roots, and the index of the one picked
    candidates: tuple[Point, ...] = ()
    picked: int | None = None


@record
class ViewAxes:
    """A view as the protocol states it: the sheet point of the model origin, and for each model
    coordinate it shows (``"X"``, ``"Y"``, ``"Z"``) the sheet vector (mm) of one model unit."""

    name: str
    origin: tuple[float, float]
    axes: tuple[tuple[str, tuple[float, float]], ...]


@record
class Reading:
    """A measurement taken on the sheet with an instrument, in model units or degrees.

    ``measure`` says what was measured — ``distance`` between two points, ``angle`` between two
    lines, ``coordinate`` of a point along an axis line from an origin point — and ``of`` the ids
    of those elements, in that order (see :mod:`constructions.protocol_json`).
    """

    name: str
    value: float
    unit: str
    instrument: str  #: "scale" or "protractor"
    step: int
    measure: str = ""
    of: tuple[str, ...] = ()


@record
class Step:
    """One step of a construction: its number, the paper's words, what it drew and read."""

    number: int
    text: str
    elements: tuple[Element, ...] = ()
    readings: tuple[Reading, ...] = ()
    ops: tuple[str, ...] = field(default=())  #: the drafting operations, in order, for the protocol
    log: tuple[Op, ...] = ()  #: the primitive operations, for the checkable protocol
    given: tuple[tuple[str, Any], ...] = ()  #: the given data declared in this step, by name
    views: tuple[ViewAxes, ...] = ()  #: the views declared in this step
    model_per_mm: float | None = None  #: the model units per sheet mm, if declared in this step
    unit: str | None = None  #: the model unit's name ("" for none), if declared in this step
    #: how each given datum of this step follows from the parameters (:mod:`drafting.tools.provenance`)
    provenance: tuple[tuple[str, Any], ...] = ()
    tables: tuple[tuple[str, Any], ...] = ()  #: the tables (rows) the provenance refers to

    def labelled(self) -> dict[str, Element]:
        return {e.label: e for e in self.elements if e.label}


class OpLog(metaclass=Sealed):
    """The log a :class:`~drafting.tools.instruments.Drafter` keeps of its primitive operations, with
    the registry that finds the id of a value it made: a point by its position, a line by its two
    points, a circle by its centre and radius, an ellipse by its semi-diameters. It also holds the
    given data, views and scale declared, and the open groups (compound operations)."""

    def __init__(self) -> None:
        self.number = 1  #: the open step
        self.ops: list[Op] = []  #: the open step's operations
        self.groups: list[str] = []
        self.given: dict[str, Any] = {}
        self.views: dict[str, ViewAxes] = {}
        self.model_per_mm: float | None = None
        self._given_step: list[tuple[str, Any]] = []
        self._source_step: list[tuple[str, Any]] = []
        self._tables_step: list[tuple[str, Any]] = []
        self.tables: dict[str, Any] = {}
        self._views_step: list[ViewAxes] = []
        self._scale_step: tuple[float, str] | None = None
        self._at: dict[str, int] = {}  # id -> index in self.ops, for the open step
        self._k = 0
        self._pid: dict[tuple[float, float], str] = {}
        self._pt: dict[str, Point] = {}
        self._grid: dict[tuple[int, int], list[str]] = {}
        self._lid: dict[tuple[float, float, float, float], str] = {}
        self._ln: dict[str, Line] = {}
        self._cid: dict[tuple[float, float, float], str] = {}
        self._eid: dict[tuple[float, ...], str] = {}
        self.radius: dict[str, tuple[Amount, tuple[str, ...]]] = {}  #: a circle's amount, for its arcs

    def record(
        self,
        op: str,
        shape: Shape,
        inputs: tuple[str, ...],
        label: str | None,
        cls: LineClass,
        *,
        given: str | None = None,
        amount: Amount | None = None,
        candidates: tuple[Point, ...] = (),
        picked: int | None = None,
    ) -> str:
        """Append an operation to the open step; returns its id (``e<step>.<k>``)."""
        self._k += 1
        eid = f"e{self.number}.{self._k}"
        group = (" › ".join(self.groups) or None) if self.groups else None
        self._at[eid] = len(self.ops)
        self.ops.append(
            Op(eid, self.number, op, inputs, shape, label, cls, group, given, amount, candidates, picked)
        )
        if isinstance(shape, Point):
            self._pid[(shape.x, shape.y)] = eid
            self._pt[eid] = shape
            self._grid.setdefault(_cell(shape.x, shape.y), []).append(eid)
        elif isinstance(shape, Line):
            self._lid[line_key(shape)] = eid
            self._ln[eid] = shape
        elif isinstance(shape, Circle):
            self._cid[(shape.center.x, shape.center.y, shape.radius)] = eid
        elif isinstance(shape, Ellipse):
            self._eid[(shape.center.x, shape.center.y, *shape.u, *shape.v)] = eid
        return eid

    def line(self, line: Line) -> str | None:
        """The id of a line logged with exactly these two points, if any."""
        return self._lid.get(line_key(line))

    def id_of(self, x: Shape, *, oriented: bool = False) -> str:
        """The id of the logged operation whose result is ``x``: by value, else (a line through two
        logged points) logged now as the ruler's line, else a logged element it coincides with
        (a line ``oriented`` the same way); else it is logged as ``unlogged``, which every
        checker rejects."""
        if isinstance(x, Point):
            eid = self._pid.get((x.x, x.y)) or self._near_point(x)
        elif isinstance(x, Line):
            eid = self._lid.get(line_key(x))
            if eid is None and not oriented:
                eid = self._lid.get((x.q.x, x.q.y, x.p.x, x.p.y))
            if eid is None:
                a, b = self._pid.get((x.p.x, x.p.y)), self._pid.get((x.q.x, x.q.y))
                if a and b:
                    return self.record("line", x, (a, b), None, LineClass.CONSTRUCTION)
                eid = self._near_line(x, oriented)
        elif isinstance(x, Circle):
            eid = self._cid.get((x.center.x, x.center.y, x.radius))
        elif isinstance(x, Ellipse):
            eid = self._eid.get((x.center.x, x.center.y, *x.u, *x.v))
        else:
            eid = None
        return eid or self.record("unlogged", x, (), None, LineClass.CONSTRUCTION)

    def _near_point(self, p: Point) -> str | None:
        tol = 1e-9 * g._scale(p)
        i, j = _cell(p.x, p.y)
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                for eid in self._grid.get((i + di, j + dj), ()):
                    q = self._pt[eid]
                    if abs(q.x - p.x) <= tol and abs(q.y - p.y) <= tol:
                        return eid
        return None

    def _near_line(self, line: Line, oriented: bool) -> str | None:
        tol = 1e-9 * g._scale(line.p, line.q)
        ux, uy = line.direction
        for eid, other in reversed(self._ln.items()):
            vx, vy = other.direction
            if abs(ux * vy - uy * vx) > 1e-12 or (oriented and ux * vx + uy * vy < 0):
                continue
            if abs(other.side(line.p)) <= tol and abs(other.side(line.q)) <= tol:
                return eid
        return None

    def relabel(self, eid: str, label: str | None, cls: LineClass | None) -> None:
        """Name an element made earlier in the open step, if it has no name yet."""
        i = self._at.get(eid)
        if i is not None and label and self.ops[i].label is None:
            self.ops[i] = replace(self.ops[i], label=label, cls=cls or self.ops[i].cls)

    # -- declarations --------------------------------------------------------------------------

    def next_id(self) -> str:
        """The id the next recorded operation gets."""
        return f"e{self.number}.{self._k + 1}"

    def datum(self, name: str, value: Any, source: Any = None) -> None:
        """Declare a given datum and its provenance (``None``: the parameter of its own name)."""
        if name not in self.given:
            v = tuple(float(t) for t in value) if isinstance(value, (tuple, list)) else float(value)
            self.given[name] = v
            self._given_step.append((name, v))
            self._source_step.append((name, {"value": name} if source is None else source))

    def table(self, name: str, rows: Any) -> None:
        """Declare a table the provenance of a datum refers to: its rows (argument, value)."""
        if name not in self.tables:
            self.tables[name] = rows
            self._tables_step.append((name, rows))

    def declare_view(
        self, name: str, origin: tuple[float, float], axes: Mapping[str, tuple[float, float]]
    ) -> None:
        if name not in self.views:
            self.views[name] = ViewAxes(name, origin, tuple(axes.items()))
            self._views_step.append(self.views[name])

    def declare_scale(self, model_per_mm: float, unit: str) -> None:
        if self.model_per_mm is None:
            self.model_per_mm = model_per_mm
            self._scale_step = (model_per_mm, unit)

    def datum_at(self, p: Point) -> str | None:
        """The declared given point whose projection in p's view is p."""
        view = self.views.get(p.view)
        if view is None:
            return None
        tol = 1e-9 * g._scale(p)
        for name, v in self.given.items():
            if isinstance(v, tuple) and len(v) == 3:
                x, y = view.origin
                for coord, (ax, ay) in view.axes:
                    k = "XYZ".index(coord)
                    x, y = x + v[k] * ax, y + v[k] * ay
                if abs(x - p.x) <= tol and abs(y - p.y) <= tol:
                    return name
        return None

    def close(self) -> dict[str, Any]:
        """The open step's part of a :class:`Step` (``log``, ``given``, ``views``, the scale); the
        next step opens."""
        scale = self._scale_step
        out = {
            "log": tuple(self.ops),
            "given": tuple(self._given_step),
            "views": tuple(self._views_step),
            "model_per_mm": scale[0] if scale else None,
            "unit": scale[1] if scale else None,
            "provenance": tuple(self._source_step),
            "tables": tuple(self._tables_step),
        }
        self.number += 1
        self.ops, self._given_step, self._views_step, self._scale_step = [], [], [], None
        self._source_step, self._tables_step = [], []
        self._at, self._k = {}, 0
        return out


def line_key(line: Line) -> tuple[float, float, float, float]:
    """A line's two defining points, as a key (views aside: they share the paper)."""
    return (line.p.x, line.p.y, line.q.x, line.q.y)


def _cell(x: float, y: float) -> tuple[int, int]:
    return (math.floor(x * 1e6), math.floor(y * 1e6))


def elements(steps: Iterable[Step]) -> list[Element]:
    """All elements of a sequence of steps, in drawing order."""
    return [e for s in steps for e in s.elements]


def readings(steps: Iterable[Step]) -> dict[str, Reading]:
    """All readings of a sequence of steps by name (a later reading of a name wins)."""
    return {r.name: r for s in steps for r in s.readings}


def protocol(steps: Sequence[Step]) -> str:
    """The construction protocol: a numbered text of what each step drew and read (like
    GeoGebra's): the step's words, its drafting operations, the labelled elements it drew with
    their kind and line class, and the readings taken with the scale and the protractor."""
    lines: list[str] = []
    for s in steps:
        lines.append(f"{s.number}. {s.text}")
        for k, op in enumerate(s.ops, 1):
            lines.append(f"   {s.number}.{k} {op}")
        drawn: dict[str, list[str]] = {}
        for e in s.elements:
            if e.label:
                kind = type(e.shape).__name__.lower()
                drawn.setdefault(f"{kind} ({e.cls.value})", []).append(e.label)
        for what, labels in drawn.items():
            lines.append(f"   drawn: {what}: {', '.join(labels)}")
        counts: dict[str, int] = {}
        for e in s.elements:
            counts[e.cls.value] = counts.get(e.cls.value, 0) + 1
        lines.append("   elements: " + ", ".join(f"{n} {c}" for c, n in counts.items()))
        for r in s.readings:
            unit = "°" if r.unit == "deg" else (f" {r.unit}" if r.unit else "")
            lines.append(f"   read: {r.name} = {r.value:.4f}{unit} (with the {r.instrument})")
    return "\n".join(lines)
