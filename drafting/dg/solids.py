"""Solids bounded by planes on the Monge sheet: what the draughtsman sees of their union.

Two convex solids that penetrate each other are drawn as one body: an edge of one is drawn only
where it runs outside the other, and a part of a line is seen in a view unless the body lies
between it and the viewer. The draughtsman decides both by looking from the *other* view, as
textbooks do (Monge §§ 30–34; Wellman, *Technical Descriptive Geometry*, ch. 16): a part's depth
toward the viewer is its height above the fold in the base view. These decisions are looks, not
readings; nothing here measures a result.

- :func:`sheet_xyz`: a point's model position as it shows on the sheet (sheet mm from the ground
  lines: X below the plan's, Y along them, Z above the elevation's);
- :class:`Convex`: a convex solid by its faces (vertex lists of :class:`~drafting.dg.monge.Proj`),
  with :meth:`Convex.contains` and :meth:`Convex.blocks` (does it lie on a ray beyond a point);
- :func:`draw_seen`: draw the parts of segments in one view, split where their projections cross
  (where visibility can change), seen or hidden (dashed) against the solids, each found with the
  ruler.
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import pairwise

from drafting.core import geometry as g
from drafting.core.errors import Parallel
from drafting.core.geometry import Line, Point
from drafting.core.record import record
from drafting.dg.monge import PLAN, MongeFrame, Proj
from drafting.tools.instruments import Drafter
from drafting.tools.steps import LineClass

__all__ = ["Convex", "Part", "Standing", "draw_seen", "generator_seen", "sheet_xyz"]

C = LineClass
Vec = tuple[float, float, float]

#: relative tolerance (of the solid's size) for a point on a face counting as inside
INSIDE_TOL = 1e-7


def sheet_xyz(frame: MongeFrame, P: Proj) -> Vec:
    """Where P stands, as the sheet shows it, in sheet mm: X its plan's distance below the plan's
    ground line, Y along the ground line from Y = 0, Z its elevation's height above the
    elevation's ground line."""
    return (
        frame.ground_plan.side(P.plan),
        frame.ground_elev.param(P.elev),
        frame.ground_elev.side(P.elev),
    )


def _sub(a: Vec, b: Vec) -> Vec:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _cross(a: Vec, b: Vec) -> Vec:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a: Vec, b: Vec) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@record
class Convex:
    """A convex solid by its bounding planes (outward normal n, offset c: n·x ≤ c inside), in
    sheet mm; ``size`` is its extent, for the tolerances."""

    planes: tuple[tuple[Vec, float], ...]
    size: float

    @classmethod
    def of(cls, frame: MongeFrame, faces: Sequence[Sequence[Proj]]) -> Convex:
        """The solid bounded by ``faces`` (each three or more vertices of one face)."""
        pts = [sheet_xyz(frame, P) for face in faces for P in face]
        centre = (
            sum(p[0] for p in pts) / len(pts),
            sum(p[1] for p in pts) / len(pts),
            sum(p[2] for p in pts) / len(pts),
        )
        size = max(max(p[k] for p in pts) - min(p[k] for p in pts) for k in range(3))
        planes = []
        for face in faces:
            a, b, c = (sheet_xyz(frame, P) for P in face[:3])
            n = _cross(_sub(b, a), _sub(c, a))
            off = _dot(n, a)
            if _dot(n, centre) > off:  # outward
                n, off = (-n[0], -n[1], -n[2]), -off
            norm = _dot(n, n) ** 0.5
            planes.append(((n[0] / norm, n[1] / norm, n[2] / norm), off / norm))
        return cls(tuple(planes), size)

    def contains(self, x: Vec) -> bool:
        """Whether x lies strictly inside (off every face by more than the tolerance)."""
        tol = INSIDE_TOL * self.size
        return all(_dot(n, x) < c - tol for n, c in self.planes)

    def blocks(self, x: Vec, toward: Vec) -> bool:
        """Whether the ray from x in the direction ``toward`` runs through the solid's inside
        beyond x (over more than the tolerance): x is then hidden from a viewer that way."""
        tol = INSIDE_TOL * self.size
        lo, hi = tol, float("inf")
        for n, c in self.planes:
            rate, gap = _dot(n, toward), c - _dot(n, x)
            if abs(rate) <= 1e-9:  # the ray runs along the face (unit normals): a face seen edge-on
                if gap <= tol:
                    return False
                continue
            t = gap / rate
            if rate > 0:
                hi = min(hi, t)
            else:
                lo = max(lo, t)
        return hi - lo > tol


@record
class Part:
    """A straight part of a line of space between two points, by its projections."""

    a: Proj
    b: Proj


def _at(P: Proj, Q: Proj, f: float) -> Proj:
    """The point at the fraction f from P to Q (a parallel projection keeps ratios): for a look."""
    lerp = lambda p, q: Point(p.x + f * (q.x - p.x), p.y + f * (q.y - p.y), p.view)  # noqa: E731
    return Proj(lerp(P.plan, Q.plan), lerp(P.elev, Q.elev))


def _pair(P: Proj, view: str) -> Point:
    return P.plan if view == PLAN else P.elev


