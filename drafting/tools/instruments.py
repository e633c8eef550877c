"""The draughtsman and his instruments: ruler, set square, compass, divider, protractor, scale.

A :class:`Drafter` carries out drafting operations on sheet elements and records, step by step,
what each one drew and read in its :class:`~drafting.tools.logbook.Logbook` (``Drafter.step(number,
text)`` closes a step).

**The log.** Beside the drawing, every operation is logged as a primitive
:class:`~drafting.tools.steps.Op` with the ids of the operations whose results it took as inputs, so
that a program outside the project can re-check each element from the elements it was made from
(:mod:`constructions.protocol_json`). Lengths and angles are either given data
(:class:`GivenValue`: a number with the expression of given names it stands for) or openings
between drawn points (:class:`Span`, or a pair of points); a bare number is logged as such and
rejected by the checker. Readings are made only by the scale and the protractor, from drawn
elements: there is no way to record a number that was not measured. Compound operations
(:mod:`drafting.dg.monge`, :mod:`drafting.dg.surfaces`) log their primitives under a :meth:`group`.

**The pencil** (:class:`Pencil`, :mod:`drafting.tools.pencil`) puts seeded Gaussian noise on every hand
movement: a point marked, a ruler or set square laid, a compass or divider opened, an angle laid
off, a reading taken. ``σ = σ_angle = 0`` is exact: the drawing is then the same, bit for bit, as
with no pencil.

Given data may be placed by coordinates (:meth:`Drafter.place`); everything else is found with
the instruments. Nothing here knows of 3D space: :mod:`drafting.dg.monge` builds on these operations.
The pencil's and the amounts' names (``__all__``: :class:`Pencil`, :class:`Span` …) import from here.
"""

from __future__ import annotations

import math

from drafting.core import geometry as g
from drafting.core.errors import GeometryError
from drafting.core.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Segment
from drafting.tools.logbook import Angle, GivenValue, Length, Span, deg_of, mm_of
from drafting.tools.measuring import Measuring
from drafting.tools.pencil import (
    CAREFUL_SIGMA_MM,
    EXACT,
    PROTRACTOR_RADIUS_MM,
    READINGS,
    Hand,
    Pencil,
    angle_sigma,
)
from drafting.tools.provenance import shifted
from drafting.tools.steps import Amount, LineClass, Step

__all__ = [
    "CAREFUL_SIGMA_MM",
    "EXACT",
    "OVERRUN",
    "PROTRACTOR_RADIUS_MM",
    "READINGS",
    "Angle",
    "Drafter",
    "GivenValue",
    "Length",
    "Pencil",
    "Span",
    "angle_sigma",
    "deg_of",
    "mm_of",
]

C = LineClass

#: How far (mm) a drawn line runs past the points that define it.
OVERRUN = 4.0


