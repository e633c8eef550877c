"""Random well-conditioned configurations of ``point-plane-distance`` (worksheets, property tests).

The triangle is fat, its plane at least 15° from every principal plane and from being parallel
to the ground line, P at least 10 units off it, every point — F too — in the first dihedral, and
the whole construction, construction lines and all, fits A3 at 1:1.
"""

from __future__ import annotations

import math
import random
from typing import Any

from drafting.core import vec3 as v

MIN_TILT = math.sin(math.radians(15))


def _point(rng: random.Random) -> tuple[float, float, float]:
    return (round(rng.uniform(5, 60), 1), round(rng.uniform(-60, 45), 1), round(rng.uniform(5, 55), 1))


def sample(rng: random.Random) -> dict[str, Any]:
    """Valid values: A, B, C, P (see the module docstring); rejects and redraws internally."""
    while True:
        A, B, C, P = (_point(rng) for _ in range(4))
        n = v.cross(v.sub(B, A), v.sub(C, A))
        sides = [v.norm(v.sub(B, A)), v.norm(v.sub(C, A)), v.norm(v.sub(C, B))]
        if min(sides) < 25 or v.norm(n) < 0.35 * max(sides) ** 2:
            continue
        n = v.unit(n)
        if max(abs(c) for c in n) > math.sqrt(1 - MIN_TILT**2) or abs(n[1]) < MIN_TILT:
            continue  # near a principal plane, or near a plane parallel to the ground line
        s = v.dot(v.sub(P, A), n)
        if abs(s) < 10:
            continue
        F = v.sub(P, v.mul(s, n))
        if not (2 <= F[0] <= 65 and -65 <= F[1] <= 50 and 2 <= F[2] <= 60):
            continue
        values = {"A": A, "B": B, "C": C, "P": P}
        if fits(values):
            return values


def fits(values: dict[str, Any]) -> bool:
    """Whether the whole construction (its construction lines too) draws at 1:1 on A3."""
    from constructions.point_plane_distance import POINT_PLANE_DISTANCE
    from drafting.core.errors import UserError
    from drafting.sheet import parse_scale

    try:
        POINT_PLANE_DISTANCE.place(values, scale=parse_scale("1:1"))
    except UserError:
        return False
    return True
