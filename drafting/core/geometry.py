"""View-tagged 2D geometry on the drawing sheet, in sheet millimetres.

Sheet coordinates follow the SVG page: ``x`` to the right, ``y`` *down*, origin at the top-left
corner of the sheet. Angles, where this module speaks of them, are *as seen on the sheet*:
counter-clockwise positive, measured from the sheet's +x direction (so a heading is
``atan2(-dy, dx)``).

Every value carries the name of the view it lies in (``"plan"``, ``"elevation"``, an auxiliary
view, ``"sheet"`` …). Joining elements of two different views raises :class:`ViewMismatch`: a
plan point joined to an elevation point is the classic slip of the pencil.

Values are immutable and compare exactly; tolerance lives only in :func:`isclose` and in the
intersection routines, which raise :class:`Tangent` when two elements touch within :data:`TOL`
and :class:`NoIntersection`/:class:`Parallel` when they do not meet. The routines return *all*
roots; :func:`pick` chooses one by an explicit rule (``nearest_to=`` or ``side_of=``).

Example: two lines of the plan meet; a line cuts a circle in two points, ordered along it; a
plan point cannot be joined to an elevation point.

>>> from drafting.core.geometry import Circle, Line, Point, distance, intersect_line_circle, intersect_lines
>>> a, b = Point(0, 0, "plan"), Point(40, 30, "plan")
>>> intersect_lines(Line(a, b), Line(Point(0, 30, "plan"), Point(40, 0, "plan")))
Point(x=20.0, y=15.0, view='plan')
>>> distance(a, b)
50.0
>>> [str(p) for p in intersect_line_circle(Line(a, b), Circle(a, 10.0))]
['(-8.0000, -6.0000) in plan', '(8.0000, 6.0000) in plan']
>>> Line(a, Point(1, 1, "elevation"))
Traceback (most recent call last):
...
drafting.core.errors.ViewMismatch: cannot join (0.0000, 0.0000) in plan and (1.0000, 1.0000) in elevation: they lie in different views
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from drafting.core.errors import GeometryError, NoIntersection, Parallel, Tangent, ViewMismatch
from drafting.core.record import field, record

#: Relative tolerance for tangency and parallelism decisions (relative to the elements' size).
TOL = 1e-9


@record
class Point:
    """A point on the sheet, in the view ``view``."""

    x: float
    y: float
    view: str = "sheet"

    def __str__(self) -> str:
        return f"({self.x:.4f}, {self.y:.4f}) in {self.view}"

    def moved(self, dx: float, dy: float) -> Point:
        return Point(self.x + dx, self.y + dy, self.view)

    def in_view(self, view: str) -> Point:
        """The same sheet position seen as a point of another view (used where views share paper)."""
        return Point(self.x, self.y, view)


@record
class Line:
    """The infinite straight line through two distinct points of one view."""

    p: Point
    q: Point
    #: unit vector from p towards q, computed once
    direction: tuple[float, float] = field(init=False, compare=False, repr=False)

    def __post_init__(self) -> None:
        p, q = self.p, self.q
        if p.view != q.view:
            same_view(p, q)
        dx, dy = q.x - p.x, q.y - p.y
        if dx == 0 and dy == 0:
            raise GeometryError(f"a line needs two distinct points, got {p} twice")
        n = math.hypot(dx, dy)
        object.__setattr__(self, "direction", (dx / n, dy / n))

    @property
    def view(self) -> str:
        return self.p.view

    @property
    def key(self) -> tuple[float, float, float, float, str]:
        """A cheap hashable identity of the line as drawn (its two defining points)."""
        return (self.p.x, self.p.y, self.q.x, self.q.y, self.p.view)

    def at(self, t: float) -> Point:
        """The point at signed distance ``t`` (mm) from p towards q."""
        ux, uy = self.direction
        p = self.p
        return Point(p.x + t * ux, p.y + t * uy, p.view)

    def param(self, pt: Point) -> float:
        """Signed distance (mm) from p to the foot of ``pt`` on this line, positive towards q."""
        ux, uy = self.direction
        p = self.p
        return (pt.x - p.x) * ux + (pt.y - p.y) * uy

    def side(self, pt: Point) -> float:
        """Signed distance of ``pt`` from the line: positive to the left of p→q as seen on the sheet."""
        ux, uy = self.direction
        p = self.p
        # left of (ux, uy) seen on a y-down sheet is (uy, -ux)
        return (pt.x - p.x) * uy - (pt.y - p.y) * ux

    def __str__(self) -> str:
        return f"line through {self.p} and {self.q}"


@record
class Ray:
    """A half-line from ``origin`` through ``through``."""

    origin: Point
    through: Point

    def __post_init__(self) -> None:
        if self.origin.view != self.through.view:
            same_view(self.origin, self.through)

    @property
    def view(self) -> str:
        return self.origin.view

    @property
    def line(self) -> Line:
        return Line(self.origin, self.through)


@record
class Segment:
    """The segment between two points of one view."""

    p: Point
    q: Point

    def __post_init__(self) -> None:
        if self.p.view != self.q.view:
            same_view(self.p, self.q)

    @property
    def view(self) -> str:
        return self.p.view

    @property
    def length(self) -> float:
        return distance(self.p, self.q)

    @property
    def line(self) -> Line:
        return Line(self.p, self.q)

    @property
    def midpoint(self) -> Point:
        return Point((self.p.x + self.q.x) / 2, (self.p.y + self.q.y) / 2, self.view)


@record
class Circle:
    """A circle by its centre and radius (mm)."""

    center: Point
    radius: float

    def __post_init__(self) -> None:
        if not self.radius > 0:
            raise GeometryError(f"a circle about {self.center} needs a radius > 0, got {self.radius}")

    @property
    def view(self) -> str:
        return self.center.view

    def at(self, angle_deg: float) -> Point:
        """The point at ``angle_deg`` (sheet-counter-clockwise from +x)."""
        a = math.radians(angle_deg)
        return Point(
            self.center.x + self.radius * math.cos(a), self.center.y - self.radius * math.sin(a), self.view
        )


@record
class Arc:
    """An arc of a circle from ``start_deg`` sweeping ``sweep_deg`` (sheet-counter-clockwise if > 0)."""

    center: Point
    radius: float
    start_deg: float
    sweep_deg: float

    @property
    def view(self) -> str:
        return self.center.view

    @property
    def circle(self) -> Circle:
        return Circle(self.center, self.radius)


@record
class Ellipse:
    """An ellipse by its centre and two conjugate semi-diameters (vectors in sheet mm).

    The points are ``center + cos t · u + sin t · v``. With ``u ⊥ v`` these are the semi-axes.
    """

    center: Point
    u: tuple[float, float]
    v: tuple[float, float]

    def __post_init__(self) -> None:
        det = self.u[0] * self.v[1] - self.u[1] * self.v[0]
        if abs(det) <= TOL * max(1.0, math.hypot(*self.u) * math.hypot(*self.v)):
            raise GeometryError(f"conjugate semi-diameters {self.u} and {self.v} are parallel: no ellipse")

    @classmethod
    def from_axes(cls, center: Point, a: float, b: float, angle_deg: float = 0.0) -> Ellipse:
        """An ellipse by centre, semi-axes a, b and the direction of the a axis (sheet angle)."""
        t = math.radians(angle_deg)
        ux, uy = math.cos(t), -math.sin(t)
        return cls(center, (a * ux, a * uy), (-b * uy, b * ux))

    @property
    def view(self) -> str:
        return self.center.view

    def at(self, t: float) -> Point:
        c, s = math.cos(t), math.sin(t)
        return Point(
            self.center.x + c * self.u[0] + s * self.v[0],
            self.center.y + c * self.u[1] + s * self.v[1],
            self.view,
        )

    def axes(self) -> tuple[float, float, float]:
        """Semi-axes (a ≥ b) and the sheet angle (degrees) of the a axis, from the conjugate pair."""
        (ux, uy), (vx, vy) = self.u, self.v
        # maximise |cos t u + sin t v|²: tan 2t = 2 u·v / (u·u − v·v)
        t = 0.5 * math.atan2(2 * (ux * vx + uy * vy), (ux * ux + uy * uy) - (vx * vx + vy * vy))
        p = (math.cos(t) * ux + math.sin(t) * vx, math.cos(t) * uy + math.sin(t) * vy)
        q = (-math.sin(t) * ux + math.cos(t) * vx, -math.sin(t) * uy + math.cos(t) * vy)
        a, b = math.hypot(*p), math.hypot(*q)
        if b > a:
            a, b, p = b, a, q
        return a, b, math.degrees(math.atan2(-p[1], p[0]))


@record
class Polyline:
    """An open (or, with ``closed``, closed) chain of points of one view."""

    points: tuple[Point, ...]
    closed: bool = False

    def __post_init__(self) -> None:
        if len(self.points) < 2:
            raise GeometryError("a polyline needs at least two points")
        same_view(*self.points)

    @property
    def view(self) -> str:
        return self.points[0].view


Shape = Point | Line | Ray | Segment | Circle | Arc | Ellipse | Polyline


# ----------------------------------------------------------------------------------------------
# basic measures


def same_view(*items: Point) -> str:
    """The common view of ``items``; :class:`ViewMismatch` when they lie in different views."""
    view = items[0].view
    for it in items[1:]:
        if it.view != view:
            raise ViewMismatch(f"cannot join {items[0]} and {it}: they lie in different views")
    return view


def distance(p: Point, q: Point) -> float:
    same_view(p, q)
    return math.hypot(q.x - p.x, q.y - p.y)


def heading(p: Point, q: Point) -> float:
    """Sheet angle (degrees, counter-clockwise as seen, from +x) of the direction p → q."""
    same_view(p, q)
    return math.degrees(math.atan2(-(q.y - p.y), q.x - p.x))


def isclose(a: Point, b: Point, abs_tol: float = 1e-9) -> bool:
    """Whether two points of the same view coincide within ``abs_tol`` mm."""
    return a.view == b.view and math.hypot(a.x - b.x, a.y - b.y) <= abs_tol


def foot(pt: Point, line: Line) -> Point:
    """The foot of the perpendicular from ``pt`` to ``line``."""
    same_view(pt, line.p)
    return line.at(line.param(pt))


# ----------------------------------------------------------------------------------------------
# intersections: each returns every root, in a deterministic order


def _scale(*pts: Point) -> float:
    return max(1.0, *(max(abs(p.x), abs(p.y)) for p in pts))


def intersect_lines(l1: Line, l2: Line) -> Point:
    """The common point of two lines; :class:`Parallel` when they are parallel (within TOL)."""
    same_view(l1.p, l2.p)
    d1, d2 = l1.direction, l2.direction
    cross = d1[0] * d2[1] - d1[1] * d2[0]
    if abs(cross) <= TOL:
        angle = math.degrees(math.asin(max(-1.0, min(1.0, abs(cross)))))
        raise Parallel(f"{l1} and {l2} are parallel (angle {angle:.2e}°): they have no common point")
    wx, wy = l2.p.x - l1.p.x, l2.p.y - l1.p.y
    t = (wx * d2[1] - wy * d2[0]) / cross
    return l1.at(t)


def intersect_line_circle(line: Line, circle: Circle) -> tuple[Point, ...]:
    """The two points where ``line`` cuts ``circle``, ordered along the line (p → q)."""
    same_view(line.p, circle.center)
    t0 = line.param(circle.center)
    d = abs(line.side(circle.center))
    r = circle.radius
    gap = r * r - d * d
    tol = TOL * r * r * 10
    if gap < -tol:
        raise NoIntersection(
            f"{line} misses the circle about {circle.center} of radius {r:.6g} mm "
            f"(distance {d:.6g} mm > radius)"
        )
    if abs(gap) <= tol:
        raise Tangent(
            f"{line} touches the circle about {circle.center} of radius {r:.6g} mm: "
            "the intersection is ill-conditioned"
        )
    h = math.sqrt(gap)
    return line.at(t0 - h), line.at(t0 + h)


def intersect_circles(c1: Circle, c2: Circle) -> tuple[Point, ...]:
    """The two common points of two circles: first the one to the left of centre1 → centre2."""
    same_view(c1.center, c2.center)
    dx, dy = c2.center.x - c1.center.x, c2.center.y - c1.center.y
    d = math.hypot(dx, dy)
    r1, r2 = c1.radius, c2.radius
    size = max(r1, r2, d)
    if d <= TOL * size:
        raise NoIntersection(f"circles about {c1.center} are concentric: no common point")
    gap_out = d - (r1 + r2)
    gap_in = abs(r1 - r2) - d
    tol = TOL * size * 10
    if gap_out > tol or gap_in > tol:
        raise NoIntersection(
            f"circles about {c1.center} (r = {r1:.6g} mm) and {c2.center} (r = {r2:.6g} mm) do not meet "
            f"(centres {d:.6g} mm apart)"
        )
    if abs(gap_out) <= tol or abs(gap_in) <= tol:
        raise Tangent(
            f"circles about {c1.center} (r = {r1:.6g} mm) and {c2.center} (r = {r2:.6g} mm) touch: "
            "the intersection is ill-conditioned"
        )
    a = (r1 * r1 - r2 * r2 + d * d) / (2 * d)
    h = math.sqrt(max(0.0, r1 * r1 - a * a))
    ux, uy = dx / d, dy / d
    mx, my = c1.center.x + a * ux, c1.center.y + a * uy
    view = c1.view
    # left of (ux, uy) as seen on a y-down sheet is (uy, -ux)
    return Point(mx + h * uy, my - h * ux, view), Point(mx - h * uy, my + h * ux, view)


def intersect_line_ellipse(line: Line, ellipse: Ellipse) -> tuple[Point, ...]:
    """Line ∩ ellipse by the affinity that maps the ellipse to its unit circle.

    The affinity takes ``center + cos t·u + sin t·v`` to ``(cos t, sin t)``; lines go to lines and
    the ratio of division along a line is kept, so the roots found on the image line map back.
    """
    same_view(line.p, ellipse.center)
    (ux, uy), (vx, vy) = ellipse.u, ellipse.v
    det = ux * vy - uy * vx

    def to_circle(pt: Point) -> Point:
        px, py = pt.x - ellipse.center.x, pt.y - ellipse.center.y
        return Point((px * vy - py * vx) / det, (ux * py - uy * px) / det, "affine")

    p, q = to_circle(line.p), to_circle(line.q)
    try:
        roots = intersect_line_circle(Line(p, q), Circle(Point(0.0, 0.0, "affine"), 1.0))
    except Tangent:
        raise Tangent(f"{line} touches the ellipse about {ellipse.center}") from None
    except NoIntersection:
        raise NoIntersection(f"{line} misses the ellipse about {ellipse.center}") from None
    out = []
    span = math.hypot(q.x - p.x, q.y - p.y)
    for r in roots:
        t = ((r.x - p.x) * (q.x - p.x) + (r.y - p.y) * (q.y - p.y)) / (span * span)
        out.append(
            Point(line.p.x + t * (line.q.x - line.p.x), line.p.y + t * (line.q.y - line.p.y), line.view)
        )
    return tuple(out)


def pick(
    roots: Sequence[Point],
    *,
    nearest_to: Point | None = None,
    side_of: tuple[Line, Point] | None = None,
    what: str = "intersection",
) -> Point:
    """Choose one root by an explicit rule.

    ``nearest_to=P``: the root nearest P. ``side_of=(line, P)``: the root on the same side of
    ``line`` as P. Exactly one rule must be given.
    """
    if (nearest_to is None) == (side_of is None):
        raise TypeError("pick() needs exactly one of nearest_to= or side_of=")
    if not roots:
        raise NoIntersection(f"no {what} to choose from")
    if nearest_to is not None:
        return min(roots, key=lambda r: math.hypot(r.x - nearest_to.x, r.y - nearest_to.y))
    assert side_of is not None
    line, ref = side_of
    s = line.side(ref)
    if s == 0:
        raise GeometryError(f"cannot choose the {what} by side: the reference {ref} lies on {line}")
    same = [r for r in roots if line.side(r) * s > 0]
    if len(same) != 1:
        raise GeometryError(
            f"{len(same)} roots of the {what} lie on the side of {line} where {ref} is: expected exactly one"
        )
    return same[0]
