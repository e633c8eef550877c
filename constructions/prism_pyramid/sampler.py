"""Random well-conditioned given data for ``prism-pyramid-intersection`` (worksheets, property tests)."""

from __future__ import annotations

import math
import random
from typing import Any

from constructions.prism_pyramid.analytic import crossing, points3
from constructions.prism_pyramid.topology import BASE_EDGES, FACES, LATERAL, VERTICALS, WALLS
from drafting.core.errors import ParamError

#: how far (in fractions of a segment) a crossing must stay from a segment's ends, and (model
#: units) a prism edge from a face's outline in the plan
MARGIN = 0.08
CLEAR = 3.0


def _general(values: dict[str, Any]) -> bool:
    """No crossing near an end of either segment, no prism vertex near a face's outline."""
    P = points3(values)
    xy = {k: (v[0], v[1]) for k, v in P.items()}
    for edge in (*LATERAL, *BASE_EDGES):
        for wall in WALLS:
            c = crossing(xy[edge[0]], xy[edge[1]], xy[wall[0]], xy[wall[1]])
            if c is None:
                return False
            for t in c:
                if -MARGIN < t < MARGIN or 1 - MARGIN < t < 1 + MARGIN:
                    return False
    for vert in VERTICALS:
        for face in FACES:
            for a, b in (("V", face[1]), (face[1], face[2]), (face[2], "V")):
                (ax, ay), (bx, by), (px, py) = xy[a], xy[b], xy[vert]
                dist = abs((bx - ax) * (py - ay) - (by - ay) * (px - ax)) / math.hypot(bx - ax, by - ay)
                if dist < CLEAR:
                    return False
    return True


def _pt(rng: random.Random, x: tuple[float, float], y: tuple[float, float]) -> tuple[float, float]:
    return (round(rng.uniform(*x), 1), round(rng.uniform(*y), 1))


def sample(rng: random.Random) -> dict[str, Any]:
    """A pyramid on a triangle in X 5–65, Y 0–110 with its apex 40–75 high, a prism on a triangle
    about a point near the pyramid's outline, 10 taller than the apex; in general position, with
    at least three points on the penetration line; the drawing fits A3 at 1:1."""
    from constructions.prism_pyramid import PRISM_PYRAMID

    while True:
        A, B, C = _pt(rng, (5, 30), (0, 40)), _pt(rng, (40, 65), (20, 60)), _pt(rng, (5, 35), (70, 110))
        V = (round(rng.uniform(20, 45), 1), round(rng.uniform(35, 75), 1), round(rng.uniform(40, 75), 1))
        cx, cy = rng.uniform(15, 50), rng.uniform(40, 110)
        r = rng.uniform(15, 30)
        a0 = rng.uniform(0, 2 * math.pi)
        D, E, F = (
            (
                round(cx + r * math.cos(a0 + k * 2.1 + rng.uniform(-0.3, 0.3)), 1),
                round(cy + r * math.sin(a0 + k * 2.1), 1),
            )
            for k in range(3)
        )
        values = {"V": V, "A": A, "B": B, "C": C, "D": D, "E": E, "F": F, "k": round(V[2] + 10, 1)}
        if min(x for p in (D, E, F) for x in p[:1]) < 3:
            continue
        try:
            PRISM_PYRAMID.validate(values)
        except ParamError:
            continue
        if not _general(values):
            continue
        if PRISM_PYRAMID.solve(values)["count"] < 3:  # type: ignore[misc]
            continue
        if PRISM_PYRAMID.fits(values):
            return values
