"""Random well-conditioned data for the developments (worksheets, property tests): a solid of a
size that keeps its development on an A3 sheet at 1:1 with a column free at the right for a
worksheet's tables, and α through a point of its axis, half
of them ⊥ V, the others turned 20°–55° from it, rising either way, clear of the base and the
top (apex), never near horizontal. Values that fail validation or do not fit A3 at 1:1 are drawn
again."""

from __future__ import annotations

import math
import random
from typing import Any

from drafting.core.errors import GeometryError, UserError

#: the width (mm) the drawing leaves free at the right of the A3 sheet at 1:1: a worksheet's data,
#: answers and task in one column beside it (the data and answers tables, then the task's text)
COLUMN = 160.0


def _draw(rng: random.Random, solid: str) -> dict[str, Any] | None:
    apex = solid in ("pyramid", "cone")
    curved = solid in ("cylinder", "cone")
    r = round(rng.uniform(18.0, 30.0) if apex else rng.uniform(14.0, 24.0), 1)
    h = round(rng.uniform(max(55.0, 1.6 * r), 90.0), 1)
    o = (round(rng.uniform(r + 5.0, r + 25.0), 1), round(rng.uniform(0.0, 50.0), 1))
    n = rng.choice((8, 12)) if curved else rng.randint(3, 8)
    # α through a point of the axis, rising along (gx, gy) at the slope g: half ⊥ V (gx = 0)
    frontal = rng.random() < 0.5
    phi = 0.0 if frontal else math.radians(rng.uniform(20.0, 55.0)) * rng.choice((-1.0, 1.0))
    gx, gy = math.sin(phi), math.cos(phi) * rng.choice((-1.0, 1.0))
    z0 = rng.uniform(0.3, 0.55) * h
    reach = (0.75 if apex else 0.88) * h - z0  # how far the cut may rise over the base's radius
    g = rng.uniform(0.25, 1.0) * min(reach, z0 - 0.12 * h) / r
    if g < 0.2:
        return None
    x0, y0 = o
    m = y0 + (-z0 / g + x0 * gx) / gy
    x_p = round(x0 + 30.0, 1)
    y_p = m if frontal else y0 + (-z0 / g - (x_p - x0) * gx) / gy
    y_v = y0 + 1.5 * r * (1.0 if gy > 0 else -1.0)
    z_v = z0 + g * (-x0 * gx + (y_v - y0) * gy)
    m = round(m, 1)
    return {
        "O": o,
        "r": r,
        "H": h,
        "n": n,
        "plane": "traces",  # α by its traces: Q, R, U (plane=points) are not this variant's data
        "M": m,
        "P": (x_p, m if frontal else round(y_p, 1)),
        "V": (round(y_v, 1), round(z_v, 1)),
    }


def sample(rng: random.Random, solid: str) -> dict[str, Any]:
    """Valid, well-conditioned values for ``development-SOLID`` that fit A3 at 1:1."""
    from constructions.developments import CONSTRUCTIONS
    from constructions.developments.validate import validate
    from drafting.sheet import Scale, drawing_area

    c = next(x for x in CONSTRUCTIONS if x.name == f"development-{solid}")
    column = drawing_area(c.layout.sheet_of()).right - COLUMN
    for _ in range(500):
        values = _draw(rng, solid)
        if values is None:
            continue
        try:
            validate(values, solid)
            placed = c.place(values, scale=Scale(1.0, "1:1"))
        except (UserError, GeometryError):
            continue
        if placed.extent.right > column:  # no column on the right for a worksheet's tables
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
