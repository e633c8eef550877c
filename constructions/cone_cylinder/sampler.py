"""Random well-conditioned given data for ``cone-cylinder-intersection`` (worksheets, property tests)."""

from __future__ import annotations

import random
from typing import Any

from constructions.cone_cylinder.analytic import points
from drafting.core.errors import ParamError


def sample(rng: random.Random) -> dict[str, Any]:
    """A cone on a circle of radius 25–40 with its apex 60–90 high, a cylinder of radius 6–12 on a
    circle beside it leaning over it (its top 50–80 high); its every division point's plane cuts the
    cone and gives two points of both solids (the cylinder runs through the cone); the drawing
    fits A3 at 1:1."""
    from constructions.cone_cylinder import CONE_CYLINDER

    while True:
        r1 = round(rng.uniform(25, 40), 1)
        O1 = (round(rng.uniform(30, 50), 1), round(rng.uniform(40, 70), 1))
        S = (
            round(O1[0] + rng.uniform(-10, 10), 1),
            round(O1[1] + rng.uniform(-10, 10), 1),
            round(rng.uniform(60, 90), 1),
        )
        r2 = round(rng.uniform(6, 12), 1)
        O2 = (round(rng.uniform(20, 55), 1), round(O1[1] + r1 + r2 + rng.uniform(3, 30), 1))
        G = (
            round(rng.uniform(20, 55), 1),
            round(rng.uniform(O1[1] - r1 - 15, O1[1]), 1),
            round(rng.uniform(50, 80), 1),
        )
        values = {"S": S, "O1": O1, "r1": r1, "O2": O2, "G": G, "r2": r2, "n": 12, "read": (0.0, 6.0)}
        try:
            CONE_CYLINDER.validate(values)
        except ParamError:
            continue
        if len(points(values)) != 24:
            continue
        if CONE_CYLINDER.fits(values):
            return values
