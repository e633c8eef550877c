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

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from enum import Enum
from typing import Any

from drafting.geometry import Shape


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


@dataclass(frozen=True, slots=True)
class Element:
    """One drawn thing: a shape, its class, an optional label, the step that drew it.

    ``label`` is the text as the paper writes it (``"P′"``, ``"(A)"``, ``"h_ρ"``); an element with a
    label and a :class:`~drafting.geometry.Point` shape is a labelled point. ``id`` is stable: the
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


@dataclass(frozen=True, slots=True)
class Amount:
    """How an operation got a length or an angle: from the given data (``given``: an arithmetic
    expression of given names, in model units or degrees), as a compass, divider or protractor
    opening between two drawn elements (``between``: two point ids for a length, two line ids for
    an angle), or — unjustified, and rejected by every checker — as a bare ``number``."""

    given: str | None = None
    between: tuple[str, str] | None = None
    number: float | None = None


@dataclass(frozen=True, slots=True)
class Op:
    """One primitive drafting operation: what the checkable protocol lists as an element.

    ``op`` is one of ``place``, ``free``, ``line``, ``parallel``, ``perpendicular``, ``segment``,
    ``circle``, ``arc``, ``intersect``, ``lay_off``, ``lay_off_angle``, ``ellipse`` (and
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


@dataclass(frozen=True, slots=True)
class ViewAxes:
    """A view as the protocol states it: the sheet point of the model origin, and for each model
    coordinate it shows (``"X"``, ``"Y"``, ``"Z"``) the sheet vector (mm) of one model unit."""

    name: str
    origin: tuple[float, float]
    axes: tuple[tuple[str, tuple[float, float]], ...]


@dataclass(frozen=True, slots=True)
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


@dataclass(frozen=True, slots=True)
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

    def labelled(self) -> dict[str, Element]:
        return {e.label: e for e in self.elements if e.label}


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
