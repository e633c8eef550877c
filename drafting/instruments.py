"""The draughtsman and his instruments: ruler, set square, compass, divider, protractor, scale.

A :class:`Drafter` carries out drafting operations on sheet elements and records what each one
drew (an :class:`~drafting.steps.Element` with its line class and label) and read (a
:class:`~drafting.steps.Reading`). ``Drafter.step(number, text)`` closes a step: the elements and
readings recorded since the previous step become one :class:`~drafting.steps.Step`.

**The log.** Beside the drawing, every operation is logged as a primitive
:class:`~drafting.steps.Op` with the ids of the operations whose results it took as inputs, so
that a program outside the project can re-check each element from the elements it was made from
(:mod:`constructions.protocol_json`). Lengths and angles are either given data
(:class:`GivenValue`: a number with the expression of given names it stands for) or openings
between drawn points (:class:`Span`, or a pair of points); a bare number is logged as such and
rejected by the checker. Readings are made only by the scale and the protractor, from drawn
elements: there is no way to record a number that was not measured. Compound operations
(:mod:`drafting.monge`, :mod:`drafting.surfaces`) log their primitives under a :meth:`group`.

**The pencil** (:class:`Pencil`) puts seeded Gaussian noise on every hand movement:

- a point marked (placed, chosen freely, pricked off after a lay-off, taken at an intersection)
  lands σ mm off in x and in y;
- a ruler laid through two points misses each by σ mm across the edge; a set-square line
  (parallel, perpendicular, recall line) is σ_angle off in direction;
- every compass opening and divider transfer is σ mm off in length;
- an angle laid off with the protractor is σ_angle off, a reading σ mm (scale) or σ_angle
  (protractor) off.

``σ = σ_angle = 0`` is exact: the drawing is then the same, bit for bit, as with no pencil.
:data:`CAREFUL_SIGMA_MM` is the careful draughtsman's σ; σ_angle follows from it by
:func:`angle_sigma` (the same 0.1 mm on a protractor of :data:`PROTRACTOR_RADIUS_MM`).

Given data may be placed by coordinates (:meth:`Drafter.place`); everything else is found with
the instruments. Nothing here knows of 3D space: :mod:`drafting.monge` builds on these operations.
"""

from __future__ import annotations

import math
import random
from collections.abc import Mapping, Sequence
from contextlib import AbstractContextManager, nullcontext
from dataclasses import dataclass
from typing import Any

from drafting import geometry as g
from drafting.errors import GeometryError
from drafting.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Segment, Shape
from drafting.steps import Amount, Element, LineClass, OpLog, Reading, Step

C = LineClass

#: The careful draughtsman's σ (mm): a point, a compass needle, a divider point or the scale's
#: edge set within 0.1 mm — about half the width of an ISO 128 thin line (0.25 mm), and what
#: the eye resolves at reading distance (one minute of arc at 350 mm is 0.10 mm).
CAREFUL_SIGMA_MM = 0.1
#: The radius (mm) on which angles are set and read: a protractor's scale, or a set square's
#: edge aligned along its length.
PROTRACTOR_RADIUS_MM = 50.0


def angle_sigma(sigma_mm: float) -> float:
    """σ_angle (degrees) for a pencil of σ mm: the same σ on the arc of the protractor."""
    return math.degrees(sigma_mm / PROTRACTOR_RADIUS_MM)


@dataclass(frozen=True, slots=True)
class Pencil:
    """Seeded drawing noise: σ in sheet mm for points and lengths, in degrees for angles.

    ``steps``: noise only while these steps are drawn (``None``: in all), so that a step's share
    of a result's spread can be found. ``free_mm``: every freely chosen point (:meth:`Drafter.free`)
    moved by up to this much (along its line, if it is taken on one), the rest exact unless σ > 0:
    the readings must not change. ``log``: keep the drawing and the protocol log (off for Monte
    Carlo re-drawings, which need only the readings).
    """

    sigma_mm: float = 0.0
    sigma_deg: float = 0.0
    seed: int = 0
    steps: frozenset[int] | None = None
    free_mm: float = 0.0
    log: bool = True

    @property
    def exact(self) -> bool:
        return self.sigma_mm == 0 and self.sigma_deg == 0 and self.free_mm == 0

    @classmethod
    def careful(cls, seed: int = 0, sigma_mm: float = CAREFUL_SIGMA_MM, **kw: Any) -> Pencil:
        """A careful draughtsman's pencil (:data:`CAREFUL_SIGMA_MM`, σ_angle by :func:`angle_sigma`)."""
        return cls(sigma_mm, angle_sigma(sigma_mm), seed, **kw)


