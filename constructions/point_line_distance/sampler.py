"""Random well-conditioned configurations of ``point-line-distance`` (worksheets, property tests).

AB is at least 40 units long, at least 15° from being vertical, perpendicular to V or a profile
line; P is at least 10 units off AB, with its projections at least 5 units off A′B′ and A″B″ (so
that h and f cut the projecting plane through AB apart); F lies between A and B, every point in
the first dihedral; and the whole construction fits A3 at 1:1.
"""

from __future__ import annotations

import math
import random
from typing import Any

from drafting.core import vec3 as v

MIN = math.sin(math.radians(15))


def _point(rng: random.Random) -> tuple[float, float, float]:
    return (round(rng.uniform(5, 60), 1), round(rng.uniform(-60, 50), 1), round(rng.uniform(5, 55), 1))


def _off(p: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    """The distance of the 2D point p from the line ab."""
    ux, uy = b[0] - a[0], b[1] - a[1]
    return abs((p[0] - a[0]) * uy - (p[1] - a[1]) * ux) / math.hypot(ux, uy)


def sample(rng: random.Random) -> dict[str, Any]:
    """Valid values: A, B, P (see the module docstring); rejects and redraws internally."""
    while True:
        A, B, P = (_point(rng) for _ in range(3))
        u = v.sub(B, A)
        L = v.norm(u)
        if L < 40:
            continue
        X, Y, Z = (c / L for c in u)
        if math.hypot(X, Y) < MIN or math.hypot(Y, Z) < MIN or abs(Y) < MIN:
            continue
        t = v.dot(v.sub(P, A), u) / L**2
        F = v.add(A, v.mul(t, u))
        if not 0.15 <= t <= 0.85 or v.norm(v.sub(P, F)) < 10:
            continue
        if (
            _off((P[0], P[1]), (A[0], A[1]), (B[0], B[1])) < 5
            or _off((P[1], P[2]), (A[1], A[2]), (B[1], B[2])) < 5
        ):
            continue
        values = {"A": A, "B": B, "P": P}
        if fits(values):
            return values


def fits(values: dict[str, Any]) -> bool:
    """Whether the whole construction (its construction lines too) draws at 1:1 on A3."""
    from constructions.point_line_distance import POINT_LINE_DISTANCE
    from drafting.core.errors import UserError
    from drafting.sheet import parse_scale

    try:
        POINT_LINE_DISTANCE.place(values, scale=parse_scale("1:1"))
    except UserError:
        return False
    return True
