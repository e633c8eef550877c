"""Random well-conditioned ``sphere-section`` data that fit an A3 sheet at 1:1: a sphere in the
first dihedral, cut by a frontal-projecting or a general plane at a distance of at most 0.8 R
from its centre (the circle's radius clear of zero), inclined between 15° and 75°."""

from __future__ import annotations

import math
import random
from typing import Any

from constructions.cone_section.sampler import plane_through
from drafting.core.errors import GeometryError, UserError


def _draw(rng: random.Random) -> dict[str, Any]:
    frontal = rng.random() < 0.5
    size = 1.0 if frontal else 0.75  # an auxiliary view needs room: a smaller sphere
    R = size * rng.uniform(18.0, 32.0)
    O = (rng.uniform(R + 5.0, R + 20.0), rng.uniform(0.0, 40.0), rng.uniform(R + 5.0, R + 20.0))
    strike = 0.0 if frontal else rng.choice((-1, 1)) * rng.uniform(20.0, 55.0)
    alpha = rng.uniform(15.0, 75.0)
    # the point of α on the vertical through O: offset so that α's distance from O is d
    d = rng.uniform(-0.8, 0.8) * R
    z0 = O[2] + d / math.cos(math.radians(alpha))
    plane = plane_through(
        (O[0], O[1], z0), strike, alpha, rng.choice((-1.0, 1.0)), rng.uniform(0.5, 1.0) * O[2]
    )
    return {"O": O, "R": R, **plane, "levels": rng.randint(3, 8)}


def sample(rng: random.Random) -> dict[str, Any]:
    """Valid, well-conditioned values that fit A3 at 1:1; see the module docstring."""
    from constructions.sphere_section import SPHERE_SECTION
    from constructions.sphere_section.validate import validate
    from drafting.sheet import Scale

    for _ in range(500):
        values = _draw(rng)
        try:
            validate(values)
            SPHERE_SECTION.place(values, scale=Scale(1.0, "1:1"))
        except (UserError, GeometryError):
            continue
        return values
    raise RuntimeError("no well-conditioned sphere-section values in 500 draws")
