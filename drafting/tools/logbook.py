"""The logbook a :class:`~drafting.tools.instruments.Drafter` keeps, and the amounts it accounts for.

``Logbook.step(number, text)`` closes a step: the elements drawn (an
:class:`~drafting.tools.steps.Element` with its line class and label) and the readings made (a
:class:`~drafting.tools.steps.Reading`) since the previous step become one :class:`~drafting.tools.steps.Step`.
Beside the drawing, every operation is logged as a primitive :class:`~drafting.tools.steps.Op` with the
ids of the operations whose results it took as inputs (an :class:`~drafting.tools.steps.OpLog`).

**Amounts.** Lengths and angles are either given data (:class:`GivenValue`: a number with the
expression of given names it stands for) or openings between drawn points (:class:`Span`, or a
pair of points); a bare number is logged as such and rejected by the checker.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from contextlib import AbstractContextManager, nullcontext
from typing import Any

from drafting.core import geometry as g
from drafting.core.geometry import Line, Point, Shape
from drafting.core.record import record
from drafting.core.seal import Sealed
from drafting.tools import provenance
from drafting.tools.steps import Amount, Element, LineClass, OpLog, Reading, Step

C = LineClass


@record
class GivenValue:
    """A length (sheet mm) or an angle (degrees) taken from the given data: ``value`` as laid off,
    ``expr`` the arithmetic expression of given names it stands for, in model units or degrees
    (``"0.75*Z0"``, ``"abs(x)"``, ``"-nu"``)."""

    value: float
    expr: str

    def __neg__(self) -> GivenValue:
        return GivenValue(-self.value, f"-({self.expr})" if not self.expr.isidentifier() else f"-{self.expr}")


@record
class FromReadings:
    """A length (sheet mm) or an angle (degrees) computed from readings taken before it: ``value``
    as laid off, ``expr`` the arithmetic expression of the readings' names it stands for (model
    units or degrees): the protractor's proportion of two angles read, laid off again."""

    value: float
    expr: str

    def __neg__(self) -> FromReadings:
        return FromReadings(-self.value, f"-({self.expr})")


@record
class Span:
    """A compass or divider opening between two drawn points; ``mm`` its length as set (their
    distance, computed where the opening was taken)."""

    a: Point
    b: Point
    mm: float


#: a length: a bare number (unjustified), given data, or an opening between two drawn points
Length = float | GivenValue | FromReadings | Span | tuple[Point, Point]
#: an angle: a bare number (unjustified), given data, or the angle between two drawn lines
Angle = float | GivenValue | FromReadings | tuple[Line, Line]


def mm_of(x: Length) -> float:
    """The number of sheet mm a length stands for."""
    if isinstance(x, (GivenValue, FromReadings)):
        return x.value
    if isinstance(x, Span):
        return x.mm
    if isinstance(x, tuple):
        return g.distance(*x)
    return float(x)


def deg_of(x: Angle) -> float:
    """The number of degrees an angle stands for (between two lines: from the first's direction
    to the second's, counter-clockwise as seen, in (−180°, 180°])."""
    if isinstance(x, (GivenValue, FromReadings)):
        return x.value
    if isinstance(x, tuple):
        return sweep(g.heading(x[0].p, x[0].q), g.heading(x[1].p, x[1].q))
    return float(x)


def sweep(h1: float, h2: float) -> float:
    """The turn (degrees) from heading ``h1`` to heading ``h2``, counter-clockwise positive, in
    (−180°, 180°]."""
    turn = (h2 - h1 + 180.0) % 360.0 - 180.0
    return 180.0 if turn == -180.0 else turn


