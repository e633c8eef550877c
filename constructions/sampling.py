"""What the samplers of the triangle problems share: a given point drawn in the first quadrant
and the tests that a triangle is well seen in both views (worksheets and property tests want
data a student can draw at 1:1 on A3)."""

from __future__ import annotations

import math
import random

from constructions.piercing_point.validate import cross, norm, sub


def point(rng: random.Random) -> tuple[float, float, float]:
    return (round(rng.uniform(5, 60), 1), round(rng.uniform(0, 110), 1), round(rng.uniform(5, 70), 1))


def good_triangle(A: tuple[float, ...], B: tuple[float, ...], C: tuple[float, ...]) -> bool:
    """Sides ≥ 35, angles ≥ 25°, in plan and elevation too (no view sees it nearly edge-on)."""
    for drop in (None, 2, 0):  # in space, in the plan (no Z), in the elevation (no X)
        P = [tuple(0.0 if k == drop else v[k] for k in range(3)) for v in (A, B, C)]
        sides = [norm(sub(P[(i + 1) % 3], P[i])) for i in range(3)]  # type: ignore[arg-type]
        if min(sides) < (35 if drop is None else 20):
            return False
        for i in range(3):
            a, b, c = P[i], P[(i + 1) % 3], P[(i + 2) % 3]
            u, v = sub(b, a), sub(c, a)  # type: ignore[arg-type]
            sin = norm(cross(u, v)) / (norm(u) * norm(v))
            if math.degrees(math.asin(min(1.0, sin))) < (25 if drop is None else 15):
                return False
    return True


def profile_edge(*pts: tuple[float, float, float]) -> bool:
    """Whether an edge of the polygon runs within 12° of a profile plane (Y = const): recall lines
    could not carry its points between the views."""
    for k in range(len(pts)):
        e = sub(pts[(k + 1) % len(pts)], pts[k])
        if abs(e[1]) < math.sin(math.radians(12)) * norm(e):
            return True
    return False
