"""Random well-conditioned given data for ``piercing-point`` (worksheets, property tests)."""

from __future__ import annotations

import math
import random
from typing import Any

from constructions.piercing_point.validate import cross, dot, norm, sub, triangle_normal


def _point(rng: random.Random) -> tuple[float, float, float]:
    return (round(rng.uniform(5, 60), 1), round(rng.uniform(0, 110), 1), round(rng.uniform(5, 70), 1))


def _good_triangle(A: tuple[float, ...], B: tuple[float, ...], C: tuple[float, ...]) -> bool:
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


def _profile_edge(*pts: tuple[float, float, float]) -> bool:
    """Whether an edge of the polygon runs within 12° of a profile plane (Y = const): recall lines
    could not carry its points between the views."""
    for k in range(len(pts)):
        e = sub(pts[(k + 1) % len(pts)], pts[k])
        if abs(e[1]) < math.sin(math.radians(12)) * norm(e):
            return True
    return False


def sample(rng: random.Random) -> dict[str, Any]:
    """A triangle in the first quadrant (X 5–60, Y 0–110, Z 5–70) seen well in both views, its
    edges 12° or more off the profile planes, and a
    line DE of length ≥ 50 at 20° or more to its plane, 15° or more off the profile planes,
    piercing the plane inside the triangle (barycentric coordinates ≥ 0.1) between D and E
    (0.2 ≤ t ≤ 0.8): the drawing fits A3 at 1:1."""
    while True:
        A, B, C = _point(rng), _point(rng), _point(rng)
        if not _good_triangle(A, B, C) or _profile_edge(A, B, C):
            continue
        n = triangle_normal(A, B, C)
        D, E = _point(rng), _point(rng)
        de = sub(E, D)
        if norm(de) < 50 or abs(de[1]) < math.sin(math.radians(15)) * norm(de):
            continue
        if math.hypot(de[0], de[1]) < 10 or math.hypot(de[1], de[2]) < 10:
            continue
        s = abs(dot(n, de)) / (norm(n) * norm(de))
        if s < math.sin(math.radians(20)):
            continue
        t = dot(sub(A, D), n) / dot(de, n)
        if not 0.2 <= t <= 0.8:
            continue
        I = tuple(D[k] + t * de[k] for k in range(3))
        # barycentric coordinates of I in ABC, by areas
        total = norm(n)
        bary = [
            dot(triangle_normal(I, B, C), n) / (total * total),  # type: ignore[arg-type]
            dot(triangle_normal(A, I, C), n) / (total * total),  # type: ignore[arg-type]
            dot(triangle_normal(A, B, I), n) / (total * total),  # type: ignore[arg-type]
        ]
        if min(bary) < 0.1:
            continue
        return {"A": A, "B": B, "C": C, "D": D, "E": E}
