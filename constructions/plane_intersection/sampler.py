"""Random well-conditioned given data for ``plane-intersection`` (worksheets, property tests)."""

from __future__ import annotations

import math
import random
from typing import Any

from constructions.piercing_point.validate import cross, norm, sub, triangle_normal
from constructions.plane_intersection.validate import crossings
from constructions.sampling import good_triangle, point, profile_edge


def sample(rng: random.Random) -> dict[str, Any]:
    """Two triangles in the first quadrant (X 5–60, Y 0–110, Z 5–70), each seen well in both
    views, whose planes meet at 25° or more, no edge within 12° of a profile plane, crossing
    each other: two edges pierce the other triangle, at 0.1–0.9 of their length and with
    barycentric coordinates ≥ 0.08 in it, M and N at least 15 apart. The drawing fits A3 at 1:1."""
    while True:
        v = {k: point(rng) for k in "ABCDEF"}
        if not (good_triangle(v["A"], v["B"], v["C"]) and good_triangle(v["D"], v["E"], v["F"])):
            continue
        n1, n2 = triangle_normal(v["A"], v["B"], v["C"]), triangle_normal(v["D"], v["E"], v["F"])
        if norm(cross(n1, n2)) < math.sin(math.radians(25)) * norm(n1) * norm(n2):
            continue
        if profile_edge(v["A"], v["B"], v["C"]) or profile_edge(v["D"], v["E"], v["F"]):
            continue
        found = crossings(v)
        if len(found) != 2 or any(not 0.1 <= t <= 0.9 or min(b) < 0.08 for _, t, b in found):
            continue
        ends = []
        for edge, t, _ in found:
            p, q = v[edge[0]], v[edge[1]]
            ends.append(tuple(p[k] + t * (q[k] - p[k]) for k in range(3)))
        if norm(sub(ends[1], ends[0])) < 15:  # type: ignore[arg-type]
            continue
        return v
