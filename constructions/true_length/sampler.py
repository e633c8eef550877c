"""Random well-conditioned given data for ``true-length`` (worksheets, property tests)."""

from __future__ import annotations

import math
import random
from typing import Any


def sample(rng: random.Random) -> dict[str, Any]:
    """A and B in the first quadrant (X 5–55, Y 0–90, Z 5–65), |AB| ≥ 40, plan and elevation
    each at least 15 long, AB's angles with H and V under 75°: the drawing fits A3 at 1:1."""
    while True:
        A = (round(rng.uniform(5, 55), 1), round(rng.uniform(0, 90), 1), round(rng.uniform(5, 65), 1))
        B = (round(rng.uniform(5, 55), 1), round(rng.uniform(0, 90), 1), round(rng.uniform(5, 65), 1))
        dX, dY, dZ = (b - a for a, b in zip(A, B, strict=True))
        length = math.sqrt(dX * dX + dY * dY + dZ * dZ)
        plan, elevation = math.hypot(dX, dY), math.hypot(dY, dZ)
        if length < 40 or plan < 15 or elevation < 15:
            continue
        if math.degrees(math.atan2(abs(dZ), plan)) > 75 or math.degrees(math.atan2(abs(dX), elevation)) > 75:
            continue
        return {"A": A, "B": B}
