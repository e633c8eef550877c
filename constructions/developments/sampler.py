"""Random well-conditioned data for the developments (worksheets, property tests): a solid of a
size that keeps its development on an A3 sheet at 1:1, and α through two chosen cut points on
the contour edges (generators) of the elevation, rising or falling, clear of the base and the top
(apex), never near horizontal. Values that fail validation or do not fit A3 at 1:1 are drawn
again."""

from __future__ import annotations

import random
from typing import Any

from drafting.errors import GeometryError, UserError


def _draw(rng: random.Random, solid: str) -> dict[str, Any] | None:
    apex = solid in ("pyramid", "cone")
    curved = solid in ("cylinder", "cone")
    r = round(rng.uniform(18.0, 30.0) if apex else rng.uniform(14.0, 24.0), 1)
    h = round(rng.uniform(max(55.0, 1.6 * r), 90.0), 1)
    o = (round(rng.uniform(r + 5.0, r + 25.0), 1), round(rng.uniform(0.0, 50.0), 1))
    n = rng.choice((8, 12, 16)) if curved else rng.randint(3, 8)
    y_l, y_r = o[1] - r, o[1] + r
    if apex:
        t_l, t_r = rng.uniform(0.12, 0.6), rng.uniform(0.12, 0.6)
        p1, p2 = (y_l + t_l * r, t_l * h), (y_r - t_r * r, t_r * h)
    else:
        p1, p2 = (y_l, rng.uniform(0.12, 0.85) * h), (y_r, rng.uniform(0.12, 0.85) * h)
    k = (p2[1] - p1[1]) / (p2[0] - p1[0])
    if abs(k) < 0.2:
        return None
    m = round(p1[0] - p1[1] / k, 1)
    vy = round(max(p1[0], p2[0]) + 15.0 if k > 0 else min(p1[0], p2[0]) - 15.0, 1)
    vz = round(k * (vy - m), 1)
    return {"O": o, "r": r, "H": h, "n": n, "M": m, "V": (vy, vz)}


def sample(rng: random.Random, solid: str) -> dict[str, Any]:
    """Valid, well-conditioned values for ``development-SOLID`` that fit A3 at 1:1."""
    from constructions.developments import CONSTRUCTIONS
    from constructions.developments.validate import validate
    from drafting.sheet import Scale

    c = next(x for x in CONSTRUCTIONS if x.name == f"development-{solid}")
    for _ in range(500):
        values = _draw(rng, solid)
        if values is None:
            continue
        try:
            validate(values, solid)
            c.place(values, scale=Scale(1.0, "1:1"))
        except (UserError, GeometryError):
            continue
        return values
    raise RuntimeError(f"no well-conditioned development-{solid} values in 500 draws")


def sample_prism(rng: random.Random) -> dict[str, Any]:
    return sample(rng, "prism")


def sample_pyramid(rng: random.Random) -> dict[str, Any]:
    return sample(rng, "pyramid")


def sample_cylinder(rng: random.Random) -> dict[str, Any]:
    return sample(rng, "cylinder")


def sample_cone(rng: random.Random) -> dict[str, Any]:
    return sample(rng, "cone")