class Logbook(metaclass=Sealed):
    """The record of a drafting: what was drawn and read, step by step, and the protocol log of
    what was done. The base of :class:`~drafting.tools.instruments.Drafter`, which does the drawing.

    ``log=False``: the readings only (for Monte Carlo re-drawings).
    """

    def __init__(self, log: bool = True) -> None:
        self._logging = log
        self._number = 1
        self._elements: list[Element] = []
        self._readings: list[Reading] = []
        self._ops: list[str] = []
        self._steps: list[Step] = []
        self._book = OpLog()  # the protocol log and its registry of ids
        self._refs: dict[str, Line] = {}
        self.attached: set[object] = set()  #: frames whose reference lines are logged

    @property
    def steps(self) -> tuple[Step, ...]:
        return tuple(self._steps)

    @property
    def logging(self) -> bool:
        """Whether the drawing and the protocol are recorded (off for Monte Carlo re-drawings)."""
        return self._logging

    @property
    def given(self) -> dict[str, Any]:
        """The given data declared so far, by name."""
        return dict(self._book.given)

    @property
    def model_per_mm(self) -> float | None:
        """The drawing's scale as declared (:meth:`declare_scale`)."""
        return self._book.model_per_mm

    def draw(self, shape: Shape, cls: LineClass = C.CONSTRUCTION, label: str | None = None) -> Shape:
        """Record a drawn shape in the current step (the drawing only: the log is not touched)."""
        if self._logging:
            eid = f"s{self._number}-e{len(self._elements) + 1}"
            self._elements.append(Element(shape, cls, self._number, eid, label))
        return shape

    def note(self, op: str) -> None:
        """Add a line to the construction protocol of the current step."""
        self._ops.append(op)

    def step(self, number: int, text: str) -> Step:
        """Close step ``number``: everything drawn and read since the last step belongs to it."""
        if number != self._number:
            raise ValueError(f"step {number} closed while step {self._number} is open")
        if self._logging:
            s = Step(
                number,
                text,
                tuple(self._elements),
                tuple(self._readings),
                tuple(self._ops),
                **self._book.close(),
            )
            self._elements = []
        else:  # the readings only
            s = Step(number, text, readings=tuple(self._readings))
            self._book.number += 1
        self._steps.append(s)
        self._number += 1
        self._readings, self._ops = [], []
        return s

    def group(self, text: str) -> AbstractContextManager[None]:
        """Log the operations made inside as parts of the compound operation ``text``."""
        return _Group(self._book.groups, text) if self._logging else _NO_GROUP

    # -- declarations: given data, views, scale ------------------------------------------------

    def datum(self, name: str, value: Any, source: Any = None) -> Any:
        """Declare a given datum: a point of space as (X, Y, Z), a length in model units, an angle
        in degrees, and where it comes from (``source``, see :mod:`drafting.tools.provenance`; ``None``:
        the parameter of the datum's own name). Returns ``value``."""
        if self._logging:
            if source is not None:
                provenance.check(source)
            self._book.datum(name, value, source)
        return value

    def table(self, name: str, rows: Any) -> None:
        """Declare a table of given data (its rows ``[[argument, value], …]``) that a datum's
        provenance interpolates (:func:`drafting.tools.provenance.table`)."""
        if self._logging:
            self._book.table(name, rows)

    def given_point(self, p: Point, given: str) -> Point:
        """The given point ``given`` at ``p`` as a reference of the T-square (a frame point:
        logged, exact, not drawn)."""
        self._log("place", p, (), given=given)
        return p

    def zero_ray(self, at: Point, q: Point, along: Line) -> Line:
        """The protractor's zero ray from ``at`` to ``q``, set parallel to ``along`` (logged,
        not drawn)."""
        ray = Line(at, q)
        self._log("parallel", ray, (along, at))
        return ray

    def declare_view(
        self, name: str, origin: tuple[float, float], axes: Mapping[str, tuple[float, float]]
    ) -> None:
        """Declare a view: the sheet point of the model origin, and the sheet vector (mm) of one
        model unit along each coordinate the view shows."""
        if self._logging:
            self._book.declare_view(name, origin, axes)

    def declare_scale(self, model_per_mm: float, unit: str = "") -> None:
        """Declare the drawing's scale: model units (named ``unit``) per sheet mm; the scale's
        readings are in these units."""
        self._book.declare_scale(model_per_mm, unit)

    def set_reference(self, view: str, line: Line) -> None:
        """Name the line of ``view`` that the T-square runs along (its ground or fold line)."""
        self._refs.setdefault(view, line)

    def reference(self, view: str) -> Line | None:
        """The line the T-square runs along in ``view`` (:meth:`set_reference`), if any."""
        return self._refs.get(view)

    # -- recording operations ------------------------------------------------------------------

    def _log(
        self,
        op: str,
        shape: Shape,
        inputs: Sequence[Shape | str],
        label: str | None = None,
        cls: LineClass = C.CONSTRUCTION,
        *,
        given: str | None = None,
        amount: Length | Angle | None = None,
    ) -> str:
        """Log a primitive operation whose result ``shape`` was found from ``inputs`` (shapes,
        looked up by value, or ids) and, for a circle, an arc or a lay-off, ``amount``. For
        compound operations of the kernel, which compute a result the way an instrument does and
        state here how; the checker re-verifies the claim."""
        if not self._logging:
            return ""
        ids = tuple(x if isinstance(x, str) else self.id_of(x) for x in inputs)
        how, extra = self._amount(amount) if amount is not None else (None, ())
        return self._book.record(op, shape, (*ids, *extra), label, cls, given=given, amount=how)

    def id_of(self, x: Shape, *, oriented: bool = False) -> str:
        """The id of the logged operation whose result is ``x`` (:meth:`OpLog.id_of`)."""
        return self._book.id_of(x, oriented=oriented)

    def _amount(self, x: Length | Angle) -> tuple[Amount, tuple[str, ...]]:
        """The log's account of a length or an angle, and the ids it adds to the inputs."""
        if isinstance(x, GivenValue):
            return Amount(given=x.expr), ()
        if isinstance(x, FromReadings):
            return Amount(readings=x.expr), ()
        if isinstance(x, Span):
            x = (x.a, x.b)
        if isinstance(x, tuple):
            oriented = isinstance(x[0], Line)  # an angle between two lines: their directions count
            ids = (self.id_of(x[0], oriented=oriented), self.id_of(x[1], oriented=oriented))
            return Amount(between=ids), ids
        return Amount(number=float(x)), ()


class _Group(AbstractContextManager[None]):
    __slots__ = ("stack", "text")

    def __init__(self, stack: list[str], text: str) -> None:
        self.stack, self.text = stack, text

    def __enter__(self) -> None:
        self.stack.append(self.text)

    def __exit__(self, *exc: object) -> None:
        self.stack.pop()


_NO_GROUP: AbstractContextManager[None] = nullcontext()
