"""Random well-conditioned given data for ``true-shape`` (worksheets, property tests)."""

from __future__ import annotations

import math
import random
from typing import Any

from constructions.piercing_point.validate import norm, triangle_normal
from constructions.sampling import good_triangle, point, profile_edge


def sample(rng: random.Random) -> dict[str, Any]:
    """A triangle in the first quadrant (X 5–60, Y 0–110, Z 5–70), sides ≥ 35 and angles ≥ 25°,
    seen well in both views, its edges 12° or more off the profile planes and its plane 15° or
    more off H and V: the drawing fits A3 at 1:1."""
    while True:
        A, B, C = point(rng), point(rng), point(rng)
        if not good_triangle(A, B, C) or profile_edge(A, B, C):
            continue
        n = triangle_normal(A, B, C)
        sin15 = math.sin(math.radians(15))
        if math.hypot(n[0], n[1]) < sin15 * norm(n) or math.hypot(n[1], n[2]) < sin15 * norm(n):
            continue
        return {"A": A, "B": B, "C": C}
