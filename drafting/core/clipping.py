"""Clipping: the parts of lines and curves inside a rectangle or a convex polygon, in sheet mm.

One module for every cut the kernel makes, as ezdxf keeps its own in ``ezdxf/math/clipping.py``:

- against an axis-aligned :class:`~drafting.sheet.Rect` (the drawing area, a photograph frame):
  :func:`clip_segment` (Liang–Barsky), :func:`clip_line` (an infinite line or a ray, by the same
  parametric test), :func:`clip_circle` (the whole circle or its arcs between the crossings);
- against a convex polygon (the footprint of a photograph frame on the map):
  :func:`inside_convex`, :func:`ray_exit` (where a ray from a point inside leaves it) and
  :func:`clip_ellipse` (the ellipse, or polylines through its points inside).

Each returns new values and draws nothing; a caller that draws the result records it with its
:class:`~drafting.tools.instruments.Drafter`. Plain Python: no shapely (the kernel does not import it).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from drafting.core.boxes import Rect
from drafting.core.errors import NoIntersection, Parallel
from drafting.core.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Ray, Segment, intersect_lines

# --- against a rectangle -------------------------------------------------------------------------


def _liang_barsky(
    x0: float, y0: float, dx: float, dy: float, r: Rect, t0: float, t1: float
) -> tuple[float, float] | None:
    """The parameter range [t0, t1] of the points ``(x0, y0) + t·(dx, dy)`` inside ``r``, or ``None``."""
    for p, q in ((-dx, x0 - r.x), (dx, r.right - x0), (-dy, y0 - r.y), (dy, r.bottom - y0)):
        if p == 0:
            if q < 0:
                return None
            continue
        t = q / p
        if p < 0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
        if t0 > t1:
            return None
    return t0, t1


def clip_segment(seg: Segment, r: Rect) -> Segment | None:
    """The part of ``seg`` inside the rectangle (Liang–Barsky), or ``None``; ``seg`` itself when
    it lies wholly inside."""
    x0, y0, dx, dy = seg.p.x, seg.p.y, seg.q.x - seg.p.x, seg.q.y - seg.p.y
    ts = _liang_barsky(x0, y0, dx, dy, r, 0.0, 1.0)
    if ts is None:
        return None
    t0, t1 = ts
    if t0 == 0.0 and t1 == 1.0:
        return seg
    view = seg.view
    return Segment(Point(x0 + t0 * dx, y0 + t0 * dy, view), Point(x0 + t1 * dx, y0 + t1 * dy, view))


def clip_line(shape: Line | Ray, area: Rect) -> Segment | None:
    """The part of an infinite line (or a ray) inside ``area``, as a segment directed as the line
    (p → q, or from the ray's origin); ``None`` if it misses the area or only touches a corner."""
    if isinstance(shape, Ray):
        p, q, t_min = shape.origin, shape.through, 0.0
    else:
        p, q, t_min = shape.p, shape.q, -math.inf
    dx, dy = q.x - p.x, q.y - p.y
    n = math.hypot(dx, dy)
    if n == 0:
        return None
    ux, uy = dx / n, dy / n
    ts = _liang_barsky(p.x, p.y, ux, uy, area, t_min, math.inf)
    if ts is None or not ts[1] > ts[0]:
        return None
    t0, t1 = ts
    return Segment(Point(p.x + t0 * ux, p.y + t0 * uy, p.view), Point(p.x + t1 * ux, p.y + t1 * uy, p.view))


def clip_circle(center: Point, r: float, rect: Rect) -> list[Circle | Arc]:
    """The parts of the circle inside ``rect``: the whole circle, or the arcs between its
    crossings with the edges (sheet-counter-clockwise); none if it lies outside."""
    x0, y0, x1, y1 = rect.x, rect.y, rect.right, rect.bottom
    if center.x - r >= x0 and center.x + r <= x1 and center.y - r >= y0 and center.y + r <= y1:
        return [Circle(center, r)]
    angles: list[float] = []
    for x in (x0, x1):
        dx = x - center.x
        if abs(dx) < r:
            dy = math.sqrt(r * r - dx * dx)
            angles += [math.degrees(math.atan2(-s * dy, dx)) for s in (1, -1)]
    for y in (y0, y1):
        dy = y - center.y
        if abs(dy) < r:
            dx = math.sqrt(r * r - dy * dy)
            angles += [math.degrees(math.atan2(-dy, s * dx)) for s in (1, -1)]
    angles = sorted(a % 360.0 for a in angles)
    out: list[Circle | Arc] = []
    for i, a in enumerate(angles):
        b = angles[(i + 1) % len(angles)] + (360.0 if i + 1 == len(angles) else 0.0)
        mid = math.radians((a + b) / 2)
        mx, my = center.x + r * math.cos(mid), center.y - r * math.sin(mid)
        if x0 <= mx <= x1 and y0 <= my <= y1 and b - a > 1e-6:
            out.append(Arc(center, r, a, b - a))
    return out


# --- against a convex polygon ----------------------------------------------------------------------


def polygon_edges(corners: Sequence[Point]) -> list[Segment]:
    """The edges of the closed polygon ``corners``, each from a corner to the next."""
    return [Segment(corners[i], corners[(i + 1) % len(corners)]) for i in range(len(corners))]


def inside_convex(corners: Sequence[Point], p: Point) -> bool:
    """Whether ``p`` lies inside the convex polygon ``corners`` or on its boundary (either
    orientation)."""
    return _inside_xy(corners, p.x, p.y)


def _inside_xy(corners: Sequence[Point], x: float, y: float) -> bool:
    pos = neg = False
    n = len(corners)
    for i in range(n):
        a, b = corners[i], corners[(i + 1) % n]
        s = (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x)
        pos, neg = pos or s > 0, neg or s < 0
    return not (pos and neg)


def ray_exit(vertex: Point, toward: Point, edges: Sequence[Segment]) -> Point:
    """Where the ray from ``vertex`` through ``toward`` leaves a convex polygon around ``vertex``,
    given by its ``edges`` (:func:`polygon_edges`); :class:`NoIntersection` if it meets none."""
    ray = Line(vertex, toward)
    best: tuple[float, Point] | None = None
    for e in edges:
        try:
            p = intersect_lines(ray, e.line)
        except Parallel:
            continue
        t = ray.param(p)
        u = e.line.param(p)
        if t > 1e-9 and -1e-9 <= u <= e.length + 1e-9 and (best is None or t < best[0]):
            best = (t, p)
    if best is None:
        raise NoIntersection(
            f"the ray from {vertex} through {toward} leaves no edge of the polygon: is the vertex inside it?"
        )
    return best[1]


def clip_ellipse(ell: Ellipse, corners: Sequence[Point], samples: int = 360) -> list[Ellipse | Polyline]:
    """The parts of an ellipse inside the convex polygon ``corners``: the ellipse itself when all
    of its ``samples`` points lie inside, none when none does, else polylines through its points
    inside, each ended on the boundary (found by bisection on the ellipse's parameter)."""
    ts = [2 * math.pi * i / samples for i in range(samples)]
    (ux, uy), (vx, vy) = ell.u, ell.v
    cx, cy = ell.center.x, ell.center.y
    inside = [
        _inside_xy(
            corners, cx + math.cos(t) * ux + math.sin(t) * vx, cy + math.cos(t) * uy + math.sin(t) * vy
        )
        for t in ts
    ]
    if all(inside):
        return [ell]
    if not any(inside):
        return []

    def crossing(t_in: float, t_out: float) -> Point:
        for _ in range(50):
            mid = (t_in + t_out) / 2
            if inside_convex(corners, ell.at(mid)):
                t_in = mid
            else:
                t_out = mid
        return ell.at(t_in)

    k0 = next(i for i in range(samples) if inside[i] and not inside[i - 1])  # a run's first sample
    runs: list[list[Point]] = []
    step = 2 * math.pi / samples
    for j in range(samples):
        i = (k0 + j) % samples
        t = ts[i] + (2 * math.pi if i < k0 else 0.0)
        if inside[i]:
            if not inside[i - 1]:
                runs.append([crossing(t, t - step)])
            runs[-1].append(ell.at(t))
            if not inside[(i + 1) % samples]:
                runs[-1].append(crossing(t, t + step))
    return [Polyline(tuple(r)) for r in runs if len(r) >= 2]