EXACT = Pencil()

_RAD = math.pi / 180.0

#: How far (mm) a drawn line runs past the points that define it.
OVERRUN = 4.0


@dataclass(frozen=True, slots=True)
class GivenValue:
    """A length (sheet mm) or an angle (degrees) taken from the given data: ``value`` as laid off,
    ``expr`` the arithmetic expression of given names it stands for, in model units or degrees
    (``"0.75*Z0"``, ``"abs(x)"``, ``"-nu"``)."""

    value: float
    expr: str

    def __neg__(self) -> GivenValue:
        return GivenValue(-self.value, f"-({self.expr})" if not self.expr.isidentifier() else f"-{self.expr}")


@dataclass(frozen=True, slots=True)
class Span:
    """A compass or divider opening between two drawn points; ``mm`` its length as set (their
    distance, computed where the opening was taken)."""

    a: Point
    b: Point
    mm: float


#: a length: a bare number (unjustified), given data, or an opening between two drawn points
Length = float | GivenValue | Span | tuple[Point, Point]
#: an angle: a bare number (unjustified), given data, or the angle between two drawn lines
Angle = float | GivenValue | tuple[Line, Line]


def mm_of(x: Length) -> float:
    """The number of sheet mm a length stands for."""
    if isinstance(x, GivenValue):
        return x.value
    if isinstance(x, Span):
        return x.mm
    if isinstance(x, tuple):
        return g.distance(*x)
    return float(x)


def deg_of(x: Angle) -> float:
    """The number of degrees an angle stands for (between two lines: from the first's direction
    to the second's, counter-clockwise as seen, in (−180°, 180°])."""
    if isinstance(x, GivenValue):
        return x.value
    if isinstance(x, tuple):
        return _sweep(g.heading(x[0].p, x[0].q), g.heading(x[1].p, x[1].q))
    return float(x)


def _sweep(h1: float, h2: float) -> float:
    sweep = (h2 - h1 + 180.0) % 360.0 - 180.0
    return 180.0 if sweep == -180.0 else sweep


