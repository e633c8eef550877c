"""Random well-conditioned ``cylinders-intersection`` data that fit an A3 sheet at 1:1: the
horizontal cylinder passing through the vertical one (penetrating it, or cutting its side), or the
vertical one through the horizontal one; the two cylinders' limiting planes kept apart (no double
point), and one to four listed planes well inside the depths where the curve lies."""

from __future__ import annotations

import random
from typing import Any

from drafting.core.errors import GeometryError, UserError

CASES = ("through 1", "side", "through 2")


def _draw(rng: random.Random) -> dict[str, Any] | None:
    case = rng.choice(CASES)
    r1 = rng.uniform(16.0, 28.0)
    if case == "through 1":  # ② thinner, inside ①'s depths
        r2 = rng.uniform(0.35, 0.7) * r1
        off = rng.uniform(-1.0, 1.0) * (r1 - r2 - 3.0)
    elif case == "side":  # ② across ①'s side: one loop
        r2 = rng.uniform(0.4, 0.9) * r1
        off = rng.choice((-1, 1)) * rng.uniform(r1 - r2 + 3.0, r1 + r2 - 4.0)
    else:  # ① thinner, inside ②'s depths
        r2 = rng.uniform(1.15, 1.5) * r1
        off = rng.uniform(-1.0, 1.0) * (r2 - r1 - 3.0)
    x1 = rng.uniform(r1 + 4.0, r1 + 12.0)
    x2 = x1 + off
    if x2 <= r2 + 2.0:
        return None
    lo, hi = max(x1 - r1, x2 - r2), min(x1 + r1, x2 + r2)
    if hi - lo < 6.0 or min(abs((x1 - r1) - (x2 - r2)), abs((x1 + r1) - (x2 + r2))) < 2.0:
        return None
    h1 = rng.uniform(2 * r2 + 12.0, 2 * r2 + 30.0)
    z2 = rng.uniform(r2 + 5.0, h1 - r2 - 5.0)
    y1 = rng.uniform(r1 + 6.0, r1 + 20.0)
    y2 = (y1 - r1 - rng.uniform(5.0, 14.0), y1 + r1 + rng.uniform(5.0, 14.0))
    margin = 0.1 * (hi - lo)
    planes = tuple(sorted(rng.uniform(lo + margin, hi - margin) for _ in range(rng.randint(1, 4))))
    return {
        "O1": (x1, y1),
        "r1": r1,
        "h1": h1,
        "O2": (x2, z2),
        "r2": r2,
        "Y2": y2,
        "planes": planes,
        "divisions": rng.choice((8, 12, 16)),
    }


def sample(rng: random.Random) -> dict[str, Any]:
    """Valid, well-conditioned values that fit A3 at 1:1; see the module docstring."""
    from constructions.cylinders_intersection import CYLINDERS_INTERSECTION
    from constructions.cylinders_intersection.validate import validate
    from drafting.sheet import Scale

    for _ in range(500):
        values = _draw(rng)
        if values is None:
            continue
        try:
            validate(values)
            CYLINDERS_INTERSECTION.place(values, scale=Scale(1.0, "1:1"))
        except (UserError, GeometryError):
            continue
        return values
    raise RuntimeError("no well-conditioned cylinders-intersection values in 500 draws")
