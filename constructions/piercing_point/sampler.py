"""Random well-conditioned given data for ``piercing-point`` (worksheets, property tests)."""

from __future__ import annotations

import math
import random
from typing import Any

from constructions.piercing_point.validate import dot, norm, sub, triangle_normal
from constructions.sampling import good_triangle, point, profile_edge


def sample(rng: random.Random) -> dict[str, Any]:
    """A triangle in the first quadrant (X 5–60, Y 0–110, Z 5–70) seen well in both views, its
    edges 12° or more off the profile planes, and a
    line DE of length ≥ 50 at 20° or more to its plane, 15° or more off the profile planes,
    piercing the plane inside the triangle (barycentric coordinates ≥ 0.1) between D and E
    (0.2 ≤ t ≤ 0.8): the drawing fits A3 at 1:1."""
    while True:
        A, B, C = point(rng), point(rng), point(rng)
        if not good_triangle(A, B, C) or profile_edge(A, B, C):
            continue
        n = triangle_normal(A, B, C)
        D, E = point(rng), point(rng)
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