class Drafter(Measuring):
    """Carries out drafting operations and keeps the log of steps (the protractor and the scale:
    :class:`~drafting.tools.measuring.Measuring`).

    Every operation returns the geometric value it found; what it *drew* is recorded with a line
    class, an optional label and the current step number, and what it *did* in the log.

    Example: two given points, the line through them, a circle about one of them, the point
    where they meet read with the scale (at 1:2, two model units per sheet mm):

    >>> from drafting.tools.instruments import Drafter
    >>> from drafting.tools.steps import LineClass, readings
    >>> d = Drafter()
    >>> a = d.place(10.0, 10.0, "plan", "A")
    >>> b = d.place(50.0, 40.0, "plan", "B")
    >>> ab = d.ruler(a, b, LineClass.GIVEN)
    >>> k = d.compass(a, (a, b), label="k")
    >>> far = d.intersect(ab, k, nearest_to=b, label="C")
    >>> round(d.read_length("AC", a, far, scale=2.0), 9)
    100.0
    >>> s = d.step(1, "The circle about A through B meets AB again in C.")
    >>> [e.label for e in s.elements if e.label]
    ['A', 'B', 'k', 'C']
    >>> readings(d.steps)["AC"].value
    100.0
    """

    def __init__(self, pencil: Pencil = EXACT) -> None:
        super().__init__(pencil.log)
        self.pencil = pencil
        self._hand = hand = Hand(pencil)
        # the pencil's noise, also for the compound operations (drafting.dg.monge, drafting.dg.surfaces)
        self._jitter, self._jitter_angle, self._jitter_length = hand.point, hand.angle, hand.length
        # drawn extent of each ruled line: line -> (t_min, t_max, class, view)
        self._extent: dict[tuple[float, float, float, float, str], tuple[float, float, LineClass]] = {}
        self._undrawn: dict[tuple[float, float, float, float, str], tuple[LineClass, str | None]] = {}

    def step(self, number: int, text: str) -> Step:
        """Close step ``number`` (:meth:`Logbook.step`); the pencil draws the next one with noise
        or not, as its ``steps`` say."""
        s = super().step(number, text)
        self._hand.begin(self._number)
        return s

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
        p = self._hand.free(p, on)
        if self._logging:
            ins = (self.id_of(on),) if on is not None else ()
            p = shifted(self._book.next_id(), p, on)
        if draw:
            self.draw(p, cls, label)
        if self._logging:
            self._book.record("free", p, ins, label, cls)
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
            return self._hand.ruler_line(p, q)
        if not self._hand.noisy:
            return Line(p, q)
        return self._hand.set_square(p, q.x - p.x, q.y - p.y)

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

    def drawn_along(self, line: Line, a: Point, b: Point, cls: LineClass) -> None:
        """Record that ``line`` is drawn from ``a`` to ``b`` (a segment of it drawn by other means:
        a ground line), so that :meth:`extend` draws it on to a point found beyond its ends."""
        if self._logging:
            self._extent[line.key] = (
                min(line.param(a), line.param(b)),
                max(line.param(a), line.param(b)),
                cls,
            )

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

    def _set_square(
        self,
        op: str,
        line: Line,
        through: Point,
        cls: LineClass = C.CONSTRUCTION,
        label: str | None = None,
        reach: Point | None = None,
        *,
        draw: bool = True,
    ) -> Line:
        """The set square laid on ``line`` and slid to ``through`` (drawn from there on to
        ``reach``, if given): along ``line`` (``op`` ``"parallel"``) or turned a right angle
        (``"perpendicular"``, drawn on to its foot)."""
        g.same_view(line.p, through)
        ux, uy = line.direction
        across = op == "perpendicular"
        dx, dy = (-10 * uy, 10 * ux) if across else (10 * ux, 10 * uy)
        new = self._hand.set_square(through, dx, dy)
        if self._logging:
            eid = self._book.line(new)
            if eid is None:
                self._book.record(op, new, (self.id_of(line), self.id_of(through)), label, cls)
            else:
                self._book.relabel(eid, label, cls)
            if draw:
                self._rule(new, 0.0, new.param(reach) if reach is not None else 0.0, cls, label)
                if across:
                    foot = g.intersect_lines(new, line)
                    self.extend(new, foot)
                    self.extend(line, foot)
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
        return self._set_square("parallel", line, through, cls, label, reach, draw=draw)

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
        return self._set_square("perpendicular", line, through, cls, label, reach, draw=draw)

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
            if free:
                on_id = self.id_of(on)
                p = shifted(self._book.next_id(), p, on)
            self.extend(on, p)
            if label or cls:
                self.draw(p, cls or C.CONSTRUCTION, label)
            kind = cls or C.CONSTRUCTION
            if free:
                self._book.record("free", p, (on_id,), label, kind)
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
        picked: tuple[tuple[Point, ...], int | None] = ((), None)  # two roots: both, and which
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
            picked = (tuple(roots), list(roots).index(p))
        p = self._jitter(p)
        if self._logging:
            for el in (a, b):
                if isinstance(el, Line):
                    self.extend(el, p)
            if label or cls:
                self.draw(p, cls or C.CONSTRUCTION, label)
            ids = (self.id_of(first), self.id_of(second))
            self._book.record(
                "intersect", p, ids, label, cls or C.CONSTRUCTION, candidates=picked[0], picked=picked[1]
            )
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

    def polyline(self, points: tuple[Point, ...], cls: LineClass, label: str | None = None) -> Polyline:
        pl = Polyline(points)
        self.draw(pl, cls, label)
        return pl