class Drafter:
    """Carries out drafting operations and keeps the log of steps.

    Every operation returns the geometric value it found; what it *drew* is recorded with a line
    class, an optional label and the current step number, and what it *did* in the log.
    """

    def __init__(self, pencil: Pencil = EXACT) -> None:
        self.pencil = pencil
        self._rng = random.Random(pencil.seed)
        self._noise = pencil.sigma_mm != 0 or pencil.sigma_deg != 0
        self._noisy = self._noise and (pencil.steps is None or 1 in pencil.steps)
        self._logging = pencil.log
        self._number = 1
        self._elements: list[Element] = []
        self._readings: list[Reading] = []
        self._ops: list[str] = []
        self._steps: list[Step] = []
        # drawn extent of each ruled line: line -> (t_min, t_max, class, view)
        self._extent: dict[tuple[float, float, float, float, str], tuple[float, float, LineClass]] = {}
        self._undrawn: dict[tuple[float, float, float, float, str], tuple[LineClass, str | None]] = {}
        self._noisy_lines: dict[tuple[float, ...], Line] = {}
        self._pool: list[float] = []
        self._book = OpLog()  # the protocol log and its registry of ids
        self._refs: dict[str, Line] = {}
        self.attached: set[object] = set()  #: frames whose reference lines are logged

    # ------------------------------------------------------------------------------------------
    # the log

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
        steps = self.pencil.steps
        self._noisy = self._noise and (steps is None or self._number in steps)
        return s

    def group(self, text: str) -> AbstractContextManager[None]:
        """Log the operations made inside as parts of the compound operation ``text``."""
        return _Group(self._book.groups, text) if self._logging else _NO_GROUP

    # -- declarations: given data, views, scale ------------------------------------------------

    def datum(self, name: str, value: Any) -> Any:
        """Declare a given datum: a point of space as (X, Y, Z), a length in model units, an angle
        in degrees. Returns ``value``."""
        if self._logging:
            self._book.datum(name, value)
        return value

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

    def log(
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
        if isinstance(x, Span):
            x = (x.a, x.b)
        if isinstance(x, tuple):
            oriented = isinstance(x[0], Line)  # an angle between two lines: their directions count
            ids = (self.id_of(x[0], oriented=oriented), self.id_of(x[1], oriented=oriented))
            return Amount(between=ids), ids
        return Amount(number=float(x)), ()

    # ------------------------------------------------------------------------------------------
    # the pencil

    def _refill(self) -> list[float]:
        """32 more standard normal deviates (Box–Muller on the seeded generator)."""
        rnd, log, sqrt, cos, sin, tau = self._rng.random, math.log, math.sqrt, math.cos, math.sin, math.tau
        pool = self._pool
        for _ in range(16):
            a, r = tau * rnd(), sqrt(-2.0 * log(1.0 - rnd()))
            pool.append(r * cos(a))
            pool.append(r * sin(a))
        return pool

    def _normal(self) -> float:
        """A standard normal deviate."""
        return (self._pool or self._refill()).pop()

    def _jitter(self, p: Point) -> Point:
        s = self.pencil.sigma_mm
        if not self._noisy or s == 0:
            return p
        pool = self._pool if len(self._pool) > 1 else self._refill()
        return Point(p.x + s * pool.pop(), p.y + s * pool.pop(), p.view)

    def _jitter_angle(self, deg: float) -> float:
        if not self._noisy or self.pencil.sigma_deg == 0:
            return deg
        return deg + self.pencil.sigma_deg * self._normal()

    def _jitter_length(self, mm: float) -> float:
        if not self._noisy or self.pencil.sigma_mm == 0:
            return mm
        return mm + self.pencil.sigma_mm * self._normal()

    def _ruler_line(self, p: Point, q: Point) -> Line:
        """The ruler's edge through p and q: each point missed by σ across the edge."""
        s = self.pencil.sigma_mm
        if not self._noisy or s == 0:
            return Line(p, q)
        key = (p.x, p.y, q.x, q.y)
        noisy = self._noisy_lines.get(key)
        if noisy is not None:
            return noisy
        back = self._noisy_lines.get((q.x, q.y, p.x, p.y))
        if back is not None:  # the same line, drawn once: used in the other direction
            noisy = Line(back.q, back.p)
        else:
            g.same_view(p, q)
            dx, dy = q.x - p.x, q.y - p.y
            n = math.hypot(dx, dy)
            if n == 0:
                raise GeometryError(f"a line needs two distinct points, got {p} twice")
            nx, ny = dy / n, -dx / n
            e1, e2 = s * self._normal(), s * self._normal()
            view = p.view
            noisy = Line(Point(p.x + nx * e1, p.y + ny * e1, view), Point(q.x + nx * e2, q.y + ny * e2, view))
        self._noisy_lines[key] = noisy
        return noisy

    def _set_square(self, through: Point, dx: float, dy: float) -> Line:
        """The set square's line through ``through`` along (dx, dy), σ_angle off in direction (a
        rotation to first order: σ_angle ≪ 1 rad)."""
        sd = self.pencil.sigma_deg
        if self._noisy and sd:
            a = _RAD * sd * self._normal()
            dx, dy = dx - a * dy, dy + a * dx
        return Line(through, Point(through.x + dx, through.y + dy, through.view))

    # ------------------------------------------------------------------------------------------
    # given data and free points

    def place(
        self,
        x: float,
        y: float,
        view: str,
        label: str | None = None,
        cls: LineClass = C.GIVEN,
        *,
        given: str | None = None,
        draw: bool = True,
    ) -> Point:
        """Place a *given* point by its sheet coordinates (mm): the only way to place by number.
        ``given`` names the datum (:meth:`datum`) the point is the projection of (by default the
        declared datum whose projection in ``view`` it is, if any)."""
        p = self._jitter(Point(x, y, view))
        if draw:
            self.draw(p, cls, label)
        if self._logging:
            self._book.record(
                "place", p, (), label, cls, given=given or self._book.datum_at(Point(x, y, view))
            )
        return p

    def free(
        self,
        p: Point,
        on: Line | None = None,
        *,
        label: str | None = None,
        cls: LineClass = C.CONSTRUCTION,
        draw: bool = False,
    ) -> Point:
        """A point chosen freely — anywhere, or anywhere ``on`` a line (the corner of a helper
        triangle, the end of a ground line): the readings must not depend on where."""
        f = self.pencil.free_mm
        if f:
            u = self._rng.uniform(-f, f)
            p = on.at(on.param(p) + u) if on is not None else p.moved(u, self._rng.uniform(-f, f))
        p = self._jitter(p)
        if draw:
            self.draw(p, cls, label)
        if self._logging:
            self._book.record("free", p, (self.id_of(on),) if on is not None else (), label, cls)
        return p

    def mark(self, p: Point, label: str | None = None, cls: LineClass = C.RESULT) -> Point:
        """Mark (and label) a point already found; draws nothing else."""
        self.draw(p, cls, label)
        if self._logging and label:
            self._book.relabel(self.id_of(p), label, cls)
        return p

    # ------------------------------------------------------------------------------------------
    # ruler and set square

    def _rule(self, line: Line, t0: float, t1: float, cls: LineClass, label: str | None) -> Line:
        if not self._logging:
            return line
        lo, hi = min(t0, t1) - OVERRUN, max(t0, t1) + OVERRUN
        self.draw(Segment(line.at(lo), line.at(hi)), cls, label)
        self._extent[line.key] = (lo, hi, cls)
        return line

    def _made(
        self,
        p: Point,
        q: Point,
        parallel_to: Line | None,
        perpendicular_to: Line | None,
    ) -> Line:
        if parallel_to is None and perpendicular_to is None:
            return self._ruler_line(p, q)
        if not self._noisy:
            return Line(p, q)
        return self._set_square(p, q.x - p.x, q.y - p.y)

    def _log_line(
        self,
        line: Line,
        p: Point,
        q: Point,
        parallel_to: Line | None,
        perpendicular_to: Line | None,
        cls: LineClass,
        label: str | None,
    ) -> None:
        eid = self._book.line(line)
        if eid is not None:  # drawn before: the same line
            self._book.relabel(eid, label, cls)
            return
        if parallel_to is not None:
            self._book.record("parallel", line, (self.id_of(parallel_to), self.id_of(p)), label, cls)
        elif perpendicular_to is not None:
            self._book.record(
                "perpendicular", line, (self.id_of(perpendicular_to), self.id_of(p)), label, cls
            )
        else:
            self._book.record("line", line, (self.id_of(p), self.id_of(q)), label, cls)

    def ruler(
        self,
        p: Point,
        q: Point,
        cls: LineClass = C.CONSTRUCTION,
        label: str | None = None,
        *,
        parallel_to: Line | None = None,
        perpendicular_to: Line | None = None,
    ) -> Line:
        """The line through two points, drawn from p to q (and a little beyond). With
        ``parallel_to`` or ``perpendicular_to`` it is a set-square line through p, and q only
        shows its direction and how far to draw it."""
        line = self._made(p, q, parallel_to, perpendicular_to)
        if self._logging:
            self._log_line(line, p, q, parallel_to, perpendicular_to, cls, label)
        return self._rule(line, 0.0, line.param(q), cls, label) if self._logging else line

    def line_through(
        self,
        p: Point,
        q: Point,
        cls: LineClass = C.CONSTRUCTION,
        label: str | None = None,
        *,
        parallel_to: Line | None = None,
        perpendicular_to: Line | None = None,
        draw: bool = True,
    ) -> Line:
        """Like :meth:`ruler`, but draws nothing yet: the line is drawn as far as it is used
        (``draw=False``: never — a line the instrument is only set along)."""
        line = self._made(p, q, parallel_to, perpendicular_to)
        if not self._logging:
            return line
        self._log_line(line, p, q, parallel_to, perpendicular_to, cls, label)
        if draw:
            self._lazy(line, cls, label)
        return line

    def _lazy(self, line: Line, cls: LineClass, label: str | None) -> None:
        key = line.key
        if key in self._extent:
            if label is not None:  # already drawn unlabelled (e.g. a recall line): draw it as this one
                lo, hi, _ = self._extent[key]
                self._rule(line, lo + OVERRUN, hi - OVERRUN, cls, label)
        elif label is not None or key not in self._undrawn:
            self._undrawn[key] = (cls, label)

    def reference_line(
        self, p: Point, q: Point, cls: LineClass = C.REFERENCE, label: str | None = None
    ) -> Line:
        """The line through p and q the T-square runs along in p's view (a ground line): the
        drawing's reference, exact by definition — every error of the drawing is relative to it.
        Drawn, like :meth:`line_through`, as far as it is used."""
        line = Line(p, q)
        self._refs.setdefault(p.view, line)
        if self._logging:
            self._log_line(line, p, q, None, None, cls, label)
            self._lazy(line, cls, label)
        return line

    def segment(
        self, p: Point, q: Point, cls: LineClass = C.CONSTRUCTION, label: str | None = None
    ) -> Segment:
        """Draw the segment pq exactly (no overrun), e.g. a true length or a result."""
        seg = Segment(p, q)
        if self._logging:
            self.draw(seg, cls, label)
            self._book.record("segment", seg, (self.id_of(p), self.id_of(q)), label, cls)
        return seg

    def extend(self, line: Line, to: Point, cls: LineClass | None = None) -> None:
        """Draw ``line`` on to ``to`` if it is not drawn that far yet (from p, if not drawn at all)."""
        if not self._logging:
            return
        t = line.param(to)
        key = line.key
        if key in self._undrawn:
            ucls, ulabel = self._undrawn.pop(key)
            self._rule(line, 0.0, t, cls or ucls, ulabel)
            return
        extent = self._extent.get(key)
        if extent is None:
            return
        lo, hi, lcls = extent
        cls = cls or lcls
        if t < lo:
            self.draw(Segment(line.at(t - OVERRUN), line.at(lo)), cls)
            lo = t - OVERRUN
        elif t > hi:
            self.draw(Segment(line.at(hi), line.at(t + OVERRUN)), cls)
            hi = t + OVERRUN
        self._extent[key] = (lo, hi, cls)

    def _square(
        self,
        op: str,
        line: Line,
        through: Point,
        dx: float,
        dy: float,
        cls: LineClass,
        label: str | None,
        reach: Point | None,
        draw: bool,
    ) -> Line:
        g.same_view(line.p, through)
        new = self._set_square(through, dx, dy)
        if self._logging:
            eid = self._book.line(new)
            if eid is None:
                self._book.record(op, new, (self.id_of(line), self.id_of(through)), label, cls)
            else:
                self._book.relabel(eid, label, cls)
            if draw:
                self._rule(new, 0.0, new.param(reach) if reach is not None else 0.0, cls, label)
        return new

    def parallel(
        self,
        line: Line,
        through: Point,
        cls: LineClass = C.CONSTRUCTION,
        label: str | None = None,
        reach: Point | None = None,
        *,
        draw: bool = True,
    ) -> Line:
        """The parallel to ``line`` through a point (set square sliding on the ruler)."""
        ux, uy = line.direction
        return self._square("parallel", line, through, 10 * ux, 10 * uy, cls, label, reach, draw)

    def perpendicular(
        self,
        line: Line,
        through: Point,
        cls: LineClass = C.CONSTRUCTION,
        label: str | None = None,
        reach: Point | None = None,
        *,
        draw: bool = True,
    ) -> Line:
        """The perpendicular to ``line`` through a point (set square), drawn through the foot."""
        ux, uy = line.direction
        perp = self._square("perpendicular", line, through, -10 * uy, 10 * ux, cls, label, reach, draw)
        if draw and self._logging:
            foot = g.intersect_lines(perp, line)
            self.extend(perp, foot)
            self.extend(line, foot)
        return perp

    def foot(self, p: Point, line: Line, cls: LineClass = C.CONSTRUCTION, label: str | None = None) -> Point:
        """Drop the perpendicular from ``p`` to ``line`` and mark its foot."""
        perp = self.perpendicular(line, p, cls)
        return self.intersect(perp, line, label=label, cls=cls if label else None)

    def offset(self, p: Point, line: Line) -> Span:
        """The divider set from ``p`` to its foot on ``line`` (the perpendicular only imagined):
        the opening of p's distance from the line, to be transferred elsewhere."""
        mm = abs(line.side(p))
        if not self._logging:
            return Span(p, p, mm)
        with self.group("distance of a point from a line"):
            ux, uy = line.direction
            perp = Line(p, Point(p.x - 10 * uy, p.y + 10 * ux, p.view))
            pid = self._book.line(perp)
            if pid is None:
                pid = self._book.record(
                    "perpendicular", perp, (self.id_of(line), self.id_of(p)), None, C.CONSTRUCTION
                )
            foot = g.intersect_lines(perp, line)
            self._book.record("intersect", foot, (pid, self.id_of(line)), None, C.CONSTRUCTION)
        return Span(foot, p, mm)

    # ------------------------------------------------------------------------------------------
    # compass and divider

    def compass(
        self,
        center: Point,
        radius: Length,
        cls: LineClass = C.CONSTRUCTION,
        label: str | None = None,
        draw: bool = True,
    ) -> Circle:
        """A circle about ``center``: radius in sheet mm (given data: a :class:`GivenValue`), or
        taken between two sheet points (a pair or a :class:`Span`)."""
        r = mm_of(radius)
        circle = Circle(center, self._jitter_length(r))
        if draw:
            self.draw(circle, cls, label)
        if self._logging:
            amount, extra = self._amount(radius)
            eid = self._book.record("circle", circle, (self.id_of(center), *extra), label, cls, amount=amount)
            self._book.radius[eid] = (amount, extra)
        return circle

    def arc(self, circle: Circle, start_deg: float, sweep_deg: float, cls: LineClass = C.CONSTRUCTION) -> Arc:
        """Draw the arc of a circle already set (:meth:`compass`) from ``start_deg`` sweeping
        ``sweep_deg`` (sheet-counter-clockwise)."""
        arc = Arc(circle.center, circle.radius, start_deg, sweep_deg)
        if self._logging:
            self.draw(arc, cls)
            cid = self.id_of(circle)
            amount, extra = self._book.radius.get(cid, (Amount(number=circle.radius), ()))
            self._book.record("arc", arc, (self.id_of(circle.center), *extra), None, cls, amount=amount)
        return arc

    def arc_mark(
        self, circle: Circle, at: Point, half_mm: float = 4.0, cls: LineClass = C.CONSTRUCTION
    ) -> Arc:
        """Draw only the short arc of ``circle`` around ``at`` (how a draughtsman swings the
        compass to cut a point), about 2·``half_mm`` long."""
        half = math.degrees(half_mm / circle.radius) if circle.radius > half_mm else 60.0
        start = g.heading(circle.center, at) - half
        return self.arc(circle, start, 2 * half, cls)

    def divider(
        self,
        a: Point,
        b: Point,
        on: Line,
        start: Point,
        sign: float = 1.0,
        label: str | None = None,
        cls: LineClass | None = None,
    ) -> Point:
        """Transfer the length |ab| onto ``on`` from ``start`` (towards ``on.q`` if sign > 0)."""
        return self.lay_off(on, start, (a, b), label=label, cls=cls, sign=sign)

    def lay_off(
        self,
        on: Line,
        start: Point,
        length_mm: Length,
        label: str | None = None,
        cls: LineClass | None = None,
        *,
        sign: float = 1.0,
        free: bool = False,
    ) -> Point:
        """Lay off a signed length (mm) along ``on`` from ``start`` and mark the point: given data
        (:class:`GivenValue`) with the scale, an opening (a pair of points or a :class:`Span`,
        times ``sign``) with the divider. ``free``: the length is the draughtsman's choice (a
        point anywhere on the line; the readings must not depend on it)."""
        if isinstance(length_mm, (tuple, Span)):
            mm = self._jitter_length(g.distance(*length_mm) if isinstance(length_mm, tuple) else length_mm.mm)
        else:
            mm = mm_of(length_mm)
        t = on.param(start) + sign * mm
        p = self._jitter(on.at(t))
        if self._logging:
            self.extend(on, p)
            if label or cls:
                self.draw(p, cls or C.CONSTRUCTION, label)
            kind = cls or C.CONSTRUCTION
            if free:
                self._book.record("free", p, (self.id_of(on),), label, kind)
            else:
                amount, extra = self._amount(length_mm)
                self._book.record(
                    "lay_off", p, (self.id_of(on), self.id_of(start), *extra), label, kind, amount=amount
                )
        return p

    # ------------------------------------------------------------------------------------------
    # intersections

    def intersect(
        self,
        a: Line | Circle | Ellipse,
        b: Line | Circle | Ellipse,
        *,
        nearest_to: Point | None = None,
        side_of: tuple[Line, Point] | None = None,
        label: str | None = None,
        cls: LineClass | None = None,
    ) -> Point:
        """The intersection of two drawn elements; for two roots, the one the rule picks."""
        first, second = a, b
        if isinstance(a, Line) and isinstance(b, Line):
            p = g.intersect_lines(a, b)
        else:
            if isinstance(b, Line):
                a, b = b, a
            if isinstance(a, Line) and isinstance(b, Circle):
                roots = g.intersect_line_circle(a, b)
            elif isinstance(a, Line) and isinstance(b, Ellipse):
                roots = g.intersect_line_ellipse(a, b)
            elif isinstance(a, Circle) and isinstance(b, Circle):
                roots = g.intersect_circles(a, b)
            else:
                raise GeometryError(f"no intersection routine for {type(a).__name__} and {type(b).__name__}")
            p = g.pick(roots, nearest_to=nearest_to, side_of=side_of)
        p = self._jitter(p)
        if self._logging:
            for el in (a, b):
                if isinstance(el, Line):
                    self.extend(el, p)
            if label or cls:
                self.draw(p, cls or C.CONSTRUCTION, label)
            ids = (self.id_of(first), self.id_of(second))
            self._book.record("intersect", p, ids, label, cls or C.CONSTRUCTION)
        return p

    def ellipse(
        self, center: Point, a: Point, b: Point, cls: LineClass = C.RESULT, label: str | None = None
    ) -> Ellipse:
        """Draw the ellipse with ``center`` through the ends ``a`` and ``b`` of two conjugate
        semi-diameters (as an ellipsograph set to them draws it)."""
        g.same_view(center, a, b)
        e = Ellipse(center, (a.x - center.x, a.y - center.y), (b.x - center.x, b.y - center.y))
        if self._logging:
            self.draw(e, cls, label)
            self._book.record("ellipse", e, (self.id_of(center), self.id_of(a), self.id_of(b)), label, cls)
        return e

    # ------------------------------------------------------------------------------------------
    # protractor

    def lay_off_angle(
        self,
        vertex: Point,
        from_point: Point,
        angle_deg: Angle,
        cls: LineClass = C.CONSTRUCTION,
        label: str | None = None,
        reach: float = 30.0,
    ) -> Line:
        """The line through ``vertex`` at ``angle_deg`` (sheet-counter-clockwise) from ray
        vertex→from: given data (:class:`GivenValue`), or the angle between two drawn lines."""
        a = math.radians(g.heading(vertex, from_point) + self._jitter_angle(deg_of(angle_deg)))
        q = Point(vertex.x + reach * math.cos(a), vertex.y - reach * math.sin(a), vertex.view)
        line = Line(vertex, q)
        if self._logging:
            amount, extra = self._amount(angle_deg)
            ref = self.id_of(Line(vertex, from_point), oriented=True)
            self._book.record(
                "lay_off_angle", line, (self.id_of(vertex), ref, *extra), label, cls, amount=amount
            )
        return self._rule(line, 0.0, line.param(q), cls, label) if self._logging else line

    def _ray(self, vertex: Point, p: Point) -> str:
        try:
            return self.id_of(Line(vertex, p), oriented=True)
        except GeometryError:  # p on the vertex: no ray to set the protractor on
            return self.id_of(p)

    def read_angle(
        self, name: str, vertex: Point, p: Point, q: Point, *, arc_mm: float = 8.0, label: str | None = None
    ) -> float:
        """Read the angle from ray vertex→p to ray vertex→q with the protractor, signed
        (counter-clockwise as seen on the sheet positive), in (−180°, 180°]; ``label`` names the
        drawn angle arc on the sheet (e.g. ``"θ"``)."""
        h1, h2 = g.heading(vertex, p), g.heading(vertex, q)
        sweep = _sweep(h1, h2)
        self.draw(Arc(vertex, arc_mm, h1, sweep), C.DIMENSION, label)
        value = self._jitter_angle(sweep)
        of = (self._ray(vertex, p), self._ray(vertex, q)) if self._logging else ()
        self._readings.append(Reading(name, value, "deg", "protractor", self._number, "angle", of))
        return value

    # ------------------------------------------------------------------------------------------
    # scale

    def read_length(self, name: str, a: Point, b: Point, scale: float, unit: str = "") -> float:
        """Read |ab| with the scale: sheet mm × model units per mm."""
        mm = self._jitter_length(g.distance(a, b))
        value = mm * scale
        of = (self.id_of(a), self.id_of(b)) if self._logging else ()
        self._readings.append(Reading(name, value, unit, "scale", self._number, "distance", of))
        return value

    def read_offset(self, name: str, p: Point, line: Line, scale: float, unit: str = "") -> float:
        """Read the signed distance of ``p`` from ``line`` with the scale (left of the line
        positive): the scale set on the perpendicular through ``p``, its zero on the line."""
        mm = self._jitter_length(line.side(p))
        value = mm * scale
        of: tuple[str, ...] = ()
        if self._logging:
            with self.group(f"reading {name}"):
                ux, uy = line.direction
                axis = Line(p, Point(p.x + 10 * uy, p.y - 10 * ux, p.view))  # towards the left
                aid = self._book.line(axis) or ""
                if not aid:
                    aid = self._book.record(
                        "perpendicular", axis, (self.id_of(line), self.id_of(p)), None, C.CONSTRUCTION
                    )
                foot = g.intersect_lines(axis, line)
                fid = self._book.record("intersect", foot, (aid, self.id_of(line)), None, C.CONSTRUCTION)
            of = (self.id_of(p), aid, fid)
        self._readings.append(Reading(name, value, unit, "scale", self._number, "coordinate", of))
        return value

    def read_along(
        self, name: str, origin: Point, p: Point, line: Line, scale: float, unit: str = ""
    ) -> float:
        """Read the signed distance from ``origin`` to the foot of ``p`` along ``line`` (towards q +)."""
        mm = self._jitter_length(line.param(p) - line.param(origin))
        value = mm * scale
        of = (self.id_of(p), self.id_of(line), self.id_of(origin)) if self._logging else ()
        self._readings.append(Reading(name, value, unit, "scale", self._number, "coordinate", of))
        return value

    def polyline(self, points: tuple[Point, ...], cls: LineClass, label: str | None = None) -> Polyline:
        pl = Polyline(points)
        self.draw(pl, cls, label)
        return pl


class _Group(AbstractContextManager[None]):
    __slots__ = ("stack", "text")

    def __init__(self, stack: list[str], text: str) -> None:
        self.stack, self.text = stack, text

    def __enter__(self) -> None:
        self.stack.append(self.text)

    def __exit__(self, *exc: object) -> None:
        self.stack.pop()


_NO_GROUP: AbstractContextManager[None] = nullcontext()
