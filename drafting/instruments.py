"""The draughtsman and his instruments: ruler, set square, compass, divider, protractor, scale.

A :class:`Drafter` carries out drafting operations on sheet elements and records what each one
drew (an :class:`~drafting.steps.Element` with its line class and label) and read (a
:class:`~drafting.steps.Reading`). ``Drafter.step(number, text)`` closes a step: the elements and
readings recorded since the previous step become one :class:`~drafting.steps.Step`.

The pencil model: a :class:`Pencil` with ``sigma_mm > 0`` displaces every point the draughtsman
*marks* (a given point placed, an intersection, a length laid off) by seeded Gaussian noise,
perturbs every angle laid off or read by ``sigma_deg``, and every length read with the scale by
``sigma_mm``; so the same construction can be re-drawn "by hand" many times. ``sigma = 0`` is exact.

Given data may be placed by coordinates (:meth:`Drafter.place`); everything else is found with
the instruments. Nothing here knows of 3D space: :mod:`drafting.monge` builds on these operations.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

from drafting import geometry as g
from drafting.errors import GeometryError
from drafting.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Segment, Shape
from drafting.steps import Element, LineClass, Reading, Step

C = LineClass


@dataclass(frozen=True, slots=True)
class Pencil:
    """Seeded drawing noise: σ in sheet mm for points and lengths, in degrees for angles."""

    sigma_mm: float = 0.0
    sigma_deg: float = 0.0
    seed: int = 0

    @property
    def exact(self) -> bool:
        return self.sigma_mm == 0 and self.sigma_deg == 0


EXACT = Pencil()

#: How far (mm) a drawn line runs past the points that define it.
OVERRUN = 4.0


class Drafter:
    """Carries out drafting operations and keeps the log of steps.

    Every operation returns the geometric value it found; what it *drew* is recorded with a line
    class, an optional label and the current step number.
    """

    def __init__(self, pencil: Pencil = EXACT) -> None:
        self.pencil = pencil
        self._rng = random.Random(pencil.seed)
        self._noisy = not pencil.exact
        self._number = 1
        self._elements: list[Element] = []
        self._readings: list[Reading] = []
        self._ops: list[str] = []
        self._steps: list[Step] = []
        # drawn extent of each ruled line: line -> (t_min, t_max, class, view)
        self._extent: dict[tuple[float, float, float, float, str], tuple[float, float, LineClass]] = {}
        self._undrawn: dict[tuple[float, float, float, float, str], tuple[LineClass, str | None]] = {}

    # ------------------------------------------------------------------------------------------
    # the log

    @property
    def steps(self) -> tuple[Step, ...]:
        return tuple(self._steps)

    def draw(self, shape: Shape, cls: LineClass = C.CONSTRUCTION, label: str | None = None) -> Shape:
        """Record a drawn shape in the current step."""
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
        s = Step(number, text, tuple(self._elements), tuple(self._readings), tuple(self._ops))
        self._steps.append(s)
        self._number += 1
        self._elements, self._readings, self._ops = [], [], []
        return s

    # ------------------------------------------------------------------------------------------
    # the pencil

    def _jitter(self, p: Point) -> Point:
        if not self._noisy or self.pencil.sigma_mm == 0:
            return p
        s = self.pencil.sigma_mm
        return Point(p.x + self._rng.gauss(0.0, s), p.y + self._rng.gauss(0.0, s), p.view)

    def _jitter_angle(self, deg: float) -> float:
        if not self._noisy or self.pencil.sigma_deg == 0:
            return deg
        return deg + self._rng.gauss(0.0, self.pencil.sigma_deg)

    def _jitter_length(self, mm: float) -> float:
        if not self._noisy or self.pencil.sigma_mm == 0:
            return mm
        return mm + self._rng.gauss(0.0, self.pencil.sigma_mm)

    # ------------------------------------------------------------------------------------------
    # given data

    def place(
        self, x: float, y: float, view: str, label: str | None = None, cls: LineClass = C.GIVEN
    ) -> Point:
        """Place a *given* point by its sheet coordinates (mm). The only way to place by number."""
        p = self._jitter(Point(x, y, view))
        self.draw(p, cls, label)
        return p

    def mark(self, p: Point, label: str | None = None, cls: LineClass = C.RESULT) -> Point:
        """Mark (and label) a point already found; draws nothing else."""
        self.draw(p, cls, label)
        return p

    # ------------------------------------------------------------------------------------------
    # ruler and set square

    def _rule(self, line: Line, t0: float, t1: float, cls: LineClass, label: str | None) -> Line:
        lo, hi = min(t0, t1) - OVERRUN, max(t0, t1) + OVERRUN
        self.draw(Segment(line.at(lo), line.at(hi)), cls, label)
        self._extent[line.key] = (lo, hi, cls)
        return line

    def ruler(self, p: Point, q: Point, cls: LineClass = C.CONSTRUCTION, label: str | None = None) -> Line:
        """The line through two points, drawn from p to q (and a little beyond)."""
        line = Line(p, q)
        return self._rule(line, 0.0, line.param(q), cls, label)

    def line_through(
        self, p: Point, q: Point, cls: LineClass = C.CONSTRUCTION, label: str | None = None
    ) -> Line:
        """Like :meth:`ruler`, but draws nothing yet: the line is drawn as far as it is used."""
        line = Line(p, q)
        key = line.key
        if key in self._extent:
            if label is not None:  # already drawn unlabelled (e.g. a recall line): draw it as this one
                lo, hi, _ = self._extent[key]
                self._rule(line, lo + OVERRUN, hi - OVERRUN, cls, label)
        elif label is not None or key not in self._undrawn:
            self._undrawn[key] = (cls, label)
        return line

    def segment(
        self, p: Point, q: Point, cls: LineClass = C.CONSTRUCTION, label: str | None = None
    ) -> Segment:
        """Draw the segment pq exactly (no overrun), e.g. a true length or a result."""
        seg = Segment(p, q)
        self.draw(seg, cls, label)
        return seg

    def extend(self, line: Line, to: Point, cls: LineClass | None = None) -> None:
        """Draw ``line`` on to ``to`` if it is not drawn that far yet (from p, if not drawn at all)."""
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

    def _direction_line(
        self, through: Point, dx: float, dy: float, cls: LineClass, label: str | None, reach: Point | None
    ) -> Line:
        line = Line(through, Point(through.x + dx, through.y + dy, through.view))
        t1 = line.param(reach) if reach is not None else 0.0
        return self._rule(line, 0.0, t1, cls, label)

    def parallel(
        self,
        line: Line,
        through: Point,
        cls: LineClass = C.CONSTRUCTION,
        label: str | None = None,
        reach: Point | None = None,
    ) -> Line:
        """The parallel to ``line`` through a point (set square sliding on the ruler)."""
        g.same_view(line.p, through)
        ux, uy = line.direction
        return self._direction_line(through, 10 * ux, 10 * uy, cls, label, reach)

    def perpendicular(
        self,
        line: Line,
        through: Point,
        cls: LineClass = C.CONSTRUCTION,
        label: str | None = None,
        reach: Point | None = None,
    ) -> Line:
        """The perpendicular to ``line`` through a point (set square), drawn through the foot."""
        g.same_view(line.p, through)
        ux, uy = line.direction
        perp = self._direction_line(through, -10 * uy, 10 * ux, cls, label, reach)
        foot = g.intersect_lines(perp, line)
        self.extend(perp, foot)
        self.extend(line, foot)
        return perp

    def foot(self, p: Point, line: Line, cls: LineClass = C.CONSTRUCTION, label: str | None = None) -> Point:
        """Drop the perpendicular from ``p`` to ``line`` and mark its foot."""
        perp = self.perpendicular(line, p, cls)
        return self.intersect(perp, line, label=label, cls=cls if label else None)

    # ------------------------------------------------------------------------------------------
    # compass and divider

    def compass(
        self,
        center: Point,
        radius: float | tuple[Point, Point],
        cls: LineClass = C.CONSTRUCTION,
        label: str | None = None,
        draw: bool = True,
    ) -> Circle:
        """A circle about ``center``: radius in sheet mm, or taken between two sheet points."""
        r = g.distance(*radius) if isinstance(radius, tuple) else radius
        circle = Circle(center, self._jitter_length(r))
        if draw:
            self.draw(circle, cls, label)
        return circle

    def arc_mark(
        self, circle: Circle, at: Point, half_mm: float = 4.0, cls: LineClass = C.CONSTRUCTION
    ) -> Arc:
        """Draw only the short arc of ``circle`` around ``at`` (how a draughtsman swings the
        compass to cut a point), about 2·``half_mm`` long."""
        half = math.degrees(half_mm / circle.radius) if circle.radius > half_mm else 60.0
        start = g.heading(circle.center, at) - half
        arc = Arc(circle.center, circle.radius, start, 2 * half)
        self.draw(arc, cls)
        return arc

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
        length = self._jitter_length(g.distance(a, b))
        return self.lay_off(on, start, sign * length, label=label, cls=cls)

    def lay_off(
        self,
        on: Line,
        start: Point,
        length_mm: float,
        label: str | None = None,
        cls: LineClass | None = None,
    ) -> Point:
        """Lay off a signed length (mm) along ``on`` from ``start`` and mark the point."""
        t = on.param(start) + length_mm
        p = self._jitter(on.at(t))
        self.extend(on, p)
        if label or cls:
            self.draw(p, cls or C.CONSTRUCTION, label)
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
        for el in (a, b):
            if isinstance(el, Line):
                self.extend(el, p)
        if label or cls:
            self.draw(p, cls or C.CONSTRUCTION, label)
        return p

    # ------------------------------------------------------------------------------------------
    # protractor

    def lay_off_angle(
        self,
        vertex: Point,
        from_point: Point,
        angle_deg: float,
        cls: LineClass = C.CONSTRUCTION,
        label: str | None = None,
        reach: float = 30.0,
    ) -> Line:
        """The line through ``vertex`` at ``angle_deg`` (sheet-counter-clockwise) from ray vertex→from."""
        a = math.radians(g.heading(vertex, from_point) + self._jitter_angle(angle_deg))
        q = Point(vertex.x + reach * math.cos(a), vertex.y - reach * math.sin(a), vertex.view)
        return self.ruler(vertex, q, cls, label)

    def read_angle(self, name: str, vertex: Point, p: Point, q: Point, *, arc_mm: float = 8.0) -> float:
        """Read the angle from ray vertex→p to ray vertex→q with the protractor, signed
        (counter-clockwise as seen on the sheet positive), in (−180°, 180°]."""
        h1, h2 = g.heading(vertex, p), g.heading(vertex, q)
        sweep = (h2 - h1 + 180.0) % 360.0 - 180.0
        if sweep == -180.0:
            sweep = 180.0
        self.draw(Arc(vertex, arc_mm, h1, sweep), C.DIMENSION)
        value = self._jitter_angle(sweep)
        self._readings.append(Reading(name, value, "deg", "protractor", self._number))
        return value

    # ------------------------------------------------------------------------------------------
    # scale

    def read_length(self, name: str, a: Point, b: Point, scale: float, unit: str = "") -> float:
        """Read |ab| with the scale: sheet mm × model units per mm."""
        mm = self._jitter_length(g.distance(a, b))
        value = mm * scale
        self._readings.append(Reading(name, value, unit, "scale", self._number))
        return value

    def read_offset(self, name: str, p: Point, line: Line, scale: float, unit: str = "") -> float:
        """Read the signed distance of ``p`` from ``line`` with the scale (left of the line positive)."""
        mm = self._jitter_length(line.side(p))
        value = mm * scale
        self._readings.append(Reading(name, value, unit, "scale", self._number))
        return value

    def read_along(
        self, name: str, origin: Point, p: Point, line: Line, scale: float, unit: str = ""
    ) -> float:
        """Read the signed distance from ``origin`` to the foot of ``p`` along ``line`` (towards q +)."""
        mm = self._jitter_length(line.param(p) - line.param(origin))
        value = mm * scale
        self._readings.append(Reading(name, value, unit, "scale", self._number))
        return value

    def record(self, name: str, value: float, unit: str, instrument: str) -> float:
        """Record a reading that a compound operation derived from readings already taken."""
        self._readings.append(Reading(name, value, unit, instrument, self._number))
        return value

    def polyline(self, points: tuple[Point, ...], cls: LineClass, label: str | None = None) -> Polyline:
        pl = Polyline(points)
        self.draw(pl, cls, label)
        return pl
