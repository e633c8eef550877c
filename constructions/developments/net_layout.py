"""Where the net's attached faces go: a look at the sheet before they are drawn (nothing here is
drafted or read; the faces themselves are copied with the compass in :mod:`.net`).

The base and the cut face can hang off any side (a polygon) or touch any point (a circle, a
curve) of the development's base line and cut line. The draughtsman picks the place that keeps
the net compact: the face, with room for its tabs, must not lie on the lateral surface, on the
other face or left of where the development begins (the views are there), and of the places
left the one that adds least to the drawing's width, then to its extent, wins (ties: the one
nearest the middle).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

from drafting.core.geometry import Point
from drafting.dg.visibility import inside_many

__all__ = ["choose", "circle_at", "placed_copy"]

Vec = tuple[float, float]


def _unit(x: float, y: float) -> Vec:
    n = math.hypot(x, y)
    return (x / n, y / n)


def placed_copy(
    p: Point, e: Vec, src_p: Point, src_e: Vec, pts: Sequence[Point], inner: Point
) -> list[Point]:
    """Where the copy of ``pts`` lands when src_p goes to p and the direction ``src_e`` to ``e``,
    the copy on the side of that line away from ``inner`` (the source lying on one side of it)."""
    ex, ey = _unit(*e)
    sx, sy = _unit(*src_e)
    nx, ny = -ey, ex
    if (inner.x - p.x) * nx + (inner.y - p.y) * ny > 0:
        nx, ny = -nx, -ny
    out = []
    for v in pts:
        dx, dy = v.x - src_p.x, v.y - src_p.y
        u, w = dx * sx + dy * sy, abs(dx * sy - dy * sx)
        out.append(Point(p.x + u * ex + w * nx, p.y + u * ey + w * ny, p.view))
    return out


def circle_at(at: Point, away_from: Point, radius: float, samples: int = 48) -> list[Point]:
    """The circle of ``radius`` touching at ``at`` on the side away from ``away_from`` (its centre
    on the line from away_from through at), as points from the point of contact round."""
    ux, uy = _unit(at.x - away_from.x, at.y - away_from.y)
    cx, cy = at.x + radius * ux, at.y + radius * uy
    t0 = math.atan2(-uy, -ux)  # the point of contact first
    return [
        Point(
            cx + radius * math.cos(t0 + 2 * math.pi * j / samples),
            cy + radius * math.sin(t0 + 2 * math.pi * j / samples),
            at.view,
        )
        for j in range(samples)
    ]


def _shrunk(poly: Sequence[Point], by: float = 0.05) -> list[Point]:
    """The polygon's points moved ``by`` towards its centroid (keeps points on a shared edge or
    corner off it)."""
    cx = sum(p.x for p in poly) / len(poly)
    cy = sum(p.y for p in poly) / len(poly)
    out = []
    for p in poly:
        d = math.hypot(p.x - cx, p.y - cy)
        f = (d - by) / d if d > by else 0.0
        out.append(Point(cx + f * (p.x - cx), cy + f * (p.y - cy), p.view))
    return out


def _tab_probes(piece: Sequence[Point], hinge: Sequence[int], room: float) -> list[Point]:
    """Points of the piece and of the tabs on its free sides (a polygon's: every side but the
    hinge; ``room`` wide), where the piece would lie on something else."""
    n = len(piece)
    inner = _shrunk(piece, 0.05)
    probes = [q for i, q in enumerate(inner) if i not in hinge]
    if room <= 0:
        return probes
    cx, cy = sum(p.x for p in piece) / n, sum(p.y for p in piece) / n
    for i in range(n):
        if i in hinge and (i + 1) % n in hinge:
            continue
        a, b = piece[i], piece[(i + 1) % n]
        ux, uy = _unit(b.x - a.x, b.y - a.y)
        nx, ny = -uy, ux
        if (cx - a.x) * nx + (cy - a.y) * ny > 0:
            nx, ny = -nx, -ny
        for t in (0.3, 0.5, 0.7):
            x, y = a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)
            probes += [Point(x + f * room * nx, y + f * room * ny, a.view) for f in (0.5, 1.0)]
    return probes


def _clash(
    piece: Sequence[Point], hinge: Sequence[int], obstacles: Sequence[Sequence[Point]], room: float
) -> bool:
    """Whether the piece (with its tabs, ``room`` wide) lies on one of the obstacles, or one of
    them on it."""
    probes = _tab_probes(piece, hinge, room)
    small = _shrunk(piece, 0.05)
    for ob in obstacles:
        if any(inside_many(probes, ob)):
            return True
        if any(inside_many(_shrunk(ob, 0.05), small)):
            return True
    return False


def choose(
    candidates: Sequence[int],
    piece: Callable[[int], tuple[list[Point], tuple[int, ...]]],
    obstacles: Sequence[Sequence[Point]],
    drawn: Sequence[Point],
    x_left: float,
    middle: float,
    room: float,
) -> int | None:
    """The candidate whose piece (its points, and the indices of those on the hinge or the point
    of contact) clears the obstacles (with ``room``) and ``x_left`` and adds
    least to the extent of ``drawn``: to its width first (the drawing shares the sheet's width
    with the results table and the title block), then to the area of its bounding box (to the
    millimetre); ties go to the one nearest ``middle``. ``None`` when none clears."""
    x0, x1 = min(p.x for p in drawn), max(p.x for p in drawn)
    y0, y1 = min(p.y for p in drawn), max(p.y for p in drawn)
    best: tuple[float, float, float, int] | None = None
    for c in candidates:
        pts, hinge = piece(c)
        if min(p.x for p in pts) - room < x_left or _clash(pts, hinge, obstacles, room):
            continue
        w = max(x1, max(p.x for p in pts) + room) - min(x0, min(p.x for p in pts) - room)
        h = max(y1, max(p.y for p in pts) + room) - min(y0, min(p.y for p in pts) - room)
        key = (round(w, 0), round(w * h, 0), abs(c - middle), c)
        if best is None or key < best:
            best = key
    return None if best is None else best[-1]