def draw_seen(
    d: Drafter,
    frame: MongeFrame,
    view: str,
    parts: Sequence[tuple[Part, LineClass]],
    solids: Sequence[Convex],
) -> list[tuple[Part, bool]]:
    """Draw each part in ``view`` (a part seen as a point is skipped), split where its projection
    crosses another part's (found with the ruler: :meth:`Drafter.intersect`), each piece in its
    class if seen, dashed if one of ``solids`` lies between it and the viewer (above it for the
    plan, in front of it for the elevation). Returns the pieces and whether each was hidden."""
    toward: Vec = (0.0, 0.0, 1.0) if view == PLAN else (1.0, 0.0, 0.0)
    drawn: list[tuple[Part, bool]] = []
    lines = []
    for part, _ in parts:
        p, q = _pair(part.a, view), _pair(part.b, view)
        size = max(1.0, abs(p.x), abs(p.y), abs(q.x), abs(q.y))  # seen as a point: no length on the sheet
        lines.append(None if g.distance(p, q) <= g.TOL * size else Line(p, q))
    for i, (part, cls) in enumerate(parts):
        line = lines[i]
        if line is None:
            continue
        p, q = _pair(part.a, view), _pair(part.b, view)
        length = line.param(q)
        cuts: list[tuple[float, Point]] = [(0.0, p), (length, q)]
        for j, other in enumerate(lines):
            if j == i or other is None:
                continue
            oq = _pair(parts[j][0].b, view)
            try:
                x = g.intersect_lines(line, other)
            except Parallel:
                continue
            t, u = line.param(x), other.param(x)
            eps = 1e-9 * max(1.0, length)
            crosses = eps < t < length - eps and -eps <= u <= other.param(oq) + eps
            if crosses and min(g.distance(x, p), g.distance(x, q)) > 1e-7 * max(1.0, length):
                cuts.append((t, d.intersect(line, other)))
        cuts.sort(key=lambda c: c[0])
        for (t0, a), (t1, b) in pairwise(cuts):
            if t1 - t0 <= 1e-9 * max(1.0, length):
                continue
            mid = _at(part.a, part.b, (t0 + t1) / 2 / length)
            hidden = any(s.blocks(sheet_xyz(frame, mid), toward) for s in solids)
            d.segment(a, b, C.HIDDEN if hidden else cls)
            drawn.append((Part(_at(part.a, part.b, t0 / length), _at(part.a, part.b, t1 / length)), hidden))
    return drawn


def generator_seen(frame: MongeFrame, centre: Proj, foot: Proj, other: Proj, view: str) -> bool:
    """Whether the generator of a cone or cylinder standing on a circle of the ground is seen in
    ``view`` (a look at the sheet): ``centre`` is the base circle's centre, ``foot`` the
    generator's point on the circle, ``other`` another point of it (the apex, or the point above
    ``foot`` on the top circle). The tangent plane along the generator holds the circle's tangent
    at ``foot`` and the generator; the generator is seen when that plane's outward normal points
    towards the viewer (up for the plan, to the front for the elevation)."""
    o, c, a = sheet_xyz(frame, centre), sheet_xyz(frame, foot), sheet_xyz(frame, other)
    out = _sub(c, o)
    tangent = (-out[1], out[0], 0.0)
    n = _cross(tangent, _sub(a, c))
    if _dot(n, out) < 0:
        n = (-n[0], -n[1], -n[2])
    toward: Vec = (0.0, 0.0, 1.0) if view == PLAN else (1.0, 0.0, 0.0)
    return _dot(n, toward) > 0


def _disk_run(a: float, b: float, k: float, r: float) -> tuple[float, float] | None:
    """The t with (a + k t)² + b² < r²: an open interval, or None."""
    if b * b >= r * r:
        return None
    h = (r * r - b * b) ** 0.5
    lo, hi = (-a - h) / k, (-a + h) / k
    return (min(lo, hi), max(lo, hi))


@record
class Standing:
    """A cone (``apex``) or a cylinder (``top``: the centre of its top circle) standing on a circle
    of the ground (``centre``, ``radius`` in sheet mm), for looks at the sheet: what lies inside
    it, and what it hides from the front."""

    centre: Proj
    radius: float
    apex: Proj | None = None
    top: Proj | None = None

    def _foot(self, frame: MongeFrame, x: Vec) -> tuple[float, float, float, float] | None:
        """(a_x, a_y, k, height): x's foot on the ground along the solid's generator through it is
        (a_x + k·t, a_y) for the point x + t·(1, 0, 0), relative to the centre; None beyond its height."""
        o = sheet_xyz(frame, self.centre)
        if self.apex is not None:
            s = sheet_xyz(frame, self.apex)
            if not 0 <= x[2] < s[2]:
                return None
            k = s[2] / (s[2] - x[2])
            return (s[0] + (x[0] - s[0]) * k - o[0], s[1] + (x[1] - s[1]) * k - o[1], k, s[2])
        assert self.top is not None
        t = sheet_xyz(frame, self.top)
        gx, gy, gz = t[0] - o[0], t[1] - o[1], t[2]
        if not 0 <= x[2] <= gz:
            return None
        return (x[0] - gx * x[2] / gz - o[0], x[1] - gy * x[2] / gz - o[1], 1.0, gz)

    def contains(self, frame: MongeFrame, P: Proj) -> bool:
        """Whether P lies strictly inside."""
        foot = self._foot(frame, sheet_xyz(frame, P))
        if foot is None:
            return False
        a, b, _, _ = foot
        return a * a + b * b < self.radius**2 * (1 - 1e-9)

    def hides(self, frame: MongeFrame, P: Proj) -> bool:
        """Whether the solid lies in front of P (the elevation's viewer looks along −X)."""
        foot = self._foot(frame, sheet_xyz(frame, P))
        if foot is None:
            return False
        run = _disk_run(foot[0], foot[1], foot[2], self.radius)
        return run is not None and run[1] > 1e-7 * max(1.0, self.radius)
